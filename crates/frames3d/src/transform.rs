//! Affine transforms that carry their exact inverse.

use core::marker::PhantomData;
use core::ops::Mul;

use crate::typed::{Normal3, Point3, Vec3};
use crate::{Error, Matrix3, Matrix4, Normal, Point, Quaternion, Real, Untyped, Vector, Vector4};

/// An affine transform from the space `Src` to the space `Dst`, with its inverse.
///
/// An affine map has 12 degrees of freedom: a 3×3 linear part and a shift, the lecture's
/// `Mᵀ` with last row `(0, 0, 0, 1)`. Like pbrt's `Transform`, this type stores the matrix and
/// its inverse side by side. Each elementary constructor knows its exact inverse — `T(−d)`,
/// `Rᵀ`, `S(1/β)`, `Hx(−θ)` — and composition multiplies the inverses in reverse order, so
/// [`inverse`](Self::inverse) is free and never goes through a general 4×4 inversion (that is
/// there too: [`try_from_matrix`](Self::try_from_matrix)).
///
/// It applies to points (`w = 1`), vectors (`w = 0`, no translation) and normals (by the
/// inverse transpose). Composition reads like the lecture: in `a * b`, `b` acts first.
///
/// Use the aliases [`Transform`](crate::Transform) (`f32`) and [`DTransform`](crate::DTransform) (`f64`) for the
/// untyped space, or name the spaces: `Transform<S>` here, `typed::DTransform<S>` for `f64`.
///
/// ```
/// use frames3d::{Point3, Transform, Vec3};
/// use approx::assert_abs_diff_eq;
/// let p0 = frames3d::Point3::new(4.0, 5.0, 6.0);
/// let c = Transform::translation(p0.to_vector())
///     * Transform::try_from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 45f32.to_radians()).unwrap()
///     * Transform::translation(-p0.to_vector());
/// assert_abs_diff_eq!(c * p0, p0, epsilon = 1e-5); // the fixed point stays
/// let q = c * Point3::new(1.0, 0.0, 0.0);
/// assert_abs_diff_eq!(c.inverse() * q, Point3::new(1.0, 0.0, 0.0), epsilon = 1e-5);
/// ```
pub struct Transform<Src = Untyped, Dst = Untyped, T = f32> {
    m: Matrix4<T>,
    inv: Matrix4<T>,
    spaces: PhantomData<fn(Src) -> Dst>,
}

/// The precision-generic name of [`Transform`](crate::typed::Transform) (`Affine<T, S>` for
/// `Transform<S, T>`), for code generic over `f32` and `f64`.
pub type Affine<T, Src = Untyped, Dst = Untyped> = Transform<Src, Dst, T>;

impl<T: Copy, Src, Dst> Clone for Affine<T, Src, Dst> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Copy, Src, Dst> Copy for Affine<T, Src, Dst> {}
impl<T: PartialEq, Src, Dst> PartialEq for Affine<T, Src, Dst> {
    /// Equal matrices (the inverses then agree up to how they were computed).
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.m == o.m
    }
}
impl<T: core::fmt::Debug, Src, Dst> core::fmt::Debug for Affine<T, Src, Dst> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Affine").field("m", &self.m).field("inv", &self.inv).finish()
    }
}
impl<T: Real, Src, Dst> core::fmt::Display for Affine<T, Src, Dst> {
    /// The matrix, row by row.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.m, f)
    }
}
impl<T: Real, Src, Dst> Default for Affine<T, Src, Dst> {
    /// The identity.
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// Which coordinate a shear moves, and by which other coordinate.
///
/// `XByY` is `x' = x + k·y` (the lecture's `Hx` with `k = cot θ`), and so on.
///
/// ```
/// use frames3d::{Point3, ShearAxes, Transform};
/// let h = Transform::try_shear(ShearAxes::XByY, 2.0).unwrap();
/// assert_eq!(h * Point3::new(0.0, 1.0, 0.0), Point3::new(2.0, 1.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShearAxes {
    /// `x' = x + k·y`.
    XByY,
    /// `x' = x + k·z`.
    XByZ,
    /// `y' = y + k·x`.
    YByX,
    /// `y' = y + k·z`.
    YByZ,
    /// `z' = z + k·x`.
    ZByX,
    /// `z' = z + k·y`.
    ZByY,
}

