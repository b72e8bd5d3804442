/**
 * The character page's model (issue 12, item 5): a tree chain with one goal per effector, solved
 * together by the solver's MultiIKSolver (the stacked Jacobian, DLS). Pure TypeScript, no DOM.
 *
 * Every effector has a goal, at first where the effector is. Dragging moves a goal's position;
 * pinning an effector puts its goal at the effector's current pose (position and orientation:
 * pinGoal) and keeps it there while the other goals move. With "pins first" (a named safeguard,
 * off by default) the pinned goals are priority 1 and the others priority 2, so the free goals
 * are met in the null space of the pins (the task-priority solve); off, every goal's rows are in
 * one stacked J, the lecture's method extended.
 *
 * The state is one snapshot per change (state()), which the page, its widgets and window.ik
 * read; nothing on screen is computed elsewhere.
 */
import {
  type Chain, createChain, computeFrames, forwardKinematics, TREE_PRESETS, type TreePresetName,
} from '../solver/index.ts';
import { type MultiGoal, type MultiRecord, MultiIKSolver, pinGoal } from '../solver/ik/multi.ts';

export const CHARACTER_PRESETS = Object.keys(TREE_PRESETS) as TreePresetName[];

export interface EffectorState {
  name: string;
  /** E_e, where the effector is now. */
  position: [number, number, number];
  /** G_e, its goal. */
  goal: [number, number, number];
  pinned: boolean;
  /** ‖G_e − E_e‖ (position), and the orientation angle for a pinned goal (rad, else 0). */
  error: number;
  angle: number;
  status: 'reached' | 'not reached';
}

export interface CharacterState {
  preset: TreePresetName;
  chain: Chain;
  theta: Float64Array;
  frames: Float64Array;
  effectors: EffectorState[];
  /** The stacked J of the last step (m × n, row-major, weighted) and its rows m. */
  J: Float64Array;
  rows: number;
  /** The names of the goals, in the order of J's row blocks. */
  rowBlocks: { name: string; rows: number }[];
  sigma: Float64Array;
  kappa: number;
  lambda: number;
  status: MultiRecord['status'];
  iteration: number;
  pinsFirst: boolean;
}

export class CharacterModel {
  private chain!: Chain;
  private preset!: TreePresetName;
  private solver!: MultiIKSolver;
  private goals: MultiGoal[] = [];
  private pinned: boolean[] = [];
  private pinsFirst = false;
  private frames!: Float64Array;
  private snapshot: CharacterState | null = null;
  private readonly listeners = new Set<(s: CharacterState) => void>();

  constructor(preset: TreePresetName = 'humanoid') { this.setPreset(preset); }

  /** Load a tree preset at its home pose, every goal on its effector, nothing pinned. */
  setPreset(preset: TreePresetName): void {
    if (!CHARACTER_PRESETS.includes(preset)) throw new RangeError(`preset must be one of ${CHARACTER_PRESETS.join(', ')} (got ${JSON.stringify(String(preset))})`);
    const p = TREE_PRESETS[preset]();
    this.preset = preset;
    this.chain = createChain(p.spec);
    this.solver = new MultiIKSolver(this.chain, p.home, { restarts: 0 });
    this.frames = new Float64Array(16 * this.chain.frameCount);
    const fk = forwardKinematics(this.chain, p.home);
    this.goals = fk.effectors.map((e) => ({ effector: e.name, position: [...e.position] }));
    this.pinned = this.goals.map(() => false);
    this.apply();
  }

  /** The effector names, in order. */
  effectorNames(): readonly string[] { return this.chain.effectors.names; }

  private index(name: string): number {
    const e = this.chain.effectorIndex(name);
    if (e < 0) throw new RangeError(`no effector named ${JSON.stringify(String(name))} (this chain has: ${this.chain.effectors.names.join(', ')})`);
    return e;
  }

  /** Move effector `name`'s goal to p (a drag). A pinned goal is unpinned first. */
  setGoal(name: string, p: ArrayLike<number>): void {
    const e = this.index(name);
    if (!(p && p.length === 3 && [0, 1, 2].every((c) => typeof p[c] === 'number' && Number.isFinite(p[c])))) {
      throw new RangeError(`setGoal: the goal of "${name}" must be three finite numbers [x, y, z]`);
    }
    if (this.pinned[e]) { this.pinned[e] = false; this.goals[e] = { effector: name, position: [p[0], p[1], p[2]] }; this.apply(); return; }
    this.goals[e].position = [p[0], p[1], p[2]];
    const g = this.goalIndex(e);
    this.solver.setGoalPosition(g, p[0], p[1], p[2]);
    this.publish();
  }

