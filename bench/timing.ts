/** Bench timing helpers shared by the sections (run.ts, multi.ts). */

/** µs per call of f over the inputs 0..count−1, repeated for at least `ms` milliseconds. */
export function timePerCall(f: (i: number) => void, count: number, ms: number): number {
  let calls = 0;
  const t0 = performance.now();
  let t = t0;
  while (t - t0 < ms) {
    for (let i = 0; i < count; i++) f(i);
    calls += count;
    t = performance.now();
  }
  return ((t - t0) * 1000) / calls;
}
