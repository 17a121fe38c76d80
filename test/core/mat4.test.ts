import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/core/mat4.js';
import { Mat4 } from '../../src/core/mat4.js';
import * as quat from '../../src/core/quat.js';
import type { EulerOrder } from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpErrorPerComponent } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { mulMat4 } from '../../oracle/exact.js';
import * as O from '../../oracle/mat.js';
import { GL_MATRIX } from '../glmatrix/peers.js';
import { exactDifference } from '../../oracle/largeworld.js';
import { ulpError } from '../../oracle/ulp.js';

const ORDERS: EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
const N = 10000;

function randomMat4(rng: Rng, kind = 0): Float32Array {
  const m = new Float32Array(16);
  for (let i = 0; i < 16; i++) m[i] = kind === 0 ? rng.range(-1, 1) : rng.logMagnitude(-3, 3);
  return m;
}

function randomAffine(rng: Rng): Float32Array {
  const m = randomMat4(rng);
  m[3] = m[7] = m[11] = 0;
  m[15] = 1;
  return m;
}

/** A random T·R·S with non-uniform (and possibly negative) scale, built in double, stored float32. */
function randomTRS(rng: Rng, negative = false): { m: Float32Array; q: Float32Array; t: number[]; s: number[] } {
  const q = rng.quat();
  const t = [rng.range(-10, 10), rng.range(-10, 10), rng.range(-10, 10)];
  const s = [0, 1, 2].map(() => Math.fround(rng.logMagnitude(-2, 2) * (negative || rng.next() < 0.5 ? 1 : Math.sign(1))));
  if (!negative) for (let i = 0; i < 3; i++) s[i] = Math.abs(s[i]);
  const R = O.quatRows(q);
  const L = R.map((row) => row.map((v, j) => v * s[j]));
  return { m: Float32Array.from(O.colMajorOf(O.affineRows(L, t))), q, t, s };
}

function rows3(m: ArrayLike<number>): O.Rows {
  return O.linearPart(O.rowsOf(m, 4));
}

describe('mat4 construction', () => {
  it('create, identity, fromValues, set, copy, clone store the identity or what they are given', () => {
    const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    expect(Array.from(mat4.create())).toEqual(I);
    expect(mat4.identity(new Array(16).fill(7))).toEqual(I);
    const v = Array.from({ length: 16 }, (_, i) => i + 1);
    expect(Array.from(mat4.fromValues(...(v as [number, number, number, number, number, number, number, number, number, number, number, number, number, number,
      number, number])))).toEqual(v);
    expect(mat4.copy(new Float64Array(16), v)).toEqual(Float64Array.from(v));
    expect(Array.from(mat4.clone(v))).toEqual(v);
    expect(mat4.equals(v, v.map((x) => x * (1 + 1e-7)))).toBe(true);
    expect(mat4.equals(v, v.map((x, i) => (i === 3 ? x + 1e-3 : x)))).toBe(false);
    expect(mat4.exactEquals(v, v.slice())).toBe(true);
    expect(mat4.exactEquals(v, v.map((x, i) => (i === 15 ? x + 1e-9 : x)))).toBe(false);
    expect(mat4.equals(v, v.map((x, i) => (i === 0 ? NaN : x)))).toBe(false);
  });
});

describe('mat4.multiply', () => {
  it('is within 0.5 ulp of the double product and 1 ulp of the exact product', () => {
    const rng = new Rng(401);
    const vsDouble = new Worst(), vsExact = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const a = randomMat4(rng, i & 1), b = randomMat4(rng, (i >> 1) & 1);
      mat4.multiply(out, a, b);
      const want = O.colMajorOf(O.mul(O.rowsOf(a, 4), O.rowsOf(b, 4)));
      vsDouble.add(ulpErrorPerComponent(out, want), [a, b]);
      if (i < 600) {
        const ex = mulMat4(a, b);
        vsExact.add(ulpErrorOfMagnitude(out, ex), [a, b]);
      }
    }
    vsDouble.expectAtMost(0.5, 'multiply vs double product');
    vsExact.expectAtMost(1, 'multiply vs exact product');
    report({ module: 'mat4', fn: 'multiply', inputs: '10^4 random pairs (uniform and log-magnitude)',
      metric: 'float32 ulps per component vs double product of the float32 inputs', worst: vsDouble.value, samples: vsDouble.count, bound: 0.5 });
    report({ module: 'mat4', fn: 'multiply', inputs: '600 random pairs', metric: 'float32 ulps of the result magnitude vs exact product', worst: vsExact.value,
      samples: vsExact.count, bound: 1 });
  });

  it('may alias either input', () => {
    const rng = new Rng(402);
    for (let i = 0; i < 100; i++) {
      const a = randomMat4(rng), b = randomMat4(rng);
      const want = mat4.multiply(new Float32Array(16), a, b);
      expect(mat4.multiply(a.slice(), a, b)).toEqual(want);
      const a2 = a.slice();
      expect(mat4.multiply(a2, a2, b)).toEqual(want);
      const b2 = b.slice();
      expect(mat4.multiply(b2, a, b2)).toEqual(want);
    }
  });

  it('multiplyAffine gives exactly multiply\'s values on affine inputs (10^4 pairs) and ignores the last rows', () => {
    const rng = new Rng(403);
    const o1 = new Float32Array(16), o2 = new Float32Array(16);
    let differing = 0;
    for (let i = 0; i < N; i++) {
      const a = randomAffine(rng), b = randomAffine(rng);
      mat4.multiply(o1, a, b);
      mat4.multiplyAffine(o2, a, b);
      for (let k = 0; k < 16; k++) if (o2[k] !== o1[k]) differing++;
    }
    expect(differing).toBe(0);
    const a = randomAffine(rng), b = randomAffine(rng);
    const want = mat4.multiplyAffine(new Float32Array(16), a, b);
    a[3] = 5; b[7] = 9; a[15] = 3;
    expect(mat4.multiplyAffine(new Float32Array(16), a, b)).toEqual(want);
  });
});

