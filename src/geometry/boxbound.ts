/**
 * The box-transform bodies shared by `aabb.transform`, `batch.transformBoxes` and
 * `AnimatedTransform.motionBounds` (an internal module: not in the package's exports), and the
 * outward rounding that keeps their float32 results conservative. Each bound takes the box as six
 * numbers and writes its minimum corner to `lo[loAt..loAt+2]` and its maximum to
 * `hi[hiAt..hiAt+2]`, so one serves `{ min, max }` boxes (`out.min, 0, out.max, 0`) and packed ones
 * (`out, i, out, i + 3`).
 *
 * Outward rounding (a float32 result is conservative). The bound is computed in double; its value
 * `v` on an axis differs from the exact value by at most `err` (bounded per method below). When the
 * destination is a `Float32Array`, the minimum is stored as `v − (err + W·|v| + TINY)` and the
 * maximum as `v + (…)`, where `W = 2^-24·(1 + 2^-20)`: round-to-nearest float32 moves a value `x` by
 * at most `2^-24·|x|` (half an ulp; at most `2^-150` absolute below the normal range, covered by
 * `TINY = 2^-149`), so the stored minimum is at most the exact one and the stored maximum at least
 * the exact one (the `2^-20` slack absorbs the rounding of the widening itself). A minimum above
 * the float32 range is stored as the largest float32 (not +∞), a maximum below it as its negative,
 * so a box beyond the range stays on the correct side. A `Float64Array` or plain-array destination
 * keeps the double result `v` unchanged. This padded bound serves boxes with an infinite side,
 * projective matrices and, in the affine case below, inputs that are not float32 values.
 *
 * The tightest conservative box (affine `m`, finite box, float32 destination). Each bound is
 * `S = t + Σ_j p_j` with `p_j` the smaller (or larger) of `m_ij·min_j`, `m_ij·max_j`; the stored
 * bound is `S` rounded to float32 downward (minimum) or upward (maximum): the smallest float32 box
 * that contains the exact image. The fast path rounds the double sum `v` to the nearest float32
 * `g` and compares `d = v − g` with the sum's error bound `err`: `d > err` puts `S` strictly between
 * `g` and the next float32 up, `d < −err` strictly between the one below and `g` (|d| is at most
 * half a float32 spacing); the step to a neighbour is `fround(g ± max(|g|·(2^-24 + 2^-27), 2^-149))`
 * (rounding to nearest from beyond the midpoint, short of the next one; Rump, Zimmermann, Boldo and
 * Melquiond, "Computing predecessor and successor in rounding to nearest", BIT 49, 2009). Any other
 * `d`, or a bound beyond the float32 range, takes {@link boundAffineTight}: a float32 × float32
 * product is exact in double, so `S` is a sum of four doubles, rewritten exactly by cascades of
 * TwoSum (Knuth, TAOCP vol. 2 §4.2.2) until its direction from a float32 is decided.
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';

// pbrt-v4 §6.8.1 / Higham §3.1: γ(n) = n·u / (1 − n·u), u = 2^-53.
const UNIT_ROUNDOFF = 1.1102230246251565e-16;
/**
 * Error factor of Arvo's per-axis sum `m·a + m·b + m·c + t` (3 products, 3 additions: at most 4
 * roundings on any path), relative to `Σ|terms|`: γ(5), one more than the count, for the rounding
 * of the bound's own evaluation.
 */
export const AFFINE_SUM_ERROR = (5 * UNIT_ROUNDOFF) / (1 - 5 * UNIT_ROUNDOFF);
/** Half a float32 ulp, relative (2^-24), with 2^-20 of slack for the widening's own rounding. */
export const FLOAT32_WIDEN = 2 ** -24 * (1 + 2 ** -20);
/** 2^-149, the smallest float32: covers round-to-nearest below the normal float32 range. */
export const FLOAT32_TINY = 1.401298464324817e-45;
/** The largest finite float32. */
export const FLOAT32_MAX = 3.4028234663852886e38;

/**
 * Stores the bound `[n, f]` of one axis with double error at most `err` into `lo[li]` and `hi[hi_]`:
 * rounded outward when `f32` (see the module comment), as computed otherwise.
 */
export function storeAxis(lo: NumArray, li: number, hi: NumArray, hj: number, n: number, f: number, err: number, f32: boolean): void {
  if (f32) {
    n -= err + FLOAT32_WIDEN * (n < 0 ? -n : n) + FLOAT32_TINY;
    f += err + FLOAT32_WIDEN * (f < 0 ? -f : f) + FLOAT32_TINY;
    n = n < FLOAT32_MAX ? n : FLOAT32_MAX;
    f = f > -FLOAT32_MAX ? f : -FLOAT32_MAX;
  }
  lo[li] = n;
  hi[hj] = f;
}

