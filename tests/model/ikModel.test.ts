/**
 * The IK model of every page (src/model/ikModel.ts): one state per change, true for the pose it
 * shows. Each test is one of the defects the pages had when each kept its own copy of the rules.
 * Golden values: κ recomputed from Θ with the solver's Jacobian and SVD; the lecture's arm.
 */
import { describe, expect, it } from 'vitest';
import { IKModel, type IKState } from '../../src/model/ikModel.ts';
import { describeStatus } from '../../src/model/describe.ts';
import {
  conditionNumber,
  createChain,
  defaultLambda,
  jacobian,
  presetByKey,
  svd,
  taskJacobian,
  taskRows,
} from '../../src/solver/index.ts';

function model(key: string, o: Partial<ConstructorParameters<typeof IKModel>[0]> = {}): IKModel {
  const p = presetByKey(key);
  return new IKModel({ chain: createChain(p.spec), chainKey: key, theta: p.home, ...o });
}

/** κ of the task Jacobian at the state's Θ, from scratch. */
function kappaAt(s: IKState): number {
  const m = taskRows(s.chain, s.orientation !== null);
  const J = taskJacobian(s.chain, jacobian(s.chain, s.theta), m, new Float64Array(m * s.chain.n));
  const f = svd(J, m, s.chain.n);
  return conditionNumber(f.S, f.k);
}

describe('IKModel', () => {
  it('damping off is the lecture’s step: near the singularity one pinv step moves the joints by the full ‖J⁺dX‖; DLS holds', () => {
    // the arm nearly straight (θ₂ = 0.02), the goal just past the reach of 1.7, at r = 1.72
    const goal = [1.72 * Math.cos(0.32), 1.72 * Math.sin(0.32), 0];
    const pinv = model('planar2', { method: 'pinv', theta: [0.3, 0.02], goal, mode: 'step' });
    expect(pinv.state().safeguards).toEqual([]);
    pinv.step(1);
    const a = pinv.state().lastStep!;
    expect(a.dThetaNorm).toBe(a.dThetaRequestedNorm);
    expect(a.dThetaNorm).toBeGreaterThan(2); // several radians in one iteration, for a 2 cm error
    const dls = model('planar2', { method: 'dls', theta: [0.3, 0.02], goal, mode: 'step' });
    dls.step(1);
    expect(dls.state().lastStep!.dThetaNorm).toBeLessThan(a.dThetaNorm / 50);
    // with the joint-step limit on, the same pinv step is cut to 1 rad
    const held = model('planar2', {
      method: 'pinv',
      theta: [0.3, 0.02],
      goal,
      mode: 'step',
      safeguards: ['trust-region'],
    });
    held.step(1);
    expect(held.state().lastStep!.dThetaNorm).toBeCloseTo(1, 12);
    expect(held.state().lastStep!.dThetaRequestedNorm).toBeCloseTo(a.dThetaNorm, 10);
  });

  it('after each step, κ and σ describe the pose shown, and the pending step is the one the next step takes', () => {
    const m = model('planar3', { goal: [1.4, 1.1, 0], mode: 'step' });
    for (let i = 0; i < 4; i++) {
      const before = m.state();
      expect(before.record.kappa).toBeCloseTo(kappaAt(before), 8);
      const pending = Array.from(before.record.dTheta);
      m.step(1);
      const after = m.state();
      const taken = after.lastStep!;
      pending.forEach((d, j) => expect(taken.dTheta[j]).toBeCloseTo(d, 10));
      // Θ moved by that step
      after.theta.forEach((t, j) => expect(t).toBeCloseTo(before.theta[j] + pending[j], 12));
      expect(after.record.kappa).toBeCloseTo(kappaAt(after), 8);
    }
  });

  it('step mode: when the goal moves after a converged solve, the state says so at once (no stale "converged")', () => {
    const m = model('planar2', { goal: [1.2, 0.6, 0], mode: 'step' });
    for (let i = 0; i < 20; i++) m.step(1);
    expect(m.state().status).toBe('converged');
    m.setGoal([0.2, 1.5, 0]);
    const s = m.state();
    expect(s.status).toBe('running');
    expect(s.record.positionError).toBeCloseTo(Math.hypot(1.2 - 0.2, 0.6 - 1.5), 6);
    expect(describeStatus(s, s).sentence).toMatch(/^iterating/);
  });

  it('a chain switch brings that chain’s λ, and the status of the new chain', () => {
    const m = model('planar2');
    expect(m.state().lambda).toBeCloseTo(defaultLambda(m.chain), 14);
    const arm7 = createChain(presetByKey('arm7').spec);
    m.setChain(arm7, 'arm7', presetByKey('arm7').home, null);
    expect(m.state().lambda).toBeCloseTo(0.05 * arm7.scale, 14);
    expect(m.state().chainKey).toBe('arm7');
  });

  it('compare auto: the ghost runs pinv beside DLS, DLS beside pinv, and follows a method change', () => {
    const m = model('planar2', { compare: 'auto', goal: [1, 1, 0] });
    expect(m.state().ghost!.method).toBe('pinv');
    m.setMethod('pinv');
    expect(m.state().method).toBe('pinv');
    expect(m.state().ghost!.method).toBe('dls');
    m.setCompare('off');
    expect(m.state().ghost).toBeNull();
  });

  it('the safeguards are toggles, and the state lists the ones set', () => {
    const m = model('planar2', { goal: [1, 1, 0] });
    m.setSafeguard('trust-region', true);
    m.setSafeguard('variable-damping', true);
    expect(m.state().safeguards).toEqual(['trust-region', 'variable-damping']);
    m.setSafeguard('trust-region', false);
    expect(m.state().safeguards).toEqual(['variable-damping']);
  });

  it('bad input: a RangeError naming the field, and the state stays as it was', () => {
    const m = model('planar2', { goal: [1, 1, 0] });
    const before = m.state();
    expect(() => m.setGoal([NaN, 0, 0])).toThrow(/goal\[0\]/);
    expect(() => m.setGoal([1, 2])).not.toThrow(); // a planar goal may be x, y
    m.setGoal([1, 1, 0]);
    const v = m.state().version;
    expect(() => m.setTheta([0, Infinity])).toThrow(/theta\[1\]/);
    expect(() => m.setTheta([0])).toThrow(/theta: expected 2 numbers/);
    expect(() => m.setLambda(-1)).toThrow(/lambda/);
    expect(() => m.setMethod('newton' as never)).toThrow(/method/);
    expect(() => m.setSafeguards(['seatbelt' as never])).toThrow(/safeguards/);
    expect(() => m.setOrientation([0, 0, 0, 1])).toThrow(/orientation/);
    expect(m.state().version).toBe(v);
    expect(Array.from(m.state().theta)).toEqual(Array.from(before.theta));
  });

  it('a goal out of reach: the status says unreachable, with the reach and the test in the sentence', () => {
    const m = model('planar2', { goal: [2.1, 1.4, 0] });
    while (m.wantsStep()) m.step(50);
    const s = m.state();
    expect(s.status).toBe('unreachable');
    expect(s.outOfReach).toBe('beyond-reach');
    expect(describeStatus(s, s).sentence).toMatch(
      /‖G − P₁‖ = 2\.52 is more than the chain’s greatest reach 1\.70/,
    );
  });
});
