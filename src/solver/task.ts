/**
 * The task space: which rows of the lecture's 6×n Jacobian a solve uses, and where a goal is
 * in them. This is the one place that says it; the IK iteration, the lessons' live numbers and
 * their plots all read it from here.
 *
 * - A spatial chain uses the linear rows v_x v_y v_z (dX_{1..3} = G − E), and with an
 *   orientation goal also the angular rows ω_x ω_y ω_z: m = 3 or 6.
 * - A planar chain moves in one plane, so the rows across the plane are zero and the rotation
 *   about in-plane axes is impossible. It uses the linear rows projected on the plane's basis
 *   e₁, e₂, and with an orientation goal the rotation about the plane's normal: m = 2 or 3.
 *   κ then measures the arm, not the missing third axis.
 *
 * Reachability: ‖E − P₁‖ is bounded over every pose by the chain's greatest reach R (the fixed
 * distances between consecutive joint origins and the tool, plus prismatic travel), and, for a
 * chain of revolute joints only, from below by r = max(0, 2·d_max − Σd). So a goal with
 * ‖G − P₁‖ > R or ‖G − P₁‖ < r is provably out of reach; so is a goal off a planar chain's plane.
 * This is the lecture's "fully extended … and the goal is still out of reach", made a proof.
 */
import {
  type Chain,
  JOINT_PRISMATIC,
  SUPPORTED_EXTENT,
  extentLimit,
  shortNumber,
} from './chain.ts';
import { hypot3, norm2Into } from './linalg.ts';

/** Task rows m: 2 or 3 for a planar chain, 3 or 6 for a spatial one. */
export function taskRows(chain: Chain, orientation = false): number {
  return (chain.planar ? 2 : 3) + (orientation ? (chain.planar ? 1 : 3) : 0);
}

/**
 * The row selection S (m×6 row-major, into `out`, 36 entries enough) with J_task = S·J and
 * dX_task = S·dX₆: identity rows for a spatial chain, the plane's basis for a planar one.
 */
export function taskSelection(chain: Chain, orientation: boolean, out: Float64Array): Float64Array {
  out.fill(0);
  const pl = chain.planar;
  if (pl) {
    for (let c = 0; c < 3; c++) {
      out[c] = pl.e1[c];
      out[6 + c] = pl.e2[c];
    }
    if (orientation) for (let c = 0; c < 3; c++) out[12 + 3 + c] = pl.normal[c];
  } else {
    const m = orientation ? 6 : 3;
    for (let r = 0; r < m; r++) out[r * 6 + r] = 1;
  }
  return out;
}

/**
 * The task Jacobian J_task = S·J₆ (m×n row-major) into `out`. A spatial chain's task rows are
 * the first m rows of J₆, copied; IKSolver reads those rows in place instead.
 */
export function taskJacobian(
  chain: Chain,
  J6: ArrayLike<number>,
  m: number,
  out: Float64Array,
): Float64Array {
  const n = chain.n,
    pl = chain.planar;
  if (!pl) {
    for (let i = 0; i < m * n; i++) out[i] = J6[i];
    return out;
  }
  for (let j = 0; j < n; j++) {
    const vx = J6[j],
      vy = J6[n + j],
      vz = J6[2 * n + j];
    out[j] = vx * pl.e1[0] + vy * pl.e1[1] + vz * pl.e1[2];
    out[n + j] = vx * pl.e2[0] + vy * pl.e2[1] + vz * pl.e2[2];
    if (m > 2)
      out[2 * n + j] =
        J6[3 * n + j] * pl.normal[0] + J6[4 * n + j] * pl.normal[1] + J6[5 * n + j] * pl.normal[2];
  }
  return out;
}

/** Task coordinates of a world point: (p − o)·e₁, (p − o)·e₂ in the plane, else x, y, z. */
export function taskPoint(
  chain: Chain,
  p: ArrayLike<number>,
  out: Float64Array | number[],
  offset = 0,
): typeof out {
  const pl = chain.planar;
  if (pl) {
    const d0 = p[offset] - pl.origin[0],
      d1 = p[offset + 1] - pl.origin[1],
      d2 = p[offset + 2] - pl.origin[2];
    out[0] = d0 * pl.e1[0] + d1 * pl.e1[1] + d2 * pl.e1[2];
    out[1] = d0 * pl.e2[0] + d1 * pl.e2[1] + d2 * pl.e2[2];
  } else {
    out[0] = p[offset];
    out[1] = p[offset + 1];
    out[2] = p[offset + 2];
  }
  return out;
}

/** Why a goal is provably out of reach, or 'no' when no pose is ruled out by the bounds. */
export type OutOfReach = 'no' | 'beyond-reach' | 'inside-reach' | 'off-plane';

export interface ReachBounds {
  /** P₁ before the first joint moves (the point every pose keeps fixed), world. */
  readonly anchor: readonly [number, number, number];
  /** R: ‖E − P₁‖ ≤ R at every pose (Chain.reach; Infinity with unlimited prismatic travel). */
  readonly outer: number;
  /** r: ‖E − P₁‖ ≥ r at every pose (0 unless the chain is all revolute and one link dominates). */
  readonly inner: number;
}

const boundsCache = new WeakMap<Chain, ReachBounds>();