impl ShearAxes {
    /// `(row, col)` of the off-diagonal element that holds `k`.
    fn position(self) -> (usize, usize) {
        match self {
            ShearAxes::XByY => (0, 1),
            ShearAxes::XByZ => (0, 2),
            ShearAxes::YByX => (1, 0),
            ShearAxes::YByZ => (1, 2),
            ShearAxes::ZByX => (2, 0),
            ShearAxes::ZByY => (2, 1),
        }
    }
}

impl<T: Real, Src, Dst> Affine<T, Src, Dst> {
    /// The identity transform (between any two spaces, for a map that changes only the
    /// space's name).
    ///
    /// ```
    /// use frames3d::{Point3, Transform};
    /// assert_eq!(Transform::IDENTITY * Point3::new(1.0, 2.0, 3.0), Point3::new(1.0, 2.0, 3.0));
    /// ```
    pub const IDENTITY: Self = Self { m: Matrix4::IDENTITY, inv: Matrix4::IDENTITY, spaces: PhantomData };

    /// `Rx(θ)`: rotation by `theta` radians about x; the inverse is the transpose.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Transform::rotation_x(std::f32::consts::FRAC_PI_2);
    /// assert_abs_diff_eq!(r * Vec3::Y, Vec3::Z, epsilon = 1e-7);
    /// assert_eq!(r.inverse_matrix(), r.matrix().transpose());
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_x(theta: T) -> Self {
        Self::rotation_from_mat3(Matrix3::from_rotation_x(theta))
    }

