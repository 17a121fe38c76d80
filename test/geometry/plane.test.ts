import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import * as pl from '../../src/geometry/plane.js';
import { Rng } from '../../oracle/rng.js';

describe('plane', () => {
  it('fromPoints / fromPointNormal: unit normal, the points on the plane, agrees with three', () => {
    const rng = new Rng(3);
    for (let i = 0; i < 500; i++) {
      const a = rng.vec3(-5, 5), b = rng.vec3(-5, 5), c = rng.vec3(-5, 5);
      const p = pl.fromPoints(new Float64Array(4), a, b, c);
      expect(Math.abs(Math.hypot(p[0], p[1], p[2]) - 1)).toBeLessThan(1e-12);
      for (const x of [a, b, c]) expect(Math.abs(pl.distanceToPoint(p, x))).toBeLessThan(1e-5);
      const t = new THREE.Plane().setFromCoplanarPoints(new THREE.Vector3(...a), new THREE.Vector3(...b), new THREE.Vector3(...c));
      expect(Math.abs(t.normal.x - p[0]) + Math.abs(t.normal.y - p[1]) + Math.abs(t.normal.z - p[2])).toBeLessThan(1e-6);
      const q = pl.fromPointNormal(pl.create(), a, [p[0] * 3, p[1] * 3, p[2] * 3]);
      expect(Math.abs(q[3] - p[3])).toBeLessThan(1e-5 * (1 + Math.abs(p[3])));
    }
    expect(Array.from(pl.fromPoints(pl.create(), [0, 0, 0], [1, 1, 1], [2, 2, 2])).map(Math.abs)).toEqual([0, 0, 0, 0]);
    expect(Array.from(pl.fromPointNormal(pl.create(), [1, 2, 3], [0, 0, 0])).map(Math.abs)).toEqual([0, 0, 0, 0]);
  });

  it('transform keeps points on the plane and sides (affine with shear and mirror, projective)', () => {
    const rng = new Rng(4);
    for (let i = 0; i < 300; i++) {
      const m = i % 3 === 2 ? rng.projective() : rng.affine();
      if (i % 3 === 1) { m[0] = -m[0]; m[1] = -m[1]; m[2] = -m[2]; m[4] += 1.5; } // mirror + shear
      const n = rng.unitVec3(), x0 = rng.vec3(-1, 1);
      const p = pl.fromPointNormal(new Float64Array(4), x0, n);
      const q = pl.transform(new Float64Array(4), p, m);
      const map = (x: ArrayLike<number>) => {
        const w = m[3] * x[0] + m[7] * x[1] + m[11] * x[2] + m[15];
        return [0, 1, 2].map((j) => (m[j] * x[0] + m[4 + j] * x[1] + m[8 + j] * x[2] + m[12 + j]) / w);
      };
      // a point on p maps onto q; a point on p's positive side maps to q's positive side (for w > 0)
      const on = [x0[0], x0[1], x0[2]];
      const off = [x0[0] + n[0] * 0.1, x0[1] + n[1] * 0.1, x0[2] + n[2] * 0.1];
      const w = (x: number[]) => m[3] * x[0] + m[7] * x[1] + m[11] * x[2] + m[15];
      if (w(on) <= 1e-3 || w(off) <= 1e-3) continue;
      const y = map(on), z = map(off);
      expect(Math.abs(pl.distanceToPoint(q, y))).toBeLessThan(1e-6 * (1 + Math.hypot(y[0], y[1], y[2])));
      expect(pl.distanceToPoint(q, z)).toBeGreaterThan(0);
    }
  });

  it('intersectRay: hit distance, 0 on the plane, Infinity when parallel or behind; normalize', () => {
    const p = pl.fromPointNormal(pl.create(), [0, 0, -5], [0, 0, 1]);
    const r = (o: number[], d: number[], tMax = Infinity) => ({ origin: o, direction: d, tMax });
    expect(pl.intersectRay(p, r([0, 0, 0], [0, 0, -1]))).toBe(5);
    expect(pl.intersectRay(p, r([0, 0, -5], [1, 0, 0]))).toBe(0);
    expect(pl.intersectRay(p, r([0, 0, 0], [1, 0, 0]))).toBe(Infinity);
    expect(pl.intersectRay(p, r([0, 0, 0], [0, 0, 1]))).toBe(Infinity);
    expect(pl.intersectRay(p, r([0, 0, 0], [0, 0, -1], 4))).toBe(Infinity);
    expect(Array.from(pl.normalize(pl.create(), [0, 0, 2, 4]))).toEqual([0, 0, 1, 2]);
    expect(Array.from(pl.normalize(pl.create(), [0, 0, 0, 4]))).toEqual([0, 0, 0, 4]);
  });
});
