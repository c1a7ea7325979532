//! Euler angles in all twelve axis orders.

use crate::{Matrix3, Quaternion, Real};

/// The order of the three rotations of a set of Euler angles.
///
/// `XYZ` means the matrix `Rx(a) · Ry(b) · Rz(c)`: read left to right it is rotation about x,
/// then about the new y, then the newer z (intrinsic); applied to a point it is z first, then
/// y, then x about the fixed axes (extrinsic). That is the spinning cube's
/// `glRotatef(θ0, 1,0,0); glRotatef(θ1, 0,1,0); glRotatef(θ2, 0,0,1)`.
///
/// The first six orders use three different axes (Tait–Bryan angles, the middle one in
/// `[−π/2, π/2]`); the last six repeat the first axis (proper Euler angles, the middle one in
/// `[0, π]`).
///
/// ```
/// use frames3d::{EulerOrder, Mat3};
/// use approx::assert_abs_diff_eq;
/// let m = Mat3::from_euler(EulerOrder::XYZ, 0.1, 0.2, 0.3);
/// assert_abs_diff_eq!(m, Mat3::from_rotation_x(0.1) * Mat3::from_rotation_y(0.2) * Mat3::from_rotation_z(0.3), epsilon = 1e-7);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerOrder {
    /// `Rx Ry Rz`.
    XYZ,
    /// `Rx Rz Ry`.
    XZY,
    /// `Ry Rx Rz`.
    YXZ,
    /// `Ry Rz Rx`.
    YZX,
    /// `Rz Rx Ry`.
    ZXY,
    /// `Rz Ry Rx`.
    ZYX,
    /// `Rx Ry Rx`.
    XYX,
    /// `Rx Rz Rx`.
    XZX,
    /// `Ry Rx Ry`.
    YXY,
    /// `Ry Rz Ry`.
    YZY,
    /// `Rz Rx Rz`.
    ZXZ,
    /// `Rz Ry Rz`.
    ZYZ,
}

impl EulerOrder {
    /// All twelve orders.
    ///
    /// ```
    /// assert_eq!(frames3d::EulerOrder::ALL.len(), 12);
    /// ```
    pub const ALL: [EulerOrder; 12] = [
        EulerOrder::XYZ,
        EulerOrder::XZY,
        EulerOrder::YXZ,
        EulerOrder::YZX,
        EulerOrder::ZXY,
        EulerOrder::ZYX,
        EulerOrder::XYX,
        EulerOrder::XZX,
        EulerOrder::YXY,
        EulerOrder::YZY,
        EulerOrder::ZXZ,
        EulerOrder::ZYZ,
    ];

    /// The order's name, `"XYZ"` for [`EulerOrder::XYZ`] (its `Debug` form, without allocating).
    ///
    /// ```
    /// assert_eq!(frames3d::EulerOrder::ZXZ.name(), "ZXZ");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            EulerOrder::XYZ => "XYZ",
            EulerOrder::XZY => "XZY",
            EulerOrder::YXZ => "YXZ",
            EulerOrder::YZX => "YZX",
            EulerOrder::ZXY => "ZXY",
            EulerOrder::ZYX => "ZYX",
            EulerOrder::XYX => "XYX",
            EulerOrder::XZX => "XZX",
            EulerOrder::YXY => "YXY",
            EulerOrder::YZY => "YZY",
            EulerOrder::ZXZ => "ZXZ",
            EulerOrder::ZYZ => "ZYZ",
        }
    }

    /// The three axes (0 = x, 1 = y, 2 = z), first factor first.
    ///
    /// ```
    /// assert_eq!(frames3d::EulerOrder::ZXZ.axes(), [2, 0, 2]);
    /// ```
    #[must_use]
    pub const fn axes(self) -> [usize; 3] {
        use EulerOrder::*;
        match self {
            XYZ => [0, 1, 2],
            XZY => [0, 2, 1],
            YXZ => [1, 0, 2],
            YZX => [1, 2, 0],
            ZXY => [2, 0, 1],
            ZYX => [2, 1, 0],
            XYX => [0, 1, 0],
            XZX => [0, 2, 0],
            YXY => [1, 0, 1],
            YZY => [1, 2, 1],
            ZXZ => [2, 0, 2],
            ZYZ => [2, 1, 2],
        }
    }

    /// True for the orders that repeat the first axis (proper Euler angles).
    ///
    /// ```
    /// assert!(frames3d::EulerOrder::ZYZ.is_proper());
    /// assert!(!frames3d::EulerOrder::XYZ.is_proper());
    /// ```
    #[must_use]
    pub const fn is_proper(self) -> bool {
        let [i, _, k] = self.axes();
        i == k
    }

    /// `(i, j, k, s)`: first and second axes, the remaining axis, and `s = ±1` for a cyclic or
    /// anticyclic `(i, j, k)`.
    fn frame<T: Real>(self) -> (usize, usize, usize, T) {
        let [i, j, _] = self.axes();
        let k = 3 - i - j;
        let s = if (i + 1) % 3 == j { T::ONE } else { -T::ONE };
        (i, j, k, s)
    }
}

