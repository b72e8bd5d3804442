/**
 * URDF (the ROS Unified Robot Description Format) to the project's ChainSpec.
 *
 * A URDF robot is a tree of links joined by joints. Joint k's frame, in its parent link's frame,
 * is origin_k = Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll) (URDF's fixed-axis roll-pitch-yaw,
 * the same as ChainSpec's origins), and its child link's frame is
 *   T_child = T_parent · origin_k · Motion_k(θ_k),
 * Motion_k a rotation by θ_k about the unit axis (revolute, continuous) or a translation θ_k·axis
 * (prismatic), the identity for a fixed joint. That is ChainSpec's product term for term, so:
 * - the movable joints on the path from the root link to the tip, in order from the root, are the
 *   chain's joints, named as in the URDF; `continuous` is revolute without limits;
 * - a fixed joint F between two movable joints folds into the next one's origin: that origin is
 *   F_1 · … · F_m · origin_k (composed, then written back as xyz/rpy); fixed joints after the last
 *   movable joint make the tool (or, with several tips, each tip's effector origin);
 * - an axis is normalised, and a missing one is (1, 0, 0), as the URDF specification says.
 * Refused, with a URDFError naming the element and its line: text that is not XML, a document
 * without <robot>, a tip or root that is not a link, two joints with the same child (a link with
 * two parents) and loops, a `floating` or `planar` joint on the path (six or three coordinates in
 * one joint: ChainSpec has one per joint), a mimic loop or a mimic of a fixed joint, and any
 * number that is not finite.
 *
 * Mimic joints: a mimic joint M follows its leader L, q_M = a·q_L + b (a = multiplier, default 1;
 * b = offset, default 0), so the two are one coordinate, and by the chain rule the coordinate's
 * Jacobian column is J_L + a·J_M (ChainSpec's `mimic`, chain.ts). A mimic of a mimic is followed to
 * the first leader, q = a₂(a₁q_L + b₁) + b₂. When the leader is on none of the tips' paths (a
 * gripper's right finger chosen alone, its leader on the left finger), the first of its followers
 * on the paths stands for it, a coordinate of its own whose range is its limits ∩ a·[lo_L, hi_L] + b,
 * and the leader's other followers follow that one: q_k = (a_k/a_f)(q_f − b_f) + b_k.
 */
import {
  ChainSpecError,
  mat4FromPose,
  mat4Identity,
  mat4MultiplyAffine,
  normalizeChainSpec,
  rpyFromMat4,
  type ChainSpec,
  type EffectorSpec,
  type JointSpec,
  type Pose,
  type Vec3,
} from '../solver/index.ts';
import { parseXml, XmlError, type XmlElement } from './xml.ts';

/** Bad URDF: the message names the element and its line (`line 12: <joint name="elbow"> …`). */
export class URDFError extends Error {
  /** The line (from 1) of the element at fault. */
  readonly line: number;
  /** The element, as it reads in the message: `<joint name="elbow">`. */
  readonly element: string;
  constructor(line: number, element: string, message: string) {
    super(`line ${line}: ${element ? `${element} ` : ''}${message}`);
    this.name = 'URDFError';
    this.line = line;
    this.element = element;
  }
}

export type URDFJointType =
  'revolute' | 'continuous' | 'prismatic' | 'fixed' | 'floating' | 'planar';
const JOINT_TYPES: readonly URDFJointType[] = [
  'revolute',
  'continuous',
  'prismatic',
  'fixed',
  'floating',
  'planar',
];

export interface URDFMimic {
  readonly joint: string;
  readonly multiplier: number;
  readonly offset: number;
  readonly line: number;
}

export interface URDFJoint {
  readonly name: string;
  readonly type: URDFJointType;
  readonly parent: string;
  readonly child: string;
  readonly origin: Required<Pose>;
  /** Unit axis ((1, 0, 0) when absent); for a fixed joint as given, unused. */
  readonly axis: Vec3;
  /** [lower, upper] of a revolute or prismatic joint; null for the others. */
  readonly limits: [number, number] | null;
  readonly mimic: URDFMimic | null;
  readonly line: number;
}

