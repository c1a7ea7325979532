//! The SSE2 kernels for `f64` on x86-64: the Mat4, Mat3 and affine inverses, the Mat4
//! determinant, the quaternion from a matrix, slerp and the lecture's rotation about a point.
//! The same operations in the same order as the scalar reference, so the same bits.
//!
//! The quaternion-from-matrix kernel reads its matrix only as pairs at even indices, which a
//! caller's copy of it, sixteen bytes at a time, stored whole: pairs at odd indices straddle
//! two stores, which the CPU cannot forward.

// Without std, `sqrt` on f32/f64 is `Float::sqrt` (libm's, correctly rounded as std's).
#[cfg_attr(feature = "std", allow(unused_imports))]
use crate::Float as _;

use super::cold;

/// The kernel overrides for `f64`, spliced into its `impl Kernels`.
macro_rules! kernels {
    () => {
        #[inline]
        fn mat4_inverse(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::inverse_f64(m) }
        }

        #[inline(always)]
        fn mat3_inverse(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::mat3_inverse_f64(m) }
        }

        #[inline(always)]
        fn mat4_affine_inverse(m: [[f64; 4]; 4]) -> Result<crate::kernels::Columns4<f64>, crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::affine_inverse_f64(m).map(crate::kernels::Columns4) }
        }

        #[inline(always)]
        fn quat_from_mat3(m: [[f64; 3]; 3]) -> Result<[f64; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::quat_from_mat3_f64(m) }
        }

        #[inline(always)]
        fn rotation_about(u: [f64; 3], s: f64, c: f64, d: [f64; 3]) -> Option<[[[f64; 4]; 4]; 2]> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::rotation_about_f64(u, s, c, d) }
        }

        #[inline]
        fn quat_slerp(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::quat_slerp_f64(a, b, t) }
        }

        #[inline]
        fn quat_slerp_batch(a: &[[f64; 4]], b: &[[f64; 4]], t: &[f64], dst: &mut [[f64; 4]]) {
            crate::kernels::slerp_batch::slerp_f64(a, b, t, dst)
        }

        #[inline]
        fn mat4_determinant(m: &[[f64; 4]; 4]) -> f64 {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f64::determinant_f64(m) }
        }

        #[inline]
        fn mat4_affine_points(m: &[[f64; 4]; 4], src: &[[f64; 3]], dst: &mut [[f64; 3]]) {
            let n = src.len().min(dst.len());
            // SAFETY: both slices hold at least `n` points, and a `&mut` cannot overlap `src`.
            unsafe {
                crate::kernels::batch::affine_points_f64(m, src.as_ptr().cast(), dst.as_mut_ptr().cast(), n)
            }
        }

        #[inline]
        fn mat4_affine_points_in_place(m: &[[f64; 4]; 4], points: &mut [[f64; 3]]) {
            let p: *mut f64 = points.as_mut_ptr().cast();
            // SAFETY: one slice, read block by block before each block is written.
            unsafe { crate::kernels::batch::affine_points_f64(m, p, p, points.len()) }
        }
    };
}
pub(super) use kernels;

