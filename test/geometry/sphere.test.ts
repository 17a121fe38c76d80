import { describe, expect, it } from 'vitest';
import { inspect } from 'node:util';
import * as THREE from 'three';
import * as sp from '../../src/geometry/sphere.js';
import { Sphere } from '../../src/geometry/sphere.js';
import { Rng } from '../../oracle/rng.js';
import { report } from '../../oracle/report.js';
import { minimalRadiusBrute, raySphereExact } from '../../oracle/sphere.js';
import { add, cmp, exact, mul, sub, ZERO } from '../../oracle/exact.js';

function cloud(rng: Rng, n: number, kind: number): Float32Array {
  const p = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    let v: number[];
    if (kind === 0) v = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)];
    else if (kind === 1) { const u = rng.unitVec3(); v = [u[0], u[1], u[2]]; } // on a sphere: Ritter's worst
    else if (kind === 2) v = [rng.range(-10, 10), rng.range(-0.01, 0.01), 0]; // flat, nearly collinear
    else v = [1e4 + rng.range(-1, 1), -3e3 + rng.range(-1, 1), 7e3 + rng.range(-1e-3, 1e-3)]; // far from the origin
    p.set(v, 3 * i);
  }
  return p;
}

function containsAll(s: Sphere, p: Float32Array): boolean {
  const c = s.center, r = s.radius;
  for (let i = 0; i < p.length; i += 3) if (Math.hypot(p[i] - c[0], p[i + 1] - c[1], p[i + 2] - c[2]) > r) return false;
  return true;
}

describe('sphere.fromPoints tiers', () => {
  it('both tiers contain every point after float32 rounding; the minimal tier matches the brute-force minimal sphere', () => {
    const rng = new Rng(2024);
    let worstMinimal = 0, worstRitter = 0, samples = 0;
    for (let trial = 0; trial < 400; trial++) {
      const p = cloud(rng, 3 + rng.int(10), trial % 4);
      const ritter = Sphere.fromPoints(p), minimal = Sphere.fromPointsMinimal(p);
      expect(containsAll(ritter, p)).toBe(true);
      expect(containsAll(minimal, p)).toBe(true);
      const best = minimalRadiusBrute(p);
      // a float32 centre far from the origin moves by up to half its ulp: that much radius is storage
      const cmax = Math.max(Math.abs(minimal.center[0]), Math.abs(minimal.center[1]), Math.abs(minimal.center[2]));
      const storage = 2 ** (Math.floor(Math.log2(cmax || 1)) - 23);
      expect(minimal.radius - best).toBeLessThanOrEqual(1e-5 * best + storage);
      if (trial % 4 === 3) continue;
      worstMinimal = Math.max(worstMinimal, minimal.radius / best - 1);
      worstRitter = Math.max(worstRitter, ritter.radius / best - 1);
      samples++;
    }
    report({ module: 'sphere', fn: 'fromPointsMinimal', inputs: `${samples} clouds of 3–12 points (cube, on a sphere, flat)`,
      metric: 'radius / minimal radius − 1', worst: worstMinimal, samples, bound: 1e-5,
      note: `fromPoints (Ritter) worst excess ${(worstRitter * 100).toFixed(1)} %` });
    expect(worstMinimal).toBeLessThan(1e-5);
    expect(worstRitter).toBeGreaterThan(worstMinimal);
  });

  it('large clouds: the minimal tier is never larger than Ritter and contains all points', () => {
    const rng = new Rng(7);
    for (let trial = 0; trial < 20; trial++) {
      const p = cloud(rng, 2000 + rng.int(3000), trial % 4);
      const r = Sphere.fromPoints(p), m = Sphere.fromPointsMinimal(p);
      expect(containsAll(m, p) && containsAll(r, p)).toBe(true);
      expect(m.radius).toBeLessThanOrEqual(r.radius * (1 + 1e-6));
    }
  });

  it('no points give the empty sphere; one point a zero-ish radius at it', () => {
    expect(sp.fromPoints(new Sphere(), []).radius).toBe(-Infinity);
    expect(sp.fromPointsMinimal(new Sphere(), []).radius).toBe(-Infinity);
    const s = Sphere.fromPointsMinimal([1, 2, 3]);
    expect(Array.from(s.center)).toEqual([1, 2, 3]);
    expect(s.radius).toBeGreaterThanOrEqual(0);
    expect(s.radius).toBeLessThan(1e-30);
  });
});

