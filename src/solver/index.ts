/**
 * The solver's public API: pure numerics, no DOM, no three.js. Runs in Node, a page or a worker.
 */
export type { Vec3, Quat, Pose, JointType, JointSpec, ChainSpec, EffectorSpec, RootType } from './types.ts';
export {
  Chain, ChainSpecError, createChain, inPlane, parseChainJSON, normalizeChainSpec, toChainSpec, MAX_JOINTS,
  MIN_SCALE, SUPPORTED_EXTENT, UNIT_SCALE, chainLengths, extentLimit, MAX_EFFECTORS, FLOATING_ROOT, FLOATING_ROOT_DOF,
  type ChainLengths, type NormalizedChainSpec, type NormalizedJoint, type NormalizedEffector, type PlanarInfo, type ChainEffectors,
} from './chain.ts';
export { fromPlanarLengths, fromDH, type DHRow } from './dh.ts';
export {
  presets, PRESET_NAMES, FIXED_PRESETS, PUMA560_DH, SNAKE_MIN_LINKS, SNAKE_MAX_LINKS, SNAKE_DEFAULT_LINKS, PRESET_KEY_HELP,
  parsePresetKey, presetByKey, type Preset, type PresetName, type PresetKey,
} from './presets.ts';
export {
  forwardKinematics, jacobian, computeFrames, jacobianFromFrames,
  type ForwardKinematicsResult, type EffectorPose, type JacobianOptions,
} from './kinematics.ts';
export {
  computeTreeFrames, stackedJacobianFromFrames, effectorIndices, rowsPerEffector, TREE_PRESETS, TREE_PRESET_NAMES,
  type JacobianRows, type TreePresetName,
} from './tree.ts';
export {
  svd, svdInto, SVDWorkspace, MAX_SWEEPS, rotationTolerance, PRECONDITION_RATIO, DEFAULT_RANK_RCOND,
  type SVDOptions, type SVDResult,
} from './svd/index.ts';
export {
  pseudoInverse, dampedLeastSquares, applyGains, pinvGains, dlsGains, transposeGains, sdlsStep,
  variableDamping, conditionNumber, manipulability, DEFAULT_RCOND, SDLS_GAMMA_MAX,
  type DampedSolution, type Factors,
} from './inverse.ts';
export {
  IKSolver, solveIK, resolveOptions, cloneRecord, IK_METHODS, UNREACHABLE_MIN_ITERATIONS, UNREACHABLE_COSINE,
  STALL_WINDOW, STALL_RELATIVE, STALL_STEP_FRACTION, STALL_ROUNDING_ULPS, SAFEGUARDS, SAFEGUARD_INFO, LECTURE_ITERATION,
  ROBUST_DEFAULTS, DEFAULT_RESTARTS,
  DEFAULT_MAX_JOINT_STEP, DEFAULT_NEAR_SINGULAR_KAPPA, safeguardOptions, safeguardsOf, defaultLambda, defaultTolerance,
  NULL_SPACE_OBJECTIVES, DEFAULT_NULL_SPACE_GAIN,
  numericalRank, projectNullSpace, nullSpaceProjector, jointLimitGradient, jointLimitObjective, jointLimitStepScale, selfMotion,
  SELF_MOTION_MAX_SUBSTEP, SELF_MOTION_CORRECTIONS, SELF_MOTION_DRIFT_TOLERANCE, SELF_MOTION_MIN_PROJECTION,
  type IKGoal, type IKMethod, type IKOptions, type IKResult, type IKStatus, type IterationRecord, type ResolvedIKOptions,
  type NullSpaceObjective, type SelfMotionOptions, type SelfMotionResult,
  type Safeguard, type SafeguardInfo, type StallCause, type StopTest,
} from './ik/index.ts';
export {
  MultiIKSolver, solveMultiIK, pinGoal, MULTI_ORIENTATION_TOLERANCE, MULTI_STALL_WINDOW, MULTI_STALL_RELATIVE, MULTI_DEFAULT_MAX_ITERATIONS, MULTI_DEFAULT_RESTARTS,
  MULTI_MAX_PRIORITY, MULTI_PRIORITY_MAX_JOINT_STEP, PRIORITY_NULL_CUTOFF, CHOLESKY_MIN_DAMPING,
  type MultiGoal, type MultiIKOptions, type MultiMethod, type MultiRecord, type MultiResult, type MultiStatus, type GoalStatus, type ResolvedMultiIKOptions,
} from './ik/index.ts';
export {
  taskRows, taskSelection, taskJacobian, taskPoint, reachBounds, outOfReach, distanceFromAnchor,
  MAX_GOAL_COORDINATE, goalLimit, checkGoalPosition,
  type OutOfReach, type ReachBounds,
} from './task.ts';
export { approxEqual, relativeError, EPS, norm2, hypot3 } from './linalg.ts';
export { mulberry32, mulberry32Next, randomPose, randomPoseFromState } from './random.ts';
export { replayGoalPath, replayToCSV, replayToJSON, type ReplayMethod, type ReplayRow } from './replay.ts';
export { twoLinkIK, twoLinkAnnulus, type TwoLinkIKResult, type TwoLinkSolution } from './analytic.ts';
