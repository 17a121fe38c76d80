/**
 * Picking-ray oracle for perspective cameras with any (off-axis) near-plane window, and the random
 * cameras of the picking measurements: near 0.01–0.1, far 10^3–10^6 or infinite, symmetric or
 * off-axis. The ray comes from the camera's geometry in float64, not from any matrix. Independent of src.
 */
import { cameraFrame, randomView, type Ray64 } from './camera.js';
import type { Rng } from './rng.js';

export interface FrustumCamera64 {
  eye: ArrayLike<number>;
  target: ArrayLike<number>;
  up: ArrayLike<number>;
  /** the near-plane window in eye space: x from left to right, y from bottom to top, at z = −near */
  left: number;
  right: number;
  bottom: number;
  top: number;
  near: number;
  /** Infinity for an infinite far plane */
  far: number;
  /** the window is centred (a symmetric perspective: fovy and aspect describe it) */
  symmetric: boolean;
  fovy: number;
  aspect: number;
}

/**
 * The picking ray through NDC (x, y): origin on the near plane, unit direction away from the eye
 * through it, tMax the distance from the near plane to the far plane along it (Infinity if infinite).
 */
export function frustumPickRay64(cam: FrustumCamera64, x: number, y: number): Ray64 {
  const F = cameraFrame(cam.eye, cam.target, cam.up);
  const px = cam.left + ((x + 1) / 2) * (cam.right - cam.left);
  const py = cam.bottom + ((y + 1) / 2) * (cam.top - cam.bottom);
  const pe = [px, py, -cam.near];
  const l = Math.hypot(pe[0], pe[1], pe[2]);
  const de = [pe[0] / l, pe[1] / l, pe[2] / l];
  const tMax = cam.far === Infinity ? Infinity : ((cam.far - cam.near) / cam.near) * l;
  const toWorld = (v: number[], w: number): number[] => [0, 1, 2].map((i) => F.right[i] * v[0] + F.up[i] * v[1] + F.back[i] * v[2] + w * cam.eye[i]);
  return { origin: toWorld(pe, 1), direction: toWorld(de, 0), tMax };
}

/**
 * A random perspective camera: eye and target in [−10, 10]³ (at least 0.1 apart, `up` at least
 * 0.1 rad off the view), near log-uniform in [0.01, 0.1], far log-uniform in [10^3, 10^6] or
 * infinite (half each), vertical field of view 0.2–2.5 rad, aspect 0.4–2.5; off-axis: the window's
 * centre shifted by up to its own half-size on each axis.
 */
export function randomFrustumCamera(rng: Rng, offAxis: boolean): FrustumCamera64 {
  const { eye, target, up } = randomView(rng);
  const near = Math.pow(10, rng.range(-2, -1));
  const far = rng.next() < 0.5 ? Infinity : Math.pow(10, rng.range(3, 6));
  const fovy = rng.range(0.2, 2.5), aspect = rng.range(0.4, 2.5);
  const hy = near * Math.tan(fovy / 2), hx = hy * aspect;
  const cx = offAxis ? rng.range(-1, 1) * hx : 0, cy = offAxis ? rng.range(-1, 1) * hy : 0;
  return { eye, target, up, left: cx - hx, right: cx + hx, bottom: cy - hy, top: cy + hy, near, far, symmetric: !offAxis, fovy, aspect };
}

/**
 * An adversarial off-axis camera: eye and target in [−10^3, 10^3]³, near log-uniform in
 * [10^-3, 1], far 10–10^8 near distances or infinite, a window 10^-2–10 near distances wide and
 * high whose centre sits up to 20 window sizes off the axis (a narrow view far to one side).
 */
export function randomNarrowOffAxisCamera(rng: Rng): FrustumCamera64 {
  for (;;) {
    const eye = rng.vec3(-1000, 1000), target = rng.vec3(-1000, 1000), up = rng.unitVec3();
    const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
    const fl = Math.hypot(f[0], f[1], f[2]);
    const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
    if (!(fl > 0.1 && sin > 0.1)) continue;
    const near = Math.pow(10, rng.range(-3, 0));
    const far = rng.next() < 0.5 ? Infinity : near * Math.pow(10, rng.range(1, 8));
    const hx = near * Math.pow(10, rng.range(-2, 1)), hy = near * Math.pow(10, rng.range(-2, 1));
    const cx = rng.range(-20, 20) * hx, cy = rng.range(-20, 20) * hy;
    return { eye, target, up, left: cx - hx, right: cx + hx, bottom: cy - hy, top: cy + hy, near, far, symmetric: false, fovy: 0, aspect: 0 };
  }
}
