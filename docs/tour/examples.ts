/**
 * Every worked example of "Chapter 2: Mathematics and Transforms", run through raymath.
 *
 * Each entry holds the chapter's call, what the chapter says it outputs (verbatim), the numbers of
 * that statement, our call, the right answer derived by hand (never by the library), and the
 * verdict we claim. `evaluate` measures the verdict from the numbers, so the tour (`npm run tour`)
 * and test/tour.test.ts cannot drift from what the library really returns.
 *
 * A second group reruns the places where the chapter's own method fails, with the chapter's code
 * reproduced below (its operators restored) next to raymath's fix.
 */
import * as chapter from '../../src/chapter/chapter.js';
import * as quat from '../../src/core/quat.js';
import * as rays from '../../src/geometry/ray.js';
import * as vec3 from '../../src/core/vec3.js';
import { TOUR, formatNumber } from '../../bench/format.js';

export type Verdict = 'agrees' | 'agrees (within float32 rounding)' | 'chapter is wrong' | 'no stated output';

/** A result: numbers, booleans, arrays of them, or plain objects of them. */
export type Value = number | boolean | null | ArrayLike<number> | readonly Value[] | { readonly [key: string]: Value };

export interface Example {
  /** Short unique name. */
  id: string;
  /** The chapter section it comes from. */
  section: string;
  /** The chapter's call (or equation), operators restored. */
  call: string;
  /** What the chapter says the result is, verbatim, or what it says instead. */
  chapterSays: string;
  /** The numbers `chapterSays` states, when it states any. */
  chapterValue?: Value;
  /** The chapter's own code on the same input (for the places where it fails). */
  chapterCode?: () => Value;
  /** The raymath call that runs. */
  oursCall: string;
  ours: () => Value;
  /** The right answer, derived by hand, independent of the library. Defaults to `chapterValue`. */
  correct?: Value;
  /** A property the right answer must have, when no single value is the answer; returns a problem or null. */
  check?: (v: Value) => string | null;
  /** The verdict we claim; `evaluate` must measure the same. */
  verdict: Verdict;
  /** Why the chapter is wrong, what a result with no stated output means, or a note. */
  why?: string;
  /** Further evidence lines for the tour. */
  more?: () => string[];
}

// ---------------------------------------------------------------------------------------------
// The chapter's own code, reproduced with its operators restored, for the failure cases.

type V3 = number[];
type Rows = number[][];

function chNormalize(v: ArrayLike<number>): V3 {
  const length = Math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2);
  return [v[0] / length, v[1] / length, v[2] / length];
}
function chCross(v1: ArrayLike<number>, v2: ArrayLike<number>): V3 {
  return [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
}
function chDot(v1: ArrayLike<number>, v2: ArrayLike<number>): number {
  return v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2];
}
function chLookAt(eye: V3, target: V3, up: V3): Rows {
  const F = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
  const f = chNormalize(F);
  const R = chCross(f, up);
  const r = chNormalize(R);
  const U = chCross(r, f);
  return [
    [r[0], r[1], r[2], -chDot(r, eye)],
    [U[0], U[1], U[2], -chDot(U, eye)],
    [-f[0], -f[1], -f[2], chDot(f, eye)],
    [0, 0, 0, 1],
  ];
}
function chApply(v: V3, matrix: Rows): V3 {
  const transformed: number[] = [];
  for (let i = 0; i < 4; i++) {
    transformed[i] = 0;
    for (let j = 0; j < 4; j++) transformed[i] += matrix[i][j] * v[j];
  }
  return transformed.slice(0, 3);
}
function chApplyTransformationToPoint(point: V3, matrix: Rows): V3 {
  return chApply([point[0], point[1], point[2], 1], matrix);
}
function chApplyTransformationToVector(vector: V3, matrix: Rows): V3 {
  return chApply([vector[0], vector[1], vector[2], 0], matrix);
}
function chTranspose(matrix: Rows): Rows {
  const result: Rows = [];
  for (let i = 0; i < 4; i++) {
    result[i] = [];
    for (let j = 0; j < 4; j++) result[i][j] = matrix[j][i];
  }
  return result;
}
/** The chapter's applyTransformationToNormal with the one inverse it does write out, S⁻¹ = diag(1/sx, 1/sy, 1/sz, 1). */
function chNormalUnderScale(normal: V3, sx: number, sy: number, sz: number): V3 {
  const inverseMatrix = [[1 / sx, 0, 0, 0], [0, 1 / sy, 0, 0], [0, 0, 1 / sz, 0], [0, 0, 0, 1]];
  return chApplyTransformationToVector(normal, chTranspose(inverseMatrix));
}
function chApplyTransformationToAABB(aabb: { min: V3; max: V3 }, matrix: Rows): { min: V3; max: V3 } {
  const { min: a, max: b } = aabb;
  const corners = [
    [a[0], a[1], a[2]], [b[0], a[1], a[2]], [a[0], b[1], a[2]], [b[0], b[1], a[2]],
    [a[0], a[1], b[2]], [b[0], a[1], b[2]], [a[0], b[1], b[2]], [b[0], b[1], b[2]],
  ];
  const t = corners.map((c) => chApplyTransformationToPoint(c, matrix));
  const newMin = t.reduce((m, p) => [Math.min(m[0], p[0]), Math.min(m[1], p[1]), Math.min(m[2], p[2])], t[0]);
  const newMax = t.reduce((m, p) => [Math.max(m[0], p[0]), Math.max(m[1], p[1]), Math.max(m[2], p[2])], t[0]);
  return { min: newMin, max: newMax };
}
function chSlerp(q1: number[], q2: number[], t: number): number[] {
  let dot = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3];
  if (dot < 0.0) {
    q2 = q2.map((v) => -v);
    dot = -dot;
  }
  if (dot > 0.9995) {
    const result = q1.map((v, i) => v * (1 - t) + t * q2[i]);
    const len = Math.sqrt(result.reduce((sum, v) => sum + v * v, 0));
    return result.map((v) => v / len);
  }
  const theta = Math.acos(dot);
  const sinTheta = Math.sqrt(1.0 - dot * dot);
  const a = Math.sin((1 - t) * theta) / sinTheta;
  const b = Math.sin(t * theta) / sinTheta;
  return q1.map((v, i) => a * v + b * q2[i]);
}
/** The chapter's quaternion sandwich q·(0, v)·q⁻¹ with q⁻¹ = conj(q)/|q|², in (w, x, y, z). */
function chRotateVectorByQuaternion(v: V3, q: number[]): V3 {
  const mul = (a: number[], b: number[]) => [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] + a[2] * b[0] + a[3] * b[1] - a[1] * b[3],
    a[0] * b[3] + a[3] * b[0] + a[1] * b[2] - a[2] * b[1],
  ];
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const inv = [q[0] / n, -q[1] / n, -q[2] / n, -q[3] / n];
  return mul(mul(q, [0, v[0], v[1], v[2]]), inv).slice(1);
}
/** The chapter's Ray.createDifferentials: origins moved by deltaX along world X and deltaY along world Y, direction kept. */
function chCreateDifferentials(origin: V3, direction: V3, deltaX: number,
  deltaY: number): { rayX: { origin: V3; direction: V3 }; rayY: { origin: V3; direction: V3 } } {
  const perturbationX = [deltaX, 0, 0];
  const perturbationY = [0, deltaY, 0];
  return {
    rayX: { origin: [origin[0] + perturbationX[0], origin[1] + perturbationX[1], origin[2] + perturbationX[2]], direction },
    rayY: { origin: [origin[0] + perturbationY[0], origin[1] + perturbationY[1], origin[2] + perturbationY[2]], direction },
  };
}
function chConstructCoordinateSystem(v1: V3): { v1: V3; v2: V3; v3: V3 } {
  let v2: V3;
  if (Math.abs(v1[0]) > 0.001) v2 = [-v1[1], v1[0], 0];
  else v2 = [0, -v1[2], v1[1]];
  v2 = chNormalize(v2);
  const v3 = chCross(v1, v2);
  return { v1, v2, v3 };
}
function chMultiplyMatrices(A: Rows, B: Rows): Rows {
  const result: Rows = [];
  for (let i = 0; i < 4; i++) {
    result[i] = [];
    for (let j = 0; j < 4; j++) {
      result[i][j] = 0;
      for (let k = 0; k < 4; k++) result[i][j] += A[i][k] * B[k][j];
    }
  }
  return result;
}
interface ChObb { center: V3; halfExtents: V3; rotationMatrix: Rows }
/**
 * The chapter's OBB.intersects, its unwritten getAxes, projectOntoAxis and overlap completed as its comments describe: project
 * both boxes onto THIS box's three axes only and report overlap unless one of them separates.
 */
