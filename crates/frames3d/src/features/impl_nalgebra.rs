//! `nalgebra`: `From` both ways with nalgebra's types, generic over `f32` and `f64`, bit for
//! bit. nalgebra's matrices are column-major too, so elements map one to one; its quaternion
//! stores `(i, j, k, w)` as frames3d's does. Transforms go to nalgebra as their matrix
//! (`Matrix4`, `Affine3`); from nalgebra, an isometry (always invertible) is `From`, an affine
//! map `TryFrom`.
//!
//! | frames3d | nalgebra |
//! |---|---|
//! | `Vec3`, `Normal3` | `Vector3` |
//! | `Point3` | `Point3` |
//! | `Vec4` | `Vector4` |
//! | `Quat` | `Quaternion`; `UnitQuaternion` to `Quat` |
//! | `Mat3`, `Mat4` | `Matrix3`, `Matrix4` |
//! | `Transform` | `Matrix4`, `Affine3`; from `Isometry3` and (`TryFrom`) `Affine3` |
//! | `Affine3A` | `Affine3`; back by `TryFrom` (the last row must be `(0, 0, 0, 1)`) |
//!
//! ```
//! use frames3d::{Point3, Transform};
//! let iso = nalgebra::Isometry3::translation(1.0f32, 2.0, 3.0);
//! let t = Transform::from(iso);
//! assert_eq!(nalgebra::Point3::from(t * Point3::ORIGIN), nalgebra::Point3::new(1.0, 2.0, 3.0));
//! ```

use nalgebra as na;

use crate::typed::Affine3A;
use crate::{Affine, Error, Matrix3, Matrix4, Normal, Point, Quaternion, Real, Vector, Vector4};

/// `From` both ways between a three-coordinate type and a nalgebra type built from x, y, z.
macro_rules! xyz {
    ($ours:ident, $na:ident) => {
        impl<T: Real + na::Scalar, S> From<$ours<T, S>> for na::$na<T> {
            fn from(v: $ours<T, S>) -> Self {
                na::$na::new(v.x, v.y, v.z)
            }
        }
        impl<T: Real + na::Scalar, S> From<na::$na<T>> for $ours<T, S> {
            fn from(v: na::$na<T>) -> Self {
                $ours::new(v.x, v.y, v.z)
            }
        }
    };
}

xyz!(Vector, Vector3);
xyz!(Normal, Vector3);
xyz!(Point, Point3);

impl<T: Real + na::Scalar> From<Vector4<T>> for na::Vector4<T> {
    fn from(v: Vector4<T>) -> Self {
        na::Vector4::new(v.x, v.y, v.z, v.w)
    }
}

impl<T: Real + na::Scalar> From<na::Vector4<T>> for Vector4<T> {
    fn from(v: na::Vector4<T>) -> Self {
        Vector4::new(v.x, v.y, v.z, v.w)
    }
}

impl<T: Real + na::Scalar> From<Quaternion<T>> for na::Quaternion<T> {
    fn from(q: Quaternion<T>) -> Self {
        na::Quaternion::new(q.w, q.x, q.y, q.z)
    }
}

impl<T: Real + na::Scalar> From<na::Quaternion<T>> for Quaternion<T> {
    fn from(q: na::Quaternion<T>) -> Self {
        let c = q.coords; // (i, j, k, w)
        Quaternion::from_xyzw(c[0], c[1], c[2], c[3])
    }
}

impl<T: Real + na::Scalar> From<na::UnitQuaternion<T>> for Quaternion<T> {
    fn from(q: na::UnitQuaternion<T>) -> Self {
        q.into_inner().into()
    }
}

impl<T: Real + na::Scalar> From<Matrix3<T>> for na::Matrix3<T> {
    fn from(m: Matrix3<T>) -> Self {
        na::Matrix3::from_column_slice(&m.to_cols_array())
    }
}

impl<T: Real + na::Scalar> From<na::Matrix3<T>> for Matrix3<T> {
    fn from(m: na::Matrix3<T>) -> Self {
        Matrix3::from_cols_array(&core::array::from_fn(|i| m[i]))
    }
}

impl<T: Real + na::Scalar> From<Matrix4<T>> for na::Matrix4<T> {
    fn from(m: Matrix4<T>) -> Self {
        na::Matrix4::from_column_slice(&m.to_cols_array())
    }
}

impl<T: Real + na::Scalar> From<na::Matrix4<T>> for Matrix4<T> {
    fn from(m: na::Matrix4<T>) -> Self {
        Matrix4::from_cols_array(&core::array::from_fn(|i| m[i]))
    }
}

impl<T: Real + na::RealField, Src, Dst> From<Affine<T, Src, Dst>> for na::Matrix4<T> {
    fn from(t: Affine<T, Src, Dst>) -> Self {
        t.matrix().into()
    }
}

impl<T: Real + na::RealField, Src, Dst> From<Affine<T, Src, Dst>> for na::Affine3<T> {
    fn from(t: Affine<T, Src, Dst>) -> Self {
        // The last row of a transform's matrix is (0, 0, 0, 1), as `Affine3` requires.
        na::Affine3::from_matrix_unchecked(t.matrix().into())
    }
}

impl<T: Real + na::RealField, Src, Dst> TryFrom<na::Affine3<T>> for Affine<T, Src, Dst> {
    type Error = Error;
    /// The transform of nalgebra's affine map, with its inverse; errors as
    /// [`Affine::try_from_matrix`].
    fn try_from(a: na::Affine3<T>) -> Result<Self, Error> {
        Affine::try_from_matrix(a.into_inner().into())
    }
}

impl<T: Real + na::RealField, Src, Dst> From<na::Isometry3<T>> for Affine<T, Src, Dst> {
    /// An isometry is a rotation and a shift: its inverse exists and is nalgebra's own.
    fn from(iso: na::Isometry3<T>) -> Self {
        Affine::from_parts(iso.to_homogeneous().into(), iso.inverse().to_homogeneous().into())
    }
}

impl<T: Real + na::RealField, Src, Dst> From<Affine3A<Src, Dst, T>> for na::Affine3<T> {
    fn from(a: Affine3A<Src, Dst, T>) -> Self {
        // The last row of an `Affine3A`'s matrix is (0, 0, 0, 1), as `Affine3` requires.
        na::Affine3::from_matrix_unchecked(a.matrix().into())
    }
}

impl<T: Real + na::RealField, Src, Dst> TryFrom<na::Affine3<T>> for Affine3A<Src, Dst, T> {
    type Error = Error;
    /// The map of nalgebra's affine matrix; errors as [`Affine3A::try_from_matrix`] (nalgebra
    /// does not check the last row of `Affine3::from_matrix_unchecked`).
    fn try_from(a: na::Affine3<T>) -> Result<Self, Error> {
        Affine3A::try_from_matrix(a.into_inner().into())
    }
}
