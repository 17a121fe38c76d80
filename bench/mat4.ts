/**
 * 4×4 matrices: multiply, invert, lookAt, fromEuler, perspective and the affine tiers against
 * gl-matrix, three.js and wgpu-matrix; accuracy of multiply (float32 ulps of the row·column
 * magnitude) and of the inverse as a function of the condition number.
 */
import { do_not_optimize } from 'mitata';
import { mat4 as glMat4, quat as glQuat } from 'gl-matrix';
import * as THREE from 'three';
import { mat4 as wMat4, quat as wQuat } from 'wgpu-matrix';
import * as rm from '../src/core/mat4.js';
import { Rng } from '../oracle/rng.js';
import { ulpF32 } from '../oracle/ulp.js';
import * as oracle from '../oracle/chapter.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const MULTIPLY = '4×4 multiply';
const INVERSE = '4×4 inverse';
const SINGULAR = '4×4 inverse of a singular matrix';
const RESIDUAL = '4×4 inverse residual';

/** Column-major 4×4 → the oracle's rows (m[row][col]). */
export function toRows(m: ArrayLike<number>): number[][] {
  const r: number[][] = [[], [], [], []];
  for (let c = 0; c < 4; c++) for (let i = 0; i < 4; i++) r[i][c] = m[c * 4 + i];
  return r;
}

/** A 3×3 rotation (column-major, double) from a unit quaternion [x,y,z,w]. */
export function rotation3(q: ArrayLike<number>): number[] {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ];
}

/**
 * Affine float32 matrix whose upper 3×3 is U·diag(s, s/√κ, s/κ)·V (random rotations U, V), so its
 * 2-norm condition number is κ before rounding; translation in [−10, 10)³.
 */
export function affineWithCondition(rng: Rng, kappa: number): Float32Array {
  const U = rotation3(rng.quat()), V = rotation3(rng.quat());
  const s = rng.range(0.5, 2);
  const d = [s, s / Math.sqrt(kappa), s / kappa];
  const m = new Float32Array(16);
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) {
      let acc = 0;
      for (let k = 0; k < 3; k++) acc += U[k * 3 + r] * d[k] * V[c * 3 + k];
      m[c * 4 + r] = acc;
    }
  m[12] = rng.range(-10, 10); m[13] = rng.range(-10, 10); m[14] = rng.range(-10, 10); m[15] = 1;
  return m;
}

/** A projective matrix: a perspective projection times a random rigid view (float32). */
export function projective(rng: Rng): Float32Array {
  const f = 1 / Math.tan(rng.range(0.3, 1.2) / 2), aspect = rng.range(0.5, 2), n = rng.range(0.01, 1), far = rng.range(10, 1000);
  const P = [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + n) / (n - far), -1, 0, 0, (2 * far * n) / (n - far), 0];
  const V = affineWithCondition(rng, 1);
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    let s = 0;
    for (let k = 0; k < 4; k++) s += P[k * 4 + r] * V[c * 4 + k];
    out[c * 4 + r] = s;
  }
  return out;
}

