/**
 * The option sets: the lecture's iteration (every safeguard off), the library's robust defaults
 * (every safeguard on), each safeguard as a named toggle; and IKSolver.mirror, whose next step is
 * the step the mirrored solver would take.
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  LECTURE_ITERATION,
  ROBUST_DEFAULTS,
  SAFEGUARDS,
  createChain,
  presets,
  resolveOptions,
  safeguardOptions,
  safeguardsOf,
} from '../../src/solver/index.ts';

describe('safeguards', () => {
  const chain = createChain(presets.planar2().spec);

  it('the lecture’s iteration has none on; the defaults have all on', () => {
    expect(safeguardsOf(resolveOptions(chain, LECTURE_ITERATION))).toEqual([]);
    expect(safeguardsOf(resolveOptions(chain, {}))).toEqual([...SAFEGUARDS]);
    expect(safeguardsOf(resolveOptions(chain, ROBUST_DEFAULTS))).toEqual([...SAFEGUARDS]);
    const lecture = resolveOptions(chain, LECTURE_ITERATION);
    expect(lecture.maxJointStep).toBe(Infinity);
    expect(lecture.monotone).toBe(false);
    expect(lecture.restarts).toBe(0);
    expect(lecture.variableDamping).toBe(false);
    expect(lecture.errorScaledDamping).toBe(false);
  });

  it.each(SAFEGUARDS)('%s alone turns on exactly itself', (s) => {
    expect(safeguardsOf(resolveOptions(chain, safeguardOptions([s])))).toEqual([s]);
  });

  it('DLS-only safeguards do not count for the pseudoinverse', () => {
    expect(safeguardsOf(resolveOptions(chain, { ...ROBUST_DEFAULTS, method: 'pinv' }))).toEqual([
      'trust-region',
      'restarts',
    ]);
  });
});

describe('IKSolver.mirror', () => {
  it('the mirror’s next step is the original’s next step, and the original is left alone (planar3, lecture’s DLS)', () => {
    const chain = createChain(presets.planar3().spec);
    const a = new IKSolver(chain, presets.planar3().home, LECTURE_ITERATION);
    a.setGoal({ position: [1.5, 0.9, 0] });
    for (let i = 0; i < 3; i++) a.step();
    const theta = Float64Array.from(a.theta);
    const b = new IKSolver(chain).mirror(a);
    const peek = b.step();
    expect(Array.from(a.theta)).toEqual(Array.from(theta));
    const next = a.step();
    expect(next.iteration).toBe(peek.iteration);
    expect(next.status).toBe(peek.status);
    for (let j = 0; j < chain.n; j++) expect(next.dTheta[j]).toBeCloseTo(peek.dTheta[j], 12);
    expect(() => new IKSolver(createChain(presets.planar2().spec)).mirror(a)).toThrow(
      /share one chain/,
    );
  });
});