export interface URDFLink {
  readonly name: string;
  readonly line: number;
}

/** A parsed robot: its links and joints in document order, and the tree they form. */
export interface URDFRobot {
  readonly name: string;
  readonly line: number;
  readonly links: readonly URDFLink[];
  readonly joints: readonly URDFJoint[];
  /** The root link: the one link that is no joint's child. */
  readonly root: string;
  /** The joint whose child each link is (absent for the root). */
  readonly parentJoint: ReadonlyMap<string, URDFJoint>;
  /** The joints whose parent each link is, in document order. */
  readonly childJoints: ReadonlyMap<string, readonly URDFJoint[]>;
}

/** How an element reads in messages: `<joint name="elbow">`, or `<origin>`. */
function describe(el: XmlElement): string {
  const n = el.attributes.name;
  return n === undefined ? `<${el.name}>` : `<${el.name} name=${JSON.stringify(n)}>`;
}

/** A decimal number as XML Schema's double writes it (no hex, no "Infinity", no empty string). */
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/** The attribute `attr` of `el` as `count` finite numbers, or `fallback` when absent. */
function numbers(
  el: XmlElement,
  owner: XmlElement,
  attr: string,
  count: number,
  fallback: number[] | null,
): number[] {
  const raw = el.attributes[attr];
  const where = el === owner ? describe(el) : `${describe(owner)}: <${el.name}>`;
  if (raw === undefined) {
    if (fallback) return fallback;
    throw new URDFError(el.line, where, `has no ${attr} attribute`);
  }
  const parts = raw
    .trim()
    .split(/\s+/)
    .filter((s) => s !== '');
  const want = count === 1 ? 'a finite number' : `${count} finite numbers`;
  if (parts.length !== count)
    throw new URDFError(el.line, where, `${attr}=${JSON.stringify(raw)} must be ${want}`);
  return parts.map((p) => {
    const v = Number(p);
    if (!NUMBER.test(p) || !Number.isFinite(v))
      throw new URDFError(
        el.line,
        where,
        `${attr}=${JSON.stringify(raw)} must be ${want} (${JSON.stringify(p)} is not)`,
      );
    return v;
  });
}

function childrenNamed(el: XmlElement, name: string): XmlElement[] {
  return el.children.filter((c) => c.name === name);
}

/** At most one child element `name` of `el`. */
function single(el: XmlElement, name: string): XmlElement | null {
  const list = childrenNamed(el, name);
  if (list.length > 1)
    throw new URDFError(
      list[1].line,
      describe(el),
      `has a second <${name}> (the first is on line ${list[0].line})`,
    );
  return list[0] ?? null;
}

function requiredName(el: XmlElement): string {
  const n = el.attributes.name;
  if (n === undefined || n.trim() === '')
    throw new URDFError(el.line, `<${el.name}>`, 'has no name attribute');
  return n;
}

function linkRef(joint: XmlElement, tag: 'parent' | 'child'): { name: string; line: number } {
  const el = single(joint, tag);
  if (!el) throw new URDFError(joint.line, describe(joint), `has no <${tag} link="…"/>`);
  const link = el.attributes.link;
  if (link === undefined || link === '')
    throw new URDFError(el.line, `${describe(joint)}: <${tag}>`, 'has no link attribute');
  return { name: link, line: el.line };
}

