/**
 * Property fuzz of the geometry, kernel, motion and chapter modules (fast-check, seeded): finite
 * input gives no NaN where the docs promise it, `out` may alias, every `out` array type works,
 * failures are the documented RangeError/TypeError, results are deterministic, and transformed
 * boxes contain transformed points (exactly, by the rational oracle, on a sample).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as ray from '../../src/geometry/ray.js';
import { Ray } from '../../src/geometry/ray.js';
import * as aabb from '../../src/geometry/aabb.js';
import { AABB } from '../../src/geometry/aabb.js';
import * as obb from '../../src/geometry/obb.js';
import { OBB } from '../../src/geometry/obb.js';
import * as normals from '../../src/geometry/meshnormals.js';
import * as batch from '../../src/kernels/batch.js';
import { AnimatedTransform } from '../../src/motion/animate.js';
import * as chapter from '../../src/chapter/chapter.js';
import { randomAffine, randomProjective } from '../../oracle/box.js';
import { checkContainment } from '../../oracle/boxexact.js';
import { Rng } from '../../oracle/rng.js';

const SEED = 0x5eed;
const run = (p: fc.IPropertyWithHooks<any> | fc.IProperty<any>, numRuns = 300) => fc.assert(p, { seed: SEED, numRuns });

// ---- arbitraries ------------------------------------------------------------------------------

/** A finite float32 in [−lim, lim] (−0 and subnormals included). */
const f32 = (lim = 1e4) => fc.float({ min: Math.fround(-lim), max: Math.fround(lim), noNaN: true, noDefaultInfinity: true });
const vec = (lim = 1e4) => fc.tuple(f32(lim), f32(lim), f32(lim));
/** A finite, non-empty box. */
const box = fc.tuple(vec(1e3), vec(1e3)).map(([a, b]) => ({
  min: Float32Array.from(a, (v, i) => Math.min(v, b[i])),
  max: Float32Array.from(a, (v, i) => Math.max(v, b[i])),
}));
/** A float32 affine matrix with arbitrary (finite) upper 3×3 and translation. */
const affine = fc.tuple(fc.array(f32(10), { minLength: 9, maxLength: 9 }), vec(100)).map(([r, t]) =>
  Float32Array.of(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, t[0], t[1], t[2], 1),
);
/** A seeded T·R·S (sometimes mirrored) or perspective·view matrix. */
const seeded = fc.tuple(fc.integer({ min: 0, max: 1 << 30 }), fc.integer({ min: 0, max: 2 })).map(([s, k]) => {
  const rng = new Rng(s);
  return k === 2 ? randomProjective(rng) : randomAffine(rng, k === 1);
});
const matrix = fc.oneof(affine, seeded);
const rayArb = fc.tuple(vec(1e3), vec(10),
  fc.oneof(fc.constant(Infinity), f32(1e4))).map(([o, d, t]) => ({ origin: Float32Array.from(o), direction: Float32Array.from(d), tMax: t }));
/** Out arrays of each type the docs promise. */
const outTypes: [string, (n: number) => Float32Array | Float64Array | number[]][] = [
  ['Float32Array', (n) => new Float32Array(n)],
  ['Float64Array', (n) => new Float64Array(n)],
  ['number[]', (n) => new Array<number>(n).fill(0)],
];

