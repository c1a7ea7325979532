//! The scalar types the library is generic over: `f32` and `f64`.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar: implemented for `f32` and `f64` only (the trait is sealed).
///
/// Every type of the crate is generic over `T: Real`, and every type has an `f32` alias
/// (`Vec3`, `Mat4`, …) and an `f64` alias (`DVec3`, `DMat4`, …), so the two precisions
/// share one implementation and cannot drift apart.
///
/// ```
/// use frames3d::Real;
/// fn half<T: Real>(x: T) -> T { x * T::HALF }
/// assert_eq!(half(3.0f32), 1.5);
/// assert_eq!(half(3.0f64), 1.5);
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Debug
    + Display
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::ZERO, 0.0);
    /// ```
    const ZERO: Self;
    /// 1.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f64 as Real>::ONE, 1.0);
    /// ```
    const ONE: Self;
    /// −1.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::NEG_ONE, -1.0);
    /// ```
    const NEG_ONE: Self;
    /// 2.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::TWO, 2.0);
    /// ```
    const TWO: Self;
    /// 0.5.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f64 as Real>::HALF, 0.5);
    /// ```
    const HALF: Self;
    /// π.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::PI, std::f32::consts::PI);
    /// ```
    const PI: Self;
    /// π/2.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f64 as Real>::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    /// ```
    const FRAC_PI_2: Self;
    /// Machine epsilon: the gap between 1 and the next larger value.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::EPSILON, f32::EPSILON);
    /// ```
    const EPSILON: Self;
    /// The smallest positive normal value.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f64 as Real>::MIN_POSITIVE, f64::MIN_POSITIVE);
    /// ```
    const MIN_POSITIVE: Self;
    /// Positive infinity.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert!(!<f32 as Real>::INFINITY.is_finite());
    /// ```
    const INFINITY: Self;
    /// Not a number.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert!(<f64 as Real>::NAN.is_nan());
    /// ```
    const NAN: Self;

    /// The value nearest to `x` (for `f32`, `x as f32`).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(<f32 as Real>::from_f64(0.1), 0.1f32);
    /// ```
    fn from_f64(x: f64) -> Self;
    /// The value widened (or kept) to `f64`.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::to_f64(0.5f32), 0.5f64);
    /// ```
    fn to_f64(self) -> f64;
    /// True for a positive, normal (not subnormal), finite number; false for zero, NaN and
    /// infinities. One integer comparison of the bits, which the compiler keeps (the two
    /// float comparisons it turned into several).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert!(Real::is_positive_normal(1e-30f32));
    /// assert!(!Real::is_positive_normal(1e-40f32) && !Real::is_positive_normal(-1.0f32));
    /// assert!(!Real::is_positive_normal(f64::INFINITY) && !Real::is_positive_normal(f64::NAN));
    /// ```
    fn is_positive_normal(self) -> bool;
    /// Square root.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::sqrt(9.0f32), 3.0);
    /// ```
    fn sqrt(self) -> Self;
    /// Sine (radians).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::sin(0.0f64), 0.0);
    /// ```
    fn sin(self) -> Self;
    /// Cosine (radians).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::cos(0.0f32), 1.0);
    /// ```
    fn cos(self) -> Self;
    /// Sine and cosine (radians).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::sin_cos(0.0f64), (0.0, 1.0));
    /// ```
    fn sin_cos(self) -> (Self, Self);
    /// Tangent (radians).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::tan(0.0f32), 0.0);
    /// ```
    fn tan(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::atan2(1.0f64, 1.0), std::f64::consts::FRAC_PI_4);
    /// ```
    fn atan2(self, x: Self) -> Self;
    /// Arcsine.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::asin(1.0f32), std::f32::consts::FRAC_PI_2);
    /// ```
    fn asin(self) -> Self;
    /// Arccosine.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::acos(1.0f64), 0.0);
    /// ```
    fn acos(self) -> Self;
    /// Absolute value.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::abs(-2.0f32), 2.0);
    /// ```
    fn abs(self) -> Self;
    /// Larger of two values (a NaN loses).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::max(1.0f64, f64::NAN), 1.0);
    /// ```
    fn max(self, other: Self) -> Self;
    /// Smaller of two values (a NaN loses).
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::min(1.0f32, 2.0), 1.0);
    /// ```
    fn min(self, other: Self) -> Self;
    /// The magnitude of `self` with the sign of `sign`.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::copysign(2.0f64, -0.0), -2.0);
    /// ```
    fn copysign(self, sign: Self) -> Self;
    /// True unless infinite or NaN.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert!(!Real::is_finite(f32::NAN));
    /// ```
    fn is_finite(self) -> bool;
    /// True for NaN.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert!(Real::is_nan(f64::NAN));
    /// ```
    fn is_nan(self) -> bool;
    /// Degrees to radians.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::to_radians(180.0f64), std::f64::consts::PI);
    /// ```
    fn to_radians(self) -> Self;
    /// Radians to degrees.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::to_degrees(std::f32::consts::PI), 180.0);
    /// ```
    fn to_degrees(self) -> Self;
    /// `self * a + b`, rounded once.
    ///
    /// ```
    /// use frames3d::Real;
    /// assert_eq!(Real::mul_add(2.0f32, 3.0, 1.0), 7.0);
    /// ```
    fn mul_add(self, a: Self, b: Self) -> Self;

    /// `m · v` for a column-major 4×4 matrix, as `((c₀x + c₁y) + c₂z) + c₃w`. The kernels
    /// behind [`Matrix4`](crate::Matrix4)'s products: `f32` overrides them with SSE2 on x86-64,
    /// in the same order of operations, so the results are the same bits.
    #[doc(hidden)]
    #[inline]
    fn mat4_mul_vec4(m: &[[Self; 4]; 4], v: [Self; 4]) -> [Self; 4] {
        let [c0, c1, c2, c3] = m;
        let [x, y, z, w] = v;
        [
            c0[0] * x + c1[0] * y + c2[0] * z + c3[0] * w,
            c0[1] * x + c1[1] * y + c2[1] * z + c3[1] * w,
            c0[2] * x + c1[2] * y + c2[2] * z + c3[2] * w,
            c0[3] * x + c1[3] * y + c2[3] * z + c3[3] * w,
        ]
    }

    /// `v / s`, each coordinate divided (correctly rounded, unlike a product with `1/s`).
    #[doc(hidden)]
    #[inline]
    fn vec3_div(v: [Self; 3], s: Self) -> [Self; 3] {
        v.map(|c| c / s)
    }

    /// `M p` for the point `p` of an affine `M`: `((c₀x + c₁y) + c₂z) + c₃`, three rows.
    #[doc(hidden)]
    #[inline]
    fn mat4_affine_point(m: &[[Self; 4]; 4], p: [Self; 3]) -> [Self; 3] {
        let [c0, c1, c2, c3] = m;
        let [x, y, z] = p;
        [
            c0[0] * x + c1[0] * y + c2[0] * z + c3[0],
            c0[1] * x + c1[1] * y + c2[1] * z + c3[1],
            c0[2] * x + c1[2] * y + c2[2] * z + c3[2],
        ]
    }

    /// `M v` for the vector `v` (w = 0): `(c₀x + c₁y) + c₂z`, three rows.
    #[doc(hidden)]
    #[inline]
    fn mat4_linear(m: &[[Self; 4]; 4], v: [Self; 3]) -> [Self; 3] {
        let [c0, c1, c2, _] = m;
        let [x, y, z] = v;
        [
            c0[0] * x + c1[0] * y + c2[0] * z,
            c0[1] * x + c1[1] * y + c2[1] * z,
            c0[2] * x + c1[2] * y + c2[2] * z,
        ]
    }

    /// `a · b` for column-major 4×4 matrices; see [`Real::mat4_mul_vec4`].
    #[doc(hidden)]
    #[inline]
    fn mat4_mul(a: &[[Self; 4]; 4], b: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        [
            Self::mat4_mul_vec4(a, b[0]),
            Self::mat4_mul_vec4(a, b[1]),
            Self::mat4_mul_vec4(a, b[2]),
            Self::mat4_mul_vec4(a, b[3]),
        ]
    }

    /// `a · b` for affine `a` and `b` (last rows `0 0 0 1`): columns `A bⱼ` for `j < 3` and
    /// `A b₃ + a₃`, summed as [`Real::mat4_linear`] and [`Real::mat4_affine_point`]; the last
    /// row is set to `0 0 0 1`, not computed. A quarter fewer operations than
    /// [`Real::mat4_mul`], equal to it wherever that is finite (it adds `a₃·0` terms, which
    /// can only change the sign of a zero).
    #[doc(hidden)]
    #[inline]
    fn mat4_affine_mul(a: &[[Self; 4]; 4], b: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        let xyz = |c: &[Self; 4]| [c[0], c[1], c[2]];
        let col = |v: [Self; 3], w: Self| [v[0], v[1], v[2], w];
        [
            col(Self::mat4_linear(a, xyz(&b[0])), Self::ZERO),
            col(Self::mat4_linear(a, xyz(&b[1])), Self::ZERO),
            col(Self::mat4_linear(a, xyz(&b[2])), Self::ZERO),
            col(Self::mat4_affine_point(a, xyz(&b[3])), Self::ONE),
        ]
    }

    /// The inverse of a 4×4 matrix; see [`Matrix4::inverse`](crate::Matrix4::inverse).
    #[doc(hidden)]
    #[inline]
    fn mat4_inverse(m: [[Self; 4]; 4]) -> Result<[[Self; 4]; 4], crate::Error> {
        crate::Matrix4 { m }.inverse_scalar().map(|x| x.m)
    }

    /// The inverse of a 3×3 matrix; see [`Matrix3::inverse`](crate::Matrix3::inverse).
    #[doc(hidden)]
    #[inline]
    fn mat3_inverse(m: [[Self; 3]; 3]) -> Result<[[Self; 3]; 3], crate::Error> {
        crate::Matrix3 { m }.inverse_scalar().map(|x| x.m)
    }

    /// The inverse of an affine 4×4 matrix; see
    /// [`Matrix4::inverse_affine`](crate::Matrix4::inverse_affine).
    #[doc(hidden)]
    #[inline]
    fn mat4_affine_inverse(m: [[Self; 4]; 4]) -> Result<[[Self; 4]; 4], crate::Error> {
        crate::Matrix4 { m }.inverse_affine_scalar().map(|x| x.m)
    }

    /// The determinant of a 4×4 matrix, by the cofactors of [`Real::mat4_inverse`].
    #[doc(hidden)]
    #[inline]
    fn mat4_determinant(m: &[[Self; 4]; 4]) -> Self {
        crate::Matrix4 { m: *m }.determinant_scalar()
    }

    /// Spherical linear interpolation of quaternions stored `[x, y, z, w]`; see
    /// [`Quaternion::slerp`](crate::Quaternion::slerp).
    #[doc(hidden)]
    #[inline]
    fn quat_slerp(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4] {
        let q = |v: [Self; 4]| crate::Quaternion { x: v[0], y: v[1], z: v[2], w: v[3] };
        let r = q(a).slerp_scalar(q(b), t);
        [r.x, r.y, r.z, r.w]
    }

    /// `[[R | d − R d], [Rᵀ | d − Rᵀd]]`, the matrices of the rotation about the point `d`
    /// (axis `u`, unit; `s`, `c` the sine and cosine of the angle) and of its inverse, with
    /// `R` as [`axis::rodrigues_matrix`](crate::axis::rodrigues_matrix) forms it; `None` when a
    /// translation overflows. See [`Affine::rotation_about`](crate::Affine::rotation_about).
    #[doc(hidden)]
    #[inline]
    fn rotation_about(u: [Self; 3], s: Self, c: Self, d: [Self; 3]) -> Option<[[[Self; 4]; 4]; 2]> {
        crate::transform::rotation_about_parts(u, s, c, d)
    }

    /// The unit quaternion `[x, y, z, w]` of a rotation matrix; see
    /// [`Quaternion::from_mat3`](crate::Quaternion::from_mat3).
    #[doc(hidden)]
    #[inline]
    fn quat_from_mat3(m: [[Self; 3]; 3]) -> Result<[Self; 4], crate::Error> {
        let q = crate::Quaternion::try_from_mat3_scalar(crate::Matrix3 { m })?;
        Ok([q.x, q.y, q.z, q.w])
    }

    /// The Hamilton product of quaternions stored `[x, y, z, w]`, each component summed as
    /// `((a_w·b_i ± a_x·b_j) ± a_y·b_k) ± a_z·b_l`.
    #[doc(hidden)]
    #[inline]
    fn quat_mul(a: [Self; 4], b: [Self; 4]) -> [Self; 4] {
        let [ax, ay, az, aw] = a;
        let [bx, by, bz, bw] = b;
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    }

    /// `dst[i] = M src[i]` for the points of an affine `M`, over the shorter of the two
    /// slices, each as [`Real::mat4_affine_point`] computes it (the same bits).
    #[doc(hidden)]
    #[inline]
    fn mat4_affine_points(m: &[[Self; 4]; 4], src: &[[Self; 3]], dst: &mut [[Self; 3]]) {
        for (o, p) in dst.iter_mut().zip(src) {
            *o = Self::mat4_affine_point(m, *p);
        }
    }

    /// [`Real::mat4_affine_points`] in place.
    #[doc(hidden)]
    #[inline]
    fn mat4_affine_points_in_place(m: &[[Self; 4]; 4], points: &mut [[Self; 3]]) {
        for p in points.iter_mut() {
            *p = Self::mat4_affine_point(m, *p);
        }
    }

    /// The transpose of a 4×4 matrix.
    #[doc(hidden)]
    #[inline]
    fn mat4_transpose(m: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        let [a, b, c, d] = m;
        [
            [a[0], b[0], c[0], d[0]],
            [a[1], b[1], c[1], d[1]],
            [a[2], b[2], c[2], d[2]],
            [a[3], b[3], c[3], d[3]],
        ]
    }
}

