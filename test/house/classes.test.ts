/**
 * The class contract, run over every class that src/modules.json lists (a class without an entry
 * in CONTRACTS fails here): constructors copy iterables (a Set, a generator) exactly, refuse NaN
 * (TypeError) and a finite value beyond float32 (RangeError: the one rule of validate.checkFloat32),
 * toJSON/fromJSON round-trip bit for bit (±Infinity and −0 included), clone is an equal copy, and
 * util.inspect prints named parts. The messages and per-class details are in test/core/classes.test.ts
 * and test/geometry/classes.test.ts.
 */
import { readFileSync } from 'node:fs';
import { inspect } from 'node:util';
import { describe, expect, it } from 'vitest';
import { fromBoxes, fromTriangles } from '../../src/accel/bvh.js';

interface ModuleEntry {
  name: string;
  source: string;
  classes: string[];
}
const MODULES = (JSON.parse(readFileSync(new URL('../../src/modules.json', import.meta.url), 'utf8')) as { modules: ModuleEntry[] }).modules;

type AnyClass = any;
type Instance = { clone(): Instance; toJSON(): unknown };

interface Contract {
  /** the constructor's array arguments (values as stored) and its scalar arguments after them */
  arrays: number[][];
  scalars: number[];
  /** calls the constructor: `args` = arrays (as given, any iterable) then scalars, in the class's order */
  construct(C: AnyClass, args: unknown[]): Instance;
  /** what the instance stores, in the order of `arrays` then `scalars` */
  stored(x: Instance): number[];
  /** a value holding ±Infinity and −0 where the class allows them */
  special(C: AnyClass): Instance;
}

const data = (x: Instance) => Array.from((x as unknown as { data: Float32Array }).data);
const typed = (x: Instance) => Array.from(x as unknown as Float32Array);
const spread = (C: AnyClass, args: unknown[]) => new C(...args);
const translation = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

const CONTRACTS: Record<string, Contract> = {
  Vec3: { arrays: [[1, -2, 3.5]], scalars: [], construct: spread, stored: typed, special: (C) => new C(Infinity, -0, -Infinity) },
  Quat: { arrays: [[0.5, -1, 2, 4]], scalars: [], construct: spread, stored: typed, special: (C) => new C(-0, Infinity, 1e-45, -Infinity) },
  Mat3: {
    arrays: [[1, 2, 3, 4, 5, 6, 7, 8, 9]],
    scalars: [],
    construct: spread,
    stored: typed,
    special: (C) => new C(Infinity, -0, 0, 1, -Infinity, 2, 3, 4, 5),
  },
  Mat4: {
    arrays: [[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]],
    scalars: [],
    construct: spread,
    stored: typed,
    special: (C) => new C(Infinity, -0, 0, 1, -Infinity, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12),
  },
  Ray: {
    arrays: [
      [1, 2, 3],
      [0, 1, -0.5],
    ],
    scalars: [5],
    construct: spread,
    stored: data,
    special: (C) => new C([-0, 1.5, -2], [0, -0, 1], Infinity),
  },
  AABB: {
    arrays: [
      [1, 2, 3],
      [4, 5, 6],
    ],
    scalars: [],
    construct: spread,
    stored: data,
    special: (C) => new C([-Infinity, -0, 1], [Infinity, 0, 2]),
  },
  OBB: {
    arrays: [
      [1, 2, 3],
      [4, 5, 6],
      [0, 1, -0.5, -1, 0.25, 0.75, 0.125, 0.375, 1],
    ],
    scalars: [],
    construct: spread,
    stored: data,
    special: (C) => new C([1, -0, 3], [0.5, 1, 2], [0, 1, 0, -1, 0, -0, 0, 0, 1]),
  },
  Sphere: { arrays: [[1, 2, 3]], scalars: [4], construct: spread, stored: data, special: (C) => new C([-0, 1, 2], Infinity) },
  Frustum: {
    arrays: [Array.from({ length: 24 }, (_, i) => (i % 2 ? -1 : 1) * (i + 1))],
    scalars: [],
    construct: spread,
    stored: data,
    special: (C) => new C(Array.from({ length: 24 }, (_, i) => (i === 3 ? Infinity : i === 7 ? -Infinity : i === 1 ? -0 : i))),
  },
  AnimatedTransform: {
    arrays: [translation(1, 2, 3), translation(-4, 5, 6.5)],
    scalars: [0, 2],
    construct: (C, [start, end, t0, t1]) => new C(start, t0, end, t1),
    stored: (x) => {
      const j = x.toJSON() as { start: unknown[]; startTime: unknown; end: unknown[]; endTime: unknown };
      return [...j.start, ...j.end, j.startTime, j.endTime].map((v) => (v === '-0' ? -0 : Number(v)));
    },
    special: (C) => new C(translation(-0, 1, 2), -0, translation(3, -0, 4), 1.5),
  },
  // A tree is built by its factory (the constructor takes a built tree's arrays as they are): the
  // contract's arguments are the factory's arrays, and what it stores is the primitives it reads.
  // An array-like is referenced (never copied, never written); a Set or generator is read once into
  // a Float64Array. clone() copies the tree over the same primitives; toJSON() writes the node
  // boxes, links and order with the primitives, so fromJSON stands alone.
  MeshBVH: {
    arrays: [
      [1, -2, 3.5, 4, 5, 6, 7, 8.5, -9, 10, 11, 12],
      [0, 1, 2, 3, 1, 2],
    ],
    scalars: [],
    construct: (_C, [positions, indices]) => fromTriangles(positions as number[], indices as number[]),
    stored: (x) => {
      const t = x as unknown as { positions: ArrayLike<number>; indices: ArrayLike<number> | null };
      return [...Array.from(t.positions), ...(t.indices === null ? [] : Array.from(t.indices))];
    },
    special: () => fromTriangles([-0, 1, 2, 3, -0, 4, 5, 6, -0, 3.4028234663852886e38, 7, 8], [0, 1, 2, 1, 2, 3]),
  },
  BoxBVH: {
    arrays: [[1, -2, 3.5, 4, 5, 6, -1, -1.5, -4, 0.5, 0.25, 2]],
    scalars: [],
    construct: (_C, [boxes]) => fromBoxes(boxes as number[]),
    stored: (x) => Array.from((x as unknown as { boxes: ArrayLike<number> }).boxes),
    special: () => fromBoxes([-Infinity, -0, 1, Infinity, 0, 2, 5, -0, -Infinity, 6, 1, Infinity]),
  },
};

