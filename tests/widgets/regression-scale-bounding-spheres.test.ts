/**
 * Regression (issue 9, item 6): a chain with links of 10²⁰⁰ loaded, and the scene's bounding
 * spheres came out NaN: the joints' and links' InstancedMesh spheres had centre (NaN, NaN, NaN)
 * (their instance matrices are Float32, where 10²⁰⁰ is ∞), and three.js logged "Computed radius is
 * NaN" for the end effector's trail (measured on the parent commit, 455d59d, with
 * the same view in Node). Such a chain is now refused at load (chain.ts, the supported range),
 * and at the corners of the range — lengths to 10⁷, a scale down to 10⁻⁶ — every bounding sphere
 * of the arm's view (three.js, which runs in Node without WebGL) is finite.
 */
import { Sphere, type Object3D } from 'three';
import { describe, expect, it } from 'vitest';
import {
  ChainSpecError,
  computeFrames,
  createChain,
  type ChainSpec,
} from '../../src/solver/index.ts';
import { ArmView } from '../../src/scene/armView.ts';
import { DARK_THEME } from '../../src/theme/palette.ts';

const z: [number, number, number] = [0, 0, 1],
  y: [number, number, number] = [0, 1, 0];
const arm = (L: number, base = 0): ChainSpec => ({
  base: { xyz: [base, 0, 0] },
  joints: [
    { axis: z },
    { axis: y, origin: { xyz: [0, 0, L] } },
    { axis: y, origin: { xyz: [0, 0, L] } },
  ],
  tool: { xyz: [L, 0, 0] },
});

/** Every bounding sphere of the view (world frame), after posing it at θ and moving E along a trail. */
function spheres(spec: ChainSpec): { name: string; center: number[]; radius: number }[] {
  const chain = createChain(spec);
  const view = new ArmView(chain, DARK_THEME);
  const frames = computeFrames(chain, [0.3, 0.3, 0.3], new Float64Array(16 * (chain.n + 1)));
  view.update(frames);
  const e = 16 * chain.n;
  view.setGoal([frames[e + 12] + chain.scale, frames[e + 13], frames[e + 14]]);
  view.pushTrail();
  view.effector.position.x += 0.5 * chain.scale;
  view.pushTrail();
  view.group.updateMatrixWorld(true);
  const out: { name: string; center: number[]; radius: number }[] = [];
  view.group.traverse((o: Object3D) => {
    const any = o as Object3D & {
      isInstancedMesh?: boolean;
      computeBoundingSphere?: () => void;
      boundingSphere?: Sphere;
      geometry?: { computeBoundingSphere(): void; boundingSphere: Sphere | null };
    };
    if (any.isInstancedMesh && any.computeBoundingSphere) {
      any.computeBoundingSphere();
      out.push({
        name: o.name,
        center: any.boundingSphere!.center.toArray(),
        radius: any.boundingSphere!.radius,
      });
    } else if (any.geometry) {
      any.geometry.computeBoundingSphere();
      const s = new Sphere().copy(any.geometry.boundingSphere!).applyMatrix4(o.matrixWorld);
      out.push({ name: o.name || o.type, center: s.center.toArray(), radius: s.radius });
    }
  });
  view.dispose();
  return out;
}

describe('regression: the scene’s bounding spheres (issue 9, item 6)', () => {
  it('links of 10²⁰⁰ are refused at load', () => {
    expect(() => createChain(arm(1e200))).toThrow(ChainSpecError);
  });

  for (const [label, spec] of [
    ['links of 3.3·10⁶ (extent 10⁷)', arm(1e7 / 3)],
    ['links of 3.3·10⁻⁷ (s = 10⁻⁶)', arm(1e-6 / 3)],
    ['s = 10⁻⁶ at 9.99 from the origin', arm(1e-6 / 3, 9.99)],
    ['links of 1', arm(1)],
  ] as const) {
    it(`${label}: every bounding sphere is finite`, () => {
      const all = spheres(spec);
      expect(all.length).toBeGreaterThan(10);
      for (const s of all) {
        expect(s.center.every(Number.isFinite), `${s.name} centre ${s.center}`).toBe(true);
        expect(Number.isFinite(s.radius) && s.radius >= 0, `${s.name} radius ${s.radius}`).toBe(
          true,
        );
      }
    });
  }
});
