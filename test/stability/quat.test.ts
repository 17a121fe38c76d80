import { describe, expect, it, vi } from 'vitest';
import { quat as glQuat } from 'gl-matrix';
import * as quat from '../../src/core/quat.js';
import { Rng } from '../../oracle/rng.js';
import { ulpF32 } from '../../oracle/ulp.js';
import { expectNoNaN, Worst } from '../oracle/assert.js';
import { report } from '../../oracle/report.js';
import * as O from '../../oracle/quat.js';

// 10^4–10^5 oracle comparisons per test: allow for a busy machine
vi.setConfig({ testTimeout: 30000 });

/** b = a·r(axis, rad) composed in double, stored as float32. */
function rotatedFrom(rng: Rng, a: ArrayLike<number>, rad: number): Float32Array {
  return Float32Array.from(O.hamilton(a, O.axisAngle(O.unit3(() => rng.normal()), rad)));
}

describe('slerp at every angle (float32 storage)', () => {
  it('angle of slerp(a, b, t) from a is t·θ to 5e-7 rad, on the great arc, unit, for θ from 1e-7 to π', () => {
    const rng = new Rng(201);
    const out = new Float32Array(4), gl = new Float32Array(4);
    const all = new Worst(), ref = new Worst(), arc = new Worst(), len = new Worst(), peer = new Worst();
    for (let decade = -7; decade <= 0; decade++) {
      const bin = new Worst();
      for (let i = 0; i < 2000; i++) {
        const phi = decade === 0 ? rng.range(1, Math.PI) : Math.pow(10, decade + rng.next());
        const a = rng.quat();
        const b = rotatedFrom(rng, a, phi);
        // the other hemisphere: shortest path must flip
        if (i % 2) b.forEach((c, k) => {
          b[k] = -c;
        });
        const t = rng.next();
        const theta = O.rotationAngleFast(a, b); // the angle between the float32 inputs
        quat.slerp(out, a, b, t);
        expectNoNaN(out, 'slerp');
        const err = Math.abs(O.rotationAngleFast(a, out) - t * theta);
        bin.add(err, [a, b, t]);
        all.add(err, [a, b, t]);
        ref.add(O.rotationAngleFast(out, O.slerpRef(a, b, t)), [a, b, t]);
        arc.add(O.offPlane(out, a, b), [a, b, t]);
        len.add(Math.abs(O.norm4(out) - 1) / ulpF32(1), [a, b, t]);
        glQuat.slerp(gl, a, b, t);
        peer.add(Math.abs(O.rotationAngleFast(a, gl) - t * theta), [a, b, t]);
      }
      bin.expectAtMost(5e-7, `slerp angle error, θ in 1e${decade}`);
      report({ module: 'quat', fn: 'slerp', inputs: `θ in [1e${decade}, 1e${decade + 1}) (π at the top), random axes and t, ± hemisphere`,
        metric: '|angle(a, slerp) − t·θ| (rad)', worst: bin.value, samples: bin.count, bound: 5e-7 });
    }
    all.expectAtMost(5e-7, 'slerp angle error');
    ref.expectAtMost(5e-7, 'slerp vs textbook formula in double');
    arc.expectAtMost(3e-7, 'slerp distance from the great circle through a and b');
    len.expectAtMost(3, 'slerp | |q| − 1 | (ulps of 1)');
    report({ module: 'quat', fn: 'slerp', inputs: '16 000 pairs, θ 1e-7..π log-spaced', metric: '|angle(a, slerp) − t·θ| (rad)', worst: all.value,
      samples: all.count, bound: 5e-7, peer: { name: 'gl-matrix slerp', worst: peer.value } });
    report({ module: 'quat', fn: 'slerp', inputs: '16 000 pairs, θ 1e-7..π log-spaced', metric: 'rotation angle to the double textbook slerp (rad)',
      worst: ref.value, samples: ref.count, bound: 5e-7 });
    report({ module: 'quat', fn: 'slerp', inputs: '16 000 pairs, θ 1e-7..π log-spaced', metric: 'relative distance from the great circle', worst: arc.value,
      samples: arc.count, bound: 3e-7 });
    report({ module: 'quat', fn: 'slerp', inputs: '16 000 pairs, θ 1e-7..π log-spaced', metric: '| |q| − 1 | in float32 ulps of 1', worst: len.value,
      samples: len.count, bound: 3 });
  });
  it('slerp(q, −q, t) is q and slerp(q, q, t) is q for every t', () => {
    const rng = new Rng(202);
    const out = new Float32Array(4);
    for (let i = 0; i < 10000; i++) {
      const q = rng.quat();
      const t = rng.range(-0.5, 1.5);
      quat.slerp(out, q, q.map((c) => -c), t);
      expect(Array.from(out)).toEqual(Array.from(q));
      quat.slerp(out, q, q, t);
      expect(Array.from(out)).toEqual(Array.from(q));
    }
  });
});