    /// `Ry(θ)`: rotation by `theta` radians about y; the inverse is the transpose.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Transform::rotation_y(std::f32::consts::FRAC_PI_2) * Vec3::Z, Vec3::X, epsilon = 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_y(theta: T) -> Self {
        Self::rotation_from_mat3(Matrix3::from_rotation_y(theta))
    }

    /// `Rz(θ)`: rotation by `theta` radians about z; the inverse is the transpose.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Transform::rotation_z(std::f32::consts::FRAC_PI_2) * Vec3::X, Vec3::Y, epsilon = 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_z(theta: T) -> Self {
        Self::rotation_from_mat3(Matrix3::from_rotation_z(theta))
    }

    /// `S(βx, βy, βz)`, with inverse `S(1/βx, 1/βy, 1/βz)`.
    ///
    /// A zero factor has no inverse: [`Error::ZeroScale`]. Non-finite factors are
    /// [`Error::NonFinite`]; so is a factor so small that its reciprocal overflows.
    ///
    /// ```
    /// use frames3d::{Error, Point3, Transform};
    /// let s = Transform::try_scaling(2.0, 4.0, 0.5).unwrap();
    /// assert_eq!(s * Point3::new(1.0, 1.0, 1.0), Point3::new(2.0, 4.0, 0.5));
    /// assert_eq!(s.inverse() * Point3::new(2.0, 4.0, 0.5), Point3::new(1.0, 1.0, 1.0));
    /// assert_eq!(Transform::try_scaling(1.0, 0.0, 1.0), Err(Error::ZeroScale));
    /// ```
    #[inline]
    pub fn try_scaling(bx: T, by: T, bz: T) -> Result<Self, Error> {
        let b = Vector::<T>::new(bx, by, bz);
        if !b.is_finite() {
            return Err(Error::NonFinite);
        }
        if bx == T::ZERO || by == T::ZERO || bz == T::ZERO {
            return Err(Error::ZeroScale);
        }
        let r = Vector::<T>::new(T::ONE / bx, T::ONE / by, T::ONE / bz);
        if !r.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(Self::from_parts(Matrix4::from_scale(b), Matrix4::from_scale(r)))
    }

    /// Uniform scaling `S(β, β, β)`: objects keep their shape.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// assert_eq!(Transform::try_uniform_scaling(3.0).unwrap() * Vec3::X, Vec3::new(3.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn try_uniform_scaling(b: T) -> Result<Self, Error> {
        Self::try_scaling(b, b, b)
    }

    /// The lecture's shear `Hx(θ)`: `x' = x + cot θ · y`, with inverse `Hx(−θ)`.
    ///
    /// At multiples of π the cotangent is infinite: [`Error::InfiniteShear`] (in floating
    /// point only `θ = 0` has `sin θ = 0`; near it the shear is huge but finite).
    ///
    /// ```
    /// use frames3d::{Error, Point3, Transform};
    /// use approx::assert_abs_diff_eq;
    /// let h = Transform::try_shear_x(std::f32::consts::FRAC_PI_4).unwrap(); // cot 45° = 1
    /// assert_abs_diff_eq!(h * Point3::new(0.0, 1.0, 0.0), Point3::new(1.0, 1.0, 0.0), epsilon = 1e-6);
    /// assert_eq!(Transform::try_shear_x(0.0), Err(Error::InfiniteShear));
    /// ```
    #[inline]
    pub fn try_shear_x(theta: T) -> Result<Self, Error> {
        if !theta.is_finite() {
            return Err(Error::NonFinite);
        }
        let (s, c) = theta.sin_cos();
        let k = c / s;
        if s == T::ZERO || !k.is_finite() {
            return Err(Error::InfiniteShear);
        }
        Self::try_shear(ShearAxes::XByY, k)
    }

    /// An elementary shear: the coordinate named first moves by `k` times the second; the
    /// inverse is the same shear by `−k`. Non-finite `k` is [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Point3, ShearAxes, Transform};
    /// let h = Transform::try_shear(ShearAxes::ZByX, 0.5).unwrap();
    /// let p = Point3::new(2.0, 0.0, 0.0);
    /// assert_eq!(h * p, Point3::new(2.0, 0.0, 1.0));
    /// assert_eq!(h.inverse() * (h * p), p);
    /// ```
    #[inline]
    pub fn try_shear(axes: ShearAxes, k: T) -> Result<Self, Error> {
        if !k.is_finite() {
            return Err(Error::NonFinite);
        }
        let (r, c) = axes.position();
        let mut m = Matrix4::IDENTITY;
        let mut inv = Matrix4::IDENTITY;
        m.m[c][r] = k;
        inv.m[c][r] = -k;
        Ok(Self::from_parts(m, inv))
    }

    /// The rotation of a unit quaternion (normalised first); the inverse is the transpose.
    ///
    /// ```
    /// use frames3d::{Quat, Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let t = Transform::try_from_quat(Quat::from_rotation_z(0.5)).unwrap();
    /// assert_abs_diff_eq!(t.matrix(), Transform::rotation_z(0.5).matrix(), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn try_from_quat(q: Quaternion<T>) -> Result<Self, Error> {
        Ok(Self::rotation_from_mat3(q.try_normalize()?.to_mat3()))
    }

    /// The transform of an affine 4×4 matrix, inverted by [`Matrix4::try_inverse_affine`].
    ///
    /// The last row must be exactly `(0, 0, 0, 1)` ([`Error::NotAffine`]); a singular matrix is
    /// [`Error::Singular`].
    ///
    /// ```
    /// use frames3d::{Error, Mat4, Transform};
    /// let m = Mat4::from_rows([[2.0, 1.0, 0.0, 1.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0.0, 0.0, 0.0, 1.0]]);
    /// let t = Transform::try_from_matrix(m).unwrap();
    /// assert_eq!(t.inverse_matrix() * m, Mat4::IDENTITY);
    /// assert_eq!(Transform::try_from_matrix(Mat4::ZERO), Err(Error::NotAffine));
    /// ```
    #[inline]
    pub fn try_from_matrix(m: Matrix4<T>) -> Result<Self, Error> {
        // The inverse's last row is written exactly by every kernel (bit-identical to the
        // scalar code's literals); the caller's may hold a −0.
        let inv = m.try_inverse_affine()?;
        Ok(Self::from_parts(m.with_exact_last_row(), inv))
    }

    /// The transform `p ↦ a p + d` of a 3×3 matrix and a shift; `a` must be invertible.
    ///
    /// ```
    /// use frames3d::{Mat3, Point3, Transform, Vec3};
    /// let t = Transform::try_from_mat3_translation(Mat3::from_diagonal(Vec3::splat(2.0)), Vec3::X).unwrap();
    /// assert_eq!(t * Point3::ORIGIN, Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn try_from_mat3_translation(a: Matrix3<T>, d: Vector<T, Dst>) -> Result<Self, Error> {
        Self::try_from_matrix(Matrix4::from_mat3_translation(a, d))
    }

    /// `T(translation) · R(rotation) · S(scale)`, glam's order: scale first, then the rotation
    /// of the quaternion (normalised first), then the shift. A zero scale factor is
    /// [`Error::ZeroScale`], a zero quaternion [`Error::ZeroLength`], non-finite input
    /// [`Error::NonFinite`], a matrix or inverse beyond the range of `T` [`Error::Overflow`];
    /// the inverse `S⁻¹ Rᵀ T(−d)` is formed from the factors.
    ///
    /// ```
    /// use frames3d::{Point3, Quat, Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let t = Transform::try_from_scale_rotation_translation(
    ///     Vec3::new(2.0, 2.0, 2.0),
    ///     Quat::from_rotation_z(std::f32::consts::FRAC_PI_2),
    ///     Vec3::new(0.0, 0.0, 1.0),
    /// )?;
    /// assert_abs_diff_eq!(t * Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 2.0, 1.0), epsilon = 1e-6);
    /// assert_abs_diff_eq!(t.inverse() * Point3::new(0.0, 2.0, 1.0), Point3::new(1.0, 0.0, 0.0), epsilon = 1e-6);
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_from_scale_rotation_translation(
        scale: Vector<T, Dst>,
        rotation: Quaternion<T>,
        translation: Vector<T, Dst>,
    ) -> Result<Self, Error> {
        let s = Affine::<T, Src, Src>::try_scaling(scale.x, scale.y, scale.z)?;
        let r = Affine::<T, Src, Dst>::try_from_quat(rotation)?;
        if !translation.is_finite() {
            return Err(Error::NonFinite);
        }
        // The inverse's shift −S⁻¹Rᵀd overflows for tiny scale factors and a large shift.
        let t = Affine::<T, Dst, Dst>::translation(translation) * r * s;
        if t.is_finite() { Ok(t) } else { Err(Error::Overflow) }
    }

    /// The rigid transform `T(d) R(q)`: the rotation of a unit quaternion (normalised first),
    /// then the translation `d`, formed directly as `[R | d]` with the exact inverse
    /// `[Rᵀ | −Rᵀd]` (no matrix products; glam's `from_rotation_translation`). Errors: a zero
    /// quaternion [`Error::ZeroQuaternion`], non-finite input [`Error::NonFinite`], `−Rᵀd`
    /// beyond the range of `T` [`Error::Overflow`].
    ///
    /// ```
    /// use frames3d::{Point3, Quat, Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let t = Transform::try_from_rotation_translation(Quat::from_rotation_z(std::f32::consts::FRAC_PI_2), Vec3::Z)?;
    /// assert_abs_diff_eq!(t * Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 1.0), epsilon = 1e-6);
    /// assert_abs_diff_eq!(t.inverse() * Point3::new(0.0, 1.0, 1.0), Point3::new(1.0, 0.0, 0.0), epsilon = 1e-6);
    /// assert_eq!(Transform::try_from_rotation_translation(Quat::IDENTITY, Vec3::X)?, Transform::translation(Vec3::X));
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_from_rotation_translation(
        rotation: Quaternion<T>,
        translation: Vector<T, Dst>,
    ) -> Result<Self, Error> {
        if !(rotation.is_finite() && translation.is_finite()) {
            return Err(Error::NonFinite);
        }
        let r = rotation.try_normalize()?.to_mat3();
        let rt = r.transpose();
        let d = translation.to_array();
        let mut m = Matrix4::from_mat3(r);
        m.m[3] = [d[0], d[1], d[2], T::ONE];
        let mut inv = Matrix4::from_mat3(rt);
        // −Rᵀd, each component 0 − (row of Rᵀ)·d, as Matrix3 * Vector sums it.
        let back = rt * Vector::<T>::new(d[0], d[1], d[2]);
        inv.m[3] = [T::ZERO - back.x, T::ZERO - back.y, T::ZERO - back.z, T::ONE];
        let t = Self::from_parts(m, inv);
        if t.is_finite() { Ok(t) } else { Err(Error::Overflow) }
    }

    /// The transform of a rigid matrix `[R | d]` (last row `0 0 0 1`, `R` a rotation), with
    /// the inverse `[Rᵀ | −Rᵀd]` formed without an inversion: cheaper than
    /// [`try_from_matrix`](Self::try_from_matrix), and exact for a rotation. `R` counts as a
    /// rotation when every element of `RᵀR − I` and `det R − 1` is within `1024·ε` (what a few
    /// hundred products of rotations leave); else [`Error::NotRotation`]. Non-finite elements
    /// are [`Error::NonFinite`], another last row [`Error::NotAffine`].
    ///
    /// ```
    /// use frames3d::{Error, Mat4, Transform, Vec3};
    /// let m = (Transform::translation(Vec3::new(1.0, 2.0, 3.0)) * Transform::rotation_x(0.5)).matrix();
    /// let t = Transform::try_from_rigid_matrix(m)?;
    /// assert_eq!(t.inverse().matrix().to_mat3(), m.to_mat3().transpose());
    /// assert_eq!(Transform::try_from_rigid_matrix(Mat4::from_scale(Vec3::splat(2.0))), Err(Error::NotRotation));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_from_rigid_matrix(m: Matrix4<T>) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = m.try_exact_affine()?;
        let r = m.to_mat3();
        let rt = r.transpose();
        let tolerance = T::EPSILON * T::from_f64(1024.0);
        let g = (rt * r).to_cols_array();
        let identity = Matrix3::<T>::IDENTITY.to_cols_array();
        let orthonormal = g.iter().zip(&identity).all(|(&a, &b)| (a - b).abs() <= tolerance);
        if !(orthonormal && (r.determinant() - T::ONE).abs() <= tolerance) {
            return Err(Error::NotRotation);
        }
        let d = m.translation_part();
        let back = rt * d;
        let mut inv = Matrix4::from_mat3(rt);
        inv.m[3] = [T::ZERO - back.x, T::ZERO - back.y, T::ZERO - back.z, T::ONE];
        Ok(Self::from_parts(m, inv))
    }

    /// The viewing transform of `gluLookAt`, from the world space `Src` (where `eye`,
    /// `center` and `up` are given) to the view space `Dst`; the matrix is
    /// [`Matrix4::try_look_at`]'s, the inverse its transpose-and-shift. Errors as there.
    ///
    /// ```
    /// use frames3d::typed::{Point3, Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// enum World {}
    /// enum View {}
    /// let eye = Point3::<World>::new(0.0, 0.0, 5.0);
    /// let view = Transform::<World, View>::try_look_at(eye, Point3::ORIGIN, Vec3::Y)?;
    /// let p: Point3<View> = view * Point3::ORIGIN;
    /// assert_abs_diff_eq!(p.to_array()[..], [0.0, 0.0, -5.0][..], epsilon = 1e-6);
    /// assert_abs_diff_eq!(view.inverse() * Point3::<View>::ORIGIN, eye, epsilon = 1e-6);
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_look_at(eye: Point<T, Src>, center: Point<T, Src>, up: Vector<T, Src>) -> Result<Self, Error> {
        Self::try_from_matrix(Matrix4::try_look_at(eye, center, up)?)
    }

    #[inline]
    fn rotation_from_mat3(r: Matrix3<T>) -> Self {
        Self::from_parts(Matrix4::from_mat3(r), Matrix4::from_mat3(r.transpose()))
    }
}

