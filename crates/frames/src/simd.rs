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
