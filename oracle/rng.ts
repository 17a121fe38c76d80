/**
 * Seeded random inputs for tests and benchmarks. Independent of src.
 * SplitMix32-style generator: fast, deterministic, good enough for test inputs.
 */
export class Rng {
  private s: number;
  constructor(seed = 0x9e3779b9) {
    this.s = seed >>> 0;
  }
  /** Uniform in [0, 1). */
  next(): number {
    this.s = (this.s + 0x9e3779b9) >>> 0;
    let z = this.s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    z = (z ^ (z >>> 16)) >>> 0;
    // 53-bit uniform from two draws would be nicer; 32 bits is plenty for inputs.
    return z / 4294967296;
  }
  /** Uniform in [lo, hi). */
  range(lo: number, hi: number): number {
    return lo + (hi - lo) * this.next();
  }
  /** Integer in [0, n). */
  int(n: number): number {
    return Math.floor(this.next() * n);
  }
  /** Standard normal (Box–Muller). */
  normal(): number {
    const u = 1 - this.next();
    const v = this.next();
    return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
  }
  /** Log-uniform magnitude in [10^lo, 10^hi) with a random sign. */
  logMagnitude(lo: number, hi: number): number {
    const m = Math.pow(10, this.range(lo, hi));
    return this.next() < 0.5 ? -m : m;
  }
  /** Random float32-representable vector with components in [lo, hi). */
  vec3(lo = -1, hi = 1): Float32Array {
    return Float32Array.of(this.range(lo, hi), this.range(lo, hi), this.range(lo, hi));
  }
  /** Uniform random unit direction (rounded to float32). */
  unitVec3(): Float32Array {
    for (;;) {
      const x = this.normal(), y = this.normal(), z = this.normal();
      const l = Math.hypot(x, y, z);
      if (l > 1e-6) return Float32Array.of(x / l, y / l, z / l);
    }
  }
  /** Uniform random unit quaternion [x, y, z, w] (Shoemake), rounded to float32. */
  quat(): Float32Array {
    const u1 = this.next(), u2 = this.next() * 2 * Math.PI, u3 = this.next() * 2 * Math.PI;
    const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
    return Float32Array.of(a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3));
  }
  /** Random affine column-major 4×4 (float32): linear part uniform in [−2, 2], translation in [−10, 10]. */
  affine(): Float32Array {
    const m = new Float32Array(16);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = this.range(-2, 2);
    m[12] = this.range(-10, 10);
    m[13] = this.range(-10, 10);
    m[14] = this.range(-10, 10);
    m[15] = 1;
    return m;
  }
  /** Random projective 4×4: {@link affine} with a last row in [−0.1, 0.1]³ × [1, 2] (w stays in [0.7, 2.3] on [−1, 1]³). */
  projective(): Float32Array {
    const m = this.affine();
    m[3] = this.range(-0.1, 0.1);
    m[7] = this.range(-0.1, 0.1);
    m[11] = this.range(-0.1, 0.1);
    m[15] = this.range(1, 2);
    return m;
  }
}
