/**
 * The speed-vs-accuracy charts, as Vega-Lite specs rendered in Node by Vega's SVG renderer, to be
 * read at the size a README shows them (at most {@link WIDTH} px wide, text ≥ {@link MIN_FONT} px):
 *
 * - one figure per family (`<slug>.svg`): time per call on x, worst error on y (log scales), one
 *   marker per method (colour and shape by library); errors of 0 and NaN/∞ in floor and ceiling
 *   strips; names on the plot for raymath's tiers, the fastest peer and the failing variants, the
 *   table number for the others, every method with its exact figures in a table below;
 * - an overview (`overview.svg`): per family, raymath's time ratio to the fastest peer against its
 *   error ratio to that peer, one point per family.
 *
 * Vega lays everything out: scales, ticks, panels, the table's columns; the names on the plots are
 * placed by Vega's label transform, which hides a name it cannot place clear of every other mark
 * (the figure then shows the method's table number, or only the table lists it). The docs site draws
 * the same specs with tooltips ({@link figureSpecs} with `interactive`).
 */
import * as vega from 'vega';
import * as vl from 'vega-lite';
import type { Results } from './results.js';
import { caseKey, ratioOf } from './harness.js';
import { CHART, formatNumber, formatTime } from './format.js';
import { lineChartSpec } from './figure.js';

/** Width of every figure at most, px: GitHub's README column is about 830 px wide. */
export const WIDTH = 800;
/** The smallest font size used, px. */
export const MIN_FONT = 12;
const FONT = 'Verdana, DejaVu Sans, sans-serif';

// ---------------------------------------------------------------------------------------------
// rows

export interface ChartRow {
  family: string;
  method: string;
  lib: string;
  /** ns per call */
  time: number;
  /** worst finite error over the regimes measured */
  error: number;
  /** results that were NaN or ±∞, summed over the regimes */
  nonFinite: number;
  /** inputs measured, summed over the regimes */
  samples: number;
  metric: string;
  /** where the marker sits on the error axis: the error, or 'floor' (0) / 'ceiling' (NaN/∞) */
  band: 'value' | 'floor' | 'ceiling';
  /** short words for the band and the non-finite count, e.g. '0 (exact)' or '3 NaN/∞' */
  label: string;
  pareto: boolean;
  /** this row is named on the plot (raymath's tiers, the fastest peer, failing variants) */
  named: boolean;
  /** the reason it is named */
  role: 'raymath' | 'fastest peer' | 'failing variant' | null;
}

export const PEERS: readonly string[] = ['gl-matrix', 'three', 'wgpu-matrix'];

/** Worst error of each (family, method) over its regimes, with the non-finite count. */
export function worstByMethod(
  results: Results,
): Map<string, { family: string; method: string; lib: string; metric: string; max: number; nonFinite: number; samples: number }> {
  const m = new Map<string, { family: string; method: string; lib: string; metric: string; max: number; nonFinite: number; samples: number }>();
  for (const a of results.accuracy) {
    const k = `${a.family}|${a.method}`;
    const w = m.get(k) ?? { family: a.family, method: a.method, lib: a.lib, metric: a.metric, max: 0, nonFinite: 0, samples: 0 };
    w.max = Math.max(w.max, Number(a.max));
    w.nonFinite += a.nonFinite;
    w.samples += a.samples;
    // the shortest wording of a family's metric names the axis
    if (a.metric.length < w.metric.length) w.metric = a.metric;
    m.set(k, w);
  }
  return m;
}

/** True where no other point is at least as good on both axes and better on one. */
export function paretoFront(points: readonly { time: number; error: number }[]): boolean[] {
  return points.map((p, i) => !points.some((q, j) => j !== i && q.time <= p.time && q.error <= p.error && (q.time < p.time || q.error < p.error)));
}

/** The families of the results, in the order their chart points are listed. */
export function chartFamilies(results: Results): string[] {
  return [...new Set(results.chart.map((c) => c.family))];
}

/** A file name for a family: `4×4 inverse` → `4x4-inverse`, `ray–box` → `ray-box`. */
export function familySlug(family: string): string {
  return (
    family
      .toLowerCase()
      .replace(/×/g, 'x')
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '') || 'family'
  );
}

const isVariant = (lib: string): boolean => lib === 'bench' || lib === 'chapter';

