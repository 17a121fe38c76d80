import { describe, expect, it } from 'vitest';
import * as vec3 from '../../src/core/vec3.js';
import { Vec3 } from '../../src/core/vec3.js';
import { Rng } from '../../oracle/rng.js';
import { ulpError, ulpErrorOfMagnitude, ulpErrorPerComponent } from '../../oracle/ulp.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { splitError } from '../../oracle/largeworld.js';
import {
  angleExact,
  angleKahan,
  crossExact,
  dotExact,
  lengthOracle,
  logVec3,
  normalizeOracle,
  rotateByQuatOracle,
  standardPairs,
  structuredVectors,
  transformNormalOracle,
  transformPointExact,
  transformQuatExact,
  transformVectorExact,
  triangleNormalExact,
} from '../../oracle/vec3.js';

const F32_MAX = 3.4028234663852886e38;

/**
 * ulpError, extended to references beyond the float32 range: a store that overflowed to the
 * correctly rounded ±Infinity counts 0; a double result counts its relative error in units of 2⁻²³.
 */
function ulps(got: number, want: number): number {
  if (Math.abs(want) > F32_MAX) {
    if (got === Math.fround(want)) return 0;
    return (Math.abs(got - want) / Math.abs(want)) * 2 ** 23;
  }
  return ulpError(got, want);
}

function perComponent(got: ArrayLike<number>, want: ArrayLike<number>): number {
  let w = 0;
  for (let i = 0; i < 3; i++) w = Math.max(w, ulps(got[i], want[i]));
  return w;
}

/** A right-handed OpenGL perspective matrix (fovy 1 rad, aspect 1.5, near 0.1, far 100), from its formula. */
function perspective(): Float32Array {
  const f = 1 / Math.tan(0.5), near = 0.1, far = 100;
  const m = new Float32Array(16);
  m[0] = f / 1.5;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1;
  m[14] = (2 * far * near) / (near - far);
  return m;
}

