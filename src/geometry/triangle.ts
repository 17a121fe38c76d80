/**
 * Triangles given by three points `a`, `b`, `c` (any array-likes of 3 numbers): the watertight
 * ray test, barycentric coordinates, the closest point and the area.
 *
 * Barycentric weights are `[b0, b1, b2]` of `a`, `b`, `c`: the point is `b0·a + b1·b + b2·c` with
 * `b0 + b1 + b2 = 1`. A triangle is front-facing for a ray when it is counter-clockwise seen from
 * the ray's origin (its normal `(b − a) × (c − a)` points against the ray's direction). Read
 * float32 (or any) inputs, compute in double, write once.
 *
 * Tiers: {@link intersectRay} is watertight; {@link intersectRayMollerTrumbore} is the cheaper
 * classic test, which can let a ray through a shared edge or vertex (the README's tier guide says
 * when each is enough; docs/bench measures both, leaks included).
 *
 * @module raymath/triangle
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { RayLike } from './ray.js';
import { rayTriangleEdges } from './watertight.js';

// --- The watertight ray test (src/geometry/watertight.ts) ------------------------------------

/**
 * Where the ray meets triangle `abc`, from either side: the distance `t` along the ray (in units of
 * `ray.direction`'s length) in `[0, ray.tMax]`, or `Infinity` on a miss; on a hit `outBary` (when
 * given) gets the weights `[b0, b1, b2]` of `a`, `b`, `c`, each in `[0, 1]`. Watertight: a ray through
 * a shared edge or vertex of a closed mesh hits a triangle around it. A hit iff the exact `t` lies in
 * `[0, ray.tMax]`; an origin on the triangle hits at `t = 0`. A ray in the plane, a degenerate
 * triangle, a zero direction and NaN miss; never NaN (docs/triangle.md). Culling: {@link intersectRayFrontFace}.
 * @returns `t` in `[0, ray.tMax]`, or `Infinity`.
 */
// Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1) 2013 (pbrt-v4 Triangle::Intersect).
export function intersectRay(ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary?: NumArray): number {
  return rayTriangleEdges(ray, a, b, c, outBary, false);
}

/**
 * {@link intersectRay} with backface culling: only a triangle that is counter-clockwise seen from
 * the ray's origin (normal `(b − a) × (c − a)` against the direction) is hit; the same `t` and
 * weights as `intersectRay` where it hits, `Infinity` for a back face. Still watertight over the
 * front faces of a closed mesh seen from outside.
 */
export function intersectRayFrontFace(ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary?: NumArray): number {
  return rayTriangleEdges(ray, a, b, c, outBary, true);
}

/**
 * The fast tier: Möller–Trumbore's test in double, from either side, with the same result shape as
 * {@link intersectRay} (`t` in `[0, ray.tMax]` or `Infinity`; weights `[b0, b1, b2]` of `a, b, c`
 * to `outBary` on a hit). NOT watertight: its edge tests are taken relative to vertex `a` of each
 * triangle, so the two triangles of a shared edge can both reject a ray through it (a hole of
 * rounding size in a closed mesh). No conservative `t`: an origin on the triangle may miss. A ray in
 * the plane (`det = 0`, no epsilon), a zero direction and any NaN miss. Never NaN. Allocates nothing.
 */
// Möller, Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1) 1997.
export function intersectRayMollerTrumbore(ray: RayLike, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray, outBary?: NumArray): number {
  const o = ray.origin, d = ray.direction;
  const dx = d[0], dy = d[1], dz = d[2];
  const ax = a[0], ay = a[1], az = a[2];
  const e1x = b[0] - ax, e1y = b[1] - ay, e1z = b[2] - az;
  const e2x = c[0] - ax, e2y = c[1] - ay, e2z = c[2] - az;
  const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  if (det === 0) return Infinity;
  const inv = 1 / det;
  const tx = o[0] - ax, ty = o[1] - ay, tz = o[2] - az;
  const u = (tx * px + ty * py + tz * pz) * inv;
  if (!(u >= 0 && u <= 1)) return Infinity;
  const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
  const v = (dx * qx + dy * qy + dz * qz) * inv;
  if (!(v >= 0 && u + v <= 1)) return Infinity;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  if (!(t >= 0 && t <= ray.tMax && t < Infinity)) return Infinity;
  if (outBary !== undefined) {
    outBary[0] = 1 - u - v;
    outBary[1] = u;
    outBary[2] = v;
  }
  return t;
}

