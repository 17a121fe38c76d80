/**
 * The `batch` kernels as WebAssembly SIMD: the same names, arguments and results, bit for bit,
 * computed two elements at a time in f64x2 lanes (double arithmetic, one rounding to float32 on
 * store, as in `batch`). The SIMD path runs when a call's element arrays are views allocated from
 * one {@link SimdArena} (made by {@link createArena}); any other array, an engine without
 * WebAssembly SIMD, or a batch of fewer than 128 elements runs the JS kernels of `batch`, with the
 * same results. Arrays that overlap other than exactly in place (`out === input`) take the JS path.
 * The matrix and the ray are small: any array-likes.
 *
 * Which kernels run in SIMD: `transformPoints` (affine and projective), `transformVectors`,
 * `transformNormals`, `transformBoxes` with an affine matrix (a box with an infinite or NaN side,
 * or a bound too close to a float32 for the fast rounding, goes to the JS cold path of
 * `aabb.transform` for that box alone; a projective matrix runs the
 * whole call in JS), `intersectRayBoxes` (distances into a `Float64Array` from `arena.allocF64`),
 * `cullBoxes` (the mask a `Uint8Array` from `arena.allocU8`).
 *
 * The module's bytes ship inline and compile synchronously on the first {@link createArena};
 * each arena is one instance on its own fixed-size memory, so its views never detach.
 * Counts: as in `batch`, `count` defaults to the whole elements every array holds and must be an
 * integer in `[0, that]` (`RangeError`).
 *
 * @module raymath/simd
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';
import { checkCount } from '../core/validate.js';
import { available } from './count.js';
import type { RayLike } from '../geometry/ray.js';
import { RAY_FAR_PAD } from '../geometry/aabb.js';
import { CULL_PAD, CULL_PAD_FLOOR } from '../geometry/frustum.js';
import type { FrustumLike } from '../geometry/frustum.js';
import { AFFINE_SUM_ERROR, BOX_IN, F32_STEP, FLOAT32_TINY, boundAffineTight, boundUnbounded } from '../geometry/boxbound.js';
import * as batch from './batch.js';
import { SIMD_MODULE_BASE64 } from './simd-module.js';
import { simdSwitch } from './simd-switch.js';

// (module (func (result v128) (f64x2.pmin (v128.const f64x2 0 0) (v128.const f64x2 0 0))))
const PROBE = [
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 43, 1, 41, 0, 253, 12, 0, 0, 0, 0, 0, 0,
  0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 253, 12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 253, 246, 1, 11,
];

/** True when this engine validates a module using f64x2 (WebAssembly SIMD); false, never a throw, otherwise. */
function probe(): boolean {
  try {
    return typeof WebAssembly === 'object' && WebAssembly.validate(new Uint8Array(PROBE));
  } catch {
    return false;
  }
}

/** Whether this engine runs WebAssembly SIMD (`WebAssembly.validate` on a tiny v128 module). */
export const supported: boolean = /* @__PURE__ */ probe();

/** Bytes at the start of an arena's memory that the kernels use as scratch (see simd.wat). */
const SCRATCH = 1024;
/** Where in the scratch doubles the box rounding's constants go (simd.wat: bytes 960..983). */
const ROUNDING_AT = 120;
/** Allocations start on 16-byte boundaries (4 float32 elements). */
const ALIGN = 16;
const PAGE = 65536;
/** The largest 32-bit memory, in pages. */
const MAX_PAGES = 65536;

interface Exports {
  transformPoints(points: number, out: number, n: number): void;
  transformVectors(vectors: number, out: number, n: number): void;
  transformNormals(normals: number, out: number, n: number): void;
  transformBoxes(boxes: number, out: number, n: number): number;
  intersectRayBoxes(boxes: number, outT: number, n: number): number;
  cullBoxes(boxes: number, outMask: number, n: number): number;
}

/** One arena's instance: its kernels, its scratch doubles and a float32 view of all its memory. */
interface Instance {
  k: Exports;
  scratch: Float64Array;
  heap: Float32Array;
  /** The matrix of the running `transformBoxes` call, for the cold paths. */
  m: ReadonlyNumArray | undefined;
}

const instances = new WeakMap<ArrayBufferLike, Instance>();
let compiled: WebAssembly.Module | undefined;

