//! Points: positions, `(x, y, z, 1)` in homogeneous coordinates.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Sub, SubAssign};

use crate::space::impl_phantom_traits;
use crate::xyz::impl_xyz_common;
use crate::{Error, Real, Untyped, Vector, Vector4};

/// A point in 3-D: a position, living in the space `S`.
///
/// The algebra is the affine one of the lecture: `point − point = vector`,
/// `point ± vector = point`, and `point + point` does not compile. Weighted sums of points are
/// meaningful only when the weights sum to 1; they are the explicit operations
/// [`lerp`](Self::lerp), [`midpoint`](Self::midpoint), [`try_barycentric`](Self::try_barycentric) and
/// [`try_affine_combination`](Self::try_affine_combination).
///
/// Use the aliases [`Point3`](crate::Point3) (`f32`) and [`DPoint3`](crate::DPoint3) (`f64`) for the
/// untyped space, or name the spaces: `Point3<S>` here, `typed::DPoint3<S>` for `f64`.
///
/// ```
/// use frames3d::{Point3, Vec3};
/// let p = Point3::new(1.0, 1.0, 1.0);
/// let q = p + Vec3::new(1.0, 0.0, 0.0);
/// assert_eq!(q - p, Vec3::X);
/// ```
///
/// ```compile_fail
/// let p = frames3d::Point3::new(1.0, 1.0, 1.0);
/// let _ = p + p; // a sum of points means nothing
/// ```
#[repr(C)]
pub struct Point3<S = Untyped, T = f32> {
    /// x coordinate.
    pub x: T,
    /// y coordinate.
    pub y: T,
    /// z coordinate.
    pub z: T,
    space: PhantomData<fn() -> S>,
}

/// The precision-generic name of [`Point3`](crate::typed::Point3) (`Point<T, S>` for
/// `Point3<S, T>`), for code generic over `f32` and `f64`.
pub type Point<T, S = Untyped> = Point3<S, T>;

impl_phantom_traits!(Point<T, S> { x, y, z });
impl_xyz_common!(Point, "Point3", "point");

impl<T: Real, S> Point<T, S> {
    /// A slice of points as `[x, y, z]` arrays, without copying (a point is three `T`s and a
    /// zero-sized space marker, `#[repr(C)]`).
    ///
    /// ```
    /// use frames3d::Point3;
    /// let pts = [Point3::new(1.0, 2.0, 3.0), Point3::new(4.0, 5.0, 6.0)];
    /// assert_eq!(Point3::as_arrays(&pts), [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    /// ```
    #[inline]
    #[must_use]
    pub fn as_arrays(points: &[Self]) -> &[[T; 3]] {
        const { assert!(size_of::<Self>() == size_of::<[T; 3]>() && align_of::<Self>() == align_of::<[T; 3]>()) };
        // SAFETY: the same size and alignment (checked above), and the same field layout:
        // `#[repr(C)]` x, y, z of `T`, then a zero-sized marker.
        unsafe { core::slice::from_raw_parts(points.as_ptr().cast(), points.len()) }
    }

    /// A mutable slice of points as `[x, y, z]` arrays, without copying; see
    /// [`as_arrays`](Self::as_arrays).
    ///
    /// ```
    /// use frames3d::{Point3, Transform, Vec3};
    /// let mut pts = [Point3::ORIGIN];
    /// Transform::translation(Vec3::X).transform_points_in_place(Point3::as_arrays_mut(&mut pts));
    /// assert_eq!(pts, [Point3::new(1.0, 0.0, 0.0)]);
    /// ```
    #[inline]
    #[must_use]
    pub fn as_arrays_mut(points: &mut [Self]) -> &mut [[T; 3]] {
        const { assert!(size_of::<Self>() == size_of::<[T; 3]>() && align_of::<Self>() == align_of::<[T; 3]>()) };
        // SAFETY: as in `as_arrays`; any `[T; 3]` written is a valid point.
        unsafe { core::slice::from_raw_parts_mut(points.as_mut_ptr().cast(), points.len()) }
    }

    /// The origin (0, 0, 0) (of the space `S`).
    ///
    /// ```
    /// assert_eq!(frames3d::Point3::ORIGIN.to_array(), [0.0; 3]);
    /// enum World {}
    /// assert_eq!(frames3d::typed::Point3::<World>::ORIGIN.to_array(), [0.0; 3]);
    /// ```
    pub const ORIGIN: Self = Self::new(T::ZERO, T::ZERO, T::ZERO);

