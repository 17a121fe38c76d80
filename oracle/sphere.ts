/**
 * Sphere oracles, independent of src: the minimal enclosing sphere by brute force over support sets
 * of up to four points (double; small inputs only), and the exact entry distance of a ray into a
 * sphere (exact rationals, the square root to 200 bits).
 */
import { add, exact, mul, sub, toNumber, reduce, type Rational } from './exact.js';

type P = number[];
const d2 = (a: P, b: P) => (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2;

function circum(ps: P[]): { c: P; r2: number } | null {
  if (ps.length === 1) return { c: ps[0], r2: 0 };
  if (ps.length === 2) { const c = [0, 1, 2].map((i) => (ps[0][i] + ps[1][i]) / 2); return { c, r2: d2(c, ps[0]) }; }
  // solve for the centre in the affine hull: c = p0 + Σ λ_k (p_k − p0), |c − p_k|² equal (Gram system)
  const p0 = ps[0], U = ps.slice(1).map((p) => [0, 1, 2].map((i) => p[i] - p0[i]));
  const k = U.length;
  const G = U.map((a) => U.map((b) => 2 * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])));
  const rhs = U.map((a) => a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  // Gaussian elimination with partial pivoting
  const M = G.map((r, i) => [...r, rhs[i]]);
  for (let col = 0; col < k; col++) {
    let piv = col;
    for (let r = col + 1; r < k; r++) if (Math.abs(M[r][col]) > Math.abs(M[piv][col])) piv = r;
    if (Math.abs(M[piv][col]) < 1e-12 * (1 + Math.abs(M[0][0]))) return null;
    [M[col], M[piv]] = [M[piv], M[col]];
    for (let r = 0; r < k; r++) if (r !== col) {
      const f = M[r][col] / M[col][col];
      for (let q = col; q <= k; q++) M[r][q] -= f * M[col][q];
    }
  }
  const lam = M.map((r, i) => r[k] / r[i]);
  const c = [0, 1, 2].map((i) => p0[i] + lam.reduce((s, l, j) => s + l * U[j][i], 0));
  return { c, r2: d2(c, p0) };
}

/** Radius of the minimal enclosing sphere of packed points (n ≤ ~14), by trying every support set. */
export function minimalRadiusBrute(points: ArrayLike<number>): number {
  const ps: P[] = [];
  for (let i = 0; i + 2 < points.length; i += 3) ps.push([points[i], points[i + 1], points[i + 2]]);
  let best = Infinity;
  const n = ps.length;
  const tryS = (idx: number[]) => {
    const s = circum(idx.map((i) => ps[i]));
    if (!s || s.r2 >= best * best) return;
    const lim = s.r2 * (1 + 1e-9) + 1e-300;
    if (ps.every((p) => d2(p, s.c) <= lim)) best = Math.sqrt(s.r2);
  };
  for (let a = 0; a < n; a++) {
    tryS([a]);
    for (let b = a + 1; b < n; b++) {
      tryS([a, b]);
      for (let c = b + 1; c < n; c++) {
        tryS([a, b, c]);
        for (let d = c + 1; d < n; d++) tryS([a, b, c, d]);
      }
    }
  }
  return best;
}

function isqrt(n: bigint): bigint {
  if (n < 2n) return n;
  let x = BigInt(Math.floor(Math.sqrt(Number(n))));
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x && x * x <= n && (x + 1n) * (x + 1n) > n) return x;
    x = y;
  }
}

/** The exact entry distance of the ray o + t·d (t ≥ 0) into the closed sphere, 0 inside, Infinity on a miss. */
export function raySphereExact(o: ArrayLike<number>, d: ArrayLike<number>, c: ArrayLike<number>, r: number): number {
  const f = [0, 1, 2].map((i) => sub(exact(o[i]), exact(c[i])));
  const D = [0, 1, 2].map((i) => exact(d[i]));
  const dot = (a: Rational[], b: Rational[]) => add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
  const A = dot(D, D), B = dot(f, D), C = sub(dot(f, f), mul(exact(r), exact(r)));
  if (C.num <= 0n) return 0;
  if (B.num >= 0n) return Infinity;
  const disc = sub(mul(B, B), mul(A, C));
  if (disc.num < 0n) return Infinity;
  const K = 400n;
  const S: Rational = reduce({ num: isqrt(disc.num * disc.den * (1n << K)), den: disc.den * (1n << (K / 2n)) });
  // t = (−B − √disc) / A, the smaller root (both positive when the sphere is ahead)
  const t = reduce({ num: (sub({ num: -B.num, den: B.den }, S)).num * A.den, den: sub({ num: -B.num, den: B.den }, S).den * A.num });
  return toNumber(t);
}
