/**
 * End-to-end tests of the playground page (index.html) against its test contract, window.ik
 * (see ik-contract.ts). Each test has its own browser and profile; each asserts that no page
 * logged a console error or threw. Screenshots go to screenshots/ for humans to look at.
 *
 * Conditions are polled (waitForFunction on animation frames), never slept on, except where the
 * test is that nothing happens for a while (step mode).
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import {
  createChain,
  forwardKinematics,
  presets,
  type PresetName,
} from '../../src/solver/index.ts';
import {
  canvasImage,
  nextFrames,
  pixelStats,
  relativeLuminance,
  screenshot,
  withPage,
} from './harness.ts';
import {
  PRESETS,
  dist,
  ikState,
  toScreen,
  waitForArmOnGoal,
  waitForIk,
  waitForSettled,
  type IkWindow,
  type Vec3,
} from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

function url(query = ''): string {
  return query ? `${baseURL}?${query}` : baseURL;
}

/** End-effector position of a preset at θ, computed in Node by the solver (independent of the page). */
function fk(preset: string, theta: number[]): Vec3 {
  const make = presets[preset as PresetName] as () => { spec: Parameters<typeof createChain>[0] };
  return forwardKinematics(createChain(make().spec), theta).position as Vec3;
}

const canvas = (page: Page) => page.locator('#stage canvas');

/** Focus the canvas by pressing Tab, as a keyboard user would; fails if it is not reachable. */
async function tabToCanvas(page: Page, maxPresses = 100): Promise<number> {
  for (let i = 1; i <= maxPresses; i++) {
    await page.keyboard.press('Tab');
    const onCanvas = await page.evaluate(() => {
      const a = document.activeElement;
      return !!a && a.tagName === 'CANVAS' && !!a.closest('#stage');
    });
    if (onCanvas) return i;
  }
  throw new Error(`the #stage canvas was not reached after ${maxPresses} Tab presses`);
}

async function waitForIteration(page: Page, atLeast: number, timeout = 10_000): Promise<number> {
  await page.waitForFunction(
    (n) => (window as unknown as IkWindow).ik.diagnostics().iteration >= n,
    atLeast,
    { timeout, polling: 'raf' },
  );
  return page.evaluate(() => (window as unknown as IkWindow).ik.diagnostics().iteration);
}

