/**
 * Quaternions: multiply, slerp and vector rotation against gl-matrix, three.js and wgpu-matrix;
 * accuracy of rotation interpolation (slerp, nlerp and the chapter's slerp) and of rotating a
 * vector (rotation-angle error, float32 ulps).
 */
import { do_not_optimize } from 'mitata';
import { quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import { quat as wQuat, vec3 as wVec3 } from 'wgpu-matrix';
import * as rq from '../src/core/quat.js';
import * as chapter from '../src/chapter/chapter.js';
import { Rng } from '../oracle/rng.js';
import { ulpErrorOfMagnitude } from '../oracle/ulp.js';
import * as oracle from '../oracle/chapter.js';
import { slerpRef, normalize4 } from '../oracle/quat.js';
import { rotationAngle64 } from '../oracle/animate.js';
import { rotateByQuatOracle } from '../oracle/vec3.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const INTERP = 'rotation interpolation';
const ROTATE = 'quaternion rotation of a vector';

/** [x,y,z,w] → the chapter's [w,x,y,z]. */
export function toWXYZ(q: ArrayLike<number>): number[] {
  return [q[3], q[0], q[1], q[2]];
}

/** The chapter's slerp exactly as printed (acos, sqrt(1 − dot²), lerp above 0.9995), [x,y,z,w]. */
export function chapterPrintedSlerp(out: Float32Array, a: ArrayLike<number>, b: ArrayLike<number>, t: number): Float32Array {
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let dot = a[0] * bx + a[1] * by + a[2] * bz + a[3] * bw;
  if (dot < 0) { bx = -bx; by = -by; bz = -bz; bw = -bw; dot = -dot; }
  if (dot > 0.9995) {
    const x = a[0] + t * (bx - a[0]), y = a[1] + t * (by - a[1]), z = a[2] + t * (bz - a[2]), w = a[3] + t * (bw - a[3]);
    const l = Math.sqrt(x * x + y * y + z * z + w * w);
    out[0] = x / l; out[1] = y / l; out[2] = z / l; out[3] = w / l;
    return out;
  }
  const theta = Math.acos(dot);
  const s = Math.sqrt(1 - dot * dot);
  const ka = Math.sin((1 - t) * theta) / s, kb = Math.sin(t * theta) / s;
  out[0] = ka * a[0] + kb * bx; out[1] = ka * a[1] + kb * by; out[2] = ka * a[2] + kb * bz; out[3] = ka * a[3] + kb * bw;
  return out;
}

/** The chapter's rotation as printed: two full Hamilton products q·(0,v)·q̄ ([x,y,z,w] storage). */
export function chapterTwoProductRotate(out: Float32Array, v: ArrayLike<number>, q: ArrayLike<number>): Float32Array {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  // p = q·(0, v)
  const pw = -qx * vx - qy * vy - qz * vz;
  const px = qw * vx + qy * vz - qz * vy;
  const py = qw * vy + qz * vx - qx * vz;
  const pz = qw * vz + qx * vy - qy * vx;
  // p·q̄ (the conjugate is the inverse of a unit q)
  out[0] = -pw * qx + px * qw - py * qz + pz * qy;
  out[1] = -pw * qy + py * qw - pz * qx + px * qz;
  out[2] = -pw * qz + pz * qw - px * qy + py * qx;
  return out;
}

function speed(): SpeedCase[] {
  const rng = new Rng(21);
  const A: Float32Array[] = [], B: Float32Array[] = [], V: Float32Array[] = [], T: number[] = [];
  const tA: any[] = [], tB: any[] = [], tV: any[] = [];
  const cA: number[][] = [], cB: number[][] = [], cV: number[][] = [];
  for (let i = 0; i < POOL; i++) {
    A.push(rng.quat()); B.push(rng.quat()); V.push(rng.vec3(-10, 10)); T.push(rng.next());
    tA.push(new THREE.Quaternion(A[i][0], A[i][1], A[i][2], A[i][3]));
    tB.push(new THREE.Quaternion(B[i][0], B[i][1], B[i][2], B[i][3]));
    tV.push(new THREE.Vector3(V[i][0], V[i][1], V[i][2]));
    cA.push(toWXYZ(A[i])); cB.push(toWXYZ(B[i])); cV.push(Array.from(V[i]));
  }
  const out = new Float32Array(4), out3 = new Float32Array(3);
  const tq = new THREE.Quaternion(), tv = new THREE.Vector3();
  return [
    { op: 'quat.multiply', method: 'multiply', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rq.multiply(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'quat.multiply', method: 'quat.multiply', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glQuat.multiply(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'quat.multiply', method: 'Quaternion.multiplyQuaternions', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tq.multiplyQuaternions(tA[i], tB[i]); do_not_optimize(tq); } },
    { op: 'quat.multiply', method: 'quat.multiply', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wQuat.multiply(A[i], B[i], out); do_not_optimize(out); } },
    { op: 'quat.slerp', method: 'slerp', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rq.slerp(out, A[i], B[i], T[i]); do_not_optimize(out); } },
    { op: 'quat.slerp', method: 'nlerp', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rq.nlerp(out, A[i], B[i], T[i]); do_not_optimize(out); } },
    { op: 'quat.slerp', method: 'quat.slerp', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glQuat.slerp(out, A[i], B[i], T[i]); do_not_optimize(out); } },
    { op: 'quat.slerp', method: 'Quaternion.slerpQuaternions', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tq.slerpQuaternions(tA[i], tB[i], T[i]); do_not_optimize(tq); } },
    { op: 'quat.slerp', method: 'quat.slerp', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wQuat.slerp(A[i], B[i], T[i], out); do_not_optimize(out); } },
    { op: 'quat.slerp', method: 'slerp', lib: 'chapter', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = chapter.slerp(cA[i], cB[i], T[i]); do_not_optimize(r); } },
    { op: 'quat.slerp', method: 'slerp as printed', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) chapterPrintedSlerp(out, A[i], B[i], T[i]); do_not_optimize(out); } },
    { op: 'quat.rotate', method: 'rotateVec3', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rq.rotateVec3(out3, A[i], V[i]); do_not_optimize(out3); } },
    { op: 'quat.rotate', method: 'vec3.transformQuat', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glVec3.transformQuat(out3, V[i], A[i]); do_not_optimize(out3); } },
    { op: 'quat.rotate', method: 'Vector3.copy().applyQuaternion', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tv.copy(tV[i]).applyQuaternion(tA[i]); do_not_optimize(tv); } },
    { op: 'quat.rotate', method: 'vec3.transformQuat', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wVec3.transformQuat(V[i], A[i], out3); do_not_optimize(out3); } },
    { op: 'quat.rotate', method: 'rotateVectorByQuaternion', lib: 'chapter', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = chapter.rotateVectorByQuaternion(cV[i], cA[i]); do_not_optimize(r); } },
    { op: 'quat.rotate', method: 'two products q·v·q̄', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) chapterTwoProductRotate(out3, V[i], A[i]); do_not_optimize(out3); } },
  ];
}

