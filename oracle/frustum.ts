/**
 * Exact clip volumes of float32 view-projection matrices and exact "does this volume meet it" tests.
 * Independent of src: the volume is the set of points whose exact clip coordinates `M·(x, 1)`
 * (M's float32 entries taken as exact rationals) satisfy the depth convention's bounds; intersected
 * with a large cube `|x_i| ≤ BOUND` so that it is a bounded polytope (test volumes stay inside the
 * cube, so this changes no answer). Its vertices are found by enumerating plane triples in exact
 * rationals. A box or an OBB meets the volume unless a separating axis exists (SAT for convex
 * polytopes: face normals of both and crosses of their edge directions); projections are compared
 * in double where the gap is far above rounding and in exact rationals otherwise.
 */
import { add, cmp, exact, mul, neg, sign, sub, toNumber, div, ZERO, type Rational } from './exact.js';

export type Depth = 'NO' | 'ZO' | 'reverseZ';

/** Half the side of the cube the oracle's volume is clipped to. */
export const BOUND = 2 ** 24;

type R4 = [Rational, Rational, Rational, Rational];
type R3 = [Rational, Rational, Rational];

export interface ExactVolume {
  /** the half-spaces a·(x, 1) ≥ 0, exact: 6 clip planes then 6 cube planes */
  planes: R4[];
  verts: R3[];
  vertsF: number[][];
  /** face normals (planes with a face), doubles (a face normal is only used as an axis) */
  facesF: number[][];
  /** edge directions, doubles and exact */
  edges: R3[];
  edgesF: number[][];
  /** true when the volume is empty (no vertex) */
  empty: boolean;
  /** vertices over a common positive denominator each: x = X / W (for fast exact projections) */
  vertsInt: HomPoint[];
}

/** A point `X / W` with integer `X` and `W > 0`. */
export interface HomPoint { X: [bigint, bigint, bigint]; W: bigint }

function homOf(v: R3): HomPoint {
  let W = 1n;
  const g = (a: bigint, b: bigint): bigint => { while (b) [a, b] = [b, a % b]; return a < 0n ? -a : a; };
  for (const c of v) W = (W / g(W, c.den)) * c.den;
  return { X: v.map((c) => c.num * (W / c.den)) as [bigint, bigint, bigint], W };
}

/** A double vector as integers (the same direction: all scaled by one power of two). */
function intsOf(L: number[]): [bigint, bigint, bigint] {
  const e = L.map(exact);
  let D = 1n;
  for (const r of e) if (r.den > D) D = r.den;
  return e.map((r) => r.num * (D / r.den)) as [bigint, bigint, bigint];
}

function row(m: ArrayLike<number>, r: number): R4 {
  return [exact(m[r]), exact(m[4 + r]), exact(m[8 + r]), exact(m[12 + r])];
}
function comb(a: R4, b: R4, s: number): R4 {
  return [0, 1, 2, 3].map((i) => (s > 0 ? add(a[i], b[i]) : sub(a[i], b[i]))) as R4;
}

/** The six exact clip half-spaces of a matrix (left, right, bottom, top, near, far). */
export function exactClipPlanes(m: ArrayLike<number>, depth: Depth): R4[] {
  const x = row(m, 0), y = row(m, 1), z = row(m, 2), w = row(m, 3);
  const planes = [comb(w, x, 1), comb(w, x, -1), comb(w, y, 1), comb(w, y, -1)];
  if (depth === 'NO') planes.push(comb(w, z, 1), comb(w, z, -1));
  else if (depth === 'ZO') planes.push(z, comb(w, z, -1));
  else planes.push(comb(w, z, -1), z);
  return planes;
}

function det3(a: R3, b: R3, c: R3): Rational {
  const bc = [sub(mul(b[1], c[2]), mul(b[2], c[1])), sub(mul(b[2], c[0]), mul(b[0], c[2])), sub(mul(b[0], c[1]), mul(b[1], c[0]))];
  return add(add(mul(a[0], bc[0]), mul(a[1], bc[1])), mul(a[2], bc[2]));
}
function cross(a: R3, b: R3): R3 {
  return [sub(mul(a[1], b[2]), mul(a[2], b[1])), sub(mul(a[2], b[0]), mul(a[0], b[2])), sub(mul(a[0], b[1]), mul(a[1], b[0]))];
}
function evalPlane(p: R4, v: R3): Rational {
  return add(add(add(mul(p[0], v[0]), mul(p[1], v[1])), mul(p[2], v[2])), p[3]);
}

