import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/core/mat4.js';
import { Mat4 } from '../../src/core/mat4.js';
import { Ray, fromCamera, fromNDC } from '../../src/geometry/ray.js';
import type { DepthConvention } from '../../src/geometry/ray.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import { angle64, inverse64, pickRay64, randomCamera, unproject64, type Camera64 } from '../../oracle/camera.js';
import { frustumPickRay64, randomFrustumCamera, randomNarrowOffAxisCamera, type FrustumCamera64 } from '../../oracle/picking.js';

type Kind = 'perspective' | 'perspective ∞' | 'ortho';
const DEPTHS: DepthConvention[] = ['NO', 'ZO', 'reverseZ'];
const KINDS: Kind[] = ['perspective', 'perspective ∞', 'ortho'];
const CAMERAS = 400;

/** The projection raymath users build for each convention (float32); reverse-Z ortho is orthoZO with near and far swapped. */
function projection(depth: DepthConvention, cam: Camera64): Float32Array {
  const P = new Float32Array(16);
  const far = cam.far;
  if (cam.kind === 'perspective') {
    if (depth === 'NO') mat4.perspective(P, cam.fovy!, cam.aspect!, cam.near, far);
    else if (depth === 'ZO') mat4.perspectiveZO(P, cam.fovy!, cam.aspect!, cam.near, far);
    else mat4.perspectiveReverseZ(P, cam.fovy!, cam.aspect!, cam.near, far);
  } else {
    const { left: l, right: r, bottom: b, top: t } = cam as Required<Camera64>;
    if (depth === 'NO') mat4.ortho(P, l, r, b, t, cam.near, far);
    else if (depth === 'ZO') mat4.orthoZO(P, l, r, b, t, cam.near, far);
    else mat4.orthoZO(P, l, r, b, t, far, cam.near);
  }
  return P;
}


/** Centre, corners, edge midpoints and random points of the NDC square. */
function ndcPoints(rng: Rng): [number, number][] {
  const pts: [number, number][] = [[0, 0], [-1, -1], [1, -1], [-1, 1], [1, 1], [0, 1], [0, -1], [1, 0], [-1, 0]];
  for (let i = 0; i < 8; i++) pts.push([rng.range(-1, 1), rng.range(-1, 1)]);
  return pts;
}

function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

interface CaseErrors {
  angle: Worst;
  angleF64Inverse: Worst;
  origin: Worst;
  tMax: Worst;
  angle64: Worst;
  infiniteTMax: number;
  samples: number;
}

function run(depth: DepthConvention, kind: Kind, seed: number): CaseErrors {
  const rng = new Rng(seed);
  const e: CaseErrors = { angle: new Worst(), angleF64Inverse: new Worst(), origin: new Worst(), tMax: new Worst(), angle64: new Worst(),
    infiniteTMax: 0, samples: 0 };
  const ray = new Ray();
  const ray64 = { origin: new Float64Array(3), direction: new Float64Array(3), tMax: 0 };
  const V = new Float32Array(16), VP = new Float32Array(16), inv = new Float32Array(16), invD = new Float64Array(16);
  for (let c = 0; c < CAMERAS; c++) {
    const cam = randomCamera(rng, kind);
    mat4.lookAt(V, cam.eye, cam.target, cam.up);
    mat4.multiply(VP, projection(depth, cam), V);
    expect(mat4.invert(inv, VP), 'invert(VP)').not.toBeNull();
    expect(mat4.invert(invD, VP), 'invert(VP) into a Float64Array').not.toBeNull();
    const inv64 = inverse64(VP)!;
    const scale = Math.hypot(cam.eye[0], cam.eye[1], cam.eye[2]) + cam.near;
    const [zn, zf] = depth === 'NO' ? [-1, 1] : depth === 'ZO' ? [0, 1] : [1, 0];
    for (const [x, y] of ndcPoints(rng)) {
      e.samples++;
      // the user's pipeline: float32 matrices, float32 inverse, float32 ray, against the camera's geometry
      fromNDC(ray, x, y, inv, depth);
      const want = pickRay64(cam, x, y);
      expectNoNaN(ray.origin, 'origin');
      expectNoNaN(ray.direction, 'direction');
      expect(Number.isNaN(ray.tMax)).toBe(false);
      const input = { depth, kind, cam, x, y };
      e.angle.add(angle64(ray.direction, want.direction), input);
      e.origin.add(distance(ray.origin, want.origin) / scale, input);
      if (want.tMax === Infinity) {
        if (ray.tMax === Infinity) e.infiniteTMax++;
      } else {
        e.tMax.add(Math.abs(ray.tMax - want.tMax) / want.tMax, input);
      }
      // the same float32 matrices with the inverse kept in double (mat4.invert into a Float64Array)
      fromNDC(ray64, x, y, invD, depth);
      e.angleF64Inverse.add(angle64(ray64.direction, want.direction), input);
      // fromNDC's own arithmetic: double inverse of the same float32 VP, double ray, against the
      // float64 unprojection of that matrix
      fromNDC(ray64, x, y, inv64, depth);
      const n = unproject64(VP, x, y, zn)!, f = unproject64(VP, x, y, zf)!;
      const d = want.tMax === Infinity ? f.p.map((v) => v * Math.sign(n.w)) : [0, 1, 2].map((i) => f.p[i] / f.w - n.p[i] / n.w);
      e.angle64.add(angle64(ray64.direction, d), input);
    }
  }
  return e;
}

