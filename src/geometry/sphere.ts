/**
 * Bounding spheres: `{ center, radius }`, closed (a point on the surface is inside).
 *
 * The empty sphere has radius `−Infinity` (centre 0): it contains nothing, meets nothing and stays
 * empty under {@link transform}. Every factory here is conservative: the stored sphere contains
 * every input point after its centre and radius are rounded to the storage type (the radius is
 * measured from the stored centre and rounded up). Free functions take structural types
 * ({@link SphereLike}); the {@link Sphere} class (last in this file) holds one `Float32Array(4)`.
 *
 * @module raymath/sphere
 */
import { float32Up } from '../core/scalar.js';
import { checkFloat32, checkNumbers } from '../core/validate.js';
import { fromJSONNumber, inspectable, toJSONNumber } from '../core/serialize.js';
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from './ray.js';
import type { AABBLike } from './aabb.js';
import { transform as transformAABB } from './aabb.js';
import { Vec3 } from '../core/vec3.js';

/** A sphere given by its centre and radius. */
export interface SphereLike {
  /** The centre point, 3 components. */
  readonly center: ReadonlyNumArray;
  /** The radius; −Infinity for the empty sphere. */
  readonly radius: number;
}

/** A writable sphere (the `out` of the functions here). */
export interface MutableSphereLike {
  /** The centre point, 3 components. */
  center: NumArray;
  /** The radius; negative for the empty sphere. */
  radius: number;
}

// a distance computed in double from stored inputs is within a few 2^-53 of the exact one; this
// relative factor covers it before the radius is rounded up to the storage type
const DOUBLE_PAD = 1 + 2 ** -50;

/** Stores `r` (padded for double error) as `out.radius`, stepped to the next float32 up if the storage rounded it down. */
function storeRadiusUp(out: MutableSphereLike, r: number): void {
  const rr = r * DOUBLE_PAD;
  out.radius = rr;
  if (out.radius < rr) out.radius = float32Up(rr);
}

/** A new empty sphere (a {@link Sphere}). */
export function create(): Sphere {
  return new Sphere();
}

/** Sets `out` to centre `center` and radius `radius`, as given. Returns `out`. */
export function set<T extends MutableSphereLike>(out: T, center: ReadonlyNumArray, radius: number): T {
  const x = center[0], y = center[1], z = center[2];
  out.center[0] = x; out.center[1] = y; out.center[2] = z;
  out.radius = radius;
  return out;
}

/** Copies `s` into `out`. Returns `out`. */
export function copy<T extends MutableSphereLike>(out: T, s: SphereLike): T {
  return set(out, s.center, s.radius);
}

/** Sets `out` to the empty sphere (centre 0, radius −Infinity). Returns `out`. */
export function makeEmpty<T extends MutableSphereLike>(out: T): T {
  out.center[0] = 0; out.center[1] = 0; out.center[2] = 0;
  out.radius = -Infinity;
  return out;
}

/** True when the sphere contains no point (negative radius). A NaN radius counts as not empty. */
export function isEmpty(s: SphereLike): boolean {
  return s.radius < 0;
}

/** Stores centre `(x, y, z)`, then the radius reaching the farthest packed point from the stored centre. */
function finish<T extends MutableSphereLike>(out: T, points: ReadonlyNumArray, n: number, x: number, y: number, z: number): T {
  const c = out.center;
  c[0] = x; c[1] = y; c[2] = z;
  const sx = c[0], sy = c[1], sz = c[2];
  let r2 = 0;
  for (let i = 0; i < n; i += 3) {
    const dx = points[i] - sx, dy = points[i + 1] - sy, dz = points[i + 2] - sz;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > r2) r2 = d2;
  }
  storeRadiusUp(out, Math.sqrt(r2));
  return out;
}

