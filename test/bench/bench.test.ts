/**
 * The benchmark's accuracy half measures what it claims: errors come from the oracles of
 * oracle/, broken methods score large errors, NaN is counted rather than hidden, and the
 * chart and stability report are built from the measured rows. Small input sets (fast).
 */
import { describe, expect, it } from 'vitest';
import { Rng } from '../../oracle/rng.js';
import { frisvadBasis as oracleFrisvad, orthonormalityError } from '../../oracle/vec3.js';
import { basisFamily, basisRegimes } from '../../bench/basis.js';
import { normalFamily } from '../../bench/normal.js';
import { mat4Family } from '../../bench/mat4.js';
import { quatFamily, interpError } from '../../bench/quat.js';
import { aabbFamily, oneRayScene, readRayBoxInputs, slabOnData, slabUnpadded, slabWithPad } from '../../bench/aabb.js';
import { AABB, intersectRay, intersectRayInverse, RAY_FAR_PAD } from '../../src/geometry/aabb.js';
import { Ray } from '../../src/geometry/ray.js';
import { grazingCases } from '../../oracle/raybox.js';
import { intersectRayBoxes } from '../../src/kernels/batch.js';
import { obbFamily } from '../../bench/obb.js';
import { slerpRef } from '../../oracle/quat.js';
import { Errors, Rate, type Accuracy } from '../../bench/stats.js';
import { chartRows, paretoFront } from '../../bench/chart.js';
import { stabilityMarkdown, cell } from '../../bench/stability.js';
import type { Results } from '../../bench/report.js';

const OPTS = { n: 200, seed: 1 };

/** Boxes and rays where the slab tests' special cases live: flat boxes, ±0 and NaN components, infinite or NaN tMax. */
const degenerateBoxes: [number[], number[]][] = [[[0, 0, 0], [1, 1, 1]], [[-1, -2, -3], [1, 2, 3]], [[0, 0, 0], [0, 1, 1]], [[2, 2, 2], [2, 2, 2]]];
const degenerateRays: [number[], number[], number][] = [];
for (const o of [[0.5, 0.5, -1], [0.5, 0.5, 0.5], [0, 0, -1], [1, 1, 5], [2, 2, 0], [NaN, 0.5, -1], [0.5, Infinity, -1]]) {
  for (const d of [[0, 0, 1], [-0, 0, 1], [0, -0, -1], [1, 1, 1], [-1, 0, 0], [0, 0, 0], [NaN, 0, 1], [1e-30, -1e-30, 1]]) {
    for (const tMax of [Infinity, 10, 0, NaN]) degenerateRays.push([o, d, tMax]);
  }
}

function row(rows: Accuracy[], method: string, regime: string): Accuracy {
  const r = rows.find((a) => a.method === method && a.regime === regime);
  if (!r) throw new Error(`no row ${method} / ${regime}`);
  return r;
}

describe('error bookkeeping', () => {
  it('counts NaN and Infinity as non-finite, keeps them out of max and puts them last in the quantiles', () => {
    const e = new Errors();
    for (let i = 0; i < 998; i++) e.add(i / 1000);
    e.add(NaN);
    e.add(Infinity);
    expect(e.samples).toBe(1000);
    expect(e.nonFinite).toBe(2);
    expect(e.max).toBe(0.997);
    expect(e.quantile(0.999)).toBe(Infinity);
    expect(e.quantile(0.5)).toBe(0.499);
  });
  it('a predicate rate is wrong answers over samples', () => {
    const r = new Rate();
    for (let i = 0; i < 40; i++) r.add(i % 8 !== 0);
    expect(r.summary('f', 'm', 'l', 'r', 'false-result rate')).toMatchObject({ max: 5 / 40, wrong: 5, samples: 40 });
  });
});

