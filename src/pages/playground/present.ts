/**
 * The playground's present mode: the shared widget (src/widgets/present.ts) with its readouts,
 * κ, ‖G − E‖, the last step's ‖dΘ‖ and the status, from the state the frame loop draws,
 * formatted as the panel formats them.
 */
import type { IKState } from '../../model/ikModel.ts';
import { describeStatus } from '../../model/describe.ts';
import { formatNumber } from '../../model/format.ts';
import { PresentMode as PresentWidget } from '../../widgets/present.ts';

const f = (x: number) => formatNumber(x, { digits: 4 });

/** The readouts' keys (data-key), in the order shown. */
export const PRESENT_READOUTS = [
  ['kappa', 'κ'],
  ['err', '‖G − E‖'],
  ['dtheta', '‖dΘ‖ (last step)'],
  ['status', 'status'],
] as const;

export class PresentMode extends PresentWidget {
  constructor(button: HTMLButtonElement, stage: HTMLElement, onChange?: (on: boolean) => void) {
    super(button, stage, PRESENT_READOUTS, onChange);
  }

  /** Show `s` (the state the frame draws); nothing to do when off or unchanged. */
  update(s: IKState): void {
    if (!this.wants(s.version)) return;
    const rec = s.record,
      last = s.lastStep;
    this.show(
      s.version,
      {
        kappa: f(rec.kappa),
        err: f(rec.positionError),
        dtheta: last ? f(last.dThetaNorm) : '—',
        status:
          (describeStatus(s, s).short || 'no goal') +
          (rec.nearSingular && s.status === 'running' ? ' · near-singular' : ''),
      },
      s.status,
    );
  }
}
