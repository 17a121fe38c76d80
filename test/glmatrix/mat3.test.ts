import { describe, expect, it } from 'vitest';
import { mat3 as glMat3 } from 'gl-matrix';
import { mat3 as wMat3 } from 'wgpu-matrix';
import * as mat3 from '../../src/core/mat3.js';
import * as mat4 from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';

const N = 10000;

function randomMat3(rng: Rng): Float32Array {
  const m = new Float32Array(9);
  const kind = rng.int(3);
  for (let i = 0; i < 9; i++) m[i] = kind === 0 ? rng.range(-1, 1) : kind === 1 ? rng.logMagnitude(-3, 3) : rng.range(-100, 100);
  return m;
}

function structured(): Float32Array[] {
  const out: Float32Array[] = [mat3.create(), new Float32Array(9)];
  for (const t of [0.5, Math.PI / 2, Math.PI]) {
    out.push(mat3.fromMat4(new Float32Array(9), mat4.fromRotationX(new Float32Array(16), t)));
    out.push(mat3.fromMat4(new Float32Array(9), mat4.fromRotationY(new Float32Array(16), t)));
    out.push(mat3.fromMat4(new Float32Array(9), mat4.fromRotationZ(new Float32Array(16), t)));
  }
  for (const s of [1e-30, 1e30, 1e-10, 1e10]) out.push(mat3.fromScaling(new Float32Array(9), [s, s, s]), mat3.fromScaling(new Float32Array(9), [s, 1, 1 / s]));
  return out;
}

