/**
 * Quaternions `[x, y, z, w]` (vector part first, scalar last: the gl-matrix, glTF and three.js
 * layout) for rotations in 3D. Angles are in radians.
 *
 * Storage is float32 (the `Quat` class) or any writable array; arithmetic is double: every
 * function reads its inputs into locals, computes in double and writes `out` once, so `out` may
 * alias any input. No function that takes `out` allocates.
 *
 * A unit quaternion `q = (sin(θ/2)·n, cos(θ/2))` is the rotation by θ about the unit axis n;
 * `q` and `−q` are the same rotation. Functions that assume unit input say so.
 *
 * @module raymath/quat
 */
import { EPSILON } from './scalar.js';
import { checkFloat32, checkFloat32Numbers } from './validate.js';
import { Float32Class, fromJSONNumbers, toJSONNumbers } from './serialize.js';
import { Vec3, transformQuat } from './vec3.js';
import * as vec4 from './vec4.js';
import type { NumArray, ReadonlyNumArray } from './scalar.js';
import { eulerFromMatrix, eulerOrderError, GIMBAL_COS, type EulerOrder } from './euler.js';

export type { EulerOrder };
export { GIMBAL_COS };


/** A new identity quaternion `[0, 0, 0, 1]` as a `Float32Array`. */
export function create(): Float32Array {
  const out = new Float32Array(4);
  out[3] = 1;
  return out;
}

/** A new `Float32Array` quaternion holding `[x, y, z, w]` (rounded to float32; `vec4.fromValues`). */
export function fromValues(x: number, y: number, z: number, w: number): Float32Array {
  return vec4.fromValues(x, y, z, w);
}

/** Sets `out` to the identity rotation `[0, 0, 0, 1]`. */
export function identity<T extends NumArray>(out: T): T {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/** Copies `a` into `out` (`vec4.copy`). */
export function copy<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  return vec4.copy(out, a);
}

/** Sets `out` to `[x, y, z, w]` (`vec4.set`). */
export function set<T extends NumArray>(out: T, x: number, y: number, z: number, w: number): T {
  return vec4.set(out, x, y, z, w);
}

/**
 * Hamilton product `a·b`: the rotation that applies `b` first, then `a`.
 * Any quaternions (unit or not); the product of unit quaternions is unit up to rounding, and long
 * chains of float32 products drift off unit length (docs/stability.md): renormalize.
 */
export function multiply<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** Conjugate `(−x, −y, −z, w)`: the inverse rotation of a unit quaternion (cheaper than {@link invert}). */
export function conjugate<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  out[3] = a[3];
  return out;
}

/**
 * Multiplicative inverse `conj(a) / |a|²` of any quaternion.
 * The zero quaternion has no inverse: it gives the zero quaternion (as gl-matrix does), never NaN.
 */
export function invert<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  const x = a[0], y = a[1], z = a[2], w = a[3];
  const d = x * x + y * y + z * z + w * w;
  const s = d > 0 ? 1 / d : 0;
  out[0] = -x * s;
  out[1] = -y * s;
  out[2] = -z * s;
  out[3] = w * s;
  return out;
}

/**
 * `a / |a|`. The zero quaternion gives the zero quaternion (like `vec3.normalize(0)`), never NaN;
 * callers that need a rotation from possibly-zero input should test `lengthSq` first. The rule is
 * `vec4.normalize`'s (this forwards to it).
 */
export function normalize<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  return vec4.normalize(out, a);
}

/** Four-dimensional dot product (`vec4.dot`); for unit quaternions, `cos` of half the rotation angle between them (up to sign). */
export function dot(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  return vec4.dot(a, b);
}

/** Euclidean length `|a|` (`vec4.length`). */
export function length(a: ReadonlyNumArray): number {
  return vec4.length(a);
}

/** Squared length `|a|²`. */
export function lengthSq(a: ReadonlyNumArray): number {
  const x = a[0], y = a[1], z = a[2], w = a[3];
  return x * x + y * y + z * z + w * w;
}

