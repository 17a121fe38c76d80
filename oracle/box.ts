/**
 * Float64 box references: the eight-corner box transform (the chapter's method, with the
 * w-divide), point transforms, and generators of affine, mirrored and perspective matrices.
 * Written from the formulas, independent of src. Matrices are column-major 4×4.
 */
import { Rng } from './rng.js';

export interface Box64 {
  min: number[];
  max: number[];
  /** A corner has w ≤ 0 while another has w ≥ 0: the image is unbounded. */
  unbounded: boolean;
  empty: boolean;
}

/** m·(x, y, z, 1) in double, evaluated as m0·x + m4·y + m8·z + m12 (left to right), then / w. */
export function transformPoint64(m: ArrayLike<number>, x: number, y: number, z: number): { p: number[]; w: number } {
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const p = [
    m[0] * x + m[4] * y + m[8] * z + m[12],
    m[1] * x + m[5] * y + m[9] * z + m[13],
    m[2] * x + m[6] * y + m[10] * z + m[14],
  ];
  return { p: w === 1 ? p : p.map((v) => v / w), w };
}

/**
 * The box around the eight transformed corners of `box` (min/max per axis in double). For a
 * projective matrix the box is unbounded when the corners' w do not all share one strict sign
 * (the image of the box then contains points at infinity).
 */
export function transformBox8(box: { min: ArrayLike<number>; max: ArrayLike<number> }, m: ArrayLike<number>): Box64 {
  const empty = box.min[0] > box.max[0] || box.min[1] > box.max[1] || box.min[2] > box.max[2];
  if (empty) return { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity], unbounded: false, empty };
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  let pos = 0, neg = 0;
  for (let i = 0; i < 8; i++) {
    const x = i & 1 ? box.max[0] : box.min[0];
    const y = i & 2 ? box.max[1] : box.min[1];
    const z = i & 4 ? box.max[2] : box.min[2];
    const { p, w } = transformPoint64(m, x, y, z);
    if (w > 0) pos++;
    if (w < 0) neg++;
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], p[k]);
      max[k] = Math.max(max[k], p[k]);
    }
  }
  return { min, max, unbounded: !(pos === 8 || neg === 8), empty };
}

/**
 * A float32 column-major affine matrix T·R·S: random unit-quaternion rotation, scale in ±[0.1, 10]
 * (negative = mirror when `mirror`), translation in [−20, 20].
 */
export function randomAffine(rng: Rng, mirror = false): Float32Array {
  const [x, y, z, w] = rng.quat();
  const s = [0, 1, 2].map(() => Math.pow(10, rng.range(-1, 1)) * (mirror && rng.next() < 0.5 ? -1 : 1));
  if (mirror && s[0] > 0 && s[1] > 0 && s[2] > 0) s[rng.int(3)] *= -1;
  // rotation matrix of a unit quaternion (columns)
  const r = [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y),
  ];
  const m = new Float32Array(16);
  for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) m[4 * c + k] = r[3 * c + k] * s[c];
  m[12] = rng.range(-20, 20);
  m[13] = rng.range(-20, 20);
  m[14] = rng.range(-20, 20);
  m[15] = 1;
  return m;
}

/** Column-major product a·b in double (rounded to float32 on return). */
export function multiply64(a: ArrayLike<number>, b: ArrayLike<number>): Float32Array {
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
  return out;
}

/** OpenGL perspective projection (clip z in [−1, 1]), column-major, float32. */
export function perspective64(fovY: number, aspect: number, near: number, far: number): Float32Array {
  const f = 1 / Math.tan(fovY / 2);
  const m = new Float32Array(16);
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1;
  m[14] = (2 * far * near) / (near - far);
  return m;
}

/** A random perspective · affine view matrix (a projective matrix). */
export function randomProjective(rng: Rng): Float32Array {
  const p = perspective64(rng.range(0.3, 2), rng.range(0.5, 2), rng.range(0.01, 1), rng.range(50, 500));
  return multiply64(p, randomAffine(rng, rng.next() < 0.3));
}