describe('mat3 agrees with gl-matrix 3.4.4', () => {
  it('create, identity, clone, copy, fromValues, set, equals, exactEquals', () => {
    expect(Array.from(mat3.create())).toEqual(Array.from(glMat3.create()));
    const rng = new Rng(1);
    for (let i = 0; i < N; i++) {
      const a = randomMat3(rng);
      const b = a.slice();
      const k = rng.int(9);
      b[k] = a[k] * (1 + rng.logMagnitude(-9, -4));
      expect(mat3.equals(a, b)).toBe(glMat3.equals(a, b));
      expect(mat3.exactEquals(a, b)).toBe(glMat3.exactEquals(a, b));
      if (i < 100) {
        expect(mat3.clone(a)).toEqual(glMat3.clone(a));
        expect(mat3.copy(new Float32Array(9), a)).toEqual(glMat3.copy(new Float32Array(9), a));
        const v = Array.from(a) as Parameters<typeof mat3.fromValues>;
        expect(mat3.fromValues(...v)).toEqual(glMat3.fromValues(...v));
        expect(mat3.set(new Float32Array(9), ...v)).toEqual(glMat3.set(new Float32Array(9), ...v));
        expect(mat3.identity(b)).toEqual(glMat3.identity(new Float32Array(9)));
      }
    }
  });

  it('multiply, transpose, fromMat4 are bit-identical; adjoint is the transposed cofactor matrix', () => {
    const rng = new Rng(2);
    const o = new Float32Array(9), t = new Float32Array(9), c = new Float32Array(9);
    const s = structured();
    let differ = 0;
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : randomMat3(rng), b = randomMat3(rng);
      mat3.multiply(o, a, b);
      glMat3.multiply(t, a, b);
      for (let k = 0; k < 9; k++) if (o[k] !== t[k]) differ++;
      mat3.transpose(o, a);
      glMat3.transpose(t, a);
      for (let k = 0; k < 9; k++) if (o[k] !== t[k]) differ++;
      mat3.transpose(o, mat3.cofactor(c, a));
      glMat3.adjoint(t, a);
      for (let k = 0; k < 9; k++) if (o[k] !== t[k]) differ++;
      const m4 = Float32Array.from({ length: 16 }, () => rng.range(-5, 5));
      mat3.fromMat4(o, m4);
      glMat3.fromMat4(t, m4);
      for (let k = 0; k < 9; k++) if (o[k] !== t[k]) differ++;
    }
    expect(differ).toBe(0);
    report({ module: 'mat3', fn: 'multiply', inputs: '10^4 random + structured', metric: 'bit-identical to gl-matrix 3.4.4', worst: 0,
      samples: N + s.length, bound: 0 });
  });

  it('invert agrees within 1 ulp of magnitude wherever both invert; determinant to 1e-15', () => {
    const rng = new Rng(3);
    const worst = new Worst();
    const o = new Float32Array(9), t = new Float32Array(9);
    const s = structured();
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : randomMat3(rng);
      const r1 = mat3.invert(o, a), r2 = glMat3.invert(t, a);
      let h = 1;
      for (let c = 0; c < 3; c++) h *= Math.hypot(a[c * 3], a[c * 3 + 1], a[c * 3 + 2]);
      expect(Math.abs(mat3.determinant(a) - glMat3.determinant(a))).toBeLessThanOrEqual(1e-15 * h);
      if (r1 === null) continue;
      expect(r2).not.toBeNull();
      worst.add(ulpErrorOfMagnitude(o, t), a);
    }
    worst.expectAtMost(1, 'mat3.invert vs gl-matrix');
    report({ module: 'mat3', fn: 'invert', inputs: '10^4 random + structured', metric: 'float32 ulps of magnitude vs gl-matrix 3.4.4', worst: worst.value,
      samples: worst.count, bound: 1 });
  });

  it('fromQuat agrees within 2 ulps (10^4 unit quaternions)', () => {
    const rng = new Rng(4);
    const worst = new Worst();
    const o = new Float32Array(9), t = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const q = rng.quat();
      mat3.fromQuat(o, q);
      // gl-matrix assumes |q| = 1; ours normalizes implicitly, so give gl-matrix q/|q| (in double)
      const l = Math.hypot(q[0], q[1], q[2], q[3]);
      glMat3.fromQuat(t, Float64Array.of(q[0] / l, q[1] / l, q[2] / l, q[3] / l) as unknown as Float32Array);
      worst.add(ulpErrorOfMagnitude(o, t), q);
    }
    worst.expectAtMost(2, 'mat3.fromQuat vs gl-matrix');
    report({ module: 'mat3', fn: 'fromQuat', inputs: '10^4 random float32 unit quaternions (gl-matrix given q/|q| in double)',
      metric: 'float32 ulps of magnitude vs gl-matrix 3.4.4', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('mat4.normalMatrix agrees with normalFromMat4 within 1 ulp where it inverts', () => {
    const rng = new Rng(5);
    const worst = new Worst();
    const o = new Float32Array(9), t = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      // affine: gl-matrix takes the 3×3 of the full 4×4 inverse, which is A⁻ᵀ only when the last row is 0 0 0 1
      const m = Float32Array.from({ length: 16 }, (_, k) => (k === 15 ? 1 : k % 4 === 3 ? 0 : rng.range(-2, 2)));
      mat4.normalMatrix(o, m);
      expect(glMat3.normalFromMat4(t, m)).not.toBeNull();
      worst.add(ulpErrorOfMagnitude(o, t), m);
    }
    worst.expectAtMost(1, 'normalMatrix vs normalFromMat4');
    report({ module: 'mat4', fn: 'normalMatrix', inputs: '10^4 random affine 4×4', metric: 'float32 ulps of magnitude vs gl-matrix normalFromMat4',
      worst: worst.value, samples: worst.count, bound: 1 });
    const singular = mat4.fromScaling(new Float32Array(16), [0, 1, 1]);
    expect(glMat3.normalFromMat4(new Float32Array(9), singular)).toBeNull();
    const n = mat4.normalMatrix(new Float32Array(9), singular);
    expectNoNaN(n, 'normalMatrix');
    expect(Array.from(n)).toEqual(Array.from(mat3.cofactor(new Float32Array(9), mat3.fromMat4(new Float32Array(9), singular))));
  });
});

