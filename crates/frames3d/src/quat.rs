//! Quaternions: the lecture's algebra, and rotations as unit quaternions.

use core::ops::{Add, Mul, Neg, Sub};

use crate::{Error, Matrix3, Matrix4, Point, Real, Vector};

/// A quaternion `a = (q₀, q) = q₀ + q₁i + q₂j + q₃k`.
///
/// The scalar part is `w` (the lecture's `q₀`) and the vector part is `(x, y, z)`. The fields
/// are stored `x, y, z, w`, the layout shaders and glam use.
///
/// All of the lecture's algebra works for any quaternion: sum, Hamilton product, conjugate,
/// magnitude and inverse (`a⁻¹ = a*/|a|²`). Unit quaternions are rotations:
/// [`from_axis_angle`](Self::from_axis_angle) builds `r = (cos θ/2, sin θ/2 v)` and
/// [`rotate_vector`](Self::rotate_vector) computes `r p r⁻¹`. `q` and `−q` are the same rotation.
///
/// Use the aliases [`Quat`] (`f32`) and [`DQuat`] (`f64`).
///
/// ```
/// use frames3d::{Quat, Vec3};
/// use approx::assert_abs_diff_eq;
/// let r = Quat::try_from_axis_angle(Vec3::Z, std::f32::consts::FRAC_PI_2).unwrap();
/// assert_abs_diff_eq!(r * Vec3::X, Vec3::Y, epsilon = 1e-6); // counter-clockwise about z
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
// Aligned to 16 bytes, as glam's SSE2 and NEON types: the value then moves as whole
// vectors, and the kernels' loads never straddle a cache line.
#[repr(C, align(16))]
pub struct Quaternion<T> {
    /// Vector part, i.
    pub x: T,
    /// Vector part, j.
    pub y: T,
    /// Vector part, k.
    pub z: T,
    /// Scalar part (`q₀`).
    pub w: T,
}

/// An `f32` quaternion; see [`Quaternion`].
///
/// ```
/// assert_eq!(frames3d::Quat::IDENTITY.w, 1.0);
/// ```
pub type Quat = Quaternion<f32>;

/// An `f64` quaternion; see [`Quaternion`].
///
/// ```
/// assert_eq!(frames3d::DQuat::IDENTITY.length(), 1.0);
/// ```
pub type DQuat = Quaternion<f64>;

impl<T: Real> Quaternion<T> {
    /// The identity rotation `(1, 0)`.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// assert_eq!(Quat::IDENTITY * Vec3::X, Vec3::X);
    /// ```
    pub const IDENTITY: Self = Self { x: T::ZERO, y: T::ZERO, z: T::ZERO, w: T::ONE };

    /// From the components in storage order, the vector part first: `x, y, z`, then `w`
    /// (glam's and scipy's order).
    ///
    /// ```
    /// let q = frames3d::Quat::from_xyzw(2.0, 3.0, 4.0, 1.0);
    /// assert_eq!((q.w, q.x, q.y, q.z), (1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_xyzw(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }

