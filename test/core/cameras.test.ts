import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { cameraFrame, ndcDepth64 } from '../../oracle/camera.js';
import { ulpErrorOfMagnitude } from '../../oracle/ulp.js';
import * as O from '../../oracle/mat.js';

/** NDC (x, y, depth) of eye-space point p under the column-major projection m, in double. */
function project(m: ArrayLike<number>, p: number[]): number[] {
  const h = O.mulVec(O.rowsOf(m, 4), [...p, 1]);
  return [h[0] / h[3], h[1] / h[3], h[2] / h[3]];
}

describe('mat4 camera projections against the depth oracle', () => {
  it('perspectiveReverseZ maps the near corners to depth 1 and the far corners to 0 (infinite far: depth near/d)', () => {
    const rng = new Rng(1201);
    const worst = new Worst();
    const m = new Float64Array(16);
    for (let i = 0; i < 2000; i++) {
      const fovy = rng.range(0.1, 3), aspect = rng.range(0.3, 3);
      const n = Math.abs(rng.logMagnitude(-3, 1)), f = i % 3 === 0 ? Infinity : n * rng.range(2, 1e5);
      mat4.perspectiveReverseZ(m, fovy, aspect, n, f);
      expectNoNaN(m, 'perspectiveReverseZ');
      const ty = Math.tan(fovy / 2), tx = ty * aspect;
      for (const d of [n, Math.sqrt(n * (f === Infinity ? 1e6 * n : f)), f === Infinity ? 1e9 * n : f]) {
        for (const [sx, sy] of [[-1, -1], [1, -1], [-1, 1], [1, 1], [0, 0]]) {
          const p = project(m, [sx * tx * d, sy * ty * d, -d]);
          const want = [sx, sy, ndcDepth64('reverseZ', n, f, d)];
          for (let k = 0; k < 3; k++) worst.add(Math.abs(p[k] - want[k]), [fovy, aspect, n, f, d]);
        }
      }
    }
    worst.expectAtMost(1e-12, 'reverse-Z frustum corners');
    report({ module: 'mat4', fn: 'perspectiveReverseZ', inputs: '2000 random cameras (a third infinite) × 15 points, double out', metric: 'max |NDC − oracle|',
      worst: worst.value, samples: worst.count, bound: 1e-12 });
  });

  it('frustum and frustumZO map the off-axis near window to [−1, 1]² and the depths to −1..1 and 0..1', () => {
    const rng = new Rng(1202);
    const worst = new Worst();
    const m = new Float64Array(16);
    for (let i = 0; i < 2000; i++) {
      const l = rng.range(-10, 1), r = l + rng.range(0.01, 20), b = rng.range(-10, 1), t = b + rng.range(0.01, 20);
      const n = Math.abs(rng.logMagnitude(-3, 1)), f = i % 4 === 0 ? Infinity : n * rng.range(2, 1e5);
      for (const [fn, depth] of [[mat4.frustum, 'NO'], [mat4.frustumZO, 'ZO']] as const) {
        fn(m, l, r, b, t, n, f);
        expectNoNaN(m, depth);
        for (const d of [n, f === Infinity ? 1e9 * n : f]) {
          for (const [x, y, sx, sy] of [[l, b, -1, -1], [r, b, 1, -1], [l, t, -1, 1], [r, t, 1, 1]]) {
            // the window's corner seen at depth d: scaled by d / n along the ray through it
            const p = project(m, [(x * d) / n, (y * d) / n, -d]);
            const want = [sx, sy, ndcDepth64(depth, n, f, d)];
            for (let k = 0; k < 3; k++) worst.add(Math.abs(p[k] - want[k]), [l, r, b, t, n, f, d]);
          }
        }
      }
    }
    worst.expectAtMost(1e-9, 'off-axis frustum corners');
    report({ module: 'mat4', fn: 'frustum, frustumZO', inputs: '2000 random off-axis windows (a quarter infinite) × 8 corners, double out',
      metric: 'max |NDC − oracle|', worst: worst.value, samples: worst.count, bound: 1e-9 });
    expect(mat4.frustum(new Float32Array(16), -1, 1, -1, 1, 0.1, null)).toEqual(mat4.frustum(new Float32Array(16), -1, 1, -1, 1, 0.1, Infinity));
  });
});

describe('mat4.targetTo', () => {
  it('is the inverse of lookAt: transposed rotation bit for bit (degenerate up and eye == target included), translation eye, −Z toward the target', () => {
    const rng = new Rng(1203);
    const worst = new Worst();
    const m = new Float32Array(16), v = new Float32Array(16);
    for (let i = 0; i < 10000; i++) {
      const eye = rng.vec3(-10, 10), target = i % 97 === 0 ? Float32Array.from(eye) : rng.vec3(-10, 10);
      let up = i % 50 === 0 ? Float32Array.of(0, 1, 0) : rng.unitVec3();
      // the degenerate branch: up (anti)parallel to the view, nearly so, or zero
      if (i % 7 === 0) up = Float32Array.from([0, 1,
        2].map((k) => (target[k] - eye[k]) * (i % 14 === 0 ? -1 : 1) + rng.range(-1, 1) * (i % 3 === 0 ? 1e-7 : 0)));
      if (i % 193 === 0) up = new Float32Array(3);
      mat4.targetTo(m, eye, target, up);
      mat4.lookAt(v, eye, target, up);
      expectNoNaN(m, 'targetTo');
      for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) expect(m[c * 4 + r]).toBe(v[r * 4 + c]);
      expect([m[12], m[13], m[14], m[15]]).toEqual([eye[0], eye[1], eye[2], 1]);
      if (i % 7 === 0 || i % 97 === 0 || i % 193 === 0) continue;
      const F = cameraFrame(eye, target, up);
      const want = [...F.right, 0, ...F.up, 0, ...F.back, 0, eye[0], eye[1], eye[2], 1];
      worst.add(ulpErrorOfMagnitude(m, want), [eye, target, up]);
    }
    worst.expectAtMost(2, 'targetTo vs the camera frame in float64');
    report({ module: 'mat4', fn: 'targetTo', inputs: '10^4 random eye/target/up', metric: 'float32 ulps of the result magnitude vs the camera frame in float64',
      worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('up parallel to the view, zero up, eye == target: orthonormal columns, never NaN', () => {
    const m = new Float32Array(16);
    for (const [eye, target, up] of [
      [[0, 5, 0], [0, 0, 0], [0, 1, 0]],
      [[0, 5, 0], [0, 0, 0], [0, -3, 0]],
      [[1, 2, 3], [4, 5, 6], [0, 0, 0]],
      [[1, 2, 3], [1, 2, 3], [0, 1, 0]],
      [[1, 2, 3], [1, 2, 3], [0, 0, 1]],
    ]) {
      mat4.targetTo(m, eye, target, up);
      expectNoNaN(m, 'targetTo');
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) {
        const d = m[4 * a] * m[4 * b] + m[4 * a + 1] * m[4 * b + 1] + m[4 * a + 2] * m[4 * b + 2];
        expect(Math.abs(d - (a === b ? 1 : 0))).toBeLessThan(1e-6);
      }
      expect([m[12], m[13], m[14]]).toEqual(eye);
    }
  });
});
