/**
 * A small seeded generator, mulberry32 (32-bit state), for deterministic restarts and for
 * reproducible tests and benchmarks. Not for anything that needs unpredictability.
 */

/**
 * One mulberry32 draw in [0, 1) from `state[0]`, which it advances, into out[at]. Allocation-free
 * even where it is not inlined (a double returned from such a call is boxed: the restarts inside
 * IKSolver.step() drew 9 boxed numbers a restart, tests/solver/multi-alloc.test.ts).
 */
export function mulberry32Into(state: Uint32Array, out: Float64Array, at: number): void {
  const a = (state[0] = (state[0] + 0x6d2b79f5) >>> 0);
  let t = a;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  out[at] = ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}

const _draw = /*@__PURE__*/ new Float64Array(1);

/** One mulberry32 draw in [0, 1) from `state[0]`, which it advances. */
export function mulberry32Next(state: Uint32Array): number {
  mulberry32Into(state, _draw, 0);
  return _draw[0];
}

export function mulberry32(seed: number): () => number {
  const state = Uint32Array.of(seed >>> 0);
  return () => mulberry32Next(state);
}

/** Uniform joint values within limits (or [−π, π) where a joint has none), into `out`. */
export function randomPose(
  out: Float64Array | number[],
  rand: () => number,
  lower: ArrayLike<number>,
  upper: ArrayLike<number>,
): typeof out {
  for (let j = 0; j < lower.length; j++) {
    const lo = Number.isFinite(lower[j]) ? lower[j] : -Math.PI;
    const hi = Number.isFinite(upper[j]) ? upper[j] : Math.PI;
    out[j] = lo + rand() * (hi - lo);
  }
  return out;
}

/** randomPose, drawing from a mulberry32 state (see mulberry32Next): allocation-free. */
export function randomPoseFromState(
  out: Float64Array,
  state: Uint32Array,
  lower: ArrayLike<number>,
  upper: ArrayLike<number>,
): Float64Array {
  for (let j = 0; j < lower.length; j++) {
    const lo = Number.isFinite(lower[j]) ? lower[j] : -Math.PI;
    const hi = Number.isFinite(upper[j]) ? upper[j] : Math.PI;
    mulberry32Into(state, out, j);
    out[j] = lo + out[j] * (hi - lo);
  }
  return out;
}
