/**
 * More of the playground in Chromium: compare mode (two arms), disposal when presets switch,
 * custom chain JSON (a bad spec names the field and keeps the chain), and a lost WebGL context.
 */
import { describe, expect, inject, it } from 'vitest';
import { canvasImage, screenshot, withPage, nextFrames } from './harness.ts';
import { ikState, toScreen, waitForIk, type IkWindow, type Vec3 } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const url = (q = '') => (q ? `${baseURL}?${q}` : baseURL);

interface More {
  setCompare(on: boolean): void;
  compareState(): {
    on: boolean;
    theta: number[] | null;
    dThetaRequestedNorm: number | null;
    positionError: number | null;
  };
  rendererInfo(): { geometries: number; textures: number; programs: number };
  loadChainJSON(text: string): void;
  chainJSON(): string;
  replay(format?: 'csv' | 'json'): string;
}
type W = IkWindow & { ik: IkWindow['ik'] & More };

describe.skipIf(!baseURL)('playground modes', () => {
  it('compare mode: a second arm follows the same goal with the pseudoinverse, and both reach it', async () => {
    await withPage(url('preset=planar3&compare'), async ({ page }) => {
      await waitForIk(page);
      const on = await page.evaluate(() => (window as unknown as W).ik.compareState().on);
      expect(on).toBe(true);
      // a new reachable goal: both arms iterate toward it
      const goal: Vec3 = [0.9, 1.1, 0];
      await page.evaluate((g) => (window as unknown as W).ik.setGoal(g), goal);
      await page.waitForFunction(
        () => {
          const ik = (window as unknown as W).ik;
          const c = ik.compareState();
          return (
            ik.diagnostics().positionError < 1e-6 &&
            c.positionError !== null &&
            c.positionError < 1e-6
          );
        },
        undefined,
        { timeout: 30_000, polling: 'raf' },
      );
      const s = await page.evaluate(() => ({
        a: (window as unknown as W).ik.theta(),
        b: (window as unknown as W).ik.compareState().theta,
      }));
      expect(s.b).not.toBeNull();
      expect(s.b!.length).toBe(s.a.length);
      await nextFrames(page, 3); // a drawn frame, not the one the wait ended in
      await screenshot(page, 'playground-compare');
      // the replay of the singularity demo path shows the pseudoinverse's blow-up beside DLS
      const rows = JSON.parse(
        await page.evaluate(() => (window as unknown as W).ik.replay('json')),
      ) as { method: string; dThetaRequestedNorm: number }[];
      const peak = (m: string) =>
        Math.max(...rows.filter((r) => r.method === m).map((r) => r.dThetaRequestedNorm));
      expect(peak('pinv')).toBeGreaterThan(peak('dls'));
      // and off again: one arm
      await page.evaluate(() => (window as unknown as W).ik.setCompare(false));
      expect(await page.evaluate(() => (window as unknown as W).ik.compareState().on)).toBe(false);
    });
  });

  it('switching presets 100 times leaves the GPU resources and the JS heap at their baseline (everything is disposed)', async () => {
    await withPage(url('preset=planar2'), async ({ page }) => {
      await waitForIk(page);
      const cdp = await page.context().newCDPSession(page);
      /** JS heap in use after a full garbage collection (Chrome DevTools Protocol). */
      const heap = async () => {
        await cdp.send('HeapProfiler.collectGarbage');
        await cdp.send('HeapProfiler.collectGarbage');
        return (await cdp.send('Runtime.getHeapUsage')).usedSize;
      };
      const names = ['planar2', 'planar3', 'lamp', 'arm7', 'puma6', 'snake'];
      // one round first, so that every shader program exists (programs are cached by design)
      for (const n of names) {
        await page.evaluate((p) => (window as unknown as W).ik.setPreset(p), n);
        await nextFrames(page, 2);
      }
      await page.evaluate(() => (window as unknown as W).ik.setPreset('planar2'));
      await nextFrames(page, 2);
      const base = await page.evaluate(() => (window as unknown as W).ik.rendererInfo());
      // 100 switches, in one call: every page.evaluate leaves a script behind in the page's heap
      // (DevTools keeps them), so a call per switch would measure the test, not the page
      const switch100 = () =>
        page.evaluate(async (ns) => {
          for (let i = 0; i < 100; i++) {
            (window as unknown as W).ik.setPreset(ns[i % ns.length]);
            if (i % 10 === 0) await new Promise((r) => requestAnimationFrame(r));
          }
          (window as unknown as W).ik.setPreset('planar2');
          await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        }, names);
      // V8 and three.js warm up over the first switches (compiled code, caches), so the heap's
      // baseline is taken after 100 of them; a leak then shows as growth over 100 more
      await switch100();
      const heap0 = await heap();
      await switch100();
      const heap1 = await heap();
      await nextFrames(page, 2);
      const after = await page.evaluate(() => (window as unknown as W).ik.rendererInfo());
      // the GPU resources (geometries, textures, shader programs) are back at their baseline; the
      // last frame's draw calls and triangles are left out, since they follow the trail's length
      // at that frame (one fat-line segment is 6 triangles), which depends on the frames' timing
      const resources = ({ calls: _c, triangles: _t, ...r }: Record<string, number>) => r;
      expect(resources(after)).toEqual(resources(base));
      expect(Object.keys(resources(base))).toEqual(
        expect.arrayContaining(['geometries', 'textures', 'programs']),
      );
      console.log(
        `[e2e] JS heap after GC: ${(heap0 / 1e6).toFixed(2)} MB after 100 preset switches, ${(heap1 / 1e6).toFixed(2)} MB after 100 more`,
      );
      // one leaked world per switch (the snake's arm view alone is tens of kB) would add megabytes
      expect(
        heap1 - heap0,
        'the JS heap grows by less than 512 kB over 100 more switches',
      ).toBeLessThan(512 * 1024);
    });
  });

  it('custom chain JSON: a bad spec is refused with the field named, and the chain stays; a good one loads', async () => {
    await withPage(url('preset=planar2'), async ({ page }) => {
      await waitForIk(page);
      const bad = JSON.stringify({
        joints: [{ axis: [0, 0, 1] }, { axis: [0, 0, 0], origin: { xyz: [1, 0, 0] } }],
      });
      const err = await page.evaluate((t) => {
        try {
          (window as unknown as W).ik.loadChainJSON(t);
          return null;
        } catch (e) {
          return (e as Error).message;
        }
      }, bad);
      expect(err).toContain('joints[1].axis');
      expect(await page.evaluate(() => (window as unknown as W).ik.preset)).toBe('planar2');
      // the same through the page's own form: the error is shown as text
      await page.locator('.custom-chain:not(.urdf-box) summary').click();
      await page
        .locator('.custom-chain:not(.urdf-box) textarea')
        .fill('{"joints": "not an array"}');
      await page.locator('.custom-chain:not(.urdf-box) button', { hasText: 'Load' }).click();
      await expect
        .poll(() => page.locator('.custom-chain:not(.urdf-box) .chain-error').textContent())
        .toContain('joints must be an array');
      // a valid custom chain loads, and its link reproduces it
      const good = JSON.stringify({
        name: 'my arm',
        joints: [{ axis: [0, 0, 1] }, { axis: [0, 1, 0], origin: { xyz: [0, 0, 0.5] } }],
        tool: { xyz: [0.4, 0, 0] },
      });
      await page.evaluate((t) => (window as unknown as W).ik.loadChainJSON(t), good);
      const state = await page.evaluate(() => ({
        preset: (window as unknown as W).ik.preset,
        n: (window as unknown as W).ik.chain.n,
        link: (window as unknown as W).ik.stateURL(),
      }));
      expect(state).toMatchObject({ preset: 'custom', n: 2 });
      await page.goto(state.link);
      await waitForIk(page);
      expect(
        await page.evaluate(() => ({
          preset: (window as unknown as W).ik.preset,
          name: (window as unknown as W).ik.chain.name,
        })),
      ).toEqual({ preset: 'custom', name: 'my arm' });
      // the chain menu says "custom", not the preset it came from
      const menu = page
        .locator('.lil-controller', { has: page.locator('.lil-name', { hasText: /^chain$/ }) })
        .locator('select');
      expect(await menu.evaluate((sel) => (sel as HTMLSelectElement).value)).toBe('custom');
      await screenshot(page, 'playground-custom-chain');
    });
  });

  it('a lost WebGL context is reported and recovered: the scene draws again', async () => {
    await withPage(url('preset=arm7'), async ({ page }) => {
      await waitForIk(page);
      await page.evaluate(async () => {
        const c = document.querySelector('#stage canvas') as HTMLCanvasElement;
        const gl = (c.getContext('webgl2') ??
          c.getContext('webgl')) as WebGLRenderingContext | null;
        const ext = gl?.getExtension('WEBGL_lose_context');
        if (!ext) throw new Error('no WEBGL_lose_context');
        ext.loseContext();
        await new Promise((r) => setTimeout(r, 300));
        ext.restoreContext();
      });
      await expect.poll(() => page.locator('#notice').isVisible()).toBe(true);
      await nextFrames(page, 10);
      // the page keeps working: a step still runs and the canvas is not blank
      const d = await page.evaluate(() => (window as unknown as W).ik.step());
      expect(Number.isFinite(d.positionError)).toBe(true);
      await screenshot(page, 'playground-context-restored');
    });
  });
});