/// `scalar::quat_slerp` for `f64` with SSE2, operation for operation, so the same bits:
/// [`quat_slerp`]'s steps on pairs. `|a ∓ b|²` side by side in one register (each summed
/// `(x² + z²) + (y² + w²)`), the arctangent by the same scalar code, both `sinc` polynomials
/// (Estrin's scheme on twelve terms, as `quat::estrin`) in the two lanes of one register, and
/// the weighted sum and its normalisation as two pairs. Inputs the scalar code sends
/// elsewhere (an infinite or tiny length, `sinc` arguments beyond π/2) go to the scalar code.
#[inline(always)]
pub(crate) unsafe fn quat_slerp_f64(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f64; 2].
    unsafe {
        let ld = |v: &[f64; 4], i: usize| _mm_loadu_pd(v[i..].as_ptr());
        let (a0, a1, b0, b1) = (ld(&a, 0), ld(&a, 2), ld(&b, 0), ld(&b, 2)); // (x, y), (z, w)
        let sq = |v: __m128d| _mm_mul_pd(v, v);
        let (d0, d1) = (sq(_mm_sub_pd(a0, b0)), sq(_mm_sub_pd(a1, b1)));
        let (s0, s1) = (sq(_mm_add_pd(a0, b0)), sq(_mm_add_pd(a1, b1)));
        // (x² + z², y² + w²) of a − b and of a + b, then the two sums side by side, in the
        // scalar code's order: (x² + z²) + (y² + w²).
        let (ud, us) = (_mm_add_pd(d0, d1), _mm_add_pd(s0, s1));
        let l = _mm_add_pd(_mm_unpacklo_pd(ud, us), _mm_unpackhi_pd(ud, us));
        let (lm, lp) = (_mm_cvtsd_f64(l), _mm_cvtsd_f64(_mm_unpackhi_pd(l, l)));
        // `f64::min` and `max` are `Float`'s (a NaN loses), so NaN input follows the scalar
        // code's path; an infinite length fails the test below, as in `half_angle`.
        let (y2, x2) = (lm.min(lp), lm.max(lp));
        let half_pi = core::f64::consts::FRAC_PI_2;
        if crate::Float::is_positive_normal(x2) {
            let theta = 2.0 * crate::kernels::scalar::atan_octant_f64(y2.sqrt(), x2.sqrt());
            let (k0, k1) = (1.0 - t, t);
            let (x0, x1) = (k0 * theta, k1 * theta);
            if x0.abs() <= half_pi && x1.abs() <= half_pi {
                let c = |i: usize| _mm_set1_pd(crate::kernels::scalar::SINC[i]);
                let xv = _mm_setr_pd(x0, x1);
                let x = _mm_mul_pd(xv, xv);
                let pair = |i: usize| _mm_add_pd(c(i), _mm_mul_pd(c(i + 1), x));
                let x2v = _mm_mul_pd(x, x);
                let quad = |i: usize| _mm_add_pd(pair(i), _mm_mul_pd(pair(i + 2), x2v));
                let x4v = _mm_mul_pd(x2v, x2v);
                let lo = _mm_add_pd(quad(0), _mm_mul_pd(quad(4), x4v));
                let sinc = _mm_add_pd(lo, _mm_mul_pd(quad(8), _mm_mul_pd(x4v, x4v)));
                // [(1 − t)·sinc₀, (t·sinc₁)·(±1)]: b's sign for the shorter arc on its weight.
                let sign = _mm_setr_pd(1.0, 1.0f64.copysign(lp - lm));
                let w = _mm_mul_pd(_mm_mul_pd(_mm_setr_pd(k0, k1), sinc), sign);
                let (wa, wb) = (_mm_unpacklo_pd(w, w), _mm_unpackhi_pd(w, w));
                let q0 = _mm_add_pd(_mm_mul_pd(a0, wa), _mm_mul_pd(b0, wb));
                let q1 = _mm_add_pd(_mm_mul_pd(a1, wa), _mm_mul_pd(b1, wb));
                // |q|² = (x² + z²) + (y² + w²), then q·(1/|q|).
                let h = _mm_add_pd(sq(q0), sq(q1));
                let n = _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
                // A zero, subnormal or infinite |q|² (inputs far from unit length, or zero):
                // the scalar code's rescaled path.
                if !crate::Float::is_positive_normal(n) {
                    return cold::quat_slerp(a, b, t);
                }
                let r = _mm_set1_pd(1.0 / n.sqrt());
                let mut out = [0.0f64; 4];
                _mm_storeu_pd(out.as_mut_ptr(), _mm_mul_pd(q0, r));
                _mm_storeu_pd(out[2..].as_mut_ptr(), _mm_mul_pd(q1, r));
                return out;
            }
        }
        cold::quat_slerp(a, b, t)
    }
}

