/**
 * Regression (issue 20): with the serial presets on the character page, a goal can be out of
 * reach for a reason the tree sentence did not know: inside a serial chain's least reach, or off
 * a planar chain's plane. The status said "farther from the first joint of its path than the
 * lengths along the path add up to" for every unreachable goal; now each test has its own words
 * (MultiRecord.reach, task.ts outOfReach). Golden values: planar2's reach bounds from its
 * lengths 1.0 and 0.7 (least reach 0.3 at the anchor (0, 0, 0)); planar3's outer reach 2.3.
 * Since the character page runs the one IK model (IKModel), a goal given off a planar chain's
 * plane is put in the plane, as on the playground, so no goal there is off the plane.
 */
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';
import { describeTreeStatus } from '../../src/model/describeTree.ts';

function unreachable(preset: 'planar2' | 'planar3', goal: number[]) {
  const m = new CharacterModel(preset);
  m.setGoal('tool', goal);
  m.settle();
  const s = m.state();
  return { s, text: describeTreeStatus(s) };
}

describe('regression: the character page says why a serial chain’s goal is out of reach (issue 20)', () => {
  it.each([
    ['planar2', [0.1, 0.1, 0], 'inside-reach', 'nearer the first joint than the chain can fold to'],
    ['planar3', [3, 0, 0], 'beyond-reach', 'farther from the first joint of its path'],
  ] as const)('%s, goal %j: %s', (preset, goal, kind, words) => {
    const { s, text } = unreachable(preset, [...goal]);
    expect(s.record.status).toBe('unreachable');
    expect(s.effectors[0].reach).toBe(kind);
    expect(s.effectors[0].beyondReach).toBe(true);
    expect(text.code).toBe('unreachable');
    expect(text.sentence).toContain(`the goal of tool is ${words}`);
    for (const other of [
      'off the plane',
      'nearer the first joint',
      'farther from the first joint',
    ].filter((w) => !words.startsWith(w)))
      expect(text.sentence).not.toContain(other);
  });

  it('planar3, a goal given off the plane is put in the plane (z = 0), as on the playground, and reached', () => {
    const { s, text } = unreachable('planar3', [0.5, 0.5, 0.3]);
    expect(s.effectors[0].goal).toEqual([0.5, 0.5, 0]);
    expect(s.effectors[0].reach).toBe('no');
    expect(s.record.status).toBe('converged');
    expect(text.sentence).not.toContain('off the plane');
  });

  it('a tree’s goal beyond its path’s lengths keeps its sentence', () => {
    const m = new CharacterModel('ytree');
    m.setGoal('left tip', [40, 0, 0]);
    m.settle();
    const s = m.state();
    expect(s.record.status).toBe('unreachable');
    expect(s.effectors.find((e) => e.name === 'left tip')!.reach).toBe('beyond-reach');
    expect(describeTreeStatus(s).sentence).toContain(
      'the goal of left tip is farther from the first joint of its path than the lengths along the path add up to',
    );
  });
});
