/**
 * Ray/triangle references, independent of src: the exact ray–triangle test on float32 inputs in
 * BigInt integers (every float32 is an integer multiple of 2^-149), closed test meshes (icosphere,
 * subdivided cube, a far-from-origin grid), rays aimed exactly at their shared edges and vertices,
 * and a float64 closest-point reference.
 */
import { grid, type Mesh } from './normals.js';
import { Rng } from './rng.js';
import { add as radd, div as rdiv, exact, mul as rmul, ONE, sign as rsign, sub as rsub, toNumber, ZERO, type Rational } from './exact.js';

const SCALE = 2 ** 149;

/** The float32 value `x` as the integer `x · 2^149` (throws if `x` is not a finite float32). */
function big(x: number): bigint {
  if (Math.fround(x) !== x) throw new RangeError(`exact triangle oracle: ${x} is not a float32`);
  return BigInt(x * SCALE);
}

function ratio(num: bigint, den: bigint): number {
  // num / den to double, correctly rounded enough for error measurement (≥ 60 significant bits)
  if (num === 0n) return 0;
  const neg = (num < 0n) !== (den < 0n);
  let n = num < 0n ? -num : num;
  let d = den < 0n ? -den : den;
  const shift = d.toString(2).length - n.toString(2).length + 64;
  if (shift > 0) n <<= BigInt(shift);
  else d <<= BigInt(-shift);
  const q = Number(n / d) * 2 ** -shift;
  return neg ? -q : q;
}

export interface ExactHit {
  /** the ray's line meets the closed triangle at t ≥ 0 (tMax = ∞) */
  hit: boolean;
  /** the ray lies in the triangle's plane (no transversal answer) */
  coplanar: boolean;
  /** the exact t rounded to double (Infinity on a miss) */
  t: number;
  /** exact barycentric weights rounded to double (of a, b, c) */
  bary: [number, number, number];
  /** sign of D·N, N = (b − a) × (c − a): −1 front face, +1 back face, 0 edge-on */
  facing: number;
}

/**
 * Exact ray–triangle intersection for float32 inputs: the signed volumes D·(B'×C'), D·(C'×A'),
 * D·(A'×B') (X' = X − O) decide whether the line crosses the closed triangle; t = A'·(B'×C') / D·N.
 */
export function exactRayTriangle(o: ArrayLike<number>, d: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): ExactHit {
  const ox = big(o[0]), oy = big(o[1]), oz = big(o[2]);
  const dx = big(d[0]), dy = big(d[1]), dz = big(d[2]);
  const ax = big(a[0]) - ox, ay = big(a[1]) - oy, az = big(a[2]) - oz;
  const bx = big(b[0]) - ox, by = big(b[1]) - oy, bz = big(b[2]) - oz;
  const cx = big(c[0]) - ox, cy = big(c[1]) - oy, cz = big(c[2]) - oz;
  // B'×C', C'×A', A'×B'
  const bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
  const cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
  const abx = ay * bz - az * by, aby = az * bx - ax * bz, abz = ax * by - ay * bx;
  const w0 = dx * bcx + dy * bcy + dz * bcz;
  const w1 = dx * cax + dy * cay + dz * caz;
  const w2 = dx * abx + dy * aby + dz * abz;
  const det = w0 + w1 + w2;
  const facing = det > 0n ? 1 : det < 0n ? -1 : 0;
  const miss: ExactHit = { hit: false, coplanar: false, t: Infinity, bary: [NaN, NaN, NaN], facing };
  if ((w0 < 0n || w1 < 0n || w2 < 0n) && (w0 > 0n || w1 > 0n || w2 > 0n)) return miss;
  if (det === 0n) return { ...miss, coplanar: true };
  const tn = ax * bcx + ay * bcy + az * bcz; // A'·(B'×C')
  if (tn !== 0n && (tn < 0n) !== (det < 0n)) return miss;
  return { hit: true, coplanar: false, t: ratio(tn, det), bary: [ratio(w0, det), ratio(w1, det), ratio(w2, det)], facing };
}

