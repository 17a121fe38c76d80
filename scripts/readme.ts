/**
 * Renders the figures of README.md and docs/bench/README.md from what was measured: the benchmark's
 * docs/bench/results.json (speed, ratios, accuracy) and the package test's docs/bench/sizes.json
 * (bundle sizes). Each generated block sits between `<!-- name:start -->` and `<!-- name:end -->`;
 * its template is scripts/readme/<name>.md, text with placeholders `{{function arg | arg | …}}`
 * (the functions are {@link PLACEHOLDERS}). Blocks without a template (e.g. `modules`, which
 * scripts/modules.ts owns) are left alone. A placeholder that names no measurement is an error,
 * so a renamed method or family fails loudly rather than printing a stale figure.
 *
 *   node scripts/readme.ts --write   (through `npm run readme`) rewrites the blocks;
 *   checkReadme() returns the files that differ (test/house/readme.test.ts fails on any).
 */
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { README, formatNumber, formatTime } from '../bench/format.js';
import { ratioOf, type CaseResult } from '../bench/harness.js';
import type { Results } from '../bench/results.js';
import type { Accuracy } from '../bench/stats.js';
import { root } from './modules.js';
import { README_FUNCTIONS, readSizes, SIZES_FILE, type SizeFile } from './sizes.js';

/** The files whose blocks are generated. */
export const TARGETS = ['README.md', 'docs/bench/README.md'];
export const TEMPLATES = 'scripts/readme';
export const RESULTS_FILE = 'docs/bench/results.json';

export interface Sources {
  results: Results;
  sizes: SizeFile;
}

export function readSources(): Sources {
  return { results: JSON.parse(readFileSync(join(root, RESULTS_FILE), 'utf8')) as Results, sizes: readSizes() };
}

/** Three significant digits, in ns, µs or ms (bench/format.ts). */
export function fmtTime(ns: number): string {
  return formatTime(ns, 'short');
}

/** An error or a rate: 0, three significant digits from 0.001 up, else 2 digits in exponent form. */
export function fmtValue(x: number): string {
  return formatNumber(x, README);
}

const fmtBytes = (n: number): string => `${n.toLocaleString('en-US')} B`;

function speedCase(r: Results, op: string, lib: string, method: string): CaseResult {
  const c = r.speed.find((s) => s.op === op && s.lib === lib && s.method === method);
  if (!c) throw new Error(`${RESULTS_FILE} has no speed case ${op} / ${lib} / ${method}`);
  return c;
}

function ratio(r: Results, op: string, lib: string, method: string, peerLib: string, peerMethod: string): number {
  const a = speedCase(r, op, lib, method);
  const b = speedCase(r, op, peerLib, peerMethod);
  const q = ratioOf(r.speed, a, b);
  if (!q) throw new Error(`no ratio ${op}: ${lib} ${method} / ${peerLib} ${peerMethod}`);
  return q.ratio;
}

function accuracyRows(r: Results, family: string, method: string, regime?: string): Accuracy[] {
  const rows = r.accuracy.filter((a) => a.family === family && a.method === method && (regime === undefined || a.regime === regime));
  if (!rows.length) throw new Error(`${RESULTS_FILE} has no accuracy row ${family} / ${method}${regime === undefined ? '' : ` / ${regime}`}`);
  return rows;
}

const worst = (rows: Accuracy[]): number => Math.max(...rows.map((a) => Number(a.max)));

function targets(r: Results, suffix: string) {
  const ts = r.targets.filter((t) => t.label.endsWith(suffix));
  if (!ts.length) throw new Error(`${RESULTS_FILE} has no target ending in "${suffix}"`);
  return ts;
}

function table(head: string[], align: string[], rows: string[][]): string {
  return [`| ${head.join(' | ')} |`, `| ${align.join(' | ')} |`, ...rows.map((row) => `| ${row.join(' | ')} |`)].join('\n');
}

type Placeholder = (s: Sources, ...args: string[]) => string;

