/**
 * Joint limits as active constraints inside the step (lesson 9's rule), the one home of it for
 * every solve (the serial IKSolver's, the tree solver's, and each level of the task-priority solve):
 *   a joint that Θ + dΘ would carry past a limit steps to the limit and is held there, its column
 *   removed and the motion it still makes taken out of dX, and the rest is solved again:
 *     J_F dΘ_F = dX − Σ_{j held} J_j (limit_j − θ_j),   dΘ_j = limit_j − θ_j  for j held,
 *   at most LIMIT_PASSES re-solves a step (each pass holds the joints the last one carried past).
 * Clamping Θ + dΘ after the step instead keeps pushing the joints into their stops: on the
 * humanoid's FK-made goals, 2.8 joints a solve ended at a limit and the median solve took 45
 * iterations (issue 20).
 *
 * Free functions on typed arrays, gl-matrix style: the caller owns every buffer; nothing allocates.
 */
import type { Chain } from '../chain.ts';

/**
 * Re-solves per step for the joint limits. Measured on the humanoid's FK-made goals: 1, 3 and 8
 * passes converged alike (93.5, 92.5, 92.5 % of 200 position goal sets); 8 bounds the work of a
 * step with many joints at their stops.
 */
export const LIMIT_PASSES = 8;

/**
 * The joints not yet held (locked[j] = 0) that θ + dΘ carries past a limit: held now (locked[j]
 * = 1), each at its limit, lockAt[j] (exactly: θ + (limit − θ) may round off it), by the step
 * lockStep[j] = limit − θ_j. Returns how many it held.
 */
export function holdPastLimits(
  chain: Chain,
  theta: Float64Array,
  dTheta: Float64Array,
  locked: Uint8Array,
  lockAt: Float64Array,
  lockStep: Float64Array,
): number {
  const n = chain.n,
    lower = chain.lower,
    upper = chain.upper;
  let held = 0;
  for (let j = 0; j < n; j++) {
    if (locked[j]) continue;
    const t = theta[j] + dTheta[j];
    if (t > upper[j] || t < lower[j]) {
      locked[j] = 1;
      lockAt[j] = t > upper[j] ? upper[j] : lower[j];
      lockStep[j] = lockAt[j] - theta[j];
      held++;
    }
  }
  return held;
}

/**
 * The reduced system of a step with joints held (J m × n row-major, dX m):
 *   J' = J with the held columns zeroed,  dX' = dX − Σ_{j held} J_j lockStep_j,
 * into Jout and dXout (which must not be J and dX).
 */
export function reduceToFreeJoints(
  J: Float64Array,
  dX: Float64Array,
  m: number,
  n: number,
  locked: Uint8Array,
  lockStep: Float64Array,
  Jout: Float64Array,
  dXout: Float64Array,
): void {
  for (let r = 0; r < m; r++) {
    const o = r * n;
    let s = dX[r];
    for (let j = 0; j < n; j++) {
      const v = J[o + j];
      if (locked[j]) {
        s -= v * lockStep[j];
        Jout[o + j] = 0;
      } else Jout[o + j] = v;
    }
    dXout[r] = s;
  }
}
