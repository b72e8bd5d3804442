/**
 * The playground's present mode, a lecture console: the shared widget (src/widgets/present.ts)
 * with its readouts (the method and λ, κ, ‖G − E‖, the last step's ‖dΘ‖ and the status, from
 * the state the frame loop draws, formatted as the panel formats them) and large controls for
 * what a lecturer changes without leaving it: damping (DLS ↔ the pseudoinverse), λ, Step,
 * Play/Pause, compare, Reset, the singularity path, and the keys.
 */
import type { IKState } from '../../model/ikModel.ts';
import { describeModelStatus } from '../../model/describeTree.ts';
import { formatNumber } from '../../model/format.ts';
import { PresentMode as PresentWidget } from '../../widgets/present.ts';

const f = (x: number) => formatNumber(x, { digits: 4 });

/** The readouts' keys (data-key), in the order shown. */
export const PRESENT_READOUTS = [
  ['method', 'method'],
  ['kappa', 'κ'],
  ['err', '‖G − E‖'],
  ['dtheta', '‖dΘ‖ (last step)'],
  ['status', 'status'],
] as const;

/** What the console's buttons do (the page's own actions, as its keys do them). */
export interface LectureActions {
  toggleDamping(): void;
  lambdaTimes(factor: number): void;
  step(): void;
  togglePlay(): void;
  toggleCompare(): void;
  reset(): void;
  singularityPath(): void;
  help(): void;
}

/** The method as the readout names it, short for the back of the hall: DLS with its λ, or the method. */
const SHORT_NAMES: Record<string, string> = {
  pinv: 'pseudoinverse',
  sdls: 'SDLS',
  transpose: 'Jacobian transpose',
  ccd: 'CCD',
};
export function methodReadout(s: Pick<IKState, 'method' | 'lambda' | 'safeguards'>): string {
  if (s.method !== 'dls') return SHORT_NAMES[s.method] ?? s.method;
  const v = s.safeguards.includes('variable-damping');
  return `DLS, ${v ? 'λmax' : 'λ'} = ${formatNumber(s.lambda, { digits: 3 })}`;
}

export class PresentMode extends PresentWidget {
  constructor(
    button: HTMLButtonElement,
    stage: HTMLElement,
    onChange: (on: boolean) => void,
    a: LectureActions,
  ) {
    super(button, stage, PRESENT_READOUTS, onChange, [
      {
        key: 'damping',
        label: 'Damping: on',
        title: 'DLS ↔ the pseudoinverse (d)',
        action: a.toggleDamping,
      },
      {
        key: 'lambda-down',
        label: 'λ ÷ 2',
        title: 'halve λ (DLS)',
        action: () => a.lambdaTimes(0.5),
      },
      { key: 'lambda-up', label: 'λ × 2', title: 'double λ (DLS)', action: () => a.lambdaTimes(2) },
      { key: 'step', label: 'Step', title: 'one iteration (n)', action: a.step },
      { key: 'play', label: 'Pause', title: 'play / pause (space)', action: a.togglePlay },
      {
        key: 'compare',
        label: 'Compare',
        title: 'a second arm with the other method (c)',
        action: a.toggleCompare,
      },
      { key: 'reset', label: 'Reset', title: 'back to the start pose (r)', action: a.reset },
      {
        key: 'singularity',
        label: 'Singularity path',
        title:
          'the goal out past the reach and back, one iteration per sample: the lecture’s demonstration',
        action: a.singularityPath,
      },
      { key: 'help', label: '?', title: 'the keys (?)', action: a.help },
    ]);
  }

  /** Show `s` (the state the frame draws); nothing to do when off or unchanged. */
  update(s: IKState): void {
    if (!this.wants(s.version)) return;
    const rec = s.record,
      last = s.lastStep;
    const st = describeModelStatus(s);
    this.show(
      s.version,
      {
        method: methodReadout(s),
        kappa: f(rec.kappa),
        err: f(rec.positionError),
        dtheta: last ? f(last.dThetaNorm) : '—',
        status:
          (st.short || 'no goal') +
          (rec.nearSingular && s.status === 'running' ? ' · near-singular' : ''),
      },
      s.status,
    );
    this.label('damping', s.method === 'dls' ? 'Damping: on' : 'Damping: off', s.method === 'dls');
    this.label('play', s.mode === 'live' ? 'Pause' : 'Play');
    this.label('compare', 'Compare', s.compare !== 'off');
  }
}
