/**
 * The bundled robots a lesson's `robot=` figures name (src/robots/bundled.ts), fetched from the
 * site's robots/ folder (public/robots in the repository) and read by chainFromURDF. Loaded only
 * by a page with such a figure, so that the URDF reader is not in every lesson's first load.
 */
import { chainFromURDF } from '../../robots/index.ts';
import { BUNDLED_ROBOTS, type BundledRobotName } from '../../model/bundledRobots.ts';
import { type Chain, createChain } from '../../solver/index.ts';

/** Each robot's chain by name, or the Error that says why it could not be read. */
export async function loadRobotChains(
  names: readonly string[],
  /** The site's root (lesson pages are at lessons/<name>.html: their root is ../). */
  root: URL,
): Promise<Map<string, Chain | Error>> {
  const out = new Map<string, Chain | Error>();
  await Promise.all(
    [...new Set(names)].map(async (name) => {
      if (!Object.hasOwn(BUNDLED_ROBOTS, name)) {
        out.set(name, new Error(`there is no bundled robot “${name}”`));
        return;
      }
      const robot = BUNDLED_ROBOTS[name as BundledRobotName];
      const url = new URL(robot.file, root);
      try {
        const r = await fetch(url);
        if (!r.ok)
          throw new Error(`${url.pathname} could not be fetched: ${r.status} ${r.statusText}`);
        out.set(name, createChain(chainFromURDF(await r.text(), { tip: robot.tip })));
      } catch (e) {
        out.set(name, e instanceof Error ? e : new Error(String(e)));
      }
    }),
  );
  return out;
}
