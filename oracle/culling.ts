/**
 * Culling scenes and adversarial volumes for the frustum tests (tests and bench share them).
 * Scenes are float32 view-projection matrices built with the peers (gl-matrix perspectiveNO/ortho,
 * wgpu-matrix perspective (ZO) and perspectiveReverseZ), multiplied exactly and rounded once.
 * Volumes are placed at points of the frustum's faces, edges and corners (found by unprojecting
 * NDC points in double), pushed a signed gap along a direction in the normal cone there: a gap
 * above 0 is outside, 0 touches, below 0 straddles; float32 rounding of the corners then grazes.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { mat4 as wMat4 } from 'wgpu-matrix';
import { mulMat4, toNumber } from './exact.js';
import { exactClipPlanes, type Depth } from './frustum.js';
import type { Rng } from './rng.js';

export interface Scene {
  name: string;
  depth: Depth;
  /** float32 view-projection */
  m: Float32Array;
  /** the finite far distance, or Infinity */
  far: number;
  near: number;
}

function view(eye: number[], target: number[]): Float64Array {
  const v = new Float64Array(16);
  glMat4.lookAt(v as any, eye as any, target as any, [0, 1, 0] as any);
  return v;
}

/** The culling scenes: every depth convention, finite and infinite far, and an orthographic one. */
export function cullingScenes(): Scene[] {
  const V = view([3, 2, 8], [0, 0.5, 0]);
  const make = (name: string, depth: Depth, p: ArrayLike<number>, near: number, far: number): Scene => ({
    name, depth, near, far, m: Float32Array.from(mulMat4(Float32Array.from(p), Float32Array.from(V))),
  });
  const fov = 1.0, aspect = 1.5;
  const pNO = new Float64Array(16), pNOinf = new Float64Array(16), pOrtho = new Float64Array(16);
  glMat4.perspectiveNO(pNO as any, fov, aspect, 0.1, 100);
  glMat4.perspectiveNO(pNOinf as any, fov, aspect, 0.1, Infinity);
  glMat4.ortho(pOrtho as any, -6, 6, -4, 4, 0.5, 40);
  return [
    make('NO perspective', 'NO', pNO, 0.1, 100),
    make('NO infinite far', 'NO', pNOinf, 0.1, Infinity),
    make('ZO perspective', 'ZO', wMat4.perspective(fov, aspect, 0.1, 100, new Float64Array(16)), 0.1, 100),
    make('reverse-Z perspective', 'reverseZ', wMat4.perspectiveReverseZ(fov, aspect, 0.1, 100, new Float64Array(16)), 0.1, 100),
    make('reverse-Z infinite far', 'reverseZ', wMat4.perspectiveReverseZ(fov, aspect, 0.1, Infinity, new Float64Array(16)), 0.1, Infinity),
    make('NO orthographic', 'NO', pOrtho, 0.5, 40),
  ];
}

/** A point of the frustum's boundary and a unit direction pointing out of the frustum there. */
export interface Feature {
  q: number[];
  u: number[];
  kind: 'face' | 'edge' | 'corner';
  scale: number;
}

function unproject(inv: Float64Array, x: number, y: number, z: number): number[] {
  const h = [0, 1, 2, 3].map((r) => inv[r] * x + inv[4 + r] * y + inv[8 + r] * z + inv[12 + r]);
  return [h[0] / h[3], h[1] / h[3], h[2] / h[3]];
}

const sceneCache = new WeakMap<Scene, { inv: Float64Array; planes: number[][] }>();

