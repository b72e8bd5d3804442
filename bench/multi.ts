/**
 * npm run bench, section 5: IKSolver.step() on the humanoid (issue 12, item 3's goal:
 * "a humanoid with 5 goals, median step() ≤ 50 µs").
 *
 * The drag: the 5 goals start at the effectors' poses at home and, every DRAG_EVERY steps, the
 * moving ones step along small circles (DRAG_RADIUS), as a mouse drag would move them, so that
 * every step does real work (the solver never stops as converged: the count of steps that did
 * no work is printed, and must be 0). One pass is STEPS steps from home; each step is timed on
 * its own (setGoalPosition untimed), and per step the fastest of the timed passes, over
 * PROCESSES processes, counts; the figure is the median over the steps.
 *
 * Cases: 5 position goals (15×33 stacked J), DLS (the default) and pinv; 5 pose goals (30×33);
 * priorities: both feet pinned (pinGoal, pose, priority 1) while the hands and the head (position,
 * priority 2) are dragged (21×33 stacked J, two levels).
 *
 * Peers in the same run:
 *   - the serial IKSolver's step() on a comparable chain, with the same drag: snake(33) (a 33-column
 *     J like the humanoid's; position goal, 3×33) and arm7 (3×7), in the same process;
 *   - the textbook step on the very same stacked J's and dX: ml-matrix's SVD and pseudoinverse,
 *     dΘ = pseudoInverse(J)·dX, in a process of its own (loading ml-matrix slows the code around it).
 * And a breakdown of our step into its parts, timed on the same poses: frames (computeFrames),
 * the stacked J (stackedJacobianFromFrames, pose rows of the goals' effectors), the SVD (svdInto,
 * warm-started as the step does), and gains + dΘ (dlsGains, applyGains).
 */
import { timePerCall } from './timing.ts';
import {
  IKSolver,
  SVDWorkspace,
  TREE_PRESETS,
  applyGains,
  computeFrames,
  createChain,
  dlsGains,
  effectorIndices,
  forwardKinematics,
  pinGoal,
  presets,
  stackedJacobianFromFrames,
  svdInto,
  type Chain,
  type MultiGoal,
  type IKOptions,
} from '../src/solver/index.ts';

/** The goal of issue 12, item 3 (µs, median step()). */
export const MULTI_STEP_TARGET_US = 50;
const STEPS = 1200;
const DRAG_EVERY = 1;
const DRAG_RADIUS = 0.03;
const WARM_PASSES = 4;
const TIMED_PASSES = 3;

export interface MultiCase {
  key: string;
  name: string;
  options: IKOptions;
  goals: (chain: Chain, home: number[]) => { goals: MultiGoal[]; moving: number[] };
}

const EFFECTORS = ['head', 'left hand', 'right hand', 'left foot', 'right foot'];

function homeGoals(chain: Chain, home: number[], pose: boolean): MultiGoal[] {
  const fk = forwardKinematics(chain, home);
  return EFFECTORS.map((name) => {
    const e = fk.effectors.find((x) => x.name === name)!;
    return {
      effector: name,
      position: [...e.position],
      ...(pose ? { orientation: [...e.orientation] } : {}),
    };
  });
}

export const MULTI_CASES: MultiCase[] = [
  {
    key: 'dls-pos',
    name: '5 position goals, DLS (default)',
    options: {},
    goals: (c, h) => ({ goals: homeGoals(c, h, false), moving: [0, 1, 2, 3, 4] }),
  },
  {
    key: 'pinv-pos',
    name: '5 position goals, pinv',
    options: { method: 'pinv' },
    goals: (c, h) => ({ goals: homeGoals(c, h, false), moving: [0, 1, 2, 3, 4] }),
  },
  {
    key: 'dls-pose',
    name: '5 pose goals, DLS',
    options: {},
    goals: (c, h) => ({ goals: homeGoals(c, h, true), moving: [0, 1, 2, 3, 4] }),
  },
  {
    key: 'dls-prio',
    name: 'feet pinned p1, hands+head p2, DLS',
    options: {},
    goals: (c, h) => ({
      goals: [
        pinGoal(c, h, 'left foot'),
        pinGoal(c, h, 'right foot'),
        ...homeGoals(c, h, false)
          .slice(0, 3)
          .map((g) => ({ ...g, priority: 2 })),
        // pinGoal's goals have priority 1 (the default)
      ],
      moving: [2, 3, 4],
    }),
  },
];

