/**
 * Rays `R(t) = O + t·D` for `t` in `[0, tMax]`, and pbrt-style ray differentials.
 *
 * Free functions take structural types ({@link RayLike}), so `{ origin: [..], direction: [..],
 * tMax: Infinity }` works; the {@link Ray} class (last in this file) holds one `Float32Array` of 7.
 * Matrices are 4×4 column-major with the translation in `m[12..14]`.
 *
 * @module raymath/ray
 */
import type { DepthConvention } from '../core/mat4.js';
import { invert, multiply } from '../core/mat4.js';
import { checkFloat32, checkNumbers } from '../core/validate.js';
import {
  formatNumber, formatTuple, fromJSONNumber, fromJSONNumbers, inspectable, jsonObject, toJSONNumber, toJSONNumbers, type JSONNumber,
} from '../core/serialize.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import { Vec3, divideByW } from '../core/vec3.js';

/** A ray: origin point, direction vector (any length) and the largest parameter `tMax` it reaches. */
export interface RayLike {
  /** The start point `O`, 3 components. */
  origin: ReadonlyNumArray;
  /** The direction `D`, 3 components, any length: `t` is in units of it. */
  direction: ReadonlyNumArray;
  /** The largest `t` the ray reaches (`Infinity` for an unbounded ray). */
  tMax: number;
}

/** A writable ray (the `out` of the functions here). */
export interface MutableRayLike {
  /** The start point `O`, 3 components. */
  origin: NumArray;
  /** The direction `D`, 3 components, any length. */
  direction: NumArray;
  /** The largest `t` the ray reaches. */
  tMax: number;
}

/**
 * A ray with its two differential rays, in pbrt's shape (pbrt-v4 `RayDifferential`): the rays
 * through the neighbouring pixel one step right (`rx…`) and one step down (`ry…`) in raster space.
 */
export interface RayDifferentialLike extends RayLike {
  /** Origin of the ray one pixel to the right. */
  rxOrigin: ReadonlyNumArray;
  /** Direction of the ray one pixel to the right. */
  rxDirection: ReadonlyNumArray;
  /** Origin of the ray one pixel down. */
  ryOrigin: ReadonlyNumArray;
  /** Direction of the ray one pixel down. */
  ryDirection: ReadonlyNumArray;
}

/** A writable {@link RayDifferentialLike}. */
export interface MutableRayDifferentialLike extends MutableRayLike {
  /** Origin of the ray one pixel to the right. */
  rxOrigin: NumArray;
  /** Direction of the ray one pixel to the right. */
  rxDirection: NumArray;
  /** Origin of the ray one pixel down. */
  ryOrigin: NumArray;
  /** Direction of the ray one pixel down. */
  ryDirection: NumArray;
}

/**
 * A pinhole (perspective) camera. In camera space it sits at the origin, looks down −Z with +Y
 * up and +X right (right-handed, the OpenGL/gl-matrix convention); `cameraToWorld` (a column-major
 * 4×4, assumed affine, e.g. the inverse of a `lookAt` view matrix) places it in the world.
 * `fovY` is the full vertical field of view in radians; `width` and `height` are the image size
 * in pixels (the aspect ratio is `width / height`).
 */
export interface PinholeCamera {
  /** Camera-to-world matrix, column-major 4×4, assumed affine. */
  cameraToWorld: ReadonlyNumArray;
  /** Full vertical field of view, radians. */
  fovY: number;
  /** Image width in pixels. */
  width: number;
  /** Image height in pixels. */
  height: number;
}

/** `origin + t·direction`, written to `out`. Returns `out`. */
export function at<T extends NumArray>(out: T, ray: RayLike, t: number): T {
  const o = ray.origin, d = ray.direction;
  const x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
  out[0] = x; out[1] = y; out[2] = z;
  return out;
}

/** Copies `ray` (origin, direction, tMax) into `out`. Returns `out`. */
export function copy<T extends MutableRayLike>(out: T, ray: RayLike): T {
  const o = ray.origin, d = ray.direction;
  const o0 = o[0], o1 = o[1], o2 = o[2], d0 = d[0], d1 = d[1], d2 = d[2];
  out.origin[0] = o0; out.origin[1] = o1; out.origin[2] = o2;
  out.direction[0] = d0; out.direction[1] = d1; out.direction[2] = d2;
  out.tMax = ray.tMax;
  return out;
}

