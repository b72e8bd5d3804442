/**
 * The start pose and start goal of a chain (src/model/startPose.ts), the one home of the rule the
 * playground and the model each wrote themselves: golden values from forward kinematics of the
 * offset pose, recomputed here.
 */
import { describe, expect, it } from 'vitest';
import { DEFAULT_START_ANGLE, defaultStart, startAndGoal } from '../../src/model/startPose.ts';
import { IKModel } from '../../src/model/ikModel.ts';
import {
  FIXED_PRESETS,
  createChain,
  forwardKinematics,
  presetByKey,
} from '../../src/solver/index.ts';

describe('startPose', () => {
  it.each(FIXED_PRESETS)(
    '%s: the goal is E at home + k·(0.35, −0.3, …), k = min(1, 3/n)',
    (key) => {
      const p = presetByKey(key),
        chain = createChain(p.spec);
      const { start, goal } = startAndGoal(chain, p.home);
      expect(Array.from(start)).toEqual(Array.from(chain.clampToLimits(Float64Array.from(p.home))));
      const k = Math.min(1, 3 / chain.n);
      const t = chain.clampToLimits(
        Float64Array.from(start, (x, j) => x + k * (j % 2 === 0 ? 0.35 : -0.3)),
      );
      const e = forwardKinematics(chain, t).position;
      // planar chains: the goal in the plane (z = 0 for these presets)
      for (let c = 0; c < 3; c++)
        expect(goal[c]).toBeCloseTo(chain.planar && c === 2 ? 0 : e[c], 12);
    },
  );

  it('a chain without a home starts at DEFAULT_START_ANGLE per joint, in the model too', () => {
    const chain = createChain(presetByKey('arm7').spec);
    expect(Array.from(defaultStart(chain))).toEqual(
      Array.from(chain.clampToLimits(new Float64Array(chain.n).fill(DEFAULT_START_ANGLE))),
    );
    const m = new IKModel({ chain, chainKey: 'custom' });
    expect(Array.from(m.state().start)).toEqual(Array.from(defaultStart(chain)));
  });
});
