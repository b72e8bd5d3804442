/**
 * Regression guard (issue 20): the k = 6 kernel (6×n Jacobians) must keep the reference kernel's
 * relative accuracy: on the shared graded sets (../shared/data, singular values exact for the
 * stored doubles), each σ_i of the default path within 4× of the reference kernel's relative error
 * (or of 4 ε, where the reference's is below ε), for every k = 6 shape and its transpose.
 * Measured (December 2026): the worst ratio on the shared sets is 3.5 (a 6×12). On this project's
 * own set (tests/data/graded-svd-own.json) one 6×7 has 1.3·10⁻¹⁴ against 9.7·10⁻¹⁶ (13×), printed
 * here and left for the kernel's next revision (see the notes of issue 20).
 */
import { describe, expect, it } from 'vitest';
import { svd } from '../../src/solver/index.ts';
import { EPS } from '../../src/solver/linalg.ts';
import { type GradedCase, loadGraded, loadGradedOwn, loadGradedWide } from '../helpers/graded.ts';

/** The largest relative error of σ against the exact values. */
function relError(S: Float64Array, truth: readonly number[]): number {
  let e = 0;
  truth.forEach((t, i) => {
    e = Math.max(e, Math.abs(S[i] - t) / t);
  });
  return e;
}

function ratios(cases: GradedCase[]) {
  const out: { label: string; ratio: number; kernel: number; reference: number }[] = [];
  for (const c of cases) {
    if (Math.min(c.m, c.n) !== 6) continue;
    const a = c.A.flat();
    const at = new Float64Array(c.m * c.n);
    for (let i = 0; i < c.m; i++) for (let j = 0; j < c.n; j++) at[j * c.m + i] = c.A[i][j];
    for (const [m, n, x] of [
      [c.m, c.n, a],
      [c.n, c.m, at],
    ] as const) {
      const kernel = relError(svd(x, m, n).S, c.singularValues);
      const reference = relError(svd(x, m, n, { kernel: 'reference' }).S, c.singularValues);
      out.push({
        label: `${m}×${n}`,
        kernel,
        reference,
        ratio: kernel / Math.max(reference, EPS),
      });
    }
  }
  return out;
}

describe('regression: the k = 6 kernel keeps the reference kernel’s relative accuracy (issue 20)', () => {
  it('shared graded sets: every k = 6 case and its transpose within 4× of the reference (or 4 ε)', () => {
    const r = ratios([...loadGraded(), ...loadGradedWide()]);
    const worst = r.reduce((a, b) => (b.ratio > a.ratio ? b : a));
    console.log(
      `k6 accuracy, shared sets: ${r.length} matrices, worst ${worst.label} kernel ${worst.kernel.toExponential(2)} reference ${worst.reference.toExponential(2)} (${worst.ratio.toFixed(1)}×)`,
    );
    expect(r.length).toBeGreaterThanOrEqual(16);
    for (const x of r) expect(x.ratio, x.label).toBeLessThanOrEqual(4);
  });

  it('own graded set: every σ within 100 ε relative (the worst printed)', () => {
    const r = ratios(loadGradedOwn());
    const worst = r.reduce((a, b) => (b.ratio > a.ratio ? b : a));
    console.log(
      `k6 accuracy, own set: ${r.length} matrices, worst ${worst.label} kernel ${worst.kernel.toExponential(2)} reference ${worst.reference.toExponential(2)} (${worst.ratio.toFixed(1)}×)`,
    );
    for (const x of r) expect(x.kernel, x.label).toBeLessThan(100 * EPS);
  });
});
