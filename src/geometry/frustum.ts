/**
 * View frusta as six planes `[nx, ny, nz, d]` in the order left, right, bottom, top, near, far, each
 * with a unit normal pointing inside (`n·x + d ≥ 0` inside). An infinite far plane (or any plane
 * the matrix leaves at infinity) is stored as `[0, 0, 0, 1]`: everything is inside it.
 *
 * Conservative culling: for a frustum made by {@link fromMatrix} from a float32 view-projection
 * matrix `M`, the tests here never report outside a volume that holds a point of the exact clip
 * volume of `M` (the points whose exact clip coordinates satisfy the depth convention's bounds),
 * rounding included. Each plane test culls only when the signed distance is below minus a pad
 * that covers the float32 rounding of the stored planes and the double arithmetic of the test
 * ({@link CULL_PAD} relative to the magnitudes in the sum, plus {@link CULL_PAD_FLOOR}); the proof
 * is checked against an exact rational oracle in test/. Assumes volume coordinates below 2^64 in
 * magnitude (beyond that the absolute floor does not cover float32 underflow of tiny plane terms).
 *
 * Tiers, cheapest first: spheres ({@link intersectsSphere}), boxes by their nearest corner
 * ({@link intersectsAABB}, the p-vertex test: keeps some boxes near the frustum's edges and corners
 * that are really outside), boxes with the frustum's corners tested against the box's faces as well
 * ({@link intersectsAABBCornerTested}: removes most of those), oriented boxes ({@link intersectsOBB}).
 * docs/accuracy.md has each tier's false-keep rate, docs/bench its time.
 *
 * Free functions take {@link FrustumLike} (`{ data }`, 24 numbers); the {@link Frustum} class
 * (last in this file) holds one `Float32Array(24)`.
 *
 * @module raymath/frustum
 */
import type { DepthConvention } from '../core/mat4.js';
import { checkNumbers } from '../core/validate.js';
import { fromJSONNumber, inspectable, toJSONNumbers } from '../core/serialize.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { AABBLike } from './aabb.js';
import type { OBBLike } from './obb.js';
import type { SphereLike } from './sphere.js';

export type { DepthConvention } from '../core/mat4.js';

/** A frustum: 24 numbers, six planes `[nx, ny, nz, d]` (left, right, bottom, top, near, far). */
export interface FrustumLike {
  /** The six planes `[nx, ny, nz, d]`, packed: 24 numbers. */
  readonly data: ReadonlyNumArray;
}

/** A writable frustum (the `out` of {@link fromMatrix}). */
export interface MutableFrustumLike {
  /** The six planes `[nx, ny, nz, d]`, packed: 24 numbers. */
  data: NumArray;
}

/**
 * Relative pad of every frustum test: a plane culls when `s + CULL_PAD·t < −CULL_PAD_FLOOR`, `s` the
 * signed distance computed in double from the stored float32 plane and `t` the sum of the absolute
 * values of its terms. Each stored normal component and offset is the double `a_j / |a|` of the
 * exact row combination `a` (within 2^-52 relative) rounded once to float32 (2^-24 relative), so the
 * stored plane's value at a point is within `(2^-24 + 2^-46)·t` of a positive multiple of the exact
 * one, and the test adds a few double roundings (`< 2^-50·t`); the pad is twice the sum.
 */
export const CULL_PAD = 2 ** -23;
/** Absolute floor of the pad: covers float32 underflow of plane terms below `2^-126` for coordinates below 2^64. */
export const CULL_PAD_FLOOR = 2 ** -80;
/**
 * A combined plane whose normal is below this fraction of its rows' normals is rounding noise (the
 * far plane of an infinite or nearly infinite projection): it is stored as `[0, 0, 0, 1]`, which only
 * keeps more.
 */
export const NOISE_NORMAL = 2 ** -20;

/** A new frustum with every plane `[0, 0, 0, 1]` (everything inside), a {@link Frustum}. */
export function create(): Frustum {
  return new Frustum();
}

