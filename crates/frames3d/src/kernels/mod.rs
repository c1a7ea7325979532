//! The kernels behind the types' arithmetic: private, one file per backend and precision.
//!
//! - [`scalar`]: the reference, plain arithmetic generic over [`Float`], on arrays. Every
//!   other backend computes the same operations in the same order, so the results are the
//!   same bits (tested in `tests.rs`, beside this file).
//! - `sse2_f32`, `sse2_f64`: SSE2 on x86-64, where it is always present (no run-time
//!   detection). Each overrides the kernels where it measured faster.
//! - `neon_f32`: NEON on aarch64 (always present there): every kernel `sse2_f32` has but the
//!   batch loop (LLVM vectorises the scalar one there).
//! - `f32x4`: four `f32` lanes in one register (SSE2, NEON, or an aligned array), the storage
//!   and arithmetic of `Vec3A`.
//! - `batch`: the loops over many points, with AVX and AVX2 versions chosen at run time.
//! - `slerp_batch`: slerp of many pairs in `f64`, four at a time with AVX (run time).
//!
//! [`Kernels`] is how the types reach them: a supertrait of [`Real`](crate::Real) in a private
//! module, so its items are not part of the public API (`<f32 as Real>::mat4_inverse` does
//! not exist). The `scalar-math` feature selects the scalar reference everywhere.
//!
//! Dependencies point one way: `float` ← `kernels` ← `real` ← the types.

/// Shuffle immediate for lanes `[a, b, c, d]`.
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
macro_rules! lanes {
    ($a:literal, $b:literal, $c:literal, $d:literal) => {
        ($a | ($b << 2) | ($c << 4) | ($d << 6))
    };
}

pub(crate) mod f32x4;
pub(crate) mod scalar;

/// Whether the CPU has a feature: detected at run time with std, else whether the build
/// enables it (`-C target-feature` or `target-cpu`).
#[cfg(feature = "std")]
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
macro_rules! has_feature {
    ($f:tt) => {
        std::is_x86_feature_detected!($f)
    };
}
#[cfg(not(feature = "std"))]
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
macro_rules! has_feature {
    ($f:tt) => {
        cfg!(target_feature = $f)
    };
}

#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
mod batch;
#[cfg(any(
    all(target_arch = "x86_64", not(feature = "scalar-math")),
    all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
))]
mod cold;
#[cfg(all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math")))]
mod neon_f32;
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
mod slerp_batch;
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
mod sse2_f32;
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
mod sse2_f64;
#[cfg(test)]
mod tests;

use crate::{Error, Float};

/// A 4×4 matrix's columns aligned as `Matrix4`'s: in a `Result` the matrix then sits at
/// offset 16, where LLVM moves it as four 16-byte vectors. At offset 4 (after the `Error`
/// tag, as a plain array lies) it was copied through the stack in pieces: 20 of the NEON
/// affine inverse's 133 instructions.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(16))]
pub struct Columns4<T>(pub [[T; 4]; 4]);

