/**
 * Normal transform: the signed cofactor (raymath transformNormal), the inverse transpose
 * (raymath normalMatrix, gl-matrix normalFromMat4, three getNormalMatrix), the unsigned cofactor,
 * and transforming the normal "as a vector" (wrong under non-uniform scale: shown to say why).
 * Error: angle (rad) between the result and the oracle's normal.
 */
import { do_not_optimize } from 'mitata';
import { mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import * as rv from '../src/core/vec3.js';
import * as rm from '../src/core/mat4.js';
import { Rng } from '../oracle/rng.js';
import * as oracle from '../oracle/chapter.js';
import { randomAffine } from '../oracle/box.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';
import { rotation3, toRows } from './mat4.js';

const NORMAL = 'normal transform';

/** cof(M)·n normalized, without the sign of det M: flips normals under a mirror. */
export function cofactorUnsigned(out: Float32Array, n: ArrayLike<number>, m: ArrayLike<number>): Float32Array {
  const m0 = m[0], m1 = m[1], m2 = m[2], m4 = m[4], m5 = m[5], m6 = m[6], m8 = m[8], m9 = m[9], m10 = m[10];
  const x = (m5 * m10 - m6 * m9) * n[0] + (m9 * m2 - m10 * m1) * n[1] + (m1 * m6 - m2 * m5) * n[2];
  const y = (m6 * m8 - m4 * m10) * n[0] + (m10 * m0 - m8 * m2) * n[1] + (m2 * m4 - m0 * m6) * n[2];
  const z = (m4 * m9 - m5 * m8) * n[0] + (m8 * m1 - m9 * m0) * n[1] + (m0 * m5 - m1 * m4) * n[2];
  const l = Math.sqrt(x * x + y * y + z * z);
  const s = l > 0 ? 1 / l : 0;
  out[0] = x * s; out[1] = y * s; out[2] = z * s;
  return out;
}

/** Angle (rad) between got and want; a zero or non-finite result where a normal was due counts as π/2 / NaN. */
export function normalError(got: ArrayLike<number>, want: ArrayLike<number>): number {
  for (let i = 0; i < 3; i++) if (!Number.isFinite(got[i])) return NaN;
  const lg = Math.hypot(got[0], got[1], got[2]), lw = Math.hypot(want[0], want[1], want[2]);
  if (lw === 0) return lg === 0 ? 0 : Math.PI / 2;
  if (lg === 0) return Math.PI / 2;
  const d = [0, 1, 2].map((i) => got[i] / lg - want[i] / lw), s = [0, 1, 2].map((i) => got[i] / lg + want[i] / lw);
  return 2 * Math.atan2(Math.hypot(d[0], d[1], d[2]), Math.hypot(s[0], s[1], s[2]));
}

type NT = (n: Float32Array, m: Float32Array) => ArrayLike<number>;
const o3 = new Float32Array(3), m3 = new Float32Array(9);
const t3 = /*@__PURE__*/ new THREE.Matrix3(), t4 = /*@__PURE__*/ new THREE.Matrix4(), tv = /*@__PURE__*/ new THREE.Vector3();

const methods: [string, string, string, NT][] = [
  ['raymath transformNormal (signed cofactor)', 'raymath', 'transformNormal', (n, m) => rv.transformNormal(o3, n, m)],
  ['raymath normalMatrix (inverse transpose)', 'raymath', 'normalMatrix + transformMat3', (n, m) => {
    rm.normalMatrix(m3, m);
    const x = m3[0] * n[0] + m3[3] * n[1] + m3[6] * n[2], y = m3[1] * n[0] + m3[4] * n[1] + m3[7] * n[2], z = m3[2] * n[0] + m3[5] * n[1] + m3[8] * n[2];
    return rv.normalize(o3, Float32Array.of(x, y, z));
  }],
  ['gl-matrix normalFromMat4 (inverse transpose)', 'gl-matrix', 'mat3.normalFromMat4 + transformMat3', (n, m) => {
    if (glMat3.normalFromMat4(m3, m) === null) return Float32Array.of(NaN, NaN, NaN);
    return glVec3.normalize(o3, glVec3.transformMat3(o3, n, m3)) as Float32Array;
  }],
  ['three getNormalMatrix (inverse transpose)', 'three', 'getNormalMatrix + applyNormalMatrix', (n, m) => {
    t3.getNormalMatrix(t4.fromArray(m));
    const r = tv.set(n[0], n[1], n[2]).applyNormalMatrix(t3);
    return Float32Array.of(r.x, r.y, r.z);
  }],
  ['cofactor without det sign', 'bench', 'cofactor (unsigned)', (n, m) => cofactorUnsigned(o3, n, m)],
  ['"as a vector" (wrong)', 'raymath', 'transformVector + normalize', (n, m) => rv.normalize(o3, rv.transformVector(o3, n, m))],
];

/** Rotation · diag(s) · rotation, as an affine float32 matrix with a random translation. */
function scaled(rng: Rng, s: readonly number[]): Float32Array {
  const U = rotation3(rng.quat()), V = rotation3(rng.quat());
  const m = new Float32Array(16);
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) {
      let acc = 0;
      for (let k = 0; k < 3; k++) acc += U[k * 3 + r] * s[k] * V[c * 3 + k];
      m[c * 4 + r] = acc;
    }
  m[12] = rng.range(-5, 5); m[13] = rng.range(-5, 5); m[14] = rng.range(-5, 5); m[15] = 1;
  return m;
}

