//! The determinant and the inverses for `f32` with NEON: the SSE2 kernels' arithmetic
//! (`super::super::sse2_f32`), lane by lane the scalar reference's, so the same bits; where
//! their sufficient test does not decide, the scalar code does (`super::super::cold`).

use core::arch::aarch64::*;

use super::{lanes, load, permute, to_array, transpose};
use crate::kernels::{Columns4, cold, scalar};

/// `((v₀² + v₁²) + v₂²) + …`, lane by lane: a row's sum of squares in each lane when `v` are
/// a matrix's columns (the order of `scalar::row_squares`).
#[inline(always)]
unsafe fn squares(v: &[float32x4_t]) -> float32x4_t {
    // SAFETY: NEON is part of aarch64.
    unsafe { v[1..].iter().fold(vmulq_f32(v[0], v[0]), |s, &x| vaddq_f32(s, vmulq_f32(x, x))) }
}

/// The columns of a 3×3 matrix (lane 3 of each another element, or 0), and its elements 0–3
/// and 4–7 as loaded: the nine floats read as three pieces, the ones in which a 36-byte value
/// is copied.
#[inline(always)]
pub(super) unsafe fn columns3(m: &[[f32; 3]; 3]) -> ([float32x4_t; 3], float32x4_t, float32x4_t) {
    // SAFETY: NEON is part of aarch64; the loads read elements 0–3, 4–7 and 8 of the nine.
    unsafe {
        let f = m.as_flattened();
        let (lo, hi) = (vld1q_f32(f.as_ptr()), vld1q_f32(f[4..].as_ptr()));
        let last = vld1q_lane_f32::<0>(&f[8], vdupq_n_f32(0.0));
        ([lo, vextq_f32::<3>(lo, hi), vextq_f32::<2>(hi, last)], lo, hi)
    }
}

/// The test `scalar::adjugate_accurate` from `rows`, the sums of the squares of each row of a
/// matrix in lanes 0 to N − 1 (lane 3 ignored for N = 3), and, only where its first part does
/// not decide, the lane sum of `adj_squares()` (in any order: the test allows for it).
#[inline(always)]
unsafe fn regular<const N: usize>(
    det: f32,
    rows: float32x4_t,
    adj_squares: impl FnOnce() -> float32x4_t,
) -> bool {
    // SAFETY: NEON is part of aarch64.
    unsafe { scalar::adjugate_accurate_rows::<N>(det, to_array(rows), || vaddvq_f32(adj_squares())) }
}

/// The twelve 2×2 minors of `scalar::Cofactors` from the columns, with its products and
/// differences: `[(s₀, c₀, s₁, c₁), (s₂, c₂, s₃, c₃), (s₄, c₄, s₅, c₅)]`, each pair's two minors
/// from one product `cₖ · (c_l.y, c_l.x, c_l.w, c_l.z)`, even lanes minus odd lanes.
#[inline(always)]
unsafe fn column_minors(c: &[float32x4_t; 4]) -> [float32x4_t; 3] {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let (w1, w2, w3) = (vrev64q_f32(c[1]), vrev64q_f32(c[2]), vrev64q_f32(c[3]));
        let minors = |p: float32x4_t, q: float32x4_t| vsubq_f32(vuzp1q_f32(p, q), vuzp2q_f32(p, q));
        [
            minors(vmulq_f32(c[0], w1), vmulq_f32(c[0], w2)),
            minors(vmulq_f32(c[0], w3), vmulq_f32(c[1], w2)),
            minors(vmulq_f32(c[1], w3), vmulq_f32(c[2], w3)),
        ]
    }
}

/// `Cofactors`' determinant `s₀c₅ − s₁c₄ + s₂c₃ + s₃c₂ − s₄c₁ + s₅c₀`, left to right, from
/// [`column_minors`]: the same products (a NaN's payload aside, as operands swap sides).
#[inline(always)]
unsafe fn minors_det(r: &[float32x4_t; 3]) -> f32 {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        // (s₀c₅, c₀s₅, s₁c₄, c₁s₄) and (s₂c₃, c₂s₃, …).
        let t1 = to_array(vmulq_f32(r[0], permute(r[2], &lanes([3, 2, 1, 0]))));
        let t2 = to_array(vmulq_f32(r[1], permute(r[1], &lanes([3, 2, 1, 0]))));
        ((((t1[0] - t1[2]) + t2[0]) + t2[1]) - t1[3]) + t1[1]
    }
}

/// `scalar::mat4_determinant`: [`column_minors`] and [`minors_det`].
#[inline(always)]
pub(crate) unsafe fn determinant(m: &[[f32; 4]; 4]) -> f32 {
    // SAFETY: NEON is part of aarch64.
    unsafe { minors_det(&column_minors(&load(m))) }
}

