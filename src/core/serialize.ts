/**
 * Values as text: the JSON number form of `toJSON`/`fromJSON` and the `util.inspect` printing of the
 * classes (docs/conventions.md, "The class contract").
 */
import { checkFloat32 } from './validate.js';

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
