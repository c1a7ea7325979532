//! Rotation about an arbitrary axis, three ways: the lecture's alignment product, Rodrigues'
//! formula, and a unit quaternion. They agree (see the tests); [`Affine::try_from_axis_angle`]
//! uses Rodrigues.
//!
//! ```
//! use frames3d::{axis, Quat, Vec3};
//! use approx::assert_abs_diff_eq;
//! let (u, theta) = (Vec3::new(1.0, 2.0, 3.0), 0.5);
//! let lecture = axis::AxisAlignment::try_new(u)?.rotation(theta).to_mat3();
//! let rodrigues = axis::try_rodrigues_matrix(u, theta)?;
//! let quaternion = Quat::try_from_axis_angle(u, theta)?.to_mat3();
//! assert_abs_diff_eq!(lecture, rodrigues, epsilon = 1e-6);
//! assert_abs_diff_eq!(quaternion, rodrigues, epsilon = 1e-6);
//! # Ok::<(), frames3d::Error>(())
//! ```
//!
//! [`Affine::try_from_axis_angle`]: crate::Affine::try_from_axis_angle

use crate::{Error, Matrix3, Matrix4, Real, Vector};

/// `axis / |axis|`, or [`Error::ZeroAxis`] / [`Error::NonFinite`].
#[inline]
pub(crate) fn unit_axis<T: Real, S>(axis: Vector<T, S>) -> Result<Vector<T, S>, Error> {
    match axis.try_normalize() {
        Ok(u) => Ok(u),
        Err(Error::ZeroLength) => Err(Error::ZeroAxis),
        Err(e) => Err(e),
    }
}

/// The rotation matrix for `angle` radians about `axis` by Rodrigues' formula,
/// `R = cos θ I + sin θ [u]× + (1 − cos θ) u uᵀ` with `u = axis/|axis|`.
///
/// The axis need not be unit length; a zero axis is [`Error::ZeroAxis`].
///
/// ```
/// use frames3d::{axis, Mat3, Vec3};
/// use approx::assert_abs_diff_eq;
/// let r = axis::try_rodrigues_matrix(Vec3::new(0.0, 0.0, 5.0), 0.7).unwrap();
/// assert_abs_diff_eq!(r, Mat3::from_rotation_z(0.7), epsilon = 1e-6);
/// ```
#[inline]
pub fn try_rodrigues_matrix<T: Real, S>(axis: Vector<T, S>, angle: T) -> Result<Matrix3<T>, Error> {
    if !angle.is_finite() {
        return Err(Error::NonFinite);
    }
    let u = unit_axis(axis)?;
    let (s, c) = angle.sin_cos();
    Ok(Matrix3 { m: crate::kernels::scalar::rodrigues_unit(u.to_array(), s, c) })
}

/// Rotates `p` by `angle` radians about the unit vector `v` with the lecture's closing formula,
/// `p' = (v·p) v + cos θ (v × p) × v + sin θ (v × p)`.
///
/// `v` must be unit length: the formula assumes it (use [`try_rodrigues_matrix`] or
/// [`Quat::from_axis_angle`](crate::Quaternion::from_axis_angle) for any axis).
///
/// ```
/// use frames3d::{axis, Vec3};
/// use approx::assert_abs_diff_eq;
/// let p = axis::rodrigues_rotate(Vec3::new(1.0, 0.0, 1.0), Vec3::Z, std::f32::consts::FRAC_PI_2);
/// assert_abs_diff_eq!(p, Vec3::new(0.0, 1.0, 1.0), epsilon = 1e-6);
/// ```
#[inline]
#[must_use]
pub fn rodrigues_rotate<T: Real, S>(p: Vector<T, S>, v: Vector<T, S>, angle: T) -> Vector<T, S> {
    let (s, c) = angle.sin_cos();
    let vxp = v.cross(p);
    v * v.dot(p) + vxp.cross(v) * c + vxp * s
}

