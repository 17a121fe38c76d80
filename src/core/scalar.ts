/**
 * The numbers and arrays every module reads: the array-like types of inputs and outputs, the
 * tolerance of the `equals` functions, angle units and the float32 step up.
 *
 * raymath stores in `Float32Array` and computes in plain JS doubles: read float32,
 * compute in double, round once on store (docs/conventions.md).
 */

/**
 * A writable array-like of numbers: a `Float32Array` (what raymath's classes are), a `Float64Array`,
 * a plain `number[]`, or gl-matrix's `vec3`/`mat4`/`quat` types (whose `IndexedCollection` is this
 * same shape). Free functions are generic in it, `<T extends NumArray>(out: T, …): T`, so they return
 * the type they are given.
 */
export interface NumArray {
  [index: number]: number;
  /** The element count. */
  readonly length: number;
}

/** A read-only array-like of numbers. Every input parameter takes this, so gl-matrix arrays and plain arrays work. */
export type ReadonlyNumArray = Readonly<ArrayLike<number>>;

/**
 * Relative tolerance of the `equals` functions: |a − b| ≤ EPSILON · max(1, |a|, |b|),
 * the same rule as gl-matrix's `glMatrix.EPSILON`.
 */
export const EPSILON = 1e-6;

/** Approximate scalar equality with the relative-or-absolute tolerance of {@link EPSILON}. */
export function approxEquals(a: number, b: number, epsilon: number = EPSILON): boolean {
  const m = Math.abs(a) > Math.abs(b) ? Math.abs(a) : Math.abs(b);
  return Math.abs(a - b) <= epsilon * (m > 1 ? m : 1);
}

/** Degrees to radians. */
export function toRadians(degrees: number): number {
  return degrees * (Math.PI / 180);
}

/** Radians to degrees. */
export function toDegrees(radians: number): number {
  return radians * (180 / Math.PI);
}

const UP_F32 = /*@__PURE__*/ new Float32Array(1);
const UP_BITS = /*@__PURE__*/ new Uint32Array(UP_F32.buffer);

/**
 * The smallest float32 `≥ x` (the float32 after `fround(x)` when that rounded down): a true
 * next-float step, also below the normal range where a relative factor cannot move a subnormal.
 * `x` above the largest float32 gives Infinity; NaN gives NaN.
 */
export function float32Up(x: number): number {
  const f = Math.fround(x);
  if (!(f < x)) return f;
  if (f === 0) return 1.401298464324817e-45;
  UP_F32[0] = f;
  UP_BITS[0] += f > 0 ? 1 : -1;
  return UP_F32[0];
}
