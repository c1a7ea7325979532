//! The types with their coordinate spaces as parameters: `Vec3<S>`, `Vec3A<S>`, `Point3<S>`, `Point3A<S>`,
//! `Normal3<S>`, `Transform<Src, Dst>`, `Affine3A<Src, Dst>`, `Basis3<Local, Parent>`, `Frame<Local, Parent>` (the
//! precision is a last parameter, `f32` unless given; the `D` aliases are `f64`).
//!
//! The crate root's [`Vec3`](crate::Vec3), [`Point3`](crate::Point3),
//! [`Transform`](crate::Transform), … are in the [`Untyped`](crate::Untyped) space, so that
//! `Vec3::new(1.0, 2.0, 3.0)` needs no annotation (Rust does not apply a default type
//! parameter in an expression). Import these instead where spaces are tracked; every
//! constructor is generic over the spaces, so a turbofish or a type ascription names them:
//!
//! ```
//! use frames3d::typed::{Point3, Transform, Vec3};
//! enum Body {}
//! enum World {}
//!
//! let to_world = Transform::<Body, World>::rotation_z(std::f32::consts::FRAC_PI_2)
//!     .then(Transform::translation(Vec3::new(10.0, 0.0, 0.0)));
//! let p: Point3<Body> = Point3::new(1.0, 0.0, 0.0);
//! let q: Point3<World> = to_world * p;
//! assert!((q - Point3::new(10.0, 1.0, 0.0)).length() < 1e-6);
//! ```
//!
//! Mixing spaces does not compile: `to_world * q` is an error, since `q` is in `World`, and the
//! compiler says so in these names (``expected `Point3<Body>`, found `Point3<World>` ``).

pub use crate::affine3a::Affine3A;
pub use crate::frame::{Basis3, Frame};
pub use crate::normal::Normal3;
pub use crate::point::Point3;
pub use crate::point3a::Point3A;
pub use crate::transform::Transform;
pub use crate::vector::Vec3;
pub use crate::vector3a::Vec3A;

/// An `f64` vector in the space `S`.
pub type DVec3<S> = Vec3<S, f64>;
/// An `f64` point in the space `S`.
pub type DPoint3<S> = Point3<S, f64>;
/// An `f64` normal in the space `S`.
pub type DNormal3<S> = Normal3<S, f64>;
/// An `f64` transform from the space `Src` to the space `Dst`.
pub type DTransform<Src, Dst> = Transform<Src, Dst, f64>;
/// An `f64` affine map (without its inverse) from the space `Src` to the space `Dst`.
pub type DAffine3<Src, Dst> = Affine3A<Src, Dst, f64>;
/// An `f64` basis of the space `Local`, given in `Parent`.
pub type DBasis3<Local, Parent> = Basis3<Local, Parent, f64>;
/// An `f64` frame of the space `Local`, given in `Parent`.
pub type DFrame<Local, Parent> = Frame<Local, Parent, f64>;
