//! # frames
//!
//! Points, vectors and normals, homogeneous coordinates, frames and change of frames,
//! affine transforms with exact inverses, rotation about an arbitrary axis, quaternions,
//! Euler angles and the OpenGL projections — the mathematics of the lecture
//! "Coordinate Systems and Transformations", done right, in `f32` and `f64`.
//!
//! ```
//! use frames3d::{Point3, Transform, Vec3};
//! use approx::assert_abs_diff_eq;
//!
//! // The lecture's example: a 45° rotation about the line through the origin and (1, 2, 3),
//! // with the fixed point (4, 5, 6).
//! let p0 = Vec3::new(4.0, 5.0, 6.0);
//! let c = Transform::translation(p0)
//!     * Transform::try_from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 45f32.to_radians())?
//!     * Transform::translation(-p0);
//! let q = c * Point3::new(5.0, 7.0, 9.0); // a point on the axis through (4, 5, 6) stays put
//! assert_abs_diff_eq!(q, Point3::new(5.0, 7.0, 9.0), epsilon = 1e-5);
//! assert_abs_diff_eq!(c.inverse() * (c * Point3::ORIGIN), Point3::ORIGIN, epsilon = 1e-5);
//! # Ok::<(), frames3d::Error>(())
//! ```
//!
//! ## Conventions
//!
//! - **Column vectors**, `p' = M p`. In a product `A * B` the right factor acts first, so
//!   `T(p0) * R * T(−p0)` reads like the lecture's `M = T(p₀) R T(−p₀)`.
//! - **Column-major storage**, `m[col][row]`: the layout OpenGL reads
//!   ([`Matrix4::to_cols_array`] is what `glLoadMatrixf` takes). For reading the lecture,
//!   [`Matrix4::from_rows`] takes a matrix as printed and `m[(row, col)]` indexes it that way.
//! - **Right-handed**; a positive angle turns counter-clockwise about an axis that points at
//!   the viewer (the right-hand rule, as `glRotatef`).
//! - **Radians** everywhere in this crate.
//! - **`f32` and `f64`** are both first-class: each type is generic over [`Real`] and has an
//!   `f32` alias ([`Vec3`], [`Point3`], [`Mat4`], [`Quat`], [`Transform`], [`Frame`], …) and an
//!   `f64` alias with a `D` ([`DVec3`], [`DPoint3`], [`DMat4`], [`DQuat`], [`DTransform`], …).
//!
//! ## Points, vectors, normals
//!
//! Three types, three algebras: `point − point = vector`, `point ± vector = point`, vectors
//! form a vector space, and normals transform by the inverse transpose. A point is `(x, y, z, 1)`
//! in homogeneous coordinates and a vector `(x, y, z, 0)`, which is why a translation moves the
//! one and not the other. Weighted sums of points are only meaningful as affine combinations:
//! [`Point::lerp`], [`Point::try_barycentric`], [`Point::try_affine_combination`].
//!
//! [`Vec3A`] and [`Point3A`] are the `f32` vector and point in one 16-byte SIMD register, as
//! glam's `Vec3A`, for loops that do much arithmetic: the same operations and the same bits
//! as [`Vec3`] and [`Point3`], passed and returned in one register.
//!
//! ## Two affine types
//!
//! [`Transform`] carries its exact inverse (pbrt's choice): inverting is free and exact, and
//! normals transform by it; it is 128 bytes in `f32` and composing multiplies both matrices.
//! [`Affine3A`] is the map alone, 64 bytes as glam's type of that name: half the memory and
//! one product to compose, with a checked [`try_inverse`](typed::Affine3A::try_inverse)
//! computed when asked. `From` and `TryFrom` convert between them; both apply with the same
//! bits.
//!
//! ## Typed spaces
//!
//! Each point, vector, normal, transform and frame carries the coordinate space it lives in as
//! a zero-sized type parameter (see [`space`] and [`typed`]): with `use frames3d::typed::*`,
//! `Transform<Body, World> * Point3<Body>` is a `Point3<World>`, and applying it to a
//! `Point3<World>` does not compile (the error names those types). Code that does not care
//! uses the crate root's aliases, which are in [`Untyped`], and never writes a space.
//!
//! ## Errors, not NaNs
//!
//! Operations that can fail for some input — normalising a zero vector, inverting a singular
//! matrix, a dependent basis, a zero scale, a zero rotation axis, degenerate projection
//! parameters — are named `try_*` and return `Result<_, `[`Error`]`>`; where a total version
//! makes sense it is beside them (`normalize_or_zero`, `inverse_or`, `from_axis_angle`). Plain arithmetic follows IEEE-754 (NaN in,
//! NaN out) and every type has `is_finite`.
//!
//! ## OpenGL's matrix calls
//!
//! The fixed-function matrix state of OpenGL 1.x — `glMatrixMode`, `glLoadIdentity`,
//! `glTranslatef`, `glRotatef`, the stacks and the errors, computed in `f32` exactly as Mesa
//! computes it — is the crate `frames3d-gl`, built on this one, so that a program that needs
//! only the mathematics does not compile it.
//!
//! ## Where the lecture is wrong
//!
//! `docs/lecture-notes.md` in the repository maps every section of the lecture to this API and
//! lists its mistakes, each with the test that shows it. In short: the printed `Ry(θy)` of the
//! arbitrary-axis construction has its signs swapped; the quaternion inverse is `a*/|a|²`, not
//! `a*/|a|`; the rotation is `r p r⁻¹`, not `r⁻¹ p r`; the case `d = 0` (axis along x) is never
//! mentioned; and `glClear` is missing its `|`.
//!
//! ## Optional features
//!
//! | feature | what it adds |
//! |---|---|
//! | `std` (default) | the standard library's float functions; run-time detection of AVX for the batch kernels. Without it the crate is `#![no_std]` and needs `libm` |
//! | `libm` | the float functions from libm (preferred over std's when both are on, as in glam) |
//! | `approx` (default) | `AbsDiffEq`, `RelativeEq`, `UlpsEq` for every value type |
//! | `serde` | `Serialize`, `Deserialize`: vectors, points (`Vec3A`, `Point3A` too) and normals as `[x, y, z]`, `Vec4` and `Quat` as `[x, y, z, w]`, matrices as their elements column-major, a `Transform` as its matrix (the inverse is recomputed on reading; a matrix with none is an error), an `Affine3A` the same way (any last row but `(0, 0, 0, 1)` an error), a `Basis3` as its three vectors, a `Frame` as its three vectors and origin, an `EulerOrder` as its name; a typed space does not change the format |
//! | `bytemuck` | `Pod`, `Zeroable` for `Vec3`, `Point3`, `Normal3`, `Vec4`, `Quat`, `Mat3`, `Mat4` (in `f32`: 12, 12, 12, 16, 16, 36, 64 bytes, aligned to 4 bytes, `Vec4`, `Quat` and `Mat4` to 16, fields in declaration order; twice the sizes in `f64`). Not for `Transform`, `Basis3`, `Frame`, whose inverse must match. For std140 uniform blocks, `Vec4`, `Quat` and `Mat4` go in as they are; a `vec3` or `mat3` member needs [`Vector::to_std140`] or [`Matrix3::to_std140`] |
//! | `mint` | `From` both ways with mint's `Vector3` (`Vec3A` too), `Point3` (`Point3A` too), `Vector4`, `Quaternion`, `ColumnMatrix3`, `ColumnMatrix4`, and `mint::IntoMint` |
//! | `glam` | `From` both ways with glam's vectors (`Vec3A` and `Point3A` with `Vec3A`), quaternions and matrices (`f32` and `f64`), bit for bit; a `Transform` into `Affine3A`/`Mat4`, and `TryFrom<Affine3A>` back; frames3d's `Affine3A`/`DAffine3` and glam's both ways by `From` |
//! | `nalgebra` | `From` both ways with nalgebra's `Vector3`, `Point3`, `Vector4`, `Quaternion`, `Matrix3`, `Matrix4`; a `Transform` into `Matrix4`/`Affine3`, `From<Isometry3>` and `TryFrom<Affine3>` back; an `Affine3A` into `Affine3`, `TryFrom<Affine3>` back |
//! | `rand` | [`random::UnitSphere`] and [`random::UniformRotation`]: unit vectors uniform on the sphere, rotations uniform on SO(3) (as quaternions, matrices or transforms); `rng.random::<Quat>()` is the latter, as in glam |
//! | `rayon` | `Transform::par_transform_points`, the batch transform across threads (needs `std`; so do `glam` and `nalgebra`) |
//! | `scalar-math` | the scalar reference kernels everywhere, no SIMD (bit for bit what the SIMD kernels compute) |