  /** Pin (the goal at the effector's current pose) or unpin (a free position goal where it is). */
  pin(name: string, on: boolean): void {
    const e = this.index(name);
    this.pinned[e] = !!on;
    this.goals[e] = on ? pinGoal(this.chain, this.solver.theta, name) : { effector: name, position: Array.from(this.goals[e].position) };
    this.apply();
  }

  isPinned(name: string): boolean { return this.pinned[this.index(name)]; }

  /** Pins first: the task-priority solve, pinned goals at priority 1 (a named safeguard). */
  setPinsFirst(on: boolean): void { this.pinsFirst = !!on; this.apply(); }

  /** Back to the preset's home pose, goals on the effectors, nothing pinned. */
  reset(): void { this.setPreset(this.preset); }

  /** The goal's index in the solver (the goals are set in effector order). */
  private goalIndex(e: number): number { return e; }

  private apply(): void {
    const goals = this.goals.map((g, e) => ({ ...g, ...(this.pinsFirst ? { priority: this.pinned[e] ? 1 : 2 } : {}) }));
    this.solver.setGoals(goals);
    this.solver.setTheta(this.solver.theta);
    this.publish();
  }

  /** One iteration; returns whether the pose moved. */
  step(): boolean {
    const rec = this.solver.step();
    const moved = rec.dThetaNorm > 0;
    if (moved || this.snapshot?.status !== rec.status) this.publish();
    return moved;
  }

  /** Iterate until the solver stops (at most `max` steps). */
  settle(max = 2000): void {
    for (let i = 0; i < max; i++) { const r = this.solver.step(); if (r.status !== 'running') break; }
    this.publish();
  }

  get running(): boolean { return this.solver.record.status === 'running'; }

  subscribe(f: (s: CharacterState) => void): () => void { this.listeners.add(f); return () => this.listeners.delete(f); }

  state(): CharacterState { return this.snapshot!; }

  private publish(): void {
    const chain = this.chain, n = chain.n, rec = this.solver.record;
    computeFrames(chain, this.solver.theta, this.frames);
    const effectors: EffectorState[] = chain.effectors.names.map((name, e) => {
      const o = 16 * (n + e);
      const position: [number, number, number] = [this.frames[o + 12], this.frames[o + 13], this.frames[o + 14]];
      const goal = this.goals[e].position as number[];
      const error = Math.hypot(goal[0] - position[0], goal[1] - position[1], goal[2] - position[2]);
      // the record's errors are those of the pose before the last step; these are of the pose shown
      const angle = this.pinned[e] ? this.angleTo(e) : 0;
      const tol = this.solver.options.tolerance;
      return {
        name, position, goal: [goal[0], goal[1], goal[2]], pinned: this.pinned[e], error, angle,
        status: error < tol && angle < this.solver.options.orientationTolerance ? 'reached' : 'not reached',
      };
    });
    const goalNames = this.solver.goalEffectors();
    this.snapshot = {
      preset: this.preset, chain, theta: Float64Array.from(this.solver.theta), frames: Float64Array.from(this.frames), effectors,
      J: Float64Array.from(this.solver.stackedJacobian), rows: rec.rows,
      rowBlocks: goalNames.map((name, g) => ({ name, rows: this.goals[g].orientation ? 6 : 3 })),
      sigma: Float64Array.from(rec.sigma.subarray(0, Math.min(rec.rows, n))), kappa: rec.kappa, lambda: rec.lambda,
      status: rec.status, iteration: rec.iteration, pinsFirst: this.pinsFirst,
    };
    for (const f of this.listeners) f(this.snapshot);
  }

  /** The angle between a pinned goal's orientation and the effector's, at the pose shown (rad). */
  private angleTo(e: number): number {
    const q = this.goals[e].orientation;
    if (!q) return 0;
    const fk = forwardKinematics(this.chain, this.solver.theta).effectors[e].orientation;
    const dot = Math.abs(q[0] * fk[0] + q[1] * fk[1] + q[2] * fk[2] + q[3] * fk[3]);
    return 2 * Math.acos(Math.min(1, dot));
  }
}
