/**
 * The URDF robots' FK and geometric Jacobian against Orocos KDL, an independent implementation
 * (issue 23). The reference values are in tests/data/urdf-kdl/*.json, written by
 * tests/robots/kdl_reference.py (Debian's python3-pykdl, with its own URDF reading through
 * xml.etree); this test needs only the JSON. For every case, sample and tip: the tip frame
 * (4×4, in the root link's frame) and the 6×n Jacobian (rows v then ω, at the tip, in the root
 * frame) equal KDL's to 1e-9, column by column through the joint names (a tree's columns of
 * joints not on a tip's path are zero in its rows).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics, jacobian } from '../../src/solver/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const DATA = `${ROOT}tests/data/urdf-kdl/`;
/** The agreement asked for: FK and J to 1e-9 (absolute; lengths in metres). */
const KDL_TOLERANCE = 1e-9;

interface TipReference {
  joints: string[];
  frame: number[][];
  jacobian: number[][];
}
interface Reference {
  urdf: string;
  tips: string[];
  samples: { q: Record<string, number>; tips: Record<string, TipReference> }[];
}

const cases = readdirSync(DATA)
  .filter((f) => f.endsWith('.json'))
  .map(
    (f) =>
      [f.replace(/\.json$/, ''), JSON.parse(readFileSync(DATA + f, 'utf8')) as Reference] as const,
  );

describe('URDF robots: FK and J equal Orocos KDL’s to 1e-9', () => {
  it('the reference covers the bundled arms and the test robots (a prismatic joint, continuous joints, trees)', () => {
    expect(cases.map(([name]) => name).sort()).toEqual(
      [
        'biped-tree',
        'continuous-scara',
        'iiwa14',
        'panda',
        'panda-fingers',
        'prismatic-arm',
        'solo12',
      ].sort(),
    );
  });

  for (const [name, ref] of cases) {
    it(`${name} (${ref.urdf}, tips ${ref.tips.join(', ')}): ${ref.samples.length} joint vectors`, () => {
      const text = readFileSync(ROOT + ref.urdf, 'utf8');
      const tree = ref.tips.length > 1;
      const chain = createChain(
        chainFromURDF(text, tree ? { tips: ref.tips } : { tip: ref.tips[0] }),
      );
      // the chain's joints: the movable joints KDL found, by name (KDL's order along each path)
      expect([...chain.jointNames].sort()).toEqual(Object.keys(ref.samples[0].q).sort());
      let worstFrame = 0,
        worstJ = 0;
      for (const sample of ref.samples) {
        const theta = chain.jointNames.map((n) => sample.q[n]);
        const fk = forwardKinematics(chain, theta);
        for (const tip of ref.tips) {
          const r = sample.tips[tip];
          // along the path the chain's order is KDL's
          expect(chain.jointNames.filter((n) => r.joints.includes(n))).toEqual(r.joints);
          const e = tree ? chain.effectorIndex(tip) : 0;
          const frame = fk.effectors[e].frame;
          for (let row = 0; row < 4; row++)
            for (let col = 0; col < 4; col++)
              worstFrame = Math.max(worstFrame, Math.abs(frame[4 * col + row] - r.frame[row][col]));
          const J = jacobian(chain, theta, { effectors: [tree ? tip : 'tool'], rows: 'pose' });
          const n = chain.n;
          for (let row = 0; row < 6; row++)
            chain.jointNames.forEach((jn, col) => {
              const k = r.joints.indexOf(jn);
              const want = k < 0 ? 0 : r.jacobian[row][k];
              worstJ = Math.max(worstJ, Math.abs(J[row * n + col] - want));
            });
        }
      }
      console.log(
        `${name}: max |frame − KDL| ${worstFrame.toExponential(2)}, max |J − KDL| ${worstJ.toExponential(2)}`,
      );
      expect(worstFrame).toBeLessThan(KDL_TOLERANCE);
      expect(worstJ).toBeLessThan(KDL_TOLERANCE);
    });
  }
});
