/**
 * The watertight ray–triangle test behind `triangle.intersectRay`, `triangle.intersectRayFrontFace`
 * and `batch.intersectRayTriangles`: the ray frame, the edge functions with their zeros settled by
 * an error-free product, and the decision of `t`. Internal (not a package subpath).
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from './ray.js';

// Unit roundoff of a double and pbrt-v4's γ(n) = n·u / (1 − n·u) (pbrt-v4 §6.8.1).
const U = 2 ** -53;
function gamma(n: number): number {
  return (n * U) / (1 - n * U);
}
const GAMMA2 = /*@__PURE__*/ gamma(2), GAMMA3 = /*@__PURE__*/ gamma(3), GAMMA5 = /*@__PURE__*/ gamma(5);

// Veltkamp's split constant 2^27 + 1 for Dekker's error-free product (no FMA in JS).
const SPLIT = 134217729;

// The rounding error of the double product `p = fl(x·y)`: x·y = p + error exactly (Dekker 1971).
function productError(x: number, y: number, p: number): number {
  let c = SPLIT * x;
  const xh = c - (c - x), xl = x - xh;
  c = SPLIT * y;
  const yh = c - (c - y), yl = y - yh;
  return xh * yh - p + xh * yl + xl * yh + xl * yl;
}

/**
 * `x1·y2 − x2·y1` with a correct sign: the difference of the two rounded products plus the
 * difference of their exact rounding errors. The watertight test's fallback when an edge function
 * rounds to 0.
 */
export function exactSignDifference(x1: number, y2: number, x2: number, y1: number): number {
  const p = x1 * y2, q = x2 * y1;
  return p - q + (productError(x1, y2, p) - productError(x2, y1, q));
}

/**
 * The axis of the largest `|direction|` component (pbrt-v4's `MaxComponentIndex`; 2 for a zero or
 * NaN direction): the watertight test's `kz`, with `kx = kz + 1`, `ky = kx + 1` (mod 3) and the
 * shear `(−d_kx / d_kz, −d_ky / d_kz, 1 / d_kz)`.
 */
export function dominantAxis(d: ReadonlyNumArray): number {
  const ax = Math.abs(d[0]), ay = Math.abs(d[1]), az = Math.abs(d[2]);
  return ax > ay ? (ax > az ? 0 : 2) : ay > az ? 1 : 2;
}

/**
 * The relative margin of the fast decision of `t`: when all three vertices lie strictly in front of
 * the origin along the dominant axis, a `t ≥ 0` with `t·T_MARGIN < tMax` is a hit without the error
 * bound and a `t > tMax·T_MARGIN` a miss. Everything else goes to {@link settleDistance}.
 * keep in sync with batch.intersectRayTriangles (test/kernels/meshes.test.ts, bit for bit).
 */
export const T_MARGIN = 1 + 2 ** -20;

/**
 * pbrt-v4's bound δt on the rounding error of the watertight test's `t` (pbrt-v4 §6.8.4, with the
 * double unit roundoff), in units of `t` whatever the direction's length: the errors of the sheared
 * `x, y` grow with the unscaled depths `mzu`, those of `t` with the scaled ones `mzs`.
 */
function tErrorBound(mx: number, my: number, mzu: number, mzs: number, me: number, inv: number): number {
  const deltaX = GAMMA5 * (mx + mzu), deltaY = GAMMA5 * (my + mzu), deltaZ = GAMMA3 * mzs;
  const deltaE = 2 * (GAMMA2 * mx * my + deltaY * mx + deltaX * my);
  return 3 * (GAMMA3 * me * mzs + deltaE * mzs + deltaZ * me) * Math.abs(inv);
}

const BITS = /*@__PURE__*/ new Float64Array(1);
const WORDS = /*@__PURE__*/ new BigUint64Array(BITS.buffer);

// x · 2^1074 as an exact BigInt (every finite double is an integer multiple of 2^-1074).
function scaled(x: number): bigint {
  BITS[0] = x;
  const w = WORDS[0];
  const e = Number((w >> 52n) & 0x7ffn);
  let m = w & 0xfffffffffffffn;
  if (e > 0) m = (m | 0x10000000000000n) << BigInt(e - 1);
  return w >> 63n ? -m : m;
}

