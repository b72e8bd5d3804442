/**
 * One graded test matrix for the svd-accuracy plot:
 * from ../shared/data/graded-svd.json, case index 22 (seed 102): exact σ computed there in 50-digit arithmetic
 *
 * A = P1·D1·B·D2·P2 with B random and well conditioned, rows and columns scaled over many
 * decades: σ spans 0.52 down to 1.1·10⁻²¹. A backward-stable bidiagonalizing SVD is accurate only
 * to about ε·σ_max, so its small σ lose digits; one-sided Jacobi keeps every σ to a few ε
 * relative. Copied here (the page must not read ../shared at run time); the doubles are the
 * stored ones, written as shortest round-trip decimals, and the exact values are kept as the
 * 30-digit strings of `singularValues30`.
 */
export const GRADED_CASE = {
  index: 22,
  seed: 102,
  m: 4,
  n: 4,
  /** Row-major rows of A. */
  A: [
    [-9.04132754680093e-19, 6.176214745121038e-22, 5.09924898695367e-21, 4.537315279219116e-15],
    [4.801000367948196e-13, 1.844020280331053e-17, 2.0302759983107647e-15, -9.113430334684006e-11],
    [-5.893726353007951e-8, 4.136402895161473e-13, 3.039159602833829e-10, -2.1440001929881888e-5],
    [0.0008886675122994664, 8.0953947736467e-8, -9.83376824895811e-6, -0.5249793428182363],
  ] as const,
  /** The exact σ_i of the stored doubles, descending, 30 significant digits. */
  singularValues30: [
    '0.524980095500955500315548526435',
    '0.000000095232660268767879873339976729',
    '6.15116956216244591550869581757e-15',
    '1.084874724701825561666188914e-21',
  ] as const,
};
