/**
 * Regression (issue 20: every link a page makes reopens what it was made from): the character
 * page's Copy link carried the preset and the keys only, so a shared pose (goals dragged,
 * effectors pinned, pins first on) opened at the home pose. The model now writes the pose as a
 * link value (poseLink) and reads it back (loadPoseLink): θ bit for bit, every goal, the pins
 * (a pinned goal's orientation included), the two toggles and the playhead. A tampered value is
 * refused whole, naming the part, and the pose shown stays.
 */
import { describe, expect, it } from 'vitest';
import { CharacterModel, POSE_PARAM } from '../../src/model/characterModel.ts';
import { TREE_PRESETS, createChain } from '../../src/solver/index.ts';

/** The humanoid's first joint with a finite upper limit (the floating root's are unlimited). */
const LIMITED = (() => {
  const c = createChain(TREE_PRESETS.humanoid().spec);
  return Array.from(c.upper).findIndex((u) => Number.isFinite(u));
})();

/** A posed model: goals dragged, one effector pinned, pins first, some steps taken. */
function posed(preset: 'humanoid' | 'luxo' | 'arm7'): CharacterModel {
  const m = new CharacterModel(preset);
  const s = m.state();
  const e = s.effectors[s.effectors.length - 1];
  m.setGoal(e.name, [e.position[0] + 0.1, e.position[1] - 0.05, e.position[2] + 0.07]);
  if (s.effectors.length > 1) {
    m.pin(s.effectors[0].name, true);
    m.setPinsFirst(true);
  }
  m.setErrorScaledDamping(true);
  m.stepFrame(7);
  return m;
}

function snapshot(m: CharacterModel) {
  const s = m.state();
  return {
    theta: Array.from(s.theta),
    goals: s.effectors.map((e) => [...e.goal]),
    pinned: s.effectors.map((e) => e.pinned),
    pinsFirst: s.pinsFirst,
    safeguards: [...s.safeguards],
    frame: s.timeline.frame,
  };
}

describe('regression: the character page’s link reopens its pose (issue 20)', () => {
  it.each(['humanoid', 'luxo', 'arm7'] as const)(
    '%s: poseLink → loadPoseLink gives the same θ bit for bit, goals, pins, toggles and playhead',
    (preset) => {
      const a = posed(preset);
      const link = a.poseLink();
      const b = new CharacterModel(preset);
      b.loadPoseLink(link);
      expect(snapshot(b)).toEqual(snapshot(a));
      // and the solve goes on from there alike: the next steps agree bit for bit
      a.stepFrame(5);
      b.stepFrame(5);
      expect(Array.from(b.state().theta)).toEqual(Array.from(a.state().theta));
      console.log(`${preset}: pose link ${link.length} characters`);
    },
  );

  it.each([
    ['not a pose', 'hello', /pose: not a pose of this page/],
    ['a θ too short', (l: string) => l.replace(/~[^~]*~/, '~0,0~'), /pose: θ has 2 values/],
    [
      'a θ beyond a limit',
      (l: string) =>
        l
          .split('~')
          .map((p, i) =>
            i === 1
              ? p
                  .split(',')
                  .map((x, j) => (j === LIMITED ? '99' : x))
                  .join(',')
              : p,
          )
          .join('~'),
      new RegExp(`pose: θ\\[${LIMITED}\\] = 99 is outside the limits`),
    ],
    [
      'a goal not a number',
      (l: string) => l.replace(/~([^~]*~)([^,~]*)/, '~$1abc'),
      /pose: goal of "[^"]+"\[0\] is not a finite number/,
    ],
    [
      'a pin out of range',
      (l: string) =>
        l
          .split('~')
          .map((p, i) => (i === 3 ? '9' : p))
          .join('~'),
      /pose: pins: "9" is not an effector/,
    ],
    [
      'bad flags',
      (l: string) =>
        l
          .split('~')
          .map((p, i) => (i === 4 ? '12' : p))
          .join('~'),
      /pose: flags must be two digits/,
    ],
    [
      'a far goal',
      (l: string) =>
        l
          .split('~')
          .map((p, i) => (i === 2 ? p.replace(/^[^,]*/, '1e200') : p))
          .join('~'),
      /goal of/,
    ],
    [
      'a negative frame',
      (l: string) =>
        l
          .split('~')
          .map((p, i) => (i === 5 ? '-3' : p))
          .join('~'),
      /pose: frame must be a whole number/,
    ],
    [
      // within the solver's range, which the link's reader checks, but beyond the model's own
      // bound (10³ × the reach): the model refuses it, and it is checked before anything changes
      'a goal beyond the model’s bound, and a new playhead',
      (l: string) => {
        const p = l.split('~');
        const goals = p[2].split('_');
        goals[1] = ['1e5', ...goals[1].split(',').slice(1)].join(',');
        p[2] = goals.join('_');
        p[5] = '3';
        return p.join('~');
      },
      /goals\.[a-z ]+\.position\[0\]: expected a coordinate within/,
    ],
  ])('%s: refused naming the part, the pose shown kept', (_, make, message) => {
    const m = posed('humanoid');
    const before = snapshot(m);
    const value = typeof make === 'string' ? make : make(m.poseLink());
    expect(() => m.loadPoseLink(value)).toThrow(message);
    expect(snapshot(m)).toEqual(before);
    expect(POSE_PARAM).toBe('pose');
  });
});
