/**
 * 4×4 matrices: column-major (`m[col * 4 + row]`), translation in `[12]`, `[13]`, `[14]`,
 * right-handed, angles in radians. Points are column vectors: `M · p`.
 *
 * Read float32, compute in double, round once on store. Every function writes its result once,
 * after reading all inputs, so `out` may alias any input.
 *
 * Local names follow `aCR`: `a12` is column 1, row 2, i.e. `a[6]`.
 *
 * @module raymath/mat4
 */
import type { NumArray, ReadonlyNumArray } from './scalar.js';
import { EPSILON } from './scalar.js';
import { checkFloat32Numbers, fillMatrixArguments } from './validate.js';
import { Float32Class, fromJSONNumbers, toJSONNumbers } from './serialize.js';
import { HADAMARD_3, HADAMARD_4, SINGULAR_CONDITION, conditionBelow, hadamard3 } from './condition.js';
import { fromMat3 as quatFromMat3 } from './quat.js';
import { eulerFromMatrix, eulerOrderError, type EulerOrder } from './euler.js';

/**
 * Where the near and far planes land in NDC depth: `'NO'` −1 and +1 (OpenGL, `perspective`,
 * `ortho`, `frustum`), `'ZO'` 0 and 1 (WebGPU/Vulkan/D3D, `perspectiveZO`, `orthoZO`, `frustumZO`),
 * `'reverseZ'` 1 and 0 (`perspectiveReverseZ`). `ray.fromNDC` and `frustum.fromMatrix` take it.
 */
export type DepthConvention = 'NO' | 'ZO' | 'reverseZ';

export type { EulerOrder };

export { SINGULAR_CONDITION };

// The inverses handed to the condition certificate (cold paths).
const INV3 = /*@__PURE__*/ new Float64Array(9);
const INV4 = /*@__PURE__*/ new Float64Array(16);

/** Below this sin(angle) between `up` and the view direction, {@link lookAt} treats them as parallel (float32 epsilon). */
const PARALLEL_SIN = 1.1920928955078125e-7;

// Scratch for the rotation factor of decompose/getRotation: 3×3, column-major, double.
const R3 = /*@__PURE__*/ new Float64Array(9);

/** A new identity matrix (a `Float32Array` of 16). */
export function create(): Float32Array {
  const out = new Float32Array(16);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

/** A new `Float32Array` copy of `a`. */
export function clone(a: ReadonlyNumArray): Float32Array {
  const out = new Float32Array(16);
  for (let i = 0; i < 16; i++) out[i] = a[i];
  return out;
}

/** A new matrix from 16 values in column-major order (`m00 m01 m02 m03` is the first column). */
export function fromValues(
  m00: number, m01: number, m02: number, m03: number,
  m10: number, m11: number, m12: number, m13: number,
  m20: number, m21: number, m22: number, m23: number,
  m30: number, m31: number, m32: number, m33: number,
): Float32Array {
  const out = new Float32Array(16);
  return set(out, m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33);
}

/** Sets `out` from 16 values in column-major order. */
export function set<T extends NumArray>(
  out: T,
  m00: number, m01: number, m02: number, m03: number,
  m10: number, m11: number, m12: number, m13: number,
  m20: number, m21: number, m22: number, m23: number,
  m30: number, m31: number, m32: number, m33: number,
): T {
  out[0] = m00; out[1] = m01; out[2] = m02; out[3] = m03;
  out[4] = m10; out[5] = m11; out[6] = m12; out[7] = m13;
  out[8] = m20; out[9] = m21; out[10] = m22; out[11] = m23;
  out[12] = m30; out[13] = m31; out[14] = m32; out[15] = m33;
  return out;
}

/** Copies `a` into `out`. */
export function copy<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  for (let i = 0; i < 16; i++) out[i] = a[i];
  return out;
}

/** Sets `out` to the identity. */
export function identity<T extends NumArray>(out: T): T {
  out[0] = 1; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = 1; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = 1; out[11] = 0;
  out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}

/**
 * Approximate equality, per element: |a − b| ≤ epsilon · max(1, |a|, |b|) (gl-matrix's rule).
 * NaN is equal to nothing.
 */
export function equals(a: ReadonlyNumArray, b: ReadonlyNumArray, epsilon: number = EPSILON): boolean {
  for (let i = 0; i < 16; i++) {
    const x = a[i], y = b[i];
    const ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
    const m = ax > ay ? (ax > 1 ? ax : 1) : ay > 1 ? ay : 1;
    const d = x - y;
    if (!((d < 0 ? -d : d) <= epsilon * m)) return false;
  }
  return true;
}

