/**
 * Axis-aligned boxes: transform by a matrix (centre/extent vs 8 corners vs three's Box3) and the
 * ray–box slab test (raymath with and without its far-distance pad, three's Ray), for one ray per
 * box and for one ray against 64 boxes, beside the cost of only reading each library's inputs.
 * Errors: float32 ulps beyond the tightest conservative box (the smallest float32 box containing
 * the exact image; a box that does not contain it fails); false-miss rate on grazing rays, both
 * against exact rational oracles.
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import * as ra from '../src/geometry/aabb.js';
import { Ray as RayClass, inverseDirection } from '../src/geometry/ray.js';
import { intersectRayBoxes } from '../src/kernels/batch.js';
import { Rng } from '../oracle/rng.js';
import { f32Steps } from '../oracle/ulp.js';
import { tightestBox } from '../oracle/boxexact.js';
import { randomAffine as oracleAffine } from '../oracle/box.js';
import { exactRayBox, grazingCases } from '../oracle/raybox.js';
import { POOL, type SpeedCase } from './harness.js';
import { projective } from './mat4.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const BOX = 'box transform';
/** The box-transform family's metric (a box that misses part of the exact image fails: ∞). */
const BOX_METRIC = 'float32 ulps beyond the tightest conservative box (exact oracle; a box not containing the image: ∞)';
/** The same boxes: how often each method's box misses part of the exact image. */
const BOX_CONTAIN = 'box transform containment';
const RAYBOX = 'ray–box';

interface Box { min: Float32Array; max: Float32Array }
interface Ray { origin: Float32Array; direction: Float32Array; tMax: number }

/** The box bounding the eight transformed corners (divide by w), in double, stored once. */
export function eightCorners(out: Box, box: Box, m: ArrayLike<number>): Box {
  let nx = Infinity, ny = Infinity, nz = Infinity, fx = -Infinity, fy = -Infinity, fz = -Infinity;
  for (let i = 0; i < 8; i++) {
    const x = i & 1 ? box.max[0] : box.min[0], y = i & 2 ? box.max[1] : box.min[1], z = i & 4 ? box.max[2] : box.min[2];
    const w = m[3] * x + m[7] * y + m[11] * z + m[15];
    const px = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
    const py = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
    const pz = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
    if (px < nx) nx = px; if (px > fx) fx = px;
    if (py < ny) ny = py; if (py > fy) fy = py;
    if (pz < nz) nz = pz; if (pz > fz) fz = pz;
  }
  out.min[0] = nx; out.min[1] = ny; out.min[2] = nz;
  out.max[0] = fx; out.max[1] = fy; out.max[2] = fz;
  return out;
}

/** Centre/extent with no projective fallback (what three reverted): wrong for projective matrices. */
export function centreExtentOnly(out: Box, box: Box, m: ArrayLike<number>): Box {
  for (let i = 0; i < 3; i++) {
    const c0 = (box.min[0] + box.max[0]) / 2, c1 = (box.min[1] + box.max[1]) / 2, c2 = (box.min[2] + box.max[2]) / 2;
    const e0 = (box.max[0] - box.min[0]) / 2, e1 = (box.max[1] - box.min[1]) / 2, e2 = (box.max[2] - box.min[2]) / 2;
    const c = m[i] * c0 + m[4 + i] * c1 + m[8 + i] * c2 + m[12 + i];
    const e = Math.abs(m[i]) * e0 + Math.abs(m[4 + i]) * e1 + Math.abs(m[8 + i]) * e2;
    out.min[i] = c - e;
    out.max[i] = c + e;
  }
  return out;
}

/**
 * raymath's slab test without the far-distance pad (the variant the pad exists to fix), as timed.
 * Keep in sync with {@link slabWithPad} (this is it at pad = 1, written without the multiply so
 * that the timed case does no work the unpadded test would not) and, through it, with
 * src/geometry/aabb.ts `intersectRay`; test/bench/bench.test.ts checks both bit for bit.
 */
