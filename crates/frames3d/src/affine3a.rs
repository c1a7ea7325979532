//! Affine maps without their inverse: glam's `Affine3A`, for code that composes and applies.

use core::marker::PhantomData;
use core::ops::Mul;

use crate::typed::{Point3, Vec3};
use crate::{Affine, Error, Matrix3, Matrix4, Point, Quaternion, Real, Untyped, Vector};

/// An affine map from the space `Src` to the space `Dst`, without its inverse: 64 bytes in
/// `f32` (glam's `Affine3A`), half of a [`Transform`](crate::typed::Transform).
///
/// The two types are for two kinds of use. A [`Transform`](crate::typed::Transform) carries
/// its exact inverse, so inverting it is free and exact, and composing it multiplies both
/// matrices; an `Affine3A` composes and applies at the cost of one matrix, and
/// [`try_inverse`](Self::try_inverse) computes the inverse (checked, as
/// [`Matrix4::try_inverse_affine`]). Convert between them with `From` (dropping the inverse)
/// and [`Transform::try_from`](crate::typed::Transform) (computing it). The same kernels do
/// the arithmetic, so an `Affine3A` and a `Transform` built alike apply with the same bits.
///
/// The matrix is a 4×4 whose last row is exactly `(0, 0, 0, 1)` (a −0 given there is stored
/// as +0); every constructor and product keeps it so. Composition reads like the lecture: in
/// `a * b`, `b` acts first.
///
/// Use the aliases [`Affine3A`](crate::Affine3A) (`f32`) and [`DAffine3`](crate::DAffine3)
/// (`f64`) for the untyped space, or name the spaces: `typed::Affine3A<Src, Dst>`.
///
/// ```
/// use frames3d::{Affine3A, Point3, Vec3};
/// use approx::assert_abs_diff_eq;
/// let p0 = Point3::new(4.0, 5.0, 6.0);
/// let c = Affine3A::translation(p0.to_vector())
///     * Affine3A::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 45f32.to_radians())
///     * Affine3A::translation(-p0.to_vector());
/// assert_abs_diff_eq!(c * p0, p0, epsilon = 1e-5); // the fixed point stays
/// let back = c.try_inverse()? * (c * Point3::new(1.0, 0.0, 0.0));
/// assert_abs_diff_eq!(back, Point3::new(1.0, 0.0, 0.0), epsilon = 1e-5);
/// # Ok::<(), frames3d::Error>(())
/// ```
pub struct Affine3A<Src = Untyped, Dst = Untyped, T = f32> {
    m: Matrix4<T>,
    spaces: PhantomData<fn(Src) -> Dst>,
}

impl<Src, Dst, T: Copy> Clone for Affine3A<Src, Dst, T> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<Src, Dst, T: Copy> Copy for Affine3A<Src, Dst, T> {}
impl<Src, Dst, T: PartialEq> PartialEq for Affine3A<Src, Dst, T> {
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.m == o.m
    }
}
impl<Src, Dst, T: core::fmt::Debug> core::fmt::Debug for Affine3A<Src, Dst, T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Affine3A").field("m", &self.m).finish()
    }
}
impl<Src, Dst, T: Real> core::fmt::Display for Affine3A<Src, Dst, T> {
    /// The matrix, row by row.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.m, f)
    }
}
impl<Src, Dst, T: Real> Default for Affine3A<Src, Dst, T> {
    /// The identity.
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<Src, Dst, T: Real> Affine3A<Src, Dst, T> {
    /// The identity map.
    ///
    /// ```
    /// assert_eq!(frames3d::Affine3A::IDENTITY.matrix(), frames3d::Mat4::IDENTITY);
    /// ```
    pub const IDENTITY: Self = Self::from_affine_matrix(Matrix4::IDENTITY);

    /// From a matrix whose last row is `(0, 0, 0, 1)`, which the caller guarantees.
    #[inline]
    pub(crate) const fn from_affine_matrix(m: Matrix4<T>) -> Self {
        Self { m, spaces: PhantomData }
    }

    /// The map of a 4×4 matrix whose last row is exactly `(0, 0, 0, 1)`; any other is
    /// [`Error::NotAffine`]. (The matrix need not be invertible.)
    ///
    /// ```
    /// use frames3d::{Affine3A, Error, Mat4, Vec3};
    /// let m = Mat4::from_translation(Vec3::X);
    /// assert_eq!(Affine3A::try_from_matrix(m)?.matrix(), m);
    /// assert_eq!(Affine3A::try_from_matrix(Mat4::ZERO), Err(Error::NotAffine));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_from_matrix(m: Matrix4<T>) -> Result<Self, Error> {
        m.try_exact_affine().map(Self::from_affine_matrix)
    }

