/**
 * The analytic inverse kinematics of the lecture's two-link planar arm: given l₁, l₂ and a goal
 * P = (x, y), find θ₁, θ₂ with
 *     x = l₁ cos θ₁ + l₂ cos(θ₁ + θ₂),   y = l₁ sin θ₁ + l₂ sin(θ₁ + θ₂).
 *
 * With r = ‖P‖, the law of cosines gives cos θ₂ = (r² − l₁² − l₂²)/(2 l₁ l₂). Written that way
 * it loses every digit near the edges of the reachable annulus |l₁ − l₂| ≤ r ≤ l₁ + l₂ (and
 * acos of 1 + ε is NaN). The half-angle form used here is exact there:
 *     tan²(θ₂/2) = (1 − cos θ₂)/(1 + cos θ₂) = (l₁+l₂−r)(l₁+l₂+r) / ((r−d)(r+d)),  d = |l₁ − l₂|,
 *     θ₂ = ±2·atan2(√((l₁+l₂−r)(l₁+l₂+r)), √((r−d)(r+d))),
 * so θ₂ = 0 exactly on the outer circle (the straight arm) and θ₂ = π exactly on the inner one
 * (the folded arm). Then
 *     θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂).
 *
 * The two solutions: θ₂ ≤ 0 is "elbow up" (the elbow on the counter-clockwise side of the line
 * from the base to P, above it when P is to the right of the base), θ₂ ≥ 0 "elbow down"
 * (Spong's convention). On either circle they coincide. Pure TypeScript.
 */

export interface TwoLinkSolution {
  /** rad, in (−π, π]. */
  readonly theta1: number;
  /** rad, in [−π, π]. */
  readonly theta2: number;
}

export interface TwoLinkIKResult {
  /** θ₂ ≤ 0: the elbow on the counter-clockwise side of the line from the base to P. */
  readonly elbowUp: TwoLinkSolution;
  /** θ₂ ≥ 0: the elbow on the clockwise side. */
  readonly elbowDown: TwoLinkSolution;
  /** r = ‖P‖. */
  readonly r: number;
  /** 'outer': r = l₁ + l₂ (straight arm), 'inner': r = |l₁ − l₂| (folded arm); the two solutions coincide. */
  readonly boundary: 'outer' | 'inner' | null;
  /**
   * True when P is the base and l₁ = l₂: every θ₁ works with θ₂ = π (θ₁ = 0 is returned).
   */
  readonly theta1Free: boolean;
}

/** The reachable annulus of a two-link arm: inner ≤ r ≤ outer. */
export function twoLinkAnnulus(l1: number, l2: number): { inner: number; outer: number } {
  checkLengths(l1, l2);
  return { inner: Math.abs(l1 - l2), outer: l1 + l2 };
}

function checkLengths(l1: number, l2: number): void {
  if (!(Number.isFinite(l1) && l1 > 0))
    throw new RangeError(`twoLinkIK: l1 must be a finite length > 0 (got ${String(l1)})`);
  if (!(Number.isFinite(l2) && l2 > 0))
    throw new RangeError(`twoLinkIK: l2 must be a finite length > 0 (got ${String(l2)})`);
}

/** Wrap an angle into (−π, π]. */
function wrap(a: number): number {
  if (a > -Math.PI && a <= Math.PI) return a;
  const t = a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
  return t === -Math.PI ? Math.PI : t;
}

/**
 * Both solutions of the two-link IK, or null when P lies outside the annulus
 * |l₁ − l₂| ≤ r ≤ l₁ + l₂ (r compared in floating point exactly as computed by Math.hypot).
 * Never NaN. Throws a RangeError for lengths that are not finite and > 0, or a goal that is not
 * finite.
 */
export function twoLinkIK(l1: number, l2: number, x: number, y: number): TwoLinkIKResult | null {
  checkLengths(l1, l2);
  if (!Number.isFinite(x) || !Number.isFinite(y))
    throw new RangeError(`twoLinkIK: the goal must be finite (got ${String(x)}, ${String(y)})`);
  const r = Math.hypot(x, y);
  const outer = l1 + l2,
    inner = Math.abs(l1 - l2);
  if (r > outer || r < inner) return null;
  // tan(θ₂/2) = √((outer − r)(outer + r)) / √((r − inner)(r + inner)), both factors ≥ 0 here
  const num = Math.sqrt((outer - r) * (outer + r));
  const den = Math.sqrt((r - inner) * (r + inner));
  const t2 = 2 * Math.atan2(num, den); // in [0, π]
  const boundary = num === 0 ? 'outer' : den === 0 ? 'inner' : null;
  const theta1Free = r === 0;
  const phi = theta1Free ? 0 : Math.atan2(y, x);
  const solve = (theta2: number): TwoLinkSolution => {
    // angle of the end effector as seen from the first link: atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂);
    // at r = 0 (l₁ = l₂, θ₂ = π) any θ₁ works and 0 is returned
    const theta1 = theta1Free
      ? 0
      : wrap(phi - Math.atan2(l2 * Math.sin(theta2), l1 + l2 * Math.cos(theta2)));
    return { theta1: theta1 === 0 ? 0 : theta1, theta2 };
  };
  // on a boundary the two coincide: return the same numbers twice (θ₂ = 0 or π, not ±)
  const down = solve(t2);
  const up = boundary ? down : solve(-t2);
  return { elbowUp: up, elbowDown: down, r, boundary, theta1Free };
}
