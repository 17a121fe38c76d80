/**
 * Where OBB methods fail: the separating-axis test on float32 axes that are almost parallel, and
 * box transforms that forget the centre or the box's own orientation.
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { OBB as ThreeOBB } from 'three/examples/jsm/math/OBB.js';
import * as obb from '../../src/geometry/obb.js';
import { Rng } from '../../oracle/rng.js';
import { report } from '../../oracle/report.js';
import { type Box, type Pair, beamPair, nearlyParallelPair, pairScale, boxExcess, fromBoxFrame, rotationAxisAngle, f32, ericsonSat } from '../../oracle/obb.js';

/** intersects' documented margin, relative to pairScale. */
const SAT_MARGIN = 1e-7;

const three1 = new ThreeOBB(), three2 = new ThreeOBB();
function threeIntersects(a: Box, b: Box): boolean {
  three1.center.set(a.center[0], a.center[1], a.center[2]);
  three1.halfSize.set(a.halfExtents[0], a.halfExtents[1], a.halfExtents[2]);
  three1.rotation.fromArray(Array.from(a.rotation));
  three2.center.set(b.center[0], b.center[1], b.center[2]);
  three2.halfSize.set(b.halfExtents[0], b.halfExtents[1], b.halfExtents[2]);
  three2.rotation.fromArray(Array.from(b.rotation));
  return three1.intersectsOBB(three2);
}

const methods: [string, (a: Box, b: Box) => boolean][] = [
  ['raymath intersects (minors of R + edge slack)', (a, b) => obb.intersects(a, b)],
  ['three.js r187 intersectsOBB (ε = 2^-52)', threeIntersects],
  ['Ericson, ε = 2^-52 (no fix)', (a, b) => ericsonSat(a, b, { epsilon: 2 ** -52, skipParallel: 0, reorthonormalize: false })],
  ['Ericson, ε = 1e-6 on |R|', (a, b) => ericsonSat(a, b, { epsilon: 1e-6, skipParallel: 0, reorthonormalize: false })],
  ['Ericson, skip edge axes if |R_ij| > 1 − 1e-6', (a, b) => ericsonSat(a, b, { epsilon: 2 ** -52, skipParallel: 1e-6, reorthonormalize: false })],
  ['Ericson, R re-orthonormalized in double', (a, b) => ericsonSat(a, b, { epsilon: 2 ** -52, skipParallel: 0, reorthonormalize: true })],
];

interface Tally {
  falseSeparated: number;
  falseOverlap: number;
  /** wrong answers on pairs farther than the margin from touching */
  outsideMargin: number;
  /** largest |separation| / pairScale of a wrong answer */
  worst: number;
}

function tally(pairs: Pair[], f: (a: Box, b: Box) => boolean): Tally {
  const r: Tally = { falseSeparated: 0, falseOverlap: 0, outsideMargin: 0, worst: 0 };
  for (const p of pairs) {
    const want = p.separation <= 0;
    if (f(p.a, p.b) === want) continue;
    if (want) r.falseSeparated++;
    else r.falseOverlap++;
    const rel = Math.abs(p.separation) / pairScale(p.a, p.b);
    if (rel > SAT_MARGIN) r.outsideMargin++;
    if (rel > r.worst) r.worst = rel;
  }
  return r;
}