    /// Translation by `d` (given in the destination's coordinates).
    ///
    /// ```
    /// use frames3d::{Affine3A, Point3, Vec3};
    /// assert_eq!(Affine3A::translation(Vec3::X) * Point3::ORIGIN, Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn translation(d: Vector<T, Dst>) -> Self {
        Self::from_affine_matrix(Matrix4::from_translation(d))
    }

    /// Rotation by `theta` radians about the x axis, counter-clockwise looking down the axis.
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat4};
    /// assert_eq!(Affine3A::rotation_x(0.5).matrix(), Mat4::from_rotation_x(0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_x(theta: T) -> Self {
        Self::from_affine_matrix(Matrix4::from_rotation_x(theta))
    }

    /// Rotation by `theta` radians about the y axis.
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat4};
    /// assert_eq!(Affine3A::rotation_y(0.5).matrix(), Mat4::from_rotation_y(0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_y(theta: T) -> Self {
        Self::from_affine_matrix(Matrix4::from_rotation_y(theta))
    }

    /// Rotation by `theta` radians about the z axis.
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat4};
    /// assert_eq!(Affine3A::rotation_z(0.5).matrix(), Mat4::from_rotation_z(0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_z(theta: T) -> Self {
        Self::from_affine_matrix(Matrix4::from_rotation_z(theta))
    }

    /// Rotation by `angle` radians about `axis` (normalised first), as
    /// [`Transform::try_from_axis_angle`](crate::typed::Transform::try_from_axis_angle): the
    /// same matrix. A zero or non-finite axis or angle is an error.
    ///
    /// ```
    /// use frames3d::{Affine3A, Error, Transform, Vec3};
    /// let a = Affine3A::try_from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.5)?;
    /// assert_eq!(a.matrix(), Transform::try_from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.5)?.matrix());
    /// assert_eq!(Affine3A::try_from_axis_angle(Vec3::ZERO, 0.5), Err(Error::ZeroAxis));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_from_axis_angle(axis: Vector<T, Dst>, angle: T) -> Result<Self, Error> {
        Ok(Self::from_mat3(crate::axis::try_rodrigues_matrix(axis, angle)?))
    }

    /// [`try_from_axis_angle`](Self::try_from_axis_angle), with the identity where that is an
    /// error (a zero axis: no rotation).
    ///
    /// ```
    /// use frames3d::{Affine3A, Vec3};
    /// assert_eq!(Affine3A::from_axis_angle(Vec3::ZERO, 0.5), Affine3A::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_axis_angle(axis: Vector<T, Dst>, angle: T) -> Self {
        Self::try_from_axis_angle(axis, angle).unwrap_or(Self::IDENTITY)
    }

    /// The rotation of a quaternion (normalised first); a zero or non-finite quaternion is an
    /// error, as [`Quaternion::try_normalize`].
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat4, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let a = Affine3A::try_from_quat(Quat::from_rotation_z(0.5))?;
    /// assert_abs_diff_eq!(a.matrix(), Mat4::from_rotation_z(0.5), epsilon = 1e-6);
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_from_quat(q: Quaternion<T>) -> Result<Self, Error> {
        Ok(Self::from_mat3(q.try_normalize()?.to_mat3()))
    }

    /// Scaling by the factors `b` along the axes (zero factors included: the map need not be
    /// invertible).
    ///
    /// ```
    /// use frames3d::{Affine3A, Point3, Vec3};
    /// let a = Affine3A::from_scale(Vec3::new(2.0, 3.0, 0.0));
    /// assert_eq!(a * Point3::new(1.0, 1.0, 1.0), Point3::new(2.0, 3.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_scale(b: Vector<T, Dst>) -> Self {
        Self::from_affine_matrix(Matrix4::from_scale(b))
    }

    /// The map `p ↦ a p + d` of a 3×3 matrix and a shift.
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat3, Point3, Vec3};
    /// let a = Affine3A::from_mat3_translation(Mat3::from_diagonal(Vec3::splat(2.0)), Vec3::X);
    /// assert_eq!(a * Point3::new(1.0, 0.0, 0.0), Point3::new(3.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_mat3_translation(a: Matrix3<T>, d: Vector<T, Dst>) -> Self {
        Self::from_affine_matrix(Matrix4::from_mat3_translation(a, d))
    }

    /// `T(translation) · R(rotation) · S(scale)`, glam's order (scale first); the quaternion
    /// is normalised first, and a zero or non-finite one is an error, as is a non-finite scale
    /// or shift ([`Error::NonFinite`]) and a product beyond the range of `T`
    /// ([`Error::Overflow`]: a scale factor near `T::MAX` times a rotation element that
    /// rounded above 1). Zero scale factors are allowed.
    ///
    /// ```
    /// use frames3d::{Affine3A, Point3, Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let a = Affine3A::try_from_scale_rotation_translation(
    ///     Vec3::splat(2.0),
    ///     Quat::from_rotation_z(std::f32::consts::FRAC_PI_2),
    ///     Vec3::Z,
    /// )?;
    /// assert_abs_diff_eq!(a * Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 2.0, 1.0), epsilon = 1e-6);
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_from_scale_rotation_translation(
        scale: Vector<T, Dst>,
        rotation: Quaternion<T>,
        translation: Vector<T, Dst>,
    ) -> Result<Self, Error> {
        let r = rotation.try_normalize()?;
        if !(scale.is_finite() && translation.is_finite()) {
            return Err(Error::NonFinite);
        }
        let m = Matrix4::from_scale_rotation_translation(scale, r, translation);
        if m.is_finite() { Ok(Self::from_affine_matrix(m)) } else { Err(Error::Overflow) }
    }

    #[inline]
    fn from_mat3(a: Matrix3<T>) -> Self {
        Self::from_affine_matrix(Matrix4::from_mat3(a))
    }

    /// The 4×4 matrix (column-major, last row `(0, 0, 0, 1)`).
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat4, Vec3};
    /// assert_eq!(Affine3A::translation(Vec3::X).matrix(), Mat4::from_translation(Vec3::X));
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> Matrix4<T> {
        self.m
    }

    /// The matrix's columns, borrowed (for the kernels, which read them in place).
    #[inline]
    pub(crate) const fn columns(&self) -> &[[T; 4]; 4] {
        &self.m.m
    }

    /// The linear part, the upper-left 3×3.
    ///
    /// ```
    /// use frames3d::{Affine3A, Mat3, Vec3};
    /// assert_eq!(Affine3A::translation(Vec3::X).matrix3(), Mat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix3(&self) -> Matrix3<T> {
        self.m.to_mat3()
    }

    /// The shift, where the source's origin goes (in the destination's coordinates).
    ///
    /// ```
    /// use frames3d::{Affine3A, Vec3};
    /// assert_eq!(Affine3A::translation(Vec3::X).translation_part(), Vec3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn translation_part(&self) -> Vector<T, Dst> {
        self.m.translation_part().with_space()
    }

    /// The inverse map, computed and checked as [`Matrix4::try_inverse_affine`] (the same
    /// kernel, bits and errors: [`Error::Singular`] for a map without an inverse, within the
    /// accuracy stated there otherwise).
    ///
    /// ```
    /// use frames3d::{Affine3A, Error, Point3, Vec3};
    /// let a = Affine3A::translation(Vec3::X) * Affine3A::from_scale(Vec3::splat(2.0));
    /// assert_eq!(a.try_inverse()? * Point3::new(3.0, 2.0, 2.0), Point3::new(1.0, 1.0, 1.0));
    /// assert_eq!(Affine3A::from_scale(Vec3::ZERO).try_inverse(), Err(Error::Singular));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_inverse(&self) -> Result<Affine3A<Dst, Src, T>, Error> {
        T::affine3a_inverse(self.m.m).map(|c| Affine3A::from_affine_matrix(Matrix4 { m: c.0 }))
    }

    /// The same map with other space markers (no arithmetic).
    ///
    /// ```
    /// use frames3d::{typed, Affine3A, Vec3};
    /// enum Body {}
    /// enum World {}
    /// let a: typed::Affine3A<Body, World> = Affine3A::translation(Vec3::X).with_spaces();
    /// assert_eq!(a.matrix(), Affine3A::translation(Vec3::X).matrix());
    /// ```
    #[inline]
    #[must_use]
    pub fn with_spaces<S2, D2>(&self) -> Affine3A<S2, D2, T> {
        Affine3A::from_affine_matrix(self.m)
    }

    /// Converted to another precision (the last row stays exact).
    ///
    /// ```
    /// use frames3d::{Affine3A, DAffine3, DVec3, Vec3};
    /// assert_eq!(Affine3A::translation(Vec3::X).cast::<f64>(), DAffine3::translation(DVec3::X));
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(&self) -> Affine3A<Src, Dst, U> {
        Affine3A::from_affine_matrix(self.m.cast())
    }

    /// True if no element is infinite or NaN.
    ///
    /// ```
    /// use frames3d::{Affine3A, Vec3};
    /// assert!(!Affine3A::translation(Vec3::new(f32::NAN, 0.0, 0.0)).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.m.is_finite()
    }
}