/** The module of simd-module.ts, compiled synchronously once and cached. */
function compile(): WebAssembly.Module {
  if (compiled === undefined) {
    const text = atob(SIMD_MODULE_BASE64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
    compiled = new WebAssembly.Module(bytes);
  }
  return compiled;
}

/**
 * A new instance on a fixed memory of at least `bytes` bytes (whole pages, never grown), its cold-path
 * imports bound and its rounding constants written; registered in `instances` by its buffer.
 */
function instantiate(bytes: number): WebAssembly.Memory {
  const pages = Math.max(1, Math.ceil(bytes / PAGE));
  const memory = new WebAssembly.Memory({ initial: pages, maximum: pages });
  const heap = new Float32Array(memory.buffer);
  const state: Instance = { k: undefined as unknown as Exports, scratch: new Float64Array(memory.buffer, 0, SCRATCH / 8), heap, m: undefined };
  // the JS cold path of transformBoxes for one box with an infinite or NaN side, as in batch
  const unbounded = (from: number, to: number): void => {
    const i = from >> 2, o = to >> 2;
    for (let k = 0; k < 6; k++) BOX_IN[k] = heap[i + k];
    boundUnbounded(heap, o, heap, o + 3, state.m as ReadonlyNumArray, true, true);
  };
  // the JS cold path of transformBoxes for one box with a bound the fast rounding leaves undecided, as in batch
  const tight = (from: number, to: number): void => {
    const i = from >> 2, o = to >> 2;
    for (let k = 0; k < 6; k++) BOX_IN[k] = heap[i + k];
    boundAffineTight(heap, o, heap, o + 3, state.m as ReadonlyNumArray);
  };
  state.k = new WebAssembly.Instance(compile(), { env: { memory, unbounded, tight } }).exports as unknown as Exports;
  // transformBoxes's rounding reads boxbound.ts's constants from here (the rule stays there)
  state.scratch[ROUNDING_AT] = AFFINE_SUM_ERROR;
  state.scratch[ROUNDING_AT + 1] = F32_STEP;
  state.scratch[ROUNDING_AT + 2] = FLOAT32_TINY;
  instances.set(memory.buffer, state);
  return memory;
}

/**
 * A fixed block of memory handing out the arrays the SIMD path runs on. Its views never detach
 * (the memory never grows) and are never freed: allocate once, reuse.
 */
export interface SimdArena {
  /** Float32 elements reserved at creation, alignment included. */
  readonly capacity: number;
  /** Float32 elements handed out so far, alignment included. */
  readonly used: number;
  /**
   * A zeroed `Float32Array` of `length` elements. Each allocation starts on a 16-byte boundary;
   * the padding counts against the capacity. Throws `RangeError` when the arena cannot hold it.
   */
  alloc(length: number): Float32Array;
  /** A zeroed `Float64Array` of `length` elements (2 float32 elements of capacity each), e.g. hit distances; `RangeError` as {@link alloc}. */
  allocF64(length: number): Float64Array;
  /**
   * A zeroed `Uint8Array` of `length` bytes (a quarter float32 element of capacity each, rounded up to
   * 16 bytes), e.g. a culling mask; `RangeError` as {@link alloc}.
   */
  allocU8(length: number): Uint8Array;
}

class Arena implements SimdArena {
  used = 0;
  readonly capacity: number;
  private readonly memory: WebAssembly.Memory | undefined;

  constructor(capacity: number) {
    this.capacity = capacity;
    this.memory = supported && simdSwitch.enabled ? instantiate(SCRATCH + 4 * capacity) : undefined;
  }

  /** Reserves `length` elements of `size` bytes, 16-byte aligned: their byte offset; `RangeError` when bad or too many. */
  private take(where: string, length: number, size: number): number {
    if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
      throw new RangeError(`${where}: length must be a non-negative integer, got ${String(length)}`);
    }
    const elements = Math.ceil((length * size) / ALIGN) * (ALIGN / 4);
    if (elements > this.capacity - this.used) {
      throw new RangeError(`${where}: the arena holds ${this.capacity - this.used} more float32 elements (alignment included), ${elements} asked`);
    }
    const at = SCRATCH + 4 * this.used;
    this.used += elements;
    return at;
  }

  alloc(length: number): Float32Array {
    const at = this.take('simd arena.alloc', length, 4);
    return this.memory === undefined ? new Float32Array(length) : new Float32Array(this.memory.buffer, at, length);
  }

  allocF64(length: number): Float64Array {
    const at = this.take('simd arena.allocF64', length, 8);
    return this.memory === undefined ? new Float64Array(length) : new Float64Array(this.memory.buffer, at, length);
  }

  allocU8(length: number): Uint8Array {
    const at = this.take('simd arena.allocU8', length, 1);
    return this.memory === undefined ? new Uint8Array(length) : new Uint8Array(this.memory.buffer, at, length);
  }
}

