/**
 * Reading a student's numeric answer. Equivalent forms are accepted: 0.5, .5, 1/2, 5e-1,
 * 5×10^-1, 10^8 (a power of ten alone), 50%, −0.5 (a Unicode minus), 0,5 (a decimal comma), π/2, 2pi/3, and any of the
 * exercise's units after the number ("1.7 m"). Nothing is evaluated: the forms are matched.
 */
export type ParsedAnswer = { ok: true; value: number } | { ok: false; message: string };

const NUM = String.raw`(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?`;
const FORMS: readonly [RegExp, (m: RegExpExecArray) => number][] = [
  // a/b, with an optional π: 1/2, 2π/3, π/2, -3/4
  [
    new RegExp(String.raw`^([-+]?)(${NUM})?\s*(π|pi)?\s*(?:/\s*(${NUM}))?$`, 'i'),
    (m) => {
      if (m[2] === undefined && m[3] === undefined) return NaN;
      const a = (m[2] === undefined ? 1 : Number(m[2])) * (m[3] ? Math.PI : 1);
      const b = m[4] === undefined ? 1 : Number(m[4]);
      return (m[1] === '-' ? -1 : 1) * (a / b);
    },
  ],
  // 5×10^-1, 5*10^(-1), 5 x 10^-1
  [
    new RegExp(
      String.raw`^([-+]?${NUM})\s*(?:[x×*·]|\\times)\s*10\s*\^\s*\(?\s*([-+]?\d+)\s*\)?$`,
      'i',
    ),
    (m) => Number(m[1]) * 10 ** Number(m[2]),
  ],
  // 10^8, 10^(-3): a power of ten alone
  [
    new RegExp(String.raw`^([-+]?)10\s*\^\s*\(?\s*([-+]?\d+)\s*\)?$`),
    (m) => (m[1] === '-' ? -1 : 1) * 10 ** Number(m[2]),
  ],
  // 50 %
  [new RegExp(String.raw`^([-+]?${NUM})\s*%$`, 'i'), (m) => Number(m[1]) / 100],
];

export function parseAnswer(input: string, units: readonly string[] = []): ParsedAnswer {
  let s = input.trim().replace(/[−–]/g, '-').replace(/\s+/g, ' ');
  if (!s) return { ok: false, message: 'Type a number first.' };
  if (s.length > 60) return { ok: false, message: 'That is too long for a number.' };
  // a unit at the end, if the exercise allows it (longest first, so "rad/s" wins over "s")
  for (const u of [...units].sort((a, b) => b.length - a.length)) {
    const low = s.toLowerCase(),
      ul = u.toLowerCase();
    if (low.endsWith(ul) && low.length > ul.length) {
      s = s.slice(0, s.length - u.length).trim();
      break;
    }
  }
  // a decimal comma, when it is the only separator
  if (/^[-+]?\d+,\d+$/.test(s)) s = s.replace(',', '.');
  for (const [re, f] of FORMS) {
    const m = re.exec(s);
    if (m) {
      const v = f(m);
      if (Number.isFinite(v)) return { ok: true, value: v };
      return { ok: false, message: 'That number is not finite.' };
    }
  }
  // an angle in degrees where a number (radians) is asked: say so, with its value in radians
  const deg = new RegExp(String.raw`^([-+]?${NUM})\s*(?:°|deg|degrees?)$`, 'i').exec(s);
  if (deg && !units.some((u) => /^(°|deg)/i.test(u)))
    return {
      ok: false,
      message: `Give the angle in radians: ${deg[1]}° is ${deg[1]}·π/180 rad (for example 90° is π/2).`,
    };
  const unitHint = units.length
    ? `, with or without ${units.map((u) => `“${u}”`).join(' or ')}`
    : '';
  return { ok: false, message: `Write a number, for example 0.5, 1/2, 5e-1 or π/2${unitHint}.` };
}

/** The default tolerance: 0.5% of the answer, at least 1e-9. */
export function defaultTolerance(answer: number): number {
  return Math.max(1e-9, 0.005 * Math.abs(answer));
}

export function isCorrect(value: number, answer: number, tol = defaultTolerance(answer)): boolean {
  return Math.abs(value - answer) <= tol;
}
