import { describe, expect, it } from 'vitest';
import { exact, toNumber, add, mul, dot3, cross3, det, cmp } from '../../oracle/exact.js';
import { ulpF32, ulpError } from '../../oracle/ulp.js';
import { Rng } from '../../oracle/rng.js';

describe('oracle tools', () => {
  it('exact() round-trips every double it is given', () => {
    const rng = new Rng(1);
    for (let i = 0; i < 5000; i++) {
      const x = rng.logMagnitude(-300, 300);
      expect(toNumber(exact(x))).toBe(x);
    }
    for (const x of [0, 1e-300, -2.2250738585072014e-308, 1, -1, 2 ** 52 + 1, 1.7976931348623157e308]) expect(toNumber(exact(x))).toBe(x);
  });
  it('rational sums are exact where doubles are not', () => {
    const s = add(exact(1e16), exact(1));
    expect(cmp(s, exact(1e16))).toBe(1);
    expect(toNumber(mul(exact(0.1), exact(10)))).toBe(1); // 0.1·10 = 1.0000000000000000555… exactly, which rounds to 1
  });
  it('dot3, cross3 and det agree with hand results', () => {
    expect(toNumber(dot3([1, 2, 3], [4, 5, 6]))).toBe(32);
    expect(cross3([1, 2, 3], [4, 5, 6]).map(toNumber)).toEqual([-3, 6, -3]);
    expect(toNumber(det([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]]))).toBe(24);
    expect(toNumber(det([[1, 2], [3, 4]]))).toBe(-2);
  });
  it('ulpF32 is the float32 spacing', () => {
    expect(ulpF32(1)).toBe(2 ** -23);
    expect(ulpF32(1.5)).toBe(2 ** -23);
    expect(ulpF32(2)).toBe(2 ** -22);
    expect(ulpF32(0)).toBe(2 ** -149);
    expect(ulpError(Math.fround(1 + 2 ** -23), 1)).toBe(1);
    expect(ulpError(NaN, 1)).toBe(Infinity);
  });
});
