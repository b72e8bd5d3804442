/**
 * Issue 24: the build refuses feedback that gives the answer away in any form a student reads as
 * the answer, not only as the answer= option is written: $10^8$, 10⁸, 1e8 and ×10⁸ for 1e8,
 * 0.667 for 2/3, 0.350 for 0.35 (any number within the exercise's tolerance), and an option's
 * feedback that restates the right option. Unrelated numbers pass (10 joints when the answer is
 * 10⁸, the index of θ₂ when it is 2).
 */
import { describe, expect, it } from 'vitest';
import { LessonError, compileLesson } from '../../build/lessons/compile.ts';
import { numbersInText } from '../../src/model/lesson/numbersInText.ts';
import { lessonErrorOf } from '../helpers/lessonError.ts';

const FRONT = '---\ntitle: T\norder: 1\nslides: 12-16\n---\n';

function numeric(answer: string, wrong: string, opts = ''): string {
  return `${FRONT}::: exercise id=e kind=numeric answer=${answer}${opts}\nHow much?\nwrong: ${wrong}\n:::\n`;
}
function choice(lines: string[], wrong?: string): string {
  return `${FRONT}::: exercise id=c kind=choice\nWhich?\n${lines.join('\n')}\n${wrong ? `wrong: ${wrong}\n` : ''}:::\n`;
}
function errorOf(src: string): LessonError {
  return lessonErrorOf(() => compileLesson('lessons/x.md', src));
}

describe('numbersInText reads a number in every form the answer box does', () => {
  const read = (s: string) => numbersInText(s).map((n) => n.value);
  it.each([
    ['$10^8$', 1e8],
    ['10^{8}', 1e8],
    ['10⁸', 1e8],
    ['1e8', 1e8],
    ['1E+8', 1e8],
    ['1·10⁸', 1e8],
    ['3×10⁸', 3e8],
    ['$3 \\times 10^{8}$', 3e8],
    ['1.2·10⁻⁷', 1.2e-7],
    ['10^{-3}', 1e-3],
    ['2/3', 2 / 3],
    ['$\\frac{2}{3}$', 2 / 3],
    ['$\\tfrac{2}{3}$', 2 / 3],
    ['⅔', 2 / 3],
    ['0.667', 0.667],
    ['66.7 %', 0.667],
    ['.5', 0.5],
    ['π/2', Math.PI / 2],
    ['$\\frac{\\pi}{2}$', Math.PI / 2],
    ['$2\\pi/3$', (2 * Math.PI) / 3],
  ])('%s is %d', (text, value) => {
    expect(read(text).some((v) => Math.abs(v - value) <= 1e-12 * value)).toBe(true);
  });

  it('digits of a name, an index or an exponent other than ten’s are not numbers', () => {
    expect(read('planar3, θ_2, $P_{12}$, $J^{-1}$, $R^3$, x2, J1_2, σ₁')).toEqual([]);
    // a power of ten is one number, not a 10 and an 8
    expect(read('$10^8$ and 10 joints')).toEqual([1e8, 10]);
  });
});

describe('a numeric exercise’s wrong: line must not hold its answer in any form', () => {
  it.each([
    ['1e8', 'Did you mean $10^8$?', '10^8'],
    ['1e8', 'Not 10⁸: count again.', '10⁸'],
    ['1e8', 'Try 1e8 instead.', '1e8'],
    ['1e8', 'The ratio is 1 \\times 10^8 here.', '1 \\times 10^8'],
    ['2/3', 'It is 0.667 of the reach, is it not?', '0.667'],
    ['2/3', 'It is $\\frac{2}{3}$ of the reach.', '\\frac{2}{3}'],
    ['0.35', 'Is 0.350 m what you found?', '0.350'],
    ['0.5', 'Did you get 50 %?', '50 %'],
    ['-0.7', 'The other order gives 0.7.', '0.7'],
    ['1.5708', 'A quarter turn, $\\pi/2$?', '\\pi/2'],
  ])('answer=%s refuses "%s"', (answer, wrong, form) => {
    const e = errorOf(numeric(answer, wrong));
    expect(e.line).toBe(8);
    expect(e.message).toContain(`gives the answer away: it says ${form}`);
    expect(e.message).toContain(`answer=${answer}`);
  });

  it('a "wrong N:" line is checked the same way', () => {
    const e = errorOf(
      `${FRONT}::: exercise id=e kind=numeric answer=1e8\nHow much?\nwrong 10: Not the joints: it is $10^8$.\n:::\n`,
    );
    expect(e.message).toMatch(/this wrong 10: line gives the answer away: it says 10\^8/);
  });

  it.each([
    ['1e8', 'How many of the 10 joints move? Count the factors of 10.'],
    ['1e8', 'Each of the 8 steps multiplies it: by how much?'],
    ['2/3', 'Is 0.7 right? Divide the two lengths again.'],
    ['2', 'Look at $\\theta_2$ in planar2: how many columns has $J^{-1}$?'],
    ['0.35', 'What is 0.3 + 0.4?'],
  ])('answer=%s accepts the unrelated numbers of "%s"', (answer, wrong) => {
    expect(() => compileLesson('lessons/x.md', numeric(answer, wrong))).not.toThrow();
  });

  it('the exercise’s tol= decides what reads as the answer: 0.67 for 2/3 only within it', () => {
    // |0.6 − 2/3| = 0.067: within tol=0.1, outside the default 0.5 %
    expect(() => compileLesson('lessons/x.md', numeric('2/3', 'Is it 0.6?'))).not.toThrow();
    expect(errorOf(numeric('2/3', 'Is it 0.6?', ' tol=0.1')).message).toMatch(/it says 0\.6,/);
  });

  it('quoted numbers count as the page shows them', () => {
    const src = `${FRONT}::: figure id=arm preset=planar2 theta=0,0\nC.\n:::\n::: exercise id=e kind=numeric answer=1.7\nHow far?\nwrong: The arm reaches {{1.7 x figure=arm}} when straight.\n:::\n`;
    expect(errorOf(src).message).toMatch(/it says 1\.7/);
  });
});

