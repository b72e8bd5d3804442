/**
 * ChainSpec validation and the normalized Chain that the kinematics run on.
 *
 * createChain(spec) checks every field and throws a ChainSpecError whose message starts with
 * the field path (e.g. `joints[3].axis must be a non-zero, finite 3-vector`). Nothing in a spec
 * is ever evaluated: it is plain data, safe to take from a URL or a file.
 *
 * Trees (types.ts): the normalizer resolves every joint's parent (absent: i − 1), expands a
 * floating root into its six joints, and turns `tool` and `effectors` into one list of
 * effectors, so that the Chain and the kinematics see only joints, parents and effectors. A
 * serial chain normalizes as before, with parent(j) = j − 1 and the one effector `tool`.
 */
import type {
  ChainSpec,
  EffectorSpec,
  JointSpec,
  JointType,
  MimicSpec,
  Pose,
  RootType,
  Vec3,
} from './types.ts';
import { arenaViews, mat4FromPose, mat4Identity, mat4MultiplyAffine } from './linalg.ts';

/** Joint counts above this are refused (a URL or file could otherwise ask for any size). */
export const MAX_JOINTS = 512;
/** Effector counts above this are refused. */
export const MAX_EFFECTORS = 128;
const MAX_NAME_LENGTH = 200;

/**
 * The six joints that `root: 'floating'` puts before the listed ones:
 *   Trans(θ₀ e_x) · Trans(θ₁ e_y) · Trans(θ₂ e_z) · Rz(θ₃) · Ry(θ₄) · Rx(θ₅)
 * (URDF's RPY order: the root's orientation is RPY(roll θ₅, pitch θ₄, yaw θ₃)).
 */
export const FLOATING_ROOT: readonly {
  readonly name: string;
  readonly type: JointType;
  readonly axis: Vec3;
}[] = Object.freeze(
  [
    { name: 'root x', type: 'prismatic' as JointType, axis: [1, 0, 0] as Vec3 },
    { name: 'root y', type: 'prismatic' as JointType, axis: [0, 1, 0] as Vec3 },
    { name: 'root z', type: 'prismatic' as JointType, axis: [0, 0, 1] as Vec3 },
    { name: 'root yaw', type: 'revolute' as JointType, axis: [0, 0, 1] as Vec3 },
    { name: 'root pitch', type: 'revolute' as JointType, axis: [0, 1, 0] as Vec3 },
    { name: 'root roll', type: 'revolute' as JointType, axis: [1, 0, 0] as Vec3 },
  ].map((j) => Object.freeze({ ...j, axis: Object.freeze(j.axis) as Vec3 })),
);
/** The floating root's joint count. */
export const FLOATING_ROOT_DOF = 6;

// ---------------------------------------------------------------------------------------------
// The supported range of lengths (README, "Supported range"). Inside it the IK iteration meets
// its default tolerance 10⁻⁷·min(1, s) and every quantity stays finite; a spec outside it is
// refused here, with the field named, and the chain on screen stays.
// ---------------------------------------------------------------------------------------------

/**
 * The smallest supported length scale s (chainLengths: the sum of the fixed link lengths), and
 * the bound of the largest: every length in a spec (each component of base.xyz, origin.xyz and
 * tool.xyz, and a prismatic joint's limits) is within ±SUPPORTED_EXTENT, and the extent of the
 * whole chain (how far from the world origin any of its points can be) at most
 * SUPPORTED_EXTENT · min(1, s).
 *
 * Why 10⁷: E is computed to about an ulp of the extent X, ε·X with ε ≈ 2.2e-16 (the
 * pseudoinverse's error floor, measured in tests/solver/regression-scale-range.test.ts, is
 * 0.5–1.2 ε·X on snakes of 20 and 100 links and on arm7, from s = 10⁻⁶ to X = 10⁷), and the
 * default tolerance on ‖G − E‖ is 10⁻⁷·min(1, s) (options.ts). X ≤ 10⁷·min(1, s) keeps that
 * tolerance at 45 ε·X or more, well above the floor, so that a reachable goal is met and does
 * not end 'stalled'; it admits the travel of ±10⁶ of the issue's probes.
 * 10⁻⁶ keeps the scene legible (markers of 0.014·s, camera planes at s/100) and is the
 * playground's own floor. Lengths then span 13 decades: from a micrometre to 10⁴ km when the
 * unit is the metre.
 */
export const MIN_SCALE = 1e-6;
export const SUPPORTED_EXTENT = 1e7;
/**
 * The scale of a chain with no fixed lengths (every origin.xyz after the first joint and the tool
 * zero, so only prismatic joints can move E): 1, the length of its Jacobian's columns, its unit
 * axes. (It was the floor 10⁻⁹: maxStep 10⁻⁹ per iteration.)
 */
export const UNIT_SCALE = 1;

export class ChainSpecError extends Error {
  /** The field path, e.g. `joints[3].axis`. */
  readonly path: string;
  constructor(path: string, message: string) {
    super(path ? `${path} ${message}` : message);
    this.name = 'ChainSpecError';
    this.path = path;
  }
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/**
 * Refuse a key outside `allowed` and `tree`. The message lists the tree fields (`tree`) only when
 * the spec is a tree spec (`showTree`) or the unknown key looks like one of them, so that the
 * messages for serial chains stay as they were.
 */
function checkKeys(
  obj: Record<string, unknown>,
  allowed: readonly string[],
  path: string,
  tree: readonly string[] = [],
  showTree = false,
): void {
  for (const key of Object.keys(obj)) {
    if (!allowed.includes(key) && !tree.includes(key)) {
      const where = path ? `${path}.${key}` : key;
      const known =
        tree.length > 0 && (showTree || TREE_LIKE.test(key)) ? [...allowed, ...tree] : allowed;
      throw new ChainSpecError(where, `is not a known field (known: ${known.join(', ')})`);
    }
  }
}
/** A key that looks like a misspelt tree field (effectors, root, parent). */
const TREE_LIKE = /ef+ec|parent|root|float|tree/i;
const SPEC_KEYS = ['name', 'base', 'joints', 'tool'] as const,
  SPEC_TREE_KEYS = ['root', 'effectors'] as const;
const JOINT_KEYS = ['name', 'type', 'axis', 'origin', 'limits', 'mimic'] as const,
  JOINT_TREE_KEYS = ['parent'] as const;
const EFFECTOR_KEYS = ['name', 'parent', 'origin'] as const;

/** Every entry 0..len−1 a finite number (holes in a sparse array count as missing). */
function finiteArray(v: unknown, len: number): v is number[] {
  if (!Array.isArray(v) || v.length !== len) return false;
  for (let i = 0; i < len; i++)
    if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) return false;
  return true;
}