export function slabUnpadded(box: Box, ray: Ray): number {
  const o = ray.origin, d = ray.direction, lo = box.min, hi = box.max;
  let t0 = 0, t1 = ray.tMax, tn: number, tf: number;
  for (let i = 0; i < 3; i++) {
    const inv = 1 / (d[i] + 0);
    if (inv >= 0) { tn = (lo[i] - o[i]) * inv; tf = (hi[i] - o[i]) * inv; }
    else { tn = (hi[i] - o[i]) * inv; tf = (lo[i] - o[i]) * inv; }
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
  }
  return t0 <= t1 ? t0 : Infinity;
} // end of the copy: keep in sync with slabWithPad and src/geometry/aabb.ts intersectRay

/**
 * The slab test of src/geometry/aabb.ts `intersectRay` with the far-distance factor as a parameter,
 * to measure what the pad buys (pad = 1 is {@link slabUnpadded}; test/stability/raybox.test.ts
 * counts the grazing hits each pad misses). Same comparisons in the same order; no NaN checks, so
 * it is `intersectRay` only for finite rays with non-zero direction components, which is what it is
 * run on. Keep in sync with `intersectRay` and {@link slabUnpadded}: test/bench/bench.test.ts
 * checks that slabWithPad(…, RAY_FAR_PAD) is intersectRay, and slabWithPad(…, 1) slabUnpadded,
 * bit for bit.
 */
export function slabWithPad(box: Box, ray: Ray, pad: number): number {
  const o = ray.origin, d = ray.direction;
  let t0 = 0, t1 = ray.tMax;
  for (let i = 0; i < 3; i++) {
    const inv = 1 / (d[i] + 0);
    let tn: number, tf: number;
    if (inv >= 0) { tn = (box.min[i] - o[i]) * inv; tf = (box.max[i] - o[i]) * inv; }
    else { tn = (box.max[i] - o[i]) * inv; tf = (box.min[i] - o[i]) * inv; }
    tf *= pad;
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
  }
  return t0 <= t1 ? t0 : Infinity;
} // end of the copy: keep in sync with src/geometry/aabb.ts intersectRay and slabUnpadded

/**
 * The floor under any ray–box test on raymath's storage: only read the 13 inputs (12 Float32Array
 * elements over four arrays, and tMax) and add them, no slab arithmetic. Against three's whole
 * `Ray.intersectsBox` it shows how much of the call is spent reading Float32Array elements.
 */
export function readRayBoxInputs(box: Box, ray: Ray): number {
  const o = ray.origin, d = ray.direction, lo = box.min, hi = box.max;
  return o[0] + o[1] + o[2] + d[0] + d[1] + d[2] + lo[0] + lo[1] + lo[2] + hi[0] + hi[1] + hi[2] + ray.tMax;
}

/**
 * raymath's slab test (the same comparisons, pad and NaN checks as `intersectRay`) on the classes'
 * single arrays: `AABB.data` (min, max) and `Ray.data` (origin, direction, tMax), two arrays in
 * place of four. What the fewest typed arrays could buy; not an API. Its body is intersectRay's
 * with the reads changed, on purpose (a shared helper would change what is timed).
 * Keep in sync with src/geometry/aabb.ts `intersectRay`: test/bench/bench.test.ts checks that the
 * two agree bit for bit, on grazing, degenerate and non-finite rays.
 */
export function slabOnData(b: Float32Array, r: Float32Array): number {
  const ox = r[0], oy = r[1], oz = r[2], ix = 1 / r[3], iy = 1 / r[4], iz = 1 / r[5];
  const l0 = b[0], l1 = b[1], l2 = b[2], h0 = b[3], h1 = b[4], h2 = b[5];
  let n = h0, f = l0;
  if (ix >= 0) { n = l0; f = h0; }
  let t0 = (n - ox) * ix, t1 = (f - ox) * ix * 1.0000000000000007;
  t0 = t0 > 0 ? t0 : 0;
  const tMax = r[6];
  t1 = t1 < tMax ? t1 : tMax;
  n = h1; f = l1;
  if (iy >= 0) { n = l1; f = h1; }
  let tn = (n - oy) * iy, tf = (f - oy) * iy * 1.0000000000000007;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  if (t0 > t1) return Infinity;
  n = h2; f = l2;
  if (iz >= 0) { n = l2; f = h2; }
  tn = (n - oz) * iz;
  tf = (f - oz) * iz * 1.0000000000000007;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  return t0 <= t1 && ix === ix && iy === iy && iz === iz && ox === ox && oy === oy && oz === oz ? t0 : Infinity;
} // end of the copy: keep in sync with src/geometry/aabb.ts intersectRay

