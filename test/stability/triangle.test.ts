import { describe, expect, it } from 'vitest';
import { aimedRays, exactMeetsAround, watertightMeshes } from '../../oracle/triangle.js';
import { countLeaks, TRIANGLE_METHODS } from '../../bench/triangle.js';
import { report } from '../../oracle/report.js';

// Rays per mesh here; the benchmark's stability report (bench/triangle.ts) runs 2·10^4 per regime
// (1.2·10^5 over the three meshes) in a full run.
const N = 7000;
const WATERTIGHT = TRIANGLE_METHODS[0][0];

describe('watertight ray–triangle: rays aimed exactly at shared edges and vertices of closed meshes', { timeout: 120_000 }, () => {
  const totals = new Map<string, { leaks: number; decided: number }>();
  for (const [k, { name, mesh, dist, above }] of watertightMeshes().entries()) {
    it(`${name}: no leak for raymath over ${N} float32 rays (exact rational oracle)`, () => {
      const rays = aimedRays(mesh, N, 1000 + k, dist, above);
      const exact = rays.map((r) => exactMeetsAround(mesh, r));
      const meets = exact.filter((e) => e === true).length;
      expect(meets).toBeGreaterThan(N / 2);
      for (const [method, , , f] of TRIANGLE_METHODS) {
        const r = countLeaks(mesh, rays, exact, f);
        const t = totals.get(method) ?? { leaks: 0, decided: 0 };
        t.leaks += r.leaks; t.decided += r.decided;
        totals.set(method, t);
        if (method === WATERTIGHT) expect(r.leaks, `${method} leaks on ${name}`).toBe(0);
      }
    });
  }
  it('the count can fail: the Möller–Trumbore tier leaks on the same rays', () => {
    const mt = totals.get(TRIANGLE_METHODS[2][0])!;
    expect(mt.leaks).toBeGreaterThan(0);
    for (const [method, t] of totals) {
      const fn = method === WATERTIGHT ? 'intersectRay' : method === TRIANGLE_METHODS[2][0] ? 'intersectRayMollerTrumbore' : `${method} (peer)`;
      report({ module: 'triangle', fn,
        inputs: `${t.decided} float32 rays crossing closed meshes at shared edges/vertices (icosphere, subdivided cube, 10^5-triangle grid at 1e5)`,
        metric: 'leaks (exact hit, every triangle around missed)', worst: t.leaks, samples: t.decided, bound: method === WATERTIGHT ? 0 : undefined });
    }
  });
});