macro_rules! impl_real {
    ($t:ident $(, $kernels:ident)?) => {
        impl Real for $t {
            $(crate::simd::$kernels!();)?
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const NEG_ONE: Self = -1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const FRAC_PI_2: Self = core::$t::consts::FRAC_PI_2;
            const EPSILON: Self = $t::EPSILON;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;
            const INFINITY: Self = $t::INFINITY;
            const NAN: Self = $t::NAN;
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn is_positive_normal(self) -> bool {
                // Bits of positive normal numbers are [MIN_POSITIVE, INFINITY) as integers;
                // negative numbers and NaNs lie above, so one unsigned comparison.
                let (lo, hi) = ($t::MIN_POSITIVE.to_bits(), $t::INFINITY.to_bits());
                self.to_bits().wrapping_sub(lo) < hi - lo
            }
            #[inline]
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $t::sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $t::cos(self)
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                $t::sin_cos(self)
            }
            #[inline]
            fn tan(self) -> Self {
                $t::tan(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $t::atan2(self, x)
            }
            #[inline]
            fn asin(self) -> Self {
                $t::asin(self)
            }
            #[inline]
            fn acos(self) -> Self {
                $t::acos(self)
            }
            #[inline]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline]
            fn max(self, other: Self) -> Self {
                $t::max(self, other)
            }
            #[inline]
            fn min(self, other: Self) -> Self {
                $t::min(self, other)
            }
            #[inline]
            fn copysign(self, sign: Self) -> Self {
                $t::copysign(self, sign)
            }
            #[inline]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline]
            fn is_nan(self) -> bool {
                $t::is_nan(self)
            }
            #[inline]
            fn to_radians(self) -> Self {
                $t::to_radians(self)
            }
            #[inline]
            fn to_degrees(self) -> Self {
                $t::to_degrees(self)
            }
            #[inline]
            fn mul_add(self, a: Self, b: Self) -> Self {
                $t::mul_add(self, a, b)
            }
        }
    };
}
#[cfg(target_arch = "x86_64")]
impl_real!(f32, sse2_kernels);
#[cfg(not(target_arch = "x86_64"))]
impl_real!(f32);
#[cfg(target_arch = "x86_64")]
impl_real!(f64, sse2_f64_kernels);
#[cfg(not(target_arch = "x86_64"))]
impl_real!(f64);

