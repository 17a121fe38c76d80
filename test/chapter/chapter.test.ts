/**
 * The chapter module: each wrapper against the float64 oracle written from the chapter's formulas
 * (oracle/chapter.ts), and, where a core function exists, bit-equality with calling it directly.
 */
import { describe, expect, it } from 'vitest';
import * as chapter from '../../src/chapter/chapter.js';
import * as vec3 from '../../src/core/vec3.js';
import * as mat4 from '../../src/core/mat4.js';
import * as quat from '../../src/core/quat.js';
import * as coords from '../../src/core/coords.js';
import * as ray from '../../src/geometry/ray.js';
import * as aabb from '../../src/geometry/aabb.js';
import * as obb from '../../src/geometry/obb.js';
import * as normals from '../../src/geometry/meshnormals.js';
import * as O from '../../oracle/chapter.js';
import { cross3, dot3, toNumber } from '../../oracle/exact.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';

const U = 2 ** -53; // double unit roundoff

/** Column-major Float64Array of nested rows (the core's layout), written here, not taken from src. */
function colMajor(rows: number[][]): Float64Array {
  const m = new Float64Array(16);
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) m[4 * c + r] = rows[r][c];
  return m;
}

/** Largest |a − b| / max(1, |b|) over two equally shaped number arrays (nested one level at most). */
function relErr(a: ArrayLike<number> | number[][], b: ArrayLike<number> | number[][]): number {
  const fa = (Array.from(a as ArrayLike<number | number[]>) as (number | number[])[]).flat();
  const fb = (Array.from(b as ArrayLike<number | number[]>) as (number | number[])[]).flat();
  expect(fa.length).toBe(fb.length);
  let m = 0;
  for (let i = 0; i < fb.length; i++) {
    const e = Math.abs(fa[i] - fb[i]) / Math.max(1, Math.abs(fb[i]));
    if (!(e <= m)) m = e; // NaN → NaN
  }
  return m;
}

function randomRows(rng: Rng, affine: boolean): number[][] {
  const m = [0, 1, 2, 3].map(() => [0, 1, 2, 3].map(() => rng.range(-2, 2)));
  if (affine) m[3] = [0, 0, 0, 1];
  else m[3] = [rng.range(-0.3, 0.3), rng.range(-0.3, 0.3), rng.range(-0.3, 0.3), rng.range(2, 3)]; // w stays > 0 on [-2, 2]³
  return m;
}

function randomAxisAngle(rng: Rng): { axis: number[]; deg: number } {
  return { axis: Array.from(rng.unitVec3()), deg: rng.range(-360, 360) };
}