/**
 * A bounding sphere of packed points `[x0, y0, z0, x1, …]`, the fast tier: Ritter 1990 ("An
 * efficient bounding sphere", Graphics Gems) — a sphere on a far pair of points, grown in one pass.
 * Two passes over the points plus a third for the stored radius; not minimal (see
 * {@link fromPointsMinimal} for the tight tier; docs/accuracy.md has both tiers' excess radius).
 * Contains every point (conservative, see the module note). No points gives the empty sphere;
 * trailing elements that do not make a whole point are ignored. Returns `out`. No allocation.
 */
export function fromPoints<T extends MutableSphereLike>(out: T, points: ReadonlyNumArray): T {
  const n = 3 * ((points.length / 3) | 0);
  if (n === 0) return makeEmpty(out);
  // farthest point from the first, then the farthest from that one
  let ax = points[0], ay = points[1], az = points[2];
  let best = -1, bx = ax, by = ay, bz = az;
  for (let i = 0; i < n; i += 3) {
    const dx = points[i] - ax, dy = points[i + 1] - ay, dz = points[i + 2] - az;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > best) { best = d2; bx = points[i]; by = points[i + 1]; bz = points[i + 2]; }
  }
  best = -1; ax = bx; ay = by; az = bz;
  for (let i = 0; i < n; i += 3) {
    const dx = points[i] - ax, dy = points[i + 1] - ay, dz = points[i + 2] - az;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > best) { best = d2; bx = points[i]; by = points[i + 1]; bz = points[i + 2]; }
  }
  let cx = 0.5 * (ax + bx), cy = 0.5 * (ay + by), cz = 0.5 * (az + bz);
  let r = 0.5 * Math.sqrt(best);
  for (let i = 0; i < n; i += 3) {
    const dx = points[i] - cx, dy = points[i + 1] - cy, dz = points[i + 2] - cz;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > r * r) {
      const d = Math.sqrt(d2);
      const nr = 0.5 * (r + d), k = (d - nr) / d;
      cx += k * dx; cy += k * dy; cz += k * dz;
      r = nr;
    }
  }
  return finish(out, points, n, cx, cy, cz);
}

// Welzl state: the current sphere (centre, squared radius) and the boundary points, one row each
let wx = 0, wy = 0, wz = 0, wr2 = -1;
const boundary = /*@__PURE__*/ new Float64Array(12);
// a point counts as inside the current sphere within this relative slack on r² (the final radius
// is re-measured from the stored centre, so the slack never loses a point)
const INSIDE_SLACK = 1 + 1e-12;

function circleOf(i: number, j: number, k: number): boolean {
  const B = boundary;
  const ax = B[i], ay = B[i + 1], az = B[i + 2];
  const ux = B[j] - ax, uy = B[j + 1] - ay, uz = B[j + 2] - az;
  const vx = B[k] - ax, vy = B[k + 1] - ay, vz = B[k + 2] - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const n2 = nx * nx + ny * ny + nz * nz;
  const u2 = ux * ux + uy * uy + uz * uz, v2 = vx * vx + vy * vy + vz * vz;
  if (!(n2 > 1e-24 * u2 * v2)) return false;
  // circumcentre: a + (|u|²(v × n) + |v|²(n × u)) / (2|n|²)  (n = u × v)
  const px = u2 * (vy * nz - vz * ny) + v2 * (ny * uz - nz * uy);
  const py = u2 * (vz * nx - vx * nz) + v2 * (nz * ux - nx * uz);
  const pz = u2 * (vx * ny - vy * nx) + v2 * (nx * uy - ny * ux);
  const s = 1 / (2 * n2);
  wx = ax + px * s; wy = ay + py * s; wz = az + pz * s;
  const dx = px * s, dy = py * s, dz = pz * s;
  wr2 = dx * dx + dy * dy + dz * dz;
  return true;
}

