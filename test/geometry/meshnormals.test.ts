import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { triangleNormals, vertexNormals } from '../../src/geometry/meshnormals.js';
import * as normals from '../../src/geometry/meshnormals.js';
import { Rng } from '../../oracle/rng.js';
import { Worst, expectNoNaN } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import {
  angleBetween, cube, exactTriangleCross, grid, norm, triangleNormals64, unit, uvSphere, vertexNormals64, type Mesh, type Vec,
} from '../../oracle/normals.js';

const DEG = 180 / Math.PI;

function at(a: ArrayLike<number>, i: number): Vec {
  return [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
}

/** A random mesh: a jittered, randomly warped grid with random diagonals and a few shuffled triangles. */
function randomMesh(rng: Rng, w: number, h: number): Mesh {
  const amp = rng.range(0.1, 2);
  const m = grid(w, h, (i, j) => [i + rng.range(-0.4, 0.4), j + rng.range(-0.4, 0.4), amp * Math.sin(i * 0.7) * Math.cos(j * 0.4) + rng.range(-0.3, 0.3)]);
  for (let t = 0; t < m.indices.length; t += 6) {
    if (rng.next() < 0.5) {
      // flip the quad's diagonal: (a,b,d),(a,d,c) -> (a,b,c),(b,d,c)
      const a = m.indices[t], b = m.indices[t + 1], d = m.indices[t + 2], c = m.indices[t + 5];
      m.indices.set([a, b, c, b, d, c], t);
    }
  }
  return m;
}

/** Largest angle (radians) between corresponding nonzero normals; requires both zero where either is. */
function worstAngle(got: ArrayLike<number>, want: ArrayLike<number>, worst: Worst, what: string): void {
  for (let v = 0; v < want.length; v += 3) {
    const g = [got[v], got[v + 1], got[v + 2]], w = [want[v], want[v + 1], want[v + 2]];
    if (norm(w) === 0) {
      expect(norm(g), `${what}: vertex ${v / 3} should be zero`).toBe(0);
      continue;
    }
    worst.add(angleBetween(g, w), { vertex: v / 3, got: g, want: w });
  }
}

describe('triangleNormals', () => {
  it('unit normals agree with the float64 oracle to float32 rounding on 10^4 random triangles', () => {
    const rng = new Rng(11);
    const n = 10000;
    const positions = new Float32Array(9 * n);
    for (let i = 0; i < positions.length; i++) positions[i] = rng.logMagnitude(-3, 3);
    const indices = Uint32Array.from({ length: 3 * n }, (_, i) => i);
    const out = new Float32Array(3 * n);
    triangleNormals(out, positions, indices);
    expectNoNaN(out, 'triangleNormals');
    const angle = new Worst(), unitErr = new Worst();
    const want = triangleNormals64(positions, indices);
    worstAngle(out, want, angle, 'random');
    for (let t = 0; t < 3 * n; t += 3) unitErr.add(Math.abs(norm(out.subarray(t, t + 3)) - 1));
    angle.expectAtMost(2e-7, 'angle to float64 normal (rad)');
    unitErr.expectAtMost(2e-7, '| |n| - 1 |');
    report({ module: 'normals', fn: 'triangleNormals', inputs: '10^4 random triangles, |coords| 1e-3..1e3', metric: 'angle to float64 normal (rad)',
      worst: angle.value, samples: n, bound: 2e-7 });
  });

  it('long slivers get the exact normal direction (double arithmetic, no float32 cancellation)', () => {
    const rng = new Rng(12);
    const angle = new Worst();
    for (let k = 0; k < 2000; k++) {
      // a needle 10^4 long and 10^-3 wide, far from the origin
      const o = rng.vec3(-1000, 1000), d = rng.unitVec3(), s = rng.unitVec3();
      const p = Float32Array.of(...o, ...[0, 1, 2].map((i) => o[i] + 1e4 * d[i]), ...[0, 1, 2].map((i) => o[i] + 5e3 * d[i] + 1e-3 * s[i]));
      const out = new Float32Array(3);
      triangleNormals(out, p, Uint32Array.of(0, 1, 2));
      const want = exactTriangleCross(p.subarray(0, 3), p.subarray(3, 6), p.subarray(6, 9));
      if (norm(want) === 0) continue;
      angle.add(angleBetween(out, want), Array.from(p));
    }
    angle.expectAtMost(2e-7, 'sliver angle to exact cross product (rad)');
    report({ module: 'normals', fn: 'triangleNormals', inputs: '2000 slivers 1e4 x 1e-3, |origin| <= 1e3', metric: 'angle to exact normal (rad)',
      worst: angle.value, samples: angle.count, bound: 2e-7, note: 'float32 storage, double arithmetic' });
  });

  it('degenerate triangles give the zero vector, never NaN, and extreme magnitudes stay unit', () => {
    const p = Float32Array.of(
      0, 0, 0, 1, 1, 1, 2, 2, 2, // 0-2 collinear
      3e38, 3e38, 0, -3e38, 3e38, 0, 0, -3e38, 0, // 3-5 huge
      1e-44, 0, 0, 0, 1e-44, 0, 0, 0, 0, // 6-8 denormal
      1, 2, 3, // 9
    );
    const idx = Uint32Array.of(0, 1, 2, 9, 9, 9, 0, 0, 9, 3, 4, 5, 8, 6, 7);
    const out = new Float32Array(idx.length).fill(7);
    triangleNormals(out, p, idx);
    expectNoNaN(out, 'degenerate');
    expect(Array.from(out.subarray(0, 9))).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(Array.from(out.subarray(9, 12))).toEqual([0, 0, 1]);
    expect(Array.from(out.subarray(12, 15))).toEqual([0, 0, 1]);
  });
});

describe('vertexNormals', () => {
  it('angle weighting gives every cube corner (±1,±1,±1)/√3 for every choice of diagonals; uniform averaging is 19.5° off', () => {
    const wantDir = (v: number): Vec => unit([v & 1 ? 1 : -1, v & 2 ? 1 : -1, v & 4 ? 1 : -1]);
    const angleW = new Worst(), uniformW = new Worst(), areaW = new Worst();
    for (let mask = 0; mask < 64; mask++) {
      const m = cube([0, 1, 2, 3, 4, 5].map((f) => ((mask >> f) & 1) === 1));
      const out = vertexNormals(new Float32Array(24), m.positions, m.indices);
      expectNoNaN(out, 'cube');
      const uniform = vertexNormals64(m.positions, m.indices, 'uniform');
      const area = vertexNormals(new Float32Array(24), m.positions, m.indices, 'area');
      for (let v = 0; v < 8; v++) {
        angleW.add(angleBetween(at(out, v), wantDir(v)), { mask, v });
        uniformW.add(angleBetween(at(uniform, v), wantDir(v)), { mask, v });
        areaW.add(angleBetween(at(area, v), wantDir(v)), { mask, v });
      }
    }
    angleW.expectAtMost(1e-7, 'angle-weighted cube corner (rad)');
    // The chapter's unweighted average: a corner seeing 2 triangles of one face and 1 of the others
    // points along (2,1,1) instead of (1,1,1): acos(4/√18) = 19.47°.
    expect(uniformW.value * DEG).toBeCloseTo(Math.acos(4 / Math.sqrt(18)) * DEG, 3);
    expect(areaW.value * DEG).toBeGreaterThan(19); // area weighting splits a face's area unevenly too
    report({ module: 'normals', fn: 'vertexNormals', inputs: 'cube, all 64 diagonal choices, angle weighting', metric: 'angle to (±1,±1,±1)/√3 (rad)',
      worst: angleW.value, samples: angleW.count, bound: 1e-7,
      peer: { name: 'unweighted average (chapter)', worst: uniformW.value, note: `${(uniformW.value * DEG).toFixed(2)}°` },
      note: `area weighting: ${(areaW.value * DEG).toFixed(2)}°` });
  });

  it('a corner whose face is split in two gets the same angle-weighted normal as the unsplit corner', () => {
    // Corner at the origin with faces in the planes x=0, y=0, z=0 (normals +x, +y, +z).
    const p = Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1);
    const unsplit = Uint32Array.of(0, 2, 3, 0, 3, 1, 0, 1, 2); // faces +x, +y, +z
    const split = Uint32Array.of(0, 2, 4, 0, 4, 3, 0, 3, 1, 0, 1, 2); // face x=0 cut along (0,1,1)
    const a = vertexNormals(new Float32Array(15), p, unsplit);
    const b = vertexNormals(new Float32Array(15), p, split);
    expect(angleBetween(at(a, 0), [1, 1, 1])).toBeLessThan(1e-7);
    expect(angleBetween(at(b, 0), at(a, 0))).toBeLessThan(1e-7);
    const u = vertexNormals64(p, split, 'uniform');
    const off = angleBetween(at(u, 0), [1, 1, 1]) * DEG;
    expect(off).toBeGreaterThan(19.4);
    expect(off).toBeLessThan(19.5);
  });

  it('angle weighting is invariant under splitting a triangle through a vertex, on random meshes', () => {
    const rng = new Rng(21);
    const worst = new Worst();
    for (let trial = 0; trial < 40; trial++) {
      const m = randomMesh(rng, 12, 9);
      const before = vertexNormals(new Float32Array(m.positions.length), m.positions, m.indices);
      // split every 3rd triangle (a,b,c) into (a,b,m),(a,m,c) with m on bc (a new vertex)
      const pos = Array.from(m.positions), idx: number[] = [];
      for (let t = 0; t < m.indices.length; t += 3) {
        const a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        if ((t / 3) % 3 !== 0) { idx.push(a, b, c); continue; }
        const s = rng.range(0.2, 0.8), mi = pos.length / 3;
        for (let k = 0; k < 3; k++) pos.push((1 - s) * m.positions[3 * b + k] + s * m.positions[3 * c + k]);
        idx.push(a, b, mi, a, mi, c);
      }
      const p2 = Float32Array.from(pos), i2 = Uint32Array.from(idx);
      const after = vertexNormals(new Float32Array(p2.length), p2, i2);
      // the new vertex is not exactly on bc after float32 rounding: allow that tiny bend
      for (let v = 0; v < m.positions.length / 3; v++) worst.add(angleBetween(at(after, v), at(before, v)), { trial, v });
    }
    worst.expectAtMost(1e-5, 'split invariance (rad)');
    report({ module: 'normals', fn: 'vertexNormals', inputs: '40 random meshes, 1/3 of triangles split through a vertex',
      metric: 'angle change at original vertices (rad)', worst: worst.value, samples: worst.count, bound: 1e-5,
      note: 'the split point is rounded to float32, so it is off the edge by ~1e-7' });
  });

  for (const weighting of ['angle', 'area'] as const) {
    it(`'${weighting}' weighting agrees with the float64 oracle on random meshes`, () => {
      const rng = new Rng(weighting === 'angle' ? 31 : 32);
      const worst = new Worst();
      for (let trial = 0; trial < 40; trial++) {
        const m = randomMesh(rng, 15, 10);
        const out = vertexNormals(new Float32Array(m.positions.length), m.positions, m.indices, weighting);
        expectNoNaN(out, weighting);
        worstAngle(out, vertexNormals64(m.positions, m.indices, weighting), worst, weighting);
      }
      worst.expectAtMost(2e-7, `${weighting}-weighted normal vs oracle (rad)`);
      report({ module: 'normals', fn: 'vertexNormals', inputs: `40 random 15x10 grid meshes, '${weighting}'`, metric: 'angle to float64 oracle (rad)',
        worst: worst.value, samples: worst.count, bound: 2e-7 });
    });
  }

  it("'area' weighting agrees with three.js computeVertexNormals (which is area-weighted)", () => {
    const rng = new Rng(41);
    const worst = new Worst();
    for (let trial = 0; trial < 10; trial++) {
      const m = randomMesh(rng, 20, 20);
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(m.positions, 3));
      g.setIndex(new THREE.BufferAttribute(m.indices, 1));
      g.computeVertexNormals();
      const theirs = g.getAttribute('normal').array as Float32Array;
      const ours = vertexNormals(new Float32Array(m.positions.length), m.positions, m.indices, 'area');
      const want = vertexNormals64(m.positions, m.indices, 'area');
      const peer = new Worst();
      worstAngle(theirs, want, peer, 'three');
      worstAngle(ours, theirs, worst, 'vs three');
      expect(peer.value).toBeLessThan(1e-5);
    }
    worst.expectAtMost(1e-5, 'area weighting vs three.js (rad)');
  });

  it('UV-sphere angle-weighted normals are within 0.1° of the analytic ones at 64x32 and converge as h² (area weighting: h)', () => {
    const worstOf: Record<string, number> = {};
    for (const [seg, rings] of [[16, 8], [32, 16], [64, 32]] as const) {
      const m = uvSphere(seg, rings, 2.5);
      for (const weighting of ['angle', 'area'] as const) {
        const out = vertexNormals(new Float32Array(m.positions.length), m.positions, m.indices, weighting);
        expectNoNaN(out, 'sphere');
        const worst = new Worst();
        for (let v = 0; v < m.positions.length / 3; v++) worst.add(angleBetween(at(out, v), at(m.positions, v)), v);
        worstOf[`${weighting}${seg}`] = worst.value;
        const bound = weighting === 'angle' && seg === 64 ? 2e-3 : undefined;
        if (bound !== undefined) worst.expectAtMost(bound, `sphere ${seg}x${rings} (rad)`);
        report({ module: 'normals', fn: 'vertexNormals', inputs: `UV sphere ${seg}x${rings}, '${weighting}'`, metric: 'angle to analytic normal (rad)',
          worst: worst.value, samples: worst.count, bound });
      }
    }
    // halving the spacing divides the worst error by about 4 with angle weighting, 2 with area
    expect(worstOf.angle32 / worstOf.angle64).toBeGreaterThan(3.5);
    expect(worstOf.area32 / worstOf.area64).toBeLessThan(2.5);
    expect(worstOf.area64).toBeGreaterThan(5 * worstOf.angle64);
  });

  it('degenerate and isolated cases give zero normals, never NaN', () => {
    const p = Float32Array.of(
      0, 0, 0, 1, 0, 0, 0, 1, 0, // 0-2 a real triangle
      5, 5, 5, // 3 isolated
      2, 2, 2, 3, 3, 3, 4, 4, 4, // 4-6 collinear only
      7, 7, 7, // 7 used only by repeated-index triangles
      0, 0, 9, 1, 0, 9, 0, 1, 9, // 8-10 two opposite triangles: normals cancel
      3e38, 0, 0, 0, 3e38, 0, 0, 0, 3e38, // 11-13 huge
    );
    const idx = Uint32Array.of(0, 1, 2, 4, 5, 6, 7, 7, 7, 7, 0, 7, 0, 0, 1, 8, 9, 10, 8, 10, 9, 11, 12, 13);
    for (const weighting of ['angle', 'area'] as const) {
      const out = vertexNormals(new Float32Array(p.length).fill(9), p, idx, weighting);
      expectNoNaN(out, weighting);
      expect(Array.from(out.subarray(0, 3))).toEqual([0, 0, 1]);
      expect(Array.from(out.subarray(9, 30))).toEqual(new Array(21).fill(0));
      expect(angleBetween(at(out, 11), [1, 1, 1])).toBeLessThan(1e-7);
    }
    // empty mesh, and a mesh with no triangles
    expect(vertexNormals(new Float32Array(0), new Float32Array(0), new Uint32Array(0)).length).toBe(0);
    expect(Array.from(vertexNormals(new Float32Array(3).fill(1), Float32Array.of(1, 2, 3), new Uint32Array(0)))).toEqual([0, 0, 0]);
  });

  it('out may be the positions array, and number[] / Float64Array outputs work', () => {
    const m = uvSphere(12, 6);
    const want = vertexNormals(new Float32Array(m.positions.length), m.positions, m.indices);
    const inPlace = Float32Array.from(m.positions);
    expect(vertexNormals(inPlace, inPlace, m.indices)).toBe(inPlace);
    expect(Array.from(inPlace)).toEqual(Array.from(want));
    const f64 = vertexNormals(new Float64Array(m.positions.length), m.positions, m.indices, 'area');
    const arr = vertexNormals(new Array<number>(m.positions.length).fill(0), Array.from(m.positions), Array.from(m.indices), 'area');
    expect(arr).toEqual(Array.from(f64));
  });
});