/** One row per charted method with its time and worst error, the band it sits in and whether it is named. */
export function chartRows(results: Results): ChartRow[] {
  const times = new Map(results.speed.map((s) => [caseKey(s), s.median]));
  const worst = worstByMethod(results);
  const rows: ChartRow[] = [];
  for (const family of chartFamilies(results)) {
    const pts: ChartRow[] = [];
    for (const c of results.chart.filter((x) => x.family === family)) {
      const w = worst.get(`${family}|${c.method}`);
      const t = times.get(caseKey(c.time));
      if (!w || t === undefined) continue;
      const band = w.nonFinite ? 'ceiling' : w.max === 0 ? 'floor' : 'value';
      const label = band === 'ceiling' ? `${w.nonFinite} NaN/∞` : band === 'floor' ? '0 (exact)' : '';
      pts.push({
        family,
        method: c.method,
        lib: w.lib,
        time: t,
        error: w.max,
        nonFinite: w.nonFinite,
        samples: w.samples,
        metric: w.metric,
        band,
        label,
        pareto: false,
        named: false,
        role: null,
      });
    }
    if (!pts.length) continue;
    const rank = (p: ChartRow): number => (p.band === 'floor' ? 0 : p.band === 'ceiling' ? Infinity : p.error);
    const front = paretoFront(pts.map((p) => ({ time: p.time, error: rank(p) })));
    pts.forEach((p, i) => {
      p.pareto = front[i];
    });
    const peers = pts.filter((p) => PEERS.includes(p.lib)).sort((a, b) => a.time - b.time);
    // a variant fails where it is clearly worse than raymath's main tier (its first charted method)
    const main = pts.find((p) => p.lib === 'raymath');
    const best = main ? rank(main) : Infinity;
    for (const p of pts) {
      if (p.lib === 'raymath') p.role = 'raymath';
      else if (p === peers[0]) p.role = 'fastest peer';
      else if (p.band === 'ceiling' || (isVariant(p.lib) && rank(p) > 2 * best && rank(p) > 0)) p.role = 'failing variant';
      p.named = p.role !== null;
    }
    rows.push(...pts);
  }
  return rows;
}

/** Per family: raymath's main method (its first charted one) against the family's fastest peer. */
export interface OverviewRow {
  family: string;
  raymath: ChartRow;
  peer: ChartRow;
  /** raymath time / peer time (median of per-run ratios when both were timed in one run) */
  timeRatio: number;
  /** raymath error / peer error; 0 where only the peer fails, ∞ where only raymath does, 1 where both are exact */
  errorRatio: number;
  band: 'value' | 'floor' | 'ceiling';
  /** words for the error ratio: 'both exact', 'peer NaN/∞', … */
  note: string;
}

export function overviewRows(results: Results): OverviewRow[] {
  const rows = chartRows(results);
  const out: OverviewRow[] = [];
  for (const family of chartFamilies(results)) {
    const fam = rows.filter((r) => r.family === family);
    const raymath = fam.find((r) => r.lib === 'raymath');
    const peer = fam.find((r) => r.role === 'fastest peer');
    if (!raymath || !peer) continue;
    const key = (r: ChartRow) => results.chart.find((c) => c.family === family && c.method === r.method)!.time;
    const timeRatio = ratioOf(results.speed, key(raymath), key(peer))?.ratio ?? raymath.time / peer.time;
    let errorRatio: number,
      band: OverviewRow['band'] = 'value',
      note = '';
    const rBad = raymath.band === 'ceiling',
      pBad = peer.band === 'ceiling';
    if (rBad && pBad) {
      errorRatio = 1;
      note = 'both NaN/∞';
    } else if (pBad) {
      errorRatio = 0;
      band = 'floor';
      note = `${peer.lib}: NaN/∞`;
    } else if (rBad) {
      errorRatio = Infinity;
      band = 'ceiling';
      note = 'raymath: NaN/∞';
    } else if (raymath.error === 0 && peer.error === 0) {
      errorRatio = 1;
      note = 'both exact';
    } else if (raymath.error === 0) {
      errorRatio = 0;
      band = 'floor';
      note = 'raymath exact';
    } else if (peer.error === 0) {
      errorRatio = Infinity;
      band = 'ceiling';
      note = `${peer.lib} exact`;
    } else errorRatio = raymath.error / peer.error;
    out.push({ family, raymath, peer, timeRatio, errorRatio, band, note });
  }
  return out;
}

/** `digits` significant digits (3 unless told); below 10⁻³ or from 10⁵ as `2×10⁻⁷`. */
export function fmtValue(v: number, digits = 3): string {
  return formatNumber(v, { ...CHART, expDigits: digits });
}

