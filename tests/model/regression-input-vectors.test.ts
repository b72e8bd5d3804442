/**
 * Regression (issue 10, item 11): the model's vectors (goal, θ, orientation) are checked as the
 * page's console passes them. Before, anything with a numeric `length` was read as a vector (an
 * object { 0: 1, 1: 2, 2: 3, length: 3 } moved the goal to (1, 2, 3)), a planar chain's wrong
 * length was reported as "expected 3 numbers" though 2 are accepted, and subnormal values
 * (1e-320) were taken. Now: an Array or a typed array only, of the lengths the field takes, every
 * entry a finite, normal (or zero) number; a SettingError (a RangeError) names the field or the
 * entry, and the state is the same object as before (nothing was published).
 */
import { describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import { MIN_NORMAL, SettingError, checkVector } from '../../src/model/options.ts';
import { createChain, presets } from '../../src/solver/index.ts';

const planar = () =>
  new IKModel({
    chain: createChain(presets.planar2().spec),
    chainKey: 'planar2',
    goal: [0.5, 0.5, 0],
  });
const spatial = () =>
  new IKModel({ chain: createChain(presets.arm7().spec), chainKey: 'arm7', goal: [0.3, 0.2, 0.6] });

/** `f` throws a SettingError for `field` whose message matches `says`, and the model's state is untouched. */
function refused(m: IKModel, f: () => void, field: string, says: RegExp): void {
  const before = m.state();
  let err: unknown = null;
  try {
    f();
  } catch (e) {
    err = e;
  }
  expect(err, `throws for ${field}`).toBeInstanceOf(SettingError);
  expect(err).toBeInstanceOf(RangeError);
  expect((err as SettingError).field).toBe(field);
  expect((err as Error).message.startsWith(`${field}: `)).toBe(true);
  expect((err as Error).message).toMatch(says);
  expect(m.state(), 'nothing was published').toBe(before);
}

describe('regression: vectors given to the model (issue 10, item 11)', () => {
  it('a goal is an Array or a typed array: null, strings, numbers and array-likes are refused by name', () => {
    const m = planar();
    refused(
      m,
      () => m.setGoal(null as never),
      'goal',
      /expected 2 or 3 numbers in an array or a typed array, each finite \(got null\)/,
    );
    refused(m, () => m.setGoal(undefined as never), 'goal', /got undefined/);
    refused(m, () => m.setGoal('123' as never), 'goal', /got the string "123"/);
    refused(m, () => m.setGoal('12' as never), 'goal', /got the string "12"/);
    refused(m, () => m.setGoal(7 as never), 'goal', /got 7/);
    // was accepted: an object with a length moved the goal to (1, 2, 0)
    refused(
      m,
      () => m.setGoal({ 0: 1, 1: 2, 2: 3, length: 3 } as never),
      'goal',
      /in an array or a typed array/,
    );
    refused(
      m,
      () => m.setGoal(new DataView(new ArrayBuffer(24)) as never),
      'goal',
      /in an array or a typed array/,
    );
  });

  it('lengths: 2 or 3 for a planar chain, 3 for a spatial one, with the count given', () => {
    const p = planar();
    refused(p, () => p.setGoal([]), 'goal', /expected 2 or 3 numbers.*\(got 0 entries\)/);
    refused(p, () => p.setGoal([1]), 'goal', /\(got 1 entry\)/);
    refused(p, () => p.setGoal([1, 2, 3, 4]), 'goal', /expected 2 or 3 numbers.*\(got 4 entries\)/);
    const s = spatial();
    refused(s, () => s.setGoal([0.3, 0.2]), 'goal', /expected 3 numbers.*\(got 2 entries\)/);
    refused(s, () => s.setTheta([0, 0, 0]), 'theta', /expected 7 numbers.*\(got 3 entries\)/);
    refused(s, () => s.setOrientation([0, 0, 1]), 'orientation', /expected 4 numbers/);
  });

  it('entries: finite numbers, not strings, holes, bigints or subnormals; the entry is named', () => {
    const m = planar();
    refused(m, () => m.setGoal([NaN, 0.5, 0]), 'goal[0]', /expected a finite number \(got NaN\)/);
    refused(m, () => m.setGoal(new Float64Array([0.5, Infinity])), 'goal[1]', /finite/);
    refused(m, () => m.setGoal([0.5, '0.5'] as never), 'goal[1]', /got "0.5"/);
    // eslint-disable-next-line no-sparse-arrays
    refused(m, () => m.setGoal([0.5, , 0] as never), 'goal[1]', /got undefined/);
    refused(m, () => m.setGoal(new BigInt64Array(2) as never), 'goal[0]', /finite number/);
    refused(
      m,
      () => m.setGoal([1e-320, 0.5, 0]),
      'goal[0]',
      /0 or a normal double.*\(got 1e-320, a subnormal\)/,
    );
    refused(m, () => m.setGoal([0.5, -5e-324]), 'goal[1]', /subnormal/);
    refused(m, () => m.setTheta([0, 1e-310]), 'theta[1]', /subnormal/);
    refused(m, () => m.setTheta('00' as never), 'theta', /the string "00"/);
    refused(m, () => m.setStart([0, NaN]), 'theta[1]', /finite/);
  });

  it('ranges still hold: absurd coordinates and joint values are refused', () => {
    const m = planar();
    refused(m, () => m.setGoal([1e300, 0, 0]), 'goal[0]', /within ±/);
    refused(m, () => m.setTheta([1e300, 0]), 'theta[0]', /within ±1000/);
    const s = spatial();
    refused(s, () => s.setOrientation([1e-320, 0, 0, 1]), 'orientation[0]', /subnormal/);
    refused(s, () => s.setOrientation([0, 0, 0, 0]), 'orientation', /non-zero quaternion/);
  });

  it('good vectors are taken: arrays and typed arrays, zeros, and the smallest normal double', () => {
    const p = planar();
    p.setGoal([0.5, 0.6]);
    expect(Array.from(p.state().goal!)).toEqual([0.5, 0.6, 0]);
    p.setGoal(new Float32Array([0.25, 0.5, 0]));
    expect(Array.from(p.state().goal!)).toEqual([0.25, 0.5, 0]);
    p.setTheta(new Float64Array([0, -0]));
    p.setTheta([MIN_NORMAL, 0]);
    expect(p.state().theta[0]).toBe(MIN_NORMAL);
    expect(checkVector([0, -MIN_NORMAL, 1e300], [3], 'v')).toEqual([0, -MIN_NORMAL, 1e300]);
  });
});
