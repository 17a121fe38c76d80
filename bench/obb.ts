/**
 * Oriented boxes: OBB–OBB (raymath's robust 15-axis test, the same test without its robustness
 * fix, three's OBB.intersectsOBB) and ray–OBB (projection onto the axes vs three's 4×4 inverse);
 * raymath's OBB–AABB test, transform and fromAABB are timed alone.
 * Error: false-result rate against the float64 separation oracle on random, nearly parallel and
 * adversarial float32 beam pairs (oracle/obb.ts).
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import { OBB as ThreeOBB } from 'three/examples/jsm/math/OBB.js';
import * as ro from '../src/geometry/obb.js';
import { Rng } from '../oracle/rng.js';
import { randomPair, nearlyParallelPair, beamPair, contactPair, pairScale, ericsonSat, type Box, type Pair } from '../oracle/obb.js';
import { POOL, type SpeedCase } from './harness.js';
import { Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const OBBOBB = 'OBB–OBB';

const NO_FIX = { epsilon: 0, skipParallel: 0, reorthonormalize: false };

/**
 * Ericson's 15-axis test as usually written (RTCD §4.4.1), with no robustness fix: what raymath's
 * fix changes. Written for readability (arrays, loops): only its accuracy means anything.
 */
export function satPlain(a: Box, b: Box): boolean {
  return ericsonSat(a, b, NO_FIX);
}

function toThree(b: Box): any {
  return new ThreeOBB(new THREE.Vector3(b.center[0], b.center[1], b.center[2]), new THREE.Vector3(b.halfExtents[0], b.halfExtents[1], b.halfExtents[2]),
    new THREE.Matrix3().fromArray(b.rotation));
}

type Pred = (a: Box, b: Box) => boolean;
const ta = /*@__PURE__*/ new ThreeOBB(), tb = /*@__PURE__*/ new ThreeOBB();
function setThree(t: any, b: Box): any {
  t.center.set(b.center[0], b.center[1], b.center[2]);
  t.halfSize.set(b.halfExtents[0], b.halfExtents[1], b.halfExtents[2]);
  t.rotation.fromArray(b.rotation);
  return t;
}

const methods: [string, string, string, Pred][] = [
  ['raymath intersects', 'raymath', 'intersects', (a, b) => ro.intersects(a, b)],
  ['SAT without the robustness fix', 'bench', 'SAT without fix', (a, b) => satPlain(a, b)],
  ['three OBB.intersectsOBB', 'three', 'OBB.intersectsOBB', (a, b) => setThree(ta, a).intersectsOBB(setThree(tb, b))],
];

/** Pairs whose oracle separation is within float32 resolution of 0 are undecidable and skipped. */
const DECIDABLE = 1e-6;

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 8);
  const rows: Accuracy[] = [];
  const n = Math.max(300, Math.floor(opts.n / 2));
  const sets: [string, () => Pair][] = [
    ['random (free, contact, nearly parallel)', (() => { let i = 0; return () => randomPair(rng, i++); })()],
    ['near contact', () => contactPair(rng)],
    ['nearly parallel (1e-9…1e-2 rad)', () => nearlyParallelPair(rng)],
    ['float32 beams overlapping 1 %', () => beamPair(rng, true)],
    ['float32 beams separated 1 %', () => beamPair(rng, false)],
  ];
  for (const [regime, gen] of sets) {
    const pairs: Pair[] = [];
    let skipped = 0;
    while (pairs.length < n) {
      const p = gen();
      if (Math.abs(p.separation) <= DECIDABLE * pairScale(p.a, p.b)) { skipped++; if (skipped > 20 * n) break; continue; }
      pairs.push(p);
    }
    for (const [method, lib, , f] of methods) {
      const r = new Rate();
      let falseSep = 0;
      for (const p of pairs) {
        const truth = p.separation <= 0;
        const got = f(p.a, p.b);
        r.add(got === truth);
        if (truth && !got) falseSep++;
      }
      rows.push(r.summary(OBBOBB, method, lib, regime, 'false-result rate',
        `${falseSep} overlapping pairs reported separated; ${skipped} undecidable pairs skipped (|gap| ≤ 1e-6 of the pair's size)`));
    }
  }
  return rows;
}

function speed(): SpeedCase[] {
  const rng = new Rng(71);
  const A: Box[] = [], B: Box[] = [], tA: any[] = [], tB: any[] = [];
  // overlapping pairs: every one of the 15 axes is tested
  while (A.length < POOL) {
    const p = randomPair(rng, A.length);
    if (p.separation > 0) continue;
    A.push(p.a); B.push(p.b); tA.push(toThree(p.a)); tB.push(toThree(p.b));
  }
  const rays: { origin: Float32Array; direction: Float32Array; tMax: number }[] = [], tRays: any[] = [];
  for (let i = 0; i < POOL; i++) {
    const d = rng.unitVec3(), s = rng.range(5, 10);
    const c = A[i].center;
    const o = Float32Array.of(c[0] - s * d[0] + rng.range(-0.5, 0.5), c[1] - s * d[1] + rng.range(-0.5, 0.5), c[2] - s * d[2] + rng.range(-0.5, 0.5));
    rays.push({ origin: o, direction: d, tMax: Infinity });
    tRays.push(new THREE.Ray(new THREE.Vector3(o[0], o[1], o[2]), new THREE.Vector3(d[0], d[1], d[2])));
  }
  const hit = new THREE.Vector3();
  // the B boxes as axis-aligned boxes (their own axes dropped), and affine maps for transform and fromAABB
  const rm = new Rng(73), boxes: { min: Float32Array; max: Float32Array }[] = [], M: Float32Array[] = [];
  for (let i = 0; i < POOL; i++) {
    const c = B[i].center, e = B[i].halfExtents;
    boxes.push({ min: Float32Array.of(c[0] - e[0], c[1] - e[1], c[2] - e[2]), max: Float32Array.of(c[0] + e[0], c[1] + e[1], c[2] + e[2]) });
    M.push(rm.affine());
  }
  const outBox = ro.create();
  return [
    { op: 'obb.intersectsAABB', method: 'intersectsAABB', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ro.intersectsAABB(A[i], boxes[i]) ? 1 : 0; do_not_optimize(s); } },
    { op: 'obb.transform', method: 'transform', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) ro.transform(outBox, A[i], M[i]); do_not_optimize(outBox); } },
    { op: 'obb.transform', method: 'fromAABB', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) ro.fromAABB(outBox, boxes[i], M[i]); do_not_optimize(outBox); } },
    { op: 'obb.intersects', method: 'intersects', lib: 'raymath', calls: POOL, note: 'overlapping pairs (all 15 axes)',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ro.intersects(A[i], B[i]) ? 1 : 0; do_not_optimize(s); } },
    { op: 'obb.intersects', method: 'SAT without fix', lib: 'bench', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += satPlain(A[i], B[i]) ? 1 : 0; do_not_optimize(s); } },
    { op: 'obb.intersects', method: 'OBB.intersectsOBB', lib: 'three', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += tA[i].intersectsOBB(tB[i]) ? 1 : 0; do_not_optimize(s); } },
    { op: 'obb.intersectRay', method: 'intersectRay', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ro.intersectRay(A[i], rays[i]); do_not_optimize(s); } },
    { op: 'obb.intersectRay', method: 'OBB.intersectRay', lib: 'three', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += tA[i].intersectRay(tRays[i], hit) === null ? 0 : 1; do_not_optimize(s); } },
  ];
}

export const obbFamily: Family = {
  name: 'obb',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: OBBOBB, method, time: { op: 'obb.intersects', lib: lib as any, method: m } })),
};
