/**
 * Regression: with the pivoted LQ preconditioning step applied to square graded matrices, the
 * small singular values lost up to 1.6e-10 relative accuracy (case seed 101, 4×4), because the
 * columns were not sorted by norm before the reduction. With the column sort they keep ~1e-15.
 */
import { describe, expect, it } from 'vitest';
import { loadGraded } from '../helpers/graded.ts';
import { svd } from '../../src/solver/svd/index.ts';

const cases = loadGraded();

describe('regression: preconditioned square graded matrices keep high relative accuracy', () => {
  it('every square case of the graded set (tests/data/graded-svd.json) with precondition=always, to 1e-13', () => {
    const square = cases.filter((c) => c.m === c.n);
    expect(square.length).toBeGreaterThan(4);
    for (const c of square) {
      const r = svd(new Float64Array(c.A.flat()), c.m, c.n, { precondition: 'always' });
      expect(r.preconditioned).toBe(c.m > 1);
      c.singularValues30.forEach((t, i) =>
        expect(Math.abs(r.S[i] - Number(t)) / Number(t)).toBeLessThan(1e-13),
      );
    }
  });
});
