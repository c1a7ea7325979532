//! Applying an affine map: what `Transform` and `Affine3A` share, from the forward matrix `m`
//! each holds.

/// The methods that apply an affine type `$ty<Src, Dst, T>` with a field `m: Matrix4<T>` (its
/// map, last row `(0, 0, 0, 1)`) to points, vectors and batches of points, and `then`.
/// `$alias` is its `f32` name at the crate root, for the examples. (The `Mul` impls stay
/// beside each type: generated here, the compiler's errors for mismatched spaces would point
/// into this macro.)
macro_rules! impl_apply {
    ($ty:ident, $alias:literal) => {
        impl<Src, Dst, T: Real> $ty<Src, Dst, T> {
            /// `self` followed by `next`: the same as `next * self`.
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Point3, Vec3};")]
            #[doc = concat!("let t = ", $alias, "::translation(Vec3::X).then(", $alias, "::translation(Vec3::Y));")]
            /// assert_eq!(t * Point3::ORIGIN, Point3::new(1.0, 1.0, 0.0));
            /// ```
            #[inline]
            #[must_use]
            pub fn then<D2>(&self, next: $ty<Dst, D2, T>) -> $ty<Src, D2, T> {
                next * *self
            }

            /// Applies the map to a point (`w = 1`).
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Point3, Vec3};")]
            #[doc = concat!("let t = ", $alias, "::translation(Vec3::X);")]
            /// assert_eq!(t.transform_point(Point3::ORIGIN), Point3::new(1.0, 0.0, 0.0));
            /// ```
            #[inline]
            #[must_use]
            pub fn transform_point(&self, p: Point<T, Src>) -> Point<T, Dst> {
                self.m.transform_point(p).with_space()
            }

            /// Applies the map to a vector (`w = 0`: the translation does not apply).
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Vec3};")]
            #[doc = concat!("assert_eq!(", $alias, "::translation(Vec3::X).transform_vector(Vec3::Y), Vec3::Y);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn transform_vector(&self, v: Vector<T, Src>) -> Vector<T, Dst> {
                self.m.transform_vector(v).with_space()
            }

            /// Maps a slice of points given as `[x, y, z]` into `dst`, and returns how many
            /// were written (the shorter of the two lengths).
            ///
            /// The batch path, with the arithmetic of [`transform_point`](Self::transform_point)
            /// (so the same bits) and no allocation. For `f32` on x86-64 it runs eight points
            /// at a time with AVX2 or AVX when the CPU has them (detected at run time) and four
            /// with SSE2 otherwise; no FMA, which would round differently. With the `rayon`
            /// feature, `Transform::par_transform_points` splits it across threads.
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Vec3};")]
            #[doc = concat!("let t = ", $alias, "::translation(Vec3::new(1.0, 2.0, 3.0));")]
            /// let src = [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]];
            /// let mut dst = [[0.0; 3]; 2];
            /// assert_eq!(t.transform_points(&src, &mut dst), 2);
            /// assert_eq!(dst, [[1.0, 2.0, 3.0], [2.0, 3.0, 4.0]]);
            /// ```
            #[inline]
            pub fn transform_points(&self, src: &[[T; 3]], dst: &mut [[T; 3]]) -> usize {
                self.m.transform_points(src, dst)
            }

            /// Maps a slice of points into `dst`, as [`transform_points`](Self::transform_points)
            /// does for `[x, y, z]` arrays (the same kernel and bits), and returns how many were
            /// written. The spaces are checked: `src` in `Src`, `dst` in `Dst`.
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Point3, Vec3};")]
            #[doc = concat!("let t = ", $alias, "::translation(Vec3::new(1.0, 2.0, 3.0));")]
            /// let src = [Point3::ORIGIN, Point3::new(1.0, 1.0, 1.0)];
            /// let mut dst = [Point3::ORIGIN; 2];
            /// assert_eq!(t.transform_point_slice(&src, &mut dst), 2);
            /// assert_eq!(dst, [Point3::new(1.0, 2.0, 3.0), Point3::new(2.0, 3.0, 4.0)]);
            /// ```
            #[inline]
            pub fn transform_point_slice(&self, src: &[Point<T, Src>], dst: &mut [Point<T, Dst>]) -> usize {
                self.transform_points(Point::as_arrays(src), Point::as_arrays_mut(dst))
            }

            /// Maps points given as `[x, y, z]` in place; see
            /// [`transform_points`](Self::transform_points).
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Vec3};")]
            /// let mut pts = [[1.0, 0.0, 0.0]];
            #[doc = concat!($alias, "::translation(Vec3::Y).transform_points_in_place(&mut pts);")]
            /// assert_eq!(pts, [[1.0, 1.0, 0.0]]);
            /// ```
            #[inline]
            pub fn transform_points_in_place(&self, points: &mut [[T; 3]]) {
                T::mat4_affine_points_in_place(&self.m.m, points);
            }
        }
    };
}
pub(crate) use impl_apply;
