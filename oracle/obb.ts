/**
 * Float64 references and input generators for oriented bounding boxes. Independent of src.
 *
 * A box is { center, halfExtents, rotation } with a column-major 3×3 rotation whose columns are the
 * box's axes, stored in float32. The references define the box by those axes re-orthonormalized in
 * double (modified Gram–Schmidt, two passes), so "the box" is exact to about 1e-16 and the float32
 * rounding of the stored axes (≈ 6e-8 per entry) is the only ambiguity left.
 */
import type { Rng } from './rng.js';

export interface Box {
  center: Float32Array;
  halfExtents: Float32Array;
  rotation: Float32Array;
}

export interface Pair {
  a: Box;
  b: Box;
  /** Oracle's signed separation of the stored pair: > 0 separated by at least this distance, ≤ 0 overlapping (−value = penetration depth). */
  separation: number;
  /** How the pair was made. */
  kind: string;
}

// ---------------------------------------------------------------------------------------------
// Accurate small kernels

const SPLIT = 134217729; // 2^27 + 1, Dekker's splitter

/** Rounding error of the double product a·b (Dekker 1971, TwoProduct without FMA). */
function productError(a: number, b: number, p: number): number {
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

/** a·b − c·d with about twice double precision before the final rounding (no cancellation loss). */
export function diffOfProducts(a: number, b: number, c: number, d: number): number {
  const p = a * b;
  const q = c * d;
  return (p - q) + (productError(a, b, p) - productError(c, d, q));
}

/** Accurate cross product of two double 3-vectors. */
export function accurateCross(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  return [
    diffOfProducts(a[1], b[2], a[2], b[1]),
    diffOfProducts(a[2], b[0], a[0], b[2]),
    diffOfProducts(a[0], b[1], a[1], b[0]),
  ];
}

function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function column(m: ArrayLike<number>, j: number): number[] {
  return [m[3 * j], m[3 * j + 1], m[3 * j + 2]];
}

/** The columns of a 3×3 (column-major) orthonormalized in double: modified Gram–Schmidt, run twice. Handedness is kept. */
export function orthonormalAxes(m: ArrayLike<number>): number[][] {
  const u = [column(m, 0), column(m, 1), column(m, 2)];
  for (let pass = 0; pass < 2; pass++) {
    for (let j = 0; j < 3; j++) {
      const v = u[j];
      for (let k = 0; k < j; k++) {
        const p = dot(u[k], v);
        v[0] -= p * u[k][0];
        v[1] -= p * u[k][1];
        v[2] -= p * u[k][2];
      }
      const l = Math.hypot(v[0], v[1], v[2]);
      v[0] /= l;
      v[1] /= l;
      v[2] /= l;
    }
  }
  return u;
}

/** Determinant of a column-major 3×3 in double. */
export function det3(m: ArrayLike<number>): number {
  return (
    m[0] * (m[4] * m[8] - m[7] * m[5]) -
    m[3] * (m[1] * m[8] - m[7] * m[2]) +
    m[6] * (m[1] * m[5] - m[4] * m[2])
  );
}

/** Inverse of a column-major 3×3 by the adjugate, in double (no orthogonality assumed). */
export function inverse3(m: ArrayLike<number>): number[] {
  const [a, b, c, d, e, f, g, h, i] = Array.from(m);
  // columns: (a b c), (d e f), (g h i); M = [[a d g], [b e h], [c f i]]
  const det = det3(m);
  const r = [
    e * i - h * f, -(b * i - h * c), b * f - e * c,
    -(d * i - g * f), a * i - g * c, -(a * f - d * c),
    d * h - g * e, -(a * h - g * b), a * e - d * b,
  ];
  for (let k = 0; k < 9; k++) r[k] /= det;
  return r;
}

/** Column-major 3×3 product a·b in double. */
export function multiply3(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = new Float64Array(9);
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) out[3 * c + r] = a[r] * b[3 * c] + a[3 + r] * b[3 * c + 1] + a[6 + r] * b[3 * c + 2];
  return out;
}

/** Rotation matrix (column-major, double) of a quaternion [x, y, z, w], normalized in double first. */
export function rotationFromQuat(q: ArrayLike<number>): Float64Array {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  const x = q[0] / l, y = q[1] / l, z = q[2] / l, w = q[3] / l;
  return Float64Array.of(
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  );
}

