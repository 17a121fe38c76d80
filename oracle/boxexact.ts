/**
 * Exact containment of a transformed box, and an exact ray test against an exactly known box.
 * Independent of src. Every double is an integer times 2^-S for a common S (1100 covers every
 * double; each query uses the least S its inputs need), so sums of products are exact BigInt
 * integers at scale 2^(2S); divided corners of a projective matrix are compared by
 * cross-multiplying with the exact w, never rounded.
 */
import { split } from './exact.js';

let S = 1100n;

/** The least S for which x · 2^S is an integer (0 for integers, ±Infinity and 0). */
function shiftNeeded(x: number): number {
  if (!Number.isFinite(x) || x === 0) return 0;
  let [mant, exp] = split(x);
  if (mant < 0n) mant = -mant;
  while ((mant & 1n) === 0n) { mant >>= 1n; exp++; }
  return exp < 0 ? -exp : 0;
}

/** Sets the common scale to cover every value given. */
function useScaleFor(...lists: ArrayLike<number>[]): void {
  let s = 0;
  for (const l of lists) for (let i = 0; i < l.length; i++) s = Math.max(s, shiftNeeded(l[i]));
  S = BigInt(s);
}

/** x · 2^S as an exact BigInt (x finite). */
export function scaled(x: number): bigint {
  if (!Number.isFinite(x)) throw new RangeError(`scaled(): ${x} is not finite`);
  if (x === 0) return 0n;
  const [mant, exp] = split(x);
  const m = mant < 0n ? -mant : mant;
  const sh = BigInt(exp) + S;
  const v = sh >= 0n ? m << sh : m >> -sh;
  return mant < 0n ? -v : v;
}

interface BoxIn {
  min: ArrayLike<number>;
  max: ArrayLike<number>;
}

/** Exact m·(x, y, z, 1) at scale 2^(2S): [X, Y, Z, W]. */
function corner(_m: ArrayLike<number>, x: bigint, y: bigint, z: bigint, M: bigint[]): bigint[] {
  const one = 1n << S;
  const r: bigint[] = [];
  for (let k = 0; k < 4; k++) r.push(M[k] * x + M[4 + k] * y + M[8 + k] * z + M[12 + k] * one);
  return r;
}

export interface ContainmentResult {
  /** The exact image reaches w = 0 (unbounded): the stored box must then be unbounded there. */
  unbounded: boolean;
  /** Axes (0..2 for min, 3..5 for max) where the stored box fails to contain the exact image. */
  failures: number[];
  /** The exact image's bounding box at scale 2^(2·scale) (affine images). */
  exactMin?: bigint[];
  exactMax?: bigint[];
  /** The S of that scale. */
  scale?: bigint;
}

/**
 * Whether `stored` contains the exact image of `box` under `m` (the eight corners mapped exactly
 * and, for a projective `m`, divided exactly by their w). Box and `m` finite.
 */
export function checkContainment(stored: BoxIn, box: BoxIn, m: ArrayLike<number>): ContainmentResult {
  useScaleFor(m, box.min, box.max, stored.min, stored.max);
  const M = Array.from({ length: 16 }, (_, i) => scaled(m[i]));
  const lo = [0, 1, 2].map((k) => scaled(box.min[k])), hi = [0, 1, 2].map((k) => scaled(box.max[k]));
  const cs: bigint[][] = [];
  let pos = 0, neg = 0;
  for (let i = 0; i < 8; i++) {
    const c = corner(m, i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2], M);
    if (c[3] > 0n) pos++;
    if (c[3] < 0n) neg++;
    cs.push(c);
  }
  const failures: number[] = [];
  if (!(pos === 8 || neg === 8)) {
    for (let k = 0; k < 3; k++) {
      if (stored.min[k] !== -Infinity) failures.push(k);
      if (stored.max[k] !== Infinity) failures.push(3 + k);
    }
    return { unbounded: true, failures };
  }
  const exactMin: bigint[] = [], exactMax: bigint[] = [];
  for (let k = 0; k < 3; k++) {
    const sMin = stored.min[k], sMax = stored.max[k];
    // stored ≤ X/W ⟺ stored·W ≤ X when W > 0 (reversed when W < 0); ±Infinity decide by sign
    for (const c of cs) {
      const W = c[3], X = c[k];
      const sgn = W > 0n ? 1n : -1n;
      if (sMin !== -Infinity) {
        if (sMin === Infinity || (scaled(sMin) * W - X * (1n << S)) * sgn > 0n) { failures.push(k); break; }
      }
    }
    for (const c of cs) {
      const W = c[3], X = c[k];
      const sgn = W > 0n ? 1n : -1n;
      if (sMax !== Infinity) {
        if (sMax === -Infinity || (scaled(sMax) * W - X * (1n << S)) * sgn < 0n) { failures.push(3 + k); break; }
      }
    }
    if (pos === 8 && cs.every((c) => c[3] === cs[0][3])) {
      // affine (common w): the exact bound at scale 2^(2S)·w
      let a = cs[0][k], b = cs[0][k];
      for (const c of cs) {
        if (c[k] < a) a = c[k];
        if (c[k] > b) b = c[k];
      }
      exactMin.push(a);
      exactMax.push(b);
    }
  }
  return exactMin.length === 3 ? { unbounded: false, failures, exactMin, exactMax, scale: S } : { unbounded: false, failures };
}