/** Exact element-wise equality (`===`; so `0 === -0` and NaN differs from itself). */
export function exactEquals(a: ReadonlyNumArray, b: ReadonlyNumArray): boolean {
  for (let i = 0; i < 16; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** `out = a · b` (apply `b` first, then `a`). General 4×4 product, each element one double dot product rounded once. */
export function multiply<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  // Column by column: column j of `out` depends only on column j of `b`, which is read before it is
  // written, so `out` may alias `b` (and `a`, already in locals).
  let b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  out[0] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[1] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[2] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[3] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[4]; b1 = b[5]; b2 = b[6]; b3 = b[7];
  out[4] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[5] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[6] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[7] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[8]; b1 = b[9]; b2 = b[10]; b3 = b[11];
  out[8] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[9] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[10] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[11] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[12]; b1 = b[13]; b2 = b[14]; b3 = b[15];
  out[12] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[13] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[14] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[15] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  return out;
}

/**
 * `out = a · b` for affine matrices. ASSUMES the last row of both is `0 0 0 1` and never reads it;
 * writes `0 0 0 1` as the last row of `out`. 36 multiplies instead of 64; on affine input it gives
 * the same values as {@link multiply}.
 */
export function multiplyAffine<T extends NumArray>(out: T, a: ReadonlyNumArray, b: ReadonlyNumArray): T {
  const a00 = a[0], a01 = a[1], a02 = a[2];
  const a10 = a[4], a11 = a[5], a12 = a[6];
  const a20 = a[8], a21 = a[9], a22 = a[10];
  const a30 = a[12], a31 = a[13], a32 = a[14];
  const b00 = b[0], b01 = b[1], b02 = b[2];
  const b10 = b[4], b11 = b[5], b12 = b[6];
  const b20 = b[8], b21 = b[9], b22 = b[10];
  const b30 = b[12], b31 = b[13], b32 = b[14];
  out[0] = b00 * a00 + b01 * a10 + b02 * a20;
  out[1] = b00 * a01 + b01 * a11 + b02 * a21;
  out[2] = b00 * a02 + b01 * a12 + b02 * a22;
  out[3] = 0;
  out[4] = b10 * a00 + b11 * a10 + b12 * a20;
  out[5] = b10 * a01 + b11 * a11 + b12 * a21;
  out[6] = b10 * a02 + b11 * a12 + b12 * a22;
  out[7] = 0;
  out[8] = b20 * a00 + b21 * a10 + b22 * a20;
  out[9] = b20 * a01 + b21 * a11 + b22 * a21;
  out[10] = b20 * a02 + b21 * a12 + b22 * a22;
  out[11] = 0;
  out[12] = b30 * a00 + b31 * a10 + b32 * a20 + a30;
  out[13] = b30 * a01 + b31 * a11 + b32 * a21 + a31;
  out[14] = b30 * a02 + b31 * a12 + b32 * a22 + a32;
  out[15] = 1;
  return out;
}

/** `out = aᵀ`. */
export function transpose<T extends NumArray>(out: T, a: ReadonlyNumArray): T {
  const a01 = a[1], a02 = a[2], a03 = a[3], a12 = a[6], a13 = a[7], a23 = a[11];
  out[0] = a[0]; out[1] = a[4]; out[2] = a[8]; out[3] = a[12];
  out[4] = a01; out[5] = a[5]; out[6] = a[9]; out[7] = a[13];
  out[8] = a02; out[9] = a12; out[10] = a[10]; out[11] = a[14];
  out[12] = a03; out[13] = a13; out[14] = a23; out[15] = a[15];
  return out;
}

// Laplace expansion by 2×2 minors of the first two and last two columns
// (Eberly, "The Laplace Expansion Theorem: Computing the Determinants and Inverses of Matrices", 2008).

/**
 * The determinant of `a`, in double (Laplace expansion by 2×2 minors). Finite for every finite input
 * in the float32 range (products of four entries stay below 1e154); doubles beyond about 1e75 can
 * overflow to ±Infinity or NaN.
 */
export function determinant(a: ReadonlyNumArray): number {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  const s0 = a00 * a11 - a01 * a10, s1 = a00 * a12 - a02 * a10, s2 = a00 * a13 - a03 * a10;
  const s3 = a01 * a12 - a02 * a11, s4 = a01 * a13 - a03 * a11, s5 = a02 * a13 - a03 * a12;
  const c0 = a20 * a31 - a21 * a30, c1 = a20 * a32 - a22 * a30, c2 = a20 * a33 - a23 * a30;
  const c3 = a21 * a32 - a22 * a31, c4 = a21 * a33 - a23 * a31, c5 = a22 * a33 - a23 * a32;
  return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
}

/**
 * `out = a⁻¹`, or `null` (with `out` untouched) when `a` is singular or numerically singular: a zero
 * or non-finite determinant, or a componentwise condition number ρ(|a⁻¹|·|a|) (Bauer–Skeel) of at
 * least {@link SINGULAR_CONDITION} = 2^24. Scaling-invariant, so `fromScaling([1e-30, 1e30, 1])`
 * inverts. An affine `a` takes {@link invertAffine}'s decision. Entries beyond the float32 range
 * become ±Infinity in a Float32Array `out`. The rule and how it is decided: docs/inverse.md.
 * @returns `out`, or `null` when `a` is numerically singular
 */
export function invert<T extends NumArray>(out: T, a: ReadonlyNumArray): T | null {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  const c0 = a20 * a31 - a21 * a30, c1 = a20 * a32 - a22 * a30, c2 = a20 * a33 - a23 * a30;
  const c3 = a21 * a32 - a22 * a31, c4 = a21 * a33 - a23 * a31, c5 = a22 * a33 - a23 * a32;
  // first row of the adjugate; the determinant is its product with the first column of `a`
  const r0 = a11 * c5 - a12 * c4 + a13 * c3;
  const r1 = a12 * c2 - a10 * c5 - a13 * c1;
  const r2 = a10 * c4 - a11 * c2 + a13 * c0;
  const r3 = a11 * c1 - a10 * c3 - a12 * c0;
  const det = a00 * r0 + a01 * r1 + a02 * r2 + a03 * r3;
  // Hadamard certificate: det² > 2^-36·Π‖col‖₂² implies ρ(|a⁻¹||a|) ≤ 64·Π‖col‖₂/|det| < 2^24.
  // When it holds (the common case) the inverse is written directly; otherwise take the careful path.
  const h = (a00 * a00 + a01 * a01 + a02 * a02 + a03 * a03) * (a10 * a10 + a11 * a11 + a12 * a12 + a13 * a13) *
    (a20 * a20 + a21 * a21 + a22 * a22 + a23 * a23) * (a30 * a30 + a31 * a31 + a32 * a32 + a33 * a33);
  if (!(det * det > HADAMARD_4 * h) || !Number.isFinite(det)) return invertGuarded(out, a);
  const id = 1 / det;
  // rows 0 and 1 of the inverse (from the 2×2 minors of a's last two columns), then rows 2 and 3
  // (from those of its first two columns): fewer values are live at a time
  out[0] = r0 * id;
  out[4] = r1 * id;
  out[8] = r2 * id;
  out[12] = r3 * id;
  out[1] = (a02 * c4 - a01 * c5 - a03 * c3) * id;
  out[5] = (a00 * c5 - a02 * c2 + a03 * c1) * id;
  out[9] = (a01 * c2 - a00 * c4 - a03 * c0) * id;
  out[13] = (a00 * c3 - a01 * c1 + a02 * c0) * id;
  const s0 = a00 * a11 - a01 * a10, s1 = a00 * a12 - a02 * a10, s2 = a00 * a13 - a03 * a10;
  const s3 = a01 * a12 - a02 * a11, s4 = a01 * a13 - a03 * a11, s5 = a02 * a13 - a03 * a12;
  out[2] = (a31 * s5 - a32 * s4 + a33 * s3) * id;
  out[3] = (a22 * s4 - a21 * s5 - a23 * s3) * id;
  out[6] = (a32 * s2 - a30 * s5 - a33 * s1) * id;
  out[7] = (a20 * s5 - a22 * s2 + a23 * s1) * id;
  out[10] = (a30 * s4 - a31 * s2 + a33 * s0) * id;
  out[11] = (a21 * s2 - a20 * s4 - a23 * s0) * id;
  out[14] = (a31 * s1 - a30 * s3 - a32 * s0) * id;
  out[15] = (a20 * s3 - a21 * s1 + a22 * s0) * id;
  return out;
}

// invert's careful path: inverse into locals, Collatz–Wielandt bound, write only if it passes.
function invertGuarded<T extends NumArray>(out: T, a: ReadonlyNumArray): T | null {
  // An affine matrix's |a⁻¹||a| is block triangular, so its ρ is that of the upper 3×3; the
  // bound below would weigh the translation column in and refuse matrices invertAffine accepts.
  if (a[3] === 0 && a[7] === 0 && a[11] === 0 && a[15] === 1) return invertAffine(out, a);
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  const s0 = a00 * a11 - a01 * a10, s1 = a00 * a12 - a02 * a10, s2 = a00 * a13 - a03 * a10;
  const s3 = a01 * a12 - a02 * a11, s4 = a01 * a13 - a03 * a11, s5 = a02 * a13 - a03 * a12;
  const c0 = a20 * a31 - a21 * a30, c1 = a20 * a32 - a22 * a30, c2 = a20 * a33 - a23 * a30;
  const c3 = a21 * a32 - a22 * a31, c4 = a21 * a33 - a23 * a31, c5 = a22 * a33 - a23 * a32;
  const det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  if (det === 0 || !Number.isFinite(det)) return null;
  const id = 1 / det;
  const i00 = (a11 * c5 - a12 * c4 + a13 * c3) * id;
  const i01 = (a02 * c4 - a01 * c5 - a03 * c3) * id;
  const i02 = (a31 * s5 - a32 * s4 + a33 * s3) * id;
  const i03 = (a22 * s4 - a21 * s5 - a23 * s3) * id;
  const i10 = (a12 * c2 - a10 * c5 - a13 * c1) * id;
  const i11 = (a00 * c5 - a02 * c2 + a03 * c1) * id;
  const i12 = (a32 * s2 - a30 * s5 - a33 * s1) * id;
  const i13 = (a20 * s5 - a22 * s2 + a23 * s1) * id;
  const i20 = (a10 * c4 - a11 * c2 + a13 * c0) * id;
  const i21 = (a01 * c2 - a00 * c4 - a03 * c0) * id;
  const i22 = (a30 * s4 - a31 * s2 + a33 * s0) * id;
  const i23 = (a21 * s2 - a20 * s4 - a23 * s0) * id;
  const i30 = (a11 * c1 - a10 * c3 - a12 * c0) * id;
  const i31 = (a00 * c3 - a01 * c1 + a02 * c0) * id;
  const i32 = (a31 * s1 - a30 * s3 - a32 * s0) * id;
  const i33 = (a20 * s3 - a21 * s1 + a22 * s0) * id;

  const I = INV4;
  I[0] = i00; I[1] = i01; I[2] = i02; I[3] = i03; I[4] = i10; I[5] = i11; I[6] = i12; I[7] = i13;
  I[8] = i20; I[9] = i21; I[10] = i22; I[11] = i23; I[12] = i30; I[13] = i31; I[14] = i32; I[15] = i33;
  if (!conditionBelow(a, 4, I, 4)) return null;

  out[0] = i00; out[1] = i01; out[2] = i02; out[3] = i03;
  out[4] = i10; out[5] = i11; out[6] = i12; out[7] = i13;
  out[8] = i20; out[9] = i21; out[10] = i22; out[11] = i23;
  out[12] = i30; out[13] = i31; out[14] = i32; out[15] = i33;
  return out;
}

/**
 * `out = a⁻¹` for an affine matrix. ASSUMES the last row is `0 0 0 1` (never read; written as
 * `0 0 0 1`): inverts the upper 3×3 `A` by cofactors and sets the translation to `−A⁻¹·t`.
 * Returns `null` (with `out` untouched) under the same rule as {@link invert}, applied to `A`
 * (for an affine matrix the componentwise condition of the 4×4 is that of its 3×3).
 * @returns `out`, or `null` when the linear part is numerically singular
 */
export function invertAffine<T extends NumArray>(out: T, a: ReadonlyNumArray): T | null {
  const a00 = a[0], a01 = a[1], a02 = a[2];
  const a10 = a[4], a11 = a[5], a12 = a[6];
  const a20 = a[8], a21 = a[9], a22 = a[10];
  const tx = a[12], ty = a[13], tz = a[14];
  // cofactors of A, as A⁻¹ = adj(A) / det (column-major adj)
  const k00 = a11 * a22 - a12 * a21, k01 = a02 * a21 - a01 * a22, k02 = a01 * a12 - a02 * a11;
  const k10 = a12 * a20 - a10 * a22, k11 = a00 * a22 - a02 * a20, k12 = a02 * a10 - a00 * a12;
  const k20 = a10 * a21 - a11 * a20, k21 = a01 * a20 - a00 * a21, k22 = a00 * a11 - a01 * a10;
  const det = a00 * k00 + a10 * k01 + a20 * k02;
  if (det === 0 || !Number.isFinite(det)) return null;
  const id = 1 / det;
  const i00 = k00 * id, i01 = k01 * id, i02 = k02 * id;
  const i10 = k10 * id, i11 = k11 * id, i12 = k12 * id;
  const i20 = k20 * id, i21 = k21 * id, i22 = k22 * id;

  // condition.hadamard3 written out, a hot path: keep in sync with src/core/condition.ts:hadamard3; checked
  // bit for bit by test/stability/mat4.test.ts "invertAffine's linear part is mat3.invert bit for bit"
  const h = (a00 * a00 + a01 * a01 + a02 * a02) * (a10 * a10 + a11 * a11 + a12 * a12) * (a20 * a20 + a21 * a21 + a22 * a22);
  if (!(det * det > HADAMARD_3 * h)) {
    const I = INV3;
    I[0] = i00; I[1] = i01; I[2] = i02; I[3] = i10; I[4] = i11; I[5] = i12; I[6] = i20; I[7] = i21; I[8] = i22;
    if (!conditionBelow(a, 4, I, 3)) return null;
  }

  out[0] = i00; out[1] = i01; out[2] = i02; out[3] = 0;
  out[4] = i10; out[5] = i11; out[6] = i12; out[7] = 0;
  out[8] = i20; out[9] = i21; out[10] = i22; out[11] = 0;
  out[12] = -(i00 * tx + i10 * ty + i20 * tz);
  out[13] = -(i01 * tx + i11 * ty + i21 * tz);
  out[14] = -(i02 * tx + i12 * ty + i22 * tz);
  out[15] = 1;
  return out;
}

/** `out = T(v)`: translation by `v` (a 3-vector). */
export function fromTranslation<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  identity(out);
  out[12] = x; out[13] = y; out[14] = z;
  return out;
}

