/**
 * npm run bench, the tree section (issue 20): several goals at once on a tree, this project's
 * IKSolver against closed-chain-ik (bench/peers/closedChainTree.ts), in one process, on the
 * same goal sets from the same start.
 *
 * Goal sets: for each tree, SETS poses drawn uniformly within the joint limits ([−π, π) for a
 * joint without limits, as randomPose does), mulberry32(GOAL_SEED); the goals are the effectors'
 * positions there (FK), so every set is reachable. Every solve starts from the preset's home pose.
 * A set is solved when every goal is within TOLERANCE, by our double-precision FK of the returned
 * joint values (closed-chain-ik's own model is float32).
 *
 * Ours: one attempt (restarts 0), and with the restarts safeguard (MULTI_DEFAULT_RESTARTS); the
 * defaults otherwise (DLS, error-scaled damping, tolerance TOLERANCE). The peer: two settings, the
 * adapter's (tuned for accuracy on arms: closedChainIK.ts), and the library's default step
 * settings (damping 0.001, error clamp 0.1, 5 iterations a call) with the adapter's convergence
 * threshold (3e-7, to reach TOLERANCE in float32), each called again until every goal is
 * CONVERGED, up to its call cap. Per set, the fastest of PASSES alternating timed passes counts;
 * the first WARM sets are solved untimed first.
 */
import {
  MULTI_DEFAULT_RESTARTS,
  IKSolver,
  TREE_PRESETS,
  createChain,
  forwardKinematics,
  mulberry32,
  randomPose,
  type Chain,
} from '../src/solver/index.ts';
import { CLOSED_CHAIN_IK_DEFAULTS, type ClosedChainIKOptions } from './peers/closedChainIK.ts';
import { buildClosedChainTree, solveTreeWithClosedChainIK } from './peers/closedChainTree.ts';

const GOAL_SEED = 777;
const TOLERANCE = 1e-6;
const PASSES = 2;
const WARM = 10;

/** The issue's goals: one attempt ≥ 97 %, median iterations ≤ 15, median solve ≥ 3× faster. */
export const TREE_TARGETS = { success: 0.97, iterations: 15, speedup: 3 };

interface TreeCase {
  key: 'humanoid' | 'doubley';
  label: string;
  effectors: (chain: Chain) => string[];
}
const CASES: TreeCase[] = [
  {
    key: 'humanoid',
    label: 'humanoid: hands and feet, joint limits (33 joints, 12 rows)',
    effectors: () => ['left hand', 'right hand', 'left foot', 'right foot'],
  },
  {
    key: 'doubley',
    label: 'double Y: 4 tips, no limits (14 joints, 12 rows)',
    effectors: (c) => [...c.effectors.names],
  },
];

const PEER_SETTINGS: [string, Partial<ClosedChainIKOptions>][] = [
  ['closed-chain-ik, adapter settings', {}],
  [
    'closed-chain-ik, its default step settings',
    {
      dampingFactor: 0.001,
      translationErrorClamp: 0.1,
      divergeThreshold: 0.01,
      stallThreshold: 1e-4,
      maxIterations: 5,
      maxSolveCalls: 100,
    },
  ],
];

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[s.length >> 1] : NaN;
}

/** The largest ‖G_g − E_g‖ of a goal set at θ, by our FK. */
function worstError(chain: Chain, theta: ArrayLike<number>, names: string[], goals: number[][]) {
  const fk = forwardKinematics(chain, theta).effectors;
  return Math.max(
    ...names.map((name, g) => {
      const p = fk.find((e) => e.name === name)!.position;
      return Math.hypot(p[0] - goals[g][0], p[1] - goals[g][1], p[2] - goals[g][2]);
    }),
  );
}

interface Row {
  name: string;
  success: number;
  iterations: number;
  micros: number;
  note: string;
}

