//! The aliases for code that tracks coordinate spaces: the same types as the crate root's,
//! with their spaces as parameters.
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
//! Mixing spaces does not compile: `to_world * q` is an error, since `q` is in `World`.

use crate::{Affine, Basis, CoordFrame, Normal, Point, Vector};

/// An `f32` vector in the space `S`.
pub type Vec3<S> = Vector<f32, S>;
/// An `f64` vector in the space `S`.
pub type DVec3<S> = Vector<f64, S>;
/// An `f32` point in the space `S`.
pub type Point3<S> = Point<f32, S>;
/// An `f64` point in the space `S`.
pub type DPoint3<S> = Point<f64, S>;
/// An `f32` normal in the space `S`.
pub type Normal3<S> = Normal<f32, S>;
/// An `f64` normal in the space `S`.
pub type DNormal3<S> = Normal<f64, S>;
/// An `f32` transform from the space `Src` to the space `Dst`.
pub type Transform<Src, Dst> = Affine<f32, Src, Dst>;
/// An `f64` transform from the space `Src` to the space `Dst`.
pub type DTransform<Src, Dst> = Affine<f64, Src, Dst>;
/// An `f32` basis of the space `Local`, given in `Parent`.
pub type Basis3<Local, Parent> = Basis<f32, Local, Parent>;
/// An `f64` basis of the space `Local`, given in `Parent`.
pub type DBasis3<Local, Parent> = Basis<f64, Local, Parent>;
/// An `f32` frame of the space `Local`, given in `Parent`.
pub type Frame<Local, Parent> = CoordFrame<f32, Local, Parent>;
/// An `f64` frame of the space `Local`, given in `Parent`.
pub type DFrame<Local, Parent> = CoordFrame<f64, Local, Parent>;
