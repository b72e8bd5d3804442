/**
 * Regression: one-shot calls build few buffers. Every typed array made with `new` creates an
 * ArrayBuffer, whose backing store lives outside the JS heap and costs about as much as a 3×7
 * SVD; `new SVDWorkspace()` made twenty (5 µs, measured) and IKSolver made two workspaces and two
 * records, so that solveIK() took 33 µs against 14 µs for a reused IKSolver (arm7, one process).
 * These check the structure that keeps them few: an unreserved workspace shares one empty
 * buffer, a reserved one keeps its Float64 buffers in one arena, and setGoal keeps the
 * constructor's record when the task rows do not change.
 */
import { describe, expect, it } from 'vitest';
import { IKSolver, SVDWorkspace, createChain, presets, svdInto } from '../../src/solver/index.ts';

const F64_FIELDS = [
  'U',
  'S',
  'V',
  'w',
  'q',
  'qPrev',
  'd',
  'rowMax',
  'colMax',
  'high',
  'highLog',
  'long',
  'offnessBuffer',
] as const;

describe('one-shot buffers', () => {
  it('an unreserved SVDWorkspace allocates no buffer of its own (all share one empty array)', () => {
    const a = new SVDWorkspace(),
      b = new SVDWorkspace();
    const buffers = new Set(F64_FIELDS.map((f) => a[f].buffer));
    expect(buffers.size).toBe(1);
    expect(a.U.buffer).toBe(b.U.buffer);
    expect(a.U.length).toBe(0);
  });

  it.each([
    [3, 7],
    [6, 7],
    [7, 6],
    [6, 20],
  ])('a workspace reserved for %i×%i keeps its Float64 buffers in one arena', (m, n) => {
    const ws = new SVDWorkspace();
    const a = Float64Array.from({ length: m * n }, (_, i) => Math.sin(1 + i * 0.7));
    svdInto(ws, a, m, n);
    // (U and qPrev/q swap on each call; all of them stay views of the one arena)
    const buffers = new Set(F64_FIELDS.map((f) => ws[f].buffer));
    expect(buffers.size).toBe(1);
    expect(ws.offnessBuffer.length).toBeGreaterThanOrEqual(ws.sweeps);
    // and the result is still the factorization (σ of the arena's S, reconstructing A)
    const k = Math.min(m, n);
    let err = 0;
    for (let r = 0; r < m; r++)
      for (let c = 0; c < n; c++) {
        let s = 0;
        for (let i = 0; i < k; i++) s += ws.U[r * k + i] * ws.S[i] * ws.V[c * k + i];
        err = Math.max(err, Math.abs(s - a[r * n + c]));
      }
    expect(err).toBeLessThan(1e-13 * ws.S[0]);
  });

  it('setGoal keeps the constructor’s record for position goals, and makes one for orientation goals', () => {
    const chain = createChain(presets.arm7().spec);
    const solver = new IKSolver(chain, presets.arm7().home);
    const first = (solver as unknown as { record: object }).record;
    solver.setGoal({ position: [0.3, 0.2, 0.5] });
    expect((solver as unknown as { record: object }).record).toBe(first);
    expect(solver.step().m).toBe(3);
    solver.setGoal({ position: [0.3, 0.2, 0.5], orientation: [0, 0, 0, 1] });
    expect((solver as unknown as { record: object }).record).not.toBe(first);
    expect(solver.step().m).toBe(6);
  });
});
