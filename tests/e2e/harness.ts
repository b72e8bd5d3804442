/**
 * End-to-end harness: Debian's Chromium driven by playwright-core, one browser per test file and
 * a fresh context per test, console errors collected per page and asserted empty, screenshots for humans in
 * screenshots/ (git-ignored), and pixel counts on the WebGL canvas.
 *
 * The canvas is read from an element screenshot (the compositor's output), so the page needs no
 * `preserveDrawingBuffer`.
 */
import { existsSync, accessSync, constants as fsConstants } from 'node:fs';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  chromium,
  type Browser,
  type BrowserContext,
  type ConsoleMessage,
  type Page,
} from 'playwright-core';
import { expect } from 'vitest';
import { decodePNG, pixelStats, type PixelStats, type RGBAImage } from './png.ts';

export {
  decodePNG,
  pixelStats,
  relativeLuminance,
  type PixelStats,
  type RGBAImage,
} from './png.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    /** the built site's root URL, ending in '/'; '' when no browser was found (e2e skipped) */
    e2eBaseURL: string;
    /** the same site mounted under a sub-path (checks the relative `base`), ending in '/' */
    e2eSubpathURL: string;
    /** the directory of the built site ('' with E2E_BASE_URL or without a browser) */
    e2eDistDir: string;
  }
}

export const REPO_ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const SCREENSHOT_DIR = join(REPO_ROOT, 'screenshots');

/** The project's browser: Debian's package (`npx playwright install` cannot work here). */
export const DEFAULT_CHROMIUM = '/usr/bin/chromium';

/** Software WebGL (SwiftShader through ANGLE), no network chatter, no sandbox (CI runs as root). */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
];

/** Every test page gets the same CSS-pixel viewport at device scale 1: screenshot px = CSS px. */
export const VIEWPORT = { width: 1280, height: 800 };

/** CI=true (or any value but '', 0, false) makes a missing browser a failure instead of a skip. */
export function isCI(): boolean {
  const v = process.env.CI;
  return v !== undefined && v !== '' && !/^(0|false)$/i.test(v);
}

/** Path of an executable Chromium: $CHROMIUM_PATH if set, else /usr/bin/chromium; null if none. */
export function findChromium(): string | null {
  const candidate = process.env.CHROMIUM_PATH || DEFAULT_CHROMIUM;
  if (!existsSync(candidate)) return null;
  try {
    accessSync(candidate, fsConstants.X_OK);
  } catch {
    return null;
  }
  return candidate;
}

/** What to say when findChromium() finds nothing: a skip locally, a failure under CI. */
export function noBrowserMessage(ci = isCI()): string {
  const where = process.env.CHROMIUM_PATH || DEFAULT_CHROMIUM;
  const fix = `Install Debian's browser (apt-get install chromium) or set CHROMIUM_PATH to a Chromium binary.`;
  return ci
    ? `[e2e] No Chromium at ${where}, and CI is set: a missing browser fails the run. ${fix}`
    : `[e2e] No Chromium at ${where}: the end-to-end tests are SKIPPED. ${fix} (Under CI=true this is a failure.)`;
}

/** The options every context gets: the same viewport at device scale 1 (screenshot px = CSS px). */
const CONTEXT_OPTIONS = { viewport: VIEWPORT, deviceScaleFactor: 1 } as const;

let shared: Promise<Browser> | null = null;

/**
 * The test file's browser: launched by the first withPage() of the file, shared by its tests
 * (each gets a fresh context: its own cookies, storage, service workers and permissions), and
 * closed after the file by setup.ts's afterAll. One launch a file instead of one a test: about
 * a hundred launches fewer in a run. A browser that has died (a crash in an earlier test) is
 * launched again.
 */
export async function sharedBrowser(): Promise<Browser> {
  const current = shared ? await shared.catch(() => null) : null;
  if (current?.isConnected()) return current;
  const executablePath = findChromium();
  if (!executablePath)
    throw new Error(
      `sharedBrowser: no Chromium at ${process.env.CHROMIUM_PATH || DEFAULT_CHROMIUM}`,
    );
  shared = chromium.launch({
    executablePath,
    headless: true,
    args: CHROMIUM_ARGS,
    timeout: 60_000,
  });
  return shared;
}

