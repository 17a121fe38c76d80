/**
 * raymath/simd against the JS batch kernels on the same data (arrays allocated from one arena),
 * beside three.js and gl-matrix loops: points (affine and projective), boxes, one ray against
 * 10^3 and 10^5 boxes with the ray fixed and with rays changing call to call (so the branch
 * predictor cannot learn the hit pattern), and frustum culling of 10^4 boxes at a frustum's faces,
 * edges and corners (oracle/culling.ts). Times are ns per element. Also: what copying a caller's
 * own arrays into the arena and back costs, the batch size below which SIMD does not pay, the
 * JS/SIMD ratio in several fresh processes (the JS kernels' speed is bimodal across processes),
 * and the C -O3 figure of the same kernels (bench/c/kernels.c, when a C compiler exists).
 *
 * V8 runs wasm in a baseline tier first and tiers up hot functions in the background; on a loaded
 * machine a function can stay in the baseline tier for a whole measurement. The benchmark asks for
 * the optimized tier from the start (`npm run bench` runs Node with `--no-wasm-dynamic-tiering`,
 * and so do the child processes), the code a long-running page reaches; an application's first
 * calls run in the baseline tier.
 */
import { do_not_optimize } from 'mitata';
import { vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as rb from '../src/kernels/batch.js';
import * as rs from '../src/kernels/simd.js';
import * as fr from '../src/geometry/frustum.js';
import { adversarialBoxes as boxesAtFrustum, cullingScenes } from '../oracle/culling.js';
import { randomAffine, randomProjective } from '../oracle/box.js';
import { randomBox } from '../oracle/raybox.js';
import { Rng } from '../oracle/rng.js';
import type { SpeedCase } from './harness.js';
import type { Family } from './family.js';

export const POINTS = 10_000;
export const BOXES = 10_000;
/** Boxes culled per call (half grazing the frustum's boundary, half near it). */
export const CULL = 10_000;
export const RAY_BOXES = [1_000, 100_000] as const;
/** Rays cycled by the changing-ray cases: more than the branch predictor can learn. */
export const RAYS = 1024;
/** Batch sizes for the threshold cases. */
export const SMALL = [16, 64, 128, 256] as const;

interface Ray { origin: Float32Array; direction: Float32Array; tMax: number }

/** The benchmark's data: everything in one arena, plus ordinary copies for the copy-in/out case. */
export function setup() {
  const rng = new Rng(1414);
  const arena = rs.createArena(3 * POINTS * 4 + 6 * BOXES * 2 + 6 * (RAY_BOXES[0] + RAY_BOXES[1]) +
    2 * (RAY_BOXES[0] + RAY_BOXES[1]) + 6 * CULL + CULL / 4 + 4096);
  const points = arena.alloc(3 * POINTS), pointsOut = arena.alloc(3 * POINTS);
  for (let i = 0; i < points.length; i++) points[i] = rng.range(-10, 10);
  const userPoints = Float32Array.from(points), userOut = new Float32Array(3 * POINTS);
  const boxes = arena.alloc(6 * BOXES), boxesOut = arena.alloc(6 * BOXES);
  for (let i = 0; i < BOXES; i++) { const b = randomBox(rng); boxes.set(b.min, 6 * i); boxes.set(b.max, 6 * i + 3); }
  const affine = randomAffine(rng), projective = randomProjective(rng);
  const scenes = RAY_BOXES.map((n) => {
    const b = arena.alloc(6 * n);
    // boxes of half-size 0.1–1 in a cube of side 40: each ray hits a few percent, unpredictably
    for (let i = 0; i < n; i++) { const r = randomBox(rng, 20, -1, 0); b.set(r.min, 6 * i); b.set(r.max, 6 * i + 3); }
    return { n, boxes: b, t: arena.allocF64(n) };
  });
  const rays: Ray[] = [];
  for (let r = 0; r < RAYS; r++) {
    const o = Float32Array.of(rng.range(-25, 25), rng.range(-25, 25), -30);
    rays.push({ origin: o, direction: Float32Array.of(rng.range(-0.6, 0.6), rng.range(-0.6, 0.6), 1), tMax: Infinity });
  }
  const view = cullingScenes()[0];
  const frustum = fr.Frustum.fromMatrix(view.m, view.depth);
  const cullBoxes = arena.alloc(6 * CULL), mask = arena.allocU8(CULL);
  cullBoxes.set(boxesAtFrustum(rng, view, CULL >> 1, 'grazing'));
  cullBoxes.set(boxesAtFrustum(rng, view, CULL - (CULL >> 1), 'geometric'), 6 * (CULL >> 1));
  return { arena, points, pointsOut, userPoints, userOut, boxes, boxesOut, affine, projective, scenes, rays, frustum, cullBoxes, mask };
}
type Data = ReturnType<typeof setup>;

/** A kernel timed both ways on the same arena arrays: `js` runs batch, `simd` runs raymath/simd. */
export interface Pair { op: string; elements: number; js: () => void; simd: () => void }

/** The kernel pairs measured in process and in the fresh child processes. */
export function pairs(d: Data): Pair[] {
  const { points, pointsOut, boxes, boxesOut, affine, projective, rays } = d;
  const out: Pair[] = [
    { op: 'simd.transformPoints affine 10^4', elements: POINTS, js: () => { rb.transformPoints(pointsOut, points, affine); do_not_optimize(pointsOut); },
      simd: () => { rs.transformPoints(pointsOut, points, affine); do_not_optimize(pointsOut); } },
    { op: 'simd.transformPoints projective 10^4', elements: POINTS,
      js: () => { rb.transformPoints(pointsOut, points, projective); do_not_optimize(pointsOut); },
      simd: () => { rs.transformPoints(pointsOut, points, projective); do_not_optimize(pointsOut); } },
    { op: 'simd.transformBoxes affine 10^4', elements: BOXES, js: () => { rb.transformBoxes(boxesOut, boxes, affine); do_not_optimize(boxesOut); },
      simd: () => { rs.transformBoxes(boxesOut, boxes, affine); do_not_optimize(boxesOut); } },
    { op: 'simd.cullBoxes 10^4 boxes', elements: CULL, js: () => { do_not_optimize(rb.cullBoxes(d.mask, d.frustum, d.cullBoxes)); },
      simd: () => { do_not_optimize(rs.cullBoxes(d.mask, d.frustum, d.cullBoxes)); } },
  ];
  for (const s of d.scenes) {
    const label = s.n === 1000 ? '10^3' : '10^5';
    const fixed = rays[0];
    let k = 0, j = 0;
    out.push({ op: `simd.intersectRayBoxes ${label} boxes, one fixed ray`, elements: s.n,
      js: () => { do_not_optimize(rb.intersectRayBoxes(s.t, fixed, s.boxes)); }, simd: () => { do_not_optimize(rs.intersectRayBoxes(s.t, fixed, s.boxes)); } });
    out.push({ op: `simd.intersectRayBoxes ${label} boxes, rays changing`, elements: s.n,
      js: () => { k = (k + 1) & (RAYS - 1); do_not_optimize(rb.intersectRayBoxes(s.t, rays[k], s.boxes)); },
      simd: () => { j = (j + 1) & (RAYS - 1); do_not_optimize(rs.intersectRayBoxes(s.t, rays[j], s.boxes)); } });
  }
  return out;
}

const tmp = new Float32Array(3);

/**
 * Calls every pair for `ms` milliseconds: V8 runs wasm in its baseline tier first and compiles
 * the optimized tier in the background, so a short warm-up would time the baseline code.
 */
export function warmUp(ps: readonly Pair[], ms: number): void {
  const end = performance.now() + ms;
  while (performance.now() < end) for (const p of ps) { p.js(); p.simd(); }
}

function speed(): SpeedCase[] {
  const d = setup();
  warmUp(pairs(d), 400);
  const cases: SpeedCase[] = [];
  const tm = new THREE.Matrix4().fromArray(d.affine), tp = new THREE.Matrix4().fromArray(d.projective);
  const tv = new THREE.Vector3();
  for (const p of pairs(d)) {
    cases.push({ op: p.op, method: `simd.${p.op.split(' ')[0].slice(5)}`, lib: 'raymath', calls: p.elements, note: 'arena arrays', fn: p.simd });
    cases.push({ op: p.op, method: `batch.${p.op.split(' ')[0].slice(5)}`, lib: 'raymath', calls: p.elements, note: 'the same arena arrays', fn: p.js });
  }
  const { points, pointsOut, userPoints, userOut, boxes, boxesOut, affine } = d;
  // peers: per-element loops over the same packed data
  for (const [op, m, tmat] of [['simd.transformPoints affine 10^4', affine, tm], ['simd.transformPoints projective 10^4', d.projective, tp]] as const) {
    cases.push({ op, method: 'vec3.transformMat4 loop', lib: 'gl-matrix', calls: POINTS, fn: () => {
      for (let i = 0; i < points.length; i += 3) {
        tmp[0] = points[i]; tmp[1] = points[i + 1]; tmp[2] = points[i + 2];
        glVec3.transformMat4(tmp, tmp, m);
        pointsOut[i] = tmp[0]; pointsOut[i + 1] = tmp[1]; pointsOut[i + 2] = tmp[2];
      }
      do_not_optimize(pointsOut);
    } });
    cases.push({ op, method: 'Vector3.applyMatrix4 loop', lib: 'three', calls: POINTS, fn: () => {
      for (let i = 0; i < points.length; i += 3) tv.fromArray(points, i).applyMatrix4(tmat).toArray(pointsOut, i);
      do_not_optimize(pointsOut);
    } });
  }
  cases.push({ op: 'simd.transformPoints affine 10^4', method: 'simd.transformPoints + copy in/out', lib: 'raymath', calls: POINTS,
    note: "the caller's own arrays copied into the arena and back", fn: () => {
    points.set(userPoints);
    rs.transformPoints(pointsOut, points, affine);
    userOut.set(pointsOut);
    do_not_optimize(userOut);
  } });
  const tBox = new THREE.Box3();
  cases.push({ op: 'simd.transformBoxes affine 10^4', method: 'Box3.applyMatrix4 loop', lib: 'three', calls: BOXES, fn: () => {
    for (let i = 0; i < boxes.length; i += 6) {
      tBox.min.fromArray(boxes, i); tBox.max.fromArray(boxes, i + 3);
      tBox.applyMatrix4(tm);
      tBox.min.toArray(boxesOut, i); tBox.max.toArray(boxesOut, i + 3);
    }
    do_not_optimize(boxesOut);
  } });
  // three: Ray.intersectBox over Box3 objects (its own layout), rays changing, 10^3 boxes
  const s0 = d.scenes[0];
  const tBoxes: any[] = [];
  for (let i = 0; i < s0.n; i++) tBoxes.push(new THREE.Box3(new THREE.Vector3().fromArray(s0.boxes, 6 * i),
    new THREE.Vector3().fromArray(s0.boxes, 6 * i + 3)));
  const tRays = d.rays.map((r) => new THREE.Ray(new THREE.Vector3().fromArray(r.origin), new THREE.Vector3().fromArray(r.direction)));
  const hit = new THREE.Vector3();
  let k = 0;
  cases.push({ op: 'simd.intersectRayBoxes 10^3 boxes, rays changing', method: 'Ray.intersectBox loop', lib: 'three', calls: s0.n,
    note: 'Box3 objects', fn: () => {
    k = (k + 1) & (RAYS - 1);
    const r = tRays[k];
    let hits = 0;
    for (let i = 0; i < tBoxes.length; i++) if (r.intersectBox(tBoxes[i], hit) !== null) hits++;
    do_not_optimize(hits);
  } });
  // the threshold: small batches, where the call and its setup weigh most
  for (const n of SMALL) {
    const op = `simd.transformPoints affine, ${n} points`;
    cases.push({ op, method: 'simd.transformPoints', lib: 'raymath', calls: n, note: 'arena arrays, SIMD at any size',
      fn: () => { rs.transformPoints(pointsOut, points, affine, n); do_not_optimize(pointsOut); } });
    cases.push({ op, method: 'batch.transformPoints', lib: 'raymath', calls: n,
      fn: () => { rb.transformPoints(pointsOut, points, affine, n); do_not_optimize(pointsOut); } });
  }
  return cases;
}

const here = dirname(fileURLToPath(import.meta.url));

/** The repository root: bench/ in the sources, dist/ once bundled. */
function repoRoot(): string {
  let dir = here;
  while (!existsSync(join(dir, 'package.json'))) dir = dirname(dir);
  return dir;
}

export interface ProcessSpread { op: string; js: number[]; simd: number[]; ratio: number[] }

/**
 * The JS/SIMD ratio of every pair in `processes` fresh Node processes (bench/simd-child.ts, each
 * timing its pairs interleaved): the spread shows whether a ratio depends on which mode the JS
 * kernel's process landed in.
 */
export async function processSpread(processes: number, log: (s: string) => void): Promise<ProcessSpread[]> {
  const root = repoRoot();
  const { buildSync } = await import('esbuild');
  const child = join(root, 'dist', 'simd-child.mjs');
  mkdirSync(dirname(child), { recursive: true });
  buildSync({ entryPoints: [join(root, 'bench', 'simd-child.ts')], bundle: true, platform: 'node', format: 'esm', packages: 'external',
    outfile: child, logLevel: 'warning' });
  const rows = new Map<string, ProcessSpread>();
  for (let p = 0; p < processes; p++) {
    const r = spawnSync(process.execPath, ['--no-wasm-dynamic-tiering', child], { cwd: root, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`simd child process failed: ${r.stderr}`);
    const got = JSON.parse(r.stdout) as { op: string; js: number; simd: number }[];
    for (const g of got) {
      const row = rows.get(g.op) ?? { op: g.op, js: [], simd: [], ratio: [] };
      row.js.push(g.js); row.simd.push(g.simd); row.ratio.push(g.js / g.simd);
      rows.set(g.op, row);
    }
    log(`  process ${p + 1}/${processes} done`);
  }
  return [...rows.values()];
}

/** ns per element of bench/c/kernels.c built with `cc -O3 -march=native`, or why there is none. */
export function cFigures(log: (s: string) => void): { compiler: string; ns: Record<string, number> } | { skipped: string } {
  const root = repoRoot();
  let compiler: string;
  try {
    compiler = execFileSync('cc', ['--version'], { encoding: 'utf8' }).split('\n')[0];
  } catch {
    return { skipped: 'no C compiler (cc) on this machine' };
  }
  const exe = join(root, 'dist', 'c-kernels');
  mkdirSync(dirname(exe), { recursive: true });
  execFileSync('cc', ['-O3', '-march=native', '-o', exe, join(root, 'bench', 'c', 'kernels.c'), '-lm']);
  log(`  built bench/c/kernels.c with ${compiler}`);
  return { compiler, ns: JSON.parse(execFileSync(exe, { encoding: 'utf8' })) as Record<string, number> };
}

const fmt = (x: number) => x.toFixed(2);

async function extra(opts: { quick: boolean; log: (s: string) => void }): Promise<unknown> {
  const { log } = opts;
  log('\nsimd: the JS/SIMD ratio in fresh processes (ns per element)');
  const spread = await processSpread(opts.quick ? 3 : 7, log);
  log('| kernel | JS batch, per process | SIMD, per process | ratio min – median – max |');
  log('| --- | --- | --- | --- |');
  for (const s of spread) {
    const r = [...s.ratio].sort((a, b) => a - b);
    log(`| ${s.op} | ${s.js.map(fmt).join(' ')} | ${s.simd.map(fmt).join(' ')} | ${fmt(r[0])} – ${fmt(r[(r.length - 1) >> 1])} – ${fmt(r[r.length - 1])} |`);
  }
  log('\nsimd: the same kernels in C (double arithmetic), ns per element');
  const c = cFigures(log);
  if ('skipped' in c) log(`  skipped: ${c.skipped}`);
  else for (const [k, v] of Object.entries(c.ns)) log(`  ${k}: ${fmt(v)}`);
  return { processSpread: spread, c };
}

export const simdFamily: Family = {
  name: 'simd',
  speed,
  accuracy: () => [],
  chart: [],
  extra,
};