describe('mat4.multiply on structured matrices', () => {
  it('is within 1 ulp of the exact product on structured pairs (turns, 1e±30 scales, mirrors)', () => {
    const diag = (x: number, y: number, z: number) => Float32Array.of(x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1);
    const ms: Float32Array[] = [diag(1, 1, 1), new Float32Array(16)];
    for (const t of [0.5, Math.PI / 2, Math.PI, -2]) {
      const c = Math.cos(t), s = Math.sin(t);
      ms.push(Float32Array.of(1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1), Float32Array.of(c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1),
        Float32Array.of(c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1));
    }
    for (const k of [1e-30, 1e-10, 1e10, 1e30]) {
      const t = diag(1, 1, 1);
      t[12] = k; t[13] = -k; t[14] = 1;
      ms.push(diag(k, k, k), diag(k, 1, 1 / k), diag(-k, 1, 1), t);
    }
    const worst = new Worst();
    const out = new Float32Array(16);
    let skipped = 0;
    for (const a of ms) {
      for (const b of ms) {
        mat4.multiply(out, a, b);
        expectNoNaN(out, 'multiply', false);
        const ex = mulMat4(a, b);
        if (ex.some((x) => Math.abs(x) > 3.4028234663852886e38)) {
          skipped++;
          for (let k = 0; k < 16; k++) expect(out[k]).toBe(Math.fround(ex[k]));
          continue;
        }
        worst.add(ulpErrorOfMagnitude(out, ex), [a, b]);
      }
    }
    expect(worst.count).toBeGreaterThan(ms.length * ms.length / 2);
    worst.expectAtMost(1, 'multiply vs exact product (structured)');
    report({ module: 'mat4', fn: 'multiply', inputs: `${worst.count} structured pairs (axis turns, 1e±30 scales, mirrors, translations)`,
      metric: 'float32 ulps of the result magnitude vs exact product', worst: worst.value, samples: worst.count, bound: 1,
      note: `${skipped} overflowing pairs checked to round to the exact value's float32` });
  });
});

describe('mat4.invert', () => {
  it('matches the Gauss–Jordan double inverse within 1 ulp of magnitude (10^4 random)', () => {
    const rng = new Rng(411);
    const worst = new Worst(), resid = new Worst();
    const out = new Float32Array(16);
    let nulls = 0;
    for (let i = 0; i < N; i++) {
      const a = randomMat4(rng);
      const A = O.rowsOf(a, 4);
      const inv = O.inverse(A)!;
      const kappa = O.condInf(A);
      if (mat4.invert(out, a) === null) {
        nulls++;
        expect(O.componentwiseCond(A)).toBeGreaterThan(2 ** 24 / 8);
        continue;
      }
      expectNoNaN(out, 'invert');
      // the stored inverse is the double inverse rounded: error ≤ 0.5 ulp + κ·2^-52 relative
      if (kappa < 1e6) worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(inv)), a);
      const R = O.mul(A, O.rowsOf(out, 4));
      resid.add(O.maxAbsDiff(R, O.identityRows(4)) / (kappa * 2 ** -24), a);
    }
    worst.expectAtMost(1, 'invert vs double inverse');
    resid.expectAtMost(1, 'residual / (κ∞·u)');
    expect(nulls).toBeLessThan(10);
    report({ module: 'mat4', fn: 'invert', inputs: '10^4 random uniform [-1,1], κ∞ < 1e6',
      metric: 'float32 ulps of the result magnitude vs double Gauss–Jordan', worst: worst.value, samples: worst.count, bound: 1 });
    report({ module: 'mat4', fn: 'invert', inputs: '10^4 random uniform [-1,1]', metric: 'max|A·A⁻¹ − I| / (κ∞ · 2^-24)', worst: resid.value,
      samples: resid.count, bound: 1 });
  });

  it('inverts scales of 1e-30 and 1e30 exactly (the null rule is scale-invariant)', () => {
    for (const s of [1e-30, 1e30, 1e-20, 1e20]) {
      const m = mat4.fromScaling(new Float32Array(16), [s, 1 / s, 1]);
      const out = mat4.invert(new Float32Array(16), m)!;
      expect(out).not.toBeNull();
      expect(out[0]).toBe(Math.fround(1 / Math.fround(s)));
      expect(out[5]).toBe(Math.fround(1 / Math.fround(1 / s)));
      // a rotation scaled by s
      const r = mat4.fromAxisAngle(new Float32Array(16), [1, 2, 3], 0.7);
      const rs = mat4.scale(new Float32Array(16), r, [s, s, s]);
      const inv = mat4.invert(new Float32Array(16), rs)!;
      expect(inv).not.toBeNull();
      const back = mat4.multiply(new Float64Array(16), rs, inv);
      expect(mat4.equals(back, mat4.create(), 1e-6)).toBe(true);
    }
  });

  it('returns null and leaves out untouched on singular input (zero, rank-deficient, duplicate columns)', () => {
    const rng = new Rng(412);
    const cases: Float32Array[] = [new Float32Array(16)];
    for (let i = 0; i < 200; i++) {
      const m = new Float32Array(16);
      for (let k = 0; k < 16; k++) m[k] = rng.int(9) - 4;
      const c = rng.int(4), d = (c + 1 + rng.int(3)) % 4, e = (d + 1) % 4 === c ? (d + 2) % 4 : (d + 1) % 4;
      // column c = column d + 2·column e (exact in float32 for small integers)
      for (let r = 0; r < 4; r++) m[c * 4 + r] = m[d * 4 + r] + 2 * m[e * 4 + r];
      cases.push(m);
      const z = randomMat4(rng);
      const zc = rng.int(4);
      for (let r = 0; r < 4; r++) z[zc * 4 + r] = 0;
      cases.push(z);
    }
    for (const m of cases) {
      const out = Float32Array.of(...Array.from({ length: 16 }, (_, k) => k + 0.5));
      const before = out.slice();
      expect(mat4.invert(out, m)).toBeNull();
      expect(out).toEqual(before);
    }
    // a zero row: rank 3, det exactly 0
    const m = mat4.fromAxisAngle(new Float32Array(16), [1, 1, 0], 1);
    m[1] = m[5] = m[9] = m[13] = 0;
    expect(mat4.invert(new Float32Array(16), m)).toBeNull();
  });

  it('may alias its input; a rotation inverts to its transpose within 1 ulp', () => {
    const rng = new Rng(413);
    const worst = new Worst();
    for (let i = 0; i < 1000; i++) {
      const q = rng.quat();
      const m = mat4.fromQuat(new Float32Array(16), q);
      const want = mat4.invert(new Float32Array(16), m)!;
      const a = m.slice();
      expect(mat4.invert(a, a)).toBe(a);
      expect(a).toEqual(want);
      worst.add(ulpErrorOfMagnitude(a, mat4.transpose(new Float32Array(16), m)), q);
    }
    worst.expectAtMost(2, 'rotation inverse vs transpose');
  });
});

