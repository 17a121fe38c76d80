import { describe, expect, it, vi } from 'vitest';
import * as quat from '../../src/core/quat.js';
import { Quat } from '../../src/core/quat.js';
import * as mat4 from '../../src/core/mat4.js';
import type { EulerOrder } from '../../src/core/quat.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpF32 } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/quat.js';

// 10^4–10^5 oracle comparisons per test: allow for a busy machine
vi.setConfig({ testTimeout: 30000 });

const ORDERS: EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
const N = 10000;

/** A float32 quaternion rotated from `a` by `rad` about a random axis (composed in double). */
function rotatedFrom(rng: Rng, a: ArrayLike<number>, rad: number): Float32Array {
  const axis = O.unit3(() => rng.normal());
  return Float32Array.from(O.hamilton(a, O.axisAngle(axis, rad)));
}

describe('quat construction', () => {
  it('create and identity give [0, 0, 0, 1]; fromValues, set and copy store what they are given', () => {
    expect(Array.from(quat.create())).toEqual([0, 0, 0, 1]);
    expect(quat.create()).toBeInstanceOf(Float32Array);
    expect(quat.identity([5, 5, 5, 5])).toEqual([0, 0, 0, 1]);
    expect(Array.from(quat.fromValues(1, 2, 3, 4))).toEqual([1, 2, 3, 4]);
    expect(quat.set([0, 0, 0, 0], 1, 2, 3, 4)).toEqual([1, 2, 3, 4]);
    expect(quat.copy(new Float64Array(4), [1, 2, 3, 4])).toEqual(Float64Array.of(1, 2, 3, 4));
  });
});

describe('quat.multiply', () => {
  it('is the correctly rounded Hamilton product (0.5 ulp of the magnitude) on 10^4 random pairs', () => {
    const rng = new Rng(11);
    const worst = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const a = i % 2 ? rng.quat() : Float32Array.of(rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3));
      const b = rng.quat();
      quat.multiply(out, a, b);
      worst.add(ulpErrorOfMagnitude(out, O.hamiltonExact(a, b)), [a, b]);
    }
    worst.expectAtMost(0.5 + 1e-6, 'multiply');
    report({ module: 'quat', fn: 'multiply', inputs: '10^4 random pairs', metric: 'float32 ulps of |result|', worst: worst.value,
      samples: worst.count, bound: 0.5 });
  });
  it('composes rotations: b applied first, then a', () => {
    const qx = quat.fromAxisAngle(new Float64Array(4), [1, 0, 0], Math.PI / 2);
    const qz = quat.fromAxisAngle(new Float64Array(4), [0, 0, 1], Math.PI / 2);
    const q = quat.multiply(new Float64Array(4), qz, qx);
    const v = quat.rotateVec3(new Float64Array(3), q, [0, 1, 0]);
    // x turn: +y -> +z; then z turn leaves +z
    expect(Array.from(v).map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([0, 0, 1]);
  });
  it('allows out to alias either input', () => {
    const rng = new Rng(12);
    const a = rng.quat(), b = rng.quat();
    const want = quat.multiply(new Float32Array(4), a, b);
    expect(quat.multiply(a.slice(), a.slice(), b)).toEqual(want);
    const a2 = a.slice();
    expect(quat.multiply(a2, a2, b)).toEqual(want);
    const b2 = b.slice();
    expect(quat.multiply(b2, a, b2)).toEqual(want);
  });
});

