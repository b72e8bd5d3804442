/**
 * How long the long runs are: `npm test` runs the fast counts, `npm run test:full` (TEST_FULL=1)
 * the full ones. A fast count is chosen to catch the same regressions in the common paths (an
 * allocation in every step shows in a pass of 2·10⁴ steps as plainly as in one of 2·10⁵); the
 * full count also reaches the paths a drag takes rarely. Counts, not timings: neither run depends
 * on how fast or loaded the machine is.
 */

/** True under `npm run test:full` (TEST_FULL set to anything but '', 0 or false). */
export const FULL = (() => {
  const v = process.env.TEST_FULL;
  return v !== undefined && v !== '' && !/^(0|false)$/i.test(v);
})();

/** `fast` in the default run, `full` under `npm run test:full`. */
export function count(fast: number, full: number): number {
  return FULL ? full : fast;
}

/** A count as the test names print it: 200000 → 2·10⁵, 20000 → 2·10⁴, 1500 → 1500. */
export function countLabel(n: number): string {
  const e = Math.floor(Math.log10(n));
  const m = n / 10 ** e;
  if (e < 4 || !Number.isInteger(m)) return String(n);
  const sup = String(e).replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]);
  return m === 1 ? `10${sup}` : `${m}·10${sup}`;
}
