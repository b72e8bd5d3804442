/**
 * Benchmark adapter for the `closed-chain-ik` package (v0.0.3, damped-least-squares IK with a
 * finite-difference Jacobian).
 *
 * Only the framework-free core is imported (`closed-chain-ik/src/core/index.js`); the package's
 * three.js helpers rely on classes that current three.js no longer has.
 *
 * Mapping of a ChainSpec onto closed-chain-ik frames:
 *   Link(base) → Joint_1 → Link_1 → Joint_2 → … → Joint_n → Link_tip  ⟵closure⟵  Goal
 * A closed-chain-ik Joint applies its fixed frame (position + quaternion) and then its DoF
 * motion (a rotation EX/EY/EZ about a local coordinate axis, or a translation X/Y/Z).
 *   - A spec axis equal to ±x/±y/±z uses that DoF directly; a negative axis is handled by
 *     storing −θ in the DoF (and mirroring the limits), so no extra rotation enters the chain.
 *   - Any other axis a uses DoF EZ inside a frame rotated by A (A·ẑ = a); A⁻¹ is undone in the
 *     next joint's (or the tip link's) fixed frame.
 *   - Joint_j fixed frame = A_{j-1}⁻¹ · Trans(xyz_j) · RPY(rpy_j) · A_j, tip = A_n⁻¹ · tool.
 * The Goal constrains only X, Y, Z (position-only goal).
 *
 * Driving the solver: one `Solver.solve()` call runs at most `maxIterations` DLS steps and
 * stops on CONVERGED / STALLED / DIVERGED / TIMEOUT; joints that hit a limit stay locked until
 * the call ends. Like an application calling it once per frame (or the package's WorkerSolver,
 * which loops while TIMEOUT), the adapter calls it again until CONVERGED, up to `maxSolveCalls`
 * calls, and stops early when a call leaves the joints unchanged. The whole loop is timed.
 *
 * Precision note: closed-chain-ik stores positions, quaternions, matrices and DoF values in
 * Float32Array, so its internal model of the chain is only float32-accurate (≈1e-7 m for a 1 m
 * arm). The reported error is always recomputed in double precision with forwardPositionThree.
 */
import * as closedChainCore from 'closed-chain-ik/src/core/index.js';
import { Quaternion, Vector3 } from 'three';
import type { ChainSpec } from '../../src/solver/types.js';
import { distance3, forwardPositionThree } from './fkThree.js';
import {
  asSignedAxis,
  checkTheta,
  jointKind,
  posePosition,
  poseQuaternion,
  unitAxis,
} from './specMath.js';
import type { PeerResult } from './types.js';

// ---------------------------------------------------------------------------------------------
// Local typing of the parts of the closed-chain-ik core used here. The package's own .d.ts files
// have typos (e.g. `dofValue`), boxed `Number` types, ambient const enums and extension-less
// relative imports, so the module is viewed through this interface instead.

type FloatArray = Float32Array | Float64Array;

interface CCFrame {
  name: string;
  position: FloatArray;
  quaternion: FloatArray;
  matrixWorld: FloatArray;
  setMatrixNeedsUpdate(): void;
  updateMatrixWorld(updateChildren?: boolean): void;
  getWorldPosition(out: FloatArray | number[]): void;
}

interface CCLink extends CCFrame {
  isLink: boolean;
  addChild(child: CCJoint): void;
}

interface CCJoint extends CCFrame {
  isJoint: boolean;
  dof: number[];
  dofValues: Float32Array;
  minDoFLimit: Float32Array;
  maxDoFLimit: Float32Array;
  setDoF(...dof: number[]): void;
  setDoFValues(...values: number[]): void;
  getDoFValue(dof: number): number;
  setMinLimits(...values: number[]): void;
  setMaxLimits(...values: number[]): void;
  addChild(child: CCLink): void;
  makeClosure(child: CCLink): void;
}

interface CCGoal extends CCJoint {
  isGoal: boolean;
  setGoalDoF(...dof: number[]): void;
}

