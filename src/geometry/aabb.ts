/**
 * Axis-aligned bounding boxes: `{ min, max }` corner pairs, closed (a point on a face is inside).
 *
 * The empty box is `min = +Infinity, max = −Infinity` on every axis: it is the identity of
 * {@link union} and {@link expandByPoint}, contains nothing, and stays empty under {@link transform}.
 * Free functions take structural types ({@link AABBLike}), so plain `{ min: [..], max: [..] }`
 * objects work; the {@link AABB} class (last in this file) holds one `Float32Array` of 6.
 *
 * @module raymath/aabb
 */
import { AFFINE_SUM_ERROR, BOX_IN, F32_STEP, FLOAT32_TINY, boundAffineTight, boundCorners, boundUnbounded } from './boxbound.js';
import { checkFloat32, checkNumbers } from '../core/validate.js';
import { formatTuple, fromJSONNumbers, inspectable, jsonObject, toJSONNumbers, type JSONNumber } from '../core/serialize.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from './ray.js';
import { Vec3 } from '../core/vec3.js';

/** A box given by its minimum and maximum corners. */
export interface AABBLike {
  /** The minimum corner `(x, y, z)` (`+Infinity` on every axis for the empty box). */
  min: ReadonlyNumArray;
  /** The maximum corner `(x, y, z)` (`−Infinity` on every axis for the empty box). */
  max: ReadonlyNumArray;
}

/** A writable box (the `out` of the functions here). */
export interface MutableAABBLike {
  /** The minimum corner, written in place. */
  min: NumArray;
  /** The maximum corner, written in place. */
  max: NumArray;
}

/** A packed list of points: `[x0, y0, z0, x1, y1, z1, …]`, or an array of 3-element points. */
export type PointList = ReadonlyNumArray | ReadonlyArray<ReadonlyNumArray>;

// pbrt-v4 §6.1.2 / Higham: γ(n) = n·u / (1 − n·u) with u = 2^-53, the unit roundoff of a double.
const UNIT_ROUNDOFF = 1.1102230246251565e-16;
const GAMMA3 = (3 * UNIT_ROUNDOFF) / (1 - 3 * UNIT_ROUNDOFF);
/**
 * The factor `1 + 2·γ(3)` (in double) on every slab's far distance and on `tMax` in {@link intersectRay}:
 * it covers the three roundings of each slab distance, so a ray that touches the box exactly is not
 * reported as a miss. The one pad of `intersectRay`, `intersectRayInverse` and `batch.intersectRayBoxes`.
 * Derivation: docs/ray-box.md.
 */
export const RAY_FAR_PAD = 1 + 2 * GAMMA3;

/** A new empty box (an {@link AABB}). */
export function create(): AABB {
  return new AABB();
}

/** Sets `out` to the box with corners `min` and `max` (copied as given, not sorted). Returns `out`. */
export function set<T extends MutableAABBLike>(out: T, min: ReadonlyNumArray, max: ReadonlyNumArray): T {
  const a0 = min[0], a1 = min[1], a2 = min[2];
  const b0 = max[0], b1 = max[1], b2 = max[2];
  out.min[0] = a0; out.min[1] = a1; out.min[2] = a2;
  out.max[0] = b0; out.max[1] = b1; out.max[2] = b2;
  return out;
}

/** Copies `box` into `out`. Returns `out`. */
export function copy<T extends MutableAABBLike>(out: T, box: AABBLike): T {
  return set(out, box.min, box.max);
}

/** Sets `out` to the empty box (`min = +Infinity`, `max = −Infinity`). Returns `out`. */
export function makeEmpty<T extends MutableAABBLike>(out: T): T {
  out.min[0] = Infinity; out.min[1] = Infinity; out.min[2] = Infinity;
  out.max[0] = -Infinity; out.max[1] = -Infinity; out.max[2] = -Infinity;
  return out;
}

/**
 * True when the box contains no point: `min > max` on some axis (the empty box, or an inverted
 * one). A box with `min == max` (a point, a flat box) is not empty. A NaN corner counts as not empty.
 */
export function isEmpty(box: AABBLike): boolean {
  const a = box.min, b = box.max;
  return a[0] > b[0] || a[1] > b[1] || a[2] > b[2];
}

