/**
 * The tree fields of the chain format (types.ts): joints[i].parent, effectors, tool with
 * effectors, root: 'floating'; every bad tree refused with a ChainSpecError whose message starts
 * with the field path; toChainSpec round trips; the Chain's tree fields and the jacobian() options.
 */
import { describe, expect, it } from 'vitest';
import {
  ChainSpecError,
  FLOATING_ROOT,
  MAX_EFFECTORS,
  MAX_JOINTS,
  createChain,
  toChainSpec,
} from '../../src/solver/chain.ts';
import { computeFrames, forwardKinematics, jacobian } from '../../src/solver/kinematics.ts';
import { presets } from '../../src/solver/presets.ts';
import { TREE_PRESETS, TREE_PRESET_NAMES } from '../../src/solver/treePresets.ts';
import type { ChainSpec, Vec3 } from '../../src/solver/types.ts';
import { randomTree } from '../helpers/referenceTreeFK.ts';

function specError(spec: unknown): ChainSpecError {
  try {
    createChain(spec);
  } catch (e) {
    expect(e).toBeInstanceOf(ChainSpecError);
    return e as ChainSpecError;
  }
  throw new Error('createChain accepted the spec');
}

const z: Vec3 = [0, 0, 1];
const ok = { axis: z, origin: { xyz: [0, 0, 0.5] as Vec3 } };
/** Four joints with the given parents (undefined: absent). */
const withParents = (...parents: unknown[]) => ({
  joints: parents.map((p) => (p === undefined ? ok : { ...ok, parent: p })),
});
const tree = (effectors: unknown, extra: object = {}) => ({
  joints: [ok, ok, { ...ok, parent: 0 }],
  effectors,
  ...extra,
});
const e = (name: unknown, parent: unknown, origin?: unknown) => ({
  name,
  parent,
  ...(origin === undefined ? {} : { origin }),
});

