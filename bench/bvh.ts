/**
 * Scenes: raymath/bvh against three-mesh-bvh (its `MeshBVH` built with `indirect: true`, so its
 * index buffer stays untouched, as raymath's never is written) on the same meshes and rays, and
 * against the linear kernels it must agree with. Meshes: three's TorusKnotGeometry at 10^5 and
 * 10^6 triangles (the 10^6 cases are left out of --quick), a closed icosphere (81,920 triangles) and
 * a terrain grid far from the origin (about 10^5 triangles). Timed: build (raymath SAH and centre
 * against three-mesh-bvh's CENTER), nearest hit for random rays (from a sphere into the box) and
 * camera rays (a grid through a pinhole) against `raycastFirst`, any-hit, `cullBoxes` over 10^5
 * boxes against `batch.cullBoxes`, `refit` per triangle. Errors: false misses of rays aimed at
 * vertices and edge midpoints of closed meshes from inside, at the origin and at 10^5, and grazing
 * rays, each against the linear kernel's answer.
 */
import { do_not_optimize } from 'mitata';
import * as THREE from 'three';
import * as MB from 'three-mesh-bvh';
import * as bvh from '../src/accel/bvh.js';
import * as rb from '../src/kernels/batch.js';
import * as fr from '../src/geometry/frustum.js';
import * as mat4 from '../src/core/mat4.js';
import * as tri from '../src/geometry/triangle.js';
import { Rng } from '../oracle/rng.js';
import { icosphere, adjacency } from '../oracle/triangle.js';
import type { Mesh } from '../oracle/normals.js';
import type { SpeedCase } from './harness.js';
import { Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

export interface BenchRay {
  origin: Float32Array;
  direction: Float32Array;
  tMax: number;
}

const QUICK = process.argv.includes('--quick');
const NEAREST = 'bvh: nearest hit';
/** Rays per timed call of a ray case. */
export const RAYS = 256;
export const CULL_N = 100_000;

/** Positions and index of three's TorusKnotGeometry(1, 0.3, tubular, radial): 2·tubular·radial triangles. */
export function torusKnot(tubular: number, radial: number): Mesh {
  const g = new THREE.TorusKnotGeometry(1, 0.3, tubular, radial);
  return { positions: Float32Array.from(g.attributes.position.array), indices: Uint32Array.from(g.index.array) };
}

/** A height-field grid of w×h quads (2wh triangles) with its corner at `origin` (far from 0). */
export function terrain(w: number, h: number, origin: readonly number[] = [1e5, -7.3e4, 3.1e4], step = 0.37): Mesh {
  const rng = new Rng(11);
  const P = new Float32Array(3 * (w + 1) * (h + 1)),
    I = new Uint32Array(6 * w * h);
  for (let j = 0, v = 0; j <= h; j++)
    for (let i = 0; i <= w; i++, v++) {
      P[3 * v] = origin[0] + i * step;
      P[3 * v + 1] = origin[1] + j * step;
      P[3 * v + 2] = origin[2] + 0.3 * Math.sin(0.1 * i) + 0.2 * Math.cos(0.13 * j) + rng.range(-0.05, 0.05);
    }
  for (let j = 0, t = 0; j < h; j++)
    for (let i = 0; i < w; i++) {
      const a = j * (w + 1) + i,
        b = a + 1,
        c = a + w + 1,
        d = c + 1;
      I.set([a, b, d, a, d, c], 6 * t++);
    }
  return { positions: P, indices: I };
}

function bounds(m: Mesh): { lo: number[]; hi: number[]; c: number[]; r: number } {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < m.positions.length; i += 3)
    for (let k = 0; k < 3; k++) {
      const x = m.positions[i + k];
      if (x < lo[k]) lo[k] = x;
      if (x > hi[k]) hi[k] = x;
    }
  const c = lo.map((x, k) => (x + hi[k]) / 2);
  return { lo, hi, c, r: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2 };
}

