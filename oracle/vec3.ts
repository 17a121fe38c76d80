/**
 * Float64 and exact references for vec3, written from the formulas. Independent of src.
 * Inputs are float32 values (or any doubles); "exact" functions use BigInt rationals and round
 * once to double at the end.
 */
import { add, cross3, div, dot3, exact, mul, sub, toNumber, type Rational } from './exact.js';
import { Rng } from './rng.js';

/** a · b, exact then rounded to double. */
export function dotExact(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return toNumber(dot3(a, b));
}

/** a × b, each component exact then rounded to double. */
export function crossExact(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  return cross3(a, b).map(toNumber);
}

/** |a|: √ of the exact |a|² (two double roundings, ≤ 1 double ulp). */
export function lengthOracle(a: ArrayLike<number>): number {
  return Math.sqrt(toNumber(dot3(a, a)));
}

/** a / |a| in double from the exact |a|²; the zero vector gives zeros. */
export function normalizeOracle(a: ArrayLike<number>): number[] {
  const l = lengthOracle(a);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}

/** Exact rows of a column-major 4×4 applied to (x, y, z, w). */
function rowsExact(m: ArrayLike<number>, v: ArrayLike<number>, w: number): Rational[] {
  const X = exact(v[0]), Y = exact(v[1]), Z = exact(v[2]), W = exact(w);
  const out: Rational[] = [];
  for (let r = 0; r < 4; r++) {
    let s = mul(exact(m[r]), X);
    s = add(s, mul(exact(m[4 + r]), Y));
    s = add(s, mul(exact(m[8 + r]), Z));
    s = add(s, mul(exact(m[12 + r]), W));
    out.push(s);
  }
  return out;
}

/** M·(p, 1) divided by w, exact then rounded to double; null when w = 0 exactly. */
export function transformPointExact(p: ArrayLike<number>, m: ArrayLike<number>): number[] | null {
  const r = rowsExact(m, p, 1);
  if (r[3].num === 0n) return null;
  return [toNumber(div(r[0], r[3])), toNumber(div(r[1], r[3])), toNumber(div(r[2], r[3]))];
}

/** The first three rows of M·(p, 1), undivided, exact then rounded to double. */
export function homogeneousExact(p: ArrayLike<number>, m: ArrayLike<number>): number[] {
  const r = rowsExact(m, p, 1);
  return [toNumber(r[0]), toNumber(r[1]), toNumber(r[2]), toNumber(r[3])];
}

/** Upper 3×3 of M times v (w = 0), exact then rounded to double. */
export function transformVectorExact(v: ArrayLike<number>, m: ArrayLike<number>): number[] {
  const r = rowsExact(m, v, 0);
  return [toNumber(r[0]), toNumber(r[1]), toNumber(r[2])];
}

/**
 * (M⁻¹)ᵀ of the upper 3×3 of a column-major 4×4, by Gauss–Jordan elimination with partial
 * pivoting in double (not by cofactors). Rows-of-rows result; null if a pivot is exactly 0.
 */
export function inverseTranspose3(m: ArrayLike<number>): number[][] | null {
  // A[r][c] = M(r, c) = m[4c + r]; augment with I
  const A = [0, 1, 2].map((r) => [m[r], m[4 + r], m[8 + r], r === 0 ? 1 : 0, r === 1 ? 1 : 0, r === 2 ? 1 : 0]);
  for (let c = 0; c < 3; c++) {
    let p = c;
    for (let r = c + 1; r < 3; r++) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    if (A[p][c] === 0) return null;
    [A[c], A[p]] = [A[p], A[c]];
    const d = A[c][c];
    for (let k = 0; k < 6; k++) A[c][k] /= d;
    for (let r = 0; r < 3; r++) {
      if (r === c) continue;
      const f = A[r][c];
      for (let k = 0; k < 6; k++) A[r][k] -= f * A[c][k];
    }
  }
  // inverse is A[r][3 + c]; transpose it
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => A[c][3 + r]));
}

/** normalize((M⁻¹)ᵀ n) in double, for invertible M; null if singular. */
export function transformNormalOracle(n: ArrayLike<number>, m: ArrayLike<number>): number[] | null {
  const T = inverseTranspose3(m);
  if (!T) return null;
  const v = [0, 1, 2].map((r) => T[r][0] * n[0] + T[r][1] * n[1] + T[r][2] * n[2]);
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 0 ? v.map((x) => x / l) : [0, 0, 0];
}

