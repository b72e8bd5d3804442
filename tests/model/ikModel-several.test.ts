/**
 * The IK model's several-goal form (src/model/ikModel.ts, issue 20: one model for every page): a
 * tree's goals, one per effector, on the same model, state and solver as the playground's one
 * goal. Golden values: positions by forwardKinematics, J by central differences of it (h = 1e-6),
 * σ by ml-matrix's SVD (an independent reference), the solver's own preview by a second solver.
 */
import { describe, expect, it } from 'vitest';
import { SingularValueDecomposition, Matrix } from 'ml-matrix';
import { IKModel } from '../../src/model/ikModel.ts';
import { SettingError } from '../../src/model/options.ts';
import {
  IKSolver,
  anyPresetByKey,
  createChain,
  forwardKinematics,
  treeReach,
} from '../../src/solver/index.ts';

function tree(key: string, o: Partial<ConstructorParameters<typeof IKModel>[0]> = {}): IKModel {
  const p = anyPresetByKey(key);
  return new IKModel({ chain: createChain(p.spec), chainKey: key, theta: p.home, ...o });
}

const dist = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('IKModel, several goals', () => {
  it.each(['humanoid', 'ytree', 'doubley', 'luxo'])(
    '%s: a tree takes the several-goal form, every goal on its effector, the effectors as FK places them',
    (key) => {
      const m = tree(key),
        s = m.state();
      expect(s.form).toBe('several');
      expect(s.goal).toBeNull();
      const fk = forwardKinematics(s.chain, s.theta).effectors;
      expect(s.effectors.map((e) => e.name)).toEqual(fk.map((e) => e.name));
      s.effectors.forEach((e, i) => {
        expect(dist(e.position, fk[i].position)).toBeLessThan(1e-14);
        expect(dist(e.goal, e.position)).toBeLessThan(1e-14);
        expect(e.status).toBe('reached');
        expect(e.pinned).toBe(false);
      });
      expect(s.rowBlocks.map((b) => b.rows)).toEqual(fk.map(() => 3));
      // λ: a page's default on a tree, 0.05 × the longest path from the base to an effector
      // (not the sum of every branch, chain.scale)
      expect(s.lambda).toBe(0.05 * treeReach(s.chain));
      expect(s.lambda).toBeLessThan(0.05 * s.chain.scale);
    },
  );

  it('humanoid: the record’s stacked J is the central difference of FK, and its σ are ml-matrix’s', () => {
    const m = tree('humanoid');
    m.setEffectorGoal('left hand', [0.3, 0.4, 1.2]);
    m.step(3);
    const s = m.state(),
      n = s.chain.n,
      h = 1e-6,
      rows = s.record.m;
    expect(rows).toBe(3 * s.effectors.length);
    const fkAt = (t: Float64Array) => forwardKinematics(s.chain, t).effectors;
    let worst = 0;
    for (let j = 0; j < n; j++) {
      const tp = s.theta.slice(),
        tm = s.theta.slice();
      tp[j] += h;
      tm[j] -= h;
      const a = fkAt(tp),
        b = fkAt(tm);
      for (let e = 0; e < s.effectors.length; e++)
        for (let c = 0; c < 3; c++) {
          const fd = (a[e].position[c] - b[e].position[c]) / (2 * h);
          worst = Math.max(worst, Math.abs(fd - s.record.J[(3 * e + c) * n + j]));
        }
    }
    expect(worst).toBeLessThan(1e-8);
    const J = new Matrix(rows, n);
    for (let i = 0; i < rows; i++) for (let j = 0; j < n; j++) J.set(i, j, s.record.J[i * n + j]);
    const ref = new SingularValueDecomposition(J, { autoTranspose: true }).diagonal;
    s.record.sigma.forEach((x, i) => expect(Math.abs(x - ref[i])).toBeLessThan(1e-12 * ref[0]));
  });

  it('humanoid: a dragged hand is reached while a pinned foot holds position and orientation; each effector’s error is ‖G − E‖ by FK', () => {
    for (const pinsFirst of [false, true]) {
      const m = tree('humanoid');
      m.setPinsFirst(pinsFirst);
      m.pin('left foot', true);
      const foot = m.state().effectors.find((e) => e.name === 'left foot')!;
      expect(foot.pinned).toBe(true);
      expect(foot.orientation).not.toBeNull();
      const hand = m.state().effectors.find((e) => e.name === 'left hand')!.position;
      m.setEffectorGoal('left hand', [hand[0] + 0.2, hand[1], hand[2] + 0.2]);
      m.step(2000);
      const s = m.state();
      expect(m.running).toBe(false);
      const after = (name: string) => s.effectors.find((e) => e.name === name)!;
      expect(after('left hand').error).toBeLessThan(1e-6);
      expect(dist(after('left foot').position, foot.position)).toBeLessThan(1e-6);
      expect(after('left foot').angle).toBeLessThan(1e-6);
      expect(s.rowBlocks.find((b) => b.name === 'left foot')!.rows).toBe(6);
      const fk = forwardKinematics(s.chain, s.theta).effectors;
      s.effectors.forEach((e, i) =>
        expect(Math.abs(e.error - dist(e.goal, fk[i].position))).toBeLessThan(1e-12),
      );
    }
  });

  it('the state’s record is the step the solver takes next: the preview solver (mirror of several goals) agrees with the solve', () => {
    const m = tree('doubley', { mode: 'step' });
    m.setEffectorGoal('left front tip', [0.4, 0.9, 1.6]);
    const before = m.state();
    expect(before.record.status).toBe('running');
    m.step(1);
    const after = m.state();
    // the main arm steps by the normal equations (lean), the preview by the SVD: equal to roundoff
    const d = before.record.dTheta,
      taken = after.lastStep!.dTheta;
    let worst = 0;
    for (let j = 0; j < d.length; j++) worst = Math.max(worst, Math.abs(d[j] - taken[j]));
    expect(worst).toBeLessThan(1e-9 * Math.max(1, before.record.dThetaNorm));
    for (let j = 0; j < d.length; j++)
      expect(after.theta[j]).toBeCloseTo(before.theta[j] + taken[j], 12);
  });

  it('IKSolver.mirror of several goals: the mirror’s next step is the original’s, bit for bit, priorities included', () => {
    const p = anyPresetByKey('humanoid'),
      chain = createChain(p.spec);
    const goals = [
      { effector: 'left hand', position: [0.35, 0.3, 1.25], priority: 2 },
      { effector: 'right hand', position: [0.3, -0.35, 1.0], priority: 2 },
      { ...pinGoalOf(chain, p.home, 'left foot'), priority: 1 },
    ];
    const a = new IKSolver(chain, p.home).setGoals(goals);
    for (let i = 0; i < 4; i++) a.step();
    const b = new IKSolver(chain).mirror(a);
    const ra = a.step(),
      rb = b.step();
    expect(Array.from(rb.dTheta)).toEqual(Array.from(ra.dTheta));
    expect(Array.from(rb.positionErrors)).toEqual(Array.from(ra.positionErrors));
    expect(rb.iteration).toBe(ra.iteration);
    // and back to one goal: a mirror that had several takes one again
    a.setGoal({ position: [0.1, 0.1, 1.5] });
    a.step();
    const r2 = b.mirror(a).step(),
      r1 = a.step();
    expect(r2.m).toBe(3);
    expect(Array.from(r2.dTheta)).toEqual(Array.from(r1.dTheta));
  });

  it('bad input names its field and changes nothing', () => {
    const m = tree('humanoid');
    const v = m.state().version;
    const throwsNaming = (f: () => void, field: string) => {
      try {
        f();
      } catch (e) {
        expect(e).toBeInstanceOf(SettingError);
        expect((e as SettingError).field).toBe(field);
        return;
      }
      throw new Error(`expected a SettingError naming ${field}`);
    };
    throwsNaming(() => m.setGoal([0, 0, 1]), 'goal');
    throwsNaming(() => m.setOrientation([0, 0, 0, 1]), 'orientation');
    throwsNaming(() => m.setEffectorGoal('tail', [0, 0, 1]), 'effector');
    throwsNaming(() => m.setEffectorGoal('left hand', [0, NaN, 1]), 'goals.left hand[1]');
    throwsNaming(() => m.setEffectorGoal('left hand', [0, 1e9, 1]), 'goals.left hand[1]');
    throwsNaming(() => m.setEffectorGoals([]), 'goals');
    throwsNaming(() => m.pin('left hand', 'yes' as unknown as boolean), 'on');
    expect(m.state().version).toBe(v);
    const serial = new IKModel({
      chain: createChain(anyPresetByKey('arm7').spec),
      chainKey: 'arm7',
    });
    throwsNaming(() => serial.pin(serial.state().effectors[0].name, true), 'pinned');
  });

  it('a serial chain asked for the several-goal form (the character page’s) has its one effector’s goal, pins and all', () => {
    const m = new IKModel({
      chain: createChain(anyPresetByKey('arm7').spec),
      chainKey: 'arm7',
      form: 'several',
    });
    const s = m.state();
    expect(s.form).toBe('several');
    expect(s.effectors).toHaveLength(1);
    m.pin(s.effectors[0].name, true);
    expect(m.state().rowBlocks[0].rows).toBe(6);
  });
});

function pinGoalOf(chain: ReturnType<typeof createChain>, theta: ArrayLike<number>, name: string) {
  const e = forwardKinematics(chain, theta).effectors.find((x) => x.name === name)!;
  return { effector: name, position: [...e.position], orientation: [...e.orientation] };
}
