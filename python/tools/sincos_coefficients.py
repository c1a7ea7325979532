"""The coefficients of `sin_cos` in python/src/fastmath.rs: Chebyshev fits (mpmath, 50 digits)
on z = r² ∈ [0, (π/4 + 1e-9)²] of S(z) = (sin r − r)/r³ and C(z) = (cos r − 1 + z/2)/z², so that
sin r = r + r·z·S(z) and cos r = (1 − z/2) + z²·C(z); and π/2 in three parts for the reduction
r = x − k·π/2 (the first two of 33 bits, so that k·P₁ and k·P₂ are exact for |k| < 2²⁰).

    python3 python/tools/sincos_coefficients.py
"""

import mpmath as mp

mp.mp.dps = 50
top = (mp.pi / 4 + mp.mpf("1e-9")) ** 2


def s(z):
    if z == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(z)
    return (mp.sin(r) - r) / (r * z)


def c(z):
    if z == 0:
        return mp.mpf(1) / 24
    r = mp.sqrt(z)
    return (mp.cos(r) - 1 + z / 2) / (z * z)


for name, f, degree in (("S", s, 7), ("C", c, 7)):
    poly, err = mp.chebyfit(f, [0, top], degree, error=True)
    print(f"// {name}: fit error {mp.nstr(err, 3)}; highest degree first")
    for k in poly:
        print(f"    {float(k)!r},")


def bits(x, n):
    """x rounded to n significant bits."""
    m, e = mp.frexp(x)
    return mp.ldexp(mp.nint(m * 2**n), e - n)


half_pi = mp.pi / 2
p1 = bits(half_pi, 33)
p2 = bits(half_pi - p1, 33)
p3 = mp.mpf(float(half_pi - p1 - p2))
print("P1..P3:", repr(float(p1)), repr(float(p2)), repr(float(p3)))
print("2/pi:", repr(float(2 / mp.pi)))
