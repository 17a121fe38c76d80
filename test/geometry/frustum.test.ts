import { describe, expect, it } from 'vitest';
import { inspect } from 'node:util';
import * as THREE from 'three';
import * as fr from '../../src/geometry/frustum.js';
import { Frustum } from '../../src/geometry/frustum.js';
import { cullBoxes } from '../../src/kernels/batch.js';
import { Rng } from '../../oracle/rng.js';
import { report } from '../../oracle/report.js';
import { adversarialBoxes, adversarialOBBs, adversarialSpheres, cullingScenes, type Placement, type Scene } from '../../oracle/culling.js';
import { boxSolid, distanceToVolume, exactVolume, meets, meetsBox, obbSolid, sphereSeparatedByPlane, type ExactVolume } from '../../oracle/frustum.js';

const BOXES = 20_000; // per scene (half grazing, half geometric); six scenes
const SPHERES = 8_000;
const OBBS = 3_000;

function threeFrustum(s: Scene): any {
  const m = new THREE.Matrix4().fromArray(s.m);
  const cs = s.depth === 'NO' ? THREE.WebGLCoordinateSystem : THREE.WebGPUCoordinateSystem;
  return new THREE.Frustum().setFromProjectionMatrix(m, cs, s.depth === 'reverseZ');
}

interface Tally { falseCulls: number; falseKeeps: number; outside: number; n: number }
const tally = (): Tally => ({ falseCulls: 0, falseKeeps: 0, outside: 0, n: 0 });

const scenes = cullingScenes();
const volumes = new Map<string, ExactVolume>(scenes.map((s) => [s.name, exactVolume(s.m, s.depth)]));

describe('frustum.fromMatrix', () => {
  it('extracts unit inward planes in the order left, right, bottom, top, near, far; infinite far as [0, 0, 0, 1]', () => {
    for (const s of scenes) {
      const f = Frustum.fromMatrix(s.m, s.depth);
      for (let i = 0; i < 6; i++) {
        const p = f.planes[i];
        const len = Math.hypot(p[0], p[1], p[2]);
        if (i === 5 && s.far === Infinity) expect(Array.from(p)).toEqual([0, 0, 0, 1]);
        else expect(Math.abs(len - 1)).toBeLessThan(1e-6);
      }
      // the eye-side points: a point just in front of the near plane, on the view axis, is inside
      expect(fr.containsPoint(f, [0, 0.5, 0])).toBe(true);
      expect(fr.containsPoint(f, [3, 2, 20])).toBe(false); // behind the eye
    }
  });

  it('agrees with three.js Frustum.setFromProjectionMatrix where three is finite (same planes to float32 rounding)', () => {
    for (const s of scenes) {
      const f = Frustum.fromMatrix(s.m, s.depth);
      const t = threeFrustum(s);
      // three orders right, left, bottom, top, far, near for every convention (its far is NaN for an infinite far plane)
      const map = [1, 0, 2, 3, 5, 4];
      for (let i = 0; i < 6; i++) {
        const tp = t.planes[map[i]];
        const v = [tp.normal.x, tp.normal.y, tp.normal.z, tp.constant];
        if (!v.every(Number.isFinite)) { expect(s.far).toBe(Infinity); continue; }
        for (let j = 0; j < 4; j++) expect(Math.abs(f.planes[i][j] - v[j])).toBeLessThan(1e-5 * (1 + Math.abs(v[j])));
      }
    }
  });

  it('refuses an unknown depth convention', () => {
    expect(() => fr.fromMatrix(new Frustum(), scenes[0].m, 'XY' as any)).toThrow(RangeError);
  });
});

