/**
 * Keyframes and in-betweens (the lecture's slides 2–5): the poses between two keys, from the
 * keys' joint angles. Pure TypeScript.
 *
 * - 'linear': θ(t) = (1 − t) θ_a + t θ_b on each segment, t = f/F for f = 1 … F.
 * - 'spline': uniform Catmull–Rom through the keys, with the end keys repeated:
 *     θ(t) = ½ [2P₁ + (P₂ − P₀) t + (2P₀ − 5P₁ + 4P₂ − P₃) t² + (3P₁ − P₀ − 3P₂ + P₃) t³],
 *   which passes through every key and has a continuous velocity at each.
 *
 * The two scalar formulas live here, once (lerp, catmullRom); the keyframe animation model
 * (animation/animation.ts) in-betweens with the same functions.
 */
export const INTERPOLATIONS = ['linear', 'spline'] as const;
export type Interpolation = (typeof INTERPOLATIONS)[number];

/** Linear interpolation, (1 − u) a + u b: a at u = 0, b at u = 1 (both exactly). */
export function lerp(a: number, b: number, u: number): number {
  return (1 - u) * a + u * b;
}

/**
 * The uniform Catmull–Rom spline's segment from p1 (u = 0) to p2 (u = 1), with the neighbours p0
 * and p3 setting the tangents (p2 − p0)/2 and (p3 − p1)/2:
 *   ½ [2p₁ + (p₂ − p₀) u + (2p₀ − 5p₁ + 4p₂ − p₃) u² + (3p₁ − p₀ − 3p₂ + p₃) u³].
 * Exactly p1 at u = 0; p2 at u = 1 up to rounding (a caller that needs the key exactly uses it).
 */
export function catmullRom(p0: number, p1: number, p2: number, p3: number, u: number): number {
  const u2 = u * u,
    u3 = u2 * u;
  return (
    0.5 *
    (2 * p1 +
      (p2 - p0) * u +
      (2 * p0 - 5 * p1 + 4 * p2 - p3) * u2 +
      (3 * p1 - p0 - 3 * p2 + p3) * u3)
  );
}

/**
 * The frames from the first key to the last, `framesPerSegment` per segment, the first key
 * included: 1 + framesPerSegment·(keys − 1) poses. Each key must have the same length.
 */
export function inbetweens(
  keys: readonly (readonly number[])[],
  interp: Interpolation,
  framesPerSegment: number,
): number[][] {
  if (keys.length < 2)
    throw new RangeError(`inbetweens: needs at least two keys (got ${keys.length})`);
  const n = keys[0].length;
  if (keys.some((k) => k.length !== n))
    throw new RangeError('inbetweens: every key needs the same number of joint values');
  if (!(Number.isInteger(framesPerSegment) && framesPerSegment >= 1))
    throw new RangeError(
      `inbetweens: framesPerSegment must be a whole number ≥ 1 (got ${framesPerSegment})`,
    );
  const out: number[][] = [[...keys[0]]];
  for (let s = 0; s + 1 < keys.length; s++) {
    const p0 = keys[Math.max(0, s - 1)],
      p1 = keys[s],
      p2 = keys[s + 1],
      p3 = keys[Math.min(keys.length - 1, s + 2)];
    for (let f = 1; f <= framesPerSegment; f++) {
      const t = f / framesPerSegment;
      out.push(
        Array.from({ length: n }, (_, j) =>
          interp === 'linear' ? lerp(p1[j], p2[j], t) : catmullRom(p0[j], p1[j], p2[j], p3[j], t),
        ),
      );
    }
  }
  return out;
}
