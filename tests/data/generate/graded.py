#!/usr/bin/env python3
"""
Generates this project's own graded SVD test sets, the same way as ../shared/data (see its README):
A = P1 · D1 · B · D2 · P2 with B a random Gaussian matrix (condition number below 100), D1 and D2
diagonal with log-uniform entries spread across the given number of decades, P1 and P2 random
permutations. The exact singular values of the stored doubles are computed with mpmath in 250-digit
arithmetic and kept to 30 significant digits.

Run from the repository root (needs python3 and mpmath; the tests only read the JSON it writes):
    python3 tests/data/generate/graded.py
It writes tests/data/graded-svd-own.json (shapes of every SVD path, the k = 3 and k = 6 kernels
included) and tests/data/range-svd.json (matrices whose singular values span the whole double range).
"""
import json
import random

import mpmath

DIGITS = 250


def exact_sigma(a, digits=DIGITS):
    """Singular values of the matrix of doubles `a` (list of rows), descending, in `digits`-digit arithmetic."""
    mpmath.mp.dps = digits
    m, n = len(a), len(a[0])
    big = mpmath.matrix(m, n)
    for i in range(m):
        for j in range(n):
            big[i, j] = mpmath.mpf(a[i][j])
    # σ² are the eigenvalues of the k×k Gram matrix of the short side; the Gram matrix is formed
    # exactly at this precision (a product of two doubles has 106 bits), so nothing is lost.
    at = big.T
    g = big * at if m <= n else at * big
    ev = mpmath.eigsy(g, eigvals_only=True)
    s = sorted((mpmath.sqrt(max(x, 0)) for x in ev), reverse=True)
    return s


def condition(b):
    s = exact_sigma(b)
    return s[0] / s[-1] if s[-1] > 0 else mpmath.inf


def graded(rng, m, n, decades_rows, decades_cols):
    while True:
        b = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(m)]
        if condition(b) < 100:
            break
    d1 = [10 ** rng.uniform(-decades_rows / 2, decades_rows / 2) for _ in range(m)]
    d2 = [10 ** rng.uniform(-decades_cols / 2, decades_cols / 2) for _ in range(n)]
    a = [[d1[i] * b[i][j] * d2[j] for j in range(n)] for i in range(m)]
    rng.shuffle(a)
    perm = list(range(n))
    rng.shuffle(perm)
    return [[row[perm[j]] for j in range(n)] for row in a]


def case(seed, a, note=None, digits=DIGITS):
    s = exact_sigma(a, digits)
    out = {
        'seed': seed,
        'm': len(a),
        'n': len(a[0]),
        'A': a,
        'singularValues': [float(x) for x in s],
        'singularValues30': [mpmath.nstr(x, 30, min_fixed=1, max_fixed=0) if x != 0 else '0' for x in s],
    }
    if note:
        out['note'] = note
    return out


def own_set():
    rng = random.Random(20261217)
    shapes = [(2, 2), (3, 3), (4, 4), (3, 7), (7, 3), (6, 7), (7, 6), (6, 12), (6, 20), (20, 6), (6, 6),
              (3, 8), (3, 10), (4, 10), (5, 13), (13, 5), (3, 24), (24, 3), (2, 9), (8, 8), (6, 40), (3, 60)]
    cases = []
    seed = 1000
    for (m, n) in shapes:
        for decades in (2, 6, 12, 20, 40):
            seed += 1
            cases.append(case(seed, graded(rng, m, n, decades, decades)))
    return cases


def range_set():
    """Singular values across the whole double range: every exact σ here is a normal double."""
    rng = random.Random(20261218)
    cases = []
    seed = 2000

    def add(a, note):
        # σ² spans up to 1232 decades here: 1400 digits keep the smallest exact to 30 digits
        nonlocal seed
        seed += 1
        c = case(seed, a, note, 1400)
        for x in c['singularValues']:
            assert 2.2250738585072014e-308 <= x <= 1.7976931348623157e308, (note, x)
        cases.append(c)

    def near_overflow(m, n, note):
        while True:
            b = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(m)]
            if condition(b) < 100:
                break
        s1 = float(exact_sigma(b)[0])
        add([[x * (1.7e308 / s1) for x in row] for row in b], note)

    add([[1.0, 0.0], [0.0, 1e-200]], 'diag(1, 1e-200)')
    add([[1e300, 0.0], [0.0, 1e-300]], 'diag(1e300, 1e-300)')
    add([[1.2e308, 0.3e308], [-0.5e308, 1.0e308]], 'entries near the overflow threshold')
    near_overflow(2, 3, 'σ_1 = 1.7e308, 2×3')
    near_overflow(3, 7, 'σ_1 = 1.7e308, 3×7')
    near_overflow(6, 7, 'σ_1 = 1.7e308, 6×7')
    add([[3e-308, 1e-307], [2e-307, -1e-307]], 'entries near the underflow threshold')
    for scales in ((1e-50, 1.0, 1e50), (1e-150, 1.0, 1e150), (1e-300, 1.0, 1e300), (1e-100, 1e-200, 1e-300)):
        for t in range(2):
            while True:
                b = [[rng.gauss(0, 1) for _ in range(3)] for _ in range(3)]
                if condition(b) < 100:
                    break
            add([[scales[i] * b[i][j] for j in range(3)] for i in range(3)], f'3×3, rows scaled {scales}')
            add([[b[i][j] * scales[j] for j in range(3)] for i in range(3)], f'3×3, columns scaled {scales}')
    for (m, n) in ((3, 7), (6, 7), (4, 12), (6, 20), (3, 40)):
        for t in range(2):
            while True:
                b = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(m)]
                if condition(b) < 100:
                    break
            e = [rng.uniform(-290, 290) for _ in range(m)]
            add([[10 ** e[i] * b[i][j] for j in range(n)] for i in range(m)], f'{m}×{n}, rows scaled across 580 decades')
            add([[b[j][i] * 10 ** e[j] for j in range(m)] for i in range(n)], f'{n}×{m}, columns scaled across 580 decades')
    return cases


def self_check():
    """The method reproduces ../shared/data/graded-svd-wide.json's 30-digit truth, when that file is present."""
    try:
        shared = json.load(open('../shared/data/graded-svd-wide.json'))['cases']
    except OSError:
        return
    worst = 0
    for c in shared[::8]:
        for x, t in zip(exact_sigma(c['A']), c['singularValues30']):
            worst = max(worst, abs(x - mpmath.mpf(t)) / mpmath.mpf(t))
    print('self-check against ../shared/data/graded-svd-wide.json: worst relative difference', mpmath.nstr(worst, 3))
    assert worst < 1e-28


if __name__ == '__main__':
    self_check()
    about_own = ('Row-major m x n graded matrices A = P1 D1 B D2 P2 (B Gaussian, condition below 100; D1, D2 '
                 'log-uniform across 2 to 40 decades each), of every shape the SVD treats differently. '
                 'singularValues are exact singular values of the stored doubles (250-digit arithmetic, rounded). '
                 'Generated by tests/data/generate/graded.py, seed 20261217.')
    about_range = ('Row-major matrices whose exact singular values span the whole double range (each a normal double). '
                   'Exact singular values of the stored doubles (250-digit arithmetic). '
                   'Generated by tests/data/generate/graded.py, seed 20261218.')
    with open('tests/data/graded-svd-own.json', 'w') as f:
        json.dump({'about': about_own, 'cases': own_set()}, f)
    with open('tests/data/range-svd.json', 'w') as f:
        json.dump({'about': about_range, 'cases': range_set()}, f)
