import { describe, expect, it } from 'vitest';
import { approxEquals, float32Up, toDegrees, toRadians } from '../../src/core/scalar.js';
import { checkNumbers } from '../../src/core/validate.js';
import { Rng } from '../../oracle/rng.js';

describe('scalar', () => {
  it('checkNumbers accepts array-likes and iterables of n numbers and names the bad argument', () => {
    expect(Array.from(checkNumbers([1, 2, 3], 3, 'Vec3.from', 'source'))).toEqual([1, 2, 3]);
    expect(Array.from(checkNumbers(new Set([1, 2, 3]), 3, 'Vec3.from', 'source'))).toEqual([1, 2, 3]);
    expect(Array.from(checkNumbers(Float64Array.of(-Infinity, 0, Infinity), 3, 'AABB', 'min', true))).toEqual([-Infinity, 0, Infinity]);
    expect(() => checkNumbers([1, 2], 3, 'Ray', 'origin')).toThrow(new RangeError('Ray: origin must have 3 elements, got 2'));
    expect(() => checkNumbers([1, Infinity, 3], 3, 'Ray', 'origin')).toThrow(new TypeError('Ray: origin[1] must be a finite number, got Infinity'));
    expect(() => checkNumbers([1, NaN, 3], 3, 'AABB', 'min', true)).toThrow(new TypeError('AABB: min[1] must be a number, got NaN'));
    expect(() => checkNumbers([1, 1e39, 3], 3, 'Ray', 'origin')).toThrow(new RangeError('Ray: origin[1] = 1e+39 is beyond the float32 range (±3.4028235e38)'));
    expect(() => checkNumbers(new Set([-1e300, 0, 1]), 3, 'AABB', 'min', true)).toThrow(RangeError);
    expect(() => checkNumbers([1, '2', 3], 3, 'OBB', 'center')).toThrow(new TypeError('OBB: center[1] must be a finite number, got string'));
    expect(() => checkNumbers(undefined, 3, 'OBB', 'center')).toThrow(new TypeError('OBB: center must be an array-like of 3 numbers, got undefined'));
    expect(() => checkNumbers({ x: 1 }, 3, 'OBB', 'center')).toThrow(new TypeError('OBB: center must be an array-like of 3 numbers, got an object'));
  });

  it('approxEquals is relative above 1 and absolute below', () => {
    expect(approxEquals(1e6, 1e6 + 0.5)).toBe(true);
    expect(approxEquals(1e6, 1e6 + 2)).toBe(false);
    expect(approxEquals(1e-9, 5e-7)).toBe(true);
    expect(approxEquals(0, 2e-6)).toBe(false);
    expect(approxEquals(NaN, NaN)).toBe(false);
  });

  it('toRadians and toDegrees invert each other', () => {
    expect(toRadians(180)).toBe(Math.PI);
    expect(toDegrees(Math.PI)).toBe(180);
  });
});

describe('float32Up', () => {
  it('is the smallest float32 ≥ x: subnormal, normal, negative, zero, at the range limits', () => {
    const rng = new Rng(12);
    // the float32 below u, from its bits (u finite)
    const view = new DataView(new ArrayBuffer(4));
    const down = (u: number) => {
      if (u === 0) return -1.401298464324817e-45;
      view.setFloat32(0, u);
      view.setInt32(0, view.getInt32(0) + (u > 0 ? -1 : 1));
      return view.getFloat32(0);
    };
    const check = (x: number) => {
      const u = float32Up(x);
      expect(Math.fround(u)).toBe(u);
      expect(u).toBeGreaterThanOrEqual(x);
      if (Number.isFinite(u)) expect(down(u)).toBeLessThan(x);
    };
    for (let i = 0; i < 5000; i++) {
      const e = rng.int(300) - 160;
      check((rng.next() - 0.5) * 2 ** e);
    }
    expect(float32Up(Math.SQRT2 * 2 ** -149)).toBe(2 ** -148);
    expect(float32Up(2 ** -150)).toBe(2 ** -149);
    expect(float32Up(-(2 ** -150))).toBe(-0);
    expect(float32Up(1 + 2 ** -30)).toBe(1 + 2 ** -23);
    expect(float32Up(-1 - 2 ** -30)).toBe(-1);
    expect(float32Up(3.4028235e38)).toBe(Infinity);
    expect(float32Up(0.5)).toBe(0.5);
    expect(Number.isNaN(float32Up(NaN))).toBe(true);
  });
});