describe('mat3 agrees with gl-matrix 3.4.4 on structured inputs and on every copy-like function', () => {
  it('clone, copy, fromValues, set, equals and exactEquals are identical to gl-matrix’s', () => {
    const rng = new Rng(6);
    const s = structured();
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : randomMat3(rng);
      const v = Array.from(a) as Parameters<typeof mat3.fromValues>;
      expect(Array.from(mat3.clone(a))).toEqual(Array.from(glMat3.clone(a)));
      expect(Array.from(mat3.copy(new Float32Array(9), a))).toEqual(Array.from(glMat3.copy(new Float32Array(9), a)));
      expect(Array.from(mat3.fromValues(...v))).toEqual(Array.from(glMat3.fromValues(...v)));
      expect(Array.from(mat3.set(new Float32Array(9), ...v))).toEqual(Array.from(glMat3.set(new Float32Array(9), ...v)));
    }
    for (const a of s) for (const b of s) {
      expect(mat3.equals(a, b)).toBe(glMat3.equals(a, b));
      expect(mat3.exactEquals(a, b)).toBe(glMat3.exactEquals(a, b));
    }
  });

  it('fromQuat agrees within 2 ulps on identity, −identity, axis quarter and half turns, tiny components', () => {
    const qs: Float32Array[] = [Float32Array.of(0, 0, 0, 1), Float32Array.of(0, 0, 0, -1), Float32Array.of(0.5, 0.5, 0.5, 0.5),
      Float32Array.of(1e-30, -1e-30, 1e-30, 1), Float32Array.of(1e-30, 1, 0, 1e-30)];
    for (let k = 0; k < 3; k++) {
      for (const rad of [Math.PI / 2, Math.PI, -Math.PI / 2, 1e-7, 1e-30]) {
        const q = Float32Array.of(0, 0, 0, Math.cos(rad / 2));
        q[k] = Math.sin(rad / 2);
        qs.push(q, q.map((c) => -c));
      }
    }
    const worst = new Worst();
    const o = new Float32Array(9), t = new Float32Array(9);
    for (const q of qs) {
      mat3.fromQuat(o, q);
      expectNoNaN(o, 'fromQuat');
      const l = Math.hypot(q[0], q[1], q[2], q[3]);
      glMat3.fromQuat(t, Float64Array.of(q[0] / l, q[1] / l, q[2] / l, q[3] / l) as unknown as Float32Array);
      worst.add(ulpErrorOfMagnitude(o, t), q);
    }
    worst.expectAtMost(2, 'mat3.fromQuat vs gl-matrix (structured)');
    report({ module: 'mat3', fn: 'fromQuat', inputs: `${qs.length} structured quaternions`, metric: 'float32 ulps of magnitude vs gl-matrix 3.4.4',
      worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('mat4.normalMatrix agrees with normalFromMat4 within 1 ulp on structured matrices', () => {
    const ms: Float32Array[] = [mat4.create()];
    for (const t of [0.5, Math.PI / 2, Math.PI, -2]) ms.push(mat4.fromRotationX(new Float32Array(16), t), mat4.fromRotationY(new Float32Array(16), t),
      mat4.fromRotationZ(new Float32Array(16), t));
    for (const s of [1e-30, 1e30, 1e-10, 1e10]) {
      ms.push(mat4.fromScaling(new Float32Array(16), [s, s, s]), mat4.fromScaling(new Float32Array(16), [s, 1, 1 / s]),
        mat4.fromScaling(new Float32Array(16), [-s, 1, 1]), mat4.fromTranslation(new Float32Array(16), [s, -s, 1]));
    }
    const worst = new Worst();
    const o = new Float32Array(9), t = new Float32Array(9);
    for (const m of ms) {
      mat4.normalMatrix(o, m);
      expectNoNaN(o, 'normalMatrix');
      expect(glMat3.normalFromMat4(t, m)).not.toBeNull();
      worst.add(ulpErrorOfMagnitude(o, t), m);
    }
    worst.expectAtMost(1, 'normalMatrix vs normalFromMat4 (structured)');
  });
});

describe('mat3.toMat3x3f against wgpu-matrix 3.4.2 (its mat3 is the 12-float padded WGSL layout)', () => {
  it('toMat3x3f of a 3×3 equals wgpu-matrix mat3.create of the same 9 values; fromMat4 and multiply agree in that layout', () => {
    const rng = new Rng(2401);
    let bad = 0;
    for (let i = 0; i < N; i++) {
      const m = randomMat3(rng);
      const w = wMat3.create(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
      const ours = mat3.toMat3x3f(new Float32Array(12), m);
      if (!ours.every((v, k) => Object.is(v, w[k]))) bad++;
      expect(Array.from(mat3.fromMat3x3f(new Float32Array(9), w))).toEqual(Array.from(m));
      const m4 = rng.affine();
      expect(Array.from(mat3.toMat3x3f(new Float32Array(12), mat3.fromMat4(new Float32Array(9), m4)))).toEqual(Array.from(wMat3.fromMat4(m4)));
      // products in wgpu-matrix's padded storage read back as 3×3s, to float32 rounding
      const b = randomMat3(rng);
      const prod = mat3.fromMat3x3f(new Float32Array(9), wMat3.multiply(w, wMat3.create(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8])));
      expect(ulpErrorOfMagnitude(prod, mat3.multiply(new Float32Array(9), m, b))).toBeLessThanOrEqual(4);
    }
    expect(bad, 'matrices whose 12 floats differ from wgpu-matrix').toBe(0);
    report({ module: 'mat3', fn: 'toMat3x3f', inputs: `${N} random 3×3`, metric: 'inputs where any of the 12 floats differs from wgpu-matrix 3.4.2 mat3.create',
      worst: bad, samples: N, bound: 0 });
  });
});
