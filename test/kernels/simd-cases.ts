/**
 * Inputs for the SIMD agreement tests (Node: simd.test.ts; Chromium: test/browser/simd.browser.ts
 * through its page): matrices of every kind, points and boxes with the cases where kernels differ
 * if they differ at all (w = 0, ±0, ±Infinity, NaN, empty, inverted, unbounded), rays with ±0
 * direction components, NaN parts and every tMax regime, and `agreement`, the whole check as one
 * function returning what failed.
 */
import { perspective64, randomAffine, randomProjective } from '../../oracle/box.js';
import { grazingCases, randomBox } from '../../oracle/raybox.js';
import { Rng } from '../../oracle/rng.js';

type Matrix = ArrayLike<number>;
export interface TestRay { origin: ArrayLike<number>; direction: ArrayLike<number>; tMax: number }

/** Index of the first element where `got` and `want` differ (`Object.is`: −0 ≠ 0, NaN = NaN), or −1. */
export function firstDifference(got: ArrayLike<number>, want: ArrayLike<number>): number {
  if (got.length !== want.length) return Math.min(got.length, want.length);
  for (let i = 0; i < got.length; i++) if (!Object.is(got[i], want[i])) return i;
  return -1;
}

export function matrices(rng: Rng): [string, Matrix][] {
  const out: [string, Matrix][] = [];
  for (let i = 0; i < 3; i++) out.push([`affine ${i}`, randomAffine(rng, false)], [`mirror ${i}`, randomAffine(rng, true)],
    [`projective ${i}`, randomProjective(rng)]);
  out.push(['perspective', perspective64(1, 1.5, 0.1, 100)]);
  out.push(['flattening scale (0, 1, 1)', Float32Array.of(0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1)]);
  out.push(['w = 2 everywhere', Float32Array.of(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2)]);
  out.push(['w = x', Float32Array.of(1, 2, 0, 1, 0, 1, -3, 0, 0, 0, 1, 0, 0, 0, 0, 0)]);
  out.push(['w = x, −0 entries (w = −0)', [1, 2, 0, 1, 0, 1, -3, -0, 0, 0, 1, -0, 0, 0, 0, -0]]);
  out.push(['zero', new Float32Array(16)]);
  out.push(['affine with −0 entries', [-0, 0, -0, -0, 0, 1, 0, -0, 0, 0, 1, 0, -0, 5, 0, 1]]);
  out.push(['huge (overflows)', Float32Array.of(3e38, 1, 0, 0, 0, 3e38, 0, 0, 1, 0, -3e38, 0, 3e38, 0, -3e38, 1)]);
  out.push(['number[] affine', Array.from(randomAffine(rng, false), (v) => v * 1.0000001)]);
  // integer entries: integer boxes have exactly representable double bounds (stored as they are,
  // through the exact cold path), other boxes inexact ones
  out.push(['integer affine (exact bounds)', Float32Array.of(2, 0, -1, 0, 1, -3, 0, 0, 0, 1, 4, 0, 5, -7, 0, 1)]);
  // pushes boxes near ±3e38 past the float32 range: bounds beyond it must stay on their side
  out.push(['scale 2, a mirror (bounds beyond float32)', Float32Array.of(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1)]);
  return out;
}

/** `n` triples: mostly ordinary, with zeros of both signs, tiny and huge magnitudes, ±Infinity and NaN. */
export function pointsLike(rng: Rng, n: number, unit: boolean): Float32Array {
  const a = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const kind = rng.int(16);
    for (let k = 0; k < 3; k++) {
      let v = rng.range(-10, 10);
      if (kind === 10) v = rng.next() < 0.5 ? 0 : -0;
      else if (kind === 11) v = rng.logMagnitude(-45, 39);
      else if (kind === 12 && k === 0) v = rng.next() < 0.5 ? Infinity : -Infinity;
      else if (kind === 13 && k === 1) v = NaN;
      else if (kind === 14) v = k === 2 ? 0 : v;
      a[3 * i + k] = v;
    }
    if (unit && kind < 10) {
      const x = a[3 * i], y = a[3 * i + 1], z = a[3 * i + 2], l = Math.hypot(x, y, z);
      a[3 * i] = x / l; a[3 * i + 1] = y / l; a[3 * i + 2] = z / l;
    }
  }
  return a;
}

