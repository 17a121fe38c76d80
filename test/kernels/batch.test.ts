import { describe, expect, it } from 'vitest';
import * as batch from '../../src/kernels/batch.js';
import * as vec3 from '../../src/core/vec3.js';
import * as aabb from '../../src/geometry/aabb.js';
import { AABB } from '../../src/geometry/aabb.js';
import { randomAffine, randomProjective, perspective64, tightBoxCases } from '../../oracle/box.js';
import { grazingCases, randomBox } from '../../oracle/raybox.js';
import { Rng } from '../../oracle/rng.js';
import { Frustum, intersectsAABB } from '../../src/geometry/frustum.js';
import { adversarialBoxes, cullingScenes } from '../../oracle/culling.js';

const cullBoxes = batch.cullBoxes;

const arr = (v: ArrayLike<number>) => Array.from(v);

function matrices(rng: Rng): Float32Array[] {
  const ms: Float32Array[] = [];
  for (let i = 0; i < 10; i++) ms.push(randomAffine(rng, false), randomAffine(rng, true), randomProjective(rng));
  ms.push(Float32Array.of(0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1)); // flattening scale (0, 1, 1)
  ms.push(Float32Array.of(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2)); // w = 2 everywhere (not affine)
  return ms;
}

function packed(rng: Rng, n: number, lo = -10, hi = 10): Float32Array {
  const a = new Float32Array(3 * n);
  for (let i = 0; i < a.length; i++) a[i] = rng.range(lo, hi);
  return a;
}

/** Compares element i of a packed result with the per-element function's Float32Array result. */
function expectSameTriples(got: Float32Array, want: (i: number, out: Float32Array) => void, n: number, what: string) {
  const w = new Float32Array(3);
  for (let i = 0; i < n; i++) {
    want(i, w);
    for (let k = 0; k < 3; k++) {
      if (!Object.is(got[3 * i + k], w[k])) expect.fail(`${what}: element ${i}[${k}] = ${got[3 * i + k]}, per-element ${w[k]}`);
    }
  }
}

describe('batch point, vector and normal transforms equal the vec3 functions exactly', () => {
  const rng = new Rng(61);
  const ms = matrices(rng);
  const n = 2000;

  it('transformPoints = vec3.transformPoint per element (affine fast path and projective path)', () => {
    for (const m of ms) {
      const p = packed(rng, n);
      const out = batch.transformPoints(new Float32Array(3 * n), p, m);
      expectSameTriples(out, (i, w) => vec3.transformPoint(w, p.subarray(3 * i, 3 * i + 3), m), n, 'transformPoints');
    }
  });

  it('transformPoints handles w = 0 as vec3.transformPoint does (the point at infinity, no NaN)', () => {
    const m = perspective64(1, 1, 0.1, 100);
    const p = Float32Array.of(1, 2, 0, 0, 0, 0, -1, 0, 0);
    const out = batch.transformPoints(new Float32Array(9), p, m);
    expectSameTriples(out, (i, w) => vec3.transformPoint(w, p.subarray(3 * i, 3 * i + 3), m), 3, 'w = 0');
    expect(out.some((v) => Number.isNaN(v))).toBe(false);
    expect(out[0]).toBe(Infinity);
  });

  it('transformVectors = vec3.transformVector per element', () => {
    for (const m of ms) {
      const v = packed(rng, n, -1, 1);
      const out = batch.transformVectors(new Float32Array(3 * n), v, m);
      expectSameTriples(out, (i, w) => vec3.transformVector(w, v.subarray(3 * i, 3 * i + 3), m), n, 'transformVectors');
    }
  });

  it('transformNormals = vec3.transformNormal per element (mirrors and a zero scale included)', () => {
    for (const m of ms) {
      const v = packed(rng, n, -1, 1);
      v.set([0, 0, 0], 0); // a zero normal stays zero
      v.set([0, 1, 0], 3);
      const out = batch.transformNormals(new Float32Array(3 * n), v, m);
      expectSameTriples(out, (i, w) => vec3.transformNormal(w, v.subarray(3 * i, 3 * i + 3), m), n, 'transformNormals');
      expect(out.some((x) => Number.isNaN(x))).toBe(false);
    }
  });

  it('works in place and honours count (the rest of out is untouched)', () => {
    const m = ms[1];
    const p = packed(rng, 100);
    const want = batch.transformPoints(new Float32Array(300), p, m);
    batch.transformPoints(p, p, m);
    expect(arr(p)).toEqual(arr(want));
    const q = packed(rng, 10), out = new Float32Array(30).fill(7);
    batch.transformVectors(out, q, m, 4);
    expect(arr(out.subarray(12))).toEqual(new Array(18).fill(7));
    batch.transformNormals(out, q, m, 5);
    expect(arr(out.subarray(15))).toEqual(new Array(15).fill(7));
    // a trailing partial element is ignored by the implicit count
    const partial = batch.transformPoints(new Float32Array(4).fill(7), Float32Array.of(1, 2, 3, 4), m);
    expect(partial[3]).toBe(7);
  });
});

