/**
 * The options of the IK iteration, and the two option sets that matter for teaching:
 *
 * - LECTURE_ITERATION, the lecture's iteration and nothing else: dX = G − E, taken in smaller
 *   steps along G − E when it is long (maxStep), dΘ from the chosen inverse, Θ ← Θ + dΘ. Near a
 *   singularity the pseudoinverse then moves the joints by the full ‖J⁺dX‖.
 * - The safeguards beyond it, each a named toggle (SAFEGUARDS): a joint-space trust region,
 *   step rejection, restarts, variable damping and error-scaled damping. The library's
 *   solveIK() and IKSolver turn them all on by default (ROBUST_DEFAULTS); the pages turn them
 *   off and say which the user turned back on.
 */
import type { Chain } from '../chain.ts';
import { DEFAULT_RCOND } from '../inverse.ts';

/**
 * dls, pinv, sdls and transpose invert (or transpose) J; ccd takes one sweep of cyclic
 * coordinate descent (ccd.ts) toward E + dX, with no Jacobian at all (the record still carries
 * J and its SVD at the pose, for the pages). CCD works on the position: with an orientation goal
 * it ignores the angular rows, and stalls short of the orientation.
 */
export type IKMethod = 'dls' | 'pinv' | 'sdls' | 'transpose' | 'ccd';
export const IK_METHODS: readonly IKMethod[] = ['dls', 'pinv', 'sdls', 'transpose', 'ccd'];

/**
 * The secondary task in the null space of J (nullSpace.ts): none; toward a home posture; away
 * from the joint limits.
 */
export type NullSpaceObjective = 'off' | 'home' | 'limits' | 'manipulability';
export const NULL_SPACE_OBJECTIVES: readonly NullSpaceObjective[] = [
  'off',
  'home',
  'limits',
  'manipulability',
];
/** The gain k of the null-space objective (per iteration): z = k (θ_home − θ), −k ρ ∇H, or k ∇ ln w. */
export const DEFAULT_NULL_SPACE_GAIN = 0.5;