/** Rays from a sphere around the mesh towards random points of its box. */
export function randomRays(rng: Rng, m: Mesh, n: number): BenchRay[] {
  const { lo, hi, c, r } = bounds(m);
  const out: BenchRay[] = [];
  for (let i = 0; i < n; i++) {
    const u = rng.unitVec3();
    const origin = Float32Array.from([0, 1, 2].map((k) => c[k] + 1.5 * r * u[k]));
    const target = [0, 1, 2].map((k) => rng.range(lo[k], hi[k]));
    const d = [0, 1, 2].map((k) => target[k] - origin[k]),
      l = Math.hypot(d[0], d[1], d[2]);
    out.push({ origin, direction: Float32Array.from(d.map((x) => x / l)), tMax: Infinity });
  }
  return out;
}

/** A side×side grid of rays through a pinhole at 2.5 radii from the centre, 30° field of view. */
export function cameraRays(m: Mesh, side: number): BenchRay[] {
  const { c, r } = bounds(m);
  const eye = [c[0] + 0.3 * r, c[1] + 0.5 * r, c[2] + 2.5 * r];
  const f = [c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]],
    fl = Math.hypot(f[0], f[1], f[2]);
  const fw = f.map((x) => x / fl);
  let right = [fw[2], 0, -fw[0]];
  const rl = Math.hypot(right[0], right[1], right[2]);
  right = right.map((x) => x / rl);
  const up = [right[1] * fw[2] - right[2] * fw[1], right[2] * fw[0] - right[0] * fw[2], right[0] * fw[1] - right[1] * fw[0]];
  const s = Math.tan((30 * Math.PI) / 360),
    out: BenchRay[] = [];
  for (let j = 0; j < side; j++)
    for (let i = 0; i < side; i++) {
      const x = ((i + 0.5) / side) * 2 - 1,
        y = ((j + 0.5) / side) * 2 - 1;
      const d = [0, 1, 2].map((k) => fw[k] + s * (x * right[k] + y * up[k])),
        l = Math.hypot(d[0], d[1], d[2]);
      out.push({ origin: Float32Array.from(eye), direction: Float32Array.from(d.map((v) => v / l)), tMax: Infinity });
    }
  return out;
}

/**
 * Rays from points inside a closed mesh (near `inside`) aimed exactly at its vertices (even) and
 * edge midpoints (odd): each must hit. The direction is the float32 target minus the float32 origin.
 */
export function aimedFromInside(rng: Rng, m: Mesh, n: number, inside: readonly number[], spread: number): { rays: BenchRay[]; kind: ('vertex' | 'edge')[] } {
  const P = m.positions,
    { edges } = adjacency(m),
    rays: BenchRay[] = [],
    kind: ('vertex' | 'edge')[] = [];
  const nv = P.length / 3;
  for (let i = 0; i < n; i++) {
    let target: number[];
    if (i % 2 === 0) {
      const v = rng.int(nv);
      target = [P[3 * v], P[3 * v + 1], P[3 * v + 2]];
      kind.push('vertex');
    } else {
      const [a, b] = edges[rng.int(edges.length)];
      target = [0, 1, 2].map((k) => Math.fround((P[3 * a + k] + P[3 * b + k]) / 2));
      kind.push('edge');
    }
    const origin = Float32Array.from([0, 1, 2].map((k) => inside[k] + rng.range(-spread, spread)));
    rays.push({ origin, direction: Float32Array.from([0, 1, 2].map((k) => target[k] - origin[k])), tMax: Infinity });
  }
  return { rays, kind };
}