describe('batch.transformBoxes equals aabb.transform exactly', () => {
  it('for affine, mirrored and projective matrices, empty and eye-plane-crossing boxes included', () => {
    const rng = new Rng(62);
    const n = 1000;
    const one = new AABB();
    for (const m of matrices(rng)) {
      const boxes = new Float32Array(6 * n);
      for (let i = 0; i < n; i++) {
        const b = randomBox(rng, 20, -2, 1);
        boxes.set(b.min, 6 * i);
        boxes.set(b.max, 6 * i + 3);
      }
      boxes.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity], 0); // empty
      boxes.set([1, 0, 0, 0, 1, 1], 6); // inverted = empty
      boxes.set([-1, -1, -1, 1, 1, 1], 12); // crosses w = 0 of a perspective at the origin
      boxes.set([-Infinity, 0, 0, 1, 1, Infinity], 18); // unbounded sides
      boxes.set([-Infinity, -Infinity, -Infinity, Infinity, Infinity, Infinity], 24);
      const out = batch.transformBoxes(new Float32Array(6 * n), boxes, m);
      for (let i = 0; i < n; i++) {
        aabb.transform(one, { min: boxes.subarray(6 * i, 6 * i + 3), max: boxes.subarray(6 * i + 3, 6 * i + 6) }, m);
        for (let k = 0; k < 6; k++) if (!Object.is(out[6 * i + k], one.data[k])) expect.fail(`box ${i}[${k}]: ${out[6 * i + k]} vs ${one.data[k]}`);
      }
      expect(out[0]).toBe(Infinity);
      expect(out[3]).toBe(-Infinity);
    }
  });

  it('works in place', () => {
    const rng = new Rng(63);
    const m = randomAffine(rng, true);
    const boxes = new Float32Array(60);
    for (let i = 0; i < 10; i++) {
      const b = randomBox(rng);
      boxes.set(b.min, 6 * i);
      boxes.set(b.max, 6 * i + 3);
    }
    const want = batch.transformBoxes(new Float32Array(60), boxes, m);
    batch.transformBoxes(boxes, boxes, m);
    expect(arr(boxes)).toEqual(arr(want));
  });

  it('on the tightest-box cases (exact maps, magnitudes 2^±60 to the whole float32 range, subnormals, cancellation, near ±2^k, within 2^-50 of a float32, ' +
    'absorbed then cancelled), fast and cold paths, in place too', () => {
    const all = tightBoxCases(1702, 4500);
    const packed = new Float32Array(6 * all.length);
    all.forEach(({ box }, i) => { packed.set(box.min, 6 * i); packed.set(box.max, 6 * i + 3); });
    const want = { min: new Float32Array(3), max: new Float32Array(3) };
    let differ = 0;
    // each case's own matrix on its box, and a few matrices over all the boxes
    const one = new Float32Array(6), out = new Float32Array(6);
    for (const { box, m } of all) {
      one.set(box.min, 0); one.set(box.max, 3);
      batch.transformBoxes(out, one, m);
      aabb.transform(want, box, m);
      for (let k = 0; k < 3; k++) if (!Object.is(out[k], want.min[k]) || !Object.is(out[3 + k], want.max[k])) differ++;
    }
    for (const { m } of all.slice(0, 14)) {
      const o = batch.transformBoxes(new Float32Array(packed.length), packed, m), inPlace = packed.slice();
      batch.transformBoxes(inPlace, inPlace, m);
      all.forEach(({ box }, i) => {
        aabb.transform(want, box, m);
        for (let k = 0; k < 3; k++) if (!Object.is(o[6 * i + k], want.min[k]) || !Object.is(o[6 * i + 3 + k], want.max[k])) differ++;
      });
      if (firstDiff(o, inPlace) >= 0) differ++;
    }
    expect(differ).toBe(0);
  });
});

function firstDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

describe('batch.intersectRayBoxes equals aabb.intersectRay exactly', () => {
  it('on grazing rays: per-box t (Float64Array exact, Float32Array rounded) and the hit count', () => {
    const cases = grazingCases(64, 4000);
    const boxes = new Float32Array(6 * cases.length);
    cases.forEach((c, i) => {
      boxes.set(c.box.min, 6 * i);
      boxes.set(c.box.max, 6 * i + 3);
    });
    boxes.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity], 0);
    const t64 = new Float64Array(cases.length), t32 = new Float32Array(cases.length);
    let totalHits = 0;
    for (let r = 0; r < 40; r++) {
      const ray = cases[r * 97].ray;
      const rays = [ray, { ...ray, tMax: 5 }, { ...ray, direction: Float32Array.of(ray.direction[0], -0, 0) }];
      for (const q of rays) {
        const hits = batch.intersectRayBoxes(t64, q, boxes);
        expect(batch.intersectRayBoxes(t32, q, boxes)).toBe(hits);
        let count = 0;
        for (let i = 0; i < cases.length; i++) {
          const want = aabb.intersectRay({ min: boxes.subarray(6 * i, 6 * i + 3), max: boxes.subarray(6 * i + 3, 6 * i + 6) }, q);
          if (want !== Infinity) count++;
          if (t64[i] !== want) expect.fail(`ray ${r} box ${i}: ${t64[i]} vs ${want}`);
          if (t32[i] !== Math.fround(want)) expect.fail(`ray ${r} box ${i} (float32): ${t32[i]} vs ${want}`);
        }
        expect(hits).toBe(count);
        totalHits += hits;
      }
    }
    expect(totalHits).toBeGreaterThan(0);
  });

  it('a ray aimed at each box in turn hits it, and a NaN ray misses all', () => {
    const cases = grazingCases(65, 2000);
    const boxes = new Float32Array(6 * cases.length);
    cases.forEach((c, i) => {
      boxes.set(c.box.min, 6 * i);
      boxes.set(c.box.max, 6 * i + 3);
    });
    const t = new Float64Array(cases.length).fill(-1);
    for (let i = 0; i < 200; i++) {
      batch.intersectRayBoxes(t, cases[i].ray, boxes);
      expect(t[i]).toBe(aabb.intersectRay(cases[i].box, cases[i].ray));
    }
    expect(batch.intersectRayBoxes(t, { origin: [0, 0, 0], direction: [NaN, 1, 0], tMax: Infinity }, boxes)).toBe(0);
    expect(t.every((v) => v === Infinity)).toBe(true);
    const short = new Float64Array(3).fill(-1);
    expect(batch.intersectRayBoxes(short, cases[0].ray, boxes, 2)).toBeLessThanOrEqual(2);
    expect(short[2]).toBe(-1);
  });
});

