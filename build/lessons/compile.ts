/**
 * The lesson compiler: one Markdown file in lessons/ → the HTML of one page, at build time.
 *
 *   front matter (title, order, slides, summary) → the page's header and the index entry
 *   Markdown (markdown-it, raw HTML off)          → the text, with an anchor on every section
 *   $…$ and $$…$$                                 → KaTeX, typeset here (HTML and MathML)
 *   ::: figure / plot / formula / exercise        → placeholders the page script brings to life
 *
 * Every error is a LessonError with file:line, and compiling stops at the first error in a
 * file: a broken lesson never becomes a page. Nothing a lesson says is run; option values are
 * checked against src/model/lesson/schema.ts and written into data attributes, escaped.
 */
import { bundledRobotChains } from './robots.ts';
import { ROBOT_CHAINS_ID } from '../../src/model/bundledRobots.ts';
import { toChainSpec } from '../../src/solver/index.ts';
import katex from 'katex';
import markdownit, {
  type MarkdownIt,
  type StateBlock,
  type StateInline,
  type Token,
} from 'markdown-it';
import {
  COLOR_CLASSES,
  DIRECTIVE_NAMES,
  type DirectiveName,
  PLOTS_NEEDING_PATH,
  PLOTS_NEEDING_PLANAR2,
  PLOTS_NEEDING_PUMA_POSE,
  type PlotKind,
  parseAttributes,
  validateOptions,
} from '../../src/model/lesson/schema.ts';
import { parseNumberOption } from '../../src/model/lesson/numberOption.ts';
import { defaultTolerance } from '../../src/model/lesson/answer.ts';
import { answerIn, rightOptionIn } from './feedback.ts';
import {
  Figure,
  FigureOptionError,
  figureSettingsText,
  readFigureOptions,
} from '../../src/model/lesson/figure.ts';
import { formatLiveName, liveValue } from '../../src/model/lesson/liveValues.ts';
import { ClaimError, checkClaim } from '../../src/model/lesson/claims.ts';
import { type AnswerKey, sealAnswerKey } from '../../src/model/lesson/answerKey.ts';
import { frontMatterSlides, slideCitations, slideNumbersProblem } from './slides.ts';

export class LessonError extends Error {
  constructor(
    readonly file: string,
    readonly line: number,
    readonly reason: string,
  ) {
    super(`${file}:${line}: ${reason}`);
    this.name = 'LessonError';
  }
}

export interface LessonMeta {
  title: string;
  order: number;
  slides: string;
  summary: string;
}

export interface CompiledLesson {
  /** The file name without .md, e.g. 03-two-link-arm; the page is lessons/<slug>.html. */
  slug: string;
  file: string;
  meta: LessonMeta;
  /** The article's HTML (without the page around it). */
  body: string;
  /** Section headings (level 2), for the page's table of contents. */
  sections: { id: string; text: string }[];
  figures: string[];
  exercises: string[];
  /** Numbers quoted in the prose and checked against the solver ({{…}}). */
  claims: number;
}

const FRONT_KEYS = ['title', 'order', 'slides', 'summary'] as const;

function escapeHtml(s: string): string {
  return s
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

/** Front matter: `key: value` lines between two `---` lines at the top. */
function parseFrontMatter(lines: string[], file: string): { meta: LessonMeta; bodyStart: number } {
  if (lines[0]?.trim() !== '---')
    throw new LessonError(
      file,
      1,
      'a lesson starts with front matter: a line ---, then title:, order:, slides:, then ---',
    );
  const seen = new Map<string, string>(),
    keyLine = new Map<string, number>();
  let i = 1;
  for (; i < lines.length && lines[i].trim() !== '---'; i++) {
    const line = lines[i];
    if (!line.trim() || line.trim().startsWith('#')) continue;
    const m = /^([A-Za-z][\w-]*)\s*:\s*(.*)$/.exec(line);
    if (!m)
      throw new LessonError(
        file,
        i + 1,
        `front matter lines are "key: value" (got "${line.trim()}")`,
      );
    const key = m[1];
    if (!(FRONT_KEYS as readonly string[]).includes(key))
      throw new LessonError(
        file,
        i + 1,
        `unknown front matter key ${key} (known: ${FRONT_KEYS.join(', ')})`,
      );
    if (seen.has(key)) throw new LessonError(file, i + 1, `front matter key ${key} is given twice`);
    seen.set(key, m[2].trim().replace(/^"(.*)"$/, '$1'));
    keyLine.set(key, i + 1);
  }
  if (i >= lines.length)
    throw new LessonError(file, 1, 'the front matter is not closed: add a line --- after it');
  for (const k of ['title', 'order', 'slides'] as const)
    if (!seen.get(k)) throw new LessonError(file, 1, `the front matter needs ${k}:`);
  const order = Number(seen.get('order'));
  if (!Number.isFinite(order))
    throw new LessonError(
      file,
      1,
      `front matter order: must be a number (got "${seen.get('order')}")`,
    );
  const slides = seen.get('slides')!;
  if (!/^\d+(\s*-\s*\d+)?(\s*,\s*\d+(\s*-\s*\d+)?)*$/.test(slides))
    throw new LessonError(
      file,
      keyLine.get('slides')!,
      `front matter slides: write slide numbers and ranges like 12-16 or 26-31, 16 (got "${slides}")`,
    );
  const badSlides = slideNumbersProblem(frontMatterSlides(slides));
  if (badSlides)
    throw new LessonError(file, keyLine.get('slides')!, `front matter slides: ${badSlides}`);
  return {
    meta: { title: seen.get('title')!, order, slides, summary: seen.get('summary') ?? '' },
    bodyStart: i + 1,
  };
}

// ---------------------------------------------------------------- mathematics

const KATEX_TRUSTED = new Set(['\\htmlClass', '\\htmlData']);

function checkColorClasses(tex: string): string | null {
  for (const m of tex.matchAll(/\\htmlClass\s*\{([^}]*)\}/g)) {
    for (const c of m[1].split(/\s+/).filter(Boolean)) {
      if (!(COLOR_CLASSES as readonly string[]).includes(c))
        return `unknown colour class ${c} in \\htmlClass (known: ${COLOR_CLASSES.join(', ')})`;
    }
  }
  if (/\\htmlData/.test(tex))
    return '\\htmlData is reserved for live numbers: write \\live{name} inside a ::: formula';
  return null;
}