impl<T: Real, Src, Dst> Affine<T, Src, Dst> {
    /// `T(d)`: translation by `d` (given in the destination's coordinates), with inverse
    /// `T(−d)`.
    ///
    /// ```
    /// use frames3d::{Point3, Transform, Vec3};
    /// let t = Transform::translation(Vec3::new(1.0, 2.0, 3.0));
    /// assert_eq!(t * Point3::ORIGIN, Point3::new(1.0, 2.0, 3.0));
    /// assert_eq!(t * Vec3::X, Vec3::X); // vectors do not move
    /// assert_eq!(t.inverse_matrix(), Transform::translation(Vec3::new(-1.0, -2.0, -3.0)).matrix());
    /// ```
    #[inline]
    #[must_use]
    pub fn translation(d: Vector<T, Dst>) -> Self {
        Self::from_parts(Matrix4::from_translation(d), Matrix4::from_translation(-d))
    }

    /// Rotation by `angle` radians about `axis` through the origin (right-hand rule).
    ///
    /// The axis need not be unit length (it is normalised, as `glRotatef` does, at any scale);
    /// a zero axis is [`Error::ZeroAxis`], non-finite input [`Error::NonFinite`]. Computed by
    /// Rodrigues' formula; the inverse is the transpose.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Transform::try_from_axis_angle(Vec3::new(0.0, 0.0, 3.0), std::f32::consts::FRAC_PI_2)?;
    /// assert_abs_diff_eq!(r * Vec3::X, Vec3::Y, epsilon = 1e-6);
    /// assert_eq!(Transform::try_from_axis_angle(Vec3::ZERO, 1.0), Err(frames3d::Error::ZeroAxis));
    /// # Ok::<(), frames3d::Error>(())
    /// ```
    #[inline]
    pub fn try_from_axis_angle(axis: Vector<T, Dst>, angle: T) -> Result<Self, Error> {
        let r = crate::axis::try_rodrigues_matrix(axis, angle)?;
        Ok(Self::from_parts(Matrix4::from_mat3(r), Matrix4::from_mat3(r.transpose())))
    }

