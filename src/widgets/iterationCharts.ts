/**
 * The playground's strip charts of every iteration: ‖G − E‖ and ‖J dΘ − dX‖, and ‖dΘ‖ as the
 * method asked for it, for the main arm and the compare arm. The series are named by the arms'
 * methods, from the state; when the chain or a method changes the charts start again, so that
 * no sample is shown under another method's name.
 */
import type { IterationRecord } from '../solver/index.ts';
import type { IKState } from '../model/ikModel.ts';
import { METHOD_SHORT } from '../model/options.ts';
import { SERIES_COLORS } from '../theme/palette.ts';
import { StripChart } from './stripChart.ts';
import type { PlotColors } from '../theme/palette.ts';

export class IterationCharts {
  private error: StripChart | null = null;
  private step: StripChart | null = null;
  private chain: IKState['chain'] | null = null;
  private method: IKState['method'] | null = null;
  private ghost: IKState['method'] | null = null;
  private form: IKState['form'] | null = null;
  /** The legends shown (for display()). */
  labels: string[] = [];
  /** (two reused arrays: push runs up to 60 times a frame) */
  private readonly errorValues: number[] = [];
  private readonly stepValues: number[] = [];

  constructor(
    private readonly box: HTMLElement,
    initial: IKState,
    private readonly colors: Readonly<PlotColors>,
  ) {
    this.sync(initial);
  }

  /**
   * (Re)build the charts when the chain or an arm's method changes. Called before every push (a
   * chain opened from a URDF converges in fewer iterations than one panel refresh takes, and
   * they went into the old charts, which the next refresh threw away), so the test is four
   * comparisons and builds no string.
   */
  sync(s: IKState): void {
    const g = s.ghost?.method ?? null;
    if (
      this.error &&
      s.chain === this.chain &&
      s.method === this.method &&
      g === this.ghost &&
      s.form === this.form
    )
      return;
    this.chain = s.chain;
    this.method = s.method;
    this.ghost = g;
    this.form = s.form;
    this.error?.dispose();
    this.step?.dispose();
    this.box.replaceChildren();
    const a = METHOD_SHORT[s.method],
      b = g ? METHOD_SHORT[g] : '';
    const dash = [6, 4];
    // several goals: the error is every goal's together
    const err = s.form === 'several' ? '√Σ‖Gₑ − Eₑ‖²' : '‖G − E‖';
    this.error = new StripChart(this.box, 'errors per iteration', this.colors, [
      { label: `${err} ${a}`, color: SERIES_COLORS.error },
      { label: `‖J dΘ − dX‖ ${a}`, color: SERIES_COLORS.tracking },
      ...(g
        ? [
            { label: `${err} ${b}`, color: SERIES_COLORS.ghostError, dash },
            { label: `‖J dΘ − dX‖ ${b}`, color: SERIES_COLORS.ghostTracking, dash },
          ]
        : []),
    ]);
    this.step = new StripChart(this.box, 'joint step ‖dΘ‖ asked for', this.colors, [
      { label: `‖dΘ‖ ${a}`, color: SERIES_COLORS.step },
      ...(g ? [{ label: `‖dΘ‖ ${b}`, color: SERIES_COLORS.ghostStep, dash }] : []),
    ]);
    this.labels = [...this.error.labels(), ...this.step.labels()];
  }

  /** One iteration of the arms (the model's iteration listener). */
  push(a: IterationRecord, b: IterationRecord | null): void {
    const e = this.errorValues,
      d = this.stepValues;
    e.length = d.length = 0;
    e.push(a.positionError, a.trackingError);
    d.push(a.dThetaRequestedNorm);
    if (b) {
      e.push(b.positionError, b.trackingError);
      d.push(b.dThetaRequestedNorm);
    }
    this.error?.push(e);
    this.step?.push(d);
  }

  redraw(): void {
    this.error?.redraw();
    this.step?.redraw();
  }
  clear(): void {
    this.error?.clear();
    this.step?.clear();
  }
}
