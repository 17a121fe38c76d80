import { describe, expect, it } from 'vitest';
import * as coords from '../../src/core/coords.js';
import * as vec3 from '../../src/core/vec3.js';
import { Rng } from '../../oracle/rng.js';
import { Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { angleDiff, polarAngleOracle, polarOracle, sphericalOracle } from '../../oracle/coords.js';
import { logVec3 } from '../../oracle/vec3.js';

/** Components as plain numbers with −0 read as 0 (toEqual tells them apart). */
const plain = (v: ArrayLike<number>) => Array.from(v, (x) => x + 0);

describe('polar coordinates', () => {
  it('polarToCartesian is (r cos θ, r sin θ)', () => {
    const out = new Float64Array(2);
    expect(Array.from(coords.polarToCartesian(out, 2, 0))).toEqual([2, 0]);
    coords.polarToCartesian(out, 2, Math.PI / 2);
    expect(out[0]).toBeCloseTo(0, 15);
    expect(out[1]).toBe(2);
    coords.polarToCartesian(out, 1, Math.PI / 3);
    expect(out[0]).toBeCloseTo(0.5, 15);
    expect(out[1]).toBeCloseTo(Math.sqrt(3) / 2, 15);
  });

  it('cartesianToPolar matches a half-angle reference to 1e-15 and gives θ in [−π, π]', () => {
    const rng = new Rng(201);
    const worstR = new Worst<unknown>(), worstT = new Worst<unknown>();
    const out = new Float64Array(2);
    for (let i = 0; i < 10000; i++) {
      const p = i % 2 ? rng.vec3(-1, 1) : logVec3(rng, -20, 20);
      coords.cartesianToPolar(out, p);
      const [r, t] = polarOracle(p);
      expect(out[1]).toBeGreaterThanOrEqual(-Math.PI);
      expect(out[1]).toBeLessThanOrEqual(Math.PI);
      worstR.add(Math.abs(out[0] - r) / r, p);
      worstT.add(angleDiff(out[1], t) / (Math.abs(t) > 1 ? Math.abs(t) : 1), p);
    }
    worstR.expectAtMost(4e-16, 'polar r');
    worstT.expectAtMost(1e-15, 'polar θ');
    report({ module: 'coords', fn: 'cartesianToPolar', inputs: '10^4 uniform and log-magnitude points',
      metric: 'relative error of r; error of θ (radians, relative above 1)', worst: Math.max(worstR.value, worstT.value),
      samples: worstR.count, bound: 1e-15 });
  });

  it('cartesianToPolar sends the origin (any zero signs) to [0, 0] and the negative x axis to θ = π', () => {
    const out = new Float64Array(2);
    for (const p of [[0, 0], [-0, 0], [0, -0], [-0, -0]]) expect(plain(coords.cartesianToPolar(out, p))).toEqual([0, 0]);
    expect(Array.from(coords.cartesianToPolar(out, [-2, 0]))).toEqual([2, Math.PI]);
    expect(Array.from(coords.cartesianToPolar(out, [-2, -0]))).toEqual([2, Math.PI]);
    expect(Array.from(coords.cartesianToPolar(out, [0, -3]))).toEqual([3, -Math.PI / 2]);
  });

  it('round-trips (r, θ) → (x, y) → (r, θ) to a few double ulps', () => {
    const rng = new Rng(202);
    const worst = new Worst<unknown>();
    const xy = new Float64Array(2), back = new Float64Array(2);
    for (let i = 0; i < 10000; i++) {
      const r = Math.pow(10, rng.range(-10, 10)), t = rng.range(-Math.PI, Math.PI);
      coords.cartesianToPolar(back, coords.polarToCartesian(xy, r, t));
      worst.add(Math.max(Math.abs(back[0] - r) / r, angleDiff(back[1], t)), [r, t]);
    }
    worst.expectAtMost(1e-15, 'polar round trip');
  });
});

describe('spherical coordinates (θ from +Z, φ from +X in the XY plane)', () => {
  it('sphericalToCartesian follows the convention on the axes', () => {
    const out = new Float64Array(3);
    expect(Array.from(coords.sphericalToCartesian(out, 2, 0, 0))).toEqual([0, 0, 2]);
    coords.sphericalToCartesian(out, 1, Math.PI / 2, 0);
    expect(out[0]).toBe(1);
    expect(out[2]).toBeCloseTo(0, 15);
    coords.sphericalToCartesian(out, 1, Math.PI / 2, Math.PI / 2);
    expect(out[0]).toBeCloseTo(0, 15);
    expect(out[1]).toBe(1);
    coords.sphericalToCartesian(out, 3, Math.PI, 1.234);
    expect(out[2]).toBe(-3);
  });

  it('cartesianToSpherical matches chord and half-angle references to 1e-15, also at the poles', () => {
    const rng = new Rng(203);
    const wr = new Worst<unknown>(), wt = new Worst<unknown>(), wp = new Worst<unknown>(), acosW = new Worst<unknown>();
    const out = new Float64Array(3);
    for (let i = 0; i < 20000; i++) {
      let v: Float32Array;
      if (i % 2) v = i % 4 === 1 ? rng.vec3(-1, 1) : logVec3(rng, -15, 15);
      else {
        // near a pole: tiny x, y and z = ±1 (scaled)
        const e = Math.pow(10, rng.range(-20, -2)), s = Math.pow(10, rng.range(-5, 5));
        v = Float32Array.of(s * e * rng.range(-1, 1), s * e * rng.range(-1, 1), s * (rng.next() < 0.5 ? -1 : 1));
      }
      coords.cartesianToSpherical(out, v);
      const [r, t, p] = sphericalOracle(v);
      expect(out[1]).toBeGreaterThanOrEqual(0);
      expect(out[1]).toBeLessThanOrEqual(Math.PI);
      wr.add(Math.abs(out[0] - r) / r, v);
      // θ: relative near the north pole, absolute elsewhere
      wt.add(Math.abs(out[1] - t) / (t < 1 ? t || 1 : 1), v);
      if (Math.hypot(v[0], v[1]) > 0) wp.add(angleDiff(out[2], p) / (Math.abs(p) > 1 ? Math.abs(p) : 1), v);
      if (t > 0 && t < 1e-4) acosW.add(Math.abs(Math.acos(v[2] / r) - t) / t, v);
    }
    wr.expectAtMost(4e-16, 'spherical r');
    wt.expectAtMost(1e-15, 'spherical θ');
    wp.expectAtMost(1e-15, 'spherical φ');
    expect(acosW.value).toBeGreaterThan(0.5);
    report({ module: 'coords', fn: 'cartesianToSpherical', inputs: '10^4 random + 10^4 within 1e-20..1e-2 rad of the poles',
      metric: 'θ error (relative near 0, radians elsewhere)', worst: wt.value, samples: wt.count, bound: 1e-15,
      peer: { name: 'acos(z / r) near the pole', worst: acosW.value }, note: `r: ${wr.value.toPrecision(3)} relative, φ: ${wp.value.toPrecision(3)}` });
  });

  it('sends the origin to [0, 0, 0] and the z axis to φ = 0, whatever the zero signs', () => {
    const out = new Float64Array(3);
    for (const v of [[0, 0, 0], [-0, -0, -0], [0, -0, -0]]) expect(plain(coords.cartesianToSpherical(out, v))).toEqual([0, 0, 0]);
    expect(plain(coords.cartesianToSpherical(out, [0, 0, 2]))).toEqual([2, 0, 0]);
    expect(plain(coords.cartesianToSpherical(out, [-0, -0, -2]))).toEqual([2, Math.PI, 0]);
    expect(Array.from(coords.cartesianToSpherical(out, [-1, 0, 0]))).toEqual([1, Math.PI / 2, Math.PI]);
  });

  it('round-trips (r, θ, φ) → (x, y, z) → (r, θ, φ) to 1e-15', () => {
    const rng = new Rng(204);
    const worst = new Worst<unknown>();
    const v = new Float64Array(3), back = new Float64Array(3);
    for (let i = 0; i < 10000; i++) {
      const r = Math.pow(10, rng.range(-10, 10)), t = rng.range(1e-3, Math.PI - 1e-3), p = rng.range(-Math.PI, Math.PI);
      coords.cartesianToSpherical(back, coords.sphericalToCartesian(v, r, t, p));
      worst.add(Math.max(Math.abs(back[0] - r) / r, Math.abs(back[1] - t), angleDiff(back[2], p)), [r, t, p]);
    }
    worst.expectAtMost(2e-15, 'spherical round trip');
  });

  it('round-trips a float32 unit direction through (θ, φ) to within 1 float32 ulp of each component', () => {
    const rng = new Rng(205);
    const sph = new Float64Array(3), out = new Float32Array(3);
    const worst = new Worst<unknown>();
    for (let i = 0; i < 10000; i++) {
      const d = rng.unitVec3();
      coords.cartesianToSpherical(sph, d);
      coords.sphericalToCartesian(out, sph[0], sph[1], sph[2]);
      let e = 0;
      for (let k = 0; k < 3; k++) e = Math.max(e, Math.abs(out[k] - d[k]) / 2 ** -24);
      worst.add(e, d);
    }
    worst.expectAtMost(2, 'direction round trip (ulps of 1)');
  });

  it('polar angles from the reference agree with a plain acos where acos is well conditioned', () => {
    // sanity of the reference itself
    for (const t of [0.5, 1, 1.5, 2, 2.5]) expect(polarAngleOracle(Math.sin(t), 0, Math.cos(t))).toBeCloseTo(t, 14);
  });
});

describe('handedness', () => {
  const S = (v: ArrayLike<number>) => [v[0], v[1], -v[2]];

  it('switchHandedness maps (x, y, z) to (x, y, −z) exactly and is an involution', () => {
    const rng = new Rng(206);
    const out = new Float32Array(3), twice = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const v = logVec3(rng, -30, 30);
      for (const f of [coords.switchHandedness, coords.switchHandednessPoint, coords.switchHandednessVector, coords.switchHandednessNormal]) {
        expect(Array.from(f(out, v))).toEqual(S(v));
        expect(Array.from(f(twice, f(twice, v)))).toEqual(Array.from(v));
      }
    }
    expect(coords.switchHandednessPoint).toBe(coords.switchHandedness);
  });

  it('the cross product is a pseudovector: S(a) × S(b) = −S(a × b), bit for bit', () => {
    const rng = new Rng(207);
    const sa = new Float32Array(3), sb = new Float32Array(3), l = new Float32Array(3), r = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const a = i % 2 ? rng.vec3(-10, 10) : logVec3(rng, -15, 15), b = i % 2 ? rng.vec3(-10, 10) : logVec3(rng, -15, 15);
      vec3.cross(l, coords.switchHandedness(sa, a), coords.switchHandedness(sb, b));
      vec3.negate(r, coords.switchHandedness(r, vec3.cross(r, a, b)));
      expect(vec3.exactEquals(l, r), `a=${a} b=${b}`).toBe(true);
    }
    // the chapter's example: x̂ × ŷ = ẑ in both systems; the converted ẑ is −ẑ, the cross of the converted axes is +ẑ
    const x = [1, 0, 0], y = [0, 1, 0];
    expect(Array.from(vec3.cross(l, coords.switchHandedness(sa, x), coords.switchHandedness(sb, y)))).toEqual([0, 0, 1]);
    expect(plain(coords.switchHandedness(r, vec3.cross(r, x, y)))).toEqual([0, 0, -1]);
  });

  it('converting a triangle reverses its winding: triangleNormal(Sa, Sb, Sc) = −S·n, exactly', () => {
    const rng = new Rng(208);
    const n = new Float32Array(3), m = new Float32Array(3), sa = new Float32Array(3), sb = new Float32Array(3),
      sc = new Float32Array(3), t = new Float32Array(3);
    for (let i = 0; i < 10000; i++) {
      const a = rng.vec3(-10, 10), b = rng.vec3(-10, 10), c = rng.vec3(-10, 10);
      vec3.triangleNormal(n, a, b, c);
      coords.switchHandedness(sa, a);
      coords.switchHandedness(sb, b);
      coords.switchHandedness(sc, c);
      coords.switchHandednessNormal(t, n);
      vec3.triangleNormal(m, sa, sb, sc);
      expect(vec3.exactEquals(m, vec3.negate(new Float32Array(3), t))).toBe(true);
      vec3.triangleNormal(m, sa, sc, sb);
      expect(vec3.exactEquals(m, t)).toBe(true);
    }
  });

  it('switchHandednessMatrix (S·M·S) commutes with the point, vector and normal conversions, bit for bit', () => {
    const rng = new Rng(209);
    const sm = new Float32Array(16), sp = new Float32Array(3), l = new Float32Array(3), r = new Float32Array(3);
    for (let i = 0; i < 5000; i++) {
      const m = new Float32Array(16);
      for (let k = 0; k < 16; k++) m[k] = rng.range(-2, 2);
      m[15] = rng.range(2, 3);
      const p = rng.vec3(-1, 1);
      coords.switchHandednessMatrix(sm, m);
      coords.switchHandedness(sp, p);
      vec3.transformPoint(l, sp, sm);
      coords.switchHandedness(r, vec3.transformPoint(r, p, m));
      expect(vec3.exactEquals(l, r)).toBe(true);
      vec3.transformVector(l, sp, sm);
      coords.switchHandedness(r, vec3.transformVector(r, p, m));
      expect(vec3.exactEquals(l, r)).toBe(true);
      vec3.transformNormal(l, sp, sm);
      coords.switchHandednessNormal(r, vec3.transformNormal(r, p, m));
      expect(vec3.exactEquals(l, r)).toBe(true);
    }
  });
});