function readJoint(el: XmlElement): URDFJoint {
  const name = requiredName(el);
  const where = describe(el);
  const type = el.attributes.type as URDFJointType | undefined;
  if (type === undefined) throw new URDFError(el.line, where, 'has no type attribute');
  if (!JOINT_TYPES.includes(type))
    throw new URDFError(
      el.line,
      where,
      `has type ${JSON.stringify(type)}; URDF joints are ${JOINT_TYPES.join(', ')}`,
    );
  const parent = linkRef(el, 'parent'),
    child = linkRef(el, 'child');
  const o = single(el, 'origin');
  const origin: Required<Pose> = {
    xyz: (o ? numbers(o, el, 'xyz', 3, [0, 0, 0]) : [0, 0, 0]) as Vec3,
    rpy: (o ? numbers(o, el, 'rpy', 3, [0, 0, 0]) : [0, 0, 0]) as Vec3,
  };
  const a = single(el, 'axis');
  let axis: Vec3 = [1, 0, 0];
  if (a) {
    const v = numbers(a, el, 'xyz', 3, [1, 0, 0]);
    const len = Math.hypot(v[0], v[1], v[2]);
    if (type === 'fixed') axis = v as Vec3;
    else if (!(len > 0))
      throw new URDFError(
        a.line,
        `${where}: <axis>`,
        `xyz=${JSON.stringify(a.attributes.xyz)} is the zero vector; a ${type} joint needs a direction`,
      );
    else axis = [v[0] / len, v[1] / len, v[2] / len];
  }
  let limits: [number, number] | null = null;
  const l = single(el, 'limit');
  if (type === 'revolute' || type === 'prismatic') {
    // the URDF specification: <limit> is required for these two; lower and upper default to 0
    if (!l)
      throw new URDFError(el.line, where, `is ${type} and has no <limit lower="…" upper="…"/>`);
    const [lo] = numbers(l, el, 'lower', 1, [0]),
      [hi] = numbers(l, el, 'upper', 1, [0]);
    if (lo > hi) throw new URDFError(l.line, `${where}: <limit>`, `has lower ${lo} > upper ${hi}`);
    limits = [lo, hi];
  }
  const m = single(el, 'mimic');
  let mimic: URDFMimic | null = null;
  if (m) {
    const leader = m.attributes.joint;
    if (leader === undefined || leader === '')
      throw new URDFError(m.line, `${where}: <mimic>`, 'has no joint attribute');
    mimic = {
      joint: leader,
      multiplier: numbers(m, el, 'multiplier', 1, [1])[0],
      offset: numbers(m, el, 'offset', 1, [0])[0],
      line: m.line,
    };
  }
  return Object.freeze({
    name,
    type,
    parent: parent.name,
    child: child.name,
    origin,
    axis,
    limits,
    mimic,
    line: el.line,
  });
}

/** The document's <robot> element; a URDFError for text that is not XML or has another root. */
export function robotElement(text: string): XmlElement {
  let doc: XmlElement;
  try {
    doc = parseXml(text);
  } catch (e) {
    if (e instanceof XmlError)
      throw new URDFError(
        e.line,
        '',
        `the file is not well-formed XML: ${e.message.replace(/^line \d+: /, '')}`,
      );
    throw e;
  }
  if (doc.name !== 'robot')
    throw new URDFError(doc.line, `<${doc.name}>`, 'is the root element; a URDF file’s is <robot>');
  return doc;
}

/** The robot's links, each name once. */
function readLinks(doc: XmlElement): URDFLink[] {
  const links: URDFLink[] = [];
  const lines = new Map<string, number>();
  for (const el of childrenNamed(doc, 'link')) {
    const name = requiredName(el);
    if (lines.has(name))
      throw new URDFError(
        el.line,
        describe(el),
        `repeats a link name (first on line ${lines.get(name)})`,
      );
    lines.set(name, el.line);
    links.push(Object.freeze({ name, line: el.line }));
  }
  if (links.length === 0) throw new URDFError(doc.line, describe(doc), 'has no <link>');
  return links;
}

/**
 * The robot's joints (direct children of <robot>: a <transmission>'s <joint> is not one), each
 * name once, each joining two links of the robot, and no link the child of two joints.
 */