function storePlane(out: NumArray, o: number, ax: number, ay: number, az: number, ad: number, rowNormals: number): void {
  const len = Math.sqrt(ax * ax + ay * ay + az * az);
  if (!(len > NOISE_NORMAL * rowNormals) || !(len < Infinity)) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  const k = 1 / len;
  out[o] = ax * k; out[o + 1] = ay * k; out[o + 2] = az * k; out[o + 3] = ad * k;
}

// Gribb & Hartmann 2001, "Fast Extraction of Viewing Frustum Planes from the World-View-Projection
// Matrix": each clip bound is a combination of rows of M (left w + x ≥ 0, right w − x ≥ 0, …).
/**
 * The frustum of a view-projection matrix `m` (4×4 column-major, clip = `M·(x, 1)`), for the depth
 * convention `depth` (default `'NO'`, OpenGL's). Planes normalized (unit normals pointing inside);
 * a plane whose normal cancels to rounding noise (an infinite far plane) is `[0, 0, 0, 1]`. Works for
 * perspective (finite or infinite far), orthographic and off-axis matrices. A `Float64Array` `data`
 * keeps the planes in double (the tests' pad stays sized for float32 planes, so it only keeps more).
 * Returns `out`.
 */
export function fromMatrix<T extends MutableFrustumLike>(out: T, m: ReadonlyNumArray, depth: DepthConvention = 'NO'): T {
  const x0 = m[0], x1 = m[4], x2 = m[8], x3 = m[12];
  const y0 = m[1], y1 = m[5], y2 = m[9], y3 = m[13];
  const z0 = m[2], z1 = m[6], z2 = m[10], z3 = m[14];
  const w0 = m[3], w1 = m[7], w2 = m[11], w3 = m[15];
  const nx = Math.sqrt(x0 * x0 + x1 * x1 + x2 * x2), ny = Math.sqrt(y0 * y0 + y1 * y1 + y2 * y2);
  const nz = Math.sqrt(z0 * z0 + z1 * z1 + z2 * z2), nw = Math.sqrt(w0 * w0 + w1 * w1 + w2 * w2);
  const d = out.data;
  storePlane(d, 0, w0 + x0, w1 + x1, w2 + x2, w3 + x3, nw + nx);
  storePlane(d, 4, w0 - x0, w1 - x1, w2 - x2, w3 - x3, nw + nx);
  storePlane(d, 8, w0 + y0, w1 + y1, w2 + y2, w3 + y3, nw + ny);
  storePlane(d, 12, w0 - y0, w1 - y1, w2 - y2, w3 - y3, nw + ny);
  if (depth === 'NO') {
    storePlane(d, 16, w0 + z0, w1 + z1, w2 + z2, w3 + z3, nw + nz);
    storePlane(d, 20, w0 - z0, w1 - z1, w2 - z2, w3 - z3, nw + nz);
  } else if (depth === 'ZO') {
    storePlane(d, 16, z0, z1, z2, z3, nz);
    storePlane(d, 20, w0 - z0, w1 - z1, w2 - z2, w3 - z3, nw + nz);
  } else if (depth === 'reverseZ') {
    storePlane(d, 16, w0 - z0, w1 - z1, w2 - z2, w3 - z3, nw + nz);
    storePlane(d, 20, z0, z1, z2, z3, nz);
  } else {
    throw new RangeError(`frustum.fromMatrix: depth must be 'NO', 'ZO' or 'reverseZ', got ${String(depth)}`);
  }
  return out;
}

/**
 * True unless `p` is provably outside the frustum (conservative: a point of the exact clip volume
 * is always inside; a point within the pad outside a plane is inside too).
 */
export function containsPoint(f: FrustumLike, p: ReadonlyNumArray): boolean {
  const P = f.data, x = p[0], y = p[1], z = p[2];
  for (let o = 0; o < 24; o += 4) {
    const a = P[o] * x, b = P[o + 1] * y, c = P[o + 2] * z, d = P[o + 3];
    const s = a + b + c + d;
    const t = (a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d < 0 ? -d : d);
    if (s + CULL_PAD * t < -CULL_PAD_FLOOR) return false;
  }
  return true;
}

