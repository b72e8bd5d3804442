/**
 * An exercise's bars, from the server's summary (README "Live class sessions": `{answered,
 * correct, choices?, values?}`, each student's latest answer counted once): drawn on the
 * teacher's dashboard and, for Reveal to class, on the students' pages (reveal.ts).
 */

export interface ExerciseSummary {
  answered: number;
  correct: number;
  choices?: Record<string, number>;
  values?: number[];
}

export interface Bar {
  /** what the bar counts: an option picked, one number, or a range [lo, hi) of numbers */
  label: string;
  count: number;
}

/** At most this many bars for an exercise's numbers; fewer distinct values get a bar each. */
export const MAX_BARS = 8;

/** A number as a bar's label: four significant digits, without trailing zeros. */
export const fmt = (x: number): string => String(Number(x.toPrecision(4)));

/**
 * The bars of one exercise. Options picked: one bar per distinct answer (as the page sent it,
 * `0,2` for two options), in the order of their text. Numbers: one bar per distinct value when
 * there are at most MAX_BARS of them (a class answering 1.5, 1.571, 2 sees those three); else
 * MAX_BARS equal ranges from the least to the greatest, [lo + k·w, lo + (k+1)·w) with
 * w = (max − min)/MAX_BARS, the last one closed.
 */
export function histogram(e: ExerciseSummary): Bar[] {
  const bars: Bar[] = [];
  if (e.choices) {
    for (const label of Object.keys(e.choices).sort())
      bars.push({ label, count: e.choices[label]! });
  }
  const values = e.values ?? [];
  if (values.length) {
    const distinct = new Map<string, number>();
    for (const v of [...values].sort((a, b) => a - b))
      distinct.set(fmt(v), (distinct.get(fmt(v)) ?? 0) + 1);
    if (distinct.size <= MAX_BARS) {
      for (const [label, count] of distinct) bars.push({ label, count });
    } else {
      const lo = Math.min(...values),
        hi = Math.max(...values);
      const w = (hi - lo) / MAX_BARS;
      const counts = new Array<number>(MAX_BARS).fill(0);
      for (const v of values) counts[Math.min(MAX_BARS - 1, Math.floor((v - lo) / w))]!++;
      counts.forEach((count, k) =>
        bars.push({
          label: `${fmt(lo + k * w)} to ${fmt(lo + (k + 1) * w)}`,
          count,
        }),
      );
    }
  }
  return bars;
}
