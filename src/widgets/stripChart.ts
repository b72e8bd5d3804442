/**
 * Strip charts (uPlot) of the iteration's errors over time: ‖G − E‖, the tracking error
 * ‖J dΘ − dX‖ and ‖dΘ‖, on a log scale, for one solver or, in compare mode, for two.
 * The values are the solver's records, as they are.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './stripChart.css';

/** Iterations kept on screen. */
export const STRIP_LENGTH = 240;
/** Values below this are drawn at it (a log axis has no 0). */
export const STRIP_FLOOR = 1e-16;
/**
 * Values above this are drawn at it. uPlot rounds a log axis out to whole decades, and
 * 10^⌈log₁₀ v⌉ is ∞ for v beyond 10³⁰⁸: the axis became [10⁻¹⁶, ∞] and the chart went blank
 * (as it did for ‖G − E‖ = ∞). Within the supported range (goals within ±10¹⁵⁰) no error or
 * step the solver reports comes near 10³⁰⁰, so nothing real is drawn at the ceiling.
 */
export const STRIP_CEILING = 1e300;

/**
 * The value a sample is drawn at: a gap (null) for NaN and ±∞, which a log axis cannot hold;
 * else v within [STRIP_FLOOR, STRIP_CEILING]. The axis then always has finite, positive ends.
 */
export function stripValue(v: number): number | null {
  if (!(v > -Infinity && v < Infinity)) return null;
  return v < STRIP_FLOOR ? STRIP_FLOOR : v > STRIP_CEILING ? STRIP_CEILING : v;
}

/**
 * The y axis's gridlines: decades from ⌊log₁₀ min⌋ to ⌈log₁₀ max⌉, every `stride`-th one (at most
 * about five lines), always including the top decade. Each one gets a label (logTickLabel).
 */
export function logSplits(min: number, max: number): number[] {
  const out: number[] = [];
  const lo = Math.floor(Math.log10(Math.max(min, STRIP_FLOOR))),
    hi = Math.ceil(Math.log10(Math.max(max, STRIP_FLOOR)));
  const stride = Math.max(1, Math.ceil((hi - lo) / 4));
  for (let e = hi; e >= lo; e -= stride) out.unshift(10 ** e);
  return out;
}

/** A decade's label, "1e-7" (every gridline has one). */
export function logTickLabel(v: number | null): string {
  return v == null || !(v > 0) ? '' : `1e${Math.round(Math.log10(v))}`;
}

export interface SeriesSpec {
  label: string;
  color: string;
  dash?: number[];
}

export class StripChart {
  private readonly plot: uPlot;
  private readonly data: (number | null)[][];
  private count = 0;
  private readonly ro: ResizeObserver;

  constructor(
    parent: HTMLElement,
    title: string,
    private readonly series: SeriesSpec[],
  ) {
    const box = document.createElement('div');
    // strip-chart: tick labels in the page's text colour (stripChart.css), not the muted grey
    box.className = 'strip strip-chart';
    parent.append(box);
    this.data = [[], ...series.map(() => [])];
    // the axes' text: 12 px; 16 px in projector mode (a lecture hall), with room for it
    const big = document.body.classList.contains('projector');
    const font = `${big ? 16 : 12}px system-ui, -apple-system, "Segoe UI", sans-serif`;
    this.plot = new uPlot(
      {
        title,
        width: Math.max(160, box.clientWidth || 300),
        height: 140,
        legend: { show: true, live: false },
        cursor: { show: false },
        scales: { x: { time: false }, y: { distr: 3 } },
        axes: [
          {
            stroke: 'currentColor',
            font,
            ...(big ? { size: 40 } : {}),
            grid: { stroke: '#8886', width: 1 },
            ticks: { stroke: '#8886' },
            incrs: [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000],
            values: (_u, vals) => vals.map((v) => (Number.isInteger(v) ? String(v) : '')),
          },
          {
            stroke: 'currentColor',
            grid: { stroke: '#8886', width: 1 },
            ticks: { stroke: '#8886' },
            font,
            size: big ? 64 : 56,
            // a few decades as gridlines (a log axis otherwise draws every minor tick), each labelled:
            // uPlot's own log filter would drop the labels of all but some of them
            splits: (_u, _i, min, max) => logSplits(min, max),
            filter: (_u, splits) => splits,
            values: (_u, vals) => vals.map(logTickLabel),
          },
        ],
        series: [
          { label: 'iteration' },
          ...series.map((s) => ({
            label: s.label,
            stroke: s.color,
            width: 2,
            ...(s.dash ? { dash: s.dash } : {}),
          })),
        ],
      },
      this.data as uPlot.AlignedData,
      box,
    );
    this.ro = new ResizeObserver(() =>
      this.plot.setSize({ width: Math.max(160, box.clientWidth), height: 140 }),
    );
    this.ro.observe(box);
  }

  /** The series' labels, as the legend shows them. */
  labels(): string[] {
    return this.series.map((x) => x.label);
  }

  /** Append one sample: one value per series (NaN and ±∞ leave a gap; see stripValue; extra values are dropped). */
  push(values: readonly number[]): void {
    this.data[0].push(this.count++);
    // one value per series: a sample pushed before the charts are rebuilt for a new compare arm
    // (its extra values) is cut to the series there are, a missing value is a gap
    for (let i = 0; i < this.series.length; i++)
      this.data[i + 1].push(i < values.length ? stripValue(values[i]) : null);
    if (this.data[0].length > STRIP_LENGTH) for (const col of this.data) col.shift();
  }

  /** Draw what was pushed since the last redraw. */
  redraw(): void {
    this.plot.setData(this.data as uPlot.AlignedData);
  }

  clear(): void {
    for (const col of this.data) col.length = 0;
    this.redraw();
  }

  dispose(): void {
    this.ro.disconnect();
    this.plot.destroy();
  }
}