/**
 * False only when the closed sphere is provably outside one plane (conservative). Keeps some spheres
 * near the frustum's edges and corners that are outside. The empty sphere (negative radius) is
 * outside; an infinite or NaN centre or radius is kept.
 */
export function intersectsSphere(f: FrustumLike, s: SphereLike): boolean {
  const r = s.radius;
  if (r < 0) return false;
  const P = f.data, x = s.center[0], y = s.center[1], z = s.center[2];
  for (let o = 0; o < 24; o += 4) {
    const a = P[o] * x, b = P[o + 1] * y, c = P[o + 2] * z, d = P[o + 3];
    const sd = a + b + c + d + r;
    if (sd < 0 && sd + CULL_PAD * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d < 0 ? -d : d) + r) < -CULL_PAD_FLOOR) return false;
  }
  return true;
}

// The p-vertex test (Greene 1994, "Detecting Intersection of a Rectangular Solid and a Convex
// Polyhedron"; Assarsson & Möller 2000): per plane, the box corner farthest along the normal.
// keep in sync with src/kernels/batch.ts:cullBoxes; checked bit for bit by test/kernels/batch.test.ts
// "gives, box for box, the answer of frustum.intersectsAABB"
/**
 * False only when the closed box is provably outside one plane (conservative), by the p-vertex test:
 * the fast tier. Keeps some boxes near the frustum's edges and corners that are outside (see
 * {@link intersectsAABBCornerTested}). The empty box is outside; an unbounded box is kept unless a
 * plane excludes it. Six plane tests, no allocation.
 */
export function intersectsAABB(f: FrustumLike, box: AABBLike): boolean {
  const lo = box.min, hi = box.max;
  const l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
  if (l0 > h0 || l1 > h1 || l2 > h2) return false;
  const P = f.data;
  for (let o = 0; o < 24; o += 4) {
    const px = P[o], py = P[o + 1], pz = P[o + 2], d = P[o + 3];
    const a = px * (px > 0 ? h0 : l0), b = py * (py > 0 ? h1 : l1), c = pz * (pz > 0 ? h2 : l2);
    const s = a + b + c + d;
    // the pad is only needed (and only computed) when the nearest corner is outside
    if (s < 0 && s + CULL_PAD * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d < 0 ? -d : d)) < -CULL_PAD_FLOOR) return false;
  }
  return true;
}

// frustum corners for the corner test: near (c = 0..3) and far (4..7) as points, or, when the far
// plane is [0, 0, 0, 1], the four side edges' directions (cornerIsDirection)
const corner = /*@__PURE__*/ new Float64Array(24);
const cornerPad = /*@__PURE__*/ new Float64Array(8);
let cornerIsDirection = false;
// relative pad of a corner computed from the stored planes, per unit of the planes' condition
const CORNER_PAD = 2 ** -16;

/** Corner `k` (into corner[3k..]) of planes i, j, l by Cramer's rule; false when they are (nearly) parallel. */
function cornerOf(P: ReadonlyNumArray, k: number, i: number, j: number, l: number): boolean {
  const ax = P[i], ay = P[i + 1], az = P[i + 2], ad = P[i + 3];
  const bx = P[j], by = P[j + 1], bz = P[j + 2], bd = P[j + 3];
  const cx = P[l], cy = P[l + 1], cz = P[l + 2], cd = P[l + 3];
  const bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
  const cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
  const abx = ay * bz - az * by, aby = az * bx - ax * bz, abz = ax * by - ay * bx;
  const det = ax * bcx + ay * bcy + az * bcz;
  if (!(Math.abs(det) > 1e-6)) return false;
  const k3 = 3 * k, s = -1 / det;
  const x = (ad * bcx + bd * cax + cd * abx) * s, y = (ad * bcy + bd * cay + cd * aby) * s, z = (ad * bcz + bd * caz + cd * abz) * s;
  corner[k3] = x; corner[k3 + 1] = y; corner[k3 + 2] = z;
  const m = (x < 0 ? -x : x) + (y < 0 ? -y : y) + (z < 0 ? -z : z);
  cornerPad[k] = (CORNER_PAD / Math.abs(det)) * m;
  return true;
}

