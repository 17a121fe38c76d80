/**
 * Exact ray/box intersection on the stored values, and generators of rays that graze boxes.
 * Independent of src.
 *
 * The oracle works on the exact rational values of the inputs (float32 or double) with BigInt
 * (exact() from exact.ts, then one common power-of-two scale per query), so "hit" means: some
 * real t in [0, tMax] puts origin + t·direction in the CLOSED box. A direction component of 0
 * (either sign) leaves that slab to the origin: inside the closed slab or not.
 */
import { exact, toNumber, type Rational } from './exact.js';
import { Rng } from './rng.js';

export interface BoxInput {
  min: ArrayLike<number>;
  max: ArrayLike<number>;
}
export interface RayInput {
  origin: ArrayLike<number>;
  direction: ArrayLike<number>;
  tMax: number;
}

export interface ExactRayBox {
  /** Some t in [0, tMax] reaches the closed box. */
  hit: boolean;
  /** Entry distance (max(0, largest near plane)) as a double; Infinity on a miss. */
  t: number;
  /**
   * How far the query is from flipping: (t0 − t1) / max(|t0|, |t1|, tiny) with t0 = entry, t1 = exit
   * (negative for hits, positive for misses, 0 for exact touches). Infinity when a zero-direction
   * slab excludes the ray outright, −Infinity when nothing bounds [t0, t1] from both sides.
   */
  gap: number;
}

/** Scaled-integer form: value = num / 2^k with den = 2^k. */
function pow2Exponent(den: bigint): number {
  return den.toString(2).length - 1;
}

/** a/b < c/d with b, d > 0 */
function lt(a: bigint, b: bigint, c: bigint, d: bigint): boolean {
  return a * d < c * b;
}

/**
 * Exact ray/box test. Box corners and ray fields must be finite, except tMax which may be
 * +Infinity. Throws on NaN (the oracle has no opinion there; tests treat NaN separately).
 */
export function exactRayBox(box: BoxInput, ray: RayInput): ExactRayBox {
  const vals: Rational[] = [];
  for (let i = 0; i < 3; i++) vals.push(exact(box.min[i]), exact(box.max[i]), exact(ray.origin[i]), exact(ray.direction[i]));
  let K = 0;
  for (const v of vals) {
    const k = pow2Exponent(v.den);
    if (k > K) K = k;
  }
  const I = vals.map((v) => v.num << BigInt(K - pow2Exponent(v.den)));
  // t0 = n0/d0, t1 = n1/d1 (d > 0); t1 = null means +Infinity
  let n0 = 0n, d0 = 1n;
  let n1: bigint | null = null, d1 = 1n;
  if (ray.tMax !== Infinity) {
    const tm = exact(ray.tMax);
    n1 = tm.num;
    d1 = tm.den;
  }
  for (let i = 0; i < 3; i++) {
    const lo = I[4 * i], hi = I[4 * i + 1], o = I[4 * i + 2], d = I[4 * i + 3];
    const N = lo - o, F = hi - o;
    if (d === 0n) {
      if (N > 0n || F < 0n) return { hit: false, t: Infinity, gap: Infinity };
      continue;
    }
    // near = N/d, far = F/d for d > 0; swapped for d < 0; normalize denominators to > 0
    let nn: bigint, nd: bigint, fn: bigint, fd: bigint;
    if (d > 0n) { nn = N; nd = d; fn = F; fd = d; }
    else { nn = -F; nd = -d; fn = -N; fd = -d; }
    if (lt(n0, d0, nn, nd)) { n0 = nn; d0 = nd; }
    if (n1 === null || lt(fn, fd, n1, d1)) { n1 = fn; d1 = fd; }
  }
  if (n1 === null) return { hit: true, t: toNumber({ num: n0, den: d0 }), gap: -Infinity };
  const hit = !lt(n1, d1, n0, d0); // t0 <= t1
  const t0 = toNumber({ num: n0, den: d0 }), t1 = toNumber({ num: n1, den: d1 });
  const diffNum = n0 * d1 - n1 * d0, diffDen = d0 * d1;
  const diff = toNumber({ num: diffNum, den: diffDen });
  const scale = Math.max(Math.abs(t0), Math.abs(t1), 1e-300);
  return { hit, t: hit ? t0 : Infinity, gap: diff / scale };
}

export type GrazeKind = 'edge' | 'corner' | 'face' | 'random';

export interface GrazingCase {
  kind: GrazeKind;
  box: { min: Float32Array; max: Float32Array };
  ray: { origin: Float32Array; direction: Float32Array; tMax: number };
}