/**
 * Where a formula's TeX came from: the author's text, and the position in it of each position of
 * the TeX KaTeX reads (a ::: formula's \live{x} is expanded before typesetting, so the two differ).
 */
export interface TexSource {
  text: string;
  toSource(position: number): number;
}

/** The line of a position in a text that starts on line `line`. */
function lineAt(text: string, position: number, line: number): number {
  let n = line;
  for (let i = 0; i < position && i < text.length; i++) if (text[i] === '\n') n++;
  return n;
}

/**
 * A KaTeX error in the author's words: KaTeX's own message without its context, the position in
 * the author's TeX, and that TeX around it with the offending part underlined (as KaTeX does).
 */
function katexMessage(e: Error, source: TexSource): { message: string; position?: number } {
  const err = e as Error & { rawMessage?: string; position?: number; length?: number };
  const raw = err.rawMessage ?? e.message.replace(/^KaTeX parse error: /, '');
  if (err.position === undefined) return { message: `KaTeX: ${raw}` };
  const start = source.toSource(err.position),
    end = Math.max(start, source.toSource(err.position + (err.length ?? 0))),
    t = source.text;
  const left = start > 15 ? `…${t.slice(start - 15, start)}` : t.slice(0, start);
  const right = end + 15 < t.length ? `${t.slice(end, end + 15)}…` : t.slice(end);
  const under = t.slice(start, end).replace(/[^]/g, '$&\u0332');
  const at = start >= t.length ? 'at the end' : `at position ${start + 1}`;
  return {
    message: `KaTeX: ${raw} ${at} of the formula: ${`${left}${under}${right}`.replace(/\n/g, ' ')}`,
    position: start,
  };
}

/**
 * Typeset `tex`, which starts on line `line` of the file. An error names the line of the
 * offending text and its position in the author's TeX (`source`, when the TeX was expanded).
 */
function renderTex(
  tex: string,
  display: boolean,
  file: string,
  line: number,
  allowData = false,
  source: TexSource = { text: tex, toSource: (p) => p },
): string {
  const bad = allowData ? null : checkColorClasses(tex);
  if (bad) throw new LessonError(file, line, bad);
  if (!allowData && /\\live(matrix)?\b/.test(tex))
    throw new LessonError(file, line, '\\live{…} works only inside a ::: formula figure=… block');
  try {
    return katex.renderToString(tex, {
      displayMode: display,
      throwOnError: true,
      output: 'htmlAndMathml',
      trust: (ctx) => KATEX_TRUSTED.has(ctx.command),
      // live numbers are typeset as text (−, ·, ⁻¹ …); the author's own TeX stays strict
      strict: (code: string) =>
        code === 'htmlExtension' ||
        (allowData &&
          (code === 'unknownSymbol' ||
            code === 'unicodeTextInMathMode' ||
            code === 'symbolNotInFont'))
          ? 'ignore'
          : 'error',
    });
  } catch (e) {
    const { message, position } = katexMessage(e as Error, source);
    // an error at the end of the input (a group not closed) is on the formula's last written line
    const last = source.text.trimEnd().length - 1;
    throw new LessonError(
      file,
      position === undefined ? line : lineAt(source.text, Math.min(position, last), line),
      message,
    );
  }
}

interface Env {
  [key: string | symbol]: unknown;
  file: string;
  /** The file line of the rendered text's first line, less one. */
  lineOffset: number;
  /** Or the file line of each line of the rendered text (an exercise's question, without its hint: lines). */
  lineMap?: number[];
  slugs: Set<string>;
  sections: { id: string; text: string }[];
  /** The figures defined so far (quoted numbers are measured on them). */
  figures: Map<string, Figure>;
  /** Quoted numbers checked in this lesson. */
  claims: number;
}

/** The file line of line `local` (from 0) of the text being rendered. */
function fileLine(env: Env, local: number): number {
  return env.lineMap?.[local] ?? env.lineOffset + local + 1;
}

/** The lines between the start of an inline token's text and `pos` (its line within a paragraph). */
function linesBefore(state: StateInline, pos: number): number {
  let n = 0;
  for (let i = 0; i < pos; i++) if (state.src.charCodeAt(i) === 10) n++;
  return n;
}