function finiteVec3(v: unknown, path: string, nonZero = false): Vec3 {
  if (!finiteArray(v, 3) || (nonZero && v[0] === 0 && v[1] === 0 && v[2] === 0)) {
    throw new ChainSpecError(path, `must be a ${nonZero ? 'non-zero, ' : ''}finite 3-vector`);
  }
  return [v[0], v[1], v[2]];
}

/** A short, safe description of a bad value for an error message (never evaluates it). */
export function describeValue(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (v === null || typeof v !== 'object') return String(typeof v === 'bigint' ? `${v}n` : v);
  return Array.isArray(v) ? 'an array' : 'an object';
}

function optionalName(v: unknown, path: string): string | undefined {
  if (v === undefined) return undefined;
  if (typeof v !== 'string' || v.length > MAX_NAME_LENGTH) {
    throw new ChainSpecError(path, `must be a string of at most ${MAX_NAME_LENGTH} characters`);
  }
  return v;
}

/** A short number for messages: 4 significant digits, exponent form beyond 10⁵ and below 10⁻³ (1e150, 0.5, 1e-12). */
export function shortNumber(x: number): string {
  const v = Number(x.toPrecision(4)),
    a = Math.abs(v);
  return a !== 0 && (a >= 1e5 || a < 1e-3) ? v.toExponential().replace('e+', 'e') : String(v);
}

/** A length of the spec: finite, and within ±SUPPORTED_EXTENT (the range's absolute bound). */
function checkLength(x: number, path: string): void {
  if (!(Math.abs(x) <= SUPPORTED_EXTENT)) {
    throw new ChainSpecError(
      path,
      `must be within ±${shortNumber(SUPPORTED_EXTENT)} length units, the supported range (got ${x})`,
    );
  }
}

function pose(v: unknown, path: string): Required<Pose> {
  if (v === undefined) return { xyz: [0, 0, 0], rpy: [0, 0, 0] };
  if (!isObject(v)) throw new ChainSpecError(path, 'must be an object { xyz?, rpy? }');
  checkKeys(v, ['xyz', 'rpy'], path);
  const xyz: Vec3 = v.xyz === undefined ? [0, 0, 0] : finiteVec3(v.xyz, `${path}.xyz`);
  for (let c = 0; c < 3; c++) checkLength(xyz[c], `${path}.xyz[${c}]`);
  return { xyz, rpy: v.rpy === undefined ? [0, 0, 0] : finiteVec3(v.rpy, `${path}.rpy`) };
}

/** A validated, normalized spec: every optional field filled in, axes of unit length. */
export interface NormalizedJoint {
  name: string;
  type: JointType;
  axis: Vec3;
  origin: Required<Pose>;
  limits: [number, number] | null;
  /** The parent joint's index in `joints` (the floating root's joints counted), or null: the base. */
  parent: number | null;
  /** A coupled joint: q = multiplier·θ_leader + offset, `joint` the leader's index in `joints` (the floating root's counted); else null. */
  mimic: Required<MimicSpec> | null;
}
/** An effector on joint `parent` (an index into `joints`, the floating root's joints counted). */
export interface NormalizedEffector {
  name: string;
  parent: number;
  origin: Required<Pose>;
}
export interface NormalizedChainSpec {
  name: string;
  base: Required<Pose>;
  /** 'floating': `joints` starts with the six FLOATING_ROOT joints (expanded here). */
  root: RootType;
  joints: NormalizedJoint[];
  /** The origin of effector 0: the tool when the spec has one (for a serial chain, always). */
  tool: Required<Pose>;
  /** Every effector: the tool first when the spec has one (named 'tool', on the last joint), then the spec's `effectors`. */
  effectors: NormalizedEffector[];
}

/** The raw parent of joints[i] with the default applied: i − 1 (null for joint 0) when absent; anything else as given. */
function rawParent(joints: unknown[], i: number): unknown {
  const v = joints[i];
  const p = isObject(v) ? v.parent : undefined;
  return p === undefined ? (i === 0 ? null : i - 1) : p;
}

/**
 * joints[i].parent: null, or an earlier joint's index. A parent must come before its child, which
 * also rules out cycles; when a later parent closes a cycle, the message shows it.
 */
function parentOf(joints: unknown[], i: number, path: string): number | null {
  const p = rawParent(joints, i);
  if (p === null) return null;
  if (typeof p === 'number' && Number.isInteger(p) && p >= 0 && p < i) return p;
  let got = describeValue(p);
  if (typeof p === 'number' && Number.isInteger(p) && p >= i && p < joints.length) {
    // follow the parents from p: back to i is a cycle
    const loop = [i, p];
    let k: unknown = p;
    while (loop.length <= joints.length + 1) {
      k = rawParent(joints, k as number);
      if (!(typeof k === 'number' && Number.isInteger(k) && k >= 0 && k < joints.length)) break;
      loop.push(k);
      if (k === i || loop.indexOf(k) < loop.length - 1) break;
    }
    const cycle = loop[loop.length - 1] === i;
    const shown = loop.length > 8 ? [...loop.slice(0, 4), '…', ...loop.slice(-2)] : loop;
    got =
      p === i
        ? `${p}, the joint itself: a cycle`
        : cycle
          ? `${p}, a later joint: ${shown.map((x) => (x === '…' ? x : `joints[${x}]`)).join(' → ')} is a cycle`
          : `${p}, a later joint`;
  } else if (typeof p === 'number' && Number.isInteger(p) && p >= joints.length) {
    got = `${p}; there are ${joints.length} joints`;
  }
  if (i === 0) {
    throw new ChainSpecError(
      `${path}.parent`,
      `must be null (or absent): joint 0 comes first, so it is a root; a parent must come before its child, which also rules out cycles (got ${got})`,
    );
  }
  throw new ChainSpecError(
    `${path}.parent`,
    `must be an earlier joint's index, a whole number from 0 to ${i - 1}, or null for a root: ` +
      `a parent must come before its child (parent < ${i}), which also rules out cycles (got ${got})`,
  );
}

