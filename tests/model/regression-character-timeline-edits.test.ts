/**
 * Regressions (review of issue 12's timeline): deleting keys while playing threw in the page's
 * frame loop (playTo read a key that was gone) and stopped it; editing keys left the pose of the
 * old animation on screen; setFps with the rate already set scaled the playhead by 0.8.
 */
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';
import { sampleAnimation } from '../../src/model/animation/animation.ts';

function twoKeys(): CharacterModel {
  const m = new CharacterModel('luxo');
  m.setKey(0);
  const foot = m.state().effectors.find((e) => e.name === 'foot')!.position;
  m.seek(12);
  m.setGoal('foot', [foot[0] + 0.2, foot[1], foot[2] + 0.2]);
  m.settle();
  m.setKey();
  return m;
}

describe('regression: timeline edits', () => {
  it('deleting keys while playing stops playback, and playTo then does nothing (no throw)', () => {
    const m = twoKeys();
    m.seek(0);
    m.setPlaying(true);
    expect(m.isPlaying).toBe(true);
    m.deleteKey(1);
    expect(m.isPlaying).toBe(false);
    m.deleteKey(0);
    expect(() => m.playTo(5)).not.toThrow();
    expect(m.state().timeline.keys).toEqual([]);
  });

  it('a key moved while the pose shown is the animation’s: the pose becomes the new animation’s at the playhead', () => {
    const m = twoKeys();
    m.seek(6);
    m.moveKey(1, 6); // the second key onto the playhead
    const s = m.state();
    const keys = JSON.parse(m.animationJSON()).keys;
    const ref = sampleAnimation(s.chain, { fps: 24, keys });
    // frame 6 is now the moved key itself
    for (let j = 0; j < s.chain.n; j++)
      expect(s.theta[j]).toBeCloseTo(ref.thetas[6 * ref.n + j], 12);
    expect(s.timeline.keyAtPlayhead).toBe(1);
  });

  it('setFps: the playhead keeps its time; the same rate again changes nothing', () => {
    const m = twoKeys();
    m.seek(12);
    m.setFps(24);
    expect(m.frame).toBe(12);
    m.setFps(30);
    expect(m.frame).toBe(15);
    expect(m.state().timeline.keys.map((k) => k.frame)).toEqual([0, 15]);
  });
});
