import { describe, expect, it } from 'vitest';
import { mat4 as glMat4 } from 'gl-matrix';
import { mat4 as wMat4 } from 'wgpu-matrix';
import * as mat4 from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { report } from '../../oracle/report.js';

const N = 20000;

/** Counts inputs where the two float32 matrices differ in any element (bit for bit, −0 ≠ +0 aside). */
function differences(n: number, seed: number, gen: (r: Rng) => unknown[], ours: (out: Float32Array, ...a: any[]) => unknown,
  theirs: (out: Float32Array, ...a: any[]) => unknown): number {
  const rng = new Rng(seed);
  const a = new Float32Array(16), b = new Float32Array(16);
  let bad = 0;
  for (let i = 0; i < n; i++) {
    const args = gen(rng);
    ours(a, ...args);
    theirs(b, ...args);
    for (let k = 0; k < 16; k++) {
      if (Number.isNaN(a[k]) || a[k] !== b[k]) { bad++; break; }
    }
  }
  return bad;
}

const perspectiveArgs = (infinite: boolean) => (r: Rng) => {
  const near = Math.abs(r.logMagnitude(-3, 1));
  return [r.range(0.05, 3), r.range(0.2, 5), near, infinite ? Infinity : near * Math.pow(10, r.range(0.2, 7))];
};
const frustumArgs = (r: Rng) => {
  const l = r.range(-10, 1), b = r.range(-10, 1), near = Math.abs(r.logMagnitude(-3, 1));
  return [l, l + r.range(0.01, 20), b, b + r.range(0.01, 20), near, near * Math.pow(10, r.range(0.2, 6))];
};

