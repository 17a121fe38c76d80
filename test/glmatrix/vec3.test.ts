/**
 * Agreement of raymath's vec3 with gl-matrix 3.4.4, function by function: exact where both
 * evaluate the same expression, within 2 float32 ulps of the result's magnitude elsewhere, and
 * against an oracle where gl-matrix is wrong (its behaviour is asserted too, so the documented
 * difference stays true).
 */
import { describe, expect, it } from 'vitest';
import { mat3 as glMat3, mat4 as glMat4, vec3 as glVec3 } from 'gl-matrix';
import * as vec3 from '../../src/core/vec3.js';
import { Rng } from '../../oracle/rng.js';
import { ulpError, ulpErrorOfMagnitude, ulpF32 } from '../../oracle/ulp.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { angleExact, homogeneousExact, logVec3, nearParallelPairs, standardPairs, structuredVectors, triangleNormalExact } from '../../oracle/vec3.js';

type V = Float32Array;
const PAIRS = standardPairs(101);

/** Same bits, except that +0 and −0 count as equal (=== semantics) and NaN equals NaN. */
function same(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  for (let i = 0; i < a.length; i++) if (!(a[i] === b[i] || (Number.isNaN(a[i]) && Number.isNaN(b[i])))) return false;
  return a.length === b.length;
}

/** Counts inputs where raymath and gl-matrix differ in any bit (=== semantics). */
function expectIdentical(name: string, ours: (out: V, a: V, b: V) => ArrayLike<number> | number | boolean,
  theirs: (out: V, a: V, b: V) => ArrayLike<number> | number | boolean): void {
  let differ = 0, count = 0, nans = 0;
  let first: unknown, firstNaN: unknown;
  const o1 = new Float32Array(3), o2 = new Float32Array(3);
  for (const [a, b] of PAIRS) {
    const r1 = ours(o1, a, b), r2 = theirs(o2, a, b);
    count++;
    // agreeing on NaN is not agreement: the inputs are finite, so a NaN result is a failure
    const hasNaN = typeof r1 === 'object' ? Array.prototype.some.call(r1, (x: number) => Number.isNaN(x)) : Number.isNaN(r1);
    if (hasNaN) {
      nans++;
      firstNaN ??= [Array.from(a), Array.from(b)];
    }
    const eq = typeof r1 === 'object' ? same(r1, r2 as ArrayLike<number>) : r1 === r2 || (Number.isNaN(r1) && Number.isNaN(r2));
    if (!eq) {
      differ++;
      first ??= [Array.from(a), Array.from(b), r1, r2];
    }
  }
  expect(nans, `${name}: NaN on ${nans} of ${count} finite inputs, first ${JSON.stringify(firstNaN)}`).toBe(0);
  expect(differ, `${name}: ${differ} of ${count} differ, first ${JSON.stringify(first)}`).toBe(0);
  report({ module: 'vec3', fn: name, inputs: `${count} random + structured + near-parallel`, metric: 'bitwise agreement with gl-matrix', worst: 0,
    samples: count, bound: 0, peer: { name: 'gl-matrix 3.4.4', worst: 0, note: 'identical' } });
}