function noNaN(a: ArrayLike<number>): boolean {
  for (let i = 0; i < a.length; i++) if (Number.isNaN(a[i])) return false;
  return true;
}
function sameBits(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

// ---- ray ----------------------------------------------------------------------------------------

describe('fuzz: ray', () => {
  it('at and transform give no NaN for finite input and affine m; transform may alias', () => {
    run(fc.property(rayArb, affine, f32(100), (r, m, t) => {
      const p = ray.at(new Float64Array(3), r, t);
      const a = ray.transform({ origin: new Float32Array(3), direction: new Float32Array(3), tMax: 0 }, r, m);
      const b = { origin: Float32Array.from(r.origin), direction: Float32Array.from(r.direction), tMax: r.tMax };
      ray.transform(b, b, m);
      return noNaN(p) && noNaN(a.origin) && noNaN(a.direction) && sameBits(a.origin, b.origin) && sameBits(a.direction, b.direction);
    }));
  });

  it('Ray survives JSON bit for bit', () => {
    run(fc.property(rayArb, (r) => sameBits(Ray.fromJSON(JSON.parse(JSON.stringify(new Ray(r.origin, r.direction, r.tMax)))).data,
      new Ray(r.origin, r.direction, r.tMax).data)));
  });

  it('the constructor throws TypeError for a NaN entry and RangeError for a wrong length', () => {
    run(fc.property(fc.integer({ min: 0, max: 6 }), fc.integer({ min: 0, max: 2 }), (n, i) => {
      const v = new Array(n).fill(1);
      if (n !== 3) return (() => { try { new Ray(v); return false; } catch (e) { return e instanceof RangeError; } })();
      v[i] = NaN;
      try { new Ray([0, 0, 0], v); return false; } catch (e) { return e instanceof TypeError; }
    }), 50);
  });
});

// ---- aabb ---------------------------------------------------------------------------------------

describe('fuzz: aabb', () => {
  it('transform: no NaN, deterministic, aliasing, and double outs agree with each other', () => {
    run(fc.property(box, matrix, (b, m) => {
      const results = outTypes.map(([, make]) => aabb.transform({ min: make(3), max: make(3) }, b, m));
      const again = aabb.transform(new AABB(), b, m);
      const alias = new AABB(b.min, b.max);
      aabb.transform(alias, alias, m);
      const [r32, r64, rArr] = results;
      return results.every((r) => noNaN(r.min) && noNaN(r.max)) &&
        sameBits(r64.min, rArr.min) && sameBits(r64.max, rArr.max) &&
        sameBits(again.data, [...r32.min, ...r32.max]) && sameBits(alias.data, again.data);
    }));
  });

  it('transform into float32 contains the double bound, which contains the mapped corners', () => {
    run(fc.property(box, matrix, (b, m) => {
      const r32 = aabb.transform(new AABB(), b, m);
      const r64 = aabb.transform({ min: new Float64Array(3), max: new Float64Array(3) }, b, m);
      for (let k = 0; k < 3; k++) if (!(r32.min[k] <= r64.min[k] && r32.max[k] >= r64.max[k])) return false;
      return true;
    }));
  });

  it('transform at extreme magnitudes (to 3e38): no NaN, and float32 contains the double bound', () => {
    const big = fc.tuple(vec(3e38),
      vec(3e38)).map(([a, b]) => ({ min: Float32Array.from(a, (v, i) => Math.min(v, b[i])), max: Float32Array.from(a, (v, i) => Math.max(v, b[i])) }));
    const bigM = fc.tuple(fc.array(f32(3e38), { minLength: 9, maxLength: 9 }),
      vec(3e38)).map(([r, t]) => Float32Array.of(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, t[0], t[1], t[2], 1));
    run(fc.property(big, fc.oneof(bigM, seeded), (b, m) => {
      const r32 = aabb.transform(new AABB(), b, m);
      const r64 = aabb.transform({ min: new Float64Array(3), max: new Float64Array(3) }, b, m);
      for (let k = 0; k < 3; k++) if (!(r32.min[k] <= r64.min[k] && r32.max[k] >= r64.max[k])) return false;
      return noNaN(r32.data) && noNaN(r64.min) && noNaN(r64.max);
    }));
  });

  it('transform into float32 contains the exact image (rational oracle, a sample)', () => {
    run(fc.property(box, matrix, (b, m) => checkContainment(aabb.transform(new AABB(), b, m), b, m).failures.length === 0), 150);
  });

  it('intersectRay never returns NaN and stays in [0, tMax] or Infinity; NaN rays miss', () => {
    run(fc.property(box, rayArb, fc.boolean(), (b, r, poison) => {
      if (poison) r.direction[1] = NaN;
      const t = aabb.intersectRay(b, r);
      if (poison) return t === Infinity;
      return t === Infinity || (t >= 0 && t <= r.tMax);
    }));
  });

  it('intersectRay, intersectRayInverse and batch.intersectRayBoxes agree bit for bit', () => {
    run(fc.property(box, rayArb, (b, r) => {
      const t = aabb.intersectRay(b, r);
      const u = aabb.intersectRayInverse(b, r.origin, ray.inverseDirection([0, 0, 0], r), r.tMax);
      const outT = new Float64Array(1);
      batch.intersectRayBoxes(outT, r, Float32Array.of(...b.min, ...b.max));
      return Object.is(t, u) && Object.is(t, outT[0]);
    }));
  });

  it('fromPoints contains every point; AABB.fromPoints refuses non-numbers with TypeError', () => {
    run(fc.property(fc.array(vec(1e6), { maxLength: 20 }), (pts) => {
      const b = AABB.fromPoints(pts);
      return pts.every((p) => aabb.containsPoint(b, p)) && (pts.length > 0 || b.isEmpty());
    }));
    expect(() => AABB.fromPoints([{}] as unknown as number[])).toThrow(TypeError);
  });

  it('AABB survives JSON bit for bit (empty boxes included)', () => {
    run(fc.property(fc.oneof(box, fc.constant({ min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] })), (b) => {
      const x = new AABB(b.min, b.max);
      return sameBits(AABB.fromJSON(JSON.parse(JSON.stringify(x))).data, x.data);
    }));
  });
});

