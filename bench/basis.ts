/**
 * Orthonormal basis from a unit vector: raymath's Duff et al. basis, Frisvad's 2012 basis (written
 * here from the paper) and the chapter's constructCoordinateSystem. Error: the oracle's deviation
 * from a right-handed orthonormal basis {n, b, c}, with b, c as stored (float32).
 */
import { do_not_optimize } from 'mitata';
import * as rv from '../src/core/vec3.js';
import * as chapter from '../src/chapter/chapter.js';
import { Rng } from '../oracle/rng.js';
import { orthonormalityError } from '../oracle/vec3.js';
import { POOL, type SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const BASIS = 'orthonormal basis';

// Frisvad 2012, "Building an Orthonormal Basis from a 3D Unit Vector Without Normalization", JGT 16(3).
export function frisvadBasis(outB: Float32Array, outC: Float32Array, n: ArrayLike<number>): Float32Array {
  const x = n[0], y = n[1], z = n[2];
  if (z < -0.9999999) {
    outB[0] = 0; outB[1] = -1; outB[2] = 0;
    outC[0] = -1; outC[1] = 0; outC[2] = 0;
    return outB;
  }
  const a = 1 / (1 + z);
  const b = -x * y * a;
  outB[0] = 1 - x * x * a; outB[1] = b; outB[2] = -x;
  outC[0] = b; outC[1] = 1 - y * y * a; outC[2] = -y;
  return outB;
}

type Basis = (n: Float32Array) => [ArrayLike<number>, ArrayLike<number>];
const B = new Float32Array(3), C = new Float32Array(3);

const methods: [string, string, string, Basis][] = [
  ['raymath orthonormalBasis (Duff)', 'raymath', 'orthonormalBasis', (n) => { rv.orthonormalBasis(B, C, n); return [B, C]; }],
  ['Frisvad 2012', 'bench', 'Frisvad', (n) => { frisvadBasis(B, C, n); return [B, C]; }],
  ['chapter constructCoordinateSystem', 'chapter', 'constructCoordinateSystem', (n) => {
    const r = chapter.constructCoordinateSystem(n);
    return [Float32Array.from(r.v2), Float32Array.from(r.v3)];
  }],
];

/** Unit float32 vector within `eps` of the pole (0, 0, sign), random azimuth. */
function nearPole(rng: Rng, sign: number, lo: number, hi: number): Float32Array {
  const t = Math.pow(10, rng.range(lo, hi)), phi = rng.range(0, 2 * Math.PI);
  return Float32Array.of(t * Math.cos(phi), t * Math.sin(phi), sign * Math.sqrt(1 - t * t));
}

export function basisRegimes(rng: Rng, n: number): [string, Float32Array[]][] {
  const mk = (f: () => Float32Array) => Array.from({ length: n }, f);
  return [
    ['random', mk(() => rng.unitVec3())],
    ['near the south pole (z ≈ −1)', [
      Float32Array.of(0.00038527316, 0.00038460016, -0.99999988079),
      Float32Array.of(-0.00019813581, -0.00008946839, -0.99999988079),
      ...mk(() => nearPole(rng, -1, -4, -2.5)),
    ]],
    ['near the north pole (z ≈ +1)', mk(() => nearPole(rng, 1, -4, -2.5))],
    ['near the ±x axis (|x| ≈ 0.001)',
      mk(() => { const x = (rng.next() < 0.5 ? -1 : 1) * rng.range(0.0009, 0.0011), phi = rng.range(0, 2 * Math.PI),
      r = Math.sqrt(1 - x * x); return Float32Array.of(x, r * Math.cos(phi), r * Math.sin(phi)); })],
    ['axes (±x, ±y, ±z)', [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]].map((v) => Float32Array.from(v))],
  ];
}

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 1);
  const rows: Accuracy[] = [];
  for (const [regime, inputs] of basisRegimes(rng, opts.n)) {
    for (const [method, lib, , f] of methods) {
      const e = new Errors();
      for (const n of inputs) {
        const [b, c] = f(n);
        let finite = true;
        for (let i = 0; i < 3; i++) if (!Number.isFinite(b[i]) || !Number.isFinite(c[i])) finite = false;
        e.add(finite ? orthonormalityError(n, b, c) : NaN);
      }
      rows.push(e.summary(BASIS, method, lib, regime, 'orthonormality deviation'));
    }
  }
  return rows;
}

function speed(): SpeedCase[] {
  const rng = new Rng(41);
  const N: Float32Array[] = [];
  for (let i = 0; i < POOL; i++) N.push(rng.unitVec3());
  const b = new Float32Array(3), c = new Float32Array(3);
  return [
    { op: 'basis', method: 'orthonormalBasis', lib: 'raymath', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) rv.orthonormalBasis(b, c, N[i]); do_not_optimize(b); do_not_optimize(c); } },
    { op: 'basis', method: 'Frisvad', lib: 'bench', calls: POOL,
      fn: () => { for (let i = 0; i < POOL; i++) frisvadBasis(b, c, N[i]); do_not_optimize(b); do_not_optimize(c); } },
    { op: 'basis', method: 'constructCoordinateSystem', lib: 'chapter', calls: POOL,
      fn: () => { let r: any; for (let i = 0; i < POOL; i++) r = chapter.constructCoordinateSystem(N[i]); do_not_optimize(r); } },
  ];
}

export const basisFamily: Family = {
  name: 'basis',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: BASIS, method, time: { op: 'basis', lib: lib as any, method: m } })),
};