/**
 * The smallest box containing the given points, written to `out`. `points` is either packed
 * (`[x0, y0, z0, x1, …]`, any `ArrayLike<number>`; trailing elements that do not make a whole point
 * are ignored) or an array of 3-element points, decided once from the first element. No points give
 * the empty box. Does not validate (`AABB.fromPoints` does). Returns `out`.
 */
export function fromPoints<T extends MutableAABBLike>(out: T, points: PointList): T {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity;
  let x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  if (points.length > 0 && typeof points[0] === 'number') {
    const p = points as ReadonlyNumArray;
    const n = p.length - (p.length % 3);
    for (let i = 0; i < n; i += 3) {
      const x = p[i], y = p[i + 1], z = p[i + 2];
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
      if (z < z0) z0 = z;
      if (z > z1) z1 = z;
    }
  } else {
    const list = points as ReadonlyArray<ReadonlyNumArray>;
    for (let i = 0; i < list.length; i++) {
      const q = list[i];
      const x = q[0], y = q[1], z = q[2];
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
      if (z < z0) z0 = z;
      if (z > z1) z1 = z;
    }
  }
  out.min[0] = x0; out.min[1] = y0; out.min[2] = z0;
  out.max[0] = x1; out.max[1] = y1; out.max[2] = z1;
  return out;
}

/**
 * The smallest box containing boxes `a` and `b`, written to `out` (may alias either).
 * An empty operand leaves the other unchanged. Returns `out`.
 */
export function union<T extends MutableAABBLike>(out: T, a: AABBLike, b: AABBLike): T {
  const a0 = a.min[0], a1 = a.min[1], a2 = a.min[2], a3 = a.max[0], a4 = a.max[1], a5 = a.max[2];
  const b0 = b.min[0], b1 = b.min[1], b2 = b.min[2], b3 = b.max[0], b4 = b.max[1], b5 = b.max[2];
  out.min[0] = b0 < a0 ? b0 : a0;
  out.min[1] = b1 < a1 ? b1 : a1;
  out.min[2] = b2 < a2 ? b2 : a2;
  out.max[0] = b3 > a3 ? b3 : a3;
  out.max[1] = b4 > a4 ? b4 : a4;
  out.max[2] = b5 > a5 ? b5 : a5;
  return out;
}

/**
 * The smallest box containing `box` and the point `p`, written to `out` (may alias either).
 * The empty box expanded by `p` is the point box `[p, p]`. A NaN coordinate of `p` is ignored. Returns `out`.
 */
export function expandByPoint<T extends MutableAABBLike>(out: T, box: AABBLike, p: ReadonlyNumArray): T {
  const a0 = box.min[0], a1 = box.min[1], a2 = box.min[2], a3 = box.max[0], a4 = box.max[1], a5 = box.max[2];
  const x = p[0], y = p[1], z = p[2];
  out.min[0] = x < a0 ? x : a0;
  out.min[1] = y < a1 ? y : a1;
  out.min[2] = z < a2 ? z : a2;
  out.max[0] = x > a3 ? x : a3;
  out.max[1] = y > a4 ? y : a4;
  out.max[2] = z > a5 ? z : a5;
  return out;
}

/**
 * True when the closed boxes `a` and `b` share at least one point (touching faces count).
 * An empty box intersects nothing.
 */
export function intersects(a: AABBLike, b: AABBLike): boolean {
  const amin = a.min, amax = a.max, bmin = b.min, bmax = b.max;
  return (
    amin[0] <= bmax[0] && amax[0] >= bmin[0] &&
    amin[1] <= bmax[1] && amax[1] >= bmin[1] &&
    amin[2] <= bmax[2] && amax[2] >= bmin[2] &&
    // both boxes must be non-empty: the tests above alone accept an empty box inside a big one
    amin[0] <= amax[0] && amin[1] <= amax[1] && amin[2] <= amax[2] &&
    bmin[0] <= bmax[0] && bmin[1] <= bmax[1] && bmin[2] <= bmax[2]
  );
}

/** True when `p` lies in the closed box (on a face counts). The empty box contains nothing; a NaN coordinate is outside. */
export function containsPoint(box: AABBLike, p: ReadonlyNumArray): boolean {
  const a = box.min, b = box.max;
  const x = p[0], y = p[1], z = p[2];
  return x >= a[0] && x <= b[0] && y >= a[1] && y <= b[1] && z >= a[2] && z <= b[2];
}

