import { describe, expect, it, vi } from 'vitest';
import { quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import * as quat from '../../src/core/quat.js';
import type { EulerOrder } from '../../src/core/quat.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpF32 } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/quat.js';

// 10^4–10^5 oracle comparisons per test: allow for a busy machine
vi.setConfig({ testTimeout: 30000 });

const N = 10000;
const ORDERS: EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];

/** Random float32 unit quaternions, then structured ones: identity, axis turns, ±, tiny components. */
function quats(seed: number, n = N): Float32Array[] {
  const rng = new Rng(seed);
  const out: Float32Array[] = [];
  for (let i = 0; i < n; i++) out.push(rng.quat());
  out.push(Float32Array.of(0, 0, 0, 1), Float32Array.of(0, 0, 0, -1));
  for (let k = 0; k < 3; k++) {
    for (const rad of [Math.PI / 2, Math.PI, -Math.PI / 3, 1e-3, 1e-7]) {
      const q = Float32Array.of(0, 0, 0, Math.cos(rad / 2));
      q[k] = Math.sin(rad / 2);
      out.push(q, q.map((c) => -c));
    }
  }
  out.push(Float32Array.of(1e-30, -1e-30, 1e-30, 1), Float32Array.of(1e-30, 1, 0, 1e-30), Float32Array.of(0.5, 0.5, 0.5, 0.5));
  return out;
}

/** Pairs: random, q vs −q, nearly identical, tiny components. */
function pairs(seed: number, n = N): [Float32Array, Float32Array][] {
  const rng = new Rng(seed);
  const qs = quats(seed + 1, n);
  const out: [Float32Array, Float32Array][] = [];
  for (let i = 0; i < qs.length; i++) {
    const a = qs[i];
    const kind = i % 4;
    if (kind === 0) out.push([a, rng.quat()]);
    else if (kind === 1) out.push([a, a.map((c) => -c)]);
    else if (kind === 2) {
      const axis = O.unit3(() => rng.normal());
      out.push([a, Float32Array.from(O.hamilton(a, O.axisAngle(axis, Math.pow(10, rng.range(-7, -2)))))]);
    } else out.push([a, rng.quat()]);
  }
  out.push([Float32Array.of(1e-30, 1e-30, 1e-30, 1), Float32Array.of(0, 0, 0, 1)]);
  return out;
}