/** The exact clip volume of `m` (float32 entries) clipped to the cube |x_i| ≤ BOUND. */
export function exactVolume(m: ArrayLike<number>, depth: Depth): ExactVolume {
  const planes = exactClipPlanes(m, depth);
  const B = exact(BOUND), O = exact(1), Z = ZERO;
  planes.push([O, Z, Z, B], [neg(O), Z, Z, B], [Z, O, Z, B], [Z, neg(O), Z, B], [Z, Z, O, B], [Z, Z, neg(O), B]);
  const verts: R3[] = [];
  const on: number[][] = [];
  const P = planes.length;
  for (let i = 0; i < P; i++) for (let j = i + 1; j < P; j++) for (let k = j + 1; k < P; k++) {
    const a = planes[i], b = planes[j], c = planes[k];
    const D = det3([a[0], a[1], a[2]], [b[0], b[1], b[2]], [c[0], c[1], c[2]]);
    if (sign(D) === 0) continue;
    // Cramer: A·x = −d
    const rhs: R3 = [neg(a[3]), neg(b[3]), neg(c[3])];
    const col = (q: number): R3[] => [0, 1, 2].map((r) => {
      const pl = [a, b, c][r];
      const v: R3 = [pl[0], pl[1], pl[2]];
      v[q] = rhs[r];
      return v;
    }) as R3[];
    const v: R3 = [0, 1, 2].map((q) => { const cc = col(q); return div(det3(cc[0], cc[1], cc[2]), D); }) as R3;
    let inside = true;
    for (let l = 0; l < P && inside; l++) if (sign(evalPlane(planes[l], v)) < 0) inside = false;
    if (!inside) continue;
    if (verts.some((u) => cmp(u[0], v[0]) === 0 && cmp(u[1], v[1]) === 0 && cmp(u[2], v[2]) === 0)) continue;
    verts.push(v);
  }
  for (const v of verts) on.push(planes.map((p, l) => (sign(evalPlane(p, v)) === 0 ? l : -1)).filter((l) => l >= 0));
  const facesF: number[][] = [];
  const edges: R3[] = [];
  for (let i = 0; i < P; i++) {
    const n = on.filter((s) => s.includes(i)).length;
    if (n >= 3) facesF.push([toNumber(planes[i][0]), toNumber(planes[i][1]), toNumber(planes[i][2])]);
    for (let j = i + 1; j < P; j++) {
      const shared = on.filter((s) => s.includes(i) && s.includes(j)).length;
      if (shared < 2) continue;
      const e = cross([planes[i][0], planes[i][1], planes[i][2]], [planes[j][0], planes[j][1], planes[j][2]]);
      if (e.every((c) => sign(c) === 0)) continue;
      edges.push(e);
    }
  }
  return {
    planes,
    verts,
    vertsF: verts.map((v) => v.map(toNumber)),
    facesF,
    edges,
    edgesF: edges.map((e) => e.map(toNumber)),
    empty: verts.length === 0,
    vertsInt: verts.map(homOf),
  };
}

/** A convex solid for the SAT: exact vertices, face normals and edge directions. */
export interface Solid {
  verts: R3[];
  vertsInt: HomPoint[];
  vertsF: number[][];
  facesF: number[][];
  edgesF: number[][];
  /** a bound on the absolute error of each coordinate of vertsF (0 when they are exact) */
  errF?: number;
}

/** The closed box [min, max] as a solid (float32 or double corners, exact). */
export function boxSolid(min: ArrayLike<number>, max: ArrayLike<number>): Solid {
  const vertsF: number[][] = [];
  for (let k = 0; k < 8; k++) vertsF.push([k & 1 ? max[0] : min[0], k & 2 ? max[1] : min[1], k & 4 ? max[2] : min[2]]);
  const axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const verts = vertsF.map((v) => v.map(exact) as R3);
  return { verts, vertsInt: verts.map(homOf), vertsF, facesF: axes, edgesF: axes };
}

