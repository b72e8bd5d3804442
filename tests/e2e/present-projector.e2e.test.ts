/**
 * Present mode and the projector toggle (issue 10, items 1 and 2), in Chromium from the built site.
 *
 * - Present mode, by the header's button and by ?present: the panel and the plots hide, the
 *   scene's canvas fills the viewport (within a few px), the readouts over it are ≥ 28 px and read
 *   what ik.state()/ik.diagnostics() say (formatted by src/model/format.ts, as the page does), live;
 *   Esc (and the button) restore the layout.
 * - The projector toggle on the playground (it reloads, keeping the state) and on a lesson (live):
 *   remembered across a reload, and working with localStorage blocked (no console error: withPage
 *   fails the test on any).
 * - axe: no serious or critical violation in both themes (playground and a lesson); the status
 *   line's WCAG contrast ≥ 4.5 in projector mode; chart text ≥ 16 px in projector mode; the
 *   header one line, unclipped, at 1024×768.
 *
 * Screenshots: screenshots/present-mode.png, present-mode-projector.png,
 * projector-1024x768.png, projector-1366x768.png, lesson-projector-1024x768.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { formatNumber } from '../../src/model/format.ts';
import { axeSerious, nextFrames, screenshot, waitForStableCanvas, withPage } from './harness.ts';
import { type IkWindow, waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const url = (query = '') => (query ? `${baseURL}?${query}` : baseURL);
const LESSON = 'lessons/08-damped-least-squares.html';
const lessonURL = (query = '') => `${baseURL}${LESSON}${query ? `?${query}` : ''}`;

/** The panel's formatter of these numbers (diagnostics.ts, present.ts). */
const f = (x: number) => formatNumber(x, { digits: 4 });

/** Make localStorage's getter throw, as a browser that blocks storage for the site does. */
const BLOCK_STORAGE = `Object.defineProperty(window, 'localStorage', { configurable: true, get() { throw new DOMException('The operation is insecure.', 'SecurityError'); } });`;

/** Record the font of every non-empty fillText on a 2D canvas (window.__fonts: [font, text]). */
const RECORD_FONTS = `(() => {
  window.__fonts = [];
  const orig = CanvasRenderingContext2D.prototype.fillText;
  CanvasRenderingContext2D.prototype.fillText = function (t, ...rest) {
    if (String(t).trim()) window.__fonts.push([this.font, String(t)]);
    return orig.call(this, t, ...rest);
  };
})();`;

async function fontSizes(page: Page): Promise<{ min: number; count: number; smallest: string[] }> {
  const fonts = await page.evaluate(
    () => (window as unknown as { __fonts: [string, string][] }).__fonts,
  );
  const sized = fonts.map(([font, text]) => ({
    px: Number(/([\d.]+)px/.exec(font)?.[1] ?? NaN),
    font,
    text,
  }));
  const min = Math.min(...sized.map((s) => s.px));
  return {
    min,
    count: sized.length,
    smallest: sized
      .filter((s) => s.px === min)
      .slice(0, 5)
      .map((s) => `${s.font}: ${s.text}`),
  };
}

interface Readouts {
  kappa: string;
  err: string;
  dtheta: string;
  status: string;
  statusCode: string;
  sizes: number[];
  visible: boolean;
}

/** The readouts and the model's numbers, read in one evaluate (between frames). */
async function readoutsAndModel(page: Page) {
  return page.evaluate(() => {
    const ik = (window as unknown as IkWindow).ik;
    const box = document.getElementById('present-readouts')!;
    const v = (k: string) => box.querySelector<HTMLElement>(`dd[data-key="${k}"]`)!;
    const r = box.getBoundingClientRect();
    const readouts: Readouts = {
      kappa: v('kappa').textContent!,
      err: v('err').textContent!,
      dtheta: v('dtheta').textContent!,
      status: v('status').textContent!,
      statusCode: v('status').dataset.status ?? '',
      sizes: [...box.querySelectorAll('dt, dd')].map((e) =>
        parseFloat(getComputedStyle(e).fontSize),
      ),
      visible: !box.hidden && r.width > 0 && r.height > 0,
    };
    const s = ik.state() as unknown as {
      version: number;
      record: { kappa: number; positionError: number; dThetaNorm: number; status: string };
    };
    return {
      readouts,
      state: s,
      diagnostics: JSON.parse(JSON.stringify(ik.diagnostics())) as {
        kappa: number;
        positionError: number;
        dThetaNorm: number;
        status: string;
      },
    };
  });
}