describe('option feedback and wrong: lines of a choice never restate the right option', () => {
  it('refuses a wrong option’s feedback that holds the right option’s text', () => {
    const e = errorOf(
      choice(['- [x] It blows up -- σ_min → 0.', '- [ ] It stays small -- No: it blows up.']),
    );
    expect(e.line).toBe(9);
    expect(e.message).toMatch(
      /the feedback of the option "It stays small" gives away the right option's text \("It blows up"\)/,
    );
  });

  it('refuses a value of the right option that no wrong option has, in any form', () => {
    const e = errorOf(
      choice(['- [ ] About 0.1', '- [x] About 100000000', '- [ ] About 10 -- Far more: $10^8$.']),
    );
    expect(e.message).toMatch(/the right option's value 100000000 \(as "10\^8"\)/);
  });

  it('refuses a wrong: line that restates the right option', () => {
    const e = errorOf(choice(['- [x] 2×3', '- [ ] 3×2'], 'It is 2×3, rows first.'));
    expect(e.line).toBe(10);
    expect(e.message).toMatch(/this wrong: line gives away the right option's text \("2×3"\)/);
  });

  it('accepts feedback that says why, with numbers every option shares or no option has', () => {
    expect(() =>
      compileLesson(
        'lessons/x.md',
        choice(
          [
            '- [x] 2×3 -- Two task rows, three joint columns.',
            '- [ ] 3×2 -- The rows are the task coordinates: how many has a 2D goal?',
            '- [ ] 3×3 -- Is the task 3D here?',
          ],
          'Which count is the rows: the 2 coordinates of the goal, or the 3 joints?',
        ),
      ),
    ).not.toThrow();
    // a one-word right option ("Two") is too common a word to tell
    expect(() =>
      compileLesson(
        'lessons/x.md',
        choice(['- [x] Two', '- [ ] One -- Only on the edge; two joints leave no freedom inside.']),
      ),
    ).not.toThrow();
  });
});

describe('hint: lines, which a student reads before answering, never hold the answer either', () => {
  it('refuses a numeric exercise’s hint that holds its answer, at the hint’s line', () => {
    const e = errorOf(
      `${FRONT}::: exercise id=e kind=numeric answer=-0.7\nHow much?\nhint: Link 2 is 0.7 long, pointing up.\nwrong: Mind the order of the cross product.\n:::\n`,
    );
    expect(e.line).toBe(8);
    expect(e.message).toMatch(/this hint: line gives the answer away: it says 0\.7,/);
    expect(e.message).toContain('a student who asks for a hint would read the right number');
  });

  it('refuses a choice exercise’s hint that names the right option, at the hint’s line', () => {
    const e = errorOf(
      `${FRONT}::: exercise id=c kind=choice\nWhich?\nhint: The pseudoinverse uses the whole linear model.\n- [x] The pseudoinverse\n- [ ] The transpose\n:::\n`,
    );
    expect(e.line).toBe(8);
    expect(e.message).toMatch(
      /this hint: line gives away the right option's text \("The pseudoinverse"\): a student who asks for a hint/,
    );
  });

  it('accepts hints that point to the step', () => {
    expect(() =>
      compileLesson(
        'lessons/x.md',
        `${FRONT}::: exercise id=c kind=choice\nWhich?\nhint: One of them solves the whole linear model. Which?\n- [x] The pseudoinverse\n- [ ] The transpose\n:::\n`,
      ),
    ).not.toThrow();
    expect(() =>
      compileLesson(
        'lessons/x.md',
        `${FRONT}::: exercise id=e kind=numeric answer=-0.7\nHow much?\nhint: Where is $P_n$ at that pose?\n:::\n`,
      ),
    ).not.toThrow();
  });
});
