/**
 * Colour and contrast in Chromium: the goal differs from the joints by lightness (and shape), not
 * by hue alone, so that it stays apart from them under deuteranopia (Chromium's vision emulation,
 * CDP Emulation.setEmulatedVisionDeficiency); the compare arm is drawn solid in a colour of its
 * own on both pages; the ellipse and the trail are drawn as fat lines. Pixels are read from the
 * canvas as the compositor shows it (canvasImage), at the positions the page projects (ik.toScreen).
 * Screenshots go to screenshots/colour-*.png for people to look at.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import {
  canvasImage,
  nextFrames,
  relativeLuminance,
  screenshot,
  waitForStableCanvas,
  withPage,
  type RGBAImage,
} from './harness.ts';
import { waitForIk, type IkWindow, type Vec3 } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

type ModelWindow = IkWindow & {
  ik: {
    model: { state(): { frames: Float64Array; chain: { n: number } } };
    setMode(m: string): void;
  };
};

/** WCAG contrast ratio of two relative luminances. */
const contrast = (a: number, b: number) => (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);

/** Median relative luminance of the (2k+1)² pixels around (x, y) of an image. */
function patchLuminance(img: RGBAImage, x: number, y: number, k = 1): number {
  const ls: number[] = [];
  for (let dy = -k; dy <= k; dy++) {
    for (let dx = -k; dx <= k; dx++) {
      const px = Math.round(x) + dx,
        py = Math.round(y) + dy;
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      const o = 4 * (py * img.width + px);
      ls.push(relativeLuminance(img.data[o], img.data[o + 1], img.data[o + 2]));
    }
  }
  ls.sort((a, b) => a - b);
  return ls[Math.floor(ls.length / 2)];
}

function rgbAt(img: RGBAImage, x: number, y: number): [number, number, number] {
  const o = 4 * (Math.round(y) * img.width + Math.round(x));
  return [img.data[o], img.data[o + 1], img.data[o + 2]];
}

/** Pixels of the compare arm's reddish purple (Okabe–Ito #cc79a7, lit): red and blue well above green. */
function purplePixels(img: RGBAImage): number {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const r = img.data[i],
      g = img.data[i + 1],
      b = img.data[i + 2];
    if (r > g + 40 && b > g + 15 && r > 90) n++;
  }
  return n;
}

/** Pixels near a colour (sum of absolute channel differences below tol). */
function pixelsNear(img: RGBAImage, rgb: [number, number, number], tol = 60): number {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (
      Math.abs(img.data[i] - rgb[0]) +
        Math.abs(img.data[i + 1] - rgb[1]) +
        Math.abs(img.data[i + 2] - rgb[2]) <
      tol
    )
      n++;
  }
  return n;
}

/**
 * Pause the planar3 arm, put the goal where no joint is, and return the screen positions
 * (canvas pixels) of the goal and of every joint origin P_j.
 */
async function goalAndJoints(
  page: Page,
): Promise<{ goal: { x: number; y: number }; joints: { x: number; y: number }[] }> {
  await page.evaluate(() => {
    const ik = (window as unknown as ModelWindow).ik;
    ik.setMode('pause');
    const s = ik.model.state(),
      n = s.chain.n,
      f = s.frames;
    const joints = Array.from({ length: n }, (_, j) => [
      f[16 * j + 12],
      f[16 * j + 13],
      f[16 * j + 14],
    ]);
    const e = ik.endEffector();
    // the candidate goal farthest from every joint (and from E), within reach
    // planar3 moves in the plane z = 0: the candidate goal farthest from every joint and from E
    const candidates: Vec3[] = [
      [0.9, -0.9, 0],
      [-0.9, 0.9, 0],
      [0.9, 0.9, 0],
      [-0.9, -0.9, 0],
      [1.4, 0, 0],
      [0, 1.4, 0],
      [-1.4, 0, 0],
      [0, -1.4, 0],
    ];
    const far = (c: Vec3) =>
      Math.min(
        ...[...joints, Array.from(e)].map((p) => Math.hypot(c[0] - p[0], c[1] - p[1], c[2] - p[2])),
      );
    candidates.sort((a, b) => far(b) - far(a));
    ik.setGoal(candidates[0]);
  });
  await nextFrames(page, 4);
  return page.evaluate(() => {
    const ik = (window as unknown as ModelWindow).ik;
    const c = document.querySelector('#stage canvas')!.getBoundingClientRect();
    const s = ik.model.state(),
      n = s.chain.n,
      f = s.frames;
    const at = (p: number[]) => {
      const q = ik.toScreen(p as Vec3);
      return { x: q.x - c.left, y: q.y - c.top };
    };
    return {
      goal: at(Array.from(ik.goal().position)),
      joints: Array.from({ length: n }, (_, j) =>
        at([f[16 * j + 12], f[16 * j + 13], f[16 * j + 14]]),
      ),
    };
  });
}

