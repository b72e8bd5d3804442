/**
 * The words the pages use for the solver's state: what a status means, stating the test the
 * solver actually ran with the numbers it ran it on, and which method and safeguards run.
 * Every page shows these sentences and no others. Pure TypeScript.
 */
import {
  DEFAULT_NEAR_SINGULAR_KAPPA,
  type IKMethod,
  SAFEGUARD_INFO,
  STALL_RELATIVE,
  STALL_WINDOW,
  UNREACHABLE_COSINE,
  type Safeguard,
  distanceFromAnchor,
  reachBounds,
} from '../solver/index.ts';
import { METHOD_NAMES } from './options.ts';
import { formatNumber, formatTick, subscript } from './format.ts';
import type { ArmState, IKState } from './ikModel.ts';

export interface StatusText {
  /** running, converged, unreachable, stalled, max-iterations. */
  readonly code: ArmState['status'];
  /** A few words: "converged", "unreachable", "stalled at a singularity", … */
  readonly short: string;
  /** One sentence: the test and its numbers. */
  readonly sentence: string;
}

const f = (x: number) => formatNumber(x, { digits: 3 });

/** The status of an arm (the main one, or the ghost with the main state as context). */
export function describeStatus(
  arm: ArmState,
  context: Pick<IKState, 'chain' | 'goal' | 'tolerance' | 'outOfReach'>,
): StatusText {
  const rec = arm.record,
    err = rec.positionError,
    chain = context.chain;
  const iters = `${arm.iterations} iteration${arm.iterations === 1 ? '' : 's'}${arm.restarts ? `, ${arm.restarts} restart${arm.restarts === 1 ? '' : 's'}` : ''}`;
  if (arm.error !== null)
    return {
      code: arm.status,
      short: 'stopped by a solver error',
      sentence: `stopped by a solver error after ${iters} (${arm.error}); the pose shown is the last good one. Move the goal, change a setting or press Reset to start again, and please report it.`,
    };
  switch (arm.status) {
    case 'running':
      if (!context.goal) return { code: 'running', short: '', sentence: '' };
      return {
        code: 'running',
        short: 'iterating',
        sentence: `iterating: ‖G − E‖ = ${f(err)}, above the tolerance ${f(context.tolerance)} (${iters} so far)`,
      };
    case 'converged':
      return {
        code: 'converged',
        short: 'converged',
        sentence: `converged: ‖G − E‖ = ${f(err)} is below the tolerance ${f(context.tolerance)} (${iters})`,
      };
    case 'max-iterations':
      return {
        code: 'max-iterations',
        short: 'stopped at the iteration cap',
        sentence: `stopped at the iteration cap after ${iters}: ‖G − E‖ = ${f(err)} is still above the tolerance ${f(context.tolerance)}`,
      };
    case 'unreachable': {
      const b = reachBounds(chain),
        d = context.goal ? distanceFromAnchor(chain, context.goal) : NaN;
      const why =
        context.outOfReach === 'inside-reach'
          ? `‖G − P₁‖ = ${f(d)} is less than the chain’s least reach ${f(b.inner)}`
          : context.outOfReach === 'off-plane'
            ? 'G is off the plane the chain moves in'
            : `‖G − P₁‖ = ${f(d)} is more than the chain’s greatest reach ${f(b.outer)}`;
      const stopped =
        arm.stopTest === 'extended'
          ? `the arm is fully extended toward G (every joint moves E across G − E: ‖Jᵀê‖ ≤ ${formatTick(UNREACHABLE_COSINE)}·‖J‖)`
          : arm.stopTest === 'iteration-cap'
            ? 'the iteration cap was reached'
            : arm.stopTest === 'no-descent'
              ? 'no step could lower ‖G − E‖'
              : `${STALL_WINDOW} iterations did not lower ‖G − E‖`;
      // how near any pose can come (‖G − E‖ ≥ ‖G − P₁‖ − ‖E − P₁‖ ≥ the gap to the reach: a bound,
      // attained by a stretched arm without limits in the way), and how far this arm stopped
      // beyond it: a pseudoinverse arm can stop folded (it said "the closest ‖G − E‖ here is
      // 1.89" where a stretched arm comes within 0.069)
      const gap =
        context.outOfReach === 'inside-reach'
          ? b.inner - d
          : context.outOfReach === 'off-plane'
            ? NaN
            : d - b.outer;
      const near = Number.isFinite(gap) ? `, so no pose brings E nearer to G than ${f(gap)}` : '';
      const here = !Number.isFinite(gap)
        ? `; ‖G − E‖ = ${f(err)} here`
        : err <= gap * (1 + 1e-3) + context.tolerance
          ? `; this arm is as near as a pose gets (‖G − E‖ = ${f(err)})`
          : `; this arm stopped ${f(err - gap)} farther than that bound (‖G − E‖ = ${f(err)})${
              !rec.nearSingular
                ? ''
                : arm.method === 'pinv'
                  ? `: near a singularity (κ = ${f(rec.kappa)}) the pseudoinverse’s gains 1/σ blow up, and its steps jump about instead of closing in (damping holds them)`
                  : `, near a singularity (κ = ${f(rec.kappa)})`
            }`;
      return {
        code: 'unreachable',
        short: 'unreachable',
        sentence: `unreachable: ${why}${near}, and ${stopped}${here}`,
      };
    }
    case 'stalled': {
      const test =
        arm.stopTest === 'no-descent'
          ? 'no step lowered ‖G − E‖ (step rejection gave up)'
          : `${STALL_WINDOW} iterations did not lower ‖G − E‖ by ${formatTick(STALL_RELATIVE * 100)} %`;
      if (arm.stallCause === 'joint-limit') {
        const j = arm.limitJoint;
        const named =
          j >= 0 && chain.jointNames[j] !== `θ${j + 1}` ? ` (${chain.jointNames[j]})` : '';
        const name = j >= 0 ? `θ${subscript(j + 1)}${named}` : 'a joint';
        return {
          code: 'stalled',
          short: 'stalled at a joint limit',
          sentence: `stalled at a joint limit: ${test}; ${name} is at its limit and the error would have it go further (‖G − E‖ = ${f(err)})`,
        };
      }
      if (arm.stallCause === 'singularity') {
        return {
          code: 'stalled',
          short: 'stalled at a singularity',
          sentence: `stalled at a singularity: ${test}, and κ exceeded ${formatTick(DEFAULT_NEAR_SINGULAR_KAPPA)} meanwhile (κ = ${f(rec.kappa)} now): J has no useful direction toward G (‖G − E‖ = ${f(err)})`,
        };
      }
      return {
        code: 'stalled',
        short: 'stalled in a local minimum',
        sentence: `stalled in a local minimum: ${test}, with no joint held at a limit and J well conditioned (κ = ${f(rec.kappa)}; ‖G − E‖ = ${f(err)})`,
      };
    }
  }
}

