//! `Vec3A`: an `f32` vector held in one 16-byte SIMD register, as glam's `Vec3A`.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::kernels::f32x4::{self, F32x4};
use crate::typed::{Affine3A, Vec3};
use crate::xyz_a::impl_xyz_a_common;
use crate::{Error, Float, Untyped};

/// An `f32` vector in one 16-byte SIMD register (SSE2 on x86-64, NEON on aarch64): glam's
/// `Vec3A`, for arithmetic-heavy loops.
///
/// A [`Vec3`](crate::typed::Vec3) is three floats, 12 bytes; moving one through a function
/// call or a loop takes several instructions, and every operation loads and stores lanes.
/// A `Vec3A` is 16 bytes, aligned to 16, passed and returned in one register, and its
/// arithmetic is one instruction per operation. It computes the same operations in the same
/// order as `Vec3`, so the results are the same bits; convert with `From` both ways.
///
/// The coordinates read and write through [`Deref`](core::ops::Deref) to a `Vec3` (`v.x`,
/// `v.y = 2.0`). The fourth lane is padding and never a coordinate: equality, `is_finite` and
/// the conversions ignore it. As glam's, it adds, subtracts, multiplies and divides by a
/// scalar lane by lane too (`v + 1.0`).
///
/// ```
/// use frames3d::{Vec3, Vec3A};
/// let mut v = Vec3A::new(1.0, 2.0, 3.0);
/// v += Vec3A::X * 2.0;
/// assert_eq!((v.x, v.y, v.z), (3.0, 2.0, 3.0));
/// assert_eq!(v.cross(Vec3A::Y), Vec3A::from(Vec3::new(3.0, 2.0, 3.0).cross(Vec3::Y)));
/// assert_eq!(core::mem::size_of::<Vec3A>(), 16);
/// ```
#[repr(transparent)]
pub struct Vec3A<S = Untyped> {
    pub(crate) v: F32x4,
    space: PhantomData<fn() -> S>,
}

impl_xyz_a_common!(Vec3A, Vec3, "Vec3A", "vector", from_vec3, to_vec3);

impl<S> Vec3A<S> {
    /// The zero vector.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::ZERO.to_array(), [0.0; 3]);
    /// ```
    pub const ZERO: Self = Self::new(0.0, 0.0, 0.0);
    /// All ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::ONE.to_array(), [1.0; 3]);
    /// ```
    pub const ONE: Self = Self::new(1.0, 1.0, 1.0);
    /// All minus ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::NEG_ONE.to_array(), [-1.0; 3]);
    /// ```
    pub const NEG_ONE: Self = Self::new(-1.0, -1.0, -1.0);
    /// The unit vector along x.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::X.to_array(), [1.0, 0.0, 0.0]);
    /// ```
    pub const X: Self = Self::new(1.0, 0.0, 0.0);
    /// The unit vector along y.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::Y.to_array(), [0.0, 1.0, 0.0]);
    /// ```
    pub const Y: Self = Self::new(0.0, 1.0, 0.0);
    /// The unit vector along z.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::Z.to_array(), [0.0, 0.0, 1.0]);
    /// ```
    pub const Z: Self = Self::new(0.0, 0.0, 1.0);

    /// All three coordinates `v`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::splat(2.0).to_array(), [2.0; 3]);
    /// ```
    #[inline]
    #[must_use]
    pub fn splat(v: f32) -> Self {
        Self::from_lanes(f32x4::splat(v))
    }

