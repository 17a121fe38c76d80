/**
 * Euler angles from a rotation matrix and back, near gimbal lock: raymath's mat4.getEuler and
 * quat.toEuler against three's Euler.setFromRotationMatrix, order 'zyx' (R = Rz·Ry·Rx; three's
 * 'ZYX'), where the middle angle ±90° is the lock. Error: rotation angle (rad) between the input
 * rotation and the one rebuilt from the extracted angles (angles are not unique at the lock;
 * the rotation is).
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import * as rm from '../src/core/mat4.js';
import * as rq from '../src/core/quat.js';
import { Rng } from '../oracle/rng.js';
import { euler as eulerQuat } from '../oracle/quat.js';
import { quatToMat3 } from '../oracle/animate.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const EULER = 'Euler angles round trip';

/** Rotation angle (rad) between two rotation matrices (upper 3×3 of column-major 4×4s): 2·asin(‖A − B‖_F / 2√2). */
export function rotationDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let s = 0;
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) { const d = a[c * 4 + r] - b[c * 4 + r]; s += d * d; }
  if (!Number.isFinite(s)) return NaN;
  const x = Math.sqrt(s) / (2 * Math.SQRT2);
  return 2 * Math.asin(x < 1 ? x : 1);
}

/** Column-major 4×4 (double) of the rotation with Euler angles (x, y, z), order 'zyx', from the oracle. */
function rotation(x: number, y: number, z: number): Float64Array {
  const r = quatToMat3(eulerQuat(x, y, z, 'zyx'));
  const m = new Float64Array(16);
  for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) m[c * 4 + k] = r[c * 3 + k];
  m[15] = 1;
  return m;
}

type RoundTrip = (m: Float32Array) => ArrayLike<number>;
const e3 = new Float32Array(3), q4 = new Float32Array(4), m16 = new Float32Array(16);
const te = /*@__PURE__*/ new THREE.Euler(), tm = /*@__PURE__*/ new THREE.Matrix4(), tr = /*@__PURE__*/ new THREE.Matrix4();

const methods: [string, string, string, RoundTrip][] = [
  ['raymath mat4.getEuler', 'raymath', 'mat4.getEuler', (m) => { rm.getEuler(e3, m, 'zyx'); return rm.fromEuler(m16, e3[0], e3[1], e3[2], 'zyx'); }],
  ['raymath quat.toEuler (via fromMat3)', 'raymath', 'quat.fromMat3 + toEuler', (m) => {
    rq.fromMat3(q4, Float32Array.of(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]));
    rq.toEuler(e3, q4, 'zyx');
    return rm.fromEuler(m16, e3[0], e3[1], e3[2], 'zyx');
  }],
  ['three Euler.setFromRotationMatrix', 'three', 'Euler.setFromRotationMatrix', (m) => {
    te.setFromRotationMatrix(tm.fromArray(m), 'ZYX');
    return Float32Array.from(tr.makeRotationFromEuler(te).elements as number[]);
  }],
];

export function eulerRegimes(rng: Rng, n: number): [string, Float64Array[]][] {
  const ang = () => rng.range(-Math.PI, Math.PI);
  const lock = (eps: () => number) => () => { const s = rng.next() < 0.5 ? -1 : 1; return rotation(ang(), s * (Math.PI / 2 - eps()), ang()); };
  const mk = (f: () => Float64Array) => Array.from({ length: n }, f);
  return [
    ['random', mk(() => rotation(ang(), rng.range(-Math.PI / 2, Math.PI / 2), ang()))],
    ['near gimbal lock (pitch 90° − 1e-2…1e-7)', mk(lock(() => Math.pow(10, rng.range(-7, -2))))],
    ['gimbal lock (pitch = ±90°)', mk(lock(() => 0))],
  ];
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 11);
  const rows: Accuracy[] = [];
  for (const [regime, inputs] of eulerRegimes(rng, opts.n)) {
    for (const [method, lib, , f] of methods) {
      const e = new Errors();
      for (const exact of inputs) e.add(rotationDistance(f(Float32Array.from(exact)), exact));
      rows.push(e.summary(EULER, method, lib, regime, 'rotation-angle error of the round trip (rad)'));
    }
  }
  return rows;
}

function speed(): SpeedCase[] {
  const rng = new Rng(101);
  const M: Float32Array[] = [], tM: any[] = [];
  for (let i = 0; i < POOL; i++) {
    M.push(Float32Array.from(rotation(rng.range(-3, 3), rng.range(-1.5, 1.5), rng.range(-3, 3))));
    tM.push(new THREE.Matrix4().fromArray(M[i]));
  }
  const out = new Float32Array(3), q = new Float32Array(4), m3 = new Float32Array(9);
  const e = new THREE.Euler();
  return [
    { op: 'euler.extract', method: 'mat4.getEuler', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.getEuler(out, M[i], 'zyx'); do_not_optimize(out); } },
    { op: 'euler.extract', method: 'quat.fromMat3 + toEuler', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const m = M[i]; m3[0] = m[0]; m3[1] = m[1]; m3[2] = m[2]; m3[3] = m[4]; m3[4] = m[5]; m3[5] = m[6]; m3[6] =
      m[8]; m3[7] = m[9]; m3[8] = m[10]; rq.fromMat3(q, m3); rq.toEuler(out, q, 'zyx'); } do_not_optimize(out); } },
    { op: 'euler.extract', method: 'Euler.setFromRotationMatrix', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) e.setFromRotationMatrix(tM[i], 'ZYX'); do_not_optimize(e); } },
  ];
}

export const eulerFamily: Family = {
  name: 'euler',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: EULER, method, time: { op: 'euler.extract', lib: lib as any, method: m } })),
};