function* generate(xs: number[]): Generator<number> {
  yield* xs;
}
/** Same bits: Object.is per element (−0 and ±Infinity included). */
function expectSameBits(a: readonly number[], b: readonly number[], what: string) {
  expect(a.length, what).toBe(b.length);
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) expect.fail(`${what}: element ${i}: ${a[i]} vs ${b[i]}`);
}
const sameBits = (x: Instance, y: Instance, c: Contract) => expectSameBits(c.stored(x), c.stored(y), 'stored');

const classes = MODULES.flatMap((m) => m.classes.map((name) => ({ module: m, name })));

describe('every class in src/modules.json keeps the class contract', () => {
  it('every class listed has a contract entry here, and every entry is a listed class', () => {
    expect(classes.length).toBeGreaterThanOrEqual(10);
    for (const { name } of classes) expect(CONTRACTS[name], `${name} has no entry in CONTRACTS`).toBeDefined();
    for (const name of Object.keys(CONTRACTS)) expect(classes.map((c) => c.name)).toContain(name);
  });

  for (const { module, name } of classes) {
    const c = CONTRACTS[name];
    const load = async (): Promise<AnyClass> => (await import(`../../src/${module.source.replace(/\.ts$/, '.js')}`))[name];
    const args = (wrap: (xs: number[]) => unknown, arrays = c?.arrays ?? [], scalars = c?.scalars ?? []) => [...arrays.map(wrap), ...scalars];

    describe(name, () => {
      it('copies array-likes, Sets and generators exactly', async () => {
        const C = await load();
        const want = [...c.arrays.flat(), ...c.scalars];
        const asSet = (xs: number[]) => new Set(xs);
        for (const wrap of [(xs: number[]) => xs, (xs: number[]) => Float64Array.from(xs), generate, asSet]) {
          // a Set keeps distinct values only: used where each argument's values are distinct
          if (wrap === asSet && !c.arrays.every((xs) => new Set(xs).size === xs.length)) continue;
          expectSameBits(
            c.stored(c.construct(C, args(wrap))),
            want,
            `${name} from ${wrap === asSet ? 'Set' : wrap === generate ? 'a generator' : 'an array-like'}`,
          );
        }
      });

      it('refuses NaN in any argument with a TypeError', async () => {
        const C = await load();
        for (let a = 0; a < c.arrays.length; a++) {
          const arrays = c.arrays.map((xs, i) => (i === a ? xs.map((x, k) => (k === 1 ? NaN : x)) : xs));
          expect(
            () =>
              c.construct(
                C,
                args((xs) => xs, arrays),
              ),
            `${name}: NaN in array argument ${a}`,
          ).toThrow(TypeError);
          expect(() => c.construct(C, args(generate, arrays)), `${name}: NaN in generated argument ${a}`).toThrow(TypeError);
        }
        for (let s = 0; s < c.scalars.length; s++) {
          const scalars = c.scalars.map((x, i) => (i === s ? NaN : x));
          expect(
            () =>
              c.construct(
                C,
                args((xs) => xs, c.arrays, scalars),
              ),
            `${name}: NaN scalar ${s}`,
          ).toThrow(TypeError);
        }
      });

      it('refuses a finite value beyond float32 (1e39, −1e300) with a RangeError, never a stored ±Infinity', async () => {
        const C = await load();
        for (const big of [1e39, -1e300]) {
          for (let a = 0; a < c.arrays.length; a++) {
            for (const k of [0, c.arrays[a].length - 1]) {
              const arrays = c.arrays.map((xs, i) => (i === a ? xs.map((x, j) => (j === k ? big : x)) : xs));
              expect(
                () =>
                  c.construct(
                    C,
                    args((xs) => xs, arrays),
                  ),
                `${name}: ${big} at argument ${a}[${k}]`,
              ).toThrow(RangeError);
            }
          }
          for (let s = 0; s < c.scalars.length; s++) {
            // a later time must not come before an earlier one: scale both for AnimatedTransform
            const scalars = c.scalars.map((x, i) => (i === s || name === 'AnimatedTransform' ? (big > 0 ? big : i === 0 ? big : 0) : x));
            expect(
              () =>
                c.construct(
                  C,
                  args((xs) => xs, c.arrays, scalars),
                ),
              `${name}: ${big} as scalar ${s}`,
            ).toThrow(RangeError);
          }
        }
        // and the largest float32 itself is stored
        const arrays = c.arrays.map((xs, i) => (i === 0 ? xs.map((x, j) => (j === 0 ? 3.4028234663852886e38 : x)) : xs));
        if (name !== 'AnimatedTransform')
          expect(
            c.stored(
              c.construct(
                C,
                args((xs) => xs, arrays),
              ),
            )[0],
          ).toBe(3.4028234663852886e38);
      });

      it('round-trips through JSON.stringify / fromJSON bit for bit, ±Infinity and −0 included', async () => {
        const C = await load();
        for (const x of [
          c.construct(
            C,
            args((xs) => xs),
          ),
          c.special(C),
        ]) {
          const back = C.fromJSON(JSON.parse(JSON.stringify(x)));
          expect(back).toBeInstanceOf(C);
          sameBits(back, x, c);
        }
      });

      it('clone is an equal copy of the same class, not the same object', async () => {
        const C = await load();
        for (const x of [
          c.construct(
            C,
            args((xs) => xs),
          ),
          c.special(C),
        ]) {
          const y = x.clone();
          expect(y).toBeInstanceOf(C);
          expect(y).not.toBe(x);
          sameBits(y, x, c);
        }
      });

      it('util.inspect names the class and shows the stored values, not a raw typed array', async () => {
        const C = await load();
        const text = inspect(
          c.construct(
            C,
            args((xs) => xs),
          ),
        );
        expect(text.startsWith(name === 'Quat' ? 'Quat(' : name)).toBe(true);
        expect(text).not.toMatch(/Float32Array|Float64Array|\[Array\]|data:/);
        expect(text).toContain(name === 'AnimatedTransform' ? 'startTime: 0' : String(c.arrays[0][1]));
      });
    });
  }
});
