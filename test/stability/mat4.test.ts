/**
 * Where 4×4 methods fail: inverses of ill-conditioned and singular matrices, decomposition under
 * extreme and negative scale, look-at with up (nearly) parallel to the view, Euler extraction near
 * gimbal lock.
 */
import { describe, expect, it } from 'vitest';
import { mat4 as glMat4 } from 'gl-matrix';
import * as mat4 from '../../src/core/mat4.js';
import * as mat3 from '../../src/core/mat3.js';
import { conditionVersus } from '../../oracle/condition.js';
import type { EulerOrder } from '../../src/core/mat4.js';
import { Rng } from '../../oracle/rng.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/mat.js';
import { GL_MATRIX } from '../glmatrix/peers.js';

const U = 2 ** -24;

/** M = U·diag·Vᵀ with singular values 1 … 1/κ (log-spaced), rounded to float32. */
function withCondition(rng: Rng, kappa: number): Float32Array {
  const s = [0, 1, 2, 3].map((k) => Math.pow(kappa, -k / 3));
  return Float32Array.from(O.colMajorOf(O.fromSVD(O.randomOrthogonal(rng, 4), s, O.randomOrthogonal(rng, 4))));
}

describe('invert against the condition number', () => {
  it('residual ‖M·M⁻¹ − I‖ stays below 2·κ∞·u for κ = 1e2..1e8', () => {
    const rng = new Rng(701);
    const out = new Float32Array(16), g = new Float32Array(16);
    const rows: string[] = [];
    for (const kappa of [1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8]) {
      const resid = new Worst(), ratio = new Worst(), glResid = new Worst();
      let nulls = 0;
      const n = 150;
      for (let i = 0; i < n; i++) {
        const m = withCondition(rng, kappa);
        const M = O.rowsOf(m, 4);
        const rho = O.componentwiseCond(M);
        const kInf = O.condInf(M);
        const inv = mat4.invert(out, m);
        if (glMat4.invert(g, m)) glResid.add(O.maxAbsDiff(O.mul(M, O.rowsOf(g, 4)), O.identityRows(4)), m);
        if (inv === null) {
          nulls++;
          // null only when the componentwise condition is at least within 16× of 2^24
          expect(rho).toBeGreaterThan(2 ** 24 / 16);
          continue;
        }
        // every matrix within float32 rounding of singular (ρ ≥ 2^24) must be null
        expect(rho).toBeLessThan(2 ** 24);
        expectNoNaN(out, 'invert');
        const r = O.maxAbsDiff(O.mul(M, O.rowsOf(out, 4)), O.identityRows(4));
        resid.add(r, m);
        ratio.add(r / (kInf * U), m);
      }
      ratio.expectAtMost(2, `residual / (κ∞·u) at κ = ${kappa}`);
      if (kappa <= 1e6) expect(nulls).toBe(0);
      // at κ₂ = 1e8 most, not all, have ρ ≥ 2^24 (ρ ≤ κ∞); the exact rule is tested against the exact oracle below
      if (kappa >= 1e8) expect(nulls).toBeGreaterThan(0.75 * n);
      rows.push(`κ=${kappa}: worst residual ${resid.value.toExponential(2)}, nulls ${nulls}/${n}, gl-matrix residual ${glResid.value.toExponential(2)}`);
      report({
        module: 'mat4', fn: 'invert', inputs: `150 matrices U·diag·Vᵀ with κ₂ = ${kappa.toExponential(0)}, float32`,
          metric: 'max |M·M⁻¹ − I| (non-null results)', worst: resid.value, samples: resid.count,
        peer: { name: GL_MATRIX, worst: glResid.value, note: 'never null' }, note: `${nulls}/${n} null`,
      });
    }
    expect(rows.length).toBe(7);
    if (process.env.RAYMATH_VERBOSE) console.log(rows.join('\n'));
  });

  it('the null rule is invariant under scaling by 2^±100 and by diagonal row/column scaling', () => {
    const rng = new Rng(702);
    const out = new Float32Array(16);
    for (let i = 0; i < 300; i++) {
      const kappa = Math.pow(10, rng.range(2, 9));
      const m = withCondition(rng, kappa);
      const base = mat4.invert(out, m) === null;
      for (const s of [2 ** -100, 2 ** 100]) {
        const ms = m.map((x) => x * s);
        expect(mat4.invert(out, ms) === null).toBe(base);
      }
      // scale rows by 2^a and columns by 2^b: same componentwise condition
      const d = [0, 1, 2, 3].map(() => 2 ** rng.int(60) / 2 ** 30), e = [0, 1, 2, 3].map(() => 2 ** rng.int(60) / 2 ** 30);
      const md = m.map((x, k) => x * d[k % 4] * e[k >> 2]);
      const rho = O.componentwiseCond(O.rowsOf(m, 4));
      if (rho < 2 ** 24 / 16) expect(mat4.invert(out, md)).not.toBeNull();
      if (rho >= 2 ** 24) expect(mat4.invert(out, md)).toBeNull();
    }
  });

  it('exactly singular float32 matrices (rank 1..3) are null; invertAffine agrees on affine ones', () => {
    const rng = new Rng(703);
    const out = new Float32Array(16);
    for (let i = 0; i < 500; i++) {
      const rank = 1 + rng.int(3);
      // integer outer products: exact in float32 and in double
      const m = new Float32Array(16);
      for (let k = 0; k < rank; k++) {
        const u = [0, 1, 2, 3].map(() => rng.int(7) - 3), v = [0, 1, 2, 3].map(() => rng.int(7) - 3);
        for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) m[c * 4 + r] += u[r] * v[c];
      }
      expect(mat4.invert(out, m)).toBeNull();
      const a = m.slice();
      a[3] = a[7] = a[11] = 0;
      a[15] = 1;
      a[12] = 5;
      const lin = O.linearPart(O.rowsOf(a, 4));
      if (O.exactDet(lin) === 0) expect(mat4.invertAffine(out, a)).toBeNull();
    }
  });
});