/** Grazing rays: from above a terrain, at 10⁻²…10⁻⁶ rad from its mean plane, towards a random point of it. */
export function grazingRays(rng: Rng, m: Mesh, n: number): BenchRay[] {
  const { lo, hi } = bounds(m),
    out: BenchRay[] = [];
  for (let i = 0; i < n; i++) {
    const target = [rng.range(lo[0], hi[0]), rng.range(lo[1], hi[1]), (lo[2] + hi[2]) / 2];
    const a = rng.range(0, 2 * Math.PI),
      e = 10 ** -rng.range(2, 6),
      L = 0.4 * (hi[0] - lo[0]);
    const origin = Float32Array.from([target[0] - L * Math.cos(a), target[1] - L * Math.sin(a), target[2] + L * e]);
    out.push({ origin, direction: Float32Array.from([0, 1, 2].map((k) => target[k] - origin[k])), tMax: Infinity });
  }
  return out;
}

/** three-mesh-bvh's tree over the same arrays (copies, so its build cannot touch ours). */
export function threeBVH(m: Mesh, strategy: number = MB.CENTER): { geometry: any; bvh: any } {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(m.positions.slice(), 3));
  geometry.setIndex(new THREE.BufferAttribute(m.indices.slice(), 1));
  return { geometry, bvh: new MB.MeshBVH(geometry, { strategy, indirect: true }) };
}

function threeRays(rays: readonly BenchRay[]): any[] {
  return rays.map(
    (r) =>
      new THREE.Ray(new THREE.Vector3(r.origin[0], r.origin[1], r.origin[2]), new THREE.Vector3(r.direction[0], r.direction[1], r.direction[2]).normalize()),
  );
}

/** SAH cost of a tree relative to its root (inner node 1, triangle test 1, areas over the root's). */
export function sahCost(tree: bvh.MeshBVH | bvh.BoxBVH): number {
  const f = tree.nodes,
    u = new Uint32Array(f.buffer, f.byteOffset, f.length);
  const area = (o: number) => {
    const x = f[o + 3] - f[o],
      y = f[o + 4] - f[o + 1],
      z = f[o + 5] - f[o + 2];
    return x * y + y * z + z * x;
  };
  const root = area(0);
  let cost = 0;
  for (let o = 0; o < f.length; o += 8) cost += (area(o) / root) * (u[o + 7] & 0x80000000 ? u[o + 7] & 0x7fffffff : 1);
  return cost;
}

/**
 * Nodes a nearest-child-first walk enters for one ray (a measure of the tree, as in the SAH
 * literature): float64 slab tests on the node boxes, leaves by `triangle.intersectRay`, a waiting
 * node skipped once the nearest hit is nearer than its entry. The walk of `bvh.intersectRay` does
 * the same on boxes grown by its margin (a few more nodes at most); returns [nodes, hit index].
 */
export function nodesVisited(tree: bvh.MeshBVH, ray: BenchRay): [number, number] {
  const f = tree.nodes,
    u = tree.nodeInfo,
    P = tree.positions,
    I = tree.indices!,
    o = ray.origin,
    d = ray.direction;
  const inv = [1 / d[0], 1 / d[1], 1 / d[2]];
  const enter = (n: number, tLim: number): number => {
    let t0 = 0,
      t1 = tLim;
    for (let k = 0; k < 3; k++) {
      const a = (f[8 * n + k] - o[k]) * inv[k],
        b = (f[8 * n + 3 + k] - o[k]) * inv[k];
      const lo = a < b ? a : b,
        hi = a < b ? b : a;
      if (lo > t0) t0 = lo;
      if (hi < t1) t1 = hi;
    }
    return t0 <= t1 ? t0 : Infinity;
  };
  const va = new Float64Array(3),
    vb = new Float64Array(3),
    vc = new Float64Array(3);
  let best = -1,
    tBest = ray.tMax,
    visited = 0;
  const stack: [number, number][] = [[0, enter(0, tBest)]];
  while (stack.length > 0) {
    const [n, t] = stack.pop()!;
    if (t === Infinity || t > tBest) continue;
    visited++;
    const w = u[8 * n + 7];
    if (w & 0x80000000) {
      for (let j = u[8 * n + 6], e = j + (w & 0x7fffffff); j < e; j++) {
        const i = tree.order[j];
        for (const [v, k] of [
          [va, 0],
          [vb, 1],
          [vc, 2],
        ] as const) {
          const b = 3 * I[3 * i + k];
          v[0] = P[b];
          v[1] = P[b + 1];
          v[2] = P[b + 2];
        }
        const th = tri.intersectRay(ray, va, vb, vc);
        if (th !== Infinity && (th < tBest || best < 0 || (th === tBest && i < best))) {
          best = i;
          tBest = th;
        }
      }
    } else {
      const l = n + 1,
        r = u[8 * n + 6],
        tl = enter(l, tBest),
        tr = enter(r, tBest);
      // nearest child on top of the stack
      if (tl <= tr) {
        stack.push([r, tr], [l, tl]);
      } else {
        stack.push([l, tl], [r, tr]);
      }
    }
  }
  return [visited, best];
}

