/**
 * The goal set of the IK iteration (solver.ts): one goal per effector, each a target position
 * and optionally an orientation, with a weight on its rows and a priority level; checked here,
 * once, for IKSolver.setGoals and solveIK. Also each goal's provable reach bound, a pinned
 * effector's goal, and the stacked Jacobian's block structure. Set-up code: it allocates.
 */
import type { Quat } from '../types.ts';
import { type Chain, JOINT_PRISMATIC } from '../chain.ts';
import { computeFrames } from '../kinematics.ts';
import type { JacobianBlocks } from '../inverse.ts';
import { mat4Copy, quatFromMat4 } from '../linalg.ts';
import { checkGoalPosition, taskRows } from '../task.ts';

/** One goal: an effector's target position, and optionally orientation, with a weight on its rows. */
export interface MultiGoal {
  /** The effector's name (chain.effectors.names). */
  effector: string;
  /** The target position G (world). */
  position: ArrayLike<number>;
  /** The target orientation, unit quaternion [x, y, z, w] (normalized if it is not). */
  orientation?: Quat | ArrayLike<number>;
  /** The weight w > 0 on this goal's rows of J and dX (default 1). */
  weight?: number;
  /**
   * The priority level: 1 (the default) is the highest, then 2, 3, … up to MULTI_MAX_PRIORITY.
   * A lower level is solved in the null space of the higher ones (solver.ts, prioritySolve).
   */
  priority?: number;
}

/** The highest priority level a goal may have (1 is the highest priority). */
export const MULTI_MAX_PRIORITY = 8;

/** A checked goal set, as flat arrays (K goals). */
export interface GoalSet {
  K: number;
  effector: Int32Array;
  /** Task rows per goal (task.ts taskRows: 3 or 6; a planar chain's 2 or 3). */
  rows: Int32Array;
  oriented: Uint8Array;
  weight: Float64Array;
  /** 3 per goal. */
  position: Float64Array;
  /** 4 per goal, unit ([0, 0, 0, 1] without an orientation). */
  quat: Float64Array;
  priority: Int32Array;
}

/** Check `goals` against the chain (throws a RangeError naming the field) and flatten them. */
export function parseGoals(chain: Chain, goals: readonly MultiGoal[]): GoalSet {
  const names = chain.effectors.names;
  if (!Array.isArray(goals) || goals.length === 0)
    throw new RangeError(
      `goals must be a non-empty array of { effector, position, orientation?, weight?, priority? } (the chain "${chain.name}" has effectors: ${names.join(', ')})`,
    );
  if (goals.length > chain.effectors.count)
    throw new RangeError(
      `goals has ${goals.length} entries; the chain "${chain.name}" has ${chain.effectors.count} effectors (${names.join(', ')})`,
    );
  const seen = new Map<number, number>();
  const K = goals.length;
  const set: GoalSet = {
    K,
    effector: new Int32Array(K),
    rows: new Int32Array(K),
    oriented: new Uint8Array(K),
    weight: new Float64Array(K),
    position: new Float64Array(3 * K),
    quat: new Float64Array(4 * K),
    priority: new Int32Array(K),
  };
  goals.forEach((g, i) => {
    if (typeof g !== 'object' || g === null)
      throw new RangeError(
        `goals[${i}] must be an object { effector, position, orientation?, weight?, priority? }`,
      );
    const e = typeof g.effector === 'string' ? chain.effectorIndex(g.effector) : -1;
    if (e < 0)
      throw new RangeError(
        `goals[${i}].effector: the chain "${chain.name}" has no effector named ${JSON.stringify(String(g.effector))} (it has: ${names.join(', ')})`,
      );
    if (seen.has(e))
      throw new RangeError(
        `goals[${i}].effector: "${g.effector}" already has a goal (goals[${seen.get(e)}]); one goal per effector`,
      );
    seen.set(e, i);
    set.effector[i] = e;
    const p = g.position;
    if (
      p == null ||
      typeof p.length !== 'number' ||
      p.length !== 3 ||
      ![0, 1, 2].every((c) => typeof p[c] === 'number' && Number.isFinite(p[c]))
    ) {
      throw new RangeError(
        `goals[${i}].position must be three finite numbers [x, y, z] (got ${p == null ? String(p) : Array.from(p as ArrayLike<unknown>, String).join(', ')})`,
      );
    }
    checkGoalPosition(chain, p, `goals[${i}].position`);
    for (let c = 0; c < 3; c++) set.position[3 * i + c] = p[c];
    const q = g.orientation;
    if (q !== undefined) {
      if (
        q == null ||
        typeof q.length !== 'number' ||
        q.length !== 4 ||
        ![0, 1, 2, 3].every((c) => typeof q[c] === 'number' && Number.isFinite(q[c]))
      ) {
        throw new RangeError(
          `goals[${i}].orientation must be a quaternion [x, y, z, w] of four finite numbers`,
        );
      }
      const len = Math.hypot(q[0], q[1], q[2], q[3]);
      if (!(len > 1e-12))
        throw new RangeError(`goals[${i}].orientation must be a non-zero quaternion [x, y, z, w]`);
      for (let c = 0; c < 4; c++) set.quat[4 * i + c] = q[c] / len;
      set.oriented[i] = 1;
      set.rows[i] = taskRows(chain, true);
    } else {
      set.quat[4 * i + 3] = 1;
      set.rows[i] = taskRows(chain, false);
    }
    const wi = g.weight ?? 1;
    if (!(typeof wi === 'number' && Number.isFinite(wi) && wi > 0))
      throw new RangeError(`goals[${i}].weight must be a finite number > 0 (got ${String(wi)})`);
    set.weight[i] = wi;
    const pr = g.priority ?? 1;
    if (!(Number.isInteger(pr) && pr >= 1 && pr <= MULTI_MAX_PRIORITY))
      throw new RangeError(
        `goals[${i}].priority must be a whole number from 1 (the highest) to ${MULTI_MAX_PRIORITY} (got ${String(pr)})`,
      );
    set.priority[i] = pr;
  });
  return set;
}

