/**
 * Oriented bounding boxes: a centre, three half extents and a rotation whose columns are the box's
 * unit axes (column-major 3×3). A point p is inside when |(p − center)·axis_i| ≤ halfExtents_i for
 * i = 0, 1, 2 (closed: a point on a face is inside).
 *
 * Free functions take structural types ({@link OBBLike}), so plain
 * `{ center: [..], halfExtents: [..], rotation: [..9] }` objects work; the {@link OBB} class (last in
 * this file) holds one `Float32Array` of 15. Storage is float32, arithmetic double; 4×4 matrices are
 * column-major with the translation in `m[12..14]`.
 *
 * The empty box (from `create()`, an empty point list or an empty AABB; any box with a negative
 * half extent counts as empty) has `halfExtents = −Infinity`: it contains no point, intersects
 * nothing, is missed by every ray, and its {@link corners} (it has none) are all written as its
 * centre, never NaN.
 *
 * @module raymath/obb
 */
import { checkNumbers } from '../core/validate.js';
import { formatMatrix, formatTuple, fromJSONNumbers, inspectable, jsonObject, toJSONNumbers, type JSONNumber } from '../core/serialize.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { AABBLike } from './aabb.js';
import type { RayLike } from './ray.js';
import { Vec3 } from '../core/vec3.js';
import { Mat3 } from '../core/mat3.js';

/** A box given by its centre, half extents and rotation (column-major 3×3; columns are the unit axes). */
export interface OBBLike {
  /** The centre point, 3 components. */
  center: ReadonlyNumArray;
  /** Half the box's size along each of its axes, 3 components (negative: empty). */
  halfExtents: ReadonlyNumArray;
  /** Column-major 3×3 whose columns are the box's unit axes. */
  rotation: ReadonlyNumArray;
}

/** A writable box (the `out` of the functions here). */
export interface MutableOBBLike {
  /** The centre point, 3 components. */
  center: NumArray;
  /** Half the box's size along each of its axes, 3 components. */
  halfExtents: NumArray;
  /** Column-major 3×3 whose columns are the box's unit axes. */
  rotation: NumArray;
}

/**
 * Slack of the nine edge-axis tests of {@link intersects} and {@link intersectsAABB}, relative to
 * `|t| + Σ halfExtents` of the pair (t: centre offset in the first box's frame). It is ≈ 90 double
 * roundoffs of the quantities the edge tests combine, so a degenerate edge axis (two edges parallel
 * to double precision, the cross product pure roundoff) can never report a false separation.
 */
export const SAT_EDGE_SLACK = 1e-14;

// Double roundoff and pbrt's γ(n) = n·u / (1 − n·u) (pbrt-v4 §6.8.1).
const UNIT_ROUNDOFF = 1.1102230246251565e-16;
const GAMMA6 = (6 * UNIT_ROUNDOFF) / (1 - 6 * UNIT_ROUNDOFF);
/**
 * Factor on every slab's far distance in {@link intersectRay}: `1 + 2·γ(6)` (= 1 + 1.3e-15). A box
 * frame coordinate is a 3-term dot product of exact float32 differences (≤ 3 roundings), the slab
 * distance adds a subtraction and a product by the reciprocal (3 more): near distances can come out
 * `(1 + γ(6))` too large and far ones `(1 − γ(6))` too small.
 */
export const OBB_RAY_FAR_PAD = 1 + 2 * GAMMA6;

/** A new empty box (an {@link OBB}: centre 0, identity rotation, half extents −Infinity), as `aabb.create`. */
export function create(): OBB {
  return makeEmpty(new OBB());
}

/** Sets `out` from a centre, half extents and rotation (column-major 3×3). Returns `out`. */
export function set<T extends MutableOBBLike>(out: T, center: ReadonlyNumArray, halfExtents: ReadonlyNumArray, rotation: ReadonlyNumArray): T {
  const c0 = center[0], c1 = center[1], c2 = center[2];
  const e0 = halfExtents[0], e1 = halfExtents[1], e2 = halfExtents[2];
  const r0 = rotation[0], r1 = rotation[1], r2 = rotation[2], r3 = rotation[3], r4 = rotation[4];
  const r5 = rotation[5], r6 = rotation[6], r7 = rotation[7], r8 = rotation[8];
  const c = out.center, e = out.halfExtents, r = out.rotation;
  c[0] = c0; c[1] = c1; c[2] = c2;
  e[0] = e0; e[1] = e1; e[2] = e2;
  r[0] = r0; r[1] = r1; r[2] = r2; r[3] = r3; r[4] = r4; r[5] = r5; r[6] = r6; r[7] = r7; r[8] = r8;
  return out;
}

/** Copies `o` into `out`. Returns `out`. */
export function copy<T extends MutableOBBLike>(out: T, o: OBBLike): T {
  return set(out, o.center, o.halfExtents, o.rotation);
}

/** Makes `out` the empty box: centre 0, identity rotation, half extents −Infinity. Returns `out`. */
export function makeEmpty<T extends MutableOBBLike>(out: T): T {
  const c = out.center, e = out.halfExtents, r = out.rotation;
  c[0] = 0; c[1] = 0; c[2] = 0;
  e[0] = -Infinity; e[1] = -Infinity; e[2] = -Infinity;
  r[0] = 1; r[1] = 0; r[2] = 0; r[3] = 0; r[4] = 1; r[5] = 0; r[6] = 0; r[7] = 0; r[8] = 1;
  return out;
}

/** True when the box contains no point (some half extent is negative, −Infinity for the empty box, or NaN). */
export function isEmpty(o: OBBLike): boolean {
  const e = o.halfExtents;
  return !(e[0] >= 0 && e[1] >= 0 && e[2] >= 0);
}

// ---------------------------------------------------------------------------------------------
// Separating-axis test

// overlapInFrameOfA's frame: B's centre in A's frame (t0, t1, t2) at 0..2, A's half extents (ea0, ea1, ea2) at 3..5.
const SAT_FRAME = /*@__PURE__*/ new Float64Array(6);

/**
 * The 15-axis separating-axis test with box B given in the frame of box A: column j of R
 * (`r0j, r1j, r2j` at `R[3j..]`) is B's axis j in A's coordinates, S (SAT_FRAME's layout) holds B's
 * centre minus A's centre in A's coordinates and A's half extents, `eb` B's half extents.
 * Used by {@link intersectsAABB}; {@link intersects} inlines the same body.
 * A NaN anywhere makes every test fail to separate: the result is then `true`.
 */