function chObbIntersects(a: ChObb, b: ChObb): boolean {
  const d = [b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]];
  const axis = (m: Rows, k: number) => [m[0][k], m[1][k], m[2][k]];
  for (let k = 0; k < 3; k++) {
    const L = axis(a.rotationMatrix, k);
    let rb = 0;
    for (let i = 0; i < 3; i++) rb += b.halfExtents[i] * Math.abs(chDot(axis(b.rotationMatrix, i), L));
    if (Math.abs(chDot(d, L)) > a.halfExtents[k] + rb) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Inputs the chapter defines once and reuses.

const I3: Rows = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const translationMatrix: Rows = [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]];
const scalingMatrix: Rows = [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]];
const rotationMatrixZ: Rows = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
const S2 = Math.SQRT1_2;
const q707 = [0.707, 0, 0.707, 0];

function rowsAreOrthonormal(m: Rows): string | null {
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const d = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
      if (!(Math.abs(d - (i === j ? 1 : 0)) < 1e-12)) return `rows ${i} and ${j} have dot ${d}`;
    }
  }
  return null;
}

/**
 * The footprint of a differential ray: how far it passes from the primary ray's line at depth 10,
 * i.e. at the point of the differential ray that lies 10 units ahead along the primary direction.
 */
function offLine(o: ArrayLike<number>, d: ArrayLike<number>, ox: ArrayLike<number>, dx: ArrayLike<number>): number {
  const l = Math.hypot(d[0], d[1], d[2]);
  const u = [d[0] / l, d[1] / l, d[2] / l];
  const start = (ox[0] - o[0]) * u[0] + (ox[1] - o[1]) * u[1] + (ox[2] - o[2]) * u[2];
  const s = (10 - start) / (dx[0] * u[0] + dx[1] * u[1] + dx[2] * u[2]);
  const p = [ox[0] + s * dx[0] - o[0], ox[1] + s * dx[1] - o[1], ox[2] + s * dx[2] - o[2]];
  const along = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
  return Math.hypot(p[0] - along * u[0], p[1] - along * u[1], p[2] - along * u[2]);
}

/** Rotation angle (radians) of the unit quaternion (w, x, y, z) from the identity, by atan2. */
function angleFromIdentity(q: ArrayLike<number>): number {
  return 2 * Math.atan2(Math.hypot(q[1], q[2], q[3]), Math.abs(q[0]));
}

// ---------------------------------------------------------------------------------------------

