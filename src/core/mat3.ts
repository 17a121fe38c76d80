/**
 * 3×3 matrices: column-major (`m[col * 3 + row]`), right-handed. They hold rotations (an OBB's
 * axes are its columns), linear parts of affine transforms and normal matrices.
 *
 * Read float32, compute in double, round once on store; `out` may alias any input.
 * Local names follow `aCR`: `a12` is column 1, row 2, i.e. `a[5]`.
 *
 * @module raymath/mat3
 */
import type { NumArray, ReadonlyNumArray } from './scalar.js';
import { EPSILON } from './scalar.js';
import { checkFloat32Numbers, fillMatrixArguments } from './validate.js';
import { Float32Class, fromJSONNumbers, toJSONNumbers } from './serialize.js';
import { SINGULAR_CONDITION, conditionBelow, hadamard3 } from './condition.js';

export { SINGULAR_CONDITION };

// The inverse handed to the condition certificate (cold path).
const INV3 = /*@__PURE__*/ new Float64Array(9);

/** A new identity matrix (a `Float32Array` of 9). */
export function create(): Float32Array {
  const out = new Float32Array(9);
  out[0] = out[4] = out[8] = 1;
  return out;
}

/** A new `Float32Array` copy of `a`. */
export function clone(a: ReadonlyNumArray): Float32Array {
  const out = new Float32Array(9);
  for (let i = 0; i < 9; i++) out[i] = a[i];
  return out;
}

/** A new matrix from 9 values in column-major order (`m00 m01 m02` is the first column). */
export function fromValues(m00: number, m01: number, m02: number, m10: number, m11: number, m12: number, m20: number, m21: number, m22: number): Float32Array {
  return set(new Float32Array(9), m00, m01, m02, m10, m11, m12, m20, m21, m22);
}

/** Sets `out` from 9 values in column-major order. */
export function set<T extends NumArray>(
  out: T, m00: number, m01: number, m02: number, m10: number, m11: number, m12: number, m20: number, m21: number, m22: number,
): T {
  out[0] = m00; out[1] = m01; out[2] = m02;
  out[3] = m10; out[4] = m11; out[5] = m12;
  out[6] = m20; out[7] = m21; out[8] = m22;
  return out;
}

/** Copies `a` into `out`. */
export function copy<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  for (let i = 0; i < 9; i++) out[i] = a[i];
  return out;
}

/** Sets `out` to the identity. */
export function identity<T extends NumArray>(out: T): T {
  out[0] = 1; out[1] = 0; out[2] = 0;
  out[3] = 0; out[4] = 1; out[5] = 0;
  out[6] = 0; out[7] = 0; out[8] = 1;
  return out;
}

/** Approximate equality, per element: |a − b| ≤ epsilon · max(1, |a|, |b|) (gl-matrix's rule). NaN equals nothing. */
export function equals(a: ReadonlyNumArray, b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
  for (let i = 0; i < 9; i++) {
    const x = a[i], y = b[i];
    const ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
    const m = ax > ay ? (ax > 1 ? ax : 1) : ay > 1 ? ay : 1;
    const d = x - y;
    if (!((d < 0 ? -d : d) <= epsilon * m)) return false;
  }
  return true;
}

/** Exact element-wise equality (`===`). */
export function exactEquals(a: ReadonlyNumArray, b: ReadonlyNumArray): boolean {
  for (let i = 0; i < 9; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** `out = a · b` (apply `b` first). Each element is one double dot product, rounded once. */
export function multiply<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  const b00 = b[0], b01 = b[1], b02 = b[2], b10 = b[3], b11 = b[4], b12 = b[5], b20 = b[6], b21 = b[7], b22 = b[8];
  out[0] = b00 * a00 + b01 * a10 + b02 * a20;
  out[1] = b00 * a01 + b01 * a11 + b02 * a21;
  out[2] = b00 * a02 + b01 * a12 + b02 * a22;
  out[3] = b10 * a00 + b11 * a10 + b12 * a20;
  out[4] = b10 * a01 + b11 * a11 + b12 * a21;
  out[5] = b10 * a02 + b11 * a12 + b12 * a22;
  out[6] = b20 * a00 + b21 * a10 + b22 * a20;
  out[7] = b20 * a01 + b21 * a11 + b22 * a21;
  out[8] = b20 * a02 + b21 * a12 + b22 * a22;
  return out;
}

/** `out = aᵀ`. For a rotation this is its inverse. */
export function transpose<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  const a01 = a[1], a02 = a[2], a12 = a[5];
  out[0] = a[0]; out[1] = a[3]; out[2] = a[6];
  out[3] = a01; out[4] = a[4]; out[5] = a[7];
  out[6] = a02; out[7] = a12; out[8] = a[8];
  return out;
}