    /// Dot product, `(x·x' + y·y') + z·z'` as `Vec3::dot`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 2.0, 3.0).dot(Vec3A::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> f32 {
        f32x4::dot3(self.v, o.v)
    }

    /// Cross product, right-handed: `X × Y = Z`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::X.cross(Vec3A::Y), Vec3A::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::from_lanes(f32x4::cross(self.v, o.v))
    }

    /// Squared length.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::new(1.0, 2.0, 2.0).length_squared(), 9.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> f32 {
        self.dot(self)
    }

    /// Euclidean length, right wherever it is representable, as
    /// [`Vec3::length`](crate::typed::Vec3::length).
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 2.0, 2.0).length(), 3.0);
    /// assert_eq!(Vec3A::new(3e30, 4e30, 0.0).length(), 5e30);
    /// ```
    #[inline]
    #[must_use]
    pub fn length(self) -> f32 {
        let n = self.length_squared();
        if n.is_positive_normal() { n.sqrt() } else { self.to_vec3().length() }
    }

    /// The distance between the tips of two vectors from one origin, `|self − o|`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::X.distance(Vec3A::new(1.0, 3.0, 4.0)), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> f32 {
        (self - o).length()
    }

    /// The unit vector in the same direction, or [`Error::ZeroLength`] for a zero vector and
    /// [`Error::NonFinite`] for an infinite or NaN one; exact in direction at every scale, as
    /// [`Vec3::try_normalize`](crate::typed::Vec3::try_normalize).
    ///
    /// ```
    /// use frames3d::{Error, Vec3A};
    /// assert_eq!(Vec3A::new(0.0, 3.0, 4.0).try_normalize(), Ok(Vec3A::new(0.0, 0.6, 0.8)));
    /// assert_eq!(Vec3A::ZERO.try_normalize(), Err(Error::ZeroLength));
    /// assert_eq!(Vec3A::new(f32::NAN, 0.0, 0.0).try_normalize(), Err(Error::NonFinite));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        match self.normalize_common() {
            Some(u) => Ok(u),
            None => normalize_rare(self.to_vec3()),
        }
    }

    /// The common path of the normalisations: `self / |self|` where the squared length is a
    /// positive normal number, `None` elsewhere.
    #[inline]
    fn normalize_common(self) -> Option<Self> {
        let ls = self.length_squared();
        ls.is_positive_normal().then(|| self / ls.sqrt())
    }

    /// The unit vector in the same direction, or `fallback` where
    /// [`try_normalize`](Self::try_normalize) fails.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::ZERO.normalize_or(Vec3A::Z), Vec3A::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        match self.normalize_common() {
            Some(u) => u,
            None => Self::from_lanes(normalize_or_rare(self.v, fallback.v)),
        }
    }

    /// The unit vector in the same direction, or zero where
    /// [`try_normalize`](Self::try_normalize) fails.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(0.0, 0.0, 5.0).normalize_or_zero(), Vec3A::Z);
    /// assert_eq!(Vec3A::ZERO.normalize_or_zero(), Vec3A::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or(Self::ZERO)
    }

    /// True if the length is 1 within `4ε` in the squared length, as `Vec3::is_normalized`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert!(Vec3A::X.is_normalized());
    /// assert!(!Vec3A::ONE.is_normalized());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_normalized(self) -> bool {
        self.to_vec3().is_normalized()
    }

    /// The absolute value of each coordinate.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(-1.0, 2.0, -3.0).abs(), Vec3A::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn abs(self) -> Self {
        Self::from_lanes(f32x4::abs(self.v))
    }

    /// The component-wise minimum (a NaN loses to a number), as `Vec3::min`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 5.0, -2.0).min(Vec3A::new(3.0, 4.0, -1.0)), Vec3A::new(1.0, 4.0, -2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn min(self, o: Self) -> Self {
        Self::from_vec3(self.to_vec3().min(o.to_vec3()))
    }

    /// The component-wise maximum (a NaN loses to a number), as `Vec3::max`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 5.0, -2.0).max(Vec3A::new(3.0, 4.0, -1.0)), Vec3A::new(3.0, 5.0, -1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn max(self, o: Self) -> Self {
        Self::from_vec3(self.to_vec3().max(o.to_vec3()))
    }

    /// Linear interpolation `(1 − t)·self + t·o`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::ZERO.lerp(Vec3A::X, 0.25), Vec3A::new(0.25, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: f32) -> Self {
        self * (1.0 - t) + o * t
    }
}