describe('conservative culling against the exact clip volume', { timeout: 300_000 }, () => {
  it(`never culls a box, sphere or OBB that meets the exact volume (${6 * BOXES} boxes, ${6 * SPHERES} spheres, ${6 * OBBS} OBBs at ` +
    `faces, edges and corners)`, () => {
    const placements: Placement[] = ['grazing', 'geometric'];
    const mk = () => ({ aabb: tally(), corner: tally(), sphere: tally(), obb: tally(), threeBox: tally(), threeSphere: tally() });
    const by = { grazing: mk(), geometric: mk() };
    let maskMismatch = 0;
    const tb = new THREE.Box3(), ts = new THREE.Sphere();
    const count = (tl: Tally, truth: boolean, kept: boolean, certifiedOut = !truth) => {
      tl.n++;
      if (!truth) tl.outside++;
      if (!kept && !certifiedOut) tl.falseCulls++;
      if (kept && !truth) tl.falseKeeps++;
    };
    for (const s of scenes) for (const placement of placements) {
      const T = by[placement];
      const rng = new Rng(0xc011 + s.name.length + (placement === 'grazing' ? 0 : 7919));
      const V = volumes.get(s.name)!;
      const f = Frustum.fromMatrix(s.m, s.depth);
      const tf = threeFrustum(s);
      const nb = BOXES / 2;
      const boxes = adversarialBoxes(rng, s, nb, placement);
      const mask = new Uint8Array(nb);
      cullBoxes(mask, f, boxes);
      for (let i = 0; i < nb; i++) {
        const min = boxes.subarray(6 * i, 6 * i + 3), max = boxes.subarray(6 * i + 3, 6 * i + 6);
        const truth = meetsBox(V, min, max);
        const box = { min, max };
        const a = fr.intersectsAABB(f, box);
        tb.min.set(min[0], min[1], min[2]); tb.max.set(max[0], max[1], max[2]);
        if ((mask[i] === 1) !== a) maskMismatch++;
        count(T.aabb, truth, a);
        count(T.corner, truth, fr.intersectsAABBCornerTested(f, box));
        count(T.threeBox, truth, tf.intersectsBox(tb));
      }
      const ns = SPHERES / 2;
      const spheres = adversarialSpheres(rng, s, ns, placement);
      for (let i = 0; i < ns; i++) {
        const c = spheres.subarray(4 * i, 4 * i + 3), r = spheres[4 * i + 3];
        ts.center.set(c[0], c[1], c[2]); ts.radius = r;
        // a cull is right only with an exact single-plane certificate (both tests cull plane by plane);
        // a sphere without one is outside when the volume is clear of it (double distance, a statistic)
        const certified = sphereSeparatedByPlane(V, c, r);
        const truth = !certified && distanceToVolume(V, Array.from(c)) <= r * (1 + 1e-9);
        count(T.sphere, truth, fr.intersectsSphere(f, { center: c, radius: r }), certified);
        count(T.threeSphere, truth, tf.intersectsSphere(ts), certified);
      }
      for (const o of adversarialOBBs(rng, s, OBBS / 2, placement)) count(T.obb,
        meets(V, obbSolid(o.center, o.halfExtents, o.rotation)), fr.intersectsOBB(f, o));
    }
    const pct = (t: Tally) => `${((t.falseKeeps / Math.max(1, t.outside)) * 100).toFixed(2)} %`;
    const rows: [string, keyof ReturnType<typeof mk>, keyof ReturnType<typeof mk> | null, string][] = [
      ['intersectsAABB', 'aabb', 'threeBox', 'Frustum.intersectsBox'],
      ['intersectsAABBCornerTested', 'corner', 'threeBox', 'Frustum.intersectsBox'],
      ['intersectsSphere', 'sphere', 'threeSphere', 'Frustum.intersectsSphere'],
      ['intersectsOBB', 'obb', null, ''],
    ];
    for (const [fn, key, peerKey, peerName] of rows) {
      const g = by.grazing[key], m = by.geometric[key];
      const n = g.n + m.n, culls = g.falseCulls + m.falseCulls;
      const pg = peerKey ? by.grazing[peerKey] : null, pm = peerKey ? by.geometric[peerKey] : null;
      report({
        module: 'frustum', fn, inputs: `${n} adversarial volumes at faces, edges and corners (NO, ZO, reverse-Z, infinite far, ortho)`,
        metric: 'false culls (volumes meeting the exact clip volume reported outside)', worst: culls, samples: n, bound: 0,
        peer: pg && pm ? { name: `three ${peerName}`, worst: pg.falseCulls + pm.falseCulls } : undefined,
        note: `false keeps: ${pct(m)} of the volumes outside by up to two sizes near faces, edges and corners, ${pct(g)} of those within 1e-4 of the distance`
          + (pg && pm ? `; three: ${pct(pm)} and ${pct(pg)}` : ''),
      });
    }
    console.log(JSON.stringify(by));
    expect(maskMismatch).toBe(0);
    for (const p of placements) for (const key of ['aabb', 'corner', 'sphere', 'obb'] as const) expect(by[p][key].falseCulls, `${key} ${p}`).toBe(0);
    // the inputs are adversarial: volumes really outside, and some kept by the fast tier
    expect(by.geometric.aabb.outside).toBeGreaterThan(BOXES);
    expect(by.geometric.aabb.falseKeeps).toBeGreaterThan(0);
    // the corner-tested tier removes some of the p-vertex tier's false keeps
    expect(by.geometric.corner.falseKeeps).toBeLessThan(by.geometric.aabb.falseKeeps);
  });

  it('the fast box oracle agrees with the general SAT oracle', () => {
    for (const s of scenes) {
      const rng = new Rng(99);
      const V = volumes.get(s.name)!;
      const boxes = adversarialBoxes(rng, s, 300, 'geometric');
      for (let i = 0; i < 300; i++) {
        const lo = boxes.subarray(6 * i, 6 * i + 3), hi = boxes.subarray(6 * i + 3, 6 * i + 6);
        expect(meetsBox(V, lo, hi)).toBe(meets(V, boxSolid(lo, hi)));
      }
    }
  });

  it('the pad is needed: without it the same p-vertex test culls boxes that meet the exact volume', () => {
    let falseCulls = 0;
    for (const s of scenes) {
      const rng = new Rng(0xc011 + s.name.length);
      const V = volumes.get(s.name)!;
      const f = Frustum.fromMatrix(s.m, s.depth);
      const boxes = adversarialBoxes(rng, s, 4000, 'grazing');
      for (let i = 0; i < 4000; i++) {
        const lo = boxes.subarray(6 * i, 6 * i + 3), hi = boxes.subarray(6 * i + 3, 6 * i + 6);
        let kept = true;
        for (let o = 0; o < 24 && kept; o += 4) {
          const P = f.data;
          const sd = P[o] * (P[o] > 0 ? hi[0] : lo[0]) + P[o + 1] * (P[o + 1] > 0 ? hi[1] : lo[1]) + P[o + 2] * (P[o + 2] > 0 ? hi[2] : lo[2]) + P[o + 3];
          if (sd < 0) kept = false;
        }
        if (!kept && meetsBox(V, lo, hi)) falseCulls++;
      }
    }
    expect(falseCulls).toBeGreaterThan(0);
  });
});

