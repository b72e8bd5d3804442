/**
 * A real robot from URDF in the playground (issue 23): `?urdf=` opens a bundled file, the Real
 * robot box opens a bundled robot and changes its tip, and bad addresses or files show their
 * error in the box while the chain on screen stays. The page's chain is checked against the same
 * file read here in Node (its end effector at the page's θ), and its panels against its state.
 */
import { mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import {
  axeSerious,
  canvasImage,
  nextFrames,
  REPO_ROOT,
  screenshot,
  waitForStableCanvas,
  withPage,
} from './harness.ts';
import {
  dist,
  type IkWindow,
  ikState,
  toScreen,
  waitForArmOnGoal,
  waitForIk,
  waitForSettled,
} from './ik-contract.ts';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
type W = IkWindow;

const PANDA = 'robots/panda/panda_arm_hand.urdf';
const IIWA = 'robots/iiwa14/iiwa14_no_collision.urdf';

/** The chain the Node side reads from the same file. */
const nodeChain = (file: string, tip: string) =>
  createChain(chainFromURDF(readFileSync(`${REPO_ROOT}/public/${file}`, 'utf8'), { tip }));

/** Wait until the page's chain is `name` with n joints. */
async function chainIs(page: Page, name: string, n: number): Promise<void> {
  await page.waitForFunction(
    ([name, n]) => {
      const c = (window as unknown as W).ik.chain;
      return c.name === name && c.n === n;
    },
    [name, n] as const,
    { timeout: 20_000, polling: 'raf' },
  );
}

/** The page's end effector is the Node chain's FK at the page's θ. */
async function endEffectorMatches(page: Page, file: string, tip: string): Promise<void> {
  const s = await ikState(page);
  const E = forwardKinematics(nodeChain(file, tip), s.theta).position;
  for (let c = 0; c < 3; c++) expect(s.endEffector[c]).toBeCloseTo(E[c], 12);
}

const text = (page: Page, id: string) => page.locator(`#${id}`).innerText();

/** The bundled Panda's mesh files (the simplified glTF and their buffers). */
const PANDA_MESH_DIR = `${REPO_ROOT}/public/robots/panda/franka_description/meshes/visual`;
const PANDA_MESHES = readdirSync(PANDA_MESH_DIR).sort();

/** Wait until the box says how the visuals came out ('drawn' or 'capsules'). */
async function meshesAre(page: Page, how: 'drawn' | 'capsules'): Promise<void> {
  await page.waitForSelector(`#urdf-box[data-meshes="${how}"]`, { timeout: 30_000 });
}

/** Pixels of two images of one size that differ by more than `tol` in a channel. */
function differingPixels(
  a: { data: Uint8Array | Uint8ClampedArray },
  b: { data: Uint8Array | Uint8ClampedArray },
  tol = 24,
): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4)
    if ([0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > tol)) n++;
  return n;
}

