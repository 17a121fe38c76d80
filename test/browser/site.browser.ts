/**
 * The documentation site (`npm run docs`, dist/site) in a real Chromium: every page reachable from
 * the front page loads with no console error, page error or failed request, every link and image
 * on it points to a file of the site, and the guides, the API reference of every module, the
 * interactive chart (with tooltips of the exact figures) and the demo are there.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { dirname, extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { BrowserContext } from 'playwright-core';
import { launch } from './chromium.js';
import { readModules } from '../../scripts/modules.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const site = join(root, 'dist', 'site');

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.map': 'application/json',
};

let server: Server;
let origin: string;
let browser: BrowserContext;
let closeBrowser: (() => Promise<void>) | undefined;

/** Serves dist/site; anything outside it, or missing, is a 404. */
function serve(): Promise<string> {
  server = createServer((req, res) => {
    let path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (path.endsWith('/')) path += 'index.html';
    const file = normalize(join(site, path));
    if (!file.startsWith(site + sep) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(`http://127.0.0.1:${(server.address() as AddressInfo).port}`)));
}

interface Crawl {
  pages: string[];
  problems: string[];
  external: string[];
}

let crawl: Crawl;

/** Visits every same-origin HTML page reachable from index.html; checks every other target exists. */
async function crawlSite(): Promise<Crawl> {
  const seen = new Set<string>(['/index.html']);
  const queue = ['/index.html'];
  const pages: string[] = [];
  const problems: string[] = [];
  const external = new Set<string>();
  const checked = new Map<string, boolean>();
  const exists = (path: string): boolean => {
    if (!checked.has(path)) {
      const file = normalize(join(site, path.endsWith('/') ? `${path}index.html` : path));
      checked.set(path, file.startsWith(site + sep) && existsSync(file) && statSync(file).isFile());
    }
    return checked.get(path)!;
  };
  const worker = async (): Promise<void> => {
    const page = await browser.newPage();
    let current = '';
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`${current}: console.error: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`${current}: pageerror: ${e.message}`));
    // a request the next navigation cancels (the favicon, fetched after 'load') is not a broken link;
    // a missing file answers 404, which the response handler below reports
    page.on('requestfailed', (r) => {
      if (r.failure()?.errorText !== 'net::ERR_ABORTED') problems.push(`${current}: request failed: ${r.url()} (${r.failure()?.errorText})`);
    });
    page.on('response', (r) => {
      if (r.status() >= 400) problems.push(`${current}: HTTP ${r.status()} for ${r.url()}`);
    });
    for (;;) {
      const path = queue.shift();
      if (path === undefined) break;
      current = path;
      const res = await page.goto(origin + path, { waitUntil: 'load' });
      if (res?.status() !== 200) {
        problems.push(`${path}: missing page (HTTP ${res?.status()})`);
        continue;
      }
      pages.push(path);
      const targets = await page.evaluate(() => [
        ...Array.from(document.querySelectorAll('a[href]'), (a) => (a as HTMLAnchorElement).href),
        ...Array.from(document.querySelectorAll('img[src], script[src]'), (e) => (e as HTMLImageElement).src),
        ...Array.from(document.querySelectorAll('link[href]'), (e) => (e as HTMLLinkElement).href),
      ]);
      for (const t of targets) {
        if (t.startsWith('data:') || t.startsWith('javascript:') || t.startsWith('mailto:')) continue;
        const u = new URL(t);
        if (u.origin !== origin) {
          external.add(u.href);
          continue;
        }
        const p = decodeURIComponent(u.pathname);
        if (!exists(p)) {
          problems.push(`${path}: broken link to ${p}`);
          continue;
        }
        const html = p.endsWith('.html') || p.endsWith('/');
        if (html && !seen.has(p)) {
          seen.add(p);
          queue.push(p);
        }
      }
    }
    await page.close();
  };
  // the queue fills as pages are read: start one worker, then more once there is work for them
  await worker();
  return { pages, problems, external: [...external].sort() };
}

beforeAll(async () => {
  // build the site exactly as `npm run docs` does
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) if (!k.startsWith('npm_') && k !== 'NODE_OPTIONS') env[k] = v;
  execFileSync('npm', ['run', 'docs'], { cwd: root, env, stdio: ['ignore', 'pipe', 'pipe'] });
  origin = await serve();
  const launched = await launch({ width: 1200, height: 900 });
  browser = launched.browser;
  closeBrowser = launched.close;
  crawl = await crawlSite();
}, 600_000);

afterAll(async () => {
  await closeBrowser?.();
  await new Promise((ok) => (server ? server.close(ok) : ok(undefined)));
});

describe('docs site in Chromium', () => {
  it('every page reachable from the front page loads with no console error, page error or failed request, and no link is broken', () => {
    expect(crawl.problems).toEqual([]);
    expect(crawl.pages.length).toBeGreaterThan(50);
    console.log(`docs site: ${crawl.pages.length} pages, 0 problems; external links (not fetched): ${crawl.external.length}`);
  });

  it('has the guides, the API reference of every module, the charts and the demo', () => {
    for (const p of ['/index.html', '/bench/index.html', '/demo/index.html']) expect(crawl.pages, p).toContain(p);
    // the guides (TypeDoc names a document's page after its path)
    for (const doc of ['chapter', 'accuracy', 'stability', 'bench_README', 'CHANGELOG']) {
      expect(
        crawl.pages.some((p) => p.startsWith('/documents/') && p.endsWith(`${doc}.html`)),
        doc,
      ).toBe(true);
    }
    // every module's page is named after its import path (raymath/normals, not geometry/meshnormals)
    for (const m of readModules().modules) expect(crawl.pages, m.name).toContain(`/modules/raymath_${m.name}.html`);
  });

  it('a module page is titled with the import path a user writes', async () => {
    const page = await browser.newPage();
    await page.goto(`${origin}/modules/raymath_normals.html`);
    expect(await page.locator('h1').first().textContent()).toMatch(/raymath\/normals/);
    await page.close();
  });

  it('the front page shows the title once', async () => {
    const page = await browser.newPage();
    await page.goto(`${origin}/index.html`);
    expect(await page.locator('h1').allTextContents()).toEqual(['raymath']);
    await page.close();
  });

  it('the API reference shows contracts: @param and @returns of a documented function', async () => {
    const page = await browser.newPage();
    const fn = crawl.pages.find((p) => /functions\/.*cross\.html$/.test(p)) ?? crawl.pages.find((p) => p.startsWith('/functions/'))!;
    await page.goto(origin + fn);
    const text = await page.textContent('.col-content');
    expect(text).toMatch(/Parameters/);
    expect(text).toMatch(/Returns/);
    await page.close();
  });

  it('the interactive charts draw every figure, in family order under a contents list, with exact figures on hover', async () => {
    const page = await browser.newPage();
    const problems: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(m.text());
    });
    page.on('pageerror', (e) => problems.push(e.message));
    await page.goto(`${origin}/bench/index.html`);
    if (!existsSync(join(root, 'docs', 'bench', 'results.json'))) {
      expect(await page.textContent('body')).toContain('npm run bench');
      await page.close();
      return;
    }
    await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
    const charts = page.locator('.chart');
    const n = await charts.count();
    expect(n).toBe(readdirSync(join(root, 'docs', 'bench')).filter((f) => f.endsWith('.svg')).length);
    expect(await page.locator('nav[aria-label="contents"] li').count()).toBe(n);
    expect(await charts.first().getAttribute('data-name')).toBe('overview');
    // every chart drew its markers
    for (let i = 0; i < n; i++) expect(await charts.nth(i).locator('svg .mark-symbol path, svg .mark-line path').count(), `chart ${i}`).toBeGreaterThan(0);
    // a chart's title starts at the page text's left edge
    const text = await page.locator('h1').boundingBox();
    const chart = await charts.nth(1).locator('svg .role-title-text text', { hasText: 'time against worst error' }).first().boundingBox();
    expect(Math.abs(chart!.x - text!.x)).toBeLessThanOrEqual(2);
    const family = charts.nth(1);
    await family.locator('svg .mark-symbol path').first().hover();
    await page.waitForFunction((el) => (el as HTMLElement).title.includes('time per call'), await family.elementHandle(), { timeout: 5_000 });
    const title = await family.getAttribute('title');
    expect(title).toMatch(/time per call: [\d.]+ (ns|µs|ms)/);
    expect(title).toMatch(/worst error( \([^)]*\))?: /);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('the benchmark page draws its charts opened from disk (file://), with no request refused', async () => {
    if (!existsSync(join(root, 'docs', 'bench', 'results.json'))) return;
    const page = await browser.newPage();
    const problems: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(m.text());
    });
    page.on('pageerror', (e) => problems.push(e.message));
    await page.goto(`file://${join(site, 'bench', 'index.html')}`);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
    expect(await page.locator('.chart svg .mark-symbol path').count()).toBeGreaterThan(10);
    expect(problems).toEqual([]);
    await page.close();
  });
});
