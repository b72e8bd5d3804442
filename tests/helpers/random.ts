/** Seeded randomness for tests and benchmarks (the solver's own mulberry32). */
import { mulberry32, randomPose } from '../../src/solver/random.ts';

export { mulberry32 };

/** A matrix with entries uniform in [−1, 1), row-major. */
export function randomMatrix(rand: () => number, m: number, n: number): Float64Array {
  return Float64Array.from({ length: m * n }, () => rand() * 2 - 1);
}

/** Uniform joint values within limits (or [−π, π) where a joint has none). */
export function randomTheta(
  rand: () => number,
  lower: ArrayLike<number>,
  upper: ArrayLike<number>,
): number[] {
  return randomPose(new Array<number>(lower.length), rand, lower, upper) as number[];
}
