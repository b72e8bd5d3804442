/**
 * The words of a tree's solve with several goals (the character page's): its status and its
 * settings, in describe.ts's words. A module of its own so that the pages without trees do not
 * load it. Pure TypeScript.
 */
import { MULTI_STALL_RELATIVE, MULTI_STALL_WINDOW, type OutOfReach } from '../solver/index.ts';
import { formatNumber, formatTick } from './format.ts';
import { type StatusText, describeStatus } from './describe.ts';
import type { IKState } from './ikModel.ts';

const f = (x: number) => formatNumber(x, { digits: 3 });

/** What describeTreeStatus reads: a tree's solve with several goals (the character page's state). */
export interface TreeStatusContext {
  readonly status: 'running' | 'converged' | 'unreachable' | 'stalled' | 'max-iterations';
  readonly effectors: readonly {
    readonly name: string;
    readonly status: 'reached' | 'not reached';
    readonly pinned: boolean;
    /** Provably out of reach (‖G − A‖ beyond the sum of the lengths along its path). */
    readonly beyondReach: boolean;
    /** Which test proves it (MultiRecord.reach): beyond the reach, inside a serial chain's least, off its plane. */
    readonly reach: OutOfReach;
  }[];
  readonly tolerance: number;
  readonly orientationTolerance: number;
}

/**
 * The status of several goals solved together, in the words of describeStatus (its short forms
 * begin the same way: iterating, converged, unreachable, stalled, stopped), with the test the tree
 * solver ran: every goal within the tolerance (a pinned one's orientation too); a goal provably
 * beyond reach when the solve stopped; MULTI_STALL_WINDOW iterations without the total error
 * falling by MULTI_STALL_RELATIVE; the iteration cap.
 */
export function describeTreeStatus(s: TreeStatusContext): StatusText {
  const K = s.effectors.length,
    reached = s.effectors.filter((e) => e.status === 'reached').length,
    pinned = s.effectors.some((e) => e.pinned);
  const within = `each within ${f(s.tolerance)} m${pinned ? `, a pinned one within ${f(s.orientationTolerance)} rad too` : ''}`;
  const count = `${reached} of ${K} goal${K === 1 ? '' : 's'} reached (${within})`;
  switch (s.status) {
    case 'running':
      return { code: 'running', short: 'iterating', sentence: `iterating: ${count}` };
    case 'converged':
      return {
        code: 'converged',
        short: 'converged',
        sentence: `converged: ${count}`,
      };
    case 'unreachable': {
      // each test in its own words (a serial chain's one goal may be inside its least reach, or off its plane)
      const named = (kind: OutOfReach) =>
        s.effectors.filter((e) => e.beyondReach && e.reach === kind).map((e) => e.name);
      const why = [
        [
          named('beyond-reach'),
          'farther from the first joint of its path than the lengths along the path add up to',
        ],
        [
          named('inside-reach'),
          'nearer the first joint than the chain can fold to (its least reach)',
        ],
        [named('off-plane'), 'off the plane the chain moves in'],
      ] as const;
      const reasons = why
        .filter(([names]) => names.length > 0)
        .map(([names, words]) => `the goal of ${names.join(' and ')} is ${words}`);
      return {
        code: 'unreachable',
        short: 'unreachable',
        sentence: `unreachable: ${reasons.join('; ')}, and the solve stopped approaching it; ${count}`,
      };
    }
    case 'stalled':
      return {
        code: 'stalled',
        short: 'stalled: no progress',
        sentence: `stalled: ${MULTI_STALL_WINDOW} iterations did not lower the total error by ${formatTick(MULTI_STALL_RELATIVE * 100)} %; ${count}`,
      };
    case 'max-iterations':
      return {
        code: 'max-iterations',
        short: 'stopped at the iteration cap',
        sentence: `stopped at the iteration cap: ${count}`,
      };
  }
}

/** Which iteration a tree runs: the lecture's DLS, or its safeguards by name (the character page's). */
export function describeTreeSettings(s: {
  readonly pinsFirst: boolean;
  readonly errorScaledDamping: boolean;
}): string {
  const on = [
    s.pinsFirst ? 'pins first (task priority)' : '',
    s.errorScaledDamping ? 'error-scaled damping' : '',
  ].filter(Boolean);
  return on.length
    ? `Safeguards on: ${on.join(', ')}.`
    : 'The lecture’s DLS, fixed λ, no safeguards.';
}

/** A model state's status in words, either goal form: the one goal's (describeStatus) or several's. */
export function describeModelStatus(s: IKState): StatusText {
  return s.form === 'several' ? describeTreeStatus(s) : describeStatus(s, s);
}