/** The drag's target of goal g at tick t: a small circle about its start, a phase per goal. */
function dragTarget(base: number[], g: number, t: number): [number, number, number] {
  const a = 0.0125 * t + 1.3 * g;
  return [
    base[0] + DRAG_RADIUS * (Math.cos(a) - 1),
    base[1] + DRAG_RADIUS * Math.sin(a),
    base[2] + 0.5 * DRAG_RADIUS * Math.sin(0.7 * a),
  ];
}

/** A solver for one case and a function that runs one pass of the drag, calling onStep around each step. */
function multiRig(c: MultiCase) {
  const { spec, home } = TREE_PRESETS.humanoid();
  const chain = createChain(spec);
  const { goals, moving } = c.goals(chain, home);
  const solver = new IKSolver(chain, home, c.options);
  // stepped as the character page steps it (lean: DLS by the normal equations, no SVD a step)
  solver.leanSteps = true;
  const bases = goals.map((g) => Array.from(g.position));
  const reset = () => {
    solver.setTheta(home);
    solver.setGoals(goals);
  };
  const drag = (t: number) => {
    for (const g of moving) {
      const p = dragTarget(bases[g], g, t);
      solver.setGoalPosition(g, p[0], p[1], p[2]);
    }
  };
  return { chain, home, goals, solver, reset, drag };
}

export interface MultiFigures {
  key: string;
  name: string;
  rows: number;
  micros: number[];
  idle: number;
  maxError: number;
  /** the breakdown (µs per call), DLS position case only */
  parts?: { frames: number; jacobian: number; svd: number; gains: number; sweeps: number };
}

/** Per step of the drag, the fastest of TIMED_PASSES passes (µs), after WARM_PASSES untimed ones. */
function timeDrag(
  reset: () => void,
  drag: (t: number) => void,
  step: () => void,
  steps: number,
): number[] {
  const micros = new Float64Array(steps);
  const pass = () => {
    reset();
    for (let i = 0; i < steps; i++) {
      if (i % DRAG_EVERY === 0) drag(i / DRAG_EVERY);
      const t0 = performance.now();
      step();
      micros[i] = (performance.now() - t0) * 1000;
    }
  };
  for (let p = 0; p < WARM_PASSES; p++) pass();
  const best = new Array<number>(steps).fill(Infinity);
  for (let p = 0; p < TIMED_PASSES; p++) {
    pass();
    for (let i = 0; i < steps; i++) best[i] = Math.min(best[i], micros[i]);
  }
  return best;
}

/** Section 'multi': every case, then the breakdown of the DLS position case. */
export function multiOurs(quick: boolean): MultiFigures[] {
  const steps = quick ? 400 : STEPS;
  const out: MultiFigures[] = [];
  for (const c of MULTI_CASES) {
    const { solver, reset, drag } = multiRig(c);
    let idle = 0,
      maxError = 0;
    const micros = timeDrag(
      reset,
      drag,
      () => {
        const r = solver.step();
        if (r.status !== 'running' || r.dThetaNorm === 0) idle++;
        maxError = Math.max(maxError, r.totalError);
      },
      steps,
    );
    out.push({
      key: c.key,
      name: c.name,
      rows: solver.record.m,
      micros,
      idle: idle / (WARM_PASSES + TIMED_PASSES),
      maxError,
    });
  }
  out[0].parts = breakdown(steps);
  return out;
}

/** A case's poses along the drag (Θ before each step), its stacked J and dX (default: the DLS position case). */
export function dragStates(steps: number, caseIndex = 0) {
  const { chain, solver, reset, drag } = multiRig(MULTI_CASES[caseIndex]);
  const thetas: Float64Array[] = [],
    Js: Float64Array[] = [],
    dXs: Float64Array[] = [];
  reset();
  for (let i = 0; i < steps; i++) {
    if (i % DRAG_EVERY === 0) drag(i / DRAG_EVERY);
    thetas.push(Float64Array.from(solver.theta));
    solver.step();
    Js.push(Float64Array.from(solver.stackedJacobian));
    dXs.push(Float64Array.from(solver.stackedError));
  }
  return { chain, m: solver.record.m, thetas, Js, dXs };
}

