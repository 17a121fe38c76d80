/**
 * Float64 reference implementations of the chapter's formulas, written from the equations of
 * "Chapter 2: Mathematics and Transforms" and the textbook definitions they name. Independent of
 * src: matrices here are the chapter's nested row arrays (`m[row][col]`), quaternions are the
 * chapter's (w, x, y, z).
 */

export type Vec = [number, number, number];
export type Rows = number[][];
/** (w, x, y, z), the chapter's order. */
export type QuatWXYZ = [number, number, number, number];

export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross(a: ArrayLike<number>, b: ArrayLike<number>): Vec {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function length(v: ArrayLike<number>): number {
  return Math.hypot(v[0], v[1], v[2]);
}

/** v / |v|; the zero vector maps to itself. */
export function normalize(v: ArrayLike<number>): Vec {
  const l = length(v);
  return l > 0 ? [v[0] / l, v[1] / l, v[2] / l] : [0, 0, 0];
}

export function sub(a: ArrayLike<number>, b: ArrayLike<number>): Vec {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function identity(): Rows {
  return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
}

export function translation(tx: number, ty: number, tz: number): Rows {
  return [[1, 0, 0, tx], [0, 1, 0, ty], [0, 0, 1, tz], [0, 0, 0, 1]];
}

export function scaling(sx: number, sy: number, sz: number): Rows {
  return [[sx, 0, 0, 0], [0, sy, 0, 0], [0, 0, sz, 0], [0, 0, 0, 1]];
}

/** R_x(θ), θ in radians, the chapter's matrix. */
export function rotationX(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]];
}

export function rotationY(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]];
}

export function rotationZ(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
}

/** Rodrigues: R = I + sin θ K + (1 − cos θ) K², K the skew matrix of the unit axis u. */
export function rodrigues(u: ArrayLike<number>, t: number): Rows {
  const K = [[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]];
  const K2 = mul3(K, K);
  const s = Math.sin(t), c1 = 1 - Math.cos(t);
  const R = identity();
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) R[i][j] = (i === j ? 1 : 0) + s * K[i][j] + c1 * K2[i][j];
  return R;
}

function mul3(A: Rows, B: Rows): Rows {
  const C: Rows = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) C[i][j] += A[i][k] * B[k][j];
  return C;
}

export function multiply(A: Rows, B: Rows): Rows {
  const C: Rows = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) C[i][j] += A[i][k] * B[k][j];
  return C;
}

export function transpose(M: Rows): Rows {
  const T: Rows = [[], [], [], []];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) T[i][j] = M[j][i];
  return T;
}

/** M · (x, y, z, w) → the 4 homogeneous components. */
export function apply4(M: Rows, v: ArrayLike<number>, w: number): number[] {
  const out = [0, 0, 0, 0];
  for (let i = 0; i < 4; i++) out[i] = M[i][0] * v[0] + M[i][1] * v[1] + M[i][2] * v[2] + M[i][3] * w;
  return out;
}

/** Point: (x, y, z, 1) through M, then divided by w (homogeneous → Cartesian). */
export function transformPoint(M: Rows, p: ArrayLike<number>): Vec {
  const h = apply4(M, p, 1);
  return [h[0] / h[3], h[1] / h[3], h[2] / h[3]];
}

/** Vector: (x, y, z, 0) through M; translation and the w row do not act. */
export function transformVector(M: Rows, v: ArrayLike<number>): Vec {
  const h = apply4(M, v, 0);
  return [h[0], h[1], h[2]];
}

/** Cofactor matrix of the upper 3×3 of M: cof(A) = det(A) · A^{-T}. */
export function cofactor3(M: Rows): Rows {
  const a = M[0][0], b = M[0][1], c = M[0][2];
  const d = M[1][0], e = M[1][1], f = M[1][2];
  const g = M[2][0], h = M[2][1], i = M[2][2];
  return [
    [e * i - f * h, f * g - d * i, d * h - e * g],
    [c * h - b * i, a * i - c * g, b * g - a * h],
    [b * f - c * e, c * d - a * f, a * e - b * d],
  ];
}

