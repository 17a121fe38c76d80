/**
 * The large-world family measures what it claims: the scene puts a point about 1 m in front of an
 * eye at the given distance, inside the viewport; the pixel oracle agrees with a float64 pipeline;
 * the naive float32 pipeline's error grows with the distance while relative-to-eye and the
 * high/low split stay at the float32 floor; the timed baselines compute the same thing; the figure
 * is self-describing and drawn with readable text.
 */
import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/core/mat4.js';
import * as batch from '../../src/kernels/batch.js';
import { F64, METHODS, NAIVE, RTE, SPLIT, distances, glRelativeToEye, largeWorldFamily, largeWorldFigure, pixelOf, pixelWant, plainSplit,
  scene } from '../../bench/largeworld.js';
import { lineChartSpec } from '../../bench/figure.js';
import { renderFigure } from '../../bench/chart.js';
import { Rng } from '../../oracle/rng.js';
import { VIEWPORT, clipToPixel, exactDifference, pixel64, shaderTransform } from '../../oracle/largeworld.js';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { root } from '../../scripts/modules.js';
import { ulpError } from '../../oracle/ulp.js';

describe('large world family', () => {
  it('each scene has its point 0.4–1.6 m in front of the eye at the given distance, inside the viewport', () => {
    const rng = new Rng(3);
    for (const d of [1, 1e3, 6.4e6, 1e8]) {
      for (let i = 0; i < 50; i++) {
        const s = scene(rng, d);
        expect(Math.hypot(s.eye[0], s.eye[1], s.eye[2]) / d).toBeCloseTo(1, 6);
        let depth = 0;
        for (let k = 0; k < 3; k++) depth += (s.origin[k] - s.eye[k] + s.local[k]) * s.forward[k];
        expect(depth).toBeGreaterThan(0.4);
        expect(depth).toBeLessThan(1.6);
        const [px, py] = pixelWant(s);
        expect(px > 0 && px < VIEWPORT.width && py > 0 && py < VIEWPORT.height, `pixel ${px}, ${py}`).toBe(true);
      }
    }
  });

  it('near the origin every pipeline lands on the oracle pixel (float32 pipelines within 1e-3 px, float64 within 1e-9)', () => {
    const rng = new Rng(4);
    for (let i = 0; i < 100; i++) {
      const s = scene(rng, 1);
      const want = pixelWant(s);
      for (const m of METHODS) {
        const got = pixelOf(m, s);
        expect(Math.hypot(got[0] - want[0], got[1] - want[1]), m).toBeLessThan(m === F64 ? 1e-9 : 1e-3);
      }
    }
  });

  it('the naive error grows with the distance (over 10 px at 6.4·10^6 m); relative-to-eye and the split stay under 1e-3 px at every distance', () => {
    const fig = largeWorldFigure(8, 1);
    const line = (name: string) => fig.series.find((s) => s.name === name)!.points;
    expect(line(NAIVE).length).toBe(distances().length);
    const at = (name: string, d: number) => line(name).find((p) => Math.abs(Math.log10(p.x / d)) < 0.051)!.y;
    expect(at(NAIVE, 6.4e6)).toBeGreaterThan(10);
    expect(at(NAIVE, 1e6) / at(NAIVE, 1e2)).toBeGreaterThan(1e3);
    for (const name of [RTE, SPLIT]) for (const p of line(name)) expect(p.y, `${name} at ${p.x} m`).toBeLessThan(1e-3);
    for (const p of line(F64)) expect(p.y, `float64 at ${p.x} m`).toBeLessThan(1e-3);
  });

  it('the timed baselines compute what the raymath cases compute', () => {
    const rng = new Rng(5);
    const out = new Float32Array(16), ours = new Float32Array(16), t = new Float64Array(16);
    for (let i = 0; i < 200; i++) {
      const s = scene(rng, 6.4e6);
      const m = Float64Array.from(rng.affine());
      m[12] = s.origin[0]; m[13] = s.origin[1]; m[14] = s.origin[2];
      glRelativeToEye(out, t, m, s.eye.map((v) => -v));
      mat4.relativeToEye(ours, m, s.eye);
      for (let k = 0; k < 16; k++) expect(ulpError(out[k], ours[k]), `element ${k}`).toBeLessThanOrEqual(1);
    }
    const pts = new Float64Array(300).map(() => 6.4e6 * (rng.next() - 0.5) + rng.next());
    const h1 = new Float32Array(300), l1 = new Float32Array(300), h2 = new Float32Array(300), l2 = new Float32Array(300);
    plainSplit(h1, l1, pts);
    batch.splitHighLow(h2, l2, pts);
    expect(Array.from(h1)).toEqual(Array.from(h2));
    expect(Array.from(l1)).toEqual(Array.from(l2));
  });

  it('accuracy rows per distance band and method, and a figure with text of 12 px or more', async () => {
    const rows = largeWorldFamily.accuracy({ n: 500, seed: 1 });
    expect(new Set(rows.map((r) => r.method))).toEqual(new Set(METHODS));
    const earth = rows.filter((r) => r.regime.includes('Earth'));
    expect(earth.find((r) => r.method === NAIVE)!.max).toBeGreaterThan(10);
    expect(earth.find((r) => r.method === RTE)!.max).toBeLessThan(1e-3);
    const fig = largeWorldFigure(2, 1);
    expect(fig.x.scale).toBe('log');
    expect(fig.y.scale).toBe('log');
    expect(fig.x.unit && fig.y.unit && fig.title).toBeTruthy();
    const { svg } = await renderFigure(fig.id, lineChartSpec(fig));
    const sizes = [...svg.matchAll(/font-size="(\d+(?:\.\d+)?)px"/g)].map((m) => Number(m[1]));
    expect(sizes.length).toBeGreaterThan(10);
    expect(Math.min(...sizes)).toBeGreaterThanOrEqual(12);
  });
});