function readJoints(doc: XmlElement, links: readonly URDFLink[]) {
  const linkNames = new Set(links.map((l) => l.name));
  const joints: URDFJoint[] = [];
  const lines = new Map<string, number>();
  const parentJoint = new Map<string, URDFJoint>();
  const childJoints = new Map<string, URDFJoint[]>();
  for (const el of childrenNamed(doc, 'joint')) {
    const j = readJoint(el);
    const where = describe(el);
    if (lines.has(j.name))
      throw new URDFError(
        el.line,
        where,
        `repeats a joint name (first on line ${lines.get(j.name)})`,
      );
    lines.set(j.name, el.line);
    for (const [tag, link] of [
      ['parent', j.parent],
      ['child', j.child],
    ] as const)
      if (!linkNames.has(link))
        throw new URDFError(
          el.line,
          where,
          `has <${tag} link=${JSON.stringify(link)}/>, which is no <link> of the robot`,
        );
    if (j.parent === j.child)
      throw new URDFError(
        el.line,
        where,
        `joins link ${JSON.stringify(j.child)} to itself: a loop`,
      );
    const before = parentJoint.get(j.child);
    if (before)
      throw new URDFError(
        el.line,
        where,
        `makes link ${JSON.stringify(j.child)} the child of a second joint (it is already the child of <joint name=${JSON.stringify(before.name)}> on line ${before.line}): a link has one parent, and two make a loop`,
      );
    parentJoint.set(j.child, j);
    if (!childJoints.has(j.parent)) childJoints.set(j.parent, []);
    childJoints.get(j.parent)!.push(j);
    joints.push(j);
  }
  for (const j of joints)
    if (j.mimic && !lines.has(j.mimic.joint))
      throw new URDFError(
        j.mimic.line,
        `<joint name=${JSON.stringify(j.name)}>: <mimic>`,
        `follows joint ${JSON.stringify(j.mimic.joint)}, which is no <joint> of the robot`,
      );
  return { joints, parentJoint, childJoints };
}

/** The one root link; a URDFError for a loop (a walk up the parents that comes back) or several roots. */
function rootOf(
  doc: XmlElement,
  links: readonly URDFLink[],
  parentJoint: ReadonlyMap<string, URDFJoint>,
): string {
  for (const link of links) {
    const seen = new Set<string>([link.name]);
    for (let at = parentJoint.get(link.name); at; at = parentJoint.get(at.parent)) {
      if (seen.has(at.parent))
        throw new URDFError(
          at.line,
          `<joint name=${JSON.stringify(at.name)}>`,
          `closes a loop of links (${[...seen].join(' → ')} → ${at.parent}); URDF describes a tree`,
        );
      seen.add(at.parent);
    }
  }
  const roots = links.filter((l) => !parentJoint.has(l.name));
  if (roots.length !== 1)
    throw new URDFError(
      doc.line,
      describe(doc),
      `has ${roots.length} root links (${roots.map((r) => `${r.name} on line ${r.line}`).join(', ')}); the links of a URDF robot form one tree`,
    );
  return roots[0].name;
}

/** Parse URDF text into its links, joints and tree. Throws URDFError naming the element and line. */
export function parseURDF(text: string): URDFRobot {
  const doc = robotElement(text);
  const links = readLinks(doc);
  const { joints, parentJoint, childJoints } = readJoints(doc, links);
  return Object.freeze({
    name: doc.attributes.name ?? 'robot',
    line: doc.line,
    links: Object.freeze(links),
    joints: Object.freeze(joints),
    root: rootOf(doc, links, parentJoint),
    parentJoint,
    childJoints,
  });
}

/** Options of chainFromURDF. */
export interface URDFChainOptions {
  /** The tip link: the chain runs from the root to it. Default: defaultTip (the leaf with the most movable joints on a path chainFromURDF takes). */
  tip?: string;
  /** Several tip links: a tree with one effector per tip, named as the link. */
  tips?: readonly string[];
  /** The root link, default the URDF's root; every tip must lie below it. */
  root?: string;
}

const isMovable = (j: URDFJoint): boolean => j.type !== 'fixed';

