/**
 * Lesson 10.7, "A real arm: the Panda's elbow": the numbers its text and exercises state,
 * recomputed from first principles, not by the solver. The Panda's URDF is read here with a
 * regular expression (not by src/robots), and its forward kinematics composed by hand:
 *   T_child = T_parent · Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll) · Rot_z(θ)
 * (URDF's fixed-axis roll-pitch-yaw; every Panda joint turns about its z). The 6×7 task J (rows
 * v then ω, world frame, ω weighted by 1 m/rad) is taken by central finite differences of that FK,
 * its SVD by ml-matrix; the self-motion is walked with the null vector of that J, the hand put back
 * by Newton steps with ml-matrix's pseudoinverse. Only the path's poses come from the figure's
 * Play (the iteration is what the figure shows), and their κ and lag are recomputed here.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Matrix, SVD, pseudoInverse } from 'ml-matrix';
import { bundledRobotChains } from '../../build/lessons/robots.ts';
import { figurePathPlay } from '../../src/model/lesson/pathPlay.ts';
import { Figure, figureModel, readFigureOptions } from '../../src/model/lesson/figure.ts';
import { parseAttributes } from '../../src/model/lesson/schema.ts';

const URDF = readFileSync(
  new URL('../../public/robots/panda/panda_arm_hand.urdf', import.meta.url),
  'utf8',
);
const LESSON = readFileSync(new URL('../../lessons/10-7-real-arm.md', import.meta.url), 'utf8');
const deg = (r: number) => (r * 180) / Math.PI;

// ------------------------------------------------------------------ the URDF, read by hand
interface J {
  name: string;
  type: string;
  parent: string;
  child: string;
  xyz: number[];
  rpy: number[];
  lower: number;
  upper: number;
}
const joints: J[] = [
  ...URDF.matchAll(/<joint name="([^"]+)" type="([^"]+)">([\s\S]*?)<\/joint>/g),
].map((m) => {
  const body = m[3]!;
  const attr = (tag: string, a: string) =>
    new RegExp(`<${tag}[^>]*\\b${a}="([^"]*)"`).exec(body)?.[1];
  const nums = (s: string | undefined, d: number[]) => (s ? s.trim().split(/\s+/).map(Number) : d);
  return {
    name: m[1]!,
    type: m[2]!,
    parent: attr('parent', 'link')!,
    child: attr('child', 'link')!,
    xyz: nums(attr('origin', 'xyz'), [0, 0, 0]),
    rpy: nums(attr('origin', 'rpy'), [0, 0, 0]),
    lower: Number(attr('limit', 'lower') ?? -Infinity),
    upper: Number(attr('limit', 'upper') ?? Infinity),
  };
});
/** The joints from panda_link0 to panda_hand, in order. */
const path: J[] = [];
for (let link = 'panda_hand'; link !== 'panda_link0';) {
  const j = joints.find((x) => x.child === link)!;
  path.unshift(j);
  link = j.parent;
}
const moving = path.filter((j) => j.type === 'revolute');
const LOWER = moving.map((j) => j.lower),
  UPPER = moving.map((j) => j.upper);

type M4 = number[]; // row-major 4×4
const mul = (a: M4, b: M4): M4 =>
  Array.from({ length: 16 }, (_, k) => {
    const r = k >> 2,
      c = k & 3;
    return (
      a[4 * r]! * b[c]! +
      a[4 * r + 1]! * b[4 + c]! +
      a[4 * r + 2]! * b[8 + c]! +
      a[4 * r + 3]! * b[12 + c]!
    );
  });
