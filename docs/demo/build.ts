/**
 * Builds the demo page (bundles main.ts with esbuild next to index.html) and serves docs/ on the
 * loopback interface with esbuild's server. Used by `npm run demo` (cli.ts) and the browser test.
 */
import { build, context, type BuildOptions } from 'esbuild';
import { existsSync } from 'node:fs';
import { join, resolve } from 'node:path';

/** The package root: the nearest directory at or above `from` holding docs/demo/index.html. */
export function findRoot(from: string = process.cwd()): string {
  let dir = resolve(from);
  for (;;) {
    if (existsSync(join(dir, 'docs', 'demo', 'index.html'))) return dir;
    const up = resolve(dir, '..');
    if (up === dir) throw new Error(`demo: no docs/demo/index.html at or above ${from}`);
    dir = up;
  }
}

/** Where the chart produced by the benchmarks lives, relative to docs/. */
export const CHART = 'bench/overview.svg';

/** esbuild's options for the demo bundle: docs/demo/main.ts → docs/demo/demo.js (+ source map). */
function demoOptions(root: string): BuildOptions {
  return {
    entryPoints: [join(root, 'docs', 'demo', 'main.ts')],
    outfile: join(root, 'docs', 'demo', 'demo.js'),
    bundle: true,
    format: 'iife',
    target: 'es2020',
    minify: true,
    sourcemap: true,
    define: { CHART_AVAILABLE: existsSync(join(root, 'docs', CHART)) ? 'true' : 'false' },
    logLevel: 'warning',
  };
}

/** Bundles docs/demo/main.ts into docs/demo/demo.js (+ source map). Returns the files written. */
export async function buildDemo(root: string = findRoot()): Promise<string[]> {
  const options = demoOptions(root);
  await build(options);
  return [options.outfile!, `${options.outfile}.map`];
}

/** A running server for docs/: its base URL, the demo's URL, and how to stop it. */
export interface DocsServer {
  readonly origin: string;
  readonly demoUrl: string;
  close(): Promise<void>;
}

/**
 * Serves `root`/docs on 127.0.0.1:`port` with esbuild's server (0: a free port), the demo bundle
 * rebuilt on each request. Only files inside docs/ are served; anything else is a 404.
 */
export async function serveDocs(port = 0, root: string = findRoot()): Promise<DocsServer> {
  const ctx = await context(demoOptions(root));
  try {
    const served = await ctx.serve({ host: '127.0.0.1', servedir: join(root, 'docs'), ...(port ? { port } : {}) });
    const origin = `http://127.0.0.1:${served.port}`;
    return { origin, demoUrl: `${origin}/demo/`, close: () => ctx.dispose() };
  } catch (e) {
    await ctx.dispose();
    throw e;
  }
}
