import { describe, expect, it } from 'vitest';
import * as aabb from '../../src/geometry/aabb.js';
import { checkContainment, compareToScaled, tightestBox } from '../../oracle/boxexact.js';
import { randomProjective, tightBoxCases } from '../../oracle/box.js';
import { nextDownF32, nextUpF32 } from '../../oracle/ulp.js';
import { Rng } from '../../oracle/rng.js';
import { report } from '../../oracle/report.js';

interface BoxIn { min: ArrayLike<number>; max: ArrayLike<number> }

/**
 * Faces of `stored` (0..2 minimum, 3..5 maximum) that do not contain the exact image of `box`
 * under the affine `m`, or that could move inward by one float32 and still contain it.
 */
function notTightest(stored: BoxIn, box: BoxIn, m: ArrayLike<number>): number[] {
  const r = checkContainment(stored, box, m);
  if (r.exactMin === undefined || r.exactMax === undefined || r.scale === undefined) throw new Error('an affine case has an exact box');
  const bad: number[] = [];
  for (let k = 0; k < 3; k++) {
    const lo = stored.min[k], hi = stored.max[k], a = r.exactMin[k], b = r.exactMax[k];
    if (Number.isNaN(lo) || !(compareToScaled(lo, a, r.scale) <= 0 && compareToScaled(nextUpF32(lo), a, r.scale) > 0)) bad.push(k);
    if (Number.isNaN(hi) || !(compareToScaled(hi, b, r.scale) >= 0 && compareToScaled(nextDownF32(hi), b, r.scale) < 0)) bad.push(3 + k);
  }
  return bad;
}

const identity = Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
const f32Box = (lo: ArrayLike<number>, hi: ArrayLike<number>) => ({ min: Float32Array.from(lo), max: Float32Array.from(hi) });

describe('aabb.transform into float32 is the tightest conservative box (exact rational oracle)', { timeout: 120_000 }, () => {
  const all = tightBoxCases(1701, 18000);

  it('every face contains the exact image and no face can move inward by one float32, over 1.8·10^4 boxes in nine regimes', () => {
    const out = { min: new Float32Array(3), max: new Float32Array(3) };
    const failing = new Map<string, number>();
    let faces = 0;
    for (const { regime, box, m } of all) {
      aabb.transform(out, box, m);
      const bad = notTightest(out, box, m);
      faces += bad.length;
      if (bad.length > 0) failing.set(regime, (failing.get(regime) ?? 0) + 1);
    }
    expect(Object.fromEntries(failing)).toEqual({});
    expect(faces).toBe(0);
    report({ module: 'aabb', fn: 'transform', inputs: '1.8·10^4 float32 boxes × affine float32 matrices (nine regimes, adversarial included)',
      metric: 'faces not the tightest float32 bound of the exact image (exact rational oracle)', worst: faces, samples: 6 * all.length, bound: 0 });
  });

  it('the regimes reach the cold paths: bounds beyond the float32 range, subnormal bounds, cancelled sums', () => {
    const out = { min: new Float32Array(3), max: new Float32Array(3) };
    let beyond = 0, subnormal = 0, zero = 0;
    for (const { box, m } of all) {
      aabb.transform(out, box, m);
      for (let k = 0; k < 3; k++) {
        for (const v of [out.min[k], out.max[k]]) {
          if (Math.abs(v) >= 3.4028234663852886e38) beyond++;
          else if (v !== 0 && Math.abs(v) < 2 ** -126) subnormal++;
          else if (v === 0) zero++;
        }
      }
    }
    expect(beyond).toBeGreaterThan(100);
    expect(subnormal).toBeGreaterThan(100);
    expect(zero).toBeGreaterThan(10);
  });

  it('an exact map (identity, signed axis permutation, power-of-2 scale, integer translation) returns the image exactly', () => {
    let differ = 0;
    const out = { min: new Float32Array(3), max: new Float32Array(3) };
    for (const { box, m } of all.filter((c) => c.regime === 'exact maps')) {
      aabb.transform(out, box, m);
      for (let r = 0; r < 3; r++) {
        // the one non-zero entry of row r
        const c = [0, 1, 2].find((j) => m[4 * j + r] !== 0)!;
        const k = m[4 * c + r], a = k * box.min[c] + m[12 + r], b = k * box.max[c] + m[12 + r];
        if (out.min[r] !== Math.min(a, b) || out.max[r] !== Math.max(a, b)) differ++;
      }
    }
    expect(differ).toBe(0);
  });

  it('[−1, 1]³ under the identity stays [−1, 1]³, ten times over; any box is a fixed point of the identity', () => {
    const b = f32Box([-1, -1, -1], [1, 1, 1]);
    for (let i = 0; i < 10; i++) aabb.transform(b, b, identity);
    expect([...b.min, ...b.max]).toEqual([-1, -1, -1, 1, 1, 1]);
    const out = { min: new Float32Array(3), max: new Float32Array(3) };
    let moved = 0;
    for (const { box } of all) {
      aabb.transform(out, box, identity);
      for (let k = 0; k < 3; k++) if (!Object.is(out.min[k], box.min[k]) && !(out.min[k] === 0 && box.min[k] === 0)) moved++;
      for (let k = 0; k < 3; k++) if (!Object.is(out.max[k], box.max[k]) && !(out.max[k] === 0 && box.max[k] === 0)) moved++;
    }
    expect(moved).toBe(0);
  });

  it('a cyclic axis permutation applied three times returns the box (no growth)', () => {
    const P = Float32Array.of(0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1);
    const rng = new Rng(5);
    for (let i = 0; i < 100; i++) {
      const lo = [rng.range(-9, 0), rng.range(-9, 0), rng.range(-9, 0)], hi = [rng.range(0, 9), rng.range(0, 9), rng.range(0, 9)];
      const b = f32Box(lo, hi), want = [...b.min, ...b.max];
      for (let k = 0; k < 3; k++) aabb.transform(b, b, P);
      expect([...b.min, ...b.max]).toEqual(want);
    }
  });

  it('transforming a transformed box (in place of the original) is again the tightest box of its image', () => {
    for (const c of all.filter((x) => x.regime === 'rotation·scale' || x.regime === 'near ±2^k').slice(0, 400)) {
      const out = { min: new Float32Array(3), max: new Float32Array(3) };
      aabb.transform(out, c.box, c.m);
      expect(notTightest(out, c.box, c.m)).toEqual([]);
      const twice = { min: new Float32Array(3), max: new Float32Array(3) };
      aabb.transform(twice, out, c.m);
      expect(notTightest(twice, out, c.m)).toEqual([]);
    }
  });
});

