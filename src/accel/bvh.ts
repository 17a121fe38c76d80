/**
 * Bounding volume hierarchies over a triangle mesh ({@link MeshBVH}) or packed boxes
 * ({@link BoxBVH}): the questions of the linear `batch` kernels (nearest hit, any hit, boxes along a
 * ray, frustum culling, closest point) with the same answers, bit for bit, in sublinear time.
 *
 * Build: binned SAH (the default) or a centre split, both on float32 centroids; leaves of at most
 * `maxLeafSize` primitives. The tree is plain typed arrays: `nodes` (a `Float32Array`, 8 floats =
 * 32 bytes a node: the box `minx miny minz maxx maxy maxz`, then two uint32 read through the same
 * buffer: an inner node's right child and split axis, a leaf's first entry of `order` and
 * `0x80000000 | count`), depth first with the left child next to its parent, and `order` (a
 * `Uint32Array` of primitive indices in leaf order). The caller's arrays are referenced, never
 * written or copied. Node bounds are rounded outward to float32, so a node contains its
 * primitives exactly.
 *
 * Why the answers equal the linear kernels' (the node margin, the walk behind the origin, the
 * culling of whole subtrees, the order of `queryRay`): docs/bvh.md.
 *
 * @module raymath/bvh
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import { checkCount, checkFloat32 } from '../core/validate.js';
import { formatNumber, fromJSONNumbers, inspectable, jsonObject, toJSONNumbers, type JSONNumber } from '../core/serialize.js';
import type { RayLike } from '../geometry/ray.js';
import type { FrustumLike } from '../geometry/frustum.js';
import { intersectsAABB } from '../geometry/frustum.js';
import { intersectRay as rayBox } from '../geometry/aabb.js';
import { closestPoint as triangleClosestPoint, intersectRay as rayTriangle } from '../geometry/triangle.js';

/** Build options: `strategy` (`'sah'`, the default, or `'center'`) and `maxLeafSize` (default 4). */
export interface BVHOptions {
  /** How nodes are split: binned surface area heuristic (`'sah'`, the default) or the centre of the longest centroid axis. */
  strategy?: 'sah' | 'center';
  /** The most primitives a leaf holds (a positive integer; default 4). */
  maxLeafSize?: number;
}

/** The plain data of a tree (what `structuredClone` or `postMessage` carries): see {@link fromData}. */
export interface BVHData {
  /** A tree over a triangle mesh or over packed boxes. */
  kind: 'mesh' | 'boxes';
  /** 8 floats a node (see the module header). */
  nodes: Float32Array;
  /** Primitive indices in leaf order. */
  order: Uint32Array;
  /** How many primitives (triangles or boxes) the tree holds. */
  count: number;
  /** The longest root-to-leaf path, in nodes (the traversal stack's size). */
  depth: number;
  /** A mesh tree's vertex positions, x, y, z per vertex. */
  positions?: ReadonlyNumArray;
  /** A mesh tree's triangle indices (null: consecutive vertex triples). */
  indices?: ReadonlyNumArray | null;
  /** A box tree's boxes, six floats each (`batch`'s layout). */
  boxes?: ReadonlyNumArray;
}

const LEAF = 0x80000000;
// The traversal margin, relative to the scene's extent seen from the query point (see the header).
const MARGIN = 2 ** -36;
const MARGIN_FLOOR = 1e-300;
// Beyond these direction sizes the triangle test's shear is no longer within a few ulps: linear loop.
const D_SMALL = 2 ** -500, D_LARGE = 2 ** 500;

// --- Outward rounding to float32 -------------------------------------------------------------

const F32 = /*@__PURE__*/ new Float32Array(1);
const I32 = /*@__PURE__*/ new Int32Array(F32.buffer);

/** The largest float32 ≤ x (x finite or infinite, not NaN). */
function down32(x: number): number {
  const f = Math.fround(x);
  if (f <= x) return f;
  F32[0] = f;
  if (f === 0) I32[0] = -2147483647; // below +0 and −0: −(smallest subnormal)
  else I32[0] += f > 0 ? -1 : 1;
  return F32[0];
}

/** The smallest float32 ≥ x. */
function up32(x: number): number {
  const f = Math.fround(x);
  if (f >= x) return f;
  F32[0] = f;
  if (f === 0) I32[0] = 1;
  else I32[0] += f > 0 ? 1 : -1;
  return F32[0];
}

// --- The trees --------------------------------------------------------------------------------

/** The JSON form of a tree: its node boxes and links, leaf order, and the primitives it refers to. */
export interface BVHJSON {
  /** A tree over a triangle mesh or over packed boxes. */
  kind: 'mesh' | 'boxes';
  /** How many primitives the tree holds. */
  count: number;
  /** The longest root-to-leaf path, in nodes. */
  depth: number;
  /** 6 numbers a node (its box). */
  bounds: JSONNumber[];
  /** 2 integers a node (the two uint32 words). */
  links: number[];
  /** Primitive indices in leaf order. */
  order: number[];
  /** A mesh tree's vertex positions. */
  positions?: JSONNumber[];
  /** A mesh tree's triangle indices (null: consecutive vertex triples). */
  indices?: number[] | null;
  /** A box tree's boxes, six numbers each. */
  boxes?: JSONNumber[];
}

function inspectTree(this: MeshBVH | BoxBVH): string {
  const f = this.nodes, n = f.length / 8;
  const what = this.kind === 'mesh' ? (this.count === 1 ? 'triangle' : 'triangles') : this.count === 1 ? 'box' : 'boxes';
  const corner = (k0: number): string => `[${[k0, k0 + 1, k0 + 2].map((k) => formatNumber(f[k])).join(', ')}]`;
  const box = this.count === 0 ? 'empty' : `${corner(0)} … ${corner(3)}`;
  return `${this.kind === 'mesh' ? 'MeshBVH' : 'BoxBVH'} { ${this.count} ${what}, ${n} ${n === 1 ? 'node' : 'nodes'}, depth ${this.depth}, root: ${box} }`;
}

/** The JSON of a tree (see {@link BVHJSON}); the primitives as `toJSONNumbers` writes them, bit for bit. */
function treeJSON(t: MeshBVH | BoxBVH): BVHJSON {
  const f = t.nodes, u = t.nodeInfo, n = f.length / 8;
  const bounds: JSONNumber[] = new Array(6 * n), links: number[] = new Array(2 * n);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 6; k++) bounds[6 * i + k] = toJSONNumbers(f.subarray(8 * i + k, 8 * i + k + 1), 1)[0];
    links[2 * i] = u[8 * i + 6]; links[2 * i + 1] = u[8 * i + 7];
  }
  const json: BVHJSON = { kind: t.kind, count: t.count, depth: t.depth, bounds, links, order: Array.from(t.order) };
  if (t.kind === 'mesh') {
    json.positions = toJSONNumbers(t.positions, t.positions.length);
    json.indices = t.indices === null ? null : Array.from(t.indices);
  } else {
    json.boxes = toJSONNumbers(t.boxes, 6 * t.count);
  }
  return json;
}

/**
 * The nodes and order a {@link BVHJSON} describes, into TREE_JSON. Checks the shape and every link
 * (children after their parent, leaf ranges and `order` within the primitives), not the bounds:
 * `TypeError`/`RangeError`. Each class reads its primitives (so neither class ships the other).
 */
const TREE_JSON: { nodes: Float32Array; order: Uint32Array; count: number; depth: number; json: Record<string, unknown> } = {
  nodes: /*@__PURE__*/ new Float32Array(0), order: /*@__PURE__*/ new Uint32Array(0), count: 0, depth: 0, json: {},
};
function treeFromJSON(json: unknown, kind: 'mesh' | 'boxes'): void {
  const where = kind === 'mesh' ? 'MeshBVH.fromJSON' : 'BoxBVH.fromJSON';
  const o = jsonObject(json, where);
  if (o.kind !== kind) throw new RangeError(`${where}: json.kind must be '${kind}', got ${String(o.kind)}`);
  const count = o.count, depth = o.depth;
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 0) {
    throw new RangeError(`${where}: json.count must be a non-negative integer, got ${String(count)}`);
  }
  if (typeof depth !== 'number' || !Number.isInteger(depth) || depth < 0) {
    throw new RangeError(`${where}: json.depth must be a non-negative integer, got ${String(depth)}`);
  }
  const links = o.links;
  if (!Array.isArray(links) || links.length === 0 || links.length % 2 !== 0) throw new TypeError(`${where}: json.links must be an array of 2 integers a node`);
  const n = links.length / 2;
  const nodes = new Float32Array(8 * n), u = uintView(nodes);
  const b = fromJSONNumbers(o.bounds, 6 * n, where, 'bounds');
  const order = new Uint32Array(fromJSONIntegers(o.order, count, count, where, 'order'));
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 6; k++) nodes[8 * i + k] = b[6 * i + k];
    const a = links[2 * i], w = links[2 * i + 1];
    if (!Number.isInteger(a) || !Number.isInteger(w) || a < 0 || w < 0 || a > 0xffffffff || w > 0xffffffff) {
      throw new RangeError(`${where}: json.links[${2 * i}..${2 * i + 1}] must be uint32 integers`);
    }
    const leaf = (w & LEAF) !== 0;
    if (leaf ? a + (w & 0x7fffffff) > count : i + 1 >= n || a <= i + 1 || a >= n || w > 2) {
      throw new RangeError(`${where}: json.links[${2 * i}..${2 * i + 1}] must be a leaf range within count or children after node ${i}`);
    }
    u[8 * i + 6] = a; u[8 * i + 7] = w;
  }
  TREE_JSON.nodes = nodes; TREE_JSON.order = order; TREE_JSON.count = count; TREE_JSON.depth = depth; TREE_JSON.json = o;
}