/** The centre `(min + max) / 2`, written to `out`. The empty box gives NaN (it has no centre). Returns `out`. */
export function center<T extends NumArray>(out: T, box: AABBLike): T {
  const a = box.min, b = box.max;
  const x = 0.5 * (a[0] + b[0]), y = 0.5 * (a[1] + b[1]), z = 0.5 * (a[2] + b[2]);
  out[0] = x; out[1] = y; out[2] = z;
  return out;
}

/**
 * The half-extents `(max − min) / 2` (the `e` of Arvo's centre/extent form), written to `out`.
 * The empty box gives `(0, 0, 0)`. Returns `out`.
 */
export function extents<T extends NumArray>(out: T, box: AABBLike): T {
  const a = box.min, b = box.max;
  const x = 0.5 * (b[0] - a[0]), y = 0.5 * (b[1] - a[1]), z = 0.5 * (b[2] - a[2]);
  const empty = !(x >= 0 && y >= 0 && z >= 0);
  out[0] = empty ? 0 : x; out[1] = empty ? 0 : y; out[2] = empty ? 0 : z;
  return out;
}

/** Surface area `2(xy + yz + zx)` of the box's sides (the SAH's measure). The empty box gives 0. */
export function surfaceArea(box: AABBLike): number {
  const a = box.min, b = box.max;
  const x = b[0] - a[0], y = b[1] - a[1], z = b[2] - a[2];
  if (!(x >= 0 && y >= 0 && z >= 0)) return 0;
  return 2 * (x * y + y * z + z * x);
}

/**
 * A box containing the image of `box` under the column-major 4×4 `m`, written to `out` (may be `box`).
 * Affine `m` (last row `0 0 0 1`): Arvo's per-axis min/max sums; into a float32 `out` from float32
 * inputs the smallest float32 box containing the exact image (an exact map returns the box unchanged),
 * else the double bound rounded outward. Projective `m`: the hull of the eight corners divided by `w`,
 * or the infinite box when the box reaches `w = 0`. A `Float64Array` or plain-array `out` keeps the
 * double bound. Empty stays empty; an infinite side stays unbounded on the axes it reaches. Assumes a
 * finite `m` and no NaN corner. Returns `out`. Conservative results: docs/conventions.md; derivation
 * and edge cases: docs/box-bounds.md.
 */