/** How a family's metric reads on its axis: the title, and how a value is shown. */
export function errorAxis(metric: string): { title: string; scale: number; unit: string } {
  const head = metric.split(/[(;]/)[0].trim();
  if (/^float32 ulps/.test(metric)) return { title: 'worst error (float32 ulps)', scale: 1, unit: ' ulp' };
  if (/rate/.test(head)) return { title: `worst ${head.replace(/"/g, '')} (%)`, scale: 100, unit: ' %' };
  if (/\(rad\)/.test(metric)) return { title: `worst ${head.replace(/\s*\(rad\)/, '')} (rad)`, scale: 1, unit: ' rad' };
  const words = head.split(/\s+/);
  const short = words.length > 3 ? words.slice(0, 2).join(' ') : head;
  return { title: `worst ${words.length > 3 && /[|=]/.test(words[1]) ? words[0] : short}`, scale: 1, unit: '' };
}

// ---------------------------------------------------------------------------------------------
// the specs

/** The libraries' markers: colour (Okabe–Ito) and Vega shape, and the name the legend shows. */
const STYLE: Record<string, { colour: string; shape: string; name: string }> = {
  raymath: { colour: '#D55E00', shape: 'circle', name: 'raymath' },
  'gl-matrix': { colour: '#0072B2', shape: 'square', name: 'gl-matrix' },
  three: { colour: '#009E73', shape: 'triangle-up', name: 'three.js' },
  'wgpu-matrix': { colour: '#CC79A7', shape: 'diamond', name: 'wgpu-matrix' },
  chapter: { colour: '#B8860B', shape: 'triangle-down', name: "the chapter's code" },
  bench: { colour: '#555555', shape: 'cross', name: 'a variant written for the benchmark' },
};
const styleOf = (lib: string) => STYLE[lib] ?? STYLE.bench;

/** A Vega-Lite spec piece (the library's types are too strict for specs assembled in parts). */
type Spec = Record<string, unknown>;

/** One marker of a scatter: its table number, library, position and the name the plot may show. */
interface PlotPoint {
  key: string;
  lib: string;
  x: number;
  y: number;
  band: 'value' | 'floor' | 'ceiling';
  /** the name on the plot ('' for the table number only) */
  name: string;
  /** exact figures for the tooltip of the docs site */
  tip: Record<string, string>;
}

/** Per table number, what a point shows when its name found no room: its number, or nothing. */
type Fallback = ReadonlyMap<string, 'number' | 'none'>;

interface PlotOptions {
  /** the libraries the legend shows (none: no legend) */
  legend?: string[];
  xTitle: string;
  yTitle: string;
  /** the strips' axis words: '0', 'NaN/∞' */
  floorTick: string;
  ceilingTick: string;
  /** reference lines (the overview's ratio 1) */
  xRef?: number;
  yRef?: number;
  /** the y domain spans at least this factor */
  yMinSpan: number;
  /** an axis label suffix ('×' for ratios) */
  suffix: string;
  interactive: boolean;
  /** points whose name found no room at an earlier rendering: their table number, or nothing */
  short: Fallback;
}

const PLOT_WIDTH = 620;
const PLOT_HEIGHT = 236;
const STRIP = 48;
const GREEN = '#1d5e33';
const RED = '#9b1c1c';

/**
 * A Vega expression writing an axis label as {@link fmtValue} does (`2×10⁻⁷`), for the ticks Vega
 * chose and labelled (a tick whose label Vega left empty stays empty).
 */
function labelExpr(suffix: string): string {
  const sup = (s: string): string => [...'-0123456789'].reduce((e, c, i) => `replace(${e}, /${c}/g, '${'⁻⁰¹²³⁴⁵⁶⁷⁸⁹'[i]}')`, s);
  const exp = "split(format(datum.value, '.2~e'), 'e')";
  const power = `(${exp}[0] == '1' ? '' : ${exp}[0] + '×') + '10' + ${sup(`replace(${exp}[1], '+', '')`)}`;
  const plain = "format(datum.value, '.4~r')";
  return `datum.label == '' ? '' : (abs(datum.value) >= 0.001 && abs(datum.value) < 1e5 ? ${plain} : ${power}) + '${suffix}'`;
}

/** The y domain: the finite values (and the reference), at least `minSpan` wide. */
function yDomain(values: number[], minSpan: number): [number, number] | undefined {
  if (!values.length) return [0.1, 10];
  const lo = Math.min(...values),
    hi = Math.max(...values);
  if (hi / lo >= minSpan) return undefined;
  const f = Math.sqrt(minSpan / (hi / lo));
  return [lo / f, hi * f];
}

/** The legend of the libraries present, above the plot (null: none). */
function legendOf(libs: string[] | undefined): Spec | null {
  if (!libs) return null;
  return { orient: 'top', direction: 'horizontal', title: null, values: libs.map((l) => styleOf(l).name), labelLimit: 0, symbolSize: 90 };
}

const libScale = (): Spec => ({ domain: Object.values(STYLE).map((s) => s.name), range: Object.values(STYLE).map((s) => s.colour) });
const shapeScale = (): Spec => ({ domain: Object.values(STYLE).map((s) => s.name), range: Object.values(STYLE).map((s) => s.shape) });

/** The point layer of a panel, with the data row each marker needs (label, tooltip). */
function pointLayer(points: PlotPoint[], y: Spec, o: PlotOptions, name: string): Spec {
  const legend = legendOf(o.legend);
  const values = points.map((p, i) => ({
    ...p.tip,
    key: p.key,
    library: styleOf(p.lib).name,
    raymath: p.lib === 'raymath',
    x: p.x,
    y: p.y,
    band: p.band === 'floor' ? o.floorTick : o.ceilingTick,
    label: o.short.get(p.key) === 'none' ? '' : p.name && !o.short.has(p.key) ? `${p.key} ${p.name}` : p.key,
    // raymath first, then the named points, then the rest: the label transform places in this order
    priority: (p.lib === 'raymath' ? 0 : p.name ? 1 : 2) * 1000 + i,
  }));
  const tooltip = o.interactive ? [{ field: 'library' }, ...Object.keys(points[0]?.tip ?? {}).map((field) => ({ field }))] : undefined;
  return {
    name,
    data: { values },
    mark: { type: 'point', filled: true, size: 110, opacity: 0.9, strokeWidth: 1.2 },
    encoding: {
      x: { field: 'x', type: 'quantitative' },
      y,
      color: { field: 'library', type: 'nominal', scale: libScale(), legend },
      shape: { field: 'library', type: 'nominal', scale: shapeScale(), legend },
      stroke: { condition: { test: 'datum.raymath', value: '#000' }, value: '#fff' },
      order: { field: 'priority', sort: 'descending' },
      ...(tooltip ? { tooltip } : {}),
    },
  };
}

/**
 * Markers closer than a marker's width in one panel, pushed apart sideways pair by pair (x only, in
 * the panel's pixels); the exact figures stay in the table and the tooltip. Whether any moved.
 */
function spreadTies(points: PlotPoint[], x: [number, number], y: [number, number] | null): boolean {
  const GAP = 15;
  const lx = (v: number) => (PLOT_WIDTH * Math.log(v / x[0])) / Math.log(x[1] / x[0]);
  const ly = (v: number) => (y ? 14 + ((PLOT_HEIGHT - 28) * Math.log(v / y[0])) / Math.log(y[1] / y[0]) : 0);
  const pos = points.map((p) => ({ x: lx(p.x), y: ly(p.y) }));
  let moved = false;
  for (let round = 0; round < 100; round++) {
    let again = false;
    for (let i = 0; i < pos.length; i++)
      for (let j = i + 1; j < pos.length; j++) {
        const dx = pos[j].x - pos[i].x,
          dy = pos[j].y - pos[i].y;
        if (Math.hypot(dx, dy) >= GAP) continue;
        const need = (Math.sqrt(GAP * GAP - dy * dy) - Math.abs(dx)) / 2 + 0.01;
        const dir = dx >= 0 ? 1 : -1;
        pos[i].x -= dir * need;
        pos[j].x += dir * need;
        again = moved = true;
      }
    if (!again) break;
  }
  points.forEach((p, i) => {
    p.x = x[0] * (x[1] / x[0]) ** (Math.min(Math.max(pos[i].x, 6), PLOT_WIDTH - 6) / PLOT_WIDTH);
  });
  return moved;
}

/** The scatter: a ceiling strip (NaN/∞), the log-log panel and a floor strip (0), sharing x; whether ties were spread. */
function scatterSpec(points: PlotPoint[], o: PlotOptions): { spec: Spec; spread: boolean } {
  points = points.map((p) => ({ ...p }));
  const floor = points.filter((p) => p.band === 'floor'),
    ceiling = points.filter((p) => p.band === 'ceiling'),
    value = points.filter((p) => p.band === 'value');
  const xs = points.map((p) => p.x).concat(o.xRef ?? []);
  // the data's extent and a tenth of its (log) span each side, so a marker never sits on the frame
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const pad = (x1 / x0) ** 0.1 * 1.01;
  const xScale = { type: 'log', nice: false, domain: [x0 / pad, x1 * pad] };
  const grid = { gridColor: '#e3e3e3' };
  const fullX = { title: o.xTitle, labelExpr: labelExpr(o.suffix), tickCount: 8, ...grid };
  const bareX = { title: null, labels: false, ticks: false, domain: false, tickCount: 8, ...grid };
  const strip = (pts: PlotPoint[], fill: string, colour: string, bottom: boolean, name: string): Spec => ({
    width: PLOT_WIDTH,
    height: STRIP,
    view: { fill, stroke: '#999' },
    layer: [
      pointLayer(
        pts,
        { field: 'band', type: 'nominal', axis: { title: null, labelColor: colour, labelFontWeight: 'bold', ticks: false, domain: false } },
        o,
        name,
      ),
    ],
    encoding: { x: { field: 'x', type: 'quantitative', scale: xScale, axis: bottom ? fullX : bareX } },
  });
  const finite = value.map((p) => p.y).concat(o.yRef ?? []);
  const yScale: Spec = { type: 'log', padding: 14, nice: false };
  const dom = yDomain(finite, o.yMinSpan);
  if (dom) yScale.domain = dom;
  // decades the y axis spans: past two, a count below it gives ticks at powers of ten only
  const [y0, y1] = dom ?? [Math.min(...finite), Math.max(...finite)];
  const decades = Math.log10(y1 / y0);
  const xDomain: [number, number] = [x0 / pad, x1 * pad];
  const spread = [spreadTies(value, xDomain, [y0, y1]), spreadTies(floor, xDomain, null), spreadTies(ceiling, xDomain, null)].some(Boolean);
  const refs: Spec[] = [];
  if (o.yRef !== undefined)
    refs.push({
      name: 'yref',
      data: { values: [{ v: o.yRef }] },
      mark: { type: 'rule', color: '#777', strokeDash: [5, 4] },
      encoding: { y: { field: 'v', type: 'quantitative' } },
    });
  if (o.xRef !== undefined)
    refs.push({
      name: 'xref',
      data: { values: [{ v: o.xRef }] },
      mark: { type: 'rule', color: '#777', strokeDash: [5, 4] },
      encoding: { x: { field: 'v', type: 'quantitative' } },
    });
  const main: Spec = {
    width: PLOT_WIDTH,
    height: PLOT_HEIGHT,
    title: { text: '↙ faster and more accurate', anchor: 'end', color: GREEN, fontSize: 13, fontWeight: 'bold', offset: 6 },
    view: { fill: '#fafafa', stroke: '#999' },
    layer: [
      ...refs,
      pointLayer(
        value,
        {
          field: 'y',
          type: 'quantitative',
          scale: yScale,
          axis: { title: o.yTitle, labelExpr: labelExpr(o.suffix), tickCount: decades > 2 ? Math.floor(decades) : 5, ...grid },
        },
        o,
        'plot',
      ),
    ],
    encoding: { x: { field: 'x', type: 'quantitative', scale: xScale, axis: floor.length ? bareX : fullX } },
  };
  // a ceiling strip above the title would push the title up: the title goes on the strip then
  const panels: Spec[] = [];
  if (ceiling.length) {
    const top = strip(ceiling, '#fde2e1', RED, false, 'ceiling');
    top.title = main.title;
    delete main.title;
    panels.push(top);
  }
  panels.push(main);
  if (floor.length) panels.push(strip(floor, '#def3e4', GREEN, true, 'floor'));
  return { spec: { vconcat: panels, spacing: 0, resolve: { scale: { x: 'shared' } } }, spread };
}

/** Lines of text (notes under a plot), one text mark. */
function linesSpec(lines: string[]): Spec {
  return {
    width: PLOT_WIDTH,
    height: { step: 17 },
    data: { values: lines.flatMap((l) => wrap(l, PLOT_WIDTH)).map((text, i) => ({ i, text })) },
    mark: { type: 'text', align: 'left', baseline: 'middle', fontSize: 12, fontStyle: 'italic', color: '#444' },
    encoding: { y: { field: 'i', type: 'ordinal', axis: null }, x: { value: 0 }, text: { field: 'text' } },
  };
}

interface TableRow {
  lib: string;
  bold?: boolean;
  /** one text (or lines) per column */
  cells: (string | string[])[];
}

/** A table: a marker column, then one text column each; Vega places the columns by their text. */
function tableSpec(head: string[], align: ('left' | 'right')[], rows: TableRow[], lines = 1, legend: Spec | null = null): Spec {
  const values = rows.map((r, row) => ({ row, library: styleOf(r.lib).name, raymath: r.lib === 'raymath', bold: r.bold === true, cells: r.cells }));
  const y = { field: 'row', type: 'ordinal', axis: null };
  const height = { step: 15 * lines + 3 };
  const markers: Spec = {
    width: 12,
    height,
    data: { values },
    mark: { type: 'point', filled: true, size: 80 },
    encoding: {
      y,
      x: { value: 6 },
      color: { field: 'library', type: 'nominal', scale: libScale(), legend },
      shape: { field: 'library', type: 'nominal', scale: shapeScale(), legend },
      stroke: { condition: { test: 'datum.raymath', value: '#000' }, value: '#fff' },
    },
  };
  const columns = head.map(
    (h, i): Spec => ({
      width: 1,
      height,
      title: { text: h, anchor: align[i] === 'left' ? 'start' : 'end', fontSize: 12, fontWeight: 'bold', offset: 4, color: '#222' },
      data: { values },
      transform: [{ calculate: `datum.cells[${i}]`, as: 'text' }],
      mark: {
        type: 'text',
        align: align[i],
        baseline: 'middle',
        fontSize: 12,
        lineHeight: 15,
        color: '#222',
        fontWeight: { expr: "datum.bold ? 'bold' : 'normal'" },
      },
      encoding: {
        y,
        x: { value: align[i] === 'left' ? 0 : 1 },
        text: { field: 'text' },
      },
    }),
  );
  return { hconcat: [markers, ...columns], spacing: 10, bounds: 'full' };
}

/** Vega's text measure (the canvas's where one is installed); its typings do not export it. */
const textMetrics = (vega as unknown as { textMetrics: { width(item: object, text: string): number } }).textMetrics;

/** Words wrapped to lines no wider than `width` px at 12 px, as Vega measures them. */
function wrap(text: string, width: number): string[] {
  const item = { font: FONT, fontSize: 12 };
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(/\s+/)) {
    const next = line ? `${line} ${word}` : word;
    if (line && textMetrics.width(item, next) > width) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line) lines.push(line);
  return lines;
}

