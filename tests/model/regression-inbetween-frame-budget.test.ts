/**
 * Regression (issue 20): 'goals' in-betweens were sampled all at once on the first seek or
 * playback, so a shared link with two distant humanoid keys a minute apart froze the character
 * page (about 5 s, then about 1 s with the iteration cap). Now the model computes them a budget
 * at a time: a seek whose frame is not ready takes at most SAMPLING_FRAME_ITERATIONS IK
 * iterations (plus the last frame's, at most GOALS_FRAME_ITERATIONS), says so in the timeline
 * state, and pump() (the page calls it once a display frame) goes on until the frame is ready;
 * the pose is then sampleAnimation's, bit for bit. Counted, not timed.
 */
import { describe, expect, it, vi } from 'vitest';
import {
  AnimationSampler,
  GOALS_FRAME_ITERATIONS,
  animationToJSON,
  sampleAnimation,
} from '../../src/model/animation/animation.ts';
import {
  CharacterModel,
  MAX_GOAL_FRAMES,
  SAMPLING_FRAME_ITERATIONS,
} from '../../src/model/characterModel.ts';
import { distantKeys } from '../helpers/distantKeys.ts';

/** The character model with issue 20's heavy animation loaded (tests/helpers/distantKeys.ts). */
function heavy() {
  const k = distantKeys('humanoid');
  const m = new CharacterModel('humanoid');
  m.loadAnimation(animationToJSON(k.chain, k.anim));
  return { m, ...k };
}

describe('regression: goal in-betweens keep to a frame budget (issue 20)', () => {
  it('humanoid, two distant keys 60 s apart (mulberry32(9)): each seek or pump ≤ the budget, progress shown, the last in-between equal to sampleAnimation’s', () => {
    const { m, chain, anim } = heavy();
    const whole = sampleAnimation(chain, anim);
    // the IK iterations of each advance() call
    const calls: number[] = [];
    const advance = AnimationSampler.prototype.advance;
    const spy = vi.spyOn(AnimationSampler.prototype, 'advance').mockImplementation(function (
      this: AnimationSampler,
      budget: number,
    ) {
      const before = this.ikIterations,
        done = advance.call(this, budget);
      calls.push(this.ikIterations - before);
      return done;
    });
    try {
      const target = MAX_GOAL_FRAMES - 1;
      m.seek(target);
      const s = m.state().timeline.sampling;
      expect(s).not.toBeNull();
      expect(s!.frame).toBe(target);
      expect(s!.of).toBe(MAX_GOAL_FRAMES + 1);
      expect(s!.ready).toBeLessThan(target);
      let pumps = 0,
        last = s!.ready;
      while (m.pump()) {
        pumps++;
        const now = m.state().timeline.sampling!.ready;
        expect(now).toBeGreaterThan(last); // progress every display frame
        last = now;
        expect(pumps).toBeLessThan(10_000);
      }
      expect(m.state().timeline.sampling).toBeNull();
      console.log(
        `in-betweens by frames: ${calls.length} calls of at most ${Math.max(...calls)} iterations (budget ${SAMPLING_FRAME_ITERATIONS}), ${whole.ikIterations} in all`,
      );
      expect(calls.length).toBeGreaterThan(3);
      for (const c of calls)
        expect(c).toBeLessThanOrEqual(SAMPLING_FRAME_ITERATIONS + GOALS_FRAME_ITERATIONS);
      // the pose at the playhead: sampleAnimation's frame, exactly
      const n = chain.n,
        want = Array.from(whole.thetas.subarray(target * n, target * n + n));
      expect(Array.from(m.state().theta)).toEqual(want);
      expect(m.state().timeline.frame).toBe(target);
    } finally {
      spy.mockRestore();
    }
  });

  it('a goal dragged while a seek waits for its in-betweens wins: the seek is dropped', () => {
    const { m } = heavy();
    m.seek(MAX_GOAL_FRAMES - 1);
    expect(m.state().timeline.sampling).not.toBeNull();
    const hand = m.state().effectors.find((e) => e.name === 'left hand')!;
    const goal = [hand.position[0] + 0.1, hand.position[1], hand.position[2]];
    m.setGoal('left hand', goal);
    expect(m.state().timeline.sampling).toBeNull();
    expect(m.pump()).toBe(false);
    expect(m.state().effectors.find((e) => e.name === 'left hand')!.goal).toEqual(goal);
  });

  // the review of the change: a pending seek must not leave the model inconsistent
  it('a key’s own frame is ready at once: seeking to the last key shows it, and Set key there keeps it', () => {
    const { m, far } = heavy();
    m.seek(MAX_GOAL_FRAMES);
    expect(m.state().timeline.sampling).toBeNull();
    expect(m.state().timeline.keyAtPlayhead).toBe(1);
    expect(Array.from(m.state().theta)).toEqual(far);
    m.setKey();
    expect(m.state().timeline.keys).toHaveLength(2);
    expect(JSON.parse(m.animationJSON()).keys[1].theta).toEqual(far);
  });

  it('Set key while a seek waits keys the pose of the frame asked for (the seek is finished first)', () => {
    const { m, chain, anim } = heavy();
    const target = 900;
    m.seek(target);
    expect(m.state().timeline.sampling).not.toBeNull();
    m.setKey();
    const n = chain.n,
      want = Array.from(sampleAnimation(chain, anim).thetas.subarray(target * n, target * n + n));
    const keyed = JSON.parse(m.animationJSON()).keys.find(
      (k: { t: number }) => Math.round(k.t * 30) === target,
    );
    expect(keyed.theta).toEqual(want);
    expect(m.state().timeline.sampling).toBeNull();
  });

  it('Reset while a seek waits: the home pose stays, and later pumps do not seek', () => {
    const { m, home } = heavy();
    m.seek(MAX_GOAL_FRAMES - 1);
    expect(m.state().timeline.sampling).not.toBeNull();
    m.reset();
    expect(m.state().timeline.sampling).toBeNull();
    for (let i = 0; i < 5; i++) expect(m.pump()).toBe(false);
    expect(Array.from(m.state().theta)).toEqual(home);
  });

  it('an edit while a seek waits (the segment made linear): the seek goes on, on the new keys', () => {
    const { m, chain, home, far } = heavy();
    const target = 600;
    m.seek(target);
    expect(m.state().timeline.sampling).not.toBeNull();
    m.setInterp(0, 'linear');
    expect(m.state().timeline.sampling).toBeNull();
    expect(m.state().timeline.frame).toBe(target);
    const u = target / MAX_GOAL_FRAMES;
    Array.from(m.state().theta).forEach((t, j) => {
      if (j >= 3 && j < 6) return; // the floating root's orientation is slerped
      expect(t).toBeCloseTo(home[j] + u * (far[j] - home[j]), 12);
    });
    expect(chain.n).toBe(home.length);
  });

  it('light keys (linear, and a short goals segment) seek at once, as before: no sampling state', () => {
    const m = new CharacterModel('luxo');
    m.setKey(0);
    m.seek(12);
    m.setKey(12, 'goals');
    m.setKey(0, 'goals');
    m.seek(6);
    expect(m.state().timeline.sampling).toBeNull();
    expect(m.pump()).toBe(false);
    expect(m.state().timeline.frame).toBe(6);
  });
});
