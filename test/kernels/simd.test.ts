import { afterEach, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import * as batch from '../../src/kernels/batch.js';
import * as simd from '../../src/kernels/simd.js';
import { simdSwitch } from '../../src/kernels/simd-switch.js';
import { MODULE, generatedModule } from '../../scripts/wasm.js';
import { randomAffine, tightBoxCases } from '../../oracle/box.js';
import { grazingCases } from '../../oracle/raybox.js';
import { Rng } from '../../oracle/rng.js';
import { adversarialBoxes, adversarialRays, agreement, firstDifference, frustums, matrices, pointsLike } from './simd-cases.js';
import * as frustum from '../../src/geometry/frustum.js';
import { adversarialBoxes as boxesAtFrustum, cullingScenes } from '../../oracle/culling.js';

const TRANSFORMS = ['transformPoints', 'transformVectors', 'transformNormals', 'transformBoxes'] as const;
type Transform = (typeof TRANSFORMS)[number];

function expectSame(got: ArrayLike<number>, want: ArrayLike<number>, what: string): void {
  const i = firstDifference(got, want);
  if (i >= 0) expect.fail(`${what}: element ${i} = ${got[i]}, batch ${want[i]}`);
}

afterEach(() => {
  simdSwitch.enabled = true;
  simdSwitch.minCount = 128;
});

describe('the generated module', () => {
  it('is what npm run build:wasm assembles from simd.wat now (not stale)', async () => {
    expect(readFileSync(MODULE, 'utf8')).toBe(await generatedModule());
  });

  it('runs here: Node has WebAssembly SIMD', () => {
    expect(simd.supported).toBe(true);
  });
});

/** Runs `kernel` on arena copies (separate out, then in place) and compares with batch on ordinary arrays; returns the SIMD calls made. */
function agreeTransform(arena: simd.SimdArena, kernel: Transform, input: Float32Array, m: ArrayLike<number>, what: string): number {
  const want = batch[kernel](new Float32Array(input.length), input, m);
  const a = arena.alloc(input.length), o = arena.alloc(input.length);
  a.set(input);
  o.fill(7);
  const before = simdSwitch.calls;
  expect(simd[kernel](o, a, m)).toBe(o);
  expectSame(o, want, `${what} (out)`);
  expectSame(a, input, `${what} (input untouched)`);
  simd[kernel](a, a, m);
  expectSame(a, want, `${what} (in place)`);
  return simdSwitch.calls - before;
}

describe('simd transforms equal the batch kernels bit for bit', () => {
  const rng = new Rng(1401);
  const ms = matrices(rng);
  const arena = simd.createArena(1 << 22);

  for (const kernel of TRANSFORMS) {
    it(`${kernel}: random and adversarial elements, every matrix kind, counts 0–5, 63–65 and 1001 (tails of 1–3)`, () => {
      simdSwitch.minCount = 0;
      let calls = 0, runs = 0;
      for (const n of [0, 1, 2, 3, 4, 5, 63, 64, 65, 1001]) {
        for (const [name, m] of ms) {
          const input = kernel === 'transformBoxes' ? adversarialBoxes(rng, n) : pointsLike(rng, n, kernel === 'transformNormals');
          calls += agreeTransform(arena, kernel, input, m, `${kernel} n=${n} ${name}`);
          runs++;
        }
      }
      // the SIMD path ran every time (projective boxes: the whole call in JS after the SIMD entry)
      expect(calls).toBe(2 * runs);
    });
  }

  it('transformPoints with w = 0 (the point at infinity: ±Infinity, zero components 0, ±0 in)', () => {
    simdSwitch.minCount = 0;
    // w = x: points with x = ±0 reach w = 0
    const m = Float32Array.of(1, 2, 0, 1, 0, 1, -3, 0, 0, 0, 1, 0, 0, 0, 0, 0);
    const pts = Float32Array.of(0, 1, 2, -0, -1, 0, 0, 0, 0, -0, -0, -0, 0, Infinity, 1, 0, NaN, 1, 2, 3, 4, 0, 5, -6, 1e-45, 1, 1);
    expect(agreeTransform(arena, 'transformPoints', pts, m, 'w = 0')).toBe(2);
    const got = simd.transformPoints(arena.alloc(pts.length), (() => { const a = arena.alloc(pts.length); a.set(pts); return a; })(), m);
    expect(Array.from(got.slice(0, 3))).toEqual([0, Infinity, -Infinity]);
  });

  it('transformBoxes keeps empty, inverted, point, unbounded and NaN boxes as batch does (cold path per box)', () => {
    simdSwitch.minCount = 0;
    const I = Infinity;
    const special = Float32Array.of(
      I, I, I, -I, -I, -I, // the empty box
      1, 0, 0, 0, 1, 1, // inverted in x
      0, 0, 2, 1, 1, 1, // inverted in z
      1, 2, 3, 1, 2, 3, // a point
      -I, 0, 0, 1, 1, 1, // unbounded below in x
      0, 0, 0, 1, 1, I, // unbounded above in z
      -I, -I, -I, I, I, I, // everything
      NaN, 0, 0, 1, 1, 1, // NaN side
      1, -I, 0, 0, 1, 1, // inverted in x and unbounded in y: empty wins
      NaN, 1, 0, 0, 0, 1, // NaN side and inverted in y: empty wins
      0, 0, 0, 1, 1, 1,
    );
    for (const [name, m] of matrices(new Rng(9))) {
      for (let start = 0; start < 10; start++) {
        // every special box in lane 0 and lane 1 and as the tail
        const input = special.slice(6 * start);
        expect(agreeTransform(arena, 'transformBoxes', input, m, `special boxes from ${start}, ${name}`)).toBe(2);
      }
    }
  });
});

describe('simd.transformBoxes rounds to the tightest float32 box as batch does', () => {
  const arena = simd.createArena(1 << 20);
  const MAX = 3.4028234663852886e38;

  /** simd's float32 result and batch's double bound (Float64Array out) for the same boxes. */
  function both(input: Float32Array, m: ArrayLike<number>): { got: Float32Array; double: Float64Array } {
    const a = arena.alloc(input.length), o = arena.alloc(input.length);
    a.set(input);
    const before = simdSwitch.calls;
    simd.transformBoxes(o, a, m);
    expect(simdSwitch.calls - before).toBe(1);
    expectSame(o, batch.transformBoxes(new Float32Array(input.length), input, m), 'simd vs batch');
    return { got: o, double: batch.transformBoxes(new Float64Array(input.length), input, m) };
  }

  it('exact double bounds (integer box, integer matrix) are stored as they are; inexact ones contain the double bound', () => {
    simdSwitch.minCount = 0;
    const m = Float32Array.of(2, 0, -1, 0, 1, -3, 0, 0, 0, 1, 4, 0, 5, -7, 0, 1);
    const { got, double } = both(Float32Array.of(1, 2, 3, 4, 5, 6, -8, -1, 0, 2, 7, 3), m);
    for (let i = 0; i < got.length; i++) {
      expect(Number.isInteger(double[i])).toBe(true);
      expect(got[i], `bound ${i}`).toBe(double[i]);
    }
    const r = both(adversarialBoxes(new Rng(77), 200), [1.1, 0.3, -0.7, 0, -0.2, 0.9, 0.4, 0, 0.6, -0.5, 1.3, 0, 0.1, 2.5, -3, 1]);
    let directed = 0;
    for (let i = 0; i < r.got.length; i++) {
      if (!Number.isFinite(r.double[i]) || !Number.isFinite(r.got[i])) continue;
      const lower = i % 6 < 3;
      expect(lower ? r.got[i] <= r.double[i] : r.got[i] >= r.double[i], `bound ${i}`).toBe(true);
      if (r.got[i] !== Math.fround(r.double[i])) directed++;
    }
    expect(directed).toBeGreaterThan(100); // round-to-nearest would differ from this result
  });

  it('the tightest-box cases (exact maps, magnitudes, subnormals, cancellation, the float32 range) agree bit for bit, each box in lane ' +
    '0, lane 1 and the tail', () => {
    simdSwitch.minCount = 0;
    const cases = tightBoxCases(1703, 2700);
    // an identity, a signed permutation and the generated maps, over boxes of every regime
    const ms: ArrayLike<number>[] = [
      Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1),
      Float32Array.of(0, -1, 0, 0, 0, 0, 2, 0, 0.5, 0, 0, 0, 3, -4, 5, 1),
      ...cases.slice(0, 60).map((c) => c.m),
    ];
    const boxes = new Float32Array(6 * cases.length);
    cases.forEach((c, i) => { boxes.set(c.box.min, 6 * i); boxes.set(c.box.max, 6 * i + 3); });
    const a = arena.alloc(boxes.length), o = arena.alloc(boxes.length);
    let calls = 0;
    for (const m of ms) {
      for (const start of [0, 6, 12]) {
        const input = boxes.subarray(start, start === 12 ? 6 * 301 + 12 : boxes.length);
        const av = a.subarray(0, input.length), ov = o.subarray(0, input.length);
        av.set(input);
        const before = simdSwitch.calls;
        simd.transformBoxes(ov, av, m);
        calls += simdSwitch.calls - before;
        expectSame(ov, batch.transformBoxes(new Float32Array(input.length), input, m), `simd vs batch from ${start}`);
        simd.transformBoxes(av, av, m);
        expectSame(av, ov, `in place from ${start}`);
      }
    }
    expect(calls).toBe(3 * ms.length);
  });

  it('a bound beyond the float32 range stays on its side (FLOAT32_MAX, not Infinity), NaN and empty boxes as batch', () => {
    simdSwitch.minCount = 0;
    const m = Float32Array.of(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1);
    const { got } = both(Float32Array.of(2e38, 2e38, -3e38, 3e38, 3e38, -2e38, 0, 0, 0, 3.4028234663852886e38, 1, 1), m);
    // x: [4e38, 6e38] (min beyond +MAX), y mirrored: [-6e38, -4e38] (max below -MAX), z: [-6e38, -4e38]
    expect(Array.from(got.slice(0, 6))).toEqual([MAX, -Infinity, -Infinity, Infinity, -MAX, -MAX]);
    expect(got[9]).toBe(Infinity);
    expect(got[6]).toBe(0); // 2·0 is exact: no padding
  });
});

