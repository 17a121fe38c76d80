/**
 * The demo page in a real Chromium (Debian's, driven by playwright-core): it loads without a
 * console or page error, draws a non-blank canvas, and reports the same overlap pairs and the same
 * picking hit for a fixed seed and time as the scene module computes here in Node.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { existsSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { launch } from './chromium.js';
import { buildDemo, findRoot, serveDocs, type DocsServer } from '../../docs/demo/build.js';
import { HEIGHT, WIDTH, createScene, frameAt, pick, project } from '../../docs/demo/scene.js';
import { MESH_CENTER, pickMesh } from '../../docs/demo/scene.js';
import { createCullCamera, cullingAt } from '../../docs/demo/scene.js';
import { KNOT_RADIAL, KNOT_TUBULAR, knotMesh, pickKnot, type KnotMesh } from '../../docs/demo/scene.js';

const SEED = 7;
const T = 2.25;

interface PageState {
  seed: number;
  t: number;
  paused: boolean;
  frames: number;
  broadPairs: [number, number][];
  satPairs: [number, number][];
  allPairs: number;
  pick: { px: number; py: number; box: number; name: string | null; distance: number; point: number[] | null; footprint: number | null } | null;
  meshPick: {
    px: number;
    py: number;
    boxDistance: number | null;
    triangle: number;
    t: number | null;
    barycentric: number[] | null;
    point: number[] | null;
  } | null;
  cull?: { total: number; kept: number; mask: number[] };
  knot?: { triangles: number; buildMs: number; castRays: number; castMs: number };
  knotPick: { px: number; py: number; triangle: number; t: number | null; barycentric: number[] | null } | null;
  knotPickUs?: number;
  knotPickRepeats?: number;
}

/** The pixels under the knot's centre line at `count` evenly spaced rings of its tube (the mean of each ring's vertices). */
function knotPixels(knot: KnotMesh, count: number): [number, number][] {
  const scene = createScene(SEED);
  const out: [number, number][] = [];
  for (let r = 0; r < count; r++) {
    const ring = Math.floor((r * KNOT_TUBULAR) / count);
    const c = [0, 0, 0];
    for (let j = 0; j < KNOT_RADIAL; j++) for (let k = 0; k < 3; k++) c[k] += knot.positions[3 * (ring * KNOT_RADIAL + j) + k] / KNOT_RADIAL;
    const p = project(scene, c)!;
    out.push([Math.floor(p[0]), Math.floor(p[1])]);
  }
  return out;
}

const root = findRoot();
let server: DocsServer;
let browser: BrowserContext;
let page: Page;
let closeBrowser: (() => Promise<void>) | undefined;
const problems: string[] = [];
/** The knot pixel the screenshot shows picked (set by the knot test): ring SHOT_RING of knotPixels. */
let shotKnotPixel: [number, number] | null = null;
const SHOT_RING = 2;

beforeAll(async () => {
  await buildDemo(root);
  server = await serveDocs(0, root);
  const launched = await launch({ width: 1200, height: 900 });
  browser = launched.browser;
  closeBrowser = launched.close;
  page = browser.pages()[0] ?? (await browser.newPage());
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`console.${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()}`));
  await page.goto(`${server.demoUrl}?seed=${SEED}&t=${T}&paused`, { waitUntil: 'load' });
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
});

afterAll(async () => {
  await closeBrowser?.();
  await server?.close();
});

async function state(): Promise<PageState> {
  return page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { raymathDemo: unknown }).raymathDemo)) as PageState);
}