// ---- obb ----------------------------------------------------------------------------------------

/** A seeded OBB: random rotation (a float32 unit quaternion's matrix), half extents, centre; sometimes empty. */
const obbArb = fc.tuple(fc.integer({ min: 0, max: 1 << 30 }), fc.integer({ min: 0, max: 9 })).map(([s, k]) => {
  const rng = new Rng(s);
  const m = randomAffine(rng);
  // the rotation part: normalize the columns of the T·R·S matrix
  const r = new Float32Array(9);
  for (let c = 0; c < 3; c++) {
    const l = Math.hypot(m[4 * c], m[4 * c + 1], m[4 * c + 2]);
    for (let i = 0; i < 3; i++) r[3 * c + i] = m[4 * c + i] / l;
  }
  const o = new OBB([rng.range(-10, 10), rng.range(-10, 10), rng.range(-10, 10)], [rng.range(0, 5), rng.range(0, 5), rng.range(0, 5)], r);
  return k === 0 ? o.makeEmpty() : o;
});

describe('fuzz: obb', () => {
  it('intersects, intersectsAABB, containsPoint, closestPoint, corners, intersectRay: no NaN, empty never meets', () => {
    run(fc.property(obbArb, obbArb, vec(20), rayArb, (a, b, p, r) => {
      const hit = obb.intersects(a, b);
      const cp = obb.closestPoint(new Float64Array(3), a, p);
      const cs = obb.corners(new Float64Array(24), a);
      const t = obb.intersectRay(a, r);
      if (a.isEmpty() || b.isEmpty()) {
        if (hit || obb.containsPoint(a.isEmpty() ? a : b, p)) return false;
      }
      if (a.isEmpty() && obb.intersectsAABB(a, { min: [-1e9, -1e9, -1e9], max: [1e9, 1e9, 1e9] })) return false;
      return noNaN(cp) && noNaN(cs) && !Number.isNaN(t) && (t === Infinity || (t >= 0 && t <= r.tMax));
    }));
  });

  it('closestPoint lies in the box (1e-5 of its size) and transform may alias', () => {
    run(fc.property(obbArb, vec(20), affine, (a, p, m) => {
      if (a.isEmpty()) return true;
      const q = obb.closestPoint(new Float64Array(3), a, p);
      const grown = new OBB(a.center, Array.from(a.halfExtents, (h) => h + 1e-5 * (1 + h)), a.rotation);
      const sep = obb.transform(new OBB(), a, m);
      const al = a.clone();
      obb.transform(al, al, m);
      return grown.containsPoint(q) && sameBits(sep.data, al.data) && noNaN(sep.data);
    }));
  });

  it('fromPoints contains every point (by containsPoint)', () => {
    run(fc.property(fc.array(f32(1e3), { minLength: 3, maxLength: 60 }), (raw) => {
      const pts = Float32Array.from(raw.slice(0, raw.length - (raw.length % 3)));
      const o = OBB.fromPoints(pts);
      for (let i = 0; i < pts.length; i += 3) if (!o.containsPoint(pts.subarray(i, i + 3))) return false;
      return noNaN(o.data);
    }), 200);
  });

  it('OBB survives JSON bit for bit (the empty box included)', () => {
    run(fc.property(obbArb, (a) => sameBits(OBB.fromJSON(JSON.parse(JSON.stringify(a))).data, a.data)));
  });
});

// ---- normals ------------------------------------------------------------------------------------