describe('the null rule of invert is ρ(|A⁻¹||A|) ≥ 2^24, against an exact oracle', () => {
  const L = 2 ** 24;
  const bidiagonal4 = (K: number) => Float32Array.of(1, K, 0, 0, 0, 1, K, 0, 0, 0, 1, K, 0, 0, 0, 1);
  const bidiagonal3 = (K: number) => Float32Array.of(1, K, 0, 0, 1, K, 0, 0, 1);
  const Ks = [2, 100, 2900, 1e4, 1e5, 1e6, 1e7];

  it('mat4.invert inverts the unit lower-bidiagonal matrix (ρ = 1) for K up to 1e7', () => {
    for (const K of Ks) {
      expect(conditionVersus(O.rowsOf(bidiagonal4(K), 4), L)).toBe('below');
      expect(mat4.invert(new Float32Array(16), bidiagonal4(K)), `K = ${K}`).not.toBeNull();
    }
  });
  it('mat3.invert inverts the unit lower-bidiagonal 3×3 for K up to 1e12', () => {
    for (const K of [...Ks, 1.6e7, 1e9, 1e12]) {
      expect(conditionVersus(O.rowsOf(bidiagonal3(K), 3), L)).toBe('below');
      expect(mat3.invert(new Float32Array(9), bidiagonal3(K)), `K = ${K}`).not.toBeNull();
    }
  });
  it('invertAffine and normalMatrix decide as invert on the bidiagonal 3×3 in an affine 4×4', () => {
    for (const K of Ks) {
      const a = mat4.create();
      a[1] = K; a[6] = K; a[12] = 3;
      expect(mat4.invertAffine(new Float32Array(16), a)).not.toBeNull();
      expect(mat4.invert(new Float32Array(16), a)).not.toBeNull();
      const nm = mat4.normalMatrix(new Float64Array(9), a);
      // the inverse transpose (det = 1), not the cofactor fallback: the same matrix here, so check a product
      const lin = Float64Array.of(1, K, 0, 0, 1, K, 0, 0, 1);
      expect(mat3.equals(mat3.multiply(new Float64Array(9), mat3.transpose(new Float64Array(9), nm), lin), mat3.create(), 1e-9)).toBe(true);
    }
  });
  it('mat4.invert is null exactly when the exact ρ is at least 2^24 (250 random matrices near the bound)', () => {
    const rng = new Rng(721);
    const out = new Float32Array(16);
    let below = 0, above = 0;
    for (let i = 0; i < 250; i++) {
      const kappa = 10 ** rng.range(6, 9);
      const s = [1, 10 ** rng.range(0, Math.log10(kappa)), 10 ** rng.range(0, Math.log10(kappa)), kappa].map((x) => 1 / x);
      const m = Float32Array.from(O.colMajorOf(O.fromSVD(O.randomOrthogonal(rng, 4), s, O.randomOrthogonal(rng, 4))));
      const c = conditionVersus(O.rowsOf(m, 4), L);
      const inv = mat4.invert(out, m);
      if (c === 'below') { below++; expect(inv).not.toBeNull(); }
      if (c === 'above') { above++; expect(inv).toBeNull(); }
    }
    expect(below).toBeGreaterThan(60);
    expect(above).toBeGreaterThan(60);
  });
  it('mat3.invert and mat4.invertAffine are null exactly when the exact ρ of the 3×3 is at least 2^24', () => {
    const rng = new Rng(722);
    let below = 0, above = 0;
    for (let i = 0; i < 400; i++) {
      const kappa = 10 ** rng.range(6, 9);
      const s = [1, 10 ** rng.range(0, Math.log10(kappa)), kappa].map((x) => 1 / x);
      const R = O.fromSVD(O.randomOrthogonal(rng, 3), s, O.randomOrthogonal(rng, 3));
      const m3 = Float32Array.from(O.colMajorOf(R));
      const a = Float32Array.of(m3[0], m3[1], m3[2], 0, m3[3], m3[4], m3[5], 0, m3[6], m3[7], m3[8], 0, 1, 2, 3, 1);
      const c = conditionVersus(O.rowsOf(m3, 3), L);
      const r3 = mat3.invert(new Float32Array(9), m3), ra = mat4.invertAffine(new Float32Array(16), a), r4 = mat4.invert(new Float32Array(16), a);
      expect(ra === null).toBe(r3 === null);
      expect(r4 === null).toBe(r3 === null);
      if (c === 'below') { below++; expect(r3).not.toBeNull(); }
      if (c === 'above') { above++; expect(r3).toBeNull(); }
    }
    expect(below).toBeGreaterThan(100);
    expect(above).toBeGreaterThan(100);
  });
});

