/**
 * The character page's keyframe timeline (issue 12, item 6) in Chromium: the lamp on its floating
 * base (luxo) posed at three keys by dragging goals (through window.ik), a hop; onion skins of the
 * neighbouring keys; playback to the last key; the .glb exported by the page parsed back in Node
 * with three's GLTFLoader (one channel per animated joint, as many keyframes as the animation has
 * frames); JSON saved and loaded (a broken file names its field and the keys stay); the link; the
 * timeline's own controls (Set key, markers, Delete). Screenshot: character-luxo-hop-onion.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, nextFrames, screenshot, withPage } from './harness.ts';
import { installGLTFNodeGlobals, parseGLB } from '../helpers/gltfNode.ts';

import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');
const ik = <T>(page: Page, f: string) => characterIk<T>(page, f);
const ready = (page: Page) => characterReady(page);

/** Pose luxo at three keys: home at 0 s, in the air at 0.5 s, landed 0.4 m forward at 1 s. */
async function hop(page: Page): Promise<void> {
  await ik(
    page,
    `(k) => {
    k.seek(0); k.addKey();
    const at = Object.fromEntries(k.effectors().map((e) => [e.name, e.position]));
    k.seek(0.5);
    k.setGoal('foot', [at.foot[0] + 0.2, at.foot[1], at.foot[2] + 0.3]);
    k.setGoal('shade', [at.shade[0] + 0.25, at.shade[1], at.shade[2] + 0.38]);
    k.settle(); k.addKey();
    k.seek(1);
    k.setGoal('foot', [at.foot[0] + 0.4, at.foot[1], at.foot[2]]);
    k.setGoal('shade', [at.shade[0] + 0.4, at.shade[1], at.shade[2] - 0.05]);
    k.settle(); k.addKey();
  }`,
  );
}

