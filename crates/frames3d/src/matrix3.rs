//! 3×3 matrices: linear maps, change of basis, rotation parts.

use core::ops::{Add, Index, Mul, Neg, Sub};

use crate::display::write_rows;
use crate::{Error, Real, Vector};

/// A 3×3 matrix, stored column-major: `m[col][row]`.
///
/// Vectors are columns and `v' = M v`. [`from_rows`](Self::from_rows) takes the matrix as it is
/// written on paper; indexing with `(row, col)` reads it back that way.
///
/// Use the aliases [`Mat3`] (`f32`) and [`DMat3`] (`f64`).
///
/// ```
/// use frames3d::{Mat3, Vec3};
/// let m = Mat3::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]); // Rz(90°)
/// assert_eq!(m * Vec3::X, Vec3::Y);
/// assert_eq!(m[(0, 1)], -1.0);
/// assert_eq!(m.m[1][0], -1.0); // column 1, row 0
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Matrix3<T> {
    /// The columns: `m[col][row]`.
    pub m: [[T; 3]; 3],
}

/// An `f32` 3×3 matrix; see [`Matrix3`].
///
/// ```
/// assert_eq!(frames3d::Mat3::IDENTITY.determinant(), 1.0);
/// ```
pub type Mat3 = Matrix3<f32>;

/// An `f64` 3×3 matrix; see [`Matrix3`].
///
/// ```
/// assert_eq!(frames3d::DMat3::IDENTITY.determinant(), 1.0);
/// ```
pub type DMat3 = Matrix3<f64>;

impl<T: Real> Matrix3<T> {
    /// The identity matrix.
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// assert_eq!(Mat3::IDENTITY * Vec3::new(1.0, 2.0, 3.0), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    pub const IDENTITY: Self =
        Self { m: [[T::ONE, T::ZERO, T::ZERO], [T::ZERO, T::ONE, T::ZERO], [T::ZERO, T::ZERO, T::ONE]] };

    /// The zero matrix.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat3::ZERO.m, [[0.0; 3]; 3]);
    /// ```
    pub const ZERO: Self = Self { m: [[T::ZERO; 3]; 3] };