describe('simd.intersectRayBoxes equals batch.intersectRayBoxes bit for bit', () => {
  const arena = simd.createArena(1 << 22);

  function agreeRay(boxes: Float32Array, ray: Parameters<typeof batch.intersectRayBoxes>[1], what: string): number {
    const n = (boxes.length / 6) | 0;
    const want = new Float64Array(n);
    const wantHits = batch.intersectRayBoxes(want, ray, boxes);
    const b = arena.alloc(boxes.length), t = arena.allocF64(n);
    b.set(boxes);
    t.fill(7);
    const before = simdSwitch.calls;
    const hits = simd.intersectRayBoxes(t, ray, b);
    if (hits !== wantHits) expect.fail(`${what}: ${hits} hits, batch ${wantHits}`);
    expectSame(t, want, what);
    return simdSwitch.calls - before;
  }

  it('random, grazing and adversarial rays × adversarial boxes, counts 0–5, 63–65, 1001', () => {
    simdSwitch.minCount = 0;
    const rng = new Rng(1402);
    let calls = 0, runs = 0, hitsSeen = 0;
    for (const n of [0, 1, 2, 3, 4, 5, 63, 64, 65, 1001]) {
      const boxes = adversarialBoxes(rng, n);
      for (const [name, ray] of adversarialRays(rng, boxes)) {
        calls += agreeRay(boxes, ray, `n=${n} ${name}`);
        hitsSeen += batch.intersectRayBoxes(new Float64Array(n), ray, boxes);
        runs++;
      }
    }
    expect(calls).toBe(runs);
    expect(hitsSeen).toBeGreaterThan(1000); // the cases hit, not only miss
  });

  it('a ray whose tMax touches a box (within the far pad) hits it at exactly tMax, as batch', () => {
    simdSwitch.minCount = 0;
    const rng = new Rng(1406);
    let atTMax = 0, beyond = 0;
    for (let trial = 0; trial < 20; trial++) {
      const boxes = adversarialBoxes(rng, 65);
      for (const [name, ray] of adversarialRays(rng, boxes)) {
        if (!name.startsWith('tMax touching')) continue;
        expect(agreeRay(boxes, ray, name)).toBe(1);
        const b = arena.alloc(boxes.length), t = arena.allocF64(65);
        b.set(boxes);
        simd.intersectRayBoxes(t, ray, b);
        const j = Number(/box (\d+)/.exec(name)?.[1]);
        if (t[j] === ray.tMax) atTMax++;
        if (t[j] > ray.tMax && t[j] < Infinity) beyond++;
      }
    }
    expect(beyond).toBe(0);
    expect(atTMax).toBeGreaterThan(20);
  });

  it('grazing rays (edges, corners, faces) give the same hits and distances', () => {
    simdSwitch.minCount = 0;
    const cs = grazingCases(1403, 600);
    const boxes = new Float32Array(6 * cs.length);
    cs.forEach((c, i) => { boxes.set(c.box.min, 6 * i); boxes.set(c.box.max, 6 * i + 3); });
    let hits = 0;
    for (const c of cs.slice(0, 60)) {
      expect(agreeRay(boxes, c.ray, 'grazing')).toBe(1);
      hits += batch.intersectRayBoxes(new Float64Array(cs.length), c.ray, boxes);
    }
    expect(hits).toBeGreaterThan(60);
  });
});