/**
 * The reciprocal direction `1 / d` per component, written to `out`: the input of
 * `intersectRayInverse` (in `raymath/aabb`), which tests one ray against many boxes without a
 * division per box. A ±0 component gives ±Infinity, which that test handles. `out` holds doubles
 * (a `Float64Array` or a plain array; the type refuses a `Float32Array`, whose rounding of `1/d`
 * would void that test's guarantee on grazing rays). Returns `out`.
 */
export function inverseDirection<T extends Float64Array | number[]>(out: T, ray: RayLike): T {
  const d = ray.direction;
  const x = 1 / d[0], y = 1 / d[1], z = 1 / d[2];
  out[0] = x; out[1] = y; out[2] = z;
  return out;
}

/**
 * Writes `m·(x, y, z, 1)` divided by its w into `out` by `vec3.divideByW` (the w = 0 rule of
 * `vec3.transformPoint`: the point at infinity, each nonzero component ±Infinity, zero components 0).
 */
function writePoint(out: NumArray, m: ReadonlyNumArray, x: number, y: number, z: number): void {
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const tx = m[0] * x + m[4] * y + m[8] * z + m[12];
  const ty = m[1] * x + m[5] * y + m[9] * z + m[13];
  const tz = m[2] * x + m[6] * y + m[10] * z + m[14];
  divideByW(out, tx, ty, tz, w);
}

/**
 * The ray `ray` mapped by the 4×4 matrix `m`, written to `out` (may alias `ray`): the origin as a
 * point with the divide by `w` (as `vec3.transformPoint`, w = 0 included), the direction as a vector
 * (upper 3×3 only; assumes `m` affine). The direction is NOT renormalized, so `t` names the same
 * point before and after (`at(transform(r), t) = m·at(r, t)`) and `tMax` is copied unchanged.
 * @param m column-major 4×4 matrix, assumed affine for the direction
 * @returns `out`
 */
export function transform<T extends MutableRayLike>(out: T, ray: RayLike, m: ReadonlyNumArray): T {
  const o = ray.origin, d = ray.direction;
  const ox = o[0], oy = o[1], oz = o[2], dx = d[0], dy = d[1], dz = d[2];
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  writePoint(out.origin, m, ox, oy, oz);
  out.direction[0] = m0 * dx + m4 * dy + m8 * dz;
  out.direction[1] = m1 * dx + m5 * dy + m9 * dz;
  out.direction[2] = m2 * dx + m6 * dy + m10 * dz;
  out.tMax = ray.tMax;
  return out;
}

/** A ray differential whose six vectors are `Float32Array`s of 3 (what {@link createRayDifferential} returns). */
export interface RayDifferential32 extends MutableRayDifferentialLike {
  /** The primary ray's origin. */
  origin: Float32Array;
  /** The primary ray's direction. */
  direction: Float32Array;
  /** Origin of the ray one pixel to the right. */
  rxOrigin: Float32Array;
  /** Direction of the ray one pixel to the right. */
  rxDirection: Float32Array;
  /** Origin of the ray one pixel down. */
  ryOrigin: Float32Array;
  /** Direction of the ray one pixel down. */
  ryDirection: Float32Array;
}

/** A new ray differential with `Float32Array` fields, all zero, `tMax = Infinity`. */
export function createRayDifferential(): RayDifferential32 {
  return {
    origin: new Float32Array(3),
    direction: new Float32Array(3),
    tMax: Infinity,
    rxOrigin: new Float32Array(3),
    rxDirection: new Float32Array(3),
    ryOrigin: new Float32Array(3),
    ryDirection: new Float32Array(3),
  };
}

/** Writes `M·(x, y, z)` (upper 3×3) normalized into `out`; a zero vector stays zero. */
function writeDirection(out: NumArray, m: ReadonlyNumArray, x: number, y: number, z: number): void {
  const a = m[0] * x + m[4] * y + m[8] * z;
  const b = m[1] * x + m[5] * y + m[9] * z;
  const c = m[2] * x + m[6] * y + m[10] * z;
  const l = Math.sqrt(a * a + b * b + c * c);
  const s = l > 0 ? 1 / l : 0;
  out[0] = a * s; out[1] = b * s; out[2] = c * s;
}