describe('OBB–OBB separating axes on nearly parallel float32 axes', () => {
  const rng = new Rng(2024);
  const overlapping: Pair[] = [], separated: Pair[] = [];
  for (let i = 0; i < 5000; i++) {
    overlapping.push(beamPair(rng, true));
    separated.push(beamPair(rng, false));
  }
  const near: Pair[] = [];
  for (let i = 0; i < 20000; i++) near.push(nearlyParallelPair(rng));

  it('the beam generator makes what it says: every pair overlaps or is separated by 1 % of the thickness (±2 %)', () => {
    for (const p of overlapping) expect(Math.abs(p.separation + 0.001)).toBeLessThan(2e-5);
    for (const p of separated) expect(Math.abs(p.separation - 0.001)).toBeLessThan(2e-5);
  });

  it('raymath: no wrong answer on 10^4 adversarial float32 beams; three.js r187 calls some overlaps separated', () => {
    const mineO = tally(overlapping, obb.intersects), mineS = tally(separated, obb.intersects);
    const threeO = tally(overlapping, threeIntersects), threeS = tally(separated, threeIntersects);
    expect(mineO.falseSeparated + mineO.falseOverlap).toBe(0);
    expect(mineS.falseSeparated + mineS.falseOverlap).toBe(0);
    // the documented difference: three's parallel-edge axes separate overlapping beams
    expect(threeO.falseSeparated).toBeGreaterThan(0);
    expect(threeS.falseOverlap).toBe(0);
    const rate = threeO.falseSeparated / overlapping.length;
    report({
      module: 'obb', fn: 'intersects', inputs: '5000 float32 beams (50×0.05×0.05, 1e-7…1e-5 rad apart) overlapping by 1 % of the thickness',
      metric: 'false "separated" rate', worst: 0, samples: overlapping.length, bound: 0,
      peer: { name: 'three.js r187 OBB.intersectsOBB', worst: rate, note: `${threeO.falseSeparated} of ${overlapping.length}` },
    });
    report({
      module: 'obb', fn: 'intersects', inputs: '5000 float32 beams separated by 1 % of the thickness',
      metric: 'false "overlap" rate', worst: 0, samples: separated.length, bound: 0,
      peer: { name: 'three.js r187 OBB.intersectsOBB', worst: threeS.falseOverlap / separated.length },
    });
  });

  it("three.js's false separations grow as the beams get closer to parallel (raymath: none at any angle)", () => {
    const rates: string[] = [], counts: number[] = [];
    const r2 = new Rng(77);
    for (const [lo, hi] of [[-7, -6], [-6, -5], [-5, -4], [-4, -3]]) {
      const pairs: Pair[] = [];
      for (let i = 0; i < 2000; i++) pairs.push(beamPair(r2, true, 10 ** lo, 10 ** hi));
      const t = tally(pairs, threeIntersects);
      expect(tally(pairs, obb.intersects).falseSeparated).toBe(0);
      counts.push(t.falseSeparated);
      rates.push(`1e${lo}…1e${hi} rad: ${((100 * t.falseSeparated) / pairs.length).toFixed(2)} %`);
    }
    expect(counts[0]).toBeGreaterThan(counts[3]);
    report({ module: 'obb', fn: 'intersects', inputs: 'overlapping float32 beams by the angle between them',
      metric: 'three.js false "separated" rate per angle decade', worst: 0, samples: 4000, note: rates.join('; ') });
  });

  it('alternative fixes: measured false results on beams and on 2·10^4 nearly parallel pairs (1e-9…1e-2 rad, near contact)', () => {
    const rows: Record<string, Tally & { beams: number }> = {};
    for (const [name, f] of methods) {
      const t = tally(near, f);
      const beams = tally(overlapping, f).falseSeparated + tally(separated, f).falseOverlap;
      rows[name] = { ...t, beams };
      report({
        module: 'obb', fn: 'intersects', inputs: `robustness variants: ${name}`,
        metric: 'wrong answers on 10^4 beams; largest |separation| / pair scale of a wrong answer on 2·10^4 nearly parallel pairs',
        worst: t.worst, samples: near.length + overlapping.length + separated.length,
        note: `beams wrong ${beams}; nearly parallel: ${t.falseSeparated} false separated, ${t.falseOverlap} false ` +
          `overlap, ${t.outsideMargin} outside the 1e-7 margin`,
      });
    }
    const mine = rows[methods[0][0]];
    expect(mine.beams).toBe(0);
    expect(mine.outsideMargin).toBe(0);
    // no fix: wrong on beams, and far outside any margin on nearly parallel pairs
    expect(rows[methods[2][0]].beams).toBeGreaterThan(0);
    expect(rows[methods[2][0]].worst).toBeGreaterThan(1e-4);
    // ε = 1e-6 fixes the beams but is conservative by about 1e-6 of the pair's size
    expect(rows[methods[3][0]].beams).toBe(0);
    expect(rows[methods[3][0]].falseSeparated).toBe(0);
    expect(rows[methods[3][0]].worst).toBeGreaterThan(10 * mine.worst);
    // skipping the edge axes near parallel fixes the beams but misses separations up to ~1e-4
    expect(rows[methods[4][0]].beams).toBe(0);
    expect(rows[methods[4][0]].worst).toBeGreaterThan(1e-5);
    // re-orthonormalizing R is as accurate as the minors (it is slower: a serial sqrt/divide chain)
    expect(rows[methods[5][0]].beams).toBe(0);
    expect(rows[methods[5][0]].outsideMargin).toBe(0);
  });
});