type Interp = (a: Float32Array, b: Float32Array, t: number) => ArrayLike<number>;
const q4 = new Float32Array(4);
const tqa = /*@__PURE__*/ new THREE.Quaternion(), tqb = /*@__PURE__*/ new THREE.Quaternion(), tqo = /*@__PURE__*/ new THREE.Quaternion();

const interpMethods: [string, string, string, Interp][] = [
  ['raymath slerp', 'raymath', 'slerp', (a, b, t) => rq.slerp(q4, a, b, t)],
  ['raymath nlerp', 'raymath', 'nlerp', (a, b, t) => rq.nlerp(q4, a, b, t)],
  ['gl-matrix slerp', 'gl-matrix', 'quat.slerp', (a, b, t) => glQuat.slerp(q4, a, b, t) as Float32Array],
  ['three slerp', 'three', 'Quaternion.slerpQuaternions', (a, b, t) => {
    tqo.slerpQuaternions(tqa.set(a[0], a[1], a[2], a[3]), tqb.set(b[0], b[1], b[2], b[3]), t);
    return Float32Array.of(tqo.x, tqo.y, tqo.z, tqo.w);
  }],
  ['wgpu-matrix slerp', 'wgpu-matrix', 'quat.slerp', (a, b, t) => wQuat.slerp(a, b, t, q4)],
  ['chapter slerp', 'chapter', 'slerp', (a, b, t) => {
    const r = chapter.slerp(toWXYZ(a), toWXYZ(b), t) as ArrayLike<number>;
    return Float32Array.of(r[1], r[2], r[3], r[0]);
  }],
  ['chapter slerp as printed', 'bench', 'slerp as printed', (a, b, t) => chapterPrintedSlerp(q4, a, b, t)],
];

/** A unit quaternion (float32) a small rotation `angle` (radians) away from `q`, about a random axis. */
function near(rng: Rng, q: Float32Array, angle: number): Float32Array {
  const ax = rng.unitVec3();
  const s = Math.sin(angle / 2), c = Math.cos(angle / 2);
  const d = [c, s * ax[0], s * ax[1], s * ax[2]];
  const r = oracle.quatMultiply(toWXYZ(q), d);
  const l = Math.hypot(r[0], r[1], r[2], r[3]);
  return Float32Array.of(r[1] / l, r[2] / l, r[3] / l, r[0] / l);
}