/** True when the triangle's three float32 vertices are exactly collinear (or coincide). */
export function exactDegenerate(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): boolean {
  const ux = big(b[0]) - big(a[0]), uy = big(b[1]) - big(a[1]), uz = big(b[2]) - big(a[2]);
  const vx = big(c[0]) - big(a[0]), vy = big(c[1]) - big(a[1]), vz = big(c[2]) - big(a[2]);
  return uy * vz - uz * vy === 0n && uz * vx - ux * vz === 0n && ux * vy - uy * vx === 0n;
}

// --- Closed meshes ----------------------------------------------------------------------------

function weld(pos: number[][], tris: number[][]): Mesh {
  const key = new Map<string, number>(), out: number[] = [], remap: number[] = [];
  pos.forEach((p, i) => {
    const f = p.map(Math.fround), k = f.join(',');
    let j = key.get(k);
    if (j === undefined) { j = out.length / 3; key.set(k, j); out.push(...f); }
    remap[i] = j;
  });
  return { positions: Float32Array.from(out), indices: Uint32Array.from(tris.flatMap((t) => t.map((i) => remap[i]))) };
}

/** Icosphere of radius `r` about `center`: the icosahedron subdivided `level` times, outward winding. */
export function icosphere(level: number, r = 1, center: readonly number[] = [0, 0, 0]): Mesh {
  const g = (1 + Math.sqrt(5)) / 2;
  let verts: number[][] = [[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0], [0, -1, g], [0, 1, g], [0, -1, -g], [0, 1, -g], [g, 0, -1],
    [g, 0, 1], [-g, 0, -1], [-g, 0, 1]];
  let faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
    [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];
  const unit = (v: number[]) => { const l = Math.hypot(v[0], v[1], v[2]); return v.map((x) => x / l); };
  verts = verts.map(unit);
  for (let s = 0; s < level; s++) {
    const mid = new Map<string, number>();
    const m = (i: number, j: number) => {
      const k = i < j ? `${i},${j}` : `${j},${i}`;
      let v = mid.get(k);
      if (v === undefined) { v = verts.length; verts.push(unit(verts[i].map((x, q) => (x + verts[j][q]) / 2))); mid.set(k, v); }
      return v;
    };
    const next: number[][] = [];
    for (const [a, b, c] of faces) {
      const ab = m(a, b), bc = m(b, c), ca = m(c, a);
      next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    faces = next;
  }
  return weld(verts.map((v) => v.map((x, q) => center[q] + r * x)), faces);
}

/** The cube [−1, 1]³ with each face an n×n grid of quads split along alternating diagonals, welded, outward. */
export function subdividedCube(n: number, jitter = 0, seed = 5): Mesh {
  const rng = new Rng(seed);
  const pos: number[][] = [], tris: number[][] = [];
  // per face: normal axis k, sign s; u, v axes chosen so u × v = s·e_k (outward, counter-clockwise)
  for (let k = 0; k < 3; k++) {
    for (const s of [-1, 1]) {
      const u = (k + (s > 0 ? 1 : 2)) % 3, v = (k + (s > 0 ? 2 : 1)) % 3;
      const base = pos.length;
      for (let j = 0; j <= n; j++) {
        for (let i = 0; i <= n; i++) {
          const p = [0, 0, 0];
          p[k] = s; p[u] = -1 + (2 * i) / n; p[v] = -1 + (2 * j) / n;
          pos.push(p);
        }
      }
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const a = base + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
          if ((i + j) % 2) tris.push([a, b, d], [a, d, c]);
          else tris.push([a, b, c], [b, d, c]);
        }
      }
    }
  }
  const m = weld(pos, tris);
  if (jitter > 0) for (let i = 0; i < m.positions.length; i++) m.positions[i] = Math.fround(m.positions[i] * (1 + jitter * rng.range(-1, 1)));
  return m;
}