/** 10^5 small boxes in a 200-unit cube and a frustum that keeps about 5 % of them. */
export function cullScene(n: number): { boxes: Float32Array; frustum: fr.Frustum } {
  const rng = new Rng(0xb0c5),
    boxes = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 3; k++) {
      const c = rng.range(-100, 100),
        h = rng.range(0.05, 0.8);
      boxes[6 * i + k] = c - h;
      boxes[6 * i + 3 + k] = c + h;
    }
  }
  const v = mat4.lookAt(mat4.create(), [0, 0, -120], [10, 5, 0], [0, 1, 0]);
  const p = mat4.perspective(mat4.create(), 0.27, 1.5, 0.5, 260);
  return { boxes, frustum: fr.Frustum.fromMatrix(mat4.multiply(mat4.create(), p, v), 'NO') };
}

interface Scene {
  name: string;
  mesh: Mesh;
  big: boolean;
}
function scenes(): Scene[] {
  const out: Scene[] = [{ name: 'TorusKnot 10^5', mesh: torusKnot(1000, 50), big: false }];
  if (!QUICK) out.push({ name: 'TorusKnot 10^6', mesh: torusKnot(5000, 100), big: true });
  return out;
}

function rayCases(op: string, rays: BenchRay[], m: Mesh, sah: bvh.MeshBVH, center: bvh.MeshBVH, theirs: any, linear: boolean): SpeedCase[] {
  const hit = new Float64Array(5),
    tr = threeRays(rays),
    n = rays.length;
  const cases: SpeedCase[] = [
    {
      op,
      method: 'bvh.intersectRay (SAH)',
      lib: 'raymath',
      calls: n,
      note: `${m.indices.length / 3} triangles, ${n} rays`,
      fn: () => {
        let s = 0;
        for (let i = 0; i < n; i++) s += bvh.intersectRay(hit, sah, rays[i]);
        do_not_optimize(s);
      },
    },
    {
      op,
      method: 'bvh.intersectRay (center)',
      lib: 'raymath',
      calls: n,
      fn: () => {
        let s = 0;
        for (let i = 0; i < n; i++) s += bvh.intersectRay(hit, center, rays[i]);
        do_not_optimize(s);
      },
    },
    {
      op,
      method: 'three-mesh-bvh raycastFirst',
      lib: 'three',
      calls: n,
      note: 'CENTER, indirect: true, DoubleSide',
      fn: () => {
        let s = 0;
        for (let i = 0; i < n; i++) if (theirs.raycastFirst(tr[i], THREE.DoubleSide)) s++;
        do_not_optimize(s);
      },
    },
  ];
  if (linear)
    cases.push({
      op,
      method: 'batch.intersectRayTriangles (linear)',
      lib: 'raymath',
      calls: 2,
      fn: () => {
        do_not_optimize(rb.intersectRayTriangles(hit, rays[0], m.positions, m.indices) + rb.intersectRayTriangles(hit, rays[1], m.positions, m.indices));
      },
    });
  return cases;
}

