import { describe, expect, it } from 'vitest';
import { mat4 as glMat4, quat as glQuat } from 'gl-matrix';
import * as mat4 from '../../src/core/mat4.js';
import type { EulerOrder } from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/mat.js';
import { structuredVectors } from '../../oracle/vec3.js';

const N = 10000;
const ORDERS: EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];

function randomMat4(rng: Rng): Float32Array {
  const m = new Float32Array(16);
  const kind = rng.int(3);
  for (let i = 0; i < 16; i++) m[i] = kind === 0 ? rng.range(-1, 1) : kind === 1 ? rng.logMagnitude(-3, 3) : rng.range(-100, 100);
  return m;
}

/** Identity, zeros, axis rotations, tiny and huge scales, translations. */
function structured(): Float32Array[] {
  const out: Float32Array[] = [mat4.create(), new Float32Array(16)];
  for (const t of [0, 0.5, Math.PI / 2, Math.PI, -2]) {
    out.push(mat4.fromRotationX(new Float32Array(16), t), mat4.fromRotationY(new Float32Array(16), t), mat4.fromRotationZ(new Float32Array(16), t));
  }
  for (const s of [1e-30, 1e30, 1e-10, 1e10]) {
    out.push(mat4.fromScaling(new Float32Array(16), [s, s, s]), mat4.fromScaling(new Float32Array(16), [s, 1, 1 / s]));
    out.push(mat4.fromTranslation(new Float32Array(16), [s, -s, 1]));
  }
  return out;
}

/** Runs `n` random + structured inputs through both, worst error in ulps of the result's magnitude. */
function agree(fn: string, gen: (rng: Rng, i: number) => unknown[], ours: (out: Float32Array, ...args: any[]) => unknown,
  theirs: (out: Float32Array, ...args: any[]) => unknown, bound: number, seed: number, inputs = '10^4 random + structured'): Worst {
  const rng = new Rng(seed);
  const worst = new Worst();
  const o = new Float32Array(16), t = new Float32Array(16);
  const s = structured();
  for (let i = 0; i < N + s.length; i++) {
    const args = i < s.length ? gen(rng, i).map((a) => (a instanceof Float32Array && a.length === 16 ? s[i] : a)) : gen(rng, i);
    ours(o, ...args);
    theirs(t, ...args);
    expectNoNaN(o, fn, false);
    worst.add(ulpErrorOfMagnitude(o, t), args);
  }
  worst.expectAtMost(bound, `${fn} vs gl-matrix`);
  report({ module: 'mat4', fn, inputs, metric: 'float32 ulps of the result magnitude vs gl-matrix 3.4.4', worst: worst.value, samples: worst.count, bound });
  return worst;
}

