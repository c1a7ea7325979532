//! The quaternion of a rotation matrix and slerp for `f32` with NEON: the SSE2 kernels'
//! arithmetic (`super::super::sse2_f32`), operation for operation the scalar reference's, so the
//! same bits; the inputs their checks do not take go to the scalar code (`super::super::cold`).

use core::arch::aarch64::*;

// Without std, `sqrt` on f32/f64 is `Float::sqrt` (libm's, correctly rounded as std's).
#[cfg_attr(feature = "std", allow(unused_imports))]
use crate::Float as _;

use super::inverse::{adjugate_zxy, columns3};
use super::to_array;
use crate::kernels::{cold, scalar};

/// `(x² + z²) + (y² + w²)` of `q`, as the scalar code's slerp and `quat_from_mat3` sum it: the
/// halves added, then the two lanes.
#[inline(always)]
unsafe fn length_squared_pairs(q: float32x4_t) -> f32 {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let (lo, hi) = (vget_low_f32(q), vget_high_f32(q));
        vpadds_f32(vadd_f32(vmul_f32(lo, lo), vmul_f32(hi, hi)))
    }
}

/// `scalar::quat_from_mat3`: the determinant `c₀·(c₁ × c₂)` as `Vector::cross` and `dot` form
/// it, the differences and sums of the off-diagonal pairs in one subtraction and one addition,
/// the same choice of candidate, and its normalisation. A determinant that is not positive (the
/// errors) and a squared length that is not a positive normal number go to the scalar code.
#[inline(always)]
pub(crate) unsafe fn quat_from_mat3(m: [[f32; 3]; 3]) -> Result<[f32; 4], crate::Error> {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        // Column-major f₀…f₈: f₀ f₄ f₈ on the diagonal; lo = f₀…f₃, hi = f₄…f₇.
        let f = m.as_flattened();
        let (c, lo, hi) = columns3(&m);
        // The inverse's determinant; the adjugate's rows it also forms are not used, so not
        // computed.
        let (_, det) = adjugate_zxy(&c);
        // Not `det <= 0`: a NaN determinant must go to the scalar code too.
        if det > 0.0 {
            let (m00, m11, m22) = (f[0], f[4], f[8]);
            let trace = m00 + m11 + m22;
            // u = (m₂₁, m₀₂, m₁₀) = (f₅, f₆, f₁), v = (m₁₂, m₂₀, m₀₁) = (f₇, f₂, f₃).
            let u = vcopyq_laneq_f32::<2, 1>(vextq_f32::<1>(hi, hi), lo);
            let v = vextq_f32::<3>(hi, vextq_f32::<2>(lo, lo));
            // d = (d₂₁, d₀₂, d₁₀), s = (s₁₂, s₀₂, s₀₁), lane 3 unused.
            let (d, s) = (to_array(vsubq_f32(u, v)), to_array(vaddq_f32(u, v)));
            let one = 1.0f32;
            // Each candidate [x, y, z, w], as the scalar code picks it.
            let q = if trace > m00 && trace > m11 && trace > m22 {
                [d[0], d[1], d[2], one + trace]
            } else if m00 >= m11 && m00 >= m22 {
                [one + m00 - m11 - m22, s[2], s[1], d[0]]
            } else if m11 >= m22 {
                [s[2], one + m11 - m00 - m22, s[0], d[1]]
            } else {
                [s[1], s[0], one + m22 - m00 - m11, d[2]]
            };
            let q = vld1q_f32(q.as_ptr());
            let n2 = length_squared_pairs(q);
            if crate::Float::is_positive_normal(n2) {
                // w ≥ 0 by the sign of w, and the normalisation, in one factor.
                let w = vgetq_lane_f32::<3>(q);
                return Ok(to_array(vmulq_n_f32(q, one.copysign(w) / n2.sqrt())));
            }
        }
        cold::quat_from_mat3(m)
    }
}

/// `scalar::quat_slerp`: `|a ∓ b|²` side by side in two lanes (each summed
/// `(x² + z²) + (y² + w²)`), the arctangent by the same scalar `f64` code, both `sinc`
/// polynomials in the two lanes of one register, and the weighted sum and its normalisation as
/// vectors. Inputs the scalar code sends elsewhere (non-finite or tiny lengths, `sinc`
/// arguments beyond π/2, which need `sin`) and lengths whose sum overflows go to the scalar
/// code.
#[inline(always)]
pub(crate) unsafe fn quat_slerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    // SAFETY: NEON is part of aarch64; loads of [f32; 4].
    unsafe {
        let (va, vb) = (vld1q_f32(a.as_ptr()), vld1q_f32(b.as_ptr()));
        let (d, s) = (vsubq_f32(va, vb), vaddq_f32(va, vb));
        let (d2, s2) = (vmulq_f32(d, d), vmulq_f32(s, s));
        // [x²₋, x²₊, y²₋, y²₊] and [z²₋, z²₊, w²₋, w²₊]: each sum, (x² + z²) + (y² + w²), in
        // two lanes.
        let u = vaddq_f32(vzip1q_f32(d2, s2), vzip2q_f32(d2, s2));
        let l = vadd_f32(vget_low_f32(u), vget_high_f32(u));
        let (lm, lp) = (vget_lane_f32::<0>(l), vget_lane_f32::<1>(l));
        // With both finite (a NaN or infinity makes the sum fail), the pairwise min and max
        // are `Float::min` and `Float::max`.
        let (y2, x2) = (vget_lane_f32::<0>(vpmin_f32(l, l)), vget_lane_f32::<0>(vpmax_f32(l, l)));
        let half_pi = core::f64::consts::FRAC_PI_2 as f32;
        if lm + lp < f32::INFINITY && crate::Float::is_positive_normal(x2) {
            let theta = 2.0 * scalar::atan_sqrt(f64::from(y2), f64::from(x2)) as f32;
            let (k0, k1) = (1.0 - t, t);
            let (x0, x1) = (k0 * theta, k1 * theta);
            if x0.abs() <= half_pi && x1.abs() <= half_pi {
                // Estrin's scheme on [x0², x1²], as `quat::estrin` with the first eight terms.
                let c = |i: usize| vdup_n_f32(scalar::SINC[i] as f32);
                let xv = vld1_f32([x0, x1].as_ptr());
                let x2v = vmul_f32(xv, xv);
                let pair = |i: usize| vadd_f32(c(i), vmul_f32(c(i + 1), x2v));
                let x4v = vmul_f32(x2v, x2v);
                let lo = vadd_f32(pair(0), vmul_f32(pair(2), x4v));
                let hi = vadd_f32(pair(4), vmul_f32(pair(6), x4v));
                let sinc = vadd_f32(lo, vmul_f32(hi, vmul_f32(x4v, x4v)));
                // [(1 − t)·sinc₀, (t·sinc₁)·(±1)]: b's sign for the shorter arc on its weight.
                let sign = vld1_f32([1.0, 1.0f32.copysign(lp - lm)].as_ptr());
                let w = vmul_f32(vmul_f32(vld1_f32([k0, k1].as_ptr()), sinc), sign);
                let q = vaddq_f32(vmulq_lane_f32::<0>(va, w), vmulq_lane_f32::<1>(vb, w));
                let n = length_squared_pairs(q);
                // A zero, subnormal or infinite |q|² (inputs far from unit length, or zero):
                // the scalar code's rescaled path.
                if !crate::Float::is_positive_normal(n) {
                    return cold::quat_slerp(a, b, t);
                }
                return to_array(vmulq_n_f32(q, 1.0 / n.sqrt()));
            }
        }
        cold::quat_slerp(a, b, t)
    }
}
