/**
 * The bundled robots a lesson's `robot=` figures name (src/model/bundledRobots.ts): the chain spec
 * of each, which the build read from the robot's URDF file (build/lessons/robots.ts, chainFromURDF)
 * and wrote into the page as JSON (ROBOT_CHAINS_ID), so that the page needs no URDF reader. The
 * JSON is data: parsed, and every spec checked by createChain as any chain from a file is.
 * Loaded only by a page with such a figure.
 */
import { BUNDLED_ROBOTS, ROBOT_CHAINS_ID } from '../../model/bundledRobots.ts';
import { type Chain, createChain } from '../../solver/index.ts';

/** Each robot's chain by name, or the Error that says why it could not be read. */
export function loadRobotChains(
  names: readonly string[],
  doc: Document,
): Map<string, Chain | Error> {
  const out = new Map<string, Chain | Error>();
  // the specs by name, and why a robot that has none is missing
  const el = doc.getElementById(ROBOT_CHAINS_ID);
  let specs: object = {},
    why = el
      ? 'the page has no chain for it'
      : `the page has no <script id="${ROBOT_CHAINS_ID}"> with the robots' chains (the lesson build writes it)`;
  try {
    const v: unknown = el ? JSON.parse(el.textContent ?? '') : null;
    if (v !== null && typeof v === 'object') specs = v;
  } catch (e) {
    why = `the page's robot chains are not valid JSON (${(e as Error).message})`;
  }
  for (const name of new Set(names)) {
    try {
      if (!Object.hasOwn(BUNDLED_ROBOTS, name))
        throw new Error(`there is no bundled robot “${name}”`);
      if (!Object.hasOwn(specs, name)) throw new Error(why);
      out.set(name, createChain((specs as Record<string, unknown>)[name]));
    } catch (e) {
      out.set(name, e instanceof Error ? e : new Error(String(e)));
    }
  }
  return out;
}
