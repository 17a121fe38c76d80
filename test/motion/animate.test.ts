import { describe, expect, it } from 'vitest';
import { inspect } from 'node:util';
import { mat4 as glMat4, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { AnimatedTransform } from '../../src/motion/animate.js';
import { AABB, transform as transformBox } from '../../src/geometry/aabb.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { ulpF32 } from '../../oracle/ulp.js';
import { report } from '../../oracle/report.js';
import {
  axisAngle, boxOfMoved, composeTRS, corners, decompose64, det3x3, matrixAt, obbCorners, qmul, quatToMat3, rotationAngle64,
  sweptBox64, unionOfKeyBoxes, type Box, type Q4, type TRS, type V3,
} from '../../oracle/animate.js';

interface Case {
  k0: Float32Array;
  k1: Float32Array;
  t0: number;
  t1: number;
  angle: number;
  mirror: string;
}

/** A random animation: rotation up to 180° (some 0, some tiny, some ≈180°), translation, non-uniform scale, some mirrors. */
function randomCase(rng: Rng, i: number): Case {
  const q0 = rng.quat();
  const r = rng.next();
  const angle = i % 50 === 0 ? 0 : i % 50 === 1 ? 1e-5 : i % 50 === 2 ? Math.PI * (1 - 1e-6) : r < 0.7 ?
    Math.PI * rng.next() : Math.PI * (0.8 + 0.2 * rng.next());
  const q1 = qmul(q0, axisAngle(rng.unitVec3(), angle));
  const s0: V3 = [rng.range(0.3, 3), rng.range(0.3, 3), rng.range(0.3, 3)];
  const s1: V3 = rng.next() < 0.2 ? [...s0] : [rng.range(0.3, 3), rng.range(0.3, 3), rng.range(0.3, 3)];
  const m = rng.next();
  let mirror = 'none';
  // Mirrors on different axes in the two keys add a 180° turn between their rotations; with no
  // other rotation that is exactly 180°, where the shorter arc is undefined (a float32 rounding of
  // the keys picks the direction): those cases keep the mirror on x.
  const axis = () => (angle === 0 ? 0 : rng.int(3));
  if (m < 0.25) {
    // both keys mirrored, each on its own random axis
    s0[axis()] *= -1;
    s1[axis()] *= -1;
    mirror = 'both';
  } else if (m < 0.3) {
    s1[axis()] *= -1;
    mirror = 'end only';
  }
  const tr0 = Array.from(rng.vec3(-5, 5)) as V3;
  const tr1 = rng.next() < 0.2 ? tr0 : (Array.from(rng.vec3(-5, 5)) as V3);
  const t0 = rng.range(-2, 2);
  return {
    k0: Float32Array.from(composeTRS(tr0, q0, s0)),
    k1: Float32Array.from(composeTRS(tr1, q1, s1)),
    t0,
    t1: t0 + rng.range(0.1, 3),
    angle,
    mirror,
  };
}

function randomBox(rng: Rng): { min: Float32Array; max: Float32Array } {
  const c = rng.vec3(-3, 3);
  const h = [rng.range(0.01, 2), rng.range(0.01, 2), rng.range(0.01, 2)];
  return { min: Float32Array.from([0, 1, 2], (k) => c[k] - h[k]), max: Float32Array.from([0, 1, 2], (k) => c[k] + h[k]) };
}

/** How far (≥ 0) `inner` sticks out of `outer`, worst axis. */
function excess(inner: { min: ArrayLike<number>; max: ArrayLike<number> }, outer: { min: ArrayLike<number>; max: ArrayLike<number> }): number {
  let e = 0;
  for (let k = 0; k < 3; k++) e = Math.max(e, outer.min[k] - inner.min[k], inner.max[k] - outer.max[k]);
  return e;
}

function magnitude(b: Box): number {
  return Math.max(...b.min.map(Math.abs), ...b.max.map(Math.abs));
}

interface SweepStats {
  cases: number;
  worstRatio: number;
  meanRatio: number;
  keyUnionFailures: number;
  worstKeyUnionMiss: number;
}

/**
 * Runs `count` random animations of a box given by its corners: the bound must contain the oracle's
 * moving box at 1001 times and src's interpolate + aabb.transform at 500 times; returns tightness.
 */
function runSweeps(seed: number, count: number,
  makeBox: (rng: Rng) => { points: V3[]; bound: (a: AnimatedTransform, out: AABB) => AABB; aabb?: { min: Float32Array; max: Float32Array } }): SweepStats {
  const rng = new Rng(seed);
  const ratio = new Worst();
  let sum = 0, n = 0, keyFails = 0, keyMiss = 0;
  const m32 = new Float32Array(16), moved = new AABB(), bound = new AABB();
  for (let i = 0; i < count; i++) {
    const c = randomCase(rng, i);
    const anim = new AnimatedTransform(c.k0, c.t0, c.k1, c.t1);
    const box = makeBox(rng);
    box.bound(anim, bound);
    expectNoNaN(bound.data, 'motionBounds');
    const k0 = decompose64(c.k0), k1 = decompose64(c.k1);
    const dense = 1000;
    const swept = sweptBox64(k0, k1, box.points, dense);
    // oracle motion, 1001 times
    for (let j = 0; j <= dense; j++) {
      const b = boxOfMoved(box.points, matrixAt(k0, k1, j / dense));
      const e = excess(b, bound);
      if (e > 0) expect.fail(`case ${i} (${c.mirror}, ${c.angle} rad): oracle box at u=${j / dense} sticks out by ${e}`);
    }
    // src motion (float32 interpolate, then the box transformed), 401 even + 99 random times
    if (box.aabb) {
      for (let j = 0; j < 500; j++) {
        const time = j <= 400 ? c.t0 + ((c.t1 - c.t0) * j) / 400 : rng.range(c.t0, c.t1);
        anim.interpolate(m32, time);
        transformBox(moved, box.aabb, m32);
        const e = excess(moved, bound);
        if (e > 0) expect.fail(`case ${i} (${c.mirror}): src box at t=${time} sticks out by ${e}`);
      }
    }
    for (let k = 0; k < 3; k++) {
      const r = (bound.max[k] - bound.min[k]) / (swept.max[k] - swept.min[k]);
      ratio.add(r, { case: i, axis: k, angle: c.angle, mirror: c.mirror });
      sum += r;
      n++;
    }
    const keys = unionOfKeyBoxes(k0, k1, box.points);
    const miss = excess(swept, keys);
    if (miss > 1e-9 * magnitude(swept)) keyFails++;
    keyMiss = Math.max(keyMiss, miss / (magnitude(swept) || 1));
  }
  ratio.expectAtMost(1.25, 'bound extent / swept extent');
  return { cases: count, worstRatio: ratio.value, meanRatio: sum / n, keyUnionFailures: keyFails, worstKeyUnionMiss: keyMiss };
}

describe('AnimatedTransform.interpolate', () => {
  it('reproduces both keys at the key times to a few float32 ulps, mirrored keys included', () => {
    const rng = new Rng(1);
    const worst = new Worst();
    let mirrored = 0;
    const out = new Float32Array(16);
    for (let i = 0; i < 1000; i++) {
      const c = randomCase(rng, i);
      const anim = new AnimatedTransform(c.k0, c.t0, c.k1, c.t1);
      for (const [key, time] of [[c.k0, c.t0], [c.k1, c.t1]] as const) {
        if (det3x3(key) < 0) mirrored++;
        anim.interpolate(out, time);
        expectNoNaN(out, 'interpolate');
        for (let col = 0; col < 4; col++) {
          const scale = Math.hypot(key[4 * col], key[4 * col + 1], key[4 * col + 2]);
          for (let r = 0; r < 4; r++) worst.add(Math.abs(out[4 * col + r] - key[4 * col + r]) / ulpF32(col === 3 ? Math.max(Math.abs(key[4 * col + r]),
            1e-30) : scale), { i, col, r });
        }
      }
    }
    expect(mirrored).toBeGreaterThan(250);
    worst.expectAtMost(4, 'key round trip (float32 ulps of the column length)');
    report({ module: 'animate', fn: 'interpolate', inputs: '1000 random TRS key pairs at the key times (30% mirrored)',
      metric: 'float32 ulps of the column length', worst: worst.value, samples: worst.count, bound: 4 });
  });

  it('matches the float64 oracle (lerp T, shortest-path slerp R, lerp S) at random times', () => {
    const rng = new Rng(2);
    const worst = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < 1000; i++) {
      const c = randomCase(rng, i);
      const anim = new AnimatedTransform(c.k0, c.t0, c.k1, c.t1);
      const k0 = decompose64(c.k0), k1 = decompose64(c.k1);
      for (let j = 0; j < 10; j++) {
        const u = rng.next();
        anim.interpolate(out, c.t0 + u * (c.t1 - c.t0));
        const want = matrixAt(k0, k1, (c.t0 + u * (c.t1 - c.t0) - c.t0) / (c.t1 - c.t0));
        const mag = Math.max(...want.map(Math.abs));
        for (let e = 0; e < 16; e++) worst.add(Math.abs(out[e] - want[e]) / mag, { i, u, e });
      }
    }
    worst.expectAtMost(1e-6, 'relative error vs oracle');
    report({ module: 'animate', fn: 'interpolate', inputs: '1000 random key pairs x 10 random times', metric: 'max |error| / max |entry|', worst: worst.value,
      samples: worst.count, bound: 1e-6 });
  });

  it('two mirrored keys interpolate as a proper motion: det < 0 throughout, rotation at constant speed', () => {
    const rng = new Rng(3);
    const out = new Float32Array(16);
    for (let i = 0; i < 100; i++) {
      const q0 = rng.quat();
      const angle = rng.range(0.1, 3.1);
      const q1 = qmul(q0, axisAngle(rng.unitVec3(), angle));
      // mirrored on y in one key and on z in the other: both are the same kind of motion
      const k0 = Float32Array.from(composeTRS([1, 2, 3], q0, [1.5, -2, 0.5]));
      const k1 = Float32Array.from(composeTRS([-1, 0, 2], q1, [0.7, 1.2, -2.5]));
      const anim = new AnimatedTransform(k0, 0, k1, 1);
      // the y and z mirrors become x mirrors after a 180° turn each: the rotation angle between the
      // keys is the oracle's, not `angle`
      const d0 = decompose64(k0), d1 = decompose64(k1);
      const total = rotationAngle64(d0.q, d1.q);
      expect(Math.abs(anim.rotationAngle - total)).toBeLessThan(1e-6);
      const r0 = d0.q;
      for (let j = 0; j <= 20; j++) {
        anim.interpolate(out, j / 20);
        const d = det3x3(out);
        expect(d).toBeLessThan(0);
        // |det| stays between the smaller and larger key dets' linear path: never near 0
        expect(-d).toBeGreaterThan(0.5 * Math.min(1.5 * 2 * 0.5, 0.7 * 1.2 * 2.5) * 0.5);
        // rotation part: undo the mirror on x, then the angle from the start rotation is u·angle
        const sx = Math.hypot(out[0], out[1], out[2]), sy = Math.hypot(out[4], out[5], out[6]), sz = Math.hypot(out[8], out[9], out[10]);
        const rot = [-out[0] / sx, -out[1] / sx, -out[2] / sx, out[4] / sy, out[5] / sy, out[6] / sy, out[8] / sz, out[9] / sz, out[10] / sz];
        const q = decompose64([...rot.slice(0, 3), 0, ...rot.slice(3, 6), 0, ...rot.slice(6, 9), 0, 0, 0, 0, 1]).q;
        expect(Math.abs(rotationAngle64(r0, q) - (j / 20) * total)).toBeLessThan(2e-6);
      }
    }
  });

  it('a mirrored key decomposes with the mirror on x whatever axis it was made on', () => {
    const k = Float32Array.from(composeTRS([0, 0, 0], [0, 0, 0, 1], [2, 3, -4]));
    const anim = new AnimatedTransform(k, 0, k, 1);
    expect(Array.from(anim.startScale).map((v) => Math.fround(v))).toEqual([-2, 3, 4]);
    expect(anim.isAnimated).toBe(false);
    const out = anim.interpolate(new Float32Array(16), 0.5);
    expect(Array.from(out, (v) => v + 0)).toEqual(Array.from(k, (v) => v + 0));
  });

  it("round-trips mirrored keys that gl-matrix's getRotation/getScaling cannot", () => {
    const rng = new Rng(4);
    const ours = new Worst(), theirs = new Worst();
    const out = new Float32Array(16);
    for (let i = 0; i < 200; i++) {
      const s: V3 = [rng.range(0.3, 3), rng.range(0.3, 3), rng.range(0.3, 3)];
      s[rng.int(3)] *= -1;
      const key = Float32Array.from(composeTRS(Array.from(rng.vec3(-5, 5)) as V3, rng.quat() as unknown as Q4, s));
      new AnimatedTransform(key, 0, key, 1).interpolate(out, 0);
      const q = glQuat.create(), t = glVec3.create(), sc = glVec3.create();
      glMat4.getRotation(q, key);
      glMat4.getTranslation(t, key);
      glMat4.getScaling(sc, key);
      const gl = glMat4.fromRotationTranslationScale(glMat4.create(), q, t, sc);
      const mag = Math.max(...Array.from(key, Math.abs));
      for (let e = 0; e < 16; e++) {
        ours.add(Math.abs(out[e] - key[e]) / mag);
        theirs.add(Math.abs(gl[e] - key[e]) / mag);
      }
    }
    ours.expectAtMost(1e-6, 'mirrored key round trip');
    expect(theirs.value).toBeGreaterThan(0.1);
    report({ module: 'animate', fn: 'interpolate', inputs: '200 mirrored keys (mirror on a random axis), at the key time', metric: 'max |error| / max |entry|',
      worst: ours.value, samples: ours.count, bound: 1e-6,
      peer: { name: 'gl-matrix getRotation/getScaling + fromRotationTranslationScale', worst: theirs.value } });
  });

  it('clamps time to [startTime, endTime]; equal times and NaN give the start key', () => {
    const k0 = Float32Array.from(composeTRS([1, 2, 3], [0, 0, 0, 1], [1, 1, 1]));
    const k1 = Float32Array.from(composeTRS([4, 5, 6], axisAngle([0, 0, 1], 1), [2, 2, 2]));
    const anim = new AnimatedTransform(k0, 1, k1, 3);
    const a = anim.interpolate(new Float32Array(16), -100), b = anim.interpolate(new Float32Array(16), 1);
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(Array.from(anim.interpolate(new Float32Array(16), 1e9))).toEqual(Array.from(anim.interpolate(new Float32Array(16), 3)));
    expect(Array.from(anim.interpolate(new Float32Array(16), NaN))).toEqual(Array.from(b));
    const mid = anim.interpolate(new Float32Array(16), 2);
    expect(Array.from(mid.subarray(12, 15))).toEqual([2.5, 3.5, 4.5]);
    const fixed = new AnimatedTransform(k0, 2, k1, 2);
    expect(fixed.isAnimated).toBe(false);
    expect(Array.from(fixed.interpolate(new Float32Array(16), 5))).toEqual(Array.from(k0));
    const fb = fixed.motionBounds(new AABB(), { min: [0, 0, 0], max: [1, 1, 1] });
    for (let k = 0; k < 3; k++) {
      expect(fb.min[k]).toBeLessThanOrEqual(1 + k);
      expect(fb.min[k]).toBeGreaterThan(1 + k - 1e-5);
      expect(fb.max[k]).toBeGreaterThanOrEqual(2 + k);
      expect(fb.max[k]).toBeLessThan(2 + k + 1e-5);
    }
  });

  it('validates its arguments', () => {
    const I = composeTRS([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]);
    expect(() => new AnimatedTransform(I.slice(0, 15), 0, I, 1)).toThrow(RangeError);
    expect(() => new AnimatedTransform(I, 0, [...I.slice(0, 15), NaN], 1)).toThrow(TypeError);
    expect(() => new AnimatedTransform(I, 0, [...I.slice(0, 3), 0.5, ...I.slice(4)], 1)).toThrow(/affine/);
    expect(() => new AnimatedTransform(I, 1, I, 0)).toThrow(RangeError);
    expect(() => new AnimatedTransform(I, NaN, I, 0)).toThrow(TypeError);
  });

  it('undefined or a non-array key is a TypeError naming it', () => {
    const I = composeTRS([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]);
    expect(() => new AnimatedTransform(undefined as unknown as number[], 0, I, 1)).toThrow(/AnimatedTransform: start/);
    expect(() => new AnimatedTransform(I, 0, 42 as unknown as number[], 1)).toThrow(/AnimatedTransform: end/);
  });

  it('an iterable key (a generator) is read once and used as validated', () => {
    const K = composeTRS([1, 2, 3], [0, 0, 0, 1], [2, 2, 2]);
    const viaIterable = new AnimatedTransform((function* () { yield* K; })(), 0, K, 1);
    const viaArray = new AnimatedTransform(K, 0, K, 1);
    expect(Array.from(viaIterable.startTranslation)).toEqual(Array.from(viaArray.startTranslation));
    expect(Array.from(viaIterable.startScale)).toEqual([2, 2, 2]);
  });
});