/** `out = S(v)`: scaling by `v` (a 3-vector) along the axes. */
export function fromScaling<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  identity(out);
  out[0] = x; out[5] = y; out[10] = z;
  return out;
}

/** `out = Rx(rad)`: right-handed rotation about +X (y turns toward z). */
export function fromRotationX<T extends NumArray>(out: T, rad: number): T {
  const s = Math.sin(rad), c = Math.cos(rad);
  identity(out);
  out[5] = c; out[6] = s; out[9] = -s; out[10] = c;
  return out;
}

/** `out = Ry(rad)`: right-handed rotation about +Y (z turns toward x). */
export function fromRotationY<T extends NumArray>(out: T, rad: number): T {
  const s = Math.sin(rad), c = Math.cos(rad);
  identity(out);
  out[0] = c; out[2] = -s; out[8] = s; out[10] = c;
  return out;
}

/** `out = Rz(rad)`: right-handed rotation about +Z (x turns toward y). */
export function fromRotationZ<T extends NumArray>(out: T, rad: number): T {
  const s = Math.sin(rad), c = Math.cos(rad);
  identity(out);
  out[0] = c; out[1] = s; out[4] = -s; out[5] = c;
  return out;
}

/**
 * `out = R_a(·) · R_b(·) · R_c(·)` for `order = 'abc'`, with angles `x`, `y`, `z` (radians) about
 * X, Y, Z. The default `'zyx'` is `Rz(z) · Ry(y) · Rx(x)`: x is applied first. All six orders; the
 * rotation of `quat.fromEuler` with the same arguments (to rounding).
 * @throws RangeError for an order outside the six (three.js's `'XYZ'` is our `'xyz'`).
 */
// Keep in sync with quat.eulerQuat: the same six orders as direct matrix products, a copy kept for
// speed (the matrix of eulerQuat's quaternion is measurably slower: bench --family mat4); the test
// "mat4.fromEuler is the rotation of quat.fromEuler" checks the two agree in every order.
export function fromEuler<T extends NumArray>(out: T, x: number, y: number, z: number, order: EulerOrder = 'zyx'): T {
  // one small function per order, so that the one a call site uses can be inlined there
  switch (order) {
    case 'zyx': return fromEulerZYX(out, x, y, z);
    case 'xyz': return fromEulerXYZ(out, x, y, z);
    case 'xzy': return fromEulerXZY(out, x, y, z);
    case 'yxz': return fromEulerYXZ(out, x, y, z);
    case 'yzx': return fromEulerYZX(out, x, y, z);
    case 'zxy': return fromEulerZXY(out, x, y, z);
    default: throw eulerOrderError('mat4.fromEuler', order);
  }
}

// The product R_a·R_b·R_c of fromEuler written out per order, with the operations grouped as the
// left-multiplications R_a·(R_b·R_c) round them. Arguments of setRotation3 are column by column.
function fromEulerZYX<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const yx = sy * sx, yc = sy * cx;
  return setRotation3(out, cz * cy, sz * cy, 0 - sy, cz * yx - sz * cx, sz * yx + cz * cx, cy * sx, cz * yc + sz * sx, sz * yc - cz * sx, cy * cx);
}

function fromEulerXYZ<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const yz = sy * cz, ys = sy * sz;
  return setRotation3(out, cy * cz, cx * sz + sx * yz, sx * sz - cx * yz, 0 - cy * sz, cx * cz - sx * ys, sx * cz + cx * ys, sy, 0 - sx * cy, cx * cy);
}

function fromEulerXZY<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const zc = sz * cy, zs = sz * sy;
  return setRotation3(out, cz * cy, cx * zc + sx * sy, sx * zc - cx * sy, 0 - sz, cx * cz, sx * cz, cz * sy, cx * zs - sx * cy, sx * zs + cx * cy);
}

function fromEulerYXZ<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const xs = sx * sz, xc = sx * cz;
  return setRotation3(out, sy * xs + cy * cz, cx * sz, cy * xs - sy * cz, sy * xc - cy * sz, cx * cz, cy * xc + sy * sz, sy * cx, 0 - sx, cy * cx);
}

function fromEulerYZX<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const zc = sz * cx, zs = sz * sx;
  return setRotation3(out, cy * cz, sz, 0 - sy * cz, sy * sx - cy * zc, cz * cx, cy * sx + sy * zc, sy * cx + cy * zs, 0 - cz * sx, cy * cx - sy * zs);
}

function fromEulerZXY<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  const sx = Math.sin(x), cx = Math.cos(x), sy = Math.sin(y), cy = Math.cos(y), sz = Math.sin(z), cz = Math.cos(z);
  const xs = sx * sy, xc = sx * cy;
  return setRotation3(out, cz * cy - sz * xs, sz * cy + cz * xs, 0 - cx * sy, 0 - sz * cx, cz * cx, sx, cz * sy + sz * xc, sz * sy - cz * xc, cx * cy);
}