/** Rotation by `angle` radians about a unit `axis` (Rodrigues), column-major, double; accurate for tiny angles. */
export function rotationAxisAngle(axis: ArrayLike<number>, angle: number): Float64Array {
  const l = Math.hypot(axis[0], axis[1], axis[2]);
  const x = axis[0] / l, y = axis[1] / l, z = axis[2] / l;
  const s = Math.sin(angle);
  const h = Math.sin(angle / 2);
  const k = 2 * h * h; // 1 − cos, without cancellation
  return Float64Array.of(
    1 - k * (y * y + z * z), k * x * y + s * z, k * x * z - s * y,
    k * x * y - s * z, 1 - k * (x * x + z * z), k * y * z + s * x,
    k * x * z + s * y, k * y * z - s * x, 1 - k * (x * x + y * y),
  );
}

// ---------------------------------------------------------------------------------------------
// Box–box separating-axis reference

/**
 * Signed separation of two boxes over all 15 SAT axes (Ericson, Real-Time Collision Detection
 * §4.4.1), each axis normalized: max over L of (|d·L| − r_a(L) − r_b(L)) / |L|. Positive: the boxes
 * are separated by at least that distance. Zero or negative: they overlap, and −value is the
 * penetration depth (the minimum translation distance, attained on one of the 15 axes).
 * Edge axes are built with an accurate cross product; edge pairs closer to parallel than 1e-12 rad
 * are skipped (the face axes then decide, to within 1e-12 of the box size).
 */
export function satSeparation(a: Box, b: Box): number {
  const A = orthonormalAxes(a.rotation);
  const B = orthonormalAxes(b.rotation);
  const ea = a.halfExtents, eb = b.halfExtents;
  const d = [b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]];
  let best = -Infinity;
  for (let k = 0; k < 15; k++) {
    let n: ArrayLike<number>;
    if (k < 3) n = A[k];
    else if (k < 6) n = B[k - 3];
    else {
      const L = accurateCross(A[Math.floor((k - 6) / 3)], B[(k - 6) % 3]);
      const len = Math.hypot(L[0], L[1], L[2]);
      if (len < 1e-12) continue;
      L[0] /= len;
      L[1] /= len;
      L[2] /= len;
      n = L;
    }
    const ra = ea[0] * Math.abs(dot(A[0], n)) + ea[1] * Math.abs(dot(A[1], n)) + ea[2] * Math.abs(dot(A[2], n));
    const rb = eb[0] * Math.abs(dot(B[0], n)) + eb[1] * Math.abs(dot(B[1], n)) + eb[2] * Math.abs(dot(B[2], n));
    const s = Math.abs(dot(d, n)) - ra - rb;
    if (s > best) best = s;
  }
  return best;
}

/** Size scale of a pair for margins: Σ half extents of both boxes plus the centre distance. */
export function pairScale(a: Box, b: Box): number {
  const d = Math.hypot(b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]);
  return a.halfExtents[0] + a.halfExtents[1] + a.halfExtents[2] + b.halfExtents[0] + b.halfExtents[1] + b.halfExtents[2] + d;
}

// ---------------------------------------------------------------------------------------------
// Point and ray references (box frame by the adjugate inverse of the stored rotation)

/** Box-frame coordinates of a world point: rotation⁻¹ · (p − center), in double. */
export function toBoxFrame(box: Box, p: ArrayLike<number>, inv: ArrayLike<number> = inverse3(box.rotation)): number[] {
  const x = p[0] - box.center[0], y = p[1] - box.center[1], z = p[2] - box.center[2];
  return [inv[0] * x + inv[3] * y + inv[6] * z, inv[1] * x + inv[4] * y + inv[7] * z, inv[2] * x + inv[5] * y + inv[8] * z];
}

/** Box-frame components of a world direction. */
export function directionToBoxFrame(box: Box, v: ArrayLike<number>, inv: ArrayLike<number> = inverse3(box.rotation)): number[] {
  return [inv[0] * v[0] + inv[3] * v[1] + inv[6] * v[2], inv[1] * v[0] + inv[4] * v[1] + inv[7] * v[2], inv[2] * v[0] + inv[5] * v[1] + inv[8] * v[2]];
}

