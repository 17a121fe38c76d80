/**
 * Large worlds: the screen position of a point 1 m in front of an eye that sits 1 m … 10^8 m from
 * the origin, after the whole pipeline (model → view → clip → screen, a 1920 × 1080 viewport, 60°
 * vertical field of view), drawn four ways: naive float32 model and view matrices; relative to eye
 * (`mat4.relativeToEye`, view built at the origin); world positions split high/low
 * (`vec3.splitHighLow`, the shader subtracting the split eye); and everything in float64. The
 * float32 pipelines run as a vertex shader does (each operation rounded to float32); the error is
 * in pixels against the camera's geometry in double (oracle/largeworld.ts). Speed: the cost
 * of each per matrix and per 10^4 points.
 */
import { do_not_optimize } from 'mitata';
import { mat4 as glMat4 } from 'gl-matrix';
import * as rm from '../src/core/mat4.js';
import * as rv from '../src/core/vec3.js';
import * as rb from '../src/kernels/batch.js';
import { Rng } from '../oracle/rng.js';
import { VIEWPORT, clipToPixel, exactDifference, pixel64, shaderTransform } from '../oracle/largeworld.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';
import type { Figure } from './figure.js';

export const LARGE_WORLD = 'large world';
const METRIC = 'screen position error, pixels (1920 × 1080, 60° fov; point 1 m in front of the eye; vs the camera in double)';
export const NEAR = 0.1, FAR = 1e4;
/** Points per 10^4-point speed case. */
export const SPLIT_POINTS = 10_000;

export const NAIVE = 'naive float32 model and view';
export const RTE = 'relativeToEye (view at the origin)';
export const SPLIT = 'splitHighLow positions and eye';
export const F64 = 'float64 matrices';
export const METHODS = [NAIVE, RTE, SPLIT, F64] as const;
export type Method = (typeof METHODS)[number];

/** One scene: the eye, its view direction, the object's origin (world, double) and the vertex in the object's frame. */
export interface Scene {
  eye: Float64Array;
  forward: Float64Array;
  up: Float32Array;
  origin: Float64Array;
  local: Float32Array;
}

/**
 * A scene with the eye `distance` from the origin in a random direction, looking along a random
 * direction, and a vertex 1 m in front of it (plus up to 0.3 m across the view): the object's
 * origin is up to 0.5 m from the vertex, so its model matrix carries world coordinates.
 */
export function scene(rng: Rng, distance: number): Scene {
  const u = rng.unitVec3(), f = rng.unitVec3();
  let up = rng.unitVec3();
  while (Math.abs(up[0] * f[0] + up[1] * f[1] + up[2] * f[2]) > 0.9) up = rng.unitVec3();
  const eye = Float64Array.of(u[0] * distance, u[1] * distance, u[2] * distance);
  const local = rng.vec3(-0.5, 0.5), across = rng.vec3(-0.3, 0.3);
  const origin = new Float64Array(3);
  for (let k = 0; k < 3; k++) origin[k] = eye[k] + f[k] + across[k] - local[k];
  return { eye, forward: Float64Array.from(f), up, origin, local };
}

const proj32 = /*@__PURE__*/ new Float32Array(16);
const proj64 = /*@__PURE__*/ new Float64Array(16);