/** The figure's frame: the title, its lines under it, the panels one above the other. */
function frame(title: string, lines: string[], panels: Spec[]): vl.TopLevelSpec {
  return {
    $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
    title: {
      text: title,
      subtitle: lines.flatMap((l) => wrap(l, WIDTH - 60)),
      anchor: 'start',
      fontSize: 17,
      subtitleFontSize: 12,
      subtitleColor: '#444',
      offset: 14,
      subtitlePadding: 6,
    },
    background: '#ffffff',
    padding: 12,
    config: {
      font: FONT,
      view: { stroke: null },
      axis: { labelFontSize: 12, titleFontSize: 13, labelColor: '#222', titleColor: '#222' },
      legend: { labelFontSize: 12 },
      title: { color: '#222' },
    },
    vconcat: panels,
    spacing: 18,
    resolve: { scale: { color: 'shared', shape: 'shared' } },
  } as unknown as vl.TopLevelSpec;
}

function machineLine(results: Results): string {
  return (
    `${results.mode === 'full' ? 'Full' : 'Quick'} run of ${results.machine.date.slice(0, 10)}: ${results.machine.cpu}, ${results.machine.cores} cores, ` +
    `Node ${results.machine.node}; times are medians of ${results.timing.runs} runs.`
  );
}

/** Chooses a time unit for a range of ns values: the axis title's unit and the divisor. */
function timeUnit(maxNs: number): { unit: string; div: number } {
  return maxNs >= 1e6 ? { unit: 'ms', div: 1e6 } : maxNs >= 1e4 ? { unit: 'µs', div: 1e3 } : { unit: 'ns', div: 1 };
}

