/** The IK iteration: its options and safeguards (options.ts), the stepping solver (solver.ts), the null space (nullSpace.ts). */
export {
  IK_METHODS, SAFEGUARDS, SAFEGUARD_INFO, LECTURE_ITERATION, ROBUST_DEFAULTS, DEFAULT_RESTARTS, DEFAULT_MAX_JOINT_STEP,
  DEFAULT_NEAR_SINGULAR_KAPPA, NULL_SPACE_OBJECTIVES, DEFAULT_NULL_SPACE_GAIN,
  safeguardOptions, safeguardsOf, resolveOptions, defaultLambda, defaultTolerance,
  type IKMethod, type IKOptions, type NullSpaceObjective, type ResolvedIKOptions, type Safeguard, type SafeguardInfo,
} from './options.ts';
export {
  IKSolver, solveIK, cloneRecord, UNREACHABLE_MIN_ITERATIONS, UNREACHABLE_COSINE, STALL_WINDOW, STALL_RELATIVE,
  STALL_STEP_FRACTION, STALL_ROUNDING_ULPS,
  type IKGoal, type IKResult, type IKStatus, type IterationRecord, type StallCause, type StopTest,
} from './solver.ts';
export {
  numericalRank, projectNullSpace, nullSpaceProjector, jointLimitGradient, jointLimitObjective, jointLimitStepScale, selfMotion,
  SELF_MOTION_MAX_SUBSTEP, SELF_MOTION_CORRECTIONS, SELF_MOTION_DRIFT_TOLERANCE, SELF_MOTION_MIN_PROJECTION,
  type SelfMotionOptions, type SelfMotionResult,
} from './nullSpace.ts';
export {
  MultiIKSolver, solveMultiIK, pinGoal, MULTI_ORIENTATION_TOLERANCE, MULTI_STALL_WINDOW, MULTI_STALL_RELATIVE, MULTI_DEFAULT_MAX_ITERATIONS, MULTI_DEFAULT_RESTARTS,
  MULTI_MAX_PRIORITY, MULTI_PRIORITY_MAX_JOINT_STEP, PRIORITY_NULL_CUTOFF, CHOLESKY_MIN_DAMPING,
  type MultiGoal, type MultiIKOptions, type MultiMethod, type MultiRecord, type MultiResult, type MultiStatus, type GoalStatus, type ResolvedMultiIKOptions,
} from './multi.ts';