// Ericson, Real-Time Collision Detection (2005) §4.4.1; edge radii of B from the minors of R.
// keep in sync with src/geometry/obb.ts:intersects (its inlined copy of this body); checked bit for
// bit by test/geometry/obb.test.ts "the inlined SAT and overlapInFrameOfA agree bit for bit".
function overlapInFrameOfA(R: ReadonlyNumArray, S: Float64Array, eb: ReadonlyNumArray): boolean {
  const r00 = R[0], r10 = R[1], r20 = R[2], r01 = R[3], r11 = R[4], r21 = R[5], r02 = R[6], r12 = R[7], r22 = R[8];
  const t0 = S[0], t1 = S[1], t2 = S[2], ea0 = S[3], ea1 = S[4], ea2 = S[5], eb0 = eb[0], eb1 = eb[1], eb2 = eb[2];
  const q00 = r00 < 0 ? -r00 : r00, q01 = r01 < 0 ? -r01 : r01, q02 = r02 < 0 ? -r02 : r02;
  const q10 = r10 < 0 ? -r10 : r10, q11 = r11 < 0 ? -r11 : r11, q12 = r12 < 0 ? -r12 : r12;
  const q20 = r20 < 0 ? -r20 : r20, q21 = r21 < 0 ? -r21 : r21, q22 = r22 < 0 ? -r22 : r22;
  const u0 = t0 < 0 ? -t0 : t0, u1 = t1 < 0 ? -t1 : t1, u2 = t2 < 0 ? -t2 : t2;
  let d: number;

  // A's face axes
  if (u0 > ea0 + eb0 * q00 + eb1 * q01 + eb2 * q02) return false;
  if (u1 > ea1 + eb0 * q10 + eb1 * q11 + eb2 * q12) return false;
  if (u2 > ea2 + eb0 * q20 + eb1 * q21 + eb2 * q22) return false;
  // B's face axes
  d = t0 * r00 + t1 * r10 + t2 * r20;
  if ((d < 0 ? -d : d) > ea0 * q00 + ea1 * q10 + ea2 * q20 + eb0) return false;
  d = t0 * r01 + t1 * r11 + t2 * r21;
  if ((d < 0 ? -d : d) > ea0 * q01 + ea1 * q11 + ea2 * q21 + eb1) return false;
  d = t0 * r02 + t1 * r12 + t2 * r22;
  if ((d < 0 ? -d : d) > ea0 * q02 + ea1 * q12 + ea2 * q22 + eb2) return false;

  // Edge axes Ai × Bj. B's half-axis k projects onto Ai × Bj as a 2×2 minor of R, |m_il| (l the
  // third column index): Ericson's |R_il| equals it only when R is exactly orthonormal, and with
  // float32 axes the difference (~1e-7) exceeds the whole projection of nearly parallel edges.
  let x: number;
  x = r11 * r22 - r12 * r21; const m00 = x < 0 ? -x : x;
  x = r10 * r22 - r12 * r20; const m01 = x < 0 ? -x : x;
  x = r10 * r21 - r11 * r20; const m02 = x < 0 ? -x : x;
  x = r01 * r22 - r02 * r21; const m10 = x < 0 ? -x : x;
  x = r00 * r22 - r02 * r20; const m11 = x < 0 ? -x : x;
  x = r00 * r21 - r01 * r20; const m12 = x < 0 ? -x : x;
  x = r01 * r12 - r02 * r11; const m20 = x < 0 ? -x : x;
  x = r00 * r12 - r02 * r10; const m21 = x < 0 ? -x : x;
  x = r00 * r11 - r01 * r10; const m22 = x < 0 ? -x : x;
  // |Ai × Bj| = sin(angle) may be roundoff-small: a separation claim must beat the roundoff
  const slack = SAT_EDGE_SLACK * (u0 + u1 + u2 + ea0 + ea1 + ea2 + eb0 + eb1 + eb2);
  d = t2 * r10 - t1 * r20;
  if ((d < 0 ? -d : d) > ea1 * q20 + ea2 * q10 + eb1 * m02 + eb2 * m01 + slack) return false;
  d = t2 * r11 - t1 * r21;
  if ((d < 0 ? -d : d) > ea1 * q21 + ea2 * q11 + eb0 * m02 + eb2 * m00 + slack) return false;
  d = t2 * r12 - t1 * r22;
  if ((d < 0 ? -d : d) > ea1 * q22 + ea2 * q12 + eb0 * m01 + eb1 * m00 + slack) return false;
  d = t0 * r20 - t2 * r00;
  if ((d < 0 ? -d : d) > ea0 * q20 + ea2 * q00 + eb1 * m12 + eb2 * m11 + slack) return false;
  d = t0 * r21 - t2 * r01;
  if ((d < 0 ? -d : d) > ea0 * q21 + ea2 * q01 + eb0 * m12 + eb2 * m10 + slack) return false;
  d = t0 * r22 - t2 * r02;
  if ((d < 0 ? -d : d) > ea0 * q22 + ea2 * q02 + eb0 * m11 + eb1 * m10 + slack) return false;
  d = t1 * r00 - t0 * r10;
  if ((d < 0 ? -d : d) > ea0 * q10 + ea1 * q00 + eb1 * m22 + eb2 * m21 + slack) return false;
  d = t1 * r01 - t0 * r11;
  if ((d < 0 ? -d : d) > ea0 * q11 + ea1 * q01 + eb0 * m22 + eb2 * m20 + slack) return false;
  d = t1 * r02 - t0 * r12;
  if ((d < 0 ? -d : d) > ea0 * q12 + ea1 * q02 + eb0 * m21 + eb1 * m20 + slack) return false;
  return true;
}

/**
 * True when the two closed boxes overlap (touching counts), by the full 15-axis separating-axis test
 * (Ericson, Real-Time Collision Detection §4.4.1), computed in double in a's frame and robust for
 * float32 axes that are almost parallel: the edge axes use the exact projection of B's stored axes,
 * with a slack of {@link SAT_EDGE_SLACK}. Pairs whose gap or depth is within float32 rounding of their
 * size may go either way (docs/obb.md). Assumes unit orthogonal axes (either handedness). An empty
 * box intersects nothing; a NaN centre or axis gives `true` (a NaN half extent counts as empty).
 */