function pairOf(i: number, j: number): void {
  const B = boundary;
  wx = 0.5 * (B[i] + B[j]); wy = 0.5 * (B[i + 1] + B[j + 1]); wz = 0.5 * (B[i + 2] + B[j + 2]);
  const dx = B[i] - wx, dy = B[i + 1] - wy, dz = B[i + 2] - wz;
  wr2 = dx * dx + dy * dy + dz * dz;
}

function boundaryInside(nb: number): boolean {
  for (let q = 0; q < 3 * nb; q += 3) {
    const dx = boundary[q] - wx, dy = boundary[q + 1] - wy, dz = boundary[q + 2] - wz;
    if (dx * dx + dy * dy + dz * dz > wr2 * INSIDE_SLACK) return false;
  }
  return true;
}

/** The smallest sphere through (and around) the nb boundary points, into the Welzl state. */
function sphereOfBoundary(nb: number): void {
  const B = boundary;
  if (nb === 0) { wx = 0; wy = 0; wz = 0; wr2 = -1; return; }
  if (nb === 1) { wx = B[0]; wy = B[1]; wz = B[2]; wr2 = 0; return; }
  if (nb === 2) { pairOf(0, 3); return; }
  if (nb === 3) {
    // all three on the boundary: their circumcircle (the farthest pair when collinear)
    if (!circleOf(0, 3, 6)) farthestPair(3);
    return;
  }
  // four points: the circumsphere, solving 2(p_k − p_0)·c = |p_k|² − |p_0|² relative to p_0
  const ax = B[0], ay = B[1], az = B[2];
  const x1 = B[3] - ax, y1 = B[4] - ay, z1 = B[5] - az;
  const x2 = B[6] - ax, y2 = B[7] - ay, z2 = B[8] - az;
  const x3 = B[9] - ax, y3 = B[10] - ay, z3 = B[11] - az;
  const r1 = 0.5 * (x1 * x1 + y1 * y1 + z1 * z1), r2 = 0.5 * (x2 * x2 + y2 * y2 + z2 * z2), r3 = 0.5 * (x3 * x3 + y3 * y3 + z3 * z3);
  const c23x = y2 * z3 - z2 * y3, c23y = z2 * x3 - x2 * z3, c23z = x2 * y3 - y2 * x3;
  const c31x = y3 * z1 - z3 * y1, c31y = z3 * x1 - x3 * z1, c31z = x3 * y1 - y3 * x1;
  const c12x = y1 * z2 - z1 * y2, c12y = z1 * x2 - x1 * z2, c12z = x1 * y2 - y1 * x2;
  const det = x1 * c23x + y1 * c23y + z1 * c23z;
  const scale = (r1 + r2 + r3) ** 1.5;
  if (Math.abs(det) > 1e-12 * scale) {
    const k = 1 / det;
    const px = (r1 * c23x + r2 * c31x + r3 * c12x) * k, py = (r1 * c23y + r2 * c31y + r3 * c12y) * k, pz = (r1 * c23z + r2 * c31z + r3 * c12z) * k;
    wx = ax + px; wy = ay + py; wz = az + pz;
    wr2 = px * px + py * py + pz * pz;
    return;
  }
  // (nearly) coplanar: the smallest circle of three that holds the fourth, else the farthest pair
  let bestX = 0, bestY = 0, bestZ = 0, bestR2 = Infinity;
  for (let skip = 0; skip < 12; skip += 3) {
    const i = skip === 0 ? 3 : 0, j = skip <= 3 ? 6 : 3, k = skip <= 6 ? 9 : 6;
    if (circleOf(i, j, k) && wr2 < bestR2 && boundaryInside(4)) { bestX = wx; bestY = wy; bestZ = wz; bestR2 = wr2; }
  }
  if (bestR2 < Infinity) { wx = bestX; wy = bestY; wz = bestZ; wr2 = bestR2; } else farthestPair(4);
}

