/**
 * Indices masked to 30 bits: offset + column then provably fits an int32, so the optimizer
 * drops the overflow checks from the inner loops (no workspace comes near 2³⁰ entries).
 */
export const INDEX_MASK = 0x3fffffff;