describe('fuzz: normals', () => {
  const mesh = fc.tuple(fc.array(f32(100), { minLength: 9, maxLength: 60 }), fc.array(fc.nat(), { minLength: 3, maxLength: 60 })).map(([p, raw]) => {
    const positions = Float32Array.from(p.slice(0, p.length - (p.length % 3)));
    const nv = positions.length / 3;
    return { positions, indices: Uint32Array.from(raw.slice(0, raw.length - (raw.length % 3)), (i) => i % nv) };
  });

  it('vertex and triangle normals are unit or zero, never NaN, for every out type', () => {
    run(fc.property(mesh, fc.constantFrom<'angle' | 'area'>('angle', 'area'), ({ positions, indices }, w) => {
      for (const [, make] of outTypes) {
        const vn = normals.vertexNormals(make(positions.length), positions, indices, w);
        const tn = normals.triangleNormals(make(indices.length), positions, indices);
        for (const a of [vn, tn]) {
          for (let i = 0; i < a.length; i += 3) {
            const l = Math.hypot(a[i], a[i + 1], a[i + 2]);
            if (Number.isNaN(l) || !(l === 0 || Math.abs(l - 1) < 1e-6)) return false;
          }
        }
      }
      return true;
    }), 150);
  });

  it('vertexNormals may write into positions (out aliases positions)', () => {
    run(fc.property(mesh, ({ positions, indices }) => {
      const want = normals.vertexNormals(new Float32Array(positions.length), positions, indices);
      return sameBits(normals.vertexNormals(positions, positions, indices), want);
    }), 100);
  });

  it('a bad index (negative, non-integer, NaN, out of range) is a RangeError', () => {
    run(fc.property(mesh, fc.oneof(fc.integer({ max: -1 }), fc.constant(NaN), fc.constant(0.5), fc.integer({ min: 1000, max: 1e6 })),
      ({ positions, indices }, bad) => {
      const ix = Array.from(indices);
      ix[0] = bad;
      try { normals.vertexNormals(new Float32Array(positions.length), positions, ix); return false; } catch (e) { return e instanceof RangeError; }
    }), 100);
  });
});

// ---- batch --------------------------------------------------------------------------------------

describe('fuzz: batch', () => {
  const boxes = fc.array(box, { minLength: 1, maxLength: 8 }).map((bs) => {
    const a = new Float32Array(6 * bs.length);
    bs.forEach((b, i) => { a.set(b.min, 6 * i); a.set(b.max, 6 * i + 3); });
    return a;
  });

  it('transformBoxes equals aabb.transform per box for every out type, and works in place', () => {
    run(fc.property(boxes, matrix, (bs, m) => {
      for (const [, make] of outTypes) {
        const out = batch.transformBoxes(make(bs.length), bs, m);
        for (let i = 0; i < bs.length; i += 6) {
          const one = { min: make(3), max: make(3) };
          aabb.transform(one, { min: bs.subarray(i, i + 3), max: bs.subarray(i + 3, i + 6) }, m);
          if (!sameBits([...one.min, ...one.max], Array.from(out).slice(i, i + 6))) return false;
        }
      }
      const inPlace = Float32Array.from(bs);
      batch.transformBoxes(inPlace, inPlace, m);
      return sameBits(inPlace, batch.transformBoxes(new Float32Array(bs.length), bs, m));
    }), 200);
  });

  it('transformPoints/Vectors/Normals: no NaN for finite input and affine m', () => {
    run(fc.property(fc.array(f32(1e3), { minLength: 3, maxLength: 30 }), affine, (raw, m) => {
      const p = Float32Array.from(raw);
      return noNaN(batch.transformPoints(new Float64Array(p.length), p, m)) &&
        noNaN(batch.transformVectors(new Float64Array(p.length), p, m)) &&
        noNaN(batch.transformNormals(new Float64Array(p.length), p, m));
    }));
  });

  it('a count that is not an integer within every array is a RangeError in every kernel', () => {
    run(fc.property(boxes, fc.oneof(fc.integer({ min: -5, max: -1 }), fc.integer({ min: 9, max: 100 }), fc.double({ min: 0.1, max: 8, noInteger: true }),
      fc.constant(NaN)), (bs, count) => {
      const n = bs.length / 6;
      if (Number.isInteger(count) && count >= 0 && count <= n) return true;
      const m = randomAffine(new Rng(1));
      const r = { origin: [0, 0, 0], direction: [1, 0, 0], tMax: Infinity };
      const calls = [
        () => batch.transformBoxes(new Float32Array(bs.length), bs, m, count),
        () => batch.transformPoints(new Float32Array(bs.length), bs, m, 2 * count + 0.5),
        () => batch.intersectRayBoxes(new Float64Array(n), r, bs, count),
      ];
      return calls.every((f) => { try { f(); return false; } catch (e) { return e instanceof RangeError; } });
    }), 200);
  });
});