export function det3(M: Rows): number {
  const C = cofactor3(M);
  return M[0][0] * C[0][0] + M[0][1] * C[0][1] + M[0][2] * C[0][2];
}

/**
 * Normal through M: the inverse transpose of the upper 3×3, normalized. Computed as the cofactor
 * matrix times sign(det) — the same direction as det·A^{-T} scaled by a positive number.
 */
export function transformNormal(M: Rows, n: ArrayLike<number>): Vec {
  const C = cofactor3(M);
  const s = det3(M) < 0 ? -1 : 1;
  const r: Vec = [0, 0, 0];
  for (let i = 0; i < 3; i++) r[i] = s * (C[i][0] * n[0] + C[i][1] * n[1] + C[i][2] * n[2]);
  return normalize(r);
}

/** Inverse of a 4×4 by Gauss–Jordan elimination with partial pivoting; null if singular. */
export function invert(M: Rows): Rows | null {
  const A = M.map((r, i) => [...r, ...identity()[i]]);
  for (let c = 0; c < 4; c++) {
    let p = c;
    for (let r = c + 1; r < 4; r++) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    if (A[p][c] === 0) return null;
    [A[c], A[p]] = [A[p], A[c]];
    const inv = 1 / A[c][c];
    for (let j = 0; j < 8; j++) A[c][j] *= inv;
    for (let r = 0; r < 4; r++) {
      if (r === c) continue;
      const f = A[r][c];
      if (f !== 0) for (let j = 0; j < 8; j++) A[r][j] -= f * A[c][j];
    }
  }
  return A.map((r) => r.slice(4));
}

/** The chapter's look-at matrix: rows r, u', −f with translations −r·E, −u'·E, f·E. */
export function lookAt(eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>): Rows {
  const f = normalize(sub(target, eye));
  const r = normalize(cross(f, up));
  const u = cross(r, f);
  return [
    [r[0], r[1], r[2], -dot(r, eye)],
    [u[0], u[1], u[2], -dot(u, eye)],
    [-f[0], -f[1], -f[2], dot(f, eye)],
    [0, 0, 0, 1],
  ];
}

/** Hamilton product, (w, x, y, z). */
export function quatMultiply(a: ArrayLike<number>, b: ArrayLike<number>): QuatWXYZ {
  const [w1, x1, y1, z1] = [a[0], a[1], a[2], a[3]];
  const [w2, x2, y2, z2] = [b[0], b[1], b[2], b[3]];
  return [
    w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
    w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
    w1 * y2 + y1 * w2 + z1 * x2 - x1 * z2,
    w1 * z2 + z1 * w2 + x1 * y2 - y1 * x2,
  ];
}

/** q⁻¹ = conj(q) / |q|². */
export function quatInverse(q: ArrayLike<number>): QuatWXYZ {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return [q[0] / n, -q[1] / n, -q[2] / n, -q[3] / n];
}

/** q · (0, v) · q⁻¹ — a rotation by q/|q| for any non-zero q. */
export function quatRotate(q: ArrayLike<number>, v: ArrayLike<number>): Vec {
  const r = quatMultiply(quatMultiply(q, [0, v[0], v[1], v[2]]), quatInverse(q));
  return [r[1], r[2], r[3]];
}

export function quatNormalize(q: ArrayLike<number>): QuatWXYZ {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / l, q[1] / l, q[2] / l, q[3] / l];
}

/**
 * Shortest-path slerp of unit quaternions by the power form q1·(q1⁻¹q2)^t, with the relative
 * rotation's half-angle taken by atan2 (accurate at every angle). Inputs are normalized first.
 */
