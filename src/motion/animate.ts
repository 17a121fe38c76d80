/**
 * Animated transforms: two affine key matrices at two times, interpolated as translation (lerp),
 * rotation (slerp, shortest path) and scale (lerp), the way pbrt animates transforms — with
 * reflections handled, and with motion bounds that provably contain a moving box.
 *
 * Every key is decomposed once, in double, by `mat4.decompose`: `M = T(t) · R(q) · S(s)` with a
 * mirror (det < 0) always carried by `s[0] < 0`. Both keys therefore use the same sign convention,
 * so two mirrored keys interpolate as a proper motion composed with one fixed reflection
 * (`M(u) = T(u)·R(u)·S⁺(u)·diag(−1, 1, 1)`), never through a singular matrix (docs/motion-bounds.md).
 * Only a key pair that mixes a mirrored and an unmirrored key passes through `s[0] = 0`, as it must.
 *
 * @module raymath/animate
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import type { AABBLike, MutableAABBLike } from '../geometry/aabb.js';
import type { OBBLike } from '../geometry/obb.js';
import { makeEmpty } from '../geometry/aabb.js';
import { storeAxis } from '../geometry/boxbound.js';
import { decompose, fromRotationTranslationScale } from '../core/mat4.js';
import { angle as quatAngle, conjugate, dot as quatDot, multiply as quatMultiply, slerp } from '../core/quat.js';
import { transformQuat } from '../core/vec3.js';
import { checkFloat32, checkNumbers } from '../core/validate.js';
import { fromJSONNumbers, inspectable, jsonObject, toJSONNumbers, type JSONNumber, fromJSONNumber, toJSONNumber, formatNumber } from '../core/serialize.js';

/**
 * Relative tightness target of {@link AnimatedTransform.motionBounds}: the step count doubles until
 * the two pads of every axis add up to at most this fraction of the sampled extent.
 */
const TIGHTNESS = 0.1;
/** Most steps {@link AnimatedTransform.motionBounds} takes over the interval (a power of two times the first count). */
const MAX_STEPS = 1024;
/**
 * Relative rounding allowance, 2^-20 of |translation| + |scaled point|: covers float32 rounding of an
 * interpolated matrix and of a box transformed by it (each below 2^-22 of that magnitude).
 */
const ROUNDING_PAD = 9.5367431640625e-7;

// Scratch, double precision, created once.
const Q = /*@__PURE__*/ new Float64Array(4);
const V = /*@__PURE__*/ new Float64Array(3);
const S = /*@__PURE__*/ new Float64Array(3);
const M = /*@__PURE__*/ new Float64Array(16);
// the box being swept, in object space: centre, half extents, axes (column-major 3×3)
const BOX_C = /*@__PURE__*/ new Float64Array(3);
const BOX_H = /*@__PURE__*/ new Float64Array(3);
const BOX_R = /*@__PURE__*/ new Float64Array(9);
// running union of the sampled boxes: min x, y, z, max x, y, z
const UNION = /*@__PURE__*/ new Float64Array(6);

/** Validates a key: 16 finite numbers (validate.checkNumbers) with an affine last row (RangeError). Returns the validated copy. */
function checkKey(what: string, m: unknown): ArrayLike<number> {
  const k = checkNumbers(m, 16, 'AnimatedTransform', what);
  if (k[3] !== 0 || k[7] !== 0 || k[11] !== 0 || k[15] !== 1) throw new RangeError(`AnimatedTransform: ${what} must be affine (last row 0, 0, 0, 1)`);
  return k;
}

/** `AnimatedTransform { startTime: …, endTime: …, rotationAngle: … }` in Node's `util.inspect`. */
function inspectAnimatedTransform(this: AnimatedTransform): string {
  const times = `startTime: ${formatNumber(this.startTime)}, endTime: ${formatNumber(this.endTime)}`;
  return `AnimatedTransform { ${times}, rotationAngle: ${formatNumber(this.rotationAngle)}, isAnimated: ${this.isAnimated} }`;
}

/**
 * A transform moving from the key matrix `start` at `startTime` to `end` at `endTime`. Keys are affine
 * 4×4 matrices (column-major) of the form `T · R · S` (any signs); a key's shear is dropped by
 * `mat4.decompose`, so `interpolate` at that key returns the unsheared `T · R · S`. The decomposition
 * is kept in double (the `start…`/`end…` fields). The constructor validates: 16 finite numbers per key,
 * an affine last row, finite times with `endTime ≥ startTime` (RangeError / TypeError naming the
 * argument). Equal times give a transform fixed at `start`.
 */
