/**
 * Float64 references for animated transforms, written from the formulas. Independent of src.
 *
 * - decompose: M3 = R · diag(s) with s = column lengths, x negated when det(M3) < 0 (so every
 *   mirrored key carries its mirror on x and two mirrored keys interpolate properly); the rotation
 *   is the column-normalized matrix, made a quaternion by Shepperd's largest-diagonal rule;
 * - interpolate: lerp T, slerp R on the shorter arc with θ/2 = 2·atan2(|a − b|, |a + b|) (the
 *   half-angle between the 4-vectors), lerp S, compose T·R·S;
 * - boxes: the 8 corners transformed and min/max'ed (not centre/extent);
 * - swept box: the union over many sample times (an inner estimate of the true swept box);
 * - union of key boxes: the naive bound, which misses the bulge between the keys.
 */

export type V3 = [number, number, number];
export type Q4 = [number, number, number, number]; // [x, y, z, w]

export interface TRS {
  t: V3;
  q: Q4;
  s: V3;
}

export interface Box {
  min: V3;
  max: V3;
}

/** Rotation matrix (column-major 3×3, m[c*3 + r]) of a unit quaternion. */
export function quatToMat3(q: ArrayLike<number>): number[] {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ];
}

/** Column-major 4×4 T · R(q) · diag(s). */
export function composeTRS(t: ArrayLike<number>, q: ArrayLike<number>, s: ArrayLike<number>): number[] {
  const r = quatToMat3(q);
  const m = new Array<number>(16).fill(0);
  for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) m[4 * c + k] = r[3 * c + k] * s[c];
  m[12] = t[0]; m[13] = t[1]; m[14] = t[2]; m[15] = 1;
  return m;
}

function det3(m: ArrayLike<number>): number {
  // columns (m0 m1 m2), (m4 m5 m6), (m8 m9 m10)
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
}

/** Quaternion [x, y, z, w] of a rotation matrix (column-major 3×3), Shepperd 1978, normalized. */
export function mat3ToQuat(r: ArrayLike<number>): Q4 {
  const R = (row: number, col: number) => r[3 * col + row];
  const cand = [1 + R(0, 0) + R(1, 1) + R(2, 2), 1 + R(0, 0) - R(1, 1) - R(2, 2), 1 - R(0, 0) + R(1, 1) - R(2, 2), 1 - R(0, 0) - R(1, 1) + R(2, 2)];
  const k = cand.indexOf(Math.max(...cand));
  const h = Math.sqrt(cand[k]) / 2, f = 1 / (4 * h);
  let q: Q4;
  if (k === 0) q = [(R(2, 1) - R(1, 2)) * f, (R(0, 2) - R(2, 0)) * f, (R(1, 0) - R(0, 1)) * f, h];
  else if (k === 1) q = [h, (R(0, 1) + R(1, 0)) * f, (R(0, 2) + R(2, 0)) * f, (R(2, 1) - R(1, 2)) * f];
  else if (k === 2) q = [(R(0, 1) + R(1, 0)) * f, h, (R(1, 2) + R(2, 1)) * f, (R(0, 2) - R(2, 0)) * f];
  else q = [(R(0, 2) + R(2, 0)) * f, (R(1, 2) + R(2, 1)) * f, h, (R(1, 0) - R(0, 1)) * f];
  const n = Math.hypot(...q);
  return q.map((v) => v / n) as Q4;
}

/** Decomposition of an affine T·R·S key (no shear), mirror on x. */
export function decompose64(m: ArrayLike<number>): TRS {
  const sign = det3(m) < 0 ? -1 : 1;
  const s: V3 = [sign * Math.hypot(m[0], m[1], m[2]), Math.hypot(m[4], m[5], m[6]), Math.hypot(m[8], m[9], m[10])];
  const r: number[] = [];
  for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) r.push(m[4 * c + k] / s[c]);
  return { t: [m[12], m[13], m[14]], q: mat3ToQuat(r), s };
}

/** Slerp on the shorter arc, at constant angular speed. */
export function slerp64(a: ArrayLike<number>, b0: ArrayLike<number>, u: number): Q4 {
  const d = a[0] * b0[0] + a[1] * b0[1] + a[2] * b0[2] + a[3] * b0[3];
  const b = d < 0 ? [-b0[0], -b0[1], -b0[2], -b0[3]] : [b0[0], b0[1], b0[2], b0[3]];
  const diff = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
  const sum = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
  const half = 2 * Math.atan2(diff, sum); // angle between the 4-vectors = half the rotation angle
  let wa = 1 - u, wb = u;
  if (half > 0) {
    wa = Math.sin((1 - u) * half) / Math.sin(half);
    wb = Math.sin(u * half) / Math.sin(half);
  }
  const q = [0, 1, 2, 3].map((i) => wa * a[i] + wb * b[i]);
  const n = Math.hypot(...q);
  return q.map((v) => v / n) as Q4;
}

