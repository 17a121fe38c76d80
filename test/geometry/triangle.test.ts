import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import * as tri from '../../src/geometry/triangle.js';
import { intersectRayWith } from '../../src/geometry/watertight.js';
import { Ray } from '../../src/geometry/ray.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { exact, cross3, sub, mul, add, div, sign, cmp, toNumber, type Rational } from '../../oracle/exact.js';
import { aimedRays, distanceToTriangle64, exactDistanceToTriangle, exactLineTriangle, exactRayTriangle, triangleCases, triangleOf, TRIANGLE_REGIMES,
  watertightMeshes } from '../../oracle/triangle.js';
import { report } from '../../oracle/report.js';

const ray = (o: number[], d: number[], tMax = Infinity) => ({ origin: o, direction: d, tMax });

describe('triangle.intersectRay', () => {
  const a = [0, 0, 0], b = [1, 0, 0], c = [0, 1, 0];

  it('hits an interior point with its t and weights, from either side', () => {
    const w = new Float64Array(3);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1]), a, b, c, w)).toBe(2);
    expect(Array.from(w)).toEqual([0.25, 0.25, 0.5]);
    expect(tri.intersectRay(ray([0.25, 0.5, -4], [0, 0, 2]), a, b, c, w)).toBe(2);
    expect(tri.intersectRay(new Ray([0.25, 0.5, 2], [0, 0, -1]), a, b, c)).toBe(2);
  });

  it('misses outside, behind the origin, beyond tMax, and leaves outBary untouched', () => {
    const w = Float64Array.of(7, 7, 7);
    expect(tri.intersectRay(ray([0.75, 0.5, 2], [0, 0, -1]), a, b, c, w)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, 1]), a, b, c, w)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1], 1.999), a, b, c, w)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1], 2), a, b, c, w)).toBe(2);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1], 1.999), a, b, c, w)).toBe(Infinity);
    expect(Array.from(w)).toEqual([0.25, 0.25, 0.5]);
    const u = Float64Array.of(7, 7, 7);
    tri.intersectRay(ray([0.75, 0.5, 2], [0, 0, -1]), a, b, c, u);
    expect(Array.from(u)).toEqual([7, 7, 7]);
  });

  it('misses (never NaN) for a zero direction, NaN anywhere, a ray in the plane and a degenerate triangle', () => {
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, 0]), a, b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([NaN, 0.5, 2], [0, 0, -1]), a, b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, NaN, -1]), a, b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1], NaN), a, b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1]), [NaN, 0, 0], b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.25, 0.5, 2], [0, 0, -1]), [Infinity, 0, 0], b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([-1, 0.25, 0], [1, 0, 0]), a, b, c)).toBe(Infinity);
    expect(tri.intersectRay(ray([0.5, 0, 2], [0, 0, -1]), a, b, [2, 0, 0])).toBe(Infinity);
  });

  it('an origin on the triangle is a hit at t = 0 (vertex, edge midpoint, exact interior points)', () => {
    const rng = new Rng(3);
    const w = new Float64Array(3);
    let hits = 0, n = 0, worst = 0;
    for (let i = 0; i < 3000; i++) {
      // small-integer vertices; origins exactly on the triangle (weights with power-of-two denominators)
      const P = [0, 1, 2].map(() => [0, 1, 2].map(() => rng.int(201) - 100));
      const [A, B, C] = P;
      const s = [1 / 4, 1 / 8, 1 / 2, 0, 1, 3 / 16][i % 6], r = [1 / 8, 1 / 2, 1 / 2, 0, 0, 1 / 32][i % 6];
      const o = [0, 1, 2].map((k) => A[k] + s * (B[k] - A[k]) + r * (C[k] - A[k]));
      const d = Array.from(rng.unitVec3());
      n++;
      const t = tri.intersectRay(ray(o, d), A, B, C, w);
      if (t !== Infinity) hits++;
      if (t !== Infinity) worst = Math.max(worst, t);
    }
    expect(hits).toBe(n);
    // coordinates up to 100, unit directions: t is 0 up to the rounding of the shear
    expect(worst).toBeLessThanOrEqual(1e-10);
  });

  it('an origin exactly on the triangle is a hit at t = 0 exactly, also for tMax = 0; a negative tMax never hits', () => {
    // the repros: t was Infinity for tMax = 0 (2.1e-17 for tMax = Infinity), and 0 for tMax = −1e-300
    const A = [0, 0, 0], B = [4, 0, 0], C = [0, 4, 0];
    // direction z > 0: a back face (culled by intersectRayFrontFace); z < 0: the front face
    for (const tMax of [0, Infinity]) {
      expect(tri.intersectRay(ray([1, 2, 0], [3, -1, 2], tMax), A, B, C)).toBe(0);
      expect(tri.intersectRay(ray([1, 2, 0], [-3, 1, -2], tMax), A, B, C)).toBe(0);
      expect(tri.intersectRayFrontFace(ray([1, 2, 0], [-3, 1, -2], tMax), A, B, C)).toBe(0);
      expect(tri.intersectRayFrontFace(ray([1, 2, 0], [3, -1, 2], tMax), A, B, C)).toBe(Infinity);
    }
    const P = [-3, -2, 3], Q = [-1, 3, 3], R = [-4, 2, -2];
    for (const tMax of [-1e-300, -1, -Infinity]) {
      expect(tri.intersectRay(ray([-3, 1.25, 0.5], [-2, 3, -1], tMax), P, Q, R)).toBe(Infinity);
      expect(tri.intersectRay(ray([-3, 1.25, 0.5], [2, -3, 1], tMax), P, Q, R)).toBe(Infinity);
    }
    expect(tri.intersectRay(ray([-3, 1.25, 0.5], [-2, 3, -1], 0), P, Q, R)).toBe(0);
  });

  it('a triangle behind the origin is a miss however short the direction (s·[1, 0.3, 0.2], s down to 1e-300)', () => {
    const A = [-1, -1, -1], B = [-1, 2, -1], C = [-1, -1, 2];
    for (const s of [1, 1e-10, 1e-20, 1e-30, 1e-100, 1e-300, 1e20]) {
      const d = [s, 0.3 * s, 0.2 * s];
      expect(tri.intersectRay(ray([0, 0, 0], d), A, B, C), `s = ${s}`).toBe(Infinity);
      expect(tri.intersectRayFrontFace(ray([0, 0, 0], d), A, B, C), `s = ${s}`).toBe(Infinity);
      // and the same triangle ahead is hit at t = 1/s (units of the direction)
      const back = [-s, -0.3 * s, -0.2 * s];
      expect(tri.intersectRay(ray([0, 0, 0], back), A, B, C) * s).toBeCloseTo(1, 12);
    }
  });

  it('a crossing is a hit iff the exact t lies in [0, tMax] (origins on, near, behind the triangle; scaled directions; tMax at 0, at t, negative)',
    { timeout: 60_000 }, () => {
    const rng = new Rng(17);
    let n = 0, hits = 0, zeros = 0, misses = 0;
    const w = new Float64Array(3);
    for (let i = 0; i < 400; i++) {
      const small = i % 2 === 0;
      const P = [0, 1, 2].map(() => (small ? Float32Array.from([0, 1, 2].map(() => rng.int(201) - 100)) : rng.vec3(-3, 3)));
      const [A, B, C] = P;
      const s = [1 / 4, 1 / 8, 1 / 2, 3 / 16][i % 4], r = [1 / 8, 1 / 2, 1 / 4, 5 / 32][i % 4];
      const on = [0, 1, 2].map((k) => A[k] + s * (B[k] - A[k]) + r * (C[k] - A[k]));
      const u = rng.unitVec3();
      // on the plane (exactly for the integer triangles), a float32 rounding of it, a step off it
      const origins = [on, Array.from(Float32Array.from(on)), on.map((x, k) => x + 1e-9 * u[k]), on.map((x, k) => x - 1e-3 * u[k])];
      for (const o of origins) {
        const dir = rng.unitVec3();
        for (const scale of [1, 1e-10, 1e-25, 1e15]) {
          const d = [dir[0] * scale, dir[1] * scale, dir[2] * scale];
          const e = exactLineTriangle(o, d, A, B, C);
          if (e.t === null || !(Math.min(...e.bary) > 1e-3)) continue;
          const tx = toNumber(e.t);
          const tMaxes = [Infinity, 0, -1e-300, Math.abs(tx), tx, tx * (1 + 2 ** -52), tx * (1 - 2 ** -52), rng.range(0, 2) / scale];
          for (const tMax of tMaxes) {
            w.fill(NaN);
            const t = tri.intersectRay(ray(o, d, tMax), A, B, C, w);
            const front = tri.intersectRayFrontFace(ray(o, d, tMax), A, B, C);
            expect(front === t || front === Infinity).toBe(true);
            n++;
            const want = sign(e.t) >= 0 && (tMax === Infinity || (tMax >= 0 && cmp(e.t, exact(tMax)) <= 0));
            expect(t !== Infinity, `o ${o}, d ${d}, tMax ${tMax}, exact t ${tx}`).toBe(want);
            if (t === Infinity) { misses++; continue; }
            hits++;
            expect(t).toBeGreaterThanOrEqual(0);
            expect(t).toBeLessThanOrEqual(tMax);
            expectNoNaN(w, 'bary');
            if (sign(e.t) === 0) { expect(Object.is(t, 0)).toBe(true); zeros++; }
          }
        }
      }
    }
    expect(n).toBeGreaterThan(8000);
    expect(hits).toBeGreaterThan(2000);
    expect(misses).toBeGreaterThan(2000);
    expect(zeros).toBeGreaterThan(300);
  });

  it("settles an edge function that rounds to 0 by its exact sign (the origin 2^-60 outside edge bc misses)", () => {
    // in the ray's frame (d = +z, origin 0): b_x·c_y and b_y·c_x round to the same double
    const A = [1, -1, 1], B = [1 + 2 ** -30, 1 + 2 ** -29, 1], C = [-1, -(1 + 2 ** -30), 1];
    // exact sign of the edge function of bc at the origin, (b × c)_z: negative while a's is positive
    const bc = cross3(B, C)[2], ca = cross3(C, A)[2], ab = cross3(A, B)[2];
    expect([sign(bc), sign(ca), sign(ab)]).toEqual([-1, 1, 1]);
    expect(B[0] * C[1] - B[1] * C[0]).toBe(0); // what a plain double evaluation gives
    expect(tri.intersectRay(ray([0, 0, 0], [0, 0, 1]), A, B, C)).toBe(Infinity);
    // the neighbour across edge bc holds the origin (all three exact signs negative): it is hit
    const A2 = [-1, 1, 1];
    expect([sign(cross3(B, C)[2]), sign(cross3(C, A2)[2]), sign(cross3(A2, B)[2])]).toEqual([-1, -1, -1]);
    expect(tri.intersectRay(ray([0, 0, 0], [0, 0, 1]), A2, B, C)).toBe(1);
  });

  it('decides signs whose products underflow: a tiny triangle (size 1e-100) is hit inside and missed outside', () => {
    // edge functions about 1e-200: a product of two of them rounds to ±0, so only the signs decide
    const s = 1e-100, A = [0, 0, 0], B = [s, 0, 0], C = [0, s, 0];
    const w = new Float64Array(3);
    expect(tri.intersectRay(ray([0.25 * s, 0.5 * s, 1], [0, 0, -1]), A, B, C, w)).toBe(1);
    expect(Array.from(w)).toEqual([0.25, 0.25, 0.5]);
    // outside edge bc (a's weight −0.25), beyond ca (b's weight −0.25), and off both at once
    expect(tri.intersectRay(ray([0.75 * s, 0.5 * s, 1], [0, 0, -1]), A, B, C)).toBe(Infinity);
    expect(tri.intersectRay(ray([-0.25 * s, 0.5 * s, 1], [0, 0, -1]), A, B, C)).toBe(Infinity);
    expect(tri.intersectRay(ray([1.25 * s, -0.5 * s, 1], [0, 0, -1]), A, B, C)).toBe(Infinity);
    expect(tri.intersectRayFrontFace(ray([0.75 * s, 0.5 * s, 1], [0, 0, -1]), A, B, C)).toBe(Infinity);
  });

  it('its fast path gives the whole test (intersectRayWith) bit for bit: misses, behind, on the triangle, edges, vertices', () => {
    const rng = new Rng(31);
    const w1 = new Float64Array(3), w2 = new Float64Array(3);
    let n = 0, hits = 0, zeroT = 0;
    const check = (r: { origin: ArrayLike<number>; direction: ArrayLike<number>; tMax: number }, A: ArrayLike<number>,
      B: ArrayLike<number>, C: ArrayLike<number>) => {
      for (const cull of [false, true]) {
        w1.fill(NaN); w2.fill(NaN);
        const t = cull ? tri.intersectRayFrontFace(r, A, B, C, w1) : tri.intersectRay(r, A, B, C, w1);
        expect(t).toBe(intersectRayWith(r, A, B, C, w2, cull));
        expect(Array.from(w1)).toEqual(Array.from(w2));
        n++;
        if (t !== Infinity) hits++;
        if (t === 0) zeroT++;
      }
    };
    for (const regime of TRIANGLE_REGIMES) {
      for (const c0 of triangleCases(rng, 500, regime)) {
        const m = Float32Array.of(c0.direction[0] + rng.range(-1, 1), c0.direction[1] + rng.range(-1, 1), c0.direction[2] + rng.range(-1, 1));
        const back = Float32Array.of(-c0.direction[0], -c0.direction[1], -c0.direction[2]);
        // an origin exactly on the triangle, (a + b + 2c) / 4 in double: t is 0 up to rounding, either sign
        const on = [0, 1, 2].map((k) => (c0.a[k] + c0.b[k] + 2 * c0.c[k]) / 4);
        check(c0, c0.a, c0.b, c0.c);
        check({ origin: c0.origin, direction: m, tMax: rng.range(0, 3) }, c0.a, c0.b, c0.c);
        check({ origin: c0.origin, direction: back, tMax: Infinity }, c0.a, c0.b, c0.c);
        check({ origin: on, direction: c0.direction, tMax: Infinity }, c0.a, c0.b, c0.c);
        // the edges of t: tMax 0 and negative, short and long directions
        const tiny = Array.from(c0.direction, (x) => x * 1e-20), huge = Array.from(back, (x) => x * 1e20);
        check({ origin: on, direction: c0.direction, tMax: 0 }, c0.a, c0.b, c0.c);
        check({ origin: on, direction: back, tMax: -1e-300 }, c0.a, c0.b, c0.c);
        check({ origin: c0.origin, direction: tiny, tMax: Infinity }, c0.a, c0.b, c0.c);
        check({ origin: c0.origin, direction: huge, tMax: Infinity }, c0.a, c0.b, c0.c);
      }
    }
    // rays through shared edges and vertices: edge functions that round to 0
    for (const { mesh, dist, above } of watertightMeshes().slice(0, 2)) {
      for (const r of aimedRays(mesh, 400, 3, dist, above)) {
        for (const t of r.around) { const [A, B, C] = triangleOf(mesh, t); check(r, A, B, C); }
      }
    }
    expect(n).toBeGreaterThan(16000);
    expect(hits).toBeGreaterThan(4000);
    expect(zeroT).toBeGreaterThan(100);
  });

  it('intersectRayFrontFace keeps counter-clockwise triangles seen from the origin, on every dominant axis', () => {
    const rng = new Rng(8);
    const w1 = new Float64Array(3), w2 = new Float64Array(3);
    let front = 0, back = 0;
    for (let i = 0; i < 3000; i++) {
      const c0 = triangleCases(rng, 1, 'random')[0];
      const t = tri.intersectRay(c0, c0.a, c0.b, c0.c, w1);
      const tf = tri.intersectRayFrontFace(c0, c0.a, c0.b, c0.c, w2);
      const e = exactRayTriangle(c0.origin, c0.direction, c0.a, c0.b, c0.c);
      if (e.facing < 0) {
        front++;
        expect(tf).toBe(t);
        expect(Array.from(w2)).toEqual(Array.from(w1));
      } else {
        back++;
        expect(tf).toBe(Infinity);
      }
    }
    expect(front).toBeGreaterThan(1000);
    expect(back).toBeGreaterThan(1000);
  });

  it('t and weights match the exact oracle on random, sliver, grazing and far-from-origin triangles', () => {
    const rng = new Rng(21);
    const w = new Float64Array(3);
    for (const regime of TRIANGLE_REGIMES) {
      const et = new Worst(), eb = new Worst();
      for (const c0 of triangleCases(rng, 2000, regime)) {
        const e = exactRayTriangle(c0.origin, c0.direction, c0.a, c0.b, c0.c);
        const t = tri.intersectRay(c0, c0.a, c0.b, c0.c, w);
        // float32 rounding of the inputs can move the aimed point out of a sliver: the exact oracle decides
        if (!e.hit) continue;
        expect(t, 'an exact hit is a hit').not.toBe(Infinity);
        expectNoNaN(w, 'bary');
        et.add(Math.abs(t - e.t) / e.t, c0);
        eb.add(Math.max(...[0, 1, 2].map((k) => Math.abs(w[k] - e.bary[k]))), c0);
      }
      et.expectAtMost(1e-9, `t relative error, ${regime}`);
      eb.expectAtMost(1e-8, `barycentric error, ${regime}`);
      report({ module: 'triangle', fn: 'intersectRay', inputs: `2000 float32 rays, ${regime}`, metric: 't relative error vs exact', worst: et.value,
        samples: et.count, bound: 1e-9 });
      report({ module: 'triangle', fn: 'intersectRay', inputs: `2000 float32 rays, ${regime}`, metric: 'barycentric absolute error vs exact', worst: eb.value,
        samples: eb.count, bound: 1e-8 });
    }
  });

  it("agrees with three's Ray.intersectTriangle on hit/miss and t", () => {
    const rng = new Rng(5);
    const r3 = new THREE.Ray(), A = new THREE.Vector3(), B = new THREE.Vector3(), C = new THREE.Vector3(), hit = new THREE.Vector3();
    let hits = 0;
    for (let i = 0; i < 4000; i++) {
      const c0 = triangleCases(rng, 1, 'random')[0];
      if (i % 2) c0.direction[rng.int(3)] += rng.range(-1, 1);
      r3.origin.fromArray(c0.origin); r3.direction.fromArray(c0.direction);
      A.fromArray(c0.a); B.fromArray(c0.b); C.fromArray(c0.c);
      const h = r3.intersectTriangle(A, B, C, false, hit);
      const t = tri.intersectRay(c0, c0.a, c0.b, c0.c);
      expect(t === Infinity).toBe(h === null);
      if (h) {
        hits++;
        expect(Math.abs(t - h.distanceTo(r3.origin) / r3.direction.length())).toBeLessThan(1e-9 * (1 + t));
      }
    }
    expect(hits).toBeGreaterThan(2000);
  });
});