/** The joints from link `root` down to link `tip`, in order from the root (empty when tip is root). */
export function pathToTip(robot: URDFRobot, root: string, tip: string): URDFJoint[] {
  const path: URDFJoint[] = [];
  let at = tip;
  while (at !== root) {
    const j = robot.parentJoint.get(at);
    if (!j) return [];
    path.push(j);
    at = j.parent;
  }
  return path.reverse();
}

function linkOf(robot: URDFRobot, name: string): URDFLink | undefined {
  return robot.links.find((l) => l.name === name);
}

/** Whether chainFromURDF takes this path's joints: no floating or planar joint. */
function usablePath(path: readonly URDFJoint[]): boolean {
  return !path.some((j) => j.type === 'floating' || j.type === 'planar');
}

/**
 * The links below `root` that a chain can end on, in document order: a movable joint on the path
 * from the root, and none that chainFromURDF refuses (floating, planar).
 */
export function usableTips(robot: URDFRobot, root: string = robot.root): string[] {
  return robot.links
    .map((l) => l.name)
    .filter((n) => {
      const path = pathToTip(robot, root, n);
      return path.some(isMovable) && usablePath(path);
    });
}

/**
 * The most movable joints between a gripper's palm and a fingertip for the palm to count as a
 * hand (the Panda's fingers have one prismatic joint each; a humanoid's arm, six).
 */
const FINGER_JOINTS = 2;

/** Whether every leaf below `link` is at most `budget` movable joints below it. */
function shortBranches(robot: URDFRobot, link: string, budget: number): boolean {
  for (const j of robot.childJoints.get(link) ?? []) {
    const left = budget - (isMovable(j) ? 1 : 0);
    if (left < 0 || !shortBranches(robot, j.child, left)) return false;
  }
  return true;
}

/**
 * The hand on the path to `leaf`: the first link above the leaf where branches part, when every
 * branch below it is short (at most FINGER_JOINTS movable joints) and two or more of them move
 * (fingers)
 * and the path to it has a movable joint chainFromURDF takes; else null (a quadruped's feet part
 * at the body, a humanoid's arms at the torso: those are limbs, not fingers).
 */
function handAbove(robot: URDFRobot, root: string, leaf: string): string | null {
  const path = pathToTip(robot, root, leaf);
  for (let k = path.length - 1; k >= 0; k--) {
    const link = path[k].parent,
      below = robot.childJoints.get(link) ?? [];
    if (below.length < 2) continue;
    // two movable branches at least (one is an arm carrying on past a camera mount)
    const moving = below.filter((j) => isMovable(j) || !shortBranches(robot, j.child, 0));
    const fingers = moving.length >= 2 && shortBranches(robot, link, FINGER_JOINTS);
    const above = path.slice(0, k);
    return fingers && above.some(isMovable) && usablePath(above) ? link : null;
  }
  return null;
}

/** The coordinates of a path's movable joints: one per first leader (a mimic of a joint on the path adds none). */
function coordinateCount(robot: URDFRobot, path: readonly URDFJoint[]): number {
  const leaders = new Set<string>();
  for (const j of path) {
    if (!isMovable(j)) continue;
    // its first leader (a bad mimic counts as a coordinate of its own; chainFromURDF refuses it)
    try {
      leaders.add(firstLeader(robot, j).leader.name);
    } catch {
      leaders.add(j.name);
    }
  }
  return leaders.size;
}

/**
 * The default tip: of the leaves below `root` whose path chainFromURDF takes, the one with the
 * most coordinates on its path (movable joints, a mimic of one on the path not counted; the first
 * in the file among equals), or the hand above it where its fingers part (handAbove: an arm's
 * gripper, the Panda's panda_hand, not a finger); when no leaf is usable, the leaf with the most
 * coordinates all the same (chainFromURDF then says what is wrong with it).
 */
