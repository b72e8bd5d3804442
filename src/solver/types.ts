/**
 * The chain format: URDF-like, plain JSON.
 *
 * World pose of the end effector:
 *   base · Π_j [ Trans(origin.xyz) · RPY(origin.rpy) · Motion_j(θ_j) ] · tool
 * where RPY is URDF's R = Rz(yaw)·Ry(pitch)·Rx(roll) and Motion_j is a rotation by θ_j about
 * `axis` (revolute, the default) or a translation θ_j·axis/|axis| (prismatic).
 *
 * Trees (several end effectors, e.g. a character). Each joint names its parent, and the product
 * runs up the parents instead of along the list:
 *   T_j = T_parent(j) · Trans(origin_j.xyz) · RPY(origin_j.rpy) · Motion_j(θ_j),  T_parent = base for a root,
 *   E_e = T_parent(e) · Trans(origin_e.xyz) · RPY(origin_e.rpy)   for each effector e.
 * - `joints[i].parent` is the index of an earlier joint (parent < i, so a tree has no cycles) or
 *   null for a root (it hangs from the base). Absent means i − 1, and null for joint 0: every
 *   serial chain is the tree in which each joint's parent is the one before it.
 * - `effectors: [{ name, parent, origin? }]` puts end-effector frames on joints (`parent` a
 *   joint index, `origin` a Pose like `tool`). Without `effectors` the chain has one effector,
 *   `tool` on the last joint (the identity when `tool` is absent). With both, `tool` is one more
 *   effector named 'tool' on the last joint, and it comes first: effector 0 is the tool whenever
 *   the spec has one, then the listed effectors in order (none of which may then be named 'tool').
 * - `root: 'floating'` (default 'fixed') puts six joints before the listed ones, three prismatic
 *   along x, y, z and three revolute about z, y, x ('root x', 'root y', 'root z', 'root yaw',
 *   'root pitch', 'root roll': Trans(θ₀, θ₁, θ₂)·Rz(θ₃)·Ry(θ₄)·Rx(θ₅)), so that the whole tree
 *   moves and turns freely. It is only shorthand, expanded by the normalizer: the chain has
 *   n + 6 ordinary joints and θ starts with the six root values. In the spec, `parent` indices
 *   (of joints and of effectors) still count the listed joints from 0, and a listed root
 *   (parent null, or joint 0) hangs from the floating root.
 *
 * Coupled joints (URDF's mimic): `joints[i].mimic = { joint: k, multiplier: a, offset: b }` makes
 * joint i follow joint k, q_i = a·θ_k + b. Then θ holds one coordinate per joint without `mimic`
 * (in their order), every joint still has its frame, and the Jacobian's column of a coordinate is
 * the chain rule's sum over the joints it moves, J_c = Σ_{j: c(j) = c} a_j · J_j (a_j = 1 for the
 * leader itself).
 */
export type Vec3 = [number, number, number];
/** Unit quaternion [x, y, z, w]. */
export type Quat = [number, number, number, number];

export interface Pose {
  xyz?: Vec3;
  /** roll, pitch, yaw (rad), as in URDF: R = Rz(yaw)·Ry(pitch)·Rx(roll). */
  rpy?: Vec3;
}

export type JointType = 'revolute' | 'prismatic';

export interface JointSpec {
  name?: string;
  type?: JointType;
  /** Joint axis in the joint's own frame (after origin). Normalized by createChain. */
  axis: Vec3;
  origin?: Pose;
  /** [lo, hi] in rad (revolute) or length units (prismatic). */
  limits?: [number, number];
  /** Index of the parent joint (< this joint's index), or null for a root (on the base). Absent: the joint before (i − 1). */
  parent?: number | null;
  /**
   * A coupled joint (URDF's `<mimic>`): its value follows joint `joint`'s (an index into `joints`,
   * a joint without `mimic`), θ_this = multiplier·θ_joint + offset, so it has no coordinate of
   * its own. θ then has one entry per joint without `mimic` (see Chain.n and Chain.jointCount).
   */
  mimic?: MimicSpec;
}

/** θ_follower = multiplier·θ_leader + offset (multiplier default 1, non-zero; offset default 0). */
export interface MimicSpec {
  joint: number;
  multiplier?: number;
  offset?: number;
}

/** An end-effector frame on a joint: E = T_parent · Trans(origin.xyz) · RPY(origin.rpy). */
export interface EffectorSpec {
  name: string;
  /** Index of the joint the effector is on. */
  parent: number;
  origin?: Pose;
}

/** 'floating': six free joints (x, y, z, yaw, pitch, roll) before the listed ones. */
export type RootType = 'fixed' | 'floating';

export interface ChainSpec {
  name?: string;
  base?: Pose;
  root?: RootType;
  joints: JointSpec[];
  tool?: Pose;
  effectors?: EffectorSpec[];
}