/** {@link slabOnData} reached through raymath's classes: `box.data` and `ray.data` loaded per call. */
export function slabViaClassData(box: ra.AABB, ray: RayClass): number {
  return slabOnData(box.data, ray.data);
}

/** The floor on the classes' single arrays: read `AABB.data[0..5]` and `Ray.data[0..6]`. */
export function readDataInputs(b: Float32Array, r: Float32Array): number {
  return r[0] + r[1] + r[2] + r[3] + r[4] + r[5] + r[6] + b[0] + b[1] + b[2] + b[3] + b[4] + b[5];
}

/** The same floor on three's storage (doubles in object fields). */
interface V3 { x: number; y: number; z: number }
export function readThreeRayBoxInputs(box: { min: V3; max: V3 }, ray: { origin: V3; direction: V3 }): number {
  const o = ray.origin, d = ray.direction, lo = box.min, hi = box.max;
  return o.x + o.y + o.z + d.x + d.y + d.z + lo.x + lo.y + lo.z + hi.x + hi.y + hi.z;
}

function randomBox(rng: Rng): Box {
  const c = rng.vec3(-5, 5);
  const e = [rng.range(0.1, 3), rng.range(0.1, 3), rng.range(0.1, 3)];
  return { min: Float32Array.of(c[0] - e[0], c[1] - e[1], c[2] - e[2]), max: Float32Array.of(c[0] + e[0], c[1] + e[1], c[2] + e[2]) };
}

/** A ray from outside aimed near the box (about half hit). */
function randomRay(rng: Rng, box: Box): Ray {
  const target = Float32Array.of(rng.range(box.min[0] - 1, box.max[0] + 1), rng.range(box.min[1] - 1, box.max[1] + 1),
    rng.range(box.min[2] - 1, box.max[2] + 1));
  const d = rng.unitVec3();
  const s = rng.range(5, 20);
  return { origin: Float32Array.of(target[0] - s * d[0], target[1] - s * d[1], target[2] - s * d[2]), direction: d, tMax: Infinity };
}

/** A ray lying in a face plane with that direction component zero (the 0·∞ = NaN trap). */
function inPlaneRay(rng: Rng, box: Box): Ray {
  const i = rng.int(3);
  const o = randomRay(rng, box);
  o.origin[i] = rng.next() < 0.5 ? box.min[i] : box.max[i];
  o.direction[i] = rng.next() < 0.5 ? 0 : -0;
  return o;
}

/**
 * One ray against POOL boxes (a BVH walk, a picking ray over a scene's boxes): the same ray for
 * every box, from (−20, −17, −14) towards (0.5, −0.5, 0.25); the boxes are strewn along it, up to
 * 2.5 off its path, so that about half of them are hit. Each box is given as an object, packed into
 * one Float32Array (6 floats per box), and as a three Box3.
 */
export function oneRayScene(rng: Rng) {
  const one: Ray = { origin: Float32Array.of(-20, -17, -14), direction: new Float32Array(3), tMax: Infinity };
  const aim = [0.5, -0.5, 0.25], l = Math.hypot(aim[0] - one.origin[0], aim[1] - one.origin[1], aim[2] - one.origin[2]);
  for (let k = 0; k < 3; k++) one.direction[k] = (aim[k] - one.origin[k]) / l;
  const oneInv = inverseDirection(new Float64Array(3), one);
  const packed = new Float32Array(6 * POOL);
  const spread: Box[] = [], tSpread: any[] = [];
  for (let i = 0; i < POOL; i++) {
    const s = rng.range(5, 40), c = [0, 1, 2].map((k) => one.origin[k] + s * one.direction[k] + rng.range(-2.5, 2.5));
    const e = [rng.range(0.2, 2), rng.range(0.2, 2), rng.range(0.2, 2)];
    const b = { min: Float32Array.of(c[0] - e[0], c[1] - e[1], c[2] - e[2]), max: Float32Array.of(c[0] + e[0], c[1] + e[1], c[2] + e[2]) };
    spread.push(b);
    packed.set(b.min, 6 * i); packed.set(b.max, 6 * i + 3);
    tSpread.push(new THREE.Box3(new THREE.Vector3(b.min[0], b.min[1], b.min[2]), new THREE.Vector3(b.max[0], b.max[1], b.max[2])));
  }
  const tOne = new THREE.Ray(new THREE.Vector3(one.origin[0], one.origin[1], one.origin[2]),
    new THREE.Vector3(one.direction[0], one.direction[1], one.direction[2]));
  return { one, oneInv, packed, spread, tSpread, tOne };
}