export function intersects(a: OBBLike, b: OBBLike): boolean {
  const ma = a.rotation, mb = b.rotation, ca = a.center, cb = b.center, ha = a.halfExtents, hb = b.halfExtents;
  // −∞ half extents would meet 0 entries of R as NaN on every axis and never separate
  if (!(ha[0] >= 0 && ha[1] >= 0 && ha[2] >= 0 && hb[0] >= 0 && hb[1] >= 0 && hb[2] >= 0)) return false;
  const a00 = ma[0], a01 = ma[1], a02 = ma[2], a10 = ma[3], a11 = ma[4], a12 = ma[5], a20 = ma[6], a21 = ma[7], a22 = ma[8];
  const b00 = mb[0], b01 = mb[1], b02 = mb[2], b10 = mb[3], b11 = mb[4], b12 = mb[5], b20 = mb[6], b21 = mb[7], b22 = mb[8];
  const dx = cb[0] - ca[0], dy = cb[1] - ca[1], dz = cb[2] - ca[2];
  const ea0 = ha[0], ea1 = ha[1], ea2 = ha[2], eb0 = hb[0], eb1 = hb[1], eb2 = hb[2];
  // R_ij = A_i · B_j (A_i = column i of a's rotation, stored as a_i0, a_i1, a_i2); t = Aᵀ(cb − ca).
  // The rest is overlapInFrameOfA, inlined: a call with 18 doubles costs more than the test (bench
  // family obb). keep in sync with src/geometry/obb.ts:overlapInFrameOfA; checked bit for bit by
  // test/geometry/obb.test.ts "the inlined SAT and overlapInFrameOfA agree bit for bit".
  const r00 = a00 * b00 + a01 * b01 + a02 * b02, r10 = a10 * b00 + a11 * b01 + a12 * b02, r20 = a20 * b00 + a21 * b01 + a22 * b02;
  const r01 = a00 * b10 + a01 * b11 + a02 * b12, r11 = a10 * b10 + a11 * b11 + a12 * b12, r21 = a20 * b10 + a21 * b11 + a22 * b12;
  const r02 = a00 * b20 + a01 * b21 + a02 * b22, r12 = a10 * b20 + a11 * b21 + a12 * b22, r22 = a20 * b20 + a21 * b21 + a22 * b22;
  const t0 = dx * a00 + dy * a01 + dz * a02, t1 = dx * a10 + dy * a11 + dz * a12, t2 = dx * a20 + dy * a21 + dz * a22;
  const q00 = r00 < 0 ? -r00 : r00, q01 = r01 < 0 ? -r01 : r01, q02 = r02 < 0 ? -r02 : r02;
  const q10 = r10 < 0 ? -r10 : r10, q11 = r11 < 0 ? -r11 : r11, q12 = r12 < 0 ? -r12 : r12;
  const q20 = r20 < 0 ? -r20 : r20, q21 = r21 < 0 ? -r21 : r21, q22 = r22 < 0 ? -r22 : r22;
  const u0 = t0 < 0 ? -t0 : t0, u1 = t1 < 0 ? -t1 : t1, u2 = t2 < 0 ? -t2 : t2;
  let d: number;

  // A's face axes
  if (u0 > ea0 + eb0 * q00 + eb1 * q01 + eb2 * q02) return false;
  if (u1 > ea1 + eb0 * q10 + eb1 * q11 + eb2 * q12) return false;
  if (u2 > ea2 + eb0 * q20 + eb1 * q21 + eb2 * q22) return false;
  // B's face axes
  d = t0 * r00 + t1 * r10 + t2 * r20;
  if ((d < 0 ? -d : d) > ea0 * q00 + ea1 * q10 + ea2 * q20 + eb0) return false;
  d = t0 * r01 + t1 * r11 + t2 * r21;
  if ((d < 0 ? -d : d) > ea0 * q01 + ea1 * q11 + ea2 * q21 + eb1) return false;
  d = t0 * r02 + t1 * r12 + t2 * r22;
  if ((d < 0 ? -d : d) > ea0 * q02 + ea1 * q12 + ea2 * q22 + eb2) return false;

  // Edge axes Ai × Bj. B's half-axis k projects onto Ai × Bj as a 2×2 minor of R, |m_il| (l the
  // third column index): Ericson's |R_il| equals it only when R is exactly orthonormal, and with
  // float32 axes the difference (~1e-7) exceeds the whole projection of nearly parallel edges.
  let x: number;
  x = r11 * r22 - r12 * r21; const m00 = x < 0 ? -x : x;
  x = r10 * r22 - r12 * r20; const m01 = x < 0 ? -x : x;
  x = r10 * r21 - r11 * r20; const m02 = x < 0 ? -x : x;
  x = r01 * r22 - r02 * r21; const m10 = x < 0 ? -x : x;
  x = r00 * r22 - r02 * r20; const m11 = x < 0 ? -x : x;
  x = r00 * r21 - r01 * r20; const m12 = x < 0 ? -x : x;
  x = r01 * r12 - r02 * r11; const m20 = x < 0 ? -x : x;
  x = r00 * r12 - r02 * r10; const m21 = x < 0 ? -x : x;
  x = r00 * r11 - r01 * r10; const m22 = x < 0 ? -x : x;
  // |Ai × Bj| = sin(angle) may be roundoff-small: a separation claim must beat the roundoff
  const slack = SAT_EDGE_SLACK * (u0 + u1 + u2 + ea0 + ea1 + ea2 + eb0 + eb1 + eb2);
  d = t2 * r10 - t1 * r20;
  if ((d < 0 ? -d : d) > ea1 * q20 + ea2 * q10 + eb1 * m02 + eb2 * m01 + slack) return false;
  d = t2 * r11 - t1 * r21;
  if ((d < 0 ? -d : d) > ea1 * q21 + ea2 * q11 + eb0 * m02 + eb2 * m00 + slack) return false;
  d = t2 * r12 - t1 * r22;
  if ((d < 0 ? -d : d) > ea1 * q22 + ea2 * q12 + eb0 * m01 + eb1 * m00 + slack) return false;
  d = t0 * r20 - t2 * r00;
  if ((d < 0 ? -d : d) > ea0 * q20 + ea2 * q00 + eb1 * m12 + eb2 * m11 + slack) return false;
  d = t0 * r21 - t2 * r01;
  if ((d < 0 ? -d : d) > ea0 * q21 + ea2 * q01 + eb0 * m12 + eb2 * m10 + slack) return false;
  d = t0 * r22 - t2 * r02;
  if ((d < 0 ? -d : d) > ea0 * q22 + ea2 * q02 + eb0 * m11 + eb1 * m10 + slack) return false;
  d = t1 * r00 - t0 * r10;
  if ((d < 0 ? -d : d) > ea0 * q10 + ea1 * q00 + eb1 * m22 + eb2 * m21 + slack) return false;
  d = t1 * r01 - t0 * r11;
  if ((d < 0 ? -d : d) > ea0 * q11 + ea1 * q01 + eb0 * m22 + eb2 * m20 + slack) return false;
  d = t1 * r02 - t0 * r12;
  if ((d < 0 ? -d : d) > ea0 * q12 + ea1 * q02 + eb0 * m21 + eb1 * m20 + slack) return false;
  return true;
}

/**
 * True when the box `o` and the axis-aligned box `box` overlap (closed; touching counts): the
 * same robust 15-axis test as {@link intersects}, with the AABB as the first box (identity axes),
 * and the same margin. An empty AABB (min > max on some axis) or an empty OBB intersects nothing.
 */