/// `scalar::mat4_determinant` for `f64` with SSE2: `Cofactors`' twelve 2×2 minors, each
/// `a·b − c·d` as the two lanes of one product `h_j · swap(h_k)` of the columns' (row r, row
/// r + 1) halves, subtracted two minors at a time; the six products `s₀c₅, s₁c₄, …` three
/// multiplies and summed left to right as the scalar code does: the same bits. Nine shuffles a
/// half, where forming each operand by unpacking took twelve (and three more to pair the c's).
#[inline(always)]
pub(crate) unsafe fn determinant_f64(m: &[[f64; 4]; 4]) -> f64 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads of [f64; 2].
    unsafe {
        let swap = |x: __m128d| _mm_shuffle_pd::<1>(x, x);
        // For the rows (r, r + 1) of columns j: h[j] = (a(r, j), a(r + 1, j)), and
        // p(j, k) = h[j]·swap(h[k]) = (a(r, j)·a(r + 1, k), a(r + 1, j)·a(r, k)): the minor
        // (j, k) is its first lane less its second. Two minors' at once: `pair`.
        let products = |h: [__m128d; 4]| {
            let w = [swap(h[1]), swap(h[2]), swap(h[3])];
            let p = move |j: usize, k: usize| _mm_mul_pd(h[j], w[k - 1]);
            let pair = |x: __m128d, y: __m128d| _mm_sub_pd(_mm_unpacklo_pd(x, y), _mm_unpackhi_pd(x, y));
            move |(j, k): (usize, usize), (l, n): (usize, usize)| pair(p(j, k), p(l, n))
        };
        let s = products(m.map(|c| _mm_loadu_pd(c.as_ptr())));
        let c = products(m.map(|c| _mm_loadu_pd(c.as_ptr().add(2))));
        // `Cofactors`' order of minors: (0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3). The c's
        // are paired reversed, (c₅, c₄), (c₃, c₂), (c₁, c₀), so that (s₀c₅, s₁c₄), (s₂c₃,
        // s₃c₂), (s₄c₁, s₅c₀) are three lane-wise products.
        let t = [
            _mm_mul_pd(s((0, 1), (0, 2)), c((2, 3), (1, 3))),
            _mm_mul_pd(s((0, 3), (1, 2)), c((1, 2), (0, 3))),
            _mm_mul_pd(s((1, 3), (2, 3)), c((0, 2), (0, 1))),
        ];
        let (t0, t1) = (_mm_cvtsd_f64(t[0]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[0], t[0])));
        let (t2, t3) = (_mm_cvtsd_f64(t[1]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[1], t[1])));
        let (t4, t5) = (_mm_cvtsd_f64(t[2]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[2], t[2])));
        t0 - t1 + t2 + t3 - t4 + t5
    }
}

/// `scalar::mat4_inverse` for `f64` with SSE2, operation for operation, so the same bits:
/// the same 2×2 minors and determinant (the scalar code's), the adjugate's rows as pairs of
/// two-lane vectors built like the `f32` kernel's (signs on the inputs, never on a sum), and
/// the scaling by `1/det`. Written out because the compiler's own vectorisation of the scalar
/// code varied from build to build (1.1× to 1.9× glam's time for the same source). When the
/// test `scalar::adjugate_accurate` does not pass, the scalar code decides.
#[inline(always)]
pub(crate) unsafe fn inverse_f64(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f64; 2].
    unsafe {
        let cof = crate::kernels::scalar::Cofactors::new(&m);
        let (s, c, det) = (cof.s, cof.c, cof.det);
        // Columns as (rows 0–1, rows 2–3) pairs.
        let col = m.map(|v| (_mm_loadu_pd(v.as_ptr()), _mm_loadu_pd(v.as_ptr().add(2))));
        let sq = |x: __m128d| _mm_mul_pd(x, x);
        let (lo, hi) = col.iter().skip(1).fold((sq(col[0].0), sq(col[0].1)), |(l, h), &(x, y)| {
            (_mm_add_pd(l, sq(x)), _mm_add_pd(h, sq(y)))
        });
        // The rows' sums of squares: lo holds rows 0 and 1, hi rows 2 and 3.
        let sum = _mm_add_pd(lo, hi);
        let f = _mm_cvtsd_f64(_mm_add_sd(sum, _mm_unpackhi_pd(sum, sum)));
        let prod = _mm_mul_pd(lo, hi);
        let p = _mm_cvtsd_f64(_mm_mul_sd(prod, _mm_unpackhi_pd(prod, prod)));
        // Adjugate rows: ((A·M1) − (B·M2)) + (C·M3), A, B, C columns with each pair's lanes
        // swapped and alternate signs flipped on the inputs; M the minors, c in the first pair
        // and s in the second (as the `f32` kernel's lanes).
        let swap = |x: __m128d| _mm_shuffle_pd::<1>(x, x);
        let k = col.map(|(x, y)| (swap(x), swap(y)));
        let odd = _mm_castsi128_pd(_mm_set_epi64x(i64::MIN, 0));
        let even = _mm_castsi128_pd(_mm_set_epi64x(0, i64::MIN));
        let adj_row = |sign: __m128d, ka: usize, kb: usize, kc: usize, m1: usize, m2: usize, m3: usize| {
            let half = |x: fn(&(__m128d, __m128d)) -> __m128d, v: &[f64; 6]| {
                let (va, vb, vc) =
                    (_mm_xor_pd(x(&k[ka]), sign), _mm_xor_pd(x(&k[kb]), sign), _mm_xor_pd(x(&k[kc]), sign));
                _mm_add_pd(
                    _mm_sub_pd(_mm_mul_pd(va, _mm_set1_pd(v[m1])), _mm_mul_pd(vb, _mm_set1_pd(v[m2]))),
                    _mm_mul_pd(vc, _mm_set1_pd(v[m3])),
                )
            };
            (half(|p| p.0, &c), half(|p| p.1, &s))
        };
        let r = [
            adj_row(odd, 1, 2, 3, 5, 4, 3),
            adj_row(even, 0, 2, 3, 5, 2, 1),
            adj_row(odd, 0, 1, 3, 4, 2, 0),
            adj_row(even, 0, 1, 2, 3, 1, 0),
        ];
        let rest = || {
            let g = r.iter().fold(_mm_setzero_pd(), |acc, &(x, y)| _mm_add_pd(acc, _mm_add_pd(sq(x), sq(y))));
            (p, _mm_cvtsd_f64(_mm_add_sd(g, _mm_unpackhi_pd(g, g))))
        };
        if !crate::kernels::scalar::adjugate_accurate::<f64, 4>(det, f, rest) {
            // Loaded into the registers the common result is in, so that both reach the
            // caller's result by the same eight stores (see `mat3_inverse_f64`).
            let a: [f64; 16] = core::mem::transmute(cold::mat4_inverse(m)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            return Ok(core::mem::transmute::<[__m128d; 8], [[f64; 4]; 4]>(core::array::from_fn(|k| {
                p(2 * k)
            })));
        }
        // Rows to columns: column j is (rows 0–1 of lane j, rows 2–3 of lane j).
        let rv = _mm_set1_pd(1.0 / det);
        let out: [__m128d; 8] = core::array::from_fn(|k| {
            let j = k / 2;
            let (x, y) = match (j < 2, k % 2) {
                (true, 0) => (r[0].0, r[1].0),
                (true, _) => (r[2].0, r[3].0),
                (false, 0) => (r[0].1, r[1].1),
                (false, _) => (r[2].1, r[3].1),
            };
            let v = if j % 2 == 0 { _mm_unpacklo_pd(x, y) } else { _mm_unpackhi_pd(x, y) };
            _mm_mul_pd(v, rv)
        });
        Ok(core::mem::transmute::<[__m128d; 8], [[f64; 4]; 4]>(out))
    }
}

