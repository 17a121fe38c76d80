import { describe, expect, it } from 'vitest';
import * as bvh from '../../src/accel/bvh.js';
import * as batch from '../../src/kernels/batch.js';
import * as tri from '../../src/geometry/triangle.js';
import * as frustum from '../../src/geometry/frustum.js';
import * as mat4 from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { icosphere, farGrid, aimedRays, subdividedCube, exactLineTriangle } from '../../oracle/triangle.js';
import type { Mesh } from '../../oracle/normals.js';

// RAYMATH_BVH_SEED=k reruns every random test of this file on other rays (0 by default).
const SEED = Number(process.env.RAYMATH_BVH_SEED ?? 0);
const seeded = (n: number): Rng => new Rng(n + 1000 * SEED);

interface R { origin: ArrayLike<number>; direction: ArrayLike<number>; tMax: number }

const STRATEGIES: bvh.BVHOptions[] = [{}, { strategy: 'center' }, { maxLeafSize: 1 }, { strategy: 'center', maxLeafSize: 1 }, { maxLeafSize: 13 }];

/** The linear kernel's answer (the oracle of every ray query): [index, t, b0, b1, b2] or [-1, Infinity]. */
function linear(ray: R, m: Mesh): number[] {
  const hit = new Float64Array(5).fill(NaN);
  const i = batch.intersectRayTriangles(hit, ray, m.positions, m.indices);
  return i < 0 ? [-1, Infinity] : Array.from(hit);
}

function viaTree(ray: R, tree: bvh.MeshBVH): number[] {
  const hit = new Float64Array(5).fill(NaN);
  const i = bvh.intersectRay(hit, tree, ray);
  expect(hit[0]).toBe(i);
  return i < 0 ? [-1, Infinity] : Array.from(hit);
}

/** Random rays from a sphere around the mesh into its box, and rays from inside it, some with a finite tMax. */
function randomRays(rng: Rng, m: Mesh, n: number): R[] {
  const P = m.positions;
  let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i += 3) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], P[i + k]); hi[k] = Math.max(hi[k], P[i + k]); }
  const c = lo.map((x, k) => (x + hi[k]) / 2), r = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  lo = lo.map(Math.fround); hi = hi.map(Math.fround);
  const rays: R[] = [];
  for (let i = 0; i < n; i++) {
    const u = rng.unitVec3();
    const inside = i % 3 === 0;
    const origin = Float32Array.from(inside ? [0, 1, 2].map((k) => rng.range(lo[k], hi[k])) : [0, 1, 2].map((k) => c[k] + r * u[k]));
    const target = [0, 1, 2].map((k) => rng.range(lo[k], hi[k]));
    const direction = Float32Array.from([0, 1, 2].map((k) => target[k] - origin[k]));
    rays.push({ origin, direction, tMax: i % 5 === 0 ? rng.range(0, 1.2) : Infinity });
  }
  return rays;
}

function meshes(): { name: string; mesh: Mesh; dist: number }[] {
  return [
    { name: 'icosphere', mesh: icosphere(3), dist: 0.5 },
    { name: 'jittered cube', mesh: subdividedCube(8, 1e-3), dist: 0.5 },
    { name: 'far grid (1e5)', mesh: farGrid(30, 30), dist: 3 },
    { name: 'icosphere at 1e5', mesh: icosphere(3, 1, [1e5, -3e4, 2e4]), dist: 0.5 },
  ];
}