/**
 * A heightfield of `w`×`h` quads (2·w·h triangles) with float32 vertices far from the origin:
 * x, y from `origin` in steps of `step`, z a bumpy height; the grid's own positions are rounded to
 * float32, so quads are not planar and edges are not axis-aligned after rounding.
 */
export function farGrid(w: number, h: number, origin: readonly number[] = [1e5, -7.3e4, 3.1e4], step = 0.37, seed = 11): Mesh {
  const rng = new Rng(seed);
  const bumps = Array.from({ length: (w + 1) * (h + 1) }, () => rng.range(-0.2, 0.2));
  return grid(w, h, (i, j) => [origin[0] + i * step + 0.05 * Math.sin(j), origin[1] + j * step, origin[2] + bumps[j * (w + 1) + i] + 0.3 * Math.sin(0.1 * i)]);
}

// --- Rays aimed at shared edges and vertices ---------------------------------------------------

export interface AimedRay {
  origin: Float32Array;
  direction: Float32Array;
  tMax: number;
  /** the triangles around the aimed-at vertex or edge (the ones the ray can meet there) */
  around: number[];
  kind: 'vertex' | 'edge';
}

/** Triangles around each vertex and each edge of a mesh. */
export function adjacency(mesh: Mesh): { byVertex: number[][]; byEdge: Map<string, number[]>; edges: [number, number][] } {
  const nv = mesh.positions.length / 3, byVertex: number[][] = Array.from({ length: nv }, () => []);
  const byEdge = new Map<string, number[]>(), edges: [number, number][] = [];
  const I = mesh.indices;
  for (let t = 0; t < I.length / 3; t++) {
    for (let k = 0; k < 3; k++) {
      const i = I[3 * t + k], j = I[3 * t + ((k + 1) % 3)];
      byVertex[i].push(t);
      const key = i < j ? `${i},${j}` : `${j},${i}`;
      let l = byEdge.get(key);
      if (!l) { l = []; byEdge.set(key, l); edges.push(i < j ? [i, j] : [j, i]); }
      l.push(t);
    }
  }
  return { byVertex, byEdge, edges };
}

/**
 * `n` float32 rays aimed at shared vertices and edges of `mesh` (half each): the target is a vertex
 * or a point of an edge (its midpoint, or a random point of it), the origin a float32 point at
 * distance `dist` in a random direction from the target (above it, `+z` side, when `above`), and the
 * direction the float32-rounded target − origin. Only vertices and edges with a closed fan (an edge
 * with two triangles, a vertex all of whose edges do) are aimed at.
 */
export function aimedRays(mesh: Mesh, n: number, seed: number, dist: number, above = false): AimedRay[] {
  const rng = new Rng(seed), P = mesh.positions;
  const { byVertex, byEdge, edges } = adjacency(mesh);
  const closedEdges = edges.filter(([i, j]) => byEdge.get(`${i},${j}`)!.length === 2);
  const onBoundary = new Set<number>();
  for (const [i, j] of edges) if (byEdge.get(`${i},${j}`)!.length !== 2) { onBoundary.add(i); onBoundary.add(j); }
  const inner = byVertex.map((_, i) => i).filter((i) => !onBoundary.has(i) && byVertex[i].length > 0);
  const out: AimedRay[] = [];
  for (let r = 0; r < n; r++) {
    let target: number[], around: number[], kind: 'vertex' | 'edge';
    if (r % 2 === 0) {
      const v = inner[rng.int(inner.length)];
      target = [P[3 * v], P[3 * v + 1], P[3 * v + 2]];
      around = byVertex[v];
      kind = 'vertex';
    } else {
      const [i, j] = closedEdges[rng.int(closedEdges.length)];
      const s = rng.next() < 0.5 ? 0.5 : rng.next();
      target = [0, 1, 2].map((q) => P[3 * i + q] + s * (P[3 * j + q] - P[3 * i + q]));
      around = byEdge.get(`${i},${j}`)!;
      kind = 'edge';
    }
    const u = rng.unitVec3();
    if (above) u[2] = Math.abs(u[2]) + 0.3;
    const origin = Float32Array.of(target[0] + dist * u[0], target[1] + dist * u[1], target[2] + dist * u[2]);
    const direction = Float32Array.of(target[0] - origin[0], target[1] - origin[1], target[2] - origin[2]);
    out.push({ origin, direction, tMax: Infinity, around, kind });
  }
  return out;
}