/// `scalar::mat4_inverse`: the same minors, determinant and adjugate sums, lane by lane; the
/// scalar code where [`regular`] does not pass. Signs are applied to the inputs
/// (`(−a)·b` is exactly `−(a·b)`), never to a sum, so even the sign of a zero agrees.
#[inline(always)]
pub(crate) unsafe fn inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let col = load(&m);
        let r = column_minors(&col);
        let det = minors_det(&r);
        // The adjugate's rows with their lane pairs swapped, u = (x₁, x₀, x₃, x₂) of row x:
        // ((A·M1) − (B·M2)) + (C·M3) with A, B, C columns as loaded (the SSE2 kernel swaps
        // them, and M1…M3 are symmetric under the swap), signs flipped on the inputs; the
        // transpose below undoes the swap.
        let flip = |v: float32x4_t, odd: bool| {
            let n = 0x8000_0000;
            let s = if odd { [0, n, 0, n] } else { [n, 0, n, 0] };
            vreinterpretq_f32_u32(veorq_u32(vreinterpretq_u32_f32(v), vld1q_u32(s.as_ptr())))
        };
        // (cᵢ, cᵢ, sᵢ, sᵢ) from the minors' (s, c) lanes.
        let pair = |i: usize| match i % 2 {
            0 => permute(r[i / 2], &lanes([1, 1, 0, 0])),
            _ => permute(r[i / 2], &lanes([3, 3, 2, 2])),
        };
        let row = |odd: bool, a: usize, b: usize, c: usize, m1: usize, m2: usize, m3: usize| {
            let (va, vb, vc) = (flip(col[a], odd), flip(col[b], odd), flip(col[c], odd));
            vaddq_f32(vsubq_f32(vmulq_f32(va, pair(m1)), vmulq_f32(vb, pair(m2))), vmulq_f32(vc, pair(m3)))
        };
        let u0 = row(false, 1, 2, 3, 5, 4, 3);
        let u1 = row(true, 0, 2, 3, 5, 2, 1);
        let u2 = row(false, 0, 1, 3, 4, 2, 0);
        let u3 = row(true, 0, 1, 2, 3, 1, 0);
        // The rare path's result joins the common one in registers, not through a copy of the
        // whole `Result` on the stack.
        let inv = if regular::<4>(det, squares(&col), || squares(&[u0, u1, u2, u3])) {
            // Column j of the adjugate is element j of each row, element j ^ 1 of each
            // swapped one.
            let t = transpose([u0, u1, u2, u3]);
            let rv = vdupq_n_f32(1.0 / det);
            [t[1], t[0], t[3], t[2]].map(|c| vmulq_f32(c, rv))
        } else {
            load(&cold::mat4_inverse(m)?)
        };
        Ok(core::mem::transmute::<[float32x4_t; 4], [[f32; 4]; 4]>(inv))
    }
}

/// The adjugate's rows `[c₁ × c₂, c₂ × c₀, c₀ × c₁]` of the columns `c` (lanes x, y, z), lane
/// for lane `Vector::cross`, with their lanes rotated: `a × b = (a·b.yzx − a.yzx·b).yzx`, and
/// the last `yzx` is left to the callers' shuffles, which take the lanes they need from these
/// `(z, x, y)` rows as cheaply as from `(x, y, z)` ones. And the determinant `c₀ · (c₁ × c₂)`,
/// summed `(x + y) + z` as `Vector::dot`. Lane 3 of each row is `a₃b₃ − a₃b₃`.
#[inline(always)]
pub(super) unsafe fn adjugate_zxy(c: &[float32x4_t; 3]) -> ([float32x4_t; 3], f32) {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let yzx = |v: float32x4_t| permute(v, &lanes([1, 2, 0, 3]));
        let p = c.map(yzx);
        let cross = |i: usize, j: usize| vsubq_f32(vmulq_f32(c[i], p[j]), vmulq_f32(p[i], c[j]));
        let d = [cross(1, 2), cross(2, 0), cross(0, 1)];
        // c₀ₓ·r₀ₓ, c₀ᵧ·r₀ᵧ, c₀z·r₀z in lanes 1, 2, 0.
        let q = to_array(vmulq_f32(yzx(p[0]), d[0]));
        (d, (q[1] + q[2]) + q[0])
    }
}

/// [`adjugate_zxy`]'s test: its matrix's and its rows' squares.
#[inline(always)]
unsafe fn regular3(det: f32, c: &[float32x4_t; 3], d: &[float32x4_t; 3]) -> bool {
    // SAFETY: NEON is part of aarch64.
    unsafe { regular::<3>(det, squares(c), || squares(d)) }
}

