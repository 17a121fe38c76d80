import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { OBB as ThreeOBB } from 'three/examples/jsm/math/OBB.js';
import * as obb from '../../src/geometry/obb.js';
import { OBB } from '../../src/geometry/obb.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import {
  type Box, randomPair, beamPair, randomBox, satSeparation, pairScale, boxExcess, closestPointOracle, rayEntryOracle,
  fromBoxFrame, inverse3, det3, orthonormalAxes, randomRotation, rotationAxisAngle, multiply3, f32,
} from '../../oracle/obb.js';

/** The documented margin of intersects: pairs closer than this (relative to pairScale) to touching may go either way. */
const SAT_MARGIN = 1e-7;

function boxScale(b: Box): number {
  return b.halfExtents[0] + b.halfExtents[1] + b.halfExtents[2] + Math.hypot(b.center[0], b.center[1], b.center[2]);
}

/** A random affine 4×4 (column-major): rotation · diag(scale) with optional shear and mirror, plus translation. */
function randomAffine(rng: Rng, opts: { shear?: boolean; mirror?: boolean; uniform?: boolean }): Float64Array {
  const R = randomRotation(rng);
  const s0 = rng.range(0.3, 3), s1 = opts.uniform ? s0 : rng.range(0.3, 3), s2 = opts.uniform ? s0 : rng.range(0.3, 3);
  const S = Float64Array.of(s0, 0, 0, 0, s1, 0, 0, 0, s2);
  if (opts.shear) {
    S[3] = rng.range(-1.5, 1.5);
    S[6] = rng.range(-1.5, 1.5);
    S[7] = rng.range(-1.5, 1.5);
  }
  if (opts.mirror) {
    const k = rng.int(3);
    for (let r = 0; r < 3; r++) S[3 * k + r] = -S[3 * k + r];
  }
  const L = opts.shear ? multiply3(multiply3(R, S), randomRotation(rng)) : multiply3(R, S);
  const m = new Float64Array(16);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = L[3 * c + r];
  m[12] = rng.range(-5, 5);
  m[13] = rng.range(-5, 5);
  m[14] = rng.range(-5, 5);
  m[15] = 1;
  return m;
}

function mapPoint(m: ArrayLike<number>, p: ArrayLike<number>): number[] {
  return [
    m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
    m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
    m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
  ];
}

function det4x3(m: ArrayLike<number>): number {
  return det3([m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);
}

/** Deviation of a column-major 3×3 from orthonormal: max |RᵀR − I|. */
function orthonormalityError(r: ArrayLike<number>): number {
  let w = 0;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      const d = r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2];
      w = Math.max(w, Math.abs(d - (i === j ? 1 : 0)));
    }
  return w;
}

/** Points of a box: its 8 corners, 6 face centres and `n` random points inside. */
function samplePoints(rng: Rng, b: Box, n: number): number[][] {
  const pts: number[][] = [];
  const e = b.halfExtents;
  for (let k = 0; k < 8; k++) pts.push(fromBoxFrame(b, [k & 1 ? e[0] : -e[0], k & 2 ? e[1] : -e[1], k & 4 ? e[2] : -e[2]]));
  for (let i = 0; i < 3; i++) for (const s of [-1, 1]) { const q = [0, 0, 0]; q[i] = s * e[i]; pts.push(fromBoxFrame(b, q)); }
  for (let k = 0; k < n; k++) pts.push(fromBoxFrame(b, [rng.range(-e[0], e[0]), rng.range(-e[1], e[1]), rng.range(-e[2], e[2])]));
  return pts;
}