export class AnimatedTransform extends /*@__PURE__*/ inspectable<AnimatedTransform>(inspectAnimatedTransform) {
  /** When the motion starts (finite). */
  readonly startTime: number;
  /** When the motion ends (finite, ≥ `startTime`). */
  readonly endTime: number;
  /** Translation of the start key's decomposition `T · R · S`, in double. Do not modify. */
  readonly startTranslation: Float64Array = new Float64Array(3);
  /** Rotation of the start key, a unit quaternion `[x, y, z, w]` in double. Do not modify. */
  readonly startRotation: Float64Array = new Float64Array(4);
  /** Scale of the start key, in double; `x < 0` for a mirror. Do not modify. */
  readonly startScale: Float64Array = new Float64Array(3);
  /** Translation of the end key's decomposition, in double. Do not modify. */
  readonly endTranslation: Float64Array = new Float64Array(3);
  /** Rotation of the end key, a unit quaternion `[x, y, z, w]` in double. Do not modify. */
  readonly endRotation: Float64Array = new Float64Array(4);
  /** Scale of the end key, in double; `x < 0` for a mirror. Do not modify. */
  readonly endScale: Float64Array = new Float64Array(3);
  /** False when the two keys decompose identically (or the times are equal): the transform never moves. */
  readonly isAnimated: boolean;
  /** Angle in radians, in [0, π], of the rotation from the start key to the end key along the path slerp takes. */
  readonly rotationAngle: number;
  // unit axis of that rotation in the start key's rotated frame (b), and in world space (a = R0·b)
  private readonly localAxis: Float64Array = new Float64Array(3);
  private readonly worldAxis: Float64Array = new Float64Array(3);
  // the keys as given (their decomposition is what the transform uses; the keys are what toJSON writes)
  private readonly startKey: Float64Array = new Float64Array(16);
  private readonly endKey: Float64Array = new Float64Array(16);

  /**
   * @param start the key matrix at `startTime` (16 finite numbers, affine)
   * @param startTime when the motion starts (finite)
   * @param end the key matrix at `endTime` (16 finite numbers, affine)
   * @param endTime when it ends (finite, ≥ `startTime`)
   */
  constructor(start: Iterable<number> | ReadonlyNumArray, startTime: number, end: Iterable<number> | ReadonlyNumArray, endTime: number) {
    super();
    const k0 = checkKey('start', start);
    const k1 = checkKey('end', end);
    for (let i = 0; i < 16; i++) { this.startKey[i] = k0[i]; this.endKey[i] = k1[i]; }
    if (typeof startTime !== 'number' || !Number.isFinite(startTime)) {
      throw new TypeError(`AnimatedTransform: startTime must be a finite number, got ${String(startTime)}`);
    }
    if (typeof endTime !== 'number' || !Number.isFinite(endTime)) {
      throw new TypeError(`AnimatedTransform: endTime must be a finite number, got ${String(endTime)}`);
    }
    checkFloat32(startTime, 'AnimatedTransform', 'startTime');
    checkFloat32(endTime, 'AnimatedTransform', 'endTime');
    if (endTime < startTime) throw new RangeError(`AnimatedTransform: endTime (${endTime}) must not be before startTime (${startTime})`);
    this.startTime = startTime;
    this.endTime = endTime;
    decompose(this.startRotation, this.startTranslation, this.startScale, k0);
    decompose(this.endRotation, this.endTranslation, this.endScale, endTime > startTime ? k1 : k0);
    const a = this.startRotation, b = this.endRotation;
    // the rotation from a to b along slerp's path: conj(a)·(±b), b negated when a·b < 0 as slerp does
    const r = quatMultiply(Q, conjugate(Q, a), b);
    if (quatDot(a, b) < 0) { r[0] = -r[0]; r[1] = -r[1]; r[2] = -r[2]; r[3] = -r[3]; }
    const angle = quatAngle(a, b);
    this.rotationAngle = angle;
    const sinHalf = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (sinHalf > 0) {
      const l = this.localAxis;
      l[0] = r[0] / sinHalf; l[1] = r[1] / sinHalf; l[2] = r[2] / sinHalf;
      // the same axis in world space: rotated by the start rotation
      transformQuat(this.worldAxis, l, a);
    }
    let same = angle === 0;
    for (let i = 0; i < 3; i++) {
      if (this.startTranslation[i] !== this.endTranslation[i] || this.startScale[i] !== this.endScale[i]) same = false;
    }
    this.isAnimated = !same;
  }