export function slerp(a: ArrayLike<number>, b: ArrayLike<number>, t: number): QuatWXYZ {
  const q1 = quatNormalize(a);
  let q2 = quatNormalize(b);
  if (q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3] < 0) q2 = [-q2[0], -q2[1], -q2[2], -q2[3]];
  const d = quatMultiply(quatInverse(q1), q2);
  const s = Math.hypot(d[1], d[2], d[3]);
  const half = Math.atan2(s, d[0]);
  const ht = half * t;
  const k = s > 0 ? Math.sin(ht) / s : t;
  return quatMultiply(q1, [Math.cos(ht), d[1] * k, d[2] * k, d[3] * k]);
}

/** Rotation angle (radians, in [0, π]) between two unit quaternions, q and −q the same. */
export function quatAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const d = quatMultiply(quatInverse(quatNormalize(a)), quatNormalize(b));
  return 2 * Math.atan2(Math.hypot(d[1], d[2], d[3]), Math.abs(d[0]));
}

export interface Box {
  min: ArrayLike<number>;
  max: ArrayLike<number>;
}

/** The eight corners of a box, x fastest. */
export function corners(b: Box): Vec[] {
  const out: Vec[] = [];
  for (let k = 0; k < 8; k++) out.push([(k & 1 ? b.max : b.min)[0], (k & 2 ? b.max : b.min)[1], (k & 4 ? b.max : b.min)[2]]);
  return out;
}

/** The box bounding the eight transformed corners (points divide by w). */
export function transformBox(M: Rows, b: Box): { min: Vec; max: Vec } {
  const min: Vec = [Infinity, Infinity, Infinity], max: Vec = [-Infinity, -Infinity, -Infinity];
  for (const c of corners(b)) {
    const p = transformPoint(M, c);
    for (let i = 0; i < 3; i++) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
  return { min, max };
}

export function boxesOverlap(a: Box, b: Box): boolean {
  for (let i = 0; i < 3; i++) if (a.min[i] > b.max[i] || a.max[i] < b.min[i]) return false;
  return true;
}

export interface Obb {
  center: ArrayLike<number>;
  halfExtents: ArrayLike<number>;
  /** unit axes of the box, as three row vectors */
  axes: Vec[];
}

/**
 * Separating-axis test over the 15 candidate axes (3 + 3 face normals, 9 edge crosses), each
 * projected in double; near-zero cross products (parallel edges) are skipped, since the face axes
 * already decide those cases.
 */
export function obbsOverlap(a: Obb, b: Obb): boolean {
  const d = sub(b.center, a.center);
  const cand: Vec[] = [...a.axes, ...b.axes];
  for (const u of a.axes) for (const v of b.axes) {
    const c = cross(u, v);
    if (length(c) > 1e-9) cand.push(normalize(c));
  }
  for (const L of cand) {
    let ra = 0, rb = 0;
    for (let i = 0; i < 3; i++) {
      ra += a.halfExtents[i] * Math.abs(dot(a.axes[i], L));
      rb += b.halfExtents[i] * Math.abs(dot(b.axes[i], L));
    }
    if (Math.abs(dot(d, L)) > ra + rb) return false;
  }
  return true;
}

/** Rotation matrix (nested rows, 3×3) of a unit quaternion (w, x, y, z). */
export function quatToRows3(q: ArrayLike<number>): Rows {
  const [w, x, y, z] = quatNormalize(q);
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** The columns of a 3×3 given as rows: the box axes of `world = R · local`. */
export function columns3(R: Rows): Vec[] {
  return [0, 1, 2].map((k) => [R[0][k], R[1][k], R[2][k]] as Vec);
}

/**
 * The chapter's coordinate system from a unit vector: v2 = (−y, x, 0) if |x| > 0.001, else
 * (0, −z, y), normalized; v3 = v1 × v2.
 */
export function chapterBasis(v1: ArrayLike<number>): { v1: Vec; v2: Vec; v3: Vec } {
  const v2 = normalize(Math.abs(v1[0]) > 0.001 ? [-v1[1], v1[0], 0] : [0, -v1[2], v1[1]]);
  return { v1: [v1[0], v1[1], v1[2]], v2, v3: cross(v1, v2) };
}