/** The vertices of triangle `t` of `mesh` as three float32 3-vectors (views). */
export function triangleOf(mesh: Mesh, t: number): [Float32Array, Float32Array, Float32Array] {
  const I = mesh.indices, P = mesh.positions;
  return [P.subarray(3 * I[3 * t], 3 * I[3 * t] + 3), P.subarray(3 * I[3 * t + 1], 3 * I[3 * t + 1] + 3), P.subarray(3 * I[3 * t + 2], 3 * I[3 * t + 2] + 3)];
}

/**
 * The exact oracle's answer for an aimed ray: does it cross the surface at its target, meeting a
 * triangle around it? `undefined` when the ray does not cross there but may only touch: the
 * triangles around do not all face the ray the same way (a silhouette vertex or edge, where a ray
 * through the exact point touches the surface and a ray beside it may pass), or one is edge-on.
 */
export function exactMeetsAround(mesh: Mesh, ray: AimedRay): boolean | undefined {
  let any = false, facing = 0;
  for (const t of ray.around) {
    const [a, b, c] = triangleOf(mesh, t);
    const e = exactRayTriangle(ray.origin, ray.direction, a, b, c);
    if (e.facing === 0 || (facing !== 0 && e.facing !== facing)) return undefined;
    facing = e.facing;
    if (e.hit) any = true;
  }
  return any;
}

// --- Closest point (float64) ------------------------------------------------------------------

function segClosest(p: number[], u: number[], v: number[]): number[] {
  const e = [v[0] - u[0], v[1] - u[1], v[2] - u[2]];
  const l = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  let s = l > 0 ? ((p[0] - u[0]) * e[0] + (p[1] - u[1]) * e[1] + (p[2] - u[2]) * e[2]) / l : 0;
  s = Math.min(1, Math.max(0, s));
  return [u[0] + s * e[0], u[1] + s * e[1], u[2] + s * e[2]];
}

/**
 * Distance from `p` to the closed triangle in float64, by a different route than Ericson's regions:
 * solve the 2×2 normal equations for the plane projection (Gram matrix); if its weights are all
 * ≥ 0 that is the answer, else the nearest of the three edges.
 */
