/**
 * All lessons as pages: compile every lessons/*.md (except README.md), order them by their
 * front matter, and wrap each in the page around it (header, contents, prev/next) plus the
 * index page. Returns page HTML keyed by path relative to the site root.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { type CompiledLesson, LessonError, compileLesson } from './compile.ts';

export const LESSONS_DIR = 'lessons';
/** The one script of every lesson page and the index (Vite bundles it). */
const ENTRY = '/src/pages/lesson/main.ts';

function esc(s: string): string {
  return s
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;');
}

/** The lesson files of a directory, e.g. ['01-keyframes.md', …]. */
export function lessonFiles(dir: string): string[] {
  return readdirSync(dir)
    .filter((f) => f.endsWith('.md') && f.toLowerCase() !== 'readme.md')
    .sort();
}

/** Compile every lesson of `dir`; `root` makes the file names in messages relative. */
export function compileLessons(dir: string, root: string): CompiledLesson[] {
  const lessons = lessonFiles(dir).map((f) => {
    const path = join(dir, f);
    return compileLesson(relative(root, path) || path, readFileSync(path, 'utf8'));
  });
  const byOrder = new Map<number, CompiledLesson>();
  for (const l of lessons) {
    const other = byOrder.get(l.meta.order);
    if (other)
      throw new LessonError(
        l.file,
        1,
        `order: ${l.meta.order} is also the order of ${other.file}; give each lesson its own`,
      );
    byOrder.set(l.meta.order, l);
  }
  return lessons.sort((a, b) => a.meta.order - b.meta.order);
}

function head(title: string, description: string): string {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="color-scheme" content="light">
<link rel="icon" href="data:,">
<title>${esc(title)}</title>
<meta name="description" content="${esc(description)}">
<script type="module" src="${ENTRY}"></script>
</head>`;
}

function siteHeader(current: string): string {
  return `<a class="skip-link" href="#main">Skip to the content</a>
<header class="site-header">
<nav aria-label="Site"><a href="./index.html"${current === 'index' ? ' aria-current="page"' : ''}>Lessons</a><a href="../index.html">Playground</a><a href="../character.html">Characters</a></nav>
<span class="teacher-badge" hidden>Teacher view: answers shown</span>
</header>`;
}

export function lessonPage(
  l: CompiledLesson,
  prev: CompiledLesson | null,
  next: CompiledLesson | null,
): string {
  const toc = l.sections.length
    ? `<nav class="toc" aria-label="Sections of this lesson"><ol>${l.sections.map((s) => `<li><a href="#${esc(s.id)}">${esc(s.text)}</a></li>`).join('')}</ol></nav>`
    : '';
  const link = (x: CompiledLesson | null, rel: 'prev' | 'next') =>
    x
      ? `<a rel="${rel}" href="./${esc(x.slug)}.html"><span>${rel === 'prev' ? '← Previous' : 'Next →'}</span> ${esc(x.meta.title)}</a>`
      : '<span></span>';
  return `${head(`${l.meta.title} · IK lesson ${l.meta.order}`, l.meta.summary || l.meta.title)}
<body class="lesson-page">
${siteHeader(l.slug)}
<main id="main" class="lesson" data-lesson="${esc(l.slug)}">
<header class="lesson-head">
<p class="lesson-kicker">Lesson ${l.meta.order} · Lecture 18, ${/^\d+$/.test(l.meta.slides) ? 'slide' : 'slides'} ${esc(l.meta.slides)}</p>
<h1>${esc(l.meta.title)}</h1>
${l.meta.summary ? `<p class="lesson-summary">${esc(l.meta.summary)}</p>` : ''}
${toc}
</header>
<article class="lesson-body">
${l.body}
</article>
<section class="lesson-progress" aria-label="Your progress">
<p class="progress-text" aria-live="polite">${l.exercises.length} exercises in this lesson.</p>
<button type="button" class="progress-reset">Reset my answers in this lesson</button>
</section>
<nav class="prevnext" aria-label="Other lessons">${link(prev, 'prev')}${link(next, 'next')}</nav>
</main>
<footer class="site-footer"><p>CS 775 Lecture 18: Kinematics. Every number on this page comes from the solver in <code>src/solver</code>, the one the tests check.</p></footer>
</body>
</html>
`;
}

export function indexPage(lessons: CompiledLesson[]): string {
  const items = lessons
    .map(
      (
        l,
      ) => `<li class="lesson-card" data-lesson="${esc(l.slug)}" data-exercises="${l.exercises.length}">
<a href="./${esc(l.slug)}.html"><span class="lesson-number">${l.meta.order}</span> <span class="lesson-title">${esc(l.meta.title)}</span></a>
<p>${esc(l.meta.summary)}</p>
<p class="lesson-meta">Slides ${esc(l.meta.slides)} · ${l.figures.length} figure${l.figures.length === 1 ? '' : 's'} · ${l.exercises.length} exercises · <span class="lesson-done" aria-live="polite"></span></p>
</li>`,
    )
    .join('\n');
  return `${head('Inverse kinematics: the lessons', 'Lessons that follow CS 775 Lecture 18, from forward kinematics to damped least squares.')}
<body class="lesson-page lesson-index">
${siteHeader('index')}
<main id="main" class="lesson">
<header class="lesson-head">
<p class="lesson-kicker">CS 775 Lecture 18: Kinematics</p>
<h1>Inverse kinematics, step by step</h1>
<p class="lesson-summary">Each lesson follows a part of the lecture, in its order and notation: read, drag the figures, predict, and check your answers. Or go straight to the <a href="../index.html">playground</a>, or to the <a href="../character.html">character page</a>, where a humanoid, two trees and the lamp are posed by several goals at once and keyed into an animation (lesson 12).</p>
</header>
<ol class="lesson-list">
${items}
</ol>
<section class="lesson-progress" aria-label="Your progress">
<p class="progress-text" aria-live="polite"></p>
<button type="button" class="progress-reset" data-all="true">Reset my answers in every lesson</button>
</section>
</main>
<footer class="site-footer"><p>Teachers: add <code>?teacher</code> to any lesson's address to show the answers.</p></footer>
</body>
</html>
`;
}

/** Every page, keyed by its path from the site root (lessons/index.html, lessons/<slug>.html). */
export function buildLessonPages(root: string): Map<string, string> {
  const lessons = compileLessons(join(root, LESSONS_DIR), root);
  const pages = new Map<string, string>();
  pages.set(`${LESSONS_DIR}/index.html`, indexPage(lessons));
  lessons.forEach((l, i) =>
    pages.set(
      `${LESSONS_DIR}/${l.slug}.html`,
      lessonPage(l, lessons[i - 1] ?? null, lessons[i + 1] ?? null),
    ),
  );
  return pages;
}

/** The playground's list of lessons: a disclosure menu in its header. */
export function lessonsMenu(lessons: CompiledLesson[]): string {
  const items = lessons
    .map(
      (l) =>
        `<li><a href="lessons/${esc(l.slug)}.html">${l.meta.order}. ${esc(l.meta.title)}</a></li>`,
    )
    .join('');
  return `<details class="lessons-menu"><summary>Lessons</summary><ol>${items}<li class="all"><a href="lessons/index.html">All lessons and your progress</a></li><li class="all"><a href="character.html">Characters: pose a tree by several goals</a></li></ol></details>`;
}
