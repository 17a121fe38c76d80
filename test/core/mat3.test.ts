import { describe, expect, it } from 'vitest';
import * as mat3 from '../../src/core/mat3.js';
import { Mat3 } from '../../src/core/mat3.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpErrorPerComponent } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/mat.js';

const N = 10000;

function randomMat3(rng: Rng, kind = 0): Float32Array {
  const m = new Float32Array(9);
  for (let i = 0; i < 9; i++) m[i] = kind === 0 ? rng.range(-1, 1) : rng.logMagnitude(-3, 3);
  return m;
}

describe('mat3 construction', () => {
  it('create, identity, fromValues, set, copy, clone, equals, exactEquals', () => {
    const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    expect(Array.from(mat3.create())).toEqual(I);
    expect(mat3.identity(new Array(9).fill(3))).toEqual(I);
    expect(Array.from(mat3.fromValues(1, 2, 3, 4, 5, 6, 7, 8, 9))).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(mat3.set([0, 0, 0, 0, 0, 0, 0, 0, 0], 1, 2, 3, 4, 5, 6, 7, 8, 9)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(mat3.copy(new Float64Array(9), I)).toEqual(Float64Array.from(I));
    expect(Array.from(mat3.clone(I))).toEqual(I);
    expect(mat3.equals(I, I.map((x) => x + 1e-7))).toBe(true);
    expect(mat3.equals(I, I.map((x, i) => (i === 4 ? x + 1e-4 : x)))).toBe(false);
    expect(mat3.exactEquals(I, I.slice())).toBe(true);
    expect(mat3.exactEquals(I, I.map((x, i) => (i === 8 ? 1 + 2 ** -20 : x)))).toBe(false);
  });
});

describe('mat3.multiply and transpose', () => {
  it('multiply stores each element within 0.5 ulp of the double product (10^4 pairs), may alias', () => {
    const rng = new Rng(301);
    const worst = new Worst();
    const out = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const a = randomMat3(rng, i & 1), b = randomMat3(rng, (i >> 1) & 1);
      mat3.multiply(out, a, b);
      worst.add(ulpErrorPerComponent(out, O.colMajorOf(O.mul(O.rowsOf(a, 3), O.rowsOf(b, 3)))), [a, b]);
      if (i < 100) {
        const a2 = a.slice();
        expect(mat3.multiply(a2, a2, b)).toEqual(out);
      }
    }
    worst.expectAtMost(0.5, 'mat3.multiply');
    report({ module: 'mat3', fn: 'multiply', inputs: '10^4 random pairs (uniform and log-magnitude)', metric: 'float32 ulps per component vs double product',
      worst: worst.value, samples: worst.count, bound: 0.5 });
  });

  it('transpose swaps rows and columns exactly and is an involution', () => {
    const rng = new Rng(302);
    for (let i = 0; i < 100; i++) {
      const a = randomMat3(rng);
      const t = mat3.transpose(new Float32Array(9), a);
      expect(O.rowsOf(t, 3)).toEqual(O.transposeRows(O.rowsOf(a, 3)));
      expect(mat3.transpose(t, t)).toEqual(a);
    }
  });
});

