//! The SSE2 kernels for `f32` on x86-64, where SSE2 is always present. Each computes the
//! same operations in the same order as the scalar reference (`super::scalar`), so the
//! results are bit-identical (tested in `super::tests`).
//!
//! A kernel with a rare path (the scalar code, for what its checks do not decide) brings that
//! path's result into the registers the common result is in, and builds its return value from
//! whole registers: returned through memory, the compiler built results on the stack in pieces
//! and copied them out in loads that straddled those pieces, which the CPU cannot forward.

// Without std, `sqrt` on f32/f64 is `Float::sqrt` (libm's, correctly rounded as std's).
#[cfg_attr(feature = "std", allow(unused_imports))]
use crate::Float as _;

use super::cold;

/// The kernel overrides for `f32`, spliced into its `impl Kernels`.
macro_rules! kernels {
    () => {
        #[inline]
        fn mat4_mul_vec4(m: &[[f32; 4]; 4], v: [f32; 4]) -> [f32; 4] {
            use core::arch::x86_64::*;
            // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
            unsafe {
                let c = [
                    _mm_loadu_ps(m[0].as_ptr()),
                    _mm_loadu_ps(m[1].as_ptr()),
                    _mm_loadu_ps(m[2].as_ptr()),
                    _mm_loadu_ps(m[3].as_ptr()),
                ];
                let r = crate::kernels::sse2_f32::column(&c, v);
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), r);
                out
            }
        }

        #[inline]
        fn mat4_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                let c = [
                    _mm_loadu_ps(a[0].as_ptr()),
                    _mm_loadu_ps(a[1].as_ptr()),
                    _mm_loadu_ps(a[2].as_ptr()),
                    _mm_loadu_ps(a[3].as_ptr()),
                ];
                let mut out = [[0.0f32; 4]; 4];
                for j in 0..4 {
                    _mm_storeu_ps(out[j].as_mut_ptr(), crate::kernels::sse2_f32::column(&c, b[j]));
                }
                out
            }
        }

        #[inline]
        fn mat4_affine_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                let (c, d) = (crate::kernels::sse2_f32::load(a), crate::kernels::sse2_f32::load(b));
                // Each broadcast keeps the column's own lane 3 (its last-row entry, exactly 0 or
                // 1), so lane 3 of a product column is 0·w + 0·w + 0·w (+ 1 for the
                // translation): exactly the last row the scalar code sets, whatever the other
                // lanes hold (∞ and NaN included), with no masking.
                let lin = |v: __m128| {
                    let x = _mm_shuffle_ps::<{ lanes!(0, 0, 0, 3) }>(v, v);
                    let y = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 3) }>(v, v);
                    let z = _mm_shuffle_ps::<{ lanes!(2, 2, 2, 3) }>(v, v);
                    _mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], x), _mm_mul_ps(c[1], y)), _mm_mul_ps(c[2], z))
                };
                crate::kernels::sse2_f32::store(&[
                    lin(d[0]),
                    lin(d[1]),
                    lin(d[2]),
                    _mm_add_ps(lin(d[3]), c[3]),
                ])
            }
        }

        #[inline]
        fn mat4_affine_point(m: &[[f32; 4]; 4], p: [f32; 3]) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: as above. The fourth lane holds row 3 and is dropped.
            unsafe {
                let s = crate::kernels::sse2_f32::linear(
                    m,
                    _mm_set1_ps(p[0]),
                    _mm_set1_ps(p[1]),
                    _mm_set1_ps(p[2]),
                );
                crate::kernels::sse2_f32::first3(_mm_add_ps(s, _mm_loadu_ps(m[3].as_ptr())))
            }
        }

        #[inline]
        fn mat4_linear(m: &[[f32; 4]; 4], v: [f32; 3]) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                crate::kernels::sse2_f32::first3(crate::kernels::sse2_f32::linear(
                    m,
                    _mm_set1_ps(v[0]),
                    _mm_set1_ps(v[1]),
                    _mm_set1_ps(v[2]),
                ))
            }
        }

        #[inline]
        fn vec3_div(v: [f32; 3], s: f32) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: SSE2 is part of x86-64. One division of three lanes (the fourth, a copy,
            // is dropped): the same correctly rounded quotients as three scalar divisions, with
            // a third of their cost on the divider.
            unsafe {
                crate::kernels::sse2_f32::first3(_mm_div_ps(
                    _mm_setr_ps(v[0], v[1], v[2], v[2]),
                    _mm_set1_ps(s),
                ))
            }
        }

        #[inline]
        fn mat4_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::inverse(m) }
        }

        #[inline(always)]
        fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::mat3_inverse(m) }
        }

        #[inline(always)]
        fn rotation_about(u: [f32; 3], s: f32, c: f32, d: [f32; 3]) -> Option<[[[f32; 4]; 4]; 2]> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::rotation_about(u, s, c, d) }
        }

        #[inline(always)]
        fn quat_from_mat3(m: [[f32; 3]; 3]) -> Result<[f32; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::quat_from_mat3(m) }
        }

        #[inline]
        fn mat4_affine_inverse(m: [[f32; 4]; 4]) -> Result<crate::kernels::Columns4<f32>, crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::affine_inverse::<true>(m).map(crate::kernels::Columns4) }
        }

        #[inline]
        fn affine3a_inverse(m: [[f32; 4]; 4]) -> Result<crate::kernels::Columns4<f32>, crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::affine_inverse::<false>(m).map(crate::kernels::Columns4) }
        }

        #[inline]
        fn mat4_determinant(m: &[[f32; 4]; 4]) -> f32 {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::determinant(m) }
        }

        #[inline]
        fn quat_conjugate(q: [f32; 4]) -> [f32; 4] {
            use core::arch::x86_64::*;
            // SAFETY: SSE2 is part of x86-64; an unaligned load of [f32; 4]. One xor of the
            // three sign bits, as `-x` flips them: LLVM split the plain code into scalars.
            unsafe {
                let sign = _mm_castsi128_ps(_mm_setr_epi32(i32::MIN, i32::MIN, i32::MIN, 0));
                core::mem::transmute::<__m128, [f32; 4]>(_mm_xor_ps(_mm_loadu_ps(q.as_ptr()), sign))
            }
        }

        #[inline]
        fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::quat_mul(a, b) }
        }

        #[inline]
        fn quat_slerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::kernels::sse2_f32::quat_slerp(a, b, t) }
        }

        #[inline]
        fn mat4_affine_points(m: &[[f32; 4]; 4], src: &[[f32; 3]], dst: &mut [[f32; 3]]) {
            let n = src.len().min(dst.len());
            // SAFETY: both slices hold at least `n` points, and a `&mut` cannot overlap `src`.
            unsafe {
                crate::kernels::batch::affine_points(m, src.as_ptr().cast(), dst.as_mut_ptr().cast(), n)
            }
        }

        #[inline]
        fn mat4_affine_points_in_place(m: &[[f32; 4]; 4], points: &mut [[f32; 3]]) {
            let p: *mut f32 = points.as_mut_ptr().cast();
            // SAFETY: the kernel allows `src == dst`.
            unsafe { crate::kernels::batch::affine_points(m, p, p, points.len()) }
        }

        #[inline]
        fn mat4_transpose(m: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                let (r0, r1, r2, r3) = (
                    _mm_loadu_ps(m[0].as_ptr()),
                    _mm_loadu_ps(m[1].as_ptr()),
                    _mm_loadu_ps(m[2].as_ptr()),
                    _mm_loadu_ps(m[3].as_ptr()),
                );
                let t0 = _mm_unpacklo_ps(r0, r1);
                let t1 = _mm_unpacklo_ps(r2, r3);
                let t2 = _mm_unpackhi_ps(r0, r1);
                let t3 = _mm_unpackhi_ps(r2, r3);
                crate::kernels::sse2_f32::store(&[
                    _mm_movelh_ps(t0, t1),
                    _mm_movehl_ps(t1, t0),
                    _mm_movelh_ps(t2, t3),
                    _mm_movehl_ps(t3, t2),
                ])
            }
        }
    };
}
pub(super) use kernels;