// Writes the rotation (columns (m00, m01, m02), (m10, m11, m12), (m20, m21, m22)) and the rest of the
// identity; `+ 0` turns the −0 of products with a zero sine into +0 and changes nothing else.
// 10 positional parameters: a record measured slower here (bench family mat4)
function setRotation3<T extends NumArray>(
  out: T, m00: number, m01: number, m02: number, m10: number, m11: number, m12: number, m20: number, m21: number, m22: number,
): T {
  out[0] = m00 + 0; out[1] = m01 + 0; out[2] = m02 + 0; out[3] = 0;
  out[4] = m10 + 0; out[5] = m11 + 0; out[6] = m12 + 0; out[7] = 0;
  out[8] = m20 + 0; out[9] = m21 + 0; out[10] = m22 + 0; out[11] = 0;
  out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}

/**
 * The angles `[x, y, z]` (radians, about X, Y, Z) with `fromEuler(m, x, y, z, order)` equal to the
 * rotation of `m`'s upper 3×3 (its columns are normalized first, so positive scale is ignored;
 * shear and reflection are not handled). The middle angle of the order is in [−π/2, π/2], the
 * others in (−π, π]. At gimbal lock the first-applied angle is 0. The one Euler extraction,
 * shared with `quat.toEuler` (see there for the threshold and the accuracy next to the lock).
 * @throws RangeError for an order outside the six.
 */
export const getEuler: <T extends NumArray>(out: T, m: ReadonlyNumArray, order?: EulerOrder) => T = eulerFromMatrix;

/**
 * `out` = rotation by `rad` radians about `axis` (right-handed), by Rodrigues' formula
 * `R = I + sin θ K + (1 − cos θ) K²`, with `1 − cos θ` computed as `2 sin²(θ/2)` so small angles keep
 * their accuracy. The axis need not be unit: it is normalized in double. A zero axis gives the identity.
 */
export function fromAxisAngle<T extends NumArray>(out: T, axis: ReadonlyNumArray, rad: number): T {
  let x = axis[0], y = axis[1], z = axis[2];
  const len = hypot3(x, y, z);
  if (!(len > 0)) return identity(out);
  x /= len; y /= len; z /= len;
  const s = Math.sin(rad), h = Math.sin(0.5 * rad), t = 2 * h * h, c = 1 - t;
  const xy = x * y * t, xz = x * z * t, yz = y * z * t;
  out[0] = x * x * t + c; out[1] = xy + z * s; out[2] = xz - y * s; out[3] = 0;
  out[4] = xy - z * s; out[5] = y * y * t + c; out[6] = yz + x * s; out[7] = 0;
  out[8] = xz + y * s; out[9] = yz - x * s; out[10] = z * z * t + c; out[11] = 0;
  out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}

/**
 * `out` = the rotation of quaternion `q = [x, y, z, w]`. `q` need not be unit: it is normalized
 * implicitly (factor 2/|q|²), so float32 drift does not turn into scale. `q = 0` gives the identity.
 */
export function fromQuat<T extends NumArray>(out: T, q: ReadonlyNumArray): T {
  return fromRotationTranslationScaleValues(out, q[0], q[1], q[2], q[3], 0, 0, 0, 1, 1, 1);
}

/**
 * `out = T(v) · R(q) · S(s)`: scale by `s`, then rotate by quaternion `q = [x, y, z, w]` (normalized
 * implicitly, `q = 0` is no rotation), then translate by `v`. The inverse of {@link decompose}.
 */
export function fromRotationTranslationScale<T extends NumArray>(out: T, q: ReadonlyNumArray, v: ReadonlyNumArray, s: ReadonlyNumArray): T {
  return fromRotationTranslationScaleValues(out, q[0], q[1], q[2], q[3], v[0], v[1], v[2], s[0], s[1], s[2]);
}

// 11 positional parameters: a record measured slower here (bench family mat4)
function fromRotationTranslationScaleValues<T extends NumArray>(
  out: T, x: number, y: number, z: number, w: number, tx: number, ty: number, tz: number, sx: number, sy: number, sz: number,
): T {
  const n = x * x + y * y + z * z + w * w;
  const f = n > 0 ? 2 / n : 0;
  const xx = x * x * f, yy = y * y * f, zz = z * z * f;
  const xy = x * y * f, xz = x * z * f, yz = y * z * f;
  const wx = w * x * f, wy = w * y * f, wz = w * z * f;
  out[0] = (1 - yy - zz) * sx; out[1] = (xy + wz) * sx; out[2] = (xz - wy) * sx; out[3] = 0;
  out[4] = (xy - wz) * sy; out[5] = (1 - xx - zz) * sy; out[6] = (yz + wx) * sy; out[7] = 0;
  out[8] = (xz + wy) * sz; out[9] = (yz - wx) * sz; out[10] = (1 - xx - yy) * sz; out[11] = 0;
  out[12] = tx; out[13] = ty; out[14] = tz; out[15] = 1;
  return out;
}

/** `out = a · T(v)`: translate in `a`'s local frame (translation applied first). */
export function translate<T extends NumArray>(out: T, a: ReadonlyNumArray, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  out[0] = a00; out[1] = a01; out[2] = a02; out[3] = a03;
  out[4] = a10; out[5] = a11; out[6] = a12; out[7] = a13;
  out[8] = a20; out[9] = a21; out[10] = a22; out[11] = a23;
  out[12] = a00 * x + a10 * y + a20 * z + a30;
  out[13] = a01 * x + a11 * y + a21 * z + a31;
  out[14] = a02 * x + a12 * y + a22 * z + a32;
  out[15] = a03 * x + a13 * y + a23 * z + a33;
  return out;
}

/** `out = a · S(v)`: scales `a`'s first three columns by `v[0]`, `v[1]`, `v[2]`. */
export function scale<T extends NumArray>(out: T, a: ReadonlyNumArray, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  out[0] = a[0] * x; out[1] = a[1] * x; out[2] = a[2] * x; out[3] = a[3] * x;
  out[4] = a[4] * y; out[5] = a[5] * y; out[6] = a[6] * y; out[7] = a[7] * y;
  out[8] = a[8] * z; out[9] = a[9] * z; out[10] = a[10] * z; out[11] = a[11] * z;
  out[12] = a[12]; out[13] = a[13]; out[14] = a[14]; out[15] = a[15];
  return out;
}

// out = a · R where R is a rotation mixing columns p and q: col_p' = c·col_p + s·col_q, col_q' = c·col_q − s·col_p
function rotateColumns<T extends NumArray>(out: T, a: ReadonlyNumArray, p: number, q: number, rad: number): T {
  const s = Math.sin(rad), c = Math.cos(rad);
  const p0 = a[p], p1 = a[p + 1], p2 = a[p + 2], p3 = a[p + 3];
  const q0 = a[q], q1 = a[q + 1], q2 = a[q + 2], q3 = a[q + 3];
  if (out !== a) copy(out, a);
  out[p] = p0 * c + q0 * s; out[p + 1] = p1 * c + q1 * s; out[p + 2] = p2 * c + q2 * s; out[p + 3] = p3 * c + q3 * s;
  out[q] = q0 * c - p0 * s; out[q + 1] = q1 * c - p1 * s; out[q + 2] = q2 * c - p2 * s; out[q + 3] = q3 * c - p3 * s;
  return out;
}

/** `out = a · Rx(rad)`. */
export function rotateX<T extends NumArray>(out: T, a: ReadonlyNumArray, rad: number): T {
  return rotateColumns(out, a, 4, 8, rad);
}

/** `out = a · Ry(rad)`. */
export function rotateY<T extends NumArray>(out: T, a: ReadonlyNumArray, rad: number): T {
  return rotateColumns(out, a, 8, 0, rad);
}

/** `out = a · Rz(rad)`. */
export function rotateZ<T extends NumArray>(out: T, a: ReadonlyNumArray, rad: number): T {
  return rotateColumns(out, a, 0, 4, rad);
}

/**
 * `out = a · R(axis, rad)` (the rotation applied first, in `a`'s local frame). `axis` is normalized;
 * a zero axis leaves `a` unchanged (copied to `out`).
 */