describe('chapter: vectors and coordinate systems', () => {
  it('crossProduct of float32 inputs is the exact cross product correctly rounded, and equals vec3.cross', () => {
    const rng = new Rng(11);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const a = rng.vec3(-100, 100), b = rng.vec3(-100, 100);
      const got = chapter.crossProduct(a, b);
      const want = cross3(a, b).map(toNumber);
      let e = 0;
      for (let k = 0; k < 3; k++) if (got[k] !== want[k]) e = Math.max(e, Math.abs(got[k] - want[k]) / Math.abs(want[k]));
      worst.add(e, [a, b]);
      expect(got).toEqual(vec3.cross([0, 0, 0], a, b));
    }
    worst.expectAtMost(0, 'crossProduct vs exact');
    report({ module: 'chapter', fn: 'crossProduct', inputs: '2·10^3 random float32', metric: 'relative error vs exact', worst: worst.value,
      samples: worst.count, bound: 0 });
  });

  it('dotProduct is within 2 double roundings of the exact dot product, and equals vec3.dot', () => {
    const rng = new Rng(12);
    const worst = new Worst();
    for (let i = 0; i < 8000; i++) {
      const a = rng.vec3(-100, 100), b = rng.vec3(-100, 100);
      const got = chapter.dotProduct(a, b);
      const scale = Math.abs(a[0] * b[0]) + Math.abs(a[1] * b[1]) + Math.abs(a[2] * b[2]);
      worst.add(Math.abs(got - toNumber(dot3(a, b))) / (scale * U), [a, b]);
      expect(got).toBe(vec3.dot(a, b));
    }
    worst.expectAtMost(4, 'dotProduct vs oracle, in units of u·Σ|a_i b_i|');
    expect(chapter.dotProduct([1, 2, 3], [4, 5, 6])).toBe(32);
    report({ module: 'chapter', fn: 'dotProduct', inputs: '8·10^3 random float32', metric: 'error / (u·Σ|aᵢbᵢ|), u = 2^-53', worst: worst.value,
      samples: worst.count, bound: 4 });
  });

  it('normalize is unit to double precision, maps 0 to 0, and equals vec3.normalize', () => {
    const rng = new Rng(13);
    const worst = new Worst();
    for (let i = 0; i < 8000; i++) {
      const v = Float64Array.of(rng.logMagnitude(-20, 20), rng.logMagnitude(-20, 20), rng.logMagnitude(-20, 20));
      const got = chapter.normalize(v);
      expectNoNaN(got);
      worst.add(relErr(got, O.normalize(v)), v);
      expect(got).toEqual(vec3.normalize([0, 0, 0], v));
    }
    worst.expectAtMost(8 * U, 'normalize vs oracle');
    expect(chapter.normalize([0, 0, 0])).toEqual([0, 0, 0]);
    report({ module: 'chapter', fn: 'normalize', inputs: '8·10^3 random, magnitudes 1e-20…1e20', metric: 'abs error per component', worst: worst.value,
      samples: worst.count, bound: 8 * U });
  });

  it("constructCoordinateSystem is the chapter's method and orthonormal to 1e-15 on unit vectors", () => {
    const rng = new Rng(14);
    const worst = new Worst();
    const inputs: ArrayLike<number>[] = [];
    // unit in double (rng.unitVec3 is rounded to float32, 6e-8 off unit): the chapter assumes a unit v1
    for (let i = 0; i < 2000; i++) inputs.push(O.normalize(rng.unitVec3()));
    // the branch point |x| = 0.001 and the axes
    for (const x of [0.0011, 0.001, 0.0009, 0, -0.0011]) inputs.push(O.normalize([x, rng.range(-1, 1), rng.range(-1, 1)]));
    inputs.push([1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1]);
    for (const v of inputs) {
      const got = chapter.constructCoordinateSystem(v);
      const want = O.chapterBasis(v);
      expectNoNaN([...got.v1, ...got.v2, ...got.v3]);
      expect(relErr(got.v2, want.v2)).toBeLessThanOrEqual(4 * U);
      expect(relErr(got.v3, want.v3)).toBeLessThanOrEqual(8 * U);
      const { v1, v2, v3 } = got;
      const err = Math.max(
        Math.abs(O.dot(v1, v2)), Math.abs(O.dot(v1, v3)), Math.abs(O.dot(v2, v3)),
        Math.abs(O.length(v2) - 1), Math.abs(O.length(v3) - 1),
      );
      worst.add(err, v);
      // right-handed: v1 × v2 = v3
      expect(relErr(O.cross(v1, v2), v3)).toBeLessThanOrEqual(4 * U);
    }
    worst.expectAtMost(1e-15, 'chapter basis orthonormality');
    report({ module: 'chapter', fn: 'constructCoordinateSystem', inputs: '2·10^3 random unit + branch point + axes', metric: 'max |dot|, ||v|−1|',
      worst: worst.value, samples: worst.count, bound: 1e-15 });
  });

  it('distance equals the Euclidean formula and vec3.distance', () => {
    const rng = new Rng(15);
    for (let i = 0; i < 2000; i++) {
      const a = rng.vec3(-10, 10), b = rng.vec3(-10, 10);
      const want = O.length(O.sub(b, a));
      expect(Math.abs(chapter.distance(a, b) - want)).toBeLessThanOrEqual(4 * U * want);
      expect(chapter.distance(a, b)).toBe(vec3.distance(a, b));
    }
  });

  it('switchHandedness negates z exactly, equals coords.switchHandednessPoint, and cross products flip under it', () => {
    const rng = new Rng(16);
    for (let i = 0; i < 1000; i++) {
      const a = rng.vec3(-5, 5), b = rng.vec3(-5, 5);
      expect(chapter.switchHandedness(a)).toEqual([a[0], a[1], -a[2]]);
      expect(chapter.switchHandedness(a)).toEqual(coords.switchHandednessPoint([0, 0, 0], a));
      // pseudovector: S(a) × S(b) = −S(a × b), exactly for float32 inputs
      const l = chapter.crossProduct(chapter.switchHandedness(a), chapter.switchHandedness(b));
      const r = chapter.switchHandedness(chapter.crossProduct(a, b));
      expect(l.map((x) => -x + 0)).toEqual(r.map((x) => x + 0));
    }
  });
});

describe('chapter: normals', () => {
  it('calculateNormal is the unit (p2 − p1) × (p3 − p1), 0 for degenerate triangles, and equals vec3.triangleNormal', () => {
    const rng = new Rng(21);
    const worst = new Worst();
    for (let i = 0; i < 4000; i++) {
      const p1 = rng.vec3(-10, 10), p2 = rng.vec3(-10, 10), p3 = rng.vec3(-10, 10);
      const got = chapter.calculateNormal(p1, p2, p3);
      const want = O.normalize(O.cross(O.sub(p2, p1), O.sub(p3, p1)));
      worst.add(relErr(got, want), [p1, p2, p3]);
      expect(got).toEqual(vec3.triangleNormal([0, 0, 0], p1, p2, p3));
    }
    worst.expectAtMost(8 * U, 'calculateNormal vs oracle');
    expect(chapter.calculateNormal([1, 1, 1], [1, 1, 1], [2, 2, 2])).toEqual([0, 0, 0]);
    expect(chapter.calculateNormal([0, 0, 0], [1, 1, 1], [2, 2, 2])).toEqual([0, 0, 0]);
    report({ module: 'chapter', fn: 'calculateNormal', inputs: '4·10^3 random float32 triangles', metric: 'abs error per component', worst: worst.value,
      samples: worst.count, bound: 8 * U });
  });

  it('calculateVertexNormals: a cube corner with a split face still gets (1, 1, 1)/√3, as normals.vertexNormals', () => {
    // the corner (0, 0, 0) of the cube [0, 1]³: faces x = 0, y = 0, z = 0 with outward normals −x, −y, −z
    const positions = [0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 1, 0, 1, 1, 1, 0];
    // the x = 0 face is cut along the diagonal through the corner (two triangles there, 45° each);
    // y = 0 and z = 0 are cut along the other diagonal (one triangle at the corner, 90°)
    const indices = [0, 2, 4, 0, 4, 1, 0, 3, 2, 3, 5, 2, 0, 1, 3, 1, 6, 3];
    const got = chapter.calculateVertexNormals(positions, indices);
    const s = -1 / Math.sqrt(3);
    expect(relErr(got.slice(0, 3), [s, s, s])).toBeLessThanOrEqual(8 * U);
    expect(got).toEqual(normals.vertexNormals(new Array<number>(positions.length).fill(0), positions, indices));
    // the chapter's plain average of the four face normals at the corner: (2, 1, 1)/√6, 19.47° away
    const p = (k: number) => positions.slice(3 * k, 3 * k + 3);
    const sum = [0, 0, 0];
    for (let t = 0; t < indices.length; t += 3) {
      if (indices[t] !== 0) continue;
      const n = O.normalize(O.cross(O.sub(p(indices[t + 1]), p(0)), O.sub(p(indices[t + 2]), p(0))));
      for (let k = 0; k < 3; k++) sum[k] += n[k];
    }
    const plain = O.normalize(sum);
    expect((Math.acos(O.dot(plain, [s, s, s])) * 180) / Math.PI).toBeCloseTo(19.47, 2);
  });
});

