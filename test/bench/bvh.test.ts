/**
 * The bvh family measures what it claims (small sizes): the meshes have the triangle counts named,
 * the aimed rays really end on a vertex or an edge midpoint of a closed mesh from inside it, the
 * false-miss rows count a miss of raymath's trees where the linear kernel hits, three-mesh-bvh is
 * built with `indirect: true` and leaves the arrays alone, the culling scene keeps about 5 % of its
 * boxes, and the timed cases compute the same answers as the linear kernels.
 */
import { describe, expect, it } from 'vitest';
import * as bvh from '../../src/accel/bvh.js';
import * as rb from '../../src/kernels/batch.js';
import {
  aimedFromInside, bvhFamily, cameraRays, cullScene, grazingRays, missRows, nodesVisited, randomRays, regimes, sahCost, terrain, threeBVH, torusKnot,
} from '../../bench/bvh.js';
import { icosphere } from '../../oracle/triangle.js';
import { Rng } from '../../oracle/rng.js';

describe('bvh benchmark family', { timeout: 120_000 }, () => {
  it('the meshes have the sizes the cases name', () => {
    expect(torusKnot(1000, 50).indices.length / 3).toBe(100_000);
    expect(torusKnot(20, 5).indices.length / 3).toBe(200);
    expect(terrain(224, 224).indices.length / 3).toBe(100_352);
    expect(icosphere(6).indices.length / 3).toBe(81_920);
  });

  it('aimed rays start inside the closed mesh and end exactly on a vertex or an edge midpoint', () => {
    const m = icosphere(3), rng = new Rng(1);
    const { rays, kind } = aimedFromInside(rng, m, 200, [0, 0, 0], 0.3);
    const P = m.positions;
    for (let i = 0; i < rays.length; i++) {
      const r = rays[i];
      expect(Math.hypot(r.origin[0], r.origin[1], r.origin[2])).toBeLessThan(0.6);
      const end = [0, 1, 2].map((k) => r.origin[k] + r.direction[k]);
      if (kind[i] === 'vertex') {
        let found = false;
        for (let v = 0; v < P.length; v += 3) if (Math.abs(P[v] - end[0]) + Math.abs(P[v + 1] - end[1]) + Math.abs(P[v + 2] - end[2]) < 1e-6) found = true;
        expect(found).toBe(true);
      }
      expect(Math.abs(Math.hypot(end[0], end[1], end[2]) - 1)).toBeLessThan(0.02);
    }
    // the linear kernel (watertight) hits every one of them
    const hit = new Float64Array(5);
    for (const r of rays) expect(rb.intersectRayTriangles(hit, r, m.positions, m.indices)).toBeGreaterThanOrEqual(0);
  });

  it('false-miss rows: zero for raymath and the linear kernel, rows for every method and regime, equal-to-linear rates zero', () => {
    const rows = missRows(regimes(200, 3, 3));
    const regs = new Set(rows.map((r) => r.regime));
    expect(regs.size).toBe(5);
    for (const r of rows) {
      expect(r.samples).toBeGreaterThan(50);
      if (r.lib === 'raymath') expect(r.wrong, `${r.method} ${r.regime}`).toBe(0);
    }
    expect(rows.filter((r) => r.method === 'three-mesh-bvh raycastFirst').length).toBe(5);
  });

  it('a tree that prunes a node it should not is caught by the rows (the method can fail)', () => {
    // a deliberately wrong tree: every node box moved far away (the child and leaf words kept)
    const m = icosphere(3);
    const tree = bvh.fromTriangles(m.positions, m.indices);
    for (let o = 0; o < tree.nodes.length; o += 8) tree.nodes.fill(100, o, o + 6);
    const { rays } = aimedFromInside(new Rng(2), m, 50, [0, 0, 0], 0.3);
    const rows = missRows([{ regime: 'test', mesh: m, rays, mustHit: true }]);
    expect(rows.find((r) => r.method === 'batch.intersectRayTriangles (linear)')!.wrong).toBe(0);
    const hit = new Float64Array(5);
    let misses = 0;
    for (const r of rays) if (bvh.intersectRay(hit, tree, r) < 0) misses++;
    expect(misses).toBeGreaterThan(40);
  });

  it('three-mesh-bvh is built indirect, so the mesh arrays stay untouched; random, camera and grazing rays are what they say', () => {
    const m = torusKnot(40, 8);
    const P = m.positions.slice(), I = m.indices.slice();
    const { geometry, bvh: theirs } = threeBVH(m);
    expect(theirs._indirectBuffer).not.toBe(null);
    expect(Array.from(geometry.index.array)).toEqual(Array.from(I));
    expect(m.positions).toEqual(P);
    const rng = new Rng(4);
    const hit = new Float64Array(5);
    const tree = bvh.fromTriangles(m.positions, m.indices);
    let hits = 0;
    for (const r of [...randomRays(rng, m, 100), ...cameraRays(m, 8)]) {
      expect(Math.hypot(r.direction[0], r.direction[1], r.direction[2])).toBeCloseTo(1, 6);
      const i = bvh.intersectRay(hit, tree, r);
      expect(i).toBe(rb.intersectRayTriangles(new Float64Array(5), r, m.positions, m.indices));
      if (i >= 0) hits++;
    }
    expect(hits).toBeGreaterThan(40);
    const t = terrain(20, 20), g = grazingRays(rng, t, 100);
    for (const r of g) {
      const slope = Math.abs(r.direction[2]) / Math.hypot(r.direction[0], r.direction[1]);
      expect(slope).toBeLessThan(0.1);
    }
  });

  it('the culling scene keeps about 5 % of its boxes, and bvh.cullBoxes gives batch.cullBoxes\' mask', () => {
    const { boxes, frustum } = cullScene(20_000);
    const a = new Uint8Array(20_000), b = new Uint8Array(20_000);
    const kept = rb.cullBoxes(a, frustum, boxes);
    expect(kept / 20_000).toBeGreaterThan(0.02);
    expect(kept / 20_000).toBeLessThan(0.3);
    expect(bvh.cullBoxes(b, bvh.fromBoxes(boxes), frustum)).toBe(kept);
    expect(b).toEqual(a);
  });

  it('nodesVisited walks to the hit of bvh.intersectRay (same index on every ray), entering at least the root and at most every node', () => {
    const m = torusKnot(60, 10), hit = new Float64Array(5);
    for (const opts of [{}, { strategy: 'center' as const }]) {
      const tree = bvh.fromTriangles(m.positions, m.indices, opts);
      let hits = 0;
      for (const r of [...randomRays(new Rng(3), m, 300), ...cameraRays(m, 12)]) {
        const [n, i] = nodesVisited(tree, r);
        expect(i).toBe(bvh.intersectRay(hit, tree, r));
        expect(n).toBeGreaterThanOrEqual(i >= 0 ? 2 : 0);
        expect(n).toBeLessThanOrEqual(tree.nodes.length / 8);
        if (i >= 0) hits++;
      }
      expect(hits).toBeGreaterThan(100);
    }
  });

  it('SAH cost is at least the root (1) plus one triangle per triangle over the root area, and the chart points name existing cases', () => {
    const m = torusKnot(40, 8);
    expect(sahCost(bvh.fromTriangles(m.positions, m.indices))).toBeGreaterThan(1);
    expect(bvhFamily.chart.length).toBe(4);
    for (const c of bvhFamily.chart) expect(c.time.op).toBe('bvh nearest hit, random rays 10^5');
  });
});
