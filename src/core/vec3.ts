/**
 * vec3: three-component vectors, points and normals.
 *
 * Storage is `Float32Array`; arithmetic is plain JS doubles. Inputs are read into locals, the
 * result is computed in double and written once, so `out` may alias any input and every
 * result is rounded to float32 only when it is stored. Products of two float32 values are exact
 * in double, so `dot`, `cross`, `length` and `normalize` of float32 data are essentially
 * correctly rounded.
 *
 * Domain of "never NaN from finite input": finite input in the float32 range (|x| ≤ 3.4e38, what
 * raymath stores), Float64Array and number[] input included. Double input far beyond it (about
 * 1e50 for `transformNormal`, 1e100 for `transformQuat`, 1e150 for single products such as `dot`)
 * overflows to Infinity and then 0 or Infinity − Infinity = NaN; scale such data first.
 *
 * Free functions come first (gl-matrix style: output first, returned); the {@link Vec3} class
 * at the end forwards to them.
 *
 * @module raymath/vec3
 */
import { EPSILON } from './scalar.js';
import { checkFloat32, checkFloat32Numbers } from './validate.js';
import { Float32Class, fromJSONNumbers, toJSONNumbers } from './serialize.js';
import type { NumArray, ReadonlyNumArray } from './scalar.js';

/** A new zero vector `[0, 0, 0]` (a plain `Float32Array`). */
export function create(): Float32Array {
  return new Float32Array(3);
}

/** A new vector `[x, y, z]` (a plain `Float32Array`). */
export function fromValues(x: number, y: number, z: number): Float32Array {
  const out = new Float32Array(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** A new `Float32Array` copy of `a`. */
export function clone(a: ReadonlyNumArray): Float32Array {
  const out = new Float32Array(3);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/** Sets `out` to `[x, y, z]`. */
export function set<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** Copies `a` into `out`. */
export function copy<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/** Sets `out` to `[0, 0, 0]`. */
export function zero<T extends NumArray>(out: T): T {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  return out;
}

/** `out = a + b`. */
export function add<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

/** `out = a − b` (for points: the vector from `b` to `a`). */
export function sub<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/** Component-wise product `out = (a.x·b.x, a.y·b.y, a.z·b.z)`. */
export function multiply<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  out[2] = a[2] * b[2];
  return out;
}

/**
 * Component-wise minimum. Written as `a < b ? a : b`: a NaN component of `b` is kept, a NaN
 * component of `a` is replaced by `b`'s (so a box grown with `min(box, box, p)` skips NaN `box`
 * entries but not NaN points).
 */
export function min<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ax < bx ? ax : bx;
  out[1] = ay < by ? ay : by;
  out[2] = az < bz ? az : bz;
  return out;
}

/** Component-wise maximum, `a > b ? a : b` (NaN handling as in {@link min}). */
export function max<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ax > bx ? ax : bx;
  out[1] = ay > by ? ay : by;
  out[2] = az > bz ? az : bz;
  return out;
}

/** `out = a · s` for a scalar `s`. */
export function scale<T extends NumArray>(out: T, a: ReadonlyNumArray, s: number): T {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

/** `out = a + b · s` (gl-matrix's argument order); e.g. a point along a ray, `o + d·t`. */
export function scaleAndAdd<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, s: number): T {
  out[0] = a[0] + b[0] * s;
  out[1] = a[1] + b[1] * s;
  out[2] = a[2] + b[2] * s;
  return out;
}

/** `out = −a`. */
export function negate<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  return out;
}

/**
 * Dot product `a · b = |a||b| cos θ`, in double. The three products of float32 inputs are exact;
 * the two additions round in double, so the absolute error is below 2⁻⁵² · Σ|aᵢbᵢ| (relative
 * accuracy is lost only under cancellation, |a·b| ≪ |a||b|, as for any dot product).
 */
export function dot(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * Cross product `out = a × b` (right-hand rule in a right-handed frame; the formula is the same
 * in a left-handed one, see `coords.switchHandedness`). Each component is a difference of two
 * products that are exact in double for float32 inputs, so it is correctly rounded but for a
 * final double rounding. |a × b| = |a||b| sin θ, the area of the parallelogram on a and b.
 */
export function cross<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}

/**
 * Euclidean length |a| = √(x² + y² + z²), in double. No overflow or underflow for any float32
 * input (the squares of 3.4e38 and of 1e-45 are normal doubles); double inputs beyond 1e150
 * overflow to Infinity (use `Math.hypot` there).
 */
