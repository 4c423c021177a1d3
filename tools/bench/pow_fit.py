#!/usr/bin/env python3
"""pow_fit.py: the polynomial coefficients of tools/bench/float_tuned.c's power
x^y = 2^(y log2 x), fitted here by the Remez exchange algorithm (mpmath, 40
digits), minimising the *relative* error:

  log2(m) = u * L(u),  u = m - 1,  m in [sqrt(1/2), sqrt(2))   (degree DL)
  2^f     = E(f),      f in [0, 1)                             (degree DE)

Prints the coefficients as C float literals (17 significant digits; the C
compiler rounds them to float) and the fit's relative error in exact
arithmetic. The float evaluation adds its own rounding: bench_accuracy.c
measures the power as compiled. Usage: python3 tools/bench/pow_fit.py [DL DE]
"""
import sys
from mpmath import mp, mpf, log, sqrt, matrix, lu_solve, cos, pi

mp.dps = 40


def remez(g, a, b, deg, iters=30):
    """coefficients c[0..deg] of the polynomial p minimising max |p/g - 1| on [a, b]"""
    n = deg + 2
    xs = [(a + b) / 2 + (b - a) / 2 * cos(pi * (n - 1 - i) / (n - 1)) for i in range(n)]
    grid = [a + (b - a) * k / 4000 for k in range(4001)]
    for _ in range(iters):
        A = matrix(n, n)
        rhs = matrix(n, 1)
        for i, x in enumerate(xs):
            for j in range(deg + 1):
                A[i, j] = x ** j
            A[i, deg + 1] = (-1) ** i * g(x)
            rhs[i] = g(x)
        sol = lu_solve(A, rhs)
        c = [sol[j] for j in range(deg + 1)]

        def err(x):
            return sum(cj * x ** j for j, cj in enumerate(c)) / g(x) - 1
        # new reference: the extremum of each sign-alternating run of the error
        e = [err(x) for x in grid]
        ext, cur = [], 0
        for k in range(1, len(grid)):
            if (e[k] > 0) != (e[cur] > 0):
                ext.append(cur)
                cur = k
            elif abs(e[k]) > abs(e[cur]):
                cur = k
        ext.append(cur)
        while len(ext) > n:  # drop the smaller end
            if abs(e[ext[0]]) < abs(e[ext[-1]]):
                ext.pop(0)
            else:
                ext.pop()
        if len(ext) < n:
            break
        xs = [grid[k] for k in ext]
    return c, max(abs(v) for v in e)


def main():
    dl, de = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) == 3 else (8, 5)
    lo, hi = sqrt(mpf(1) / 2) - 1, sqrt(mpf(2)) - 1

    def lg(u):  # log2(1 + u) / u, continuous at 0
        return 1 / log(2) if u == 0 else log(1 + u) / log(2) / u
    cl, el = remez(lg, lo, hi, dl)
    ce, ee = remez(lambda f: mpf(2) ** f, mpf(0), mpf(1), de)
    print('/* log2(1+u)/u on [sqrt(1/2)-1, sqrt(2)-1), degree %d, relative error %.2g */' % (dl, float(el)))
    print(', '.join('%.17gf' % float(x) for x in cl))
    print('/* 2^f on [0, 1), degree %d, relative error %.2g */' % (de, float(ee)))
    print(', '.join('%.17gf' % float(x) for x in ce))


if __name__ == '__main__':
    main()