function farthestPair(nb: number): void {
  let bi = 0, bj = 3, best = -1;
  for (let i = 0; i < 3 * nb; i += 3) for (let j = i + 3; j < 3 * nb; j += 3) {
    const dx = boundary[i] - boundary[j], dy = boundary[i + 1] - boundary[j + 1], dz = boundary[i + 2] - boundary[j + 2];
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > best) { best = d2; bi = i; bj = j; }
  }
  pairOf(bi, bj);
}

// Welzl 1991 ("Smallest enclosing disks (balls and ellipsoids)"), the loop form whose recursion is
// only on the boundary set (depth ≤ 4); points visited in the order i·stride mod n (stride coprime
// to n), a fixed scramble that needs no allocation.
function welzl(points: ReadonlyNumArray, count: number, n: number, stride: number, nb: number): void {
  sphereOfBoundary(nb);
  if (nb === 4) return;
  for (let i = 0; i < count; i++) {
    const j = 3 * ((i * stride) % n);
    const px = points[j], py = points[j + 1], pz = points[j + 2];
    const dx = px - wx, dy = py - wy, dz = pz - wz;
    if (dx * dx + dy * dy + dz * dz > wr2 * INSIDE_SLACK || wr2 < 0) {
      const q = 3 * nb;
      boundary[q] = px; boundary[q + 1] = py; boundary[q + 2] = pz;
      welzl(points, i, n, stride, nb + 1);
    }
  }
}

function gcd(a: number, b: number): number {
  while (b) { const t = a % b; a = b; b = t; }
  return a;
}

/**
 * The minimal bounding sphere of packed points, the tight tier: Welzl 1991 in double, so its radius
 * is the minimal one up to rounding (then rounded outward as the module note says). Expected time
 * linear in the number of points, several times {@link fromPoints}'s. Degenerate boundary sets
 * (collinear, coplanar) fall back to their enclosing circle or pair; the result always contains every
 * point. No points gives the empty sphere. Returns `out`. No allocation.
 */
export function fromPointsMinimal<T extends MutableSphereLike>(out: T, points: ReadonlyNumArray): T {
  const n = (points.length / 3) | 0;
  if (n === 0) return makeEmpty(out);
  // a stride near n·(golden ratio − 1), made coprime to n
  let stride = Math.max(1, Math.floor(n * 0.6180339887498949));
  while (gcd(stride, n) !== 1) stride++;
  welzl(points, n, n, stride, 0);
  return finish(out, points, 3 * n, wx, wy, wz);
}

/**
 * The sphere around a box: its centre and half-diagonal (rounded outward). The empty box gives the
 * empty sphere; a box with an infinite side gives centre 0 and radius Infinity. Returns `out`.
 */
export function fromAABB<T extends MutableSphereLike>(out: T, box: AABBLike): T {
  const l0 = box.min[0], l1 = box.min[1], l2 = box.min[2], h0 = box.max[0], h1 = box.max[1], h2 = box.max[2];
  if (l0 > h0 || l1 > h1 || l2 > h2) return makeEmpty(out);
  const ex = h0 - l0, ey = h1 - l1, ez = h2 - l2;
  if (!(ex + ey + ez < Infinity)) {
    out.center[0] = 0; out.center[1] = 0; out.center[2] = 0;
    out.radius = Infinity;
    return out;
  }
  const c = out.center;
  c[0] = 0.5 * l0 + 0.5 * h0; c[1] = 0.5 * l1 + 0.5 * h1; c[2] = 0.5 * l2 + 0.5 * h2;
  const cx = c[0], cy = c[1], cz = c[2];
  // farthest corner from the stored centre, per axis
  const dx = h0 - cx > cx - l0 ? h0 - cx : cx - l0;
  const dy = h1 - cy > cy - l1 ? h1 - cy : cy - l1;
  const dz = h2 - cz > cz - l2 ? h2 - cz : cz - l2;
  storeRadiusUp(out, Math.sqrt(dx * dx + dy * dy + dz * dz));
  return out;
}

