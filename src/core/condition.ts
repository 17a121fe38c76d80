/**
 * The condition certificate of `mat3.invert`, `mat4.invert`, `mat4.invertAffine` and
 * `mat4.normalMatrix`: when a stored inverse is trusted (docs/inverse.md).
 */

/**
 * The componentwise condition bound at which `mat3.invert`/`mat4.invert` return null:
 * 2^24 = 1 / (float32 unit roundoff).
 */
export const SINGULAR_CONDITION = 16777216;

/** The 4×4 Hadamard certificate: `det² / Π‖column‖₂² > 2^-36` proves ρ(|a⁻¹||a|) < 2^24 (docs/inverse.md). */
export const HADAMARD_4 = 2 ** -36;
/** The 3×3 Hadamard certificate: `det² / Π‖column‖₂² > 2^-40` proves ρ(|a⁻¹||a|) < 2^24 (docs/inverse.md). */
export const HADAMARD_3 = 2 ** -40;

/**
 * The 3×3 Hadamard certificate (the hot path of the inversions) of the columns of `a` (entry (row r,
 * column c) at `a[c * stride + r]`), with `det` its determinant: true when `det² > 2^-40 · Π‖column‖₂²`,
 * which proves ρ(|a⁻¹||a|) ≤ 16·Π‖column‖₂/|det| < 2^24. False says nothing: ask {@link conditionBelow}.
 * keep in sync with src/core/mat4.ts:invertAffine, which writes it out (measured faster there);
 * checked bit for bit by test/stability/mat4.test.ts "invertAffine's linear part is mat3.invert bit for bit".
 */
export function hadamard3(a: ArrayLike<number>, stride: number, det: number): boolean {
  const a00 = a[0], a01 = a[1], a02 = a[2];
  const a10 = a[stride], a11 = a[stride + 1], a12 = a[stride + 2];
  const a20 = a[2 * stride], a21 = a[2 * stride + 1], a22 = a[2 * stride + 2];
  const h = (a00 * a00 + a01 * a01 + a02 * a02) * (a10 * a10 + a11 * a11 + a12 * a12) * (a20 * a20 + a21 * a21 + a22 * a22);
  return det * det > HADAMARD_3 * h;
}

/** Most power-iteration steps {@link conditionBelow} takes before it decides by the bounds' geometric mean. */
const CONDITION_STEPS = 64;
const CONDITION_V = /*@__PURE__*/ new Float64Array(4);
const CONDITION_W = /*@__PURE__*/ new Float64Array(4);
const CONDITION_X = /*@__PURE__*/ new Float64Array(4);

/**
 * Whether ρ(|inv|·|a|) < {@link SINGULAR_CONDITION}, for an `n`×`n` matrix `a` (n = 3 or 4; entry
 * (row r, column c) at `a[c * stride + r]`) and its inverse `inv` (column-major, `inv[c * n + r]`).
 * The cold path of the inversions, after the Hadamard certificate failed: Collatz–Wielandt bounds
 * along a power iteration on |inv|·|a|. Never accepts ρ ≥ 2^24; may refuse ρ just below it.
 * Horn & Johnson, Matrix Analysis, §8.1 (docs/inverse.md).
 */
export function conditionBelow(a: ArrayLike<number>, stride: number, inv: ArrayLike<number>, n: number): boolean {
  const L = SINGULAR_CONDITION;
  const x = CONDITION_X, v = CONDITION_V, w = CONDITION_W;
  for (let c = 0; c < n; c++) {
    let s = 0;
    for (let r = 0; r < n; r++) s += Math.abs(a[c * stride + r]);
    if (!(s > 0) || s === Infinity) return false;
    x[c] = 1 / s;
    v[c] = x[c];
  }
  // scale = Π (normalizations so far) / L^(k−1): B^k x = scale · L^(k−1) · w
  let scale = 1, lower = 0, upper = Infinity;
  for (let k = 1; k <= CONDITION_STEPS; k++) {
    // w = |inv| · (|a| · v), through the scratch w twice
    let ymax = 0;
    for (let r = 0; r < n; r++) {
      let y = 0;
      for (let c = 0; c < n; c++) y += Math.abs(a[c * stride + r]) * v[c];
      w[r] = y;
    }
    for (let r = 0; r < n; r++) CONDITION_Y[r] = w[r];
    ymax = 0;
    for (let r = 0; r < n; r++) {
      let z = 0;
      for (let c = 0; c < n; c++) z += Math.abs(inv[c * n + r]) * CONDITION_Y[c];
      w[r] = z;
      if (z > ymax) ymax = z;
    }
    if (!(ymax > 0)) return ymax === 0;
    if (!Number.isFinite(ymax)) return false;
    // one-step bounds from v (upper only when v > 0 everywhere)
    let lo = Infinity, hi = 0, positive = true, pmax = 0;
    for (let j = 0; j < n; j++) {
      if (v[j] > 0) {
        const q = w[j] / v[j];
        if (q < lo) lo = q;
        if (q > hi) hi = q;
      } else positive = false;
      const p = w[j] / x[j];
      if (p > pmax) pmax = p;
    }
    if (lo > lower) lower = lo;
    if (positive && hi < upper) upper = hi;
    // ρ ≤ (scale · L^(k−1) · pmax)^(1/k): below L when scale · pmax < L
    if (scale * pmax < L) return true;
    if (upper < L) return true;
    if (lower >= L) return false;
    for (let j = 0; j < n; j++) v[j] = w[j] / ymax;
    scale *= ymax / L;
  }
  return Math.sqrt(lower * upper) < L;
}
const CONDITION_Y = /*@__PURE__*/ new Float64Array(4);
