/**
 * Property fuzz of the core public surface (vec3, mat3, mat4, quat, coords and the classes), seeded:
 * finite float32 input gives no NaN where the contract promises it; `out` aliasing any input gives
 * the result of a fresh `out`; Float32Array, Float64Array and number[] outputs agree (the float32
 * result is the double one rounded once); the same call gives the same bits twice; `invert` of a
 * singular matrix returns null and leaves `out` untouched; constructors and factories given anything
 * either store numbers or throw TypeError/RangeError.
 */
import fc from 'fast-check';
import { describe, it } from 'vitest';
import * as coords from '../../src/core/coords.js';
import * as mat3 from '../../src/core/mat3.js';
import { Mat3 } from '../../src/core/mat3.js';
import * as mat4 from '../../src/core/mat4.js';
import { Mat4 } from '../../src/core/mat4.js';
import * as quat from '../../src/core/quat.js';
import { Quat } from '../../src/core/quat.js';
import * as vec3 from '../../src/core/vec3.js';
import { Vec3 } from '../../src/core/vec3.js';

const SEED = 20261218;
const RUNS = 120;

/** Argument kinds: arrays of 2, 3, 4, 9, 12 or 16 float32 values, or a float32 scalar ('s'), an angle ('a', |x| ≤ 1e4), an order ('o'). */
type Kind = 2 | 3 | 4 | 9 | 12 | 16 | 's' | 'a' | 'o';
interface Fn {
  name: string;
  outs: number[]; // lengths of the out arguments, which come first
  args: Kind[];
  call: (outs: any[], args: any[]) => unknown;
  noNaN: boolean; // the contract promises no NaN for finite float32 input
}

const f32 = fc.float({ noNaN: true, noDefaultInfinity: true });
// mostly moderate values, sometimes the float32 extremes (f32 covers 0, denormals and ±3.4e38)
const value = fc.oneof({ weight: 3, arbitrary: fc.float({ min: -100, max: 100, noNaN: true }) }, { weight: 1, arbitrary: f32 });
const angle = fc.double({ min: -1e4, max: 1e4, noNaN: true });
const ORDERS = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'] as const;
const arb = (k: Kind): fc.Arbitrary<unknown> =>
  k === 's' ? value : k === 'a' ? angle : k === 'o' ? fc.constantFrom(...ORDERS) : fc.array(value,
    { minLength: k, maxLength: k }).map((a) => Float32Array.from(a));

const fns: Fn[] = [];
const add = (name: string, outs: number[], args: Kind[], call: Fn['call'], noNaN = true) => fns.push({ name, outs, args, call, noNaN });
const O = (f: (...a: any[]) => unknown) => (o: any[], a: any[]) => f(...o, ...a);

