/**
 * `npm run demo`: builds the demo page and serves docs/ on http://127.0.0.1 (default port 8080,
 * `--port N` to choose, a free one if taken). `--build-only` writes docs/demo/demo.js and exits.
 */
import { relative } from 'node:path';
import { parseArgs } from 'node:util';
import { buildDemo, findRoot, serveDocs } from './build.js';

async function main(argv: string[]): Promise<void> {
  const { values } = parseArgs({ args: argv, options: { 'build-only': { type: 'boolean', default: false }, port: { type: 'string', default: '8080' } } });
  const root = findRoot();
  const files = await buildDemo(root);
  console.log(`demo: built ${files.map((f) => relative(root, f)).join(', ')}`);
  if (values['build-only']) return;
  const wanted = Number(values.port);
  if (!Number.isInteger(wanted) || wanted < 0 || wanted > 65535) throw new Error(`demo: --port must be an integer in [0, 65535], got ${values.port}`);
  let server: Awaited<ReturnType<typeof serveDocs>>;
  try {
    server = await serveDocs(wanted, root);
  } catch (e) {
    if (!/address already in use/i.test(String(e instanceof Error ? e.message : e))) throw e;
    console.log(`demo: port ${wanted} is taken, using a free one`);
    server = await serveDocs(0, root);
  }
  console.log(`demo: serving ${server.demoUrl}  (Ctrl-C to stop)`);
  const stop = (): void => {
    void server.close().then(() => process.exit(0));
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

main(process.argv.slice(2)).catch((e: unknown) => {
  console.error(e instanceof Error ? e.message : e);
  process.exit(1);
});