describe('invertAffine and mat3.invert', () => {
  it("invertAffine's linear part is mat3.invert bit for bit (10^4 random, condition 1..1e9)", () => {
    const rng = new Rng(723);
    for (let i = 0; i < 10000; i++) {
      const kappa = 10 ** rng.range(0, 9);
      const R = O.fromSVD(O.randomOrthogonal(rng, 3), [1, 10 ** rng.range(0, Math.log10(kappa)), kappa].map((x) => 1 / x), O.randomOrthogonal(rng, 3));
      const m3 = Float32Array.from(O.colMajorOf(R));
      const a = Float32Array.of(m3[0], m3[1], m3[2], 0, m3[3], m3[4], m3[5], 0, m3[6], m3[7], m3[8], 0, 1, 2, 3, 1);
      const r3 = mat3.invert(new Float32Array(9), m3), ra = mat4.invertAffine(new Float32Array(16), a);
      expect(ra === null).toBe(r3 === null);
      if (r3 && ra) expect([ra[0], ra[1], ra[2], ra[4], ra[5], ra[6], ra[8], ra[9], ra[10]]).toEqual(Array.from(r3));
    }
  });
});

describe('decompose under extreme and negative scale', () => {
  it('recovers R·D (D = the sign flips that keep det R = +1) for scales 1e-4..1e4 in all 8 sign patterns', () => {
    const rng = new Rng(711);
    const worst = new Worst(), glWorst = new Worst();
    const q = new Float32Array(4), t = new Float32Array(3), s = new Float32Array(3), gq = new Float32Array(4);
    for (let i = 0; i < 8000; i++) {
      const pattern = i % 8;
      const tq = rng.quat();
      const sc = [0, 1, 2].map((k) => Math.fround(Math.abs(rng.logMagnitude(-4, 4)) * ((pattern >> k) & 1 ? -1 : 1)));
      const R = O.quatRows(tq);
      const m = Float32Array.from(O.colMajorOf(O.affineRows(R.map((row) => row.map((v, j) => v * sc[j])), [1, 2, 3])));
      mat4.decompose(q, t, s, m);
      expectNoNaN(q, 'q');
      const neg = sc.filter((x) => x < 0).length % 2 === 1;
      expect(s[0] < 0).toBe(neg);
      for (let k = 0; k < 3; k++) expect(Math.abs(Math.abs(s[k]) - Math.abs(sc[k]))).toBeLessThanOrEqual(3e-7 * Math.abs(sc[k]));
      const D = [0, 1, 2].map((k) => Math.sign(sc[k]) * Math.sign(s[k]));
      const want = R.map((row) => row.map((v, j) => v * D[j]));
      worst.add(O.maxAbsDiff(O.quatRows(q), want), [tq, sc]);
      if (pattern === 0) {
        glMat4.getRotation(gq, m);
        glWorst.add(Math.abs(Math.hypot(...gq) - 1), [tq, sc]);
      }
    }
    worst.expectAtMost(1e-6, 'decompose rotation');
    expect(glWorst.value).toBeGreaterThan(0.5);
    report({ module: 'mat4', fn: 'decompose', inputs: '8000 R·S, |s| 1e-4..1e4, all 8 sign patterns', metric: 'max |R(q) − R·D|', worst: worst.value,
      samples: worst.count, bound: 1e-6, peer: { name: GL_MATRIX, worst: glWorst.value, note: 'worst | |q| − 1 | of getRotation, positive scales only' } });
  });
});

