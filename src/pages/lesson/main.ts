/**
 * The script of every lesson page and of the lesson index. The build wrote the text, the
 * typeset mathematics and the placeholders; this brings the figures, live formulas, plots and
 * exercises to life, and keeps the progress. `window.lesson` exposes the page's state for
 * scripting from DevTools and for the end-to-end tests.
 */
import 'katex/dist/katex.min.css';
import './lesson.css';
import { LESSON_COLORS, LESSON_PLOT_COLORS, cssColor } from '../../theme/palette.ts';
import { FigureOptionError, readFigureOptions } from '../../model/lesson/figure.ts';
import type { Chain } from '../../solver/index.ts';
import { type ExerciseController, setupExercise } from '../../widgets/lesson/exercises.ts';
import { AnswerKeyError } from '../../model/lesson/answerKey.ts';
import { bindFormula } from '../../widgets/lesson/liveFormula.ts';
import {
  PROGRESS_NOT_KEPT,
  lessonProgress,
  onProgressNotKept,
  resetProgress,
} from '../../widgets/lesson/progress.ts';
import { Notice } from '../../widgets/notice.ts';
import type { PlotKind } from '../../model/lesson/schema.ts';
import { LessonFigure } from './figure.ts';
import {
  applyProjectorClass,
  initialProjector,
  projectorToggle,
} from '../../widgets/projectorToggle.ts';
import { registerServiceWorker } from '../serviceWorker.ts';
import { joinClassIfAsked } from '../classroom.ts';

// the offline copy of the site (build/serviceWorker.ts), from a lesson as from the playground
registerServiceWorker('../sw.js');
joinClassIfAsked();

type PlotKindName = PlotKind;

const params = new URLSearchParams(location.search);
// ?teacher (or ?teacher=1) shows the answers; ?teacher=0 does not, as ?projector=0 is off
const teacher = params.has('teacher') && params.get('teacher') !== '0';
// ?embed=<figure-id>: that figure alone, filling the window (a slide's iframe); before anything
// else reads the page, so that the rest of the lesson is never started
const embedId = params.get('embed');
if (embedId !== null) embedFigure(embedId);
// projector mode: larger type and figures, for a room (the page is light already): ?projector
// (or ?projector=0) when the URL says, else this browser's choice; the header's toggle switches it
// live (the plots redraw with their projector fonts) and remembers it
const projector = initialProjector(location.search);
applyProjectorClass(projector);
document.querySelector('.site-header')?.append(
  projectorToggle({
    on: projector,
    onChange: (on) => {
      applyProjectorClass(on);
      redrawPlots();
    },
  }),
);
const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
const root = document.documentElement;
for (const [k, v] of Object.entries(LESSON_COLORS))
  root.style.setProperty(`--ik-${k}`, cssColor(v));
if (teacher) {
  document.body.classList.add('teacher');
  for (const b of document.querySelectorAll<HTMLElement>('.teacher-badge')) b.hidden = false;
  // keep ?teacher on the links between lessons
  for (const a of document.querySelectorAll<HTMLAnchorElement>('a[href$=".html"]')) {
    if (!a.getAttribute('href')!.startsWith('../'))
      a.href = `${a.getAttribute('href')}?teacher${projector ? '&projector' : ''}`;
  }
}

const plotColors = LESSON_PLOT_COLORS;

function optionsOf(e: Element): Map<string, string> {
  const m = new Map<string, string>();
  for (const a of e.getAttributeNames())
    if (a.startsWith('data-opt-')) m.set(a.slice(9), e.getAttribute(a)!);
  return m;
}

/**
 * Leave the one figure (moved, not copied) in a page of its own, with a link to its lesson; or,
 * for an id the lesson does not have, say so and list the ids it has.
 */
function embedFigure(id: string): void {
  document.body.classList.add('embed');
  const all = [...document.querySelectorAll<HTMLElement>('figure.ik-figure')];
  const fig = all.find((f) => f.dataset.figure === id);
  const title = document.querySelector('h1')?.textContent?.trim() || document.title;
  const source = document.createElement('a');
  source.href = `${location.origin}${location.pathname}${fig ? `#${fig.id}` : ''}`;
  source.target = '_blank';
  source.rel = 'noopener';
  source.textContent = `${title} ↗`;
  const foot = document.createElement('p');
  foot.className = 'embed-source';
  foot.append('From the lesson ', source);
  const main = document.createElement('main');
  main.className = 'embed-main';
  if (fig) main.append(fig, foot);
  else {
    const p = document.createElement('p');
    p.className = 'figure-error';
    p.textContent = all.length
      ? `This lesson has no figure “${id}”. Its figures are: ${all.map((f) => f.dataset.figure).join(', ')}.`
      : `This page has no figures to embed (asked for “${id}”).`;
    main.append(p, foot);
  }
  document.body.replaceChildren(main);
}

function showError(where: Element, text: string): void {
  const p = document.createElement('p');
  p.className = 'figure-error';
  p.textContent = text;
  where.replaceChildren(p);
}

