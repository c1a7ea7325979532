#!/usr/bin/env python3
"""The arctangent polynomials of slerp's angle: fit and check.

`quat::atan_octant_f64` (f64 slerp):

Fits Q(s) = (atan(sqrt s)/sqrt s - 1)/s on [0, 1/4] by interpolation at Chebyshev
nodes in 60-digit arithmetic (mpmath), prints the coefficients rounded to f64 and the
polynomial's error, then runs the Rust function's operations in Python floats (IEEE f64, the
same order) against the exact arctangent and prints the worst error in ulps.

    python3 scripts/atan_fit.py            # needs mpmath (pip install mpmath)

`quat::atan_sqrt` (f32 slerp, evaluated in f64): P(r) = atan(sqrt r)/sqrt r on [0, 1], the
degree-12 interpolant at Chebyshev nodes, so that atan(sqrt r) = sqrt(r) P(r) needs no
reduction and no division but r's own; checked the same way in relative error:

    python3 scripts/atan_fit.py --sqrt
"""
import math
import random

import mpmath as mp

mp.mp.dps = 60
# u = y/x <= 1/2 below the split, |u| <= 1/3 above it (u = (y - x)/(x + y)).
SMAX = mp.mpf("0.25")
ARGS = __import__("sys").argv[1:]
SQRT = "--sqrt" in ARGS
ARGS = [a for a in ARGS if a != "--sqrt"]
DEGREE = int(ARGS[0]) if ARGS else (12 if SQRT else 11)


def q_exact(s):
    if s == 0:
        return mp.mpf(-1) / 3
    r = mp.sqrt(s)
    return (mp.atan(r) / r - 1) / s


def fit(n):
    nodes = [SMAX / 2 + SMAX / 2 * mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
    a = mp.matrix([[x**j for j in range(n + 1)] for x in nodes])
    c = mp.lu_solve(a, mp.matrix([q_exact(x) for x in nodes]))
    return [float(c[j]) for j in range(n + 1)]


def estrin(c, x):
    """quat::estrin's order of operations, for up to 16 coefficients."""
    n = len(c)
    pair = lambda i: c[i] + c[i + 1] * x if i + 1 < n else c[i]
    x2 = x * x
    quad = lambda i: pair(i) + pair(i + 2) * x2 if i + 2 < n else pair(i)
    if n <= 4:
        return quad(0)
    x4 = x2 * x2
    lo = quad(0) + quad(4) * x4
    if n <= 8:
        return lo
    hi = quad(8) + quad(12) * x4 if n > 12 else quad(8)
    return lo + hi * (x4 * x4)


PI_4_LO = 3.061616997868383e-17


def atan_octant_f64(q, y, x):
    k = 1.0 if y > 0.5 * x else 0.0
    u = (y - k * x) / (x + k * y)
    s = u * u
    return k * (math.pi / 4) + (u + (u * s * estrin(q, s) + k * PI_4_LO))


def ulps(v, exact):
    return abs(mp.mpf(v) - exact) / mp.mpf(math.ulp(float(exact)))


def main():
    q = fit(DEGREE)
    print("Q =", [repr(v) for v in q])
    worst = max(
        abs(s * (sum(mp.mpf(c) * s**j for j, c in enumerate(q)) - q_exact(s)))
        for s in (SMAX * i / 4000 for i in range(4001))
    )
    print(f"polynomial: |u s (Q - exact)| / |u| <= {mp.nstr(worst, 3)}")
    rng = random.Random(1)
    worst_ulps, at = 0, None
    for i in range(200_000):
        z = 1.02 * (i / 200_000 if i % 2 else rng.random())
        x = 2.0 ** rng.uniform(-30, 30)
        y = z * x
        got = atan_octant_f64(q, y, x)
        e = ulps(got, mp.atan2(y, x))
        if e > worst_ulps:
            worst_ulps, at = e, (y, x)
    print(f"atan_octant_f64: worst {mp.nstr(worst_ulps, 3)} ulps, at y, x = {at}")


def sqrt_exact(r):
    if r == 0:
        return mp.mpf(1)
    return mp.atan(mp.sqrt(r)) / mp.sqrt(r)


def fit_sqrt(n):
    nodes = [mp.mpf(1) / 2 + mp.mpf(1) / 2 * mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
    a = mp.matrix([[x**j for j in range(n + 1)] for x in nodes])
    c = mp.lu_solve(a, mp.matrix([sqrt_exact(x) for x in nodes]))
    return [float(c[j]) for j in range(n + 1)]


def main_sqrt():
    p = fit_sqrt(DEGREE)
    print("ATAN_SQRT =", [repr(v) for v in p])
    worst = max(
        abs(sum(mp.mpf(c) * r**j for j, c in enumerate(p)) / sqrt_exact(r) - 1)
        for r in (mp.mpf(i) / 4000 for i in range(4001))
    )
    print(f"polynomial: relative error <= {mp.nstr(worst, 3)}")
    rng = random.Random(1)
    worst_rel, at = 0, None
    for i in range(200_000):
        z = i / 200_000 if i % 2 else rng.random()
        x2 = 2.0 ** rng.uniform(-30, 30)
        y2 = z * x2
        r = y2 / x2
        got = math.sqrt(r) * estrin(p, r)
        exact = mp.atan2(mp.sqrt(y2), mp.sqrt(x2))
        e = abs(mp.mpf(got) / exact - 1) if exact else abs(mp.mpf(got))
        if e > worst_rel:
            worst_rel, at = e, (y2, x2)
    print(f"atan_sqrt: worst relative error {mp.nstr(worst_rel, 3)} (an f32 ulp is 6e-8), at y2, x2 = {at}")


if __name__ == "__main__":
    main_sqrt() if SQRT else main()