/// `((c₀·x + c₁·y) + c₂·z) + c₃·w` on four lanes: one column of a product.
#[inline(always)]
pub(crate) unsafe fn column(c: &[core::arch::x86_64::__m128; 4], v: [f32; 4]) -> core::arch::x86_64::__m128 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let s = _mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(v[0])), _mm_mul_ps(c[1], _mm_set1_ps(v[1])));
        let s = _mm_add_ps(s, _mm_mul_ps(c[2], _mm_set1_ps(v[2])));
        _mm_add_ps(s, _mm_mul_ps(c[3], _mm_set1_ps(v[3])))
    }
}

/// `(c₀·x + c₁·y) + c₂·z` on four lanes, the coordinates already broadcast: a vector under
/// the first three columns of a column-major matrix.
#[inline(always)]
pub(crate) unsafe fn linear(
    m: &[[f32; 4]; 4],
    x: core::arch::x86_64::__m128,
    y: core::arch::x86_64::__m128,
    z: core::arch::x86_64::__m128,
) -> core::arch::x86_64::__m128 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; each column is four f32 in bounds of `m`.
    unsafe {
        let s = _mm_add_ps(
            _mm_mul_ps(_mm_loadu_ps(m[0].as_ptr()), x),
            _mm_mul_ps(_mm_loadu_ps(m[1].as_ptr()), y),
        );
        _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(m[2].as_ptr()), z))
    }
}

/// Lanes 0–2 of a register.
#[inline(always)]
pub(crate) unsafe fn first3(v: core::arch::x86_64::__m128) -> [f32; 3] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the store is to a local array of four f32.
    unsafe {
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), v);
        [out[0], out[1], out[2]]
    }
}

/// The sum of the four lanes (in some order: the sufficient tests that use it allow for any).
#[inline(always)]
unsafe fn hsum(v: core::arch::x86_64::__m128) -> f32 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let s = _mm_add_ps(v, _mm_movehl_ps(v, v));
        _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(s, s)))
    }
}

/// A column-major matrix from its four columns.
#[inline(always)]
pub(crate) unsafe fn store(c: &[core::arch::x86_64::__m128; 4]) -> [[f32; 4]; 4] {
    // SAFETY: the same size, and any bits are valid f32s. A transmute, not four stores into an
    // array: the compiler then moves the value as four vectors (with stores, it split some
    // into scalars on their way into a `Result`).
    unsafe { core::mem::transmute::<[core::arch::x86_64::__m128; 4], [[f32; 4]; 4]>(*c) }
}