  /**
   * The transform a {@link toJSON} result describes (also after `JSON.stringify`/`JSON.parse`): the
   * same keys and times, so every field and every result is the same bit for bit. `TypeError` /
   * `RangeError` on any other shape, and as the constructor validates.
   */
  static fromJSON(json: unknown): AnimatedTransform {
    const o = jsonObject(json, 'AnimatedTransform.fromJSON');
    const where = 'AnimatedTransform.fromJSON';
    return new AnimatedTransform(fromJSONNumbers(o.start, 16, where, 'start', false), fromJSONNumber(o.startTime, where, 'startTime'),
      fromJSONNumbers(o.end, 16, where, 'end', false), fromJSONNumber(o.endTime, where, 'endTime'));
  }

  /** A copy: the same keys and times, so every field and every result is the same bit for bit. */
  clone(): AnimatedTransform {
    return new AnimatedTransform(this.startKey, this.startTime, this.endKey, this.endTime);
  }

  /** `{ start: [16 numbers], startTime, end: [16 numbers], endTime }`: the keys as given, −0 as the string `"-0"`. */
  toJSON(): {
    /** The start key, a column-major 4×4. */
    start: JSONNumber[];
    /** The time of the start key. */
    startTime: JSONNumber;
    /** The end key, a column-major 4×4. */
    end: JSONNumber[];
    /** The time of the end key. */
    endTime: JSONNumber;
  } {
    return {
      start: toJSONNumbers(this.startKey, 16),
      startTime: toJSONNumber(this.startTime),
      end: toJSONNumbers(this.endKey, 16),
      endTime: toJSONNumber(this.endTime),
    };
  }

  /**
   * `out` = the transform at `time`: `T · R · S` with `T` and `S` lerped, `R` slerped along the
   * shorter arc (constant angular speed), at `u = (time − startTime)/(endTime − startTime)`
   * clamped to [0, 1]. Times outside the interval (and NaN, and any time when the two times are
   * equal) give the nearer key (NaN gives the start). At the key times the result is the key up to
   * the rounding of its decomposition (a few float32 ulps), mirrored keys included. Returns `out`.
   */
  interpolate<T extends NumArray>(out: T, time: number): T {
    const span = this.endTime - this.startTime;
    let u = span > 0 ? (time - this.startTime) / span : 0;
    u = u > 0 ? (u < 1 ? u : 1) : 0;
    return this.composeAt(out, u);
  }

  /**
   * An axis-aligned box that contains `box` moved by this transform at every time in
   * [startTime, endTime], written to `out` (may alias `box`). Guaranteed to contain the swept box
   * (the union of the key boxes does not) and, whenever 1024 steps suffice, at most 1.1 times its
   * extent per axis plus a rounding pad of 2^-20 of |translation| + |scaled box|. Translation and
   * scale alone give the key boxes' union plus the pad. The empty box gives the empty box. Assumes a
   * finite box. Proof and tightness: docs/motion-bounds.md.
   * @returns `out`
   */
  motionBounds<T extends MutableAABBLike>(out: T, box: AABBLike): T {
    const lo = box.min, hi = box.max;
    const x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
    if (!(x0 <= x1 && y0 <= y1 && z0 <= z1)) return makeEmpty(out);
    BOX_C[0] = 0.5 * (x0 + x1); BOX_C[1] = 0.5 * (y0 + y1); BOX_C[2] = 0.5 * (z0 + z1);
    BOX_H[0] = 0.5 * (x1 - x0); BOX_H[1] = 0.5 * (y1 - y0); BOX_H[2] = 0.5 * (z1 - z0);
    BOX_R.fill(0);
    BOX_R[0] = BOX_R[4] = BOX_R[8] = 1;
    return this.sweep(out);
  }

