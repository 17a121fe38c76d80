/**
 * Packed data: 10^4 points through a 4×4 (raymath batch vs per-element loops of gl-matrix and
 * three) and the vertex normals of a 10^5-triangle mesh (raymath vs three's computeVertexNormals).
 * Error of the batch transform: float32 ulps of the point's magnitude, against the exact transform.
 */
import { do_not_optimize } from 'mitata';
import { vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import * as rb from '../src/kernels/batch.js';
import * as rn from '../src/geometry/meshnormals.js';
import * as ra from '../src/geometry/aabb.js';
import { Rng } from '../oracle/rng.js';
import { ulpErrorOfMagnitude } from '../oracle/ulp.js';
import { transformPointExact } from '../oracle/vec3.js';
import { randomAffine, randomProjective } from '../oracle/box.js';
import { uvSphere } from '../oracle/normals.js';
import type { SpeedCase } from './harness.js';
import { Errors, type Accuracy, type AccuracyOptions } from './stats.js';
import type { Family } from './family.js';

const BATCH = 'batch transform of 10^4 points';
export const POINTS = 10_000;

/** Boxes in the batch box-transform case. */
export const BOXES = 10_000;

const tmp = new Float32Array(3);
const abox = { min: new Float32Array(3), max: new Float32Array(3) };

/** The per-element idiom for packed boxes: aabb.transform on views copied in and out. */
function aabbLoop(out: Float32Array, boxes: Float32Array, m: Float32Array): void {
  const lo = abox.min, hi = abox.max;
  for (let i = 0; i < boxes.length; i += 6) {
    lo[0] = boxes[i]; lo[1] = boxes[i + 1]; lo[2] = boxes[i + 2]; hi[0] = boxes[i + 3]; hi[1] = boxes[i + 4]; hi[2] = boxes[i + 5];
    ra.transform(abox, abox, m);
    out[i] = lo[0]; out[i + 1] = lo[1]; out[i + 2] = lo[2]; out[i + 3] = hi[0]; out[i + 4] = hi[1]; out[i + 5] = hi[2];
  }
}

/** three's idiom: Box3.set from the packed corners, applyMatrix4, copy out. */
function box3Loop(out: Float32Array, boxes: Float32Array, m: any, b: any): void {
  for (let i = 0; i < boxes.length; i += 6) {
    b.min.fromArray(boxes, i); b.max.fromArray(boxes, i + 3);
    b.applyMatrix4(m);
    b.min.toArray(out, i); b.max.toArray(out, i + 3);
  }
}
const tvec = /*@__PURE__*/ new THREE.Vector3();

/** gl-matrix's idiom for packed data: copy each point into a vec3, transformMat4, copy back. */
export function glMatrixLoop(out: Float32Array, points: Float32Array, m: Float32Array): Float32Array {
  for (let i = 0; i < points.length; i += 3) {
    tmp[0] = points[i]; tmp[1] = points[i + 1]; tmp[2] = points[i + 2];
    glVec3.transformMat4(tmp, tmp, m);
    out[i] = tmp[0]; out[i + 1] = tmp[1]; out[i + 2] = tmp[2];
  }
  return out;
}

/** three's idiom (as BufferAttribute.applyMatrix4): fromArray, applyMatrix4, toArray per vector. */
export function threeLoop(out: Float32Array, points: Float32Array, m: any): Float32Array {
  for (let i = 0; i < points.length; i += 3) tvec.fromArray(points, i).applyMatrix4(m).toArray(out, i);
  return out;
}

function speed(): SpeedCase[] {
  const rng = new Rng(81);
  const pts = new Float32Array(3 * POINTS);
  for (let i = 0; i < pts.length; i++) pts[i] = rng.range(-10, 10);
  const m = randomAffine(rng), tm = new THREE.Matrix4().fromArray(m);
  const out = new Float32Array(3 * POINTS);
  const mesh = uvSphere(250, 201);
  const normals = new Float32Array(mesh.positions.length);
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
  geo.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
  geo.computeVertexNormals(); // allocates its normal attribute once; later calls reuse it
  const triangles = mesh.indices.length / 3;
  const boxes = new Float32Array(6 * BOXES), boxesOut = new Float32Array(6 * BOXES);
  for (let i = 0; i < boxes.length; i += 6) {
    for (let k = 0; k < 3; k++) {
      const c = rng.range(-10, 10), e = rng.range(0, 2);
      boxes[i + k] = c - e; boxes[i + 3 + k] = c + e;
    }
  }
  const tbox = new THREE.Box3();
  return [
    { op: 'batch.transformBoxes', method: 'transformBoxes', lib: 'raymath', calls: 1, note: `${BOXES} boxes, affine`,
      fn: () => { rb.transformBoxes(boxesOut, boxes, m); do_not_optimize(boxesOut); } },
    { op: 'batch.transformBoxes', method: 'aabb.transform loop', lib: 'raymath', calls: 1,
      fn: () => { aabbLoop(boxesOut, boxes, m); do_not_optimize(boxesOut); } },
    { op: 'batch.transformBoxes', method: 'Box3.applyMatrix4 loop', lib: 'three', calls: 1,
      fn: () => { box3Loop(boxesOut, boxes, tm, tbox); do_not_optimize(boxesOut); } },
    { op: 'batch.transformPoints', method: 'transformPoints', lib: 'raymath', calls: 1, note: `${POINTS} points`,
      fn: () => { rb.transformPoints(out, pts, m); do_not_optimize(out); } },
    { op: 'batch.transformPoints', method: 'vec3.transformMat4 loop', lib: 'gl-matrix', calls: 1,
      fn: () => { glMatrixLoop(out, pts, m); do_not_optimize(out); } },
    { op: 'batch.transformPoints', method: 'Vector3.applyMatrix4 loop', lib: 'three', calls: 1, fn: () => { threeLoop(out, pts, tm); do_not_optimize(out); } },
    { op: 'vertexNormals', method: "vertexNormals 'angle'", lib: 'raymath', calls: 1, note: `${triangles} triangles`,
      fn: () => { rn.vertexNormals(normals, mesh.positions, mesh.indices); do_not_optimize(normals); } },
    { op: 'vertexNormals', method: "vertexNormals 'area'", lib: 'raymath', calls: 1,
      fn: () => { rn.vertexNormals(normals, mesh.positions, mesh.indices, 'area'); do_not_optimize(normals); } },
    { op: 'vertexNormals', method: 'BufferGeometry.computeVertexNormals', lib: 'three', calls: 1, note: 'area weighting',
      fn: () => { geo.computeVertexNormals(); do_not_optimize(geo); } },
  ];
}

type BatchT = (out: Float32Array, pts: Float32Array, m: Float32Array) => Float32Array;
const tm = /*@__PURE__*/ new THREE.Matrix4();
const methods: [string, string, string, BatchT][] = [
  ['raymath batch.transformPoints', 'raymath', 'transformPoints', (o, p, m) => rb.transformPoints(o, p, m)],
  ['gl-matrix transformMat4 loop', 'gl-matrix', 'vec3.transformMat4 loop', (o, p, m) => glMatrixLoop(o, p, m)],
  ['three applyMatrix4 loop', 'three', 'Vector3.applyMatrix4 loop', (o, p, m) => threeLoop(o, p, tm.fromArray(m))],
];

function accuracy(opts: AccuracyOptions): Accuracy[] {
  const rng = new Rng(opts.seed + 9);
  const rows: Accuracy[] = [];
  const count = Math.min(POINTS, opts.n);
  const sets: [string, () => Float32Array, (i: number) => number][] = [
    ['random affine', () => randomAffine(rng), () => rng.range(-10, 10)],
    ['projective (perspective · view)', () => randomProjective(rng), () => rng.range(-10, 10)],
    ['huge coordinates (1e30)', () => randomAffine(rng), () => rng.logMagnitude(25, 30)],
  ];
  for (const [regime, mat, coord] of sets) {
    const m = mat();
    const pts = new Float32Array(3 * count);
    for (let i = 0; i < pts.length; i++) pts[i] = coord(i);
    const want: (number[] | null)[] = [];
    for (let i = 0; i < count; i++) want.push(transformPointExact(pts.subarray(3 * i, 3 * i + 3), m));
    for (const [method, lib, , f] of methods) {
      const out = f(new Float32Array(3 * count), pts, m);
      const e = new Errors();
      for (let i = 0; i < count; i++) {
        const w = want[i];
        if (w === null) continue; // w = 0 exactly: no finite answer
        e.add(ulpErrorOfMagnitude(out.subarray(3 * i, 3 * i + 3), w));
      }
      rows.push(e.summary(BATCH, method, lib, regime, 'float32 ulps of the point magnitude'));
    }
  }
  return rows;
}

export const batchFamily: Family = {
  name: 'batch',
  speed,
  accuracy,
  chart: methods.map(([method, lib, m]) => ({ family: BATCH, method, time: { op: 'batch.transformPoints', lib: lib as any, method: m } })),
};