/// The lane-wise operators, each one instruction.
macro_rules! lanewise {
    ($op:ident, $f:ident, $assign:ident, $af:ident, $k:ident) => {
        impl<S> $op for Vec3A<S> {
            type Output = Self;
            #[inline]
            fn $f(self, o: Self) -> Self {
                Self::from_lanes(f32x4::$k(self.v, o.v))
            }
        }
        impl<S> $op<f32> for Vec3A<S> {
            type Output = Self;
            #[inline]
            fn $f(self, s: f32) -> Self {
                Self::from_lanes(f32x4::$k(self.v, f32x4::splat(s)))
            }
        }
        impl<S> $assign for Vec3A<S> {
            #[inline]
            fn $af(&mut self, o: Self) {
                *self = $op::$f(*self, o);
            }
        }
        impl<S> $assign<f32> for Vec3A<S> {
            #[inline]
            fn $af(&mut self, s: f32) {
                *self = $op::$f(*self, s);
            }
        }
    };
}
lanewise!(Add, add, AddAssign, add_assign, add);
lanewise!(Sub, sub, SubAssign, sub_assign, sub);
lanewise!(Mul, mul, MulAssign, mul_assign, mul);
lanewise!(Div, div, DivAssign, div_assign, div);

impl<S> Neg for Vec3A<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::from_lanes(f32x4::neg(self.v))
    }
}

impl<S> Mul<Vec3A<S>> for f32 {
    type Output = Vec3A<S>;
    #[inline]
    fn mul(self, v: Vec3A<S>) -> Vec3A<S> {
        v * self
    }
}

impl<S> core::iter::Sum for Vec3A<S> {
    /// The sum, left to right from zero.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// let s: Vec3A = [Vec3A::X, Vec3A::Y, Vec3A::X].into_iter().sum();
    /// assert_eq!(s, Vec3A::new(2.0, 1.0, 0.0));
    /// ```
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::ZERO, |a, b| a + b)
    }
}

impl<Src, Dst> Affine3A<Src, Dst, f32> {
    /// The map applied to a vector (the translation does not move it), as
    /// [`transform_vector`](Self::transform_vector) in one register: glam's
    /// `transform_vector3a`. Also `affine * v`.
    ///
    /// ```
    /// use frames3d::{Affine3A, Vec3, Vec3A};
    /// let a = Affine3A::translation(Vec3::X) * Affine3A::rotation_z(core::f32::consts::FRAC_PI_2);
    /// assert_eq!(a.transform_vector3a(Vec3A::X), Vec3A::from(a.transform_vector(Vec3::X)));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_vector3a(&self, v: Vec3A<Src>) -> Vec3A<Dst> {
        Vec3A::from_lanes(f32x4::linear(self.columns(), v.v))
    }
}

impl<Src, Dst> Mul<Vec3A<Src>> for Affine3A<Src, Dst, f32> {
    type Output = Vec3A<Dst>;
    #[inline]
    fn mul(self, v: Vec3A<Src>) -> Vec3A<Dst> {
        self.transform_vector3a(v)
    }
}

/// `try_normalize` for the vectors whose squared length is not a positive normal number (zero,
/// tiny, huge or not finite): `Vec3`'s rescaling code, out of line so that the common path
/// inlines small.
#[cold]
#[inline(never)]
fn normalize_rare<S>(v: Vec3<S>) -> Result<Vec3A<S>, Error> {
    v.try_normalize().map(Vec3A::from_vec3)
}

/// `normalize_or` for the same vectors. The C ABI passes the lanes in registers, where Rust's
/// passes them and the `Result` through memory, so the common path needs no stack frame (on
/// aarch64 it executes 14 instructions, glam's 23; on x86-64 16, glam's 29).
#[cold]
#[inline(never)]
// Called only from Rust: the lint's concern, a C caller's idea of `__m128`, does not arise.
#[allow(improper_ctypes_definitions)]
extern "C" fn normalize_or_rare(v: F32x4, fallback: F32x4) -> F32x4 {
    match normalize_rare::<Untyped>(Vec3A::from_lanes(v).to_vec3()) {
        Ok(u) => u.v,
        Err(_) => fallback,
    }
}