/**
 * The primary ray of a pinhole `camera` through the raster point `(px + 0.5, py + 0.5)` (x right,
 * y down, `(0, 0)` the image's top-left corner) with its two differentials, written to `out`. All
 * three rays start at the camera's position with unit world directions: `direction` through the
 * point, `rxDirection` one pixel right, `ryDirection` one pixel down; `tMax = Infinity`.
 * pbrt-v4 `PerspectiveCamera::GenerateRayDifferential` (conventions: docs/picking.md).
 * @returns `out`
 */
export function generateRayDifferential<T extends MutableRayDifferentialLike>(out: T, camera: PinholeCamera, px: number, py: number): T {
  const m = camera.cameraToWorld;
  const tanHalf = Math.tan(0.5 * camera.fovY);
  const w = camera.width, h = camera.height;
  // side of one (square) pixel on the image plane at distance 1: 2·tan(fovY/2)·aspect / width
  const step = (2 * tanHalf) / h;
  const x = (px + 0.5 - 0.5 * w) * step;
  const y = (0.5 * h - (py + 0.5)) * step;
  const iw = 1 / m[15];
  const ox = m[12] * iw, oy = m[13] * iw, oz = m[14] * iw;
  out.origin[0] = ox; out.origin[1] = oy; out.origin[2] = oz;
  out.rxOrigin[0] = ox; out.rxOrigin[1] = oy; out.rxOrigin[2] = oz;
  out.ryOrigin[0] = ox; out.ryOrigin[1] = oy; out.ryOrigin[2] = oz;
  writeDirection(out.direction, m, x, y, -1);
  writeDirection(out.rxDirection, m, x + step, y, -1);
  writeDirection(out.ryDirection, m, x, y - step, -1);
  out.tMax = Infinity;
  return out;
}

/**
 * Scales the differentials of `rd` in place by `s` (pbrt-v4 `RayDifferential::ScaleDifferentials`):
 * `rxOrigin = o + (rxOrigin − o)·s`, `rxDirection = d + (rxDirection − d)·s`, and the same for y.
 * With `n` samples per pixel use `s = 1/√n`, so the footprint matches the sample spacing. Returns `rd`.
 */
export function scaleDifferentials<T extends MutableRayDifferentialLike>(rd: T, s: number): T {
  const o = rd.origin, d = rd.direction;
  const o0 = o[0], o1 = o[1], o2 = o[2], d0 = d[0], d1 = d[1], d2 = d[2];
  const a = rd.rxOrigin, b = rd.rxDirection, c = rd.ryOrigin, e = rd.ryDirection;
  a[0] = o0 + (a[0] - o0) * s; a[1] = o1 + (a[1] - o1) * s; a[2] = o2 + (a[2] - o2) * s;
  b[0] = d0 + (b[0] - d0) * s; b[1] = d1 + (b[1] - d1) * s; b[2] = d2 + (b[2] - d2) * s;
  c[0] = o0 + (c[0] - o0) * s; c[1] = o1 + (c[1] - o1) * s; c[2] = o2 + (c[2] - o2) * s;
  e[0] = d0 + (e[0] - d0) * s; e[1] = d1 + (e[1] - d1) * s; e[2] = d2 + (e[2] - d2) * s;
  return rd;
}

function transformPointInto(out: NumArray, p: ReadonlyNumArray, m: ReadonlyNumArray): void {
  writePoint(out, m, p[0], p[1], p[2]);
}

