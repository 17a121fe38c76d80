/**
 * Timing harness: mitata's `measure` for each case, several runs, median and spread per case,
 * and ratios taken run by run (only ratios measured in one process mean anything on a shared machine).
 */
import { measure } from 'mitata';
import { formatTime } from './format.js';

/** The libraries compared. 'bench' marks a variant written in bench/ (e.g. Frisvad's basis). */
export type Lib = 'raymath' | 'gl-matrix' | 'three' | 'wgpu-matrix' | 'chapter' | 'bench';

/** Inputs per timed call of a case's `fn`: small enough to stay in L1, large enough to hide loop cost. */
export const POOL = 64;

/**
 * One timed case. `fn` performs `calls` calls of the operation on precomputed inputs and hands the
 * results to `do_not_optimize`. Each case is its own function literal, so every call site is
 * monomorphic.
 */
export interface SpeedCase {
  /** operation, e.g. 'mat4.multiply' */
  op: string;
  /** method name shown in tables and charts, e.g. 'multiplyAffine' or 'Matrix4.multiplyMatrices' */
  method: string;
  lib: Lib;
  /** operations performed by one call of `fn` */
  calls: number;
  fn: () => void;
  note?: string;
}

/** A speed target: `num`'s time over `den`'s time must be at most `max`. */
export interface Target {
  label: string;
  num: { op: string; lib: Lib; method?: string };
  den: { op: string; lib: Lib; method?: string };
  max: number;
}

export interface CaseResult {
  op: string;
  method: string;
  lib: Lib;
  /** ns per operation, one entry per run */
  runs: number[];
  /** median over runs, ns per operation */
  median: number;
  /** fastest run, ns per operation (contention only ever slows a run down) */
  min: number;
  /** (max − min) / median over runs */
  spread: number;
  note?: string;
  /** the operation's first set of runs spread more than {@link REMEASURE_SPREAD}; these are the second set */
  remeasured?: boolean;
}

/** Spread over runs above which an operation is measured once more (see {@link timeCases}). */
export const REMEASURE_SPREAD = 0.2;

function spreadOf(runs: readonly number[]): number {
  return (Math.max(...runs) - Math.min(...runs)) / median(runs);
}

export interface TimingOptions {
  runs: number;
  /** mitata's minimum CPU time per measurement, ms */
  minCpuMs: number;
  /** warm-up time per case before its first measurement, ms */
  warmupMs: number;
  /** mitata's minimum sample count per measurement */
  minSamples: number;
  /** progress line printer */
  log: (line: string) => void;
  /**
   * The per-measurement timer, median time of one call of `fn` in ns; mitata's `measure` when
   * absent (tests give a scripted one to check the bookkeeping without timing anything).
   */
  timeOne?: (fn: () => void) => Promise<number>;
}

export function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  if (n === 0) return NaN;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

/** A time in ns with its unit: `3.62 ns`, `26.04 µs`, `3.79 ms` (bench/format.ts). */
export function fmtNs(ns: number): string {
  return formatTime(ns, 'fixed');
}

export function caseKey(c: { op: string; lib: Lib; method?: string }): string {
  return c.method === undefined ? `${c.op}|${c.lib}` : `${c.op}|${c.lib}|${c.method}`;
}

/**
 * Times every case `runs` times. Cases of one operation are measured together, run after run
 * (rotating their order), so the cases a ratio compares were measured seconds apart, not minutes:
 * on a shared machine the load drifts, and only ratios taken close together mean anything.
 */
export async function timeCases(cases: readonly SpeedCase[], opts: TimingOptions): Promise<CaseResult[]> {
  const perCase: number[][] = cases.map(() => []);
  const remeasured: boolean[] = cases.map(() => false);
  // gc: false — without --expose-gc mitata would allocate 1 GB before each measurement to force one
  const timeOne =
    opts.timeOne ??
    (async (fn: () => void) => (await measure(fn, { min_cpu_time: opts.minCpuMs * 1e6, min_samples: opts.minSamples, batch_samples: 256, gc: false })).p50);
  const ops = [...new Set(cases.map((c) => c.op))];
  const total = cases.length * opts.runs;
  let done = 0;
  const t0 = Date.now();
  for (const op of ops) {
    const idx = cases.map((c, k) => (c.op === op ? k : -1)).filter((k) => k >= 0);
    // warm-up: let every case reach optimized code first (≤ 200 calls or warmupMs each)
    for (const k of idx) {
      const end = Date.now() + opts.warmupMs;
      for (let i = 0; i < 200 && Date.now() < end; i++) cases[k].fn();
    }
    // An operation whose runs disagree by more than REMEASURE_SPREAD in some case (a burst of load
    // on the shared machine, or a JIT state that did not last) is measured once more, and the
    // second set of runs is the one kept; the record marks it.
    let again = false;
    for (let attempt = 0; attempt < 2; attempt++) {
      for (const k of idx) perCase[k] = [];
      for (let r = 0; r < opts.runs; r++) {
        for (let j = 0; j < idx.length; j++) {
          const k = idx[(j + r) % idx.length];
          const c = cases[k];
          perCase[k].push((await timeOne(c.fn)) / c.calls);
          if (attempt === 0) done++;
        }
      }
      if (attempt === 1 || !idx.some((k) => spreadOf(perCase[k]) > REMEASURE_SPREAD)) break;
      again = true;
      for (const k of idx) remeasured[k] = true;
    }
    const el = (Date.now() - t0) / 1000;
    const ref = idx.find((k) => cases[k].lib === 'raymath') ?? idx[0];
    opts.log(
      `  [${done}/${total}] ${op}: ${idx.length} cases × ${opts.runs} ` +
        `runs${again ? ` (measured twice: the first runs spread > ${REMEASURE_SPREAD * 100} %)` : ''}, raymath ${fmtNs(median(perCase[ref]))}  ` +
        `(${el.toFixed(0)} s elapsed, ~${((el / done) * (total - done)).toFixed(0)} s left)`,
    );
  }
  return cases.map((c, k) => {
    const runs = perCase[k];
    const m = median(runs);
    const spread = spreadOf(runs);
    const r: CaseResult = { op: c.op, method: c.method, lib: c.lib, runs, median: m, min: Math.min(...runs), spread, note: c.note };
    if (remeasured[k]) r.remeasured = true;
    return r;
  });
}

/** Median over runs of the run-by-run ratio num/den (drift cancels within a run). */
export function ratioOf(results: readonly CaseResult[], num: Target['num'], den: Target['den']): { ratio: number; spread: number } | null {
  const a = results.find((r) => matches(r, num));
  const b = results.find((r) => matches(r, den));
  if (!a || !b) return null;
  const rs = a.runs.map((x, i) => x / b.runs[i]);
  const m = median(rs);
  return { ratio: m, spread: (Math.max(...rs) - Math.min(...rs)) / m };
}

function matches(r: CaseResult, q: { op: string; lib: Lib; method?: string }): boolean {
  return r.op === q.op && r.lib === q.lib && (q.method === undefined || r.method === q.method);
}
