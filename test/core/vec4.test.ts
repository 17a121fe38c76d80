import { describe, expect, it } from 'vitest';
import * as vec4 from '../../src/core/vec4.js';
import * as vec3 from '../../src/core/vec3.js';
import { Rng } from '../../oracle/rng.js';
import { expectNoNaN } from '../oracle/assert.js';

describe('vec4', () => {
  it('create, fromValues, set, copy, add, scale, dot, length, lerp', () => {
    expect(Array.from(vec4.create())).toEqual([0, 0, 0, 0]);
    const a = vec4.fromValues(1, 2, 3, 4), b = vec4.fromValues(-2, 0.5, 1, 2);
    expect(a).toBeInstanceOf(Float32Array);
    expect(Array.from(vec4.set(new Float64Array(4), 1, 2, 3, 4))).toEqual([1, 2, 3, 4]);
    expect(Array.from(vec4.copy([0, 0, 0, 0], a))).toEqual([1, 2, 3, 4]);
    expect(Array.from(vec4.add(vec4.create(), a, b))).toEqual([-1, 2.5, 4, 6]);
    expect(Array.from(vec4.scale(vec4.create(), a, 2))).toEqual([2, 4, 6, 8]);
    expect(vec4.dot(a, b)).toBe(-2 + 1 + 3 + 8);
    expect(vec4.length([1, 2, 2, 4])).toBe(5);
    expect(Array.from(vec4.lerp(vec4.create(), a, b, 0))).toEqual(Array.from(a));
    expect(Array.from(vec4.lerp(vec4.create(), a, b, 1))).toEqual(Array.from(b));
    expect(Array.from(vec4.lerp(vec4.create(), a, b, 0.5))).toEqual([-0.5, 1.25, 2, 3]);
  });

  it('normalize is unit and maps 0 to 0', () => {
    const rng = new Rng(4);
    for (let i = 0; i < 1000; i++) {
      const v = Float64Array.of(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      expect(Math.abs(vec4.length(vec4.normalize(v, v)) - 1)).toBeLessThan(4e-16);
    }
    expect(Array.from(vec4.normalize(vec4.create(), [0, 0, 0, 0]))).toEqual([0, 0, 0, 0]);
  });

  it('transformMat4 + toVec3 equals vec3.transformPoint bit for bit (Float64Array out), projective matrices included', () => {
    const rng = new Rng(9);
    const h = new Float64Array(4), p = new Float64Array(3), q = new Float64Array(3);
    for (let i = 0; i < 2000; i++) {
      const m = i % 2 ? rng.projective() : rng.affine(), v = rng.vec3(-5, 5);
      vec4.toVec3(p, vec4.transformMat4(h, vec4.fromVec3(h, v, 1), m));
      vec3.transformPoint(q, v, m);
      expect(Array.from(p)).toEqual(Array.from(q));
    }
    // w = 0 through a projective row: the same limit as transformPoint
    const m = Float32Array.of(1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0);
    const v = [0, -2, 0];
    vec4.toVec3(p, vec4.transformMat4(h, vec4.fromVec3(h, v, 1), m));
    expect(Array.from(p)).toEqual(Array.from(vec3.transformPoint(q, v, m)));
  });

  it('toVec3 divides by w, is continuous in w and never NaN: at w = 0 nonzero components go to ±∞, zeros stay 0', () => {
    const out = new Float64Array(3);
    expect(Array.from(vec4.toVec3(out, [2, 4, -6, 2]))).toEqual([1, 2, -3]);
    expect(Array.from(vec4.toVec3(out, [2, 0, -6, 0]))).toEqual([Infinity, 0, -Infinity]);
    expect(Array.from(vec4.toVec3(out, [2, 0, -6, -0]))).toEqual([Infinity, 0, -Infinity]);
    // tiny w: a far point in the same direction, overflowing to the w = 0 limit
    expect(Array.from(vec4.toVec3(out, [2, 0, -6, 2 ** -1000]))).toEqual([2 ** 1001, 0, -6 * 2 ** 1000]);
    expect(Array.from(vec4.toVec3(out, [2, 0, -6, 5e-324]))).toEqual([Infinity, 0, -Infinity]);
    const rng = new Rng(2);
    for (let i = 0; i < 1000; i++) {
      const v = [rng.range(-1, 1), i % 3 ? rng.range(-1, 1) : 0, rng.range(-1, 1), [0, -0, 1e-310, -1e-320, rng.range(-1, 1)][i % 5]];
      expectNoNaN(vec4.toVec3(out, v), 'toVec3', false);
    }
  });

  it('fromVec3 makes points (w = 1) and directions (w = 0); toVec3 may alias', () => {
    const v = Float64Array.of(1, 2, 3, 0);
    expect(Array.from(vec4.fromVec3(v, v, 1))).toEqual([1, 2, 3, 1]);
    expect(Array.from(vec4.fromVec3(vec4.create(), [1, 2, 3], 0))).toEqual([1, 2, 3, 0]);
    const h = Float64Array.of(2, 4, 6, 2);
    vec4.toVec3(h, h);
    expect(Array.from(h)).toEqual([1, 2, 3, 2]);
  });
});
