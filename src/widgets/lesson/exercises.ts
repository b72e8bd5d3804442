/**
 * Exercises on a lesson page: the markup comes from the build (build/lessons/compile.ts); this
 * adds the buttons, marks answers, shows hints and feedback, saves progress and, in the teacher
 * view, shows the answers. Text is set with textContent or moved from the build's own markup;
 * nothing a student types is inserted as HTML. The answers, the options' feedback and the
 * right:/solution: text come sealed in data-key (answerKey.ts): the build's own markup, unsealed
 * here.
 */
import { isCorrect, parseAnswer, defaultTolerance } from '../../model/lesson/answer.ts';
import { runCheck } from '../../model/lesson/checks.ts';
import { formatTick } from '../../model/format.ts';
import { lessonProgress, saveExercise } from './progress.ts';
import { type TaskCheck } from '../../model/lesson/schema.ts';
import { parseNumberOption } from '../../model/lesson/numberOption.ts';
import type { FigureHandle } from '../../model/lesson/figure.ts';
import { el } from '../dom.ts';
import { type AnswerKey, AnswerKeyError, unsealAnswerKey } from '../../model/lesson/answerKey.ts';

export type ExerciseState = 'new' | 'wrong' | 'correct';

/** What an exercise needs from its figure (predict and task). */
export interface ExerciseFigure extends FigureHandle {
  /** Do what a predict exercise's Run does; resolves when it has finished. */
  run(action: 'solve' | 'play' | 'step'): Promise<void>;
  /** Back to the figure's start (a prediction tried again runs from there). */
  reset(): void;
  /** The figure on the page (Run scrolls it into view). */
  readonly element?: HTMLElement;
}

export interface ExerciseController {
  readonly id: string;
  readonly kind: string;
  state(): ExerciseState;
  /** Re-check a task (called when its figure changes). */
  update(): void;
  reset(): void;
}

/** The exercise's sealed answer key; an exercise whose key cannot be read says so and marks nothing. */
function readKey(section: HTMLElement, id: string): AnswerKey {
  const sealed = section.dataset.key;
  if (sealed === undefined)
    throw new AnswerKeyError(`exercise ${id} has no answer key (data-key): rebuild the lesson`);
  return unsealAnswerKey(sealed, id);
}

/** An element holding markup the build wrote (sealed in data-key): never text from a student, a URL or a file. */
function markup(cls: string, html: string, tag: 'div' | 'span' = 'div'): HTMLElement {
  const t = document.createElement('template');
  t.innerHTML = html;
  const e = el(tag, cls);
  e.append(t.content);
  return e;
}

function button(text: string, cls: string): HTMLButtonElement {
  const b = el('button', cls, text);
  b.type = 'button';
  return b;
}

export interface ExerciseOptions {
  lesson: string;
  teacher: boolean;
  figure(id: string): ExerciseFigure | null;
  onChange(): void;
}

/**
 * A choice whose text is only a formula ("$\\Omega_{nz}$") has no accessible name by the ARIA
 * rules axe follows (no name from the content of role="math"): name it with the formula's
 * MathML text (KaTeX's, without the TeX annotation), e.g. "Ωnz".
 */
function nameMathOnlyChoice(input: HTMLInputElement): void {
  const text = input.closest('label')?.querySelector(':scope > span:not(.ex-choice-feedback)');
  if (!text || !text.querySelector('.katex')) return;
  const clone = text.cloneNode(true) as HTMLElement;
  clone.querySelectorAll('.katex').forEach((k) => k.remove());
  if (clone.textContent!.trim()) return;
  const spoken = [...text.querySelectorAll('.katex-mathml math')]
    .map((m) =>
      [...m.querySelectorAll('semantics > :not(annotation)')]
        .map((e) => e.textContent ?? '')
        .join(''),
    )
    .join(' ')
    .trim();
  if (spoken) input.setAttribute('aria-label', spoken);
}

/** Wrong answers before "Show answer" is offered. */
export const SHOW_ANSWER_AFTER = 2;

