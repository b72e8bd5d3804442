/**
 * Regression (issue 20): a solver error locked the playground. A chain, method and goal on which
 * the warm-started SVD returned NaN made IKSolver.step() throw at every frame: about 60 uncaught
 * errors a second, the status "iterating… 2 restarts" for ever, and a new goal threw too. The SVD
 * is fixed (regression-warm-svd-nan); this file holds the model to the other half: whatever a
 * step throws, the model stops that arm with the message, keeps the last good pose, says so in
 * the status sentence, and a new goal, pose or setting starts it again.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import { describeStatus } from '../../src/model/describe.ts';
import { IKSolver, createChain, presets } from '../../src/solver/index.ts';

const MESSAGE = 'svd: a[0] (row 0, column 0) is NaN; every entry must be a finite number';

function model() {
  const p = presets.arm7();
  return new IKModel({
    chain: createChain(p.spec),
    chainKey: 'arm7',
    theta: p.home,
    goal: [0.3, 0.2, 0.4],
  });
}

describe('regression: a solver error stops the arm, not the page (issue 20)', () => {
  afterEach(() => vi.restoreAllMocks());

  it('a step that throws: model.step() returns, the arm stops with the message, Θ is the last good one', () => {
    const m = model();
    m.step(3);
    const good = Float64Array.from(m.state().theta);
    const spy = vi.spyOn(IKSolver.prototype, 'step').mockImplementation(() => {
      throw new RangeError(MESSAGE);
    });
    expect(() => m.step(4)).not.toThrow();
    const s = m.state();
    expect(s.error).toBe(MESSAGE);
    expect(Array.from(s.theta)).toEqual(Array.from(good));
    expect(m.wantsStep(), 'the frame loop stops stepping it').toBe(false);
    const calls = spy.mock.calls.length;
    m.step(4);
    expect(spy.mock.calls.length, 'a stopped arm is not stepped again').toBe(calls);
    const st = describeStatus(s, s);
    expect(st.short).toBe('stopped by a solver error');
    expect(st.sentence).toContain(MESSAGE);
    expect(st.sentence).toContain('Reset');
  });

  it('a new goal, Reset or a new setting starts the arm again', () => {
    const m = model();
    const spy = vi.spyOn(IKSolver.prototype, 'step').mockImplementationOnce(() => {
      throw new RangeError(MESSAGE);
    });
    m.step(1);
    expect(m.state().error).toBe(MESSAGE);
    spy.mockRestore();
    m.setGoal([0.2, 0.3, 0.4]);
    expect(m.state().error).toBeNull();
    expect(m.wantsStep()).toBe(true);
    for (const restart of [() => m.reset(), () => m.setMethod('pinv')]) {
      const again = vi.spyOn(IKSolver.prototype, 'step').mockImplementationOnce(() => {
        throw new RangeError(MESSAGE);
      });
      m.step(1);
      expect(m.state().error).toBe(MESSAGE);
      again.mockRestore();
      restart();
      expect(m.state().error).toBeNull();
      m.step(2);
      expect(m.state().error).toBeNull();
    }
  });
});