/**
 * The rotation by `rad` radians about `axis` (right-handed: counter-clockwise looking down the axis).
 * The axis need not be unit: it is normalized in double, as `mat4.fromAxisAngle` does, so the result
 * is a unit quaternion. A zero axis (or a zero angle) gives the identity.
 * @param axis - the rotation axis, any nonzero length
 * @param rad - the angle in radians
 */
export function fromAxisAngle<T extends NumArray>(out: T, axis: ReadonlyNumArray, rad: number): T {
  const x = axis[0], y = axis[1], z = axis[2];
  const l = Math.sqrt(x * x + y * y + z * z);
  if (!(l > 0)) return identity(out);
  const h = rad * 0.5;
  const s = Math.sin(h) / l;
  out[0] = s * x;
  out[1] = s * y;
  out[2] = s * z;
  out[3] = Math.cos(h);
  return out;
}

/**
 * Writes the unit rotation axis of `q` to `outAxis` and returns the rotation angle in `[0, 2π]`
 * (for `w < 0` the angle is above π, as in gl-matrix: `q` and `−q` give θ and 2π − θ).
 * Computed as `2·atan2(|xyz|, w)`: accurate for tiny angles, never NaN (docs/peers.md), and
 * correct for non-unit `q`. With no rotation (`xyz = 0`) the axis is `(1, 0, 0)`.
 * @param outAxis - receives the unit axis (3 components)
 * @returns the rotation angle in radians, in `[0, 2π]`
 */
export function getAxisAngle(outAxis: NumArray, q: ReadonlyNumArray): number {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const s = Math.sqrt(x * x + y * y + z * z);
  if (s > 0) {
    outAxis[0] = x / s;
    outAxis[1] = y / s;
    outAxis[2] = z / s;
  } else {
    outAxis[0] = 1;
    outAxis[1] = 0;
    outAxis[2] = 0;
  }
  return 2 * Math.atan2(s, w);
}

/**
 * The rotation from Euler angles in radians: `order` names the product left to right, so the
 * default `'zyx'` is `q = qz(z)·qy(y)·qx(x)` (x applied first). Same order semantics as gl-matrix's
 * `quat.fromEuler`, which takes degrees. `mat4.fromEuler` gives the matrix of this rotation.
 * @throws RangeError for an order outside the six (three.js's `'XYZ'`, Rx·Ry·Rz, is our `'xyz'`).
 */
export function fromEuler<T extends NumArray>(out: T, x: number, y: number, z: number, order: EulerOrder = 'zyx'): T {
  return eulerQuat(out, x, y, z, order, 'quat.fromEuler');
}

// fromEuler with the caller's name for the error message. Keep in sync with mat4.fromEuler (the same
// orders as matrix products, kept there for speed; a test checks they agree).
function eulerQuat<T extends NumArray>(out: T, x: number, y: number, z: number, order: EulerOrder, where: string): T {
  const hx = x * 0.5, hy = y * 0.5, hz = z * 0.5;
  const sx = Math.sin(hx), cx = Math.cos(hx);
  const sy = Math.sin(hy), cy = Math.cos(hy);
  const sz = Math.sin(hz), cz = Math.cos(hz);
  // Each component is one term with its own axis' sine plus one with the other two sines;
  // the signs follow from multiplying out the three axis quaternions in the given order.
  const a = sx * cy * cz, b = cx * sy * sz;
  const c = cx * sy * cz, d = sx * cy * sz;
  const e = cx * cy * sz, f = sx * sy * cz;
  const g = cx * cy * cz, h = sx * sy * sz;
  switch (order) {
    case 'xyz': out[0] = a + b; out[1] = c - d; out[2] = e + f; out[3] = g - h; break;
    case 'xzy': out[0] = a - b; out[1] = c - d; out[2] = e + f; out[3] = g + h; break;
    case 'yxz': out[0] = a + b; out[1] = c - d; out[2] = e - f; out[3] = g + h; break;
    case 'yzx': out[0] = a + b; out[1] = c + d; out[2] = e - f; out[3] = g - h; break;
    case 'zxy': out[0] = a - b; out[1] = c + d; out[2] = e + f; out[3] = g - h; break;
    case 'zyx': out[0] = a - b; out[1] = c + d; out[2] = e - f; out[3] = g + h; break;
    default: throw eulerOrderError(where, order);
  }
  return out;
}