/** Angle between a and b from the exact cross and dot products: atan2(|a×b|, a·b). */
export function angleExact(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const c = crossExact(a, b);
  return Math.atan2(Math.hypot(c[0], c[1], c[2]), dotExact(a, b));
}

/** Kahan's angle formula 2·atan2(|â − b̂|, |â + b̂|) in double, a second, independent reference. */
export function angleKahan(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const la = Math.hypot(a[0], a[1], a[2]), lb = Math.hypot(b[0], b[1], b[2]);
  if (la === 0 || lb === 0) return 0;
  const d = [0, 1, 2].map((i) => a[i] / la - b[i] / lb);
  const s = [0, 1, 2].map((i) => a[i] / la + b[i] / lb);
  return 2 * Math.atan2(Math.hypot(d[0], d[1], d[2]), Math.hypot(s[0], s[1], s[2]));
}

/** q v q* with Hamilton products in double (q = [x, y, z, w]); the rotation of v for unit q. */
export function rotateByQuatOracle(v: ArrayLike<number>, q: ArrayLike<number>): number[] {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  // p = q · (v, 0)
  const pw = -x * v[0] - y * v[1] - z * v[2];
  const px = w * v[0] + y * v[2] - z * v[1];
  const py = w * v[1] + z * v[0] - x * v[2];
  const pz = w * v[2] + x * v[1] - y * v[0];
  // p · q* with q* = (−x, −y, −z, w)
  return [
    px * w - pw * x - py * z + pz * y,
    py * w - pw * y - pz * x + px * z,
    pz * w - pw * z - px * y + py * x,
  ];
}

/**
 * The formula v + 2w(q⃗ × v) + 2 q⃗ × (q⃗ × v) evaluated exactly for the given q (unit or not), each
 * component rounded once to double: the reference for the rounding error of an implementation of it.
 */
export function transformQuatExact(v: ArrayLike<number>, q: ArrayLike<number>): number[] {
  const Q = [exact(q[0]), exact(q[1]), exact(q[2])];
  const W = exact(q[3]);
  const V = [exact(v[0]), exact(v[1]), exact(v[2])];
  const crossR = (a: Rational[], b: Rational[]) => [
    sub(mul(a[1], b[2]), mul(a[2], b[1])),
    sub(mul(a[2], b[0]), mul(a[0], b[2])),
    sub(mul(a[0], b[1]), mul(a[1], b[0])),
  ];
  const u = crossR(Q, V);
  const uu = crossR(Q, u);
  const two = exact(2);
  return [0, 1, 2].map((i) => toNumber(add(V[i], mul(two, add(mul(W, u[i]), uu[i])))));
}