describe('vec3 elementwise operations', () => {
  it('create, fromValues, clone, set, copy and zero build the vectors they name', () => {
    expect(Array.from(vec3.create())).toEqual([0, 0, 0]);
    expect(vec3.create()).toBeInstanceOf(Float32Array);
    expect(Array.from(vec3.fromValues(1, 2, 3))).toEqual([1, 2, 3]);
    const a = vec3.fromValues(4, 5, 6);
    const c = vec3.clone(a);
    expect(c).not.toBe(a);
    expect(Array.from(c)).toEqual([4, 5, 6]);
    const out = [0, 0, 0];
    expect(vec3.set(out, 7, 8, 9)).toBe(out);
    expect(out).toEqual([7, 8, 9]);
    expect(vec3.copy(out, a)).toEqual([4, 5, 6]);
    expect(vec3.zero(out)).toEqual([0, 0, 0]);
  });

  it('add, sub, multiply, scale, scaleAndAdd, negate, lerp compute in double and store once', () => {
    const rng = new Rng(1);
    const out = new Float32Array(3);
    for (let i = 0; i < 2000; i++) {
      const a = rng.vec3(-100, 100), b = rng.vec3(-100, 100), s = rng.range(-3, 3);
      const f = Math.fround;
      vec3.add(out, a, b);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f(a[k] + b[k])));
      vec3.sub(out, a, b);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f(a[k] - b[k])));
      vec3.multiply(out, a, b);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f(a[k] * b[k])));
      vec3.scale(out, a, s);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f(a[k] * s)));
      vec3.scaleAndAdd(out, a, b, s);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f(a[k] + b[k] * s)));
      vec3.negate(out, a);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => -a[k]));
      vec3.lerp(out, a, b, s);
      expect(Array.from(out)).toEqual([0, 1, 2].map((k) => f((1 - s) * a[k] + s * b[k])));
    }
  });

  it('lerp returns its endpoints exactly at t = 0 and t = 1, also across 20 decades of magnitude', () => {
    const rng = new Rng(2);
    const out = new Float32Array(3);
    for (let i = 0; i < 2000; i++) {
      const a = logVec3(rng, -10, 10), b = logVec3(rng, -10, 10);
      expect(vec3.exactEquals(vec3.lerp(out, a, b, 0), a)).toBe(true);
      expect(vec3.exactEquals(vec3.lerp(out, a, b, 1), b)).toBe(true);
    }
  });

  it('min and max are component-wise and drop a NaN in the first argument', () => {
    expect(vec3.min([0, 0, 0], [1, -2, 3], [-1, 2, 3])).toEqual([-1, -2, 3]);
    expect(vec3.max([0, 0, 0], [1, -2, 3], [-1, 2, 3])).toEqual([1, 2, 3]);
    expect(vec3.min([0, 0, 0], [NaN, 1, 1], [5, 0, 2])).toEqual([5, 0, 1]);
    expect(vec3.max([0, 0, 0], [NaN, 1, 1], [5, 0, 2])).toEqual([5, 1, 2]);
    expect(vec3.min([0, 0, 0], [Infinity, 1, 1], [-Infinity, 0, 2])).toEqual([-Infinity, 0, 1]);
  });

  it('lengthSq, distance and distanceSq agree with their formulas', () => {
    expect(vec3.lengthSq([3, 4, 12])).toBe(169);
    expect(vec3.length([3, 4, 12])).toBe(13);
    expect(vec3.distance([1, 1, 1], [4, 5, 13])).toBe(13);
    expect(vec3.distanceSq([1, 1, 1], [4, 5, 13])).toBe(169);
    expect(vec3.distance([1, 2, 3], [1, 2, 3])).toBe(0);
  });

  it('equals uses |a − b| ≤ 1e-6 · max(1, |a|, |b|) per component; exactEquals uses ===', () => {
    expect(vec3.equals([1, 2, 3], [1 + 9e-7, 2, 3])).toBe(true);
    expect(vec3.equals([1, 2, 3], [1 + 1.1e-6, 2, 3])).toBe(false);
    expect(vec3.equals([1e6, 0, 0], [1e6 + 0.9, 0, 0])).toBe(true);
    expect(vec3.equals([1e6, 0, 0], [1e6 + 1.1, 0, 0])).toBe(false);
    expect(vec3.equals([0, 0, 1e-7], [0, 0, -1e-7])).toBe(true);
    expect(vec3.equals([NaN, 0, 0], [NaN, 0, 0])).toBe(false);
    expect(vec3.exactEquals([0, 1, 2], [-0, 1, 2])).toBe(true);
    expect(vec3.exactEquals([0, 1, 2], [0, 1, 2 + 1e-15])).toBe(false);
  });

  it('every out-taking function gives the same result when out aliases an input', () => {
    const rng = new Rng(3);
    const m = rng.projective();
    const q = rng.quat();
    const fns: [string, (out: Float32Array, a: Float32Array, b: Float32Array) => Float32Array][] = [
      ['add', (o, a, b) => vec3.add(o, a, b)],
      ['sub', (o, a, b) => vec3.sub(o, a, b)],
      ['multiply', (o, a, b) => vec3.multiply(o, a, b)],
      ['min', (o, a, b) => vec3.min(o, a, b)],
      ['max', (o, a, b) => vec3.max(o, a, b)],
      ['scaleAndAdd', (o, a, b) => vec3.scaleAndAdd(o, a, b, 0.7)],
      ['cross', (o, a, b) => vec3.cross(o, a, b)],
      ['lerp', (o, a, b) => vec3.lerp(o, a, b, 0.3)],
      ['normalize', (o, a) => vec3.normalize(o, a)],
      ['negate', (o, a) => vec3.negate(o, a)],
      ['scale', (o, a) => vec3.scale(o, a, 3)],
      ['transformPoint', (o, a) => vec3.transformPoint(o, a, m)],
      ['transformVector', (o, a) => vec3.transformVector(o, a, m)],
      ['transformNormal', (o, a) => vec3.transformNormal(o, a, m)],
      ['transformQuat', (o, a) => vec3.transformQuat(o, a, q)],
      ['triangleNormal', (o, a, b) => vec3.triangleNormal(o, a, b, [0.3, -0.2, 0.9])],
    ];
    for (const [name, f] of fns) {
      const a = rng.vec3(), b = rng.vec3();
      const want = f(new Float32Array(3), a, b);
      const a1 = a.slice(), b1 = b.slice();
      expect(Array.from(f(a1, a1, b1)), `${name}(a, a, b)`).toEqual(Array.from(want));
      const a2 = a.slice(), b2 = b.slice();
      expect(Array.from(f(b2, a2, b2)), `${name}(b, a, b)`).toEqual(Array.from(want));
    }
    const b = new Float32Array(3), c = new Float32Array(3);
    const n = rng.unitVec3();
    vec3.orthonormalBasis(b, c, n);
    const n2 = n.slice(), c2 = new Float32Array(3);
    vec3.orthonormalBasis(n2, c2, n2);
    expect(Array.from(n2)).toEqual(Array.from(b));
  });
});

