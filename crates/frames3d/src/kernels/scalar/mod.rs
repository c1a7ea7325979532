//! The scalar reference: every kernel in plain arithmetic, generic over [`Float`], on arrays.
//!
//! The order of every operation is part of the contract: the SIMD backends compute the same
//! operations in the same order, lane by lane, so their results are the same bits (tested in
//! `kernels/tests.rs`). Nothing here knows the crate's types; they call down into it.

mod inverse;
mod quat;
mod rotation;

// The SIMD backends use these; without them (`scalar-math`, other targets) they are unused.
#[cfg_attr(not(all(target_arch = "x86_64", not(feature = "scalar-math"))), allow(unused_imports))]
pub(crate) use inverse::{
    Cofactors, adjugate_accurate, adjugate_accurate_rows, mat3_determinant, mat3_inverse,
    mat4_affine_inverse, mat4_determinant, mat4_inverse,
};
pub(crate) use inverse::{exponent, largest, times_pow2};
#[cfg_attr(not(all(target_arch = "x86_64", not(feature = "scalar-math"))), allow(unused_imports))]
pub(crate) use quat::{
    ATAN_Q, PI_4_LO, SINC, atan_octant_f64, atan_sqrt, nlerp_rescaled, quat_from_mat3, quat_slerp,
};
pub(crate) use rotation::{rodrigues_unit, rotation_about};

use crate::Float;

/// `m · v` for a column-major 4×4 matrix, as `((c₀x + c₁y) + c₂z) + c₃w`.
#[inline]
pub(crate) fn mat4_mul_vec4<F: Float>(m: &[[F; 4]; 4], v: [F; 4]) -> [F; 4] {
    let [c0, c1, c2, c3] = m;
    let [x, y, z, w] = v;
    [
        c0[0] * x + c1[0] * y + c2[0] * z + c3[0] * w,
        c0[1] * x + c1[1] * y + c2[1] * z + c3[1] * w,
        c0[2] * x + c1[2] * y + c2[2] * z + c3[2] * w,
        c0[3] * x + c1[3] * y + c2[3] * z + c3[3] * w,
    ]
}

/// `v / s`, each coordinate divided (correctly rounded, unlike a product with `1/s`).
#[inline]
pub(crate) fn vec3_div<F: Float>(v: [F; 3], s: F) -> [F; 3] {
    v.map(|c| c / s)
}

/// `M p` for the point `p` of an affine `M`: `((c₀x + c₁y) + c₂z) + c₃`, three rows.
#[inline]
pub(crate) fn mat4_affine_point<F: Float>(m: &[[F; 4]; 4], p: [F; 3]) -> [F; 3] {
    let [c0, c1, c2, c3] = m;
    let [x, y, z] = p;
    [
        c0[0] * x + c1[0] * y + c2[0] * z + c3[0],
        c0[1] * x + c1[1] * y + c2[1] * z + c3[1],
        c0[2] * x + c1[2] * y + c2[2] * z + c3[2],
    ]
}

/// `M v` for the vector `v` (w = 0): `(c₀x + c₁y) + c₂z`, three rows.
#[inline]
pub(crate) fn mat4_linear<F: Float>(m: &[[F; 4]; 4], v: [F; 3]) -> [F; 3] {
    let [c0, c1, c2, _] = m;
    let [x, y, z] = v;
    [c0[0] * x + c1[0] * y + c2[0] * z, c0[1] * x + c1[1] * y + c2[1] * z, c0[2] * x + c1[2] * y + c2[2] * z]
}

/// `a · b` for column-major 4×4 matrices, each column as [`mat4_mul_vec4`].
#[inline]
pub(crate) fn mat4_mul<F: Float>(a: &[[F; 4]; 4], b: &[[F; 4]; 4]) -> [[F; 4]; 4] {
    [mat4_mul_vec4(a, b[0]), mat4_mul_vec4(a, b[1]), mat4_mul_vec4(a, b[2]), mat4_mul_vec4(a, b[3])]
}