describe('vec3 agrees bit for bit with gl-matrix where both evaluate the same expression', () => {
  it('create, fromValues, clone, set, copy, zero', () => {
    expect(same(vec3.create(), glVec3.create())).toBe(true);
    // every first element of the standard set: 10^4 random, the structured vectors, near-parallel ones
    for (const [a] of PAIRS) {
      expect(same(vec3.fromValues(a[0], a[1], a[2]), glVec3.fromValues(a[0], a[1], a[2]))).toBe(true);
      expect(same(vec3.clone(a), glVec3.clone(a))).toBe(true);
      expect(same(vec3.set(new Float32Array(3), a[0], a[1], a[2]), glVec3.set(new Float32Array(3), a[0], a[1], a[2]))).toBe(true);
      expect(same(vec3.copy(new Float32Array(3), a), glVec3.copy(new Float32Array(3), a))).toBe(true);
    }
    expect(same(vec3.zero(new Float32Array([1, 2, 3])), glVec3.zero(new Float32Array([1, 2, 3])))).toBe(true);
  });

  it('add, sub, multiply, scale, scaleAndAdd, negate', () => {
    expectIdentical('add', (o, a, b) => vec3.add(o, a, b), (o, a, b) => glVec3.add(o, a, b));
    expectIdentical('sub', (o, a, b) => vec3.sub(o, a, b), (o, a, b) => glVec3.subtract(o, a, b));
    expectIdentical('multiply', (o, a, b) => vec3.multiply(o, a, b), (o, a, b) => glVec3.multiply(o, a, b));
    expectIdentical('scale', (o, a, b) => vec3.scale(o, a, b[0]), (o, a, b) => glVec3.scale(o, a, b[0]));
    expectIdentical('scaleAndAdd', (o, a, b) => vec3.scaleAndAdd(o, a, b, 0.3), (o, a, b) => glVec3.scaleAndAdd(o, a, b, 0.3));
    expectIdentical('negate', (o, a) => vec3.negate(o, a), (o, a) => glVec3.negate(o, a));
  });

  it('min and max (=== semantics: gl-matrix’s Math.min may return −0 where the ternary returns +0)', () => {
    expectIdentical('min', (o, a, b) => vec3.min(o, a, b), (o, a, b) => glVec3.min(o, a, b));
    expectIdentical('max', (o, a, b) => vec3.max(o, a, b), (o, a, b) => glVec3.max(o, a, b));
    // the one documented difference: a NaN in the first argument
    expect(Array.from(vec3.min([0, 0, 0], [NaN, 1, 1], [2, 2, 2]))).toEqual([2, 1, 1]);
    expect(Number.isNaN(glVec3.min([0, 0, 0], [NaN, 1, 1], [2, 2, 2])[0])).toBe(true);
  });

  it('dot, cross, length, lengthSq, distance, distanceSq, normalize', () => {
    expectIdentical('dot', (_, a, b) => vec3.dot(a, b), (_, a, b) => glVec3.dot(a, b));
    expectIdentical('cross', (o, a, b) => vec3.cross(o, a, b), (o, a, b) => glVec3.cross(o, a, b));
    expectIdentical('length', (_, a) => vec3.length(a), (_, a) => glVec3.length(a));
    expectIdentical('lengthSq', (_, a) => vec3.lengthSq(a), (_, a) => glVec3.squaredLength(a));
    expectIdentical('distance', (_, a, b) => vec3.distance(a, b), (_, a, b) => glVec3.distance(a, b));
    expectIdentical('distanceSq', (_, a, b) => vec3.distanceSq(a, b), (_, a, b) => glVec3.squaredDistance(a, b));
    expectIdentical('normalize', (o, a) => vec3.normalize(o, a), (o, a) => glVec3.normalize(o, a));
  });

  it('equals and exactEquals give the same verdicts, also on pairs 0.5e-6 … 2e-6 apart', () => {
    expectIdentical('equals', (_, a, b) => vec3.equals(a, b), (_, a, b) => glVec3.equals(a, b));
    expectIdentical('exactEquals', (_, a, b) => vec3.exactEquals(a, b), (_, a, b) => glVec3.exactEquals(a, b));
    const rng = new Rng(102);
    let trues = 0;
    for (let i = 0; i < 10000; i++) {
      const a = logVec3(rng, -3, 3);
      const b = Float32Array.from(a, (x) => x + (rng.next() < 0.5 ? -1 : 1) * rng.range(0.5e-6, 2e-6) * Math.max(1, Math.abs(x)));
      const r = vec3.equals(a, b);
      expect(r).toBe(glVec3.equals(a, b));
      if (r) trues++;
    }
    expect(trues).toBeGreaterThan(100);
    expect(trues).toBeLessThan(9900);
  });

  it('transformQuat (v + w·t + q × t with t = 2 q × v)', () => {
    const rng = new Rng(103);
    const qs = Array.from({ length: 64 }, () => rng.quat());
    qs.push(Float32Array.of(0, 0, 0, 1), Float32Array.of(1, 0, 0, 0), Float32Array.of(0, Math.SQRT1_2, 0, Math.SQRT1_2));
    let k = 0;
    expectIdentical('transformQuat', (o, a) => vec3.transformQuat(o, a, qs[k % qs.length]), (o, a) => glVec3.transformQuat(o, a, qs[k++ % qs.length]));
  });

  it('transformVector equals transformMat3 of mat3.fromMat4', () => {
    const rng = new Rng(104);
    const ms = Array.from({ length: 64 }, (_, i) => (i % 2 ? rng.affine() : rng.projective()));
    const m3s = ms.map((m) => glMat3.fromMat4(new Float32Array(9), m));
    let k = 0, j = 0;
    expectIdentical('transformVector', (o, a) => vec3.transformVector(o, a, ms[k++ % 64]), (o, a) => glVec3.transformMat3(o, a, m3s[j++ % 64]));
  });

  it('transformPoint equals transformMat4 whenever w ≠ 0', () => {
    const rng = new Rng(105);
    const ms = Array.from({ length: 64 }, (_, i) => (i % 2 ? rng.affine() : rng.projective()));
    ms.push(glMat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100) as Float32Array, glMat4.create() as Float32Array);
    let k = 0, j = 0;
    expectIdentical(
      'transformPoint',
      (o, a) => vec3.transformPoint(o, a, ms[k++ % ms.length]),
      (o, a) => {
        const m = ms[j++ % ms.length];
        const w = m[3] * a[0] + m[7] * a[1] + m[11] * a[2] + m[15];
        // w = 0 is the documented difference, tested below
        return w === 0 ? vec3.transformPoint(o, a, m) : glVec3.transformMat4(o, a, m);
      },
    );
  });
});