function fromJSONIntegers(json: unknown, n: number, below: number, where: string, name: string): number[] {
  if (!Array.isArray(json)) throw new TypeError(`${where}: json.${name} must be an array of ${n} integers, got ${json === null ? 'null' : typeof json}`);
  if (json.length !== n) throw new RangeError(`${where}: json.${name} must have ${n} entries, got ${json.length}`);
  for (let i = 0; i < n; i++) {
    const v = json[i];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v >= below) {
      throw new RangeError(`${where}: json.${name}[${i}] must be an integer in [0, ${below}), got ${String(v)}`);
    }
  }
  return json as number[];
}

/**
 * A hierarchy over the triangles of an indexed mesh ({@link fromTriangles}; the constructor takes
 * the arrays of {@link BVHData} as they are). `clone()` copies the tree, not the mesh; `toJSON()`
 * also writes the positions and indices it refers to, so `fromJSON` stands alone.
 */
export class MeshBVH extends /*@__PURE__*/ inspectable<MeshBVH>(inspectTree) {
  /** `'mesh'`: what {@link fromData} reopens. */
  readonly kind = 'mesh' as const;
  /** 8 floats a node (see the module header). */
  nodes: Float32Array;
  /** Triangle indices in leaf order. */
  order: Uint32Array;
  /** Number of triangles. */
  count: number;
  /** Levels below the root (the traversal stack's size). */
  depth: number;
  /** The caller's vertex positions (referenced, never written). */
  positions: ReadonlyNumArray;
  /** The caller's triangle indices, or null for consecutive vertex triples. */
  indices: ReadonlyNumArray | null;
  /** The uint32 view of `nodes`' buffer (child and leaf words). */
  nodeInfo: Uint32Array;
  constructor(nodes: Float32Array, order: Uint32Array, count: number, depth: number, positions: ReadonlyNumArray, indices: ReadonlyNumArray | null) {
    super();
    this.nodes = nodes; this.nodeInfo = uintView(nodes); this.order = order; this.count = count; this.depth = depth;
    this.positions = positions; this.indices = indices;
  }
  /** An equal tree (copied nodes and order) over the same positions and indices. */
  clone(): MeshBVH {
    return new MeshBVH(this.nodes.slice(), this.order.slice(), this.count, this.depth, this.positions, this.indices);
  }
  /** The tree as JSON, bit for bit (see {@link BVHJSON}), with the positions and indices. */
  toJSON(): BVHJSON {
    return treeJSON(this);
  }
  /** The tree a {@link toJSON} result describes, over a `Float64Array` copy of its positions. */
  static fromJSON(json: unknown): MeshBVH {
    const where = 'MeshBVH.fromJSON';
    treeFromJSON(json, 'mesh');
    const { nodes, order, count, depth, json: o } = TREE_JSON;
    const P = fromJSONNumbers(o.positions, Array.isArray(o.positions) ? o.positions.length : 0, where, 'positions');
    if (P.length % 3 !== 0) throw new RangeError(`${where}: json.positions length must be a multiple of 3, got ${P.length}`);
    const I = o.indices === null || o.indices === undefined ? null : fromJSONIntegers(o.indices, 3 * count, P.length / 3, where, 'indices');
    if (I === null && P.length !== 9 * count) throw new RangeError(`${where}: json.positions must hold 9 numbers a triangle without indices`);
    return new MeshBVH(nodes, order, count, depth, Float64Array.from(P), I === null ? null : Uint32Array.from(I));
  }
}

/** A hierarchy over packed boxes ({@link fromBoxes}); `clone`, `toJSON`, `fromJSON` as {@link MeshBVH}'s. */
export class BoxBVH extends /*@__PURE__*/ inspectable<BoxBVH>(inspectTree) {
  /** `'boxes'`: what {@link fromData} reopens. */
  readonly kind = 'boxes' as const;
  /** 8 floats a node (see the module header). */
  nodes: Float32Array;
  /** Box indices in leaf order. */
  order: Uint32Array;
  /** Number of boxes. */
  count: number;
  /** Levels below the root. */
  depth: number;
  /** The caller's boxes, six numbers each (referenced, never written). */
  boxes: ReadonlyNumArray;
  /** The uint32 view of `nodes`' buffer (child and leaf words). */
  nodeInfo: Uint32Array;
  /** Some non-empty box has an infinite coordinate (culling then decides outside nodes box by box). */
  unbounded: boolean;
  constructor(nodes: Float32Array, order: Uint32Array, count: number, depth: number, boxes: ReadonlyNumArray) {
    super();
    this.nodes = nodes; this.nodeInfo = uintView(nodes); this.order = order; this.count = count; this.depth = depth; this.boxes = boxes;
    this.unbounded = unbounded(boxes, count);
  }
  /** An equal tree (copied nodes and order) over the same boxes. */
  clone(): BoxBVH {
    return new BoxBVH(this.nodes.slice(), this.order.slice(), this.count, this.depth, this.boxes);
  }
  /** The tree as JSON, bit for bit (see {@link BVHJSON}), with the boxes. */
  toJSON(): BVHJSON {
    return treeJSON(this);
  }
  /** The tree a {@link toJSON} result describes, over a `Float64Array` copy of its boxes. */
  static fromJSON(json: unknown): BoxBVH {
    treeFromJSON(json, 'boxes');
    const { nodes, order, count, depth, json: o } = TREE_JSON;
    return new BoxBVH(nodes, order, count, depth, Float64Array.from(fromJSONNumbers(o.boxes, 6 * count, 'BoxBVH.fromJSON', 'boxes')));
  }
}

/** Whether a non-empty box (min ≤ max on every axis) of the first `n` has an infinite coordinate. */
function unbounded(b: ReadonlyNumArray, n: number): boolean {
  for (let i = 0; i < 6 * n; i += 6) {
    if (b[i] > b[i + 3] || b[i + 1] > b[i + 4] || b[i + 2] > b[i + 5]) continue;
    for (let k = 0; k < 6; k++) if (b[i + k] === Infinity || b[i + k] === -Infinity) return true;
  }
  return false;
}

function uintView(nodes: Float32Array): Uint32Array {
  return new Uint32Array(nodes.buffer, nodes.byteOffset, nodes.length);
}

// --- Validation ---------------------------------------------------------------------------------

