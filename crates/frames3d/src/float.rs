//! The arithmetic of `f32` and `f64` that the crate computes with.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// The constants and functions of `f32` and `f64` the crate computes with (implemented for
/// those two only: the trait is sealed). Generic code names [`Real`](crate::Real), which
/// has this trait's items.
///
/// ```
/// use frames3d::Float;
/// fn half<T: Float>(x: T) -> T { x * T::HALF }
/// assert_eq!(half(3.0f32), 1.5);
/// assert_eq!(Float::sqrt(9.0f64), 3.0);
/// ```
pub trait Float:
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
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::ZERO, 0.0);
    /// ```
    const ZERO: Self;
    /// 1.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f64 as Float>::ONE, 1.0);
    /// ```
    const ONE: Self;
    /// −1.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::NEG_ONE, -1.0);
    /// ```
    const NEG_ONE: Self;
    /// 2.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::TWO, 2.0);
    /// ```
    const TWO: Self;
    /// 0.5.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f64 as Float>::HALF, 0.5);
    /// ```
    const HALF: Self;
    /// π.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::PI, std::f32::consts::PI);
    /// ```
    const PI: Self;
    /// π/2.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f64 as Float>::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    /// ```
    const FRAC_PI_2: Self;
    /// Machine epsilon: the gap between 1 and the next larger value.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::EPSILON, f32::EPSILON);
    /// ```
    const EPSILON: Self;
    /// The smallest positive normal value.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f64 as Float>::MIN_POSITIVE, f64::MIN_POSITIVE);
    /// ```
    const MIN_POSITIVE: Self;
    /// Positive infinity.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert!(!<f32 as Float>::INFINITY.is_finite());
    /// ```
    const INFINITY: Self;
    /// Not a number.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert!(<f64 as Float>::NAN.is_nan());
    /// ```
    const NAN: Self;

    /// The value nearest to `x` (for `f32`, `x as f32`).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(<f32 as Float>::from_f64(0.1), 0.1f32);
    /// ```
    fn from_f64(x: f64) -> Self;
    /// The value widened (or kept) to `f64`.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::to_f64(0.5f32), 0.5f64);
    /// ```
    fn to_f64(self) -> f64;
    /// True for a positive, normal (not subnormal), finite number; false for zero, NaN and
    /// infinities. One integer comparison of the bits, which the compiler keeps (the two
    /// float comparisons it turned into several).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert!(Float::is_positive_normal(1e-30f32));
    /// assert!(!Float::is_positive_normal(1e-40f32) && !Float::is_positive_normal(-1.0f32));
    /// assert!(!Float::is_positive_normal(f64::INFINITY) && !Float::is_positive_normal(f64::NAN));
    /// ```
    fn is_positive_normal(self) -> bool;
    /// Square root.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::sqrt(9.0f32), 3.0);
    /// ```
    fn sqrt(self) -> Self;
    /// Sine (radians).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::sin(0.0f64), 0.0);
    /// ```
    fn sin(self) -> Self;
    /// Cosine (radians).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::cos(0.0f32), 1.0);
    /// ```
    fn cos(self) -> Self;
    /// Sine and cosine (radians).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::sin_cos(0.0f64), (0.0, 1.0));
    /// ```
    fn sin_cos(self) -> (Self, Self);
    /// Tangent (radians).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::tan(0.0f32), 0.0);
    /// ```
    fn tan(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::atan2(1.0f64, 1.0), std::f64::consts::FRAC_PI_4);
    /// ```
    fn atan2(self, x: Self) -> Self;
    /// Arcsine.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::asin(1.0f32), std::f32::consts::FRAC_PI_2);
    /// ```
    fn asin(self) -> Self;
    /// Arccosine.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::acos(1.0f64), 0.0);
    /// ```
    fn acos(self) -> Self;
    /// Absolute value.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::abs(-2.0f32), 2.0);
    /// ```
    fn abs(self) -> Self;
    /// Larger of two values (a NaN loses).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::max(1.0f64, f64::NAN), 1.0);
    /// ```
    fn max(self, other: Self) -> Self;
    /// Smaller of two values (a NaN loses).
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::min(1.0f32, 2.0), 1.0);
    /// ```
    fn min(self, other: Self) -> Self;
    /// The magnitude of `self` with the sign of `sign`.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::copysign(2.0f64, -0.0), -2.0);
    /// ```
    fn copysign(self, sign: Self) -> Self;
    /// True unless infinite or NaN.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert!(!Float::is_finite(f32::NAN));
    /// ```
    fn is_finite(self) -> bool;
    /// True for NaN.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert!(Float::is_nan(f64::NAN));
    /// ```
    fn is_nan(self) -> bool;
    /// Degrees to radians.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::to_radians(180.0f64), std::f64::consts::PI);
    /// ```
    fn to_radians(self) -> Self;
    /// Radians to degrees.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::to_degrees(std::f32::consts::PI), 180.0);
    /// ```
    fn to_degrees(self) -> Self;
    /// `self * a + b`, rounded once.
    ///
    /// ```
    /// use frames3d::Float;
    /// assert_eq!(Float::mul_add(2.0f32, 3.0, 1.0), 7.0);
    /// ```
    fn mul_add(self, a: Self, b: Self) -> Self;
}

/// The elementary functions from std, or from libm where the `libm` feature asks for it (it is
/// preferred over std, as in glam, so that `--features libm` tests the no_std build's math).
#[cfg(all(feature = "std", not(feature = "libm")))]
macro_rules! elementary {
    ($t:ident, $name:ident, $libm:ident, $($arg:ident),*) => {
        $t::$name($($arg),*)
    };
}
#[cfg(feature = "libm")]
macro_rules! elementary {
    ($t:ident, $name:ident, $libm:ident, $($arg:ident),*) => {
        libm::$libm($($arg),*)
    };
}
#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("frames3d needs the `std` feature (the default) or, for no_std, the `libm` feature");

macro_rules! impl_float {
    ($t:ident, $sqrt:ident, $sin:ident, $cos:ident, $sincos:ident, $tan:ident, $atan2:ident, $asin:ident, $acos:ident, $fma:ident) => {
        impl Float for $t {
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
                elementary!($t, sqrt, $sqrt, self)
            }
            #[inline]
            fn sin(self) -> Self {
                elementary!($t, sin, $sin, self)
            }
            #[inline]
            fn cos(self) -> Self {
                elementary!($t, cos, $cos, self)
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                elementary!($t, sin_cos, $sincos, self)
            }
            #[inline]
            fn tan(self) -> Self {
                elementary!($t, tan, $tan, self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                elementary!($t, atan2, $atan2, self, x)
            }
            #[inline]
            fn asin(self) -> Self {
                elementary!($t, asin, $asin, self)
            }
            #[inline]
            fn acos(self) -> Self {
                elementary!($t, acos, $acos, self)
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
                elementary!($t, mul_add, $fma, self, a, b)
            }
        }
    };
}
impl_float!(f32, sqrtf, sinf, cosf, sincosf, tanf, atan2f, asinf, acosf, fmaf);
impl_float!(f64, sqrt, sin, cos, sincos, tan, atan2, asin, acos, fma);