describe('chapter: rays', () => {
  it('pointOnRay is O + t·D and equals ray.at', () => {
    const rng = new Rng(31);
    for (let i = 0; i < 1000; i++) {
      const o = rng.vec3(-5, 5), d = rng.vec3(-1, 1), t = rng.range(-10, 10);
      const got = chapter.pointOnRay({ origin: o, direction: d }, t);
      expect(relErr(got, [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]])).toBeLessThanOrEqual(2 * U * 15);
      expect(got).toEqual(ray.at([0, 0, 0], { origin: o, direction: d, tMax: Infinity }, t));
    }
  });

  it("createDifferentials offsets the origin along world X and Y, keeps the direction, and equals ray.offsetOriginDifferentials", () => {
    const rng = new Rng(32);
    for (let i = 0; i < 500; i++) {
      const o = rng.vec3(-5, 5), d = rng.vec3(-1, 1), dx = rng.range(-0.1, 0.1), dy = rng.range(-0.1, 0.1);
      const { rayX, rayY } = chapter.createDifferentials({ origin: o, direction: d }, dx, dy);
      expect(rayX.origin).toEqual([o[0] + dx, o[1], o[2]]);
      expect(rayY.origin).toEqual([o[0], o[1] + dy, o[2]]);
      expect(rayX.direction).toEqual(Array.from(d));
      expect(rayY.direction).toEqual(Array.from(d));
      const cx = { origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 }, cy = { origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 };
      ray.offsetOriginDifferentials(cx, cy, { origin: o, direction: d, tMax: Infinity }, dx, dy);
      expect(rayX).toEqual({ origin: cx.origin, direction: cx.direction });
      expect(rayY).toEqual({ origin: cy.origin, direction: cy.direction });
    }
  });
});