function expectReadoutsTrue(x: Awaited<ReturnType<typeof readoutsAndModel>>): void {
  const { readouts: r, state: s, diagnostics: d } = x;
  expect(r.visible, 'the readouts are shown').toBe(true);
  expect(
    Math.min(...r.sizes),
    `readout font sizes ${r.sizes.join(', ')} px`,
  ).toBeGreaterThanOrEqual(28);
  expect(r.kappa).toBe(f(s.record.kappa));
  expect(r.kappa).toBe(f(d.kappa));
  expect(r.err).toBe(f(s.record.positionError));
  expect(r.err).toBe(f(d.positionError));
  expect(r.dtheta).toBe(f(d.dThetaNorm));
  expect(r.dtheta).toBe(f(s.record.dThetaNorm));
  expect(r.statusCode).toBe(d.status);
  expect(r.statusCode).toBe(s.record.status);
}

/** Layout of the page's parts: the canvas's box, the viewport, whether the panel and plots show. */
async function layout(page: Page) {
  return page.evaluate(() => {
    const shown = (id: string) => {
      const e = document.getElementById(id)!;
      const r = e.getBoundingClientRect();
      return getComputedStyle(e).display !== 'none' && r.width > 0 && r.height > 0;
    };
    const c = document.querySelector('#stage canvas')!.getBoundingClientRect();
    return {
      canvas: { x: c.x, y: c.y, width: c.width, height: c.height },
      viewport: { width: innerWidth, height: innerHeight },
      panel: shown('panel'),
      below: shown('below'),
      present: document.body.classList.contains('present'),
      button: {
        pressed: document.getElementById('btn-present')!.getAttribute('aria-pressed'),
        text: document.getElementById('btn-present')!.textContent,
      },
    };
  });
}

function expectFills(l: Awaited<ReturnType<typeof layout>>, tol = 3): void {
  expect(Math.abs(l.canvas.x), `canvas at x=${l.canvas.x}`).toBeLessThanOrEqual(tol);
  expect(Math.abs(l.canvas.y), `canvas at y=${l.canvas.y}`).toBeLessThanOrEqual(tol);
  expect(
    Math.abs(l.canvas.width - l.viewport.width),
    `canvas ${l.canvas.width} wide in ${l.viewport.width}`,
  ).toBeLessThanOrEqual(tol);
  expect(
    Math.abs(l.canvas.height - l.viewport.height),
    `canvas ${l.canvas.height} high in ${l.viewport.height}`,
  ).toBeLessThanOrEqual(tol);
}

/** WCAG contrast of an element's text against what is behind it (ancestors' backgrounds composited). */
async function contrastOf(
  page: Page,
  selector: string,
): Promise<{ ratio: number; fg: string; bg: string }> {
  return page.evaluate((sel) => {
    // rgb()/rgba() (0–255), or color(srgb r g b / a) (0–1), as Chromium writes them
    const parse = (c: string) => {
      const v = (c.match(/[\d.]+/g) ?? []).map(Number);
      const rgb = c.startsWith('color(') ? v.slice(0, 3).map((x) => x * 255) : v.slice(0, 3);
      return [...rgb, v.length > 3 ? v[3] : 1];
    };
    const el = document.querySelector(sel)!;
    const layers: number[][] = [];
    for (let e: Element | null = el; e; e = e.parentElement) {
      const b = parse(getComputedStyle(e).backgroundColor);
      if (b[3] > 0) {
        layers.push(b);
        if (b[3] >= 1) break;
      }
    }
    let bg = [255, 255, 255];
    for (const l of layers.reverse()) bg = bg.map((x, i) => l[i] * l[3] + x * (1 - l[3]));
    const fgc = parse(getComputedStyle(el).color);
    const fg = fgc.slice(0, 3).map((x, i) => x * fgc[3] + bg[i] * (1 - fgc[3]));
    const lum = (c: number[]) => {
      const [r, g, b] = c.map((v) => {
        const s = v / 255;
        return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
      });
      return 0.2126 * r + 0.7152 * g + 0.0722 * b;
    };
    const a = lum(fg),
      b = lum(bg);
    return {
      ratio: (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05),
      fg: `rgb(${fg.map(Math.round).join(',')})`,
      bg: `rgb(${bg.map(Math.round).join(',')})`,
    };
  }, selector);
}

