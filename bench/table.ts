/**
 * The speed table: per operation, each library's median, spread and raymath/peer ratio, and the
 * speed targets, each marked met or "target missed" (a missed target is information: the bench's exit
 * code does not depend on it).
 */
import { fmtNs, ratioOf, type CaseResult, type Target } from './harness.js';

export const TARGETS: Target[] = [
  // every operation raymath shares with gl-matrix: no slower than gl-matrix
  ...(
    [
      ['vec3.dot', 'dot'],
      ['vec3.cross', 'cross'],
      ['vec3.normalize', 'normalize'],
      ['vec3.transformPoint', 'transformPoint'],
      ['mat4.multiply', 'multiply'],
      ['mat4.invert', 'invert'],
      ['mat4.lookAt', 'lookAt'],
      ['mat4.fromEuler', 'fromEuler'],
      ['mat4.perspective', 'perspective'],
      ['quat.multiply', 'multiply'],
      ['quat.slerp', 'slerp'],
      ['quat.rotate', 'rotateVec3'],
    ] as const
  ).map(([op, method]): Target => ({ label: `${op} vs gl-matrix`, num: { op, lib: 'raymath', method }, den: { op, lib: 'gl-matrix' }, max: 1.0 })),
  {
    label: 'multiplyAffine vs three Matrix4.multiplyMatrices',
    num: { op: 'mat4.multiply', lib: 'raymath', method: 'multiplyAffine' },
    den: { op: 'mat4.multiply', lib: 'three' },
    max: 0.95,
  },
  {
    label: 'invertAffine vs three Matrix4.invert',
    num: { op: 'mat4.invert', lib: 'raymath', method: 'invertAffine' },
    den: { op: 'mat4.invert', lib: 'three' },
    max: 0.7,
  },
  { label: 'OBB–OBB vs three OBB.intersectsOBB', num: { op: 'obb.intersects', lib: 'raymath' }, den: { op: 'obb.intersects', lib: 'three' }, max: 0.4 },
  { label: 'ray–OBB vs three OBB.intersectRay', num: { op: 'obb.intersectRay', lib: 'raymath' }, den: { op: 'obb.intersectRay', lib: 'three' }, max: 0.2 },
  {
    label: 'AABB × affine vs three Box3.applyMatrix4',
    num: { op: 'aabb.transform', lib: 'raymath', method: 'transform' },
    den: { op: 'aabb.transform', lib: 'three' },
    max: 0.3,
  },
  {
    label: 'ray–AABB vs three Ray.intersectsBox',
    num: { op: 'aabb.intersectRay', lib: 'raymath', method: 'intersectRay' },
    den: { op: 'aabb.intersectRay', lib: 'three' },
    max: 0.8,
  },
  // the single-call target above is out of reach on Float32Array storage (see the 'read the inputs
  // only' rows of the benchmark); the tier meant for many boxes is held to the same bound
  {
    label: 'one ray × 64 boxes: batch.intersectRayBoxes vs three Ray.intersectsBox loop',
    num: { op: 'aabb.ray×64 boxes', lib: 'raymath', method: 'batch.intersectRayBoxes' },
    den: { op: 'aabb.ray×64 boxes', lib: 'three' },
    max: 0.8,
  },
  {
    label: '10^4 points: batch vs three applyMatrix4 loop',
    num: { op: 'batch.transformPoints', lib: 'raymath' },
    den: { op: 'batch.transformPoints', lib: 'three' },
    max: 0.7,
  },
  {
    label: '10^4 points: batch vs gl-matrix transformMat4 loop',
    num: { op: 'batch.transformPoints', lib: 'raymath' },
    den: { op: 'batch.transformPoints', lib: 'gl-matrix' },
    max: 0.5,
  },
  {
    label: 'ray–triangle vs three Ray.intersectTriangle',
    num: { op: 'triangle.intersectRay', lib: 'raymath', method: 'intersectRay' },
    den: { op: 'triangle.intersectRay', lib: 'three' },
    max: 0.8,
  },
  {
    label: '10^5 triangles: batch.intersectRayTriangles vs three intersectTriangle loop',
    num: { op: 'mesh nearest hit (10^5 triangles)', lib: 'raymath', method: 'batch.intersectRayTriangles' },
    den: { op: 'mesh nearest hit (10^5 triangles)', lib: 'three' },
    max: 0.5,
  },
  // raymath/simd against the JS batch kernels on the same arena arrays
  ...(
    [
      ['simd.intersectRayBoxes 10^3 boxes, rays changing', 'intersectRayBoxes', 0.2],
      ['simd.intersectRayBoxes 10^5 boxes, rays changing', 'intersectRayBoxes', 0.2],
      ['simd.transformBoxes affine 10^4', 'transformBoxes', 0.5],
      ['simd.transformPoints projective 10^4', 'transformPoints', 0.5],
      ['simd.transformPoints affine 10^4', 'transformPoints', 1 / 1.6],
    ] as const
  ).map(
    ([op, k, max]): Target => ({
      label: `${op}: simd vs batch`,
      num: { op, lib: 'raymath', method: `simd.${k}` },
      den: { op, lib: 'raymath', method: `batch.${k}` },
      max,
    }),
  ),
  // culling
  {
    label: 'frustum × AABB: intersectsAABB vs three Frustum.intersectsBox',
    num: { op: 'frustum.intersectsAABB', lib: 'raymath', method: 'intersectsAABB' },
    den: { op: 'frustum.intersectsAABB', lib: 'three' },
    max: 1.0,
  },
  {
    label: '10^4 boxes: batch.cullBoxes vs three Frustum.intersectsBox loop',
    num: { op: 'batch.cullBoxes', lib: 'raymath' },
    den: { op: 'batch.cullBoxes', lib: 'three' },
    max: 0.5,
  },
  // scenes: raymath/bvh against three-mesh-bvh (CENTER, indirect: true) and the linear kernel
  ...(['10^5', '10^6'] as const).flatMap((n): Target[] => [
    {
      label: `${n} triangles: bvh build (SAH) vs three-mesh-bvh CENTER build`,
      num: { op: `bvh build ${n}`, lib: 'raymath', method: 'bvh.fromTriangles (SAH)' },
      den: { op: `bvh build ${n}`, lib: 'three' },
      max: 1.0,
    },
    {
      label: `${n} triangles, random rays: bvh.intersectRay vs three-mesh-bvh raycastFirst`,
      num: { op: `bvh nearest hit, random rays ${n}`, lib: 'raymath', method: 'bvh.intersectRay (SAH)' },
      den: { op: `bvh nearest hit, random rays ${n}`, lib: 'three' },
      max: 0.5,
    },
  ]),
  {
    label: '10^5 triangles, camera rays: bvh.intersectRay vs three-mesh-bvh raycastFirst',
    num: { op: 'bvh nearest hit, camera rays 10^5', lib: 'raymath', method: 'bvh.intersectRay (SAH)' },
    den: { op: 'bvh nearest hit, camera rays 10^5', lib: 'three' },
    max: 0.5,
  },
  {
    label: '10^5 boxes, about 5 % kept: bvh.cullBoxes vs batch.cullBoxes',
    num: { op: 'bvh cullBoxes 10^5 boxes', lib: 'raymath', method: 'bvh.cullBoxes' },
    den: { op: 'bvh cullBoxes 10^5 boxes', lib: 'raymath', method: 'batch.cullBoxes' },
    max: 0.1,
  },
];