export function normalRegimes(rng: Rng, n: number): [string, [Float32Array, Float32Array][]][] {
  const mk = (f: () => Float32Array) => Array.from({ length: n }, () => [rng.unitVec3(), f()] as [Float32Array, Float32Array]);
  return [
    ['random affine (non-uniform scale)', mk(() => randomAffine(rng))],
    ['mirror (det < 0)', mk(() => randomAffine(rng, true))],
    ['extreme scale ratio (1e-4 : 1e4)', mk(() => scaled(rng, [1e-4, 1, 1e4]))],
    ['ill-conditioned (scale 1e-7, 1, 1)', mk(() => scaled(rng, [1e-7, 1, 1]))],
    ['singular (scale 0, 1, 1)', Array.from({ length: n }, () => {
      // the flattening axis is x before the rotation: U · diag(0,1,1) with V = identity
      const U = rotation3(rng.quat());
      const m = new Float32Array(16);
      for (let c = 1; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = U[c * 3 + r];
      m[15] = 1;
      return [rng.unitVec3(), m] as [Float32Array, Float32Array];
    })],
  ];
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 7);
  const rows: Accuracy[] = [];
  for (const [regime, inputs] of normalRegimes(rng, opts.n)) {
    for (const [method, lib, , f] of methods) {
      const e = new Errors();
      for (const [nrm, m] of inputs) e.add(normalError(f(nrm, m), oracle.transformNormal(toRows(m), nrm)));
      rows.push(e.summary(NORMAL, method, lib, regime, 'angle error (rad); a lost normal = π/2'));
    }
  }
  return rows;
}

function speed(): SpeedCase[] {
  const rng = new Rng(61);
  const N: Float32Array[] = [], M: Float32Array[] = [];
  for (let i = 0; i < POOL; i++) { N.push(rng.unitVec3()); M.push(randomAffine(rng)); }
  const out = new Float32Array(3), nm = new Float32Array(9);
  const tM: any[] = M.map((m) => new THREE.Matrix4().fromArray(m)), tN: any[] = N.map((v) => new THREE.Vector3(v[0], v[1], v[2]));
  const tm3 = new THREE.Matrix3(), tOut = new THREE.Vector3();
  return [
    { op: 'normal transform', method: 'transformNormal', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.transformNormal(out, N[i], M[i]); do_not_optimize(out); } },
    { op: 'normal transform', method: 'normalMatrix + transformMat3', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { rm.normalMatrix(nm, M[i]); glVec3.normalize(out,
      glVec3.transformMat3(out, N[i], nm)); } do_not_optimize(out); } },
    { op: 'normal transform', method: 'mat3.normalFromMat4 + transformMat3', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { glMat3.normalFromMat4(nm, M[i]); glVec3.normalize(out,
      glVec3.transformMat3(out, N[i], nm)); } do_not_optimize(out); } },
    { op: 'normal transform', method: 'getNormalMatrix + applyNormalMatrix', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { tm3.getNormalMatrix(tM[i]); tOut.copy(tN[i]).applyNormalMatrix(tm3); } do_not_optimize(tOut); } },
    { op: 'normal transform', method: 'cofactor (unsigned)', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) cofactorUnsigned(out, N[i], M[i]); do_not_optimize(out); } },
    { op: 'normal transform', method: 'transformVector + normalize', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.normalize(out, rv.transformVector(out, N[i], M[i])); do_not_optimize(out); } },
  ];
}

export const normalFamily: Family = {
  name: 'normal',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: NORMAL, method, time: { op: 'normal transform', lib: lib as any, method: m } })),
};