export interface IKOptions {
  /** Default 'dls'. */
  method?: IKMethod;
  /** λ for DLS; with variableDamping, the largest λ (λ_max). Default 0.05 × the chain's scale. */
  lambda?: number;
  /** Safeguard: raise λ from 0 to λ_max as σ_min falls below `singularRegion` (default true). */
  variableDamping?: boolean;
  /** Width ε of the singular region for variable damping. Default 0.1 × the chain's scale. */
  singularRegion?: number;
  /** Stop when ‖G − E‖ < tolerance. Default 1e-7 × min(1, the chain’s scale). */
  tolerance?: number;
  /** And, with an orientation goal, when the rotation error (rad) < this. Default 1e-8. */
  orientationTolerance?: number;
  /** Default 100. */
  maxIterations?: number;
  /** Largest ‖dX‖ per iteration (task units): the lecture's smaller steps along G − E. Default 1 × the chain's scale. Infinity: no clamp. */
  maxStep?: number;
  /**
   * Safeguard: the largest ‖dΘ‖ per iteration (a trust region in joint space), default 1 (rad).
   * DLS meets it by raising λ just enough (so the step bends toward the well-conditioned
   * directions); the other methods scale dΘ down as a whole. Infinity: no limit, as in the
   * lecture, so that the pseudoinverse's blow-up near a singularity shows.
   */
  maxJointStep?: number;
  /**
   * Safeguard, DLS only, default true: accept a step only if it lowers the error; otherwise
   * shrink the trust region by 4 and solve again with the same J (a Levenberg–Marquardt
   * safeguard), at most 8 times, then stay.
   */
  monotone?: boolean;
  /**
   * Safeguard, DLS only, default true: scale λ² by min(1, ‖dX‖/maxStep), so that the damping
   * fades as the goal is approached (Fan & Yuan 2005: Levenberg–Marquardt with μ ∝ ‖e‖ keeps
   * fast convergence even at goals on the singular boundary of the workspace).
   */
  errorScaledDamping?: boolean;
  /**
   * Safeguard, default 8: when the iteration stalls short of a goal that is not provably out of
   * reach, start again from a pseudo-random pose within the limits, up to this many times per
   * goal; the best attempt is kept. Deterministic: the poses come from a fixed seed.
   */
  restarts?: number;
  /** Keep a copy of every IterationRecord in solve()'s result. */
  trace?: boolean;
  /** Pseudoinverse cut-off, relative: σ_i ≤ rcond·σ_max counts as 0. Default 1e-10. */
  rcond?: number;
  /** Flag an iteration as near-singular when κ exceeds this. Default 1e3. */
  nearSingularKappa?: number;
  /**
   * A secondary task for a redundant chain, in the null space of J (Liégeois 1977; Siciliano):
   *     dΘ = dΘ_primary + (I − J⁺J) z,   I − J⁺J = I − Σ_{σ_i > rcond·σ_max} v_i v_iᵀ,
   * added for every method before the trust region (maxJointStep) and the joint-limit clamping
   * act, so that they hold for the sum. J is the (weighted, see orientationWeight) task J of
   * the iteration, from its own SVD.
   *   'off' (default)  z = 0: the lecture's iteration;
   *   'home'           z = k (θ_home − θ), θ_home = nullSpaceTarget: the posture drifts toward home;
   *   'limits'         z = −k ρ ∇H, H(θ) = ½ Σ_j ((θ_j − mid_j)/(max_j − min_j))² over the joints
   *                    with both limits finite: away from the limits. ρ = min_j (max_j − min_j)²,
   *                    1/(H's largest curvature), so that k is the same step for both objectives
   *                    (nullSpace.ts jointLimitStepScale; ρ = 17.5 rad² for arm7).
   *   'manipulability' z = k ∇ ln w, w = Π_{i<r} σ_i (Yoshikawa's √det(J Jᵀ) at full row rank):
   *                    toward poses where J is better conditioned, away from the singularities
   *                    (the gradient exact, from J's derivatives: nullSpace.ts jacobianDerivative).
   *                    The hand settles only once w is largest along the self-motion (until then
   *                    the posture moves, and the hand drifts with it to second order): arm7 from
   *                    home to 40 random goals took 1173 iterations at k = 1 against 240 without,
   *                    and k = 0.25 left 4 of them at maxIterations (tests/solver/manipulability).
   * With a trust region (maxJointStep), the primary step keeps its priority: the null-space term
   * is scaled down, alone, to the room ‖dΘ‖ ≤ maxJointStep leaves; without one it is added whole.
   * A chain without redundancy at the pose (rank J = n) has no null space, and nothing changes.
   * The iteration still stops once the goal is reached, so the secondary task acts only on the
   * way there: a converged arm keeps its pose.
   */
  nullSpace?: NullSpaceObjective;
  /**
   * The gain k ≥ 0 of the null-space objective, per iteration (dimensionless: the fraction of the
   * way to θ_home, or to mid-range for the narrowest joint, that one step asks for). Default 0.5
   * (DEFAULT_NULL_SPACE_GAIN); above 1 the posture overshoots, and 2 or more diverges (linearly).
   */
  nullSpaceGain?: number;
  /** θ_home of nullSpace 'home', length n (finite). Default all zeros. */
  nullSpaceTarget?: ArrayLike<number>;
  /**
   * The weight w > 0 of the angular task rows (length per radian), with an orientation goal:
   * the solve uses W J dΘ = W dX with W = diag(1, 1, 1, w, w, w) (planar: diag(1, 1, w)), the
   * rows ω of J and the rotation part of dX multiplied by w. Default 1: unweighted. w changes the
   * minimum-norm step and κ: the σ_i, U, V, κ, manipulability, filter factors, J, dX and tracking
   * error of an IterationRecord (and the σ_min of variable damping, the maxStep clamp on ‖dX‖ and
   * error-scaled damping) are those of the weighted task W J, W dX that the step used. The
   * stopping tests stay unweighted: ‖G − E‖ < tolerance and the angle < orientationTolerance.
   */
  orientationWeight?: number;
  /**
   * solve()'s budget: the iterations of every attempt together, restarts included (default:
   * several goals MULTI_SOLVE_BUDGET; one goal (restarts + 1) · maxIterations, the bound its
   * attempts already keep). When it runs out, the solve ends with the best attempt so far, status
   * 'max-iterations': a caller can rely on it to bound the time of a solve.
   */
  maxTotalIterations?: number;
  /**
   * No progress: for stallWindow iterations the total error has fallen neither by a factor
   * (1 − stallRelative) nor by STALL_STEP_FRACTION · maxStep (solver.ts). Defaults: one goal
   * (setGoal) STALL_WINDOW, STALL_RELATIVE; several (setGoals) MULTI_STALL_WINDOW, MULTI_STALL_RELATIVE.
   */
  stallWindow?: number;
  stallRelative?: number;
  /**
   * With priorities (setGoals, goals at more than one level) only: the largest
   * ‖dΘ_l − dΘ_{l−1}‖ of each level below the first, rad (default MULTI_PRIORITY_MAX_JOINT_STEP).
   * A lower level's step is a null-space motion of the higher levels to first order only; a long
   * one moves their effectors at second order (a pinned foot slid 0.96 m in the first step of a
   * hand reaching 3 m with the step unheld). The part is scaled, keeping its direction; the first
   * level's step is not held, so it corrects that drift.
   */
  priorityJointStep?: number;
  /**
   * DLS by the damped normal equations, dΘ = Jᵀ(J Jᵀ + λ²I)⁻¹ dX, solved by Cholesky over the
   * stacked J's block structure, inside solve() when nothing needs the SVD (one priority level,
   * no null-space task, no variable damping, no step rejection, and the step within the trust
   * region); else the SVD. The record's σ, U, V and κ are then those of the last SVD taken
   * (evaluate() gives the pose's). Default: true with setGoals, false with setGoal (the lessons
   * read every step's SVD).
   */
  normalEquations?: boolean;
}