describe('mat4.invertAffine', () => {
  it('agrees with invert on 10^4 random affine matrices within 1 ulp of the magnitude, same null rule', () => {
    const rng = new Rng(421);
    const worst = new Worst();
    const o1 = new Float32Array(16), o2 = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const a = i % 3 === 0 ? randomTRS(rng, true).m : randomAffine(rng);
      const r1 = mat4.invert(o1, a), r2 = mat4.invertAffine(o2, a);
      expect(r1 === null).toBe(r2 === null);
      if (!r2) continue;
      expectNoNaN(o2, 'invertAffine');
      const want = O.colMajorOf(O.inverse(O.rowsOf(a, 4))!);
      if (O.condInf(O.rowsOf(a, 4)) < 1e6) worst.add(ulpErrorOfMagnitude(o2, want), a);
      expect(o2[3]).toBe(0);
      expect(o2[15]).toBe(1);
    }
    worst.expectAtMost(1, 'invertAffine vs double inverse');
    report({ module: 'mat4', fn: 'invertAffine', inputs: '10^4 random affine (uniform and T·R·S with negative scale), κ∞ < 1e6',
      metric: 'float32 ulps of the result magnitude vs double Gauss–Jordan', worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('invert and invertAffine refuse the same ill-conditioned affine matrices, whatever the translation', () => {
    const rng = new Rng(422);
    const o1 = new Float32Array(16), o2 = new Float32Array(16);
    let refused = 0, accepted = 0;
    for (let i = 0; i < 2000; i++) {
      // κ from 1e5 to 1e9 around the 2^24 threshold, translations up to 1e4
      const kappa = Math.pow(10, rng.range(5, 9));
      const L = O.fromSVD(O.randomOrthogonal(rng, 3), [1, Math.pow(kappa, rng.next()), kappa], O.randomOrthogonal(rng, 3));
      const t = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)].map((x) => x * Math.pow(10, rng.range(0, 4)));
      const a = Float32Array.from(O.colMajorOf(O.affineRows(L, t)));
      const r1 = mat4.invert(o1, a), r2 = mat4.invertAffine(o2, a);
      expect(r1 === null, `κ = ${kappa.toExponential(2)}`).toBe(r2 === null);
      if (r2) {
        accepted++;
        expectNoNaN(o1, 'invert');
      } else refused++;
    }
    // both outcomes occur, so the comparison is not vacuous
    expect(refused).toBeGreaterThan(100);
    expect(accepted).toBeGreaterThan(100);
  });

  it('returns null on a singular linear part and leaves out untouched', () => {
    const m = mat4.fromScaling(new Float32Array(16), [1, 0, 2]);
    m[12] = 3;
    const out = new Float32Array(16).fill(2);
    expect(mat4.invertAffine(out, m)).toBeNull();
    expect(out.every((x) => x === 2)).toBe(true);
  });
});

describe('mat4.determinant', () => {
  it('is within 4e-16 of the exact determinant, relative to the product of column norms (600 random)', () => {
    const rng = new Rng(431);
    const worst = new Worst();
    for (let i = 0; i < 600; i++) {
      const a = randomMat4(rng, i & 1);
      const A = O.rowsOf(a, 4);
      const ex = O.exactDet(A);
      let h = 1;
      for (let c = 0; c < 4; c++) h *= Math.hypot(a[c * 4], a[c * 4 + 1], a[c * 4 + 2], a[c * 4 + 3]);
      worst.add(Math.abs(mat4.determinant(a) - ex) / h, a);
    }
    worst.expectAtMost(4e-16, 'determinant');
    report({ module: 'mat4', fn: 'determinant', inputs: '600 random (uniform and log-magnitude)', metric: '|det − exact| / Π‖column‖ (Hadamard bound)',
      worst: worst.value, samples: worst.count, bound: 4e-16 });
    expect(mat4.determinant(mat4.fromScaling(new Float32Array(16), [2, 3, 4]))).toBe(24);
  });
});

describe('mat4 rotations', () => {
  it('fromRotationX/Y/Z equal the chapter matrices within 0.5 ulp and turn +X toward +Y for +Z', () => {
    const rng = new Rng(441);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const t = rng.range(-10, 10);
      for (const [f, R] of [[mat4.fromRotationX, O.rotX], [mat4.fromRotationY, O.rotY], [mat4.fromRotationZ, O.rotZ]] as const) {
        f(out, t);
        worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.affineRows(R(t)))), t);
      }
    }
    worst.expectAtMost(0.5, 'axis rotations');
    mat4.fromRotationZ(out, Math.PI / 2);
    expect(out[1]).toBe(1); // column 0 = image of +X = +Y
  });

  it('fromEuler equals the product of axis rotations in all six orders within 1 ulp (10^4 each)', () => {
    const rng = new Rng(442);
    const out = new Float32Array(16);
    for (const order of ORDERS) {
      const worst = new Worst();
      for (let i = 0; i < N; i++) {
        const x = rng.range(-4, 4), y = rng.range(-4, 4), z = rng.range(-4, 4);
        mat4.fromEuler(out, x, y, z, order);
        worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.affineRows(O.eulerRows(order, x, y, z)))), [x, y, z]);
      }
      worst.expectAtMost(1, `fromEuler ${order}`);
      report({ module: 'mat4', fn: 'fromEuler', inputs: `10^4 random angles, order ${order}`, metric: 'float32 ulps of magnitude vs product of axis rotations',
        worst: worst.value, samples: worst.count, bound: 1 });
    }
    // the default order is 'zyx': Rz·Ry·Rx
    expect(mat4.fromEuler(new Float32Array(16), 0.1, 0.2, 0.3)).toEqual(mat4.fromEuler(new Float32Array(16), 0.1, 0.2, 0.3, 'zyx'));
  });

  it('getEuler round-trips every order to 3e-7 (matrix max error), also within 1e-8..1e-2 of gimbal lock', () => {
    const rng = new Rng(443);
    const m = new Float32Array(16), back = new Float32Array(16), ang = new Float64Array(3);
    for (const order of ORDERS) {
      const mid = order.charCodeAt(1) - 120;
      const worst = new Worst(), worstLock = new Worst();
      for (let i = 0; i < 4000; i++) {
        const e = [rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI)];
        const lock = i % 2 === 1;
        if (lock) {
          const deltas = [0, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];
          e[mid] = (rng.next() < 0.5 ? -1 : 1) * (Math.PI / 2 - deltas[rng.int(deltas.length)] * (rng.next() < 0.5 ? -1 : 1));
        }
        mat4.fromEuler(m, e[0], e[1], e[2], order);
        mat4.getEuler(ang, m, order);
        expectNoNaN(ang, 'getEuler');
        expect(Math.abs(ang[mid])).toBeLessThanOrEqual(Math.PI / 2);
        mat4.fromEuler(back, ang[0], ang[1], ang[2], order);
        let err = 0;
        for (let k = 0; k < 16; k++) err = Math.max(err, Math.abs(back[k] - m[k]));
        (lock ? worstLock : worst).add(err, e);
      }
      worst.expectAtMost(3e-7, `getEuler round trip ${order}`);
      worstLock.expectAtMost(3e-7, `getEuler round trip near gimbal lock ${order}`);
      report({ module: 'mat4', fn: 'getEuler', inputs: `2000 random angles, order ${order}`, metric: 'max |fromEuler(getEuler(M)) − M|', worst: worst.value,
        samples: worst.count, bound: 3e-7 });
      report({ module: 'mat4', fn: 'getEuler', inputs: `2000 angles with middle angle ±(π/2 − δ), δ ∈ 0..1e-2, order ${order}`,
        metric: 'max |fromEuler(getEuler(M)) − M|', worst: worstLock.value, samples: worstLock.count, bound: 3e-7 });
    }
  });

  it('getEuler at exact gimbal lock sets the first-applied angle to 0', () => {
    const m = mat4.fromEuler(new Float32Array(16), 0.3, Math.PI / 2, -0.2, 'zyx');
    const e = mat4.getEuler([0, 0, 0], m, 'zyx');
    expect(e[0]).toBe(0);
    expect(e[1]).toBeCloseTo(Math.PI / 2, 3);
    // only z − x is determined here: z' = -0.2 - 0.3
    expect(e[2]).toBeCloseTo(-0.5, 6);
  });

  it('fromAxisAngle is Rodrigues within 1 ulp of magnitude; a zero axis is the identity', () => {
    const rng = new Rng(444);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const axis = rng.vec3(-2, 2);
      const t = i % 4 === 0 ? rng.logMagnitude(-8, 0) : rng.range(-7, 7);
      mat4.fromAxisAngle(out, axis, t);
      worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.affineRows(O.axisAngleRows(axis, t)))), [axis, t]);
    }
    worst.expectAtMost(1, 'fromAxisAngle');
    report({ module: 'mat4', fn: 'fromAxisAngle', inputs: '10^4 random non-unit axes, angles incl. 1e-8..1',
      metric: 'float32 ulps of magnitude vs Rodrigues in double', worst: worst.value, samples: worst.count, bound: 1 });
    expect(Array.from(mat4.fromAxisAngle(out, [0, 0, 0], 1))).toEqual(Array.from(mat4.create()));
    expect(mat4.fromAxisAngle(new Float32Array(16), [0, 0, 5], 0.4)).toEqual(mat4.fromAxisAngle(new Float32Array(16), [0, 0, 1], 0.4));
  });

  it('fromQuat is the rotation of q/|q| within 1 ulp; q = 0 is the identity', () => {
    const rng = new Rng(445);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const q = rng.quat();
      if (i % 2) for (let k = 0; k < 4; k++) q[k] *= 3;
      mat4.fromQuat(out, q);
      worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.affineRows(O.quatRows(q)))), q);
    }
    worst.expectAtMost(1, 'fromQuat');
    report({ module: 'mat4', fn: 'fromQuat', inputs: '10^4 random quaternions, half scaled by 3', metric: 'float32 ulps of magnitude vs rotation of q/|q|',
      worst: worst.value, samples: worst.count, bound: 1 });
    expect(Array.from(mat4.fromQuat(out, [0, 0, 0, 0]))).toEqual(Array.from(mat4.create()));
  });

  it('rotate, rotateX/Y/Z, translate and scale equal multiplying by the matching from* matrix', () => {
    const rng = new Rng(446);
    const o1 = new Float32Array(16), o2 = new Float32Array(16), f = new Float32Array(16);
    const worst = new Worst();
    for (let i = 0; i < 1000; i++) {
      const a = randomMat4(rng), t = rng.range(-4, 4), axis = rng.vec3(), v = rng.vec3(-3, 3);
      const pairs: [Float32Array, Float32Array][] = [
        [mat4.rotate(o1.slice(), a, axis, t), mat4.multiply(o2.slice(), a, mat4.fromAxisAngle(f, axis, t))],
        [mat4.rotateX(o1.slice(), a, t), mat4.multiply(o2.slice(), a, mat4.fromRotationX(f, t))],
        [mat4.rotateY(o1.slice(), a, t), mat4.multiply(o2.slice(), a, mat4.fromRotationY(f, t))],
        [mat4.rotateZ(o1.slice(), a, t), mat4.multiply(o2.slice(), a, mat4.fromRotationZ(f, t))],
        [mat4.translate(o1.slice(), a, v), mat4.multiply(o2.slice(), a, mat4.fromTranslation(f, v))],
        [mat4.scale(o1.slice(), a, v), mat4.multiply(o2.slice(), a, mat4.fromScaling(f, v))],
      ];
      for (const [x, y] of pairs) worst.add(ulpErrorOfMagnitude(x, y), a);
      const b = a.slice();
      expect(mat4.rotateY(b, b, t)).toEqual(mat4.rotateY(new Float32Array(16), a, t));
    }
    worst.expectAtMost(2, 'post-multiplied transforms');
    expect(mat4.rotate(new Float32Array(16), mat4.create(), [0, 0, 0], 1)).toEqual(mat4.create());
  });
});

