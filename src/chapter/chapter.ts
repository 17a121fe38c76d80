/**
 * The chapter's functions ("Chapter 2: Mathematics and Transforms") under the chapter's own names
 * and argument orders, each a thin wrapper over raymath's core modules.
 *
 * Boundary conventions — what the chapter passes and returns, converted here and only here:
 * - vectors and points are plain 3-element arrays; results are new `number[]`s;
 * - matrices are the chapter's nested row arrays, `m[row][col]` (4×4, translation in the last
 *   column); raymath's `Mat4` is column-major with the translation in `[12..14]`. Every matrix
 *   argument is read with `m[row][col]` and every matrix result is returned as nested rows;
 * - quaternions are the chapter's `(w, x, y, z)`; raymath's `Quat` is `[x, y, z, w]`;
 * - angles are in degrees, as in the chapter's `rotateZ` and `rotateAroundAxis`.
 *
 * Arithmetic is the core's, in double: vectors are read as given, matrices and quaternions are
 * copied into `Float64Array` scratch, and results go to plain arrays, so nothing is rounded to
 * float32 on the way (results differ from exact arithmetic by double rounding only, e.g.
 * `rotateZ([1, 0, 0], 90)` is `[6.1e-17, 1, 0]` because cos(π/2) is not 0 in double). They allocate
 * their results, as the chapter's functions do; the allocation-free forms are the core functions
 * each one names.
 *
 * Where the chapter's code is wrong, the wrapper follows the chapter's stated intent and the fix is
 * named in its doc comment; docs/chapter.md lists every erratum.
 *
 * @module raymath/chapter
 */
import type { ReadonlyNumArray } from '../core/scalar.js';
import { toRadians } from '../core/scalar.js';
import * as vec3 from '../core/vec3.js';
import * as mat4 from '../core/mat4.js';
import * as quat from '../core/quat.js';
import * as coords from '../core/coords.js';
import * as ray from '../geometry/ray.js';
import * as aabb from '../geometry/aabb.js';
import * as obb from '../geometry/obb.js';
import * as normals from '../geometry/meshnormals.js';
import { AnimatedTransform } from '../motion/animate.js';

/** A 4×4 matrix as the chapter writes it: four rows of four numbers, `m[row][col]`. */
export type RowMatrix = ReadonlyArray<ReadonlyNumArray>;

/** A quaternion in the chapter's order `(w, x, y, z)`. */
export type QuaternionWXYZ = ReadonlyNumArray;

/** The chapter's ray: an origin point and a direction vector. */
export interface ChapterRay {
  /** The start point `[x, y, z]`. */
  origin: ReadonlyNumArray;
  /** The direction `[x, y, z]` (any length). */
  direction: ReadonlyNumArray;
}

/** The chapter's axis-aligned box: minimum and maximum corners. */
export interface ChapterAABB {
  /** The minimum corner `[x, y, z]`. */
  min: ReadonlyNumArray;
  /** The maximum corner `[x, y, z]`. */
  max: ReadonlyNumArray;
}

/** A ray the chapter's functions return: new plain arrays (a type alias, so it reads as a plain record). */
export type ChapterRayResult = {
  /** The start point `[x, y, z]`. */
  origin: number[];
  /** The direction `[x, y, z]`. */
  direction: number[];
};

/** A box the chapter's functions return: new plain arrays. */
export type ChapterAABBResult = {
  /** The minimum corner `[x, y, z]`. */
  min: number[];
  /** The maximum corner `[x, y, z]`. */
  max: number[];
};

/**
 * The chapter's oriented box: centre, half-extents along the box's own axes, and a 3×3 rotation
 * matrix as nested rows (`world = R · local`, so the box's axes are the columns of `R`). The
 * chapter's examples leave the rotation out; a missing one is the identity.
 */
export interface ChapterOBB {
  /** The centre `[x, y, z]`. */
  center: ReadonlyNumArray;
  /** Half the size along each of the box's own axes. */
  halfExtents: ReadonlyNumArray;
  /** The 3×3 rotation as nested rows (columns are the box's axes); the identity when missing. */
  rotationMatrix?: ReadonlyArray<ReadonlyNumArray>;
}