/**
 * Exact ray test against a box given at scale 2^(2S) with a common positive w of 2^(2S) (an
 * affine image from {@link checkContainment}): some t in [0, tMax] puts origin + t·direction in
 * the closed box. Ray fields finite except tMax (may be Infinity).
 */
export function exactRayHitsScaledBox(min: bigint[], max: bigint[], scale: bigint, origin: ArrayLike<number>,
  direction: ArrayLike<number>, tMax: number): boolean {
  // bring the box to a scale that also covers the ray
  useScaleFor(origin, direction, [tMax]);
  if (S < scale) S = scale;
  const up = 2n * (S - scale);
  min = min.map((v) => v << up);
  max = max.map((v) => v << up);
  // t bounds as fractions n/d, d > 0
  let n0 = 0n, d0 = 1n;
  let n1: bigint | null = null, d1 = 1n;
  if (tMax !== Infinity) {
    n1 = scaled(tMax);
    d1 = 1n << S;
  }
  for (let k = 0; k < 3; k++) {
    const O = scaled(origin[k]) << S, D = scaled(direction[k]) << S;
    const N = min[k] - O, F = max[k] - O; // plane − origin at scale 2^(2S)
    if (D === 0n) {
      if (N > 0n || F < 0n) return false;
      continue;
    }
    let nn: bigint, nd: bigint, fn: bigint, fd: bigint;
    if (D > 0n) { nn = N; nd = D; fn = F; fd = D; }
    else { nn = -F; nd = -D; fn = -N; fd = -D; }
    if (n0 * nd < nn * d0) { n0 = nn; d0 = nd; }
    if (n1 === null || fn * d1 < n1 * fd) { n1 = fn; d1 = fd; }
  }
  return n1 === null || n0 * d1 <= n1 * d0;
}

/** The double nearest an integer at scale 2^(2·scale) (for aiming rays). */
export function unscale2(v: bigint, scale: bigint): number {
  const S = scale;
  const neg = v < 0n;
  let a = neg ? -v : v;
  const bits = a.toString(2).length;
  let shift = 2n * S;
  if (bits > 60) {
    const drop = BigInt(bits - 60);
    a >>= drop;
    shift -= drop;
  }
  const r = Number(a) * Math.pow(2, -Number(shift) / 2) * Math.pow(2, -Number(shift) / 2);
  return neg ? -r : r;
}

/**
 * The sign (−1, 0, 1) of `v − n / 2^(2·scale)` for a double `v` (±Infinity allowed) and the exact
 * rational `n / 2^(2·scale)` (as {@link checkContainment}'s `exactMin`/`exactMax` with its `scale`).
 */
export function compareToScaled(v: number, n: bigint, scale: bigint): number {
  if (v === Infinity) return 1;
  if (v === -Infinity) return -1;
  if (v === 0) return n > 0n ? -1 : n < 0n ? 1 : 0;
  // v = mant · 2^exp exactly
  const [mant, exp] = split(v);
  // compare mant · 2^(exp + 2·scale) with n
  const sh = BigInt(exp) + 2n * scale;
  const a = sh >= 0n ? mant << sh : mant, b = sh >= 0n ? n : n << -sh;
  return a > b ? 1 : a < b ? -1 : 0;
}

