/**
 * CharacterModel (src/model/characterModel.ts), the character page's state: goals per effector,
 * pins, Pins first, and the timeline (keys, seek, playback, files), against values computed here
 * from forward kinematics and the animation model.
 */
import { describe, expect, it } from 'vitest';
import {
  CharacterModel,
  CHARACTER_PRESETS,
  MAX_GOAL_FRAMES,
} from '../../src/model/characterModel.ts';
import { forwardKinematics, taskRows, treeReach } from '../../src/solver/index.ts';
import { sampleAnimation } from '../../src/model/animation/animation.ts';

const dist = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('CharacterModel', () => {
  it('λ is 0.05 × the reach, the longest base-to-effector path: on the humanoid the hand’s, from the preset’s offsets', () => {
    const m = new CharacterModel('humanoid'),
      s = m.state();
    // lumbar 0.1, thorax 0.25, shoulder (0, 0.2, 0.22), elbow 0.3, wrist 0.25, hand 0.08 (treePresets.ts)
    const hand = 0.1 + 0.25 + Math.hypot(0.2, 0.22) + 0.3 + 0.25 + 0.08;
    expect(treeReach(s.chain)).toBeCloseTo(hand, 12);
    expect(s.lambda).toBeCloseTo(0.05 * hand, 12);
    expect(s.errorScaledDamping).toBe(false);
  });

  it.each(CHARACTER_PRESETS)(
    '%s: every effector starts with its goal on it, and the state’s frames are the FK of its θ',
    (preset) => {
      const m = new CharacterModel(preset),
        s = m.state();
      const fk = forwardKinematics(s.chain, s.theta).effectors;
      s.effectors.forEach((e, i) => {
        expect(e.name).toBe(fk[i].name);
        expect(dist(e.position, fk[i].position)).toBeLessThan(1e-14);
        expect(dist(e.goal, e.position)).toBeLessThan(1e-14);
      });
      // the task rows of a position goal each (task.ts: 3, a planar chain's 2)
      expect(s.rows).toBe(taskRows(s.chain) * s.effectors.length);
    },
  );

  it('humanoid: a dragged hand is reached while a pinned foot keeps its position and orientation (6 rows), with and without Pins first', () => {
    for (const pinsFirst of [false, true]) {
      const m = new CharacterModel('humanoid');
      m.setPinsFirst(pinsFirst);
      m.pin('left foot', true);
      const foot = m.state().effectors.find((e) => e.name === 'left foot')!.position;
      const hand = m.state().effectors.find((e) => e.name === 'left hand')!.position;
      m.setGoal('left hand', [hand[0] + 0.2, hand[1], hand[2] + 0.2]);
      m.settle();
      const s = m.state(),
        after = (n: string) => s.effectors.find((e) => e.name === n)!;
      expect(after('left hand').error).toBeLessThan(1e-6);
      expect(dist(after('left foot').position, foot)).toBeLessThan(1e-6);
      expect(after('left foot').angle).toBeLessThan(1e-6);
      expect(s.rowBlocks.find((b) => b.name === 'left foot')!.rows).toBe(6);
      expect(s.pinsFirst).toBe(pinsFirst);
    }
  });

  it('a bad name or a non-finite goal is refused with a RangeError naming it, and nothing changes', () => {
    const m = new CharacterModel('ytree');
    const before = m.state();
    expect(() => m.setGoal('left hand', [0, 0, 0])).toThrow(
      /no effector named "left hand" \(this chain has: left tip, right tip\)/,
    );
    expect(() => m.setGoal('left tip', [0, Number.NaN, 0])).toThrow(/three finite numbers/);
    expect(m.state()).toBe(before);
    expect(() => m.setPreset('robot' as never)).toThrow(
      /preset must be one of ytree, doubley, humanoid, luxo/,
    );
  });

  it('luxo: keys at frames 0 and 12; seeking shows the sampled pose and puts the goals on the effectors; playback ends on the last key', () => {
    const m = new CharacterModel('luxo');
    m.setKey(0);
    const foot = m.state().effectors.find((e) => e.name === 'foot')!.position;
    m.seek(12);
    m.setGoal('foot', [foot[0] + 0.3, foot[1], foot[2] + 0.2]);
    m.settle();
    m.setKey();
    m.setInterp(0, 'goals');
    const tl = m.state().timeline;
    expect(tl.keys.map((k) => [k.frame, k.interp])).toEqual([
      [0, 'goals'],
      [12, 'linear'],
    ]);
    // the model's in-betweens are sampleAnimation's (recomputed here from the saved JSON's keys)
    const keys = JSON.parse(m.animationJSON()).keys as {
      t: number;
      theta: number[];
      interp: 'goals' | 'linear';
    }[];
    const ref = sampleAnimation(m.state().chain, { fps: 24, keys });
    m.seek(5);
    const s = m.state();
    for (let j = 0; j < s.chain.n; j++)
      expect(s.theta[j]).toBeCloseTo(ref.thetas[5 * ref.n + j], 12);
    s.effectors.forEach((e) => expect(e.error).toBeLessThan(1e-14));
    expect(s.timeline.onion.before).not.toBeNull();
    expect(s.timeline.onion.after).not.toBeNull();
    // playback to the end
    m.setPlaying(true);
    m.playTo(7);
    expect(m.frame).toBe(7);
    m.playTo(40);
    expect(m.isPlaying).toBe(false);
    expect(m.frame).toBe(12);
    // a move onto another key is refused and names the key
    expect(() => m.moveKey(1, 0)).toThrow(/keys\[1\]\.t/);
    // the link round-trips
    const link = m.animationLink()!;
    const m2 = new CharacterModel('luxo');
    m2.loadAnimationLink(link);
    expect(m2.state().timeline.keys.map((k) => k.frame)).toEqual([0, 12]);
    // a broken JSON names its field and keeps the keys
    const bad = JSON.parse(m.animationJSON());
    bad.keys[0].theta[2] = null;
    expect(() => m.loadAnimation(JSON.stringify(bad))).toThrow(/keys\[0\]\.theta\[2\]/);
    expect(m.state().timeline.keys.length).toBe(2);
    // CSV: a header and one row per frame
    expect(m.animationCSV().trim().split('\n')).toHaveLength(1 + 13);
  });

  it(`'goals' in-betweens are held to ${MAX_GOAL_FRAMES} frames in all (an IK solve each): more is refused naming keys[i].interp, and the keys stay`, () => {
    const m = new CharacterModel('luxo');
    m.setKey(0);
    m.seek(MAX_GOAL_FRAMES + 24); // 76 s at 24 fps
    m.setKey();
    expect(() => m.setInterp(0, 'goals')).toThrow(
      /keys\[0\]\.interp: the in-betweens after key 1 are by goals, .* 1824 frames, more than 1800/,
    );
    expect(m.state().timeline.keys.map((k) => k.interp)).toEqual(['linear', 'linear']);
    // a segment within the budget is fine
    m.moveKey(1, 240);
    m.setInterp(0, 'goals');
    expect(m.state().timeline.keys[0].interp).toBe('goals');
    // and moving its end key past the budget is refused the same way
    expect(() => m.moveKey(1, MAX_GOAL_FRAMES + 1)).toThrow(/keys\[0\]\.interp/);
    expect(m.state().timeline.keys[1].frame).toBe(240);
  });
});