describe('bad trees: a ChainSpecError whose message starts with the field path', () => {
  const bad: [string, unknown, string, RegExp][] = [
    // parents
    [
      'a cycle (1 → 2 → 1)',
      withParents(undefined, 2, 1, 2),
      'joints[1].parent',
      /^must be an earlier joint's index, a whole number from 0 to 0, or null for a root: a parent must come before its child \(parent < 1\), which also rules out cycles \(got 2, a later joint: joints\[1\] → joints\[2\] → joints\[1\] is a cycle\)$/,
    ],
    [
      'a longer cycle (1 → 3 → 2 → 1)',
      withParents(undefined, 3, 1, 2),
      'joints[1].parent',
      /joints\[1\] → joints\[3\] → joints\[2\] → joints\[1\] is a cycle\)$/,
    ],
    [
      'a joint its own parent',
      withParents(undefined, undefined, 2, undefined),
      'joints[2].parent',
      /parent < 2\), which also rules out cycles \(got 2, the joint itself: a cycle\)$/,
    ],
    [
      'a later parent, no cycle',
      withParents(undefined, 3, 0, 0),
      'joints[1].parent',
      /which also rules out cycles \(got 3, a later joint\)$/,
    ],
    [
      'a parent out of range',
      withParents(undefined, undefined, 9, undefined),
      'joints[2].parent',
      /from 0 to 1, or null for a root.*which also rules out cycles \(got 9; there are 4 joints\)$/,
    ],
    [
      'joint 0 with a parent',
      withParents(0, undefined, undefined, undefined),
      'joints[0].parent',
      /^must be null \(or absent\): joint 0 comes first, so it is a root; a parent must come before its child, which also rules out cycles \(got 0, the joint itself: a cycle\)$/,
    ],
    [
      'a negative parent',
      withParents(undefined, -1, undefined, undefined),
      'joints[1].parent',
      /which also rules out cycles \(got -1\)$/,
    ],
    [
      'a fractional parent',
      withParents(undefined, undefined, 0.5, undefined),
      'joints[2].parent',
      /\(got 0\.5\)$/,
    ],
    [
      'a parent given as a string',
      withParents(undefined, '0', undefined, undefined),
      'joints[1].parent',
      /\(got "0"\)$/,
    ],
    [
      'a parent given as an object',
      withParents(undefined, { index: 0 }, undefined, undefined),
      'joints[1].parent',
      /\(got an object\)$/,
    ],
    [
      'duplicate joint names in a tree',
      { joints: [{ ...ok, name: 'hip' }, ok, { ...ok, parent: 0, name: 'hip' }] },
      'joints[2].name',
      /^"hip" is used by an earlier joint; names must be unique$/,
    ],
    // effectors
    [
      'effectors not an array',
      tree({ name: 'hand', parent: 1 }),
      'effectors',
      /^must be an array of effectors \{ name, parent, origin\? \}$/,
    ],
    [
      'no effectors and no tool',
      tree([]),
      'effectors',
      /^must hold at least one effector \(or leave effectors out: then the chain has one, tool, on the last joint\)$/,
    ],
    [
      'an effector that is not an object',
      tree([e('a', 1), 'hand']),
      'effectors[1]',
      /^must be an object \{ name, parent, origin\? \}$/,
    ],
    [
      'an effector with no name',
      tree([{ parent: 1 }]),
      'effectors[0].name',
      /^is required: a string of at most 200 characters$/,
    ],
    [
      'an effector name not a string',
      tree([e(7, 1)]),
      'effectors[0].name',
      /^must be a string of at most 200 characters$/,
    ],
    [
      'an effector with no parent',
      tree([e('hand', 1), { name: 'foot' }]),
      'effectors[1].parent',
      /^is required: the index of the joint the effector is on, a whole number from 0 to 2$/,
    ],
    [
      'an effector with parent null',
      tree([e('hand', null)]),
      'effectors[0].parent',
      /^is required: the index of the joint the effector is on/,
    ],
    [
      'an effector parent out of range',
      tree([e('hand', 3)]),
      'effectors[0].parent',
      /^must be the index of a joint, a whole number from 0 to 2 \(got 3\)$/,
    ],
    ['an effector parent negative', tree([e('hand', -1)]), 'effectors[0].parent', /\(got -1\)$/],
    [
      'an effector parent fractional',
      tree([e('hand', 1.5)]),
      'effectors[0].parent',
      /\(got 1\.5\)$/,
    ],
    [
      'an effector parent as a string',
      tree([e('hand', '1')]),
      'effectors[0].parent',
      /\(got "1"\)$/,
    ],
    [
      'duplicate effector names',
      tree([e('hand', 1), e('foot', 2), e('hand', 2)]),
      'effectors[2].name',
      /^"hand" is used by an earlier effector; names must be unique$/,
    ],
    [
      'an effector named tool beside a tool',
      tree([e('tool', 1)], { tool: { xyz: [0, 0, 0.1] } }),
      'effectors[0].name',
      /^"tool" is the name of the effector that the spec's tool puts on the last joint; names must be unique/,
    ],
    [
      'an unknown effector field',
      tree([{ name: 'hand', parent: 1, offset: [0, 0, 1] }]),
      'effectors[0].offset',
      /^is not a known field \(known: name, parent, origin\)$/,
    ],
    [
      'a bad effector origin',
      tree([e('hand', 1, { xyz: [0, NaN, 0] })]),
      'effectors[0].origin.xyz',
      /^must be a finite 3-vector$/,
    ],
    [
      'an effector origin out of range',
      tree([e('hand', 1, { xyz: [0, 2e7, 0] })]),
      'effectors[0].origin.xyz[1]',
      /^must be within ±1e7 length units/,
    ],
    [
      'too many effectors',
      tree(Array.from({ length: MAX_EFFECTORS + 1 }, (_, k) => e(`e${k}`, 1))),
      'effectors',
      new RegExp(
        `^has ${MAX_EFFECTORS + 1} entries; at most ${MAX_EFFECTORS} effectors are supported$`,
      ),
    ],
    // the floating root
    [
      'root not fixed or floating',
      { root: 'free', joints: [ok] },
      'root',
      /^must be 'fixed' or 'floating' \(got "free"\)$/,
    ],
    [
      'a joint named like a floating-root joint',
      { root: 'floating', joints: [ok, { ...ok, name: 'root z' }] },
      'joints[1].name',
      /^"root z" is the name of a joint of the floating root \(root: 'floating'\); names must be unique$/,
    ],
    [
      'too many joints with a floating root',
      { root: 'floating', joints: new Array(MAX_JOINTS - 5).fill(ok) },
      'joints',
      new RegExp(
        `^has ${MAX_JOINTS - 5} entries; with root 'floating' \\(6 joints of its own\\) at most ${MAX_JOINTS - 6} are supported$`,
      ),
    ],
    [
      'a bad joint after a floating root keeps its own index',
      { root: 'floating', joints: [ok, { axis: [0, 0, 0] }] },
      'joints[1].axis',
      /^must be a non-zero, finite 3-vector$/,
    ],
    // unknown fields: a tree spec is told of the tree fields
    [
      'unknown top-level field in a tree spec',
      { joints: [ok], effectors: [e('a', 0)], effector: [] },
      'effector',
      /^is not a known field \(known: name, base, joints, tool, root, effectors\)$/,
    ],
    [
      'a misspelt tree field in a serial spec',
      { joints: [ok], efectors: [] },
      'efectors',
      /^is not a known field \(known: name, base, joints, tool, root, effectors\)$/,
    ],
    [
      'unknown joint field in a tree spec',
      { joints: [ok, { ...ok, parent: 0, limit: [0, 1] }] },
      'joints[1].limit',
      /^is not a known field \(known: name, type, axis, origin, limits, mimic, parent\)$/,
    ],
    [
      'a misspelt parent in a serial spec',
      { joints: [ok, { ...ok, parents: 0 }] },
      'joints[1].parents',
      /^is not a known field \(known: name, type, axis, origin, limits, mimic, parent\)$/,
    ],
  ];

  it.each(bad)('%s', (_what, spec, path, message) => {
    const err = specError(spec);
    expect(err.name).toBe('ChainSpecError');
    expect(err.path).toBe(path);
    expect(err.message.startsWith(`${path} `)).toBe(true);
    expect(err.message.slice(path.length + 1)).toMatch(message);
  });

  it('the serial unknown-field messages are as they were (tests/solver/chain.test.ts holds them too)', () => {
    expect(specError({ joints: [ok], joint: [ok] }).message).toBe(
      'joint is not a known field (known: name, base, joints, tool)',
    );
    expect(specError({ joints: [ok, { axes: z }] }).message).toBe(
      'joints[1].axes is not a known field (known: name, type, axis, origin, limits, mimic)',
    );
  });

  it('a range error in a tree names the effectors; after a floating root, the listed joint’s index', () => {
    // the scale s counts the effectors' offsets: all below MIN_SCALE
    const tiny = {
      joints: [{ axis: z }, { axis: z, parent: 0 }],
      effectors: [e('a', 0, { xyz: [1e-8, 0, 0] }), e('b', 1, { xyz: [0, 1e-8, 0] })],
    };
    expect(specError(tiny).message).toMatch(
      /^the chain's length scale s = Σ‖joints\[j\]\.origin\.xyz‖ \(j ≥ 1\) \+ Σ‖effectors\[e\]\.origin\.xyz‖ is 2e-8;/,
    );
    const slide = {
      root: 'floating',
      joints: [{ axis: z }, { type: 'prismatic', axis: [1, 0, 0], limits: [0, 9e6] }],
      effectors: [e('a', 1, { xyz: [0.1, 0, 0] })],
    };
    expect(specError(slide).message).toMatch(
      /^joints\[1\]\.limits put the chain out of the supported range/,
    );
  });
});