/// The adjugate rows' (x, y) pairs, their z's and the determinant of the 3×3 matrix whose
/// column c starts at `f[off[c]]`, as `scalar`'s `mat3_adjugate_det` forms them: the x and y of each
/// row `cⱼ₊₁ × cⱼ₊₂` as one two-lane difference of `Vector::cross`'s products, the z's and
/// the determinant's sum `(x + y) + z` as scalars.
#[inline(always)]
unsafe fn adjugate_f64(f: &[f64], off: [usize; 3]) -> ([core::arch::x86_64::__m128d; 3], [f64; 3], f64) {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        // e(k): element k of the 3×3 matrix in column-major order.
        let e = |k: usize| f[off[k / 3] + k % 3];
        let l = |i: usize| _mm_setr_pd(e(i), e(i + 1));
        let p = |i: usize, j: usize| _mm_setr_pd(e(i), e(j));
        // (x, y) of a × b = (a.y, a.z)·(b.z, b.x) − (a.z, a.x)·(b.y, b.z).
        let xy = |ayz: __m128d, bzx: __m128d, azx: __m128d, byz: __m128d| {
            _mm_sub_pd(_mm_mul_pd(ayz, bzx), _mm_mul_pd(azx, byz))
        };
        let r0 = xy(l(4), p(8, 6), p(5, 3), l(7)); // c₁ × c₂
        let r1 = xy(l(7), p(2, 0), p(8, 6), l(1)); // c₂ × c₀
        let r2 = xy(l(1), p(5, 3), p(2, 0), l(4)); // c₀ × c₁
        let z = [e(3) * e(7) - e(4) * e(6), e(6) * e(1) - e(7) * e(0), e(0) * e(4) - e(1) * e(3)];
        let d = _mm_mul_pd(l(0), r0);
        let det = (_mm_cvtsd_f64(d) + _mm_cvtsd_f64(_mm_unpackhi_pd(d, d))) + e(2) * z[0];
        ([r0, r1, r2], z, det)
    }
}