// --- Queries ----------------------------------------------------------------------------------

/**
 * Area of triangle `abc`: `|(b − a) × (c − a)| / 2` in double. 0 for a degenerate triangle.
 */
export function area(a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): number {
  const ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
}

/**
 * Barycentric weights `[b0, b1, b2]` of `p` (p = b0·a + b1·b + b2·c) for a point in the triangle's
 * plane; a point off the plane gets the weights of its orthogonal projection. Not clamped (outside the
 * triangle one is negative); they sum to 1 up to rounding. Robust for slivers: each weight is its own
 * sub-triangle's area ratio (docs/triangle.md). Degenerate triangle: the weights of the nearest point
 * of its longest edge; all three vertices equal → `[1, 0, 0]`. Never NaN from finite input. `out`
 * may alias an input.
 * @returns `out`
 */
export function barycentric<T extends NumArray>(out: T, p: ReadonlyNumArray, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): T {
  const px = p[0], py = p[1], pz = p[2];
  const ax = a[0], ay = a[1], az = a[2], bx = b[0], by = b[1], bz = b[2], cx = c[0], cy = c[1], cz = c[2];
  const ux = bx - ax, uy = by - ay, uz = bz - az;
  const vx = cx - ax, vy = cy - ay, vz = cz - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const nn = nx * nx + ny * ny + nz * nz;
  if (!(nn > 0)) return barycentricDegenerate(out, p, a, b, c);
  // sub-triangles p b c (weight of a) and p c a (weight of b), p a b (weight of c); keep in sync with
  // closestPoint's region weights (test/geometry/triangle.test.ts "closestPoint decides its region by barycentric's weights")
  const pax = ax - px, pay = ay - py, paz = az - pz;
  const pbx = bx - px, pby = by - py, pbz = bz - pz;
  const pcx = cx - px, pcy = cy - py, pcz = cz - pz;
  const w0 = (pby * pcz - pbz * pcy) * nx + (pbz * pcx - pbx * pcz) * ny + (pbx * pcy - pby * pcx) * nz;
  const w1 = (pcy * paz - pcz * pay) * nx + (pcz * pax - pcx * paz) * ny + (pcx * pay - pcy * pax) * nz;
  const w2 = (pay * pbz - paz * pby) * nx + (paz * pbx - pax * pbz) * ny + (pax * pby - pay * pbx) * nz;
  out[0] = w0 / nn;
  out[1] = w1 / nn;
  out[2] = w2 / nn;
  return out;
}

// barycentric's zero-area case: the nearest point of the longest edge.
function barycentricDegenerate<T extends NumArray>(out: T, p: ReadonlyNumArray, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): T {
  const px = p[0], py = p[1], pz = p[2];
  const ax = a[0], ay = a[1], az = a[2], bx = b[0], by = b[1], bz = b[2], cx = c[0], cy = c[1], cz = c[2];
  const ab = (bx - ax) ** 2 + (by - ay) ** 2 + (bz - az) ** 2;
  const bc = (cx - bx) ** 2 + (cy - by) ** 2 + (cz - bz) ** 2;
  const ca = (ax - cx) ** 2 + (ay - cy) ** 2 + (az - cz) ** 2;
  // edge u → v with weight slots iu, iv
  let ux = ax, uy = ay, uz = az, vx = bx, vy = by, vz = bz, len = ab, iu = 0, iv = 1;
  if (bc > len) { ux = bx; uy = by; uz = bz; vx = cx; vy = cy; vz = cz; len = bc; iu = 1; iv = 2; }
  if (ca > len) { ux = cx; uy = cy; uz = cz; vx = ax; vy = ay; vz = az; len = ca; iu = 2; iv = 0; }
  let s = len > 0 ? ((px - ux) * (vx - ux) + (py - uy) * (vy - uy) + (pz - uz) * (vz - uz)) / len : 0;
  s = s > 0 ? (s < 1 ? s : 1) : 0;
  out[0] = 0; out[1] = 0; out[2] = 0;
  out[iu] = 1 - s;
  out[iv] += s;
  return out;
}

