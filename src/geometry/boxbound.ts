/**
 * The box-transform bodies shared by `aabb.transform`, `batch.transformBoxes`, `simd.transformBoxes`
 * and `AnimatedTransform.motionBounds` (an internal module: not in the package's exports), and the
 * outward rounding that keeps their float32 results conservative ("conservative results",
 * docs/conventions.md). Each bound writes its minimum corner to `lo[loAt..loAt+2]` and its maximum to
 * `hi[hiAt..hiAt+2]`, so one serves `{ min, max }` boxes (`out.min, 0, out.max, 0`) and packed ones
 * (`out, i, out, i + 3`). Into a `Float32Array` a bound is rounded outward (a minimum above the float32
 * range is stored as the largest float32, not +∞); a `Float64Array` or plain array keeps the double
 * bound. The argument for each bound (Arvo's sums, the tightest float32 box, the padded rounding, the
 * projective corners): docs/box-bounds.md.
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';

// pbrt-v4 §6.8.1 / Higham §3.1: γ(n) = n·u / (1 − n·u), u = 2^-53.
const UNIT_ROUNDOFF = 1.1102230246251565e-16;
/**
 * Error factor γ(5) of Arvo's per-axis sum `m·a + m·b + m·c + t`, relative to `Σ|terms|` (at most four
 * roundings on any path, and one for the bound's own evaluation; docs/box-bounds.md).
 */
export const AFFINE_SUM_ERROR = (5 * UNIT_ROUNDOFF) / (1 - 5 * UNIT_ROUNDOFF);
/** Half a float32 ulp, relative (2^-24), with 2^-20 of slack for the widening's own rounding. */
export const FLOAT32_WIDEN = 2 ** -24 * (1 + 2 ** -20);
/** 2^-149, the smallest float32: covers round-to-nearest below the normal float32 range. */
export const FLOAT32_TINY = 1.401298464324817e-45;
/** The largest finite float32. */
export const FLOAT32_MAX = 3.4028234663852886e38;

/**
 * Stores the bound `[n, f]` of one axis, whose double error is at most `err`, into `lo[li]` and
 * `hi[hj]`: with `f32`, widened outward by `err` and the float32 rounding and kept on its side of the
 * float32 range (docs/box-bounds.md, "The padded outward rounding"); otherwise as computed.
 */
// 8 positional parameters: a record measured slower here (bench family aabb)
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
 * The affine bound (Arvo 1990) of a finite box is not a function here: its fast path is written out in
 * `aabb.transform`, `batch.transformBoxes` and simd.wat's `transformBoxes` (keep in sync; why, and the
 * tests that check them bit for bit: docs/box-bounds.md). Its error bound is AFFINE_SUM_ERROR above.
 */
/**
 * The box argument of {@link boundUnbounded}, {@link boundCorners} and {@link boundAffineTight}, written
 * by the caller just before the call: `[x0, y0, z0, x1, y1, z1]`, the minimum corner at offset
 * {@link BOX_MIN}, the maximum at {@link BOX_MAX}. A scratch record (the box as six positional numbers
 * made 9 to 13 parameters), read whole before anything is written, so the destination may be the box.
 */
export const BOX_IN = /*@__PURE__*/ new Float64Array(6);
/** Offset of the minimum corner in {@link BOX_IN}. */
export const BOX_MIN = 0;
/** Offset of the maximum corner in {@link BOX_IN}. */
export const BOX_MAX = 3;

/**
 * The bound of the box in {@link BOX_IN}, which has an infinite side: for an affine `m`, Arvo's sums
 * with the terms of zero matrix entries left out (a zero entry ignores that axis, however long, where
 * `0·∞` would give NaN), rounded outward when `f32`; for a projective `m`, the infinite box.
 */
export function boundUnbounded(lo: NumArray, loAt: number, hi: NumArray, hiAt: number, m: ReadonlyNumArray, affine: boolean, f32: boolean): void {
  const b = BOX_IN;
  const x0 = b[BOX_MIN], y0 = b[BOX_MIN + 1], z0 = b[BOX_MIN + 2], x1 = b[BOX_MAX], y1 = b[BOX_MAX + 1], z1 = b[BOX_MAX + 2];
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
 * The bound of the finite box in {@link BOX_IN} under a projective `m`: the hull of its eight
 * corners divided by their `w`, or the infinite box when the box reaches `w = 0` (some corner has
 * `w ≤ 0` and some `w ≥ 0`). With `f32`, each divided corner is widened by its double error and a
 * corner whose `w` has an uncertain sign counts as reaching `w = 0` (docs/box-bounds.md, "Projective
 * matrices").
 */
export function boundCorners(lo: NumArray, loAt: number, hi: NumArray, hiAt: number, m: ReadonlyNumArray, f32: boolean): void {
  const b = BOX_IN;
  const x0 = b[BOX_MIN], y0 = b[BOX_MIN + 1], z0 = b[BOX_MIN + 2], x1 = b[BOX_MAX], y1 = b[BOX_MAX + 1], z1 = b[BOX_MAX + 2];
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

/** `2^-24 + 2^-27`: `fround(g ± |g|·F32_STEP)` is the float32 neighbour of a float32 `g` (docs/box-bounds.md). */
export const F32_STEP = 2 ** -24 + 2 ** -27;

/**
 * The float32 next to the float32 `g` upward (`up`) or downward, for finite `g` (Rump, Zimmermann,
 * Boldo, Melquiond, BIT 49, 2009). Used by the cold path; the hot paths write it out.
 */
function stepF32(g: number, up: boolean): number {
  const w = F32_STEP * (g < 0 ? -g : g), s = w > FLOAT32_TINY ? w : FLOAT32_TINY;
  return Math.fround(up ? g + s : g - s);
}

/**
 * `a + b + c + d` computed exactly (doubles whose sums do not overflow) and rounded to float32
 * upward (`up`: the smallest float32 ≥ it, +Infinity above the range) or downward (the largest
 * float32 ≤ it, −Infinity below), by TwoSum cascades that end (docs/box-bounds.md).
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
 * The cold path of the tightest affine bound for the finite box in {@link BOX_IN} and an affine `m`:
 * each bound's four terms summed exactly and rounded outward to float32 when the box and `m`'s affine
 * entries are float32 values; otherwise the padded bound. Writes float32 values (docs/box-bounds.md).
 */
export function boundAffineTight(lo: NumArray, loAt: number, hi: NumArray, hiAt: number, m: ReadonlyNumArray): void {
  const fr = Math.fround, box = BOX_IN;
  const x0 = box[BOX_MIN], y0 = box[BOX_MIN + 1], z0 = box[BOX_MIN + 2], x1 = box[BOX_MAX], y1 = box[BOX_MAX + 1], z1 = box[BOX_MAX + 2];
  let exact = fr(x0) === x0 && fr(y0) === y0 && fr(z0) === z0 && fr(x1) === x1 && fr(y1) === y1 && fr(z1) === z1;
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