describe('agreement with gl-matrix 3.4.4 quat: same expression, exact', () => {
  it('multiply, conjugate, invert, normalize, dot, length, squaredLength, exactEquals are bit-identical', () => {
    const ps = pairs(101);
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    let n = 0;
    const bad: string[] = [];
    const axisWorst = new Worst();
    const same = (what: string, x: ArrayLike<number> | number | boolean, y: ArrayLike<number> | number | boolean, input: unknown) => {
      let ok = true;
      if (typeof x === 'object' && typeof y === 'object') {
        for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) ok = false;
      } else ok = x === y;
      if (!ok && bad.length < 5) bad.push(`${what} differs at ${JSON.stringify(input, (_, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float32Array) : v))}`);
    };
    for (const [a, b] of ps) {
      same('multiply', quat.multiply(o1, a, b), glQuat.multiply(o2, a, b), [a, b]);
      same('conjugate', quat.conjugate(o1, a), glQuat.conjugate(o2, a), a);
      same('invert', quat.invert(o1, a), glQuat.invert(o2, a), a);
      const s = Float32Array.from(a, (c) => c * 3.7);
      same('normalize', quat.normalize(o1, s), glQuat.normalize(o2, s), s);
      same('dot', quat.dot(a, b), glQuat.dot(a, b), [a, b]);
      same('length', quat.length(s), glQuat.length(s), s);
      same('lengthSq', quat.lengthSq(s), glQuat.squaredLength(s), s);
      const axis = a[0] || a[1] || a[2] ? Float32Array.from(O.normalize4([a[0], a[1], a[2], 0]).slice(0, 3)) : Float32Array.of(1, 0, 0);
      const rad = 7 * b[3];
      // intended difference: ours normalizes the axis in double (a float32 "unit" axis is unit only to rounding)
      axisWorst.add(ulpErrorOfMagnitude(quat.fromAxisAngle(o1, axis, rad), glQuat.setAxisAngle(o2, axis, rad)), [axis, rad]);
      same('exactEquals', quat.exactEquals(a, b), glQuat.exactEquals(a, b), [a, b]);
      same('exactEquals (copy)', quat.exactEquals(a, a.slice()), glQuat.exactEquals(a, a.slice()), a);
      n++;
    }
    expect(bad.join("\n")).toBe("");
    axisWorst.expectAtMost(1, 'fromAxisAngle vs setAxisAngle on float32 unit axes');
    expect(n).toBeGreaterThan(N);
    // zero quaternion: both give zeros
    expect(Array.from(quat.invert(o1, [0, 0, 0, 0])).map(Math.abs)).toEqual(Array.from(glQuat.invert(o2, [0, 0, 0, 0])).map(Math.abs));
    expect(quat.normalize(o1, [0, 0, 0, 0])).toEqual(glQuat.normalize(o2, [0, 0, 0, 0]));
  });
  it('rotateVec3 is bit-identical to vec3.transformQuat', () => {
    const rng = new Rng(102);
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    let diff = 0, n = 0;
    for (const q of quats(103)) {
      const v = rng.vec3(-100, 100);
      quat.rotateVec3(o1, q, v);
      glVec3.transformQuat(o2, v, q);
      if (o1[0] !== o2[0] || o1[1] !== o2[1] || o1[2] !== o2[2]) diff++;
      n++;
    }
    expect(n).toBeGreaterThan(N);
    expect(diff).toBe(0);
  });
  it('equals gives the same verdict (|a·b| ≥ 1 − 1e-6, so q equals −q), also next to the threshold', () => {
    let same = 0, agreeTrue = 0;
    const rng = new Rng(104);
    let diff = 0, straddleTrue = 0;
    for (const [a, b] of pairs(105)) {
      if (quat.equals(a, b) !== glQuat.equals(a, b)) diff++;
      same++;
      if (glQuat.equals(a, b)) agreeTrue++;
    }
    for (let i = 0; i < 2000; i++) {
      const a = rng.quat();
      const axis = O.unit3(() => rng.normal());
      // 2·acos(1 − 1e-6) ≈ 2.83e-3 rad: straddle it
      const b = Float32Array.from(O.hamilton(a, O.axisAngle(axis, rng.range(2.7e-3, 2.95e-3))));
      if (quat.equals(a, b) !== glQuat.equals(a, b)) diff++;
      if (quat.equals(a, b)) straddleTrue++;
    }
    expect(diff).toBe(0);
    expect(straddleTrue).toBeGreaterThan(200);
    expect(straddleTrue).toBeLessThan(1800);
    expect(same).toBeGreaterThan(N);
    expect(agreeTrue).toBeGreaterThan(N / 4); // the −q and near pairs
  });
});