export type ResolvedIKOptions = Required<Omit<IKOptions, 'trace' | 'nullSpaceTarget'>> & {
  trace: boolean;
  /** A copy, length n (zeros unless given). */
  nullSpaceTarget: Float64Array;
};

/** κ above which an iteration counts as near-singular (and a stall as caused by a singularity). */
export const DEFAULT_NEAR_SINGULAR_KAPPA = 1e3;
/**
 * κ from which J counts as ill-conditioned (the panels' amber band, below the near-singular
 * red one): a relative error in dX may grow 100-fold in dΘ.
 */
export const ILL_CONDITIONED_KAPPA = 1e2;
/** The restarts the restart safeguard allows per goal. */
export const DEFAULT_RESTARTS = 8;
/** The trust region of the trust-region safeguard, ‖dΘ‖ ≤ this (rad). */
export const DEFAULT_MAX_JOINT_STEP = 1;

/** One goal (setGoal): iterations without progress after which a solve is 'stalled'. */
export const STALL_WINDOW = 25;
/** One goal: progress is a fall of the error by this fraction (or by STALL_STEP_FRACTION · maxStep). */
export const STALL_RELATIVE = 1e-4;
/**
 * Several goals (setGoals): the stall window. 60, not fewer: with 20 the humanoid's position
 * goals converged 2 % less often (slow progress along a joint limit was called a stall); more
 * changed nothing measured on the presets.
 */
export const MULTI_STALL_WINDOW = 60;
/** Several goals: progress is a fall of the total error by this fraction. */
export const MULTI_STALL_RELATIVE = 1e-3;
/** Several goals: the default iteration cap of an attempt. */
export const MULTI_DEFAULT_MAX_ITERATIONS = 500;
/**
 * Several goals: the restarts when the options do not say. 24, three times DEFAULT_RESTARTS: a
 * tree with more goal rows than joints (3 goals on 8 joints) has many local minima of
 * Σ‖G − E‖², and on random trees 8 restarts converged in 92 % of reachable goal sets, 24 in 99 %
 * (200 sets on 20 trees). Restarts cost time only when an attempt falls short.
 */
