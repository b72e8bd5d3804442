/**
 * A lesson figure's keyframes (the lecture's slides 2–10; lessons 1 and 12): the kinds of
 * in-between, and which keys count. Pure TypeScript. The in-betweens themselves are
 * inbetweens.ts's (keyInbetweens), which a page loads when a figure first plays its keys.
 */
import { type Chain, computeFrames } from '../../solver/index.ts';

/** The in-betweens a lesson figure offers (`interp=`): the animation model's. */
export {
  KEY_INTERPOLATIONS as FIGURE_INTERPOLATIONS,
  type KeyInterpolation as FigureInterpolation,
} from '../animation/interpolations.ts';

/** The animation's frame rate, at which a lesson figure plays in-betweens: film's 24. */
export const KEY_FPS = 24;

/** The tip E (the chain's first effector) at pose θ. */
export function tipOf(chain: Chain, theta: ArrayLike<number>): [number, number, number] {
  const f = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount)),
    o = 16 * chain.jointCount + 12;
  return [f[o], f[o + 1], f[o + 2]];
}

/**
 * check=keys-set: the keys that count, in the order they were set. A key counts when its tip is
 * more than `apart` from the tip of every key counted before it (the first key always counts), so
 * that a key set twice at one pose, or a pose nudged by less than `apart`, counts once.
 */
export function keysApart(
  chain: Chain,
  keys: readonly (readonly number[])[],
  apart: number,
): number[] {
  const counted: [number, number, number][] = [],
    out: number[] = [];
  keys.forEach((k, i) => {
    const e = tipOf(chain, k);
    if (counted.every((c) => Math.hypot(c[0] - e[0], c[1] - e[1], c[2] - e[2]) > apart)) {
      counted.push(e);
      out.push(i);
    }
  });
  return out;
}

/** The distance from p to the segment ab (3D). */
export function distanceToSegment(
  p: readonly number[],
  a: readonly number[],
  b: readonly number[],
): number {
  const ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
    ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
  const len2 = ab[0] ** 2 + ab[1] ** 2 + ab[2] ** 2;
  const t =
    len2 > 0 ? Math.min(1, Math.max(0, (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2)) : 0;
  return Math.hypot(ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]);
}
