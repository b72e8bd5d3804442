/**
 * The tree presets (a module of its own, so that the pages that pose no tree do not load them):
 * the Y tree and the double Y after Buss & Kim, the humanoid, and the lamp on a floating base.
 */
import { type Preset, presets } from './presets.ts';
import type { ChainSpec, JointSpec, Vec3 } from './types.ts';

// ---------------------------------------------------------------------------------------------
// Tree presets. They are not in presets.ts's `presets` table on purpose: the playground's chain
// menu, the URL's preset keys and the end-to-end tests enumerate that table (PRESET_NAMES,
// FIXED_PRESETS), and the playground's serial IKSolver drives one effector: the character page
// (src/pages/character, with IKSolver.setGoals) is where the tree presets are posed.
// ---------------------------------------------------------------------------------------------

const deg = Math.PI / 180;
const X: Vec3 = [1, 0, 0],
  Y: Vec3 = [0, 1, 0],
  Z: Vec3 = [0, 0, 1];

/**
 * After Buss & Kim's "Y" test tree (Selectively damped least squares for inverse kinematics,
 * 2005): a trunk of three joints that splits into two branches of three joints, each ending in an
 * effector. The branches leave the trunk's top sideways, and each has a skew last axis, so that
 * the tree is spatial. Lengths in metres.
 */
function ytree(): Preset {
  const skew: Vec3 = [Math.sqrt(14) / 8, 1 / 8, 7 / 8];
  const branch = (side: 'left' | 'right', at: number): JointSpec[] => {
    const sy = side === 'left' ? 1 : -1;
    return [
      { name: `${side} fork`, parent: at, axis: X, origin: { xyz: [0, 0.25 * sy, 0.2] } },
      { name: `${side} middle`, axis: Z, origin: { xyz: [0, 0.2 * sy, 0.35] } },
      {
        name: `${side} top`,
        axis: [skew[0], skew[1] * sy, skew[2]],
        origin: { xyz: [0, 0.1 * sy, 0.35] },
      },
    ];
  };
  const spec: ChainSpec = {
    name: 'ytree',
    joints: [
      { name: 'trunk base', axis: Z, origin: { xyz: [0, 0, 0.1] } },
      { name: 'trunk middle', axis: X, origin: { xyz: [0, 0, 0.4] } },
      { name: 'trunk top', axis: Y, origin: { xyz: [0, 0, 0.4] } },
      ...branch('left', 2),
      ...branch('right', 2),
    ],
    effectors: [
      { name: 'left tip', parent: 5, origin: { xyz: [0, 0, 0.3] } },
      { name: 'right tip', parent: 8, origin: { xyz: [0, 0, 0.3] } },
    ],
  };
  return {
    spec,
    home: [0.2, 0.15, -0.1, 0.5, 0.3, 0.4, -0.5, -0.3, 0.2],
    description:
      'A Y-shaped tree after Buss & Kim: a trunk of 3 joints splitting into two branches of 3, an effector at each tip.',
  };
}

/**
 * A double Y, after Buss & Kim's second tree: a trunk of two joints splits into two branches of
 * two joints, and each of those into two twigs of two joints: 14 joints, 4 effectors.
 */
function doubley(): Preset {
  const joints: JointSpec[] = [
    { name: 'trunk base', axis: Z, origin: { xyz: [0, 0, 0.1] } },
    { name: 'trunk top', axis: X, origin: { xyz: [0, 0, 0.5] } },
  ];
  const effectors: { name: string; parent: number; origin: { xyz: Vec3 } }[] = [];
  for (const [side, sy] of [
    ['left', 1],
    ['right', -1],
  ] as const) {
    const fork = joints.length;
    joints.push(
      {
        name: `${side} fork`,
        parent: 1,
        axis: Y,
        origin: { xyz: [0, 0.2 * sy, 0.3], rpy: [-0.5 * sy, 0, 0] },
      },
      { name: `${side} branch`, axis: X, origin: { xyz: [0, 0, 0.35] } },
    );
    for (const [twig, tx] of [
      ['front', 1],
      ['back', -1],
    ] as const) {
      joints.push(
        {
          name: `${side} ${twig} fork`,
          parent: fork + 1,
          axis: Y,
          origin: { xyz: [0.15 * tx, 0, 0.25], rpy: [0, 0.5 * tx, 0] },
        },
        { name: `${side} ${twig} twig`, axis: [1, 0, 1], origin: { xyz: [0, 0, 0.25] } },
      );
      effectors.push({
        name: `${side} ${twig} tip`,
        parent: joints.length - 1,
        origin: { xyz: [0, 0, 0.2] },
      });
    }
  }
  return {
    spec: { name: 'doubley', joints, effectors },
    home: [0.1, 0.2, 0.3, -0.2, 0.4, 0.3, -0.4, 0.2, -0.3, 0.2, 0.3, -0.3, 0.4, 0.2],
    description:
      'A double Y after Buss & Kim: a trunk, two branches, four twigs, an effector at each twig (14 joints, 4 effectors).',
  };
}

/**
 * A small humanoid on a floating root (six free joints: the pelvis can move and turn anywhere):
 * a spine of three joints (lumbar, thorax, neck) to the head; two arms (shoulder ×3, elbow,
 * wrist ×2) from the thorax; two legs (hip ×3, knee, ankle ×2) from the pelvis. Effectors on the
 * head, the hands and the feet. 27 joints after the root's 6, with human-like limits. z is up,
 * x forward.
 */
