//! Rodrigues' matrix, and the rotation about a point with its inverse.

use crate::Float;

/// Rodrigues' matrix (column-major) for the unit axis `u` and the sine and cosine of the
/// angle: `R = c I + s [u]× + (1 − c) u uᵀ`.
#[inline]
pub(crate) fn rodrigues_unit<F: Float>(u: [F; 3], s: F, c: F) -> [[F; 3]; 3] {
    let t = F::ONE - c;
    let [x, y, z] = u;
    let rows = [
        [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, c + t * z * z],
    ];
    core::array::from_fn(|j| core::array::from_fn(|i| rows[i][j]))
}

/// `[[R | d − R d], [Rᵀ | d − Rᵀd]]`, the matrices of the rotation about the point `d` (axis
/// `u`, unit; `s`, `c` the sine and cosine of the angle) and of its inverse, with Rodrigues'
/// `R`; `None` when a translation overflows.
#[inline]
pub(crate) fn rotation_about<F: Float>(u: [F; 3], s: F, c: F, d: [F; 3]) -> Option<[[[F; 4]; 4]; 2]> {
    let r = rodrigues_unit(u, s, c);
    let rt: [[F; 3]; 3] = core::array::from_fn(|j| core::array::from_fn(|i| r[i][j]));
    // d − M d, each row of M d summed as `Matrix3 * Vector`.
    let shift = |m: &[[F; 3]; 3]| {
        let row = |i: usize| m[0][i] * d[0] + m[1][i] * d[1] + m[2][i] * d[2];
        [d[0] - row(0), d[1] - row(1), d[2] - row(2)]
    };
    let (t, ti) = (shift(&r), shift(&rt));
    // R is finite (a unit axis, the sine and cosine of a finite angle): only the translations
    // can overflow, so only they are checked.
    if !(super::all_finite(&t) && super::all_finite(&ti)) {
        return None;
    }
    let z = F::ZERO;
    let affine = |a: &[[F; 3]; 3], v: [F; 3]| {
        [
            [a[0][0], a[0][1], a[0][2], z],
            [a[1][0], a[1][1], a[1][2], z],
            [a[2][0], a[2][1], a[2][2], z],
            [v[0], v[1], v[2], F::ONE],
        ]
    };
    Some([affine(&r, t), affine(&rt, ti)])
}