/** The spec of one family's figure. */
function familySpec(results: Results, family: string, interactive: boolean, short: Fallback): vl.TopLevelSpec {
  const rows = chartRows(results)
    .filter((r) => r.family === family)
    .sort((a, b) => a.time - b.time);
  const metric = rows[0]?.metric ?? '';
  const axis = errorAxis(metric);
  const tu = timeUnit(Math.max(...rows.map((r) => r.time)));
  const unit = axis.unit ? ` (${axis.unit.trim()})` : '';
  const errorText = (r: ChartRow): string =>
    r.band === 'ceiling'
      ? `${fmtValue(r.error * axis.scale)}; NaN/∞ on ${r.nonFinite} of ${r.samples}`
      : r.band === 'floor'
        ? axis.unit === ' %'
          ? '0 (none wrong)'
          : '0 (exact)'
        : fmtValue(r.error * axis.scale);
  const points: PlotPoint[] = rows.map((r, i) => ({
    key: String(i + 1),
    lib: r.lib,
    x: r.time / tu.div,
    y: r.error * axis.scale,
    band: r.band,
    name: r.named ? r.method : '',
    tip: { method: r.method, 'time per call': formatTime(r.time), [`worst error${unit}`]: errorText(r), 'NaN/∞ results': `${r.nonFinite} of ${r.samples}` },
  }));
  const floorText = axis.unit === ' %' ? 'rate 0, no wrong answer on any input' : 'error 0, exact on every input';
  const notes: string[] = [];
  if (rows.some((r) => r.band === 'floor')) notes.push(`Bottom strip: ${floorText}.`);
  if (rows.some((r) => r.band === 'ceiling')) notes.push('Top strip: NaN or ∞ returned for some finite input.');
  notes.push("Named on the plot: raymath's tiers, the fastest peer and failing variants (the others by number); the table lists every method.");
  const libs = Object.keys(STYLE).filter((lib) => rows.some((r) => (STYLE[r.lib] ? r.lib : 'bench') === lib));
  const plot = scatterSpec(points, {
    legend: libs,
    xTitle: `time per call (${tu.unit}), log scale`,
    yTitle: `worst error${unit}, log`,
    floorTick: '0',
    ceilingTick: 'NaN/∞',
    yMinSpan: 10,
    suffix: '',
    interactive,
    short,
  });
  if (plot.spread) notes.push('Markers that tie are drawn side by side.');
  return frame(
    `${family}: time against worst error`,
    [`Error metric: ${metric}; the worst over every input regime measured.`, machineLine(results)],
    [
      plot.spec,
      linesSpec(notes),
      tableSpec(
        ['#', 'method', 'time per call', `worst error${unit}`],
        ['left', 'left', 'right', 'right'],
        rows.map((r, i) => ({ lib: r.lib, bold: r.lib === 'raymath', cells: [String(i + 1), r.method, formatTime(r.time), errorText(r)] })),
        1,
        legendOf(libs),
      ),
    ],
  );
}

