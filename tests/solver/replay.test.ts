import { describe, expect, it } from 'vitest';
import {
  createChain,
  presets,
  replayGoalPath,
  replayToCSV,
  replayToJSON,
  solveIK,
  type Vec3,
} from '../../src/solver/index.ts';

describe('replaying a goal path through a singularity, per method', () => {
  // planar2 (reach 1.7): the goal slides out along +x past the reach and back, in 60 samples, so
  // the arm straightens (σ_min → 0) and has to bend again
  const chain = createChain(presets.planar2().spec);
  const start = [0, 0.6];
  const path: Vec3[] = Array.from({ length: 60 }, (_, i) => [
    1.62 + 0.1 * Math.sin((Math.PI * i) / 59),
    0.02,
    0,
  ]);
  const methods = [
    { label: 'pinv', options: { method: 'pinv' as const, maxJointStep: Infinity } },
    {
      label: 'dls λ=0.1',
      options: {
        method: 'dls' as const,
        lambda: 0.1,
        variableDamping: false,
        maxJointStep: Infinity,
      },
    },
  ];

  it('is deterministic: the same rows twice', () => {
    const a = replayToJSON(replayGoalPath(chain, start, path, methods, 2));
    const b = replayToJSON(replayGoalPath(chain, start, path, methods, 2));
    expect(a).toBe(b);
  });

  it('shows the lecture’s point: DLS keeps the peak ‖dΘ‖ far below the pseudoinverse’s near the singularity', () => {
    const rows = replayGoalPath(chain, start, path, methods, 1);
    expect(rows).toHaveLength(2 * path.length);
    const peak = (label: string) =>
      Math.max(...rows.filter((r) => r.label === label).map((r) => r.record.dThetaRequestedNorm));
    // measured: 64 rad against 0.33 rad in one step
    expect(peak('pinv')).toBeGreaterThan(50 * peak('dls λ=0.1'));
    expect(peak('dls λ=0.1')).toBeLessThan(0.5);
  });

  it('exports one CSV line per iteration with θ columns, and JSON with the same rows', () => {
    const rows = replayGoalPath(chain, start, path.slice(0, 5), methods, 1);
    const csv = replayToCSV(rows, chain.n).trim().split('\n');
    expect(csv[0].split(',')).toContain('theta_2');
    expect(csv).toHaveLength(1 + rows.length);
    const json = JSON.parse(replayToJSON(rows));
    expect(json).toHaveLength(rows.length);
    expect(json[0].method).toBe('pinv');
    // the exported θ is the record's θ after the step
    expect(json[3].theta).toEqual(Array.from(rows[3].record.theta));
  });

  it('rejects a bad stepsPerGoal and never changes the caller’s start', () => {
    expect(() => replayGoalPath(chain, start, path, methods, 0)).toThrow(/stepsPerGoal/);
    expect(start).toEqual([0, 0.6]);
    void solveIK;
  });
});
