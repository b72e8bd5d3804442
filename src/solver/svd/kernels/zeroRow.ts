/** Whether the ell entries of w from offset o are all exactly zero. */
export function isZeroRow(w: Float64Array, o: number, ell: number): boolean {
  for (let j = 0; j < ell; j++) if (w[o + j] !== 0) return false;
  return true;
}