/** ±2^e·(1 + f), e uniform in [lo, hi], rounded to float32 (subnormal or ±0 below 2^-149). */
function f32Across(rng: Rng, lo: number, hi: number): number {
  const v = Math.fround(Math.pow(2, rng.range(lo, hi)) * (1 + rng.next()));
  return rng.next() < 0.5 ? -v : v;
}

/** A float32 box with corners drawn by `draw` (sorted per axis; sometimes a point). */
function boxFrom(rng: Rng, draw: () => number): { min: Float32Array; max: Float32Array } {
  const min = new Float32Array(3), max = new Float32Array(3);
  for (let k = 0; k < 3; k++) {
    const a = draw(), b = rng.next() < 0.1 ? a : draw();
    min[k] = a < b ? a : b;
    max[k] = a < b ? b : a;
  }
  return { min, max };
}

export interface TightCase {
  regime: string;
  box: { min: Float32Array; max: Float32Array };
  m: Float32Array;
}

/** An affine float32 matrix with linear entries and translation drawn by `draw` (some zeros). */
function affineFrom(rng: Rng, draw: () => number, zeros = 0.15): Float32Array {
  const m = new Float32Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = rng.next() < zeros ? 0 : draw();
  m[15] = 1;
  return m;
}

/**
 * Float32 boxes and affine float32 matrices for the tightest-box tests, `n` in all, a ninth
 * in each regime: rotations·scales of ordinary boxes; magnitudes 2^±60; the whole float32 range
 * (bounds beyond it, subnormal products); subnormal boxes and translations; cancellation (the
 * translation the negated float32 nearest the sum of one bound's terms, so that bound is
 * near 0 from terms up to 2^40 times larger); bounds within a rounding of ±2^k; bounds within
 * 2^-50 of a float32; a large term absorbing a small one, then cancelled; exact maps (signed
 * axis permutations, powers of 2,
 * integer translations) of boxes with few significant bits.
 */