// Arvo, "Transforming Axis-Aligned Bounding Boxes", Graphics Gems (1990).
export function transform<T extends MutableAABBLike>(out: T, box: AABBLike, m: ReadonlyNumArray): T {
  const lo = box.min, hi = box.max;
  const x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
  if (x0 > x1 || y0 > y1 || z0 > z1) return makeEmpty(out);
  const affine = m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1;
  // float32 storage is rounded outward (boxbound.ts); doubles keep the double bound
  const f32 = out.min instanceof Float32Array || out.max instanceof Float32Array;
  // an infinite side (e.g. a box an earlier projective transform made unbounded) would give 0·∞ = NaN below
  if (!(x1 - x0 + (y1 - y0) + (z1 - z0) < Infinity)) {
    BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
    boundUnbounded(out.min, 0, out.max, 0, m, affine, f32);
  } else if (affine) {
    // Arvo's affine bound: keep in sync with src/kernels/batch.ts:transformBoxes (docs/box-bounds.md
    // says why it is written out); checked bit for bit by
    // test/kernels/batch.test.ts "batch.transformBoxes equals aabb.transform exactly" and
    // test/fuzz/geometry.fuzz.test.ts "transformBoxes equals aabb.transform per box"
    const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6];
    const m8 = m[8], m9 = m[9], m10 = m[10], m12 = m[12], m13 = m[13], m14 = m[14];
    let a: number, b: number;
    a = m0 * x0; b = m0 * x1;
    let nx = a < b ? a : b, fx = a < b ? b : a;
    a = m4 * y0; b = m4 * y1;
    nx += a < b ? a : b; fx += a < b ? b : a;
    a = m8 * z0; b = m8 * z1;
    nx += a < b ? a : b; fx += a < b ? b : a;
    a = m1 * x0; b = m1 * x1;
    let ny = a < b ? a : b, fy = a < b ? b : a;
    a = m5 * y0; b = m5 * y1;
    ny += a < b ? a : b; fy += a < b ? b : a;
    a = m9 * z0; b = m9 * z1;
    ny += a < b ? a : b; fy += a < b ? b : a;
    a = m2 * x0; b = m2 * x1;
    let nz = a < b ? a : b, fz = a < b ? b : a;
    a = m6 * y0; b = m6 * y1;
    nz += a < b ? a : b; fz += a < b ? b : a;
    a = m10 * z0; b = m10 * z1;
    nz += a < b ? a : b; fz += a < b ? b : a;
    nx += m12; ny += m13; nz += m14;
    fx += m12; fy += m13; fz += m14;
    if (f32) {
      // the tightest float32 box (docs/box-bounds.md has the argument): the sum's double error e, each
      // bound rounded to its nearest float32 g and stepped outward when v − g shows the exact bound
      // is beyond g; undecided (|v − g| ≤ e) or beyond the float32 range, the exact cold path
      const sx = Math.abs(x0) + Math.abs(x1);
      const sy = Math.abs(y0) + Math.abs(y1);
      const sz = Math.abs(z0) + Math.abs(z1);
      const ex = AFFINE_SUM_ERROR * (Math.abs(m0) * sx + Math.abs(m4) * sy + Math.abs(m8) * sz + Math.abs(m12)) + FLOAT32_TINY;
      const ey = AFFINE_SUM_ERROR * (Math.abs(m1) * sx + Math.abs(m5) * sy + Math.abs(m9) * sz + Math.abs(m13)) + FLOAT32_TINY;
      const ez = AFFINE_SUM_ERROR * (Math.abs(m2) * sx + Math.abs(m6) * sy + Math.abs(m10) * sz + Math.abs(m14)) + FLOAT32_TINY;
      // (branch-free: the step times 0 or 1; a NaN from ±Infinity goes cold, so Math.max may see it)
      let g: number, d: number, ok = 1;
      g = Math.fround(nx); d = nx - g; ok &= +(Math.abs(d) > ex);
      nx = Math.fround(g - Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d < 0));
      g = Math.fround(fx); d = fx - g; ok &= +(Math.abs(d) > ex);
      fx = Math.fround(g + Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d > 0));
      g = Math.fround(ny); d = ny - g; ok &= +(Math.abs(d) > ey);
      ny = Math.fround(g - Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d < 0));
      g = Math.fround(fy); d = fy - g; ok &= +(Math.abs(d) > ey);
      fy = Math.fround(g + Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d > 0));
      g = Math.fround(nz); d = nz - g; ok &= +(Math.abs(d) > ez);
      nz = Math.fround(g - Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d < 0));
      g = Math.fround(fz); d = fz - g; ok &= +(Math.abs(d) > ez);
      fz = Math.fround(g + Math.max(F32_STEP * Math.abs(g), FLOAT32_TINY) * +(d > 0));
      // a bound at ±Infinity (rounded there unchecked, or NaN from a step off it) goes cold too
      if (ok === 0 || !(fx - nx + (fy - ny) + (fz - nz) < Infinity)) {
        BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
        boundAffineTight(out.min, 0, out.max, 0, m);
        return out;
      }
    }
    const lo2 = out.min, hi2 = out.max;
    lo2[0] = nx; lo2[1] = ny; lo2[2] = nz;
    hi2[0] = fx; hi2[1] = fy; hi2[2] = fz;
  } else {
    BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
    boundCorners(out.min, 0, out.max, 0, m, f32);
  }
  return out;
}

// Slab test (Kay & Kajiya 1986; Williams et al. 2005, An Efficient and Robust Ray-Box Intersection
// Algorithm) with pbrt-v4's far-distance pad (Pharr, Jakob, Humphreys, §6.1.2). The two entry points
// below repeat the same slab code on purpose (each stays small enough for a caller's loop to inline it
// whole); why, and how ±0, NaN and the empty box come out: docs/ray-box.md.

