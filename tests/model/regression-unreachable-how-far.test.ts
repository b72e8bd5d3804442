/**
 * Regression (issue 21, item 4): the unreachable status said "the closest ‖G − E‖ here is 1.89"
 * of a pseudoinverse arm that stopped folded, where a stretched arm comes within 0.069. It now
 * says how near any pose can come (‖G − P₁‖ − R, a bound: ‖G − E‖ ≥ ‖G − P₁‖ − ‖E − P₁‖) and how
 * far this arm stopped beyond that. Golden values: planar2's links 1.0 and 0.7 (R = 1.7,
 * presets.ts), the goal at 1.769 from P₁ = 0: no pose nearer than 0.069.
 */
import { describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import { describeStatus } from '../../src/model/describe.ts';
import { formatNumber } from '../../src/model/format.ts';
import { createChain, presetByKey } from '../../src/solver/index.ts';

const f = (x: number) => formatNumber(x, { digits: 3 });

function solved(method: 'pinv' | 'dls', theta: number[], goal: number[]) {
  const m = new IKModel({
    chain: createChain(presetByKey('planar2').spec),
    chainKey: 'planar2',
    theta,
    goal,
    method,
  });
  m.step(2000);
  const s = m.state();
  return { s, text: describeStatus(s, s).sentence };
}

describe('regression: the unreachable status says how far the goal is and how far the arm stopped (issue 21)', () => {
  it('pseudoinverse from (0.3, 0.3) toward (1.769, 0): no pose nearer than 0.069; this arm stopped farther, by its own ‖G − E‖ minus that', () => {
    const { s, text } = solved('pinv', [0.3, 0.3], [1.769, 0, 0]);
    expect(s.status).toBe('unreachable');
    const err = s.record.positionError;
    expect(err).toBeGreaterThan(0.069 + 0.01);
    expect(text).toContain(`no pose brings E nearer to G than ${f(1.769 - 1.7)}`);
    expect(text).toContain(`this arm stopped ${f(err - (1.769 - 1.7))} farther than that bound`);
    expect(text).toContain(`‖G − E‖ = ${f(err)}`);
    expect(text).not.toContain('the closest ‖G − E‖ here');
  });

  it('an arm that stops at the bound is told so: planar2 held straight along G (θ = 0, 0), DLS', () => {
    const { s, text } = solved('dls', [0, 0], [1.769, 0, 0]);
    expect(s.status).toBe('unreachable');
    expect(s.record.positionError).toBeCloseTo(1.769 - 1.7, 12);
    expect(text).toContain('this arm is as near as a pose gets (‖G − E‖ = 0.0690)');
  });
});
