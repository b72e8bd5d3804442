/**
 * On a phone the panel sits below the plots, about 1,300 px under the scene, so a student could
 * not watch κ while dragging (issue 21, item 5). These readouts lie over the scene's top left on
 * narrow screens only (playground.css): κ, ‖G − E‖ and the status of the state the frame draws,
 * in the panel's formatting. Hidden in present mode and embeds, which have their own.
 */
import type { IKState } from '../../model/ikModel.ts';
import { describeModelStatus } from '../../model/describeTree.ts';
import { formatNumber } from '../../model/format.ts';

const f = (x: number) => formatNumber(x, { digits: 4 });

export class PhoneReadouts {
  readonly root: HTMLElement;
  private readonly values = new Map<string, HTMLElement>();
  private version = -1;

  constructor(stage: HTMLElement) {
    this.root = document.createElement('dl');
    this.root.className = 'phone-readouts';
    this.root.setAttribute('aria-label', 'κ, the error and the status');
    for (const [key, label] of [
      ['kappa', 'κ'],
      ['err', '‖G − E‖'],
      ['status', ''],
    ] as const) {
      const row = document.createElement('div');
      row.className = `phone-${key}`;
      if (label) {
        const dt = document.createElement('dt');
        dt.textContent = label;
        row.append(dt);
      }
      const dd = document.createElement('dd');
      dd.dataset.key = key;
      this.values.set(key, dd);
      row.append(dd);
      this.root.append(row);
    }
    stage.append(this.root);
  }

  update(s: IKState): void {
    if (s.version === this.version) return;
    this.version = s.version;
    const st = describeModelStatus(s);
    this.values.get('kappa')!.textContent = f(s.record.kappa);
    this.values.get('err')!.textContent = f(s.record.positionError);
    const status = this.values.get('status')!;
    status.textContent = st.short || 'no goal';
    status.dataset.status = s.status;
  }
}
