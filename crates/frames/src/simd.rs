//! SSE2 kernels for `f32` on x86-64, where SSE2 is always present (no run-time detection
//! needed). Each computes the same operations in the same order as the scalar defaults of
//! [`Real`](crate::Real), so the results are bit-identical (tested in `tests/simd.rs`).

/// The `Real` kernel overrides for `f32`, spliced into its `impl Real`.
#[cfg(target_arch = "x86_64")]
macro_rules! sse2_kernels {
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
                let r = crate::simd::column(&c, v);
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
                    _mm_storeu_ps(out[j].as_mut_ptr(), crate::simd::column(&c, b[j]));
                }
                out
            }
        }

        #[inline]
        fn mat4_affine_point(m: &[[f32; 4]; 4], p: [f32; 3]) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: as above. The fourth lane holds row 3 and is dropped.
            unsafe {
                let s = _mm_add_ps(
                    _mm_mul_ps(_mm_loadu_ps(m[0].as_ptr()), _mm_set1_ps(p[0])),
                    _mm_mul_ps(_mm_loadu_ps(m[1].as_ptr()), _mm_set1_ps(p[1])),
                );
                let s = _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(m[2].as_ptr()), _mm_set1_ps(p[2])));
                let s = _mm_add_ps(s, _mm_loadu_ps(m[3].as_ptr()));
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), s);
                [out[0], out[1], out[2]]
            }
        }

        #[inline]
        fn mat4_linear(m: &[[f32; 4]; 4], v: [f32; 3]) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                let s = _mm_add_ps(
                    _mm_mul_ps(_mm_loadu_ps(m[0].as_ptr()), _mm_set1_ps(v[0])),
                    _mm_mul_ps(_mm_loadu_ps(m[1].as_ptr()), _mm_set1_ps(v[1])),
                );
                let s = _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(m[2].as_ptr()), _mm_set1_ps(v[2])));
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), s);
                [out[0], out[1], out[2]]
            }
        }

        #[inline]
        fn mat4_inverse(m: &[[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::inverse(m) }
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
                let mut out = [[0.0f32; 4]; 4];
                _mm_storeu_ps(out[0].as_mut_ptr(), _mm_movelh_ps(t0, t1));
                _mm_storeu_ps(out[1].as_mut_ptr(), _mm_movehl_ps(t1, t0));
                _mm_storeu_ps(out[2].as_mut_ptr(), _mm_movelh_ps(t2, t3));
                _mm_storeu_ps(out[3].as_mut_ptr(), _mm_movehl_ps(t3, t2));
                out
            }
        }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use sse2_kernels;

/// `((c₀·x + c₁·y) + c₂·z) + c₃·w` on four lanes: one column of a product.
#[cfg(target_arch = "x86_64")]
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

/// Shuffle immediate for lanes `[a, b, c, d]`.
#[cfg(target_arch = "x86_64")]
macro_rules! lanes {
    ($a:literal, $b:literal, $c:literal, $d:literal) => {
        ($a | ($b << 2) | ($c << 4) | ($d << 6))
    };
}

/// True if no lane of any vector is infinite or NaN (`x − x` is 0 exactly for finite `x`).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn all_finite(v: &[core::arch::x86_64::__m128; 4]) -> bool {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64.
    unsafe {
        let d = |x: __m128| _mm_sub_ps(x, x);
        let any = _mm_add_ps(_mm_add_ps(d(v[0]), d(v[1])), _mm_add_ps(d(v[2]), d(v[3])));
        _mm_movemask_ps(_mm_cmpunord_ps(any, any)) == 0
    }
}