/** An array-like as it is (the tree refers to it); another iterable (a Set, a generator) read once into a Float64Array. */
function checkArray(where: string, name: string, value: unknown): ArrayLike<unknown> {
  if (value !== null && typeof value === 'object') {
    if (typeof (value as ArrayLike<unknown>).length === 'number') return value as ArrayLike<unknown>;
    if (Symbol.iterator in value) {
      const a = Array.from(value as Iterable<unknown>);
      for (let i = 0; i < a.length; i++) if (typeof a[i] !== 'number') throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${typeof a[i]}`);
      return Float64Array.from(a as number[]);
    }
  }
  throw new TypeError(`${where}: ${name} must be an array-like or iterable of numbers, got ${value === null ? 'null' : typeof value}`);
}

/** The library's input rule on `n` entries: a non-number or NaN (or ±Infinity unless allowed) a TypeError, beyond float32 a RangeError. */
function checkFinite(where: string, name: string, a: ArrayLike<unknown>, n: number, allowInfinite = false): void {
  if (a instanceof Float32Array) {
    // float32 values: only NaN (and ±Infinity unless allowed) can fail, found by the loop below
    let ok = true;
    if (allowInfinite) {
      for (let i = 0; i < n; i++) if (a[i] !== a[i]) { ok = false; break; }
    } else {
      for (let i = 0; i < n; i++) if (a[i] - a[i] !== 0) { ok = false; break; }
    }
    if (ok) return;
  }
  const typed = ArrayBuffer.isView(a);
  for (let i = 0; i < n; i++) {
    const v = a[i] as number;
    // values within float32's finite range pass without a call (fround of NaN, ±Infinity or a value beyond is not finite)
    const g = Math.fround(v);
    if ((typed || typeof v === 'number') && g - g === 0) continue;
    if (typeof v !== 'number' || v !== v || (!allowInfinite && (v === Infinity || v === -Infinity))) {
      throw new TypeError(`${where}: ${name}[${i}] must be a ${allowInfinite ? '' : 'finite '}number, got ${typeof v === 'number' ? v : typeof v}`);
    }
    checkFloat32(v, where, `${name}[${i}]`);
  }
}

function checkOptions(where: string, options: BVHOptions | undefined): { sah: boolean; leaf: number } {
  if (options === undefined) return { sah: true, leaf: 4 };
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`${where}: options must be an object, got ${options === null ? 'null' : typeof options}`);
  }
  const s = options.strategy;
  if (s !== undefined && s !== 'sah' && s !== 'center') throw new RangeError(`${where}: options.strategy must be 'sah' or 'center', got ${String(s)}`);
  const m = options.maxLeafSize;
  if (m !== undefined && (typeof m !== 'number' || !Number.isInteger(m) || m < 1 || m > 0x7fffffff)) {
    throw new RangeError(`${where}: options.maxLeafSize must be a positive integer, got ${String(m)}`);
  }
  return { sah: s !== 'center', leaf: m ?? 4 };
}

// --- Build ----------------------------------------------------------------------------------------

const BINS = 16;
// Nodes of at most this many primitives take the centre split even in an SAH build: binning them
// is most of the build's time for little SAH cost (the bvh bench family reports both).
const SAH_MIN = 16;

interface Build {
  boxes: Float32Array; // per primitive, its outward-rounded float32 bounds
  cent: Float32Array; // per primitive, its float32 centroid
  order: Uint32Array; // the tree's own order, partitioned in place (boxes and centroids read through it)
  bid: Uint8Array; // per primitive, its bin in the last binning of its node
  nodes: Float32Array;
  info: Uint32Array;
  used: number;
  depth: number;
  max: number; // 2·count − 1, the most nodes a tree of count primitives has
  sah: boolean;
  leaf: number;
}

// scratch of the binned SAH: per bin count and bounds, prefix areas
const BIN_N = /*@__PURE__*/ new Float64Array(BINS);
const BIN_B = /*@__PURE__*/ new Float64Array(6 * BINS);
const BIN_C = /*@__PURE__*/ new Float64Array(6 * BINS); // per bin its centroids' bounds
const RIGHT_A = /*@__PURE__*/ new Float64Array(BINS);
const RIGHT_N = /*@__PURE__*/ new Float64Array(BINS);

function halfArea(x0: number, y0: number, z0: number, x1: number, y1: number, z1: number): number {
  const dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
  return dx * dy + dy * dz + dz * dx;
}

function buildTree(B: Build, count: number): void {
  const so = boundsAt(0, 0);
  nodeBounds(B.order, B.boxes, B.cent, 0, count, so);
  buildNode(B, 0, count, 0, so);
}

// The bounds of the nodes waiting to be built, a level's left and right child: of the node's
// primitives (0–5) and of their centroids (6–11), 12 a node. A node gets them from its parent's
// split (an SAH split from its bins), so a binned node spends no pass on them.
let LV = /*@__PURE__*/ new Float64Array(24 * 64);
function boundsAt(level: number, side: number): number {
  const so = 12 * (2 * level + side);
  if (so + 12 > LV.length) { const l = new Float64Array(2 * (so + 12)); l.set(LV); LV = l; }
  return so;
}

/** Bounds of the primitives of order[start, end): of their boxes and of their centroids, into LV at `so`. */
function nodeBounds(order: Uint32Array, bx: Float32Array, c: Float32Array, start: number, end: number, so: number): void {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  let cx0 = Infinity, cy0 = Infinity, cz0 = Infinity, cx1 = -Infinity, cy1 = -Infinity, cz1 = -Infinity;
  for (let k = start; k < end; k++) {
    const p = order[k], b = 6 * p, q = 3 * p;
    let v = bx[b];
    if (v < x0) x0 = v;
    v = bx[b + 1]; if (v < y0) y0 = v;
    v = bx[b + 2]; if (v < z0) z0 = v;
    v = bx[b + 3]; if (v > x1) x1 = v;
    v = bx[b + 4]; if (v > y1) y1 = v;
    v = bx[b + 5]; if (v > z1) z1 = v;
    v = c[q]; if (v < cx0) cx0 = v; if (v > cx1) cx1 = v;
    v = c[q + 1]; if (v < cy0) cy0 = v; if (v > cy1) cy1 = v;
    v = c[q + 2]; if (v < cz0) cz0 = v; if (v > cz1) cz1 = v;
  }
  const L = LV;
  L[so] = x0; L[so + 1] = y0; L[so + 2] = z0; L[so + 3] = x1; L[so + 4] = y1; L[so + 5] = z1;
  L[so + 6] = cx0; L[so + 7] = cy0; L[so + 8] = cz0; L[so + 9] = cx1; L[so + 10] = cy1; L[so + 11] = cz1;
}

// The best split found so far by binAxis: cost, axis, bin.
const BEST = /*@__PURE__*/ new Float64Array(3); // cost, axis, bin

/**
 * Bins the centroids of order[start, end) along `a` into `nb` bins: per bin its count, its
 * primitives' box and their centroids' bounds, and per primitive its bin (into `bid`, which the
 * partition then reads); keeps the cheapest SAH split.
 */
function binAxis(B: Build, start: number, end: number, a: number, lo: number, scale: number, nb: number): void {
  const order = B.order, bx = B.boxes, c = B.cent, bid = B.bid;
  const n = end - start;
  for (let i = 0; i < nb; i++) {
    BIN_N[i] = 0;
    const g = 6 * i;
    BIN_B[g] = Infinity; BIN_B[g + 1] = Infinity; BIN_B[g + 2] = Infinity;
    BIN_B[g + 3] = -Infinity; BIN_B[g + 4] = -Infinity; BIN_B[g + 5] = -Infinity;
    BIN_C[g] = Infinity; BIN_C[g + 1] = Infinity; BIN_C[g + 2] = Infinity;
    BIN_C[g + 3] = -Infinity; BIN_C[g + 4] = -Infinity; BIN_C[g + 5] = -Infinity;
  }
  const N = BIN_N, G = BIN_B, C = BIN_C;
  for (let k = start; k < end; k++) {
    const p = order[k], b = 6 * p, q = 3 * p;
    const x0 = bx[b], y0 = bx[b + 1], z0 = bx[b + 2], x1 = bx[b + 3], y1 = bx[b + 4], z1 = bx[b + 5];
    const cx = c[q], cy = c[q + 1], cz = c[q + 2];
    let i = (((a === 0 ? cx : a === 1 ? cy : cz) - lo) * scale) | 0;
    if (i >= nb) i = nb - 1;
    bid[p] = i;
    N[i]++;
    const g = 6 * i;
    if (x0 < G[g]) G[g] = x0;
    if (y0 < G[g + 1]) G[g + 1] = y0;
    if (z0 < G[g + 2]) G[g + 2] = z0;
    if (x1 > G[g + 3]) G[g + 3] = x1;
    if (y1 > G[g + 4]) G[g + 4] = y1;
    if (z1 > G[g + 5]) G[g + 5] = z1;
    if (cx < C[g]) C[g] = cx;
    if (cy < C[g + 1]) C[g + 1] = cy;
    if (cz < C[g + 2]) C[g + 2] = cz;
    if (cx > C[g + 3]) C[g + 3] = cx;
    if (cy > C[g + 4]) C[g + 4] = cy;
    if (cz > C[g + 5]) C[g + 5] = cz;
  }
  // sweep from the right: area and count of bins i … nb − 1
  let rx0 = Infinity, ry0 = Infinity, rz0 = Infinity, rx1 = -Infinity, ry1 = -Infinity, rz1 = -Infinity, rn = 0;
  let ra = 0;
  for (let i = nb - 1; i > 0; i--) {
    const m = BIN_N[i];
    if (m !== 0) { // an empty bin changes neither the union nor its area
      const g = 6 * i;
      if (BIN_B[g] < rx0) rx0 = BIN_B[g];
      if (BIN_B[g + 1] < ry0) ry0 = BIN_B[g + 1];
      if (BIN_B[g + 2] < rz0) rz0 = BIN_B[g + 2];
      if (BIN_B[g + 3] > rx1) rx1 = BIN_B[g + 3];
      if (BIN_B[g + 4] > ry1) ry1 = BIN_B[g + 4];
      if (BIN_B[g + 5] > rz1) rz1 = BIN_B[g + 5];
      rn += m;
      ra = halfArea(rx0, ry0, rz0, rx1, ry1, rz1);
    }
    RIGHT_N[i] = rn;
    RIGHT_A[i] = ra;
  }
  let lx0 = Infinity, ly0 = Infinity, lz0 = Infinity, lx1 = -Infinity, ly1 = -Infinity, lz1 = -Infinity, ln = 0;
  for (let i = 0; i < nb - 1; i++) {
    const m = BIN_N[i];
    // an empty bin moves no primitive: the same split as the bin before it
    if (m === 0) continue;
    const g = 6 * i;
    if (BIN_B[g] < lx0) lx0 = BIN_B[g];
    if (BIN_B[g + 1] < ly0) ly0 = BIN_B[g + 1];
    if (BIN_B[g + 2] < lz0) lz0 = BIN_B[g + 2];
    if (BIN_B[g + 3] > lx1) lx1 = BIN_B[g + 3];
    if (BIN_B[g + 4] > ly1) ly1 = BIN_B[g + 4];
    if (BIN_B[g + 5] > lz1) lz1 = BIN_B[g + 5];
    ln += m;
    if (ln === n) continue;
    const cost = halfArea(lx0, ly0, lz0, lx1, ly1, lz1) * ln + RIGHT_A[i + 1] * RIGHT_N[i + 1];
    if (cost < BEST[0]) { BEST[0] = cost; BEST[1] = a; BEST[2] = i + 1; }
  }
}

function buildNode(B: Build, start: number, end: number, level: number, so: number): number {
  const node = B.used++;
  if (8 * node + 8 > B.nodes.length) growNodes(B);
  const f = B.nodes, u = B.info, order = B.order, c = B.cent;
  if (level > B.depth) B.depth = level;
  const sl = boundsAt(level + 1, 0), sr = boundsAt(level + 1, 1);
  const L = LV;
  const o = 8 * node;
  f[o] = L[so]; f[o + 1] = L[so + 1]; f[o + 2] = L[so + 2]; f[o + 3] = L[so + 3]; f[o + 4] = L[so + 4]; f[o + 5] = L[so + 5];
  const n = end - start;
  const ex = L[so + 9] - L[so + 6], ey = L[so + 10] - L[so + 7], ez = L[so + 11] - L[so + 8];
  let axis = -1, split = 0, ready = false;
  if (n > 1 && (ex > 0 || ey > 0 || ez > 0)) {
    if (B.sah && n > SAH_MIN) {
      // binned SAH (Wald 2007): cost A_l·N_l + A_r·N_r against the leaf's A·(N − 1)
      BEST[0] = n <= B.leaf ? halfArea(L[so], L[so + 1], L[so + 2], L[so + 3], L[so + 4], L[so + 5]) * (n - 1) : Infinity;
      BEST[1] = -1; BEST[2] = 0;
      // fewer bins for fewer primitives: a bin is a constant cost a node, much of a small node's
      // (the bvh bench family reports the SAH cost this gives up)
      const nb = n < 64 ? 8 : n < 1024 ? 12 : BINS;
      const cx0 = L[so + 6], cy0 = L[so + 7], cz0 = L[so + 8];
      // along the longest centroid extent only (three axes cost three times the build for a
      // few percent of SAH cost; bench/bvh.ts reports both strategies' SAH cost)
      const a = ex >= ey ? (ex >= ez ? 0 : 2) : ey >= ez ? 1 : 2;
      binAxis(B, start, end, a, a === 0 ? cx0 : a === 1 ? cy0 : cz0, nb / (a === 0 ? ex : a === 1 ? ey : ez), nb);
      axis = BEST[1];
      if (axis >= 0) {
        split = partitionBins(order, B.bid, start, end, nb, BEST[2], sl, sr);
        ready = true;
      }
    } else if (n > B.leaf) {
      // centre split: the middle of the longest centroid extent
      axis = ex >= ey ? (ex >= ez ? 0 : 2) : ey >= ez ? 1 : 2;
      const mid = axis === 0 ? L[so + 6] + ex / 2 : axis === 1 ? L[so + 7] + ey / 2 : L[so + 8] + ez / 2;
      split = partitionBelow(B, axis, start, end, mid, sl, sr);
      ready = true;
    }
  }
  if (n > B.leaf && (axis < 0 || split <= start || split >= end)) {
    // equal centroids (or no split that separates them): halve the range
    axis = axis < 0 ? 0 : axis; split = start + (n >> 1);
    ready = false;
  }
  if (axis < 0 || split <= start || split >= end) {
    u[o + 6] = start; u[o + 7] = (LEAF | n) >>> 0;
    return node;
  }
  if (!ready) { nodeBounds(order, B.boxes, c, start, split, sl); nodeBounds(order, B.boxes, c, split, end, sr); }
  buildNode(B, start, split, level + 1, sl);
  const right = buildNode(B, split, end, level + 1, sr);
  // the children may have grown the node array: write through its current view
  B.info[o + 6] = right; B.info[o + 7] = axis;
  return node;
}


/**
 * Reorders order[start, end) so the primitives of the bins below `bin` (their bins in `bid`) come
 * first; the sides' boxes and centroid bounds are their bins' unions, into LV at `sl`, `sr`;
 * returns the split.
 */
function partitionBins(order: Uint32Array, bid: Uint8Array, start: number, end: number, nb: number, bin: number, sl: number, sr: number): number {
  let i = start, j = end - 1;
  while (i <= j) {
    const p = order[i];
    if (bid[p] < bin) i++;
    else { order[i] = order[j]; order[j] = p; j--; }
  }
  const L = LV;
  // each bin's box and centroid bounds are its primitives' unions
  for (let side = 0; side < 2; side++) {
    let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
    let cx0 = Infinity, cy0 = Infinity, cz0 = Infinity, cx1 = -Infinity, cy1 = -Infinity, cz1 = -Infinity;
    for (let g = side === 0 ? 0 : 6 * bin, e = side === 0 ? 6 * bin : 6 * nb; g < e; g += 6) {
      if (BIN_B[g] < x0) x0 = BIN_B[g];
      if (BIN_B[g + 1] < y0) y0 = BIN_B[g + 1];
      if (BIN_B[g + 2] < z0) z0 = BIN_B[g + 2];
      if (BIN_B[g + 3] > x1) x1 = BIN_B[g + 3];
      if (BIN_B[g + 4] > y1) y1 = BIN_B[g + 4];
      if (BIN_B[g + 5] > z1) z1 = BIN_B[g + 5];
      if (BIN_C[g] < cx0) cx0 = BIN_C[g];
      if (BIN_C[g + 1] < cy0) cy0 = BIN_C[g + 1];
      if (BIN_C[g + 2] < cz0) cz0 = BIN_C[g + 2];
      if (BIN_C[g + 3] > cx1) cx1 = BIN_C[g + 3];
      if (BIN_C[g + 4] > cy1) cy1 = BIN_C[g + 4];
      if (BIN_C[g + 5] > cz1) cz1 = BIN_C[g + 5];
    }
    const d = side === 0 ? sl : sr;
    L[d] = x0; L[d + 1] = y0; L[d + 2] = z0; L[d + 3] = x1; L[d + 4] = y1; L[d + 5] = z1;
    L[d + 6] = cx0; L[d + 7] = cy0; L[d + 8] = cz0; L[d + 9] = cx1; L[d + 10] = cy1; L[d + 11] = cz1;
  }
  return i;
}

/**
 * Reorders order[start, end) so the primitives whose centroid coordinate is below `mid` come first, then
 * sums each side's bounds into LV at `sl`, `sr` (a pass over small nodes only in an SAH build).
 */
function partitionBelow(B: Build, axis: number, start: number, end: number, mid: number, sl: number, sr: number): number {
  const order = B.order, bx = B.boxes, c = B.cent;
  let i = start, j = end - 1;
  while (i <= j) {
    const p = order[i];
    if (c[3 * p + axis] < mid) i++;
    else { order[i] = order[j]; order[j] = p; j--; }
  }
  nodeBounds(order, bx, c, start, i, sl); nodeBounds(order, bx, c, i, end, sr);
  return i;
}

function finish(B: Build): { nodes: Float32Array; depth: number } {
  return { nodes: B.nodes.slice(0, 8 * B.used), depth: B.depth };
}

/** Grows the node array by half (a tree has at most 2·count − 1 nodes; most have far fewer). */
function growNodes(B: Build): void {
  const nodes = new Float32Array(8 * Math.min(B.max, Math.ceil(1.5 * (B.nodes.length / 8)) + 1));
  nodes.set(B.nodes);
  B.nodes = nodes; B.info = uintView(nodes);
}

function newBuild(count: number, sah: boolean, leaf: number): Build {
  // room for count nodes first (leaves of about two primitives), grown on demand up to 2·count − 1
  const nodes = new Float32Array(8 * Math.max(1, count));
  const order = new Uint32Array(count);
  for (let i = 0; i < count; i++) order[i] = i;
  return {
    boxes: new Float32Array(6 * count), cent: new Float32Array(3 * count), order, bid: new Uint8Array(count), nodes, info: uintView(nodes),
    used: 0, depth: 0, max: Math.max(1, 2 * count - 1), sah, leaf,
  };
}

/** The outward-rounded float32 box of triangle `i` into `out` at `6 · j`. */
function triangleBox(out: Float32Array, j: number, P: ReadonlyNumArray, ia: number, ib: number, ic: number): void {
  let x0 = P[ia], x1 = x0, y0 = P[ia + 1], y1 = y0, z0 = P[ia + 2], z1 = z0;
  let v = P[ib];
  if (v < x0) x0 = v; if (v > x1) x1 = v;
  v = P[ib + 1]; if (v < y0) y0 = v; if (v > y1) y1 = v;
  v = P[ib + 2]; if (v < z0) z0 = v; if (v > z1) z1 = v;
  v = P[ic]; if (v < x0) x0 = v; if (v > x1) x1 = v;
  v = P[ic + 1]; if (v < y0) y0 = v; if (v > y1) y1 = v;
  v = P[ic + 2]; if (v < z0) z0 = v; if (v > z1) z1 = v;
  const o = 6 * j;
  out[o] = down32(x0); out[o + 1] = down32(y0); out[o + 2] = down32(z0);
  out[o + 3] = up32(x1); out[o + 4] = up32(y1); out[o + 5] = up32(z1);
}

function centroids(B: Build, count: number): void {
  const bx = B.boxes, c = B.cent;
  for (let i = 0; i < count; i++) {
    const o = 6 * i;
    c[3 * i] = (bx[o] + bx[o + 3]) / 2;
    c[3 * i + 1] = (bx[o + 1] + bx[o + 4]) / 2;
    c[3 * i + 2] = (bx[o + 2] + bx[o + 5]) / 2;
  }
}

/**
 * A hierarchy over the triangles of `positions` (`x, y, z` per vertex) and `indices` (three vertex
 * indices a triangle; omitted: consecutive vertex triples). Both arrays are referenced, never
 * written. `options`: `strategy` `'sah'` (binned SAH, the default) or `'center'`, `maxLeafSize`
 * (default 4); another iterable is read once into a `Float64Array`. Throws a `TypeError` for a
 * non-number, NaN or ±Infinity; a `RangeError` for a length not a multiple of 3, an index out of
 * range or not an integer, a position beyond float32's range, a bad option.
 */
// Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", IEEE RT 2007 (binning).
export function fromTriangles(
  positions: ReadonlyNumArray | Iterable<number>, indices?: ReadonlyNumArray | Iterable<number> | null, options?: BVHOptions,
): MeshBVH {
  const where = 'bvh.fromTriangles';
  const P = checkArray(where, 'positions', positions);
  if (P.length % 3 !== 0) throw new RangeError(`${where}: positions length must be a multiple of 3, got ${P.length}`);
  checkFinite(where, 'positions', P, P.length);
  const vertices = P.length / 3;
  let count = vertices / 3;
  let I: ArrayLike<unknown> | null = null;
  if (indices !== undefined && indices !== null) {
    I = checkArray(where, 'indices', indices);
    if (I.length % 3 !== 0) throw new RangeError(`${where}: indices length must be a multiple of 3, got ${I.length}`);
    const typed = ArrayBuffer.isView(I);
    // unsigned integer arrays hold integers ≥ 0: only the range is checked, and only on failure index by index
    let mx = -1;
    if (I instanceof Uint32Array || I instanceof Uint16Array || I instanceof Uint8Array) for (let i = 0; i < I.length; i++) if (I[i] > mx) mx = I[i];
    if (mx < 0 || mx >= vertices) for (let i = 0; i < I.length; i++) {
      const v = I[i];
      if ((!typed && typeof v !== 'number') || v !== v) {
        throw new TypeError(`${where}: indices[${i}] must be a number, got ${typeof v === 'number' ? v : typeof v}`);
      }
      if (!Number.isInteger(v) || (v as number) < 0 || (v as number) >= vertices) {
        throw new RangeError(`${where}: indices[${i}] must be an integer vertex index in [0, ${vertices}), got ${String(v)}`);
      }
    }
    count = I.length / 3;
  } else if (vertices % 3 !== 0) {
    throw new RangeError(`${where}: without indices, positions must hold a multiple of 3 vertices, got ${vertices}`);
  }
  const { sah, leaf } = checkOptions(where, options);
  const B = newBuild(count, sah, leaf);
  const ix = I as ReadonlyNumArray | null;
  for (let i = 0; i < count; i++) {
    const j = 3 * i;
    if (ix === null) triangleBox(B.boxes, i, P as ReadonlyNumArray, 3 * j, 3 * j + 3, 3 * j + 6);
    else triangleBox(B.boxes, i, P as ReadonlyNumArray, 3 * ix[j], 3 * ix[j + 1], 3 * ix[j + 2]);
  }
  centroids(B, count);
  if (count === 0) return new MeshBVH(emptyNodes(), B.order, 0, 0, P as ReadonlyNumArray, ix);
  buildTree(B, count);
  const { nodes, depth } = finish(B);
  return new MeshBVH(nodes, B.order, count, depth, P as ReadonlyNumArray, ix);
}

/**
 * A hierarchy over packed boxes (six numbers `minx miny minz maxx maxy maxz` each, `batch`'s
 * layout); `count` defaults to `floor(boxes.length / 6)`. The array is referenced, never written.
 * A NaN coordinate is a `TypeError` naming it, one beyond float32's range a `RangeError`; ±Infinity
 * and empty (inverted) boxes are allowed, as in `batch`; options as in {@link fromTriangles}.
 */
export function fromBoxes(boxes: ReadonlyNumArray | Iterable<number>, count?: number, options?: BVHOptions): BoxBVH {
  const where = 'bvh.fromBoxes';
  const A = checkArray(where, 'boxes', boxes);
  const n = checkCount(where, count, (A.length / 6) | 0);
  checkFinite(where, 'boxes', A, 6 * n, true);
  const { sah, leaf } = checkOptions(where, options);
  const B = newBuild(n, sah, leaf);
  boxBounds(B.boxes, A as ReadonlyNumArray, n);
  centroids(B, n);
  if (n === 0) return new BoxBVH(emptyNodes(), B.order, 0, 0, A as ReadonlyNumArray);
  buildTree(B, n);
  const { nodes, depth } = finish(B);
  return new BoxBVH(nodes, B.order, n, depth, A as ReadonlyNumArray);
}

function boxBounds(out: Float32Array, boxes: ReadonlyNumArray, n: number): void {
  for (let i = 0; i < 6 * n; i += 6) {
    // an empty (inverted) box keeps its values: no ray meets it and every frustum culls it, and a
    // node's union still contains each of its axes' intervals
    out[i] = down32(boxes[i]); out[i + 1] = down32(boxes[i + 1]); out[i + 2] = down32(boxes[i + 2]);
    out[i + 3] = up32(boxes[i + 3]); out[i + 4] = up32(boxes[i + 4]); out[i + 5] = up32(boxes[i + 5]);
  }
}

function emptyNodes(): Float32Array {
  const nodes = new Float32Array(8);
  nodes.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  const u = uintView(nodes);
  u[6] = 0; u[7] = LEAF >>> 0;
  return nodes;
}

/**
 * Reopens a tree from its plain data (a `structuredClone` of a tree, or the same arrays received
 * by a worker) without a rebuild. Checks the shape (`TypeError`/`RangeError`), not the bounds.
 */
export function fromData(data: BVHData): MeshBVH | BoxBVH {
  const where = 'bvh.fromData';
  if (data === null || typeof data !== 'object') throw new TypeError(`${where}: data must be a tree's data, got ${data === null ? 'null' : typeof data}`);
  const { nodes, order, count, depth } = data;
  if (!(nodes instanceof Float32Array) || nodes.length % 8 !== 0 || nodes.length === 0) {
    throw new TypeError(`${where}: data.nodes must be a Float32Array of 8 floats a node`);
  }
  if (!(order instanceof Uint32Array) || order.length !== count) throw new TypeError(`${where}: data.order must be a Uint32Array of data.count entries`);
  if (!Number.isInteger(depth) || depth < 0) throw new RangeError(`${where}: data.depth must be a non-negative integer, got ${String(depth)}`);
  if (data.kind === 'mesh') {
    const P = checkArray(where, 'data.positions', data.positions);
    return new MeshBVH(nodes, order, count, depth, P as ReadonlyNumArray, (data.indices ?? null) as ReadonlyNumArray | null);
  }
  if (data.kind === 'boxes') {
    const A = checkArray(where, 'data.boxes', data.boxes);
    return new BoxBVH(nodes, order, count, depth, A as ReadonlyNumArray);
  }
  throw new RangeError(`${where}: data.kind must be 'mesh' or 'boxes', got ${String(data.kind)}`);
}

// --- Refit ----------------------------------------------------------------------------------------

/**
 * New bounds after the primitives moved, same topology: leaves from their triangles (or boxes),
 * rounded outward to float32, then every inner node from its children. Given an array (positions
 * of as many vertices, or boxes of as many boxes), the tree refers to it from then on
 * (`RangeError` if its length differs or a coordinate is beyond float32, `TypeError` for NaN or an
 * infinite position). Returns `tree`.
 */
export function refit<T extends MeshBVH | BoxBVH>(tree: T, positionsOrBoxes?: ReadonlyNumArray): T {
  const mesh = tree.kind === 'mesh';
  const old = mesh ? (tree as MeshBVH).positions : (tree as BoxBVH).boxes;
  const src = positionsOrBoxes ?? old;
  if (src !== old && src.length !== old.length) {
    throw new RangeError(`bvh.refit: ${mesh ? 'positions' : 'boxes'} must have ${old.length} elements, got ${src.length}`);
  }
  const f = tree.nodes, u = tree.nodeInfo, order = tree.order, I = mesh ? (tree as MeshBVH).indices : null;
  for (let node = f.length / 8 - 1; node >= 0; node--) {
    const o = 8 * node, w = u[o + 7];
    let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
    if (w & LEAF) {
      const first = u[o + 6], last = first + (w & 0x7fffffff);
      for (let k = first; k < last; k++) {
        const p = order[k];
        if (mesh) {
          const j = 3 * p;
          for (let v = 0; v < 3; v++) {
            const b = I === null ? 3 * (j + v) : 3 * I[j + v];
            const x = src[b], y = src[b + 1], z = src[b + 2];
            if (!(x - x === 0 && y - y === 0 && z - z === 0)) throw new TypeError(`bvh.refit: positions[${b}..${b + 2}] must be finite numbers`);
            if (x < x0) x0 = x; if (x > x1) x1 = x;
            if (y < y0) y0 = y; if (y > y1) y1 = y;
            if (z < z0) z0 = z; if (z > z1) z1 = z;
          }
        } else {
          const b = 6 * p;
          const a0 = src[b], a1 = src[b + 1], a2 = src[b + 2], a3 = src[b + 3], a4 = src[b + 4], a5 = src[b + 5];
          if (a0 !== a0 || a1 !== a1 || a2 !== a2 || a3 !== a3 || a4 !== a4 || a5 !== a5) {
            throw new TypeError(`bvh.refit: boxes[${b}..${b + 5}] must be numbers, not NaN`);
          }
          if (a0 < x0) x0 = a0; if (a1 < y0) y0 = a1; if (a2 < z0) z0 = a2;
          if (a3 > x1) x1 = a3; if (a4 > y1) y1 = a4; if (a5 > z1) z1 = a5;
        }
      }
      f[o] = down32(x0); f[o + 1] = down32(y0); f[o + 2] = down32(z0);
      f[o + 3] = up32(x1); f[o + 4] = up32(y1); f[o + 5] = up32(z1);
      // a finite coordinate beyond float32's range would make an infinite node box
      if ((f[o] === -Infinity && x0 > -Infinity) || (f[o + 1] === -Infinity && y0 > -Infinity) || (f[o + 2] === -Infinity && z0 > -Infinity) ||
        (f[o + 3] === Infinity && x1 < Infinity) || (f[o + 4] === Infinity && y1 < Infinity) || (f[o + 5] === Infinity && z1 < Infinity)) {
        const what = `${mesh ? 'triangle' : 'box'} ${order[first]}…${order[last - 1]}`;
        throw new RangeError(`bvh.refit: a coordinate of ${what} is beyond the float32 range (±3.4028235e38)`);
      }
    } else {
      const l = o + 8, r = 8 * u[o + 6];
      f[o] = f[l] < f[r] ? f[l] : f[r];
      f[o + 1] = f[l + 1] < f[r + 1] ? f[l + 1] : f[r + 1];
      f[o + 2] = f[l + 2] < f[r + 2] ? f[l + 2] : f[r + 2];
      f[o + 3] = f[l + 3] > f[r + 3] ? f[l + 3] : f[r + 3];
      f[o + 4] = f[l + 4] > f[r + 4] ? f[l + 4] : f[r + 4];
      f[o + 5] = f[l + 5] > f[r + 5] ? f[l + 5] : f[r + 5];
    }
  }
  if (src !== old) {
    if (mesh) (tree as MeshBVH).positions = src;
    else (tree as BoxBVH).boxes = src;
  }
  if (!mesh) (tree as BoxBVH).unbounded = unbounded(src, tree.count);
  return tree;
}

// --- Traversal ------------------------------------------------------------------------------------

// The traversal stack of the queries that call no user code, shared and grown on demand to the
// deepest tree seen (queryRay, which calls a visitor, keeps its own heap slots). Nothing is
// allocated per query once it is large enough.
let STACK = /*@__PURE__*/ new Int32Array(256);
let STACK_T = /*@__PURE__*/ new Float64Array(256);
function reserve(n: number): number {
  if (n > STACK.length) { STACK = new Int32Array(2 * n); STACK_T = new Float64Array(2 * n); }
  return 0;
}

const VA = /*@__PURE__*/ new Float64Array(3), VB = /*@__PURE__*/ new Float64Array(3), VC = /*@__PURE__*/ new Float64Array(3);
const BARY = /*@__PURE__*/ new Float64Array(3);

// Per query: the grown-box origins (near and far plane per axis), 1/d and the t slack in RC, the
// near and far plane offsets in RO (typed arrays: a double in a module variable is boxed on write).
const RC = /*@__PURE__*/ new Float64Array(10);
const RO = /*@__PURE__*/ new Int32Array(6);

/**
 * Sets the query's slab constants for a ray against a tree whose root box is at `f[0..5]`;
 * false when the ray is outside the conditions of the margin argument (the caller goes linear).
 */
function setupRay(f: Float32Array, ray: RayLike): boolean {
  const o = ray.origin, d = ray.direction;
  const ox = o[0], oy = o[1], oz = o[2], dx = d[0], dy = d[1], dz = d[2];
  const ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy, az = dz < 0 ? -dz : dz;
  const dm = ax > ay ? (ax > az ? ax : az) : ay > az ? ay : az;
  if (!(dm >= D_SMALL && dm <= D_LARGE)) return false;
  // the scene's extent seen from the origin, and the origin's size
  let s = 0, v: number;
  v = f[0] - ox; v = v < 0 ? -v : v; if (v > s) s = v;
  v = f[3] - ox; v = v < 0 ? -v : v; if (v > s) s = v;
  v = f[1] - oy; v = v < 0 ? -v : v; if (v > s) s = v;
  v = f[4] - oy; v = v < 0 ? -v : v; if (v > s) s = v;
  v = f[2] - oz; v = v < 0 ? -v : v; if (v > s) s = v;
  v = f[5] - oz; v = v < 0 ? -v : v; if (v > s) s = v;
  v = ox < 0 ? -ox : ox; let m = v;
  v = oy < 0 ? -oy : oy; if (v > m) m = v;
  v = oz < 0 ? -oz : oz; if (v > m) m = v;
  const pad = (s + m) * MARGIN + MARGIN_FLOOR;
  if (!(pad < Infinity) || !(ray.tMax >= 0)) return false;
  const ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
  RC[0] = ix; RC[1] = iy; RC[2] = iz; RC[3] = pad / dm;
  // near plane of a grown box: min − pad (d ≥ 0) or max + pad; far plane the other
  if (ix >= 0) { RO[0] = 0; RO[3] = 3; RC[4] = ox + pad; RC[7] = ox - pad; } else { RO[0] = 3; RO[3] = 0; RC[4] = ox - pad; RC[7] = ox + pad; }
  if (iy >= 0) { RO[1] = 1; RO[4] = 4; RC[5] = oy + pad; RC[8] = oy - pad; } else { RO[1] = 4; RO[4] = 1; RC[5] = oy - pad; RC[8] = oy + pad; }
  if (iz >= 0) { RO[2] = 2; RO[5] = 5; RC[6] = oz + pad; RC[9] = oz - pad; } else { RO[2] = 5; RO[5] = 2; RC[6] = oz - pad; RC[9] = oz + pad; }
  return true;
}

/** Entry distance of the ray into node `o`'s grown box within [−slack, tLim], or Infinity. */
function enter(f: Float32Array, o: number, tLim: number): number {
  const ix = RC[0], iy = RC[1], iz = RC[2];
  let t0 = -RC[3], t1 = tLim;
  let tn = (f[o + RO[0]] - RC[4]) * ix, tf = (f[o + RO[3]] - RC[7]) * ix;
  // a NaN (0 · ∞: origin on a plane of a zero direction component) leaves the slab unbounded
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  tn = (f[o + RO[1]] - RC[5]) * iy; tf = (f[o + RO[4]] - RC[8]) * iy;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  tn = (f[o + RO[2]] - RC[6]) * iz; tf = (f[o + RO[5]] - RC[9]) * iz;
  t0 = tn > t0 ? tn : t0;
  t1 = tf < t1 ? tf : t1;
  return t0 <= t1 ? t0 : Infinity;
}

/** Triangle `i`'s vertices into VA, VB, VC. */
function load(P: ReadonlyNumArray, I: ReadonlyNumArray | null, i: number): void {
  const j = 3 * i;
  let a: number, b: number, c: number;
  if (I === null) { a = 3 * j; b = a + 3; c = a + 6; } else { a = 3 * I[j]; b = 3 * I[j + 1]; c = 3 * I[j + 2]; }
  VA[0] = P[a]; VA[1] = P[a + 1]; VA[2] = P[a + 2];
  VB[0] = P[b]; VB[1] = P[b + 1]; VB[2] = P[b + 2];
  VC[0] = P[c]; VC[1] = P[c + 1]; VC[2] = P[c + 2];
}

/** The linear loop: the definition of the answer, for rays outside the margin's conditions. */
function linear(outHit: NumArray | null, tree: MeshBVH, ray: RayLike): number {
  const P = tree.positions, I = tree.indices;
  let best = -1, tBest = Infinity, b0 = 0, b1 = 0, b2 = 0;
  for (let i = 0; i < tree.count; i++) {
    load(P, I, i);
    const t = rayTriangle(ray, VA, VB, VC, BARY);
    if (t !== Infinity && (best < 0 || t < tBest)) {
      best = i; tBest = t; b0 = BARY[0]; b1 = BARY[1]; b2 = BARY[2];
      if (outHit === null) return best;
    }
  }
  if (outHit !== null) writeHit(outHit, best, tBest, b0, b1, b2);
  return best;
}

function writeHit(outHit: NumArray, best: number, t: number, b0: number, b1: number, b2: number): void {
  outHit[0] = best;
  if (best < 0) {
    outHit[1] = Infinity;
  } else {
    outHit[1] = t; outHit[2] = b0; outHit[3] = b1; outHit[4] = b2;
  }
}

// The nearest hit so far of intersectRay and intersectRayAny: index, t, weights (a typed array, so
// no double is boxed between the traversal and the leaf function).
const HIT = /*@__PURE__*/ new Float64Array(5);

/** Tests the `count` triangles of a leaf from `order[first]`; true when the nearest hit in HIT changed. */
function leafNearest(P: ReadonlyNumArray, I: ReadonlyNumArray | null, order: Uint32Array, first: number, count: number, ray: RayLike): boolean {
  let changed = false;
  const A = VA, B = VB, C = VC, W = BARY, H = HIT;
  for (let k = first, last = first + count; k < last; k++) {
    const i = order[k], j = 3 * i;
    let a: number, b: number, c: number;
    if (I === null) { a = 3 * j; b = a + 3; c = a + 6; } else { a = 3 * I[j]; b = 3 * I[j + 1]; c = 3 * I[j + 2]; }
    A[0] = P[a]; A[1] = P[a + 1]; A[2] = P[a + 2];
    B[0] = P[b]; B[1] = P[b + 1]; B[2] = P[b + 2];
    C[0] = P[c]; C[1] = P[c + 1]; C[2] = P[c + 2];
    const t = rayTriangle(ray, A, B, C, W);
    if (t === Infinity) continue;
    const best = H[0], tBest = H[1];
    if (best < 0 || t < tBest || (t === tBest && i < best)) {
      H[0] = i; H[1] = t; H[2] = W[0]; H[3] = W[1]; H[4] = W[2];
      changed = true;
    }
  }
  return changed;
}

/**
 * The nearest triangle the ray meets: `outHit` gets `[index, t, b0, b1, b2]` (or `[-1, Infinity]`
 * with the weights untouched), as `batch.intersectRayTriangles(outHit, ray, positions, indices)`
 * writes it, bit for bit (the same `triangle.intersectRay` per triangle, ties in `t` to the lowest
 * index, `ray.tMax` respected). Returns the index or −1. Allocates nothing.
 */
export function intersectRay(outHit: NumArray, tree: MeshBVH, ray: RayLike): number {
  const f = tree.nodes;
  if (tree.count === 0) { outHit[0] = -1; outHit[1] = Infinity; return -1; }
  if (!setupRay(f, ray)) return linear(outHit, tree, ray);
  const u = tree.nodeInfo, order = tree.order, P = tree.positions, I = tree.indices, tMax = ray.tMax;
  // the slab constants of setupRay as locals (the node test below is enter(), written out)
  const nx = RO[0], ny = RO[1], nz = RO[2], fx = RO[3], fy = RO[4], fz = RO[5], ix = RC[0], iy = RC[1], iz = RC[2], slack = RC[3], behind = -slack;
  const ox0 = RC[4], oy0 = RC[5], oz0 = RC[6], ox1 = RC[7], oy1 = RC[8], oz1 = RC[9];
  const base = reserve(tree.depth + 2), S = STACK, ST = STACK_T;
  let sp = base, tLim = tMax + slack;
  HIT[0] = -1; HIT[1] = tMax;
  let node = enter(f, 0, tLim) === Infinity ? -1 : 0;
  while (node >= 0) {
    const o = 8 * node, w = u[o + 7];
    if (w & LEAF) {
      if (leafNearest(P, I, order, u[o + 6], w & 0x7fffffff, ray)) tLim = HIT[1] + slack;
      node = -1;
    } else {
      const l = node + 1, r = u[o + 6], ol = o + 8, or = 8 * r;
      // keep in sync with enter() (same operations; test/accel/bvh.test.ts compares with the linear kernel)
      let t0 = behind, t1 = tLim;
      let tn = (f[ol + nx] - ox0) * ix, tf = (f[ol + fx] - ox1) * ix;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      tn = (f[ol + ny] - oy0) * iy; tf = (f[ol + fy] - oy1) * iy;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      tn = (f[ol + nz] - oz0) * iz; tf = (f[ol + fz] - oz1) * iz;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      const tl = t0 <= t1 ? t0 : Infinity;
      t0 = behind; t1 = tLim;
      tn = (f[or + nx] - ox0) * ix; tf = (f[or + fx] - ox1) * ix;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      tn = (f[or + ny] - oy0) * iy; tf = (f[or + fy] - oy1) * iy;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      tn = (f[or + nz] - oz0) * iz; tf = (f[or + fz] - oz1) * iz;
      t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
      const tr = t0 <= t1 ? t0 : Infinity;
      if (tl !== Infinity) {
        if (tr !== Infinity) {
          // nearest child first; the other waits with its entry distance
          if (tr < tl) { S[sp] = l; ST[sp] = tl; node = r; } else { S[sp] = r; ST[sp] = tr; node = l; }
          sp++;
        } else {
          node = l;
        }
      } else {
        node = tr !== Infinity ? r : -1;
      }
    }
    // pop: a waiting node entered beyond the nearest hit (plus the slack) is skipped
    while (node < 0 && sp > base) {
      sp--;
      if (ST[sp] <= tLim) node = S[sp];
    }
  }
  const best = HIT[0];
  writeHit(outHit, best, HIT[1], HIT[2], HIT[3], HIT[4]);
  return best;
}

/**
 * Whether some triangle is hit with `t` in `[0, ray.tMax]` (shadow and occlusion rays): true
 * exactly when {@link intersectRay} (and `batch.intersectRayTriangles`) would find a hit; stops at
 * the first. Allocates nothing.
 */
export function intersectRayAny(tree: MeshBVH, ray: RayLike): boolean {
  const f = tree.nodes;
  if (tree.count === 0) return false;
  if (!setupRay(f, ray)) return linear(null, tree, ray) >= 0;
  const u = tree.nodeInfo, order = tree.order, P = tree.positions, I = tree.indices, tLim = ray.tMax + RC[3];
  const base = reserve(tree.depth + 2), S = STACK;
  let sp = base, node = enter(f, 0, tLim) === Infinity ? -1 : 0;
  while (node >= 0) {
    const o = 8 * node, w = u[o + 7];
    if (w & LEAF) {
      // a hit anywhere in the leaf ends the walk (HIT starts empty, so any hit changes it)
      HIT[0] = -1; HIT[1] = ray.tMax;
      if (leafNearest(P, I, order, u[o + 6], w & 0x7fffffff, ray)) return true;
      node = -1;
    } else {
      const l = node + 1, r = u[o + 6];
      const tl = enter(f, 8 * l, tLim), tr = enter(f, 8 * r, tLim);
      if (tl !== Infinity) {
        if (tr !== Infinity) { S[sp++] = r; }
        node = l;
      } else {
        node = tr !== Infinity ? r : -1;
      }
    }
    if (node < 0 && sp > base) node = S[--sp];
  }
  return false;
}

// The box of one primitive, for aabb.intersectRay and frustum.intersectsAABB at the leaves.
const BOX = /*@__PURE__*/ { min: new Float64Array(3), max: new Float64Array(3) };
function loadBox(boxes: ReadonlyNumArray, i: number): void {
  const b = 6 * i, lo = BOX.min, hi = BOX.max;
  lo[0] = boxes[b]; lo[1] = boxes[b + 1]; lo[2] = boxes[b + 2];
  hi[0] = boxes[b + 3]; hi[1] = boxes[b + 4]; hi[2] = boxes[b + 5];
}

// A binary min-heap of (t, entry) for queryRay: an entry ≥ 0 is a node, −1 − i is box i.
let HEAP_T = /*@__PURE__*/ new Float64Array(64);
let HEAP_V = /*@__PURE__*/ new Int32Array(64);
let HEAP_TOP = 0;

/** Adds (t, v) to the heap at `base` holding `size` entries; returns the new size. */
function heapPush(base: number, size: number, t: number, v: number): number {
  const H = HEAP_T, V = HEAP_V;
  let k = size;
  while (k > 0) {
    const p = (k - 1) >> 1;
    if (H[base + p] <= t) break;
    H[base + k] = H[base + p]; V[base + k] = V[base + p]; k = p;
  }
  H[base + k] = t; V[base + k] = v;
  return size + 1;
}

/** A node's heap key: its grown-box entry clamped to tMax as the boxes' entries are (≤ each of them). */
function nodeKey(f: Float32Array, o: number, tLim: number, tMax: number): number {
  const t = enter(f, o, tLim);
  return t === Infinity ? t : t < tMax ? t : tMax;
}

/**
 * Calls `visit(index, tEnter)` for every box that the ray enters within `[0, tMax]`, in
 * nondecreasing `tEnter` (`tEnter` as `batch.intersectRayBoxes` writes it, the same
 * `aabb.intersectRay` per box): every box that kernel reports hit is visited. `visit` may return a
 * smaller `tMax`: boxes entered beyond it are not visited (those entered at exactly it still are);
 * any other return value (none, `undefined`) keeps the walk going. A visitor may run other queries.
 */
export function queryRay(tree: BoxBVH, ray: RayLike, visit: (index: number, tEnter: number) => unknown): void {
  const f = tree.nodes, boxes = tree.boxes, order = tree.order;
  if (tree.count === 0) return;
  if (!setupRay(f, ray)) {
    // outside the margin's conditions: every box, sorted by its entry (allocates; rare rays only)
    const hits: [number, number][] = [];
    for (let i = 0; i < tree.count; i++) {
      loadBox(boxes, i);
      const t = rayBox(BOX, ray);
      if (t !== Infinity) hits.push([t, i]);
    }
    hits.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    let tm = Infinity;
    for (const [t, i] of hits) {
      if (t > tm) break;
      const r = visit(i, t);
      if (typeof r === 'number' && r < tm) tm = r;
    }
    return;
  }
  const u = tree.nodeInfo, tMax = ray.tMax, tLim = tMax + RC[3];
  // the heap's slots for this call start at HEAP_TOP (a nested call takes the slots above)
  const base = HEAP_TOP;
  let size = 0, tCut = tMax;
  const need = base + f.length / 8 + tree.count + 1;
  if (need > HEAP_T.length) {
    const t = new Float64Array(2 * need), v = new Int32Array(2 * need);
    t.set(HEAP_T); v.set(HEAP_V); HEAP_T = t; HEAP_V = v;
  }
  const t0 = nodeKey(f, 0, tLim, tMax);
  if (t0 === Infinity) return;
  HEAP_TOP = need;
  try {
    size = heapPush(base, size, t0, 0);
    while (size > 0) {
      const H = HEAP_T, V = HEAP_V;
      const t = H[base], v = V[base];
      if (t > tCut) break;
      // pop the minimum
      const lt = H[base + size - 1], lv = V[base + size - 1];
      size--;
      let k = 0;
      for (;;) {
        let c = 2 * k + 1;
        if (c >= size) break;
        if (c + 1 < size && H[base + c + 1] < H[base + c]) c++;
        if (H[base + c] >= lt) break;
        H[base + k] = H[base + c]; V[base + k] = V[base + c]; k = c;
      }
      H[base + k] = lt; V[base + k] = lv;
      if (v < 0) {
        const r = visit(-1 - v, t);
        if (typeof r === 'number' && r < tCut) tCut = r;
        // a nested query may have set the slab constants for another ray: set them back
        setupRay(f, ray);
        continue;
      }
      const o = 8 * v, w = u[o + 7];
      if (w & LEAF) {
        const first = u[o + 6], last = first + (w & 0x7fffffff);
        for (let j = first; j < last; j++) {
          const i = order[j];
          loadBox(boxes, i);
          const tb = rayBox(BOX, ray);
          if (tb !== Infinity) size = heapPush(base, size, tb, -1 - i);
        }
      } else {
        const tl = nodeKey(f, o + 8, tLim, tMax), r = u[o + 6], tr = nodeKey(f, 8 * r, tLim, tMax);
        if (tl !== Infinity) size = heapPush(base, size, tl, v + 1);
        if (tr !== Infinity) size = heapPush(base, size, tr, r);
      }
    }
  } finally {
    HEAP_TOP = base;
  }
}

/**
 * Frustum plane test of a node box against the planes in `mask` (bit q: plane q still cuts the
 * parent): −1 when it is outside one of them (with a doubled pad), else the planes that still cut
 * it (0: inside every plane).
 */
function classify(P: ArrayLike<number>, f: Float32Array, o: number, mask: number): number {
  let left = mask;
  for (let q = 0, p = 0; q < 6; q++, p += 4) {
    if (!(mask & (1 << q))) continue;
    const x = P[p], y = P[p + 1], z = P[p + 2], d = P[p + 3];
    // p-vertex (the corner furthest along the normal) and n-vertex (the nearest)
    const a = x * f[o + (x > 0 ? 3 : 0)], b = y * f[o + (y > 0 ? 4 : 1)], c = z * f[o + (z > 0 ? 5 : 2)];
    const s = a + b + c + d;
    // twice frustum.intersectsAABB's pad: a node out by this margin has every box inside it out by
    // the single pad, rounding included (the products and sums are monotone in the corner)
    if (s < 0 && s + 2.384185791015625e-7 * ((a < 0 ? -a : a) + (b < 0 ? -b : b) + (c < 0 ? -c : c) + (d < 0 ? -d : d)) < -1.6543612251060553e-24) return -1;
    // every corner of the node, hence every box's p-vertex, has s ≥ 0: no box below is culled by this plane
    const s2 = x * f[o + (x > 0 ? 0 : 3)] + y * f[o + (y > 0 ? 1 : 4)] + z * f[o + (z > 0 ? 2 : 5)] + d;
    if (s2 >= 0) left &= ~(1 << q);
  }
  return left;
}

/**
 * Frustum culling through the tree: `outMask[i]` = 1 for each kept box, 0 for culled ones, the
 * mask of `batch.cullBoxes(outMask, frustum, boxes, count)` bit for bit; returns the kept count.
 * Subtrees whose node box is outside a plane (with twice the test's pad) are culled whole, those
 * inside every plane kept whole (an empty box still culled); the rest are tested box by box with
 * `frustum.intersectsAABB`. `outMask` must hold `tree.count` entries (`RangeError`).
 */
export function cullBoxes(outMask: Uint8Array, tree: BoxBVH, frustum: FrustumLike): number {
  const n = tree.count;
  if (outMask.length < n) throw new RangeError(`bvh.cullBoxes: outMask must hold ${n} entries, got ${outMask.length}`);
  if (n === 0) return 0;
  const f = tree.nodes, u = tree.nodeInfo, order = tree.order, boxes = tree.boxes, P = frustum.data;
  const base = reserve(tree.depth + 2), S = STACK, SM = STACK_T;
  let sp = base, node = 0, mask = 63, kept = 0;
  while (node >= 0) {
    const o = 8 * node, w = u[o + 7];
    let c = classify(P, f, o, mask);
    // a box with an infinite corner can escape the rejection argument (its sums are NaN): box by box
    if (c < 0 && tree.unbounded) c = mask;
    if (c <= 0 || w & LEAF) {
      // the primitives of the subtree: from its leftmost leaf's first to its rightmost leaf's end
      let lo = node, hi = node;
      while (!(u[8 * lo + 7] & LEAF)) lo++;
      while (!(u[8 * hi + 7] & LEAF)) hi = u[8 * hi + 6];
      const first = u[8 * lo + 6], last = u[8 * hi + 6] + (u[8 * hi + 7] & 0x7fffffff);
      if (c < 0) {
        for (let k = first; k < last; k++) outMask[order[k]] = 0;
      } else if (c === 0) {
        for (let k = first; k < last; k++) {
          // the empty-box rule of frustum.intersectsAABB (keep in sync; test/accel/bvh.test.ts compares masks)
          const i = order[k], b = 6 * i;
          const m = boxes[b] > boxes[b + 3] || boxes[b + 1] > boxes[b + 4] || boxes[b + 2] > boxes[b + 5] ? 0 : 1;
          outMask[i] = m;
          kept += m;
        }
      } else {
        for (let k = first; k < last; k++) {
          const i = order[k];
          loadBox(boxes, i);
          const m = intersectsAABB(frustum, BOX) ? 1 : 0;
          outMask[i] = m;
          kept += m;
        }
      }
      if (sp > base) { sp--; node = S[sp]; mask = SM[sp]; } else node = -1;
    } else {
      S[sp] = u[o + 6]; SM[sp] = c; sp++;
      node = node + 1; mask = c;
    }
  }
  return kept;
}

// closestPoint's candidate point, query point and box margin
const Q = /*@__PURE__*/ new Float64Array(3);
const CP = /*@__PURE__*/ new Float64Array(4);

/** Distance from the query point to node `o`'s box grown by the margin (a lower bound for its triangles). */
function dist(f: Float32Array, o: number): number {
  const px = CP[0], py = CP[1], pz = CP[2], pad = CP[3];
  let dx = f[o] - pad - px, e = px - f[o + 3] - pad;
  dx = dx > e ? dx : e; dx = dx > 0 ? dx : 0;
  let dy = f[o + 1] - pad - py; e = py - f[o + 4] - pad;
  dy = dy > e ? dy : e; dy = dy > 0 ? dy : 0;
  let dz = f[o + 2] - pad - pz; e = pz - f[o + 5] - pad;
  dz = dz > e ? dz : e; dz = dz > 0 ? dz : 0;
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

/**
 * The triangle nearest to `p` within `maxDistance` (inclusive), or −1: `outHit` gets
 * `[index, x, y, z, distance]`, the point as `triangle.closestPoint` gives it for that triangle and
 * the distance `√(Δx² + Δy² + Δz²)` in double, the minimum over all triangles (ties to the lowest
 * index); untouched past `outHit[0] = −1` on a miss. Allocates nothing.
 */
// Ericson, Real-Time Collision Detection (2005) §5.1.5 per triangle; nearest-first box pruning.
export function closestPoint(outHit: NumArray, tree: MeshBVH, p: ReadonlyNumArray, maxDistance = Infinity): number {
  const f = tree.nodes, u = tree.nodeInfo, order = tree.order, P = tree.positions, I = tree.indices;
  const px = p[0], py = p[1], pz = p[2];
  let best = -1, dBest = maxDistance, bx = 0, by = 0, bz = 0;
  if (tree.count === 0 || !(px - px === 0 && py - py === 0 && pz - pz === 0) || !(maxDistance >= 0)) { outHit[0] = -1; return -1; }
  // boxes grown by the margin of the ray queries, so rounding in closestPoint never hides a triangle
  let s = 0, v: number;
  for (let k = 0; k < 3; k++) {
    const c = k === 0 ? px : k === 1 ? py : pz;
    v = f[k] - c; v = v < 0 ? -v : v; if (v > s) s = v;
    v = f[k + 3] - c; v = v < 0 ? -v : v; if (v > s) s = v;
    v = c < 0 ? -c : c; s += v;
  }
  CP[3] = s * MARGIN + MARGIN_FLOOR; CP[0] = px; CP[1] = py; CP[2] = pz;
  const base = reserve(tree.depth + 2), S = STACK, ST = STACK_T;
  let sp = base, node = dist(f, 0) <= dBest ? 0 : -1;
  while (node >= 0) {
    const o = 8 * node, w = u[o + 7];
    if (w & LEAF) {
      const first = u[o + 6], last = first + (w & 0x7fffffff);
      for (let k = first; k < last; k++) {
        const i = order[k];
        load(P, I, i);
        triangleClosestPoint(Q, p, VA, VB, VC);
        const dx = Q[0] - px, dy = Q[1] - py, dz = Q[2] - pz;
        const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (d < dBest || (d === dBest && (best < 0 || i < best))) {
          best = i; dBest = d; bx = Q[0]; by = Q[1]; bz = Q[2];
        }
      }
      node = -1;
    } else {
      const l = node + 1, r = u[o + 6];
      const dl = dist(f, 8 * l), dr = dist(f, 8 * r);
      if (dl <= dBest) {
        if (dr <= dBest) {
          if (dr < dl) { S[sp] = l; ST[sp] = dl; node = r; } else { S[sp] = r; ST[sp] = dr; node = l; }
          sp++;
        } else {
          node = l;
        }
      } else {
        node = dr <= dBest ? r : -1;
      }
    }
    while (node < 0 && sp > base) {
      sp--;
      if (ST[sp] <= dBest) node = S[sp];
    }
  }
  outHit[0] = best;
  if (best >= 0) { outHit[1] = bx; outHit[2] = by; outHit[3] = bz; outHit[4] = dBest; }
  return best;
}