describe('lookAt with up (nearly) parallel to the view', () => {
  it('stays orthonormal and keeps the view direction for up within 1e-6 rad of it', () => {
    const rng = new Rng(721);
    const ortho = new Worst(), fwd = new Worst(), glOrtho = new Worst();
    const m = new Float32Array(16), g = new Float32Array(16);
    for (let i = 0; i < 4000; i++) {
      const eye = rng.vec3(-10, 10);
      const dir = rng.unitVec3();
      const target = Float32Array.of(eye[0] + 3 * dir[0], eye[1] + 3 * dir[1], eye[2] + 3 * dir[2]);
      const f = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
      const fl = Math.hypot(...f);
      const fu = f.map((x) => x / fl);
      // a unit vector perpendicular to f, then up = ±f tilted by angle a toward it
      const p0 = Math.abs(fu[0]) < 0.6 ? [1, 0, 0] : [0, 1, 0];
      const d0 = p0[0] * fu[0] + p0[1] * fu[1] + p0[2] * fu[2];
      const pp = p0.map((x, k) => x - d0 * fu[k]);
      const pl = Math.hypot(...pp);
      const a = [0, 1e-8, 1e-7, 1e-6][i % 4], sense = i % 8 < 4 ? 1 : -1;
      const up = fu.map((x, k) => sense * Math.cos(a) * x + Math.sin(a) * pp[k] / pl);
      mat4.lookAt(m, eye, target, up);
      expectNoNaN(m, 'lookAt');
      const R = O.linearPart(O.rowsOf(m, 4));
      ortho.add(O.orthoError(R), [eye, target, up]);
      fwd.add(Math.max(Math.abs(-m[2] - fu[0]), Math.abs(-m[6] - fu[1]), Math.abs(-m[10] - fu[2])), [eye, target, up]);
      glMat4.lookAt(g, eye, target, up);
      glOrtho.add(O.orthoError(O.linearPart(O.rowsOf(g, 4))), [eye, target, up]);
    }
    ortho.expectAtMost(2.5e-7, 'lookAt orthonormality');
    fwd.expectAtMost(1.2e-7, 'lookAt forward row');
    expect(glOrtho.value).toBeGreaterThan(0.5);
    report({ module: 'mat4', fn: 'lookAt', inputs: '4000 views with up at 0, 1e-8, 1e-7, 1e-6 rad from ±view', metric: 'max |RᵀR − I|', worst: ortho.value,
      samples: ortho.count, bound: 2.5e-7, peer: { name: GL_MATRIX, worst: glOrtho.value, note: 'zero rows when up is exactly parallel' } });
  });

  it('an up vector tilted well above the threshold (1e-5 rad) is honoured: right ⊥ up', () => {
    const m = mat4.lookAt(new Float64Array(16), [0, 0, 0], [0, 0, -1], [Math.sin(1e-5), 0, Math.cos(1e-5)]);
    // right = f × up lies along ±Y, screen-up along +X tilt direction
    expect(Math.abs(m[0] * Math.sin(1e-5) + m[8] * Math.cos(1e-5))).toBeLessThan(1e-12);
    expect(m[5]).toBeCloseTo(0, 6);
  });
});