// Scratch, created once: raymath's column-major forms of the chapter's arguments, in double.
const M = /*@__PURE__*/ new Float64Array(16);
const N = /*@__PURE__*/ new Float64Array(16);
const P = /*@__PURE__*/ new Float64Array(16);
const Q1 = /*@__PURE__*/ new Float64Array(4);
const Q2 = /*@__PURE__*/ new Float64Array(4);
const Q3 = /*@__PURE__*/ new Float64Array(4);
const A3 = /*@__PURE__*/ new Float64Array(3);

/** Reads the chapter's nested rows into a column-major Mat4: `out[4·col + row] = rows[row][col]`. */
function fromRows(out: Float64Array, rows: RowMatrix): Float64Array {
  for (let r = 0; r < 4; r++) {
    const row = rows[r];
    for (let c = 0; c < 4; c++) out[4 * c + r] = row[c];
  }
  return out;
}

/** A column-major Mat4 as the chapter's nested rows. */
function toRows(m: ReadonlyNumArray): number[][] {
  return [
    [m[0], m[4], m[8], m[12]],
    [m[1], m[5], m[9], m[13]],
    [m[2], m[6], m[10], m[14]],
    [m[3], m[7], m[11], m[15]],
  ];
}

/** `(w, x, y, z)` → raymath's `[x, y, z, w]`. */
function fromWXYZ(out: Float64Array, q: QuaternionWXYZ): Float64Array {
  out[0] = q[1]; out[1] = q[2]; out[2] = q[3]; out[3] = q[0];
  return out;
}

/** raymath's `[x, y, z, w]` → `(w, x, y, z)`. */
function toWXYZ(q: ReadonlyNumArray): number[] {
  return [q[3], q[0], q[1], q[2]];
}

function vec(): number[] {
  return [0, 0, 0];
}

// --- Coordinate systems and vectors ------------------------------------------------------------

/**
 * Chapter §"Handedness" and §"Cross Production": `a × b`, the same formula in right- and
 * left-handed systems. Wraps `vec3.cross`.
 *
 * Fixes: the chapter's "left-handed cross product" example flips an input (`[-0, -1, 0]`, "flipping
 * Y" under a comment saying Z) and so computes `a × (−b) = −(a × b)`. Handedness does not change
 * the formula; it changes how the result is drawn: under a reflection `S`, `S(a) × S(b) = −S(a × b)`.
 */
export function crossProduct(a: ReadonlyNumArray, b: ReadonlyNumArray): number[] {
  return vec3.cross(vec(), a, b);
}

/** Chapter §"Dot Product": `a · b = |a||b| cos θ`. Wraps `vec3.dot`. */
export function dotProduct(a: ReadonlyNumArray, b: ReadonlyNumArray): number {
  return vec3.dot(a, b);
}

/**
 * Chapter §"Normalization": `v / |v|`. Wraps `vec3.normalize`.
 *
 * Fixes: the zero vector returns `[0, 0, 0]` (the chapter's divides by 0 and returns NaN). The
 * extracted `Math.sqrt(v[0]**v[1]**v[2]**2)` is `Math.sqrt(v[0]**2 + v[1]**2 + v[2]**2)`.
 */
export function normalize(v: ReadonlyNumArray): number[] {
  return vec3.normalize(vec(), v);
}

/**
 * Chapter §"Coordinate System from a Vector": an orthonormal set `{v1, v2, v3}` from the unit vector
 * `v1`, by the chapter's own method, kept for comparison: `v2 = (−y, x, 0)` when `|x| > 0.001`, else
 * `(0, −z, y)`, normalized; `v3 = v1 × v2`; `v1` is returned as given (a copy). Assumes `v1` unit
 * (else `v3` is not unit); the zero vector gives `v2 = v3 = [0, 0, 0]`. The robust method is
 * `vec3.orthonormalBasis` (Duff et al. 2017). Erratum 17, docs/chapter.md.
 */
export function constructCoordinateSystem(v1: ReadonlyNumArray): {
  /** `v1` normalized. */
  v1: number[];
  /** A unit vector perpendicular to `v1`. */
  v2: number[];
  /** `v1 × v2`. */
  v3: number[];
} {
  const x = v1[0], y = v1[1], z = v1[2];
  const v2 = Math.abs(x) > 0.001 ? [-y, x, 0] : [0, -z, y];
  vec3.normalize(v2, v2);
  const v3 = vec3.cross(vec(), v1, v2);
  return { v1: [x, y, z], v2, v3 };
}