function joint(
  v: unknown,
  j: number,
  names: Set<string>,
  all: unknown[],
  offset: number,
  showTree: boolean,
): NormalizedJoint {
  const path = `joints[${j}]`;
  if (!isObject(v))
    throw new ChainSpecError(path, 'must be an object { axis, type?, origin?, limits?, name? }');
  checkKeys(v, JOINT_KEYS, path, JOINT_TREE_KEYS, showTree);
  const given = optionalName(v.name, `${path}.name`);
  const name = given ?? `j${j + 1}`;
  if (offset > 0 && FLOATING_ROOT.some((r) => r.name === name)) {
    throw new ChainSpecError(
      given === undefined ? path : `${path}.name`,
      `"${name}" is the name of a joint of the floating root (root: 'floating'); names must be unique`,
    );
  }
  if (names.has(name)) {
    throw given === undefined
      ? new ChainSpecError(
          path,
          `has no name, and its default name "${name}" is used by an earlier joint; give this joint a name`,
        )
      : new ChainSpecError(
          `${path}.name`,
          `"${name}" is used by an earlier joint; names must be unique`,
        );
  }
  names.add(name);
  const type = v.type === undefined ? 'revolute' : v.type;
  if (type !== 'revolute' && type !== 'prismatic') {
    throw new ChainSpecError(
      `${path}.type`,
      `must be 'revolute' or 'prismatic' (got ${describeValue(type)})`,
    );
  }
  if (v.axis === undefined)
    throw new ChainSpecError(`${path}.axis`, 'is required: a non-zero, finite 3-vector');
  const a = finiteVec3(v.axis, `${path}.axis`, true);
  // |a| with the largest component factored out, so that huge finite axes do not overflow
  const big = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2]));
  const b0 = a[0] / big,
    b1 = a[1] / big,
    b2 = a[2] / big;
  const len = Math.sqrt(b0 * b0 + b1 * b1 + b2 * b2);
  const axis: Vec3 = [b0 / len, b1 / len, b2 / len];
  let limits: [number, number] | null = null;
  if (v.limits !== undefined) {
    const l = v.limits;
    if (!finiteArray(l, 2)) {
      throw new ChainSpecError(`${path}.limits`, 'must be [lo, hi], two finite numbers');
    }
    if (l[0] > l[1])
      throw new ChainSpecError(`${path}.limits`, `must have lo ≤ hi (got [${l[0]}, ${l[1]}])`);
    // a prismatic joint's limits are lengths (its travel); a revolute joint's are angles
    if (type === 'prismatic') for (let c = 0; c < 2; c++) checkLength(l[c], `${path}.limits[${c}]`);
    limits = [l[0], l[1]];
  }
  const origin = pose(v.origin, `${path}.origin`);
  const parent = parentOf(all, j, path);
  const mimic = v.mimic === undefined ? null : mimicOf(v.mimic, j, all.length, `${path}.mimic`);
  // a root hangs from the base, or from the floating root's last joint
  return {
    name,
    type,
    axis,
    origin,
    limits,
    parent: parent === null ? (offset > 0 ? offset - 1 : null) : parent + offset,
    mimic: mimic && { ...mimic, joint: mimic.joint + offset },
  };
}

const MIMIC_KEYS = ['joint', 'multiplier', 'offset'] as const;

/** joints[j].mimic: { joint, multiplier?, offset? }, the leader another listed joint (its own mimic is checked once all are read). */
function mimicOf(v: unknown, j: number, count: number, path: string): Required<MimicSpec> {
  if (!isObject(v))
    throw new ChainSpecError(path, 'must be an object { joint, multiplier?, offset? }');
  checkKeys(v, MIMIC_KEYS, path);
  const k = v.joint;
  if (typeof k !== 'number' || !Number.isInteger(k) || k < 0 || k >= count || k === j) {
    throw new ChainSpecError(
      `${path}.joint`,
      `must be the index of the joint followed, 0 to ${count - 1} but not ${j} (got ${describeValue(k)})`,
    );
  }
  const a = v.multiplier === undefined ? 1 : v.multiplier,
    b = v.offset === undefined ? 0 : v.offset;
  if (typeof a !== 'number' || !Number.isFinite(a) || a === 0)
    throw new ChainSpecError(
      `${path}.multiplier`,
      `must be a finite, non-zero number (got ${describeValue(a)})`,
    );
  if (typeof b !== 'number' || !Number.isFinite(b))
    throw new ChainSpecError(`${path}.offset`, `must be a finite number (got ${describeValue(b)})`);
  return { joint: k, multiplier: a, offset: b };
}

/**
 * The coupled joints' leaders must be joints of their own (no mimic of a mimic: resolve it to the
 * first leader, q = a₂(a₁θ + b₁) + b₂), and a leader's range is cut by its followers' limits: the
 * coordinate θ of leader k keeps q_k and every q_i = a_i θ + b_i within their limits,
 *   θ ∈ [lo_k, hi_k] ∩ ⋂_i [(lo_i − b_i)/a_i, (hi_i − b_i)/a_i]   (the bounds swapped when a_i < 0).
 * Refuses an empty range, naming the follower.
 */
function checkMimics(joints: NormalizedJoint[], offset: number): void {
  joints.forEach((j, i) => {
    const k = j.mimic?.joint,
      lead = k === undefined ? null : joints[k];
    if (lead?.mimic)
      throw new ChainSpecError(
        `joints[${i - offset}].mimic.joint`,
        `names joints[${k! - offset}], which follows joints[${lead.mimic.joint - offset}]: follow that one`,
      );
  });
  joints.forEach((j, k) => j.mimic || coordinateRange(joints, k, offset));
}

/** A follower's limits as a range of its leader's value: (lim − b)/a, the bounds swapped when a < 0. */
function followerRange(j: NormalizedJoint): [number, number] {
  const { multiplier: a, offset: b } = j.mimic!,
    [lo, hi] = j.limits!;
  const x = (lo - b) / a,
    y = (hi - b) / a;
  return a > 0 ? [x, y] : [y, x];
}

/**
 * The range of leader k's coordinate: its limits cut by those of its followers (±∞ where none).
 * Refuses an empty one, naming the follower that empties it.
 */
function coordinateRange(
  joints: readonly NormalizedJoint[],
  k: number,
  offset: number,
): [number, number] {
  const l = joints[k].limits;
  let lo = l ? l[0] : -Infinity,
    hi = l ? l[1] : Infinity;
  joints.forEach((j, i) => {
    if (j.mimic?.joint !== k || !j.limits) return;
    const r = followerRange(j);
    lo = Math.max(lo, r[0]);
    hi = Math.min(hi, r[1]);
    if (lo > hi)
      throw new ChainSpecError(
        `joints[${i - offset}].limits`,
        `cannot be met within the range of joints[${k - offset}] and its other followers: q = ${shortNumber(j.mimic.multiplier)}·θ + ${shortNumber(j.mimic.offset)} needs θ in [${shortNumber(r[0])}, ${shortNumber(r[1])}]`,
      );
  });
  return [lo, hi];
}

function effector(
  v: unknown,
  k: number,
  names: Set<string>,
  nListed: number,
  offset: number,
  toolGiven: boolean,
): NormalizedEffector {
  const path = `effectors[${k}]`;
  if (!isObject(v)) throw new ChainSpecError(path, 'must be an object { name, parent, origin? }');
  checkKeys(v, EFFECTOR_KEYS, path);
  if (v.name === undefined)
    throw new ChainSpecError(
      `${path}.name`,
      `is required: a string of at most ${MAX_NAME_LENGTH} characters`,
    );
  const name = optionalName(v.name, `${path}.name`)!;
  if (names.has(name)) {
    throw new ChainSpecError(
      `${path}.name`,
      name === 'tool' && toolGiven
        ? '"tool" is the name of the effector that the spec\'s tool puts on the last joint; names must be unique (rename this effector, or drop tool)'
        : `"${name}" is used by an earlier effector; names must be unique`,
    );
  }
  names.add(name);
  const p = v.parent;
  const range = `a whole number from 0 to ${nListed - 1}`;
  if (p === undefined || p === null)
    throw new ChainSpecError(
      `${path}.parent`,
      `is required: the index of the joint the effector is on, ${range}`,
    );
  if (typeof p !== 'number' || !Number.isInteger(p) || p < 0 || p >= nListed) {
    throw new ChainSpecError(
      `${path}.parent`,
      `must be the index of a joint, ${range} (got ${describeValue(p)})`,
    );
  }
  return { name, parent: p + offset, origin: pose(v.origin, `${path}.origin`) };
}

