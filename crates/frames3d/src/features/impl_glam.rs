//! `glam`: `From` both ways with glam's types (`f32` and `f64`), bit for bit, so a program can
//! move from glam one module at a time. Transforms go to glam as their matrix (`Affine3A`,
//! `Mat4`); from glam they are `TryFrom`, since a singular affine map has no inverse.
//!
//! | frames3d | glam |
//! |---|---|
//! | `Vec3`, `Point3`, `Normal3` (and `D…`) | `Vec3` (`DVec3`); `Vec3A` from and to `Vec3` |
//! | `Vec3A`, `Point3A` | `Vec3A` |
//! | `Vec4` | `Vec4` (`DVec4`) |
//! | `Quat` | `Quat` (`DQuat`) |
//! | `Mat3`, `Mat4` | `Mat3`, `Mat4` (`DMat3`, `DMat4`) |
//! | `Transform` | `Affine3A`, `Mat4` (`DAffine3`, `DMat4`); back by `TryFrom<Affine3A>` |
//! | `Affine3A` (`DAffine3`) | `Affine3A` (`DAffine3`), both ways by `From` |
//!
//! ```
//! use frames3d::{Point3, Transform, Vec3};
//! let g = glam::Affine3A::from_translation(glam::Vec3::new(1.0, 2.0, 3.0));
//! let t = Transform::try_from(g).unwrap();
//! let p: glam::Vec3 = (t * Point3::ORIGIN).into();
//! assert_eq!(p, glam::Vec3::new(1.0, 2.0, 3.0));
//! assert_eq!(glam::Affine3A::from(t), g);
//! assert_eq!(Vec3::from(glam::Vec3::X), Vec3::X);
//! ```

use crate::typed::Affine3A;
use crate::{Affine, Error, Matrix3, Matrix4, Normal, Point, Quaternion, Vector, Vector4};

macro_rules! conversions {
    ($t:ty, $v3:ty, $v4:ty, $q:ty, $m3:ty, $m4:ty, $aff:ty) => {
        impl<S> From<Vector<$t, S>> for $v3 {
            fn from(v: Vector<$t, S>) -> Self {
                <$v3>::from_array(v.to_array())
            }
        }
        impl<S> From<$v3> for Vector<$t, S> {
            fn from(v: $v3) -> Self {
                Vector::from_array(v.to_array())
            }
        }
        impl<S> From<Point<$t, S>> for $v3 {
            fn from(p: Point<$t, S>) -> Self {
                <$v3>::from_array(p.to_array())
            }
        }
        impl<S> From<$v3> for Point<$t, S> {
            fn from(v: $v3) -> Self {
                Point::from_array(v.to_array())
            }
        }
        impl<S> From<Normal<$t, S>> for $v3 {
            fn from(n: Normal<$t, S>) -> Self {
                <$v3>::from_array(n.to_array())
            }
        }
        impl<S> From<$v3> for Normal<$t, S> {
            fn from(v: $v3) -> Self {
                Normal::from_array(v.to_array())
            }
        }
        impl From<Vector4<$t>> for $v4 {
            fn from(v: Vector4<$t>) -> Self {
                <$v4>::from_array(v.to_array())
            }
        }
        impl From<$v4> for Vector4<$t> {
            fn from(v: $v4) -> Self {
                Vector4::from_array(v.to_array())
            }
        }
        impl From<Quaternion<$t>> for $q {
            fn from(q: Quaternion<$t>) -> Self {
                <$q>::from_array(q.to_array())
            }
        }
        impl From<$q> for Quaternion<$t> {
            fn from(q: $q) -> Self {
                Quaternion::from_array(q.to_array())
            }
        }
        impl From<Matrix3<$t>> for $m3 {
            fn from(m: Matrix3<$t>) -> Self {
                <$m3>::from_cols_array(&m.to_cols_array())
            }
        }
        impl From<$m3> for Matrix3<$t> {
            fn from(m: $m3) -> Self {
                Matrix3::from_cols_array(&m.to_cols_array())
            }
        }
        impl From<Matrix4<$t>> for $m4 {
            fn from(m: Matrix4<$t>) -> Self {
                <$m4>::from_cols_array(&m.to_cols_array())
            }
        }
        impl From<$m4> for Matrix4<$t> {
            fn from(m: $m4) -> Self {
                Matrix4::from_cols_array(&m.to_cols_array())
            }
        }
        impl<Src, Dst> From<Affine<$t, Src, Dst>> for $m4 {
            fn from(t: Affine<$t, Src, Dst>) -> Self {
                t.matrix().into()
            }
        }
        impl<Src, Dst> From<Affine<$t, Src, Dst>> for $aff {
            fn from(t: Affine<$t, Src, Dst>) -> Self {
                // The last row of a transform's matrix is (0, 0, 0, 1).
                <$aff>::from_mat4(t.matrix().into())
            }
        }
        impl<Src, Dst> From<Affine3A<Src, Dst, $t>> for $aff {
            fn from(a: Affine3A<Src, Dst, $t>) -> Self {
                <$aff>::from_mat4(a.matrix().into())
            }
        }
        impl<Src, Dst> From<$aff> for Affine3A<Src, Dst, $t> {
            fn from(a: $aff) -> Self {
                // glam's 4×4 of an affine map has the last row (0, 0, 0, 1).
                Affine3A::from_affine_matrix(<$m4>::from(a).into())
            }
        }
        impl<Src, Dst> TryFrom<$aff> for Affine<$t, Src, Dst> {
            type Error = Error;
            /// The transform of glam's affine map, with its inverse; errors as
            /// [`Affine::try_from_matrix`].
            fn try_from(a: $aff) -> Result<Self, Error> {
                Affine::try_from_matrix(<$m4>::from(a).into())
            }
        }
    };
}

conversions!(f32, glam::Vec3, glam::Vec4, glam::Quat, glam::Mat3, glam::Mat4, glam::Affine3A);
conversions!(f64, glam::DVec3, glam::DVec4, glam::DQuat, glam::DMat3, glam::DMat4, glam::DAffine3);

impl<S> From<Vector<f32, S>> for glam::Vec3A {
    fn from(v: Vector<f32, S>) -> Self {
        glam::Vec3A::from_array(v.to_array())
    }
}

impl<S> From<glam::Vec3A> for Vector<f32, S> {
    fn from(v: glam::Vec3A) -> Self {
        Vector::from_array(v.to_array())
    }
}

/// `From` both ways between a register type and glam's `Vec3A` (glam moves points as
/// `Vec3A` too).
macro_rules! register_type {
    ($ours:ident) => {
        impl<S> From<crate::typed::$ours<S>> for glam::Vec3A {
            fn from(v: crate::typed::$ours<S>) -> Self {
                glam::Vec3A::from_array(v.to_array())
            }
        }
        impl<S> From<glam::Vec3A> for crate::typed::$ours<S> {
            fn from(v: glam::Vec3A) -> Self {
                Self::from_array(v.to_array())
            }
        }
    };
}
register_type!(Vec3A);
register_type!(Point3A);
