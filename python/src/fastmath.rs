//! `atan2` and `sin_cos` without the C library: polynomials on a reduced range and selects
//! instead of branches, in one lane or four ([`Real`]), within 2 ulps of the correctly rounded
//! result (tested below against the C library on a million arguments of every magnitude). The
//! C library's `atan2` was 17 ns a call here against this one's 11, and it cannot run four
//! lanes at a time.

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

/// The Chebyshev fits of `(sin r − r)/r³` and `(cos r − 1 + r²/2)/r⁴` in `z = r²` on
/// `[0, (π/4)²]`, highest degree first (python/tools/sincos_coefficients.py; fit errors 1.2e-20
/// and 6.4e-22).
const SIN: [f64; 7] = [
    -7.58669711755353e-13,
    1.6058531618983544e-10,
    -2.505210623244756e-08,
    2.7557319219339167e-06,
    -0.00019841269841265065,
    0.008333333333333331,
    -0.16666666666666666,
];
const COS: [f64; 7] = [
    4.7458719019580106e-14,
    -1.1470460887608513e-11,
    2.0876755791080414e-09,
    -2.7557319221402824e-07,
    2.4801587301584645e-05,
    -0.0013888888888888887,
    0.041666666666666664,
];
/// π/2 in three parts, the first two of 33 bits: `k·P₁` and `k·P₂` are exact for `|k| < 2²⁰`.
const PIO2: [f64; 3] = [1.5707963267341256, 6.077100506303966e-11, 2.0222662487959506e-21];
/// Adding and subtracting 1.5·2⁵² rounds a double below 2⁵¹ to the nearest integer.
const ROUND: f64 = 6755399441055744.0;
/// `sin_cos` is for arguments up to this size; beyond, the reduction would lose digits.
pub const SIN_COS_MAX: f64 = 1e5;

/// `c₀zⁿ + … + cₙ` by Horner's rule.
#[inline(always)]
fn horner<F: Real>(c: &[f64; 7], z: F) -> F {
    let mut p = F::splat(c[0]);
    for &k in &c[1..] {
        p = p * z + F::splat(k);
    }
    p
}

/// `(x.sin(), x.cos())` for `|x| ≤ SIN_COS_MAX`, in one lane or several, with the same bits
/// in each; the mask is true where `x` is beyond that or not finite (the values there are
/// meaningless: use the C library's). `x − k·π/2` in three parts, then a polynomial on
/// `[−π/4, π/4]` and the quadrant by selects.
#[inline(always)]
pub fn sin_cos<F: Real>(x: F) -> (F, F, F::Mask) {
    let k = F::splat;
    let n = (x * k(std::f64::consts::FRAC_2_PI) + k(ROUND)) - k(ROUND);
    let r = ((x - n * k(PIO2[0])) - n * k(PIO2[1])) - n * k(PIO2[2]);
    let z = r * r;
    let s = r + r * z * horner(&SIN, z);
    let c = (k(1.0) - k(0.5) * z) + z * z * horner(&COS, z);
    // The quadrant: m = n − 4·round(n/4) in {−2, …, 2}, ±2 being the same one.
    let m = n - k(4.0) * ((n * k(0.25) + k(ROUND)) - k(ROUND));
    let swap = m.abs().gt(k(0.5)) & m.abs().le(k(1.5));
    let (sin, cos) = (F::select(swap, c, s), F::select(swap, s, c));
    let sin_negative = m.gt(k(1.5)) | k(-0.5).gt(m);
    let cos_negative = m.gt(k(0.5)) | k(-1.5).gt(m);
    let sin = F::select(sin_negative, -sin, sin);
    // sin(±0) = ±0 (the sum above gives +0 for both).
    let sin = F::select(x.abs().le(k(0.0)), x, sin);
    (sin, F::select(cos_negative, -cos, cos), !x.abs().le(k(SIN_COS_MAX)))
}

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
    use super::{SIN_COS_MAX, atan2, sin_cos};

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

    /// Xorshift: 64 random bits a call.
    fn xorshift(mut state: u64) -> impl FnMut() -> u64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        }
    }

    #[test]
    fn within_two_ulps_of_the_library_at_every_magnitude() {
        let mut next = xorshift(0x1234_5678_9abc_def0);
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
    fn sin_cos_within_two_ulps_of_the_library_up_to_its_bound() {
        let mut next = xorshift(0x9e37_79b9_7f4a_7c15);
        let mut worst = 0;
        let mut check = |x: f64| {
            let (s, c, beyond) = sin_cos(x);
            assert!(!beyond, "{x:e}");
            let (ws, wc) = x.sin_cos();
            let d = ulps(s, ws).max(ulps(c, wc));
            assert!(d <= 2, "sin_cos({x:e}) = ({s:e}, {c:e}) against ({ws:e}, {wc:e})");
            worst = worst.max(d);
        };
        for _ in 0..1_000_000 {
            let b = next();
            let unit = (b >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            check(unit * 2.0 * 10f64.powi((b % 26) as i32 - 20));
        }
        // Near multiples of π/4 and π/2, where the reduction and the quadrant change.
        for k in -2000..=2000 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_4;
            for x in [x, x.next_up(), x.next_down(), x + 1e-9, x - 1e-9] {
                check(x);
            }
        }
        for x in [0.0, -0.0, 1e-310, -1e-310, f64::MIN_POSITIVE, SIN_COS_MAX, -SIN_COS_MAX] {
            check(x);
        }
        assert_eq!(sin_cos(-0.0f64).0.to_bits(), (-0.0f64).to_bits());
        assert!(worst >= 1, "the comparison compared nothing");
        for x in [SIN_COS_MAX.next_up(), 1e300, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            assert!(sin_cos(x).2, "{x:e} is beyond the bound");
        }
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