/// The four columns of a column-major matrix.
#[inline(always)]
pub(super) unsafe fn load(m: &[[f32; 4]; 4]) -> [core::arch::x86_64::__m128; 4] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads of [f32; 4].
    unsafe {
        [
            _mm_loadu_ps(m[0].as_ptr()),
            _mm_loadu_ps(m[1].as_ptr()),
            _mm_loadu_ps(m[2].as_ptr()),
            _mm_loadu_ps(m[3].as_ptr()),
        ]
    }
}

/// The 3×3 transpose of `v`'s x, y, z lanes (lane 3 of the result holds a copy of another
/// element of `v`).
#[inline(always)]
unsafe fn transpose3(v: &[core::arch::x86_64::__m128; 3]) -> [core::arch::x86_64::__m128; 3] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let (lo, hi) = (_mm_unpacklo_ps(v[0], v[1]), _mm_unpackhi_ps(v[0], v[1]));
        [
            _mm_movelh_ps(lo, v[2]),
            _mm_shuffle_ps::<{ lanes!(2, 3, 1, 1) }>(lo, v[2]),
            _mm_shuffle_ps::<{ lanes!(0, 1, 2, 2) }>(hi, v[2]),
        ]
    }
}

/// The test `scalar::adjugate_accurate` from `rows`, the sums of the squares of each row of
/// a matrix in lanes 0 to N − 1 (for the 3×3 kernels, lane 3 is ignored), and, only where its
/// first part does not decide, the lane sum of `adj_squares()`, the squares of its
/// adjugate's elements.
#[inline(always)]
unsafe fn regular<const N: usize>(
    det: f32,
    rows: core::arch::x86_64::__m128,
    adj_squares: impl FnOnce() -> core::arch::x86_64::__m128,
) -> bool {
    // SAFETY: SSE2 is part of x86-64; a transmute between types of the same size.
    unsafe {
        let r: [f32; 4] = core::mem::transmute(rows);
        crate::kernels::scalar::adjugate_accurate_rows::<N>(det, r, || hsum(adj_squares()))
    }
}

/// The adjugate's rows `[c₁ × c₂, c₂ × c₀, c₀ × c₁]` of the columns `c` (lanes x, y, z), lane
/// for lane `Vector::cross`, and the determinant `c₀ · (c₁ × c₂)` summed `(x + y) + z` as
/// `Vector::dot`: `scalar`'s `mat3_adjugate_det`'s arithmetic. Lane 3 of each row is
/// `a₃b₃ − a₃b₃`.
#[inline(always)]
unsafe fn adjugate_rows(c: &[core::arch::x86_64::__m128; 3]) -> ([core::arch::x86_64::__m128; 3], f32) {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        // a × b = (a·b.yzx − a.yzx·b).yzx.
        let yzx = |v: __m128| _mm_shuffle_ps::<{ lanes!(1, 2, 0, 3) }>(v, v);
        let p = c.map(yzx);
        let cross = |i: usize, j: usize| yzx(_mm_sub_ps(_mm_mul_ps(c[i], p[j]), _mm_mul_ps(p[i], c[j])));
        let r = [cross(1, 2), cross(2, 0), cross(0, 1)];
        let dots = _mm_mul_ps(c[0], r[0]);
        let det = _mm_cvtss_f32(_mm_add_ss(
            _mm_add_ss(dots, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(dots, dots)),
            _mm_movehl_ps(dots, dots),
        ));
        (r, det)
    }
}

/// The twelve 2×2 minors of `Cofactors`, from the columns and with its products and
/// differences: `[(s₀, c₀, s₁, c₁), (s₂, c₂, s₃, c₃), (s₄, c₄, s₅, c₅)]`. Both minors of a
/// column pair `(k, l)`, of rows 0–1 and of rows 2–3, come from one product
/// `cₖ · (c_l.y, c_l.x, c_l.w, c_l.z)`: lane 0 minus lane 1 is `cₖ.x·c_l.y − cₖ.y·c_l.x`, lane
/// 2 minus lane 3 the same of z and w. No transpose (glam's formula needs none either).
#[inline(always)]
unsafe fn column_minors(c: &[core::arch::x86_64::__m128; 4]) -> [core::arch::x86_64::__m128; 3] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let swap = |v: __m128| _mm_shuffle_ps::<{ lanes!(1, 0, 3, 2) }>(v, v);
        let (w1, w2, w3) = (swap(c[1]), swap(c[2]), swap(c[3]));
        // Two pairs' products to (s, c, s', c'): even lanes minus odd lanes.
        let minors = |p: __m128, q: __m128| {
            _mm_sub_ps(
                _mm_shuffle_ps::<{ lanes!(0, 2, 0, 2) }>(p, q),
                _mm_shuffle_ps::<{ lanes!(1, 3, 1, 3) }>(p, q),
            )
        };
        [
            minors(_mm_mul_ps(c[0], w1), _mm_mul_ps(c[0], w2)),
            minors(_mm_mul_ps(c[0], w3), _mm_mul_ps(c[1], w2)),
            minors(_mm_mul_ps(c[1], w3), _mm_mul_ps(c[2], w3)),
        ]
    }
}

