/**
 * Transforms and ray tests over packed arrays: points, vectors and normals as `[x0, y0, z0, x1, …]`,
 * boxes as `[minx, miny, minz, maxx, maxy, maxz, …]`. One loop per call, no per-element objects,
 * no allocation. Each function gives, element for element, exactly the result of its per-element
 * counterpart (`vec3.transformPoint`/`transformVector`/`transformNormal`, `aabb.transform`,
 * `aabb.intersectRay`).
 *
 * Counts: every function takes an optional `count` (number of elements); by default it is the
 * number of whole elements every array of the call holds (the least of `floor(length / stride)`
 * over the input and the output, stride 3 for points, 6 for boxes, 1 for distances). A `count`
 * that is not an integer in `[0, that number]` is a `RangeError` (`validate.checkCount`, once per
 * call), so no kernel reads or writes past an array. `out` may be the input array itself
 * (in-place), but not a different, overlapping view of it. Matrices are 4×4 column-major, translation in `m[12..14]`.
 *
 * @module raymath/batch
 */
import { checkCount } from '../core/validate.js';
import { available } from './count.js';
import { divideByW } from '../core/vec3.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from '../geometry/ray.js';
import { RAY_FAR_PAD } from '../geometry/aabb.js';
import { AFFINE_SUM_ERROR, BOX_IN, F32_STEP, FLOAT32_TINY, boundAffineTight, boundCorners, boundUnbounded } from '../geometry/boxbound.js';
import { dominantAxis, exactSignDifference, settleDistance, T_MARGIN } from '../geometry/watertight.js';
import type { FrustumLike } from '../geometry/frustum.js';

/** Scratch of transformPoints' w = 0 branch (doubles, so the values stored are divideByW's). */
const W_ZERO = /*@__PURE__*/ new Float64Array(3);
// settleDistance's vertex offsets [ia, ib, ic] for intersectRayTriangles.
const TRIANGLE_AT = /*@__PURE__*/ new Float64Array(3);

/**
 * Points `p` mapped by `m` with the divide by `w`, point for point exactly `vec3.transformPoint`:
 * `out_i = (M·(p_i, 1)).xyz / w`. When `m`'s last row is `0 0 0 1` (affine, tested once per call) the
 * divide is skipped. A point with `w = 0` becomes the point at infinity in the direction of
 * `(M·(p, 1)).xyz` (each nonzero component ±Infinity, zero components 0). Returns `out`.
 */
export function transformPoints<T extends NumArray>(out: T, points: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  // keep in sync with src/kernels/simd.wat's transformPoints; checked bit for bit by
  // test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  const n = 3 * checkCount('batch.transformPoints', count, available(points.length, out.length, 3));
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7];
  const m8 = m[8], m9 = m[9], m10 = m[10], m11 = m[11], m12 = m[12], m13 = m[13], m14 = m[14], m15 = m[15];
  if (m3 === 0 && m7 === 0 && m11 === 0 && m15 === 1) {
    for (let i = 0; i < n; i += 3) {
      const x = points[i], y = points[i + 1], z = points[i + 2];
      out[i] = m0 * x + m4 * y + m8 * z + m12;
      out[i + 1] = m1 * x + m5 * y + m9 * z + m13;
      out[i + 2] = m2 * x + m6 * y + m10 * z + m14;
    }
  } else {
    for (let i = 0; i < n; i += 3) {
      const x = points[i], y = points[i + 1], z = points[i + 2];
      const w = m3 * x + m7 * y + m11 * z + m15;
      const tx = m0 * x + m4 * y + m8 * z + m12;
      const ty = m1 * x + m5 * y + m9 * z + m13;
      const tz = m2 * x + m6 * y + m10 * z + m14;
      if (w !== 0) {
        out[i] = tx / w;
        out[i + 1] = ty / w;
        out[i + 2] = tz / w;
      } else {
        // the point at infinity in the direction (tx, ty, tz): vec3.divideByW's rule, called on
        // this cold branch only (the w ≠ 0 division above is written inline for the loop's speed)
        divideByW(W_ZERO, tx, ty, tz, 0);
        out[i] = W_ZERO[0];
        out[i + 1] = W_ZERO[1];
        out[i + 2] = W_ZERO[2];
      }
    }
  }
  return out;
}

/**
 * Vectors mapped by `m`'s upper 3×3 (translation and the last row ignored), vector for vector exactly
 * `vec3.transformVector`. Returns `out`.
 */