/** True when the two closed spheres share a point. Empty spheres meet nothing. */
export function intersects(a: SphereLike, b: SphereLike): boolean {
  const ra = a.radius, rb = b.radius;
  if (!(ra >= 0 && rb >= 0)) return false;
  const dx = a.center[0] - b.center[0], dy = a.center[1] - b.center[1], dz = a.center[2] - b.center[2];
  const r = ra + rb;
  return dx * dx + dy * dy + dz * dz <= r * r;
}

/** True when `p` lies in the closed sphere. */
export function containsPoint(s: SphereLike, p: ReadonlyNumArray): boolean {
  const r = s.radius;
  if (!(r >= 0)) return false;
  const dx = p[0] - s.center[0], dy = p[1] - s.center[1], dz = p[2] - s.center[2];
  return dx * dx + dy * dy + dz * dz <= r * r;
}

const boxScratch = /*@__PURE__*/ { min: new Float64Array(3), max: new Float64Array(3) };

/**
 * A sphere containing the image of `s` under `m`. For an affine `m` (last row `0 0 0 1`): centre
 * `M·c`, radius `r·σ` where `σ² ≥` the largest eigenvalue of `AᵀA` (A the upper 3×3) by Gershgorin's
 * bound — exact for rotations with any axis scales, an over-estimate under shear (never an
 * under-estimate, unlike the largest column length). For a projective `m`: the sphere around the
 * bound of the sphere's box (`aabb.transform`), loose but containing. Empty stays empty. Returns `out`;
 * `out` may alias `s`.
 */
export function transform<T extends MutableSphereLike>(out: T, s: SphereLike, m: ReadonlyNumArray): T {
  const r = s.radius;
  if (r < 0) return makeEmpty(out);
  const x = s.center[0], y = s.center[1], z = s.center[2];
  if (!(m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1)) {
    const lo = boxScratch.min, hi = boxScratch.max;
    lo[0] = x - r; lo[1] = y - r; lo[2] = z - r; hi[0] = x + r; hi[1] = y + r; hi[2] = z + r;
    transformAABB(boxScratch, boxScratch, m);
    return fromAABB(out, boxScratch);
  }
  const a0 = m[0], a1 = m[1], a2 = m[2], b0 = m[4], b1 = m[5], b2 = m[6], c0 = m[8], c1 = m[9], c2 = m[10];
  const g00 = a0 * a0 + a1 * a1 + a2 * a2, g11 = b0 * b0 + b1 * b1 + b2 * b2, g22 = c0 * c0 + c1 * c1 + c2 * c2;
  const g01 = Math.abs(a0 * b0 + a1 * b1 + a2 * b2), g02 = Math.abs(a0 * c0 + a1 * c1 + a2 * c2), g12 = Math.abs(b0 * c0 + b1 * c1 + b2 * c2);
  const e0 = g00 + g01 + g02, e1 = g11 + g01 + g12, e2 = g22 + g02 + g12;
  const lambda = e0 > e1 ? (e0 > e2 ? e0 : e2) : e1 > e2 ? e1 : e2;
  const c = out.center;
  c[0] = a0 * x + b0 * y + c0 * z + m[12];
  c[1] = a1 * x + b1 * y + c1 * z + m[13];
  c[2] = a2 * x + b2 * y + c2 * z + m[14];
  // the stored centre moved by its rounding: add that displacement to the radius
  const ex = c[0] - (a0 * x + b0 * y + c0 * z + m[12]), ey = c[1] - (a1 * x + b1 * y + c1 * z + m[13]), ez = c[2] - (a2 * x + b2 * y + c2 * z + m[14]);
  storeRadiusUp(out, r * Math.sqrt(lambda) * DOUBLE_PAD + Math.sqrt(ex * ex + ey * ey + ez * ez) * 2);
  return out;
}

