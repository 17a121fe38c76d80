/**
 * Cameras and depth: the depth precision of each projection convention with a float32 (and a
 * 24-bit fixed-point) depth buffer, the picking ray's accuracy beside the naive unprojection a
 * gl-matrix user writes, and the speed of perspectiveReverseZ, targetTo and fromNDC against peers.
 *
 * Depth model: the projection is the float32 matrix raymath builds (near = 0.1, far = 1e5 or
 * infinite); the depth of a surface at eye-space distance z is computed in double from it
 * (OpenGL's −1..1 mapped to the window's 0..1 by d/2 + 1/2) and stored as a GPU stores it: rounded
 * to the nearest float32 (Math.fround) or to the nearest step of 2^24 − 1 (unorm24).
 */
import { do_not_optimize } from 'mitata';
import { mat4 as glMat4, vec3 as glVec3 } from 'gl-matrix';
import { mat4 as wMat4 } from 'wgpu-matrix';
import * as rm from '../src/core/mat4.js';
import { Mat4 } from '../src/core/mat4.js';
import { Ray, fromCamera, fromNDC } from '../src/geometry/ray.js';
import type { DepthConvention } from '../src/geometry/ray.js';
import { Rng } from '../oracle/rng.js';
import { angle64, pickRay64, randomCamera, type Camera64, type Ray64 } from '../oracle/camera.js';
import { frustumPickRay64, randomFrustumCamera, randomNarrowOffAxisCamera, type FrustumCamera64 } from '../oracle/picking.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, Rate, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';
import type { Figure } from './figure.js';

export const NEAR = 0.1;
export const FAR = 1e5;
/** The distance range measured: near … 1e5, log-spaced. */
export const Z_MIN = NEAR, Z_MAX = FAR;
/** Relative separation of the two surfaces in the ordering test. */
export const ORDER_SEPARATION = 1e-4;

const PRECISION = 'depth precision';
const ORDERING = 'depth ordering';
const PICKING = 'picking ray';

export type Storage = 'float32' | 'unorm24';

export interface DepthConventionCase {
  name: string;
  /** NDC depth −1..1 (mapped to window 0..1) or already 0..1 */
  ndc: 'NO' | 'ZO';
  /** depth decreases with distance (the test is 'greater') */
  reversed: boolean;
  storage: Storage;
  /** the float32 projection matrix */
  m: Float32Array;
}

function f32(fn: (out: Float32Array) => Float32Array): Float32Array {
  return fn(new Float32Array(16));
}

/** The conventions measured: OpenGL, ZO, reverse-Z finite and infinite in float32; OpenGL and ZO in unorm24. */
export function depthConventions(): DepthConventionCase[] {
  const no = f32((o) => rm.perspective(o, 1, 1, NEAR, FAR));
  const zo = f32((o) => rm.perspectiveZO(o, 1, 1, NEAR, FAR));
  const rz = f32((o) => rm.perspectiveReverseZ(o, 1, 1, NEAR, FAR));
  const rzInf = f32((o) => rm.perspectiveReverseZ(o, 1, 1, NEAR));
  return [
    { name: 'OpenGL −1..1 (perspective), float32', ndc: 'NO', reversed: false, storage: 'float32', m: no },
    { name: '0..1 (perspectiveZO), float32', ndc: 'ZO', reversed: false, storage: 'float32', m: zo },
    { name: 'reverse-Z, far 1e5 (perspectiveReverseZ), float32', ndc: 'ZO', reversed: true, storage: 'float32', m: rz },
    { name: 'reverse-Z, infinite far (perspectiveReverseZ), float32', ndc: 'ZO', reversed: true, storage: 'float32', m: rzInf },
    { name: 'OpenGL −1..1 (perspective), 24-bit fixed', ndc: 'NO', reversed: false, storage: 'unorm24', m: no },
    { name: '0..1 (perspectiveZO), 24-bit fixed', ndc: 'ZO', reversed: false, storage: 'unorm24', m: zo },
  ];
}

const UNORM24 = 16777215;

/** The stored depth of a surface at eye-space distance z (in front of the camera, z > 0). */
export function storedDepth(c: DepthConventionCase, z: number): number {
  const m = c.m;
  // clip = m · (0, 0, −z, 1); only the z and w rows matter
  const cz = -m[10] * z + m[14], cw = -m[11] * z + m[15];
  let d = cz / cw;
  if (c.ndc === 'NO') d = 0.5 * d + 0.5;
  if (c.storage === 'float32') return Math.fround(d);
  const q = Math.round((d < 0 ? 0 : d > 1 ? 1 : d) * UNORM24);
  return q;
}