/**
 * A new arena of `capacity` float32 elements (alignment included), reserved once: the memory is
 * created at its final size. Without SIMD (see {@link supported}) the arena keeps the same
 * accounting and hands out ordinary arrays, which the kernels run in JS.
 * @param capacity float32 elements; an integer in `[0, (2³² − 1024) / 4]`, else `RangeError`
 */
export function createArena(capacity: number): SimdArena {
  if (typeof capacity !== 'number' || !Number.isInteger(capacity) || capacity < 0 || SCRATCH + 4 * capacity > MAX_PAGES * PAGE) {
    throw new RangeError(`simd.createArena: capacity must be an integer in [0, ${(MAX_PAGES * PAGE - SCRATCH) / 4}], got ${String(capacity)}`);
  }
  return new Arena(capacity);
}

/**
 * The instance whose memory holds both element arrays, when the call can run there: SIMD on,
 * enough elements, both views past the scratch area, and either the same view (in place) or
 * disjoint byte ranges. `undefined` sends the call to the JS kernel.
 */
function placed(out: ArrayBufferView, outBytes: number, input: ArrayBufferView, inBytes: number, n: number): Instance | undefined {
  if (n < simdSwitch.minCount || !simdSwitch.enabled || out.buffer !== input.buffer) return undefined;
  const s = instances.get(input.buffer);
  if (s === undefined) return undefined;
  const a = input.byteOffset, b = out.byteOffset;
  if (a < SCRATCH || b < SCRATCH) return undefined;
  if (a !== b && a < b + outBytes && b < a + inBytes) return undefined;
  simdSwitch.calls++;
  return s;
}

/** Writes `m[0..15]` as doubles to the instance's scratch, where the kernels read the matrix. */
function loadMatrix(s: Instance, m: ReadonlyNumArray): void {
  const f = s.scratch;
  for (let k = 0; k < 16; k++) f[k] = m[k];
}

/**
 * As `batch.transformPoints`, bit for bit (the divide by `w`, the `w = 0` rule); SIMD for affine and
 * projective `m` when `points` and `out` are `Float32Array`s of one arena. Returns `out`.
 */
export function transformPoints<T extends NumArray>(out: T, points: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = checkCount('simd.transformPoints', count, available(points.length, out.length, 3));
  const s = out instanceof Float32Array && points instanceof Float32Array ? placed(out, 12 * n, points, 12 * n, n) : undefined;
  if (s === undefined) return batch.transformPoints(out, points, m, n);
  loadMatrix(s, m);
  s.k.transformPoints((points as Float32Array).byteOffset, (out as unknown as Float32Array).byteOffset, n);
  return out;
}

/** As `batch.transformVectors`, bit for bit (`m`'s upper 3×3); SIMD when both arrays are of one arena. Returns `out`. */
export function transformVectors<T extends NumArray>(out: T, vectors: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = checkCount('simd.transformVectors', count, available(vectors.length, out.length, 3));
  const s = out instanceof Float32Array && vectors instanceof Float32Array ? placed(out, 12 * n, vectors, 12 * n, n) : undefined;
  if (s === undefined) return batch.transformVectors(out, vectors, m, n);
  loadMatrix(s, m);
  s.k.transformVectors((vectors as Float32Array).byteOffset, (out as unknown as Float32Array).byteOffset, n);
  return out;
}

/**
 * As `batch.transformNormals`, bit for bit (inverse transpose by cofactors, normalized); SIMD when both
 * arrays are of one arena. Returns `out`.
 */
