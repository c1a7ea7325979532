//! `mint`: `From` both ways between frames3d's types and mint's, the interchange types of the
//! graphics crates (and `mint::IntoMint`, so APIs taking `impl Into<mint::…>` accept them).
//!
//! | frames3d | mint |
//! |---|---|
//! | `Vec3`, `Vec3A`, `Normal3` | `Vector3` |
//! | `Point3`, `Point3A` | `Point3` |
//! | `Vec4` | `Vector4` |
//! | `Quat` | `Quaternion` (`v` the vector part, `s` the scalar) |
//! | `Mat3`, `Mat4` | `ColumnMatrix3`, `ColumnMatrix4` |
//!
//! ```
//! use frames3d::{Mat4, Point3, Vec3};
//! let p: mint::Point3<f32> = Point3::new(1.0, 2.0, 3.0).into();
//! assert_eq!((p.x, p.y, p.z), (1.0, 2.0, 3.0));
//! let v = Vec3::from(mint::Vector3 { x: 1.0, y: 0.0, z: 0.0 });
//! assert_eq!(v, Vec3::X);
//! let m: mint::ColumnMatrix4<f32> = Mat4::IDENTITY.into();
//! assert_eq!(m.w.w, 1.0);
//! ```

use crate::{Matrix3, Matrix4, Normal, Point, Quaternion, Real, Vector, Vector4};

/// `From` both ways between a three-coordinate type and a mint type with fields x, y, z.
macro_rules! xyz {
    ($ours:ident, $mint:ident) => {
        impl<T: Real, S> From<$ours<T, S>> for mint::$mint<T> {
            fn from(v: $ours<T, S>) -> Self {
                Self { x: v.x, y: v.y, z: v.z }
            }
        }
        impl<T: Real, S> From<mint::$mint<T>> for $ours<T, S> {
            fn from(v: mint::$mint<T>) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }
        impl<T: Real, S> mint::IntoMint for $ours<T, S> {
            type MintType = mint::$mint<T>;
        }
    };
}

xyz!(Vector, Vector3);
xyz!(Normal, Vector3);
xyz!(Point, Point3);

/// `From` both ways between a register type and a mint type with fields x, y, z.
macro_rules! xyz_a {
    ($ours:ident, $to:ident, $mint:ident) => {
        impl<S> From<crate::typed::$ours<S>> for mint::$mint<f32> {
            fn from(v: crate::typed::$ours<S>) -> Self {
                v.$to().into()
            }
        }
        impl<S> From<mint::$mint<f32>> for crate::typed::$ours<S> {
            fn from(v: mint::$mint<f32>) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }
        impl<S> mint::IntoMint for crate::typed::$ours<S> {
            type MintType = mint::$mint<f32>;
        }
    };
}
xyz_a!(Vec3A, to_vec3, Vector3);
xyz_a!(Point3A, to_point3, Point3);

impl<T: Real> From<Vector4<T>> for mint::Vector4<T> {
    fn from(v: Vector4<T>) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w: v.w }
    }
}

impl<T: Real> From<mint::Vector4<T>> for Vector4<T> {
    fn from(v: mint::Vector4<T>) -> Self {
        Self::new(v.x, v.y, v.z, v.w)
    }
}

impl<T: Real> mint::IntoMint for Vector4<T> {
    type MintType = mint::Vector4<T>;
}

impl<T: Real> From<Quaternion<T>> for mint::Quaternion<T> {
    fn from(q: Quaternion<T>) -> Self {
        Self { v: mint::Vector3 { x: q.x, y: q.y, z: q.z }, s: q.w }
    }
}

impl<T: Real> From<mint::Quaternion<T>> for Quaternion<T> {
    fn from(q: mint::Quaternion<T>) -> Self {
        Self::from_xyzw(q.v.x, q.v.y, q.v.z, q.s)
    }
}

impl<T: Real> mint::IntoMint for Quaternion<T> {
    type MintType = mint::Quaternion<T>;
}

impl<T: Real> From<Matrix3<T>> for mint::ColumnMatrix3<T> {
    fn from(m: Matrix3<T>) -> Self {
        let c = |j: usize| mint::Vector3 { x: m.m[j][0], y: m.m[j][1], z: m.m[j][2] };
        Self { x: c(0), y: c(1), z: c(2) }
    }
}

impl<T: Real> From<mint::ColumnMatrix3<T>> for Matrix3<T> {
    fn from(m: mint::ColumnMatrix3<T>) -> Self {
        let c = |v: mint::Vector3<T>| [v.x, v.y, v.z];
        Self::from_cols_array_2d(&[c(m.x), c(m.y), c(m.z)])
    }
}

impl<T: Real> mint::IntoMint for Matrix3<T> {
    type MintType = mint::ColumnMatrix3<T>;
}

impl<T: Real> From<Matrix4<T>> for mint::ColumnMatrix4<T> {
    fn from(m: Matrix4<T>) -> Self {
        let c = |j: usize| mint::Vector4 { x: m.m[j][0], y: m.m[j][1], z: m.m[j][2], w: m.m[j][3] };
        Self { x: c(0), y: c(1), z: c(2), w: c(3) }
    }
}

impl<T: Real> From<mint::ColumnMatrix4<T>> for Matrix4<T> {
    fn from(m: mint::ColumnMatrix4<T>) -> Self {
        let c = |v: mint::Vector4<T>| [v.x, v.y, v.z, v.w];
        Self { m: [c(m.x), c(m.y), c(m.z), c(m.w)] }
    }
}

impl<T: Real> mint::IntoMint for Matrix4<T> {
    type MintType = mint::ColumnMatrix4<T>;
}