export function tightBoxCases(seed: number, n: number): TightCase[] {
  const rng = new Rng(seed);
  const out: TightCase[] = [];
  const regimes = ['rotation·scale', 'magnitudes 2^±60', 'whole float32 range', 'subnormal', 'cancellation', 'near ±2^k', 'within 2^-50 of a float32',
    'absorbed then cancelled', 'exact maps'];
  for (let i = 0; i < n; i++) {
    const regime = regimes[i % regimes.length];
    let box: { min: Float32Array; max: Float32Array }, m: Float32Array;
    if (regime === 'rotation·scale') {
      m = randomAffine(rng, rng.next() < 0.3);
      box = boxFrom(rng, () => Math.fround(rng.range(-100, 100)));
    } else if (regime === 'magnitudes 2^±60') {
      m = affineFrom(rng, () => f32Across(rng, -60, 60));
      box = boxFrom(rng, () => f32Across(rng, -60, 60));
    } else if (regime === 'whole float32 range') {
      m = affineFrom(rng, () => f32Across(rng, -152, 126.5));
      box = boxFrom(rng, () => f32Across(rng, -152, 126.5));
    } else if (regime === 'subnormal') {
      m = affineFrom(rng, () => (rng.next() < 0.5 ? f32Across(rng, -3, 3) : f32Across(rng, -150, -126)));
      box = boxFrom(rng, () => Math.fround((rng.int(2001) - 1000) * 2 ** -149));
    } else if (regime === 'cancellation') {
      m = affineFrom(rng, () => f32Across(rng, -20, 20), 0.05);
      box = boxFrom(rng, () => f32Across(rng, -20, 20));
      for (let r = 0; r < 3; r++) {
        // the larger (or smaller) term per column, summed in double, negated into the translation
        let s = 0;
        const useMax = rng.next() < 0.5;
        for (let c = 0; c < 3; c++) {
          const a = m[4 * c + r] * box.min[c], b = m[4 * c + r] * box.max[c];
          s += useMax ? Math.max(a, b) : Math.min(a, b);
        }
        m[12 + r] = -Math.fround(s);
      }
    } else if (regime === 'near ±2^k') {
      // a bound straddling a power of 2 (where the float32 spacing changes): the translation brings
      // one bound's double sum of terms to within a float32 rounding of ±2^k
      m = randomAffine(rng, rng.next() < 0.3);
      box = boxFrom(rng, () => Math.fround(rng.range(-100, 100)));
      for (let r = 0; r < 3; r++) {
        let s = 0;
        const useMax = rng.next() < 0.5;
        for (let c = 0; c < 3; c++) {
          const a = m[4 * c + r] * box.min[c], b = m[4 * c + r] * box.max[c];
          s += useMax ? Math.max(a, b) : Math.min(a, b);
        }
        m[12 + r] = Math.fround((rng.next() < 0.5 ? -1 : 1) * 2 ** (rng.int(20) - 5) - s);
      }
    } else if (regime === 'within 2^-50 of a float32') {
      // a point box (s, s, s), s a power of 2, so each bound is s·(g + a + b) + t: g a float32, a
      // tiny (2^-25 … 2^-40 relative), b = −a moved by a few float32 steps of a; the double sum
      // rounds a + b away or not, so it can land on the far side of g from the exact bound
      const sc = 2 ** (rng.int(9) - 4);
      box = { min: Float32Array.of(sc, sc, sc), max: Float32Array.of(sc, sc, sc) };
      m = new Float32Array(16);
      m[15] = 1;
      for (let r = 0; r < 3; r++) {
        const g = Math.fround((rng.next() < 0.5 ? -1 : 1) * rng.range(0.5, 4));
        const a = Math.fround(g * 2 ** -(25 + rng.int(16)) * (rng.next() < 0.5 ? -1 : 1) * (1 + rng.next()));
        const b = Math.fround(-a + (rng.int(7) - 3) * Math.abs(a) * 2 ** -23);
        const order = [[g, a, b], [a, g, b], [a, b, g], [b, g, a]][rng.int(4)];
        for (let c = 0; c < 3; c++) m[4 * c + r] = order[c];
        m[12 + r] = rng.next() < 0.7 ? 0 : Math.fround(g * 2 ** -(20 + rng.int(10)));
      }
    } else if (regime === 'absorbed then cancelled') {
      // per row m·c = (H, q, −H) on a point box c: H + q rounds q's low bits away (H up to 2^40
      // times larger), −H cancels H exactly, so the double sum is q rounded to H's spacing while
      // the exact bound is q + t
      const c = [0, 1, 2].map(() => Math.fround((rng.next() < 0.5 ? -1 : 1) * rng.range(0.5, 2)));
      box = { min: Float32Array.from(c), max: Float32Array.from(c) };
      m = new Float32Array(16);
      m[15] = 1;
      for (let r = 0; r < 3; r++) {
        const h = Math.fround((rng.next() < 0.5 ? -1 : 1) * 2 ** (8 + rng.int(33)) * (1 + rng.next()));
        const q = Math.fround(rng.range(-2, 2));
        // columns of H, q and −H (−H as −h over the same coordinate: H and −H on one input axis
        // would be one term, so H and −H sit on two axes whose coordinates are equal)
        const [i, j, k] = [[0, 1, 2], [1, 0, 2], [0, 2, 1], [2, 1, 0]][rng.int(4)];
        box.min[k] = box.max[k] = box.min[i];
        m[4 * i + r] = h;
        m[4 * j + r] = q;
        m[4 * k + r] = -h;
        m[12 + r] = rng.next() < 0.3 ? 0 : Math.fround(rng.range(-1, 1) * 2 ** -(rng.int(20)));
      }
    } else {
      // exact maps: a signed permutation scaled by 2^k, integer translation, boxes of integers·2^-4
      const p = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]][rng.int(6)];
      m = new Float32Array(16);
      for (let c = 0; c < 3; c++) m[4 * c + p[c]] = (rng.next() < 0.5 ? -1 : 1) * 2 ** (rng.int(9) - 4);
      for (let r = 0; r < 3; r++) m[12 + r] = rng.int(2001) - 1000;
      m[15] = 1;
      box = boxFrom(rng, () => (rng.int(20001) - 10000) / 16);
    }
    out.push({ regime, box, m });
  }
  return out;
}