/** The rotation matrix of the last `toEuler` input: column-major 3×3 in the columns of a 4×4 (stride 4), as `mat4.getEuler` reads it. */
const eulerR = /*@__PURE__*/ new Float64Array(11);

/**
 * Euler angles (radians) of the rotation `q`, written to `out` as `[x, y, z]` so that
 * `fromEuler(p, out[0], out[1], out[2], order)` is the same rotation as `q` (up to sign). The middle
 * angle is in `[−π/2, π/2]`, the others in `(−π, π]`. Any nonzero `q`; the zero quaternion gives
 * zeros. At gimbal lock (cos of the middle angle below {@link GIMBAL_COS}) the innermost angle is 0.
 * The same extraction as `mat4.getEuler` (docs/rotations.md).
 * @throws RangeError for an order outside the six.
 */
export function toEuler<T extends NumArray>(out: T, q: ReadonlyNumArray, order: EulerOrder = 'zyx'): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const n = x * x + y * y + z * z + w * w;
  if (!(n > 0)) {
    // validate the order before the early return
    eulerAxis(order, 'getEuler/toEuler');
    out[0] = 0; out[1] = 0; out[2] = 0;
    return out;
  }
  const s = 2 / n;
  const R = eulerR;
  R[0] = 1 - s * (y * y + z * z); R[4] = s * (x * y - z * w); R[8] = s * (x * z + y * w);
  R[1] = s * (x * y + z * w); R[5] = 1 - s * (x * x + z * z); R[9] = s * (y * z - x * w);
  R[2] = s * (x * z - y * w); R[6] = s * (y * z + x * w); R[10] = 1 - s * (x * x + y * y);
  return eulerFromMatrix(out, R, order);
}

// The first axis (0, 1, 2) of a valid order; RangeError otherwise.
function eulerAxis(order: string, where: string): number {
  switch (order) {
    case 'xyz': case 'xzy': return 0;
    case 'yxz': case 'yzx': return 1;
    case 'zxy': case 'zyx': return 2;
    default: throw eulerOrderError(where, order);
  }
}


/**
 * The unit quaternion (`w ≥ 0`) of a rotation matrix `m` (column-major 3×3, `m[c*3 + r]`), robust
 * for every rotation including 180° turns. A matrix only close to a rotation gives the nearest
 * sensible unit quaternion; never NaN for finite input in the float32 range.
 * Shepperd 1978, "Quaternion from rotation matrix" (docs/rotations.md).
 * @returns `out`
 */
export function fromMat3<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  const m00 = m[0], m10 = m[1], m20 = m[2];
  const m01 = m[3], m11 = m[4], m21 = m[5];
  const m02 = m[6], m12 = m[7], m22 = m[8];
  const tw = 1 + m00 + m11 + m22;
  const tx = 1 + m00 - m11 - m22;
  const ty = 1 - m00 + m11 - m22;
  const tz = 1 - m00 - m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tw >= tx && tw >= ty && tw >= tz) {
    const r = Math.sqrt(tw), f = 0.5 / r;
    w = 0.5 * r;
    x = (m21 - m12) * f;
    y = (m02 - m20) * f;
    z = (m10 - m01) * f;
  } else if (tx >= ty && tx >= tz) {
    const r = Math.sqrt(tx), f = 0.5 / r;
    x = 0.5 * r;
    w = (m21 - m12) * f;
    y = (m01 + m10) * f;
    z = (m02 + m20) * f;
  } else if (ty >= tz) {
    const r = Math.sqrt(ty), f = 0.5 / r;
    y = 0.5 * r;
    w = (m02 - m20) * f;
    x = (m01 + m10) * f;
    z = (m12 + m21) * f;
  } else {
    const r = Math.sqrt(tz), f = 0.5 / r;
    z = 0.5 * r;
    w = (m10 - m01) * f;
    x = (m02 + m20) * f;
    y = (m12 + m21) * f;
  }
  let l = x * x + y * y + z * z + w * w;
  l = 1 / Math.sqrt(l);
  if (w < 0) l = -l;
  out[0] = x * l;
  out[1] = y * l;
  out[2] = z * l;
  out[3] = w * l;
  return out;
}

