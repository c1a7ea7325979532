//! `Point3A`: an `f32` point held in one 16-byte SIMD register, the point beside `Vec3A`.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Mul, Sub, SubAssign};

use crate::Untyped;
use crate::kernels::f32x4::{self, F32x4};
use crate::typed::{Affine3A, Point3, Vec3A};
use crate::xyz_a::impl_xyz_a_common;

/// An `f32` point in one 16-byte SIMD register: [`Point3`](crate::typed::Point3) as
/// [`Vec3A`](crate::typed::Vec3A) is [`Vec3`](crate::typed::Vec3), the same operations and
/// the same bits, passed and returned in one register.
///
/// glam has no point type and moves points as `Vec3A` (`transform_point3a`); here a point
/// stays a point, so `point − point` is a `Vec3A` and a translation moves a `Point3A` but not
/// a `Vec3A`. The coordinates read and write through `Deref` to a `Point3`.
///
/// ```
/// use frames3d::{Affine3A, Point3A, Vec3, Vec3A};
/// let a = Affine3A::translation(Vec3::new(1.0, 2.0, 3.0));
/// let p = a * Point3A::ORIGIN;
/// assert_eq!(p, Point3A::new(1.0, 2.0, 3.0));
/// assert_eq!(p - Point3A::ORIGIN, Vec3A::new(1.0, 2.0, 3.0));
/// assert_eq!(a * Vec3A::X, Vec3A::X); // vectors do not move
/// ```
#[repr(transparent)]
pub struct Point3A<S = Untyped> {
    pub(crate) v: F32x4,
    space: PhantomData<fn() -> S>,
}

impl_xyz_a_common!(Point3A, Point3, "Point3A", "point", from_point3, to_point3);

impl<S> Point3A<S> {
    /// The origin.
    ///
    /// ```
    /// assert_eq!(frames3d::Point3A::ORIGIN.to_array(), [0.0; 3]);
    /// ```
    pub const ORIGIN: Self = Self::new(0.0, 0.0, 0.0);

    /// The vector from the origin to this point.
    ///
    /// ```
    /// use frames3d::{Point3A, Vec3A};
    /// assert_eq!(Point3A::new(1.0, 2.0, 3.0).to_vector(), Vec3A::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_vector(self) -> Vec3A<S> {
        Vec3A::from_lanes(self.v)
    }

    /// The point the vector reaches from the origin.
    ///
    /// ```
    /// use frames3d::{Point3A, Vec3A};
    /// assert_eq!(Point3A::from_vector(Vec3A::X), Point3A::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_vector(v: Vec3A<S>) -> Self {
        Self::from_lanes(v.v)
    }

    /// The affine combination `(1 − α)·self + α·o`, as [`Point3::lerp`](crate::typed::Point3::lerp)
    /// (α = 0 and α = 1 give the end points exactly).
    ///
    /// ```
    /// use frames3d::Point3A;
    /// assert_eq!(Point3A::ORIGIN.lerp(Point3A::new(4.0, 0.0, 0.0), 0.25), Point3A::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, alpha: f32) -> Self {
        let (a, b) = (f32x4::mul(f32x4::splat(1.0 - alpha), self.v), f32x4::mul(f32x4::splat(alpha), o.v));
        Self::from_lanes(f32x4::add(a, b))
    }

    /// The midpoint of the segment from `self` to `o`.
    ///
    /// ```
    /// use frames3d::Point3A;
    /// assert_eq!(Point3A::new(0.0, 2.0, 4.0).midpoint(Point3A::new(2.0, 2.0, 0.0)), Point3A::new(1.0, 2.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn midpoint(self, o: Self) -> Self {
        self.lerp(o, 0.5)
    }

    /// The distance between two points, `|self − o|`.
    ///
    /// ```
    /// use frames3d::Point3A;
    /// assert_eq!(Point3A::new(1.0, 1.0, 1.0).distance(Point3A::new(1.0, 4.0, 5.0)), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> f32 {
        (self - o).length()
    }
}

impl<S> Sub for Point3A<S> {
    type Output = Vec3A<S>;
    /// `point − point = vector`.
    #[inline]
    fn sub(self, o: Self) -> Vec3A<S> {
        Vec3A::from_lanes(f32x4::sub(self.v, o.v))
    }
}

impl<S> Add<Vec3A<S>> for Point3A<S> {
    type Output = Self;
    /// `point + vector = point`.
    #[inline]
    fn add(self, d: Vec3A<S>) -> Self {
        Self::from_lanes(f32x4::add(self.v, d.v))
    }
}

impl<S> Sub<Vec3A<S>> for Point3A<S> {
    type Output = Self;
    /// `point − vector = point`.
    #[inline]
    fn sub(self, d: Vec3A<S>) -> Self {
        Self::from_lanes(f32x4::sub(self.v, d.v))
    }
}

impl<S> AddAssign<Vec3A<S>> for Point3A<S> {
    #[inline]
    fn add_assign(&mut self, d: Vec3A<S>) {
        *self = *self + d;
    }
}

impl<S> SubAssign<Vec3A<S>> for Point3A<S> {
    #[inline]
    fn sub_assign(&mut self, d: Vec3A<S>) {
        *self = *self - d;
    }
}

impl<Src, Dst> Affine3A<Src, Dst, f32> {
    /// The map applied to a point, as [`transform_point`](Self::transform_point) in one
    /// register (glam's `transform_point3a`). Also `affine * p`.
    ///
    /// ```
    /// use frames3d::{Affine3A, Point3, Point3A, Vec3};
    /// let a = Affine3A::translation(Vec3::X) * Affine3A::rotation_z(core::f32::consts::FRAC_PI_2);
    /// let p = Point3::new(1.0, 2.0, 3.0);
    /// assert_eq!(a.transform_point3a(Point3A::from(p)), Point3A::from(a.transform_point(p)));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_point3a(&self, p: Point3A<Src>) -> Point3A<Dst> {
        Point3A::from_lanes(f32x4::affine_point(self.columns(), p.v))
    }
}

impl<Src, Dst> Mul<Point3A<Src>> for Affine3A<Src, Dst, f32> {
    type Output = Point3A<Dst>;
    #[inline]
    fn mul(self, p: Point3A<Src>) -> Point3A<Dst> {
        self.transform_point3a(p)
    }
}