export interface TargetResult {
  label: string;
  max: number;
  ratio: number | null;
  spread: number | null;
  pass: boolean | null;
}

export function evaluateTargets(results: readonly CaseResult[], targets: readonly Target[]): TargetResult[] {
  return targets.map((t) => {
    const r = ratioOf(results, t.num, t.den);
    return { label: t.label, max: t.max, ratio: r?.ratio ?? null, spread: r?.spread ?? null, pass: r ? r.ratio <= t.max : null };
  });
}

/** Per operation: raymath's first case is the reference; each other row's ratio is raymath/that row. */
export interface OpRow {
  op: string;
  lib: string;
  method: string;
  median: number;
  spread: number;
  /** raymath / this row (run-by-run median); 1 for the reference row */
  ratio: number | null;
}

export function opRows(results: readonly CaseResult[]): OpRow[] {
  const ops = [...new Set(results.map((r) => r.op))];
  const rows: OpRow[] = [];
  for (const op of ops) {
    const cases = results.filter((r) => r.op === op);
    const ref = cases.find((r) => r.lib === 'raymath');
    for (const c of cases) {
      // raymath's other tiers of the same op get no ratio: the targets compare them
      const ratio =
        !ref || (c.lib === 'raymath' && c !== ref)
          ? null
          : (ratioOf(results, { op, lib: 'raymath', method: ref.method }, { op, lib: c.lib, method: c.method })?.ratio ?? null);
      rows.push({ op, lib: c.lib, method: c.method, median: c.median, spread: c.spread, ratio });
    }
  }
  return rows;
}