describe.skipIf(!baseURL)('playground page', () => {
  it('a. loads, ik.ready resolves, the canvas shows the scene', async () => {
    await withPage(url(), async ({ page }) => {
      await waitForIk(page);
      const c = canvas(page);
      expect(await c.count(), 'one canvas inside #stage').toBe(1);
      expect(await c.getAttribute('tabindex')).toBe('0');

      const s = await ikState(page);
      expect(PRESETS).toContain(s.preset);
      expect(s.chain.n).toBe(s.theta.length);
      expect(s.theta.every(Number.isFinite)).toBe(true);
      expect(s.goal.every(Number.isFinite)).toBe(true);
      expect(['live', 'step', 'pause']).toContain(s.mode);
      const d = s.diagnostics;
      expect(['running', 'converged', 'unreachable', 'stalled', 'max-iterations']).toContain(
        d.status,
      );
      for (const k of [
        'iteration',
        'positionError',
        'trackingError',
        'dThetaNorm',
        'kappa',
        'lambda',
      ] as const) {
        expect(typeof d[k], `diagnostics().${k}`).toBe('number');
      }
      expect(Array.isArray(d.sigma)).toBe(true);
      expect(typeof d.nearSingular).toBe('boolean');
      // ik.endEffector() is the forward kinematics of ik.theta()
      expect(dist(s.endEffector, fk(s.preset, s.theta))).toBeLessThan(1e-9);

      await screenshot(page, 'playground-default');
      const img = await canvasImage(page, '#stage canvas', 'playground-default-canvas');
      const stats = pixelStats(img);
      console.log(
        `[e2e] default canvas ${img.width}×${img.height}: ${(100 * stats.fraction).toFixed(1)}% of pixels differ from the background rgb(${stats.background.join(',')})`,
      );
      expect(img.width * img.height).toBeGreaterThan(100_000);
      expect(stats.fraction, 'fraction of canvas pixels that are not background').toBeGreaterThan(
        0.01,
      );
    });
  });

  it('b. dragging the goal with the mouse moves it, and the arm follows (planar2)', async () => {
    await withPage(url('preset=planar2'), async ({ page }) => {
      await waitForIk(page);
      const s0 = await waitForSettled(page);
      expect(s0.preset).toBe('planar2');

      // A reachable target: the end effector of a nearby pose (computed in Node), in the arm's
      // plane, about a quarter of the reach (1.7) away.
      const target = fk('planar2', [s0.theta[0] + 0.35, s0.theta[1] - 0.45]);
      const goal0 = s0.goal;
      const drag = dist(target, goal0);
      expect(drag).toBeGreaterThan(0.2);

      const from = await toScreen(page, goal0);
      const to = await toScreen(page, target);
      expect(Math.hypot(to.x - from.x, to.y - from.y), 'drag length in px').toBeGreaterThan(30);
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      await page.mouse.move(from.x + (to.x - from.x) * 0.1, from.y + (to.y - from.y) * 0.1, {
        steps: 3,
      });
      await page.mouse.move(to.x, to.y, { steps: 12 });
      await nextFrames(page, 2);
      await page.mouse.up();

      // live mode: the solver resumes on the new goal by itself
      await waitForArmOnGoal(page, 1e-3);
      const s1 = await ikState(page);
      expect(dist(s1.goal, goal0), 'the goal moved').toBeGreaterThan(0.5 * drag);
      expect(dist(s1.goal, target), 'the goal is where it was dropped').toBeLessThan(0.25 * drag);
      expect(dist(s1.endEffector, s1.goal), 'end effector on the goal').toBeLessThan(1e-3);
      await screenshot(page, 'playground-drag');
    });
  });

  it('c. step mode: each n does exactly one iteration, nothing moves in between', async () => {
    await withPage(url('mode=step'), async ({ page }) => {
      await waitForIk(page);
      const s = await ikState(page);
      expect(s.mode).toBe('step');
      // give the solver work: a goal away from the arm (the end effector of another pose)
      const away = fk(
        s.preset,
        s.theta.map((t, i) => t + (i % 2 ? -0.3 : 0.4)),
      );
      await page.evaluate((g) => (window as unknown as IkWindow).ik.setGoal(g), away);
      const sGoal = await ikState(page);

      await canvas(page).focus();
      // The first press evaluates the new goal (its record may be numbered 0, like the record
      // left from before the goal changed); from there every press must add exactly one.
      await page.keyboard.press('n');
      await page.waitForFunction(
        (g) => {
          const p = (window as unknown as IkWindow).ik.diagnostics();
          return p.status !== undefined && JSON.stringify(p) !== g;
        },
        JSON.stringify(sGoal.diagnostics),
        { timeout: 10_000, polling: 'raf' },
      );
      const s0 = await ikState(page);
      let theta = s0.theta;
      for (let k = 1; k <= 3; k++) {
        await page.keyboard.press('n');
        const it = await waitForIteration(page, s0.diagnostics.iteration + k);
        expect(it, `iteration after ${k} presses of n`).toBe(s0.diagnostics.iteration + k);
        const sk = await ikState(page);
        expect(sk.theta, `θ changes in iteration ${k} (the goal is away)`).not.toEqual(theta);
        theta = sk.theta;
        await page.waitForTimeout(300); // the test is that nothing happens meanwhile
        const later = await ikState(page);
        expect(later.diagnostics.iteration, 'no iteration without a key press').toBe(
          s0.diagnostics.iteration + k,
        );
        expect(later.theta, 'θ unchanged between presses').toEqual(theta);
        expect(dist(later.goal, away), 'goal unchanged').toBeLessThan(1e-12);
      }
      await screenshot(page, 'playground-step');
    });
  });

  it('c2. ik.step() does one iteration; ik.solve() reaches a reachable goal', async () => {
    await withPage(url('mode=pause&preset=arm7'), async ({ page }) => {
      await waitForIk(page);
      const s = await ikState(page);
      expect(s.mode).toBe('pause');
      const goal = fk(
        'arm7',
        s.theta.map((t, i) => t + 0.2 * Math.sin(i + 1)),
      );
      const r = await page.evaluate((g) => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setGoal(g);
        const d1 = ik.step();
        const d2 = ik.step();
        const now = ik.diagnostics();
        const solved = ik.solve();
        return { d1, d2, now, solved, e: ik.endEffector() };
      }, goal);
      expect(r.d2.iteration, 'step() does one iteration').toBe(r.d1.iteration + 1);
      expect(r.now, 'diagnostics() is what step() returned').toEqual(r.d2);
      expect(r.solved.status).toBe('converged');
      expect(r.solved.positionError).toBeLessThan(1e-6);
      expect(dist(r.e, goal)).toBeLessThan(1e-6);
    });
  });

  it('d. stateURL() round trip: preset, θ, goal and the other parameters survive a reload', async () => {
    await withPage(url(), async ({ page, open }) => {
      await waitForIk(page);
      const preset = (await ikState(page)).preset === 'arm7' ? 'puma6' : 'arm7';
      await page.evaluate((p) => (window as unknown as IkWindow).ik.setPreset(p), preset);
      await nextFrames(page, 2);
      const n = (await ikState(page)).chain.n;
      const theta = Array.from(
        { length: n },
        (_, i) => (i % 2 ? -1 : 1) * (0.1 + 0.0123456789012345 * (i + 1)),
      );
      const goal: Vec3 = [0.3141592653589793, -0.27182818284590454, 0.5772156649015329];
      await page.evaluate(
        ({ th, g }) => {
          const ik = (window as unknown as IkWindow).ik;
          ik.setMode('pause');
          ik.setTheta(th);
          ik.setGoal(g);
        },
        { th: theta, g: goal },
      );
      await nextFrames(page, 3);
      const s1 = await ikState(page);
      expect(s1.preset).toBe(preset);
      expect(s1.mode).toBe('pause');
      // soft: report it, but go on to test the round trip with the θ the page holds
      expect
        .soft(
          dist(s1.theta, theta),
          `paused: θ is what setTheta set (set ${theta}, got ${s1.theta})`,
        )
        .toBeLessThan(1e-12);
      expect(dist(s1.goal, goal)).toBeLessThan(1e-12);

      const link = await page.evaluate(() => (window as unknown as IkWindow).ik.stateURL());
      expect(
        link.startsWith(new URL(baseURL).origin),
        `stateURL ${link} is a full URL of this site`,
      ).toBe(true);

      const page2 = await open(link);
      await waitForIk(page2);
      const s2 = await ikState(page2);
      expect(s2.preset).toBe(preset);
      expect(s2.mode).toBe('pause');
      expect(s2.theta.length).toBe(n);
      s2.theta.forEach((t, i) => expect(Math.abs(t - s1.theta[i]), `θ${i + 1}`).toBeLessThan(1e-9));
      s2.goal.forEach((g, i) => expect(Math.abs(g - s1.goal[i]), `goal[${i}]`).toBeLessThan(1e-9));
      // the reloaded page reproduces the same state, method and λ included
      const link2 = await page2.evaluate(() => (window as unknown as IkWindow).ik.stateURL());
      const params = (u: string) => Object.fromEntries(new URL(u).searchParams);
      expect(params(link2)).toEqual(params(link));
      await screenshot(page2, 'playground-roundtrip');
    });
  });

  const hostile: [string, Record<string, string>][] = [
    [
      'script in preset, NaN goal, bad θ, negative λ, unknown method, HTML in mode',
      {
        preset: '<script>window.__xss=1</script>',
        goal: 'NaN,1',
        theta: '1,2,x',
        lambda: '-5',
        method: 'evil',
        mode: '<img src=x onerror="window.__xss=2">',
      },
    ],
    [
      'prototype names, wrong arity, infinities',
      {
        preset: 'constructor',
        method: '__proto__',
        mode: 'toString',
        goal: '1,2',
        theta: '1e999,0',
        lambda: 'Infinity',
      },
    ],
  ];

  it.each(hostile)(
    'e. malformed and script-bearing URL (%s): defaults, a notice, nothing executed',
    async (_, params) => {
      const query = new URLSearchParams(params).toString();
      await withPage(url(), async ({ page, open }) => {
        await waitForIk(page);
        const defaults = await ikState(page);
        const defaultLink = new URL(
          await page.evaluate(() => (window as unknown as IkWindow).ik.stateURL()),
        );

        const bad = await open(url(query));
        await waitForIk(bad);
        const s = await ikState(bad);
        expect(s.preset, 'default preset').toBe(defaults.preset);
        expect(s.mode, 'default mode').toBe(defaults.mode);
        expect(s.theta.length).toBe(defaults.theta.length);
        expect(s.theta.every(Number.isFinite)).toBe(true);
        expect(dist(s.goal, defaults.goal), 'default goal').toBeLessThan(1e-9);
        const badLink = new URL(
          await bad.evaluate(() => (window as unknown as IkWindow).ik.stateURL()),
        );
        for (const k of ['method', 'lambda']) {
          expect(badLink.searchParams.get(k), `default ${k} in stateURL()`).toBe(
            defaultLink.searchParams.get(k),
          );
        }

        const notice = bad.locator('#notice');
        await notice.waitFor({ state: 'visible', timeout: 10_000 });
        expect(await notice.getAttribute('aria-live')).toMatch(/polite|assertive/);
        const text = (await notice.innerText()).toLowerCase();
        for (const name of Object.keys(params))
          expect(text, `#notice names “${name}”`).toContain(name);

        await nextFrames(bad, 3);
        const dom = await bad.evaluate(() => {
          const w = window as unknown as IkWindow;
          const handlers: string[] = [];
          for (const el of Array.from(document.querySelectorAll('*'))) {
            for (const a of Array.from(el.attributes))
              if (/^on/i.test(a.name)) handlers.push(`${el.tagName} ${a.name}`);
          }
          return {
            xss: typeof w.__xss,
            scriptsWithPayload: Array.from(document.scripts).filter((sc) =>
              sc.textContent?.includes('__xss'),
            ).length,
            handlers,
            imgs: Array.from(document.images, (i) => i.getAttribute('src')),
            html: document.documentElement.outerHTML,
          };
        });
        expect(dom.xss, 'window.__xss').toBe('undefined');
        expect(dom.scriptsWithPayload, '<script> from the URL in the DOM').toBe(0);
        expect(dom.handlers, 'inline event handler attributes').toEqual([]);
        expect(dom.imgs).not.toContain('x');
        expect(dom.html).not.toContain('<script>window.__xss');
        await screenshot(
          bad,
          `playground-hostile-url-${hostile.findIndex(([, p]) => p === params) + 1}`,
        );
      });
    },
  );

  it('f. keyboard only: Tab reaches the canvas, a focus ring shows, arrows move the goal', async () => {
    await withPage(url(), async ({ page }) => {
      await waitForIk(page);
      const presses = await tabToCanvas(page);
      const ring = await page.evaluate(() => {
        const c = document.activeElement as HTMLElement;
        const chain: { tag: string; outline: string; width: string; shadow: string }[] = [];
        for (let el: HTMLElement | null = c; el; el = el.parentElement) {
          const cs = getComputedStyle(el);
          chain.push({
            tag: el.tagName + (el.id ? `#${el.id}` : ''),
            outline: cs.outlineStyle,
            width: cs.outlineWidth,
            shadow: cs.boxShadow,
          });
          if (el.id === 'stage') break;
        }
        return { focusVisible: c.matches(':focus-visible'), chain };
      });
      expect(ring.focusVisible, 'canvas matches :focus-visible after Tab').toBe(true);
      const visible = ring.chain.some(
        (r) => (r.outline !== 'none' && parseFloat(r.width) > 0) || r.shadow !== 'none',
      );
      expect(
        visible,
        `a visible focus ring on the canvas or #stage: ${JSON.stringify(ring.chain)}`,
      ).toBe(true);
      console.log(`[e2e] canvas reached with ${presses} Tab presses`);
      await screenshot(page, 'playground-keyboard-focus');

      const s0 = await ikState(page);
      const p0 = await toScreen(page, s0.goal);
      for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
      await page.waitForFunction(
        (g) => {
          const p = (window as unknown as IkWindow).ik.goal().position;
          return p[0] !== g[0] || p[1] !== g[1] || p[2] !== g[2];
        },
        s0.goal,
        { timeout: 5_000 },
      );
      const s1 = await ikState(page);
      const p1 = await toScreen(page, s1.goal);
      expect(p1.x - p0.x, 'ArrowRight ×5 moves the goal right on screen (px)').toBeGreaterThan(3);
      expect(Math.abs(p1.y - p0.y), 'and not (much) up or down').toBeLessThan(0.5 * (p1.x - p0.x));

      for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowUp');
      await nextFrames(page, 1);
      const s2 = await ikState(page);
      const p2 = await toScreen(page, s2.goal);
      expect(p1.y - p2.y, 'ArrowUp moves the goal up on screen (px)').toBeGreaterThan(2);
      expect(
        await page.evaluate(() => document.activeElement?.tagName),
        'focus stays on the canvas',
      ).toBe('CANVAS');
      await screenshot(page, 'playground-keyboard');
    });
  });

  it('f2. keyboard: PageUp/PageDown move the goal along the third axis (arm7)', async () => {
    await withPage(url('preset=arm7'), async ({ page }) => {
      await waitForIk(page);
      await canvas(page).focus();
      const delta = async (key: string): Promise<number[]> => {
        const before = (await ikState(page)).goal;
        await page.keyboard.press(key);
        await nextFrames(page, 1);
        const after = (await ikState(page)).goal;
        return after.map((v, i) => v - before[i]);
      };
      const cos = (a: number[], b: number[]) =>
        (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
      const right = await delta('ArrowRight');
      const up = await delta('ArrowUp');
      const start = (await ikState(page)).goal;
      const depth = await delta('PageUp');
      for (const [name, d] of [
        ['ArrowRight', right],
        ['ArrowUp', up],
        ['PageUp', depth],
      ] as const) {
        expect(Math.hypot(...d), `${name} moves the goal`).toBeGreaterThan(0);
      }
      expect(Math.abs(cos(right, up)), 'right ⟂ up').toBeLessThan(0.2);
      expect(Math.abs(cos(depth, right)), 'PageUp ⟂ right').toBeLessThan(0.2);
      expect(Math.abs(cos(depth, up)), 'PageUp ⟂ up').toBeLessThan(0.2);
      const back = await delta('PageDown');
      expect(Math.abs(cos(back, depth) + 1), 'PageDown reverses PageUp').toBeLessThan(1e-6);
      expect(dist((await ikState(page)).goal, start)).toBeLessThan(1e-9);
    });
  });

  it('g. projector mode: a light page background', async () => {
    await withPage(url('projector'), async ({ page }) => {
      await waitForIk(page);
      const bg = await page.evaluate(() => {
        const parse = (c: string) => (c.match(/[\d.]+/g) ?? []).map(Number);
        for (const el of [document.body, document.documentElement]) {
          const v = parse(getComputedStyle(el).backgroundColor);
          if (v.length >= 3 && (v.length === 3 || v[3] > 0))
            return { from: el.tagName, rgb: v.slice(0, 3) };
        }
        return { from: 'canvas default', rgb: [255, 255, 255] };
      });
      const lum = relativeLuminance(bg.rgb[0], bg.rgb[1], bg.rgb[2]);
      const stats = pixelStats(
        await canvasImage(page, '#stage canvas', 'playground-projector-canvas'),
      );
      const [r, g, b] = stats.background;
      console.log(
        `[e2e] projector: ${bg.from} background rgb(${bg.rgb.join(',')}) luminance ${lum.toFixed(3)}; 3D view background rgb(${r},${g},${b}) luminance ${relativeLuminance(r, g, b).toFixed(3)}`,
      );
      await screenshot(page, 'playground-projector');
      expect(
        lum,
        `WCAG relative luminance of the page background rgb(${bg.rgb.join(',')})`,
      ).toBeGreaterThan(0.8);
    });
  });

  it('h. help overlay: ? opens #help, Escape closes it', async () => {
    await withPage(url(), async ({ page }) => {
      await waitForIk(page);
      await canvas(page).focus();
      const help = page.locator('#help');
      expect(await help.isVisible(), '#help hidden at first').toBe(false);
      await page.keyboard.press('?');
      await help.waitFor({ state: 'visible', timeout: 5_000 });
      await screenshot(page, 'playground-help');
      await page.keyboard.press('Escape');
      await help.waitFor({ state: 'hidden', timeout: 5_000 });
    });
  });
});