/**
 * Rotates the 3-vector `v` by the unit quaternion `q` into `out[0..2]`:
 * `v + 2w(q×v) + 2q×(q×v)`, evaluated as `t = 2(q×v)`, `v + w·t + q×t` (Eisele, "Fast vector
 * rotation using quaternions"). Equals `q·(v, 0)·q⁻¹` for unit `q` at the cost of two cross
 * products instead of two quaternion products; the same expression as gl-matrix's
 * `vec3.transformQuat`, to which it forwards (quaternion first here, vector first there). A non-unit
 * `q` of length s scales the change `Rv − v` by s².
 */
export function rotateVec3<T extends NumArray>(out: T, q: ReadonlyNumArray, v: ReadonlyNumArray): T {
  return transformQuat(out, v, q);
}

/**
 * Spherical linear interpolation from `a` (t = 0) to `b` (t = 1) along the shorter arc (uses `−b`
 * when `a·b < 0`), exactly `a` at t = 0 and `b` (or `−b`) at t = 1, at constant angular speed; `t`
 * outside [0, 1] extrapolates. Assumes unit inputs (the result is then unit); the slerp of `q` and
 * `−q` is `q`; non-unit input gives a finite result, never NaN. Accurate at every angle.
 * pbrt-v4, `Slerp` (half-chord angle; docs/rotations.md).
 * @returns `out`
 */
export function slerp<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  // the endpoints exactly: the arc's weights sin((1 − t)θ)/sin θ and sin(tθ)/sin θ are 0 and 1
  // only to rounding. Two small functions, so that V8 inlines both into a caller's loop.
  return t !== 0 && t !== 1 ? slerpArc(out, a, b, t) : slerpEnd(out, a, b, t);
}

/** slerp's endpoints: `a` at t = 0, `±b` (on `a`'s side) at t = 1. */
function slerpEnd<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  if (t === 0) return set(out, a[0], a[1], a[2], a[3]);
  const g = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  return set(out, g * b[0], g * b[1], g * b[2], g * b[3]);
}

/** slerp strictly between the endpoints (pbrt-v4's half-chord form). */
function slerpArc<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  // the shorter arc: keep in sync with src/core/quat.ts:nlerp (four locals out of a helper would
  // need a scratch); checked by test/core/quat.test.ts "slerp and nlerp choose the same arc"
  if (ax * bx + ay * by + az * bz + aw * bw < 0) {
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  const ex = ax - bx, ey = ay - by, ez = az - bz, ew = aw - bw;
  // s = sin(θ/2) ≤ sin(π/4) on the shorter arc
  const s = 0.5 * Math.sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  let wa = 1 - t, wb = t;
  // s < 1 always holds for unit inputs; the test keeps non-unit input finite (it then lerps)
  if (s > 1e-6 && s < 1) {
    const theta = 2 * Math.asin(s);
    const inv = 1 / (2 * s * Math.sqrt(1 - s * s));
    wa = Math.sin(wa * theta) * inv;
    wb = Math.sin(t * theta) * inv;
  }
  out[0] = wa * ax + wb * bx;
  out[1] = wa * ay + wb * by;
  out[2] = wa * az + wb * bz;
  out[3] = wa * aw + wb * bw;
  return out;
}

/**
 * Normalized linear interpolation along the shorter arc: `normalize(a + t(b' − a))` with
 * `b' = ±b` on `a`'s side. The fast tier: unit result, same end points as {@link slerp}, but the
 * angular speed is not constant (its angle error by arc length is in docs/stability.md).
 * Unit inputs give a nonzero sum, so the result is never NaN.
 */
