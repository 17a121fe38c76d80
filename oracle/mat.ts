/**
 * Float64 matrix oracles written from the formulas (row/column products, Gauss–Jordan with partial
 * pivoting, LU determinant), on matrices as arrays of rows. Independent of src.
 * Column-major arrays (the library's storage) convert with rowsOf / colMajorOf.
 */
import { det as exactDetRows, toNumber } from './exact.js';
import type { Rng } from './rng.js';

export type Rows = number[][];

/** Rows of an n×n matrix stored column-major (`m[c * n + r]`). */
export function rowsOf(m: ArrayLike<number>, n: number): Rows {
  const R: Rows = [];
  for (let r = 0; r < n; r++) {
    const row: number[] = [];
    for (let c = 0; c < n; c++) row.push(m[c * n + r]);
    R.push(row);
  }
  return R;
}

/** Column-major array of a matrix given as rows. */
export function colMajorOf(R: Rows): number[] {
  const n = R.length;
  const out: number[] = new Array(n * n);
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) out[c * n + r] = R[r][c];
  return out;
}

export function identityRows(n: number): Rows {
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)));
}

/** (A·B)[i][j] = Σ_k A[i][k]·B[k][j], summed in double. */
export function mul(A: Rows, B: Rows): Rows {
  const n = A.length, m = B[0].length, p = B.length;
  const C: Rows = [];
  for (let i = 0; i < n; i++) {
    const row: number[] = [];
    for (let j = 0; j < m; j++) {
      let s = 0;
      for (let k = 0; k < p; k++) s += A[i][k] * B[k][j];
      row.push(s);
    }
    C.push(row);
  }
  return C;
}

export function transposeRows(A: Rows): Rows {
  return A[0].map((_, j) => A.map((row) => row[j]));
}

/** A·v for a column vector v. */
export function mulVec(A: Rows, v: ArrayLike<number>): number[] {
  return A.map((row) => row.reduce((s, a, k) => s + a * v[k], 0));
}