/**
 * Distance along the ray to where it enters the closed box: the smallest `t` in `[0, ray.tMax]` with
 * `origin + t·direction` in the box (`0` when the origin is inside or on a face), in units of
 * `direction` (not renormalized); `Infinity` on a miss, never NaN. Conservative: the far distances and
 * `tMax` are padded by {@link RAY_FAR_PAD}, so a ray that touches the box exactly (an edge, a corner, a
 * face it lies in, `t = tMax`) hits, clamped to `tMax`. A NaN in the ray, or a negative `tMax`, misses;
 * the empty box is missed by every ray. Assumes no NaN corner (±Infinity is fine). Takes `1/d` once per
 * call ({@link intersectRayInverse} reuses it across boxes). Edge cases: docs/ray-box.md.
 */
export function intersectRay(box: AABBLike, ray: RayLike): number {
  // keep in sync with src/geometry/aabb.ts:intersectRayInverse and src/kernels/batch.ts:intersectRayBoxes
  // (copies for speed, bench family aabb); checked bit for bit by
  // test/fuzz/geometry.fuzz.test.ts "intersectRay, intersectRayInverse and batch.intersectRayBoxes agree bit for bit"
  const o = ray.origin, d = ray.direction, lo = box.min, hi = box.max;
  const ox = o[0], oy = o[1], oz = o[2], ix = 1 / d[0], iy = 1 / d[1], iz = 1 / d[2];
  const l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
  let n = h0, f = l0;
  if (ix >= 0) { n = l0; f = h0; }
  let t0 = (n - ox) * ix, t1 = (f - ox) * ix * RAY_FAR_PAD;
  t0 = t0 > 0 ? t0 : 0;
  const tMax = ray.tMax, tFar = tMax * RAY_FAR_PAD;
  t1 = t1 < tFar ? t1 : tFar;
  n = h1; f = l1;
  if (iy >= 0) { n = l1; f = h1; }
  let tn = (n - oy) * iy, tf = (f - oy) * iy * RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  if (t0 > t1) return Infinity;
  n = h2; f = l2;
  if (iz >= 0) { n = l2; f = h2; }
  tn = (n - oz) * iz;
  tf = (f - oz) * iz * RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  // `t0 <= t1` is also false when tMax is NaN (t1 then stays NaN); a NaN origin or direction
  // drops out of the comparisons above, so it is caught here, on the hit path only
  return t0 <= t1 && ix === ix && iy === iy && iz === iz && ox === ox && oy === oy && oz === oz ? (t0 < tMax ? t0 : tMax) : Infinity;
}

/**
 * The reciprocal direction as {@link intersectRayInverse} takes it: doubles (a `Float64Array` or a
 * plain array). A `Float32Array` is refused by the type: `1/d` rounded to float32 is off by far more
 * than the far-distance pad covers, and exact grazing hits would miss (docs/stability.md counts them).
 */
export type InverseDirection = Float64Array | ReadonlyArray<number>;

/**
 * {@link intersectRay} with the reciprocal direction precomputed, for one ray against many boxes (a
 * BVH walk): bit for bit its result for the same ray. `inverseDirection` of `raymath/ray` computes
 * `invDirection` (see {@link InverseDirection}); a ±0 component gives ±Infinity, both signs work.
 * @param invDirection `1 / direction` per component, in double
 * @param tMax the largest parameter the ray reaches
 * @returns the entry distance in `[0, tMax]`, or `Infinity` on a miss (never NaN)
 */
export function intersectRayInverse(box: AABBLike, origin: ReadonlyNumArray, invDirection: InverseDirection, tMax: number): number {
  // keep in sync with src/geometry/aabb.ts:intersectRay (the same slab code); checked bit for bit by
  // test/fuzz/geometry.fuzz.test.ts "intersectRay, intersectRayInverse and batch.intersectRayBoxes agree bit for bit"
  const lo = box.min, hi = box.max;
  const ox = origin[0], oy = origin[1], oz = origin[2], ix = invDirection[0], iy = invDirection[1], iz = invDirection[2];
  const l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
  let n = h0, f = l0;
  if (ix >= 0) { n = l0; f = h0; }
  let t0 = (n - ox) * ix, t1 = (f - ox) * ix * RAY_FAR_PAD;
  t0 = t0 > 0 ? t0 : 0;
  const tFar = tMax * RAY_FAR_PAD;
  t1 = t1 < tFar ? t1 : tFar;
  n = h1; f = l1;
  if (iy >= 0) { n = l1; f = h1; }
  let tn = (n - oy) * iy, tf = (f - oy) * iy * RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  if (t0 > t1) return Infinity;
  n = h2; f = l2;
  if (iz >= 0) { n = l2; f = h2; }
  tn = (n - oz) * iz;
  tf = (f - oz) * iz * RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  return t0 <= t1 && ix === ix && iy === iy && iz === iz && ox === ox && oy === oy && oz === oz ? (t0 < tMax ? t0 : tMax) : Infinity;
}