/** Validate a spec (possibly from JSON) and fill in the defaults. Throws ChainSpecError. */
export function normalizeChainSpec(spec: unknown): NormalizedChainSpec {
  if (!isObject(spec))
    throw new ChainSpecError(
      '',
      'the chain spec must be an object { joints, base?, tool?, name? }',
    );
  // a tree spec (one that uses a tree field) is told of the tree fields in unknown-field messages
  const showTree =
    spec.root !== undefined ||
    spec.effectors !== undefined ||
    (Array.isArray(spec.joints) && spec.joints.some((j) => isObject(j) && j.parent !== undefined));
  checkKeys(spec, SPEC_KEYS, '', SPEC_TREE_KEYS, showTree);
  const name = optionalName(spec.name, 'name') ?? 'chain';
  const root = spec.root === undefined ? 'fixed' : spec.root;
  if (root !== 'fixed' && root !== 'floating')
    throw new ChainSpecError('root', `must be 'fixed' or 'floating' (got ${describeValue(root)})`);
  const offset = root === 'floating' ? FLOATING_ROOT_DOF : 0;
  if (!Array.isArray(spec.joints)) throw new ChainSpecError('joints', 'must be an array of joints');
  if (spec.joints.length === 0) throw new ChainSpecError('joints', 'must hold at least one joint');
  if (spec.joints.length > MAX_JOINTS - offset) {
    throw new ChainSpecError(
      'joints',
      offset === 0
        ? `has ${spec.joints.length} entries; at most ${MAX_JOINTS} are supported`
        : `has ${spec.joints.length} entries; with root 'floating' (${FLOATING_ROOT_DOF} joints of its own) at most ${MAX_JOINTS - offset} are supported`,
    );
  }
  const names = new Set<string>();
  const joints: NormalizedJoint[] = FLOATING_ROOT.slice(0, offset).map((r, i) => ({
    name: r.name,
    type: r.type,
    axis: [...r.axis] as Vec3,
    origin: pose(undefined, ''),
    limits: null,
    parent: i === 0 ? null : i - 1,
    mimic: null,
  }));
  // an index loop, not map(): map skips the holes of a sparse array
  for (let i = 0; i < spec.joints.length; i++)
    joints.push(joint(spec.joints[i], i, names, spec.joints, offset, showTree));
  checkMimics(joints, offset);
  const base = pose(spec.base, 'base');
  const nListed = spec.joints.length;
  const toolGiven = spec.tool !== undefined;
  const effectors: NormalizedEffector[] = [];
  const effectorNames = new Set<string>();
  if (toolGiven || spec.effectors === undefined) {
    effectors.push({ name: 'tool', parent: joints.length - 1, origin: pose(spec.tool, 'tool') });
    effectorNames.add('tool');
  }
  if (spec.effectors !== undefined) {
    const list = spec.effectors;
    if (!Array.isArray(list))
      throw new ChainSpecError(
        'effectors',
        'must be an array of effectors { name, parent, origin? }',
      );
    if (list.length === 0 && !toolGiven) {
      throw new ChainSpecError(
        'effectors',
        'must hold at least one effector (or leave effectors out: then the chain has one, tool, on the last joint)',
      );
    }
    if (list.length + effectors.length > MAX_EFFECTORS) {
      throw new ChainSpecError(
        'effectors',
        `has ${list.length} entries; at most ${MAX_EFFECTORS} effectors are supported${toolGiven ? ', the tool counted' : ''}`,
      );
    }
    for (let k = 0; k < list.length; k++)
      effectors.push(effector(list[k], k, effectorNames, nListed, offset, toolGiven));
  }
  const out: NormalizedChainSpec = {
    name,
    base,
    root,
    joints,
    tool: effectors[0].origin,
    effectors,
  };
  checkRange(out);
  return out;
}

/** The lengths of a chain that its scale, reach and extent are made of (chainLengths). */
export interface ChainLengths {
  /**
   * Σ_{j ≥ 1} ‖joints[j].origin.xyz‖ + ‖tool.xyz‖: the fixed distances between consecutive joints and the tool
   * (for a tree: between each joint and its parent, and + Σ_e ‖effectors[e].origin.xyz‖ for every effector).
   */
  readonly links: number;
  /** The length scale s: `links`, or UNIT_SCALE when the chain has no fixed lengths. */
  readonly scale: number;
  /** Σ over prismatic joints with limits of max(|lo|, |hi|). */
  readonly travel: number;
  /** Whether a prismatic joint has no limits (then the reach is unbounded). */
  readonly unlimited: boolean;
  /** ‖base.xyz‖ + ‖joints[0].origin.xyz‖: a bound on ‖P₁‖, the first joint's distance from the world origin. */
  readonly anchor: number;
  /** anchor + links + travel: no point of the chain is farther than this from the world origin (with finite travel). */
  readonly extent: number;
}

/** The chain's lengths (see ChainLengths); the one place the scale is derived. */
export function chainLengths(spec: NormalizedChainSpec): ChainLengths {
  let links = 0,
    travel = 0,
    unlimited = false;
  spec.joints.forEach((j, i) => {
    if (i > 0) links += Math.hypot(j.origin.xyz[0], j.origin.xyz[1], j.origin.xyz[2]);
    if (j.type === 'prismatic') {
      if (j.limits) travel += Math.max(Math.abs(j.limits[0]), Math.abs(j.limits[1]));
      else unlimited = true;
    }
  });
  // the effectors' offsets (a serial chain's one effector is the tool)
  for (const e of spec.effectors) {
    const t = e.origin.xyz;
    links += Math.hypot(t[0], t[1], t[2]);
  }
  const b = spec.base.xyz,
    o = spec.joints[0].origin.xyz;
  const anchor = Math.hypot(b[0], b[1], b[2]) + Math.hypot(o[0], o[1], o[2]);
  return {
    links,
    scale: links > 0 ? links : UNIT_SCALE,
    travel,
    unlimited,
    anchor,
    extent: anchor + links + travel,
  };
}

/**
 * The largest supported coordinate of any point of the chain (and of a joint's travel):
 * SUPPORTED_EXTENT · min(1, s).
 */
