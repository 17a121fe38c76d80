import { describe, expect, it } from 'vitest';
import * as aabb from '../../src/geometry/aabb.js';
import { AABB } from '../../src/geometry/aabb.js';
import { Ray } from '../../src/geometry/ray.js';
import { transformBox8, randomAffine, randomProjective, perspective64, multiply64 } from '../../oracle/box.js';
import { randomBox } from '../../oracle/raybox.js';
import { Rng } from '../../oracle/rng.js';
import { Worst } from '../oracle/assert.js';
import { ulpError } from '../../oracle/ulp.js';
import { report } from '../../oracle/report.js';
import { checkContainment, exactRayHitsScaledBox, unscale2 } from '../../oracle/boxexact.js';
import * as batch from '../../src/kernels/batch.js';

const translation = (x: number, y: number, z: number) => Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1);
const arr = (v: ArrayLike<number>) => Array.from(v);

/** The float32 just below / above `x` (a float32). */
const f32 = new Float32Array(1), i32 = new Int32Array(f32.buffer);
function step(x: number, up: boolean): number {
  if (x === 0) return up ? 1.401298464324817e-45 : -1.401298464324817e-45;
  f32[0] = x;
  i32[0] += (x > 0) === up ? 1 : -1;
  return f32[0];
}
const below = (x: number) => step(x, false), above = (x: number) => step(x, true);
/** A { min, max } box of doubles (aabb.transform keeps the double bound in it). */
const box64 = () => ({ min: new Float64Array(3), max: new Float64Array(3) });

/** Worst float32 ulp distance between a stored box and the float64 8-corner box. */
function boxUlps(got: AABB, want: { min: number[]; max: number[] }): number {
  let w = 0;
  for (let k = 0; k < 3; k++) {
    w = Math.max(w, ulpError(got.min[k], Math.fround(want.min[k])), ulpError(got.max[k], Math.fround(want.max[k])));
  }
  return w;
}

describe('AABB class', () => {
  it('new AABB() is the empty box: min = +Infinity, max = −Infinity', () => {
    const b = new AABB();
    expect(arr(b.min)).toEqual([Infinity, Infinity, Infinity]);
    expect(arr(b.max)).toEqual([-Infinity, -Infinity, -Infinity]);
    expect(b.isEmpty()).toBe(true);
    expect(aabb.create().isEmpty()).toBe(true);
  });

  it('min and max are views of one Float32Array of 6, and the constructor copies', () => {
    const lo = [1, 2, 3], hi = [4, 5, 6];
    const b = new AABB(lo, hi);
    lo[0] = 100;
    expect(arr(b.data)).toEqual([1, 2, 3, 4, 5, 6]);
    b.max[1] = 7;
    expect(b.data[4]).toBe(7);
    expect(b.min.buffer).toBe(b.data.buffer);
    expect(b.max.buffer).toBe(b.data.buffer);
    expect(b.min.length).toBe(3);
  });

  it('validates its arguments', () => {
    expect(() => new AABB([0, 0], [1, 1, 1])).toThrow(RangeError);
    expect(() => new AABB([0, 0, 0], [1, 1, 1, 1])).toThrow(/max must have 3 elements, got 4/);
    expect(() => new AABB([0, NaN, 0], [1, 1, 1])).toThrow(TypeError);
    expect(() => new AABB([0, 0, 0], ['1', 1, 1] as unknown as number[])).toThrow(TypeError);
    expect(() => new AABB([0, 0, 0])).toThrow(TypeError);
    expect(new AABB([-Infinity, 0, 0], [Infinity, 1, 1]).isEmpty()).toBe(false);
  });

  it('methods forward to the free functions and chain', () => {
    const b = new AABB().expandByPoint([1, 2, 3]).expandByPoint([-1, 0, 5]).union({ min: [0, -4, 0], max: [0, 0, 0] });
    expect(arr(b.min)).toEqual([-1, -4, 0]);
    expect(arr(b.max)).toEqual([1, 2, 5]);
    expect(b.containsPoint([0, 0, 0])).toBe(true);
    expect(b.intersects(new AABB([1, 2, 5], [9, 9, 9]))).toBe(true);
    expect(arr(b.center())).toEqual([0, -1, 2.5]);
    expect(arr(b.extents())).toEqual([1, 3, 2.5]);
    expect(b.surfaceArea()).toBe(2 * (2 * 6 + 6 * 5 + 5 * 2));
    // −1 + 1 is exact, but the bound only knows its error is below γ(5)·2: min lands just below 0
    const moved = b.clone().transform(translation(1, 1, 1)).min[0];
    expect(moved <= 0 && moved > -1e-14).toBe(true);
    expect(b.intersectRay(new Ray([-3, 0, 1], [1, 0, 0]))).toBe(2);
    expect(AABB.fromPoints([[0, 1, 2], [3, -1, 0]]).max[0]).toBe(3);
  });
});