describe('simd.cullBoxes equals batch.cullBoxes bit for bit', () => {
  const arena = simd.createArena(1 << 20);

  function agreeCull(boxes: Float32Array, f: frustum.FrustumLike, what: string): { calls: number; kept: number } {
    const n = (boxes.length / 6) | 0;
    const want = new Uint8Array(n);
    const wantKept = batch.cullBoxes(want, f, boxes);
    const b = arena.alloc(boxes.length), mask = arena.allocU8(n);
    b.set(boxes);
    mask.fill(7);
    const before = simdSwitch.calls;
    const kept = simd.cullBoxes(mask, f, b);
    if (kept !== wantKept) expect.fail(`${what}: ${kept} kept, batch ${wantKept}`);
    expectSame(mask, want, what);
    return { calls: simdSwitch.calls - before, kept };
  }

  it('boxes at the faces, edges and corners of every culling scene (grazing and geometric), counts 0–5, 63–65, 1001', () => {
    simdSwitch.minCount = 0;
    const rng = new Rng(1407);
    let calls = 0, runs = 0, kept = 0, total = 0;
    for (const sc of cullingScenes()) {
      const f = frustum.Frustum.fromMatrix(sc.m, sc.depth);
      for (const placement of ['grazing', 'geometric'] as const) {
        for (const n of [0, 1, 2, 3, 4, 5, 63, 64, 65, 1001]) {
          const r = agreeCull(boxesAtFrustum(rng, sc, n, placement), f, `${sc.name} ${placement} n=${n}`);
          calls += r.calls; kept += r.kept; total += n; runs++;
        }
      }
    }
    expect(calls).toBe(runs);
    // both answers occur often: the cases sit at the boundary
    expect(kept).toBeGreaterThan(total / 5);
    expect(kept).toBeLessThan((4 * total) / 5);
  });

  it('adversarial boxes (empty, inverted, unbounded, NaN, huge) × adversarial planes (±0, NaN, huge, tiny)', () => {
    simdSwitch.minCount = 0;
    const rng = new Rng(1408);
    let calls = 0, runs = 0;
    for (const n of [1, 2, 3, 64, 65, 1001]) {
      const boxes = adversarialBoxes(rng, n);
      for (const [name, f] of frustums(rng)) {
        calls += agreeCull(boxes, f, `n=${n} ${name}`).calls;
        runs++;
      }
    }
    expect(calls).toBe(runs);
  });

  it('counts as batch.cullBoxes: the least of whole boxes and mask bytes; the rest of the mask untouched; ordinary arrays run in JS', () => {
    simdSwitch.minCount = 0;
    const f = frustum.Frustum.fromMatrix(cullingScenes()[0].m);
    const b = arena.alloc(6 * 10 + 5), mask = arena.allocU8(8);
    b.set(boxesAtFrustum(new Rng(5), cullingScenes()[0], 10, 'geometric'));
    for (const count of [-1, 9, 2.5]) {
      let want = '';
      try { batch.cullBoxes(mask, f, b, count); } catch (e) { want = (e as Error).message.replace('batch.', 'simd.'); }
      expect(want).toMatch(/^simd\.cullBoxes: count must be an integer in \[0, 8\]/);
      expect(() => simd.cullBoxes(mask, f, b, count)).toThrow(want);
    }
    mask.fill(9);
    simd.cullBoxes(mask, f, b, 5);
    expect(Array.from(mask.slice(5))).toEqual([9, 9, 9]);
    const before = simdSwitch.calls;
    const plain = new Uint8Array(10);
    expect(simd.cullBoxes(plain, f, b)).toBe(batch.cullBoxes(new Uint8Array(10), f, b));
    expect(simdSwitch.calls).toBe(before);
  });
});