describe('accuracy numbers come from the oracles', () => {
  const basis = basisFamily.accuracy(OPTS);

  it('the recorded basis errors equal a recomputation with oracle/vec3.ts', () => {
    const regimes = basisRegimes(new Rng(OPTS.seed + 1), OPTS.n);
    for (const [regime, inputs] of regimes) {
      let worst = 0;
      for (const n of inputs) {
        const [b, c] = oracleFrisvad(n);
        worst = Math.max(worst, orthonormalityError(n, Float32Array.from(b), Float32Array.from(c)));
      }
      expect(row(basis, 'Frisvad 2012', regime).max, regime).toBe(worst);
    }
  });

  it('a broken method scores a large error: Frisvad near the south pole, normals "as a vector"', () => {
    expect(row(basis, 'Frisvad 2012', 'near the south pole (z ≈ −1)').max).toBeGreaterThan(0.5);
    expect(row(basis, 'raymath orthonormalBasis (Duff)', 'near the south pole (z ≈ −1)').max).toBeLessThan(1e-6);
    const normal = normalFamily.accuracy(OPTS);
    expect(row(normal, '"as a vector" (wrong)', 'random affine (non-uniform scale)').max).toBeGreaterThan(0.1);
    expect(row(normal, 'cofactor without det sign', 'mirror (det < 0)').max).toBeGreaterThan(3);
    expect(row(normal, 'raymath transformNormal (signed cofactor)', 'mirror (det < 0)').max).toBeLessThan(1e-6);
  });

  it('the interpolation metric sees a deliberately wrong slerp (plain lerp, not renormalized, off by t)', () => {
    const rng = new Rng(5);
    const e = new Errors();
    for (let i = 0; i < 100; i++) {
      const a = rng.quat(), b = rng.quat(), t = rng.next();
      const broken = [0, 1, 2, 3].map((k) => a[k] + t * t * (b[k] - a[k]));
      e.add(interpError(broken, slerpRef(a, b, t)));
    }
    expect(e.max).toBeGreaterThan(0.1);
    const q = quatFamily.accuracy({ n: 100, seed: 2 });
    expect(row(q, 'raymath nlerp', 'random').max).toBeGreaterThan(0.01);
    expect(row(q, 'raymath slerp', 'random').max).toBeLessThan(1e-6);
  });

  it('NaN results are counted: gl-matrix normal matrix and wgpu-matrix inverse of singular matrices', () => {
    const normal = normalFamily.accuracy(OPTS);
    expect(row(normal, 'gl-matrix normalFromMat4 (inverse transpose)', 'singular (scale 0, 1, 1)').nonFinite).toBe(OPTS.n);
    const inv = mat4Family.accuracy({ n: 100, seed: 3 }).filter((a) => a.regime === 'singular (a zero column)');
    expect(row(inv, 'wgpu-matrix inverse', 'singular (a zero column)').nonFinite).toBeGreaterThan(0);
    expect(row(inv, 'raymath invert', 'singular (a zero column)').max).toBe(0);
  });

  it('predicates: grazing rays and float32 beams give the unpadded / unfixed variants false results', () => {
    const rays = aabbFamily.accuracy(OPTS).filter((a) => a.family === 'ray–box');
    expect(row(rays, 'raymath intersectRay (padded)', 'grazing rays (edges, corners, faces)').wrong).toBe(0);
    expect(row(rays, 'slab without pad', 'grazing rays (edges, corners, faces)').wrong).toBeGreaterThan(0);
    const obb = obbFamily.accuracy({ n: 600, seed: 4 });
    expect(row(obb, 'raymath intersects', 'float32 beams overlapping 1 %').wrong).toBe(0);
    expect(row(obb, 'three OBB.intersectsOBB', 'float32 beams overlapping 1 %').wrong).toBeGreaterThan(0);
  });
});