describe('agreement with gl-matrix 3.4.4 quat: different expression, within 2 ulps', () => {
  it('fromEuler (radians) matches gl-matrix fromEuler (degrees) for all six orders', () => {
    const rng = new Rng(106);
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    for (const order of ORDERS) {
      for (let i = 0; i < N; i++) {
        const x = rng.range(-7, 7), y = rng.range(-7, 7), z = rng.range(-7, 7);
        const k = 180 / Math.PI;
        quat.fromEuler(o1, x, y, z, order);
        glQuat.fromEuler(o2, x * k, y * k, z * k, order);
        worst.add(ulpErrorOfMagnitude(o1, o2), [order, x, y, z]);
      }
    }
    worst.expectAtMost(1, 'fromEuler vs gl-matrix');
    report({ module: 'quat', fn: 'fromEuler', inputs: '6 orders × 10^4 random', metric: 'float32 ulps of |result| vs gl-matrix (degrees in)',
      worst: worst.value, samples: worst.count, bound: 1 });
  });
  it('gl-matrix fromEuler takes degrees: its fromEuler(90, 0, 0) is our fromEuler(π/2, 0, 0)', () => {
    const ours = quat.fromEuler(new Float32Array(4), Math.PI / 2, 0, 0);
    const theirs = glQuat.fromEuler(glQuat.create(), 90, 0, 0);
    expect(ulpErrorOfMagnitude(ours, theirs)).toBeLessThanOrEqual(1);
    const radiansIntoGl = glQuat.fromEuler(glQuat.create(), Math.PI / 2, 0, 0) as Float32Array;
    expect(O.rotationAngle([0, 0, 0, 1], radiansIntoGl)).toBeCloseTo((Math.PI / 2) * (Math.PI / 180), 7);
  });
  it('fromMat3 agrees with gl-matrix up to sign (q ≡ −q) within 2 ulps on rotation matrices', () => {
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    const worstGlLen = new Worst();
    for (const q of quats(107)) {
      const m = Float32Array.from(O.matrixColumnMajor(q));
      quat.fromMat3(o1, m);
      glQuat.fromMat3(o2, m);
      const s = O.dot4(o1, o2) < 0 ? -1 : 1;
      worst.add(ulpErrorOfMagnitude(o1, Array.from(o2, (c) => s * c)), q);
      worstGlLen.add(Math.abs(O.norm4(o2) - 1) / ulpF32(1), q);
    }
    worst.expectAtMost(2, 'fromMat3 vs gl-matrix');
    report({ module: 'quat', fn: 'fromMat3', inputs: '10^4 random + structured', metric: 'float32 ulps of |result| vs gl-matrix (up to sign)',
      worst: worst.value, samples: worst.count, bound: 2,
      peer: { name: 'gl-matrix |q|−1 (ulps)', worst: worstGlLen.value, note: 'gl-matrix does not normalize' } });
  });
  it('slerp agrees with gl-matrix within 2 ulps where gl-matrix uses its acos branch (1 − cos > 1e-6)', () => {
    const rng = new Rng(108);
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    for (const [a, b] of pairs(109, 2 * N)) {
      if (1 - Math.abs(O.dot4(a, b)) <= 1e-5) continue;
      const t = rng.next();
      quat.slerp(o1, a, b, t);
      glQuat.slerp(o2, a, b, t);
      worst.add(ulpErrorOfMagnitude(o1, o2), [a, b, t]);
    }
    expect(worst.count).toBeGreaterThanOrEqual(N);
    worst.expectAtMost(2, 'slerp vs gl-matrix');
    report({ module: 'quat', fn: 'slerp', inputs: 'random pairs with 1 − |cos| > 1e-5', metric: 'float32 ulps of |result| vs gl-matrix', worst: worst.value,
      samples: worst.count, bound: 2 });
  });
  it('getAxisAngle agrees with gl-matrix within 2 ulps on unit-in-double input', () => {
    const rng = new Rng(110);
    const ax1 = new Float64Array(3), ax2 = new Float64Array(3);
    const worstAngle = new Worst(), worstAxis = new Worst();
    for (let i = 0; i < N + 100; i++) {
      const q = Float64Array.from(O.normalize4([rng.normal(), rng.normal(), rng.normal(), rng.normal()]));
      if (Math.abs(q[3]) >= 0.99) continue;
      const t1 = quat.getAxisAngle(ax1, q), t2 = glQuat.getAxisAngle(ax2, q);
      worstAngle.add(Math.abs(t1 - t2) / ulpF32(t2), q);
      worstAxis.add(ulpErrorOfMagnitude(ax1, ax2), q);
    }
    expect(worstAngle.count).toBeGreaterThanOrEqual(N);
    worstAngle.expectAtMost(2, 'getAxisAngle angle vs gl-matrix');
    worstAxis.expectAtMost(2, 'getAxisAngle axis vs gl-matrix');
    report({ module: 'quat', fn: 'getAxisAngle', inputs: '10^4 random unit-in-double q, |w| < 0.99', metric: 'float32 ulps of the angle vs gl-matrix',
      worst: worstAngle.value, samples: worstAngle.count, bound: 2 });
    // float32 storage: |q| = 1 ± 1e-7, and gl-matrix’s acos(w) assumes |q| = 1
    const ours = new Worst(), gl = new Worst();
    const a1 = new Float32Array(3), a2 = new Float32Array(3);
    for (const q of quats(118)) {
      const want = q[3] >= 0 ? O.rotationAngle([0, 0, 0, 1], q) : 2 * Math.PI - O.rotationAngle([0, 0, 0, 1], q);
      ours.add(Math.abs(quat.getAxisAngle(a1, q) - want), q);
      gl.add(Math.abs(glQuat.getAxisAngle(a2, q) - want), q);
    }
    ours.expectAtMost(1e-14, 'getAxisAngle vs oracle (float32 q)');
    expect(gl.value).toBeGreaterThan(1e-7);
    report({ module: 'quat', fn: 'getAxisAngle', inputs: '10^4 random float32 q + structured', metric: 'absolute angle error (rad) vs exact oracle',
      worst: ours.value, samples: ours.count, bound: 1e-14, peer: { name: 'gl-matrix getAxisAngle', worst: gl.value } });
  });
  it('angle agrees with gl-matrix getAngle within 2 ulps on unit-in-double input', () => {
    const rng = new Rng(111);
    const worst = new Worst();
    const unit = () => Float64Array.from(O.normalize4([rng.normal(), rng.normal(), rng.normal(), rng.normal()]));
    for (let i = 0; i < 1.6 * N; i++) {
      const a = unit(), b = unit();
      const g = glQuat.getAngle(a, b);
      if (!(g > 0.5 && g < Math.PI - 0.5)) continue;
      worst.add(Math.abs(quat.angle(a, b) - g) / ulpF32(g), [a, b]);
    }
    expect(worst.count).toBeGreaterThanOrEqual(N);
    worst.expectAtMost(2, 'angle vs gl-matrix getAngle');
    report({ module: 'quat', fn: 'angle', inputs: 'random unit-in-double pairs, angle in [0.5, π − 0.5]',
      metric: 'float32 ulps of the angle vs gl-matrix getAngle', worst: worst.value, samples: worst.count, bound: 2 });
    const ours = new Worst(), gl = new Worst();
    let glNaN = 0;
    for (const [a, b] of pairs(119)) {
      const want = O.rotationAngle(a, b);
      ours.add(Math.abs(quat.angle(a, b) - want), [a, b]);
      const g = glQuat.getAngle(a, b);
      if (Number.isNaN(g)) glNaN++;
      else gl.add(Math.abs(g - want), [a, b]);
    }
    ours.expectAtMost(1e-15, 'angle vs oracle (float32 pairs)');
    expect(gl.value).toBeGreaterThan(1e-4);
    expect(glNaN).toBeGreaterThan(0);
    report({ module: 'quat', fn: 'angle', inputs: '10^4 float32 pairs: random, q vs −q, 1e-7..1e-2 apart', metric: 'absolute error (rad) vs exact oracle',
      worst: ours.value, samples: ours.count, bound: 1e-15,
      peer: { name: 'gl-matrix getAngle', worst: gl.value, note: `worst of its finite results; ${glNaN} NaN` } });
  });
  it('rotationTo agrees with gl-matrix within 2 ulps away from antiparallel (a·b > −0.9)', () => {
    const rng = new Rng(112);
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    for (let i = 0; i < 1.1 * N; i++) {
      const a = rng.unitVec3(), b = i % 10 ? rng.unitVec3() : a.slice();
      if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] <= -0.9) continue;
      quat.rotationTo(o1, a, b);
      glQuat.rotationTo(o2, a, b);
      worst.add(ulpErrorOfMagnitude(o1, o2), [a, b]);
    }
    expect(worst.count).toBeGreaterThanOrEqual(N);
    worst.expectAtMost(2, 'rotationTo vs gl-matrix');
    report({ module: 'quat', fn: 'rotationTo', inputs: '10^4 random unit pairs, a·b > −0.9', metric: 'float32 ulps of |result| vs gl-matrix',
      worst: worst.value, samples: worst.count, bound: 2 });
  });
});

