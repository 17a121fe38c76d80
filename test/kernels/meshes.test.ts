import { describe, expect, it } from 'vitest';
import * as batch from '../../src/kernels/batch.js';
import * as tri from '../../src/geometry/triangle.js';
import { Rng } from '../../oracle/rng.js';
import { icosphere, farGrid, aimedRays, subdividedCube } from '../../oracle/triangle.js';
import type { Mesh } from '../../oracle/normals.js';

interface R { origin: ArrayLike<number>; direction: ArrayLike<number>; tMax: number }

/** The reference: a loop keeping the smallest triangle.intersectRay, lowest index on ties. */
function loop(ray: R, m: Mesh, count = m.indices.length / 3): number[] {
  const P = m.positions, I = m.indices, w = new Float64Array(3);
  let best = -1, tb = Infinity, b: number[] = [];
  for (let i = 0; i < count; i++) {
    const v = (k: number) => P.subarray(3 * I[3 * i + k], 3 * I[3 * i + k] + 3);
    const t = tri.intersectRay(ray, v(0), v(1), v(2), w);
    if (t !== Infinity && (best < 0 || t < tb)) { best = i; tb = t; b = Array.from(w); }
  }
  return best < 0 ? [-1, Infinity] : [best, tb, ...b];
}

describe('batch.intersectRayTriangles', { timeout: 30_000 }, () => {
  it('equals a loop over triangle.intersectRay bit for bit (random rays, rays at shared edges and vertices)', () => {
    const rng = new Rng(77);
    const meshes = [icosphere(3), subdividedCube(8, 1e-3), farGrid(20, 20)];
    const hit = new Float64Array(5);
    let hits = 0;
    for (const m of meshes) {
      const rays: R[] = aimedRays(m, 300, 5, 3, m === meshes[2]);
      for (let i = 0; i < 300; i++) rays.push({ origin: rng.vec3(-3, 3), direction: rng.unitVec3(), tMax: rng.next() < 0.2 ? rng.range(0, 3) : Infinity });
      for (const r of rays) {
        hit.fill(NaN);
        const idx = batch.intersectRayTriangles(hit, r, m.positions, m.indices);
        const want = loop(r, m);
        expect(idx).toBe(want[0]);
        expect(Array.from(hit.subarray(0, want.length))).toEqual(want);
        if (idx >= 0) hits++;
      }
    }
    expect(hits).toBeGreaterThan(800);
  });

  it('equals the loop bit for bit at the edges of t: origins on triangles, tMax 0 and negative, short and long directions', () => {
    const rng = new Rng(78);
    const hit = new Float64Array(5);
    let zeros = 0, hits = 0;
    for (const m of [icosphere(2), subdividedCube(4, 1e-3)]) {
      const P = m.positions, I = m.indices, nt = I.length / 3;
      for (let k = 0; k < 300; k++) {
        // an origin on triangle i (weights with power-of-two denominators), or just off it
        const i = rng.int(nt), v = (q: number, c: number) => P[3 * I[3 * i + q] + c];
        const s = [1 / 4, 1 / 2, 0, 1 / 8][k % 4], r = [1 / 4, 1 / 4, 0, 1 / 2][k % 4];
        const on = [0, 1, 2].map((c) => v(0, c) + s * (v(1, c) - v(0, c)) + r * (v(2, c) - v(0, c)));
        const origin = k % 3 === 2 ? Array.from(Float32Array.from(on)) : on;
        const u = rng.unitVec3();
        for (const scale of [1, 1e-20, 1e-300, 1e20]) {
          for (const tMax of [Infinity, 0, -1e-300, rng.range(0, 2) / scale]) {
            const ray = { origin, direction: [u[0] * scale, u[1] * scale, u[2] * scale], tMax };
            hit.fill(NaN);
            const want = loop(ray, m);
            expect(batch.intersectRayTriangles(hit, ray, m.positions, m.indices)).toBe(want[0]);
            expect(Array.from(hit.subarray(0, want.length))).toEqual(want);
            if (want[0] >= 0) hits++;
            if (want[1] === 0) zeros++;
          }
        }
      }
    }
    expect(hits).toBeGreaterThan(1000);
    expect(zeros).toBeGreaterThan(500);
  });

  it('a triangle behind the origin misses for any direction length; an origin on a triangle hits at t = 0 for tMax 0, never for tMax < 0', () => {
    const hit = new Float64Array(5);
    const behind = Float32Array.of(-1, -1, -1, -1, 2, -1, -1, -1, 2), one = Uint32Array.of(0, 1, 2);
    for (const s of [1, 1e-10, 1e-20, 1e-300]) {
      expect(batch.intersectRayTriangles(hit, { origin: [0, 0, 0], direction: [s, 0.3 * s, 0.2 * s], tMax: Infinity }, behind, one), `s = ${s}`).toBe(-1);
    }
    const flat = Float32Array.of(0, 0, 0, 4, 0, 0, 0, 4, 0);
    expect(batch.intersectRayTriangles(hit, { origin: [1, 2, 0], direction: [3, -1, 2], tMax: 0 }, flat, one)).toBe(0);
    expect(hit[1]).toBe(0);
    expect(batch.intersectRayTriangles(hit, { origin: [1, 2, 0], direction: [3, -1, 2], tMax: Infinity }, flat, one)).toBe(0);
    expect(Object.is(hit[1], 0)).toBe(true);
    const tilted = Float32Array.of(-3, -2, 3, -1, 3, 3, -4, 2, -2);
    expect(batch.intersectRayTriangles(hit, { origin: [-3, 1.25, 0.5], direction: [-2, 3, -1], tMax: -1e-300 }, tilted, one)).toBe(-1);
  });

  it('equals the loop where edge-function products underflow (a tiny fan, size 1e-100, double positions)', () => {
    const s = 1e-100;
    const m: Mesh = { positions: Float64Array.of(0, 0, 0, s, 0, 0, 0, s, 0, s, s, 0) as unknown as Float32Array, indices: Uint32Array.of(0, 1, 2, 1, 3, 2) };
    const hit = new Float64Array(5);
    for (const [x, y] of [[0.25, 0.5], [0.75, 0.5], [0.75, 0.75], [-0.25, 0.5], [1.25, -0.5], [0.5, 0.5]]) {
      const r = { origin: [x * s, y * s, 1], direction: [0, 0, -1], tMax: Infinity };
      hit.fill(NaN);
      const want = loop(r, m);
      expect(batch.intersectRayTriangles(hit, r, m.positions, m.indices)).toBe(want[0]);
      expect(Array.from(hit.subarray(0, want.length))).toEqual(want);
    }
    expect(loop({ origin: [-0.25 * s, 0.5 * s, 1], direction: [0, 0, -1], tMax: Infinity }, m)[0]).toBe(-1);
    expect(loop({ origin: [0.75 * s, 0.75 * s, 1], direction: [0, 0, -1], tMax: Infinity }, m)[0]).toBe(1);
  });

  it('ties in t go to the lowest index; a miss is [-1, Infinity] with the weights untouched', () => {
    const positions = Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0);
    const indices = Uint32Array.of(0, 1, 2, 1, 2, 0, 2, 0, 1);
    const hit = new Float64Array(5);
    const r = { origin: [0.25, 0.25, 1], direction: [0, 0, -1], tMax: Infinity };
    expect(batch.intersectRayTriangles(hit, r, positions, indices)).toBe(0);
    expect(Array.from(hit)).toEqual([0, 1, 0.5, 0.25, 0.25]);
    const miss = Float64Array.of(9, 9, 9, 9, 9);
    expect(batch.intersectRayTriangles(miss, { ...r, direction: [0, 0, 1] }, positions, indices)).toBe(-1);
    expect(Array.from(miss)).toEqual([-1, Infinity, 9, 9, 9]);
    // a hit exactly at tMax counts
    expect(batch.intersectRayTriangles(hit, { ...r, tMax: 1 }, positions, indices)).toBe(0);
    expect(batch.intersectRayTriangles(hit, { ...r, tMax: 0.5 }, positions, indices)).toBe(-1);
  });

  it('takes the nearest of stacked triangles, whatever their order, and count limits the triangles read', () => {
    const m = icosphere(2);
    const hit = new Float64Array(5);
    const r = { origin: [0.1, 0.2, 5], direction: [0, 0, -1], tMax: Infinity };
    const i = batch.intersectRayTriangles(hit, r, m.positions, m.indices);
    expect(i).toBeGreaterThanOrEqual(0);
    expect(hit[1]).toBeGreaterThan(3.9);
    expect(hit[1]).toBeLessThan(4.1); // the near side of the unit sphere, not the far one
    expect(batch.intersectRayTriangles(hit, r, m.positions, m.indices, i)).not.toBe(i);
    expect(Array.from(hit.subarray(0, 2))).toEqual(loop(r, m, i).slice(0, 2));
    expect(batch.intersectRayTriangles(hit, r, m.positions, m.indices, 0)).toBe(-1);
  });

  it('checks count (RangeError) and treats an index past the positions as a triangle that never hits', () => {
    const positions = Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0);
    const hit = new Float64Array(5);
    const r = { origin: [0.25, 0.25, 1], direction: [0, 0, -1], tMax: Infinity };
    expect(() => batch.intersectRayTriangles(hit, r, positions, Uint32Array.of(0, 1, 2), 2)).toThrow(RangeError);
    expect(() => batch.intersectRayTriangles(hit, r, positions, Uint32Array.of(0, 1, 2), -1)).toThrow(RangeError);
    expect(() => batch.intersectRayTriangles(hit, r, positions, Uint32Array.of(0, 1, 2), 0.5)).toThrow(RangeError);
    expect(batch.intersectRayTriangles(hit, r, positions, Uint32Array.of(0, 1, 7, 0, 1, 2))).toBe(1);
    expect(batch.intersectRayTriangles(hit, r, positions, Uint32Array.of(0, 1, 7))).toBe(-1);
  });
});
