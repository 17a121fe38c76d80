/**
 * The demo's scene, with no DOM in it: the browser page draws it and Node (the browser test)
 * computes the same frames from the same code, so both can be compared number for number.
 *
 * A handful of oriented boxes spin by slerping between seeded key orientations while they drift
 * in and out of each other on a ring; an AABB broad phase keeps the pairs whose world boxes touch
 * and the 15-axis SAT decides which of those overlap. One more box moves between two key
 * transforms (an `AnimatedTransform`) inside its motion bounds. A pinhole camera (`lookAt`,
 * `perspective`) looks at it all; `pick` casts the ray through a pixel (`ray.fromNDC` from the
 * inverse view-projection; the ray differential gives the pixel's footprint). A second
 * camera's frustum culls the boxes and a grid of floor tiles (`batch.cullBoxes`, `cullingAt`).
 */
import type { AABB as AABBType } from '../../src/geometry/aabb.js';
import { AABB, fromPoints as aabbFromPoints, intersects as aabbIntersects } from '../../src/geometry/aabb.js';
import { AnimatedTransform } from '../../src/motion/animate.js';
import { fromQuat as mat3FromQuat } from '../../src/core/mat3.js';
import { fromRotationTranslationScale, invert, lookAt, multiply, perspective } from '../../src/core/mat4.js';
import { OBB, corners as obbCorners, fromAABB as obbFromAABB, intersectRay as obbIntersectRay, intersects as obbIntersects } from '../../src/geometry/obb.js';
import { fromAxisAngle, slerp } from '../../src/core/quat.js';
import type { PinholeCamera } from '../../src/geometry/ray.js';
import { at, createRayDifferential, fromNDC, generateRayDifferential } from '../../src/geometry/ray.js';
import { transformPoint } from '../../src/core/vec3.js';
import { intersectRay as aabbIntersectRay } from '../../src/geometry/aabb.js';
import { vertexNormals } from '../../src/geometry/meshnormals.js';
import { fromTriangles as bvhFromTriangles, intersectRay as bvhIntersectRay, type MeshBVH } from '../../src/accel/bvh.js';
import { Frustum } from '../../src/geometry/frustum.js';
import { cullBoxes } from '../../src/kernels/batch.js';

/** The seed the page uses when the URL gives none. */
export const DEFAULT_SEED = 7;
/** Canvas size in pixels (the page's canvas has exactly this many). */
export const WIDTH = 720;
export const HEIGHT = 480;
/** Number of spinning boxes (the animated box comes on top of these). */
export const SPINNING_BOXES = 6;
/** Seconds spent slerping from one key orientation to the next. */
export const KEY_SECONDS = 1.5;
/** Seconds for the animated box to go from its start key to its end key (and as long back). */
export const SWEEP_SECONDS = 2;

/** Vertical field of view of the camera, radians. */
export const FOV_Y = (45 * Math.PI) / 180;
export const EYE: readonly number[] = [0, 3.7, 8.2];
export const TARGET: readonly number[] = [0, 0.6, 0];
export const UP: readonly number[] = [0, 1, 0];

/** A seeded stream of uniform numbers in [0, 1): mulberry32 (T. Ettinger, public domain). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A uniformly distributed unit quaternion [x, y, z, w] (Shoemake, "Uniform random rotations", Graphics Gems III, 1992). */
function randomQuat(rand: () => number): Float32Array {
  const u1 = rand(),
    u2 = 2 * Math.PI * rand(),
    u3 = 2 * Math.PI * rand();
  const a = Math.sqrt(1 - u1),
    b = Math.sqrt(u1);
  return new Float32Array([a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3)]);
}

/** One spinning box: where it sits on the ring, its size and the orientations it slerps between. */
export interface SpinningBox {
  readonly name: string;
  readonly ringAngle: number;
  readonly ringRadius: number;
  readonly height: number;
  readonly phase: number;
  readonly halfExtents: Float32Array;
  readonly keys: readonly Float32Array[];
}

