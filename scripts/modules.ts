/**
 * Derives everything that lists raymath's modules from the one list, src/modules.json:
 * package.json `exports` and `typesVersions`, src/index.ts, typedoc.json's entry points and
 * README's sentence naming the subpaths.
 *
 *   node scripts/modules.ts --write   (through `npm run sync`) rewrites them;
 *   checkModules() returns the files that differ (test/house/modules.test.ts fails on any).
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

export interface ModuleEntry {
  name: string;
  source: string;
  layer: string;
  classes: string[];
  types: string[];
}
export interface InternalEntry {
  name: string;
  source: string;
  types: string[];
  values: string[];
  why: string;
}
export interface ModuleList {
  modules: ModuleEntry[];
  internal: InternalEntry[];
}

// scripts/ in the repository, dist/scripts/ once bundled: the root is the folder holding package.json
export const root = findRoot(dirname(fileURLToPath(import.meta.url)));

function findRoot(dir: string): string {
  while (!existsSync(join(dir, 'src', 'modules.json'))) {
    const up = dirname(dir);
    if (up === dir) throw new Error('no src/modules.json above ' + dir);
    dir = up;
  }
  return dir;
}

export function readModules(): ModuleList {
  return JSON.parse(readFileSync(join(root, 'src', 'modules.json'), 'utf8')) as ModuleList;
}

const js = (source: string) => source.replace(/\.ts$/, '.js');
const dts = (source: string) => source.replace(/\.ts$/, '.d.ts');

function packageJson(list: ModuleList, text: string): string {
  const pkg = JSON.parse(text) as Record<string, unknown>;
  const entry = (source: string) => ({
    import: { types: `./dist/types/${dts(source)}`, default: `./dist/esm/${js(source)}` },
    require: { types: `./dist/cjs/${dts(source)}`, default: `./dist/cjs/${js(source)}` },
  });
  const exports: Record<string, unknown> = { '.': entry('index.ts') };
  for (const m of list.modules) exports[`./${m.name}`] = entry(m.source);
  exports['./package.json'] = './package.json';
  pkg.exports = exports;
  const versions: Record<string, string[]> = {};
  for (const m of list.modules) versions[m.name] = [`dist/types/${dts(m.source)}`];
  pkg.typesVersions = { '*': versions };
  return JSON.stringify(pkg, null, 2) + '\n';
}

function indexTs(list: ModuleList): string {
  const lines = [
    '/**',
    ' * raymath: the mathematics of 3D rendering — vectors, points, normals, rays, bounding boxes,',
    ' * transforms and quaternions. Float32Array storage, double arithmetic, rounded once on store.',
    ' *',
    ' * This entry exports the classes and every module as a namespace. A bundle that imports from',
    ' * here keeps every function of each namespace it touches; import from the subpaths',
    ' * (`raymath/vec3`, `raymath/mat4`, …) to ship only the functions you call.',
    ' *',
    ' * Generated from src/modules.json by scripts/modules.ts (`npm run sync`): do not edit.',
    ' * @module raymath',
    ' */',
  ];
  for (const m of list.modules) if (m.classes.length) lines.push(`export { ${m.classes.join(', ')} } from './${js(m.source)}';`);
  lines.push('');
  for (const m of [...list.internal, ...list.modules]) if (m.types.length) lines.push(`export type { ${m.types.join(', ')} } from './${js(m.source)}';`);
  for (const m of list.internal) if (m.values.length) lines.push(`export { ${m.values.join(', ')} } from './${js(m.source)}';`);
  lines.push('');
  for (const m of list.modules) lines.push(`export * as ${m.name} from './${js(m.source)}';`);
  return lines.join('\n') + '\n';
}

function typedocJson(list: ModuleList, text: string): string {
  const cfg = JSON.parse(text) as Record<string, unknown>;
  cfg.entryPoints = ['src/index.ts', ...list.modules.map((m) => `src/${m.source}`)];
  return JSON.stringify(cfg, null, 2) + '\n';
}

const README_START = '<!-- modules:start -->';
const README_END = '<!-- modules:end -->';

function readme(list: ModuleList, text: string): string {
  const a = text.indexOf(README_START);
  const b = text.indexOf(README_END);
  if (a < 0 || b < a) throw new Error(`README.md lacks the ${README_START} … ${README_END} block`);
  const names = list.modules.map((m) => `\`raymath/${m.name}\``).join(', ');
  const body = `Every module is its own package entry (${names}), so a bundle that imports one function ships one function.`;
  return text.slice(0, a + README_START.length) + '\n' + body + '\n' + text.slice(b);
}

/** Each derived file and its content as the list says it should be. */
export function derived(list: ModuleList = readModules()): { file: string; want: string; have: string }[] {
  const read = (f: string) => readFileSync(join(root, f), 'utf8');
  const out: { file: string; want: string; have: string }[] = [];
  const add = (file: string, make: (have: string) => string) => {
    const have = read(file);
    out.push({ file, want: make(have), have });
  };
  add('package.json', (t) => packageJson(list, t));
  add('src/index.ts', () => indexTs(list));
  add('typedoc.json', (t) => typedocJson(list, t));
  add('README.md', (t) => readme(list, t));
  return out;
}

/** The derived files that are not what src/modules.json says. */
export function checkModules(): string[] {
  return derived()
    .filter((d) => d.want !== d.have)
    .map((d) => d.file);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const { write } = parseArgs({ options: { write: { type: 'boolean', default: false } } }).values;
  const stale = derived().filter((d) => d.want !== d.have);
  for (const d of stale) {
    if (write) writeFileSync(join(root, d.file), d.want);
    console.log(`${write ? 'wrote' : 'stale'} ${d.file}`);
  }
  if (!write && stale.length) process.exit(1);
}
