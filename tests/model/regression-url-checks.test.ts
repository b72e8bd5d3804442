/**
 * Regression (issue 10, item 11): the URL checks what the JSON box and the model check.
 * - chain= went through its own path: a 4,000-character cap and no more, while the box applied
 *   parseCustomChain's checks (the length check among them). Both now go through the one function
 *   parseCustomChain (src/model/customChain.ts), and the URL's notice carries its very message;
 * - denormal (subnormal) and absurd numbers were taken: ?lambda=1e-320 became λ, ?goal=1e-320,…
 *   and ?theta=… held subnormals, ?theta=5000,… (the URL allowed ±10⁴, the model ±10³) and a goal
 *   past the model’s bound for the chain (?goal=5000,0,0 on planar2) made the page’s model throw
 *   as it started. Each numeric parameter (lambda, maxstep, theta, goal, orient, links) now refuses
 *   them with a notice naming the parameter and its range, and the default is used; a state read
 *   from any URL always starts the model.
 */
import { describe, expect, it } from 'vitest';
import { readLink } from '../../src/model/link.ts';
import { MAX_CHAIN_TEXT, parseCustomChain } from '../../src/model/customChain.ts';
import { parseCustomChain as boxCheck } from '../../src/pages/playground/customChain.ts';
import { IKModel } from '../../src/model/ikModel.ts';
import { PLAYGROUND_MAX_STEP } from '../../src/model/options.ts';
import {
  DEFAULT_STATE,
  MIN_NORMAL,
  type PlaygroundState,
  parseState,
} from '../../src/model/urlState.ts';
import { inPlane } from '../../src/solver/index.ts';
import { FIXED_PRESETS, presetByKey } from '../../src/solver/presets.ts';
import { maxGoalCoordinate } from '../../src/model/ikModel.ts';

const q = (params: Record<string, string>) => `?${new URLSearchParams(params)}`;

/** The model as app.ts builds it from a read link (the page must never throw here). */
function startModel(r: Awaited<ReturnType<typeof readLink>>): IKModel {
  const s = r.state,
    chain = r.chain;
  const home = r.custom ? new Array(chain.n).fill(0.3) : presetByKey(s.preset).home;
  return new IKModel({
    chain,
    chainKey: r.custom ? 'custom' : s.preset,
    theta: chain.clampToLimits(Float64Array.from(s.theta ?? home)),
    goal: s.goal ? inPlane(chain, s.goal) : null,
    method: s.method,
    ...(s.lambda !== null ? { lambda: Math.min(s.lambda, 10 * chain.scale) } : {}),
    maxStep: (s.maxStep ?? PLAYGROUND_MAX_STEP) * chain.scale,
    orientation: s.orient && !chain.planar ? s.orient : null,
    safeguards: s.safeguards,
    compare: s.compare,
    mode: s.mode,
  });
}