/** Everything fixed by the seed. */
export interface Scene {
  readonly seed: number;
  readonly spinning: readonly SpinningBox[];
  /** The moving box, in its own frame (an axis-aligned box around the origin). */
  readonly animatedLocal: AABBType;
  readonly animated: AnimatedTransform;
  /** Bounds of the moving box over its whole motion (`AnimatedTransform.motionBounds`). */
  readonly motionBounds: AABBType;
  readonly view: Float32Array;
  readonly projection: Float32Array;
  /** The inverse of `viewProjection`, kept in double (the picking ray's input). */
  readonly inverseViewProjection: Float64Array;
  readonly viewProjection: Float32Array;
  readonly camera: PinholeCamera;
}

/** The scene for `seed`: box sizes, ring positions, key orientations, the animated box, the camera. */
export function createScene(seed: number = DEFAULT_SEED): Scene {
  const rand = mulberry32(seed);
  const spinning: SpinningBox[] = [];
  for (let i = 0; i < SPINNING_BOXES; i++) {
    const keys: Float32Array[] = [];
    for (let k = 0; k < 3; k++) keys.push(randomQuat(rand));
    spinning.push({
      name: String.fromCharCode(65 + i),
      ringAngle: (2 * Math.PI * (i + 0.3 * (rand() - 0.5))) / SPINNING_BOXES,
      ringRadius: 1.55 + 0.5 * rand(),
      height: -0.2 + 0.9 * rand(),
      phase: 2 * Math.PI * rand(),
      halfExtents: new Float32Array([0.45 + 0.6 * rand(), 0.3 + 0.45 * rand(), 0.3 + 0.5 * rand()]),
      keys,
    });
  }

  const animatedLocal = new AABB([-0.75, -0.4, -0.4], [0.75, 0.4, 0.4]);
  const startKey = fromRotationTranslationScale(new Float32Array(16), fromAxisAngle(new Float32Array(4), [0, 0, 1], 0.3), [-3.4, 2.9, -2.2], [1, 1, 1]);
  const axis = [0.3, 1, 0.2];
  const endKey = fromRotationTranslationScale(new Float32Array(16), fromAxisAngle(new Float32Array(4), axis, 0.3 + 2.2), [3.4, 2.5, -1.6], [1.15, 1.15, 1.15]);
  const animated = new AnimatedTransform(startKey, 0, endKey, 1);
  const motionBounds = animated.motionBounds(new AABB(), animatedLocal);

  const view = lookAt(new Float32Array(16), EYE, TARGET, UP);
  const projection = perspective(new Float32Array(16), FOV_Y, WIDTH / HEIGHT, 0.1, 100);
  const viewProjection = multiply(new Float32Array(16), projection, view);
  const cameraToWorld = invert(new Float32Array(16), view);
  if (cameraToWorld === null) throw new Error('scene: the view matrix is singular');
  const inverseViewProjection = invert(new Float64Array(16), viewProjection);
  if (inverseViewProjection === null) throw new Error('scene: the view-projection matrix is singular');
  return {
    seed,
    spinning,
    animatedLocal,
    animated,
    motionBounds,
    view,
    projection,
    viewProjection,
    inverseViewProjection,
    camera: { cameraToWorld, fovY: FOV_Y, width: WIDTH, height: HEIGHT },
  };
}

/** A pair of box indices, the smaller first. */
export type Pair = [number, number];

/** The scene at one time. */
export interface Frame {
  readonly t: number;
  /** The spinning boxes, then the animated box (last). */
  readonly boxes: readonly OBB[];
  readonly names: readonly string[];
  /** The eight corners of each box, packed (`obb.corners` order). */
  readonly corners: readonly Float32Array[];
  /** World AABB of each box (the broad phase's input). */
  readonly bounds: readonly AABBType[];
  /** Pairs whose AABBs overlap (broad phase). */
  readonly broadPairs: readonly Pair[];
  /** Pairs among `broadPairs` that the separating-axis test says overlap. */
  readonly satPairs: readonly Pair[];
  /** Number of pairs before any test, n(n−1)/2. */
  readonly allPairs: number;
  /** Time on the animated box's own clock, in [0, 1]. */
  readonly sweepTime: number;
}

