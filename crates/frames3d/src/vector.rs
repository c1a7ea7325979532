//! Vectors: directions and displacements, `(x, y, z, 0)` in homogeneous coordinates.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::space::impl_phantom_traits;
use crate::xyz::impl_xyz_common;
use crate::{Error, Real, Untyped, Vector4};

/// A vector in 3-D: a direction with a length, living in the space `S`.
///
/// Vectors add, subtract and scale; they are not points (see [`Point`](crate::Point)). In
/// homogeneous coordinates a vector is `(x, y, z, 0)`, so a translation leaves it unchanged.
///
/// Use the aliases [`Vec3`](crate::Vec3) (`f32`) and [`DVec3`](crate::DVec3) (`f64`) for the
/// untyped space, or name the spaces: `Vec3<S>` here, `typed::DVec3<S>` for `f64`.
///
/// ```
/// use frames3d::Vec3;
/// let a = Vec3::new(1.0, 0.0, 0.0);
/// let b = Vec3::new(0.0, 1.0, 0.0);
/// assert_eq!(a.cross(b), Vec3::Z);
/// assert_eq!((a + b) * 2.0, Vec3::new(2.0, 2.0, 0.0));
/// ```
#[repr(C)]
pub struct Vec3<S = Untyped, T = f32> {
    /// x coordinate.
    pub x: T,
    /// y coordinate.
    pub y: T,
    /// z coordinate.
    pub z: T,
    space: PhantomData<fn() -> S>,
}

/// The precision-generic name of [`Vec3`](crate::typed::Vec3) (`Vector<T, S>` for
/// `Vec3<S, T>`), for code generic over `f32` and `f64`.
pub type Vector<T, S = Untyped> = Vec3<S, T>;

impl_phantom_traits!(Vector<T, S> { x, y, z });
impl_xyz_common!(Vector, "Vec3", "vector");