const lessonSlug = document.querySelector<HTMLElement>('main[data-lesson]')?.dataset.lesson ?? null;
const figures = new Map<string, LessonFigure>();
const exercises: ExerciseController[] = [];
const plots: { kind: string; handle: { dispose(): void }; make(): { dispose(): void } }[] = [];

// ---------------------------------------------------------------- figures
// the bundled robots that `robot=` figures name, read before the figures are made from the chains
// the build wrote into the page (only on a page that has one: a chunk of its own)
const robotNames = [
  ...document.querySelectorAll<HTMLElement>('figure.ik-figure[data-opt-robot]'),
].map((f) => f.dataset.optRobot!);
const robotsRead = robotNames.length
  ? await import('./robotFigures.ts').then((m) => m.loadRobotChains(robotNames, document))
  : new Map<string, Chain | Error>();
const robotChains = new Map<string, Chain>();
for (const [name, c] of robotsRead) if (!(c instanceof Error)) robotChains.set(name, c);
for (const f of document.querySelectorAll<HTMLElement>('figure.ik-figure')) {
  try {
    const failed = f.dataset.optRobot ? robotsRead.get(f.dataset.optRobot) : undefined;
    if (failed instanceof Error)
      throw new Error(`the robot ${f.dataset.optRobot} could not be read: ${failed.message}`);
    const fig = new LessonFigure(f, readFigureOptions(optionsOf(f), robotChains), reducedMotion);
    figures.set(fig.id, fig);
  } catch (e) {
    // the build checks the same options, so this is a page edited by hand
    showError(
      f.querySelector('.figure-stage') ?? f,
      `This figure's options are broken: ${e instanceof FigureOptionError ? e.message : String(e)}`,
    );
  }
}
const observer = new IntersectionObserver(
  (entries) => {
    for (const en of entries) {
      const fig = figures.get((en.target as HTMLElement).dataset.figure!);
      if (!fig) continue;
      if (en.isIntersecting) fig.start();
      else fig.stop();
    }
  },
  { rootMargin: '120px 0px' },
);
for (const f of document.querySelectorAll<HTMLElement>('figure.ik-figure')) observer.observe(f);

// ---------------------------------------------------------------- live formulas
for (const f of document.querySelectorAll<HTMLElement>('.ik-formula[data-figure-ref]')) {
  const fig = figures.get(f.dataset.figureRef!);
  if (fig) bindFormula(f, fig);
}

// A formula wider than the column scrolls sideways (on a phone, or a wide live matrix): then it
// takes the keyboard focus, so that the arrow keys can scroll it too, and it says what it is.
const scrollables = [...document.querySelectorAll<HTMLElement>('.ik-formula, .math-display')];
const markScrollable = (e: HTMLElement) => {
  const scrolls = e.scrollWidth > e.clientWidth + 1;
  if (scrolls && !e.hasAttribute('tabindex')) {
    e.tabIndex = 0;
    e.setAttribute('role', 'region');
    e.setAttribute('aria-label', 'Formula (scrolls sideways)');
  } else if (!scrolls && e.getAttribute('aria-label') === 'Formula (scrolls sideways)') {
    e.removeAttribute('tabindex');
    e.removeAttribute('role');
    e.removeAttribute('aria-label');
  }
};
if (typeof ResizeObserver === 'function') {
  const ro = new ResizeObserver((entries) => {
    for (const en of entries) markScrollable(en.target as HTMLElement);
  });
  for (const e of scrollables) ro.observe(e);
} else for (const e of scrollables) markScrollable(e);
// a live formula's numbers change its width but not its box (a converged error reads 6.08·10⁻⁹
// where it read 0.73): look again when they change
if (typeof MutationObserver === 'function') {
  const mo = new MutationObserver((records) => {
    const changed = new Set<HTMLElement>();
    for (const r of records) {
      const at = r.target instanceof Element ? r.target : r.target.parentElement;
      const f = at?.closest<HTMLElement>('.ik-formula');
      if (f) changed.add(f);
    }
    for (const f of changed) markScrollable(f);
  });
  for (const f of document.querySelectorAll<HTMLElement>('.ik-formula[data-figure-ref]'))
    mo.observe(f, { subtree: true, childList: true, characterData: true });
}

// ---------------------------------------------------------------- exercises and progress
// Said once when the browser will not keep the progress (Notice sets it as text). The live region
// is there from the start, hidden, so that a screen reader announces the message when it is filled
// in; it is set up before the exercises, which read the saved progress as they start.
const noticeBox = document.createElement('div');
noticeBox.className = 'lesson-notice';
noticeBox.setAttribute('role', 'status');
noticeBox.hidden = true;
(document.querySelector('main') ?? document.body).append(noticeBox);
const notice = new Notice(noticeBox);
onProgressNotKept((p) => notice.show([PROGRESS_NOT_KEPT[p]]));