/// The lecture's construction of a rotation about an arbitrary axis through the origin:
/// `R = Rx(−θx) Ry(−θy) Rz(θ) Ry(θy) Rx(θx)`, with its two alignment factors exposed.
///
/// `Rx(θx)` turns `u` about x into the plane y = 0, then `Ry(θy)` turns it onto z. With
/// `u = (αx, αy, αz)` of length 1 and `d = √(αy² + αz²)`:
/// `cos θx = αz/d, sin θx = αy/d`, `cos θy = d, sin θy = −αx`.
///
/// Two corrections to the lecture, both tested: its printed `Ry(θy)` has the signs of `αx`
/// swapped (the matrix that follows from `sin θy = −αx` has `−αx` in row 0 and `+αx` in row 2),
/// and it never treats `d = 0` (the axis along x), where `θx` is undefined: then `u` already lies
/// in the plane y = 0 and `Rx(θx)` is the identity. The axis need not be unit length; it is
/// normalised first, as `glRotatef` does.
///
/// ```
/// use frames3d::{axis::AxisAlignment, Mat4, Vec3, Vec4};
/// use approx::assert_abs_diff_eq;
/// let a = AxisAlignment::try_new(Vec3::new(1.0, 2.0, 3.0)).unwrap();
/// // The two alignments take the axis onto z …
/// let u = a.axis.to_homogeneous();
/// assert_abs_diff_eq!(a.ry * a.rx * u, Vec4::new(0.0, 0.0, 1.0, 0.0), epsilon = 1e-6);
/// // … and the product rotates about it.
/// let r = a.rotation(0.5);
/// assert_abs_diff_eq!(r * u, u, epsilon = 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAlignment<T> {
    /// The unit axis `u = (αx, αy, αz)`.
    pub axis: Vector<T>,
    /// `d = √(αy² + αz²)`, the length of `u` projected on the plane x = 0.
    pub d: T,
    /// `Rx(θx)`: takes `u` into the plane y = 0.
    pub rx: Matrix4<T>,
    /// `Ry(θy)`: takes `Rx(θx) u` onto the z axis.
    pub ry: Matrix4<T>,
}

impl<T: Real> AxisAlignment<T> {
    /// The alignment factors for `axis`; a zero axis is [`Error::ZeroAxis`]. Right for every
    /// axis, including those whose y and z are tiny next to x (`d` is then subnormal, or zero
    /// only when they are): the product agrees with Rodrigues' matrix to a few ulps at every
    /// scale (`tests/every_scale.rs`).
    ///
    /// ```
    /// use frames3d::{axis::AxisAlignment, Mat4, Vec3};
    /// // The degenerate case d = 0: the axis is x itself.
    /// let a = AxisAlignment::try_new(Vec3::new(-2.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(a.d, 0.0);
    /// assert_eq!(a.rx, Mat4::IDENTITY);
    /// ```
    #[inline]
    pub fn try_new<S>(axis: Vector<T, S>) -> Result<Self, Error> {
        let u = unit_axis(axis)?.to_untyped();
        let (o, z) = (T::ONE, T::ZERO);
        // d = √(αy² + αz²) and (cos θx, sin θx) = (αz, αy)/d, each from (αy, αz) scaled by their
        // larger magnitude first: for an axis close to x, αy² + αz² is subnormal or zero and
        // loses the digits that decide θx.
        let m = u.y.abs().max(u.z.abs());
        let (d, rx) = if m == T::ZERO {
            (z, Matrix4::IDENTITY)
        } else {
            let (y, zz) = (u.y / m, u.z / m);
            let h = (y * y + zz * zz).sqrt();
            let (c, s) = (zz / h, y / h);
            (m * h, Matrix4::from_rows([[o, z, z, z], [z, c, -s, z], [z, s, c, z], [z, z, z, o]]))
        };
        // cos θy = d, sin θy = −αx, in the standard Ry(θ) = [[c, 0, s], [0, 1, 0], [−s, 0, c]].
        let (c, s) = (d, -u.x);
        let ry = Matrix4::from_rows([[c, z, s, z], [z, o, z, z], [-s, z, c, z], [z, z, z, o]]);
        Ok(Self { axis: u, d, rx, ry })
    }

    /// The five factors `[Rx(−θx), Ry(−θy), Rz(θ), Ry(θy), Rx(θx)]`, leftmost first, for
    /// `angle` radians. `Rx(−θx)` and `Ry(−θy)` are the transposes of the alignments.
    ///
    /// ```
    /// use frames3d::{axis::AxisAlignment, Vec3};
    /// let a = AxisAlignment::try_new(Vec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let [rx_inv, ry_inv, rz, ry, rx] = a.factors(0.5);
    /// assert_eq!(rx_inv * ry_inv * rz * ry * rx, a.rotation(0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn factors(&self, angle: T) -> [Matrix4<T>; 5] {
        [self.rx.transpose(), self.ry.transpose(), Matrix4::from_rotation_z(angle), self.ry, self.rx]
    }

    /// The product `Rx(−θx) Ry(−θy) Rz(θ) Ry(θy) Rx(θx)`: rotation by `angle` radians about
    /// the axis.
    ///
    /// ```
    /// use frames3d::{axis::{try_rodrigues_matrix, AxisAlignment}, Mat4, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let u = Vec3::new(1.0, 2.0, 3.0);
    /// let r = AxisAlignment::try_new(u).unwrap().rotation(0.5);
    /// assert_abs_diff_eq!(r, Mat4::from_mat3(try_rodrigues_matrix(u, 0.5).unwrap()), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation(&self, angle: T) -> Matrix4<T> {
        let [a, b, c, d, e] = self.factors(angle);
        a * b * c * d * e
    }
}
