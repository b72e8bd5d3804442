/**
 * Where a page starts a chain: the start pose, and a reachable goal a little way from it. One
 * home for the rule (the pages and the model had the 0.3 rad start four times, and the playground
 * computed its start goal itself). Pure TypeScript.
 */
import { type Chain, forwardKinematics, inPlane } from '../solver/index.ts';
import type { Vec3 } from '../solver/index.ts';

/** The start angle of every joint of a chain without a home pose of its own (a custom chain), rad. */
export const DEFAULT_START_ANGLE = 0.3;

/** DEFAULT_START_ANGLE at every joint, clamped into the limits. */
export function defaultStart(chain: Chain): Float64Array {
  return chain.clampToLimits(new Float64Array(chain.n).fill(DEFAULT_START_ANGLE));
}

/**
 * The start pose (home, clamped into the limits) and a reachable goal a little way from it: the
 * end effector at home + k·(0.35, −0.3, 0.35, …) rad, k = min(1, 3/n), so that a long snake bends
 * rather than curls; in the plane for a planar chain.
 */
export function startAndGoal(
  chain: Chain,
  home: ArrayLike<number> = defaultStart(chain),
): { start: Float64Array; goal: Vec3 } {
  const start = chain.clampToLimits(Float64Array.from(home));
  const k = Math.min(1, 3 / chain.n);
  const t = chain.clampToLimits(
    Float64Array.from(start, (x, j) => x + k * (j % 2 === 0 ? 0.35 : -0.3)),
  );
  return { start, goal: inPlane(chain, forwardKinematics(chain, t).position) };
}