describe('nlerp: the fast tier and what it costs in angle', () => {
  it('angle error at 3.6°, 10°, 90°, 180° matches the analytic tan-law', () => {
    const rng = new Rng(203);
    const out = new Float32Array(4);
    const expected: [number, number][] = [[3.6, 1e-6], [10, 2e-5], [90, 0.016], [180, 0.14]];
    for (const [deg, near] of expected) {
      const phi = (deg * Math.PI) / 180;
      const worst = new Worst();
      for (let i = 0; i < 2000; i++) {
        const a = rng.quat();
        const b = rotatedFrom(rng, a, deg === 180 ? phi - 1e-6 : phi);
        const t = i / 1999;
        const theta = O.rotationAngleFast(a, b);
        quat.nlerp(out, a, b, t);
        worst.add(Math.abs(O.rotationAngleFast(a, out) - t * theta), [a, b, t]);
      }
      // max over t of 2|atan(t sin α / (1 − t + t cos α)) − tα|, α = φ/2
      let analytic = 0;
      for (let k = 0; k <= 20000; k++) {
        const t = k / 20000, al = phi / 2;
        analytic = Math.max(analytic, 2 * Math.abs(Math.atan2(t * Math.sin(al), 1 - t + t * Math.cos(al)) - t * al));
      }
      expect(worst.value).toBeGreaterThan(analytic * 0.9);
      expect(worst.value).toBeLessThan(analytic * 1.1 + 3e-7);
      expect(worst.value).toBeGreaterThan(near / 3);
      expect(worst.value).toBeLessThan(near * 3);
      report({ module: 'quat', fn: 'nlerp', inputs: `θ = ${deg}°, t over [0, 1]`, metric: '|angle(a, nlerp) − t·θ| (rad)', worst: worst.value,
        samples: worst.count, note: `analytic ${analytic.toPrecision(3)} rad` });
    }
  });
});

describe('angle for tiny rotations', () => {
  it('angle(a, b) at 1e-7 rad is within 1e-8 relative of the exact-product oracle', () => {
    const rng = new Rng(204);
    const worst = new Worst();
    let glNaNOrZero = 0;
    for (let i = 0; i < 10000; i++) {
      const a = rng.quat();
      const b = rotatedFrom(rng, a, 1e-7);
      const want = O.rotationAngle(a, b);
      if (want === 0) continue;
      worst.add(Math.abs(quat.angle(a, b) - want) / want, [a, b]);
      const g = glQuat.getAngle(a, b);
      if (!(g > 0)) glNaNOrZero++;
    }
    worst.expectAtMost(1e-8, 'angle at 1e-7 rad');
    report({ module: 'quat', fn: 'angle', inputs: '10^4 pairs 1e-7 rad apart', metric: 'relative error vs exact-product oracle', worst: worst.value,
      samples: worst.count, bound: 1e-8, peer: { name: 'gl-matrix getAngle', worst: glNaNOrZero, note: 'count of NaN or 0 results' } });
  });
});

