/**
 * The teacher's dashboard without a DOM (src/class/teacherModel.ts): a pasted link read as the
 * push the server takes, the recovery fragment, and an exercise's bars from the summary. (The
 * dashboard in a page, against the server: tests/e2e/class-teacher.e2e.test.ts.)
 */
import { describe, expect, it } from 'vitest';
import { followURL, pagePath } from '../../src/class/classClient.ts';
import { histogram, MAX_BARS } from '../../src/class/histogram.ts';
import {
  anonymousLabel,
  joinURL,
  leadURL,
  parseSiteLink,
  readRecovery,
  recoveryFragment,
} from '../../src/class/teacherModel.ts';
import { pushBody, paceBody } from '../../server/schema.ts';

const BASE = 'http://127.0.0.1:8775/class/teacher.html';

describe('a pasted link as a push', () => {
  it('names the page as the server does, and drops the class and name of a student’s own link', () => {
    const cases: [string, string, string][] = [
      ['http://127.0.0.1:8775/', 'playground', ''],
      [
        'http://127.0.0.1:8775/index.html?chain=planar3&goal=1,2',
        'playground',
        '?chain=planar3&goal=1%2C2',
      ],
      ['/character.html?preset=humanoid', 'character', '?preset=humanoid'],
      [
        'http://other.host/sub/lessons/04-jacobian.html?class=ABC234&name=Ada&t=1',
        'lessons/04-jacobian.html',
        '?t=1',
      ],
      ['../lessons/02-forward-kinematics.html', 'lessons/02-forward-kinematics.html', ''],
    ];
    for (const [link, page, state] of cases) {
      const r = parseSiteLink(link, BASE);
      expect(r, link).toMatchObject({ ok: true, target: { page, state } });
      if (!r.ok) continue;
      // the server takes it (server/schema.ts), and a student following it lands on that page
      expect(pushBody({ page: r.target.page, state: r.target.state }, '')).toEqual({ page, state });
      const url = new URL(followURL(r.target, 'ABC234', 'Bo'), 'http://h');
      expect(url.pathname).toBe(pagePath(page));
    }
  });

  it("drops a lesson's ?teacher and a lead page's ?lead: the teacher's own view is never pushed", () => {
    const lesson = 'http://127.0.0.1:8775/lessons/03-two-link-arm.html';
    for (const on of ['teacher', 'teacher=1'])
      expect(parseSiteLink(`${lesson}?${on}&lead=1&class=ABCDEF&preset=arm3`, BASE)).toEqual({
        ok: true,
        target: { page: 'lessons/03-two-link-arm.html', state: '?preset=arm3' },
      });
    // answers hidden is no teacher's view: it may be pushed
    expect(parseSiteLink(`${lesson}?teacher=0`, BASE)).toEqual({
      ok: true,
      target: { page: 'lessons/03-two-link-arm.html', state: '?teacher=0' },
    });
  });

  it("Follow me opens the target in the teacher's tab with class= and lead=1, state and section kept", () => {
    const code = 'ABC234';
    const play = new URL(leadURL({ page: 'playground', state: '' }, code, BASE));
    expect(play.pathname).toBe('/index.html');
    expect([...play.searchParams]).toEqual([
      ['class', code],
      ['lead', '1'],
    ]);
    const lesson = new URL(
      leadURL(
        { page: 'lessons/03-two-link-arm.html', state: '?preset=arm3', section: 'try-it' },
        code,
        BASE,
      ),
    );
    expect(lesson.pathname).toBe('/lessons/03-two-link-arm.html');
    expect(lesson.searchParams.get('preset')).toBe('arm3');
    expect(lesson.searchParams.get('lead')).toBe('1');
    expect(lesson.hash).toBe('#try-it');
    // and what the lead page pushes back is its own page, without class= and lead=
    const back = parseSiteLink(lesson.href, BASE);
    expect(back.ok && back.target).toEqual({
      page: 'lessons/03-two-link-arm.html',
      state: '?preset=arm3',
      section: 'try-it',
    });
  });

  it('takes a #section for Lock, as the pace route does', () => {
    const r = parseSiteLink('/lessons/04-jacobian.html#ninety', BASE);
    expect(r).toMatchObject({ ok: true, target: { section: 'ninety' } });
    if (r.ok)
      expect(
        paceBody({ mode: 'lock', page: r.target.page, section: r.target.section }, ''),
      ).toBeTruthy();
    const bad = parseSiteLink('/lessons/04-jacobian.html#not a section', BASE);
    expect(bad.ok && bad.target.section).toBe(undefined);
  });

  it('says what is wrong with a link that is not a page of the class', () => {
    for (const [link, words] of [
      ['', 'paste a link'],
      ['http://[bad', 'is not a link'],
      ['/lessons/index.html', 'not a lesson'],
      ['/class/teacher.html', 'not a page a class can be sent to'],
      ['/docs/solver.md', 'not a page a class can be sent to'],
    ]) {
      const r = parseSiteLink(link, BASE);
      expect(r.ok, link).toBe(false);
      if (!r.ok) expect(r.message).toContain(words);
    }
  });
});

describe('the session’s links', () => {
  it('a recovery fragment gives back the code and the key; a damaged one gives nothing', () => {
    const c = { code: 'ABC234', key: 'k_-9'.repeat(10) };
    expect(readRecovery(recoveryFragment(c))).toEqual(c);
    expect(readRecovery('#code=abc234&key=xyz')).toEqual({ code: 'ABC234', key: 'xyz' });
    expect(readRecovery('#code=ABC10O&key=xyz')).toBeNull(); // 0, 1 and O are not in codes
    expect(readRecovery('#code=ABC234&key=a b')).toBeNull();
    expect(readRecovery('')).toBeNull();
  });

  it('the join address is the join page beside the dashboard, with the code', () => {
    expect(joinURL(BASE + '#code=ABC234&key=x', 'ABC234')).toBe(
      'http://127.0.0.1:8775/class/join.html?class=ABC234',
    );
    expect(anonymousLabel(0)).toBe('Student 1');
  });
});

describe('an exercise’s bars', () => {
  it('one bar per option picked, counted as the summary counts them', () => {
    expect(histogram({ answered: 4, correct: 1, choices: { '1': 3, '0,2': 1 } })).toEqual([
      { label: '0,2', count: 1 },
      { label: '1', count: 3 },
    ]);
  });

  it('one bar per distinct number, to four significant digits', () => {
    const bars = histogram({ answered: 4, correct: 2, values: [2, Math.PI / 2, 1.5, 2] });
    expect(bars).toEqual([
      { label: '1.5', count: 1 },
      { label: '1.571', count: 1 },
      { label: '2', count: 2 },
    ]);
  });

  it('many distinct numbers: MAX_BARS equal ranges that hold every answer', () => {
    const values = Array.from({ length: 40 }, (_, i) => i * 0.25 - 3); // −3 … 6.75
    const bars = histogram({ answered: 40, correct: 0, values });
    expect(bars).toHaveLength(MAX_BARS);
    expect(bars.reduce((t, b) => t + b.count, 0)).toBe(values.length);
    // width (6.75 − (−3))/8 = 1.21875: the first range [−3, −1.781) holds −3 … −2, five values
    expect(bars[0]).toEqual({ label: '-3 to -1.781', count: 5 });
    expect(bars.at(-1)!.label).toBe('5.531 to 6.75');
  });
});