describe('where gl-matrix 3.4.4 quat is wrong: the oracle decides, and the difference stays documented', () => {
  it('getAngle(q, q) is NaN for about half of unit quaternions; angle(q, q) is exactly 0', () => {
    let nan = 0;
    const qs = quats(113);
    for (const q of qs) {
      if (Number.isNaN(glQuat.getAngle(q, q))) nan++;
      expect(quat.angle(q, q)).toBe(0);
    }
    expect(nan / qs.length).toBeGreaterThan(0.3);
    expect(nan / qs.length).toBeLessThan(0.7);
    report({ module: 'quat', fn: 'angle', inputs: 'angle(q, q), 10^4 random unit q', metric: 'NaN results', worst: 0, samples: qs.length, bound: 0,
      peer: { name: 'gl-matrix getAngle', worst: nan, note: 'acos(2d² − 1) without clamp' } });
  });
  it('getAngle loses tiny rotations (acos near 1); angle keeps them to 1e-8 relative', () => {
    const rng = new Rng(114);
    const worstOurs = new Worst(), worstGl = new Worst();
    let glNaN = 0;
    for (let i = 0; i < N; i++) {
      const a = rng.quat();
      const axis = O.unit3(() => rng.normal());
      const b = Float32Array.from(O.hamilton(a, O.axisAngle(axis, Math.pow(10, rng.range(-6, -3)))));
      const want = O.rotationAngle(a, b);
      worstOurs.add(Math.abs(quat.angle(a, b) - want) / want, [a, b]);
      const g = glQuat.getAngle(a, b);
      if (Number.isNaN(g)) glNaN++;
      else worstGl.add(Math.abs(g - want) / want, [a, b]);
    }
    worstOurs.expectAtMost(1e-8, 'angle, 1e-6..1e-3 rad');
    expect(worstGl.value).toBeGreaterThan(0.1);
    report({ module: 'quat', fn: 'angle', inputs: '10^4 pairs 1e-6..1e-3 rad apart', metric: 'relative error vs exact-product oracle', worst: worstOurs.value,
      samples: worstOurs.count, bound: 1e-8, peer: { name: 'gl-matrix getAngle', worst: worstGl.value, note: `worst of its finite results; ${glNaN} NaN` } });
  });
  it('getAxisAngle is NaN in gl-matrix when w rounds above 1 (norm drift); ours is finite and accurate', () => {
    const rng = new Rng(115);
    const ax1 = new Float32Array(3), ax2 = new Float32Array(3);
    let nan = 0;
    const worst = new Worst();
    for (let i = 0; i < N; i++) {
      const axis = O.unit3(() => rng.normal());
      const q = Float32Array.from(O.axisAngle(axis, Math.pow(10, rng.range(-6, -2))));
      q[3] = 1 + 2 ** -23 * (1 + rng.int(3)); // a chain of products drifted above unit length
      if (Number.isNaN(glQuat.getAxisAngle(ax2, q))) nan++;
      const got = quat.getAxisAngle(ax1, q);
      expectNoNaN(ax1, 'axis');
      const want = O.rotationAngle([0, 0, 0, 1], q);
      worst.add(Math.abs(got - want) / want, q);
    }
    expect(nan).toBe(N);
    worst.expectAtMost(1e-14, 'getAxisAngle with w > 1');
    report({ module: 'quat', fn: 'getAxisAngle', inputs: '10^4 small rotations with w rounded above 1', metric: 'relative angle error', worst: worst.value,
      samples: worst.count, bound: 1e-14, peer: { name: 'gl-matrix getAxisAngle', worst: nan, note: 'NaN count: acos(w > 1)' } });
  });
  it('gl-matrix slerp drifts off unit length when 1 − cos ≤ 1e-6 (plain lerp); ours stays unit', () => {
    const rng = new Rng(116);
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const ours = new Worst(), gl = new Worst(), angleErr = new Worst();
    for (let i = 0; i < N; i++) {
      const a = rng.quat();
      const axis = O.unit3(() => rng.normal());
      // 4D angle θ/2 with 1 − cos(θ/2) ≤ 1e-6: rotation angles up to 2.8e-3 rad
      const b = Float32Array.from(O.hamilton(a, O.axisAngle(axis, rng.range(1.5e-3, 2.8e-3))));
      const t = rng.range(0.3, 0.7);
      quat.slerp(o1, a, b, t);
      glQuat.slerp(o2, a, b, t);
      ours.add(Math.abs(O.norm4(o1) - 1) / ulpF32(1), [a, b, t]);
      gl.add(Math.abs(O.norm4(o2) - 1) / ulpF32(1), [a, b, t]);
      angleErr.add(O.rotationAngleFast(o1, O.slerpRef(a, b, t)), [a, b, t]);
    }
    ours.expectAtMost(2, 'slerp |q| − 1 in ulps');
    angleErr.expectAtMost(2.5e-7, 'slerp vs oracle');
    expect(gl.value).toBeGreaterThan(ours.value + 1);
    report({ module: 'quat', fn: 'slerp', inputs: '10^4 pairs 1.5e-3..2.8e-3 rad apart (gl-matrix lerp branch)', metric: '| |q| − 1 | in float32 ulps of 1',
      worst: ours.value, samples: ours.count, bound: 2, peer: { name: 'gl-matrix slerp', worst: gl.value, note: 'lerp without renormalizing' } });
  });
  it('fromMat3 of a slightly scaled matrix is unit (gl-matrix’s is not)', () => {
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst(), worstGl = new Worst();
    const rng = new Rng(117);
    for (let i = 0; i < N; i++) {
      const q = rng.quat();
      // a float32 matrix slightly off orthonormal (a leftover uniform scale of up to ±1e-6)
      const s = 1 + 2e-6 * (rng.next() - 0.5);
      const m = Float32Array.from(O.matrixColumnMajor(q), (c) => c * s);
      quat.fromMat3(o1, m);
      glQuat.fromMat3(o2, m);
      worst.add(O.rotationAngleFast(q, o1), q);
      worstGl.add(Math.abs(O.norm4(o2) - 1), q);
      expect(Math.abs(O.norm4(o1) - 1)).toBeLessThanOrEqual(2 * ulpF32(1));
    }
    worst.expectAtMost(2e-6, 'fromMat3 angle');
    expect(worstGl.value).toBeGreaterThan(2 * ulpF32(1));
    report({ module: 'quat', fn: 'fromMat3', inputs: '10^4 float32 rotations × (1 ± 1e-6)', metric: 'rotation angle error (rad)', worst: worst.value,
      samples: worst.count, bound: 2e-6, peer: { name: 'gl-matrix | |q| − 1 |', worst: worstGl.value } });
  });
});

