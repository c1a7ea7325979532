//! The crate root's aliases: each type in the [`Untyped`] space, in `f32` and in `f64`. They
//! take no parameters, so that `Vec3::new(1.0, 2.0, 3.0)` needs no annotation (Rust does not
//! apply a default type parameter in an expression); [`typed`](crate::typed) has the same names
//! with the spaces as parameters.

use crate::Untyped;

/// An `f32` vector; see [`typed::Vec3`](crate::typed::Vec3).
///
/// ```
/// let v = frames3d::Vec3::new(3.0, 4.0, 0.0);
/// assert_eq!(v.length(), 5.0);
/// ```
pub type Vec3 = crate::typed::Vec3<Untyped, f32>;

/// An `f64` vector; see [`typed::Vec3`](crate::typed::Vec3).
///
/// ```
/// let v = frames3d::DVec3::new(3.0, 4.0, 0.0);
/// assert_eq!(v.length(), 5.0);
/// ```
pub type DVec3 = crate::typed::Vec3<Untyped, f64>;

/// An `f32` vector in one 16-byte SIMD register; see [`typed::Vec3A`](crate::typed::Vec3A).
///
/// ```
/// let v = frames3d::Vec3A::new(3.0, 4.0, 0.0);
/// assert_eq!(v.length(), 5.0);
/// ```
pub type Vec3A = crate::typed::Vec3A<Untyped>;

/// An `f32` point; see [`typed::Point3`](crate::typed::Point3).
///
/// ```
/// let p = frames3d::Point3::new(1.0, 2.0, 3.0);
/// assert_eq!(p.y, 2.0);
/// ```
pub type Point3 = crate::typed::Point3<Untyped, f32>;

/// An `f32` point in one 16-byte SIMD register; see [`typed::Point3A`](crate::typed::Point3A).
///
/// ```
/// let p = frames3d::Point3A::new(1.0, 2.0, 3.0);
/// assert_eq!(p.y, 2.0);
/// ```
pub type Point3A = crate::typed::Point3A<Untyped>;

/// An `f64` point; see [`typed::Point3`](crate::typed::Point3).
///
/// ```
/// let p = frames3d::DPoint3::new(1.0, 2.0, 3.0);
/// assert_eq!(p.z, 3.0);
/// ```
pub type DPoint3 = crate::typed::Point3<Untyped, f64>;

/// An `f32` normal; see [`typed::Normal3`](crate::typed::Normal3).
///
/// ```
/// let n = frames3d::Normal3::new(0.0, 0.0, 2.0);
/// assert_eq!(n.try_normalize().unwrap(), frames3d::Normal3::new(0.0, 0.0, 1.0));
/// ```
pub type Normal3 = crate::typed::Normal3<Untyped, f32>;

/// An `f64` normal; see [`typed::Normal3`](crate::typed::Normal3).
///
/// ```
/// let n = frames3d::DNormal3::new(0.0, 2.0, 0.0);
/// assert_eq!(n.length(), 2.0);
/// ```
pub type DNormal3 = crate::typed::Normal3<Untyped, f64>;

/// An `f32` affine transform; see [`typed::Transform`](crate::typed::Transform).
///
/// ```
/// let t = frames3d::Transform::translation(frames3d::Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(t * frames3d::Point3::ORIGIN, frames3d::Point3::new(1.0, 2.0, 3.0));
/// ```
pub type Transform = crate::typed::Transform<Untyped, Untyped, f32>;

/// An `f64` affine transform; see [`typed::Transform`](crate::typed::Transform).
///
/// ```
/// let t = frames3d::DTransform::translation(frames3d::DVec3::new(1.0, 2.0, 3.0));
/// assert_eq!(t.inverse() * frames3d::DPoint3::new(1.0, 2.0, 3.0), frames3d::DPoint3::ORIGIN);
/// ```
pub type DTransform = crate::typed::Transform<Untyped, Untyped, f64>;

/// An `f32` affine map without its inverse (glam's `Affine3A`); see
/// [`typed::Affine3A`](crate::typed::Affine3A).
///
/// ```
/// let a = frames3d::Affine3A::translation(frames3d::Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(a * frames3d::Point3::ORIGIN, frames3d::Point3::new(1.0, 2.0, 3.0));
/// ```
pub type Affine3A = crate::typed::Affine3A<Untyped, Untyped, f32>;

/// An `f64` affine map without its inverse (glam's `DAffine3`); see
/// [`typed::Affine3A`](crate::typed::Affine3A).
///
/// ```
/// let a = frames3d::DAffine3::translation(frames3d::DVec3::new(1.0, 2.0, 3.0));
/// assert_eq!(a.try_inverse()? * frames3d::DPoint3::new(1.0, 2.0, 3.0), frames3d::DPoint3::ORIGIN);
/// # Ok::<(), frames3d::Error>(())
/// ```
pub type DAffine3 = crate::typed::Affine3A<Untyped, Untyped, f64>;

/// An `f32` basis; see [`typed::Basis3`](crate::typed::Basis3).
///
/// ```
/// assert_eq!(frames3d::Basis3::standard().matrix(), frames3d::Mat3::IDENTITY);
/// ```
pub type Basis3 = crate::typed::Basis3<Untyped, Untyped, f32>;

/// An `f64` basis; see [`typed::Basis3`](crate::typed::Basis3).
///
/// ```
/// assert_eq!(frames3d::DBasis3::standard().matrix(), frames3d::DMat3::IDENTITY);
/// ```
pub type DBasis3 = crate::typed::Basis3<Untyped, Untyped, f64>;

/// An `f32` frame; see [`typed::Frame`](crate::typed::Frame).
///
/// ```
/// assert_eq!(frames3d::Frame::standard().origin(), frames3d::Point3::ORIGIN);
/// ```
pub type Frame = crate::typed::Frame<Untyped, Untyped, f32>;

/// An `f64` frame; see [`typed::Frame`](crate::typed::Frame).
///
/// ```
/// assert_eq!(frames3d::DFrame::standard().origin(), frames3d::DPoint3::ORIGIN);
/// ```
pub type DFrame = crate::typed::Frame<Untyped, Untyped, f64>;
