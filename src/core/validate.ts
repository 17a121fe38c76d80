/**
 * Argument validation of the constructors and `from*` factories (docs/conventions.md, "Bad input"),
 * and the count rule of the batch kernels. Not for hot paths.
 */
import type { NumArray } from './scalar.js';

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