export { fmtNs } from './harness.js';

function pad(s: string, n: number): string {
  return s.length >= n ? s : s + ' '.repeat(n - s.length);
}

const PEERS = new Set(['gl-matrix', 'three', 'wgpu-matrix']);

/** Per operation: raymath's main method against the fastest peer library (gl-matrix, three, wgpu-matrix). */
export interface PeerSummary {
  op: string;
  raymath: { method: string; median: number };
  peer: { lib: string; method: string; median: number } | null;
  /** raymath / fastest peer, median of per-run ratios */
  ratio: number | null;
}

export function fastestPeers(results: readonly CaseResult[]): PeerSummary[] {
  const out: PeerSummary[] = [];
  for (const op of [...new Set(results.map((r) => r.op))]) {
    const ref = results.find((r) => r.op === op && r.lib === 'raymath');
    if (!ref) continue;
    const peers = results.filter((r) => r.op === op && PEERS.has(r.lib)).sort((a, b) => a.median - b.median);
    const p = peers[0];
    out.push({
      op,
      raymath: { method: ref.method, median: ref.median },
      peer: p ? { lib: p.lib, method: p.method, median: p.median } : null,
      ratio: p ? (ratioOf(results, { op, lib: 'raymath', method: ref.method }, { op, lib: p.lib, method: p.method })?.ratio ?? null) : null,
    });
  }
  return out;
}

export function speedTable(results: readonly CaseResult[], targets: readonly TargetResult[]): string {
  const lines: string[] = [];
  const head = [pad('operation', 24), pad('library', 12), pad('method', 36), pad('median', 11), pad('spread', 8), 'raymath / this'];
  lines.push(head.join(' '));
  lines.push('-'.repeat(110));
  let last = '';
  for (const r of opRows(results)) {
    lines.push(
      [
        pad(r.op === last ? '' : r.op, 24),
        pad(r.lib, 12),
        pad(r.method, 36),
        pad(fmtNs(r.median), 11),
        pad(`±${(r.spread * 50).toFixed(0)}%`, 8),
        r.ratio === null ? '' : `${r.ratio.toFixed(2)}×`,
      ].join(' '),
    );
    last = r.op;
  }
  lines.push('');
  lines.push('raymath against the fastest peer (gl-matrix, three, wgpu-matrix) per operation:');
  for (const f of fastestPeers(results)) {
    if (!f.peer) continue;
    lines.push(
      `  ${pad(f.op, 24)} ${pad(f.raymath.method, 26)} ${pad(fmtNs(f.raymath.median), 11)} ` +
        `vs ${pad(`${f.peer.lib} ${f.peer.method}`, 44)} ${pad(fmtNs(f.peer.median), 11)} ${f.ratio === null ? '' : `${f.ratio.toFixed(2)}×`}`,
    );
  }
  lines.push('');
  lines.push('targets (ratio = raymath time / peer time, median of per-run ratios; a missed target does not change the exit code):');
  for (const t of targets) {
    const mark = t.pass === null ? 'not measured ' : t.pass ? 'met          ' : 'target missed';
    lines.push(
      `  [${mark}] ${pad(t.label, 52)} ` +
        `${t.ratio === null ? '' : `${t.ratio.toFixed(2)}× (target ≤ ${t.max}×, run spread ±${((t.spread ?? 0) * 50).toFixed(0)}%)`}`,
    );
  }
  return lines.join('\n');
}