export function length(a: ReadonlyNumArray): number {
  const x = a[0], y = a[1], z = a[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/** Squared length |a|² (no square root). */
export function lengthSq(a: ReadonlyNumArray): number {
  const x = a[0], y = a[1], z = a[2];
  return x * x + y * y + z * z;
}

/** Distance |b − a| between two points (same range remarks as {@link length}). */
export function distance(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  const x = b[0] - a[0], y = b[1] - a[1], z = b[2] - a[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/** Squared distance |b − a|². */
export function distanceSq(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  const x = b[0] - a[0], y = b[1] - a[1], z = b[2] - a[2];
  return x * x + y * y + z * z;
}

/**
 * Unit vector `a / |a|`, computed in double and rounded once: within one float32 ulp per
 * component for every float32 input, denormals (1e-40) and values near float32 max (3e38)
 * included. The zero vector gives the zero vector, never NaN. Double inputs are assumed below
 * 1e150 in magnitude (beyond that |a|² overflows and the result is 0).
 */
export function normalize<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  const x = a[0], y = a[1], z = a[2];
  let s = x * x + y * y + z * z;
  if (s > 0) s = 1 / Math.sqrt(s);
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  return out;
}

/**
 * Linear interpolation `out = (1 − t)·a + t·b`, in double: exactly `a` at t = 0 and exactly `b` at
 * t = 1 for any finite input (the form a + t·(b − a) misses b when b − a rounds). `t` is not
 * clamped, so t outside [0, 1] extrapolates.
 */
export function lerp<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  const s = 1 - t;
  const ax = a[0], ay = a[1], az = a[2];
  out[0] = s * ax + t * b[0];
  out[1] = s * ay + t * b[1];
  out[2] = s * az + t * b[2];
  return out;
}

/**
 * Angle between `a` and `b` in radians, in [0, π], as `atan2(|a × b|, a · b)`: accurate to a few
 * double ulps at every angle, including near 0 and π where `acos(a·b / |a||b|)` loses half its
 * digits. The vectors need not be unit. A zero vector gives 0.
 * @returns the angle in radians, in `[0, π]`
 */
export function angle(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  const cx = ay * bz - az * by;
  const cy = az * bx - ax * bz;
  const cz = ax * by - ay * bx;
  // `+ 0` turns a dot of −0 into +0, or atan2(0, −0) would give π for a zero vector
  return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz + 0);
}

/**
 * Approximate equality, per component: |aᵢ − bᵢ| ≤ epsilon · max(1, |aᵢ|, |bᵢ|) (gl-matrix's rule:
 * absolute near 0, relative elsewhere). NaN is never equal.
 * @param epsilon - the tolerance, {@link EPSILON} = 1e-6 by default (the same in every module)
 */
export function equals(a: ReadonlyNumArray, b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
  const a0 = a[0], a1 = a[1], a2 = a[2];
  const b0 = b[0], b1 = b[1], b2 = b[2];
  let m0 = a0 < 0 ? -a0 : a0, m1 = a1 < 0 ? -a1 : a1, m2 = a2 < 0 ? -a2 : a2;
  const n0 = b0 < 0 ? -b0 : b0, n1 = b1 < 0 ? -b1 : b1, n2 = b2 < 0 ? -b2 : b2;
  m0 = m0 > n0 ? m0 : n0;
  m1 = m1 > n1 ? m1 : n1;
  m2 = m2 > n2 ? m2 : n2;
  return (
    Math.abs(a0 - b0) <= epsilon * (m0 > 1 ? m0 : 1) &&
    Math.abs(a1 - b1) <= epsilon * (m1 > 1 ? m1 : 1) &&
    Math.abs(a2 - b2) <= epsilon * (m2 > 1 ? m2 : 1)
  );
}

/** Exact equality of the three components (`===`: 0 equals −0, NaN equals nothing). */
export function exactEquals(a: ReadonlyNumArray, b: ReadonlyNumArray): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

/**
 * Transforms the point `p` by the column-major 4×4 matrix `m` (translation in m[12..14]) and divides
 * by the homogeneous w, bit for bit gl-matrix's `transformMat4` whenever w ≠ 0. Affine or projective.
 * w = 0: the point at infinity in the direction of (x, y, z), each nonzero component ±Infinity with
 * its own sign, each zero component 0 ({@link divideByW}'s rule). Never NaN for finite input.
 * @returns `out`
 */
export function transformPoint<T extends NumArray>(out: T, p: ReadonlyNumArray, m: ReadonlyNumArray): T {
  const x = p[0], y = p[1], z = p[2];
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  if (w === 0) return transformPointAtInfinity(out, x, y, z, m);
  // p is read before the first store, so out may alias it
  out[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
  out[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  out[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
  return out;
}

// transformPoint's w = 0 case: the first three rows applied to the point, then divideByW's rule.
function transformPointAtInfinity<T extends NumArray>(out: T, x: number, y: number, z: number, m: ReadonlyNumArray): T {
  const tx = m[0] * x + m[4] * y + m[8] * z + m[12];
  const ty = m[1] * x + m[5] * y + m[9] * z + m[13];
  const tz = m[2] * x + m[6] * y + m[10] * z + m[14];
  return divideByW(out, tx, ty, tz, 0);
}

/**
 * The point `(x, y, z) / w` of homogeneous coordinates, with the one rule at `w = 0` that
 * {@link transformPoint}, rays, `batch` and `vec4.toVec3` share: the point at infinity in the
 * direction of `(x, y, z)`, each nonzero component ±Infinity with its own sign and each zero
 * component 0 (the limit as `w → 0⁺`), never NaN for finite input. For `w ≠ 0`, plain division.
 * @param out - receives the three components; may be any writable array-like
 * @returns `out`
 */
export function divideByW<T extends NumArray>(out: T, x: number, y: number, z: number, w: number): T {
  if (w === 0) {
    out[0] = x === 0 ? 0 : x * Infinity;
    out[1] = y === 0 ? 0 : y * Infinity;
    out[2] = z === 0 ? 0 : z * Infinity;
    return out;
  }
  out[0] = x / w;
  out[1] = y / w;
  out[2] = z / w;
  return out;
}

/**
 * Transforms the direction `v` by the upper 3×3 of the column-major 4×4 `m`: translation and the
 * projective row are ignored (a direction has w = 0). For projective matrices transform two
 * points instead. Normals need {@link transformNormal}, not this.
 */
export function transformVector<T extends NumArray>(out: T, v: ReadonlyNumArray, m: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/**
 * Transforms the surface normal `n` by the column-major 4×4 `m` and normalizes: the direction of
 * (M⁻¹)ᵀ·n for M = the upper 3×3 of `m` (the projective row is ignored), computed as
 * sign(det M)·cof(M)·n: no division, so it stays finite for singular M, and outward normals stay
 * outward under a mirror. Rank ≤ 1 gives the zero vector. Never NaN for finite input in the float32
 * range. Derivation: docs/normals.md.
 * @returns `out`
 */
export function transformNormal<T extends NumArray>(out: T, n: ReadonlyNumArray, m: ReadonlyNumArray): T {
  const nx = n[0], ny = n[1], nz = n[2];
  const m0 = m[0], m1 = m[1], m2 = m[2];
  const m4 = m[4], m5 = m[5], m6 = m[6];
  const m8 = m[8], m9 = m[9], m10 = m[10];
  // columns of cof(M): c1 × c2, c2 × c0, c0 × c1 for the columns c0, c1, c2 of M.
  // keep in sync with src/kernels/batch.ts:transformNormals (cof(M) hoisted out of its loop);
  // checked bit for bit by test/kernels/batch.test.ts "transformNormals = vec3.transformNormal per element"
  const k0x = m5 * m10 - m6 * m9, k0y = m6 * m8 - m4 * m10, k0z = m4 * m9 - m5 * m8;
  const k1x = m9 * m2 - m10 * m1, k1y = m10 * m0 - m8 * m2, k1z = m8 * m1 - m9 * m0;
  const k2x = m1 * m6 - m2 * m5, k2y = m2 * m4 - m0 * m6, k2z = m0 * m5 - m1 * m4;
  const x = k0x * nx + k1x * ny + k2x * nz;
  const y = k0y * nx + k1y * ny + k2y * nz;
  const z = k0z * nx + k1z * ny + k2z * nz;
  let s = x * x + y * y + z * z;
  if (s > 0) {
    s = 1 / Math.sqrt(s);
    if (m0 * k0x + m1 * k0y + m2 * k0z < 0) s = -s;
  }
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  return out;
}

/**
 * Rotates `v` by the unit quaternion `q = [x, y, z, w]`: v + 2w(q⃗ × v) + 2 q⃗ × (q⃗ × v), written as
 * t = 2 q⃗ × v, v' = v + w·t + q⃗ × t (the expression gl-matrix's `transformQuat` uses, so they agree
 * bit for bit). Assumes |q| = 1: a non-unit q does not give a scaled rotation, renormalize first.
 * Never NaN for finite input in the float32 range (doubles beyond about 1e100 can overflow to NaN).
 */
export function transformQuat<T extends NumArray>(out: T, v: ReadonlyNumArray, q: ReadonlyNumArray): T {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  let tx = qy * vz - qz * vy;
  let ty = qz * vx - qx * vz;
  let tz = qx * vy - qy * vx;
  tx += tx;
  ty += ty;
  tz += tz;
  out[0] = vx + qw * tx + qy * tz - qz * ty;
  out[1] = vy + qw * ty + qz * tx - qx * tz;
  out[2] = vz + qw * tz + qx * ty - qy * tx;
  return out;
}

/**
 * Completes the unit vector `n` to a right-handed orthonormal basis (n, b, c): writes b to `outB`
 * and c = n × b to `outC`, returns `outB`. Continuous except across z = 0 and never NaN; the axes
 * give exact axes (±1 and +0 components). With float32 storage the deviation from
 * orthonormality stays at float32 rounding (bound 1.2e-7 in the tests), also near n = −z where
 * Frisvad's 2012 method fails (docs/stability.md).
 * Assumes |n| = 1 (a non-unit n gives a non-orthonormal b, c; the zero vector gives x̂, ŷ).
 */
// Duff et al. 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1): sign(z) as a select,
// with sign(0) = +1 (Math.sign(0) = 0 would divide 0 by 0 at z = 0).
export function orthonormalBasis<T extends NumArray, U extends NumArray>(outB: T, outC: U, n: ReadonlyNumArray): T {
  const x = n[0], y = n[1], z = n[2];
  const s = z < 0 ? -1 : 1;
  const a = -1 / (s + z);
  const b = x * y * a;
  // `+ 0` and `0 −` give +0 rather than −0 on the axes
  outB[0] = 1 + s * x * x * a;
  outB[1] = s * b + 0;
  outB[2] = 0 - s * x;
  outC[0] = b + 0;
  outC[1] = s + y * y * a;
  outC[2] = 0 - y;
  return outB;
}

/**
 * Unit normal of the triangle (a, b, c): normalize((b − a) × (c − a)), counter-clockwise
 * winding seen from the side it points to. Edges, cross product and normalization are all in
 * double and rounded once, so long thin slivers (Catto's "troublesome triangle", whose normal
 * float32 arithmetic gets badly wrong, docs/stability.md) come out correct to the last float32 bit.
 * A degenerate triangle (collinear or coincident vertices) gives the zero vector.
 */
export function triangleNormal<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const ux = b[0] - ax, uy = b[1] - ay, uz = b[2] - az;
  const vx = c[0] - ax, vy = c[1] - ay, vz = c[2] - az;
  const x = uy * vz - uz * vy;
  const y = uz * vx - ux * vz;
  const z = ux * vy - uy * vx;
  let s = x * x + y * y + z * z;
  if (s > 0) s = 1 / Math.sqrt(s);
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  return out;
}

/**
 * A double vector as the float32 pair a shader adds back (`high + low`): `high = fround(v)`,
 * `low = fround(v − high)` per component, rounded even into a Float64Array. |high + low − v| ≤
 * max(2^-48·|v|, 2^-150); low = 0 when v is a float32 or high is not finite, so finite input never
 * gives NaN. `outHigh` or `outLow` may alias `v`.
 * Cozzi & Ring, 3D Engine Design for Virtual Globes (2011), ch. 5 (DSFUN90's double-single encoding).
 * @returns `outHigh`
 */
export function splitHighLow<T extends NumArray>(outHigh: T, outLow: NumArray, v: ReadonlyNumArray): T {
  // keep in sync with src/kernels/batch.ts:splitHighLow (test/kernels/batch.test.ts
  // "splitHighLow = vec3.splitHighLow per element", bit for bit)
  const x = v[0], y = v[1], z = v[2];
  const hx = Math.fround(x), hy = Math.fround(y), hz = Math.fround(z);
  const lx = hx - hx === 0 ? Math.fround(x - hx) : 0;
  const ly = hy - hy === 0 ? Math.fround(y - hy) : 0;
  const lz = hz - hz === 0 ? Math.fround(z - hz) : 0;
  outHigh[0] = hx; outHigh[1] = hy; outHigh[2] = hz;
  outLow[0] = lx; outLow[1] = ly; outLow[2] = lz;
  return outHigh;
}

/**
 * A 3-vector, point or normal stored in a `Float32Array` of length 3. Instance methods forward to
 * the free functions of this module, mutate `this` and return it, so they chain:
 * `new Vec3(1, 2, 3).normalize().scale(2)`. `v.length` is the element count (3), as for every typed
 * array; the Euclidean length is `v.len()` (as `Quat.len()`), its square `v.lengthSq()`.
 * The class contract (species, JSON, inspect): docs/conventions.md.
 */
export class Vec3 extends Float32Class {
  /** `Float32Array`, so `slice`, `subarray` and `map` return plain typed arrays (docs/conventions.md). */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Vec3(x = 0, y = 0, z = 0)` stores exactly the given numbers (±Infinity included);
   * `new Vec3(source)` copies an array-like or iterable of three numbers (as {@link Vec3.from},
   * but admitting ±Infinity).
   * @throws TypeError naming the argument if it is NaN or not a number (or `source` is not an
   * array-like of numbers); RangeError if a finite value overflows float32 or `source` does not
   * have 3 elements.
   */
  constructor(x?: number, y?: number, z?: number);
  /** `new Vec3(source)`: copies an array-like or iterable of three numbers (as the first signature's rules). */
  constructor(source: ArrayLike<number> | Iterable<number>);
  constructor(x: unknown = 0, y: unknown = 0, z: unknown = 0) {
    super(3);
    if (typeof x === 'object' && x !== null) {
      // biome-ignore lint/complexity/noArguments: the parameter defaults hide whether a second argument was passed
      if (arguments.length > 1) throw new TypeError('new Vec3: takes three numbers or one array-like (see Vec3.from), not both');
      const s = checkFloat32Numbers(x, 3, 'new Vec3', 'source', true);
      this[0] = s[0];
      this[1] = s[1];
      this[2] = s[2];
      return;
    }
    this[0] = checkFloat32(x, 'new Vec3', 'x');
    this[1] = checkFloat32(y, 'new Vec3', 'y');
    this[2] = checkFloat32(z, 'new Vec3', 'z');
  }

  /**
   * A new Vec3 copied from an array-like (or iterable) of exactly three finite numbers.
   * @throws RangeError if `source` does not have 3 elements or an element overflows float32;
   * TypeError if it is not an array-like or an element is not a finite number.
   */
  static override from(source: ArrayLike<number> | Iterable<number>): Vec3 {
    const s = checkFloat32Numbers(source, 3, 'Vec3.from', 'source');
    return new Vec3(s[0], s[1], s[2]);
  }

  /** `Vec3.of(x, y, z)`: a new Vec3 of exactly three numbers (as the constructor; `RangeError` for another count). */
  static override of(...items: number[]): Vec3 {
    if (items.length !== 3) throw new RangeError(`Vec3.of: takes 3 numbers, got ${items.length}`);
    return new Vec3(items[0], items[1], items[2]);
  }

  /**
   * The Vec3 that `toJSON()` wrote: `Vec3.fromJSON(JSON.parse(JSON.stringify(v)))` equals `v` bit
   * for bit, ±Infinity and −0 included.
   * @throws TypeError or RangeError (naming the entry) for anything else.
   */
  static fromJSON(json: unknown): Vec3 {
    const s = fromJSONNumbers(json, 3, 'Vec3.fromJSON');
    return new Vec3(s[0], s[1], s[2]);
  }

  /**
   * A Vec3 that aliases the three floats of `buffer` at `byteOffset` (a multiple of 4): writes
   * through the view change the buffer and vice versa. No copy.
   */
  static view(buffer: ArrayBufferLike, byteOffset = 0): Vec3 {
    return Reflect.construct(Float32Array, [buffer, byteOffset, 3], Vec3) as Vec3;
  }

  /** `[x, y, z]` for `JSON.stringify`, with `"Infinity"`, `"-Infinity"`, `"-0"` (and `"NaN"`) as strings. */
  toJSON(): (number | string)[] {
    return toJSONNumbers(this, 3);
  }


  /** The first component, `this[0]`. */
  get x(): number {
    return this[0];
  }
  /** Writes the first component (stored as float32). */
  set x(v: number) {
    this[0] = v;
  }
  /** The second component, `this[1]`. */
  get y(): number {
    return this[1];
  }
  /** Writes the second component (stored as float32). */
  set y(v: number) {
    this[1] = v;
  }
  /** The third component, `this[2]`. */
  get z(): number {
    return this[2];
  }
  /** Writes the third component (stored as float32). */
  set z(v: number) {
    this[2] = v;
  }

  /** Euclidean length |this| ({@link length}); `len` because `length` is the element count, 3. */
  len(): number {
    return length(this);
  }
  /** Squared length |this|² ({@link lengthSq}). */
  lengthSq(): number {
    return lengthSq(this);
  }
  /** @deprecated Use `len()`, the name `Quat` uses too. Kept for one release. */
  get magnitude(): number {
    return length(this);
  }
  /** @deprecated Use `lengthSq()`. Kept for one release. */
  get magnitudeSq(): number {
    return lengthSq(this);
  }

  /** A new Vec3 with the same components. */
  clone(): Vec3 {
    return new Vec3(this[0], this[1], this[2]);
  }
  /** Sets the components (typed arrays' own `set(array, offset)` is kept). */
  setValues(x: number, y: number, z: number): this {
    return set(this, x, y, z);
  }
  /** Copies the three components of `a` into `this`. */
  copy(a: ReadonlyNumArray): this {
    return copy(this, a);
  }
  /** Sets `this` to `(0, 0, 0)`. */
  zero(): this {
    return zero(this);
  }
  /** `this = this + b`. */
  add(b: ReadonlyNumArray): this {
    return add(this, this, b);
  }
  /** `this = this − b`. */
  sub(b: ReadonlyNumArray): this {
    return sub(this, this, b);
  }
  /** `this = this · b` per component. */
  multiply(b: ReadonlyNumArray): this {
    return multiply(this, this, b);
  }
  /** Per-component minimum of `this` and `b` ({@link min}'s NaN rule). */
  min(b: ReadonlyNumArray): this {
    return min(this, this, b);
  }
  /** Per-component maximum of `this` and `b` ({@link max}'s NaN rule). */
  max(b: ReadonlyNumArray): this {
    return max(this, this, b);
  }
  /** `this = this · s`. */
  scale(s: number): this {
    return scale(this, this, s);
  }
  /** this += b · s */
  scaleAndAdd(b: ReadonlyNumArray, s: number): this {
    return scaleAndAdd(this, this, b, s);
  }
  /** `this = −this`. */
  negate(): this {
    return negate(this, this);
  }
  /** this = this × b */
  cross(b: ReadonlyNumArray): this {
    return cross(this, this, b);
  }
  /** `this = this / |this|`; the zero vector stays zero, never NaN ({@link normalize}). */
  normalize(): this {
    return normalize(this, this);
  }
  /** `this = this + t · (b − this)`. */
  lerp(b: ReadonlyNumArray, t: number): this {
    return lerp(this, this, b, t);
  }
  /** `this` as a point by the 4×4 `m`, divided by w ({@link transformPoint}). */
  transformPoint(m: ReadonlyNumArray): this {
    return transformPoint(this, this, m);
  }
  /** `this` as a direction by the upper 3×3 of `m`, no translation ({@link transformVector}). */
  transformVector(m: ReadonlyNumArray): this {
    return transformVector(this, this, m);
  }
  /** `this` as a normal by the inverse transpose of `m`'s 3×3, normalized ({@link transformNormal}). */
  transformNormal(m: ReadonlyNumArray): this {
    return transformNormal(this, this, m);
  }
  /** `this` rotated by the unit quaternion `q` ({@link transformQuat}). */
  transformQuat(q: ReadonlyNumArray): this {
    return transformQuat(this, this, q);
  }
  /** The dot product `this · b`. */
  dot(b: ReadonlyNumArray): number {
    return dot(this, b);
  }
  /** The Euclidean distance from `this` to `b`. */
  distance(b: ReadonlyNumArray): number {
    return distance(this, b);
  }
  /** The squared distance from `this` to `b`. */
  distanceSq(b: ReadonlyNumArray): number {
    return distanceSq(this, b);
  }
  /** The angle between `this` and `b` in `[0, π]`, accurate near 0 and π ({@link angle}). */
  angle(b: ReadonlyNumArray): number {
    return angle(this, b);
  }
  /** Approximate equality per component with tolerance `epsilon` ({@link equals}). */
  equals(b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
    return equals(this, b, epsilon);
  }
  /** Component-wise `===` ({@link exactEquals}). */
  exactEquals(b: ReadonlyNumArray): boolean {
    return exactEquals(this, b);
  }
}