/** Where the animated box is at scene time `t`: 0 → 1 over SWEEP_SECONDS, then back. */
export function sweepTimeAt(t: number): number {
  const s = (t / SWEEP_SECONDS) % 2;
  const u = s < 0 ? s + 2 : s;
  return u <= 1 ? u : 2 - u;
}

const KEY_Q = /*@__PURE__*/ new Float32Array(4);
const MOVED = /*@__PURE__*/ new Float32Array(16);

/** The scene at time `t` seconds: every box placed, the broad phase and the SAT run. */
export function frameAt(scene: Scene, t: number): Frame {
  const boxes: OBB[] = [];
  const names: string[] = [];
  for (const s of scene.spinning) {
    const nKeys = s.keys.length;
    const cycle = t / KEY_SECONDS;
    const k = Math.floor(cycle);
    const u = cycle - k;
    const i0 = ((k % nKeys) + nKeys) % nKeys;
    slerp(KEY_Q, s.keys[i0], s.keys[(i0 + 1) % nKeys], u * u * (3 - 2 * u));
    const r = s.ringRadius * (1 + 0.3 * Math.sin(0.8 * t + s.phase));
    const box = new OBB([r * Math.cos(s.ringAngle), s.height, r * Math.sin(s.ringAngle)], s.halfExtents);
    mat3FromQuat(box.rotation, KEY_Q);
    boxes.push(box);
    names.push(s.name);
  }
  const sweepTime = sweepTimeAt(t);
  scene.animated.interpolate(MOVED, sweepTime);
  boxes.push(obbFromAABB(new OBB(), scene.animatedLocal, MOVED));
  names.push('M');

  const corners = boxes.map((b) => obbCorners(new Float32Array(24), b));
  const bounds = corners.map((c) => aabbFromPoints(new AABB(), c));
  const broadPairs: Pair[] = [];
  const satPairs: Pair[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      if (!aabbIntersects(bounds[i], bounds[j])) continue;
      broadPairs.push([i, j]);
      if (obbIntersects(boxes[i], boxes[j])) satPairs.push([i, j]);
    }
  }
  return { t, boxes, names, corners, bounds, broadPairs, satPairs, allPairs: (boxes.length * (boxes.length - 1)) / 2, sweepTime };
}

/** What a click finds: the nearest box the pixel's ray hits. */
export interface Pick {
  readonly px: number;
  readonly py: number;
  /** Index into `frame.boxes`, or −1 for a miss. */
  readonly box: number;
  readonly name: string | null;
  /** Distance from the eye along the (unit) ray, Infinity on a miss. */
  readonly distance: number;
  readonly point: readonly number[] | null;
  /**
   * Width of the pixel's footprint at the hit: the distance between the hit point and the point at
   * the same distance along the ray one pixel to the right (from the ray differential).
   */
  readonly footprint: number | null;
}

/**
 * The ray through the centre of pixel (px, py) (raster space, y down) and the nearest box it hits
 * between the near and far planes: `ray.fromNDC` through the pixel's NDC point.
 */
export function pick(scene: Scene, frame: Frame, px: number, py: number): Pick {
  const ray = fromNDC(
    { origin: new Float64Array(3), direction: new Float64Array(3), tMax: 0 },
    (2 * (px + 0.5)) / WIDTH - 1,
    1 - (2 * (py + 0.5)) / HEIGHT,
    scene.inverseViewProjection,
    'NO',
  );
  let best = -1,
    bestT = Infinity;
  for (let i = 0; i < frame.boxes.length; i++) {
    const t = obbIntersectRay(frame.boxes[i], ray);
    if (t < bestT) {
      bestT = t;
      best = i;
    }
  }
  if (best < 0) return { px, py, box: -1, name: null, distance: Infinity, point: null, footprint: null };
  const p = at(new Float64Array(3), ray, bestT);
  const distance = Math.hypot(p[0] - EYE[0], p[1] - EYE[1], p[2] - EYE[2]);
  // the footprint from the pinhole ray differential, at the same distance from the eye
  const rd = generateRayDifferential(createRayDifferential(), scene.camera, px, py);
  const p0 = at(new Float64Array(3), rd, distance);
  const q = at(new Float64Array(3), { origin: rd.rxOrigin, direction: rd.rxDirection, tMax: Infinity }, distance);
  const footprint = Math.hypot(q[0] - p0[0], q[1] - p0[1], q[2] - p0[2]);
  return { px, py, box: best, name: frame.names[best], distance, point: [p[0], p[1], p[2]], footprint };
}