export function transformNormals<T extends NumArray>(out: T, normals: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = checkCount('simd.transformNormals', count, available(normals.length, out.length, 3));
  const s = out instanceof Float32Array && normals instanceof Float32Array ? placed(out, 12 * n, normals, 12 * n, n) : undefined;
  if (s === undefined) return batch.transformNormals(out, normals, m, n);
  loadMatrix(s, m);
  s.k.transformNormals((normals as Float32Array).byteOffset, (out as unknown as Float32Array).byteOffset, n);
  return out;
}

/**
 * As `batch.transformBoxes`, bit for bit: the tightest float32 box of each image (docs/box-bounds.md).
 * SIMD for an affine `m`; a box with an infinite or NaN side, or with a bound the fast rounding
 * leaves undecided, takes the JS cold path for that box; a projective `m` runs the whole call in
 * JS. Returns `out`.
 */
export function transformBoxes<T extends NumArray>(out: T, boxes: ReadonlyNumArray, m: ReadonlyNumArray, count?: number): T {
  const n = checkCount('simd.transformBoxes', count, available(boxes.length, out.length, 6));
  const s = out instanceof Float32Array && boxes instanceof Float32Array ? placed(out, 24 * n, boxes, 24 * n, n) : undefined;
  if (s === undefined) return batch.transformBoxes(out, boxes, m, n);
  loadMatrix(s, m);
  s.m = m;
  const done = s.k.transformBoxes((boxes as Float32Array).byteOffset, (out as unknown as Float32Array).byteOffset, n);
  s.m = undefined;
  return done < 0 ? batch.transformBoxes(out, boxes, m, n) : out;
}

/**
 * As `batch.intersectRayBoxes`, bit for bit: `outT[i]` the entry distance into box `i` in
 * `[0, ray.tMax]` or `Infinity` (the far pad on `tMax` too, the distance clamped to `tMax`); returns the
 * number of hits. SIMD when `boxes` is an arena `Float32Array` and `outT` a `Float64Array` of the same
 * arena.
 */
export function intersectRayBoxes(outT: NumArray, ray: RayLike, boxes: ReadonlyNumArray, count?: number): number {
  const n = checkCount('simd.intersectRayBoxes', count, available(boxes.length, 6 * outT.length, 6));
  const s = outT instanceof Float64Array && boxes instanceof Float32Array ? placed(outT, 8 * n, boxes, 24 * n, n) : undefined;
  if (s === undefined) return batch.intersectRayBoxes(outT, ray, boxes, n);
  const f = s.scratch, o = ray.origin, d = ray.direction;
  f[0] = o[0]; f[1] = o[1]; f[2] = o[2];
  f[3] = d[0]; f[4] = d[1]; f[5] = d[2];
  f[6] = ray.tMax;
  f[8] = RAY_FAR_PAD;
  return s.k.intersectRayBoxes((boxes as Float32Array).byteOffset, (outT as Float64Array).byteOffset, n);
}

/**
 * As `batch.cullBoxes`, bit for bit (the padded p-vertex test of `frustum.intersectsAABB`): `outMask[i] = 1`
 * when box `i` may meet the frustum, `0` when it is provably outside; returns how many are kept.
 * SIMD when `boxes` is an arena `Float32Array` and `outMask` a `Uint8Array` of the same arena.
 */
export function cullBoxes(outMask: Uint8Array, frustum: FrustumLike, boxes: ReadonlyNumArray, count?: number): number {
  // the limit of batch.cullBoxes: keep in sync with src/kernels/batch.ts:cullBoxes; test/kernels/simd.test.ts
  // "counts as batch.cullBoxes: the least of whole boxes and mask bytes …" compares them
  const whole = (boxes.length / 6) | 0;
  const n = checkCount('simd.cullBoxes', count, whole < outMask.length ? whole : outMask.length);
  const s = outMask instanceof Uint8Array && boxes instanceof Float32Array ? placed(outMask, n, boxes, 24 * n, n) : undefined;
  if (s === undefined) return batch.cullBoxes(outMask, frustum, boxes, n);
  const f = s.scratch, P = frustum.data;
  for (let k = 0; k < 24; k++) f[k] = P[k];
  f[24] = CULL_PAD;
  f[25] = CULL_PAD_FLOOR;
  return s.k.cullBoxes((boxes as Float32Array).byteOffset, outMask.byteOffset, n);
}