/** The determinant of `a`, in double (expansion along the first row); finite for finite input in the float32 range. */
export function determinant(a: ReadonlyNumArray): number {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  return a00 * (a11 * a22 - a12 * a21) + a10 * (a02 * a21 - a01 * a22) + a20 * (a01 * a12 - a02 * a11);
}

/**
 * `out` = the cofactor matrix of `a` (`cof(a)[r][c]` = signed minor at `(r, c)`), which equals
 * `det(a) · a⁻ᵀ` and is the transpose of the adjugate. Maps normals like the inverse transpose but
 * needs no division, so it is defined for singular `a`; it flips normals when `det(a) < 0`.
 */
export function cofactor<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  out[0] = a11 * a22 - a12 * a21; out[1] = a12 * a20 - a10 * a22; out[2] = a10 * a21 - a11 * a20;
  out[3] = a02 * a21 - a01 * a22; out[4] = a00 * a22 - a02 * a20; out[5] = a01 * a20 - a00 * a21;
  out[6] = a01 * a12 - a02 * a11; out[7] = a02 * a10 - a00 * a12; out[8] = a00 * a11 - a01 * a10;
  return out;
}

/**
 * `out = a⁻¹` by cofactors, or `null` (with `out` untouched) when `a` is singular or numerically
 * singular: a zero or non-finite determinant, or a componentwise condition number ρ(|a⁻¹|·|a|)
 * (Bauer–Skeel) of at least {@link SINGULAR_CONDITION} = 2^24, the same rule as `mat4.invert`.
 * Scaling-invariant, so `diag(1e-30, 1, 1e30)` inverts. The rule and how it is decided: docs/inverse.md.
 * @returns `out`, or `null` when `a` is numerically singular
 */
export function invert<T extends NumArray>(out: T, a: ReadonlyNumArray): T | null {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  // column-major adjugate: k_cr = a⁻¹[row r][col c] · det
  const k00 = a11 * a22 - a12 * a21, k01 = a02 * a21 - a01 * a22, k02 = a01 * a12 - a02 * a11;
  const k10 = a12 * a20 - a10 * a22, k11 = a00 * a22 - a02 * a20, k12 = a02 * a10 - a00 * a12;
  const k20 = a10 * a21 - a11 * a20, k21 = a01 * a20 - a00 * a21, k22 = a00 * a11 - a01 * a10;
  const det = a00 * k00 + a10 * k01 + a20 * k02;
  if (det === 0 || !Number.isFinite(det)) return null;
  const id = 1 / det;
  const i00 = k00 * id, i01 = k01 * id, i02 = k02 * id;
  const i10 = k10 * id, i11 = k11 * id, i12 = k12 * id;
  const i20 = k20 * id, i21 = k21 * id, i22 = k22 * id;
  // Hadamard certificate first (the common case), then the power-iteration bound
  if (!hadamard3(a, 3, det)) {
    const I = INV3;
    I[0] = i00; I[1] = i01; I[2] = i02; I[3] = i10; I[4] = i11; I[5] = i12; I[6] = i20; I[7] = i21; I[8] = i22;
    if (!conditionBelow(a, 3, I, 3)) return null;
  }
  out[0] = i00; out[1] = i01; out[2] = i02;
  out[3] = i10; out[4] = i11; out[5] = i12;
  out[6] = i20; out[7] = i21; out[8] = i22;
  return out;
}

/** `out` = the upper-left 3×3 of the 4×4 `m` (its linear part). */
export function fromMat4<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  out[0] = m0; out[1] = m1; out[2] = m2;
  out[3] = m4; out[4] = m5; out[5] = m6;
  out[6] = m8; out[7] = m9; out[8] = m10;
  return out;
}