describe.skipIf(!baseURL)('a real robot from URDF in the playground', () => {
  it('?urdf= opens the Panda: its joints from the file, the goal reached by dragging, the panels live', async () => {
    await withPage(`${baseURL}?urdf=${PANDA}&tip=panda_hand`, async ({ page }) => {
      const requested: string[] = [];
      page.on('requestfinished', (r) => {
        const m = /\/franka_description\/meshes\/visual\/([^/?]+)$/.exec(r.url());
        if (m) requested.push(m[1]);
      });
      await waitForIk(page);
      await chainIs(page, 'panda', 7);
      // its eleven visuals' meshes fetched (the finger's once for both fingers) and drawn
      await meshesAre(page, 'drawn');
      expect(await text(page, 'urdf-meshes')).toBe(
        "Drawn with its 11 meshes from the URDF's <visual> elements.",
      );
      expect([...new Set(requested)].sort()).toEqual(PANDA_MESHES);
      expect(await page.evaluate(() => (window as unknown as W).ik.preset)).toBe('custom');
      await endEffectorMatches(page, PANDA, 'panda_hand');
      expect(await text(page, 'urdf-status')).toMatch(
        /^panda: 7 joints \(panda_joint1 … panda_joint7\) from the root link panda_link0 to the tip panda_hand/,
      );
      // the tip list offers the links a chain can end on (not the root, panda_link0)
      const tips = await page.locator('#urdf-tip option').allInnerTexts();
      expect(tips).toContain('panda_rightfinger');
      expect(tips).not.toContain('panda_link0');
      expect(await page.locator('#urdf-tip').inputValue()).toBe('panda_hand');
      // pose it by dragging the goal G toward the hand of a nearby pose (the drag moves G in the
      // view's plane through it, so G lands near that point, not on it)
      const s0 = await waitForSettled(page);
      const target = forwardKinematics(
        nodeChain(PANDA, 'panda_hand'),
        s0.theta.map((t, j) => t + (j % 2 === 0 ? 0.25 : -0.2)),
      ).position;
      const from = await toScreen(page, s0.goal);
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
      await waitForArmOnGoal(page, 1e-3);
      const s1 = await ikState(page);
      expect(dist(s1.goal, s0.goal), 'the goal moved').toBeGreaterThan(0.05);
      await endEffectorMatches(page, PANDA, 'panda_hand');
      // the panels show the state: σ and κ as the record has them
      const both = await page.waitForFunction(
        () => {
          const ik = (window as unknown as W).ik;
          const s = ik.state(),
            d = ik.display();
          return d.version === s.version ? JSON.stringify({ s, d }) : false;
        },
        undefined,
        { timeout: 20_000, polling: 'raf' },
      );
      const { s, d } = JSON.parse((await both.jsonValue()) as string);
      expect(d.sigma).toEqual(s.record.sigma);
      expect(d.kappa).toBe(s.record.kappa);
      expect(s.record.sigma.length).toBe(3);
      await waitForStableCanvas(page);
      await screenshot(page, 'urdf-panda-meshes');
    });
  });

  it('the Real robot box: a bundled robot opens, its tip list changes the tip, and the box passes axe', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      await page.selectOption('#urdf-bundled', IIWA);
      await page.click('#urdf-open-bundled');
      await chainIs(page, 'iiwa14', 7);
      await endEffectorMatches(page, IIWA, 'iiwa_link_ee');
      const tips = await page.locator('#urdf-tip option').allInnerTexts();
      expect(tips).toContain('iiwa_link_ee_kuka');
      expect(tips).not.toContain('base');
      expect(await page.locator('#urdf-tip').inputValue()).toBe('iiwa_link_ee');
      await page.selectOption('#urdf-tip', 'iiwa_link_7');
      await page.waitForFunction(
        () =>
          document.querySelector('#urdf-status')!.textContent!.includes('to the tip iiwa_link_7'),
        undefined,
        { timeout: 10_000 },
      );
      await endEffectorMatches(page, IIWA, 'iiwa_link_7');
      expect(await axeSerious(page)).toEqual([]);
      await waitForStableCanvas(page);
      await screenshot(page, 'urdf-iiwa-box');
    });
  });

  it('bad input shows its error in the box, and the chain on screen stays', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      // a file of this site that is not URDF (the Panda's licence): the line and what is wrong
      await page.fill('#urdf-url', 'robots/panda/LICENSE');
      await page.click('#urdf-open');
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: robots\/panda\/LICENSE, line 1: the file is not well-formed XML: text "Apache License" outside the root element\. The chain on screen stays\.$/,
        );
      expect((await ikState(page)).chain.name).toBe('arm7');
      await screenshot(page, 'urdf-bad-input');
    });
  });

  it('?urdf= with a bad tip: the error names the robot element and line, and the preset stays', async () => {
    await withPage(`${baseURL}?preset=puma6&urdf=${PANDA}&tip=nowhere`, async ({ page }) => {
      await waitForIk(page);
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: robots\/panda\/panda_arm_hand\.urdf, line 7: <robot name="panda"> has no <link name="nowhere"> to be the tip/,
        );
      expect(await page.locator('#urdf-box').getAttribute('open')).not.toBeNull();
      expect((await ikState(page)).chain.name).toBe('puma6');
    });
  });

  it('Open URDF…: the URDF alone is drawn as capsules and says why; with its meshes, drawn with them', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      await page.setInputFiles('#urdf-file', `${REPO_ROOT}/public/${PANDA}`);
      // no tip named: chainFromURDF's default, the hand where the fingers part (defaultTip)
      await chainIs(page, 'panda', 7);
      await endEffectorMatches(page, PANDA, 'panda_hand');
      await meshesAre(page, 'capsules');
      expect(await text(page, 'urdf-meshes')).toBe(
        'Meshes not found (11 of 11; package://drake_models/franka_description/meshes/visual/link0.gltf: ' +
          'no file link0.gltf among the files opened with the URDF; …): links drawn as capsules between the joint origins.',
      );
      expect(await text(page, 'urdf-status')).toMatch(/read from panda_arm_hand\.urdf\.$/);
      await waitForStableCanvas(page);
      const capsules = await canvasImage(page, 'canvas', 'urdf-capsules-canvas');
      await screenshot(page, 'urdf-capsules');
      // the same file with its mesh files (chosen without their folder: matched by name)
      await page.setInputFiles('#urdf-file', [
        `${REPO_ROOT}/public/${PANDA}`,
        ...PANDA_MESHES.map((f) => `${PANDA_MESH_DIR}/${f}`),
      ]);
      await meshesAre(page, 'drawn');
      await chainIs(page, 'panda', 7);
      await waitForStableCanvas(page);
      const meshes = await canvasImage(page, 'canvas', 'urdf-meshes-canvas');
      // the same pose (a new chain starts from the same θ), drawn otherwise: many pixels differ
      const changed = differingPixels(capsules, meshes);
      expect(changed, 'pixels that differ').toBeGreaterThan(
        0.01 * capsules.width * capsules.height,
      );
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('a .urdf file dropped on the scene opens; a bad one names the file, the element and the line', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      const drop = async (name: string, body: string) => {
        const dt = await page.evaluateHandle(
          ([name, body]) => {
            const d = new DataTransfer();
            d.items.add(new File([body], name, { type: 'application/xml' }));
            return d;
          },
          [name, body] as const,
        );
        await page.dispatchEvent('#stage', 'drop', { dataTransfer: dt });
      };
      const iiwa = readFileSync(`${REPO_ROOT}/public/${IIWA}`, 'utf8');
      await drop('iiwa.urdf', iiwa);
      await chainIs(page, 'iiwa14', 7);
      await endEffectorMatches(page, IIWA, 'iiwa_link_ee');
      await meshesAre(page, 'capsules');
      expect(await text(page, 'urdf-meshes')).toMatch(/^Meshes not found \(15 of 15; /);
      // a visual with a box of negative size: refused before the chain changes
      const bad = iiwa.replace(
        /<geometry>\s*<mesh filename="[^"]*link_3\.gltf"\/>/,
        '<geometry><box size="0.1 -0.1 0.1"/>',
      );
      await drop('bad.urdf', bad);
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: bad\.urdf, line \d+: <link name="iiwa_link_3">: <box> size="0\.1 -0\.1 0\.1" must be 3 positive numbers\. The chain on screen stays\.$/,
        );
      expect((await ikState(page)).chain.name).toBe('iiwa14');
      // no .urdf among the files
      await drop('notes.txt', 'hello');
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(/^Not opened: no \.urdf file among the 1 opened \(notes\.txt\)/);
    });
  });

  it('?urdf= on another site opens when its server sends CORS, and says to check CORS when not', async () => {
    const panda = readFileSync(`${REPO_ROOT}/public/${PANDA}`, 'utf8');
    // another origin: a server of its own, which sends Access-Control-Allow-Origin under /open/ only
    const server = createServer((req, res) => {
      if (req.url?.startsWith('/open/')) res.setHeader('Access-Control-Allow-Origin', '*');
      res.setHeader('Content-Type', 'application/xml');
      res.end(req.url?.endsWith('.urdf') ? panda : '');
    });
    await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
    const other = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
    try {
      await withPage(
        `${baseURL}?preset=arm7`,
        async ({ page, errors }) => {
          await waitForIk(page);
          await page.locator('#urdf-box > summary').click();
          await page.fill('#urdf-url', `${other}/closed/panda.urdf`);
          await page.click('#urdf-open');
          await expect
            .poll(() => text(page, 'urdf-error'))
            .toMatch(
              /could not be fetched \(.*\): a file on another site opens only when its server allows it \(CORS: Access-Control-Allow-Origin\); check that http:\/\/127\.0\.0\.1:\d+ sends it/,
            );
          expect(await text(page, 'urdf-error')).toMatch(
            new RegExp(
              `^Not opened: ${other.replace(/\./g, '\\.')}/closed/panda\\.urdf could not be fetched`,
            ),
          );
          expect((await ikState(page)).chain.name).toBe('arm7');
          // the browser's own report of the refused request: the only console errors
          expect(errors.length).toBeGreaterThan(0);
          expect(errors.filter((e) => !/CORS|Failed to (load|fetch)/.test(e))).toEqual([]);
          await page.fill('#urdf-url', `${other}/open/panda.urdf`);
          await page.click('#urdf-open');
          // no tip named: the hand (defaultTip)
          await chainIs(page, 'panda', 7);
          expect(await page.locator('#urdf-error').innerText()).toBe('');
          expect(await text(page, 'urdf-status')).toContain(`read from ${other}/open/panda.urdf.`);
        },
        { allowConsoleErrors: true },
      );
    } finally {
      server.close();
    }
  });

  it('a URDF with a COLLADA mesh: drawn from its .dae; a broken .dae gives capsules and says why', async () => {
    const dir = mkdtempSync(`${tmpdir()}/urdf-dae-`);
    // one link on a hinge, its visual a COLLADA triangle fan (a square) in centimetres, Y_UP
    const urdf = `<robot name="dae_arm">
  <link name="base"/>
  <link name="arm"><visual><geometry><mesh filename="package://dae_arm/meshes/plate.dae"/></geometry></visual></link>
  <link name="hand"/>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
  <joint name="wrist" type="revolute"><parent link="arm"/><child link="hand"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1"/></joint>
</robot>`;
    const dae = `<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_effects><effect id="fx"><profile_COMMON><technique sid="t"><lambert><diffuse><color>0.9 0.4 0.1 1</color></diffuse></lambert></technique></profile_COMMON></effect></library_effects>
  <library_materials><material id="orange"><instance_effect url="#fx"/></material></library_materials>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 -5 -5 50 -5 -5 50 5 5 0 5 5</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <polylist material="m" count="1"><input semantic="VERTEX" source="#v" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#g"><bind_material><technique_common>
    <instance_material symbol="m" target="#orange"/></technique_common></bind_material></instance_geometry></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>`;
    writeFileSync(`${dir}/dae_arm.urdf`, urdf);
    writeFileSync(`${dir}/plate.dae`, dae);
    writeFileSync(`${dir}/broken.dae`, '<COLLADA><asset>');
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      await page.setInputFiles('#urdf-file', [`${dir}/dae_arm.urdf`, `${dir}/plate.dae`]);
      await chainIs(page, 'dae_arm', 2);
      await meshesAre(page, 'drawn');
      expect(await text(page, 'urdf-meshes')).toBe(
        "Drawn with its 1 mesh from the URDF's <visual> elements.",
      );
      await waitForStableCanvas(page);
      await screenshot(page, 'urdf-dae');
      writeFileSync(`${dir}/dae_arm.urdf`, urdf.replace('plate.dae', 'broken.dae'));
      await page.setInputFiles('#urdf-file', [`${dir}/dae_arm.urdf`, `${dir}/broken.dae`]);
      await meshesAre(page, 'capsules');
      expect(await text(page, 'urdf-meshes')).toMatch(
        /^Meshes not found \(1 of 1; package:\/\/dae_arm\/meshes\/broken\.dae: not well-formed XML .*\): links drawn as capsules between the joint origins\.$/,
      );
    });
  });
});