describe('AnimatedTransform.motionBounds', () => {
  it('a box entirely above the float32 range stays above it: min the largest float32, max +Infinity', () => {
    // keys within float32 (the one rule of the constructors), a box that they move beyond it
    const K = composeTRS([3e38, -3e38, 0], [0, 0, 0, 1], [1, 1, 1]);
    const out = new AnimatedTransform(K, 0, K, 1).motionBounds(new AABB(), { min: [1e38, -2e38, 0], max: [2e38, -1e38, 1] });
    expect(out.min[0]).toBe(3.4028234663852886e38);
    expect(out.max[0]).toBe(Infinity);
    expect(out.min[1]).toBe(-Infinity);
    expect(out.max[1]).toBe(-3.4028234663852886e38);
  });

  it('contains the moving box at every sampled time on 300 random animations, within 1.25x of the swept extent; the key-box union does not', () => {
    const stats = runSweeps(10, 300, (rng) => {
      const box = randomBox(rng);
      return { points: corners(box), bound: (a, out) => a.motionBounds(out, box), aabb: box };
    });
    expect(stats.keyUnionFailures).toBeGreaterThan(30);
    report({ module: 'animate', fn: 'motionBounds', inputs: '300 random animations (rotation <= 180°, T, non-uniform S, 30% mirrored), AABB',
      metric: 'bound extent / swept extent per axis (containment: 0 misses at 1001 + 500 times)', worst: stats.worstRatio, samples: stats.cases * 3,
      bound: 1.25, peer: { name: 'union of key boxes', worst: stats.keyUnionFailures / stats.cases,
      note: `fails containment in ${stats.keyUnionFailures}/${stats.cases} animations, worst miss ${stats.worstKeyUnionMiss.toFixed(3)} of the box magnitude` },
      note: `mean ratio ${stats.meanRatio.toFixed(4)}` });
  });

  it('motionBoundsOBB contains the moving OBB on 300 random animations, within 1.25x of its swept AABB extent', () => {
    const stats = runSweeps(11, 300, (rng) => {
      const c = rng.vec3(-3, 3), h = Float32Array.of(rng.range(0.01, 2), rng.range(0.01, 2), rng.range(0.01, 2));
      const rot = Float32Array.from(quatToMat3(rng.quat()));
      // the oracle uses the float32 axes as given (their tiny non-orthogonality is the input)
      const obb = { center: c, halfExtents: h, rotation: rot };
      return { points: obbCorners(c, h, rot), bound: (a, out) => a.motionBoundsOBB(out, obb) };
    });
    expect(stats.keyUnionFailures).toBeGreaterThan(30);
    report({ module: 'animate', fn: 'motionBoundsOBB', inputs: '300 random animations of random OBBs',
      metric: 'bound extent / swept AABB extent per axis (0 misses at 1001 times)', worst: stats.worstRatio, samples: stats.cases * 3, bound: 1.25,
      note: `mean ratio ${stats.meanRatio.toFixed(4)}; key-box union fails in ${stats.keyUnionFailures}/${stats.cases}` });
  });

  it('a box rotating 90° about z bulges (√2 − 1)·h past the key boxes; the bound contains the bulge and is exact in z', () => {
    const k0 = Float32Array.from(composeTRS([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]));
    const k1 = Float32Array.from(composeTRS([0, 0, 0], axisAngle([0, 0, 1], Math.PI / 2), [1, 1, 1]));
    const anim = new AnimatedTransform(k0, 0, k1, 1);
    const box = { min: [-1, -1, -0.5], max: [1, 1, 0.5] };
    const bound = anim.motionBounds(new AABB(), box);
    const k = decompose64(k0), l = decompose64(k1);
    const swept = sweptBox64(k, l, corners(box), 4000);
    const keys = unionOfKeyBoxes(k, l, corners(box));
    expect(keys.max[0]).toBeCloseTo(1, 6);
    expect(swept.max[0]).toBeCloseTo(Math.SQRT2, 6);
    expect(bound.max[0]).toBeGreaterThanOrEqual(swept.max[0]);
    expect(bound.max[0]).toBeLessThan(1.1 * Math.SQRT2);
    // rotation about z: no pad in z beyond rounding
    expect(Math.abs(bound.max[2] - 0.5)).toBeLessThan(1e-5);
    expect(Math.abs(bound.min[2] + 0.5)).toBeLessThan(1e-5);
  });

  it('a square turning 45° (keys at 22.5° and 67.5°) pokes 0.107·h out of both key boxes; the bound contains it', () => {
    const k0 = Float32Array.from(composeTRS([0, 0, 0], axisAngle([0, 0, 1], Math.PI / 8), [1, 1, 1]));
    const k1 = Float32Array.from(composeTRS([0, 0, 0], axisAngle([0, 0, 1], (3 * Math.PI) / 8), [1, 1, 1]));
    const anim = new AnimatedTransform(k0, 0, k1, 1);
    const box = { min: [-1, -1, -1], max: [1, 1, 1] };
    const bound = anim.motionBounds(new AABB(), box);
    const k = decompose64(k0), l = decompose64(k1);
    const swept = sweptBox64(k, l, corners(box), 4000);
    const keys = unionOfKeyBoxes(k, l, corners(box));
    const bulge = swept.max[0] - keys.max[0];
    expect(bulge).toBeCloseTo(Math.SQRT2 * (1 - Math.cos(Math.PI / 8)), 6); // 0.1068 = 0.0761·r, r = √2
    for (let a = 0; a < 2; a++) {
      expect(bound.max[a]).toBeGreaterThanOrEqual(swept.max[a]);
      expect(bound.min[a]).toBeLessThanOrEqual(swept.min[a]);
      expect((bound.max[a] - bound.min[a]) / (swept.max[a] - swept.min[a])).toBeLessThan(1.1);
    }
    report({ module: 'animate', fn: 'motionBounds', inputs: 'square of half side 1 turning 45° about z (22.5° to 67.5°)',
      metric: 'bound extent / swept extent (x)', worst: (bound.max[0] - bound.min[0]) / (swept.max[0] - swept.min[0]), samples: 1,
      peer: { name: 'union of key boxes', worst: bulge, note: 'misses the bulge by 0.107 per side' } });
  });

  it('translation and scale alone (no rotation) give the key-box union, up to the rounding pad', () => {
    const rng = new Rng(12);
    for (let i = 0; i < 100; i++) {
      const q = rng.quat() as unknown as Q4;
      const k0 = Float32Array.from(composeTRS(Array.from(rng.vec3(-5, 5)) as V3, q, [rng.range(0.3, 3), -rng.range(0.3, 3), rng.range(0.3, 3)]));
      const k1 = Float32Array.from(composeTRS(Array.from(rng.vec3(-5, 5)) as V3, q, [rng.range(0.3, 3), -rng.range(0.3, 3), rng.range(0.3, 3)]));
      const anim = new AnimatedTransform(k0, 0, k1, 1);
      const box = randomBox(rng);
      const bound = anim.motionBounds(new AABB(), box);
      const keys: TRS[] = [decompose64(k0), decompose64(k1)];
      const u = unionOfKeyBoxes(keys[0], keys[1], corners(box));
      for (let k = 0; k < 3; k++) {
        expect(bound.min[k]).toBeLessThanOrEqual(u.min[k]);
        expect(bound.max[k]).toBeGreaterThanOrEqual(u.max[k]);
        expect(u.min[k] - bound.min[k]).toBeLessThan(3e-5);
        expect(bound.max[k] - u.max[k]).toBeLessThan(3e-5);
      }
    }
  });

  it('degenerate boxes: a point on a 180° turn is contained, the empty box stays empty, out may alias box', () => {
    const k0 = Float32Array.from(composeTRS([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]));
    const k1 = Float32Array.from(composeTRS([1, 0, 0], axisAngle([0, 1, 0], Math.PI), [2, 1, 1]));
    const anim = new AnimatedTransform(k0, 0, k1, 1);
    const point = { min: [1, 2, 3], max: [1, 2, 3] };
    const bound = anim.motionBounds(new AABB(), point);
    expectNoNaN(bound.data, 'point');
    const k = decompose64(k0), l = decompose64(k1);
    for (let j = 0; j <= 1000; j++) expect(excess(boxOfMoved(corners(point), matrixAt(k, l, j / 1000)), bound)).toBeLessThanOrEqual(0);
    const empty = anim.motionBounds(new AABB(), new AABB());
    expect(Array.from(empty.data)).toEqual([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
    const alias = new AABB([1, 2, 3], [1, 2, 3]);
    expect(Array.from(anim.motionBounds(alias, alias).data)).toEqual(Array.from(bound.data));
  });
});

describe('AnimatedTransform JSON and inspect', () => {
  const key0 = [1, 0, 0, 0, 0, -0, 1, 0, 0, -1, 0, 0, 0.1, -2, 3, 1];
  const key1 = [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 5, 6, -7, 1];

  it('fromJSON(JSON.parse(JSON.stringify(x))) has the same keys, times and results bit for bit (−0 kept)', () => {
    const a = new AnimatedTransform(key0, 0.25, key1, 2);
    const b = AnimatedTransform.fromJSON(JSON.parse(JSON.stringify(a)));
    expect(b.toJSON()).toEqual(a.toJSON());
    expect(JSON.stringify(a.toJSON().start)).toContain('"-0"');
    for (const f of ['startTranslation', 'startRotation', 'startScale', 'endTranslation', 'endRotation', 'endScale'] as const) {
      expect(Array.from(b[f]).map((v) => Object.is(v, -0) ? '-0' : v)).toEqual(Array.from(a[f]).map((v) => Object.is(v, -0) ? '-0' : v));
    }
    expect(b.rotationAngle).toBe(a.rotationAngle);
    for (const t of [0, 0.25, 0.7, 1.3, 2, 3]) {
      expect(Array.from(b.interpolate(new Float64Array(16), t))).toEqual(Array.from(a.interpolate(new Float64Array(16), t)));
    }
  });

  it('fromJSON refuses other shapes with a TypeError or RangeError naming the part', () => {
    const good = new AnimatedTransform(key0, 0, key1, 1).toJSON();
    expect(() => AnimatedTransform.fromJSON(null)).toThrow(TypeError);
    expect(() => AnimatedTransform.fromJSON({ ...good, start: good.start.slice(0, 15) })).toThrow(/start/);
    expect(() => AnimatedTransform.fromJSON({ ...good, endTime: 'soon' })).toThrow(/endTime/);
    expect(() => AnimatedTransform.fromJSON({ ...good, end: good.end.map(() => 'NaN') })).toThrow(TypeError);
  });

  it('util.inspect shows the times, the rotation angle and whether it moves', () => {
    const text = inspect(new AnimatedTransform(key0, 0, key0, 1));
    expect(text).toBe('AnimatedTransform { startTime: 0, endTime: 1, rotationAngle: 0, isAnimated: false }');
  });
});
