/**
 * Float64 (and exact) references for mesh normals, written from the formulas. Independent of src.
 *
 * - face normal: normalize((p1 − p0) × (p2 − p0));
 * - angle-weighted vertex normal (Thürmer & Wüthrich 1998): Σ over incident faces of the face's unit
 *   normal times the corner angle, normalized; the angle here uses Kahan's formula
 *   2·atan2(|â − b̂|, |â + b̂|), a different (and equally accurate) route from src's;
 * - area-weighted: Σ of unnormalized cross products, normalized;
 * - uniform: the chapter's "average the normals of the surrounding polygons" (unit normals summed
 *   with weight 1), kept to measure how much it depends on the triangulation.
 */
import { exact, sub, mul, toNumber, type Rational } from './exact.js';

export type Vec = [number, number, number];

export function sub3(a: ArrayLike<number>, b: ArrayLike<number>): Vec {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
export function cross(a: ArrayLike<number>, b: ArrayLike<number>): Vec {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
export function norm(a: ArrayLike<number>): number {
  return Math.hypot(a[0], a[1], a[2]);
}
/** Unit vector, or zero for the zero vector. */
export function unit(a: ArrayLike<number>): Vec {
  const l = norm(a);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}

/** Angle between two nonzero vectors in [0, π], Kahan's formula (accurate near 0 and π). */
export function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const ua = unit(a), ub = unit(b);
  return 2 * Math.atan2(norm(sub3(ua, ub)), norm([ua[0] + ub[0], ua[1] + ub[1], ua[2] + ub[2]]));
}

function vertex(positions: ArrayLike<number>, i: number): Vec {
  return [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
}

/** The exact cross product (p1 − p0) × (p2 − p0) of the given coordinates, rounded once to double. */
export function exactTriangleCross(p0: ArrayLike<number>, p1: ArrayLike<number>, p2: ArrayLike<number>): Vec {
  const e1: Rational[] = [0, 1, 2].map((k) => sub(exact(p1[k]), exact(p0[k])));
  const e2: Rational[] = [0, 1, 2].map((k) => sub(exact(p2[k]), exact(p0[k])));
  return [
    toNumber(sub(mul(e1[1], e2[2]), mul(e1[2], e2[1]))),
    toNumber(sub(mul(e1[2], e2[0]), mul(e1[0], e2[2]))),
    toNumber(sub(mul(e1[0], e2[1]), mul(e1[1], e2[0]))),
  ];
}

/** Float64 unit normal of each triangle, packed (zero for a zero-area triangle). */
export function triangleNormals64(positions: ArrayLike<number>, indices: ArrayLike<number>): Float64Array {
  const out = new Float64Array(indices.length);
  for (let t = 0; t < indices.length; t += 3) {
    const p0 = vertex(positions, indices[t]), p1 = vertex(positions, indices[t + 1]), p2 = vertex(positions, indices[t + 2]);
    const n = unit(cross(sub3(p1, p0), sub3(p2, p0)));
    out.set(n, t);
  }
  return out;
}

export type OracleWeighting = 'angle' | 'area' | 'uniform';

/** Float64 vertex normals with the given weighting (zero where nothing non-degenerate contributes). */
export function vertexNormals64(positions: ArrayLike<number>, indices: ArrayLike<number>, weighting: OracleWeighting): Float64Array {
  const sum = new Float64Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const ids = [indices[t], indices[t + 1], indices[t + 2]];
    const p = ids.map((i) => vertex(positions, i));
    const c = cross(sub3(p[1], p[0]), sub3(p[2], p[0]));
    if (!(norm(c) > 0)) continue;
    const n = unit(c);
    for (let k = 0; k < 3; k++) {
      const here = p[k], next = p[(k + 1) % 3], prev = p[(k + 2) % 3];
      let w: Vec;
      if (weighting === 'area') w = c;
      else if (weighting === 'uniform') w = n;
      else {
        const ang = angleBetween(sub3(next, here), sub3(prev, here));
        w = [n[0] * ang, n[1] * ang, n[2] * ang];
      }
      for (let j = 0; j < 3; j++) sum[3 * ids[k] + j] += w[j];
    }
  }
  for (let v = 0; v < positions.length; v += 3) sum.set(unit(sum.subarray(v, v + 3)), v);
  return sum;
}

export interface Mesh {
  positions: Float32Array;
  indices: Uint32Array;
}

/**
 * The unit cube [−1, 1]³ as 8 shared vertices and 12 outward (counter-clockwise) triangles. `flip`
 * picks, per face, which diagonal splits the quad, so corners see one or two triangles of a face.
 */
export function cube(flip: boolean[] = [false, false, false, false, false, false]): Mesh {
  const positions = new Float32Array(24);
  for (let i = 0; i < 8; i++) positions.set([i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1], 3 * i);
  // quads listed counter-clockwise seen from outside
  const quads = [
    [0, 4, 6, 2], // -x
    [1, 3, 7, 5], // +x
    [0, 1, 5, 4], // -y
    [2, 6, 7, 3], // +y
    [0, 2, 3, 1], // -z
    [4, 5, 7, 6], // +z
  ];
  const idx: number[] = [];
  quads.forEach(([a, b, c, d], f) => {
    if (flip[f]) idx.push(a, b, d, b, c, d);
    else idx.push(a, b, c, a, c, d);
  });
  return { positions, indices: Uint32Array.from(idx) };
}

/**
 * A UV sphere of radius `r` with `seg` longitudes and `rings` latitude bands: poles are single
 * vertices and the seam is welded, so every vertex has a closed fan. Outward winding.
 */
export function uvSphere(seg: number, rings: number, r = 1): Mesh {
  const pos: number[] = [0, 0, r];
  for (let j = 1; j < rings; j++) {
    const th = (Math.PI * j) / rings;
    for (let i = 0; i < seg; i++) {
      const ph = (2 * Math.PI * i) / seg;
      pos.push(r * Math.sin(th) * Math.cos(ph), r * Math.sin(th) * Math.sin(ph), r * Math.cos(th));
    }
  }
  pos.push(0, 0, -r);
  const south = pos.length / 3 - 1;
  const ring = (j: number, i: number) => 1 + (j - 1) * seg + (i % seg);
  const idx: number[] = [];
  for (let i = 0; i < seg; i++) idx.push(0, ring(1, i), ring(1, i + 1));
  for (let j = 1; j < rings - 1; j++) {
    for (let i = 0; i < seg; i++) {
      const a = ring(j, i), b = ring(j, i + 1), c = ring(j + 1, i), d = ring(j + 1, i + 1);
      idx.push(a, c, d, a, d, b);
    }
  }
  for (let i = 0; i < seg; i++) idx.push(south, ring(rings - 1, i + 1), ring(rings - 1, i));
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(idx) };
}

/** A `w`×`h` grid of quads (two triangles each) with the given per-vertex positions function. */
export function grid(w: number, h: number, at: (i: number, j: number) => Vec): Mesh {
  const pos: number[] = [];
  for (let j = 0; j <= h; j++) for (let i = 0; i <= w; i++) pos.push(...at(i, j));
  const idx: number[] = [];
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const a = j * (w + 1) + i, b = a + 1, c = a + w + 1, d = c + 1;
      idx.push(a, b, d, a, d, c);
    }
  }
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(idx) };
}
