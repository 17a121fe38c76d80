/**
 * Ray–triangle: raymath's watertight test (Woop et al. 2013) and its Möller–Trumbore fast tier
 * against three's Ray.intersectTriangle (also Woop-based); the nearest hit of a 10^5-triangle
 * mesh (batch.intersectRayTriangles against a three.js loop, and against the ray–box test of the
 * triangles' bounding boxes, what a box broad phase costs per element); closestPoint. Two rows
 * only read a single call's inputs, raymath's (Float32Array) and three's (object fields), the
 * floor under any test on each storage.
 * Accuracy: leaks through shared edges and vertices of closed meshes (exact oracle), t and
 * barycentric errors against the exact oracle, closestPoint's distance error against float64.
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import * as rt from '../src/geometry/triangle.js';
import * as rb from '../src/kernels/batch.js';
import { Rng } from '../oracle/rng.js';
import {
  aimedRays, exactMeetsAround, exactRayTriangle, triangleCases, triangleOf, watertightMeshes, distanceToTriangle64,
  farGrid, TRIANGLE_REGIMES, type AimedRay, type TriangleCase,
} from '../oracle/triangle.js';
import type { Mesh } from '../oracle/normals.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

interface RayIn {
  origin: ArrayLike<number>;
  direction: ArrayLike<number>;
  tMax: number;
}

const tRay = /*@__PURE__*/ new THREE.Ray();
const tA = /*@__PURE__*/ new THREE.Vector3(), tB = /*@__PURE__*/ new THREE.Vector3(), tC = /*@__PURE__*/ new THREE.Vector3(),
  tHit = /*@__PURE__*/ new THREE.Vector3();

/** three's Ray.intersectTriangle (both sides) as a distance: |hit − origin| / |direction|, Infinity on a miss. */
export function threeIntersect(ray: RayIn, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number {
  tRay.origin.set(ray.origin[0], ray.origin[1], ray.origin[2]);
  tRay.direction.set(ray.direction[0], ray.direction[1], ray.direction[2]);
  tA.set(a[0], a[1], a[2]); tB.set(b[0], b[1], b[2]); tC.set(c[0], c[1], c[2]);
  const hit = tRay.intersectTriangle(tA, tB, tC, false, tHit);
  if (hit === null) return Infinity;
  return hit.distanceTo(tRay.origin) / tRay.direction.length();
}

type Method = [name: string, lib: 'raymath' | 'three', timed: string,
  f: (ray: RayIn, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>) => number];
const bary = new Float64Array(3);
export const TRIANGLE_METHODS: Method[] = [
  ['raymath intersectRay (watertight)', 'raymath', 'intersectRay', (r, a, b, c) => rt.intersectRay(r, a, b, c, bary)],
  ['three Ray.intersectTriangle (Woop)', 'three', 'Ray.intersectTriangle', threeIntersect],
  ['raymath intersectRayMollerTrumbore (fast tier)', 'raymath', 'intersectRayMollerTrumbore', (r, a, b, c) => rt.intersectRayMollerTrumbore(r, a, b, c, bary)],
];

/** How many aimed rays the exact oracle says meet the surface around their target while `f` misses every triangle there. */
export function countLeaks(mesh: Mesh, rays: readonly AimedRay[], exact: readonly (boolean | undefined)[], f: Method[3]): { leaks: number; decided: number } {
  let leaks = 0, decided = 0;
  for (let r = 0; r < rays.length; r++) {
    if (!exact[r]) continue;
    decided++;
    let hit = false;
    for (const t of rays[r].around) {
      const [a, b, c] = triangleOf(mesh, t);
      if (f(rays[r], a, b, c) !== Infinity) { hit = true; break; }
    }
    if (!hit) leaks++;
  }
  return { leaks, decided };
}

const WATERTIGHT = 'ray–triangle watertightness';
const T_ERR = 'ray–triangle t';
const B_ERR = 'ray–triangle barycentrics';
const CLOSEST = 'triangle closestPoint';

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  // leaks: 2n rays per mesh, n at vertices and n at edges
  for (const [k, { name, mesh, dist, above }] of watertightMeshes().entries()) {
    const rays = aimedRays(mesh, 2 * opts.n, opts.seed + 100 + k, dist, above);
    const exact = rays.map((r) => exactMeetsAround(mesh, r));
    for (const kind of ['vertex', 'edge'] as const) {
      const sel = rays.map((_r, i) => i).filter((i) => rays[i].kind === kind);
      const rs = sel.map((i) => rays[i]), ex = sel.map((i) => exact[i]);
      for (const [method, lib, , f] of TRIANGLE_METHODS) {
        const rate = new Rate();
        const { leaks, decided } = countLeaks(mesh, rs, ex, f);
        rate.samples = decided; rate.wrong = leaks;
        rows.push(rate.summary(WATERTIGHT, method, lib, `${name}, at ${kind === 'vertex' ? 'vertices' : 'edges'}`,
          'leak rate: rays the exact oracle says meet the closed surface at a shared edge/vertex that miss every triangle there'));
      }
    }
  }
  // t and barycentric errors against the exact oracle
  const rng = new Rng(opts.seed + 200);
  for (const regime of TRIANGLE_REGIMES) {
    const cases = triangleCases(rng, opts.n, regime);
    const exact = cases.map((c) => exactRayTriangle(c.origin, c.direction, c.a, c.b, c.c));
    for (const [method, lib, , f] of TRIANGLE_METHODS) {
      const et = new Errors(), eb = new Errors();
      const hasBary = lib !== 'three';
      cases.forEach((c, i) => {
        const e = exact[i];
        if (!e.hit) return;
        bary.fill(NaN);
        const t = f(c, c.a, c.b, c.c);
        et.add(t === Infinity ? Infinity : Math.abs(t - e.t) / e.t);
        if (hasBary) eb.add(t === Infinity ? Infinity : Math.max(Math.abs(bary[0] - e.bary[0]), Math.abs(bary[1] - e.bary[1]), Math.abs(bary[2] - e.bary[2])));
      });
      rows.push(et.summary(T_ERR, method, lib, regime, 'relative error of t vs the exact rational t (a miss of an exact hit counts as ∞)'));
      if (hasBary) rows.push(eb.summary(B_ERR, method, lib, regime, 'largest absolute barycentric error vs exact (a miss counts as ∞)'));
    }
  }
  // closestPoint vs the float64 reference
  const rc = new Rng(opts.seed + 300), q = new Float64Array(3);
  for (const regime of ['random', 'sliver (height 1e-4 of length)'] as const) {
    const cases = triangleCases(rc, opts.n, regime);
    const e = new Errors();
    for (const c of cases) {
      const p = rc.vec3(-2, 2);
      rt.closestPoint(q, p, c.a, c.b, c.c);
      const got = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), want = distanceToTriangle64(p, c.a, c.b, c.c);
      e.add(Math.abs(got - want) / Math.max(want, 1e-30));
    }
    rows.push(e.summary(CLOSEST, 'raymath closestPoint (projection, else nearest edge)', 'raymath', regime, 'relative distance error vs float64 reference'));
  }
  return rows;
}