describe('demo page in Chromium', () => {
  it('loads with no console error, warning or page error', async () => {
    expect(problems).toEqual([]);
    const s = await state();
    expect(s.seed).toBe(SEED);
    expect(s.t).toBe(T);
    expect(s.paused).toBe(true);
  });

  it('draws a canvas that is not blank: many distinct colours, lit pixels well above the background', async () => {
    const stats = await page.evaluate(() => {
      const c = document.getElementById('scene') as HTMLCanvasElement;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set<number>();
      let lit = 0,
        sum = 0,
        sumSq = 0;
      for (let i = 0; i < d.length; i += 4) {
        const lum = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
        sum += lum;
        sumSq += lum * lum;
        if (lum > 60) lit++;
        colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      }
      const n = d.length / 4;
      const mean = sum / n;
      return { width: c.width, height: c.height, colours: colours.size, litFraction: lit / n, std: Math.sqrt(sumSq / n - mean * mean) };
    });
    expect(stats.width).toBe(WIDTH);
    expect(stats.height).toBe(HEIGHT);
    expect(stats.colours).toBeGreaterThan(200);
    expect(stats.litFraction).toBeGreaterThan(0.03);
    expect(stats.std).toBeGreaterThan(10);
  });

  it('reports the broad-phase and SAT pairs Node computes from the same scene module', async () => {
    const frame = frameAt(createScene(SEED), T);
    const s = await state();
    expect(s.allPairs).toBe(frame.allPairs);
    expect(s.broadPairs).toEqual(frame.broadPairs);
    expect(s.satPairs).toEqual(frame.satPairs);
    // the frame is chosen so both phases do something: the SAT rejects some broad-phase pairs, keeps others
    expect(frame.satPairs.length).toBeGreaterThan(0);
    expect(frame.satPairs.length).toBeLessThan(frame.broadPairs.length);
    expect(await page.textContent('#sat-count')).toBe(String(frame.satPairs.length));
    expect(await page.textContent('#broad-count')).toBe(String(frame.broadPairs.length));
  });

  it('culls the same boxes as Node computes from the same scene (batch.cullBoxes), and shows N boxes → K kept', async () => {
    const culling = cullingAt(createCullCamera(), frameAt(createScene(SEED), T));
    const s = await state();
    expect(s.cull).toBeDefined();
    expect(s.cull!.total).toBe(culling.total);
    expect(s.cull!.kept).toBe(culling.kept);
    expect(s.cull!.mask).toEqual(Array.from(culling.mask));
    // the frame is chosen so the frustum does something: some boxes kept, some culled
    expect(culling.kept).toBeGreaterThan(0);
    expect(culling.kept).toBeLessThan(culling.total);
    expect(await page.textContent('#cull-total')).toBe(String(culling.total));
    expect(await page.textContent('#cull-kept')).toBe(String(culling.kept));
  });

  it('a click on a known pixel reports the hit box and distance Node computes', async () => {
    const scene = createScene(SEED);
    const frame = frameAt(scene, T);
    // the pixel under box A's centre: the ray passes through A, so it hits A or a box in front of it
    const at = project(scene, frame.boxes[0].center)!;
    const px = Math.floor(at[0]),
      py = Math.floor(at[1]);
    const expected = pick(scene, frame, px, py);
    expect(expected.box).toBeGreaterThanOrEqual(0);
    expect(Number.isFinite(expected.distance)).toBe(true);
    await page.locator('#scene').click({ position: { x: px + 0.5, y: py + 0.5 } });
    const s = await state();
    expect(s.pick).not.toBeNull();
    const got = s.pick!;
    expect([got.px, got.py]).toEqual([px, py]);
    expect(got.box).toBe(expected.box);
    expect(got.name).toBe(expected.name);
    expect(got.distance).toBeCloseTo(expected.distance, 9);
    for (let i = 0; i < 3; i++) expect(got.point![i]).toBeCloseTo(expected.point![i], 9);
    expect(got.footprint).toBeCloseTo(expected.footprint!, 12);
    expect(await page.textContent('#pick')).toContain(`box ${expected.name} at distance ${expected.distance.toFixed(4)}`);
    // a pixel in the empty sky misses everything, on both sides
    const miss = pick(scene, frame, 5, 5);
    expect(miss.box).toBe(-1);
    await page.locator('#scene').click({ position: { x: 5.5, y: 5.5 } });
    expect((await state()).pick!.box).toBe(-1);
    // leave the hit marked for the screenshot
    await page.locator('#scene').click({ position: { x: px + 0.5, y: py + 0.5 } });
    expect(problems).toEqual([]);
  });

  it('a click on the icosphere picks the triangle, t and barycentrics Node computes (box test, then the BVH), with the time of the pick shown', async () => {
    const scene = createScene(SEED);
    const at = project(scene, [MESH_CENTER[0] + 0.23, MESH_CENTER[1] + 0.31, MESH_CENTER[2] + 0.4])!;
    const px = Math.floor(at[0]),
      py = Math.floor(at[1]);
    const expected = pickMesh(scene, px, py);
    expect(expected.triangle).toBeGreaterThanOrEqual(0);
    await page.locator('#scene').click({ position: { x: px + 0.5, y: py + 0.5 } });
    const got = (await state()).meshPick!;
    expect(got).not.toBeNull();
    expect([got.px, got.py]).toEqual([px, py]);
    // JSON carries every finite double exactly: the page's numbers are Node's, bit for bit
    expect(got.triangle).toBe(expected.triangle);
    expect(got.t).toBe(expected.t);
    expect(got.boxDistance).toBe(expected.boxDistance);
    expect(got.barycentric).toEqual(expected.barycentric);
    expect(got.point).toEqual(expected.point);
    expect(await page.textContent('#mesh-pick')).toContain(`triangle ${expected.triangle} at t = ${expected.t.toFixed(4)}`);
    expect(await page.textContent('#mesh-pick')).toMatch(/picked in \d+\.\d µs/);
    // a pixel in the sky misses the mesh's box: no triangle tested
    await page.locator('#scene').click({ position: { x: 5.5, y: 5.5 } });
    const miss = (await state()).meshPick!;
    expect(miss.triangle).toBe(-1);
    expect(pickMesh(scene, 5, 5).boxDistance).toBe(Infinity);
    await page.locator('#scene').click({ position: { x: px + 0.5, y: py + 0.5 } });
    expect(problems).toEqual([]);
  });

  it("the 10⁶-triangle knot: pointer picks at several pixels are Node's bvh.intersectRay (index and t bit for bit), time per pick shown", async () => {
    const scene = createScene(SEED);
    const knot = knotMesh();
    const s = await state();
    expect(s.knot).toBeDefined();
    expect(s.knot!.triangles).toBe(1_000_000);
    expect(s.knot!.castRays).toBe((WIDTH / 2) * (HEIGHT / 2));
    expect(await page.textContent('#knot-build')).toMatch(/^1000000 triangles, bvh\.fromTriangles in \d+ ms; drawn by 86400 rays/);
    // points on the centre line (hits, some through the front strand and some the back), and a sky pixel (a miss)
    const pixels = [...knotPixels(knot, 9), [5, 5] as [number, number]];
    let hits = 0;
    for (const [px, py] of pixels) {
      const expected = pickKnot(scene, knot, px, py);
      if (expected.triangle >= 0) hits++;
      await page.locator('#scene').hover({ position: { x: px + 0.5, y: py + 0.5 } });
      const got = (await state()).knotPick!;
      expect(got).not.toBeNull();
      expect([got.px, got.py]).toEqual([px, py]);
      // JSON carries every finite double exactly (a miss's Infinity arrives as null)
      expect(got.triangle).toBe(expected.triangle);
      expect(got.t).toBe(expected.triangle < 0 ? null : expected.t);
      expect(got.barycentric).toEqual(expected.barycentric);
      const text = await page.textContent('#knot-pick');
      expect(text).toContain(expected.triangle < 0 ? 'no triangle hit' : `triangle ${expected.triangle} at t = ${expected.t.toFixed(4)}`);
      expect(text).toMatch(/; \d+\.\d\d µs per pick \(mean of \d+ picks of this ray\)$/);
      expect((await state()).knotPickUs!).toBeGreaterThan(0);
    }
    expect(hits).toBe(9);
    shotKnotPixel = pixels[SHOT_RING];
    expect(problems).toEqual([]);
  });

  it('shows the speed-vs-accuracy chart when docs/bench has it, and says so when it does not', async () => {
    const chart = existsSync(join(root, 'docs', 'bench', 'overview.svg'));
    const img = page.locator('#chart img');
    if (chart) {
      await img.waitFor({ state: 'attached' });
      await page.waitForFunction(() => (document.querySelector('#chart img') as HTMLImageElement | null)?.complete === true);
      expect(await img.evaluate((el) => (el as HTMLImageElement).naturalWidth)).toBeGreaterThan(0);
      expect(await img.getAttribute('src')).toBe('../bench/overview.svg');
    } else {
      expect(await img.count()).toBe(0);
      expect(await page.textContent('#chart')).toContain('has not been generated yet');
    }
    expect(problems).toEqual([]);
  });

  it('fits a narrow window: the canvas shrinks with it and a click still lands on its pixel', async () => {
    await page.setViewportSize({ width: 360, height: 740 });
    try {
      const m = await page.evaluate(() => {
        const c = document.getElementById('scene') as HTMLCanvasElement;
        return {
          canvas: c.getBoundingClientRect().width,
          page: document.documentElement.scrollWidth,
          window: window.innerWidth,
          ratio: c.clientWidth / c.clientHeight,
        };
      });
      expect(m.canvas).toBeLessThanOrEqual(m.window);
      expect(m.page).toBeLessThanOrEqual(m.window);
      expect(m.ratio).toBeCloseTo(WIDTH / HEIGHT, 1);
      // a click at the displayed position of box A's centre picks what Node picks at that pixel
      const scene = createScene(SEED);
      const frame = frameAt(scene, T);
      const at = project(scene, frame.boxes[0].center)!;
      const box = await page.locator('#scene').evaluate((el) => ({ w: (el as HTMLCanvasElement).clientWidth, h: (el as HTMLCanvasElement).clientHeight }));
      const x = ((Math.floor(at[0]) + 0.5) * box.w) / WIDTH,
        y = ((Math.floor(at[1]) + 0.5) * box.h) / HEIGHT;
      await page.locator('#scene').click({ position: { x, y } });
      const got = (await state()).pick!;
      const expected = pick(scene, frame, got.px, got.py);
      // one displayed pixel covers WIDTH / w drawing pixels, and the click lands on a whole displayed pixel
      const slack = Math.ceil(WIDTH / box.w);
      expect(box.w).toBeLessThan(WIDTH / 2);
      expect(Math.abs(got.px - Math.floor(at[0]))).toBeLessThanOrEqual(slack);
      expect(Math.abs(got.py - Math.floor(at[1]))).toBeLessThanOrEqual(slack);
      expect(got.box).toBe(expected.box);
    } finally {
      await page.setViewportSize({ width: 1200, height: 900 });
      // leave box A's hit marked for the screenshot
      const scene = createScene(SEED);
      const at = project(scene, frameAt(scene, T).boxes[0].center)!;
      await page.locator('#scene').click({ position: { x: Math.floor(at[0]) + 0.5, y: Math.floor(at[1]) + 0.5 } });
    }
    expect(problems).toEqual([]);
  });

  // to dist/ by default, so a test run leaves the tree clean; RAYMATH_SCREENSHOT=docs replaces the
  // committed docs/demo/screenshot.png that the README shows: the scene (the canvas), at its size
  const shot = process.env.RAYMATH_SCREENSHOT === 'docs' ? join(root, 'docs', 'demo', 'screenshot.png') : join(root, 'dist', 'demo', 'screenshot.png');
  it(`saves a screenshot to ${process.env.RAYMATH_SCREENSHOT === 'docs' ? 'docs' : 'dist'}/demo/screenshot.png`, async () => {
    const file = shot;
    mkdirSync(dirname(file), { recursive: true });
    rmSync(file, { force: true });
    // the pointer on the knot: its picked triangle ringed (the box pick of the click stays)
    if (shotKnotPixel !== null) await page.locator('#scene').hover({ position: { x: shotKnotPixel[0] + 0.5, y: shotKnotPixel[1] + 0.5 } });
    await page.locator('#scene').screenshot({ path: file });
    expect(existsSync(file)).toBe(true);
  });
});