export function transformVectors<T extends NumArray>(out: T, vectors: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  // keep in sync with src/kernels/simd.wat's transformVectors; checked bit for bit by
  // test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  const n = 3 * checkCount('batch.transformVectors', count, available(vectors.length, out.length, 3));
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  for (let i = 0; i < n; i += 3) {
    const x = vectors[i], y = vectors[i + 1], z = vectors[i + 2];
    out[i] = m0 * x + m4 * y + m8 * z;
    out[i + 1] = m1 * x + m5 * y + m9 * z;
    out[i + 2] = m2 * x + m6 * y + m10 * z;
  }
  return out;
}

/**
 * Normals mapped by the inverse transpose of `m`'s upper 3×3 M and normalized, exactly as
 * `vec3.transformNormal`: computed as `sign(det M) · cof(M) · n` (`cof(M) = det M · M^-T`, so no
 * division; the sign of det is taken once per call). A singular M (e.g. a zero scale) still gives
 * the right direction where one exists; a normal that maps to zero stays zero, never NaN. Under a
 * mirror (det < 0) outward normals stay outward, as with the inverse transpose. Returns `out`.
 */
export function transformNormals<T extends NumArray>(out: T, normals: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = 3 * checkCount('batch.transformNormals', count, available(normals.length, out.length, 3));
  const a0 = m[0], a1 = m[1], a2 = m[2], b0 = m[4], b1 = m[5], b2 = m[6], c0 = m[8], c1 = m[9], c2 = m[10];
  // columns of the cofactor matrix: b×c, c×a, a×b, once per call (vec3.transformNormal per element
  // would recompute them per normal). keep in sync with src/core/vec3.ts:transformNormal; checked
  // bit for bit by test/kernels/batch.test.ts "transformNormals = vec3.transformNormal per element";
  // and with src/kernels/simd.wat's transformNormals: test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  const k0 = b1 * c2 - b2 * c1, k1 = b2 * c0 - b0 * c2, k2 = b0 * c1 - b1 * c0;
  const l0 = c1 * a2 - c2 * a1, l1 = c2 * a0 - c0 * a2, l2 = c0 * a1 - c1 * a0;
  const p0 = a1 * b2 - a2 * b1, p1 = a2 * b0 - a0 * b2, p2 = a0 * b1 - a1 * b0;
  const negative = a0 * k0 + a1 * k1 + a2 * k2 < 0;
  for (let i = 0; i < n; i += 3) {
    const x = normals[i], y = normals[i + 1], z = normals[i + 2];
    const u = k0 * x + l0 * y + p0 * z;
    const v = k1 * x + l1 * y + p1 * z;
    const w = k2 * x + l2 * y + p2 * z;
    let s = u * u + v * v + w * w;
    if (s > 0) {
      s = 1 / Math.sqrt(s);
      if (negative) s = -s;
    }
    out[i] = u * s;
    out[i + 1] = v * s;
    out[i + 2] = w * s;
  }
  return out;
}

/**
 * Boxes (6 numbers each: `minx miny minz maxx maxy maxz`) mapped by `m`, box for box exactly
 * `aabb.transform`: into a `Float32Array` with float32 inputs and an affine `m`, the tightest float32
 * box containing the exact image, else the outward-rounded double bound; a `Float64Array` or plain
 * `out` keeps the double bound. Arvo's min/max sums for an affine `m` (tested once per call), the
 * eight divided corners for a projective one (the infinite box where a box reaches `w = 0`). Empty
 * boxes stay empty. Returns `out`. Conservative results: docs/conventions.md; docs/box-bounds.md.
 * @param count number of boxes (default: as many as `boxes` and `out` both hold)
 */
