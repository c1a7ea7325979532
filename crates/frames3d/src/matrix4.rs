//! 4×4 matrices over homogeneous coordinates.

use core::ops::{Add, Index, Mul, Neg, Sub};

use crate::display::write_rows;
use crate::{Error, Matrix3, Point, Real, Vector, Vector4};

/// A 4×4 matrix, stored column-major: `m[col][row]`, the layout OpenGL reads.
///
/// Column vectors, `p' = M p`; in a product `A * B` the right factor `B` acts first, as in the
/// lecture's `C = T(4,5,6) R T(−4,−5,−6)`. [`from_rows`](Self::from_rows) takes the matrix as
/// written on paper and `m[(row, col)]` reads it that way; [`to_cols_array`](Self::to_cols_array)
/// gives the 16 floats OpenGL's `glLoadMatrixf` takes.
///
/// This is the raw matrix, affine or projective. [`Affine`](crate::Affine) is the affine
/// transform that also knows its inverse.
///
/// Use the aliases [`Mat4`] (`f32`) and [`DMat4`] (`f64`).
///
/// ```
/// use frames3d::{Mat4, Vec3};
/// let t = Mat4::from_translation(Vec3::new(4.0, 5.0, 6.0));
/// assert_eq!(t[(0, 3)], 4.0); // row 0, column 3, as on paper
/// assert_eq!(t.to_cols_array()[12], 4.0); // where glLoadMatrixf expects it
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
// Aligned to 16 bytes, as glam's SSE2 and NEON types: the value then moves as whole
// vectors, and the kernels' loads never straddle a cache line.
#[repr(C, align(16))]
pub struct Matrix4<T> {
    /// The columns: `m[col][row]`.
    pub m: [[T; 4]; 4],
}

/// An `f32` 4×4 matrix; see [`Matrix4`].
///
/// ```
/// assert_eq!(frames3d::Mat4::IDENTITY.determinant(), 1.0);
/// ```
pub type Mat4 = Matrix4<f32>;

/// An `f64` 4×4 matrix; see [`Matrix4`].
///
/// ```
/// assert_eq!(frames3d::DMat4::IDENTITY.determinant(), 1.0);
/// ```
pub type DMat4 = Matrix4<f64>;

impl<T: Real> Matrix4<T> {
    /// The identity matrix.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec4};
    /// assert_eq!(Mat4::IDENTITY * Vec4::new(1.0, 2.0, 3.0, 1.0), Vec4::new(1.0, 2.0, 3.0, 1.0));
    /// ```
    pub const IDENTITY: Self = {
        let (o, z) = (T::ONE, T::ZERO);
        Self { m: [[o, z, z, z], [z, o, z, z], [z, z, o, z], [z, z, z, o]] }
    };

    /// The zero matrix.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat4::ZERO.to_cols_array(), [0.0; 16]);
    /// ```
    pub const ZERO: Self = Self { m: [[T::ZERO; 4]; 4] };

