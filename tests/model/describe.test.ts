/**
 * The words the pages use (src/model/describe.ts): each status sentence states the test the solver
 * ran, with its numbers. The lecture's arm: reach l₁ + l₂ = 1.7, least reach l₁ − l₂ = 0.3.
 */
import { describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import {
  describeSafeguards,
  describeSettings,
  describeStatus,
  lambdaShown,
} from '../../src/model/describe.ts';
import { createChain, fromPlanarLengths, presetByKey } from '../../src/solver/index.ts';

const planar2 = () =>
  new IKModel({
    chain: createChain(presetByKey('planar2').spec),
    chainKey: 'planar2',
    theta: [0.5, 1],
  });
const finish = (m: IKModel) => {
  for (let i = 0; i < 50 && m.wantsStep(); i++) m.step(200);
  return m.state();
};

describe('status sentences', () => {
  it('converged: the error and the tolerance', () => {
    const m = planar2();
    m.setGoal([1.2, 0.6, 0]);
    const s = finish(m);
    expect(describeStatus(s, s).sentence).toMatch(
      /^converged: ‖G − E‖ = .* is below the tolerance 1\.00·10⁻⁷ \(\d+ iterations\)$/,
    );
  });

  it('unreachable beyond the reach, and inside the least reach', () => {
    const m = planar2();
    m.setGoal([2, 1, 0]);
    let s = finish(m);
    expect(describeStatus(s, s).sentence).toMatch(
      /^unreachable: ‖G − P₁‖ = 2\.24 is more than the chain’s greatest reach 1\.70, so no pose brings E nearer to G than 0\.536, and /,
    );
    m.setSafeguards(['step-rejection']);
    m.setGoal([0.1, 0.1, 0]);
    s = finish(m);
    expect(s.status).toBe('unreachable');
    expect(describeStatus(s, s).sentence).toMatch(
      /^unreachable: ‖G − P₁‖ = 0\.141 is less than the chain’s least reach 0\.300/,
    );
  });

  it('stalled at a joint limit names the joint', () => {
    const spec = fromPlanarLengths([1, 0.7]);
    spec.joints[0].limits = [-0.1, 0.1];
    spec.joints[1].limits = [0.5, 1.0];
    const m = new IKModel({
      chain: createChain(spec),
      chainKey: 'custom',
      theta: [0, 0.7],
      goal: [-1, 0.2, 0],
    });
    const s = finish(m);
    expect(s.status).toBe('stalled');
    expect(describeStatus(s, s).sentence).toMatch(
      /^stalled at a joint limit: 25 iterations did not lower ‖G − E‖ by 0\.01 %; θ₂ is at its limit/,
    );
  });

  it('stalled at a singularity: the folded arm with G along it', () => {
    const m = planar2();
    m.setMethod('pinv');
    m.setTheta([0, Math.PI]);
    m.setGoal([1, 0, 0]);
    const s = finish(m);
    expect(describeStatus(s, s).sentence).toMatch(
      /^stalled at a singularity: 25 iterations did not lower ‖G − E‖ by 0\.01 %, and κ exceeded 1000/,
    );
  });
});

describe('settings and λ', () => {
  it('says which iteration runs', () => {
    expect(describeSafeguards([], 'dls')).toBe('the lecture’s iteration (no safeguards)');
    expect(describeSafeguards(['trust-region', 'variable-damping'], 'pinv')).toBe(
      'safeguards on: joint-step limit',
    );
    expect(
      describeSettings({ method: 'dls', lambda: 0.085, safeguards: ['variable-damping'] }),
    ).toBe('damped least squares (λ = 0.085 at most); safeguards on: variable damping');
  });

  it('λ used: the last step’s; raised by the joint-step limit says so', () => {
    const m = planar2();
    m.setSafeguards(['trust-region']);
    m.setMode('step');
    m.setTheta([0, 2.8]);
    m.setGoal([1.69, 0.05, 0]);
    m.step(1);
    const s = m.state(),
      l = lambdaShown(s);
    expect(l.of).toBe('last step');
    expect(l.value).toBeGreaterThan(s.lambda);
    expect(l.reason).toBe('raised by the joint-step limit');
  });
});