const NDC = /*@__PURE__*/ new Float64Array(3);

/** The pixel (x right, y down, fractional) where the world point `p` lands, or null behind the eye. */
export function project(scene: Scene, p: ArrayLike<number>): [number, number] | null {
  const m = scene.viewProjection;
  // clip w of a perspective projection is the depth in front of the eye
  if (!(m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15] > 0)) return null;
  transformPoint(NDC, p, m);
  return [(NDC[0] + 1) * 0.5 * WIDTH, (1 - NDC[1]) * 0.5 * HEIGHT];
}

/** Seed, time and pause flag from a URL query (`?seed=7&t=1.25&paused`). */
export function parseParams(search: string): { seed: number; t: number; paused: boolean } {
  const q = new URLSearchParams(search);
  const seed = Number(q.get('seed'));
  const t = Number(q.get('t'));
  return {
    seed: q.has('seed') && Number.isInteger(seed) ? seed : DEFAULT_SEED,
    t: q.has('t') && Number.isFinite(t) ? t : 0,
    paused: q.has('paused') && q.get('paused') !== '0' && q.get('paused') !== 'false',
  };
}

// --- Triangle mesh: an icosphere picked through a box test and its BVH (raymath/bvh) ------------

/** Centre and radius of the icosphere, above the middle of the ring of boxes. */
export const MESH_CENTER: readonly number[] = [0, 1.75, 0];
export const MESH_RADIUS = 0.65;
/** Subdivisions of the icosahedron (4^level · 20 triangles). */
export const MESH_LEVEL = 2;

/** The scene's triangle mesh, in world coordinates. */
export interface SceneMesh {
  /** packed x, y, z per vertex (float32) */
  readonly positions: Float32Array;
  /** three vertex indices per triangle, counter-clockwise seen from outside */
  readonly indices: Uint32Array;
  /** smooth unit vertex normals (`normals.vertexNormals`, angle-weighted) */
  readonly normals: Float32Array;
  /** the mesh's AABB: the box test a pick makes before the triangles */
  readonly bounds: AABBType;
  /** the hierarchy a pick walks (`bvh.fromTriangles`): the answer of `batch.intersectRayTriangles`, bit for bit */
  readonly tree: MeshBVH;
}