/**
 * The point of triangle `abc` (boundary included) nearest `p`, written to `out`: the orthogonal
 * projection onto the plane when its weights (by the sub-triangle areas of {@link barycentric},
 * robust for slivers) are all ≥ 0, else the nearest point of the three edges. A degenerate
 * triangle (zero area) is the union of its edges. Never NaN from finite input. `out` may alias an input.
 */
// The regions of Ericson, Real-Time Collision Detection (2005) §5.1.5, decided by weights that do
// not cancel on slivers (his d1·d4 − d3·d2 products do).
export function closestPoint<T extends NumArray>(out: T, p: ReadonlyNumArray, a: ReadonlyNumArray, b: ReadonlyNumArray, c: ReadonlyNumArray): T {
  const px = p[0], py = p[1], pz = p[2];
  const ax = a[0], ay = a[1], az = a[2], bx = b[0], by = b[1], bz = b[2], cx = c[0], cy = c[1], cz = c[2];
  const ux = bx - ax, uy = by - ay, uz = bz - az;
  const vx = cx - ax, vy = cy - ay, vz = cz - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const nn = nx * nx + ny * ny + nz * nz;
  if (nn > 0) {
    // barycentric's weights, not divided by n · n: keep in sync with barycentric (test/geometry/triangle.test.ts
    // "closestPoint decides its region by barycentric's weights")
    const pax = ax - px, pay = ay - py, paz = az - pz;
    const pbx = bx - px, pby = by - py, pbz = bz - pz;
    const pcx = cx - px, pcy = cy - py, pcz = cz - pz;
    const w0 = (pby * pcz - pbz * pcy) * nx + (pbz * pcx - pbx * pcz) * ny + (pbx * pcy - pby * pcx) * nz;
    const w1 = (pcy * paz - pcz * pay) * nx + (pcz * pax - pcx * paz) * ny + (pcx * pay - pcy * pax) * nz;
    const w2 = (pay * pbz - paz * pby) * nx + (paz * pbx - pax * pbz) * ny + (pax * pby - pay * pbx) * nz;
    if (w0 >= 0 && w1 >= 0 && w2 >= 0) {
      // the projection p − ((p − a) · n / n · n) n: its error is that of the offset, not of the vertices
      const k = (pax * nx + pay * ny + paz * nz) / nn;
      return write(out, px + k * nx, py + k * ny, pz + k * nz);
    }
  }
  return closestPointOnEdges(out, px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz);
}

function write<T extends NumArray>(out: T, x: number, y: number, z: number): T {
  out[0] = x; out[1] = y; out[2] = z;
  return out;
}

// closestPoint outside the face (and for a zero-area triangle): the nearest point of the three edges.
// Positional: reading the four arrays again here measured slower (triangle.closestPoint, bench family triangle).
function closestPointOnEdges<T extends NumArray>(
  out: T, px: number, py: number, pz: number, ax: number, ay: number, az: number, bx: number, by: number, bz: number, cx: number, cy: number, cz: number,
): T {
  let best = Infinity, qx = ax, qy = ay, qz = az;
  for (let e = 0; e < 3; e++) {
    const ux = e === 0 ? ax : e === 1 ? bx : cx, uy = e === 0 ? ay : e === 1 ? by : cy, uz = e === 0 ? az : e === 1 ? bz : cz;
    const vx = e === 0 ? bx : e === 1 ? cx : ax, vy = e === 0 ? by : e === 1 ? cy : ay, vz = e === 0 ? bz : e === 1 ? cz : az;
    const ex = vx - ux, ey = vy - uy, ez = vz - uz;
    const len = ex * ex + ey * ey + ez * ez;
    let s = len > 0 ? ((px - ux) * ex + (py - uy) * ey + (pz - uz) * ez) / len : 0;
    s = s > 0 ? (s < 1 ? s : 1) : 0;
    const x = ux + s * ex, y = uy + s * ey, z = uz + s * ez;
    const dd = (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2;
    if (dd < best) { best = dd; qx = x; qy = y; qz = z; }
  }
  return write(out, qx, qy, qz);
}