/** True when both boxes have exactly equal corners (`===`: `−0` equals `+0`, a NaN corner equals nothing). */
export function exactEquals(a: AABBLike, b: AABBLike): boolean {
  const p = a.min, q = a.max, r = b.min, s = b.max;
  return p[0] === r[0] && p[1] === r[1] && p[2] === r[2] && q[0] === s[0] && q[1] === s[1] && q[2] === s[2];
}


// ---------------------------------------------------------------------------------------------
// Argument checks of the factories (cold path)

/**
 * Validates a {@link PointList} for a factory: an array-like of numbers (packed) or an array of
 * 3-number points. TypeError naming `where` for anything else (a non-number or NaN entry included).
 */
function checkPointList(points: unknown, where: string): void {
  if (points === null || typeof points !== 'object' || typeof (points as ArrayLike<unknown>).length !== 'number') {
    throw new TypeError(`${where}: points must be an array-like of numbers or an array of 3-number points, got ${points === null ? 'null' : typeof points}`);
  }
  const list = points as ArrayLike<unknown>;
  if (list.length === 0) return;
  if (typeof list[0] === 'number') {
    for (let i = 0; i < list.length; i++) {
      const v = list[i];
      checkFloat32(v, where, `points[${i}]`);
    }
  } else {
    for (let i = 0; i < list.length; i++) checkNumbers(list[i], 3, where, `points[${i}]`, true);
  }
}

/** `AABB { min: Vec3(…), max: Vec3(…) }` in Node's `util.inspect` and `console.log`. */
function inspectAABB(this: AABB): string {
  return `AABB { min: ${formatTuple('Vec3', this.data, 0, 3)}, max: ${formatTuple('Vec3', this.data, 3, 3)} }`;
}

/**
 * An axis-aligned box stored in one `Float32Array` of 6 (`min` then `max`); `box.min` and
 * `box.max` are {@link Vec3} views of it. Methods forward to the free functions above and mutate
 * `this`. `toJSON`/`fromJSON` round-trip bit for bit (±Infinity and −0 included); Node's
 * `util.inspect` shows `AABB { min: Vec3(…), max: Vec3(…) }`. Input rules: docs/conventions.md.
 */
export class AABB extends /*@__PURE__*/ inspectable<AABB>(inspectAABB) {
  /** The six stored floats: `min.x, min.y, min.z, max.x, max.y, max.z`. */
  readonly data: Float32Array;
  /** The minimum corner (a view of `data[0..2]`). */
  readonly min: Vec3;
  /** The maximum corner (a view of `data[3..5]`). */
  readonly max: Vec3;

  /**
   * The box with corners `min` and `max`, copied as given (not sorted); with neither, the empty box
   * (`min = +Infinity`, `max = −Infinity`). Validates: only one of them → TypeError; a corner of the
   * wrong length → RangeError; NaN or a non-number → TypeError; beyond the float32 range → RangeError.
   * @param min the minimum corner (3 numbers or an iterable of them, ±Infinity allowed)
   * @param max the maximum corner
   */
  constructor(min?: Iterable<number> | ReadonlyNumArray, max?: Iterable<number> | ReadonlyNumArray) {
    super();
    const data = new Float32Array(6);
    this.data = data;
    this.min = Vec3.view(data.buffer, 0);
    this.max = Vec3.view(data.buffer, 12);
    if (min === undefined && max === undefined) {
      makeEmpty(this);
      return;
    }
    if (min === undefined || max === undefined) throw new TypeError('AABB: give both min and max, or neither');
    // the validated copies are what is stored (an iterable can be read only once)
    const a = checkNumbers(min, 3, 'AABB', 'min', true);
    const b = checkNumbers(max, 3, 'AABB', 'max', true);
    set(this, a, b);
  }