// Haines, Günther, Akenine-Möller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing
// Gems ch. 7 (2019): the discriminant from the squared distance of the line to the centre (no
// b² − c cancellation) and the near root as c/q (no b − √Δ cancellation).
/**
 * Distance along `ray` to where it enters the closed sphere: the smallest `t` in `[0, ray.tMax]`
 * with `origin + t·direction` in the sphere, `0` when the origin is inside (or on it), `Infinity` on
 * a miss (as `aabb.intersectRay`). `t` is in units of `direction` (any nonzero length). Accurate
 * for a small sphere far from the origin (no catastrophic cancellation; docs/accuracy.md measures
 * it); not padded for grazing rays. NaN input and the empty sphere are misses; never NaN.
 */
export function intersectRay(s: SphereLike, ray: RayLike): number {
  const r = s.radius, tMax = ray.tMax;
  if (!(r >= 0) || !(tMax >= 0)) return Infinity;
  const o = ray.origin, d = ray.direction;
  const fx = o[0] - s.center[0], fy = o[1] - s.center[1], fz = o[2] - s.center[2];
  const dx = d[0], dy = d[1], dz = d[2];
  const rr = r * r;
  const c = fx * fx + fy * fy + fz * fz - rr;
  if (c <= 0) return 0;
  const a = dx * dx + dy * dy + dz * dz;
  const b = -(fx * dx + fy * dy + fz * dz);
  if (!(b > 0 && a > 0)) return Infinity;
  // the point of the line nearest the centre, relative to it
  const k = b / a;
  const lx = fx + k * dx, ly = fy + k * dy, lz = fz + k * dz;
  const disc = rr - (lx * lx + ly * ly + lz * lz);
  if (!(disc >= 0)) return Infinity;
  const q = b + Math.sqrt(a * disc);
  const t = c / q;
  return t <= tMax ? t : Infinity;
}

/** True when the two spheres' stored numbers are equal (`===`, so `-0` equals `0`). */
export function exactEquals(a: SphereLike, b: SphereLike): boolean {
  return a.center[0] === b.center[0] && a.center[1] === b.center[1] && a.center[2] === b.center[2] && a.radius === b.radius;
}

/** JSON form of a {@link Sphere}. */
export interface SphereJSON {
  /** The centre, three numbers (non-finite values and −0 as strings). */
  center: (number | string)[];
  /** The radius (non-finite values and −0 as strings). */
  radius: number | string;
}

// The packed points of a factory: finite numbers (validate.checkNumbers), a whole number of points.
function checkPacked(points: unknown, where: string): ArrayLike<number> {
  const n = points !== null && typeof points === 'object' && typeof (points as ArrayLike<number>).length === 'number'
    ? (points as ArrayLike<number>).length
    : 0;
  if (n % 3 !== 0) throw new RangeError(`${where}: points must hold x, y, z per point (a multiple of 3 numbers), got ${n}`);
  return checkNumbers(points, n, where, 'points');
}

/** `Sphere { center: (x, y, z), radius: r }` in Node's `util.inspect` and `console.log`. */
function inspectSphere(this: Sphere): string {
  const d = this.data;
  return `Sphere { center: (${d[0]}, ${d[1]}, ${d[2]}), radius: ${d[3]} }`;
}

/**
 * A sphere stored in one `Float32Array(4)`: `center` (a {@link Vec3} view of `data[0..2]`) and
 * `radius` (`data[3]`). With no arguments it is the empty sphere. Methods forward to the free
 * functions above and mutate `this`.
 */
export class Sphere extends /*@__PURE__*/ inspectable<Sphere>(inspectSphere) {
  /** The four stored floats: `center.xyz, radius`. */
  readonly data: Float32Array;
  /** The centre (a view of `data[0..2]`). */
  readonly center: Vec3;