/** The side edge direction of planes i and j (into corner[3k..]), oriented away from the near plane. */
function edgeOf(P: ReadonlyNumArray, k: number, i: number, j: number): void {
  const ax = P[i], ay = P[i + 1], az = P[i + 2], bx = P[j], by = P[j + 1], bz = P[j + 2];
  let x = ay * bz - az * by, y = az * bx - ax * bz, z = ax * by - ay * bx;
  if (x * P[16] + y * P[17] + z * P[18] < 0) { x = -x; y = -y; z = -z; }
  const k3 = 3 * k;
  corner[k3] = x; corner[k3 + 1] = y; corner[k3 + 2] = z;
  cornerPad[k] = CORNER_PAD * ((x < 0 ? -x : x) + (y < 0 ? -y : y) + (z < 0 ? -z : z));
}

// the planes the corner scratch was computed from (a frustum culls many boxes in a row)
const cornerKey = /*@__PURE__*/ new Float64Array(24).fill(NaN);
let cornerOk = false;

/** Fills the corner scratch (or reuses it for the same 24 numbers); false when the planes do not make eight proper corners. */
function frustumCorners(P: ReadonlyNumArray): boolean {
  let same = true;
  for (let i = 0; i < 24; i++) if (cornerKey[i] !== P[i]) { same = false; break; }
  if (same) return cornerOk;
  for (let i = 0; i < 24; i++) cornerKey[i] = P[i];
  cornerOk = computeCorners(P);
  return cornerOk;
}

function computeCorners(P: ReadonlyNumArray): boolean {
  // corner index bits: 1 → right (else left), 2 → top (else bottom)
  for (let k = 0; k < 4; k++) if (!cornerOf(P, k, k & 1 ? 4 : 0, k & 2 ? 12 : 8, 16)) return false;
  cornerIsDirection = P[20] === 0 && P[21] === 0 && P[22] === 0;
  if (cornerIsDirection) {
    for (let k = 0; k < 4; k++) edgeOf(P, 4 + k, k & 1 ? 4 : 0, k & 2 ? 12 : 8);
  } else {
    for (let k = 0; k < 4; k++) if (!cornerOf(P, 4 + k, k & 1 ? 4 : 0, k & 2 ? 12 : 8, 20)) return false;
  }
  return true;
}

/**
 * {@link intersectsAABB} and then the frustum's eight corners against the box's six faces (the box's
 * three axes as separating axes, as in Quilez's "correct frustum culling"): the tight tier. Removes
 * most boxes the p-vertex test keeps near the frustum's corners; a box outside only across an edge of
 * the frustum not parallel to an axis can still be kept. Conservative (the corners are compared with a
 * pad scaled by their conditioning; an infinite far plane makes the side edges unbounded directions).
 * Costs eight 3-plane solves when the box meets a plane; a box inside every plane is kept at once.
 */
