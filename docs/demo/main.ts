/**
 * The demo page: draws the scene of scene.ts on a 2D canvas through the library's camera, runs the
 * broad phase and the SAT every frame, and casts a ray on click. `?seed=7&t=1.25&paused` freezes
 * one reproducible frame; what the page found is published on `window.raymathDemo` and in the
 * panel, so a test can compare it with the same computation in Node.
 */
import type { Frame, MeshPick, Pair, Pick, Scene } from './scene.js';
import { HEIGHT, WIDTH, createScene, frameAt, parseParams, pick, project } from './scene.js';
import { pickMesh, sceneMesh } from './scene.js';
import type { CullCamera, Culling } from './scene.js';
import { createCullCamera, cullingAt } from './scene.js';
import type { KnotMesh, KnotPick } from './scene.js';
import { knotMesh, pickKnot } from './scene.js';

/** Set at build time: whether docs/bench/overview.svg existed. */
declare const CHART_AVAILABLE: boolean;

/** What the page publishes for tests and curious users. */
interface DemoState {
  seed: number;
  t: number;
  paused: boolean;
  frames: number;
  broadPairs: Pair[];
  satPairs: Pair[];
  allPairs: number;
  pick: Pick | null;
  meshPick: MeshPick | null;
  /** wall time of the last mesh pick (box test and BVH walk), milliseconds */
  meshPickMs?: number;
  /** the culling camera's result: boxes tested, kept, and the mask (frame boxes first, then floor tiles) */
  cull?: { total: number; kept: number; mask: number[] };
  /** the 10⁶-triangle knot: its size, build time, and the picture cast through its BVH (set once built) */
  knot?: { triangles: number; buildMs: number; castRays: number; castMs: number };
  /** the knot triangle under the pointer (`bvh.intersectRay`) */
  knotPick: KnotPick | null;
  /** time per knot pick: the pointer's ray repeated `knotPickRepeats` times, microseconds each */
  knotPickUs?: number;
  knotPickRepeats?: number;
}

declare global {
  interface Window {
    raymathDemo?: DemoState;
  }
}

// corner indices of each face (obb.corners: bit i of the index set = + side of axis i), with the
// axis and side of its outward normal
const FACES: ReadonlyArray<readonly [number, number, number, number, number, number]> = [
  [0, 2, 6, 4, 0, -1],
  [1, 5, 7, 3, 0, 1],
  [0, 4, 5, 1, 1, -1],
  [2, 3, 7, 6, 1, 1],
  [0, 1, 3, 2, 2, -1],
  [4, 6, 7, 5, 2, 1],
];
const EDGES: ReadonlyArray<readonly [number, number]> = [
  [0, 1],
  [2, 3],
  [4, 5],
  [6, 7],
  [0, 2],
  [1, 3],
  [4, 6],
  [5, 7],
  [0, 4],
  [1, 5],
  [2, 6],
  [3, 7],
];
const LIGHT = [0.36, 0.8, 0.48];

const BASE = [92, 124, 168];
const HOT = [230, 110, 60];
const ANIMATED = [120, 170, 110];

function aabbCorners(min: ArrayLike<number>, max: ArrayLike<number>): Float64Array {
  const out = new Float64Array(24);
  for (let k = 0; k < 8; k++) {
    out[3 * k] = k & 1 ? max[0] : min[0];
    out[3 * k + 1] = k & 2 ? max[1] : min[1];
    out[3 * k + 2] = k & 4 ? max[2] : min[2];
  }
  return out;
}

function strokeBox(ctx: CanvasRenderingContext2D, scene: Scene, c: ArrayLike<number>): void {
  ctx.beginPath();
  for (const [a, b] of EDGES) {
    const p = project(scene, [c[3 * a], c[3 * a + 1], c[3 * a + 2]]);
    const q = project(scene, [c[3 * b], c[3 * b + 1], c[3 * b + 2]]);
    if (p === null || q === null) continue;
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(q[0], q[1]);
  }
  ctx.stroke();
}

function drawFloor(ctx: CanvasRenderingContext2D, scene: Scene): void {
  ctx.strokeStyle = 'rgba(255,255,255,0.08)';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let i = -6; i <= 6; i++) {
    const a = project(scene, [i, -1.4, -6]),
      b = project(scene, [i, -1.4, 6]);
    const c = project(scene, [-6, -1.4, i]),
      d = project(scene, [6, -1.4, i]);
    if (a && b) {
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
    }
    if (c && d) {
      ctx.moveTo(c[0], c[1]);
      ctx.lineTo(d[0], d[1]);
    }
  }
  ctx.stroke();
}

