/**
 * Culling: frustum tests per volume (raymath's tiers vs three's Frustum.intersectsBox /
 * intersectsSphere on the same volumes), batch.cullBoxes vs a three loop over Box3s, ray–sphere
 * (Haines et al.'s robust form vs three's Ray.intersectSphere) and the bounding-sphere tiers.
 * Errors: false culls and false keeps against the exact clip volume (oracle/frustum.ts) on
 * adversarial volumes at the frustum's faces, edges and corners (oracle/culling.ts); ray–sphere
 * t against the exact root; sphere radius against the minimal one.
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import * as fr from '../src/geometry/frustum.js';
import * as sp from '../src/geometry/sphere.js';
import * as rb from '../src/kernels/batch.js';
import { Rng } from '../oracle/rng.js';
import { adversarialBoxes, adversarialOBBs, adversarialSpheres, cullingScenes, type Placement, type Scene } from '../oracle/culling.js';
import { distanceToVolume, exactVolume, meets, meetsBox, obbSolid, sphereSeparatedByPlane, type ExactVolume } from '../oracle/frustum.js';
import { minimalRadiusBrute, raySphereExact } from '../oracle/sphere.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const CULL_BOX = 'frustum × AABB';
const CULL_SPHERE = 'frustum × sphere';
const CULL_OBB = 'frustum × OBB';
const RAY_SPHERE = 'ray–sphere';
const SPHERE_FIT = 'bounding sphere of points';
export const CULL_BOXES = 10_000;

function threeFrustum(s: Scene): any {
  const cs = s.depth === 'NO' ? THREE.WebGLCoordinateSystem : THREE.WebGPUCoordinateSystem;
  return new THREE.Frustum().setFromProjectionMatrix(new THREE.Matrix4().fromArray(s.m), cs, s.depth === 'reverseZ');
}

/** A scene's boxes: half grazing, half geometric, as raymath AABB-likes and three Box3s. */
function sceneBoxes(rng: Rng, s: Scene, n: number) {
  const packed = new Float32Array(6 * n);
  packed.set(adversarialBoxes(rng, s, n >> 1, 'grazing'));
  packed.set(adversarialBoxes(rng, s, n - (n >> 1), 'geometric'), 6 * (n >> 1));
  const ours: { min: Float32Array; max: Float32Array }[] = [], theirs: any[] = [];
  for (let i = 0; i < n; i++) {
    ours.push({ min: packed.subarray(6 * i, 6 * i + 3), max: packed.subarray(6 * i + 3, 6 * i + 6) });
    theirs.push(new THREE.Box3(new THREE.Vector3(packed[6 * i], packed[6 * i + 1], packed[6 * i + 2]),
      new THREE.Vector3(packed[6 * i + 3], packed[6 * i + 4], packed[6 * i + 5])));
  }
  return { packed, ours, theirs };
}