/*
 * The affine bound (Arvo 1990): per output axis the sum of the smaller and of the larger of
 * `m_ij·min_j`, `m_ij·max_j`, plus the translation; the same bound as the centre/extent form and,
 * because float addition is monotone, bit for bit the min/max over the eight corners computed in
 * double (in the order `m0·x + m4·y + m8·z + m12`). Its double error on an axis is at most
 * {@link AFFINE_SUM_ERROR}·`(Σ_j |m_ij|·(|min_j| + |max_j|) + |t_i|)`. Assumes a finite box and `m`.
 *
 * This body is written twice, in `aabb.transform` and in `batch.transformBoxes` (keep in sync with
 * both): written once here, as a function per box with a helper per axis, it made both several
 * times slower in the benchmark (family `aabb,batch`: the batch loop did not inline it and its
 * doubles were boxed). test/kernels/batch.test.ts ("batch.transformBoxes equals aabb.transform
 * exactly") and the fuzz (test/fuzz/geometry.fuzz.test.ts, "transformBoxes equals aabb.transform
 * per box for every out type") check that the two agree bit for bit.
 */
/**
 * A box with an infinite side: for an affine `m`, Arvo's sums with the terms of zero matrix
 * entries left out (a zero entry ignores that axis, however long, where `0·∞` would give NaN); for
 * a projective `m`, the infinite box. Rounded outward as the affine bound above.
 */
export function boundUnbounded(
  lo: NumArray, loAt: number, hi: NumArray, hiAt: number,
  x0: number, y0: number, z0: number, x1: number, y1: number, z1: number, m: ReadonlyNumArray, affine: boolean, f32: boolean,
): void {
  for (let r = 0; r < 3; r++) {
    let a0 = -Infinity, a1 = Infinity, s = 0;
    if (affine) {
      a0 = 0; a1 = 0;
      for (let c = 0; c < 3; c++) {
        const k = m[4 * c + r];
        if (k === 0) continue;
        const a = k * (c === 0 ? x0 : c === 1 ? y0 : z0), b = k * (c === 0 ? x1 : c === 1 ? y1 : z1);
        a0 += a < b ? a : b;
        a1 += a < b ? b : a;
        s += (a < 0 ? -a : a) + (b < 0 ? -b : b);
      }
      const t = m[12 + r];
      a0 += t;
      a1 += t;
      s += t < 0 ? -t : t;
    }
    // s is Infinity on an unbounded axis, where err does not matter (the side is ±∞ already)
    storeAxis(lo, loAt + r, hi, hiAt + r, a0, a1, s < Infinity ? AFFINE_SUM_ERROR * s : 0, f32);
  }
}

/**
 * The eight corners mapped by a projective `m` and divided by their w; the infinite box when the
 * box reaches `w = 0` (some corner has w ≤ 0 and some w ≥ 0: the image wraps through infinity).
 * With `f32`, each divided corner carries its double error: numerator `N` and `w` are 4-term sums
 * (errors ≤ γ(4)·S_N and γ(4)·S_w), so `|N/w − fl(N/w)| ≤ 2γ(5)·(S_N + |N/w|·S_w)/|w| + 2u·|N/w|`
 * whenever `|w| ≥ 2γ(5)·S_w`; a corner whose w is not that far from 0 (its sign is uncertain)
 * counts as reaching `w = 0`.
 */