  /** `new Sphere()` is the empty sphere; `new Sphere(center, radius)` copies both (input rules: docs/conventions.md). TypeError when only one is given. */
  constructor(center?: ReadonlyNumArray | Iterable<number>, radius?: number) {
    super();
    const data = new Float32Array(4);
    this.data = data;
    this.center = Vec3.view(data.buffer, 0);
    if (center === undefined && radius === undefined) {
      data[3] = -Infinity;
      return;
    }
    if (center === undefined || radius === undefined) throw new TypeError('Sphere: give both center and radius, or neither');
    const c = checkNumbers(center, 3, 'Sphere', 'center');
    data[0] = c[0]; data[1] = c[1]; data[2] = c[2];
    data[3] = checkFloat32(radius, 'Sphere', 'radius');
  }

  /** The radius (stored as float32; negative for the empty sphere). */
  get radius(): number {
    return this.data[3];
  }
  /** Writes the radius (stored as float32). */
  set radius(r: number) {
    this.data[3] = r;
  }

  /** The fast bounding sphere of packed points (see {@link fromPoints}). */
  static fromPoints(points: ReadonlyNumArray): Sphere {
    return fromPoints(new Sphere(), checkPacked(points, 'Sphere.fromPoints'));
  }
  /** The minimal bounding sphere of packed points (see {@link fromPointsMinimal}). */
  static fromPointsMinimal(points: ReadonlyNumArray): Sphere {
    return fromPointsMinimal(new Sphere(), checkPacked(points, 'Sphere.fromPointsMinimal'));
  }
  /** The sphere around a box (see {@link fromAABB}); its corners are validated as `AABB`'s (±Infinity allowed). */
  static fromAABB(box: AABBLike): Sphere {
    if (box === null || typeof box !== 'object') throw new TypeError(`Sphere.fromAABB: box must be { min, max }, got ${box === null ? 'null' : typeof box}`);
    const min = checkNumbers(box.min, 3, 'Sphere.fromAABB', 'box.min', true), max = checkNumbers(box.max, 3, 'Sphere.fromAABB', 'box.max', true);
    return fromAABB(new Sphere(), { min, max });
  }
  /** The sphere from its JSON form (see {@link toJSON}), bit for bit. */
  static fromJSON(json: SphereJSON): Sphere {
    if (json === null || typeof json !== 'object' || !Array.isArray(json.center) || json.center.length !== 3) {
      throw new TypeError('Sphere.fromJSON: expected { center: [x, y, z], radius }');
    }
    const s = new Sphere();
    for (let i = 0; i < 3; i++) s.data[i] = fromJSONNumber(json.center[i], 'Sphere.fromJSON', `center[${i}]`);
    s.data[3] = fromJSONNumber(json.radius, 'Sphere.fromJSON', 'radius');
    return s;
  }

  /** The JSON form: `{ center: [x, y, z], radius }`, with `-0` and `±Infinity` as strings. */
  toJSON(): SphereJSON {
    const d = this.data;
    return { center: [toJSONNumber(d[0]), toJSONNumber(d[1]), toJSONNumber(d[2])], radius: toJSONNumber(d[3]) };
  }

  /** A copy of this sphere. */
  clone(): Sphere {
    return copy(new Sphere(), this);
  }
  /** Copies `s` into this one. */
  copy(s: SphereLike): this {
    return copy(this, s);
  }
  /** True when this sphere contains no point. */
  isEmpty(): boolean {
    return isEmpty(this);
  }
  /** True when this sphere and `s` share a point. */
  intersects(s: SphereLike): boolean {
    return intersects(this, s);
  }
  /** True when `p` lies in this closed sphere. */
  containsPoint(p: ReadonlyNumArray): boolean {
    return containsPoint(this, p);
  }
  /** Replaces this sphere by one containing its image under `m` (see {@link transform}). */
  transform(m: ReadonlyNumArray): this {
    return transform(this, this, m);
  }
  /** Entry distance of `ray` into this sphere, or Infinity (see {@link intersectRay}). */
  intersectRay(ray: RayLike): number {
    return intersectRay(this, ray);
  }
}