describe.skipIf(!baseURL)('character timeline', () => {
  it('luxo hops: three keys, onion skins at 0.25 s, playback to the last key, a .glb with one channel per animated joint and 25 keyframes each', async () => {
    await withPage(`${baseURL}character.html?preset=luxo`, async ({ page }) => {
      await ready(page);
      await hop(page);
      const keys = await ik<{ t: number; frame: number; interp: string }[]>(
        page,
        '(k) => k.keys()',
      );
      expect(keys.map((k) => k.frame)).toEqual([0, 12, 24]);
      const effs = await ik<{ name: string; error: number }[]>(page, '(k) => k.effectors()');
      for (const e of effs) expect(e.error, e.name).toBeLessThan(1e-6);
      // goals in-betweens from the first key: the IK per frame
      await ik(page, `(k) => { k.setInterp(0, 'goals'); k.setInterp(1, 'spline'); }`);
      const sm = await ik<{ times: number[]; thetas: number[]; n: number; ikError: number[] }>(
        page,
        '(k) => k.sampled()',
      );
      expect(sm.times.length).toBe(25);
      expect(sm.n).toBe(10);
      expect(Math.max(...sm.ikError.slice(0, 12))).toBeLessThan(1e-6);
      // onion skins: the keys before and after the playhead
      await ik(page, '(k) => k.seek(0.25)');
      await nextFrames(page, 3);
      expect(await ik(page, '(k) => k.timeline().onion')).toEqual({ before: true, after: true });
      expect(await page.textContent('.timeline-readout')).toContain('Frame 6');
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'character-luxo-hop-onion');
      // the pose at 0.25 s is the sampled frame 6 (what the page shows is the animation)
      const theta6 = (await ik<{ theta: number[] }>(page, '(k) => k.state()')).theta;
      theta6.forEach((x, j) => expect(Math.abs(x - sm.thetas[6 * sm.n + j])).toBeLessThan(1e-12));
      // playback runs to the last key and stops there
      await ik(page, '(k) => k.play(true)');
      await page.waitForFunction(
        () =>
          !(window as unknown as { ik: { timeline(): { playing: boolean } } }).ik.timeline()
            .playing,
        null,
        { timeout: 20_000 },
      );
      expect((await ik<{ frame: number }>(page, '(k) => k.timeline()')).frame).toBe(24);
      // the .glb, parsed back in Node with three's GLTFLoader
      const b64 = await page.evaluate(async () => {
        const buf = await (
          window as unknown as { ik: { exportGLTF(): Promise<ArrayBuffer> } }
        ).ik.exportGLTF();
        let s = '';
        const u = new Uint8Array(buf);
        for (let i = 0; i < u.length; i++) s += String.fromCharCode(u[i]);
        return btoa(s);
      });
      installGLTFNodeGlobals();
      const bytes = Buffer.from(b64, 'base64');
      const gltf = await parseGLB(
        bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
      );
      expect(gltf.animations).toHaveLength(1);
      const animated = Array.from({ length: sm.n }, (_, j) => j).filter((j) =>
        sm.times.some((_, f) => sm.thetas[f * sm.n + j] !== sm.thetas[j]),
      );
      const tracks = gltf.animations[0].tracks;
      expect(tracks.length).toBe(animated.length);
      for (const t of tracks) expect(t.times.length).toBe(25);
      console.log(
        `luxo hop .glb: ${bytes.length} bytes, ${tracks.length} channels (animated joints ${animated.length} of ${sm.n}), ${tracks[0].times.length} keyframes each`,
      );
    });
  }, 180_000);

  it('JSON and the link keep the keys; a broken file names its field and the keys stay; the timeline’s own buttons set, go to and delete keys', async () => {
    await withPage(`${baseURL}character.html?preset=luxo`, async ({ page, open }) => {
      await ready(page);
      await hop(page);
      const json = await ik<string>(page, '(k) => k.animationJSON()');
      expect(JSON.parse(json).format).toBe('ik-animation');
      const broken = JSON.parse(json);
      broken.keys[1].theta[4] = 'x';
      const err = await page.evaluate((t) => {
        try {
          (window as unknown as { ik: { loadAnimation(t: string): void } }).ik.loadAnimation(t);
          return '';
        } catch (e) {
          return (e as Error).message;
        }
      }, JSON.stringify(broken));
      expect(err).toContain('keys[1].theta[4]');
      expect((await ik<unknown[]>(page, '(k) => k.keys()')).length).toBe(3);
      await ik(page, `(k) => k.loadAnimation(${JSON.stringify(json)})`);
      expect((await ik<{ frame: number }[]>(page, '(k) => k.keys()')).map((k) => k.frame)).toEqual([
        0, 12, 24,
      ]);
      // the link opens the same keys in another page
      const link = await ik<string>(page, '(k) => k.link()');
      expect(link).toContain('anim=');
      const p2 = await open(link);
      await ready(p2);
      const k2 = await ik<{ frame: number }[]>(p2, '(k) => k.keys()');
      expect(k2.map((k) => k.frame)).toEqual([0, 12, 24]);
      // a tampered link: a notice naming anim, and no keys
      const p3 = await open(link.replace(/anim=([^&]{6})/, 'anim=AAAAAA'));
      await ready(p3);
      expect(await p3.textContent('#status')).toMatch(/keys were not loaded \(.*anim/);
      expect(await ik<unknown[]>(p3, '(k) => k.keys()')).toEqual([]);
      // the timeline's own controls: the range input seeks, Set key adds, a marker's Delete deletes
      await page.locator('.timeline-track input[type=range]').fill('18');
      expect((await ik<{ frame: number }>(page, '(k) => k.timeline()')).frame).toBe(18);
      await page.getByRole('button', { name: 'Set key' }).click();
      expect((await ik<{ frame: number }[]>(page, '(k) => k.keys()')).map((k) => k.frame)).toEqual([
        0, 12, 18, 24,
      ]);
      await page.locator('.timeline-key').nth(1).click();
      expect((await ik<{ frame: number }>(page, '(k) => k.timeline()')).frame).toBe(12);
      await page.locator('.timeline-key').nth(2).press('Delete');
      expect((await ik<{ frame: number }[]>(page, '(k) => k.keys()')).map((k) => k.frame)).toEqual([
        0, 12, 24,
      ]);
      // Alt+arrow moves a key; onto another key's frame it is refused, said, and nothing moves
      await page.locator('.timeline-key').nth(1).press('Alt+ArrowRight');
      expect((await ik<{ frame: number }[]>(page, '(k) => k.keys()')).map((k) => k.frame)).toEqual([
        0, 13, 24,
      ]);
    });
  }, 180_000);
});
