/**
 * The charts are readable at the size a README shows them, read from Vega's scenegraph: every
 * figure is at most GitHub's README width, every text is at least 12 px and inside the figure, no
 * two texts overlap, no name on a plot covers a marker, every marker is named on the plot or listed
 * in the table, and raymath's tiers are named. Rendered in memory from the committed results
 * (docs/bench/results.json) and from a small fixture with ties, zeros and NaN.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { MIN_FONT, WIDTH, allFigures, chartRows, familySlug, overviewRows, type Box, type Figure } from '../../bench/chart.js';
import { reviver, type Results } from '../../bench/results.js';
import type { Accuracy } from '../../bench/stats.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const published = JSON.parse(readFileSync(join(root, 'docs', 'bench', 'results.json'), 'utf8'), reviver) as Results;

function fixture(): Results {
  const acc = (method: string, lib: string, max: number,
    nonFinite = 0): Accuracy => ({ family: 'tied family', method, lib, regime: 'r', metric: 'float32 ulps of |v|', samples: 100, max, p999: max, nonFinite });
  const methods: [string, string, number, number, number][] = [
    ['raymath fast', 'raymath', 0.5, 0, 3.0], ['raymath exact', 'raymath', 0, 0, 9.0], ['gl-matrix same', 'gl-matrix', 0.5, 0, 3.0],
    ['three same', 'three', 0.5, 0, 3.01], ['wgpu-matrix nan', 'wgpu-matrix', 2, 5, 4.0], ['variant wrong', 'bench', 40, 0, 2.0],
    ['chapter same', 'chapter', 0.5, 0, 3.0],
  ];
  return {
    machine: { os: 'x', cpu: 'cpu', cores: 2, node: 'v20', date: '2026-01-01T00:00:00Z' },
    mode: 'quick',
    timing: { runs: 3, minCpuMs: 1, unit: 'ns' },
    speed: methods.map(([m, lib, , , t]) => ({ op: 'op', method: m, lib: lib as 'raymath', runs: [t, t, t], median: t, min: t, spread: 0 })),
    targets: [],
    accuracy: methods.map(([m, lib, max, nf]) => acc(m, lib, max, nf)),
    chart: methods.map(([m, lib]) => ({ family: 'tied family', method: m, time: { op: 'op', lib: lib as 'raymath', method: m } })),
  };
}

const overlap = (a: Box, b: Box, pad = 0): boolean => a.x < b.x + b.w - pad && b.x < a.x + a.w - pad && a.y < b.y + b.h - pad && b.y < a.y + a.h - pad;

/** Readable at README size, from Vega's scenegraph: every visible text and marker of the figure. */
function checkReadable(f: Figure): void {
  expect(f.width, f.name).toBeLessThanOrEqual(Math.min(WIDTH, 830));
  const texts = f.boxes.filter((b) => b.kind !== 'marker');
  expect(texts.length, f.name).toBeGreaterThan(0);
  for (const t of texts) {
    expect(t.size, `${f.name}: "${t.text}"`).toBeGreaterThanOrEqual(MIN_FONT);
    expect(t.x, `${f.name}: "${t.text}" left`).toBeGreaterThanOrEqual(0);
    expect(t.y, `${f.name}: "${t.text}" top`).toBeGreaterThanOrEqual(0);
    expect(t.x + t.w, `${f.name}: "${t.text}" right`).toBeLessThanOrEqual(f.width);
    expect(t.y + t.h, `${f.name}: "${t.text}" bottom`).toBeLessThanOrEqual(f.height);
  }
  // every text is clear of every other text (half a pixel of rounding allowed)
  for (let i = 0; i < texts.length; i++) for (let j = i + 1; j < texts.length; j++) {
    expect(overlap(texts[i], texts[j], 0.5), `${f.name}: "${texts[i].text}" overlaps "${texts[j].text}"`).toBe(false);
  }
  // names on the plot are clear of every marker, their own too
  const markers = f.boxes.filter((b) => b.kind === 'marker');
  for (const t of f.boxes.filter((b) => b.kind === 'label')) {
    for (const m of markers) expect(overlap(t, m, 0.5), `${f.name}: "${t.text}" covers marker ${m.key}`).toBe(false);
  }
  // every marker is named on the plot, or its number is listed in the table
  const listed = new Set(texts.filter((t) => t.kind === 'text').map((t) => t.text));
  for (const m of markers) {
    const named = f.boxes.some((b) => b.kind === 'label' && b.key === m.key);
    expect(named || listed.has(m.key), `${f.name}: marker ${m.key} is neither named nor listed`).toBe(true);
  }
  expect(f.svg.startsWith('<svg')).toBe(true);
}

const scatter = (f: Figure): boolean => f.boxes.some((b) => b.kind === 'marker');

