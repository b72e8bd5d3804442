/**
 * Regression (review of issue 12's character page): on load, after Reset and after a pin, the
 * page showed a J of zeros, no σ and κ = ∞: the goals start on the effectors, so the first step
 * stopped as converged before it built J, and the snapshot read J and σ of no pose. The snapshot
 * now evaluates the pose shown. Checked against jacobian() of the state's Θ, computed here.
 */
import { describe, expect, it } from 'vitest';
import { SVD, Matrix } from 'ml-matrix';
import { CharacterModel } from '../../src/model/characterModel.ts';
import { jacobian } from '../../src/solver/index.ts';

function expectJOfPose(m: CharacterModel): void {
  const s = m.state(),
    n = s.chain.n;
  const J = jacobian(s.chain, s.theta, { effectors: s.rowBlocks.map((b) => b.name), rows: 'pose' });
  // the state's J: each goal's 3 (position) or 6 (pinned: pose) rows of the pose rows, weight 1
  let row = 0;
  s.rowBlocks.forEach((b, g) => {
    for (let r = 0; r < b.rows; r++)
      for (let j = 0; j < n; j++) expect(s.J[(row + r) * n + j]).toBe(J[(6 * g + r) * n + j]);
    row += b.rows;
  });
  const rows = Array.from({ length: s.rows }, (_, i) => Array.from(s.J.subarray(i * n, i * n + n)));
  const sv = new SVD(new Matrix(rows), { autoTranspose: true }).diagonal;
  expect(s.sigma.length).toBe(Math.min(s.rows, n));
  sv.forEach((x, i) => expect(Math.abs(s.sigma[i] - x)).toBeLessThan(1e-12 * sv[0]));
  expect(Number.isFinite(s.kappa)).toBe(true);
}

describe('regression: the character page’s J, σ and κ are those of the pose shown', () => {
  it('on load, after a pin, after Reset and after a preset change', () => {
    const m = new CharacterModel('humanoid');
    expectJOfPose(m);
    m.pin('left foot', true);
    expectJOfPose(m);
    expect(m.state().rowBlocks.find((b) => b.name === 'left foot')!.rows).toBe(6);
    m.reset();
    expectJOfPose(m);
    m.setPreset('ytree');
    expectJOfPose(m);
  });

  it('a pinned effector is reached the moment it is pinned (its angle is the solver’s, 0 to rounding)', () => {
    const m = new CharacterModel('humanoid');
    m.pin('right hand', true);
    const e = m.state().effectors.find((f) => f.name === 'right hand')!;
    expect(e.status).toBe('reached');
    expect(e.angle).toBeLessThan(1e-12);
  });
});