describe.skipIf(!baseURL)('colour and contrast', () => {
  it('under deuteranopia the goal and the joints still differ clearly in lightness (playground, dark stage)', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      const pos = await goalAndJoints(page);
      const normal = await canvasImage(page, '#stage canvas', 'colour-playground-normal');
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Emulation.setEmulatedVisionDeficiency', { type: 'deuteranopia' });
      await nextFrames(page, 3);
      const deut = await canvasImage(page, '#stage canvas', 'colour-playground-deuteranopia');
      await screenshot(page, 'colour-playground-deuteranopia-page');
      await cdp.send('Emulation.setEmulatedVisionDeficiency', { type: 'none' });
      // the emulation did act on what was read: the joints' orange changes under it
      const diffs = [pos.goal, ...pos.joints].map((p) => {
        const a = rgbAt(normal, p.x, p.y),
          b = rgbAt(deut, p.x, p.y);
        return Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
      });
      expect(
        Math.max(...diffs),
        'deuteranopia emulation changed the joints’ colour',
      ).toBeGreaterThan(20);
      const lGoal = patchLuminance(deut, pos.goal.x, pos.goal.y);
      const lJoints = pos.joints.map((p) => patchLuminance(deut, p.x, p.y));
      const ratios = lJoints.map((l) => contrast(lGoal, l));
      console.log(
        `[colour] playground, deuteranopia: goal L = ${lGoal.toFixed(3)}, joints L = ${lJoints.map((l) => l.toFixed(3)).join(', ')}, contrast ${ratios.map((r) => r.toFixed(2)).join(', ')}:1`,
      );
      console.log(
        `[colour] playground, normal vision: goal L = ${patchLuminance(normal, pos.goal.x, pos.goal.y).toFixed(3)}, joints L = ${pos.joints.map((p) => patchLuminance(normal, p.x, p.y).toFixed(3)).join(', ')}`,
      );
      for (const r of ratios)
        expect(r, 'goal against each joint, luminance contrast under deuteranopia').toBeGreaterThan(
          3,
        );
    });
  });

  it('the compare arm is solid, in a colour of its own, on the playground', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      await nextFrames(page, 4);
      const before = purplePixels(await canvasImage(page, '#stage canvas'));
      // the pseudoinverse beside DLS, out past the reach: the two arms part
      await page.evaluate(() => {
        const ik = (window as unknown as IkWindow).ik;
        ik.setCompare('pinv');
        ik.setGoal([0.2, 1.2, 0]);
      });
      await nextFrames(page, 30);
      const img = await canvasImage(page, '#stage canvas', 'colour-playground-compare');
      await screenshot(page, 'colour-playground-compare-page');
      const after = purplePixels(img);
      console.log(
        `[colour] playground compare arm: ${after} purple pixels (${before} before compare)`,
      );
      expect(after - before).toBeGreaterThan(300);
      // solid, not faint: pixels at nearly the full colour (#cc79a7 as lit) exist
      expect(pixelsNear(img, [0xcc, 0x79, 0xa7], 90)).toBeGreaterThan(100);
    });
  });

  it('the compare arm is solid and dashed in the lesson (08, figure side), not the joints’ orange', async () => {
    await withPage(`${baseURL}lessons/08-damped-least-squares.html`, async ({ page }) => {
      await page.waitForFunction(() => !!(window as unknown as { lesson?: unknown }).lesson, null, {
        timeout: 30_000,
      });
      await page.evaluate(
        () => (window as unknown as { lesson: { ready: Promise<unknown> } }).lesson.ready,
      );
      const fig = page.locator('#figure-side');
      await fig.scrollIntoViewIfNeeded();
      await page.waitForFunction(
        () =>
          (
            window as unknown as { lesson: { figures: Record<string, { framesDrawn(): number }> } }
          ).lesson.figures.side.framesDrawn() > 0,
        null,
        { timeout: 30_000 },
      );
      await nextFrames(page, 10);
      const img = await canvasImage(page, '#figure-side canvas', 'colour-lesson-compare');
      const n = purplePixels(img);
      console.log(`[colour] lesson 08 compare arm: ${n} purple pixels`);
      // for people to look at: the filter-factor plot, its legend above the curves
      const plot = page.locator('.plot-widget-filter-factor').first();
      if (await plot.count()) {
        await plot.scrollIntoViewIfNeeded();
        await nextFrames(page, 3);
        await plot.screenshot({
          path: `${process.cwd()}/screenshots/colour-lesson-filter-factor.png`,
        });
      }
      expect(n).toBeGreaterThan(150);
    });
  });

  it('the manipulability ellipse near a singularity and the trail are fat lines (playground)', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      // drag the goal out to nearly full reach, in steps, so that the trail is drawn
      for (let k = 0; k <= 20; k++) {
        await page.evaluate((t) => {
          const a = 0.3 + 1.1 * t,
            r = 0.9 + 0.78 * t;
          (window as unknown as IkWindow).ik.setGoal([r * Math.cos(a), r * Math.sin(a), 0]);
        }, k / 20);
        await nextFrames(page, 2);
      }
      await nextFrames(page, 20);
      const img = await canvasImage(page, '#stage canvas', 'colour-playground-ellipse-trail');
      await page
        .locator('#below')
        .first()
        .screenshot({ path: `${process.cwd()}/screenshots/colour-playground-charts.png` })
        .catch(() => {});
      const kappa = await page.evaluate(
        () => (window as unknown as IkWindow).ik.diagnostics().kappa,
      );
      // the ellipse's outline (Okabe–Ito green #009e73) and the trail (yellow #f0e442)
      const green = pixelsNear(img, [0x00, 0x9e, 0x73], 70);
      const yellow = pixelsNear(img, [0xf0, 0xe4, 0x42], 70);
      console.log(
        `[colour] near-singular planar2 (κ = ${kappa.toFixed(1)}): ${green} green (ellipse outline) and ${yellow} yellow (trail, effector) pixels`,
      );
      expect(kappa).toBeGreaterThan(5);
      expect(green).toBeGreaterThan(150);
      expect(yellow).toBeGreaterThan(300);
    });
  });
});