/// Whether an N×N matrix with determinant `det` and columns `cols` counts as singular:
/// `|det| ≤ 2ᴺ·ε·‖c₀‖⋯‖c_{N−1}‖`, Hadamard's bound on `|det|` scaled by a few roundings.
///
/// Evaluated in `f64`, where the squares and products of any `f32` neither overflow nor
/// underflow. Any NaN or infinity in `cols` makes the result true. Callers try
/// [`frobenius_regular`] first, which is cheaper and implies the answer `false`.
#[inline]
pub(crate) fn hadamard_singular<T: Real, const N: usize>(det: T, cols: &[[T; N]; N]) -> bool {
    let l2 = |c: &[T; N]| c.iter().fold(0.0, |s, &v| s + v.to_f64() * v.to_f64()).sqrt();
    let bound = cols.iter().fold(T::EPSILON.to_f64() * (1u64 << N) as f64, |acc, c| acc * l2(c));
    // Not `<=`: a NaN determinant or bound must count as singular.
    det.abs().to_f64().partial_cmp(&bound) != Some(core::cmp::Ordering::Greater)
}

/// A sufficient test for [`hadamard_singular`] being false, from `f`, the sum of the squares
/// of all `N²` elements (formed in `T`, in any order). By the AM–GM inequality
/// `∏‖cᵢ‖² ≤ (f/N)ᴺ`, so `det² > 2·(2ᴺε)²·(f/N)ᴺ` implies `|det| > 2ᴺε∏‖cᵢ‖`, with a factor
/// √2 to spare for this test's own roundings.
///
/// The bound has `τ`, 2²⁶ times the smallest normal number, added to it, which only makes the
/// test stricter. Where it passes, `f` is finite, so are the elements and the cofactors; and
/// `1/det` is a normal number and the inverse `adj/det` is finite (its elements are at most
/// about `1/(ε√f)`), so callers that pass it skip those checks: this holds for the matrix's
/// own determinant, which cannot overflow where the test passes. False for a NaN or infinite
/// `f` and a NaN `det`. Tight for matrices whose columns have similar lengths (the usual rotations
/// and scalings); anything else goes to the exact test.
#[inline(always)]
pub(crate) fn frobenius_regular<T: Real, const N: usize>(det: T, f: T) -> bool {
    const { assert!(N == 3 || N == 4) };
    let k = T::from_f64(2.0 * ((1u64 << N) as f64 * T::EPSILON.to_f64()).powi(2) / (N as f64).powi(N as i32));
    let f2 = f * f;
    // τ is added rather than compared, for one comparison: the bound is then at least τ, and
    // what its products lose to underflow is far below τ.
    let tau = T::MIN_POSITIVE * T::from_f64((1u64 << 26) as f64);
    det * det > if N == 4 { f2 * f2 } else { f2 * f } * k + tau
}