/** True when the stored depths put the surface at z1 strictly in front of the one at z2 > z1. */
export function ordered(c: DepthConventionCase, z1: number, z2: number): boolean {
  const a = storedDepth(c, z1), b = storedDepth(c, z2);
  return c.reversed ? a > b : a < b;
}

/**
 * The width of the distance interval around z whose surfaces store the same depth as z, within
 * [near, zMax] (bisection in double; the stored depth is monotone in z): two surfaces at z and z + Δz
 * with Δz above it always store different depths, so the depth test orders them.
 */
export function resolution(c: DepthConventionCase, z: number, zMax = Z_MAX): number {
  const d = storedDepth(c, z);
  let lo = z, hi = zMax;
  if (storedDepth(c, hi) !== d) {
    for (let i = 0; i < 80 && hi - lo > 1e-15 * hi; i++) {
      const mid = 0.5 * (lo + hi);
      if (storedDepth(c, mid) === d) lo = mid; else hi = mid;
    }
  }
  const top = hi;
  lo = NEAR; hi = z;
  if (storedDepth(c, lo) !== d) {
    for (let i = 0; i < 80 && hi - lo > 1e-15 * hi; i++) {
      const mid = 0.5 * (lo + hi);
      if (storedDepth(c, mid) === d) hi = mid; else lo = mid;
    }
  } else {
    hi = lo;
  }
  return top - hi;
}

/** Decades of distance: [0.1, 1), [1, 10), …, [1e4, 1e5]. */
function decades(): [string, number, number][] {
  const out: [string, number, number][] = [];
  for (let k = -1; k < 5; k++) out.push([`z ∈ [1e${k}, 1e${k + 1})`, Math.pow(10, k), Math.pow(10, k + 1)]);
  return out;
}

/** The chart's data: relative resolution Δz/z against z, 10 points per decade, one series per convention. */
export function depthFigure(): Figure {
  const zs: number[] = [];
  // strictly between the planes: at the plane that stores 0 (near for forward-Z, far for reverse-Z)
  // the float32 step is a denormal
  for (let k = -9; k < 50; k++) zs.push(Math.pow(10, k / 10));
  return {
    id: 'depth-precision',
    title: 'Depth precision: the smallest separation a depth buffer orders',
    subtitle: [`near = ${NEAR}, far = ${FAR} (reverse-Z also infinite). Depth computed in double from the float32 matrix, stored as float32`,
      'or 24-bit fixed point (dashed). The four forward-Z lines coincide: in double, −1..1 mapped to 0..1 is the 0..1 depth.'],
    x: { title: 'distance from the eye z (eye-space depth)', unit: 'world units', scale: 'log' },
    y: { title: 'smallest separation ordered, Δz / z', unit: 'relative', scale: 'log' },
    series: depthConventions().map((c) => ({ name: c.name, dashed: c.storage === 'unorm24', points: zs.map((z) => ({ x: z, y: resolution(c, z) / z })) })),
  };
}

const NOTES: Record<string, string> = {
  'OpenGL −1..1 (perspective), float32':
    'the same as 0..1 here: in double, −1..1 mapped to the window by d/2 + 1/2 is the 0..1 depth (a float32 vertex pipeline adds ' +
    'its own rounding, not modelled)',
  '0..1 (perspectiveZO), 24-bit fixed':
    'the same as float32: forward-Z depths far from the eye lie in [0.5, 1), where the float32 step is 2^-24, the 24-bit step',
  'reverse-Z, far 1e5 (perspectiveReverseZ), float32':
    'distant depths lie near 0, where float32 steps shrink with the value: the relative resolution stays near 2^-23 at every distance',
};

function depthAccuracy(opts: AccuracyOptions): Accuracy[] {
  const rows: Accuracy[] = [];
  const n = Math.min(opts.n, 4000);
  const metric = 'smallest separation Δz/z always ordered at distance z (near 0.1)';
  const orderMetric = `rate of wrong orderings (ties) of two surfaces Δz = ${ORDER_SEPARATION}·z apart`;
  for (const c of depthConventions()) {
    const rng = new Rng(opts.seed + 71);
    for (const [regime, lo, hi] of decades()) {
      const e = new Errors(), r = new Rate();
      for (let i = 0; i < n; i++) {
        const z = lo * Math.pow(hi / lo, rng.next());
        e.add(resolution(c, z) / z);
        r.add(ordered(c, z, z * (1 + ORDER_SEPARATION)));
      }
      rows.push(e.summary(PRECISION, c.name, 'raymath', regime, metric, regime === decades()[0][0] ? NOTES[c.name] : undefined));
      rows.push(r.summary(ORDERING, c.name, 'raymath', regime, orderMetric));
    }
  }
  return rows;
}