    /// From columns.
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// let m = Mat3::from_cols(Vec3::X, Vec3::Y, Vec3::Z);
    /// assert_eq!(m, Mat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_cols<S>(c0: Vector<T, S>, c1: Vector<T, S>, c2: Vector<T, S>) -> Self {
        Self { m: [c0.to_array(), c1.to_array(), c2.to_array()] }
    }

    /// From rows, as the matrix is written on paper.
    ///
    /// ```
    /// let m = frames3d::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m[(0, 2)], 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rows(r: [[T; 3]; 3]) -> Self {
        Self { m: r }.transpose()
    }

    /// The rows, as the matrix is written on paper.
    ///
    /// ```
    /// let r = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
    /// assert_eq!(frames3d::Mat3::from_rows(r).to_rows(), r);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        self.transpose().m
    }

    /// From 9 numbers in column-major order.
    ///
    /// ```
    /// let m = frames3d::Mat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    /// assert_eq!(m[(1, 0)], 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols_array(a: &[T; 9]) -> Self {
        Self { m: [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]] }
    }

    /// The 9 numbers in column-major order.
    ///
    /// ```
    /// let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
    /// assert_eq!(frames3d::Mat3::from_cols_array(&a).to_cols_array(), a);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_cols_array(self) -> [T; 9] {
        let m = self.m;
        [m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]]
    }

    /// From columns given as arrays (`[[T; 3]; 3]`, column-major), as glam's.
    ///
    /// ```
    /// let m = frames3d::Mat3::from_cols_array_2d(&[[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    /// assert_eq!(m[(1, 1)], 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols_array_2d(m: &[[T; 3]; 3]) -> Self {
        Self { m: *m }
    }

    /// The columns as arrays.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat3::IDENTITY.to_cols_array_2d()[2], [0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_cols_array_2d(self) -> [[T; 3]; 3] {
        self.m
    }

    /// Column `j` as a vector.
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// assert_eq!(Mat3::IDENTITY.col(2), Vec3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn col(self, j: usize) -> Vector<T> {
        Vector::from_array(self.m[j])
    }

    /// Row `i` as a vector.
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// assert_eq!(Mat3::from_rows([[1.0, 2.0, 3.0], [0.0; 3], [0.0; 3]]).row(0), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn row(self, i: usize) -> Vector<T> {
        Vector::new(self.m[0][i], self.m[1][i], self.m[2][i])
    }

    /// The element at `(row, col)`, or `None` outside the matrix.
    ///
    /// ```
    /// let m = frames3d::Mat3::IDENTITY;
    /// assert_eq!(m.get(1, 1), Some(1.0));
    /// assert_eq!(m.get(3, 0), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn get(self, row: usize, col: usize) -> Option<T> {
        self.m.get(col).and_then(|c| c.get(row)).copied()
    }

    /// Diagonal matrix with `d` on the diagonal.
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// assert_eq!(Mat3::from_diagonal(Vec3::new(1.0, 2.0, 3.0)) * Vec3::splat(1.0), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_diagonal<S>(d: Vector<T, S>) -> Self {
        let z = T::ZERO;
        Self { m: [[d.x, z, z], [z, d.y, z], [z, z, d.z]] }
    }

    /// Rotation by `theta` radians about x (the lecture's `Rx`).
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Mat3::from_rotation_x(std::f32::consts::FRAC_PI_2) * Vec3::Y, Vec3::Z, epsilon = 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_x(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, z) = (T::ONE, T::ZERO);
        Self::from_rows([[o, z, z], [z, c, -s], [z, s, c]])
    }

    /// Rotation by `theta` radians about y (the lecture's `Ry`).
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Mat3::from_rotation_y(std::f32::consts::FRAC_PI_2) * Vec3::Z, Vec3::X, epsilon = 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_y(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, z) = (T::ONE, T::ZERO);
        Self::from_rows([[c, z, s], [z, o, z], [-s, z, c]])
    }

    /// Rotation by `theta` radians about z (the lecture's `Rz`).
    ///
    /// ```
    /// use frames3d::{Mat3, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// assert_abs_diff_eq!(Mat3::from_rotation_z(std::f32::consts::FRAC_PI_2) * Vec3::X, Vec3::Y, epsilon = 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_z(theta: T) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, z) = (T::ONE, T::ZERO);
        Self::from_rows([[c, -s, z], [s, c, z], [z, z, o]])
    }

    /// The transpose (for a rotation, its inverse).
    ///
    /// ```
    /// let m = frames3d::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.transpose()[(0, 1)], 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn transpose(self) -> Self {
        let m = self.m;
        Self { m: [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]] }
    }

    /// The determinant.
    ///
    /// ```
    /// let m = frames3d::Mat3::from_rows([[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [1.0, 0.0, 4.0]]);
    /// assert_eq!(m.determinant(), 24.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn determinant(self) -> T {
        crate::kernels::scalar::mat3_determinant(&self.m)
    }

    /// The inverse, or [`Error::Singular`].
    ///
    /// **Guarantee.** For a matrix `A` whose condition number `κ = ‖A‖_F‖A⁻¹‖_F` is below
    /// `1/(512·ε)` and whose inverse is representable, the result is `Ok` and within `16·κ·ε`
    /// of the exact inverse (relative, in the Frobenius norm), at every scale
    /// (`tests/every_scale.rs`: random matrices of every condition number up to that bound,
    /// scaled by 2ᵉ, e in ±120 for `f32` and ±1000 for `f64`; the largest error measured is
    /// below `2·κ·ε`). Otherwise a typed error:
    ///
    /// - [`Error::Singular`] when the matrix is singular to working precision: with its rows,
    ///   then its columns, scaled by powers of two so that the largest magnitude in each is in
    ///   `[1, 2)` (LAPACK's `xGEEQU`; exact scalings), the scaled matrix `B` has a zero pivot
    ///   or `‖B‖₁‖B⁻¹‖₁ ≥ 1/(128·ε)` (LAPACK's `RCOND < ε` test), and so has the matrix as
    ///   given (equilibration can raise the condition number; `κ₁ ≤ N·κ` keeps the guarantee's
    ///   matrices clear of this). The verdict depends neither on the matrix's scale nor on how
    ///   its rows and columns are scaled;
    /// - [`Error::NonFinite`] for infinite or NaN elements, [`Error::Overflow`] for an inverse
    ///   beyond the range of `T`.
    ///
    /// The common case (a determinant that is not rounding noise, and at most one small
    /// singular value, decided from the sums of squares of the elements and the adjugate) is
    /// the adjugate over the determinant; everything else is solved by Gaussian elimination
    /// with partial pivoting on `B`, in `f64`, and scaled back.
    ///
    /// ```
    /// use frames3d::{Error, Mat3};
    /// let m = Mat3::from_rows([[2.0, 0.0, 0.0], [0.0, 4.0, 0.0], [0.0, 0.0, 8.0]]);
    /// assert_eq!(m.try_inverse().unwrap() * m, Mat3::IDENTITY);
    /// assert_eq!(Mat3::from_rows([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]]).try_inverse(), Err(Error::Singular));
    /// ```
    #[inline(always)]
    pub fn try_inverse(self) -> Result<Self, Error> {
        T::mat3_inverse(self.m).map(|m| Self { m })
    }

    /// True if no element is infinite or NaN.
    ///
    /// ```
    /// assert!(frames3d::Mat3::IDENTITY.is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.m.iter().flatten().all(|v| v.is_finite())
    }

    /// Converted to another precision.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat3::IDENTITY.cast::<f64>(), frames3d::DMat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(self) -> Matrix3<U> {
        Matrix3 { m: self.m.map(|c| c.map(|v| U::from_f64(v.to_f64()))) }
    }
}