/** The header in one line and unclipped: every control's top in one band, inside the header and the viewport. */
async function headerFits(page: Page, header: string) {
  return page.evaluate((sel) => {
    const h = document.querySelector<HTMLElement>(sel)!;
    const hr = h.getBoundingClientRect();
    const items = [
      ...h.querySelectorAll<HTMLElement>('h1, a, button, summary, .teacher-badge'),
    ].filter((e) => e.checkVisibility() && !e.closest('ol'));
    const rs = items.map((e) => ({
      name: (e.textContent ?? '').trim().slice(0, 20),
      r: e.getBoundingClientRect(),
    }));
    const buttons = rs.filter((x) => x.r.height > 0);
    return {
      height: hr.height,
      width: hr.width,
      scrollWidth: h.scrollWidth,
      clientWidth: h.clientWidth,
      viewport: innerWidth,
      tops: buttons.map((x) => Math.round(x.r.top)),
      bottoms: buttons.map((x) => Math.round(x.r.bottom)),
      rightmost: Math.max(...buttons.map((x) => x.r.right)),
      leftmost: Math.min(...buttons.map((x) => x.r.left)),
      names: buttons.map((x) => x.name),
    };
  }, header);
}

function expectOneLine(x: Awaited<ReturnType<typeof headerFits>>, what: string): void {
  const spread = Math.max(...x.tops) - Math.min(...x.tops);
  // one row: no control starts below another's bottom
  expect(
    Math.min(...x.bottoms) > Math.max(...x.tops),
    `${what}: controls in one row (tops ${x.tops.join(',')}; ${x.names.join(' | ')})`,
  ).toBe(true);
  expect(spread, `${what}: tops spread`).toBeLessThan(20);
  expect(x.scrollWidth, `${what}: nothing overflows the header`).toBeLessThanOrEqual(x.clientWidth);
  expect(x.rightmost, `${what}: the last control inside the viewport`).toBeLessThanOrEqual(
    x.viewport,
  );
  expect(x.leftmost).toBeGreaterThanOrEqual(0);
}