describe('triangle.intersectRayMollerTrumbore (fast tier)', () => {
  const a = [0, 0, 0], b = [1, 0, 0], c = [0, 1, 0];

  it('hits, misses and never gives NaN like intersectRay on clear cases', () => {
    const w = new Float64Array(3);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, 2], [0, 0, -1]), a, b, c, w)).toBe(2);
    expect(Array.from(w)).toEqual([0.25, 0.25, 0.5]);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, -4], [0, 0, 2]), a, b, c)).toBe(2);
    const u = Float64Array.of(7, 7, 7);
    expect(tri.intersectRayMollerTrumbore(ray([0.75, 0.5, 2], [0, 0, -1]), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, 2], [0, 0, 1]), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, 2], [0, 0, -1], 1.5), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, 2], [0, 0, 0]), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([NaN, 0.5, 2], [0, 0, -1]), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([0.25, 0.5, 2], [0, 0, -1], NaN), a, b, c, u)).toBe(Infinity);
    expect(tri.intersectRayMollerTrumbore(ray([-1, 0.25, 0], [1, 0, 0]), a, b, c, u)).toBe(Infinity);
    expect(Array.from(u)).toEqual([7, 7, 7]);
  });

  it('t and weights match the exact oracle (random 1e-9, slivers 1e-7)', () => {
    const rng = new Rng(22);
    const w = new Float64Array(3);
    for (const regime of TRIANGLE_REGIMES) {
      const et = new Worst(), eb = new Worst();
      for (const c0 of triangleCases(rng, 2000, regime)) {
        const e = exactRayTriangle(c0.origin, c0.direction, c0.a, c0.b, c0.c);
        if (!e.hit) continue;
        const t = tri.intersectRayMollerTrumbore(c0, c0.a, c0.b, c0.c, w);
        expect(t, 'an exact hit well inside is a hit').not.toBe(Infinity);
        et.add(Math.abs(t - e.t) / e.t, c0);
        eb.add(Math.max(...[0, 1, 2].map((k) => Math.abs(w[k] - e.bary[k]))), c0);
      }
      const bound = regime.startsWith('sliver') ? 1e-7 : 1e-9;
      et.expectAtMost(bound, `t relative error, ${regime}`);
      eb.expectAtMost(bound, `barycentric error, ${regime}`);
      report({ module: 'triangle', fn: 'intersectRayMollerTrumbore', inputs: `2000 float32 rays, ${regime}`, metric: 't relative error vs exact',
        worst: et.value, samples: et.count, bound });
      report({ module: 'triangle', fn: 'intersectRayMollerTrumbore', inputs: `2000 float32 rays, ${regime}`, metric: 'barycentric absolute error vs exact',
        worst: eb.value, samples: eb.count, bound });
    }
  });
});