/** The motion of an animated transform given its two keys' decompositions, at normalized time u. */
export function matrixAt(k0: TRS, k1: TRS, u: number): number[] {
  const lerp = (a: V3, b: V3): V3 => [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])];
  return composeTRS(lerp(k0.t, k1.t), slerp64(k0.q, k1.q, u), lerp(k0.s, k1.s));
}

/** The rotation angle (radians, [0, π]) between two unit quaternions, q and −q equal. */
export function rotationAngle64(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = d < 0 ? -1 : 1;
  const diff = Math.hypot(a[0] - s * b[0], a[1] - s * b[1], a[2] - s * b[2], a[3] - s * b[3]);
  const sum = Math.hypot(a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]);
  return 4 * Math.atan2(diff, sum);
}

/** Corners of a box (8 points). */
export function corners(box: { min: ArrayLike<number>; max: ArrayLike<number> }): V3[] {
  const out: V3[] = [];
  for (let i = 0; i < 8; i++) out.push([i & 1 ? box.max[0] : box.min[0], i & 2 ? box.max[1] : box.min[1], i & 4 ? box.max[2] : box.min[2]]);
  return out;
}

/** Corners of an oriented box (centre, half extents, axes as the columns of a 3×3). */
export function obbCorners(c: ArrayLike<number>, h: ArrayLike<number>, r: ArrayLike<number>): V3[] {
  const out: V3[] = [];
  for (let i = 0; i < 8; i++) {
    const e = [i & 1 ? h[0] : -h[0], i & 2 ? h[1] : -h[1], i & 4 ? h[2] : -h[2]];
    out.push([0, 1, 2].map((k) => c[k] + r[k] * e[0] + r[3 + k] * e[1] + r[6 + k] * e[2]) as V3);
  }
  return out;
}

export function transformPoint64(m: ArrayLike<number>, p: ArrayLike<number>): V3 {
  return [0, 1, 2].map((k) => m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k]) as V3;
}

export function emptyBox(): Box {
  return { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
}

export function growBox(b: Box, p: ArrayLike<number>): void {
  for (let k = 0; k < 3; k++) {
    if (p[k] < b.min[k]) b.min[k] = p[k];
    if (p[k] > b.max[k]) b.max[k] = p[k];
  }
}

/** Box of the given points moved by m. */
export function boxOfMoved(points: V3[], m: ArrayLike<number>): Box {
  const b = emptyBox();
  addMoved(b, points, m);
  return b;
}

function addMoved(b: Box, points: V3[], m: ArrayLike<number>): void {
  for (const p of points) {
    for (let k = 0; k < 3; k++) {
      const v = m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k];
      if (v < b.min[k]) b.min[k] = v;
      if (v > b.max[k]) b.max[k] = v;
    }
  }
}

/** Inner estimate of the swept box: the union over n + 1 evenly spaced times of the moved points. */
export function sweptBox64(k0: TRS, k1: TRS, points: V3[], n: number): Box {
  const b = emptyBox();
  for (let i = 0; i <= n; i++) addMoved(b, points, matrixAt(k0, k1, i / n));
  return b;
}

/** The naive bound: the union of the boxes at the two key times. */
export function unionOfKeyBoxes(k0: TRS, k1: TRS, points: V3[]): Box {
  return sweptBox64(k0, k1, points, 1);
}

/** Hamilton product a·b of quaternions [x, y, z, w]. */
export function qmul(a: ArrayLike<number>, b: ArrayLike<number>): Q4 {
  const [ax, ay, az, aw] = [a[0], a[1], a[2], a[3]];
  const [bx, by, bz, bw] = [b[0], b[1], b[2], b[3]];
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by + ay * bw + az * bx - ax * bz, aw * bz + az * bw + ax * by - ay * bx,
    aw * bw - ax * bx - ay * by - az * bz];
}

/** Unit quaternion of a rotation by `angle` radians about the unit `axis`. */
export function axisAngle(axis: ArrayLike<number>, angle: number): Q4 {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** Determinant of the upper 3×3 of a column-major 4×4. */
export function det3x3(m: ArrayLike<number>): number {
  return det3(m);
}