/** Gauss–Jordan inverse with partial pivoting in double; null if a pivot is exactly 0. */
export function inverse(A: Rows): Rows | null {
  const n = A.length;
  const M = A.map((row, i) => [...row, ...Array.from({ length: n }, (_, j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    if (M[p][c] === 0) return null;
    [M[c], M[p]] = [M[p], M[c]];
    const piv = M[c][c];
    for (let j = 0; j < 2 * n; j++) M[c][j] /= piv;
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = M[r][c];
      if (f !== 0) for (let j = 0; j < 2 * n; j++) M[r][j] -= f * M[c][j];
    }
  }
  return M.map((row) => row.slice(n));
}

/** Determinant by LU with partial pivoting, in double. */
export function detLU(A: Rows): number {
  const n = A.length;
  const M = A.map((r) => r.slice());
  let d = 1;
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    if (M[p][c] === 0) return 0;
    if (p !== c) {
      [M[c], M[p]] = [M[p], M[c]];
      d = -d;
    }
    d *= M[c][c];
    for (let r = c + 1; r < n; r++) {
      const f = M[r][c] / M[c][c];
      for (let j = c; j < n; j++) M[r][j] -= f * M[c][j];
    }
  }
  return d;
}

/** The exact determinant (BigInt rationals), rounded to double. */
export function exactDet(A: Rows): number {
  return toNumber(exactDetRows(A));
}

/** Max-abs-row-sum norm. */
export function normInf(A: Rows): number {
  return Math.max(...A.map((r) => r.reduce((s, x) => s + Math.abs(x), 0)));
}

/** Frobenius norm. */
export function normF(A: Rows): number {
  return Math.sqrt(A.reduce((s, r) => s + r.reduce((t, x) => t + x * x, 0), 0));
}

/** ∞-norm condition number κ∞ = ‖A‖∞·‖A⁻¹‖∞ (Infinity if singular). */
export function condInf(A: Rows): number {
  const I = inverse(A);
  return I ? normInf(A) * normInf(I) : Infinity;
}

/** Componentwise (Bauer–Skeel) condition number ρ(|A⁻¹|·|A|), by power iteration. */
export function componentwiseCond(A: Rows): number {
  const I = inverse(A);
  if (!I) return Infinity;
  const B = mul(I.map((r) => r.map(Math.abs)), A.map((r) => r.map(Math.abs)));
  let v = B.map(() => 1);
  let rho = 0;
  for (let it = 0; it < 200; it++) {
    const w = mulVec(B, v);
    const m = Math.max(...w);
    rho = m / Math.max(...v);
    v = w.map((x) => x / m);
  }
  return rho;
}

/** ‖A − B‖ max-abs. */
export function maxAbsDiff(A: Rows, B: Rows): number {
  let m = 0;
  for (let i = 0; i < A.length; i++) for (let j = 0; j < A[i].length; j++) m = Math.max(m, Math.abs(A[i][j] - B[i][j]));
  return m;
}

/** A random n×n orthogonal matrix: Gram–Schmidt (twice) on Gaussian columns. */
export function randomOrthogonal(rng: Rng, n: number): Rows {
  const cols: number[][] = [];
  while (cols.length < n) {
    let v = Array.from({ length: n }, () => rng.normal());
    for (let pass = 0; pass < 2; pass++) {
      for (const c of cols) {
        const d = c.reduce((s, x, i) => s + x * v[i], 0);
        v = v.map((x, i) => x - d * c[i]);
      }
    }
    const l = Math.hypot(...v);
    if (l > 1e-3) cols.push(v.map((x) => x / l));
  }
  return transposeRows(cols);
}

/** U · diag(s) · Vᵀ. */
export function fromSVD(U: Rows, s: number[], V: Rows): Rows {
  const US = U.map((row) => row.map((x, j) => x * s[j]));
  return mul(US, transposeRows(V));
}

// ---- transforms, from the chapter's formulas (right-handed, radians) ----

export function rotX(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[1, 0, 0], [0, c, -s], [0, s, c]];
}
export function rotY(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
}
export function rotZ(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

/** The product of axis rotations named by `order` left to right ('zyx' = Rz·Ry·Rx). */
export function eulerRows(order: string, x: number, y: number, z: number): Rows {
  const R: Record<string, Rows> = { x: rotX(x), y: rotY(y), z: rotZ(z) };
  return mul(mul(R[order[0]], R[order[1]]), R[order[2]]);
}

/** Rodrigues: R = I + sin θ K + (1 − cos θ) K², K the cross-product matrix of the unit axis. */
export function axisAngleRows(axis: ArrayLike<number>, t: number): Rows {
  const l = Math.hypot(axis[0], axis[1], axis[2]);
  const [x, y, z] = [axis[0] / l, axis[1] / l, axis[2] / l];
  const K = [[0, -z, y], [z, 0, -x], [-y, x, 0]];
  const K2 = mul(K, K);
  const I = identityRows(3);
  return I.map((row, i) => row.map((v, j) => v + Math.sin(t) * K[i][j] + (1 - Math.cos(t)) * K2[i][j]));
}

/** Rotation matrix of a quaternion [x, y, z, w] (normalized first). */
export function quatRows(q: ArrayLike<number>): Rows {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  const [x, y, z, w] = [q[0] / l, q[1] / l, q[2] / l, q[3] / l];
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** 4×4 rows of an affine transform with 3×3 linear part L and translation t. */
export function affineRows(L: Rows, t: ArrayLike<number> = [0, 0, 0]): Rows {
  return [[...L[0], t[0]], [...L[1], t[1]], [...L[2], t[2]], [0, 0, 0, 1]];
}

/** Upper-left 3×3. */
export function linearPart(A: Rows): Rows {
  return A.slice(0, 3).map((r) => r.slice(0, 3));
}

/** Orthogonal polar factor of a 3×3 by the unscaled Newton iteration X ← (X + X⁻ᵀ)/2. */
export function polarRotation(A: Rows): Rows {
  let X = A.map((r) => r.slice());
  for (let it = 0; it < 100; it++) {
    const Xi = inverse(X);
    if (!Xi) return X;
    const XiT = transposeRows(Xi);
    const Y = X.map((r, i) => r.map((v, j) => 0.5 * (v + XiT[i][j])));
    const d = maxAbsDiff(X, Y);
    X = Y;
    if (d < 1e-15) break;
  }
  return X;
}

/** Orthonormality error of a 3×3: max |RᵀR − I|. */
export function orthoError(R: Rows): number {
  return maxAbsDiff(mul(transposeRows(R), R), identityRows(R.length));
}

/** Rotation angle (radians, in [0, π]) between two unit quaternions [x, y, z, w], q ≡ −q. */
export function quatAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  // half-chord form: θ = 4·asin(min(|a − b|, |a + b|) / 2) / 2
  let dm = 0, dp = 0;
  for (let i = 0; i < 4; i++) {
    dm += (a[i] - b[i]) ** 2;
    dp += (a[i] + b[i]) ** 2;
  }
  const chord = Math.sqrt(Math.min(dm, dp));
  return 4 * Math.asin(Math.min(1, chord / 2));
}

/** The chapter's look-at: rows r, u', −f with translations −r·E, −u'·E, f·E. */
export function lookAtRows(eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>): Rows {
  const F = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
  const fl = Math.hypot(F[0], F[1], F[2]);
  const f = F.map((x) => x / fl);
  const R = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]];
  const rl = Math.hypot(R[0], R[1], R[2]);
  const r = R.map((x) => x / rl);
  const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
  const dot = (a: number[], b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return [
    [r[0], r[1], r[2], -dot(r, eye)],
    [u[0], u[1], u[2], -dot(u, eye)],
    [-f[0], -f[1], -f[2], dot(f, eye)],
    [0, 0, 0, 1],
  ];
}