export const examples: readonly Example[] = [
  // --- Coordinate systems ---------------------------------------------------------------------
  {
    id: 'rhs-cross-equation',
    section: 'Coordinate Systems › Right-Handed Cross Product Example',
    call: 'c = a × b with a = (1, 0, 0), b = (0, 1, 0)',
    chapterSays: 'c = (0, 0, 1) (Z-axis)',
    chapterValue: [0, 0, 1],
    oursCall: 'chapter.crossProduct([1, 0, 0], [0, 1, 0])',
    ours: () => chapter.crossProduct([1, 0, 0], [0, 1, 0]),
    verdict: 'agrees',
  },
  {
    id: 'lhs-cross-equation',
    section: 'Coordinate Systems › Left-Handed Cross Product Example',
    call: 'c_LHS = (1, 0, 0) × (0, 1, 0) in a left-handed system',
    chapterSays: 'c_LHS = (1, 0, 0) × (0, 1, 0) = (0, 0, -1) (Negative Z-axis)',
    chapterValue: [0, 0, -1],
    oursCall: 'chapter.crossProduct([1, 0, 0], [0, 1, 0])',
    ours: () => chapter.crossProduct([1, 0, 0], [0, 1, 0]),
    correct: [0, 0, 1],
    verdict: 'chapter is wrong',
    why:
      'the cross product has one formula in both systems, so the components are (0, 0, 1) in a left-handed frame too. ' +
      'What differs is the drawing: the left-handed +Z points where the right-handed -Z does, because a cross product ' +
      'is a pseudovector: under the reflection S = diag(1, 1, -1), S(a) × S(b) = -S(a × b).',
    more: () => {
      const s = (v: ArrayLike<number>) => chapter.switchHandedness(v);
      return [
        `S(a) × S(b) = ${fmt(chapter.crossProduct(s([1, 2, 3]), s([4, 5, 6])))},  S(a × b) = ${fmt(s(chapter.crossProduct([1, 2, 3], [4, 5, 6])))}  ` +
        `(a = [1, 2, 3], b = [4, 5, 6])`,
      ];
    },
  },
  {
    id: 'rhs-cross-code',
    section: 'Coordinate Systems › JavaScript Example: Handedness and Cross Product',
    call: 'crossProduct(vectorA, vectorB) with vectorA = [1, 0, 0], vectorB = [0, 1, 0]',
    chapterSays: 'console.log("Cross Product (Right-Handed):", rightHandedCrossProduct); // Output: [0, 0, 1]',
    chapterValue: [0, 0, 1],
    oursCall: 'chapter.crossProduct([1, 0, 0], [0, 1, 0])',
    ours: () => chapter.crossProduct([1, 0, 0], [0, 1, 0]),
    verdict: 'agrees',
  },
  {
    id: 'lhs-cross-code',
    section: 'Coordinate Systems › JavaScript Example: Handedness and Cross Product',
    call: 'crossProduct(vectorA, [-0, -1, 0]) // flipping Y to negative — the chapter\'s "left-handed" cross product of [1, 0, 0] and [0, 1, 0]',
    chapterSays: '// Example vectors for left-handed system (manually flipping the Z-axis) ... console.log("Cross Product (Left-Handed):", ' +
      'leftHandedCrossProduct); // Output: [0, 0, -1]',
    chapterValue: [0, 0, -1],
    chapterCode: () => chCross([1, 0, 0], [-0, -1, 0]),
    oursCall: 'chapter.crossProduct([1, 0, 0], [0, 1, 0]) (the same formula in a left-handed frame)',
    ours: () => chapter.crossProduct([1, 0, 0], [0, 1, 0]),
    correct: [0, 0, 1],
    verdict: 'chapter is wrong',
    why:
      'the code flips an input (Y, while its comment says Z) and so computes a × (-b) = -(a × b), a different product, ' +
      'not a left-handed one. The left-handed cross product of [1, 0, 0] and [0, 1, 0] has the components [0, 0, 1].',
  },

  // --- Vectors --------------------------------------------------------------------------------
  {
    id: 'dot',
    section: 'Vectors › Dot Product',
    call: 'dotProduct([1, 2, 3], [4, 5, 6])',
    chapterSays: 'console.log("Dot Product:", result); // Output: Dot Product: 32',
    chapterValue: 32,
    oursCall: 'chapter.dotProduct([1, 2, 3], [4, 5, 6])',
    ours: () => chapter.dotProduct([1, 2, 3], [4, 5, 6]),
    verdict: 'agrees',
  },
  {
    id: 'cross',
    section: 'Vectors › Cross Production',
    call: 'crossProduct([1, 2, 3], [4, 5, 6])',
    chapterSays: 'console.log("Cross Product:", crossResult); // Output: Cross Product: [-3, 6, -3]',
    chapterValue: [-3, 6, -3],
    oursCall: 'chapter.crossProduct([1, 2, 3], [4, 5, 6])',
    ours: () => chapter.crossProduct([1, 2, 3], [4, 5, 6]),
    verdict: 'agrees',
  },
  {
    id: 'normalize',
    section: 'Vectors › Normalization',
    call: 'normalize([3, 4, 0])',
    chapterSays: 'console.log("Normalized Vector:", normalizedVector); // Output: Normalized Vector: [0.6, 0.8, 0]',
    chapterValue: [0.6, 0.8, 0],
    oursCall: 'chapter.normalize([3, 4, 0])',
    ours: () => chapter.normalize([3, 4, 0]),
    verdict: 'agrees (within float32 rounding)',
    why:
      'vec3.normalize multiplies by 1/|v| (one division, three products), and 3·(1/5) rounds to 0.6000000000000001. ' +
      // `**` is right-associative: 3 ** (4 ** (0 ** 2)) = 3 ** (4 ** 0) = 3 ** 1 = 3
      `The extracted \`Math.sqrt(v[0]**v[1]**v[2]**2)\` would be sqrt(3**(4**(0**2))) = sqrt(3**1) = √3 ≈ ${Math.sqrt(3 ** 4 ** 0 ** 2).toFixed(4)} (\`**\` ` +
      `is right-associative); the intended sqrt(3² + 4² + 0²) = 5 is what the chapter states.`,
  },
  {
    id: 'coordinate-system',
    section: 'Vectors › Coordinate System from a Vector',
    call: 'constructCoordinateSystem(normalize([1, 2, 3]))',
    chapterSays: 'console.log("v1:", ...); console.log("v2:", ...); console.log("v3:", ...); (no values stated)',
    chapterCode: () => chConstructCoordinateSystem(chNormalize([1, 2, 3])),
    oursCall: 'chapter.constructCoordinateSystem(chapter.normalize([1, 2, 3]))',
    ours: () => chapter.constructCoordinateSystem(chapter.normalize([1, 2, 3])),
    correct: {
      v1: [1 / Math.sqrt(14), 2 / Math.sqrt(14), 3 / Math.sqrt(14)],
      v2: [-2 / Math.sqrt(5), 1 / Math.sqrt(5), 0],
      v3: [-3 / Math.sqrt(70), -6 / Math.sqrt(70), 5 / Math.sqrt(70)],
    },
    verdict: 'no stated output',
    why:
      'v1 = (1, 2, 3)/√14; |x| > 0.001, so v2 = (-y, x, 0) normalized = (-2, 1, 0)/√5; v3 = v1 × v2 = (-3, -6, 5)/√70. ' +
      'The three are orthonormal and right-handed (v1 × v2 = v3). raymath\'s robust basis is vec3.orthonormalBasis (Duff et al. 2017).',
    more: () => {
      const n = chapter.normalize([1, 2, 3]);
      const b = [0, 0, 0], c = [0, 0, 0];
      vec3.orthonormalBasis(b, c, n);
      return [`vec3.orthonormalBasis for the same v1: b = ${fmt(b)}, c = ${fmt(c)} (another valid basis, branchless, continuous away from z = 0)`];
    },
  },

  // --- Normals --------------------------------------------------------------------------------
  {
    id: 'triangle-normal',
    section: 'Normals › Example: Calculating Normals in JavaScript',
    call: 'calculateNormal([0, 0, 0], [1, 0, 0], [0, 1, 0])',
    chapterSays: 'console.log("Normal Vector:", normal); // Output: [0, 0, 1] (Normal points in the positive Z direction)',
    chapterValue: [0, 0, 1],
    oursCall: 'chapter.calculateNormal([0, 0, 0], [1, 0, 0], [0, 1, 0])',
    ours: () => chapter.calculateNormal([0, 0, 0], [1, 0, 0], [0, 1, 0]),
    verdict: 'agrees',
  },

  // --- Rays -----------------------------------------------------------------------------------
  {
    id: 'ray-differentials',
    section: 'Rays › Example: Implementing Ray Differentials in JavaScript',
    call: 'new Ray([0, 0, 0], [0, 0, -1]).createDifferentials(0.01, 0.01)',
    chapterSays: 'console.log("Ray Differential X:", rayX); console.log("Ray Differential Y:", rayY); (no values stated)',
    chapterCode: () => chCreateDifferentials([0, 0, 0], [0, 0, -1], 0.01, 0.01),
    oursCall: 'chapter.createDifferentials({ origin: [0, 0, 0], direction: [0, 0, -1] }, 0.01, 0.01)',
    ours: () => chapter.createDifferentials({ origin: [0, 0, 0], direction: [0, 0, -1] }, 0.01, 0.01),
    correct: {
      rayX: { origin: [0.01, 0, 0], direction: [0, 0, -1] },
      rayY: { origin: [0, 0.01, 0], direction: [0, 0, -1] },
    },
    verdict: 'no stated output',
    why:
      'the origins move by 0.01 along world X and Y and the direction is kept: for a ray down -Z that is a step in the image ' +
      'plane, i.e. the footprint of an orthographic camera. A pinhole camera\'s neighbours share the origin and differ in ' +
      'direction (ray.generateRayDifferential; see "ray-differentials-along-x" below).',
  },

  // --- Bounding boxes -------------------------------------------------------------------------
  {
    id: 'aabb-overlap',
    section: 'Bounding Boxes › Example: Implementing AABBs in JavaScript',
    call: 'new AABB([0, 0, 0], [1, 1, 1]).intersects(new AABB([0.5, 0.5, 0.5], [1.5, 1.5, 1.5]))',
    chapterSays: 'console.log("AABB1 intersects AABB2:", aabb1.intersects(aabb2)); // true',
    chapterValue: true,
    oursCall: 'chapter.aabbIntersects(aabb1, aabb2)',
    ours: () => chapter.aabbIntersects({ min: [0, 0, 0], max: [1, 1, 1] }, { min: [0.5, 0.5, 0.5], max: [1.5, 1.5, 1.5] }),
    verdict: 'agrees',
  },
  {
    id: 'aabb-apart',
    section: 'Bounding Boxes › Example: Implementing AABBs in JavaScript',
    call: 'new AABB([0, 0, 0], [1, 1, 1]).intersects(new AABB([2, 2, 2], [3, 3, 3]))',
    chapterSays: 'console.log("AABB1 intersects AABB3:", aabb1.intersects(aabb3)); // false',
    chapterValue: false,
    oursCall: 'chapter.aabbIntersects(aabb1, aabb3)',
    ours: () => chapter.aabbIntersects({ min: [0, 0, 0], max: [1, 1, 1] }, { min: [2, 2, 2], max: [3, 3, 3] }),
    verdict: 'agrees',
  },
  {
    id: 'obb-overlap',
    section: 'Bounding Boxes › Example: Implementing OBBs in JavaScript',
    call: 'new OBB([0, 0, 0], [1, 1, 1]).intersects(new OBB([0.5, 0.5, 0.5], [1, 1, 1])) (rotation matrices left out: identity)',
    chapterSays: 'console.log("OBB1 intersects OBB2:", obb1.intersects(obb2)); // Depends on actual implementation',
    chapterCode: () => chObbIntersects({ center: [0, 0, 0], halfExtents: [1, 1, 1], rotationMatrix: I3 },
      { center: [0.5, 0.5, 0.5], halfExtents: [1, 1, 1], rotationMatrix: I3 }),
    oursCall: 'chapter.obbIntersects(obb1, obb2)',
    ours: () => chapter.obbIntersects({ center: [0, 0, 0], halfExtents: [1, 1, 1] }, { center: [0.5, 0.5, 0.5], halfExtents: [1, 1, 1] }),
    correct: true,
    verdict: 'no stated output',
    why:
      'a definite answer: the boxes [-1, 1]³ and [-0.5, 1.5]³ overlap (the centres are 0.5 apart on each axis, the half-extents sum to 2). ' +
      '"its code" is the chapter\'s three-axis test with its unwritten parts completed; for unrotated boxes it happens to be right (see "obb-three-axes").',
  },
  {
    id: 'obb-apart',
    section: 'Bounding Boxes › Example: Implementing OBBs in JavaScript',
    call: 'new OBB([0, 0, 0], [1, 1, 1]).intersects(new OBB([3, 3, 3], [1, 1, 1])) (identity rotations)',
    chapterSays: 'console.log("OBB1 intersects OBB3:", obb1.intersects(obb3)); // Depends on actual implementation',
    chapterCode: () => chObbIntersects({ center: [0, 0, 0], halfExtents: [1, 1, 1], rotationMatrix: I3 },
      { center: [3, 3, 3], halfExtents: [1, 1, 1], rotationMatrix: I3 }),
    oursCall: 'chapter.obbIntersects(obb1, obb3)',
    ours: () => chapter.obbIntersects({ center: [0, 0, 0], halfExtents: [1, 1, 1] }, { center: [3, 3, 3], halfExtents: [1, 1, 1] }),
    correct: false,
    verdict: 'no stated output',
    why: 'a definite answer: the centres are 3 apart on every axis and the half-extents sum to 2, so the X axis already separates them.',
  },

  // --- Transformations ------------------------------------------------------------------------
  {
    id: 'homogeneous',
    section: 'Transformations › Homogeneous Coordinates',
    call: 'the homogeneous coordinates of the point (2, 3, 4)',
    chapterSays: 'Example: The homogeneous coordinates for the point (2, 3, 4) would be (2, 3, 4, 1).',
    chapterValue: [2, 3, 4, 1],
    oursCall: 'chapter.toHomogeneous([2, 3, 4])',
    ours: () => chapter.toHomogeneous([2, 3, 4]),
    verdict: 'agrees',
  },
  {
    id: 'identity',
    section: 'Transformations › Identity Transformation',
    call: 'I · (2, 3, 4, 1)',
    chapterSays: 'I · v = (2, 3, 4, 1)',
    chapterValue: [2, 3, 4, 1],
    oursCall: 'chapter.toHomogeneous(chapter.applyTransformationToPoint([2, 3, 4], chapter.identityMatrix()))',
    ours: () => chapter.toHomogeneous(chapter.applyTransformationToPoint([2, 3, 4], chapter.identityMatrix())),
    verdict: 'agrees',
  },
  {
    id: 'translate',
    section: 'Transformations › Translations',
    call: 'translate([2, 3, 4], 1, 1, 1)',
    chapterSays: 'v\' = T · v = (3, 4, 5, 1);  console.log(translatedPoint); // Output: [3, 4, 5]',
    chapterValue: [3, 4, 5],
    oursCall: 'chapter.translate([2, 3, 4], 1, 1, 1)',
    ours: () => chapter.translate([2, 3, 4], 1, 1, 1),
    verdict: 'agrees',
  },
  {
    id: 'scale',
    section: 'Transformations › Scaling',
    call: 'scale([2, 3, 4], 2, 3, 4)',
    chapterSays: 'v\' = S · (2, 3, 4, 1) = (4, 9, 16, 1);  console.log(scaledPoint); // Output: [4, 9, 16]',
    chapterValue: [4, 9, 16],
    oursCall: 'chapter.scale([2, 3, 4], 2, 3, 4)',
    ours: () => chapter.scale([2, 3, 4], 2, 3, 4),
    verdict: 'agrees',
  },
  {
    id: 'rz-matrix',
    section: 'Transformations › Euler Rotations',
    call: 'R_z(π/2)',
    chapterSays: 'R_z(π/2) = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]',
    chapterValue: rotationMatrixZ,
    oursCall: 'chapter.rotationMatrixZ(90)',
    ours: () => chapter.rotationMatrixZ(90),
    verdict: 'agrees (within float32 rounding)',
    why: 'cos(π/2) in double is 6.1e-17, not 0.',
  },
  {
    id: 'rotate-z',
    section: 'Transformations › Euler Rotations',
    call: 'rotateZ([1, 0, 0], 90)',
    chapterSays: 'v\' = R_z · (1, 0, 0, 1) = (0, 1, 0, 1);  console.log(rotatedPoint); // Output: [0, 1, 0]',
    chapterValue: [0, 1, 0],
    oursCall: 'chapter.rotateZ([1, 0, 0], 90)',
    ours: () => chapter.rotateZ([1, 0, 0], 90),
    verdict: 'agrees (within float32 rounding)',
    why: 'cos(π/2) in double is 6.1e-17, not 0.',
  },
  {
    id: 'rodrigues-k2',
    section: 'Transformations › Rotation around an Arbitrary Axis',
    call: 'K² = K · K for the axis (0, 0, 1) (K padded to 4×4)',
    chapterSays: 'K² = K · K = [[-1, 0, 0], [0, -1, 0], [0, 0, 0]]',
    chapterValue: [[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]],
    oursCall: 'chapter.multiplyMatrices(K, K)',
    ours: () => {
      const K = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
      return chapter.multiplyMatrices(K, K);
    },
    verdict: 'agrees',
  },
  {
    id: 'rodrigues-matrix',
    section: 'Transformations › Rotation around an Arbitrary Axis',
    call: 'R = I + sin(π/2) K + (1 − cos(π/2)) K² for the axis (0, 0, 1)',
    chapterSays: 'R = I + sin(π/2) K + (1 - cos(π/2)) K²  (= I + K + K²)',
    chapterValue: [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
    oursCall: 'chapter.rotationMatrixAroundAxis([0, 0, 1], 90)',
    ours: () => chapter.rotationMatrixAroundAxis([0, 0, 1], 90),
    verdict: 'agrees (within float32 rounding)',
    why: 'the core takes 1 − cos θ as 2·sin²(θ/2) (accurate for small angles); at 90° that is 1 − 2.2e-16 in double, so cos θ comes out 2.2e-16, not 0.',
  },
  {
    id: 'rotate-around-axis',
    section: 'Transformations › Rotation around an Arbitrary Axis',
    call: 'rotateAroundAxis([1, 0, 0], [0, 0, 1], 90)',
    chapterSays: 'console.log(rotatedPointAroundAxis); // Output: [0, 1, 0]',
    chapterValue: [0, 1, 0],
    oursCall: 'chapter.rotateAroundAxis([1, 0, 0], [0, 0, 1], 90)',
    ours: () => chapter.rotateAroundAxis([1, 0, 0], [0, 0, 1], 90),
    verdict: 'agrees (within float32 rounding)',
    why: 'the core takes 1 − cos θ as 2·sin²(θ/2) (accurate for small angles); at 90° that is 1 − 2.2e-16 in double, so cos θ comes out 2.2e-16, not 0.',
  },
  {
    id: 'look-at',
    section: 'Transformations › Look-At Transformation',
    call: 'lookAt([0, 0, 5], [0, 0, 0], [0, 1, 0])',
    chapterSays: 'console.log(viewMatrix); (no values stated)',
    chapterCode: () => chLookAt([0, 0, 5], [0, 0, 0], [0, 1, 0]),
    oursCall: 'chapter.lookAt([0, 0, 5], [0, 0, 0], [0, 1, 0])',
    ours: () => chapter.lookAt([0, 0, 5], [0, 0, 0], [0, 1, 0]),
    correct: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -5], [0, 0, 0, 1]],
    verdict: 'no stated output',
    why:
      'f = (0, 0, -1), r = f × up = (1, 0, 0), u\' = r × f = (0, 1, 0): the camera at z = 5 already looks down -Z with +Y up, ' +
      'so the view matrix is the translation by (0, 0, -5) — it moves the eye to the origin.',
  },

  // --- Applying transformations ---------------------------------------------------------------
  {
    id: 'apply-point',
    section: 'Applying Transformations › Points',
    call: 'applyTransformationToPoint([2, 3, 4], translationMatrix)',
    chapterSays: 'P\' = T · (2, 3, 4, 1) = (3, 4, 5, 1);  console.log(translatedPoint); // Output: [3, 4, 5]',
    chapterValue: [3, 4, 5],
    oursCall: 'chapter.applyTransformationToPoint([2, 3, 4], translationMatrix)',
    ours: () => chapter.applyTransformationToPoint([2, 3, 4], translationMatrix),
    verdict: 'agrees',
  },
  {
    id: 'apply-vector',
    section: 'Applying Transformations › Vectors',
    call: 'applyTransformationToVector([1, 2, 3], scalingMatrix)',
    chapterSays: 'V\' = S · (1, 2, 3, 0) = (2, 4, 6, 0);  console.log(scaledVector); // Output: [2, 4, 6]',
    chapterValue: [2, 4, 6],
    oursCall: 'chapter.applyTransformationToVector([1, 2, 3], scalingMatrix)',
    ours: () => chapter.applyTransformationToVector([1, 2, 3], scalingMatrix),
    verdict: 'agrees',
  },
  {
    id: 'scale-inverse',
    section: 'Applying Transformations › Normals',
    call: 'S⁻¹ for the scaling matrix S = diag(sx, sy, sz, 1), with (sx, sy, sz) = (2, 3, 4)',
    chapterSays: 'S⁻¹ = diag(1/sx, 1/sy, 1/sz, 1)',
    chapterValue: [[0.5, 0, 0, 0], [0, 1 / 3, 0, 0], [0, 0, 0.25, 0], [0, 0, 0, 1]],
    oursCall: 'chapter.inverse(chapter.scalingMatrix(2, 3, 4))',
    ours: () => chapter.inverse(chapter.scalingMatrix(2, 3, 4)),
    verdict: 'agrees',
  },
  {
    id: 'apply-normal',
    section: 'Applying Transformations › Normals',
    call: 'applyTransformationToNormal(normalize([1, 1, 0]), scale (2, 1, 1)) — the chapter gives no numbers; the plane x + y = c',
    chapterSays: 'const inverseMatrix = inverse(matrix); ... function inverse(matrix) { // (implementation depends on the library) .... }',
    chapterCode: () => chNormalUnderScale([S2, S2, 0], 2, 1, 1),
    oursCall: 'chapter.applyTransformationToNormal([√½, √½, 0], chapter.scalingMatrix(2, 1, 1))',
    ours: () => chapter.applyTransformationToNormal([S2, S2, 0], chapter.scalingMatrix(2, 1, 1)),
    correct: [1 / Math.sqrt(5), 2 / Math.sqrt(5), 0],
    verdict: 'chapter is wrong',
    why:
      'inverse() is left unwritten, so the code cannot run; completed with the chapter\'s own S⁻¹ it returns (S⁻¹)ᵀn = ' +
      '(0.354, 0.707, 0), the right direction but of length 0.79: the result must be renormalized. The plane x + y = c ' +
      'becomes x/2 + y = c, whose unit normal is (1, 2, 0)/√5.',
    more: () => [`transformed as a vector instead (the mistake the inverse transpose ` +
      `avoids): ${fmt(chapter.normalize(chapter.applyTransformationToVector([S2, S2, 0], chapter.scalingMatrix(2, 1, 1))))}`],
  },
  {
    id: 'apply-ray',
    section: 'Applying Transformations › Rays',
    call: 'applyTransformationToRay({ origin: [0, 0, 0], direction: [1, 0, 0] }, translationMatrix)',
    chapterSays: 'console.log(transformedRay); // Output: { origin: [1, 1, 1], direction: [1, 0, 0] }',
    chapterValue: { origin: [1, 1, 1], direction: [1, 0, 0] },
    oursCall: 'chapter.applyTransformationToRay({ origin: [0, 0, 0], direction: [1, 0, 0] }, translationMatrix)',
    ours: () => chapter.applyTransformationToRay({ origin: [0, 0, 0], direction: [1, 0, 0] }, translationMatrix),
    verdict: 'agrees',
  },
  {
    id: 'apply-aabb',
    section: 'Applying Transformations › Bounding Boxes',
    call: 'applyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, translationMatrix)',
    chapterSays: 'console.log(transformedAABB); // Output: { min: [1, 1, 1], max: [2, 2, 2] }',
    chapterValue: { min: [1, 1, 1], max: [2, 2, 2] },
    oursCall: 'chapter.applyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, translationMatrix)',
    ours: () => chapter.applyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, translationMatrix),
    verdict: 'agrees',
  },
  {
    id: 'compose',
    section: 'Applying Transformations › Composition of Transformations',
    call: 'multiplyMatrices(rotationMatrixZ, translationMatrix): T = R_z(90°) · T_translate(1, 1, 1)',
    chapterSays: 'const combinedMatrix = multiplyMatrices(rotationMatrixZ, translationMatrix); (no values stated; rotationMatrixZ is never defined)',
    chapterCode: () => chMultiplyMatrices(rotationMatrixZ, translationMatrix),
    oursCall: 'chapter.multiplyMatrices(chapter.rotationMatrixZ(90), chapter.translationMatrix(1, 1, 1))',
    ours: () => chapter.multiplyMatrices(chapter.rotationMatrixZ(90), chapter.translationMatrix(1, 1, 1)),
    correct: [[0, -1, 0, -1], [1, 0, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]],
    verdict: 'no stated output',
    why:
      'the translation applies first, then the rotation: the origin goes to (1, 1, 1), then to (-1, 1, 1), the last column. ' +
      'The chapter uses rotationMatrixZ without defining it; chapter.rotationMatrixZ(90) is it.',
  },

  // --- Animating transformations --------------------------------------------------------------
  {
    id: 'quat-rotate',
    section: 'Animating Transformations › Quaternions',
    call: 'rotateVectorByQuaternion([1, 0, 0], [0.707, 0, 0.707, 0]) // 90-degree rotation around y-axis',
    chapterSays: 'console.log(rotatedVector); // Output: [0, 0, -1] (rotated 90 degrees to point along the -z axis)',
    chapterValue: [0, 0, -1],
    oursCall: 'chapter.rotateVectorByQuaternion([1, 0, 0], [0.707, 0, 0.707, 0])',
    ours: () => chapter.rotateVectorByQuaternion([1, 0, 0], q707),
    verdict: 'agrees (within float32 rounding)',
    why: 'the quaternion is not unit (see "quat-not-unit"); the wrapper normalizes it, as the chapter\'s sandwich q·v·q⁻¹ implicitly does.',
  },
  {
    id: 'slerp',
    section: 'Animating Transformations › Quaternion Interpolation',
    call: 'slerp([0.707, 0, 0.707, 0], [0, 0, 0, 1], 0.5)',
    chapterSays: 'console.log(interpolatedQuaternion); (no values stated)',
    chapterCode: () => chSlerp(q707, [0, 0, 0, 1], 0.5),
    oursCall: 'chapter.slerp([0.707, 0, 0.707, 0], [0, 0, 0, 1], 0.5)',
    ours: () => chapter.slerp(q707, [0, 0, 0, 1], 0.5),
    correct: [0.5, 0, 0.5, S2],
    verdict: 'chapter is wrong',
    why:
      'it states no value, and its code returns (0.49992, 0, 0.49992, 0.70711), of length 0.99992, not a rotation: its q1 is not ' +
      'unit and the acos branch never renormalizes. q1 (90° about Y, once normalized) and q2 (180° about Z) are orthogonal ' +
      '(dot 0), so the midpoint is (q1 + q2)/√2 = (0.5, 0, 0.5, 0.7071): a 120° turn about (0, 1, √2)/√3.',
  },
  {
    id: 'animate-aabb',
    section: 'Animating Transformations › Animating Bounding Boxes',
    call: 'applyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, translation by (2, 3, 4))',
    chapterSays: 'console.log(animatedAABB); // Updated AABB after translation (no values stated)',
    chapterCode: () => chApplyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, [[1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 1, 4], [0, 0, 0, 1]]),
    oursCall: 'chapter.applyTransformationToAABB(aabb, chapter.translationMatrix(2, 3, 4))',
    ours: () => chapter.applyTransformationToAABB({ min: [0, 0, 0], max: [1, 1, 1] }, chapter.translationMatrix(2, 3, 4)),
    correct: { min: [2, 3, 4], max: [3, 4, 5] },
    verdict: 'no stated output',
    why: 'the unit box moved by (2, 3, 4). A translation keeps the box axis-aligned; rotations are where re-boxing loses (see "animate-rotating-aabb").',
  },

  // --- Where the chapter's method fails -------------------------------------------------------
  {
    id: 'normalize-zero',
    section: 'Vectors › Normalization (degenerate input)',
    call: 'normalize([0, 0, 0])',
    chapterSays: '(the chapter\'s normalize divides by the length)',
    chapterCode: () => chNormalize([0, 0, 0]),
    oursCall: 'chapter.normalize([0, 0, 0])',
    ours: () => chapter.normalize([0, 0, 0]),
    correct: [0, 0, 0],
    verdict: 'chapter is wrong',
    why: '0/0 is NaN, which then spreads through every later product; raymath returns the zero vector (documented on vec3.normalize).',
  },
  {
    id: 'look-at-up-parallel',
    section: 'Transformations › Look-At Transformation (up parallel to the view)',
    call: 'lookAt([0, 5, 0], [0, 0, 0], [0, 1, 0]) — a camera looking straight down',
    chapterSays: '(the chapter normalizes R = f × U, which is the zero vector here)',
    chapterCode: () => chLookAt([0, 5, 0], [0, 0, 0], [0, 1, 0]),
    oursCall: 'chapter.lookAt([0, 5, 0], [0, 0, 0], [0, 1, 0])',
    ours: () => chapter.lookAt([0, 5, 0], [0, 0, 0], [0, 1, 0]),
    check: (v) => {
      const m = v as Rows;
      const bad = rowsAreOrthonormal(m);
      if (bad) return bad;
      // the third row is -f = (0, 1, 0) and the eye maps to the origin
      if (m[2][0] !== 0 || m[2][1] !== 1 || m[2][2] !== 0) return `third row ${m[2]} is not -f = (0, 1, 0)`;
      const e = [0, 5, 0];
      for (let i = 0; i < 3; i++) if (Math.abs(m[i][0] * e[0] + m[i][1] * e[1] + m[i][2] * e[2] + m[i][3]) > 1e-12) return 'the eye does not map to the origin';
      return null;
    },
    verdict: 'chapter is wrong',
    why: 'f × up = 0, and normalizing it gives NaN rows; raymath replaces up by the axis least aligned with the view (here +Z), so the rows stay orthonormal.',
  },
  {
    id: 'apply-point-projective',
    section: 'Applying Transformations › Points (projective matrix)',
    call: 'applyTransformationToPoint([2, 4, -2], P) with the pinhole projection P = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,-1,0]] (w\' = -z)',
    chapterSays: 'return transformed.slice(0, 3); // return (x\', y\', z\')',
    chapterCode: () => chApplyTransformationToPoint([2, 4, -2], [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0]]),
    oursCall: 'chapter.applyTransformationToPoint([2, 4, -2], P)',
    ours: () => chapter.applyTransformationToPoint([2, 4, -2], [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0]]),
    correct: [1, 2, -1],
    verdict: 'chapter is wrong',
    why: 'P · (2, 4, -2, 1) = (2, 4, -2, 2): the point projects to (1, 2, -1) on the plane z = -1. Dropping w without dividing (the chapter\'s slice) is ' +
      'right only when w\' = 1, i.e. for affine matrices.',
  },
  {
    id: 'normal-flattening-scale',
    section: 'Applying Transformations › Normals (singular matrix)',
    call: 'applyTransformationToNormal(normalize([1, 1, 0]), scale (0, 1, 1)) — flattening onto the plane x = 0',
    chapterSays: 'S⁻¹ = diag(1/sx, 1/sy, 1/sz, 1) (with sx = 0)',
    chapterCode: () => chNormalUnderScale([S2, S2, 0], 0, 1, 1),
    oursCall: 'chapter.applyTransformationToNormal([√½, √½, 0], chapter.scalingMatrix(0, 1, 1))',
    ours: () => chapter.applyTransformationToNormal([S2, S2, 0], chapter.scalingMatrix(0, 1, 1)),
    correct: [1, 0, 0],
    verdict: 'chapter is wrong',
    why:
      'S has no inverse: 1/0 gives Infinity, so the chapter\'s result is (Infinity, 0.707, 0), and NaN once normalized. The flattened plane x + y ' +
      '= c covers the plane x = 0, ' +
      'whose normal is (1, 0, 0); raymath uses the cofactor matrix, det·(M⁻¹)ᵀ, which needs no division.',
  },
  {
    id: 'quat-not-unit',
    section: 'Animating Transformations › Quaternions (the example quaternion)',
    call: '|q| for q = [0.707, 0, 0.707, 0], which the chapter calls a 90-degree rotation around y',
    chapterSays: 'const quaternion = [0.707, 0, 0.707, 0]; // 90-degree rotation around y-axis  (a rotation quaternion has |q| = 1)',
    chapterValue: 1,
    oursCall: 'quat.length([0, 0.707, 0, 0.707])',
    ours: () => quat.length([0, 0.707, 0, 0.707]),
    correct: 0.707 * Math.SQRT2,
    verdict: 'chapter is wrong',
    why:
      '0.707 is not 1/√2: |q| = 0.99985. The sandwich q·v·q⁻¹ still rotates by exactly 90° because q⁻¹ = conj(q)/|q|² divides the error out, ' +
      'but every unit-assuming use (the cheaper v + 2w(u×v) + 2u×(u×v), a quaternion-to-matrix formula, slerp) is off by 3e-4. ' +
      'raymath\'s chapter wrappers normalize first. (The chapter\'s comment "inverse is the conjugate normalized" would be conj(q)/|q|, ' +
      'the inverse only for unit q.)',
    more: () => [
      `cheaper unit-quaternion form with the raw q, quat.rotateVec3: ${fmt(quat.rotateVec3([0, 0, 0], [0, 0.707, 0, 0.707], [1, 0, 0]))} ` +
      `(length ${fmt(vec3.length(quat.rotateVec3([0, 0, 0], [0, 0.707, 0, 0.707], [1, 0, 0])))})`,
      `the chapter's sandwich q·v·q⁻¹: ${fmt(chRotateVectorByQuaternion([1, 0, 0], q707))};  chapter.rotateVectorByQuaternion (normalizes, then the cheap ` +
      `form): ${fmt(chapter.rotateVectorByQuaternion([1, 0, 0], q707))}`,
    ],
  },
  {
    id: 'slerp-close',
    section: 'Animating Transformations › Quaternion Interpolation (close rotations)',
    call: 'slerp(identity, 3.5° about Z, 0.25): dot = cos(1.75°) = 0.99953 > 0.9995, the chapter\'s lerp branch',
    chapterSays: 'if (dot > 0.9995) { // If the quaternions are too close, use linear interpolation.',
    chapterCode: () => chSlerp([1, 0, 0, 0], [Math.cos(toRad(1.75)), 0, 0, Math.sin(toRad(1.75))], 0.25),
    oursCall: 'chapter.slerp([1, 0, 0, 0], [cos 1.75°, 0, 0, sin 1.75°], 0.25)',
    ours: () => chapter.slerp([1, 0, 0, 0], [Math.cos(toRad(1.75)), 0, 0, Math.sin(toRad(1.75))], 0.25),
    correct: [Math.cos(toRad(0.4375)), 0, 0, Math.sin(toRad(0.4375))],
    check: (v) => {
      const err = Math.abs(angleFromIdentity(v as number[]) - toRad(0.875));
      return err < 1e-12 ? null : `angle off by ${err} rad`;
    },
    verdict: 'chapter is wrong',
    why: 'slerp must turn at constant speed: at t = 0.25 the angle is 0.875°. The lerp branch is not slerp; its angle is off by about 1e-6 rad here ' +
      '(nlerp\'s error grows as the cube of the angle).',
    more: () => {
      const c = chSlerp([1, 0, 0, 0], [Math.cos(toRad(1.75)), 0, 0, Math.sin(toRad(1.75))], 0.25);
      const o = chapter.slerp([1, 0, 0, 0], [Math.cos(toRad(1.75)), 0, 0, Math.sin(toRad(1.75))], 0.25);
      return [`angle error: chapter ${fmt(Math.abs(angleFromIdentity(c) - toRad(0.875)))} rad, ours ${fmt(Math.abs(angleFromIdentity(o) - toRad(0.875)))} rad`];
    },
  },
  {
    id: 'obb-three-axes',
    section: 'Bounding Boxes › Oriented Bounding Boxes (the chapter\'s three-axis test)',
    call: 'A: centre 0, half-extents 1, unrotated; B: centre (2.2, 2.2, 0), half-extents 1, rotated 45° about Z',
    chapterSays: 'const axes = this.getAxes(); for (const axis of axes) { ... } return true; // OBBs intersect',
    chapterCode: () => chObbIntersects(
      { center: [0, 0, 0], halfExtents: [1, 1, 1], rotationMatrix: I3 },
      { center: [2.2, 2.2, 0], halfExtents: [1, 1, 1], rotationMatrix: [[S2, -S2, 0], [S2, S2, 0], [0, 0, 1]] },
    ),
    oursCall: 'chapter.obbIntersects(A, B)',
    ours: () => chapter.obbIntersects(
      { center: [0, 0, 0], halfExtents: [1, 1, 1] },
      { center: [2.2, 2.2, 0], halfExtents: [1, 1, 1], rotationMatrix: [[S2, -S2, 0], [S2, S2, 0], [0, 0, 1]] },
    ),
    correct: false,
    verdict: 'chapter is wrong',
    why:
      'on A\'s axes the shadows overlap (2.2 < 1 + √2), so a test of this box\'s three axes says "intersect"; B\'s axis (1, 1, 0)/√2 separates them ' +
      '(3.11 > √2 + 1). The separating-axis theorem needs all 15 candidates: 3 + 3 face normals and 9 edge-edge crosses.',
  },
  {
    id: 'animate-rotating-aabb',
    section: 'Animating Transformations › Animating Bounding Boxes (a rotating box)',
    call: 'the box [-1, 1]³ turning from 0° to 90° about Z: re-boxed at the two key times vs. bounded over the motion',
    chapterSays: 'To animate AABBs, we recalculate the minimum and maximum coordinates after applying transformations.',
    chapterCode: () => {
      const box = { min: [-1, -1, -1], max: [1, 1, 1] };
      const a = chApplyTransformationToAABB(box, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
      const b = chApplyTransformationToAABB(box, rotationMatrixZ);
      return { min: a.min.map((v, i) => Math.min(v, b.min[i])), max: a.max.map((v, i) => Math.max(v, b.max[i])) };
    },
    oursCall: 'chapter.animateAABB({ min: [-1, -1, -1], max: [1, 1, 1] }, identity, rotationMatrixZ(90))',
    ours: () => chapter.animateAABB({ min: [-1, -1, -1], max: [1, 1, 1] }, chapter.identityMatrix(), chapter.rotationMatrixZ(90)),
    check: (v) => {
      const b = v as { min: number[]; max: number[] };
      // at 45° the box reaches ±√2 in x and y
      const need = [Math.SQRT2, Math.SQRT2, 1];
      for (let i = 0; i < 3; i++) {
        if (!(b.min[i] <= -need[i] && b.max[i] >= need[i])) return `axis ${i}: [${b.min[i]}, ${b.max[i]}] misses ±${need[i]}`;
        // motionBounds promises at most 10 % over the swept extent, plus ~1e-6 rounding
        const loose = 1.1 * need[i] * (1 + 1e-6);
        if (!(b.max[i] <= loose && b.min[i] >= -loose)) return `axis ${i}: [${b.min[i]}, ${b.max[i]}] is looser than ±${loose}`;
      }
      return null;
    },
    verdict: 'chapter is wrong',
    why:
      'both key boxes are [-1, 1]³, but halfway (45°) the box reaches ±√2 = ±1.414 in x and y: the union of the re-boxed keys misses ' +
      'what the box sweeps between them (0.41 here). AnimatedTransform.motionBounds bounds the whole motion: it contains ±√2 and ' +
      'promises at most 10 % more than the swept extent (the sampled boxes are padded so that they are guaranteed to contain the sweep).',
  },
  {
    id: 'ray-differentials-along-x',
    section: 'Rays › Ray Differentials (a ray along X)',
    call: 'createDifferentials(0.01, 0.01) for the centre ray of a camera looking along +X, vs. a pinhole camera\'s differentials',
    chapterSays: 'const perturbationX = [deltaX, 0, 0]; // X perturbation ... (the text: "Dᵤ and Dᵥ are direction vectors along the image plane")',
    chapterCode: () => {
      const { rayX } = chCreateDifferentials([0, 0, 0], [1, 0, 0], 0.01, 0.01);
      return offLine([0, 0, 0], [1, 0, 0], rayX.origin, rayX.direction);
    },
    oursCall: 'ray.generateRayDifferential(rd, { cameraToWorld: R_y(-90°), fovY: 90°, width: 100, height: 100 }, 49.5, 49.5): how far the x-neighbour is ' +
      'off the centre ray at depth 10',
    ours: () => {
      const rd = rays.createRayDifferential();
      // camera space looks down -Z; R_y(-90°) turns -Z to +X (column-major)
      const cameraToWorld = [0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1];
      rays.generateRayDifferential(rd, { cameraToWorld, fovY: Math.PI / 2, width: 100, height: 100 }, 49.5, 49.5);
      return offLine(rd.origin, rd.direction, rd.rxOrigin, rd.rxDirection);
    },
    correct: 0.2,
    verdict: 'chapter is wrong',
    why:
      'for a ray along X the world-X offset slides the origin along the ray itself, so rayX is the primary ray\'s own line: a zero footprint. ' +
      'The image plane of a camera looking along +X is spanned by Y and Z. A pinhole camera with a 90° field over 100 pixels has pixels ' +
      '2·tan 45°/100 = 0.02 wide at depth 1, so at depth 10 the neighbouring ray is 0.2 off the centre one.',
  },
];

