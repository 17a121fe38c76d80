/**
 * Camera oracles in float64, from the geometry of the camera and not from any matrix: the picking
 * ray of a pinhole or orthographic camera through an NDC point, the eye-space depth mapping of each
 * depth convention, and the unprojection of an NDC point through a matrix inverted in float64.
 * Independent of src.
 */
import { inverse, rowsOf } from './mat.js';
import type { Rng } from './rng.js';

export type Depth = 'NO' | 'ZO' | 'reverseZ';

/** NDC depth of the near and far planes in each convention. */
export function depthRange(depth: Depth): [near: number, far: number] {
  return depth === 'NO' ? [-1, 1] : depth === 'ZO' ? [0, 1] : [1, 0];
}

export interface Camera64 {
  eye: ArrayLike<number>;
  target: ArrayLike<number>;
  up: ArrayLike<number>;
  /** perspective: vertical field of view (radians) and aspect; ortho: the window at any depth */
  kind: 'perspective' | 'ortho';
  fovy?: number;
  aspect?: number;
  left?: number;
  right?: number;
  bottom?: number;
  top?: number;
  near: number;
  /** Infinity for an infinite far plane (perspective only) */
  far: number;
}

export interface Ray64 {
  origin: number[];
  direction: number[];
  tMax: number;
}

function unit(v: number[]): number[] {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

function cross(a: number[], b: number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** The camera's world axes: right, up and back (= −forward), a right-handed orthonormal frame. */
export function cameraFrame(eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>): { right: number[]; up: number[]; back: number[] } {
  const f = unit([target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]]);
  const r = unit(cross(f, [up[0], up[1], up[2]]));
  const u = cross(r, f);
  return { right: r, up: u, back: [-f[0], -f[1], -f[2]] };
}

/**
 * The picking ray through NDC (x, y): origin on the near plane, unit direction toward the far plane,
 * tMax = the distance between the near- and far-plane points (Infinity for an infinite far plane).
 * Eye space: the camera looks down −Z; the near-plane window of a perspective camera spans
 * ±near·tan(fovy/2)·aspect by ±near·tan(fovy/2).
 */
export function pickRay64(cam: Camera64, x: number, y: number): Ray64 {
  const F = cameraFrame(cam.eye, cam.target, cam.up);
  let pe: number[], de: number[], tMax: number;
  if (cam.kind === 'perspective') {
    const ty = Math.tan(cam.fovy! / 2), tx = ty * cam.aspect!;
    const v = [x * tx, y * ty, -1];
    pe = [v[0] * cam.near, v[1] * cam.near, -cam.near];
    const l = Math.hypot(v[0], v[1], v[2]);
    de = [v[0] / l, v[1] / l, v[2] / l];
    tMax = cam.far === Infinity ? Infinity : (cam.far - cam.near) * l;
  } else {
    const px = cam.left! + ((x + 1) / 2) * (cam.right! - cam.left!);
    const py = cam.bottom! + ((y + 1) / 2) * (cam.top! - cam.bottom!);
    pe = [px, py, -cam.near];
    de = [0, 0, -1];
    tMax = cam.far - cam.near;
  }
  const toWorld = (v: number[], w: number): number[] => [0, 1, 2].map((i) => F.right[i] * v[0] + F.up[i] * v[1] + F.back[i] * v[2] + w * cam.eye[i]);
  return { origin: toWorld(pe, 1), direction: toWorld(de, 0), tMax };
}

/** The homogeneous point A⁻¹·(x, y, z, 1) with A⁻¹ by Gauss–Jordan in float64 (column-major A). */
export function unproject64(a: ArrayLike<number>, x: number, y: number, z: number): { p: number[]; w: number } | null {
  const inv = inverse(rowsOf(a, 4));
  if (inv === null) return null;
  const h = inv.map((row) => row[0] * x + row[1] * y + row[2] * z + row[3]);
  return { p: [h[0], h[1], h[2]], w: h[3] };
}

/** A⁻¹ of a column-major 4×4 in float64 (Gauss–Jordan), column-major, or null. */
export function inverse64(a: ArrayLike<number>): Float64Array | null {
  const inv = inverse(rowsOf(a, 4));
  if (inv === null) return null;
  const out = new Float64Array(16);
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) out[c * 4 + r] = inv[r][c];
  return out;
}

/**
 * NDC depth of a point at eye-space distance `d` (z = −d) in each convention, from the defining
 * property (near → the near value, far → the far value, depth an affine function of 1/d), in double.
 */
export function ndcDepth64(depth: Depth, near: number, far: number, d: number): number {
  const [zn, zf] = depthRange(depth);
  // depth = α + β/d with α + β/near = zn and α + β/far = zf (1/far = 0 when infinite)
  const invF = far === Infinity ? 0 : 1 / far;
  const beta = (zn - zf) / (1 / near - invF);
  const alpha = zf - beta * invF;
  return alpha + beta / d;
}

/** Angle in radians between two directions, atan2(|a×b|, a·b) in double (0 when either is zero). */
export function angle64(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const c = cross([a[0], a[1], a[2]], [b[0], b[1], b[2]]);
  return Math.atan2(Math.hypot(c[0], c[1], c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/**
 * A random view: eye and target in [−10, 10]³ at least 0.1 apart, and an up vector at least 0.1 rad
 * off the view direction (drawn again until both hold). Shared by the camera generators.
 */
export function randomView(rng: Rng): { eye: Float32Array; target: Float32Array; up: Float32Array } {
  for (;;) {
    const eye = rng.vec3(-10, 10), target = rng.vec3(-10, 10), up = rng.unitVec3();
    const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
    const fl = Math.hypot(f[0], f[1], f[2]);
    const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
    if (fl > 0.1 && sin > 0.1) return { eye, target, up };
  }
}

/**
 * A random camera looking from and at points in [−10, 10]³ with an up vector at least 0.1 rad off
 * the view: a perspective one (finite far, or infinite with `'perspective ∞'`) or an off-centre
 * orthographic one. Input generation for the picking-ray tests and benchmark; no raymath code.
 */
export function randomCamera(rng: Rng, kind: 'perspective' | 'perspective ∞' | 'ortho'): Camera64 {
  const { eye, target, up } = randomView(rng);
  const near = Math.abs(rng.logMagnitude(-2, 0));
  if (kind === 'ortho') {
    const w = rng.range(0.5, 20), h = rng.range(0.5, 20), cx = rng.range(-2, 2), cy = rng.range(-2, 2);
    return { eye, target, up, kind: 'ortho', left: cx - w / 2, right: cx + w / 2, bottom: cy - h / 2, top: cy + h / 2, near, far: near + rng.range(1, 1000) };
  }
  const far = kind === 'perspective ∞' ? Infinity : near * Math.pow(10, rng.range(1, 5));
  return { eye, target, up, kind: 'perspective', fovy: rng.range(0.2, 2.5), aspect: rng.range(0.4, 2.5), near, far };
}