export function boundCorners(
  lo: NumArray, loAt: number, hi: NumArray, hiAt: number,
  x0: number, y0: number, z0: number, x1: number, y1: number, z1: number, m: ReadonlyNumArray, f32: boolean,
): void {
  const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7];
  const m8 = m[8], m9 = m[9], m10 = m[10], m11 = m[11], m12 = m[12], m13 = m[13], m14 = m[14], m15 = m[15];
  const g = 2 * AFFINE_SUM_ERROR;
  let nx = Infinity, ny = Infinity, nz = Infinity, fx = -Infinity, fy = -Infinity, fz = -Infinity;
  let wLo = Infinity, wHi = -Infinity, ex = 0, ey = 0, ez = 0;
  for (let i = 0; i < 8; i++) {
    const x = i & 1 ? x1 : x0, y = i & 2 ? y1 : y0, z = i & 4 ? z1 : z0;
    const w = m3 * x + m7 * y + m11 * z + m15;
    const px = (m0 * x + m4 * y + m8 * z + m12) / w;
    const py = (m1 * x + m5 * y + m9 * z + m13) / w;
    const pz = (m2 * x + m6 * y + m10 * z + m14) / w;
    if (f32) {
      const ax = x < 0 ? -x : x, ay = y < 0 ? -y : y, az = z < 0 ? -z : z;
      const sw = Math.abs(m3) * ax + Math.abs(m7) * ay + Math.abs(m11) * az + Math.abs(m15);
      const aw = w < 0 ? -w : w;
      // an uncertain sign of w: treat the corner as on the eye plane
      const wc = aw >= g * sw ? w : 0;
      if (wc < wLo) wLo = wc;
      if (wc > wHi) wHi = wc;
      const qx = px < 0 ? -px : px, qy = py < 0 ? -py : py, qz = pz < 0 ? -pz : pz;
      ex = (g * (Math.abs(m0) * ax + Math.abs(m4) * ay + Math.abs(m8) * az + Math.abs(m12) + qx * sw)) / aw + 4 * UNIT_ROUNDOFF * qx;
      ey = (g * (Math.abs(m1) * ax + Math.abs(m5) * ay + Math.abs(m9) * az + Math.abs(m13) + qy * sw)) / aw + 4 * UNIT_ROUNDOFF * qy;
      ez = (g * (Math.abs(m2) * ax + Math.abs(m6) * ay + Math.abs(m10) * az + Math.abs(m14) + qz * sw)) / aw + 4 * UNIT_ROUNDOFF * qz;
    } else {
      if (w < wLo) wLo = w;
      if (w > wHi) wHi = w;
    }
    if (px - ex < nx) nx = px - ex;
    if (px + ex > fx) fx = px + ex;
    if (py - ey < ny) ny = py - ey;
    if (py + ey > fy) fy = py + ey;
    if (pz - ez < nz) nz = pz - ez;
    if (pz + ez > fz) fz = pz + ez;
  }
  if (!(wLo > 0 || wHi < 0)) {
    nx = ny = nz = -Infinity;
    fx = fy = fz = Infinity;
  }
  storeAxis(lo, loAt, hi, hiAt, nx, fx, 0, f32);
  storeAxis(lo, loAt + 1, hi, hiAt + 1, ny, fy, 0, f32);
  storeAxis(lo, loAt + 2, hi, hiAt + 2, nz, fz, 0, f32);
}

/** `2^-24 + 2^-27`: `fround(g ± |g|·F32_STEP)` is the float32 neighbour of a float32 `g` (module comment). */
export const F32_STEP = 2 ** -24 + 2 ** -27;

/**
 * The float32 next to the float32 `g` upward (`up`) or downward, for finite `g` (module comment).
 * Used by the cold path; the hot paths write it out.
 */
function stepF32(g: number, up: boolean): number {
  const w = F32_STEP * (g < 0 ? -g : g), s = w > FLOAT32_TINY ? w : FLOAT32_TINY;
  return Math.fround(up ? g + s : g - s);
}

/**
 * `a + b + c + d` computed exactly (doubles whose sums do not overflow) and rounded to float32
 * upward (`up`: the smallest float32 ≥ it, +Infinity above the range) or downward (the largest
 * float32 ≤ it, −Infinity below). TwoSum cascades rewrite the sum without changing its value until
 * the leading term approximates it to 2^-29 (then its nearest float32 `g` is the answer or a
 * neighbour), then until the sign of the sum minus `g` shows; each cascade shrinks the remainder's
 * magnitude by 2^-21 or more, so both loops end.
 */
// TwoSum: Knuth, TAOCP vol. 2 §4.2.2 (Theorem B); the cascade is Ogita, Rump and Oishi's VecSum (2005).
export function roundSum4(a: number, b: number, c: number, d: number, up: boolean): number {
  let s: number, z: number, p: number, q: number, r: number;
  for (;;) {
    s = a + b; z = s - a; p = a - (s - z) + (b - z);
    a = s; s = a + c; z = s - a; q = a - (s - z) + (c - z);
    a = s; s = a + d; z = s - a; r = a - (s - z) + (d - z);
    const e = (p < 0 ? -p : p) + (q < 0 ? -q : q) + (r < 0 ? -r : r);
    if (!(e > 2 ** -30 * (s < 0 ? -s : s))) break; // (a NaN input ends it too)
    a = s; b = p; c = q; d = r;
  }
  const g = Math.fround(s);
  // |sum − s| < 2^-29·|s|: beyond the float32 range when g is
  if (g === Infinity) return up ? g : FLOAT32_MAX;
  if (g === -Infinity) return up ? -FLOAT32_MAX : g;
  // the sign of sum − g = (s − g) + p + q + r, where s − g is exact (g within half a float32 spacing of s)
  a = s - g; b = p; c = q; d = r;
  for (;;) {
    s = a + b; z = s - a; p = a - (s - z) + (b - z);
    a = s; s = a + c; z = s - a; q = a - (s - z) + (c - z);
    a = s; s = a + d; z = s - a; r = a - (s - z) + (d - z);
    const e = (p < 0 ? -p : p) + (q < 0 ? -q : q) + (r < 0 ? -r : r);
    if (!(e !== 0 && (s < 0 ? -s : s) <= 2 * e)) break;
    a = s; b = p; c = q; d = r;
  }
  if (up) return s > 0 ? stepF32(g, true) : g;
  return s < 0 ? stepF32(g, false) : g;
}