describe('mat3.invert, determinant, cofactor', () => {
  it('invert matches the double inverse within 1 ulp of magnitude (10^4 random, κ∞ < 1e6)', () => {
    const rng = new Rng(311);
    const worst = new Worst();
    const out = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const a = randomMat3(rng, i & 1);
      const A = O.rowsOf(a, 3);
      if (mat3.invert(out, a) === null) {
        expect(O.componentwiseCond(A)).toBeGreaterThan(2 ** 24 / 8);
        continue;
      }
      expectNoNaN(out, 'mat3.invert');
      if (O.condInf(A) < 1e6) worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.inverse(A)!)), a);
    }
    worst.expectAtMost(1, 'mat3.invert');
    report({ module: 'mat3', fn: 'invert', inputs: '10^4 random (uniform and log-magnitude), κ∞ < 1e6',
      metric: 'float32 ulps of magnitude vs double Gauss–Jordan', worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('invert returns null on singular input and leaves out untouched; scales 1e-30/1e30 invert', () => {
    const singular = [
      new Float32Array(9),
      Float32Array.of(1, 2, 3, 2, 4, 6, 0, 1, 0),
      Float32Array.of(1, 2, 3, 4, 5, 6, 5, 7, 9),
      mat3.fromScaling(new Float32Array(9), [1, 0, 1]),
    ];
    for (const m of singular) {
      const out = new Float32Array(9).fill(4);
      expect(mat3.invert(out, m)).toBeNull();
      expect(out.every((x) => x === 4)).toBe(true);
    }
    const s = mat3.fromScaling(new Float32Array(9), [1e-30, 1e30, 1]);
    const inv = mat3.invert(new Float32Array(9), s)!;
    expect(inv).not.toBeNull();
    expect(inv[0]).toBe(Math.fround(1 / Math.fround(1e-30)));
    expect(inv[4]).toBe(Math.fround(1 / Math.fround(1e30)));
  });

  it('determinant is within 5e-16 of the exact determinant relative to the product of column norms (5000)', () => {
    const rng = new Rng(312);
    const worst = new Worst();
    for (let i = 0; i < 5000; i++) {
      const a = randomMat3(rng, i & 1);
      let h = 1;
      for (let c = 0; c < 3; c++) h *= Math.hypot(a[c * 3], a[c * 3 + 1], a[c * 3 + 2]);
      worst.add(Math.abs(mat3.determinant(a) - O.exactDet(O.rowsOf(a, 3))) / h, a);
    }
    worst.expectAtMost(5e-16, 'mat3.determinant');
    report({ module: 'mat3', fn: 'determinant', inputs: '5000 random', metric: '|det − exact| / Π‖column‖', worst: worst.value,
      samples: worst.count, bound: 5e-16 });
  });

  it('cofactor equals det · A⁻ᵀ (10^4) and is finite for singular input', () => {
    const rng = new Rng(313);
    const worst = new Worst();
    const out = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const a = randomMat3(rng);
      const A = O.rowsOf(a, 3);
      const d = O.detLU(A);
      const want = O.transposeRows(O.inverse(A)!).map((r) => r.map((x) => x * d));
      mat3.cofactor(out, a);
      if (O.condInf(A) < 1e5) worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(want)), a);
    }
    worst.expectAtMost(1, 'cofactor');
    expect(Array.from(mat3.cofactor(out, mat3.fromScaling(new Float32Array(9), [0, 2, 3])))).toEqual([6, 0, 0, 0, 0, 0, 0, 0, 0]);
  });
});

describe('mat3 from other types', () => {
  it('fromMat4 copies the upper-left 3×3 exactly', () => {
    const m = Float32Array.from({ length: 16 }, (_, i) => i);
    expect(Array.from(mat3.fromMat4(new Float32Array(9), m))).toEqual([0, 1, 2, 4, 5, 6, 8, 9, 10]);
  });

  it('fromQuat is the rotation of q/|q| within 1 ulp (10^4); q = 0 is the identity', () => {
    const rng = new Rng(321);
    const worst = new Worst();
    const out = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const q = rng.quat();
      if (i % 2) for (let k = 0; k < 4; k++) q[k] *= 0.25;
      mat3.fromQuat(out, q);
      worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.quatRows(q))), q);
    }
    worst.expectAtMost(1, 'mat3.fromQuat');
    report({ module: 'mat3', fn: 'fromQuat', inputs: '10^4 random quaternions, half scaled by 1/4', metric: 'float32 ulps of magnitude vs rotation of q/|q|',
      worst: worst.value, samples: worst.count, bound: 1 });
    expect(Array.from(mat3.fromQuat(out, [0, 0, 0, 0]))).toEqual(Array.from(mat3.create()));
    // 90° about Z: the X column becomes +Y
    mat3.fromQuat(out, [0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    expect(out[0]).toBeCloseTo(0, 7);
    expect(out[1]).toBeCloseTo(1, 7);
  });

  it('fromScaling is diag(v)', () => {
    expect(Array.from(mat3.fromScaling(new Float32Array(9), [2, 3, 4]))).toEqual([2, 0, 0, 0, 3, 0, 0, 0, 4]);
  });
});