describe('quat.conjugate, invert, normalize, dot, length', () => {
  it('invert(q)·q is the identity and invert matches conj(q)/|q|² to 1 ulp', () => {
    const rng = new Rng(13);
    const worst = new Worst();
    const worstId = new Worst();
    const inv = new Float64Array(4), p = new Float64Array(4);
    const out32 = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const s = rng.logMagnitude(-10, 10);
      const q = Float32Array.of(rng.normal() * s, rng.normal() * s, rng.normal() * s, rng.normal() * s);
      const n = O.dot4(q, q);
      quat.invert(out32, q);
      worst.add(ulpErrorOfMagnitude(out32, O.conj(q).map((c) => c / n)), q);
      quat.invert(inv, q);
      quat.multiply(p, inv, q);
      worstId.add(Math.max(Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]), Math.abs(p[3] - 1)), q);
    }
    worst.expectAtMost(1, 'invert');
    worstId.expectAtMost(1e-14, 'invert(q)·q − 1');
    report({ module: 'quat', fn: 'invert', inputs: '10^4 random, |q| in 1e-10..1e10', metric: 'float32 ulps of |result|', worst: worst.value,
      samples: worst.count, bound: 1 });
  });
  it('invert of the zero quaternion is the zero quaternion, not NaN', () => {
    const out = quat.invert(new Float32Array(4), [0, 0, 0, 0]);
    expectNoNaN(out, 'invert(0)');
    expect(Array.from(out).map(Math.abs)).toEqual([0, 0, 0, 0]);
  });
  it('conjugate negates the vector part', () => {
    expect(quat.conjugate([0, 0, 0, 0], [1, -2, 3, 4])).toEqual([-1, 2, -3, 4]);
  });
  it('normalize gives unit length to 1 ulp, including 1e-30 and 1e30 components; zero stays zero', () => {
    const rng = new Rng(14);
    const worst = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const s = i < 100 ? 1e-30 : i < 200 ? 1e30 : rng.logMagnitude(-20, 20);
      const q = Float32Array.of(rng.normal() * s, rng.normal() * s, rng.normal() * s, rng.normal() * s);
      quat.normalize(out, q);
      worst.add(ulpErrorOfMagnitude(out, O.normalize4(q)), q);
    }
    worst.expectAtMost(1, 'normalize');
    report({ module: 'quat', fn: 'normalize', inputs: '10^4 random, |q| in 1e-30..1e30', metric: 'float32 ulps of |result|', worst: worst.value,
      samples: worst.count, bound: 1 });
    const z = quat.normalize(new Float32Array(4), [0, 0, 0, 0]);
    expectNoNaN(z, 'normalize(0)');
    expect(Array.from(z)).toEqual([0, 0, 0, 0]);
  });
  it('dot, length and lengthSq are the 4D formulas', () => {
    expect(quat.dot([1, 2, 3, 4], [5, 6, 7, 8])).toBe(70);
    expect(quat.lengthSq([1, 2, 3, 4])).toBe(30);
    expect(quat.length([2, 4, 4, 1])).toBe(Math.sqrt(37));
  });
});

describe('quat.fromAxisAngle and getAxisAngle', () => {
  it('fromAxisAngle is (sin(θ/2)·axis/|axis|, cos(θ/2)) to 0.5 ulp', () => {
    const rng = new Rng(15);
    const worst = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const axis = rng.unitVec3();
      const rad = rng.range(-10, 10);
      quat.fromAxisAngle(out, axis, rad);
      // the float32 axis is unit only to rounding: the reference divides by its double length
      const l = Math.hypot(axis[0], axis[1], axis[2]);
      worst.add(ulpErrorOfMagnitude(out, O.axisAngle([axis[0] / l, axis[1] / l, axis[2] / l], rad)), [axis, rad]);
    }
    worst.expectAtMost(0.5 + 1e-6, 'fromAxisAngle');
  });
  it('getAxisAngle recovers angle and axis at every angle, including 1e-7 rad and w rounding above 1', () => {
    const rng = new Rng(16);
    const worstAngle = new Worst();
    const worstAxis = new Worst();
    const axis = new Float64Array(3);
    for (let i = 0; i < N; i++) {
      const q = i % 3 === 0 ? rotatedFrom(rng, [0, 0, 0, 1], Math.pow(10, rng.range(-7, 0))) : rng.quat();
      if (i % 7 === 0) q[3] = Math.fround(q[3] * (1 + 2 ** -22)); // norm drift: w may exceed 1
      const got = quat.getAxisAngle(axis, q);
      expectNoNaN(axis, 'axis');
      const a = O.rotationAngle([0, 0, 0, 1], q);
      const want = q[3] >= 0 ? a : 2 * Math.PI - a;
      worstAngle.add(Math.abs(got - want) / Math.max(want, 1e-300), q);
      const l = Math.hypot(q[0], q[1], q[2]);
      worstAxis.add(Math.max(Math.abs(axis[0] - q[0] / l), Math.abs(axis[1] - q[1] / l), Math.abs(axis[2] - q[2] / l)), q);
    }
    worstAngle.expectAtMost(1e-14, 'getAxisAngle angle (relative)');
    worstAxis.expectAtMost(1e-15, 'getAxisAngle axis');
    report({ module: 'quat', fn: 'getAxisAngle', inputs: '10^4 random + 1e-7..1 rad + w > 1', metric: 'relative angle error', worst: worstAngle.value,
      samples: worstAngle.count, bound: 1e-14 });
  });
  it('getAxisAngle of the identity is angle 0 about (1, 0, 0); of [tiny, 1.0000001] it is finite', () => {
    const axis = [0, 0, 0];
    expect(quat.getAxisAngle(axis, [0, 0, 0, 1])).toBe(0);
    expect(axis).toEqual([1, 0, 0]);
    const t = quat.getAxisAngle(axis, Float32Array.of(1e-8, 0, 0, 1 + 2 ** -23));
    expect(Math.abs(t / (2 * Math.atan2(Math.fround(1e-8), 1 + 2 ** -23)) - 1)).toBeLessThan(1e-15);
    expect(axis).toEqual([1, 0, 0]);
  });
});