/// The sum and the product of the rows' sums of squares of the 3×3 matrix whose column c
/// starts at `f[off[c]]` (rows 0 and 1 as one pair, row 2 alone).
#[inline(always)]
unsafe fn row_squares3(f: &[f64], off: [usize; 3]) -> (f64, f64) {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let sq = |i: usize| {
            let v = _mm_setr_pd(f[i], f[i + 1]);
            _mm_mul_pd(v, v)
        };
        let r01 = _mm_add_pd(_mm_add_pd(sq(off[0]), sq(off[1])), sq(off[2]));
        let (r0, r1) = (_mm_cvtsd_f64(r01), _mm_cvtsd_f64(_mm_unpackhi_pd(r01, r01)));
        let z = |c: usize| f[off[c] + 2] * f[off[c] + 2];
        let r2 = (z(0) + z(1)) + z(2);
        ((r0 + r1) + r2, (r0 * r1) * r2)
    }
}

/// The sum of the squares of a 3×3 adjugate's elements, from [`adjugate_f64`]'s pairs and z's.
#[inline(always)]
unsafe fn adj_squares(xy: &[core::arch::x86_64::__m128d; 3], z: &[f64; 3]) -> f64 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let sq = |v: __m128d| _mm_mul_pd(v, v);
        let s = _mm_add_pd(_mm_add_pd(sq(xy[0]), sq(xy[1])), sq(xy[2]));
        (_mm_cvtsd_f64(s) + _mm_cvtsd_f64(_mm_unpackhi_pd(s, s)))
            + ((z[0] * z[0] + z[1] * z[1]) + z[2] * z[2])
    }
}

/// `scalar::mat4_affine_inverse` for `f64` with SSE2, operation for operation, so the same
/// bits: the 3×3 inverse of [`mat3_inverse_f64`] and `0 − A⁻¹d` summed as `Matrix3 * Vector`,
/// the result as eight pairs. The checks are the test `scalar::adjugate_accurate`,
/// an exact last row and a finite translation; when any fails, the scalar code decides, errors
/// and all.
#[inline(always)]
pub(crate) unsafe fn affine_inverse_f64(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        let f: [f64; 16] = core::mem::transmute(m);
        let l = |i: usize| _mm_setr_pd(f[i], f[i + 1]);
        let ([r0, r1, r2], z, det) = adjugate_f64(&f, [0, 4, 8]);
        let (zw0, zw1, zw2, zw3) = (l(2), l(6), l(10), l(14));
        let (sum, product) = row_squares3(&f, [0, 4, 8]);
        // The result's columns as (x, y) and (z, w) pairs. The rare path's result joins the
        // common one in these registers, not through memory (see `mat3_inverse_f64`).
        let v: [__m128d; 8] = 'fast: {
            if crate::kernels::scalar::adjugate_accurate::<f64, 3>(det, sum, || {
                (product, adj_squares(&[r0, r1, r2], &z))
            }) {
                let r = 1.0 / det;
                let rv = _mm_set1_pd(r);
                let zero = _mm_setzero_pd();
                // A⁻¹'s columns are (r₀ⱼ, r₁ⱼ, r₂ⱼ)/det.
                let a = [
                    _mm_mul_pd(_mm_unpacklo_pd(r0, r1), rv),
                    _mm_mul_pd(_mm_unpackhi_pd(r0, r1), rv),
                    _mm_mul_pd(_mm_setr_pd(z[0], z[1]), rv),
                ];
                let r2r = _mm_mul_pd(r2, rv);
                let az = [_mm_unpacklo_pd(r2r, zero), _mm_unpackhi_pd(r2r, zero), _mm_set_sd(z[2] * r)];
                // 0 − ((a₀·dx + a₁·dy) + a₂·dz), the z's in the low lanes of `az` (w: 0·d = 0).
                let (dx, dy, dz) = (_mm_set1_pd(f[12]), _mm_set1_pd(f[13]), _mm_set1_pd(f[14]));
                let sum = |c: [__m128d; 3]| {
                    _mm_add_pd(_mm_add_pd(_mm_mul_pd(c[0], dx), _mm_mul_pd(c[1], dy)), _mm_mul_pd(c[2], dz))
                };
                let one = _mm_set_sd(1.0);
                let txy = _mm_sub_pd(zero, sum(a));
                let tzw = _mm_or_pd(_mm_sub_sd(zero, sum(az)), _mm_unpacklo_pd(zero, one));
                // The last row [c₀w, c₁w, c₂w, c₃w] must be exactly (0, 0, 0, 1) and the
                // translation finite (`x − x` is 0 for finite x, NaN otherwise).
                let w = [_mm_unpackhi_pd(zw0, zw1), _mm_unpackhi_pd(zw2, zw3)];
                let e = _mm_add_pd(_mm_sub_pd(txy, txy), _mm_sub_pd(tzw, tzw));
                let bad = _mm_or_pd(
                    _mm_or_pd(_mm_cmpneq_pd(w[0], zero), _mm_cmpneq_pd(w[1], _mm_unpacklo_pd(zero, one))),
                    _mm_cmpunord_pd(e, e),
                );
                if _mm_movemask_pd(bad) == 0 {
                    break 'fast [a[0], az[0], a[1], az[1], a[2], az[2], txy, tzw];
                }
            }
            // The matrix goes to the rare path rebuilt from registers: passed as `m`, the
            // compiler stored a copy of it for the call ahead of the branch and read the fast
            // path's pairs back from that copy across two stores, which the CPU cannot forward
            // (2.25× glam's time, against 1.5×).
            let q = [0, 2, 4, 6, 8, 10, 12, 14].map(l);
            let a: [f64; 16] = core::mem::transmute(affine_inverse_rare(q)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            [p(0), p(2), p(4), p(6), p(8), p(10), p(12), p(14)]
        };
        Ok(core::mem::transmute::<[__m128d; 8], [[f64; 4]; 4]>(v))
    }
}