/** The closed OBB `c + Σ s_k h_k u_k, |s_k| ≤ 1` (u_k the columns of `rot`, float32 values taken exactly). */
export function obbSolid(c: ArrayLike<number>, h: ArrayLike<number>, rot: ArrayLike<number>): Solid {
  const u = [0, 1, 2].map((k) => [rot[3 * k], rot[3 * k + 1], rot[3 * k + 2]]);
  const signs = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => [k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1]);
  // doubles for the filter (within a few ulps of the exact corners); exact corners only when asked
  const vertsF = signs.map((s) => [0, 1, 2].map((j) => c[j] + s[0] * h[0] * u[0][j] + s[1] * h[1] * u[1][j] + s[2] * h[2] * u[2][j]));
  let verts: R3[] | null = null, vertsInt: HomPoint[] | null = null;
  const exactVerts = (): R3[] => verts ??= signs.map((s) => [0, 1, 2].map((j) => {
    let acc = exact(c[j]);
    for (let q = 0; q < 3; q++) acc = add(acc, mul(exact(s[q] * h[q]), exact(u[q][j])));
    return acc;
  }) as R3);
  const cr = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return {
    get verts() { return exactVerts(); },
    get vertsInt() {
      vertsInt ??= exactVerts().map(homOf);
      return vertsInt;
    },
    vertsF, facesF: [cr(u[1], u[2]), cr(u[2], u[0]), cr(u[0], u[1])], edgesF: u,
    errF: 8 * 2 ** -53 * (Math.max(Math.abs(c[0]), Math.abs(c[1]), Math.abs(c[2])) + 2 * (Math.abs(h[0]) + Math.abs(h[1]) + Math.abs(h[2]))),
  };
}

function project(vs: number[][], L: number[]): [number, number, number, number] {
  let lo = Infinity, hi = -Infinity, mlo = 0, mhi = 0;
  for (const v of vs) {
    const p = v[0] * L[0] + v[1] * L[1] + v[2] * L[2];
    const a = Math.abs(v[0] * L[0]) + Math.abs(v[1] * L[1]) + Math.abs(v[2] * L[2]);
    if (p < lo) { lo = p; mlo = a; }
    if (p > hi) { hi = p; mhi = a; }
  }
  return [lo, hi, mlo, mhi];
}
/** Exact extremes of L·x over the points, as fractions [num, den] (den > 0). */
function projectExact(vs: HomPoint[], L: [bigint, bigint, bigint]): [[bigint, bigint], [bigint, bigint]] {
  let lo: [bigint, bigint] | null = null, hi: [bigint, bigint] | null = null;
  for (const v of vs) {
    const p: [bigint, bigint] = [L[0] * v.X[0] + L[1] * v.X[1] + L[2] * v.X[2], v.W];
    if (lo === null || p[0] * lo[1] < lo[0] * p[1]) lo = p;
    if (hi === null || p[0] * hi[1] > hi[0] * p[1]) hi = p;
  }
  return [lo!, hi!];
}
const gt = (a: [bigint, bigint], b: [bigint, bigint]): boolean => a[0] * b[1] > b[0] * a[1];

/** Counts of how often the oracle needed exact arithmetic (a test can check the filter does work). */
export const oracleStats = { axes: 0, exactAxes: 0 };

/**
 * True when the closed solid and the closed volume share a point (exactly; any axis, exact or not,
 * whose exact projections are disjoint separates them, so the axes themselves may be doubles).
 */