impl<T: Real, S> Vector<T, S> {
    /// The zero vector.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::ZERO.to_array(), [0.0, 0.0, 0.0]);
    /// ```
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO, T::ZERO);
    /// All ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::ONE.to_array(), [1.0, 1.0, 1.0]);
    /// ```
    pub const ONE: Self = Self::new(T::ONE, T::ONE, T::ONE);
    /// All minus ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::NEG_ONE.to_array(), [-1.0, -1.0, -1.0]);
    /// ```
    pub const NEG_ONE: Self = Self::new(T::NEG_ONE, T::NEG_ONE, T::NEG_ONE);
    /// The unit vector along x, `v1` of the standard basis.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::X.to_array(), [1.0, 0.0, 0.0]);
    /// ```
    pub const X: Self = Self::new(T::ONE, T::ZERO, T::ZERO);
    /// The unit vector along y, `v2` of the standard basis.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::Y.to_array(), [0.0, 1.0, 0.0]);
    /// ```
    pub const Y: Self = Self::new(T::ZERO, T::ONE, T::ZERO);
    /// The unit vector along z, `v3` of the standard basis.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::Z.to_array(), [0.0, 0.0, 1.0]);
    /// ```
    pub const Z: Self = Self::new(T::ZERO, T::ZERO, T::ONE);
    /// The unit vector along −x.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::NEG_X.to_array(), [-1.0, 0.0, 0.0]);
    /// ```
    pub const NEG_X: Self = Self::new(T::NEG_ONE, T::ZERO, T::ZERO);
    /// The unit vector along −y.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::NEG_Y.to_array(), [0.0, -1.0, 0.0]);
    /// ```
    pub const NEG_Y: Self = Self::new(T::ZERO, T::NEG_ONE, T::ZERO);
    /// The unit vector along −z.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::NEG_Z.to_array(), [0.0, 0.0, -1.0]);
    /// ```
    pub const NEG_Z: Self = Self::new(T::ZERO, T::ZERO, T::NEG_ONE);

    /// All three coordinates equal to `v`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::splat(2.0), frames3d::Vec3::new(2.0, 2.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn splat(v: T) -> Self {
        Self::new(v, v, v)
    }

    /// Dot product.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(1.0, 2.0, 3.0).dot(Vec3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product, right-handed: `X × Y = Z`.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::Y.cross(Vec3::Z), Vec3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::new(self.y * o.z - self.z * o.y, self.z * o.x - self.x * o.z, self.x * o.y - self.y * o.x)
    }

    /// Squared length.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, 2.0, 2.0).length_squared(), 9.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// Euclidean length, right wherever it is representable (components whose squares under-
    /// or overflow are rescaled first).
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, 2.0, 2.0).length(), 3.0);
    /// assert_eq!(frames3d::Vec3::new(3e30, 4e30, 0.0).length(), 5e30);
    /// ```
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        let n = self.length_squared();
        // Where the square under- or overflows, the length is found on the rescaled components.
        if n.is_positive_normal() {
            n.sqrt()
        } else {
            crate::kernels::scalar::length_rescaled(&self.to_array())
        }
    }

    /// The unit vector in the same direction, or [`Error::ZeroLength`] for a zero vector and
    /// [`Error::NonFinite`] for an infinite or NaN one. Exact in direction at every scale: a
    /// vector whose squared length under- or overflows is scaled first.
    ///
    /// ```
    /// use frames3d::{Error, Vec3};
    /// assert_eq!(Vec3::new(0.0, 3.0, 4.0).try_normalize(), Ok(Vec3::new(0.0, 0.6, 0.8)));
    /// let big = Vec3::new(0.0, 3e30, 4e30).try_normalize().unwrap(); // |v|² overflows f32
    /// assert!((big - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
    /// assert_eq!(Vec3::ZERO.try_normalize(), Err(Error::ZeroLength));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        let ls = self.length_squared();
        // The common case first: a normal, finite |v|².
        if ls.is_positive_normal() {
            return Ok(self.unit_of_length(ls.sqrt()));
        }
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroLength);
        }
        // |v|² under- or overflowed: scale the largest coordinate to 1 first.
        let s = self / m;
        Ok(s.unit_of_length(s.length()))
    }

    /// `self` over its `length`. `f32` divides: one instruction for the three lanes, each
    /// quotient correctly rounded. `f64` multiplies by `1/length`, within an ulp of the
    /// quotients: its three quotients take two divider instructions, on the unit the square
    /// root has just used (1.32× glam's time), where the reciprocal takes one.
    #[inline(always)]
    fn unit_of_length(self, length: T) -> Self {
        if core::mem::size_of::<T>() == 8 { self * (T::ONE / length) } else { self / length }
    }

    /// The unit vector in the same direction, or `fallback` where
    /// [`try_normalize`](Self::try_normalize) fails (zero, infinite or NaN).
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(2.0, 0.0, 0.0).normalize_or(Vec3::Z), Vec3::X);
    /// assert_eq!(Vec3::ZERO.normalize_or(Vec3::Z), Vec3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        self.try_normalize().unwrap_or(fallback)
    }

    /// The unit vector in the same direction, or the zero vector where
    /// [`try_normalize`](Self::try_normalize) fails (zero, infinite or NaN).
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(0.0, 0.0, 5.0).normalize_or_zero(), Vec3::Z);
    /// assert_eq!(Vec3::ZERO.normalize_or_zero(), Vec3::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or(Self::ZERO)
    }

    /// True if the length is 1 within `4ε` in the squared length (what glam's `is_normalized`
    /// tests, to its precision).
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert!(Vec3::X.is_normalized());
    /// assert!(!Vec3::new(1.0, 1.0, 0.0).is_normalized());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_normalized(self) -> bool {
        (self.length_squared() - T::ONE).abs() <= T::EPSILON * T::from_f64(4.0)
    }

    /// The distance between the tips of two vectors from one origin, `|self − o|`.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::X.distance(Vec3::new(1.0, 3.0, 4.0)), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> T {
        (self - o).length()
    }

    /// The absolute value of each coordinate.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(-1.0, 2.0, -0.0).abs(), Vec3::new(1.0, 2.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn abs(self) -> Self {
        Self::new(self.x.abs(), self.y.abs(), self.z.abs())
    }

    /// The sum of the coordinates.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, 2.0, 3.0).element_sum(), 6.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn element_sum(self) -> T {
        self.x + self.y + self.z
    }

    /// Linear interpolation `(1 − t)·self + t·o`.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::ZERO.lerp(Vec3::X, 0.25), Vec3::new(0.25, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: T) -> Self {
        self * (T::ONE - t) + o * t
    }

    /// The largest absolute coordinate.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, -5.0, 3.0).max_abs(), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// Homogeneous coordinates `(x, y, z, 0)`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, 2.0, 3.0).to_homogeneous().to_array(), [1.0, 2.0, 3.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_homogeneous(self) -> Vector4<T> {
        Vector4::new(self.x, self.y, self.z, T::ZERO)
    }
}