/// The sum of the squares of all elements, for [`frobenius_regular`]: row by row across the
/// columns, then the row sums pairwise. Any order will do (every term is ≥ 0); this one keeps
/// the chains of dependent additions short (one chain of N² took 64 cycles for an f64 4×4).
#[inline(always)]
pub(crate) fn sum_of_squares<T: Real, const N: usize>(cols: &[[T; N]; N]) -> T {
    let mut rows = cols[0].map(|v| v * v);
    for c in &cols[1..] {
        for (r, &v) in rows.iter_mut().zip(c) {
            *r += v * v;
        }
    }
    rows.chunks(2).map(|p| p.iter().fold(T::ZERO, |s, &v| s + v)).fold(T::ZERO, |s, v| s + v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Entries of every magnitude an f32 has, subnormals included, and zeros.
    fn entry() -> impl Strategy<Value = f32> {
        prop_oneof![
            4 => (-1.0f32..1.0, -149i32..128).prop_map(|(m, e)| m * 2f32.powi(e.min(127))),
            1 => -2.0f32..2.0,
            1 => Just(0.0f32),
        ]
    }

    /// Entries of one magnitude (any an f32 has) with mantissas and signs at random: columns
    /// of similar lengths, where the cheap test is tight enough to be exercised at its margin.
    fn similar() -> impl Strategy<Value = [f32; 16]> {
        (prop::array::uniform16(-1.0f32..1.0), -149i32..128)
            .prop_map(|(m, e)| m.map(|v| v * 2f32.powi(e.min(127) - 1) * 2.0))
    }

    fn l2<const N: usize>(c: &[f32; N]) -> f64 {
        c.iter().map(|&x| f64::from(x) * f64::from(x)).sum::<f64>().sqrt()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 20000, ..ProptestConfig::default() })]

        /// The cheap test never passes where the exact one fails, for determinants placed
        /// around the exact bound (where the margin matters) and anywhere else; and where it
        /// passes, `1/det` is normal and the inverse finite, as its callers assume.
        #[test]
        fn the_cheap_test_implies_the_exact_one(
            any in prop::array::uniform16(entry()),
            near in similar(),
            f in 0.25f64..8.0,
            free in entry(),
        ) {
            for c in [any, near] {
                let three = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
                let m3 = crate::Matrix3::from_cols_array([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]]);
                let bound = 8.0 * f64::from(f32::EPSILON) * three.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, m3.determinant()] {
                    if frobenius_regular::<f32, 3>(det, sum_of_squares(&three)) {
                        prop_assert!(!hadamard_singular(det, &three), "{three:?}, det {det}");
                    }
                }
                let four = [[c[0], c[1], c[2], c[3]], [c[4], c[5], c[6], c[7]], [c[8], c[9], c[10], c[11]], [c[12], c[13], c[14], c[15]]];
                let m4 = crate::Matrix4::from_cols_array(c);
                let bound = 16.0 * f64::from(f32::EPSILON) * four.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, m4.determinant_scalar()] {
                    if frobenius_regular::<f32, 4>(det, sum_of_squares(&four)) {
                        prop_assert!(!hadamard_singular(det, &four), "{four:?}, det {det}");
                    }
                }
                // With the matrices' own determinants, 1/det is normal and the inverse finite
                // (the inverses return their fast path's result unchecked).
                let det = m3.determinant();
                if frobenius_regular::<f32, 3>(det, sum_of_squares(&three)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(m3.inverse_scalar().is_ok_and(|i| i.is_finite()), "{m3:?}");
                }
                let det = m4.determinant_scalar();
                if frobenius_regular::<f32, 4>(det, sum_of_squares(&four)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(m4.inverse_scalar().is_ok_and(|i| i.is_finite()), "{m4:?}");
                }
            }
        }
    }

    #[test]
    fn non_finite_columns_are_singular() {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let cols = [[1.0, 0.0, 0.0], [0.0, bad, 0.0], [0.0, 0.0, 1.0]];
            for det in [1.0, bad, f32::INFINITY] {
                assert!(!frobenius_regular::<f32, 3>(det, sum_of_squares(&cols)));
                assert!(hadamard_singular(det, &cols));
            }
        }
        assert!(hadamard_singular(0.0f64, &[[0.0; 2]; 2]));
    }
}