// vec3
for (const n of ['add', 'sub', 'multiply', 'min', 'max', 'cross'] as const) add(`vec3.${n}`, [3], [3, 3], O(vec3[n]));
for (const n of ['copy', 'negate', 'normalize'] as const) add(`vec3.${n}`, [3], [3], O(vec3[n]));
add('vec3.scale', [3], [3, 's'], O(vec3.scale));
add('vec3.scaleAndAdd', [3], [3, 3, 's'], O(vec3.scaleAndAdd));
add('vec3.lerp', [3], [3, 3, 's'], O(vec3.lerp));
add('vec3.transformPoint', [3], [3, 16], O(vec3.transformPoint));
add('vec3.transformVector', [3], [3, 16], O(vec3.transformVector));
add('vec3.transformNormal', [3], [3, 16], O(vec3.transformNormal));
add('vec3.transformQuat', [3], [3, 4], O(vec3.transformQuat));
add('vec3.orthonormalBasis', [3, 3], [3], O(vec3.orthonormalBasis));
add('vec3.triangleNormal', [3], [3, 3, 3], O(vec3.triangleNormal));
add('vec3.divideByW', [3], ['s', 's', 's', 's'], O(vec3.divideByW));
add('vec3.splitHighLow', [3, 3], [3], O(vec3.splitHighLow));
for (const n of ['dot', 'length', 'lengthSq', 'distance', 'distanceSq', 'angle'] as const) add(`vec3.${n}`, [], [3, 3], O(vec3[n]));
// mat3
for (const n of ['multiply'] as const) add(`mat3.${n}`, [9], [9, 9], O(mat3[n]));
for (const n of ['copy', 'transpose', 'cofactor', 'invert'] as const) add(`mat3.${n}`, [9], [9], O(mat3[n]));
add('mat3.fromMat4', [9], [16], O(mat3.fromMat4));
add('mat3.fromQuat', [9], [4], O(mat3.fromQuat));
add('mat3.fromScaling', [9], [3], O(mat3.fromScaling));
add('mat3.toMat3x3f', [12], [9], O(mat3.toMat3x3f));
add('mat3.fromMat3x3f', [9], [12], O(mat3.fromMat3x3f));
add('mat3.determinant', [], [9], O(mat3.determinant));
// mat4
for (const n of ['multiply', 'multiplyAffine'] as const) add(`mat4.${n}`, [16], [16, 16], O(mat4[n]));
for (const n of ['copy', 'transpose', 'invert', 'invertAffine', 'switchHandedness'] as const) add(`mat4.${n}`, [16], [16], O(mat4[n]));
for (const n of ['fromTranslation', 'fromScaling'] as const) add(`mat4.${n}`, [16], [3], O(mat4[n]));
for (const n of ['fromRotationX', 'fromRotationY', 'fromRotationZ'] as const) add(`mat4.${n}`, [16], ['a'], O(mat4[n]));
add('mat4.fromEuler', [16], ['a', 'a', 'a', 'o'], O(mat4.fromEuler));
add('mat4.getEuler', [3], [16, 'o'], O(mat4.getEuler));
add('mat4.fromAxisAngle', [16], [3, 'a'], O(mat4.fromAxisAngle));
add('mat4.fromQuat', [16], [4], O(mat4.fromQuat));
add('mat4.fromRotationTranslationScale', [16], [4, 3, 3], O(mat4.fromRotationTranslationScale));
add('mat4.translate', [16], [16, 3], O(mat4.translate));
add('mat4.scale', [16], [16, 3], O(mat4.scale));
add('mat4.rotate', [16], [16, 3, 'a'], O(mat4.rotate));
for (const n of ['rotateX', 'rotateY', 'rotateZ'] as const) add(`mat4.${n}`, [16], [16, 'a'], O(mat4[n]));
for (const n of ['getTranslation', 'getScaling'] as const) add(`mat4.${n}`, [3], [16], O(mat4[n]));
add('mat4.getRotation', [4], [16], O(mat4.getRotation));
add('mat4.decompose', [4, 3, 3], [16], O(mat4.decompose));
add('mat4.lookAt', [16], [3, 3, 3], O(mat4.lookAt));
add('mat4.normalMatrix', [9], [16], O(mat4.normalMatrix));
add('mat4.determinant', [], [16], O(mat4.determinant));
add('mat4.relativeToEye', [16], [16, 3], O(mat4.relativeToEye));
// quat
for (const n of ['multiply'] as const) add(`quat.${n}`, [4], [4, 4], O(quat[n]));
for (const n of ['copy', 'conjugate', 'invert', 'normalize'] as const) add(`quat.${n}`, [4], [4], O(quat[n]));
add('quat.fromAxisAngle', [4], [3, 'a'], O(quat.fromAxisAngle));
add('quat.fromEuler', [4], ['a', 'a', 'a', 'o'], O(quat.fromEuler));
add('quat.toEuler', [3], [4, 'o'], O(quat.toEuler));
add('quat.fromMat3', [4], [9], O(quat.fromMat3));
add('quat.rotateVec3', [3], [4, 3], O(quat.rotateVec3));
add('quat.slerp', [4], [4, 4, 's'], O(quat.slerp));
add('quat.nlerp', [4], [4, 4, 's'], O(quat.nlerp));
add('quat.rotationTo', [4], [3, 3], O(quat.rotationTo));
add('quat.getAxisAngle', [3], [4], O(quat.getAxisAngle));
for (const n of ['dot', 'angle'] as const) add(`quat.${n}`, [], [4, 4], O(quat[n]));
for (const n of ['length', 'lengthSq'] as const) add(`quat.${n}`, [], [4], O(quat[n]));
// coords
add('coords.polarToCartesian', [2], ['s', 'a'], O(coords.polarToCartesian));
add('coords.cartesianToPolar', [2], [2], O(coords.cartesianToPolar));
add('coords.sphericalToCartesian', [3], ['s', 'a', 'a'], O(coords.sphericalToCartesian));
add('coords.cartesianToSpherical', [3], [3], O(coords.cartesianToSpherical));
add('coords.switchHandedness', [3], [3], O(coords.switchHandedness));

type Out = Float32Array | Float64Array | number[];
const make = (kind: 'f32' | 'f64' | 'arr', n: number, fill = 0): Out =>
  kind === 'f32' ? new Float32Array(n).fill(fill) : kind === 'f64' ? new Float64Array(n).fill(fill) : new Array<number>(n).fill(fill);
const bitsEqual = (a: ArrayLike<number>, b: ArrayLike<number>) => a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));
const snapshot = (outs: Out[], r: unknown) => [...outs.flatMap((o) => Array.from(o)),
  ...(typeof r === 'number' ? [r] : typeof r === 'boolean' ? [Number(r)] : [])];
const clone = (a: unknown) => (a instanceof Float32Array ? a.slice() : a);