/// `Cofactors`' determinant `s₀c₅ − s₁c₄ + s₂c₃ + s₃c₂ − s₄c₁ + s₅c₀`, left to right, from
/// [`column_minors`]: the same products (a NaN's payload aside, as operands swap sides).
#[inline(always)]
unsafe fn minors_det(r: &[core::arch::x86_64::__m128; 3]) -> f32 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let rev = |v: __m128| _mm_shuffle_ps::<{ lanes!(3, 2, 1, 0) }>(v, v);
        // (s₀c₅, c₀s₅, s₁c₄, c₁s₄) and (s₂c₃, c₂s₃, …).
        let t1 = _mm_mul_ps(r[0], rev(r[2]));
        let t2 = _mm_mul_ps(r[1], rev(r[1]));
        let lane = |v: __m128, i: i32| match i {
            1 => _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(v, v),
            _ => _mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(v, v),
        };
        let d = _mm_sub_ss(t1, _mm_movehl_ps(t1, t1));
        let d = _mm_add_ss(_mm_add_ss(d, t2), lane(t2, 1));
        let d = _mm_add_ss(_mm_sub_ss(d, lane(t1, 3)), lane(t1, 1));
        _mm_cvtss_f32(d)
    }
}

/// `scalar::mat4_determinant` for `f32` with SSE2: [`column_minors`] and [`minors_det`].
#[inline(always)]
pub(crate) unsafe fn determinant(m: &[[f32; 4]; 4]) -> f32 {
    // SAFETY: SSE2 is part of x86-64.
    unsafe { minors_det(&column_minors(&load(m))) }
}

/// `scalar::mat3_inverse` for `f32` with SSE2, lane by lane: the same bits and errors.
///
/// The column form, as the scalar code and glam: the inverse's rows are `(cⱼ₊₁ × cⱼ₊₂)/det`,
/// and one transpose packs them into the result's nine floats.
#[inline(always)]
pub(crate) unsafe fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        // The nine floats as elements 0–3, 4–7 and 8, the pieces in which a 36-byte value is
        // copied: a load that straddles two of a copy's stores cannot be forwarded from them
        // (overlapping loads of 0–3, 3–6 and 5–8 made this 4× glam's time where the caller
        // had just copied the matrix). The columns come from these by shuffles; lane 3 of
        // each holds another element.
        let f: [f32; 9] = core::mem::transmute(m);
        let lo = _mm_setr_ps(f[0], f[1], f[2], f[3]);
        let hi = _mm_setr_ps(f[4], f[5], f[6], f[7]);
        let last = _mm_set_ss(f[8]);
        let t = _mm_shuffle_ps::<{ lanes!(3, 3, 0, 1) }>(lo, hi); // f₃ f₃ f₄ f₅
        let c = [
            lo,
            _mm_shuffle_ps::<{ lanes!(1, 2, 3, 3) }>(t, t),
            _mm_shuffle_ps::<{ lanes!(2, 3, 0, 0) }>(hi, last),
        ];
        let (r, det) = adjugate_rows(&c);
        let sq = |x: __m128| _mm_mul_ps(x, x);
        // The rare path's result joins the common one in registers (as rows), not through a
        // copy of the whole `Result` on the stack.
        let a = if regular::<3>(det, _mm_add_ps(_mm_add_ps(sq(c[0]), sq(c[1])), sq(c[2])), || {
            _mm_add_ps(_mm_add_ps(sq(r[0]), sq(r[1])), sq(r[2]))
        }) {
            let rv = _mm_set1_ps(1.0 / det);
            r.map(|x| _mm_mul_ps(x, rv))
        } else {
            // The matrix rebuilt from the registers: passing `m` would keep a copy of it in
            // memory for this call, and the loads above would come from that copy.
            let to_array = |v: __m128| core::mem::transmute::<__m128, [f32; 4]>(v);
            let (l, h) = (to_array(lo), to_array(hi));
            let m = [[l[0], l[1], l[2]], [l[3], h[0], h[1]], [h[2], h[3], _mm_cvtss_f32(last)]];
            let v = cold::mat3_inverse(m)?;
            [0, 1, 2].map(|i| _mm_setr_ps(v[0][i], v[1][i], v[2][i], 0.0))
        };
        // Rows a₀, a₁, a₂ to the column-major nine floats, as two vectors and a scalar kept as
        // values, so that the compiler can store them straight into the result.
        let t = _mm_unpacklo_ps(a[0], a[1]); // a₀ₓ a₁ₓ a₀ᵧ a₁ᵧ
        let x = _mm_shuffle_ps::<{ lanes!(0, 0, 2, 2) }>(a[2], t); // a₂ₓ a₂ₓ a₀ᵧ a₀ᵧ
        let y = _mm_shuffle_ps::<{ lanes!(3, 3, 1, 1) }>(t, a[2]); // a₁ᵧ a₁ᵧ a₂ᵧ a₂ᵧ
        let h = _mm_unpackhi_ps(a[0], a[1]); // a₀z a₁z …
        let v: [f32; 8] = core::mem::transmute([
            _mm_shuffle_ps::<{ lanes!(0, 1, 0, 2) }>(t, x),
            _mm_shuffle_ps::<{ lanes!(0, 2, 0, 1) }>(y, h),
        ]);
        let z = _mm_cvtss_f32(_mm_movehl_ps(a[2], a[2]));
        Ok([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], z]])
    }
}