describe('normals: bad indices are a RangeError, checked once before any work', () => {
  // a unit square of two triangles: 4 vertices
  const positions = Float32Array.of(0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0);
  const bad: [string, number[]][] = [
    ['out of range', [0, 1, 4]],
    ['negative', [0, -1, 2]],
    ['non-integer', [0, 1.5, 2]],
    ['NaN', [0, NaN, 2]],
  ];

  for (const [what, tri] of bad) {
    it(`vertexNormals ('angle' and 'area') with a ${what} index`, () => {
      const out = new Float32Array(12).fill(7);
      const indices = [0, 1, 2, ...tri];
      expect(() => normals.vertexNormals(out, positions, indices)).toThrow(RangeError);
      expect(() => normals.vertexNormals(out, positions, indices, 'area')).toThrow(/indices\[\d\]/);
      // checked before any work: out is untouched
      expect(Array.from(out)).toEqual(new Array(12).fill(7));
    });

    it(`triangleNormals with a ${what} index`, () => {
      expect(() => normals.triangleNormals(new Float32Array(6), positions, [0, 1, 2, ...tri])).toThrow(RangeError);
    });
  }

  it('valid meshes still work, a trailing partial triangle is ignored, an unknown weighting is refused', () => {
    const out = normals.vertexNormals(new Float32Array(12), positions, Uint32Array.of(0, 1, 2, 0, 2, 3, 9));
    expect(Array.from(out.subarray(0, 3))).toEqual([0, 0, 1]);
    expect(() => normals.vertexNormals(new Float32Array(12), positions, [0, 1, 2], 'flat' as 'angle')).toThrow(RangeError);
  });
});