crate::apply::impl_apply!(Affine3A, "Affine3A");

impl<A, B, C, T: Real> Mul<Affine3A<A, B, T>> for Affine3A<B, C, T> {
    type Output = Affine3A<A, C, T>;
    /// Composition: `(self * rhs) p = self (rhs p)`, one affine product.
    #[inline]
    fn mul(self, rhs: Affine3A<A, B, T>) -> Affine3A<A, C, T> {
        Affine3A::from_affine_matrix(Matrix4 { m: T::mat4_affine_mul(&self.m.m, &rhs.m.m) })
    }
}

impl<Src, Dst, T: Real> Mul<Point3<Src, T>> for Affine3A<Src, Dst, T> {
    type Output = Point3<Dst, T>;
    #[inline]
    fn mul(self, p: Point<T, Src>) -> Point<T, Dst> {
        self.transform_point(p)
    }
}

impl<Src, Dst, T: Real> Mul<Vec3<Src, T>> for Affine3A<Src, Dst, T> {
    type Output = Vec3<Dst, T>;
    #[inline]
    fn mul(self, v: Vector<T, Src>) -> Vector<T, Dst> {
        self.transform_vector(v)
    }
}

impl<Src, Dst, T: Real> From<Affine<T, Src, Dst>> for Affine3A<Src, Dst, T> {
    /// The transform's matrix; its inverse is dropped.
    ///
    /// ```
    /// use frames3d::{Affine3A, Transform, Vec3};
    /// let t = Transform::translation(Vec3::X);
    /// assert_eq!(Affine3A::from(t).matrix(), t.matrix());
    /// ```
    #[inline]
    fn from(t: Affine<T, Src, Dst>) -> Self {
        Self::from_affine_matrix(t.matrix())
    }
}

impl<Src, Dst, T: Real> TryFrom<Affine3A<Src, Dst, T>> for Affine<T, Src, Dst> {
    type Error = Error;
    /// The transform of the map with its computed inverse; errors as
    /// [`Transform::try_from_matrix`](crate::typed::Transform::try_from_matrix).
    ///
    /// ```
    /// use frames3d::{Affine3A, Error, Transform, Vec3};
    /// let t = Transform::try_from(Affine3A::from_scale(Vec3::splat(2.0)))?;
    /// assert_eq!(t.inverse().matrix(), Transform::try_uniform_scaling(0.5)?.matrix());
    /// assert_eq!(Transform::try_from(Affine3A::from_scale(Vec3::ZERO)), Err(Error::Singular));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    fn try_from(a: Affine3A<Src, Dst, T>) -> Result<Self, Error> {
        Affine::try_from_matrix(a.matrix())
    }
}
