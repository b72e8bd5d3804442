import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { twoLinkAnnulus, twoLinkIK } from '../../src/solver/analytic.ts';
import { createChain } from '../../src/solver/chain.ts';
import { forwardKinematics } from '../../src/solver/kinematics.ts';
import { presets } from '../../src/solver/presets.ts';

// The lecture's arm (slide "Inverse Kinematics": l_1, l_2), as presets.planar2 builds it.
const L1 = 1,
  L2 = 0.7;
const planar2 = createChain(presets.planar2().spec);

/** The lecture's formulas x = l1 cos θ1 + l2 cos(θ1+θ2), y = l1 sin θ1 + l2 sin(θ1+θ2). */
const lectureFK = (l1: number, l2: number, t1: number, t2: number) => [
  l1 * Math.cos(t1) + l2 * Math.cos(t1 + t2),
  l1 * Math.sin(t1) + l2 * Math.sin(t1 + t2),
];

function expectFinite(...xs: number[]) {
  for (const x of xs) expect(Number.isFinite(x)).toBe(true);
}

describe('twoLinkIK: the analytic IK of the two-link arm', () => {
  it("both solutions reach the goal through the solver's own forward kinematics (presets.planar2)", () => {
    for (const [x, y] of [
      [1.2, 0.6],
      [0.5, -0.9],
      [-1.1, 0.2],
      [0, 1],
      [0.31, 0],
      [-1.69, 0.01],
    ]) {
      const s = twoLinkIK(L1, L2, x, y);
      expect(s).not.toBeNull();
      for (const sol of [s!.elbowUp, s!.elbowDown]) {
        const p = forwardKinematics(planar2, [sol.theta1, sol.theta2]).position;
        expect(Math.abs(p[0] - x)).toBeLessThan(1e-14);
        expect(Math.abs(p[1] - y)).toBeLessThan(1e-14);
        expect(Math.abs(p[2])).toBeLessThan(1e-15);
      }
      expect(s!.elbowUp.theta2).toBeLessThanOrEqual(0);
      expect(s!.elbowDown.theta2).toBeGreaterThanOrEqual(0);
      expect(s!.r).toBe(Math.hypot(x, y));
    }
  });

  it('elbow up puts the elbow on the counter-clockwise side of the base→goal line (above it for a goal to the right)', () => {
    const s = twoLinkIK(L1, L2, 1.2, 0)!;
    const up = forwardKinematics(planar2, [s.elbowUp.theta1, s.elbowUp.theta2]).frames[1];
    const down = forwardKinematics(planar2, [s.elbowDown.theta1, s.elbowDown.theta2]).frames[1];
    expect(up[13]).toBeGreaterThan(0); // elbow P_2 (origin of joint 2), y
    expect(down[13]).toBeLessThan(0);
    // mirror images about the x axis
    expect(s.elbowUp.theta1).toBeCloseTo(-s.elbowDown.theta1, 15);
  });

  it('the outer circle r = l1 + l2: one solution, θ2 = 0 exactly (the straight arm)', () => {
    const s = twoLinkIK(L1, L2, L1 + L2, 0)!;
    expect(s.boundary).toBe('outer');
    expect(s.elbowUp).toEqual(s.elbowDown);
    expect(s.elbowDown.theta2).toBe(0);
    expect(s.elbowDown.theta1).toBe(0);
    const t = Math.PI / 3,
      x = (L1 + L2) * Math.cos(t),
      y = (L1 + L2) * Math.sin(t);
    const r = twoLinkIK(L1, L2, x, y);
    // Math.hypot(x, y) may land one ulp either side of 1.7: either no solution or the boundary one
    if (r) {
      expectFinite(r.elbowDown.theta1, r.elbowDown.theta2);
      expect(Math.abs(r.elbowDown.theta1 - t)).toBeLessThan(1e-7);
      expect(Math.abs(r.elbowDown.theta2)).toBeLessThan(1e-7);
    }
  });

  it('the inner circle r = |l1 − l2|: θ2 = π exactly (the folded arm)', () => {
    const s = twoLinkIK(L1, L2, 0, -(L1 - L2))!;
    expect(s).not.toBeNull();
    expect(s.boundary).toBe('inner');
    expect(s.elbowDown.theta2).toBe(Math.PI);
    const [x, y] = lectureFK(L1, L2, s.elbowDown.theta1, s.elbowDown.theta2);
    expect(Math.abs(x)).toBeLessThan(1e-15);
    expect(Math.abs(y + (L1 - L2))).toBeLessThan(1e-15);
  });

  it('r = 0: no solution unless l1 = l2, then θ2 = π with θ1 free (0 returned); never NaN', () => {
    expect(twoLinkIK(L1, L2, 0, 0)).toBeNull();
    for (const [x, y] of [
      [0, 0],
      [-0, 0],
      [0, -0],
      [-0, -0],
    ]) {
      const s = twoLinkIK(0.8, 0.8, x, y)!;
      expect(s.theta1Free).toBe(true);
      expect(s.boundary).toBe('inner');
      expect(s.elbowUp.theta1).toBe(0);
      expect(s.elbowUp.theta2).toBe(Math.PI);
      const [px, py] = lectureFK(0.8, 0.8, s.elbowUp.theta1, s.elbowUp.theta2);
      expect(Math.hypot(px, py)).toBeLessThan(1e-15);
    }
    const tiny = twoLinkIK(0.8, 0.8, 1e-300, 0)!;
    expectFinite(
      tiny.elbowUp.theta1,
      tiny.elbowUp.theta2,
      tiny.elbowDown.theta1,
      tiny.elbowDown.theta2,
    );
  });

  it('outside the annulus: null (beyond the reach, and inside the hole)', () => {
    expect(twoLinkIK(L1, L2, 1.7000000001, 0)).toBeNull();
    expect(twoLinkIK(L1, L2, 2, 2)).toBeNull();
    expect(twoLinkIK(L1, L2, 0.1, 0.1)).toBeNull();
    expect(twoLinkIK(L1, L2, 0, 0.2999999)).toBeNull();
    expect(twoLinkAnnulus(L1, L2)).toEqual({ inner: Math.abs(L1 - L2), outer: L1 + L2 });
  });

  it('rejects bad input with a RangeError naming it', () => {
    expect(() => twoLinkIK(0, 1, 1, 0)).toThrow(/l1/);
    expect(() => twoLinkIK(1, -1, 1, 0)).toThrow(/l2/);
    expect(() => twoLinkIK(1, Infinity, 1, 0)).toThrow(/l2/);
    expect(() => twoLinkIK(1, 1, NaN, 0)).toThrow(/goal/);
  });

  it('property: FK(IK(P)) = P for P in the annulus, and IK(FK(Θ)) contains Θ (fast-check, seed 1807)', () => {
    const seed = 1807;
    console.log(`fast-check seed ${seed}`);
    const len = fc.double({ min: 0.05, max: 5, noNaN: true });
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(len, len, unit, angle, (l1, l2, u, a) => {
        const { inner, outer } = twoLinkAnnulus(l1, l2);
        const r = inner + u * (outer - inner);
        const x = r * Math.cos(a),
          y = r * Math.sin(a);
        const s = twoLinkIK(l1, l2, x, y);
        if (!s) {
          // only when rounding put hypot(x, y) just outside the annulus
          const h = Math.hypot(x, y);
          expect(h > outer || h < inner).toBe(true);
          expect(Math.min(Math.abs(h - outer), Math.abs(h - inner))).toBeLessThan(1e-14 * outer);
          return;
        }
        for (const sol of [s.elbowUp, s.elbowDown]) {
          expectFinite(sol.theta1, sol.theta2);
          expect(sol.theta1).toBeGreaterThan(-Math.PI - 1e-15);
          expect(sol.theta1).toBeLessThanOrEqual(Math.PI);
          const [px, py] = lectureFK(l1, l2, sol.theta1, sol.theta2);
          expect(Math.hypot(px - x, py - y)).toBeLessThan(1e-13 * outer);
        }
      }),
      { seed, numRuns: 500 },
    );
    fc.assert(
      fc.property(angle, angle, (t1, t2) => {
        const p = forwardKinematics(planar2, [t1, t2]).position;
        const s = twoLinkIK(L1, L2, p[0], p[1]);
        if (!s) return; // |sin θ2| tiny: FK can round just outside the annulus
        const sol = t2 >= 0 ? s.elbowDown : s.elbowUp;
        const d = Math.abs(sol.theta2 - t2);
        // θ2 is ill-conditioned only near θ2 = 0 and ±π (the circles): δθ2 ≈ δr/(l1 l2 |sin θ2|)
        if (Math.abs(Math.sin(t2)) > 1e-3) {
          expect(d).toBeLessThan(1e-10);
          const dt1 = Math.abs(Math.atan2(Math.sin(sol.theta1 - t1), Math.cos(sol.theta1 - t1)));
          expect(dt1).toBeLessThan(1e-10);
        }
      }),
      { seed, numRuns: 500 },
    );
  });
});