/** Close the file's browser, if one was launched (setup.ts calls it after each file). */
export async function closeSharedBrowser(): Promise<void> {
  const b = shared;
  shared = null;
  if (b) await (await b.catch(() => null))?.close().catch(() => {});
}

/** A fresh context of the file's browser: nothing of an earlier test carries over. */
export async function newContext(): Promise<BrowserContext> {
  return (await sharedBrowser()).newContext(CONTEXT_OPTIONS);
}

/**
 * Console errors to tolerate. Empty on purpose: every entry needs a reason written beside it.
 * (SwiftShader's "GPU stall due to ReadPixels" and similar driver notes arrive as 'warning'.)
 */
const IGNORED_ERRORS: RegExp[] = [];

/**
 * Record console.error messages, uncaught exceptions (pageerror) and renderer crashes of a page
 * into `errors`. Attach before navigating so nothing from the first script is missed.
 */
export function collectErrors(page: Page, errors: string[] = [], label = ''): string[] {
  const tag = () => (label ? `[${label} ${page.url()}] ` : '');
  page.on('console', (msg: ConsoleMessage) => {
    if (msg.type() !== 'error') return;
    const text = msg.text();
    if (IGNORED_ERRORS.some((re) => re.test(text))) return;
    const loc = msg.location();
    const where = loc.url ? ` (${loc.url}${loc.lineNumber ? `:${loc.lineNumber}` : ''})` : '';
    errors.push(`${tag()}console.error: ${text}${where}`);
  });
  page.on('pageerror', (err: Error) => {
    errors.push(`${tag()}pageerror: ${err.stack || err.message}`);
  });
  page.on('crash', () => errors.push(`${tag()}page crashed`));
  return errors;
}

export function expectNoConsoleErrors(errors: string[], what = 'page'): void {
  expect(errors, `console errors on the ${what}:\n${errors.join('\n')}`).toEqual([]);
}

export interface PageContext {
  page: Page;
  /** console errors of every page opened through this context, so far */
  errors: string[];
  /** the test's own browser context (permissions, offline, more pages) */
  context: BrowserContext;
  /** open another page (own error collection into the same `errors`) and navigate to url */
  open(url: string): Promise<Page>;
}

export interface WithPageOptions {
  /** name of the screenshot taken when fn throws (default: from the current test's name) */
  name?: string;
  /** skip the final no-console-errors assertion (only for tests that assert errors themselves) */
  allowConsoleErrors?: boolean;
  /** save screenshots/failed-<name>.png when fn throws (default true) */
  failureScreenshot?: boolean;
}

function slug(s: string): string {
  return (
    s
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '')
      .slice(0, 80) || 'page'
  );
}

/**
 * Open `url` in a fresh context of the file's browser with error collection, run fn, then assert
 * no console errors on any page it opened. On failure a screenshot goes to
 * screenshots/failed-<test>.png. The context is closed in every case.
 */
export async function withPage(
  url: string,
  fn: (ctx: PageContext) => Promise<void>,
  opts: WithPageOptions = {},
): Promise<void> {
  const context = await newContext();
  const errors: string[] = [];
  let pages = 1;
  const open = async (target: string): Promise<Page> => {
    const p = await context.newPage();
    collectErrors(p, errors, `page ${++pages}`);
    await p.goto(target, { waitUntil: 'load', timeout: 60_000 });
    return p;
  };
  const page = await context.newPage();
  collectErrors(page, errors, 'page 1');
  try {
    await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
    await fn({ page, errors, context, open });
    // let late errors of the last action (a rejected promise, an error in the next frame) arrive
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50))));
    if (!opts.allowConsoleErrors) expectNoConsoleErrors(errors);
  } catch (e) {
    if (opts.failureScreenshot !== false) {
      const name = opts.name ?? expect.getState().currentTestName ?? 'unnamed';
      await screenshot(page, `failed-${slug(name)}`).catch(() => {});
    }
    if (errors.length && e instanceof Error && !e.message.includes('console errors on the')) {
      e.message += `\n(console errors so far:\n${errors.join('\n')})`;
    }
    throw e;
  } finally {
    await context.close().catch(() => {});
  }
}