describe('obb.intersects (15-axis SAT)', { timeout: 30_000 }, () => {
  it('oracle sanity: the float64 separation of axis-aligned boxes is their gap (or minus the penetration depth)', () => {
    const rng = new Rng(100);
    const I = Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
    for (let i = 0; i < 200; i++) {
      const a: Box = { center: Float32Array.of(0, 0, 0), halfExtents: Float32Array.of(1, 2, 3), rotation: I };
      const g = rng.range(-0.5, 0.5);
      const k = rng.int(3);
      const c = new Float32Array(3);
      c[k] = a.halfExtents[k] + 0.5 + g;
      const b: Box = { center: c, halfExtents: Float32Array.of(0.5, 0.5, 0.5), rotation: I };
      expect(satSeparation(a, b)).toBeCloseTo(c[k] - a.halfExtents[k] - 0.5, 12);
    }
  });

  it('agrees with the float64 15-axis oracle on 10^5 random, near-contact and nearly parallel pairs outside the 1e-7 margin', () => {
    const rng = new Rng(101);
    const n = 100000;
    let undecided = 0, wrong = 0, disagreeInMargin = 0;
    const worst = new Worst<{ a: Box; b: Box; s: number }>();
    for (let i = 0; i < n; i++) {
      const p = randomPair(rng, i);
      const rel = Math.abs(p.separation) / pairScale(p.a, p.b);
      const got = obb.intersects(p.a, p.b);
      const want = p.separation <= 0;
      if (rel <= SAT_MARGIN) undecided++;
      if (got !== want) {
        worst.add(rel, { a: p.a, b: p.b, s: p.separation });
        if (rel > SAT_MARGIN) wrong++;
        else disagreeInMargin++;
      }
    }
    expect(wrong).toBe(0);
    worst.count = Math.max(worst.count, 1);
    worst.expectAtMost(SAT_MARGIN, 'relative |separation| of a disagreeing pair');
    report({
      module: 'obb', fn: 'intersects', inputs: '10^5 pairs: free, near contact, nearly parallel (1e-9…1e-2 rad)',
      metric: 'largest |separation| / (Σ half extents + centre distance) of a pair decided differently from the float64 oracle',
      worst: worst.value, samples: n, bound: SAT_MARGIN,
      note: `${disagreeInMargin} disagreements, all within the margin; ${undecided} pairs lie within it`,
    });
  });

  it('is symmetric outside the margin and true for coincident and nested boxes', () => {
    const rng = new Rng(102);
    let asymmetric = 0, missed = 0;
    for (let i = 0; i < 6000; i++) {
      const p = randomPair(rng, i);
      if (Math.abs(p.separation) / pairScale(p.a, p.b) <= SAT_MARGIN) continue;
      if (obb.intersects(p.b, p.a) !== obb.intersects(p.a, p.b)) asymmetric++;
    }
    for (let i = 0; i < 1000; i++) {
      const a = randomBox(rng);
      const inner: Box = { center: a.center, halfExtents: Float32Array.of(0, 0, 0), rotation: f32(randomRotation(rng)) };
      if (!obb.intersects(a, a) || !obb.intersects(a, inner) || !obb.intersects(inner, a)) missed++;
    }
    expect(asymmetric).toBe(0);
    expect(missed).toBe(0);
  });

  it('treats the empty box as intersecting nothing and touching faces as intersecting', () => {
    const a = new OBB([0, 0, 0], [1, 1, 1]);
    const b = new OBB([2, 0, 0], [1, 1, 1]);
    expect(obb.intersects(a, b)).toBe(true);
    b.center[0] = 2.0000002;
    expect(obb.intersects(a, b)).toBe(false);
    const e = obb.makeEmpty(new OBB());
    expect(obb.isEmpty(e)).toBe(true);
    expect(obb.intersects(a, e)).toBe(false);
    expect(obb.intersects(e, a)).toBe(false);
  });

  it('handles exactly parallel and improper (mirrored) axes', () => {
    const rng = new Rng(103);
    let wrong = 0;
    for (let i = 0; i < 3000; i++) {
      const p = randomPair(rng, i);
      // flip one axis of b: the same box, left-handed rotation
      const k = rng.int(3);
      const flipped: Box = { center: p.b.center, halfExtents: p.b.halfExtents, rotation: Float32Array.from(p.b.rotation) };
      for (let r = 0; r < 3; r++) flipped.rotation[3 * k + r] = -flipped.rotation[3 * k + r];
      if (Math.abs(p.separation) / pairScale(p.a, p.b) > SAT_MARGIN && obb.intersects(p.a, flipped) !== p.separation <= 0) wrong++;
    }
    // identical rotations (every edge pair exactly parallel), sliding along and across
    for (let i = 0; i < 2000; i++) {
      const a = randomBox(rng);
      const b: Box = { center: new Float32Array(3), halfExtents: a.halfExtents, rotation: a.rotation };
      const A = orthonormalAxes(a.rotation);
      const s = rng.range(-0.3, 0.3) + 2 * a.halfExtents[0];
      for (let r = 0; r < 3; r++) b.center[r] = a.center[r] + s * A[0][r] + rng.range(-0.1, 0.1) * a.halfExtents[1] * A[1][r];
      const sep = satSeparation(a, b);
      if (Math.abs(sep) / pairScale(a, b) > SAT_MARGIN && obb.intersects(a, b) !== sep <= 0) wrong++;
    }
    expect(wrong).toBe(0);
  });
});

describe('obb.intersectsAABB', () => {
  it('agrees with the float64 oracle (the AABB as an identity-rotation box) outside the margin', () => {
    const rng = new Rng(111);
    const n = 20000;
    const worst = new Worst();
    let wrong = 0;
    for (let i = 0; i < n; i++) {
      const p = randomPair(rng, i);
      const aabbBox: Box = { center: p.a.center, halfExtents: p.a.halfExtents, rotation: Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1) };
      const c = p.a.center, e = p.a.halfExtents;
      // min/max in double so the AABB is exactly the box the oracle sees
      const box = { min: [c[0] - e[0], c[1] - e[1], c[2] - e[2]], max: [c[0] + e[0], c[1] + e[1], c[2] + e[2]] };
      const s = satSeparation(aabbBox, p.b);
      const rel = Math.abs(s) / pairScale(aabbBox, p.b);
      const got = obb.intersectsAABB(p.b, box);
      if (got !== s <= 0) {
        worst.add(rel);
        if (rel > SAT_MARGIN) wrong++;
      } else worst.add(0);
    }
    expect(wrong).toBe(0);
    worst.expectAtMost(SAT_MARGIN, 'intersectsAABB disagreement');
    expect(obb.intersectsAABB(new OBB([0, 0, 0], [1, 1, 1]), { min: [1, 1, 1], max: [0, 0, 0] })).toBe(false);
    report({ module: 'obb', fn: 'intersectsAABB', inputs: '2·10^4 pairs: free, near contact, nearly parallel',
      metric: 'largest relative |separation| of a disagreeing pair', worst: worst.value, samples: n, bound: SAT_MARGIN });
  });
});