describe('chapter: bounding boxes', () => {
  it('aabbIntersects agrees with the per-axis interval test on 4·10^3 random pairs and equals aabb.intersects', () => {
    const rng = new Rng(41);
    let hits = 0;
    for (let i = 0; i < 4000; i++) {
      const c1 = rng.vec3(-2, 2), c2 = rng.vec3(-2, 2), h1 = rng.vec3(0, 1), h2 = rng.vec3(0, 1);
      const a = { min: [c1[0] - h1[0], c1[1] - h1[1], c1[2] - h1[2]], max: [c1[0] + h1[0], c1[1] + h1[1], c1[2] + h1[2]] };
      const b = { min: [c2[0] - h2[0], c2[1] - h2[1], c2[2] - h2[2]], max: [c2[0] + h2[0], c2[1] + h2[1], c2[2] + h2[2]] };
      const got = chapter.aabbIntersects(a, b);
      expect(got).toBe(O.boxesOverlap(a, b));
      expect(got).toBe(aabb.intersects(a, b));
      if (got) hits++;
    }
    expect(hits).toBeGreaterThan(200);
    expect(hits).toBeLessThan(3800);
    // touching faces count, as in the chapter's <= / >=
    expect(chapter.aabbIntersects({ min: [0, 0, 0], max: [1, 1, 1] }, { min: [1, 0, 0], max: [2, 1, 1] })).toBe(true);
  });

  it('obbIntersects is the 15-axis SAT: agrees with the float64 oracle on 10^4 random pairs and equals obb.intersects', () => {
    const rng = new Rng(42);
    let hits = 0, disagreements = 0;
    for (let i = 0; i < 10000; i++) {
      const qa = rng.quat(), qb = rng.quat();
      // rng.quat is [x, y, z, w]; the oracle takes (w, x, y, z)
      const Ra = O.quatToRows3([qa[3], qa[0], qa[1], qa[2]]), Rb = O.quatToRows3([qb[3], qb[0], qb[1], qb[2]]);
      const a = { center: Array.from(rng.vec3(-2, 2)), halfExtents: Array.from(rng.vec3(0.05, 1.5)), rotationMatrix: Ra };
      const b = { center: Array.from(rng.vec3(-2, 2)), halfExtents: Array.from(rng.vec3(0.05, 1.5)), rotationMatrix: Rb };
      const got = chapter.obbIntersects(a, b);
      const want = O.obbsOverlap(
        { center: a.center, halfExtents: a.halfExtents, axes: O.columns3(Ra) },
        { center: b.center, halfExtents: b.halfExtents, axes: O.columns3(Rb) },
      );
      if (got !== want) disagreements++;
      const rot = (R: number[][]) => [R[0][0], R[1][0], R[2][0], R[0][1], R[1][1], R[2][1], R[0][2], R[1][2], R[2][2]];
      expect(got).toBe(obb.intersects(
        { center: a.center, halfExtents: a.halfExtents, rotation: rot(Ra) },
        { center: b.center, halfExtents: b.halfExtents, rotation: rot(Rb) },
      ));
      if (got) hits++;
    }
    expect(disagreements).toBe(0);
    expect(hits).toBeGreaterThan(1000);
    expect(hits).toBeLessThan(9000);
    report({ module: 'chapter', fn: 'obbIntersects', inputs: '10^4 random OBB pairs', metric: 'disagreements with float64 15-axis SAT',
      worst: disagreements, samples: 10000, bound: 0 });
  });

  it('obbIntersects finds separations only an edge-edge axis shows (a 6-face-axis test would say "intersect")', () => {
    const R = O.rodrigues([Math.SQRT1_2, Math.SQRT1_2, 0], Math.PI / 6).slice(0, 3).map((r) => r.slice(0, 3));
    const a = { center: [0, 0, 0], halfExtents: [2, 0.2, 0.2] };
    const b = { center: [0, 0.25, 1], halfExtents: [2, 0.2, 0.2], rotationMatrix: R };
    // the six face axes all overlap …
    const d = b.center;
    for (const L of [...O.columns3([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), ...O.columns3(R)]) {
      let ra = 0, rb = 0;
      for (let i = 0; i < 3; i++) {
        ra += a.halfExtents[i] * Math.abs(L[i]);
        rb += b.halfExtents[i] * Math.abs(O.dot(O.columns3(R)[i], L));
      }
      expect(Math.abs(O.dot(d, L))).toBeLessThan(ra + rb);
    }
    // … but A0 × B2 separates
    expect(O.obbsOverlap({ ...a, axes: O.columns3([[1, 0, 0], [0, 1, 0], [0, 0, 1]]) }, { ...b, axes: O.columns3(R) })).toBe(false);
    expect(chapter.obbIntersects(a, b)).toBe(false);
    expect(chapter.obbIntersects(b, a)).toBe(false);
  });
});

describe('chapter: transforms as nested row matrices', () => {
  it('matrix builders equal the chapter\'s matrices (identity, T, S, R_x, R_y, R_z, Euler zyx)', () => {
    expect(chapter.identityMatrix()).toEqual(O.identity());
    expect(chapter.translationMatrix(2, 3, 4)).toEqual(O.translation(2, 3, 4));
    expect(chapter.scalingMatrix(2, 3, 4)).toEqual(O.scaling(2, 3, 4));
    const rng = new Rng(51);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const x = rng.range(-360, 360), y = rng.range(-360, 360), z = rng.range(-360, 360);
      const r = (d: number) => (d * Math.PI) / 180;
      worst.add(relErr(chapter.rotationMatrixX(x), O.rotationX(r(x))));
      worst.add(relErr(chapter.rotationMatrixY(y), O.rotationY(r(y))));
      worst.add(relErr(chapter.rotationMatrixZ(z), O.rotationZ(r(z))));
      const want = O.multiply(O.rotationZ(r(z)), O.multiply(O.rotationY(r(y)), O.rotationX(r(x))));
      worst.add(relErr(chapter.eulerRotationMatrix(x, y, z), want), [x, y, z]);
    }
    worst.expectAtMost(32 * U, 'rotation matrices vs oracle (both sides round in double)');
  });

  it('translate, scale, rotateX/Y/Z and rotateAroundAxis equal the chapter\'s matrix times (x, y, z, 1)', () => {
    const rng = new Rng(52);
    const worst = new Worst();
    const r = (d: number) => d * (Math.PI / 180); // the chapter's own conversion, as the wrappers do it
    for (let i = 0; i < 2000; i++) {
      const p = rng.vec3(-10, 10), t = rng.vec3(-10, 10), s = rng.vec3(-3, 3), deg = rng.range(-360, 360);
      expect(chapter.translate(p, t[0], t[1], t[2])).toEqual(O.transformPoint(O.translation(t[0], t[1], t[2]), p));
      expect(chapter.scale(p, s[0], s[1], s[2])).toEqual(O.transformPoint(O.scaling(s[0], s[1], s[2]), p));
      worst.add(relErr(chapter.rotateX(p, deg), O.transformPoint(O.rotationX(r(deg)), p)) / 10);
      worst.add(relErr(chapter.rotateY(p, deg), O.transformPoint(O.rotationY(r(deg)), p)) / 10);
      worst.add(relErr(chapter.rotateZ(p, deg), O.transformPoint(O.rotationZ(r(deg)), p)) / 10);
      const { axis, deg: a } = randomAxisAngle(rng);
      worst.add(relErr(chapter.rotateAroundAxis(p, axis, a), O.transformPoint(O.rodrigues(O.normalize(axis), r(a)), p)) / 10, [p, axis, a]);
      expect(chapter.rotateAroundAxis(p, axis, a)).toEqual(vec3.transformPoint([0, 0, 0], p, mat4.fromAxisAngle(new Float64Array(16), axis, r(a))));
    }
    worst.expectAtMost(16 * U, 'point transforms vs oracle, relative to |p| ≤ 10·√3');
    report({ module: 'chapter', fn: 'rotateAroundAxis', inputs: '2·10^3 random points, axes, angles', metric: 'abs error / 10', worst: worst.value,
      samples: worst.count, bound: 16 * U });
  });

  it('rotationMatrixAroundAxis is Rodrigues\' formula, and a non-unit axis is normalized', () => {
    const rng = new Rng(53);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const { axis, deg } = randomAxisAngle(rng);
      // the core normalizes the float32 axis in double; the chapter assumes a unit axis
      worst.add(relErr(chapter.rotationMatrixAroundAxis(axis, deg), O.rodrigues(O.normalize(axis), (deg * Math.PI) / 180)), [axis, deg]);
    }
    worst.expectAtMost(32 * U, 'Rodrigues vs oracle (both sides round in double)');
    expect(relErr(chapter.rotationMatrixAroundAxis([0, 0, 5], 90), O.rodrigues([0, 0, 1], Math.PI / 2))).toBeLessThanOrEqual(4 * U);
    expect(chapter.rotateAroundAxis([1, 2, 3], [0, 0, 0], 45)).toEqual([1, 2, 3]);
  });

  it('lookAt is the chapter\'s matrix for ordinary input, and orthonormal where the chapter\'s is NaN', () => {
    const rng = new Rng(54);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const eye = rng.vec3(-10, 10), target = rng.vec3(-10, 10), up = rng.unitVec3();
      const f = O.normalize(O.sub(target, eye));
      if (O.length(O.cross(f, up)) < 1e-3) continue;
      const got = chapter.lookAt(eye, target, up);
      worst.add(relErr(got, O.lookAt(eye, target, up)) / 20, [eye, target, up]);
      expect(got).toEqual(mat4lookAtRows(eye, target, up));
    }
    worst.expectAtMost(64 * U, 'lookAt vs oracle (relative to |eye| ≤ 20)');
    for (const [eye, target, up] of [[[0, 5, 0], [0, 0, 0], [0, 1, 0]], [[0, 0, 5], [0, 0, 5], [0, 1, 0]], [[1, 2, 3], [1, 2, 0], [0, 0, 2]],
      [[0, 0, 0], [1, 0, 0], [0, 0, 0]]]) {
      const m = chapter.lookAt(eye, target, up);
      expectNoNaN(m.flat());
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) {
        expect(Math.abs(O.dot(m[a], m[b]) - (a === b ? 1 : 0))).toBeLessThanOrEqual(4 * U);
      }
      // the eye maps to the origin
      expect(relErr(O.transformPoint(m, eye), [0, 0, 0])).toBeLessThanOrEqual(32 * U);
    }
    report({ module: 'chapter', fn: 'lookAt', inputs: '2·10^3 random eye/target/up', metric: 'abs error / 20', worst: worst.value,
      samples: worst.count, bound: 64 * U });
  });
});