/** Exact orthogonal-projection barycentrics: (q_i × r_i)·n / n·n in rationals. */
function exactBary(p: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): number[] {
  const X = (v: ArrayLike<number>) => [exact(v[0]), exact(v[1]), exact(v[2])];
  const P = X(p), A = X(a), B = X(b), C = X(c);
  const d = (u: Rational[], v: Rational[]) => [sub(u[0], v[0]), sub(u[1], v[1]), sub(u[2], v[2])];
  const cr = (u: Rational[], v: Rational[]) => [sub(mul(u[1], v[2]), mul(u[2], v[1])), sub(mul(u[2], v[0]), mul(u[0], v[2])),
    sub(mul(u[0], v[1]), mul(u[1], v[0]))];
  const dt = (u: Rational[], v: Rational[]) => add(add(mul(u[0], v[0]), mul(u[1], v[1])), mul(u[2], v[2]));
  const n = cr(d(B, A), d(C, A)), nn = dt(n, n);
  const w = [dt(cr(d(B, P), d(C, P)), n), dt(cr(d(C, P), d(A, P)), n), dt(cr(d(A, P), d(B, P)), n)];
  return w.map((x) => toNumber(div(x, nn)));
}

describe('triangle.barycentric', () => {
  it('weights are within 1e-14 of exact (slivers of height 1e-4: 1e-11), small weights included', () => {
    const rng = new Rng(31);
    const out = new Float64Array(3);
    for (const regime of ['random', 'sliver (height 1e-4 of length)', 'far from origin (1e5)'] as const) {
      const worst = new Worst();
      for (const c0 of triangleCases(rng, 1500, regime)) {
        // a point of the triangle, rounded to float32 (off the plane by that rounding), and small weights
        const u = rng.next() < 0.5 ? 1e-6 : rng.next(), v = rng.next() * (1 - u);
        const p = Float32Array.from([0, 1, 2], (k) => c0.a[k] + u * (c0.b[k] - c0.a[k]) + v * (c0.c[k] - c0.a[k]));
        tri.barycentric(out, p, c0.a, c0.b, c0.c);
        expectNoNaN(out, 'barycentric');
        const want = exactBary(p, c0.a, c0.b, c0.c);
        worst.add(Math.max(...[0, 1, 2].map((k) => Math.abs(out[k] - want[k]))), { p, c0 });
      }
      const bound = regime === 'sliver (height 1e-4 of length)' ? 1e-11 : 1e-14;
      worst.expectAtMost(bound, `barycentric error per weight, ${regime}`);
      report({ module: 'triangle', fn: 'barycentric', inputs: `1500 float32 points (weights to 1e-6), ${regime}`, metric: 'absolute error per weight vs exact',
        worst: worst.value, samples: worst.count, bound });
    }
  });

  it('degenerate triangles give the nearest point of the longest edge, coincident vertices [1, 0, 0]', () => {
    const out = new Float64Array(3);
    expect(Array.from(tri.barycentric(out, [1, 5, 0], [0, 0, 0], [4, 0, 0], [2, 0, 0]))).toEqual([0.75, 0.25, 0]);
    expect(Array.from(tri.barycentric(out, [9, 5, 0], [0, 0, 0], [4, 0, 0], [2, 0, 0]))).toEqual([0, 1, 0]);
    expect(Array.from(tri.barycentric(out, [1, 5, 0], [2, 0, 0], [0, 0, 0], [4, 0, 0]))).toEqual([0, 0.75, 0.25]);
    expect(Array.from(tri.barycentric(out, [1, 5, 0], [3, 3, 3], [3, 3, 3], [3, 3, 3]))).toEqual([1, 0, 0]);
  });

  it('out may alias p', () => {
    const p = Float64Array.of(0.25, 0.5, 0);
    tri.barycentric(p, p, [0, 0, 0], [1, 0, 0], [0, 1, 0]);
    expect(Array.from(p)).toEqual([0.25, 0.25, 0.5]);
  });
});

