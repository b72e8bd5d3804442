/**
 * The numbers live formulas show, against the lecture's formulas for the two-link arm
 * (l₁ = 1, l₂ = 0.7): x = l₁cos θ₁ + l₂cos(θ₁+θ₂); ʲ⁻¹M_j = Trans(l_{j−1}, 0, 0)·Rz(θ_j);
 * u_j = T_j z_j = z; v_j = u_j × (P_n − P_j); and the finite-difference Jacobian.
 */
import { describe, expect, it } from 'vitest';
import { Figure, pathSamples, readFigureOptions } from '../../src/model/lesson/figure.ts';
import { formatLive, liveValue } from '../../src/model/lesson/liveValues.ts';

const t1 = 0.4,
  t2 = 1.1;
const model = new Figure(
  readFigureOptions(
    new Map([
      ['id', 'a'],
      ['preset', 'planar2'],
      ['theta', `${t1},${t2}`],
      ['goal', '1.2,0.6'],
    ]),
  ),
);
const v = (name: string) => liveValue(name, model.state())!;

describe('liveValue on planar2', () => {
  it("E, the lecture's x and y", () => {
    expect(v('x')).toBeCloseTo(Math.cos(t1) + 0.7 * Math.cos(t1 + t2), 14);
    expect(v('y')).toBeCloseTo(Math.sin(t1) + 0.7 * Math.sin(t1 + t2), 14);
    expect(v('err')).toBeCloseTo(Math.hypot(1.2 - v('x'), 0.6 - v('y')), 14);
  });

  it('T_j and the local ʲ⁻¹M_j = Trans(l_{j−1}, 0, 0) Rz(θ_j)', () => {
    expect(v('T1_11')).toBeCloseTo(Math.cos(t1), 14);
    expect(v('T2_14')).toBeCloseTo(Math.cos(t1), 14);
    expect(v('T2_24')).toBeCloseTo(Math.sin(t1), 14);
    expect(v('M2_11')).toBeCloseTo(Math.cos(t2), 14);
    expect(v('M2_21')).toBeCloseTo(Math.sin(t2), 14);
    expect(v('M2_12')).toBeCloseTo(-Math.sin(t2), 14);
    expect(v('M2_14')).toBeCloseTo(1, 14);
    expect(v('M2_24')).toBeCloseTo(0, 14);
    expect(v('M2_44')).toBe(1);
    expect(v('M2_41')).toBe(0);
  });

  it('u_j = z and v_j = u_j × (P_n − P_j); J matches finite differences', () => {
    expect(v('u1_z')).toBeCloseTo(1, 14);
    expect(v('u2_x')).toBeCloseTo(0, 14);
    // v_2 = z × (E − P_2) = (−(y − y₂), x − x₂, 0)
    expect(v('v2_x')).toBeCloseTo(-(v('y') - v('p2_y')), 14);
    expect(v('v2_y')).toBeCloseTo(v('x') - v('p2_x'), 14);
    expect(v('J1_1')).toBeCloseTo(-v('y'), 14);
    expect(v('fderr')).toBeLessThan(1e-8);
    expect(v('fd2_2')).toBeCloseTo(v('J2_2'), 8);
  });

  it('σ and κ of the 2×2 J: σ₁σ₂ = |det J| = l₁l₂|sin θ₂|', () => {
    expect(v('sigma1') * v('sigma2')).toBeCloseTo(0.7 * Math.abs(Math.sin(t2)), 13);
    expect(v('kappa')).toBeCloseTo(v('sigma1') / v('sigma2'), 12);
  });

  it('names beyond the chain are undefined (the build rejects them)', () => {
    for (const n of ['theta3', 'sigma3', 'J3_1', 'T3_11', 'gz0', 'nope'])
      expect(liveValue(n, model.state())).toBeUndefined();
  });
});

describe('formatLive', () => {
  it.each([
    [0.5, 3, '0.500'],
    [-0.5, 3, '−0.500'],
    [-1e-9, 3, '−1.00·10⁻⁹'],
    [0, 3, '0.000'],
    [-0.0001, 1, '−1.0·10⁻⁴'],
    [12345, 1, '1.2·10⁴'],
    [Infinity, 3, '∞'],
    [NaN, 3, '—'],
    [-0.0004, 3, '−4.00·10⁻⁴'],
  ])('%d with %d digits is %s', (x, d, s) => {
    expect(formatLive(x, d)).toBe(s);
  });
});

describe('pathSamples', () => {
  it('keeps the waypoints and spaces the samples by at most 2% of the reach', () => {
    const m = new Figure(
      readFigureOptions(
        new Map([
          ['id', 'p'],
          ['preset', 'planar2'],
          ['path', '1,0;1,1;0,1'],
        ]),
      ),
    );
    const s = pathSamples(m.config, m.chain);
    expect(s[0]).toEqual([1, 0, 0]);
    expect(s[s.length - 1]).toEqual([0, 1, 0]);
    expect(s).toContainEqual([1, 1, 0]);
    for (let i = 1; i < s.length; i++)
      expect(Math.hypot(s[i][0] - s[i - 1][0], s[i][1] - s[i - 1][1])).toBeLessThanOrEqual(
        0.02 * 1.7 + 1e-12,
      );
  });
});

describe('Figure', () => {
  it('an unreachable goal ends the live solve with status unreachable, and the numbers stay finite', () => {
    // the lecture's iteration: the arm reaches for G and stops approaching it
    const m = new Figure(
      readFigureOptions(
        new Map([
          ['id', 'u'],
          ['preset', 'planar2'],
          ['goal', '2.5,0'],
        ]),
      ),
    );
    for (let i = 0; i < 500 && m.state().status === 'running'; i++) m.model.step(1);
    expect(m.state().status).toBe('unreachable');
    expect(Number.isFinite(m.state().record.positionError)).toBe(true);
    expect(m.state().record.positionError).toBeGreaterThanOrEqual(2.5 - 1.7 - 1e-12);
    // with step rejection the error only falls, and the arm settles straight, pointing at G
    const r = new Figure(
      readFigureOptions(
        new Map([
          ['id', 'u'],
          ['preset', 'planar2'],
          ['goal', '2.5,0'],
          ['safeguards', 'step-rejection,trust-region'],
        ]),
      ),
    );
    for (let i = 0; i < 500 && r.state().status === 'running'; i++) r.model.step(1);
    expect(r.state().status).toBe('unreachable');
    expect(r.state().record.positionError).toBeCloseTo(2.5 - 1.7, 4);
  });

  it('refuses a non-finite goal and keeps the previous one', () => {
    const m = new Figure(
      readFigureOptions(
        new Map([
          ['id', 'g'],
          ['preset', 'planar2'],
          ['goal', '1.2,0.6'],
        ]),
      ),
    );
    expect(() => m.model.setGoal([NaN, 0])).toThrow(/goal\[0\]: expected a finite number/);
    expect(Array.from(m.state().goal!)).toEqual([1.2, 0.6, 0]);
  });
});