export function extentLimit(scale: number): number {
  return SUPPORTED_EXTENT * Math.min(1, scale);
}

/** Refuse a spec outside the supported range (see SUPPORTED_EXTENT), naming the field. */
function checkRange(spec: NormalizedChainSpec): void {
  const L = chainLengths(spec);
  // the words of the messages: a serial chain's offsets end with the tool, a tree's with its effectors
  const listed =
    spec.effectors.length > 1 ||
    spec.effectors[0].name !== 'tool' ||
    spec.effectors[0].parent !== spec.joints.length - 1;
  const ends = listed ? 'Σ‖effectors[e].origin.xyz‖' : '‖tool.xyz‖',
    endFields = listed ? 'effectors[e].origin.xyz' : 'tool.xyz';
  const offset = spec.root === 'floating' ? FLOATING_ROOT_DOF : 0;
  if (L.links > 0 && !(L.links >= MIN_SCALE)) {
    throw new ChainSpecError(
      '',
      `the chain's length scale s = Σ‖joints[j].origin.xyz‖ (j ≥ 1) + ${ends} is ${shortNumber(L.links)}; ` +
        `the supported range is s ≥ ${shortNumber(MIN_SCALE)} (or s = 0: no fixed lengths at all)`,
    );
  }
  const limit = extentLimit(L.scale);
  if (L.extent <= limit) return;
  // name the largest part of the extent
  const b = spec.base.xyz,
    o = spec.joints[0].origin.xyz;
  const parts: [string, number][] = [
    ['base.xyz', Math.hypot(b[0], b[1], b[2])],
    ['joints[0].origin.xyz', Math.hypot(o[0], o[1], o[2])],
  ];
  spec.joints.forEach((j, i) => {
    if (j.type === 'prismatic' && j.limits)
      parts.push([
        `joints[${i - offset}].limits`,
        Math.max(Math.abs(j.limits[0]), Math.abs(j.limits[1])),
      ]);
  });
  let worst = parts[0];
  for (const p of parts) if (p[1] > worst[1]) worst = p;
  const what =
    worst[1] > L.links ? worst[0] : `the link lengths (joints[j].origin.xyz, ${endFields})`;
  throw new ChainSpecError(
    '',
    `${what} put the chain out of the supported range: its extent ‖base.xyz‖ + ‖joints[0].origin.xyz‖ + s + ` +
      `the prismatic travel is ${shortNumber(L.extent)}, and a chain of scale s = ${shortNumber(L.scale)} may extend at most ` +
      `${shortNumber(SUPPORTED_EXTENT)}·min(1, s) = ${shortNumber(limit)} from the world origin`,
  );
}

/**
 * Convert back to a plain ChainSpec (for export, URLs and copies). A serial chain comes back in
 * the serial format ({ name, base, joints, tool }, no parents); a tree with its `root`, the
 * `parent` of each joint whose parent is not the default, `tool` when effector 0 is the tool, and
 * the other effectors in `effectors`. createChain(toChainSpec(n)) builds the same chain.
 */
export function toChainSpec(n: NormalizedChainSpec): ChainSpec {
  const p = (x: Required<Pose>): Pose => ({ xyz: [...x.xyz], rpy: [...x.rpy] });
  const offset = n.root === 'floating' ? FLOATING_ROOT_DOF : 0;
  const joints = n.joints.slice(offset).map((j, i): JointSpec => {
    // back to the listed joints' numbering; a root hangs from the base or the floating root
    const parent = j.parent === null || j.parent < offset ? null : j.parent - offset;
    return {
      name: j.name,
      type: j.type,
      axis: [...j.axis],
      origin: p(j.origin),
      ...(j.limits ? { limits: [j.limits[0], j.limits[1]] as [number, number] } : {}),
      ...(parent !== (i === 0 ? null : i - 1) ? { parent } : {}),
      ...(j.mimic ? { mimic: { ...j.mimic, joint: j.mimic.joint - offset } } : {}),
    };
  });
  const e0 = n.effectors[0];
  const hasTool = e0.name === 'tool' && e0.parent === n.joints.length - 1;
  const rest = n.effectors
    .slice(hasTool ? 1 : 0)
    .map((e): EffectorSpec => ({ name: e.name, parent: e.parent - offset, origin: p(e.origin) }));
  return {
    name: n.name,
    base: p(n.base),
    ...(offset > 0 ? { root: n.root } : {}),
    joints,
    ...(hasTool ? { tool: p(e0.origin) } : {}),
    ...(rest.length > 0 ? { effectors: rest } : {}),
  };
}

/** The plane of a planar chain: every revolute axis ∥ normal, every point in the plane. */
export interface PlanarInfo {
  /** Unit normal of the plane (world), the common hinge axis. */
  normal: Vec3;
  /** Orthonormal in-plane basis (world): e1 × e2 = normal. */
  e1: Vec3;
  e2: Vec3;
  /** A point of the plane (the first joint's position). */
  origin: Vec3;
}

export const JOINT_REVOLUTE = 0;
export const JOINT_PRISMATIC = 1;

/** A chain's end effectors in flat form (see Chain.effectors). */
export interface ChainEffectors {
  /** Number of effectors, m (1 for a serial chain: the tool). */
  readonly count: number;
  readonly names: readonly string[];
  /** The joint each effector is on. */
  readonly parents: Int32Array;
  /** Fixed transforms Trans(origin.xyz)·RPY(origin.rpy), 16 per effector, column-major. */
  readonly origins: Float64Array;
  /**
   * m×n, row e: 1 where coordinate θ_c moves effector e (the effector's joint, or one of its
   * ancestors, is coordinate c's leader or one of its followers), else 0.
   */
  readonly ancestors: Uint8Array;
  /** m×jointCount, row e: 1 where joint j moves effector e (j is the effector's joint or one of its ancestors). Without coupled joints, `ancestors` itself. */
  readonly jointAncestors: Uint8Array;
}

/**
 * A validated chain, in the flat form the kinematics use. Immutable after construction.
 *
 * Joints and coordinates: θ has n entries, one per coordinate; the chain has jointCount ≥ n joints,
 * each with its frame. Without coupled (mimic) joints the two are the same, joint j the coordinate
 * θ_j. A coupled joint j follows the coordinate c(j) = jointCoordinate[j] of its leader:
 *   q_j = a_j·θ_{c(j)} + b_j   (a_j = jointMultiplier[j], b_j = jointOffset[j]; 1 and 0 for a leader),
 * and coordinates are numbered in the order of their leaders. Per joint (jointCount entries):
 * types, axes, axisKind, pureTranslation, fixed, parents, frameNames and the frames; per coordinate
 * (n entries): jointNames, coordinateTypes, lower, upper, and θ itself.
 */