    /// From the scalar part `w` first, then the vector part `(x, y, z)` (the lecture's and
    /// nalgebra's order).
    ///
    /// ```
    /// let q = frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!((q.w, q.x, q.y, q.z), (1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_wxyz(w: T, x: T, y: T, z: T) -> Self {
        Self { x, y, z, w }
    }

    /// From an array `[x, y, z, w]` (storage order).
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_array([0.0, 0.0, 0.0, 1.0]), frames3d::Quat::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 4]) -> Self {
        Self::from_xyzw(a[0], a[1], a[2], a[3])
    }

    /// The four components as `[x, y, z, w]` (storage order).
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::IDENTITY.to_array(), [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [T; 4] {
        // Read as one 16- or 32-byte value: an array built from the four fields reached the
        // NEON kernels split by LLVM, one lane through a shift (Mat4 × Vec4 and the quaternion
        // product, 14 and 23 instructions on aarch64 against glam's 11 and 22).
        // SAFETY: `#[repr(C)]` with four fields of `T` and nothing between them: the first
        // `4 · size_of::<T>()` bytes are a `[T; 4]`, and the struct's alignment (16) is at
        // least the array's.
        unsafe { *(&self as *const Self as *const [T; 4]) }
    }

    /// The four components as `[x, y, z, w]`; the same as [`to_array`](Self::to_array).
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_xyzw(1.0, 2.0, 3.0, 4.0).to_xyzw(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_xyzw(self) -> [T; 4] {
        self.to_array()
    }

    /// From the scalar part and the vector part, `(q₀, q)` as the lecture writes it.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// assert_eq!(Quat::from_scalar_vector(1.0, Vec3::new(2.0, 3.0, 4.0)), Quat::from_wxyz(1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_scalar_vector<S>(s: T, v: Vector<T, S>) -> Self {
        Self::from_wxyz(s, v.x, v.y, v.z)
    }

    /// The scalar part `q₀`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).scalar(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn scalar(self) -> T {
        self.w
    }

    /// The vector part `q`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).vector(), frames3d::Vec3::new(2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn vector(self) -> Vector<T> {
        Vector::new(self.x, self.y, self.z)
    }

    /// The pure quaternion `(0, p)` of a vector, as the lecture embeds points.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// assert_eq!(Quat::pure(Vec3::new(1.0, 2.0, 3.0)), Quat::from_wxyz(0.0, 1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn pure<S>(p: Vector<T, S>) -> Self {
        Self::from_wxyz(T::ZERO, p.x, p.y, p.z)
    }

    /// The four components as `[w, x, y, z]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::IDENTITY.to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_wxyz(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The 4-D dot product `q₀p₀ + q·p`.
    ///
    /// ```
    /// use frames3d::Quat;
    /// assert_eq!(Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).dot(Quat::from_wxyz(1.0, 1.0, 1.0, 1.0)), 10.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The conjugate `(q₀, −q)`.
    ///
    /// ```
    /// use frames3d::Quat;
    /// assert_eq!(Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).conjugate(), Quat::from_wxyz(1.0, -2.0, -3.0, -4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self::from_array(T::quat_conjugate(self.to_array()))
    }

    /// `|a|² = q₀² + q·q`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).length_squared(), 30.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// The magnitude `|a| = √(q₀² + q·q)`, right wherever it is representable (as
    /// [`Vector::length`](crate::Vector::length)).
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 1.0, 1.0, 1.0).length(), 2.0);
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

    /// The inverse `a⁻¹ = (q₀, −q) / |a|²`, for any non-zero quaternion.
    ///
    /// The lecture writes `1/|a|`; that is right only for unit quaternions (where it does not
    /// matter). A zero quaternion is [`Error::ZeroQuaternion`].
    ///
    /// ```
    /// use frames3d::Quat;
    /// let a = Quat::from_wxyz(1.0, 1.0, 1.0, 1.0);
    /// assert_eq!(a * a.try_inverse().unwrap(), Quat::IDENTITY);
    /// assert!(Quat::from_wxyz(0.0, 0.0, 0.0, 0.0).try_inverse().is_err());
    /// ```
    #[inline]
    pub fn try_inverse(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroQuaternion);
        }
        let n2 = self.length_squared();
        if n2 >= T::MIN_POSITIVE && (T::ONE / n2) >= T::MIN_POSITIVE && n2.is_finite() {
            return Ok(self.conjugate() * (T::ONE / n2));
        }
        // |a|² under- or overflows: a⁻¹ = (a/m)⁻¹ / m, with |a/m| in [1, 2].
        let s = self.div_components(m);
        let inv = s.conjugate() * (T::ONE / s.length_squared());
        let r = inv.div_components(m);
        if r.is_finite() { Ok(r) } else { Err(Error::Overflow) }
    }

    /// The unit quaternion in the same direction, or [`Error::ZeroQuaternion`].
    ///
    /// ```
    /// use frames3d::Quat;
    /// assert_eq!(Quat::from_wxyz(2.0, 0.0, 0.0, 0.0).try_normalize(), Ok(Quat::IDENTITY));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        let n2 = self.length_squared();
        // The common case first: a normal, finite |q|².
        if n2.is_positive_normal() {
            return Ok(self * (T::ONE / n2.sqrt()));
        }
        if !self.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroQuaternion);
        }
        // |a|² under- or overflowed: scale the largest component to 1 first.
        let s = self.div_components(m);
        Ok(s * (T::ONE / s.length()))
    }

    /// Each component divided by `d` (not multiplied by `1/d`, which may overflow).
    #[inline]
    fn div_components(self, d: T) -> Self {
        Self::from_wxyz(self.w / d, self.x / d, self.y / d, self.z / d)
    }

    /// The largest absolute component.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, -3.0, 2.0, 0.0).max_abs(), 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.w.abs().max(self.x.abs()).max(self.y.abs()).max(self.z.abs())
    }

    /// True if no component is infinite or NaN.
    ///
    /// ```
    /// assert!(frames3d::Quat::IDENTITY.is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The rotation by `angle` radians about `axis` (right-hand rule): `(cos θ/2, sin θ/2 v)`
    /// with `v = axis/|axis|`.
    ///
    /// The axis need not be unit length (it is normalised at any scale); a zero axis is
    /// [`Error::ZeroAxis`], non-finite input [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// let r = Quat::try_from_axis_angle(Vec3::new(0.0, 0.0, 2.0), 1.0).unwrap();
    /// assert_eq!(r, Quat::from_wxyz(0.5f32.cos(), 0.0, 0.0, 0.5f32.sin()));
    /// ```
    #[inline]
    pub fn try_from_axis_angle<S>(axis: Vector<T, S>, angle: T) -> Result<Self, Error> {
        if !angle.is_finite() {
            return Err(Error::NonFinite);
        }
        let v = crate::axis::unit_axis(axis)?;
        let (s, c) = (angle * T::HALF).sin_cos();
        Ok(Self::from_wxyz(c, v.x * s, v.y * s, v.z * s))
    }

    /// [`try_from_axis_angle`](Self::try_from_axis_angle), or the identity where it fails (a
    /// zero axis is no rotation; so is non-finite input). glam's `from_axis_angle`, for an
    /// axis of any length.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// assert_eq!(Quat::from_axis_angle(Vec3::new(0.0, 0.0, 2.0), 1.0), Quat::from_rotation_z(1.0));
    /// assert_eq!(Quat::from_axis_angle(Vec3::ZERO, 1.0), Quat::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_axis_angle<S>(axis: Vector<T, S>, angle: T) -> Self {
        Self::try_from_axis_angle(axis, angle).unwrap_or(Self::IDENTITY)
    }

    /// The rotation's axis (unit) and angle in `[0, π]`; the identity gives `(X, 0)`.
    ///
    /// Uses `atan2`, so small and near-π angles stay accurate. `q` need not be unit.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let (axis, angle) = Quat::try_from_axis_angle(-Vec3::Y, 0.5).unwrap().to_axis_angle();
    /// assert_abs_diff_eq!(axis, -Vec3::Y, epsilon = 1e-6);
    /// assert_abs_diff_eq!(angle, 0.5, epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_axis_angle(self) -> (Vector<T>, T) {
        let q = if self.w < T::ZERO { -self } else { self };
        let v = q.vector();
        let s = v.length();
        if s == T::ZERO {
            return (Vector::new(T::ONE, T::ZERO, T::ZERO), T::ZERO);
        }
        (v / s, T::TWO * s.atan2(q.w))
    }

    /// The rotation about x by `angle` radians.
    ///
    /// ```
    /// use frames3d::{Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Quat::from_rotation_x(0.3).to_mat3(), Mat3::from_rotation_x(0.3), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_x(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::from_wxyz(c, s, T::ZERO, T::ZERO)
    }

    /// The rotation about y by `angle` radians.
    ///
    /// ```
    /// use frames3d::{Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Quat::from_rotation_y(0.3).to_mat3(), Mat3::from_rotation_y(0.3), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_y(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::from_wxyz(c, T::ZERO, s, T::ZERO)
    }

    /// The rotation about z by `angle` radians.
    ///
    /// ```
    /// use frames3d::{Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Quat::from_rotation_z(0.3).to_mat3(), Mat3::from_rotation_z(0.3), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_z(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::from_wxyz(c, T::ZERO, T::ZERO, s)
    }

    /// Rotates `v` by this unit quaternion: the vector part of `q (0, v) q⁻¹`.
    ///
    /// Evaluated as `v + 2w (u × v) + 2 u × (u × v)` (`u` the vector part), which equals the
    /// sandwich product for unit `q` at a third of its cost. For a quaternion that is not unit,
    /// use [`try_sandwich`](Self::try_sandwich) or normalise first.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Quat::try_from_axis_angle(Vec3::X, std::f32::consts::FRAC_PI_2).unwrap();
    /// assert_abs_diff_eq!(r.rotate_vector(Vec3::Y), Vec3::Z, epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotate_vector<S>(self, v: Vector<T, S>) -> Vector<T, S> {
        let u = Vector::<T, S>::new(self.x, self.y, self.z);
        let t = u.cross(v) * T::TWO;
        v + t * self.w + u.cross(t)
    }

    /// Rotates the point `p` about the origin (the lecture's `p' = r p r⁻¹` on points).
    ///
    /// ```
    /// use frames3d::{Point3, Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Quat::try_from_axis_angle(Vec3::Z, std::f32::consts::PI).unwrap();
    /// assert_abs_diff_eq!(r.rotate_point(Point3::new(1.0, 0.0, 5.0)), Point3::new(-1.0, 0.0, 5.0), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotate_point<S>(self, p: Point<T, S>) -> Point<T, S> {
        Point::from_vector(self.rotate_vector(p.to_vector()))
    }

    /// The sandwich product `q (0, p) q⁻¹`, computed literally with two Hamilton products.
    ///
    /// It rotates `p` for any non-zero `q` (the length cancels, so `q` is normalised first and
    /// `q⁻¹` is its conjugate: a `q` of any finite length works). This is the lecture's
    /// construction; note that the lecture writes `r⁻¹ p r`, which rotates by `−θ`. A zero `q`
    /// is [`Error::ZeroQuaternion`]; a result too large for `T` is [`Error::Overflow`].
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Quat::try_from_axis_angle(Vec3::Z, 0.5).unwrap() * 3.0; // not unit
    /// assert_abs_diff_eq!(r.try_sandwich(Vec3::X).unwrap(), Vec3::new(0.5f32.cos(), 0.5f32.sin(), 0.0), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn try_sandwich<S>(self, p: Vector<T, S>) -> Result<Vector<T, S>, Error> {
        // q p q⁻¹ is the same for every non-zero multiple of q: with q normalised first, the
        // products neither over- nor underflow for any finite q, only where p itself is huge.
        let q = self.try_normalize()?;
        let r = q * Self::pure(p) * q.conjugate();
        let v = Vector::new(r.x, r.y, r.z);
        if v.is_finite() {
            Ok(v)
        } else if p.is_finite() {
            Err(Error::Overflow)
        } else {
            Err(Error::NonFinite)
        }
    }

    /// The rotation matrix of this unit quaternion.
    ///
    /// `q` must be unit length (normalise first); `q` and `−q` give the same matrix.
    ///
    /// ```
    /// use frames3d::{Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let q = Quat::from_rotation_y(2.0);
    /// assert_abs_diff_eq!(q.to_mat3(), Mat3::from_rotation_y(2.0), epsilon = 1e-6);
    /// assert_eq!((-q).to_mat3(), q.to_mat3());
    /// ```
    #[inline]
    #[must_use]
    pub fn to_mat3(self) -> Matrix3<T> {
        let Self { x, y, z, w } = self;
        let (x2, y2, z2) = (x + x, y + y, z + z);
        let (xx, yy, zz) = (x * x2, y * y2, z * z2);
        let (xy, xz, yz) = (x * y2, x * z2, y * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        let o = T::ONE;
        Matrix3 {
            m: [
                [o - (yy + zz), xy + wz, xz - wy],
                [xy - wz, o - (xx + zz), yz + wx],
                [xz + wy, yz - wx, o - (xx + yy)],
            ],
        }
    }

    /// The 4×4 rotation matrix of this unit quaternion.
    ///
    /// ```
    /// use frames3d::{Mat4, Quat};
    /// assert_eq!(Quat::IDENTITY.to_mat4(), Mat4::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_mat4(self) -> Matrix4<T> {
        Matrix4::from_mat3(self.to_mat3())
    }

    /// The unit quaternion of a rotation matrix, accurate at every angle including 180°.
    ///
    /// Shepperd's method: it builds the quaternion from whichever of `1 + trace` and
    /// `1 + 2mᵢᵢ − trace` is largest (four times the square of the largest component), so it
    /// never divides by a small number, and normalises once. The result has `w ≥ 0`. In `f32`
    /// it is within 2·ε of the quaternion of the same matrix computed in `f64` (measured worst
    /// 1.24·ε over 200,000 random rotations, `tests/accuracy.rs`).
    /// A matrix with a non-positive determinant (a reflection or a singular matrix) is
    /// [`Error::NotRotation`]; non-finite input is [`Error::NonFinite`]. A matrix that is
    /// close to a rotation gives a nearby unit quaternion.
    ///
    /// ```
    /// use frames3d::{Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let m = Mat3::from_rotation_x(std::f32::consts::PI); // 180°
    /// let q = Quat::try_from_mat3(m).unwrap();
    /// assert_abs_diff_eq!(q.to_mat3(), m, epsilon = 1e-6);
    /// assert!(Quat::try_from_mat3(Mat3::from_diagonal(frames3d::Vec3::new(-1.0, 1.0, 1.0))).is_err());
    /// ```
    #[inline]
    pub fn try_from_mat3(m: Matrix3<T>) -> Result<Self, Error> {
        let [x, y, z, w] = T::quat_from_mat3(m.m)?;
        Ok(Self::from_wxyz(w, x, y, z))
    }

    /// The unit quaternion of the rotation part (upper-left 3×3) of `m`; see
    /// [`try_from_mat3`](Self::try_from_mat3).
    ///
    /// ```
    /// use frames3d::{Mat4, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let q = Quat::try_from_mat4(Mat4::from_rotation_z(1.0)).unwrap();
    /// assert_abs_diff_eq!(q, Quat::from_rotation_z(1.0), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn try_from_mat4(m: Matrix4<T>) -> Result<Self, Error> {
        Self::try_from_mat3(m.to_mat3())
    }

    /// Normalised linear interpolation along the shorter arc.
    ///
    /// Cheaper than [`slerp`](Self::slerp); same end points, non-uniform speed. Inputs should be
    /// unit quaternions. `b` is negated when `a·b` is negative (or −0), which picks the shorter
    /// arc and keeps the interpolated sum away from zero for unit inputs.
    ///
    /// Total: inputs of any finite length are scaled before the sum is normalised where its
    /// square would underflow or overflow; two zero quaternions (or a sum that is zero or
    /// overflows for an extreme `t`) give the identity; a non-finite input gives NaN
    /// components. [`slerp`](Self::slerp) does the same.
    ///
    /// ```
    /// use frames3d::Quat;
    /// use approx::assert_abs_diff_eq;
    /// let a = Quat::IDENTITY;
    /// let b = Quat::from_rotation_z(1.0);
    /// assert_abs_diff_eq!(a.nlerp(b, 0.5), Quat::from_rotation_z(0.5), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn nlerp(self, b: Self, t: T) -> Self {
        // By bits, not a branch (which way is as good as random); −0 flips, harmlessly.
        let b = b * T::ONE.copysign(self.dot(b));
        let q = self * (T::ONE - t) + b * t;
        let n = q.length_squared();
        if !n.is_positive_normal() {
            let [x, y, z, w] = crate::kernels::scalar::nlerp_rescaled(self.to_array(), b.to_array(), t);
            return Self::from_xyzw(x, y, z, w);
        }
        q * (T::ONE / n.sqrt())
    }

    /// Spherical linear interpolation along the shorter arc, at constant angular speed.
    ///
    /// Inputs should be unit quaternions; the result is normalised. The angle between the two
    /// is taken as `2·atan2(|a − b|, |a + b|)`, which is accurate at every angle (in `f32`, by
    /// a polynomial evaluated in `f64` within 1e-11 of the exact arctangent; in `f64`, by one
    /// within 1.5 ulps), and the
    /// weights `sin((1−t)θ)/sin θ` are evaluated through `sinc` (their common `1/sin θ` is left
    /// to the normalisation), so nearly equal inputs need no special case. `b` is negated when
    /// `|a + b| < |a − b|`, that is when `a·b < 0` (same rotation, shorter way). `sinc` is its
    /// Taylor series on [0, π/2] (exact to rounding there); in `f32` the result is within 2·ε of
    /// the textbook formula evaluated in `f64` (measured worst 1.23·ε, `tests/accuracy.rs`), in
    /// `f64` within 3·ε of that formula with the platform's `atan2` and `sin` (worst 2.00·ε).
    ///
    /// ```
    /// use frames3d::Quat;
    /// use approx::assert_abs_diff_eq;
    /// let a = Quat::from_rotation_x(0.0);
    /// let b = Quat::from_rotation_x(3.0);
    /// assert_abs_diff_eq!(a.slerp(b, 1.0 / 3.0), Quat::from_rotation_x(1.0), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp(self, b: Self, t: T) -> Self {
        let [x, y, z, w] = T::quat_slerp([self.x, self.y, self.z, self.w], [b.x, b.y, b.z, b.w], t);
        Self::from_wxyz(w, x, y, z)
    }

    /// Slerp of many pairs: `dst[i] = a[i].slerp(b[i], t[i])` as
    /// [`slerp`](Self::slerp) gives it (the same bits), for quaternions as `[x, y, z, w]`
    /// arrays, over the shortest of the four slices; returns how many were written. In `f64`
    /// on x86-64, four pairs at a time with AVX when the CPU has it (detected at run time),
    /// about four times the throughput of one call after another.
    ///
    /// ```
    /// use frames3d::DQuat;
    /// let a = [DQuat::from_rotation_z(0.0).to_array(); 3];
    /// let b = [DQuat::from_rotation_z(1.2).to_array(); 3];
    /// let mut dst = [[0.0; 4]; 3];
    /// assert_eq!(DQuat::slerp_arrays(&a, &b, &[0.0, 0.5, 1.0], &mut dst), 3);
    /// assert_eq!(dst[1], DQuat::from_array(a[1]).slerp(DQuat::from_array(b[1]), 0.5).to_array());
    /// ```
    #[inline]
    pub fn slerp_arrays(a: &[[T; 4]], b: &[[T; 4]], t: &[T], dst: &mut [[T; 4]]) -> usize {
        let n = a.len().min(b.len()).min(t.len()).min(dst.len());
        T::quat_slerp_batch(a, b, t, &mut dst[..n]);
        n
    }

    /// Converted to another precision.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::IDENTITY.cast::<f64>(), frames3d::DQuat::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(self) -> Quaternion<U> {
        let c = |v: T| U::from_f64(v.to_f64());
        Quaternion::from_wxyz(c(self.w), c(self.x), c(self.y), c(self.z))
    }
}