/**
 * Chapter §"Common Operations" (of points): the Euclidean distance
 * `√((x₂−x₁)² + (y₂−y₁)² + (z₂−z₁)²)`. Wraps `vec3.distance`.
 */
export function distance(p1: ReadonlyNumArray, p2: ReadonlyNumArray): number {
  return vec3.distance(p1, p2);
}

/**
 * Chapter §"Transformations and Coordinate System Handedness": a point converted between right-
 * and left-handed coordinates by negating z, `(x, y, −z)`. Wraps `coords.switchHandednessPoint`.
 * Vectors convert the same way; normals and matrices have their own functions in `raymath/coords`.
 */
export function switchHandedness(point: ReadonlyNumArray): number[] {
  return coords.switchHandednessPoint(vec(), point);
}

// --- Normals -----------------------------------------------------------------------------------

/**
 * Chapter §"Normals": the unit normal `normalize((p2 − p1) × (p3 − p1))` of a triangle
 * (counter-clockwise = front, right-hand rule). Wraps `vec3.triangleNormal`.
 *
 * Fixes: a degenerate triangle (repeated or collinear points) returns `[0, 0, 0]`, not NaN.
 */
export function calculateNormal(p1: ReadonlyNumArray, p2: ReadonlyNumArray, p3: ReadonlyNumArray): number[] {
  return vec3.triangleNormal(vec(), p1, p2, p3);
}

/**
 * Chapter §"Normals", smooth surfaces ("normals can be averaged from the normals of the
 * surrounding polygons"): per-vertex normals of an indexed triangle mesh. Wraps
 * `normals.vertexNormals`; `positions` is packed `x, y, z` per vertex, `indices` three per triangle.
 *
 * Fixes: the chapter's plain average depends on how faces are cut into triangles (19.5° off at a
 * cube corner whose face is split in two through that corner); the default `'angle'` weighting does not.
 */
export function calculateVertexNormals(
  positions: ReadonlyNumArray,
  indices: ReadonlyNumArray,
  weighting: normals.NormalWeighting = 'angle',
): number[] {
  const out: number[] = new Array<number>(positions.length - (positions.length % 3)).fill(0);
  return normals.vertexNormals(out, positions, indices, weighting);
}

// --- Rays --------------------------------------------------------------------------------------

/** Chapter §"Rays": the point `R(t) = O + t·D`. Wraps `ray.at`. */
export function pointOnRay(r: ChapterRay, t: number): number[] {
  return ray.at(vec(), { origin: r.origin, direction: r.direction, tMax: Infinity }, t);
}

/**
 * Chapter §"Ray Differentials": the chapter's `Ray.createDifferentials(deltaX, deltaY)` as a function,
 * the neighbouring rays `rayX`, `rayY` with origins offset by `deltaX` and `deltaY` along world X and
 * Y and the primary ray's direction. Wraps `ray.offsetOriginDifferentials`. An orthographic
 * footprint; `ray.generateRayDifferential` is the pinhole form. Erratum 5, docs/chapter.md.
 */
export function createDifferentials(
  r: ChapterRay,
  deltaX: number,
  deltaY: number,
): {
  /** The ray one step along x. */
  rayX: ChapterRayResult;
  /** The ray one step along y. */
  rayY: ChapterRayResult;
} {
  const rayX = { origin: vec(), direction: vec(), tMax: Infinity };
  const rayY = { origin: vec(), direction: vec(), tMax: Infinity };
  ray.offsetOriginDifferentials(rayX, rayY, { origin: r.origin, direction: r.direction, tMax: Infinity }, deltaX, deltaY);
  return {
    rayX: { origin: rayX.origin, direction: rayX.direction },
    rayY: { origin: rayY.origin, direction: rayY.direction },
  };
}

// --- Bounding boxes ----------------------------------------------------------------------------