    /// The vector from the origin to this point: its coordinates, as a vector.
    ///
    /// ```
    /// use frames3d::{Point3, Vec3};
    /// assert_eq!(Point3::new(1.0, 2.0, 3.0).to_vector(), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_vector(self) -> Vector<T, S> {
        Vector::new(self.x, self.y, self.z)
    }

    /// The point `origin + v`.
    ///
    /// ```
    /// use frames3d::{Point3, Vec3};
    /// assert_eq!(Point3::from_vector(Vec3::X), Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_vector(v: Vector<T, S>) -> Self {
        Self::new(v.x, v.y, v.z)
    }

    /// The point `(1 − α)·self + α·o` on the line through both (the lecture's `P(α)`).
    ///
    /// ```
    /// use frames3d::Point3;
    /// let p0 = Point3::new(0.0, 0.0, 0.0);
    /// let p1 = Point3::new(4.0, 0.0, 0.0);
    /// assert_eq!(p0.lerp(p1, 0.25), Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, alpha: T) -> Self {
        // Each coordinate as (1 − α)·a + α·b, so α = 0 and α = 1 give the end points exactly.
        let l = |a: T, b: T| (T::ONE - alpha) * a + alpha * b;
        Self::new(l(self.x, o.x), l(self.y, o.y), l(self.z, o.z))
    }

    /// The midpoint of the segment from `self` to `o`.
    ///
    /// ```
    /// use frames3d::Point3;
    /// assert_eq!(Point3::new(0.0, 2.0, 4.0).midpoint(Point3::new(2.0, 2.0, 0.0)), Point3::new(1.0, 2.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn midpoint(self, o: Self) -> Self {
        self.lerp(o, T::HALF)
    }

    /// The point `u·a + v·b + w·c` of barycentric coordinates `(u, v, w)` in triangle `a b c`.
    ///
    /// The weights must sum to 1 (within a few ulps); otherwise the sum is not a point.
    ///
    /// ```
    /// use frames3d::{Error, Point3};
    /// let (a, b, c) = (Point3::new(0.0, 0.0, 0.0), Point3::new(3.0, 0.0, 0.0), Point3::new(0.0, 3.0, 0.0));
    /// assert_eq!(Point3::try_barycentric(a, b, c, [1.0 / 3.0; 3]).unwrap(), Point3::new(1.0, 1.0, 0.0));
    /// assert_eq!(Point3::try_barycentric(a, b, c, [1.0, 1.0, 1.0]), Err(Error::WeightsNotAffine));
    /// ```
    #[inline]
    pub fn try_barycentric(a: Self, b: Self, c: Self, weights: [T; 3]) -> Result<Self, Error> {
        Self::try_affine_combination(&[(weights[0], a), (weights[1], b), (weights[2], c)])
    }

    /// The affine combination `Σ wᵢ·pᵢ` of points whose weights sum to 1.
    ///
    /// Computed as `p₀ + Σ wᵢ·(pᵢ − p₀)`, which is exact in the weights' sum and stays in the
    /// affine algebra. An empty list, non-finite input or weights that do not sum to 1 (within
    /// `4·n·ε`) are errors.
    ///
    /// ```
    /// use frames3d::Point3;
    /// let pts = [(0.5, Point3::new(0.0, 0.0, 0.0)), (0.25, Point3::new(4.0, 0.0, 0.0)), (0.25, Point3::new(0.0, 4.0, 0.0))];
    /// assert_eq!(Point3::try_affine_combination(&pts).unwrap(), Point3::new(1.0, 1.0, 0.0));
    /// ```
    pub fn try_affine_combination(points: &[(T, Self)]) -> Result<Self, Error> {
        let Some(&(_, p0)) = points.first() else {
            return Err(Error::WeightsNotAffine);
        };
        let mut sum = T::ZERO;
        let mut offset = Vector::<T, S>::default();
        for &(w, p) in points {
            if !w.is_finite() || !p.is_finite() {
                return Err(Error::NonFinite);
            }
            sum += w;
            offset += (p - p0) * w;
        }
        let n = T::from_f64(points.len() as f64);
        if (sum - T::ONE).abs() > T::from_f64(4.0) * n * T::EPSILON {
            return Err(Error::WeightsNotAffine);
        }
        let p = p0 + offset;
        if p.is_finite() {
            return Ok(p);
        }
        Self::affine_combination_scaled(points)
    }

    /// [`try_affine_combination`](Self::try_affine_combination) where the differences `pᵢ − p₀`
    /// overflowed (points near the ends of the range): the same sum on the points scaled by a
    /// power of two so that the largest coordinate is below 1, then scaled back; an answer
    /// beyond the range of `T` is [`Error::Overflow`].
    #[cold]
    #[inline(never)]
    fn affine_combination_scaled(points: &[(T, Self)]) -> Result<Self, Error> {
        use crate::kernels::scalar::{exponent, times_pow2};
        let max = points.iter().fold(T::ZERO, |m, (_, p)| m.max(p.to_vector().max_abs()));
        // 2^−k with 2^k above the largest coordinate (non-zero: the plain sum overflowed).
        let k = exponent(max) + 1;
        let scale =
            |v: Vector<T, S>, e: i32| Vector::new(times_pow2(v.x, e), times_pow2(v.y, e), times_pow2(v.z, e));
        let p0 = scale(points[0].1.to_vector(), -k);
        let mut offset = Vector::<T, S>::default();
        for &(w, p) in points {
            offset += (scale(p.to_vector(), -k) - p0) * w;
        }
        let p = Self::from_vector(scale(p0 + offset, k));
        if p.is_finite() { Ok(p) } else { Err(Error::Overflow) }
    }

    /// Euclidean distance to `o`.
    ///
    /// ```
    /// use frames3d::Point3;
    /// assert_eq!(Point3::new(1.0, 1.0, 1.0).distance(Point3::new(1.0, 4.0, 5.0)), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> T {
        (self - o).length()
    }

    /// Homogeneous coordinates `(x, y, z, 1)`.
    ///
    /// ```
    /// assert_eq!(frames3d::Point3::new(1.0, 2.0, 3.0).to_homogeneous().to_array(), [1.0, 2.0, 3.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_homogeneous(self) -> Vector4<T> {
        Vector4::new(self.x, self.y, self.z, T::ONE)
    }

    /// The point of homogeneous coordinates `(x, y, z, w)`: `(x/w, y/w, z/w)`.
    ///
    /// `w = 0` is a direction, not a point, and is [`Error::PointAtInfinity`]; a point too far
    /// for `T` (a tiny `w`) is [`Error::Overflow`]; non-finite coordinates [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Error, Point3, Vec4};
    /// assert_eq!(Point3::try_from_homogeneous(Vec4::new(2.0, 4.0, 6.0, 2.0)), Ok(Point3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(Point3::try_from_homogeneous(Vec4::new(1.0, 0.0, 0.0, 0.0)), Err(Error::PointAtInfinity));
    /// ```
    #[inline]
    pub fn try_from_homogeneous(h: Vector4<T>) -> Result<Self, Error> {
        if h.w == T::ZERO {
            return Err(Error::PointAtInfinity);
        }
        let p =
            if h.w == T::ONE { Self::new(h.x, h.y, h.z) } else { Self::new(h.x / h.w, h.y / h.w, h.z / h.w) };
        if p.is_finite() {
            Ok(p)
        } else if h.is_finite() {
            // A finite (x, y, z, w) whose point is beyond the range of `T`.
            Err(Error::Overflow)
        } else {
            Err(Error::NonFinite)
        }
    }
}

impl<T: Real, S> Sub for Point<T, S> {
    type Output = Vector<T, S>;
    /// `point − point = vector`.
    #[inline]
    fn sub(self, o: Self) -> Vector<T, S> {
        Vector::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real, S> Add<Vector<T, S>> for Point<T, S> {
    type Output = Self;
    /// `point + vector = point`.
    #[inline]
    fn add(self, v: Vector<T, S>) -> Self {
        Self::new(self.x + v.x, self.y + v.y, self.z + v.z)
    }
}

impl<T: Real, S> Sub<Vector<T, S>> for Point<T, S> {
    type Output = Self;
    /// `point − vector = point`.
    #[inline]
    fn sub(self, v: Vector<T, S>) -> Self {
        Self::new(self.x - v.x, self.y - v.y, self.z - v.z)
    }
}

impl<T: Real, S> AddAssign<Vector<T, S>> for Point<T, S> {
    #[inline]
    fn add_assign(&mut self, v: Vector<T, S>) {
        *self = *self + v;
    }
}

impl<T: Real, S> SubAssign<Vector<T, S>> for Point<T, S> {
    #[inline]
    fn sub_assign(&mut self, v: Vector<T, S>) {
        *self = *self - v;
    }
}