interface CCSolver {
  useSVD: boolean;
  maxIterations: number;
  stallThreshold: number;
  dampingFactor: number;
  divergeThreshold: number;
  restPoseFactor: number;
  translationConvergeThreshold: number;
  rotationConvergeThreshold: number;
  translationFactor: number;
  rotationFactor: number;
  translationStep: number;
  rotationStep: number;
  translationErrorClamp: number;
  rotationErrorClamp: number;
  updateStructure(): void;
  solve(): number[];
}

interface CCCore {
  Link: new () => CCLink;
  Joint: new () => CCJoint;
  Goal: new () => CCGoal;
  Solver: new (roots: CCFrame | CCFrame[]) => CCSolver;
  DOF: { X: number; Y: number; Z: number; EX: number; EY: number; EZ: number };
  SOLVE_STATUS: { CONVERGED: number; STALLED: number; DIVERGED: number; TIMEOUT: number };
  SOLVE_STATUS_NAMES: string[];
}

const cc = closedChainCore as unknown as CCCore;

// ---------------------------------------------------------------------------------------------

/** Solver settings (names match closed-chain-ik's Solver fields) plus adapter settings. */
export interface ClosedChainIKOptions {
  maxIterations: number;
  stallThreshold: number;
  divergeThreshold: number;
  dampingFactor: number;
  restPoseFactor: number;
  translationConvergeThreshold: number;
  rotationConvergeThreshold: number;
  translationStep: number;
  rotationStep: number;
  translationErrorClamp: number;
  rotationErrorClamp: number;
  useSVD: boolean;
  /**
   * Maximum number of `solver.solve()` calls per goal. closed-chain-ik is meant to be called
   * repeatedly (once per frame, or in a loop as its WorkerSolver does); each call ends on
   * CONVERGED / STALLED / DIVERGED / TIMEOUT and releases the joints it locked at their limits.
   * The adapter calls it again until CONVERGED or this many calls have run.
   */
  maxSolveCalls: number;
  /** Number of leading goals solved once, untimed, before the timed pass. */
  warmupGoals: number;
}

/**
 * Defaults tuned for accuracy and robustness on 6–7 DoF arms (library defaults in parentheses):
 *  - translationConvergeThreshold 3e-7 m (1e-3): the internal float32 model has ≈1e-7 m of
 *    noise, so thresholds much below this stop converging; 3e-7 keeps the double-precision error
 *    below 1e-6.
 *  - dampingFactor 0.01 (0.001) and translationErrorClamp 0.05 m (0.1): fewer divergent steps.
 *  - divergeThreshold 0.1 m (0.01), maxIterations 20 per call (5), up to 20 calls per goal.
 *  - stallThreshold 1e-9 (1e-4): stop only when steps are below float32 resolution.
 *  - restPoseFactor 0 (0.01): no rest poses are set, so the null-space term is inert; 0 skips it.
 */
export const CLOSED_CHAIN_IK_DEFAULTS: Readonly<ClosedChainIKOptions> = Object.freeze({
  maxIterations: 20,
  stallThreshold: 1e-9,
  divergeThreshold: 0.1,
  dampingFactor: 0.01,
  restPoseFactor: 0,
  translationConvergeThreshold: 3e-7,
  rotationConvergeThreshold: 1e-5,
  translationStep: 1e-3,
  rotationStep: 1e-3,
  translationErrorClamp: 0.05,
  rotationErrorClamp: 0.1,
  useSVD: false,
  maxSolveCalls: 20,
  warmupGoals: 20,
});

/** Status code used by the adapter when `solve()` threw. */
const SOLVE_ERROR = -1;

/** Per spec joint: the closed-chain-ik joint, its DoF, and the sign (dof value = sign·θ). */
interface JointBinding {
  joint: CCJoint;
  dof: number;
  sign: 1 | -1;
}

/** One fixed frame of the mirror, in double precision (before float32 storage). */
export interface PlannedFrame {
  kind: 'link' | 'joint';
  position: Vector3;
  quaternion: Quaternion;
  /** For joints: DoF index (0..5) and sign. */
  dof?: number;
  sign?: 1 | -1;
}