function rayTrianglePool(rng: Rng): TriangleCase[] {
  // half hits, half misses: aimed inside, or at a point beyond an edge. Every case is built by the
  // same literal, so all share one hidden class, as three's rays (all THREE.Ray) do: a spread copy
  // has another, and would make raymath's property reads polymorphic where three's are not
  const hits = triangleCases(rng, POOL / 2, 'random');
  const misses = triangleCases(rng, POOL / 2, 'random').map((c) => {
    const d = Float32Array.of(c.direction[0] + rng.range(-1, 1), c.direction[1] + rng.range(-1, 1), c.direction[2] + rng.range(-1, 1));
    return { ...c, direction: d };
  });
  const all: TriangleCase[] = [];
  const same = (c: TriangleCase): TriangleCase => ({ origin: c.origin, direction: c.direction, tMax: c.tMax, a: c.a, b: c.b, c: c.c });
  for (let i = 0; i < POOL / 2; i++) all.push(same(hits[i]), same(misses[i]));
  return all;
}

/**
 * The floor under any ray–triangle test on raymath's inputs: only read the 16 inputs (15
 * Float32Array elements over five arrays, and tMax) and add them, no arithmetic of a test.
 */
export function readRayTriangleInputs(ray: RayIn, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number {
  const o = ray.origin, d = ray.direction;
  return o[0] + o[1] + o[2] + d[0] + d[1] + d[2] + a[0] + a[1] + a[2] + b[0] + b[1] + b[2] + c[0] + c[1] + c[2] + ray.tMax;
}

/** The same floor on three's storage: the 15 object fields (doubles) its `Ray.intersectTriangle` reads. */
interface V3 { x: number; y: number; z: number }
export function readThreeRayTriangleInputs(ray: { origin: V3; direction: V3 }, a: V3, b: V3, c: V3): number {
  const o = ray.origin, d = ray.direction;
  return o.x + o.y + o.z + d.x + d.y + d.z + a.x + a.y + a.z + b.x + b.y + b.z + c.x + c.y + c.z;
}

function speed(): SpeedCase[] {
  const rng = new Rng(91);
  const C = rayTrianglePool(rng);
  const out = new Float64Array(3);
  const tRays = C.map((c) => new THREE.Ray(new THREE.Vector3(...c.origin), new THREE.Vector3(...c.direction)));
  const tv = C.map((c) => [new THREE.Vector3(...c.a), new THREE.Vector3(...c.b), new THREE.Vector3(...c.c)]);
  const target = new THREE.Vector3();
  // one mesh of 10^5 triangles, one ray into it
  const mesh = farGrid(224, 224, [0, 0, 0], 0.05);
  const P = mesh.positions, I = mesh.indices, n = I.length / 3;
  const ray = { origin: Float32Array.of(5.3, 6.1, 3), direction: Float32Array.of(0.01, -0.02, -1), tMax: Infinity };
  const hit = new Float64Array(5);
  const boxes = new Float32Array(6 * n), boxT = new Float64Array(n);
  for (let t = 0; t < n; t++) {
    for (let k = 0; k < 3; k++) {
      const x = P[3 * I[3 * t] + k], y = P[3 * I[3 * t + 1] + k], z = P[3 * I[3 * t + 2] + k];
      boxes[6 * t + k] = Math.min(x, y, z); boxes[6 * t + 3 + k] = Math.max(x, y, z);
    }
  }
  const mRay = new THREE.Ray(new THREE.Vector3(...ray.origin), new THREE.Vector3(...ray.direction));
  const ma = new THREE.Vector3(), mb = new THREE.Vector3(), mc = new THREE.Vector3(), mp = new THREE.Vector3();
  const threeMesh = (): number => {
    let best = Infinity, bi = -1;
    for (let t = 0; t < n; t++) {
      ma.fromArray(P, 3 * I[3 * t]); mb.fromArray(P, 3 * I[3 * t + 1]); mc.fromArray(P, 3 * I[3 * t + 2]);
      if (mRay.intersectTriangle(ma, mb, mc, false, mp) !== null) {
        const d = mp.distanceToSquared(mRay.origin);
        if (d < best) { best = d; bi = t; }
      }
    }
    return bi;
  };
  // raymath's loops sum t in a local: a sum kept in a captured variable is boxed at every call, a
  // cost three's loop (which hands its result object to do_not_optimize) does not pay
  const OP = 'triangle.intersectRay', MESH = 'mesh nearest hit (10^5 triangles)';
  return [
    { op: OP, method: 'intersectRay', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const c = C[i]; s += rt.intersectRay(c, c.a, c.b, c.c, out); } do_not_optimize(s); } },
    { op: OP, method: 'intersectRayFrontFace', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const c = C[i]; s += rt.intersectRayFrontFace(c, c.a, c.b, c.c, out); } do_not_optimize(s); } },
    { op: OP, method: 'Ray.intersectTriangle', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const v = tv[i]; do_not_optimize(tRays[i].intersectTriangle(v[0], v[1], v[2], false, target)); } } },
    { op: OP, method: 'intersectRayMollerTrumbore', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const c = C[i]; s += rt.intersectRayMollerTrumbore(c, c.a, c.b, c.c,
      out); } do_not_optimize(s); } },
    { op: OP, method: 'read the inputs only (Float32Array)', lib: 'bench', calls: POOL, note: 'floor: no test arithmetic',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const c = C[i]; s += readRayTriangleInputs(c, c.a, c.b, c.c); } do_not_optimize(s); } },
    { op: OP, method: 'read the inputs only (three objects)', lib: 'bench', calls: POOL, note: 'floor: no test arithmetic',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const v = tv[i]; s += readThreeRayTriangleInputs(tRays[i], v[0], v[1],
      v[2]); } do_not_optimize(s); } },
    { op: MESH, method: 'batch.intersectRayTriangles', lib: 'raymath', calls: n, note: `${n} triangles, ns per triangle`,
      fn: () => { do_not_optimize(rb.intersectRayTriangles(hit, ray, P, I)); } },
    { op: MESH, method: 'Ray.intersectTriangle loop', lib: 'three', calls: n, fn: () => { do_not_optimize(threeMesh()); } },
    { op: MESH, method: 'batch.intersectRayBoxes (triangle boxes)', lib: 'raymath', calls: n, note: 'the box test per element a broad phase pays instead',
      fn: () => { do_not_optimize(rb.intersectRayBoxes(boxT, ray, boxes)); } },
    { op: 'triangle.closestPoint', method: 'closestPoint', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const c = C[i]; rt.closestPoint(out, c.origin, c.a, c.b, c.c); } do_not_optimize(out); } },
  ];
}

export const triangleFamily: Family = {
  name: 'triangle',
  speed,
  accuracy,
  chart: [
    ...TRIANGLE_METHODS.map(([method, lib, m]) => ({ family: T_ERR, method, time: { op: 'triangle.intersectRay', lib, method: m } })),
    ...TRIANGLE_METHODS.map(([method, lib, m]) => ({ family: WATERTIGHT, method, time: { op: 'triangle.intersectRay', lib, method: m } })),
  ],
};