/// `scalar::mat3_inverse` for `f64` with SSE2, operation for operation, so the same bits:
/// the x and y of each adjugate row `cⱼ₊₁ × cⱼ₊₂` as one two-lane difference of products
/// (the same products as `Vector::cross`, each lane loaded straight from the nine elements),
/// the z's and the determinant's sum as scalars, and the scaling by `1/det`. Written out
/// because the compiler's own code for the scalar source varied with the build (1.8× glam's
/// time in a small program, 3.7× in the bench binary). When the sufficient test
/// `scalar::adjugate_accurate` does not pass, the scalar code decides.
#[inline(always)]
pub(crate) unsafe fn mat3_inverse_f64(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmute is between types of the same size.
    unsafe {
        // Column-major f₀…f₈: c₀ = (f₀ f₁ f₂), c₁ = (f₃ f₄ f₅), c₂ = (f₆ f₇ f₈).
        let f: [f64; 9] = core::mem::transmute(m);
        let ([r0, r1, r2], z, det) = adjugate_f64(&f, [0, 3, 6]);
        let (sum, product) = row_squares3(&f, [0, 3, 6]);
        // The result's nine elements in column-major order as four pairs and a scalar. The
        // rare path's result joins the common one in these registers: joined through memory,
        // the compiler stored pairs and scalars to the stack and reloaded them as pairs that
        // straddled two stores, which the CPU cannot forward (2.5× glam's time).
        let (v, last) = if crate::kernels::scalar::adjugate_accurate::<f64, 3>(det, sum, || {
            (product, adj_squares(&[r0, r1, r2], &z))
        }) {
            let r = 1.0 / det;
            let rv = _mm_set1_pd(r);
            // The inverse's columns are (r₀ⱼ, r₁ⱼ, r₂ⱼ)/det.
            let v = [
                _mm_unpacklo_pd(r0, r1),
                _mm_shuffle_pd::<0b10>(r2, r0),
                _mm_unpackhi_pd(r1, r2),
                _mm_setr_pd(z[0], z[1]),
            ];
            (v.map(|x| _mm_mul_pd(x, rv)), z[2] * r)
        } else {
            let a: [f64; 9] = core::mem::transmute(cold::mat3_inverse(m)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            ([p(0), p(2), p(4), p(6)], a[8])
        };
        let lo = |v: __m128d| _mm_cvtsd_f64(v);
        let hi = |v: __m128d| _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
        Ok([[lo(v[0]), hi(v[0]), lo(v[1])], [hi(v[1]), lo(v[2]), hi(v[2])], [lo(v[3]), hi(v[3]), last]])
    }
}

/// `scalar::quat_from_mat3` for `f64` with SSE2, operation for operation, so the same
/// bits: the determinant as `Vector::cross` and `dot` form it (the cross product's x and y as
/// one two-lane difference), two of the three differences and sums of the off-diagonal pairs
/// as one two-lane subtraction and addition, the same choice of candidate, and its
/// normalisation. A determinant that is not positive (the errors) and a squared length that is
/// not a positive normal number go to the scalar code.
///
/// The matrix is read as four pairs at even indices and a scalar: reading pairs at odd indices
/// (as the compiled scalar code did) straddles the stores of a caller that has just copied the
/// matrix sixteen bytes at a time, which the CPU cannot forward; that made this 7.7× glam's time
/// in the interleaved harness, against 2.2× where the compiler happened to inline it.
#[inline(always)]
pub(crate) unsafe fn quat_from_mat3_f64(m: [[f64; 3]; 3]) -> Result<[f64; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        // Column-major f₀…f₈: f₀ f₄ f₈ on the diagonal.
        let f: [f64; 9] = core::mem::transmute(m);
        let p = [0, 2, 4, 6].map(|i| _mm_setr_pd(f[i], f[i + 1]));
        let f8 = _mm_set_sd(f[8]);
        let lo = |v: __m128d| _mm_cvtsd_f64(v);
        let hi = |v: __m128d| _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
        let (f0, f1, f2, f3) = (lo(p[0]), hi(p[0]), lo(p[1]), hi(p[1]));
        let (f4, f6, f7) = (lo(p[2]), lo(p[3]), hi(p[3]));
        // (c₁ × c₂)ₓ,ᵧ = (f₄f₈ − f₅f₇, f₅f₆ − f₃f₈), z = f₃f₇ − f₄f₆.
        let k = _mm_sub_pd(
            _mm_mul_pd(p[2], _mm_shuffle_pd::<0b00>(f8, p[3])),
            _mm_mul_pd(_mm_unpackhi_pd(p[2], p[1]), _mm_shuffle_pd::<0b01>(p[3], f8)),
        );
        let kz = f3 * f7 - f4 * f6;
        let dots = _mm_mul_pd(p[0], k);
        let det = (lo(dots) + hi(dots)) + f2 * kz;
        // Not `det <= 0`: a NaN determinant must go to the scalar code too.
        if det > 0.0 {
            let (m00, m11, m22) = (f0, f4, f[8]);
            let trace = m00 + m11 + m22;
            // (d₂₁, d₀₂) = (f₅ − f₇, f₆ − f₂) and (s₁₂, s₀₂) = (f₅ + f₇, f₆ + f₂).
            let (u, v) = (_mm_shuffle_pd::<0b01>(p[2], p[3]), _mm_shuffle_pd::<0b01>(p[3], p[1]));
            let (d, s) = (_mm_sub_pd(u, v), _mm_add_pd(u, v));
            let (d10, s01) = (f1 - f3, f3 + f1);
            let one = 1.0f64;
            let pair = |a: f64, b: f64| _mm_setr_pd(a, b);
            // Each candidate as the pairs (x, y) and (z, w).
            let (xy, zw) = if trace > m00 && trace > m11 && trace > m22 {
                (d, pair(d10, one + trace))
            } else if m00 >= m11 && m00 >= m22 {
                (pair(one + m00 - m11 - m22, s01), pair(hi(s), lo(d)))
            } else if m11 >= m22 {
                (pair(s01, one + m11 - m00 - m22), pair(lo(s), hi(d)))
            } else {
                (_mm_shuffle_pd::<0b01>(s, s), pair(one + m22 - m00 - m11, d10))
            };
            // |q|² = (x² + z²) + (y² + w²), as the scalar code sums it; w ≥ 0 by the sign of w.
            let h = _mm_add_pd(_mm_mul_pd(xy, xy), _mm_mul_pd(zw, zw));
            let n2 = lo(h) + hi(h);
            if crate::Float::is_positive_normal(n2) {
                let r = _mm_set1_pd(one.copysign(hi(zw)) / n2.sqrt());
                return Ok(core::mem::transmute::<[__m128d; 2], [f64; 4]>([
                    _mm_mul_pd(xy, r),
                    _mm_mul_pd(zw, r),
                ]));
            }
        }
        cold::quat_from_mat3(m)
    }
}