export function distanceToTriangle64(p: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number {
  const P = [p[0], p[1], p[2]], A = [a[0], a[1], a[2]], B = [b[0], b[1], b[2]], C = [c[0], c[1], c[2]];
  const u = [B[0] - A[0], B[1] - A[1], B[2] - A[2]], v = [C[0] - A[0], C[1] - A[1], C[2] - A[2]], w = [P[0] - A[0], P[1] - A[1], P[2] - A[2]];
  const dot = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  const uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
  const det = uu * vv - uv * uv;
  const dist = (q: number[]) => Math.hypot(P[0] - q[0], P[1] - q[1], P[2] - q[2]);
  if (det > 1e-12 * uu * vv) {
    const s = (vv * wu - uv * wv) / det, t = (uu * wv - uv * wu) / det;
    if (s >= 0 && t >= 0 && s + t <= 1) return dist([A[0] + s * u[0] + t * v[0], A[1] + s * u[1] + t * v[1], A[2] + s * u[2] + t * v[2]]);
  }
  return Math.min(dist(segClosest(P, A, B)), dist(segClosest(P, B, C)), dist(segClosest(P, C, A)));
}

// --- Accuracy inputs --------------------------------------------------------------------------

export interface TriangleCase {
  origin: Float32Array;
  direction: Float32Array;
  tMax: number;
  a: Float32Array;
  b: Float32Array;
  c: Float32Array;
}

export type TriangleRegime = 'random' | 'sliver (height 1e-4 of length)' | 'nearly parallel (1e-4 rad)' | 'far from origin (1e5)';

/**
 * `n` float32 rays aimed at a random interior point of a float32 triangle (weights ≥ 0.05, so the
 * exact answer is a hit): random triangles in [−1, 1]³; slivers (the third vertex 1e-4 of the edge
 * length off the edge); rays at 1e-4 rad to the plane; triangles of size 1 at 1e5 from the origin.
 */
export function triangleCases(rng: Rng, n: number, regime: TriangleRegime): TriangleCase[] {
  const out: TriangleCase[] = [];
  while (out.length < n) {
    let a = rng.vec3(), b = rng.vec3(), c = rng.vec3();
    if (regime === 'sliver (height 1e-4 of length)') {
      const s = rng.range(0.2, 0.8), u = rng.unitVec3(), l = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      c = Float32Array.of(a[0] + s * (b[0] - a[0]) + 1e-4 * l * u[0], a[1] + s * (b[1] - a[1]) + 1e-4 * l * u[1], a[2] + s * (b[2] - a[2]) + 1e-4 * l * u[2]);
    } else if (regime === 'far from origin (1e5)') {
      const base = [1e5 * rng.range(-1, 1), 1e5 * rng.range(-1, 1), 1e5 * rng.range(-1, 1)];
      a = Float32Array.of(base[0] + a[0], base[1] + a[1], base[2] + a[2]);
      b = Float32Array.of(base[0] + b[0], base[1] + b[1], base[2] + b[2]);
      c = Float32Array.of(base[0] + c[0], base[1] + c[1], base[2] + c[2]);
    }
    if (exactDegenerate(a, b, c)) continue;
    let w0 = rng.range(0.05, 1), w1 = rng.range(0.05, 1), w2 = rng.range(0.05, 1);
    const s = w0 + w1 + w2; w0 /= s; w1 /= s; w2 /= s;
    const p = [0, 1, 2].map((k) => w0 * a[k] + w1 * b[k] + w2 * c[k]);
    let dir: number[];
    if (regime === 'nearly parallel (1e-4 rad)') {
      const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      const nrm = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      const ln = Math.hypot(nrm[0], nrm[1], nrm[2]), lu = Math.hypot(u[0], u[1], u[2]);
      const sg = rng.next() < 0.5 ? -1 : 1;
      dir = [0, 1, 2].map((k) => u[k] / lu + sg * 1e-4 * (nrm[k] / ln));
    } else {
      const r = rng.unitVec3();
      dir = [r[0], r[1], r[2]];
    }
    const dist = rng.range(0.5, 3);
    const origin = Float32Array.of(p[0] - dist * dir[0], p[1] - dist * dir[1], p[2] - dist * dir[2]);
    const direction = Float32Array.of(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]);
    out.push({ origin, direction, tMax: Infinity, a, b, c });
  }
  return out;
}

export const TRIANGLE_REGIMES: readonly TriangleRegime[] = ['random', 'sliver (height 1e-4 of length)', 'nearly parallel (1e-4 rad)', 'far from origin (1e5)'];

/** The closed test meshes of the watertightness measurements, with the ray distance used for each. */
export function watertightMeshes(): { name: string; mesh: Mesh; dist: number; above: boolean }[] {
  return [
    { name: 'icosphere (1280 triangles)', mesh: icosphere(3), dist: 3, above: false },
    { name: 'subdivided cube (6×8×8×2, jittered)', mesh: subdividedCube(8, 1e-3), dist: 4, above: false },
    { name: 'grid of 10^5 triangles at 1e5', mesh: farGrid(224, 224), dist: 20, above: true },
  ];
}

