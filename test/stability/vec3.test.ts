/**
 * Where vec3 methods fail: the orthonormal basis near n = −z, normalization at the ends of the
 * float32 range, normals under non-uniform, mirroring and flattening scales, sliver triangles,
 * and angles near 0 and π.
 */
import { describe, expect, it } from 'vitest';
import * as vec3 from '../../src/core/vec3.js';
import * as mat3 from '../../src/core/mat3.js';
import * as mat4 from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { ulpErrorOfMagnitude, ulpErrorPerComponent } from '../../oracle/ulp.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import {
  angleExact,
  directionError,
  frisvadBasis,
  nearParallelPairs,
  normalizeOracle,
  orthonormalityError,
  transformNormalOracle,
  triangleNormalExact,
} from '../../oracle/vec3.js';

const f = Math.fround;

/** Column-major 4×4 with the upper 3×3 given by rows. */
function mat4FromRows3(r: number[][]): Float32Array {
  const m = new Float32Array(16);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m[4 * j + i] = r[i][j];
  m[15] = 1;
  return m;
}

const scaling = (x: number, y: number, z: number) => mat4FromRows3([[x, 0, 0], [0, y, 0], [0, 0, z]]);

/** Components as plain numbers with −0 read as 0 (toEqual tells them apart). */
const plain = (v: ArrayLike<number>) => Array.from(v, (x) => x + 0);

/** A float32 unit vector from double components (rounded once). */
const unitF32 = (x: number, y: number, z: number) => Float32Array.from(normalizeOracle([x, y, z]));