// ---- picking ray ----

interface PickCase {
  regime: string;
  depth: DepthConvention;
  /** the camera's ray in float64 through NDC (x, y) */
  want: (x: number, y: number) => Ray64;
  view: Float32Array;
  projection: Float32Array;
  vp: Float32Array;
  /** the same matrices as the classes give them: Mat4 view, Mat4 projection */
  mat4View: Mat4;
  mat4Projection: Mat4;
}

function projection(depth: DepthConvention, cam: Camera64): Float32Array {
  const P = new Float32Array(16);
  if (cam.kind === 'ortho') {
    const { left: l, right: r, bottom: b, top: t } = cam as Required<Camera64>;
    if (depth === 'NO') rm.ortho(P, l, r, b, t, cam.near, cam.far);
    else if (depth === 'ZO') rm.orthoZO(P, l, r, b, t, cam.near, cam.far);
    else rm.orthoZO(P, l, r, b, t, cam.far, cam.near);
  } else if (depth === 'NO') rm.perspective(P, cam.fovy!, cam.aspect!, cam.near, cam.far);
  else if (depth === 'ZO') rm.perspectiveZO(P, cam.fovy!, cam.aspect!, cam.near, cam.far);
  else rm.perspectiveReverseZ(P, cam.fovy!, cam.aspect!, cam.near, cam.far);
  return P;
}


const FLIP_Z = /*@__PURE__*/ Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 1, 1);

/** The projection of a (possibly off-axis) perspective camera; off-axis reverse-Z is z → w − z of frustumZO. */
function frustumProjection(depth: DepthConvention, cam: FrustumCamera64): Float32Array {
  const P = new Float32Array(16);
  const { left: l, right: r, bottom: b, top: t, near: n, far: f } = cam;
  if (cam.symmetric) {
    if (depth === 'NO') rm.perspective(P, cam.fovy, cam.aspect, n, f);
    else if (depth === 'ZO') rm.perspectiveZO(P, cam.fovy, cam.aspect, n, f);
    else rm.perspectiveReverseZ(P, cam.fovy, cam.aspect, n, f);
  } else if (depth === 'NO') rm.frustum(P, l, r, b, t, n, f);
  else if (depth === 'ZO') rm.frustumZO(P, l, r, b, t, n, f);
  else rm.multiply(P, FLIP_Z, rm.frustumZO(new Float64Array(16), l, r, b, t, n, f));
  return P;
}

function pickCase(regime: string, depth: DepthConvention, eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>, P: Float32Array,
  want: (x: number, y: number) => Ray64): PickCase {
  const view = rm.lookAt(new Float32Array(16), eye, target, up);
  return { regime, depth, want, view, projection: P, vp: rm.multiply(new Float32Array(16), P, view), mat4View: Mat4.from(view), mat4Projection: Mat4.from(P) };
}

/**
 * The picking cameras: per depth convention, random perspective (finite and infinite far) and
 * orthographic cameras (near 0.01–1), perspective cameras with near 0.01–0.1 and far 10^3–10^6
 * or infinite, symmetric and off-axis, and narrow views far off the axis (randomNarrowOffAxisCamera).
 */
export function pickCases(rng: Rng, n: number): PickCase[] {
  const out: PickCase[] = [];
  for (const depth of ['NO', 'ZO', 'reverseZ'] as const) {
    for (const kind of ['perspective', 'perspective ∞', 'ortho'] as const) {
      for (let i = 0; i < n; i++) {
        const cam = randomCamera(rng, kind);
        const regime = `${depth}, ${kind === 'perspective' ? 'finite far' : kind === 'perspective ∞' ? 'infinite far' : 'ortho'}`;
        out.push(pickCase(regime, depth, cam.eye, cam.target, cam.up, projection(depth, cam), (x, y) => pickRay64(cam, x, y)));
      }
    }
    for (const offAxis of [false, true]) {
      for (let i = 0; i < n; i++) {
        const cam = randomFrustumCamera(rng, offAxis);
        const regime = `${depth}, ${offAxis ? 'off-axis' : 'symmetric'}, near 0.01–0.1, far 10^3–∞`;
        out.push(pickCase(regime, depth, cam.eye, cam.target, cam.up, frustumProjection(depth, cam), (x, y) => frustumPickRay64(cam, x, y)));
      }
    }
    for (let i = 0; i < n; i++) {
      const cam = randomNarrowOffAxisCamera(rng);
      const regime = `${depth}, narrow off-axis, near 0.001–1, eye within 10^3`;
      out.push(pickCase(regime, depth, cam.eye, cam.target, cam.up, frustumProjection(depth, cam), (x, y) => frustumPickRay64(cam, x, y)));
    }
  }
  return out;
}

