import { describe, expect, it } from 'vitest';
import * as ray from '../../src/geometry/ray.js';
import { Ray, type PinholeCamera } from '../../src/geometry/ray.js';
import { Vec3 } from '../../src/core/vec3.js';
import { transformPoint64, randomAffine, randomProjective } from '../../oracle/box.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { ulpErrorOfMagnitude } from '../../oracle/ulp.js';
import { report } from '../../oracle/report.js';

const arr = (v: ArrayLike<number>) => Array.from(v);

/** A rigid camera-to-world matrix (rotation from a random unit quaternion, translation), float32. */
function rigid(rng: Rng): Float32Array {
  const [x, y, z, w] = rng.quat();
  const n = Math.hypot(x, y, z, w);
  const a = x / n, b = y / n, c = z / n, d = w / n;
  return Float32Array.of(
    1 - 2 * (b * b + c * c), 2 * (a * b + c * d), 2 * (a * c - b * d), 0,
    2 * (a * b - c * d), 1 - 2 * (a * a + c * c), 2 * (b * c + a * d), 0,
    2 * (a * c + b * d), 2 * (b * c - a * d), 1 - 2 * (a * a + b * b), 0,
    rng.range(-10, 10), rng.range(-10, 10), rng.range(-10, 10), 1,
  );
}

/** Oracle: the pinhole ray direction through raster point (px + ½, py + ½), from NDC, in double. */
function pinholeDirection64(cam: PinholeCamera, px: number, py: number): number[] {
  const aspect = cam.width / cam.height, t = Math.tan(cam.fovY / 2);
  const ndcX = (2 * (px + 0.5)) / cam.width - 1;
  const ndcY = 1 - (2 * (py + 0.5)) / cam.height;
  const v = [ndcX * t * aspect, ndcY * t, -1];
  const m = cam.cameraToWorld;
  const w = [0, 1, 2].map((r) => m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2]);
  const l = Math.hypot(w[0], w[1], w[2]);
  return w.map((c) => c / l);
}

describe('Ray class', () => {
  it('holds origin, direction and tMax in one Float32Array of 7, with Vec3 views', () => {
    const r = new Ray([1, 2, 3], [0, 0, -1], 10);
    expect(arr(r.data)).toEqual([1, 2, 3, 0, 0, -1, 10]);
    expect(r.origin).toBeInstanceOf(Vec3);
    expect(r.direction).toBeInstanceOf(Vec3);
    r.direction[0] = 5;
    expect(r.data[3]).toBe(5);
    r.tMax = 0.1;
    expect(r.data[6]).toBe(Math.fround(0.1));
    expect(r.tMax).toBe(Math.fround(0.1));
    expect(r.origin.buffer).toBe(r.data.buffer);
  });

  it('defaults to origin (0,0,0), direction (0,0,−1), tMax = Infinity and copies its arguments', () => {
    const r = new Ray();
    expect(arr(r.data)).toEqual([0, 0, 0, 0, 0, -1, Infinity]);
    const o = [1, 1, 1];
    const s = new Ray(o);
    o[0] = 9;
    expect(s.origin[0]).toBe(1);
    expect(s.tMax).toBe(Infinity);
  });

  it('validates its arguments', () => {
    expect(() => new Ray([0, 0])).toThrow(RangeError);
    expect(() => new Ray([0, 0, 0], [1, 0, 0, 0])).toThrow(/direction must have 3 elements, got 4/);
    expect(() => new Ray([0, NaN, 0])).toThrow(TypeError);
    expect(() => new Ray([0, 0, 0], [Infinity, 0, 0])).toThrow(TypeError);
    expect(() => new Ray([0, 0, 0], [1, 0, 0], NaN)).toThrow(TypeError);
  });

  it('at, transform, copy and clone forward to the free functions', () => {
    const r = new Ray([1, 0, 0], [0, 2, 0], 5);
    expect(arr(r.at(1.5))).toEqual([1, 3, 0]);
    const c = r.clone();
    expect(arr(c.data)).toEqual(arr(r.data));
    c.transform(Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1));
    expect(arr(c.origin)).toEqual([2, 1, 1]);
    expect(arr(c.direction)).toEqual([0, 2, 0]);
    expect(c.tMax).toBe(5);
    expect(arr(new Ray().copy(c).data)).toEqual(arr(c.data));
  });
});