/** World point of box-frame coordinates: center + rotation · q, in double. */
export function fromBoxFrame(box: Box, q: ArrayLike<number>): number[] {
  const m = box.rotation, c = box.center;
  return [
    c[0] + m[0] * q[0] + m[3] * q[1] + m[6] * q[2],
    c[1] + m[1] * q[0] + m[4] * q[1] + m[7] * q[2],
    c[2] + m[2] * q[0] + m[5] * q[1] + m[8] * q[2],
  ];
}

/** How far outside the box a point is in box-frame units: max_i (|q_i| − e_i) (≤ 0 inside). `inv`: the rotation's inverse, if already known. */
export function boxExcess(box: Box, p: ArrayLike<number>, inv: ArrayLike<number> = inverse3(box.rotation)): number {
  const q = toBoxFrame(box, p, inv);
  const e = box.halfExtents;
  return Math.max(Math.abs(q[0]) - e[0], Math.abs(q[1]) - e[1], Math.abs(q[2]) - e[2]);
}

/** Closest point of the box to p: clamp in the box frame and map back (double). */
export function closestPointOracle(box: Box, p: ArrayLike<number>): number[] {
  const q = toBoxFrame(box, p);
  const e = box.halfExtents;
  for (let i = 0; i < 3; i++) q[i] = Math.min(e[i], Math.max(-e[i], q[i]));
  return fromBoxFrame(box, q);
}

/**
 * Entry distance of the ray origin + t·direction, t ∈ [0, tMax], into the box grown by `pad` on
 * every side (negative pad shrinks it), from a slab test in the box frame; Infinity on a miss.
 * 0 when the origin is inside. `inv`: the rotation's inverse, if already known.
 */
export function rayEntryOracle(box: Box, origin: ArrayLike<number>, direction: ArrayLike<number>, tMax: number, pad = 0,
  inv: ArrayLike<number> = inverse3(box.rotation)): number {
  const o = toBoxFrame(box, origin, inv);
  const d = directionToBoxFrame(box, direction, inv);
  let t0 = 0, t1 = tMax;
  for (let i = 0; i < 3; i++) {
    const e = box.halfExtents[i] + pad;
    if (e < 0) return Infinity;
    if (d[i] === 0) {
      if (Math.abs(o[i]) > e) return Infinity;
      continue;
    }
    let a = (-e - o[i]) / d[i], b = (e - o[i]) / d[i];
    if (a > b) [a, b] = [b, a];
    t0 = Math.max(t0, a);
    t1 = Math.min(t1, b);
    if (t0 > t1) return Infinity;
  }
  return t0;
}

// ---------------------------------------------------------------------------------------------
// Generators

/** Round a double array to float32. */
export function f32(a: ArrayLike<number>): Float32Array {
  return Float32Array.from(a as ArrayLike<number>);
}

/** A uniformly random rotation in double. */
export function randomRotation(rng: Rng): Float64Array {
  const q = [rng.normal(), rng.normal(), rng.normal(), rng.normal()];
  return rotationFromQuat(q);
}

/** A random box: centre in [−2, 2)³, half extents log-uniform in [0.02, 2], random rotation; all float32. */
export function randomBox(rng: Rng): Box {
  return {
    center: rng.vec3(-2, 2),
    halfExtents: Float32Array.of(Math.abs(rng.logMagnitude(-1.7, 0.3)), Math.abs(rng.logMagnitude(-1.7, 0.3)), Math.abs(rng.logMagnitude(-1.7, 0.3))),
    rotation: f32(randomRotation(rng)),
  };
}

/**
 * Centre for box b so that the pair's oracle separation is `target` when b is moved from a's
 * centre along the unit direction u (exact in double: each axis' separation grows linearly with
 * the distance, and the 15-axis maximum first reaches `target` at the smallest per-axis crossing).
 * The result is rounded to float32, so the stored pair's separation differs by about 1e-7 of the
 * coordinates; `placePair` recomputes it.
 */