// Arvo, "Transforming Axis-Aligned Bounding Boxes", Graphics Gems (1990).
export function transformBoxes<T extends NumArray>(out: T, boxes: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = 6 * checkCount('batch.transformBoxes', count, available(boxes.length, out.length, 6));
  const f32 = out instanceof Float32Array;
  if (!(m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1)) return transformBoxesProjective(out, boxes, m, n, f32);
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6];
  const m8 = m[8], m9 = m[9], m10 = m[10], m12 = m[12], m13 = m[13], m14 = m[14];
  // per-axis error weights of the outward rounding (docs/box-bounds.md): |m_ij| and |t_i|
  const a0 = Math.abs(m0), a1 = m1 < 0 ? -m1 : m1, a2 = m2 < 0 ? -m2 : m2, a4 = m4 < 0 ? -m4 : m4;
  const a5 = Math.abs(m5), a6 = m6 < 0 ? -m6 : m6, a8 = m8 < 0 ? -m8 : m8, a9 = m9 < 0 ? -m9 : m9;
  const a10 = Math.abs(m10), a12 = m12 < 0 ? -m12 : m12, a13 = m13 < 0 ? -m13 : m13, a14 = m14 < 0 ? -m14 : m14;
  for (let i = 0; i < n; i += 6) {
    const x0 = boxes[i], y0 = boxes[i + 1], z0 = boxes[i + 2], x1 = boxes[i + 3], y1 = boxes[i + 4], z1 = boxes[i + 5];
    if (x0 > x1 || y0 > y1 || z0 > z1) {
      out[i] = Infinity; out[i + 1] = Infinity; out[i + 2] = Infinity;
      out[i + 3] = -Infinity; out[i + 4] = -Infinity; out[i + 5] = -Infinity;
      continue;
    }
    if (!(x1 - x0 + (y1 - y0) + (z1 - z0) < Infinity)) {
      BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
      boundUnbounded(out, i, out, i + 3, m, true, f32);
      continue;
    }
    // Arvo's affine bound: keep in sync with src/geometry/aabb.ts:transform (docs/box-bounds.md says
    // why it is written out); checked bit for bit by test/kernels/batch.test.ts "batch.transformBoxes
    // equals aabb.transform exactly" and test/fuzz/geometry.fuzz.test.ts "transformBoxes equals
    // aabb.transform per box"; and with src/kernels/simd.wat's transformBoxes (its `(; tightest box ;)` block for
    // the `if (f32)` one below): test/kernels/simd.test.ts "simd.transformBoxes rounds to the tightest float32 box as
    // batch does" and "simd transforms equal the batch kernels bit for bit"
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
      const ex = AFFINE_SUM_ERROR * (a0 * sx + a4 * sy + a8 * sz + a12) + FLOAT32_TINY;
      const ey = AFFINE_SUM_ERROR * (a1 * sx + a5 * sy + a9 * sz + a13) + FLOAT32_TINY;
      const ez = AFFINE_SUM_ERROR * (a2 * sx + a6 * sy + a10 * sz + a14) + FLOAT32_TINY;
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
        boundAffineTight(out, i, out, i + 3, m);
        continue;
      }
    }
    out[i] = nx; out[i + 1] = ny; out[i + 2] = nz;
    out[i + 3] = fx; out[i + 4] = fy; out[i + 5] = fz;
  }
  return out;
}

/** {@link transformBoxes} for a projective `m`, over the first `n` numbers (whole boxes) of `boxes`. */
function transformBoxesProjective<T extends NumArray>(out: T, boxes: ReadonlyNumArray, m: ReadonlyNumArray, n: number, f32: boolean): T {
  for (let i = 0; i < n; i += 6) {
    const x0 = boxes[i], y0 = boxes[i + 1], z0 = boxes[i + 2], x1 = boxes[i + 3], y1 = boxes[i + 4], z1 = boxes[i + 5];
    if (x0 > x1 || y0 > y1 || z0 > z1) {
      out[i] = Infinity; out[i + 1] = Infinity; out[i + 2] = Infinity;
      out[i + 3] = -Infinity; out[i + 4] = -Infinity; out[i + 5] = -Infinity;
    } else if (!(x1 - x0 + (y1 - y0) + (z1 - z0) < Infinity)) {
      BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
      boundUnbounded(out, i, out, i + 3, m, false, f32);
    } else {
      BOX_IN[0] = x0; BOX_IN[1] = y0; BOX_IN[2] = z0; BOX_IN[3] = x1; BOX_IN[4] = y1; BOX_IN[5] = z1;
      boundCorners(out, i, out, i + 3, m, f32);
    }
  }
  return out;
}

/**
 * One ray against many boxes (6 numbers each): `outT[i]` is the entry distance into box `i` in
 * `[0, ray.tMax]`, or `Infinity` on a miss, box for box exactly `aabb.intersectRay` (the same padded,
 * NaN-safe slab test, with `1/d` taken once per call). A NaN in the ray misses every box.
 * @param outT one distance per box written (a `Float64Array` keeps the doubles)
 * @param count number of boxes (default: as many as `boxes` and `outT` both hold)
 * @returns the number of hits
 */