function transformVectorInto(out: NumArray, v: ReadonlyNumArray, m: ReadonlyNumArray): void {
  const x = v[0], y = v[1], z = v[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
}

/**
 * The ray differential `rd` mapped by `m`, written to `out` (may alias `rd`): the three origins as
 * points (with the w-divide), the three directions as vectors, not renormalized, `tMax` copied
 * (the same rules as {@link transform}). Returns `out`.
 */
export function transformDifferential<T extends MutableRayDifferentialLike>(out: T, rd: RayDifferentialLike, m: ReadonlyNumArray): T {
  transformPointInto(out.origin, rd.origin, m);
  transformVectorInto(out.direction, rd.direction, m);
  transformPointInto(out.rxOrigin, rd.rxOrigin, m);
  transformVectorInto(out.rxDirection, rd.rxDirection, m);
  transformPointInto(out.ryOrigin, rd.ryOrigin, m);
  transformVectorInto(out.ryDirection, rd.ryDirection, m);
  out.tMax = rd.tMax;
  return out;
}

/**
 * The chapter's ray differentials: `outX` is `ray` with its origin moved by `deltaX` along world +X,
 * `outY` with its origin moved by `deltaY` along world +Y; both keep `ray`'s direction and `tMax`.
 * The orthographic special case (docs/picking.md); a pinhole camera's differentials differ in
 * direction ({@link generateRayDifferential}). Use distinct objects for `outX`, `outY` and `ray`.
 * @returns `outX`
 */
export function offsetOriginDifferentials<T extends MutableRayLike>(outX: T, outY: MutableRayLike, ray: RayLike, deltaX: number, deltaY: number): T {
  const o = ray.origin, d = ray.direction;
  const o0 = o[0], o1 = o[1], o2 = o[2], d0 = d[0], d1 = d[1], d2 = d[2], tMax = ray.tMax;
  outX.origin[0] = o0 + deltaX; outX.origin[1] = o1; outX.origin[2] = o2;
  outX.direction[0] = d0; outX.direction[1] = d1; outX.direction[2] = d2;
  outX.tMax = tMax;
  outY.origin[0] = o0; outY.origin[1] = o1 + deltaY; outY.origin[2] = o2;
  outY.direction[0] = d0; outY.direction[1] = d1; outY.direction[2] = d2;
  outY.tMax = tMax;
  return outX;
}


// ---- Picking rays: fromNDC ----

export type { DepthConvention } from '../core/mat4.js';

/**
 * Below this ratio of the far point's w to the magnitude of the matrix's w row, {@link fromNDC} takes
 * the far point to be at infinity: 4 float32 ulps, so the rounding of a float32 inverse of an infinite
 * projection (a tiny w of either sign) counts as w = 0.
 */
const FAR_W_ZERO = 2 ** -22;

/**
 * The same threshold for the double inverse of {@link fromCamera}: far above the double rounding of
 * an infinite projection's inverse, far below the w of any finite far plane a float32 projection
 * holds (whose far/near ratio is below 2^25), so such a plane stays finite.
 */
const FAR_W_ZERO_DOUBLE = 2 ** -40;

/**
 * The picking ray through the NDC point `(x, y)` (x right, y up, in [−1, 1]) of a camera whose inverse
 * view-projection matrix is `inverseViewProjection`: `origin` on the near plane, `direction` the unit
 * vector toward the far-plane point, `tMax` the distance between them (`Infinity` for an infinite far
 * plane); perspective or orthographic; never NaN. A matrix mapping both points to one gives a zero
 * direction and `tMax = 0`. Keep the inverse in double, or use {@link fromCamera} (docs/picking.md).
 * @throws RangeError if `depth` is not `'NO'`, `'ZO'` or `'reverseZ'`.
 * @returns `out`
 */
export function fromNDC<T extends MutableRayLike>(out: T, x: number, y: number, inverseViewProjection: ReadonlyNumArray, depth: DepthConvention = 'NO'): T {
  return unprojectRay(out, x, y, inverseViewProjection, depth, FAR_W_ZERO);
}

// fromNDC's body, with the far-w threshold as a parameter: 2^-22 for an inverse that may be
// float32 (fromNDC), FAR_W_ZERO_DOUBLE for the double inverse of fromCamera
function unprojectRay<T extends MutableRayLike>(
  out: T, x: number, y: number, inverseViewProjection: ReadonlyNumArray, depth: DepthConvention, farWZero: number,
): T {
  let zn: number, zf: number;
  if (depth === 'NO') {
    zn = -1; zf = 1;
  } else if (depth === 'ZO') {
    zn = 0; zf = 1;
  } else if (depth === 'reverseZ') {
    zn = 1; zf = 0;
  } else {
    throw new RangeError(`ray.fromNDC: depth must be 'NO', 'ZO' or 'reverseZ', got ${String(depth)}`);
  }
  const m = inverseViewProjection;
  const m8 = m[8], m9 = m[9], m10 = m[10], m11 = m[11];
  const ax = m[3] * x, ay = m[7] * y, m15 = m[15];
  // m·(x, y, 0, 1), shared by both points
  const cx = m[0] * x + m[4] * y + m[12];
  const cy = m[1] * x + m[5] * y + m[13];
  const cz = m[2] * x + m[6] * y + m[14];
  const cw = ax + ay + m15;
  const nx = cx + m8 * zn, ny = cy + m9 * zn, nz = cz + m10 * zn, nw = cw + m11 * zn;
  const fx = cx + m8 * zf, fy = cy + m9 * zf, fz = cz + m10 * zf;
  let fw = cw + m11 * zf;
  // a far w within rounding of the w row's magnitude is the point at infinity
  const wScale = (ax < 0 ? -ax : ax) + (ay < 0 ? -ay : ay) + (m11 < 0 ? -m11 : m11) + (m15 < 0 ? -m15 : m15);
  if ((fw < 0 ? -fw : fw) <= farWZero * wScale) fw = 0;
  // far w of the other sign than the near one (a matrix of another convention): the segment from
  // the near point to the far one passes through infinity, and so does the ray
  const infinite = fw === 0 || (nw < 0) !== (fw < 0);
  // d/ds of the point (1 − s)·N + s·F at s = 0, times w_n² > 0: toward F along the segment
  const dx = fx * nw - nx * fw, dy = fy * nw - ny * fw, dz = fz * nw - nz * fw;
  const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
  const s = len > 0 ? 1 / len : 0;
  if (nw !== 0) {
    out.origin[0] = nx / nw; out.origin[1] = ny / nw; out.origin[2] = nz / nw;
  } else {
    // a near point at infinity (not a projection's inverse): transformPoint's rule, never NaN
    writePoint(out.origin, m, x, y, zn);
  }
  out.direction[0] = dx * s; out.direction[1] = dy * s; out.direction[2] = dz * s;
  const nf = (nw < 0 ? -nw : nw) * (fw < 0 ? -fw : fw);
  out.tMax = !(len > 0) ? 0 : infinite || !(nf > 0) ? Infinity : len / nf;
  return out;
}

// fromCamera's scratch: projection · view and its inverse, in double
const CAMERA_VP = /*@__PURE__*/ new Float64Array(16);
const CAMERA_INV = /*@__PURE__*/ new Float64Array(16);

/**
 * The picking ray through the NDC point `(x, y)` of the camera `projection · view`, as {@link fromNDC}
 * gives it, with the product and its inverse taken in double inside (no allocation), whatever the
 * matrices' storage. A finite far plane of a float32 projection stays finite (docs/picking.md).
 * @throws RangeError if `depth` is not `'NO'`, `'ZO'` or `'reverseZ'`.
 * @returns `out`, or `null` (with `out` untouched) when `projection · view` is numerically singular
 */
export function fromCamera<T extends MutableRayLike>(
  out: T, x: number, y: number, view: ReadonlyNumArray, projection: ReadonlyNumArray, depth: DepthConvention = 'NO',
): T | null {
  if (depth !== 'NO' && depth !== 'ZO' && depth !== 'reverseZ') {
    throw new RangeError(`ray.fromCamera: depth must be 'NO', 'ZO' or 'reverseZ', got ${String(depth)}`);
  }
  if (invert(CAMERA_INV, multiply(CAMERA_VP, projection, view)) === null) return null;
  return unprojectRay(out, x, y, CAMERA_INV, depth, FAR_W_ZERO_DOUBLE);
}

/** `Ray { origin: Vec3(…), direction: Vec3(…), tMax: … }` in Node's `util.inspect` and `console.log`. */
function inspectRay(this: Ray): string {
  const d = this.data;
  return `Ray { origin: ${formatTuple('Vec3', d, 0, 3)}, direction: ${formatTuple('Vec3', d, 3, 3)}, tMax: ${formatNumber(d[6])} }`;
}

/**
 * A ray stored in one `Float32Array` of 7: origin (3), direction (3), tMax. `ray.origin` and
 * `ray.direction` are {@link Vec3} views of it; `ray.tMax` reads and writes the 7th float.
 * `new Ray(origin = (0,0,0), direction = (0,0,−1), tMax = Infinity)` copies its arguments (input
 * rules: docs/conventions.md); the direction is stored as given (not normalized). Methods forward
 * to the free functions above and mutate `this`; JSON and `util.inspect` as every class.
 */
export class Ray extends /*@__PURE__*/ inspectable<Ray>(inspectRay) {
  /** The seven stored floats: `origin.xyz, direction.xyz, tMax`. */
  readonly data: Float32Array;
  /** The origin (a view of `data[0..2]`). */
  readonly origin: Vec3;
  /** The direction (a view of `data[3..5]`). */
  readonly direction: Vec3;

  /**
   * @param origin the origin (3 finite numbers; default 0, 0, 0)
   * @param direction the direction, any length (3 finite numbers; default 0, 0, −1)
   * @param tMax the largest parameter the ray reaches (not NaN; default Infinity)
   */
  constructor(origin?: Iterable<number> | ReadonlyNumArray, direction?: Iterable<number> | ReadonlyNumArray, tMax: number = Infinity) {
    super();
    const data = new Float32Array(7);
    this.data = data;
    this.origin = Vec3.view(data.buffer, 0);
    this.direction = Vec3.view(data.buffer, 12);
    // the validated copies are what is stored (an iterable can be read only once)
    if (origin !== undefined) {
      const o = checkNumbers(origin, 3, 'Ray', 'origin');
      data[0] = o[0]; data[1] = o[1]; data[2] = o[2];
    }
    if (direction !== undefined) {
      const d = checkNumbers(direction, 3, 'Ray', 'direction');
      data[3] = d[0]; data[4] = d[1]; data[5] = d[2];
    } else {
      data[5] = -1;
    }
    data[6] = checkFloat32(tMax, 'Ray', 'tMax');
  }

  /** The ray a {@link toJSON} result describes (also after `JSON.stringify`/`JSON.parse`). TypeError/RangeError on any other shape. */
  static fromJSON(json: unknown): Ray {
    const o = jsonObject(json, 'Ray.fromJSON');
    return new Ray(
      fromJSONNumbers(o.origin, 3, 'Ray.fromJSON', 'origin', false),
      fromJSONNumbers(o.direction, 3, 'Ray.fromJSON', 'direction', false),
      fromJSONNumber(o.tMax, 'Ray.fromJSON', 'tMax'),
    );
  }

  /** `{ origin: [x, y, z], direction: [x, y, z], tMax }`, with Infinity and −0 as strings (JSON cannot carry them). */
  toJSON(): {
    /** The origin `[x, y, z]`. */
    origin: JSONNumber[];
    /** The direction `[x, y, z]`. */
    direction: JSONNumber[];
    /** The length in units of `direction`. */
    tMax: JSONNumber;
  } {
    const d = this.data;
    return { origin: toJSONNumbers(d, 3), direction: toJSONNumbers(d.subarray(3, 6), 3), tMax: toJSONNumber(d[6]) };
  }

  /** The largest parameter the ray reaches (stored as float32). */
  get tMax(): number {
    return this.data[6];
  }
  /** Writes the ray's length (stored as float32; Infinity for an unbounded ray). */
  set tMax(t: number) {
    this.data[6] = t;
  }

  /** A copy of this ray. */
  clone(): Ray {
    return copy(new Ray(), this);
  }
  /** Copies `ray` into this one. */
  copy(ray: RayLike): this {
    return copy(this, ray);
  }
  /** The point at parameter `t`, written to `out` (a new Vec3 when omitted). */
  at(t: number): Vec3;
  /** `origin + t·direction`, written to `out`; returns `out`. */
  at<T extends NumArray>(t: number, out: T): T;
  at(t: number, out: NumArray = new Vec3()): NumArray {
    return at(out, this, t);
  }
  /** Maps this ray by `m` in place (see {@link transform}). */
  transform(m: ReadonlyNumArray): this {
    return transform(this, this, m);
  }
}
