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

/**
 * The forms in which an answer option can show up in text: as written, and as the page reads it
 * (answer=1/2 also as 0.5), each with a pattern that finds it as a number of its own (not inside
 * 40 or 0.45; a Unicode minus for "-"). For the check that no feedback gives its answer away:
 * the lesson build's and the lessons e2e test's.
 */
export function answerForms(answer: string): { form: string; token: RegExp }[] {
  return [...new Set([answer, String(parseNumberOption(answer))])].map((form) => ({
    form,
    token: new RegExp(
      `(^|[^0-9.])${form.replace('.', '\\.').replace('-', '[-−]')}(?![0-9]|\\.[0-9])`,
    ),
  }));
}