describe('quat.fromEuler and toEuler', () => {
  it('fromEuler is the product of the axis quaternions in the named order, to 1 ulp', () => {
    const rng = new Rng(17);
    for (const order of ORDERS) {
      const worst = new Worst();
      const out = new Float32Array(4);
      for (let i = 0; i < N / 2; i++) {
        const x = rng.range(-4, 4), y = rng.range(-4, 4), z = rng.range(-4, 4);
        quat.fromEuler(out, x, y, z, order);
        worst.add(ulpErrorOfMagnitude(out, O.euler(x, y, z, order)), [x, y, z]);
      }
      worst.expectAtMost(1, `fromEuler ${order}`);
    }
  });
  it("default order is 'zyx': x applied first", () => {
    const q = quat.fromEuler(new Float64Array(4), Math.PI / 2, 0, Math.PI / 2);
    const v = quat.rotateVec3(new Float64Array(3), q, [0, 1, 0]); // x: +y -> +z, z leaves +z
    expect(Math.abs(v[2] - 1)).toBeLessThan(1e-15);
    expect(() => quat.fromEuler([0, 0, 0, 0], 0, 0, 0, 'abc' as EulerOrder)).toThrow(RangeError);
  });
  it('toEuler round-trips through fromEuler, including near and at ±90° of the middle angle', () => {
    const rng = new Rng(18);
    const e = new Float64Array(3), back = new Float64Array(4);
    for (const order of ORDERS) {
      const mid = order[1] === 'x' ? 0 : order[1] === 'y' ? 1 : 2;
      const worst = new Worst();
      for (let i = 0; i < 4000; i++) {
        const ang = [rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI)];
        if (i % 2) {
          const delta = i % 8 === 1 ? 0 : Math.pow(10, rng.range(-10, -1));
          ang[mid] = (rng.next() < 0.5 ? -1 : 1) * (Math.PI / 2 - delta);
        }
        const q = Float32Array.from(O.euler(ang[0], ang[1], ang[2], order));
        quat.toEuler(e, q, order);
        expectNoNaN(e, 'toEuler');
        expect(Math.abs(e[mid])).toBeLessThanOrEqual(Math.PI / 2);
        quat.fromEuler(back, e[0], e[1], e[2], order);
        worst.add(O.rotationAngleFast(q, back), [order, ang]);
      }
      worst.expectAtMost(1e-7, `toEuler round trip ${order}`);
      report({ module: 'quat', fn: 'toEuler', inputs: `order ${order}: 4000 random, half within 1e-10..0.1 of ±90°`,
        metric: 'rotation angle of the round trip (rad)', worst: worst.value, samples: worst.count, bound: 1e-7 });
    }
  });
});