#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]
#![warn(clippy::all)]
#![warn(clippy::must_use_candidate)]

mod affine3a;
mod aliases;
mod apply;
pub mod axis;
mod display;
mod error;
mod euler;
mod features;
mod float;
mod frame;
mod kernels;
mod matrix3;
mod matrix4;
mod normal;
mod point;
mod point3a;
mod projection;
mod quat;
#[cfg(feature = "rand")]
pub mod random;
mod real;
pub mod space;
mod square;
mod std140;
mod transform;
pub mod typed;
mod vector;
mod vector3a;
mod vector4;
mod xyz;
mod xyz_a;

pub use aliases::{
    Affine3A, Basis3, DAffine3, DBasis3, DFrame, DNormal3, DPoint3, DTransform, DVec3, Frame, Normal3,
    Point3, Point3A, Transform, Vec3, Vec3A,
};
pub use error::Error;
pub use euler::EulerOrder;
pub use float::Float;
pub use frame::{Basis, CoordFrame};
pub use matrix3::{DMat3, Mat3, Matrix3};
pub use matrix4::{DMat4, Mat4, Matrix4};
pub use normal::Normal;
pub use point::Point;
pub use quat::{DQuat, Quat, Quaternion};
pub use real::Real;
pub use space::Untyped;
pub use transform::{Affine, ShearAxes};
pub use vector::Vector;
pub use vector4::{DVec4, Vec4, Vector4};

/// The package README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