/** A random float32 box: centre in [−c, c]^3, half-sizes log-uniform in [10^lo, 10^hi]. */
export function randomBox(rng: Rng, c = 10, lo = -2, hi = 1): { min: Float32Array; max: Float32Array } {
  const min = new Float32Array(3), max = new Float32Array(3);
  for (let i = 0; i < 3; i++) {
    const m = rng.range(-c, c), h = Math.pow(10, rng.range(lo, hi));
    min[i] = m - h;
    max[i] = m + h;
    if (min[i] > max[i]) max[i] = min[i];
  }
  return { min, max };
}

/**
 * A point on the box's surface: a corner, a point on an edge, or a point on a face.
 */
function surfaceTarget(rng: Rng, box: { min: Float32Array; max: Float32Array }, kind: 'edge' | 'corner' | 'face'): number[] {
  const p = [0, 0, 0];
  const free = kind === 'corner' ? -1 : rng.int(3); // coordinate that varies along an edge
  const fixed = kind === 'face' ? rng.int(3) : -1; // the one coordinate that is on a plane
  for (let i = 0; i < 3; i++) {
    const onPlane = kind === 'face' ? i === fixed : i !== free;
    p[i] = onPlane ? (rng.next() < 0.5 ? box.min[i] : box.max[i]) : rng.range(box.min[i], box.max[i]);
  }
  return p;
}

/**
 * An origin outside the box, at 1 to 100 box-diameters, on the side the target faces (so the ray
 * reaches the target from outside rather than through the box, for most draws).
 */
function outsideOrigin(rng: Rng, box: { min: Float32Array; max: Float32Array }, target: number[]): Float32Array {
  const c = [0, 1, 2].map((i) => 0.5 * (box.min[i] + box.max[i]));
  const size = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2], 1e-3);
  for (;;) {
    const u = rng.unitVec3();
    const out = [target[0] - c[0], target[1] - c[1], target[2] - c[2]];
    // bias toward the target's outward side
    const dir = [u[0] + out[0] / size, u[1] + out[1] / size, u[2] + out[2] / size];
    const l = Math.hypot(dir[0], dir[1], dir[2]);
    if (l < 1e-6) continue;
    const r = size * Math.pow(10, rng.range(0, 2));
    const o = Float32Array.of(target[0] + (dir[0] / l) * r, target[1] + (dir[1] / l) * r, target[2] + (dir[2] / l) * r);
    let inside = true;
    for (let i = 0; i < 3; i++) if (o[i] < box.min[i] || o[i] > box.max[i]) inside = false;
    if (!inside) return o;
  }
}

/**
 * One grazing case: a float32 box and a float32 ray from outside aimed at a point of an edge, a
 * corner or a face (kind 'random': a random direction from a random origin near the box). The
 * direction is `target − origin` rounded to float32, normalized first for half of the draws, so
 * after rounding the ray passes just inside or just outside the aimed point: about half are exact
 * hits, many by a margin of one float32 ulp or less.
 */
export function grazingCase(rng: Rng, kind: GrazeKind): GrazingCase {
  const box = randomBox(rng);
  if (kind === 'random') {
    const c = [0, 1, 2].map((i) => 0.5 * (box.min[i] + box.max[i]));
    const origin = Float32Array.of(c[0] + rng.range(-30, 30), c[1] + rng.range(-30, 30), c[2] + rng.range(-30, 30));
    return { kind, box, ray: { origin, direction: rng.unitVec3(), tMax: Infinity } };
  }
  const target = surfaceTarget(rng, box, kind);
  const origin = outsideOrigin(rng, box, target);
  const dx = target[0] - origin[0], dy = target[1] - origin[1], dz = target[2] - origin[2];
  const s = rng.next() < 0.5 ? 1 : 1 / Math.hypot(dx, dy, dz);
  const direction = Float32Array.of(dx * s, dy * s, dz * s);
  return { kind, box, ray: { origin, direction, tMax: Infinity } };
}

/** `n` grazing cases, kinds cycling edge, corner, face, random with weights 4:3:2:1. */
export function grazingCases(seed: number, n: number): GrazingCase[] {
  const rng = new Rng(seed);
  const kinds: GrazeKind[] = ['edge', 'edge', 'edge', 'edge', 'corner', 'corner', 'corner', 'face', 'face', 'random'];
  const out: GrazingCase[] = [];
  for (let i = 0; i < n; i++) out.push(grazingCase(rng, kinds[i % kinds.length]));
  return out;
}

/**
 * Packed form of grazing cases for benchmarks: boxes (6 floats each) and rays
 * (origin, direction: 6 floats each, tMax = Infinity).
 */
export function packGrazingCases(cases: GrazingCase[]): { boxes: Float32Array; rays: Float32Array } {
  const boxes = new Float32Array(6 * cases.length), rays = new Float32Array(6 * cases.length);
  cases.forEach((c, i) => {
    boxes.set(c.box.min, 6 * i);
    boxes.set(c.box.max, 6 * i + 3);
    rays.set(c.ray.origin, 6 * i);
    rays.set(c.ray.direction, 6 * i + 3);
  });
  return { boxes, rays };
}