describe('OBB transforms: the centre and the box orientation', () => {
  it("three.js r187 applyMatrix4 leaves the centre unrotated and scales half sizes by the matrix's columns; raymath bounds the image", () => {
    const rng = new Rng(9);
    let threeOutside = 0, mineOutside = 0;
    const n = 300;
    for (let i = 0; i < n; i++) {
      const rot = f32(rotationAxisAngle(rng.unitVec3(), rng.range(0.3, 1.2)));
      const b: Box = { center: rng.vec3(-3, 3), halfExtents: Float32Array.of(rng.range(0.5, 2), rng.range(0.5, 2), rng.range(0.5, 2)), rotation: rot };
      const m = new THREE.Matrix4().compose(new THREE.Vector3(1, 2, 3), new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), rng.range(0, 3)),
        new THREE.Vector3(rng.range(0.3, 3), rng.range(0.3, 3), rng.range(0.3, 3)));
      const me = m.elements as number[];
      const t = new ThreeOBB(new THREE.Vector3(...b.center), new THREE.Vector3(...b.halfExtents), new THREE.Matrix3().fromArray(Array.from(rot)));
      t.applyMatrix4(m);
      const tb: Box = { center: f32([t.center.x, t.center.y, t.center.z]), halfExtents: f32([t.halfSize.x, t.halfSize.y, t.halfSize.z]),
        rotation: f32(t.rotation.elements) };
      const mine = obb.transform({ center: new Float32Array(3), halfExtents: new Float32Array(3), rotation: new Float32Array(9) }, b, me);
      const e = b.halfExtents;
      let tOut = 0, mOut = 0;
      for (let k = 0; k < 8; k++) {
        const q = fromBoxFrame(b, [k & 1 ? e[0] : -e[0], k & 2 ? e[1] : -e[1], k & 4 ? e[2] : -e[2]]);
        const p = [me[0] * q[0] + me[4] * q[1] + me[8] * q[2] + me[12], me[1] * q[0] + me[5] * q[1] + me[9] * q[2] + me[13],
          me[2] * q[0] + me[6] * q[1] + me[10] * q[2] + me[14]];
        tOut = Math.max(tOut, boxExcess(tb, p));
        mOut = Math.max(mOut, boxExcess(mine, p));
      }
      if (tOut > 1e-4) threeOutside++;
      if (mOut > 1e-5) mineOutside++;
    }
    expect(mineOutside).toBe(0);
    expect(threeOutside).toBeGreaterThan(n / 2);
    report({ module: 'obb', fn: 'transform', inputs: `${n} rotated boxes, rotation + non-uniform scale + translation`,
      metric: 'boxes that miss a mapped corner', worst: mineOutside, samples: n, bound: 0,
      peer: { name: 'three.js r187 OBB.applyMatrix4', worst: threeOutside } });
  });
});