function mat4lookAtRows(eye: ArrayLike<number>, target: ArrayLike<number>, up: ArrayLike<number>): number[][] {
  const m = mat4.lookAt(new Float64Array(16), eye, target, up);
  return [0, 1, 2, 3].map((r) => [m[r], m[4 + r], m[8 + r], m[12 + r]]);
}

describe('chapter: applying transformations', () => {
  it('applyTransformationToPoint divides by w: matches the oracle for affine and projective matrices, and vec3.transformPoint', () => {
    const rng = new Rng(61);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const M = randomRows(rng, i % 2 === 0), p = rng.vec3(-2, 2);
      const got = chapter.applyTransformationToPoint(p, M);
      worst.add(relErr(got, O.transformPoint(M, p)) / 10, [M, p]);
      expect(got).toEqual(vec3.transformPoint([0, 0, 0], p, colMajor(M)));
    }
    worst.expectAtMost(32 * U, 'applyTransformationToPoint vs oracle');
    report({ module: 'chapter', fn: 'applyTransformationToPoint', inputs: '2·10^3 affine + projective', metric: 'abs error / 10', worst: worst.value,
      samples: worst.count, bound: 32 * U });
  });

  it('applyTransformationToVector ignores translation and w, and equals vec3.transformVector', () => {
    const rng = new Rng(62);
    for (let i = 0; i < 2000; i++) {
      const M = randomRows(rng, i % 2 === 0), v = rng.vec3(-2, 2);
      const got = chapter.applyTransformationToVector(v, M);
      expect(relErr(got, O.transformVector(M, v)) / 10).toBeLessThanOrEqual(16 * U);
      expect(got).toEqual(vec3.transformVector([0, 0, 0], v, colMajor(M)));
    }
  });

  it('applyTransformationToNormal is the normalized inverse transpose, finite for singular scales, and equals vec3.transformNormal', () => {
    const rng = new Rng(63);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const M = randomRows(rng, true), n = rng.unitVec3();
      const inv = O.invert(M);
      if (inv === null || Math.abs(O.det3(M)) < 0.05) continue;
      const want = O.normalize(O.transformVector(O.transpose(inv), n));
      const got = chapter.applyTransformationToNormal(n, M);
      worst.add(relErr(got, want), [M, n]);
      expect(got).toEqual(vec3.transformNormal([0, 0, 0], n, colMajor(M)));
    }
    worst.expectAtMost(1e-12, 'normal transform vs inverse transpose');
    // the flattening scale (0, 1, 1): no inverse, but the flattened surface has a normal
    expect(chapter.applyTransformationToNormal([Math.SQRT1_2, Math.SQRT1_2, 0], O.scaling(0, 1, 1))).toEqual([1, 0, 0]);
    // a mirror keeps outward normals outward: scale (−1, 1, 1) sends +x to −x
    expect(chapter.applyTransformationToNormal([1, 0, 0], O.scaling(-1, 1, 1)).map((x) => x + 0)).toEqual([-1, 0, 0]);
    report({ module: 'chapter', fn: 'applyTransformationToNormal', inputs: '≈2·10^3 random affine, |det| ≥ 0.05',
      metric: 'abs error vs normalized inverse transpose', worst: worst.value, samples: worst.count, bound: 1e-12 });
  });

  it('applyTransformationToRay maps the origin as a point and the direction as a vector (not renormalized); equals ray.transform', () => {
    const rng = new Rng(64);
    for (let i = 0; i < 2000; i++) {
      const M = randomRows(rng, true), o = rng.vec3(-2, 2), d = rng.vec3(-1, 1);
      const got = chapter.applyTransformationToRay({ origin: o, direction: d }, M);
      expect(relErr(got.origin, O.transformPoint(M, o)) / 10).toBeLessThanOrEqual(16 * U);
      expect(relErr(got.direction, O.transformVector(M, d)) / 10).toBeLessThanOrEqual(16 * U);
      const want = ray.transform({ origin: [0, 0, 0], direction: [0, 0, 0], tMax: 0 }, { origin: o, direction: d, tMax: Infinity }, colMajor(M));
      expect(got).toEqual({ origin: want.origin, direction: want.direction });
    }
  });

  it('applyTransformationToAABB is the box of the 8 transformed corners: bit-equal for affine, close for projective; equals aabb.transform', () => {
    const rng = new Rng(65);
    const worst = new Worst();
    for (let i = 0; i < 2000; i++) {
      const affine = i % 2 === 0;
      const M = randomRows(rng, affine);
      const lo = rng.vec3(-2, 0), hi = rng.vec3(0, 2);
      const box = { min: Array.from(lo), max: Array.from(hi) };
      const got = chapter.applyTransformationToAABB(box, M);
      const want = O.transformBox(M, box);
      if (affine) {
        expect(got).toEqual(want);
      } else {
        worst.add(Math.max(relErr(got.min, want.min), relErr(got.max, want.max)) / 10, [M, box]);
      }
      expect(got).toEqual(aabb.transform({ min: [0, 0, 0], max: [0, 0, 0] }, box, colMajor(M)));
    }
    worst.expectAtMost(32 * U, 'projective box vs oracle');
    // an empty box stays empty
    const empty = chapter.applyTransformationToAABB({ min: [1, 1, 1], max: [0, 0, 0] }, O.translation(1, 2, 3));
    expect(empty.min[0] > empty.max[0]).toBe(true);
  });

  it('multiplyMatrices is A · B (B applied first) and equals mat4.multiply', () => {
    const rng = new Rng(66);
    const worst = new Worst();
    for (let i = 0; i < 1500; i++) {
      const A = randomRows(rng, i % 3 === 0), B = randomRows(rng, i % 2 === 0);
      const got = chapter.multiplyMatrices(A, B);
      worst.add(relErr(got, O.multiply(A, B)) / 16, [A, B]);
      const m = mat4.multiply(new Float64Array(16), colMajor(A), colMajor(B));
      expect(got).toEqual([0, 1, 2, 3].map((r) => [m[r], m[4 + r], m[8 + r], m[12 + r]]));
    }
    worst.expectAtMost(16 * U, 'multiplyMatrices vs oracle');
    report({ module: 'chapter', fn: 'multiplyMatrices', inputs: '1.5·10^3 random 4×4', metric: 'abs error / 16', worst: worst.value,
      samples: worst.count, bound: 16 * U });
  });

  it("inverse and transpose are the chapter's auxiliary functions (oracle transpose, small residual)", () => {
    const rng = new Rng(66);
    const invWorst = new Worst();
    for (let i = 0; i < 1500; i++) {
      const A = randomRows(rng, i % 3 === 0);
      randomRows(rng, i % 2 === 0);
      expect(chapter.transpose(A)).toEqual(O.transpose(A));
      const inv = chapter.inverse(A);
      const want = O.invert(A);
      if (inv !== null && want !== null) {
        // residual A · A⁻¹ − I, relative to the condition-ish product of norms
        const r = O.multiply(A, inv);
        invWorst.add(relErr(r, O.identity()) / (1 + Math.max(...inv.flat().map(Math.abs))), A);
      }
    }
    invWorst.expectAtMost(1e-13, 'inverse residual');
    expect(chapter.inverse(O.scaling(0, 1, 1))).toBeNull();
    expect(chapter.inverse(O.scaling(2, 4, 8))).toEqual(O.scaling(0.5, 0.25, 0.125));
  });

  it('toHomogeneous / fromHomogeneous follow the chapter\'s (x, y, z) ↔ (x, y, z, w)', () => {
    expect(chapter.toHomogeneous([2, 3, 4])).toEqual([2, 3, 4, 1]);
    expect(chapter.toHomogeneous([2, 3, 4], 0)).toEqual([2, 3, 4, 0]);
    expect(chapter.fromHomogeneous([4, 6, 8, 2])).toEqual([2, 3, 4]);
  });

  it('fromHomogeneous at w = 0 is the point at infinity along (x, y, z), as vec3.transformPoint', () => {
    expect(chapter.fromHomogeneous([4, -6, 0, 0])).toEqual([Infinity, -Infinity, 0]);
    expect(chapter.fromHomogeneous([4, -6, 0, -0])).toEqual([Infinity, -Infinity, 0]);
  });

  it('fromHomogeneous is continuous in w: w = 1e-300 is far out, as w = 0 is', () => {
    const near = chapter.fromHomogeneous([4, -6, 0, 1e-300]);
    expect(near[0]).toBeGreaterThan(1e300);
    expect(near[1]).toBeLessThan(-1e300);
    const at0 = chapter.fromHomogeneous([4, -6, 0, 0]);
    for (let k = 0; k < 3; k++) expect(Math.sign(at0[k])).toBe(Math.sign(near[k]));
    expect(chapter.fromHomogeneous([0, 0, 0, 0]).some(Number.isNaN)).toBe(false);
  });
});