describe('the fallback: the JS kernels, with the same results', () => {
  const rng = new Rng(1404);
  const m = randomAffine(rng, true);
  const ray = { origin: Float32Array.of(0, 0, -30), direction: Float32Array.of(0.01, -0.02, 1), tMax: Infinity };

  it('SIMD forced off (as on an engine without it): arenas hand out ordinary arrays, kernels run in JS', () => {
    simdSwitch.enabled = false;
    simdSwitch.minCount = 0;
    const arena = simd.createArena(1000);
    const a = arena.alloc(300), o = arena.alloc(300), t = arena.allocF64(50);
    expect(a.buffer.byteLength).toBe(1200);
    expect(t.buffer.byteLength).toBe(400);
    expect(arena.used).toBe(300 + 300 + 100);
    expect(() => arena.alloc(301)).toThrow(RangeError);
    a.set(pointsLike(rng, 100, false));
    const before = simdSwitch.calls;
    for (const kernel of TRANSFORMS) expectSame(simd[kernel](o, a, m), batch[kernel](new Float32Array(300), a, m), kernel);
    const want = new Float64Array(50);
    expect(simd.intersectRayBoxes(t, ray, a)).toBe(batch.intersectRayBoxes(want, ray, a));
    expectSame(t, want, 'intersectRayBoxes');
    const mask = arena.allocU8(50), f = { data: Float32Array.of(1, 0, 0, 1, -1, 0, 0, 1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 0, 1, 1, 0, 0, -1, 1) };
    expect(mask.buffer.byteLength).toBe(50);
    const wantMask = new Uint8Array(50);
    expect(simd.cullBoxes(mask, f, a)).toBe(batch.cullBoxes(wantMask, f, a));
    expectSame(mask, wantMask, 'cullBoxes');
    expect(simdSwitch.calls).toBe(before);
  });

  it('arena views with SIMD switched off at call time, ordinary arrays, other arenas, short batches and partial overlaps take the JS path', () => {
    const A = simd.createArena(4096), B = simd.createArena(4096);
    const a = A.alloc(600), o = A.alloc(600), other = B.alloc(600), plain = new Float32Array(600);
    a.set(adversarialBoxes(rng, 100));
    const cases: [string, () => void][] = [
      ['ordinary out', () => simd.transformPoints(plain, a, m)],
      ['ordinary input', () => simd.transformPoints(o, plain, m)],
      ['another arena', () => simd.transformBoxes(other, a, m)],
      ['short batch', () => simd.transformPoints(o, a, m, simdSwitch.minCount - 1)],
      ['Float32Array distances', () => simd.intersectRayBoxes(o, ray, a)],
      ['switched off', () => { simdSwitch.enabled = false; simd.transformNormals(o, a, m); simdSwitch.enabled = true; }],
    ];
    for (const [what, call] of cases) {
      const before = simdSwitch.calls;
      call();
      expect(simdSwitch.calls, what).toBe(before);
    }
    // a partial overlap gives what batch gives on the same overlap
    simdSwitch.minCount = 0;
    for (const shift of [3, 6, -3, 1]) {
      const view = new Float32Array(a.buffer, a.byteOffset + 64, 300);
      const out = new Float32Array(a.buffer, a.byteOffset + 64 + 4 * shift, 300);
      const copy = new Float32Array(600);
      copy.set(new Float32Array(a.buffer, a.byteOffset, 600));
      const refView = new Float32Array(copy.buffer, 64, 300), refOut = new Float32Array(copy.buffer, 64 + 4 * shift, 300);
      batch.transformPoints(refOut, refView, m);
      const before = simdSwitch.calls;
      simd.transformPoints(out, view, m);
      expect(simdSwitch.calls, `shift ${shift}`).toBe(before);
      expectSame(new Float32Array(a.buffer, a.byteOffset, 600), copy, `overlap shifted by ${shift}`);
    }
  });

  it('a view over the scratch area is never used as elements', () => {
    simdSwitch.minCount = 0;
    const A = simd.createArena(4096);
    const a = A.alloc(30);
    const scratch = new Float32Array(a.buffer, 0, 30);
    scratch.fill(1);
    const before = simdSwitch.calls;
    simd.transformPoints(scratch, scratch, m);
    expect(simdSwitch.calls).toBe(before);
    expectSame(scratch, batch.transformPoints(new Float32Array(30), new Float32Array(30).fill(1), m), 'scratch');
  });
});

