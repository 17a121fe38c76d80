/**
 * vec3: dot, cross, normalize and point transform against gl-matrix, three.js and wgpu-matrix;
 * accuracy of normalize and cross in float32 ulps.
 */
import { do_not_optimize } from 'mitata';
import { vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import { vec3 as wVec3 } from 'wgpu-matrix';
import * as rv from '../src/core/vec3.js';
import * as chapter from '../src/chapter/chapter.js';
import { Rng } from '../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpErrorPerComponent } from '../oracle/ulp.js';
import { normalizeOracle, crossExact, structuredVectors, nearParallelPairs } from '../oracle/vec3.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, toF32, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const FAMILY_NORMALIZE = 'normalize';
const FAMILY_CROSS = 'cross';

function speed(): SpeedCase[] {
  const rng = new Rng(11);
  const A: Float32Array[] = [], B: Float32Array[] = [], M: Float32Array[] = [];
  const tA: any[] = [], tB: any[] = [], tM: any[] = [];
  for (let i = 0; i < POOL; i++) {
    A.push(rng.vec3(-10, 10));
    B.push(rng.vec3(-10, 10));
    M.push(rng.affine());
    tA.push(new THREE.Vector3(A[i][0], A[i][1], A[i][2]));
    tB.push(new THREE.Vector3(B[i][0], B[i][1], B[i][2]));
    tM.push(new THREE.Matrix4().fromArray(M[i]));
  }
  const out = new Float32Array(3);
  const tOut = new THREE.Vector3();
  const cases: SpeedCase[] = [
    // dot
    { op: 'vec3.dot', method: 'dot', lib: 'raymath', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += rv.dot(A[i], B[i]); do_not_optimize(s); } },
    { op: 'vec3.dot', method: 'vec3.dot', lib: 'gl-matrix', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += glVec3.dot(A[i], B[i]); do_not_optimize(s); } },
    { op: 'vec3.dot', method: 'Vector3.dot', lib: 'three', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += tA[i].dot(tB[i]); do_not_optimize(s); } },
    { op: 'vec3.dot', method: 'vec3.dot', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { let s = 0; for (let i = 0; i < POOL; i++) s += wVec3.dot(A[i], B[i]); do_not_optimize(s); } },
    // cross
    { op: 'vec3.cross', method: 'cross', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.cross(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'vec3.cross', method: 'vec3.cross', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glVec3.cross(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'vec3.cross', method: 'Vector3.crossVectors', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.crossVectors(tA[i], tB[i]); do_not_optimize(tOut); } },
    { op: 'vec3.cross', method: 'vec3.cross', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wVec3.cross(A[i], B[i], out); do_not_optimize(out); } },
    // normalize (three normalizes in place: copy + normalize is its idiom for out-of-place)
    { op: 'vec3.normalize', method: 'normalize', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.normalize(out, A[i]); do_not_optimize(out); } },
    { op: 'vec3.normalize', method: 'vec3.normalize', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glVec3.normalize(out, A[i]); do_not_optimize(out); } },
    { op: 'vec3.normalize', method: 'Vector3.copy().normalize', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.copy(tA[i]).normalize(); do_not_optimize(tOut); } },
    { op: 'vec3.normalize', method: 'vec3.normalize', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wVec3.normalize(A[i], out); do_not_optimize(out); } },
    // point transform by a 4×4 (divide by w)
    { op: 'vec3.transformPoint', method: 'transformPoint', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.transformPoint(out, A[i], M[i]); do_not_optimize(out); } },
    { op: 'vec3.transformPoint', method: 'vec3.transformMat4', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glVec3.transformMat4(out, A[i], M[i]); do_not_optimize(out); } },
    { op: 'vec3.transformPoint', method: 'Vector3.copy().applyMatrix4', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.copy(tA[i]).applyMatrix4(tM[i]); do_not_optimize(tOut); } },
    { op: 'vec3.transformPoint', method: 'vec3.transformMat4', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wVec3.transformMat4(A[i], M[i], out); do_not_optimize(out); } },
    // the chapter's own functions allocate their results
    { op: 'vec3.cross', method: 'crossProduct', lib: 'chapter', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = chapter.crossProduct(A[i], B[i]); do_not_optimize(r); } },
    { op: 'vec3.normalize', method: 'normalize', lib: 'chapter', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = chapter.normalize(A[i]); do_not_optimize(r); } },
  ];
  return cases;
}

type V3 = (a: Float32Array) => ArrayLike<number>;
type C3 = (a: Float32Array, b: Float32Array) => ArrayLike<number>;

const o3 = new Float32Array(3);
const tv = /*@__PURE__*/ new THREE.Vector3();
const tw = /*@__PURE__*/ new THREE.Vector3();

const normalizeMethods: [string, string, V3][] = [
  ['raymath normalize', 'raymath', (a) => rv.normalize(o3, a)],
  ['gl-matrix normalize', 'gl-matrix', (a) => glVec3.normalize(o3, a) as Float32Array],
  ['three normalize', 'three', (a) => toF32(tv.set(a[0], a[1], a[2]).normalize().toArray())],
  ['wgpu-matrix normalize', 'wgpu-matrix', (a) => wVec3.normalize(a, o3)],
  ['chapter normalize', 'chapter', (a) => Float32Array.from(chapter.normalize(a) as ArrayLike<number>)],
];