describe('regression: URL checks as the box and the model check (issue 10, item 11)', () => {
  it('the box and the URL use one function; the URL’s notice is its message', async () => {
    expect(boxCheck).toBe(parseCustomChain);
    const bad = [
      JSON.stringify({ joints: [{ axis: [0, 0, 1] }, { axis: [0, 1, 0] }] }), // no length: the box's own check
      JSON.stringify({ joints: [{ axis: [0, 0, 0] }] }),
      JSON.stringify({ joints: [] }),
      '{"joints": [',
      JSON.stringify({
        joints: [{ axis: [0, 0, 1], origin: { xyz: [1e8, 0, 0] } }],
        tool: { xyz: [1, 0, 0] },
      }),
    ];
    for (const text of bad) {
      let message = '';
      try {
        parseCustomChain(text);
      } catch (e) {
        message = (e as Error).message;
      }
      expect(message, text).not.toBe('');
      const r = await readLink(q({ chain: text, preset: 'arm7' }));
      expect(r.notices, text).toEqual([
        `Ignored the URL parameter “chain”: ${message}. Using the preset.`,
      ]);
      expect(r.custom).toBeNull();
      expect(r.state.chain).toBeNull();
      expect(r.chain.n, 'the preset’s chain').toBe(7);
    }
    expect(
      (
        await readLink(
          q({ chain: JSON.stringify({ joints: [{ axis: [0, 0, 1] }], tool: { xyz: [1, 0, 0] } }) }),
        )
      ).custom?.n,
    ).toBe(1);
  });

  it('the chain text’s length is checked before JSON.parse, in the box as in a link', () => {
    expect(() => parseCustomChain(' '.repeat(MAX_CHAIN_TEXT + 1))).toThrow(
      `at most ${MAX_CHAIN_TEXT} are read`,
    );
    expect(() =>
      parseCustomChain(
        `${' '.repeat(MAX_CHAIN_TEXT - 60)}{"joints":[{"axis":[0,0,1]}],"tool":{"xyz":[1,0,0]}}`,
      ),
    ).not.toThrow();
  });

  // every numeric parameter: a subnormal, then absurd values; each named with its range (on arm7,
  // whose scale and reach are about 1: λ ≤ 10 × its scale, goals within 10³ × its reach)
  const L = /0 or a number from 1e-12 to 1e8\. Using the default\.$/;
  const refused: [name: string, value: string, range: RegExp][] = [
    ['lambda', '1e-320', L],
    ['lambda', `${MIN_NORMAL / 2}`, L],
    ['lambda', '1e-13', L],
    ['lambda', '1e9', L],
    [
      'lambda',
      '1e5',
      /\(100000\): expected 0 or a number from 1e-12 to [\d.]+ \(10 × the scale of .+\)\. Using the default\.$/,
    ],
    ['maxstep', '1e-320', /from 0\.001 to 1\. Using the default\.$/],
    ['maxstep', '1e-4', /from 0\.001 to 1\. Using the default\.$/],
    ['maxstep', '2', /from 0\.001 to 1\. Using the default\.$/],
    ['goal', '1e-320,0,0', /each 0 or of magnitude from 2\.2e-308 to 1e10\. Using the default\.$/],
    ['goal', '1e11,0,0', /each 0 or of magnitude from 2\.2e-308 to 1e10\. Using the default\.$/],
    [
      'goal',
      '1e5,0,0',
      /\(100000,0,0\): expected coordinates within ±[\d.]+ for .+\. Using the default goal\.$/,
    ],
    [
      'theta',
      '0.1,5e-324,0.2,0,0,0,0',
      /each 0 or of magnitude from 2\.2e-308 to 1000\. Using the default\.$/,
    ],
    [
      'theta',
      '5000,0,0,0,0,0,0',
      /each 0 or of magnitude from 2\.2e-308 to 1000\. Using the default\.$/,
    ],
    [
      'orient',
      '1e-320,0,0,1',
      /norm above 1e-6, each 0 or of magnitude from 2\.2e-308 to 1000\. Using the default\.$/,
    ],
    [
      'orient',
      '1e9,0,0,1',
      /norm above 1e-6, each 0 or of magnitude from 2\.2e-308 to 1000\. Using the default\.$/,
    ],
    ['orient', '1e-7,0,0,0', /norm above 1e-6/],
    ['links', '1e-320', /whole number of snake links from 2 to 100\. Using the default\.$/],
  ];
  for (const [name, value, range] of refused) {
    it(`?${name}=${value} is refused with a notice naming “${name}” and its range; the default is used`, async () => {
      const params: Record<string, string> =
        name === 'links' ? { preset: 'snake', links: value } : { preset: 'arm7', [name]: value };
      const r = await readLink(q(params));
      expect(r.notices).toHaveLength(1);
      expect(r.notices[0]).toContain(`“${name}”`);
      expect(r.notices[0]).toMatch(range);
      const key =
        ({ maxstep: 'maxStep', links: 'preset' } as Record<string, keyof PlaygroundState>)[name] ??
        (name as keyof PlaygroundState);
      expect(r.state[key]).toEqual(name === 'links' ? 'snake-20' : DEFAULT_STATE[key]);
      expect(() => startModel(r)).not.toThrow();
    });
  }

  it('a large chain takes the λ and goals its model takes (the chain-independent caps are the largest chain’s)', async () => {
    // a two-link arm of scale 2·10⁵: λ up to 2·10⁶, goals within 10³ × its reach
    const big = JSON.stringify({
      joints: [{ axis: [0, 0, 1] }, { axis: [0, 0, 1], origin: { xyz: [1e5, 0, 0] } }],
      tool: { xyz: [1e5, 0, 0] },
    });
    const r = await readLink(q({ chain: big, lambda: '1e6', goal: '5e7,0,0' }));
    expect(r.notices).toEqual([]);
    expect(r.state.lambda).toBe(1e6);
    expect(r.state.goal).toEqual([5e7, 0, 0]);
    expect(() => startModel(r)).not.toThrow();
  });

  it('zeros and tiny normal numbers are kept: a pose or goal the solver wrote reads back', () => {
    const r = parseState(
      '?preset=arm7&theta=0,-0,1e-17,2.2250738585072014e-308,-1e-300,0.5,1000&goal=1e-300,0,-0&lambda=0&orient=0,0,0,1',
    );
    expect(r.notices).toEqual([]);
    expect(r.state.theta).toEqual([0, -0, 1e-17, MIN_NORMAL, -1e-300, 0.5, 1000]);
    expect(r.state.lambda).toBe(0);
  });

  it('checks that need the chain: θ’s length, a prismatic joint’s travel, the model’s bound on the goal', async () => {
    const len = await readLink('?preset=planar2&theta=0.1,0.2,0.3');
    expect(len.notices).toEqual([
      `Ignored the URL parameter “theta”: it has 3 values and ${len.chain.name} has 2 joints. Using the start pose.`,
    ]);
    // planar2 reaches 1.7: the model takes goals within ±1700 (10³ × the reach)
    const far = await readLink('?preset=planar2&goal=5000,0,0');
    expect(maxGoalCoordinate(far.chain)).toBe(1700);
    expect(far.notices).toHaveLength(1);
    expect(far.notices[0]).toMatch(
      /^Ignored the URL parameter “goal” \(5000,0,0\): expected coordinates within ±1700 for .+\. Using the default goal\.$/,
    );
    expect(await readLink('?preset=planar2&goal=1700,0,0')).toMatchObject({ notices: [] });
    expect(far.state.goal).toBeNull();
    // a slide without limits on a chain of scale 10⁻³: its travel is supported to ±10⁴
    const slide = JSON.stringify({
      joints: [{ type: 'prismatic', axis: [1, 0, 0] }],
      tool: { xyz: [1e-3, 0, 0] },
    });
    const travel = await readLink(q({ chain: slide, theta: '999' }));
    expect(travel.notices).toHaveLength(0);
    const tooFar = await readLink(
      q({
        chain: JSON.stringify({
          joints: [{ type: 'prismatic', axis: [1, 0, 0] }],
          tool: { xyz: [1e-5, 0, 0] },
        }),
        theta: '999',
      }),
    );
    expect(tooFar.notices).toHaveLength(1);
    expect(tooFar.notices[0]).toMatch(
      /^Ignored the URL parameter “theta”: theta\[0\] .*supported range.*Using the start pose\.$/,
    );
  });

  it('whatever the URL holds, the page’s model starts (every preset, hostile and boundary values)', async () => {
    const values: Record<string, string>[] = [
      {
        theta: '1000,-1000,1000,-1000,1000,-1000,1000',
        goal: '9999,-9999,9999',
        lambda: '1000',
        orient: '1000,0,0,1e-300',
        maxstep: '0.001',
      },
      { goal: '1e10,0,0', lambda: '1e8' },
      { goal: '1e-300,1e-300,0', lambda: '1e-12', maxstep: '1' },
      { theta: '0', goal: '0,0,0', orient: '0,0,0,1e-6' },
    ];
    for (const preset of [...FIXED_PRESETS, 'snake-2', 'snake-100']) {
      for (const v of values) {
        const r = await readLink(q({ preset, ...v }));
        expect(
          () => startModel(r),
          `${preset} ${JSON.stringify(v)}: ${r.notices.join(' ')}`,
        ).not.toThrow();
      }
    }
  });
});