/**
 * Chapter §"Axis-Aligned Bounding Boxes", `AABB.intersects(other)`: true when the closed boxes
 * share a point (touching faces count). Wraps `aabb.intersects`; an empty box (min > max)
 * intersects nothing.
 */
export function aabbIntersects(a: ChapterAABB, b: ChapterAABB): boolean {
  return aabb.intersects(a, b);
}

// Column-major 3×3 scratch for the OBB rotations.
const RA = /*@__PURE__*/ new Float64Array(9);
const RB = /*@__PURE__*/ new Float64Array(9);

function rotationFromRows(out: Float64Array, rows: ReadonlyArray<ReadonlyNumArray> | undefined): Float64Array {
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[3 * c + r] = rows === undefined ? (r === c ? 1 : 0) : rows[r][c];
  return out;
}

/**
 * Chapter §"Oriented Bounding Boxes (OBBs)", `OBB.intersects(other)`: true when the two boxes
 * overlap. Wraps `obb.intersects`, the full 15-axis separating-axis test.
 *
 * Fixes: the chapter's version tests only this box's three axes (and leaves `getAxes`,
 * `projectOntoAxis` and `overlap` unwritten), so it reports overlap for boxes that only the other
 * box's axes or an edge-edge axis separate. Assumes orthonormal rotation matrices.
 */
export function obbIntersects(a: ChapterOBB, b: ChapterOBB): boolean {
  return obb.intersects(
    { center: a.center, halfExtents: a.halfExtents, rotation: rotationFromRows(RA, a.rotationMatrix) },
    { center: b.center, halfExtents: b.halfExtents, rotation: rotationFromRows(RB, b.rotationMatrix) },
  );
}

// --- Homogeneous coordinates and transforms ---------------------------------------------------

/** Chapter §"Homogeneous Coordinates": `(x, y, z) → (x, y, z, w)`, `w = 1` for a point. */
export function toHomogeneous(point: ReadonlyNumArray, w = 1): number[] {
  return [point[0], point[1], point[2], w];
}

/**
 * Chapter §"Homogeneous Coordinates": `(x, y, z, w) → (x/w, y/w, z/w)`, continuous in `w`: `w = 0`
 * (either sign) gives the point at infinity in the direction of `(x, y, z)`, each nonzero component
 * ±Infinity with its sign and zero components 0 (`vec3.transformPoint`'s rule). Never NaN for
 * finite input.
 * @param h homogeneous coordinates `[x, y, z, w]`
 * @returns the Cartesian point `[x, y, z]`
 */
export function fromHomogeneous(h: ReadonlyNumArray): number[] {
  return vec3.divideByW([0, 0, 0], h[0], h[1], h[2], h[3]);
}

/** Chapter §"Identity Transformation": the 4×4 identity as nested rows. Wraps `mat4.identity`. */
export function identityMatrix(): number[][] {
  return toRows(mat4.identity(M));
}

/** Chapter §"Translations": the matrix `T` with `(tx, ty, tz)` in its last column. Wraps `mat4.fromTranslation`. */
export function translationMatrix(tx: number, ty: number, tz: number): number[][] {
  A3[0] = tx; A3[1] = ty; A3[2] = tz;
  return toRows(mat4.fromTranslation(M, A3));
}

/** Chapter §"Scaling": the matrix `S = diag(sx, sy, sz, 1)`. Wraps `mat4.fromScaling`. */
export function scalingMatrix(sx: number, sy: number, sz: number): number[][] {
  A3[0] = sx; A3[1] = sy; A3[2] = sz;
  return toRows(mat4.fromScaling(M, A3));
}

/** Chapter §"Euler Rotations": `R_x(θ)`, θ in degrees. Wraps `mat4.fromRotationX`. */
export function rotationMatrixX(angle: number): number[][] {
  return toRows(mat4.fromRotationX(M, toRadians(angle)));
}

/** Chapter §"Euler Rotations": `R_y(θ)`, θ in degrees. Wraps `mat4.fromRotationY`. */
export function rotationMatrixY(angle: number): number[][] {
  return toRows(mat4.fromRotationY(M, toRadians(angle)));
}

/**
 * Chapter §"Euler Rotations": `R_z(θ)`, θ in degrees. Wraps `mat4.fromRotationZ`. The chapter's
 * composition example multiplies by a `rotationMatrixZ` it never defines; this is it.
 */