export interface ClosedChainIKModel {
  spec: ChainSpec;
  root: CCLink;
  tip: CCLink;
  goal: CCGoal;
  solver: CCSolver;
  bindings: JointBinding[];
  /** The double-precision description that was written into the float32 frames. */
  plan: PlannedFrame[];
  /** Set the joint values (spec convention) and refresh the world matrices. */
  setTheta(theta: ArrayLike<number>): void;
  /** Read the joint values back (spec convention). */
  getTheta(out?: Float64Array): Float64Array;
  /** Set the goal position (world frame). */
  setGoal(p: ArrayLike<number>): void;
  /** Effector position as closed-chain-ik computes it (float32 internals). */
  effectorPosition(): [number, number, number];
}

/** Float32 value nearest to x that does not lie outside [x, +∞) (dir=+1) or (−∞, x] (dir=−1). */
function fround32Inward(x: number, dir: 1 | -1): number {
  if (!Number.isFinite(x)) return x;
  const f = Math.fround(x);
  if (dir > 0 ? f >= x : f <= x) return f;
  // step one float32 ulp in the required direction
  const buf = new Float32Array([f]);
  const bits = new Int32Array(buf.buffer);
  if (f === 0) {
    buf[0] = dir > 0 ? 1.401298464324817e-45 : -1.401298464324817e-45;
  } else {
    bits[0] += f > 0 === dir > 0 ? 1 : -1;
  }
  return buf[0];
}

function writeFrame(frame: CCFrame, p: Vector3, q: Quaternion): void {
  // Written directly: Frame.setPosition/setQuaternion silently ignore changes below 1e-5.
  frame.position[0] = p.x;
  frame.position[1] = p.y;
  frame.position[2] = p.z;
  frame.quaternion[0] = q.x;
  frame.quaternion[1] = q.y;
  frame.quaternion[2] = q.z;
  frame.quaternion[3] = q.w;
  frame.setMatrixNeedsUpdate();
}

function applyOptions(solver: CCSolver, o: ClosedChainIKOptions): void {
  solver.useSVD = o.useSVD;
  solver.maxIterations = o.maxIterations;
  solver.stallThreshold = o.stallThreshold;
  solver.dampingFactor = o.dampingFactor;
  solver.divergeThreshold = o.divergeThreshold;
  solver.restPoseFactor = o.restPoseFactor;
  solver.translationConvergeThreshold = o.translationConvergeThreshold;
  solver.rotationConvergeThreshold = o.rotationConvergeThreshold;
  solver.translationFactor = 1;
  solver.rotationFactor = 1;
  solver.translationStep = o.translationStep;
  solver.rotationStep = o.rotationStep;
  solver.translationErrorClamp = o.translationErrorClamp;
  solver.rotationErrorClamp = o.rotationErrorClamp;
}

