/**
 * Replaying a recorded goal path for several methods, deterministically: every method starts
 * from the same Θ and takes the same number of iterations per goal sample, so their records
 * line up row by row (the lecture's tracking of a moving goal, one small step per sample).
 * Also the export of those records as CSV and JSON.
 */
import type { Chain } from './chain.ts';
import { IKSolver, type IKOptions, type IterationRecord, cloneRecord } from './ik/index.ts';
import type { Vec3 } from './types.ts';

export interface ReplayMethod {
  /** A label for the exported rows, e.g. "dls λ=0.1". */
  label: string;
  options: IKOptions;
}

export interface ReplayRow {
  label: string;
  sample: number;
  goal: Vec3;
  record: IterationRecord;
}

export function replayGoalPath(
  chain: Chain,
  start: ArrayLike<number>,
  path: readonly Vec3[],
  methods: readonly ReplayMethod[],
  stepsPerGoal = 1,
): ReplayRow[] {
  if (!Number.isInteger(stepsPerGoal) || stepsPerGoal < 1 || stepsPerGoal > 1000) {
    throw new RangeError(
      `replayGoalPath: stepsPerGoal must be an integer from 1 to 1000 (got ${stepsPerGoal})`,
    );
  }
  const rows: ReplayRow[] = [];
  for (const m of methods) {
    const solver = new IKSolver(chain, start, { ...m.options, restarts: 0 });
    path.forEach((goal, sample) => {
      solver.setGoal({ position: goal });
      for (let s = 0; s < stepsPerGoal; s++) {
        rows.push({
          label: m.label,
          sample,
          goal: [goal[0], goal[1], goal[2]],
          record: cloneRecord(solver.step()),
        });
      }
    });
  }
  return rows;
}

const COLUMNS = [
  'method',
  'sample',
  'iteration',
  'status',
  'goal_x',
  'goal_y',
  'goal_z',
  'position_error',
  'tracking_error',
  'dtheta_norm',
  'dtheta_requested_norm',
  'kappa',
  'sigma_min',
  'sigma_max',
  'lambda',
  'clamped',
] as const;

/** A CSV cell (RFC 4180): quoted, with quotes doubled, when it holds a comma, a quote or a line break. */
export function csvCell(v: string | number | boolean): string {
  if (typeof v === 'number')
    return Number.isFinite(v) ? String(v) : v > 0 ? 'Infinity' : v < 0 ? '-Infinity' : 'NaN';
  const s = String(v);
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** One line per iteration; θ as theta_1..theta_n columns. */
export function replayToCSV(rows: readonly ReplayRow[], n: number): string {
  const head = [...COLUMNS, ...Array.from({ length: n }, (_, j) => `theta_${j + 1}`)];
  const lines = [head.join(',')];
  for (const { label, sample, goal, record: r } of rows) {
    const k = r.sigma.length;
    lines.push(
      [
        label,
        sample,
        r.iteration,
        r.status,
        goal[0],
        goal[1],
        goal[2],
        r.positionError,
        r.trackingError,
        r.dThetaNorm,
        r.dThetaRequestedNorm,
        r.kappa,
        r.sigma[k - 1],
        r.sigma[0],
        r.lambda,
        r.clamped,
        ...Array.from(r.theta),
      ]
        .map(csvCell)
        .join(','),
    );
  }
  return `${lines.join('\n')}\n`;
}

export function replayToJSON(rows: readonly ReplayRow[]): string {
  return JSON.stringify(
    rows.map(({ label, sample, goal, record: r }) => ({
      method: label,
      sample,
      goal,
      iteration: r.iteration,
      status: r.status,
      theta: Array.from(r.theta),
      positionError: r.positionError,
      trackingError: r.trackingError,
      dThetaNorm: r.dThetaNorm,
      dThetaRequestedNorm: r.dThetaRequestedNorm,
      kappa: Number.isFinite(r.kappa) ? r.kappa : null,
      sigma: Array.from(r.sigma),
      lambda: r.lambda,
      clamped: r.clamped,
    })),
  );
}