/** The vertex's pixel position through one pipeline. */
export function pixelOf(method: Method, s: Scene): [number, number] {
  const aspect = VIEWPORT.width / VIEWPORT.height;
  const { eye, forward: f, up, origin, local } = s;
  if (method === F64) {
    rm.perspective(proj64, VIEWPORT.fovy, aspect, NEAR, FAR);
    const M = rm.fromTranslation(new Float64Array(16), origin);
    const V = rm.lookAt(new Float64Array(16), eye, [eye[0] + f[0], eye[1] + f[1], eye[2] + f[2]], up);
    const mvp = rm.multiply(new Float64Array(16), proj64, rm.multiply(new Float64Array(16), V, M));
    const c = [0, 1, 2, 3].map((i) => mvp[i] * local[0] + mvp[4 + i] * local[1] + mvp[8 + i] * local[2] + mvp[12 + i]);
    return clipToPixel(c);
  }
  rm.perspective(proj32, VIEWPORT.fovy, aspect, NEAR, FAR);
  let eyeSpace: [number, number, number, number];
  if (method === NAIVE) {
    // world-space float32 model and view matrices; the shader applies model, then view
    const M = rm.fromTranslation(new Float32Array(16), origin);
    const V = rm.lookAt(new Float32Array(16), eye, [eye[0] + f[0], eye[1] + f[1], eye[2] + f[2]], up);
    const w = shaderTransform(M, local[0], local[1], local[2]);
    eyeSpace = shaderTransform(V, w[0], w[1], w[2]);
  } else {
    // the view's rotation only: the camera at the origin, looking along f
    const V = rm.lookAt(new Float32Array(16), [0, 0, 0], f, up);
    if (method === RTE) {
      const M = rm.relativeToEye(new Float32Array(16), rm.fromTranslation(new Float64Array(16), origin), eye);
      const w = shaderTransform(M, local[0], local[1], local[2]);
      eyeSpace = shaderTransform(V, w[0], w[1], w[2]);
    } else {
      // world positions in double, split; the eye split; the shader: (high − eyeHigh) + (low − eyeLow)
      const world = Float64Array.of(origin[0] + local[0], origin[1] + local[1], origin[2] + local[2]);
      const ph = new Float32Array(3), pl = new Float32Array(3), eh = new Float32Array(3), el = new Float32Array(3);
      rv.splitHighLow(ph, pl, world);
      rv.splitHighLow(eh, el, eye);
      const r = [0, 1, 2].map((k) => Math.fround(Math.fround(ph[k] - eh[k]) + Math.fround(pl[k] - el[k])));
      eyeSpace = shaderTransform(V, r[0], r[1], r[2]);
    }
  }
  return clipToPixel(shaderTransform(proj32, eyeSpace[0], eyeSpace[1], eyeSpace[2]));
}

/** The vertex's pixel position from the camera's geometry in double (the world point exactly). */
export function pixelWant(s: Scene): [number, number] {
  // the world point relative to the eye: origin − eye exactly, plus the (small) vertex offset
  const rel = [0, 1, 2].map((k) => exactDifference(s.origin[k], s.eye[k]) + s.local[k]);
  return pixel64(rel, [0, 0, 0], s.forward, s.up);
}

function pixelError(method: Method, s: Scene): number {
  const got = pixelOf(method, s), want = pixelWant(s);
  return Math.hypot(got[0] - want[0], got[1] - want[1]);
}

/** Eye distances of the figure: 10^(k/10) m, k = 0 … 80. */
export function distances(): number[] {
  const out: number[] = [];
  for (let k = 0; k <= 80; k++) out.push(Math.pow(10, k / 10));
  return out;
}

/** Error against eye distance (log–log), the worst of `perDistance` scenes at each distance, one line per method. */
export function largeWorldFigure(perDistance = 16, seed = 1): Figure {
  const ds = distances();
  const series = METHODS.map((m) => ({ name: m, dashed: m === F64, points: [] as { x: number; y: number }[] }));
  for (const d of ds) {
    const rng = new Rng(seed * 1009 + Math.round(10 * Math.log10(d)));
    const scenes = Array.from({ length: perDistance }, () => scene(rng, d));
    METHODS.forEach((m, i) => {
      let worst = 0;
      for (const s of scenes) worst = Math.max(worst, pixelError(m, s));
      series[i].points.push({ x: d, y: worst });
    });
  }
  return {
    id: 'large-world',
    title: 'Large worlds: screen error of a point 1 m in front of the eye',
    subtitle: [`1920 × 1080 viewport, 60° vertical field of view; worst of ${perDistance} random views per distance.`,
      'Float32 pipelines computed as a vertex shader does (each operation rounded to float32).'],
    x: { title: 'distance of the eye from the origin', unit: 'm', scale: 'log' },
    y: { title: 'screen position error', unit: 'pixels', scale: 'log' },
    series,
  };
}