/** A random boundary feature of the scene's frustum. */
export function feature(rng: Rng, s: Scene): Feature {
  let cached = sceneCache.get(s);
  if (!cached) {
    const m = new Float64Array(16);
    glMat4.invert(m as any, Float64Array.from(s.m) as any);
    cached = { inv: m, planes: exactClipPlanes(s.m, s.depth).map((p) => p.map(toNumber)) };
    sceneCache.set(s, cached);
  }
  const { inv, planes } = cached;
  const zNear = s.depth === 'NO' ? -1 : s.depth === 'ZO' ? 0 : 1;
  const zMid = s.depth === 'NO' ? 0 : 0.5;
  const kind = (['face', 'edge', 'corner'] as const)[rng.int(3)];
  // active planes: indices into left, right, bottom, top, near, far
  const active: number[] = [];
  let x = rng.range(-1, 1), y = rng.range(-1, 1);
  let t = rng.next();
  const pickX = () => { x = rng.next() < 0.5 ? -1 : 1; active.push(x < 0 ? 0 : 1); };
  const pickY = () => { y = rng.next() < 0.5 ? -1 : 1; active.push(y < 0 ? 2 : 3); };
  const pickT = () => {
    const far = s.far < Infinity && rng.next() < 0.5;
    t = far ? 1 : 0;
    active.push(far ? 5 : 4);
  };
  const sides = [pickX, pickY, pickT];
  const need = kind === 'face' ? 1 : kind === 'edge' ? 2 : 3;
  const order = rng.next() < 0.5 ? [0, 1, 2] : rng.next() < 0.5 ? [1, 2, 0] : [2, 0, 1];
  for (let k = 0; k < need; k++) sides[order[k]]();
  const pn = unproject(inv, x, y, zNear);
  let q: number[];
  if (s.far < Infinity) {
    const pf = unproject(inv, x, y, s.depth === 'reverseZ' ? 0 : 1);
    q = [0, 1, 2].map((i) => pn[i] + (pf[i] - pn[i]) * t);
  } else {
    const pm = unproject(inv, x, y, zMid);
    const d = [0, 1, 2].map((i) => pm[i] - pn[i]);
    const len = Math.hypot(d[0], d[1], d[2]);
    const D = t === 0 ? 0 : s.near * Math.pow(10, rng.range(0, 5));
    q = [0, 1, 2].map((i) => pn[i] + (d[i] / len) * D);
  }
  const u = [0, 0, 0];
  for (const a of active) {
    const p = planes[a], len = Math.hypot(p[0], p[1], p[2]);
    for (let i = 0; i < 3; i++) u[i] -= p[i] / len;
  }
  const ul = Math.hypot(u[0], u[1], u[2]);
  return { q, u: u.map((c) => c / ul), kind, scale: Math.max(1, Math.hypot(q[0], q[1], q[2])) };
}

/**
 * Where volumes are placed: `'grazing'` within float32 resolution of the boundary (touching, or a gap
 * of 1e-8…1e-4 of the distance either way), `'geometric'` a gap of up to two volume sizes either way
 * (outside near an edge or corner is where the per-plane tests keep volumes).
 */
export type Placement = 'grazing' | 'geometric';

function gap(rng: Rng, size: number, scale: number, placement: Placement): number {
  const sgn = rng.next() < 0.5 ? -1 : 1;
  if (placement === 'grazing') return rng.next() < 0.25 ? 0 : sgn * scale * Math.pow(10, rng.range(-8, -4));
  return sgn * size * rng.next() * 2;
}

/** `n` adversarial boxes, packed `[minx, miny, minz, maxx, maxy, maxz, …]` in float32. */
export function adversarialBoxes(rng: Rng, s: Scene, n: number, placement: Placement): Float32Array {
  const out = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    const f = feature(rng, s);
    const size = f.scale * Math.pow(10, rng.range(-4, -0.5));
    const h = [0, 1, 2].map(() => size * rng.range(0.1, 1));
    const g = gap(rng, size, f.scale, placement);
    for (let j = 0; j < 3; j++) {
      const c = f.q[j] + f.u[j] * g + (f.u[j] >= 0 ? h[j] : -h[j]);
      out[6 * i + j] = c - h[j];
      out[6 * i + 3 + j] = c + h[j];
    }
  }
  return out;
}

/** `n` adversarial spheres, packed `[cx, cy, cz, r, …]` in float32. */
export function adversarialSpheres(rng: Rng, s: Scene, n: number, placement: Placement): Float32Array {
  const out = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    const f = feature(rng, s);
    const r = f.scale * Math.pow(10, rng.range(-4, -0.5));
    const g = gap(rng, r, f.scale, placement);
    for (let j = 0; j < 3; j++) out[4 * i + j] = f.q[j] + f.u[j] * (g + r);
    out[4 * i + 3] = r;
  }
  return out;
}

export interface OBBData {
  center: Float32Array;
  halfExtents: Float32Array;
  rotation: Float32Array;
}

/** `n` adversarial oriented boxes (random rotations, float32 axes). */
export function adversarialOBBs(rng: Rng, s: Scene, n: number, placement: Placement): OBBData[] {
  const out: OBBData[] = [];
  for (let i = 0; i < n; i++) {
    const f = feature(rng, s);
    const size = f.scale * Math.pow(10, rng.range(-4, -0.5));
    const h = [0, 1, 2].map(() => size * rng.range(0.1, 1));
    const q = rng.quat();
    const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
    const R = Float32Array.of(
      1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
      2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
      2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y),
    );
    let support = 0;
    for (let k = 0; k < 3; k++) support += h[k] * Math.abs(f.u[0] * R[3 * k] + f.u[1] * R[3 * k + 1] + f.u[2] * R[3 * k + 2]);
    const g = gap(rng, size, f.scale, placement);
    const c = Float32Array.from([0, 1, 2].map((j) => f.q[j] + f.u[j] * (g + support)));
    out.push({ center: c, halfExtents: Float32Array.from(h), rotation: R });
  }
  return out;
}
