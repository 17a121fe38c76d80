/**
 * Planes as four numbers `[nx, ny, nz, d]`: the points `x` with `n·x + d = 0`, `n` a unit normal.
 * The signed distance of a point is `n·x + d` (positive on the side `n` points to). Functions take
 * any array-like of 4 and write any writable array-like `out`; {@link create} gives a
 * `Float32Array(4)`. Arithmetic is in double, rounded once on store.
 *
 * @module raymath/plane
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from './ray.js';
import { invert } from '../core/mat4.js';

/** A new plane, `x = 0` with normal `+x` (`[1, 0, 0, 0]`). */
export function create(): Float32Array {
  const out = new Float32Array(4);
  out[0] = 1;
  return out;
}

/**
 * The plane through `point` with normal `normal` (normalized here). A zero normal gives the
 * zero plane `[0, 0, 0, 0]` (no NaN). Returns `out`; `out` may alias either input.
 */
export function fromPointNormal<T extends NumArray>(out: T, point: ReadonlyNumArray, normal: ReadonlyNumArray): T {
  const px = point[0], py = point[1], pz = point[2];
  let nx = normal[0], ny = normal[1], nz = normal[2];
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (len > 0) { nx /= len; ny /= len; nz /= len; } else { nx = 0; ny = 0; nz = 0; }
  out[0] = nx; out[1] = ny; out[2] = nz;
  out[3] = -(nx * px + ny * py + nz * pz);
  return out;
}

/**
 * The plane through `a`, `b`, `c` with normal `(b − a) × (c − a)` normalized (counter-clockwise
 * seen from the side the normal points to). Collinear points give the zero plane `[0, 0, 0, 0]`.
 * Returns `out`; `out` may alias any input.
 */
export function fromPoints<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): T {
  const ax = a[0], ay = a[1], az = a[2];
  const ux = b[0] - ax, uy = b[1] - ay, uz = b[2] - az;
  const vx = c[0] - ax, vy = c[1] - ay, vz = c[2] - az;
  let nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (len > 0 && len < Infinity) { nx /= len; ny /= len; nz /= len; } else { nx = 0; ny = 0; nz = 0; }
  out[0] = nx; out[1] = ny; out[2] = nz;
  out[3] = -(nx * ax + ny * ay + nz * az);
  return out;
}

/**
 * Scales `p` so its normal is unit (all four numbers divided by `|n|`); the half-space `n·x + d ≥ 0`
 * is unchanged. A zero normal is copied as it is. Returns `out`; `out` may alias `p`.
 */
export function normalize<T extends NumArray>(out: T, p: ReadonlyNumArray): T {
  const nx = p[0], ny = p[1], nz = p[2], d = p[3];
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  const s = len > 0 ? 1 / len : 1;
  out[0] = nx * s; out[1] = ny * s; out[2] = nz * s; out[3] = d * s;
  return out;
}

/** Signed distance `n·x + d` of the point `x` from the plane `p` (a distance when `n` is unit). */
export function distanceToPoint(p: ReadonlyNumArray, x: ReadonlyNumArray): number {
  return p[0] * x[0] + p[1] * x[1] + p[2] * x[2] + p[3];
}

const inv = /*@__PURE__*/ new Float64Array(16);

/**
 * The image of plane `p` under the point transform `m` (4×4 column-major), normalized: `x` on `p` ⇔
 * `M·x` on the result (the inverse transpose, a plane being a covector). An affine `m` maps the normal
 * by the cofactor matrix, signed so it keeps pointing to the image of its side, with no division
 * (no NaN for a singular 3×3); a projective `m` goes through `mat4.invert`, and a singular one gives
 * the zero plane `[0, 0, 0, 0]`. `out` may alias `p`. Derivation: docs/normals.md.
 * @returns `out`
 */
export function transform<T extends NumArray>(out: T, p: ReadonlyNumArray, m: ReadonlyNumArray): T {
  const nx = p[0], ny = p[1], nz = p[2], d = p[3];
  let ox: number, oy: number, oz: number, od: number;
  if (m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1) {
    const a00 = m[0], a01 = m[1], a02 = m[2], a10 = m[4], a11 = m[5], a12 = m[6], a20 = m[8], a21 = m[9], a22 = m[10];
    // cofactors: columns of cof(A) are the crosses of A's columns
    const c00 = a11 * a22 - a12 * a21, c01 = a12 * a20 - a10 * a22, c02 = a10 * a21 - a11 * a20;
    const c10 = a21 * a02 - a22 * a01, c11 = a22 * a00 - a20 * a02, c12 = a20 * a01 - a21 * a00;
    const c20 = a01 * a12 - a02 * a11, c21 = a02 * a10 - a00 * a12, c22 = a00 * a11 - a01 * a10;
    const det = a00 * c00 + a01 * c01 + a02 * c02;
    const s = det < 0 ? -1 : 1;
    // n' = s·cof(A)·n, where cof(A) row i is (c0i, c1i, c2i) in column-major reading of the crosses
    ox = s * (c00 * nx + c10 * ny + c20 * nz);
    oy = s * (c01 * nx + c11 * ny + c21 * nz);
    oz = s * (c02 * nx + c12 * ny + c22 * nz);
    od = d * (det < 0 ? -det : det) - (ox * m[12] + oy * m[13] + oz * m[14]);
  } else {
    if (invert(inv, m) === null) {
      out[0] = 0; out[1] = 0; out[2] = 0; out[3] = 0;
      return out;
    }
    // p' = M^-T p: component j is column j of M^-1 dotted with p
    ox = inv[0] * nx + inv[1] * ny + inv[2] * nz + inv[3] * d;
    oy = inv[4] * nx + inv[5] * ny + inv[6] * nz + inv[7] * d;
    oz = inv[8] * nx + inv[9] * ny + inv[10] * nz + inv[11] * d;
    od = inv[12] * nx + inv[13] * ny + inv[14] * nz + inv[15] * d;
  }
  const len = Math.sqrt(ox * ox + oy * oy + oz * oz);
  const k = len > 0 && len < Infinity ? 1 / len : 0;
  out[0] = ox * k; out[1] = oy * k; out[2] = oz * k; out[3] = od * k;
  return out;
}

/**
 * Distance along `ray` to the plane: the `t` in `[0, ray.tMax]` with `origin + t·direction` on the
 * plane, `0` when the origin lies on it, `Infinity` when there is none (parallel, behind, beyond
 * `tMax`, or NaN input). Either side of the plane is hit (it is a surface, not a half-space).
 */
export function intersectRay(p: ReadonlyNumArray, ray: RayLike): number {
  const o = ray.origin, dir = ray.direction;
  const s = p[0] * o[0] + p[1] * o[1] + p[2] * o[2] + p[3];
  if (s === 0) return ray.tMax >= 0 ? 0 : Infinity;
  const den = p[0] * dir[0] + p[1] * dir[1] + p[2] * dir[2];
  const t = -s / den;
  return t >= 0 && t <= ray.tMax ? t : Infinity;
}