function humanoid(): Preset {
  const joints: JointSpec[] = [
    { name: 'lumbar', axis: Y, origin: { xyz: [0, 0, 0.1] }, limits: [-30 * deg, 60 * deg] },
    { name: 'thorax', axis: Z, origin: { xyz: [0, 0, 0.25] }, limits: [-45 * deg, 45 * deg] },
    { name: 'neck', axis: Y, origin: { xyz: [0, 0, 0.3] }, limits: [-45 * deg, 45 * deg] },
  ];
  const effectors: { name: string; parent: number; origin: { xyz: Vec3 } }[] = [
    { name: 'head', parent: 2, origin: { xyz: [0, 0, 0.2] } },
  ];
  for (const [side, sy] of [
    ['left', 1],
    ['right', -1],
  ] as const) {
    const at = joints.length;
    joints.push(
      {
        name: `${side} shoulder pitch`,
        parent: 1,
        axis: Y,
        origin: { xyz: [0, 0.2 * sy, 0.22] },
        limits: [-180 * deg, 60 * deg],
      },
      {
        name: `${side} shoulder roll`,
        axis: X,
        limits: [-20 * deg, 170 * deg].map((l) => l * sy).sort((a, b) => a - b) as [number, number],
      },
      { name: `${side} shoulder yaw`, axis: Z, limits: [-90 * deg, 90 * deg] },
      { name: `${side} elbow`, axis: Y, origin: { xyz: [0, 0, -0.3] }, limits: [-150 * deg, 0] },
      {
        name: `${side} wrist pitch`,
        axis: Y,
        origin: { xyz: [0, 0, -0.25] },
        limits: [-70 * deg, 70 * deg],
      },
      { name: `${side} wrist roll`, axis: X, limits: [-60 * deg, 60 * deg] },
    );
    effectors.push({ name: `${side} hand`, parent: at + 5, origin: { xyz: [0, 0, -0.08] } });
  }
  for (const [side, sy] of [
    ['left', 1],
    ['right', -1],
  ] as const) {
    const at = joints.length;
    joints.push(
      {
        name: `${side} hip pitch`,
        parent: null,
        axis: Y,
        origin: { xyz: [0, 0.1 * sy, -0.05] },
        limits: [-120 * deg, 30 * deg],
      },
      {
        name: `${side} hip roll`,
        axis: X,
        limits: [-30 * deg, 45 * deg].map((l) => l * sy).sort((a, b) => a - b) as [number, number],
      },
      { name: `${side} hip yaw`, axis: Z, limits: [-40 * deg, 40 * deg] },
      { name: `${side} knee`, axis: Y, origin: { xyz: [0, 0, -0.42] }, limits: [0, 150 * deg] },
      {
        name: `${side} ankle pitch`,
        axis: Y,
        origin: { xyz: [0, 0, -0.4] },
        limits: [-45 * deg, 30 * deg],
      },
      { name: `${side} ankle roll`, axis: X, limits: [-25 * deg, 25 * deg] },
    );
    effectors.push({ name: `${side} foot`, parent: at + 5, origin: { xyz: [0.06, 0, -0.07] } });
  }
  return {
    spec: { name: 'humanoid', base: { xyz: [0, 0, 0.95] }, root: 'floating', joints, effectors },
    home: [
      0,
      0,
      0,
      0.2,
      0,
      0, // the floating root: x, y, z, yaw, pitch, roll
      0.1,
      0,
      0, // lumbar, thorax, neck
      -0.4,
      0.3,
      0,
      -0.8,
      0,
      0, // left arm: shoulder pitch, roll, yaw, elbow, wrist pitch, roll
      -0.4,
      -0.3,
      0,
      -0.8,
      0,
      0, // right arm
      -0.3,
      0.05,
      0,
      0.5,
      -0.2,
      0, // left leg: hip pitch, roll, yaw, knee, ankle pitch, roll
      -0.3,
      -0.05,
      0,
      0.5,
      -0.2,
      0, // right leg
    ],
    description:
      'A small humanoid on a floating root: spine to head, two arms, two legs; effectors on the head, hands and feet.',
  };
}

/**
 * The lamp of presets.ts on a floating base (issue 12, item 4): the same turntable, hinges and
 * shade, after six free joints, so that the whole lamp can move and turn, and hop like Luxo Jr.
 * Two effectors: the shade (the lamp's tool) and the foot, the base plate's centre on the
 * turntable's axis, so that the foot can be pinned while the shade is dragged.
 */
function luxo(): Preset {
  const lamp = presets.lamp();
  const [turntable, ...rest] = lamp.spec.joints;
  return {
    spec: {
      name: 'luxo',
      root: 'floating',
      joints: [{ ...turntable, parent: null }, ...rest],
      effectors: [
        { name: 'shade', parent: 3, origin: lamp.spec.tool ?? {} },
        // on the turntable's axis, down at the base plate: the turntable's turn does not move it
        { name: 'foot', parent: 0, origin: { xyz: [0, 0, -0.05] } },
      ],
    },
    home: [0, 0, 0, 0, 0, 0, ...lamp.home],
    description:
      'The desk lamp on a floating base, so that it can hop like Luxo Jr.: effectors on the shade and the foot.',
  };
}

/** The tree presets, by name (not in presets.ts's `presets`: see above). */
export const TREE_PRESETS = { ytree, doubley, humanoid, luxo };
export type TreePresetName = keyof typeof TREE_PRESETS;
export const TREE_PRESET_NAMES = Object.keys(TREE_PRESETS) as TreePresetName[];