/** The spec of the overview: per family, raymath's time ratio against its error ratio to the fastest peer. */
function overviewSpec(results: Results, interactive: boolean, short: Fallback): vl.TopLevelSpec {
  const rows = overviewRows(results);
  const measured = new Set(chartRows(results).map((r) => r.family));
  const left = chartFamilies(results).filter((f) => measured.has(f) && !rows.some((r) => r.family === f));
  const errorText = (r: OverviewRow): string => r.note || `${fmtValue(r.errorRatio)}×`;
  const points: PlotPoint[] = rows.map((r, i) => ({
    key: String(i + 1),
    lib: 'raymath',
    x: r.timeRatio,
    y: r.errorRatio,
    band: r.band,
    name: r.family,
    tip: {
      family: r.family,
      raymath: r.raymath.method,
      'fastest peer': r.peer.method,
      'time ratio': `${r.timeRatio.toFixed(2)}×`,
      'error ratio': errorText(r),
    },
  }));
  const notes: string[] = [];
  if (rows.some((r) => r.band === 'floor')) notes.push('Bottom strip: the peer returns NaN/∞, or only raymath is exact.');
  if (rows.some((r) => r.band === 'ceiling')) notes.push('Top strip: raymath returns NaN/∞, or only the peer is exact.');
  notes.push('Points by number where the family name does not fit; the table lists every family.');
  const plot = scatterSpec(points, {
    xTitle: 'time ratio: raymath ÷ fastest peer, log scale',
    yTitle: 'error ratio: raymath ÷ peer, log',
    floorTick: '→ 0',
    ceilingTick: '→ ∞',
    xRef: 1,
    yRef: 1,
    yMinSpan: 10,
    suffix: '×',
    interactive,
    short,
  });
  if (plot.spread) notes.push('Markers that tie are drawn side by side.');
  const panels: Spec[] = rows.length
    ? [
        plot.spec,
        linesSpec(notes),
        tableSpec(
          ['#', 'family', 'raymath / fastest peer', 'time', 'error'],
          ['left', 'left', 'left', 'right', 'right'],
          rows.map((r, i) => ({
            lib: 'raymath',
            cells: [String(i + 1), r.family, [r.raymath.method.replace(/^raymath /, ''), r.peer.method], `${r.timeRatio.toFixed(2)}×`, errorText(r)],
          })),
          2,
        ),
      ]
    : [linesSpec(['No family of this run has a peer to compare with.'])];
  return frame(
    'raymath against the fastest peer, per family',
    [
      "x: raymath's time ÷ the fastest peer's (below 1: raymath is faster). y: raymath's worst error ÷ that peer's (below 1: raymath is more accurate). Each " +
        "family's own error metric; one point per family.",
      ...(left.length ? [`Families without a peer (not shown): ${left.join(', ')}.`] : []),
      machineLine(results),
    ],
    panels,
  );
}