describe('Frustum class contract', () => {
  it('validates, round-trips JSON bit for bit (-0 and Infinity included) and prints by plane', () => {
    expect(() => new Frustum([1, 2, 3] as any)).toThrow(RangeError);
    expect(() => new Frustum(new Array(24).fill(NaN))).toThrow(TypeError);
    const f = Frustum.fromMatrix(scenes[1].m, scenes[1].depth);
    f.data[3] = -0;
    const g = Frustum.fromJSON(JSON.parse(JSON.stringify(f)));
    expect(Array.from(g.data)).toEqual(Array.from(f.data));
    expect(Object.is(g.data[3], -0)).toBe(true);
    const h = new Frustum();
    h.data[0] = Infinity;
    expect(Frustum.fromJSON(JSON.parse(JSON.stringify(h))).data[0]).toBe(Infinity);
    expect(inspect(f)).toMatch(/^Frustum \{ left: \[.*far: \[0, 0, 0, 1\] \}$/);
    expect(new Frustum().intersectsAABB({ min: [1e30, 1e30, 1e30], max: [2e30, 2e30, 2e30] })).toBe(true);
  });

  it('empty volumes are outside; unbounded ones are kept unless a plane excludes them', () => {
    const f = Frustum.fromMatrix(scenes[0].m, 'NO');
    expect(f.intersectsAABB({ min: [1, 1, 1], max: [0, 0, 0] })).toBe(false);
    expect(f.intersectsAABBCornerTested({ min: [1, 1, 1], max: [0, 0, 0] })).toBe(false);
    expect(f.intersectsSphere({ center: [0, 0, 0], radius: -Infinity })).toBe(false);
    expect(f.intersectsAABB({ min: [-Infinity, -Infinity, -Infinity], max: [Infinity, Infinity, Infinity] })).toBe(true);
    expect(f.intersectsSphere({ center: [0, 0, 0], radius: Infinity })).toBe(true);
  });
});

describe('Frustum copies what its factories make', () => {
  it('clone and new Frustum(data) keep the infinite plane offsets of fromMatrix(diag(1e-40, 1e-40, 1e-40, 1)) and fromJSON', () => {
    const m = [1e-40, 0, 0, 0, 0, 1e-40, 0, 0, 0, 0, 1e-40, 0, 0, 0, 0, 1].map(Math.fround);
    const f = Frustum.fromMatrix(m);
    expect(Array.from(f.data).some((x) => !Number.isFinite(x))).toBe(true);
    const same = (a: Frustum, b: Frustum) => expect(Array.from(a.data).every((x, i) => Object.is(x, b.data[i]))).toBe(true);
    same(f.clone(), f);
    same(new Frustum(f.data), f);
    const j = Frustum.fromJSON(JSON.parse(JSON.stringify(f)));
    same(j.clone(), f);
  });
});