/// `scalar::rotation_about` for `f64` with SSE2, operation for operation, so the
/// same bits: each column's rows 0 and 1 of Rodrigues' matrix as one pair `(t·uᵢ)·uⱼ ± s·u_k`
/// (`t·x·y` formed once, as `(t·x)·y`, for both entries that use it), row 2 as another, the
/// transpose by unpacking, the translations `d − R d` and `d − Rᵀd` summed as `Matrix3 *
/// Vector` does, and one test of both for overflow. The two matrices leave as sixteen pairs.
#[inline(always)]
pub(crate) unsafe fn rotation_about_f64(
    u: [f64; 3],
    s: f64,
    c: f64,
    d: [f64; 3],
) -> Option<[[[f64; 4]; 4]; 2]> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmute is between types of the same size.
    unsafe {
        let [x, y, z] = u;
        let t = 1.0 - c;
        let (tx, ty, tz) = (t * x, t * y, t * z);
        let (sx, sy, sz) = (s * x, s * y, s * z);
        let pair = |a: f64, b: f64| _mm_setr_pd(a, b);
        let txy = _mm_setr_pd(tx, ty);
        // Rows 0 and 1 of R's columns, and row 2's first two entries (R₂₀, R₂₁).
        let pz = _mm_mul_pd(txy, _mm_set1_pd(z)); // (tx·z, ty·z)
        let c0 = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(tx), pair(x, y)), pair(c, sz));
        let c1 = _mm_add_pd(_mm_mul_pd(txy, _mm_set1_pd(y)), pair(-sz, c));
        let c2 = _mm_add_pd(pz, pair(sy, -sx));
        let r2 = _mm_add_pd(pz, pair(-sy, sx));
        let r22 = c + tz * z;
        // Rᵀ's columns are R's rows.
        let (t0, t1) = (_mm_unpacklo_pd(c0, c1), _mm_unpackhi_pd(c0, c1));
        let (r02, r12) = (_mm_cvtsd_f64(c2), _mm_cvtsd_f64(_mm_unpackhi_pd(c2, c2)));
        let (r20, r21) = (_mm_cvtsd_f64(r2), _mm_cvtsd_f64(_mm_unpackhi_pd(r2, r2)));
        // M d = ((c₀x + c₁y) + c₂z), then d − M d: rows 0 and 1 of both, then row 2 of both.
        let (dx, dy, dz) = (_mm_set1_pd(d[0]), _mm_set1_pd(d[1]), _mm_set1_pd(d[2]));
        let d01 = pair(d[0], d[1]);
        let apply = |a: __m128d, b: __m128d, c: __m128d, d: __m128d| {
            _mm_sub_pd(d, _mm_add_pd(_mm_add_pd(_mm_mul_pd(a, dx), _mm_mul_pd(b, dy)), _mm_mul_pd(c, dz)))
        };
        let tr = apply(c0, c1, c2, d01);
        let ti = apply(t0, t1, r2, d01);
        let w = apply(pair(r20, r02), pair(r21, r12), _mm_set1_pd(r22), dz); // (t₂, ti₂)
        // x − x is 0 exactly for finite x, NaN otherwise.
        let e = _mm_add_pd(_mm_add_pd(_mm_sub_pd(tr, tr), _mm_sub_pd(ti, ti)), _mm_sub_pd(w, w));
        if _mm_movemask_pd(_mm_cmpunord_pd(e, e)) != 0 {
            return None;
        }
        let (zero, one) = (_mm_setzero_pd(), _mm_set_sd(1.0));
        let low = |v: f64| _mm_set_sd(v);
        Some(core::mem::transmute::<[__m128d; 16], [[[f64; 4]; 4]; 2]>([
            c0,
            _mm_unpacklo_pd(r2, zero),
            c1,
            _mm_unpackhi_pd(r2, zero),
            c2,
            low(r22),
            tr,
            _mm_unpacklo_pd(w, one),
            t0,
            _mm_unpacklo_pd(c2, zero),
            t1,
            _mm_unpackhi_pd(c2, zero),
            r2,
            low(r22),
            ti,
            _mm_unpackhi_pd(w, _mm_set1_pd(1.0)),
        ]))
    }
}

/// The scalar code, for the matrices the `f64` affine kernel's checks do not decide, from the
/// matrix's eight column pairs.
#[cold]
#[inline(never)]
fn affine_inverse_rare(q: [core::arch::x86_64::__m128d; 8]) -> Result<[[f64; 4]; 4], crate::Error> {
    // SAFETY: the same size, and any bits are valid f64s.
    cold::mat4_affine_inverse(unsafe {
        core::mem::transmute::<[core::arch::x86_64::__m128d; 8], [[f64; 4]; 4]>(q)
    })
}