describe("the benchmark's oracle tightestBox (exact corners, one directed rounding each)", () => {
  it('equals aabb.transform on affine float32 cases (two independent checks of the same box)', () => {
    const out = { min: new Float32Array(3), max: new Float32Array(3) };
    let differ = 0;
    for (const { box, m } of tightBoxCases(1704, 1800)) {
      aabb.transform(out, box, m);
      const t = tightestBox(box, m);
      for (let k = 0; k < 3; k++) if (out.min[k] !== t.min[k] || out.max[k] !== t.max[k]) differ++;
    }
    expect(differ).toBe(0);
  });

  it('on projective cases contains the exact image, and each face moved inward by one float32 does not', () => {
    const rng = new Rng(1705);
    let bounded = 0, bad = 0;
    for (let i = 0; i < 300; i++) {
      const m = randomProjective(rng);
      const c = [rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3)];
      const box = f32Box(c.map((v) => v - rng.range(0.01, 2)), c.map((v) => v + rng.range(0.01, 2)));
      const t = tightestBox(box, m);
      if (t.min[0] === -Infinity) continue;
      bounded++;
      if (checkContainment(t, box, m).failures.length > 0) bad++;
      for (let k = 0; k < 6; k++) {
        const inner = { min: [...t.min], max: [...t.max] };
        if (k < 3) inner.min[k] = nextUpF32(inner.min[k]);
        else inner.max[k - 3] = nextDownF32(inner.max[k - 3]);
        if (!checkContainment(inner, box, m).failures.includes(k)) bad++;
      }
    }
    expect(bounded).toBeGreaterThan(50);
    expect(bad).toBe(0);
  });
});

describe('float32 storage elsewhere keeps the conservative bound', () => {
  it('double inputs (not float32 values) into a float32 out contain the exact image', () => {
    const rng = new Rng(77);
    let failures = 0;
    for (let i = 0; i < 2000; i++) {
      const m = new Float64Array(16);
      for (let c = 0; c < 4; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = rng.range(-3, 3) * (i % 3 === 0 ? 1e30 : 1);
      m[15] = 1;
      if (i % 4 === 0) m[12] = -(m[0] * 1.1 + m[4] * 2.2 + m[8] * 3.3); // a cancelled bound
      const box = { min: Float64Array.of(1.1, 2.2, 3.3), max: Float64Array.of(1.1 + rng.next(), 2.2 + rng.next(), 3.3) };
      const out = { min: new Float32Array(3), max: new Float32Array(3) };
      aabb.transform(out, box, m);
      if (checkContainment(out, box, m).failures.length > 0) failures++;
    }
    expect(failures).toBe(0);
  });
});