function toRad(deg: number): number {
  return (deg * Math.PI) / 180;
}

// ---------------------------------------------------------------------------------------------
// Measuring a verdict.

/** Float32 rounding: a difference of at most one float32 ulp at 1 (2^-23), relative above 1. */
export const FLOAT32_TOLERANCE = 2 ** -23;

export type Closeness = 'exact' | 'float32' | 'differs';

/** Numbers of a value in a fixed order (object keys sorted), booleans as 1/0, null as NaN, plus its shape. */
export function flatten(v: Value): { numbers: number[]; shape: string } {
  const numbers: number[] = [];
  const walk = (x: Value): string => {
    if (typeof x === 'number') {
      numbers.push(x);
      return 'n';
    }
    if (typeof x === 'boolean') {
      numbers.push(x ? 1 : 0);
      return 'b';
    }
    if (x === null) {
      numbers.push(NaN);
      return 'null';
    }
    if (Array.isArray(x) || ArrayBuffer.isView(x)) {
      const a = x as ArrayLike<Value>;
      let s = '[';
      for (let i = 0; i < a.length; i++) s += walk(a[i]) + ',';
      return s + ']';
    }
    const o = x as { readonly [key: string]: Value };
    let s = '{';
    for (const k of Object.keys(o).sort()) s += `${k}:${walk(o[k])},`;
    return s + '}';
  };
  const shape = walk(v);
  return { numbers, shape };
}