// Williams et al. 2005 slab test; far pad from pbrt-v4 §6.1.2.
export function intersectRayBoxes(outT: NumArray, ray: RayLike, boxes: ReadonlyNumArray, count?: number): number {
  const n = 6 * checkCount('batch.intersectRayBoxes', count, available(boxes.length, 6 * outT.length, 6));
  const o = ray.origin, d = ray.direction, tMax = ray.tMax, tFar = tMax * RAY_FAR_PAD;
  const ox = o[0], oy = o[1], oz = o[2];
  const ix = 1 / d[0], iy = 1 / d[1], iz = 1 / d[2];
  if (!(ix === ix && iy === iy && iz === iz && ox === ox && oy === oy && oz === oz)) {
    for (let j = 0; j < n / 6; j++) outT[j] = Infinity;
    return 0;
  }
  // slab planes by direction sign, chosen once: offsets of the near and far plane in a box record
  const nxo = ix >= 0 ? 0 : 3, fxo = 3 - nxo;
  const nyo = iy >= 0 ? 1 : 4, fyo = 5 - nyo;
  const nzo = iz >= 0 ? 2 : 5, fzo = 7 - nzo;
  let hits = 0;
  // the slab test of aabb.intersectRay per box: keep in sync with src/geometry/aabb.ts:intersectRay;
  // checked bit for bit by test/fuzz/geometry.fuzz.test.ts "intersectRay, intersectRayInverse and
  // batch.intersectRayBoxes agree bit for bit" and test/kernels/batch.test.ts "batch.intersectRayBoxes
  // equals aabb.intersectRay exactly"; and with src/kernels/simd.wat's intersectRayBoxes:
  // test/kernels/simd.test.ts "simd.intersectRayBoxes equals batch.intersectRayBoxes bit for bit"
  for (let i = 0, j = 0; i < n; i += 6, j++) {
    let t0 = 0, t1 = tFar;
    let tn = (boxes[i + nxo] - ox) * ix, tf = (boxes[i + fxo] - ox) * ix * RAY_FAR_PAD;
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
    tn = (boxes[i + nyo] - oy) * iy; tf = (boxes[i + fyo] - oy) * iy * RAY_FAR_PAD;
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
    tn = (boxes[i + nzo] - oz) * iz; tf = (boxes[i + fzo] - oz) * iz * RAY_FAR_PAD;
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
    if (t0 <= t1) {
      outT[j] = t0 < tMax ? t0 : tMax;
      hits++;
    } else {
      outT[j] = Infinity;
    }
  }
  return hits;
}

// --- Meshes -----------------------------------------------------------------------------------


/**
 * The nearest triangle of an indexed mesh that the ray meets (both sides hit): `positions` packed
 * `x, y, z` per vertex, `indices` three per triangle. `outHit` (5 numbers) gets `[triangle index, t, b0,
 * b1, b2]` (barycentric weights in index order), or `[-1, Infinity, …]` with the weights untouched on a
 * miss. Returns the index or −1. Bit for bit a loop keeping the smallest `triangle.intersectRay` (ties
 * go to the lowest index; docs/triangle.md). `count` defaults to `floor(indices.length / 3)`. Indices
 * are not checked: one past the end of `positions` reads `undefined`, so that triangle never hits.
 */
// Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1) 2013.
export function intersectRayTriangles(outHit: NumArray, ray: RayLike, positions: ReadonlyNumArray, indices: ReadonlyNumArray, count?: number): number {
  const n = checkCount('batch.intersectRayTriangles', count, (indices.length / 3) | 0);
  const o = ray.origin, d = ray.direction;
  // the ray's frame, once per call; keep in sync with triangle.intersectRay (tested bit for bit)
  const kz = dominantAxis(d), kx = kz === 2 ? 0 : kz + 1, ky = kx === 2 ? 0 : kx + 1;
  const dz = d[kz], sx = -d[kx] / dz, sy = -d[ky] / dz, sz = 1 / dz;
  const ox = o[kx], oy = o[ky], oz = o[kz];
  const tMax = ray.tMax;
  let best = -1, tBest = tMax, b0 = 0, b1 = 0, b2 = 0;
  for (let i = 0, j = 0; i < n; i++, j += 3) {
    const ia = 3 * indices[j], ib = 3 * indices[j + 1], ic = 3 * indices[j + 2];
    // the watertight test, as triangle.intersectRay writes it: keep in sync with
    // src/geometry/watertight.ts intersectRayWith (test/kernels/meshes.test.ts checks bit for bit)
    const az = positions[ia + kz] - oz, bz = positions[ib + kz] - oz, cz = positions[ic + kz] - oz;
    const ax = positions[ia + kx] - ox + sx * az, ay = positions[ia + ky] - oy + sy * az;
    const bx = positions[ib + kx] - ox + sx * bz, by = positions[ib + ky] - oy + sy * bz;
    const cx = positions[ic + kx] - ox + sx * cz, cy = positions[ic + ky] - oy + sy * cz;
    let e0 = bx * cy - by * cx;
    let e1 = cx * ay - cy * ax;
    if (e0 * e1 < 0) continue;
    let e2 = ax * by - ay * bx;
    if (e0 * e2 < 0 || e1 * e2 < 0) continue;
    if (e0 === 0 || e1 === 0 || e2 === 0) {
      e0 = exactSignDifference(bx, cy, by, cx);
      e1 = exactSignDifference(cx, ay, cy, ax);
      e2 = exactSignDifference(ax, by, ay, bx);
    }
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) continue;
    const det = e0 + e1 + e2;
    if (det === 0) continue;
    const inv = 1 / det;
    const za = az * sz, zb = bz * sz, zc = cz * sz;
    let t = (e0 * za + e1 * zb + e2 * zc) * inv;
    // beyond the nearest hit so far: its settled t (at least min(t, tMax)) cannot be nearer
    if (t > tBest && best >= 0) continue;
    const front = za > 0 && zb > 0 && zc > 0;
    if (!(front && t >= 0 && t * T_MARGIN < tMax)) {
      if (front && t > tMax * T_MARGIN) continue;
      const at = TRIANGLE_AT;
      at[0] = ia; at[1] = ib; at[2] = ic;
      t = settleDistance(t, ray, positions, positions, positions, at);
      if (t === Infinity) continue;
    }
    // tBest shrinks to the nearest hit so far; a later triangle at the same t keeps the lower index
    if (t < tBest || best < 0) {
      best = i; tBest = t;
      b0 = e0 * inv; b1 = e1 * inv; b2 = e2 * inv;
    }
  }
  outHit[0] = best;
  if (best < 0) {
    outHit[1] = Infinity;
  } else {
    outHit[1] = tBest; outHit[2] = b0; outHit[3] = b1; outHit[4] = b2;
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Culling
// ---------------------------------------------------------------------------------------------

/**
 * Frustum culling of packed boxes (`[minx, miny, minz, maxx, maxy, maxz, …]`): `outMask[i] = 1` when
 * box `i` is kept (it may meet the frustum), `0` when it is provably outside; returns how many are
 * kept. Box for box the answer of `frustum.intersectsAABB` (the conservative p-vertex test, same
 * arithmetic, bit for bit): each plane's nearest-corner offsets are chosen once per call. `count`
 * (boxes) defaults to the most that `boxes` and `outMask` both hold; checked by `validate.checkCount`.
 */
export function cullBoxes(outMask: Uint8Array, frustum: FrustumLike, boxes: ReadonlyNumArray, count?: number): number {
  // the limit is not count.ts's (one mask byte per box): keep in sync with src/kernels/simd.ts:cullBoxes;
  // test/kernels/simd.test.ts "counts as batch.cullBoxes: the least of whole boxes and mask bytes …" compares them
  const whole = (boxes.length / 6) | 0;
  const n = checkCount('batch.cullBoxes', count, whole < outMask.length ? whole : outMask.length);
  const P = frustum.data;
  const x0 = P[0], y0 = P[1], z0 = P[2], d0 = P[3];
  const ix0 = x0 > 0 ? 3 : 0, iy0 = y0 > 0 ? 4 : 1, iz0 = z0 > 0 ? 5 : 2;
  const x1 = P[4], y1 = P[5], z1 = P[6], d1 = P[7];
  const ix1 = x1 > 0 ? 3 : 0, iy1 = y1 > 0 ? 4 : 1, iz1 = z1 > 0 ? 5 : 2;
  const x2 = P[8], y2 = P[9], z2 = P[10], d2 = P[11];
  const ix2 = x2 > 0 ? 3 : 0, iy2 = y2 > 0 ? 4 : 1, iz2 = z2 > 0 ? 5 : 2;
  const x3 = P[12], y3 = P[13], z3 = P[14], d3 = P[15];
  const ix3 = x3 > 0 ? 3 : 0, iy3 = y3 > 0 ? 4 : 1, iz3 = z3 > 0 ? 5 : 2;
  const x4 = P[16], y4 = P[17], z4 = P[18], d4 = P[19];
  const ix4 = x4 > 0 ? 3 : 0, iy4 = y4 > 0 ? 4 : 1, iz4 = z4 > 0 ? 5 : 2;
  const x5 = P[20], y5 = P[21], z5 = P[22], d5 = P[23];
  const ix5 = x5 > 0 ? 3 : 0, iy5 = y5 > 0 ? 4 : 1, iz5 = z5 > 0 ? 5 : 2;
  // keep in sync with frustum.intersectsAABB (pad CULL_PAD = 2^-23, floor CULL_PAD_FLOOR = 2^-80; same
  // arithmetic in the same order, planes unrolled with their nearest-corner offsets chosen once);
  // checked bit for bit by test/kernels/batch.test.ts "gives, box for box, the answer of frustum.intersectsAABB";
  // and with src/kernels/simd.wat's cullBoxes: test/kernels/simd.test.ts "simd.cullBoxes equals batch.cullBoxes bit for bit"
  let kept = 0;
  for (let i = 0, j = 0; j < n; i += 6, j++) {
    if (boxes[i] > boxes[i + 3] || boxes[i + 1] > boxes[i + 4] || boxes[i + 2] > boxes[i + 5]) { outMask[j] = 0; continue; }
    let a: number, b: number, c: number, s: number;
    a = x0 * boxes[i + ix0]; b = y0 * boxes[i + iy0]; c = z0 * boxes[i + iz0];
    s = a + b + c + d0;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d0 < 0 ? -d0 : d0))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    a = x1 * boxes[i + ix1]; b = y1 * boxes[i + iy1]; c = z1 * boxes[i + iz1];
    s = a + b + c + d1;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d1 < 0 ? -d1 : d1))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    a = x2 * boxes[i + ix2]; b = y2 * boxes[i + iy2]; c = z2 * boxes[i + iz2];
    s = a + b + c + d2;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d2 < 0 ? -d2 : d2))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    a = x3 * boxes[i + ix3]; b = y3 * boxes[i + iy3]; c = z3 * boxes[i + iz3];
    s = a + b + c + d3;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d3 < 0 ? -d3 : d3))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    a = x4 * boxes[i + ix4]; b = y4 * boxes[i + iy4]; c = z4 * boxes[i + iz4];
    s = a + b + c + d4;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d4 < 0 ? -d4 : d4))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    a = x5 * boxes[i + ix5]; b = y5 * boxes[i + iy5]; c = z5 * boxes[i + iz5];
    s = a + b + c + d5;
    if (s < 0 && s + 1.1920928955078125e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d5 < 0 ? -d5 : d5))
      < -8.271806125530277e-25) { outMask[j] = 0; continue; }
    outMask[j] = 1;
    kept++;
  }
  return kept;
}