describe('mat4 composition and decomposition', () => {
  it('fromRotationTranslationScale is T·R·S within 1 ulp of magnitude (10^4)', () => {
    const rng = new Rng(451);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const q = rng.quat(), v = rng.vec3(-5, 5), s = rng.vec3(-3, 3);
      mat4.fromRotationTranslationScale(out, q, v, s);
      const L = O.quatRows(q).map((row) => row.map((x, j) => x * s[j]));
      worst.add(ulpErrorOfMagnitude(out, O.colMajorOf(O.affineRows(L, v))), [q, v, s]);
    }
    worst.expectAtMost(1, 'fromRotationTranslationScale');
  });

  it('decompose recovers T, R and S under non-uniform and negative scale (10^4 T·R·S)', () => {
    const rng = new Rng(452);
    const q = new Float32Array(4), t = new Float32Array(3), s = new Float32Array(3);
    const angle = new Worst(), scaleErr = new Worst(), recompose = new Worst();
    const back = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const neg = i % 2 === 1;
      const trs = randomTRS(rng, neg);
      mat4.decompose(q, t, s, trs.m);
      expectNoNaN(q, 'decompose q');
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(2e-7);
      expect(q[3]).toBeGreaterThanOrEqual(0);
      expect(Array.from(t)).toEqual([trs.m[12], trs.m[13], trs.m[14]]);
      const det = O.detLU(rows3(trs.m));
      // x carries the reflection; the other two are the column lengths
      expect(Math.sign(s[0])).toBe(det < 0 ? -1 : 1);
      for (let k = 0; k < 3; k++) scaleErr.add(Math.abs(Math.abs(s[k]) - Math.abs(trs.s[k])) / Math.abs(trs.s[k]), trs);
      if (trs.s.every((x) => x > 0)) angle.add(O.quatAngle(q, trs.q), trs);
      mat4.fromRotationTranslationScale(back, q, t, s);
      let e = 0;
      for (let c = 0; c < 3; c++) {
        const l = Math.abs(trs.s[c]);
        for (let r = 0; r < 3; r++) e = Math.max(e, Math.abs(back[c * 4 + r] - trs.m[c * 4 + r]) / l);
      }
      recompose.add(e, trs);
    }
    angle.expectAtMost(1e-6, 'decompose rotation angle error (rad)');
    scaleErr.expectAtMost(3e-7, 'decompose relative scale error');
    recompose.expectAtMost(1e-6, 'decompose then recompose, per column relative');
    report({ module: 'mat4', fn: 'decompose', inputs: '5000 T·R·S with positive non-uniform scale 1e-2..1e2',
      metric: 'rotation angle error (rad) vs true quaternion', worst: angle.value, samples: angle.count, bound: 1e-6,
      note: `${GL_MATRIX} is wrong here (see the getRotation record)` });
    report({ module: 'mat4', fn: 'decompose', inputs: '10^4 T·R·S, half with negative scale factors', metric: 'max |recomposed − M| per column / |s|',
      worst: recompose.value, samples: recompose.count, bound: 1e-6 });
  });

  it('decompose under shear returns the polar rotation of the column-normalized 3×3', () => {
    const rng = new Rng(453);
    const worst = new Worst();
    const q = new Float32Array(4), t = new Float32Array(3), s = new Float32Array(3);
    for (let i = 0; i < 2000; i++) {
      const m = randomAffine(rng);
      if (O.detLU(rows3(m)) < 0) for (let r = 0; r < 3; r++) m[r] = -m[r];
      mat4.decompose(q, t, s, m);
      const L = rows3(m);
      const lens = [0, 1, 2].map((c) => Math.hypot(L[0][c], L[1][c], L[2][c]));
      const N3 = L.map((row) => row.map((x, c) => x / lens[c]));
      if (O.detLU(N3) < 0.05) continue;
      const P = O.polarRotation(N3);
      worst.add(O.maxAbsDiff(O.quatRows(q), P), m);
      for (let k = 0; k < 3; k++) expect(Math.abs(s[k] - Math.fround(lens[k]))).toBeLessThanOrEqual(2 ** -23 * lens[k]);
    }
    worst.expectAtMost(1e-6, 'decompose under shear vs polar rotation');
    report({ module: 'mat4', fn: 'decompose', inputs: '2000 random sheared 3×3 (det > 0)', metric: 'max |R(q) − polar(column-normalized)|', worst: worst.value,
      samples: worst.count, bound: 1e-6 });
  });

  it('decompose never gives NaN for zero or dependent columns and still recomposes M', () => {
    const cases = [
      mat4.fromScaling(new Float32Array(16), [0, 1, 1]),
      mat4.fromScaling(new Float32Array(16), [0, 0, 2]),
      new Float32Array(16),
      Float32Array.of(1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 5, 6, 7, 1),
      Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1),
      mat4.scale(new Float32Array(16), mat4.fromAxisAngle(new Float32Array(16), [1, 2, 3], 1), [3, 0, 0.5]),
    ];
    const q = new Float32Array(4), t = new Float32Array(3), s = new Float32Array(3), back = new Float32Array(16);
    for (const m of cases) {
      mat4.decompose(q, t, s, m);
      expectNoNaN(q, 'q');
      expectNoNaN(s, 's');
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-6);
    }
    // zero columns can be recomposed by R·S (dependent ones cannot)
    for (const m of [cases[0], cases[1], cases[2], cases[5]]) {
      mat4.decompose(q, t, s, m);
      mat4.fromRotationTranslationScale(back, q, t, s);
      for (let k = 0; k < 15; k++) if (k % 4 !== 3) expect(Math.abs(back[k] - m[k])).toBeLessThan(1e-6);
    }
    expect(Array.from(mat4.getRotation(q, mat4.fromScaling(new Float32Array(16), [2, 3, 4])))).toEqual([0, 0, 0, 1]);
  });

  it('getTranslation and getScaling read the translation and the column lengths', () => {
    const m = mat4.fromRotationTranslationScale(new Float32Array(16), [0, 0, Math.SQRT1_2, Math.SQRT1_2], [1, 2, 3], [-2, 3, 4]);
    expect(Array.from(mat4.getTranslation([0, 0, 0], m))).toEqual([1, 2, 3]);
    const s = mat4.getScaling([0, 0, 0], m);
    expect(s[0]).toBeCloseTo(2, 6);
    expect(s[1]).toBeCloseTo(3, 6);
    expect(s[2]).toBeCloseTo(4, 6);
  });
});