describe.skipIf(!baseURL)('present mode', () => {
  it('the Present button: the panel and plots hide, the scene fills the window, live readouts ≥ 28 px equal the model; Esc restores', async () => {
    await withPage(url('preset=planar3'), async ({ page }) => {
      await waitForIk(page);
      await page.waitForFunction(() => !!document.getElementById('stats')?.textContent, null, {
        polling: 'raf',
      });
      await waitForStableCanvas(page);
      const before = await layout(page);
      expect(before.panel && before.below && !before.present).toBe(true);
      const btn = page.locator('#btn-present');
      expect(await btn.evaluate((e) => e.tagName)).toBe('BUTTON');
      expect(await btn.getAttribute('aria-pressed')).toBe('false');
      // a few iterations by hand, so that the last step is there and the numbers hold still
      await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setMode('step');
        ik.setGoal([1.2, 1.1, 0]);
        ik.step();
        ik.step();
      });
      await btn.click();
      // present mode's code loads on this first press (ON_DEMAND 'present'), then it turns on
      await page.waitForSelector('#btn-present[aria-pressed="true"]', { timeout: 20_000 });
      await waitForStableCanvas(page);
      const during = await layout(page);
      expect(during.present).toBe(true);
      expect(during.panel, 'panel hidden').toBe(false);
      expect(during.below, 'plots hidden').toBe(false);
      expect(during.button).toEqual({ pressed: 'true', text: 'Leave present' });
      expectFills(during);
      // the renderer follows the stage (ResizeObserver): its drawing buffer is the canvas's size
      const buffer = await page.evaluate(() => {
        const c = document.querySelector<HTMLCanvasElement>('#stage canvas')!;
        return { w: c.width / devicePixelRatio, h: c.height / devicePixelRatio };
      });
      expect(Math.abs(buffer.w - during.canvas.width)).toBeLessThanOrEqual(2);
      expect(Math.abs(buffer.h - during.canvas.height)).toBeLessThanOrEqual(2);
      // a labelled region, found by its role and name
      expect(await page.getByRole('region', { name: /present mode/i }).count()).toBe(1);
      await nextFrames(page, 3);
      const first = await readoutsAndModel(page);
      expectReadoutsTrue(first);
      expect(first.readouts.dtheta).not.toBe('—');
      // live: another step, and the readouts follow
      await page.evaluate(() => {
        (window as unknown as IkWindow).ik.step();
      });
      await nextFrames(page, 3);
      const second = await readoutsAndModel(page);
      expectReadoutsTrue(second);
      expect(second.state.version).not.toBe(first.state.version);
      expect(second.readouts.err).not.toBe(first.readouts.err);
      console.log(
        `[e2e] present: canvas ${during.canvas.width}×${during.canvas.height} in ${during.viewport.width}×${during.viewport.height}; readout fonts ${[...new Set(second.readouts.sizes)].join('/')} px; κ ${second.readouts.kappa}, ‖G − E‖ ${second.readouts.err}, ‖dΘ‖ ${second.readouts.dtheta}, ${second.readouts.status}`,
      );
      await screenshot(page, 'present-mode');
      expect(await axeSerious(page), 'axe in present mode').toEqual([]);
      // Esc leaves and restores the layout
      await page.keyboard.press('Escape');
      await waitForStableCanvas(page);
      const after = await layout(page);
      expect(after.present).toBe(false);
      expect(after.panel && after.below).toBe(true);
      expect(after.button).toEqual({ pressed: 'false', text: 'Present' });
      for (const k of ['x', 'y', 'width', 'height'] as const)
        expect(
          Math.abs(after.canvas[k] - before.canvas[k]),
          `canvas ${k} restored`,
        ).toBeLessThanOrEqual(2);
      expect(await page.locator('#present-readouts').isHidden()).toBe(true);
      // and the button enters and leaves too
      await btn.click();
      await waitForStableCanvas(page);
      expect((await layout(page)).present).toBe(true);
      await page.locator('#btn-present').click();
      await waitForStableCanvas(page);
      expect((await layout(page)).panel).toBe(true);
    });
  });

  it('?present opens in present mode (live readouts true for the state shown); Esc restores and drops it from the URL', async () => {
    await withPage(url('present&preset=arm7&projector'), async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      const l = await layout(page);
      expect(l.present && !l.panel && !l.below).toBe(true);
      expect(l.button.pressed).toBe('true');
      expectFills(l);
      // live mode: the frame loop steps and draws; read between frames
      await page.waitForFunction(
        () => (window as unknown as IkWindow).ik.diagnostics().iteration > 0,
        null,
        { polling: 'raf' },
      );
      await nextFrames(page, 2);
      expectReadoutsTrue(await readoutsAndModel(page));
      expect(
        (await contrastOf(page, '#present-readouts dd[data-key="status"]')).ratio,
      ).toBeGreaterThanOrEqual(4.5);
      await screenshot(page, 'present-mode-projector');
      await page.keyboard.press('Escape');
      await waitForStableCanvas(page);
      const after = await layout(page);
      expect(after.present || !after.panel).toBe(false);
      expect(await page.evaluate(() => new URLSearchParams(location.search).has('present'))).toBe(
        false,
      );
    });
  });
});