describe('obb.intersects and obb.intersectsAABB: the inlined SAT and overlapInFrameOfA agree bit for bit', () => {
  // intersects inlines overlapInFrameOfA for speed; intersectsAABB calls it. With the AABB given to
  // intersects as an identity-rotation OBB (centre and half extents float32, so min/max and back are
  // exact) both paths feed the same doubles to the same 15 comparisons: any drift between the two
  // copies shows as a differing answer, first at the contact boundary, which this walks to.
  const I = Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
  const asAABB = (a: Box) => {
    const c = a.center, e = a.halfExtents;
    return { min: [c[0] - e[0], c[1] - e[1], c[2] - e[2]], max: [c[0] + e[0], c[1] + e[1], c[2] + e[2]] };
  };
  const pairs = (seed: number, n: number) => {
    const rng = new Rng(seed);
    const out: { a: Box; b: Box }[] = [];
    for (let i = 0; i < n; i++) {
      const p = randomPair(rng, i);
      out.push({ a: { center: p.a.center, halfExtents: p.a.halfExtents, rotation: I }, b: p.b });
    }
    for (let i = 0; i < 30; i++) for (const overlap of [true, false]) {
      const p = beamPair(rng, overlap);
      out.push({ a: { center: p.a.center, halfExtents: p.a.halfExtents, rotation: I }, b: p.b });
    }
    return out;
  };

  it('on random, near-contact, nearly parallel and beam pairs', () => {
    let differ = 0, hits = 0;
    for (const { a, b } of pairs(1201, 20000)) {
      const inlined = obb.intersects(a, b), called = obb.intersectsAABB(b, asAABB(a));
      if (inlined !== called) differ++;
      if (inlined) hits++;
    }
    expect(differ).toBe(0);
    expect(hits).toBeGreaterThan(1000); // both answers are exercised
  });

  it('at the contact boundary, to the last double (b moved from a centre along a direction)', () => {
    // centres in double (OBBLike takes any array), so bisection reaches adjacent doubles and any
    // change to the deciding comparison of either copy (the edge-axis slack included) flips one side
    const rng = new Rng(1203);
    let differ = 0, walked = 0;
    for (const { a, b } of pairs(1202, 3000)) {
      const u = rng.next() < 0.5 ? rng.unitVec3() : [b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]];
      const at = (t: number) => ({ ...b, center: [a.center[0] + t * u[0], a.center[1] + t * u[1], a.center[2] + t * u[2]] });
      let lo = 0, hi = 1;
      while (obb.intersects(a, at(hi)) && hi < 1e6) hi *= 2;
      if (obb.intersects(a, at(hi)) || !obb.intersects(a, at(lo))) continue;
      for (;;) {
        const mid = 0.5 * (lo + hi);
        if (mid === lo || mid === hi) break;
        if (obb.intersects(a, at(mid))) lo = mid; else hi = mid;
      }
      walked++;
      for (const t of [lo, hi]) {
        const c = at(t);
        if (obb.intersects(a, c) !== obb.intersectsAABB(c, asAABB(a))) differ++;
      }
    }
    expect(walked).toBeGreaterThan(2500);
    expect(differ).toBe(0);
  });

  it('on exactly touching boxes (signed-permutation axes, dyadic sizes: face, edge and corner contact)', () => {
    const rng = new Rng(1204);
    let differ = 0, touching = 0;
    for (let i = 0; i < 3000; i++) {
      const perm = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]][rng.int(6)];
      const rot = new Float32Array(9);
      for (let j = 0; j < 3; j++) rot[3 * j + perm[j]] = rng.next() < 0.5 ? -1 : 1;
      const ea = [1, 2, 3].map(() => (1 + rng.int(64)) / 16), eb = [1, 2, 3].map(() => (1 + rng.int(64)) / 16);
      const ca = [1, 2, 3].map(() => rng.int(64) / 8);
      // b's half extent along world axis k is eb[perm⁻¹ k]; place b so that it touches a on 1–3 axes
      const ebWorld = [0, 0, 0];
      for (let j = 0; j < 3; j++) ebWorld[perm[j]] = eb[j];
      const cb = ca.map((c, k) => {
        const r = rng.int(3);
        const touch = ea[k] + ebWorld[k];
        return r === 0 ? c + touch : r === 1 ? c - touch : c + rng.int(16) / 16 - 0.5;
      });
      const a: Box = { center: Float32Array.from(ca), halfExtents: Float32Array.from(ea), rotation: I };
      const b: Box = { center: Float32Array.from(cb), halfExtents: Float32Array.from(eb), rotation: rot };
      for (const nudge of [0, 1e-6, -1e-6]) {
        const bb = { ...b, center: [cb[0] + nudge, cb[1] + nudge, cb[2] + nudge] };
        const inlined = obb.intersects(a, bb);
        if (nudge === 0 && inlined) touching++;
        if (inlined !== obb.intersectsAABB(bb, asAABB(a))) differ++;
      }
    }
    expect(touching).toBeGreaterThan(2000);
    expect(differ).toBe(0);
  });
});