    /// [`try_from_axis_angle`](Self::try_from_axis_angle), or the identity where it fails (a
    /// zero axis is no rotation; so is non-finite input).
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Transform::from_axis_angle(Vec3::Z, std::f32::consts::FRAC_PI_2);
    /// assert_abs_diff_eq!(r * Vec3::X, Vec3::Y, epsilon = 1e-6);
    /// assert_eq!(Transform::from_axis_angle(Vec3::ZERO, 1.0), Transform::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_axis_angle(axis: Vector<T, Dst>, angle: T) -> Self {
        Self::try_from_axis_angle(axis, angle).unwrap_or(Self::IDENTITY)
    }

    /// Rotation by `angle` radians about the line through `p0` along `axis`:
    /// `M = T(p0) R T(−p0)`, formed in closed form as `[R | p0 − R p0]` with inverse
    /// `[Rᵀ | p0 − Rᵀ p0]` (no matrix products).
    ///
    /// ```
    /// use frames3d::{Point3, Transform, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let p0 = Point3::new(1.0, 1.0, 0.0);
    /// let m = Transform::try_rotation_about(Vec3::Z, std::f32::consts::PI, p0).unwrap();
    /// assert_abs_diff_eq!(m * Point3::new(2.0, 1.0, 0.0), Point3::new(0.0, 1.0, 0.0), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn try_rotation_about(axis: Vector<T, Dst>, angle: T, p0: Point<T, Dst>) -> Result<Self, Error> {
        Self::rotation_about_by(axis, angle, p0, T::rotation_about)
    }

    /// The checks, the unit axis and the sine and cosine, then `parts` for the matrices (the
    /// kernel, or in the kernels' tests the scalar reference).
    #[inline(always)]
    pub(crate) fn rotation_about_by(
        axis: Vector<T, Dst>,
        angle: T,
        p0: Point<T, Dst>,
        parts: impl FnOnce([T; 3], T, T, [T; 3]) -> Option<[[[T; 4]; 4]; 2]>,
    ) -> Result<Self, Error> {
        if !(p0.is_finite() && angle.is_finite()) {
            return Err(Error::NonFinite);
        }
        let u = crate::axis::unit_axis(axis)?;
        let (s, c) = angle.sin_cos();
        match parts(u.to_array(), s, c, p0.to_array()) {
            Some([m, inv]) => Ok(Self::from_parts(Matrix4 { m }, Matrix4 { m: inv })),
            None => Err(Error::Overflow),
        }
    }
}

