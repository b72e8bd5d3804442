/**
 * Independent forward kinematics of trees for tests: ml-matrix 4×4 products that follow the
 * parents, read from the raw ChainSpec (the JSON) with its defaults applied here, written without
 * the solver's code (not its normalizer, not its floating-root expansion), and the stacked
 * Jacobian by central finite differences of it.
 *
 *   T_j = T_parent(j) · Trans(origin_j.xyz) · RPY(origin_j.rpy) · Motion_j(θ_j),  T_parent = base for a root,
 *   E_e = T_parent(e) · Trans(origin_e.xyz) · RPY(origin_e.rpy),
 * with a floating root: T_root = base · Trans(θ₀, θ₁, θ₂) · Rz(θ₃) · Ry(θ₄) · Rx(θ₅), the listed
 * joints' values after it (θ₆ …), and their roots (parent null) hanging from T_root.
 */
import { Matrix } from 'ml-matrix';
import type { ChainSpec, EffectorSpec, JointSpec, Pose, Vec3 } from '../../src/solver/types.ts';
import { mulberry32 } from './random.ts';
import { Rx, Ry, Rz, Trans, position, rotAbout, rotation, rotationVector } from './referenceFK.ts';

const full = (p?: Pose): Required<Pose> => ({ xyz: p?.xyz ?? [0, 0, 0], rpy: p?.rpy ?? [0, 0, 0] });
/** URDF: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll). */
const poseMatrix = (p?: Pose) => {
  const q = full(p);
  return Trans(q.xyz).mmul(Rz(q.rpy[2])).mmul(Ry(q.rpy[1])).mmul(Rx(q.rpy[0]));
};
const unit = (a: number[]) => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return a.map((x) => x / l);
};

export interface RefTreeFK {
  /** Every joint's frame, the floating root's six first when there is one. */
  frames: Matrix[];
  /** Every effector, in the chain's order: the tool first (when the spec has one), then `effectors`. */
  effectors: { name: string; frame: Matrix }[];
}

/** The effectors of a spec, in order: [name, joint index among the listed joints, origin]. */
export function referenceEffectors(spec: ChainSpec): [string, number, Pose | undefined][] {
  const last = spec.joints.length - 1;
  const listed = (spec.effectors ?? []).map((e): [string, number, Pose | undefined] => [
    e.name,
    e.parent,
    e.origin,
  ]);
  if (spec.tool !== undefined || spec.effectors === undefined)
    return [['tool', last, spec.tool], ...listed];
  return listed;
}

/** The reference FK of a raw spec at θ (θ has the floating root's six values first, when floating). */
export function referenceTreeFK(spec: ChainSpec, theta: ArrayLike<number>): RefTreeFK {
  const frames: Matrix[] = [];
  let rootFrame = poseMatrix(spec.base);
  let k = 0;
  if (spec.root === 'floating') {
    let T = rootFrame;
    for (let c = 0; c < 3; c++) {
      const v = [0, 0, 0];
      v[c] = theta[k++];
      T = T.mmul(Trans(v));
      frames.push(T);
    }
    for (const R of [Rz, Ry, Rx]) {
      T = T.mmul(R(theta[k++]));
      frames.push(T);
    }
    rootFrame = T;
  }
  const off = k;
  const own: Matrix[] = [];
  spec.joints.forEach((j, i) => {
    const parent = j.parent === undefined ? (i === 0 ? null : i - 1) : j.parent;
    if (parent !== null && !(parent >= 0 && parent < i))
      throw new Error(`referenceTreeFK: joints[${i}].parent ${parent} is not an earlier joint`);
    const P = parent === null ? rootFrame : own[parent];
    const u = unit(j.axis);
    const q = theta[off + i];
    const motion = j.type === 'prismatic' ? Trans(u.map((a) => a * q)) : rotAbout(u, q);
    const T = P.mmul(poseMatrix(j.origin)).mmul(motion);
    own.push(T);
    frames.push(T);
  });
  const effectors = referenceEffectors(spec).map(([name, parent, origin]) => ({
    name,
    frame: own[parent].mmul(poseMatrix(origin)),
  }));
  return { frames, effectors };
}

/** The number of joint values of a raw spec (the floating root's six included). */
export const referenceDof = (spec: ChainSpec) =>
  spec.joints.length + (spec.root === 'floating' ? 6 : 0);

/**
 * The stacked Jacobian by central finite differences of referenceTreeFK, h = 1e-6, as rows
 * (effector by effector, in the order of `names`; 3 rows v per effector, or 6 rows v then ω):
 *   v_j ≈ (P_e(θ + h e_j) − P_e(θ − h e_j)) / 2h,  ω_j ≈ rotvec(R_e(θ + h e_j) · R_e(θ − h e_j)ᵀ) / 2h.
 */