describe('quat.fromMat3', () => {
  it('recovers the rotation of a float32 matrix to 3e-7 rad, w ≥ 0 and unit, including half turns', () => {
    const rng = new Rng(19);
    const worst = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      let q: ArrayLike<number>;
      if (i % 4 === 0) {
        const axis = O.unit3(() => rng.normal());
        q = O.axisAngle(axis, Math.PI - (i % 8 === 0 ? 0 : Math.pow(10, rng.range(-8, -1))));
      } else q = rng.quat();
      const m = Float32Array.from(O.matrixColumnMajor(q));
      quat.fromMat3(out, m);
      expectNoNaN(out, 'fromMat3');
      expect(out[3]).toBeGreaterThanOrEqual(0);
      expect(Math.abs(O.norm4(out) - 1)).toBeLessThanOrEqual(2 * ulpF32(1));
      worst.add(O.rotationAngleFast(q, out), q);
    }
    worst.expectAtMost(3e-7, 'fromMat3');
    report({ module: 'quat', fn: 'fromMat3', inputs: '10^4 random + near/at 180°, float32 matrix', metric: 'rotation angle error (rad)', worst: worst.value,
      samples: worst.count, bound: 3e-7 });
  });
  it('handles the three axis half turns and the identity exactly', () => {
    const out = [0, 0, 0, 0];
    expect(quat.fromMat3(out, [1, 0, 0, 0, 1, 0, 0, 0, 1])).toEqual([0, 0, 0, 1]);
    expect(quat.fromMat3(out, [1, 0, 0, 0, -1, 0, 0, 0, -1])).toEqual([1, 0, 0, 0]);
    expect(quat.fromMat3(out, [-1, 0, 0, 0, 1, 0, 0, 0, -1])).toEqual([0, 1, 0, 0]);
    expect(quat.fromMat3(out, [-1, 0, 0, 0, -1, 0, 0, 0, 1])).toEqual([0, 0, 1, 0]);
  });
  it('never returns NaN for degenerate matrices (zero, −I, huge)', () => {
    for (const m of [[0, 0, 0, 0, 0, 0, 0, 0, 0], [-1, 0, 0, 0, -1, 0, 0, 0, -1], [1e30, 2, 3, 4, -1e30, 6, 7, 8, 9]]) {
      const q = quat.fromMat3(new Float32Array(4), m);
      expectNoNaN(q, `fromMat3(${m})`);
      expect(Math.abs(O.norm4(q) - 1)).toBeLessThan(1e-6);
    }
  });
});

describe('quat.rotateVec3', () => {
  it('equals the sandwich q·v·q⁻¹ (float32 unit q) to 3 ulps of |v|', () => {
    const rng = new Rng(20);
    const worst = new Worst();
    const out = new Float32Array(3);
    for (let i = 0; i < N; i++) {
      const q = rng.quat();
      const v = rng.vec3(-10, 10);
      quat.rotateVec3(out, q, v);
      worst.add(ulpErrorOfMagnitude(out, O.rotateSandwich(O.normalize4(q), v)), [q, v]);
    }
    worst.expectAtMost(3, 'rotateVec3');
    report({ module: 'quat', fn: 'rotateVec3', inputs: '10^4 random float32 unit q', metric: 'float32 ulps of |result|', worst: worst.value,
      samples: worst.count, bound: 3, note: 'float32 q is unit to ~1e-7; the cheap form scales Rv − v by |q|²' });
  });
  it('is within 1 ulp of the sandwich when q is unit in double', () => {
    const rng = new Rng(21);
    const worst = new Worst();
    const out = new Float32Array(3);
    for (let i = 0; i < N; i++) {
      const q = O.normalize4([rng.normal(), rng.normal(), rng.normal(), rng.normal()]);
      const v = rng.vec3(-10, 10);
      quat.rotateVec3(out, q, v);
      worst.add(ulpErrorOfMagnitude(out, O.rotateSandwich(q, v)), [q, v]);
    }
    worst.expectAtMost(1, 'rotateVec3 (double unit q)');
  });
  it('turns x into −z for a quarter turn about y and allows out to alias v', () => {
    const q = quat.fromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI / 2);
    const v = [1, 0, 0];
    quat.rotateVec3(v, q, v);
    expect(v.map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([0, 0, -1]);
  });
});