describe('sphere.intersectRay (Haines et al., RTG ch. 7)', () => {
  it('relative t error vs the exact root for spheres of radius 1e-3…1e3 at distance up to 1e6, beside three', { timeout: 60_000 }, () => {
    const rng = new Rng(77);
    let worst = 0, worstThree = 0, misses = 0, threeMisses = 0, n = 0;
    const tr = new THREE.Ray(), ts = new THREE.Sphere(), tp = new THREE.Vector3();
    for (let i = 0; i < 3000; i++) {
      const r = Math.fround(10 ** rng.range(-3, 3));
      const D = 10 ** rng.range(0, 6);
      const u = rng.unitVec3();
      const c = Float32Array.from([u[0] * D, u[1] * D, u[2] * D]);
      // aim at a point of the sphere's silhouette disk, up to 0.99 of the radius off centre
      const off = rng.unitVec3();
      const aim = [0, 1, 2].map((k) => c[k] + off[k] * r * 0.99 * rng.next());
      const len = Math.hypot(aim[0], aim[1], aim[2]);
      const o = new Float32Array(3);
      const d = Float32Array.from(aim.map((a) => a / len));
      const want = raySphereExact(o, d, c, r);
      if (!Number.isFinite(want) || want === 0) continue;
      n++;
      const t = sp.intersectRay({ center: c, radius: r }, { origin: o, direction: d, tMax: Infinity });
      if (!Number.isFinite(t)) misses++;
      else worst = Math.max(worst, Math.abs(t - want) / want);
      tr.origin.set(0, 0, 0); tr.direction.set(d[0], d[1], d[2]);
      ts.center.set(c[0], c[1], c[2]); ts.radius = r;
      const hit = tr.intersectSphere(ts, tp);
      if (hit === null) threeMisses++;
      else worstThree = Math.max(worstThree, Math.abs(tp.length() - want) / want);
    }
    report({ module: 'sphere', fn: 'intersectRay', inputs: `${n} rays hitting spheres of radius 1e-3…1e3 at distance 1…1e6`,
      metric: 'relative error of t (exact oracle)', worst, samples: n, bound: 1e-12,
      peer: { name: 'three Ray.intersectSphere', worst: worstThree, note: `${threeMisses} hits reported as misses` },
      note: `${misses} hits reported as misses` });
    console.log({ worst, worstThree, misses, threeMisses, n });
    expect(misses).toBe(0);
    expect(worst).toBeLessThan(1e-12);
    expect(worstThree).toBeGreaterThan(worst);
  });

  it('inside is 0, behind / beyond tMax / empty / NaN are misses, never NaN', () => {
    const s = { center: [0, 0, -10], radius: 1 };
    const ray = (o: number[], d: number[], tMax = Infinity) => ({ origin: o, direction: d, tMax });
    expect(sp.intersectRay(s, ray([0, 0, -10], [0, 0, 1]))).toBe(0);
    expect(sp.intersectRay(s, ray([0, 0, 0], [0, 0, 1]))).toBe(Infinity);
    expect(sp.intersectRay(s, ray([0, 0, 0], [0, 0, -1], 5))).toBe(Infinity);
    expect(sp.intersectRay(s, ray([0, 0, 0], [0, 0, -2]))).toBeCloseTo(4.5, 12);
    expect(sp.intersectRay({ center: [0, 0, 0], radius: -Infinity }, ray([0, 0, 5], [0, 0, -1]))).toBe(Infinity);
    expect(sp.intersectRay(s, ray([NaN, 0, 0], [0, 0, -1]))).toBe(Infinity);
    expect(sp.intersectRay(s, ray([0, 0, 0], [0, 0, 0]))).toBe(Infinity);
  });
});