export function treeFiniteDifferenceJacobian(
  spec: ChainSpec,
  theta: number[],
  rows: 'position' | 'pose' = 'pose',
  names?: string[],
  h = 1e-6,
): number[][] {
  const all = referenceEffectors(spec).map((e) => e[0]);
  const which = (names ?? all).map((nm) => all.indexOf(nm));
  const r = rows === 'position' ? 3 : 6;
  const J = Array.from({ length: r * which.length }, () => new Array<number>(theta.length).fill(0));
  theta.forEach((_, j) => {
    const plus = [...theta],
      minus = [...theta];
    plus[j] += h;
    minus[j] -= h;
    const Ep = referenceTreeFK(spec, plus).effectors,
      Em = referenceTreeFK(spec, minus).effectors;
    which.forEach((e, s) => {
      const pp = position(Ep[e].frame),
        pm = position(Em[e].frame);
      for (let c = 0; c < 3; c++) J[r * s + c][j] = (pp[c] - pm[c]) / (2 * h);
      if (r === 6) {
        const w = rotationVector(rotation(Ep[e].frame).mmul(rotation(Em[e].frame).transpose()));
        for (let c = 0; c < 3; c++) J[r * s + 3 + c][j] = w[c] / (2 * h);
      }
    });
  });
  return J;
}

/** Whether joint j (the floating root's joints first) moves effector e of a raw spec: the effector's joint or one of its ancestors. */
export function referenceMoves(spec: ChainSpec, j: number, e: number): boolean {
  const off = spec.root === 'floating' ? 6 : 0;
  if (j < off) return true;
  let k: number | null = referenceEffectors(spec)[e][1];
  while (k !== null) {
    if (k === j - off) return true;
    const p: number | null | undefined = spec.joints[k].parent;
    k = p === undefined ? (k === 0 ? null : k - 1) : p;
  }
  return false;
}

/** A random tree: parents < i (now and then null: several roots), random axes (some exactly ±e_k), origins (some without rpy), some prismatic joints, 1–4 effectors, sometimes a tool, sometimes a floating root. */
export function randomTree(seed: number): ChainSpec {
  const rand = mulberry32(seed);
  const r = (lo: number, hi: number) => lo + (hi - lo) * rand();
  const n = 2 + Math.floor(rand() * 11);
  const joints: JointSpec[] = [];
  for (let i = 0; i < n; i++) {
    const kind = rand();
    const axis: Vec3 =
      kind < 0.3
        ? (
            [
              [1, 0, 0],
              [0, -1, 0],
              [0, 0, 1],
            ] as Vec3[]
          )[Math.floor(rand() * 3)]
        : [r(-1, 1), r(-1, 1), r(-1, 1)];
    const prismatic = rand() < 0.25;
    const j: JointSpec = {
      axis,
      origin: {
        xyz: [r(-0.5, 0.5), r(-0.5, 0.5), r(0, 0.6)],
        ...(rand() < 0.6 ? { rpy: [r(-2, 2), r(-2, 2), r(-2, 2)] as Vec3 } : {}),
      },
    };
    if (prismatic) Object.assign(j, { type: 'prismatic', limits: [r(-0.5, 0), r(0, 0.5)] });
    // a random earlier parent; now and then none (a root), now and then the default (absent: i − 1)
    const u = rand();
    if (i > 0) j.parent = u < 0.1 ? null : u < 0.3 ? undefined : Math.floor(rand() * i);
    if (j.parent === undefined) delete j.parent;
    joints.push(j);
  }
  const m = 1 + Math.floor(rand() * 4);
  const effectors: EffectorSpec[] = Array.from({ length: m }, (_, k) => ({
    name: `e${k}`,
    parent: Math.floor(rand() * n),
    origin: {
      xyz: [r(-0.3, 0.3), r(-0.3, 0.3), r(0, 0.3)],
      rpy: [r(-1, 1), r(-1, 1), r(-1, 1)] as Vec3,
    },
  }));
  const spec: ChainSpec = {
    name: `random tree ${seed}`,
    base: { xyz: [r(-1, 1), r(-1, 1), r(-1, 1)], rpy: [r(-1, 1), r(-1, 1), r(-1, 1)] },
    joints,
    effectors,
  };
  if (rand() < 0.3) spec.tool = { xyz: [r(-0.2, 0.2), 0, r(0, 0.2)] };
  if (rand() < 0.3) spec.root = 'floating';
  return spec;
}
