/**
 * Animated bounds: raymath's AnimatedTransform.motionBounds, the union of the two key boxes (the
 * naive bound) and plain sampling at 8 times, against the swept box of the oracle
 * (oracle/animate.ts, 1024 sample times of the decomposed keys). Error: the rate of bounds
 * that fail to contain the swept box (by more than 1e-5 of its size).
 */
import { do_not_optimize } from 'mitata';
import { AnimatedTransform } from '../src/motion/animate.js';
import * as ra from '../src/geometry/aabb.js';
import { Rng } from '../oracle/rng.js';
import { composeTRS, decompose64, sweptBox64, corners, qmul, axisAngle, type TRS, type V3 } from '../oracle/animate.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const ANIM = 'animated bounds';
const SAMPLES = 8;

interface Box { min: Float32Array; max: Float32Array }
interface Motion { start: Float32Array; end: Float32Array; box: Box }

const m16 = new Float32Array(16);
const kb: Box = { min: new Float32Array(3), max: new Float32Array(3) };

/** The union of the box transformed at the two key times. */
export function unionOfKeys(out: Box, box: Box, start: Float32Array, end: Float32Array): Box {
  ra.transform(out, box, start);
  ra.transform(kb, box, end);
  return ra.union(out, out, kb);
}

/** The union of the box transformed at `n` evenly spaced times (keys included), no padding. */
export function sampled(out: Box, box: Box, at: AnimatedTransform, n: number): Box {
  ra.makeEmpty(out);
  for (let i = 0; i < n; i++) {
    at.interpolate(m16, i / (n - 1));
    ra.transform(kb, box, m16);
    ra.union(out, out, kb);
  }
  return out;
}

function motion(rng: Rng, minAngle: number, maxAngle: number, rotate = true): Motion {
  const q0 = rng.quat();
  const angle = rotate ? rng.range(minAngle, maxAngle) : 0;
  const q1 = qmul(q0, axisAngle(rng.unitVec3(), angle));
  const s0: V3 = [rng.range(0.5, 2), rng.range(0.5, 2), rng.range(0.5, 2)], s1: V3 = [rng.range(0.5, 2), rng.range(0.5, 2), rng.range(0.5, 2)];
  const t0: V3 = [rng.range(-5, 5), rng.range(-5, 5), rng.range(-5, 5)], t1: V3 = [rng.range(-5, 5), rng.range(-5, 5), rng.range(-5, 5)];
  const c = rng.vec3(-3, 3), h = [rng.range(0.1, 2), rng.range(0.1, 2), rng.range(0.1, 2)];
  return {
    start: Float32Array.from(composeTRS(t0, Array.from(q0), s0)),
    end: Float32Array.from(composeTRS(t1, q1, s1)),
    box: { min: Float32Array.of(c[0] - h[0], c[1] - h[1], c[2] - h[2]), max: Float32Array.of(c[0] + h[0], c[1] + h[1], c[2] + h[2]) },
  };
}

type Bound = (m: Motion, at: AnimatedTransform) => Box;
const ob: Box = { min: new Float32Array(3), max: new Float32Array(3) };
const methods: [string, string, string, Bound][] = [
  ['raymath motionBounds', 'raymath', 'motionBounds', (m, at) => at.motionBounds(ob, m.box)],
  ['union of key boxes', 'bench', 'union of key boxes', (m) => unionOfKeys(ob, m.box, m.start, m.end)],
  [`plain sampling (${SAMPLES} times)`, 'bench', `sampling ${SAMPLES}`, (m, at) => sampled(ob, m.box, at, SAMPLES)],
];

/** The oracle's swept box of a motion: the union over 1025 times of the decomposed keys. */
export function sweptTruth(m: Motion): { min: number[]; max: number[] } {
  const k0: TRS = decompose64(m.start), k1: TRS = decompose64(m.end);
  return sweptBox64(k0, k1, corners(m.box), 1024);
}

/** How far the swept box `truth` pokes out of `got`, relative to its largest extent (≤ 0: contained). */
export function shortfall(got: Box, truth: { min: number[]; max: number[] }): number {
  let size = 0, worst = -Infinity;
  for (let i = 0; i < 3; i++) size = Math.max(size, truth.max[i] - truth.min[i]);
  for (let i = 0; i < 3; i++) {
    if (Number.isNaN(got.min[i]) || Number.isNaN(got.max[i])) return NaN;
    worst = Math.max(worst, (got.min[i] - truth.min[i]) / size, (truth.max[i] - got.max[i]) / size);
  }
  return worst;
}

const TOLERANCE = 1e-5;

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 10);
  const rows: Accuracy[] = [];
  const n = Math.max(100, Math.floor(opts.n / 20)); // the 1024-sample oracle is slow
  const sets: [string, Motion[]][] = [
    ['random motion (rotation up to 180°)', Array.from({ length: n }, () => motion(rng, 0, Math.PI))],
    ['small rotation (< 10°)', Array.from({ length: n }, () => motion(rng, 0, Math.PI / 18))],
    ['large rotation (150°…180°)', Array.from({ length: n }, () => motion(rng, (5 * Math.PI) / 6, Math.PI))],
    ['translation and scale only', Array.from({ length: n }, () => motion(rng, 0, 0, false))],
  ];
  for (const [regime, motions] of sets) {
    const truths = motions.map(sweptTruth);
    for (const [method, lib, , f] of methods) {
      const fails = new Rate(), out = new Errors();
      for (let k = 0; k < motions.length; k++) {
        const m = motions[k];
        const at = new AnimatedTransform(m.start, 0, m.end, 1);
        const s = shortfall(f(m, at), truths[k]);
        fails.add(s <= TOLERANCE);
        out.add(s > 0 ? s : 0);
      }
      rows.push(fails.summary(ANIM, method, lib, regime, 'containment failure rate', `worst shortfall ${out.max.toExponential(2)} of the swept extent`));
    }
  }
  return rows;
}

function speed(): SpeedCase[] {
  const rng = new Rng(91);
  const ms: Motion[] = [], ats: AnimatedTransform[] = [];
  for (let i = 0; i < POOL; i++) {
    const m = motion(rng, 0, Math.PI);
    ms.push(m);
    ats.push(new AnimatedTransform(m.start, 0, m.end, 1));
  }
  const out: Box = { min: new Float32Array(3), max: new Float32Array(3) };
  return [
    { op: 'animate.motionBounds', method: 'motionBounds', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) ats[i].motionBounds(out, ms[i].box); do_not_optimize(out); } },
    { op: 'animate.motionBounds', method: 'union of key boxes', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { const m = ms[i]; unionOfKeys(out, m.box, m.start, m.end); } do_not_optimize(out); } },
    { op: 'animate.motionBounds', method: `sampling ${SAMPLES}`, lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) sampled(out, ms[i].box, ats[i], SAMPLES); do_not_optimize(out); } },
  ];
}

export const animateFamily: Family = {
  name: 'animate',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: ANIM, method, time: { op: 'animate.motionBounds', lib: lib as any, method: m } })),
};