describe('agreement with gl-matrix 3.4.4 quat: construction, nlerp, and structured angles', () => {
  it('create, identity, fromValues, set and copy are bit-identical to gl-matrix’s', () => {
    expect(Array.from(quat.create())).toEqual(Array.from(glQuat.create()));
    expect(Array.from(quat.identity(new Float32Array(4).fill(7)))).toEqual(Array.from(glQuat.identity(new Float32Array(4).fill(7))));
    let n = 0;
    for (const q of quats(120)) {
      expect(Array.from(quat.fromValues(q[0], q[1], q[2], q[3]))).toEqual(Array.from(glQuat.fromValues(q[0], q[1], q[2], q[3])));
      expect(Array.from(quat.set(new Float32Array(4), q[0], q[1], q[2], q[3]))).toEqual(Array.from(glQuat.set(new Float32Array(4), q[0], q[1], q[2], q[3])));
      expect(Array.from(quat.copy(new Float32Array(4), q))).toEqual(Array.from(glQuat.copy(new Float32Array(4), q)));
      n++;
    }
    expect(n).toBeGreaterThan(N);
  });

  it('nlerp is gl-matrix normalize(lerp(a, ±b)) within 2 ulps, on the shorter arc', () => {
    const rng = new Rng(121);
    const o1 = new Float32Array(4), l = new Float64Array(4), o2 = new Float64Array(4);
    const worst = new Worst();
    for (const [a, b] of pairs(122)) {
      const t = rng.range(-0.25, 1.25);
      quat.nlerp(o1, a, b, t);
      expectNoNaN(o1, 'nlerp');
      const bb = O.dot4(a, b) < 0 ? Float64Array.from(b, (c) => -c) : Float64Array.from(b);
      glQuat.normalize(o2 as unknown as glQuat, glQuat.lerp(l as unknown as glQuat, a, bb as unknown as glQuat, t));
      worst.add(ulpErrorOfMagnitude(o1, o2), [a, b, t]);
    }
    expect(worst.count).toBeGreaterThan(N);
    worst.expectAtMost(2, 'nlerp vs gl-matrix normalize(lerp)');
    report({ module: 'quat', fn: 'nlerp', inputs: '10^4 pairs: random, q vs −q, 1e-7..1e-2 apart, structured',
      metric: 'float32 ulps of |result| vs gl-matrix normalize(lerp) in double', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('fromEuler agrees on structured angles (gimbal lock included) in all six orders', () => {
    const angles = [0, -0, 1e-30, -1e-30, 1e-7, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, 2 * Math.PI, 100];
    const k = 180 / Math.PI;
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    for (const order of ORDERS) {
      for (const x of angles) for (const y of angles) for (const z of angles) {
        quat.fromEuler(o1, x, y, z, order);
        glQuat.fromEuler(o2, x * k, y * k, z * k, order);
        expectNoNaN(o1, 'fromEuler');
        worst.add(ulpErrorOfMagnitude(o1, o2), [order, x, y, z]);
      }
    }
    worst.expectAtMost(2, 'fromEuler vs gl-matrix (structured)');
    report({ module: 'quat', fn: 'fromEuler', inputs: `6 orders × ${angles.length}³ structured angles`,
      metric: 'float32 ulps of |result| vs gl-matrix (degrees in)', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('rotationTo agrees within 2 ulps on pairs of signed axes, diagonals and equal vectors (a·b > −0.9)', () => {
    const vs = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [Math.SQRT1_2, Math.SQRT1_2, 0], [0, -Math.SQRT1_2, Math.SQRT1_2],
      [1, 1e-30, 0]].map((v) => Float32Array.from(v));
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    const worst = new Worst();
    for (const a of vs) for (const b of vs) {
      if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] <= -0.9) continue;
      quat.rotationTo(o1, a, b);
      glQuat.rotationTo(o2, a, b);
      expectNoNaN(o1, 'rotationTo');
      worst.add(ulpErrorOfMagnitude(o1, o2), [a, b]);
    }
    expect(worst.count).toBeGreaterThan(50);
    worst.expectAtMost(2, 'rotationTo vs gl-matrix (structured)');
  });

  it('fromAxisAngle and rotateVec3 agree on the signed axes and structured vectors', () => {
    const axes = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]].map((v) => Float32Array.from(v));
    const o1 = new Float32Array(4), o2 = new Float32Array(4);
    for (const axis of axes) {
      for (const rad of [0, -0, 1e-30, 1e-7, Math.PI / 2, Math.PI, -Math.PI, 2 * Math.PI, 1e30]) {
        quat.fromAxisAngle(o1, axis, rad);
        glQuat.setAxisAngle(o2, axis, rad);
        expectNoNaN(o1, 'fromAxisAngle');
        expect(Array.from(o1)).toEqual(Array.from(o2));
      }
    }
    const vs = [[0, 0, 0], [1, 0, 0], [0, -1, 0], [0, 0, 1], [1e-30, 1e-30, 1e-30], [1e30, -2e30, 3e30], [1e-40, 0, 0],
      [3e38, 0, 0]].map((v) => Float32Array.from(v));
    const r1 = new Float32Array(3), r2 = new Float32Array(3);
    for (const q of quats(123, 100)) {
      for (const v of vs) {
        quat.rotateVec3(r1, q, v);
        glVec3.transformQuat(r2, v, q);
        expect(Array.from(r1)).toEqual(Array.from(r2));
      }
    }
  });
});