/** How close `got` is to `want`: bit-equal (−0 = +0), within float32 rounding, or not. NaN always differs. */
export function closeness(got: Value, want: Value): Closeness {
  const g = flatten(got), w = flatten(want);
  if (g.shape !== w.shape) return 'differs';
  let exact = true;
  for (let i = 0; i < w.numbers.length; i++) {
    const a = g.numbers[i], b = w.numbers[i];
    if (Number.isNaN(a) || Number.isNaN(b)) return 'differs';
    if (a === b) continue;
    exact = false;
    const scale = Math.abs(b) > 1 ? Math.abs(b) : 1;
    if (!(Math.abs(a - b) <= FLOAT32_TOLERANCE * scale)) return 'differs';
  }
  return exact ? 'exact' : 'float32';
}

/** Largest absolute difference between two values of the same shape (NaN if shapes differ). */
export function maxDifference(got: Value, want: Value): number {
  const g = flatten(got), w = flatten(want);
  if (g.shape !== w.shape) return NaN;
  let m = 0;
  for (let i = 0; i < w.numbers.length; i++) {
    const d = Math.abs(g.numbers[i] - w.numbers[i]);
    if (!(d <= m)) m = d;
  }
  return m;
}

export interface Evaluation {
  /** The verdict the numbers support. */
  measured: Verdict | 'mismatch';
  ours: Value;
  chapterCode?: Value;
  /** Everything that is not as the example declares; empty when it holds. */
  problems: string[];
}

