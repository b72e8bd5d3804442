/**
 * The closed-form solutions of a `puma6` figure's goal, as the solutions table shows them and as
 * quoted numbers measure them: every Θ that puts the tool at the goal's position and orientation
 * (src/solver/wristPartitioned.ts, up to eight), each with its branch names and whether it is
 * within the joint limits, and which of them the pose shown is. Pure TypeScript (the build runs it
 * in Node; the page loads it with the table, on demand).
 */
import type { Chain } from '../../solver/index.ts';
// from the module itself, not the solver's index: a module reached through the index goes into
// the chunk the index is in, every page's core (vite.config.ts), instead of this table's own
import {
  type WristPartitionedResult,
  poseFromQuaternion,
  sameModTurn,
  wristPartitionedIK,
} from '../../solver/wristPartitioned.ts';

/** The preset the closed form is written for (its DH table is presets.ts PUMA560_DH). */
export const SOLUTIONS_PRESET = 'puma6';

/**
 * The pose shown "is" solution k when every joint agrees with it to this, modulo a turn (rad).
 * The iteration stops at ‖G − E‖ below 10⁻⁷ m (defaultTolerance), which leaves the joints within
 * about 10⁻⁶ rad of the solution away from a singularity: 10⁻³ rad (0.06°) is far above that and
 * far below the distance between two solutions of a generic goal.
 */
export const REACHED_TOL = 1e-3;

export interface SolutionsView {
  /** The closed form's answer for the goal, or null when the state has no goal with an orientation. */
  readonly result: WristPartitionedResult | null;
  /** Index (0-based) of the solution the pose shown is, to REACHED_TOL, or −1. */
  readonly shown: number;
  /** Solutions within the joint limits. */
  readonly inLimits: number;
}

/** What the view reads of a figure's state (IKState has all of it). */
export interface SolutionsSource {
  readonly chain: Chain;
  readonly chainKey: string;
  readonly theta: ArrayLike<number>;
  readonly goal: ArrayLike<number> | null;
  readonly orientation: ArrayLike<number> | null;
}

/** The joint limits of a chain, [lo, hi] per joint, or null for a joint without. */
export function chainLimits(chain: Chain): ([number, number] | null)[] {
  return Array.from({ length: chain.n }, (_, j) =>
    Number.isFinite(chain.lower[j]) || Number.isFinite(chain.upper[j])
      ? ([chain.lower[j], chain.upper[j]] as [number, number])
      : null,
  );
}

/** The solutions for the state's goal, and which one is shown. Throws for a chain other than puma6. */
export function solutionsView(s: SolutionsSource): SolutionsView {
  if (s.chainKey !== SOLUTIONS_PRESET)
    throw new RangeError(
      `the closed-form solutions are written for ${SOLUTIONS_PRESET} (this figure is ${s.chainKey})`,
    );
  if (!s.goal || !s.orientation) return { result: null, shown: -1, inLimits: 0 };
  const result = wristPartitionedIK(poseFromQuaternion(s.goal, s.orientation), {
    limits: chainLimits(s.chain),
    theta4: s.theta[3],
  });
  return {
    result,
    shown: result.solutions.findIndex((x) => sameModTurn(x.theta, s.theta, REACHED_TOL)),
    inLimits: result.solutions.filter((x) => x.withinLimits).length,
  };
}

/**
 * The quoted-number metrics of the solutions (src/model/lesson/claims.ts), measured at the
 * figure's state after the number's options (theta=, goal=, run=solve, …):
 *   solutions            how many distinct solutions the goal has (0 when none)
 *   solutions-in-limits  how many of them are within the joint limits
 *   solution-shown       k (1-based, the table's row) of the solution the pose shown is, 0 for none
 *   solutionK-degJ       θ_J of solution K, in degrees, as the table shows it
 */
export const SOLUTION_METRIC =
  /^(solutions|solutions-in-limits|solution-shown|solution(\d)-deg(\d))$/;

/** The value of a solution metric in a state, or a sentence saying why there is none. */
export function solutionMetric(metric: string, s: SolutionsSource): number | string {
  if (s.chainKey !== SOLUTIONS_PRESET)
    return `${metric}: the closed-form solutions are for ${SOLUTIONS_PRESET} figures (this one is ${s.chainKey})`;
  const v = solutionsView(s);
  if (!v.result) return `${metric}: the figure's goal has no orientation (orient=…)`;
  if (metric === 'solutions') return v.result.solutions.length;
  if (metric === 'solutions-in-limits') return v.inLimits;
  if (metric === 'solution-shown') return v.shown + 1;
  const m = /^solution(\d)-deg(\d)$/.exec(metric);
  if (!m) return `${metric}: not a solution metric`;
  const k = Number(m[1]),
    j = Number(m[2]);
  const sol = v.result.solutions[k - 1];
  if (!sol) return `${metric}: the goal has ${v.result.solutions.length} solutions`;
  if (!(j >= 1 && j <= 6)) return `${metric}: joints are 1 to 6`;
  return (sol.theta[j - 1] * 180) / Math.PI;
}