/**
 * `n` boxes: mostly ordinary, with empty, inverted, point, unbounded, NaN, huge and origin-plane
 * boxes, and for the box rounding: integer boxes (exact double bounds), boxes whose bounds
 * reach past the float32 range under a scale of 2, subnormal boxes and boxes at ±FLOAT32_MAX.
 */
export function adversarialBoxes(rng: Rng, n: number): Float32Array {
  const a = new Float32Array(6 * n);
  const I = Infinity;
  for (let i = 0; i < n; i++) {
    const b = randomBox(rng);
    const box = [b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]];
    const kind = rng.int(30);
    const axis = rng.int(3);
    if (kind === 14) box.splice(0, 6, I, I, I, -I, -I, -I);
    else if (kind === 15) [box[axis], box[axis + 3]] = [box[axis + 3], box[axis]];
    else if (kind === 16) for (let k = 0; k < 3; k++) box[k + 3] = box[k];
    else if (kind === 17) box[axis] = -I;
    else if (kind === 18) box[axis + 3] = I;
    else if (kind === 19) box[rng.int(6)] = NaN;
    else if (kind === 20) { box[axis] = -3e38; box[axis + 3] = 3e38; }
    else if (kind === 21) { box[axis] = 0; box[axis + 3] = Math.abs(box[axis + 3]) + 1; }
    else if (kind === 22) { box[axis] = -Math.abs(box[axis]) - 1; box[axis + 3] = 0; }
    else if (kind === 23) box.splice(0, 6, -I, -I, -I, I, I, I);
    else if (kind === 24 || kind === 25) {
      for (let k = 0; k < 3; k++) { box[k] = rng.int(17) - 8; box[k + 3] = box[k] + rng.int(9); }
    } else if (kind === 26) {
      // one axis wholly beyond ±1.7e38: under a scale of 2 its min (or max) passes FLOAT32_MAX
      const s = rng.next() < 0.5 ? 1 : -1;
      const lo = rng.range(1.8e38, 2.5e38), hi = rng.range(2.6e38, 3.4e38);
      box[axis] = s > 0 ? lo : -hi; box[axis + 3] = s > 0 ? hi : -lo;
    } else if (kind === 27) {
      for (let k = 0; k < 3; k++) { box[k] = rng.logMagnitude(-45, -38); box[k + 3] = box[k] + Math.abs(rng.logMagnitude(-45, -38)); }
    } else if (kind === 28) { box[axis] = 3.4028234663852886e38; box[axis + 3] = 3.4028234663852886e38; }
    else if (kind === 29) { box[axis] = -3.4028234663852886e38; box[axis + 3] = rng.next() < 0.5 ? -3.4028234663852886e38 : 3.4028234663852886e38; }
    a.set(box, 6 * i);
  }
  return a;
}

/**
 * The entry distance of the ray `o + t·d` into box `j` of `boxes` by the slab test without pads
 * (`max(0, (near − o)·(1/d))` over the axes), or `Infinity` when the unpadded slabs do not overlap.
 */
