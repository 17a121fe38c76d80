/**
 * Measured-accuracy reporting. Tests that measure an error against an oracle call `report` with
 * the worst error they saw; with RAYMATH_REPORT=1 set (see `npm run accuracy`) each report is
 * written to dist/accuracy/ and bench/accuracy-table.ts turns them into docs/accuracy.md.
 * Without the variable it does nothing, so tests stay side-effect free.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

export interface AccuracyRecord {
  /** raymath module, e.g. 'vec3' */
  module: string;
  /** function, e.g. 'normalize' */
  fn: string;
  /** input set, e.g. '10^4 random + structured' */
  inputs: string;
  /** error metric, e.g. 'float32 ulps (per component)' */
  metric: string;
  /** worst error seen */
  worst: number;
  /** number of samples */
  samples: number;
  /** the bound the test asserts */
  bound?: number;
  /** peer's worst on the same inputs, where measured */
  peer?: { name: string; worst: number; note?: string };
  note?: string;
}

let counter = 0;

export function report(r: AccuracyRecord): void {
  if (!process.env.RAYMATH_REPORT) return;
  const dir = join(process.cwd(), 'dist', 'accuracy');
  mkdirSync(dir, { recursive: true });
  const name = `${r.module}.${r.fn}.${r.inputs}`.replace(/[^A-Za-z0-9._-]+/g, '_').slice(0, 120);
  writeFileSync(join(dir, `${name}.${process.pid}.${counter++}.json`), JSON.stringify(r) + '\n');
}