describe('quat.slerp and nlerp', () => {
  it('slerp matches the textbook formula (double) to 3e-7 rad and stays unit, random pairs at all angles', () => {
    const rng = new Rng(22);
    const worst = new Worst();
    const worstLen = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const a = rng.quat();
      const b = i % 2 ? rng.quat() : rotatedFrom(rng, a, Math.pow(10, rng.range(-7, 0.5)));
      const t = rng.next();
      quat.slerp(out, a, b, t);
      expectNoNaN(out, 'slerp');
      worst.add(O.rotationAngleFast(out, O.slerpRef(a, b, t)), [a, b, t]);
      worstLen.add(Math.abs(O.norm4(out) - 1) / ulpF32(1), [a, b, t]);
    }
    worst.expectAtMost(3e-7, 'slerp angle');
    worstLen.expectAtMost(3, 'slerp |q| − 1 (ulps)');
  });
  it('slerp returns the end points, takes the shorter arc, and slerp(q, −q) is q', () => {
    const rng = new Rng(23);
    const out = new Float32Array(4);
    for (let i = 0; i < 1000; i++) {
      const a = rng.quat(), b = rng.quat();
      const sb = O.dot4(a, b) < 0 ? -1 : 1;
      quat.slerp(out, a, b, 0);
      expect(ulpErrorOfMagnitude(out, a)).toBeLessThanOrEqual(1);
      quat.slerp(out, a, b, 1);
      expect(ulpErrorOfMagnitude(out, Array.from(b, (c) => sb * c))).toBeLessThanOrEqual(2);
      expect(O.dot4(quat.slerp(out, a, b, 0.5), a)).toBeGreaterThan(0);
      const neg = a.map((c) => -c);
      quat.slerp(out, a, neg, rng.next());
      expect(Array.from(out)).toEqual(Array.from(a));
    }
  });
  it('slerp and nlerp of non-unit or zero quaternions are finite, never NaN', () => {
    const out = new Float32Array(4);
    const cases: number[][][] = [[[0, 0, 0, 1], [0, 0, 0, -3]], [[0, 0, 0, 0], [0, 0, 0, 0]], [[0, 0, 0, 0], [1, 0, 0, 0]], [[5, 0, 0, 0], [0, 5, 0, 0]],
      [[1e-30, 0, 0, 0], [0, 0, 0, 1e-30]]];
    for (const [a, b] of cases) {
      for (const t of [0, 0.25, 0.5, 1]) {
        expectNoNaN(quat.slerp(out, a, b, t), `slerp(${a}, ${b}, ${t})`);
        expectNoNaN(quat.nlerp(out, a, b, t), `nlerp(${a}, ${b}, ${t})`);
      }
    }
  });
  it("slerp halfway between identity and a 90° turn is the 45° turn (chapter's example made unit)", () => {
    const b = quat.fromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI / 2);
    const h = quat.slerp(new Float64Array(4), [0, 0, 0, 1], b, 0.5);
    expect(O.rotationAngleFast(h, O.axisAngle([0, 1, 0], Math.PI / 4))).toBeLessThan(1e-15);
  });
  it('nlerp is normalize(lerp) on the shorter arc to 1 ulp, unit, never NaN', () => {
    const rng = new Rng(24);
    const worst = new Worst();
    const out = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const a = rng.quat(), b = i % 100 ? rng.quat() : a.map((c) => -c);
      const t = rng.next();
      quat.nlerp(out, a, b, t);
      expectNoNaN(out, 'nlerp');
      worst.add(ulpErrorOfMagnitude(out, O.nlerpRef(a, b, t)), [a, b, t]);
    }
    worst.expectAtMost(1.5, 'nlerp');
  });
});

describe('quat.angle', () => {
  it('is the rotation angle of a⁻¹b in [0, π], to 1e-15 rad and 1e-8 relative, from 1e-7 rad to π', () => {
    const rng = new Rng(25);
    const worst = new Worst();
    const worstAbs = new Worst();
    for (let i = 0; i < N; i++) {
      const a = rng.quat();
      const b = i % 2 ? rng.quat() : rotatedFrom(rng, a, Math.pow(10, rng.range(-7, 0.5)));
      const got = quat.angle(a, b);
      const want = O.rotationAngle(a, b);
      expect(got).toBeGreaterThanOrEqual(0);
      expect(got).toBeLessThanOrEqual(Math.PI);
      worst.add(Math.abs(got - want) / want, [a, b]);
      worstAbs.add(Math.abs(got - want), [a, b]);
    }
    worst.expectAtMost(1e-8, 'angle (relative)');
    worstAbs.expectAtMost(1e-15, 'angle (absolute)');
    report({ module: 'quat', fn: 'angle', inputs: '10^4 random + 1e-7..3 rad', metric: 'relative error', worst: worst.value,
      samples: worst.count, bound: 1e-8 });
    report({ module: 'quat', fn: 'angle', inputs: '10^4 random + 1e-7..3 rad', metric: 'absolute error (rad)', worst: worstAbs.value,
      samples: worstAbs.count, bound: 1e-15 });
  });
  it('gives 0 for q vs q and q vs −q, and 0 (not NaN) for a zero quaternion', () => {
    const rng = new Rng(26);
    for (let i = 0; i < 1000; i++) {
      const q = rng.quat();
      expect(quat.angle(q, q)).toBe(0);
      expect(quat.angle(q, q.map((c) => -c))).toBe(0);
    }
    expect(quat.angle([0, 0, 0, 0], [0, 0, 0, 1])).toBe(0);
  });
});