/**
 * Where the exact `t` of the line through `o` along `d` and the plane of `pqr` lies, from
 * `t = num / den` (`den = d · n`, n = (q − p) × (r − p); `num = (p − o) · n`, both scaled by the
 * same power of 2): −1 below 0, 0 at 0 exactly, 1 in `(0, tMax]`, 2 beyond `tMax`; 3 when `den = 0`.
 */
function exactPlace(ray: RayLike, p: ReadonlyNumArray, ia: number, q: ReadonlyNumArray, ib: number, r: ReadonlyNumArray, ic: number): number {
  const o = ray.origin, d = ray.direction, tMax = ray.tMax;
  const ox = scaled(o[0]), oy = scaled(o[1]), oz = scaled(o[2]);
  const ax = scaled(p[ia]) - ox, ay = scaled(p[ia + 1]) - oy, az = scaled(p[ia + 2]) - oz;
  const bx = scaled(q[ib]) - ox, by = scaled(q[ib + 1]) - oy, bz = scaled(q[ib + 2]) - oz;
  const cx = scaled(r[ic]) - ox, cy = scaled(r[ic + 1]) - oy, cz = scaled(r[ic + 2]) - oz;
  const ux = bx - ax, uy = by - ay, uz = bz - az, vx = cx - ax, vy = cy - ay, vz = cz - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  let den = scaled(d[0]) * nx + scaled(d[1]) * ny + scaled(d[2]) * nz;
  let num = ax * nx + ay * ny + az * nz;
  if (den === 0n) return 3;
  if (den < 0n) { den = -den; num = -num; }
  if (num <= 0n) return num < 0n ? -1 : 0;
  // num / den ≤ tMax  ⇔  num · 2^1074 ≤ (tMax · 2^1074) · den
  return tMax === Infinity || num << 1074n <= scaled(tMax) * den ? 1 : 2;
}

// settleDistance's offsets for vertices at the start of their arrays (never written).
const AT_ZERO = /*@__PURE__*/ new Float64Array(3);

/**
 * The watertight test's decision of a computed `t` (the edge functions said the ray crosses the
 * triangle): a hit iff the exact `t` of the inputs lies in `[0, ray.tMax]`. Returns the distance
 * (`t` clamped to `[0, tMax]`, exactly 0 when the origin is in the triangle's plane) or `Infinity`.
 * Certain cases by the error bound and the exact signs of the vertex depths; the rest exactly
 * (BigInt; a cold path, it allocates). Vertices at `p[ia..]`, `q[ib..]`, `r[ic..]`, `at = [ia, ib, ic]`.
 */
export function settleDistance(t: number, ray: RayLike, p: ReadonlyNumArray, q: ReadonlyNumArray, r: ReadonlyNumArray, at: Float64Array): number {
  const ia = at[0], ib = at[1], ic = at[2];
  const tMax = ray.tMax;
  // NaN (a NaN input, a zero direction), an overflowing t and a negative tMax miss
  if (!(tMax >= 0) || !(t > -Infinity && t < Infinity)) return Infinity;
  const o = ray.origin, d = ray.direction;
  const kz = dominantAxis(d), kx = kz === 2 ? 0 : kz + 1, ky = kx === 2 ? 0 : kx + 1;
  const dz = d[kz], sx = -d[kx] / dz, sy = -d[ky] / dz, sz = 1 / dz;
  const ox = o[kx], oy = o[ky], oz = o[kz];
  const az = p[ia + kz] - oz, bz = q[ib + kz] - oz, cz = r[ic + kz] - oz;
  // a difference of doubles has the exact sign: all depths behind the origin is a miss, all in front a t > 0
  const front = dz > 0 ? az > 0 && bz > 0 && cz > 0 : az < 0 && bz < 0 && cz < 0;
  const behind = dz > 0 ? az < 0 && bz < 0 && cz < 0 : az > 0 && bz > 0 && cz > 0;
  if (behind) return Infinity;
  const ax = p[ia + kx] - ox + sx * az, ay = p[ia + ky] - oy + sy * az;
  const bx = q[ib + kx] - ox + sx * bz, by = q[ib + ky] - oy + sy * bz;
  const cx = r[ic + kx] - ox + sx * cz, cy = r[ic + ky] - oy + sy * cz;
  const e0 = bx * cy - by * cx, e1 = cx * ay - cy * ax, e2 = ax * by - ay * bx;
  const abs = Math.abs;
  const mx = max3(abs(ax), abs(bx), abs(cx)), my = max3(abs(ay), abs(by), abs(cy));
  const mzu = max3(abs(az), abs(bz), abs(cz)), me = max3(abs(e0), abs(e1), abs(e2));
  // twice pbrt's bound; NaN (e.g. a det that rounds to 0) decides nothing and goes to the exact test
  const bound = 2 * tErrorBound(mx, my, mzu, mzu * abs(sz), me, 1 / (e0 + e1 + e2));
  const low = front || t - bound > 0, high = t + bound <= tMax;
  if (low && high) return t > 0 ? t : 0;
  if ((!front && t + bound < 0) || t - bound > tMax) return Infinity;
  let finite = true;
  for (let k = 0; k < 3; k++) {
    if (!(Number.isFinite(o[k]) && Number.isFinite(d[k]) &&
      Number.isFinite(p[ia + k]) && Number.isFinite(q[ib + k]) && Number.isFinite(r[ic + k]))) finite = false;
  }
  if (!finite) return t >= 0 && t <= tMax ? t : Infinity;
  const place = exactPlace(ray, p, ia, q, ib, r, ic);
  if (place === 0) return 0;
  if (place !== 1) return Infinity;
  return t > 0 ? (t < tMax ? t : tMax) : 0;
}