describe('mat4 agrees with gl-matrix 3.4.4', () => {
  it('create, identity, clone, copy, fromValues, set are identical', () => {
    expect(Array.from(mat4.create())).toEqual(Array.from(glMat4.create()));
    expect(Array.from(mat4.identity(new Float32Array(16)))).toEqual(Array.from(glMat4.identity(new Float32Array(16))));
    const rng = new Rng(1);
    for (let i = 0; i < 100; i++) {
      const a = randomMat4(rng);
      expect(mat4.clone(a)).toEqual(glMat4.clone(a));
      expect(mat4.copy(new Float32Array(16), a)).toEqual(glMat4.copy(new Float32Array(16), a));
      const v = Array.from(a) as Parameters<typeof mat4.fromValues>;
      expect(mat4.fromValues(...v)).toEqual(glMat4.fromValues(...v));
      expect(mat4.set(new Float32Array(16), ...v)).toEqual(glMat4.set(new Float32Array(16), ...v));
    }
  });

  it('equals and exactEquals give the same booleans (10^4 perturbed pairs)', () => {
    const rng = new Rng(2);
    for (let i = 0; i < N; i++) {
      const a = randomMat4(rng);
      const b = a.slice();
      const k = rng.int(16);
      b[k] = a[k] * (1 + rng.logMagnitude(-9, -4)) + (rng.next() < 0.5 ? rng.logMagnitude(-9, -4) : 0);
      expect(mat4.equals(a, b)).toBe(glMat4.equals(a, b));
      expect(mat4.exactEquals(a, b)).toBe(glMat4.exactEquals(a, b));
    }
  });

  it('multiply and transpose are bit-identical (same expression)', () => {
    const rng = new Rng(3);
    const o = new Float32Array(16), t = new Float32Array(16);
    const s = structured();
    let differ = 0;
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : randomMat4(rng), b = randomMat4(rng);
      mat4.multiply(o, a, b);
      glMat4.multiply(t, a, b);
      expectNoNaN(o, 'multiply', false); // Object.is counts NaN = NaN as agreement: rule it out
      for (let k = 0; k < 16; k++) if (!Object.is(o[k], t[k])) differ++;
      mat4.transpose(o, a);
      glMat4.transpose(t, a);
      expectNoNaN(o, 'transpose', false);
      for (let k = 0; k < 16; k++) if (!Object.is(o[k], t[k])) differ++;
    }
    expect(differ).toBe(0);
    report({ module: 'mat4', fn: 'multiply', inputs: '10^4 random + structured', metric: 'bit-identical to gl-matrix 3.4.4', worst: 0,
      samples: N + s.length, bound: 0 });
  });

  it('invert agrees within 1 ulp of magnitude wherever both invert', () => {
    const rng = new Rng(4);
    const worst = new Worst();
    const o = new Float32Array(16), t = new Float32Array(16);
    const s = structured();
    let oursNull = 0;
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : randomMat4(rng);
      const r1 = mat4.invert(o, a), r2 = glMat4.invert(t, a);
      if (r1 === null) {
        oursNull++;
        continue;
      }
      expect(r2).not.toBeNull();
      worst.add(ulpErrorOfMagnitude(o, t), a);
    }
    worst.expectAtMost(1, 'invert vs gl-matrix');
    expect(oursNull).toBeLessThan(20);
    report({ module: 'mat4', fn: 'invert', inputs: '10^4 random + structured (1e±30 scales)', metric: 'float32 ulps of magnitude vs gl-matrix 3.4.4',
      worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('determinant agrees to 1e-15 relative to the product of column norms', () => {
    const rng = new Rng(5);
    for (let i = 0; i < N; i++) {
      const a = randomMat4(rng);
      let h = 1;
      for (let c = 0; c < 4; c++) h *= Math.hypot(a[c * 4], a[c * 4 + 1], a[c * 4 + 2], a[c * 4 + 3]);
      expect(Math.abs(mat4.determinant(a) - glMat4.determinant(a))).toBeLessThanOrEqual(1e-15 * h);
    }
  });

  it('translate, scale, rotate, rotateX/Y/Z agree within 2 ulps', () => {
    agree('translate', (r) => [randomMat4(r), r.vec3(-10, 10)], mat4.translate, glMat4.translate, 2, 11);
    agree('scale', (r) => [randomMat4(r), r.vec3(-10, 10)], mat4.scale, glMat4.scale, 0, 12);
    agree('rotate', (r) => [randomMat4(r), r.vec3(), r.range(-7, 7)], mat4.rotate, (o, a, axis, t) => glMat4.rotate(o, a, t, axis), 2, 13);
    agree('rotateX', (r) => [randomMat4(r), r.range(-7, 7)], mat4.rotateX, glMat4.rotateX, 1, 14);
    agree('rotateY', (r) => [randomMat4(r), r.range(-7, 7)], mat4.rotateY, glMat4.rotateY, 1, 15);
    agree('rotateZ', (r) => [randomMat4(r), r.range(-7, 7)], mat4.rotateZ, glMat4.rotateZ, 1, 16);
  });

  it('fromTranslation, fromScaling, fromRotationX/Y/Z, fromAxisAngle (fromRotation), fromQuat agree', () => {
    agree('fromTranslation', (r) => [r.vec3(-100, 100)], mat4.fromTranslation, glMat4.fromTranslation, 0, 21);
    agree('fromScaling', (r) => [r.vec3(-100, 100)], mat4.fromScaling, glMat4.fromScaling, 0, 22);
    agree('fromRotationX', (r) => [r.range(-7, 7)], mat4.fromRotationX, glMat4.fromXRotation, 0, 23);
    agree('fromRotationY', (r) => [r.range(-7, 7)], mat4.fromRotationY, glMat4.fromYRotation, 0, 24);
    agree('fromRotationZ', (r) => [r.range(-7, 7)], mat4.fromRotationZ, glMat4.fromZRotation, 0, 25);
    agree('fromAxisAngle', (r) => [r.unitVec3(), r.range(-7, 7)], mat4.fromAxisAngle, (o, axis, t) => glMat4.fromRotation(o, t, axis), 2, 26);
    agree('fromQuat', (r) => [r.quat()], mat4.fromQuat, glMat4.fromQuat, 2, 27);
    agree('fromRotationTranslationScale', (r) => [r.quat(), r.vec3(-10, 10), r.vec3(-5, 5)], mat4.fromRotationTranslationScale,
      glMat4.fromRotationTranslationScale, 2, 28);
  });

  it('fromEuler (radians) agrees with gl-matrix quat.fromEuler (degrees) → fromQuat in all six orders', () => {
    for (const order of ORDERS) {
      const deg = 180 / Math.PI;
      agree(`fromEuler`, (r) => [r.range(-4, 4), r.range(-4, 4), r.range(-4, 4)],
        (o, x, y, z) => mat4.fromEuler(o, x, y, z, order),
        (o, x, y, z) => glMat4.fromQuat(o, glQuat.fromEuler(new Float64Array(4) as unknown as glQuat, x * deg, y * deg, z * deg, order as never)),
        2, 30 + order.charCodeAt(0) + order.charCodeAt(2), `10^4 random angles, order ${order}`);
    }
  });

  it('getTranslation and getScaling agree', () => {
    const rng = new Rng(41);
    for (let i = 0; i < N; i++) {
      const a = randomMat4(rng);
      expect(Array.from(mat4.getTranslation(new Float32Array(3), a))).toEqual(Array.from(glMat4.getTranslation(new Float32Array(3), a)));
      const s1 = mat4.getScaling(new Float32Array(3), a), s2 = glMat4.getScaling(new Float32Array(3), a);
      expect(ulpErrorOfMagnitude(s1, s2)).toBeLessThanOrEqual(1);
    }
  });

  it('perspective, perspectiveZO (finite and infinite far), ortho and orthoZO agree within 1 ulp', () => {
    const gen = (r: Rng, i: number) => [r.range(0.1, 3), r.range(0.3, 3), r.range(0.01, 1), i % 3 === 0 ? Infinity : r.range(2, 1e4)];
    agree('perspective', gen, mat4.perspective, glMat4.perspective, 1, 51);
    agree('perspectiveZO', gen, mat4.perspectiveZO, glMat4.perspectiveZO, 1, 52);
    const genO = (r: Rng) => {
      const l = r.range(-10, 0), b = r.range(-10, 0), n = r.range(-5, 5);
      return [l, l + r.range(0.1, 20), b, b + r.range(0.1, 20), n, n + r.range(0.1, 100)];
    };
    agree('ortho', genO, mat4.ortho, glMat4.ortho, 1, 53);
    agree('orthoZO', genO, mat4.orthoZO, glMat4.orthoZO, 1, 54);
  });

  it('lookAt agrees within 2 ulps when up is well away from the view direction', () => {
    agree('lookAt', (r) => {
      for (;;) {
        const eye = r.vec3(-10, 10), target = r.vec3(-10, 10), up = r.unitVec3();
        const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
        const fl = Math.hypot(...f);
        const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
        if (fl > 1e-2 && sin > 1e-2) return [eye, target, up];
      }
    }, mat4.lookAt, glMat4.lookAt, 2, 61, '10^4 random, angle(up, view) > 0.01');
  });

  it('decompose and getRotation agree (as rotations) under uniform positive scale', () => {
    const rng = new Rng(71);
    const worst = new Worst();
    const q1 = new Float32Array(4), q2 = new Float32Array(4), t1 = new Float32Array(3), t2 = new Float32Array(3),
      s1 = new Float32Array(3), s2 = new Float32Array(3);
    for (let i = 0; i < N; i++) {
      const s = Math.abs(rng.logMagnitude(-3, 3));
      const m = mat4.fromRotationTranslationScale(new Float32Array(16), rng.quat(), rng.vec3(-10, 10), [s, s, s]);
      mat4.decompose(q1, t1, s1, m);
      glMat4.decompose(q2, t2, s2, m);
      worst.add(O.quatAngle(q1, q2), m);
      expect(t1).toEqual(t2);
      expect(ulpErrorOfMagnitude(s1, s2)).toBeLessThanOrEqual(1);
      expect(O.quatAngle(mat4.getRotation(q1, m), glMat4.getRotation(q2, m))).toBeLessThan(1e-6);
    }
    worst.expectAtMost(1e-6, 'decompose rotation vs gl-matrix (uniform scale)');
    report({ module: 'mat4', fn: 'decompose', inputs: '10^4 T·R·S with uniform scale 1e-3..1e3',
      metric: 'rotation angle (rad) between our and gl-matrix quaternions', worst: worst.value, samples: worst.count, bound: 1e-6 });
  });
});

describe('where gl-matrix 3.4.4 is wrong, mat4 follows the oracle', () => {
  it('decompose/getRotation under non-uniform scale give the true rotation (gl-matrix does not)', () => {
    // the documented case: a 90° Z turn with scale (2, 3, 4)
    const qz = [0, 0, Math.SQRT1_2, Math.SQRT1_2];
    const m = mat4.fromRotationTranslationScale(new Float32Array(16), qz, [0, 0, 0], [2, 3, 4]);
    const gq = glMat4.getRotation(new Float32Array(4), m);
    expect(Math.hypot(...gq)).toBeGreaterThan(1.03);
    const q = new Float32Array(4), t = new Float32Array(3), s = new Float32Array(3);
    mat4.decompose(q, t, s, m);
    expect(O.quatAngle(q, qz)).toBeLessThan(1e-6);
    expect(Array.from(s).map((x) => +x.toFixed(6))).toEqual([2, 3, 4]);

    const rng = new Rng(81);
    const ours = new Worst(), theirs = new Worst();
    for (let i = 0; i < N; i++) {
      const tq = rng.quat();
      const sc = [0, 1, 2].map(() => Math.abs(rng.logMagnitude(-1, 1)));
      const mm = Float32Array.from(O.colMajorOf(O.affineRows(O.quatRows(tq).map((row) => row.map((v, j) => v * sc[j])))));
      ours.add(O.quatAngle(mat4.getRotation(q, mm), tq), mm);
      const g = glMat4.getRotation(new Float32Array(4), mm) as Float32Array;
      const gl = Math.hypot(...g);
      theirs.add(O.quatAngle(g.map((x) => x / gl), tq), mm);
    }
    ours.expectAtMost(1e-6, 'getRotation under non-uniform scale');
    expect(theirs.value).toBeGreaterThan(0.1);
    report({ module: 'mat4', fn: 'getRotation', inputs: '10^4 R·S, non-uniform scale 0.1..10', metric: 'rotation angle error (rad) vs the true rotation',
      worst: ours.value, samples: ours.count, bound: 1e-6,
      peer: { name: 'gl-matrix 3.4.4', worst: theirs.value, note: 'normalized quaternion; divides by the wrong axis scale' } });
  });

  it('lookAt with up parallel to the view: gl-matrix has a zero row, ours is orthonormal', () => {
    const eye = [0, 5, 0], target = [0, 0, 0], up = [0, 1, 0];
    const g = glMat4.lookAt(new Float32Array(16), eye, target, up);
    expect([g[0], g[4], g[8]]).toEqual([0, 0, 0]);
    const m = mat4.lookAt(new Float32Array(16), eye, target, up);
    expectNoNaN(m, 'lookAt');
    const R = O.linearPart(O.rowsOf(m, 4));
    expect(O.orthoError(R)).toBeLessThan(1e-7);
    // forward is exactly the view direction
    expect([m[2] + 0, m[6] + 0, m[10] + 0]).toEqual([0, 1, 0]);
  });

  it('lookAt with eye == target: gl-matrix returns the identity (drops the translation), ours keeps −eye', () => {
    const eye = [1, 2, 3];
    expect(Array.from(glMat4.lookAt(new Float32Array(16), eye, eye, [0, 1, 0]))).toEqual(Array.from(mat4.create()));
    const m = mat4.lookAt(new Float32Array(16), eye, eye, [0, 1, 0]);
    expect([m[12], m[13], m[14]]).toEqual([-1, -2, -3]);
  });

  it('invert of a numerically singular matrix: gl-matrix returns huge values, ours returns null', () => {
    const rng = new Rng(91);
    let glHuge = 0;
    for (let i = 0; i < 1000; i++) {
      // column 3 = column 0 + column 1, rounded to float32: singular up to rounding
      const m = randomMat4(rng);
      for (let r = 0; r < 4; r++) m[12 + r] = m[r] + m[4 + r];
      const out = new Float32Array(16).fill(7);
      const g = glMat4.invert(new Float32Array(16), m);
      if (g !== null) {
        const resid = O.maxAbsDiff(O.mul(O.rowsOf(m, 4), O.rowsOf(g, 4)), O.identityRows(4));
        if (resid > 1e-2 || !Number.isFinite(resid)) glHuge++;
      }
      expect(mat4.invert(out, m)).toBeNull();
      expect(out.every((x) => x === 7)).toBe(true);
    }
    expect(glHuge).toBeGreaterThan(500);
  });
});

/** Quaternions that break naive code: identity, its negation, axis quarter and half turns, tiny components. */
function structuredQuats(): Float32Array[] {
  const out: Float32Array[] = [Float32Array.of(0, 0, 0, 1), Float32Array.of(0, 0, 0, -1), Float32Array.of(0.5, 0.5, 0.5, 0.5),
    Float32Array.of(-0.5, 0.5, -0.5, 0.5)];
  for (let k = 0; k < 3; k++) {
    for (const rad of [Math.PI / 2, Math.PI, -Math.PI / 2, 1e-7, 1e-30]) {
      const q = Float32Array.of(0, 0, 0, Math.cos(rad / 2));
      q[k] = Math.sin(rad / 2);
      out.push(q);
    }
  }
  out.push(Float32Array.of(1e-30, -1e-30, 1e-30, 1), Float32Array.of(1e-30, 1, 0, 1e-30));
  return out;
}

/** The six signed axes, the diagonal and a unit vector with a 1e-30 component. */
const UNIT_AXES: Float32Array[] = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [Math.SQRT1_2, Math.SQRT1_2, 0],
  [1, 1e-30, 0]].map((v) => Float32Array.from(v));
const ANGLES = [0, -0, 1e-30, -1e-30, 1e-7, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, 2 * Math.PI, 100];

/** Counts inputs on which ours exceeds `bound` ulps of gl-matrix’s magnitude (NaN counts as a failure). */
function agreeOn(fn: string, inputs: unknown[][], ours: (out: Float32Array, ...args: any[]) => unknown,
  theirs: (out: Float32Array, ...args: any[]) => unknown, bound: number): Worst {
  const worst = new Worst();
  const o = new Float32Array(16), t = new Float32Array(16);
  for (const args of inputs) {
    ours(o, ...args);
    theirs(t, ...args);
    expectNoNaN(o, `${fn} ${JSON.stringify(args, (_, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float32Array) : v))}`, false);
    worst.add(ulpErrorOfMagnitude(o, t), args);
  }
  worst.expectAtMost(bound, `${fn} vs gl-matrix on structured inputs`);
  report({ module: 'mat4', fn, inputs: `${inputs.length} structured (axes, zeros, 1e-30, 1e30, 3e38, half turns)`,
    metric: 'float32 ulps of the result magnitude vs gl-matrix 3.4.4', worst: worst.value, samples: worst.count, bound });
  return worst;
}

describe('mat4 agrees with gl-matrix 3.4.4 on structured inputs (axes, zeros, 1e-30, 1e30)', () => {
  const vecs = structuredVectors();
  const mats = structured();
  const quats = structuredQuats();

  it('fromTranslation, fromScaling exact; translate, scale within 2 ulps (structured)', () => {
    agreeOn('fromTranslation', vecs.map((v) => [v]), mat4.fromTranslation, glMat4.fromTranslation, 0);
    agreeOn('fromScaling', vecs.map((v) => [v]), mat4.fromScaling, glMat4.fromScaling, 0);
    const mv = mats.flatMap((m) => vecs.map((v) => [m, v]));
    agreeOn('translate', mv, mat4.translate, glMat4.translate, 2);
    agreeOn('scale', mv, mat4.scale, glMat4.scale, 0);
  });

  it('fromAxisAngle, rotate and fromRotationX/Y/Z on the signed axes at structured angles', () => {
    agreeOn('fromAxisAngle', UNIT_AXES.flatMap((a) => ANGLES.map((t) => [a, t])), mat4.fromAxisAngle, (o, axis, t) => glMat4.fromRotation(o, t, axis), 2);
    agreeOn('rotate', mats.flatMap((m) => UNIT_AXES.flatMap((a) => ANGLES.map((t) => [m, a, t]))), mat4.rotate,
      (o, m, axis, t) => glMat4.rotate(o, m, t, axis), 2);
    agreeOn('fromRotationX', ANGLES.map((t) => [t]), mat4.fromRotationX, glMat4.fromXRotation, 0);
    agreeOn('fromRotationY', ANGLES.map((t) => [t]), mat4.fromRotationY, glMat4.fromYRotation, 0);
    agreeOn('fromRotationZ', ANGLES.map((t) => [t]), mat4.fromRotationZ, glMat4.fromZRotation, 0);
    const ma = mats.flatMap((m) => ANGLES.map((t) => [m, t]));
    agreeOn('rotateX', ma, mat4.rotateX, glMat4.rotateX, 1);
    agreeOn('rotateY', ma, mat4.rotateY, glMat4.rotateY, 1);
    agreeOn('rotateZ', ma, mat4.rotateZ, glMat4.rotateZ, 1);
    // the documented difference: a zero axis is the identity for us, null (out untouched) for gl-matrix
    expect(glMat4.fromRotation(new Float32Array(16), 1, [0, 0, 0])).toBeNull();
    expect(Array.from(mat4.fromAxisAngle(new Float32Array(16), [0, 0, 0], 1))).toEqual(Array.from(mat4.create()));
  });

  it('fromQuat and fromRotationTranslationScale on structured quaternions', () => {
    agreeOn('fromQuat', quats.map((q) => [q]), mat4.fromQuat, glMat4.fromQuat, 2);
    agreeOn('fromRotationTranslationScale', quats.flatMap((q) => vecs.map((v, i) => [q, v, vecs[(i * 7) % vecs.length]])), mat4.fromRotationTranslationScale,
      glMat4.fromRotationTranslationScale, 2);
  });

  it('fromEuler at 0, ±1e-30, 1e-7, ±π/2 (gimbal lock), ±π in all six orders', () => {
    const deg = 180 / Math.PI;
    const triples: number[][] = [];
    for (const x of ANGLES) for (const y of ANGLES) for (const z of ANGLES) triples.push([x, y, z]);
    for (const order of ORDERS) {
      agreeOn(`fromEuler`, triples, (o, x, y, z) => mat4.fromEuler(o, x, y, z, order),
        (o, x, y, z) => glMat4.fromQuat(o, glQuat.fromEuler(new Float64Array(4) as unknown as glQuat, x * deg, y * deg, z * deg, order as never)), 2);
    }
  });

  it('determinant, equals, transpose, getTranslation, getScaling on structured matrices', () => {
    for (const a of mats) {
      for (const b of mats) {
        expect(mat4.equals(a, b)).toBe(glMat4.equals(a, b));
        expect(mat4.exactEquals(a, b)).toBe(glMat4.exactEquals(a, b));
      }
      let h = 1;
      for (let c = 0; c < 4; c++) h *= Math.hypot(a[c * 4], a[c * 4 + 1], a[c * 4 + 2], a[c * 4 + 3]);
      const d = mat4.determinant(a);
      expect(Number.isNaN(d)).toBe(false);
      expect(Math.abs(d - glMat4.determinant(a))).toBeLessThanOrEqual(1e-15 * h);
      expect(Array.from(mat4.transpose(new Float32Array(16), a))).toEqual(Array.from(glMat4.transpose(new Float32Array(16), a)));
      expect(Array.from(mat4.getTranslation(new Float32Array(3), a))).toEqual(Array.from(glMat4.getTranslation(new Float32Array(3), a)));
      const s1 = mat4.getScaling(new Float32Array(3), a);
      expectNoNaN(s1, 'getScaling');
      expect(ulpErrorOfMagnitude(s1, glMat4.getScaling(new Float32Array(3), a))).toBeLessThanOrEqual(1);
    }
  });

  it('decompose and getRotation agree on structured T·R·S; ours is finite on the zero matrix', () => {
    const worst = new Worst();
    const q1 = new Float32Array(4), q2 = new Float32Array(4), t1 = new Float32Array(3), t2 = new Float32Array(3),
      s1 = new Float32Array(3), s2 = new Float32Array(3);
    for (const q of quats) {
      for (const s of [1e-30, 1e-10, 1, 1e10, 1e30]) {
        for (const v of vecs) {
          const m = mat4.fromRotationTranslationScale(new Float32Array(16), q, v, [s, s, s]);
          mat4.decompose(q1, t1, s1, m);
          glMat4.decompose(q2, t2, s2, m);
          expectNoNaN(q1, 'decompose');
          worst.add(O.quatAngle(q1, q2), m);
          expect(Array.from(t1)).toEqual(Array.from(t2));
          expect(ulpErrorOfMagnitude(s1, s2)).toBeLessThanOrEqual(1);
          worst.add(O.quatAngle(mat4.getRotation(q1, m), glMat4.getRotation(q2, m)), m);
        }
      }
    }
    worst.expectAtMost(1e-6, 'decompose rotation vs gl-matrix (structured)');
    mat4.decompose(q1, t1, s1, new Float32Array(16));
    expectNoNaN(q1, 'decompose(0)');
    glMat4.decompose(q2, t2, s2, new Float32Array(16));
    expect(Array.from(q2).some(Number.isNaN)).toBe(true);
  });

  it('perspective, perspectiveZO and ortho with extreme planes (near 1e-30, far 1e30 and Infinity)', () => {
    const per: number[][] = [];
    for (const fovy of [1e-7, 0.5, Math.PI / 2, 3]) for (const aspect of [1e-6, 1, 1e6]) for (const [n, f] of [[1e-30, 1], [1e-30, 1e30], [0.1, Infinity],
      [1, 1e30], [1e-10, 1e-9]]) per.push([fovy, aspect, n, f]);
    agreeOn('perspective', per, mat4.perspective, glMat4.perspective, 1);
    agreeOn('perspectiveZO', per, mat4.perspectiveZO, glMat4.perspectiveZO, 1);
    const box: number[][] = [];
    for (const s of [1e-30, 1, 1e30]) for (const off of [0, 1e-30, 1e30]) box.push([-s + off, s + off, -2 * s, 2 * s, 0, s]);
    agreeOn('ortho', box, mat4.ortho, glMat4.ortho, 1);
    agreeOn('orthoZO', box, mat4.orthoZO, glMat4.orthoZO, 1);
  });

  it('lookAt along the axes and diagonals, from the origin, 1e-30 and 1e30 eyes', () => {
    const inputs: unknown[][] = [];
    for (const eye of vecs) {
      const m = Math.max(1, Math.abs(eye[0]), Math.abs(eye[1]), Math.abs(eye[2]));
      if (m > 1e31) continue;
      for (const dir of UNIT_AXES) {
        const target = Float32Array.of(eye[0] + 10 * m * dir[0], eye[1] + 10 * m * dir[1], eye[2] + 10 * m * dir[2]);
        for (const up of UNIT_AXES) {
          const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
          const fl = Math.hypot(f[0], f[1], f[2]);
          const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
          if (fl > 0 && sin > 1e-2) inputs.push([eye, target, up]);
        }
      }
    }
    expect(inputs.length).toBeGreaterThan(500);
    agreeOn('lookAt', inputs, mat4.lookAt, glMat4.lookAt, 2);
  });

  it('invertAffine agrees with gl-matrix invert within 1 ulp; multiplyAffine is its multiply', () => {
    const rng = new Rng(501);
    const worst = new Worst();
    const o = new Float32Array(16), t = new Float32Array(16);
    const affine = (m: Float32Array) => { m[3] = m[7] = m[11] = 0; m[15] = 1; return m; };
    const s = mats.filter((m) => m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1);
    let differ = 0, nulls = 0;
    for (let i = 0; i < N + s.length; i++) {
      const a = i < s.length ? s[i] : affine(randomMat4(rng)), b = affine(randomMat4(rng));
      mat4.multiplyAffine(o, a, b);
      glMat4.multiply(t, a, b);
      for (let k = 0; k < 16; k++) if (!(o[k] === t[k])) differ++;
      if (mat4.invertAffine(o, a) === null) {
        nulls++;
        continue;
      }
      expect(glMat4.invert(t, a)).not.toBeNull();
      expectNoNaN(o, 'invertAffine', false);
      worst.add(ulpErrorOfMagnitude(o, t), a);
    }
    expect(differ).toBe(0);
    expect(nulls).toBeLessThan(20);
    worst.expectAtMost(1, 'invertAffine vs gl-matrix invert');
    report({ module: 'mat4', fn: 'invertAffine', inputs: '10^4 random affine + structured', metric: 'float32 ulps of magnitude vs gl-matrix 3.4.4 invert',
      worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('create, clone, copy, fromValues and set are identical on 10^4 random and the structured matrices', () => {
    const rng = new Rng(502);
    for (let i = 0; i < N + mats.length; i++) {
      const a = i < mats.length ? mats[i] : randomMat4(rng);
      const v = Array.from(a) as Parameters<typeof mat4.fromValues>;
      expect(Array.from(mat4.clone(a))).toEqual(Array.from(glMat4.clone(a)));
      expect(Array.from(mat4.copy(new Float32Array(16), a))).toEqual(Array.from(glMat4.copy(new Float32Array(16), a)));
      expect(Array.from(mat4.fromValues(...v))).toEqual(Array.from(glMat4.fromValues(...v)));
      expect(Array.from(mat4.set(new Float32Array(16), ...v))).toEqual(Array.from(glMat4.set(new Float32Array(16), ...v)));
    }
  });
});