describe('ray.fromNDC', () => {
  for (const depth of DEPTHS) {
    for (const kind of KINDS) {
      it(`${depth}, ${kind}: direction, origin on the near plane and tMax against the camera's geometry in float64`, () => {
        const e = run(depth, kind, 1000 + DEPTHS.indexOf(depth) * 10 + KINDS.indexOf(kind));
        const inputs = `${CAMERAS} cameras × 17 NDC points (centre, corners, edges, random), ${depth}, ${kind}`;
        // float32 view and projection, float32 inverse: the float32 storage of the inverse dominates
        const bound = depth === 'reverseZ' ? (kind === 'perspective' ? 1e-5 : 3e-7) : kind === 'ortho' ? 3e-7 : 2e-4;
        e.angle.expectAtMost(bound, `${depth} ${kind}: angle error`);
        e.angleF64Inverse.expectAtMost(3e-7, `${depth} ${kind}: angle error with a Float64Array inverse`);
        e.origin.expectAtMost(kind === 'ortho' ? 1e-4 : 1e-6, `${depth} ${kind}: origin error / (|eye| + near)`);
        e.angle64.expectAtMost(1e-12, `${depth} ${kind}: angle error of fromNDC itself (double inverse)`);
        if (kind === 'perspective ∞') expect(e.infiniteTMax, 'tMax = Infinity for an infinite far plane').toBe(e.samples);
        else e.tMax.expectAtMost(kind === 'ortho' ? 1e-5 : depth === 'reverseZ' ? 1e-4 : 0.05, `${depth} ${kind}: relative tMax error`);
        const vs = 'vs the camera in float64';
        report({ module: 'ray', fn: 'fromNDC', inputs, metric: `direction angle error, radians (float32 view, projection and inverse ${vs})`,
          worst: e.angle.value, samples: e.angle.count, bound });
        report({ module: 'ray', fn: 'fromNDC, Float64Array inverse', inputs,
          metric: `direction angle error, radians (float32 view and projection, mat4.invert into a Float64Array, ${vs})`, worst: e.angleF64Inverse.value,
          samples: e.angleF64Inverse.count, bound: 3e-7 });
        report({ module: 'ray', fn: 'fromNDC (own arithmetic)', inputs,
          metric: 'direction angle error, radians (double inverse of the same matrix vs its float64 unprojection)', worst: e.angle64.value,
          samples: e.angle64.count, bound: 1e-12 });
        report({ module: 'ray', fn: 'fromNDC origin', inputs, metric: 'origin distance to the near-plane point / (|eye| + near) (float32 pipeline)',
          worst: e.origin.value, samples: e.origin.count });
        if (kind !== 'perspective ∞') report({ module: 'ray', fn: 'fromNDC tMax', inputs, metric: 'relative error of tMax (float32 pipeline)',
          worst: e.tMax.value, samples: e.tMax.count });
        else report({ module: 'ray', fn: 'fromNDC tMax', inputs, metric: 'tMax = Infinity (count of finite or NaN tMax)', worst: e.samples - e.infiniteTMax,
          samples: e.samples, bound: 0 });
      });
    }
  }

  it('the far point at infinity: w = 0 or a tiny w of either sign gives the same direction, never NaN or flipped', () => {
    const V = mat4.lookAt(new Float32Array(16), [1, 2, 3], [-2, 0.5, -4], [0, 1, 0]);
    for (const depth of DEPTHS) {
      const P = new Float32Array(16);
      if (depth === 'NO') mat4.perspective(P, 1, 1.5, 0.1);
      else if (depth === 'ZO') mat4.perspectiveZO(P, 1, 1.5, 0.1);
      else mat4.perspectiveReverseZ(P, 1, 1.5, 0.1);
      const inv = inverse64(mat4.multiply(new Float64Array(16), P, V))!;
      const zf = depth === 'reverseZ' ? 0 : 1;
      const ref = fromNDC(new Ray(), 0.3, -0.7, inv, depth);
      expectNoNaN(ref.direction, 'direction');
      // push the far point's w to 0 exactly, then to ±1e-9 of the w row's size
      for (const dw of [0, 1e-9, -1e-9]) {
        const m = Float64Array.from(inv);
        const w = m[3] * 0.3 + m[7] * -0.7 + m[11] * zf + m[15];
        m[15] += dw * (Math.abs(m[11]) + Math.abs(m[15])) - w;
        const r = fromNDC({ origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 }, 0.3, -0.7, m, depth);
        expectNoNaN(r.direction, `${depth} dw=${dw}`);
        expect(r.tMax).toBe(Infinity);
        expect(angle64(r.direction, ref.direction), `${depth} dw=${dw}`).toBeLessThan(1e-6);
      }
    }
  });

  it('the inverse of a negated matrix (the same projective map) gives the same ray', () => {
    const V = mat4.lookAt(new Float32Array(16), [1, 2, 3], [-2, 0.5, -4], [0, 1, 0]);
    for (const far of [50, Infinity]) {
      const inv = inverse64(mat4.multiply(new Float64Array(16), mat4.perspectiveZO(new Float64Array(16), 1, 1.5, 0.1, far), V))!;
      const neg = inv.map((v) => -v);
      const a = fromNDC(new Ray(), -0.2, 0.9, inv, 'ZO'), b = fromNDC(new Ray(), -0.2, 0.9, neg, 'ZO');
      expect(Array.from(b.direction)).toEqual(Array.from(a.direction));
      expect(Array.from(b.origin)).toEqual(Array.from(a.origin));
      expect(b.tMax).toBe(a.tMax);
    }
  });

  it('default depth is NO; an unknown depth is a RangeError; a plain-array out works', () => {
    const inv = mat4.invert(new Float32Array(16), mat4.perspective(new Float32Array(16), 1, 1, 0.5, 10))!;
    const a = fromNDC(new Ray(), 0.1, 0.2, inv), b = fromNDC(new Ray(), 0.1, 0.2, inv, 'NO');
    expect(a.data).toEqual(b.data);
    expect(() => fromNDC(new Ray(), 0, 0, inv, 'OpenGL' as DepthConvention)).toThrow(RangeError);
    const r = fromNDC({ origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 }, 0, 0, inv);
    // the centre ray of a camera at the origin looking down −Z
    expect(r.origin[2]).toBeCloseTo(-0.5, 6);
    expect(r.direction).toEqual([0, 0, -1]);
    expect(r.tMax).toBeCloseTo(9.5, 4);
  });

  it('degenerate matrices: both points at one place give a zero direction and tMax 0; a near point at infinity, no NaN', () => {
    const m = new Float32Array(16);
    m[15] = 1;
    const r = fromNDC(new Ray(), 0.5, 0.5, m, 'ZO');
    expectNoNaN(r.origin, 'origin');
    expect(Array.from(r.direction)).toEqual([0, 0, 0]);
    expect(r.tMax).toBe(0);
    // a near point at infinity (w_n = 0): transformPoint's rule for the origin, no NaN anywhere
    const z = mat4.create();
    z[11] = 1;
    const q = fromNDC({ origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 }, 0.5, 0, z, 'NO');
    expectNoNaN(q.origin, 'origin', false);
    expectNoNaN(q.direction, 'direction');
    expect(q.origin).toEqual([Infinity, 0, -Infinity]);
    expect(Number.isNaN(q.tMax)).toBe(false);
  });
});