describe('Mat3 class', () => {
  it('is a Float32Array of 9, identity by default; species is Float32Array', () => {
    const m = new Mat3();
    expect(m).toBeInstanceOf(Float32Array);
    expect(Array.from(m)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(m.subarray(0, 3)).not.toBeInstanceOf(Mat3);
    expect(m.slice()).toBeInstanceOf(Float32Array);
  });

  it('from validates, view aliases', () => {
    expect(() => Mat3.from([1, 2])).toThrow(new RangeError('Mat3.from: source must have 9 elements, got 2'));
    expect(() => Mat3.from([1, 2, 3, 4, 5, 6, 7, 8, Infinity])).toThrow(/Mat3\.from: source\[8\]/);
    expect(() => Mat3.from([1, 2, 3, 4, 5, 6, 7, '8', 9] as unknown as number[])).toThrow(TypeError);
    const buf = new ArrayBuffer(72);
    const v = Mat3.view(buf, 36);
    expect(v).toBeInstanceOf(Mat3);
    v.identity();
    expect(new Float32Array(buf, 36, 9)[8]).toBe(1);
  });

  it('from rejects a non-object source with a TypeError; map and filter give Float32Arrays', () => {
    for (const bad of [null, undefined, 9, 'abcdefghi']) {
      expect(() => Mat3.from(bad as unknown as number[])).toThrow(TypeError);
      expect(() => Mat3.from(bad as unknown as number[])).toThrow(/^Mat3\.from: source must be an array-like of 9 numbers, got /);
    }
    expect(() => Mat3.from(new Set([1, 2, 3]))).toThrow(new RangeError('Mat3.from: source must have 9 elements, got 3'));
    const m = new Mat3();
    for (const r of [m.map((x) => x + 1), m.filter(() => true), m.subarray(3)]) {
      expect(r).toBeInstanceOf(Float32Array);
      expect(r).not.toBeInstanceOf(Mat3);
    }
    expect(Array.from(m.map((x) => 2 * x))).toEqual([2, 0, 0, 0, 2, 0, 0, 0, 2]);
  });

  it('instance methods forward to the free functions and chain', () => {
    const rng = new Rng(331);
    const a = randomMat3(rng), b = randomMat3(rng);
    const m = Mat3.from(a);
    expect(m.multiply(b)).toBe(m);
    expect(Array.from(m)).toEqual(Array.from(mat3.multiply(new Float32Array(9), a, b)));
    expect(Array.from(m.clone().invert()!)).toEqual(Array.from(mat3.invert(new Float32Array(9), m)!));
    expect(Mat3.from(new Float32Array(9)).invert()).toBeNull();
    expect(Array.from(m.clone().transpose())).toEqual(Array.from(mat3.transpose(new Float32Array(9), m)));
    expect(Array.from(m.clone().cofactor())).toEqual(Array.from(mat3.cofactor(new Float32Array(9), m)));
    expect(m.determinant()).toBe(mat3.determinant(m));
    expect(new Mat3().premultiply(a).exactEquals(a)).toBe(true);
    expect(new Mat3().copy(a).equals(a)).toBe(true);
    expect(m.clone()).toBeInstanceOf(Mat3);
  });
});

describe('mat3.toMat3x3f / fromMat3x3f (WGSL mat3x3<f32>: three columns padded to four floats)', () => {
  it('writes each column into four floats at the offset, pads with 0, and touches nothing else', () => {
    const rng = new Rng(2101);
    for (const offset of [0, 4, 13]) {
      const m = randomMat3(rng);
      const out = new Float32Array(offset + 16).fill(7);
      expect(mat3.toMat3x3f(out, m, offset)).toBe(out);
      for (let c = 0; c < 3; c++) {
        for (let r = 0; r < 3; r++) expect(out[offset + 4 * c + r]).toBe(m[3 * c + r]);
        expect(Object.is(out[offset + 4 * c + 3], 0)).toBe(true);
      }
      for (let i = 0; i < out.length; i++) if (i < offset || i >= offset + 12) expect(out[i]).toBe(7);
    }
    // the default offset is 0
    const m = randomMat3(rng);
    expect(Array.from(mat3.toMat3x3f(new Float32Array(12), m))).toEqual(Array.from(mat3.toMat3x3f(new Float32Array(12), m, 0)));
  });

  it('fromMat3x3f reads back what toMat3x3f wrote, bit for bit, ignoring the padding', () => {
    const rng = new Rng(2102);
    for (let i = 0; i < 200; i++) {
      const m = randomMat3(rng);
      const offset = rng.int(20);
      const buf = new Float32Array(offset + 12 + rng.int(5));
      mat3.toMat3x3f(buf, m, offset);
      buf[offset + 3] = NaN; buf[offset + 7] = 1e30; buf[offset + 11] = -1;
      expect(Array.from(mat3.fromMat3x3f(new Float32Array(9), buf, offset))).toEqual(Array.from(m));
    }
  });

  it('an offset past the array, an array too short, a negative or non-integer offset: RangeError naming the argument', () => {
    const m = mat3.create();
    expect(() => mat3.toMat3x3f(new Float32Array(11), m)).toThrow(RangeError);
    expect(() => mat3.toMat3x3f(new Float32Array(16), m, 5)).toThrow(/mat3\.toMat3x3f: out holds 16 floats, a mat3x3f at offset 5 needs 17/);
    expect(() => mat3.toMat3x3f(new Float32Array(16), m, 16)).toThrow(RangeError);
    for (const bad of [-1, 1.5, NaN, Infinity]) expect(() => mat3.toMat3x3f(new Float32Array(64), m,
      bad)).toThrow(/mat3\.toMat3x3f: offset must be a non-negative integer/);
    expect(() => mat3.fromMat3x3f(new Float32Array(9), new Float32Array(12), 1)).toThrow(/mat3\.fromMat3x3f: data holds 12 floats/);
    expect(() => mat3.fromMat3x3f(new Float32Array(9), new Float32Array(24), -4)).toThrow(RangeError);
    expect(mat3.toMat3x3f(new Float32Array(16), m, 4)[4]).toBe(1);
  });
});