export function defaultTip(robot: URDFRobot, root: string): string {
  // the best usable leaf, and the best of all (when none is usable, its error says why)
  let best = '',
    bestCount = 0,
    any = root,
    anyCount = 0;
  for (const l of robot.links) {
    if (robot.childJoints.has(l.name)) continue;
    const path = pathToTip(robot, root, l.name);
    const count = coordinateCount(robot, path);
    if (count > anyCount) [any, anyCount] = [l.name, count];
    if (usablePath(path) && count > bestCount) [best, bestCount] = [l.name, count];
  }
  return best ? (handAbove(robot, root, best) ?? best) : any;
}

/**
 * The default tips of a tree (chainFromURDF's `tips`): the leaf links below `root` whose path
 * chainFromURDF takes (a movable joint on it, none it refuses), in document order: a quadruped's
 * four feet, a humanoid's hands, feet and head. When no leaf is usable, [defaultTip(…)], so that
 * chainFromURDF's error says what is wrong with the best leaf.
 */
export function defaultTips(robot: URDFRobot, root: string = robot.root): string[] {
  const usable = new Set(usableTips(robot, root));
  const leaves = robot.links
    .map((l) => l.name)
    .filter((n) => !robot.childJoints.has(n) && usable.has(n));
  return leaves.length ? leaves : [defaultTip(robot, root)];
}

/**
 * The 4×4 (column-major) of origins composed in order, O_1 · O_2 · … (the identity for none):
 * fixed joints folded into the next origin here, a link's offset from its frame in visuals.ts.
 */
export function composeOrigins(origins: readonly Required<Pose>[]): Float64Array {
  const o = new Float64Array(16);
  let acc: Float64Array = mat4Identity(new Float64Array(16)),
    tmp: Float64Array = new Float64Array(16);
  for (const p of origins) {
    mat4FromPose(o, 0, p.xyz[0], p.xyz[1], p.xyz[2], p.rpy[0], p.rpy[1], p.rpy[2]);
    mat4MultiplyAffine(tmp, 0, acc, 0, o, 0);
    [acc, tmp] = [tmp, acc];
  }
  return acc;
}

/**
 * The pose of F_1 · … · F_m · last (the fixed joints folded in front of `last`): the given numbers
 * themselves when there is nothing to fold, so that a chain without fixed joints keeps its file's
 * values exactly.
 */
function folded(fixed: readonly URDFJoint[], last: Required<Pose> | null): Pose {
  const parts = [...fixed.map((f) => f.origin), ...(last ? [last] : [])];
  if (parts.length === 0) return { xyz: [0, 0, 0], rpy: [0, 0, 0] };
  if (parts.length === 1) return { xyz: [...parts[0].xyz], rpy: [...parts[0].rpy] };
  const acc = composeOrigins(parts);
  const rpy = rpyFromMat4([0, 0, 0], acc) as number[];
  return { xyz: [acc[12], acc[13], acc[14]], rpy: [rpy[0], rpy[1], rpy[2]] };
}

/** The joints of the chain being built, shared by the tips' paths (a tree's common trunk once). */
interface ChainBuild {
  readonly joints: JointSpec[];
  /** The URDF joint each of `joints` came from (for messages). */
  readonly from: URDFJoint[];
  readonly index: Map<string, number>;
}

/** The tip's link, checked: a link of the robot, listed once, below the root. */
function tipPath(robot: URDFRobot, root: string, tip: string, seen: Set<string>): URDFJoint[] {
  const tipLink = linkOf(robot, tip);
  const names = robot.links.map((l) => l.name);
  if (!tipLink)
    throw new URDFError(
      robot.line,
      `<robot name=${JSON.stringify(robot.name)}>`,
      `has no <link name=${JSON.stringify(tip)}> to be the tip (its links: ${names.slice(0, 12).join(', ')}${names.length > 12 ? ', …' : ''})`,
    );
  const el = `<link name=${JSON.stringify(tip)}>`;
  if (seen.has(tip)) throw new URDFError(tipLink.line, el, 'is listed twice in tips');
  seen.add(tip);
  const path = pathToTip(robot, root, tip);
  if (path.length === 0)
    throw new URDFError(
      tipLink.line,
      el,
      tip === root
        ? 'is the root link itself, so the chain would have no joints'
        : `is not below the root link ${JSON.stringify(root)}`,
    );
  if (!path.some(isMovable))
    throw new URDFError(
      tipLink.line,
      el,
      `has no movable joint between it and the root link ${JSON.stringify(root)}`,
    );
  return path;
}