describe('bvh.intersectRay', { timeout: 120_000 }, () => {
  it('equals batch.intersectRayTriangles bit for bit: random rays, from inside and outside, finite tMax, every strategy', () => {
    const rng = seeded(19);
    let hits = 0;
    for (const { mesh } of meshes()) {
      const rays = randomRays(rng, mesh, 400);
      for (const opts of STRATEGIES) {
        const tree = bvh.fromTriangles(mesh.positions, mesh.indices, opts);
        for (const r of rays) {
          const want = linear(r, mesh);
          expect(viaTree(r, tree)).toEqual(want);
          expect(bvh.intersectRayAny(tree, r)).toBe(want[0] >= 0);
          if (want[0] >= 0) hits++;
        }
      }
    }
    expect(hits).toBeGreaterThan(3000);
  });

  it('equals the linear kernel on rays at shared vertices and edge midpoints, from inside a closed icosphere and from outside (no false miss)', () => {
    for (const { mesh, dist } of meshes()) {
      const trees = STRATEGIES.map((o) => bvh.fromTriangles(mesh.positions, mesh.indices, o));
      const rays: R[] = aimedRays(mesh, 600, 3, dist);
      let misses = 0;
      for (const r of rays) {
        const want = linear(r, mesh);
        if (want[0] < 0) misses++;
        for (const t of trees) expect(viaTree(r, t)).toEqual(want);
      }
      expect(misses).toBeLessThan(rays.length);
    }
    const sphere = icosphere(4), center = [0, 0, 0];
    const tree = bvh.fromTriangles(sphere.positions, sphere.indices);
    const P = sphere.positions, I = sphere.indices;
    let n = 0;
    for (let t = 0; t < I.length / 3; t += 7) {
      const a = I[3 * t], b = I[3 * t + 1];
      for (const target of [[P[3 * a], P[3 * a + 1], P[3 * a + 2]], [0, 1, 2].map((k) => (P[3 * a + k] + P[3 * b + k]) / 2)]) {
        const r = { origin: Float32Array.from(center), direction: Float32Array.from(target), tMax: Infinity };
        const want = linear(r, sphere);
        expect(want[0]).toBeGreaterThanOrEqual(0); // the linear kernel is watertight
        expect(viaTree(r, tree)).toEqual(want);
        n++;
      }
    }
    expect(n).toBeGreaterThan(1000);
  });

  it('ties in t go to the lowest index (duplicated, reordered triangles), whatever the leaf order', () => {
    const m = icosphere(2);
    const I = m.indices, k = I.length / 3;
    const dup = new Uint32Array(3 * 3 * k);
    for (let t = 0; t < k; t++) {
      dup.set([I[3 * t], I[3 * t + 1], I[3 * t + 2]], 3 * t);
      dup.set([I[3 * t + 1], I[3 * t + 2], I[3 * t]], 3 * (k + t));
      dup.set([I[3 * t + 2], I[3 * t], I[3 * t + 1]], 3 * (2 * k + t));
    }
    const mesh = { positions: m.positions, indices: dup };
    const rng = seeded(4);
    const rays = [...randomRays(rng, mesh, 300), ...aimedRays(m, 200, 9, 0.7)];
    for (const opts of STRATEGIES) {
      const tree = bvh.fromTriangles(mesh.positions, mesh.indices, opts);
      for (const r of rays) expect(viaTree(r, tree)).toEqual(linear(r, mesh));
    }
  });

  it('grazing rays (in and near the planes of a grid), axis-parallel rays with zero direction components, tMax = 0, negative and NaN inputs', () => {
    const rng = seeded(8);
    const g = farGrid(20, 20, [0, 0, 0], 0.37);
    const cube = subdividedCube(6);
    for (const mesh of [g, cube]) {
      const tree = bvh.fromTriangles(mesh.positions, mesh.indices);
      const tree1 = bvh.fromTriangles(mesh.positions, mesh.indices, { maxLeafSize: 1, strategy: 'center' });
      const rays: R[] = [];
      for (let i = 0; i < 300; i++) {
        const o = [rng.range(-1.5, 8), rng.range(-1.5, 8), rng.range(-1.2, 1.2)];
        const d = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1) * 10 ** -rng.int(8)];
        rays.push({ origin: Float32Array.from(o), direction: Float32Array.from(d), tMax: Infinity });
        // axis-parallel, with signed zeros, origins on vertex planes
        const v = 3 * rng.int(mesh.positions.length / 3);
        const ax = rng.int(3), s = rng.next() < 0.5 ? 1 : -1;
        const dir = [rng.next() < 0.5 ? 0 : -0, rng.next() < 0.5 ? 0 : -0, rng.next() < 0.5 ? 0 : -0];
        dir[ax] = s;
        const org = [mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2]];
        org[ax] -= s * rng.range(-0.5, 2);
        rays.push({ origin: Float32Array.from(org), direction: Float32Array.from(dir), tMax: rng.next() < 0.3 ? 0 : Infinity });
      }
      // origins exactly on triangles with tMax = 0 and every direction
      for (let t = 0; t < mesh.indices.length / 3; t += 5) {
        const [a, b, c] = [0, 1, 2].map((k) => 3 * mesh.indices[3 * t + k]);
        const p = [0, 1, 2].map((k) => mesh.positions[a + k]);
        const q = [0, 1, 2].map((k) => (mesh.positions[a + k] + mesh.positions[b + k] + mesh.positions[c + k]) / 3);
        rays.push({ origin: Float32Array.from(p), direction: Float32Array.from(rng.unitVec3()), tMax: 0 });
        rays.push({ origin: Float32Array.from(q), direction: Float32Array.from(rng.unitVec3()), tMax: 0 });
      }
      rays.push({ origin: [0, 0, 1], direction: [0, 0, 0], tMax: Infinity });
      rays.push({ origin: [NaN, 0, 1], direction: [0, 0, -1], tMax: Infinity });
      rays.push({ origin: [0.5, 0.5, 1], direction: [0, NaN, -1], tMax: Infinity });
      rays.push({ origin: [0.5, 0.5, 1], direction: [0, 0, -1], tMax: NaN });
      rays.push({ origin: [0.5, 0.5, 1], direction: [0, 0, -1], tMax: -1 });
      rays.push({ origin: [0.5, 0.5, 1], direction: [1e-310, 0, -1e-309], tMax: Infinity });
      rays.push({ origin: [0.5, 0.5, 1e30], direction: [0, 0, -1], tMax: Infinity });
      rays.push({ origin: [0.5, 0.5, 1], direction: [0, 0, -Infinity], tMax: Infinity });
      for (const r of rays) {
        const want = linear(r, mesh);
        expect(viaTree(r, tree)).toEqual(want);
        expect(viaTree(r, tree1)).toEqual(want);
        expect(bvh.intersectRayAny(tree, r)).toBe(want[0] >= 0);
      }
    }
  });

  // directions in and near the triangles' planes, scaled from 1 to 1e-30; t = 0 exactly where the origin is on the hit triangle's plane
  it('origins on triangles (vertices and inner points): equal to the linear kernel, an exact t of 0 reported as 0', () => {
    const rng = seeded(99);
    // hits whose exact t is 0 (the origin on the hit triangle's plane: vertices always, inner
    // points when the rounding keeps them there) and hits reported at t = 0 with an exact t > 0
    let onPlane = 0, clamped = 0, hits = 0;
    for (const m of [icosphere(2), farGrid(12, 12), icosphere(2, 1, [1e5, 2e4, -3e4])]) {
      const trees = [bvh.fromTriangles(m.positions, m.indices), bvh.fromTriangles(m.positions, m.indices, { strategy: 'center', maxLeafSize: 1 })];
      const P = m.positions, I = m.indices, n = I.length / 3;
      const vertex = (t: number, k: number) => P.subarray(3 * I[3 * t + k], 3 * I[3 * t + k] + 3);
      for (const scale of [1, 1e-6, 1e-9, 1e-12, 1e-20, 1e-30, 1e9]) {
        for (let q = 0; q < 300; q++) {
          const t = rng.int(n), v = [0, 1, 2].map((k) => 3 * I[3 * t + k]);
          const w = [rng.next(), rng.next(), rng.next()], sw = w[0] + w[1] + w[2];
          // every other ray starts exactly at a vertex of the triangle
          const inner = [0, 1, 2].map((k) => (w[0] * P[v[0] + k] + w[1] * P[v[1] + k] + w[2] * P[v[2] + k]) / sw);
          const o = q % 2 === 1 ? Float32Array.from(vertex(t, q % 3)) : Float32Array.from(inner);
          const e1 = [0, 1, 2].map((k) => P[v[1] + k] - P[v[0] + k]), e2 = [0, 1, 2].map((k) => P[v[2] + k] - P[v[0] + k]);
          const nrm = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]], dn = Math.hypot(nrm[0], nrm[1], nrm[2]);
          const u = rng.unitVec3(), eps = 10 ** -rng.range(0, 9) * (rng.next() < 0.5 ? -1 : 1);
          const d = q % 3 === 0 ? Array.from(u) : [0, 1, 2].map((k) => e1[k] * u[0] + e2[k] * u[1] + (eps * nrm[k]) / dn);
          const r = { origin: o, direction: Float32Array.from(d.map((x) => x * scale)), tMax: q % 5 === 0 ? 0 : Infinity };
          const want = linear(r, m);
          for (const tree of trees) expect(viaTree(r, tree)).toEqual(want);
          if (want[0] < 0) continue;
          hits++;
          const exactT = exactLineTriangle(r.origin, r.direction, vertex(want[0], 0), vertex(want[0], 1), vertex(want[0], 2)).t;
          expect(exactT).not.toBe(null);
          const zero = exactT !== null && exactT.num === 0n;
          // the triangle rule: an exact t of 0 is reported as 0, and only a t at 0 can be clamped to 0
          if (zero) { expect(want[1]).toBe(0); onPlane++; } else if (want[1] === 0) clamped++;
        }
      }
    }
    expect(hits).toBeGreaterThan(3000);
    expect(onPlane).toBeGreaterThan(1500);
    expect(clamped).toBeLessThan(onPlane);
  });

  it('indices omitted means consecutive vertex triples; an empty mesh misses', () => {
    const m = icosphere(2);
    const flat = new Float32Array(m.indices.length * 3);
    for (let i = 0; i < m.indices.length; i++) flat.set(m.positions.subarray(3 * m.indices[i], 3 * m.indices[i] + 3), 3 * i);
    const tree = bvh.fromTriangles(flat);
    expect(tree.indices).toBe(null);
    const rng = seeded(5);
    for (const r of randomRays(rng, m, 200)) expect(viaTree(r, tree)).toEqual(linear(r, m));
    const empty = bvh.fromTriangles(new Float32Array(0));
    const hit = Float64Array.of(7, 7, 7, 7, 7);
    expect(bvh.intersectRay(hit, empty, { origin: [0, 0, 0], direction: [0, 0, 1], tMax: Infinity })).toBe(-1);
    expect(Array.from(hit)).toEqual([-1, Infinity, 7, 7, 7]);
    expect(bvh.intersectRayAny(empty, { origin: [0, 0, 0], direction: [0, 0, 1], tMax: Infinity })).toBe(false);
  });
});