export function rotationMatrixZ(angle: number): number[][] {
  return toRows(mat4.fromRotationZ(M, toRadians(angle)));
}

/**
 * Chapter §"Euler Rotations": `R = R_z(θz) · R_y(θy) · R_x(θx)` (x applied first), angles in
 * degrees. Wraps `mat4.fromEuler` with order `'zyx'`.
 */
export function eulerRotationMatrix(thetaX: number, thetaY: number, thetaZ: number): number[][] {
  return toRows(mat4.fromEuler(M, toRadians(thetaX), toRadians(thetaY), toRadians(thetaZ), 'zyx'));
}

/** The point `(x, y, z, 1)` through the column-major `m`, divided by w. */
function pointThrough(m: ReadonlyNumArray, point: ReadonlyNumArray): number[] {
  return vec3.transformPoint(vec(), point, m);
}

/**
 * Chapter §"Translations", `translate(point, tx, ty, tz)`: `T · (x, y, z, 1)`. Composes
 * `mat4.fromTranslation` and `vec3.transformPoint`.
 */
export function translate(point: ReadonlyNumArray, tx: number, ty: number, tz: number): number[] {
  A3[0] = tx; A3[1] = ty; A3[2] = tz;
  return pointThrough(mat4.fromTranslation(M, A3), point);
}

/**
 * Chapter §"Scaling", `scale(point, sx, sy, sz)`: `S · (x, y, z, 1)`. Composes `mat4.fromScaling`
 * and `vec3.transformPoint`.
 */
export function scale(point: ReadonlyNumArray, sx: number, sy: number, sz: number): number[] {
  A3[0] = sx; A3[1] = sy; A3[2] = sz;
  return pointThrough(mat4.fromScaling(M, A3), point);
}

/** Chapter §"Euler Rotations": `R_x(θ) · p`, θ in degrees (counter-clockwise looking down −x). */
export function rotateX(point: ReadonlyNumArray, angle: number): number[] {
  return pointThrough(mat4.fromRotationX(M, toRadians(angle)), point);
}

/** Chapter §"Euler Rotations": `R_y(θ) · p`, θ in degrees. */
export function rotateY(point: ReadonlyNumArray, angle: number): number[] {
  return pointThrough(mat4.fromRotationY(M, toRadians(angle)), point);
}

/**
 * Chapter §"Euler Rotations", `rotateZ(point, angle)`: `R_z(θ) · p`, θ in degrees. Composes
 * `mat4.fromRotationZ` and `vec3.transformPoint`. `rotateZ([1, 0, 0], 90)` is
 * `[6.1e-17, 1, 0]`: cos(π/2) in double is not 0.
 */
export function rotateZ(point: ReadonlyNumArray, angle: number): number[] {
  return pointThrough(mat4.fromRotationZ(M, toRadians(angle)), point);
}

/**
 * Chapter §"Rotation around an Arbitrary Axis", `rotateAroundAxis(point, axis, angle)`: Rodrigues'
 * rotation `R = I + sin θ K + (1 − cos θ) K²` applied to the point, θ in degrees. Composes
 * `mat4.fromAxisAngle` and `vec3.transformPoint`.
 *
 * The chapter requires a unit axis; `mat4.fromAxisAngle` normalizes it, so any non-zero axis
 * works. A zero axis gives the identity (the point unchanged).
 */
export function rotateAroundAxis(point: ReadonlyNumArray, axis: ReadonlyNumArray, angle: number): number[] {
  return pointThrough(mat4.fromAxisAngle(M, axis, toRadians(angle)), point);
}

/**
 * Chapter §"Rotation around an Arbitrary Axis": Rodrigues' matrix `R = I + sin θ K + (1 − cos θ) K²`
 * for the axis `u` (normalized by the core; a zero axis gives the identity), θ in degrees, as
 * nested rows. Wraps `mat4.fromAxisAngle`, which takes `1 − cos θ` as `2 sin²(θ/2)` so small angles
 * keep their accuracy.
 */
export function rotationMatrixAroundAxis(axis: ReadonlyNumArray, angle: number): number[][] {
  return toRows(mat4.fromAxisAngle(M, axis, toRadians(angle)));
}

