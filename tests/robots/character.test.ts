/**
 * A URDF robot as a character (src/robots/character.ts) and CharacterModel's custom
 * characters: the tree chainFromURDF builds with the four feet as tips, the base (fixed or the
 * solver's floating root), the home pose by joint name, and the model's state for it (goals on the
 * feet, J's rows and columns, Reset, Undo of a character change), against FK computed here.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';
import {
  bundledAt,
  defaultHome,
  SOLO12,
  urdfCharacter,
  urdfCharacterKey,
} from '../../src/robots/character.ts';
import { URDFError } from '../../src/robots/index.ts';
import { FLOATING_ROOT_DOF, forwardKinematics } from '../../src/solver/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const TEXT = readFileSync(`${ROOT}public/${SOLO12.address}`, 'utf8');
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('urdfCharacter', () => {
  it('without tips the feet are the tips: the leaves of the Solo 12, in the file’s order', () => {
    const c = urdfCharacter(TEXT, { base: 'fixed' });
    expect(c.tips).toEqual(['FL_FOOT', 'FR_FOOT', 'HL_FOOT', 'HR_FOOT']);
    expect(c.custom.chain.effectors.names).toEqual(c.tips);
    expect(c.custom.chain.n).toBe(12);
    expect(c.custom.key).toBe('urdf-solo');
  });

  it('the floating base puts six root joints first; the standing pose puts the feet on z = 0', () => {
    const c = urdfCharacter(TEXT, { tips: SOLO12.tips, base: 'floating', home: SOLO12.home });
    const chain = c.custom.chain;
    expect(chain.n).toBe(12 + FLOATING_ROOT_DOF);
    expect(chain.jointNames.slice(0, 6)).toEqual([
      'root x',
      'root y',
      'root z',
      'root yaw',
      'root pitch',
      'root roll',
    ]);
    const home = Float64Array.from(c.custom.home!);
    expect(home[2]).toBe(0.235);
    expect(home[chain.jointNames.indexOf('FL_KFE')]).toBe(-1.6);
    // the SRDF's standing pose (root z 0.235 m): each foot's frame within 2 cm of the ground
    // (the foot link's frame is the contact sphere's centre, 1.6 cm up in the meshes)
    for (const e of forwardKinematics(chain, home).effectors)
      expect(Math.abs(e.position[2]), e.name).toBeLessThan(0.02);
    // the same legs on a fixed base: the feet 0.235 m lower, x and y the same
    const fixed = urdfCharacter(TEXT, {
      tips: SOLO12.tips,
      base: 'fixed',
      home: SOLO12.home,
    });
    const a = forwardKinematics(chain, home).effectors,
      b = forwardKinematics(fixed.custom.chain, fixed.custom.home!).effectors;
    a.forEach((e, i) =>
      expect(
        dist(e.position, [b[i].position[0], b[i].position[1], b[i].position[2] + 0.235]),
      ).toBeLessThan(1e-12),
    );
  });

  it('defaultHome: 0 at the root, 0.3 rad (clamped) elsewhere, the named joints as given; a bad name or value is refused', () => {
    const chain = urdfCharacter(TEXT, { base: 'floating' }).custom.chain;
    const h = defaultHome(chain, true, { FL_HFE: 0.5 });
    expect(Array.from(h.slice(0, 6))).toEqual([0, 0, 0, 0, 0, 0]);
    expect(h[chain.jointNames.indexOf('FL_HFE')]).toBe(0.5);
    expect(h[chain.jointNames.indexOf('HR_KFE')]).toBe(0.3);
    expect(() => defaultHome(chain, true, { knee: 1 })).toThrow(/names a joint knee/);
    expect(() => defaultHome(chain, true, { FL_HFE: 11 })).toThrow(
      /FL_HFE = 11 is outside its limits \[-10, 10\]/,
    );
  });

  it('a bundled pose gives the chain its own joints’ values: two feet on a fixed base take theirs', () => {
    const c = urdfCharacter(TEXT, {
      tips: ['FL_FOOT', 'HR_FOOT'],
      base: 'fixed',
      home: SOLO12.home,
    });
    expect(c.custom.chain.jointNames).toEqual([
      'FL_HAA',
      'FL_HFE',
      'FL_KFE',
      'HR_HAA',
      'HR_HFE',
      'HR_KFE',
    ]);
    expect(Array.from(c.custom.home!)).toEqual([0.1, 0.8, -1.6, -0.1, -0.8, 1.6]);
  });

  it('an unknown tip is refused naming it (a URDFError with the robot’s line)', () => {
    let err: unknown;
    try {
      urdfCharacter(TEXT, { tips: ['FL_FOOT', 'TAIL'], base: 'fixed' });
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(URDFError);
    expect((err as Error).message).toMatch(
      /^line 6: <robot name="solo"> has no <link name="TAIL"> to be the tip/,
    );
  });

  it('bundledAt finds the Solo 12 with or without ./ or /; urdfCharacterKey keeps the name safe', () => {
    expect(bundledAt('robots/solo12/solo12.urdf')).toBe(SOLO12);
    expect(bundledAt('./robots/solo12/solo12.urdf')).toBe(SOLO12);
    expect(bundledAt('/robots/solo12/solo12.urdf')).toBe(SOLO12);
    expect(bundledAt('robots/panda/panda_arm_hand.urdf')).toBeUndefined();
    expect(urdfCharacterKey('a b/c')).toBe('urdf-a_b_c');
    expect(urdfCharacterKey('')).toBe('urdf-robot');
  });
});

describe('CharacterModel.setCustomCharacter', () => {
  const floating = () =>
    urdfCharacter(TEXT, { tips: SOLO12.tips, base: 'floating', home: SOLO12.home }).custom;

  it('every foot a goal on its foot, J 12 × 18 (3 rows a foot), the preset field its key', () => {
    const m = new CharacterModel('humanoid');
    const c = floating();
    m.setCustomCharacter(c);
    const s = m.state();
    expect(s.preset).toBe('urdf-solo');
    expect(s.custom).toBe(true);
    expect(s.rows).toBe(12);
    expect(s.J.length).toBe(12 * 18);
    expect(s.rowBlocks).toEqual(SOLO12.tips.map((name) => ({ name, rows: 3 })));
    const fk = forwardKinematics(s.chain, c.home!).effectors;
    s.effectors.forEach((e, i) => {
      expect(dist(e.position, fk[i].position)).toBeLessThan(1e-14);
      expect(dist(e.goal, e.position)).toBeLessThan(1e-14);
    });
  });

  it('a dragged foot reaches its goal while the other feet stay; Reset brings the standing pose back', () => {
    const m = new CharacterModel('humanoid');
    m.setCustomCharacter(floating());
    const start = m.state().effectors.map((e) => Float64Array.from(e.position));
    const p = start[0];
    const goal: [number, number, number] = [p[0] + 0.05, p[1] + 0.02, p[2] + 0.06];
    m.setGoal('FL_FOOT', goal);
    m.settle();
    const s = m.state();
    expect(dist(s.effectors[0].position, goal)).toBeLessThan(s.tolerance);
    for (let e = 1; e < 4; e++)
      expect(dist(s.effectors[e].position, start[e])).toBeLessThan(s.tolerance);
    m.reset();
    expect(Array.from(m.state().theta)).toEqual(Array.from(floating().home!));
  });

  it('the keys are set aside with the character, and Undo brings the robot back with them', () => {
    const m = new CharacterModel('humanoid');
    m.setCustomCharacter(floating());
    m.setKey(0);
    m.setPreset('ytree');
    expect(m.droppedKeys()).toEqual({ preset: 'urdf-solo', keys: 1 });
    expect(m.undoPresetChange()).toBe(true);
    expect(m.state().preset).toBe('urdf-solo');
    expect(m.state().chain.n).toBe(18);
    expect(m.state().timeline.keys.length).toBe(1);
  });

  it('a bad key or home pose is refused and the character shown stays', () => {
    const m = new CharacterModel('ytree');
    const c = floating();
    expect(() => m.setCustomCharacter({ ...c, key: 'humanoid' })).toThrow(/must not be a preset/);
    expect(() => m.setCustomCharacter({ ...c, key: '' })).toThrow(/1 to 80 characters/);
    expect(() => m.setCustomCharacter({ ...c, home: [0, 1] })).toThrow(
      /has 2 values; urdf-solo has 18/,
    );
    expect(() => m.setCustomCharacter({ ...c, home: new Array(18).fill(NaN) })).toThrow(
      /home\[0\] \(root x\) is not a finite number/,
    );
    expect(m.state().preset).toBe('ytree');
    expect(m.state().custom).toBe(false);
  });
});
