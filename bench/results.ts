/**
 * What a benchmark run records (docs/bench/results.json), and how it is written and read back:
 * JSON has no Infinity or NaN, so {@link replacer} writes them as strings and {@link reviver} reads
 * them back. The report, the charts and the stability page all read this type from here.
 */
import type { CaseResult } from './harness.js';
import type { Accuracy } from './stats.js';
import type { ChartPoint } from './family.js';
import type { PeerSummary, TargetResult } from './table.js';
import type { Figure } from './figure.js';

export interface Results {
  machine: { os: string; cpu: string; cores: number; node: string; date: string };
  mode: 'quick' | 'full';
  timing: { runs: number; minCpuMs: number; unit: string };
  speed: CaseResult[];
  /** per operation: raymath's main method against the fastest peer library */
  fastestPeers?: PeerSummary[];
  targets: TargetResult[];
  accuracy: Accuracy[];
  chart: ChartPoint[];
  /** per family name, its line figures (self-describing: axes with units, one series per line) */
  figures?: Record<string, Figure[]>;
  /** per family: its measurements beyond the timed cases (Family.extra) */
  extra?: Record<string, unknown>;
}

/** JSON has no Infinity or NaN: write them as strings (read back by {@link reviver}). */
export function replacer(_key: string, v: unknown): unknown {
  if (typeof v === 'number' && !Number.isFinite(v)) return String(v);
  return v;
}

/** The inverse of {@link replacer}, for `JSON.parse` of results.json. */
export function reviver(_key: string, v: unknown): unknown {
  return v === 'Infinity' ? Infinity : v === '-Infinity' ? -Infinity : v === 'NaN' ? NaN : v;
}
