import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { intersectRay, intersectRayInverse, RAY_FAR_PAD } from '../../src/geometry/aabb.js';
import { inverseDirection } from '../../src/geometry/ray.js';
import { intersectRayBoxes } from '../../src/kernels/batch.js';
import { exactRayBox, grazingCases, type GrazingCase, type ExactRayBox } from '../../oracle/raybox.js';
import { Rng } from '../../oracle/rng.js';
import { Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
// the slab test with the pad as a parameter (keep in sync with intersectRay; test/bench/bench.test.ts checks it)
import { slabWithPad as slabTestWithPad } from '../../bench/aabb.js';
import { THREE_JS } from '../glmatrix/peers.js';

const N = 200_000;
const cases = grazingCases(0x5eed, N);
const exacts: ExactRayBox[] = cases.map((c) => exactRayBox(c.box, c.ray));
const exactHits = exacts.filter((e) => e.hit).length;
const touches = exacts.filter((e) => e.gap === 0).length;

describe('ray/box intersection against the exact oracle', { timeout: 30_000 }, () => {
  it(`reports no exact hit as a miss over ${N} rays aimed at edges, corners and faces`, () => {
    let falseMisses = 0, nans = 0;
    const worst = new Worst<GrazingCase>();
    for (let i = 0; i < N; i++) {
      const t = intersectRay(cases[i].box, cases[i].ray);
      if (Number.isNaN(t)) nans++;
      if (exacts[i].hit) {
        if (t === Infinity) falseMisses++;
        else worst.add(exacts[i].t === 0 ? Math.abs(t) : Math.abs(t - exacts[i].t) / exacts[i].t, cases[i]);
      }
    }
    expect(exactHits).toBeGreaterThan(N / 3);
    expect(touches).toBeGreaterThan(1000); // exact touches of an edge or corner are in the set
    expect(nans).toBe(0);
    expect(falseMisses).toBe(0);
    worst.expectAtMost(1e-6, 'entry distance, relative');
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${N} float32 rays aimed at edges/corners/faces + random`, metric: 'exact hits reported as misses',
      worst: falseMisses, samples: exactHits, bound: 0, note: `${touches} exact touches (gap 0) included` });
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${N} float32 rays aimed at edges/corners/faces + random`,
      metric: 'entry distance relative error vs exact', worst: worst.value, samples: worst.count, bound: 1e-6 });
  });

  it('reports clear misses as misses: every false hit is within 1e-12 relative of touching', () => {
    let falseHits = 0, misses = 0, worstGap = 0;
    for (let i = 0; i < N; i++) {
      if (exacts[i].hit) continue;
      misses++;
      const t = intersectRay(cases[i].box, cases[i].ray);
      if (t !== Infinity) {
        falseHits++;
        worstGap = Math.max(worstGap, exacts[i].gap);
      }
    }
    expect(misses).toBeGreaterThan(N / 10);
    expect(worstGap).toBeLessThanOrEqual(1e-12);
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${N} grazing rays: exact misses`, metric: 'false hits (all within 1e-12 relative gap)',
      worst: falseHits, samples: misses, note: `largest relative gap of a false hit: ${worstGap}` });
  });

  it('needs the pad: the unpadded slab test misses grazing hits, the padded one none', () => {
    const pads = [1, 1 + 2 ** -52, 1 + 2 * 2 ** -52, RAY_FAR_PAD];
    const missed = pads.map(() => 0);
    for (let i = 0; i < N; i++) {
      if (!exacts[i].hit) continue;
      for (let k = 0; k < pads.length; k++) if (slabTestWithPad(cases[i].box, cases[i].ray, pads[k]) === Infinity) missed[k]++;
    }
    expect(missed[0]).toBeGreaterThan(0);
    expect(missed[pads.length - 1]).toBe(0);
    // the local copy with RAY_FAR_PAD is the library's test
    for (let i = 0; i < 2000; i++) expect(slabTestWithPad(cases[i].box, cases[i].ray, RAY_FAR_PAD)).toBe(intersectRay(cases[i].box, cases[i].ray));
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${N} grazing rays, slab test without the far pad`, metric: 'exact hits reported as misses',
      worst: missed[0], samples: exactHits,
      note: `rate ${(missed[0] / exactHits * 100).toFixed(3)} %; pad 1+2^-52: ${missed[1]}, 1+2·2^-52: ${missed[2]}, 1+2γ(3) (used): ${missed[3]}` });
  });

  it("three.js Ray.intersectsBox misses grazing hits that raymath finds (documented difference)", () => {
    const ray = new THREE.Ray(), box = new THREE.Box3();
    let threeMisses = 0, ours = 0;
    for (let i = 0; i < N; i++) {
      if (!exacts[i].hit) continue;
      const c = cases[i];
      ray.origin.set(c.ray.origin[0], c.ray.origin[1], c.ray.origin[2]);
      ray.direction.set(c.ray.direction[0], c.ray.direction[1], c.ray.direction[2]);
      box.min.set(c.box.min[0], c.box.min[1], c.box.min[2]);
      box.max.set(c.box.max[0], c.box.max[1], c.box.max[2]);
      if (!ray.intersectsBox(box)) threeMisses++;
      if (intersectRay(c.box, c.ray) === Infinity) ours++;
    }
    expect(threeMisses).toBeGreaterThan(0);
    expect(ours).toBe(0);
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${N} grazing rays (edges/corners/faces + random)`, metric: 'exact hits reported as misses',
      worst: ours, samples: exactHits, bound: 0,
      peer: { name: `${THREE_JS} Ray.intersectsBox`, worst: threeMisses, note: `miss rate ${(threeMisses / exactHits * 100).toFixed(3)} % of exact hits` } });
  });

  it('intersectRayInverse with the reciprocal stored as float32 is no longer conservative (why it takes doubles)', () => {
    const inv = new Float64Array(3), f32 = new Float32Array(3);
    let misses = 0, hits = 0;
    for (let i = 0; i < N; i++) {
      if (!exacts[i].hit) continue;
      hits++;
      const c = cases[i];
      f32.set(inverseDirection(inv, c.ray));
      // the misuse the type refuses, done by hand: 1/d rounded to float32
      if (intersectRayInverse(c.box, c.ray.origin, Array.from(f32), c.ray.tMax) === Infinity) misses++;
    }
    // @ts-expect-error a Float32Array is refused as the reciprocal direction
    intersectRayInverse(cases[0].box, cases[0].ray.origin, f32, 1);
    // @ts-expect-error and as inverseDirection's output
    inverseDirection(f32, cases[0].ray);
    // a float32 reciprocal is off by up to 2^-24 relative, far beyond the 6.7e-16 pad
    expect(misses).toBeGreaterThan(0);
    report({ module: 'aabb', fn: 'intersectRayInverse', inputs: `${N} grazing rays, 1/d stored in a Float32Array (misuse)`,
      metric: 'exact hits reported as misses', worst: misses, samples: hits,
      note: 'with 1/d in a Float64Array or number[] it equals intersectRay bit for bit (0 misses)' });
  });

  it('intersectRayInverse gives intersectRay bit for bit', () => {
    const inv = new Float64Array(3);
    for (let i = 0; i < 20000; i++) {
      const c = cases[i];
      inverseDirection(inv, c.ray);
      expect(intersectRayInverse(c.box, c.ray.origin, inv, c.ray.tMax)).toBe(intersectRay(c.box, c.ray));
    }
  });
});

describe('ray/box intersection at tMax', { timeout: 30_000 }, () => {
  it('a hit exactly at tMax counts, a hit just beyond tMax does not (exact oracle)', () => {
    const rng = new Rng(77);
    let checked = 0, falseMiss = 0, falseHit = 0, worstFalseHitGap = 0;
    for (let i = 0; i < 20000 && checked < 20000; i++) {
      const c = cases[i];
      const e = exacts[i];
      if (!e.hit || e.t === 0) continue;
      // tMax at, just below and just above the entry distance (float32 neighbours)
      const t32 = Math.fround(e.t);
      const ulp = Math.abs(t32) * 2 ** -23;
      const choices = [t32, t32 - ulp, t32 + ulp, Math.fround(e.t * (1 - 1e-6)), Math.fround(e.t * (1 + 1e-6))];
      const tMax = choices[rng.int(choices.length)];
      const ray = { origin: c.ray.origin, direction: c.ray.direction, tMax };
      const want = exactRayBox(c.box, ray);
      const got = intersectRay(c.box, ray);
      expect(Number.isNaN(got)).toBe(false);
      if (got !== Infinity) expect(got).toBeLessThanOrEqual(tMax);
      if (want.hit && got === Infinity) falseMiss++;
      if (!want.hit && got !== Infinity) {
        falseHit++;
        worstFalseHitGap = Math.max(worstFalseHitGap, want.gap);
      }
      checked++;
    }
    expect(checked).toBeGreaterThan(5000);
    expect(falseMiss).toBe(0);
    expect(worstFalseHitGap).toBeLessThanOrEqual(1e-12);
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${checked} grazing hits with tMax at/around the entry distance`,
      metric: 'exact hits reported as misses', worst: falseMiss, samples: checked, bound: 0,
      note: `false hits ${falseHit}, all within ${worstFalseHitGap} relative` });
  });

  it('a ray touching the box exactly at a double tMax is a hit (the repro of the tMax-pad defect)', () => {
    const box = { min: [3.708540678024292, 9.256471633911133, 9.88210391998291], max: [3.709995746612549, 9.307848930358887, 9.885968208312988] };
    const ray = { origin: [3.709995746612549, 9.266667366027832, 7.165119647979736],
      direction: [0, -5.7220458984375e-6, 2.71779203414917], tMax: 0.9997027873597956 };
    expect(exactRayBox(box, ray).hit).toBe(true);
    const t = intersectRay(box, ray);
    expect(t).toBeLessThanOrEqual(ray.tMax);
    expect(intersectRayInverse(box, ray.origin, inverseDirection([0, 0, 0], ray), ray.tMax)).toBe(t);
    const outT = new Float64Array(1);
    expect(intersectRayBoxes(outT, ray, Float32Array.of(...box.min, ...box.max))).toBe(1);
    expect(outT[0]).toBe(t);
  });

  it('tMax = the double entry distance: no exact hit missed by intersectRay, the inverse form or batch', () => {
    let checked = 0, missed = 0;
    const outT = new Float64Array(1), packed = new Float32Array(6), inv: number[] = [0, 0, 0];
    for (let i = 0; i < N; i++) {
      const e = exacts[i];
      if (!e.hit || e.t === 0) continue;
      const c = cases[i];
      const ray = { origin: c.ray.origin, direction: c.ray.direction, tMax: e.t };
      if (!exactRayBox(c.box, ray).hit) continue; // e.t rounded below the exact entry
      checked++;
      packed.set(c.box.min, 0); packed.set(c.box.max, 3);
      const a = intersectRay(c.box, ray), b = intersectRayInverse(c.box, ray.origin, inverseDirection(inv, ray), ray.tMax);
      intersectRayBoxes(outT, ray, packed);
      if (!(a <= e.t) || !(b <= e.t) || !(outT[0] <= e.t)) missed++;
    }
    expect(checked).toBeGreaterThan(10000);
    expect(missed).toBe(0);
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${checked} grazing hits with tMax = the double entry distance`,
      metric: 'exact hits reported as misses (intersectRay, intersectRayInverse, batch)', worst: missed, samples: checked, bound: 0 });
  });

  it('a negative or zero tMax: only a ray starting inside hits, at 0', () => {
    const box = { min: [0, 0, 0], max: [1, 1, 1] };
    expect(intersectRay(box, { origin: [0.5, 0.5, 0.5], direction: [1, 0, 0], tMax: 0 })).toBe(0);
    expect(intersectRay(box, { origin: [-1, 0.5, 0.5], direction: [1, 0, 0], tMax: 0 })).toBe(Infinity);
    expect(intersectRay(box, { origin: [0.5, 0.5, 0.5], direction: [1, 0, 0], tMax: -1 })).toBe(Infinity);
    expect(intersectRay(box, { origin: [-1, 0.5, 0.5], direction: [1, 0, 0], tMax: 0.999 })).toBe(Infinity);
    expect(intersectRay(box, { origin: [-1, 0.5, 0.5], direction: [1, 0, 0], tMax: 1 })).toBe(1);
  });
});

describe('ray/box intersection with zero direction components and origins on faces', () => {
  const box = { min: [-1, -2, -3], max: [1, 2, 3] };
  const zeroCases: { origin: number[]; direction: number[] }[] = [];
  // origins on every face plane (and edge, corner), moving along the plane with ±0 in that axis
  const planeValues = [[-1, 1], [-2, 2], [-3, 3]];
  const rng = new Rng(3);
  for (let axis = 0; axis < 3; axis++) {
    for (const onPlane of planeValues[axis]) {
      for (const zero of [0, -0]) {
        for (let k = 0; k < 40; k++) {
          const origin = [rng.range(-4, 4), rng.range(-4, 4), rng.range(-4, 4)].map(Math.fround);
          origin[axis] = onPlane;
          if (k % 4 === 0) origin[(axis + 1) % 3] = planeValues[(axis + 1) % 3][k % 8 === 0 ? 0 : 1]; // on an edge line
          const direction = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)].map(Math.fround);
          direction[axis] = zero;
          if (k % 5 === 0) direction[(axis + 2) % 3] = k % 10 === 0 ? 0 : -0; // two zero components
          zeroCases.push({ origin, direction });
        }
      }
    }
  }

  it('agrees with the exact oracle for +0 and −0 components (no NaN)', () => {
    let hits = 0;
    for (const c of zeroCases) {
      const ray = { origin: c.origin, direction: c.direction, tMax: Infinity };
      const want = exactRayBox(box, ray);
      const got = intersectRay(box, ray);
      expect(Number.isNaN(got), JSON.stringify(c)).toBe(false);
      expect(got !== Infinity, `hit ${JSON.stringify(c)}`).toBe(want.hit);
      if (want.hit) {
        hits++;
        expect(Math.abs(got - want.t)).toBeLessThanOrEqual(1e-6 * Math.max(1, want.t));
      }
    }
    expect(hits).toBeGreaterThan(50);
    expect(hits).toBeLessThan(zeroCases.length);
    report({ module: 'aabb', fn: 'intersectRay', inputs: `${zeroCases.length} rays on face planes with ±0 direction components`,
      metric: 'disagreements with exact oracle', worst: 0, samples: zeroCases.length, bound: 0 });
  });

  it('+0 and −0 give the same answer', () => {
    for (const c of zeroCases) {
      const flipped = c.direction.map((v) => (v === 0 ? (Object.is(v, -0) ? 0 : -0) : v));
      expect(intersectRay(box, { origin: c.origin, direction: flipped, tMax: Infinity })).toBe(intersectRay(box,
        { origin: c.origin, direction: c.direction, tMax: Infinity }));
    }
  });

  it('a ray lying in a face plane touches the box; one just outside misses', () => {
    expect(intersectRay(box, { origin: [-5, 2, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(4);
    expect(intersectRay(box, { origin: [-5, 2, 0], direction: [1, -0, 0], tMax: Infinity })).toBe(4);
    expect(intersectRay(box, { origin: [-5, -2, 0], direction: [1, -0, -0], tMax: Infinity })).toBe(4);
    expect(intersectRay(box, { origin: [-5, Math.fround(2 + 2 ** -22), 0], direction: [1, 0, 0], tMax: Infinity })).toBe(Infinity);
    // along an edge line of the box
    expect(intersectRay(box, { origin: [-5, 2, 3], direction: [1, -0, 0], tMax: Infinity })).toBe(4);
    // a zero direction: a point ray, inside or on the box hits at 0, outside misses
    expect(intersectRay(box, { origin: [1, 2, 3], direction: [0, -0, 0], tMax: Infinity })).toBe(0);
    expect(intersectRay(box, { origin: [0, 0, 0], direction: [-0, -0, -0], tMax: Infinity })).toBe(0);
    expect(intersectRay(box, { origin: [1.5, 0, 0], direction: [0, 0, 0], tMax: Infinity })).toBe(Infinity);
  });

  it('three.js reports a zero-direction ray from inside as a hit at NaN (documented difference)', () => {
    const r = new THREE.Ray(new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, 0));
    const b = new THREE.Box3(new THREE.Vector3(-1, -2, -3), new THREE.Vector3(1, 2, 3));
    const p = r.intersectBox(b, new THREE.Vector3());
    expect(p).not.toBeNull();
    expect(Number.isNaN(p!.x)).toBe(true);
    expect(intersectRay(box, { origin: [0, 0, 0], direction: [0, 0, 0], tMax: Infinity })).toBe(0);
  });
});

describe('ray/box intersection with NaN input', () => {
  const box = { min: [-1, -1, -1], max: [1, 1, 1] };
  it('a NaN in the direction, origin or tMax is a miss, never NaN', () => {
    const rays = [
      { origin: [0, 0, 0], direction: [NaN, 0, 1], tMax: Infinity },
      { origin: [0, 0, 0], direction: [1, NaN, 0], tMax: Infinity },
      { origin: [-5, 0, 0], direction: [1, 0, NaN], tMax: Infinity },
      { origin: [NaN, 0, 0], direction: [1, 0, 0], tMax: Infinity },
      { origin: [0, 0, NaN], direction: [0, 0, 1], tMax: Infinity },
      { origin: [0, 0, 0], direction: [1, 0, 0], tMax: NaN },
      { origin: [-5, 0, 0], direction: [1, 0, 0], tMax: NaN },
      { origin: [0, 0, 0], direction: [NaN, NaN, NaN], tMax: NaN },
    ];
    for (const r of rays) expect(intersectRay(box, r), JSON.stringify(r)).toBe(Infinity);
    const inv = new Float64Array(3);
    for (const r of rays) expect(intersectRayInverse(box, r.origin, inverseDirection(inv, r), r.tMax)).toBe(Infinity);
  });

  it('three.js reports a NaN direction from inside as a hit at NaN (documented difference)', () => {
    const r = new THREE.Ray(new THREE.Vector3(0, 0, 0), new THREE.Vector3(NaN, 0, 1));
    const p = r.intersectBox(new THREE.Box3(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1)), new THREE.Vector3());
    expect(p).not.toBeNull();
    expect(Number.isNaN(p!.x)).toBe(true);
  });

  it('the empty box is missed by every ray, including rays through the origin and along the axes', () => {
    const empty = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
    const rng = new Rng(9);
    for (let i = 0; i < 1000; i++) {
      const d = rng.unitVec3();
      if (i % 3 === 0) d[i % 2] = i % 6 === 0 ? 0 : -0;
      expect(intersectRay(empty, { origin: rng.vec3(-2, 2), direction: d, tMax: Infinity })).toBe(Infinity);
    }
  });
});