export function centerAtSeparation(a: Box, b: Box, u: ArrayLike<number>, target: number): Float32Array {
  const A = orthonormalAxes(a.rotation);
  const B = orthonormalAxes(b.rotation);
  const axes: number[][] = [A[0], A[1], A[2], B[0], B[1], B[2]];
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      const L = accurateCross(A[i], B[j]);
      const len = Math.hypot(L[0], L[1], L[2]);
      if (len >= 1e-12) axes.push([L[0] / len, L[1] / len, L[2] / len]);
    }
  let k = Infinity;
  for (const n of axes) {
    const r =
      a.halfExtents[0] * Math.abs(dot(A[0], n)) + a.halfExtents[1] * Math.abs(dot(A[1], n)) + a.halfExtents[2] * Math.abs(dot(A[2], n)) +
      b.halfExtents[0] * Math.abs(dot(B[0], n)) + b.halfExtents[1] * Math.abs(dot(B[1], n)) + b.halfExtents[2] * Math.abs(dot(B[2], n));
    const un = Math.abs(dot(u, n));
    if (target + r <= 0) return f32(a.center); // deeper than coincident centres: cannot move back
    if (un > 0) k = Math.min(k, (target + r) / un);
  }
  return Float32Array.of(a.center[0] + k * u[0], a.center[1] + k * u[1], a.center[2] + k * u[2]);
}

function placePair(a: Box, b: Box, u: ArrayLike<number>, target: number, kind: string): Pair {
  b.center = centerAtSeparation(a, b, u, target);
  return { a, b, separation: satSeparation(a, b), kind };
}

/** Signed separation target near contact: ± 10^U(lo, hi) times `scale`. */
function nearContact(rng: Rng, scale: number, lo = -8, hi = -1): number {
  return rng.logMagnitude(lo, hi) * scale;
}

/** Random pair, freely placed (about half overlap). */
export function freePair(rng: Rng): Pair {
  const a = randomBox(rng), b = randomBox(rng);
  return { a, b, separation: satSeparation(a, b), kind: 'free' };
}

/** Random orientations, placed within 1e-8…1e-1 (relative to size) of touching along a random direction. */
export function contactPair(rng: Rng): Pair {
  const a = randomBox(rng), b = randomBox(rng);
  const s = a.halfExtents[0] + a.halfExtents[1] + a.halfExtents[2] + b.halfExtents[0] + b.halfExtents[1] + b.halfExtents[2];
  return placePair(a, b, rng.unitVec3(), nearContact(rng, s), 'contact');
}

/**
 * Nearly parallel pair: b's axes are a signed permutation of a's turned by 10^U(log10 minAngle,
 * log10 maxAngle) rad about a random axis (so any edge of a may be almost parallel to any edge of b),
 * rounded to float32, placed near contact.
 */
export function nearlyParallelPair(rng: Rng, minAngle = 1e-9, maxAngle = 1e-2): Pair {
  const a = randomBox(rng), b = randomBox(rng);
  const Ra = Float64Array.from(a.rotation);
  // signed permutation with det +1
  const perm = [[0, 1, 2], [1, 2, 0], [2, 0, 1], [0, 2, 1], [2, 1, 0], [1, 0, 2]][rng.int(6)];
  const P = new Float64Array(9);
  const odd = perm[0] === 0 ? perm[1] === 2 : perm[0] === 2 ? perm[1] === 1 : perm[1] === 0;
  const s0 = rng.next() < 0.5 ? -1 : 1, s1 = rng.next() < 0.5 ? -1 : 1;
  const s2 = s0 * s1 * (odd ? -1 : 1);
  P[3 * 0 + perm[0]] = s0;
  P[3 * 1 + perm[1]] = s1;
  P[3 * 2 + perm[2]] = s2;
  const angle = Math.pow(10, rng.range(Math.log10(minAngle), Math.log10(maxAngle)));
  const Rb = multiply3(multiply3(Ra, P), rotationAxisAngle(rng.unitVec3(), angle));
  b.rotation = f32(Rb);
  const s = a.halfExtents[0] + a.halfExtents[1] + a.halfExtents[2] + b.halfExtents[0] + b.halfExtents[1] + b.halfExtents[2];
  return placePair(a, b, rng.unitVec3(), nearContact(rng, s), 'nearly parallel');
}

/** The mix used for the 10^5-pair agreement test: free, near-contact and nearly parallel pairs, in turn. */
export function randomPair(rng: Rng, i: number): Pair {
  const k = i % 3;
  return k === 0 ? freePair(rng) : k === 1 ? contactPair(rng) : nearlyParallelPair(rng);
}

/**
 * Adversarial float32 beams: two boxes with half extents (50, 0.05, 0.05), b turned from a by
 * 10^U(log10 minAngle, log10 maxAngle) rad (default 1e-7…1e-5) about a random axis, both
 * rotations rounded to float32, placed side by side so that they overlap by 1 % of their thickness
 * (0.001) or are separated by 1 %.
 */