describe('camera matrices are the peers\' matrices, element for element', () => {
  it('perspectiveReverseZ equals wgpu-matrix 3.4.2 perspectiveReverseZ (finite far and the infinite default)', () => {
    const finite = differences(N, 1101, perspectiveArgs(false), mat4.perspectiveReverseZ,
      (o, fovy, aspect, n, f) => wMat4.perspectiveReverseZ(fovy, aspect, n, f, o));
    const infinite = differences(N, 1102, perspectiveArgs(true), (o, fovy, aspect, n) => mat4.perspectiveReverseZ(o, fovy, aspect, n),
      (o, fovy, aspect, n) => wMat4.perspectiveReverseZ(fovy, aspect, n, undefined, o));
    expect(finite).toBe(0);
    expect(infinite).toBe(0);
    report({ module: 'mat4', fn: 'perspectiveReverseZ', inputs: `${2 * N} random (finite and infinite far)`,
      metric: 'inputs where any element differs from wgpu-matrix 3.4.2', worst: finite + infinite, samples: 2 * N, bound: 0 });
  });

  it('perspectiveReverseZ with far = null is the infinite projection', () => {
    expect(mat4.perspectiveReverseZ(new Float32Array(16), 1, 1.5, 0.1, null)).toEqual(mat4.perspectiveReverseZ(new Float32Array(16), 1, 1.5, 0.1));
    expect(mat4.perspectiveReverseZ(new Float32Array(16), 1, 1.5, 0.1, Infinity)).toEqual(wMat4.perspectiveReverseZ(1, 1.5, 0.1,
      Infinity, new Float32Array(16)));
  });

  it('frustum equals gl-matrix 3.4.4 frustum', () => {
    const bad = differences(N, 1103, frustumArgs, mat4.frustum, glMat4.frustum);
    expect(bad).toBe(0);
    report({ module: 'mat4', fn: 'frustum', inputs: `${N} random off-axis`, metric: 'inputs where any element differs from gl-matrix 3.4.4',
      worst: bad, samples: N, bound: 0 });
  });

  it('wgpu-matrix frustum is the 0..1 depth convention, and frustumZO equals it', () => {
    const m = wMat4.frustum(-1, 2, -0.5, 1.5, 0.5, 40, new Float32Array(16));
    const depthAt = (d: number) => (m[10] * -d + m[14]) / d;
    expect(depthAt(0.5)).toBeCloseTo(0, 6);
    expect(depthAt(40)).toBeCloseTo(1, 6);
    const bad = differences(N, 1104, frustumArgs, mat4.frustumZO, (o, l, r, b, t, n, f) => wMat4.frustum(l, r, b, t, n, f, o));
    expect(bad).toBe(0);
    report({ module: 'mat4', fn: 'frustumZO', inputs: `${N} random off-axis`, metric: 'inputs where any element differs from wgpu-matrix 3.4.2 frustum',
      worst: bad, samples: N, bound: 0 });
  });

  it('frustum with symmetric bounds is perspective (and frustumZO is perspectiveZO) to 1e-12 in double', () => {
    const rng = new Rng(1105);
    for (let i = 0; i < 2000; i++) {
      const fovy = rng.range(0.1, 3), aspect = rng.range(0.3, 3), n = rng.range(0.01, 1), f = n * rng.range(2, 1e4);
      const t = n * Math.tan(fovy / 2), r = t * aspect;
      const a = mat4.frustum(new Float64Array(16), -r, r, -t, t, n, f), b = mat4.perspective(new Float64Array(16), fovy, aspect, n, f);
      const c = mat4.frustumZO(new Float64Array(16), -r, r, -t, t, n, Infinity), d = mat4.perspectiveZO(new Float64Array(16), fovy, aspect, n);
      for (let k = 0; k < 16; k++) {
        expect(Math.abs(a[k] - b[k])).toBeLessThanOrEqual(1e-12 * Math.abs(b[k]));
        expect(Math.abs(c[k] - d[k])).toBeLessThanOrEqual(1e-12 * Math.abs(d[k]));
      }
    }
  });

  it('frustum and frustumZO default far as perspective does: omitted, null and Infinity are the infinite limit (gl-matrix 3.4.4 frustum at ' +
    'far = 1e300 to 1e-15)', () => {
    const rng = new Rng(1107);
    for (let i = 0; i < 2000; i++) {
      const [l, r, b, t, n] = frustumArgs(rng) as number[];
      const omitted = mat4.frustum(new Float64Array(16), l, r, b, t, n);
      expect(Array.from(omitted)).toEqual(Array.from(mat4.frustum(new Float64Array(16), l, r, b, t, n, Infinity)));
      expect(Array.from(omitted)).toEqual(Array.from(mat4.frustum(new Float64Array(16), l, r, b, t, n, null)));
      const zo = mat4.frustumZO(new Float64Array(16), l, r, b, t, n);
      expect(Array.from(zo)).toEqual(Array.from(mat4.frustumZO(new Float64Array(16), l, r, b, t, n, null)));
      const gl = glMat4.frustum(new Float64Array(16) as unknown as glMat4, l, r, b, t, n, 1e300) as unknown as Float64Array;
      for (let k = 0; k < 16; k++) {
        expect(Number.isNaN(omitted[k]) || Number.isNaN(zo[k])).toBe(false);
        expect(Math.abs(omitted[k] - gl[k])).toBeLessThanOrEqual(1e-15 * Math.abs(gl[k]));
      }
      // the 0..1 limit: z = −near at depth 0, the far distances at 1
      const w = -n * zo[11], z = -n * zo[10] + zo[14];
      expect(Math.abs(z / w)).toBeLessThanOrEqual(1e-15);
    }
  });

  it('targetTo equals gl-matrix 3.4.4 targetTo when up is away from the view direction', () => {
    const bad = differences(N, 1106, (r) => {
      for (;;) {
        const eye = r.vec3(-10, 10), target = r.vec3(-10, 10), up = r.unitVec3();
        const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
        const fl = Math.hypot(f[0], f[1], f[2]);
        const sin = Math.hypot(f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]) / fl;
        if (fl > 1e-2 && sin > 1e-2) return [eye, target, up];
      }
    }, mat4.targetTo, glMat4.targetTo);
    expect(bad).toBe(0);
    report({ module: 'mat4', fn: 'targetTo', inputs: `${N} random, angle(up, view) > 0.01`, metric: 'inputs where any element differs from gl-matrix 3.4.4',
      worst: bad, samples: N, bound: 0 });
  });

  it('targetTo with up parallel to the view: gl-matrix has a zero column, ours is orthonormal', () => {
    const g = glMat4.targetTo(new Float32Array(16), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    expect([g[0], g[1], g[2]]).toEqual([0, 0, 0]);
    const m = mat4.targetTo(new Float32Array(16), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    for (const c of [0, 1, 2]) expect(Math.hypot(m[4 * c], m[4 * c + 1], m[4 * c + 2])).toBeCloseTo(1, 6);
  });
});