describe('the tree fields: defaults, the tool among the effectors, the floating root', () => {
  it('an absent parent is the joint before (joint 0: the base); null is a root on the base, and several roots are allowed', () => {
    const c = createChain({
      joints: [ok, ok, { ...ok, parent: 0 }, { ...ok, parent: null }, ok],
      effectors: [e('a', 1), e('b', 2), e('c', 4)],
    });
    expect(Array.from(c.parents)).toEqual([-1, 0, 0, -1, 3]);
    expect(c.spec.joints.map((j) => j.parent)).toEqual([null, 0, 0, null, 3]);
    expect(c.isTree).toBe(true);
    // the second root's subtree is farther from P_1 than its links: ‖joints[0].origin.xyz‖ is added to the reach
    expect(c.reach).toBeCloseTo(0.5 * 4 + 0 + 0.5, 14);
  });

  it('no effectors: the one effector "tool" on the last joint (identity when tool is absent); effectors and no tool: just those', () => {
    expect(createChain({ joints: [ok, ok] }).effectors.names).toEqual(['tool']);
    const c = createChain({ joints: [ok, ok, { ...ok, parent: 0 }] });
    expect(c.effectors.names).toEqual(['tool']);
    expect(Array.from(c.effectors.parents)).toEqual([2]);
    expect(c.isTree).toBe(true);
    const d = createChain(tree([e('left', 1), e('right', 2, { xyz: [0, 0, 0.1] })]));
    expect(d.effectors.names).toEqual(['left', 'right']);
    expect(d.spec.tool).toEqual(d.spec.effectors[0].origin);
  });

  it('tool and effectors: the tool is effector 0, named "tool", on the last joint, before the listed effectors', () => {
    const c = createChain(tree([e('left', 1), e('right', 0)], { tool: { xyz: [0, 0, 0.2] } }));
    expect(c.effectors.names).toEqual(['tool', 'left', 'right']);
    expect(Array.from(c.effectors.parents)).toEqual([2, 1, 0]);
    const fk = forwardKinematics(c, [0.1, 0.2, 0.3]);
    expect(fk.endFrame).toBe(fk.effectors[0].frame);
    // the tool sits 0.2 along joint 2's z: joint 2 hangs from joint 0 at 0.5 + 0.5
    expect(fk.effectors[0].position[2]).toBeCloseTo(1.2, 14);
    expect(fk.effectors.find((x) => x.name === 'right')!.position[2]).toBeCloseTo(0.5, 14);
    // an effectors list with an empty list and a tool: the tool alone, a serial chain
    expect(createChain({ joints: [ok, ok], effectors: [], tool: {} }).isTree).toBe(false);
  });

  it('root: floating expands into six ordinary joints (x, y, z prismatic; yaw, pitch, roll revolute), the listed joints after them', () => {
    const c = createChain({
      root: 'floating',
      joints: [ok, { ...ok, name: 'knee' }, { ...ok, parent: null }],
      effectors: [e('foot', 1)],
    });
    expect(c.n).toBe(9);
    expect(c.jointNames).toEqual([
      'root x',
      'root y',
      'root z',
      'root yaw',
      'root pitch',
      'root roll',
      'j1',
      'knee',
      'j3',
    ]);
    expect(FLOATING_ROOT.map((j) => j.name)).toEqual(c.jointNames.slice(0, 6));
    expect(Array.from(c.types)).toEqual([1, 1, 1, 0, 0, 0, 0, 0, 0]);
    expect(c.spec.joints.slice(0, 6).map((j) => j.axis)).toEqual([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [0, 0, 1],
      [0, 1, 0],
      [1, 0, 0],
    ]);
    // the listed roots hang from the floating root's last joint; the listed parents and the effector's are shifted by 6
    expect(Array.from(c.parents)).toEqual([-1, 0, 1, 2, 3, 4, 5, 6, 5]);
    expect(Array.from(c.effectors.parents)).toEqual([7]);
    expect(c.root).toBe('floating');
    expect(c.reach).toBe(Infinity);
    // a serial chain on a floating root stays on the serial path
    expect(createChain({ root: 'floating', joints: [ok, ok] }).isTree).toBe(false);
    // θ = (x, y, z, yaw, pitch, roll, …) moves and turns the whole tree: Trans(x, y, z)·Rz(yaw)
    const fk = forwardKinematics(c, [1, 2, 3, Math.PI / 2, 0, 0, 0, 0, 0]);
    const p = fk.frames[6];
    expect([p[12], p[13], p[14]]).toEqual([1, 2, 3.5]);
    expect(p[1]).toBeCloseTo(1, 15); // x-axis turned onto y
  });

  it('FLOATING_ROOT is frozen: its joints cannot be edited through the export', () => {
    expect(Object.isFrozen(FLOATING_ROOT)).toBe(true);
    expect(Object.isFrozen(FLOATING_ROOT[0])).toBe(true);
    expect(Object.isFrozen(FLOATING_ROOT[0].axis)).toBe(true);
  });

  it('the ancestor tests: isAncestor(j, k) on a joint’s path to the base (not itself), movesEffector(j, e) when j is e’s joint or an ancestor', () => {
    const c = createChain(TREE_PRESETS.ytree().spec);
    // trunk 0 → 1 → 2; left 3 → 4 → 5 from 2; right 6 → 7 → 8 from 2
    expect(c.isAncestor(0, 5)).toBe(true);
    expect(c.isAncestor(2, 8)).toBe(true);
    expect(c.isAncestor(3, 8)).toBe(false);
    expect(c.isAncestor(5, 5)).toBe(false);
    expect(c.isAncestor(5, 3)).toBe(false);
    expect(c.isAncestor(-1, 3)).toBe(false);
    expect(c.isAncestor(0, 99)).toBe(false);
    expect([0, 1, 2, 3, 4, 5, 6, 7, 8].map((j) => c.movesEffector(j, 0))).toEqual([
      true,
      true,
      true,
      true,
      true,
      true,
      false,
      false,
      false,
    ]);
    expect([0, 1, 2, 3, 4, 5, 6, 7, 8].map((j) => c.movesEffector(j, 1))).toEqual([
      true,
      true,
      true,
      false,
      false,
      false,
      true,
      true,
      true,
    ]);
    expect(c.movesEffector(0, 2)).toBe(false);
    expect(c.effectorIndex('right tip')).toBe(1);
    expect(c.effectorIndex('nose')).toBe(-1);
    expect(Object.isFrozen(c.effectors)).toBe(true);
  });
});