describe('quaternion drift over long product chains', () => {
  it('|q| − 1 grows over 10^5 float32 products and stays at ulp level with normalize', () => {
    const rng = new Rng(205);
    const steps: Float32Array[] = [];
    for (let i = 0; i < 64; i++) steps.push(rng.quat());
    const q = new Float32Array(4), qn = new Float32Array(4);
    quat.identity(q);
    quat.identity(qn);
    let worstRaw = 0, worstNorm = 0;
    const checkpoints: number[] = [];
    for (let i = 1; i <= 100000; i++) {
      const r = steps[i & 63];
      quat.multiply(q, q, r);
      quat.normalize(qn, quat.multiply(qn, qn, r));
      const d = Math.abs(O.norm4(q) - 1);
      worstRaw = d > worstRaw ? d : worstRaw;
      const dn = Math.abs(O.norm4(qn) - 1);
      worstNorm = dn > worstNorm ? dn : worstNorm;
      if (i === 1000 || i === 10000 || i === 100000) checkpoints.push(d);
    }
    expectNoNaN(q, 'drifting q');
    expectNoNaN(qn, 'renormalized q');
    expect(worstNorm).toBeLessThanOrEqual(2 * ulpF32(1));
    expect(worstRaw).toBeGreaterThan(10 * worstNorm);
    report({ module: 'quat', fn: 'multiply', inputs: '10^5 chained products, float32, no renormalization', metric: '| |q| − 1 |', worst: worstRaw,
      samples: 100000, note: `after 1e3/1e4/1e5 products: ${checkpoints.map((c) => c.toExponential(2)).join(' / ')}` });
    report({ module: 'quat', fn: 'normalize', inputs: '10^5 chained products, normalize after each', metric: '| |q| − 1 |', worst: worstNorm,
      samples: 100000, bound: 2 * ulpF32(1) });
  });
});

describe('fromMat3 over 10^5 rotations', () => {
  it('float32 matrix → quaternion is within 3e-7 rad, also near 180° (trace ≈ −1)', () => {
    const rng = new Rng(206);
    const out = new Float32Array(4), gl = new Float32Array(4);
    const worst = new Worst(), worstNear = new Worst(), peer = new Worst();
    for (let i = 0; i < 100000; i++) {
      const near = i % 2 === 1;
      const q = near ? O.axisAngle(O.unit3(() => rng.normal()), Math.PI - (i % 8 === 1 ? 0 : Math.pow(10, rng.range(-8, -1)))) : rng.quat();
      const m = Float32Array.from(O.matrixColumnMajor(q));
      quat.fromMat3(out, m);
      const e = O.rotationAngleFast(q, out);
      (near ? worstNear : worst).add(e, q);
      glQuat.fromMat3(gl, m);
      peer.add(O.rotationAngleFast(q, gl), q);
    }
    expectNoNaN(out, 'fromMat3');
    worst.expectAtMost(3e-7, 'fromMat3 random');
    worstNear.expectAtMost(3e-7, 'fromMat3 near 180°');
    report({ module: 'quat', fn: 'fromMat3', inputs: '5·10^4 random rotations, float32 matrix', metric: 'rotation angle error (rad)', worst: worst.value,
      samples: worst.count, bound: 3e-7 });
    report({ module: 'quat', fn: 'fromMat3', inputs: '5·10^4 rotations within 1e-8..0.1 of 180° (and at 180°)', metric: 'rotation angle error (rad)',
      worst: worstNear.value, samples: worstNear.count, bound: 3e-7, peer: { name: 'gl-matrix fromMat3 (all 10^5)', worst: peer.value } });
  });
});

describe('toEuler next to gimbal lock', () => {
  it("round-trip error stays below 1e-7 rad as the middle angle approaches ±90° ('zyx')", () => {
    const rng = new Rng(207);
    const e = new Float64Array(3), back = new Float64Array(4);
    for (const delta of [1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 0]) {
      const worst = new Worst();
      for (let i = 0; i < 2000; i++) {
        const y = (i % 2 ? -1 : 1) * (Math.PI / 2 - delta);
        const q = Float32Array.from(O.euler(rng.range(-3, 3), y, rng.range(-3, 3), 'zyx'));
        quat.toEuler(e, q, 'zyx');
        quat.fromEuler(back, e[0], e[1], e[2], 'zyx');
        worst.add(O.rotationAngleFast(q, back), q);
      }
      worst.expectAtMost(1e-7, `toEuler round trip at 90° − ${delta}`);
      report({ module: 'quat', fn: 'toEuler', inputs: `zyx, pitch ±(90° − ${delta} rad)`, metric: 'rotation angle of the round trip (rad)', worst: worst.value,
        samples: worst.count, bound: 1e-7 });
    }
  });
});
