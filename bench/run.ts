/**
 * The benchmark runner (`npm run bench`, `npm run bench -- --quick`):
 * 1. the speed table — median ns per operation for raymath and its peers, ratios, targets;
 * 2. accuracy beside speed — each family's methods against the oracles of oracle/;
 * 3. docs/bench/results.json, the charts (docs/bench/overview.svg and one SVG per family) and docs/stability.md.
 *
 * Options: --quick (fewer samples and inputs, under a minute; writes to dist/bench-quick/ so the
 * published figures stay those of a full run), --speed-only, --accuracy-only, --runs N (timing
 * runs, ≥ 3), --family NAME[,NAME…] (those families only, e.g. aabb), --no-write (print only). A partial run
 * (--speed-only, --accuracy-only, --family) also writes to dist/bench-quick/. --charts-only measures
 * nothing: it draws the charts of docs/bench/results.json into dist/bench-charts/ (--out DIR to choose;
 * `npm run charts` redraws docs/bench/ itself). Flags are parsed by util.parseArgs: an unknown one is an error.
 *
 * Each family's speed cases are timed in a fresh Node process of their own (this script with
 * --family NAME --speed-json FILE), so the argument types one family feeds a shared function (e.g.
 * AnimatedTransform's constructor calling quat.multiply on Float64Arrays) never shape the JIT
 * feedback another family is timed with; peers compared in a target are always in the same family,
 * hence the same process. --one-process times everything in this process instead.
 */
import { cpus, release, type as osType, arch } from 'node:os';
import { timeCases, type CaseResult, type SpeedCase } from './harness.js';
import type { Accuracy } from './stats.js';
import type { Family } from './family.js';
import type { Figure } from './figure.js';
import { FAMILIES } from './families.js';
import { TARGETS, speedTable, evaluateTargets, fastestPeers, type TargetResult } from './table.js';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { replacer, reviver, writeCharts, writeOutputs, type Results } from './report.js';

const { values: args } = parseArgs({
  options: {
    quick: { type: 'boolean', default: false },
    'speed-only': { type: 'boolean', default: false },
    'accuracy-only': { type: 'boolean', default: false },
    'no-write': { type: 'boolean', default: false },
    'one-process': { type: 'boolean', default: false },
    'charts-only': { type: 'boolean', default: false },
    family: { type: 'string' },
    runs: { type: 'string' },
    out: { type: 'string' },
    'speed-json': { type: 'string' },
  },
  strict: true,
});

const quick = args.quick;
const speedOnly = args['speed-only'];
const accuracyOnly = args['accuracy-only'];
const write = !args['no-write'];
const only = args.family?.split(',');
const runs = Math.max(3, Number(args.runs ?? (quick ? 3 : 5)));
const minCpuMs = quick ? 10 : 200;
const accuracyN = quick ? 1000 : 20000;

const speedJson = args['speed-json'];
const oneProcess = args['one-process'] || speedJson !== undefined;

const log = (line: string): void => console.log(line);