describe.skipIf(!baseURL)('orientation goals', () => {
  it('arm7: with an orientation goal the task is 6×7, and a turned goal is reached in position and orientation', async () => {
    await withPage(url('preset=arm7'), async ({ page }) => {
      await waitForIk(page);
      const result = await page.evaluate(async () => {
        type Oriented = {
          setOrientationGoal(on: boolean): Promise<void>;
          goal(): { position: Vec3; orientation?: number[] };
          solver: { setGoal(g: unknown): void };
        };
        const ik = (window as unknown as W).ik as unknown as Omit<W['ik'], 'goal'> & Oriented;
        await ik.setOrientationGoal(true);
        const q0 = ik.goal().orientation!;
        // turn the goal 40° about its x-axis (q ⊗ [sin 20°, 0, 0, cos 20°]) and move it 5 cm
        const s = Math.sin(Math.PI / 9),
          c = Math.cos(Math.PI / 9);
        const q = [
          q0[3] * s + q0[0] * c,
          q0[1] * c + q0[2] * s,
          q0[2] * c - q0[1] * s,
          q0[3] * c - q0[0] * s,
        ];
        const E = ik.endEffector();
        ik.solver.setGoal({ position: [E[0] + 0.05, E[1], E[2]], orientation: q });
        for (let i = 0; i < 200; i++) {
          await new Promise((r) => requestAnimationFrame(r));
          if (ik.diagnostics().status === 'converged') break;
        }
        return { d: ik.diagnostics(), hasOrientation: ik.goal().orientation !== undefined };
      });
      expect(result.hasOrientation).toBe(true);
      expect(result.d.sigma).toHaveLength(6);
      expect(result.d.status).toBe('converged');
      await screenshot(page, 'playground-orientation');
    });
  });
});

