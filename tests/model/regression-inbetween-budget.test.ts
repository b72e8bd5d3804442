/**
 * Regression (issue 20): a shared anim= link with 'goals' in-betweens between two distant humanoid
 * keys froze the character page for about 5 s: each in-between was a solve of up to 500
 * iterations, and the 1,800-frame cap (MAX_GOAL_FRAMES) assumed 0.2 ms a frame. Now each
 * in-between's IK has at most GOALS_FRAME_ITERATIONS (60), which bounds the whole sampling, and
 * with the joint limits held inside the step an in-between takes a few: counted here, not timed.
 */
import { describe, expect, it } from 'vitest';
import { GOALS_FRAME_ITERATIONS, sampleAnimation } from '../../src/model/animation/animation.ts';
import { MAX_GOAL_FRAMES } from '../../src/model/characterModel.ts';
import { distantKeys } from '../helpers/distantKeys.ts';

describe('regression: goal in-betweens keep to an iteration budget (issue 20)', () => {
  it.each(['humanoid', 'luxo'] as const)(
    '%s, two distant keys 60 s apart (1,799 in-betweens, mulberry32(9)): ≤ 60 iterations each, a few on average, every frame on its goals',
    (preset) => {
      const { chain, anim } = distantKeys(preset);
      const s = sampleAnimation(chain, anim);
      const inbetweens = s.times.length - 2;
      expect(inbetweens).toBe(MAX_GOAL_FRAMES - 1);
      console.log(
        `in-betweens ${preset}: ${s.ikIterations} iterations for ${inbetweens} frames (${(s.ikIterations / inbetweens).toFixed(1)} each)`,
      );
      expect(s.ikIterations).toBeLessThanOrEqual(GOALS_FRAME_ITERATIONS * inbetweens);
      // measured 4.5 (humanoid) and 2.9 (luxo) a frame
      expect(s.ikIterations / inbetweens).toBeLessThan(10);
      expect(Math.max(...s.ikError)).toBeLessThan(1e-6);
    },
    60_000,
  );
});