function entryDistance(o: ArrayLike<number>, d: ArrayLike<number>, boxes: Float32Array, j: number): number {
  let t0 = 0, t1 = Infinity;
  for (let k = 0; k < 3; k++) {
    const inv = 1 / d[k], lo = boxes[6 * j + k], hi = boxes[6 * j + 3 + k];
    const a = (lo - o[k]) * inv, b = (hi - o[k]) * inv;
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  return t0 <= t1 ? t0 : Infinity;
}

/**
 * Rays against `boxes`: aimed at box centres, random, along the axes with ±0 components, in the
 * planes x = 0, with NaN parts and every tMax regime, and rays whose `tMax` touches a box: the
 * entry distance `t` times `1`, `1 − 2^-52`, `1 − 2^-51` (a hit only with the far pad on `tMax`,
 * at `tMax`), `1 − 2^-48` (a miss) and `1 + 2^-52`.
 */
export function adversarialRays(rng: Rng, boxes: Float32Array): [string, TestRay][] {
  const out: [string, TestRay][] = [];
  const n = boxes.length / 6;
  const at = (o: number[], d: number[], tMax = Infinity): TestRay => ({ origin: Float32Array.from(o), direction: Float32Array.from(d), tMax });
  for (let r = 0; r < 6; r++) {
    const o = [rng.range(-30, 30), rng.range(-30, 30), rng.range(-30, 30)];
    const j = n > 0 ? rng.int(n) : 0;
    const c = n > 0 ? [0, 1, 2].map((k) => (boxes[6 * j + k] + boxes[6 * j + 3 + k]) / 2) : [1, 2, 3];
    const d = c.map((v, k) => (Number.isFinite(v) ? v - o[k] : 1));
    out.push([`aimed ${r}`, at(o, d)]);
    out.push([`random ${r}`, at(o, [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)], rng.range(0, 60))]);
  }
  out.push(['+z from the origin, ±0 in x and y', at([0, 0, 0], [0, -0, 1])]);
  out.push(['−x from the origin, ±0 in y and z', at([0, 0, 0], [-1, 0, -0])]);
  out.push(['in the plane x = 0, d.x = −0', at([0, -20, 1], [-0, 1, 0.25])]);
  out.push(['in the plane x = 0, d.x = +0', at([0, 5, -20], [0, 0, 1])]);
  out.push(['zero direction', at([0, 0, 0], [0, 0, 0])]);
  out.push(['zero direction, −0', at([1, 2, 3], [-0, -0, -0])]);
  out.push(['NaN origin', at([NaN, 0, 0], [0, 0, 1])]);
  out.push(['NaN direction', at([0, 0, 0], [0, NaN, 1])]);
  out.push(['NaN tMax', at([0, 0, -20], [0.1, 0.1, 1], NaN)]);
  out.push(['negative tMax', at([0, 0, -20], [0.1, 0.1, 1], -1)]);
  out.push(['tMax 0', at([0, 0, 0], [0.1, 0.1, 1], 0)]);
  out.push(['origin at −Infinity', at([-Infinity, 0, 0], [1, 0, 0])]);
  out.push(['tiny direction (1/d overflows)', at([0.5, 0.5, -20], [1e-40, -1e-40, 1])]);
  for (let r = 0, tries = 0; r < 4 && n > 0 && tries < 100; tries++) {
    const o = Float32Array.of(rng.range(-30, 30), rng.range(-30, 30), rng.range(-30, 30));
    const j = rng.int(n);
    const c = [0, 1, 2].map((k) => (boxes[6 * j + k] + boxes[6 * j + 3 + k]) / 2);
    const d = Float32Array.from(c, (v, k) => v - o[k]);
    const t = entryDistance(o, d, boxes, j);
    if (!(t > 0 && t < Infinity)) continue;
    for (const f of [1, 1 - 2 ** -52, 1 - 2 ** -51, 1 - 2 ** -48, 1 + 2 ** -52]) out.push([`tMax touching box ${j} (×${f})`,
      at(Array.from(o), Array.from(d), t * f)]);
    r++;
  }
  return out;
}

/**
 * Frustum planes (24 numbers, `[x, y, z, d]` × 6) for the culling agreement: the Gribb–Hartmann
 * planes of a perspective and of a random projective matrix (rows combined here in double, then
 * rounded to float32), random planes, planes with ±0 and NaN components, planes through the
 * origin (where the pad's absolute floor decides for tiny boxes), huge and tiny ones.
 */
export function frustums(rng: Rng): [string, { data: Float32Array }][] {
  const out: [string, { data: Float32Array }][] = [];
  const fromMatrix = (m: ArrayLike<number>): Float32Array => {
    const d = new Float32Array(24);
    for (let p = 0; p < 6; p++) {
      const r = p >> 1, sign = p & 1 ? -1 : 1;
      for (let c = 0; c < 4; c++) d[4 * p + c] = m[4 * c + 3] + sign * m[4 * c + r];
    }
    return d;
  };
  out.push(['perspective', { data: fromMatrix(perspective64(1, 1.5, 0.1, 100)) }]);
  out.push(['projective', { data: fromMatrix(randomProjective(rng)) }]);
  for (let i = 0; i < 3; i++) out.push([`random planes ${i}`,
    { data: Float32Array.from({ length: 24 }, (_, k) => (k % 4 === 3 ? rng.range(-5, 5) : rng.range(-1, 1))) }]);
  const zeros = Float32Array.from({ length: 24 }, (_, k) => (k % 4 === 3 ? rng.range(0, 8) : [0, -0, 1, -1][rng.int(4)]));
  out.push(['±0 and ±1 normals', { data: zeros }]);
  // d = ±0: tiny boxes near the origin are within the absolute floor of the pad
  out.push(['planes through the origin', { data: Float32Array.from(zeros, (v, k) => (k % 4 === 3 ? (k & 4 ? -0 : 0) : v)) }]);
  const nan = Float32Array.from(zeros);
  nan[5] = NaN;
  out.push(['a NaN component', { data: nan }]);
  out.push(['huge and tiny planes', { data: Float32Array.from({ length: 24 }, (_, k) => rng.logMagnitude(-40, 38) * (k % 4 === 3 ? 1 : 1e-3)) }]);
  return out;
}

