/**
 * The Euler-angle machinery shared by `quat` and `mat4`: the order type, its error, and the
 * extraction of the angles from a rotation matrix (`quat.toEuler`, `mat4.getEuler`). Internal
 * (not a package subpath); `EulerOrder` and `GIMBAL_COS` are public through `quat`.
 */
import type { NumArray, ReadonlyNumArray } from './scalar.js';

/** Euler angle order: the product of the axis rotations left to right (`'zyx'`: `q = qz·qy·qx`, x applied first). */
export type EulerOrder = 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx';

/**
 * The RangeError of an Euler order outside the six, naming the function.
 */
export function eulerOrderError(where: string, order: unknown): RangeError {
  const got = typeof order === 'string' ? `'${order}'` : String(order);
  return new RangeError(`${where}: order must be one of xyz xzy yxz yzx zxy zyx (three.js's 'XYZ' is 'xyz'), got ${got}`);
}

/** Below this cos(middle angle), the Euler extraction (`quat.toEuler`, `mat4.getEuler`) takes the gimbal-lock branch. */
export const GIMBAL_COS = 1e-8;

/** Squared column lengths outside which the Euler extraction normalizes the columns before the angles. */
const EULER_N_MIN = 2 ** -100;
const EULER_N_MAX = 2 ** 100;

/**
 * The Euler extraction shared by `quat.toEuler` and `mat4.getEuler`: the angles of the rotation of
 * the upper 3×3 of the column-major 4×4 `m` (entry (row r, column c) at `m[c * 4 + r]`; entries 3,
 * 7 and beyond 10 are not read), columns normalized.
 */
export function eulerFromMatrix<T extends NumArray>(out: T, m: ReadonlyNumArray, order: EulerOrder = 'zyx'): T {
  // R = R_i(a) R_j(b) R_k(c) with R = M·diag(1/l) (l = column lengths, n = l²); parity σ = +1 for xyz, yzx, zxy.
  // Every angle is an atan2, invariant under a positive common factor of its two arguments, so the
  // normalization is folded into such factors instead of dividing: b and c are computed from row i of
  // R scaled by l_i·l_j·l_k (resp. l_i²·l_j), and a from 2×2 minors of M (R's times l_i·l_j).
  const m00 = m[0], m01 = m[1], m02 = m[2], m10 = m[4], m11 = m[5], m12 = m[6], m20 = m[8], m21 = m[9], m22 = m[10];
  const n0 = m00 * m00 + m01 * m01 + m02 * m02, n1 = m10 * m10 + m11 * m11 + m12 * m12, n2 = m20 * m20 + m21 * m21 + m22 * m22;
  // the entries by role, row first (unlike the column-first m00…m22): mij = M[i][j] = m[j * 4 + i]; s = σ
  let s: number, ni: number, nj: number, nk: number, mii: number, mij: number, mik: number, mjj: number, mji: number, mkj: number, mki: number;
  let q: number;
  switch (order) {
    case 'zyx': q = 0; s = -1; ni = n2; nj = n1; nk = n0; mii = m22; mij = m12; mik = m02; mjj = m11; mji = m21; mkj = m10; mki = m20; break;
    case 'xyz': q = 1; s = 1; ni = n0; nj = n1; nk = n2; mii = m00; mij = m10; mik = m20; mjj = m11; mji = m01; mkj = m12; mki = m02; break;
    case 'xzy': q = 2; s = -1; ni = n0; nj = n2; nk = n1; mii = m00; mij = m20; mik = m10; mjj = m22; mji = m02; mkj = m21; mki = m01; break;
    case 'yxz': q = 3; s = -1; ni = n1; nj = n0; nk = n2; mii = m11; mij = m01; mik = m21; mjj = m00; mji = m10; mkj = m02; mki = m12; break;
    case 'yzx': q = 4; s = 1; ni = n1; nj = n2; nk = n0; mii = m11; mij = m21; mik = m01; mjj = m22; mji = m12; mkj = m20; mki = m10; break;
    case 'zxy': q = 5; s = 1; ni = n2; nj = n0; nk = n1; mii = m22; mij = m02; mik = m12; mjj = m00; mji = m20; mkj = m01; mki = m21; break;
    default: throw eulerOrderError('getEuler/toEuler', order);
  }
  // column lengths in [2^-50, 2^50]: no overflow or underflow in the products below; zero columns
  // and extreme scales take the general path
  if (!(n0 >= EULER_N_MIN && n0 <= EULER_N_MAX && n1 >= EULER_N_MIN && n1 <= EULER_N_MAX && n2 >= EULER_N_MIN && n2 <= EULER_N_MAX)) {
    return eulerNormalized(out, m, order.charCodeAt(0) - 120, order.charCodeAt(1) - 120, order.charCodeAt(2) - 120);
  }
  const g = Math.sqrt(ni * nj);
  // (R_ii² + R_ij²)·n_i·n_j, i.e. cos²(b)·n_i·n_j
  const p = mii * mii * nj + mij * mij * ni;
  let a: number, b: number, c: number;
  if (p > GIMBAL_COS * GIMBAL_COS * ni * nj) {
    // the cosine argument is positive here: atan(y/x) is atan2(y, x) (fdlibm's atan2 computes the same)
    b = Math.atan(s * mik * g / Math.sqrt(nk * p));
    c = Math.atan2(-s * mij * ni, mii * g);
    // v = R · R_k(−c) · e_j = (R_ii·R[:, j] − R_ij·R[:, i]) / cos b; a = atan2(σ v_k, v_j)
    a = Math.atan2(s * (mii * mkj - mij * mki), mii * mjj - mij * mji);
  } else {
    b = Math.atan2(s * mik * g, Math.sqrt(nk * p));
    c = 0;
    a = Math.atan2(s * mkj, mjj);
  }
  // out[i] = a, out[j] = b, out[k] = c
  switch (q) {
    case 0: out[0] = c; out[1] = b; out[2] = a; break;
    case 1: out[0] = a; out[1] = b; out[2] = c; break;
    case 2: out[0] = a; out[1] = c; out[2] = b; break;
    case 3: out[0] = b; out[1] = a; out[2] = c; break;
    case 4: out[0] = c; out[1] = a; out[2] = b; break;
    default: out[0] = b; out[1] = c; out[2] = a; break;
  }
  return out;
}