impl<T: Real, Src, Dst> Affine<T, Src, Dst> {
    /// A matrix and its inverse, trusted without a check; the crate builds every transform
    /// through here once it knows the inverse exactly.
    #[inline]
    pub(crate) fn from_parts(m: Matrix4<T>, inv: Matrix4<T>) -> Self {
        Self { m, inv, spaces: PhantomData }
    }

    /// The 4×4 matrix (column-major, last row `(0, 0, 0, 1)`).
    ///
    /// ```
    /// use frames3d::{Mat4, Transform, Vec3};
    /// assert_eq!(Transform::translation(Vec3::X).matrix(), Mat4::from_translation(Vec3::X));
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> Matrix4<T> {
        self.m
    }

    /// The 4×4 matrix of the inverse transform.
    ///
    /// ```
    /// use frames3d::{Mat4, Transform, Vec3};
    /// assert_eq!(Transform::translation(Vec3::X).inverse_matrix(), Mat4::from_translation(-Vec3::X));
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_matrix(&self) -> Matrix4<T> {
        self.inv
    }

    /// The inverse transform, from `Dst` back to `Src`; no arithmetic is done.
    ///
    /// ```
    /// use frames3d::{Point3, Transform};
    /// let r = Transform::rotation_x(0.3);
    /// assert_eq!(r.inverse().matrix(), r.matrix().transpose());
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(&self) -> Affine<T, Dst, Src> {
        Affine::from_parts(self.inv, self.m)
    }