/** Our step's parts, each timed alone over the drag's poses (the fastest of 5 rounds). */
function breakdown(steps: number): MultiFigures['parts'] {
  const { chain, m, thetas, Js, dXs } = dragStates(steps);
  const n = chain.n;
  const frames = new Float64Array(16 * chain.frameCount);
  const sel = effectorIndices(chain, EFFECTORS);
  const J6 = new Float64Array(6 * EFFECTORS.length * n);
  const ws = new SVDWorkspace().reserve(m, n).reservePrecondition();
  const gains = new Float64Array(Math.min(m, n)),
    dTheta = new Float64Array(n);
  const fFrames = (i: number) => {
    computeFrames(chain, thetas[i], frames);
  };
  const fJac = (i: number) => {
    computeFrames(chain, thetas[i], frames);
    stackedJacobianFromFrames(chain, frames, J6, 'pose', sel);
  };
  const warm = { warmStart: true };
  let sweeps = 0;
  const fSVD = (i: number) => {
    sweeps += svdInto(ws, Js[i], m, n, warm).sweeps;
  };
  const fGains = (i: number) => {
    dlsGains(gains, ws.S, ws.k, 0.05, 1e-12);
    applyGains(dTheta, ws, dXs[i], gains);
  };
  const best = [Infinity, Infinity, Infinity, Infinity];
  for (let r = 0; r < 5; r++) {
    best[0] = Math.min(best[0], timePerCall(fFrames, steps, 60));
    best[1] = Math.min(best[1], timePerCall(fJac, steps, 60));
    best[2] = Math.min(best[2], timePerCall(fSVD, steps, 60));
    best[3] = Math.min(best[3], timePerCall(fGains, steps, 60));
  }
  // the mean sweeps per SVD, counted on one pass in order
  sweeps = 0;
  for (let i = 0; i < steps; i++) fSVD(i);
  return {
    frames: best[0],
    jacobian: best[1] - best[0],
    svd: best[2],
    gains: best[3],
    sweeps: sweeps / steps,
  };
}

export interface SerialFigures {
  name: string;
  micros: number[];
  idle: number;
}

/** The serial IKSolver's step() with the same drag of its one position goal (the tool). */
export function serialOurs(quick: boolean): SerialFigures[] {
  const steps = quick ? 400 : STEPS;
  const cases: [string, ReturnType<typeof presets.arm7>][] = [
    ['snake(33), 3×33, DLS', presets.snake(33)],
    ['arm7, 3×7, DLS', presets.arm7()],
  ];
  return cases.map(([name, { spec, home }]) => {
    const chain = createChain(spec);
    const solver = new IKSolver(chain, home);
    const base = Array.from(forwardKinematics(chain, home).position);
    const goal = { position: new Float64Array(3) };
    let idle = 0;
    const micros = timeDrag(
      () => {
        solver.setTheta(home);
        goal.position.set(base);
        solver.setGoal(goal);
      },
      (t) => {
        goal.position.set(dragTarget(base, 1, t));
        solver.setGoal(goal);
      }, // phase 1: G ≠ E at step 0
      () => {
        const r = solver.step();
        if (r.status !== 'running') idle++;
      },
      steps,
    );
    return { name, micros, idle: idle / (WARM_PASSES + TIMED_PASSES) };
  });
}

/** Section 'multi-ml': the textbook step, dΘ = pinv(J)·dX with ml-matrix, on the drag's stacked J's. */
export async function multiML(quick: boolean): Promise<{ svd: number; pinvStep: number }> {
  const steps = quick ? 400 : STEPS;
  const ml = await import('ml-matrix');
  const { m, chain, Js, dXs } = dragStates(steps);
  const n = chain.n;
  const mats = Js.map((J) => ml.Matrix.from1DArray(m, n, Array.from(J)));
  const rhs = dXs.map((d) => ml.Matrix.columnVector(Array.from(d)));
  let sink = 0;
  const fSVD = (i: number) => {
    sink += new ml.SVD(mats[i], { autoTranspose: true }).diagonal[0];
  };
  const fStep = (i: number) => {
    sink += ml.pseudoInverse(mats[i]).mmul(rhs[i]).get(0, 0);
  };
  let svd = Infinity,
    pinvStep = Infinity;
  for (let r = 0; r < (quick ? 3 : 7); r++) {
    svd = Math.min(svd, timePerCall(fSVD, steps, quick ? 60 : 150));
    pinvStep = Math.min(pinvStep, timePerCall(fStep, steps, quick ? 60 : 150));
  }
  if (!Number.isFinite(sink)) throw new Error('multi-ml: non-finite result');
  return { svd, pinvStep };
}

