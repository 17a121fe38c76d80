/**
 * Shared scalar helpers and array types used by every module.
 *
 * raymath stores in `Float32Array` and computes in plain JS doubles: read float32,
 * compute in double, round once on store.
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

/**
 * The shortest decimal text of `x` that reads back to the same value: for a float32 value (what
 * raymath stores) the shortest that rounds to the same float32, so `Math.fround(0.1)` prints as
 * `0.1`; any other number as `String(x)`. `-0` prints as `-0`. Pure; for printing (`util.inspect`),
 * not for serialization (use `toJSON`).
 * @param x - any number
 * @returns its shortest round-tripping decimal text
 */
export function formatNumber(x: number): string {
  if (x === 0) return 1 / x < 0 ? '-0' : '0';
  if (Number.isFinite(x) && Math.fround(x) === x) {
    for (let p = 1; p < 9; p++) {
      const s = Number(x.toPrecision(p));
      if (Math.fround(s) === x) return String(s);
    }
  }
  return String(x);
}

/** Node's `util.inspect.custom` symbol (a registered symbol: no Node import, works in browsers). */
export const INSPECT: unique symbol = /*@__PURE__*/ Symbol.for('nodejs.util.inspect.custom');

/**
 * The `util.inspect` text of a vector part: `name(a, b, c)` of `n` numbers of `a` from `start`
 * (all of `a` by default), each by {@link formatNumber}.
 */
export function formatTuple(name: string, a: ArrayLike<number>, start = 0, n = a.length - start): string {
  const parts: string[] = [];
  for (let i = 0; i < n; i++) parts.push(formatNumber(a[start + i]));
  return `${name}(${parts.join(', ')})`;
}

// The base of the float32 classes: Float32Array with Node's `util.inspect` hook, which prints
// `Vec3(1, 2, 3)`, `Quat(x, y, z, w)` and matrices as rows. Created by a pure call rather than as a
// class with a computed `[Symbol.for(…)]` key, which bundlers keep even when nothing uses the class.
function float32Class(): Float32ArrayConstructor {
  class Float32Class extends Float32Array {}
  Object.defineProperty(Float32Class.prototype, INSPECT, {
    value(this: Float32Array): string {
      const n = this.length;
      if (n === 9) return formatMatrix('Mat3', this, 3, 3);
      if (n === 16) return formatMatrix('Mat4', this, 4, 4);
      return formatTuple(n === 3 ? 'Vec3' : n === 4 ? 'Quat' : 'Float32Array', this);
    },
    writable: true,
    configurable: true,
  });
  return Float32Class as Float32ArrayConstructor;
}

/**
 * The base class of `Vec3`, `Quat`, `Mat3` and `Mat4`: a `Float32Array` that Node's `util.inspect`
 * prints as `Vec3(1, 2, 3)`, `Quat(x, y, z, w)`, or a matrix as the rows a reader writes (see
 * {@link formatMatrix}).
 */
export const Float32Class: Float32ArrayConstructor = /*@__PURE__*/ float32Class();

/**
 * A base class whose instances Node's `util.inspect` prints as `text.call(instance)`. For the
 * classes that are not typed arrays (`Ray`, `AABB`, …): made by a pure call so that a bundle drops
 * such a class when nothing uses it, which a computed `[INSPECT]` method key would prevent (and with
 * the class, every function its methods call).
 */
export function inspectable<T>(text: (this: T) => string): new () => object {
  class Inspectable {}
  Object.defineProperty(Inspectable.prototype, INSPECT, { value: text, writable: true, configurable: true });
  return Inspectable;
}

/**
 * The JSON form of `n` numbers of `a`: an array of numbers in which the entries JSON cannot hold
 * (it writes `Infinity` and `NaN` as `null`, `-0` as `0`) are the strings `"Infinity"`,
 * `"-Infinity"`, `"-0"` and `"NaN"`. {@link fromJSONNumbers} reads it back bit for bit (for float32
 * and double values alike).
 */