/// `scalar::mat4_affine_inverse` for `f32` with SSE2, lane by lane: the column cross
/// products and determinant of `scalar::mat3_inverse`, the scaling by `1/det` and the
/// product `−A⁻¹d`, so the same bits. The checks are the sufficient test [`regular`] (which
/// implies a finite `A⁻¹`), an exact last row and a finite `−A⁻¹d`, all decided at once;
/// when any fails, the scalar code decides, errors and all. (The same 3×3 inverse as
/// [`mat3_inverse`].) `ROW`: whether to check the last row (an `Affine3A`'s is exact by
/// construction).
#[inline(always)]
pub(crate) unsafe fn affine_inverse<const ROW: bool>(
    m: [[f32; 4]; 4],
) -> Result<[[f32; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let col = load(&m);
        // The w lanes of r are 0·0 − 0·0 = +0 (or not, when the matrix is not affine: then the
        // last check fails).
        let c = [col[0], col[1], col[2]];
        let (r, det) = adjugate_rows(&c);
        let sq = |v: __m128| _mm_mul_ps(v, v);
        // The rare path's result joins the common one in registers, not through a copy of
        // the whole `Result` on the stack.
        let inv = 'fast: {
            if regular::<3>(det, _mm_add_ps(_mm_add_ps(sq(c[0]), sq(c[1])), sq(c[2])), || {
                _mm_add_ps(_mm_add_ps(sq(r[0]), sq(r[1])), sq(r[2]))
            }) {
                let rv = _mm_set1_ps(1.0 / det);
                // The inverse's rows are `r/det`; its columns by a 3×3 transpose, w lanes set to +0.
                let xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
                let a = transpose3(&r.map(|x| _mm_mul_ps(x, rv))).map(|v| _mm_and_ps(v, xyz));
                let t = col[3];
                let at = _mm_add_ps(
                    _mm_add_ps(
                        _mm_mul_ps(a[0], _mm_shuffle_ps::<{ lanes!(0, 0, 0, 0) }>(t, t)),
                        _mm_mul_ps(a[1], _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(t, t)),
                    ),
                    _mm_mul_ps(a[2], _mm_shuffle_ps::<{ lanes!(2, 2, 2, 2) }>(t, t)),
                );
                // The last row, [c₀w, c₁w, c₂w, c₃w], must be exactly (0, 0, 0, 1), and −A⁻¹d finite
                // (`x − x` is 0 exactly for finite x, NaN otherwise).
                let e3 = _mm_setr_ps(0.0, 0.0, 0.0, 1.0);
                let diff = _mm_sub_ps(at, at);
                let mut bad = _mm_cmpunord_ps(diff, diff);
                if ROW {
                    let w = _mm_movehl_ps(_mm_unpackhi_ps(col[2], col[3]), _mm_unpackhi_ps(col[0], col[1]));
                    bad = _mm_or_ps(_mm_cmpneq_ps(w, e3), bad);
                }
                if _mm_movemask_ps(bad) == 0 {
                    // 0 − A⁻¹d with w = 1 − 0 = 1 (the w lane of `at` is 0·t = +0).
                    let d = _mm_sub_ps(e3, at);
                    break 'fast [a[0], a[1], a[2], d];
                }
            }
            load(&cold::mat4_affine_inverse(m)?)
        };
        Ok(store(&inv))
    }
}

/// `scalar::rotation_about` for `f32` with SSE2, operation for operation, so the
/// same bits: Rodrigues' columns as `(t·u_j)·u + (±s·u, c)` from the same products (`t·x·y`
/// is formed once, as `(t·x)·y`, for both entries that use it), the transpose for the inverse,
/// the translations `d − R d` and `d − Rᵀd` summed as `Matrix3 * Vector` does, and one test
/// of both for overflow.
#[inline(always)]
pub(crate) unsafe fn rotation_about(u: [f32; 3], s: f32, c: f32, d: [f32; 3]) -> Option<[[[f32; 4]; 4]; 2]> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let uv = _mm_setr_ps(u[0], u[1], u[2], 0.0);
        let t = 1.0 - c;
        let tu = _mm_mul_ps(_mm_set1_ps(t), uv); // (tx, ty, tz, 0)
        let bc = |v: __m128, i: i32| match i {
            0 => _mm_shuffle_ps::<{ lanes!(0, 0, 0, 0) }>(v, v),
            1 => _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(v, v),
            _ => _mm_shuffle_ps::<{ lanes!(2, 2, 2, 2) }>(v, v),
        };
        // The symmetric part t·uᵢ·uⱼ by columns: (tx)u, ((tx)y, (ty)y, (ty)z), (tu)z.
        let p0 = _mm_mul_ps(bc(tu, 0), uv);
        let p1 = _mm_mul_ps(
            _mm_shuffle_ps::<{ lanes!(0, 1, 1, 1) }>(tu, tu),
            _mm_shuffle_ps::<{ lanes!(1, 1, 2, 2) }>(uv, uv),
        );
        let p2 = _mm_mul_ps(tu, bc(uv, 2));
        // w = (sx, sy, sz, c) by bits (an addition would turn −0 into +0); the antisymmetric
        // part and the diagonal's c per column, with the subtracted terms negated (a − b is
        // exactly a + (−b)).
        let xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
        let w = _mm_or_ps(_mm_and_ps(_mm_mul_ps(_mm_set1_ps(s), uv), xyz), _mm_setr_ps(0.0, 0.0, 0.0, c));
        let neg = |lane: usize| {
            let mut m = [0i32; 4];
            m[lane] = i32::MIN;
            _mm_castsi128_ps(_mm_setr_epi32(m[0], m[1], m[2], m[3]))
        };
        let a0 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(3, 2, 1, 0) }>(w, w), neg(2)); // (c, sz, −sy)
        let a1 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(2, 3, 0, 0) }>(w, w), neg(0)); // (−sz, c, sx)
        let a2 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(1, 0, 3, 0) }>(w, w), neg(1)); // (sy, −sx, c)
        let r = [_mm_add_ps(p0, a0), _mm_add_ps(p1, a1), _mm_add_ps(p2, a2)].map(|v| _mm_and_ps(v, xyz));
        let rt = transpose3(&r).map(|v| _mm_and_ps(v, xyz));
        let dv = _mm_setr_ps(d[0], d[1], d[2], 0.0);
        // M d = ((c₀x + c₁y) + c₂z), then d − M d; w lanes 0 − 0 = 0.
        let apply = |m: &[__m128; 3]| {
            let s = _mm_add_ps(_mm_mul_ps(m[0], bc(dv, 0)), _mm_mul_ps(m[1], bc(dv, 1)));
            _mm_sub_ps(dv, _mm_add_ps(s, _mm_mul_ps(m[2], bc(dv, 2))))
        };
        let (tr, ti) = (apply(&r), apply(&rt));
        // x − x is 0 exactly for finite x, NaN otherwise.
        let z = _mm_add_ps(_mm_sub_ps(tr, tr), _mm_sub_ps(ti, ti));
        if _mm_movemask_ps(_mm_cmpunord_ps(z, z)) != 0 {
            return None;
        }
        // Lane 3 of both is +0: 1 or-ed in.
        let e3 = _mm_setr_ps(0.0, 0.0, 0.0, 1.0);
        Some([
            store(&[r[0], r[1], r[2], _mm_or_ps(tr, e3)]),
            store(&[rt[0], rt[1], rt[2], _mm_or_ps(ti, e3)]),
        ])
    }
}

