/**
 * Large-world oracles: the exact error of a high/low float32 split, the exact difference of two
 * doubles (a translation relative to the eye), a float32 shader's arithmetic (each operation
 * rounded to float32, no fused multiply-add), and the screen position of a point seen by a pinhole
 * camera computed in double from the camera's geometry, not from any matrix. Independent of src.
 */
import { exact, sub, add, toNumber } from './exact.js';
import { cameraFrame } from './camera.js';

/** |high + low − v| exactly (BigInt rationals), as the nearest double. */
export function splitError(v: number, high: number, low: number): number {
  const e = toNumber(sub(add(exact(high), exact(low)), exact(v)));
  return e < 0 ? -e : e;
}

/** The double nearest to the exact difference a − b of two finite doubles. */
export function exactDifference(a: number, b: number): number {
  return toNumber(sub(exact(a), exact(b)));
}

const f = Math.fround;

/**
 * `m · (x, y, z, 1)` for a column-major 4×4 as a float32 vertex shader computes it: every product
 * and every sum rounded to float32, summed left to right (m·x + m·y + m·z + m_w).
 */
export function shaderTransform(m: ArrayLike<number>, x: number, y: number, z: number): [number, number, number, number] {
  const r = (i: number): number => f(f(f(f(m[i] * x) + f(m[4 + i] * y)) + f(m[8 + i] * z)) + f(m[12 + i]));
  return [r(0), r(1), r(2), r(3)];
}

/** The viewport the large-world measurement uses: 1920 × 1080 pixels, vertical field of view 60°. */
export const VIEWPORT = { width: 1920, height: 1080, fovy: Math.PI / 3 };

/** Pixel position of clip coordinates `(x, y, _, w)` in the viewport (y down), in double. */
export function clipToPixel(c: ArrayLike<number>): [number, number] {
  const nx = c[0] / c[3], ny = c[1] / c[3];
  return [((nx + 1) / 2) * VIEWPORT.width, ((1 - ny) / 2) * VIEWPORT.height];
}

/**
 * Pixel position of the world point `p` seen from `eye` looking at `target` (`up` as in lookAt)
 * through a pinhole camera with {@link VIEWPORT}'s field of view and aspect: the camera-space
 * coordinates from the camera's frame in double, with `p − eye` taken exactly.
 */
export function pixel64(p: ArrayLike<number>, eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>): [number, number] {
  const F = cameraFrame(eye, target, up);
  const d = [exactDifference(p[0], eye[0]), exactDifference(p[1], eye[1]), exactDifference(p[2], eye[2])];
  const dot = (a: number[]): number => a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
  const x = dot(F.right), y = dot(F.up), zBack = dot(F.back);
  const ty = Math.tan(VIEWPORT.fovy / 2), tx = ty * (VIEWPORT.width / VIEWPORT.height);
  const nx = x / (-zBack * tx), ny = y / (-zBack * ty);
  return [((nx + 1) / 2) * VIEWPORT.width, ((1 - ny) / 2) * VIEWPORT.height];
}