  /**
   * The smallest box around the given points (packed or an array of points; see {@link fromPoints}).
   * Validates: `points` must be an array-like of numbers or an array of 3-number points (TypeError
   * otherwise, NaN included). No points give the empty box.
   */
  static fromPoints(points: PointList): AABB {
    checkPointList(points, 'AABB.fromPoints');
    return fromPoints(new AABB(), points);
  }

  /**
   * The box a {@link toJSON} result describes (also after `JSON.stringify`/`JSON.parse`), bit for bit.
   * TypeError or RangeError, naming the field, on any other shape.
   */
  static fromJSON(json: unknown): AABB {
    const o = jsonObject(json, 'AABB.fromJSON');
    return new AABB(fromJSONNumbers(o.min, 3, 'AABB.fromJSON', 'min'), fromJSONNumbers(o.max, 3, 'AABB.fromJSON', 'max'));
  }

  /** `{ min: [x, y, z], max: [x, y, z] }`, with ±Infinity and −0 as strings (JSON cannot carry them). */
  toJSON(): {
    /** The minimum corner `[x, y, z]`. */
    min: JSONNumber[];
    /** The maximum corner `[x, y, z]`. */
    max: JSONNumber[];
  } {
    return { min: toJSONNumbers(this.data, 3), max: toJSONNumbers(this.data.subarray(3, 6), 3) };
  }

  /** A new box with this box's corners. */
  clone(): AABB {
    return copy(new AABB(), this);
  }
  /** Copies `box`'s corners into this box (rounded to float32 on store). Returns `this`. */
  copy(box: AABBLike): this {
    return copy(this, box);
  }
  /** Sets this box to the empty box (`min = +Infinity`, `max = −Infinity`). Returns `this`. */
  makeEmpty(): this {
    return makeEmpty(this);
  }
  /** True when this box contains no point (`min > max` on some axis; see {@link isEmpty}). */
  isEmpty(): boolean {
    return isEmpty(this);
  }
  /** Grows this box to the smallest one containing it and `box` (an empty `box` changes nothing). Returns `this`. */
  union(box: AABBLike): this {
    return union(this, this, box);
  }
  /** Grows this box to contain the point `p` (a NaN coordinate is ignored). Returns `this`. */
  expandByPoint(p: ReadonlyNumArray): this {
    return expandByPoint(this, this, p);
  }
  /** True when this closed box and `box` share a point (touching counts; an empty box meets nothing). */
  intersects(box: AABBLike): boolean {
    return intersects(this, box);
  }
  /** True when `p` lies in this closed box (on a face counts; a NaN coordinate is outside). */
  containsPoint(p: ReadonlyNumArray): boolean {
    return containsPoint(this, p);
  }
  /** Replaces this box by the bound of its image under `m` (see {@link transform}). Returns `this`. */
  transform(m: ReadonlyNumArray): this {
    return transform(this, this, m);
  }
  /** Entry distance of `ray` into this box in `[0, ray.tMax]`, or `Infinity` on a miss (see {@link intersectRay}). */
  intersectRay(ray: RayLike): number {
    return intersectRay(this, ray);
  }
  /** The centre `(min + max) / 2` as a new {@link Vec3} (NaN for the empty box). */
  center(): Vec3;
  /** The centre `(min + max) / 2`, written to `out` (NaN for the empty box). Returns `out`. */
  center<T extends NumArray>(out: T): T;
  center(out: NumArray = new Vec3()): NumArray {
    return center(out, this);
  }
  /** The half-extents `(max − min) / 2` as a new {@link Vec3} (`(0, 0, 0)` for the empty box). */
  extents(): Vec3;
  /** The half-extents `(max − min) / 2`, written to `out` (`(0, 0, 0)` for the empty box). Returns `out`. */
  extents<T extends NumArray>(out: T): T;
  extents(out: NumArray = new Vec3()): NumArray {
    return extents(out, this);
  }
  /** Surface area `2(xy + yz + zx)` (0 for the empty box; see {@link surfaceArea}). */
  surfaceArea(): number {
    return surfaceArea(this);
  }
}