function speed(): SpeedCase[] {
  const rng = new Rng(31);
  const A: Float32Array[] = [], B: Float32Array[] = [], E: Float32Array[] = [], T: Float32Array[] = [], U: Float32Array[] = [];
  const ang: number[][] = [], fov: number[] = [], asp: number[] = [];
  const tA: any[] = [], tB: any[] = [], tE: any[] = [], tT: any[] = [], tU: any[] = [], tEul: any[] = [];
  for (let i = 0; i < POOL; i++) {
    A.push(rng.affine()); B.push(rng.affine());
    E.push(rng.vec3(-10, 10)); T.push(rng.vec3(-10, 10)); U.push(Float32Array.of(0, 1, 0));
    ang.push([rng.range(-3, 3), rng.range(-1.5, 1.5), rng.range(-3, 3)]);
    fov.push(rng.range(0.5, 1.5)); asp.push(rng.range(0.5, 2));
    tA.push(new THREE.Matrix4().fromArray(A[i])); tB.push(new THREE.Matrix4().fromArray(B[i]));
    tE.push(new THREE.Vector3(E[i][0], E[i][1], E[i][2])); tT.push(new THREE.Vector3(T[i][0], T[i][1], T[i][2])); tU.push(new THREE.Vector3(0, 1, 0));
    // three's 'ZYX' order string means R = Rz·Ry·Rx as well (x applied first)
    tEul.push(new THREE.Euler(ang[i][0], ang[i][1], ang[i][2], 'ZYX'));
  }
  const out = new Float32Array(16), q = new Float32Array(4);
  // quaternions (not unit: both libraries normalize or assume as documented), translations, scales
  const rq = new Rng(37), Q: Float32Array[] = [], V: Float32Array[] = [], S: Float32Array[] = [];
  for (let i = 0; i < POOL; i++) {
    Q.push(Float32Array.of(rq.range(-1, 1), rq.range(-1, 1), rq.range(-1, 1), rq.range(-1, 1)));
    V.push(rq.vec3(-10, 10)); S.push(rq.vec3(0.5, 2));
  }
  const tOut = new THREE.Matrix4();
  const RAD2DEG = 180 / Math.PI;
  const near = 0.1, far = 100;
  return [
    { op: 'mat4.multiply', method: 'multiply', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.multiply(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'mat4.multiply', method: 'multiplyAffine', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.multiplyAffine(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'mat4.multiply', method: 'mat4.multiply', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glMat4.multiply(out, A[i], B[i]); do_not_optimize(out); } },
    { op: 'mat4.multiply', method: 'Matrix4.multiplyMatrices', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.multiplyMatrices(tA[i], tB[i]); do_not_optimize(tOut); } },
    { op: 'mat4.multiply', method: 'mat4.multiply', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.multiply(A[i], B[i], out); do_not_optimize(out); } },

    { op: 'mat4.invert', method: 'invert', lib: 'raymath', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = rm.invert(out, A[i]); do_not_optimize(r); } },
    { op: 'mat4.invert', method: 'invertAffine', lib: 'raymath', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = rm.invertAffine(out, A[i]); do_not_optimize(r); } },
    { op: 'mat4.invert', method: 'mat4.invert', lib: 'gl-matrix', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = glMat4.invert(out, A[i]); do_not_optimize(r); } },
    { op: 'mat4.invert', method: 'Matrix4.copy().invert', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.copy(tA[i]).invert(); do_not_optimize(tOut); } },
    { op: 'mat4.invert', method: 'mat4.inverse', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.inverse(A[i], out); do_not_optimize(out); } },

    { op: 'mat4.lookAt', method: 'lookAt', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.lookAt(out, E[i], T[i], U[i]); do_not_optimize(out); } },
    { op: 'mat4.lookAt', method: 'mat4.lookAt', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glMat4.lookAt(out, E[i], T[i], U[i]); do_not_optimize(out); } },
    { op: 'mat4.lookAt', method: 'Matrix4.lookAt', lib: 'three', calls: POOL, note: 'three sets the rotation part only',
      fn: () => { for (let i = 0; i < POOL; i++) tOut.lookAt(tE[i], tT[i], tU[i]); do_not_optimize(tOut); } },
    { op: 'mat4.lookAt', method: 'mat4.lookAt', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.lookAt(E[i], T[i], U[i], out); do_not_optimize(out); } },

    { op: 'mat4.fromEuler', method: 'fromEuler', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const a = ang[i]; rm.fromEuler(out, a[0], a[1], a[2], 'zyx'); } do_not_optimize(out); } },
    { op: 'mat4.fromEuler', method: 'quat.fromEuler + mat4.fromQuat', lib: 'gl-matrix', calls: POOL, note: 'degrees',
      fn: () => { for (let i = 0; i < POOL; i++) { const a = ang[i]; glQuat.fromEuler(q, a[0] * RAD2DEG, a[1] * RAD2DEG, a[2] * RAD2DEG,
      'zyx'); glMat4.fromQuat(out, q); } do_not_optimize(out); } },
    { op: 'mat4.fromEuler', method: 'Matrix4.makeRotationFromEuler', lib: 'three', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) tOut.makeRotationFromEuler(tEul[i]); do_not_optimize(tOut); } },
    { op: 'mat4.fromEuler', method: 'quat.fromEuler + mat4.fromQuat', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const a = ang[i]; wQuat.fromEuler(a[0], a[1], a[2], 'zyx', q); wMat4.fromQuat(q,
      out); } do_not_optimize(out); } },

    { op: 'mat4.fromRotationTranslationScale', method: 'fromRotationTranslationScale', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.fromRotationTranslationScale(out, Q[i], V[i], S[i]); do_not_optimize(out); } },
    { op: 'mat4.fromRotationTranslationScale', method: 'fromQuat', lib: 'raymath', calls: POOL, note: 'rotation only',
      fn: () => { for (let i = 0; i < POOL; i++) rm.fromQuat(out, Q[i]); do_not_optimize(out); } },
    { op: 'mat4.fromRotationTranslationScale', method: 'mat4.fromRotationTranslationScale', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glMat4.fromRotationTranslationScale(out, Q[i], V[i], S[i]); do_not_optimize(out); } },

    { op: 'mat4.perspective', method: 'perspective', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.perspective(out, fov[i], asp[i], near, far); do_not_optimize(out); } },
    { op: 'mat4.perspective', method: 'mat4.perspective', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glMat4.perspective(out, fov[i], asp[i], near, far); do_not_optimize(out); } },
    { op: 'mat4.perspective', method: 'Matrix4.makePerspective (from fov)', lib: 'three', calls: POOL,
      note: 'frustum bounds from the fov in the loop, as PerspectiveCamera does',
      fn: () => { for (let i = 0; i < POOL; i++) { const top = near * Math.tan(fov[i] / 2),
      right = top * asp[i]; tOut.makePerspective(-right, right, top, -top, near, far); } do_not_optimize(tOut); } },
    { op: 'mat4.perspective', method: 'mat4.perspective', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.perspective(fov[i], asp[i], near, far, out); do_not_optimize(out); } },
  ];
}