    /// From columns.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec4};
    /// let m = Mat4::from_cols(Vec4::new(1.0, 0.0, 0.0, 0.0), Vec4::new(0.0, 1.0, 0.0, 0.0),
    ///                         Vec4::new(0.0, 0.0, 1.0, 0.0), Vec4::new(0.0, 0.0, 0.0, 1.0));
    /// assert_eq!(m, Mat4::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_cols(c0: Vector4<T>, c1: Vector4<T>, c2: Vector4<T>, c3: Vector4<T>) -> Self {
        Self { m: [c0.to_array(), c1.to_array(), c2.to_array(), c3.to_array()] }
    }

    /// From rows, as the matrix is written on paper.
    ///
    /// ```
    /// let t = frames3d::Mat4::from_rows([
    ///     [1.0, 0.0, 0.0, 4.0],
    ///     [0.0, 1.0, 0.0, 5.0],
    ///     [0.0, 0.0, 1.0, 6.0],
    ///     [0.0, 0.0, 0.0, 1.0],
    /// ]);
    /// assert_eq!(t, frames3d::Mat4::from_translation(frames3d::Vec3::new(4.0, 5.0, 6.0)));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rows(r: [[T; 4]; 4]) -> Self {
        Self { m: r }.transpose()
    }

    /// The rows, as the matrix is written on paper.
    ///
    /// ```
    /// let m = frames3d::Mat4::from_cols_array(&core::array::from_fn(|i| i as f32));
    /// assert_eq!(m.to_rows()[0], [0.0, 4.0, 8.0, 12.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[T; 4]; 4] {
        self.transpose().m
    }

    /// From 16 numbers in column-major order (what `glLoadMatrixf` takes).
    ///
    /// ```
    /// let m = frames3d::Mat4::from_cols_array(&core::array::from_fn(|i| i as f32));
    /// assert_eq!(m[(1, 0)], 1.0);
    /// assert_eq!(m[(0, 1)], 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols_array(a: &[T; 16]) -> Self {
        let [a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15] = *a;
        Self { m: [[a0, a1, a2, a3], [a4, a5, a6, a7], [a8, a9, a10, a11], [a12, a13, a14, a15]] }
    }

    /// The 16 numbers in column-major order (what `glGetFloatv(GL_MODELVIEW_MATRIX)` returns).
    ///
    /// ```
    /// let a: [f32; 16] = core::array::from_fn(|i| i as f32);
    /// assert_eq!(frames3d::Mat4::from_cols_array(&a).to_cols_array(), a);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_cols_array(self) -> [T; 16] {
        let [[a0, a1, a2, a3], [a4, a5, a6, a7], [a8, a9, a10, a11], [a12, a13, a14, a15]] = self.m;
        [a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15]
    }

    /// From columns given as arrays (`[[T; 4]; 4]`, column-major).
    ///
    /// ```
    /// let m = frames3d::Mat4::from_cols_array_2d(&[[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [7.0, 8.0, 9.0, 1.0]]);
    /// assert_eq!(m[(0, 3)], 7.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_cols_array_2d(m: &[[T; 4]; 4]) -> Self {
        Self { m: *m }
    }

    /// The columns as arrays.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat4::IDENTITY.to_cols_array_2d()[3], [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_cols_array_2d(self) -> [[T; 4]; 4] {
        self.m
    }

    /// Column `j`.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec4};
    /// assert_eq!(Mat4::IDENTITY.col(3), Vec4::new(0.0, 0.0, 0.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn col(self, j: usize) -> Vector4<T> {
        Vector4::from_array(self.m[j])
    }

    /// Row `i`.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec4};
    /// assert_eq!(Mat4::IDENTITY.row(0), Vec4::new(1.0, 0.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn row(self, i: usize) -> Vector4<T> {
        Vector4::new(self.m[0][i], self.m[1][i], self.m[2][i], self.m[3][i])
    }

    /// The element at `(row, col)`, or `None` outside the matrix.
    ///
    /// ```
    /// assert_eq!(frames3d::Mat4::IDENTITY.get(3, 3), Some(1.0));
    /// assert_eq!(frames3d::Mat4::IDENTITY.get(4, 0), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn get(self, row: usize, col: usize) -> Option<T> {
        self.m.get(col).and_then(|c| c.get(row)).copied()
    }

    /// The translation matrix `T(d)` of the lecture.
    ///
    /// ```
    /// use frames3d::{Mat4, Point3, Vec3};
    /// let t = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
    /// assert_eq!(t.transform_point(Point3::ORIGIN), Point3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_translation<S>(d: Vector<T, S>) -> Self {
        let mut m = Self::IDENTITY;
        m.m[3] = [d.x, d.y, d.z, T::ONE];
        m
    }

    /// The scaling matrix `S(βx, βy, βz)` of the lecture.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// assert_eq!(Mat4::from_scale(Vec3::new(2.0, 3.0, 4.0)).determinant(), 24.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_scale<S>(b: Vector<T, S>) -> Self {
        Self::from_mat3(Matrix3::from_diagonal(b))
    }

    /// Rotation by `theta` radians about x (`Rx(θ)`).
    ///
    /// ```
    /// use frames3d::Mat4;
    /// assert_eq!(Mat4::from_rotation_x(0.5).transpose(), Mat4::from_rotation_x(-0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_x(theta: T) -> Self {
        Self::from_mat3(Matrix3::from_rotation_x(theta))
    }

    /// Rotation by `theta` radians about y (`Ry(θ)`).
    ///
    /// ```
    /// use frames3d::Mat4;
    /// assert_eq!(Mat4::from_rotation_y(0.5).transpose(), Mat4::from_rotation_y(-0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_y(theta: T) -> Self {
        Self::from_mat3(Matrix3::from_rotation_y(theta))
    }

    /// Rotation by `theta` radians about z (`Rz(θ)`).
    ///
    /// ```
    /// use frames3d::Mat4;
    /// assert_eq!(Mat4::from_rotation_z(0.5).transpose(), Mat4::from_rotation_z(-0.5));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_z(theta: T) -> Self {
        Self::from_mat3(Matrix3::from_rotation_z(theta))
    }

    /// The linear map `a` as a 4×4 matrix (no translation).
    ///
    /// ```
    /// use frames3d::{Mat3, Mat4};
    /// assert_eq!(Mat4::from_mat3(Mat3::IDENTITY), Mat4::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_mat3(a: Matrix3<T>) -> Self {
        Self::from_mat3_translation(a, Vector::<T>::new(T::ZERO, T::ZERO, T::ZERO))
    }

    /// The affine map `p ↦ a p + d`: the lecture's 3×3 matrix plus a shift.
    ///
    /// ```
    /// use frames3d::{Mat3, Mat4, Point3, Vec3};
    /// let m = Mat4::from_mat3_translation(Mat3::from_diagonal(Vec3::splat(2.0)), Vec3::X);
    /// assert_eq!(m.transform_point(Point3::new(1.0, 1.0, 1.0)), Point3::new(3.0, 2.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_mat3_translation<S>(a: Matrix3<T>, d: Vector<T, S>) -> Self {
        let [c0, c1, c2] = a.m;
        let z = T::ZERO;
        Self {
            m: [
                [c0[0], c0[1], c0[2], z],
                [c1[0], c1[1], c1[2], z],
                [c2[0], c2[1], c2[2], z],
                [d.x, d.y, d.z, T::ONE],
            ],
        }
    }

    /// The model matrix `T(translation) · R(rotation) · S(scale)`: scale first, then rotate,
    /// then translate. The columns of `R` are scaled directly, so this is the product of the
    /// three matrices without the multiplications by their zeros (the same values, up to the
    /// sign of zero terms). `rotation` must be a unit quaternion, as for
    /// [`Quaternion::to_mat3`](crate::Quaternion::to_mat3).
    ///
    /// ```
    /// use frames3d::{Mat4, Point3, Quat, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let q = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
    /// let m = Mat4::from_scale_rotation_translation(Vec3::splat(2.0), q, Vec3::new(0.0, 0.0, 5.0));
    /// // (1, 0, 0) → scaled (2, 0, 0) → rotated (0, 2, 0) → moved (0, 2, 5)
    /// assert_abs_diff_eq!(m.transform_point(Point3::new(1.0, 0.0, 0.0)), Point3::new(0.0, 2.0, 5.0), epsilon = 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_scale_rotation_translation<S>(
        scale: Vector<T, S>,
        rotation: crate::Quaternion<T>,
        translation: Vector<T, S>,
    ) -> Self {
        let [c0, c1, c2] = rotation.to_mat3().m;
        let z = T::ZERO;
        let (sx, sy, sz) = (scale.x, scale.y, scale.z);
        Self {
            m: [
                [c0[0] * sx, c0[1] * sx, c0[2] * sx, z],
                [c1[0] * sy, c1[1] * sy, c1[2] * sy, z],
                [c2[0] * sz, c2[1] * sz, c2[2] * sz, z],
                [translation.x, translation.y, translation.z, T::ONE],
            ],
        }
    }

    /// The upper-left 3×3 block: the linear part of an affine map.
    ///
    /// ```
    /// use frames3d::{Mat3, Mat4, Vec3};
    /// assert_eq!(Mat4::from_translation(Vec3::X).to_mat3(), Mat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_mat3(self) -> Matrix3<T> {
        let m = self.m;
        Matrix3 { m: [[m[0][0], m[0][1], m[0][2]], [m[1][0], m[1][1], m[1][2]], [m[2][0], m[2][1], m[2][2]]] }
    }

    /// The translation column `(m03, m13, m23)`.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// assert_eq!(Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)).translation_part(), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn translation_part(self) -> Vector<T> {
        Vector::new(self.m[3][0], self.m[3][1], self.m[3][2])
    }

    /// True if the last row is exactly `(0, 0, 0, 1)`: the matrix is an affine map.
    ///
    /// ```
    /// use frames3d::Mat4;
    /// assert!(Mat4::from_rotation_x(1.0).is_affine());
    /// assert!(!Mat4::try_perspective(1.0, 1.0, 0.1, 10.0).unwrap().is_affine());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_affine(self) -> bool {
        let m = self.m;
        m[0][3] == T::ZERO && m[1][3] == T::ZERO && m[2][3] == T::ZERO && m[3][3] == T::ONE
    }

    /// The same matrix with its last row written as `(+0, +0, +0, 1)`: for an affine matrix
    /// (whose last row may hold a −0, which [`is_affine`](Self::is_affine) accepts) the
    /// same map, with the bits the affine kernels rely on (they carry the last row through
    /// a product, so a −0 there could come out as −0 where the scalar code writes +0).
    #[inline]
    pub(crate) fn with_exact_last_row(mut self) -> Self {
        for c in &mut self.m[..3] {
            c[3] = T::ZERO;
        }
        self.m[3][3] = T::ONE;
        self
    }

    /// The matrix as an affine map's storage: [`with_exact_last_row`](Self::with_exact_last_row)
    /// if [`is_affine`](Self::is_affine), else [`Error::NotAffine`]. Every constructor that
    /// stores a caller's affine matrix goes through here (or has proven the row otherwise).
    #[inline]
    pub(crate) fn try_exact_affine(self) -> Result<Self, Error> {
        if self.is_affine() { Ok(self.with_exact_last_row()) } else { Err(Error::NotAffine) }
    }

    /// The transpose.
    ///
    /// ```
    /// let m = frames3d::Mat4::from_cols_array(&core::array::from_fn(|i| i as f32));
    /// assert_eq!(m.transpose()[(1, 0)], m[(0, 1)]);
    /// ```
    #[inline]
    #[must_use]
    pub fn transpose(self) -> Self {
        Self { m: T::mat4_transpose(&self.m) }
    }

    /// The determinant.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// assert_eq!(Mat4::from_scale(Vec3::new(2.0, 2.0, 2.0)).determinant(), 8.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn determinant(self) -> T {
        T::mat4_determinant(&self.m)
    }

    /// The inverse, or [`Error::Singular`].
    ///
    /// Computed by cofactors (Laplace expansion in 2×2 minors) in the common case, by pivoted
    /// elimination otherwise, with the guarantee and the errors of [`Matrix3::try_inverse`]:
    /// for a condition number `κ` below `1/(512·ε)` and a representable inverse, `Ok` within
    /// `16·κ·ε` of the exact inverse (relative, Frobenius norm) at every scale; `Singular`
    /// when the equilibrated matrix has `‖B‖₁‖B⁻¹‖₁ ≥ 1/(128·ε)` (so an affine matrix
    /// `[10¹⁵ I, d; 0 1]` inverts) and the matrix as given does too; `NonFinite`; `Overflow`.
    ///
    /// For affine maps whose factors are known, [`Affine`](crate::Affine) carries an exact
    /// inverse instead.
    ///
    /// ```
    /// use frames3d::{Error, Mat4, Vec3};
    /// let t = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
    /// assert_eq!(t.try_inverse(), Ok(Mat4::from_translation(Vec3::new(-1.0, -2.0, -3.0))));
    /// assert_eq!(Mat4::ZERO.try_inverse(), Err(Error::Singular));
    /// ```
    #[inline(always)]
    pub fn try_inverse(self) -> Result<Self, Error> {
        T::mat4_inverse(self.m).map(|m| Self { m })
    }

    /// [`transform_point`](Self::transform_point) for a slice of points `[x, y, z]` into `dst`
    /// (the last row is ignored, as there); returns how many were written, the shorter of the
    /// two lengths. The same batch kernel as
    /// [`Affine::transform_points`](crate::Affine::transform_points), and the same bits as
    /// point by point.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// let m = Mat4::from_translation(Vec3::new(0.0, 0.0, 1.0));
    /// let mut out = [[0.0; 3]; 2];
    /// assert_eq!(m.transform_points(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], &mut out), 2);
    /// assert_eq!(out, [[1.0, 0.0, 1.0], [0.0, 1.0, 1.0]]);
    /// ```
    #[inline]
    pub fn transform_points(&self, src: &[[T; 3]], dst: &mut [[T; 3]]) -> usize {
        let n = src.len().min(dst.len());
        T::mat4_affine_points(&self.m, &src[..n], &mut dst[..n]);
        n
    }

    /// The inverse of an affine matrix `[A d; 0 1]`, which is `[A⁻¹ −A⁻¹d; 0 1]`: a 3×3 inverse
    /// and a product, cheaper than the general [`try_inverse`](Self::try_inverse).
    ///
    /// Errors: [`Error::NonFinite`] for infinite or NaN elements, [`Error::NotAffine`] unless
    /// the last row is exactly `(0, 0, 0, 1)`, [`Error::Singular`] when `A` is singular by the
    /// test of [`Matrix3::try_inverse`], [`Error::Overflow`] when the inverse is not
    /// representable. Right at every scale, as that inverse: `A⁻¹` as there (with its bound),
    /// and `−A⁻¹d` with
    /// `d` scaled to its largest component first, so it overflows only where the result does.
    ///
    /// ```
    /// use frames3d::{Error, Mat4, Vec3};
    /// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0));
    /// let inv = m.try_inverse_affine().unwrap();
    /// assert_eq!(inv * m, Mat4::IDENTITY);
    /// assert_eq!(Mat4::try_perspective(1.0, 1.0, 0.1, 10.0).unwrap().try_inverse_affine(), Err(Error::NotAffine));
    /// ```
    #[inline]
    pub fn try_inverse_affine(self) -> Result<Self, Error> {
        T::mat4_affine_inverse(self.m).map(|c| Self { m: c.0 })
    }

    /// `M p` for a point, assuming `M` is affine (the last row is ignored).
    ///
    /// ```
    /// use frames3d::{Mat4, Point3, Vec3};
    /// let m = Mat4::from_translation(Vec3::X);
    /// assert_eq!(m.transform_point(Point3::ORIGIN), Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_point<S>(self, p: Point<T, S>) -> Point<T, S> {
        Point::from_array(T::mat4_affine_point(&self.m, p.to_array()))
    }

    /// `M v` for a vector (w = 0): translation does not apply.
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// assert_eq!(Mat4::from_translation(Vec3::X).transform_vector(Vec3::Y), Vec3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_vector<S>(self, v: Vector<T, S>) -> Vector<T, S> {
        Vector::from_array(T::mat4_linear(&self.m, v.to_array()))
    }

    /// `M p` followed by the division by w: the projected point.
    ///
    /// A result with `w = 0` is [`Error::PointAtInfinity`]; one beyond the range of `T` (the
    /// product `M p` included) [`Error::Overflow`]; non-finite input [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Mat4, Point3};
    /// use approx::assert_abs_diff_eq;
    /// let p = Mat4::try_perspective(std::f32::consts::FRAC_PI_2, 1.0, 1.0, 10.0).unwrap();
    /// let ndc = p.try_project_point(Point3::new(0.0, 0.0, -1.0)).unwrap();
    /// assert_abs_diff_eq!(ndc.z, -1.0, epsilon = 1e-6); // the near plane maps to -1
    /// ```
    #[inline]
    pub fn try_project_point<S>(self, p: Point<T, S>) -> Result<Point<T, S>, Error> {
        match Point::try_from_homogeneous(self * p.to_homogeneous()) {
            // A product that overflowed, from finite input.
            Err(Error::NonFinite) if self.is_finite() && p.is_finite() => Err(Error::Overflow),
            r => r,
        }
    }

    /// True if no element is infinite or NaN.
    ///
    /// ```
    /// assert!(frames3d::Mat4::IDENTITY.is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.m.iter().flatten().all(|v| v.is_finite())
    }

    /// Converted to another precision.
    ///
    /// ```
    /// assert_eq!(frames3d::DMat4::IDENTITY.cast::<f32>(), frames3d::Mat4::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(self) -> Matrix4<U> {
        Matrix4 { m: self.m.map(|c| c.map(|v| U::from_f64(v.to_f64()))) }
    }
}