function speed(): SpeedCase[] {
  const rng = new Rng(0xc011);
  const s = cullingScenes()[0];
  const f = fr.Frustum.fromMatrix(s.m, s.depth), tf = threeFrustum(s);
  const B = sceneBoxes(rng, s, POOL);
  const big = sceneBoxes(rng, s, CULL_BOXES);
  const mask = new Uint8Array(CULL_BOXES);
  const sph = adversarialSpheres(rng, s, POOL, 'geometric');
  const S: sp.Sphere[] = [], TS: any[] = [];
  for (let i = 0; i < POOL; i++) {
    const c = sph.subarray(4 * i, 4 * i + 3);
    S.push(new sp.Sphere(c, sph[4 * i + 3]));
    TS.push(new THREE.Sphere(new THREE.Vector3(c[0], c[1], c[2]), sph[4 * i + 3]));
  }
  const O = adversarialOBBs(rng, s, POOL, 'geometric');
  // ray–sphere: small spheres far away, unit directions towards them
  const rays: { origin: Float32Array; direction: Float32Array; tMax: number }[] = [], trays: any[] = [], spheres: sp.Sphere[] = [], tspheres: any[] = [];
  for (let i = 0; i < POOL; i++) {
    const u = rng.unitVec3(), D = 10 ** rng.range(0, 4), r = 10 ** rng.range(-2, 1);
    spheres.push(new sp.Sphere([u[0] * D, u[1] * D, u[2] * D], r));
    tspheres.push(new THREE.Sphere(new THREE.Vector3(u[0] * D, u[1] * D, u[2] * D), r));
    const v = rng.unitVec3(), d = [u[0] * D + v[0] * r * 0.5, u[1] * D + v[1] * r * 0.5, u[2] * D + v[2] * r * 0.5];
    const len = Math.hypot(d[0], d[1], d[2]);
    rays.push({ origin: new Float32Array(3), direction: Float32Array.from(d.map((x) => x / len)), tMax: Infinity });
    trays.push(new THREE.Ray(new THREE.Vector3(0, 0, 0), new THREE.Vector3(d[0] / len, d[1] / len, d[2] / len)));
  }
  const cloud = new Float32Array(3 * 1000);
  for (let i = 0; i < cloud.length; i++) cloud[i] = rng.range(-1, 1);
  const cloudV3: any[] = [];
  for (let i = 0; i < 1000; i++) cloudV3.push(new THREE.Vector3(cloud[3 * i], cloud[3 * i + 1], cloud[3 * i + 2]));
  const outS = new sp.Sphere(), tOut = new THREE.Sphere(), tp = new THREE.Vector3();
  let k = 0;
  return [
    { op: 'frustum.intersectsAABB', method: 'intersectsAABB', lib: 'raymath', calls: POOL, note: 'per box, adversarial boxes',
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (fr.intersectsAABB(f, B.ours[i])) k++; do_not_optimize(k); } },
    { op: 'frustum.intersectsAABB', method: 'intersectsAABBCornerTested', lib: 'raymath', calls: POOL,
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (fr.intersectsAABBCornerTested(f, B.ours[i])) k++; do_not_optimize(k); } },
    { op: 'frustum.intersectsAABB', method: 'Frustum.intersectsBox', lib: 'three', calls: POOL,
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (tf.intersectsBox(B.theirs[i])) k++; do_not_optimize(k); } },
    { op: 'frustum.intersectsSphere', method: 'intersectsSphere', lib: 'raymath', calls: POOL,
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (fr.intersectsSphere(f, S[i])) k++; do_not_optimize(k); } },
    { op: 'frustum.intersectsSphere', method: 'Frustum.intersectsSphere', lib: 'three', calls: POOL,
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (tf.intersectsSphere(TS[i])) k++; do_not_optimize(k); } },
    { op: 'frustum.intersectsOBB', method: 'intersectsOBB', lib: 'raymath', calls: POOL,
      fn: () => { k = 0; for (let i = 0; i < POOL; i++) if (fr.intersectsOBB(f, O[i])) k++; do_not_optimize(k); } },
    { op: 'batch.cullBoxes', method: 'batch.cullBoxes', lib: 'raymath', calls: 1, note: `${CULL_BOXES} boxes`,
      fn: () => { do_not_optimize(rb.cullBoxes(mask, f, big.packed)); } },
    { op: 'batch.cullBoxes', method: 'Frustum.intersectsBox loop', lib: 'three', calls: 1,
      fn: () => { k = 0; for (let i = 0; i < CULL_BOXES; i++) { const kept = tf.intersectsBox(big.theirs[i]); mask[i] = kept ?
      1 : 0; if (kept) k++; } do_not_optimize(k); } },
    { op: 'sphere.intersectRay', method: 'intersectRay', lib: 'raymath', calls: POOL,
      fn: () => { let t = 0; for (let i = 0; i < POOL; i++) t += sp.intersectRay(spheres[i], rays[i]); do_not_optimize(t); } },
    { op: 'sphere.intersectRay', method: 'Ray.intersectSphere', lib: 'three', calls: POOL,
      fn: () => { let h = 0; for (let i = 0; i < POOL; i++) if (trays[i].intersectSphere(tspheres[i], tp)) h++; do_not_optimize(h); } },
    { op: 'sphere.fromPoints', method: 'fromPoints (Ritter)', lib: 'raymath', calls: 1, note: '1000 points',
      fn: () => { do_not_optimize(sp.fromPoints(outS, cloud)); } },
    { op: 'sphere.fromPoints', method: 'fromPointsMinimal (Welzl)', lib: 'raymath', calls: 1,
      fn: () => { do_not_optimize(sp.fromPointsMinimal(outS, cloud)); } },
    { op: 'sphere.fromPoints', method: 'Sphere.setFromPoints', lib: 'three', calls: 1, note: 'box centre',
      fn: () => { do_not_optimize(tOut.setFromPoints(cloudV3)); } },
  ];
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  const scenes = cullingScenes();
  const volumes = new Map<string, ExactVolume>(scenes.map((s) => [s.name, exactVolume(s.m, s.depth)]));
  const perScene = Math.max(200, Math.floor(opts.n / 6));
  const tb = new THREE.Box3(), ts = new THREE.Sphere();
  for (const placement of ['geometric', 'grazing'] as Placement[]) {
    const regime = placement === 'geometric' ? 'outside by up to 2 sizes at faces, edges, corners' : 'within 1e-4 of the distance (float32 resolution)';
    const boxRates = { ours: [new Rate(), new Rate()], corner: [new Rate(), new Rate()], three: [new Rate(), new Rate()] };
    const sphRates = { ours: [new Rate(), new Rate()], three: [new Rate(), new Rate()] };
    const obbRates = [new Rate(), new Rate()];
    for (const s of scenes) {
      const rng = new Rng(opts.seed + 11 + s.name.length + (placement === 'grazing' ? 100 : 0));
      const V = volumes.get(s.name)!;
      const f = fr.Frustum.fromMatrix(s.m, s.depth), tf = threeFrustum(s);
      const boxes = adversarialBoxes(rng, s, perScene, placement);
      for (let i = 0; i < perScene; i++) {
        const min = boxes.subarray(6 * i, 6 * i + 3), max = boxes.subarray(6 * i + 3, 6 * i + 6);
        const truth = meetsBox(V, min, max);
        tb.min.set(min[0], min[1], min[2]); tb.max.set(max[0], max[1], max[2]);
        const tally = (r: Rate[], kept: boolean) => { if (truth) r[0].add(kept); else r[1].add(!kept); };
        tally(boxRates.ours, fr.intersectsAABB(f, { min, max }));
        tally(boxRates.corner, fr.intersectsAABBCornerTested(f, { min, max }));
        tally(boxRates.three, tf.intersectsBox(tb));
      }
      const sph = adversarialSpheres(rng, s, perScene >> 1, placement);
      for (let i = 0; i < perScene >> 1; i++) {
        const c = sph.subarray(4 * i, 4 * i + 3), r = sph[4 * i + 3];
        const certified = sphereSeparatedByPlane(V, c, r);
        const truth = !certified && distanceToVolume(V, Array.from(c)) <= r * (1 + 1e-9);
        ts.center.set(c[0], c[1], c[2]); ts.radius = r;
        const tally = (rr: Rate[], kept: boolean) => { if (truth) rr[0].add(kept); else rr[1].add(!kept); };
        tally(sphRates.ours, fr.intersectsSphere(f, { center: c, radius: r }));
        tally(sphRates.three, tf.intersectsSphere(ts));
      }
      for (const o of adversarialOBBs(rng, s, perScene >> 2, placement)) {
        const truth = meets(V, obbSolid(o.center, o.halfExtents, o.rotation));
        const kept = fr.intersectsOBB(f, o);
        if (truth) obbRates[0].add(kept); else obbRates[1].add(!kept);
      }
    }
    const push = (family: string, method: string, lib: string, r: Rate[]) => {
      rows.push(r[0].summary(family, method, lib, `false culls, ${regime}`, 'false-result rate vs the exact clip volume'));
      rows.push(r[1].summary(family, method, lib, `false keeps, ${regime}`, 'false-result rate vs the exact clip volume'));
    };
    push(CULL_BOX, 'intersectsAABB (p-vertex)', 'raymath', boxRates.ours);
    push(CULL_BOX, 'intersectsAABBCornerTested', 'raymath', boxRates.corner);
    push(CULL_BOX, 'three Frustum.intersectsBox', 'three', boxRates.three);
    push(CULL_SPHERE, 'intersectsSphere', 'raymath', sphRates.ours);
    push(CULL_SPHERE, 'three Frustum.intersectsSphere', 'three', sphRates.three);
    push(CULL_OBB, 'intersectsOBB', 'raymath', obbRates);
  }
  rows.push(...raySphereAccuracy(opts), ...sphereFitAccuracy(opts));
  return rows;
}

function raySphereAccuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  const tr = new THREE.Ray(), ts = new THREE.Sphere(), tp = new THREE.Vector3();
  for (const [regime, rLo, rHi, dLo, dHi] of [
    ['radius 1e-3…1e3, distance 1…1e6', -3, 3, 0, 6],
    ['small sphere far away (r 1e-3…1e-1, distance 1e4…1e6)', -3, -1, 4, 6],
  ] as [string, number, number, number, number][]) {
    const rng = new Rng(opts.seed + 21 + rLo);
    const ours = new Errors(), theirs = new Errors();
    const n = Math.min(3000, opts.n);
    for (let i = 0; i < n; i++) {
      const r = Math.fround(10 ** rng.range(rLo, rHi)), D = 10 ** rng.range(dLo, dHi);
      const u = rng.unitVec3();
      const c = Float32Array.from([u[0] * D, u[1] * D, u[2] * D]);
      const off = rng.unitVec3();
      const aim = [0, 1, 2].map((k) => c[k] + off[k] * r * 0.99 * rng.next());
      const len = Math.hypot(aim[0], aim[1], aim[2]);
      const o = new Float32Array(3), d = Float32Array.from(aim.map((a) => a / len));
      const want = raySphereExact(o, d, c, r);
      if (!Number.isFinite(want) || want === 0) continue;
      const t = sp.intersectRay({ center: c, radius: r }, { origin: o, direction: d, tMax: Infinity });
      ours.add(Number.isFinite(t) ? Math.abs(t - want) / want : Infinity);
      tr.origin.set(0, 0, 0); tr.direction.set(d[0], d[1], d[2]);
      ts.center.set(c[0], c[1], c[2]); ts.radius = r;
      theirs.add(tr.intersectSphere(ts, tp) ? Math.abs(tp.length() - want) / want : Infinity);
    }
    rows.push(ours.summary(RAY_SPHERE, 'intersectRay (Haines et al.)', 'raymath', regime, 'relative error of t (exact root; a reported miss is ∞)'));
    rows.push(theirs.summary(RAY_SPHERE, 'three Ray.intersectSphere', 'three', regime, 'relative error of t (exact root; a reported miss is ∞)'));
  }
  return rows;
}

function sphereFitAccuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  const ts = new THREE.Sphere();
  for (const [regime, gen] of [
    ['uniform in a cube', (rng: Rng) => [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)]],
    ['on a sphere', (rng: Rng) => Array.from(rng.unitVec3())],
    ['flat, nearly collinear', (rng: Rng) => [rng.range(-10, 10), rng.range(-0.01, 0.01), 0]],
  ] as [string, (rng: Rng) => number[]][]) {
    const rng = new Rng(opts.seed + 31 + regime.length);
    const ritter = new Errors(), welzl = new Errors(), three = new Errors();
    const n = Math.min(300, opts.n);
    for (let i = 0; i < n; i++) {
      const m = 4 + rng.int(9);
      const p = new Float32Array(3 * m);
      for (let j = 0; j < m; j++) p.set(gen(rng), 3 * j);
      const best = minimalRadiusBrute(p);
      ritter.add(sp.fromPoints(new sp.Sphere(), p).radius / best - 1);
      welzl.add(sp.fromPointsMinimal(new sp.Sphere(), p).radius / best - 1);
      const pts: any[] = [];
      for (let j = 0; j < m; j++) pts.push(new THREE.Vector3(p[3 * j], p[3 * j + 1], p[3 * j + 2]));
      three.add(ts.setFromPoints(pts).radius / best - 1);
    }
    rows.push(ritter.summary(SPHERE_FIT, 'fromPoints (Ritter)', 'raymath', regime, 'radius / minimal radius − 1 (brute-force oracle)'));
    rows.push(welzl.summary(SPHERE_FIT, 'fromPointsMinimal (Welzl)', 'raymath', regime, 'radius / minimal radius − 1 (brute-force oracle)'));
    rows.push(three.summary(SPHERE_FIT, 'three Sphere.setFromPoints', 'three', regime, 'radius / minimal radius − 1 (brute-force oracle)'));
  }
  return rows;
}

export const cullingFamily: Family = {
  name: 'culling',
  speed,
  accuracy,
  chart: [
    { family: CULL_BOX, method: 'intersectsAABB (p-vertex)', time: { op: 'frustum.intersectsAABB', lib: 'raymath', method: 'intersectsAABB' } },
    { family: CULL_BOX, method: 'intersectsAABBCornerTested', time: { op: 'frustum.intersectsAABB', lib: 'raymath', method: 'intersectsAABBCornerTested' } },
    { family: CULL_BOX, method: 'three Frustum.intersectsBox', time: { op: 'frustum.intersectsAABB', lib: 'three', method: 'Frustum.intersectsBox' } },
    { family: CULL_SPHERE, method: 'intersectsSphere', time: { op: 'frustum.intersectsSphere', lib: 'raymath', method: 'intersectsSphere' } },
    { family: CULL_SPHERE, method: 'three Frustum.intersectsSphere',
      time: { op: 'frustum.intersectsSphere', lib: 'three', method: 'Frustum.intersectsSphere' } },
    { family: RAY_SPHERE, method: 'intersectRay (Haines et al.)', time: { op: 'sphere.intersectRay', lib: 'raymath', method: 'intersectRay' } },
    { family: RAY_SPHERE, method: 'three Ray.intersectSphere', time: { op: 'sphere.intersectRay', lib: 'three', method: 'Ray.intersectSphere' } },
    { family: SPHERE_FIT, method: 'fromPoints (Ritter)', time: { op: 'sphere.fromPoints', lib: 'raymath', method: 'fromPoints (Ritter)' } },
    { family: SPHERE_FIT, method: 'fromPointsMinimal (Welzl)', time: { op: 'sphere.fromPoints', lib: 'raymath', method: 'fromPointsMinimal (Welzl)' } },
    { family: SPHERE_FIT, method: 'three Sphere.setFromPoints', time: { op: 'sphere.fromPoints', lib: 'three', method: 'Sphere.setFromPoints' } },
  ],
};
