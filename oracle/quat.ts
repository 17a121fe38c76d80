/**
 * Float64 (and exact) quaternion references written from the formulas. Independent of src.
 * Layout [x, y, z, w]; angles in radians.
 */
import { exact, add, sub, mul, toNumber } from './exact.js';
import type { Rational } from './exact.js';

type Q = ArrayLike<number>;

/** Hamilton product a·b in double (textbook formula, scalar-first written out). */
export function hamilton(a: Q, b: Q): number[] {
  const [x1, y1, z1, w1] = [a[0], a[1], a[2], a[3]];
  const [x2, y2, z2, w2] = [b[0], b[1], b[2], b[3]];
  return [
    w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
    w1 * y2 + y1 * w2 + z1 * x2 - x1 * z2,
    w1 * z2 + z1 * w2 + x1 * y2 - y1 * x2,
    w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
  ];
}

function sum(...terms: Rational[]): Rational {
  return terms.reduce((s, t) => add(s, t));
}

/** Exact Hamilton product of two quaternions of doubles, as rationals. */
export function hamiltonExactRational(a: Q, b: Q): Rational[] {
  const [x1, y1, z1, w1] = [0, 1, 2, 3].map((i) => exact(a[i]));
  const [x2, y2, z2, w2] = [0, 1, 2, 3].map((i) => exact(b[i]));
  return [
    sum(mul(w1, x2), mul(x1, w2), mul(y1, z2), sub(exact(0), mul(z1, y2))),
    sum(mul(w1, y2), mul(y1, w2), mul(z1, x2), sub(exact(0), mul(x1, z2))),
    sum(mul(w1, z2), mul(z1, w2), mul(x1, y2), sub(exact(0), mul(y1, x2))),
    sum(mul(w1, w2), sub(exact(0), mul(x1, x2)), sub(exact(0), mul(y1, y2)), sub(exact(0), mul(z1, z2))),
  ];
}

/** Exact Hamilton product rounded to the nearest double. */
export function hamiltonExact(a: Q, b: Q): number[] {
  return hamiltonExactRational(a, b).map(toNumber);
}

export function conj(q: Q): number[] {
  return [-q[0], -q[1], -q[2], q[3]];
}

export function norm4(q: Q): number {
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

export function normalize4(q: Q): number[] {
  const l = norm4(q);
  return [q[0] / l, q[1] / l, q[2] / l, q[3] / l];
}

export function dot4(a: Q, b: Q): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/**
 * Rotation angle of a⁻¹·b in [0, π]: the product conj(a)·b is computed exactly, rounded to double,
 * then 2·atan2(|vector part|, |scalar part|) (scale-invariant, so non-unit inputs are fine).
 */
export function rotationAngle(a: Q, b: Q): number {
  const p = hamiltonExact(conj(a), b);
  return 2 * Math.atan2(Math.hypot(p[0], p[1], p[2]), Math.abs(p[3]));
}

/**
 * Rotation angle of a⁻¹·b in [0, π] with the product in double (errors ~1e-16 rad absolute):
 * the fast form of {@link rotationAngle} for large sample counts and errors far above 1e-16.
 */
export function rotationAngleFast(a: Q, b: Q): number {
  const p = hamilton(conj(a), b);
  return 2 * Math.atan2(Math.hypot(p[0], p[1], p[2]), Math.abs(p[3]));
}

/** Axis quaternion of `rad` about the unit axis, in double. */
export function axisAngle(axis: Q, rad: number): number[] {
  const s = Math.sin(rad / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(rad / 2)];
}

/** Rotation matrix of q (normalized implicitly), row-major 3×3 rows, in double. */
export function matrixRows(q: Q): number[][] {
  const [x, y, z, w] = normalize4(q);
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
}

/** Column-major 3×3 (m[c*3 + r]) of q, in double. */
export function matrixColumnMajor(q: Q): number[] {
  const R = matrixRows(q);
  const m: number[] = [];
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m.push(R[r][c]);
  return m;
}

/** Rotates v by q via the full sandwich q·(v, 0)·q⁻¹ in double. */
export function rotateSandwich(q: Q, v: Q): number[] {
  const inv = conj(q).map((c) => c / dot4(q, q));
  const r = hamilton(hamilton(q, [v[0], v[1], v[2], 0]), inv);
  return [r[0], r[1], r[2]];
}

/** Euler angles (radians) to a quaternion: the product of the axis quaternions in `order`, left to right. */
export function euler(x: number, y: number, z: number, order: string): number[] {
  const ax: Record<string, number[]> = {
    x: axisAngle([1, 0, 0], x),
    y: axisAngle([0, 1, 0], y),
    z: axisAngle([0, 0, 1], z),
  };
  return hamilton(hamilton(ax[order[0]], ax[order[1]]), ax[order[2]]);
}

/**
 * Angle (radians) between two 4-vectors on the unit sphere, robustly: 2·atan2(|â − b̂|, |â + b̂|).
 */
export function sphereAngle(a: Q, b: Q): number {
  const p = normalize4(a), q = normalize4(b);
  const d = [p[0] - q[0], p[1] - q[1], p[2] - q[2], p[3] - q[3]];
  const s = [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]];
  return 2 * Math.atan2(norm4(d), norm4(s));
}

/**
 * Textbook slerp q(t) = sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b on the shorter arc, in double,
 * with a and b normalized first and θ from {@link sphereAngle}.
 */
export function slerpRef(a: Q, b: Q, t: number): number[] {
  const p = normalize4(a);
  let q = normalize4(b);
  if (dot4(p, q) < 0) q = q.map((c) => -c);
  const theta = sphereAngle(p, q);
  if (theta === 0) return p.map((c, i) => (1 - t) * c + t * q[i]);
  const s = Math.sin(theta);
  const wa = Math.sin((1 - t) * theta) / s, wb = Math.sin(t * theta) / s;
  return p.map((c, i) => wa * c + wb * q[i]);
}

/** nlerp in double: normalize((1−t)a + t·(±b)) on the shorter arc. */
export function nlerpRef(a: Q, b: Q, t: number): number[] {
  const s = dot4(a, b) < 0 ? -1 : 1;
  return normalize4([0, 1, 2, 3].map((i) => (1 - t) * a[i] + t * s * b[i]));
}

/**
 * Distance of the 4-vector r from the plane through 0 spanned by a and b (Gram–Schmidt in double),
 * relative to |r|: 0 when r lies on the great circle through a and b.
 */
export function offPlane(r: Q, a: Q, b: Q): number {
  const e1 = normalize4(a);
  const bb = [0, 1, 2, 3].map((i) => b[i] - dot4(b, e1) * e1[i]);
  const lb = norm4(bb);
  const rr = [0, 1, 2, 3].map((i) => r[i] - dot4(r, e1) * e1[i]);
  if (lb > 0) {
    const e2 = bb.map((c) => c / lb);
    const d = dot4(rr, e2);
    for (let i = 0; i < 4; i++) rr[i] -= d * e2[i];
  }
  return norm4(rr) / norm4(r);
}

/** A uniformly distributed random unit 3-vector in double, from a source of standard normals. */
export function unit3(n: () => number): number[] {
  for (;;) {
    const v = [n(), n(), n()];
    const l = Math.hypot(v[0], v[1], v[2]);
    if (l > 1e-6) return v.map((c) => c / l);
  }
}
