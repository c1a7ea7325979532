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
#[repr(C)]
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
        [self.x, self.y, self.z, self.w]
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
    pub fn from_scalar_vector<S>(s: T, v: Vector<T, S>) -> Self {
        Self::from_wxyz(s, v.x, v.y, v.z)
    }

    /// The scalar part `q₀`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).scalar(), 1.0);
    /// ```
    #[inline]
    pub fn scalar(self) -> T {
        self.w
    }

    /// The vector part `q`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).vector(), frames3d::Vec3::new(2.0, 3.0, 4.0));
    /// ```
    #[inline]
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
    pub fn pure<S>(p: Vector<T, S>) -> Self {
        Self::from_wxyz(T::ZERO, p.x, p.y, p.z)
    }

    /// The four components as `[w, x, y, z]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::IDENTITY.to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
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
    pub fn conjugate(self) -> Self {
        Self::from_wxyz(self.w, -self.x, -self.y, -self.z)
    }

    /// `|a|² = q₀² + q·q`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 2.0, 3.0, 4.0).length_squared(), 30.0);
    /// ```
    #[inline]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// The magnitude `|a| = √(q₀² + q·q)`.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::from_wxyz(1.0, 1.0, 1.0, 1.0).length(), 2.0);
    /// ```
    #[inline]
    pub fn length(self) -> T {
        self.length_squared().sqrt()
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
    pub fn max_abs(self) -> T {
        self.w.abs().max(self.x.abs()).max(self.y.abs()).max(self.z.abs())
    }

    /// True if no component is infinite or NaN.
    ///
    /// ```
    /// assert!(frames3d::Quat::IDENTITY.is_finite());
    /// ```
    #[inline]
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
    pub fn from_rotation_z(angle: T) -> Self {
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::from_wxyz(c, T::ZERO, T::ZERO, s)
    }

    /// Rotates `v` by this unit quaternion: the vector part of `q (0, v) q⁻¹`.
    ///
    /// Evaluated as `v + 2w (u × v) + 2 u × (u × v)` (`u` the vector part), which equals the
    /// sandwich product for unit `q` at a third of its cost. For a quaternion that is not unit,
    /// use [`sandwich`](Self::sandwich) or normalise first.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Quat::try_from_axis_angle(Vec3::X, std::f32::consts::FRAC_PI_2).unwrap();
    /// assert_abs_diff_eq!(r.rotate_vector(Vec3::Y), Vec3::Z, epsilon = 1e-6);
    /// ```
    #[inline]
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
    pub fn rotate_point<S>(self, p: Point<T, S>) -> Point<T, S> {
        Point::from_vector(self.rotate_vector(p.to_vector()))
    }

    /// The sandwich product `q (0, p) q⁻¹`, computed literally with two Hamilton products.
    ///
    /// It rotates `p` for any non-zero `q` (the length cancels). This is the lecture's
    /// construction; note that the lecture writes `r⁻¹ p r`, which rotates by `−θ`.
    ///
    /// ```
    /// use frames3d::{Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let r = Quat::try_from_axis_angle(Vec3::Z, 0.5).unwrap() * 3.0; // not unit
    /// assert_abs_diff_eq!(r.try_sandwich(Vec3::X).unwrap(), Vec3::new(0.5f32.cos(), 0.5f32.sin(), 0.0), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn try_sandwich<S>(self, p: Vector<T, S>) -> Result<Vector<T, S>, Error> {
        let r = self * Self::pure(p) * self.try_inverse()?;
        Ok(Vector::new(r.x, r.y, r.z))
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

    /// [`from_mat3`](Self::from_mat3) without the SIMD kernel: the reference the kernel is
    /// tested against (they agree bit for bit, errors included).
    #[doc(hidden)]
    #[inline]
    pub fn try_from_mat3_scalar(m: Matrix3<T>) -> Result<Self, Error> {
        let det = m.determinant();
        // Any non-finite element makes the determinant or the quaternion below non-finite,
        // so finiteness is only checked on the error paths (here and in `normalize`).
        if det.is_nan() || det <= T::ZERO {
            return Err(if m.is_finite() { Error::NotRotation } else { Error::NonFinite });
        }
        let a = |r: usize, c: usize| m.m[c][r];
        let (m00, m11, m22) = (a(0, 0), a(1, 1), a(2, 2));
        let trace = m00 + m11 + m22;
        let one = T::ONE;
        // Each candidate is 4·(largest component)·q, so one normalisation finishes it (and the
        // square root of that term is never needed).
        let (d21, d02, d10) = (a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
        let (s01, s02, s12) = (a(0, 1) + a(1, 0), a(0, 2) + a(2, 0), a(1, 2) + a(2, 1));
        let q = if trace > m00 && trace > m11 && trace > m22 {
            Self::from_wxyz(one + trace, d21, d02, d10)
        } else if m00 >= m11 && m00 >= m22 {
            Self::from_wxyz(d21, one + m00 - m11 - m22, s01, s02)
        } else if m11 >= m22 {
            Self::from_wxyz(d02, s01, one + m11 - m00 - m22, s12)
        } else {
            Self::from_wxyz(d10, s02, s12, one + m22 - m00 - m11)
        };
        // w ≥ 0 (+0 too) and the normalisation in one factor: (−qᵢ)·r is exactly qᵢ·(−r). The
        // sign by bits, not a branch: which candidate won is as good as random.
        let sign = one.copysign(q.w);
        let n2 = q.length_squared();
        if n2.is_positive_normal() {
            return Ok(q * (sign / n2.sqrt()));
        }
        (q * sign).try_normalize()
    }

    /// The unit quaternion of the rotation part (upper-left 3×3) of `m`; see
    /// [`from_mat3`](Self::from_mat3).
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
    /// ```
    /// use frames3d::Quat;
    /// use approx::assert_abs_diff_eq;
    /// let a = Quat::IDENTITY;
    /// let b = Quat::from_rotation_z(1.0);
    /// assert_abs_diff_eq!(a.nlerp(b, 0.5), Quat::from_rotation_z(0.5), epsilon = 1e-6);
    /// ```
    #[inline]
    pub fn nlerp(self, b: Self, t: T) -> Self {
        // By bits, not a branch (which way is as good as random); −0 flips, harmlessly.
        let b = b * T::ONE.copysign(self.dot(b));
        let q = self * (T::ONE - t) + b * t;
        q * (T::ONE / q.length())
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
    /// the textbook formula evaluated in `f64` (measured worst 1.35·ε, `tests/accuracy.rs`), in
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
    pub fn slerp(self, b: Self, t: T) -> Self {
        let [x, y, z, w] = T::quat_slerp([self.x, self.y, self.z, self.w], [b.x, b.y, b.z, b.w], t);
        Self::from_wxyz(w, x, y, z)
    }

    /// [`slerp`](Self::slerp) without the SIMD kernel: the reference the kernel is tested
    /// against (they agree bit for bit).
    #[doc(hidden)]
    #[inline]
    pub fn slerp_scalar(self, b: Self, t: T) -> Self {
        // The shorter arc uses s·b with s = ±1 such that |a − s·b| ≤ |a + s·b| (the sign of
        // a·b, as |a + b|² − |a − b|² = 4a·b): the two lengths, their order and s come straight
        // from |a ∓ b|², with no dot product before them and no branch (which way is as good
        // as random).
        let (lm, lp) = ((self - b).length_squared(), (self + b).length_squared());
        let theta = T::TWO * half_angle(lm.min(lp), lm.max(lp));
        // sin(kθ)/sin θ = k · sinc(kθ)/sinc θ; the common 1/sinc θ is left to the final
        // normalisation, which removes any common factor.
        let wa = (T::ONE - t) * sinc((T::ONE - t) * theta);
        let wb = t * sinc(t * theta) * T::ONE.copysign(lp - lm);
        let q = self * wa + b * wb;
        q * (T::ONE / q.length())
    }

    /// Converted to another precision.
    ///
    /// ```
    /// assert_eq!(frames3d::Quat::IDENTITY.cast::<f64>(), frames3d::DQuat::IDENTITY);
    /// ```
    #[inline]
    pub fn cast<U: Real>(self) -> Quaternion<U> {
        let c = |v: T| U::from_f64(v.to_f64());
        Quaternion::from_wxyz(c(self.w), c(self.x), c(self.y), c(self.z))
    }
}

/// `atan(√s)/√s ≈ P(s)` on `[0, 1.02·tan²(π/8)]`, lowest degree first.
const P: [f64; 7] = [
    0.999_999_999_975_420_3,
    -0.333_333_319_547_472_9,
    0.199_998_729_501_029_5,
    -0.142_812_884_865_148_76,
    0.110_367_936_365_723_77,
    -0.084_354_210_306_453_85,
    0.046_638_979_041_309_22,
];
/// tan(π/8) = √2 − 1.
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;

/// `atan2(√y2, √x2)` for `0 ≤ y2 ≲ x2`, the half angle slerp needs (in `[0, π/4]`, a little
/// more when rounding makes `y2` exceed `x2`), from the two squared lengths.
///
/// Evaluated in `f64`, after both square roots (for `f32`, exact enough that the lengths are
/// not rounded to `f32` first). `f32`: one reduction, `atan z = π/4 + atan((z − 1)/(z + 1))`
/// for `z = y/x > tan(π/8)`, leaves `|u| ≤ tan(π/8)`, where `atan u = u·P(u²)` with `P` the
/// degree-6 interpolant of `atan(√s)/√s` at Chebyshev nodes on `s ∈ [0, 1.02·tan²(π/8)]`
/// (error below 1e-11, far under an `f32` ulp; [`atan_octant`]). `f64`: its own reduction and
/// polynomial ([`atan_octant_f64`], within 1.5 ulps, at a fraction of the time of the
/// platform's `atan2`). Zeros, infinities and NaN go to `atan2`.
#[inline]
fn half_angle<T: Real>(y2: T, x2: T) -> T {
    if !(x2.is_positive_normal() && y2 < T::INFINITY) {
        return y2.sqrt().atan2(x2.sqrt());
    }
    let (y, x) = (y2.to_f64().sqrt(), x2.to_f64().sqrt());
    T::from_f64(if T::EPSILON > T::from_f64(1e-10) { atan_octant(y, x) } else { atan_octant_f64(y, x) })
}

/// The polynomial of [`half_angle`] for finite `y ≥ 0`, `x > 0`.
#[inline]
pub(crate) fn atan_octant(y: f64, x: f64) -> f64 {
    // The reduction selected by arithmetic with k ∈ {0, 1}, not a branch: which side of π/8
    // an angle falls is as good as random, and a mispredicted branch this deep in slerp's
    // chain throws away much work. y − 0·x and x + 0·y are y and x exactly.
    let k = f64::from(u8::from(y > TAN_PI_8 * x));
    let u = (y - k * x) / (x + k * y);
    k * core::f64::consts::FRAC_PI_4 + u * estrin(&P, u * u)
}

/// `(atan(√s)/√s − 1)/s ≈ Q(s)` on `[0, 1/4]`, lowest degree first: the degree-11
/// interpolant at Chebyshev nodes, fitted in 60-digit arithmetic and rounded to `f64`
/// (`scripts/atan_fit.py`); its error in `atan u = u + u·s·Q(s)` is below 1.5e-17 relative.
const Q: [f64; 12] = [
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

/// `atan(y/x)` for finite `y ≥ 0`, `x > 0`, `y ≲ x`, in `f64`: within 1.5 ulps of the exact
/// value (worst 1.48 over 200,000 arguments, `scripts/atan_fit.py`), by one division and a
/// polynomial, in place of the platform's `atan2` (25 ns a call here). Above `z = y/x = 1/2`,
/// `atan z = π/4 + atan((y − x)/(x + y))` (the difference exact there, by Sterbenz's lemma),
/// which leaves `u ∈ [−1/3, 1/2]`; then `u + u·s·Q(s)`, the leading term exact, and `π/4` in
/// two parts so that the constant adds no rounding of its own.
#[inline]
pub(crate) fn atan_octant_f64(y: f64, x: f64) -> f64 {
    // π/4 − FRAC_PI_4, the part of π/4 that FRAC_PI_4 rounds off.
    const PI_4_LO: f64 = 3.061_616_997_868_383e-17;
    // As in `atan_octant`, the reduction by arithmetic with k ∈ {0, 1}, not a branch.
    let k = f64::from(u8::from(y > 0.5 * x));
    let u = (y - k * x) / (x + k * y);
    let s = u * u;
    k * core::f64::consts::FRAC_PI_4 + (u + (u * s * estrin(&Q, s) + k * PI_4_LO))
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
fn sinc<T: Real>(x: T) -> T {
    // On |x| ≤ π/2 (every angle slerp meets for t in [0, 1]) the first dropped term is below
    // 4e-12 with 8 terms (f32) and 4e-21 with 12 (f64): the series is exact to rounding, and a
    // polynomial is far cheaper than `sin` (in f32 by Estrin's scheme, for its short chain).
    if x.abs() <= T::from_f64(core::f64::consts::FRAC_PI_2) {
        let x2 = x * x;
        if T::EPSILON > T::from_f64(1e-10) {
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
fn estrin<T: Real, const N: usize>(c: &[f64; N], x: T) -> T {
    const { assert!(N >= 1 && N <= 16) };
    // Terms past the end are left out, not added as zeros: `0·x` is not foldable (it is NaN
    // for an infinite x), so the compiler would keep them. Called only with i < N.
    let k = |i: usize| T::from_f64(c[i]);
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
        let [x, y, z, w] = T::quat_mul([self.x, self.y, self.z, self.w], [o.x, o.y, o.z, o.w]);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The polynomial against `atan2` in `f64` over the whole octant and a little past it.
    #[test]
    fn the_octant_arctangent_is_within_1e_11() {
        let mut worst = 0.0f64;
        for i in 0..=200_000 {
            let z = 1.05 * f64::from(i) / 200_000.0;
            for x in [1.0, 3.7e-3, 2.9e4] {
                worst = worst.max((atan_octant(z * x, x) - (z * x).atan2(x)).abs());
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
