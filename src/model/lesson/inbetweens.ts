/**
 * A lesson figure's in-betweens (lessons 1 and 12), by the kinds keys.ts names, on the same keys
 * Θ_0 … Θ_K (F frames from each key to the next):
 * - 'linear': each joint angle linearly (keyframes.ts inbetweens, as lesson 1 always had it);
 * - 'spline': uniform Catmull–Rom through the keys, in the joint angles (keyframes.ts);
 * - 'goals':  the tip's position linearly, G(u) = (1 − u) E(Θ_a) + u E(Θ_b), and IK for the pose
 *   at every frame: the keyframe animation's 'goals' in-betweens (animation/animation.ts
 *   sampleAnimation: IKSolver, DLS, from the linear in-between of the angles, restarts 0),
 *   so that a lesson plays them exactly as the character page does.
 * At a key's own frame the pose is the key, whichever the kind. A module of its own: it brings
 * in the animation model, which a lesson page loads only when a figure first plays its keys.
 */
import type { Chain } from '../../solver/index.ts';
import { createAnimation, sampleAnimation } from '../animation/animation.ts';
import type { KeyInterpolation } from '../animation/interpolations.ts';
import { inbetweens } from '../keyframes.ts';
import { KEY_FPS, distanceToSegment, tipOf } from './keys.ts';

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