describe('charts of the published results', async () => {
  const figures = await allFigures(published);
  it('an overview, one figure per family, then the line figures', () => {
    const families = [...new Set(chartRows(published).map((r) => r.family))];
    const lines = Object.values(published.figures ?? {}).flat().map((f) => f.id);
    expect(figures.map((f) => f.name)).toEqual(['overview', ...families.map(familySlug), ...lines]);
    expect(new Set(figures.map((f) => f.name)).size).toBe(figures.length);
  });
  for (const f of figures) {
    it(`${f.name}: readable (≥ ${MIN_FONT} px, no overlaps, inside the figure, ≤ ${WIDTH} px wide, every point named or listed)`, () => checkReadable(f));
  }
  it('family figures name every raymath tier on the plot, and have an axis title with a unit', () => {
    for (const f of figures.slice(1).filter(scatter)) {
      const labels = f.boxes.filter((b) => b.kind === 'label').map((b) => b.text!);
      const texts = f.boxes.map((b) => b.text ?? '');
      expect(texts.some((t) => /^time per call \((ns|µs|ms)\)/.test(t)), f.name).toBe(true);
      expect(texts.some((t) => t.startsWith('worst ')), f.name).toBe(true);
      expect(f.svg, f.name).toContain('↙ faster and more accurate');
      const fam = chartRows(published).filter((r) => familySlug(r.family) === f.name);
      for (const r of fam.filter((r) => r.lib === 'raymath')) expect(labels.some((l) => l.endsWith(` ${r.method}`)), `${f.name}: ${r.method}`).toBe(true);
    }
  });
  it("the x ticks of a narrow time range lie inside the data's span (ray–triangle watertightness)", () => {
    const f = figures.find((x) => x.name === 'ray-triangle-watertightness')!;
    const times = chartRows(published).filter((r) => r.family === 'ray–triangle watertightness').map((r) => r.time);
    // the x tick labels: the numbers in the band just above the x axis title
    const title = f.boxes.find((b) => b.kind === 'text' && /^time per call/.test(b.text ?? ''))!;
    const ticks = f.boxes
      .filter((b) => b.kind === 'text' && /^\d+(\.\d+)?$/.test(b.text!) && b.y < title.y && b.y > title.y - 40)
      .map((b) => Number(b.text));
    expect(ticks.filter((t) => t >= Math.min(...times) && t <= Math.max(...times)).length).toBeGreaterThanOrEqual(3);
  });
});

describe('charts of a fixture with ties, zeros and NaN', async () => {
  const results = fixture();
  const [overview, family] = await allFigures(results);
  it('is readable', () => {
    checkReadable(overview);
    checkReadable(family);
  });
  it('puts 0 in the floor strip and NaN in the ceiling strip, with words', () => {
    const rows = chartRows(results);
    expect(rows.find((r) => r.method === 'raymath exact')!.band).toBe('floor');
    expect(rows.find((r) => r.method === 'wgpu-matrix nan')!.band).toBe('ceiling');
    expect(family.svg).toContain('error 0, exact on every input');
    expect(family.svg).toContain('NaN or ∞ returned');
    expect(family.svg).toContain('NaN/∞ on 5 of 100');
    const marks = (name: string) => family.boxes.filter((b) => b.kind === 'marker' && b.mark === name).length;
    expect([marks('ceiling_marks'), marks('plot_marks'), marks('floor_marks')]).toEqual([1, 5, 1]);
  });
  it('spreads tied markers side by side, and says so', () => {
    expect(family.svg).toContain('Markers that tie are drawn side by side');
    const markers = family.boxes.filter((b) => b.kind === 'marker');
    for (let i = 0; i < markers.length; i++)
      for (let j = i + 1; j < markers.length; j++) {
        const [a, b] = [markers[i], markers[j]];
        const d = Math.hypot(a.x + a.w / 2 - b.x - b.w / 2, a.y + a.h / 2 - b.y - b.h / 2);
        expect(d, `markers ${a.key} and ${b.key}`).toBeGreaterThanOrEqual(12);
      }
  });
  it('names raymath, the fastest peer and the failing variants only', () => {
    const named = chartRows(results).filter((r) => r.named).map((r) => `${r.method}: ${r.role}`).sort();
    expect(named).toEqual(['gl-matrix same: fastest peer', 'raymath exact: raymath', 'raymath fast: raymath', 'variant wrong: failing variant',
      'wgpu-matrix nan: failing variant']);
  });
  it('a run without peers (a partial run) still draws a readable overview that says so', async () => {
    const noPeers = fixture();
    noPeers.accuracy = noPeers.accuracy.filter((a) => a.lib === 'raymath' || a.lib === 'bench');
    const [o, f] = await allFigures(noPeers);
    checkReadable(o);
    checkReadable(f);
    expect(o.svg).toContain('Families without a peer (not shown): tied family.');
    expect(o.svg).toContain('No family of this run has a peer');
  });

  it('the overview compares raymath with the fastest peer', () => {
    const [r] = overviewRows(results);
    expect(r.peer.method).toBe('gl-matrix same');
    expect(r.timeRatio).toBe(1);
    expect(r.errorRatio).toBe(1);
  });
});