describe('batch.cullBoxes', () => {
  it('gives, box for box, the answer of frustum.intersectsAABB (bit for bit) and returns the kept count', { timeout: 60_000 }, () => {
    const rng = new Rng(0xcb);
    for (const s of cullingScenes()) {
      const f = Frustum.fromMatrix(s.m, s.depth);
      const n = 4000;
      const boxes = new Float32Array(6 * n);
      boxes.set(adversarialBoxes(rng, s, n / 2, 'grazing'));
      boxes.set(adversarialBoxes(rng, s, n / 2, 'geometric'), 3 * n);
      // a few empty and unbounded boxes
      boxes.set([1, 1, 1, 0, 0, 0], 0);
      boxes.set([-Infinity, -Infinity, -Infinity, Infinity, Infinity, Infinity], 6);
      const mask = new Uint8Array(n);
      const kept = cullBoxes(mask, f, boxes);
      let want = 0, wrong = 0;
      for (let i = 0; i < n; i++) {
        const k = intersectsAABB(f, { min: boxes.subarray(6 * i, 6 * i + 3), max: boxes.subarray(6 * i + 3, 6 * i + 6) });
        if (k) want++;
        if ((mask[i] === 1) !== k) wrong++;
      }
      expect(wrong).toBe(0);
      expect(kept).toBe(want);
      expect(mask[0]).toBe(0);
      expect(mask[1]).toBe(1);
      expect(kept).toBeGreaterThan(0);
      expect(kept).toBeLessThan(n);
    }
  });

  it('counts: default is what both arrays hold; a count beyond them is a RangeError', () => {
    const f = new Frustum();
    const boxes = new Float32Array(6 * 5);
    expect(cullBoxes(new Uint8Array(5), f, boxes)).toBe(5);
    expect(cullBoxes(new Uint8Array(3), f, boxes)).toBe(3);
    expect(cullBoxes(new Uint8Array(5), f, boxes, 2)).toBe(2);
    expect(() => cullBoxes(new Uint8Array(5), f, boxes, 6)).toThrow(RangeError);
    expect(() => cullBoxes(new Uint8Array(2), f, boxes, 3)).toThrow(RangeError);
  });
});

describe('batch counts (validate.checkCount, once per call)', () => {
  const m = Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
  const ray = { origin: [0, 0, 5], direction: [0, 0, -1], tMax: Infinity };
  const oneBox = Float32Array.of(-1, -1, -1, 1, 1, 1);

  it('intersectRayBoxes(outT, ray, oneBox, 3) is a RangeError, not 2 phantom hits', () => {
    expect(() => batch.intersectRayBoxes(new Float64Array(3), ray, oneBox, 3)).toThrow(RangeError);
  });

  it('a count beyond the output is a RangeError too', () => {
    expect(() => batch.intersectRayBoxes(new Float64Array(0), ray, oneBox)).not.toThrow();
    expect(() => batch.intersectRayBoxes(new Float64Array(0), ray, oneBox, 1)).toThrow(RangeError);
    expect(() => batch.transformPoints(new Float32Array(3), new Float32Array(6), m, 2)).toThrow(RangeError);
    expect(() => batch.transformBoxes(new Float32Array(6), new Float32Array(12), m, 2)).toThrow(RangeError);
  });

  it('1.5, −1, NaN and a string are RangeErrors in every kernel', () => {
    const p = new Float32Array(30), b = new Float32Array(60);
    for (const bad of [1.5, -1, NaN, '2' as unknown as number]) {
      expect(() => batch.transformPoints(new Float32Array(30), p, m, bad)).toThrow(RangeError);
      expect(() => batch.transformVectors(new Float32Array(30), p, m, bad)).toThrow(RangeError);
      expect(() => batch.transformNormals(new Float32Array(30), p, m, bad)).toThrow(RangeError);
      expect(() => batch.transformBoxes(new Float32Array(60), b, m, bad)).toThrow(RangeError);
      expect(() => batch.intersectRayBoxes(new Float64Array(10), ray, b, bad)).toThrow(RangeError);
    }
  });

  it('the default count is what every array holds: a short out limits it', () => {
    const p = Float32Array.of(1, 2, 3, 4, 5, 6);
    const out = batch.transformPoints(new Float32Array(4).fill(7), p, m);
    expect(Array.from(out)).toEqual([1, 2, 3, 7]);
    const outT = new Float64Array(1);
    expect(batch.intersectRayBoxes(outT, ray, Float32Array.of(...oneBox, ...oneBox))).toBe(1);
  });
});