describe('quat.equals and exactEquals', () => {
  it('equals treats q and −q as one rotation and rejects a 0.01 rad difference; exactEquals does not', () => {
    const rng = new Rng(27);
    for (let i = 0; i < 1000; i++) {
      const q = rng.quat();
      const n = q.map((c) => -c);
      expect(quat.equals(q, n)).toBe(true);
      expect(quat.exactEquals(q, n)).toBe(false);
      expect(quat.exactEquals(q, q.slice())).toBe(true);
      expect(quat.equals(q, rotatedFrom(rng, q, 0.01))).toBe(false);
      expect(quat.equals(q, rotatedFrom(rng, q, 1e-4))).toBe(true);
    }
  });
});

describe('quat.rotationTo', () => {
  it('maps a onto b (to 3e-7 rad), including nearly and exactly antiparallel pairs', () => {
    const rng = new Rng(28);
    const worst = new Worst();
    const q = new Float32Array(4);
    for (let i = 0; i < N; i++) {
      const a = rng.unitVec3();
      let b: Float32Array;
      if (i % 3 === 0) {
        const eps = i % 6 === 0 ? 0 : Math.pow(10, rng.range(-9, -1));
        const axis = O.unit3(() => rng.normal());
        b = Float32Array.from(O.rotateSandwich(O.axisAngle(axis, Math.PI - eps), a));
        if (eps === 0) b = a.map((c) => -c);
      } else b = rng.unitVec3();
      quat.rotationTo(q, a, b);
      expectNoNaN(q, 'rotationTo');
      expect(Math.abs(O.norm4(q) - 1)).toBeLessThanOrEqual(2 * ulpF32(1));
      const m = O.rotateSandwich(O.normalize4(q), a);
      const c = [m[1] * b[2] - m[2] * b[1], m[2] * b[0] - m[0] * b[2], m[0] * b[1] - m[1] * b[0]];
      const err = Math.atan2(Math.hypot(c[0], c[1], c[2]), m[0] * b[0] + m[1] * b[1] + m[2] * b[2]);
      worst.add(err, [a, b]);
    }
    worst.expectAtMost(3e-7, 'rotationTo');
    report({ module: 'quat', fn: 'rotationTo', inputs: '10^4 random + antiparallel within 0..1e-1', metric: 'angle between q·a and b (rad)', worst: worst.value,
      samples: worst.count, bound: 3e-7 });
  });
  it('gives the identity for a zero vector or equal vectors', () => {
    expect(quat.rotationTo([9, 9, 9, 9], [0, 0, 0], [1, 0, 0])).toEqual([0, 0, 0, 1]);
    expect(quat.rotationTo([9, 9, 9, 9], [0, 2, 0], [0, 1, 0])).toEqual([0, 0, 0, 1]);
  });
});

