//! `serde`: every value type as arrays of numbers, the same format for every typed space.
//!
//! | type | format |
//! |---|---|
//! | `Vec3`, `Vec3A`, `Point3`, `Point3A`, `Normal3` | `[x, y, z]` |
//! | `Vec4` | `[x, y, z, w]` |
//! | `Quat` | `[x, y, z, w]` (glam's order) |
//! | `Mat3`, `Mat4` | the 9 or 16 elements, column-major |
//! | `Transform` | its matrix (16 elements); the inverse is recomputed on reading, so a matrix that is not an invertible affine map is an error |
//! | `Affine3A` | its matrix (16 elements), as `Transform`: a file written from one reads as the other; a last row other than `(0, 0, 0, 1)` is an error |
//! | `Basis3` | its three vectors, `[[x, y, z], …]`; dependent vectors are an error |
//! | `Frame` | its three vectors and origin, `[[x, y, z], …, [ox, oy, oz]]` |
//! | `EulerOrder` | its name, `"XYZ"` |
//!
//! ```
//! use frames3d::{Mat3, Point3, Transform, Vec3};
//! assert_eq!(serde_json::to_string(&Point3::new(1.0, 2.0, 3.0)).unwrap(), "[1.0,2.0,3.0]");
//! let t = Transform::translation(Vec3::X);
//! let back: Transform = serde_json::from_str(&serde_json::to_string(&t).unwrap()).unwrap();
//! assert_eq!(back, t);
//! assert!(serde_json::from_str::<Transform>(&serde_json::to_string(&frames3d::Mat4::ZERO).unwrap()).is_err());
//! ```

use serde::de::{Deserialize, Deserializer, Error as _};
use serde::ser::{Serialize, Serializer};

use crate::typed::{Affine3A, Point3A, Vec3A};
use crate::{
    Affine, Basis, CoordFrame, EulerOrder, Matrix3, Matrix4, Normal, Point, Quaternion, Real, Vector, Vector4,
};

/// Serialize and Deserialize through an array, for types that are their array.
macro_rules! as_array {
    ($ty:ident $([$($p:ident),*])?, $n:literal, $to:expr, $from:expr) => {
        impl<T: Real + Serialize $($(, $p)*)?> Serialize for $ty<T $($(, $p)*)?> {
            fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
                let to: fn(&Self) -> [T; $n] = $to;
                to(self).serialize(s)
            }
        }
        impl<'de, T: Real + Deserialize<'de> $($(, $p)*)?> Deserialize<'de> for $ty<T $($(, $p)*)?> {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let from: fn([T; $n]) -> Self = $from;
                <[T; $n]>::deserialize(d).map(from)
            }
        }
    };
}

as_array!(Vector[S], 3, |v| v.to_array(), Vector::from_array);

/// The register types as the array of their coordinates.
macro_rules! as_array_a {
    ($name:ident) => {
        impl<S> Serialize for $name<S> {
            fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
                self.to_array().serialize(s)
            }
        }
        impl<'de, S> Deserialize<'de> for $name<S> {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                <[f32; 3]>::deserialize(d).map($name::from_array)
            }
        }
    };
}
as_array_a!(Vec3A);
as_array_a!(Point3A);
as_array!(Point[S], 3, |v| v.to_array(), Point::from_array);
as_array!(Normal[S], 3, |v| v.to_array(), Normal::from_array);
as_array!(Vector4, 4, |v| v.to_array(), Vector4::from_array);
as_array!(Quaternion, 4, |q| q.to_array(), Quaternion::from_array);
as_array!(Matrix3, 9, |m| m.to_cols_array(), |a| Matrix3::from_cols_array(&a));
as_array!(Matrix4, 16, |m| m.to_cols_array(), |a| Matrix4::from_cols_array(&a));

impl<T: Real + Serialize, Src, Dst> Serialize for Affine3A<Src, Dst, T> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        self.matrix().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>, Src, Dst> Deserialize<'de> for Affine3A<Src, Dst, T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let m = Matrix4::deserialize(d)?;
        Affine3A::try_from_matrix(m).map_err(|e| D::Error::custom(format_args!("not an affine map: {e}")))
    }
}

impl<T: Real + Serialize, Src, Dst> Serialize for Affine<T, Src, Dst> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        self.matrix().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>, Src, Dst> Deserialize<'de> for Affine<T, Src, Dst> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let m = Matrix4::deserialize(d)?;
        Affine::try_from_matrix(m).map_err(|e| D::Error::custom(format_args!("not a transform: {e}")))
    }
}

impl<T: Real + Serialize, L, P> Serialize for Basis<T, L, P> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        self.vectors().map(|v| v.to_array()).serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>, L, P> Deserialize<'de> for Basis<T, L, P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [a, b, c] = <[[T; 3]; 3]>::deserialize(d)?.map(Vector::from_array);
        Basis::try_new(a, b, c).map_err(|e| D::Error::custom(format_args!("not a basis: {e}")))
    }
}

impl<T: Real + Serialize, L, P> Serialize for CoordFrame<T, L, P> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let [a, b, c] = self.basis().vectors().map(|v| v.to_array());
        [a, b, c, self.origin().to_array()].serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>, L, P> Deserialize<'de> for CoordFrame<T, L, P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [a, b, c, o] = <[[T; 3]; 4]>::deserialize(d)?;
        let v = Vector::from_array;
        CoordFrame::try_new(v(a), v(b), v(c), Point::from_array(o))
            .map_err(|e| D::Error::custom(format_args!("not a frame: {e}")))
    }
}

impl Serialize for EulerOrder {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for EulerOrder {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = <&str>::deserialize(d)?;
        EulerOrder::ALL.into_iter().find(|o| o.name() == name).ok_or_else(|| {
            D::Error::custom(format_args!("unknown Euler order {name:?} (expected one of XYZ, XZY, …, ZYZ)"))
        })
    }
}