/**
 * Chapter §"Look-At Transformation", `lookAt(eye, target, up)`: the view matrix with rows `r, u', −f`
 * and translations `−r·E, −u'·E, f·E` (`f` the unit forward vector, `r = f × up` normalized,
 * `u' = r × f`), as nested rows. Wraps `mat4.lookAt`, whose degenerate rules replace the chapter's
 * NaN rows (`up` parallel to the view, `eye == target`). Erratum 7, docs/chapter.md.
 */
export function lookAt(eye: ReadonlyNumArray, target: ReadonlyNumArray, up: ReadonlyNumArray): number[][] {
  return toRows(mat4.lookAt(M, eye, target, up));
}

// --- Applying transformations ----------------------------------------------------------------

/**
 * Chapter §"Applying Transformations: Points": `P' = T · (x, y, z, 1)`, returned as Cartesian
 * `(x'/w', y'/w', z'/w')`. Wraps `vec3.transformPoint`; `matrix` is nested rows.
 *
 * Fixes: the chapter drops `w'` without dividing, which is right only for affine matrices (last row
 * `0 0 0 1`); a perspective matrix needs the division. A point that maps to `w' = 0` (on the eye
 * plane of a perspective matrix) is at infinity; see `vec3.transformPoint` for what it returns.
 */
export function applyTransformationToPoint(point: ReadonlyNumArray, matrix: RowMatrix): number[] {
  return pointThrough(fromRows(M, matrix), point);
}

/**
 * Chapter §"Applying Transformations: Vectors": `V' = T · (x, y, z, 0)`: the upper 3×3 only,
 * translation ignored. Wraps `vec3.transformVector`; `matrix` is nested rows.
 */
export function applyTransformationToVector(vector: ReadonlyNumArray, matrix: RowMatrix): number[] {
  return vec3.transformVector(vec(), vector, fromRows(M, matrix));
}

/**
 * Chapter §"Applying Transformations: Normals": `N' = (T⁻¹)ᵀ · N` on the upper 3×3, returned unit
 * length. Wraps `vec3.transformNormal`; `matrix` is nested rows.
 *
 * Fixes: the chapter leaves `inverse` unwritten ("...."), so its code cannot run, and does not
 * renormalize (a scaled normal comes out the wrong length). See `vec3.transformNormal` for
 * singular matrices (a scale with a zero factor has no inverse).
 */
export function applyTransformationToNormal(normal: ReadonlyNumArray, matrix: RowMatrix): number[] {
  return vec3.transformNormal(vec(), normal, fromRows(M, matrix));
}

/**
 * Chapter §"Applying Transformations: Rays": the origin as a point, the direction as a vector.
 * Wraps `ray.transform`; `matrix` is nested rows. The direction is not renormalized, so `t`
 * keeps its meaning across the transform.
 */
export function applyTransformationToRay(r: ChapterRay, matrix: RowMatrix): ChapterRayResult {
  const out = { origin: vec(), direction: vec(), tMax: Infinity };
  ray.transform(out, { origin: r.origin, direction: r.direction, tMax: Infinity }, fromRows(M, matrix));
  return { origin: out.origin, direction: out.direction };
}

/**
 * Chapter §"Applying Transformations: Bounding Boxes" (and §"Animating Bounding Boxes"): the
 * smallest box around the transformed box. Wraps `aabb.transform`: for affine matrices Arvo's
 * centre/extent form, equal to the chapter's 8 transformed corners and cheaper; for projective
 * ones the 8 corners divided by w (the chapter's `applyTransformationToPoint` forgets the division).
 * An empty box stays empty.
 */
export function applyTransformationToAABB(box: ChapterAABB, matrix: RowMatrix): ChapterAABBResult {
  const out = { min: vec(), max: vec() };
  return aabb.transform(out, box, fromRows(M, matrix));
}

/**
 * Chapter §"Composition of Transformations", `multiplyMatrices(A, B)`: the product `A · B`
 * (apply `B` first), nested rows in and out. Wraps `mat4.multiply`.
 */
export function multiplyMatrices(A: RowMatrix, B: RowMatrix): number[][] {
  return toRows(mat4.multiply(P, fromRows(M, A), fromRows(N, B)));
}