/** Times one family in a child process (see the header) and returns what it measured. */
function timeFamilyInChild(name: string, dir: string): { speed: CaseResult[]; extra: unknown } {
  const file = join(dir, `${name}.json`);
  const argv = [...process.execArgv, process.argv[1], '--family', name, '--speed-only', '--no-write', '--runs', String(runs), '--speed-json', file];
  if (quick) argv.push('--quick');
  const r = spawnSync(process.execPath, argv, { stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`bench: the ${name} family's timing process exited with ${r.status ?? r.signal}`);
  return JSON.parse(readFileSync(file, 'utf8'), reviver);
}

async function main(): Promise<void> {
  const t0 = Date.now();
  if (args['charts-only']) {
    const results = JSON.parse(readFileSync('docs/bench/results.json', 'utf8'), reviver) as Results;
    const files = await writeCharts(results, args.out ?? 'dist/bench-charts');
    log(`charts of docs/bench/results.json: ${files.join(', ')}`);
    return;
  }
  const machine = {
    os: `${osType()} ${release()} ${arch()}`,
    cpu: cpus()[0]?.model ?? 'unknown',
    cores: cpus().length,
    node: process.version,
    date: new Date().toISOString(),
  };
  log(`raymath benchmark (${quick ? 'quick' : 'full'}): ${machine.cpu}, ${machine.cores} cores, Node ${machine.node}`);

  let speed: CaseResult[] = [];
  let targets: TargetResult[] = [];
  const extra: Record<string, unknown> = {};
  if (!accuracyOnly && !oneProcess) {
    const dir = mkdtempSync(join(tmpdir(), 'raymath-bench-'));
    try {
      for (const f of FAMILIES) {
        if (only !== undefined && !only.includes(f.name)) continue;
        log(`\n1. speed of the ${f.name} family, in a process of its own`);
        const child = timeFamilyInChild(f.name, dir);
        speed.push(...child.speed);
        if (child.extra !== undefined) extra[f.name] = child.extra;
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    targets = evaluateTargets(speed, TARGETS);
    log('\n' + speedTable(speed, targets));
  } else if (!accuracyOnly) {
    const cases: SpeedCase[] = [];
    for (const f of FAMILIES) {
      if (only !== undefined && !only.includes(f.name)) continue;
      const c = f.speed();
      cases.push(...c);
    }
    log(`\n1. speed: ${cases.length} cases × ${runs} runs, ≥ ${minCpuMs} ms each`);
    speed = await timeCases(cases, { runs, minCpuMs, minSamples: quick ? 5 : 12, warmupMs: quick ? 15 : 50, log });
    targets = evaluateTargets(speed, TARGETS);
    if (speedJson === undefined) log('\n' + speedTable(speed, targets));
    for (const f of FAMILIES) {
      if (f.extra === undefined || (only !== undefined && !only.includes(f.name))) continue;
      extra[f.name] = await f.extra({ quick, log });
    }
    if (speedJson !== undefined) {
      writeFileSync(speedJson, JSON.stringify({ speed, extra: extra[only?.[0] ?? ''] }, replacer));
      return;
    }
  }

  let accuracy: Accuracy[] = [];
  const figures: Record<string, Figure[]> = {};
  if (!speedOnly) {
    log(`\n2. accuracy: ${accuracyN} inputs per regime`);
    accuracy = runAccuracy(only === undefined ? FAMILIES : FAMILIES.filter((f) => only.includes(f.name)), accuracyN, log);
    for (const f of FAMILIES) if (f.figures && (only === undefined || only.includes(f.name))) figures[f.name] = f.figures({ n: accuracyN, seed: 1 });
  }

  const results: Results = {
    machine,
    mode: quick ? 'quick' : 'full',
    timing: { runs, minCpuMs, unit: 'ns per operation (median of per-run medians)' },
    speed,
    fastestPeers: fastestPeers(speed),
    targets,
    accuracy,
    chart: FAMILIES.flatMap((f: Family) => f.chart),
    figures,
    extra,
  };
  if (write) {
    const partial = quick || speedOnly || accuracyOnly || only !== undefined;
    log('\n3. writing results, chart and stability report');
    await writeOutputs(results, log, partial ? 'dist/bench-quick' : undefined);
  }
  log(`\ndone in ${((Date.now() - t0) / 1000).toFixed(0)} s`);
}

export function runAccuracy(families: readonly Family[], n: number, log: (s: string) => void, seed = 1): Accuracy[] {
  const rows: Accuracy[] = [];
  for (const f of families) {
    const t = Date.now();
    const r = f.accuracy({ n, seed });
    rows.push(...r);
    log(`  ${f.name}: ${r.length} measurements in ${((Date.now() - t) / 1000).toFixed(1)} s`);
  }
  return rows;
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