// ---------------------------------------------------------------------------------------------
// Large worlds
// ---------------------------------------------------------------------------------------------

/**
 * Packed double points `[x0, y0, z0, x1, …]` split into float32 pairs, point for point exactly
 * `vec3.splitHighLow`: `high = fround(p)`, `low = fround(p − high)` (low = 0 where high is not
 * finite), so a shader's `high + low` is `p` to about 2^-48 relative. `count` (points) defaults to
 * the most that `points`, `outHigh` and `outLow` all hold; checked by `validate.checkCount`.
 * @returns `outHigh`
 */
export function splitHighLow<T extends NumArray>(outHigh: T, outLow: NumArray, points: ReadonlyNumArray, count?: number): T {
  const a = available(points.length, outHigh.length, 3), b = Math.floor(outLow.length / 3);
  const n = 3 * checkCount('batch.splitHighLow', count, a < b ? a : b);
  // keep in sync with src/core/vec3.ts:splitHighLow (test/kernels/batch.test.ts
  // "splitHighLow = vec3.splitHighLow per element", bit for bit)
  // the guard moved out of the loop: `finite` stays 0 unless some high is ±Infinity or NaN, and
  // then a second pass sets low = 0 where high is not finite (read back from outHigh: in place safe)
  let finite = 0;
  for (let i = 0; i < n; i++) {
    const v = points[i];
    const h = Math.fround(v);
    outHigh[i] = h;
    outLow[i] = Math.fround(v - h);
    finite += h - h;
  }
  if (finite !== 0) {
    for (let i = 0; i < n; i++) {
      const h = outHigh[i];
      if (h - h !== 0) outLow[i] = 0;
    }
  }
  return outHigh;
}