export function rotate<T extends NumArray>(out: T, a: ReadonlyNumArray, axis: ReadonlyNumArray, rad: number): T {
  let x = axis[0], y = axis[1], z = axis[2];
  const len = hypot3(x, y, z);
  if (!(len > 0)) return out === a ? out : copy(out, a);
  x /= len; y /= len; z /= len;
  const s = Math.sin(rad), h = Math.sin(0.5 * rad), t = 2 * h * h, c = 1 - t;
  const b00 = x * x * t + c, b01 = y * x * t + z * s, b02 = z * x * t - y * s;
  const b10 = x * y * t - z * s, b11 = y * y * t + c, b12 = z * y * t + x * s;
  const b20 = x * z * t + y * s, b21 = y * z * t - x * s, b22 = z * z * t + c;
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  out[0] = a00 * b00 + a10 * b01 + a20 * b02;
  out[1] = a01 * b00 + a11 * b01 + a21 * b02;
  out[2] = a02 * b00 + a12 * b01 + a22 * b02;
  out[3] = a03 * b00 + a13 * b01 + a23 * b02;
  out[4] = a00 * b10 + a10 * b11 + a20 * b12;
  out[5] = a01 * b10 + a11 * b11 + a21 * b12;
  out[6] = a02 * b10 + a12 * b11 + a22 * b12;
  out[7] = a03 * b10 + a13 * b11 + a23 * b12;
  out[8] = a00 * b20 + a10 * b21 + a20 * b22;
  out[9] = a01 * b20 + a11 * b21 + a21 * b22;
  out[10] = a02 * b20 + a12 * b21 + a22 * b22;
  out[11] = a03 * b20 + a13 * b21 + a23 * b22;
  if (out !== a) {
    out[12] = a[12]; out[13] = a[13]; out[14] = a[14]; out[15] = a[15];
  }
  return out;
}

/** Writes `m`'s translation `[m[12], m[13], m[14]]` to the 3-vector `out`. */
export function getTranslation<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  out[0] = m[12]; out[1] = m[13]; out[2] = m[14];
  return out;
}

/**
 * Writes the lengths of `m`'s first three columns to the 3-vector `out` (always ≥ 0, like
 * gl-matrix; {@link decompose} makes x negative for a reflection).
 */
export function getScaling<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  const sx = hypot3(m[0], m[1], m[2]), sy = hypot3(m[4], m[5], m[6]), sz = hypot3(m[8], m[9], m[10]);
  out[0] = sx; out[1] = sy; out[2] = sz;
  return out;
}

/** The rotation of `m` as a unit quaternion `[x, y, z, w]` with `w ≥ 0`: the one {@link decompose} returns. */
export function getRotation<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  rotationFactor(m, scaleSign(m));
  return quatFromMat3(out, R3);
}

/**
 * Splits an affine `m = T(t) · R(q) · S(s)` into translation `outT`, unit quaternion `outQ`
 * (`[x, y, z, w]`, `w ≥ 0`) and scale `outS` (gl-matrix's argument order); the inverse of
 * {@link fromRotationTranslationScale}. The last row is ignored. `s` = the column lengths; a
 * reflection negates `s[0]`; under shear `R` is the orthogonal polar factor of the column-normalized
 * 3×3; zero or dependent columns are completed by cross products. Never NaN for finite `m`.
 * @returns `outQ`
 */
export function decompose<Q extends NumArray, V extends NumArray, S extends NumArray>(outQ: Q, outT: V, outS: S, m: ReadonlyNumArray): Q {
  const sx = hypot3(m[0], m[1], m[2]), sy = hypot3(m[4], m[5], m[6]), sz = hypot3(m[8], m[9], m[10]);
  const sign = scaleSign(m);
  const tx = m[12], ty = m[13], tz = m[14];
  rotationFactor(m, sign);
  quatFromMat3(outQ, R3);
  outT[0] = tx; outT[1] = ty; outT[2] = tz;
  outS[0] = sign * sx; outS[1] = sy; outS[2] = sz;
  return outQ;
}

// −1 when the upper 3×3 of m has a negative determinant, else 1.
function scaleSign(m: ReadonlyNumArray): number {
  const a00 = m[0], a01 = m[1], a02 = m[2], a10 = m[4], a11 = m[5], a12 = m[6], a20 = m[8], a21 = m[9], a22 = m[10];
  const d = a00 * (a11 * a22 - a12 * a21) + a10 * (a02 * a21 - a01 * a22) + a20 * (a01 * a12 - a02 * a11);
  return d < 0 ? -1 : 1;
}

// Writes the rotation factor of m's upper 3×3 (x column multiplied by `sign`) to R3, in double.
function rotationFactor(m: ReadonlyNumArray, sign: number): void {
  const l0 = hypot3(m[0], m[1], m[2]), l1 = hypot3(m[4], m[5], m[6]), l2 = hypot3(m[8], m[9], m[10]);
  const w0 = l0 > 0 ? sign / l0 : 0, w1 = l1 > 0 ? 1 / l1 : 0, w2 = l2 > 0 ? 1 / l2 : 0;
  let x00 = m[0] * w0, x01 = m[1] * w0, x02 = m[2] * w0;
  let x10 = m[4] * w1, x11 = m[5] * w1, x12 = m[6] * w1;
  let x20 = m[8] * w2, x21 = m[9] * w2, x22 = m[10] * w2;
  let k00 = x11 * x22 - x12 * x21, k01 = x02 * x21 - x01 * x22, k02 = x01 * x12 - x02 * x11;
  let det = x00 * k00 + x10 * k01 + x20 * k02;
  if (!(det > 1e-6)) {
    R3[0] = x00; R3[1] = x01; R3[2] = x02; R3[3] = x10; R3[4] = x11; R3[5] = x12; R3[6] = x20; R3[7] = x21; R3[8] = x22;
    dependentFrame(l0, l1, l2);
    return;
  }
  // Already orthonormal to float32 precision (no shear): the polar factor is X itself to within that defect.
  const d01 = x00 * x10 + x01 * x11 + x02 * x12, d02 = x00 * x20 + x01 * x21 + x02 * x22, d12 = x10 * x20 + x11 * x21 + x12 * x22;
  if (abs(d01) + abs(d02) + abs(d12) < 2.384185791015625e-7 && abs(det - 1) < 2.384185791015625e-7) {
    R3[0] = x00; R3[1] = x01; R3[2] = x02; R3[3] = x10; R3[4] = x11; R3[5] = x12; R3[6] = x20; R3[7] = x21; R3[8] = x22;
    return;
  }
  // Polar factor by the scaled Newton iteration X ← (γX + X⁻ᵀ/γ)/2, γ = |det X|^(−1/3)
  // (Higham, "Computing the Polar Decomposition — with Applications", 1986). X⁻ᵀ = cofactor(X)/det.
  for (let it = 0; it < 40; it++) {
    const k10 = x12 * x20 - x10 * x22, k11 = x00 * x22 - x02 * x20, k12 = x02 * x10 - x00 * x12;
    const k20 = x10 * x21 - x11 * x20, k21 = x01 * x20 - x00 * x21, k22 = x00 * x11 - x01 * x10;
    const g = Math.cbrt(det), hg = 0.5 / g, hi = 0.5 * g / det;
    // cofactor(X)[col c][row r] = k_{r c} (k is the column-major adjugate)
    const y00 = hg * x00 + hi * k00, y01 = hg * x01 + hi * k10, y02 = hg * x02 + hi * k20;
    const y10 = hg * x10 + hi * k01, y11 = hg * x11 + hi * k11, y12 = hg * x12 + hi * k21;
    const y20 = hg * x20 + hi * k02, y21 = hg * x21 + hi * k12, y22 = hg * x22 + hi * k22;
    const d = abs(y00 - x00) + abs(y01 - x01) + abs(y02 - x02) + abs(y10 - x10) + abs(y11 - x11) + abs(y12 - x12) +
      abs(y20 - x20) + abs(y21 - x21) + abs(y22 - x22);
    x00 = y00; x01 = y01; x02 = y02; x10 = y10; x11 = y11; x12 = y12; x20 = y20; x21 = y21; x22 = y22;
    if (d < 1e-9) break; // quadratic convergence: the error of the new X is ~d²
    k00 = x11 * x22 - x12 * x21; k01 = x02 * x21 - x01 * x22; k02 = x01 * x12 - x02 * x11;
    det = x00 * k00 + x10 * k01 + x20 * k02;
  }
  R3[0] = x00; R3[1] = x01; R3[2] = x02; R3[3] = x10; R3[4] = x11; R3[5] = x12; R3[6] = x20; R3[7] = x21; R3[8] = x22;
}

