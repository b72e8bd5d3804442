/**
 * A lesson figure's keyframes and their in-betweens (the lecture's slides 2–10; lessons 1 and 12).
 * Pure TypeScript.
 *
 * The three kinds of in-between, on the same keys Θ_0 … Θ_K (F frames from each key to the next):
 * - 'linear': each joint angle linearly (keyframes.ts inbetweens, as lesson 1 always had it);
 * - 'spline': uniform Catmull–Rom through the keys, in the joint angles (keyframes.ts);
 * - 'goals':  the tip's position linearly, G(u) = (1 − u) E(Θ_a) + u E(Θ_b), and IK for the pose
 *   at every frame: the keyframe animation's 'goals' in-betweens (animation/animation.ts
 *   sampleAnimation: MultiIKSolver, DLS, from the linear in-between of the angles, restarts 0),
 *   so that a lesson plays them exactly as the character page does.
 * At a key's own frame the pose is the key, whichever the kind.
 */
import { type Chain, computeFrames } from '../../solver/index.ts';
import { type KeyInterpolation, createAnimation, sampleAnimation } from '../animation/animation.ts';
import { inbetweens } from '../keyframes.ts';

/** The in-betweens a lesson figure offers (`interp=`): the animation model's. */
export {
  KEY_INTERPOLATIONS as FIGURE_INTERPOLATIONS,
  type KeyInterpolation as FigureInterpolation,
} from '../animation/animation.ts';

/** The animation's frame rate, at which a lesson figure plays in-betweens: film's 24. */
export const KEY_FPS = 24;

/**
 * Every frame from the first key to the last, `frames` per segment, the first key included:
 * 1 + frames·(keys − 1) poses.
 */
export function keyInbetweens(
  chain: Chain,
  keys: readonly (readonly number[])[],
  interp: KeyInterpolation,
  frames: number,
): number[][] {
  if (interp !== 'goals') return inbetweens(keys, interp, frames);
  if (keys.length < 2)
    throw new RangeError(`keyInbetweens: needs at least two keys (got ${keys.length})`);
  // key i at frame i·frames of a 24 fps animation, every segment by goals
  const anim = createAnimation(
    KEY_FPS,
    keys.map((theta, i) => ({ t: (i * frames) / KEY_FPS, theta, interp: 'goals' as const })),
  );
  const s = sampleAnimation(chain, anim),
    n = chain.n;
  return Array.from({ length: s.times.length }, (_, f) =>
    Array.from(s.thetas.subarray(f * n, (f + 1) * n)),
  );
}

/** The tip E (the chain's first effector) at pose θ. */
export function tipOf(chain: Chain, theta: ArrayLike<number>): [number, number, number] {
  const f = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount)),
    o = 16 * chain.n + 12;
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

/**
 * What the in-betweens do: the tip's largest distance from the straight line between the tips of
 * the two keys it lies between, the length of the tip's path, and the largest change of the joints'
 * velocity from one frame to the next, ‖Θ_{f+1} − 2Θ_f + Θ_{f−1}‖ · KEY_FPS (rad/s): a kink in the
 * motion at a key, or a quick swing between keys.
 */
export function keyStats(
  chain: Chain,
  keys: readonly (readonly number[])[],
  interp: KeyInterpolation,
  frames: number,
): { maxOffline: number; pathLength: number; velocityJump: number } {
  const poses = keyInbetweens(chain, keys, interp, frames),
    all = poses.map((th) => tipOf(chain, th));
  let maxOffline = 0,
    pathLength = 0,
    velocityJump = 0;
  for (let seg = 0; seg + 1 < keys.length; seg++) {
    const a = all[seg * frames],
      b = all[(seg + 1) * frames];
    for (let i = seg * frames; i <= (seg + 1) * frames; i++)
      maxOffline = Math.max(maxOffline, distanceToSegment(all[i], a, b));
  }
  for (let i = 1; i < all.length; i++)
    pathLength += Math.hypot(
      all[i][0] - all[i - 1][0],
      all[i][1] - all[i - 1][1],
      all[i][2] - all[i - 1][2],
    );
  for (let f = 1; f + 1 < poses.length; f++) {
    velocityJump = Math.max(
      velocityJump,
      KEY_FPS * Math.hypot(...poses[f].map((v, j) => poses[f + 1][j] - 2 * v + poses[f - 1][j])),
    );
  }
  return { maxOffline, pathLength, velocityJump };
}
