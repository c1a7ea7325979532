//! The quaternion kernels' reference: from a rotation matrix, and slerp with its own
//! arctangent and `sinc`.

use crate::{Error, Float};

/// A quaternion's components by name, for the arithmetic below (stored `[x, y, z, w]`).
#[derive(Clone, Copy)]
struct Q<F> {
    w: F,
    x: F,
    y: F,
    z: F,
}

impl<F: Float> Q<F> {
    #[inline(always)]
    fn from_xyzw(v: [F; 4]) -> Self {
        Self { x: v[0], y: v[1], z: v[2], w: v[3] }
    }
    #[inline(always)]
    fn to_xyzw(self) -> [F; 4] {
        [self.x, self.y, self.z, self.w]
    }
    /// `w² + x² + y² + z²`, summed in that order (as `Quaternion::dot`).
    #[inline(always)]
    fn length_squared(self) -> F {
        self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z
    }
    /// `(x² + z²) + (y² + w²)`: slerp's and `quat_from_mat3`'s order, two sums deep where
    /// `length_squared` is three (the halves of a register added, then its two lanes).
    #[inline(always)]
    fn length_squared_pairs(self) -> F {
        (self.x * self.x + self.z * self.z) + (self.y * self.y + self.w * self.w)
    }
    #[inline(always)]
    fn scale(self, s: F) -> Self {
        Self { w: self.w * s, x: self.x * s, y: self.y * s, z: self.z * s }
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self { w: self.w + o.w, x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self { w: self.w - o.w, x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
    /// The unit quaternion in the same direction, as `Quaternion::try_normalize`.
    #[inline]
    fn normalize(self) -> Result<Self, Error> {
        let n2 = self.length_squared();
        if n2.is_positive_normal() {
            return Ok(self.scale(F::ONE / n2.sqrt()));
        }
        if !(self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()) {
            return Err(Error::NonFinite);
        }
        let m = self.w.abs().max(self.x.abs()).max(self.y.abs()).max(self.z.abs());
        if m == F::ZERO {
            return Err(Error::ZeroQuaternion);
        }
        // |q|² under- or overflowed: scale the largest component to 1 first.
        let s = Self { w: self.w / m, x: self.x / m, y: self.y / m, z: self.z / m };
        Ok(s.scale(F::ONE / s.length_squared().sqrt()))
    }
}

/// The unit quaternion `[x, y, z, w]` (with `w ≥ 0`) of a rotation matrix: the largest of the
/// four candidates `4·qᵢ·q`, normalised. A determinant that is not positive is
/// [`Error::NotRotation`] (or [`Error::NonFinite`] for non-finite input).
#[inline]
pub(crate) fn quat_from_mat3<F: Float>(m: [[F; 3]; 3]) -> Result<[F; 4], Error> {
    let det = super::mat3_determinant(&m);
    // Any non-finite element makes the determinant or the quaternion below non-finite, so
    // finiteness is only checked on the error paths (here and in `normalize`).
    if det.is_nan() || det <= F::ZERO {
        return Err(if super::all_finite(m.as_flattened()) { Error::NotRotation } else { Error::NonFinite });
    }
    let a = |r: usize, c: usize| m[c][r];
    let (m00, m11, m22) = (a(0, 0), a(1, 1), a(2, 2));
    let trace = m00 + m11 + m22;
    let one = F::ONE;
    // Each candidate is 4·(largest component)·q, so one normalisation finishes it (and the
    // square root of that term is never needed).
    let (d21, d02, d10) = (a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
    let (s01, s02, s12) = (a(0, 1) + a(1, 0), a(0, 2) + a(2, 0), a(1, 2) + a(2, 1));
    let wxyz = |w, x, y, z| Q { w, x, y, z };
    let q = if trace > m00 && trace > m11 && trace > m22 {
        wxyz(one + trace, d21, d02, d10)
    } else if m00 >= m11 && m00 >= m22 {
        wxyz(d21, one + m00 - m11 - m22, s01, s02)
    } else if m11 >= m22 {
        wxyz(d02, s01, one + m11 - m00 - m22, s12)
    } else {
        wxyz(d10, s02, s12, one + m22 - m00 - m11)
    };
    // w ≥ 0 (+0 too) and the normalisation in one factor: (−qᵢ)·r is exactly qᵢ·(−r). The sign
    // by bits, not a branch: which candidate won is as good as random.
    let sign = one.copysign(q.w);
    let n2 = q.length_squared_pairs();
    if n2.is_positive_normal() {
        return Ok(q.scale(sign / n2.sqrt()).to_xyzw());
    }
    q.scale(sign).normalize().map(Q::to_xyzw)
}

/// Spherical linear interpolation of the quaternions `[x, y, z, w]` `a` and `b` along the
/// shorter arc; see `Quaternion::slerp` for the method and its accuracy. Where the weighted sum
/// has a zero, subnormal or infinite squared length (inputs far from unit length, or zero),
/// [`slerp_rescaled`] decides.
#[inline]
pub(crate) fn quat_slerp<F: Float>(a: [F; 4], b: [F; 4], t: F) -> [F; 4] {
    let (a, b) = (Q::from_xyzw(a), Q::from_xyzw(b));
    let q = slerp_sum(a, b, t);
    let n = q.length_squared_pairs();
    if !n.is_positive_normal() {
        return slerp_rescaled(a, b, t);
    }
    q.scale(F::ONE / n.sqrt()).to_xyzw()
}

/// The weighted sum `wa·a + wb·b` that slerp normalises.
#[inline(always)]
fn slerp_sum<F: Float>(a: Q<F>, b: Q<F>, t: F) -> Q<F> {
    // The shorter arc uses s·b with s = ±1 such that |a − s·b| ≤ |a + s·b| (the sign of a·b,
    // as |a + b|² − |a − b|² = 4a·b): the two lengths, their order and s come straight from
    // |a ∓ b|², with no dot product before them and no branch (which way is as good as random).
    let (lm, lp) = (a.sub(b).length_squared_pairs(), a.add(b).length_squared_pairs());
    let theta = F::TWO * half_angle(lm.min(lp), lm.max(lp));
    // sin(kθ)/sin θ = k · sinc(kθ)/sinc θ; the common 1/sinc θ is left to the final
    // normalisation, which removes any common factor.
    let wa = (F::ONE - t) * sinc((F::ONE - t) * theta);
    let wb = t * sinc(t * theta) * F::ONE.copysign(lp - lm);
    a.scale(wa).add(b.scale(wb))
}

/// Slerp for inputs whose weighted sum cannot be normalised as it is: [`rescaled`]'s rules,
/// with slerp's sum.
#[cold]
#[inline(never)]
fn slerp_rescaled<F: Float>(a: Q<F>, b: Q<F>, t: F) -> [F; 4] {
    rescaled(a.to_xyzw(), b.to_xyzw(), t, |a, b| slerp_sum(Q::from_xyzw(a), Q::from_xyzw(b), t).to_xyzw())
}

/// Nlerp (`(1 − t)·a + t·b`, `b` already on the shorter arc's side) for inputs whose sum
/// cannot be normalised as it is: [`rescaled`]'s rules.
#[cold]
#[inline(never)]
pub(crate) fn nlerp_rescaled<F: Float>(a: [F; 4], b: [F; 4], t: F) -> [F; 4] {
    rescaled(a, b, t, |a, b| core::array::from_fn(|i| a[i] * (F::ONE - t) + b[i] * t))
}

/// The interpolation `sum` of `a` and `b` where its squared length is zero, subnormal or
/// infinite: NaN for any non-finite input; the identity for two zero quaternions; otherwise
/// `sum` of `a` and `b` scaled by a common power of two (their largest component to `[1, 2)`,
/// which changes neither the angle nor the weights), normalised by `Q::normalize` (the identity
/// in the one case left: a sum that is zero or overflows for an extreme `t`).
fn rescaled<F: Float>(a: [F; 4], b: [F; 4], t: F, sum: impl FnOnce([F; 4], [F; 4]) -> [F; 4]) -> [F; 4] {
    const IDENTITY: [f64; 4] = [0.0, 0.0, 0.0, 1.0];
    if !(super::all_finite(&a) && super::all_finite(&b) && t.is_finite()) {
        return [F::NAN; 4];
    }
    let m = super::largest(a.iter().chain(&b).copied());
    if m == F::ZERO {
        return IDENTITY.map(F::from_f64);
    }
    let k = super::exponent(m);
    let q = sum(a.map(|x| super::times_pow2(x, -k)), b.map(|x| super::times_pow2(x, -k)));
    // A sum that is zero or not finite (NonFinite, ZeroQuaternion) is the identity.
    Q::from_xyzw(q).normalize().map_or(IDENTITY.map(F::from_f64), Q::to_xyzw)
}

/// `atan(√r)/√r ≈ P(r)` on `[0, 1]`, lowest degree first: the degree-12 interpolant at
/// Chebyshev nodes, fitted in 50-digit arithmetic and rounded to `f64`
/// (`scripts/atan_fit.py --sqrt`); relative error below 1.2e-11, far under an `f32` ulp.
const ATAN_SQRT: [f64; 13] = [
    0.999_999_999_988_738_1,
    -0.333_333_329_516_572_2,
    0.199_999_783_362_170_84,
    -0.142_852_256_081_602_1,
    0.111_053_067_324_244_64,
    -0.090_491_790_937_205_77,
    0.074_952_623_780_996_96,
    -0.060_221_963_879_374_33,
    0.043_646_589_442_816_67,
    -0.026_005_995_977_608_62,
    0.011_427_633_277_375_594,
    -0.003_195_425_240_736_394_4,
    0.000_419_227_860_112_728_97,
];

/// `atan2(√y2, √x2)` for `0 ≤ y2 ≲ x2`, the half angle slerp needs (in `[0, π/4]`), from the
/// two squared lengths.
///
/// `f32`: evaluated in `f64` as `√r·P(r)` for `r = y2/x2 ∈ [0, 1]` ([`atan_sqrt`]): one
/// division, and the square root beside the polynomial rather than before it, where a
/// reduction at π/8 took two square roots, a division and the polynomial one after the
/// other. `f64`: the lengths' square roots, then its own reduction and polynomial
/// ([`atan_octant_f64`], within 1.5 ulps, at a fraction of the time of the platform's
/// `atan2`). Zeros, infinities and NaN go to `atan2`.
#[inline]
fn half_angle<F: Float>(y2: F, x2: F) -> F {
    if !(x2.is_positive_normal() && y2 < F::INFINITY) {
        return y2.sqrt().atan2(x2.sqrt());
    }
    if F::EPSILON > F::from_f64(1e-10) {
        return F::from_f64(atan_sqrt(y2.to_f64(), x2.to_f64()));
    }
    F::from_f64(atan_octant_f64(y2.to_f64().sqrt(), x2.to_f64().sqrt()))
}

/// `atan2(√y2, √x2)` as `√r·P(r)`, `r = y2/x2`, for finite `0 ≤ y2 ≤ x2` with `x2 > 0` (from
/// `f32` squares, so that `r` is exact to an `f64` rounding).
#[inline]
pub(crate) fn atan_sqrt(y2: f64, x2: f64) -> f64 {
    let r = y2 / x2;
    r.sqrt() * estrin(&ATAN_SQRT, r)
}

/// `(atan(√s)/√s − 1)/s ≈ Q(s)` on `[0, 1/4]`, lowest degree first: the degree-11
/// interpolant at Chebyshev nodes, fitted in 60-digit arithmetic and rounded to `f64`
/// (`scripts/atan_fit.py`); its error in `atan u = u + u·s·Q(s)` is below 1.5e-17 relative.
pub(crate) const ATAN_Q: [f64; 12] = [
    -0.333_333_333_333_333_26,
    0.199_999_999_999_916,
    -0.142_857_142_841_062_85,
    0.111_111_109_901_395_33,
    -0.090_909_043_703_113_48,
    0.076_921_984_512_579_41,
    -0.066_650_528_567_940_13,
    0.058_664_967_492_257_074,
    -0.051_575_162_255_529_72,
    0.042_835_787_055_734_22,
    -0.028_953_521_232_526_25,
    0.011_152_908_092_096_216,
];

/// π/4 − FRAC_PI_4, the part of π/4 that FRAC_PI_4 rounds off.
pub(crate) const PI_4_LO: f64 = 3.061_616_997_868_383e-17;

/// `atan(y/x)` for finite `y ≥ 0`, `x > 0`, `y ≲ x`, in `f64`: within 1.5 ulps of the exact
/// value (worst 1.48 over 200,000 arguments, `scripts/atan_fit.py`), by one division and a
/// polynomial, in place of the platform's `atan2` (25 ns a call here). Above `z = y/x = 1/2`,
/// `atan z = π/4 + atan((y − x)/(x + y))` (the difference exact there, by Sterbenz's lemma),
/// which leaves `u ∈ [−1/3, 1/2]`; then `u + u·s·Q(s)`, the leading term exact, and `π/4` in
/// two parts so that the constant adds no rounding of its own.
#[inline]
pub(crate) fn atan_octant_f64(y: f64, x: f64) -> f64 {
    // The reduction selected by arithmetic with k ∈ {0, 1}, not a branch: which side of the
    // split an angle falls is as good as random, and a mispredicted branch this deep in
    // slerp's chain throws away much work. y − 0·x and x + 0·y are y and x exactly.
    let k = f64::from(u8::from(y > 0.5 * x));
    let u = (y - k * x) / (x + k * y);
    let s = u * u;
    k * core::f64::consts::FRAC_PI_4 + (u + (u * s * estrin(&ATAN_Q, s) + k * PI_4_LO))
}

/// (−1)ⁿ/(2n+1)!: Taylor coefficients of sin(x)/x in x² (the first eight for `f32`).
pub(crate) const SINC: [f64; 12] = [
    1.0,
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
    -1.0 / 121_645_100_408_832_000.0,
    1.0 / 51_090_942_171_709_440_000.0,
    -1.0 / 25_852_016_738_884_976_640_000.0,
];

/// `sin(x)/x`, accurate near 0.
#[inline]
fn sinc<F: Float>(x: F) -> F {
    // On |x| ≤ π/2 (every angle slerp meets for t in [0, 1]) the first dropped term is below
    // 4e-12 with 8 terms (f32) and 4e-21 with 12 (f64): the series is exact to rounding, and a
    // polynomial is far cheaper than `sin` (in f32 by Estrin's scheme, for its short chain).
    if x.abs() <= F::from_f64(core::f64::consts::FRAC_PI_2) {
        let x2 = x * x;
        if F::EPSILON > F::from_f64(1e-10) {
            estrin(&core::array::from_fn::<f64, 8, _>(|i| SINC[i]), x2)
        } else {
            estrin(&SINC, x2)
        }
    } else {
        x.sin() / x
    }
}

/// `c₀ + c₁x + c₂x² + …` by Estrin's scheme: pairs `cᵢ + cᵢ₊₁x`, then pairs of those with
/// `x²`, then with `x⁴` and `x⁸`, so the chain of dependent operations is three deep for up to
/// eight coefficients and four for up to sixteen (Horner's would be eight or sixteen; these
/// polynomials sit on slerp's critical path). Written out, not looped, so that it compiles to
/// straight-line code. `N ≤ 16`.
#[inline(always)]
fn estrin<F: Float, const N: usize>(c: &[f64; N], x: F) -> F {
    const { assert!(N >= 1 && N <= 16) };
    // Terms past the end are left out, not added as zeros: `0·x` is not foldable (it is NaN
    // for an infinite x), so the compiler would keep them. Called only with i < N.
    let k = |i: usize| F::from_f64(c[i]);
    let pair = |i: usize| if i + 1 < N { k(i) + k(i + 1) * x } else { k(i) };
    let x2 = x * x;
    let quad = |i: usize| if i + 2 < N { pair(i) + pair(i + 2) * x2 } else { pair(i) };
    if N <= 4 {
        return quad(0);
    }
    let x4 = x2 * x2;
    let lo = quad(0) + quad(4) * x4;
    if N <= 8 {
        return lo;
    }
    let hi = if N > 12 { quad(8) + quad(12) * x4 } else { quad(8) };
    lo + hi * (x4 * x4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The f32 half angle's polynomial against `atan2` in `f64` over the whole octant, at three
    /// scales of the squares.
    #[test]
    fn the_octant_arctangent_is_within_1e_11() {
        let mut worst = 0.0f64;
        for i in 0..=200_000 {
            let r = f64::from(i) / 200_000.0;
            for x2 in [1.0, 3.7e-9, 2.9e8] {
                let exact = (r * x2).sqrt().atan2(x2.sqrt());
                worst = worst.max((atan_sqrt(r * x2, x2) - exact).abs());
            }
        }
        assert!(worst < 1e-11, "{worst}");
        // Zeros, infinities and NaN take atan2's values.
        assert_eq!(half_angle(0.0f32, 0.0), 0.0);
        assert_eq!(half_angle(f32::INFINITY, f32::INFINITY), core::f32::consts::FRAC_PI_4);
        assert!(half_angle(f32::NAN, 1.0).is_nan());
        assert_eq!(half_angle(0.25f32, 1.0), 0.5f32.atan2(1.0));
        assert_eq!(half_angle(0.0f64, 0.0), 0.0);
        assert_eq!(half_angle(f64::INFINITY, f64::INFINITY), core::f64::consts::FRAC_PI_4);
        assert!(half_angle(1.0, f64::NAN).is_nan());
    }

    /// The f64 polynomial against `atan2` over the octant and a little past it, at scales from
    /// 2⁻⁶⁰ to 2⁶⁰: within 1.5 ulps (measured 1.00; against the exact arctangent, worst 1.48
    /// ulps by `scripts/atan_fit.py`).
    #[test]
    fn the_f64_octant_arctangent_is_within_one_and_a_half_ulps() {
        let mut worst = 0.0f64;
        let mut s = 1u64;
        for i in 0..=400_000u32 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let z = 1.02
                * if i % 2 == 0 { f64::from(i) / 400_000.0 } else { (s >> 11) as f64 / (1u64 << 53) as f64 };
            let x = 2f64.powi((s % 121) as i32 - 60);
            let (got, want) = (atan_octant_f64(z * x, x), (z * x).atan2(x));
            if want > 0.0 {
                worst = worst.max((got - want).abs() / ulp(want));
            }
        }
        println!("f64 octant arctangent: worst {worst:.2} ulps from atan2");
        assert!(worst <= 1.5, "{worst} ulps");
        assert_eq!(half_angle(0.25f64, 1.0), 0.463_647_609_000_806_15); // atan(1/2), 0.59 ulps off
    }

    fn ulp(v: f64) -> f64 {
        f64::from_bits(v.to_bits() + 1) - v
    }
}
