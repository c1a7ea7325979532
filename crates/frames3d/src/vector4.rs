//! Homogeneous coordinates `(x, y, z, w)`.

use core::ops::{Add, Index, Mul, Neg, Sub};

use crate::Real;

/// Homogeneous coordinates `(x, y, z, w)`: `w = 1` for a point, `w = 0` for a vector.
///
/// This is the raw 4-vector that [`Matrix4`](crate::Matrix4) multiplies, and what a projection
/// produces (clip coordinates). Use the aliases [`Vec4`] (`f32`) and [`DVec4`] (`f64`).
///
/// ```
/// use frames3d::{Mat4, Point3, Vec3, Vec4};
/// let t = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
/// // A point moves, a vector does not.
/// assert_eq!(t * Point3::ORIGIN.to_homogeneous(), Vec4::new(1.0, 2.0, 3.0, 1.0));
/// assert_eq!(t * Vec3::X.to_homogeneous(), Vec4::new(1.0, 0.0, 0.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
// Aligned to 16 bytes, as glam's SSE2 and NEON types: the value then moves as whole
// vectors, and the kernels' loads never straddle a cache line.
#[repr(C, align(16))]
pub struct Vector4<T> {
    /// x coordinate.
    pub x: T,
    /// y coordinate.
    pub y: T,
    /// z coordinate.
    pub z: T,
    /// w coordinate: 1 for points, 0 for vectors.
    pub w: T,
}

/// `f32` homogeneous coordinates; see [`Vector4`].
///
/// ```
/// assert_eq!(frames3d::Vec4::new(1.0, 2.0, 3.0, 1.0).w, 1.0);
/// ```
pub type Vec4 = Vector4<f32>;

/// `f64` homogeneous coordinates; see [`Vector4`].
///
/// ```
/// assert_eq!(frames3d::DVec4::new(1.0, 2.0, 3.0, 0.0).w, 0.0);
/// ```
pub type DVec4 = Vector4<f64>;

impl<T: Real> Vector4<T> {
    /// From its four coordinates.
    ///
    /// ```
    /// let h = frames3d::Vec4::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(h.to_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }

    /// From an array `[x, y, z, w]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec4::from_array([1.0, 2.0, 3.0, 4.0]).z, 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [T; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// As an array `[x, y, z, w]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec4::new(1.0, 2.0, 3.0, 4.0).to_array(), [1.0, 2.0, 3.0, 4.0]);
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

    /// Dot product.
    ///
    /// ```
    /// use frames3d::Vec4;
    /// assert_eq!(Vec4::new(1.0, 2.0, 3.0, 4.0).dot(Vec4::new(1.0, 1.0, 1.0, 1.0)), 10.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }

    /// True if no coordinate is infinite or NaN.
    ///
    /// ```
    /// assert!(!frames3d::Vec4::new(0.0, 0.0, f32::INFINITY, 1.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    /// Converted to another precision.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec4::new(0.5, 1.0, 2.0, 1.0).cast::<f64>(), frames3d::DVec4::new(0.5, 1.0, 2.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn cast<U: Real>(self) -> Vector4<U> {
        let c = |v: T| U::from_f64(v.to_f64());
        Vector4::new(c(self.x), c(self.y), c(self.z), c(self.w))
    }
}

impl<T: Real> Index<usize> for Vector4<T> {
    type Output = T;
    /// Coordinate `i` (0 = x … 3 = w).
    ///
    /// # Panics
    /// If `i > 3`.
    #[inline]
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            3 => &self.w,
            _ => panic!("homogeneous index {i} out of range 0..4"),
        }
    }
}

impl<T: Real> Add for Vector4<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z, self.w + o.w)
    }
}

impl<T: Real> Sub for Vector4<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z, self.w - o.w)
    }
}

impl<T: Real> Neg for Vector4<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, -self.w)
    }
}

impl<T: Real> Mul<T> for Vector4<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s, self.w * s)
    }
}

impl<T: Real> From<[T; 4]> for Vector4<T> {
    #[inline]
    fn from(a: [T; 4]) -> Self {
        Self::from_array(a)
    }
}

impl<T: Real> From<Vector4<T>> for [T; 4] {
    #[inline]
    fn from(v: Vector4<T>) -> Self {
        v.to_array()
    }
}
