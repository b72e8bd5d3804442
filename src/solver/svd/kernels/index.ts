/**
 * The kernels registered by k: optional specialisations of the reference sweep (../reference.ts)
 * for one number of rows. A kernel runs sweeps on ws.w (k rows of length ell, whose largest entry
 * is at most 2¹⁰⁰ after the prescale), accumulating into ws.q, and sets ws.sweeps, ws.rotations,
 * ws.converged and ws.offnessBuffer as the reference does. It returns true when it is done
 * (converged, or MAX_SWEEPS), false when a row left the range it is written for: the reference
 * kernel then continues from the current rows and rotations. Each one is tested to agree with
 * the reference (tests/solver/svd-kernels.test.ts).
 */
import type { KernelName, SVDWorkspace } from '../workspace.ts';
import { jacobiSweeps3 } from './k3.ts';
import { jacobiSweeps6 } from './k6.ts';

export type Kernel = (ws: SVDWorkspace, ell: number) => boolean;

export interface RegisteredKernel {
  readonly name: KernelName;
  readonly run: Kernel;
}

/** k → its kernel. k = 3: the position rows of a spatial Jacobian; k = 6: a full 6×n Jacobian. */
export const KERNELS: ReadonlyMap<number, RegisteredKernel> = new Map([
  [3, { name: 'k3', run: jacobiSweeps3 }],
  [6, { name: 'k6', run: jacobiSweeps6 }],
]);

/** The same registry indexed by k (a faster lookup on every call than the Map). */
export const KERNEL_BY_K: readonly (RegisteredKernel | undefined)[] = Array.from(
  { length: 7 },
  (_, k) => KERNELS.get(k),
);

export { RING_POSITION_OF_RANK } from './k6.ts';