describe('orthonormalBasis (Duff et al. 2017)', () => {
  const b = new Float32Array(3), c = new Float32Array(3);

  it('gives exact axes, with +0 (not −0) components, for the six signed axes', () => {
    const cases: [number[], number[], number[]][] = [
      [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
      [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
      [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
      [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
      [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
      [[0, 0, -1], [1, 0, 0], [0, -1, 0]],
    ];
    for (const [n, wantB, wantC] of cases) {
      vec3.orthonormalBasis(b, c, n);
      // toEqual distinguishes +0 from −0
      expect(Array.from(b), `b for ${n}`).toEqual(wantB);
      expect(Array.from(c), `c for ${n}`).toEqual(wantC);
      expect(orthonormalityError(n, b, c)).toBe(0);
    }
  });

  it("is orthonormal to 1.2e-7 and right-handed at pbrt's bad vectors, where Frisvad's method is off by more than 0.2", () => {
    const bad = [Float32Array.of(0.00038527316, 0.00038460016, -0.99999988079), Float32Array.of(-0.00019813581, -0.00008946839, -0.99999988079)];
    const duff = new Worst<unknown>(), fris = new Worst<unknown>();
    for (const n of bad) {
      vec3.orthonormalBasis(b, c, n);
      expectNoNaN(b, 'b');
      expectNoNaN(c, 'c');
      duff.add(orthonormalityError(n, b, c), n);
      const [fb, fc] = frisvadBasis(n);
      fris.add(orthonormalityError(n, Float32Array.from(fb), Float32Array.from(fc)), n);
    }
    duff.expectAtMost(1.2e-7, 'Duff at pbrt vectors');
    expect(fris.value).toBeGreaterThan(0.2);
    report({ module: 'vec3', fn: 'orthonormalBasis', inputs: "pbrt-v4's two bad vectors near -z",
      metric: 'max deviation from orthonormality (float32-stored b, c)', worst: duff.value, samples: duff.count, bound: 1.2e-7,
      peer: { name: 'Frisvad 2012 (double arithmetic)', worst: fris.value } });
  });

  it("is orthonormal to 1.2e-7 on a disc around n = −z, where Frisvad's method fails", () => {
    const rng = new Rng(31);
    const duff = new Worst<unknown>(), fris = new Worst<unknown>();
    for (let i = 0; i < 20000; i++) {
      const r = Math.pow(10, rng.range(-8, -1)), phi = rng.range(0, 2 * Math.PI);
      const n = unitF32(r * Math.cos(phi), r * Math.sin(phi), -1);
      vec3.orthonormalBasis(b, c, n);
      duff.add(orthonormalityError(n, b, c), n);
      const [fb, fc] = frisvadBasis(n);
      fris.add(orthonormalityError(n, Float32Array.from(fb), Float32Array.from(fc)), n);
    }
    duff.expectAtMost(1.2e-7, 'Duff near -z');
    expect(fris.value).toBeGreaterThan(0.5);
    report({ module: 'vec3', fn: 'orthonormalBasis', inputs: '2·10^4 directions within 0.1 rad of -z (float32)',
      metric: 'max deviation from orthonormality (float32-stored b, c)', worst: duff.value, samples: duff.count, bound: 1.2e-7,
      peer: { name: 'Frisvad 2012 (double arithmetic)', worst: fris.value } });
  });

  it('is orthonormal to 1.2e-7, right-handed and NaN-free over 10^5 random directions and the z = 0 circle', () => {
    const rng = new Rng(32);
    const duff = new Worst<unknown>();
    for (let i = 0; i < 100000; i++) {
      const n = rng.unitVec3();
      vec3.orthonormalBasis(b, c, n);
      expectNoNaN(b, 'b');
      expectNoNaN(c, 'c');
      duff.add(orthonormalityError(n, b, c), n);
    }
    for (let i = 0; i < 2000; i++) {
      const phi = rng.range(0, 2 * Math.PI);
      const n = unitF32(Math.cos(phi), Math.sin(phi), i % 2 ? 0 : -0);
      vec3.orthonormalBasis(b, c, n);
      expectNoNaN(b, 'b');
      expectNoNaN(c, 'c');
      duff.add(orthonormalityError(n, b, c), n);
    }
    duff.expectAtMost(1.2e-7, 'Duff random');
    report({ module: 'vec3', fn: 'orthonormalBasis', inputs: '10^5 random directions + z = ±0 circle (float32)',
      metric: 'max deviation from orthonormality (float32-stored b, c)', worst: duff.value, samples: duff.count, bound: 1.2e-7 });
  });
});

describe('normalize at the ends of the float32 range', () => {
  it('is within 1 float32 ulp at denormals, 1e-30 and near float32 max', () => {
    const out = new Float32Array(3);
    const worst = new Worst<unknown>();
    const inputs = [
      [1e-40, 0, 0], [1e-40, 1e-40, 1e-40], [-1e-40, 2e-40, 3e-40], [1e-45, 0, 0], [1e-45, 1e-45, 0],
      [1e-30, 0, 0], [1e-30, 2e-30, -3e-30], [1e-30, 1e-38, 0],
      [3e38, 0, 0], [3e38, 3e38, 3e38], [-3e38, 1e38, 2e38], [3.4028234663852886e38, -3.4028234663852886e38, 3.4028234663852886e38],
    ].map((v) => Float32Array.from(v));
    let float32Fails = 0;
    for (const a of inputs) {
      vec3.normalize(out, a);
      expectNoNaN(out, 'normalize');
      worst.add(ulpErrorPerComponent(out, normalizeOracle(a)), a);
      expect(Math.abs(vec3.length(out) - 1)).toBeLessThan(2e-7);
      // the same formula in float32 arithmetic underflows or overflows |a|²
      const l2 = f(f(f(a[0] * a[0]) + f(a[1] * a[1])) + f(a[2] * a[2]));
      if (!(l2 > 0 && l2 < Infinity)) float32Fails++;
    }
    worst.expectAtMost(1, 'normalize at range ends');
    expect(float32Fails).toBeGreaterThanOrEqual(10);
    expect(Array.from(vec3.normalize(out, [1e-40, 0, 0]))).toEqual([1, 0, 0]);
    expect(Array.from(vec3.normalize(out, [3e38, 0, 0]))).toEqual([1, 0, 0]);
    report({ module: 'vec3', fn: 'normalize', inputs: 'denormal 1e-40, 1e-30, 3e38 (float32 |a|² under/overflows)', metric: 'float32 ulps per component',
      worst: worst.value, samples: worst.count, bound: 1, note: `float32 arithmetic under/overflows |a|² on ${float32Fails} of ${inputs.length}` });
  });
});

describe('transformNormal under non-uniform, mirroring and flattening scales', () => {
  const out = new Float32Array(3);

  it('scale (4, 1, 1): matches the inverse transpose (a vector transform is off by 1 rad)', () => {
    const m = scaling(4, 1, 1);
    const rng = new Rng(41);
    const worst = new Worst<unknown>();
    const naive = new Worst<unknown>();
    const v = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const n = rng.unitVec3();
      vec3.transformNormal(out, n, m);
      const want = transformNormalOracle(n, m)!;
      worst.add(ulpErrorOfMagnitude(out, want), n);
      vec3.normalize(v, vec3.transformVector(v, n, m));
      naive.add(directionError(v, want), n);
    }
    worst.expectAtMost(1, 'scale (4,1,1)');
    expect(naive.value).toBeGreaterThan(1);
    vec3.transformNormal(out, [Math.SQRT1_2, Math.SQRT1_2, 0], m);
    expect(ulpErrorOfMagnitude(out, [1 / Math.sqrt(17), 4 / Math.sqrt(17), 0])).toBeLessThanOrEqual(0.5);
    report({ module: 'vec3', fn: 'transformNormal', inputs: 'scale (4,1,1), 10^4 unit normals', metric: "float32 ulps of the result's magnitude",
      worst: worst.value, samples: worst.count, bound: 1, peer: { name: 'normal transformed as a vector', worst: naive.value, note: 'radians' } });
  });

  it('mirror scales keep outward normals outward (same direction as the inverse transpose)', () => {
    const rng = new Rng(42);
    const worst = new Worst<unknown>();
    const p = new Float32Array(3);
    for (const s of [[-1, 1, 1], [1, -1, 1], [1, 1, -1], [-2, 0.5, 3], [-1, -1, -1]]) {
      const m = scaling(s[0], s[1], s[2]);
      for (let i = 0; i < 2000; i++) {
        // on the unit sphere the outward normal at q is q; the image of q is M q
        const q = rng.unitVec3();
        vec3.transformNormal(out, q, m);
        vec3.transformVector(p, q, m);
        expect(vec3.dot(out, p)).toBeGreaterThan(0);
        worst.add(ulpErrorOfMagnitude(out, transformNormalOracle(q, m)!), [s, q]);
      }
    }
    worst.expectAtMost(1, 'mirror scales');
    expect(plain(vec3.transformNormal(out, [1, 0, 0], scaling(-1, 1, 1)))).toEqual([-1, 0, 0]);
    expect(plain(vec3.transformNormal(out, [0, 1, 0], scaling(-1, 1, 1)))).toEqual([0, 1, 0]);
    report({ module: 'vec3', fn: 'transformNormal', inputs: 'mirror scales (-1,1,1) … (-2,0.5,3), 10^4 normals',
      metric: "float32 ulps of the result's magnitude", worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('scale (0, 1, 1) flattens: x normals go to ±x, the rest to 0, never NaN', () => {
    const m = scaling(0, 1, 1);
    const near = scaling(1e-20, 1, 1);
    const rng = new Rng(43);
    for (let i = 0; i < 2000; i++) {
      const n = rng.unitVec3();
      vec3.transformNormal(out, n, m);
      expectNoNaN(out, 'flattened');
      expect(plain(out)).toEqual([Math.sign(n[0]), 0, 0]);
      expect(ulpErrorOfMagnitude(out, transformNormalOracle(n, near)!)).toBeLessThanOrEqual(0.5);
    }
    expect(plain(vec3.transformNormal(out, [0, 0.6, 0.8], m))).toEqual([0, 0, 0]);
    // a rank-2 projection onto the plane ⟂ u = (1,1,1)/√3 maps every normal with a u part to ±u
    const u = 1 / Math.sqrt(3);
    const proj = mat4FromRows3([[1 - u * u, -u * u, -u * u], [-u * u, 1 - u * u, -u * u], [-u * u, -u * u, 1 - u * u]]);
    const dev = new Worst<unknown>();
    for (let i = 0; i < 2000; i++) {
      const n = rng.unitVec3();
      vec3.transformNormal(out, n, proj);
      expectNoNaN(out, 'projected');
      dev.add(Math.abs(Math.abs(out[0] * u + out[1] * u + out[2] * u) - 1), n);
    }
    dev.expectAtMost(1e-6, 'rank-2 projection');
    expect(plain(vec3.transformNormal(out, [1, 0, 0], mat4FromRows3([[1, 2, 3], [2, 4, 6], [0, 0, 0]])))).toEqual([0, 0, 0]);
    report({ module: 'vec3', fn: 'transformNormal', inputs: 'flattening scale (0,1,1) and a rank-2 projection',
      metric: 'deviation of |n·u| from 1 (rank-2 case)', worst: dev.value, samples: dev.count, bound: 1e-6,
      note: 'scale (0,1,1) gives exactly ±x; the inverse transpose is undefined (gl-matrix returns null)' });
  });
});

describe("triangleNormal on Catto's troublesome triangle", () => {
  // Erin Catto, "Troublesome Triangle", box2d.org blog, 31 Jan 2014: edges ≈ 0.6320, 0.6321, 1e-4;
  // float32 arithmetic gets about two digits of its normal.
  const p1 = Float32Array.of(0.331916571, 0.382771939, -0.46596387);
  const p2 = Float32Array.of(0.378853887, -0.246981591, -0.440359056);
  const p3 = Float32Array.of(0.331879079, 0.382861078, -0.465974003);

  /** The chapter's calculateNormal evaluated in float32 arithmetic (every operation rounded). */
  function float32Normal(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number[] {
    const u = [f(b[0] - a[0]), f(b[1] - a[1]), f(b[2] - a[2])];
    const v = [f(c[0] - a[0]), f(c[1] - a[1]), f(c[2] - a[2])];
    const n = [f(f(u[1] * v[2]) - f(u[2] * v[1])), f(f(u[2] * v[0]) - f(u[0] * v[2])), f(f(u[0] * v[1]) - f(u[1] * v[0]))];
    const l = f(Math.sqrt(f(f(f(n[0] * n[0]) + f(n[1] * n[1])) + f(n[2] * n[2]))));
    return n.map((x) => f(x / l));
  }

  it('is correct to the last float32 bit in every vertex order, where float32 arithmetic errs by ~3e-5 rad', () => {
    const out = new Float32Array(3);
    const want = triangleNormalExact(p1, p2, p3);
    // Catto's double-precision baseline, to his 6 digits
    expect(want[0]).toBeCloseTo(0.206384, 5);
    expect(want[1]).toBeCloseTo(-0.0243884, 6);
    expect(want[2]).toBeCloseTo(-0.978167, 5);
    const ulps = new Worst<unknown>(), rad = new Worst<unknown>(), f32rad = new Worst<unknown>();
    const orders: [Float32Array, Float32Array, Float32Array][] = [[p1, p2, p3], [p2, p3, p1], [p3, p1, p2]];
    for (const [a, b, c] of orders) {
      vec3.triangleNormal(out, a, b, c);
      const w = triangleNormalExact(a, b, c);
      ulps.add(ulpErrorOfMagnitude(out, w), [a, b, c]);
      rad.add(directionError(out, w), [a, b, c]);
      f32rad.add(directionError(float32Normal(a, b, c), w), [a, b, c]);
    }
    ulps.expectAtMost(0.5, 'Catto sliver (ulps)');
    rad.expectAtMost(1e-7, 'Catto sliver (radians)');
    expect(f32rad.value).toBeGreaterThan(1e-5);
    report({ module: 'vec3', fn: 'triangleNormal', inputs: "Catto's troublesome triangle, 3 vertex orders", metric: 'angular error (radians)', worst: rad.value,
      samples: rad.count, bound: 1e-7, peer: { name: 'float32 arithmetic (chapter formula)', worst: f32rad.value },
      note: `${ulps.value.toPrecision(3)} float32 ulps of magnitude` });
  });

  it('stays correct for long slivers far from the origin (1e3 offsets, 1e-3 widths)', () => {
    const rng = new Rng(51);
    const out = new Float32Array(3);
    const worst = new Worst<unknown>(), f32w = new Worst<unknown>();
    for (let i = 0; i < 10000; i++) {
      const a = rng.vec3(-1000, 1000);
      const d = rng.unitVec3();
      const e = rng.unitVec3();
      const len = rng.range(1, 100), w = Math.pow(10, rng.range(-3, -1));
      const b = Float32Array.of(a[0] + len * d[0], a[1] + len * d[1], a[2] + len * d[2]);
      const c = Float32Array.of(a[0] + 0.5 * len * d[0] + w * e[0], a[1] + 0.5 * len * d[1] + w * e[1], a[2] + 0.5 * len * d[2] + w * e[2]);
      const want = triangleNormalExact(a, b, c);
      if (want[0] === 0 && want[1] === 0 && want[2] === 0) continue;
      vec3.triangleNormal(out, a, b, c);
      expectNoNaN(out, 'sliver normal');
      worst.add(ulpErrorOfMagnitude(out, want), [a, b, c]);
      f32w.add(directionError(float32Normal(a, b, c), want), [a, b, c]);
    }
    worst.expectAtMost(1, 'far slivers');
    expect(f32w.value).toBeGreaterThan(1e-3);
    report({ module: 'vec3', fn: 'triangleNormal', inputs: '10^4 slivers: length 1..100, width 1e-3..1e-1, offset ≤ 1000',
      metric: "float32 ulps of the result's magnitude", worst: worst.value, samples: worst.count, bound: 1,
      peer: { name: 'float32 arithmetic (chapter formula)', worst: f32w.value, note: 'radians' } });
  });
});

describe('angle near 0 and π', () => {
  it('has relative error ≤ 1e-15 for angles from 1e-30 to 1e-2 rad and near π', () => {
    const rel = new Worst<unknown>(), relPi = new Worst<unknown>(), acosRel = new Worst<unknown>();
    for (let k = 7; k <= 100; k++) {
      const e = Math.pow(2, -k);
      const a = Float32Array.of(1, 0, 0);
      const b = Float32Array.of(3, 3 * e, 0); // float32-exact; the angle is atan(e)
      const want = Math.atan(e);
      const got = vec3.angle(a, b);
      rel.add(Math.abs(got - want) / want, k);
      const naive = Math.acos(Math.min(1, vec3.dot(a, b) / (vec3.length(a) * vec3.length(b))));
      acosRel.add(Math.abs(naive - want) / want, k);
      const bm = Float32Array.of(-3, 3 * e, 0); // angle π − atan(e)
      relPi.add(Math.abs(vec3.angle(a, bm) - (Math.PI - want)), k);
    }
    rel.expectAtMost(1e-15, 'angle near 0');
    relPi.expectAtMost(5e-16, 'angle near π (absolute)');
    expect(acosRel.value).toBeGreaterThanOrEqual(1);
    expect(vec3.angle([1, 2, 3], [2, 4, 6])).toBe(0);
    expect(vec3.angle([1, 2, 3], [-2, -4, -6])).toBe(Math.PI);
    report({ module: 'vec3', fn: 'angle', inputs: 'angles 2^-7 … 2^-100 rad and π minus them', metric: 'relative error near 0 (radians)', worst: rel.value,
      samples: rel.count, bound: 1e-15, peer: { name: 'acos(a·b / |a||b|)', worst: acosRel.value },
      note: `absolute error near π: ${relPi.value.toPrecision(3)} rad` });
  });

  it('matches the exact-product reference on near-parallel and near-antiparallel float32 pairs', () => {
    const rng = new Rng(61);
    const worst = new Worst<unknown>();
    for (const [a, b] of nearParallelPairs(rng, 10000)) {
      const want = angleExact(a, b);
      const got = vec3.angle(a, b);
      worst.add(want < 1 ? (want === 0 ? (got === 0 ? 0 : Infinity) : Math.abs(got - want) / want) : Math.abs(got - want), [a, b]);
    }
    worst.expectAtMost(1e-15, 'near-parallel angle');
    report({ module: 'vec3', fn: 'angle', inputs: '10^4 near-parallel / antiparallel float32 pairs', metric: 'relative error near 0, absolute near π (radians)',
      worst: worst.value, samples: worst.count, bound: 1e-15 });
  });
});

describe('the domain of "never NaN": finite input in the float32 range', () => {
  const F32_MAX = 3.4028234663852886e38;
  const extreme = (rng: Rng) => {
    const r = rng.next();
    const mag = r < 0.3 ? F32_MAX : r < 0.5 ? 1e-45 : r < 0.6 ? 0 : 10 ** rng.range(-30, 38.5);
    return Math.fround((rng.next() < 0.5 ? -1 : 1) * Math.min(mag, F32_MAX));
  };
  it('transformNormal is never NaN for float32 entries up to ±3.4e38', () => {
    const rng = new Rng(941);
    const out = new Float64Array(3);
    for (let i = 0; i < 20000; i++) {
      const m = Float32Array.from({ length: 16 }, () => extreme(rng)), n = Float32Array.from({ length: 3 }, () => extreme(rng));
      expectNoNaN(vec3.transformNormal(out, n, m), 'transformNormal');
    }
  });
  it('transformQuat is never NaN for float32 components up to ±3.4e38', () => {
    const rng = new Rng(942);
    const out = new Float64Array(3);
    for (let i = 0; i < 20000; i++) {
      const q = Float32Array.from({ length: 4 }, () => extreme(rng)), v = Float32Array.from({ length: 3 }, () => extreme(rng));
      expectNoNaN(vec3.transformQuat(out, v, q), 'transformQuat');
    }
  });
  it('mat4.determinant and mat3.determinant are finite for float32 entries up to ±3.4e38', () => {
    const rng = new Rng(943);
    for (let i = 0; i < 20000; i++) {
      const m = Float32Array.from({ length: 16 }, () => extreme(rng));
      expect(Number.isFinite(mat4.determinant(m))).toBe(true);
      expect(Number.isFinite(mat3.determinant(m.subarray(0, 9)))).toBe(true);
    }
  });
  it('beyond the domain (doubles near 1e150) the functions may give NaN, as documented', () => {
    const m = Array.from({ length: 16 }, (_, i) => (i % 5 === 0 ? 1e150 : 3e150));
    expect(Number.isNaN(mat4.determinant(m)) || !Number.isFinite(mat4.determinant(m))).toBe(true);
  });
});
