/**
 * The IK iteration: its options and safeguards (options.ts), the stepping solver (solver.ts), the
 * null space (nullSpace.ts), the goal set of several goals (goals.ts) and cyclic coordinate descent
 * (ccd.ts).
 */
export {
  IK_METHODS,
  SAFEGUARDS,
  SAFEGUARD_INFO,
  LECTURE_ITERATION,
  ROBUST_DEFAULTS,
  DEFAULT_RESTARTS,
  DEFAULT_MAX_JOINT_STEP,
  DEFAULT_NEAR_SINGULAR_KAPPA,
  ILL_CONDITIONED_KAPPA,
  NULL_SPACE_OBJECTIVES,
  DEFAULT_NULL_SPACE_GAIN,
  safeguardOptions,
  safeguardsOf,
  resolveOptions,
  defaultLambda,
  defaultTolerance,
  type IKMethod,
  type IKOptions,
  type NullSpaceObjective,
  type ResolvedIKOptions,
  type Safeguard,
  type SafeguardInfo,
} from './options.ts';
export {
  IKSolver,
  solveIK,
  cloneRecord,
  UNREACHABLE_MIN_ITERATIONS,
  UNREACHABLE_COSINE,
  STALL_WINDOW,
  STALL_RELATIVE,
  STALL_STEP_FRACTION,
  STALL_ROUNDING_ULPS,
  type IKGoal,
  type IKResult,
  type IKStatus,
  type IterationRecord,
  type StallCause,
  type StopTest,
} from './solver.ts';
export {
  numericalRank,
  projectNullSpace,
  nullSpaceProjector,
  jacobianDerivative,
  jointAncestry,
  jointLimitGradient,
  jointLimitObjective,
  jointLimitStepScale,
  selfMotion,
  SELF_MOTION_MAX_SUBSTEP,
  SELF_MOTION_CORRECTIONS,
  SELF_MOTION_DRIFT_TOLERANCE,
  SELF_MOTION_MIN_PROJECTION,
  type SelfMotionOptions,
  type SelfMotionResult,
} from './nullSpace.ts';
export {
  solveMultiIK,
  MULTI_ORIENTATION_TOLERANCE,
  PRIORITY_NULL_CUTOFF,
  CHOLESKY_MIN_DAMPING,
  type MultiRecord,
  type MultiResult,
  type MultiStatus,
  type GoalStatus,
} from './solver.ts';
export {
  MULTI_STALL_WINDOW,
  MULTI_STALL_RELATIVE,
  MULTI_DEFAULT_MAX_ITERATIONS,
  MULTI_DEFAULT_RESTARTS,
  MULTI_SOLVE_BUDGET,
  MULTI_PRIORITY_MAX_JOINT_STEP,
  type GoalForm,
} from './options.ts';
export {
  pinGoal,
  goalReachBounds,
  treeReach,
  MULTI_MAX_PRIORITY,
  type MultiGoal,
} from './goals.ts';
export { ccdSolve } from './ccd.ts';
export { LIMIT_PASSES } from './limits.ts';