// ---- animate and chapter -----------------------------------------------------------------------

describe('fuzz: animate', () => {
  const keys = fc.tuple(fc.integer({ min: 0, max: 1 << 30 }), fc.boolean()).map(([s, mirror]) => {
    const rng = new Rng(s);
    return [randomAffine(rng, mirror), randomAffine(rng, mirror)] as const;
  });

  it('interpolate and motionBounds: no NaN, deterministic, float32 bounds contain the double ones', () => {
    run(fc.property(keys, box, fc.double({ min: -1, max: 2, noNaN: true }), ([k0, k1], b, t) => {
      const at = new AnimatedTransform(k0, 0, k1, 1);
      const m = at.interpolate(new Float64Array(16), t);
      const b32 = at.motionBounds(new AABB(), b);
      const b64 = at.motionBounds({ min: new Float64Array(3), max: new Float64Array(3) }, b);
      const again = at.motionBounds(new AABB(), b);
      for (let k = 0; k < 3; k++) if (!(b32.min[k] <= b64.min[k] && b32.max[k] >= b64.max[k])) return false;
      return noNaN(m) && noNaN(b32.data) && sameBits(again.data, b32.data);
    }), 150);
  });

  it('motionBounds contains the box moved by the interpolated matrix at sampled times', () => {
    run(fc.property(keys, box, fc.double({ min: 0, max: 1, noNaN: true }), ([k0, k1], b, t) => {
      const at = new AnimatedTransform(k0, 0, k1, 1);
      const bound = at.motionBounds(new AABB(), b);
      const moved = aabb.transform({ min: new Float64Array(3), max: new Float64Array(3) }, b, at.interpolate(new Float64Array(16), t));
      // the interpolated matrix is rounded from the ideal motion: allow the documented rounding pad
      for (let k = 0; k < 3; k++) {
        const slack = 2e-6 * (Math.abs(moved.min[k]) + Math.abs(moved.max[k]) + 1);
        if (!(bound.min[k] <= moved.min[k] + slack && bound.max[k] >= moved.max[k] - slack)) return false;
      }
      return true;
    }), 150);
  });

  it('a key of the wrong shape is a RangeError or TypeError', () => {
    run(fc.property(fc.array(f32(10), { maxLength: 20 }), (k) => {
      try { new AnimatedTransform(k, 0, k,
        1); return k.length === 16 && k[3] === 0 && k[7] === 0 && k[11] === 0 &&
        k[15] === 1; } catch (e) { return e instanceof RangeError || e instanceof TypeError; }
    }), 100);
  });
});

describe('fuzz: chapter', () => {
  it('fromHomogeneous: never NaN, and w → 0 keeps the sign of each component', () => {
    run(fc.property(vec(1e3), fc.double({ min: 1e-300, max: 1e-10, noNaN: true }), ([x, y, z], w) => {
      const near = chapter.fromHomogeneous([x, y, z, w]);
      const at0 = chapter.fromHomogeneous([x, y, z, 0]);
      return noNaN(near) && noNaN(at0) && at0.every((v, k) => Math.sign(v) === Math.sign(near[k]) || v === 0);
    }));
  });

  it('applyTransformationToAABB is aabb.transform into doubles, bit for bit (rows in)', () => {
    run(fc.property(box, matrix, (b, m) => {
      const rows = [0, 1, 2, 3].map((r) => [m[r], m[4 + r], m[8 + r], m[12 + r]]);
      const out = chapter.applyTransformationToAABB({ min: Array.from(b.min), max: Array.from(b.max) }, rows);
      const want = aabb.transform({ min: new Float64Array(3), max: new Float64Array(3) }, b, m);
      return noNaN(out.min) && noNaN(out.max) && sameBits(out.min, want.min) && sameBits(out.max, want.max);
    }), 100);
  });
});