describe('toChainSpec of trees', () => {
  it('a serial chain comes back in the serial format, no tree fields', () => {
    const out = toChainSpec(createChain(presets.arm7().spec).spec);
    expect(Object.keys(out)).toEqual(['name', 'base', 'joints', 'tool']);
    for (const j of out.joints) expect('parent' in j).toBe(false);
  });

  it.each([
    ...TREE_PRESET_NAMES.map((k): [string, ChainSpec] => [k, TREE_PRESETS[k]().spec]),
    [
      'a tree with a tool and effectors',
      tree([e('left', 1), e('right', 0)], { tool: { xyz: [0, 0, 0.2] } }) as ChainSpec,
    ],
    ...[101, 103, 105, 107].map((seed): [string, ChainSpec] => [
      `random tree (seed ${seed})`,
      randomTree(seed),
    ]),
  ])('%s: createChain(toChainSpec(spec)) is the same chain, and survives JSON', (_name, spec) => {
    const a = createChain(spec);
    const back = toChainSpec(a.spec);
    const b = createChain(JSON.parse(JSON.stringify(back)));
    // (renormalizing a unit axis may move its last bit, for serial chains as well: axes to 1e-15)
    const noAxes = (x: unknown) =>
      JSON.parse(JSON.stringify(x, (k, v) => (k === 'axis' ? undefined : v)));
    expect(noAxes(b.spec)).toEqual(noAxes(a.spec));
    b.spec.joints.forEach((j, i) =>
      j.axis.forEach((c, k) => expect(Math.abs(c - a.spec.joints[i].axis[k])).toBeLessThan(1e-15)),
    );
    expect(Array.from(b.parents)).toEqual(Array.from(a.parents));
    expect(b.effectors.names).toEqual(a.effectors.names);
    expect(noAxes(toChainSpec(b.spec))).toEqual(noAxes(back));
  });
});