describe('class Quat', () => {
  it('new Quat() is the identity; species keeps slice/map/subarray plain Float32Arrays', () => {
    const q = new Quat();
    expect(Array.from(q)).toEqual([0, 0, 0, 1]);
    expect(q).toBeInstanceOf(Float32Array);
    expect(q.length).toBe(4);
    const s = q.slice(1);
    expect(s).not.toBeInstanceOf(Quat);
    expect(s).toBeInstanceOf(Float32Array);
    expect(q.map((c) => c * 2)).not.toBeInstanceOf(Quat);
    expect(q.subarray(0, 2).length).toBe(2);
  });
  it('Quat.from validates length and entries and names itself in the message', () => {
    expect(Array.from(Quat.from([1, 2, 3, 4]))).toEqual([1, 2, 3, 4]);
    expect(Quat.from(new Set([1, 2, 3, 4]))).toBeInstanceOf(Quat);
    expect(() => Quat.from([1, 2, 3])).toThrow(RangeError);
    expect(() => Quat.from([1, 2, 3])).toThrow('Quat.from: source must have 4 elements, got 3');
    expect(() => Quat.from([1, 2, 3, 4, 5])).toThrow(RangeError);
    expect(() => Quat.from([1, 2, '3', 4] as unknown as number[])).toThrow(TypeError);
    expect(() => Quat.from([1, 2, NaN, 4])).toThrow(TypeError);
    expect(() => Quat.from([1, 2, Infinity, 4])).toThrow(TypeError);
    expect(() => Quat.from(null as unknown as number[])).toThrow(TypeError);
  });
  it('Quat.view aliases the buffer at byteOffset', () => {
    const buf = new ArrayBuffer(32);
    const f = new Float32Array(buf);
    const q = Quat.view(buf, 16);
    expect(q).toBeInstanceOf(Quat);
    q.w = 1;
    q.x = 0.5;
    expect(f[7]).toBe(1);
    expect(f[4]).toBe(0.5);
    f[5] = 0.25;
    expect(q.y).toBe(0.25);
    expect(q.z).toBe(0);
    expect(Quat.view(buf).length).toBe(4);
  });
  const pair = () => {
    const rng = new Rng(29);
    return [rng.quat(), rng.quat()] as const;
  };
  const f4 = () => new Float32Array(4);
  it('multiply, premultiply and normalize forward to the free functions and chain', () => {
    const [a, b] = pair();
    expect(Quat.from(a).multiply(b).normalize()).toEqual(Quat.from(quat.normalize(f4(), quat.multiply(f4(), a, b))));
    expect(Quat.from(a).premultiply(b)).toEqual(Quat.from(quat.multiply(f4(), b, a)));
  });
  it('slerp and nlerp forward to the free functions', () => {
    const [a, b] = pair();
    expect(Quat.from(a).slerp(b, 0.3)).toEqual(Quat.from(quat.slerp(f4(), a, b, 0.3)));
    expect(Quat.from(a).nlerp(b, 0.3)).toEqual(Quat.from(quat.nlerp(f4(), a, b, 0.3)));
  });
  it('conjugate and invert forward to the free functions', () => {
    const [a] = pair();
    expect(Quat.from(a).conjugate().invert()).toEqual(Quat.from(quat.invert(f4(), quat.conjugate(f4(), a))));
  });
  it('fromEuler, fromAxisAngle, fromMat3 and rotationTo set this from their inputs', () => {
    expect(new Quat().fromEuler(0.1, 0.2, 0.3, 'xyz')).toEqual(Quat.from(quat.fromEuler(f4(), 0.1, 0.2, 0.3, 'xyz')));
    expect(new Quat().fromAxisAngle([0, 0, 1], 1)).toEqual(Quat.from(quat.fromAxisAngle(f4(), [0, 0, 1], 1)));
    expect(new Quat().fromMat3([1, 0, 0, 0, -1, 0, 0, 0, -1]).x).toBe(1);
    expect(new Quat().rotationTo([1, 0, 0], [0, 1, 0]).z).toBeCloseTo(Math.SQRT1_2, 7);
  });
  it('clone is a Quat with the same components; equals treats q and −q alike', () => {
    const [a] = pair();
    const c = Quat.from(a).clone();
    expect(c).toBeInstanceOf(Quat);
    expect(c.exactEquals(a)).toBe(true);
    expect(c.equals(a.map((v) => -v))).toBe(true);
  });
  it('angle, dot, len and lengthSq return the free functions\' values', () => {
    const [a, b] = pair();
    const c = Quat.from(a);
    expect(c.angle(b)).toBe(quat.angle(a, b));
    expect(c.dot(b)).toBe(quat.dot(a, b));
    expect(c.len()).toBe(quat.length(a));
    expect(c.lengthSq()).toBe(quat.lengthSq(a));
  });
  it('identity().copy(b), rotateVec3, toEuler and getAxisAngle forward to the free functions', () => {
    const [, b] = pair();
    const c = new Quat().identity().copy(b);
    expect(c).toEqual(Quat.from(b));
    expect(c.rotateVec3([1, 2, 3], [0, 0, 0])).toEqual(quat.rotateVec3([0, 0, 0], b, [1, 2, 3]));
    expect(c.toEuler('zyx', [0, 0, 0])).toEqual(quat.toEuler([0, 0, 0], b));
    expect(c.getAxisAngle([0, 0, 0])).toBe(quat.getAxisAngle([0, 0, 0], b));
  });
});

