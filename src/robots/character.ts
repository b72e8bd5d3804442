/**
 * A real robot as a character (issue 23): a URDF file read by chainFromURDF with `tips`, a tree
 * with one effector per tip link, each a goal of the character page. Pure TypeScript, no DOM (the
 * tests run it in Node); the page loads it on demand (src/pages/character/urdfBox.ts).
 *
 * The base. A URDF file has no joint to the world: its root link (a quadruped's body) is where the
 * file's frames start. 'fixed' holds the root link where the URDF puts it, as Orocos KDL and the
 * ROS tools read the file: each leg is then a chain of its own and the stacked J is block-diagonal
 * (a foot's goal moves only its own leg). 'floating' puts the solver's six free root joints
 * (x, y, z, yaw, pitch, roll: src/solver/chain.ts FLOATING_ROOT) before the root link, as the
 * humanoid preset stands: the body can move and turn, so a foot's goal moves the body too while
 * the other feet's goals hold, and those six columns couple the legs in J. A walking robot's body
 * is free, which is why the bundled quadruped opens floating; any other file opens fixed unless
 * asked (`base=floating`).
 */
import { defaultTips, chainFromURDF, parseURDF } from './urdf.ts';
import { createChain, FLOATING_ROOT_DOF, type Chain } from '../solver/index.ts';
import type { CustomCharacter } from '../model/characterModel.ts';
import { defaultStart } from '../model/startPose.ts';

export type URDFBase = 'fixed' | 'floating';
export const URDF_BASES: readonly URDFBase[] = ['fixed', 'floating'];

/** A robot this site bundles for the character page: where it is, its tips, base and home pose. */
export interface BundledCharacter {
  readonly label: string;
  /** The file's address, relative to the site's root (public/). */
  readonly address: string;
  readonly tips: readonly string[];
  readonly base: URDFBase;
  /** Joint values (rad, m) by joint name; the joints not named start as defaultHome says. */
  readonly home: Readonly<Record<string, number>>;
}

/**
 * The Solo 12 quadruped (public/robots/solo12/NOTICE.txt): its four feet, on a floating base, in
 * the SRDF's "standing" pose (example-robot-data's solo.srdf: root z 0.235 m puts the feet on
 * z = 0, the hips ±0.1, the front knees bent back, the hind knees forward).
 */
export const SOLO12: BundledCharacter = {
  label: 'Solo 12 quadruped, its four feet (12 joints)',
  address: 'robots/solo12/solo12.urdf',
  tips: ['FL_FOOT', 'FR_FOOT', 'HL_FOOT', 'HR_FOOT'],
  base: 'floating',
  home: {
    'root z': 0.235,
    FL_HAA: 0.1,
    FL_HFE: 0.8,
    FL_KFE: -1.6,
    FR_HAA: -0.1,
    FR_HFE: 0.8,
    FR_KFE: -1.6,
    HL_HAA: 0.1,
    HL_HFE: -0.8,
    HL_KFE: 1.6,
    HR_HAA: -0.1,
    HR_HFE: -0.8,
    HR_KFE: 1.6,
  },
};
export const BUNDLED_CHARACTERS: readonly BundledCharacter[] = [SOLO12];

/** The bundled robot at this address (as written, or with a leading ./ or /), if any. */
export function bundledAt(address: string): BundledCharacter | undefined {
  const a = address.replace(/^\.?\//, '');
  return BUNDLED_CHARACTERS.find((b) => b.address === a);
}

/**
 * The home pose: `home`'s value for each joint it names; otherwise 0 for the floating root's six
 * joints (the root link where the file puts it) and the pages' start for the others
 * (defaultStart: 0.3 rad, clamped into the limits). Throws a RangeError for a name the chain does
 * not have, or a value outside its joint's limits.
 */
export function defaultHome(
  chain: Chain,
  floating: boolean,
  home: Readonly<Record<string, number>> = {},
): Float64Array {
  const start = defaultStart(chain);
  const out = Float64Array.from(start, (x, j) => (floating && j < FLOATING_ROOT_DOF ? 0 : x));
  for (const [name, value] of Object.entries(home)) {
    const j = chain.jointNames.indexOf(name);
    if (j < 0)
      throw new RangeError(`the home pose names a joint ${name} that ${chain.name} has not`);
    if (!(value >= chain.lower[j] && value <= chain.upper[j]))
      throw new RangeError(
        `the home pose's ${name} = ${value} is outside its limits [${chain.lower[j]}, ${chain.upper[j]}]`,
      );
    out[j] = value;
  }
  return out;
}

export interface URDFCharacterOptions {
  /** The tip links (default: defaultTips, the leaves a chain can end on). */
  readonly tips?: readonly string[];
  readonly base: URDFBase;
  /** Joint values by name; the names the chain has not (another tip's, the root's) are left out. */
  readonly home?: Readonly<Record<string, number>>;
}

/** The character's key for a robot name: `urdf-` and the name, kept to letters, digits, - and _. */
export function urdfCharacterKey(robotName: string): string {
  return `urdf-${robotName.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 60) || 'robot'}`;
}

/**
 * The URDF text as a character: chainFromURDF(text, {tips}) (its URDFError names the element and
 * line, or the tip that is not a link), on the base asked for, at its home pose.
 */
export function urdfCharacter(
  text: string,
  options: URDFCharacterOptions,
): { custom: CustomCharacter; tips: string[]; robotName: string } {
  const robot = parseURDF(text);
  const tips = options.tips ? [...options.tips] : defaultTips(robot);
  const spec = chainFromURDF(text, { tips });
  const floating = options.base === 'floating';
  const chain = createChain(floating ? { ...spec, root: 'floating' } : spec);
  return {
    custom: {
      key: urdfCharacterKey(robot.name),
      chain,
      home: defaultHome(
        chain,
        floating,
        // a bundled pose names every joint of every tip and the root: the chain's own are kept
        options.home &&
          Object.fromEntries(
            Object.entries(options.home).filter(([k]) => chain.jointNames.includes(k)),
          ),
      ),
    },
    tips,
    robotName: robot.name,
  };
}