// ---------------------------------------------------------------------------------------------
// rendering

const ANCHORS = ['right', 'left', 'top', 'bottom', 'top-right', 'top-left', 'bottom-right', 'bottom-left'];

/** Vega's label transform for each point layer: names beside their markers, clear of every mark. */
function addLabels(spec: vega.Spec): vega.Spec {
  const visit = (group: { marks?: vega.Mark[] }): void => {
    const marks = group.marks ?? [];
    for (const m of [...marks]) {
      if (m.type === 'group') {
        visit(m as vega.GroupMark);
        continue;
      }
      const base = m.name ?? '';
      const layer = /^(plot|floor|ceiling)_marks$/.exec(base);
      if (m.type !== 'symbol' || !layer) continue;
      const h = layer[1] === 'plot' ? PLOT_HEIGHT : STRIP;
      marks.push({
        type: 'text',
        name: `${layer[1]}_labels`,
        from: { data: base },
        encode: {
          enter: {
            text: { field: 'datum.label' },
            fontSize: { value: 12 },
            font: { value: FONT },
            fill: { signal: "datum.datum.raymath ? '#8a3200' : '#222'" },
            fontWeight: { signal: "datum.datum.raymath ? 'bold' : 'normal'" },
          },
        },
        transform: [
          {
            type: 'label',
            size: [PLOT_WIDTH, h],
            sort: { field: 'datum.datum.priority' },
            // beside the marker first, then a little further out (still read as its name)
            anchor: [...ANCHORS, ...ANCHORS],
            offset: [3, 3, 3, 3, 2, 2, 2, 2, 10, 10, 10, 10, 8, 8, 8, 8],
            padding: 0,
          },
        ],
      } as unknown as vega.Mark);
    }
  };
  visit(spec as { marks?: vega.Mark[] });
  return spec;
}

/** The Vega spec of a Vega-Lite figure, with the labels added. */
export function compileFigure(spec: vl.TopLevelSpec): vega.Spec {
  return addLabels(vl.compile(spec, { logger: QUIET }).spec);
}

/** Vega-Lite's logger, less its notes on merging the legend of a shared scale (one legend is meant). */
const QUIET = {
  level: 0,
  error(...m: unknown[]) {
    console.error(...m);
    return this;
  },
  warn(...m: unknown[]) {
    if (!/Conflicting legend property/.test(String(m[0]))) console.warn(...m);
    return this;
  },
  info() {
    return this;
  },
  debug() {
    return this;
  },
} as unknown as vega.LoggerInterface;

/** A drawn text, marker or label in figure pixels, read from Vega's scenegraph. */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
  kind: 'text' | 'label' | 'marker';
  text?: string;
  size?: number;
  /** the table number of the marker a label or marker belongs to */
  key?: string;
  /** the panel (mark name) a label or marker sits in */
  mark?: string;
}

/** A rendered figure: its SVG, size and every visible text and marker of the scenegraph. */
export interface Figure {
  name: string;
  svg: string;
  width: number;
  height: number;
  boxes: Box[];
}

interface SceneItem {
  x?: number;
  y?: number;
  bounds?: { x1: number; y1: number; x2: number; y2: number };
  text?: string | string[];
  fontSize?: number;
  opacity?: number;
  fillOpacity?: number;
  datum?: { key?: string; datum?: { key?: string } };
  items?: SceneItem[];
  marktype?: string;
  name?: string;
  role?: string;
}

/** Every visible text and symbol of a scenegraph, in figure pixels. */
function sceneBoxes(root: SceneItem): Box[] {
  const out: Box[] = [];
  const walk = (node: SceneItem, dx: number, dy: number, mark?: SceneItem): void => {
    if (node.marktype !== undefined) {
      for (const it of node.items ?? []) walk(it, dx, dy, node);
      return;
    }
    if (mark?.marktype === 'group') {
      for (const m of node.items ?? []) walk(m, dx + (node.x ?? 0), dy + (node.y ?? 0));
      return;
    }
    const b = node.bounds;
    if (!b || !mark || node.opacity === 0 || node.fillOpacity === 0 || !(b.x2 > b.x1)) return;
    const box = { x: dx + b.x1, y: dy + b.y1, w: b.x2 - b.x1, h: b.y2 - b.y1 };
    if (mark.marktype === 'text') {
      const text = Array.isArray(node.text) ? node.text.join(' ') : String(node.text ?? '');
      if (!text) return;
      const label = /_labels$/.test(mark.name ?? '');
      out.push({ ...box, kind: label ? 'label' : 'text', text, size: node.fontSize ?? 11, key: label ? node.datum?.datum?.key : undefined, mark: mark.name });
    } else if (mark.marktype === 'symbol' && /^(plot|floor|ceiling)_marks$/.test(mark.name ?? '')) {
      out.push({ ...box, kind: 'marker', key: node.datum?.key, mark: mark.name });
    }
  };
  walk(root, 0, 0);
  return out;
}

/**
 * Vega's SVG without what only a live page uses (ARIA roles and classes, pointer events, empty
 * background paths) and with coordinates to 0.01 px: the same drawing in about half the bytes.
 */