describe('chapter: quaternions in (w, x, y, z)', () => {
  it('quaternionMultiply is the Hamilton product and equals quat.multiply (after reordering)', () => {
    const rng = new Rng(71);
    for (let i = 0; i < 2000; i++) {
      const a = [rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2)];
      const b = [rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2)];
      const got = chapter.quaternionMultiply(a, b);
      expect(relErr(got, O.quatMultiply(a, b)) / 16).toBeLessThanOrEqual(8 * U);
      const c = quat.multiply([0, 0, 0, 0], [a[1], a[2], a[3], a[0]], [b[1], b[2], b[3], b[0]]);
      expect(got).toEqual([c[3], c[0], c[1], c[2]]);
    }
    // i · j = k
    expect(chapter.quaternionMultiply([0, 1, 0, 0], [0, 0, 1, 0])).toEqual([0, 0, 0, 1]);
  });

  it('inverseQuaternion is conj(q)/|q|², so q · q⁻¹ = 1, and equals quat.invert', () => {
    const rng = new Rng(72);
    for (let i = 0; i < 2000; i++) {
      const q = [rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2)];
      const got = chapter.inverseQuaternion(q);
      expect(relErr(got, O.quatInverse(q))).toBeLessThanOrEqual(4 * U * 100);
      expect(relErr(chapter.quaternionMultiply(q, got), [1, 0, 0, 0])).toBeLessThanOrEqual(1e-12);
      const c = quat.invert([0, 0, 0, 0], [q[1], q[2], q[3], q[0]]);
      expect(got).toEqual([c[3], c[0], c[1], c[2]]);
    }
    expect(chapter.inverseQuaternion([0, 0, 0, 0]).map((x) => x + 0)).toEqual([0, 0, 0, 0]);
  });

  it('rotateVectorByQuaternion equals the sandwich q·v·q⁻¹ for any non-zero q, unit or not', () => {
    const rng = new Rng(73);
    const worst = new Worst();
    for (let i = 0; i < 4000; i++) {
      const u = rng.quat();
      const s = rng.range(0.5, 2);
      const q = [u[3] * s, u[0] * s, u[1] * s, u[2] * s];
      const v = rng.vec3(-5, 5);
      const got = chapter.rotateVectorByQuaternion(v, q);
      worst.add(relErr(got, O.quatRotate(q, v)) / 5, [q, v]);
      const n = quat.normalize([0, 0, 0, 0], [q[1], q[2], q[3], q[0]]);
      expect(got).toEqual(quat.rotateVec3([0, 0, 0], n, v));
    }
    worst.expectAtMost(32 * U, 'rotateVectorByQuaternion vs sandwich');
    // the chapter's example: 90° about y sends +x to −z
    expect(relErr(chapter.rotateVectorByQuaternion([1, 0, 0], [0.707, 0, 0.707, 0]), [0, 0, -1])).toBeLessThanOrEqual(4 * U);
    report({ module: 'chapter', fn: 'rotateVectorByQuaternion', inputs: '4·10^3 random q with |q| in [0.5, 2]', metric: 'abs error / 5 vs q·v·q⁻¹',
      worst: worst.value, samples: worst.count, bound: 32 * U });
  });

  it('slerp follows the geodesic at constant speed at every angle, shortest path, unit result', () => {
    const rng = new Rng(74);
    const worst = new Worst();
    for (let i = 0; i < 4000; i++) {
      const a = rng.quat();
      const q1 = [a[3], a[0], a[1], a[2]];
      // second rotation at a log-uniform angle from the first, 1e-7 … π
      const angle = Math.pow(10, rng.range(-7, Math.log10(Math.PI)));
      const axis = rng.unitVec3();
      const h = angle / 2;
      let q2 = O.quatMultiply(q1, [Math.cos(h), axis[0] * Math.sin(h), axis[1] * Math.sin(h), axis[2] * Math.sin(h)]);
      if (i % 2) q2 = q2.map((x) => -x) as O.QuatWXYZ; // same rotation, other hemisphere
      const t = rng.next();
      const got = chapter.slerp(q1, q2, t);
      expectNoNaN(got);
      // below θ ≈ 2e-6 quat.slerp uses the linear weights, unit to 1e-12 (float32 needs 6e-8)
      expect(Math.abs(Math.hypot(...got) - 1)).toBeLessThanOrEqual(1e-12);
      const want = O.slerp(q1, q2, t);
      worst.add(O.quatAngle(got, want), [q1, q2, t]);
      const c = quat.slerp(
        [0, 0, 0, 0],
        quat.normalize([0, 0, 0, 0], [q1[1], q1[2], q1[3], q1[0]]),
        quat.normalize([0, 0, 0, 0], [q2[1], q2[2], q2[3], q2[0]]),
        t,
      );
      expect(got).toEqual([c[3], c[0], c[1], c[2]]);
    }
    worst.expectAtMost(1e-14, 'slerp rotation angle vs oracle');
    // the end points, and slerp(q, −q) = q
    expect(relErr(chapter.slerp([1, 0, 0, 0], [0, 0, 0, 1], 0), [1, 0, 0, 0])).toBeLessThanOrEqual(2 * U);
    expect(relErr(chapter.slerp([0.5, 0.5, 0.5, 0.5], [-0.5, -0.5, -0.5, -0.5], 0.3), [0.5, 0.5, 0.5, 0.5])).toBeLessThanOrEqual(4 * U);
    report({ module: 'chapter', fn: 'slerp', inputs: '4·10^3 pairs, angle 1e-7…π, both hemispheres', metric: 'rotation angle (rad) vs oracle',
      worst: worst.value, samples: worst.count, bound: 1e-14 });
  });
});