export function treeBench(quick: boolean): void {
  const sets = quick ? 40 : 200;
  console.log(
    `\n## Trees: several goals at once, against closed-chain-ik in one process (${sets} FK-made goal sets per tree, mulberry32(${GOAL_SEED}), from home, to ${TOLERANCE})`,
  );
  console.log(
    `   Goals (issue 20): one attempt ≥ ${100 * TREE_TARGETS.success} %, median iterations ≤ ${TREE_TARGETS.iterations}, median solve ≥ ${TREE_TARGETS.speedup}× faster than closed-chain-ik; with restarts 100 %`,
  );
  for (const c of CASES) {
    const p = TREE_PRESETS[c.key]();
    const chain = createChain(p.spec);
    const names = c.effectors(chain);
    const rand = mulberry32(GOAL_SEED);
    const goalSets = Array.from({ length: sets }, () => {
      const fk = forwardKinematics(
        chain,
        randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper),
      ).effectors;
      return names.map((name) => [...fk.find((e) => e.name === name)!.position]);
    });
    const ours = (restarts: number) => {
      const s = new IKSolver(chain, p.home, { restarts, tolerance: TOLERANCE });
      return (goals: number[][]) => {
        s.setTheta(p.home).setGoals(names.map((effector, g) => ({ effector, position: goals[g] })));
        const t0 = performance.now();
        const r = s.solve();
        const micros = (performance.now() - t0) * 1000;
        return { theta: s.theta, micros, iterations: r.iterations, restarts: r.restarts };
      };
    };
    const solvers: [
      string,
      (g: number[][]) => {
        theta: ArrayLike<number>;
        micros: number;
        iterations?: number;
        restarts?: number;
        calls?: number;
      },
    ][] = [
      ['this project, one attempt (restarts 0)', ours(0)],
      [
        `this project, restarts safeguard (${MULTI_DEFAULT_RESTARTS})`,
        ours(MULTI_DEFAULT_RESTARTS),
      ],
      ...PEER_SETTINGS.map(
        ([name, o]): [string, (g: number[][]) => ReturnType<typeof solveTreeWithClosedChainIK>] => {
          const model = buildClosedChainTree(chain, names, o);
          const calls = o.maxSolveCalls ?? CLOSED_CHAIN_IK_DEFAULTS.maxSolveCalls;
          return [name, (g) => solveTreeWithClosedChainIK(model, chain.n, p.home, g, calls)];
        },
      ),
    ];
    for (const [, solve] of solvers) for (const g of goalSets.slice(0, WARM)) solve(g);
    const micros = solvers.map(() => new Float64Array(sets).fill(Infinity));
    const solved = solvers.map(() => new Uint8Array(sets));
    const counts = solvers.map(() => new Float64Array(sets));
    for (let pass = 0; pass < PASSES; pass++)
      for (let i = 0; i < sets; i++)
        solvers.forEach(([, solve], k) => {
          const r = solve(goalSets[i]);
          micros[k][i] = Math.min(micros[k][i], r.micros);
          if (pass === 0) {
            solved[k][i] = worstError(chain, r.theta, names, goalSets[i]) < TOLERANCE ? 1 : 0;
            counts[k][i] = r.iterations ?? r.calls ?? 0;
          }
        });
    const rows: Row[] = solvers.map(([name], k) => ({
      name,
      success: solved[k].reduce((a, b) => a + b, 0) / sets,
      iterations: median(Array.from(counts[k])),
      micros: median(Array.from(micros[k])),
      note: k < 2 ? 'iterations' : 'solve() calls',
    }));
    const peerBest = Math.min(...rows.slice(2).map((r) => r.micros));
    console.log(`\n   ${c.label}`);
    console.log(
      `   ${'solver'.padEnd(52)} ${'solved'.padStart(7)} ${'median count'.padStart(22)} ${'median µs'.padStart(10)} ${'vs fastest peer'.padStart(16)}`,
    );
    for (const r of rows)
      console.log(
        `   ${r.name.padEnd(52)} ${`${(100 * r.success).toFixed(1)} %`.padStart(7)} ${`${r.iterations} ${r.note}`.padStart(22)} ${r.micros.toFixed(0).padStart(10)} ${`${(peerBest / r.micros).toFixed(2)}×`.padStart(16)}`,
      );
  }
  for (const [name, o] of PEER_SETTINGS)
    console.log(`\n   ${name}: ${JSON.stringify({ ...CLOSED_CHAIN_IK_DEFAULTS, ...o })}`);
}
