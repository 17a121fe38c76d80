/**
 * The element limit of the kernels' count rule (an internal module: not in the package's exports),
 * shared by `batch` and `simd` so that both name the same limit in their `RangeError`.
 */

/**
 * Whole elements of `stride` numbers that both arrays hold: `min(floor(inLength / stride),
 * floor(outLength / stride))`, the `available` that `validate.checkCount` checks a `count` against.
 */
export function available(inLength: number, outLength: number, stride: number): number {
  const a = Math.floor(inLength / stride), b = Math.floor(outLength / stride);
  return a < b ? a : b;
}