export function intersectsAABB(o: OBBLike, box: AABBLike): boolean {
  const lo = box.min, hi = box.max, m = o.rotation, c = o.center, h = o.halfExtents;
  const x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
  if (!(x0 <= x1 && y0 <= y1 && z0 <= z1)) return false;
  if (!(h[0] >= 0 && h[1] >= 0 && h[2] >= 0)) return false;
  const S = SAT_FRAME;
  S[0] = c[0] - 0.5 * (x0 + x1); S[1] = c[1] - 0.5 * (y0 + y1); S[2] = c[2] - 0.5 * (z0 + z1);
  S[3] = 0.5 * (x1 - x0); S[4] = 0.5 * (y1 - y0); S[5] = 0.5 * (z1 - z0);
  return overlapInFrameOfA(m, S, h);
}

// ---------------------------------------------------------------------------------------------
// Points and rays

/**
 * True when the point `p` is inside the closed box: |(p − center)·axis_i| ≤ halfExtents_i for
 * every axis, computed in double from the stored values. Assumes unit orthogonal axes.
 * A NaN coordinate, or the empty box, gives `false`.
 */
export function containsPoint(o: OBBLike, p: ReadonlyNumArray): boolean {
  const m = o.rotation, c = o.center, e = o.halfExtents;
  const dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
  const x = dx * m[0] + dy * m[1] + dz * m[2];
  const y = dx * m[3] + dy * m[4] + dz * m[5];
  const z = dx * m[6] + dy * m[7] + dz * m[8];
  return (x < 0 ? -x : x) <= e[0] && (y < 0 ? -y : y) <= e[1] && (z < 0 ? -z : z) <= e[2];
}

/**
 * The point of the closed box nearest to `p`, written to `out` (may alias `p`); `p` itself when it
 * is inside. Clamps the box-frame coordinates of `p` to the half extents (Ericson, Real-Time
 * Collision Detection §5.1.4). Assumes unit orthogonal axes. The empty box has no points: it gives
 * its centre (never NaN). Returns `out`.
 */
export function closestPoint<T extends NumArray>(out: T, o: OBBLike, p: ReadonlyNumArray): T {
  const m = o.rotation, c = o.center, e = o.halfExtents;
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
  let e0 = e[0], e1 = e[1], e2 = e[2];
  const cx = c[0], cy = c[1], cz = c[2];
  if (!(e0 >= 0 && e1 >= 0 && e2 >= 0)) e0 = e1 = e2 = 0;
  const dx = p[0] - cx, dy = p[1] - cy, dz = p[2] - cz;
  let x = dx * m0 + dy * m1 + dz * m2;
  let y = dx * m3 + dy * m4 + dz * m5;
  let z = dx * m6 + dy * m7 + dz * m8;
  x = x > e0 ? e0 : x < -e0 ? -e0 : x;
  y = y > e1 ? e1 : y < -e1 ? -e1 : y;
  z = z > e2 ? e2 : z < -e2 ? -e2 : z;
  out[0] = cx + m0 * x + m3 * y + m6 * z;
  out[1] = cy + m1 * x + m4 * y + m7 * z;
  out[2] = cz + m2 * x + m5 * y + m8 * z;
  return out;
}

/**
 * Distance along the ray to where it enters the closed box: the smallest `t` in `[0, ray.tMax]` with
 * `origin + t·direction` in the box (units of `direction`), `0` when the origin is inside or on a face,
 * `Infinity` on a miss. A slab test on the box's axes (no 4×4 inverse), far distances padded by
 * {@link OBB_RAY_FAR_PAD}; rays within float32 rounding of an edge may go either way (docs/obb.md).
 * Assumes unit orthogonal axes. NaN input, a negative `tMax` or the empty box is a miss.
 * @returns the entry distance in `[0, ray.tMax]`, or `Infinity` on a miss (never NaN)
 */
export function intersectRay(o: OBBLike, ray: RayLike): number {
  const m = o.rotation, c = o.center, e = o.halfExtents, p = ray.origin, v = ray.direction;
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
  const px = p[0] - c[0], py = p[1] - c[1], pz = p[2] - c[2];
  const vx = v[0], vy = v[1], vz = v[2];
  const ox = px * m0 + py * m1 + pz * m2;
  const oy = px * m3 + py * m4 + pz * m5;
  const oz = px * m6 + py * m7 + pz * m8;
  // `+ 0` turns −0 into +0: a zero component gives +Infinity
  const ix = 1 / (vx * m0 + vy * m1 + vz * m2 + 0);
  const iy = 1 / (vx * m3 + vy * m4 + vz * m5 + 0);
  const iz = 1 / (vx * m6 + vy * m7 + vz * m8 + 0);
  const s = ox + oy + oz + ix + iy + iz;
  if (s !== s) return Infinity;
  const e0 = e[0], e1 = e[1], e2 = e[2];
  let t0 = 0, t1 = ray.tMax, tn: number, tf: number;
  if (ix >= 0) { tn = (-e0 - ox) * ix; tf = (e0 - ox) * ix; }
  else { tn = (e0 - ox) * ix; tf = (-e0 - ox) * ix; }
  tf *= OBB_RAY_FAR_PAD;
  // NaN (0·Infinity: origin on the slab plane, direction along it) fails both comparisons
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  if (iy >= 0) { tn = (-e1 - oy) * iy; tf = (e1 - oy) * iy; }
  else { tn = (e1 - oy) * iy; tf = (-e1 - oy) * iy; }
  tf *= OBB_RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  if (iz >= 0) { tn = (-e2 - oz) * iz; tf = (e2 - oz) * iz; }
  else { tn = (e2 - oz) * iz; tf = (-e2 - oz) * iz; }
  tf *= OBB_RAY_FAR_PAD;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  // also false when tMax is NaN (t1 then stays NaN)
  return t0 <= t1 ? t0 : Infinity;
}

/**
 * The eight corners of the box, packed into `out[0..23]` (`x0, y0, z0, x1, …`). Corner k is
 * `center + s0·e0·axis0 + s1·e1·axis1 + s2·e2·axis2` with `s_i = +1` when bit i of k is set and
 * `−1` otherwise (corner 0 is the (−,−,−) one, corner 7 the (+,+,+) one). The empty box (a
 * negative half extent) has no corners: all eight are written as its centre, never NaN. Returns `out`.
 */
