/**
 * The depth family measures what it claims: the resolution is the width of one stored depth step
 * (checked against the derivative of the depth mapping), reverse-Z is flat and forward-Z grows
 * like z, the broken unprojection scores large errors, and the figure is self-describing and
 * drawn with readable text.
 */
import { describe, expect, it } from 'vitest';
import { NEAR, FAR, depthConventions, depthFigure, depthFamily, ordered, resolution, storedDepth } from '../../bench/depth.js';
import { lineChartSpec } from '../../bench/figure.js';
import { renderFigure } from '../../bench/chart.js';
import { ndcDepth64 } from '../../oracle/camera.js';

const conv = depthConventions();
const byName = (s: string) => conv.find((c) => c.name.startsWith(s))!;

describe('depth precision', () => {
  it('stored depth follows the depth oracle to float32 rounding, and orders monotonically', () => {
    for (const c of conv) {
      const depth = c.reversed ? 'reverseZ' : 'ZO';
      const far = c.name.includes('infinite') ? Infinity : FAR;
      let prev = storedDepth(c, NEAR);
      for (let k = 1; k <= 600; k++) {
        const z = NEAR * Math.pow(10, k / 100);
        const d = storedDepth(c, z);
        const want = ndcDepth64(depth, NEAR, far, z);
        // the float32 matrix's own rounding (relative 2^-24 per entry, before the cancellation) and one step
        const tol = c.storage === 'float32' ? 3e-7 : 3 / 16777215;
        expect(Math.abs((c.storage === 'float32' ? d : d / 16777215) - want), `${c.name} at ${z}`).toBeLessThanOrEqual(tol);
        expect(c.reversed ? d <= prev : d >= prev, `${c.name} monotone at ${z}`).toBe(true);
        prev = d;
      }
    }
  });

  it('the resolution is one stored step over the slope of the depth mapping (forward-Z, z = 10)', () => {
    const c = byName('0..1 (perspectiveZO), float32');
    const z = 10;
    // D(z) = f/(f − n)·(1 − n/z), D' = f·n/((f − n)·z²); D ∈ [0.5, 1) has float32 step 2^-24
    const slope = (FAR * NEAR) / ((FAR - NEAR) * z * z);
    const ratio = resolution(c, z) / (2 ** -24 / slope);
    expect(ratio).toBeGreaterThan(0.5);
    expect(ratio).toBeLessThan(2);
    // two surfaces a little more than one step apart are ordered
    expect(ordered(c, z, z + 1.01 * resolution(c, z))).toBe(true);
  });

  it('reverse-Z infinite is flat near 1e-7·z; forward-Z grows like z', () => {
    const fig = depthFigure();
    const series = (name: string) => fig.series.find((s) => s.name.startsWith(name))!.points;
    for (const p of series('reverse-Z, infinite')) expect(p.y).toBeLessThan(2.5e-7);
    const fwd = series('0..1 (perspectiveZO), float32');
    const at = (z: number) => fwd.find((p) => Math.abs(Math.log10(p.x / z)) < 1e-9)!.y;
    expect(at(1000) / at(10)).toBeGreaterThan(50);
    expect(at(1000)).toBeGreaterThan(1e-4);
  });

  it('the figure is self-describing and drawn with text of 12 px or more', async () => {
    const fig = depthFigure();
    expect(fig.x.title.length && fig.x.unit.length && fig.y.title.length).toBeTruthy();
    expect(fig.series.length).toBe(conv.length);
    for (const s of fig.series) for (const p of s.points) expect(Number.isFinite(p.x) && p.y > 0 && Number.isFinite(p.y)).toBe(true);
    const { svg } = await renderFigure(fig.id, lineChartSpec(fig));
    const sizes = [...svg.matchAll(/font-size="(\d+(?:\.\d+)?)px"/g)].map((m) => Number(m[1]));
    expect(sizes.length).toBeGreaterThan(10);
    expect(Math.min(...sizes)).toBeGreaterThanOrEqual(12);
  });
});

describe('picking ray accuracy rows', () => {
  const rows = depthFamily.accuracy({ n: 400, seed: 1 }).filter((a) => a.family === 'picking ray');
  it('the naive gl-matrix unprojection fails at an infinite far plane; fromNDC does not', () => {
    for (const depth of ['NO', 'ZO', 'reverseZ']) {
      const regime = `${depth}, infinite far`;
      const naive = rows.find((a) => a.lib === 'gl-matrix' && a.regime === regime)!;
      expect(naive.max > 1 || naive.nonFinite > 0).toBe(true);
      const ours = rows.find((a) => a.method === 'raymath invert + fromNDC' && a.regime === regime)!;
      expect(ours.nonFinite).toBe(0);
      expect(ours.max).toBeLessThan(2e-4);
    }
    // far/near up to 10^5 (the far plane stays finite for fromNDC's float32-inverse rule)
    for (const a of rows.filter((r) => r.method === 'raymath invert (Float64Array) + fromNDC' && !r.regime.includes('near 0.0'))) {
      expect(a.nonFinite).toBe(0);
      expect(a.max).toBeLessThan(3e-7);
    }
  });

  it('fromCamera is within 3e-7 rad in every regime; the classes path is the float32 inverse, 100× worse on cameras with near 0.01–0.1 and ' +
    'narrow off-axis views', () => {
    const of = (method: string) => rows.filter((a) => a.method === method);
    const camera = of('raymath fromCamera'), classes = of('raymath Mat4 multiply + Mat4 invert + fromNDC (classes path)');
    expect(camera.length).toBe(18);
    for (const a of camera) {
      expect(a.nonFinite, a.regime).toBe(0);
      expect(a.max, a.regime).toBeLessThan(3e-7);
    }
    // Mat4's multiply and invert are the free functions: the classes path is the float32 pipeline, bit for bit
    const f32 = of('raymath invert + fromNDC');
    expect(classes.map((a) => [a.regime, a.max])).toEqual(f32.map((a) => [a.regime, a.max]));
    const worst = (rs: typeof rows) => Math.max(...rs.filter((a) => a.regime.includes('near 0.0')).map((a) => a.max));
    expect(worst(classes)).toBeGreaterThan(100 * worst(camera));
    // a Float64Array inverse through fromNDC takes a far plane beyond ~2^22 near distances for infinite
    expect(worst(of('raymath invert (Float64Array) + fromNDC'))).toBeGreaterThan(100 * worst(camera));
  });
});
