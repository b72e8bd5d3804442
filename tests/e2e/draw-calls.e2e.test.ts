/**
 * Draw calls per frame do not grow with the number of joints (issue 10, item 10): joints and
 * links are one merged mesh each (src/scene/mergedInstances.ts), and the trail and the ellipse's
 * outline one fat-line draw each (src/scene/fatSegments.ts), so snake(100) costs the GPU driver
 * as many calls as snake(5). Read from three.js's renderer.info of the last drawn frame
 * (ik.rendererInfo()); each chain's frame is drawn (ik.frameStats().drawn grows), and its
 * triangles grow with the chain, so that the counts are of three frames, not one.
 */
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

describe.skipIf(!baseURL)('draw calls', () => {
  it('snake(5), snake(20) and snake(100) draw with the same number of calls per frame', async () => {
    await withPage(`${baseURL}?preset=snake-5&mode=pause`, async ({ page }) => {
      await waitForIk(page);
      type Ik = {
        setPreset(k: string): void;
        rendererInfo(): { calls: number; triangles: number };
        frameStats(): { drawn: number };
      };
      const calls: Record<string, number> = {},
        triangles: number[] = [];
      for (const key of ['snake-5', 'snake-20', 'snake-100']) {
        const drawn = await page.evaluate(
          () => (window as unknown as { ik: Ik }).ik.frameStats().drawn,
        );
        await page.evaluate((k) => (window as unknown as { ik: Ik }).ik.setPreset(k), key);
        await nextFrames(page, 3);
        const info = await page.evaluate(() => {
          const ik = (window as unknown as { ik: Ik }).ik;
          return { ...ik.rendererInfo(), drawn: ik.frameStats().drawn };
        });
        expect(info.drawn, `${key} is drawn`).toBeGreaterThan(drawn);
        calls[key] = info.calls;
        triangles.push(info.triangles);
      }
      console.log(
        `[e2e] draw calls per frame: ${JSON.stringify(calls)}; triangles ${triangles.join(', ')}`,
      );
      expect(triangles[1]).toBeGreaterThan(triangles[0]);
      expect(triangles[2]).toBeGreaterThan(triangles[1]);
      expect(calls['snake-5']).toBeGreaterThan(0);
      expect(calls['snake-100']).toBe(calls['snake-5']);
      expect(calls['snake-20']).toBe(calls['snake-5']);
    });
  });
});

describe.skipIf(!baseURL)('software WebGL', () => {
  it('on SwiftShader (a software renderer) the stage turns multisampling off, and the footer says so', async () => {
    await withPage(`${baseURL}?preset=planar3&mode=pause`, async ({ page }) => {
      await waitForIk(page);
      const renderer = await page.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl2')!;
        const ext = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      });
      // the e2e browser runs SwiftShader (harness.ts CHROMIUM_ARGS): the policy's case
      expect(renderer).toMatch(/swiftshader/i);
      const info = await page.evaluate(() =>
        (window as unknown as { ik: { rendererInfo(): { antialias: number } } }).ik.rendererInfo(),
      );
      expect(info.antialias).toBe(0);
      expect(
        await page.evaluate(
          () =>
            (document.querySelector('#stage canvas') as HTMLCanvasElement)
              .getContext('webgl2')!
              .getContextAttributes()!.antialias,
        ),
      ).toBe(false);
      await page.waitForFunction(() =>
        document.getElementById('stats')!.textContent!.includes('software WebGL: antialiasing off'),
      );
    });
  });
});