/**
 * The exact line–triangle crossing for any finite double inputs (exact rationals): the weights of
 * the line's crossing point in the triangle's plane (rounded to double; all ≥ 0 when the line meets
 * the closed triangle) and the signed parameter `t = ((a − o) · n) / (d · n)`, n = (b − a) × (c − a),
 * exactly (null when the line is parallel to the plane).
 */
export function exactLineTriangle(o: ArrayLike<number>, d: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>,
  c: ArrayLike<number>): { bary: [number, number, number]; t: Rational | null } {
  const v = (p: ArrayLike<number>) => [0, 1, 2].map((k) => rsub(exact(p[k]), exact(o[k])));
  const A = v(a), B = v(b), C = v(c), D = [0, 1, 2].map((k) => exact(d[k]));
  const cross = (x: Rational[], y: Rational[]) => [rsub(rmul(x[1], y[2]), rmul(x[2], y[1])), rsub(rmul(x[2], y[0]), rmul(x[0], y[2])),
    rsub(rmul(x[0], y[1]), rmul(x[1], y[0]))];
  const dot = (x: Rational[], y: Rational[]) => radd(radd(rmul(x[0], y[0]), rmul(x[1], y[1])), rmul(x[2], y[2]));
  const w0 = dot(D, cross(B, C)), w1 = dot(D, cross(C, A)), w2 = dot(D, cross(A, B));
  const den = radd(radd(w0, w1), w2);
  if (den.num === 0n) return { bary: [NaN, NaN, NaN], t: null };
  return { bary: [toNumber(rdiv(w0, den)), toNumber(rdiv(w1, den)), toNumber(rdiv(w2, den))], t: rdiv(dot(A, cross(B, C)), den) };
}

/**
 * Distance from `p` to the closed triangle, exactly (BigInt rationals, rounded once at the end):
 * the plane projection from the exact Gram system when its weights are all ≥ 0, else the nearest
 * of the three edges, each clamped exactly. For any finite double inputs; slow (a reference).
 */
export function exactDistanceToTriangle(p: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number {
  const X = (q: ArrayLike<number>) => [0, 1, 2].map((k) => exact(q[k]));
  const P = X(p), A = X(a), B = X(b), C = X(c);
  const vsub = (x: Rational[], y: Rational[]) => [0, 1, 2].map((k) => rsub(x[k], y[k]));
  const dot = (x: Rational[], y: Rational[]) => radd(radd(rmul(x[0], y[0]), rmul(x[1], y[1])), rmul(x[2], y[2]));
  const axpy = (s: Rational, x: Rational[], y: Rational[]) => [0, 1, 2].map((k) => radd(y[k], rmul(s, x[k])));
  const u = vsub(B, A), v = vsub(C, A), w = vsub(P, A);
  const uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
  const det = rsub(rmul(uu, vv), rmul(uv, uv));
  if (rsign(det) > 0) {
    const s = rdiv(rsub(rmul(vv, wu), rmul(uv, wv)), det), t = rdiv(rsub(rmul(uu, wv), rmul(uv, wu)), det);
    if (rsign(s) >= 0 && rsign(t) >= 0 && rsign(rsub(ONE, radd(s, t))) >= 0) {
      const r = vsub(w, axpy(t, v, axpy(s, u, [ZERO, ZERO, ZERO])));
      return Math.sqrt(toNumber(dot(r, r)));
    }
  }
  let best: Rational | null = null;
  for (const [U, V] of [[A, B], [B, C], [C, A]]) {
    const e = vsub(V, U), ee = dot(e, e);
    let s = rsign(ee) > 0 ? rdiv(dot(vsub(P, U), e), ee) : ZERO;
    if (rsign(s) < 0) s = ZERO;
    if (rsign(rsub(ONE, s)) < 0) s = ONE;
    const r = vsub(P, axpy(s, e, U));
    const d2 = dot(r, r);
    if (best === null || rsub(d2, best).num < 0n) best = d2;
  }
  return Math.sqrt(toNumber(best as Rational));
}