describe('jacobian(): the options argument, and the old out argument', () => {
  const chain = createChain(TREE_PRESETS.ytree().spec);
  const theta = TREE_PRESETS.ytree().home;
  const n = chain.n;

  it('a Float64Array third argument is still `out`; { out } is the same', () => {
    const serial = createChain(presets.arm7().spec),
      th = presets.arm7().home;
    const out = new Float64Array(6 * 7);
    expect(jacobian(serial, th, out)).toBe(out);
    const out2 = new Float64Array(6 * 7);
    expect(jacobian(serial, th, { out: out2 })).toBe(out2);
    expect(Array.from(out2)).toEqual(Array.from(out));
    const treeOut = new Float64Array(3 * 2 * n);
    expect(jacobian(chain, theta, { rows: 'position', out: treeOut })).toBe(treeOut);
  });

  it('the defaults: every effector, pose rows', () => {
    expect(jacobian(chain, theta).length).toBe(6 * 2 * n);
    expect(Array.from(jacobian(chain, theta, {}))).toEqual(
      Array.from(jacobian(chain, theta, { effectors: 'all', rows: 'pose' })),
    );
  });

  it.each([
    [
      'an unknown effector',
      { effectors: ['left tip', 'nose'] },
      /^effectors\[1\]: the chain "ytree" has no effector named "nose" \(it has: left tip, right tip\)$/,
    ],
    [
      'an effector listed twice',
      { effectors: ['left tip', 'left tip'] },
      /^effectors\[1\]: "left tip" is listed twice$/,
    ],
    ['no effectors', { effectors: [] }, /^effectors must name at least one effector/],
    [
      'effectors not a list',
      { effectors: 'left tip' },
      /^effectors must be 'all' or an array of effector names/,
    ],
    [
      'bad rows',
      { rows: 'velocity' },
      /^jacobian: rows must be 'position' or 'pose' \(got velocity\)$/,
    ],
    [
      'out too short',
      { rows: 'pose', out: new Float64Array(6 * n) },
      new RegExp(
        `^jacobian: out has ${6 * n} entries, 12×${n} = ${12 * n} are needed \\(2 effectors, 6 rows each\\)$`,
      ),
    ],
    ['out not an array', { out: 5 }, /^jacobian: out must be a Float64Array$/],
    [
      'options not an object',
      7,
      /^jacobian: the third argument must be a Float64Array \(out\) or options/,
    ],
  ])('%s: a RangeError that says so', (_what, options, message) => {
    expect(() => jacobian(chain, theta, options as never)).toThrow(RangeError);
    expect(() => jacobian(chain, theta, options as never)).toThrow(message);
  });

  it('the serial out-too-short message is as it was', () => {
    expect(() =>
      jacobian(createChain(presets.arm7().spec), presets.arm7().home, new Float64Array(5)),
    ).toThrow(/^jacobian: out has 5 entries, 6×7 = 42 are needed$/);
  });

  it('computeFrames of a tree refuses a frames buffer without room for every effector', () => {
    expect(() => computeFrames(chain, theta, new Float64Array(16 * (n + 1)))).toThrow(
      /^computeFrames: frames has 160 entries; the chain "ytree" needs 16·\(n \+ m\) = 16·\(9 \+ 2\) = 176/,
    );
  });
});
