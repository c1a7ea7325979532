//! The scalar types the library is generic over: `f32` and `f64`.

use crate::Float;
use crate::kernels::Kernels;

/// A scalar the library computes in: `f32` or `f64` (the trait is sealed). Its constants and
/// functions are those of [`Float`].
///
/// Every type of the crate is generic over `T: Real`, and every type has an `f32` alias
/// (`Vec3`, `Mat4`, …) and an `f64` alias (`DVec3`, `DMat4`, …), so the two precisions share
/// one implementation and cannot drift apart.
///
/// ```
/// use frames3d::Real;
/// fn half<T: Real>(x: T) -> T { x * T::HALF }
/// assert_eq!(half(3.0f32), 1.5);
/// assert_eq!(half(3.0f64), 1.5);
/// ```
pub trait Real: Float + Kernels {}

impl Real for f32 {}
impl Real for f64 {}