describe('ray.at and ray.transform', () => {
  it('at is origin + t·direction', () => {
    expect(ray.at([0, 0, 0], { origin: [1, 2, 3], direction: [1, -1, 0.5], tMax: Infinity }, 2)).toEqual([3, 0, 4]);
  });

  it("gives the chapter's example: the ray (0,0,0)+t(1,0,0) translated by (1,1,1) starts at (1,1,1), same direction", () => {
    const t = Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1);
    const out = ray.transform(new Ray(), { origin: [0, 0, 0], direction: [1, 0, 0], tMax: Infinity }, t);
    expect(arr(out.origin)).toEqual([1, 1, 1]);
    expect(arr(out.direction)).toEqual([1, 0, 0]);
  });

  it('maps the origin as a point and the direction as a vector, not renormalized: the same t names the same point', () => {
    const rng = new Rng(31);
    const worstOrigin = new Worst<unknown>(), worstPoint = new Worst<unknown>();
    const out = new Ray();
    for (let i = 0; i < 10000; i++) {
      const m = randomAffine(rng, i % 2 === 0);
      const r = new Ray(rng.vec3(-10, 10), rng.unitVec3(), rng.range(1, 100));
      ray.transform(out, r, m);
      const o = transformPoint64(m, r.origin[0], r.origin[1], r.origin[2]).p;
      worstOrigin.add(ulpErrorOfMagnitude(out.origin, o.map(Math.fround)) + (out.tMax === r.tMax ? 0 : Infinity), { m, r });
      const t = rng.range(0, 50);
      const p = ray.at([0, 0, 0], r, t);
      const want = transformPoint64(m, p[0], p[1], p[2]).p;
      const got = ray.at([0, 0, 0], out, t);
      // float32 storage of origin and direction: error relative to the magnitudes involved
      const scale = Math.max(1, ...want.map(Math.abs), t * Math.hypot(out.direction[0], out.direction[1], out.direction[2]));
      worstPoint.add(Math.max(...[0, 1, 2].map((k) => Math.abs(got[k] - want[k]))) / scale, { m, r, t });
    }
    worstOrigin.expectAtMost(0, 'transformed origin vs float64 point transform (ulps)');
    worstPoint.expectAtMost(1e-6, 'at(transform(r), t) vs m·at(r, t), relative');
    report({ module: 'ray', fn: 'transform', inputs: '10^4 random affine (half mirrored) × random rays',
      metric: 'relative error of at(transform(r), t) vs m·at(r, t) in double', worst: worstPoint.value, samples: worstPoint.count, bound: 1e-6 });
  });

  it('divides the origin by w for projective matrices and may write into its input', () => {
    const rng = new Rng(32);
    for (let i = 0; i < 1000; i++) {
      const m = randomProjective(rng);
      const r = new Ray(rng.vec3(-10, 10), rng.unitVec3());
      const want = transformPoint64(m, r.origin[0], r.origin[1], r.origin[2]).p.map(Math.fround);
      const separate = ray.transform(new Ray(), r, m);
      expect(arr(separate.origin)).toEqual(want);
      ray.transform(r, r, m);
      expect(arr(r.data)).toEqual(arr(separate.data));
    }
  });

  it('inverseDirection is 1/d per component (±0 gives ±Infinity)', () => {
    expect(ray.inverseDirection([0, 0, 0], { origin: [0, 0, 0], direction: [-0, 0, -2], tMax: 1 })).toEqual([-Infinity, Infinity, -0.5]);
  });
});