/** The reach bounds of a chain (computed once per chain). */
export function reachBounds(chain: Chain): ReachBounds {
  let b = boundsCache.get(chain);
  if (b) return b;
  const spec = chain.spec,
    base = chain.base;
  // P₁ = M₀ · origin₁ (a revolute joint turns about its own origin; a prismatic one moves the
  // frames after it, which the reach counts as travel)
  const o = spec.joints[0].origin.xyz;
  const anchor: [number, number, number] = [
    base[0] * o[0] + base[4] * o[1] + base[8] * o[2] + base[12],
    base[1] * o[0] + base[5] * o[1] + base[9] * o[2] + base[13],
    base[2] * o[0] + base[6] * o[1] + base[10] * o[2] + base[14],
  ];
  let inner = 0;
  let revoluteOnly = true;
  for (let j = 0; j < chain.jointCount; j++)
    if (chain.types[j] === JOINT_PRISMATIC) revoluteOnly = false;
  if (revoluteOnly) {
    // the distances d_i between consecutive joint origins and the tool are fixed; by the reverse
    // triangle inequality ‖E − P₁‖ ≥ d_max − Σ_{i≠max} d_i
    const d = spec.joints.slice(1).map((jt) => Math.hypot(...jt.origin.xyz));
    d.push(Math.hypot(...spec.tool.xyz));
    const sum = d.reduce((a, x) => a + x, 0),
      max = Math.max(...d);
    inner = Math.max(0, 2 * max - sum);
  }
  b = Object.freeze({ anchor: Object.freeze(anchor), outer: chain.reach, inner });
  boundsCache.set(chain, b);
  return b;
}

/**
 * Whether no pose of the chain (within or without its limits) can put E on G, and why.
 * `slack` is a length below which a difference does not count (the solve's tolerance).
 */
export function outOfReach(chain: Chain, goal: ArrayLike<number>, slack: number): OutOfReach {
  _goal[0] = goal[0];
  _goal[1] = goal[1];
  _goal[2] = goal[2];
  _reach[REACH_SLACK_SLOT] = slack;
  return goalOutOfReach(chain, _goal, 0, _reach);
}

const _goal = /*@__PURE__*/ new Float64Array(3);
/** goalOutOfReach's scratch: the offset G − P₁ (three), ‖G − P₁‖, and the slack. */
const _reach = /*@__PURE__*/ new Float64Array(5);
const REACH_SLACK_SLOT = 4;

/**
 * outOfReach for a step's hot path: G at goal[at..at+2] and the slack in slack[4] (slack is a
 * scratch of at least 5 numbers, written at 0..3), so that no double is passed or returned: a
 * call that is not inlined boxes them, an allocation each (tests/solver/alloc.test.ts).
 */
export function goalOutOfReach(
  chain: Chain,
  goal: ArrayLike<number>,
  at: number,
  slack: Float64Array,
): OutOfReach {
  const pl = chain.planar,
    tol = slack[REACH_SLACK_SLOT];
  if (pl) {
    const off =
      (goal[at] - pl.origin[0]) * pl.normal[0] +
      (goal[at + 1] - pl.origin[1]) * pl.normal[1] +
      (goal[at + 2] - pl.origin[2]) * pl.normal[2];
    if (Math.abs(off) > tol) return 'off-plane';
  }
  const b = reachBounds(chain),
    a = b.anchor;
  slack[0] = goal[at] - a[0];
  slack[1] = goal[at + 1] - a[1];
  slack[2] = goal[at + 2] - a[2];
  norm2Into(slack, 3, slack, 0, 3);
  const d = slack[3];
  if (d > b.outer + tol) return 'beyond-reach';
  if (d < b.inner - tol) return 'inside-reach';
  return 'no';
}

/** ‖G − P₁‖, the distance the reach bounds are compared with. */
export function distanceFromAnchor(chain: Chain, goal: ArrayLike<number>): number {
  const a = reachBounds(chain).anchor;
  return hypot3(goal[0] - a[0], goal[1] - a[1], goal[2] - a[2]);
}

/**
 * The supported range of goals (README, "Supported range"): every coordinate within ±10¹⁵⁰.
 * 10¹⁵⁰ is the largest round decade whose squares, three summed, are still finite doubles
 * (√(1.8·10³⁰⁸/3) ≈ 7.7·10¹⁵³), so that no sum of squares formed anywhere from a goal (here, in
 * three.js, in a plot) can overflow; the solver's own norms are scaled (linalg.norm2Into) and
 * would hold further. Every goal beyond the chain's reach, however far inside this bound, ends
 * 'unreachable' (tests/solver/regression-scale-far-goals.test.ts).
 */
export const MAX_GOAL_COORDINATE = 1e150;

/**
 * The largest |G_i| a goal of this chain may have: MAX_GOAL_COORDINATE; with a prismatic joint
 * without limits, the chain's supported extent SUPPORTED_EXTENT · min(1, s) (chain.ts). Such a
 * chain can reach any distance, and beyond its supported extent the rounding of E comes within
 * a factor 45 of the default tolerance and then passes it: a far goal that the chain could reach
 * would end 'stalled' without being stuck.
 */
export function goalLimit(chain: Chain): number {
  return chain.reach === Infinity ? extentLimit(chain.scale) : MAX_GOAL_COORDINATE;
}

/** Throws a RangeError naming the coordinate unless every |G_i| ≤ goalLimit(chain). */
export function checkGoalPosition(
  chain: Chain,
  goal: ArrayLike<number>,
  what = 'goal.position',
): void {
  const lim = goalLimit(chain);
  for (let i = 0; i < 3; i++) {
    if (!(Math.abs(goal[i]) <= lim)) {
      throw new RangeError(
        `${what}[${i}] is ${goal[i]}; goals are supported within ±${shortNumber(lim)}` +
          (chain.reach === Infinity
            ? ` for a chain with unlimited prismatic travel (${shortNumber(SUPPORTED_EXTENT)}·min(1, s), its supported extent)`
            : ''),
      );
    }
  }
}