/** normalize((b − a) × (c − a)) with exact edges and cross product, normalized in double. */
export function triangleNormalExact(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number[] {
  const A = [0, 1, 2].map((i) => exact(a[i]));
  const u = [0, 1, 2].map((i) => sub(exact(b[i]), A[i]));
  const v = [0, 1, 2].map((i) => sub(exact(c[i]), A[i]));
  const n = [
    toNumber(sub(mul(u[1], v[2]), mul(u[2], v[1]))),
    toNumber(sub(mul(u[2], v[0]), mul(u[0], v[2]))),
    toNumber(sub(mul(u[0], v[1]), mul(u[1], v[0]))),
  ];
  const l = Math.hypot(n[0], n[1], n[2]);
  return l > 0 ? n.map((x) => x / l) : [0, 0, 0];
}

/** Angle in radians between two directions, accurate at small angles (Kahan's form). */
export function directionError(got: ArrayLike<number>, want: ArrayLike<number>): number {
  return angleKahan(got, want);
}

/**
 * Frisvad 2012, "Building an Orthonormal Basis from a 3D Unit Vector Without Normalization"
 * (JGT 16(3)), in double: the comparison method that fails near n = −z when n is float32.
 */
export function frisvadBasis(n: ArrayLike<number>): [number[], number[]] {
  const [x, y, z] = [n[0], n[1], n[2]];
  if (z < -0.9999999) return [[0, -1, 0], [-1, 0, 0]];
  const a = 1 / (1 + z);
  const b = -x * y * a;
  return [[1 - x * x * a, b, -x], [b, 1 - y * y * a, -y]];
}

/**
 * Deviation of (n, b, c) from a right-handed orthonormal basis, in double on the given (e.g.
 * float32-stored) values: the largest of |n·b|, |n·c|, |b·c|, ||b| − 1|, ||c| − 1| and
 * max |n × b − c| (handedness: c must be n × b).
 */
export function orthonormalityError(n: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number {
  const d = (p: ArrayLike<number>, q: ArrayLike<number>) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const nb = [n[1] * b[2] - n[2] * b[1], n[2] * b[0] - n[0] * b[2], n[0] * b[1] - n[1] * b[0]];
  const errs = [
    Math.abs(d(n, b)),
    Math.abs(d(n, c)),
    Math.abs(d(b, c)),
    Math.abs(Math.sqrt(d(b, b)) - 1),
    Math.abs(Math.sqrt(d(c, c)) - 1),
    Math.abs(nb[0] - c[0]),
    Math.abs(nb[1] - c[1]),
    Math.abs(nb[2] - c[2]),
  ];
  let worst = 0;
  for (const e of errs) worst = Number.isNaN(e) ? Infinity : Math.max(worst, e);
  return worst;
}

// ---- inputs shared by the vec3 suites ----


const F32_MAX = 3.4028234663852886e38;

/** Next float32 above x (towards +Infinity). */
export function nextF32Up(x: number): number {
  const f = new Float32Array([x]);
  const u = new Int32Array(f.buffer);
  if (x === 0) u[0] = 1;
  else if (x > 0) u[0]++;
  else u[0]--;
  return f[0];
}

/** Vectors that break naive code: axes, signed zeros, tiny, huge, denormal, mixed scales. */
export function structuredVectors(): Float32Array[] {
  const v: number[][] = [
    [0, 0, 0], [-0, -0, -0],
    [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1],
    [1, 1, 1], [-1, 2, -3], [3, 4, 0], [0.1, 0.2, 0.3],
    [1e-30, 1e-30, 1e-30], [1e-30, -2e-30, 3e-30], [1e30, 1e30, 1e30], [1e30, -2e30, 3e30],
    [1e-40, 0, 0], [1e-40, -1e-40, 1e-40], [1e-45, 0, 0], [3e38, 0, 0], [3e38, 3e38, 3e38], [-3e38, 1e38, 2e38],
    [1e30, 1e-30, 1], [1, 1e-20, 1e20], [F32_MAX, -F32_MAX, F32_MAX],
  ];
  return v.map((x) => Float32Array.from(x));
}

/** A float32 vector whose components have log-uniform magnitudes 10^[lo, hi) and random signs. */
export function logVec3(rng: Rng, lo: number, hi: number): Float32Array {
  return Float32Array.of(rng.logMagnitude(lo, hi), rng.logMagnitude(lo, hi), rng.logMagnitude(lo, hi));
}

/** Pairs (a, b) with b almost parallel (or anti-parallel) to a: one component nudged by a few ulps. */
export function nearParallelPairs(rng: Rng, count: number): [Float32Array, Float32Array][] {
  const out: [Float32Array, Float32Array][] = [];
  for (let i = 0; i < count; i++) {
    const a = rng.unitVec3();
    const s = (rng.next() < 0.5 ? -1 : 1) * Math.pow(2, rng.int(20) - 10);
    const b = Float32Array.of(a[0] * s, a[1] * s, a[2] * s);
    const k = rng.int(3);
    const n = 1 + rng.int(4);
    for (let j = 0; j < n; j++) b[k] = nextF32Up(b[k]);
    out.push([a, b]);
  }
  return out;
}

/**
 * The standard vec3 pair set: 5000 uniform pairs in [-1, 1)³, 5000 log-magnitude pairs
 * (10^±logRange), all pairs of {@link structuredVectors} and 1000 near-parallel pairs.
 */
export function standardPairs(seed: number, logRange = 15): [Float32Array, Float32Array][] {
  const rng = new Rng(seed);
  const out: [Float32Array, Float32Array][] = [];
  for (let i = 0; i < 5000; i++) out.push([rng.vec3(-1, 1), rng.vec3(-1, 1)]);
  for (let i = 0; i < 5000; i++) out.push([logVec3(rng, -logRange, logRange), logVec3(rng, -logRange, logRange)]);
  const s = structuredVectors();
  for (const a of s) for (const b of s) out.push([a, b]);
  out.push(...nearParallelPairs(rng, 1000));
  return out;
}
