/**
 * Regression: the pivoted-LQ preconditioning step lost relative accuracy on wide and tall graded
 * matrices, up to 1.1e-2 relative on σ_min at 40 decades a side (4×12, 5×13), because the columns of
 * the wide problem were sorted only when max(m,n) < 2·min(m,n). dgejsv sorts them at every shape
 * (Drmač & Veselić 2008); so does lqPivoted now.
 *
 * Goals (issue 9): worst relative σ error ≤ 3e-14 on the graded set and ≤ 5e-14 on the wide and tall
 * set, against the exact values stored with each set (50- and 200-digit arithmetic,
 * tests/data/README.md), and ≤ 5e-14 on this project's own set made the same way. Errors are measured against the 30-digit decimal truth, exactly.
 */
import { describe, expect, it } from 'vitest';
import { loadGraded, loadGradedOwn, loadGradedWide, type GradedCase } from '../helpers/graded.ts';
import { svd, type SVDOptions } from '../../src/solver/svd/index.ts';
import { relativeErrorToDecimal } from '../../src/model/plotData.ts';

const SETS: [string, GradedCase[], number][] = [
  ['graded-svd.json', loadGraded(), 3e-14],
  ['graded-svd-wide.json', loadGradedWide(), 5e-14],
  // this project's own set, made the same way (tests/data/generate/graded.py): 110 matrices of 22
  // shapes, every SVD path, 2 to 40 decades a side; measured worst 3.4e-14 (7×6, 'always')
  ['graded-svd-own.json', loadGradedOwn(), 5e-14],
];

function worstError(
  cases: GradedCase[],
  options: SVDOptions,
  transpose: boolean,
): { worst: number; where: string } {
  let worst = 0,
    where = '';
  for (const c of cases) {
    const [m, n] = transpose ? [c.n, c.m] : [c.m, c.n];
    const a = new Float64Array(m * n);
    for (let i = 0; i < c.m; i++)
      for (let j = 0; j < c.n; j++) a[transpose ? j * c.m + i : i * c.n + j] = c.A[i][j];
    const r = svd(a, m, n, options);
    c.singularValues30.forEach((text, i) => {
      const e = relativeErrorToDecimal(r.S[i], text);
      if (e > worst) {
        worst = e;
        where = `seed ${c.seed} ${m}×${n} σ_${i + 1}`;
      }
    });
  }
  return { worst, where };
}

describe('regression: the preconditioned path keeps high relative accuracy at every shape', () => {
  for (const [name, cases, goal] of SETS) {
    for (const precondition of ['auto', 'always', 'never'] as const) {
      for (const transpose of [false, true]) {
        it(`${name} (${cases.length} cases${transpose ? ', transposed' : ''}), precondition=${precondition}: worst σ error ≤ ${goal}`, () => {
          const { worst, where } = worstError(cases, { precondition }, transpose);
          expect(worst, where).toBeLessThanOrEqual(goal);
        });
      }
    }
  }

  it('the wide set does run the preconditioner under the default policy', () => {
    const ran = loadGradedWide().filter(
      (c) => svd(new Float64Array(c.A.flat()), c.m, c.n).preconditioned,
    );
    expect(ran.length).toBeGreaterThan(100);
  });
});