describe('vec3 agrees with gl-matrix within 2 float32 ulps where the expressions differ', () => {
  it('lerp: (1 − t)·a + t·b against gl-matrix’s a + t·(b − a)', () => {
    const rng = new Rng(106);
    const worst = new Worst<unknown>();
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    for (const [a, b] of PAIRS) {
      const t = rng.range(-0.5, 1.5);
      vec3.lerp(o1, a, b, t);
      glVec3.lerp(o2, a, b, t);
      expectNoNaN(o1, 'lerp', false);
      // in ulps of the inputs' magnitude, the scale both forms' rounding is relative to
      let err = 0;
      for (let i = 0; i < 3; i++) {
        if (o1[i] === o2[i]) continue;
        const m = Math.max(Math.abs(a[i]), Math.abs(b[i]));
        err = Math.max(err, Math.abs(o1[i] - o2[i]) / ulpF32(m));
      }
      worst.add(err, [a, b, t]);
    }
    worst.expectAtMost(2, 'lerp vs gl-matrix');
    report({ module: 'vec3', fn: 'lerp', inputs: `${worst.count} random + structured, t in [-0.5, 1.5)`, metric: "float32 ulps of the inputs' magnitude",
      worst: worst.value, samples: worst.count, bound: 2, peer: { name: 'gl-matrix 3.4.4', worst: worst.value, note: 'a + t(b - a)' } });
  });

  it('angle away from 0 and π (where acos is well conditioned)', () => {
    const worst = new Worst<unknown>();
    let n = 0;
    const rng = new Rng(111);
    const extra: [V, V][] = Array.from({ length: 2000 }, () => [rng.vec3(-1, 1), logVec3(rng, -5, 5)]);
    for (const [a, b] of [...PAIRS, ...extra]) {
      const want = angleExact(a, b);
      if (!(want > 1e-3 && want < Math.PI - 1e-3)) continue;
      n++;
      worst.add(ulpError(vec3.angle(a, b), glVec3.angle(a, b)), [a, b]);
    }
    expect(n).toBeGreaterThan(10000);
    worst.expectAtMost(2, 'angle vs gl-matrix');
    report({ module: 'vec3', fn: 'angle', inputs: `${n} random pairs with 1e-3 < θ < π − 1e-3`, metric: 'float32 ulps of the result', worst: worst.value,
      samples: worst.count, bound: 2, peer: { name: 'gl-matrix 3.4.4', worst: worst.value } });
  });

  it('transformNormal against mat3.normalFromMat4 + transformMat3 + normalize for affine matrices', () => {
    const rng = new Rng(107);
    const worst = new Worst<unknown>();
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    const nm = new Float64Array(9);
    let samples = 0;
    while (samples < 10000) {
      const m = rng.affine();
      if (Math.abs(glMat4.determinant(m)) < 0.05) continue;
      samples++;
      const n = samples % 2 ? rng.unitVec3() : logVec3(rng, -10, 10);
      vec3.transformNormal(o1, n, m);
      glMat3.normalFromMat4(nm, m);
      glVec3.normalize(o2, glVec3.transformMat3(new Float64Array(3), n, nm));
      worst.add(ulpErrorOfMagnitude(o1, o2), [n, m]);
    }
    worst.expectAtMost(2, 'transformNormal vs gl-matrix');
    report({ module: 'vec3', fn: 'transformNormal', inputs: '10^4 random affine (|det| ≥ 0.05)', metric: "float32 ulps of the result's magnitude",
      worst: worst.value, samples: worst.count, bound: 2, peer: { name: 'gl-matrix 3.4.4 (normalFromMat4 in double)', worst: worst.value } });
  });

  it('triangleNormal against gl-matrix’s sub, cross and normalize', () => {
    const rng = new Rng(108);
    const agree = new Worst<unknown>(), ours = new Worst<unknown>(), glF32 = new Worst<unknown>();
    const o1 = new Float32Array(3), o2 = new Float32Array(3), o3 = new Float32Array(3);
    const u = new Float64Array(3), v = new Float64Array(3), n = new Float64Array(3);
    const u32 = new Float32Array(3), v32 = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const a = rng.vec3(-10, 10), b = rng.vec3(-10, 10), c = rng.vec3(-10, 10);
      vec3.triangleNormal(o1, a, b, c);
      glVec3.normalize(o2, glVec3.cross(n, glVec3.subtract(u, b, a), glVec3.subtract(v, c, a)));
      agree.add(ulpErrorOfMagnitude(o1, o2), [a, b, c]);
      const want = triangleNormalExact(a, b, c);
      ours.add(ulpErrorOfMagnitude(o1, want), [a, b, c]);
      glVec3.normalize(o3, glVec3.cross(o3, glVec3.subtract(u32, b, a), glVec3.subtract(v32, c, a)));
      glF32.add(ulpErrorOfMagnitude(o3, want), [a, b, c]);
    }
    agree.expectAtMost(2, 'triangleNormal vs gl-matrix (double temporaries)');
    ours.expectAtMost(1, 'triangleNormal vs exact');
    expect(glF32.value).toBeGreaterThan(2);
    report({ module: 'vec3', fn: 'triangleNormal', inputs: '10^4 random triangles in [-10, 10)³',
      metric: "float32 ulps of the result's magnitude (exact reference)", worst: ours.value, samples: ours.count, bound: 1,
      peer: { name: 'gl-matrix sub/cross/normalize, Float32Array temporaries', worst: glF32.value },
      note: `agreement with the same gl-matrix chain on Float64Array temporaries: ${agree.value.toPrecision(3)} ulps` });
  });
});