/** Builds the closed-chain-ik mirror of `spec` (joint values all zero, goal at the origin). */
export function buildClosedChainIK(
  spec: ChainSpec,
  options: Partial<ClosedChainIKOptions> = {},
): ClosedChainIKModel {
  const opts: ClosedChainIKOptions = { ...CLOSED_CHAIN_IK_DEFAULTS, ...options };
  if (spec.joints.length === 0) throw new Error('closed-chain-ik adapter: spec has no joints');
  const { DOF } = cc;
  const plan: PlannedFrame[] = [];
  const bindings: JointBinding[] = [];
  const zHat = new Vector3(0, 0, 1);

  const root = new cc.Link();
  root.name = 'base';
  {
    const p = posePosition(spec.base);
    const q = poseQuaternion(spec.base);
    writeFrame(root, p, q);
    plan.push({ kind: 'link', position: p, quaternion: q });
  }

  let parent: CCLink = root;
  let prevAlignInv = new Quaternion(); // A_{j-1}⁻¹
  spec.joints.forEach((js, j) => {
    const kind = jointKind(js);
    const axis = unitAxis(js);
    const signed = asSignedAxis(axis);
    const rotOffset = kind === 'revolute' ? 3 : 0;
    let dof: number;
    let sign: 1 | -1 = 1;
    const align = new Quaternion();
    if (signed) {
      dof = rotOffset + signed.index;
      sign = signed.sign;
    } else {
      dof = kind === 'revolute' ? DOF.EZ : DOF.Z;
      align.setFromUnitVectors(zHat, axis);
    }

    const joint = new cc.Joint();
    joint.name = js.name ?? `joint${j + 1}`;
    const p = posePosition(js.origin).applyQuaternion(prevAlignInv);
    const q = prevAlignInv.clone().multiply(poseQuaternion(js.origin)).multiply(align);
    writeFrame(joint, p, q);
    joint.setDoF(dof);
    if (js.limits) {
      const a = sign * js.limits[0];
      const b = sign * js.limits[1];
      const lo = Math.min(a, b);
      const hi = Math.max(a, b);
      joint.setMinLimits(fround32Inward(lo, 1));
      joint.setMaxLimits(fround32Inward(hi, -1));
    }
    parent.addChild(joint);
    plan.push({ kind: 'joint', position: p, quaternion: q, dof, sign });

    const link = new cc.Link();
    link.name = `${joint.name}_link`;
    joint.addChild(link);
    bindings.push({ joint, dof, sign });
    parent = link;
    prevAlignInv = align.clone().invert();
    if (j < spec.joints.length - 1) {
      plan.push({ kind: 'link', position: new Vector3(), quaternion: new Quaternion() });
    }
  });

  // The last link carries A_n⁻¹ · tool.
  const tip = parent;
  {
    const p = posePosition(spec.tool).applyQuaternion(prevAlignInv);
    const q = prevAlignInv.clone().multiply(poseQuaternion(spec.tool));
    writeFrame(tip, p, q);
    plan.push({ kind: 'link', position: p, quaternion: q });
  }
  tip.name = 'tool';

  const goal = new cc.Goal();
  goal.name = 'goal';
  goal.setGoalDoF(DOF.X, DOF.Y, DOF.Z);
  goal.makeClosure(tip);

  const solver = new cc.Solver(root);
  applyOptions(solver, opts);

  const setTheta = (theta: ArrayLike<number>): void => {
    checkTheta(spec, theta);
    for (let i = 0; i < bindings.length; i++) {
      const b = bindings[i];
      b.joint.setDoFValues(b.sign * theta[i]);
    }
    root.updateMatrixWorld(true);
  };
  const getTheta = (out = new Float64Array(bindings.length)): Float64Array => {
    for (let i = 0; i < bindings.length; i++) {
      const b = bindings[i];
      out[i] = b.sign * b.joint.dofValues[b.dof];
    }
    return out;
  };
  const setGoal = (g: ArrayLike<number>): void => {
    goal.position[0] = g[0];
    goal.position[1] = g[1];
    goal.position[2] = g[2];
    goal.setMatrixNeedsUpdate();
    goal.updateMatrixWorld();
  };
  const scratch = new Float64Array(3);
  const effectorPosition = (): [number, number, number] => {
    tip.getWorldPosition(scratch);
    return [scratch[0], scratch[1], scratch[2]];
  };

  return {
    spec,
    root,
    tip,
    goal,
    solver,
    bindings,
    plan,
    setTheta,
    getTheta,
    setGoal,
    effectorPosition,
  };
}

/**
 * Effector position obtained by composing the double-precision plan with three.js math
 * (what the float32 frames approximate). Used to check the mirror construction itself.
 */
export function closedChainPlanPosition(
  model: ClosedChainIKModel,
  theta: ArrayLike<number>,
): [number, number, number] {
  checkTheta(model.spec, theta);
  const pos = new Vector3();
  const rot = new Quaternion();
  const motionQ = new Quaternion();
  const tmp = new Vector3();
  let j = 0;
  for (const f of model.plan) {
    // world = world · (Trans(f.position) · Rot(f.quaternion)) [· motion]
    pos.add(tmp.copy(f.position).applyQuaternion(rot));
    rot.multiply(f.quaternion);
    if (f.kind === 'joint') {
      const dof = f.dof ?? 5;
      const v = (f.sign ?? 1) * theta[j++];
      const axis = new Vector3().setComponent(dof % 3, 1);
      if (dof >= 3) {
        rot.multiply(motionQ.setFromAxisAngle(axis, v));
      } else {
        pos.add(axis.multiplyScalar(v).applyQuaternion(rot));
      }
    }
  }
  return [pos.x, pos.y, pos.z];
}

