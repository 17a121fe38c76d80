/**
 * The class contract shared by Vec3, Quat, Mat3 and Mat4: constructors store what they are given
 * or throw naming the argument, the inherited typed-array statics and methods keep working,
 * toJSON/fromJSON round-trip bit for bit, util.inspect prints the value as a reader writes it,
 * and the same idea has the same name in every class.
 */
import { inspect } from 'node:util';
import { describe, expect, it } from 'vitest';
import { Mat3 } from '../../src/core/mat3.js';
import { Mat4 } from '../../src/core/mat4.js';
import { Quat } from '../../src/core/quat.js';
import { formatNumber } from '../../src/core/serialize.js';
import { Vec3 } from '../../src/core/vec3.js';

const seq = (n: number, f: (i: number) => number = (i) => i + 1) => Array.from({ length: n }, (_, i) => f(i));
const bits = (a: ArrayLike<number>) => Array.from(new Uint32Array(Float32Array.from(a).buffer));

describe('constructors store what they are given', () => {
  it('new Vec3(x, y, z) stores the numbers; missing ones are 0', () => {
    expect(Array.from(new Vec3(1, 2, 3))).toEqual([1, 2, 3]);
    expect(Array.from(new Vec3(7))).toEqual([7, 0, 0]);
    expect(Array.from(new Vec3())).toEqual([0, 0, 0]);
  });
  it('new Quat(1, 2, 3, 4) stores [1, 2, 3, 4], not the identity; new Quat() is the identity', () => {
    expect(Array.from(new Quat(1, 2, 3, 4))).toEqual([1, 2, 3, 4]);
    expect(Array.from(new Quat())).toEqual([0, 0, 0, 1]);
    expect(Array.from(new Quat(0.5))).toEqual([0.5, 0, 0, 1]);
  });
  it('new Mat3(...9) and new Mat4(...16) store their column-major values; no arguments is the identity', () => {
    expect(Array.from(new Mat3(...seq(9)))).toEqual(seq(9));
    expect(Array.from(new Mat4(...seq(16)))).toEqual(seq(16));
    expect(Array.from(new Mat3())).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(new Mat4())).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });
  it('an array-like or iterable first argument is copied, never read as NaN', () => {
    expect(Array.from(new Vec3([1, 2, 3] as never))).toEqual([1, 2, 3]);
    expect(Array.from(new Vec3(new Set([4, 5, 6])))).toEqual([4, 5, 6]);
    expect(Array.from(new Quat([1, 2, 3, 4]))).toEqual([1, 2, 3, 4]);
    expect(Array.from(new Mat4(seq(16)))).toEqual(seq(16));
    expect(Array.from(new Mat3(new Float64Array(seq(9))))).toEqual(seq(9));
  });
  it('±Infinity and −0 are stored exactly', () => {
    expect(bits(new Vec3(Infinity, -0, -Infinity))).toEqual(bits([Infinity, -0, -Infinity]));
  });
});

describe('constructors and factories refuse bad input with a named error', () => {
  it('NaN or a non-number argument is a TypeError naming it', () => {
    expect(() => new Vec3(NaN)).toThrow(new TypeError('new Vec3: x must be a number, got NaN'));
    expect(() => new Vec3(1, '2' as never)).toThrow(new TypeError('new Vec3: y must be a number, got string'));
    expect(() => new Quat(0, 0, 0, NaN)).toThrow(new TypeError('new Quat: w must be a number, got NaN'));
    expect(() => new Mat4(...seq(15), NaN)).toThrow(new TypeError('new Mat4: values[15] must be a number, got NaN'));
    expect(() => new Mat3(...seq(8), undefined as never)).toThrow(TypeError);
  });
  it('an array argument of the wrong length is a RangeError; an array beside numbers a TypeError', () => {
    expect(() => new Vec3([1, 2] as never)).toThrow(new RangeError('new Vec3: source must have 3 elements, got 2'));
    expect(() => new Vec3([1, 2, 3] as never, 4)).toThrow(/Vec3\.from/);
    expect(() => new Mat4([1, 2, 3])).toThrow(RangeError);
  });
  it('a matrix constructor given another count of numbers is a RangeError', () => {
    expect(() => new Mat4(16)).toThrow(/takes 0 or 16 numbers/);
    expect(() => new Mat3(1, 2, 3)).toThrow(/takes 0 or 9 numbers/);
  });
  it('a finite value beyond the float32 range is a RangeError, not a stored Infinity', () => {
    expect(() => Vec3.from([1e39, 0, 0])).toThrow(new RangeError('Vec3.from: source[0] = 1e+39 is beyond the float32 range (±3.4028235e38)'));
    expect(() => new Vec3(0, -1e39)).toThrow(RangeError);
    expect(() => Quat.from([0, 0, 0, 4e38])).toThrow(RangeError);
    expect(() => Mat4.from(seq(16, (i) => (i === 3 ? 1e300 : 0)))).toThrow(/source\[3\]/);
    expect(Vec3.from([3.4028234663852886e38, 0, 0])[0]).toBe(3.4028234663852886e38);
  });
  it('from(undefined) and from(a non-array) are TypeErrors naming the argument', () => {
    expect(() => Vec3.from(undefined as never)).toThrow(new TypeError('Vec3.from: source must be an array-like of 3 numbers, got undefined'));
    expect(() => Mat3.from({ x: 1 } as never)).toThrow(new TypeError('Mat3.from: source must be an array-like of 9 numbers, got an object'));
    expect(() => Quat.from([1, 2, 3])).toThrow(new RangeError('Quat.from: source must have 4 elements, got 3'));
  });
});