/// `a · b` for affine `a` and `b` (last rows `0 0 0 1`): columns `A bⱼ` for `j < 3` and
/// `A b₃ + a₃`, summed as [`mat4_linear`] and [`mat4_affine_point`]; the last row is set to
/// `0 0 0 1`, not computed. A quarter fewer operations than [`mat4_mul`], equal to it wherever
/// that is finite (it adds `a₃·0` terms, which can only change the sign of a zero).
#[inline]
pub(crate) fn mat4_affine_mul<F: Float>(a: &[[F; 4]; 4], b: &[[F; 4]; 4]) -> [[F; 4]; 4] {
    let xyz = |c: &[F; 4]| [c[0], c[1], c[2]];
    let col = |v: [F; 3], w: F| [v[0], v[1], v[2], w];
    [
        col(mat4_linear(a, xyz(&b[0])), F::ZERO),
        col(mat4_linear(a, xyz(&b[1])), F::ZERO),
        col(mat4_linear(a, xyz(&b[2])), F::ZERO),
        col(mat4_affine_point(a, xyz(&b[3])), F::ONE),
    ]
}

/// The transpose of a 4×4 matrix.
#[inline]
pub(crate) fn mat4_transpose<F: Float>(m: &[[F; 4]; 4]) -> [[F; 4]; 4] {
    let [a, b, c, d] = m;
    [[a[0], b[0], c[0], d[0]], [a[1], b[1], c[1], d[1]], [a[2], b[2], c[2], d[2]], [a[3], b[3], c[3], d[3]]]
}

/// The Hamilton product of quaternions stored `[x, y, z, w]`, each component summed as
/// `((a_w·b_i ± a_x·b_j) ± a_y·b_k) ± a_z·b_l`.
#[inline]
pub(crate) fn quat_mul<F: Float>(a: [F; 4], b: [F; 4]) -> [F; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// `dst[i] = M src[i]` for the points of an affine `M`, over the shorter of the two slices,
/// each as [`mat4_affine_point`] computes it.
#[inline]
pub(crate) fn mat4_affine_points<F: Float>(m: &[[F; 4]; 4], src: &[[F; 3]], dst: &mut [[F; 3]]) {
    for (o, p) in dst.iter_mut().zip(src) {
        *o = mat4_affine_point(m, *p);
    }
}

/// [`mat4_affine_points`] in place.
#[inline]
pub(crate) fn mat4_affine_points_in_place<F: Float>(m: &[[F; 4]; 4], points: &mut [[F; 3]]) {
    for p in points.iter_mut() {
        *p = mat4_affine_point(m, *p);
    }
}

/// `a × b`, as `Vector::cross` forms it.
#[inline(always)]
pub(crate) fn cross<F: Float>(a: [F; 3], b: [F; 3]) -> [F; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `a · b`, summed `(x + y) + z` as `Vector::dot`.
#[inline(always)]
pub(crate) fn dot<F: Float>(a: [F; 3], b: [F; 3]) -> F {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// True if no element is infinite or NaN.
#[inline(always)]
pub(crate) fn all_finite<F: Float>(v: &[F]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `√(Σvᵢ²)` where `Σvᵢ²` is zero, subnormal or infinite: `v` scaled by a power of two (its
/// largest component to `[1, 2)`) first and the length scaled back, so it is right wherever it
/// is representable; 0 for a zero `v`, and ∞ or NaN only for a non-finite one.
#[cold]
#[inline(never)]
pub(crate) fn length_rescaled<F: Float>(v: &[F]) -> F {
    let m = largest(v.iter().copied());
    if m == F::ZERO || !all_finite(v) {
        return v.iter().fold(F::ZERO, |s, &x| s + x * x).sqrt();
    }
    let k = exponent(m);
    let s = v.iter().fold(F::ZERO, |s, &x| {
        let y = times_pow2(x, -k);
        s + y * y
    });
    times_pow2(s.sqrt(), k)
}