export function toJSONNumbers(a: ArrayLike<number>, n: number): JSONNumber[] {
  const out: JSONNumber[] = new Array(n);
  for (let i = 0; i < n; i++) out[i] = toJSONNumber(a[i]);
  return out;
}

/** A number as JSON carries it: itself, or a string for ±Infinity, NaN and −0. */
export type JSONNumber = number | 'Infinity' | '-Infinity' | 'NaN' | '-0';

/** One number in the JSON form of {@link toJSONNumbers}. */
export function toJSONNumber(v: number): JSONNumber {
  return v === 0 ? (1 / v < 0 ? '-0' : 0) : Number.isFinite(v) ? v : v > 0 ? 'Infinity' : v < 0 ? '-Infinity' : 'NaN';
}

/**
 * Reads one number of the JSON form of {@link toJSONNumbers}: a number or one of the strings
 * `"Infinity"`, `"-Infinity"`, `"-0"`; NaN is refused (`TypeError`), a finite value beyond the
 * float32 range too (`RangeError`), each message naming `where` and `name`.
 */
export function fromJSONNumber(v: unknown, where: string, name: string): number {
  let x: number;
  if (typeof v === 'number') x = v;
  else if (v === 'Infinity') x = Infinity;
  else if (v === '-Infinity') x = -Infinity;
  else if (v === '-0') x = -0;
  else x = NaN;
  if (Number.isNaN(x)) {
    throw new TypeError(`${where}: ${name} must be a number or "Infinity", "-Infinity", "-0", got ${JSON.stringify(v) ?? typeof v}`);
  }
  return checkFloat32(x, where, name);
}

/**
 * Reads the JSON form written by {@link toJSONNumbers}: an array of exactly `n` entries, each read
 * by {@link fromJSONNumber}. NaN (`"NaN"`, `null`) is refused, as the constructors refuse it, and so
 * is ±Infinity when `allowInfinite` is false. Throws `TypeError` (not an array, an entry of another
 * kind) or `RangeError` (wrong length, a finite value beyond the float32 range), each message
 * naming `where` and `name` (the part of the JSON read: `json` for a whole vector or matrix).
 */
export function fromJSONNumbers(json: unknown, n: number, where: string, name = 'json', allowInfinite = true): number[] {
  if (!Array.isArray(json)) {
    throw new TypeError(`${where}: ${name} must be an array of ${n} numbers (what toJSON writes), got ${json === null ? 'null' : typeof json}`);
  }
  if (json.length !== n) throw new RangeError(`${where}: ${name} must have ${n} entries, got ${json.length}`);
  const out: number[] = new Array(n);
  for (let i = 0; i < n; i++) {
    const x = fromJSONNumber(json[i], where, `${name}[${i}]`);
    if (!allowInfinite && !Number.isFinite(x)) throw new TypeError(`${where}: ${name}[${i}] must be a finite number, got ${x}`);
    out[i] = x;
  }
  return out;
}

/** The JSON object `json` of a `fromJSON` factory: a `TypeError` naming `where` when it is not an object. */
export function jsonObject(json: unknown, where: string): Record<string, unknown> {
  if (json === null || typeof json !== 'object' || Array.isArray(json)) {
    throw new TypeError(`${where}: json must be an object, got ${json === null ? 'null' : Array.isArray(json) ? 'an array' : typeof json}`);
  }
  return json as Record<string, unknown>;
}

/** Finite numbers at or above this magnitude round to ±Infinity in float32 (2^128 − 2^103). */
const FLOAT32_OVERFLOW = 3.4028235677973366e38;

/**
 * Validates one number to be stored in float32: a number, not NaN, and not a finite value that
 * float32 rounds to ±Infinity (±Infinity itself passes). Throws `TypeError` (not a number, NaN) or
 * `RangeError` (overflow), the message naming `where` and `name`. Returns `x`. Not for hot paths.
 * The one rule of every class constructor, `from*` factory and `fromJSON` for a finite value beyond
 * float32: a `RangeError`, never a silent ±Infinity ({@link checkNumbers} applies it to every entry).
 */
