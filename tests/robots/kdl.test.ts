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
  /** The coordinates that move the tip (the Jacobian's columns). */
  joints: string[];
  frame: number[][];
  jacobian: number[][];
  /** With mimic joints: the path's movable joints, their values and KDL's own 6×n_path Jacobian. */
  kdl_joints?: string[];
  kdl_q?: Record<string, number>;
}
/** With mimic joints: each coordinate, its range and the followers on the paths (q = a·θ + b). */
interface CoordinateReference {
  name: string;
  limits: [number, number];
  followers: { joint: string; multiplier: number; offset: number }[];
}
interface Reference {
  urdf: string;
  tips: string[];
  coordinates?: CoordinateReference[];
  samples: { q: Record<string, number>; tips: Record<string, TipReference> }[];
}

/**
 * The reference's coordinate behind each of the chain's, and the map between them: θ_ours =
 * a·θ_ref + b. The same coordinate (a = 1, b = 0), or, when the leader is on none of the paths,
 * its first follower on them standing for it (src/robots/urdf.ts): θ_f = a_f·θ_L + b_f, whose
 * column is J_L / a_f by the chain rule.
 */
function coordinateMap(
  names: readonly string[],
  ref: Reference,
): { ref: string; a: number; b: number }[] {
  return names.map((n) => {
    if (!ref.coordinates || ref.coordinates.some((c) => c.name === n))
      return { ref: n, a: 1, b: 0 };
    for (const c of ref.coordinates) {
      const f = c.followers.find((x) => x.joint === n);
      if (f) return { ref: c.name, a: f.multiplier, b: f.offset };
    }
    throw new Error(`the chain's coordinate ${n} is none of the reference's`);
  });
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
        'mimic-arm',
        'mimic-gripper',
        'mimic-gripper-right',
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
      // the chain's coordinates: the reference's (KDL's movable joints, less the mimic ones), by name
      const map = coordinateMap(chain.jointNames, ref);
      expect(map.map((c) => c.ref).sort()).toEqual(Object.keys(ref.samples[0].q).sort());
      // each coordinate's range: the leader's limits cut by its followers' (mapped for a stand-in)
      ref.coordinates?.forEach((c) => {
        const k = map.findIndex((x) => x.ref === c.name),
          { a, b } = map[k];
        const [lo, hi] = a > 0 ? c.limits : [c.limits[1], c.limits[0]];
        // a continuous joint has no limits (the script samples it in [−π, π])
        if (chain.lower[k] === -Infinity && chain.upper[k] === Infinity)
          return expect(c.limits).toEqual([-Math.PI, Math.PI]);
        expect(chain.lower[k]).toBeCloseTo(a * lo + b, 12);
        expect(chain.upper[k]).toBeCloseTo(a * hi + b, 12);
      });
      let worstFrame = 0,
        worstJ = 0,
        worstQ = 0;
      for (const sample of ref.samples) {
        const theta = map.map(({ ref: c, a, b }) => a * sample.q[c] + b);
        const fk = forwardKinematics(chain, theta);
        for (const tip of ref.tips) {
          const r = sample.tips[tip];
          if (r.kdl_joints && r.kdl_q) {
            // along the path the chain's joints are KDL's, in its order, at KDL's values q_j = a_j θ_c + b_j
            expect(chain.frameNames.filter((n) => r.kdl_joints!.includes(n))).toEqual(r.kdl_joints);
            chain.frameNames.forEach((jn, j) => {
              if (!(jn in r.kdl_q!)) return;
              worstQ = Math.max(worstQ, Math.abs(chain.jointValue(theta, j) - r.kdl_q![jn]));
            });
          } else {
            // along the path the chain's order is KDL's
            expect(chain.jointNames.filter((n) => r.joints.includes(n))).toEqual(r.joints);
          }
          const e = tree ? chain.effectorIndex(tip) : 0;
          const frame = fk.effectors[e].frame;
          for (let row = 0; row < 4; row++)
            for (let col = 0; col < 4; col++)
              worstFrame = Math.max(worstFrame, Math.abs(frame[4 * col + row] - r.frame[row][col]));
          const J = jacobian(chain, theta, { effectors: [tree ? tip : 'tool'], rows: 'pose' });
          const n = chain.n;
          for (let row = 0; row < 6; row++)
            map.forEach(({ ref: c, a }, col) => {
              const k = r.joints.indexOf(c);
              const want = k < 0 ? 0 : r.jacobian[row][k] / a;
              worstJ = Math.max(worstJ, Math.abs(J[row * n + col] - want));
            });
        }
      }
      expect(worstQ).toBeLessThan(KDL_TOLERANCE);
      console.log(
        `${name}: max |frame − KDL| ${worstFrame.toExponential(2)}, max |J − KDL| ${worstJ.toExponential(2)}`,
      );
      expect(worstFrame).toBeLessThan(KDL_TOLERANCE);
      expect(worstJ).toBeLessThan(KDL_TOLERANCE);
    });
  }
});
