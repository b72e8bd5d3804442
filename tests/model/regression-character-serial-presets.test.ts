/**
 * Regression (issue 20, one preset registry): the character page's model opens every preset of
 * the one registry, the serial chains too (a tree with one effector, the tool), where it knew the
 * trees alone. Each serial preset shows its tool with a finite κ from the serial task rows, a
 * dragged goal (FK of home + 0.2 rad: reachable) is reached, and a key that names nothing is
 * refused with the keys there are, the preset shown kept.
 */
import { describe, expect, it } from 'vitest';
import { CHARACTER_PRESETS, CharacterModel } from '../../src/model/characterModel.ts';
import {
  FIXED_PRESETS,
  TREE_PRESET_NAMES,
  createChain,
  forwardKinematics,
  presetByKey,
} from '../../src/solver/index.ts';

describe('regression: the character model opens the serial presets too (issue 20)', () => {
  it('its presets are the one registry’s: the trees, then every fixed serial preset and the default snake', () => {
    expect([...CHARACTER_PRESETS]).toEqual([...TREE_PRESET_NAMES, ...FIXED_PRESETS, 'snake-20']);
  });

  it.each([...FIXED_PRESETS, 'snake-12'] as const)(
    '%s: one effector, tool, a finite κ, and a dragged goal reached',
    (key) => {
      const m = new CharacterModel('humanoid');
      m.setPreset(key);
      const s = m.state();
      expect(s.preset).toBe(key);
      expect(s.effectors.map((e) => e.name)).toEqual(['tool']);
      expect(Number.isFinite(s.record.kappa)).toBe(true);
      // the panel's "J is m × n: k rows for tool" agrees with itself (planar chains: 2 rows)
      expect(s.rowBlocks.reduce((a, b) => a + b.rows, 0)).toBe(s.rows);
      expect(s.rowBlocks[0].rows).toBe(s.chain.planar ? 2 : 3);
      const p = presetByKey(key);
      const goal = forwardKinematics(
        createChain(p.spec),
        p.home.map((t) => t + 0.2),
      ).position;
      m.setGoal('tool', goal);
      m.settle();
      const after = m.state();
      expect(after.record.status).toBe('converged');
      expect(after.effectors[0].error).toBeLessThan(1e-6);
    },
  );

  it('a key that names nothing is refused, naming the keys, and the preset shown stays', () => {
    const m = new CharacterModel('luxo');
    expect(() => m.setPreset('arm8' as never)).toThrow(
      /preset must be one of ytree.*arm7.*snake-N/,
    );
    expect(m.state().preset).toBe('luxo');
  });
});
