/**
 * Normals of indexed triangle meshes: one flat normal per triangle, and smooth per-vertex normals
 * weighted by corner angle (the default) or by triangle area.
 *
 * Meshes are packed: `positions` holds x, y, z per vertex, `indices` three vertex indices per
 * triangle (counter-clockwise = front face, so normals follow the right-hand rule). Arithmetic is
 * in double; results are rounded once on store. No per-element objects are created.
 *
 * Looking for how to transform a single normal? That lives with the matrices: `vec3.transformNormal`
 * (one normal by a 4×4's inverse transpose, normalized), `mat4.normalMatrix` (the 3×3 normal matrix
 * of a 4×4, a `Mat3`), `mat3` (multiply, invert, transpose), and `batch.transformNormals` (packed
 * normals by one matrix).
 *
 * @module raymath/normals
 */
import type { NumArray, ReadonlyNumArray } from '../core/scalar.js';

/** How a face's normal is weighted at each of its corners in {@link vertexNormals}. */
export type NormalWeighting = 'angle' | 'area';

// Per-vertex sums in double, so that a vertex shared by many faces is rounded once, and so that
// `out` may be the positions array itself. Grows to the largest mesh seen; never shrinks.
let accumulator: Float64Array = /*@__PURE__*/ new Float64Array(0);

/**
 * Throws a RangeError naming `where` unless every index of the whole triangles is an integer in
 * `[0, vertexCount)`: one pass over the indices before any work, so a bad mesh never spreads NaN
 * or drops a triangle silently.
 */
function checkIndices(where: string, indices: ReadonlyNumArray, n: number, vertexCount: number): void {
  for (let i = 0; i < n; i++) {
    const v = indices[i];
    // `v >>> 0 !== v` is true for NaN, negative, non-integer and non-number entries
    if (v >>> 0 !== v || v >= vertexCount) {
      throw new RangeError(`${where}: indices[${i}] must be an integer vertex index in [0, ${vertexCount}), got ${String(v)}`);
    }
  }
}

function accumulatorFor(length: number): Float64Array {
  if (accumulator.length < length) accumulator = new Float64Array(length);
  return accumulator;
}

/**
 * Unit normal of every triangle, packed: `out[3t..3t+2]` = `normalize((p1 − p0) × (p2 − p0))`.
 * Every index must be an integer in `[0, positions.length / 3)` (RangeError otherwise, checked before
 * any work); a trailing partial triangle is ignored. `out` holds `indices.length` numbers and must
 * not overlap `positions`. A degenerate triangle (zero area in double) gets the zero vector, never NaN.
 * @param positions packed vertex positions
 * @param indices three vertex indices per triangle
 * @returns `out`
 */
