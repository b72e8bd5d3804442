/**
 * The numbers of a lesson's directive options, as an author writes them: a decimal or a fraction
 * p/q ("0.05", "1e-3", "1/3"). A module of its own, with no imports, so that what reads such a
 * number (the plots' data, which the playground's filter-factor plot shares) does not bring the
 * lesson schema, the keyframes and the tree solver with it.
 */

/** A number or a fraction p/q, as an author writes it in an option. */
export function parseNumberOption(s: string): number {
  const f = /^\s*([-+]?[\d.]+(?:e[-+]?\d+)?)\s*\/\s*([-+]?[\d.]+(?:e[-+]?\d+)?)\s*$/i.exec(s);
  const v = f
    ? Number(f[1]) / Number(f[2])
    : /^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(s)
      ? Number(s)
      : NaN;
  return v;
}

/**
 * A joint value as an author writes it: radians (a number or fraction, as parseNumberOption), or
 * degrees with "deg" or "°" after the number ("30deg", "-45°"), turned into radians.
 */
export function parseAngleOption(s: string): number {
  const t = s.trim(),
    deg = /(deg|°)$/.exec(t);
  if (!deg) return parseNumberOption(t);
  return (parseNumberOption(t.slice(0, t.length - deg[1].length)) * Math.PI) / 180;
}