function max3(a: number, b: number, c: number): number {
  return a > b ? (a > c ? a : c) : b > c ? b : c;
}

// The test itself is written out twice, here and in batch.intersectRayTriangles: as a shared
// function its dozen double arguments and its result are boxed on every call (measured: several
// times slower). Keep the two in sync; test/kernels/meshes.test.ts checks they agree bit for bit.
// intersectRayWith is the whole test; triangle.intersectRay and intersectRayFrontFace enter it
// through its fast path below (rayTriangleEdges, rayTriangleHit), which computes the same values:
// keep the three in sync (test/geometry/triangle.test.ts checks the fast path against this one).
// Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1) 2013; t bound of pbrt-v4 §6.8.4.
/** The whole watertight test (the fast path's fallback): `t` in `[0, ray.tMax]` or `Infinity`. */
export function intersectRayWith(
  ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary: NumArray | undefined, cull: boolean,
): number {
  const o = ray.origin, d = ray.direction;
  // the ray's frame: z along the largest direction component, kx, ky cyclic after it
  const kz = dominantAxis(d), kx = kz === 2 ? 0 : kz + 1, ky = kx === 2 ? 0 : kx + 1;
  const dz = d[kz], sx = -d[kx] / dz, sy = -d[ky] / dz, sz = 1 / dz;
  const ox = o[kx], oy = o[ky], oz = o[kz];
  // translate to the origin, then shear: the ray becomes the +z axis through (0, 0)
  const az = a[kz] - oz, bz = b[kz] - oz, cz = c[kz] - oz;
  const ax = a[kx] - ox + sx * az, ay = a[ky] - oy + sy * az;
  const bx = b[kx] - ox + sx * bz, by = b[ky] - oy + sy * bz;
  const cx = c[kx] - ox + sx * cz, cy = c[ky] - oy + sy * cz;
  // edge functions: e0 of edge b→c (weight of a), e1 of c→a, e2 of a→b; a shared edge is evaluated
  // from the same sheared values by both of its triangles, so its two signs are exactly opposite
  let e0 = bx * cy - by * cx;
  let e1 = cx * ay - cy * ax;
  // two nonzero signs that differ are final (a zero is settled below, a sign never flips); a
  // negative product proves them (one that underflows to 0 proves nothing and falls through)
  if (e0 * e1 < 0) return Infinity;
  let e2 = ax * by - ay * bx;
  if (e0 * e2 < 0 || e1 * e2 < 0) return Infinity;
  // rounding only ever turns a sign into 0, never into the opposite sign: settle the zeros exactly
  if (e0 === 0 || e1 === 0 || e2 === 0) {
    e0 = exactSignDifference(bx, cy, by, cx);
    e1 = exactSignDifference(cx, ay, cy, ax);
    e2 = exactSignDifference(ax, by, ay, bx);
  }
  if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return Infinity;
  const det = e0 + e1 + e2;
  if (det === 0) return Infinity;
  // front face: counter-clockwise seen from the origin, i.e. normal · direction < 0, i.e. det · dz < 0
  if (cull && det > 0 === dz > 0) return Infinity;
  const inv = 1 / det;
  const za = az * sz, zb = bz * sz, zc = cz * sz;
  let t = (e0 * za + e1 * zb + e2 * zc) * inv;
  // all three vertices strictly in front of the origin (signs exact but for an underflow to 0,
  // which only sends the case to settleDistance): t > 0 up to rounding; else t is settled
  const front = za > 0 && zb > 0 && zc > 0;
  if (!(front && t >= 0 && t * T_MARGIN < ray.tMax)) {
    if (front && t > ray.tMax * T_MARGIN) return Infinity;
    t = settleDistance(t, ray, a, b, c, AT_ZERO);
    if (t === Infinity) return Infinity;
  }
  if (outBary !== undefined) {
    outBary[0] = e0 * inv;
    outBary[1] = e1 * inv;
    outBary[2] = e2 * inv;
  }
  return t;
}

