/**
 * Benchmark adapter for `closed-chain-ik` (v0.0.3) on trees: several goals at once, one per
 * effector, as the character page solves them (closedChainIK.ts is the serial one; its notes on
 * the package, its float32 internals and its defaults hold here too).
 *
 * Mapping of a validated chain (chain.spec, the floating root's six joints expanded) onto
 * closed-chain-ik frames:
 *   Link_parent → Joint_j → Link_j        (Joint_j's fixed frame A_parent⁻¹ · origin_j · A_j)
 *   Link_parent(e) → fixed Joint_e → Link_e  ⟵closure⟵  Goal_e   for each goal's effector e
 * where A_j turns ẑ onto joint j's axis when the axis is not ±x, ±y or ±z (the DoF is then EZ or
 * Z; identity otherwise, the DoF that axis, with −θ stored for a negative axis), as in the serial
 * adapter. A Link may have several child Joints; a Joint has one child Link, so an effector hangs
 * from a fixed Joint (no DoF) of its own.
 *
 * Driving it: `solver.solve()` runs at most `maxIterations` DLS steps and ends CONVERGED,
 * STALLED, DIVERGED or TIMEOUT per goal; the adapter calls it again, up to `maxSolveCalls`
 * times, until every goal is CONVERGED (as a page calling it once a frame would), and the whole
 * loop is timed. Success is judged in double precision by our FK of the joint values it returns.
 */
import * as closedChainCore from 'closed-chain-ik/src/core/index.js';
import { Euler, Quaternion, Vector3 } from 'three';
import type { Chain } from '../../src/solver/index.ts';
import { CLOSED_CHAIN_IK_DEFAULTS, type ClosedChainIKOptions } from './closedChainIK.ts';

interface CCFrame {
  name: string;
  position: Float32Array;
  quaternion: Float32Array;
  setMatrixNeedsUpdate(): void;
  updateMatrixWorld(updateChildren?: boolean): void;
  getWorldPosition(out: Float64Array | number[]): void;
  addChild(child: CCFrame): void;
}
interface CCJoint extends CCFrame {
  dofValues: Float32Array;
  setDoF(...dof: number[]): void;
  setDoFValues(...values: number[]): void;
  setMinLimits(...values: number[]): void;
  setMaxLimits(...values: number[]): void;
  makeClosure(child: CCFrame): void;
}
interface CCGoal extends CCJoint {
  setGoalDoF(...dof: number[]): void;
}
interface CCSolver {
  [setting: string]: unknown;
  solve(): number[];
}
interface CCCore {
  Link: new () => CCFrame;
  Joint: new () => CCJoint;
  Goal: new () => CCGoal;
  Solver: new (roots: CCFrame | CCFrame[]) => CCSolver;
  DOF: { X: number; Y: number; Z: number; EX: number; EY: number; EZ: number };
  SOLVE_STATUS: { CONVERGED: number };
}
const cc = closedChainCore as unknown as CCCore;

/** The tree, mirrored: set Θ (our convention), set goal positions, read Θ back. */
export interface ClosedChainTree {
  solver: CCSolver;
  setTheta(theta: ArrayLike<number>): void;
  getTheta(out: Float64Array): Float64Array;
  /** goals[g]: the position of the g-th goal's effector (in the order given to the builder). */
  setGoals(goals: readonly ArrayLike<number>[]): void;
  /** The g-th goal's effector as closed-chain-ik places it (float32 internals). */
  effectorPosition(g: number): [number, number, number];
}

function writeFrame(f: CCFrame, p: Vector3, q: Quaternion): void {
  f.position.set([p.x, p.y, p.z]);
  f.quaternion.set([q.x, q.y, q.z, q.w]);
  f.setMatrixNeedsUpdate();
}

