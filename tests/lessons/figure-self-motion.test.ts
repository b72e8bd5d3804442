/**
 * The self-motion slider's walk lives in the model's Figure (issue 20: page-side mathematics
 * moved into the model): walkSelfMotion(to) walks Θ along the null space of J to arc length `to`
 * from the start, the tip stays where it is (its orientation too with an orientation goal), the
 * walk keeps its direction from one move to the next, and reset() starts it again. The tip is
 * checked by our FK (kinematics.test.ts checks it against an independent product).
 */
import { describe, expect, it } from 'vitest';
import { Figure, readFigureOptions } from '../../src/model/lesson/figure.ts';
import { forwardKinematics } from '../../src/solver/index.ts';

const options = (s: string) =>
  new Map(
    s.split(' ').map((kv) => {
      const [k, v] = kv.split('=');
      return [k, v ?? 'true'] as [string, string];
    }),
  );

describe('Figure.walkSelfMotion: the joints move along the null space, the tip stays', () => {
  it('planar3 (one null direction): steps of 0.05 rad to 0.6 and back to 0.3; reset starts again', () => {
    const fig = new Figure(
      readFigureOptions(
        options('id=sm preset=planar3 solve=off theta=0.4,0.5,0.6 controls=selfmotion'),
      ),
    );
    const chain = fig.chain;
    const tip = (th: ArrayLike<number>) => forwardKinematics(chain, th).position;
    const start = Array.from(fig.state().theta),
      e0 = tip(start);
    for (let i = 1; i <= 12; i++) {
      fig.walkSelfMotion(0.05 * i);
      expect(fig.selfMotionWalked).toBeCloseTo(0.05 * i, 15);
      const e = tip(fig.state().theta);
      expect(Math.hypot(e[0] - e0[0], e[1] - e0[1], e[2] - e0[2])).toBeLessThan(1e-9);
    }
    const at06 = Array.from(fig.state().theta);
    // joint-space distance walked: about the arc length (the path bends a little)
    const moved = Math.hypot(...at06.map((t, j) => t - start[j]));
    expect(moved).toBeGreaterThan(0.5);
    expect(moved).toBeLessThanOrEqual(0.6 + 1e-9);
    fig.walkSelfMotion(0.3);
    const back = Array.from(fig.state().theta);
    expect(Math.hypot(...back.map((t, j) => t - start[j]))).toBeLessThan(moved);
    fig.reset();
    expect(fig.selfMotionWalked).toBe(0);
    expect(Array.from(fig.state().theta)).toEqual(start);
  });
});