function speed(): SpeedCase[] {
  const rng = new Rng(51);
  const boxes: Box[] = [], M: Float32Array[] = [], rays: Ray[] = [], inv: Float64Array[] = [];
  const tBox: any[] = [], tM: any[] = [], tRay: any[] = [];
  for (let i = 0; i < POOL; i++) {
    const b = randomBox(rng);
    boxes.push(b); M.push(rng.affine());
    const r = randomRay(rng, b);
    rays.push(r);
    inv.push(Float64Array.of(1 / (r.direction[0] + 0), 1 / (r.direction[1] + 0), 1 / (r.direction[2] + 0)));
    tBox.push(new THREE.Box3(new THREE.Vector3(b.min[0], b.min[1], b.min[2]), new THREE.Vector3(b.max[0], b.max[1], b.max[2])));
    tM.push(new THREE.Matrix4().fromArray(M[i]));
    tRay.push(new THREE.Ray(new THREE.Vector3(r.origin[0], r.origin[1], r.origin[2]), new THREE.Vector3(r.direction[0], r.direction[1], r.direction[2])));
  }
  const out: Box = { min: new Float32Array(3), max: new Float32Array(3) };
  const tOut = new THREE.Box3();
  const cB = boxes.map((b) => new ra.AABB(b.min, b.max)), cR = rays.map((r) => new RayClass(r.origin, r.direction, r.tMax));
  const boxData = cB.map((b) => b.data), rayData = cR.map((r) => r.data);
  const { one, oneInv, packed, spread, tSpread, tOne } = oneRayScene(rng);
  const tOut64 = new Float32Array(POOL);
  const rp = new Rng(53), P = Array.from({ length: POOL }, () => projective(rp));
  const hits64 = intersectRayBoxes(tOut64, one, packed), threeHits64 = tSpread.filter((b: unknown) => tOne.intersectsBox(b)).length;
  return [
    { op: 'aabb.transform', method: 'transform', lib: 'raymath', calls: POOL, note: 'centre/extent (Arvo) for affine m',
      fn: () => { for (let i = 0; i < POOL; i++) ra.transform(out, boxes[i], M[i]); do_not_optimize(out); } },
    { op: 'aabb.transform', method: 'transform, projective m', lib: 'raymath', calls: POOL, note: 'the corner hull',
      fn: () => { for (let i = 0; i < POOL; i++) ra.transform(out, boxes[i], P[i]); do_not_optimize(out); } },
    { op: 'aabb.transform', method: '8 corners', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) eightCorners(out, boxes[i], M[i]); do_not_optimize(out); } },
    { op: 'aabb.transform', method: 'centre/extent only', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) centreExtentOnly(out, boxes[i], M[i]); do_not_optimize(out); } },
    { op: 'aabb.transform', method: 'Box3.copy().applyMatrix4', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.copy(tBox[i]).applyMatrix4(tM[i]); do_not_optimize(tOut); } },
    { op: 'aabb.intersectRay', method: 'intersectRay', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ra.intersectRay(boxes[i], rays[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'intersectRayInverse', lib: 'raymath', calls: POOL, note: '1/d precomputed',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) { const r = rays[i]; s += ra.intersectRayInverse(boxes[i], r.origin, inv[i],
      r.tMax); } do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'slab without pad', lib: 'bench', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += slabUnpadded(boxes[i], rays[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'Ray.intersectsBox', lib: 'three', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += tRay[i].intersectsBox(tBox[i]) ? 1 : 0; do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'read the inputs only (Float32Array)', lib: 'bench', calls: POOL, note: 'floor: no slab arithmetic',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += readRayBoxInputs(boxes[i], rays[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'read the inputs only (three objects)', lib: 'bench', calls: POOL, note: 'floor: no slab arithmetic',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += readThreeRayBoxInputs(tBox[i], tRay[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'slab test on two bare arrays', lib: 'bench', calls: POOL,
      note: 'AABB.data and Ray.data given directly: two arrays in place of four',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += slabOnData(boxData[i], rayData[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'read two bare arrays only', lib: 'bench', calls: POOL, note: 'floor: no slab arithmetic',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += readDataInputs(boxData[i], rayData[i]); do_not_optimize(s); } },
    { op: 'aabb.intersectRay', method: 'slab test via box.data/ray.data', lib: 'bench', calls: POOL, note: 'the same, reached through AABB and Ray objects',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += slabViaClassData(cB[i], cR[i]); do_not_optimize(s); } },
    { op: 'aabb.ray×64 boxes', method: 'batch.intersectRayBoxes', lib: 'raymath', calls: POOL,
      note: `boxes packed in one Float32Array; ${hits64} of ${POOL} hit`,
      fn: () => { do_not_optimize(intersectRayBoxes(tOut64, one, packed)); do_not_optimize(tOut64); } },
    { op: 'aabb.ray×64 boxes', method: 'intersectRayInverse loop', lib: 'raymath', calls: POOL, note: '1/d once',
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ra.intersectRayInverse(spread[i], one.origin, oneInv, one.tMax); do_not_optimize(s); } },
    { op: 'aabb.ray×64 boxes', method: 'intersectRay loop', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += ra.intersectRay(spread[i], one); do_not_optimize(s); } },
    { op: 'aabb.ray×64 boxes', method: 'Ray.intersectsBox loop', lib: 'three', calls: POOL, note: `${threeHits64} of ${POOL} hit`,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += tOne.intersectsBox(tSpread[i]) ? 1 : 0; do_not_optimize(s); } },
  ];
}

type BoxT = (b: Box, m: Float32Array) => Box;
const ob: Box = { min: new Float32Array(3), max: new Float32Array(3) };
const tb = /*@__PURE__*/ new THREE.Box3(), tm = /*@__PURE__*/ new THREE.Matrix4();
const boxMethods: [string, string, string, BoxT][] = [
  ['raymath transform (centre/extent)', 'raymath', 'transform', (b, m) => ra.transform(ob, b, m)],
  ['8 corners', 'bench', '8 corners', (b, m) => eightCorners(ob, b, m)],
  ['centre/extent without projective fallback', 'bench', 'centre/extent only', (b, m) => centreExtentOnly(ob, b, m)],
  ['three Box3.applyMatrix4', 'three', 'Box3.copy().applyMatrix4', (b, m) => {
    tb.min.set(b.min[0], b.min[1], b.min[2]); tb.max.set(b.max[0], b.max[1], b.max[2]);
    tb.applyMatrix4(tm.fromArray(m));
    return { min: Float32Array.of(tb.min.x, tb.min.y, tb.min.z), max: Float32Array.of(tb.max.x, tb.max.y, tb.max.z) };
  }],
];

/**
 * Float32 values by which the worst face of `got` lies beyond the face of `tight`, the smallest
 * float32 box containing the exact image (oracle/boxexact.ts `tightestBox`): 0 for the tightest
 * box; Infinity (a failure) when some face lies inside it, so the box misses part of the image, or is NaN.
 */
export function boxUlpsBeyondTightest(got: Box, tight: { min: number[]; max: number[] }): number {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    if (Number.isNaN(got.min[i]) || Number.isNaN(got.max[i])) return Infinity;
    const below = f32Steps(got.min[i], tight.min[i]), above = f32Steps(tight.max[i], got.max[i]);
    if (below < 0 || above < 0) return Infinity;
    worst = Math.max(worst, below, above);
  }
  return worst;
}

type RayT = (b: Box, r: Ray) => boolean;
const tr = /*@__PURE__*/ new THREE.Ray(), tv = /*@__PURE__*/ new THREE.Vector3();
const rayMethods: [string, string, string, RayT][] = [
  ['raymath intersectRay (padded)', 'raymath', 'intersectRay', (b, r) => ra.intersectRay(b, r) !== Infinity],
  ['slab without pad', 'bench', 'slab without pad', (b, r) => slabUnpadded(b, r) !== Infinity],
  ['three Ray.intersectsBox', 'three', 'Ray.intersectsBox', (b, r) => {
    tr.origin.set(r.origin[0], r.origin[1], r.origin[2]); tr.direction.set(r.direction[0], r.direction[1], r.direction[2]);
    tb.min.set(b.min[0], b.min[1], b.min[2]); tb.max.set(b.max[0], b.max[1], b.max[2]);
    return tr.intersectBox(tb, tv) !== null;
  }],
];

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 5);
  const rows: Accuracy[] = [];
  const n = opts.n;
  const sets: [string, [Box, Float32Array][]][] = [
    ['random affine', Array.from({ length: n }, () => [randomBox(rng), oracleAffine(rng)])],
    ['mirror (det < 0)', Array.from({ length: n }, () => [randomBox(rng), oracleAffine(rng, true)])],
    ['huge translation (1e6)', Array.from({ length: n },
      () => { const m = rng.affine(); m[12] *= 1e5; m[13] *= 1e5; m[14] *= 1e5; return [randomBox(rng), m]; })],
    ['projective (box in front of the eye)', Array.from({ length: n }, () => {
      // a box in front of a perspective camera looking down −z
      const f = 1 / Math.tan(0.5), nr = 0.1, fr = 100;
      const P = Float32Array.of(f, 0, 0, 0, 0, f, 0, 0, 0, 0, (fr + nr) / (nr - fr), -1, 0, 0, (2 * fr * nr) / (nr - fr), 0);
      const c = [rng.range(-2, 2), rng.range(-2, 2), -rng.range(5, 20)], e = [rng.range(0.1, 1), rng.range(0.1, 1), rng.range(0.1, 1)];
      return [{ min: Float32Array.of(c[0] - e[0], c[1] - e[1], c[2] - e[2]), max: Float32Array.of(c[0] + e[0], c[1] + e[1], c[2] + e[2]) }, P];
    })],
  ];
  for (const [regime, all] of sets) {
    // the exact oracle is BigInt arithmetic: a quarter of the inputs (at least 250) per regime
    const inputs = all.slice(0, Math.max(250, Math.floor(n / 4)));
    const tight = inputs.map(([b, m]) => tightestBox(b, m));
    for (const [method, lib, , f] of boxMethods) {
      const e = new Errors(), missing = new Rate();
      inputs.forEach(([b, m], k) => {
        const u = boxUlpsBeyondTightest(f(b, m), tight[k]);
        e.add(u);
        missing.add(u !== Infinity);
      });
      rows.push(e.summary(BOX, method, lib, regime, BOX_METRIC));
      rows.push(missing.summary(BOX_CONTAIN, method, lib, regime, 'rate of boxes not containing the exact image (exact oracle)'));
    }
  }
  // ray–box: exact oracle on the stored values; the error is the rate of false misses
  const m = Math.max(200, Math.floor(n / 4)); // exact rational arithmetic is slow
  const raySets: [string, [Box, Ray][]][] = [
    ['random rays', Array.from({ length: m }, () => { const b = randomBox(rng); return [b, randomRay(rng, b)]; })],
    ['grazing rays (edges, corners, faces)', grazingCases(opts.seed + 6, m).map((c) => [c.box, c.ray] as [Box, Ray])],
    ['ray in a face plane, d_i = ±0', Array.from({ length: m }, () => { const b = randomBox(rng); return [b, inPlaneRay(rng, b)]; })],
  ];
  for (const [regime, inputs] of raySets) {
    const truth = inputs.map(([b, r]) => exactRayBox(b, r).hit);
    for (const [method, lib, , f] of rayMethods) {
      const misses = new Rate();
      let falseHits = 0, hits = 0;
      inputs.forEach(([b, r], k) => {
        const got = f(b, r);
        if (truth[k]) { hits++; misses.add(got); } else if (got) falseHits++;
      });
      rows.push(misses.summary(RAYBOX, method, lib, regime, 'false-miss rate',
        `${hits} true hits of ${inputs.length}; ${falseHits} false hits (conservative)`));
    }
  }
  return rows;
}

export const aabbFamily: Family = {
  name: 'aabb',
  speed,
  accuracy,
  chart: [
    ...boxMethods.map(([method, lib, mm]) => ({ family: BOX, method, time: { op: 'aabb.transform', lib: lib as any, method: mm } })),
    ...rayMethods.map(([method, lib, mm]) => ({ family: RAYBOX, method, time: { op: 'aabb.intersectRay', lib: lib as any, method: mm } })),
  ],
};