// R3 (unit or zero columns that are dependent, lengths l0, l1, l2 before normalizing) made a rotation:
// longest column first, then the most independent remaining one, then their cross product, placed so
// the result has det +1.
function dependentFrame(l0: number, l1: number, l2: number): void {
  const p = l0 >= l1 && l0 >= l2 ? 0 : l1 >= l2 ? 1 : 2;
  if (!(l0 > 0 || l1 > 0 || l2 > 0)) {
    R3[0] = 1; R3[1] = 0; R3[2] = 0; R3[3] = 0; R3[4] = 1; R3[5] = 0; R3[6] = 0; R3[7] = 0; R3[8] = 1;
    return;
  }
  const ex = R3[p * 3], ey = R3[p * 3 + 1], ez = R3[p * 3 + 2];
  // the other two columns, in cyclic order after p
  const q1 = (p + 1) % 3, q2 = (p + 2) % 3;
  let best = -1, bx = 0, by = 0, bz = 0, bq = q1;
  for (let n = 0; n < 2; n++) {
    const q = n === 0 ? q1 : q2;
    const d = R3[q * 3] * ex + R3[q * 3 + 1] * ey + R3[q * 3 + 2] * ez;
    const ux = R3[q * 3] - d * ex, uy = R3[q * 3 + 1] - d * ey, uz = R3[q * 3 + 2] - d * ez;
    const len = hypot3(ux, uy, uz);
    if (len > best) { best = len; bx = ux; by = uy; bz = uz; bq = q; }
  }
  if (!(best > 1e-4)) {
    // no usable second column: the coordinate axis least aligned with e, made perpendicular
    const ax = abs(ex), ay = abs(ey), az = abs(ez);
    const k = ax <= ay && ax <= az ? 0 : ay <= az ? 1 : 2;
    const d = k === 0 ? ex : k === 1 ? ey : ez;
    bx = (k === 0 ? 1 : 0) - d * ex; by = (k === 1 ? 1 : 0) - d * ey; bz = (k === 2 ? 1 : 0) - d * ez;
    best = hypot3(bx, by, bz);
    bq = q1;
  }
  bx /= best; by /= best; bz /= best;
  const r = 3 - p - bq;
  // cyclic (p, bq, r): e_r = e_p × e_bq, else e_bq × e_p
  const cyc = bq === q1 ? 1 : -1;
  const cx = cyc * (ey * bz - ez * by), cy = cyc * (ez * bx - ex * bz), cz = cyc * (ex * by - ey * bx);
  R3[bq * 3] = bx; R3[bq * 3 + 1] = by; R3[bq * 3 + 2] = bz;
  R3[r * 3] = cx; R3[r * 3 + 1] = cy; R3[r * 3 + 2] = cz;
}

/**
 * View matrix of a camera at `eye` looking at `target` (right-handed: the camera looks down its −Z,
 * `up` maps toward +Y). The 3×3 rows are orthonormal for every finite input, never NaN: `up` parallel
 * to the view (sin < 2^-23) or zero is replaced by the axis least aligned with the view (ties: Y, Z,
 * X); `eye == target` looks down world −Z, then translates by −eye.
 * @returns `out`
 */
export function lookAt<T extends NumArray>(out: T, eye: ReadonlyNumArray, target: ReadonlyNumArray, up: ReadonlyNumArray): T {
  // keep in sync with src/core/mat4.ts:targetTo (its copy of these steps, for speed); checked bit for
  // bit by test/core/cameras.test.ts "is the inverse of lookAt: transposed rotation bit for bit"
  const ex = eye[0], ey = eye[1], ez = eye[2];
  let fx = target[0] - ex, fy = target[1] - ey, fz = target[2] - ez;
  let ux = up[0], uy = up[1], uz = up[2];
  const fl = hypot3(fx, fy, fz);
  if (fl > 0) {
    fx /= fl; fy /= fl; fz /= fl;
  } else {
    fx = 0; fy = 0; fz = -1;
  }
  let rx = fy * uz - fz * uy, ry = fz * ux - fx * uz, rz = fx * uy - fy * ux;
  let rl = hypot3(rx, ry, rz);
  if (!(rl > PARALLEL_SIN * hypot3(ux, uy, uz))) {
    const ax = abs(fx), ay = abs(fy), az = abs(fz);
    ux = 0; uy = 0; uz = 0;
    if (ay <= ax && ay <= az) uy = 1;
    else if (az <= ax) uz = 1;
    else ux = 1;
    rx = fy * uz - fz * uy; ry = fz * ux - fx * uz; rz = fx * uy - fy * ux;
    rl = hypot3(rx, ry, rz);
  }
  rx /= rl; ry /= rl; rz /= rl;
  const vx = ry * fz - rz * fy, vy = rz * fx - rx * fz, vz = rx * fy - ry * fx;
  out[0] = rx; out[1] = vx; out[2] = -fx; out[3] = 0;
  out[4] = ry; out[5] = vy; out[6] = -fy; out[7] = 0;
  out[8] = rz; out[9] = vz; out[10] = -fz; out[11] = 0;
  out[12] = -(rx * ex + ry * ey + rz * ez);
  out[13] = -(vx * ex + vy * ey + vz * ez);
  out[14] = fx * ex + fy * ey + fz * ez;
  out[15] = 1;
  return out;
}

/**
 * OpenGL perspective projection (right-handed eye space looking down −Z, NDC depth −1..1):
 * `z = −near` maps to −1, `z = −far` to +1. `fovy` is the vertical field of view in radians;
 * `far = Infinity` (the default) or `null` gives the infinite projection (the limit). Same matrix as
 * gl-matrix's `perspective` (`perspectiveNO`). Assumes `0 < near < far`, `0 < fovy < π`, `aspect > 0`.
 */
export function perspective<T extends NumArray>(out: T, fovy: number, aspect: number, near: number, far: number | null = Infinity): T {
  const f = 1 / Math.tan(fovy / 2);
  let a: number, b: number;
  if (far === null || far === Infinity) {
    a = -1; b = -2 * near;
  } else {
    const nf = 1 / (near - far);
    a = (far + near) * nf; b = 2 * far * near * nf;
  }
  out[0] = f / aspect; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = f; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = a; out[11] = -1;
  out[12] = 0; out[13] = 0; out[14] = b; out[15] = 0;
  return out;
}

/**
 * WebGPU/Vulkan/D3D perspective projection (right-handed eye space, NDC depth 0..1): `z = −near`
 * maps to 0, `z = −far` to 1; `far = Infinity` (the default) or `null` is the infinite limit. Same matrix as
 * gl-matrix's `perspectiveZO`. Assumes `0 < near < far`, `0 < fovy < π`, `aspect > 0`.
 */
export function perspectiveZO<T extends NumArray>(out: T, fovy: number, aspect: number, near: number, far: number | null = Infinity): T {
  const f = 1 / Math.tan(fovy / 2);
  let a: number, b: number;
  if (far === null || far === Infinity) {
    a = -1; b = -near;
  } else {
    const nf = 1 / (near - far);
    a = far * nf; b = far * near * nf;
  }
  out[0] = f / aspect; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = f; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = a; out[11] = -1;
  out[12] = 0; out[13] = 0; out[14] = b; out[15] = 0;
  return out;
}

/**
 * OpenGL orthographic projection: the box `[left, right] × [bottom, top] × [−near, −far]` (eye space,
 * looking down −Z) maps to the NDC cube `[−1, 1]³` with `z = −near` at −1. Same as gl-matrix's `ortho`.
 * Assumes `left ≠ right`, `bottom ≠ top`, `near ≠ far`.
 */