describe('mat4.lookAt', () => {
  it('equals the chapter formula within 2 ulps of magnitude for well-separated inputs (10^4)', () => {
    const rng = new Rng(461);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < N; i++) {
      const eye = rng.vec3(-10, 10), target = rng.vec3(-10, 10), up = rng.unitVec3();
      const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
      const fl = Math.hypot(...f);
      const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
      if (fl < 1e-3 || sin < 1e-3) continue;
      mat4.lookAt(out, eye, target, up);
      // rotation rows and the translation column separately, each against its own magnitude
      const want = O.colMajorOf(O.lookAtRows(eye, target, up));
      const rot = [0, 1, 2, 4, 5, 6, 8, 9, 10];
      worst.add(ulpErrorOfMagnitude(rot.map((k) => out[k]), rot.map((k) => want[k])) / Math.max(1, 1e-3 / sin), [eye, target, up]);
      worst.add(ulpErrorOfMagnitude([out[12], out[13], out[14]], [want[12], want[13], want[14]]) / Math.max(1, 1e-3 / sin), [eye, target, up]);
    }
    worst.expectAtMost(2, 'lookAt vs chapter formula');
    report({ module: 'mat4', fn: 'lookAt', inputs: '10^4 random eye/target/up, angle(up, view) > 1e-3',
      metric: 'float32 ulps of magnitude vs chapter formula in double', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('maps eye to the origin and target onto −Z', () => {
    const m = mat4.lookAt(new Float64Array(16), [1, 2, 3], [1, 2, -7], [0, 1, 0]);
    const p = O.mulVec(O.rowsOf(m, 4), [1, 2, -7, 1]);
    expect(p[0]).toBeCloseTo(0, 12);
    expect(p[1]).toBeCloseTo(0, 12);
    expect(p[2]).toBeCloseTo(-10, 12);
  });

  it('eye == target gives the translation −eye with the view along −Z', () => {
    const m = mat4.lookAt(new Float32Array(16), [1, 2, 3], [1, 2, 3], [0, 1, 0]);
    expect(Array.from(m, (x) => x + 0)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -2, -3, 1]);
  });
});

describe('mat4 projections', () => {
  function project(m: ArrayLike<number>, p: number[]): number[] {
    const h = O.mulVec(O.rowsOf(m, 4), [...p, 1]);
    return [h[0] / h[3], h[1] / h[3], h[2] / h[3]];
  }

  it('perspective and perspectiveZO map the frustum corners to the NDC cube, far = Infinity too', () => {
    const rng = new Rng(471);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const fovy = rng.range(0.1, 3), aspect = rng.range(0.3, 3);
      const n = Math.abs(rng.logMagnitude(-3, 1)), f = i % 5 === 0 ? Infinity : n * rng.range(2, 1e4);
      const m = new Float64Array(16);
      for (const [proj, zNear] of [[mat4.perspective, -1], [mat4.perspectiveZO, 0]] as const) {
        proj(m, fovy, aspect, n, f);
        const ty = Math.tan(fovy / 2), tx = ty * aspect;
        for (const d of [n, f]) {
          const depth = d === Infinity ? 1e300 : d;
          for (const sx of [-1, 1]) for (const sy of [-1, 1]) {
            const p = project(m, [sx * tx * depth, sy * ty * depth, -depth]);
            const want = [sx, sy, d === n ? zNear : 1];
            for (let k = 0; k < 3; k++) worst.add(Math.abs(p[k] - want[k]), [fovy, aspect, n, f]);
          }
        }
      }
    }
    worst.expectAtMost(1e-9, 'frustum corners');
    // far = null is the infinite projection too (gl-matrix accepts it)
    expect(mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, null)).toEqual(mat4.perspective(new Float32Array(16), 1, 1.5, 0.1));
    expect(mat4.perspectiveZO(new Float32Array(16), 1, 1.5, 0.1, null)).toEqual(mat4.perspectiveZO(new Float32Array(16), 1, 1.5, 0.1, Infinity));
  });

  it('ortho and orthoZO map the box corners to the NDC cube', () => {
    const rng = new Rng(472);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const l = rng.range(-10, 0), r = l + rng.range(0.1, 20), b = rng.range(-10, 0), t = b + rng.range(0.1, 20);
      const n = rng.range(-5, 5), f = n + rng.range(0.1, 100);
      const m = new Float64Array(16);
      for (const [proj, zNear] of [[mat4.ortho, -1], [mat4.orthoZO, 0]] as const) {
        proj(m, l, r, b, t, n, f);
        for (const x of [l, r]) for (const y of [b, t]) for (const z of [n, f]) {
          const p = project(m, [x, y, -z]);
          const want = [x === l ? -1 : 1, y === b ? -1 : 1, z === n ? zNear : 1];
          for (let k = 0; k < 3; k++) worst.add(Math.abs(p[k] - want[k]), [l, r, b, t, n, f]);
        }
      }
    }
    worst.expectAtMost(1e-12, 'ortho corners');
  });
});