  /**
   * An axis-aligned box that contains the oriented box `obb` (centre, half extents, axes as the
   * columns of `rotation`) moved by this transform at every time in [startTime, endTime], written
   * to `out`. The result is an AABB around the swept OBB (not an OBB), with the same guarantee and
   * tightness as {@link motionBounds}, measured against the axis-aligned extent of the swept OBB.
   * The axes need not be exactly orthonormal: the box is the parallelepiped they span. A negative
   * (or NaN) half extent gives the empty box. Returns `out`.
   */
  motionBoundsOBB<T extends MutableAABBLike>(out: T, obb: OBBLike): T {
    const c = obb.center, h = obb.halfExtents, r = obb.rotation;
    if (!(h[0] >= 0 && h[1] >= 0 && h[2] >= 0)) return makeEmpty(out);
    BOX_C[0] = c[0]; BOX_C[1] = c[1]; BOX_C[2] = c[2];
    BOX_H[0] = h[0]; BOX_H[1] = h[1]; BOX_H[2] = h[2];
    for (let i = 0; i < 9; i++) BOX_R[i] = r[i];
    return this.sweep(out);
  }

  // T(u)·R(u)·S(u) into out, in double until the single store; the keys themselves at u = 0 and 1.
  private composeAt<T extends NumArray>(out: T, u: number): T {
    const t0 = this.startTranslation, t1 = this.endTranslation, s0 = this.startScale, s1 = this.endScale;
    if (u === 0) return fromRotationTranslationScale(out, this.startRotation, t0, s0);
    if (u === 1) return fromRotationTranslationScale(out, this.endRotation, t1, s1);
    slerp(Q, this.startRotation, this.endRotation, u);
    V[0] = t0[0] + u * (t1[0] - t0[0]); V[1] = t0[1] + u * (t1[1] - t0[1]); V[2] = t0[2] + u * (t1[2] - t0[2]);
    S[0] = s0[0] + u * (s1[0] - s0[0]); S[1] = s0[1] + u * (s1[1] - s0[1]); S[2] = s0[2] + u * (s1[2] - s0[2]);
    return fromRotationTranslationScale(out, Q, V, S);
  }

  // Adds the box (BOX_*) transformed at u to UNION: centre/extent (Arvo 1990) with A = M3·BOX_R.
  private addSample(u: number): void {
    const m = this.composeAt(M, u);
    const c0 = BOX_C[0], c1 = BOX_C[1], c2 = BOX_C[2], h0 = BOX_H[0], h1 = BOX_H[1], h2 = BOX_H[2];
    for (let k = 0; k < 3; k++) {
      const mk0 = m[k], mk1 = m[4 + k], mk2 = m[8 + k];
      const centre = mk0 * c0 + mk1 * c1 + mk2 * c2 + m[12 + k];
      const a0 = mk0 * BOX_R[0] + mk1 * BOX_R[1] + mk2 * BOX_R[2];
      const a1 = mk0 * BOX_R[3] + mk1 * BOX_R[4] + mk2 * BOX_R[5];
      const a2 = mk0 * BOX_R[6] + mk1 * BOX_R[7] + mk2 * BOX_R[8];
      const e = (a0 < 0 ? -a0 : a0) * h0 + (a1 < 0 ? -a1 : a1) * h1 + (a2 < 0 ? -a2 : a2) * h2;
      const lo = centre - e, hi = centre + e;
      if (lo < UNION[k]) UNION[k] = lo;
      if (hi > UNION[3 + k]) UNION[3 + k] = hi;
    }
  }