describe('bvh build', () => {
  it('never writes the caller arrays (positions, indices, boxes compared before and after every call)', () => {
    const m = icosphere(3);
    const P = m.positions.slice(), I = m.indices.slice();
    const tree = bvh.fromTriangles(m.positions, m.indices);
    const rng = seeded(2);
    for (const r of randomRays(rng, m, 50)) { bvh.intersectRay(new Float64Array(5), tree, r); bvh.intersectRayAny(tree, r); }
    bvh.closestPoint(new Float64Array(5), tree, [0.1, 0.2, 0.3]);
    bvh.refit(tree);
    expect(m.positions).toEqual(P);
    expect(m.indices).toEqual(I);
    expect(tree.positions).toBe(m.positions);
    const boxes = randomBoxes(rng, 500), copy = boxes.slice();
    const bt = bvh.fromBoxes(boxes);
    bvh.queryRay(bt, { origin: [0, 0, 0], direction: [1, 0.5, 0.2], tMax: Infinity }, () => undefined);
    bvh.cullBoxes(new Uint8Array(500), bt, frustum.fromMatrix(frustum.create(), viewProjection([0, 0, 30], [0, 0, 0])));
    expect(boxes).toEqual(copy);
  });

  it('node bounds are float32 and contain their primitives exactly (double positions rounded outward), children inside parents', () => {
    const rng = seeded(3);
    const P = new Float64Array(2997);
    for (let i = 0; i < P.length; i++) P[i] = rng.range(-1, 1) * 10 ** rng.int(6) + 1 / 3;
    for (const opts of STRATEGIES) {
      const tree = bvh.fromTriangles(P, undefined, opts);
      const f = tree.nodes, u = new Uint32Array(f.buffer, f.byteOffset, f.length);
      const inside = (o: number, x: number, k: number) => f[o + k] <= x && x <= f[o + 3 + k];
      let leaves = 0, seen = 0;
      for (let n = 0; n < f.length / 8; n++) {
        const o = 8 * n;
        if (u[o + 7] & 0x80000000) {
          leaves++;
          const cnt = u[o + 7] & 0x7fffffff;
          expect(cnt).toBeLessThanOrEqual(opts.maxLeafSize ?? 4);
          for (let j = u[o + 6]; j < u[o + 6] + cnt; j++) {
            seen++;
            const t = tree.order[j];
            for (let v = 0; v < 9; v++) expect(inside(o, P[9 * t + v], v % 3)).toBe(true);
          }
        } else {
          for (const c of [n + 1, u[o + 6]]) for (let k = 0; k < 3; k++) expect(f[o + k] <= f[8 * c + k] && f[8 * c + 3 + k] <= f[o + 3 + k]).toBe(true);
        }
      }
      expect(seen).toBe(P.length / 9);
      expect(leaves).toBeGreaterThan(0);
      expect(f.byteLength / (f.length / 8)).toBe(32);
    }
  });

  it('bad input is a RangeError or TypeError at build naming the argument', () => {
    const P = Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0);
    expect(() => bvh.fromTriangles(P.subarray(0, 8))).toThrow(/positions length must be a multiple of 3/);
    expect(() => bvh.fromTriangles(P, Uint32Array.of(0, 1))).toThrow(/indices length must be a multiple of 3/);
    expect(() => bvh.fromTriangles(P, Uint32Array.of(0, 1, 3))).toThrow(/indices\[2\] must be an integer vertex index/);
    expect(() => bvh.fromTriangles(P, [0, 1, 1.5])).toThrow(RangeError);
    expect(() => bvh.fromTriangles(Float32Array.of(0, 0, 0, 1, NaN, 0, 0, 1, 0))).toThrow(TypeError);
    expect(() => bvh.fromTriangles(Float32Array.of(0, 0, 0, 1, NaN, 0, 0, 1, 0))).toThrow(/positions\[4\] must be a finite number/);
    expect(() => bvh.fromTriangles([0, 0, 0, 1, Infinity, 0, 0, 1, 0])).toThrow(TypeError);
    expect(() => bvh.fromTriangles([0, 0, 0, 1, 1e39, 0, 0, 1, 0])).toThrow(/positions\[4\] = 1e\+39 is beyond the float32 range/);
    expect(() => bvh.fromTriangles(P, [0, NaN, 1])).toThrow(TypeError);
    expect(() => bvh.fromBoxes([0, 0, 0, 1, -1e39, 1])).toThrow(RangeError);
    expect(() => bvh.fromTriangles([0, 0, 0, 1, 0, 0, 0, 1, '0'] as unknown as number[])).toThrow(TypeError);
    expect(() => bvh.fromTriangles(null as unknown as number[])).toThrow(TypeError);
    expect(() => bvh.fromTriangles(P, null, { strategy: 'median' as 'sah' })).toThrow(/options.strategy/);
    expect(() => bvh.fromTriangles(P, null, { maxLeafSize: 0 })).toThrow(/options.maxLeafSize/);
    expect(() => bvh.fromTriangles(P, null, { maxLeafSize: 2.5 })).toThrow(RangeError);
    expect(() => bvh.fromBoxes(Float32Array.of(0, 0, 0, 1, NaN, 1))).toThrow(TypeError);
    expect(() => bvh.fromBoxes(Float32Array.of(0, 0, 0, 1, NaN, 1))).toThrow(/boxes\[4\] must be a number, got NaN/);
    expect(() => bvh.fromBoxes([0, 0, 0, 1, '1', 1] as unknown as number[])).toThrow(TypeError);
    expect(() => bvh.fromBoxes(new Float32Array(12), 3)).toThrow(/count/);
    expect(() => bvh.refit(bvh.fromTriangles(P), P.subarray(0, 6))).toThrow(/positions must have 9/);
    expect(() => bvh.refit(bvh.fromTriangles(P), Float32Array.of(0, 0, 0, 1, 0, NaN, 0, 1, 0))).toThrow(TypeError);
    expect(() => bvh.refit(bvh.fromTriangles(P), Float64Array.of(0, 0, 0, 1, 0, 1e39, 0, 1, 0))).toThrow(RangeError);
    expect(() => bvh.refit(bvh.fromBoxes([0, 0, 0, 1, 1, 1]), [0, 0, 0, 1, 1e39, 1])).toThrow(RangeError);
    expect(() => bvh.refit(bvh.fromBoxes([0, 0, 0, 1, 1, 1]), [0, 0, 0, 1, NaN, 1])).toThrow(TypeError);
  });

  it('fromData(structuredClone(tree)) reopens a tree that answers the same, without a rebuild', () => {
    const m = icosphere(3);
    const tree = bvh.fromTriangles(m.positions, m.indices);
    const again = bvh.fromData(structuredClone(tree)) as bvh.MeshBVH;
    expect(again).toBeInstanceOf(bvh.MeshBVH);
    expect(again.nodes).toEqual(tree.nodes);
    const rng = seeded(6);
    for (const r of randomRays(rng, m, 200)) expect(viaTree(r, again)).toEqual(viaTree(r, tree));
    const boxes = randomBoxes(rng, 300);
    const bt = bvh.fromBoxes(boxes);
    const bt2 = bvh.fromData(structuredClone(bt)) as bvh.BoxBVH;
    expect(bt2).toBeInstanceOf(bvh.BoxBVH);
    const f = frustum.fromMatrix(frustum.create(), viewProjection([0, 0, 30], [0, 0, 0]));
    const m1 = new Uint8Array(300), m2 = new Uint8Array(300);
    expect(bvh.cullBoxes(m2, bt2, f)).toBe(bvh.cullBoxes(m1, bt, f));
    expect(m2).toEqual(m1);
    expect(() => bvh.fromData({ ...structuredClone(tree), kind: 'x' as 'mesh' })).toThrow(RangeError);
    expect(() => bvh.fromData({ ...structuredClone(tree), nodes: new Float32Array(3) })).toThrow(TypeError);
  });
});

