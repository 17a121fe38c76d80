/**
 * Assertions shared by the suites. Independent of src.
 */
import { expect } from 'vitest';

/** Fails if any element is NaN (or, with `finite`, ±Infinity). */
export function expectNoNaN(values: ArrayLike<number>, what = 'result', finite = true): void {
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (Number.isNaN(v) || (finite && !Number.isFinite(v))) {
      expect.fail(`${what}[${i}] is ${v} in [${Array.from(values).join(', ')}]`);
    }
  }
}

/** Tracks the worst value of an error metric, with the input that produced it; NaN counts as worst. */
export class Worst<T = unknown> {
  value = 0;
  input: T | undefined;
  count = 0;
  add(error: number, input?: T): void {
    this.count++;
    if (Number.isNaN(error)) error = Infinity;
    if (error > this.value) {
      this.value = error;
      this.input = input;
    }
  }
  /** Asserts the worst error is within `bound`, naming the offending input. */
  expectAtMost(bound: number, what: string): void {
    expect(this.count, `${what}: no samples`).toBeGreaterThan(0);
    if (!(this.value <= bound)) {
      expect.fail(`${what}: worst error ${this.value} > ${bound} ` +
        `at ${JSON.stringify(this.input, (_, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float32Array) : v))}`);
    }
  }
}