export function meets(V: ExactVolume, S: Solid): boolean {
  if (V.empty) return false;
  const axes: number[][] = [...V.facesF, ...S.facesF];
  for (const e of V.edgesF) for (const f of S.edgesF) {
    const L = [e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]];
    if (L[0] !== 0 || L[1] !== 0 || L[2] !== 0) axes.push(L);
  }
  let ambiguous: number[][] | null = null;
  for (const L of axes) {
    oracleStats.axes++;
    const [a0, a1, aml, amh] = project(V.vertsF, L);
    const [b0, b1, bml, bmh] = project(S.vertsF, L);
    // each double projection is within a few 2^-53 of its terms' magnitude of the exact one
    const slack = (S.errF ?? 0) * (Math.abs(L[0]) + Math.abs(L[1]) + Math.abs(L[2])) * 2;
    const tolAB = 1e-13 * (amh + bml) + slack + 1e-300, tolBA = 1e-13 * (aml + bmh) + slack + 1e-300;
    if (b0 - a1 > tolAB || a0 - b1 > tolBA) return false;
    if (b0 - a1 > -tolAB || a0 - b1 > -tolBA) {
      ambiguous ??= [];
      ambiguous.push(L);
    }
  }
  if (ambiguous) for (const L of ambiguous) {
    oracleStats.exactAxes++;
    const Li = intsOf(L);
    const [a0, a1] = projectExact(V.vertsInt, Li);
    const [b0, b1] = projectExact(S.vertsInt, Li);
    if (gt(b0, a1) || gt(a0, b1)) return false;
  }
  // an edge-cross axis computed in double differs from the exact one by rounding; overlaps above
  // were all by more than the tolerance, far above that difference
  return true;
}

/**
 * True when some exact clip plane alone separates the closed sphere (centre c, radius r): a·(c, 1) < 0
 * and (a·(c, 1))² > r²·|a_xyz|². A sphere separated this way misses the volume; the frustum tests
 * cull spheres one plane at a time, so every correct cull of theirs has such a certificate.
 */
export function sphereSeparatedByPlane(V: ExactVolume, c: ArrayLike<number>, r: number): boolean {
  // double filter: a plane clearly separating, or every plane clearly not, decides without rationals
  const undecided: number[] = [];
  for (let i = 0; i < 6; i++) {
    const p = planesOf(V)[i], len = Math.hypot(p[0], p[1], p[2]);
    if (len === 0) continue;
    const a = p[0] * c[0], b = p[1] * c[1], e = p[2] * c[2];
    const sd = (a + b + e + p[3]) / len;
    const tol = 1e-12 * ((Math.abs(a) + Math.abs(b) + Math.abs(e) + Math.abs(p[3])) / len + r);
    if (sd < -r - tol) return true;
    if (sd <= -r + tol) undecided.push(i);
  }
  if (undecided.length === 0) return false;
  const C: R3 = [exact(c[0]), exact(c[1]), exact(c[2])], R = exact(r);
  for (const i of undecided) {
    const p = V.planes[i];
    const s = evalPlane(p, C);
    if (sign(s) >= 0) continue;
    const n2 = add(add(mul(p[0], p[0]), mul(p[1], p[1])), mul(p[2], p[2]));
    if (cmp(mul(s, s), mul(mul(R, R), n2)) > 0) return true;
  }
  return false;
}

/**
 * Distance from `c` to the volume in double (0 inside): the nearest point over the volume's faces
 * (polygons of its vertices), for false-keep rates of sphere tests (a statistic, not a proof).
 */
const planeCache = new WeakMap<ExactVolume, number[][]>();
function planesOf(V: ExactVolume): number[][] {
  let p = planeCache.get(V);
  if (!p) { p = V.planes.map((q) => q.map(toNumber)); planeCache.set(V, p); }
  return p;
}