/** Builds the mirror of `chain` with a position goal on each of `effectors` (names). */
export function buildClosedChainTree(
  chain: Chain,
  effectors: readonly string[],
  options: Partial<ClosedChainIKOptions> = {},
): ClosedChainTree {
  const o = { ...CLOSED_CHAIN_IK_DEFAULTS, ...options };
  const { DOF } = cc;
  const zHat = new Vector3(0, 0, 1);
  const root = new cc.Link();
  const b = chain.spec.base;
  writeFrame(
    root,
    new Vector3(...b.xyz),
    new Quaternion().setFromEuler(new Euler(b.rpy[0], b.rpy[1], b.rpy[2], 'ZYX')),
  );
  const links: CCFrame[] = [];
  const alignInv: Quaternion[] = [];
  const joints: CCJoint[] = [];
  const signs: number[] = [];
  const dofs: number[] = [];
  const frameOf = (parent: number | null, origin: { xyz: number[]; rpy: number[] }) => {
    const inv = parent === null ? new Quaternion() : alignInv[parent];
    const p = new Vector3(origin.xyz[0], origin.xyz[1], origin.xyz[2]).applyQuaternion(inv);
    const q = inv
      .clone()
      .multiply(
        new Quaternion().setFromEuler(
          new Euler(origin.rpy[0], origin.rpy[1], origin.rpy[2], 'ZYX'),
        ),
      );
    return { p, q, link: parent === null ? root : links[parent] };
  };
  chain.spec.joints.forEach((js) => {
    const axis = new Vector3(...js.axis).normalize();
    const k = [axis.x, axis.y, axis.z].findIndex((c) => Math.abs(Math.abs(c) - 1) < 1e-12);
    const align = new Quaternion();
    const rot = js.type === 'revolute' ? 3 : 0;
    let dof: number,
      sign = 1;
    if (k >= 0) {
      dof = rot + k;
      sign = Math.sign([axis.x, axis.y, axis.z][k]);
    } else {
      dof = js.type === 'revolute' ? DOF.EZ : DOF.Z;
      align.setFromUnitVectors(zHat, axis);
    }
    const { p, q, link } = frameOf(js.parent, js.origin);
    const joint = new cc.Joint();
    joint.name = js.name;
    writeFrame(joint, p, q.multiply(align));
    joint.setDoF(dof);
    if (js.limits) {
      const lo = Math.min(sign * js.limits[0], sign * js.limits[1]),
        hi = Math.max(sign * js.limits[0], sign * js.limits[1]);
      joint.setMinLimits(lo);
      joint.setMaxLimits(hi);
    }
    link.addChild(joint);
    const child = new cc.Link();
    child.name = `${js.name} link`;
    joint.addChild(child);
    links.push(child);
    alignInv.push(align.clone().invert());
    joints.push(joint);
    signs.push(sign);
    dofs.push(dof);
  });
  const goals: CCGoal[] = [];
  const tips: CCFrame[] = [];
  for (const name of effectors) {
    const e = chain.spec.effectors.find((x) => x.name === name);
    if (!e) throw new RangeError(`closed-chain-ik tree adapter: no effector named ${name}`);
    const { p, q, link } = frameOf(e.parent, e.origin);
    const fixed = new cc.Joint();
    fixed.name = `${name} mount`;
    writeFrame(fixed, p, q);
    link.addChild(fixed);
    const tip = new cc.Link();
    tip.name = name;
    fixed.addChild(tip);
    const goal = new cc.Goal();
    goal.name = `${name} goal`;
    goal.setGoalDoF(DOF.X, DOF.Y, DOF.Z);
    goal.makeClosure(tip);
    goals.push(goal);
    tips.push(tip);
  }
  const solver = new cc.Solver(root);
  for (const [key, value] of Object.entries(o))
    if (key !== 'maxSolveCalls' && key !== 'warmupGoals') solver[key] = value;
  solver.translationFactor = 1;
  solver.rotationFactor = 1;
  const scratch = new Float64Array(3);
  return {
    solver,
    setTheta(theta) {
      joints.forEach((j, i) => j.setDoFValues(signs[i] * theta[i]));
      root.updateMatrixWorld(true);
    },
    getTheta(out) {
      joints.forEach((j, i) => (out[i] = signs[i] * j.dofValues[dofs[i]]));
      return out;
    },
    setGoals(positions) {
      goals.forEach((g, i) => {
        g.position.set([positions[i][0], positions[i][1], positions[i][2]]);
        g.setMatrixNeedsUpdate();
        g.updateMatrixWorld();
      });
    },
    effectorPosition(g) {
      tips[g].getWorldPosition(scratch);
      return [scratch[0], scratch[1], scratch[2]];
    },
  };
}

/** closed-chain-ik's answer for one goal set: Θ, the solve() calls made, the wall time. */
export interface TreePeerSolve {
  theta: Float64Array;
  calls: number;
  micros: number;
}

/**
 * Solve each goal set (positions per effector, in `effectors`' order) from `start`, timing the
 * solve() loop only.
 */
export function solveTreeWithClosedChainIK(
  model: ClosedChainTree,
  n: number,
  start: ArrayLike<number>,
  goals: readonly ArrayLike<number>[],
  maxSolveCalls = CLOSED_CHAIN_IK_DEFAULTS.maxSolveCalls,
): TreePeerSolve {
  const converged = cc.SOLVE_STATUS.CONVERGED;
  model.setTheta(start);
  model.setGoals(goals);
  let calls = 0;
  const t0 = performance.now();
  for (;;) {
    let st: number[];
    try {
      st = model.solver.solve();
    } catch {
      st = [-1]; // 0.0.3 throws when every joint of a call was locked at a limit; the next call frees them
    }
    calls++;
    if (calls >= maxSolveCalls || st.every((s) => s === converged)) break;
  }
  const micros = (performance.now() - t0) * 1000;
  return { theta: model.getTheta(new Float64Array(n)), calls, micros };
}
