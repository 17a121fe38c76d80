/**
 * Exact rational arithmetic on doubles (and so on float32 values) with BigInt. Independent of src.
 * A finite double is m · 2^e exactly; a Rational is num / 2^shift or num / den.
 */

export interface Rational {
  num: bigint;
  den: bigint; // > 0
}

const f64 = new Float64Array(1);
const u64 = new BigUint64Array(f64.buffer);

/** `[mant, exp]` with `mant · 2^exp = x` exactly (mant signed), for a finite non-zero double. */
export function split(x: number): [bigint, number] {
  f64[0] = x;
  const bits = u64[0];
  const expBits = Number((bits >> 52n) & 0x7ffn);
  let mant = bits & ((1n << 52n) - 1n);
  if (expBits !== 0) mant |= 1n << 52n;
  return [bits >> 63n ? -mant : mant, expBits === 0 ? -1074 : expBits - 1075];
}

/** The exact value of a finite double as a rational. */
export function exact(x: number): Rational {
  if (!Number.isFinite(x)) throw new RangeError(`exact(): ${x} is not finite`);
  if (x === 0) return { num: 0n, den: 1n };
  const [mant, e] = split(x);
  return e >= 0 ? { num: mant * (1n << BigInt(e)), den: 1n } : reduce({ num: mant, den: 1n << BigInt(-e) });
}

function gcd(a: bigint, b: bigint): bigint {
  if (a < 0n) a = -a;
  while (b) [a, b] = [b, a % b];
  return a;
}

export function reduce(r: Rational): Rational {
  const g = gcd(r.num, r.den);
  return g > 1n ? { num: r.num / g, den: r.den / g } : r;
}

export function add(a: Rational, b: Rational): Rational {
  return reduce({ num: a.num * b.den + b.num * a.den, den: a.den * b.den });
}
export function sub(a: Rational, b: Rational): Rational {
  return reduce({ num: a.num * b.den - b.num * a.den, den: a.den * b.den });
}
export function mul(a: Rational, b: Rational): Rational {
  return reduce({ num: a.num * b.num, den: a.den * b.den });
}
export function div(a: Rational, b: Rational): Rational {
  if (b.num === 0n) throw new RangeError('division by zero');
  const s = b.num < 0n ? -1n : 1n;
  return reduce({ num: s * a.num * b.den, den: s * a.den * b.num });
}
export function neg(a: Rational): Rational {
  return { num: -a.num, den: a.den };
}
export function cmp(a: Rational, b: Rational): number {
  const d = a.num * b.den - b.num * a.den;
  return d > 0n ? 1 : d < 0n ? -1 : 0;
}
export function sign(a: Rational): number {
  return a.num > 0n ? 1 : a.num < 0n ? -1 : 0;
}
export const ZERO: Rational = { num: 0n, den: 1n };
export const ONE: Rational = { num: 1n, den: 1n };

/** The double nearest to a rational (correctly rounded for the magnitudes tests use). */
export function toNumber(r: Rational): number {
  if (r.num === 0n) return 0;
  const neg = r.num < 0n;
  const n = neg ? -r.num : r.num;
  const d = r.den;
  // scale so the quotient has 64+ significant bits, then let Number() round it
  const shift = BigInt(d.toString(2).length - n.toString(2).length + 66);
  let q: bigint;
  if (shift >= 0n) q = (n << shift) / d;
  else q = n / (d << -shift);
  // sticky bit keeps the final rounding correct
  const rem = shift >= 0n ? (n << shift) % d : n % (d << -shift);
  if (rem !== 0n) q |= 1n;
  // scale in two steps so neither factor overflows or underflows on its own
  // (results in the double denormal range may be rounded twice; tests do not go there)
  const s = -Number(shift);
  const h = Math.trunc(s / 2);
  const v = Number(q) * Math.pow(2, h) * Math.pow(2, s - h);
  return neg ? -v : v;
}

/** Exact dot product of two 3-vectors of doubles. */
export function dot3(a: ArrayLike<number>, b: ArrayLike<number>): Rational {
  let s = ZERO;
  for (let i = 0; i < 3; i++) s = add(s, mul(exact(a[i]), exact(b[i])));
  return s;
}

/** Exact cross product of two 3-vectors of doubles. */
export function cross3(a: ArrayLike<number>, b: ArrayLike<number>): Rational[] {
  const A = [exact(a[0]), exact(a[1]), exact(a[2])];
  const B = [exact(b[0]), exact(b[1]), exact(b[2])];
  return [
    sub(mul(A[1], B[2]), mul(A[2], B[1])),
    sub(mul(A[2], B[0]), mul(A[0], B[2])),
    sub(mul(A[0], B[1]), mul(A[1], B[0])),
  ];
}

/** Exact determinant of an n×n matrix given as rows of doubles (Bareiss-free cofactor expansion; n ≤ 4). */
export function det(rows: number[][]): Rational {
  const n = rows.length;
  const M = rows.map((r) => r.map(exact));
  const rec = (m: Rational[][]): Rational => {
    if (m.length === 1) return m[0][0];
    if (m.length === 2) return sub(mul(m[0][0], m[1][1]), mul(m[0][1], m[1][0]));
    let s = ZERO;
    for (let j = 0; j < m.length; j++) {
      const minor = m.slice(1).map((r) => r.filter((_, k) => k !== j));
      const t = mul(m[0][j], rec(minor));
      s = j % 2 ? sub(s, t) : add(s, t);
    }
    return s;
  };
  if (n === 0) return ONE;
  return rec(M);
}

/** Exact product of two column-major 4×4 matrices of doubles, each element rounded once to double. */
export function mulMat4(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = ZERO;
      for (let k = 0; k < 4; k++) s = add(s, mul(exact(a[k * 4 + r]), exact(b[c * 4 + k])));
      out[c * 4 + r] = toNumber(s);
    }
  }
  return out;
}