describe('obb.containsPoint and obb.closestPoint', () => {
  it('containsPoint agrees with the box-frame oracle except within 1e-6 of a face', () => {
    const rng = new Rng(121);
    const n = 20000;
    let near = 0, wrong = 0;
    for (let i = 0; i < n; i++) {
      const b = randomBox(rng);
      const e = b.halfExtents;
      const q = [rng.range(-1.3, 1.3) * e[0], rng.range(-1.3, 1.3) * e[1], rng.range(-1.3, 1.3) * e[2]];
      if (i % 4 === 0) q[rng.int(3)] = (rng.next() < 0.5 ? -1 : 1) * e[0] * (1 + rng.logMagnitude(-9, -3));
      const p = f32(fromBoxFrame(b, q));
      const ex = boxExcess(b, p);
      if (Math.abs(ex) <= 1e-6 * boxScale(b)) { near++; continue; }
      if (obb.containsPoint(b, p) !== ex <= 0) wrong++;
    }
    expect(wrong).toBe(0);
    expect(near).toBeLessThan(n / 2);
    expect(obb.containsPoint(b0(), [NaN, 0, 0])).toBe(false);
    expect(obb.containsPoint(obb.makeEmpty(new OBB()), [0, 0, 0])).toBe(false);
    expect(obb.containsPoint(new OBB([0, 0, 0], [1, 1, 1]), [1, -1, 1])).toBe(true); // a corner is inside
  });

  it('closestPoint matches the clamp-in-box-frame oracle to 1e-6 of the box size and returns inside points unchanged', () => {
    const rng = new Rng(122);
    const n = 20000;
    const worst = new Worst();
    const out = new Float32Array(3);
    let outside = 0;
    for (let i = 0; i < n; i++) {
      const b = randomBox(rng);
      const p = rng.vec3(-4, 4);
      obb.closestPoint(out, b, p);
      const want = closestPointOracle(b, p);
      worst.add(Math.hypot(out[0] - want[0], out[1] - want[1], out[2] - want[2]) / boxScale(b), { b, p });
      if (!(boxExcess(b, out) <= 1e-6 * boxScale(b))) outside++;
    }
    expect(outside).toBe(0);
    worst.expectAtMost(1e-6, 'closestPoint distance to oracle / box size');
    // aliasing out = p, and a point inside stays put (up to float32 rounding of the round trip)
    const b = new OBB([1, 2, 3], [1, 2, 3], f32(rotationAxisAngle([1, 1, 0], 0.7)));
    const p = new Float32Array([1.5, 2.5, 2.5]);
    const before = Float32Array.from(p);
    obb.closestPoint(p, b, p);
    for (let k = 0; k < 3; k++) expect(Math.abs(p[k] - before[k])).toBeLessThan(1e-6);
    report({ module: 'obb', fn: 'closestPoint', inputs: '2·10^4 random boxes and points', metric: '|p − oracle| / (Σ half extents + |centre|)',
      worst: worst.value, samples: n, bound: 1e-6 });
  });
});

function b0(): OBB {
  return new OBB([0, 0, 0], [1, 1, 1]);
}