/** The placeholder functions a template may call, each with its arguments. */
export const PLACEHOLDERS: Record<string, Placeholder> = {
  /** `{{time op | lib | method}}`: the case's median time, e.g. 3.62 ns. */
  time: (s, op, lib, method) => fmtTime(speedCase(s.results, op, lib, method).median),
  /** `{{ratio op | lib | method | peer lib | peer method}}`: median of the per-run ratios, 2 decimals. */
  ratio: (s, op, lib, method, peerLib, peerMethod) => ratio(s.results, op, lib, method, peerLib, peerMethod).toFixed(2),
  /** `{{speedup …same arguments…}}`: the inverse ratio (how many times faster), 2 significant digits. */
  speedup: (s, op, lib, method, peerLib, peerMethod) => String(Number((1 / ratio(s.results, op, lib, method, peerLib, peerMethod)).toPrecision(2))),
  /** `{{err family | method | regime?}}`: the worst error (over all regimes when none is named). */
  err: (s, family, method, regime) => fmtValue(worst(accuracyRows(s.results, family, method, regime))),
  /** `{{pct family | method | regime?}}`: the worst rate, in per cent (the number only). */
  pct: (s, family, method, regime) => fmtValue(100 * worst(accuracyRows(s.results, family, method, regime))),
  /** `{{target label}}`: a speed target's ratio, 2 decimals. */
  target: (s, label) => {
    const t = s.results.targets.find((x) => x.label === label);
    if (!t || t.ratio === null) throw new Error(`${RESULTS_FILE} has no measured target "${label}"`);
    return t.ratio.toFixed(2);
  },
  /** `{{targetRange suffix}}`: min–max ratio over the passing targets whose label ends in suffix. */
  targetRange: (s, suffix) => {
    const rs = targets(s.results, suffix)
      .filter((t) => t.pass)
      .map((t) => t.ratio as number);
    return `${Math.min(...rs).toFixed(2)}–${Math.max(...rs).toFixed(2)}`;
  },
  /** `{{targetCount suffix | pass?}}`: how many such targets (that pass, with `pass`). */
  targetCount: (s, suffix, pass) => String(targets(s.results, suffix).filter((t) => pass !== 'pass' || t.pass).length),
  /** `{{machine field}}`: os, cpu, cores, node or date (the day) of the run. */
  machine: (s, field) => {
    const v = (s.results.machine as unknown as Record<string, unknown>)[field];
    if (v === undefined) throw new Error(`${RESULTS_FILE} machine has no ${field}`);
    return field === 'date' ? String(v).slice(0, 10) : field === 'node' ? String(v).replace(/^v/, '') : String(v);
  },
  /** `{{runs}}`: runs per case; `{{mode}}`: full or quick. */
  runs: (s) => String(s.results.timing.runs),
  mode: (s) => s.results.mode,
  /** `{{esbuild}}`: the esbuild version the sizes were measured with. */
  esbuild: (s) => s.sizes.esbuild,
  /** `{{size key | bytes|gzip}}`: one bundle's size. */
  size: (s, key, which) => {
    const b = s.sizes.bundles.find((x) => x.key === key);
    if (!b) throw new Error(`${SIZES_FILE} has no bundle ${key}`);
    return fmtBytes(which === 'gzip' ? b.gzip : b.bytes);
  },
  /** `{{sizes}}`: the whole size table. */
  sizes: (s) =>
    table(
      ['bundle', 'minified', 'gzip'],
      ['---', '---:', '---:'],
      s.sizes.bundles.map((b) => [b.what, fmtBytes(b.bytes), fmtBytes(b.gzip)]),
    ),
  /**
   * `{{functions}}`: per subpath, the export of `README_FUNCTIONS` (scripts/sizes.ts) bundled alone,
   * and the largest of the subpath's exports that ship no class.
   */
  functions: (s) =>
    table(
      ['subpath', 'one export', 'minified', 'gzip', 'largest export that ships no class', 'minified'],
      ['---', '---', '---:', '---:', '---', '---:'],
      Object.entries(README_FUNCTIONS).map(([name, fn]) => {
        const f = s.sizes.functions.find((x) => x.key === `${name}.${fn}`);
        if (!f) throw new Error(`${SIZES_FILE} has no export ${name}.${fn}`);
        const plain = s.sizes.functions.filter((x) => x.key.startsWith(`${name}.`) && x.classes.length === 0);
        const big = plain.reduce((a, b) => (b.bytes > a.bytes ? b : a), plain[0]);
        return [
          `\`raymath/${name}\``,
          `\`${fn}\`${f.classes.length > 0 ? ' (class)' : ''}`,
          fmtBytes(f.bytes),
          fmtBytes(f.gzip),
          big ? `\`${big.key.slice(name.length + 1)}\`` : '—',
          big ? fmtBytes(big.bytes) : '',
        ];
      }),
    ),
  /** `{{peers}}`: every operation of every family: raymath's main method against the fastest peer. */
  peers: (s) =>
    table(
      ['operation', 'raymath', 'time', 'fastest peer', 'time', 'ratio'],
      ['---', '---', '---:', '---', '---:', '---:'],
      (s.results.fastestPeers ?? []).map((f) => [
        f.op,
        `\`${f.raymath.method}\``,
        fmtTime(f.raymath.median),
        f.peer ? `${f.peer.lib} \`${f.peer.method}\`` : '—',
        f.peer ? fmtTime(f.peer.median) : '',
        f.ratio === null ? '' : `${f.ratio.toFixed(2)}×`,
      ]),
    ),
  /** `{{targets}}`: every speed target with its ratio and verdict. */
  targets: (s) =>
    table(
      ['target', 'at most', 'ratio', ''],
      ['---', '---:', '---:', '---'],
      s.results.targets.map((t) => [
        t.label,
        `${t.max}×`,
        t.ratio === null ? 'not measured' : `${t.ratio.toFixed(2)}×`,
        t.pass === null ? '' : t.pass ? 'met' : 'missed',
      ]),
    ),
};