/**
 * The chapter's auxiliary `inverse(matrix)` (§"Applying Transformations: Normals"), which it leaves
 * unwritten: the inverse of a 4×4 as nested rows, or `null` when the matrix is singular or
 * numerically singular. Wraps `mat4.invert`.
 */
export function inverse(matrix: RowMatrix): number[][] | null {
  return mat4.invert(P, fromRows(M, matrix)) === null ? null : toRows(P);
}

/** The chapter's auxiliary `transpose(matrix)`: nested rows in and out. Wraps `mat4.transpose`. */
export function transpose(matrix: RowMatrix): number[][] {
  return toRows(mat4.transpose(P, fromRows(M, matrix)));
}

// --- Quaternions -----------------------------------------------------------------------------

/**
 * Chapter §"Quaternion Multiplication", `quaternionMultiply(q1, q2)`: the Hamilton product
 * `q1 · q2` (apply `q2` first), `(w, x, y, z)` in and out. Wraps `quat.multiply`.
 */
export function quaternionMultiply(q1: QuaternionWXYZ, q2: QuaternionWXYZ): number[] {
  return toWXYZ(quat.multiply(Q3, fromWXYZ(Q1, q1), fromWXYZ(Q2, q2)));
}

/**
 * Chapter §"Quaternions", `inverseQuaternion(q)`: `q⁻¹ = conj(q) / |q|²`, `(w, x, y, z)`.
 * Wraps `quat.invert`. (The chapter's comment "the conjugate normalized" would be `conj(q)/|q|`,
 * the inverse only for unit `q`.) The zero quaternion has no inverse; see `quat.invert`.
 */
export function inverseQuaternion(q: QuaternionWXYZ): number[] {
  return toWXYZ(quat.invert(Q3, fromWXYZ(Q1, q)));
}

/**
 * Chapter §"Quaternion Rotation", `rotateVectorByQuaternion(v, q)`: `v' = q · (0, v) · q⁻¹`, `q` as
 * `(w, x, y, z)`, for any non-zero `q`: `q` is normalized first (`quat.normalize`), then rotated by
 * `quat.rotateVec3`. The chapter's example quaternion is not unit. Erratum 12, docs/chapter.md.
 */
export function rotateVectorByQuaternion(v: ReadonlyNumArray, q: QuaternionWXYZ): number[] {
  quat.normalize(Q1, fromWXYZ(Q1, q));
  return quat.rotateVec3(vec(), Q1, v);
}

/**
 * Chapter §"Quaternion Interpolation (Slerp)", `slerp(q1, q2, t)`: the shortest-path spherical
 * interpolation between two rotations, `(w, x, y, z)` in and out, `t` in `[0, 1]`. Both inputs are
 * normalized first, then `quat.slerp` interpolates, accurate at every angle; the result is unit.
 * Errata 14 and 15, docs/chapter.md.
 */
export function slerp(q1: QuaternionWXYZ, q2: QuaternionWXYZ, t: number): number[] {
  quat.normalize(Q1, fromWXYZ(Q1, q1));
  quat.normalize(Q2, fromWXYZ(Q2, q2));
  return toWXYZ(quat.slerp(Q3, Q1, Q2, t));
}

// --- Animating bounding boxes ----------------------------------------------------------------

/**
 * Chapter §"Animating Bounding Boxes": a box that contains `box` at every moment while its object's
 * transform moves from `startMatrix` (t = 0) to `endMatrix` (t = 1), both nested rows. Wraps
 * `AnimatedTransform.motionBounds`. Keys must be affine `T · R · S` (RangeError otherwise; a shear is
 * dropped). With a rounding pad of 2^-20 relative, so for equal keys it contains
 * `applyTransformationToAABB(box, startMatrix)` and exceeds it by at most that pad. Erratum 16.
 */
export function animateAABB(box: ChapterAABB, startMatrix: RowMatrix, endMatrix: RowMatrix): ChapterAABBResult {
  const motion = new AnimatedTransform(fromRows(M, startMatrix), 0, fromRows(N, endMatrix), 1);
  return motion.motionBounds({ min: vec(), max: vec() }, box);
}