export function nlerp<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  // the shorter arc: keep in sync with src/core/quat.ts:slerp; checked by
  // test/core/quat.test.ts "slerp and nlerp choose the same arc"
  if (ax * bx + ay * by + az * bz + aw * bw < 0) {
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  const x = ax + t * (bx - ax), y = ay + t * (by - ay), z = az + t * (bz - az), w = aw + t * (bw - aw);
  // normalize, inlined: keep in sync with src/core/vec4.ts:normalize; checked bit for bit by
  // test/core/quat.test.ts "nlerp normalizes as normalize does, bit for bit"
  let l = x * x + y * y + z * z + w * w;
  if (l > 0) l = 1 / Math.sqrt(l);
  out[0] = x * l;
  out[1] = y * l;
  out[2] = z * l;
  out[3] = w * l;
  return out;
}

/**
 * The rotation angle of `a⁻¹·b` in `[0, π]` radians: how far rotation `b` is from rotation `a`.
 * `2·atan2(|vec(a*·b)|, |scalar(a*·b)|)`: accurate for tiny rotations (no `acos`), `q` and `−q`
 * give 0, scale-invariant (non-unit inputs work), never NaN; a zero quaternion gives 0.
 * @returns the angle in radians, in `[0, π]`
 */
export function angle(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  const x = aw * bx - ax * bw - ay * bz + az * by;
  const y = aw * by - ay * bw - az * bx + ax * bz;
  const z = aw * bz - az * bw - ax * by + ay * bx;
  const w = aw * bw + ax * bx + ay * by + az * bz;
  return 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), w < 0 ? -w : w);
}

/**
 * Whether `a` and `b` are approximately the same rotation: `|a·b| ≥ 1 − epsilon` (gl-matrix's rule),
 * so `q` equals `−q`. For unit inputs this accepts rotation angles up to `2·acos(1 − epsilon)`
 * (about 2.8e-3 rad for the default); use {@link angle} for a tighter test. Assumes unit inputs.
 * @param epsilon - the tolerance, {@link EPSILON} = 1e-6 by default (the same in every module)
 */
export function equals(a: ReadonlyNumArray, b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return (d < 0 ? -d : d) >= 1 - epsilon;
}

/** Whether the components of `a` and `b` are identical (`===`; `q` and `−q` differ). */
export function exactEquals(a: ReadonlyNumArray, b: ReadonlyNumArray): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
}

/**
 * The shortest-arc rotation taking the direction of `a` to the direction of `b` (any nonzero
 * lengths): `normalize(a×b, |a||b| + a·b)`. When the vectors are antiparallel (to within about
 * 5e-8 rad) the arc is not unique: the result is the half turn about an axis perpendicular to `a`,
 * chosen stably (never NaN). A zero vector gives the identity.
 */
export function rotationTo<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  const ab = Math.sqrt((ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz));
  let x = ay * bz - az * by, y = az * bx - ax * bz, z = ax * by - ay * bx;
  let w = ab + (ax * bx + ay * by + az * bz);
  if (!(w > 1e-15 * ab)) {
    if (!(ab > 0)) return identity(out);
    // Hughes & Möller 1999: drop the smallest of |ax|, |az| to build a perpendicular that is never short.
    const absX = ax < 0 ? -ax : ax, absZ = az < 0 ? -az : az;
    if (absX > absZ) { x = -ay; y = ax; z = 0; } else { x = 0; y = -az; z = ay; }
    w = 0;
  }
  const l = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * l;
  out[1] = y * l;
  out[2] = z * l;
  out[3] = w * l;
  return out;
}

/**
 * A float32 quaternion `[x, y, z, w]`. `new Quat()` is the identity. Instance methods mutate
 * `this` and return it (chainable); they forward to the free functions of this module. Methods that
 * produce something else (`toEuler`, `rotateVec3`) take an optional `out` last and allocate a
 * {@link Vec3} without one. `q.length` is the element count (4): the norm is `q.len()`, as `Vec3.len()`.
 * `JSON.stringify` writes `toJSON()`, which {@link Quat.fromJSON} reads back bit for bit;
 * Node's `util.inspect` prints `Quat(x, y, z, w)`.
 */
