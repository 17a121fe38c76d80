/**
 * bench/format.ts, the one number formatter of the benchmark, the README blocks, the docs pages and
 * the tour: each page's style writes the figures it always wrote, and three-digit numbers keep their
 * trailing zeros' place (120 stays 120).
 */
import { describe, expect, it } from 'vitest';
import { CELL, CHART, README, RECORD, TOUR, formatNumber, formatTime } from '../../bench/format.js';

describe('formatNumber', () => {
  it('writes 0 as 0 and NaN as NaN in every style', () => {
    for (const s of [CELL, CHART, README, RECORD, TOUR]) {
      expect(formatNumber(0, s)).toBe('0');
      expect(formatNumber(Number.NaN, s)).toBe('NaN');
    }
  });
  it('keeps the integer digits of a three-digit number (120 is 120, not 12)', () => {
    for (const s of [CELL, RECORD, README, CHART]) {
      expect(formatNumber(120, s)).toBe('120');
      expect(formatNumber(250, s)).toBe('250');
      expect(formatNumber(100, s)).toBe('100');
    }
  });
  it('plain inside each range, exponent form outside it', () => {
    expect(formatNumber(0.0123456, CELL)).toBe('0.0123');
    expect(formatNumber(0.00123456, CELL)).toBe('1.2e-3');
    expect(formatNumber(1234.5, CELL)).toBe('1.2e+3');
    expect(formatNumber(0.00123456, RECORD)).toBe('1.23e-3');
    expect(formatNumber(0.00123456, README)).toBe('0.00123');
    expect(formatNumber(0.000123456, README)).toBe('1.2e-4');
    expect(formatNumber(1.5e9, README)).toBe('1500000000');
    expect(formatNumber(1.23456789, TOUR)).toBe('1.23457');
    expect(formatNumber(0.0000123456, TOUR)).toBe('1.23e-5');
    expect(formatNumber(2 ** 60, TOUR)).toBe(String(2 ** 60));
  });
  it('writes powers of ten with superscripts in the chart style, a mantissa of 1 dropped', () => {
    expect(formatNumber(2.5e-7, CHART)).toBe('2.5×10⁻⁷');
    expect(formatNumber(1e-7, CHART)).toBe('10⁻⁷');
    expect(formatNumber(3.33e8, CHART)).toBe('3.33×10⁸');
    expect(formatNumber(3.02e-11, CHART)).toBe('3.02×10⁻¹¹');
    expect(formatNumber(0.5, CHART)).toBe('0.5');
  });
  it('writes +Infinity in the style\'s own word', () => {
    expect(formatNumber(Infinity, CELL)).toBe('∞');
    expect(formatNumber(Infinity, CHART)).toBe('∞');
    expect(formatNumber(Infinity, RECORD)).toBe('Infinity');
    expect(formatNumber(Infinity, TOUR)).toBe('Infinity');
    expect(formatNumber(-Infinity, CELL)).toBe('-Infinity');
  });
});

describe('formatTime', () => {
  it('picks ns, µs or ms by size, at 1 µs and 1 ms', () => {
    expect(formatTime(999.994)).toBe('999.99 ns');
    expect(formatTime(1000)).toBe('1.00 µs');
    expect(formatTime(26040)).toBe('26.04 µs');
    expect(formatTime(3.79e6)).toBe('3.79 ms');
  });
  it('short: three significant digits, whole numbers from 100 up', () => {
    expect(formatTime(3.6249, 'short')).toBe('3.62 ns');
    expect(formatTime(142.4, 'short')).toBe('142 ns');
    expect(formatTime(26040, 'short')).toBe('26.0 µs');
  });
});
