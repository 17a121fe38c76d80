/**
 * docs/accuracy.md from the accuracy records the test suites write with RAYMATH_REPORT=1
 * (oracle/report.ts → dist/accuracy/*.json): per module, each measured function with its input
 * set, metric, worst error, bound and the peer's worst where measured. Generated, never typed.
 *
 *   RAYMATH_REPORT=1 npx vitest run && esbuild bench/accuracy-table.ts --bundle --platform=node \
 *     --format=esm --packages=external --outfile=dist/accuracy-table.mjs && node dist/accuracy-table.mjs
 */
import { readdirSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { AccuracyRecord } from '../oracle/report.js';
import { RECORD, formatNumber } from './format.js';

const num = (x: number | undefined): string => (x === undefined ? '' : formatNumber(x, RECORD));

function cellText(s: string): string {
  return s.replace(/\|/g, '\\|').replace(/\n/g, ' ');
}

export function accuracyMarkdown(records: readonly AccuracyRecord[]): string {
  const out: string[] = [
    '# Accuracy',
    '',
    'Generated from the test suites (`RAYMATH_REPORT=1`, bench/accuracy-table.ts): each row is the worst error a test measured against an independent oracle ' +
      'in oracle/, with the bound it asserts.',
    '',
  ];
  const modules = [...new Set(records.map((r) => r.module))].sort();
  for (const m of modules) {
    out.push(
      `## ${m}`,
      '',
      '| function | inputs | metric | worst | bound | samples | peer (worst) | note |',
      '| --- | --- | --- | --- | --- | --- | --- | --- |',
    );
    const rows = records
      .filter((r) => r.module === m)
      .sort(
        (a, b) =>
          (a.fn + a.inputs).localeCompare(b.fn + b.inputs) ||
          (a.peer?.name ?? '').localeCompare(b.peer?.name ?? '') ||
          a.metric.localeCompare(b.metric) ||
          a.worst - b.worst,
      );
    for (const r of rows) {
      const peer = r.peer ? `${r.peer.name}: ${num(r.peer.worst)}${r.peer.note ? ` (${r.peer.note})` : ''}` : '';
      out.push(
        `| ${cellText(r.fn)} | ${cellText(r.inputs)} | ${cellText(r.metric)} | ${num(r.worst)} | ${num(r.bound)} | ${r.samples} | ${cellText(peer)} ` +
          `| ${cellText(r.note ?? '')} |`,
      );
    }
    out.push('');
  }
  return out.join('\n');
}

interface BenchAccuracy {
  family: string;
  method: string;
  regime: string;
  metric: string;
  samples: number;
  max: number;
  nonFinite: number;
}

/**
 * The benchmark's side of the same story: per family and method, the worst error over all input
 * regimes of the committed full run (docs/bench/results.json) — the figures the chart plots.
 */
export function benchAccuracyMarkdown(rows: readonly BenchAccuracy[], date: string): string {
  const out: string[] = [
    "# The benchmark's accuracy figures",
    '',
    `From docs/bench/results.json (\`npm run bench\`, full run of ${date}): per family, each method's worst error over all the input regimes of ` +
      `docs/stability.md, which is what the charts of docs/bench/ plot. NaN/∞ counts results that were not finite.`,
    '',
  ];
  for (const family of [...new Set(rows.map((r) => r.family))]) {
    const fr = rows.filter((r) => r.family === family);
    out.push(`## ${family}`, '', `Metric: ${cellText(fr[0].metric)}.`, '', '| method | worst | in regime | NaN/∞ |', '| --- | --- | --- | --- |');
    for (const method of [...new Set(fr.map((r) => r.method))]) {
      const mr = fr.filter((r) => r.method === method);
      const worst = mr.reduce((a, b) => (b.max > a.max ? b : a));
      const nonFinite = mr.reduce((n, r) => n + r.nonFinite, 0);
      out.push(`| ${cellText(method)} | ${num(worst.max)} | ${cellText(worst.regime)} | ${nonFinite} |`);
    }
    out.push('');
  }
  return out.join('\n');
}

function main(): void {
  const dir = join(process.cwd(), 'dist', 'accuracy');
  let files: string[] = [];
  try {
    files = readdirSync(dir).filter((f) => f.endsWith('.json'));
  } catch {
    console.error('no dist/accuracy/: run the tests with RAYMATH_REPORT=1 first');
    process.exit(1);
  }
  const records = files.map((f) => JSON.parse(readFileSync(join(dir, f), 'utf8')) as AccuracyRecord);
  mkdirSync('docs', { recursive: true });
  let text = accuracyMarkdown(records);
  try {
    const bench = JSON.parse(readFileSync(join('docs', 'bench', 'results.json'), 'utf8')) as { machine: { date: string }; accuracy: BenchAccuracy[] };
    text += '\n' + benchAccuracyMarkdown(bench.accuracy, bench.machine.date.slice(0, 10)).replace(/^# /, '## ').replace(/\n## /g, '\n### ');
  } catch {
    console.error('no docs/bench/results.json: the benchmark section is left out (run npm run bench)');
  }
  writeFileSync('docs/accuracy.md', text);
  console.log(`docs/accuracy.md: ${records.length} records from ${files.length} files`);
}

main();