function compactSvg(svg: string): string {
  return svg.replace(/<[^>]*>/g, (tag) =>
    tag
      .replace(/ (?:aria-[a-z]+|role|class)="[^"]*"/g, '')
      .replace(/ pointer-events="none"| opacity="1"/g, '')
      .replace(/(\d+\.\d\d)\d+/g, '$1')
      .replace(/^<path d="M0,0h0v0h0Z"\/>$/, ''),
  );
}

/** Renders a Vega-Lite spec to SVG text in Node, with the scenegraph's boxes. */
export async function renderFigure(name: string, spec: vl.TopLevelSpec): Promise<Figure> {
  const view = new vega.View(vega.parse(compileFigure(spec)), { renderer: 'none' });
  await view.runAsync();
  const t = (spec as { title?: string | { text?: string } }).title;
  const title = typeof t === 'string' ? t : (t?.text ?? name);
  const svg = compactSvg(await view.toSVG()).replace(/^(<svg[^>]*>)/, `$1<title>${title.replace(/&/g, '&amp;').replace(/</g, '&lt;')}</title>`);
  const boxes = sceneBoxes((view.scenegraph() as unknown as { root: SceneItem }).root);
  const [ox, oy] = view.origin();
  const fig = { name, svg, width: view.width() + 0, height: 0, boxes: boxes.map((b) => ({ ...b, x: b.x + ox, y: b.y + oy })) };
  const m = /<svg[^>]*width="([\d.]+)" height="([\d.]+)"/.exec(svg);
  fig.width = Number(m?.[1] ?? 0);
  fig.height = Number(m?.[2] ?? 0);
  view.finalize();
  return fig;
}

const overlaps = (a: Box, b: Box): boolean => a.x < b.x + b.w - 0.5 && b.x < a.x + a.w - 0.5 && a.y < b.y + b.h - 0.5 && b.y < a.y + a.h - 0.5;

/**
 * The points of `fig` whose label is missing, or touches a marker or another text (the label
 * transform tests a coarse bitmap; this is the scenegraph's exact boxes, as the legibility test reads them).
 */
function unplaced(fig: Figure, fallback: Fallback): string[] {
  const texts = fig.boxes.filter((b) => b.kind !== 'marker');
  const markers = fig.boxes.filter((b) => b.kind === 'marker');
  const bad = new Set<string>();
  for (const m of markers) if (!fig.boxes.some((b) => b.kind === 'label' && b.key === m.key)) bad.add(m.key!);
  for (const l of fig.boxes.filter((b) => b.kind === 'label'))
    if (markers.some((m) => overlaps(l, m)) || texts.some((t) => t !== l && overlaps(l, t))) bad.add(l.key!);
  return [...bad].filter((k) => fallback.get(k) !== 'none');
}

/**
 * Renders a scatter until every label is clear: a name that found no room becomes its table
 * number, a number that found none goes (the table lists every point). At most three renderings.
 */
async function settle(name: string, make: (f: Fallback) => vl.TopLevelSpec): Promise<{ figure: Figure; fallback: Fallback }> {
  const fallback = new Map<string, 'number' | 'none'>();
  let figure = await renderFigure(name, make(fallback));
  for (let round = 0; round < 3; round++) {
    const bad = unplaced(figure, fallback);
    if (!bad.length) break;
    for (const k of bad) fallback.set(k, fallback.has(k) ? 'none' : 'number');
    figure = await renderFigure(name, make(fallback));
  }
  return { figure, fallback };
}

/** The specs of every figure by file name: the overview, one per family, then the line figures. */
export function figureSpecs(results: Results, interactive = false): { name: string; spec: vl.TopLevelSpec; make?: (short: Fallback) => vl.TopLevelSpec }[] {
  const families = chartFamilies(results).filter((f) => chartRows(results).some((r) => r.family === f));
  const overview = (short: Fallback) => overviewSpec(results, interactive, short);
  return [
    { name: 'overview', spec: overview(new Map()), make: overview },
    ...families.map((f) => {
      const make = (short: Fallback) => familySpec(results, f, interactive, short);
      return { name: familySlug(f), spec: make(new Map()), make };
    }),
    ...Object.values(results.figures ?? {})
      .flat()
      .map((fig) => ({ name: fig.id, spec: lineChartSpec(fig, interactive) })),
  ];
}

/** Every figure rendered: the overview first, then one per family, then the line figures. */
export async function allFigures(results: Results): Promise<Figure[]> {
  const out: Figure[] = [];
  for (const f of figureSpecs(results)) out.push(f.make ? (await settle(f.name, f.make)).figure : await renderFigure(f.name, f.spec));
  return out;
}

/**
 * The figures of the docs site: the same specs with tooltips of the exact figures, compiled to
 * Vega (labels included), with the fallbacks the static rendering settled on. By file name.
 */
export async function siteFigures(results: Results): Promise<Map<string, vega.Spec>> {
  const out = new Map<string, vega.Spec>();
  const interactive = new Map(figureSpecs(results, true).map((f) => [f.name, f]));
  for (const f of figureSpecs(results)) {
    const g = interactive.get(f.name)!;
    out.set(f.name, compileFigure(f.make && g.make ? g.make((await settle(f.name, f.make)).fallback) : g.spec));
  }
  return out;
}