  // Contains the swept box: the union of N + 1 sampled boxes padded by the chord error bound
  // δ_k = sqrt(1 − a_k²)·(Φ²ρ + 2Φσ)/(8N²) on every axis; proof and tightness in docs/motion-bounds.md.
  private sweep<T extends MutableAABBLike>(out: T): T {
    const s0 = this.startScale, s1 = this.endScale, b = this.localAxis, a = this.worldAxis;
    const phi = this.rotationAngle;
    const bx = b[0], by = b[1], bz = b[2];
    let rho = 0, sigma = 0, reach = 0;
    for (let i = 0; i < 8; i++) {
      const ex = i & 1 ? BOX_H[0] : -BOX_H[0], ey = i & 2 ? BOX_H[1] : -BOX_H[1], ez = i & 4 ? BOX_H[2] : -BOX_H[2];
      const px = BOX_C[0] + BOX_R[0] * ex + BOX_R[3] * ey + BOX_R[6] * ez;
      const py = BOX_C[1] + BOX_R[1] * ex + BOX_R[4] * ey + BOX_R[7] * ez;
      const pz = BOX_C[2] + BOX_R[2] * ex + BOX_R[5] * ey + BOX_R[8] * ez;
      for (let e = 0; e < 3; e++) {
        // e = 0, 1: v at u = 0 and u = 1; e = 2: v' = (S1 − S0)p
        const fx = e === 0 ? s0[0] : e === 1 ? s1[0] : s1[0] - s0[0];
        const fy = e === 0 ? s0[1] : e === 1 ? s1[1] : s1[1] - s0[1];
        const fz = e === 0 ? s0[2] : e === 1 ? s1[2] : s1[2] - s0[2];
        const vx = fx * px, vy = fy * py, vz = fz * pz;
        const d = vx * bx + vy * by + vz * bz;
        const wx = vx - d * bx, wy = vy - d * by, wz = vz - d * bz;
        const perp = Math.sqrt(wx * wx + wy * wy + wz * wz);
        if (e === 2) {
          if (perp > sigma) sigma = perp;
        } else {
          if (perp > rho) rho = perp;
          const full = Math.sqrt(vx * vx + vy * vy + vz * vz);
          if (full > reach) reach = full;
        }
      }
    }
    const t0 = this.startTranslation, t1 = this.endTranslation;
    // per-axis pad numerators: δ_k = bend_k / N²
    const bend = (phi * phi * rho + 2 * phi * sigma) / 8;
    const ax = a[0], ay = a[1], az = a[2];
    const bend0 = Math.sqrt(ay * ay + az * az) * bend;
    const bend1 = Math.sqrt(ax * ax + az * az) * bend;
    const bend2 = Math.sqrt(ax * ax + ay * ay) * bend;

    UNION[0] = UNION[1] = UNION[2] = Infinity;
    UNION[3] = UNION[4] = UNION[5] = -Infinity;
    this.addSample(0);
    this.addSample(1);
    let n = 1;
    if (bend > 0) {
      // first count from the angle: steps of at most 45°, then refine until the pads are small
      n = Math.ceil(phi / (Math.PI / 4));
      for (let i = 1; i < n; i++) this.addSample(i / n);
      for (;;) {
        const inv = 1 / (n * n);
        if (2 * bend0 * inv <= TIGHTNESS * (UNION[3] - UNION[0]) &&
            2 * bend1 * inv <= TIGHTNESS * (UNION[4] - UNION[1]) &&
            2 * bend2 * inv <= TIGHTNESS * (UNION[5] - UNION[2])) break;
        if (n >= MAX_STEPS) break;
        for (let i = 1; i < 2 * n; i += 2) this.addSample(i / (2 * n));
        n *= 2;
      }
    }
    const inv = 1 / (n * n);
    const mt0 = Math.abs(t0[0]) > Math.abs(t1[0]) ? Math.abs(t0[0]) : Math.abs(t1[0]);
    const mt1 = Math.abs(t0[1]) > Math.abs(t1[1]) ? Math.abs(t0[1]) : Math.abs(t1[1]);
    const mt2 = Math.abs(t0[2]) > Math.abs(t1[2]) ? Math.abs(t0[2]) : Math.abs(t1[2]);
    const pad0 = bend0 * inv + ROUNDING_PAD * (mt0 + reach);
    const pad1 = bend1 * inv + ROUNDING_PAD * (mt1 + reach);
    const pad2 = bend2 * inv + ROUNDING_PAD * (mt2 + reach);
    const lo0 = UNION[0] - pad0, lo1 = UNION[1] - pad1, lo2 = UNION[2] - pad2;
    const hi0 = UNION[3] + pad0, hi1 = UNION[4] + pad1, hi2 = UNION[5] + pad2;
    // the pads already exceed the double error; a float32 out is still rounded outward, and a bound
    // beyond the float32 range kept on its side (boxbound.ts)
    const f32 = out.min instanceof Float32Array || out.max instanceof Float32Array;
    storeAxis(out.min, 0, out.max, 0, lo0, hi0, 0, f32);
    storeAxis(out.min, 1, out.max, 1, lo1, hi1, 0, f32);
    storeAxis(out.min, 2, out.max, 2, lo2, hi2, 0, f32);
    return out;
  }
}