/// `Matrix4::inverse_scalar` for `f32` with SSE2, operation for operation: the same 2×2
/// minors, determinant, singularity bound and adjugate sums, lane by lane, so the same bits.
/// Signs are applied to the inputs (`(−a)·b` is exactly `−(a·b)`), never to a sum, so even
/// the sign of a zero agrees.
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) unsafe fn inverse(m: &[[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    use crate::Error;
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let col = [
            _mm_loadu_ps(m[0].as_ptr()),
            _mm_loadu_ps(m[1].as_ptr()),
            _mm_loadu_ps(m[2].as_ptr()),
            _mm_loadu_ps(m[3].as_ptr()),
        ];
        if !all_finite(&col) {
            return Err(Error::NonFinite);
        }
        // Rows: row[i] = (a_i0, a_i1, a_i2, a_i3).
        let t0 = _mm_unpacklo_ps(col[0], col[1]);
        let t1 = _mm_unpacklo_ps(col[2], col[3]);
        let t2 = _mm_unpackhi_ps(col[0], col[1]);
        let t3 = _mm_unpackhi_ps(col[2], col[3]);
        let row =
            [_mm_movelh_ps(t0, t1), _mm_movehl_ps(t1, t0), _mm_movelh_ps(t2, t3), _mm_movehl_ps(t3, t2)];

        // The six 2×2 minors of rows (0, 1) and of rows (2, 3), as the scalar code forms them:
        // [p0q1 − q0p1, p0q2 − q0p2, p0q3 − q0p3, p1q2 − q1p2] and [p1q3 − q1p3, p2q3 − q2p3].
        let minors = |p: __m128, q: __m128| -> ([f32; 4], [f32; 4]) {
            let lo = _mm_sub_ps(
                _mm_mul_ps(
                    _mm_shuffle_ps::<{ lanes!(0, 0, 0, 1) }>(p, p),
                    _mm_shuffle_ps::<{ lanes!(1, 2, 3, 2) }>(q, q),
                ),
                _mm_mul_ps(
                    _mm_shuffle_ps::<{ lanes!(0, 0, 0, 1) }>(q, q),
                    _mm_shuffle_ps::<{ lanes!(1, 2, 3, 2) }>(p, p),
                ),
            );
            let hi = _mm_sub_ps(
                _mm_mul_ps(
                    _mm_shuffle_ps::<{ lanes!(1, 2, 1, 2) }>(p, p),
                    _mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(q, q),
                ),
                _mm_mul_ps(
                    _mm_shuffle_ps::<{ lanes!(1, 2, 1, 2) }>(q, q),
                    _mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(p, p),
                ),
            );
            let (mut a, mut b) = ([0.0f32; 4], [0.0f32; 4]);
            _mm_storeu_ps(a.as_mut_ptr(), lo);
            _mm_storeu_ps(b.as_mut_ptr(), hi);
            (a, b)
        };
        let (s_lo, s_hi) = minors(row[0], row[1]);
        let (c_lo, c_hi) = minors(row[2], row[3]);
        let s = [s_lo[0], s_lo[1], s_lo[2], s_lo[3], s_hi[0], s_hi[1]];
        let c = [c_lo[0], c_lo[1], c_lo[2], c_lo[3], c_hi[0], c_hi[1]];
        let det = s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0];

        // Hadamard's bound from the column norms: (((16ε·n₀)·n₁)·n₂)·n₃.
        let sq = |x: __m128| _mm_mul_ps(x, x);
        let norms2 = _mm_add_ps(_mm_add_ps(_mm_add_ps(sq(row[0]), sq(row[1])), sq(row[2])), sq(row[3]));
        let mut n = [0.0f32; 4];
        _mm_storeu_ps(n.as_mut_ptr(), _mm_sqrt_ps(norms2));
        let bound = 16.0 * f32::EPSILON * n[0] * n[1] * n[2] * n[3];
        if det == 0.0 || det.abs() <= bound {
            return Err(Error::Singular);
        }

        // Adjugate rows: ((A·M1) − (B·M2)) + (C·M3), with A, B, C columns in lane order
        // (1, 0, 3, 2) and the signs of alternate lanes flipped on the inputs.
        let swap = |x: __m128| _mm_shuffle_ps::<{ lanes!(1, 0, 3, 2) }>(x, x);
        let odd = _mm_castsi128_ps(_mm_setr_epi32(0, i32::MIN, 0, i32::MIN));
        let even = _mm_castsi128_ps(_mm_setr_epi32(i32::MIN, 0, i32::MIN, 0));
        let k = [swap(col[0]), swap(col[1]), swap(col[2]), swap(col[3])];
        let pair = |ci: usize, si: usize| _mm_setr_ps(c[ci], c[ci], s[si], s[si]);
        let adj_row = |sign: __m128, a: usize, b: usize, cc: usize, m1: usize, m2: usize, m3: usize| {
            let (va, vb, vc) = (_mm_xor_ps(k[a], sign), _mm_xor_ps(k[b], sign), _mm_xor_ps(k[cc], sign));
            _mm_add_ps(
                _mm_sub_ps(_mm_mul_ps(va, pair(m1, m1)), _mm_mul_ps(vb, pair(m2, m2))),
                _mm_mul_ps(vc, pair(m3, m3)),
            )
        };
        let r0 = adj_row(odd, 1, 2, 3, 5, 4, 3);
        let r1 = adj_row(even, 0, 2, 3, 5, 2, 1);
        let r2 = adj_row(odd, 0, 1, 3, 4, 2, 0);
        let r3 = adj_row(even, 0, 1, 2, 3, 1, 0);
        // The adjugate is built from rows; transpose to columns.
        let t0 = _mm_unpacklo_ps(r0, r1);
        let t1 = _mm_unpacklo_ps(r2, r3);
        let t2 = _mm_unpackhi_ps(r0, r1);
        let t3 = _mm_unpackhi_ps(r2, r3);
        let adj =
            [_mm_movelh_ps(t0, t1), _mm_movehl_ps(t1, t0), _mm_movelh_ps(t2, t3), _mm_movehl_ps(t3, t2)];

        let r = 1.0 / det;
        let inv = if r.is_finite() && r.abs() >= f32::MIN_POSITIVE {
            let rv = _mm_set1_ps(r);
            adj.map(|x| _mm_mul_ps(x, rv))
        } else {
            let dv = _mm_set1_ps(det);
            adj.map(|x| _mm_div_ps(x, dv))
        };
        if !all_finite(&inv) {
            return Err(Error::Overflow);
        }
        let mut out = [[0.0f32; 4]; 4];
        for j in 0..4 {
            _mm_storeu_ps(out[j].as_mut_ptr(), inv[j]);
        }
        Ok(out)
    }
}