crate::square::impl_square_common!(Matrix4, "Mat4", 4, to_mat4, "Mat4::ZERO");

impl<T: Real> Default for Matrix4<T> {
    /// The identity.
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Index<(usize, usize)> for Matrix4<T> {
    type Output = T;
    /// The element at `(row, col)`, as the matrix is written on paper.
    ///
    /// # Panics
    /// If `row` or `col` is greater than 3; [`get`](Matrix4::get) does not panic.
    #[inline]
    fn index(&self, (row, col): (usize, usize)) -> &T {
        &self.m[col][row]
    }
}

impl<T: Real> Mul for Matrix4<T> {
    type Output = Self;
    /// Matrix product: `(A * B) v = A (B v)`.
    #[inline]
    fn mul(self, b: Self) -> Self {
        Self { m: T::mat4_mul(&self.m, &b.m) }
    }
}

impl<T: Real> Mul<Vector4<T>> for Matrix4<T> {
    type Output = Vector4<T>;
    #[inline]
    fn mul(self, v: Vector4<T>) -> Vector4<T> {
        Vector4::from_array(T::mat4_mul_vec4(&self.m, v.to_array()))
    }
}

impl<T: Real, S> Mul<Point<T, S>> for Matrix4<T> {
    type Output = Point<T, S>;
    /// `M p` for a point (`w = 1`), assuming `M` is affine: the last row is ignored, as
    /// [`transform_point`](Matrix4::transform_point) (glam's `transform_point3`); for a
    /// projection use [`try_project_point`](Matrix4::try_project_point). The space is kept.
    ///
    /// ```
    /// use frames3d::{Mat4, Point3, Vec3};
    /// assert_eq!(Mat4::from_translation(Vec3::X) * Point3::ORIGIN, Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    fn mul(self, p: Point<T, S>) -> Point<T, S> {
        self.transform_point(p)
    }
}