describe('inherited typed-array behaviour', () => {
  it('of builds the class from exactly its count of numbers', () => {
    expect(Vec3.of(1, 2, 3)).toBeInstanceOf(Vec3);
    expect(Array.from(Vec3.of(1, 2, 3))).toEqual([1, 2, 3]);
    expect(Array.from(Mat4.of(...seq(16)))).toEqual(seq(16));
    expect(Array.from(Mat3.of(...seq(9)))).toEqual(seq(9));
    expect(Array.from(Quat.of(1, 2, 3, 4))).toEqual([1, 2, 3, 4]);
    expect(() => Vec3.of(1, 2)).toThrow(RangeError);
  });
  it('slice, map, subarray and filter give plain Float32Arrays (species)', () => {
    for (const v of [new Vec3(1, 2, 3), new Quat(1, 2, 3, 4), new Mat3(...seq(9)), new Mat4(...seq(16))]) {
      for (const r of [v.slice(1), v.map((x) => 2 * x), v.subarray(1), v.filter((x) => x > 1)]) {
        expect(r.constructor).toBe(Float32Array);
      }
      expect(Array.from(v.map((x) => 2 * x))).toEqual(Array.from(v, (x) => 2 * x));
    }
  });
});

describe('toJSON and fromJSON', () => {
  const special = [Infinity, -Infinity, -0, 0, 1.5, Math.fround(0.1), -3.4028234663852886e38, Math.fround(1e-45)];
  const cases: [string, Float32Array, (j: unknown) => Float32Array][] = [
    ['Vec3', new Vec3(Infinity, -0, -Infinity), (j) => Vec3.fromJSON(j)],
    ['Quat', new Quat(-0, Infinity, 1e-45, Math.fround(0.1)), (j) => Quat.fromJSON(j)],
    ['Mat3', new Mat3(...seq(9, (i) => special[i % special.length])), (j) => Mat3.fromJSON(j)],
    ['Mat4', new Mat4(...seq(16, (i) => special[(3 * i) % special.length])), (j) => Mat4.fromJSON(j)],
  ];
  for (const [name, v, fromJSON] of cases) {
    it(`${name} round-trips bit for bit through JSON.stringify/parse, Infinity and -0 included`, () => {
      const back = fromJSON(JSON.parse(JSON.stringify(v)));
      expect(back.constructor.name).toBe(name);
      expect(bits(back)).toEqual(bits(v));
    });
  }
  it('toJSON writes numbers, with the strings "Infinity", "-Infinity", "-0" where JSON cannot', () => {
    expect(JSON.stringify(new Vec3(Infinity, -0, 2))).toBe('["Infinity","-0",2]');
    expect(JSON.stringify({ q: new Quat() })).toBe('{"q":[0,0,0,1]}');
  });
  it('fromJSON refuses null, NaN, wrong lengths and overflowing values, naming the entry', () => {
    expect(() => Vec3.fromJSON([1, null, 3])).toThrow(/Vec3\.fromJSON: json\[1\]/);
    expect(() => Vec3.fromJSON([1, 'NaN', 3])).toThrow(TypeError);
    expect(() => Quat.fromJSON([1, 2, 3])).toThrow(new RangeError('Quat.fromJSON: json must have 4 entries, got 3'));
    expect(() => Mat3.fromJSON({})).toThrow(TypeError);
    expect(() => Vec3.fromJSON([1e39, 0, 0])).toThrow(RangeError);
  });
});