/// `scalar::quat_from_mat3` for `f32` with SSE2, operation for operation, so the same
/// bits: the determinant `c₀·(c₁ × c₂)` as `Vector::cross` and `dot` form it, the three
/// differences and sums of the off-diagonal pairs in one subtraction and one addition, the
/// same choice of candidate, and its normalisation as a vector. A determinant that is not
/// positive (the errors) and a squared length that is not a positive normal number go to the
/// scalar code.
#[inline(always)]
pub(crate) unsafe fn quat_from_mat3(m: [[f32; 3]; 3]) -> Result<[f32; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        // Column-major f₀…f₈: f₀ f₄ f₈ on the diagonal. Four consecutive elements each, which
        // the compiler loads as one vector from wherever the matrix is.
        let f: [f32; 9] = core::mem::transmute(m);
        let (c0, c1) = (_mm_setr_ps(f[0], f[1], f[2], f[3]), _mm_setr_ps(f[3], f[4], f[5], f[6]));
        let c2h = _mm_setr_ps(f[5], f[6], f[7], f[8]);
        let c2 = _mm_shuffle_ps::<{ lanes!(1, 2, 3, 3) }>(c2h, c2h);
        // The inverse's determinant; the adjugate's rows it also forms are not used, so not
        // computed.
        let (_, det) = adjugate_rows(&[c0, c1, c2]);
        // Not `det <= 0`: a NaN determinant must go to the scalar code too.
        if det > 0.0 {
            let (m00, m11, m22) = (f[0], f[4], f[8]);
            let trace = m00 + m11 + m22;
            // u = (m₂₁, m₀₂, m₁₀) = (f₅, f₆, f₁), v = (m₁₂, m₂₀, m₀₁) = (f₇, f₂, f₃).
            let u = _mm_shuffle_ps::<{ lanes!(2, 3, 1, 1) }>(c1, c0);
            let t = _mm_shuffle_ps::<{ lanes!(2, 2, 2, 3) }>(c2h, c0);
            let v = _mm_shuffle_ps::<{ lanes!(0, 2, 3, 3) }>(t, t);
            // d = (d₂₁, d₀₂, d₁₀), s = (s₁₂, s₀₂, s₀₁), lane 3 unused.
            let (d, s) = (_mm_sub_ps(u, v), _mm_add_ps(u, v));
            let one = 1.0f32;
            // Each candidate [x, y, z, w] by two or three shuffles of d, s and its diagonal term.
            let q = if trace > m00 && trace > m11 && trace > m22 {
                let t = _mm_shuffle_ps::<{ lanes!(2, 2, 0, 0) }>(d, _mm_set_ss(one + trace));
                _mm_shuffle_ps::<{ lanes!(0, 1, 0, 2) }>(d, t)
            } else if m00 >= m11 && m00 >= m22 {
                let sd = _mm_shuffle_ps::<{ lanes!(1, 1, 0, 0) }>(s, d);
                let q = _mm_shuffle_ps::<{ lanes!(0, 2, 0, 2) }>(s, sd);
                _mm_move_ss(q, _mm_set_ss(one + m00 - m11 - m22))
            } else if m11 >= m22 {
                let t = _mm_shuffle_ps::<{ lanes!(2, 2, 0, 0) }>(s, _mm_set_ss(one + m11 - m00 - m22));
                let sd = _mm_shuffle_ps::<{ lanes!(0, 0, 1, 1) }>(s, d);
                _mm_shuffle_ps::<{ lanes!(0, 2, 0, 2) }>(t, sd)
            } else {
                let t = _mm_shuffle_ps::<{ lanes!(0, 0, 2, 2) }>(_mm_set_ss(one + m22 - m00 - m11), d);
                _mm_shuffle_ps::<{ lanes!(1, 0, 0, 2) }>(s, t)
            };
            // |q|² = (x² + z²) + (y² + w²), as the scalar code sums it; w ≥ 0 by the sign of w.
            let q2 = _mm_mul_ps(q, q);
            let h = _mm_add_ps(q2, _mm_movehl_ps(q2, q2));
            let n2 = _mm_cvtss_f32(_mm_add_ss(h, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(h, h)));
            if crate::Float::is_positive_normal(n2) {
                let w = _mm_cvtss_f32(_mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(q, q));
                let r = _mm_mul_ps(q, _mm_set1_ps(one.copysign(w) / n2.sqrt()));
                return Ok(core::mem::transmute::<__m128, [f32; 4]>(r));
            }
        }
        cold::quat_from_mat3(m)
    }
}