/** The simd module's surface that `agreement` exercises (the module itself, passed in so the page and Node share this code). */
export interface SimdLike {
  supported: boolean;
  createArena(capacity: number): { alloc(length: number): Float32Array; allocF64(length: number): Float64Array; allocU8(length: number): Uint8Array };
  transformPoints(out: Float32Array, a: Float32Array, m: Matrix, count?: number): Float32Array;
  transformVectors(out: Float32Array, a: Float32Array, m: Matrix, count?: number): Float32Array;
  transformNormals(out: Float32Array, a: Float32Array, m: Matrix, count?: number): Float32Array;
  transformBoxes(out: Float32Array, a: Float32Array, m: Matrix, count?: number): Float32Array;
  intersectRayBoxes(outT: Float64Array, ray: TestRay, boxes: Float32Array, count?: number): number;
  cullBoxes(outMask: Uint8Array, frustum: { data: ArrayLike<number> }, boxes: Float32Array, count?: number): number;
}
export type BatchLike = Omit<SimdLike, 'supported' | 'createArena'>;

/**
 * Every kernel of `simd` against `batch` on arena arrays (separate out and in place), counts 0–5,
 * 63–65 and 257, every matrix kind, adversarial elements, rays and frustums. `switches` forces the SIMD
 * path at every count. Returns the number of comparisons, SIMD calls made and the failures.
 */
export function agreement(simd: SimdLike, batch: BatchLike, switches: { minCount: number; calls: number },
  seed = 1405): { checks: number; simdCalls: number; failures: string[] } {
  const rng = new Rng(seed);
  const failures: string[] = [];
  const arena = simd.createArena(1 << 22);
  const minCount = switches.minCount;
  const calls0 = switches.calls;
  switches.minCount = 0;
  let checks = 0;
  const check = (got: ArrayLike<number>, want: ArrayLike<number>, what: string) => {
    checks++;
    const i = firstDifference(got, want);
    if (i >= 0 && failures.length < 20) failures.push(`${what}: element ${i} = ${got[i]}, batch ${want[i]}`);
  };
  try {
    const ms = matrices(rng);
    for (const n of [0, 1, 2, 3, 4, 5, 63, 64, 65, 257]) {
      for (const kernel of ['transformPoints', 'transformVectors', 'transformNormals', 'transformBoxes'] as const) {
        const input = kernel === 'transformBoxes' ? adversarialBoxes(rng, n) : pointsLike(rng, n, kernel === 'transformNormals');
        for (const [name, m] of ms) {
          const want = batch[kernel](new Float32Array(input.length), input, m);
          const a = arena.alloc(input.length), o = arena.alloc(input.length);
          a.set(input);
          check(simd[kernel](o, a, m), want, `${kernel} n=${n} ${name}`);
          check(simd[kernel](a, a, m), want, `${kernel} n=${n} ${name} in place`);
        }
      }
      const boxes = adversarialBoxes(rng, n);
      const b = arena.alloc(boxes.length);
      b.set(boxes);
      const rays = adversarialRays(rng, boxes);
      const cs = grazingCases(seed + n, 8);
      for (const c of cs) rays.push(['grazing', c.ray]);
      for (const [name, ray] of rays) {
        const want = new Float64Array(n), t = arena.allocF64(n);
        const wantHits = batch.intersectRayBoxes(want, ray, boxes);
        const hits = simd.intersectRayBoxes(t, ray, b);
        if (hits !== wantHits && failures.length < 20) failures.push(`intersectRayBoxes n=${n} ${name}: ${hits} hits, batch ${wantHits}`);
        check(t, want, `intersectRayBoxes n=${n} ${name}`);
      }
      for (const [name, f] of frustums(rng)) {
        const want = new Uint8Array(n), mask = arena.allocU8(n);
        const wantKept = batch.cullBoxes(want, f, boxes);
        const kept = simd.cullBoxes(mask, f, b);
        if (kept !== wantKept && failures.length < 20) failures.push(`cullBoxes n=${n} ${name}: ${kept} kept, batch ${wantKept}`);
        check(mask, want, `cullBoxes n=${n} ${name}`);
      }
    }
  } finally {
    switches.minCount = minCount;
  }
  return { checks, simdCalls: switches.calls - calls0, failures };
}
