/**
 * Keyframes and in-betweens (the lecture's slides 2–5): the poses between two keys, from the
 * keys' joint angles. Pure TypeScript.
 *
 * - 'linear': θ(t) = (1 − t) θ_a + t θ_b on each segment, t = f/F for f = 1 … F.
 * - 'spline': uniform Catmull–Rom through the keys, with the end keys repeated:
 *     θ(t) = ½ [2P₁ + (P₂ − P₀) t + (2P₀ − 5P₁ + 4P₂ − P₃) t² + (3P₁ − P₀ − 3P₂ + P₃) t³],
 *   which passes through every key and has a continuous velocity at each.
 */
export const INTERPOLATIONS = ['linear', 'spline'] as const;
export type Interpolation = (typeof INTERPOLATIONS)[number];

/**
 * The frames from the first key to the last, `framesPerSegment` per segment, the first key
 * included: 1 + framesPerSegment·(keys − 1) poses. Each key must have the same length.
 */
export function inbetweens(keys: readonly (readonly number[])[], interp: Interpolation, framesPerSegment: number): number[][] {
  if (keys.length < 2) throw new RangeError(`inbetweens: needs at least two keys (got ${keys.length})`);
  const n = keys[0].length;
  if (keys.some((k) => k.length !== n)) throw new RangeError('inbetweens: every key needs the same number of joint values');
  if (!(Number.isInteger(framesPerSegment) && framesPerSegment >= 1)) throw new RangeError(`inbetweens: framesPerSegment must be a whole number ≥ 1 (got ${framesPerSegment})`);
  const out: number[][] = [[...keys[0]]];
  for (let s = 0; s + 1 < keys.length; s++) {
    const p0 = keys[Math.max(0, s - 1)], p1 = keys[s], p2 = keys[s + 1], p3 = keys[Math.min(keys.length - 1, s + 2)];
    for (let f = 1; f <= framesPerSegment; f++) {
      const t = f / framesPerSegment, t2 = t * t, t3 = t2 * t;
      out.push(Array.from({ length: n }, (_, j) => (interp === 'linear'
        ? (1 - t) * p1[j] + t * p2[j]
        : 0.5 * (2 * p1[j] + (p2[j] - p0[j]) * t + (2 * p0[j] - 5 * p1[j] + 4 * p2[j] - p3[j]) * t2 + (3 * p1[j] - p0[j] - 3 * p2[j] + p3[j]) * t3))));
    }
  }
  return out;
}