describe('core fuzz', () => {
  for (const f of fns) {
    const args = fc.tuple(...f.args.map(arb));
    it(`${f.name}: no NaN, deterministic, one rounding per out type`, () => {
      fc.assert(
        fc.property(args, (a) => {
          const r64 = f.call(f.outs.map((n) => make('f64', n)), a.map(clone));
          const outs64 = f.outs.map((n) => make('f64', n)), outsArr = f.outs.map((n) => make('arr', n)), outs32 = f.outs.map((n) => make('f32', n));
          const ra = f.call(outs64, a.map(clone));
          const rb = f.call(outsArr, a.map(clone));
          const rc = f.call(outs32, a.map(clone));
          const s64 = snapshot(outs64, ra);
          if (f.noNaN && s64.some(Number.isNaN)) return false;
          if (!bitsEqual(snapshot(f.outs.map(() => []), r64), snapshot(f.outs.map(() => []), ra))) return false;
          if (ra === null) return rb === null && rc === null;
          if (!bitsEqual(s64, snapshot(outsArr, rb))) return false;
          // the float32 out is the double result rounded once
          return outs32.every((o, i) => bitsEqual(o, Float32Array.from(outs64[i])));
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
    const aliasable = f.args.map((k, i) => [k, i] as const).filter(([k]) => typeof k === 'number' && f.outs.includes(k));
    if (aliasable.length === 0) continue;
    it(`${f.name}: out may alias each input`, () => {
      fc.assert(
        fc.property(args, (a) => {
          for (const [k, i] of aliasable) {
            for (let o = 0; o < f.outs.length; o++) {
              if (f.outs[o] !== k) continue;
              const fresh = f.outs.map((n) => make('f32', n));
              const rf = f.call(fresh, a.map(clone));
              const inputs = a.map(clone);
              const outs = f.outs.map((n) => make('f32', n));
              outs[o] = inputs[i] as Float32Array;
              const ra = f.call(outs, inputs);
              if ((rf === null) !== (ra === null)) return false;
              if (rf === null) {
                // a null result leaves the aliased input (its out) untouched
                if (!bitsEqual(outs[o], a[i] as Float32Array)) return false;
                continue;
              }
              if (!outs.every((x, j) => bitsEqual(x, fresh[j]))) return false;
            }
          }
          return true;
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
  }
});

describe('core fuzz: failure contracts', () => {
  const singular = (n: 3 | 4) =>
    fc.tuple(fc.array(value, { minLength: n * n, maxLength: n * n }), fc.integer({ min: 0, max: n - 1 }),
      fc.integer({ min: 0, max: n - 1 })).map(([v, c, d]) => {
      const m = Float32Array.from(v);
      // a repeated column: exactly singular
      const e = d === c ? (c + 1) % n : d;
      for (let r = 0; r < n; r++) m[e * n + r] = m[c * n + r];
      return m;
    });
  it('mat4.invert and mat4.invertAffine of a singular matrix return null and leave out untouched', () => {
    fc.assert(
      fc.property(singular(4), (m) => {
        const out = new Float32Array(16).fill(7);
        const aff = m.slice();
        aff[3] = aff[7] = aff[11] = 0; aff[15] = 1;
        // the repeated column may have been the translation: make the linear part singular too
        for (let r = 0; r < 3; r++) aff[8 + r] = aff[4 + r];
        return mat4.invert(out, m) === null && mat4.invertAffine(out, aff) === null && out.every((x) => x === 7);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
  it('mat3.invert of a singular matrix returns null and leaves out untouched', () => {
    fc.assert(
      fc.property(singular(3), (m) => {
        const out = new Float32Array(9).fill(7);
        return mat3.invert(out, m) === null && out.every((x) => x === 7);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
  const classes: [string, (...a: any[]) => Float32Array, (s: any) => Float32Array, (j: any) => Float32Array, number][] = [
    ['Vec3', (...a) => new Vec3(...a), (s) => Vec3.from(s), (j) => Vec3.fromJSON(j), 3],
    ['Quat', (...a) => new Quat(...a), (s) => Quat.from(s), (j) => Quat.fromJSON(j), 4],
    ['Mat3', (...a) => new Mat3(...a), (s) => Mat3.from(s), (j) => Mat3.fromJSON(j), 9],
    ['Mat4', (...a) => new Mat4(...a), (s) => Mat4.from(s), (j) => Mat4.fromJSON(j), 16],
  ];
  const wild = fc.oneof(fc.anything(), fc.double(), fc.array(fc.oneof(fc.double(), fc.constant(null), fc.string()), { maxLength: 17 }));
  const storesOrThrows = (make: () => Float32Array, n: number) => {
    try {
      const v = make();
      return v.length === n && v.every((x) => !Number.isNaN(x));
    } catch (e) {
      return e instanceof TypeError || e instanceof RangeError;
    }
  };
  for (const [name, ctor, from, fromJSON, n] of classes) {
    it(`new ${name}, ${name}.from and ${name}.fromJSON store numbers or throw TypeError/RangeError`, () => {
      fc.assert(
        fc.property(fc.array(wild, { maxLength: 17 }), wild, (args, one) =>
          storesOrThrows(() => ctor(...args), n) && storesOrThrows(() => ctor(one), n) && storesOrThrows(() => from(one),
            n) && storesOrThrows(() => fromJSON(one), n)),
        { seed: SEED, numRuns: 300 },
      );
    });
    it(`${name} round-trips through JSON bit for bit for any float32 values`, () => {
      fc.assert(
        fc.property(fc.array(fc.float({ noNaN: true }), { minLength: n, maxLength: n }), (v) => {
          const x = ctor(v);
          return bitsEqual(fromJSON(JSON.parse(JSON.stringify(x))), x);
        }),
        { seed: SEED, numRuns: 300 },
      );
    });
  }
});
