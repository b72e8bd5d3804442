/**
 * Goal paths (src/model/goalPath.ts): the samples, the start every replay uses, and replays under
 * a page's settings. The lecture's arm (l₁ = 1, l₂ = 0.7) and the singularity demo out past its
 * reach of 1.7 and back; lesson 8's figure `tune`.
 */
import { describe, expect, it } from 'vitest';
import { createChain } from '../../src/solver/chain.ts';
import { presets } from '../../src/solver/presets.ts';
import {
  PATH_SPACING,
  pathSetup,
  replayMethod,
  replayStats,
  tradeoffPoint,
} from '../../src/model/goalPath.ts';
import { pathPeaks } from '../../src/model/lesson/checks.ts';
import { Figure, readFigureOptions } from '../../src/model/lesson/figure.ts';
import { parseAttributes } from '../../src/model/lesson/schema.ts';

const planar2 = createChain(presets.planar2().spec);
const L1 = 1,
  L2 = 0.7;
const lecture = { safeguards: [] };

describe('goal paths', () => {
  // the lecture's singularity demo: out past the reach l1 + l2 = 1.7 and back
  const path = [
    [1.2, 0.6, 0],
    [1.8, 0, 0],
    [1.2, -0.6, 0],
  ];
  const setup = pathSetup(planar2, [0.5, 1], path);
  it('pathSetup starts on the path: E(start) is the first sample', () => {
    expect(setup.samples.length).toBeGreaterThan(50);
    const t = setup.start;
    const E = [
      L1 * Math.cos(t[0]) + L2 * Math.cos(t[0] + t[1]),
      L1 * Math.sin(t[0]) + L2 * Math.sin(t[0] + t[1]),
    ];
    expect(Math.hypot(E[0] - 1.2, E[1] - 0.6)).toBeLessThan(1e-6);
    for (let i = 1; i < setup.samples.length; i++) {
      const a = setup.samples[i],
        b = setup.samples[i - 1];
      expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThanOrEqual(
        PATH_SPACING * planar2.scale + 1e-12,
      );
    }
  });
  it("the plot replays the path exactly as the lambda-path check does (checks.ts pathPeaks), lesson 8's figure", () => {
    // the figure `tune` of lessons/08-damped-least-squares.md
    const fig = new Figure(
      readFigureOptions(
        parseAttributes(
          'id=tune preset=planar2 theta=-0.3487,1.1174 path=1.443,0.145;1.509,0.345;1.533,0.560;1.501,0.772;1.409,0.964;1.263,1.119;1.077,1.226;0.869,1.282;0.658,1.292 lambda=0.5',
        ),
      ),
    );
    const s = pathSetup(fig.chain, fig.config.theta0, fig.config.path!);
    for (const lambda of [0, 0.01, 0.05, 0.5]) {
      const p = tradeoffPoint(fig.chain, s, fig.config, lambda);
      const q = pathPeaks(fig.config, lambda);
      expect(p.peakDTheta).toBe(q.dtheta);
      expect(p.maxTracking).toBe(q.track);
    }
  });
  it('λ trade-off: the pseudoinverse blows up past the reach, damping trades ‖dΘ‖ for tracking error', () => {
    const pinv = replayStats(planar2, setup, replayMethod(lecture, 'pinv'));
    const small = tradeoffPoint(planar2, setup, lecture, 0);
    const big = tradeoffPoint(planar2, setup, lecture, 1);
    // λ = 0 is the pseudoinverse: the same rows
    expect(small.peakDTheta).toBe(pinv.peakDTheta);
    expect(small.maxTracking).toBeLessThan(1e-12);
    expect(small.peakDTheta).toBeGreaterThan(1);
    expect(big.peakDTheta).toBeLessThan(small.peakDTheta / 10);
    expect(big.maxTracking).toBeGreaterThan(0.1);
    // deterministic: the same numbers twice
    expect(tradeoffPoint(planar2, setup, lecture, 0.03)).toEqual(
      tradeoffPoint(planar2, setup, lecture, 0.03),
    );
    expect(pinv.dTheta.length).toBe(setup.samples.length);
  });

  it('the safeguards change the replay: the joint-step limit cuts the pseudoinverse’s spike to 1 rad', () => {
    const free = replayStats(planar2, setup, replayMethod(lecture, 'pinv'));
    const held = replayStats(
      planar2,
      setup,
      replayMethod({ safeguards: ['trust-region'] }, 'pinv'),
    );
    expect(free.peakDTheta).toBeGreaterThan(1);
    expect(held.peakDTheta).toBeLessThanOrEqual(1 + 1e-12);
  });
});
