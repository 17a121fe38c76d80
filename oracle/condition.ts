/**
 * The componentwise (Bauer–Skeel) condition number ρ(|A⁻¹|·|A|) compared with a limit, exactly:
 * A⁻¹ by Gauss–Jordan in BigInt rationals, B = |A⁻¹|·|A| exact, and ρ(B) < s decided by the M-matrix
 * criterion (for B ≥ 0, ρ(B) < s exactly when every leading principal minor of s·I − B is positive;
 * Berman & Plemmons, Nonnegative Matrices in the Mathematical Sciences, ch. 6, condition (A1)).
 * Independent of src.
 */
import { type Rational, ONE, ZERO, add, cmp, div, exact, mul, neg, sign, sub } from './exact.js';

const abs = (r: Rational): Rational => (r.num < 0n ? neg(r) : r);

/** Exact inverse of an n×n matrix of doubles given as rows, or null when singular. */
export function exactInverse(rows: number[][]): Rational[][] | null {
  const n = rows.length;
  const M = rows.map((r, i) => [...r.map(exact), ...rows.map((_, j) => (i === j ? ONE : ZERO))]);
  for (let c = 0; c < n; c++) {
    let p = c;
    while (p < n && sign(M[p][c]) === 0) p++;
    if (p === n) return null;
    [M[c], M[p]] = [M[p], M[c]];
    const piv = M[c][c];
    M[c] = M[c].map((x) => div(x, piv));
    for (let r = 0; r < n; r++) {
      if (r === c || sign(M[r][c]) === 0) continue;
      const f = M[r][c];
      M[r] = M[r].map((x, k) => sub(x, mul(f, M[c][k])));
    }
  }
  return M.map((r) => r.slice(n));
}

/** Exact B = |A⁻¹|·|A| (rows), or null when A is singular. */
export function conditionMatrix(rows: number[][]): Rational[][] | null {
  const I = exactInverse(rows);
  if (!I) return null;
  const A = rows.map((r) => r.map((x) => abs(exact(x))));
  return I.map((ir) => A[0].map((_, j) => ir.reduce((s, x, k) => add(s, mul(abs(x), A[k][j])), ZERO)));
}

/** Whether ρ(B) < s for an exact non-negative B, by the leading principal minors of s·I − B. */
export function spectralRadiusBelow(B: Rational[][], s: number): boolean {
  const n = B.length;
  const M = B.map((r, i) => r.map((x, j) => (i === j ? sub(exact(s), x) : neg(x))));
  // Gaussian elimination without pivoting: the pivots are the ratios of successive leading minors
  for (let c = 0; c < n; c++) {
    if (cmp(M[c][c], ZERO) <= 0) return false;
    for (let r = c + 1; r < n; r++) {
      if (sign(M[r][c]) === 0) continue;
      const f = div(M[r][c], M[c][c]);
      for (let k = c; k < n; k++) M[r][k] = sub(M[r][k], mul(f, M[c][k]));
    }
  }
  return true;
}

/**
 * Where ρ(|A⁻¹||A|) lies relative to `limit`: 'below' when ρ < limit·(1 − band), 'above' when
 * ρ ≥ limit·(1 + band), 'near' in between (or 'singular').
 */
export function conditionVersus(rows: number[][], limit: number, band = 1e-6): 'below' | 'near' | 'above' | 'singular' {
  const B = conditionMatrix(rows);
  if (!B) return 'singular';
  if (spectralRadiusBelow(B, limit * (1 - band))) return 'below';
  if (!spectralRadiusBelow(B, limit * (1 + band))) return 'above';
  return 'near';
}
