/**
 * Writes what the benchmark measured: docs/bench/results.json (every figure), the charts
 * (docs/bench/overview.svg, one docs/bench/<family>.svg per family and the families' line figures)
 * and docs/stability.md.
 */
import { mkdirSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { allFigures } from './chart.js';
import { stabilityMarkdown } from './stability.js';
import { replacer, type Results } from './results.js';

export { replacer, reviver, type Results } from './results.js';

/**
 * Writes the charts of `results` into `dir`: overview.svg, one <family>.svg per family and each
 * line figure; SVGs of families no longer measured are removed. Returns the files written.
 */
export async function writeCharts(results: Results, dir: string): Promise<string[]> {
  mkdirSync(dir, { recursive: true });
  const figures = await allFigures(results);
  const names = new Set(figures.map((f) => `${f.name}.svg`));
  for (const f of readdirSync(dir)) if (f.endsWith('.svg') && !names.has(f)) rmSync(`${dir}/${f}`);
  const files: string[] = [];
  for (const f of figures) {
    writeFileSync(`${dir}/${f.name}.svg`, f.svg);
    files.push(`${dir}/${f.name}.svg`);
  }
  return files;
}

/**
 * Writes the outputs. A full run writes docs/bench/results.json, the charts (see
 * {@link writeCharts}) and docs/stability.md; `dir` redirects all of them (the quick run uses
 * dist/bench-quick/, so it never replaces the published figures).
 */
export async function writeOutputs(results: Results, log: (s: string) => void, dir?: string): Promise<void> {
  const json = dir ? `${dir}/results.json` : 'docs/bench/results.json';
  const md = dir ? `${dir}/stability.md` : 'docs/stability.md';
  mkdirSync(dir ?? 'docs/bench', { recursive: true });
  writeFileSync(json, JSON.stringify(results, replacer, 1) + '\n');
  log(`  ${json}`);
  if (results.speed.length && results.accuracy.length) {
    const files = await writeCharts(results, dir ?? 'docs/bench');
    log(`  ${files.length} charts in ${dir ?? 'docs/bench'}/ (overview.svg, one SVG per family, the line figures)`);
  }
  if (results.accuracy.length) {
    writeFileSync(md, stabilityMarkdown(results));
    log(`  ${md}`);
  }
}