export function checkFloat32(x: unknown, where: string, name: string): number {
  if (typeof x !== 'number' || Number.isNaN(x)) {
    throw new TypeError(`${where}: ${name} must be a number, got ${typeof x === 'number' ? x : x === null ? 'null' : typeof x}`);
  }
  if (Number.isFinite(x) && (x >= FLOAT32_OVERFLOW || x <= -FLOAT32_OVERFLOW)) {
    throw new RangeError(`${where}: ${name} = ${x} is beyond the float32 range (±3.4028235e38)`);
  }
  return x;
}

/**
 * Validates the argument of a float32 class's `from` factory: {@link checkNumbers}, then
 * {@link checkFloat32} on each entry, so a finite value that float32 would turn into ±Infinity is a
 * `RangeError` naming its index. Not for hot paths.
 */
export function checkFloat32Numbers(value: unknown, n: number, where: string, name: string, allowInfinite = false): ArrayLike<number> {
  const s = checkNumbers(value, n, where, name, allowInfinite);
  for (let i = 0; i < n; i++) checkFloat32(s[i], where, `${name}[${i}]`);
  return s;
}

/**
 * The argument rule of the matrix constructors (`new Mat3(…)`, `new Mat4(…)`): no values leave
 * `target` alone and return false (the caller writes its default, the identity); one object is a
 * source of `n` numbers (array-like or iterable, ±Infinity allowed, {@link checkFloat32Numbers});
 * otherwise exactly `n` numbers, each checked by {@link checkFloat32}. Errors name `new ${name}`.
 * Not for hot paths.
 */
export function fillMatrixArguments(target: NumArray, values: readonly unknown[], n: number, name: string): boolean {
  const count = values.length;
  if (count === 0) return false;
  const where = `new ${name}`;
  if (count === 1 && typeof values[0] === 'object' && values[0] !== null) {
    const s = checkFloat32Numbers(values[0], n, where, 'source', true);
    for (let i = 0; i < n; i++) target[i] = s[i];
    return true;
  }
  if (count !== n) throw new RangeError(`${where}: takes 0 or ${n} numbers (column-major) or one array-like (see ${name}.from), got ${count} arguments`);
  for (let i = 0; i < n; i++) target[i] = checkFloat32(values[i], where, `values[${i}]`);
  return true;
}

/**
 * The `util.inspect` text of a column-major `rows × cols` matrix: `name(` then one line per row as a
 * reader writes the matrix (row i is `m[i], m[rows + i], …`), columns aligned, then `)`.
 */
export function formatMatrix(name: string, m: ArrayLike<number>, rows: number, cols: number): string {
  const text: string[] = [];
  const width: number[] = [];
  for (let c = 0; c < cols; c++) {
    let w = 0;
    for (let r = 0; r < rows; r++) {
      const t = formatNumber(m[c * rows + r]);
      text[r * cols + c] = t;
      if (t.length > w) w = t.length;
    }
    width[c] = w;
  }
  let out = `${name}(`;
  for (let r = 0; r < rows; r++) {
    const cells: string[] = [];
    for (let c = 0; c < cols; c++) cells.push(text[r * cols + c].padStart(width[c]));
    out += `\n  ${cells.join(', ')}${r < rows - 1 ? ',' : ''}`;
  }
  return `${out}\n)`;
}

/** Degrees to radians. */
export function toRadians(degrees: number): number {
  return degrees * (Math.PI / 180);
}

/** Radians to degrees. */
export function toDegrees(radians: number): number {
  return radians * (180 / Math.PI);
}

