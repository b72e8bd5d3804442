/**
 * Regression (issue 9, item 6), the pages' model:
 * - the slide arm (turntable, a slide of ±10⁶ along its link, a wrist; links 1 + 0.5 + 0.5) had the
 *   scale 1000002 from its travel, so the page's λ was 5·10⁴ and its largest step 10⁶; its DLS did
 *   not move the slide (solver: regression-scale-prismatic-travel). Now λ = 0.1 and maxStep = 2,
 *   and the page's DLS, the lecture's iteration, converges to a goal 0.5 from E;
 * - the page refused an x-y-z gantry without a tool ("give the chain some length … nothing to
 *   move"), though its joints move E: its scale was 10⁻⁹. Now it loads, with scale 1;
 * - the page still bounds goals at 10³ × the chain's reach, limited travel included, so the slide
 *   arm's goals may reach 10⁹ as before; and with unlimited travel its bound is the solver's
 *   (10⁷·min(1, s)), refused as a SettingError before anything changes.
 * - a chain outside the supported range is refused, and the model keeps the chain it had; the
 *   model loads every corner of the range with its own defaults.
 * Golden values: the constants of chain.ts and options.ts (λ = 0.05·s, maxStep = s).
 */
import { describe, expect, it } from 'vitest';
import { IKModel } from '../../src/model/ikModel.ts';
import { SettingError } from '../../src/model/options.ts';
import {
  ChainSpecError,
  createChain,
  defaultTolerance,
  forwardKinematics,
  parseChainJSON,
  presets,
  type ChainSpec,
  type Vec3,
} from '../../src/solver/index.ts';
import { parseCustomChain } from '../../src/pages/playground/customChain.ts';

const z: [number, number, number] = [0, 0, 1];
const slide = (limits: [number, number] | null): ChainSpec => ({
  joints: [
    { axis: z },
    {
      type: 'prismatic',
      axis: [1, 0, 0],
      origin: { xyz: [1, 0, 0] },
      ...(limits ? { limits } : {}),
    },
    { axis: z, origin: { xyz: [0.5, 0, 0] } },
  ],
  tool: { xyz: [0.5, 0, 0] },
});

describe('regression: the page model at large and small scales (issue 9, item 6)', () => {
  it('the slide arm with ±10⁶ of travel: λ = 0.1, maxStep = 2, and the lecture’s DLS converges', () => {
    const chain = createChain(slide([-1e6, 1e6]));
    const home = [0.3, 0, 0.2];
    const E = forwardKinematics(chain, home).position;
    const m = new IKModel({
      chain,
      chainKey: 'custom',
      theta: home,
      goal: [E[0] + 0.3, E[1] + 0.4, E[2]],
      method: 'dls',
    });
    expect(m.state().lambda).toBe(0.1);
    expect(m.state().maxStep).toBe(2);
    expect(m.state().tolerance).toBe(1e-7);
    for (let i = 0; i < 50 && m.wantsStep(); i++) m.step(1);
    expect(m.state().status).toBe('converged');
    expect(m.state().iterations).toBeLessThan(10);
    // the page's goal bound: 10³ × the reach (10⁶ + 2)
    expect(() => m.setGoal([1e9, 0, 0])).not.toThrow();
    expect(() => m.setGoal([1.01e9, 0, 0])).toThrow(SettingError);
  });

  it('unlimited travel: goals beyond the supported extent 10⁷·min(1, s) are a SettingError, and the state stays', () => {
    // a small arm (s = 0.002) on a limited slide of ±9000 and an unlimited one: the page's own
    // bound would be 10³ × 9000, the solver's 10⁷ × 0.002 = 2·10⁴
    const chain = createChain({
      joints: [
        { type: 'prismatic', axis: [1, 0, 0], limits: [-9000, 9000] },
        { type: 'prismatic', axis: [0, 1, 0] },
        { axis: z, origin: { xyz: [0.001, 0, 0] } },
      ],
      tool: { xyz: [0.001, 0, 0] },
    });
    expect(chain.scale).toBe(0.002);
    const m = new IKModel({ chain, chainKey: 'custom', goal: [5, 5, 0] });
    const before = m.state();
    expect(() => m.setGoal([5, 1.9e4, 0])).not.toThrow();
    const after = m.state();
    expect(() => m.setGoal([5, 2.1e4, 0])).toThrow(SettingError);
    expect(() => m.setGoal([5, 2.1e4, 0])).toThrow(
      /^goal\[1\]: expected a coordinate within ±20000 \(got 21000\)$/,
    );
    expect(m.state()).toBe(after);
    expect(after).not.toBe(before);
  });

  it('the page loads a gantry without a tool (scale 1), and still refuses a chain whose end effector cannot move', () => {
    const gantry = parseCustomChain(
      JSON.stringify({
        joints: [
          { type: 'prismatic', axis: [1, 0, 0] },
          { type: 'prismatic', axis: [0, 1, 0] },
          { type: 'prismatic', axis: [0, 0, 1] },
        ],
      }),
    );
    expect(gantry.scale).toBe(1);
    const m = new IKModel({
      chain: gantry,
      chainKey: 'custom',
      goal: [0.2, -0.3, 0.4],
      method: 'pinv',
    });
    for (let i = 0; i < 20 && m.wantsStep(); i++) m.step(1);
    expect(m.state().status).toBe('converged');
    expect(() =>
      parseCustomChain(JSON.stringify({ joints: [{ axis: [0, 0, 1] }, { axis: [0, 1, 0] }] })),
    ).toThrow(/^joints give the chain some length/);
  });

  it('a refused chain leaves the model’s chain as it was; so does a refused goal', () => {
    const p = presets.planar2();
    const m = new IKModel({
      chain: createChain(p.spec),
      chainKey: 'planar2',
      theta: p.home,
      goal: [1, 1, 0],
    });
    const before = m.state();
    expect(() =>
      m.setChain(
        parseChainJSON(JSON.stringify({ joints: [{ axis: z }], tool: { xyz: [1e200, 0, 0] } })),
        'custom',
      ),
    ).toThrow(ChainSpecError);
    expect(m.state()).toBe(before);
    // the page's own bound (10³ × the reach 1.7) is inside the solver's (10¹⁵⁰)
    expect(() => m.setGoal([1e155, 0, 0])).toThrow(
      /^goal\[0\]: expected a coordinate within ±1700/,
    );
    expect(m.state()).toBe(before);
  });

  it('the model loads the corners of the range with its defaults (λ, maxStep and tolerance all accepted)', () => {
    // arm7 scaled to s = 10⁻⁶ (at the origin, and 9.9 out), and a chain of s = 9.9·10⁶
    const a = presets.arm7().spec,
      f = 1e-6 / 1.096;
    const small = (X: number): ChainSpec => ({
      ...a,
      base: { xyz: [X, 0, 0] },
      joints: a.joints.map((j) => ({
        ...j,
        origin: { xyz: j.origin!.xyz!.map((v) => v * f) as Vec3 },
      })),
      tool: { xyz: a.tool!.xyz!.map((v) => v * f) as Vec3 },
    });
    const big: ChainSpec = {
      joints: [{ axis: z }, { axis: [0, 1, 0], origin: { xyz: [0, 0, 4.95e6] } }],
      tool: { xyz: [4.95e6, 0, 0] },
    };
    for (const spec of [small(0), small(9.9), big]) {
      const chain = createChain(spec);
      const m = new IKModel({ chain, chainKey: 'custom' });
      expect(m.state().tolerance).toBe(defaultTolerance(chain));
      expect(m.state().maxStep).toBe(chain.scale);
    }
  });
});