// The extraction's general path: normalizes the columns first (zero columns count as zero).
function eulerNormalized<T extends NumArray>(out: T, m: ReadonlyNumArray, i: number, j: number, k: number): T {
  const st = 4;
  const sigma = (j - i + 3) % 3 === 1 ? 1 : -1;
  const l0 = Math.hypot(m[0], m[1], m[2]), l1 = Math.hypot(m[st], m[st + 1], m[st + 2]), l2 = Math.hypot(m[2 * st], m[2 * st + 1], m[2 * st + 2]);
  const w0 = l0 > 0 ? 1 / l0 : 0, w1 = l1 > 0 ? 1 / l1 : 0, w2 = l2 > 0 ? 1 / l2 : 0;
  // R[row][col] = m[col * st + row] / l_col
  const wi = i === 0 ? w0 : i === 1 ? w1 : w2, wj = j === 0 ? w0 : j === 1 ? w1 : w2, wk = k === 0 ? w0 : k === 1 ? w1 : w2;
  const rii = m[i * st + i] * wi, rij = m[j * st + i] * wj, rik = m[k * st + i] * wk;
  const cb = Math.sqrt(rii * rii + rij * rij);
  const b = Math.atan2(sigma * rik, cb);
  const c = cb > GIMBAL_COS ? Math.atan2(-sigma * rij, rii) : 0;
  // v = R · R_k(−c) · e_j = cos c · R[:, j] + σ sin c · R[:, i]; a = atan2(σ v_k, v_j)
  const cc = Math.cos(c), sc = sigma * Math.sin(c);
  const vj = cc * m[j * st + j] * wj + sc * m[i * st + j] * wi;
  const vk = cc * m[j * st + k] * wj + sc * m[i * st + k] * wi;
  const a = Math.atan2(sigma * vk, vj);
  out[0] = i === 0 ? a : j === 0 ? b : c;
  out[1] = i === 1 ? a : j === 1 ? b : c;
  out[2] = i === 2 ? a : j === 2 ? b : c;
  return out;
}
