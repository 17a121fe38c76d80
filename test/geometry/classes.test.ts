/**
 * The class contract of Ray, AABB, OBB and Sphere, case by case (the contract over every class is
 * test/house/classes.test.ts):
 * iterables copied exactly, factories that name a bad argument, JSON round trips bit for bit,
 * util.inspect by named parts, and allocating methods typed as the class.
 */
import { describe, expect, it } from 'vitest';
import { inspect } from 'node:util';
import { Ray } from '../../src/geometry/ray.js';
import { AABB } from '../../src/geometry/aabb.js';
import * as aabb from '../../src/geometry/aabb.js';
import { OBB } from '../../src/geometry/obb.js';
import * as obb from '../../src/geometry/obb.js';
import type { Vec3 } from '../../src/core/vec3.js';
import { Mat3 } from '../../src/core/mat3.js';
import { Sphere } from '../../src/geometry/sphere.js';
import { Frustum } from '../../src/geometry/frustum.js';

const arr = (v: ArrayLike<number>) => Array.from(v);
function* gen(...xs: number[]): Generator<number> {
  yield* xs;
}
/** Same bits: Object.is per element (−0 and ±Infinity included). */
function expectSameBits(a: ArrayLike<number>, b: ArrayLike<number>) {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) expect.fail(`element ${i}: ${a[i]} vs ${b[i]}`);
}
const roundTrip = (x: unknown) => JSON.parse(JSON.stringify(x));

describe('constructors copy iterables exactly', () => {
  // Set, generator and array-like copies of every class: test/house/classes.test.ts
  it('new Sphere(Set, r) stores the Set values (was [NaN, NaN, NaN, r])', () => {
    expect(arr(new Sphere(new Set([1, 2, 3]), 1).data)).toEqual([1, 2, 3, 1]);
    expect(arr(new Sphere(gen(4, 5, 6), 0.5).data)).toEqual([4, 5, 6, 0.5]);
  });

  it('a generator of the wrong length is a RangeError, of a string a TypeError', () => {
    expect(() => new Ray(gen(1, 2))).toThrow(RangeError);
    expect(() => new AABB(gen(1, 2, 3), gen(1, 2, 3, 4))).toThrow(/max must have 3 elements, got 4/);
    expect(() => new OBB(new Set(['a', 'b', 'c']) as unknown as Set<number>)).toThrow(TypeError);
  });
});

describe('factories name a bad argument', () => {
  it("AABB.fromPoints(['1','2','3']) is a TypeError (was [1, ∞, ∞, 3, −∞, −∞])", () => {
    expect(() => AABB.fromPoints(['1', '2', '3'] as unknown as number[])).toThrow(/AABB\.fromPoints: points\[0\]/);
  });

  it('AABB.fromPoints(undefined), a NaN coordinate or a short point: TypeError / RangeError', () => {
    expect(() => AABB.fromPoints(undefined as unknown as number[])).toThrow(TypeError);
    expect(() => AABB.fromPoints([1, NaN, 3])).toThrow(/points\[1\]/);
    expect(() => AABB.fromPoints([[1, 2, 3], [1, 2]])).toThrow(RangeError);
    expect(AABB.fromPoints([]).isEmpty()).toBe(true);
  });

  it('OBB.fromAABB(box, m of length 3) is a RangeError naming m (was a NaN centre)', () => {
    expect(() => OBB.fromAABB({ min: [0, 0, 0], max: [1, 1, 1] }, [1, 2, 3])).toThrow(/OBB\.fromAABB: m must have 16 elements, got 3/);
  });

  it('OBB.fromAABB(undefined) and OBB.fromPoints(undefined / NaN) are TypeErrors naming the argument', () => {
    expect(() => OBB.fromAABB(undefined as unknown as aabb.AABBLike)).toThrow(/OBB\.fromAABB: box/);
    expect(() => OBB.fromAABB({ min: [0, 0], max: [1, 1, 1] })).toThrow(/box\.min must have 3 elements/);
    expect(() => OBB.fromPoints(undefined as unknown as number[])).toThrow(/OBB\.fromPoints: points/);
    expect(() => OBB.fromPoints([0, 0, NaN])).toThrow(/points\[2\]/);
  });
});

describe('factories follow the one rule for finite values beyond float32 (RangeError naming the entry)', () => {
  it('AABB, OBB, Sphere and Frustum factories refuse 1e39 (they stored ±Infinity or NaN)', () => {
    const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    expect(() => AABB.fromPoints([0, 1e39, 0])).toThrow(/AABB\.fromPoints: points\[1\] = 1e\+39 is beyond the float32 range/);
    expect(() => AABB.fromPoints([[0, 0, 0], [0, 0, -1e39]])).toThrow(RangeError);
    expect(() => OBB.fromPoints([0, 0, 0, 1e39, 0, 0])).toThrow(/points\[3\]/);
    expect(() => OBB.fromAABB({ min: [0, 0, 0], max: [1e39, 1, 1] })).toThrow(/box\.max\[0\]/);
    expect(() => OBB.fromAABB({ min: [0, 0, 0], max: [1, 1, 1] }, id.map((x, i) => (i === 12 ? 1e39 : x)))).toThrow(/m\[12\]/);
    expect(() => Sphere.fromPoints([0, 0, 0, 1e39, 0, 0])).toThrow(/Sphere\.fromPoints: points\[3\]/);
    expect(() => Sphere.fromPointsMinimal([0, 0, 0, 0, -1e39, 0])).toThrow(RangeError);
    expect(() => Sphere.fromAABB({ min: [0, 0, 0], max: [1, 1e39, 1] })).toThrow(/box\.max\[1\]/);
    expect(() => Sphere.fromPoints([0, 0, NaN])).toThrow(TypeError);
    expect(() => Sphere.fromPoints([0, 0])).toThrow(RangeError);
    expect(() => Frustum.fromMatrix(id.map((x, i) => (i === 5 ? -1e39 : x)))).toThrow(/m\[5\]/);
    // ±Infinity where the class allows it, and the largest float32, still pass
    expect(Sphere.fromAABB({ min: [0, 0, 0], max: [Infinity, 1, 1] }).radius).toBe(Infinity);
    expect(AABB.fromPoints([3.4028234663852886e38, 0, 0]).max[0]).toBe(3.4028234663852886e38);
  });
});