export function corners<T extends NumArray>(out: T, o: OBBLike): T {
  const m = o.rotation, c = o.center, e = o.halfExtents;
  let e0 = e[0], e1 = e[1], e2 = e[2];
  const cx = c[0], cy = c[1], cz = c[2];
  if (!(e0 >= 0 && e1 >= 0 && e2 >= 0)) e0 = e1 = e2 = 0;
  const ux = m[0] * e0, uy = m[1] * e0, uz = m[2] * e0;
  const vx = m[3] * e1, vy = m[4] * e1, vz = m[5] * e1;
  const wx = m[6] * e2, wy = m[7] * e2, wz = m[8] * e2;
  // centre − w ± v, centre + w ± v, then ± u
  const ax = cx - wx - vx, ay = cy - wy - vy, az = cz - wz - vz; // − v − w
  const bx = cx - wx + vx, by = cy - wy + vy, bz = cz - wz + vz; // + v − w
  const gx = cx + wx - vx, gy = cy + wy - vy, gz = cz + wz - vz; // − v + w
  const hx = cx + wx + vx, hy = cy + wy + vy, hz = cz + wz + vz; // + v + w
  out[0] = ax - ux; out[1] = ay - uy; out[2] = az - uz;
  out[3] = ax + ux; out[4] = ay + uy; out[5] = az + uz;
  out[6] = bx - ux; out[7] = by - uy; out[8] = bz - uz;
  out[9] = bx + ux; out[10] = by + uy; out[11] = bz + uz;
  out[12] = gx - ux; out[13] = gy - uy; out[14] = gz - uz;
  out[15] = gx + ux; out[16] = gy + uy; out[17] = gz + uz;
  out[18] = hx - ux; out[19] = hy - uy; out[20] = hz - uz;
  out[21] = hx + ux; out[22] = hy + uy; out[23] = hz + uz;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Building and transforming boxes

// boundParallelepiped's input: centre (cx, cy, cz) at 0..2, edge vectors w0, w1, w2 (wi0, wi1, wi2)
// at 3..11, half extents e0, e1, e2 at 12..14; in double.
const PARALLELEPIPED = /*@__PURE__*/ new Float64Array(15);

/**
 * Writes to `out` the box that bounds the parallelepiped `center + Σ s_i·e_i·w_i` (|s_i| ≤ 1):
 * axes by Gram–Schmidt of the w_i (axis 0 along w0, axis 1 in the plane of w0 and w1, axis 2 their
 * cross product, so the rotation is proper: a reflection in the w_i is folded into the axes), half
 * extent j the support of the parallelepiped along axis j, `Σ_i e_i·|w_i·axis_j|`. Exact when the
 * w_i are orthogonal (rotation and scale); a bound under shear. Collapsed w_i (a singular matrix)
 * fall back to the next usable one, then to any perpendicular. The input is in `P` (PARALLELEPIPED's layout).
 */
function boundParallelepiped<T extends MutableOBBLike>(out: T, P: Float64Array): T {
  const cx = P[0], cy = P[1], cz = P[2], e0 = P[12], e1 = P[13], e2 = P[14];
  const w00 = P[3], w01 = P[4], w02 = P[5], w10 = P[6], w11 = P[7], w12 = P[8], w20 = P[9], w21 = P[10], w22 = P[11];
  const n0 = w00 * w00 + w01 * w01 + w02 * w02;
  const n1 = w10 * w10 + w11 * w11 + w12 * w12;
  const n2 = w20 * w20 + w21 * w21 + w22 * w22;
  const big = n0 > n1 ? (n0 > n2 ? n0 : n2) : n1 > n2 ? n1 : n2;
  // vectors shorter than this (relative to the longest) count as collapsed
  const tiny = big * 1e-28;
  let ax: number, ay: number, az: number, l: number;
  if (n0 > tiny) { l = 1 / Math.sqrt(n0); ax = w00 * l; ay = w01 * l; az = w02 * l; }
  else if (n1 > tiny) { l = 1 / Math.sqrt(n1); ax = w10 * l; ay = w11 * l; az = w12 * l; }
  else if (n2 > tiny) { l = 1 / Math.sqrt(n2); ax = w20 * l; ay = w21 * l; az = w22 * l; }
  else { ax = 1; ay = 0; az = 0; }
  // second axis: w1 (or w2, or w0) minus its component along the first, if that is not roundoff
  let bx = 0, by = 0, bz = 0, k: number, r: number;
  let found = false;
  for (let i = 0; i < 3 && !found; i++) {
    const x = i === 0 ? w10 : i === 1 ? w20 : w00;
    const y = i === 0 ? w11 : i === 1 ? w21 : w01;
    const z = i === 0 ? w12 : i === 1 ? w22 : w02;
    const n = i === 0 ? n1 : i === 1 ? n2 : n0;
    if (!(n > tiny)) continue;
    k = x * ax + y * ay + z * az;
    bx = x - k * ax; by = y - k * ay; bz = z - k * az;
    r = bx * bx + by * by + bz * bz;
    // less than 1e-7 of the vector left: its direction would be roundoff
    if (r > n * 1e-14) found = true;
  }
  if (!found) {
    // any perpendicular: the world axis least aligned with the first axis, orthogonalized
    const fx = ax < 0 ? -ax : ax, fy = ay < 0 ? -ay : ay, fz = az < 0 ? -az : az;
    const px = fx <= fy && fx <= fz ? 1 : 0, py = px === 0 && fy <= fz ? 1 : 0, pz = 1 - px - py;
    k = px * ax + py * ay + pz * az;
    bx = px - k * ax; by = py - k * ay; bz = pz - k * az;
  }
  // normalize, then orthogonalize once more (twice is enough) and normalize again
  l = 1 / Math.sqrt(bx * bx + by * by + bz * bz);
  bx *= l; by *= l; bz *= l;
  k = bx * ax + by * ay + bz * az;
  bx -= k * ax; by -= k * ay; bz -= k * az;
  l = 1 / Math.sqrt(bx * bx + by * by + bz * bz);
  bx *= l; by *= l; bz *= l;
  const gx = ay * bz - az * by, gy = az * bx - ax * bz, gz = ax * by - ay * bx;

  let d: number;
  let h0 = 0, h1 = 0, h2 = 0;
  d = w00 * ax + w01 * ay + w02 * az; h0 += e0 * (d < 0 ? -d : d);
  d = w10 * ax + w11 * ay + w12 * az; h0 += e1 * (d < 0 ? -d : d);
  d = w20 * ax + w21 * ay + w22 * az; h0 += e2 * (d < 0 ? -d : d);
  d = w00 * bx + w01 * by + w02 * bz; h1 += e0 * (d < 0 ? -d : d);
  d = w10 * bx + w11 * by + w12 * bz; h1 += e1 * (d < 0 ? -d : d);
  d = w20 * bx + w21 * by + w22 * bz; h1 += e2 * (d < 0 ? -d : d);
  d = w00 * gx + w01 * gy + w02 * gz; h2 += e0 * (d < 0 ? -d : d);
  d = w10 * gx + w11 * gy + w12 * gz; h2 += e1 * (d < 0 ? -d : d);
  d = w20 * gx + w21 * gy + w22 * gz; h2 += e2 * (d < 0 ? -d : d);

  const c = out.center, h = out.halfExtents, rot = out.rotation;
  c[0] = cx; c[1] = cy; c[2] = cz;
  h[0] = h0; h[1] = h1; h[2] = h2;
  rot[0] = ax; rot[1] = ay; rot[2] = az;
  rot[3] = bx; rot[4] = by; rot[5] = bz;
  rot[6] = gx; rot[7] = gy; rot[8] = gz;
  return out;
}

/**
 * The box `o` mapped by the affine 4×4 matrix `m` (column-major; last row ignored), written to `out`
 * (may alias `o`). The centre maps as a point; the axes are re-orthonormalized by Gram–Schmidt
 * (det = +1, a mirror folded into the axes) and the half extents are the transformed box's
 * projections on them: exact for rotation, scale and mirror, a containing box under shear. A singular
 * `m` gives a flat box, never NaN; the empty box stays empty (docs/obb.md).
 * @returns `out`
 */
export function transform<T extends MutableOBBLike>(out: T, o: OBBLike, m: ReadonlyNumArray): T {
  const r = o.rotation, c = o.center, e = o.halfExtents;
  const e0 = e[0], e1 = e[1], e2 = e[2];
  if (!(e0 >= 0 && e1 >= 0 && e2 >= 0)) return makeEmpty(out);
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  const x = c[0], y = c[1], z = c[2];
  const r0 = r[0], r1 = r[1], r2 = r[2], r3 = r[3], r4 = r[4], r5 = r[5], r6 = r[6], r7 = r[7], r8 = r[8];
  const P = PARALLELEPIPED;
  P[0] = m0 * x + m4 * y + m8 * z + m[12]; P[1] = m1 * x + m5 * y + m9 * z + m[13]; P[2] = m2 * x + m6 * y + m10 * z + m[14];
  P[3] = m0 * r0 + m4 * r1 + m8 * r2; P[4] = m1 * r0 + m5 * r1 + m9 * r2; P[5] = m2 * r0 + m6 * r1 + m10 * r2;
  P[6] = m0 * r3 + m4 * r4 + m8 * r5; P[7] = m1 * r3 + m5 * r4 + m9 * r5; P[8] = m2 * r3 + m6 * r4 + m10 * r5;
  P[9] = m0 * r6 + m4 * r7 + m8 * r8; P[10] = m1 * r6 + m5 * r7 + m9 * r8; P[11] = m2 * r6 + m6 * r7 + m10 * r8;
  P[12] = e0; P[13] = e1; P[14] = e2;
  return boundParallelepiped(out, P);
}

/**
 * The oriented box of the axis-aligned `box` mapped by the affine 4×4 matrix `m` (column-major;
 * identity when omitted), written to `out`: centre `M·center + t`, axes and half extents as in
 * {@link transform} (proper rotation under mirrors, a containing box under shear). An empty AABB
 * gives the empty OBB. Assumes a finite box and an affine `m` (its last row is ignored). Returns `out`.
 */
export function fromAABB<T extends MutableOBBLike>(out: T, box: AABBLike, m?: ReadonlyNumArray): T {
  const lo = box.min, hi = box.max;
  const x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
  if (!(x0 <= x1 && y0 <= y1 && z0 <= z1)) return makeEmpty(out);
  const x = 0.5 * (x0 + x1), y = 0.5 * (y0 + y1), z = 0.5 * (z0 + z1);
  const e0 = 0.5 * (x1 - x0), e1 = 0.5 * (y1 - y0), e2 = 0.5 * (z1 - z0);
  if (m === undefined) {
    const c = out.center, h = out.halfExtents, r = out.rotation;
    c[0] = x; c[1] = y; c[2] = z;
    h[0] = e0; h[1] = e1; h[2] = e2;
    r[0] = 1; r[1] = 0; r[2] = 0; r[3] = 0; r[4] = 1; r[5] = 0; r[6] = 0; r[7] = 0; r[8] = 1;
    return out;
  }
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  const P = PARALLELEPIPED;
  P[0] = m0 * x + m4 * y + m8 * z + m[12]; P[1] = m1 * x + m5 * y + m9 * z + m[13]; P[2] = m2 * x + m6 * y + m10 * z + m[14];
  P[3] = m0; P[4] = m1; P[5] = m2; P[6] = m4; P[7] = m5; P[8] = m6; P[9] = m8; P[10] = m9; P[11] = m10;
  P[12] = e0; P[13] = e1; P[14] = e2;
  return boundParallelepiped(out, P);
}

// Jacobi scratch: the symmetric matrix (row-major 3×3) and its eigenvectors (columns), in double.
const jacobiA = /*@__PURE__*/ new Float64Array(9);
const jacobiV = /*@__PURE__*/ new Float64Array(9);

/**
 * Eigen-decomposition of the symmetric 3×3 in `jacobiA` by cyclic Jacobi rotations, in double:
 * the eigenvalues end on its diagonal, the eigenvectors in the columns of `jacobiV`.
 */
// Golub & Van Loan, Matrix Computations (4th ed.) §8.5.2, cyclic Jacobi with Rutishauser's stable rotation.
function jacobiEigen(): void {
  const A = jacobiA, V = jacobiV;
  V[0] = 1; V[1] = 0; V[2] = 0; V[3] = 0; V[4] = 1; V[5] = 0; V[6] = 0; V[7] = 0; V[8] = 1;
  for (let sweep = 0; sweep < 50; sweep++) {
    const off = A[1] * A[1] + A[2] * A[2] + A[5] * A[5];
    const diag = A[0] * A[0] + A[4] * A[4] + A[8] * A[8];
    if (!(off > diag * 1e-36)) return; // also stops on NaN
    for (let pq = 0; pq < 3; pq++) {
      const p = pq === 2 ? 1 : 0, q = pq === 0 ? 1 : 2;
      const apq = A[3 * p + q];
      if (apq === 0) continue;
      const app = A[4 * p], aqq = A[4 * q];
      const theta = (aqq - app) / (2 * apq);
      const t = (theta >= 0 ? 1 : -1) / ((theta < 0 ? -theta : theta) + Math.sqrt(theta * theta + 1));
      const cs = 1 / Math.sqrt(t * t + 1), sn = t * cs;
      // A ← Jᵀ A J with J the rotation in the (p, q) plane
      for (let k = 0; k < 3; k++) {
        const akp = A[3 * k + p], akq = A[3 * k + q];
        A[3 * k + p] = cs * akp - sn * akq;
        A[3 * k + q] = sn * akp + cs * akq;
      }
      for (let k = 0; k < 3; k++) {
        const apk = A[3 * p + k], aqk = A[3 * q + k];
        A[3 * p + k] = cs * apk - sn * aqk;
        A[3 * q + k] = sn * apk + cs * aqk;
      }
      for (let k = 0; k < 3; k++) {
        const vkp = V[3 * k + p], vkq = V[3 * k + q];
        V[3 * k + p] = cs * vkp - sn * vkq;
        V[3 * k + q] = sn * vkp + cs * vkq;
      }
    }
  }
}

/** The float32 value at or above x ≥ 0 when `out` rounds to float32 (x itself for double storage). */
function storeAtLeast(out: NumArray, i: number, x: number): void {
  out[i] = x;
  if (out[i] < x) out[i] = x + x * 1.1920928955078125e-7 + 1.401298464324817e-45;
}

/**
 * A box containing every point of the packed list `points` (`[x0, y0, z0, x1, …]`; a trailing
 * partial point is ignored), oriented by principal component analysis (axes by decreasing variance,
 * det = +1). `containsPoint(out, p)` is true for every input point (extents rounded up on store). No
 * points gives the empty box; one point a box of size 0. Assumes finite coordinates.
 * Ericson, Real-Time Collision Detection §4.4.3 (docs/obb.md).
 * @returns `out`
 */
// Principal axes: Gottschalk, Lin & Manocha, "OBBTree" (SIGGRAPH 1996), point-covariance variant.
export function fromPoints<T extends MutableOBBLike>(out: T, points: ReadonlyNumArray): T {
  const n = Math.floor(points.length / 3);
  if (n === 0) return makeEmpty(out);
  let mx = 0, my = 0, mz = 0;
  for (let i = 0; i < 3 * n; i += 3) { mx += points[i]; my += points[i + 1]; mz += points[i + 2]; }
  mx /= n; my /= n; mz /= n;
  let cxx = 0, cxy = 0, cxz = 0, cyy = 0, cyz = 0, czz = 0;
  for (let i = 0; i < 3 * n; i += 3) {
    const x = points[i] - mx, y = points[i + 1] - my, z = points[i + 2] - mz;
    cxx += x * x; cxy += x * y; cxz += x * z; cyy += y * y; cyz += y * z; czz += z * z;
  }
  const A = jacobiA, V = jacobiV;
  A[0] = cxx; A[1] = cxy; A[2] = cxz; A[3] = cxy; A[4] = cyy; A[5] = cyz; A[6] = cxz; A[7] = cyz; A[8] = czz;
  jacobiEigen();
  // order the eigenvectors by decreasing eigenvalue (i0 largest, i2 smallest)
  let i0 = 0, i1 = 1, i2 = 2, tmp: number;
  if (A[4 * i0] < A[4 * i1]) { tmp = i0; i0 = i1; i1 = tmp; }
  if (A[4 * i1] < A[4 * i2]) { tmp = i1; i1 = i2; i2 = tmp; }
  if (A[4 * i0] < A[4 * i1]) { tmp = i0; i0 = i1; i1 = tmp; }
  const ax = V[i0], ay = V[3 + i0], az = V[6 + i0];
  const bx = V[i1], by = V[3 + i1], bz = V[6 + i1];
  // the third axis as a cross product makes the rotation proper (det = +1) and orthonormal to roundoff
  const gx = ay * bz - az * by, gy = az * bx - ax * bz, gz = ax * by - ay * bx;
  const rot = out.rotation;
  rot[0] = ax; rot[1] = ay; rot[2] = az; rot[3] = bx; rot[4] = by; rot[5] = bz; rot[6] = gx; rot[7] = gy; rot[8] = gz;
  // the stored (possibly rounded) axes define the box from here on
  const r0 = rot[0], r1 = rot[1], r2 = rot[2], r3 = rot[3], r4 = rot[4], r5 = rot[5], r6 = rot[6], r7 = rot[7], r8 = rot[8];
  let lo0 = Infinity, lo1 = Infinity, lo2 = Infinity, hi0 = -Infinity, hi1 = -Infinity, hi2 = -Infinity;
  for (let i = 0; i < 3 * n; i += 3) {
    const x = points[i] - mx, y = points[i + 1] - my, z = points[i + 2] - mz;
    const u = x * r0 + y * r1 + z * r2, v = x * r3 + y * r4 + z * r5, w = x * r6 + y * r7 + z * r8;
    if (u < lo0) lo0 = u;
    if (u > hi0) hi0 = u;
    if (v < lo1) lo1 = v;
    if (v > hi1) hi1 = v;
    if (w < lo2) lo2 = w;
    if (w > hi2) hi2 = w;
  }
  const s0 = 0.5 * (lo0 + hi0), s1 = 0.5 * (lo1 + hi1), s2 = 0.5 * (lo2 + hi2);
  const c = out.center;
  c[0] = mx + r0 * s0 + r3 * s1 + r6 * s2;
  c[1] = my + r1 * s0 + r4 * s1 + r7 * s2;
  c[2] = mz + r2 * s0 + r5 * s1 + r8 * s2;
  // half extents from the stored centre, computed exactly as containsPoint does
  const cx = c[0], cy = c[1], cz = c[2];
  let h0 = 0, h1 = 0, h2 = 0;
  for (let i = 0; i < 3 * n; i += 3) {
    const x = points[i] - cx, y = points[i + 1] - cy, z = points[i + 2] - cz;
    let u = x * r0 + y * r1 + z * r2, v = x * r3 + y * r4 + z * r5, w = x * r6 + y * r7 + z * r8;
    u = u < 0 ? -u : u; v = v < 0 ? -v : v; w = w < 0 ? -w : w;
    if (u > h0) h0 = u;
    if (v > h1) h1 = v;
    if (w > h2) h2 = w;
  }
  const h = out.halfExtents;
  storeAtLeast(h, 0, h0);
  storeAtLeast(h, 1, h1);
  storeAtLeast(h, 2, h2);
  return out;
}


// ---------------------------------------------------------------------------------------------
// Argument checks of the factories (cold path)

/** Validates an AABB argument of a factory: `min` and `max` of 3 numbers each (±Infinity allowed). */
function checkBox(box: unknown, where: string): void {
  if (box === null || typeof box !== 'object') throw new TypeError(`${where}: box must be { min, max }, got ${box === null ? 'null' : typeof box}`);
  const b = box as { min?: unknown; max?: unknown };
  checkNumbers(b.min, 3, where, 'box.min', true);
  checkNumbers(b.max, 3, where, 'box.max', true);
}

/** `OBB { center: Vec3(…), halfExtents: Vec3(…), rotation: Mat3(…) }` in Node's `util.inspect`. */
function inspectOBB(this: OBB): string {
  const d = this.data;
  const rotation = formatMatrix('Mat3', d.subarray(6, 15), 3, 3);
  return `OBB { center: ${formatTuple('Vec3', d, 0, 3)}, halfExtents: ${formatTuple('Vec3', d, 3, 3)}, rotation: ${rotation} }`;
}

/**
 * An oriented box stored in one `Float32Array` of 15: centre (3), half extents (3), rotation (9,
 * column-major, columns are the unit axes). `obb.center` and `obb.halfExtents` are {@link Vec3} views
 * of it, `obb.rotation` a {@link Mat3} view. `new OBB(center = (0,0,0), halfExtents = (0,0,0),
 * rotation = identity)` copies its arguments (input rules: docs/conventions.md); the rotation is
 * stored as given. `obb.create()` is the empty box. Methods forward to the free functions above.
 */
export class OBB extends /*@__PURE__*/ inspectable<OBB>(inspectOBB) {
  /** The fifteen stored floats: `center.xyz, halfExtents.xyz, rotation[0..8]`. */
  readonly data: Float32Array;
  /** The centre (a view of `data[0..2]`). */
  readonly center: Vec3;
  /** The half extents along the box's axes (a view of `data[3..5]`). */
  readonly halfExtents: Vec3;
  /** The rotation, column-major; columns are the box's unit axes (a view of `data[6..14]`). */
  readonly rotation: Mat3;

  /**
   * @param center the centre (3 finite numbers; default 0, 0, 0)
   * @param halfExtents half extents along the axes (3 finite numbers; default 0, 0, 0)
   * @param rotation column-major 3×3 whose columns are the unit axes (9 finite numbers; default identity)
   */
  constructor(center?: Iterable<number> | ReadonlyNumArray, halfExtents?: Iterable<number> | ReadonlyNumArray, rotation?: Iterable<number> | ReadonlyNumArray) {
    super();
    const data = new Float32Array(15);
    this.data = data;
    this.center = Vec3.view(data.buffer, 0);
    this.halfExtents = Vec3.view(data.buffer, 12);
    this.rotation = Mat3.view(data.buffer, 24);
    // the validated copies are what is stored (an iterable can be read only once)
    if (center !== undefined) {
      const c = checkNumbers(center, 3, 'OBB', 'center');
      data[0] = c[0]; data[1] = c[1]; data[2] = c[2];
    }
    if (halfExtents !== undefined) {
      const h = checkNumbers(halfExtents, 3, 'OBB', 'halfExtents');
      data[3] = h[0]; data[4] = h[1]; data[5] = h[2];
    }
    if (rotation !== undefined) {
      const r = checkNumbers(rotation, 9, 'OBB', 'rotation');
      for (let i = 0; i < 9; i++) data[6 + i] = r[i];
    } else {
      data[6] = 1; data[10] = 1; data[14] = 1;
    }
  }

  /**
   * The box of an AABB mapped by an affine matrix (identity when omitted); see {@link fromAABB}.
   * Validates: `box.min`/`box.max` 3 numbers each (±Infinity allowed), `m` 16 finite numbers
   * (TypeError / RangeError naming the argument).
   */
  static fromAABB(box: AABBLike, m?: ReadonlyNumArray): OBB {
    checkBox(box, 'OBB.fromAABB');
    if (m !== undefined) checkNumbers(m, 16, 'OBB.fromAABB', 'm');
    return fromAABB(new OBB(), box, m);
  }
  /** The PCA box of packed points; see {@link fromPoints}. Validates: an array-like of finite numbers (TypeError). */
  static fromPoints(points: ReadonlyNumArray): OBB {
    if (points === null || typeof points !== 'object' || typeof points.length !== 'number') {
      throw new TypeError(`OBB.fromPoints: points must be an array-like of numbers, got ${points === null ? 'null' : typeof points}`);
    }
    checkNumbers(points, points.length, 'OBB.fromPoints', 'points');
    return fromPoints(new OBB(), points);
  }

  /** The box a {@link toJSON} result describes (also after `JSON.stringify`/`JSON.parse`). TypeError/RangeError on any other shape. */
  static fromJSON(json: unknown): OBB {
    const o = jsonObject(json, 'OBB.fromJSON');
    return set(
      new OBB(),
      fromJSONNumbers(o.center, 3, 'OBB.fromJSON', 'center', false),
      fromJSONNumbers(o.halfExtents, 3, 'OBB.fromJSON', 'halfExtents'),
      fromJSONNumbers(o.rotation, 9, 'OBB.fromJSON', 'rotation', false),
    );
  }

  /** `{ center, halfExtents, rotation }` as arrays, with −Infinity and −0 as strings (JSON cannot carry them). */
  toJSON(): {
    /** The centre `[x, y, z]`. */
    center: JSONNumber[];
    /** The half-extents along the box's axes. */
    halfExtents: JSONNumber[];
    /** The 3×3 rotation, column-major: the box's unit axes. */
    rotation: JSONNumber[];
  } {
    const d = this.data;
    return { center: toJSONNumbers(d, 3), halfExtents: toJSONNumbers(d.subarray(3, 6), 3), rotation: toJSONNumbers(d.subarray(6, 15), 9) };
  }

  /** A copy of this box. */
  clone(): OBB {
    return copy(new OBB(), this);
  }
  /** Copies `o` into this box. */
  copy(o: OBBLike): this {
    return copy(this, o);
  }
  /** Sets this box to the empty box. */
  makeEmpty(): this {
    return makeEmpty(this);
  }
  /** True when the box contains no point. */
  isEmpty(): boolean {
    return isEmpty(this);
  }
  /** Maps this box by the affine matrix `m` in place; see {@link transform}. */
  transform(m: ReadonlyNumArray): this {
    return transform(this, this, m);
  }
  /** True when this box and `o` overlap; see {@link intersects}. */
  intersects(o: OBBLike): boolean {
    return intersects(this, o);
  }
  /** True when this box and the AABB overlap; see {@link intersectsAABB}. */
  intersectsAABB(box: AABBLike): boolean {
    return intersectsAABB(this, box);
  }
  /** True when the point is inside this box; see {@link containsPoint}. */
  containsPoint(p: ReadonlyNumArray): boolean {
    return containsPoint(this, p);
  }
  /** The point of this box nearest to `p`, written to `out` (a new Vec3 when omitted). */
  closestPoint(p: ReadonlyNumArray): Vec3;
  /** The point of the box nearest `p`, written to `out`; returns `out`. */
  closestPoint<T extends NumArray>(p: ReadonlyNumArray, out: T): T;
  closestPoint(p: ReadonlyNumArray, out: NumArray = new Vec3()): NumArray {
    return closestPoint(out, this, p);
  }
  /** Entry distance of the ray into this box, or Infinity; see {@link intersectRay}. */
  intersectRay(ray: RayLike): number {
    return intersectRay(this, ray);
  }
  /** The eight corners, packed into `out` (a new Float32Array(24) when omitted); see {@link corners}. */
  corners(): Float32Array;
  /** The eight corners, packed into `out`; returns `out`. */
  corners<T extends NumArray>(out: T): T;
  corners(out: NumArray = new Float32Array(24)): NumArray {
    return corners(out, this);
  }
}