/** An icosphere: the icosahedron with each triangle split in four `level` times, vertices pushed to the sphere. */
export function icosphereMesh(level: number, center: readonly number[], radius: number): SceneMesh {
  const g = (1 + Math.sqrt(5)) / 2;
  const verts: number[][] = [
    [-1, g, 0],
    [1, g, 0],
    [-1, -g, 0],
    [1, -g, 0],
    [0, -1, g],
    [0, 1, g],
    [0, -1, -g],
    [0, 1, -g],
    [g, 0, -1],
    [g, 0, 1],
    [-g, 0, -1],
    [-g, 0, 1],
  ];
  let faces: number[][] = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  const onSphere = (v: number[]): number[] => {
    const l = Math.hypot(v[0], v[1], v[2]);
    return [v[0] / l, v[1] / l, v[2] / l];
  };
  for (let i = 0; i < verts.length; i++) verts[i] = onSphere(verts[i]);
  for (let s = 0; s < level; s++) {
    const middle = new Map<number, number>();
    const mid = (i: number, j: number): number => {
      const key = i < j ? i * 65536 + j : j * 65536 + i;
      let m = middle.get(key);
      if (m === undefined) {
        m = verts.length;
        verts.push(onSphere([verts[i][0] + verts[j][0], verts[i][1] + verts[j][1], verts[i][2] + verts[j][2]]));
        middle.set(key, m);
      }
      return m;
    };
    const next: number[][] = [];
    for (const [a, b, c] of faces) {
      const ab = mid(a, b),
        bc = mid(b, c),
        ca = mid(c, a);
      next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    faces = next;
  }
  const positions = new Float32Array(3 * verts.length);
  verts.forEach((v, i) => {
    for (let k = 0; k < 3; k++) positions[3 * i + k] = center[k] + radius * v[k];
  });
  const indices = Uint32Array.from(faces.flat());
  const normals = vertexNormals(new Float32Array(positions.length), positions, indices);
  return { positions, indices, normals, bounds: aabbFromPoints(new AABB(), positions), tree: bvhFromTriangles(positions, indices) };
}

const MESHES = /*@__PURE__*/ new WeakMap<Scene, SceneMesh>();

/** The scene's icosphere (made once per scene; the same for every seed). */
export function sceneMesh(scene: Scene): SceneMesh {
  let m = MESHES.get(scene);
  if (m === undefined) {
    m = icosphereMesh(MESH_LEVEL, MESH_CENTER, MESH_RADIUS);
    MESHES.set(scene, m);
  }
  return m;
}

/** What a click finds on the mesh. */
export interface MeshPick {
  readonly px: number;
  readonly py: number;
  /** entry distance into the mesh's AABB (Infinity: the box test rejected the ray, no triangle was tested) */
  readonly boxDistance: number;
  /** index of the nearest triangle hit, or −1 */
  readonly triangle: number;
  /** distance along the unit ray to that triangle, Infinity on a miss */
  readonly t: number;
  /** barycentric weights of the triangle's three vertices (index order), null on a miss */
  readonly barycentric: readonly number[] | null;
  /** the hit point b0·v0 + b1·v1 + b2·v2, null on a miss */
  readonly point: readonly number[] | null;
}

const MESH_HIT = /*@__PURE__*/ new Float64Array(5);

/** The ray through the centre of pixel (px, py): the mesh's box first, then the nearest triangle through the BVH. */
export function pickMesh(scene: Scene, px: number, py: number): MeshPick {
  const mesh = sceneMesh(scene);
  const rd = generateRayDifferential(createRayDifferential(), scene.camera, px, py);
  const boxDistance = aabbIntersectRay(mesh.bounds, rd);
  if (boxDistance === Infinity) return { px, py, boxDistance, triangle: -1, t: Infinity, barycentric: null, point: null };
  const i = bvhIntersectRay(MESH_HIT, mesh.tree, rd);
  if (i < 0) return { px, py, boxDistance, triangle: -1, t: Infinity, barycentric: null, point: null };
  const b = [MESH_HIT[2], MESH_HIT[3], MESH_HIT[4]];
  const P = mesh.positions,
    I = mesh.indices,
    point = [0, 0, 0];
  for (let k = 0; k < 3; k++) point[k] = b[0] * P[3 * I[3 * i] + k] + b[1] * P[3 * I[3 * i + 1] + k] + b[2] * P[3 * I[3 * i + 2] + k];
  return { px, py, boxDistance, triangle: i, t: MESH_HIT[1], barycentric: b, point };
}

// ---------------------------------------------------------------------------------------------
// Culling: a second camera's frustum culls the scene's boxes and a grid of floor tiles
// ---------------------------------------------------------------------------------------------

/** The second (culling) camera: where it stands, what it looks at, its lens. */
export const CULL_EYE: readonly number[] = [-5.4, 2.2, 3.6];
export const CULL_TARGET: readonly number[] = [1.6, 0, -1.2];
export const CULL_FOV_Y = (34 * Math.PI) / 180;
export const CULL_ASPECT = 1.4;
export const CULL_NEAR = 0.8;
export const CULL_FAR = 9.5;
/** Floor tiles per side (a square grid of small boxes on the floor). */
export const FLOOR_TILES = 9;

/** The culling camera: its view-projection, its frustum (planes) and the frustum's eight corners. */
export interface CullCamera {
  readonly viewProjection: Float32Array;
  readonly frustum: Frustum;
  /** Corners, packed: index bits x (1), y (2), far (4), as NDC (±1, ±1, ±1) unprojected. */
  readonly corners: Float32Array;
}

export function createCullCamera(): CullCamera {
  const view = lookAt(new Float32Array(16), CULL_EYE, CULL_TARGET, UP);
  const proj = perspective(new Float32Array(16), CULL_FOV_Y, CULL_ASPECT, CULL_NEAR, CULL_FAR);
  const viewProjection = multiply(new Float32Array(16), proj, view);
  const inverse = invert(new Float32Array(16), viewProjection);
  if (inverse === null) throw new Error('scene: the culling camera is singular');
  const corners = new Float32Array(24);
  const p = new Float64Array(3);
  for (let k = 0; k < 8; k++) {
    transformPoint(p, [k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1], inverse);
    corners.set(p, 3 * k);
  }
  return { viewProjection, frustum: Frustum.fromMatrix(viewProjection, 'NO'), corners };
}

/** The floor tiles, packed boxes `[minx, miny, minz, maxx, maxy, maxz, …]`. */
export function floorTiles(): Float32Array {
  const out = new Float32Array(6 * FLOOR_TILES * FLOOR_TILES);
  const step = 11 / FLOOR_TILES,
    half = 0.18;
  for (let i = 0; i < FLOOR_TILES; i++)
    for (let j = 0; j < FLOOR_TILES; j++) {
      const x = -5.5 + step * (i + 0.5),
        z = -5.5 + step * (j + 0.5);
      out.set([x - half, -1.4, z - half, x + half, -1.1, z + half], 6 * (i * FLOOR_TILES + j));
    }
  return out;
}

/** What the culling camera keeps of a frame: the frame's world boxes first, then the floor tiles. */
export interface Culling {
  /** Packed boxes tested (frame.bounds, then the floor tiles). */
  readonly boxes: Float32Array;
  /** 1 for a kept box, 0 for a culled one (`batch.cullBoxes`). */
  readonly mask: Uint8Array;
  readonly total: number;
  readonly kept: number;
}

const TILES = /*@__PURE__*/ floorTiles();

/** Culls the frame's boxes and the floor tiles against the culling camera with `batch.cullBoxes`. */
export function cullingAt(camera: CullCamera, frame: Frame): Culling {
  const n = frame.bounds.length;
  const boxes = new Float32Array(6 * n + TILES.length);
  frame.bounds.forEach((b, i) => {
    boxes.set(b.min, 6 * i);
    boxes.set(b.max, 6 * i + 3);
  });
  boxes.set(TILES, 6 * n);
  const total = boxes.length / 6;
  const mask = new Uint8Array(total);
  const kept = cullBoxes(mask, camera.frustum, boxes);
  return { boxes, mask, total, kept };
}

// ---------------------------------------------------------------------------------------------
// A large mesh: a (2, 3) torus knot tube of about 10⁶ triangles behind the ring, picked through its BVH
// ---------------------------------------------------------------------------------------------

/** Where the knot sits and how big it is (world units). */
export const KNOT_CENTER: readonly number[] = [-4.0, 1.55, -4.6];
export const KNOT_SCALE = 1.5;
/** Segments along the knot and around its tube: 2 · KNOT_TUBULAR · KNOT_RADIAL triangles (10⁶). */
export const KNOT_TUBULAR = 2000;
export const KNOT_RADIAL = 250;
/** Tube radius, in units of KNOT_SCALE. */
export const KNOT_TUBE = 0.14;

/** The knot's mesh (world coordinates), its hierarchy, and how long the hierarchy took to build. */
export interface KnotMesh {
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
  readonly tree: MeshBVH;
  /** wall time of `bvh.fromTriangles` on this mesh, milliseconds (`performance.now`) */
  readonly buildMs: number;
}

/** The point of the (p, q) torus knot curve at parameter u: r = 2 + cos(q·u/p), (r·cos u, r·sin u, sin(q·u/p)) / 2. */
function knotPoint(out: number[], u: number, p: number, q: number): void {
  const w = (q / p) * u,
    r = 2 + Math.cos(w);
  out[0] = 0.5 * r * Math.cos(u);
  out[1] = 0.5 * r * Math.sin(u);
  out[2] = 0.5 * Math.sin(w);
}

/**
 * A closed tube of `radial` segments swept along `tubular` samples of the (p, q) torus knot (the
 * tube's frame from the curve's tangent and the sum of two neighbouring points), vertices shared
 * around both seams: `tubular · radial` vertices, `2 · tubular · radial` triangles, outward CCW.
 * A pure function of its arguments: the page and Node make the same float32 arrays.
 */
export function torusKnotMesh(
  tubular: number,
  radial: number,
  p = 2,
  q = 3,
  tube = KNOT_TUBE,
  center = KNOT_CENTER,
  scale = KNOT_SCALE,
): { positions: Float32Array; indices: Uint32Array } {
  const positions = new Float32Array(3 * tubular * radial);
  const indices = new Uint32Array(6 * tubular * radial);
  const a = [0, 0, 0],
    b = [0, 0, 0];
  for (let i = 0; i < tubular; i++) {
    const u = (i / tubular) * p * 2 * Math.PI;
    knotPoint(a, u, p, q);
    knotPoint(b, u + 0.01, p, q);
    const tx = b[0] - a[0],
      ty = b[1] - a[1],
      tz = b[2] - a[2];
    const sx = b[0] + a[0],
      sy = b[1] + a[1],
      sz = b[2] + a[2];
    // binormal = T × S, normal = B × T, both unit
    let bx = ty * sz - tz * sy,
      by = tz * sx - tx * sz,
      bz = tx * sy - ty * sx;
    let nx = by * tz - bz * ty,
      ny = bz * tx - bx * tz,
      nz = bx * ty - by * tx;
    const lb = Math.hypot(bx, by, bz),
      ln = Math.hypot(nx, ny, nz);
    bx /= lb;
    by /= lb;
    bz /= lb;
    nx /= ln;
    ny /= ln;
    nz /= ln;
    for (let j = 0; j < radial; j++) {
      const v = (j / radial) * 2 * Math.PI,
        cn = -tube * Math.cos(v),
        sb = tube * Math.sin(v);
      const k = 3 * (i * radial + j);
      positions[k] = center[0] + scale * (a[0] + cn * nx + sb * bx);
      positions[k + 1] = center[1] + scale * (a[1] + cn * ny + sb * by);
      positions[k + 2] = center[2] + scale * (a[2] + cn * nz + sb * bz);
    }
  }
  for (let i = 0; i < tubular; i++) {
    const i1 = (i + 1) % tubular;
    for (let j = 0; j < radial; j++) {
      const j1 = (j + 1) % radial;
      const v00 = i * radial + j,
        v10 = i1 * radial + j,
        v01 = i * radial + j1,
        v11 = i1 * radial + j1;
      indices.set([v00, v10, v01, v10, v11, v01], 6 * (i * radial + j));
    }
  }
  return { positions, indices };
}

/** The scene's knot: the mesh, then `bvh.fromTriangles` (default SAH build), timed. */
export function knotMesh(tubular = KNOT_TUBULAR, radial = KNOT_RADIAL): KnotMesh {
  const { positions, indices } = torusKnotMesh(tubular, radial);
  const t0 = performance.now();
  const tree = bvhFromTriangles(positions, indices);
  return { positions, indices, tree, buildMs: performance.now() - t0 };
}

/** What the pointer finds on the knot: the nearest triangle through its BVH. */
export interface KnotPick {
  readonly px: number;
  readonly py: number;
  /** index of the nearest triangle hit, or −1 */
  readonly triangle: number;
  /** distance along the unit ray, Infinity on a miss */
  readonly t: number;
  /** barycentric weights (index order), null on a miss */
  readonly barycentric: readonly number[] | null;
}

const KNOT_HIT = /*@__PURE__*/ new Float64Array(5);
const KNOT_RAY = /*@__PURE__*/ createRayDifferential();

/** The nearest knot triangle under pixel (px, py): `bvh.intersectRay` on the pixel's camera ray. */
export function pickKnot(scene: Scene, knot: KnotMesh, px: number, py: number): KnotPick {
  generateRayDifferential(KNOT_RAY, scene.camera, px, py);
  const i = bvhIntersectRay(KNOT_HIT, knot.tree, KNOT_RAY);
  if (i < 0) return { px, py, triangle: -1, t: Infinity, barycentric: null };
  return { px, py, triangle: i, t: KNOT_HIT[1], barycentric: [KNOT_HIT[2], KNOT_HIT[3], KNOT_HIT[4]] };
}