describe('where gl-matrix is wrong, raymath follows the oracle (and gl-matrix’s behaviour is pinned)', () => {
  it('transformMat4 treats w = 0 as w = 1; transformPoint sends the point to infinity', () => {
    const P = glMat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100) as Float32Array;
    const rng = new Rng(109);
    for (let i = 0; i < 1000; i++) {
      const p = Float32Array.of(rng.range(-5, 5), rng.range(-5, 5), 0);
      const h = homogeneousExact(p, P);
      expect(h[3]).toBe(0);
      const gl = glVec3.transformMat4(new Float32Array(3), p, P);
      // gl-matrix: the undivided homogeneous (x, y, z)
      expect(Array.from(gl)).toEqual(h.slice(0, 3).map(Math.fround));
      const ours = vec3.transformPoint(new Float32Array(3), p, P);
      for (let k = 0; k < 3; k++) expect(ours[k]).toBe(h[k] === 0 ? 0 : h[k] > 0 ? Infinity : -Infinity);
      expectNoNaN(ours, 'w = 0', false);
    }
    // gl-matrix is discontinuous at w = 0: w = 2^-100 gives 2^100·(x, y, z)
    const m = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2 ** -100]);
    expect(glVec3.transformMat4(new Float32Array(3), [1, 0, 0], m)[0]).toBe(2 ** 100);
    expect(vec3.transformPoint(new Float32Array(3), [1, 0, 0], m)[0]).toBe(2 ** 100);
    m[15] = 0;
    expect(glVec3.transformMat4(new Float32Array(3), [1, 0, 0], m)[0]).toBe(1);
    expect(vec3.transformPoint(new Float32Array(3), [1, 0, 0], m)[0]).toBe(Infinity);
  });

  it('angle near 0 and π: gl-matrix’s acos loses all digits, raymath’s atan2 keeps them', () => {
    const ours = new Worst<unknown>(), theirs = new Worst<unknown>();
    const rng = new Rng(110);
    for (const [a, b] of nearParallelPairs(rng, 10000)) {
      const want = angleExact(a, b);
      const scale = want < 1 ? want : 1; // relative near 0, absolute near π
      if (want === 0) continue;
      ours.add(Math.abs(vec3.angle(a, b) - want) / scale, [a, b]);
      theirs.add(Math.abs(glVec3.angle(a, b) - want) / scale, [a, b]);
    }
    ours.expectAtMost(1e-15, 'raymath angle near 0/π');
    expect(theirs.value).toBeGreaterThan(0.1);
    // an angle of 2^-30 rad between float32 vectors: gl-matrix says 0
    const a = Float32Array.of(1, 0, 0), b = Float32Array.of(1, 2 ** -30, 0);
    expect(glVec3.angle(a, b)).toBe(0);
    expect(vec3.angle(a, b)).toBe(Math.atan(2 ** -30));
    report({ module: 'vec3', fn: 'angle', inputs: '10^4 near-parallel / antiparallel float32 pairs', metric: 'relative error near 0, absolute near π (radians)',
      worst: ours.value, samples: ours.count, bound: 1e-15, peer: { name: 'gl-matrix 3.4.4 (acos)', worst: theirs.value } });
  });

  it('transformNormal gives the flattened surface’s normal where normalFromMat4 is null', () => {
    const m = glMat4.fromScaling(new Float32Array(16), [0, 1, 1]) as Float32Array;
    expect(glMat3.normalFromMat4(new Float32Array(9), m)).toBeNull();
    const out = vec3.transformNormal(new Float32Array(3), [0.6, 0.8, 0], m);
    expect(Array.from(out, (x) => x + 0)).toEqual([1, 0, 0]);
  });

  it('normalize and cross of the structured vectors never give NaN in either library', () => {
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    for (const a of structuredVectors()) {
      expectNoNaN(vec3.normalize(o1, a), 'raymath normalize');
      expectNoNaN(glVec3.normalize(o2, a), 'gl-matrix normalize');
    }
  });
});