    /// Applies the transform to a normal: by the transpose of the inverse's linear part, so
    /// the normal stays perpendicular to transformed tangents. The result is not renormalised.
    ///
    /// ```
    /// use frames3d::{Normal3, Transform};
    /// let s = Transform::try_scaling(2.0, 1.0, 1.0).unwrap();
    /// assert_eq!(s.transform_normal(Normal3::new(1.0, 0.0, 0.0)), Normal3::new(0.5, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_normal(&self, n: Normal<T, Src>) -> Normal<T, Dst> {
        let i = self.inv.m;
        let col = |j: usize| i[j][0] * n.x + i[j][1] * n.y + i[j][2] * n.z;
        Normal::new(col(0), col(1), col(2))
    }

    /// [`transform_points`](Self::transform_points) split across rayon's threads, in chunks
    /// of 16,384 points (the same bits as the single-threaded path). Needs the `rayon`
    /// feature.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3};
    /// let t = Transform::translation(Vec3::new(1.0, 0.0, 0.0));
    /// let src = vec![[0.0f32; 3]; 100_000];
    /// let mut dst = vec![[0.0f32; 3]; 100_000];
    /// assert_eq!(t.par_transform_points(&src, &mut dst), 100_000);
    /// assert!(dst.iter().all(|p| *p == [1.0, 0.0, 0.0]));
    /// ```
    #[cfg(feature = "rayon")]
    pub fn par_transform_points(&self, src: &[[T; 3]], dst: &mut [[T; 3]]) -> usize {
        use rayon::prelude::*;
        let n = src.len().min(dst.len());
        let m = self.m.m;
        dst[..n]
            .par_chunks_mut(PAR_CHUNK)
            .zip(src[..n].par_chunks(PAR_CHUNK))
            .for_each(|(d, s)| T::mat4_affine_points(&m, s, d));
        n
    }

    /// [`transform_points_in_place`](Self::transform_points_in_place) split across rayon's
    /// threads; see [`par_transform_points`](Self::par_transform_points).
    ///
    /// ```
    /// use frames3d::Transform;
    /// let mut pts = vec![[1.0f32, 2.0, 3.0]; 50_000];
    /// Transform::try_uniform_scaling(2.0).unwrap().par_transform_points_in_place(&mut pts);
    /// assert!(pts.iter().all(|p| *p == [2.0, 4.0, 6.0]));
    /// ```
    #[cfg(feature = "rayon")]
    pub fn par_transform_points_in_place(&self, points: &mut [[T; 3]]) {
        use rayon::prelude::*;
        let m = self.m.m;
        points.par_chunks_mut(PAR_CHUNK).for_each(|p| T::mat4_affine_points_in_place(&m, p));
    }

    /// Applies the matrix to homogeneous coordinates.
    ///
    /// ```
    /// use frames3d::{Transform, Vec3, Vec4};
    /// let t = Transform::translation(Vec3::X);
    /// assert_eq!(t.transform_homogeneous(Vec4::new(0.0, 0.0, 0.0, 1.0)), Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_homogeneous(&self, h: Vector4<T>) -> Vector4<T> {
        self.m * h
    }

    /// The same transform between other spaces: the escape hatch of the typed spaces.
    ///
    /// ```
    /// use frames3d::{typed, Transform, Vec3};
    /// enum Body {}
    /// enum World {}
    /// let t: typed::Transform<Body, World> = Transform::translation(Vec3::X).with_spaces();
    /// let p: typed::Point3<World> = t * typed::Point3::<Body>::ORIGIN;
    /// assert_eq!(p.x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn with_spaces<S2, D2>(&self) -> Affine<T, S2, D2> {
        Affine::from_parts(self.m, self.inv)
    }

    /// The same map with its source relabelled as `S2`.
    ///
    /// ```
    /// use frames3d::typed::Transform;
    /// enum Body {}
    /// enum World {}
    /// let t = frames3d::Transform::rotation_x(0.5);
    /// let b: Transform<Body, frames3d::Untyped> = t.with_source::<Body>();
    /// let w: Transform<Body, World> = b.with_destination::<World>();
    /// assert_eq!(w.matrix(), t.matrix());
    /// ```
    #[inline]
    #[must_use]
    pub fn with_source<S2>(&self) -> Affine<T, S2, Dst> {
        Affine::from_parts(self.m, self.inv)
    }

    /// The same map with its destination relabelled as `D2`; see
    /// [`with_source`](Self::with_source).
    ///
    /// ```
    /// enum World {}
    /// let t = frames3d::Transform::rotation_x(0.5).with_destination::<World>();
    /// assert_eq!(t.matrix(), frames3d::Transform::rotation_x(0.5).matrix());
    /// ```
    #[inline]
    #[must_use]
    pub fn with_destination<D2>(&self) -> Affine<T, Src, D2> {
        Affine::from_parts(self.m, self.inv)
    }

    /// Converted to another precision (matrix and inverse each rounded).
    ///
    /// ```
    /// let t = frames3d::Transform::rotation_x(0.5).cast::<f64>();
    /// assert_eq!(t.matrix(), frames3d::Transform::rotation_x(0.5).matrix().cast::<f64>());
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(&self) -> Affine<U, Src, Dst> {
        Affine::from_parts(self.m.cast(), self.inv.cast())
    }

    /// True if neither matrix has an infinite or NaN element.
    ///
    /// ```
    /// assert!(frames3d::Transform::rotation_x(1.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.m.is_finite() && self.inv.is_finite()
    }
}