export class Chain {
  readonly name: string;
  /** Number of coordinates, n: θ's length, the Jacobian's columns (the joints without mimic). */
  readonly n: number;
  /** Number of joints, each with its frame: n plus the coupled (mimic) joints. */
  readonly jointCount: number;
  /** Whether some joint is coupled (jointCount > n). */
  readonly coupled: boolean;
  readonly spec: NormalizedChainSpec;
  /** The name of each coordinate: its leader joint's. */
  readonly jointNames: readonly string[];
  /** The name of each joint (jointCount; jointNames when no joint is coupled). */
  readonly frameNames: readonly string[];
  /** JOINT_REVOLUTE or JOINT_PRISMATIC per joint. */
  readonly types: Uint8Array;
  /** JOINT_REVOLUTE or JOINT_PRISMATIC per coordinate: its leader's (types when no joint is coupled). */
  readonly coordinateTypes: Uint8Array;
  /** Each joint's coordinate c(j). */
  readonly jointCoordinate: Int32Array;
  /** Each joint's a_j in q_j = a_j·θ_{c(j)} + b_j (1 for a leader). */
  readonly jointMultiplier: Float64Array;
  /** Each joint's b_j in q_j = a_j·θ_{c(j)} + b_j (0 for a leader). */
  readonly jointOffset: Float64Array;
  /** Each coordinate's leader joint. */
  readonly leaderJoint: Int32Array;
  /** Unit axes in each joint's own frame, 3 per joint. */
  readonly axes: Float64Array;
  /** ±1, ±2, ±3 when a joint's axis is exactly ±e_x, ±e_y, ±e_z (a faster rotation), else 0. */
  readonly axisKind: Int8Array;
  /** 1 where a joint's origin has no rotation (rpy = 0), so its fixed transform is a translation. */
  readonly pureTranslation: Uint8Array;
  /** Fixed transforms Trans(origin.xyz)·RPY(origin.rpy), 16 per joint, column-major. */
  readonly fixed: Float64Array;
  readonly base: Float64Array;
  /** The origin of effector 0, the tool's (a view of effectors.origins; for a serial chain all of it). */
  readonly tool: Float64Array;
  /** Lower and upper limits of each coordinate (−∞/+∞ where none); a leader's are cut by its followers' (checkMimics). */
  readonly lower: Float64Array;
  readonly upper: Float64Array;
  readonly hasLimits: boolean;
  /**
   * An upper bound of ‖E − P_1‖ over all poses: the sum of the link offsets after joint 1 and
   * the tool offset, plus the prismatic travel. Infinity if a prismatic joint has no limits.
   * For a tree, of every effector's ‖E_e − P_1‖ (every offset counted, and ‖joints[0].origin.xyz‖
   * once more when several joints hang from the base).
   */
  readonly reach: number;
  /**
   * The length scale s of the defaults (λ = 0.05·s, maxStep = s, tolerance 10⁻⁷·min(1, s)), from
   * the chain's geometry: the sum of its fixed link lengths (ChainLengths.links), or 1 when it
   * has none. Not from the prismatic travel: a joint's travel says how far it may move, not how
   * long the arm is, and λ ∝ travel damped a ±10⁶ slide to a crawl (a prismatic column of J has
   * σ ~ 1 whatever its travel).
   */
  readonly scale: number;
  /** The sum of the fixed link lengths (0 when there are none): see ChainLengths.links. */
  readonly linkLength: number;
  /** How far E can get from P_1 counting only limited travel: the link lengths plus the finite prismatic travel (the reach, when it is finite). */
  readonly finiteReach: number;
  /** No point of the chain is farther than this from the world origin (with finite travel): ChainLengths.extent. */
  readonly extent: number;
  /** Set when the chain moves in one plane (see PlanarInfo), else null. */
  readonly planar: PlanarInfo | null;
  /** The parent of each joint: parent(j) < j, or −1 for a root (on the base). A serial chain's is j − 1. */
  readonly parents: Int32Array;
  /** The end effectors: for a serial chain the one effector `tool` on the last joint. */
  readonly effectors: ChainEffectors;
  /**
   * Whether the chain is not serial: some parent(j) ≠ j − 1, or more than one effector, or the
   * effector not on the last joint. computeFrames keeps its serial fast path for a chain that is not.
   */
  readonly isTree: boolean;
  /** 'floating' when the first six joints are the floating root (FLOATING_ROOT). */
  readonly root: RootType;
  /** Frames that computeFrames fills, jointCount + m (joints, then effectors): jointCount + 1 for a serial chain. */
  readonly frameCount: number;