describe('toJSON / fromJSON round-trip bit for bit', () => {
  it('a Ray with tMax = Infinity and −0 components', () => {
    const r = new Ray([-0, 1.5, -2], [0, -0, 1], Infinity);
    const back = Ray.fromJSON(roundTrip(r));
    expectSameBits(back.data, r.data);
    expect(back).toBeInstanceOf(Ray);
  });

  it('an empty AABB (±Infinity corners) and one with −0', () => {
    expectSameBits(AABB.fromJSON(roundTrip(new AABB())).data, new AABB().data);
    const b = new AABB([-0, -1, 0.1], [0, Infinity, 3]);
    expectSameBits(AABB.fromJSON(roundTrip(b)).data, b.data);
  });

  it('an OBB, and the empty OBB with −Infinity half extents', () => {
    const o = new OBB([1, -0, 3], [0.5, 1, 2], [0, 1, 0, -1, 0, -0, 0, 0, 1]);
    expectSameBits(OBB.fromJSON(roundTrip(o)).data, o.data);
    const e = obb.create();
    expectSameBits(OBB.fromJSON(roundTrip(e)).data, e.data);
  });

  it('random float32 contents survive JSON exactly', () => {
    const f = new Float32Array(15);
    for (let i = 0; i < 200; i++) {
      for (let k = 0; k < 15; k++) f[k] = (Math.sin(i * 15 + k) * 1e3) / (k + 1);
      const o = new OBB(f.subarray(0, 3), f.subarray(3, 6), f.subarray(6, 15));
      expectSameBits(OBB.fromJSON(roundTrip(o)).data, o.data);
      const r = new Ray(f.subarray(0, 3), f.subarray(3, 6), f[6]);
      expectSameBits(Ray.fromJSON(roundTrip(r)).data, r.data);
    }
  });

  it('fromJSON refuses other shapes with TypeError / RangeError', () => {
    expect(() => Ray.fromJSON(null)).toThrow(TypeError);
    expect(() => Ray.fromJSON({ origin: [0, 0, 0], direction: [0, 0, 1], tMax: 'far' })).toThrow(/tMax/);
    expect(() => AABB.fromJSON({ min: [0, 0], max: [1, 1, 1] })).toThrow(RangeError);
    expect(() => OBB.fromJSON({ center: [0, 0, 0], halfExtents: [1, 1, 1] })).toThrow(/rotation/);
  });
});

describe('util.inspect shows named parts', () => {
  it('Ray { origin: Vec3(…), direction: Vec3(…), tMax: … }', () => {
    expect(inspect(new Ray([1, 2, 3], [0, 0, -1]))).toBe('Ray { origin: Vec3(1, 2, 3), direction: Vec3(0, 0, -1), tMax: Infinity }');
  });

  it('AABB { min: Vec3(…), max: Vec3(…) } with no duplicated data', () => {
    expect(inspect(new AABB([0, -0, 1], [2, 3, 4]))).toBe('AABB { min: Vec3(0, -0, 1), max: Vec3(2, 3, 4) }');
    expect(inspect(new AABB())).toBe('AABB { min: Vec3(Infinity, Infinity, Infinity), max: Vec3(-Infinity, -Infinity, -Infinity) }');
  });

  it('OBB { center, halfExtents, rotation }', () => {
    expect(inspect(new OBB([1, 2, 3],
      [1, 1, 1]))).toBe('OBB { center: Vec3(1, 2, 3), halfExtents: Vec3(1, 1, 1), rotation: Mat3(\n  1, 0, 0,\n  0, 1, 0,\n  0, 0, 1\n) }');
  });

  it('OBB rotation prints as Mat3 does (rows, float32 shortest)', () => {
    const o = new OBB([0.1, 0, 0], [1, 1, 1], [0, 1, 0, -1, 0, 0, 0, 0, 1]);
    const rotation = new Mat3(o.data.subarray(6, 15));
    expect(inspect(o)).toBe(`OBB { center: Vec3(0.1, 0, 0), halfExtents: Vec3(1, 1, 1), rotation: ${inspect(rotation)} }`);
  });
});

describe('allocating methods return the class', () => {
  it('ray.at(2).y, box.center().x, obb.closestPoint(p).z (typed as Vec3 under strict)', () => {
    const r = new Ray([0, 1, 0], [0, 1, 0]);
    const y: number = r.at(2).y;
    expect(y).toBe(3);
    const c: Vec3 = new AABB([0, 0, 0], [2, 4, 6]).center();
    expect(c.x).toBe(1);
    expect(new AABB([0, 0, 0], [2, 4, 6]).extents().z).toBe(3);
    expect(new OBB([0, 0, 0], [1, 1, 1]).closestPoint([0, 0, 5]).z).toBe(1);
    const into = new Float64Array(3);
    expect(r.at(1, into)).toBe(into);
  });
});

describe('create() of both box modules is the empty box', () => {
  it('aabb.create() and obb.create() are empty', () => {
    expect(aabb.create().isEmpty()).toBe(true);
    expect(obb.create().isEmpty()).toBe(true);
  });
});