describe('bvh trees as values', () => {
  const bitsOf = (f: Float32Array) => Array.from(new Uint32Array(f.buffer, f.byteOffset, f.length));
  it('toJSON / fromJSON and clone give the same nodes bit for bit, the same order and primitives, and the same answers', () => {
    const rng = seeded(41);
    const m = icosphere(3);
    const boxes = randomBoxes(rng, 400);
    boxes.set([-Infinity, -0, 1, Infinity, 0, 2], 6 * 3);
    for (const opts of STRATEGIES) {
      const tree = bvh.fromTriangles(m.positions, m.indices, opts);
      const back = bvh.MeshBVH.fromJSON(JSON.parse(JSON.stringify(tree)));
      const copy = tree.clone();
      expect(copy.positions).toBe(tree.positions);
      expect(copy.nodes).not.toBe(tree.nodes);
      for (const t of [back, copy]) {
        expect(bitsOf(t.nodes)).toEqual(bitsOf(tree.nodes));
        expect(t.order).toEqual(tree.order);
        expect([t.count, t.depth]).toEqual([tree.count, tree.depth]);
        expect(Array.from(t.positions)).toEqual(Array.from(m.positions));
        expect(Array.from(t.indices ?? [])).toEqual(Array.from(m.indices));
        for (const r of randomRays(rng, m, 60)) expect(viaTree(r, t)).toEqual(viaTree(r, tree));
      }
      const bt = bvh.fromBoxes(boxes, undefined, opts);
      const bb = bvh.BoxBVH.fromJSON(JSON.parse(JSON.stringify(bt)));
      for (const t of [bb, bt.clone()]) {
        expect(bitsOf(t.nodes)).toEqual(bitsOf(bt.nodes));
        expect(t.order).toEqual(bt.order);
        expect(Array.from(t.boxes).map((x) => Object.is(x, -0))).toEqual(Array.from(boxes).map((x) => Object.is(x, -0)));
        expect(Array.from(t.boxes)).toEqual(Array.from(boxes));
      }
    }
    // a mesh without indices, and the empty tree
    const flat = bvh.fromTriangles([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(bvh.MeshBVH.fromJSON(JSON.parse(JSON.stringify(flat))).indices).toBe(null);
    const empty = bvh.fromBoxes([]);
    expect(bitsOf(bvh.BoxBVH.fromJSON(JSON.parse(JSON.stringify(empty))).nodes)).toEqual(bitsOf(empty.nodes));
  });

  it('fromJSON refuses a broken tree (links out of range, another kind, bad numbers) with a TypeError or RangeError', () => {
    const json = JSON.parse(JSON.stringify(bvh.fromTriangles(icosphere(1).positions, icosphere(1).indices)));
    const bad = (patch: Record<string, unknown>) => () => bvh.MeshBVH.fromJSON({ ...json, ...patch });
    expect(bad({})).not.toThrow();
    expect(bad({ kind: 'boxes' })).toThrow(RangeError);
    expect(bad({ links: json.links.map((x: number, i: number) => (i === 0 ? 1 : x)) })).toThrow(/links\[0\.\.1\]/);
    expect(bad({ links: json.links.map((x: number, i: number) => (i === json.links.length - 1 ? x + 1000 : x)) })).toThrow(RangeError);
    expect(bad({ order: json.order.map((x: number, i: number) => (i === 0 ? json.count : x)) })).toThrow(/order\[0\]/);
    expect(bad({ bounds: json.bounds.slice(1) })).toThrow(RangeError);
    expect(bad({ positions: null })).toThrow(TypeError);
    expect(bad({ indices: json.indices.map((x: number, i: number) => (i === 2 ? 1e6 : x)) })).toThrow(/indices\[2\]/);
    expect(() => bvh.BoxBVH.fromJSON(json)).toThrow(RangeError);
    expect(() => bvh.MeshBVH.fromJSON(null)).toThrow(TypeError);
  });

  it('a Set or generator is read once into a Float64Array the tree refers to; an array-like is referenced as it is', () => {
    const P = [1, -2, 3.5, 4, 5, 6, 7, 8.5, -9];
    function* gen() { yield* P; }
    const t = bvh.fromTriangles(gen());
    expect(t.positions).toBeInstanceOf(Float64Array);
    expect(Array.from(t.positions)).toEqual(P);
    expect(bvh.fromTriangles(P).positions).toBe(P);
    expect(Array.from(bvh.fromBoxes(new Set([1, -2, 3.5, 4, 5, 6])).boxes)).toEqual([1, -2, 3.5, 4, 5, 6]);
    expect(() => bvh.fromTriangles({} as unknown as number[])).toThrow(TypeError);
  });
});

function randomBoxes(rng: Rng, n: number, spread = 20): Float32Array {
  const b = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    const c = [rng.range(-spread, spread), rng.range(-spread, spread), rng.range(-spread, spread)];
    const h = [rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)];
    if (i % 50 === 7) h[1] = -0.01; // an empty (inverted) box now and then
    for (let k = 0; k < 3; k++) { b[6 * i + k] = c[k] - h[k]; b[6 * i + 3 + k] = c[k] + h[k]; }
  }
  return b;
}