const rot = (axis: 'x' | 'y' | 'z', t: number): M4 => {
  const c = Math.cos(t),
    s = Math.sin(t);
  if (axis === 'x') return [1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1];
  if (axis === 'y') return [c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1];
  return [c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
};
const trans = (p: number[]): M4 => [1, 0, 0, p[0]!, 0, 1, 0, p[1]!, 0, 0, 1, p[2]!, 0, 0, 0, 1];

/** Each joint's frame after its motion (7 revolute ones, then the hand), world coordinates. */
function fk(theta: number[]): { frames: M4[]; hand: M4 } {
  let T: M4 = trans([0, 0, 0]);
  const frames: M4[] = [];
  let k = 0;
  for (const j of path) {
    T = mul(
      T,
      mul(trans(j.xyz), mul(rot('z', j.rpy[2]!), mul(rot('y', j.rpy[1]!), rot('x', j.rpy[0]!)))),
    );
    if (j.type === 'revolute') {
      T = mul(T, rot('z', theta[k++]!));
      frames.push(T);
    }
  }
  return { frames, hand: T };
}
const pos = (T: M4) => [T[3]!, T[7]!, T[11]!];
const R = (T: M4) => [T[0]!, T[1]!, T[2]!, T[4]!, T[5]!, T[6]!, T[8]!, T[9]!, T[10]!];

/** The rotation vector of a 3×3 rotation (row-major), angle·axis. */
function rotVec(r: number[]): number[] {
  const c = Math.min(1, Math.max(-1, (r[0]! + r[4]! + r[8]! - 1) / 2));
  const a = Math.acos(c);
  const v = [r[7]! - r[5]!, r[2]! - r[6]!, r[3]! - r[1]!];
  if (a < 1e-12) return v.map((x) => x / 2);
  return v.map((x) => (x * a) / (2 * Math.sin(a)));
}
const matT = (a: number[]) => [a[0]!, a[3]!, a[6]!, a[1]!, a[4]!, a[7]!, a[2]!, a[5]!, a[8]!];
const mat3 = (a: number[], b: number[]) =>
  Array.from({ length: 9 }, (_, k) => {
    const r = Math.floor(k / 3),
      c = k % 3;
    return a[3 * r]! * b[c]! + a[3 * r + 1]! * b[3 + c]! + a[3 * r + 2]! * b[6 + c]!;
  });

/** The 6×7 J by central differences: v = ∂E/∂θ, ω from R(θ + h)R(θ − h)ᵀ (w = 1 m/rad). */
function jacobian(theta: number[], h = 1e-6): Matrix {
  const J = new Matrix(6, 7);
  for (let j = 0; j < 7; j++) {
    const tp = theta.slice(),
      tm = theta.slice();
    tp[j]! += h;
    tm[j]! -= h;
    const a = fk(tp).hand,
      b = fk(tm).hand;
    const dp = pos(a).map((x, i) => (x - pos(b)[i]!) / (2 * h));
    const w = rotVec(mat3(R(a), matT(R(b)))).map((x) => x / (2 * h));
    [...dp, ...w].forEach((x, i) => J.set(i, j, x));
  }
  return J;
}
const singular = (theta: number[]) => new SVD(jacobian(theta), { autoTranspose: true }).diagonal;
const kappaAt = (theta: number[]) => {
  const s = singular(theta);
  return s[0]! / s[s.length - 1]!;
};

const SWIVEL = [1.5, -0.3, 0, -2.2, 0, 2.0, 0.785];
const LINE = [0, -0.3, 0, -2.2, 0, 2.0, 0.785];
const LINE_START = [0.4737, 0, 0.5155],
  LINE_END = [0.76, 0, 0.5155];

/** The lesson's directive lines, for the figures' options. */
const figureLine = (id: string) =>
  LESSON.split('\n')
    .find((l) => l.startsWith(`::: figure id=${id} `))!
    .replace(/^::: figure /, '');

describe('the Panda of lesson 10.7, from its URDF read by hand', () => {
  it('has the joints and limits the text quotes', () => {
    expect(moving.map((j) => j.name)).toEqual([1, 2, 3, 4, 5, 6, 7].map((k) => `panda_joint${k}`));
    // "joint 4 … from −176° to −4°", "joint 6 from −1° to 215°", "its limit of 166°"
    expect([deg(LOWER[3]!), deg(UPPER[3]!)].map(Math.round)).toEqual([-176, -4]);
    expect([deg(LOWER[5]!), deg(UPPER[5]!)].map(Math.round)).toEqual([-1, 215]);
    expect(Math.round(deg(UPPER[0]!))).toBe(166);
    // "joint 1, already at 86° here"
    expect(Math.round(deg(SWIVEL[0]!))).toBe(86);
    // the exercise's lengths: joint 3 0.316 m along the upper arm, joint 4 0.0825 m aside, joint 5 0.384 m and 0.0825 m back
    const by = (n: string) => joints.find((j) => j.name === n)!;
    expect(by('panda_joint3').xyz).toEqual([0, -0.316, 0]);
    expect(by('panda_joint4').xyz).toEqual([0.0825, 0, 0]);
    expect(by('panda_joint5').xyz).toEqual([-0.0825, 0.384, 0]);
    expect(by('panda_joint6').xyz).toEqual([0, 0, 0]);
  });

  it('matches the chain the build and the page read (chainFromURDF)', () => {
    const chain = bundledRobotChains().get('panda')!;
    expect(chain.n).toBe(7);
    expect(Array.from(chain.lower)).toEqual(LOWER);
    expect(Array.from(chain.upper)).toEqual(UPPER);
  });

  it('starts the line at the hand of its start pose, and the line is 0.29 m long', () => {
    const E = pos(fk(LINE).hand);
    E.forEach((x, i) => expect(Math.abs(x - LINE_START[i]!)).toBeLessThan(5e-5));
    expect((LINE_END[0]! - LINE_START[0]!).toFixed(2)).toBe('0.29');
    expect(figureLine('line')).toContain(`path=${LINE_START.join(',')};${LINE_END.join(',')}`);
    expect(figureLine('line')).toContain('theta=0,-0.3,0,-2.2,0,2.0,0.785 ');
    expect(figureLine('swivel')).toContain('theta=1.5,-0.3,0,-2.2,0,2.0,0.785 ');
  });

  it('has a 6×7 J of rank 6 and a one-dimensional null space, κ = 8.76 at the start', () => {
    for (const t of [SWIVEL, LINE]) {
      const s = singular(t);
      expect(s.length).toBe(6);
      expect(s[5]!).toBeGreaterThan(0.05);
      // {{8.76 kappa figure=swivel}}, {{8.76 kappa figure=line}}: the base turn θ₁ does not change κ
      expect(kappaAt(t).toFixed(2)).toBe('8.76');
    }
  });

  it('is stretched at |θ₄| = 26.8° (the numeric exercise), where κ is about 1.80·10⁴', () => {
    // |P₂ − P₅| over θ₄ on a 0.01° grid: it depends on θ₄ alone (the axes of joints 1 to 3 pass through P₂)
    const dist = (t: number[]) => {
      const f = fk(t).frames;
      const a = pos(f[1]!),
        b = pos(f[4]!);
      return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
    };
    let best = 0,
      bestAt = 0;
    for (let d = -176; d <= -4; d += 0.01) {
      const v = dist([0, 0, 0, (d * Math.PI) / 180, 0, 0, 0]);
      if (v > best) [best, bestAt] = [v, d];
    }
    expect(Math.abs(Math.abs(bestAt) - 26.8)).toBeLessThan(0.05);
    const other = dist([0.7, -0.4, 1.1, (bestAt * Math.PI) / 180, 0.3, 1.2, -0.5]);
    expect(Math.abs(other - best)).toBeLessThan(1e-12);
    // the solution's lean angles
    expect(deg(Math.atan(0.0825 / 0.316)).toFixed(1)).toBe('14.6');
    expect(deg(Math.atan(0.0825 / 0.384)).toFixed(1)).toBe('12.1');
    // {{1.80e4 kappa figure=swivel theta=0,-0.3,0,-26.8deg,0,2.0,0.785}}
    const k = kappaAt([0, -0.3, 0, (-26.8 * Math.PI) / 180, 0, 2.0, 0.785]);
    expect(Math.abs(k - 1.8e4)).toBeLessThan(50);
  });
});

/** The self-motion, walked here: along the null vector of J, the hand put back by Newton steps. */
function walk(start: number[], sign: 1 | -1, length: number, h = 0.01) {
  let t = start.slice();
  const target = fk(start).hand;
  let prev: number[] | null = null;
  const out: { at: number; theta: number[]; kappa: number; err: number }[] = [];
  for (let s = h; s <= length + 1e-9; s += h) {
    // z = (I − J⁺J) d / ‖…‖: d the last step (the first: +θ₁ times sign), so the walk keeps its way
    const Jt = jacobian(t);
    const ref = prev ?? [sign, 0, 0, 0, 0, 0, 0];
    const d = Matrix.columnVector(ref);
    const nz = d.sub(pseudoInverse(Jt).mmul(Jt).mmul(d));
    const len = nz.norm();
    const z = Array.from({ length: 7 }, (_, i) => nz.get(i, 0) / len);
    prev = z;
    t = t.map((x, i) => x + h * z[i]!);
    for (let k = 0; k < 3; k++) {
      const T = fk(t).hand;
      const dp = pos(target).map((x, i) => x - pos(T)[i]!);
      const dw = rotVec(mat3(R(target), matT(R(T))));
      const d = pseudoInverse(jacobian(t)).mmul(Matrix.columnVector([...dp, ...dw]));
      t = t.map((x, i) => x + d.get(i, 0));
    }
    const T = fk(t).hand;
    out.push({
      at: s,
      theta: t,
      kappa: kappaAt(t),
      err: Math.hypot(...pos(T).map((x, i) => x - pos(target)[i]!)),
    });
  }
  return out;
}

describe('the swivel of lesson 10.7', () => {
  const both = ([1, -1] as const).map((sign) => walk(SWIVEL, sign, 3));
  const pastLimit = (t: number[]) => t.findIndex((x, j) => x < LOWER[j]! || x > UPPER[j]!);

  it('holds the hand while four joints move most, θ₄ by less than 10°', () => {
    const all = [...both[0]!, ...both[1]!];
    for (const p of all) expect(p.err).toBeLessThan(1e-9);
    const range = (j: number) =>
      Math.max(...all.map((p) => p.theta[j]!)) - Math.min(...all.map((p) => p.theta[j]!));
    const odd = [0, 2, 4, 6].map(range),
      even = [1, 3, 5].map(range);
    expect(Math.min(...odd)).toBeGreaterThan(Math.max(...even));
    expect(deg(range(3))).toBeLessThan(10);
    // κ "changes a little": it stays within a factor 1.5 of its start along the walk
    for (const p of all) expect(p.kappa / 8.76).toBeGreaterThan(1 / 1.5);
    for (const p of all) expect(p.kappa / 8.76).toBeLessThan(1.5);
  });

  it('carries joint 1 past its limit one way within the slider’s 3 rad, and no joint the other way', () => {
    const hits = both.map((w) => w.find((p) => pastLimit(p.theta) >= 0));
    const one = hits.filter(Boolean);
    expect(one.length).toBe(1);
    expect(pastLimit(one[0]!.theta)).toBe(0);
    // and the figure's slider to the right (positive arc length) is that way
    const chains = bundledRobotChains();
    const fig = new Figure(readFigureOptions(parseAttributes(figureLine('swivel')), chains));
    fig.walkSelfMotion(3);
    expect(fig.model.state().theta[0]!).toBeGreaterThan(UPPER[0]!);
    const way = hits[0] ? 0 : 1;
    expect(Math.abs(fig.model.state().theta[0]! - both[way]!.at(-1)!.theta[0]!)).toBeLessThan(1e-3);
  });
});

describe('κ along the line of lesson 10.7', () => {
  const chains = bundledRobotChains();
  const config = readFigureOptions(parseAttributes(figureLine('line')), chains);
  const play = figurePathPlay(config, figureModel);
  const samples = (() => {
    const n = play.theta.length;
    return Array.from({ length: n }, (_, k) =>
      LINE_START.map((a, i) => a + ((LINE_END[i]! - a) * k) / (n - 1)),
    );
  })();

  it('recomputes κ and the lag of every pose Play reaches', () => {
    play.theta.forEach((t, k) => {
      const th = Array.from(t);
      expect(Math.abs(kappaAt(th) / play.kappa[k]! - 1)).toBeLessThan(1e-4);
      const E = pos(fk(th).hand);
      const lag = Math.hypot(...E.map((x, i) => x - samples[k]![i]!));
      expect(Math.abs(lag - play.positionError[k]!)).toBeLessThan(1e-9);
    });
  });

  it('grows κ more than fourfold, most of it near the end, to 37.9; the hand lags by up to 10.1 mm', () => {
    const K = play.theta.map((t) => kappaAt(Array.from(t)));
    const last = K[K.length - 1]!;
    // {{37.9 play-kappa-end figure=line}}
    expect(last.toFixed(1)).toBe('37.9');
    expect(last / K[0]!).toBeGreaterThan(4);
    // "slowly at first, then steeply": the last fifth of the line holds more than half of log κ's rise
    const at = Math.floor(0.8 * (K.length - 1));
    expect(Math.log(last / K[at]!)).toBeGreaterThan(0.5 * Math.log(last / K[0]!));
    // {{10.1 play-max-lag figure=line scale=1000}} mm, from the poses and the samples
    const lags = play.theta.map((t, k) =>
      Math.hypot(...pos(fk(Array.from(t)).hand).map((x, i) => x - samples[k]![i]!)),
    );
    expect((Math.max(...lags) * 1000).toFixed(1)).toBe('10.1');
    // the hand keeps its orientation to within a hundredth of a radian
    const R0 = R(fk(LINE).hand);
    for (const t of play.theta) {
      const a = Math.hypot(...rotVec(mat3(R0, matT(R(fk(Array.from(t)).hand)))));
      expect(a).toBeLessThan(1e-2);
    }
  });

  it('ends just inside the reach: Newton steps from the last pose put the hand on the end, where κ is larger still', () => {
    let t = Array.from(play.theta[play.theta.length - 1]!);
    const R0 = R(fk(LINE).hand);
    const miss = () => {
      const T = fk(t).hand;
      return [...LINE_END.map((x, i) => x - pos(T)[i]!), ...rotVec(mat3(R0, matT(R(T))))];
    };
    for (let k = 0; k < 30; k++) {
      const d = pseudoInverse(jacobian(t)).mmul(Matrix.columnVector(miss()));
      t = t.map((x, i) => x + d.get(i, 0));
    }
    expect(Math.hypot(...miss())).toBeLessThan(1e-9);
    t.forEach((x, j) => {
      expect(x).toBeGreaterThanOrEqual(LOWER[j]!);
      expect(x).toBeLessThanOrEqual(UPPER[j]!);
    });
    expect(kappaAt(t)).toBeGreaterThan(kappaAt(Array.from(play.theta[play.theta.length - 1]!)));
  });
});