/// `scalar::mat3_inverse`: the inverse's rows are `(cⱼ₊₁ × cⱼ₊₂)/det` ([`adjugate_zxy`]),
/// packed as the nine floats of the columns in two registers and a scalar.
#[inline(always)]
pub(crate) unsafe fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let (c, _, _) = columns3(&m);
        let (d, det) = adjugate_zxy(&c);
        // The rare path's result joins the common one in registers (as rotated rows), not
        // through a copy of the whole `Result` on the stack.
        let a = if regular3(det, &c, &d) {
            let rv = vdupq_n_f32(1.0 / det);
            [vmulq_f32(d[0], rv), vmulq_f32(d[1], rv), vmulq_f32(d[2], rv)]
        } else {
            let v = cold::mat3_inverse(m)?;
            let row = |i: usize| vld1q_f32([v[2][i], v[0][i], v[1][i], 0.0].as_ptr());
            [row(0), row(1), row(2)]
        };
        // Element j of row i is lane j + 1 (mod 3) of aᵢ; the columns' nine floats are
        // (a₀₁ a₁₁ a₂₁ a₀₂) (a₁₂ a₂₂ a₀₀ a₁₀) a₂₀ in lane terms.
        let t = vtrn2q_f32(a[0], a[1]); // a₀₁ a₁₁ a₀₃ a₁₃
        let x = vcopyq_laneq_f32::<3, 2>(vcopyq_laneq_f32::<2, 1>(t, a[2]), a[0]);
        let half = |v: float32x4_t| vreinterpretq_f64_f32(v);
        let y = vextq_f64::<1>(half(vtrn1q_f32(a[1], a[2])), half(vzip1q_f32(a[0], a[1])));
        let v: [f32; 8] = core::mem::transmute([x, vreinterpretq_f32_f64(y)]);
        let z = vgetq_lane_f32::<0>(a[2]);
        Ok([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], z]])
    }
}

/// `scalar::mat4_affine_inverse`: [`adjugate_zxy`] of the linear part, the scaling by `1/det`
/// and the product `−A⁻¹d` (as `Matrix3 * Vector` sums it), so the same bits. The checks, the
/// sufficient test [`regular`] (which implies a finite `A⁻¹`), an exact last row and a finite
/// `−A⁻¹d`, are decided at once; where any fails, the scalar code decides, errors and all.
/// `ROW`: whether to check the last row (an `Affine3A`'s is exact by construction).
#[inline(always)]
pub(crate) unsafe fn affine_inverse<const ROW: bool>(
    m: [[f32; 4]; 4],
) -> Result<Columns4<f32>, crate::Error> {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let col = load(&m);
        let c = [col[0], col[1], col[2]];
        let (d, det) = adjugate_zxy(&c);
        // The rare path's result joins the common one in registers, so that one `Result` is
        // made, not one on each path met through a copy on the stack.
        let inv = 'fast: {
            if regular3(det, &c, &d) {
                let rv = vdupq_n_f32(1.0 / det);
                let (r0, r1, r2) = (vmulq_f32(d[0], rv), vmulq_f32(d[1], rv), vmulq_f32(d[2], rv));
                // The inverse's column j: lane j + 1 (mod 3) of each rotated row, w lanes +0.
                let a = transpose([r0, r1, r2, vdupq_n_f32(0.0)]);
                let a = [a[1], a[2], a[0]];
                let t = col[3];
                let at = vaddq_f32(
                    vaddq_f32(vmulq_laneq_f32::<0>(a[0], t), vmulq_laneq_f32::<1>(a[1], t)),
                    vmulq_laneq_f32::<2>(a[2], t),
                );
                // The last row [c₀w, c₁w, c₂w, c₃w] must be exactly (0, 0, 0, 1), and −A⁻¹d
                // finite (`x − x` is 0 exactly for finite x, NaN otherwise).
                let e3 = vld1q_f32([0.0, 0.0, 0.0, 1.0].as_ptr());
                let diff = vsubq_f32(at, at);
                let mut ok = vceqq_f32(diff, diff);
                if ROW {
                    ok = vandq_u32(ok, vceqq_f32(transpose(col)[3], e3));
                }
                if vminvq_u32(ok) != 0 {
                    // 0 − A⁻¹d with w = 1 − (±0) = 1.
                    break 'fast [a[0], a[1], a[2], vsubq_f32(e3, at)];
                }
            }
            load(&cold::mat4_affine_inverse(m)?)
        };
        Ok(Columns4(inv.map(|v| to_array(v))))
    }
}
