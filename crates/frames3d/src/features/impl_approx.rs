//! The `approx` crate's tolerance comparisons (feature `approx`, on by default).
//!
//! Every type compares element by element; a transform compares its matrix.
//!
//! ```
//! use approx::{assert_relative_eq, assert_ulps_eq};
//! use frames3d::{Mat4, Quat, Vec3};
//! assert_relative_eq!(Vec3::new(1.0, 2.0, 3.0), Vec3::new(1.0, 2.0, 3.0000002));
//! assert_relative_eq!(frames3d::Vec3A::new(1.0, 2.0, 3.0), frames3d::Vec3A::new(1.0, 2.0, 3.0000002));
//! assert_ulps_eq!(Mat4::from_rotation_x(0.1) * Mat4::from_rotation_x(-0.1), Mat4::IDENTITY, epsilon = 1e-7);
//! ```

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use crate::typed::{Affine3A, Point3A, Vec3A};
use crate::{Affine, Matrix3, Matrix4, Normal, Point, Quaternion, Real, Vector, Vector4};

macro_rules! impl_approx {
    ($ty:ty, [$($sp:ident),*], |$v:ident| $elems:expr) => {
        impl<T: Real + AbsDiffEq<Epsilon = T> $(, $sp)*> AbsDiffEq for $ty {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, eps: T) -> bool {
                let (a, b) = ({ let $v = self; $elems }, { let $v = other; $elems });
                a.iter().zip(b.iter()).all(|(x, y)| x.abs_diff_eq(y, eps))
            }
        }
        impl<T: Real + RelativeEq<Epsilon = T> $(, $sp)*> RelativeEq for $ty {
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, eps: T, max_rel: T) -> bool {
                let (a, b) = ({ let $v = self; $elems }, { let $v = other; $elems });
                a.iter().zip(b.iter()).all(|(x, y)| x.relative_eq(y, eps, max_rel))
            }
        }
        impl<T: Real + UlpsEq<Epsilon = T> $(, $sp)*> UlpsEq for $ty {
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, eps: T, max_ulps: u32) -> bool {
                let (a, b) = ({ let $v = self; $elems }, { let $v = other; $elems });
                a.iter().zip(b.iter()).all(|(x, y)| x.ulps_eq(y, eps, max_ulps))
            }
        }
    };
}

impl_approx!(Vector<T, S>, [S], |v| v.to_array());
impl_approx!(Point<T, S>, [S], |v| v.to_array());
impl_approx!(Normal<T, S>, [S], |v| v.to_array());
impl_approx!(Vector4<T>, [], |v| v.to_array());
impl_approx!(Quaternion<T>, [], |v| v.to_wxyz());
impl_approx!(Matrix3<T>, [], |v| v.to_cols_array());
impl_approx!(Matrix4<T>, [], |v| v.to_cols_array());
impl_approx!(Affine<T, A, B>, [A, B], |v| v.matrix().to_cols_array());
impl_approx!(Affine3A<A, B, T>, [A, B], |v| v.matrix().to_cols_array());

/// The register types compare as the plain type of their coordinates.
macro_rules! impl_approx_a {
    ($name:ident, $to:ident) => {
        impl<S> AbsDiffEq for $name<S> {
            type Epsilon = f32;
            fn default_epsilon() -> f32 {
                f32::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, eps: f32) -> bool {
                self.$to().abs_diff_eq(&other.$to(), eps)
            }
        }
        impl<S> RelativeEq for $name<S> {
            fn default_max_relative() -> f32 {
                f32::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, eps: f32, max_rel: f32) -> bool {
                self.$to().relative_eq(&other.$to(), eps, max_rel)
            }
        }
        impl<S> UlpsEq for $name<S> {
            fn default_max_ulps() -> u32 {
                f32::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, eps: f32, max_ulps: u32) -> bool {
                self.$to().ulps_eq(&other.$to(), eps, max_ulps)
            }
        }
    };
}
impl_approx_a!(Vec3A, to_vec3);
impl_approx_a!(Point3A, to_point3);