/**
 * Validates an argument of a constructor or `from` factory: an array-like (or iterable) of exactly
 * `n` finite numbers (`allowInfinite` also admits ±Infinity, for box corners; NaN never passes).
 * Throws `TypeError` when it is not an array-like or an entry is not such a number, `RangeError`
 * when the length is wrong or an entry is a finite value beyond the float32 range (the one rule of
 * {@link checkFloat32}); each message names `where` and `name`. Returns the values as an
 * array-like to copy from. Not for hot paths.
 */
export function checkNumbers(value: unknown, n: number, where: string, name: string, allowInfinite = false): ArrayLike<number> {
  if (value === null || typeof value !== 'object') {
    throw new TypeError(`${where}: ${name} must be an array-like of ${n} numbers, got ${value === null ? 'null' : typeof value}`);
  }
  const values: ArrayLike<unknown> =
    typeof (value as ArrayLike<unknown>).length === 'number'
      ? (value as ArrayLike<unknown>)
      : Symbol.iterator in value
        ? Array.from(value as Iterable<unknown>)
        : { length: -1 };
  if (values.length < 0) throw new TypeError(`${where}: ${name} must be an array-like of ${n} numbers, got an object`);
  if (values.length !== n) throw new RangeError(`${where}: ${name} must have ${n} elements, got ${values.length}`);
  for (let i = 0; i < n; i++) {
    const v = values[i];
    if (typeof v !== 'number' || Number.isNaN(v) || (!allowInfinite && !Number.isFinite(v))) {
      throw new TypeError(`${where}: ${name}[${i}] must be a ${allowInfinite ? '' : 'finite '}number, got ${typeof v === 'number' ? v : typeof v}`);
    }
    checkFloat32(v, where, `${name}[${i}]`);
  }
  return values as ArrayLike<number>;
}

/**
 * The element count of a batch kernel: `count` when given, else `available` (the most elements
 * every array of the call holds, each counted in its own stride). Throws `RangeError` unless
 * `count` is an integer in `[0, available]`, so a kernel never reads or writes past an array.
 * Checked once per call, not per element.
 */
export function checkCount(where: string, count: number | undefined, available: number): number {
  if (count === undefined) return available;
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 0 || count > available) {
    throw new RangeError(`${where}: count must be an integer in [0, ${available}] (what the arrays hold), got ${String(count)}`);
  }
  return count;
}

// ---- The condition certificate of mat3.invert, mat4.invert, mat4.invertAffine and mat4.normalMatrix

/**
 * The componentwise condition bound at which `mat3.invert`/`mat4.invert` return null:
 * 2^24 = 1 / (float32 unit roundoff).
 */
export const SINGULAR_CONDITION = 16777216;

/** The 4×4 Hadamard certificate: `det² / Π‖column‖₂² > 2^-36` proves ρ(|a⁻¹||a|) < 2^24 (docs/inverse.md). */
export const HADAMARD_4 = 2 ** -36;
/** The 3×3 Hadamard certificate: `det² / Π‖column‖₂² > 2^-40` proves ρ(|a⁻¹||a|) < 2^24 (docs/inverse.md). */
export const HADAMARD_3 = 2 ** -40;

/**
 * The 3×3 Hadamard certificate (the hot path of the inversions) of the columns of `a` (entry (row r,
 * column c) at `a[c * stride + r]`), with `det` its determinant: true when `det² > 2^-40 · Π‖column‖₂²`,
 * which proves ρ(|a⁻¹||a|) ≤ 16·Π‖column‖₂/|det| < 2^24. False says nothing: ask {@link conditionBelow}.
 * keep in sync with src/core/mat4.ts:invertAffine, which writes it out (measured faster there);
 * checked bit for bit by test/stability/mat4.test.ts "invertAffine's linear part is mat3.invert bit for bit".
 */