/**
 * `out` = the rotation of quaternion `q = [x, y, z, w]`; its columns are the rotated X, Y, Z axes.
 * `q` need not be unit (normalized implicitly, factor 2/|q|²); `q = 0` gives the identity.
 */
export function fromQuat<T extends NumArray>(out: T, q: ReadonlyNumArray): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const n = x * x + y * y + z * z + w * w;
  const f = n > 0 ? 2 / n : 0;
  const xx = x * x * f, yy = y * y * f, zz = z * z * f;
  const xy = x * y * f, xz = x * z * f, yz = y * z * f;
  const wx = w * x * f, wy = w * y * f, wz = w * z * f;
  out[0] = 1 - yy - zz; out[1] = xy + wz; out[2] = xz - wy;
  out[3] = xy - wz; out[4] = 1 - xx - zz; out[5] = yz + wx;
  out[6] = xz + wy; out[7] = yz - wx; out[8] = 1 - xx - yy;
  return out;
}

/** `out = diag(v[0], v[1], v[2])`: 3D scaling. (gl-matrix's `mat3.fromScaling` is the 2D homogeneous one.) */
export function fromScaling<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  out[0] = x; out[1] = 0; out[2] = 0;
  out[3] = 0; out[4] = y; out[5] = 0;
  out[6] = 0; out[7] = 0; out[8] = z;
  return out;
}

/** The start of a 12-float WGSL matrix at `offset` in an array of `length`: a RangeError unless it fits. */
function mat3x3fOffset(where: string, name: string, offset: number, length: number): number {
  if (typeof offset !== 'number' || !Number.isInteger(offset) || offset < 0) {
    throw new RangeError(`${where}: offset must be a non-negative integer, got ${String(offset)}`);
  }
  if (offset + 12 > length) {
    throw new RangeError(`${where}: ${name} holds ${length} floats, a mat3x3f at offset ${offset} needs ${offset + 12}`);
  }
  return offset;
}

/**
 * Writes the 3×3 `m` into `out` at float `offset` in WGSL's `mat3x3<f32>` layout: three columns of
 * four floats, the fourth of each (the padding) written as 0 (12 floats, 48 bytes; a uniform or
 * storage buffer's alignment is 16 bytes). Cf. the WGSL spec, "Alignment and Size"; wgpu-matrix's mat3.
 * @throws RangeError if `offset` is not a non-negative integer or `out` has fewer than `offset + 12` floats.
 * @returns `out`
 */
export function toMat3x3f<T extends NumArray>(out: T, m: ReadonlyNumArray, offset: number = 0): T {
  const o = mat3x3fOffset('mat3.toMat3x3f', 'out', offset, out.length);
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
  out[o] = m0; out[o + 1] = m1; out[o + 2] = m2; out[o + 3] = 0;
  out[o + 4] = m3; out[o + 5] = m4; out[o + 6] = m5; out[o + 7] = 0;
  out[o + 8] = m6; out[o + 9] = m7; out[o + 10] = m8; out[o + 11] = 0;
  return out;
}

/**
 * Reads the 3×3 at float `offset` of `data` in WGSL's `mat3x3<f32>` layout (three columns of four
 * floats, the padding ignored) into the column-major 3×3 `out`; the inverse of {@link toMat3x3f}.
 * @throws RangeError if `offset` is not a non-negative integer or `data` has fewer than `offset + 12` floats.
 * @returns `out`
 */
export function fromMat3x3f<T extends NumArray>(out: T, data: ReadonlyNumArray, offset: number = 0): T {
  const o = mat3x3fOffset('mat3.fromMat3x3f', 'data', offset, data.length);
  const m0 = data[o], m1 = data[o + 1], m2 = data[o + 2];
  const m3 = data[o + 4], m4 = data[o + 5], m5 = data[o + 6];
  const m6 = data[o + 8], m7 = data[o + 9], m8 = data[o + 10];
  out[0] = m0; out[1] = m1; out[2] = m2;
  out[3] = m3; out[4] = m4; out[5] = m5;
  out[6] = m6; out[7] = m7; out[8] = m8;
  return out;
}