/// The kernels, with the scalar reference as the default of each; `f32` and `f64` override
/// them per backend. Arrays in and out, column-major; quaternions `[x, y, z, w]`.
pub trait Kernels: Float {
    /// `m · v`.
    #[inline]
    fn mat4_mul_vec4(m: &[[Self; 4]; 4], v: [Self; 4]) -> [Self; 4] {
        scalar::mat4_mul_vec4(m, v)
    }
    /// `v / s`, each coordinate divided.
    #[inline]
    fn vec3_div(v: [Self; 3], s: Self) -> [Self; 3] {
        scalar::vec3_div(v, s)
    }
    /// `M p` for a point of an affine `M`.
    #[inline]
    fn mat4_affine_point(m: &[[Self; 4]; 4], p: [Self; 3]) -> [Self; 3] {
        scalar::mat4_affine_point(m, p)
    }
    /// `M v` for a vector (w = 0).
    #[inline]
    fn mat4_linear(m: &[[Self; 4]; 4], v: [Self; 3]) -> [Self; 3] {
        scalar::mat4_linear(m, v)
    }
    /// `a · b`.
    #[inline]
    fn mat4_mul(a: &[[Self; 4]; 4], b: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        scalar::mat4_mul(a, b)
    }
    /// `a · b` for affine `a` and `b`.
    #[inline]
    fn mat4_affine_mul(a: &[[Self; 4]; 4], b: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        scalar::mat4_affine_mul(a, b)
    }
    /// The inverse of a 4×4 matrix.
    #[inline]
    fn mat4_inverse(m: [[Self; 4]; 4]) -> Result<[[Self; 4]; 4], Error> {
        scalar::mat4_inverse(m)
    }
    /// The inverse of a 3×3 matrix.
    #[inline]
    fn mat3_inverse(m: [[Self; 3]; 3]) -> Result<[[Self; 3]; 3], Error> {
        scalar::mat3_inverse(m)
    }
    /// The inverse of an affine 4×4 matrix.
    #[inline]
    fn mat4_affine_inverse(m: [[Self; 4]; 4]) -> Result<Columns4<Self>, Error> {
        scalar::mat4_affine_inverse(m).map(Columns4)
    }
    /// [`mat4_affine_inverse`](Self::mat4_affine_inverse) of a matrix whose last row is
    /// exactly `(0, 0, 0, 1)` (an `Affine3A`'s): a kernel may skip that check.
    #[inline]
    fn affine3a_inverse(m: [[Self; 4]; 4]) -> Result<Columns4<Self>, Error> {
        Self::mat4_affine_inverse(m)
    }
    /// The determinant of a 4×4 matrix.
    #[inline]
    fn mat4_determinant(m: &[[Self; 4]; 4]) -> Self {
        scalar::mat4_determinant(m)
    }
    /// Spherical linear interpolation.
    #[inline]
    fn quat_slerp(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4] {
        scalar::quat_slerp(a, b, t)
    }
    /// `dst[i] = slerp(a[i], b[i], t[i])` over the shortest of the four.
    #[inline]
    fn quat_slerp_batch(a: &[[Self; 4]], b: &[[Self; 4]], t: &[Self], dst: &mut [[Self; 4]]) {
        for (((d, &a), &b), &t) in dst.iter_mut().zip(a).zip(b).zip(t) {
            *d = Self::quat_slerp(a, b, t);
        }
    }
    /// The matrices of a rotation about a point and of its inverse.
    #[inline]
    fn rotation_about(u: [Self; 3], s: Self, c: Self, d: [Self; 3]) -> Option<[[[Self; 4]; 4]; 2]> {
        scalar::rotation_about(u, s, c, d)
    }
    /// The unit quaternion of a rotation matrix.
    #[inline]
    fn quat_from_mat3(m: [[Self; 3]; 3]) -> Result<[Self; 4], Error> {
        scalar::quat_from_mat3(m)
    }
    /// `[−x, −y, −z, w]`: the vector part's signs flipped.
    #[inline]
    fn quat_conjugate(q: [Self; 4]) -> [Self; 4] {
        [-q[0], -q[1], -q[2], q[3]]
    }
    /// The Hamilton product.
    #[inline]
    fn quat_mul(a: [Self; 4], b: [Self; 4]) -> [Self; 4] {
        scalar::quat_mul(a, b)
    }
    /// `dst[i] = M src[i]` over the shorter slice.
    #[inline]
    fn mat4_affine_points(m: &[[Self; 4]; 4], src: &[[Self; 3]], dst: &mut [[Self; 3]]) {
        scalar::mat4_affine_points(m, src, dst)
    }
    /// [`Kernels::mat4_affine_points`] in place.
    #[inline]
    fn mat4_affine_points_in_place(m: &[[Self; 4]; 4], points: &mut [[Self; 3]]) {
        scalar::mat4_affine_points_in_place(m, points)
    }
    /// The transpose of a 4×4 matrix.
    #[inline]
    fn mat4_transpose(m: &[[Self; 4]; 4]) -> [[Self; 4]; 4] {
        scalar::mat4_transpose(m)
    }
}

#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
impl Kernels for f32 {
    sse2_f32::kernels!();
}
#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
impl Kernels for f64 {
    sse2_f64::kernels!();
}
#[cfg(all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math")))]
impl Kernels for f32 {
    neon_f32::kernels!();
}
#[cfg(not(any(
    all(target_arch = "x86_64", not(feature = "scalar-math")),
    all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
)))]
impl Kernels for f32 {}
#[cfg(not(all(target_arch = "x86_64", not(feature = "scalar-math"))))]
impl Kernels for f64 {}
