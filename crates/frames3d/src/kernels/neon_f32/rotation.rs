//! The rotation about a point and its inverse for `f32` with NEON: the SSE2 kernel's
//! arithmetic (`super::super::sse2_f32::rotation_about`), operation for operation the scalar
//! reference's, so the same bits.

use core::arch::aarch64::*;

use super::{lanes, permute, to_array, transpose};

/// `scalar::rotation_about`: Rodrigues' columns as `(t·u_j)·u + (±s·u, c)` from the same
/// products (`t·x·y` is formed once, as `(t·x)·y`, for both entries that use it), the transpose
/// for the inverse, the translations `d − R d` and `d − Rᵀd` summed as `Matrix3 * Vector` does,
/// and one test of both for overflow.
#[inline(always)]
pub(crate) unsafe fn rotation_about(u: [f32; 3], s: f32, c: f32, d: [f32; 3]) -> Option<[[[f32; 4]; 4]; 2]> {
    // SAFETY: NEON is part of aarch64; loads of four f32 from local arrays.
    unsafe {
        let uv = vld1q_f32([u[0], u[1], u[2], 0.0].as_ptr());
        let tu = vmulq_n_f32(uv, 1.0 - c); // (tx, ty, tz, 0)
        // The symmetric part t·uᵢ·uⱼ by columns: (tx)u, ((tx)y, (ty)y, (ty)z), (tu)z.
        let p0 = vmulq_laneq_f32::<0>(uv, tu);
        let yyz0 = permute(uv, &lanes([1, 1, 2, 3]));
        let p1 = vmulq_f32(vcopyq_laneq_f32::<0, 0>(vdupq_laneq_f32::<1>(tu), tu), yyz0);
        let p2 = vmulq_laneq_f32::<2>(tu, uv);
        // The antisymmetric part and the diagonal's c per column, the subtracted terms negated
        // (a − b is exactly a + (−b)); lane 3 +0, so each sum's lane 3 is +0 too.
        let [sx, sy, sz, _] = to_array(vmulq_n_f32(uv, s));
        let column = |p: float32x4_t, a: [f32; 4]| vaddq_f32(p, vld1q_f32(a.as_ptr()));
        let r0 = column(p0, [c, sz, -sy, 0.0]);
        let r1 = column(p1, [-sz, c, sx, 0.0]);
        let r2 = column(p2, [sy, -sx, c, 0.0]);
        // Rᵀ's column j: element j of each of R's columns, lane 3 +0.
        let [t0, t1, t2, _] = transpose([r0, r1, r2, vdupq_n_f32(0.0)]);
        let rt = [t0, t1, t2];
        // d − M d with M d = (c₀x + c₁y) + c₂z; lane 3 is 0 − 0 = +0.
        let dv = vld1q_f32([d[0], d[1], d[2], 0.0].as_ptr());
        let apply = |m: [float32x4_t; 3]| {
            let s = vaddq_f32(vmulq_laneq_f32::<0>(m[0], dv), vmulq_laneq_f32::<1>(m[1], dv));
            vsubq_f32(dv, vaddq_f32(s, vmulq_laneq_f32::<2>(m[2], dv)))
        };
        let (tr, ti) = (apply([r0, r1, r2]), apply(rt));
        // x − x is 0 exactly for finite x, NaN otherwise.
        let z = vaddq_f32(vsubq_f32(tr, tr), vsubq_f32(ti, ti));
        if vminvq_u32(vceqq_f32(z, z)) == 0 {
            return None;
        }
        let (tr, ti) = (vsetq_lane_f32::<3>(1.0, tr), vsetq_lane_f32::<3>(1.0, ti));
        Some([
            [to_array(r0), to_array(r1), to_array(r2), to_array(tr)],
            [to_array(rt[0]), to_array(rt[1]), to_array(rt[2]), to_array(ti)],
        ])
    }
}
