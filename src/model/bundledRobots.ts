/**
 * The robots bundled with the site (public/robots, their sources and licences in the README): the
 * names a lesson figure's `robot=` takes, each with its URDF file (relative to the site's root, as
 * public/ is served) and the tip link the figure's chain ends at. Pure data, which the lesson schema
 * checks robot= against: the build reads the file from public/ (build/lessons/robots.ts) and writes
 * the chain it gives into the page (ROBOT_CHAINS_ID), which the page reads
 * (src/pages/lesson/robotFigures.ts) without the URDF reader.
 */

/**
 * The id of a lesson page's `<script type="application/json">` that holds the chain spec of each
 * bundled robot its `robot=` figures name, `{ name: ChainSpec }` (data: parsed, never run).
 */
export const ROBOT_CHAINS_ID = 'robot-chains';
export interface BundledRobot {
  /** The URDF file, relative to the site's root (and to public/ in the repository). */
  readonly file: string;
  /** The link the chain ends at: the hand or flange. */
  readonly tip: string;
  /** How the figure names it. */
  readonly title: string;
}

export const BUNDLED_ROBOTS = {
  panda: {
    file: 'robots/panda/panda_arm_hand.urdf',
    tip: 'panda_hand',
    title: 'Franka Emika Panda',
  },
  iiwa14: {
    file: 'robots/iiwa14/iiwa14_no_collision.urdf',
    tip: 'iiwa_link_ee',
    title: 'KUKA LBR iiwa 14',
  },
} as const satisfies Record<string, BundledRobot>;

export type BundledRobotName = keyof typeof BUNDLED_ROBOTS;
export const BUNDLED_ROBOT_NAMES = Object.keys(BUNDLED_ROBOTS) as BundledRobotName[];