describe('aabb.transform', () => {
  it("gives the chapter's example, [1,1,1]..[2,2,2], exactly in doubles and in float32 (an exact bound is not padded)", () => {
    const out64 = aabb.transform(box64(), { min: [0, 0, 0], max: [1, 1, 1] }, translation(1, 1, 1));
    expect(arr(out64.min)).toEqual([1, 1, 1]);
    expect(arr(out64.max)).toEqual([2, 2, 2]);
    const out = aabb.transform(new AABB(), { min: [0, 0, 0], max: [1, 1, 1] }, translation(1, 1, 1));
    expect(arr(out.min)).toEqual([1, 1, 1]);
    expect(arr(out.max)).toEqual([2, 2, 2]);
    // a translation of 0.1 (float32): 1 + 0.1 is not a float32, each bound is its float32 neighbour outside
    const t = translation(Math.fround(0.1), 0, 0);
    const o = aabb.transform(new AABB(), { min: [1, 0, 0], max: [1, 0, 0] }, t);
    const e = 1 + Math.fround(0.1), g = Math.fround(e); // e exact in double
    expect(g).not.toBe(e);
    expect(o.min[0]).toBe(g < e ? g : below(g));
    expect(o.max[0]).toBe(g > e ? g : above(g));
  });

  it('into a Float64Array equals the float64 eight-corner box bit for bit (affine, mirrors included)', () => {
    const rng = new Rng(11);
    let mirrors = 0, diffs = 0;
    const out = box64();
    for (let i = 0; i < 20000; i++) {
      const mirror = i % 2 === 1;
      const m = randomAffine(rng, mirror);
      const box = randomBox(rng, 20, -3, 2);
      const want = transformBox8(box, m);
      aabb.transform(out, box, m);
      if (mirror) mirrors++;
      for (let k = 0; k < 3; k++) if (!Object.is(out.min[k], want.min[k]) || !Object.is(out.max[k], want.max[k])) diffs++;
    }
    expect(mirrors).toBe(10000);
    expect(diffs).toBe(0);
  });

  it('into a Float32Array contains the float64 eight-corner box and is at most 2 float32 steps wider', () => {
    const rng = new Rng(11);
    const worst = new Worst<unknown>();
    const out = new AABB();
    for (let i = 0; i < 20000; i++) {
      const m = randomAffine(rng, i % 2 === 1);
      const box = randomBox(rng, 20, -3, 2);
      const want = transformBox8(box, m);
      aabb.transform(out, box, m);
      for (let k = 0; k < 3; k++) {
        if (!(out.min[k] <= want.min[k] && out.max[k] >= want.max[k])) expect.fail(`axis ${k} of case ${i} does not contain the double box`);
      }
      worst.add(boxUlps(out, want), { box, m });
    }
    worst.expectAtMost(2, 'affine box transform, outward float32 vs float64 8 corners (float32 ulps)');
    report({ module: 'aabb', fn: 'transform', inputs: '2·10^4 random affine (half mirrored) × random boxes',
      metric: 'float32 ulps outside the float64 8-corner box (outward rounding)', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('into a Float64Array equals the float64 eight-corner box for projective matrices (box on one side of w = 0)', () => {
    const rng = new Rng(12);
    let bounded = 0, unbounded = 0, diffs = 0;
    const out = box64();
    for (let i = 0; i < 20000; i++) {
      const m = randomProjective(rng);
      const box = randomBox(rng, 20, -2, 1);
      const want = transformBox8(box, m);
      aabb.transform(out, box, m);
      if (want.unbounded) {
        unbounded++;
        expect(arr(out.min)).toEqual([-Infinity, -Infinity, -Infinity]);
        expect(arr(out.max)).toEqual([Infinity, Infinity, Infinity]);
      } else {
        bounded++;
        for (let k = 0; k < 3; k++) if (!Object.is(out.min[k], want.min[k]) || !Object.is(out.max[k], want.max[k])) diffs++;
      }
    }
    expect(bounded).toBeGreaterThan(5000);
    expect(unbounded).toBeGreaterThan(100);
    expect(diffs).toBe(0);
  });

  it('into a Float32Array contains the projective eight-corner box, within 2 float32 steps', () => {
    const rng = new Rng(12);
    const worst = new Worst<unknown>();
    let bounded = 0;
    const out = new AABB();
    for (let i = 0; i < 20000; i++) {
      const m = randomProjective(rng);
      const box = randomBox(rng, 20, -2, 1);
      const want = transformBox8(box, m);
      aabb.transform(out, box, m);
      if (want.unbounded) {
        expect(out.max[0]).toBe(Infinity);
        continue;
      }
      bounded++;
      for (let k = 0; k < 3; k++) {
        if (!(out.min[k] <= want.min[k] && out.max[k] >= want.max[k])) expect.fail(`axis ${k} of case ${i} does not contain the double box`);
      }
      worst.add(boxUlps(out, want), { box, m });
    }
    worst.expectAtMost(2, 'projective box transform, outward float32 vs float64 8 corners (float32 ulps)');
    report({ module: 'aabb', fn: 'transform', inputs: `2·10^4 perspective·view × random boxes (${bounded} bounded)`,
      metric: 'float32 ulps outside the float64 8-corner box (outward rounding)', worst: worst.value, samples: worst.count, bound: 2,
      note: 'boxes reaching w = 0 give the infinite box' });
  });

  it('a box behind the eye (all w < 0) is still bounded by its divided corners', () => {
    const p = perspective64(1, 1, 0.1, 100);
    // camera at origin looking down −Z: box behind the camera has w = −z < 0 everywhere
    const behind = aabb.transform(box64(), { min: [-1, -1, 2], max: [1, 1, 3] }, p);
    const want = transformBox8({ min: [-1, -1, 2], max: [1, 1, 3] }, p);
    expect(want.unbounded).toBe(false);
    expect(arr(behind.min)).toEqual(want.min);
    expect(arr(behind.max)).toEqual(want.max);
  });

  it('a box crossing or touching the eye plane w = 0 gives the infinite box', () => {
    const p = perspective64(1, 1, 0.1, 100);
    const crossing = aabb.transform(new AABB(), { min: [-1, -1, -1], max: [1, 1, 1] }, p);
    expect(arr(crossing.min)).toEqual([-Infinity, -Infinity, -Infinity]);
    expect(arr(crossing.max)).toEqual([Infinity, Infinity, Infinity]);
    // touching w = 0 with a face is unbounded too
    const touching = aabb.transform(new AABB(), { min: [-1, -1, -1], max: [1, 1, 0] }, p);
    expect(touching.max[0]).toBe(Infinity);
  });

  it('keeps a box beyond the float32 range on its side: min is the largest float32, max +Infinity', () => {
    // a finite double matrix whose translation is beyond the float32 range
    const big = Float64Array.from(translation(0, 0, 0));
    big[12] = 3.5e38; big[13] = -3.5e38;
    const out = aabb.transform(new AABB(), { min: [0, 0, 0], max: [1e30, 1e30, 1] }, big);
    expect(out.min[0]).toBe(3.4028234663852886e38);
    expect(out.max[0]).toBe(Infinity);
    expect(out.min[1]).toBe(-Infinity);
    expect(out.max[1]).toBe(-3.4028234663852886e38);
    expect(aabb.isEmpty(out)).toBe(false);
  });

  it('keeps the empty box empty under affine and projective matrices', () => {
    const rng = new Rng(13);
    for (let i = 0; i < 100; i++) {
      for (const m of [randomAffine(rng, i % 2 === 0), randomProjective(rng)]) {
        const out = aabb.transform(new AABB([0, 0, 0], [1, 1, 1]), new AABB(), m);
        expect(out.isEmpty()).toBe(true);
        expect(arr(out.min)).toEqual([Infinity, Infinity, Infinity]);
        expect(arr(out.max)).toEqual([-Infinity, -Infinity, -Infinity]);
        // an inverted box is empty too
        expect(aabb.isEmpty(aabb.transform(new AABB(), { min: [1, 0, 0], max: [0, 1, 1] }, m))).toBe(true);
      }
    }
  });

  it('keeps an unbounded box unbounded without NaN (the infinite box, a half-infinite slab)', () => {
    const inf = new AABB([-Infinity, -Infinity, -Infinity], [Infinity, Infinity, Infinity]);
    const t = aabb.transform(new AABB(), inf, translation(1, 2, 3));
    expect(arr(t.data)).toEqual(arr(inf.data));
    // a 90° turn about Z with translation: the infinite x side becomes the infinite y side
    const rotZ = Float32Array.of(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1);
    const slab = aabb.transform(box64(), { min: [-Infinity, 0, 0], max: [Infinity, 1, 2] }, rotZ);
    expect([...arr(slab.min), ...arr(slab.max)]).toEqual([4, -Infinity, 7, 5, Infinity, 9]);
    const slab32 = aabb.transform(new AABB(), { min: [-Infinity, 0, 0], max: [Infinity, 1, 2] }, rotZ);
    expect(arr(slab32.data)).toEqual([below(4), -Infinity, below(7), above(5), Infinity, above(9)]);
    const rng = new Rng(15);
    for (let i = 0; i < 100; i++) {
      const m = i % 2 ? randomAffine(rng, true) : randomProjective(rng);
      const out = aabb.transform(new AABB(), { min: [-Infinity, 0, 0], max: [1, 1, 1] }, m);
      expect(arr(out.data).some(Number.isNaN)).toBe(false);
      expect(aabb.isEmpty(out)).toBe(false);
    }
    expect(aabb.transform(new AABB(), inf, perspective64(1, 1, 0.1, 10)).max[0]).toBe(Infinity);
  });

  it('may write into the box it reads (out aliases box)', () => {
    const rng = new Rng(14);
    for (let i = 0; i < 200; i++) {
      const m = i % 2 ? randomAffine(rng, true) : multiply64(randomProjective(rng), translation(0, 0, -200));
      const b = new AABB(...(Object.values(randomBox(rng)) as [Float32Array, Float32Array]));
      const separate = aabb.transform(new AABB(), b, m);
      aabb.transform(b, b, m);
      expect(arr(b.data)).toEqual(arr(separate.data));
    }
  });
});

describe('aabb construction and queries', () => {
  it('fromPoints is the per-axis min and max, packed or as an array of points', () => {
    const rng = new Rng(21);
    for (let i = 0; i < 200; i++) {
      const n = 1 + rng.int(50);
      const pts: Float32Array[] = [];
      for (let k = 0; k < n; k++) pts.push(rng.vec3(-100, 100));
      const packed = new Float32Array(3 * n + (i % 3)); // trailing partial point is ignored
      pts.forEach((p, k) => {
        packed.set(p, 3 * k);
      });
      if (i % 3) packed.fill(1e9, 3 * n);
      const a = aabb.fromPoints(new AABB(), packed);
      const b = aabb.fromPoints(new AABB(), pts);
      for (let k = 0; k < 3; k++) {
        expect(a.min[k]).toBe(Math.min(...pts.map((p) => p[k])));
        expect(a.max[k]).toBe(Math.max(...pts.map((p) => p[k])));
      }
      expect(arr(a.data)).toEqual(arr(b.data));
    }
    expect(aabb.fromPoints(new AABB([0, 0, 0], [1, 1, 1]), []).isEmpty()).toBe(true);
    expect(aabb.fromPoints(new AABB(), new Float32Array(0)).isEmpty()).toBe(true);
  });

  it('the empty box is the identity of union and expandByPoint, and intersects/contains nothing', () => {
    const e = new AABB();
    const b = new AABB([-1, -2, -3], [1, 2, 3]);
    expect(arr(aabb.union(new AABB(), e, b).data)).toEqual(arr(b.data));
    expect(arr(aabb.union(new AABB(), b, e).data)).toEqual(arr(b.data));
    expect(arr(aabb.expandByPoint(new AABB(), e, [4, 5, 6]).data)).toEqual([4, 5, 6, 4, 5, 6]);
    expect(aabb.intersects(e, b)).toBe(false);
    expect(aabb.intersects(b, e)).toBe(false);
    expect(aabb.intersects(e, new AABB([-Infinity, -Infinity, -Infinity], [Infinity, Infinity, Infinity]))).toBe(false);
    expect(aabb.containsPoint(e, [0, 0, 0])).toBe(false);
    expect(arr(aabb.extents([9, 9, 9], e))).toEqual([0, 0, 0]);
    expect(aabb.surfaceArea(e)).toBe(0);
    expect(aabb.intersectRay(e, { origin: [0, 0, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(Infinity);
  });

  it('intersects and containsPoint are closed: touching faces, edges and corners count', () => {
    const a = { min: [0, 0, 0], max: [1, 1, 1] };
    expect(aabb.intersects(a, { min: [1, 0, 0], max: [2, 1, 1] })).toBe(true);
    expect(aabb.intersects(a, { min: [1, 1, 1], max: [2, 2, 2] })).toBe(true);
    expect(aabb.intersects(a, { min: [1 + 2 ** -23, 0, 0], max: [2, 1, 1] })).toBe(false);
    expect(aabb.containsPoint(a, [1, 1, 1])).toBe(true);
    expect(aabb.containsPoint(a, [0, 0.5, 1])).toBe(true);
    expect(aabb.containsPoint(a, [0, 0.5, 1.0000001])).toBe(false);
    expect(aabb.containsPoint(a, [NaN, 0.5, 0.5])).toBe(false);
  });

  it("gives the chapter's intersects example: [0,1]³ meets [0.5,1.5]³ and not [2,3]³", () => {
    const a1 = new AABB([0, 0, 0], [1, 1, 1]);
    expect(a1.intersects(new AABB([0.5, 0.5, 0.5], [1.5, 1.5, 1.5]))).toBe(true);
    expect(a1.intersects(new AABB([2, 2, 2], [3, 3, 3]))).toBe(false);
  });

  /** 2·10^4 random box pairs, every 7th touching on one axis. */
  function pairs(): { a: ReturnType<typeof randomBox>; b: ReturnType<typeof randomBox> }[] {
    const rng = new Rng(22);
    const r = [];
    for (let i = 0; i < 20000; i++) {
      const a = randomBox(rng, 3, -1, 0.5), b = randomBox(rng, 3, -1, 0.5);
      if (i % 7 === 0) b.min[i % 3] = a.max[i % 3]; // touching
      if (b.min[i % 3] > b.max[i % 3]) b.max[i % 3] = b.min[i % 3];
      r.push({ a, b });
    }
    return r;
  }

  it('intersects agrees with an interval-overlap oracle on random boxes', () => {
    let overlaps = 0;
    for (const { a, b } of pairs()) {
      let want = true;
      for (let k = 0; k < 3; k++) if (a.max[k] < b.min[k] || b.max[k] < a.min[k]) want = false;
      if (want) overlaps++;
      if (aabb.intersects(a, b) !== want) expect.fail(`intersects ${JSON.stringify({ a, b })}`);
    }
    expect(overlaps).toBeGreaterThan(1000);
    expect(overlaps).toBeLessThan(19000);
  });

  it('union is the per-axis min and max of its operands', () => {
    for (const { a, b } of pairs()) {
      const u = aabb.union(new AABB(), a, b);
      for (let k = 0; k < 3; k++) {
        if (u.min[k] !== Math.min(a.min[k], b.min[k]) || u.max[k] !== Math.max(a.max[k], b.max[k])) expect.fail(`union ${JSON.stringify({ a, b })}`);
      }
    }
  });

  it('center, extents and surfaceArea match their formulas', () => {
    const b = { min: [-1, 2, -6], max: [3, 4, 0] };
    expect(aabb.center([0, 0, 0], b)).toEqual([1, 3, -3]);
    expect(aabb.extents([0, 0, 0], b)).toEqual([2, 1, 3]);
    expect(aabb.surfaceArea(b)).toBe(2 * (4 * 2 + 2 * 6 + 6 * 4));
    expect(aabb.surfaceArea({ min: [0, 0, 0], max: [0, 0, 0] })).toBe(0);
    expect(aabb.isEmpty({ min: [0, 0, 0], max: [0, 0, 0] })).toBe(false);
  });
});

describe('aabb.intersectRay basics', () => {
  const box = new AABB([-1, -1, -1], [1, 1, 1]);
  it('returns the entry distance, 0 from inside, Infinity on a miss or behind', () => {
    expect(aabb.intersectRay(box, new Ray([-5, 0, 0], [1, 0, 0]))).toBe(4);
    expect(aabb.intersectRay(box, new Ray([-5, 0, 0], [2, 0, 0]))).toBe(2); // t in units of the direction
    expect(aabb.intersectRay(box, new Ray([0, 0, 0], [0, 1, 0]))).toBe(0);
    expect(aabb.intersectRay(box, new Ray([5, 0, 0], [1, 0, 0]))).toBe(Infinity);
    expect(aabb.intersectRay(box, new Ray([-5, 3, 0], [1, 0, 0]))).toBe(Infinity);
    expect(aabb.intersectRay(box, new Ray([-5, 0, 0], [1, 0, 0], 3.5))).toBe(Infinity);
    expect(aabb.intersectRay(box, new Ray([-5, -5, -5], [1, 1, 1]))).toBe(4);
  });
});

describe('aabb.transform contains the exact image (exact rational oracle)', { timeout: 30_000 }, () => {
  /** 10^4 cases: half affine (a quarter mirrored), half perspective·view; boxes of 10^-2 … 10 half size. */
  function cases(seed: number, n: number): { box: { min: Float32Array; max: Float32Array }; m: Float32Array }[] {
    const rng = new Rng(seed);
    const r = [];
    for (let i = 0; i < n; i++) {
      const m = i % 2 === 0 ? randomAffine(rng, i % 4 === 0) : randomProjective(rng);
      r.push({ box: randomBox(rng, 20, -2, 1), m });
    }
    return r;
  }
  const all = cases(71, 10000);

  it('0 failures to contain over 10^4 random affine and projective cases (float32 out)', () => {
    let failures = 0, affine = 0, bounded = 0;
    const out = new AABB();
    for (const { box, m } of all) {
      aabb.transform(out, box, m);
      const r = checkContainment(out, box, m);
      if (r.failures.length > 0) failures++;
      if (r.exactMin) affine++;
      else if (!r.unbounded) bounded++;
    }
    expect(affine).toBe(5000);
    expect(bounded).toBeGreaterThan(2000);
    expect(failures).toBe(0);
    report({ module: 'aabb', fn: 'transform', inputs: `10^4 boxes: 5000 affine, 5000 perspective·view (${bounded} bounded)`,
      metric: 'boxes not containing the exact image (exact rational oracle)', worst: failures, samples: all.length, bound: 0 });
  });

  it('batch.transformBoxes into a Float32Array contains the exact image too', () => {
    const packed = new Float32Array(6 * 2000);
    const sample = all.slice(0, 2000);
    let failures = 0;
    for (const m of [sample[0].m, sample[1].m]) {
      sample.forEach(({ box }, i) => { packed.set(box.min, 6 * i); packed.set(box.max, 6 * i + 3); });
      const out = batch.transformBoxes(new Float32Array(packed.length), packed, m);
      sample.forEach(({ box }, i) => {
        if (checkContainment({ min: out.subarray(6 * i, 6 * i + 3), max: out.subarray(6 * i + 3, 6 * i + 6) }, box, m).failures.length) failures++;
      });
    }
    expect(failures).toBe(0);
  });

  it('a ray that touches the exact image is a hit of intersectRay on the stored box (end to end)', () => {
    const rng = new Rng(72);
    const out = new AABB();
    let hits = 0, tested = 0;
    for (const { box, m } of all.filter((c) => c.m[15] === 1).slice(0, 2000)) {
      aabb.transform(out, box, m);
      const r = checkContainment(out, box, m);
      const lo = r.exactMin!, hi = r.exactMax!;
      // aim at a corner of the exact image's box from 50 units away: about half of these touch it
      const corner = [0, 1, 2].map((k) => unscale2(rng.next() < 0.5 ? lo[k] : hi[k], r.scale!));
      const origin = Float32Array.from(corner, (c) => c + rng.range(-50, 50));
      const direction = Float32Array.from(corner, (c, k) => c - origin[k]);
      const tMax = rng.next() < 0.5 ? Infinity : 1;
      tested++;
      if (!exactRayHitsScaledBox(lo, hi, r.scale!, origin, direction, tMax)) continue;
      hits++;
      const t = aabb.intersectRay(out, { origin, direction, tMax });
      if (!(t <= tMax)) expect.fail(`exact hit missed: box ${arr(out.data)}, ray ${arr(origin)} → ${arr(direction)}, tMax ${tMax}`);
    }
    expect(tested).toBe(2000);
    expect(hits).toBeGreaterThan(400);
  });
});