const NAIVE = 'gl-matrix invert + 2 transformMat4 + normalize';
const CLASSES = 'raymath Mat4 multiply + Mat4 invert + fromNDC (classes path)';
const FROM_CAMERA = 'raymath fromCamera';
const nearP = /*@__PURE__*/ new Float32Array(3), farP = /*@__PURE__*/ new Float32Array(3);
const glInv = /*@__PURE__*/ new Float32Array(16);

/** The picking ray a gl-matrix user writes: unproject the near and far NDC points, subtract, normalize. */
export function naivePick(out: Float32Array, x: number, y: number, inv: Float32Array, zn: number, zf: number): Float32Array {
  glVec3.transformMat4(nearP, glVec3.set(nearP, x, y, zn), inv);
  glVec3.transformMat4(farP, glVec3.set(farP, x, y, zf), inv);
  return glVec3.normalize(out, glVec3.subtract(out, farP, nearP)) as Float32Array;
}

function pickAccuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 73);
  const cases = pickCases(rng, Math.max(20, Math.min(400, opts.n / 20)));
  const metric = 'angle error of the picking ray, radians (float32 matrices; vs the camera in float64)';
  const methods: [string, string, (c: PickCase, x: number, y: number, zn: number, zf: number) => ArrayLike<number>][] = [];
  const ray = new Ray(), ray64 = { origin: new Float64Array(3), direction: new Float64Array(3), tMax: 0 };
  const inv32 = new Float32Array(16), inv64 = new Float64Array(16), d = new Float32Array(3);
  let invMat4: Mat4 | null = null;
  let cached: PickCase | null = null;
  const prepare = (c: PickCase) => {
    if (cached === c) return;
    cached = c;
    rm.invert(inv32, c.vp);
    rm.invert(inv64, c.vp);
    glMat4.invert(glInv, c.vp);
    // what the classes give: a Mat4 view-projection and its Mat4 inverse
    invMat4 = c.mat4Projection.clone().multiply(c.mat4View).invert();
  };
  methods.push(['raymath invert + fromNDC', 'raymath', (c, x, y) => { prepare(c); return fromNDC(ray, x, y, inv32, c.depth).direction; }]);
  methods.push(['raymath invert (Float64Array) + fromNDC', 'raymath', (c, x, y) => { prepare(c); return fromNDC(ray64, x, y, inv64, c.depth).direction; }]);
  methods.push([NAIVE, 'gl-matrix', (c, x, y, zn, zf) => { prepare(c); return naivePick(d, x, y, glInv, zn, zf); }]);
  methods.push([CLASSES, 'raymath', (c, x, y) => { prepare(c); return invMat4 === null ? [NaN, NaN, NaN] : fromNDC(ray, x, y, invMat4, c.depth).direction; }]);
  methods.push([FROM_CAMERA, 'raymath', (c, x, y) => fromCamera(ray, x, y, c.mat4View, c.mat4Projection, c.depth)?.direction ?? [NaN, NaN, NaN]]);
  const regimes = [...new Set(cases.map((c) => c.regime))];
  const rows: Accuracy[] = [];
  for (const [method, lib, f] of methods) {
    for (const regime of regimes) {
      const e = new Errors();
      const prng = new Rng(opts.seed + 79);
      for (const c of cases) {
        if (c.regime !== regime) continue;
        const [zn, zf] = c.depth === 'NO' ? [-1, 1] : c.depth === 'ZO' ? [0, 1] : [1, 0];
        for (const [x, y] of [[0, 0], [-1, -1], [1, -1], [-1, 1], [1, 1], [prng.range(-1, 1), prng.range(-1, 1)]]) {
          const got = f(c, x, y, zn, zf);
          let finite = true;
          for (let k = 0; k < 3; k++) if (!Number.isFinite(got[k])) finite = false;
          e.add(finite ? angle64(got, c.want(x, y).direction) : NaN);
        }
      }
      rows.push(e.summary(PICKING, method, lib, regime, metric));
    }
  }
  return rows;
}

// ---- speed ----