export const MULTI_DEFAULT_RESTARTS = 24;
/**
 * The default of options.maxTotalIterations. Measured on 200 FK-made goal sets per tree (the
 * tree bench's, mulberry32(777)) with the default restarts and no budget: the solves that
 * converged used at most 237 (humanoid, position goals on hands and feet), 1 732 (humanoid, pose
 * goals), 1 480 and 1 741 (double Y), 1 045 and 1 987 (Y tree) iterations in all. 2 500 keeps every
 * one of them, and bounds far pose goals at two priorities on the humanoid (about 1.2 ms an
 * iteration) to about 3 s, where 25 attempts of up to 500 iterations took 4.7 s here (the issue
 * measured 21 s). One goal's default attempts (9 × 100) stay within it.
 */
export const MULTI_SOLVE_BUDGET = 2500;
/** The default of options.priorityJointStep, rad: the task-priority solve's lower levels are held to it. */
export const MULTI_PRIORITY_MAX_JOINT_STEP = 0.1;

/**
 * Which form set the goal: one goal (setGoal, the lecture's iteration with the library's
 * safeguards) or several (setGoals: a tree's effectors, the character page). They share every
 * rule; the defaults differ where measured (see MULTI_*): several goals stall later, restart more,
 * and solve DLS by the normal equations, without variable damping, step rejection or a trust
 * region (a step within the per-goal maxStep clamp needs none, measured on the tree bench).
 */
export type GoalForm = 'one' | 'several';

/** The safeguards beyond the lecture's iteration, by name. */
export const SAFEGUARDS = [
  'trust-region',
  'step-rejection',
  'restarts',
  'variable-damping',
  'error-scaled-damping',
] as const;
export type Safeguard = (typeof SAFEGUARDS)[number];

export interface SafeguardInfo {
  /** A short name for a toggle. */
  readonly label: string;
  /** What it does, in one sentence, with its numbers. */
  readonly doc: string;
  /** The methods it acts on. */
  readonly methods: readonly IKMethod[];
  /** The options it sets when on, and when off. */
  readonly on: IKOptions;
  readonly off: IKOptions;
}

export const SAFEGUARD_INFO: Readonly<Record<Safeguard, SafeguardInfo>> = Object.freeze({
  'trust-region': {
    label: 'joint-step limit',
    doc: `no iteration moves the joints by more than ‖dΘ‖ = ${DEFAULT_MAX_JOINT_STEP} rad (DLS raises λ to meet it; the other methods shorten dΘ)`,
    methods: IK_METHODS,
    on: { maxJointStep: DEFAULT_MAX_JOINT_STEP },
    off: { maxJointStep: Infinity },
  },
  'step-rejection': {
    label: 'step rejection',
    doc: 'a DLS step that would raise the error is refused and solved again with a 4× smaller joint-step limit, at most 8 times',
    methods: ['dls'],
    on: { monotone: true },
    off: { monotone: false },
  },
  restarts: {
    label: 'restarts',
    doc: `after a stall short of a goal that is not provably out of reach, start again from a pseudo-random pose, up to ${DEFAULT_RESTARTS} times, and keep the best`,
    methods: IK_METHODS,
    on: { restarts: DEFAULT_RESTARTS },
    off: { restarts: 0 },
  },
  'variable-damping': {
    label: 'variable damping',
    doc: 'λ² = (1 − (σmin/σ₀)²)·λmax² inside the singular region σmin < σ₀, and 0 outside it (Chiaverini; Maciejewski and Klein)',
    methods: ['dls'],
    on: { variableDamping: true },
    off: { variableDamping: false },
  },
  'error-scaled-damping': {
    label: 'error-scaled damping',
    doc: 'λ² is scaled by min(1, ‖dX‖/maxStep), so that the damping fades as E nears G (Fan and Yuan)',
    methods: ['dls'],
    on: { errorScaledDamping: true },
    off: { errorScaledDamping: false },
  },
});

/** The options of a set of safeguards: the ones named on, every other one off. */
export function safeguardOptions(on: Iterable<Safeguard>): IKOptions {
  const set = new Set(on);
  const out: IKOptions = {};
  for (const s of SAFEGUARDS)
    Object.assign(out, set.has(s) ? SAFEGUARD_INFO[s].on : SAFEGUARD_INFO[s].off);
  return out;
}