fn axis_rotation<T: Real>(axis: usize, angle: T) -> Matrix3<T> {
    match axis {
        0 => Matrix3::from_rotation_x(angle),
        1 => Matrix3::from_rotation_y(angle),
        _ => Matrix3::from_rotation_z(angle),
    }
}

fn axis_quat<T: Real>(axis: usize, angle: T) -> Quaternion<T> {
    match axis {
        0 => Quaternion::from_rotation_x(angle),
        1 => Quaternion::from_rotation_y(angle),
        _ => Quaternion::from_rotation_z(angle),
    }
}

impl<T: Real> Matrix3<T> {
    /// The rotation `R₁(a) · R₂(b) · R₃(c)` for the axes of `order` (radians).
    ///
    /// ```
    /// use frames3d::{EulerOrder, Mat3};
    /// assert_eq!(Mat3::from_euler(EulerOrder::ZYZ, 0.0, 0.0, 0.0), Mat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_euler(order: EulerOrder, a: T, b: T, c: T) -> Self {
        let [i, j, k] = order.axes();
        axis_rotation(i, a) * axis_rotation(j, b) * axis_rotation(k, c)
    }

    /// The Euler angles `[a, b, c]` of this rotation matrix in `order`, so that
    /// `from_euler(order, a, b, c)` gives the matrix back.
    ///
    /// The first angle is found from the column of the last factor, the matrix is turned back
    /// by it, and the other two are read from the remainder (the method Eigen uses). No step
    /// divides by the cosine of the middle angle, so the round trip is accurate up to and at
    /// gimbal lock, where only `a ± c` is determined and some valid split is returned.
    /// Angles are in `(−π, π]`; the middle one in `[−π/2, π/2]` (Tait–Bryan) or `[0, π]`
    /// (proper).
    ///
    /// ```
    /// use frames3d::{EulerOrder, Mat3};
    /// use approx::assert_abs_diff_eq;
    /// let m = Mat3::from_euler(EulerOrder::XYZ, 0.1, std::f32::consts::FRAC_PI_2, 0.3); // gimbal lock
    /// let [a, b, c] = m.to_euler(EulerOrder::XYZ);
    /// assert_abs_diff_eq!(Mat3::from_euler(EulerOrder::XYZ, a, b, c), m, epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_euler(self, order: EulerOrder) -> [T; 3] {
        let r = |row: usize, col: usize| self.m[col][row];
        let (i, j, k, s) = order.frame::<T>();
        if order.is_proper() {
            // R = Ri(a) Rj(b) Ri(c); choose a so that N = Ri(−a) R has N[j][i] = 0.
            let a = r(j, i).atan2(-s * r(k, i));
            let (sa, ca) = a.sin_cos();
            let n = |col: usize| ca * r(j, col) + s * sa * r(k, col); // row j of N
            let nki = -s * sa * r(j, i) + ca * r(k, i);
            let b = (-s * nki).atan2(r(i, i));
            let c = (-s * n(k)).atan2(n(j));
            [a, b, c]
        } else {
            // R = Ri(a) Rj(b) Rk(c); choose a so that N = Ri(−a) R has N[j][k] = 0.
            let a = (-s * r(j, k)).atan2(r(k, k));
            let (sa, ca) = a.sin_cos();
            let n = |col: usize| ca * r(j, col) + s * sa * r(k, col); // row j of N
            let nkk = -s * sa * r(j, k) + ca * r(k, k);
            let b = (s * r(i, k)).atan2(nkk);
            let c = (s * n(i)).atan2(n(j));
            [a, b, c]
        }
    }
}

impl<T: Real> Quaternion<T> {
    /// The rotation `q₁(a) · q₂(b) · q₃(c)` for the axes of `order` (radians); the same
    /// rotation as [`Matrix3::from_euler`].
    ///
    /// ```
    /// use frames3d::{EulerOrder, Mat3, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let q = Quat::from_euler(EulerOrder::YXZ, 0.4, -0.2, 1.0);
    /// assert_abs_diff_eq!(q.to_mat3(), Mat3::from_euler(EulerOrder::YXZ, 0.4, -0.2, 1.0), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_euler(order: EulerOrder, a: T, b: T, c: T) -> Self {
        let [i, j, k] = order.axes();
        axis_quat(i, a) * axis_quat(j, b) * axis_quat(k, c)
    }

    /// The Euler angles of this unit quaternion in `order`; see [`Matrix3::to_euler`].
    ///
    /// ```
    /// use frames3d::{EulerOrder, Quat};
    /// use approx::assert_abs_diff_eq;
    /// let [a, b, c] = Quat::from_euler(EulerOrder::ZYX, 0.5, 0.25, -0.5).to_euler(EulerOrder::ZYX);
    /// assert_abs_diff_eq!(a, 0.5, epsilon = 1e-6);
    /// assert_abs_diff_eq!(b, 0.25, epsilon = 1e-6);
    /// assert_abs_diff_eq!(c, -0.5, epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_euler(self, order: EulerOrder) -> [T; 3] {
        self.to_mat3().to_euler(order)
    }
}