/** Interpolation inputs per regime: [a, b, t]. */
export function interpRegimes(rng: Rng, n: number): [string, [Float32Array, Float32Array, number][]][] {
  const mk = (f: () => [Float32Array, Float32Array, number]) => Array.from({ length: n }, f);
  return [
    ['random', mk(() => [rng.quat(), rng.quat(), rng.next()])],
    ['tiny angle (1e-7…1e-3 rad)', mk(() => { const a = rng.quat(); return [a, near(rng, a, Math.pow(10, rng.range(-7, -3))), rng.next()]; })],
    ['identical quaternions', mk(() => { const a = rng.quat(); return [a, a, rng.next()]; })],
    ['antipodal (q, −q)', mk(() => { const a = rng.quat(); return [a, a.map((x) => -x), rng.next()]; })],
    ['near 180° (dot ≈ 0)', mk(() => { const a = rng.quat(); return [a, near(rng, a, Math.PI - Math.pow(10, rng.range(-6, -1))), rng.next()]; })],
  ];
}

/** Rotation-angle error (radians) of `got` against `want`, the oracle's slerp of the same inputs. */
export function interpError(got: ArrayLike<number>, want: ArrayLike<number>): number {
  for (let i = 0; i < 4; i++) if (!Number.isFinite(got[i])) return NaN;
  if (got[0] === 0 && got[1] === 0 && got[2] === 0 && got[3] === 0) return NaN;
  return rotationAngle64(normalize4(got), want);
}

type Rot = (v: Float32Array, q: Float32Array) => ArrayLike<number>;
const o3 = new Float32Array(3);
const tv = /*@__PURE__*/ new THREE.Vector3();

const rotateMethods: [string, string, string, Rot][] = [
  ['raymath rotateVec3', 'raymath', 'rotateVec3', (v, q) => rq.rotateVec3(o3, q, v)],
  ['gl-matrix transformQuat', 'gl-matrix', 'vec3.transformQuat', (v, q) => glVec3.transformQuat(o3, v, q) as Float32Array],
  ['three applyQuaternion', 'three', 'Vector3.copy().applyQuaternion',
    (v, q) => Float32Array.of(...tv.set(v[0], v[1], v[2]).applyQuaternion(tqa.set(q[0], q[1], q[2], q[3])).toArray())],
  ['chapter rotateVectorByQuaternion', 'chapter', 'rotateVectorByQuaternion',
    (v, q) => Float32Array.from(chapter.rotateVectorByQuaternion(Array.from(v), toWXYZ(q)) as ArrayLike<number>)],
  ['chapter two products (as printed)', 'bench', 'two products q·v·q̄', (v, q) => chapterTwoProductRotate(o3, v, q)],
];

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 2);
  const rows: Accuracy[] = [];
  for (const [regime, inputs] of interpRegimes(rng, opts.n)) {
    const want = inputs.map(([a, b, t]) => slerpRef(a, b, t));
    for (const [method, lib, , f] of interpMethods) {
      const e = new Errors();
      inputs.forEach(([a, b, t], k) => {
        e.add(interpError(f(a, b, t), want[k]));
      });
      rows.push(e.summary(INTERP, method, lib, regime, 'rotation-angle error (rad)'));
    }
  }
  const rotInputs: [string, [Float32Array, Float32Array][]][] = [
    ['random', Array.from({ length: opts.n }, () => [rng.vec3(-10, 10), rng.quat()])],
    ['near identity (angle < 1e-4)', Array.from({ length: opts.n }, () => [rng.vec3(-10, 10), near(rng, Float32Array.of(0, 0, 0, 1), rng.range(0, 1e-4))])],
    ['huge vectors (1e30)', Array.from({ length: opts.n },
      () => [Float32Array.of(rng.logMagnitude(29, 30), rng.logMagnitude(29, 30), rng.logMagnitude(29, 30)), rng.quat()])],
  ];
  for (const [regime, inputs] of rotInputs) {
    const want = inputs.map(([v, q]) => rotateByQuatOracle(v, normalize4(q)));
    for (const [method, lib, , f] of rotateMethods) {
      const e = new Errors();
      inputs.forEach(([v, q], k) => {
        e.add(ulpErrorOfMagnitude(Float32Array.from(f(v, q)), want[k]));
      });
      rows.push(e.summary(ROTATE, method, lib, regime, 'float32 ulps of |v|'));
    }
  }
  return rows;
}

export const quatFamily: Family = {
  name: 'quat',
  speed,
  accuracy,
  chart: [
    ...interpMethods.map(([method, lib, m]) => ({ family: INTERP, method, time: { op: 'quat.slerp', lib: lib as any, method: m } })),
    ...rotateMethods.map(([method, lib, m]) => ({ family: ROTATE, method, time: { op: 'quat.rotate', lib: lib as any, method: m } })),
  ],
};
