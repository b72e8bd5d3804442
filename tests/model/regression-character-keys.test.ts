/**
 * Regression (issue 20): the character page lost keys silently. Reset dropped every key, and so
 * did choosing another character, with no notice and no undo. Now Reset keeps the keys (it resets
 * the pose, the goals and the pins), and a preset change sets them aside: droppedKeys() says what,
 * undoPresetChange() brings that character back with them, exactly (by their JSON).
 */
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';

function keyed(): CharacterModel {
  const m = new CharacterModel('humanoid');
  m.setKey(0);
  const hand = m.state().effectors.find((e) => e.name === 'left hand')!.position;
  m.setGoal('left hand', [hand[0] + 0.2, hand[1], hand[2] + 0.1]);
  m.settle();
  m.setKey(24);
  return m;
}

describe('regression: the character model keeps its keys (issue 20)', () => {
  it('Reset returns the pose, goals and pins, and keeps the keys', () => {
    const m = keyed();
    const json = m.animationJSON();
    m.pin('right foot', true);
    m.reset();
    expect(m.state().timeline.keys.length).toBe(2);
    expect(m.animationJSON()).toBe(json);
    expect(m.isPinned('right foot')).toBe(false);
    expect(m.droppedKeys()).toBeNull();
  });

  it('another character sets the keys aside; Undo brings them back exactly', () => {
    const m = keyed();
    const json = m.animationJSON();
    const animation = m.animation;
    m.setPreset('luxo');
    expect(m.state().preset).toBe('luxo');
    expect(m.state().timeline.keys.length).toBe(0);
    expect(m.animation).not.toBe(animation);
    expect(m.droppedKeys()).toEqual({ preset: 'humanoid', keys: 2 });
    expect(m.undoPresetChange()).toBe(true);
    expect(m.state().preset).toBe('humanoid');
    expect(m.animationJSON()).toBe(json);
    expect(m.droppedKeys()).toBeNull();
    expect(m.undoPresetChange()).toBe(false);
  });

  it('a preset change with no keys sets nothing aside', () => {
    const m = new CharacterModel('ytree');
    m.setPreset('doubley');
    expect(m.droppedKeys()).toBeNull();
  });
});