  constructor(spec: NormalizedChainSpec) {
    this.spec = spec;
    this.name = spec.name;
    const J = (this.jointCount = spec.joints.length);
    // coordinates: the joints without mimic, in order; a follower takes its leader's
    const jointCoordinate = new Int32Array(J),
      leaders: number[] = [];
    spec.joints.forEach((j, i) => {
      if (!j.mimic) jointCoordinate[i] = leaders.push(i) - 1;
    });
    spec.joints.forEach((j, i) => {
      if (j.mimic) jointCoordinate[i] = jointCoordinate[j.mimic.joint];
    });
    const n = (this.n = leaders.length);
    this.coupled = J > n;
    this.jointCoordinate = jointCoordinate;
    this.leaderJoint = Int32Array.from(leaders);
    this.jointMultiplier = Float64Array.from(spec.joints, (j) =>
      j.mimic ? j.mimic.multiplier : 1,
    );
    this.jointOffset = Float64Array.from(spec.joints, (j) => (j.mimic ? j.mimic.offset : 0));
    this.frameNames = spec.joints.map((j) => j.name);
    this.jointNames = this.coupled ? leaders.map((i) => spec.joints[i].name) : this.frameNames;
    this.types = new Uint8Array(J);
    const m = spec.effectors.length;
    // the Float64 data in one arena (see arenaViews); the effectors' origins last (a serial chain's is the tool's)
    const [axes, fixed, lower, upper, base, origins] = arenaViews([
      3 * J,
      16 * J,
      n,
      n,
      16,
      16 * m,
    ]);
    [this.axes, this.fixed, this.lower, this.upper, this.base] = [axes, fixed, lower, upper, base];
    this.tool = m === 1 ? origins : origins.subarray(0, 16);
    this.axisKind = new Int8Array(J);
    this.pureTranslation = new Uint8Array(J);
    spec.joints.forEach((j, i) => {
      this.types[i] = j.type === 'prismatic' ? JOINT_PRISMATIC : JOINT_REVOLUTE;
      this.axes.set(j.axis, 3 * i);
      for (let c = 0; c < 3; c++) {
        if (Math.abs(j.axis[c]) === 1) this.axisKind[i] = (c + 1) * Math.sign(j.axis[c]);
      }
      const { xyz, rpy } = j.origin;
      this.pureTranslation[i] = rpy[0] === 0 && rpy[1] === 0 && rpy[2] === 0 ? 1 : 0;
      mat4FromPose(this.fixed, 16 * i, xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
    });
    this.coordinateTypes = this.coupled
      ? Uint8Array.from(leaders, (i) => this.types[i])
      : this.types;
    let hasLimits = false;
    leaders.forEach((i, c) => {
      [this.lower[c], this.upper[c]] = coordinateRange(spec.joints, i, 0);
      if (this.lower[c] > -Infinity || this.upper[c] < Infinity) hasLimits = true;
    });
    // parents and effectors: a tree's structure (a serial chain's parents are j − 1, its effector the tool)
    this.parents = Int32Array.from(spec.joints, (j) => (j.parent === null ? -1 : j.parent));
    let serial = m === 1 && spec.effectors[0].parent === J - 1;
    for (let j = 0; j < J; j++) if (this.parents[j] !== j - 1) serial = false;
    this.isTree = !serial;
    this.root = spec.root;
    this.frameCount = J + m;
    const jointAncestors = new Uint8Array(m * J),
      ancestors = this.coupled ? new Uint8Array(m * n) : jointAncestors;
    spec.effectors.forEach((e, k) => {
      for (let j = e.parent; j >= 0; j = this.parents[j]) {
        jointAncestors[k * J + j] = 1;
        ancestors[k * n + jointCoordinate[j]] = 1;
      }
      const { xyz, rpy } = e.origin;
      mat4FromPose(origins, 16 * k, xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
    });
    this.effectors = Object.freeze({
      count: m,
      names: Object.freeze(spec.effectors.map((e) => e.name)),
      parents: Int32Array.from(spec.effectors, (e) => e.parent),
      origins,
      ancestors,
      jointAncestors,
    });
    const L = chainLengths(spec);
    // With several roots on the base (a forest), an effector under another root is up to
    // ‖joints[0].origin.xyz‖ farther from P_1 than its path from that root (whose offset the links count).
    let forest = false;
    for (let j = 1; j < J; j++) if (this.parents[j] < 0) forest = true;
    const o0 = spec.joints[0].origin.xyz,
      spread = forest ? Math.hypot(o0[0], o0[1], o0[2]) : 0;
    this.hasLimits = hasLimits;
    this.reach = L.unlimited ? Infinity : L.links + L.travel + spread;
    this.scale = L.scale;
    this.linkLength = L.links;
    this.finiteReach = L.links + L.travel + spread;
    this.extent = L.extent;
    const b = spec.base;
    mat4FromPose(this.base, 0, b.xyz[0], b.xyz[1], b.xyz[2], b.rpy[0], b.rpy[1], b.rpy[2]);
    this.planar = detectPlanar(this);
    Object.freeze(this);
  }

  /** Whether joint j is a proper ancestor of joint k (on k's path to the base; not k itself). Joints, not coordinates. Allocation-free. */
  isAncestor(j: number, k: number): boolean {
    const parents = this.parents;
    if (!(k >= 0 && k < this.jointCount)) return false;
    // parents come first: walk up from k while the parent is after j
    let p = parents[k];
    while (p > j) p = parents[p];
    return p === j && j >= 0;
  }

  /** Whether coordinate θ_j moves effector e: e's joint is (a follower of) j or a descendant of one. Allocation-free. */
  movesEffector(j: number, e: number): boolean {
    return (
      j >= 0 &&
      j < this.n &&
      e >= 0 &&
      e < this.effectors.count &&
      this.effectors.ancestors[e * this.n + j] === 1
    );
  }

  /** The index of the effector named `name`, or −1. */
  effectorIndex(name: string): number {
    return this.effectors.names.indexOf(name);
  }

  /** Joint j's own value at θ: q_j = a_j·θ_{c(j)} + b_j (θ_j without mimic joints). Allocation-free. */
  jointValue(theta: ArrayLike<number>, j: number): number {
    return this.jointMultiplier[j] * theta[this.jointCoordinate[j]] + this.jointOffset[j];
  }

  /**
   * The range of joint j's own value over its coordinate's [lower, upper]: a_j·[lo, hi] + b_j, the
   * bounds swapped when a_j < 0 (the coordinate's range itself without mimic joints).
   */
  jointRange(j: number): [number, number] {
    const c = this.jointCoordinate[j],
      a = this.jointMultiplier[j],
      b = this.jointOffset[j];
    const x = a * this.lower[c] + b,
      y = a * this.upper[c] + b;
    return a > 0 ? [x, y] : [y, x];
  }

  /** Clamp θ into the joint limits, in place. */
  clampToLimits(theta: Float64Array): Float64Array {
    if (!this.hasLimits) return theta;
    // every load on every pass (no rarely taken branch: see IKSolver.step)
    const lower = this.lower,
      upper = this.upper;
    for (let j = 0; j < this.n; j++) {
      const t = theta[j],
        lo = lower[j],
        hi = upper[j];
      theta[j] = t < lo ? lo : t > hi ? hi : t;
    }
    return theta;
  }

  /**
   * Throws a RangeError naming the entry unless θ is a finite vector of length n (prismatic
   * values within the supported range). The test that passes is a plain loop that allocates
   * nothing (a per-iteration caller, such as a CCD sweep, runs it every step); the messages are
   * built only on a failure.
   */
  checkTheta(theta: ArrayLike<number>, what = 'θ'): void {
    if (theta != null && theta.length === this.n) {
      const types = this.coordinateTypes,
        lim = extentLimit(this.scale);
      let ok = true;
      for (let j = 0; j < this.n; j++) {
        const v = theta[j];
        // finite: v − v is 0 for a finite number, NaN for ±∞ and NaN
        if (
          typeof v !== 'number' ||
          v - v !== 0 ||
          (types[j] === JOINT_PRISMATIC && !(Math.abs(v) <= lim))
        )
          ok = false;
      }
      if (ok) return;
    }
    this.thetaError(theta, what);
  }

  /** The RangeError of checkTheta, naming the entry (θ failed the test). */
  private thetaError(theta: ArrayLike<number>, what: string): void {
    if (theta == null || typeof theta.length !== 'number') {
      throw new RangeError(`${what} must be an array of ${this.n} joint values`);
    }
    if (theta.length !== this.n) {
      throw new RangeError(
        `${what} has ${theta.length} entries; the chain "${this.name}" has ${this.n} ${this.coupled ? 'coordinates (some joints mimic)' : 'joints'}`,
      );
    }
    for (let j = 0; j < this.n; j++) {
      if (typeof theta[j] !== 'number' || !Number.isFinite(theta[j])) {
        throw new RangeError(
          `${what}[${j}] (joint "${this.jointNames[j]}") is ${String(theta[j])}; joint values must be finite numbers`,
        );
      }
      if (
        this.coordinateTypes[j] === JOINT_PRISMATIC &&
        !(Math.abs(theta[j]) <= extentLimit(this.scale))
      ) {
        throw new RangeError(
          `${what}[${j}] (joint "${this.jointNames[j]}") is ${theta[j]}; a prismatic joint's value must lie within ` +
            `±${shortNumber(extentLimit(this.scale))} (${shortNumber(SUPPORTED_EXTENT)}·min(1, s), the supported range)`,
        );
      }
    }
  }
}

/** Validate and build a chain. Throws ChainSpecError naming the field. */
export function createChain(spec: ChainSpec | unknown): Chain {
  return new Chain(normalizeChainSpec(spec));
}

/** Parse chain JSON text and build the chain. Throws ChainSpecError with a clear message. */
export function parseChainJSON(text: string): Chain {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    throw new ChainSpecError('', `the chain is not valid JSON (${(e as Error).message})`);
  }
  return createChain(value);
}

// ---------------------------------------------------------------------------------------------
// Planar detection
// ---------------------------------------------------------------------------------------------

const PLANAR_TOL = 1e-9;

/**
 * Joint positions and axes in world at pose θ, and every effector's position, following the
 * parents (a small, allocating helper for set-up only).
 */
function worldPoints(
  chain: Chain,
  theta: ArrayLike<number>,
): { p: number[][]; u: number[][]; e: number[][] } {
  const T = new Float64Array(16 * chain.jointCount),
    tmp = new Float64Array(16),
    m = new Float64Array(16);
  const p: number[][] = [],
    u: number[][] = [];
  for (let j = 0; j < chain.jointCount; j++) {
    const parent = chain.parents[j];
    if (parent < 0) mat4MultiplyAffine(tmp, 0, chain.base, 0, chain.fixed, 16 * j);
    else mat4MultiplyAffine(tmp, 0, T, 16 * parent, chain.fixed, 16 * j);
    const ax = chain.axes[3 * j],
      ay = chain.axes[3 * j + 1],
      az = chain.axes[3 * j + 2];
    p.push([tmp[12], tmp[13], tmp[14]]);
    u.push([
      tmp[0] * ax + tmp[4] * ay + tmp[8] * az,
      tmp[1] * ax + tmp[5] * ay + tmp[9] * az,
      tmp[2] * ax + tmp[6] * ay + tmp[10] * az,
    ]);
    motionMatrix(m, chain.types[j], ax, ay, az, chain.jointValue(theta, j));
    mat4MultiplyAffine(T, 16 * j, tmp, 0, m, 0);
  }
  const e: number[][] = [];
  for (let k = 0; k < chain.effectors.count; k++) {
    mat4MultiplyAffine(tmp, 0, T, 16 * chain.effectors.parents[k], chain.effectors.origins, 16 * k);
    e.push([tmp[12], tmp[13], tmp[14]]);
  }
  return { p, u, e };
}

/** Motion_j(θ): rotation by θ about unit axis a (Rodrigues), or translation θ·a. */
export function motionMatrix(
  out: Float64Array,
  type: number,
  ax: number,
  ay: number,
  az: number,
  theta: number,
): Float64Array {
  mat4Identity(out);
  if (type === JOINT_PRISMATIC) {
    out[12] = theta * ax;
    out[13] = theta * ay;
    out[14] = theta * az;
    return out;
  }
  // R = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ
  const c = Math.cos(theta),
    s = Math.sin(theta),
    t = 1 - c;
  out[0] = c + t * ax * ax;
  out[4] = t * ax * ay - s * az;
  out[8] = t * ax * az + s * ay;
  out[1] = t * ax * ay + s * az;
  out[5] = c + t * ay * ay;
  out[9] = t * ay * az - s * ax;
  out[2] = t * ax * az - s * ay;
  out[6] = t * ay * az + s * ax;
  out[10] = c + t * az * az;
  return out;
}

function detectPlanar(chain: Chain): PlanarInfo | null {
  const n = chain.n;
  // Test at the zero pose and at two fixed, generic poses (a planar chain stays planar at all).
  const poses = [
    new Array(n).fill(0),
    Array.from({ length: n }, (_, j) => 0.3 + 0.7 * j),
    Array.from({ length: n }, (_, j) => -1.1 + 0.45 * j),
  ];
  let normal: number[] | null = null;
  for (const theta of poses) {
    const { u } = worldPoints(chain, theta);
    for (let j = 0; j < chain.jointCount; j++) {
      if (chain.types[j] === JOINT_REVOLUTE) {
        if (!normal) normal = u[j];
        const c = cross3(normal, u[j]);
        if (Math.hypot(c[0], c[1], c[2]) > PLANAR_TOL) return null;
      }
    }
  }
  if (!normal) return null; // only prismatic joints: not treated as planar
  const nrm = normal as Vec3;
  for (const theta of poses) {
    const { u, p, e } = worldPoints(chain, theta);
    const o = p[0];
    const scale = Math.max(chain.scale, 1);
    for (const q of [...p, ...e]) {
      const d = (q[0] - o[0]) * nrm[0] + (q[1] - o[1]) * nrm[1] + (q[2] - o[2]) * nrm[2];
      if (Math.abs(d) > PLANAR_TOL * scale) return null;
    }
    for (let j = 0; j < chain.jointCount; j++) {
      if (chain.types[j] === JOINT_PRISMATIC) {
        const d = u[j][0] * nrm[0] + u[j][1] * nrm[1] + u[j][2] * nrm[2];
        if (Math.abs(d) > PLANAR_TOL) return null;
      }
    }
  }
  // In-plane basis: world x projected into the plane (or world y if x is nearly normal).
  let ref = [1, 0, 0];
  if (Math.abs(nrm[0]) > 0.9) ref = [0, 1, 0];
  const dn = ref[0] * nrm[0] + ref[1] * nrm[1] + ref[2] * nrm[2];
  const e1raw = [ref[0] - dn * nrm[0], ref[1] - dn * nrm[1], ref[2] - dn * nrm[2]];
  const l1 = Math.hypot(e1raw[0], e1raw[1], e1raw[2]);
  const e1: Vec3 = [e1raw[0] / l1, e1raw[1] / l1, e1raw[2] / l1];
  const e2 = cross3(nrm, e1) as Vec3;
  const { p } = worldPoints(chain, poses[0]);
  return { normal: [nrm[0], nrm[1], nrm[2]], e1, e2, origin: [p[0][0], p[0][1], p[0][2]] };
}

function cross3(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/**
 * A planar chain's goal kept in the chain's plane (the orthogonal projection onto it); the goal of
 * a spatial chain passes through. Returns a new 3-vector.
 */
export function inPlane(chain: Chain, g: ArrayLike<number>): Vec3 {
  const pl = chain.planar;
  if (!pl) return [g[0], g[1], g[2]];
  // distance from the plane along its normal
  const d =
    (g[0] - pl.origin[0]) * pl.normal[0] +
    (g[1] - pl.origin[1]) * pl.normal[1] +
    (g[2] - pl.origin[2]) * pl.normal[2];
  return [g[0] - d * pl.normal[0], g[1] - d * pl.normal[1], g[2] - d * pl.normal[2]];
}