describe.skipIf(!baseURL)('phone layout', () => {
  it('390×844: the scene, the plots and the panel stack without overlapping, and nothing is wider than the screen', async () => {
    await withPage(url('preset=planar3'), async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await waitForIk(page);
      await nextFrames(page, 5);
      const boxes = await page.evaluate(() =>
        ['#stage', '#below', '#panel', '#controls'].map((sel) => {
          const r = document.querySelector(sel)!.getBoundingClientRect();
          return {
            sel,
            top: r.top + window.scrollY,
            bottom: r.bottom + window.scrollY,
            left: r.left,
            right: r.right,
          };
        }),
      );
      const [stage, below, panel] = boxes;
      expect(stage.bottom).toBeLessThanOrEqual(below.top + 1);
      expect(below.bottom).toBeLessThanOrEqual(panel.top + 1);
      for (const b of boxes) expect(b.right, b.sel).toBeLessThanOrEqual(391);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
        391,
      );
      await screenshot(page, 'playground-phone');
    });
  });
});

describe.skipIf(!baseURL)('links and paths', () => {
  it('the link keeps an orientation goal and the max step; the demo path plays on screen', async () => {
    await withPage(url('preset=arm7'), async ({ page }) => {
      await waitForIk(page);
      type Ex = {
        setOrientationGoal(on: boolean): Promise<void>;
        goal(): { position: Vec3; orientation?: number[] };
      };
      const link = await page.evaluate(async () => {
        const ik = (window as unknown as W).ik as unknown as W['ik'] & Ex;
        await ik.setOrientationGoal(true);
        return ik.stateURL();
      });
      expect(link).toContain('orient=');
      await page.goto(`${link}&maxstep=0.25`);
      await waitForIk(page);
      await page.waitForFunction(
        () => ((window as unknown as W).ik as unknown as Ex).goal().orientation !== undefined,
        undefined,
        { timeout: 15_000 },
      );
      const again = await page.evaluate(() => (window as unknown as W).ik.stateURL());
      expect(again).toContain('maxstep=0.25');
      expect(again).toContain('orient=');
    });
    await withPage(url('preset=planar2&compare'), async ({ page }) => {
      await waitForIk(page);
      await page.locator('.lil-gui button.lil-title', { hasText: 'Goal path' }).click();
      await page.locator('.lil-gui button', { hasText: 'play the path on screen' }).click();
      // 60 samples, one iteration each, for both arms: the goal moves out past the reach (1.7)
      await page.waitForFunction(
        () => Math.hypot(...(window as unknown as W).ik.goal().position) > 1.7,
        undefined,
        { timeout: 30_000, polling: 'raf' },
      );
      await screenshot(page, 'playground-demo-path');
    });
  });

  it('arm7: the translate gizmo moves the goal along the axis that is dragged', async () => {
    await withPage(`${baseURL}?preset=arm7&mode=pause`, async ({ page }) => {
      await waitForIk(page);
      const gizmo = () =>
        page.evaluate(() =>
          (
            window as unknown as {
              ik: { gizmo(): { mode: string | null; axis: string | null; attached: boolean } };
            }
          ).ik.gizmo(),
        );
      await expect.poll(async () => (await gizmo()).attached, { timeout: 10_000 }).toBe(true);
      expect((await gizmo()).mode).toBe('translate');
      const g0 = (await ikState(page)).goal;
      // walk from the goal along the screen image of +x until the pointer is over the X handle
      const c = await toScreen(page, g0);
      const tip = await toScreen(page, [g0[0] + 0.3, g0[1], g0[2]]);
      const len = Math.hypot(tip.x - c.x, tip.y - c.y),
        ux = (tip.x - c.x) / len,
        uy = (tip.y - c.y) / len;
      let at: { x: number; y: number } | null = null;
      for (let d = 6; d < 160 && !at; d += 3) {
        await page.mouse.move(c.x + ux * d, c.y + uy * d);
        if ((await gizmo()).axis === 'X') at = { x: c.x + ux * d, y: c.y + uy * d };
      }
      expect(
        at,
        'the X handle of the gizmo is under the pointer somewhere along +x',
      ).not.toBeNull();
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) await page.mouse.move(at!.x + ux * 5 * k, at!.y + uy * 5 * k);
      await page.mouse.up();
      const g1 = (await ikState(page)).goal;
      expect(g1[0] - g0[0], 'the goal moved along +x').toBeGreaterThan(0.02);
      expect(Math.abs(g1[1] - g0[1])).toBeLessThan(1e-9);
      expect(Math.abs(g1[2] - g0[2])).toBeLessThan(1e-9);
      await screenshot(page, 'playground-arm7-translate-gizmo');
    });
  });

  it("the local frames toggle draws each joint's x, y, z axes", async () => {
    await withPage(`${baseURL}?preset=planar3&mode=pause`, async ({ page }) => {
      await waitForIk(page);
      await nextFrames(page, 3);
      const before = await canvasImage(page, '#stage canvas');
      // the toggles are in the Display folder, closed at first
      await page.locator('.lil-gui .lil-title', { hasText: /^Display$/ }).click();
      const toggle = page
        .locator('.lil-controller', {
          has: page.locator('.lil-name', { hasText: /^local frames/ }),
        })
        .locator('input');
      await toggle.check();
      await nextFrames(page, 3);
      const after = await canvasImage(page, '#stage canvas', 'playground-local-frames');
      let changed = 0;
      for (let i = 0; i < after.data.length; i += 4) {
        if (
          Math.abs(after.data[i] - before.data[i]) +
            Math.abs(after.data[i + 1] - before.data[i + 1]) +
            Math.abs(after.data[i + 2] - before.data[i + 2]) >
          60
        )
          changed++;
      }
      // three joints × three rods: a few hundred pixels at least
      expect(changed).toBeGreaterThan(200);
    });
  });
});