const crossMethods: [string, string, C3][] = [
  ['raymath cross', 'raymath', (a, b) => rv.cross(o3, a, b)],
  ['gl-matrix cross', 'gl-matrix', (a, b) => glVec3.cross(o3, a, b) as Float32Array],
  ['three cross', 'three', (a, b) => toF32(tv.set(a[0], a[1], a[2]).cross(tw.set(b[0], b[1], b[2])).toArray())],
  ['wgpu-matrix cross', 'wgpu-matrix', (a, b) => wVec3.cross(a, b, o3)],
  ['chapter crossProduct', 'chapter', (a, b) => Float32Array.from(chapter.crossProduct(a, b) as ArrayLike<number>)],
];

/** Input regimes for one vector: random, tiny, huge, denormal, zero. */
export function vectorRegimes(rng: Rng, n: number): [string, Float32Array[]][] {
  const gen = (f: () => number) => Array.from({ length: n }, () => Float32Array.of(f(), f(), f()));
  return [
    ['random', gen(() => rng.range(-10, 10))],
    ['tiny (1e-30…1e-20)', gen(() => rng.logMagnitude(-30, -20))],
    ['huge (1e20…1e38)', gen(() => rng.logMagnitude(20, 38))],
    ['denormals (1e-44…1e-38)', gen(() => rng.logMagnitude(-44, -38))],
    ['wide range (1e-30…1e30 mixed)', gen(() => rng.logMagnitude(-30, 30))],
    ['structured (axes, ±0, extremes)', structuredVectors()],
  ];
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed);
  const rows: Accuracy[] = [];
  const metricN = 'float32 ulps (per component, vs the double result: 0.5 = correctly rounded)';
  for (const [regime, inputs] of vectorRegimes(rng, opts.n)) {
    const want = inputs.map((a) => normalizeOracle(a));
    for (const [method, lib, f] of normalizeMethods) {
      const e = new Errors();
      inputs.forEach((a, k) => {
        e.add(ulpErrorPerComponent(Float32Array.from(f(a)), want[k]));
      });
      rows.push(e.summary(FAMILY_NORMALIZE, method, lib, regime, metricN));
    }
  }
  rows.push(...zeroVector());
  // cross: random, nearly parallel (cancellation), huge and tiny magnitudes
  const metricC = 'float32 ulps of the result magnitude';
  const pairs: [string, [Float32Array, Float32Array][]][] = [];
  const mk = (f: () => [Float32Array, Float32Array]) => Array.from({ length: opts.n }, f);
  pairs.push(['random', mk(() => [rng.vec3(-10, 10), rng.vec3(-10, 10)])]);
  pairs.push(['nearly parallel', nearParallelPairs(rng, opts.n)]);
  pairs.push(['tiny (1e-30…1e-20)',
    mk(() => [Float32Array.of(rng.logMagnitude(-30, -20), rng.logMagnitude(-30, -20), rng.logMagnitude(-30, -20)),
    Float32Array.of(rng.logMagnitude(-30, -20), rng.logMagnitude(-30, -20), rng.logMagnitude(-30, -20))])]);
  pairs.push(['huge (1e15…1e19)',
    mk(() => [Float32Array.of(rng.logMagnitude(15, 19), rng.logMagnitude(15, 19), rng.logMagnitude(15, 19)),
    Float32Array.of(rng.logMagnitude(15, 19), rng.logMagnitude(15, 19), rng.logMagnitude(15, 19))])]);
  for (const [regime, inputs] of pairs) {
    const want = inputs.map(([a, b]) => crossExact(a, b));
    for (const [method, lib, f] of crossMethods) {
      const e = new Errors();
      inputs.forEach(([a, b], k) => {
        e.add(ulpErrorOfMagnitude(Float32Array.from(f(a, b)), want[k]));
      });
      rows.push(e.summary(FAMILY_CROSS, method, lib, regime, metricC));
    }
  }
  return rows;
}

/** normalize(0): the rule is 0, never NaN. Error = 0 for [0,0,0], Infinity (non-finite) otherwise. */
function zeroVector(): Accuracy[] {
  const rows: Accuracy[] = [];
  const zero = new Float32Array(3);
  for (const [method, lib, f] of normalizeMethods) {
    const e = new Errors();
    const r = f(zero);
    e.add(r[0] === 0 && r[1] === 0 && r[2] === 0 ? 0 : Number.isNaN(r[0]) ? NaN : Math.abs(r[0]) + Math.abs(r[1]) + Math.abs(r[2]));
    rows.push(e.summary(FAMILY_NORMALIZE, method, lib, 'zero vector', 'float32 ulps (per component)'));
  }
  return rows;
}

export const vec3Family: Family = {
  name: 'vec3',
  speed,
  accuracy,
  chart: [
    ...normalizeMethods.map(([method, lib]) => ({ family: FAMILY_NORMALIZE, method,
      time: { op: 'vec3.normalize', lib: lib as any,
      method: lib === 'raymath' || lib === 'chapter' ? 'normalize' : lib === 'three' ? 'Vector3.copy().normalize' : 'vec3.normalize' } })),
    ...crossMethods.map(([method, lib]) => ({ family: FAMILY_CROSS, method,
      time: { op: 'vec3.cross', lib: lib as any,
      method: lib === 'raymath' ? 'cross' : lib === 'chapter' ? 'crossProduct' : lib === 'three' ? 'Vector3.crossVectors' : 'vec3.cross' } })),
  ],
};