export function intersectsAABBCornerTested(f: FrustumLike, box: AABBLike): boolean {
  const lo = box.min, hi = box.max;
  const l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
  // the fast tier first (the empty box included): what it rejects, this rejects
  if (!intersectsAABB(f, box)) return false;
  const P = f.data;
  let inside = true;
  for (let o = 0; o < 24 && inside; o += 4) {
    const px = P[o], py = P[o + 1], pz = P[o + 2], d = P[o + 3];
    const a = px * (px > 0 ? h0 : l0), b = py * (py > 0 ? h1 : l1), c = pz * (pz > 0 ? h2 : l2);
    const t = (a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d < 0 ? -d : d);
    // the box's nearest corner (n-vertex) inside too: the whole box is inside this plane
    const na = px * (px > 0 ? l0 : h0), nb = py * (py > 0 ? l1 : h1), nc = pz * (pz > 0 ? l2 : h2);
    if (!(na + nb + nc + d - CULL_PAD * t > 0)) inside = false;
  }
  if (inside || !frustumCorners(P)) return true;
  for (let axis = 0; axis < 3; axis++) {
    const a0 = lo[axis], a1 = hi[axis];
    let allBelow = true, allAbove = true;
    for (let k = 0; k < 8; k++) {
      const v = corner[3 * k + axis], pad = cornerPad[k];
      if (cornerIsDirection && k >= 4) {
        // an unbounded edge: it reaches +∞ (−∞) on this axis unless it points clearly the other way
        if (!(v < -pad)) allBelow = false;
        if (!(v > pad)) allAbove = false;
      } else {
        if (!(v + pad < a0 - CULL_PAD * (a0 < 0 ? -a0 : a0))) allBelow = false;
        if (!(v - pad > a1 + CULL_PAD * (a1 < 0 ? -a1 : a1))) allAbove = false;
      }
    }
    if (allBelow || allAbove) return false;
  }
  return true;
}

/**
 * False only when the closed oriented box is provably outside one plane (conservative): per plane,
 * the box's projected radius `Σ h_k·|n·u_k|` against the centre's distance (Ericson, Real-Time
 * Collision Detection §5.2.3). Assumes unit axes (`rotation` columns of length ≤ 2 at most) and
 * non-negative half-extents; an empty OBB (a negative half-extent) is outside.
 */
export function intersectsOBB(f: FrustumLike, box: OBBLike): boolean {
  const c = box.center, h = box.halfExtents, R = box.rotation;
  const hx = h[0], hy = h[1], hz = h[2];
  if (hx < 0 || hy < 0 || hz < 0) return false;
  const cx = c[0], cy = c[1], cz = c[2];
  const u0 = R[0], u1 = R[1], u2 = R[2], v0 = R[3], v1 = R[4], v2 = R[5], w0 = R[6], w1 = R[7], w2 = R[8];
  const hsum = 2 * (hx + hy + hz);
  const P = f.data;
  for (let o = 0; o < 24; o += 4) {
    const px = P[o], py = P[o + 1], pz = P[o + 2], d = P[o + 3];
    const du = px * u0 + py * u1 + pz * u2, dv = px * v0 + py * v1 + pz * v2, dw = px * w0 + py * w1 + pz * w2;
    const r = hx * (du < 0 ? -du : du) + hy * (dv < 0 ? -dv : dv) + hz * (dw < 0 ? -dw : dw);
    const a = px * cx, b = py * cy, e = pz * cz;
    const s = a + b + e + d + r;
    if (s < 0 && s + CULL_PAD * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (e < 0 ? -e : e) + (d < 0 ? -d : d) + hsum) < -CULL_PAD_FLOOR) return false;
  }
  return true;
}

/** JSON form of a {@link Frustum}: six planes of four numbers. */
export interface FrustumJSON {
  /** Six planes of four numbers (non-finite values and −0 as strings). */
  planes: (number | string)[][];
}

const PLANE_NAMES = ['left', 'right', 'bottom', 'top', 'near', 'far'] as const;

/** `Frustum { left: [a, b, c, d], … }` in Node's `util.inspect` and `console.log`. */
function inspectFrustum(this: Frustum): string {
  const parts = PLANE_NAMES.map((name, i) => `${name}: [${Array.from(this.planes[i]).join(', ')}]`);
  return `Frustum { ${parts.join(', ')} }`;
}

/**
 * A frustum stored in one `Float32Array(24)`; `planes` holds six `Float32Array(4)` views of it (left,
 * right, bottom, top, near, far). With no arguments every plane is `[0, 0, 0, 1]` (nothing culled).
 * Methods forward to the free functions above.
 */