export function setupExercise(section: HTMLElement, o: ExerciseOptions): ExerciseController {
  const id = section.dataset.exercise!,
    kind = section.dataset.kind!;
  const opt = (k: string) => section.getAttribute(`data-opt-${k}`);
  const form = section.querySelector<HTMLFormElement>('.ex-form')!;
  const buttons = section.querySelector<HTMLElement>('.ex-buttons')!;
  const feedback = section.querySelector<HTMLElement>('.ex-feedback')!;
  const badge = section.querySelector<HTMLElement>('.ex-state')!;
  const input = section.querySelector<HTMLInputElement>('.ex-numeric input');
  const choices = [...section.querySelectorAll<HTMLInputElement>('.ex-choice input')];
  for (const c of choices) nameMathOnlyChoice(c);
  const hints = [...section.querySelectorAll<HTMLElement>('.ex-hint')];
  const wrongs = [...section.querySelectorAll<HTMLElement>('.ex-wrong')];
  // `wrong 7: …` lines: the feedback of one common wrong number (within its own 0.5 %)
  const wrongValues = [...section.querySelectorAll<HTMLElement>('.ex-wrong-value')].map((e) => ({
    value: parseNumberOption(e.dataset.when ?? 'NaN'),
    element: e,
  }));
  const key = readKey(section, id);
  const rights = key.right.map((h) => markup('ex-right', h));
  const solutions = key.solution.map((h) => markup('ex-solution', h));
  const isRight = (c: HTMLInputElement) => key.correct?.includes(Number(c.value)) ?? false;
  const figId = opt('figure');
  const fig = figId ? o.figure(figId) : null;
  const units = (opt('unit') ?? '')
    .split(',')
    .map((u) => u.trim())
    .filter(Boolean);
  const answer = key.answer !== undefined ? parseNumberOption(key.answer) : NaN;
  const tol = opt('tol') !== null ? parseNumberOption(opt('tol')!) : defaultTolerance(answer);
  let state: ExerciseState = 'new';
  let predicted = false;
  /** Wrong answers so far: "Show answer" appears after SHOW_ANSWER_AFTER of them. */
  let tries = 0;
  const showAnswer = button('Show answer', 'ex-show-answer');
  showAnswer.hidden = true;

  const setState = (s: ExerciseState, save = true) => {
    state = s;
    section.dataset.state = s;
    badge.textContent = s === 'correct' ? '✓ done' : s === 'wrong' ? 'not yet' : '';
    if (save)
      saveExercise(o.lesson, id, {
        done: s === 'correct',
        ...(input ? { answer: input.value.slice(0, 200) } : {}),
      });
    o.onChange();
  };

  /** Feedback: a sentence of ours, then the author's explanations (moved, not copied as HTML). */
  const say = (kindOf: 'right' | 'wrong' | 'info', text: string, extra: HTMLElement[] = []) => {
    feedback.replaceChildren();
    feedback.dataset.verdict = kindOf;
    feedback.append(el('p', 'ex-verdict', text));
    for (const x of extra) {
      const c = x.cloneNode(true) as HTMLElement;
      c.hidden = false;
      feedback.append(c);
    }
  };

  // hints, one at a time
  if (hints.length) {
    const hb = button('Hint', 'ex-hint-button');
    let shown = 0;
    hb.addEventListener('click', () => {
      if (shown < hints.length) hints[shown++].hidden = false;
      hb.textContent = shown < hints.length ? 'Another hint' : 'No more hints';
      hb.disabled = shown >= hints.length;
      // hints sit after the feedback in the markup: move them into view, under the form
      for (const h of hints) if (!h.hidden) feedback.after(h);
    });
    buttons.append(hb);
  }

  const markChoices = (): boolean => {
    const picked = choices.filter((c) => c.checked);
    if (!picked.length) {
      say('info', 'Pick an option first.');
      return false;
    }
    const right = choices.every((c) => c.checked === isRight(c));
    const multi = choices.filter(isRight).length > 1 || choices.some((c) => c.type === 'checkbox');
    // each option picked, marked right or wrong, with the author's word on it
    const list = el('ul', 'ex-picked');
    for (const c of picked) {
      const label = c.closest('label');
      const ok = isRight(c);
      // the option's own markup (it may hold typeset mathematics: its text would repeat the TeX)
      const li = el('li', ok ? 'is-right' : 'is-wrong', `${ok ? '✓' : '✗'} `);
      const text = label?.querySelector('span');
      if (text) li.append(text.cloneNode(true));
      const fb = key.feedback?.[Number(c.value)];
      if (fb) li.append(' — ', markup('ex-choice-feedback', fb, 'span'));
      list.append(li);
    }
    if (right) {
      say('right', 'Right.', [list, ...rights]);
      setState('correct');
    } else {
      const missed =
        multi && picked.every(isRight)
          ? ' Every option you picked is right, but one more is right too.'
          : '';
      say('wrong', `${multi ? 'Not quite.' : 'Not this one.'}${missed}`, [list, ...wrongs]);
      setState('wrong');
      wrongTry();
    }
    return true;
  };

  const markNumber = (): boolean => {
    const r = parseAnswer(input!.value, units);
    if (!r.ok) {
      say('info', r.message);
      input!.setAttribute('aria-invalid', 'true');
      return false;
    }
    input!.removeAttribute('aria-invalid');
    if (isCorrect(r.value, answer, tol)) {
      say('right', `Right: ${formatTick(r.value)}${units[0] ? ` ${units[0]}` : ''}.`, rights);
      setState('correct');
    } else {
      // a number the author foresaw gets its own feedback; any other, the general lines
      const foreseen = wrongValues.find((w) => isCorrect(r.value, w.value));
      say(
        'wrong',
        `${formatTick(r.value)} is not it${Math.abs(r.value - answer) > 10 * tol ? '' : ' (close, but outside the tolerance)'}.`,
        foreseen ? [foreseen.element] : wrongs,
      );
      setState('wrong');
      wrongTry();
    }
    return true;
  };

  /** The right options' own markup (it may hold typeset mathematics), joined by semicolons: for Show answer and the teacher view. */
  function appendRightChoices(into: HTMLElement): void {
    choices.filter(isRight).forEach((c, i) => {
      const text = c.closest('label')?.querySelector('span');
      if (i > 0) into.append('; ');
      if (text) into.append(text.cloneNode(true));
    });
  }

  /** A wrong answer's feedback leads (wrong:, hints) and never holds the answer; after a few tries the student may ask for it. */
  function wrongTry(): void {
    tries++;
    if (tries >= SHOW_ANSWER_AFTER && showAnswer.hidden && (input || choices.length)) {
      showAnswer.hidden = false;
      buttons.append(showAnswer);
    }
  }
  showAnswer.addEventListener('click', () => {
    const said = el('p', 'ex-shown-answer');
    said.append(el('strong', '', 'The answer: '));
    // the answer as the lesson writes it (2.414, 1/2), with its unit
    if (input && key.answer !== undefined)
      said.append(`${key.answer}${units[0] ? ` ${units[0]}` : ''}.`);
    appendRightChoices(said);
    say(
      'info',
      'Here is the answer, with the working. Try the next one, or change your answer and check it again.',
      [said, ...solutions, ...rights],
    );
  });

  const mark = () => (input ? markNumber() : markChoices());

  if (kind === 'numeric' || kind === 'choice') {
    const cb = button('Check', 'ex-check');
    cb.addEventListener('click', mark);
    buttons.prepend(cb);
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      mark();
    });
  }

  if (kind === 'predict') {
    const lock = button('Lock in my prediction', 'ex-lock');
    const run = button('Run', 'ex-run');
    run.disabled = true;
    lock.addEventListener('click', () => {
      const ok = input ? parseAnswer(input.value, units).ok : choices.some((c) => c.checked);
      if (!ok) {
        say(
          'info',
          input
            ? parseAnswer(input.value, units).ok
              ? ''
              : 'Type your prediction first.'
            : 'Pick your prediction first.',
        );
        return;
      }
      predicted = true;
      for (const c of choices) c.disabled = true;
      if (input) input.readOnly = true;
      lock.disabled = true;
      run.disabled = false;
      say('info', 'Prediction locked. Now press Run and watch the figure.');
      run.focus();
    });
    // a wrong prediction does not lock the exercise: predict again, and Run replays from the start
    const again = button('Predict again', 'ex-again');
    again.hidden = true;
    again.addEventListener('click', () => {
      predicted = false;
      for (const c of choices) c.disabled = false;
      if (input) input.readOnly = false;
      lock.disabled = false;
      run.disabled = true;
      again.hidden = true;
      fig?.reset();
      say(
        'info',
        'The figure is back at its start. Change your prediction, lock it in, and run it again.',
      );
      (input ?? choices[0])?.focus();
    });
    run.addEventListener('click', async () => {
      if (!predicted || !fig) return;
      run.disabled = true;
      // keep the figure in view while it runs (without the smooth scroll under reduced motion)
      fig.element?.scrollIntoView({
        block: 'nearest',
        behavior: matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth',
      });
      say('info', 'Running…');
      await fig.run(opt('run') as 'solve' | 'play' | 'step');
      mark();
      run.disabled = false;
      again.hidden = state === 'correct';
    });
    form.addEventListener('submit', (e) => e.preventDefault());
    buttons.prepend(lock, run, again);
  }

  const check = opt('check') as TaskCheck | null;
  const taskStatus = kind === 'task' ? el('p', 'ex-task-status') : null;
  if (taskStatus) {
    form.prepend(taskStatus);
    form.addEventListener('submit', (e) => e.preventDefault());
  }
  const update = () => {
    if (kind !== 'task' || !fig || !check) return;
    const opts = new Map<string, string>();
    for (const a of section.getAttributeNames())
      if (a.startsWith('data-opt-')) opts.set(a.slice(9), section.getAttribute(a)!);
    const r = runCheck(check, opts, fig, fig.state().status);
    taskStatus!.textContent = r.detail;
    if (r.met && state !== 'correct') {
      say('right', 'Done: the solver confirms it.', rights);
      setState('correct');
    }
  };

  // teacher view: the answers, in words
  if (o.teacher) {
    const box = el('div', 'ex-answer');
    const label = el('strong', '', 'Answer: ');
    box.append(label);
    if (!Number.isNaN(answer))
      box.append(
        `${formatTick(answer)}${units[0] ? ` ${units[0]}` : ''} (accepted within ±${formatTick(tol)})`,
      );
    appendRightChoices(box);
    if (check)
      box.append(
        `the solver checks ${check}${opt('value') ? ` with ${opt('value')}` : ''}${opt('maxdtheta') ? ` (‖dΘ‖ < ${opt('maxdtheta')}, ‖J dΘ − dX‖ < ${opt('maxtrack')})` : ''}${opt('apart') ? ` keys, their tips more than ${opt('apart')} apart` : ''}. `,
      );
    for (const s of solutions) {
      s.hidden = false;
      box.append(s);
    }
    for (const c of choices) if (isRight(c)) c.closest('label')?.classList.add('is-answer');
    section.append(box);
  }

  // saved progress
  const saved = lessonProgress(o.lesson)[id];
  if (saved) {
    if (input && saved.answer) input.value = saved.answer;
    if (saved.done) setState('correct', false);
  }
  return {
    id,
    kind,
    state: () => state,
    update,
    reset: () => {
      state = 'new';
      predicted = false;
      section.dataset.state = 'new';
      badge.textContent = '';
      feedback.replaceChildren();
      if (input) {
        input.value = '';
        input.readOnly = false;
      }
      for (const c of choices) {
        c.checked = false;
        c.disabled = false;
      }
      for (const b of buttons.querySelectorAll('button'))
        b.disabled = b.classList.contains('ex-run');
      for (const b of buttons.querySelectorAll<HTMLElement>('.ex-again, .ex-show-answer'))
        b.hidden = true;
      tries = 0;
    },
  };
}