describe('counts and arenas', () => {
  it('counts are checked as in batch: an integer in [0, what every array holds], else RangeError; a count leaves the rest untouched', () => {
    simdSwitch.minCount = 0;
    const A = simd.createArena(4096);
    const a = A.alloc(30), o = A.alloc(27), t = A.allocF64(4);
    a.fill(1);
    const m = randomAffine(new Rng(3));
    const ray = { origin: [0, 0, 0], direction: [1, 1, 1], tMax: Infinity };
    for (const kernel of ['transformPoints', 'transformVectors', 'transformNormals'] as const) {
      expect(() => simd[kernel](o, a, m, 10), kernel).toThrow(RangeError);
      expect(() => simd[kernel](o, a, m, -1), kernel).toThrow(RangeError);
      expect(() => simd[kernel](o, a, m, 2.5), kernel).toThrow(RangeError);
      o.fill(9);
      simd[kernel](o, a, m, 5);
      expect(Array.from(o.slice(15)), kernel).toEqual(new Array(12).fill(9));
      expectSame(o.slice(0, 15), batch[kernel](new Float32Array(15), a, m, 5), kernel);
    }
    expect(() => simd.transformBoxes(o, a, m, 5)).toThrow(RangeError);
    expect(() => simd.intersectRayBoxes(t, ray, a, 5)).toThrow(RangeError);
    expect(simd.intersectRayBoxes(t, ray, a, 4)).toBe(4);
  });

  it('a bad count names the same limit as batch (the least of the whole elements of each array, lengths past 2^32 too)', () => {
    const A = simd.createArena(4096);
    const m = randomAffine(new Rng(4));
    const ray = { origin: [0, 0, 0], direction: [1, 1, 1], tMax: Infinity };
    const message = (call: () => unknown): string => {
      try { call(); } catch (e) { if (e instanceof RangeError) return e.message; throw e; }
      return 'no error';
    };
    const transforms = [
      ['transformPoints', batch.transformPoints, simd.transformPoints],
      ['transformVectors', batch.transformVectors, simd.transformVectors],
      ['transformNormals', batch.transformNormals, simd.transformNormals],
      ['transformBoxes', batch.transformBoxes, simd.transformBoxes],
    ] as const;
    // array-likes whose length alone is read before the count is refused
    const huge = (length: number) => ({ length }) as unknown as Float32Array;
    const shapes: [Float32Array, Float32Array][] = [[A.alloc(31), A.alloc(26)], [A.alloc(25), A.alloc(40)], [huge(3 * 2 ** 32 + 2), huge(6 * 2 ** 32 + 5)]];
    for (const [input, out] of shapes) {
      for (const count of [-1, 2.5, 1e12, NaN]) {
        for (const [name, js, wasm] of transforms) {
          const want = message(() => js(out, input, m, count)).replace('batch.', 'simd.');
          expect(want).toMatch(/^simd\.\w+: count must be an integer in \[0, \d+\]/);
          expect(message(() => wasm(out, input, m, count)), `${name} ${count}`).toBe(want);
        }
        const t = input.length > 1e9 ? (huge(2 ** 32 + 1) as unknown as Float64Array) : A.allocF64(3);
        const want = message(() => batch.intersectRayBoxes(t, ray, input, count)).replace('batch.', 'simd.');
        expect(message(() => simd.intersectRayBoxes(t, ray, input, count)), `intersectRayBoxes ${count}`).toBe(want);
      }
    }
  });

  it('an arena hands out zeroed, 16-byte aligned views that never detach, counts alignment in its capacity, and refuses more', () => {
    const A = simd.createArena(44);
    const a = A.alloc(3);
    const b = A.allocF64(3);
    const c = A.alloc(0);
    const u = A.allocU8(5);
    expect(A.capacity).toBe(44);
    expect(A.used).toBe(4 + 8 + 4);
    for (const v of [a, b, c, u]) expect(v.byteOffset % 16).toBe(0);
    expect(Array.from(u)).toEqual([0, 0, 0, 0, 0]);
    expect(() => A.allocU8(-1)).toThrow(RangeError);
    expect(b.byteOffset).toBe(a.byteOffset + 16);
    expect(Array.from(a)).toEqual([0, 0, 0]);
    const d = A.alloc(28);
    expect(() => A.alloc(1)).toThrow(RangeError);
    expect(() => A.allocF64(1)).toThrow(RangeError);
    expect(() => A.allocU8(1)).toThrow(RangeError);
    expect(() => A.alloc(-1)).toThrow(RangeError);
    expect(() => A.alloc(1.5)).toThrow(RangeError);
    expect(a.length + b.length + d.length).toBe(34);
    // the memory never grows: the first view is still attached after the arena is full
    expect(a.byteLength).toBe(12);
    expect(() => simd.createArena(-1)).toThrow(RangeError);
    expect(() => simd.createArena(0.5)).toThrow(RangeError);
    expect(() => simd.createArena(2 ** 30)).toThrow(RangeError);
    expect(simd.createArena(0).used).toBe(0);
  });
});

describe('the agreement check the browser page runs', () => {
  it('finds no difference here, with every call on the SIMD path', () => {
    const r = agreement(simd as never, batch as never, simdSwitch);
    expect(r.failures).toEqual([]);
    expect(r.checks).toBeGreaterThan(1000);
    expect(r.simdCalls).toBe(r.checks);
  });
});
