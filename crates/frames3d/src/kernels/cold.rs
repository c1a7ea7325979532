//! The scalar reference behind `#[cold]` and `#[inline(never)]`: the SIMD kernels' rare
//! paths (the inputs their sufficient tests do not decide), kept out of the common path's code.

use super::scalar;
use crate::{Error, Float};

#[cold]
#[inline(never)]
pub(super) fn mat3_inverse<F: Float>(m: [[F; 3]; 3]) -> Result<[[F; 3]; 3], Error> {
    scalar::mat3_inverse(m)
}

#[cold]
#[inline(never)]
pub(super) fn mat4_inverse<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    scalar::mat4_inverse(m)
}

#[cold]
#[inline(never)]
pub(super) fn mat4_affine_inverse<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    scalar::mat4_affine_inverse(m)
}

#[cold]
#[inline(never)]
pub(super) fn quat_from_mat3<F: Float>(m: [[F; 3]; 3]) -> Result<[F; 4], Error> {
    scalar::quat_from_mat3(m)
}

#[cold]
#[inline(never)]
pub(super) fn quat_slerp<F: Float>(a: [F; 4], b: [F; 4], t: F) -> [F; 4] {
    scalar::quat_slerp(a, b, t)
}