export function ortho<T extends NumArray>(out: T, left: number, right: number, bottom: number, top: number, near: number, far: number): T {
  const lr = 1 / (left - right), bt = 1 / (bottom - top), nf = 1 / (near - far);
  out[0] = -2 * lr; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = -2 * bt; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = 2 * nf; out[11] = 0;
  out[12] = (left + right) * lr; out[13] = (top + bottom) * bt; out[14] = (far + near) * nf; out[15] = 1;
  return out;
}

/** Orthographic projection with NDC depth 0..1 (`z = −near` → 0, `z = −far` → 1); otherwise as {@link ortho}. Same as gl-matrix's `orthoZO`. */
export function orthoZO<T extends NumArray>(out: T, left: number, right: number, bottom: number, top: number, near: number, far: number): T {
  const lr = 1 / (left - right), bt = 1 / (bottom - top), nf = 1 / (near - far);
  out[0] = -2 * lr; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = -2 * bt; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = nf; out[11] = 0;
  out[12] = (left + right) * lr; out[13] = (top + bottom) * bt; out[14] = near * nf; out[15] = 1;
  return out;
}

/**
 * `out = S · m · S` with `S = diag(1, 1, −1, 1)`: the same transform expressed in the coordinate
 * system of the other handedness (z negated on both sides). Its own inverse. Exact (sign flips only).
 */
export function switchHandedness<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  const m2 = m[2], m6 = m[6], m8 = m[8], m9 = m[9], m11 = m[11], m14 = m[14];
  if (out !== m) copy(out, m);
  out[2] = -m2; out[6] = -m6; out[14] = -m14;
  out[8] = -m8; out[9] = -m9; out[11] = -m11;
  return out;
}

/**
 * The normal matrix of `m` into the 3×3 `out` (column-major): the inverse transpose of `m`'s upper
 * 3×3 `A`, which maps surface normals (renormalize after). When `A` is singular or numerically
 * singular (the rule of {@link invert}), it returns `sign(det A) · cofactor(A)` instead (`sign(0) = +1`):
 * the limit of `|det A| · A⁻ᵀ`, same direction as `A⁻ᵀ` where that exists, no division, never NaN.
 * For scale (0, 1, 1) it maps the x normal to 0 and keeps y and z normals.
 */
export function normalMatrix<T extends NumArray>(out: T, m: ReadonlyNumArray): T {
  const a00 = m[0], a01 = m[1], a02 = m[2];
  const a10 = m[4], a11 = m[5], a12 = m[6];
  const a20 = m[8], a21 = m[9], a22 = m[10];
  // cofactor matrix C (column-major): C[col c][row r] = cofactor of A at (r, c)
  const c00 = a11 * a22 - a12 * a21, c01 = a12 * a20 - a10 * a22, c02 = a10 * a21 - a11 * a20;
  const c10 = a02 * a21 - a01 * a22, c11 = a00 * a22 - a02 * a20, c12 = a01 * a20 - a00 * a21;
  const c20 = a01 * a12 - a02 * a11, c21 = a02 * a10 - a00 * a12, c22 = a00 * a11 - a01 * a10;
  const det = a00 * c00 + a10 * c10 + a20 * c20;
  let f = det < 0 ? -1 : 1;
  if (det !== 0 && Number.isFinite(det)) {
    const id = 1 / det;
    if (hadamard3(m, 4, det)) {
      f = id;
    } else {
      // A⁻¹ = Cᵀ / det, column-major
      const I = INV3;
      I[0] = c00 * id; I[1] = c10 * id; I[2] = c20 * id; I[3] = c01 * id; I[4] = c11 * id; I[5] = c21 * id; I[6] = c02 * id; I[7] = c12 * id; I[8] = c22 * id;
      if (conditionBelow(m, 4, I, 3)) f = id;
    }
  }
  out[0] = c00 * f; out[1] = c01 * f; out[2] = c02 * f;
  out[3] = c10 * f; out[4] = c11 * f; out[5] = c12 * f;
  out[6] = c20 * f; out[7] = c21 * f; out[8] = c22 * f;
  return out;
}

function abs(x: number): number {
  return x < 0 ? -x : x;
}

function hypot3(x: number, y: number, z: number): number {
  return Math.sqrt(x * x + y * y + z * z);
}

// ---- Cameras: reverse-Z, off-axis frusta, object orientation ----

/**
 * Reverse-Z perspective projection for depth 0..1 (WebGPU/Vulkan/D3D; right-handed eye space looking
 * down −Z): `z = −near` maps to 1, `z = −far` to 0. `far = Infinity` (default) or `null` is the
 * infinite projection. Use with a `'greater'` depth test and a depth clear of 0.
 * Reed 2015, "Depth Precision Visualized". Assumes `0 < near < far`, `0 < fovy < π`, `aspect > 0`.
 * @param fovy vertical field of view, radians
 * @param aspect width / height
 * @returns `out`
 */
export function perspectiveReverseZ<T extends NumArray>(out: T, fovy: number, aspect: number, near: number, far: number | null = Infinity): T {
  const f = 1 / Math.tan(fovy / 2);
  let a: number, b: number;
  if (far === null || far === Infinity) {
    a = 0; b = near;
  } else {
    const rangeInv = 1 / (far - near);
    a = near * rangeInv; b = far * near * rangeInv;
  }
  out[0] = f / aspect; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = f; out[6] = 0; out[7] = 0;
  out[8] = 0; out[9] = 0; out[10] = a; out[11] = -1;
  out[12] = 0; out[13] = 0; out[14] = b; out[15] = 0;
  return out;
}

/**
 * OpenGL off-axis perspective projection (NDC depth −1..1): the near-plane window
 * `[left, right] × [bottom, top]` at `z = −near` maps to `[−1, 1]²`, `z = −near` to depth −1 and
 * `z = −far` to +1. `far = Infinity` (the default, as in {@link perspective}) or `null` gives the
 * infinite limit. Assumes `left ≠ right`, `bottom ≠ top`, `0 < near < far`.
 * @returns `out`
 */
export function frustum<T extends NumArray>(out: T, left: number, right: number, bottom: number, top: number, near: number, far: number | null = Infinity): T {
  const dx = right - left, dy = top - bottom;
  let a: number, b: number;
  if (far === null || far === Infinity) {
    a = -1; b = -2 * near;
  } else {
    const dz = near - far;
    a = (far + near) / dz; b = (2 * far * near) / dz;
  }
  out[0] = (2 * near) / dx; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = (2 * near) / dy; out[6] = 0; out[7] = 0;
  out[8] = (right + left) / dx; out[9] = (top + bottom) / dy; out[10] = a; out[11] = -1;
  out[12] = 0; out[13] = 0; out[14] = b; out[15] = 0;
  return out;
}

/**
 * Off-axis perspective projection with NDC depth 0..1 (WebGPU/Vulkan/D3D): as {@link frustum}, with
 * `z = −near` at depth 0 and `z = −far` at 1; `far = Infinity` (the default) or `null` gives the infinite limit.
 * Assumes `left ≠ right`, `bottom ≠ top`, `0 < near < far`. Peers' equivalents: docs/peers.md.
 * @returns `out`
 */
export function frustumZO<T extends NumArray>(
  out: T, left: number, right: number, bottom: number, top: number, near: number, far: number | null = Infinity,
): T {
  const dx = right - left, dy = top - bottom;
  let a: number, b: number;
  if (far === null || far === Infinity) {
    a = -1; b = -near;
  } else {
    const dz = near - far;
    a = far / dz; b = (near * far) / dz;
  }
  out[0] = (2 * near) / dx; out[1] = 0; out[2] = 0; out[3] = 0;
  out[4] = 0; out[5] = (2 * near) / dy; out[6] = 0; out[7] = 0;
  out[8] = (right + left) / dx; out[9] = (top + bottom) / dy; out[10] = a; out[11] = -1;
  out[12] = 0; out[13] = 0; out[14] = b; out[15] = 0;
  return out;
}