// ---- accuracy ----

/** Row·column products summed with Neumaier's compensation: each product of float32 values is exact. */
function exactProduct(a: ArrayLike<number>, b: ArrayLike<number>): { value: Float64Array; magnitude: Float64Array } {
  const value = new Float64Array(16), magnitude = new Float64Array(16);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0, comp = 0, mag = 0;
      for (let k = 0; k < 4; k++) {
        const p = a[k * 4 + r] * b[c * 4 + k];
        const t = s + p;
        comp += Math.abs(s) >= Math.abs(p) ? s - t + p : p - t + s;
        s = t;
        mag += Math.abs(p);
      }
      value[c * 4 + r] = s + comp;
      magnitude[c * 4 + r] = mag;
    }
  return { value, magnitude };
}

/** Worst element error of a product in float32 ulps of Σ_k |a_rk·b_kc| (the scale cancellation works at). */
export function multiplyError(got: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>): number {
  const { value, magnitude } = exactProduct(a, b);
  let worst = 0;
  for (let i = 0; i < 16; i++) {
    if (!Number.isFinite(got[i])) return NaN;
    const e = Math.abs(got[i] - value[i]) / ulpF32(magnitude[i]);
    if (e > worst) worst = e;
  }
  return worst;
}

/** Relative error of an inverse: max |X − A⁻¹| / max |A⁻¹| (A⁻¹ by the float64 oracle). */
export function inverseError(got: ArrayLike<number> | null, a: ArrayLike<number>): number {
  if (got === null) return NaN;
  const inv = oracle.invert(toRows(a));
  if (inv === null) return NaN;
  let worst = 0, scale = 0;
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      const g = got[c * 4 + r];
      if (!Number.isFinite(g)) return NaN;
      worst = Math.max(worst, Math.abs(g - inv[r][c]));
      scale = Math.max(scale, Math.abs(inv[r][c]));
    }
  return worst / scale;
}

/** Residual of a stored inverse: max |A·X − I| (in double; products of float32 values are exact). */
export function inverseResidual(x: ArrayLike<number> | null, a: ArrayLike<number>): number {
  if (x === null) return NaN;
  let worst = 0;
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r] * x[c * 4 + k];
      const e = Math.abs(s - (r === c ? 1 : 0));
      if (!(e <= worst)) worst = e;
    }
  return worst;
}

type Mul = (a: Float32Array, b: Float32Array) => ArrayLike<number>;
type Inv = (a: Float32Array) => ArrayLike<number> | null;
const m16 = new Float32Array(16);
const ta = /*@__PURE__*/ new THREE.Matrix4(), tb = /*@__PURE__*/ new THREE.Matrix4(), tc = /*@__PURE__*/ new THREE.Matrix4();

const mulMethods: [string, string, string, Mul, boolean][] = [
  ['raymath multiply', 'raymath', 'multiply', (a, b) => rm.multiply(m16, a, b), false],
  ['raymath multiplyAffine', 'raymath', 'multiplyAffine', (a, b) => rm.multiplyAffine(m16, a, b), true],
  ['gl-matrix multiply', 'gl-matrix', 'mat4.multiply', (a, b) => glMat4.multiply(m16, a, b) as Float32Array, false],
  ['three multiplyMatrices', 'three', 'Matrix4.multiplyMatrices',
    (a, b) => Float32Array.from(tc.multiplyMatrices(ta.fromArray(a), tb.fromArray(b)).elements as number[]), false],
  ['wgpu-matrix multiply', 'wgpu-matrix', 'mat4.multiply', (a, b) => wMat4.multiply(a, b, m16), false],
];