/**
 * A column-major 3×3 matrix stored in a `Float32Array` of 9. `new Mat3()` is the identity.
 * Instance methods forward to the free functions of this module, mutate `this` and return it.
 */
export class Mat3 extends Float32Class {
  /** `Float32Array`, so `slice`, `subarray` and `map` return plain typed arrays (docs/conventions.md). */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat3()` is the identity; `new Mat3(...9 numbers)` stores exactly the 9 values in
   * column-major order (the first 3 are the first column; ±Infinity included);
   * `new Mat3(source)` copies an array-like or iterable of 9 numbers.
   * @throws TypeError naming the argument if it is NaN or not a number (or `source` is not an
   * array-like of numbers); RangeError for another count of numbers or a finite value beyond the
   * float32 range.
   */
  constructor(...values: number[]);
  /** `new Mat3(source)`: copies an array-like or iterable of 9 numbers, column-major. */
  constructor(source: ArrayLike<number> | Iterable<number>);
  constructor(...values: unknown[]) {
    super(9);
    if (!fillMatrixArguments(this, values, 9, 'Mat3')) {
      this[0] = this[4] = this[8] = 1;
    }
  }

  /**
   * A new Mat3 copied from 9 finite numbers (column-major).
   * @throws TypeError if `source` is not an array-like or iterable object, or an entry is not a
   * finite number; RangeError if it does not have 9 elements or an entry overflows float32.
   */
  static override from(source: ArrayLike<number> | Iterable<number>): Mat3 {
    return new Mat3(checkFloat32Numbers(source, 9, 'Mat3.from', 'source'));
  }

  /** `Mat3.of(...9 numbers)`: as the constructor (`RangeError` for another count). */
  static override of(...items: number[]): Mat3 {
    if (items.length !== 9) throw new RangeError(`Mat3.of: takes 9 numbers, got ${items.length}`);
    return new Mat3(items);
  }

  /**
   * The Mat3 that `toJSON()` wrote, bit for bit (±Infinity and −0 included).
   * @throws TypeError or RangeError (naming the entry) for anything else.
   */
  static fromJSON(json: unknown): Mat3 {
    return new Mat3(fromJSONNumbers(json, 9, 'Mat3.fromJSON'));
  }

  /** The 9 values, column-major, for `JSON.stringify`; `"Infinity"`, `"-Infinity"`, `"-0"` (and `"NaN"`) as strings. */
  toJSON(): (number | string)[] {
    return toJSONNumbers(this, 9);
  }


  /** A Mat3 that aliases 9 float32 values of `buffer` starting at `byteOffset` (no copy). */
  static view(buffer: ArrayBufferLike, byteOffset = 0): Mat3 {
    return Reflect.construct(Float32Array, [buffer, byteOffset, 9], Mat3) as Mat3;
  }

  /** A new Mat3 with the same values. */
  clone(): Mat3 {
    return copy(new Mat3(), this);
  }
  /** Sets `this` to the identity. */
  identity(): this {
    return identity(this);
  }
  /** Copies the 9 values of `a` into `this`. */
  copy(a: ReadonlyNumArray): this {
    return copy(this, a);
  }
  /** Per element, |this − b| ≤ epsilon · max(1, |this|, |b|) ({@link equals}). NaN equals nothing. */
  equals(b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
    return equals(this, b, epsilon);
  }
  /** Element-wise `===` ({@link exactEquals}). */
  exactEquals(b: ReadonlyNumArray): boolean {
    return exactEquals(this, b);
  }
  /** `this = this · b`. */
  multiply(b: ReadonlyNumArray): this {
    return multiply(this, this, b);
  }
  /** `this = a · this`. */
  premultiply(a: ReadonlyNumArray): this {
    return multiply(this, a, this);
  }
  /** `this = this⁻¹`, or `null` (this unchanged) when numerically singular. */
  invert(): this | null {
    return invert(this, this);
  }
  /** `this = thisᵀ`. */
  transpose(): this {
    return transpose(this, this);
  }
  /** `this = cof(this) = det · this⁻ᵀ`, defined for singular matrices ({@link cofactor}). */
  cofactor(): this {
    return cofactor(this, this);
  }
  /** The determinant, in double. */
  determinant(): number {
    return determinant(this);
  }
}