describe('Euler extraction near gimbal lock', () => {
  const ORDERS: EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];

  /** Textbook zyx extraction: both outer angles from atan2 of the small entries (no recomputation). */
  function naiveZYX(m: ArrayLike<number>): number[] {
    const r20 = m[2], r21 = m[6], r22 = m[10], r10 = m[1], r00 = m[0];
    return [Math.atan2(r21, r22), Math.asin(Math.max(-1, Math.min(1, -r20))), Math.atan2(r10, r00)];
  }

  it('round trip stays at float32 level as the middle angle approaches ±90°', () => {
    const rng = new Rng(731);
    const m = new Float32Array(16), back = new Float32Array(16), e = new Float64Array(3);
    for (const delta of [1e-2, 1e-4, 1e-6, 1e-7, 1e-8, 0]) {
      const ours = new Worst(), naive = new Worst();
      for (const order of ORDERS) {
        const mid = order.charCodeAt(1) - 120;
        for (let i = 0; i < 500; i++) {
          const ang = [rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3)];
          ang[mid] = (i % 2 ? 1 : -1) * (Math.PI / 2 - delta);
          mat4.fromEuler(m, ang[0], ang[1], ang[2], order);
          mat4.getEuler(e, m, order);
          mat4.fromEuler(back, e[0], e[1], e[2], order);
          let err = 0;
          for (let k = 0; k < 11; k++) err = Math.max(err, Math.abs(back[k] - m[k]));
          ours.add(err, [order, ang]);
          if (order === 'zyx') {
            const n = naiveZYX(m);
            mat4.fromEuler(back, n[0], n[1], n[2], 'zyx');
            let en = 0;
            for (let k = 0; k < 11; k++) en = Math.max(en, Math.abs(back[k] - m[k]));
            naive.add(en, ang);
          }
        }
      }
      ours.expectAtMost(3e-7, `getEuler round trip at δ = ${delta}`);
      report({ module: 'mat4', fn: 'getEuler', inputs: `3000 rotations, middle angle ±(π/2 − ${delta}), all orders`, metric: 'max |fromEuler(getEuler(M)) − M|',
        worst: ours.value, samples: ours.count, bound: 3e-7, peer: { name: 'textbook atan2/asin (zyx)', worst: naive.value } });
      if (delta === 1e-4) expect(naive.value).toBeGreaterThan(10 * ours.value);
    }
  });
});