describe('triangle.closestPoint and area', () => {
  it('closestPoint is within 1e-12 relative of the float64 distance (random and sliver triangles, points all around)', () => {
    const rng = new Rng(41);
    const q = new Float64Array(3);
    for (const regime of ['random', 'sliver (height 1e-4 of length)'] as const) {
      const worst = new Worst();
      for (const c0 of triangleCases(rng, 3000, regime)) {
        const p = rng.vec3(-2, 2);
        tri.closestPoint(q, p, c0.a, c0.b, c0.c);
        expectNoNaN(q, 'closestPoint');
        const got = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), want = distanceToTriangle64(p, c0.a, c0.b, c0.c);
        worst.add(Math.abs(got - want) / want, { p, c0 });
      }
      worst.expectAtMost(1e-12, `closestPoint distance, ${regime}`);
      report({ module: 'triangle', fn: 'closestPoint', inputs: `3000 float32 points, ${regime}`, metric: 'relative distance error vs float64',
        worst: worst.value, samples: worst.count, bound: 1e-12 });
    }
  });

  it('closestPoint is the nearest point on slivers: within 1e-9 of the length of the exact distance (heights 1e-3 to 1e-7 of the ' +
    'length, large coordinates)', () => {
    // the repro: p inside the sliver (weights 0.25, 0.34, 0.41) was answered 293 away
    const q = new Float64Array(3);
    tri.closestPoint(q, [-2048, 0, 0.24995], [-8192, 0, 1], [0, 0, 0], [-1, 0, 0]);
    expect(Math.hypot(q[0] + 2048, q[1], q[2] - 0.24995)).toBeLessThan(1e-9);
    const rng = new Rng(43);
    const worst = new Worst();
    for (let i = 0; i < 1500; i++) {
      const L = 2 ** rng.int(14), h = L * 10 ** -(3 + rng.int(5));
      const a = rng.vec3(-L, L), b = rng.vec3(-L, L);
      const s = rng.range(-0.2, 1.2), up = rng.unitVec3();
      const c = Float32Array.from([0, 1, 2].map((k) => a[k] + s * (b[k] - a[k]) + h * up[k]));
      // points in the sliver, near it and around it
      const w0 = rng.range(-0.1, 1), w1 = rng.range(-0.1, 1 - w0), w2 = 1 - w0 - w1, off = rng.unitVec3(), r = [0, h, L * 1e-3, L][i % 4];
      const p = Float32Array.from([0, 1, 2].map((k) => w0 * a[k] + w1 * b[k] + w2 * c[k] + r * off[k]));
      tri.closestPoint(q, p, a, b, c);
      expectNoNaN(q, 'closestPoint');
      const got = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), want = exactDistanceToTriangle(p, a, b, c);
      worst.add(Math.abs(got - want) / L, { p, a, b, c });
    }
    worst.expectAtMost(1e-9, 'closestPoint distance on slivers, relative to the triangle size');
    report({ module: 'triangle', fn: 'closestPoint', inputs: '1500 float32 slivers (height 1e-3 to 1e-7 of the length), points in, near and around',
      metric: 'distance error vs exact, relative to the length', worst: worst.value, samples: worst.count, bound: 1e-9 });
  });

  it("closestPoint decides its region by barycentric's weights: the plane projection where all are ≥ 0, an edge point elsewhere", () => {
    const rng = new Rng(44);
    const q = new Float64Array(3), w = new Float64Array(3), wq = new Float64Array(3);
    let inside = 0, outside = 0;
    for (let i = 0; i < 4000; i++) {
      const a = rng.vec3(), b = rng.vec3(), c = rng.vec3(), p = rng.vec3(-1.5, 1.5);
      tri.barycentric(w, p, a, b, c);
      tri.closestPoint(q, p, a, b, c);
      tri.barycentric(wq, q, a, b, c);
      if (w[0] >= 0 && w[1] >= 0 && w[2] >= 0) {
        // q is p's projection: the same weights, and p − q along the normal
        inside++;
        for (let k = 0; k < 3; k++) expect(Math.abs(wq[k] - w[k])).toBeLessThanOrEqual(1e-9);
      } else {
        outside++;
        expect(Math.min(Math.abs(wq[0]), Math.abs(wq[1]), Math.abs(wq[2]))).toBeLessThanOrEqual(1e-9);
        expect(Math.min(wq[0], wq[1], wq[2])).toBeGreaterThanOrEqual(-1e-9);
      }
    }
    expect(inside).toBeGreaterThan(300);
    expect(outside).toBeGreaterThan(300);
  });

  it("equals three's Triangle.closestPointToPoint to 1e-12 and handles vertex, edge and face regions", () => {
    const rng = new Rng(42);
    const q = new Float64Array(3), t3 = new THREE.Triangle(), p3 = new THREE.Vector3(), r3 = new THREE.Vector3();
    for (let i = 0; i < 2000; i++) {
      const a = rng.vec3(), b = rng.vec3(), c = rng.vec3(), p = rng.vec3(-2, 2);
      t3.set(new THREE.Vector3(...a), new THREE.Vector3(...b), new THREE.Vector3(...c));
      t3.closestPointToPoint(p3.fromArray(p), r3);
      tri.closestPoint(q, p, a, b, c);
      expect(Math.hypot(q[0] - r3.x, q[1] - r3.y, q[2] - r3.z)).toBeLessThan(1e-12);
    }
    expect(Array.from(tri.closestPoint(q, [-1, -1, 3], [0, 0, 0], [1, 0, 0], [0, 1, 0]))).toEqual([0, 0, 0]);
    expect(Array.from(tri.closestPoint(q, [0.5, -1, 3], [0, 0, 0], [1, 0, 0], [0, 1, 0]))).toEqual([0.5, 0, 0]);
    expect(Array.from(tri.closestPoint(q, [0.25, 0.25, 3], [0, 0, 0], [1, 0, 0], [0, 1, 0]))).toEqual([0.25, 0.25, 0]);
  });

  it('closestPoint of a degenerate triangle is the nearest point of its edges, never NaN', () => {
    const q = new Float64Array(3);
    expect(Array.from(tri.closestPoint(q, [1, 5, 0], [0, 0, 0], [4, 0, 0], [2, 0, 0]))).toEqual([1, 0, 0]);
    expect(Array.from(tri.closestPoint(q, [1, 5, 0], [3, 3, 3], [3, 3, 3], [3, 3, 3]))).toEqual([3, 3, 3]);
    const p = Float64Array.of(9, 1, 0);
    tri.closestPoint(p, p, [0, 0, 0], [4, 0, 0], [4, 0, 0]);
    expect(Array.from(p)).toEqual([4, 0, 0]);
  });

  it("area is |(b − a) × (c − a)| / 2 and equals three's Triangle.getArea", () => {
    expect(tri.area([0, 0, 0], [2, 0, 0], [0, 3, 0])).toBe(3);
    expect(tri.area([0, 0, 0], [2, 0, 0], [1, 0, 0])).toBe(0);
    const rng = new Rng(43), t3 = new THREE.Triangle();
    for (let i = 0; i < 500; i++) {
      const a = rng.vec3(), b = rng.vec3(), c = rng.vec3();
      t3.set(new THREE.Vector3(...a), new THREE.Vector3(...b), new THREE.Vector3(...c));
      expect(tri.area(a, b, c)).toBeCloseTo(t3.getArea(), 12);
    }
  });
});
