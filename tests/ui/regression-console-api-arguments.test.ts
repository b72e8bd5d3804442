/**
 * Regression (issue 10, item 11): window.ik, the playground's console API, checks every argument
 * of every method. Reported: ik.setGoal(null) threw a TypeError, ik.setGoal("123") moved the goal
 * to (1, 2, 3), ik.replay('xml') returned JSON. Also found: ik.setPreset(null) looked up the preset
 * "null" and its message named setPreset, not the argument; ik.setOrientationGoal('no') turned the
 * orientation goal on (Boolean('no')); ik.loadChainJSON(object) threw a ChainSpecError, not a
 * RangeError; ik.step(10) took one step and ik.setGoal(1, 2, 3) tried the goal 1, silently.
 *
 * Here the API runs on a real IKModel and the page's own goal paths and custom-chain parser, with
 * a host standing in for the rest of the page (no DOM). Each bad call must throw a RangeError whose
 * message starts with the argument's name, and leave ik.state() and the model's state as they were.
 */
import { beforeEach, describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import { ANY_PRESET_KEY_HELP, createChain, presetByKey } from '../../src/solver/index.ts';
import { type ApiHost, installConsoleApi } from '../../src/pages/playground/consoleApi.ts';
import { GoalPaths } from '../../src/pages/playground/goalPath.ts';
import { parseCustomChain } from '../../src/pages/playground/customChain.ts';
import type { Vec3 } from '../../src/solver/types.ts';

type Ik = Record<string, (...a: unknown[]) => unknown> & { model: IKModel };

let model: IKModel;
let ik: Ik;
/** What the host was asked to do (a call that is refused must not reach the page). */
let hostCalls: string[];

function setup(key: string): void {
  const chain = createChain(presetByKey(key).spec);
  model = new IKModel({
    chain,
    chainKey: key,
    goal: key === 'planar2' ? [0.5, 0.5, 0] : [0.3, 0.2, 0.6],
    mode: 'pause',
  });
  hostCalls = [];
  const paths = new GoalPaths(
    model,
    () => {},
    () => {},
  );
  const host: ApiHost = {
    model,
    ready: Promise.resolve(),
    // as the page does (app.ts setChain, loadChain), without the scene
    setPreset: (k) => {
      hostCalls.push(`setPreset ${k}`);
      const c = createChain(presetByKey(k).spec);
      model.setChain(c, k, presetByKey(k).home);
    },
    loadChainJSON: (text) => {
      hostCalls.push('loadChainJSON');
      model.setChain(parseCustomChain(text), 'custom');
    },
    chainJSON: () => '{}',
    setOrientationGoal: (on) => {
      hostCalls.push(`setOrientationGoal ${on}`);
      model.setOrientation(on ? [0, 0, 0, 1] : null);
    },
    stateURL: () => 'http://localhost/?preset=x',
    toScreen: (p: Vec3) => {
      hostCalls.push('toScreen');
      return { x: p[0], y: p[1] };
    },
    gizmo: () => ({ mode: null, axis: null, attached: false }),
    frameStats: () => ({ frames: 0, drawn: 0, solverMsP95: 0, fps: 0, drawnPerSecond: 0 }),
    rendererInfo: () => ({}),
    replay: (format) => {
      hostCalls.push(`replay ${format}`);
      return paths.replay(format).text;
    },
    exportPNG: async () => {
      hostCalls.push('exportPNG');
      return 'data:image/png;base64,';
    },
    embedCode: async () => {
      hostCalls.push('embedCode');
      return '<iframe></iframe>';
    },
    display: () => ({}),
  };
  (globalThis as { window?: unknown }).window = {};
  installConsoleApi(host);
  ik = (globalThis as unknown as { window: { ik: Ik } }).window.ik;
}

/** ik[name](...args) throws a RangeError starting `field: ` and matching `says`; nothing changed. */
function refused(name: string, args: unknown[], field: string, says: RegExp): void {
  const before = JSON.stringify(ik.state()),
    state = model.state(),
    calls = hostCalls.length;
  let err: unknown = null;
  try {
    ik[name](...args);
  } catch (e) {
    err = e;
  }
  const what = `ik.${name}(${args.map((a) => String(a)).join(', ')})`;
  expect(err, `${what} throws`).toBeInstanceOf(RangeError);
  expect(
    (err as Error).message.startsWith(`${field}: `),
    `${what}: "${(err as Error).message}" names ${field}`,
  ).toBe(true);
  expect((err as Error).message, what).toMatch(says);
  expect(JSON.stringify(ik.state()), `${what} leaves ik.state()`).toBe(before);
  expect(model.state(), `${what} publishes nothing`).toBe(state);
  expect(hostCalls.length, `${what} does not reach the page`).toBe(calls);
}

describe('regression: the console API checks every argument (issue 10, item 11)', () => {
  beforeEach(() => setup('planar2'));

  it('the reported three: setGoal(null), setGoal("123"), replay("xml")', () => {
    refused(
      'setGoal',
      [null],
      'goal',
      /expected 2 or 3 numbers in an array or a typed array, each finite \(got null\)/,
    );
    refused('setGoal', ['123'], 'goal', /\(got the string "123"\)/);
    refused('replay', ['xml'], 'format', /^format: expected one of 'csv', 'json' \(got "xml"\)$/);
    // and the good ones
    expect(JSON.parse(ik.replay() as string)).toBeInstanceOf(Array);
    expect(ik.replay('csv')).toMatch(/^[a-z]/i);
    ik.setGoal([0.4, 0.6]);
    expect(ik.state()).toMatchObject({ goal: [0.4, 0.6, 0] });
  });

  it('setGoal, setTheta, toScreen: arrays of the right length, finite, not subnormal, within range', () => {
    refused('setGoal', [{ 0: 1, 1: 2, 2: 3, length: 3 }], 'goal', /in an array or a typed array/);
    refused('setGoal', [[1, 2, 3, 4]], 'goal', /got 4 entries/);
    refused('setGoal', [[NaN, 0, 0]], 'goal[0]', /finite number \(got NaN\)/);
    refused('setGoal', [[1e-320, 0.5]], 'goal[0]', /subnormal/);
    refused('setGoal', [[1e300, 0, 0]], 'goal[0]', /within ±/);
    refused(
      'setGoal',
      [0.5, 0.5, 0],
      'ik.setGoal',
      /^ik.setGoal: takes one argument, goal \(got 3\)$/,
    );
    refused('setTheta', [null], 'theta', /expected 2 numbers/);
    refused('setTheta', ['00'], 'theta', /the string "00"/);
    refused('setTheta', [[0]], 'theta', /got 1 entry/);
    refused('setTheta', [[0, NaN]], 'theta[1]', /finite/);
    refused('setTheta', [[1e-320, 0]], 'theta[0]', /subnormal/);
    refused('setTheta', [[1e300, 0]], 'theta[0]', /within ±1000/);
    refused('toScreen', [null], 'point', /expected 3 numbers/);
    refused('toScreen', [[0, 0]], 'point', /got 2 entries/);
    expect(ik.toScreen([1, 2, 3])).toEqual({ x: 1, y: 2 });
  });

  it('numbers and names: setLambda, setMethod, setMode, setSafeguards, setCompare', () => {
    refused('setLambda', [NaN], 'lambda', /got NaN/);
    refused('setLambda', ['0.1'], 'lambda', /finite number \(got "0.1"\)/);
    refused('setLambda', [1e-320], 'lambda', /subnormal/);
    refused('setLambda', [1e300], 'lambda', /from 0 to/);
    refused('setLambda', [], 'lambda', /got undefined/);
    refused('setMethod', ['newton'], 'method', /one of dls, pinv, sdls, transpose/);
    refused('setMode', ['run'], 'mode', /one of live, step, pause/);
    refused('setMode', [], 'mode', /got undefined/);
    refused('setSafeguards', [null], 'safeguards', /an array of names/);
    refused('setSafeguards', ['trust-region'], 'safeguards', /an array of names/);
    refused('setSafeguards', [['trust-regoin']], 'safeguards', /"trust-regoin" is not one of/);
    refused(
      'setCompare',
      ['yes'],
      'compare',
      /^compare: expected true, false or one of off, auto, dls, pinv, sdls, transpose, ccd \(got "yes"\)$/,
    );
    refused('setCompare', [1], 'compare', /got 1/);
    refused('setCompare', [], 'compare', /got undefined/);
    ik.setCompare(true);
    expect(ik.state()).toMatchObject({ compare: 'auto', ghostMethod: 'pinv' });
    ik.setCompare('sdls');
    expect(ik.state()).toMatchObject({ compare: 'sdls' });
    ik.setCompare(false);
    expect(ik.state()).toMatchObject({ compare: 'off', ghostMethod: null });
  });

  it("the page's own: setPreset, setOrientationGoal, loadChainJSON, replay", () => {
    const keys = ANY_PRESET_KEY_HELP.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
    refused(
      'setPreset',
      [null],
      'preset',
      new RegExp(`^preset: expected ${keys}, or 'custom' \\(got null\\)$`),
    );
    refused('setPreset', ['snake-500'], 'preset', /got "snake-500"/);
    refused('setPreset', [7], 'preset', /got 7/);
    refused(
      'setOrientationGoal',
      ['no'],
      'orientationGoal',
      /^orientationGoal: expected true or false \(got "no"\)$/,
    );
    refused('setOrientationGoal', [1], 'orientationGoal', /got 1/);
    refused('setOrientationGoal', [true], 'orientationGoal', /spatial chains, and .* is planar/);
    refused(
      'loadChainJSON',
      [{ joints: [] }],
      'text',
      /^text: expected ChainSpec JSON as a string \(got \{"joints":\[\]\}; pass JSON.stringify\(spec\) for an object\)$/,
    );
    refused('loadChainJSON', [undefined], 'text', /got undefined/);
    // not reached for a non-string; a bad spec reaches the parser, and comes back a RangeError naming the field
    const before = model.state();
    let err: unknown = null;
    try {
      ik.loadChainJSON('{"joints": "x"}');
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(RangeError);
    expect((err as Error).message).toMatch(/^text: joints must be an array/);
    expect((err as Error).cause).toBeDefined();
    expect(model.state()).toBe(before);
    refused('replay', [null], 'format', /got null/);
    refused('replay', ['CSV'], 'format', /got "CSV"/);
    refused('replay', ['csv', 'json'], 'ik.replay', /takes one argument, format \(got 2\)/);
    // the good ones reach the page
    ik.setPreset('snake-5');
    expect(ik.state()).toMatchObject({ preset: 'snake-5' });
  });

  it('methods that take no arguments refuse them, rather than ignore them', () => {
    for (const name of [
      'step',
      'solve',
      'state',
      'display',
      'theta',
      'goal',
      'endEffector',
      'diagnostics',
      'compareState',
      'gizmo',
      'stateURL',
      'frameStats',
      'rendererInfo',
      'chainJSON',
      'exportPNG',
      'embedCode',
    ]) {
      refused(
        name,
        [10],
        `ik.${name}`,
        new RegExp(`^ik\\.${name}: takes no arguments \\(got 1\\)$`),
      );
    }
    const version = () => (ik.state() as { version: number }).version;
    const n = version();
    expect(ik.step()).toMatchObject({ iteration: 1 });
    expect(version()).toBeGreaterThan(n);
    expect(ik.solve()).toMatchObject({ status: 'converged' });
  });

  it('a spatial chain: 3 numbers for a goal, 7 joint values, a boolean orientation goal', () => {
    setup('arm7');
    refused('setGoal', [[0.3, 0.2]], 'goal', /expected 3 numbers.*\(got 2 entries\)/);
    refused('setTheta', [[0, 0]], 'theta', /expected 7 numbers/);
    refused('setOrientationGoal', ['yes'], 'orientationGoal', /true or false/);
    ik.setOrientationGoal(true);
    expect(model.state().orientation).toEqual([0, 0, 0, 1]);
  });
});