/** Save a viewport screenshot to screenshots/<name>.png and return its path. */
export async function screenshot(page: Page, name: string): Promise<string> {
  await mkdir(SCREENSHOT_DIR, { recursive: true });
  const path = join(SCREENSHOT_DIR, `${name}.png`);
  await writeFile(path, await page.screenshot({ timeout: 30_000 }));
  return path;
}

/**
 * The canvas as the user sees it: an element screenshot (what the compositor shows, so no
 * preserveDrawingBuffer is needed), decoded to RGBA. Also saved as screenshots/<name>.png if named.
 */
export async function canvasImage(
  page: Page,
  selector = 'canvas',
  name?: string,
): Promise<RGBAImage> {
  const png = await page.locator(selector).first().screenshot({ timeout: 30_000 });
  if (name) {
    await mkdir(SCREENSHOT_DIR, { recursive: true });
    await writeFile(join(SCREENSHOT_DIR, `${name}.png`), png);
  }
  return decodePNG(png);
}

/** Pixel statistics of the canvas: how many pixels differ from its dominant (background) colour. */
export async function canvasPixelStats(
  page: Page,
  selector = 'canvas',
  tolerance = 12,
): Promise<PixelStats> {
  return pixelStats(await canvasImage(page, selector), undefined, tolerance);
}

/** Wait for the next n animation frames of the page (a frame boundary, not a sleep). */
export async function nextFrames(page: Page, n = 2): Promise<void> {
  await page.evaluate(
    (count) =>
      new Promise<void>((res) => {
        let left = count;
        const tick = () => (--left <= 0 ? res() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    n,
  );
}

/**
 * axe-core (node_modules/axe-core, injected as a script) on the page as it is now: its serious
 * and critical violations, as "rule (impact): target" lines; [] when there is none.
 */
export async function axeSerious(page: Page): Promise<string[]> {
  await page.addScriptTag({
    content: await readFile(join(REPO_ROOT, 'node_modules/axe-core/axe.min.js'), 'utf8'),
  });
  return page.evaluate(async () => {
    type AxeResult = {
      violations: { id: string; impact: string | null; nodes: { target: unknown[] }[] }[];
    };
    const axe = (
      window as unknown as { axe: { run(ctx: Document, o: object): Promise<AxeResult> } }
    ).axe;
    const r = await axe.run(document, { resultTypes: ['violations'] });
    return r.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${JSON.stringify(n.target)}`));
  });
}

/**
 * Wait until the scene's canvas keeps its size and place for `frames` animation frames in a
 * row: the panel and the plots below the scene settle the layout in the first frames after
 * the page is ready, and a projection read before that belongs to the old size.
 */
export async function waitForStableCanvas(
  page: Page,
  selector = '#stage canvas',
  frames = 4,
  timeout = 15_000,
): Promise<void> {
  await page.waitForFunction(
    ({ sel, need }) => {
      const w = window as unknown as { __stable?: { key: string; count: number } };
      const c = document.querySelector(sel);
      if (!c) return false;
      const r = c.getBoundingClientRect();
      const key = `${r.x},${r.y},${r.width},${r.height}`;
      const s = w.__stable;
      if (s && s.key === key) s.count++;
      else w.__stable = { key, count: 0 };
      return (w.__stable?.count ?? 0) >= need;
    },
    { sel: selector, need: frames },
    { timeout, polling: 'raf' },
  );
}

/**
 * A mouse drag across the scene's canvas from one point to another, each given as fractions of
 * the canvas' width and height (0..1), in `steps` moves; then two frames so its effect is drawn.
 */
export async function dragOnCanvas(
  page: Page,
  from: [number, number],
  to: [number, number],
  steps = 8,
  selector = '#stage canvas',
): Promise<void> {
  const box = (await page.locator(selector).boundingBox())!;
  await page.mouse.move(box.x + box.width * from[0], box.y + box.height * from[1]);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * to[0], box.y + box.height * to[1], { steps });
  await page.mouse.up();
  await nextFrames(page, 2);
}