function speed(): SpeedCase[] {
  const rng = new Rng(37);
  const fov: number[] = [], asp: number[] = [], E: Float32Array[] = [], T: Float32Array[] = [], U: Float32Array[] = [];
  const X: number[] = [], Y: number[] = [];
  const base = pickCases(rng, 1).find((c) => c.regime === 'ZO, finite far')!;
  const vp: Float32Array[] = [], inv: Float32Array[] = [], views: Float32Array[] = [];
  const baseP = base.projection;
  for (let i = 0; i < POOL; i++) {
    fov.push(rng.range(0.5, 1.5)); asp.push(rng.range(0.5, 2));
    E.push(rng.vec3(-10, 10)); T.push(rng.vec3(-10, 10)); U.push(Float32Array.of(0, 1, 0));
    X.push(rng.range(-1, 1)); Y.push(rng.range(-1, 1));
    const v = Float32Array.from(base.view);
    // a different camera position per input, same projection
    v[12] += rng.range(-1, 1); v[13] += rng.range(-1, 1);
    views.push(v);
    const m = rm.multiply(new Float32Array(16), base.projection, v);
    vp.push(m);
    inv.push(rm.invert(new Float32Array(16), m)!);
  }
  const out = new Float32Array(16), dir = new Float32Array(3), ray = new Ray();
  const near = 0.1, far = 100;
  return [
    { op: 'mat4.perspectiveReverseZ', method: 'perspectiveReverseZ', lib: 'raymath', calls: POOL, note: 'infinite far',
      fn: () => { for (let i = 0; i < POOL; i++) rm.perspectiveReverseZ(out, fov[i], asp[i], near); do_not_optimize(out); } },
    { op: 'mat4.perspectiveReverseZ', method: 'mat4.perspectiveReverseZ', lib: 'wgpu-matrix', calls: POOL, note: 'infinite far',
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.perspectiveReverseZ(fov[i], asp[i], near, Infinity, out); do_not_optimize(out); } },
    { op: 'mat4.perspectiveReverseZ (far 100)', method: 'perspectiveReverseZ', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.perspectiveReverseZ(out, fov[i], asp[i], near, far); do_not_optimize(out); } },
    { op: 'mat4.perspectiveReverseZ (far 100)', method: 'mat4.perspectiveReverseZ', lib: 'wgpu-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) wMat4.perspectiveReverseZ(fov[i], asp[i], near, far, out); do_not_optimize(out); } },

    { op: 'mat4.targetTo', method: 'targetTo', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rm.targetTo(out, E[i], T[i], U[i]); do_not_optimize(out); } },
    { op: 'mat4.targetTo', method: 'mat4.targetTo', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) glMat4.targetTo(out, E[i], T[i], U[i]); do_not_optimize(out); } },

    { op: 'ray.fromNDC (with invert)', method: 'mat4.invert + ray.fromNDC', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { rm.invert(out, vp[i]); fromNDC(ray, X[i], Y[i], out, 'ZO'); } do_not_optimize(ray); } },
    { op: 'ray.fromNDC (inverse given)', method: 'ray.fromNDC', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) fromNDC(ray, X[i], Y[i], inv[i], 'ZO'); do_not_optimize(ray); } },
    { op: 'ray.fromNDC (with invert)', method: 'ray.fromCamera', lib: 'raymath', calls: POOL, note: 'view and projection given; product and inverse in double',
      fn: () => { for (let i = 0; i < POOL; i++) fromCamera(ray, X[i], Y[i], views[i], baseP, 'ZO'); do_not_optimize(ray); } },
    { op: 'ray.fromNDC (with invert)', method: NAIVE, lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) { glMat4.invert(out, vp[i]); naivePick(dir, X[i], Y[i], out, 0, 1); } do_not_optimize(dir); } },
    { op: 'ray.fromNDC (inverse given)', method: '2 transformMat4 + normalize', lib: 'gl-matrix', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) naivePick(dir, X[i], Y[i], inv[i], 0, 1); do_not_optimize(dir); } },
  ];
}

export const depthFamily: Family = {
  name: 'depth',
  speed,
  accuracy: (opts) => [...depthAccuracy(opts), ...pickAccuracy(opts)],
  figures: () => [depthFigure()],
  chart: [
    { family: PICKING, method: 'raymath invert + fromNDC', time: { op: 'ray.fromNDC (with invert)', lib: 'raymath', method: 'mat4.invert + ray.fromNDC' } },
    { family: PICKING, method: NAIVE, time: { op: 'ray.fromNDC (with invert)', lib: 'gl-matrix', method: NAIVE } },
    { family: PICKING, method: FROM_CAMERA, time: { op: 'ray.fromNDC (with invert)', lib: 'raymath', method: 'ray.fromCamera' } },
  ],
};