/**
 * Object orientation: the matrix that places an object (or a camera) at `eye` with its −Z axis
 * pointing at `target` and its +Y toward `up`; the inverse of {@link lookAt} (its rotation transposed,
 * bit for bit, translation `eye`). The same degenerate rules as `lookAt`; the columns are
 * orthonormal for every finite input, never NaN.
 * @returns `out`
 */
export function targetTo<T extends NumArray>(out: T, eye: ReadonlyNumArray, target: ReadonlyNumArray, up: ReadonlyNumArray): T {
  // keep in sync with lookAt (the same operations in the same order: test/core/cameras.test.ts
  // checks the transpose bit for bit); a copy for speed (bench family depth)
  const ex = eye[0], ey = eye[1], ez = eye[2];
  let fx = target[0] - ex, fy = target[1] - ey, fz = target[2] - ez;
  let ux = up[0], uy = up[1], uz = up[2];
  const fl = hypot3(fx, fy, fz);
  if (fl > 0) {
    fx /= fl; fy /= fl; fz /= fl;
  } else {
    fx = 0; fy = 0; fz = -1;
  }
  let rx = fy * uz - fz * uy, ry = fz * ux - fx * uz, rz = fx * uy - fy * ux;
  let rl = hypot3(rx, ry, rz);
  if (!(rl > PARALLEL_SIN * hypot3(ux, uy, uz))) {
    const ax = abs(fx), ay = abs(fy), az = abs(fz);
    ux = 0; uy = 0; uz = 0;
    if (ay <= ax && ay <= az) uy = 1;
    else if (az <= ax) uz = 1;
    else ux = 1;
    rx = fy * uz - fz * uy; ry = fz * ux - fx * uz; rz = fx * uy - fy * ux;
    rl = hypot3(rx, ry, rz);
  }
  rx /= rl; ry /= rl; rz /= rl;
  const vx = ry * fz - rz * fy, vy = rz * fx - rx * fz, vz = rx * fy - ry * fx;
  out[0] = rx; out[1] = ry; out[2] = rz; out[3] = 0;
  out[4] = vx; out[5] = vy; out[6] = vz; out[7] = 0;
  out[8] = -fx; out[9] = -fy; out[10] = -fz; out[11] = 0;
  out[12] = ex; out[13] = ey; out[14] = ez; out[15] = 1;
  return out;
}

/**
 * The model matrix `m` with its translation taken relative to the eye: `out = m` with
 * `out[12..14] = m[12..14] − eye`, in double, rounded once on store (for an affine `m`,
 * `translation(−eye) · m`). `m` and `eye` may be Float64Arrays of world coordinates.
 * Cozzi & Ring, 3D Engine Design for Virtual Globes (2011), ch. 5 (rendering relative to eye).
 * @returns `out`
 */
export function relativeToEye<T extends NumArray>(out: T, m: ReadonlyNumArray, eye: ReadonlyNumArray): T {
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7];
  const m8 = m[8], m9 = m[9], m10 = m[10], m11 = m[11], m15 = m[15];
  const tx = m[12] - eye[0], ty = m[13] - eye[1], tz = m[14] - eye[2];
  out[0] = m0; out[1] = m1; out[2] = m2; out[3] = m3;
  out[4] = m4; out[5] = m5; out[6] = m6; out[7] = m7;
  out[8] = m8; out[9] = m9; out[10] = m10; out[11] = m11;
  out[12] = tx; out[13] = ty; out[14] = tz; out[15] = m15;
  return out;
}

/**
 * A column-major 4×4 matrix stored in a `Float32Array` of 16. `new Mat4()` is the identity.
 * Instance methods forward to the free functions of this module, mutate `this` and return it.
 */
export class Mat4 extends Float32Class {
  /** `Float32Array`, so `slice`, `subarray` and `map` return plain typed arrays (docs/conventions.md). */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat4()` is the identity; `new Mat4(...16 numbers)` stores exactly the 16 values in
   * column-major order (the first 4 are the first column; ±Infinity included);
   * `new Mat4(source)` copies an array-like or iterable of 16 numbers.
   * @throws TypeError naming the argument if it is NaN or not a number (or `source` is not an
   * array-like of numbers); RangeError for another count of numbers or a finite value beyond the
   * float32 range.
   */
  constructor(...values: number[]);
  /** `new Mat4(source)`: copies an array-like or iterable of 16 numbers, column-major. */
  constructor(source: ArrayLike<number> | Iterable<number>);
  constructor(...values: unknown[]) {
    super(16);
    if (!fillMatrixArguments(this, values, 16, 'Mat4')) {
      this[0] = this[5] = this[10] = this[15] = 1;
    }
  }

  /**
   * A new Mat4 copied from 16 finite numbers (column-major).
   * @throws TypeError if `source` is not an array-like or iterable object, or an entry is not a
   * finite number; RangeError if it does not have 16 elements or an entry overflows float32.
   */
  static override from(source: ArrayLike<number> | Iterable<number>): Mat4 {
    return new Mat4(checkFloat32Numbers(source, 16, 'Mat4.from', 'source'));
  }

  /** `Mat4.of(...16 numbers)`: as the constructor (`RangeError` for another count). */
  static override of(...items: number[]): Mat4 {
    if (items.length !== 16) throw new RangeError(`Mat4.of: takes 16 numbers, got ${items.length}`);
    return new Mat4(items);
  }

  /**
   * The Mat4 that `toJSON()` wrote, bit for bit (±Infinity and −0 included).
   * @throws TypeError or RangeError (naming the entry) for anything else.
   */
  static fromJSON(json: unknown): Mat4 {
    return new Mat4(fromJSONNumbers(json, 16, 'Mat4.fromJSON'));
  }

  /** The 16 values, column-major, for `JSON.stringify`; `"Infinity"`, `"-Infinity"`, `"-0"` (and `"NaN"`) as strings. */
  toJSON(): (number | string)[] {
    return toJSONNumbers(this, 16);
  }


  /** A Mat4 that aliases 16 float32 values of `buffer` starting at `byteOffset` (no copy). */
  static view(buffer: ArrayBufferLike, byteOffset = 0): Mat4 {
    return Reflect.construct(Float32Array, [buffer, byteOffset, 16], Mat4) as Mat4;
  }

  /** A new Mat4 with the same values. */
  clone(): Mat4 {
    return copy(new Mat4(), this);
  }
  /** Sets `this` to the identity. */
  identity(): this {
    return identity(this);
  }
  /** Copies the 16 values of `a` into `this`. */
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
  /** `this = this · b`, both affine. */
  multiplyAffine(b: ReadonlyNumArray): this {
    return multiplyAffine(this, this, b);
  }
  /** `this = this⁻¹`, or `null` (this unchanged) when numerically singular. */
  invert(): this | null {
    return invert(this, this);
  }
  /** `this = this⁻¹` for an affine matrix, or `null` (this unchanged). */
  invertAffine(): this | null {
    return invertAffine(this, this);
  }
  /** `this = thisᵀ`. */
  transpose(): this {
    return transpose(this, this);
  }
  /** The determinant, in double ({@link determinant}). */
  determinant(): number {
    return determinant(this);
  }
  /** `this = this · T(v)`: translation applied first, in the local frame. */
  translate(v: ReadonlyNumArray): this {
    return translate(this, this, v);
  }
  /** `this = this · S(v)`: scales the first three columns by `v`. */
  scale(v: ReadonlyNumArray): this {
    return scale(this, this, v);
  }
  /** `this = this · R(axis, rad)`; `axis` is normalized, a zero axis leaves `this` unchanged. */
  rotate(axis: ReadonlyNumArray, rad: number): this {
    return rotate(this, this, axis, rad);
  }
  /** `this = this · Rx(rad)`. */
  rotateX(rad: number): this {
    return rotateX(this, this, rad);
  }
  /** `this = this · Ry(rad)`. */
  rotateY(rad: number): this {
    return rotateY(this, this, rad);
  }
  /** `this = this · Rz(rad)`. */
  rotateZ(rad: number): this {
    return rotateZ(this, this, rad);
  }
  /** `this = S · this · S`, `S = diag(1, 1, −1, 1)`: the other handedness ({@link switchHandedness}). */
  switchHandedness(): this {
    return switchHandedness(this, this);
  }
}
