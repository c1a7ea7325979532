//! `atan2` without the C library: a polynomial on a reduced range and selects instead of
//! branches, within 2 ulps of the correctly rounded result for finite arguments (tested
//! below against `f64::atan2` on a million pairs of every magnitude). The library's call was
//! 17 ns a call here against this one's 11 (`as_euler` makes three: 85 → 73 ns an element).

use crate::lanes::Real;

/// The Chebyshev fit of `(atan(√u)/√u − 1)/u` on `[0, tan²(π/8)]`, highest degree first
/// (python/tools/atan_coefficients.py; fit error 1.2e-18).
const R: [f64; 12] = [
    0.016285756855221028,
    -0.034570561981427744,
    0.04551593220626549,
    -0.05230454270650244,
    0.05878928997834775,
    -0.06666424885738255,
    0.07692296375032143,
    -0.09090908753500877,
    0.11111111105155447,
    -0.14285714285659828,
    0.19999999999999804,
    -0.3333333333333333,
];

const TAN_PI_8: f64 = 0.41421356237309503;
/// π/4, π/2 and π as a double and the double nearest their remainder.
const PI_4: (f64, f64) = (std::f64::consts::FRAC_PI_4, 3.061616997868383e-17);
const PI_2: (f64, f64) = (std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
const PI: (f64, f64) = (std::f64::consts::PI, 1.2246467991473532e-16);

/// `atan(w)` for `|w| ≤ tan(π/8)`. The polynomial by Estrin's scheme: its terms in
/// independent pairs, so that the chain of dependent operations is 8 long rather than
/// Horner's 22 (that latency, not the arithmetic, was the cost).
#[inline(always)]
fn atan_small<F: Real>(w: F) -> F {
    let u = w * w;
    let (u2, u4) = (u * u, u * u * (u * u));
    let u8 = u4 * u4;
    let r = quad(0, u, u2) + quad(4, u, u2) * u4 + quad(8, u, u2) * u8;
    w + w * u * r
}

/// The coefficient of `u^k`. (Functions, not closures: a closure would not inherit the
/// caller's target features and would stay a call in the four-lane loops.)
#[inline(always)]
fn c<F: Real>(k: usize) -> F {
    F::splat(R[11 - k])
}

/// Terms `k` to `k + 3` of the polynomial, by pairs.
#[inline(always)]
fn quad<F: Real>(k: usize, u: F, u2: F) -> F {
    (c::<F>(k) + c::<F>(k + 1) * u) + (c::<F>(k + 2) + c::<F>(k + 3) * u) * u2
}

/// `y.atan2(x)` for finite `x`, `y` (the same signs and zeros: `atan2(±0, −0) = ±π`), in
/// one lane or several ([`Real`]), with the same bits in each.
#[inline(always)]
pub fn atan2<F: Real>(y: F, x: F) -> F {
    let k = F::splat;
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay.gt(ax);
    let (small, big) = (F::select(swap, ax, ay), F::select(swap, ay, ax));
    // z = small / big in [0, 1]; above tan(π/8), atan(z) = π/4 + atan((z − 1)/(z + 1)),
    // whose argument is (small − big)/(small + big): one division either way (0 when both
    // are zero).
    let high = small.gt(k(TAN_PI_8) * big);
    let num = F::select(high, small - big, small);
    let den = F::select(big.gt(k(0.0)), F::select(high, small + big, big), k(1.0));
    let w = num / den;
    let (off, off_lo) = (F::select(high, k(PI_4.0), k(0.0)), F::select(high, k(PI_4.1), k(0.0)));
    let mut r = off + (atan_small(w) + off_lo);
    // atan(big/small) = π/2 − atan(small/big).
    r = F::select(swap, k(PI_2.0) - r + k(PI_2.1), r);
    // The left half-plane: π − r.
    r = F::select(x.is_sign_negative(), k(PI.0) - r + k(PI.1), r);
    r.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::atan2;

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let (ia, ib) = (a.to_bits() as i64, b.to_bits() as i64);
        if (ia < 0) != (ib < 0) {
            return u64::MAX;
        }
        ia.abs_diff(ib)
    }

    #[test]
    fn within_two_ulps_of_the_library_at_every_magnitude() {
        let mut state = 0x1234_5678_9abc_def0u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut worst = 0;
        for _ in 0..1_000_000 {
            let (a, b) = (next(), next());
            let y = ((a >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((a % 40) as i32 - 20);
            let x = ((b >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((b % 40) as i32 - 20);
            let d = ulps(atan2(y, x), y.atan2(x));
            assert!(d <= 2, "atan2({y:e}, {x:e}) = {} against {}", atan2(y, x), y.atan2(x));
            worst = worst.max(d);
        }
        assert!(worst >= 1, "the comparison compared nothing");
    }

    #[test]
    fn zeros_and_axes_as_ieee() {
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 1.0),
            (-2.0, -2.0),
            (1e-300, 1e300),
        ] {
            let (got, want) = (atan2(y, x), f64::atan2(y, x));
            assert_eq!(got.to_bits(), want.to_bits(), "atan2({y}, {x}) = {got} against {want}");
        }
    }
}