describe('util.inspect', () => {
  it('shows Vec3(1, 2, 3) with the shortest decimals of the float32 values', () => {
    expect(inspect(new Vec3(1, 2, 3))).toBe('Vec3(1, 2, 3)');
    expect(inspect(new Vec3(0.1, -0, Infinity))).toBe('Vec3(0.1, -0, Infinity)');
  });
  it('shows Quat(x, y, z, w)', () => {
    expect(inspect(new Quat(0, 0, Math.SQRT1_2, Math.SQRT1_2))).toBe('Quat(0, 0, 0.70710677, 0.70710677)');
  });
  it('shows a Mat4 as its four rows (row i = m[i], m[4 + i], m[8 + i], m[12 + i])', () => {
    const m = new Mat4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, -2.5, 3, 1);
    expect(inspect(m)).toBe('Mat4(\n  1, 0, 0,   10,\n  0, 1, 0, -2.5,\n  0, 0, 1,    3,\n  0, 0, 0,    1\n)');
  });
  it('shows a Mat3 as its three rows', () => {
    expect(inspect(new Mat3(1, 2, 3, 4, 5, 6, 7, 8, 9))).toBe('Mat3(\n  1, 4, 7,\n  2, 5, 8,\n  3, 6, 9\n)');
  });
  it('formatNumber gives the shortest text that reads back to the same float32', () => {
    for (const x of [Math.fround(0.1), Math.fround(1 / 3), Math.fround(1e-45), 3.4028234663852886e38, Math.fround(123456.789)]) {
      const t = formatNumber(x);
      expect(Math.fround(Number(t))).toBe(x);
      expect(t.replace(/e.*$/, '').replace(/[-.]/g, '').replace(/^0+/, '').length).toBeLessThanOrEqual(9);
    }
    expect(formatNumber(0.1)).toBe('0.1');
    expect(formatNumber(-0)).toBe('-0');
    expect(formatNumber(NaN)).toBe('NaN');
  });
});

describe('one vocabulary', () => {
  it('the Euclidean length is len() and lengthSq() in Vec3 and Quat; Vec3.magnitude stays as an alias', () => {
    const v = new Vec3(3, 4, 12), q = new Quat(1, 2, 2, 4);
    expect(v.len()).toBe(13);
    expect(v.lengthSq()).toBe(169);
    expect(q.len()).toBe(5);
    expect(q.lengthSq()).toBe(25);
    expect(v.magnitude).toBe(13);
    expect(v.magnitudeSq).toBe(169);
  });
  it('equals takes the same optional tolerance in every class', () => {
    const e = 1e-3;
    expect(new Vec3(1, 2, 3).equals([1, 2, 3.002])).toBe(false);
    expect(new Vec3(1, 2, 3).equals([1, 2, 3.002], e)).toBe(true);
    const q = new Quat(0, 0, Math.sin(0.01), Math.cos(0.01));
    expect(q.equals([0, 0, 0, 1])).toBe(false);
    expect(q.equals([0, 0, 0, 1], e)).toBe(true);
    expect(new Mat3().equals([1, 0, 0, 0, 1, 0, 0, 0, 1.0015])).toBe(false);
    expect(new Mat3().equals([1, 0, 0, 0, 1, 0, 0, 0, 1.0005], e)).toBe(true);
    expect(new Mat4().equals([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.0005], e)).toBe(true);
  });
  it('Quat.toEuler and rotateVec3 take an optional out last and allocate a Vec3 without one', () => {
    const q = new Quat().fromEuler(0.1, 0.2, 0.3, 'xyz');
    const e = q.toEuler('xyz');
    expect(e).toBeInstanceOf(Vec3);
    expect(e.x).toBeCloseTo(0.1, 6);
    const out = new Float64Array(3);
    expect(q.toEuler('xyz', out)).toBe(out);
    expect(Float32Array.from(out)).toEqual(Float32Array.from(e));
    const r = q.rotateVec3([1, 0, 0]);
    expect(r).toBeInstanceOf(Vec3);
    expect(q.rotateVec3([1, 0, 0], out)).toBe(out);
    expect(Float32Array.from(out)).toEqual(Float32Array.from(r));
  });
});