describe('vec3 accuracy against exact and float64 oracles', () => {
  it('dot is within 1 float32 ulp of the exact dot product (double result)', () => {
    const worst = new Worst<unknown>();
    for (const [a, b] of standardPairs(10)) {
      const got = vec3.dot(a, b);
      worst.add(ulps(got, dotExact(a, b)), [a, b]);
    }
    worst.expectAtMost(1, 'dot');
    report({ module: 'vec3', fn: 'dot', inputs: '10^4 random + structured + near-parallel', metric: 'float32 ulps of the exact value (double result)',
      worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('dot under cancellation (near-perpendicular pairs) errs by at most 2⁻⁵² · Σ|aᵢbᵢ|', () => {
    const rng = new Rng(11);
    const rel = new Worst<unknown>();
    const strict = new Worst<unknown>();
    const t = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const a = rng.unitVec3();
      // b ⟂ a up to float32 rounding: a × random
      vec3.cross(t, a, rng.unitVec3());
      const b = t.slice();
      const want = dotExact(a, b);
      const got = vec3.dot(a, b);
      const sum = Math.abs(a[0] * b[0]) + Math.abs(a[1] * b[1]) + Math.abs(a[2] * b[2]);
      rel.add(Math.abs(got - want) / (sum * 2 ** -52), [a, b]);
      strict.add(ulps(got, want), [a, b]);
    }
    rel.expectAtMost(1, 'dot cancellation');
    report({ module: 'vec3', fn: 'dot', inputs: '10^4 near-perpendicular pairs', metric: 'error / (2^-52 · Σ|a_i b_i|)', worst: rel.value, samples: rel.count,
      bound: 1, note: `strict float32 ulps of the exact value there: ${strict.value.toPrecision(3)}` });
  });

  it('cross is within 1 float32 ulp per component of the exact cross product', () => {
    const worst = new Worst<unknown>();
    const out = new Float32Array(3);
    for (const [a, b] of standardPairs(12)) {
      vec3.cross(out, a, b);
      worst.add(perComponent(out, crossExact(a, b)), [a, b]);
    }
    worst.expectAtMost(1, 'cross');
    report({ module: 'vec3', fn: 'cross', inputs: '10^4 random + structured + near-parallel', metric: 'float32 ulps per component (exact BigInt reference)',
      worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('length is within 1 float32 ulp of the exact length, from 1e-45 to 3.4e38', () => {
    const worst = new Worst<unknown>();
    const rng = new Rng(13);
    const inputs = [...structuredVectors()];
    for (let i = 0; i < 5000; i++) inputs.push(rng.vec3(-1, 1), logVec3(rng, -44, 38));
    for (const a of inputs) {
      const got = vec3.length(a);
      expect(Number.isFinite(got)).toBe(true);
      worst.add(ulps(got, lengthOracle(a)), a);
    }
    worst.expectAtMost(1, 'length');
    report({ module: 'vec3', fn: 'length', inputs: '10^4 random (1e-44..3e38) + structured', metric: 'float32 ulps of the exact value (double result)',
      worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('normalize is within 1 float32 ulp per component and exactly 0 for the zero vector', () => {
    const worst = new Worst<unknown>();
    const rng = new Rng(14);
    const inputs = [...structuredVectors()];
    for (let i = 0; i < 5000; i++) inputs.push(rng.vec3(-1, 1), logVec3(rng, -44, 38));
    const out = new Float32Array(3);
    for (const a of inputs) {
      vec3.normalize(out, a);
      expectNoNaN(out, 'normalize');
      worst.add(ulpErrorPerComponent(out, normalizeOracle(a)), a);
    }
    worst.expectAtMost(1, 'normalize');
    expect(Array.from(vec3.normalize(out, [0, 0, 0]))).toEqual([0, 0, 0]);
    report({ module: 'vec3', fn: 'normalize', inputs: '10^4 random (1e-44..3e38) + structured', metric: 'float32 ulps per component', worst: worst.value,
      samples: worst.count, bound: 1 });
  });

  it('angle is within 1e-15 relative of the exact-product reference and agrees with Kahan’s formula', () => {
    const worst = new Worst<unknown>();
    const kahan = new Worst<unknown>();
    for (const [a, b] of standardPairs(15)) {
      const got = vec3.angle(a, b);
      const want = angleExact(a, b);
      expect(got).toBeGreaterThanOrEqual(0);
      expect(got).toBeLessThanOrEqual(Math.PI);
      worst.add(want === 0 ? (got === 0 ? 0 : Infinity) : Math.abs(got - want) / want, [a, b]);
      kahan.add(Math.abs(got - angleKahan(a, b)), [a, b]);
    }
    worst.expectAtMost(1e-15, 'angle vs exact products');
    kahan.expectAtMost(2e-15, 'angle vs Kahan (absolute)');
    expect(vec3.angle([0, 0, 0], [-1, -1, -1])).toBe(0);
    expect(vec3.angle([-0, -0, -0], [1, 2, 3])).toBe(0);
    report({ module: 'vec3', fn: 'angle', inputs: '10^4 random + structured + near-parallel', metric: 'relative error (radians)', worst: worst.value,
      samples: worst.count, bound: 1e-15, note: `absolute difference from Kahan's 2·atan2(|â−b̂|, |â+b̂|) in double: ${kahan.value.toPrecision(3)} rad` });
  });

  it('transformPoint is within 1 float32 ulp of the exact M·p / w', () => {
    const rng = new Rng(16);
    const worst = new Worst<unknown>();
    const out = new Float32Array(3);
    const P = perspective();
    for (let i = 0; i < 10000; i++) {
      const kind = i % 3;
      const m = kind === 0 ? rng.affine() : kind === 1 ? rng.projective() : P;
      const p = kind === 0 ? rng.vec3(-10, 10) : kind === 1 ? rng.vec3(-1, 1) : Float32Array.of(rng.range(-50, 50), rng.range(-50, 50), -rng.range(0.1, 100));
      vec3.transformPoint(out, p, m);
      expectNoNaN(out, 'transformPoint');
      worst.add(ulpErrorOfMagnitude(out, transformPointExact(p, m)!), [p, m]);
    }
    worst.expectAtMost(1, 'transformPoint');
    report({ module: 'vec3', fn: 'transformPoint', inputs: '10^4 affine / projective / perspective',
      metric: "float32 ulps of the result's magnitude (exact BigInt reference)", worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('transformPoint at w = 0 gives signed infinities and zeros, never NaN', () => {
    const P = perspective();
    const out = new Float32Array(3);
    vec3.transformPoint(out, [1, -2, 0], P);
    expect(Array.from(out)).toEqual([Infinity, -Infinity, -Infinity]);
    vec3.transformPoint(out, [0, 0, 0], P);
    expect(Array.from(out)).toEqual([0, 0, -Infinity]);
    // a matrix whose w is x: the x = 0 plane goes to infinity
    const m = new Float32Array(16);
    m[0] = 1; m[5] = 1; m[10] = 1; m[3] = 1;
    vec3.transformPoint(out, [-0, 0, -3], m);
    expect(Array.from(out)).toEqual([0, 0, -Infinity]);
    expectNoNaN(out, 'w = 0', false);
  });

  it('transformPoint by an affine matrix needs no division (w = 1) and is exact for integer data', () => {
    const m = new Float32Array([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1]);
    expect(Array.from(vec3.transformPoint(new Float32Array(3), [1, 1, 1], m))).toEqual([7, 9, 11]);
  });

  it('transformVector is within 1 float32 ulp of the exact upper-3×3 product', () => {
    const rng = new Rng(17);
    const worst = new Worst<unknown>();
    const out = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const m = i % 2 ? rng.affine() : rng.projective();
      const v = i % 4 < 2 ? rng.vec3(-10, 10) : logVec3(rng, -15, 15);
      vec3.transformVector(out, v, m);
      worst.add(ulpErrorOfMagnitude(out, transformVectorExact(v, m)), [v, m]);
    }
    worst.expectAtMost(1, 'transformVector');
    const t = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]);
    expect(Array.from(vec3.transformVector(out, [1, 2, 3], t))).toEqual([1, 2, 3]);
    report({ module: 'vec3', fn: 'transformVector', inputs: '10^4 affine / projective, uniform and log-magnitude vectors',
      metric: "float32 ulps of the result's magnitude (exact BigInt reference)", worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('transformNormal is the normalized inverse transpose within 1 float32 ulp', () => {
    const rng = new Rng(18);
    const worst = new Worst<unknown>();
    const perp = new Worst<unknown>();
    const out = new Float32Array(3), tOut = new Float32Array(3), t = new Float32Array(3);
    let samples = 0;
    while (samples < 10000) {
      const m = rng.affine();
      // keep the oracle's own error (κ·1e-16) far below float32
      const k0 = [m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10], m[4] * m[9] - m[5] * m[8]];
      if (Math.abs(m[0] * k0[0] + m[1] * k0[1] + m[2] * k0[2]) < 0.05) continue;
      samples++;
      const n = rng.unitVec3();
      vec3.transformNormal(out, n, m);
      expectNoNaN(out, 'transformNormal');
      worst.add(ulpErrorOfMagnitude(out, transformNormalOracle(n, m)!), [n, m]);
      // a tangent t ⟂ n maps to M·t, which the transformed normal must stay perpendicular to
      vec3.normalize(t, vec3.cross(t, n, rng.unitVec3()));
      vec3.normalize(tOut, vec3.transformVector(tOut, t, m));
      perp.add(Math.abs(vec3.dot(out, tOut)), [n, m]);
    }
    worst.expectAtMost(1, 'transformNormal');
    perp.expectAtMost(1e-5, 'transformNormal perpendicularity');
    report({ module: 'vec3', fn: 'transformNormal', inputs: '10^4 random affine (|det| ≥ 0.05), unit normals',
      metric: "float32 ulps of the result's magnitude (float64 Gauss–Jordan inverse transpose)", worst: worst.value, samples: worst.count, bound: 1,
      note: `|n'·(M t)| for tangents t: ${perp.value.toPrecision(3)}` });
  });

  it('transformQuat is within 1 float32 ulp of its formula evaluated exactly, and within 4 of q v q⁻¹', () => {
    const rng = new Rng(19);
    const worst = new Worst<unknown>();
    const rot = new Worst<unknown>();
    const out = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const q = rng.quat();
      const v = i % 2 ? rng.vec3(-10, 10) : logVec3(rng, -15, 15);
      vec3.transformQuat(out, v, q);
      worst.add(ulpErrorOfMagnitude(out, transformQuatExact(v, q)), [v, q]);
      const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
      rot.add(ulpErrorOfMagnitude(out, rotateByQuatOracle(v, q).map((x) => x / n2)), [v, q]);
    }
    worst.expectAtMost(1, 'transformQuat (formula)');
    rot.expectAtMost(4, 'transformQuat (rotation by q/|q|)');
    report({ module: 'vec3', fn: 'transformQuat', inputs: '10^4 random float32 unit quaternions',
      metric: "float32 ulps of the result's magnitude (exact formula)", worst: worst.value, samples: worst.count, bound: 1,
      note: `vs the rotation q v q⁻¹ (|q| ≠ 1 by float32 rounding): ${rot.value.toPrecision(3)} ulps` });
  });

  it('triangleNormal is within 1 float32 ulp of the exact normal and 0 for degenerate triangles', () => {
    const rng = new Rng(20);
    const worst = new Worst<unknown>();
    const out = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const a = rng.vec3(-100, 100);
      const s = Math.pow(10, rng.range(-4, 2));
      const b = Float32Array.of(a[0] + s * rng.range(-1, 1), a[1] + s * rng.range(-1, 1), a[2] + s * rng.range(-1, 1));
      const c = Float32Array.of(a[0] + s * rng.range(-1, 1), a[1] + s * rng.range(-1, 1), a[2] + s * rng.range(-1, 1));
      vec3.triangleNormal(out, a, b, c);
      expectNoNaN(out, 'triangleNormal');
      worst.add(ulpErrorOfMagnitude(out, triangleNormalExact(a, b, c)), [a, b, c]);
    }
    worst.expectAtMost(1, 'triangleNormal');
    expect(Array.from(vec3.triangleNormal(out, [0, 0, 0], [1, 0, 0], [0, 1, 0]))).toEqual([0, 0, 1]);
    expect(Array.from(vec3.triangleNormal(out, [1, 2, 3], [1, 2, 3], [4, 5, 6]))).toEqual([0, 0, 0]);
    expect(Array.from(vec3.triangleNormal(out, [0, 0, 0], [1, 1, 1], [2, 2, 2]))).toEqual([0, 0, 0]);
    report({ module: 'vec3', fn: 'triangleNormal', inputs: '10^4 random triangles, sizes 1e-4..1e2 at offsets up to 100',
      metric: "float32 ulps of the result's magnitude (exact BigInt reference)", worst: worst.value, samples: worst.count, bound: 1 });
  });
});

/**
 * Structured column-major 4×4s built from their formulas: identity, axis turns (incl. π/2 and π, whose
 * float32 cosines are not 0), uniform and mixed 1e±30 scales, mirrors, far translations, a perspective.
 */
function structuredMatrices(): Float32Array[] {
  const out: Float32Array[] = [];
  const diag = (x: number, y: number, z: number) => Float32Array.of(x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1);
  out.push(diag(1, 1, 1));
  for (const t of [0.5, Math.PI / 2, Math.PI, -2]) {
    const c = Math.cos(t), s = Math.sin(t);
    out.push(Float32Array.of(1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1));
    out.push(Float32Array.of(c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1));
    out.push(Float32Array.of(c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1));
  }
  for (const k of [1e-30, 1e-10, 1e10, 1e30]) {
    out.push(diag(k, k, k), diag(k, 1, 1 / k), diag(-k, 1, 1));
    const t = diag(1, 1, 1);
    t[12] = k; t[13] = -k; t[14] = 1;
    out.push(t);
  }
  out.push(perspective());
  return out;
}

describe('vec3 accuracy on structured inputs (axes, zeros, 1e-30, 1e30, denormals, 3e38)', () => {
  it('transformPoint and transformVector are within 1 ulp of exact on structured input', () => {
    const pts = new Worst<unknown>(), vecs = new Worst<unknown>();
    const out = new Float32Array(3);
    let skipped = 0;
    for (const m of structuredMatrices()) {
      for (const v of structuredVectors()) {
        const wp = transformPointExact(v, m);
        vec3.transformPoint(out, v, m);
        expectNoNaN(out, 'transformPoint', false);
        // compare where the exact image is a finite float32 vector (beyond it the store overflows)
        if (wp && Math.max(Math.abs(wp[0]), Math.abs(wp[1]), Math.abs(wp[2])) <= F32_MAX) pts.add(ulpErrorOfMagnitude(out, wp), [v, m]);
        else skipped++;
        const wv = transformVectorExact(v, m);
        vec3.transformVector(out, v, m);
        expectNoNaN(out, 'transformVector', false);
        if (Math.max(Math.abs(wv[0]), Math.abs(wv[1]), Math.abs(wv[2])) <= F32_MAX) vecs.add(ulpErrorOfMagnitude(out, wv), [v, m]);
        else {
          // overflow: each component is the correctly rounded (possibly infinite) value
          for (let k = 0; k < 3; k++) expect(out[k]).toBe(Math.fround(wv[k]));
        }
      }
    }
    expect(pts.count).toBeGreaterThan(500);
    pts.expectAtMost(1, 'transformPoint (structured)');
    vecs.expectAtMost(1, 'transformVector (structured)');
    report({ module: 'vec3', fn: 'transformPoint', inputs: `${pts.count} structured matrix × vector pairs`,
      metric: "float32 ulps of the result's magnitude (exact BigInt reference)", worst: pts.value, samples: pts.count, bound: 1,
      note: `${skipped} pairs whose exact image overflows float32 not measured` });
    report({ module: 'vec3', fn: 'transformVector', inputs: `${vecs.count} structured matrix × vector pairs`,
      metric: "float32 ulps of the result's magnitude (exact BigInt reference)", worst: vecs.value, samples: vecs.count, bound: 1 });
  });

  it('dot, cross, length and normalize are within 1 ulp of exact on structured pairs', () => {
    const vs = structuredVectors();
    const d = new Worst<unknown>(), c = new Worst<unknown>(), l = new Worst<unknown>(), n = new Worst<unknown>();
    const out = new Float32Array(3);
    for (const a of vs) {
      l.add(ulps(vec3.length(a), lengthOracle(a)), a);
      vec3.normalize(out, a);
      expectNoNaN(out, 'normalize');
      n.add(ulpErrorPerComponent(out, normalizeOracle(a)), a);
      for (const b of vs) {
        d.add(ulps(vec3.dot(a, b), dotExact(a, b)), [a, b]);
        vec3.cross(out, a, b);
        expectNoNaN(out, 'cross', false);
        c.add(perComponent(out, crossExact(a, b)), [a, b]);
      }
    }
    d.expectAtMost(1, 'dot (structured)');
    c.expectAtMost(1, 'cross (structured)');
    l.expectAtMost(1, 'length (structured)');
    n.expectAtMost(1, 'normalize (structured)');
  });
});

describe('Vec3 class', () => {
  it('is a Float32Array of length 3 with (0, 0, 0) defaults and x/y/z accessors', () => {
    const v = new Vec3();
    expect(v).toBeInstanceOf(Float32Array);
    expect(v.length).toBe(3);
    expect(Array.from(v)).toEqual([0, 0, 0]);
    const w = new Vec3(1, 2, 3);
    expect([w.x, w.y, w.z]).toEqual([1, 2, 3]);
    w.x = 4; w.y = 5; w.z = 6;
    expect(Array.from(w)).toEqual([4, 5, 6]);
    expect(new Vec3(7).z).toBe(0);
  });

  it('slice, map and subarray return plain Float32Arrays (species)', () => {
    const v = new Vec3(1, 2, 3);
    for (const r of [v.slice(), v.map((x) => 2 * x), v.subarray(1), v.filter(() => true)]) {
      expect(r).toBeInstanceOf(Float32Array);
      expect(r).not.toBeInstanceOf(Vec3);
    }
    expect(Array.from(v.map((x) => 2 * x))).toEqual([2, 4, 6]);
  });

  it('from validates: RangeError for a wrong length, TypeError for non-finite or non-number entries', () => {
    expect(Array.from(Vec3.from([1, 2, 3]))).toEqual([1, 2, 3]);
    expect(Vec3.from(new Float64Array([1, 2, 3]))).toBeInstanceOf(Vec3);
    expect(Array.from(Vec3.from(new Set([4, 5, 6])))).toEqual([4, 5, 6]);
    expect(() => Vec3.from([1, 2, 3, 4])).toThrow(new RangeError('Vec3.from: source must have 3 elements, got 4'));
    expect(() => Vec3.from([1, 2])).toThrow(RangeError);
    expect(() => Vec3.from([1, NaN, 3])).toThrow(new TypeError('Vec3.from: source[1] must be a finite number, got NaN'));
    expect(() => Vec3.from([1, 2, Infinity])).toThrow(TypeError);
    expect(() => Vec3.from([1, '2', 3] as unknown as number[])).toThrow(/source\[1\] must be a finite number, got string/);
    expect(() => Vec3.from(null as unknown as number[])).toThrow(TypeError);
  });

  it('view aliases the memory of a buffer at a byte offset', () => {
    const buf = new Float32Array([9, 1, 2, 3, 8]);
    const v = Vec3.view(buf.buffer, 4);
    expect(v).toBeInstanceOf(Vec3);
    expect(v.length).toBe(3);
    expect(Array.from(v)).toEqual([1, 2, 3]);
    v.normalize();
    expect(buf[0]).toBe(9);
    expect(buf[4]).toBe(8);
    expect(buf[1]).toBe(Math.fround(1 / Math.sqrt(14)));
    buf[3] = 42;
    expect(v.z).toBe(42);
    expect(Array.from(Vec3.view(new ArrayBuffer(12)))).toEqual([0, 0, 0]);
  });

  it('methods forward to the free functions, mutate this and chain', () => {
    const rng = new Rng(21);
    const m = rng.projective(), q = rng.quat();
    const a = rng.vec3(), b = rng.vec3();
    const v = Vec3.from(a);
    const r = v.add(b).scale(2).cross(a).normalize().transformPoint(m).transformVector(m).transformNormal(m).transformQuat(q).lerp(b,
      0.25).sub(a).multiply(b).min(a).max(b).negate().scaleAndAdd(a, 3);
    expect(r).toBe(v);
    const w = new Float32Array(3);
    vec3.add(w, a, b); vec3.scale(w, w, 2); vec3.cross(w, w, a); vec3.normalize(w, w);
    vec3.transformPoint(w, w, m); vec3.transformVector(w, w, m); vec3.transformNormal(w, w, m); vec3.transformQuat(w, w, q);
    vec3.lerp(w, w, b, 0.25); vec3.sub(w, w, a); vec3.multiply(w, w, b); vec3.min(w, w, a); vec3.max(w, w, b);
    vec3.negate(w, w); vec3.scaleAndAdd(w, w, a, 3);
    expect(Array.from(v)).toEqual(Array.from(w));
    expect(v.dot(b)).toBe(vec3.dot(v, b));
    expect(v.angle(b)).toBe(vec3.angle(v, b));
    expect(v.distance(b)).toBe(vec3.distance(v, b));
    expect(v.distanceSq(b)).toBe(vec3.distanceSq(v, b));
    expect(v.len()).toBe(vec3.length(v));
    expect(v.lengthSq()).toBe(vec3.lengthSq(v));
    const c = v.clone();
    expect(c).toBeInstanceOf(Vec3);
    expect(c).not.toBe(v);
    expect(c.exactEquals(v)).toBe(true);
    expect(c.equals(v)).toBe(true);
    expect(Array.from(c.setValues(1, 2, 3))).toEqual([1, 2, 3]);
    expect(Array.from(c.copy(a))).toEqual(Array.from(a));
    expect(Array.from(c.zero())).toEqual([0, 0, 0]);
    c.set([4, 5, 6]);
    expect(Array.from(c)).toEqual([4, 5, 6]);
  });
});

describe('divideByW', () => {
  it('divides by a nonzero w', () => {
    expect(Array.from(vec3.divideByW(new Float64Array(3), 2, -4, 6, 2))).toEqual([1, -2, 3]);
    expect(Array.from(vec3.divideByW([0, 0, 0], 1, -1, 0, -0.5))).toEqual([-2, 2, -0]);
  });
  it('at w = 0 sends nonzero components to ±Infinity with their sign and keeps zeros 0', () => {
    expect(Array.from(vec3.divideByW(new Float32Array(3), 3, -1e-40, 0, 0))).toEqual([Infinity, -Infinity, 0]);
    expect(Array.from(vec3.divideByW([9, 9, 9], -0, 0, 5, -0))).toEqual([0, 0, Infinity]);
  });
  it('is the rule transformPoint applies at w = 0, bit for bit', () => {
    const rng = new Rng(911);
    for (let i = 0; i < 1000; i++) {
      const m = Float32Array.from({ length: 16 }, () => (rng.next() < 0.3 ? 0 : rng.range(-2, 2)));
      const p = Float32Array.from({ length: 3 }, () => (rng.next() < 0.3 ? 0 : rng.range(-2, 2)));
      m[3] = m[7] = m[11] = m[15] = 0;
      const x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
      const y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
      const z = m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14];
      expect(vec3.transformPoint(new Float64Array(3), p, m)).toEqual(vec3.divideByW(new Float64Array(3), x, y, z, 0));
    }
  });
});

describe('vec3.splitHighLow (a double as a float32 high/low pair)', () => {
  /** A double with a full 53-bit significand, magnitude 10^lo … 10^hi, random sign. */
  function fullDouble(rng: Rng, lo: number, hi: number): number {
    const m = 1 + rng.next() + rng.next() * 2 ** -32;
    return (rng.next() < 0.5 ? -1 : 1) * m * Math.pow(10, rng.range(lo, hi));
  }

  it('high + low, added in double, is within 2^-48·|v| of v (exact rational oracle), high = fround(v)', () => {
    const rng = new Rng(2001);
    const w = new Worst<number>();
    const hi = new Float32Array(3), lo = new Float32Array(3);
    for (let i = 0; i < 8000; i++) {
      const v = [fullDouble(rng, -30, 30), fullDouble(rng, 6, 8), fullDouble(rng, -3, 3)];
      vec3.splitHighLow(hi, lo, v);
      for (let k = 0; k < 3; k++) {
        expect(hi[k]).toBe(Math.fround(v[k]));
        w.add(splitError(v[k], hi[k], lo[k]) / Math.abs(v[k]), v[k]);
      }
    }
    w.expectAtMost(2 ** -48, 'relative error of high + low');
    report({ module: 'vec3', fn: 'splitHighLow', inputs: '24000 doubles with 53-bit significands, |v| 1e-30…1e30',
      metric: '|high + low − v| / |v|, exact (high + low added in double)', worst: w.value, samples: w.count, bound: 2 ** -48 });
  });

  it('exact when v is a float32 (low = 0) or has at most 48 significant bits', () => {
    const rng = new Rng(2002);
    const hi = new Float64Array(3), lo = new Float64Array(3);
    for (let i = 0; i < 2000; i++) {
      const f = Array.from(rng.vec3(-1e7, 1e7));
      vec3.splitHighLow(hi, lo, f);
      expect(Array.from(hi)).toEqual(f);
      expect(Array.from(lo)).toEqual([0, 0, 0]);
      // 48 significant bits: an integer below 2^48, scaled by a power of two
      const v = [0, 1, 2].map(() => (Math.floor(rng.next() * 2 ** 24) * 2 ** 24 + Math.floor(rng.next() * 2 ** 24)) * 2 ** (rng.int(80) - 60));
      vec3.splitHighLow(hi, lo, v);
      for (let k = 0; k < 3; k++) expect(hi[k] + lo[k]).toBe(v[k]);
    }
  });

  it('edges: beyond float32 → (±Infinity, 0); ±Infinity → (±Infinity, 0); NaN → (NaN, 0); subnormals within 2^-150', () => {
    const hi = new Float64Array(3), lo = new Float64Array(3);
    vec3.splitHighLow(hi, lo, [1e39, -1e300, 3.4028235677973366e38]);
    expect(Array.from(hi)).toEqual([Infinity, -Infinity, Infinity]);
    expect(Array.from(lo)).toEqual([0, 0, 0]);
    vec3.splitHighLow(hi, lo, [Infinity, -Infinity, NaN]);
    expect(Array.from(hi)).toEqual([Infinity, -Infinity, NaN]);
    expect(Array.from(lo)).toEqual([0, 0, 0]);
    // the largest float32 plus a remainder stays finite
    const big = 3.4028234663852886e38 + 1e30;
    vec3.splitHighLow(hi, lo, [big, -big, 0]);
    expect(hi[0]).toBe(3.4028234663852886e38);
    expect(splitError(big, hi[0], lo[0])).toBeLessThanOrEqual(2 ** -48 * big);
    const rng = new Rng(2003);
    for (let i = 0; i < 5000; i++) {
      const v = [rng.logMagnitude(-47, -30), rng.logMagnitude(-320, -38), rng.logMagnitude(-38, -36)];
      vec3.splitHighLow(hi, lo, v);
      for (let k = 0; k < 3; k++) {
        expect(Number.isNaN(hi[k]) || Number.isNaN(lo[k])).toBe(false);
        expect(splitError(v[k], hi[k], lo[k]), `v = ${v[k]}`).toBeLessThanOrEqual(Math.max(2 ** -48 * Math.abs(v[k]), 2 ** -150));
      }
    }
  });

  it('rounds into Float64Array outputs too, and outHigh may be v itself', () => {
    const v = Float64Array.of(6378137.123456789, -0.1, 1 / 3);
    const want = [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];
    const lo = new Float64Array(3);
    expect(vec3.splitHighLow(v, lo, v)).toBe(v);
    expect(Array.from(v)).toEqual(want);
    for (let k = 0; k < 3; k++) expect(lo[k]).toBe(Math.fround(lo[k]));
    expect(lo[0]).toBe(Math.fround(6378137.123456789 - want[0]));
  });
});
