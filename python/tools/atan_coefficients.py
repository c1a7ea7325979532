"""The coefficients of `atan` in python/src/fastmath.rs: a Chebyshev fit (mpmath, 50 digits)
of R(u) = (atan(√u)/√u − 1)/u on [0, tan²(π/8)], so that atan(w) = w + w·u·R(u) with u = w²;
the fit's error is 1.2e-18, far below the rounding of the coefficients to f64.

    python3 python/tools/atan_coefficients.py
"""

import mpmath as mp

mp.mp.dps = 50
top = mp.tan(mp.pi / 8) ** 2


def r(u):
    if u == 0:
        return mp.mpf(-1) / 3
    s = mp.sqrt(u)
    return (mp.atan(s) / s - 1) / u


poly, err = mp.chebyfit(r, [0, top], 12, error=True)
print(f"// fit error {mp.nstr(err, 3)}; highest degree first (Horner)")
for c in poly:
    print(f"    {float(c)!r},")
print("pi/4:", repr(float(mp.pi / 4)), repr(float(mp.pi / 4 - mp.mpf(float(mp.pi / 4)))))
print("pi/2:", repr(float(mp.pi / 2)), repr(float(mp.pi / 2 - mp.mpf(float(mp.pi / 2)))))
print("pi:", repr(float(mp.pi)), repr(float(mp.pi - mp.mpf(float(mp.pi)))))
print("tan(pi/8):", repr(float(mp.tan(mp.pi / 8))))