describe('batch.transformBoxes outward rounding', () => {
  it('a Float64Array out keeps the double bound, equal to aabb.transform into Float64Arrays', () => {
    const rng = new Rng(63);
    for (const m of matrices(rng)) {
      const boxes = new Float32Array(600);
      for (let i = 0; i < boxes.length; i += 6) {
        const b = randomBox(rng);
        boxes.set(b.min, i); boxes.set(b.max, i + 3);
      }
      const out = batch.transformBoxes(new Float64Array(600), boxes, m);
      const one = { min: new Float64Array(3), max: new Float64Array(3) };
      for (let i = 0; i < 100; i++) {
        aabb.transform(one, { min: boxes.subarray(6 * i, 6 * i + 3), max: boxes.subarray(6 * i + 3, 6 * i + 6) }, m);
        for (let k = 0; k < 3; k++) {
          expect(Object.is(out[6 * i + k], one.min[k])).toBe(true);
          expect(Object.is(out[6 * i + 3 + k], one.max[k])).toBe(true);
        }
      }
    }
  });
});

describe('batch.splitHighLow', () => {
  it('splitHighLow = vec3.splitHighLow per element, bit for bit (edges included)', () => {
    const rng = new Rng(2301);
    const n = 1000;
    const pts = new Float64Array(3 * n);
    for (let i = 0; i < 3 * n; i++) pts[i] = (1 + rng.next() + rng.next() * 2 ** -32) * rng.logMagnitude(-45, 39);
    pts.set([NaN, Infinity, -Infinity, 1e39, -0, 3.4028235677973366e38, 1e-46, -1e-300, 6378137.1234567], 0);
    for (const out of [() => new Float32Array(3 * n), () => new Float64Array(3 * n)]) {
      const hi = out(), lo = out();
      expect(batch.splitHighLow(hi, lo, pts)).toBe(hi);
      const h = new Float64Array(3), l = new Float64Array(3);
      for (let i = 0; i < n; i++) {
        vec3.splitHighLow(h, l, pts.subarray(3 * i, 3 * i + 3));
        for (let k = 0; k < 3; k++) {
          expect(Object.is(hi[3 * i + k], Math.fround(h[k])) && Object.is(lo[3 * i + k], l[k]), `point ${i}`).toBe(true);
        }
      }
    }
  });

  it('count: defaults to what all three arrays hold, is checked (RangeError), and in-place works', () => {
    const pts = Float64Array.of(1.1, 2.2, 3.3, 4.4, 5.5, 6.6, 7.7);
    const hi = new Float32Array(9).fill(9), lo = new Float32Array(4).fill(9);
    batch.splitHighLow(hi, lo, pts);
    // one whole point fits in lo
    expect(hi[3]).toBe(9);
    expect(lo[3]).toBe(9);
    expect(hi[0]).toBe(Math.fround(1.1));
    expect(() => batch.splitHighLow(hi, lo, pts, 2)).toThrow(/batch\.splitHighLow: count must be an integer in \[0, 1\]/);
    expect(() => batch.splitHighLow(hi, new Float32Array(9), pts, 1.5)).toThrow(RangeError);
    expect(() => batch.splitHighLow(hi, new Float32Array(9), pts, -1)).toThrow(RangeError);
    batch.splitHighLow(hi, new Float32Array(9), pts, 0);
    const inPlace = Float64Array.from(pts.subarray(0, 6)), low = new Float64Array(6);
    batch.splitHighLow(inPlace, low, inPlace);
    for (let i = 0; i < 6; i++) expect(inPlace[i] + low[i]).toBe(Math.fround(pts[i]) + Math.fround(pts[i] - Math.fround(pts[i])));
    // low written over the points, non-finite highs among them: the guard still sees each high
    const over = Float64Array.of(1e39, 0.1, -Infinity, NaN, 6378137.3, -1e300), high = new Float64Array(6);
    batch.splitHighLow(high, over, over);
    expect(Array.from(high)).toEqual([Infinity, Math.fround(0.1), -Infinity, NaN, Math.fround(6378137.3), -Infinity]);
    expect(Array.from(over)).toEqual([0, Math.fround(0.1 - Math.fround(0.1)), 0, 0, Math.fround(6378137.3 - Math.fround(6378137.3)), 0]);
  });
});