function draw(ctx: CanvasRenderingContext2D, scene: Scene, frame: Frame, hit: Pick | null, meshHit: MeshPick | null = null): void {
  ctx.fillStyle = '#14181f';
  ctx.fillRect(0, 0, WIDTH, HEIGHT);
  drawFloor(ctx, scene);
  // the knot stands behind everything else: its ray-cast picture goes under the boxes
  if (knotPicture !== null) {
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(knotPicture, 0, 0, WIDTH, HEIGHT);
  }

  const inSat = new Set<number>();
  for (const [i, j] of frame.satPairs) {
    inSat.add(i);
    inSat.add(j);
  }
  const inBroad = new Set<number>();
  for (const [i, j] of frame.broadPairs) {
    inBroad.add(i);
    inBroad.add(j);
  }
  const animatedIndex = frame.boxes.length - 1;

  // motion bounds of the animated box, under everything
  ctx.setLineDash([6, 5]);
  ctx.strokeStyle = 'rgba(150,210,140,0.7)';
  ctx.lineWidth = 1.5;
  strokeBox(ctx, scene, aabbCorners(scene.motionBounds.min, scene.motionBounds.max));
  ctx.setLineDash([]);

  // faces of every box, far to near (painter's algorithm), back faces culled
  const eye = [scene.camera.cameraToWorld[12], scene.camera.cameraToWorld[13], scene.camera.cameraToWorld[14]];
  const faces: { depth: number; box: number; pts: [number, number][]; shade: number; colour?: string }[] = [];
  frame.boxes.forEach((box, b) => {
    const c = frame.corners[b];
    const r = box.rotation;
    for (const [i0, i1, i2, i3, axis, side] of FACES) {
      const nx = side * r[3 * axis],
        ny = side * r[3 * axis + 1],
        nz = side * r[3 * axis + 2];
      let fx = 0,
        fy = 0,
        fz = 0;
      for (const k of [i0, i1, i2, i3]) {
        fx += c[3 * k] / 4;
        fy += c[3 * k + 1] / 4;
        fz += c[3 * k + 2] / 4;
      }
      if (nx * (eye[0] - fx) + ny * (eye[1] - fy) + nz * (eye[2] - fz) <= 0) continue;
      const pts: [number, number][] = [];
      for (const k of [i0, i1, i2, i3]) {
        const p = project(scene, [c[3 * k], c[3 * k + 1], c[3 * k + 2]]);
        if (p !== null) pts.push(p);
      }
      if (pts.length < 4) continue;
      const lambert = nx * LIGHT[0] + ny * LIGHT[1] + nz * LIGHT[2];
      faces.push({ depth: Math.hypot(eye[0] - fx, eye[1] - fy, eye[2] - fz), box: b, pts, shade: 0.45 + 0.55 * (lambert > 0 ? lambert : 0) });
    }
  });
  meshFaces(scene, eye, faces);
  faces.sort((a, b) => b.depth - a.depth);
  for (const f of faces) {
    if (f.colour !== undefined) {
      fillPolygon(ctx, f.pts, f.colour);
      continue;
    }
    const base = culledBoxes.has(f.box) ? CULLED : f.box === animatedIndex ? ANIMATED : inSat.has(f.box) ? HOT : BASE;
    ctx.fillStyle = `rgba(${Math.round(base[0] * f.shade)},${Math.round(base[1] * f.shade)},${Math.round(base[2] * f.shade)},0.92)`;
    ctx.strokeStyle = 'rgba(0,0,0,0.35)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(f.pts[0][0], f.pts[0][1]);
    for (let k = 1; k < 4; k++) ctx.lineTo(f.pts[k][0], f.pts[k][1]);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }

  // broad-phase boxes of the pairs the AABB test kept
  ctx.strokeStyle = 'rgba(240,220,120,0.45)';
  ctx.lineWidth = 1;
  for (const b of inBroad) strokeBox(ctx, scene, aabbCorners(frame.bounds[b].min, frame.bounds[b].max));

  // a line between the centres of each overlapping pair
  ctx.strokeStyle = '#ffb347';
  ctx.lineWidth = 2.5;
  for (const [i, j] of frame.satPairs) {
    const p = project(scene, frame.boxes[i].center),
      q = project(scene, frame.boxes[j].center);
    if (p === null || q === null) continue;
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(q[0], q[1]);
    ctx.stroke();
  }

  drawMeshPick(ctx, scene, meshHit);

  let marker: [number, number] | null = null;
  if (hit !== null && hit.box >= 0 && hit.point !== null) {
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2.5;
    strokeBox(ctx, scene, frame.corners[hit.box]);
    const p = project(scene, hit.point);
    if (p !== null) {
      ctx.fillStyle = '#ff3b6b';
      ctx.beginPath();
      ctx.arc(p[0], p[1], 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.strokeStyle = '#ffffff';
      ctx.lineWidth = 1.5;
      ctx.stroke();
      marker = p;
    }
  }
  drawLabels(ctx, scene, frame, marker);
}

/**
 * Box names on dark tags, drawn last: each tag sits at its box's centre, or the nearest spot
 * around it that is clear of the tags already drawn and of the pick marker.
 */
function drawLabels(ctx: CanvasRenderingContext2D, scene: Scene, frame: Frame, marker: [number, number] | null): void {
  ctx.font = 'bold 14px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  const taken: { x: number; y: number; w: number; h: number }[] = [];
  if (marker !== null) taken.push({ x: marker[0] - 9, y: marker[1] - 9, w: 18, h: 18 });
  const clear = (r: { x: number; y: number; w: number; h: number }): boolean =>
    r.x >= 0 &&
    r.y >= 0 &&
    r.x + r.w <= WIDTH &&
    r.y + r.h <= HEIGHT &&
    taken.every((o) => r.x >= o.x + o.w + 2 || o.x >= r.x + r.w + 2 || r.y >= o.y + o.h + 2 || o.y >= r.y + r.h + 2);
  frame.boxes.forEach((box, b) => {
    const p = project(scene, box.center);
    if (p === null) return;
    const name = frame.names[b];
    const w = ctx.measureText(name).width + 10,
      h = 20;
    let spot = { x: p[0] - w / 2, y: p[1] - h / 2, w, h };
    search: for (const d of [0, 14, 24, 36, 50]) {
      for (const [dx, dy] of d === 0
        ? [[0, 0]]
        : [
            [0, -1],
            [0, 1],
            [1, 0],
            [-1, 0],
            [1, -1],
            [-1, -1],
            [1, 1],
            [-1, 1],
          ]) {
        const r = { x: p[0] - w / 2 + dx * (d + w / 2), y: p[1] - h / 2 + dy * d, w, h };
        if (clear(r)) {
          spot = r;
          break search;
        }
      }
    }
    taken.push(spot);
    ctx.fillStyle = 'rgba(8,10,14,0.78)';
    ctx.fillRect(spot.x, spot.y, spot.w, spot.h);
    ctx.strokeStyle = 'rgba(255,255,255,0.35)';
    ctx.lineWidth = 1;
    ctx.strokeRect(spot.x + 0.5, spot.y + 0.5, spot.w - 1, spot.h - 1);
    ctx.fillStyle = '#f2f2f2';
    ctx.fillText(name, spot.x + 5, spot.y + h / 2 + 1);
  });
  ctx.textBaseline = 'alphabetic';
}

// --- Triangle mesh: the icosphere shaded by its smooth normals, and its pick ------------------

function fillPolygon(ctx: CanvasRenderingContext2D, pts: readonly [number, number][], colour: string): void {
  ctx.fillStyle = colour;
  ctx.strokeStyle = colour;
  ctx.lineWidth = 0.6;
  ctx.beginPath();
  ctx.moveTo(pts[0][0], pts[0][1]);
  for (let k = 1; k < pts.length; k++) ctx.lineTo(pts[k][0], pts[k][1]);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
}

/** The mesh's front-facing triangles as painter's-list faces, coloured by the mean of their vertex normals (n/2 + 1/2 as RGB). */
function meshFaces(
  scene: Scene,
  eye: readonly number[],
  faces: { depth: number; box: number; pts: [number, number][]; shade: number; colour?: string }[],
): void {
  const m = sceneMesh(scene),
    P = m.positions,
    I = m.indices,
    N = m.normals;
  for (let t = 0; t < I.length / 3; t++) {
    const i0 = 3 * I[3 * t],
      i1 = 3 * I[3 * t + 1],
      i2 = 3 * I[3 * t + 2];
    const cx = (P[i0] + P[i1] + P[i2]) / 3,
      cy = (P[i0 + 1] + P[i1 + 1] + P[i2 + 1]) / 3,
      cz = (P[i0 + 2] + P[i1 + 2] + P[i2 + 2]) / 3;
    let nx = N[i0] + N[i1] + N[i2],
      ny = N[i0 + 1] + N[i1 + 1] + N[i2 + 1],
      nz = N[i0 + 2] + N[i1 + 2] + N[i2 + 2];
    const l = Math.hypot(nx, ny, nz);
    nx /= l;
    ny /= l;
    nz /= l;
    if (nx * (eye[0] - cx) + ny * (eye[1] - cy) + nz * (eye[2] - cz) <= 0) continue;
    const pts: [number, number][] = [];
    for (const i of [i0, i1, i2]) {
      const p = project(scene, [P[i], P[i + 1], P[i + 2]]);
      if (p !== null) pts.push(p);
    }
    if (pts.length < 3) continue;
    const colour = `rgb(${Math.round(255 * (0.5 + 0.5 * nx))},${Math.round(255 * (0.5 + 0.5 * ny))},${Math.round(255 * (0.5 + 0.5 * nz))})`;
    faces.push({ depth: Math.hypot(eye[0] - cx, eye[1] - cy, eye[2] - cz), box: -1, pts, shade: 1, colour });
  }
}

/** Outlines the picked triangle and marks the hit point. */
function drawMeshPick(ctx: CanvasRenderingContext2D, scene: Scene, hit: MeshPick | null): void {
  if (hit === null || hit.triangle < 0 || hit.point === null) return;
  const m = sceneMesh(scene),
    P = m.positions,
    I = m.indices;
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (let k = 0; k <= 3; k++) {
    const i = 3 * I[3 * hit.triangle + (k % 3)];
    const p = project(scene, [P[i], P[i + 1], P[i + 2]]);
    if (p === null) return;
    if (k === 0) ctx.moveTo(p[0], p[1]);
    else ctx.lineTo(p[0], p[1]);
  }
  ctx.stroke();
  const q = project(scene, hit.point);
  if (q !== null) {
    ctx.fillStyle = '#ffe14d';
    ctx.beginPath();
    ctx.arc(q[0], q[1], 4, 0, 2 * Math.PI);
    ctx.fill();
  }
}

function meshPickText(p: MeshPick | null, ms?: number): string {
  if (p === null) return 'click the sphere to pick a triangle';
  const took = ms === undefined ? '' : ` (picked in ${(1000 * ms).toFixed(1)} µs)`;
  return meshPickLine(p) + took;
}

function meshPickLine(p: MeshPick): string {
  if (p.boxDistance === Infinity) return `pixel (${p.px}, ${p.py}): the ray misses the mesh's box (no triangle tested)`;
  if (p.triangle < 0) return `pixel (${p.px}, ${p.py}): in the mesh's box at ${p.boxDistance.toFixed(4)}, no triangle hit`;
  const b = p.barycentric as readonly number[];
  return `pixel (${p.px}, ${p.py}): triangle ${p.triangle} at t = ${p.t.toFixed(4)}, barycentrics (${b.map((v) => v.toFixed(4)).join(', ')})`;
}

// ---- The knot: 10⁶ triangles, drawn once by BVH rays at half resolution, picked under the pointer ----

/** Rays per side of the knot's picture: one per 2 × 2 canvas pixels. */
const CAST_STEP = 2;
/** The knot's picture (null until cast). */
let knotPicture: HTMLCanvasElement | null = null;

/**
 * Casts one ray per CAST_STEP² pixels at the knot through its BVH (rows in slices, so the page stays
 * responsive), shading each hit by its triangle's normal turned to the eye; calls `done` with the time.
 */
function castKnot(scene: Scene, knot: KnotMesh, done: (rays: number, ms: number) => void): void {
  const w = WIDTH / CAST_STEP,
    h = HEIGHT / CAST_STEP;
  const picture = document.createElement('canvas');
  picture.width = w;
  picture.height = h;
  const pctx = picture.getContext('2d');
  if (pctx === null) throw new Error('demo: no 2D canvas for the knot');
  const image = pctx.createImageData(w, h);
  const P = knot.positions,
    I = knot.indices;
  let row = 0,
    ms = 0;
  const slice = (): void => {
    const t0 = performance.now();
    for (const end = Math.min(h, row + 24); row < end; row++)
      for (let x = 0; x < w; x++) {
        const hit = pickKnot(scene, knot, CAST_STEP * x, CAST_STEP * row);
        if (hit.triangle < 0) continue;
        const a = 3 * I[3 * hit.triangle],
          b = 3 * I[3 * hit.triangle + 1],
          c = 3 * I[3 * hit.triangle + 2];
        const ux = P[b] - P[a],
          uy = P[b + 1] - P[a + 1],
          uz = P[b + 2] - P[a + 2];
        const vx = P[c] - P[a],
          vy = P[c + 1] - P[a + 1],
          vz = P[c + 2] - P[a + 2];
        const nx = uy * vz - uz * vy,
          ny = uz * vx - ux * vz,
          nz = ux * vy - uy * vx;
        const l = Math.hypot(nx, ny, nz);
        const lambert = (nx * LIGHT[0] + ny * LIGHT[1] + nz * LIGHT[2]) / l;
        const shade = 0.3 + 0.7 * (lambert > 0 ? lambert : 0);
        const k = 4 * (row * w + x);
        image.data[k] = Math.round(214 * shade);
        image.data[k + 1] = Math.round(168 * shade);
        image.data[k + 2] = Math.round(92 * shade);
        image.data[k + 3] = 255;
      }
    ms += performance.now() - t0;
    if (row < h) {
      setTimeout(slice, 0);
      return;
    }
    pctx.putImageData(image, 0, 0);
    knotPicture = picture;
    done(w * h, ms);
  };
  slice();
}

/** Outlines the picked knot triangle (about a pixel across) and rings the spot. */
function drawKnotPick(ctx: CanvasRenderingContext2D, scene: Scene, knot: KnotMesh | null, hit: KnotPick | null): void {
  if (knot === null || hit === null || hit.triangle < 0) return;
  const P = knot.positions,
    I = knot.indices;
  const pts: [number, number][] = [];
  for (let k = 0; k < 3; k++) {
    const i = 3 * I[3 * hit.triangle + k];
    const p = project(scene, [P[i], P[i + 1], P[i + 2]]);
    if (p === null) return;
    pts.push(p);
  }
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(pts[0][0], pts[0][1]);
  ctx.lineTo(pts[1][0], pts[1][1]);
  ctx.lineTo(pts[2][0], pts[2][1]);
  ctx.closePath();
  ctx.stroke();
  const cx = (pts[0][0] + pts[1][0] + pts[2][0]) / 3,
    cy = (pts[0][1] + pts[1][1] + pts[2][1]) / 3;
  ctx.strokeStyle = '#4de1ff';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(cx, cy, 7, 0, 2 * Math.PI);
  ctx.stroke();
}

function knotText(state: DemoState): string {
  const k = state.knot;
  if (k === undefined) return 'building the BVH over the knot…';
  const rays = `drawn by ${k.castRays} rays through the BVH in ${k.castMs.toFixed(0)} ms (${((1000 * k.castMs) / k.castRays).toFixed(2)} µs a ray)`;
  return `${k.triangles} triangles, bvh.fromTriangles in ${k.buildMs.toFixed(0)} ms; ${rays}`;
}

function knotPickText(state: DemoState): string {
  const p = state.knotPick;
  if (p === null) return 'move the pointer over the knot';
  const took = state.knotPickUs === undefined ? '' : `; ${state.knotPickUs.toFixed(2)} µs per pick (mean of ${state.knotPickRepeats} picks of this ray)`;
  const what = p.triangle < 0 ? 'no triangle hit' : `triangle ${p.triangle} at t = ${p.t.toFixed(4)}`;
  return `pixel (${p.px}, ${p.py}): ${what}${took}`;
}

// ---- Culling: the second camera's frustum and what it keeps ----

const CULLED = [96, 100, 108];
/** Frame boxes the culling camera culled (drawn grey by draw()). */
let culledBoxes = new Set<number>();

/** The culling camera's frustum (12 edges) and the floor tiles, kept ones lit, culled ones grey. */
function drawCulling(ctx: CanvasRenderingContext2D, scene: Scene, camera: CullCamera, culling: Culling, frameBoxes: number): void {
  for (let i = frameBoxes; i < culling.total; i++) {
    const b = culling.boxes.subarray(6 * i, 6 * i + 6);
    ctx.strokeStyle = culling.mask[i] ? 'rgba(110,220,235,0.9)' : 'rgba(110,115,125,0.6)';
    ctx.lineWidth = 1;
    strokeBox(ctx, scene, aabbCorners(b.subarray(0, 3), b.subarray(3, 6)));
  }
  const c = camera.corners;
  ctx.strokeStyle = 'rgba(240,120,220,0.9)';
  ctx.lineWidth = 1.5;
  for (let a = 0; a < 8; a++)
    for (const bit of [1, 2, 4]) {
      if (a & bit) continue;
      const p = project(scene, c.subarray(3 * a, 3 * a + 3)),
        q = project(scene, c.subarray(3 * (a | bit), 3 * (a | bit) + 3));
      if (p === null || q === null) continue;
      ctx.beginPath();
      ctx.moveTo(p[0], p[1]);
      ctx.lineTo(q[0], q[1]);
      ctx.stroke();
    }
}

function pairText(frame: Frame, pairs: readonly Pair[]): string {
  return pairs.length === 0 ? 'none' : pairs.map(([i, j]) => `${frame.names[i]}–${frame.names[j]}`).join(', ');
}

function showStats(frame: Frame, state: DemoState): void {
  const set = (id: string, text: string): void => {
    const el = document.getElementById(id);
    if (el !== null) el.textContent = text;
  };
  set('time', `seed ${state.seed}, t = ${frame.t.toFixed(2)} s${state.paused ? ' (paused)' : ''}`);
  set('all-pairs', String(frame.allPairs));
  set('broad-count', String(frame.broadPairs.length));
  set('sat-count', String(frame.satPairs.length));
  set('broad-pairs', pairText(frame, frame.broadPairs));
  set('sat-pairs', pairText(frame, frame.satPairs));
  if (state.cull !== undefined) {
    set('cull-total', String(state.cull.total));
    set('cull-kept', String(state.cull.kept));
  }
  const p = state.pick;
  if (p === null) set('pick', 'click the canvas to cast a ray');
  else if (p.box < 0) set('pick', `pixel (${p.px}, ${p.py}): the ray hits nothing`);
  else {
    const q = p.point as readonly number[];
    const hit = `hit (${q.map((v) => v.toFixed(3)).join(', ')}), pixel footprint ${(p.footprint as number).toFixed(4)}`;
    set('pick', `pixel (${p.px}, ${p.py}): box ${p.name} at distance ${p.distance.toFixed(4)}, ${hit}`);
  }
  set('mesh-pick', meshPickText(state.meshPick, state.meshPickMs));
  set('knot-build', knotText(state));
  set('knot-pick', knotPickText(state));
}

function setUpChart(): void {
  const slot = document.getElementById('chart');
  if (slot === null) return;
  if (!CHART_AVAILABLE) {
    slot.textContent = 'The speed-vs-accuracy chart (docs/bench/overview.svg) has not been generated yet: run `npm run bench`.';
    return;
  }
  const img = document.createElement('img');
  img.alt = 'raymath against the fastest peer, per family: time ratio against error ratio';
  img.src = '../bench/overview.svg';
  img.onerror = () => {
    slot.textContent = 'The speed-vs-accuracy chart could not be loaded.';
  };
  const link = document.createElement('a');
  link.href = '../bench/overview.svg';
  link.appendChild(img);
  slot.appendChild(link);
}

function start(): void {
  const canvas = document.getElementById('scene') as HTMLCanvasElement | null;
  const ctx = canvas?.getContext('2d') ?? null;
  if (canvas === null || ctx === null) throw new Error('demo: no 2D canvas');
  canvas.width = WIDTH;
  canvas.height = HEIGHT;
  const params = parseParams(location.search);
  const scene = createScene(params.seed);
  const state: DemoState = {
    seed: params.seed,
    t: params.t,
    paused: params.paused,
    frames: 0,
    broadPairs: [],
    satPairs: [],
    allPairs: 0,
    pick: null,
    meshPick: null,
    knotPick: null,
  };
  window.raymathDemo = state;
  let frame = frameAt(scene, params.t);
  const cullCamera = createCullCamera();
  const pickMeshTimed = (px: number, py: number): void => {
    const t0 = performance.now();
    state.meshPick = pickMesh(scene, px, py);
    state.meshPickMs = performance.now() - t0;
  };
  let knot: KnotMesh | null = null;
  // the clock is coarse (down to 0.1 ms): the pointer's ray is repeated for at least 2 ms and the time divided
  const pickKnotTimed = (px: number, py: number): void => {
    if (knot === null) return;
    let n = 0;
    const t0 = performance.now();
    let t1 = t0;
    do {
      state.knotPick = pickKnot(scene, knot, px, py);
      n++;
      if ((n & 15) === 0) t1 = performance.now();
    } while (t1 - t0 < 2);
    state.knotPickUs = (1000 * (t1 - t0)) / n;
    state.knotPickRepeats = n;
  };

  const render = (): void => {
    frame = frameAt(scene, state.t);
    state.broadPairs = frame.broadPairs.map((p) => [p[0], p[1]]);
    state.satPairs = frame.satPairs.map((p) => [p[0], p[1]]);
    state.allPairs = frame.allPairs;
    // a pick belongs to the frame it was cast in; in motion it follows the pixel
    if (state.pick !== null && !state.paused) state.pick = pick(scene, frame, state.pick.px, state.pick.py);
    const culling = cullingAt(cullCamera, frame);
    state.cull = { total: culling.total, kept: culling.kept, mask: Array.from(culling.mask) };
    culledBoxes = new Set(frame.boxes.map((_, i) => i).filter((i) => culling.mask[i] === 0));
    draw(ctx, scene, frame, state.pick, state.meshPick);
    drawKnotPick(ctx, scene, knot, state.knotPick);
    drawCulling(ctx, scene, cullCamera, culling, frame.boxes.length);
    showStats(frame, state);
    state.frames++;
  };

  canvas.addEventListener('click', (e) => {
    // the drawing starts inside the border (clientLeft/clientTop) and spans clientWidth × clientHeight
    const rect = canvas.getBoundingClientRect();
    const px = Math.floor(((e.clientX - rect.left - canvas.clientLeft) * WIDTH) / canvas.clientWidth);
    const py = Math.floor(((e.clientY - rect.top - canvas.clientTop) * HEIGHT) / canvas.clientHeight);
    state.pick = pick(scene, frame, px, py);
    pickMeshTimed(px, py);
    pickKnotTimed(px, py);
    render();
  });
  // the mesh is picked as the pointer moves too (through its BVH), with the time each pick takes
  canvas.addEventListener('pointermove', (e) => {
    const rect = canvas.getBoundingClientRect();
    const px = Math.floor(((e.clientX - rect.left - canvas.clientLeft) * WIDTH) / canvas.clientWidth);
    const py = Math.floor(((e.clientY - rect.top - canvas.clientTop) * HEIGHT) / canvas.clientHeight);
    pickMeshTimed(px, py);
    pickKnotTimed(px, py);
    render();
  });

  const toggle = document.getElementById('pause') as HTMLButtonElement | null;
  let last = 0;
  const tick = (now: number): void => {
    if (state.paused) return;
    if (last !== 0) state.t += Math.min(0.1, (now - last) / 1000);
    last = now;
    render();
    requestAnimationFrame(tick);
  };
  if (toggle !== null) {
    toggle.textContent = state.paused ? 'Play' : 'Pause';
    toggle.addEventListener('click', () => {
      state.paused = !state.paused;
      toggle.textContent = state.paused ? 'Play' : 'Pause';
      last = 0;
      if (!state.paused) requestAnimationFrame(tick);
      else render();
    });
  }

  setUpChart();
  render();
  if (!state.paused) requestAnimationFrame(tick);
  // the knot after the first frame is on screen: its mesh and BVH, then its picture in slices
  setTimeout(() => {
    const built = knotMesh();
    castKnot(scene, built, (rays, ms) => {
      knot = built;
      state.knot = { triangles: built.indices.length / 3, buildMs: built.buildMs, castRays: rays, castMs: ms };
      render();
      document.body.dataset.ready = 'true';
    });
  }, 0);
}

start();