describe('obb.intersectRay', () => {
  it('agrees with a slab test in the box frame (double, adjugate inverse): hits between the grown and shrunk box', () => {
    const rng = new Rng(131);
    const n = 24000;
    const worst = new Worst();
    let hits = 0, graze = 0, wrong = 0, tangent = 0, grazeHits = 0;
    for (let i = 0; i < n; i++) {
      const b = randomBox(rng);
      const e = b.halfExtents;
      let origin: Float32Array, dir: Float32Array;
      if (i % 4 === 0) {
        // tangent to an edge: through a point of the edge (±e0, ±e1, z) (axes permuted at random), with
        // a direction in the outer cone (its two edge-normal components of opposite sign), so the exact
        // ray touches the box only there; float32 rounding leaves it within ~1e-7 of grazing
        const k0 = rng.int(3), k1 = (k0 + 1 + rng.int(2)) % 3, k2 = 3 - k0 - k1;
        const s0 = rng.next() < 0.5 ? -1 : 1, s1 = rng.next() < 0.5 ? -1 : 1;
        const q = [0, 0, 0], dq = [0, 0, 0];
        q[k0] = s0 * e[k0]; q[k1] = s1 * e[k1]; q[k2] = rng.range(-1, 1) * e[k2];
        dq[k0] = s0 * rng.range(0.1, 1); dq[k1] = -s1 * rng.range(0.1, 1); dq[k2] = rng.range(-1, 1);
        const hitPoint = fromBoxFrame(b, q);
        const m = b.rotation;
        const dw = [0, 1, 2].map((r) => m[r] * dq[0] + m[3 + r] * dq[1] + m[6 + r] * dq[2]);
        const back = rng.range(0.5, 5);
        origin = f32([hitPoint[0] - back * dw[0], hitPoint[1] - back * dw[1], hitPoint[2] - back * dw[2]]);
        dir = f32(dw);
        tangent++;
      } else {
        const target = fromBoxFrame(b, [rng.range(-1.2, 1.2) * e[0], rng.range(-1.2, 1.2) * e[1], rng.range(-1.2, 1.2) * e[2]]);
        origin = rng.vec3(-8, 8);
        if (i % 7 === 0) origin.set(f32(fromBoxFrame(b, [0.5 * e[0], -0.2 * e[1], 0.1 * e[2]])));
        dir = f32([target[0] - origin[0], target[1] - origin[1], target[2] - origin[2]].map((x) => x * rng.range(0.2, 3)));
      }
      const tMax = i % 3 === 0 ? rng.range(0, 2) : Infinity;
      const ray = { origin, direction: dir, tMax };
      const t = obb.intersectRay(b, ray);
      const inv = inverse3(b.rotation);
      const pad = 1e-6 * boxScale(b);
      const tGrown = rayEntryOracle(b, origin, dir, tMax, pad, inv);
      const tShrunk = rayEntryOracle(b, origin, dir, tMax, -pad, inv);
      if (Number.isNaN(t) || (tGrown === Infinity && t !== Infinity) || (tShrunk !== Infinity && t === Infinity)) wrong++;
      if (t !== Infinity) {
        hits++;
        if (!(t >= 0 && t <= tMax && t >= tGrown && (tShrunk === Infinity || t <= tShrunk))) wrong++;
        const tExact = rayEntryOracle(b, origin, dir, tMax, 0, inv);
        if (tExact !== Infinity) worst.add(Math.abs(t - tExact) * Math.hypot(dir[0], dir[1], dir[2]) / boxScale(b));
      }
      if ((tGrown === Infinity) !== (tShrunk === Infinity)) {
        graze++;
        if (t !== Infinity) grazeHits++;
      }
    }
    expect(wrong).toBe(0);
    expect(hits).toBeGreaterThan(n / 6);
    expect(graze).toBeGreaterThan(tangent / 2);
    worst.expectAtMost(1e-6, 'entry point distance to the oracle / box size');
    report({ module: 'obb', fn: 'intersectRay', inputs: '2.4·10^4 rays (random, tangent to an edge, from inside, finite tMax)',
      metric: '|t − t_oracle|·|d| / box size (hits)', worst: worst.value, samples: hits, bound: 1e-6,
      note: `${graze} rays within 1e-6 of grazing (${tangent} built tangent to an edge), ${grazeHits} of them reported hits` });
  });

  it('is NaN-safe: zero or NaN directions, origins on a face plane, negative tMax, empty box', () => {
    const b = new OBB([0, 0, 0], [1, 1, 1], f32(rotationAxisAngle([0, 0, 1], Math.PI / 2)));
    expect(obb.intersectRay(b, { origin: [0.5, 0, 0], direction: [0, 0, 0], tMax: Infinity })).toBe(0);
    expect(obb.intersectRay(b, { origin: [5, 0, 0], direction: [0, 0, 0], tMax: Infinity })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [NaN, 0, 0], tMax: Infinity })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [NaN, 0, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [1, 0, 0], tMax: NaN })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [1, 0, 0], tMax: -1 })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [1, 0, 0], tMax: 3 })).toBe(Infinity);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [1, 0, 0], tMax: 4 })).toBe(4);
    expect(obb.intersectRay(b, { origin: [-5, 0, 0], direction: [2, 0, 0], tMax: Infinity })).toBe(2);
    // identity box: the origin on the plane y = 1 of a face, moving within it (0·∞ in the slab)
    const c = new OBB([0, 0, 0], [1, 1, 1]);
    expect(obb.intersectRay(c, { origin: [-5, 1, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(4);
    expect(obb.intersectRay(c, { origin: [-5, 1, 0], direction: [1, -0, 0], tMax: Infinity })).toBe(4);
    expect(obb.intersectRay(c, { origin: [-5, 1.0000001, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(Infinity);
    expect(obb.intersectRay(obb.makeEmpty(new OBB()), { origin: [0, 0, 0], direction: [1, 0, 0], tMax: Infinity })).toBe(Infinity);
  });
});

describe('obb.corners', () => {
  it('writes the eight box-frame sign combinations, bit i of the index choosing +axis i', () => {
    const rng = new Rng(141);
    const out = new Float32Array(24);
    const worst = new Worst();
    for (let i = 0; i < 5000; i++) {
      const b = randomBox(rng);
      obb.corners(out, b);
      expectNoNaN(out, 'corners');
      const e = b.halfExtents;
      for (let k = 0; k < 8; k++) {
        const want = fromBoxFrame(b, [k & 1 ? e[0] : -e[0], k & 2 ? e[1] : -e[1], k & 4 ? e[2] : -e[2]]);
        worst.add(Math.hypot(out[3 * k] - want[0], out[3 * k + 1] - want[1], out[3 * k + 2] - want[2]) / boxScale(b));
      }
    }
    worst.expectAtMost(2e-7, 'corner error / box size');
  });
});

describe('obb.transform and obb.fromAABB', () => {
  it('moves, rotates and scales the centre (an OBB at (10,0,0) turned 90° about Z is at (0,10,0)); three.js r187 leaves it at (10,0,0)', () => {
    const rz = new THREE.Matrix4().makeRotationZ(Math.PI / 2);
    const m = Float32Array.from(rz.elements as number[]);
    const b = new OBB([10, 0, 0], [1, 2, 3]);
    const out = obb.transform(new OBB(), b, m);
    expect(out.center[0]).toBeCloseTo(0, 5);
    expect(out.center[1]).toBeCloseTo(10, 5);
    expect(out.center[2]).toBeCloseTo(0, 5);
    expect(Array.from(out.halfExtents).map((x) => Math.round(x * 1e5) / 1e5)).toEqual([1, 2, 3]);
    const three = new ThreeOBB(new THREE.Vector3(10, 0, 0), new THREE.Vector3(1, 2, 3), new THREE.Matrix3());
    three.applyMatrix4(rz);
    expect(three.center.x).toBe(10);
    expect(three.center.y).toBe(0);
    // fromAABB of the same box
    const f = obb.fromAABB(new OBB(), { min: [9, -2, -3], max: [11, 2, 3] }, m);
    expect(f.center[0]).toBeCloseTo(0, 5);
    expect(f.center[1]).toBeCloseTo(10, 5);
    // scale moves the centre too
    const s = obb.transform(new OBB(), b, Float32Array.of(2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1));
    expect(Array.from(s.center)).toEqual([21, 1, 1]);
    expect(Array.from(s.halfExtents)).toEqual([2, 6, 12]);
  });

  function checkMapped(rng: Rng, b: Box, m: Float64Array, out: Box, worst: Worst, exact: boolean): void {
    expectNoNaN(out.center, 'center');
    expectNoNaN(out.halfExtents, 'halfExtents');
    expectNoNaN(out.rotation, 'rotation');
    expect(Math.abs(det3(out.rotation) - 1)).toBeLessThan(1e-6);
    expect(orthonormalityError(out.rotation)).toBeLessThan(1e-6);
    const scale = boxScale(out);
    const inv = inverse3(out.rotation);
    for (const p of samplePoints(rng, b, 30)) worst.add(Math.max(0, boxExcess(out, mapPoint(m, p), inv)) / scale);
    if (exact) {
      // a similarity (or axis-aligned scale) image is exactly a box: the mapped corners are its corners
      const e = out.halfExtents;
      const vol = 8 * e[0] * e[1] * e[2];
      const want = 8 * b.halfExtents[0] * b.halfExtents[1] * b.halfExtents[2] * Math.abs(det4x3(m));
      expect(Math.abs(vol - want) / want).toBeLessThan(1e-5);
    }
  }

  it('keeps det(rotation) = +1 under mirrors and bounds the mapped box for rotations, scales, mirrors and shears', () => {
    const rng = new Rng(151);
    const worst = { similar: new Worst(), mirror: new Worst(), shear: new Worst(), aabbShear: new Worst() };
    const out = new OBB();
    for (let i = 0; i < 1000; i++) {
      const b = randomBox(rng);
      let m = randomAffine(rng, { uniform: true });
      checkMapped(rng, b, m, obb.transform(out, b, m), worst.similar, true);
      m = randomAffine(rng, { uniform: true, mirror: true });
      checkMapped(rng, b, m, obb.transform(out, b, m), worst.mirror, true);
      m = randomAffine(rng, { shear: true, mirror: i % 2 === 0 });
      checkMapped(rng, b, m, obb.transform(out, b, m), worst.shear, false);
      const c = b.center, e = b.halfExtents;
      const aabbAsBox: Box = { center: c, halfExtents: e, rotation: Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1) };
      const box = { min: [c[0] - e[0], c[1] - e[1], c[2] - e[2]], max: [c[0] + e[0], c[1] + e[1], c[2] + e[2]] };
      checkMapped(rng, aabbAsBox, m, obb.fromAABB(out, box, m), worst.aabbShear, false);
    }
    worst.similar.expectAtMost(3e-7, 'transform (rotation · uniform scale): sample outside / size');
    worst.mirror.expectAtMost(3e-7, 'transform (mirror): sample outside / size');
    worst.shear.expectAtMost(3e-7, 'transform (shear): sample outside / size');
    worst.aabbShear.expectAtMost(3e-7, 'fromAABB (shear): sample outside / size');
    for (const [k, w] of Object.entries(worst)) {
      report({ module: 'obb', fn: k === 'aabbShear' ? 'fromAABB' : 'transform',
        inputs: `1000 boxes, ${k === 'similar' ? 'rotation·uniform scale' : k === 'mirror' ? 'with a mirror' : 'shear (half with a mirror)'}`,
        metric: 'largest excess of a mapped sample point outside the result / box size', worst: w.value, samples: w.count, bound: 3e-7 });
    }
  });

  it('never gives NaN for singular matrices or flat boxes, and keeps the empty box empty', () => {
    const rng = new Rng(152);
    const out = new OBB();
    let outside = 0;
    for (let i = 0; i < 1000; i++) {
      const b = randomBox(rng);
      if (i % 3 === 0) b.halfExtents[rng.int(3)] = 0;
      const m = randomAffine(rng, {});
      // collapse one or two directions
      const k = rng.int(3);
      for (let r = 0; r < 3; r++) m[4 * k + r] = 0;
      if (i % 2 === 0) for (let r = 0; r < 3; r++) m[4 * ((k + 1) % 3) + r] = i % 4 === 0 ? 0 : m[4 * ((k + 2) % 3) + r];
      obb.transform(out, b, m);
      expectNoNaN(out.data, 'transform of a singular map');
      expect(Math.abs(det3(out.rotation) - 1)).toBeLessThan(1e-6);
      const inv = inverse3(out.rotation);
      for (const p of samplePoints(rng, b, 10)) if (!(boxExcess(out, mapPoint(m, p), inv) <= 1e-6 * boxScale(out))) outside++;
    }
    expect(outside).toBe(0);
    obb.transform(out, b0(), new Float32Array(16));
    expectNoNaN(out.data, 'transform by the zero matrix');
    expect(obb.isEmpty(obb.transform(out, obb.makeEmpty(new OBB()), Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)))).toBe(true);
    expect(obb.isEmpty(obb.fromAABB(out, { min: [1, 0, 0], max: [0, 1, 1] }))).toBe(true);
    const plain = obb.fromAABB(out, { min: [1, 2, 3], max: [3, 6, 9] });
    expect(Array.from(plain.data)).toEqual([2, 4, 6, 1, 2, 3, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('transform may alias its input', () => {
    const rng = new Rng(153);
    for (let i = 0; i < 200; i++) {
      const b = randomBox(rng);
      const m = randomAffine(rng, { shear: true });
      const a = new OBB(b.center, b.halfExtents, b.rotation);
      const want = obb.transform(new OBB(), a, m);
      obb.transform(a, a, m);
      expect(Array.from(a.data)).toEqual(Array.from(want.data));
    }
  });
});

describe('obb.fromPoints (PCA)', () => {
  it('contains every point (exactly, by containsPoint) with a proper orthonormal rotation', () => {
    const rng = new Rng(161);
    const worst = new Worst();
    let tightWorst = 0, outside = 0;
    for (let i = 0; i < 300; i++) {
      // points inside a random anisotropic box, plus clusters and huge offsets sometimes
      const src = randomBox(rng);
      src.halfExtents.set([rng.range(2, 4), rng.range(0.6, 1.2), rng.range(0.05, 0.3)]);
      if (i % 10 === 0) for (let r = 0; r < 3; r++) src.center[r] += 1e4;
      const n = 50 + rng.int(400);
      const pts = new Float32Array(3 * n);
      for (let k = 0; k < n; k++) pts.set(f32(fromBoxFrame(src,
        [rng.range(-1, 1) * src.halfExtents[0], rng.range(-1, 1) * src.halfExtents[1], rng.range(-1, 1) * src.halfExtents[2]])), 3 * k);
      const out = obb.fromPoints(new OBB(), pts);
      expectNoNaN(out.data, 'fromPoints');
      expect(Math.abs(det3(out.rotation) - 1)).toBeLessThan(1e-6);
      expect(orthonormalityError(out.rotation)).toBeLessThan(1e-6);
      const inv = inverse3(out.rotation);
      for (let k = 0; k < n; k++) {
        const p = pts.subarray(3 * k, 3 * k + 3);
        if (!obb.containsPoint(out, p)) outside++;
        worst.add(Math.max(0, boxExcess(out, p, inv)) / (out.halfExtents[0] + out.halfExtents[1] + out.halfExtents[2]));
      }
      // PCA finds the axes of a clearly anisotropic uniform sample: the volume is close to the source's
      const vol = out.halfExtents[0] * out.halfExtents[1] * out.halfExtents[2];
      const srcVol = src.halfExtents[0] * src.halfExtents[1] * src.halfExtents[2];
      tightWorst = Math.max(tightWorst, vol / srcVol);
    }
    expect(outside).toBe(0);
    worst.expectAtMost(1e-6, 'fromPoints: oracle excess of an input point / size');
    expect(tightWorst).toBeLessThan(1.6);
    report({ module: 'obb', fn: 'fromPoints', inputs: '300 point clouds (50–450 points in anisotropic boxes, some at 1e4)',
      metric: 'points outside the box (by containsPoint); box-frame oracle excess / size', worst: worst.value, samples: worst.count, bound: 1e-6,
      note: `every point inside by containsPoint; worst volume / source volume ${tightWorst.toFixed(3)}` });
  });

  it('handles no points, one point, collinear and coplanar points, and an isotropic cloud', () => {
    const rng = new Rng(162);
    expect(obb.isEmpty(obb.fromPoints(new OBB(), new Float32Array(0)))).toBe(true);
    const one = obb.fromPoints(new OBB(), [1, 2, 3]);
    expect(Array.from(one.center)).toEqual([1, 2, 3]);
    expect(Array.from(one.halfExtents)).toEqual([0, 0, 0]);
    expect(det3(one.rotation)).toBeCloseTo(1, 6);
    const cases: number[][] = [];
    const line: number[] = [];
    for (let k = 0; k < 50; k++) { const t = rng.range(-3, 3); line.push(1 + t, 2 - 2 * t, 3 + 0.5 * t); }
    cases.push(line);
    const plane: number[] = [];
    for (let k = 0; k < 50; k++) { const u = rng.range(-3, 3), v = rng.range(-1, 1); plane.push(u + v, u - v, 2 * v); }
    cases.push(plane);
    const cube: number[] = [];
    for (let k = 0; k < 8; k++) cube.push(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    cases.push(cube);
    cases.push([5, 5, 5, 5, 5, 5, 5, 5, 5, 1]); // equal points and a trailing partial point
    for (const pts of cases) {
      const out = obb.fromPoints(new OBB(), pts);
      expectNoNaN(out.data, 'fromPoints degenerate');
      expect(Math.abs(det3(out.rotation) - 1)).toBeLessThan(1e-6);
      for (let k = 0; k + 2 < pts.length; k += 3) expect(obb.containsPoint(out, pts.slice(k, k + 3))).toBe(true);
    }
    // the axis-aligned cube's corners: the box is the cube
    const c = obb.fromPoints(new OBB(), cube);
    expect(c.halfExtents[0] * c.halfExtents[1] * c.halfExtents[2]).toBeCloseTo(1, 5);
  });
});

describe('OBB class', () => {
  it('defaults to centre 0, half extents 0, identity rotation, and copies its arguments into one Float32Array(15)', () => {
    const d = new OBB();
    expect(Array.from(d.data)).toEqual([0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const c = [1, 2, 3], h = [4, 5, 6], r = Array.from(f32(rotationAxisAngle([0, 1, 0], 0.3)));
    const b = new OBB(c, h, r);
    c[0] = 99;
    expect(b.center[0]).toBe(1);
    expect(b.data.length).toBe(15);
    expect(b.data.buffer).toBe(b.center.buffer);
    expect(b.halfExtents.buffer).toBe(b.data.buffer);
    expect(b.rotation.buffer).toBe(b.data.buffer);
    b.rotation[8] = 7;
    expect(b.data[14]).toBe(7);
    b.halfExtents[1] = 9;
    expect(b.data[4]).toBe(9);
  });

  it('validates lengths (RangeError) and entries (TypeError), naming the argument', () => {
    expect(() => new OBB([1, 2])).toThrow(RangeError);
    expect(() => new OBB([1, 2, 3], [1, 2, 3, 4])).toThrow(/halfExtents must have 3 elements, got 4/);
    expect(() => new OBB([1, 2, 3], [1, 2, 3], [1, 0, 0, 0, 1, 0, 0, 0])).toThrow(/rotation must have 9 elements/);
    expect(() => new OBB([1, NaN, 3])).toThrow(TypeError);
    expect(() => new OBB(['a', 2, 3] as unknown as number[])).toThrow(/center\[0\]/);
    expect(() => new OBB(null as unknown as number[])).toThrow(TypeError);
  });

  it('forwards its methods to the free functions', () => {
    const rng = new Rng(171);
    for (let i = 0; i < 200; i++) {
      const p = randomPair(rng, i);
      const a = new OBB(p.a.center, p.a.halfExtents, p.a.rotation), b = new OBB(p.b.center, p.b.halfExtents, p.b.rotation);
      expect(a.intersects(b)).toBe(obb.intersects(p.a, p.b));
      const q = rng.vec3(-3, 3);
      expect(a.containsPoint(q)).toBe(obb.containsPoint(p.a, q));
      expect(Array.from(a.closestPoint(q))).toEqual(Array.from(obb.closestPoint(new Float32Array(3), p.a, q)));
      const ray = { origin: q, direction: rng.unitVec3(), tMax: Infinity };
      expect(a.intersectRay(ray)).toBe(obb.intersectRay(p.a, ray));
      expect(Array.from(a.corners())).toEqual(Array.from(obb.corners(new Float32Array(24), p.a)));
      const box = { min: [-1, -1, -1], max: [1, 1, 1] };
      expect(a.intersectsAABB(box)).toBe(obb.intersectsAABB(p.a, box));
    }
    const m = Float32Array.of(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1);
    const a = new OBB([1, 0, 0], [1, 2, 3]);
    expect(a.transform(m)).toBe(a);
    expect(Array.from(a.center)).toEqual([1, 3, 3]);
    const c = a.clone();
    expect(c).not.toBe(a);
    expect(Array.from(c.data)).toEqual(Array.from(a.data));
    expect(OBB.fromAABB({ min: [0, 0, 0], max: [2, 2, 2] }).center[0]).toBe(1);
    expect(OBB.fromPoints([0, 0, 0, 1, 1, 1]).containsPoint([0.5, 0.5, 0.5])).toBe(true);
    expect(new OBB().makeEmpty().isEmpty()).toBe(true);
    expect(obb.create()).toBeInstanceOf(OBB);
    const s = obb.set(new OBB(), [1, 2, 3], [4, 5, 6], [0, 1, 0, -1, 0, 0, 0, 0, 1]);
    expect(Array.from(obb.copy(new OBB(), s).data)).toEqual(Array.from(s.data));
  });
});


describe('the empty OBB', () => {
  const e = () => obb.create();
  const a = new OBB([0, 0, 0], [1, 1, 1]);

  it('two empty boxes do not intersect (−∞ half extents meet 0 entries of R as NaN)', () => {
    expect(obb.intersects(e(), e())).toBe(false);
  });

  it('an empty box does not intersect a box at its centre, nor an AABB', () => {
    expect(obb.intersects(e(), a)).toBe(false);
    expect(obb.intersects(a, e())).toBe(false);
    expect(obb.intersectsAABB(e(), { min: [-1, -1, -1], max: [1, 1, 1] })).toBe(false);
  });

  it('its corners are all its centre, never NaN', () => {
    const c = obb.corners(new Float32Array(24), obb.set(new OBB(), [1, 2, 3], [-Infinity, -Infinity, -Infinity], [1, 0, 0, 0, 1, 0, 0, 0, 1]));
    expectNoNaN(c, 'corners of the empty box');
    for (let i = 0; i < 24; i += 3) expect(Array.from(c.subarray(i, i + 3))).toEqual([1, 2, 3]);
  });

  it('closestPoint gives its centre, containsPoint and intersectRay miss', () => {
    expect(Array.from(obb.closestPoint(new Float32Array(3), e(), [5, 6, 7]))).toEqual([0, 0, 0]);
    expect(obb.containsPoint(e(), [0, 0, 0])).toBe(false);
    expect(obb.intersectRay(e(), { origin: [0, 0, 5], direction: [0, 0, -1], tMax: Infinity })).toBe(Infinity);
    expect(obb.intersectRay(e(), { origin: [0, 0, 0], direction: [0, 0, 0], tMax: Infinity })).toBe(Infinity);
  });
});
