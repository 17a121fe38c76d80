/**
 * coords: polar and spherical coordinates, and switching the handedness of points, vectors and
 * normals.
 *
 * Conventions: angles in radians. Polar (r, θ): θ from +X towards +Y. Spherical (r, θ, φ): the
 * polar angle θ ∈ [0, π] from +Z, the azimuth φ ∈ [−π, π] from +X towards +Y in the XY plane
 * (physics/pbrt convention; atan2's range: +π on the negative x axis, −π only when y < 0 is so
 * small that the angle rounds to it). Handedness is switched by mirroring z, S = diag(1, 1, −1).
 *
 * The cross product is a pseudovector: under the reflection S,
 * `S(a) × S(b) = −S(a × b)` (exactly, in floating point too). The cross-product formula is the
 * same in both systems; what a handedness switch changes is which way the result points in the
 * picture. Two consequences: a normal computed by a cross product must not be converted and then
 * recomputed without care, and converting a mesh's positions reverses its triangles' winding
 * (`triangleNormal(Sa, Sb, Sc) = −S·triangleNormal(a, b, c)`), so swap two indices of every
 * triangle to keep its front faces.
 *
 * @module raymath/coords
 */
import type { NumArray, ReadonlyNumArray } from './scalar.js';

/** Polar (r, θ) to Cartesian: `out = [r cos θ, r sin θ]` (a 2-element array). */
export function polarToCartesian<T extends NumArray>(out: T, r: number, theta: number): T {
  out[0] = r * Math.cos(theta);
  out[1] = r * Math.sin(theta);
  return out;
}

/**
 * Cartesian `p = [x, y]` to polar: `out = [r, θ]` with r = √(x² + y²) and θ = atan2(y, x) in
 * [−π, π] (+π on the negative x axis, either sign of zero). The origin (any signs of zero) gives
 * [0, 0].
 */
export function cartesianToPolar<T extends NumArray>(out: T, p: ReadonlyNumArray): T {
  const x = p[0], y = p[1];
  out[0] = Math.sqrt(x * x + y * y);
  // `+ 0` maps −0 to +0: atan2(0, −0) would be π
  out[1] = Math.atan2(y + 0, x + 0);
  return out;
}

/**
 * Spherical (r, θ, φ) to Cartesian: `out = r·(sin θ cos φ, sin θ sin φ, cos θ)`, θ from +Z and φ
 * from +X in the XY plane. With r = 1 this is the unit direction of (θ, φ).
 */
export function sphericalToCartesian<T extends NumArray>(out: T, r: number, theta: number, phi: number): T {
  const st = r * Math.sin(theta);
  out[0] = st * Math.cos(phi);
  out[1] = st * Math.sin(phi);
  out[2] = r * Math.cos(theta);
  return out;
}

/**
 * Cartesian `v = [x, y, z]` to spherical: `out = [r, θ, φ]`, r = |v|, θ = atan2(√(x² + y²), z) in
 * [0, π] and φ = atan2(y, x) in [−π, π]. The atan2 form keeps θ accurate near the poles, where
 * `acos(z / r)` loses half its digits. On the z axis φ = 0; the origin gives [0, 0, 0].
 */
export function cartesianToSpherical<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  const x = v[0], y = v[1], z = v[2];
  const rho2 = x * x + y * y;
  out[0] = Math.sqrt(rho2 + z * z);
  out[1] = Math.atan2(Math.sqrt(rho2), z + 0);
  out[2] = Math.atan2(y + 0, x + 0);
  return out;
}

/**
 * Switches the handedness of a point, vector or normal: `out = (x, y, −z)`, the reflection
 * S = diag(1, 1, −1) between a right-handed frame (OpenGL, glTF) and the left-handed frame with the
 * same x and y (Direct3D). Exact. Matrices convert as S·M·S (`switchHandednessMatrix`). Convert the
 * result of a cross product, not its inputs (it flips sign; docs/rotations.md).
 * @returns `out`
 */
export function switchHandedness<T extends NumArray>(out: T, v: ReadonlyNumArray): T {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = -v[2];
  return out;
}

/** {@link switchHandedness} for a point: `(x, y, −z)`. */
export const switchHandednessPoint = switchHandedness;

/** {@link switchHandedness} for a direction vector: `(x, y, −z)`. */
export const switchHandednessVector = switchHandedness;

/**
 * {@link switchHandedness} for a surface normal: `(x, y, −z)` (the inverse transpose of S is S).
 * A normal obtained as a cross product of converted edges points the other way (see the module
 * notes on pseudovectors): convert the normal itself.
 */
export const switchHandednessNormal = switchHandedness;

/**
 * Switches the handedness of a column-major 4×4 transform: `out = S·m·S`, S = diag(1, 1, −1, 1)
 * (`mat4.switchHandedness`). `transformPoint(switchHandednessMatrix(m), S·p) = S·transformPoint(m, p)`.
 */
export { switchHandedness as switchHandednessMatrix } from './mat4.js';