/**
 * Solves every goal with closed-chain-ik, each from `start`.
 * Timing covers only `solver.solve()`; resetting the joints/goal and reading back are excluded.
 * The first `warmupGoals` goals are solved once untimed beforehand to warm up the JIT.
 */
export function solveWithClosedChainIK(
  spec: ChainSpec,
  start: ArrayLike<number>,
  goals: ReadonlyArray<[number, number, number]>,
  options: Partial<ClosedChainIKOptions> = {},
): PeerResult {
  const opts: ClosedChainIKOptions = { ...CLOSED_CHAIN_IK_DEFAULTS, ...options };
  checkTheta(spec, start, 'start');
  const model = buildClosedChainIK(spec, opts);

  // Mirror self-check at the start pose (untimed): the double-precision plan must match
  // forwardPositionThree exactly; the library's float32 frames only to float32 accuracy.
  const fk0 = forwardPositionThree(spec, start);
  const planErr = distance3(closedChainPlanPosition(model, start), fk0);
  model.setTheta(start);
  const libErr = distance3(model.effectorPosition(), fk0);
  const scale = 1 + Math.hypot(fk0[0], fk0[1], fk0[2]);
  if (!(planErr <= 1e-12 * scale) || !(libErr <= 1e-5 * scale)) {
    throw new Error(
      `closed-chain-ik adapter: mirror mismatch at start (plan ${planErr}, library ${libErr})`,
    );
  }

  const names = cc.SOLVE_STATUS_NAMES;
  const converged = cc.SOLVE_STATUS.CONVERGED;
  const maxCalls = Math.max(1, Math.floor(opts.maxSolveCalls));

  const before = new Float64Array(spec.joints.length);
  const after = new Float64Array(spec.joints.length);
  const sameAs = (a: Float64Array, b: Float64Array): boolean => a.every((v, i) => v === b[i]);

  const runOne = (g: readonly [number, number, number]): { us: number; status: string } => {
    model.setTheta(start);
    model.setGoal(g);
    const solver = model.solver;
    let st: number[];
    let calls = 0;
    const t0 = performance.now();
    for (;;) {
      if (calls > 0) model.getTheta(before);
      try {
        st = solver.solve();
      } catch {
        // closed-chain-ik 0.0.3 throws (empty Jacobian) when every joint got locked at a limit
        // during a call; the next call releases the locks, so treat it as an unfinished call.
        st = [SOLVE_ERROR];
      }
      calls++;
      if (calls >= maxCalls || st.every((s) => s === converged)) break;
      // a call that changed nothing (e.g. DIVERGED straight away) would repeat itself exactly
      if (calls > 1 && sameAs(model.getTheta(after), before)) break;
    }
    const t1 = performance.now();
    const label = st.map((s) => (s === SOLVE_ERROR ? 'ERROR' : (names[s] ?? String(s)))).join('+');
    return { us: (t1 - t0) * 1000, status: calls > 1 ? `${label}@${calls}` : label };
  };

  const warm = Math.min(opts.warmupGoals, goals.length);
  for (let i = 0; i < warm; i++) runOne(goals[i]);

  const n = goals.length;
  const positionError = new Float64Array(n);
  const micros = new Float64Array(n);
  const theta: Float64Array[] = [];
  const status: string[] = [];
  for (let i = 0; i < n; i++) {
    const r = runOne(goals[i]);
    micros[i] = r.us;
    status.push(r.status);
    const th = model.getTheta();
    theta.push(th);
    positionError[i] = distance3(forwardPositionThree(spec, th), goals[i]);
  }

  return {
    name: `closed-chain-ik 0.0.3 (DLS, ≤${maxCalls}×${opts.maxIterations} it, tol ${opts.translationConvergeThreshold} m)`,
    positionError,
    micros,
    theta,
    status,
  };
}