impl<T: Real> Default for Quaternion<T> {
    /// The identity rotation.
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Add for Quaternion<T> {
    type Output = Self;
    /// `a + b = (q₀ + p₀, q + p)`.
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::from_wxyz(self.w + o.w, self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real> Sub for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::from_wxyz(self.w - o.w, self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real> Neg for Quaternion<T> {
    type Output = Self;
    /// `−a`: as a rotation, the same as `a`.
    #[inline]
    fn neg(self) -> Self {
        Self::from_wxyz(-self.w, -self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::from_wxyz(self.w * s, self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real> Mul for Quaternion<T> {
    type Output = Self;
    /// The Hamilton product `ab = (q₀p₀ − q·p, q₀p + p₀q + q × p)`.
    ///
    /// As rotations, `(a * b)` applies `b` first, like matrices.
    #[inline]
    fn mul(self, o: Self) -> Self {
        let [x, y, z, w] = T::quat_mul(self.to_array(), o.to_array());
        Self { x, y, z, w }
    }
}

impl<T: Real, S> Mul<Vector<T, S>> for Quaternion<T> {
    type Output = Vector<T, S>;
    /// Rotates the vector; see [`rotate_vector`](Quaternion::rotate_vector).
    #[inline]
    fn mul(self, v: Vector<T, S>) -> Vector<T, S> {
        self.rotate_vector(v)
    }
}