describe.skipIf(!baseURL)('projector mode', () => {
  it('the playground toggle: a reload with the state kept; remembered across a reload; toggles back', async () => {
    await withPage(url('preset=planar2'), async ({ page }) => {
      await waitForIk(page);
      const toggle = page.locator('#btn-projector');
      expect(await toggle.getAttribute('aria-pressed')).toBe('false');
      expect(await toggle.getAttribute('title')).toMatch(/reloads/);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setMode('pause');
        ik.setTheta([0.4, -0.7]);
        ik.setGoal([0.9, 0.8, 0]);
      });
      const theta = await page.evaluate(() =>
        Array.from((window as unknown as IkWindow).ik.theta()),
      );
      await Promise.all([page.waitForEvent('load'), toggle.click()]);
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(await page.locator('#btn-projector').getAttribute('aria-pressed')).toBe('true');
      expect(await page.evaluate(() => localStorage.getItem('ik-projector'))).toBe('1');
      const kept = await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        return {
          theta: Array.from(ik.theta()),
          goal: Array.from(ik.goal().position),
          mode: ik.mode,
        };
      });
      expect(kept.mode).toBe('pause');
      kept.theta.forEach((t, i) => expect(t).toBeCloseTo(theta[i], 9));
      expect(kept.goal[0]).toBeCloseTo(0.9, 9);
      // remembered: a plain address opens in projector mode
      await page.goto(url(), { waitUntil: 'load' });
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      // ?projector=0 overrides it for that page
      await page.goto(url('projector=0'), { waitUntil: 'load' });
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      // back off with the toggle, and that is remembered too
      await page.goto(url(), { waitUntil: 'load' });
      await waitForIk(page);
      await Promise.all([page.waitForEvent('load'), page.locator('#btn-projector').click()]);
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      await page.reload({ waitUntil: 'load' });
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      expect(await page.locator('#btn-projector').getAttribute('aria-pressed')).toBe('false');
    });
  });

  it('the playground toggle with localStorage blocked: it still switches (the link carries it), no console error', async () => {
    await withPage(url(), async ({ page }) => {
      await page.addInitScript(BLOCK_STORAGE);
      await page.reload({ waitUntil: 'load' });
      await waitForIk(page);
      await Promise.all([page.waitForEvent('load'), page.locator('#btn-projector').click()]);
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      await Promise.all([page.waitForEvent('load'), page.locator('#btn-projector').click()]);
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
    });
  });

  it('a lesson’s toggle: applies live (no reload), plots redraw with text ≥ 16 px, remembered across a reload', async () => {
    await withPage(lessonURL(), async ({ page }) => {
      await page.addInitScript(RECORD_FONTS);
      await page.reload({ waitUntil: 'load' });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<boolean> } }).lesson.ready,
      );
      const toggle = page.locator('.site-header #btn-projector');
      expect(await toggle.count()).toBe(1);
      expect(await toggle.getAttribute('aria-pressed')).toBe('false');
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      await page.evaluate(() => {
        const w = window as unknown as { __sameDocument: boolean; __fonts: unknown[] };
        w.__sameDocument = true;
        // forget the texts drawn so far at the click itself (a capture listener on the document
        // runs before the toggle's own): a plot drawn between a reset here and the click, as a
        // figure still iterating draws under load, was counted at the small size (CI, once)
        document.addEventListener('click', () => (w.__fonts = []), { capture: true, once: true });
      });
      await toggle.click();
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(await toggle.getAttribute('aria-pressed')).toBe('true');
      expect(
        await page.evaluate(
          () => (window as unknown as { __sameDocument?: boolean }).__sameDocument,
        ),
        'no reload',
      ).toBe(true);
      await page.waitForFunction(
        () => (window as unknown as { __fonts: unknown[] }).__fonts.length > 0,
        null,
        { polling: 'raf' },
      );
      await nextFrames(page, 4);
      const fonts = await fontSizes(page);
      console.log(
        `[e2e] lesson plots in projector mode: ${fonts.count} texts, smallest ${fonts.min} px`,
      );
      expect(fonts.min, fonts.smallest.join('\n')).toBeGreaterThanOrEqual(16);
      expect(await page.evaluate(() => localStorage.getItem('ik-projector'))).toBe('1');
      await page.reload({ waitUntil: 'load' });
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(await page.locator('#btn-projector').getAttribute('aria-pressed')).toBe('true');
      // the lesson index has the toggle as well, and knows the choice
      await page.goto(`${baseURL}lessons/index.html`, { waitUntil: 'load' });
      expect(await page.locator('.site-header #btn-projector').getAttribute('aria-pressed')).toBe(
        'true',
      );
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      // the choice is the playground's too
      await page.goto(url(), { waitUntil: 'load' });
      await waitForIk(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
    });
  });

  it('a lesson’s toggle with localStorage blocked: it switches for the page, no console error', async () => {
    await withPage(lessonURL(), async ({ page }) => {
      await page.addInitScript(BLOCK_STORAGE);
      await page.reload({ waitUntil: 'load' });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<boolean> } }).lesson.ready,
      );
      await page.locator('#btn-projector').click();
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      await page.locator('#btn-projector').click();
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(false);
      await nextFrames(page, 4);
    });
  });

  it('axe: no serious or critical violation on the playground and a lesson, in both themes', async () => {
    await withPage(url(), async ({ page }) => {
      await waitForIk(page);
      expect(await axeSerious(page), 'playground, dark').toEqual([]);
      await page.goto(url('projector'), { waitUntil: 'load' });
      await waitForIk(page);
      await nextFrames(page, 4);
      expect(await axeSerious(page), 'playground, projector').toEqual([]);
      await page.goto(lessonURL(), { waitUntil: 'load' });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<boolean> } }).lesson.ready,
      );
      expect(await axeSerious(page), 'lesson').toEqual([]);
      await page.goto(lessonURL('projector'), { waitUntil: 'load' });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<boolean> } }).lesson.ready,
      );
      expect(await axeSerious(page), 'lesson, projector').toEqual([]);
    });
  });

  it('projector mode: the status line ≥ 4.5:1 in every status shown, chart text ≥ 16 px, the header one line at 1024×768 and 1366×768', async () => {
    await withPage(url('preset=planar3'), async ({ page }) => {
      await page.addInitScript(RECORD_FONTS);
      await page.setViewportSize({ width: 1024, height: 768 });
      await page.goto(url('preset=planar3&projector'), { waitUntil: 'load' });
      await waitForIk(page);
      const ratios: string[] = [];
      const check = async (status: string) => {
        await page.waitForFunction(
          (st) => document.querySelector<HTMLElement>('#status')?.dataset.status === st,
          status,
          { polling: 'raf', timeout: 20_000 },
        );
        const c = await contrastOf(page, '#status');
        ratios.push(`${status} ${c.fg} on ${c.bg}: ${c.ratio.toFixed(2)}`);
        expect(c.ratio, `${status}: ${c.fg} on ${c.bg}`).toBeGreaterThanOrEqual(4.5);
      };
      // reachable: converged; far out: unreachable (the amber of 'unreachable' and 'stalled')
      await page.evaluate(() => {
        (window as unknown as IkWindow).ik.setGoal([0.8, 0.9, 0]);
      });
      await check('converged');
      await page.evaluate(() => {
        (window as unknown as IkWindow).ik.setGoal([30, 0, 0]);
      });
      await check('unreachable');
      // 'stalled' has the same rule as 'unreachable': the computed colour is the same
      const stalled = await page.evaluate(() => {
        const s = document.querySelector<HTMLElement>('#status')!;
        const was = s.dataset.status!;
        const a = getComputedStyle(s).color;
        s.dataset.status = 'stalled';
        const b = getComputedStyle(s).color;
        s.dataset.status = was;
        return { a, b };
      });
      expect(stalled.b).toBe(stalled.a);
      await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setMode('step');
        ik.setGoal([0.2, 1.4, 0]);
        ik.step();
      });
      await check('running');
      console.log(`[e2e] projector status contrast: ${ratios.join('; ')}`);
      // the charts' text (the filter-factor plot, the strip charts)
      await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setMode('live');
      });
      await nextFrames(page, 30);
      const fonts = await fontSizes(page);
      console.log(
        `[e2e] playground charts in projector mode: ${fonts.count} texts, smallest ${fonts.min} px`,
      );
      expect(fonts.count).toBeGreaterThan(0);
      expect(fonts.min, fonts.smallest.join('\n')).toBeGreaterThanOrEqual(16);
      const legend = await page.evaluate(() =>
        Math.min(
          ...[
            ...document.querySelectorAll('.charts .strip-legend, .charts .strip-title, #below h3'),
          ].map((e) => parseFloat(getComputedStyle(e).fontSize)),
        ),
      );
      expect(legend, 'chart titles and legends').toBeGreaterThanOrEqual(16);
      // the header at 1024×768, then 1366×768
      await waitForStableCanvas(page);
      const h1024 = await headerFits(page, 'header.bar');
      console.log(
        `[e2e] header at 1024: ${h1024.height.toFixed(0)} px high, ${h1024.names.join(' | ')}, rightmost ${h1024.rightmost.toFixed(0)}`,
      );
      await screenshot(page, 'projector-1024x768');
      expectOneLine(h1024, 'playground header at 1024');
      await page.setViewportSize({ width: 1366, height: 768 });
      await waitForStableCanvas(page);
      const h1366 = await headerFits(page, 'header.bar');
      await screenshot(page, 'projector-1366x768');
      expectOneLine(h1366, 'playground header at 1366');
      // the lesson's header too
      await page.setViewportSize({ width: 1024, height: 768 });
      await page.goto(lessonURL('projector'), { waitUntil: 'load' });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<boolean> } }).lesson.ready,
      );
      const lh = await headerFits(page, '.site-header');
      await screenshot(page, 'lesson-projector-1024x768');
      expectOneLine(lh, 'lesson header at 1024');
    });
  });
});