const volumeEdges = new WeakMap<ExactVolume, { planesF: number[][]; segs: [number, number][] }>();
export function distanceToVolume(V: ExactVolume, c: number[]): number {
  let cached = volumeEdges.get(V);
  if (!cached) {
    const vOn = V.verts.map((v) => V.planes.map((p, l) => (sign(evalPlane(p, v)) === 0 ? l : -1)).filter((l) => l >= 0));
    const segs: [number, number][] = [];
    for (let i = 0; i < V.vertsF.length; i++) for (let j = i + 1; j < V.vertsF.length; j++) {
      if (vOn[i].filter((l) => vOn[j].includes(l)).length >= 2) segs.push([i, j]);
    }
    cached = { planesF: V.planes.map((p) => p.map(toNumber)), segs };
    volumeEdges.set(V, cached);
  }
  const planesF = cached.planesF;
  let inside = true;
  for (const p of planesF) {
    const len = Math.hypot(p[0], p[1], p[2]);
    if ((p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3]) / len < 0) inside = false;
  }
  if (inside) return 0;
  // the nearest point of a convex polytope to an outside point lies on an edge, a vertex, or a face
  let best = Infinity;
  const segDist = (a: number[], b: number[]): number => {
    const ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], ac = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const L2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let t = L2 > 0 ? (ab[0] * ac[0] + ab[1] * ac[1] + ab[2] * ac[2]) / L2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return Math.hypot(ac[0] - t * ab[0], ac[1] - t * ab[1], ac[2] - t * ab[2]);
  };
  for (const [i, j] of cached.segs) best = Math.min(best, segDist(V.vertsF[i], V.vertsF[j]));
  for (let l = 0; l < V.planes.length; l++) {
    const p = planesF[l];
    const len = Math.hypot(p[0], p[1], p[2]);
    const s = (p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3]) / len;
    const q = [c[0] - (s * p[0]) / len, c[1] - (s * p[1]) / len, c[2] - (s * p[2]) / len];
    // q inside every other plane (in double, with slack): the foot lies on the face
    let ok = true;
    for (let k = 0; k < planesF.length && ok; k++) {
      if (k === l) continue;
      const r = planesF[k], rl = Math.hypot(r[0], r[1], r[2]);
      if ((r[0] * q[0] + r[1] * q[1] + r[2] * q[2] + r[3]) / rl < -1e-9 * (Math.abs(q[0]) + Math.abs(q[1]) + Math.abs(q[2]) + 1)) ok = false;
    }
    if (ok) best = Math.min(best, Math.abs(s));
  }
  return best;
}

interface BoxAxes { axes: number[][]; lo: number[]; hi: number[]; mlo: number[]; mhi: number[] }
const boxAxesCache = new WeakMap<ExactVolume, BoxAxes>();

/**
 * {@link meets} for an axis-aligned box, fast: the volume's projections on the SAT axes an AABB needs
 * (the volume's face normals, the coordinate axes, the volume's edges × the coordinate axes) are
 * computed once per volume; a box's projection is its centre's ± its half-extents'. Undecided in
 * double (a gap within rounding of 0) goes to the exact {@link meets}.
 */
export function meetsBox(V: ExactVolume, min: ArrayLike<number>, max: ArrayLike<number>): boolean {
  if (V.empty) return false;
  let A = boxAxesCache.get(V);
  if (!A) {
    const axes: number[][] = [...V.facesF, [1, 0, 0], [0, 1, 0], [0, 0, 1]];
    for (const e of V.edgesF) axes.push([0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]);
    const keep = axes.filter((L) => L[0] !== 0 || L[1] !== 0 || L[2] !== 0);
    A = { axes: keep, lo: [], hi: [], mlo: [], mhi: [] };
    for (const L of keep) {
      const [lo, hi, mlo, mhi] = project(V.vertsF, L);
      A.lo.push(lo); A.hi.push(hi); A.mlo.push(mlo); A.mhi.push(mhi);
    }
    boxAxesCache.set(V, A);
  }
  let ambiguous = false;
  for (let i = 0; i < A.axes.length; i++) {
    const L = A.axes[i];
    let b0 = 0, b1 = 0, m = 0;
    for (let j = 0; j < 3; j++) {
      const p = L[j] * min[j], q = L[j] * max[j];
      b0 += p < q ? p : q; b1 += p < q ? q : p;
      m += Math.max(Math.abs(p), Math.abs(q));
    }
    const tolAB = 1e-13 * (A.mhi[i] + m) + 1e-300, tolBA = 1e-13 * (A.mlo[i] + m) + 1e-300;
    if (b0 - A.hi[i] > tolAB || A.lo[i] - b1 > tolBA) return false;
    if (b0 - A.hi[i] > -tolAB || A.lo[i] - b1 > -tolBA) ambiguous = true;
  }
  return ambiguous ? meets(V, boxSolid(min, max)) : true;
}