function speed(): SpeedCase[] {
  const cases: SpeedCase[] = [];
  for (const s of scenes()) {
    const m = s.mesh,
      tris = m.indices.length / 3,
      tag = s.big ? '10^6' : '10^5';
    const sah = bvh.fromTriangles(m.positions, m.indices),
      center = bvh.fromTriangles(m.positions, m.indices, { strategy: 'center' });
    const theirs = threeBVH(m);
    cases.push(
      {
        op: `bvh build ${tag}`,
        method: 'bvh.fromTriangles (SAH)',
        lib: 'raymath',
        calls: 1,
        note: `${tris} triangles`,
        fn: () => {
          do_not_optimize(bvh.fromTriangles(m.positions, m.indices));
        },
      },
      {
        op: `bvh build ${tag}`,
        method: 'bvh.fromTriangles (center)',
        lib: 'raymath',
        calls: 1,
        fn: () => {
          do_not_optimize(bvh.fromTriangles(m.positions, m.indices, { strategy: 'center' }));
        },
      },
      {
        op: `bvh build ${tag}`,
        method: 'three-mesh-bvh MeshBVH (CENTER)',
        lib: 'three',
        calls: 1,
        note: 'indirect: true',
        fn: () => {
          do_not_optimize(new MB.MeshBVH(theirs.geometry, { strategy: MB.CENTER, indirect: true }));
        },
      },
    );
    const rng = new Rng(0xb7 + tris);
    cases.push(...rayCases(`bvh nearest hit, random rays ${tag}`, randomRays(rng, m, RAYS), m, sah, center, theirs.bvh, !s.big));
    if (!s.big) {
      cases.push(...rayCases(`bvh nearest hit, camera rays ${tag}`, cameraRays(m, 16), m, sah, center, theirs.bvh, false));
      const any = randomRays(rng, m, RAYS);
      cases.push({
        op: `bvh any hit, random rays ${tag}`,
        method: 'bvh.intersectRayAny',
        lib: 'raymath',
        calls: RAYS,
        fn: () => {
          let k = 0;
          for (let i = 0; i < RAYS; i++) if (bvh.intersectRayAny(sah, any[i])) k++;
          do_not_optimize(k);
        },
      });
    }
    cases.push(
      {
        op: `bvh refit ${tag} (per triangle)`,
        method: 'bvh.refit',
        lib: 'raymath',
        calls: tris,
        fn: () => {
          do_not_optimize(bvh.refit(sah));
        },
      },
      {
        op: `bvh refit ${tag} (per triangle)`,
        method: 'three-mesh-bvh refit',
        lib: 'three',
        calls: tris,
        fn: () => {
          theirs.bvh.refit();
          do_not_optimize(theirs.bvh);
        },
      },
    );
  }
  const { boxes, frustum } = cullScene(CULL_N);
  const tree = bvh.fromBoxes(boxes),
    mask = new Uint8Array(CULL_N);
  const kept = rb.cullBoxes(mask, frustum, boxes);
  cases.push(
    {
      op: 'bvh cullBoxes 10^5 boxes',
      method: 'bvh.cullBoxes',
      lib: 'raymath',
      calls: 1,
      note: `${((100 * kept) / CULL_N).toFixed(1)} % kept`,
      fn: () => {
        do_not_optimize(bvh.cullBoxes(mask, tree, frustum));
      },
    },
    {
      op: 'bvh cullBoxes 10^5 boxes',
      method: 'batch.cullBoxes',
      lib: 'raymath',
      calls: 1,
      fn: () => {
        do_not_optimize(rb.cullBoxes(mask, frustum, boxes));
      },
    },
  );
  return cases;
}

/** One accuracy regime: rays that must hit (aimed) or whose truth is the linear kernel (grazing). */
export interface Regime {
  regime: string;
  mesh: Mesh;
  rays: BenchRay[];
  mustHit: boolean;
}