export function hadamard3(a: ArrayLike<number>, stride: number, det: number): boolean {
  const a00 = a[0], a01 = a[1], a02 = a[2];
  const a10 = a[stride], a11 = a[stride + 1], a12 = a[stride + 2];
  const a20 = a[2 * stride], a21 = a[2 * stride + 1], a22 = a[2 * stride + 2];
  const h = (a00 * a00 + a01 * a01 + a02 * a02) * (a10 * a10 + a11 * a11 + a12 * a12) * (a20 * a20 + a21 * a21 + a22 * a22);
  return det * det > HADAMARD_3 * h;
}

/** Most power-iteration steps {@link conditionBelow} takes before it decides by the bounds' geometric mean. */
const CONDITION_STEPS = 64;
const CONDITION_V = /*@__PURE__*/ new Float64Array(4);
const CONDITION_W = /*@__PURE__*/ new Float64Array(4);
const CONDITION_X = /*@__PURE__*/ new Float64Array(4);

/**
 * Whether ρ(|inv|·|a|) < {@link SINGULAR_CONDITION}, for an `n`×`n` matrix `a` (n = 3 or 4; entry
 * (row r, column c) at `a[c * stride + r]`) and its inverse `inv` (column-major, `inv[c * n + r]`).
 * The cold path of the inversions, after the Hadamard certificate failed: Collatz–Wielandt bounds
 * along a power iteration on |inv|·|a|. Never accepts ρ ≥ 2^24; may refuse ρ just below it.
 * Horn & Johnson, Matrix Analysis, §8.1 (docs/inverse.md).
 */
export function conditionBelow(a: ArrayLike<number>, stride: number, inv: ArrayLike<number>, n: number): boolean {
  const L = SINGULAR_CONDITION;
  const x = CONDITION_X, v = CONDITION_V, w = CONDITION_W;
  for (let c = 0; c < n; c++) {
    let s = 0;
    for (let r = 0; r < n; r++) s += Math.abs(a[c * stride + r]);
    if (!(s > 0) || s === Infinity) return false;
    x[c] = 1 / s;
    v[c] = x[c];
  }
  // scale = Π (normalizations so far) / L^(k−1): B^k x = scale · L^(k−1) · w
  let scale = 1, lower = 0, upper = Infinity;
  for (let k = 1; k <= CONDITION_STEPS; k++) {
    // w = |inv| · (|a| · v), through the scratch w twice
    let ymax = 0;
    for (let r = 0; r < n; r++) {
      let y = 0;
      for (let c = 0; c < n; c++) y += Math.abs(a[c * stride + r]) * v[c];
      w[r] = y;
    }
    for (let r = 0; r < n; r++) CONDITION_Y[r] = w[r];
    ymax = 0;
    for (let r = 0; r < n; r++) {
      let z = 0;
      for (let c = 0; c < n; c++) z += Math.abs(inv[c * n + r]) * CONDITION_Y[c];
      w[r] = z;
      if (z > ymax) ymax = z;
    }
    if (!(ymax > 0)) return ymax === 0;
    if (!Number.isFinite(ymax)) return false;
    // one-step bounds from v (upper only when v > 0 everywhere)
    let lo = Infinity, hi = 0, positive = true, pmax = 0;
    for (let j = 0; j < n; j++) {
      if (v[j] > 0) {
        const q = w[j] / v[j];
        if (q < lo) lo = q;
        if (q > hi) hi = q;
      } else positive = false;
      const p = w[j] / x[j];
      if (p > pmax) pmax = p;
    }
    if (lo > lower) lower = lo;
    if (positive && hi < upper) upper = hi;
    // ρ ≤ (scale · L^(k−1) · pmax)^(1/k): below L when scale · pmax < L
    if (scale * pmax < L) return true;
    if (upper < L) return true;
    if (lower >= L) return false;
    for (let j = 0; j < n; j++) v[j] = w[j] / ymax;
    scale *= ymax / L;
  }
  return Math.sqrt(lower * upper) < L;
}
const CONDITION_Y = /*@__PURE__*/ new Float64Array(4);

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