/// The Hamilton product, `[x, y, z, w]`: `((a_w·b + a_x·b₁) + a_y·b₂) + a_z·b₃` where `b₁…b₃`
/// are `b`'s lanes permuted with signs flipped on the inputs, as `scalar::quat_mul` sums them.
#[inline(always)]
pub(crate) unsafe fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let (va, vb) = (_mm_loadu_ps(a.as_ptr()), _mm_loadu_ps(b.as_ptr()));
        let sign = |x: i32, y: i32, z: i32, w: i32| _mm_castsi128_ps(_mm_setr_epi32(x, y, z, w));
        let n = i32::MIN;
        let b1 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(3, 2, 1, 0) }>(vb, vb), sign(0, n, 0, n));
        let b2 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(2, 3, 0, 1) }>(vb, vb), sign(0, 0, n, n));
        let b3 = _mm_xor_ps(_mm_shuffle_ps::<{ lanes!(1, 0, 3, 2) }>(vb, vb), sign(n, 0, 0, n));
        let ax = _mm_shuffle_ps::<{ lanes!(0, 0, 0, 0) }>(va, va);
        let ay = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(va, va);
        let az = _mm_shuffle_ps::<{ lanes!(2, 2, 2, 2) }>(va, va);
        let aw = _mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(va, va);
        let s = _mm_add_ps(_mm_mul_ps(aw, vb), _mm_mul_ps(ax, b1));
        let s = _mm_add_ps(s, _mm_mul_ps(ay, b2));
        let s = _mm_add_ps(s, _mm_mul_ps(az, b3));
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), s);
        out
    }
}

/// `scalar::quat_slerp` for `f32` with SSE2, operation for operation, so the same bits:
/// `|a ∓ b|²` side by side in two lanes (each summed `(x² + z²) + (y² + w²)`), the arctangent
/// by the same scalar `f64` code, both `sinc` polynomials in the lanes of one vector, and the
/// weighted sum and its normalisation as vectors. Inputs the scalar code sends elsewhere
/// (non-finite or tiny lengths, `sinc` arguments beyond π/2, which need `sin`) and lengths
/// whose sum overflows go to the scalar code.
#[inline(always)]
pub(crate) unsafe fn quat_slerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let (va, vb) = (_mm_loadu_ps(a.as_ptr()), _mm_loadu_ps(b.as_ptr()));
        let (d, s) = (_mm_sub_ps(va, vb), _mm_add_ps(va, vb));
        let (d2, s2) = (_mm_mul_ps(d, d), _mm_mul_ps(s, s));
        let lo = _mm_unpacklo_ps(d2, s2); // [x²₋, x²₊, y²₋, y²₊]
        let hi = _mm_unpackhi_ps(d2, s2); // [z²₋, z²₊, w²₋, w²₊]
        // (x² + z²) + (y² + w²) in lanes 0 (a − b) and 1 (a + b).
        let u = _mm_add_ps(lo, hi);
        let l = _mm_add_ps(u, _mm_movehl_ps(u, u));
        let l1 = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(l, l);
        let (lm, lp) = (_mm_cvtss_f32(l), _mm_cvtss_f32(l1));
        // With both finite (a NaN or infinity makes the sum fail), plain min and max are
        // `Float::min` and `Float::max`.
        let (y2, x2) = (_mm_cvtss_f32(_mm_min_ss(l, l1)), _mm_cvtss_f32(_mm_max_ss(l, l1)));
        let half_pi = core::f64::consts::FRAC_PI_2 as f32;
        if lm + lp < f32::INFINITY && crate::Float::is_positive_normal(x2) {
            let theta = 2.0 * crate::kernels::scalar::atan_sqrt(f64::from(y2), f64::from(x2)) as f32;
            let (k0, k1) = (1.0 - t, t);
            let (x0, x1) = (k0 * theta, k1 * theta);
            if x0.abs() <= half_pi && x1.abs() <= half_pi {
                // Estrin's scheme on [x0², x1²], as `quat::estrin` with the first eight terms.
                let c = |i: usize| _mm_set1_ps(crate::kernels::scalar::SINC[i] as f32);
                let xv = _mm_setr_ps(x0, x1, x0, x1);
                let x2v = _mm_mul_ps(xv, xv);
                let pair = |i: usize| _mm_add_ps(c(i), _mm_mul_ps(c(i + 1), x2v));
                let x4v = _mm_mul_ps(x2v, x2v);
                let lo = _mm_add_ps(pair(0), _mm_mul_ps(pair(2), x4v));
                let hi = _mm_add_ps(pair(4), _mm_mul_ps(pair(6), x4v));
                let sinc = _mm_add_ps(lo, _mm_mul_ps(hi, _mm_mul_ps(x4v, x4v)));
                // [(1 − t)·sinc₀, (t·sinc₁)·(±1)]: b's sign for the shorter arc on its weight.
                let sign = _mm_setr_ps(1.0, 1.0f32.copysign(lp - lm), 1.0, 1.0);
                let w = _mm_mul_ps(_mm_mul_ps(_mm_setr_ps(k0, k1, k0, k1), sinc), sign);
                let q = _mm_add_ps(
                    _mm_mul_ps(va, _mm_shuffle_ps::<{ lanes!(0, 0, 0, 0) }>(w, w)),
                    _mm_mul_ps(vb, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(w, w)),
                );
                // |q|² = (x² + z²) + (y² + w²), then q·(1/|q|).
                let q2 = _mm_mul_ps(q, q);
                let h = _mm_add_ps(q2, _mm_movehl_ps(q2, q2));
                let n = _mm_cvtss_f32(_mm_add_ss(h, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(h, h)));
                // A zero, subnormal or infinite |q|² (inputs far from unit length, or zero):
                // the scalar code's rescaled path.
                if !crate::Float::is_positive_normal(n) {
                    return cold::quat_slerp(a, b, t);
                }
                let r = 1.0 / n.sqrt();
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), _mm_mul_ps(q, _mm_set1_ps(r)));
                return out;
            }
        }
        cold::quat_slerp(a, b, t)
    }
}

