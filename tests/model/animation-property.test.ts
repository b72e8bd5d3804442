/**
 * Properties of sampleAnimation on random luxo animations (fast-check, fixed seeds): the frames at
 * the keys are the keys; the root's rotation is three.js's slerp at every frame; linear in-betweens
 * are the lerp of the keys and spline ones stay within the joint limits; in 'goals' mode the
 * effectors stay on their straight lines (reference FK, tests/helpers/referenceTreeFK.ts).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { TREE_PRESETS, createChain } from '../../src/solver/index.ts';
import {
  KEY_INTERPOLATIONS,
  createAnimation,
  sampleAnimation,
} from '../../src/model/animation/index.ts';
import { referenceTreeFK } from '../helpers/referenceTreeFK.ts';
import { position } from '../helpers/referenceFK.ts';

const preset = TREE_PRESETS.luxo();
const luxo = createChain(preset.spec);
const n = luxo.n;

function rootQuat(theta: ArrayLike<number>): Quaternion {
  const q = (x: number, y: number, z: number, a: number) =>
    new Quaternion().setFromAxisAngle(new Vector3(x, y, z), a);
  return q(0, 0, 1, theta[3])
    .multiply(q(0, 1, 0, theta[4]))
    .multiply(q(1, 0, 0, theta[5]));
}
function quatAngle(a: Quaternion, b: Quaternion): number {
  const s = a.dot(b) < 0 ? -1 : 1;
  return (
    2 *
    Math.atan2(
      Math.hypot(a.x - s * b.x, a.y - s * b.y, a.z - s * b.z, a.w - s * b.w),
      Math.hypot(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z, a.w + s * b.w),
    )
  );
}

/** A pose within luxo's limits: the root within ±1 (translation) and ±π (angles). */
const poseArb = fc.tuple(
  ...Array.from({ length: n }, (_, j) =>
    fc.double({
      min: Number.isFinite(luxo.lower[j]) ? luxo.lower[j] : j < 3 ? -1 : -Math.PI,
      max: Number.isFinite(luxo.upper[j]) ? luxo.upper[j] : j < 3 ? 1 : Math.PI,
      noNaN: true,
    }),
  ),
);
const animArb = (interps: readonly ('linear' | 'spline' | 'goals')[], maxKeys: number) =>
  fc
    .tuple(
      fc.constantFrom(24 as const, 30 as const),
      fc.array(
        fc.record({
          step: fc.integer({ min: 1, max: 20 }),
          theta: poseArb,
          interp: fc.constantFrom(...interps),
        }),
        { minLength: 1, maxLength: maxKeys },
      ),
    )
    .map(([fps, ks]) => {
      let frame = -ks[0].step;
      return createAnimation(
        fps,
        ks.map((k) => ({ t: (frame += k.step) / fps, theta: k.theta, interp: k.interp })),
      );
    });

describe('sampleAnimation properties on luxo', () => {
  it("linear and spline: keys exact, the root is three.js's slerp (1e-9 rad), linear = lerp, spline within the limits (seed 7)", () => {
    fc.assert(
      fc.property(animArb(['linear', 'spline'], 6), (anim) => {
        const s = sampleAnimation(luxo, anim);
        const row = (f: number) => Array.from(s.thetas.subarray(f * n, (f + 1) * n));
        anim.keys.forEach((k, i) => expect(row(s.keyFrames[i])).toEqual([...k.theta]));
        for (let i = 0; i + 1 < anim.keys.length; i++) {
          const a = anim.keys[i],
            b = anim.keys[i + 1],
            fa = s.keyFrames[i],
            fb = s.keyFrames[i + 1];
          const qa = rootQuat(a.theta),
            qb = rootQuat(b.theta);
          for (let f = fa; f <= fb; f++) {
            const u = (f - fa) / (fb - fa),
              th = row(f);
            expect(quatAngle(rootQuat(th), qa.clone().slerp(qb, u))).toBeLessThan(1e-9);
            for (let j = 0; j < n; j++) {
              if (j >= 3 && j < 6) continue;
              if (a.interp === 'linear')
                expect(th[j]).toBeCloseTo(a.theta[j] + u * (b.theta[j] - a.theta[j]), 12);
              else {
                expect(th[j]).toBeGreaterThanOrEqual(luxo.lower[j]);
                expect(th[j]).toBeLessThanOrEqual(luxo.upper[j]);
              }
            }
          }
        }
      }),
      { seed: 7, numRuns: 60 },
    );
  });

  it('goals: the shade and the foot on their straight lines, at G(u), within 1e-6: the IK converged on every frame (seed 11)', () => {
    let frames = 0,
      unconverged = 0,
      worstIk = 0;
    fc.assert(
      fc.property(animArb(['goals'], 3), (anim) => {
        const s = sampleAnimation(luxo, anim);
        for (let i = 0; i + 1 < anim.keys.length; i++) {
          const fa = s.keyFrames[i],
            fb = s.keyFrames[i + 1];
          const ea = referenceTreeFK(preset.spec, anim.keys[i].theta).effectors.map((e) =>
            position(e.frame),
          );
          const eb = referenceTreeFK(preset.spec, anim.keys[i + 1].theta).effectors.map((e) =>
            position(e.frame),
          );
          for (let f = fa + 1; f < fb; f++) {
            frames++;
            const u = (f - fa) / (fb - fa);
            const e = referenceTreeFK(
              preset.spec,
              s.thetas.subarray(f * n, (f + 1) * n),
            ).effectors.map((x) => position(x.frame));
            const off = Math.max(
              ...e.map((p, k) =>
                Math.hypot(...p.map((c, d) => c - ((1 - u) * ea[k][d] + u * eb[k][d]))),
              ),
            );
            // the reported error is the error measured here
            expect(Math.abs(off - s.ikError[f])).toBeLessThan(1e-9);
            worstIk = Math.max(worstIk, off);
            if (s.ikError[f] > 1e-6) unconverged++;
          }
        }
      }),
      { seed: 11, numRuns: 25 },
    );
    console.log(
      `luxo goals, random keys: ${frames} in-betweens, ${unconverged} with an IK error over 1e-6 (worst ${worstIk.toExponential(2)})`,
    );
    expect(unconverged).toBe(0);
    expect(frames).toBeGreaterThan(100);
  });

  it('every interp mixed: deterministic, and the key frames exact (seed 3)', () => {
    fc.assert(
      fc.property(animArb(KEY_INTERPOLATIONS, 4), (anim) => {
        const s = sampleAnimation(luxo, anim),
          t = sampleAnimation(luxo, anim);
        expect(Array.from(t.thetas)).toEqual(Array.from(s.thetas));
        anim.keys.forEach((k, i) =>
          expect(
            Array.from(s.thetas.subarray(s.keyFrames[i] * n, (s.keyFrames[i] + 1) * n)),
          ).toEqual([...k.theta]),
        );
      }),
      { seed: 3, numRuns: 20 },
    );
  });
});