const invMethods: [string, string, string, Inv, boolean][] = [
  ['raymath invert', 'raymath', 'invert', (a) => rm.invert(m16, a), false],
  ['raymath invertAffine', 'raymath', 'invertAffine', (a) => rm.invertAffine(m16, a), true],
  ['gl-matrix invert', 'gl-matrix', 'mat4.invert', (a) => glMat4.invert(m16, a) as Float32Array | null, false],
  ['three invert', 'three', 'Matrix4.copy().invert', (a) => Float32Array.from(ta.fromArray(a).invert().elements as number[]), false],
  ['wgpu-matrix inverse', 'wgpu-matrix', 'mat4.inverse', (a) => wMat4.inverse(a, m16), false],
];

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 3);
  const rows: Accuracy[] = [];
  const n = opts.n;
  const mulSets: [string, boolean, [Float32Array, Float32Array][]][] = [
    ['random affine', true, Array.from({ length: n }, () => [rng.affine(), rng.affine()])],
    ['ill-conditioned affine (κ = 1e6)', true, Array.from({ length: n }, () => [affineWithCondition(rng, 1e6), affineWithCondition(rng, 1e6)])],
    ['projective (perspective · view)', false, Array.from({ length: n }, () => [projective(rng), rng.affine()])],
  ];
  for (const [regime, affine, inputs] of mulSets) {
    for (const [method, lib, , f, affineOnly] of mulMethods) {
      if (affineOnly && !affine) continue;
      const e = new Errors();
      for (const [a, b] of inputs) e.add(multiplyError(f(a, b), a, b));
      rows.push(e.summary(MULTIPLY, method, lib, regime, 'float32 ulps of Σ|a·b|'));
    }
  }
  const invSets: [string, boolean, Float32Array[]][] = [];
  for (const k of [1e1, 1e3, 1e5, 1e7]) invSets.push([`κ = 1e${Math.log10(k)}`, true, Array.from({ length: n }, () => affineWithCondition(rng, k))]);
  invSets.push(['projective (perspective · view)', false, Array.from({ length: n }, () => projective(rng))]);
  for (const [regime, affine, inputs] of invSets) {
    for (const [method, lib, , f, affineOnly] of invMethods) {
      if (affineOnly && !affine) continue;
      const e = new Errors(), res = new Errors();
      let nulls = 0;
      for (const a of inputs) {
        const r = f(a);
        if (r === null) { nulls++; continue; }
        e.add(inverseError(r, a));
        res.add(inverseResidual(r, a));
      }
      const row = e.summary(INVERSE, method, lib, regime, 'relative error max|X − A⁻¹| / max|A⁻¹|');
      const rrow = res.summary(RESIDUAL, method, lib, regime, 'residual max|A·X − I| (grows like κ·u: X is stored in float32)');
      if (nulls) row.nulls = rrow.nulls = nulls;
      rows.push(row, rrow);
    }
  }
  // exactly singular (a zero scale): the rule is null (or at least no NaN/Infinity in out)
  const singular = Array.from({ length: Math.max(10, n / 10) }, () => {
    const m = affineWithCondition(rng, 1);
    const axis = rng.int(3);
    for (let r = 0; r < 3; r++) m[axis * 4 + r] = 0;
    return m;
  });
  for (const [method, lib, , f] of invMethods) {
    const r = new Rate();
    let zero = 0;
    for (const a of singular) {
      const x = f(a);
      if (x === null) { r.add(true); continue; }
      let finite = true, big = 0;
      for (let i = 0; i < 16; i++) { if (!Number.isFinite(x[i])) finite = false; big = Math.max(big, Math.abs(x[i])); }
      if (!finite) r.nonFinite++;
      if (finite && big === 0) zero++;
      r.add(false);
    }
    rows.push(r.summary(SINGULAR, method, lib, 'singular (a zero column)', 'rate of "inverses" returned for a singular matrix (null is right)',
      `${r.nonFinite} with NaN/Infinity, ${zero} zero matrices`));
  }
  return rows;
}

export const mat4Family: Family = {
  name: 'mat4',
  speed,
  accuracy,
  chart: [
    ...mulMethods.map(([method, lib, m]) => ({ family: MULTIPLY, method, time: { op: 'mat4.multiply', lib: lib as any, method: m } })),
    ...invMethods.map(([method, lib, m]) => ({ family: INVERSE, method, time: { op: 'mat4.invert', lib: lib as any, method: m } })),
    ...invMethods.map(([method, lib, m]) => ({ family: RESIDUAL, method, time: { op: 'mat4.invert', lib: lib as any, method: m } })),
  ],
};