export class Quat extends Float32Class {
  /** `Float32Array`, so `slice`, `subarray` and `map` return plain typed arrays (docs/conventions.md). */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Quat(x = 0, y = 0, z = 0, w = 1)` stores exactly the given numbers (no normalization;
   * ±Infinity included); `new Quat(source)` copies an array-like or iterable of four numbers.
   * @throws TypeError naming the argument if it is NaN or not a number (or `source` is not an
   * array-like of numbers); RangeError if a finite value overflows float32 or `source` does not
   * have 4 elements.
   */
  constructor(x?: number, y?: number, z?: number, w?: number);
  /** `new Quat(source)`: copies an array-like or iterable of four numbers `[x, y, z, w]`. */
  constructor(source: ArrayLike<number> | Iterable<number>);
  constructor(x: unknown = 0, y: unknown = 0, z: unknown = 0, w: unknown = 1) {
    super(4);
    if (typeof x === 'object' && x !== null) {
      // biome-ignore lint/complexity/noArguments: the parameter defaults hide whether a second argument was passed
      if (arguments.length > 1) throw new TypeError('new Quat: takes four numbers or one array-like (see Quat.from), not both');
      const s = checkFloat32Numbers(x, 4, 'new Quat', 'source', true);
      this[0] = s[0];
      this[1] = s[1];
      this[2] = s[2];
      this[3] = s[3];
      return;
    }
    this[0] = checkFloat32(x, 'new Quat', 'x');
    this[1] = checkFloat32(y, 'new Quat', 'y');
    this[2] = checkFloat32(z, 'new Quat', 'z');
    this[3] = checkFloat32(w, 'new Quat', 'w');
  }

  /**
   * A new `Quat` copied from 4 finite numbers.
   * @throws RangeError on a wrong length or a value beyond the float32 range; TypeError on a
   * non-number or a source that is not an array-like or iterable.
   */
  static override from(source: ArrayLike<unknown> | Iterable<unknown>): Quat {
    const s = checkFloat32Numbers(source, 4, 'Quat.from', 'source');
    return new Quat(s[0], s[1], s[2], s[3]);
  }

  /** `Quat.of(x, y, z, w)`: a new Quat of exactly four numbers (as the constructor; `RangeError` for another count). */
  static override of(...items: number[]): Quat {
    if (items.length !== 4) throw new RangeError(`Quat.of: takes 4 numbers, got ${items.length}`);
    return new Quat(items[0], items[1], items[2], items[3]);
  }

  /**
   * The Quat that `toJSON()` wrote, bit for bit (±Infinity and −0 included).
   * @throws TypeError or RangeError (naming the entry) for anything else.
   */
  static fromJSON(json: unknown): Quat {
    const s = fromJSONNumbers(json, 4, 'Quat.fromJSON');
    return new Quat(s[0], s[1], s[2], s[3]);
  }

  /** A `Quat` aliasing 4 floats of `buffer` at `byteOffset` (a multiple of 4); writes go to the buffer. */
  static view(buffer: ArrayBufferLike, byteOffset = 0): Quat {
    const q = Reflect.construct(Float32Array, [buffer, byteOffset, 4], Quat) as Quat;
    return q;
  }

  /** `[x, y, z, w]` for `JSON.stringify`, with `"Infinity"`, `"-Infinity"`, `"-0"` (and `"NaN"`) as strings. */
  toJSON(): (number | string)[] {
    return toJSONNumbers(this, 4);
  }


  /** The vector part's x, `this[0]`. */
  get x(): number { return this[0]; }
  /** Writes the vector part's x (stored as float32). */
  set x(v: number) { this[0] = v; }
  /** The vector part's y, `this[1]`. */
  get y(): number { return this[1]; }
  /** Writes the vector part's y (stored as float32). */
  set y(v: number) { this[1] = v; }
  /** The vector part's z, `this[2]`. */
  get z(): number { return this[2]; }
  /** Writes the vector part's z (stored as float32). */
  set z(v: number) { this[2] = v; }
  /** The scalar part, `this[3]`. */
  get w(): number { return this[3]; }
  /** Writes the scalar part (stored as float32). */
  set w(v: number) { this[3] = v; }

  /** A new `Quat` with the same components. */
  clone(): Quat { return copy(new Quat(), this); }
  /** Copies `a` into this. */
  copy(a: ReadonlyNumArray): this { return copy(this, a); }
  /** Sets this to the identity. */
  identity(): this { return identity(this); }
  /** this = this·b (b applied first). */
  multiply(b: ReadonlyNumArray): this { return multiply(this, this, b); }
  /** this = a·this (this applied first). */
  premultiply(a: ReadonlyNumArray): this { return multiply(this, a, this); }
  /** Conjugates this. */
  conjugate(): this { return conjugate(this, this); }
  /** Inverts this (zero stays zero). */
  invert(): this { return invert(this, this); }
  /** Normalizes this (zero stays zero). */
  normalize(): this { return normalize(this, this); }
  /** Slerps this toward `b` by `t`. */
  slerp(b: ReadonlyNumArray, t: number): this { return slerp(this, this, b, t); }
  /** Nlerps this toward `b` by `t`. */
  nlerp(b: ReadonlyNumArray, t: number): this { return nlerp(this, this, b, t); }
  /** Sets this to the rotation by `rad` about the unit `axis`. */
  fromAxisAngle(axis: ReadonlyNumArray, rad: number): this { return fromAxisAngle(this, axis, rad); }
  /** Sets this from Euler angles in radians (see {@link fromEuler}). */
  fromEuler(x: number, y: number, z: number, order: EulerOrder = 'zyx'): this { return fromEuler(this, x, y, z, order); }
  /** Sets this from a column-major 3×3 rotation matrix. */
  fromMat3(m: ReadonlyNumArray): this { return fromMat3(this, m); }
  /** Sets this to the shortest arc from direction `a` to direction `b`. */
  rotationTo(a: ReadonlyNumArray, b: ReadonlyNumArray): this { return rotationTo(this, a, b); }
  /**
   * This rotation's Euler angles `[x, y, z]` (radians) for `order` ({@link toEuler}), written to
   * `out` (a new {@link Vec3} without one). The form `toEuler(out, order)` is deprecated (one release).
   */
  toEuler(order?: EulerOrder): Vec3;
  /** This rotation's Euler angles for `order`, written to `out`; returns `out`. */
  toEuler<T extends NumArray>(order: EulerOrder | undefined, out: T): T;
  /** @deprecated Use `toEuler(order, out)`. */
  toEuler<T extends NumArray>(out: T, order?: EulerOrder): T;
  toEuler(a?: EulerOrder | NumArray, b?: EulerOrder | NumArray): NumArray {
    if (typeof a === 'object') return toEuler(a, this, (b as EulerOrder | undefined) ?? 'zyx');
    return toEuler((b as NumArray | undefined) ?? new Vec3(), this, a ?? 'zyx');
  }
  /** Writes the unit axis to `outAxis` and returns the angle in [0, 2π]. */
  getAxisAngle(outAxis: NumArray): number { return getAxisAngle(outAxis, this); }
  /** `v` rotated by this (unit) quaternion ({@link rotateVec3}), written to `out` (a new {@link Vec3} without one). */
  rotateVec3(v: ReadonlyNumArray): Vec3;
  /** `v` rotated by this (unit) quaternion, written to `out`; returns `out`. */
  rotateVec3<T extends NumArray>(v: ReadonlyNumArray, out: T): T;
  rotateVec3(v: ReadonlyNumArray, out: NumArray = new Vec3()): NumArray { return rotateVec3(out, this, v); }
  /** 4D dot product with `b`. */
  dot(b: ReadonlyNumArray): number { return dot(this, b); }
  /** Euclidean length `|q|` (named `len` because `length` is the element count, 4). */
  len(): number { return length(this); }
  /** Squared length. */
  lengthSq(): number { return lengthSq(this); }
  /** Rotation angle from this to `b`, in [0, π]. */
  angle(b: ReadonlyNumArray): number { return angle(this, b); }
  /** Same rotation as `b` within `epsilon` ({@link equals}; q equals −q). */
  equals(b: ReadonlyNumArray, epsilon: number = EPSILON): boolean { return equals(this, b, epsilon); }
  /** Identical components. */
  exactEquals(b: ReadonlyNumArray): boolean { return exactEquals(this, b); }
}