/**
 * `a + b + c + d` (float32 × float32 products and a float32) rounded to float32 upward (`up`) or
 * downward, as {@link roundSum4}: one TwoSum cascade decides unless the sum lies within its
 * rounding errors of a float32, or beyond the float32 range.
 */
function tightSum(a: number, b: number, c: number, d: number, up: boolean): number {
  let s = a + b, z = s - a;
  const e1 = a - (s - z) + (b - z);
  const s2 = s + c;
  z = s2 - s;
  const e2 = s - (s2 - z) + (c - z);
  s = s2 + d; z = s - s2;
  const e3 = s2 - (s - z) + (d - z);
  const e = (e1 < 0 ? -e1 : e1) + (e2 < 0 ? -e2 : e2) + (e3 < 0 ? -e3 : e3);
  const g = Math.fround(s), r = s - g; // r exact (g within half a float32 spacing of s)
  if (!(g - g === 0 && (e === 0 || (r < 0 ? -r : r) > 2 * e))) return roundSum4(a, b, c, d, up);
  if (up ? !(r > 0) : !(r < 0)) return g;
  const w = F32_STEP * (g < 0 ? -g : g), st = w > FLOAT32_TINY ? w : FLOAT32_TINY;
  return Math.fround(up ? g + st : g - st);
}

/**
 * The cold path of the tightest affine bound (module comment) for a finite box and affine `m`,
 * the box read from `src[srcLo..srcLo+2]` (minimum) and `src2[srcHi..srcHi+2]` (maximum) before
 * anything is written (so it may be the destination): each bound's four terms summed exactly and
 * rounded outward to float32 when the box and `m[0..2, 4..6, 8..10, 12..14]` are float32 values
 * (their products are then exact); otherwise the padded bound. Writes float32 values.
 */
export function boundAffineTight(
  lo: NumArray, loAt: number, hi: NumArray, hiAt: number,
  src: ReadonlyNumArray, srcLo: number, src2: ReadonlyNumArray, srcHi: number, m: ReadonlyNumArray,
): void {
  const fr = Math.fround;
  const x0 = src[srcLo], y0 = src[srcLo + 1], z0 = src[srcLo + 2], x1 = src2[srcHi], y1 = src2[srcHi + 1], z1 = src2[srcHi + 2];
  let exact = (src instanceof Float32Array && src2 instanceof Float32Array) ||
    (fr(x0) === x0 && fr(y0) === y0 && fr(z0) === z0 && fr(x1) === x1 && fr(y1) === y1 && fr(z1) === z1);
  if (exact && !(m instanceof Float32Array)) for (let k = 0; k < 15 && exact; k++) if ((k & 3) !== 3 && fr(m[k]) !== m[k]) exact = false;
  for (let i = 0; i < 3; i++) {
    const kx = m[i], ky = m[4 + i], kz = m[8 + i], t = m[12 + i];
    let a = kx * x0, b = kx * x1;
    const nx = a < b ? a : b, fx = a < b ? b : a;
    a = ky * y0; b = ky * y1;
    const ny = a < b ? a : b, fy = a < b ? b : a;
    a = kz * z0; b = kz * z1;
    const nz = a < b ? a : b, fz = a < b ? b : a;
    if (exact) {
      lo[loAt + i] = tightSum(nx, ny, nz, t, false);
      hi[hiAt + i] = tightSum(fx, fy, fz, t, true);
    } else {
      const ax = x0 < 0 ? -x0 : x0, bx = x1 < 0 ? -x1 : x1, ay = y0 < 0 ? -y0 : y0, by = y1 < 0 ? -y1 : y1;
      const az = z0 < 0 ? -z0 : z0, bz = z1 < 0 ? -z1 : z1;
      const err = AFFINE_SUM_ERROR * (Math.abs(kx) * (ax + bx) + Math.abs(ky) * (ay + by) + Math.abs(kz) * (az + bz) + Math.abs(t)) + FLOAT32_TINY;
      storeAxis(lo, loAt + i, hi, hiAt + i, nx + ny + nz + t, fx + fy + fz + t, err, true);
    }
  }
}