/**
 * Add the movable joints of one tip's path to the build (a joint already there, from another
 * tip's path, is the same joint), fixed joints folded into the next one's origin; returns the
 * tip's joint (its last movable one) and the fixed transform from it to the tip.
 */
function addPath(build: ChainBuild, path: readonly URDFJoint[], tip: string) {
  let pending: URDFJoint[] = [];
  let parent: number | null = null;
  for (const j of path) {
    const el = `<joint name=${JSON.stringify(j.name)}>`;
    if (j.type === 'floating' || j.type === 'planar')
      throw new URDFError(
        j.line,
        el,
        `is ${j.type} (${j.type === 'floating' ? 'six' : 'three'} coordinates in one joint) and lies on the path to ${JSON.stringify(tip)}; only revolute, continuous, prismatic and fixed joints can`,
      );
    if (!isMovable(j)) {
      pending.push(j);
      continue;
    }
    let k = build.index.get(j.name);
    if (k === undefined) {
      k = build.joints.length;
      build.joints.push({
        name: j.name,
        type: j.type === 'prismatic' ? 'prismatic' : 'revolute',
        axis: [...j.axis],
        origin: folded(pending, j.origin),
        ...(j.limits ? { limits: [j.limits[0], j.limits[1]] as [number, number] } : {}),
        parent,
      });
      build.from.push(j);
      build.index.set(j.name, k);
    }
    parent = k;
    pending = [];
  }
  // tipPath made sure the path has a movable joint
  return { parent: parent!, origin: folded(pending, null) };
}

/** A mimic joint's first leader and its q = a·q_leader + b, following mimics of mimics; refuses loops and fixed leaders. */
function firstLeader(
  robot: URDFRobot,
  j: URDFJoint,
): { leader: URDFJoint; multiplier: number; offset: number } {
  let a = 1,
    b = 0,
    at = j;
  const seen = [j.name];
  while (at.mimic) {
    const m = at.mimic,
      el = `<joint name=${JSON.stringify(at.name)}>: <mimic>`;
    // q_at = a_m·q_next + b_m, so q_j = a·q_at + b = (a·a_m)·q_next + (a·b_m + b)
    b = a * m.offset + b;
    a = a * m.multiplier;
    const next = robot.joints.find((x) => x.name === m.joint)!;
    if (seen.includes(next.name))
      throw new URDFError(
        m.line,
        el,
        `closes a loop of mimic joints (${[...seen, next.name].join(' → ')}); some joint must lead`,
      );
    if (!isMovable(next))
      throw new URDFError(
        m.line,
        el,
        `follows ${JSON.stringify(next.name)}, a ${next.type} joint, which has no value to follow`,
      );
    seen.push(next.name);
    at = next;
  }
  return { leader: at, multiplier: a, offset: b };
}

/**
 * Turn the build's URDF mimic joints into ChainSpec's: each follows its first leader when the
 * leader is in the chain; else the first of the leader's followers in the chain stands for it (see
 * the module's comment), with the leader's limits mapped onto it, and the others follow that one.
 */