/// `scalar::mat4_inverse` for `f32` with SSE2, operation for operation: the same 2×2
/// minors, determinant and adjugate sums, lane by lane, so the same bits; when the sufficient
/// test [`regular`] does not pass, the scalar code decides. Signs are applied to the inputs
/// (`(−a)·b` is exactly `−(a·b)`), never to a sum, so even the sign of a zero agrees.
#[inline(always)]
pub(crate) unsafe fn inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let col = load(&m);
        let r = column_minors(&col);
        let det = minors_det(&r);

        // Adjugate rows: ((A·M1) − (B·M2)) + (C·M3), with A, B, C columns in lane order
        // (1, 0, 3, 2) and the signs of alternate lanes flipped on the inputs.
        let swap = |x: __m128| _mm_shuffle_ps::<{ lanes!(1, 0, 3, 2) }>(x, x);
        let odd = _mm_castsi128_ps(_mm_setr_epi32(0, i32::MIN, 0, i32::MIN));
        let even = _mm_castsi128_ps(_mm_setr_epi32(i32::MIN, 0, i32::MIN, 0));
        let k = [swap(col[0]), swap(col[1]), swap(col[2]), swap(col[3])];
        // (cᵢ, cᵢ, sᵢ, sᵢ) from the minors' (s, c) lanes.
        let pair = |i: usize| match i % 2 {
            0 => _mm_shuffle_ps::<{ lanes!(1, 1, 0, 0) }>(r[i / 2], r[i / 2]),
            _ => _mm_shuffle_ps::<{ lanes!(3, 3, 2, 2) }>(r[i / 2], r[i / 2]),
        };
        let adj_row = |sign: __m128, a: usize, b: usize, cc: usize, m1: usize, m2: usize, m3: usize| {
            let (va, vb, vc) = (_mm_xor_ps(k[a], sign), _mm_xor_ps(k[b], sign), _mm_xor_ps(k[cc], sign));
            _mm_add_ps(
                _mm_sub_ps(_mm_mul_ps(va, pair(m1)), _mm_mul_ps(vb, pair(m2))),
                _mm_mul_ps(vc, pair(m3)),
            )
        };
        let r0 = adj_row(odd, 1, 2, 3, 5, 4, 3);
        let r1 = adj_row(even, 0, 2, 3, 5, 2, 1);
        let r2 = adj_row(odd, 0, 1, 3, 4, 2, 0);
        let r3 = adj_row(even, 0, 1, 2, 3, 1, 0);
        let sq = |x: __m128| _mm_mul_ps(x, x);
        if !regular::<4>(
            det,
            _mm_add_ps(_mm_add_ps(_mm_add_ps(sq(col[0]), sq(col[1])), sq(col[2])), sq(col[3])),
            || _mm_add_ps(_mm_add_ps(_mm_add_ps(sq(r0), sq(r1)), sq(r2)), sq(r3)),
        ) {
            // Joins the common path in registers, not through a copy of the whole `Result`.
            return Ok(store(&load(&cold::mat4_inverse(m)?)));
        }
        // The adjugate is built from rows; transpose to columns.
        let t0 = _mm_unpacklo_ps(r0, r1);
        let t1 = _mm_unpacklo_ps(r2, r3);
        let t2 = _mm_unpackhi_ps(r0, r1);
        let t3 = _mm_unpackhi_ps(r2, r3);
        let adj =
            [_mm_movelh_ps(t0, t1), _mm_movehl_ps(t1, t0), _mm_movelh_ps(t2, t3), _mm_movehl_ps(t3, t2)];

        let rv = _mm_set1_ps(1.0 / det);
        Ok(store(&adj.map(|x| _mm_mul_ps(x, rv))))
    }
}
