/**
 * In-betweens of keyframes (src/model/keyframes.ts): linear interpolation of the joint angles,
 * and the uniform Catmull–Rom spline through the keys, checked against their definitions.
 */
import { describe, expect, it } from 'vitest';
import { inbetweens } from '../../src/model/keyframes.ts';

const keys = [
  [0, 1],
  [1, -1],
  [3, 0],
  [2, 2],
];

describe('inbetweens', () => {
  it('linear: 1 + F·(keys − 1) frames, every key hit, straight in between', () => {
    const f = inbetweens(keys, 'linear', 4);
    expect(f).toHaveLength(1 + 4 * 3);
    for (let s = 0; s < keys.length; s++) expect(f[4 * s]).toEqual(keys[s]);
    // t = 1/4 of the way from key 1 to key 2: (1 − t)·k1 + t·k2
    expect(f[5][0]).toBeCloseTo(0.75 * 1 + 0.25 * 3, 15);
    expect(f[5][1]).toBeCloseTo(0.75 * -1 + 0.25 * 0, 15);
  });

  it('spline: passes through every key, and its velocity at an inner key is (P₊ − P₋)/2 per segment', () => {
    const F = 1000,
      f = inbetweens(keys, 'spline', F);
    for (let s = 0; s < keys.length; s++)
      for (let j = 0; j < 2; j++) expect(f[F * s][j]).toBeCloseTo(keys[s][j], 12);
    // at key 1, the one-sided differences on both sides agree (C¹) and equal (k2 − k0)/2 per unit t
    for (let j = 0; j < 2; j++) {
      const before = (f[F][j] - f[F - 1][j]) * F,
        after = (f[F + 1][j] - f[F][j]) * F;
      expect(before).toBeCloseTo((keys[2][j] - keys[0][j]) / 2, 2);
      expect(after).toBeCloseTo((keys[2][j] - keys[0][j]) / 2, 2);
    }
  });

  it('two keys: the spline stays on the straight line in joint space (the end keys repeat), with its own timing', () => {
    const f = inbetweens(
      [
        [0, 0],
        [2, 4],
      ],
      'spline',
      10,
    );
    for (const p of f) expect(p[1]).toBeCloseTo(2 * p[0], 12);
    expect(f[5][0]).toBeCloseTo(1, 12);
  });

  it('bad input is a RangeError that says what is wrong', () => {
    expect(() => inbetweens([[0]], 'linear', 4)).toThrow(/at least two keys/);
    expect(() => inbetweens([[0], [1, 2]], 'linear', 4)).toThrow(/same number of joint values/);
    expect(() => inbetweens([[0], [1]], 'linear', 0)).toThrow(/framesPerSegment/);
  });
});

describe('eulerSlerpCurves: the naive Euler in-between of a half turn about z, against slerp', () => {
  it('matches rotation matrices built here (R_y(πt) R_x(πt) and R_z(πt)): angle from tr R, tilt from R₃₃', async () => {
    const { eulerSlerpCurves } = await import('../../src/model/plotData.ts');
    const { Rx, Ry, Rz } = await import('../helpers/referenceFK.ts');
    const c = eulerSlerpCurves(11);
    const deg = 180 / Math.PI;
    for (let i = 0; i < 11; i++) {
      const a = Math.PI * c.t[i];
      const E = Ry(a).mmul(Rx(a)).subMatrix(0, 2, 0, 2),
        S = Rz(a).subMatrix(0, 2, 0, 2);
      const angle = (R: typeof E) =>
        Math.acos(Math.min(1, Math.max(-1, (R.trace() - 1) / 2))) * deg;
      expect(c.eulerAngle[i]).toBeCloseTo(angle(E), 9);
      expect(c.slerpAngle[i]).toBeCloseTo(angle(S), 6);
      expect(c.eulerTilt[i]).toBeCloseTo(Math.acos(Math.min(1, E.get(2, 2))) * deg, 6);
      expect(c.slerpTilt[i]).toBeCloseTo(Math.acos(Math.min(1, S.get(2, 2))) * deg, 6);
    }
    // halfway: 120° turned and 90° tipped (lesson 1's exercise), against slerp's upright 90°
    expect(c.eulerAngle[5]).toBeCloseTo(120, 9);
    expect(c.eulerTilt[5]).toBeCloseTo(90, 9);
    expect(c.slerpAngle[5]).toBeCloseTo(90, 9);
  });
});
