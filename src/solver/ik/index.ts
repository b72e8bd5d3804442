/** The IK iteration: its options and safeguards (options.ts) and the stepping solver (solver.ts). */
export {
  IK_METHODS, SAFEGUARDS, SAFEGUARD_INFO, LECTURE_ITERATION, ROBUST_DEFAULTS, DEFAULT_RESTARTS, DEFAULT_MAX_JOINT_STEP,
  DEFAULT_NEAR_SINGULAR_KAPPA,
  safeguardOptions, safeguardsOf, resolveOptions, defaultLambda, defaultTolerance,
  type IKMethod, type IKOptions, type ResolvedIKOptions, type Safeguard, type SafeguardInfo,
} from './options.ts';
export {
  IKSolver, solveIK, cloneRecord, UNREACHABLE_MIN_ITERATIONS, UNREACHABLE_COSINE, STALL_WINDOW, STALL_RELATIVE,
  STALL_STEP_FRACTION, STALL_ROUNDING_ULPS,
  type IKGoal, type IKResult, type IKStatus, type IterationRecord, type StallCause, type StopTest,
} from './solver.ts';