describe("README's large-world example (scripts/readme/largeworld.md)", () => {
  const template = readFileSync(join(root, 'scripts/readme/largeworld.md'), 'utf8');
  const code = /```ts\n([\s\S]*?)```/.exec(template)![1];

  /** Runs the example's code with its raymath imports bound to src; returns its constants. */
  function runExample(): Record<string, Float32Array | Float64Array | number[]> {
    const body = code.replace(/^import .*$/m, '');
    const names = ['naiveModel', 'naiveView', 'rteModel', 'rteView', 'model', 'eye', 'building', 'toBuilding'];
    return new Function('fromTranslation', 'lookAt', 'relativeToEye', `${body}\nreturn { ${names.join(', ')} };`)(mat4.fromTranslation,
      mat4.lookAt, mat4.relativeToEye);
  }

  /** Pixel of the building's local point through float32 model, view and projection, as a shader computes it. */
  function draw(model: ArrayLike<number>, view: ArrayLike<number>, local: number[]): [number, number] {
    const proj = mat4.perspective(new Float32Array(16), VIEWPORT.fovy, VIEWPORT.width / VIEWPORT.height, 0.1, 1e4);
    const w = shaderTransform(model, local[0], local[1], local[2]);
    const e = shaderTransform(view, w[0], w[1], w[2]);
    return clipToPixel(shaderTransform(proj, e[0], e[1], e[2]));
  }

  it('imports only what it uses from raymath/mat4, and the relative-to-eye drawing lands on the right pixel where the naive one does not', () => {
    expect(code).toMatch(/^import \{ fromTranslation, lookAt, relativeToEye \} from 'raymath\/mat4';$/m);
    const ex = runExample();
    const up = [0, 0, 1];
    let naive = 0, rte = 0;
    for (const local of [[0, 0, 0], [5, 5, 10], [-5, 3, 20], [2, -4, 1]]) {
      const rel = [0, 1, 2].map((k) => exactDifference(ex.building[k], ex.eye[k]) + local[k]);
      const want = pixel64(rel, [0, 0, 0], ex.toBuilding, up);
      const a = draw(ex.naiveModel, ex.naiveView, local), b = draw(ex.rteModel, ex.rteView, local);
      naive = Math.max(naive, Math.hypot(a[0] - want[0], a[1] - want[1]));
      rte = Math.max(rte, Math.hypot(b[0] - want[0], b[1] - want[1]));
    }
    expect(naive).toBeGreaterThan(1);
    expect(rte).toBeLessThan(1e-3);
  });

  it('as the camera orbits the building, the naive image jumps and the relative-to-eye image moves smoothly', () => {
    const building = Float64Array.of(6378137, 0, 0), model = mat4.fromTranslation(new Float64Array(16), building);
    const up = [0, 0, 1], local = [5, 5, 10];
    const track = (rteWay: boolean): [number, number][] => {
      const out: [number, number][] = [];
      for (let i = 0; i < 200; i++) {
        const a = (i / 200) * 0.2; // 0.2 rad of the orbit, 50 m from the building
        const eye = Float64Array.of(building[0] + 50 * Math.cos(a), 50 * Math.sin(a), 20);
        if (rteWay) {
          const v = mat4.lookAt(new Float32Array(16), [0, 0, 0], [building[0] - eye[0], -eye[1], -eye[2]], up);
          out.push(draw(mat4.relativeToEye(new Float32Array(16), model, eye), v, local));
        } else {
          out.push(draw(Float32Array.from(model), mat4.lookAt(new Float32Array(16), eye, building, up), local));
        }
      }
      return out;
    };
    // the largest jump between consecutive frames against the smallest: a smooth path has no outlier steps
    const steps = (t: [number, number][]) => t.slice(1).map((p, i) => Math.hypot(p[0] - t[i][0], p[1] - t[i][1]));
    const rte = steps(track(true)), naive = steps(track(false));
    expect(Math.max(...rte) / Math.min(...rte)).toBeLessThan(1.5);
    expect(Math.max(...naive)).toBeGreaterThan(5 * Math.max(...rte));
  });
});