/** The safeguards of a list that act on a method (all of them when no method is given). */
export function safeguardsActing(safeguards: readonly Safeguard[], method?: IKMethod): Safeguard[] {
  return safeguards.filter(
    (s) => method === undefined || SAFEGUARD_INFO[s].methods.includes(method),
  );
}

/**
 * Which iteration runs: "the lecture’s iteration (no safeguards)", or "safeguards on: …" with
 * the names of those that act on the method.
 */
export function describeSafeguards(safeguards: readonly Safeguard[], method?: IKMethod): string {
  const on = safeguardsActing(safeguards, method);
  if (on.length === 0) return 'the lecture’s iteration (no safeguards)';
  return `safeguards on: ${on.map((s) => SAFEGUARD_INFO[s].label).join(', ')}`;
}

/** The method (with its λ), then describeSafeguards: the caption line of a figure, a panel's summary. */
export function describeSettings(o: {
  method?: IKMethod;
  lambda?: number;
  safeguards: readonly Safeguard[];
}): string {
  const method =
    o.method === undefined
      ? ''
      : `${METHOD_NAMES[o.method]}${o.method === 'dls' && o.lambda !== undefined ? ` (λ = ${formatTick(o.lambda)}${o.safeguards.includes('variable-damping') ? ' at most' : ''})` : ''}; `;
  return `${method}${describeSafeguards(o.safeguards, o.method)}`;
}

/**
 * The λ a panel shows as "used": the last step's; before any step, the next step's; with no
 * step at all, the λ set. `reason` says why it differs from the λ set, from the safeguards.
 */
export function lambdaShown(
  s: Pick<IKState, 'method' | 'lambda' | 'safeguards' | 'lastStep' | 'record' | 'status'>,
): { value: number; of: 'last step' | 'next step' | 'set'; reason: string } {
  const of = s.lastStep ? 'last step' : s.status === 'running' ? 'next step' : 'set';
  const value = s.lastStep
    ? s.lastStep.lambda
    : s.status === 'running'
      ? s.record.lambda
      : s.method === 'dls'
        ? s.lambda
        : 0;
  let reason = '';
  if (s.method === 'dls' && of !== 'set') {
    if (value > s.lambda * (1 + 1e-9)) reason = 'raised by the joint-step limit';
    else if (value < s.lambda * (1 - 1e-9)) {
      const v = s.safeguards.includes('variable-damping'),
        e = s.safeguards.includes('error-scaled-damping');
      reason =
        v && e
          ? 'variable and error-scaled damping'
          : v
            ? 'variable damping'
            : e
              ? 'error-scaled damping'
              : '';
    }
  } else if (of === 'set' && s.method === 'dls') reason = 'as set; no step taken';
  return { value, of, reason };
}
