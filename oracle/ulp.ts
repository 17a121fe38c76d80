/**
 * Float32 ulp measurements. Independent of src.
 */

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);

/** The spacing of float32 numbers at |x| (ulp(x)); for 0 and denormals, the smallest denormal. */
export function ulpF32(x: number): number {
  const a = Math.abs(Math.fround(x));
  if (!Number.isFinite(a)) return Infinity;
  if (a < 1.1754943508222875e-38) return 1.401298464324817e-45;
  // exponent of a: ulp = 2^(e - 23)
  f32[0] = a;
  const e = ((u32[0] >>> 23) & 0xff) - 127;
  return Math.pow(2, e - 23);
}

/**
 * Error of a float32 result `got` against an exact (or double) reference `want`, in float32 ulps of
 * the reference. NaN anywhere gives Infinity, so a NaN always fails a bound.
 */
export function ulpError(got: number, want: number): number {
  if (Number.isNaN(got) || Number.isNaN(want)) return Infinity;
  if (got === want) return 0;
  return Math.abs(got - want) / ulpF32(want);
}

/**
 * Error of component `got[i]` in ulps of the result's magnitude: |got − want| / ulp(max_j |want_j|).
 * This is the metric for vector results whose small components come from cancellation.
 */
export function ulpErrorOfMagnitude(got: ArrayLike<number>, want: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < want.length; i++) m = Math.max(m, Math.abs(want[i]));
  const u = ulpF32(m);
  let worst = 0;
  for (let i = 0; i < want.length; i++) {
    if (Number.isNaN(got[i]) || Number.isNaN(want[i])) return Infinity;
    if (got[i] === want[i]) continue;
    worst = Math.max(worst, Math.abs(got[i] - want[i]) / u);
  }
  return worst;
}

/** Per-component error in ulps of each component's own reference value (the strict metric). */
export function ulpErrorPerComponent(got: ArrayLike<number>, want: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < want.length; i++) worst = Math.max(worst, ulpError(got[i], want[i]));
  return worst;
}

/** Round to float32. */
export const f32round = Math.fround;

const i32 = new Int32Array(f32.buffer);

/**
 * The next float32 above the float32 `x` (±0 → 2^-149, −Infinity → −3.4028234663852886e38,
 * the largest float32 → Infinity; Infinity and NaN unchanged), by its bit pattern.
 */
export function nextUpF32(x: number): number {
  if (Number.isNaN(x) || x === Infinity) return x;
  if (x === 0) return 1.401298464324817e-45;
  f32[0] = x;
  i32[0] += x > 0 ? 1 : -1;
  return f32[0];
}

/** The next float32 below the float32 `x` (the mirror of {@link nextUpF32}). */
export function nextDownF32(x: number): number {
  return -nextUpF32(-x);
}

/** Float32 values from float32 `a` up to float32 `b` (negative when `b < a`; ±0 are one value; ±Infinity one past the largest). */
export function f32Steps(a: number, b: number): number {
  const ord = (x: number): number => {
    f32[0] = x;
    const i = i32[0];
    return i < 0 ? -(i & 0x7fffffff) : i;
  };
  return ord(b) - ord(a);
}