describe('pinhole ray differentials', () => {
  const cameras: PinholeCamera[] = [];
  const rng = new Rng(41);
  for (let i = 0; i < 20; i++) {
    cameras.push({ cameraToWorld: i === 0 ? Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1) : rigid(rng), fovY: rng.range(0.2, 2.5),
      width: 16 + rng.int(2000), height: 16 + rng.int(1200) });
  }

  it('the primary ray goes through the pixel centre: matches the NDC formula, unit length, from the camera position', () => {
    const worst = new Worst<unknown>(), unit = new Worst<unknown>();
    const rd = ray.createRayDifferential();
    for (const cam of cameras) {
      for (let k = 0; k < 500; k++) {
        const px = rng.int(cam.width), py = rng.int(cam.height);
        ray.generateRayDifferential(rd, cam, px, py);
        expectNoNaN(rd.direction, 'direction');
        worst.add(ulpErrorOfMagnitude(rd.direction, pinholeDirection64(cam, px, py)), { cam, px, py });
        const m = cam.cameraToWorld;
        for (let c = 0; c < 3; c++) {
          if (rd.origin[c] !== m[12 + c] || rd.rxOrigin[c] !== m[12 + c] ||
            rd.ryOrigin[c] !== m[12 + c]) expect.fail(`origin ${c} of ${JSON.stringify({ px, py })}`);
        }
        unit.add(Math.abs(Math.hypot(rd.direction[0], rd.direction[1], rd.direction[2]) - 1));
        if (rd.tMax !== Infinity) expect.fail('tMax');
      }
    }
    worst.expectAtMost(2, 'pinhole direction vs NDC formula (ulps of magnitude)');
    unit.expectAtMost(2e-7, 'direction length − 1');
    report({ module: 'ray', fn: 'generateRayDifferential', inputs: '10^4 pixels of 20 random cameras',
      metric: 'float32 ulps (of magnitude) vs float64 NDC formula', worst: worst.value, samples: worst.count, bound: 2 });
  });

  it('is looking down −Z with +Y up and raster y down in camera space', () => {
    const cam = cameras[0]; // identity camera-to-world
    const odd = { ...cam, width: 101, height: 51, fovY: Math.PI / 2 };
    const rd = ray.generateRayDifferential(ray.createRayDifferential(), odd, 50, 25);
    expect(arr(rd.direction)).toEqual([0, 0, -1]);
    const top = ray.generateRayDifferential(ray.createRayDifferential(), odd, 50, 0);
    expect(top.direction[1]).toBeGreaterThan(0); // row 0 is the top of the image
    const left = ray.generateRayDifferential(ray.createRayDifferential(), odd, 0, 25);
    expect(left.direction[0]).toBeLessThan(0);
    // the top edge of the image (py = −0.5 puts the sample on it) is at fovY/2 above the axis
    const edge = ray.generateRayDifferential(ray.createRayDifferential(), odd, 50, -0.5);
    expect(Math.atan2(edge.direction[1], -edge.direction[2])).toBeCloseTo(Math.PI / 4, 6);
  });

  it('rx and ry are the rays generated one pixel right and one pixel down (finite differences)', () => {
    const worst = new Worst<unknown>();
    const rd = ray.createRayDifferential(), nx = ray.createRayDifferential(), ny = ray.createRayDifferential();
    for (const cam of cameras) {
      for (let k = 0; k < 500; k++) {
        const px = rng.range(-1, cam.width), py = rng.range(-1, cam.height);
        ray.generateRayDifferential(rd, cam, px, py);
        ray.generateRayDifferential(nx, cam, px + 1, py);
        ray.generateRayDifferential(ny, cam, px, py + 1);
        worst.add(ulpErrorOfMagnitude(rd.rxDirection, nx.direction), { cam, px, py });
        worst.add(ulpErrorOfMagnitude(rd.ryDirection, ny.direction), { cam, px, py });
        worst.add(ulpErrorOfMagnitude(rd.rxOrigin, nx.origin) + ulpErrorOfMagnitude(rd.ryOrigin, ny.origin), { cam, px, py });
      }
    }
    worst.expectAtMost(1, 'rxDirection/ryDirection vs generated neighbour ray (ulps)');
    report({ module: 'ray', fn: 'generateRayDifferential', inputs: '10^4 sub-pixel samples of 20 random cameras',
      metric: 'float32 ulps: differential vs ray generated at px+1 / py+1', worst: worst.value, samples: worst.count, bound: 1 });
  });

  it('scaleDifferentials moves the differentials toward the main ray by s (pbrt formula)', () => {
    const rd = ray.generateRayDifferential(ray.createRayDifferential(), cameras[3], 10, 20);
    const before = { ...rd, rxDirection: rd.rxDirection.slice(), ryDirection: rd.ryDirection.slice(), rxOrigin: rd.rxOrigin.slice() };
    const s = 1 / Math.sqrt(16);
    ray.scaleDifferentials(rd, s);
    for (let k = 0; k < 3; k++) {
      expect(rd.rxDirection[k]).toBe(Math.fround(rd.direction[k] + (before.rxDirection[k] - rd.direction[k]) * s));
      expect(rd.ryDirection[k]).toBe(Math.fround(rd.direction[k] + (before.ryDirection[k] - rd.direction[k]) * s));
      expect(rd.rxOrigin[k]).toBe(before.rxOrigin[k]); // shared origin: o + 0·s
    }
    ray.scaleDifferentials(rd, 0);
    expect(arr(rd.rxDirection)).toEqual(arr(rd.direction));
    const ortho = { origin: [0, 0, 0], direction: [0, 0, -1], tMax: 1, rxOrigin: [2, 0, 0], rxDirection: [0, 0, -1],
      ryOrigin: [0, -4, 0], ryDirection: [0, 0, -1] };
    ray.scaleDifferentials(ortho, 0.5);
    expect(ortho.rxOrigin).toEqual([1, 0, 0]);
    expect(ortho.ryOrigin).toEqual([0, -2, 0]);
  });

  it('transformDifferential maps the three rays as ray.transform does', () => {
    const r2 = new Rng(43);
    for (let i = 0; i < 500; i++) {
      const cam = cameras[i % cameras.length];
      const rd = ray.generateRayDifferential(ray.createRayDifferential(), cam, r2.int(cam.width), r2.int(cam.height));
      const m = i % 3 ? randomAffine(r2, i % 2 === 0) : randomProjective(r2);
      const out = ray.transformDifferential(ray.createRayDifferential(), rd, m);
      const main = ray.transform(new Ray(), rd, m);
      const rx = ray.transform(new Ray(), { origin: rd.rxOrigin, direction: rd.rxDirection, tMax: rd.tMax }, m);
      const ry = ray.transform(new Ray(), { origin: rd.ryOrigin, direction: rd.ryDirection, tMax: rd.tMax }, m);
      expect(arr(out.origin)).toEqual(arr(main.origin));
      expect(arr(out.direction)).toEqual(arr(main.direction));
      expect(arr(out.rxOrigin)).toEqual(arr(rx.origin));
      expect(arr(out.rxDirection)).toEqual(arr(rx.direction));
      expect(arr(out.ryOrigin)).toEqual(arr(ry.origin));
      expect(arr(out.ryDirection)).toEqual(arr(ry.direction));
      // in place
      ray.transformDifferential(rd, rd, m);
      expect(arr(rd.ryDirection)).toEqual(arr(out.ryDirection));
    }
  });
});