export function regimes(n: number, seed: number, level = 6): Regime[] {
  const rng = new Rng(seed + 19);
  const sphere = icosphere(level),
    far = icosphere(level, 1, [1e5, -3e4, 2e4]);
  const out: Regime[] = [];
  for (const [mesh, at] of [
    [sphere, [0, 0, 0]],
    [far, [1e5, -3e4, 2e4]],
  ] as [Mesh, number[]][]) {
    // three-mesh-bvh's misses are a few in 10^5 rays: ten times as many aimed rays as the regime size
    const { rays, kind } = aimedFromInside(rng, mesh, 10 * n, at, 0.3);
    const where = at[0] === 0 ? 'at the origin' : 'at 1e5';
    out.push({ regime: `vertices from inside, ${where}`, mesh, rays: rays.filter((_, i) => kind[i] === 'vertex'), mustHit: true });
    out.push({ regime: `edge midpoints from inside, ${where}`, mesh, rays: rays.filter((_, i) => kind[i] === 'edge'), mustHit: true });
  }
  const side = Math.max(8, Math.round(50 * 2 ** (level - 5)));
  const t = terrain(side, side);
  out.push({ regime: 'grazing (1e-2…1e-6 rad), terrain at 1e5', mesh: t, rays: grazingRays(rng, t, n), mustHit: false });
  return out;
}

/** Rays per aimed regime that the linear kernel also answers (the equality rows and its own misses). */
export const LINEAR_CHECKED = 2000;

/** Per regime: false misses (a ray that must hit, or that the linear kernel hits, reported missed) and disagreements with the linear kernel. */
export function missRows(regs: readonly Regime[]): Accuracy[] {
  const rows: Accuracy[] = [];
  const hit = new Float64Array(5),
    lin = new Float64Array(5);
  for (const { regime, mesh, rays, mustHit } of regs) {
    const sah = bvh.fromTriangles(mesh.positions, mesh.indices),
      center = bvh.fromTriangles(mesh.positions, mesh.indices, { strategy: 'center' });
    const theirs = threeBVH(mesh).bvh,
      tr = threeRays(rays);
    const miss = { sah: new Rate(), center: new Rate(), three: new Rate(), linear: new Rate() };
    const same = { sah: new Rate(), center: new Rate() };
    for (let i = 0; i < rays.length; i++) {
      const r = rays[i];
      // the linear kernel (a full pass over the mesh) on every ray whose truth it is, else on the first ones
      const checked = !mustHit || i < LINEAR_CHECKED;
      const li = checked ? rb.intersectRayTriangles(lin, r, mesh.positions, mesh.indices) : 0;
      const truth = mustHit || li >= 0;
      for (const [k, tree] of [
        ['sah', sah],
        ['center', center],
      ] as const) {
        hit.fill(NaN);
        const bi = bvh.intersectRay(hit, tree, r);
        if (truth) miss[k].add(bi >= 0);
        if (checked) same[k].add(bi === li && (li < 0 || (hit[1] === lin[1] && hit[2] === lin[2] && hit[3] === lin[3] && hit[4] === lin[4])));
      }
      if (truth) {
        if (checked) miss.linear.add(li >= 0);
        miss.three.add(theirs.raycastFirst(tr[i], THREE.DoubleSide) !== null);
      }
    }
    const metric = 'false-miss rate (rays that must hit, or that the linear kernel hits)';
    rows.push(miss.sah.summary(NEAREST, 'bvh.intersectRay (SAH)', 'raymath', regime, metric));
    rows.push(miss.center.summary(NEAREST, 'bvh.intersectRay (center)', 'raymath', regime, metric));
    rows.push(miss.linear.summary(NEAREST, 'batch.intersectRayTriangles (linear)', 'raymath', regime, metric));
    rows.push(miss.three.summary(NEAREST, 'three-mesh-bvh raycastFirst', 'three', regime, metric, 'CENTER, indirect: true'));
    const m2 = "rate of answers not bit for bit the linear kernel's";
    rows.push(same.sah.summary('bvh: equal to the linear kernel', 'bvh.intersectRay (SAH)', 'raymath', regime, m2));
    rows.push(same.center.summary('bvh: equal to the linear kernel', 'bvh.intersectRay (center)', 'raymath', regime, m2));
  }
  return rows;
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  return missRows(regimes(Math.min(opts.n, 20_000), opts.seed));
}