describe('mat4.switchHandedness and normalMatrix', () => {
  it('switchHandedness is S·M·S exactly, its own inverse, and may alias', () => {
    const rng = new Rng(481);
    const S = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]];
    for (let i = 0; i < 1000; i++) {
      const m = randomMat4(rng);
      const out = mat4.switchHandedness(new Float32Array(16), m);
      expect(Array.from(out)).toEqual(O.colMajorOf(O.mul(O.mul(S, O.rowsOf(m, 4)), S)).map(Math.fround));
      expect(mat4.switchHandedness(out, out)).toEqual(m);
    }
  });

  it('normalMatrix is the inverse transpose within 1 ulp of magnitude (10^4)', () => {
    const rng = new Rng(482);
    const worst = new Worst(), perp = new Worst();
    const n3 = new Float32Array(9);
    for (let i = 0; i < N; i++) {
      const m = i % 2 ? randomTRS(rng, true).m : randomAffine(rng);
      const L = rows3(m);
      if (O.condInf(L) > 1e5) continue;
      mat4.normalMatrix(n3, m);
      const want = O.transposeRows(O.inverse(L)!);
      worst.add(ulpErrorOfMagnitude(n3, O.colMajorOf(want)), m);
      const tangent = rng.unitVec3(), normal = [tangent[1], -tangent[0], 0];
      const nt = O.mulVec(O.rowsOf(n3, 3), normal), tt = O.mulVec(L, tangent);
      perp.add(Math.abs(nt[0] * tt[0] + nt[1] * tt[1] + nt[2] * tt[2]) / (Math.hypot(...nt) * Math.hypot(...tt)), m);
    }
    worst.expectAtMost(1, 'normalMatrix vs inverse transpose');
    perp.expectAtMost(1e-5, 'normal ⊥ transformed tangent');
    report({ module: 'mat4', fn: 'normalMatrix', inputs: '10^4 random affine and T·R·S, κ∞ < 1e5',
      metric: 'float32 ulps of magnitude vs double inverse transpose', worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('normalMatrix of a singular 3×3 is the cofactor matrix, never NaN', () => {
    const n3 = mat4.normalMatrix(new Float32Array(9), mat4.fromScaling(new Float32Array(16), [0, 1, 1]));
    expectNoNaN(n3, 'normalMatrix');
    expect(Array.from(n3)).toEqual([1, 0, 0, 0, 0, 0, 0, 0, 0]);
    const n4 = mat4.normalMatrix(new Float32Array(9), mat4.fromScaling(new Float32Array(16), [0, 2, 3]));
    expect(Array.from(n4)).toEqual([6, 0, 0, 0, 0, 0, 0, 0, 0]);
    expectNoNaN(mat4.normalMatrix(new Float32Array(9), new Float32Array(16)), 'zero');
    // a reflection: same direction as the inverse transpose (not flipped)
    const r = mat4.normalMatrix(new Float32Array(9), mat4.fromScaling(new Float32Array(16), [-2, 1, 1]));
    expect(r[0]).toBe(-0.5);
  });
});

describe('Mat4 class', () => {
  it('is a Float32Array of 16 that starts as the identity; slice/map give plain Float32Arrays', () => {
    const m = new Mat4();
    expect(m).toBeInstanceOf(Float32Array);
    expect(m.length).toBe(16);
    expect(Array.from(m)).toEqual(Array.from(mat4.create()));
    const s = m.slice(0, 4);
    expect(s).toBeInstanceOf(Float32Array);
    expect(s).not.toBeInstanceOf(Mat4);
    expect(m.map((x) => x * 2)).not.toBeInstanceOf(Mat4);
  });

  it('from validates length and entries, naming the argument', () => {
    expect(() => Mat4.from([1, 2, 3])).toThrow(new RangeError('Mat4.from: source must have 16 elements, got 3'));
    const bad: unknown[] = Array.from({ length: 16 }, () => 0);
    bad[5] = 'x';
    expect(() => Mat4.from(bad as number[])).toThrow(TypeError);
    bad[5] = NaN;
    expect(() => Mat4.from(bad as number[])).toThrow(/Mat4\.from: source\[5\]/);
    const m = Mat4.from(mat4.fromTranslation(new Float32Array(16), [1, 2, 3]));
    expect(m).toBeInstanceOf(Mat4);
    expect(m[12]).toBe(1);
  });

  it('from rejects a non-object source with a TypeError; subarray, map, filter give Float32Arrays', () => {
    for (const bad of [null, undefined, 5, 'abcdefghijklmnop']) {
      expect(() => Mat4.from(bad as unknown as number[])).toThrow(TypeError);
      expect(() => Mat4.from(bad as unknown as number[])).toThrow(/^Mat4\.from: source must be an array-like of 16 numbers, got /);
    }
    expect(() => Mat4.from(new Set([1, 2]))).toThrow(new RangeError('Mat4.from: source must have 16 elements, got 2'));
    expect(Mat4.from(new Set(Array.from({ length: 16 }, (_, i) => i)))[15]).toBe(15);
    const m = new Mat4();
    for (const r of [m.subarray(4, 8), m.map((x) => x + 1), m.filter(() => true), m.slice()]) {
      expect(r).toBeInstanceOf(Float32Array);
      expect(r).not.toBeInstanceOf(Mat4);
    }
    expect(Array.from(m.subarray(12))).toEqual([0, 0, 0, 1]);
  });

  it('view aliases the buffer', () => {
    const buf = new ArrayBuffer(128);
    const v = Mat4.view(buf, 64);
    expect(v).toBeInstanceOf(Mat4);
    v.identity().translate([1, 2, 3]);
    expect(new Float32Array(buf, 64, 16)[12]).toBe(1);
    new Float32Array(buf)[16] = 9;
    expect(v[0]).toBe(9);
  });

  it('instance methods forward to the free functions and chain; invert returns null and keeps this', () => {
    const rng = new Rng(491);
    const a = randomMat4(rng), b = randomMat4(rng);
    const m = Mat4.from(a);
    expect(m.multiply(b)).toBe(m);
    expect(Array.from(m)).toEqual(Array.from(mat4.multiply(new Float32Array(16), a, b)));
    const want = mat4.invert(new Float32Array(16), m)!;
    expect(Array.from(m.invert()!)).toEqual(Array.from(want));
    const z = Mat4.from(new Float32Array(16));
    expect(z.invert()).toBeNull();
    expect(Array.from(z)).toEqual(new Array(16).fill(0));
    const r = new Mat4().rotateX(0.3).rotateY(0.2).rotateZ(0.1).translate([1, 2, 3]).scale([2, 2, 2]);
    const r2 = mat4.scale(new Float32Array(16),
      mat4.translate(new Float32Array(16),
      mat4.rotateZ(new Float32Array(16), mat4.rotateY(new Float32Array(16), mat4.fromRotationX(new Float32Array(16), 0.3), 0.2), 0.1), [1, 2, 3]), [2, 2, 2]);
    expect(Array.from(r)).toEqual(Array.from(r2));
    const c = r.clone();
    expect(c).toBeInstanceOf(Mat4);
    expect(c.exactEquals(r)).toBe(true);
    expect(new Mat4().premultiply(a).equals(a)).toBe(true);
    const af = Mat4.from(randomAffine(rng));
    const afInv = mat4.invertAffine(new Float32Array(16), af)!;
    expect(Array.from(af.clone().invertAffine()!)).toEqual(Array.from(afInv));
    expect(af.clone().multiplyAffine(afInv).equals(mat4.create(), 1e-5)).toBe(true);
    expect(new Mat4().switchHandedness().transpose().determinant()).toBe(1);
    expect(new Mat4().rotate([0, 0, 1], 0.5).equals(mat4.fromRotationZ(new Float32Array(16), 0.5))).toBe(true);
    expect(new Mat4().copy(a).exactEquals(a)).toBe(true);
  });
});

describe('Euler orders are validated and written once', () => {
  const bad = ['abc', '', 'XYZ', 'xy', 'xyzx', 'xxy', undefined as never, 7 as never];
  it('mat4.fromEuler throws RangeError for an order outside the six', () => {
    for (const o of bad.filter((x) => x !== undefined)) expect(() => mat4.fromEuler(new Float32Array(16), 0.1, 0.2, 0.3, o as never),
      String(o)).toThrow(RangeError);
  });
  it('mat4.getEuler throws RangeError for an order outside the six', () => {
    const m = mat4.fromEuler(new Float32Array(16), 0.1, 0.2, 0.3);
    for (const o of bad.filter((x) => x !== undefined)) expect(() => mat4.getEuler([0, 0, 0], m, o as never), String(o)).toThrow(RangeError);
    // also on the general path (extreme scale) and for a zero matrix
    expect(() => mat4.getEuler([0, 0, 0], new Float32Array(16), 'XYZ' as never)).toThrow(RangeError);
  });
  it('quat.fromEuler and quat.toEuler throw RangeError for an order outside the six, zero q included', () => {
    for (const o of bad.filter((x) => x !== undefined)) {
      expect(() => quat.fromEuler(new Float32Array(4), 0.1, 0.2, 0.3, o as never)).toThrow(RangeError);
      expect(() => quat.toEuler([0, 0, 0], [0, 0, 0, 1], o as never)).toThrow(RangeError);
      expect(() => quat.toEuler([0, 0, 0], [0, 0, 0, 0], o as never)).toThrow(RangeError);
    }
  });
  it("the error names the function and says three.js's 'XYZ' is 'xyz'", () => {
    expect(() => mat4.fromEuler(new Float32Array(16), 0, 0, 0, 'XYZ' as never)).toThrow(/^mat4\.fromEuler: .*'XYZ' is 'xyz'.*got 'XYZ'$/);
  });
  it('mat4.fromEuler is the rotation of quat.fromEuler to 1e-15 in all six orders', () => {
    const rng = new Rng(931);
    for (const order of ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'] as const) {
      for (let i = 0; i < 300; i++) {
        const x = rng.range(-4, 4), y = rng.range(-4, 4), z = rng.range(-4, 4);
        const q = quat.fromEuler(new Float64Array(4), x, y, z, order);
        const m = mat4.fromEuler(new Float64Array(16), x, y, z, order), mq = mat4.fromQuat(new Float64Array(16), q);
        for (let k = 0; k < 16; k++) expect(Math.abs(m[k] - mq[k]), `${order} [${k}]`).toBeLessThan(1e-15);
      }
    }
  });
  it('getEuler and toEuler share one gimbal-lock threshold (lock at 5e-9, not at 5e-8)', () => {
    for (const [d, locked] of [[5e-9, true], [5e-8, false]] as const) {
      const b = Math.PI / 2 - d;
      const m = new Float64Array(16);
      mat4.fromEuler(m, 0.3, b, -0.2, 'zyx');
      const q = quat.fromEuler(new Float64Array(4), 0.3, b, -0.2, 'zyx');
      const e1 = mat4.getEuler(new Float64Array(3), m, 'zyx'), e2 = quat.toEuler(new Float64Array(3), q, 'zyx');
      expect(e1[0] === 0, `getEuler at δ = ${d}`).toBe(locked);
      expect(e2[0] === 0, `toEuler at δ = ${d}`).toBe(locked);
    }
    expect(quat.GIMBAL_COS).toBe(1e-8);
  });
});

describe('mat4.relativeToEye (the model matrix with its translation relative to the eye)', () => {
  it('the translation is within 1 float32 ulp of the exact m.t − eye, world coordinates of 10^7 m in Float64Arrays', () => {
    const rng = new Rng(2201);
    const w = new Worst<unknown>();
    const out = new Float32Array(16);
    for (let i = 0; i < 3000; i++) {
      const m = Float64Array.from(rng.affine());
      const eye = new Float64Array(3);
      for (let k = 0; k < 3; k++) {
        eye[k] = rng.range(-1e7, 1e7) + rng.next() * 2 ** -20;
        // the object within 10^-3 … 10^4 m of the eye
        m[12 + k] = eye[k] + rng.logMagnitude(-3, 4) + rng.next() * 2 ** -30;
      }
      mat4.relativeToEye(out, m, eye);
      for (let k = 0; k < 3; k++) w.add(ulpError(out[12 + k], exactDifference(m[12 + k], eye[k])), { m: Array.from(m), eye: Array.from(eye) });
      for (const k of [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 15]) expect(out[k]).toBe(Math.fround(m[k]));
    }
    w.expectAtMost(1, 'translation error, float32 ulps of the exact relative translation');
    report({ module: 'mat4', fn: 'relativeToEye', inputs: '3000 affine Float64Array matrices, eye within 1e7 m of the origin, object 1e-3…1e4 m from it',
      metric: 'float32 ulps of the exact relative translation (exact rational m.t − eye)', worst: w.value, samples: w.count, bound: 1 });
  });

  it('an affine float32 model matrix gives translation(−eye) · m (exact oracle), and out may alias m', () => {
    const rng = new Rng(2202);
    for (let i = 0; i < 500; i++) {
      const m = rng.affine(), eye = rng.vec3(-100, 100);
      const T = mat4.fromTranslation(new Float64Array(16), [-eye[0], -eye[1], -eye[2]]);
      const want = mulMat4(T, m).map(Math.fround);
      expect(Array.from(mat4.relativeToEye(new Float32Array(16), m, eye))).toEqual(want);
      const alias = Float32Array.from(m);
      expect(Array.from(mat4.relativeToEye(alias, alias, eye))).toEqual(want);
    }
  });

  it('keeps sub-millimetre positions near an eye 6.4·10^6 m from the origin, where a float32 model matrix loses 0.25 m', () => {
    const eye = Float64Array.of(6378137.25, 1234.5, -2e3);
    const m = mat4.fromTranslation(new Float64Array(16), [6378137.25 + 3.0001234, 1234.5 - 0.5, -2e3 + 10.0004]);
    const rte = mat4.relativeToEye(new Float32Array(16), m, eye);
    expect(Math.abs(rte[12] - 3.0001234)).toBeLessThan(1e-6);
    expect(Math.abs(rte[14] - 10.0004)).toBeLessThan(1e-6);
    // the naive float32 translation, relative to the eye afterwards in double
    expect(Math.abs(Math.fround(m[12]) - eye[0] - 3.0001234)).toBeGreaterThan(0.1);
  });
});