function viewProjection(eye: number[], target: number[], fov = 0.4): Float32Array {
  const v = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const p = mat4.perspective(mat4.create(), fov, 1.3, 0.5, 60);
  return mat4.multiply(mat4.create(), p, v) as Float32Array;
}

describe('bvh.queryRay and bvh.cullBoxes', { timeout: 60_000 }, () => {
  it('queryRay visits every box batch.intersectRayBoxes hits, with its t, in nondecreasing tEnter; visit can end the walk early', () => {
    const rng = seeded(12);
    for (const opts of STRATEGIES) {
      const boxes = randomBoxes(rng, 800);
      const tree = bvh.fromBoxes(boxes, undefined, opts);
      const outT = new Float64Array(800);
      for (let q = 0; q < 120; q++) {
        const origin = Float32Array.from(q % 4 === 0 ? [boxes[6 * q], boxes[6 * q + 1], boxes[6 * q + 2]] : rng.vec3(-30, 30));
        const ray = { origin, direction: Float32Array.from(q % 7 === 0 ? [0, 1, -0] : rng.unitVec3()), tMax: q % 3 === 0 ? rng.range(0, 40) : Infinity };
        batch.intersectRayBoxes(outT, ray, boxes);
        const want = new Map<number, number>();
        outT.forEach((t, i) => { if (t !== Infinity) want.set(i, t); });
        const got = new Map<number, number>();
        let last = -Infinity;
        bvh.queryRay(tree, ray, (i, t) => {
          expect(t).toBeGreaterThanOrEqual(last);
          expect(got.has(i)).toBe(false);
          last = t; got.set(i, t);
        });
        expect(got).toEqual(want);
        // early end: the visitor shrinks tMax to the third box's entry
        const sorted = [...want.values()].sort((a, b) => a - b);
        if (sorted.length >= 3) {
          const cut = sorted[2];
          const seen: number[] = [];
          bvh.queryRay(tree, ray, (_i, t) => { seen.push(t); return seen.length === 3 ? t : undefined; });
          expect(seen).toEqual(sorted.filter((t) => t <= cut));
        }
      }
    }
  });

  it('cullBoxes gives the mask and count of batch.cullBoxes bit for bit (frusta of many cameras, boxes straddling planes, empty boxes)', () => {
    const rng = seeded(13);
    for (const opts of STRATEGIES) {
      const boxes = randomBoxes(rng, 3000, 40);
      const tree = bvh.fromBoxes(boxes, undefined, opts);
      const a = new Uint8Array(3000), b = new Uint8Array(3000);
      for (let q = 0; q < 40; q++) {
        const eye = rng.vec3(-50, 50), target = rng.vec3(-10, 10);
        const f = frustum.fromMatrix(frustum.create(), viewProjection(Array.from(eye), Array.from(target), rng.range(0.1, 1.5)));
        a.fill(7); b.fill(9);
        const kb = batch.cullBoxes(a, f, boxes);
        expect(bvh.cullBoxes(b, tree, f)).toBe(kb);
        expect(b).toEqual(a);
      }
      // boxes made to touch the planes: corners of one frustum's boxes on its near plane
      const f = frustum.fromMatrix(frustum.create(), viewProjection([0, 0, 30], [0, 0, 0]));
      a.fill(7); b.fill(9);
      expect(bvh.cullBoxes(b, tree, f)).toBe(batch.cullBoxes(a, f, boxes));
      expect(b).toEqual(a);
    }
  });
});