impl<T: Real, S> Mul<Vector<T, S>> for Matrix4<T> {
    type Output = Vector<T, S>;
    /// `M v` for a vector (`w = 0`): translation does not apply, as
    /// [`transform_vector`](Matrix4::transform_vector) (glam's `transform_vector3`).
    ///
    /// ```
    /// use frames3d::{Mat4, Vec3};
    /// assert_eq!(Mat4::from_translation(Vec3::X) * Vec3::Y, Vec3::Y);
    /// ```
    #[inline]
    fn mul(self, v: Vector<T, S>) -> Vector<T, S> {
        self.transform_vector(v)
    }
}

impl<T: Real> Mul<T> for Matrix4<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self { m: self.m.map(|c| c.map(|v| v * s)) }
    }
}

impl<T: Real> Add for Matrix4<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { m: core::array::from_fn(|j| core::array::from_fn(|i| self.m[j][i] + o.m[j][i])) }
    }
}

impl<T: Real> Sub for Matrix4<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { m: core::array::from_fn(|j| core::array::from_fn(|i| self.m[j][i] - o.m[j][i])) }
    }
}

impl<T: Real> Neg for Matrix4<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        self * -T::ONE
    }
}

impl<T: Real> From<[[T; 4]; 4]> for Matrix4<T> {
    /// From columns (column-major, like `m`).
    #[inline]
    fn from(m: [[T; 4]; 4]) -> Self {
        Self { m }
    }
}

impl<T: Real> From<Matrix4<T>> for [[T; 4]; 4] {
    /// The columns.
    #[inline]
    fn from(m: Matrix4<T>) -> Self {
        m.m
    }
}

impl<T: Real> From<[T; 16]> for Matrix4<T> {
    /// From 16 numbers in column-major order.
    #[inline]
    fn from(a: [T; 16]) -> Self {
        Self::from_cols_array(&a)
    }
}

impl<T: Real> From<Matrix4<T>> for [T; 16] {
    /// The 16 numbers in column-major order.
    #[inline]
    fn from(m: Matrix4<T>) -> Self {
        m.to_cols_array()
    }
}

impl<T: Real> core::fmt::Display for Matrix4<T> {
    /// Row by row, as in the lecture; `{:.3}` sets the digits.
    ///
    /// ```
    /// let t = frames3d::Mat4::from_translation(frames3d::Vec3::new(4.0, 5.0, 6.0));
    /// assert_eq!(format!("{t:.1}"), "(1.0  0.0  0.0  4.0)\n(0.0  1.0  0.0  5.0)\n(0.0  0.0  1.0  6.0)\n(0.0  0.0  0.0  1.0)");
    /// ```
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write_rows(f, self.to_rows())
    }
}