describe('sphere predicates and transform', () => {
  it('transform contains the image of the sphere under affine (shear included) and projective matrices', () => {
    const rng = new Rng(5);
    for (let i = 0; i < 300; i++) {
      const m = i % 3 === 2 ? rng.projective() : rng.affine();
      if (i % 3 === 1) { m[4] += 2; m[8] -= 1.5; } // shear
      const s = new Sphere([rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2)], rng.range(0.01, 2));
      const t = s.clone().transform(m);
      for (let k = 0; k < 50; k++) {
        const u = rng.unitVec3();
        const p = [0, 1, 2].map((j) => s.center[j] + u[j] * s.radius);
        const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
        if (!(w > 1e-6)) continue;
        const q = [0, 1, 2].map((j) => (m[j] * p[0] + m[4 + j] * p[1] + m[8 + j] * p[2] + m[12 + j]) / w);
        expect(Math.hypot(q[0] - t.center[0], q[1] - t.center[1], q[2] - t.center[2])).toBeLessThanOrEqual(t.radius * (1 + 1e-6));
      }
    }
  });

  it('fromAABB contains the box corners; intersects and containsPoint are closed; empty meets nothing', () => {
    const s = Sphere.fromAABB({ min: [-1, -2, -3], max: [1, 2, 3] });
    expect(s.radius).toBeGreaterThanOrEqual(Math.hypot(1, 2, 3));
    expect(s.containsPoint([1, 2, 3])).toBe(true);
    expect(sp.intersects({ center: [0, 0, 0], radius: 1 }, { center: [2, 0, 0], radius: 1 })).toBe(true);
    expect(sp.intersects({ center: [0, 0, 0], radius: 1 }, { center: [2.001, 0, 0], radius: 1 })).toBe(false);
    expect(new Sphere().intersects(new Sphere([0, 0, 0], 1))).toBe(false);
    expect(Sphere.fromAABB({ min: [1, 1, 1], max: [0, 0, 0] }).isEmpty()).toBe(true);
    expect(Sphere.fromAABB({ min: [-Infinity, 0, 0], max: [1, 1, 1] }).radius).toBe(Infinity);
  });

  it('class contract: validated, JSON bit for bit (-Infinity, -0), printed by parts', () => {
    expect(() => new Sphere([1, 2] as any, 1)).toThrow(RangeError);
    expect(() => new Sphere([1, 2, NaN], 1)).toThrow(TypeError);
    expect(() => new Sphere([1, 2, 3], NaN)).toThrow(TypeError);
    expect(() => new Sphere([1, 2, 3] as any)).toThrow(TypeError);
    const e = new Sphere();
    expect(Sphere.fromJSON(JSON.parse(JSON.stringify(e))).radius).toBe(-Infinity);
    const s = new Sphere([-0, 1.1, 3], 0.3);
    const b = Sphere.fromJSON(JSON.parse(JSON.stringify(s)));
    expect(Object.is(b.center[0], -0)).toBe(true);
    expect(Array.from(b.data)).toEqual(Array.from(s.data));
    expect(inspect(new Sphere([1, 2, 3], 4))).toBe('Sphere { center: (1, 2, 3), radius: 4 }');
  });
});

describe('spheres contain their points at every scale', () => {
  // exact: |p − c|² ≤ r² in rationals
  const contains = (s: Sphere, p: ArrayLike<number>) => {
    let d2 = ZERO;
    for (let k = 0; k < 3; k++) { const e = sub(exact(p[k]), exact(s.center[k])); d2 = add(d2, mul(e, e)); }
    return cmp(d2, mul(exact(s.radius), exact(s.radius))) <= 0;
  };

  it('fromAABB and fromPoints contain every corner and point at subnormal radii (2^-149 to 2^-126)', () => {
    // the repro: radius 2^-149 with corners √2·2^-149 away
    const box = { min: [0, 0, 0], max: [2 ** -148, 2 ** -148, 0] };
    const s = Sphere.fromAABB(box);
    for (const corner of [[0, 0, 0], [2 ** -148, 2 ** -148, 0], [0, 2 ** -148, 0], [2 ** -148, 0, 0]]) expect(contains(s, corner)).toBe(true);
    const rng = new Rng(5);
    for (let i = 0; i < 500; i++) {
      const u = 2 ** -(126 + rng.int(24));
      const pts = Float32Array.from({ length: 3 * (2 + rng.int(6)) }, () => Math.fround(rng.int(9) * u));
      for (const f of [Sphere.fromPoints, Sphere.fromPointsMinimal]) {
        const t = f(pts);
        for (let j = 0; j < pts.length; j += 3) expect(contains(t, pts.subarray(j, j + 3)), `${f.name} ${Array.from(pts)}`).toBe(true);
      }
      const lo = pts.subarray(0, 3), hi = Float32Array.from(lo, (x, k) => x + pts[3 + k] + u);
      const b = Sphere.fromAABB({ min: lo, max: hi });
      for (let m = 0; m < 8; m++) expect(contains(b, [0, 1, 2].map((k) => ((m >> k) & 1 ? hi[k] : lo[k])))).toBe(true);
    }
  });
});