const q = (xs: number[], p: number) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};
const fmt = (x: number, d = 1) => x.toFixed(d).padStart(8);

export function printMulti(
  ours: MultiFigures[],
  serial: SerialFigures[],
  ml: { svd: number; pinvStep: number },
  processes: number,
): void {
  console.log(
    `\n## IKSolver.step() on the humanoid (33 joints with the floating root), 5 goals dragged (issue 12, item 3: median ≤ ${MULTI_STEP_TARGET_US} µs)`,
  );
  console.log(
    `   (goals on ${DRAG_RADIUS} m circles, moved every step; ${ours[0].micros.length} steps from home, each timed alone; per step the fastest`,
  );
  console.log(
    `    of ${TIMED_PASSES} passes after ${WARM_PASSES} warm-up ones, in each of ${processes} process${processes === 1 ? '' : 'es'}; median and p90 over the steps. "idle": steps that did no work)`,
  );
  const ref = q(serial[0].micros, 0.5);
  console.log(
    `   ${'case'.padEnd(38)} ${'J'.padStart(6)} ${'median µs'.padStart(10)} ${'p90 µs'.padStart(8)} ${'target'.padStart(8)} ${'it / serial snake(33)'.padStart(22)} ${'ml pinv / it'.padStart(13)}  idle`,
  );
  for (const r of ours) {
    const med = q(r.micros, 0.5);
    const met = med <= MULTI_STEP_TARGET_US ? 'met' : 'MISSED';
    const mlRatio =
      r.key === 'dls-pos' || r.key === 'pinv-pos' ? `${(ml.pinvStep / med).toFixed(2)}×` : '';
    console.log(
      `   ${r.name.padEnd(38)} ${`${r.rows}×33`.padStart(6)} ${fmt(med, 1).padStart(10)} ${fmt(q(r.micros, 0.9), 1)} ${met.padStart(8)} ${`${(med / ref).toFixed(2)}×`.padStart(22)} ${mlRatio.padStart(13)}  ${r.idle}`,
    );
  }
  console.log('\n   peers, the same drag of one goal (the tool), in the same process as ours:');
  for (const s of serial)
    console.log(
      `   ${`IKSolver.step(), ${s.name}`.padEnd(45)} ${fmt(q(s.micros, 0.5), 1).padStart(10)} ${fmt(q(s.micros, 0.9), 1)}  idle ${s.idle}`,
    );
  console.log(
    `   the textbook step on the same 15×33 J's and dX (ml-matrix 6.15, a process of its own; the fastest of 7 rounds, 3 with --quick):`,
  );
  console.log(`   ${'ml-matrix new SVD(J) alone'.padEnd(45)} ${fmt(ml.svd, 1).padStart(10)}`);
  console.log(
    `   ${'ml-matrix pseudoInverse(J).mmul(dX)'.padEnd(45)} ${fmt(ml.pinvStep, 1).padStart(10)}`,
  );
  const p = ours[0].parts;
  if (p) {
    const sum = p.frames + p.jacobian + p.svd + p.gains;
    console.log(
      `\n   the SVD path's parts (the pseudoinverse's step, and DLS's when λ² is under CHOLESKY_MIN_DAMPING·tr/m; DLS above it`,
    );
    console.log(
      `   solves J Jᵀ + λ² I by Cholesky instead), each timed alone over the drag's poses, µs per call, the fastest of 5 rounds:`,
    );
    console.log(
      `   frames ${p.frames.toFixed(1)}, stacked J ${p.jacobian.toFixed(1)}, SVD 15×33 warm-started ${p.svd.toFixed(1)} (${p.sweeps.toFixed(2)} sweeps), gains + dΘ ${p.gains.toFixed(1)}; sum ${sum.toFixed(1)} µs`,
    );
  }
}
