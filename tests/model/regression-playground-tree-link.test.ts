/**
 * Regression (issue 20): the playground's link of a tree. The playground refused tree presets
 * (“opens on the character page”); now it opens them on the one model, and its link carries every
 * effector's goal (goals=, a pinned one with its quaternion) and pins first. What depends on the
 * chain is checked against it (link.ts resolveForChain): the number of goals is the number of
 * effectors, their coordinates within the model's bound, and a serial chain's goal=, orient= and
 * CCD do not apply to a tree (each refused with a notice naming it; the rest of the link stays).
 */
import { describe, expect, it } from 'vitest';
import { resolveForChain } from '../../src/model/link.ts';
import { parseState } from '../../src/model/urlState.ts';

const read = (q: string) => resolveForChain(parseState(q));

describe('regression: the playground’s link of a tree (issue 20)', () => {
  it('a ytree link with its two goals, one pinned, and pins first is read whole', () => {
    const r = read(
      '?preset=ytree&goals=0.1,0.2,1.5_-0.3,0,1.2,0,0,0.6,0.8&pinsfirst=1&theta=0.1,0.2,0,0,0,0,0,0,0.3',
    );
    expect(r.notices).toEqual([]);
    expect(r.state.theta).toEqual([0.1, 0.2, 0, 0, 0, 0, 0, 0, 0.3]);
    expect(r.chain.isTree).toBe(true);
    expect(r.state.goals).toEqual([
      { position: [0.1, 0.2, 1.5], orientation: null },
      { position: [-0.3, 0, 1.2], orientation: [0, 0, 0.6, 0.8] },
    ]);
    expect(r.state.pinsFirst).toBe(true);
  });

  it('too few or too many goals for the tree, or a goal beyond the bound: refused naming goals; the goals stay on the effectors', () => {
    for (const q of [
      '?preset=ytree&goals=0,0,1',
      '?preset=ytree&goals=0,0,1_0,0,1_0,0,1',
      '?preset=ytree&goals=0,0,1_1e7,0,0',
    ]) {
      const r = read(q);
      expect(r.state.goals).toBeNull();
      expect(r.notices).toHaveLength(1);
      expect(r.notices[0]).toContain('“goals”');
    }
  });

  it('goal=, orient= and method=ccd on a tree: each refused by name, the rest kept', () => {
    const r = read('?preset=humanoid&goal=0,0,1&orient=0,0,0,1&method=ccd&lambda=0.1');
    expect(r.state.goal).toBeNull();
    expect(r.state.orient).toBeNull();
    expect(r.state.method).toBe('dls');
    expect(r.state.lambda).toBe(0.1);
    expect(r.notices.map((n) => /“(\w+)”/.exec(n)![1]).sort()).toEqual([
      'goal',
      'method',
      'orient',
    ]);
  });

  it('goals= on a serial chain is refused by name, and its goal kept', () => {
    const r = read('?preset=arm7&goal=0.3,0.2,0.5&goals=0,0,1&pinsfirst=1');
    expect(r.state.goals).toBeNull();
    expect(r.state.pinsFirst).toBe(false);
    expect(r.state.goal).toEqual([0.3, 0.2, 0.5]);
    expect(r.notices).toHaveLength(1);
    expect(r.notices[0]).toContain('“goals”');
  });
});