// The fast path of intersectRayWith, in two functions, each under V8's inlining limit (460 bytes
// of bytecode), so a caller's loop inlines both and no double is boxed (a caller whose inlining
// budget is spent calls rayTriangleHit with its numbers boxed, past the first edge test). It takes
// the common case: edge functions with one strict sign, a triangle in front of the origin and a t
// clearly in [0, tMax]. Everything else (an edge function that rounds to 0 or whose products
// underflow, a t to settle) is handed to intersectRayWith, which recomputes it from the inputs.
// Keep in sync with intersectRayWith: same operations in the same order, so the same t and weights
// bit for bit (test/geometry/triangle.test.ts checks it).
/** The watertight test's fast path: `triangle.intersectRay` (cull false) and `intersectRayFrontFace` (cull true). */
export function rayTriangleEdges(
  ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary: NumArray | undefined, cull: boolean,
): number {
  const o = ray.origin, d = ray.direction;
  const kz = dominantAxis(d), kx = (kz + 1) % 3, ky = (kz + 2) % 3;
  const dz = d[kz], sx = -d[kx] / dz, sy = -d[ky] / dz;
  const ox = o[kx], oy = o[ky], oz = o[kz];
  const az = a[kz] - oz, bz = b[kz] - oz, cz = c[kz] - oz;
  const ax = a[kx] - ox + sx * az, ay = a[ky] - oy + sy * az;
  const bx = b[kx] - ox + sx * bz, by = b[ky] - oy + sy * bz;
  const cx = c[kx] - ox + sx * cz, cy = c[ky] - oy + sy * cz;
  const e0 = bx * cy - by * cx, e1 = cx * ay - cy * ax;
  if (e0 * e1 < 0) return Infinity;
  return rayTriangleHit(ray, a, b, c, outBary, cull, e0, e1, ax * by - ay * bx, az, bz, cz, dz);
}

// The rest of the fast path: the sign decision, backface culling, t and the weights. Positional: a scratch
// record of the seven numbers measured slower (triangle.intersectRay, bench family triangle).
function rayTriangleHit(
  ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary: NumArray | undefined, cull: boolean,
  e0: number, e1: number, e2: number, az: number, bz: number, cz: number, dz: number,
): number {
  if (e0 * e2 < 0 || e1 * e2 < 0) return Infinity;
  // positive products prove one strict sign; a zero (or an underflow) goes to the exact settling
  if (!(e0 * e1 > 0 && e0 * e2 > 0)) return intersectRayWith(ray, a, b, c, outBary, cull);
  const det = e0 + e1 + e2;
  if (cull && det > 0 === dz > 0) return Infinity;
  const sz = 1 / dz, inv = 1 / det;
  const za = az * sz, zb = bz * sz, zc = cz * sz;
  let t = (e0 * za + e1 * zb + e2 * zc) * inv;
  if (!(za > 0 && zb > 0 && zc > 0 && t >= 0 && t * T_MARGIN < ray.tMax)) {
    if (za > 0 && zb > 0 && zc > 0 && t > ray.tMax * T_MARGIN) return Infinity;
    // the weights are final here (strict signs): only t is settled, as intersectRayWith does
    t = settleDistance(t, ray, a, b, c, AT_ZERO);
    if (t === Infinity) return Infinity;
  }
  if (outBary !== undefined) {
    outBary[0] = e0 * inv;
    outBary[1] = e1 * inv;
    outBary[2] = e2 * inv;
  }
  return t;
}
