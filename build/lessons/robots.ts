/**
 * The bundled robots (src/robots/bundled.ts) for the build: each URDF read from public/ (the page
 * fetches the same file from the site), once, as the chain a lesson's `robot=` figure runs on, so
 * that the build checks that figure's quoted numbers on the arm the page shows.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chainFromURDF } from '../../src/robots/index.ts';
import { BUNDLED_ROBOT_NAMES, BUNDLED_ROBOTS } from '../../src/model/bundledRobots.ts';
import { type Chain, createChain } from '../../src/solver/index.ts';

const PUBLIC = new URL('../../public/', import.meta.url);

/** The text of a bundled robot's URDF file, as the site serves it. */
export function bundledRobotText(name: keyof typeof BUNDLED_ROBOTS): string {
  return readFileSync(fileURLToPath(new URL(BUNDLED_ROBOTS[name].file, PUBLIC)), 'utf8');
}

let chains: Map<string, Chain> | undefined;

/** Every bundled robot's chain, from the root link to its tip (read on first use). */
export function bundledRobotChains(): ReadonlyMap<string, Chain> {
  chains ??= new Map(
    BUNDLED_ROBOT_NAMES.map((name) => [
      name,
      createChain(chainFromURDF(bundledRobotText(name), { tip: BUNDLED_ROBOTS[name].tip })),
    ]),
  );
  return chains;
}