/** The lecture's iteration: every safeguard off. */
export const LECTURE_ITERATION: Readonly<IKOptions> = Object.freeze(safeguardOptions([]));

/** The library's robust defaults: every safeguard on. */
export const ROBUST_DEFAULTS: Readonly<IKOptions> = Object.freeze(safeguardOptions(SAFEGUARDS));

/** The safeguards resolved options have on (those that act on their method). */
export function safeguardsOf(o: ResolvedIKOptions): Safeguard[] {
  const on: Safeguard[] = [];
  if (Number.isFinite(o.maxJointStep)) on.push('trust-region');
  if (o.method === 'dls' && o.monotone) on.push('step-rejection');
  if (o.restarts > 0) on.push('restarts');
  if (o.method === 'dls' && o.variableDamping) on.push('variable-damping');
  if (o.method === 'dls' && o.errorScaledDamping) on.push('error-scaled-damping');
  return on;
}

/** Fill in and check the options against the chain's scale. Throws a RangeError naming the option. */
export function resolveOptions(
  chain: Chain,
  o: IKOptions = {},
  form: GoalForm = 'one',
): ResolvedIKOptions {
  const s = chain.scale,
    one = form === 'one';
  const r: ResolvedIKOptions = {
    method: o.method ?? 'dls',
    lambda: o.lambda ?? defaultLambda(chain),
    variableDamping: o.variableDamping ?? one,
    singularRegion: o.singularRegion ?? 0.1 * s,
    tolerance: o.tolerance ?? defaultTolerance(chain),
    orientationTolerance: o.orientationTolerance ?? 1e-8,
    maxIterations: o.maxIterations ?? (one ? 100 : MULTI_DEFAULT_MAX_ITERATIONS),
    maxStep: o.maxStep ?? 1 * s,
    maxJointStep: o.maxJointStep ?? (one ? DEFAULT_MAX_JOINT_STEP : Infinity),
    monotone: o.monotone ?? one,
    restarts: o.restarts ?? (one ? DEFAULT_RESTARTS : MULTI_DEFAULT_RESTARTS),
    errorScaledDamping: o.errorScaledDamping ?? true,
    maxTotalIterations: o.maxTotalIterations ?? MULTI_SOLVE_BUDGET,
    stallWindow: o.stallWindow ?? (one ? STALL_WINDOW : MULTI_STALL_WINDOW),
    stallRelative: o.stallRelative ?? (one ? STALL_RELATIVE : MULTI_STALL_RELATIVE),
    priorityJointStep: o.priorityJointStep ?? MULTI_PRIORITY_MAX_JOINT_STEP,
    normalEquations: o.normalEquations ?? !one,
    trace: o.trace ?? false,
    rcond: o.rcond ?? DEFAULT_RCOND,
    nearSingularKappa: o.nearSingularKappa ?? DEFAULT_NEAR_SINGULAR_KAPPA,
    nullSpace: o.nullSpace ?? 'off',
    nullSpaceGain: o.nullSpaceGain ?? DEFAULT_NULL_SPACE_GAIN,
    nullSpaceTarget: resolveTarget(chain, o.nullSpaceTarget),
    orientationWeight: o.orientationWeight ?? 1,
  };
  if (!IK_METHODS.includes(r.method))
    throw new RangeError(
      `options.method must be one of ${IK_METHODS.join(', ')} (got ${JSON.stringify(r.method)})`,
    );
  nonNegativeOption('lambda', r.lambda);
  positiveOption('singularRegion', r.singularRegion);
  positiveOption('tolerance', r.tolerance);
  positiveOption('orientationTolerance', r.orientationTolerance);
  positiveOption('maxStep', r.maxStep, true);
  positiveOption('maxJointStep', r.maxJointStep, true);
  nonNegativeOption('rcond', r.rcond);
  positiveOption('nearSingularKappa', r.nearSingularKappa, true);
  if (!NULL_SPACE_OBJECTIVES.includes(r.nullSpace)) {
    throw new RangeError(
      `options.nullSpace must be one of ${NULL_SPACE_OBJECTIVES.join(', ')} (got ${JSON.stringify(r.nullSpace)})`,
    );
  }
  if (r.nullSpace === 'manipulability' && chain.coupled)
    throw new RangeError(
      `options.nullSpace 'manipulability' needs a joint per column of J; "${chain.name}" has mimic joints`,
    );
  nonNegativeOption('nullSpaceGain', r.nullSpaceGain);
  positiveOption('orientationWeight', r.orientationWeight);
  wholeOption('restarts', r.restarts, 0, 1000);
  wholeOption('maxIterations', r.maxIterations, 1, 1e7, '10⁷');
  // one goal: every attempt's iterations, the bound the restarts already set
  if (one && o.maxTotalIterations === undefined)
    r.maxTotalIterations = (r.restarts + 1) * r.maxIterations;
  wholeOption('maxTotalIterations', r.maxTotalIterations, 1, 1e12, '10¹²');
  wholeOption('stallWindow', r.stallWindow, 1, 1e7, '10⁷');
  positiveOption('stallRelative', r.stallRelative);
  if (!(r.stallRelative < 1))
    throw new RangeError(`options.stallRelative must be below 1 (got ${r.stallRelative})`);
  positiveOption('priorityJointStep', r.priorityJointStep);
  for (const key of [
    'variableDamping',
    'monotone',
    'errorScaledDamping',
    'normalEquations',
  ] as const)
    booleanOption(key, r[key]);
  return r;
}