function isBad(v: Value, e: Example): boolean {
  if (flatten(v).numbers.some((x) => !Number.isFinite(x))) return true;
  const correct = e.correct ?? e.chapterValue;
  if (correct !== undefined && closeness(v, correct) === 'differs') return true;
  return e.check !== undefined && e.check(v) !== null;
}

/** Runs an example and measures its verdict. */
export function evaluate(e: Example): Evaluation {
  const problems: string[] = [];
  const ours = e.ours();
  const chapterCode = e.chapterCode?.();
  if (flatten(ours).numbers.some((x) => !Number.isFinite(x))) problems.push(`ours is not finite: ${fmt(ours)}`);
  const correct = e.correct ?? e.chapterValue;
  if (correct === undefined && e.check === undefined) problems.push('no independent answer to check ours against');
  if (correct !== undefined && closeness(ours, correct) === 'differs') problems.push(`ours ${fmt(ours)} is not the right answer ${fmt(correct)}`);
  if (e.check) {
    const p = e.check(ours);
    if (p) problems.push(`ours fails its check: ${p}`);
  }
  let measured: Verdict | 'mismatch';
  if (e.chapterValue !== undefined) {
    const c = closeness(ours, e.chapterValue);
    measured = c === 'exact' ? 'agrees' : c === 'float32' ? 'agrees (within float32 rounding)' : 'chapter is wrong';
    if (measured === 'chapter is wrong' && correct !== undefined && closeness(e.chapterValue, correct) !== 'differs') measured = 'mismatch';
  } else if (chapterCode !== undefined) {
    measured = isBad(chapterCode, e) ? 'chapter is wrong' : 'no stated output';
  } else {
    // nothing of the chapter's to measure: an unwritten answer, or code that cannot run
    measured = e.verdict === 'chapter is wrong' ? 'chapter is wrong' : 'no stated output';
  }
  if (measured !== e.verdict) problems.push(`declared "${e.verdict}", measured "${measured}"`);
  if (e.verdict !== 'agrees' && e.verdict !== 'agrees (within float32 rounding)' && !e.why) problems.push('a verdict other than "agrees" needs a why');
  return { measured, ours, chapterCode, problems };
}

// ---------------------------------------------------------------------------------------------
// Printing.

const fmtNumber = (x: number): string => formatNumber(x, TOUR);

/** A value as readable text: numbers to 6 significant digits, tiny ones in exponent form. */
export function fmt(v: Value | undefined): string {
  if (v === undefined) return '—';
  if (typeof v === 'number') return fmtNumber(v);
  if (typeof v === 'boolean') return String(v);
  if (v === null) return 'null';
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = v as ArrayLike<Value>;
    const parts: string[] = [];
    for (let i = 0; i < a.length; i++) parts.push(fmt(a[i]));
    return `[${parts.join(', ')}]`;
  }
  const o = v as { readonly [key: string]: Value };
  return `{ ${Object.keys(o).map((k) => `${k}: ${fmt(o[k])}`).join(', ')} }`;
}