describe('ray.fromCamera (the picking ray from the view and projection matrices as kept, inverse in double)', () => {
  const FLIP_Z = Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 1, 1);

  /** The projection a user builds for the camera (float32 Mat4); off-axis reverse-Z is z → w − z of frustumZO. */
  function projectionOf(depth: DepthConvention, cam: FrustumCamera64): Mat4 {
    const P = new Mat4();
    const { left: l, right: r, bottom: b, top: t, near: n, far: f } = cam;
    if (cam.symmetric) {
      if (depth === 'NO') mat4.perspective(P, cam.fovy, cam.aspect, n, f);
      else if (depth === 'ZO') mat4.perspectiveZO(P, cam.fovy, cam.aspect, n, f);
      else mat4.perspectiveReverseZ(P, cam.fovy, cam.aspect, n, f);
    } else if (depth === 'NO') mat4.frustum(P, l, r, b, t, n, f);
    else if (depth === 'ZO') mat4.frustumZO(P, l, r, b, t, n, f);
    else mat4.multiply(P, FLIP_Z, mat4.frustumZO(new Float64Array(16), l, r, b, t, n, f));
    return P;
  }

  for (const depth of DEPTHS) {
    for (const offAxis of [false, true]) {
      const regime = `${depth}, ${offAxis ? 'off-axis' : 'symmetric'}, near 0.01–0.1, far 10^3–10^6 or ∞`;
      it(`${regime}: fromCamera is within 3e-7 rad of the camera's ray in float64; the classes path (Mat4 view-projection and inverse, ` +
        `then fromNDC) is not`, () => {
        const rng = new Rng(2500 + 10 * DEPTHS.indexOf(depth) + (offAxis ? 1 : 0));
        const classes = new Worst(), camera = new Worst();
        const ray = new Ray(), ray2 = new Ray();
        for (let c = 0; c < CAMERAS; c++) {
          const cam = randomFrustumCamera(rng, offAxis);
          const view = mat4.lookAt(new Mat4(), cam.eye, cam.target, cam.up);
          const proj = projectionOf(depth, cam);
          const inv = proj.clone().multiply(view).invert();
          expect(inv, 'Mat4 inverse of the view-projection').not.toBeNull();
          for (const [x, y] of ndcPoints(rng)) {
            const want = frustumPickRay64(cam, x, y);
            const input = { cam, x, y };
            fromNDC(ray, x, y, inv!, depth);
            classes.add(angle64(ray.direction, want.direction), input);
            expect(fromCamera(ray2, x, y, view, proj, depth)).toBe(ray2);
            expectNoNaN(ray2.direction, 'direction');
            camera.add(angle64(ray2.direction, want.direction), input);
            if (want.tMax === Infinity) expect(ray2.tMax).toBe(Infinity);
          }
        }
        camera.expectAtMost(3e-7, `${regime}: fromCamera angle error`);
        // the measurement separates the two paths: the float32 inverse is the larger error
        expect(classes.value, 'classes path worst angle error').toBeGreaterThan(camera.value);
        const inputs = `${CAMERAS} cameras × 17 NDC points, ${regime}`;
        const metric = 'direction angle error, radians (vs the camera in float64)';
        report({ module: 'ray', fn: 'fromCamera', inputs, metric: `${metric}; Mat4 view and projection`, worst: camera.value,
          samples: camera.count, bound: 3e-7 });
        report({ module: 'ray', fn: 'fromNDC, Mat4 classes path', inputs,
          metric: `${metric}; Mat4 view-projection (multiply), Mat4 inverse (invert), then fromNDC`, worst: classes.value, samples: classes.count });
      });
    }
  }

  it('narrow off-axis views (eye within 10^3, near 0.001–1): fromCamera within 3e-7 rad, the classes path 100× worse', () => {
    const rng = new Rng(2520);
    const classes = new Worst(), camera = new Worst();
    const ray = new Ray();
    for (let c = 0; c < 3 * CAMERAS; c++) {
      const cam = randomNarrowOffAxisCamera(rng);
      const depth = DEPTHS[c % 3];
      const view = mat4.lookAt(new Mat4(), cam.eye, cam.target, cam.up), proj = projectionOf(depth, cam);
      const inv = proj.clone().multiply(view).invert();
      for (const [x, y] of ndcPoints(rng)) {
        const want = frustumPickRay64(cam, x, y);
        if (inv !== null) classes.add(angle64(fromNDC(ray, x, y, inv, depth).direction, want.direction), { cam, x, y });
        const r = fromCamera(ray, x, y, view, proj, depth);
        expect(r, 'fromCamera of an invertible camera').not.toBeNull();
        camera.add(angle64(r!.direction, want.direction), { cam, x, y, depth });
      }
    }
    camera.expectAtMost(3e-7, 'narrow off-axis: fromCamera angle error');
    expect(classes.value).toBeGreaterThan(100 * camera.value);
    const inputs = `${3 * CAMERAS} narrow off-axis cameras (NO, ZO, reverse-Z) × 17 NDC points`;
    report({ module: 'ray', fn: 'fromCamera', inputs, metric: 'direction angle error, radians (vs the camera in float64); Mat4 view and projection',
      worst: camera.value, samples: camera.count, bound: 3e-7 });
    report({ module: 'ray', fn: 'fromNDC, Mat4 classes path', inputs,
      metric: 'direction angle error, radians (vs the camera in float64); Mat4 view-projection and inverse, then fromNDC',
      worst: classes.value, samples: classes.count });
  });

  it('any storage of the same matrices gives the same ray bit for bit: Mat4, Float32Array, Float64Array, number[]', () => {
    const rng = new Rng(2510);
    for (let c = 0; c < 50; c++) {
      const cam = randomFrustumCamera(rng, c % 2 === 1);
      const view = mat4.lookAt(new Mat4(), cam.eye, cam.target, cam.up), proj = projectionOf('ZO', cam);
      const want = fromCamera(new Ray(), 0.25, -0.5, view, proj, 'ZO')!;
      for (const [v, p] of [[Float32Array.from(view), Float32Array.from(proj)], [Float64Array.from(view), Float64Array.from(proj)],
        [Array.from(view), Array.from(proj)]] as const) {
        expect(fromCamera(new Ray(), 0.25, -0.5, v, p, 'ZO')!.data).toEqual(want.data);
      }
    }
  });

  it('a singular projection · view gives null and leaves out untouched; depth defaults to NO; an unknown depth is a RangeError', () => {
    const view = mat4.lookAt(new Float32Array(16), [1, 2, 3], [0, 0, 0], [0, 1, 0]);
    const flat = mat4.perspective(new Float32Array(16), 1, 1, 0.1, 100);
    flat[5] = 0; // every point to y = 0
    const out = new Ray([1, 2, 3], [4, 5, 6], 7);
    expect(fromCamera(out, 0, 0, view, flat)).toBeNull();
    expect(Array.from(out.data)).toEqual([1, 2, 3, 4, 5, 6, 7]);
    const proj = mat4.perspective(new Float32Array(16), 1, 1, 0.1, 100);
    expect(fromCamera(new Ray(), 0.1, 0.2, view, proj)!.data).toEqual(fromCamera(new Ray(), 0.1, 0.2, view, proj, 'NO')!.data);
    expect(() => fromCamera(new Ray(), 0, 0, view, proj, 'GL' as DepthConvention)).toThrow(/ray\.fromCamera: depth must be/);
    expect(() => fromCamera(new Ray(), 0, 0, view, flat, 'GL' as DepthConvention)).toThrow(RangeError);
  });
});