/** `{{number metric figure=… options}}`: a number the solver must agree with (claims.ts). */
function claimInline(state: StateInline, silent: boolean): boolean {
  const src = state.src,
    start = state.pos;
  if (src[start] !== '{' || src[start + 1] !== '{') return false;
  const end = src.indexOf('}}', start + 2);
  if (end < 0 || end >= state.posMax) return false;
  if (!silent) {
    const t = state.push('claim', 'span', 0);
    t.content = src.slice(start + 2, end);
    t.meta = { lines: linesBefore(state, start) };
  }
  state.pos = end + 2;
  return true;
}

/** `$…$` inline; `\$` is a dollar sign. */
function mathInline(state: StateInline, silent: boolean): boolean {
  const src = state.src,
    start = state.pos;
  if (src[start] !== '$' || src[start + 1] === '$') return false;
  let end = start + 1;
  while (end < state.posMax && src[end] !== '$') end += src[end] === '\\' ? 2 : 1;
  if (end >= state.posMax || end === start + 1) return false;
  if (!silent) {
    const t = state.push('math_inline', 'math', 0);
    t.content = src.slice(start + 1, end);
    t.meta = { lines: linesBefore(state, start) };
  }
  state.pos = end + 1;
  return true;
}

/** `$$ … $$` on lines of their own (or on one line). */
function mathBlock(
  state: StateBlock,
  startLine: number,
  endLine: number,
  silent: boolean,
): boolean {
  const lineText = (l: number) =>
    state.src.slice(state.bMarks[l] + state.tShift[l], state.eMarks[l]);
  const first = lineText(startLine);
  if (!first.startsWith('$$')) return false;
  if (silent) return true;
  let content: string,
    last = startLine;
  const rest = first.slice(2);
  if (rest.trimEnd().endsWith('$$') && rest.trim().length >= 2)
    content = rest.trimEnd().slice(0, -2);
  else {
    const parts = [rest];
    let l = startLine + 1;
    for (; l < endLine; l++) {
      const t = lineText(l);
      if (t.trimEnd().endsWith('$$')) {
        parts.push(t.trimEnd().slice(0, -2));
        break;
      }
      parts.push(t);
    }
    if (l >= endLine)
      throw new LessonError(
        (state.env as unknown as Env).file,
        fileLine(state.env as unknown as Env, startLine),
        '$$ is not closed: end the display formula with $$',
      );
    content = parts.join('\n');
    last = l;
  }
  const t = state.push('math_block', 'math', 0);
  t.content = content;
  t.map = [startLine, last + 1];
  state.line = last + 1;
  return true;
}

function slugify(text: string, used: Set<string>): string {
  const base =
    text
      .toLowerCase()
      .normalize('NFKD')
      .replace(/[^\w\s-]/g, '')
      .trim()
      .replace(/\s+/g, '-')
      .slice(0, 60) || 'section';
  let s = base,
    k = 2;
  while (used.has(s)) s = `${base}-${k++}`;
  used.add(s);
  return s;
}

function createMarkdown(): MarkdownIt {
  const md = markdownit({ html: false, linkify: false, typographer: true });
  md.inline.ruler.after('escape', 'math_inline', mathInline);
  md.inline.ruler.before('math_inline', 'claim', claimInline);
  md.block.ruler.before('fence', 'math_block', mathBlock, {
    alt: ['paragraph', 'reference', 'blockquote', 'list'],
  });
  // the line of every quoted number and inline formula, for the errors in them: the line of its
  // block (a table cell's is its row's), and the lines before it in the block's text
  md.core.ruler.push('math_lines', (state) => {
    let line = 0;
    for (const t of state.tokens) {
      if (t.map) line = t.map[0];
      for (const c of t.children ?? [])
        c.meta = { ...c.meta, line: line + Number(c.meta?.lines ?? 0) };
    }
  });
  md.renderer.rules.math_inline = (tokens, i, _o, e) => {
    const env = e as unknown as Env;
    return renderTex(
      tokens[i].content,
      false,
      env.file,
      fileLine(env, Number(tokens[i].meta?.line ?? 0)),
    );
  };
  md.renderer.rules.claim = (tokens, i, _o, e) => {
    const env = e as unknown as Env,
      line = fileLine(env, Number(tokens[i].meta?.line ?? 0));
    try {
      const text = checkClaim(tokens[i].content, (id) => env.figures.get(id)?.config ?? null);
      env.claims++;
      return escapeHtml(text);
    } catch (err) {
      if (err instanceof ClaimError)
        throw new LessonError(env.file, line, `{{${tokens[i].content}}}: ${err.message}`);
      throw err;
    }
  };
  md.renderer.rules.math_block = (tokens, i, _o, e) => {
    const env = e as unknown as Env;
    return `<div class="math-display">${renderTex(tokens[i].content, true, env.file, fileLine(env, tokens[i].map?.[0] ?? 0))}</div>\n`;
  };
  // an id and an anchor link on every section heading
  md.renderer.rules.heading_open = (tokens: Token[], i, _o, e) => {
    const env = e as unknown as Env;
    const inline = tokens[i + 1];
    const text =
      (inline.children ?? [])
        .filter((c) => c.type === 'text' || c.type === 'code_inline')
        .map((c) => c.content)
        .join('') || inline.content;
    const id = slugify(text, env.slugs);
    if (tokens[i].tag === 'h2') env.sections.push({ id, text });
    tokens[i].attrSet('id', id);
    tokens[i].meta = { id };
    return `<${tokens[i].tag} id="${escapeHtml(id)}">`;
  };
  md.renderer.rules.heading_close = (tokens, i) => {
    const open = tokens
      .slice(0, i)
      .reverse()
      .find((t) => t.type === 'heading_open')!;
    const id = (open.meta as { id: string }).id;
    return ` <a class="anchor" href="#${escapeHtml(id)}" aria-label="Link to this section">#</a></${tokens[i].tag}>\n`;
  };
  // links to other sites open as usual; nothing else is allowed in a URL
  const validate = md.validateLink.bind(md);
  md.validateLink = (url) => validate(url) && !/^\s*(javascript|vbscript|data):/i.test(url);
  return md;
}