export function beamPair(rng: Rng, overlap: boolean, minAngle = 1e-7, maxAngle = 1e-5): Pair {
  const Ra = randomRotation(rng);
  const Rb = multiply3(Ra, rotationAxisAngle(rng.unitVec3(), Math.pow(10, rng.range(Math.log10(minAngle), Math.log10(maxAngle)))));
  const a: Box = { center: rng.vec3(-10, 10), halfExtents: Float32Array.of(50, 0.05, 0.05), rotation: f32(Ra) };
  const b: Box = { center: new Float32Array(3), halfExtents: Float32Array.of(50, 0.05, 0.05), rotation: f32(Rb) };
  // sideways (mostly across the beam) in a's frame
  const phi = rng.range(0, 2 * Math.PI);
  const local = [rng.range(-0.2, 0.2), Math.cos(phi), Math.sin(phi)];
  const u = [
    Ra[0] * local[0] + Ra[3] * local[1] + Ra[6] * local[2],
    Ra[1] * local[0] + Ra[4] * local[1] + Ra[7] * local[2],
    Ra[2] * local[0] + Ra[5] * local[1] + Ra[8] * local[2],
  ];
  const l = Math.hypot(u[0], u[1], u[2]);
  return placePair(a, b, [u[0] / l, u[1] / l, u[2] / l], overlap ? -0.001 : 0.001, overlap ? 'beams overlapping 1 %' : 'beams separated 1 %');
}

export interface SatOptions {
  /** added to every |R_ij| (Ericson's and three's fix; three's default is 2^-52) */
  epsilon: number;
  /** skip the nine edge axes when some |R_ij| exceeds 1 − this (0: never) */
  skipParallel: number;
  /** re-orthonormalize R in double (Gram–Schmidt) before the tests */
  reorthonormalize: boolean;
}

/**
 * Ericson's 15-axis test (Real-Time Collision Detection §4.4.1) as usually written, with the three
 * robustness fixes in the literature as options: the alternatives intersects was chosen against.
 */
export function ericsonSat(a: Box, b: Box, o: SatOptions): boolean {
  const A = a.rotation, B = b.rotation, ea = a.halfExtents, eb = b.halfExtents;
  const R = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) R[i][j] = A[3 * i] * B[3 * j] + A[3 * i + 1] * B[3 * j + 1] + A[3 * i + 2] * B[3 * j + 2];
  if (o.reorthonormalize) {
    // columns of R are B's axes in A's frame
    const c = [0, 1, 2].map((j) => [R[0][j], R[1][j], R[2][j]]);
    for (let j = 0; j < 3; j++) {
      for (let k = 0; k < j; k++) {
        const p = c[k][0] * c[j][0] + c[k][1] * c[j][1] + c[k][2] * c[j][2];
        for (let r = 0; r < 3; r++) c[j][r] -= p * c[k][r];
      }
      const l = Math.hypot(c[j][0], c[j][1], c[j][2]);
      for (let r = 0; r < 3; r++) c[j][r] /= l;
    }
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) R[i][j] = c[j][i];
  }
  const Q = R.map((row) => row.map((x) => Math.abs(x) + o.epsilon));
  const dx = b.center[0] - a.center[0], dy = b.center[1] - a.center[1], dz = b.center[2] - a.center[2];
  const t = [0, 1, 2].map((i) => dx * A[3 * i] + dy * A[3 * i + 1] + dz * A[3 * i + 2]);
  for (let i = 0; i < 3; i++) if (Math.abs(t[i]) > ea[i] + eb[0] * Q[i][0] + eb[1] * Q[i][1] + eb[2] * Q[i][2]) return false;
  for (let j = 0; j < 3; j++) if (Math.abs(t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j]) > ea[0] * Q[0][j] + ea[1] * Q[1][j] +
    ea[2] * Q[2][j] + eb[j]) return false;
  if (o.skipParallel > 0 && R.some((row) => row.some((x) => Math.abs(x) > 1 - o.skipParallel))) return true;
  for (let i = 0; i < 3; i++) {
    const i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (let j = 0; j < 3; j++) {
      const j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const ra = ea[i1] * Q[i2][j] + ea[i2] * Q[i1][j];
      const rb = eb[j1] * Q[i][j2] + eb[j2] * Q[i][j1];
      if (Math.abs(t[i2] * R[i1][j] - t[i1] * R[i2][j]) > ra + rb) return false;
    }
  }
  return true;
}