impl<T: Real, S> Add for Vector<T, S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real, S> Sub for Vector<T, S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real, S> Neg for Vector<T, S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Real, S> Mul<T> for Vector<T, S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real, S> Div<T> for Vector<T, S> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        let [x, y, z] = T::vec3_div([self.x, self.y, self.z], s);
        Self::new(x, y, z)
    }
}

impl<T: Real, S> Mul for Vector<T, S> {
    type Output = Self;
    /// The component-wise product, as glam's `Vec3 * Vec3`.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(1.0, 2.0, 3.0) * Vec3::splat(2.0), Vec3::new(2.0, 4.0, 6.0));
    /// ```
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }
}

impl<T: Real, S> Div for Vector<T, S> {
    type Output = Self;
    /// The component-wise quotient.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// assert_eq!(Vec3::new(2.0, 4.0, 6.0) / Vec3::splat(2.0), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    fn div(self, o: Self) -> Self {
        Self::new(self.x / o.x, self.y / o.y, self.z / o.z)
    }
}

impl<T: Real, S> MulAssign for Vector<T, S> {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl<T: Real, S> core::iter::Sum for Vector<T, S> {
    /// The sum, left to right from zero.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// let s: Vec3 = [Vec3::X, Vec3::Y, Vec3::X].into_iter().sum();
    /// assert_eq!(s, Vec3::new(2.0, 1.0, 0.0));
    /// ```
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::ZERO, |a, b| a + b)
    }
}

impl<'a, T: Real, S> core::iter::Sum<&'a Self> for Vector<T, S> {
    fn sum<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
        iter.fold(Self::ZERO, |a, b| a + *b)
    }
}

impl<T: Real, S> core::iter::Product for Vector<T, S> {
    /// The component-wise product, left to right from one.
    ///
    /// ```
    /// use frames3d::Vec3;
    /// let p: Vec3 = [Vec3::splat(2.0), Vec3::new(1.0, 2.0, 3.0)].into_iter().product();
    /// assert_eq!(p, Vec3::new(2.0, 4.0, 6.0));
    /// ```
    fn product<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::ONE, |a, b| a * b)
    }
}

impl<T: Real, S> AddAssign for Vector<T, S> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<T: Real, S> SubAssign for Vector<T, S> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<T: Real, S> MulAssign<T> for Vector<T, S> {
    #[inline]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}

impl<T: Real, S> DivAssign<T> for Vector<T, S> {
    #[inline]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}

macro_rules! scalar_times_vector {
    ($t:ty) => {
        impl<S> Mul<Vector<$t, S>> for $t {
            type Output = Vector<$t, S>;
            #[inline]
            fn mul(self, v: Vector<$t, S>) -> Vector<$t, S> {
                v * self
            }
        }
    };
}
scalar_times_vector!(f32);
scalar_times_vector!(f64);