describe('slerp endpoints and fromAxisAngle axes', () => {
  it('slerp at t = 0 returns a bit for bit', () => {
    const rng = new Rng(901);
    for (let i = 0; i < 2000; i++) {
      const a = rng.quat(), b = rng.quat();
      expect(Array.from(quat.slerp(new Float64Array(4), a, b, 0))).toEqual(Array.from(a));
    }
  });
  it('slerp at t = 1 returns b bit for bit, or −b on the shorter arc', () => {
    const rng = new Rng(902);
    for (let i = 0; i < 2000; i++) {
      const a = rng.quat(), b = rng.quat();
      const want = quat.dot(a, b) < 0 ? Array.from(b, (v) => -v) : Array.from(b);
      expect(Array.from(quat.slerp(new Float64Array(4), a, b, 1))).toEqual(want);
    }
  });
  it('fromAxisAngle normalizes the axis: axis [0, 0, 2] at 90° is a unit quaternion', () => {
    const q = quat.fromAxisAngle(new Float64Array(4), [0, 0, 2], Math.PI / 2);
    expect(quat.length(q)).toBeCloseTo(1, 15);
    const v = quat.rotateVec3(new Float64Array(3), q, [1, 0, 0]);
    expect(v[0]).toBeCloseTo(0, 15);
    expect(v[1]).toBeCloseTo(1, 15);
  });
  it('fromAxisAngle gives the same rotation as mat4.fromAxisAngle for any axis length', () => {
    const rng = new Rng(903);
    for (let i = 0; i < 500; i++) {
      const axis = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)].map((x) => x * 10 ** rng.range(-20, 20));
      const t = rng.range(-Math.PI, Math.PI);
      const m = mat4.fromQuat(new Float64Array(16), quat.fromAxisAngle(new Float64Array(4), axis, t));
      expect(mat4.equals(m, mat4.fromAxisAngle(new Float64Array(16), axis, t), 1e-12)).toBe(true);
    }
  });
  it('fromAxisAngle of a zero axis is the identity', () => {
    expect(Array.from(quat.fromAxisAngle(new Float64Array(4), [0, 0, 0], 1))).toEqual([0, 0, 0, 1]);
  });
});

describe('nlerp normalizes as normalize does, bit for bit', () => {
  // nlerp inlines normalize's body: the blend it normalizes, written here in double, must come out
  // as normalize gives it (into Float64Array and Float32Array alike), so the two copies cannot drift
  const rng = new Rng(4401);
  const rand = () => Float64Array.of(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  it('on random pairs and parameters, and at t = 0 (the blend is a itself)', () => {
    for (let i = 0; i < 5000; i++) {
      const a = rand(), b = i % 7 === 0 ? new Float64Array(4) : rand(), t = i % 5 === 0 ? 0 : rng.range(-0.5, 1.5);
      const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
      const blend = Float64Array.from(a, (x, k) => x + t * (s * b[k] - x));
      for (const make of [() => new Float64Array(4), () => new Float32Array(4)]) {
        const got = quat.nlerp(make(), a, b, t), want = quat.normalize(make(), blend);
        for (let k = 0; k < 4; k++) if (!Object.is(got[k], want[k])) expect.fail(`pair ${i}[${k}]: nlerp ${got[k]}, normalize ${want[k]}`);
      }
    }
    expect(Array.from(quat.nlerp(new Float64Array(4), [0, 0, 0, 0], [0, 0, 0, 0], 0.5))).toEqual([0, 0, 0, 0]);
  });
});

describe('slerp and nlerp choose the same arc', () => {
  // both flip b when a·b < 0 (each has its own copy of the test): at t = 1 slerp returns b or −b
  // exactly and nlerp the same sign, also where a·b is a few ulps either side of 0
  it('on random pairs and on pairs with a·b within ulps of 0 (both signs)', () => {
    const rng = new Rng(4402);
    for (let i = 0; i < 5000; i++) {
      const a = quat.normalize(new Float64Array(4), [rng.normal(), rng.normal(), rng.normal(), rng.normal()]);
      const b = quat.normalize(new Float64Array(4), [rng.normal(), rng.normal(), rng.normal(), rng.normal()]);
      if (i % 2 === 0) {
        // make b nearly orthogonal to a, then nudge it by ±k ulps along a
        const d = quat.dot(a, b);
        for (let k = 0; k < 4; k++) b[k] -= d * a[k];
        const nudge = (i % 3) - 1;
        for (let k = 0; k < 4; k++) b[k] += nudge * 1e-17 * a[k];
      }
      const s = quat.slerp(new Float64Array(4), a, b, 1), n = quat.nlerp(new Float64Array(4), a, b, 1);
      const flipped = s[0] === -b[0] && s[1] === -b[1] && s[2] === -b[2] && s[3] === -b[3];
      expect(flipped || (s[0] === b[0] && s[1] === b[1] && s[2] === b[2] && s[3] === b[3])).toBe(true);
      if ((quat.dot(n, b) < 0) !== flipped) expect.fail(`pair ${i}: a·b = ${quat.dot(a, b)}, slerp ${flipped ? '−b' : 'b'}, nlerp the other`);
    }
  });
});