crate::apply::impl_apply!(Transform, "Transform");

/// Points per rayon task: 192 KiB of `f32` input, enough to dwarf the cost of a task.
#[cfg(feature = "rayon")]
const PAR_CHUNK: usize = 16_384;

impl<A, B, C, T: Real> Mul<Transform<A, B, T>> for Transform<B, C, T> {
    type Output = Transform<A, C, T>;
    /// Composition: `(self * rhs) p = self (rhs p)`; the inverse is `rhs⁻¹ self⁻¹`.
    #[inline]
    fn mul(self, rhs: Affine<T, A, B>) -> Affine<T, A, C> {
        let mul = |a: &Matrix4<T>, b: &Matrix4<T>| Matrix4 { m: T::mat4_affine_mul(&a.m, &b.m) };
        Affine::from_parts(mul(&self.m, &rhs.m), mul(&rhs.inv, &self.inv))
    }
}

impl<Src, Dst, T: Real> Mul<Point3<Src, T>> for Transform<Src, Dst, T> {
    type Output = Point3<Dst, T>;
    #[inline]
    fn mul(self, p: Point<T, Src>) -> Point<T, Dst> {
        self.transform_point(p)
    }
}

impl<Src, Dst, T: Real> Mul<Vec3<Src, T>> for Transform<Src, Dst, T> {
    type Output = Vec3<Dst, T>;
    #[inline]
    fn mul(self, v: Vector<T, Src>) -> Vector<T, Dst> {
        self.transform_vector(v)
    }
}

impl<Src, Dst, T: Real> Mul<Normal3<Src, T>> for Transform<Src, Dst, T> {
    type Output = Normal3<Dst, T>;
    #[inline]
    fn mul(self, n: Normal<T, Src>) -> Normal<T, Dst> {
        self.transform_normal(n)
    }
}
