/**
 * IK on the bundled quadruped as the character page poses it (issue 23): the Solo 12 read with
 * its four feet as tips (src/robots/character.ts), in the page's one model and solver
 * (CharacterModel: IKModel's several-goal DLS, λ = 0.05 × reach, its defaults), from the SRDF's
 * standing pose, toward FK-made goals: each foot's position in the FK of a random joint vector.
 * A success is every foot's goal reached (the model's status 'reached' for all four: ‖G − E‖
 * below its tolerance), checked again from the returned θ alone (FK recomputed here).
 *
 * Two sets of poses, for both bases (fixed: the body where the URDF puts it; floating: the
 * solver's six free root joints, at their home values in the FK-made poses):
 *  - "near": the standing pose + uniform ±NEAR_SPREAD rad at every leg joint (the steps a user
 *    drags);
 *  - "anywhere": every leg joint uniform in [−π, π] (the URDF's limits are ±10 rad, so this is the
 *    whole of each foot's workspace, folded legs and feet above the body included).
 *
 * Each set runs with the page's defaults and with its safeguard "error-scaled damping" on (esd).
 *
 * Measured (December 2026, mulberry32(2323), 200 poses each, to the model's tolerance 1e-7 m;
 * the bars below are set at or under these):
 *   fixed near 200/200 (esd 200/200), floating near 200/200 (200/200),
 *   fixed anywhere 120/200 (esd 144/200: the rest stalled in a local minimum, one leg folded the
 *   wrong way, or ran out of iterations near a stretched knee), floating anywhere 200/200 (200/200):
 *   the body's six joints let a leg unfold out of what holds a fixed one.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { CharacterModel } from '../../src/model/characterModel.ts';
import { SOLO12, urdfCharacter } from '../../src/robots/character.ts';
import { FLOATING_ROOT_DOF, forwardKinematics, mulberry32 } from '../../src/solver/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const TEXT = readFileSync(`${ROOT}public/${SOLO12.address}`, 'utf8');
const POSES = 200;
/** The spread of the "near" poses about the standing pose, rad. */
const NEAR_SPREAD = 0.5;
/** The most iterations a solve gets (CharacterModel.settle's default). */
const MAX_ITERATIONS = 2000;
/** The fraction of poses each set must reach (under the measured fractions in the header). */
const BARS: Record<string, number> = {
  'fixed near': 1,
  'fixed near esd': 1,
  'floating near': 1,
  'floating near esd': 1,
  // a fixed body: each foot has its own 3-joint leg, and a goal across a folded leg is a local
  // minimum (stalled) or a slow approach past a stretched knee (the model's 500 iterations)
  'fixed anywhere': 0.55,
  'fixed anywhere esd': 0.65,
  'floating anywhere': 1,
  'floating anywhere esd': 1,
};

describe('IK on the Solo 12’s four feet, as the character page solves them', () => {
  for (const base of ['fixed', 'floating'] as const)
    for (const set of ['near', 'anywhere'] as const)
      for (const safeguard of [false, true])
        it(`${base} base, ${set}${safeguard ? ', error-scaled damping' : ''}: ${POSES} FK-made goals for the four feet`, () => {
          const c = urdfCharacter(TEXT, { tips: SOLO12.tips, base, home: SOLO12.home });
          const chain = c.custom.chain;
          const home = Float64Array.from(c.custom.home!);
          const legsFrom = base === 'floating' ? FLOATING_ROOT_DOF : 0;
          expect(chain.n).toBe(12 + legsFrom);
          const m = new CharacterModel('humanoid');
          m.setCustomCharacter(c.custom);
          m.setErrorScaledDamping(safeguard);
          expect(m.state().effectors.map((e) => e.name)).toEqual([...SOLO12.tips]);
          const rand = mulberry32(2323);
          let reached = 0,
            iterations = 0;
          /** How the failures ended (the model's status). */
          const failures: Record<string, number> = {};
          for (let g = 0; g < POSES; g++) {
            const target = Float64Array.from(home);
            for (let j = legsFrom; j < chain.n; j++)
              target[j] =
                set === 'near'
                  ? home[j] + NEAR_SPREAD * (2 * rand() - 1)
                  : Math.PI * (2 * rand() - 1);
            const goals = forwardKinematics(chain, target).effectors.map((e) => e.position);
            m.reset();
            SOLO12.tips.forEach((tip, e) =>
              m.setGoal(tip, [goals[e][0], goals[e][1], goals[e][2]]),
            );
            m.settle(MAX_ITERATIONS);
            const s = m.state();
            iterations += s.iteration;
            if (!s.effectors.every((e) => e.status === 'reached')) {
              failures[s.status] = (failures[s.status] ?? 0) + 1;
              continue;
            }
            // true from θ alone: every foot within the model's tolerance of its goal
            const feet = forwardKinematics(chain, s.theta).effectors;
            feet.forEach((f, e) =>
              expect(
                Math.hypot(
                  f.position[0] - goals[e][0],
                  f.position[1] - goals[e][1],
                  f.position[2] - goals[e][2],
                ),
                `${base} ${set} pose ${g}: ${f.name}`,
              ).toBeLessThan(s.tolerance),
            );
            reached++;
          }
          const name = `${base} ${set}${safeguard ? ' esd' : ''}`;
          console.log(
            `solo12 ${name}: ${reached}/${POSES} reached (${((100 * reached) / POSES).toFixed(1)} %) ` +
              `to ${m.state().tolerance} m, ${(iterations / POSES).toFixed(1)} iterations per pose on average; ` +
              `failures ${JSON.stringify(failures)}`,
          );
          expect(reached).toBeGreaterThanOrEqual(BARS[name] * POSES);
        });
});