describe('chapter: animating bounding boxes', () => {
  it('animateAABB contains the box at every sampled time of a rotating, moving key pair, and is at most 10 % loose', () => {
    const rng = new Rng(81);
    const worst = new Worst();
    for (let c = 0; c < 20; c++) {
      const axis = Array.from(rng.unitVec3()), angle = rng.range(0.1, 3);
      const t0 = rng.vec3(-3, 3), t1 = rng.vec3(-3, 3);
      const box = { min: Array.from(rng.vec3(-2, 0)), max: Array.from(rng.vec3(0.1, 2)) };
      const start = O.translation(t0[0], t0[1], t0[2]);
      const end = O.multiply(O.translation(t1[0], t1[1], t1[2]), O.rodrigues(axis, angle));
      const got = chapter.animateAABB(box, start, end);
      expectNoNaN([...got.min, ...got.max]);
      const swept = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
      for (let k = 0; k <= 400; k++) {
        const u = k / 400;
        const M = O.multiply(O.translation(t0[0] + u * (t1[0] - t0[0]), t0[1] + u * (t1[1] - t0[1]), t0[2] + u * (t1[2] - t0[2])),
          O.rodrigues(axis, u * angle));
        const b = O.transformBox(M, box);
        for (let i = 0; i < 3; i++) {
          expect(got.min[i]).toBeLessThanOrEqual(b.min[i] + 1e-12);
          expect(got.max[i]).toBeGreaterThanOrEqual(b.max[i] - 1e-12);
          swept.min[i] = Math.min(swept.min[i], b.min[i]);
          swept.max[i] = Math.max(swept.max[i], b.max[i]);
        }
      }
      for (let i = 0; i < 3; i++) {
        const ratio = (got.max[i] - got.min[i]) / (swept.max[i] - swept.min[i]);
        worst.add(ratio - 1, { axis, angle, box });
      }
    }
    worst.expectAtMost(0.1 + 1e-5, 'animateAABB looseness (extent / swept extent − 1)');
    report({ module: 'chapter', fn: 'animateAABB', inputs: '20 random rotating+translating keys, 401 samples each', metric: 'extent / swept extent − 1',
      worst: worst.value, samples: worst.count, bound: 0.1 });
  });

  it('animateAABB of a pure translation is the union of the two key boxes', () => {
    const got = chapter.animateAABB({ min: [0, 0, 0], max: [1, 1, 1] }, O.identity(), O.translation(2, 3, 4));
    expect(relErr(got.min, [0, 0, 0])).toBeLessThanOrEqual(1e-5);
    expect(relErr(got.max, [3, 4, 5])).toBeLessThanOrEqual(1e-5);
    expect(got.min.every((x, i) => x <= [0, 0, 0][i])).toBe(true);
    expect(got.max.every((x, i) => x >= [3, 4, 5][i])).toBe(true);
  });
});
