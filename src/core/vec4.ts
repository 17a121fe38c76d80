/**
 * vec4: homogeneous points `(x, y, z, w)` and planes `[nx, ny, nz, d]`.
 *
 * Storage is `Float32Array`; arithmetic is plain JS doubles, written once, so `out` may alias any
 * input. A point `p` is `(p, 1)`, a direction `(v, 0)`; {@link toVec3} divides by `w` and is
 * continuous in `w` (no jump at 0, never NaN). gl-matrix style: output first, returned.
 *
 * @module raymath/vec4
 */
import type { NumArray, ReadonlyNumArray } from './scalar.js';
import { divideByW } from './vec3.js';

/** A new zero vector `[0, 0, 0, 0]` (a plain `Float32Array`). */
export function create(): Float32Array {
  return new Float32Array(4);
}

/** A new vector `[x, y, z, w]` (a plain `Float32Array`). */
export function fromValues(x: number, y: number, z: number, w: number): Float32Array {
  const out = new Float32Array(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/** Sets `out` to `[x, y, z, w]`. */
export function set<T extends NumArray>(out: T, x: number, y: number, z: number, w: number): T {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/** Copies `a` into `out`. */
export function copy<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/** `out = a + b`, component by component. */
export function add<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  return out;
}

/** `out = s·a`. */
export function scale<T extends NumArray>(out: T, a: ReadonlyNumArray, s: number): T {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  out[3] = a[3] * s;
  return out;
}

/**
 * Four-component dot product in double. For a plane `[n, d]` and a point `(p, 1)` it is the
 * plane's signed distance `n·p + d` (for a unit `n`).
 */
export function dot(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/** Euclidean length of all four components. */
export function length(a: ReadonlyNumArray): number {
  const x = a[0], y = a[1], z = a[2], w = a[3];
  return Math.sqrt(x * x + y * y + z * z + w * w);
}

/**
 * `a / |a|` over all four components; the zero vector gives the zero vector (never NaN). (A plane's
 * normal is normalized by its first three components instead: `raymath/plane`.)
 */
export function normalize<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  // keep in sync with src/core/quat.ts:nlerp (its inlined copy: calling this through a scratch measured slower,
  // bench family quat); checked bit for bit by test/core/quat.test.ts "nlerp normalizes as
  // normalize does, bit for bit"
  const x = a[0], y = a[1], z = a[2], w = a[3];
  let s = x * x + y * y + z * z + w * w;
  if (s > 0) s = 1 / Math.sqrt(s);
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  out[3] = w * s;
  return out;
}

/**
 * `out = (1 − t)·a + t·b` in double: exactly `a` at t = 0 and `b` at t = 1 (vec3.lerp's form).
 * `t` is not clamped.
 */
export function lerp<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, t: number): T {
  const s = 1 - t;
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  out[0] = s * ax + t * b[0];
  out[1] = s * ay + t * b[1];
  out[2] = s * az + t * b[2];
  out[3] = s * aw + t * b[3];
  return out;
}

/** `out = M·a` for the column-major 4×4 `m` (all four rows, no divide). */
export function transformMat4<T extends NumArray>(out: T, a: ReadonlyNumArray, m: ReadonlyNumArray): T {
  const x = a[0], y = a[1], z = a[2], w = a[3];
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12] * w;
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13] * w;
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14] * w;
  out[3] = m[3] * x + m[7] * y + m[11] * z + m[15] * w;
  return out;
}

/** `out = (v, w)`: `w = 1` for a point, `w = 0` for a direction. */
export function fromVec3<T extends NumArray>(out: T, v: ReadonlyNumArray, w: number): T {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
  out[3] = w;
  return out;
}

/**
 * The Cartesian point of the homogeneous `v`: `(x, y, z) / w`. At `w = 0` (a direction, the point
 * at infinity) each nonzero component becomes ±Infinity by its sign and each zero one stays 0, as
 * `vec3.transformPoint` does: the limit of a tiny positive `w`, so there is no jump at 0 and no NaN
 * from finite input (a tiny `w` of either sign gives a far point, overflowing to ±Infinity at most).
 * `out` is a 3-vector; it may alias `v`. The rule is `vec3.divideByW`'s.
 */
export function toVec3<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  return divideByW(out, v[0], v[1], v[2], v[3]);
}