/** Renders one template. */
export function render(template: string, sources: Sources): string {
  return template.replace(/\{\{\s*(\w+)\s*([^}]*)\}\}/g, (_m, name: string, rest: string) => {
    const fn = PLACEHOLDERS[name];
    if (!fn) throw new Error(`unknown placeholder {{${name}}}`);
    const args = rest.trim() === '' ? [] : rest.split('|').map((a) => a.trim());
    return fn(sources, ...args);
  });
}

/** The templates, by block name. */
export function readTemplates(): Map<string, string> {
  const dir = join(root, TEMPLATES);
  const out = new Map<string, string>();
  if (!existsSync(dir)) return out;
  for (const f of readdirSync(dir)) if (f.endsWith('.md')) out.set(f.slice(0, -3), readFileSync(join(dir, f), 'utf8').replace(/\n+$/, ''));
  return out;
}

/** `text` with every block that has a template rendered; the names of the blocks it rendered. */
export function renderBlocks(text: string, templates: Map<string, string>, sources: Sources): { text: string; blocks: string[] } {
  const blocks: string[] = [];
  const out = text.replace(/<!-- ([\w-]+):start -->\n([\s\S]*?)<!-- \1:end -->/g, (whole, name: string) => {
    const t = templates.get(name);
    if (t === undefined) return whole;
    blocks.push(name);
    return `<!-- ${name}:start -->\n${render(t, sources)}\n<!-- ${name}:end -->`;
  });
  return { text: out, blocks };
}

/** Each target file and its content as the measurements say it should be. */
export function derived(sources: Sources = readSources()): { file: string; want: string; have: string; blocks: string[] }[] {
  const templates = readTemplates();
  return TARGETS.map((file) => {
    const have = readFileSync(join(root, file), 'utf8');
    const { text, blocks } = renderBlocks(have, templates, sources);
    return { file, want: text, have, blocks };
  });
}

/** The target files whose generated blocks are not what the measurements give. */
export function checkReadme(): string[] {
  return derived()
    .filter((d) => d.want !== d.have)
    .map((d) => d.file);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const { write } = parseArgs({ options: { write: { type: 'boolean', default: false } } }).values;
  const all = derived();
  const used = new Set(all.flatMap((d) => d.blocks));
  for (const name of readTemplates().keys()) if (!used.has(name)) console.log(`template ${TEMPLATES}/${name}.md has no block in ${TARGETS.join(' or ')}`);
  const stale = all.filter((d) => d.want !== d.have);
  for (const d of stale) {
    if (write) writeFileSync(join(root, d.file), d.want);
    console.log(`${write ? 'wrote' : 'stale'} ${d.file}`);
  }
  if (!write && stale.length) process.exit(1);
}
