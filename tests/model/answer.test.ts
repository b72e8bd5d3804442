/**
 * Reading numeric answers: the equivalent forms (0.5, .5, 1/2, 5e-1, with or without
 * units) and a few more a student writes, within the exercise's tolerance; and what is refused.
 */
import { describe, expect, it } from 'vitest';
import { defaultTolerance, isCorrect, parseAnswer } from '../../src/model/lesson/answer.ts';

const value = (s: string, units: string[] = []) => {
  const r = parseAnswer(s, units);
  if (!r.ok) throw new Error(`${s}: ${r.message}`);
  return r.value;
};

describe('parseAnswer', () => {
  it.each([
    ['0.5', 0.5],
    ['.5', 0.5],
    ['1/2', 0.5],
    ['5e-1', 0.5],
    ['5E-1', 0.5],
    ['50%', 0.5],
    [' 0.50 ', 0.5],
    ['0,5', 0.5],
    ['5×10^-1', 0.5],
    ['5*10^(-1)', 0.5],
    ['-0.25', -0.25],
    ['−0.25', -0.25],
    ['+2', 2],
    ['π/2', Math.PI / 2],
    ['pi/2', Math.PI / 2],
    ['2π/3', (2 * Math.PI) / 3],
    ['-π', -Math.PI],
    ['1.7e+0', 1.7],
  ])('%s = %d', (s, v) => {
    expect(value(s)).toBeCloseTo(v, 14);
  });

  it.each([
    ['10^8', 1e8],
    ['10 ^ 8', 1e8],
    ['10^(-3)', 1e-3],
    ['-10^2', -100],
  ])('a power of ten alone (issue 24: "10^8" was refused): %s = %d', (s, v) => {
    expect(value(s) / v).toBeCloseTo(1, 14);
  });

  it("accepts the exercise's units after the number, and only those", () => {
    expect(value('1.7 m', ['m'])).toBe(1.7);
    expect(value('1.7m', ['m'])).toBe(1.7);
    expect(value('1.7 metres', ['m', 'metres'])).toBe(1.7);
    expect(value('0.3 rad/s', ['rad/s', 's'])).toBe(0.3);
    expect(parseAnswer('1.7 kg', ['m']).ok).toBe(false);
  });

  it.each(['', 'abc', '1/', '2+2', 'alert(1)', '1e400', '0/0', 'Infinity', '1'.repeat(70)])(
    'refuses %j with a message',
    (s) => {
      const r = parseAnswer(s, ['m']);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message.length).toBeGreaterThan(5);
    },
  );
});

describe('parseAnswer: an angle in degrees where radians are asked (issue 21)', () => {
  it.each(['90°', '90 °', '45deg', '-30 degrees', '1.5 degree'])(
    '%j is told to be given in radians, not “write a number”',
    (s) => {
      const r = parseAnswer(s);
      expect(r.ok).toBe(false);
      if (!r.ok) {
        expect(r.message).toMatch(/^Give the angle in radians: /);
        expect(r.message).not.toMatch(/Write a number/);
      }
    },
  );

  it('an exercise whose unit is the degree takes it', () => {
    expect(value('90°', ['°'])).toBe(90);
  });
});

describe('isCorrect', () => {
  it('uses the stated tolerance, or 0.5% of the answer', () => {
    expect(isCorrect(1.7009, 1.7, 0.001)).toBe(true);
    expect(isCorrect(1.702, 1.7, 0.001)).toBe(false);
    expect(defaultTolerance(2)).toBeCloseTo(0.01, 15);
    expect(isCorrect(2.009, 2)).toBe(true);
    expect(isCorrect(2.011, 2)).toBe(false);
    expect(defaultTolerance(0)).toBe(1e-9);
  });
});