describe('bvh over empty and unbounded boxes', () => {
  it('cullBoxes and queryRay equal batch with empty boxes (aabb.create()\'s ±Infinity) and boxes reaching to infinity', () => {
    const rng = seeded(17);
    const boxes = randomBoxes(rng, 1200, 40);
    for (let i = 0; i < 1200; i += 37) boxes.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity], 6 * i);
    const withInf = boxes.slice();
    for (let i = 5; i < 1200; i += 101) withInf[6 * i + (i % 6)] = i % 6 < 3 ? -Infinity : Infinity;
    withInf.set([-Infinity, -Infinity, -Infinity, -Infinity, -Infinity, -Infinity], 6 * 11);
    for (const b of [boxes, withInf]) {
      for (const opts of [{}, { strategy: 'center' as const, maxLeafSize: 1 }]) {
        const tree = bvh.fromBoxes(b, undefined, opts);
        expect(tree.unbounded).toBe(b === withInf);
        const m1 = new Uint8Array(1200), m2 = new Uint8Array(1200);
        for (let q = 0; q < 30; q++) {
          const f = frustum.fromMatrix(frustum.create(), viewProjection(Array.from(rng.vec3(-50, 50)), Array.from(rng.vec3(-10, 10)), rng.range(0.1, 1.5)));
          m1.fill(7); m2.fill(9);
          expect(bvh.cullBoxes(m2, tree, f)).toBe(batch.cullBoxes(m1, f, b));
          expect(m2).toEqual(m1);
        }
        const outT = new Float64Array(1200);
        for (let q = 0; q < 30; q++) {
          const ray = { origin: Float32Array.from(rng.vec3(-30, 30)), direction: Float32Array.from(rng.unitVec3()), tMax: Infinity };
          batch.intersectRayBoxes(outT, ray, b);
          const want = new Map<number, number>();
          outT.forEach((t, i) => { if (t !== Infinity) want.set(i, t); });
          const got = new Map<number, number>();
          let last = -Infinity;
          bvh.queryRay(tree, ray, (i, t) => { expect(t).toBeGreaterThanOrEqual(last); last = t; got.set(i, t); });
          expect(got).toEqual(want);
        }
      }
    }
  });
});