/**
 * A goal at an effector's current pose at θ (its position and orientation): a pinned effector.
 * Allocates (set-up, not a hot path).
 */
export function pinGoal(
  chain: Chain,
  theta: ArrayLike<number>,
  effector: string,
  weight = 1,
): MultiGoal {
  chain.checkTheta(theta);
  const e = chain.effectorIndex(effector);
  if (e < 0)
    throw new RangeError(
      `pinGoal: the chain "${chain.name}" has no effector named ${JSON.stringify(String(effector))} (it has: ${chain.effectors.names.join(', ')})`,
    );
  const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
  const f = mat4Copy(new Float64Array(16), 0, frames, 16 * (chain.jointCount + e));
  const q = quatFromMat4([0, 0, 0, 1], f) as Quat;
  return { effector, position: [f[12], f[13], f[14]], orientation: q, weight };
}

/**
 * A tree's longest path from the base to an effector: Σ ‖origin.xyz‖ of the joints on it and of
 * the effector's own origin (prismatic travel not counted), or chain.scale if that is 0. The
 * length a page's λ is a fraction of on a tree (model/options.ts pageLambda): chain.scale sums
 * every branch (4.75 m on the humanoid, whose longest path is about 1.28 m).
 */
export function treeReach(chain: Chain): number {
  const n = chain.jointCount,
    along = new Float64Array(n);
  const len = (f: Float64Array, o: number) => Math.hypot(f[o + 12], f[o + 13], f[o + 14]);
  for (let j = 0; j < n; j++)
    along[j] = (chain.parents[j] >= 0 ? along[chain.parents[j]] : 0) + len(chain.fixed, 16 * j);
  let best = 0;
  for (let e = 0; e < chain.effectors.count; e++) {
    const p = chain.effectors.parents[e];
    best = Math.max(best, (p >= 0 ? along[p] : 0) + len(chain.effectors.origins, 16 * e));
  }
  return best > 0 ? best : chain.scale;
}

/** The relative slack of the reach test (rounding in the lengths' sum). */
export const REACH_SLACK = 1e-9;

/**
 * For each of the given effectors, a provable bound of where it can be: every pose keeps it
 * within R_e of A_e, where A_e is the origin of the first joint on its path from the base (fixed:
 * the base's frame times that joint's origin) and R_e the sum of the lengths of the origins after
 * it on the path and of the effector's own, plus each prismatic joint's largest travel (Infinity
 * when one has no limit: a floating root's translations). Allocates (set-up).
 */
export function goalReachBounds(
  chain: Chain,
  effectors: ArrayLike<number>,
): { anchors: Float64Array; reach: Float64Array } {
  const K = effectors.length,
    anchors = new Float64Array(3 * K),
    reach = new Float64Array(K);
  const len = (f: Float64Array, o: number) => Math.hypot(f[o + 12], f[o + 13], f[o + 14]);
  const b = chain.base,
    fx = chain.fixed;
  for (let g = 0; g < K; g++) {
    const e = effectors[g];
    // the path from the effector's joint up to a root
    const path: number[] = [];
    for (let j = chain.effectors.parents[e]; j >= 0; j = chain.parents[j]) path.push(j);
    let r = len(chain.effectors.origins, 16 * e);
    for (const j of path) {
      if (chain.types[j] === JOINT_PRISMATIC) {
        const [lo, hi] = chain.jointRange(j);
        const t = Math.max(Math.abs(lo), Math.abs(hi));
        r += Number.isFinite(t) ? t : Infinity;
      }
    }
    // the lengths after the first joint (the first one's origin is the anchor)
    for (let i = 0; i < path.length - 1; i++) r += len(fx, 16 * path[i]);
    reach[g] = r;
    // A = base · origin of the root joint (or the base, for an effector on no joint)
    const root = path.length ? path[path.length - 1] : -1;
    const o = 16 * root,
      x = root >= 0 ? fx[o + 12] : 0,
      y = root >= 0 ? fx[o + 13] : 0,
      z = root >= 0 ? fx[o + 14] : 0;
    anchors[3 * g] = b[0] * x + b[4] * y + b[8] * z + b[12];
    anchors[3 * g + 1] = b[1] * x + b[5] * y + b[9] * z + b[13];
    anchors[3 * g + 2] = b[2] * x + b[6] * y + b[10] * z + b[14];
  }
  return { anchors, reach };
}

/**
 * The stacked J's block structure for these goals (JacobianBlocks): each row's goal, and for each
 * pair of goals the columns that both goals' effectors depend on. Allocates (set-up).
 */
export function goalBlocks(chain: Chain, set: GoalSet): JacobianBlocks {
  const n = chain.n,
    K = set.K,
    eff = set.effector,
    anc = chain.effectors.ancestors;
  const starts: number[] = [0],
    cols: number[] = [];
  for (let g = 0; g < K; g++)
    for (let h = 0; h <= g; h++) {
      for (let j = 0; j < n; j++)
        if (anc[eff[g] * n + j] === 1 && anc[eff[h] * n + j] === 1) cols.push(j);
      starts.push(cols.length);
    }
  const rowGroup = new Int32Array(6 * chain.effectors.count);
  for (let g = 0, row = 0; g < K; g++) for (let c = 0; c < set.rows[g]; c++) rowGroup[row++] = g;
  return { rowGroup, start: Int32Array.from(starts), cols: Int32Array.from(cols) };
}