export class Frustum extends /*@__PURE__*/ inspectable<Frustum>(inspectFrustum) {
  /** The 24 stored floats: six planes `[nx, ny, nz, d]`. */
  readonly data: Float32Array;
  /** The six planes, views of `data` (left, right, bottom, top, near, far). */
  readonly planes: readonly Float32Array[];

  /**
   * `planes`: 24 numbers (six planes packed, an array-like or iterable; ±Infinity allowed, as
   * `fromMatrix` and `fromJSON` can give it), copied as given; omitted, nothing is culled.
   */
  constructor(planes?: ReadonlyNumArray | Iterable<number>) {
    super();
    const data = new Float32Array(24);
    this.data = data;
    const views: Float32Array[] = [];
    for (let i = 0; i < 6; i++) views.push(data.subarray(4 * i, 4 * i + 4));
    this.planes = views;
    if (planes === undefined) {
      for (let i = 3; i < 24; i += 4) data[i] = 1;
      return;
    }
    const v = checkNumbers(planes, 24, 'Frustum', 'planes', true);
    for (let i = 0; i < 24; i++) data[i] = v[i];
  }

  /** The frustum of a view-projection matrix (see {@link fromMatrix}). */
  static fromMatrix(m: ReadonlyNumArray, depth: DepthConvention = 'NO'): Frustum {
    checkNumbers(m, 16, 'Frustum.fromMatrix', 'm');
    return fromMatrix(new Frustum(), m, depth);
  }
  /** The frustum from its JSON form (see {@link toJSON}), bit for bit. */
  static fromJSON(json: FrustumJSON): Frustum {
    if (json === null || typeof json !== 'object' || !Array.isArray(json.planes) || json.planes.length !== 6) {
      throw new TypeError('Frustum.fromJSON: expected { planes: six [nx, ny, nz, d] }');
    }
    const f = new Frustum();
    for (let i = 0; i < 6; i++) {
      const p = json.planes[i];
      if (!Array.isArray(p) || p.length !== 4) throw new TypeError(`Frustum.fromJSON: planes[${i}] must be [nx, ny, nz, d]`);
      for (let j = 0; j < 4; j++) f.data[4 * i + j] = fromJSONNumber(p[j], 'Frustum.fromJSON', `planes[${i}][${j}]`);
    }
    return f;
  }

  /** The JSON form: `{ planes: [[nx, ny, nz, d] × 6] }`, with `-0` and `±Infinity` as strings. */
  toJSON(): FrustumJSON {
    const planes: (number | string)[][] = [];
    for (let i = 0; i < 6; i++) planes.push(toJSONNumbers(this.planes[i], 4));
    return { planes };
  }

  /** Sets this frustum from a view-projection matrix (see {@link fromMatrix}). */
  setFromMatrix(m: ReadonlyNumArray, depth: DepthConvention = 'NO'): this {
    return fromMatrix(this, m, depth);
  }
  /** A copy of this frustum. */
  clone(): Frustum {
    const f = new Frustum();
    f.data.set(this.data);
    return f;
  }
  /** True unless `p` is provably outside (see {@link containsPoint}). */
  containsPoint(p: ReadonlyNumArray): boolean {
    return containsPoint(this, p);
  }
  /** False only when `s` is provably outside (see {@link intersectsSphere}). */
  intersectsSphere(s: SphereLike): boolean {
    return intersectsSphere(this, s);
  }
  /** False only when `box` is provably outside (the p-vertex tier, see {@link intersectsAABB}). */
  intersectsAABB(box: AABBLike): boolean {
    return intersectsAABB(this, box);
  }
  /** The corner-tested tier (see {@link intersectsAABBCornerTested}). */
  intersectsAABBCornerTested(box: AABBLike): boolean {
    return intersectsAABBCornerTested(this, box);
  }
  /** False only when `box` is provably outside (see {@link intersectsOBB}). */
  intersectsOBB(box: OBBLike): boolean {
    return intersectsOBB(this, box);
  }
}
