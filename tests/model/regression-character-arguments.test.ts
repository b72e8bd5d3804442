/**
 * Regression (issue 20): the character page's calls took any truthy value as "on" (pin('a',
 * 'no') pinned), read strings as numbers ("1" × fps), and accepted seek(1e300). The model's
 * setters now check, as the playground's do: booleans are true or false, numbers are finite
 * numbers within range, and a refused call changes nothing.
 */
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';
import { MAX_ANIMATION_TIME } from '../../src/model/animation/animation.ts';

describe('regression: the character model checks its arguments (issue 20)', () => {
  it.each([
    [
      'pin',
      (m: CharacterModel) => m.pin('head', 'no' as never),
      /on: expected true or false \(got "no"\)/,
    ],
    [
      'pin 1',
      (m: CharacterModel) => m.pin('head', 1 as never),
      /on: expected true or false \(got 1\)/,
    ],
    [
      'setPinsFirst',
      (m: CharacterModel) => m.setPinsFirst('yes' as never),
      /pinsFirst: expected true or false/,
    ],
    [
      'setErrorScaledDamping',
      (m: CharacterModel) => m.setErrorScaledDamping(0 as never),
      /errorScaledDamping: expected true or false/,
    ],
    [
      'setPlaying',
      (m: CharacterModel) => m.setPlaying({} as never),
      /playing: expected true or false/,
    ],
    [
      'seek 1e300',
      (m: CharacterModel) => m.seek(1e300),
      /frame: expected a number from 0 to 14400/,
    ],
    [
      'seek "5"',
      (m: CharacterModel) => m.seek('5' as never),
      /frame: expected a finite number \(got "5"\)/,
    ],
    ['seek −1', (m: CharacterModel) => m.seek(-1), /frame: expected a number from 0/],
  ])('%s is refused with the field named, and nothing changes', (_name, call, message) => {
    const m = new CharacterModel('humanoid');
    const before = JSON.stringify({
      pinned: m.state().effectors.map((e) => e.pinned),
      frame: m.frame,
      status: m.state().status,
    });
    expect(() => call(m)).toThrow(message);
    expect(
      JSON.stringify({
        pinned: m.state().effectors.map((e) => e.pinned),
        frame: m.frame,
        status: m.state().status,
      }),
    ).toBe(before);
  });

  it('the last frame of the format is taken (600 s at 24 fps)', () => {
    const m = new CharacterModel('luxo');
    m.seek(MAX_ANIMATION_TIME * 24);
    expect(m.frame).toBe(14400);
  });
});