export function triangleNormals<T extends NumArray>(out: T, positions: ReadonlyNumArray, indices: ReadonlyNumArray): T {
  const n = indices.length - (indices.length % 3);
  checkIndices('normals.triangleNormals', indices, n, Math.floor(positions.length / 3));
  // the triangle read and its cross product: keep in sync with meshnormals.ts:accumulateByArea
  // (and the same three lines of accumulateByAngle; one loop each, so V8 keeps them in registers);
  // checked bit for bit by test/geometry/meshnormals.test.ts "triangleNormals and area-weighted vertexNormals agree bit for bit"
  for (let i = 0; i < n; i += 3) {
    const a = 3 * indices[i], b = 3 * indices[i + 1], c = 3 * indices[i + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const e1x = positions[b] - ax, e1y = positions[b + 1] - ay, e1z = positions[b + 2] - az;
    const e2x = positions[c] - ax, e2y = positions[c + 1] - ay, e2z = positions[c + 2] - az;
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
    const inv = len > 0 ? 1 / len : 0;
    out[i] = nx * inv;
    out[i + 1] = ny * inv;
    out[i + 2] = nz * inv;
  }
  return out;
}

/**
 * Smooth per-vertex normals of an indexed mesh: at each vertex the normalized sum of its triangles'
 * normals, weighted by corner angle (`'angle'`, default; Thürmer & Wüthrich 1998, independent of the
 * triangulation) or by area (`'area'`, cheaper). `out` holds `positions.length` numbers and may be
 * `positions`. Indices as {@link triangleNormals} (RangeError). A vertex with no non-degenerate
 * triangle, or whose normals cancel, gets the zero vector; never NaN. Weighting: docs/normals.md.
 * @param weighting `'angle'` (default) or `'area'`; anything else is a RangeError
 * @returns `out`
 */
export function vertexNormals<T extends NumArray>(
  out: T,
  positions: ReadonlyNumArray,
  indices: ReadonlyNumArray,
  weighting: NormalWeighting = 'angle',
): T {
  const vertexFloats = positions.length - (positions.length % 3);
  const n = indices.length - (indices.length % 3);
  if (weighting !== 'angle' && weighting !== 'area') {
    throw new RangeError(`normals.vertexNormals: weighting must be 'angle' or 'area', got ${String(weighting)}`);
  }
  checkIndices('normals.vertexNormals', indices, n, vertexFloats / 3);
  const acc = accumulatorFor(vertexFloats);
  acc.fill(0, 0, vertexFloats);
  if (weighting === 'area') accumulateByArea(acc, positions, indices, n);
  else accumulateByAngle(acc, positions, indices, n);
  for (let i = 0; i < vertexFloats; i += 3) {
    const x = acc[i], y = acc[i + 1], z = acc[i + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    const inv = len > 0 ? 1 / len : 0;
    out[i] = x * inv;
    out[i + 1] = y * inv;
    out[i + 2] = z * inv;
  }
  return out;
}

// keep in sync with meshnormals.ts:triangleNormals (the triangle read and its cross product); checked
// bit for bit by test/geometry/meshnormals.test.ts "triangleNormals and area-weighted vertexNormals agree bit for bit"
function accumulateByArea(acc: Float64Array, positions: ReadonlyNumArray, indices: ReadonlyNumArray, n: number): void {
  for (let i = 0; i < n; i += 3) {
    const a = 3 * indices[i], b = 3 * indices[i + 1], c = 3 * indices[i + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const e1x = positions[b] - ax, e1y = positions[b + 1] - ay, e1z = positions[b + 2] - az;
    const e2x = positions[c] - ax, e2y = positions[c + 1] - ay, e2z = positions[c + 2] - az;
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    acc[a] += nx; acc[a + 1] += ny; acc[a + 2] += nz;
    acc[b] += nx; acc[b + 1] += ny; acc[b + 2] += nz;
    acc[c] += nx; acc[c + 1] += ny; acc[c + 2] += nz;
  }
}

// With e01 = p1 − p0, e02 = p2 − p0, e12 = p2 − p1, every corner shares |e01 × e02| (twice the
// area) as the sine part; the cosine parts are d0 = e01·e02, d1 = −e01·e12, d2 = e02·e12.
// Its triangle read and cross product are triangleNormals' (keep in sync with
// meshnormals.ts:triangleNormals); the weights differ, so only the oracle tests check this copy.
function accumulateByAngle(acc: Float64Array, positions: ReadonlyNumArray, indices: ReadonlyNumArray, n: number): void {
  for (let i = 0; i < n; i += 3) {
    const a = 3 * indices[i], b = 3 * indices[i + 1], c = 3 * indices[i + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const bx = positions[b], by = positions[b + 1], bz = positions[b + 2];
    const cx = positions[c], cy = positions[c + 1], cz = positions[c + 2];
    const e1x = bx - ax, e1y = by - ay, e1z = bz - az;
    const e2x = cx - ax, e2y = cy - ay, e2z = cz - az;
    const e3x = cx - bx, e3y = cy - by, e3z = cz - bz;
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (!(len > 0)) continue;
    const inv = 1 / len;
    const d0 = e1x * e2x + e1y * e2y + e1z * e2z;
    const d1 = -(e1x * e3x + e1y * e3y + e1z * e3z);
    const d2 = e2x * e3x + e2y * e3y + e2z * e3z;
    // The corner with the smallest d faces the longest edge (|e12|² = d1 + d2, and so on), so its
    // angle is the largest, at least π/3: π minus the other two loses nothing and saves an atan2.
    let w0: number, w1: number, w2: number;
    if (d0 <= d1 && d0 <= d2) {
      w1 = Math.atan2(len, d1);
      w2 = Math.atan2(len, d2);
      w0 = Math.PI - w1 - w2;
    } else if (d1 <= d2) {
      w0 = Math.atan2(len, d0);
      w2 = Math.atan2(len, d2);
      w1 = Math.PI - w0 - w2;
    } else {
      w0 = Math.atan2(len, d0);
      w1 = Math.atan2(len, d1);
      w2 = Math.PI - w0 - w1;
    }
    w0 *= inv; w1 *= inv; w2 *= inv;
    acc[a] += nx * w0; acc[a + 1] += ny * w0; acc[a + 2] += nz * w0;
    acc[b] += nx * w1; acc[b + 1] += ny * w1; acc[b + 2] += nz * w1;
    acc[c] += nx * w2; acc[c + 1] += ny * w2; acc[c + 2] += nz * w2;
  }
}
