/**
 * The one number formatter of the benchmark, the README blocks, the docs pages and the tour: a
 * number in plain notation inside a range of magnitudes and in exponent form outside it, and a time
 * with its unit. Each page keeps its own style (a preset below); they differ in digits and range only.
 */

/** How {@link formatNumber} writes a number. */
export interface NumberStyle {
  /** significant digits in plain notation (trailing zeros dropped) */
  digits: number;
  /** plain notation for |x| in [min, max); exponent form outside */
  min: number;
  max: number;
  /** significant digits of the mantissa in exponent form */
  expDigits: number;
  /** exponent form: `1.5e-7` (toExponential, zeros kept), or `1.5×10⁻⁷` (a mantissa of 1 dropped) */
  exponent: 'e' | 'power';
  /** integers written whole, whatever their size */
  integers?: boolean;
  /** how +Infinity is written ('Infinity' unless told); NaN and -Infinity as String(x) */
  infinity?: string;
}

/** Chart axes and tables: 3 digits from 10⁻³ to 10⁵, else `2×10⁻⁷`. */
export const CHART: NumberStyle = { digits: 3, min: 1e-3, max: 1e5, expDigits: 3, exponent: 'power', infinity: '∞' };
/** README figures: 3 digits from 10⁻³ up, else `2.4e-7`. */
export const README: NumberStyle = { digits: 3, min: 1e-3, max: Infinity, expDigits: 2, exponent: 'e' };
/** Stability cells: 3 digits from 0.01 to 1000, else `2.4e-7`. */
export const CELL: NumberStyle = { digits: 3, min: 0.01, max: 1000, expDigits: 2, exponent: 'e', infinity: '∞' };
/** Accuracy-record cells: as {@link CELL} with 3 digits in exponent form. */
export const RECORD: NumberStyle = { digits: 3, min: 0.01, max: 1000, expDigits: 3, exponent: 'e' };
/** The tour's values: integers whole, 6 digits from 10⁻⁴ up, else `2.44e-7`. */
export const TOUR: NumberStyle = { digits: 6, min: 1e-4, max: Infinity, expDigits: 3, exponent: 'e', integers: true };

const SUP: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/** `x` written in `style`; 0 is `0`, NaN `NaN`. */
export function formatNumber(x: number, style: NumberStyle): string {
  if (x === Infinity) return style.infinity ?? 'Infinity';
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  if (style.integers && Number.isInteger(x)) return String(x);
  const a = Math.abs(x);
  if (a >= style.min && a < style.max) return String(Number(x.toPrecision(style.digits)));
  if (style.exponent === 'e') return x.toExponential(style.expDigits - 1);
  const e = Math.floor(Math.log10(a));
  const m = Number((x / 10 ** e).toPrecision(style.expDigits));
  const pow = `10${[...String(e)].map((c) => SUP[c]).join('')}`;
  return m === 1 ? pow : `${m}×${pow}`;
}

/**
 * A time in ns with its unit, ns below 1 µs, µs below 1 ms, else ms: `'fixed'` gives two decimals
 * (`3.62 ns`, `26.04 µs`), `'short'` three significant digits (`3.62 ns`, `26.0 µs`, `142 ns`).
 */
export function formatTime(ns: number, style: 'fixed' | 'short' = 'fixed'): string {
  const [v, unit] = ns >= 1e6 ? [ns / 1e6, 'ms'] : ns >= 1e3 ? [ns / 1e3, 'µs'] : [ns, 'ns'];
  if (style === 'fixed') return `${v.toFixed(2)} ${unit}`;
  return `${v >= 100 ? v.toFixed(0) : v.toPrecision(3)} ${unit}`;
}