crate::square::impl_square_common!(
    Matrix3,
    "Mat3",
    3,
    to_mat3,
    "Mat3::from_rows([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]])"
);

impl<T: Real> Default for Matrix3<T> {
    /// The identity.
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Index<(usize, usize)> for Matrix3<T> {
    type Output = T;
    /// The element at `(row, col)`, as the matrix is written on paper.
    ///
    /// # Panics
    /// If `row` or `col` is greater than 2; [`get`](Matrix3::get) does not panic.
    #[inline]
    fn index(&self, (row, col): (usize, usize)) -> &T {
        &self.m[col][row]
    }
}

impl<T: Real> Mul for Matrix3<T> {
    type Output = Self;
    /// Matrix product: `(A * B) v = A (B v)`.
    #[inline]
    fn mul(self, b: Self) -> Self {
        Self { m: b.m.map(|c| (self * Vector::<T>::from_array(c)).to_array()) }
    }
}

impl<T: Real, S> Mul<Vector<T, S>> for Matrix3<T> {
    type Output = Vector<T, S>;
    #[inline]
    fn mul(self, v: Vector<T, S>) -> Vector<T, S> {
        let m = self.m;
        Vector::new(
            m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z,
        )
    }
}

impl<T: Real> Mul<T> for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self { m: self.m.map(|c| c.map(|v| v * s)) }
    }
}

impl<T: Real> Add for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { m: core::array::from_fn(|j| core::array::from_fn(|i| self.m[j][i] + o.m[j][i])) }
    }
}

impl<T: Real> Sub for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { m: core::array::from_fn(|j| core::array::from_fn(|i| self.m[j][i] - o.m[j][i])) }
    }
}

impl<T: Real> Neg for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        self * -T::ONE
    }
}

impl<T: Real> From<[[T; 3]; 3]> for Matrix3<T> {
    /// From columns (column-major, like `m`).
    #[inline]
    fn from(m: [[T; 3]; 3]) -> Self {
        Self { m }
    }
}

impl<T: Real> From<Matrix3<T>> for [[T; 3]; 3] {
    /// The columns.
    #[inline]
    fn from(m: Matrix3<T>) -> Self {
        m.m
    }
}

impl<T: Real> From<[T; 9]> for Matrix3<T> {
    /// From 9 numbers in column-major order.
    #[inline]
    fn from(a: [T; 9]) -> Self {
        Self::from_cols_array(&a)
    }
}

impl<T: Real> core::fmt::Display for Matrix3<T> {
    /// Row by row, as in the lecture; `{:.3}` sets the digits.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write_rows(f, self.to_rows())
    }
}