describe("the chapter's origin-offset differentials", () => {
  /**
   * Oracle: an orthographic camera aligned with the world axes (looking down −Z, +Y up, raster y
   * down), translated by `t`; each pixel is `step` world units wide. Its ray through raster point
   * (px + ½, py + ½), and its differentials by the definition: the same ray with the origin moved
   * one pixel along the camera's X (right) and −Y (one row down) axes.
   */
  function orthoCamera(t: number[], width: number, height: number, step: number, px: number, py: number) {
    const x = (px + 0.5 - width / 2) * step, y = (height / 2 - (py + 0.5)) * step;
    const origin = Float32Array.of(x + t[0], y + t[1], t[2]);
    const direction = Float32Array.of(0, 0, -1);
    return {
      origin, direction, tMax: Infinity,
      rxOrigin: Float32Array.of(origin[0] + step, origin[1], origin[2]), rxDirection: direction,
      ryOrigin: Float32Array.of(origin[0], origin[1] - step, origin[2]), ryDirection: direction,
    };
  }

  it("gives the chapter's example: (0,0,0)→(0,0,−1) with deltas 0.01 offsets the origins, keeps the direction", () => {
    const rx = new Ray(), ry = new Ray();
    ray.offsetOriginDifferentials(rx, ry, new Ray([0, 0, 0], [0, 0, -1]), 0.01, 0.01);
    expect(arr(rx.origin)).toEqual([Math.fround(0.01), 0, 0]);
    expect(arr(ry.origin)).toEqual([0, Math.fround(0.01), 0]);
    expect(arr(rx.direction)).toEqual([0, 0, -1]);
    expect(arr(ry.direction)).toEqual([0, 0, -1]);
  });

  it("is the orthographic camera's differentials exactly (deltaX = pixel step, deltaY = −pixel step)", () => {
    const r = new Rng(51);
    const rx = new Ray(), ry = new Ray();
    let n = 0;
    for (let i = 0; i < 2000; i++) {
      const t = [r.range(-5, 5), r.range(-5, 5), r.range(-5, 5)];
      const w = 8 + r.int(1000), h = 8 + r.int(1000), step = Math.fround(r.range(1e-3, 0.1));
      const cam = orthoCamera(t, w, h, step, r.int(w), r.int(h));
      ray.offsetOriginDifferentials(rx, ry, cam, step, -step);
      expect(arr(rx.origin)).toEqual(arr(cam.rxOrigin));
      expect(arr(ry.origin)).toEqual(arr(cam.ryOrigin));
      expect(arr(rx.direction)).toEqual(arr(cam.rxDirection));
      expect(arr(ry.direction)).toEqual(arr(cam.ryDirection));
      n++;
    }
    report({ module: 'ray', fn: 'offsetOriginDifferentials', inputs: `${n} pixels of random axis-aligned orthographic cameras`,
      metric: 'float32 ulps vs orthographic differentials', worst: 0, samples: n, bound: 0 });
  });

  it('matches finite differences of the orthographic camera to float32 rounding, but not a pinhole camera', () => {
    const r = new Rng(52);
    const rx = new Ray(), ry = new Ray();
    const worst = new Worst<unknown>();
    for (let i = 0; i < 2000; i++) {
      const t = [r.range(-5, 5), r.range(-5, 5), r.range(-5, 5)];
      const w = 8 + r.int(1000), h = 8 + r.int(1000), step = Math.fround(r.range(1e-3, 0.1));
      const px = r.int(w), py = r.int(h);
      const cam = orthoCamera(t, w, h, step, px, py);
      ray.offsetOriginDifferentials(rx, ry, cam, step, -step);
      worst.add(ulpErrorOfMagnitude(rx.origin, orthoCamera(t, w, h, step, px + 1, py).origin));
      worst.add(ulpErrorOfMagnitude(ry.origin, orthoCamera(t, w, h, step, px, py + 1).origin));
    }
    worst.expectAtMost(2, 'offset origins vs orthographic rays one pixel over (ulps)');
    // a pinhole camera's neighbours share the origin and differ in direction: not this form
    const pin = ray.generateRayDifferential(ray.createRayDifferential(),
      { cameraToWorld: Float32Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), fovY: 1, width: 64, height: 64 }, 10, 10);
    ray.offsetOriginDifferentials(rx, ry, pin, 0.01, -0.01);
    expect(arr(rx.origin)).not.toEqual(arr(pin.rxOrigin));
    expect(arr(pin.rxDirection)).not.toEqual(arr(pin.direction));
  });
});