describe('the timed ray–box cases compare like with like', () => {
  it('one ray × 64 boxes: the batch kernel, both loops and three hit the same boxes, about half', () => {
    const { one, oneInv, packed, spread, tSpread, tOne } = oneRayScene(new Rng(3));
    const t = new Float32Array(spread.length);
    const hits = intersectRayBoxes(t, one, packed);
    expect(hits).toBeGreaterThan(spread.length / 4);
    expect(hits).toBeLessThan((3 * spread.length) / 4);
    spread.forEach((b, i) => {
      const want = intersectRay(b, one);
      expect(t[i]).toBe(Math.fround(want));
      expect(intersectRayInverse(b, one.origin, oneInv, one.tMax)).toBe(want);
      expect(tOne.intersectsBox(tSpread[i])).toBe(want !== Infinity);
    });
  });
  it('the slab test on AABB.data/Ray.data is intersectRay on the same values, bit for bit', () => {
    for (const c of grazingCases(8, 5000)) {
      const box = new AABB(c.box.min, c.box.max), ray = new Ray(c.ray.origin, c.ray.direction, c.ray.tMax);
      expect(slabOnData(box.data, ray.data)).toBe(intersectRay(box, ray));
    }
  });
  it('the slab test on AABB.data/Ray.data is intersectRay on ±0, NaN and infinite rays and flat boxes', () => {
    let n = 0;
    for (const [lo, hi] of degenerateBoxes) {
      for (const [o, d, tMax] of degenerateRays) {
        const box = new AABB(lo, hi), ray = new Ray([0, 0, 0], [1, 0, 0]);
        box.data.set([...lo, ...hi]);
        ray.data.set([...o, ...d, tMax]);
        expect(slabOnData(box.data, ray.data), `${lo} ${hi} / ${o} ${d} ${tMax}`).toBe(intersectRay(box, ray));
        n++;
      }
    }
    expect(n).toBe(degenerateBoxes.length * degenerateRays.length);
  });
  it('the slab test with the pad as a parameter is intersectRay at RAY_FAR_PAD and slabUnpadded at 1, bit for bit', () => {
    let hits = 0;
    for (const c of grazingCases(9, 5000)) {
      const t = intersectRay(c.box, c.ray);
      if (t !== Infinity) hits++;
      expect(slabWithPad(c.box, c.ray, RAY_FAR_PAD)).toBe(t);
      expect(slabWithPad(c.box, c.ray, 1)).toBe(slabUnpadded(c.box, c.ray));
    }
    expect(hits).toBeGreaterThan(1000);
    for (const [lo, hi] of degenerateBoxes) {
      for (const [o, d, tMax] of degenerateRays) {
        const box = { min: Float32Array.from(lo), max: Float32Array.from(hi) }, ray = { origin: Float32Array.from(o), direction: Float32Array.from(d), tMax };
        expect(slabWithPad(box, ray, 1), `${lo} ${hi} / ${o} ${d} ${tMax}`).toBe(slabUnpadded(box, ray));
      }
    }
  });
  it('the input-read floor reads the values the slab test reads', () => {
    const box = { min: Float32Array.of(1, 2, 3), max: Float32Array.of(4, 5, 6) };
    const ray = { origin: Float32Array.of(7, 8, 9), direction: Float32Array.of(10, 11, 12), tMax: 13 };
    expect(readRayBoxInputs(box, ray)).toBe(91);
  });
});

describe('chart and stability report are built from the measured rows', () => {
  const accuracy: Accuracy[] = [
    { family: 'F', method: 'fast', lib: 'raymath', regime: 'r1', metric: 'ulps', samples: 10, max: 0, p999: 0, nonFinite: 0 },
    { family: 'F', method: 'slow', lib: 'three', regime: 'r1', metric: 'ulps', samples: 10, max: 2, p999: 1, nonFinite: 0 },
    { family: 'F', method: 'nan', lib: 'gl-matrix', regime: 'r1', metric: 'ulps', samples: 10, max: 1, p999: Infinity, nonFinite: 3 },
  ];
  const results: Results = {
    machine: { os: 'x', cpu: 'y', cores: 2, node: 'v20', date: '2026-01-01T00:00:00Z' },
    mode: 'quick',
    timing: { runs: 3, minCpuMs: 1, unit: 'ns' },
    speed: [
      { op: 'op', method: 'fast', lib: 'raymath', runs: [1, 1, 1], median: 1, min: 1, spread: 0 },
      { op: 'op', method: 'slow', lib: 'three', runs: [5, 5, 5], median: 5, min: 5, spread: 0 },
      { op: 'op', method: 'nan', lib: 'gl-matrix', runs: [2, 2, 2], median: 2, min: 2, spread: 0 },
    ],
    targets: [],
    accuracy,
    chart: ['fast', 'slow', 'nan'].map((m) => ({ family: 'F', method: m,
      time: { op: 'op', lib: accuracy.find((a) => a.method === m)!.lib as any, method: m } })),
  };

  it('the Pareto front is the set of non-dominated points', () => {
    expect(paretoFront([{ time: 1, error: 5 }, { time: 2, error: 1 }, { time: 3, error: 3 }, { time: 1, error: 5 }])).toEqual([true, true, false, true]);
  });

  it('zero errors go to a labelled floor, NaN to a labelled ceiling, times from the speed cases', () => {
    const rows = chartRows(results);
    const by = (m: string) => rows.find((r) => r.method === m)!;
    expect(by('fast').time).toBe(1);
    expect(by('fast').band).toBe('floor');
    expect(by('slow').band).toBe('value');
    expect(by('fast').label).toContain('exact');
    expect(by('nan').band).toBe('ceiling');
    expect(by('nan').label).toContain('3 NaN');
    expect(by('fast').pareto).toBe(true);
    expect(by('slow').pareto).toBe(false);
  });

  it('stability.md cells show the measured max, p99.9 and NaN counts', () => {
    expect(cell(accuracy[1])).toBe('2 (1)');
    expect(cell(accuracy[2])).toContain('3 NaN/∞');
    const md = stabilityMarkdown(results);
    expect(md).toContain('| fast | 0 |');
    expect(md).toContain('Generated by `npm run bench`');
  });
});