/** Distance bands of the accuracy rows (the Earth radius, 6.4·10^6 m, has its own). */
export const REGIMES: [string, number, number][] = [
  ['eye 1–10^2 m from the origin', 1, 1e2],
  ['eye 10^2–10^3 m', 1e2, 1e3],
  ['eye 10^3–10^4 m', 1e3, 1e4],
  ['eye 10^4–10^6 m', 1e4, 1e6],
  ['eye at the Earth radius, 6.4·10^6 m', 6.378137e6, 6.378137e6],
  ['eye 10^6–10^8 m', 1e6, 1e8],
];

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  const n = Math.max(50, Math.min(2000, opts.n / 10));
  for (const [regime, lo, hi] of REGIMES) {
    const rng = new Rng(opts.seed + 97);
    const scenes = Array.from({ length: n }, () => scene(rng, lo * Math.pow(hi / lo, rng.next())));
    for (const m of METHODS) {
      const e = new Errors();
      for (const s of scenes) e.add(pixelError(m, s));
      rows.push(e.summary(LARGE_WORLD, m, 'raymath', regime, METRIC));
    }
  }
  return rows;
}

/** The gl-matrix way to the same matrix: `fromTranslation(−eye)` into a Float64Array, then `multiply`: translation(−eye)·m. */
export function glRelativeToEye(out: Float32Array, t: Float64Array, m: Float64Array, negEye: Float64Array): Float32Array {
  glMat4.fromTranslation(t, negEye);
  return glMat4.multiply(out, t, m) as Float32Array;
}

/** A user's split loop: high = fround(p), low = p − high into a Float32Array (no guard for non-finite high). */
export function plainSplit(hi: Float32Array, lo: Float32Array, p: Float64Array): void {
  for (let i = 0; i < p.length; i++) {
    const v = p[i], h = Math.fround(v);
    hi[i] = h;
    lo[i] = v - h;
  }
}

function speed(): SpeedCase[] {
  const rng = new Rng(113);
  const ms: Float64Array[] = [], eyes: Float64Array[] = [], negEyes: Float64Array[] = [];
  for (let i = 0; i < POOL; i++) {
    const s = scene(rng, 6.378137e6);
    const m = Float64Array.from(rng.affine());
    m[12] = s.origin[0]; m[13] = s.origin[1]; m[14] = s.origin[2];
    ms.push(m); eyes.push(s.eye); negEyes.push(s.eye.map((v) => -v));
  }
  const out = new Float32Array(16), t = new Float64Array(16);
  const pts = new Float64Array(3 * SPLIT_POINTS);
  for (let i = 0; i < pts.length; i++) pts[i] = 6.378137e6 * (rng.next() - 0.5) + rng.next();
  const hi = new Float32Array(pts.length), lo = new Float32Array(pts.length);
  return [
    { op: 'mat4.relativeToEye', method: 'relativeToEye', lib: 'raymath', calls: POOL, note: 'Float64Array m and eye at 6.4·10^6 m',
      fn: () => { for (let i = 0; i < POOL; i++) rm.relativeToEye(out, ms[i], eyes[i]); do_not_optimize(out); } },
    { op: 'mat4.relativeToEye', method: 'fromTranslation(−eye) + multiply (Float64Array)', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glRelativeToEye(out, t, ms[i], negEyes[i]); do_not_optimize(out); } },
    { op: 'batch.splitHighLow', method: 'splitHighLow', lib: 'raymath', calls: 1, note: `${SPLIT_POINTS} points`,
      fn: () => { rb.splitHighLow(hi, lo, pts); do_not_optimize(lo); } },
    { op: 'batch.splitHighLow', method: 'plain loop (fround, subtract)', lib: 'bench', calls: 1, fn: () => { plainSplit(hi, lo, pts); do_not_optimize(lo); } },
  ];
}

export const largeWorldFamily: Family = {
  name: 'large world',
  speed,
  accuracy,
  figures: (opts) => [largeWorldFigure(16, opts.seed)],
  chart: [],
};