/**
 * The option checks of every solver (the serial and the tree solver's options alike): each throws
 * a RangeError naming options.<name>.
 */
export function nonNegativeOption(name: string, v: unknown, allowInf = false): void {
  if (typeof v !== 'number' || Number.isNaN(v) || v < 0 || (!allowInf && !Number.isFinite(v))) {
    throw new RangeError(
      `options.${name} must be a ${allowInf ? '' : 'finite '}number ≥ 0 (got ${String(v)})`,
    );
  }
}

/** options.<name> > 0 (finite unless allowInf). */
export function positiveOption(name: string, v: unknown, allowInf = false): void {
  nonNegativeOption(name, v, allowInf);
  if (v === 0) throw new RangeError(`options.${name} must be > 0 (got 0)`);
}

/** options.<name> a whole number from lo to hi (hiText: how hi is written in the message). */
export function wholeOption(
  name: string,
  v: unknown,
  lo: number,
  hi: number,
  hiText = String(hi),
): void {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi) {
    throw new RangeError(
      `options.${name} must be a whole number from ${lo} to ${hiText} (got ${String(v)})`,
    );
  }
}

/** options.<name> true or false. */
export function booleanOption(name: string, v: unknown): void {
  if (typeof v !== 'boolean') throw new RangeError(`options.${name} must be true or false`);
}

/** options.nullSpaceTarget checked (length n, finite) and copied; zeros when not given. */
function resolveTarget(chain: Chain, t: ArrayLike<number> | undefined): Float64Array {
  const n = chain.n;
  if (t === undefined) return new Float64Array(n);
  if (t === null || typeof t !== 'object' || typeof t.length !== 'number') {
    throw new RangeError(
      `options.nullSpaceTarget must be an array of ${n} joint values (got ${String(t)})`,
    );
  }
  if (t.length !== n)
    throw new RangeError(
      `options.nullSpaceTarget has ${t.length} entries; the chain "${chain.name}" has ${n} joints`,
    );
  const out = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    const v = t[j];
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new RangeError(
        `options.nullSpaceTarget[${j}] is ${String(v)}; it must be a finite number`,
      );
    out[j] = v;
  }
  return out;
}

/** The default λ (or λ_max): 0.05 × the chain's scale. */
export function defaultLambda(chain: Chain): number {
  return 0.05 * chain.scale;
}

/** The default tolerance on ‖G − E‖: 1e-7 × min(1, the chain's scale). */
export function defaultTolerance(chain: Chain): number {
  return 1e-7 * Math.min(1, chain.scale);
}