function couple(robot: URDFRobot, build: ChainBuild): void {
  const stand = new Map<string, { index: number; multiplier: number; offset: number }>();
  build.from.forEach((j, k) => {
    if (!j.mimic) return;
    const { leader, multiplier: a, offset: b } = firstLeader(robot, j);
    const l = build.index.get(leader.name);
    const spec = build.joints[k];
    if (l !== undefined) {
      spec.mimic = { joint: l, multiplier: a, offset: b };
      return;
    }
    const s = stand.get(leader.name);
    if (s) {
      // q_k = a·q_L + b with q_L = (q_s − b_s)/a_s: q_k = (a/a_s)·q_s + (b − (a/a_s)·b_s)
      const r = a / s.multiplier;
      spec.mimic = { joint: s.index, multiplier: r, offset: b - r * s.offset };
      return;
    }
    if (a === 0)
      throw new URDFError(
        j.mimic.line,
        `<joint name=${JSON.stringify(j.name)}>: <mimic>`,
        'has multiplier 0: the joint does not move, so make it a fixed joint',
      );
    stand.set(leader.name, { index: k, multiplier: a, offset: b });
    // its range: its own limits ∩ a·[lo_L, hi_L] + b (the bounds swapped when a < 0)
    if (leader.limits) {
      const x = a * leader.limits[0] + b,
        y = a * leader.limits[1] + b;
      const [lo, hi] = a > 0 ? [x, y] : [y, x];
      const own = spec.limits;
      spec.limits = own ? [Math.max(own[0], lo), Math.min(own[1], hi)] : [lo, hi];
      if (spec.limits[0] > spec.limits[1])
        throw new URDFError(
          j.line,
          `<joint name=${JSON.stringify(j.name)}>`,
          `has limits [${own![0]}, ${own![1]}] that it cannot meet while it follows ${JSON.stringify(leader.name)} within that joint's limits [${leader.limits[0]}, ${leader.limits[1]}]`,
        );
    }
  });
}

/**
 * The ChainSpec of a URDF robot from its root link to `tip` (serial: joints and tool) or to each
 * of `tips` (a tree: joints with parents, one effector per tip named as its link). Throws
 * URDFError naming the element and line for bad input (see the module's comment).
 */
export function chainFromURDF(text: string, options: URDFChainOptions = {}): ChainSpec {
  const robot = parseURDF(text);
  const robotEl = `<robot name=${JSON.stringify(robot.name)}>`;
  const root = options.root ?? robot.root;
  if (!linkOf(robot, root))
    throw new URDFError(
      robot.line,
      robotEl,
      `has no <link name=${JSON.stringify(root)}> to be the root`,
    );
  if (options.tip !== undefined && options.tips !== undefined)
    throw new URDFError(robot.line, robotEl, 'was asked for both tip and tips; give one of them');
  const tips = options.tips ? [...options.tips] : [options.tip ?? defaultTip(robot, root)];
  if (tips.length === 0)
    throw new URDFError(robot.line, robotEl, 'was asked for an empty list of tips');
  const build: ChainBuild = { joints: [], from: [], index: new Map() };
  const seen = new Set<string>();
  const ends = tips.map((tip) => ({
    tip,
    ...addPath(build, tipPath(robot, root, tip, seen), tip),
  }));
  couple(robot, build);
  // a serial chain: every joint's parent is the one before it (the default), and the tool
  const spec: ChainSpec = options.tips
    ? {
        name: robot.name,
        joints: build.joints,
        effectors: ends.map((e): EffectorSpec => ({
          name: e.tip,
          parent: e.parent,
          origin: e.origin,
        })),
      }
    : {
        name: robot.name,
        joints: build.joints.map(({ parent: _parent, ...rest }) => rest),
        tool: ends[0].origin,
      };
  try {
    normalizeChainSpec(spec);
  } catch (e) {
    if (!(e instanceof ChainSpecError)) throw e;
    // name the URDF joint a joints[k] field comes from
    const m = /^joints\[(\d+)\]/.exec(e.path);
    const j = m ? build.from[Number(m[1])] : undefined;
    throw j
      ? new URDFError(
          j.line,
          `<joint name=${JSON.stringify(j.name)}>`,
          `gives a chain the solver refuses: ${e.message}`,
        )
      : new URDFError(robot.line, robotEl, `gives a chain the solver refuses: ${e.message}`);
  }
  return spec;
}