function updateProgress(): void {
  const text = document.querySelector<HTMLElement>('.lesson-progress .progress-text');
  if (lessonSlug && text) {
    const done = exercises.filter((x) => x.state() === 'correct').length;
    text.textContent = `${done} of ${exercises.length} exercises done in this lesson.`;
  }
  for (const card of document.querySelectorAll<HTMLElement>('.lesson-card')) {
    const p = lessonProgress(card.dataset.lesson!);
    const done = Object.values(p).filter((x) => x.done).length;
    const span = card.querySelector<HTMLElement>('.lesson-done');
    if (span) span.textContent = `${done} of ${card.dataset.exercises} done`;
  }
}
if (lessonSlug) {
  for (const s of document.querySelectorAll<HTMLElement>('section.ik-exercise')) {
    let c: ExerciseController;
    try {
      c = setupExercise(s, {
        lesson: lessonSlug,
        teacher,
        figure: (id) => figures.get(id) ?? null,
        onChange: updateProgress,
      });
    } catch (e) {
      // the build writes every key, so this is a page edited by hand: say so, and mark nothing
      showError(
        s.querySelector('.ex-feedback') ?? s,
        `This exercise cannot be marked: ${e instanceof AnswerKeyError ? e.message : String(e)}`,
      );
      continue;
    }
    exercises.push(c);
    const fig = s.dataset.optFigure ? figures.get(s.dataset.optFigure) : undefined;
    if (c.kind === 'task' && fig) {
      let queued = 0;
      fig.subscribe(() => {
        if (!queued)
          queued = requestAnimationFrame(() => {
            queued = 0;
            c.update();
          });
      });
      c.update();
    }
  }
}
for (const b of document.querySelectorAll<HTMLButtonElement>('.progress-reset')) {
  // two presses, so that one stray click does not wipe a student's work
  const label = b.textContent ?? '';
  let armed = 0;
  b.addEventListener('click', () => {
    if (!armed) {
      b.textContent = 'Press again to reset (your answers will be cleared)';
      armed = window.setTimeout(() => {
        armed = 0;
        b.textContent = label;
      }, 5000);
      return;
    }
    clearTimeout(armed);
    armed = 0;
    b.textContent = label;
    if (b.dataset.all) resetProgress();
    else if (lessonSlug) resetProgress(lessonSlug);
    for (const x of exercises) x.reset();
    updateProgress();
  });
}
updateProgress();

// ---------------------------------------------------------------- plots (their code is loaded when a page has plots)
const plotEls = [...document.querySelectorAll<HTMLElement>('figure.ik-plot')];
const plotsReady =
  plotEls.length === 0
    ? Promise.resolve()
    : import('../../plots/index').then(async ({ isPlotKind, loadPlots }) => {
        // only this page's kinds are loaded (each lesson uses one or two)
        const factories = await loadPlots(
          plotEls.map((p) => p.dataset.plot ?? '').filter(isPlotKind),
        );
        for (const p of plotEls) {
          const kind = p.dataset.plot as PlotKindName;
          const area = p.querySelector<HTMLElement>('.plot-area')!;
          const options = optionsOf(p);
          const figId = options.get('figure');
          const factory = factories.get(kind);
          if (!factory) {
            showError(area, `Unknown plot kind ${kind}.`);
            continue;
          }
          const make = () =>
            factory({
              el: area,
              options,
              figure: figId ? (figures.get(figId) ?? null) : null,
              colors: plotColors,
              reducedMotion,
            });
          plots.push({ kind, make, handle: make() });
        }
      });

/** Draw the plots again, from scratch (their text is larger in projector mode). */
function redrawPlots(): void {
  void plotsReady.then(() => {
    for (const p of plots) {
      p.handle.dispose();
      p.handle = p.make();
    }
  });
}

// ---------------------------------------------------------------- the console and test API
const api = {
  teacher,
  reducedMotion,
  /** Resolves when the plots are drawn for the first time. */
  ready: plotsReady.then(() => true),
  figures: Object.fromEntries(
    [...figures].map(([id, f]) => [
      id,
      {
        state: () => f.model.state(),
        setGoal: (g: number[]) => f.model.setGoal(g),
        setTheta: (t: number[]) => f.model.setTheta(t),
        setLambda: (l: number) => f.model.setLambda(l),
        setKey: () => f.setKey(),
        keysSet: () => f.keysSet().map((k) => [...k]),
        toScreen: (p: number[]) => f.toScreen(p),
        step: () => f.stepOnce(),
        run: (a: 'solve' | 'play' | 'step') => f.run(a),
        status: () => f.model.state().status,
        framesDrawn: () => f.framesDrawn,
        exportPNG: () => f.exportPNG(),
        embedCode: () => f.embedCode(),
      },
    ]),
  ),
  /** The figure shown alone (?embed=<id>), or null. */
  embed: embedId,
  exercises: () => exercises.map((x) => ({ id: x.id, kind: x.kind, state: x.state() })),
  plots: () => plots.map((p) => p.kind),
};
(window as unknown as { lesson: typeof api }).lesson = api;