describe('vec3 transforms agree with gl-matrix on structured matrices (axis turns, 1e±30 scales, mirrors, translations)', () => {
  function structuredMatrices(): V[] {
    const out: V[] = [glMat4.create() as V];
    for (const t of [0.5, Math.PI / 2, Math.PI, -2]) {
      out.push(glMat4.fromXRotation(new Float32Array(16), t) as V, glMat4.fromYRotation(new Float32Array(16), t) as V,
        glMat4.fromZRotation(new Float32Array(16), t) as V);
    }
    for (const s of [1e-30, 1e30, 1e-10, 1e10]) {
      out.push(glMat4.fromScaling(new Float32Array(16), [s, s, s]) as V, glMat4.fromScaling(new Float32Array(16), [s, 1, 1 / s]) as V,
        glMat4.fromScaling(new Float32Array(16), [-s, 1, 1]) as V);
      out.push(glMat4.fromTranslation(new Float32Array(16), [s, -s, 1]) as V);
    }
    return out;
  }
  const ms = structuredMatrices();
  const vs = structuredVectors();

  it('transformPoint and transformVector are bit-identical to transformMat4/Mat3 (structured)', () => {
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    let differ = 0, n = 0;
    for (const m of ms) {
      const m3 = glMat3.fromMat4(new Float32Array(9), m);
      for (const v of vs) {
        vec3.transformPoint(o1, v, m);
        glVec3.transformMat4(o2, v, m);
        expectNoNaN(o1, 'transformPoint', false);
        if (!same(o1, o2)) differ++;
        vec3.transformVector(o1, v, m);
        glVec3.transformMat3(o2, v, m3);
        expectNoNaN(o1, 'transformVector', false);
        if (!same(o1, o2)) differ++;
        n++;
      }
    }
    expect(n).toBe(ms.length * vs.length);
    expect(differ).toBe(0);
  });

  it('transformNormal is within 2 ulps of gl-matrix’s normal pipeline (structured)', () => {
    const worst = new Worst<unknown>();
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    const nm = new Float64Array(9);
    for (const m of ms) {
      glMat3.normalFromMat4(nm, m);
      for (const v of vs) {
        vec3.transformNormal(o1, v, m);
        expectNoNaN(o1, 'transformNormal');
        glVec3.normalize(o2, glVec3.transformMat3(new Float64Array(3), v, nm));
        worst.add(ulpErrorOfMagnitude(o1, o2), [v, m]);
      }
    }
    worst.expectAtMost(2, 'transformNormal vs gl-matrix (structured)');
  });

  it('triangleNormal is within 2 ulps of gl-matrix sub/cross/normalize on structured triangles', () => {
    const worst = new Worst<unknown>();
    const o1 = new Float32Array(3), o2 = new Float32Array(3);
    const u = new Float64Array(3), w = new Float64Array(3), n = new Float64Array(3);
    let count = 0;
    for (const a of vs) for (let j = 0; j < vs.length; j++) {
      const b = vs[j], c = vs[(j * 7 + 3) % vs.length];
      vec3.triangleNormal(o1, a, b, c);
      expectNoNaN(o1, 'triangleNormal');
      glVec3.normalize(o2, glVec3.cross(n, glVec3.subtract(u, b, a), glVec3.subtract(w, c, a)));
      worst.add(ulpErrorOfMagnitude(o1, o2), [a, b, c]);
      count++;
    }
    expect(count).toBe(vs.length * vs.length);
    worst.expectAtMost(2, 'triangleNormal vs gl-matrix (structured)');
  });
});
