//! What the 3×3 and 4×4 matrices share beyond their arithmetic: the total inverse, the matrix
//! of a quaternion, element access to change one, and products of many.

/// Generates, for `Matrix3` or `Matrix4`: `inverse_or`, `from_quat`, `IndexMut<(row, col)>`
/// and `Product`. `$singular` is a singular matrix of that size, for the examples.
macro_rules! impl_square_common {
    ($name:ident, $alias:literal, $n:literal, $to_mat:ident, $singular:literal) => {
        impl<T: Real> $name<T> {
            /// The inverse, or `fallback` where [`try_inverse`](Self::try_inverse) fails.
            ///
            /// ```
            #[doc = concat!("use frames3d::", $alias, ";")]
            #[doc = concat!("assert_eq!(", $alias, "::IDENTITY.inverse_or(", $alias, "::ZERO), ", $alias, "::IDENTITY);")]
            #[doc = concat!("assert_eq!(", $singular, ".inverse_or(", $alias, "::ZERO), ", $alias, "::ZERO);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn inverse_or(self, fallback: Self) -> Self {
                self.try_inverse().unwrap_or(fallback)
            }

            #[doc = concat!("The rotation matrix of a unit quaternion: [`Quaternion::", stringify!($to_mat), "`](crate::Quaternion::", stringify!($to_mat), "),")]
            /// glam's `from_quat`. `q` is taken to be unit, as there (normalise first if it may not
            /// be: [`Quaternion::try_normalize`](crate::Quaternion::try_normalize)).
            ///
            /// ```
            #[doc = concat!("use frames3d::{", $alias, ", Quat};")]
            /// use approx::assert_abs_diff_eq;
            #[doc = concat!("assert_abs_diff_eq!(", $alias, "::from_quat(Quat::from_rotation_x(0.5)), ", $alias, "::from_rotation_x(0.5), epsilon = 1e-6);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn from_quat(q: crate::Quaternion<T>) -> Self {
                q.$to_mat()
            }
        }

        impl<T: Real> core::ops::IndexMut<(usize, usize)> for $name<T> {
            /// The element at `(row, col)`, to change it.
            ///
            /// ```
            #[doc = concat!("let mut m = frames3d::", $alias, "::IDENTITY;")]
            /// m[(0, 1)] = 5.0;
            /// assert_eq!(m.col(1).x, 5.0);
            /// ```
            ///
            /// # Panics
            #[doc = concat!("If `row` or `col` is ", $n, " or more, as an array does.")]
            #[inline]
            fn index_mut(&mut self, (row, col): (usize, usize)) -> &mut T {
                &mut self.m[col][row]
            }
        }

        impl<T: Real> core::iter::Product for $name<T> {
            /// The product, left to right from the identity.
            ///
            /// ```
            #[doc = concat!("use frames3d::", $alias, ";")]
            #[doc = concat!("let p: ", $alias, " = [", $alias, "::from_rotation_x(0.5), ", $alias, "::from_rotation_x(-0.5)].into_iter().product();")]
            /// assert!((p.col(1).y - 1.0).abs() < 1e-6);
            /// ```
            fn product<I: Iterator<Item = Self>>(iter: I) -> Self {
                iter.fold(Self::IDENTITY, |a, b| a * b)
            }
        }
    };
}
pub(crate) use impl_square_common;