describe('bvh.refit and bvh.closestPoint', { timeout: 60_000 }, () => {
  it('refit after deformation: same answers as a fresh build and as the linear kernel on the moved mesh', () => {
    const m = icosphere(3);
    const tree = bvh.fromTriangles(m.positions, m.indices);
    const moved = m.positions.slice();
    for (let i = 0; i < moved.length; i += 3) { const s = 1 + 0.3 * Math.sin(7 * moved[i + 1]); moved[i] *= s; moved[i + 2] *= 2 - s; }
    bvh.refit(tree, moved);
    expect(tree.positions).toBe(moved);
    const mm = { positions: moved, indices: m.indices };
    const rng = seeded(21);
    for (const r of [...randomRays(rng, mm, 300), ...aimedRays(mm, 200, 2, 0.5)]) expect(viaTree(r, tree)).toEqual(linear(r, mm));
    // boxes: refit after moving every box
    const boxes = randomBoxes(rng, 500);
    const bt = bvh.fromBoxes(boxes);
    const nb = boxes.map((x, i) => x + (i % 6 < 3 ? 0 : 0) + Math.sin(Math.floor(i / 6)) * 5);
    bvh.refit(bt, nb);
    const f = frustum.fromMatrix(frustum.create(), viewProjection([0, 0, 30], [0, 0, 0]));
    const a = new Uint8Array(500), b = new Uint8Array(500);
    expect(bvh.cullBoxes(b, bt, f)).toBe(batch.cullBoxes(a, f, nb));
    expect(b).toEqual(a);
  });

  it('closestPoint equals brute force: the minimum distance, triangle.closestPoint of that triangle, maxDistance inclusive', () => {
    const rng = seeded(31);
    for (const mesh of [icosphere(3), farGrid(20, 20), subdividedCube(5, 1e-3)]) {
      const P = mesh.positions, I = mesh.indices;
      const n = I.length / 3;
      const q = new Float64Array(3), va = new Float64Array(3), vb = new Float64Array(3), vc = new Float64Array(3);
      const brute = (p: ArrayLike<number>, maxD: number): number[] => {
        let best = -1, bd = maxD, pt: number[] = [];
        for (let t = 0; t < n; t++) {
          for (const [v, k] of [[va, 0], [vb, 1], [vc, 2]] as const) v.set(P.subarray(3 * I[3 * t + k], 3 * I[3 * t + k] + 3));
          tri.closestPoint(q, p, va, vb, vc);
          const d = Math.sqrt((q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2 + (q[2] - p[2]) ** 2);
          if (d < bd || (d === bd && best < 0)) { best = t; bd = d; pt = Array.from(q); }
        }
        return best < 0 ? [-1] : [best, ...pt, bd];
      };
      for (const opts of [{}, { strategy: 'center' as const, maxLeafSize: 1 }]) {
        const tree = bvh.fromTriangles(P, I, opts);
        const c = [P[0], P[1], P[2]];
        for (let i = 0; i < 150; i++) {
          const p = [0, 1, 2].map((k) => c[k] + rng.range(-3, 3));
          const want = brute(p, Infinity);
          const out = new Float64Array(5).fill(NaN);
          expect(bvh.closestPoint(out, tree, p)).toBe(want[0]);
          expect(Array.from(out)).toEqual(want);
          // maxDistance exactly the minimum is inclusive; just below it misses
          expect(bvh.closestPoint(out, tree, p, want[4])).toBe(want[0]);
          const below = want[4] * (1 - 2 ** -40);
          expect(bvh.closestPoint(out, tree, p, below)).toBe(brute(p, below)[0]);
        }
      }
    }
  });
});