// ---------------------------------------------------------------- directives

interface Directive {
  name: DirectiveName;
  opts: Map<string, string>;
  body: string[];
  /** 1-based line of the opening ::: in the file. */
  line: number;
}

type Segment = { kind: 'md'; text: string; line: number } | { kind: 'directive'; d: Directive };

/** Split the body into Markdown and directive blocks (``` fences are left alone). */
function splitDirectives(lines: string[], start: number, file: string): Segment[] {
  const segs: Segment[] = [];
  let buf: string[] = [],
    bufLine = start + 1,
    fence: string | null = null;
  let open: Directive | null = null;
  for (let i = start; i < lines.length; i++) {
    const line = lines[i],
      ln = i + 1;
    // the slides the text cites are slides of the lecture (not in a ``` example)
    if (fence === null)
      for (const c of slideCitations(line)) {
        const bad = slideNumbersProblem(c.numbers);
        if (bad) throw new LessonError(file, ln, `"${c.text}": ${bad}`);
      }
    const f = /^\s*(```+|~~~+)/.exec(line);
    if (f && !open) {
      if (fence === null) fence = f[1];
      else if (line.trim().startsWith(fence)) fence = null;
    }
    if (fence !== null && !f) {
      buf.push(line);
      continue;
    }
    if (fence !== null || (f && !open)) {
      buf.push(line);
      continue;
    }
    const m = /^:::\s*(.*)$/.exec(line.trimEnd());
    if (!m) {
      (open ? open.body : buf).push(line);
      continue;
    }
    const rest = m[1].trim();
    if (rest === '') {
      if (!open) throw new LessonError(file, ln, 'a closing ::: without an opening ::: name line');
      segs.push({ kind: 'directive', d: open });
      open = null;
      bufLine = ln + 1;
      continue;
    }
    if (open)
      throw new LessonError(
        file,
        ln,
        `a ::: ${rest.split(/\s/)[0]} starts inside the ::: ${open.name} from line ${open.line}: close that one with ::: first`,
      );
    const nm = /^([A-Za-z][\w-]*)(.*)$/.exec(rest);
    if (!nm)
      throw new LessonError(file, ln, `a directive line is ::: name options (got "::: ${rest}")`);
    const name = nm[1];
    if (!(DIRECTIVE_NAMES as readonly string[]).includes(name))
      throw new LessonError(
        file,
        ln,
        `unknown directive ::: ${name} (known: ${DIRECTIVE_NAMES.join(', ')})`,
      );
    let opts: Map<string, string>;
    try {
      opts = parseAttributes(nm[2]);
    } catch (e) {
      throw new LessonError(file, ln, (e as Error).message);
    }
    if (buf.length) segs.push({ kind: 'md', text: buf.join('\n'), line: bufLine });
    buf = [];
    open = { name: name as DirectiveName, opts, body: [], line: ln };
  }
  if (open)
    throw new LessonError(
      file,
      open.line,
      `the ::: ${open.name} is not closed: add a line ::: after its body`,
    );
  if (buf.length) segs.push({ kind: 'md', text: buf.join('\n'), line: bufLine });
  return segs;
}

function dataAttrs(opts: Map<string, string>, prefix = 'data-opt-'): string {
  return [...opts].map(([k, v]) => ` ${prefix}${k}="${escapeHtml(v)}"`).join('');
}

interface Ctx {
  file: string;
  md: MarkdownIt;
  env: Env;
  figures: Map<string, Figure>;
  ids: Set<string>;
  exercises: string[];
}

/** Render Markdown that starts on file line `line`, or whose lines are the file lines `line`. */
function renderMarkdown(ctx: Ctx, text: string, line: number | number[]): string {
  ctx.env.lineOffset = typeof line === 'number' ? line - 1 : 0;
  ctx.env.lineMap = typeof line === 'number' ? undefined : line;
  try {
    return ctx.md.render(text, ctx.env);
  } finally {
    ctx.env.lineMap = undefined;
  }
}

function uniqueId(ctx: Ctx, id: string, line: number): void {
  if (ctx.ids.has(id))
    throw new LessonError(ctx.file, line, `the id ${id} is used twice in this lesson`);
  ctx.ids.add(id);
}

function figureRef(ctx: Ctx, d: Directive): Figure | null {
  const ref = d.opts.get('figure');
  if (ref === undefined) return null;
  const f = ctx.figures.get(ref);
  if (!f)
    throw new LessonError(
      ctx.file,
      d.line,
      `figure=${ref}: there is no ::: figure id=${ref} before this line`,
    );
  return f;
}

function renderFigure(ctx: Ctx, d: Directive): string {
  let model: Figure;
  try {
    model = new Figure(
      readFigureOptions(d.opts, d.opts.has('robot') ? bundledRobotChains() : undefined),
    );
  } catch (e) {
    if (e instanceof FigureOptionError || e instanceof RangeError)
      throw new LessonError(ctx.file, d.line, (e as Error).message);
    throw e;
  }
  const id = model.id;
  uniqueId(ctx, id, d.line);
  ctx.figures.set(id, model);
  const cfg = model.config;
  if (cfg.controls.has('play') && !cfg.path && !cfg.keys && !cfg.controls.has('setkey'))
    throw new LessonError(
      ctx.file,
      d.line,
      'controls=play needs a path=…, keys=… or controls=setkey to play',
    );
  const caption = renderMarkdown(ctx, d.body.join('\n'), d.line + 1);
  return `<figure class="ik-figure" id="figure-${escapeHtml(id)}" data-figure="${escapeHtml(id)}"${dataAttrs(d.opts)} style="--figure-height:${cfg.height}px">
<div class="figure-stage"><p class="figure-placeholder">The interactive figure starts when it scrolls into view.</p></div>
<div class="figure-controls"></div>
<p class="figure-settings">${escapeHtml(figureSettingsText(model.state(), cfg))}</p>
<figcaption>${caption}</figcaption>
</figure>\n`;
}

/**
 * `\live{name}`, `\live[d]{name}` and `\livematrix{T2}` → \htmlData with the first value. Returns
 * the TeX to typeset and the map from its positions back to the author's (`source`, which starts
 * on file line `line`), for the errors KaTeX finds in it.
 */
function expandLive(
  ctx: Ctx,
  source: string,
  model: Figure,
  line: number,
): { tex: string; toSource: (p: number) => number } {
  const s = model.state(),
    n = model.chain.n,
    m = s.record.m;
  let at = line;
  const one = (name: string, digits: number) => {
    const v = liveValue(name, s);
    if (v === undefined)
      throw new LessonError(
        ctx.file,
        at,
        `\\live{${name}}: no such number for the figure ${model.id} (preset ${model.config.preset}, ${n} joints, ${m} task rows); lessons/README.md lists the names`,
      );
    return `\\htmlData{live=${name},digits=${digits}}{\\text{${formatLiveName(name, v, digits)}}}`;
  };
  const matrix = (dg: string | undefined, which: string) => {
    const digits = dg ? Number(dg) : 3;
    let rows: string[][];
    const tm = /^(T|M)(\d+)$/.exec(which);
    if (tm)
      rows = [1, 2, 3, 4].map((r) =>
        [1, 2, 3, 4].map((c) => one(`${tm[1]}${tm[2]}_${r}${c}`, digits)),
      );
    else if (which === 'J' || which === 'fd')
      rows = Array.from({ length: m }, (_, r) =>
        Array.from({ length: n }, (_, c) => one(`${which}${r + 1}_${c + 1}`, digits)),
      );
    else if (which === 'P')
      rows = Array.from({ length: n }, (_, r) =>
        Array.from({ length: n }, (_, c) => one(`P${r + 1}_${c + 1}`, digits)),
      );
    else
      throw new LessonError(ctx.file, at, `\\livematrix{${which}}: write T<j>, M<j>, J, fd or P`);
    return `\\begin{bmatrix}${rows.map((r) => r.join(' & ')).join(' \\\\ ')}\\end{bmatrix}`;
  };
  // each expansion: where it is in the TeX, and where its \live… was in the source
  const spans: { out: number; outEnd: number; src: number; srcEnd: number }[] = [];
  let tex = '',
    last = 0;
  for (const x of source.matchAll(
    /\\livematrix\s*(?:\[(\d)\])?\s*\{([A-Za-z]+\d*)\}|\\live\s*(?:\[(\d)\])?\s*\{([A-Za-z0-9_]+)\}/g,
  )) {
    at = lineAt(source, x.index, line);
    const text = x[2] !== undefined ? matrix(x[1], x[2]) : one(x[4], x[3] ? Number(x[3]) : 3);
    tex += source.slice(last, x.index);
    spans.push({
      out: tex.length,
      outEnd: tex.length + text.length,
      src: x.index,
      srcEnd: x.index + x[0].length,
    });
    tex += text;
    last = x.index + x[0].length;
  }
  tex += source.slice(last);
  const toSource = (p: number) => {
    let shift = 0;
    for (const sp of spans) {
      if (p < sp.out) break;
      if (p < sp.outEnd) return sp.src; // inside an expansion: its \live…
      shift = sp.srcEnd - sp.outEnd;
    }
    return p + shift;
  };
  return { tex, toSource };
}

function renderFormula(ctx: Ctx, d: Directive): string {
  const model = figureRef(ctx, d)!;
  const body = d.body.join('\n');
  // the body is one or more $$…$$ blocks and nothing else
  const blocks = [...body.matchAll(/\$\$([\s\S]*?)\$\$/g)];
  const rest = body.replace(/\$\$([\s\S]*?)\$\$/g, '');
  if (!blocks.length || rest.trim() !== '' || blocks.some((b) => !b[1].trim())) {
    throw new LessonError(
      ctx.file,
      d.line + 1,
      'a ::: formula holds display mathematics only: $$ … $$ (one or more)',
    );
  }
  const out: string[] = [];
  for (const b of blocks) {
    // the block's TeX as the author wrote it, and the file line it starts on
    const src = b[1],
      line = lineAt(body, b.index + 2, d.line + 1);
    const bad = checkColorClasses(src);
    if (bad) throw new LessonError(ctx.file, line, bad);
    const { tex, toSource } = expandLive(ctx, src, model, line);
    out.push(renderTex(tex, true, ctx.file, line, true, { text: src, toSource }));
  }
  return `<div class="ik-formula math-display" data-figure-ref="${escapeHtml(model.id)}" aria-live="off">${out.join('\n')}</div>\n`;
}

function renderPlot(ctx: Ctx, d: Directive): string {
  const kind = d.opts.get('kind') as PlotKind;
  const model = figureRef(ctx, d);
  if (model && PLOTS_NEEDING_PLANAR2.includes(kind) && model.config.preset !== 'planar2') {
    throw new LessonError(
      ctx.file,
      d.line,
      `a ${kind} plot needs a planar2 figure (${model.id} is ${model.config.preset})`,
    );
  }
  if (
    model &&
    PLOTS_NEEDING_PUMA_POSE.includes(kind) &&
    (model.config.preset !== 'puma6' || !model.config.orientation)
  )
    throw new LessonError(
      ctx.file,
      d.line,
      `a ${kind} plot needs a puma6 figure with an orientation goal, orient=… (${model.id} is ${model.config.preset}${model.config.orientation ? '' : ', without orient'})`,
    );
  if (model && PLOTS_NEEDING_PATH.includes(kind) && !model.config.path)
    throw new LessonError(
      ctx.file,
      d.line,
      `a ${kind} plot needs a figure with a path=… (${model.id} has none)`,
    );
  const id = d.opts.get('id');
  if (id) uniqueId(ctx, id, d.line);
  const caption = renderMarkdown(ctx, d.body.join('\n'), d.line + 1);
  return `<figure class="ik-plot"${id ? ` id="plot-${escapeHtml(id)}"` : ''} data-plot="${escapeHtml(kind)}"${dataAttrs(d.opts)}>
<div class="plot-area"></div>
<figcaption>${caption}</figcaption>
</figure>\n`;
}

const EX_LINE = /^(hint|wrong|right|solution):\s*(.*)$/;
/** `wrong 7: …`: the feedback for one common wrong number (a numeric exercise's misconception). */
const EX_WRONG_VALUE = /^wrong\s+([-+]?[\d.]+(?:e[-+]?\d+)?(?:\s*\/\s*[-+]?[\d.]+)?)\s*:\s*(.*)$/i;

function renderExercise(ctx: Ctx, d: Directive): string {
  const id = d.opts.get('id')!,
    kind = d.opts.get('kind')!;
  uniqueId(ctx, `ex-${id}`, d.line);
  ctx.exercises.push(id);
  const model = figureRef(ctx, d);
  if (
    kind === 'predict' &&
    d.opts.get('run') === 'play' &&
    !model?.config.path &&
    !model?.config.keys
  )
    throw new LessonError(ctx.file, d.line, 'run=play needs a figure with a path=… or keys=…');
  if (d.opts.get('check') === 'lambda-path' && !model?.config.path)
    throw new LessonError(ctx.file, d.line, 'check=lambda-path needs a figure with a path=…');
  if (d.opts.get('check') === 'keys-set' && !model?.config.controls.has('setkey'))
    throw new LessonError(
      ctx.file,
      d.line,
      'check=keys-set counts the keys set with Set key, so it needs a figure with controls=setkey',
    );
  const question: string[] = [],
    questionLines: number[] = [],
    parts: Record<string, string[]> = { hint: [], wrong: [], right: [], solution: [] },
    // each hint:, wrong:, right: and solution: line's own line number, for the errors in it
    lines: Record<string, number[]> = { hint: [], wrong: [], right: [], solution: [] };
  const choices: { correct: boolean; text: string; feedback: string; line: number }[] = [];
  const wrongValues: { value: string; text: string; line: number }[] = [];
  d.body.forEach((line, k) => {
    const ln = d.line + 1 + k;
    const w = EX_WRONG_VALUE.exec(line.trim());
    if (w) {
      wrongValues.push({ value: w[1].replace(/\s+/g, ''), text: w[2], line: ln });
      return;
    }
    const p = EX_LINE.exec(line.trim());
    if (p) {
      parts[p[1]].push(p[2]);
      lines[p[1]].push(ln);
      return;
    }
    const c = /^\s*[-*]\s+\[( |x|X)\]\s+(.*)$/.exec(line);
    if (c) {
      const [text, feedback = ''] = c[2].split(/\s+--\s+/, 2);
      choices.push({ correct: c[1] !== ' ', text, feedback, line: ln });
      return;
    }
    if (/^\s*[-*]\s+\[/.test(line))
      throw new LessonError(
        ctx.file,
        ln,
        'a choice is "- [ ] text" or "- [x] text" (x marks a right one)',
      );
    question.push(line);
    questionLines.push(ln);
  });
  const hasChoices = choices.length > 0;
  if (kind === 'choice' && choices.length < 2)
    throw new LessonError(
      ctx.file,
      d.line,
      'a choice exercise needs at least two "- [ ] …" options',
    );
  if (hasChoices && !choices.some((c) => c.correct))
    throw new LessonError(ctx.file, choices[0].line, 'mark at least one right option with [x]');
  if (kind === 'predict' && !hasChoices && !d.opts.has('answer'))
    throw new LessonError(ctx.file, d.line, 'a predict exercise needs "- [ ]" options or answer=…');
  if ((kind === 'numeric' || kind === 'task') && hasChoices)
    throw new LessonError(
      ctx.file,
      choices[0].line,
      `a ${kind} exercise has no "- [ ]" options (use kind=choice or kind=predict)`,
    );
  if (!question.join('').trim())
    throw new LessonError(
      ctx.file,
      d.line,
      'the exercise has no question: write it on the lines after ::: exercise',
    );
  const inline = (s: string, ln: number) => {
    ctx.env.lineOffset = ln - 1;
    return ctx.md.renderInline(s, ctx.env);
  };
  const answer = d.opts.get('answer');
  if (wrongValues.length && (answer === undefined || hasChoices))
    throw new LessonError(
      ctx.file,
      wrongValues[0].line,
      '"wrong N: …" is the feedback for one wrong number: it needs a numeric answer (answer=…, no "- [ ]" options)',
    );
  if (answer !== undefined) {
    const a = parseNumberOption(answer),
      tol = d.opts.has('tol') ? parseNumberOption(d.opts.get('tol')!) : defaultTolerance(a);
    // a wrong answer's feedback leads to the step, and never holds the answer; nor does a hint,
    // which a student reads before answering
    parts.wrong.forEach((t, i) => {
      inline(t, lines.wrong[i]);
      checkHidesAnswer(ctx, t, 'wrong:', answer, a, tol, lines.wrong[i]);
    });
    parts.hint.forEach((t, i) => {
      inline(t, lines.hint[i]);
      checkHidesAnswer(ctx, t, 'hint:', answer, a, tol, lines.hint[i]);
    });
    for (const w of wrongValues) {
      const v = parseNumberOption(w.value);
      if (!Number.isFinite(v))
        throw new LessonError(ctx.file, w.line, `"wrong ${w.value}:" needs a number or a fraction`);
      if (Math.abs(v - a) <= tol)
        throw new LessonError(
          ctx.file,
          w.line,
          `"wrong ${w.value}:" names a number the answer accepts (within ±${tol}): it would never be shown`,
        );
      inline(w.text, w.line);
      checkHidesAnswer(ctx, w.text, `wrong ${w.value}:`, answer, a, tol, w.line);
    }
  }
  if (hasChoices) {
    // a wrong option's feedback and the wrong: lines say why, and never which option is right
    const rights = choices.filter((c) => c.correct).map((c) => c.text),
      wrongs = choices.filter((c) => !c.correct).map((c) => c.text);
    const told = [
      ...choices
        .filter((c) => !c.correct && c.feedback)
        .map((c) => ({
          text: c.feedback,
          line: c.line,
          what: `the feedback of the option "${c.text.trim()}"`,
        })),
      ...parts.wrong.map((t, i) => ({ text: t, line: lines.wrong[i], what: 'this wrong: line' })),
      ...parts.hint.map((t, i) => ({ text: t, line: lines.hint[i], what: 'this hint: line' })),
    ];
    for (const t of told) {
      inline(t.text, t.line);
      const given = rightOptionIn(t.text, rights, wrongs);
      if (given)
        throw new LessonError(
          ctx.file,
          t.line,
          t.what === 'this hint: line'
            ? `${t.what} gives away ${given}: a student who asks for a hint would read which option is right. Point to the step to take instead (a question, or where to look)`
            : `${t.what} gives away ${given}: a student who picked a wrong option would read which one is right. Say why the option picked fails instead (a question, or the step to look at)`,
        );
    }
  }
  // the answer, the right options, their feedback and the right:/solution: lines are sealed
  // into data-key (src/model/lesson/answerKey.ts), not written as plain markup
  const attrs = new Map(d.opts);
  attrs.delete('answer');
  const key: AnswerKey = {
    ...(answer !== undefined ? { answer } : {}),
    ...(hasChoices
      ? {
          correct: choices.flatMap((c, i) => (c.correct ? [i] : [])),
          feedback: choices.map((c) => (c.feedback ? inline(c.feedback, c.line) : '')),
        }
      : {}),
    right: parts.right.map((t, i) => inline(t, lines.right[i])),
    solution: parts.solution.map((t, i) => inline(t, lines.solution[i])),
  };
  const list = (cls: string, kind: 'hint' | 'wrong') =>
    parts[kind]
      .map((t, i) => `<div class="${cls}" hidden>${inline(t, lines[kind][i])}</div>`)
      .join('');
  const choiceHtml = hasChoices
    ? `<fieldset class="ex-choices"><legend class="visually-hidden">Options</legend>${choices.map((c, i) => `<label class="ex-choice"><input type="${choices.filter((x) => x.correct).length > 1 ? 'checkbox' : 'radio'}" name="ex-${escapeHtml(id)}" value="${i}"> <span>${inline(c.text, c.line)}</span></label>`).join('')}</fieldset>`
    : '';
  const numericHtml =
    kind === 'numeric' || (kind === 'predict' && !hasChoices)
      ? `<label class="ex-numeric">Your answer <input type="text" inputmode="decimal" autocomplete="off" spellcheck="false" name="ex-${escapeHtml(id)}"></label>`
      : '';
  const number = ctx.exercises.length;
  return `<section class="ik-exercise" id="ex-${escapeHtml(id)}" data-exercise="${escapeHtml(id)}" data-kind="${escapeHtml(kind)}"${dataAttrs(attrs)} data-key="${sealAnswerKey(key, id)}">
<h3 class="ex-title">Exercise ${number} <span class="ex-kind">${{ numeric: 'a number', choice: 'choose', predict: 'predict, then run', task: 'in the figure' }[kind]}</span> <span class="ex-state" aria-live="polite"></span> <a class="anchor" href="#ex-${escapeHtml(id)}" aria-label="Link to this exercise">#</a></h3>
<div class="ex-question">${renderMarkdown(ctx, question.join('\n'), questionLines)}</div>
<form class="ex-form" novalidate>${choiceHtml}${numericHtml}<div class="ex-buttons"></div></form>
<div class="ex-feedback" role="status" aria-live="polite"></div>
${list('ex-hint', 'hint')}${list('ex-wrong', 'wrong')}${wrongValues
    .map(
      (w) =>
        `<div class="ex-wrong-value" data-when="${escapeHtml(w.value)}" hidden>${inline(w.text, w.line)}</div>`,
    )
    .join('')}
</section>\n`;
}

/**
 * A wrong: (or wrong N:) line must not give the exercise's answer, in any form the answer box
 * accepts within the exercise's tolerance (feedback.ts): a student who typed a wrong number would
 * be told the right one.
 */
function checkHidesAnswer(
  ctx: Ctx,
  source: string,
  what: string,
  answer: string,
  value: number,
  tol: number,
  line: number,
): void {
  const hit = answerIn(source, value, tol);
  if (hit)
    throw new LessonError(
      ctx.file,
      line,
      `this ${what} line gives the answer away: it says ${hit.text.trim()}, which the exercise accepts (answer=${answer}${tol > 0 ? `, within ±${Number(tol.toPrecision(3))}` : ''}): a student who ${what === 'hint:' ? 'asks for a hint' : 'answered wrong'} would read the right number. Point to the step that went wrong instead (a question, or where to look)`,
    );
}

/** Compile one lesson. `file` is used in messages (e.g. lessons/03-two-link-arm.md). */
export function compileLesson(file: string, source: string): CompiledLesson {
  if (source.includes('\r')) source = source.replace(/\r\n?/g, '\n');
  const lines = source.split('\n');
  const { meta, bodyStart } = parseFrontMatter(lines, file);
  const figures = new Map<string, Figure>();
  const env: Env = { file, lineOffset: 0, slugs: new Set(), sections: [], figures, claims: 0 };
  const ctx: Ctx = { file, md: createMarkdown(), env, figures, ids: new Set(), exercises: [] };
  const html: string[] = [];
  for (const seg of splitDirectives(lines, bodyStart, file)) {
    if (seg.kind === 'md') {
      html.push(renderMarkdown(ctx, seg.text, seg.line));
      continue;
    }
    const d = seg.d;
    const errs = validateOptions(d.name, d.opts);
    if (errs.length) throw new LessonError(file, d.line, errs[0]);
    html.push(
      { figure: renderFigure, plot: renderPlot, formula: renderFormula, exercise: renderExercise }[
        d.name
      ](ctx, d),
    );
  }
  // the bundled robots' chains, for the page's robot= figures (src/pages/lesson/robotFigures.ts):
  // JSON data, `<` escaped so that nothing in it closes the element
  const robots = [...ctx.figures.values()].flatMap((f) => (f.config.robot ? [f.config.robot] : []));
  if (robots.length) {
    const all = bundledRobotChains();
    const specs = Object.fromEntries(
      [...new Set(robots)].map((name) => [name, toChainSpec(all.get(name)!.spec)]),
    );
    html.push(
      `<script type="application/json" id="${ROBOT_CHAINS_ID}">${JSON.stringify(specs).replace(/</g, '\\u003c')}</script>\n`,
    );
  }
  const slug = (file.split('/').pop() ?? file).replace(/\.md$/, '');
  if (!/^[a-z0-9][a-z0-9-]*$/.test(slug))
    throw new LessonError(
      file,
      1,
      `a lesson's file name is lower-case letters, digits and - (got ${slug}.md)`,
    );
  return {
    slug,
    file,
    meta,
    body: html.join(''),
    sections: env.sections,
    figures: [...ctx.figures.keys()],
    exercises: ctx.exercises,
    claims: env.claims,
  };
}