/** The sign (−1, 0, 1) of `v − X/W` for a double `v` (±Infinity allowed) and integers X, W ≠ 0. */
function compareToRatio(v: number, X: bigint, W: bigint): number {
  if (W < 0n) { X = -X; W = -W; }
  if (v === Infinity) return 1;
  if (v === -Infinity) return -1;
  if (v === 0) return X > 0n ? -1 : X < 0n ? 1 : 0;
  const [mant, e] = split(v);
  const exp = BigInt(e);
  // v·W vs X: mant·W·2^exp vs X
  const a = exp >= 0n ? (mant * W) << exp : mant * W, b = exp >= 0n ? X : X << -exp;
  return a > b ? 1 : a < b ? -1 : 0;
}

const bitLength = (x: bigint): number => (x < 0n ? -x : x).toString(2).length;

/** The largest float32 ≤ X/W (`up` false) or the smallest ≥ it (±Infinity beyond the range). */
function directedF32(X: bigint, W: bigint, up: boolean): number {
  if (W < 0n) { X = -X; W = -W; }
  let v = 0;
  if (X !== 0n) {
    // a double near X/W from a 64-bit quotient
    const k = 64 - (bitLength(X) - bitLength(W));
    const q = k >= 0 ? (X << BigInt(k)) / W : X / (W << BigInt(-k));
    v = Math.fround(Number(q) * 2 ** Math.trunc(-k / 2) * 2 ** (-k - Math.trunc(-k / 2)));
  }
  if (up) {
    while (compareToRatio(v, X, W) < 0) v = nextUp32(v);
    while (v !== -Infinity && compareToRatio(nextDown32(v), X, W) >= 0) v = nextDown32(v);
  } else {
    while (compareToRatio(v, X, W) > 0) v = nextDown32(v);
    while (v !== Infinity && compareToRatio(nextUp32(v), X, W) <= 0) v = nextUp32(v);
  }
  return v;
}

const f32b = new Float32Array(1), i32b = new Int32Array(f32b.buffer);
function nextUp32(x: number): number {
  if (x === Infinity) return x;
  if (x === 0) return 1.401298464324817e-45;
  f32b[0] = x;
  i32b[0] += x > 0 ? 1 : -1;
  return f32b[0];
}
const nextDown32 = (x: number): number => -nextUp32(-x);

/**
 * The smallest float32 box containing the exact image of `box` under `m` (box and `m` finite): the
 * eight corners mapped exactly, each divided exactly by its w and rounded outward to float32 (the
 * minimum down, the maximum up); the infinite box when the corners' w do not share a strict sign.
 */
export function tightestBox(box: BoxIn, m: ArrayLike<number>): { min: number[]; max: number[] } {
  useScaleFor(m, box.min, box.max);
  const M = Array.from({ length: 16 }, (_, i) => scaled(m[i]));
  const lo = [0, 1, 2].map((k) => scaled(box.min[k])), hi = [0, 1, 2].map((k) => scaled(box.max[k]));
  const cs: bigint[][] = [];
  for (let i = 0; i < 8; i++) cs.push(corner(m, i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2], M));
  if (!(cs.every((c) => c[3] > 0n) || cs.every((c) => c[3] < 0n))) return { min: [-Infinity, -Infinity, -Infinity], max: [Infinity, Infinity, Infinity] };
  const min: number[] = [], max: number[] = [];
  for (let k = 0; k < 3; k++) {
    // the extreme corner exactly (cross-multiplied), then one directed rounding
    let a = cs[0], b = cs[0];
    // (every w has the sign of the others: X/W < X'/W' ⟺ X·W' < X'·W when W·W' > 0)
    for (const c of cs) {
      if (c[k] * a[3] < a[k] * c[3]) a = c;
      if (c[k] * b[3] > b[k] * c[3]) b = c;
    }
    min.push(directedF32(a[k], a[3], false));
    max.push(directedF32(b[k], b[3], true));
  }
  return { min, max };
}