async function extra(opts: { quick: boolean; log: (line: string) => void }): Promise<unknown> {
  const out: Record<string, unknown> = {};
  const meshes: [string, Mesh][] = [
    ['TorusKnot 10^5', torusKnot(1000, 50)],
    ['icosphere 81920', icosphere(6)],
    ['terrain at 1e5', terrain(224, 224)],
  ];
  if (!opts.quick) meshes.push(['TorusKnot 10^6', torusKnot(5000, 100)]);
  for (const [name, m] of meshes) {
    const tris = m.indices.length / 3;
    const sah = bvh.fromTriangles(m.positions, m.indices),
      center = bvh.fromTriangles(m.positions, m.indices, { strategy: 'center' });
    const theirs = threeBVH(m).bvh;
    const theirBytes = (theirs._roots as ArrayBuffer[]).reduce((a, b) => a + b.byteLength, 0) + (theirs._indirectBuffer?.byteLength ?? 0);
    const row = {
      triangles: tris,
      sahCost: { sah: sahCost(sah), center: sahCost(center) },
      nodes: { sah: sah.nodes.length / 8, center: center.nodes.length / 8 },
      bytesPerTriangle: { raymath: (sah.nodes.byteLength + sah.order.byteLength) / tris, threeMeshBVH: theirBytes / tris },
      // mean over 2000 random rays (from a sphere into the box, as the speed cases) and a 44 × 44 camera grid
      nodesPerRay: {} as Record<string, { sah: number; center: number }>,
    };
    for (const [kind, rays] of [
      ['random', randomRays(new Rng(0x5eed), m, 2000)],
      ['camera', cameraRays(m, 44)],
    ] as const) {
      const mean = (t: bvh.MeshBVH) => rays.reduce((a, r) => a + nodesVisited(t, r)[0], 0) / rays.length;
      row.nodesPerRay[kind] = { sah: mean(sah), center: mean(center) };
    }
    out[name] = row;
    const visits = Object.entries(row.nodesPerRay)
      .map(([k, v]) => `${k} ${v.sah.toFixed(1)} (SAH) / ${v.center.toFixed(1)} (center)`)
      .join(', ');
    const bytes = `${row.bytesPerTriangle.raymath.toFixed(1)} B/triangle (three-mesh-bvh ${row.bytesPerTriangle.threeMeshBVH.toFixed(1)})`;
    opts.log(
      `bvh ${name}: ${tris} triangles, SAH cost ${row.sahCost.sah.toFixed(1)} (SAH) / ${row.sahCost.center.toFixed(1)} (center), ` +
        `${bytes}, nodes a ray ${visits}`,
    );
  }
  return out;
}

export const bvhFamily: Family = {
  name: 'bvh',
  speed,
  accuracy,
  extra,
  chart: [
    { family: NEAREST, method: 'bvh.intersectRay (SAH)', time: { op: 'bvh nearest hit, random rays 10^5', lib: 'raymath', method: 'bvh.intersectRay (SAH)' } },
    {
      family: NEAREST,
      method: 'bvh.intersectRay (center)',
      time: { op: 'bvh nearest hit, random rays 10^5', lib: 'raymath', method: 'bvh.intersectRay (center)' },
    },
    {
      family: NEAREST,
      method: 'batch.intersectRayTriangles (linear)',
      time: { op: 'bvh nearest hit, random rays 10^5', lib: 'raymath', method: 'batch.intersectRayTriangles (linear)' },
    },
    {
      family: NEAREST,
      method: 'three-mesh-bvh raycastFirst',
      time: { op: 'bvh nearest hit, random rays 10^5', lib: 'three', method: 'three-mesh-bvh raycastFirst' },
    },
  ],
};
