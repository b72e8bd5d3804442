/**
 * Regression (issue 10, item 11): the model's other setters check what they are given, so that
 * both pages (the playground's console, a lesson figure) share the checks. Before:
 * - setSafeguards(null) threw a TypeError ("not iterable"), and setSafeguards('trust-region')
 *   was split into letters before it was checked;
 * - setLambda(1e-320) was taken (a subnormal λ; the range 0 … 10·s let it through);
 * - step(NaN) took no step and step('5') took five, silently; step(-1) none;
 * - setSafeguard(name, 'no') turned the safeguard on ('no' is truthy);
 * - subscribe(5) was accepted, and every later change threw inside publish();
 * - setChain(null) threw a TypeError from deep inside.
 * Each now throws a SettingError (a RangeError) naming the field, and nothing changes.
 */
import { describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import {
  MIN_NORMAL,
  SettingError,
  checkBoolean,
  checkNumber,
  checkPresetKey,
} from '../../src/model/options.ts';
import { createChain, presets } from '../../src/solver/index.ts';

const model = () =>
  new IKModel({
    chain: createChain(presets.planar2().spec),
    chainKey: 'planar2',
    goal: [0.5, 0.5, 0],
  });

function refused(m: IKModel, f: () => unknown, field: string, says: RegExp): void {
  const before = m.state();
  let err: unknown = null;
  try {
    f();
  } catch (e) {
    err = e;
  }
  expect(err, `throws for ${field}`).toBeInstanceOf(SettingError);
  expect(err).toBeInstanceOf(RangeError);
  expect((err as Error).message.startsWith(`${field}: `), (err as Error).message).toBe(true);
  expect((err as Error).message).toMatch(says);
  expect(m.state(), 'nothing was published').toBe(before);
}

describe('regression: settings given to the model (issue 10, item 11)', () => {
  it('safeguards: an array of names; null and a string are refused by name (null threw a TypeError)', () => {
    const m = model();
    refused(
      m,
      () => m.setSafeguards(null as never),
      'safeguards',
      /expected an array of names from trust-region, .* \(got null\)/,
    );
    refused(
      m,
      () => m.setSafeguards('trust-region' as never),
      'safeguards',
      /expected an array .* \(got "trust-region"\)/,
    );
    refused(
      m,
      () => m.setSafeguards(new Set(['restarts']) as never),
      'safeguards',
      /expected an array/,
    );
    refused(
      m,
      () => m.setSafeguards(['trust-regoin' as never]),
      'safeguards',
      /"trust-regoin" is not one of/,
    );
    refused(m, () => m.setSafeguard('nope' as never, true), 'safeguard', /"nope" is not one of/);
    refused(
      m,
      () => m.setSafeguard('restarts', 'no' as never),
      'on',
      /expected true or false \(got "no"\)/,
    );
    m.setSafeguards(['restarts', 'trust-region']);
    expect(m.state().safeguards).toEqual(['trust-region', 'restarts']);
  });

  it('numbers with a range: strings, NaN, ±∞, subnormals and absurd values are refused by name', () => {
    const m = model();
    refused(
      m,
      () => m.setLambda('0.1' as never),
      'lambda',
      /expected a finite number \(got "0.1"\)/,
    );
    refused(m, () => m.setLambda(NaN), 'lambda', /got NaN/);
    refused(m, () => m.setLambda(Infinity), 'lambda', /got Infinity/);
    refused(
      m,
      () => m.setLambda(1e-320),
      'lambda',
      /expected 0 or a normal double, of magnitude at least 2\^-1022 = 2.2250738585072014e-308 \(got 1e-320, a subnormal\)/,
    );
    refused(m, () => m.setLambda(1e300), 'lambda', /expected a number from 0 to/);
    refused(m, () => m.setLambda(-1e-320), 'lambda', /from 0 to/);
    refused(m, () => m.setMaxStep(1e-320), 'maxStep', /from/);
    refused(m, () => m.setMaxStep(1e300), 'maxStep', /from/);
    refused(m, () => m.setTolerance(1e-320), 'tolerance', /from/);
    refused(m, () => m.setTolerance(new Number(1e-3) as never), 'tolerance', /finite number/);
    m.setLambda(0);
    m.setLambda(MIN_NORMAL);
    expect(m.state().lambda).toBe(MIN_NORMAL);
    expect(() => checkNumber(-0, 'x', -1, 1)).not.toThrow();
  });

  it('names: method, mode, compare, preset keys', () => {
    const m = model();
    refused(
      m,
      () => m.setMethod('newton' as never),
      'method',
      /one of dls, pinv, sdls, transpose, ccd \(got "newton"\)/,
    );
    refused(m, () => m.setMode(null as never), 'mode', /one of live, step, pause \(got null\)/);
    refused(m, () => m.setCompare(true as never), 'compare', /one of off, auto/);
    expect(checkPresetKey('snake-20')).toBe('snake-20');
    expect(checkPresetKey('custom')).toBe('custom');
    expect(() => checkPresetKey('snake-500')).toThrow(
      /^preset: expected one of ytree, doubley, humanoid, luxo, planar2, .*snake-N with N from 2 to 100, or 'custom' \(got "snake-500"\)$/,
    );
    expect(() => checkPresetKey(null)).toThrow(/^preset: .*\(got null\)$/);
    expect(() => checkBoolean(1, 'on')).toThrow(/^on: expected true or false \(got 1\)$/);
  });

  it('step(count, budgetMs, now): a whole count, a budget ≥ 0, a clock function (NaN took no step, "5" five)', () => {
    const m = model();
    refused(m, () => m.step(NaN), 'count', /whole number of iterations, 0 or more \(got NaN\)/);
    refused(m, () => m.step('5' as never), 'count', /got "5"/);
    refused(m, () => m.step(-1), 'count', /got -1/);
    refused(m, () => m.step(1.5), 'count', /got 1.5/);
    refused(m, () => m.step(Infinity), 'count', /got Infinity/);
    refused(m, () => m.step(1, NaN), 'budgetMs', /milliseconds/);
    refused(m, () => m.step(1, -1), 'budgetMs', /milliseconds/);
    refused(m, () => m.step(1, 4, 'now' as never), 'now', /expected a function/);
    expect(m.step(0)).toBe(0);
    expect(m.step(3)).toBe(3);
    expect(m.step(2, Infinity)).toBe(2);
  });

  it('listeners must be functions (a number was kept, and threw at every later change); chains must be Chains', () => {
    const m = model();
    refused(m, () => m.subscribe(5 as never), 'listener', /expected a function \(got 5\)/);
    refused(m, () => m.subscribeIterations(null as never), 'listener', /expected a function/);
    m.setLambda(0.1);
    refused(
      m,
      () => m.setChain(null as never, 'planar2'),
      'chain',
      /expected a Chain from createChain \(got null\)/,
    );
    refused(
      m,
      () => m.setChain(presets.planar3().spec as never, 'planar3'),
      'chain',
      /expected a Chain/,
    );
    refused(
      m,
      () => m.setChain(createChain(presets.planar3().spec), 7 as never),
      'chainKey',
      /got 7/,
    );
    expect(m.chain.n).toBe(2);
    expect(() => new IKModel({ chain: {} as never, chainKey: 'x' })).toThrow(/^chain: /);
  });
});
