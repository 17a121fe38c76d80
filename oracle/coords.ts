/**
 * Float64 references for polar and spherical coordinates, written from formulas other than the
 * ones src uses (half-angle and chord forms). Independent of src.
 */

/** Azimuth of (x, y) in (−π, π] by the half-angle formula φ = 2·atan(y / (ρ + x)); 0 at the origin. */
export function azimuthOracle(x: number, y: number): number {
  const rho = Math.hypot(x, y);
  if (rho === 0) return 0;
  if (y === 0) return x < 0 ? Math.PI : 0;
  // on the left half-plane use the conjugate form to avoid ρ + x cancelling
  return x >= 0 ? 2 * Math.atan(y / (rho + x)) : 2 * Math.atan((rho - x) / y);
}

/** Polar angle θ ∈ [0, π] from +Z by the chord formula 2·atan2(|v̂ − ẑ|, |v̂ + ẑ|); 0 at the origin. */
export function polarAngleOracle(x: number, y: number, z: number): number {
  const r = Math.hypot(x, y, z);
  if (r === 0) return 0;
  const [a, b, c] = [x / r, y / r, z / r];
  return 2 * Math.atan2(Math.hypot(a, b, c - 1), Math.hypot(a, b, c + 1));
}

/** [r, θ, φ] of (x, y, z). */
export function sphericalOracle(v: ArrayLike<number>): number[] {
  return [Math.hypot(v[0], v[1], v[2]), polarAngleOracle(v[0], v[1], v[2]), azimuthOracle(v[0], v[1])];
}

/** [r, θ] of (x, y). */
export function polarOracle(p: ArrayLike<number>): number[] {
  return [Math.hypot(p[0], p[1]), azimuthOracle(p[0], p[1])];
}

/** Difference of two angles on the circle, in [0, π]. */
export function angleDiff(a: number, b: number): number {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return d > Math.PI ? 2 * Math.PI - d : d;
}