describe('triangleNormals and area-weighted vertexNormals agree bit for bit', () => {
  // with every vertex in one triangle only, the area sum at a vertex is that triangle's cross
  // product and both normalize it the same way: the two copies of the triangle read must agree
  it('on 10^4 disjoint random triangles (slivers and degenerate ones included), vertices in any order', () => {
    const rng = new Rng(5101);
    const t = 10000;
    const positions = new Float32Array(9 * t);
    for (let i = 0; i < positions.length; i++) positions[i] = rng.range(-10, 10);
    for (let i = 0; i < t; i += 10) positions.copyWithin(9 * i + 3, 9 * i, 9 * i + 3); // repeated vertex
    for (let i = 5; i < t; i += 10) for (let k = 0; k < 3; k++) positions[9 * i + 6 + k] =
      Math.fround(positions[9 * i + k] + 1e-6 * (positions[9 * i + 3 + k] - positions[9 * i + k]));
    // a permutation of the vertices, so each triangle's corners sit anywhere in the array
    const perm = Array.from({ length: 3 * t }, (_, i) => i);
    for (let i = perm.length - 1; i > 0; i--) { const j = rng.int(i + 1); [perm[i], perm[j]] = [perm[j], perm[i]]; }
    const shuffled = new Float32Array(9 * t), indices = new Uint32Array(3 * t);
    for (let v = 0; v < 3 * t; v++) { shuffled.set(positions.subarray(3 * v, 3 * v + 3), 3 * perm[v]); indices[v] = perm[v]; }
    for (const make of [(n: number) => new Float64Array(n), (n: number) => new Float32Array(n)]) {
      const perTriangle = triangleNormals(make(9 * t), shuffled, indices);
      const perVertex = vertexNormals(make(9 * t), shuffled, indices, 'area');
      for (let v = 0; v < 3 * t; v++) {
        const tri = Math.floor(v / 3);
        for (let k = 0; k < 3; k++) {
          // === : a degenerate triangle's zero may be −0 from the cross product, +0 after the sum
          if (!(perVertex[3 * indices[v] + k] === perTriangle[3 * tri + k])) expect.fail(`vertex ${v} of triangle ${tri}[${k}]`);
        }
      }
    }
  });
});
