//! SSE2 kernels for `f32` (and, for `f64`, the Mat4, Mat3 and affine inverses, the quaternion
//! from a matrix and the lecture's rotation about a point) on x86-64, where
//! SSE2 is always present (no run-time detection needed; only the batch loops also have AVX and
//! AVX2 versions, chosen at run time). Each computes the same operations in the same order as
//! the scalar defaults of [`Real`](crate::Real), so the results are bit-identical (tested in
//! `tests/simd.rs`).
//!
//! A kernel with a rare path (the scalar code, for what its checks do not decide) brings that
//! path's result into the registers the common result is in, and builds its return value from
//! whole registers: returned through memory, the compiler built results on the stack in pieces
//! and copied them out in loads that straddled those pieces, which the CPU cannot forward.
//! For the same reason the `f64` quaternion-from-matrix kernel reads its matrix only as pairs
//! at even indices, which a caller's copy of it, sixteen bytes at a time, stored whole.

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
        fn mat4_affine_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use core::arch::x86_64::*;
            // SAFETY: as above.
            unsafe {
                let c = crate::simd::load(a);
                let lin = |v: &[f32; 4]| {
                    let s =
                        _mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(v[0])), _mm_mul_ps(c[1], _mm_set1_ps(v[1])));
                    _mm_add_ps(s, _mm_mul_ps(c[2], _mm_set1_ps(v[2])))
                };
                // The last row is set, as in the scalar code: lane 3 masked to +0, and 1 or-ed in.
                let xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
                let w = _mm_setr_ps(0.0, 0.0, 0.0, 1.0);
                crate::simd::store(&[
                    _mm_and_ps(lin(&b[0]), xyz),
                    _mm_and_ps(lin(&b[1]), xyz),
                    _mm_and_ps(lin(&b[2]), xyz),
                    _mm_or_ps(_mm_and_ps(_mm_add_ps(lin(&b[3]), c[3]), xyz), w),
                ])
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
        fn vec3_div(v: [f32; 3], s: f32) -> [f32; 3] {
            use core::arch::x86_64::*;
            // SAFETY: SSE2 is part of x86-64. One division of three lanes (the fourth, a copy,
            // is dropped): the same correctly rounded quotients as three scalar divisions, with
            // a third of their cost on the divider.
            unsafe {
                let q = _mm_div_ps(_mm_setr_ps(v[0], v[1], v[2], v[2]), _mm_set1_ps(s));
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), q);
                [out[0], out[1], out[2]]
            }
        }

        #[inline]
        fn mat4_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::inverse(m) }
        }

        #[inline(always)]
        fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::mat3_inverse(m) }
        }

        #[inline(always)]
        fn rotation_about(u: [f32; 3], s: f32, c: f32, d: [f32; 3]) -> Option<[[[f32; 4]; 4]; 2]> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::rotation_about(u, s, c, d) }
        }

        #[inline(always)]
        fn quat_from_mat3(m: [[f32; 3]; 3]) -> Result<[f32; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::quat_from_mat3(m) }
        }

        #[inline]
        fn mat4_affine_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::affine_inverse(m) }
        }

        #[inline]
        fn mat4_determinant(m: &[[f32; 4]; 4]) -> f32 {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::determinant(m) }
        }

        #[inline]
        fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::quat_mul(a, b) }
        }

        #[inline]
        fn quat_slerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::quat_slerp(a, b, t) }
        }

        #[inline]
        fn mat4_affine_points(m: &[[f32; 4]; 4], src: &[[f32; 3]], dst: &mut [[f32; 3]]) {
            let n = src.len().min(dst.len());
            // SAFETY: both slices hold at least `n` points, and a `&mut` cannot overlap `src`.
            unsafe { crate::simd::affine_points(m, src.as_ptr().cast(), dst.as_mut_ptr().cast(), n) }
        }

        #[inline]
        fn mat4_affine_points_in_place(m: &[[f32; 4]; 4], points: &mut [[f32; 3]]) {
            let p: *mut f32 = points.as_mut_ptr().cast();
            // SAFETY: the kernel allows `src == dst`.
            unsafe { crate::simd::affine_points(m, p, p, points.len()) }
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
                crate::simd::store(&[
                    _mm_movelh_ps(t0, t1),
                    _mm_movehl_ps(t1, t0),
                    _mm_movelh_ps(t2, t3),
                    _mm_movehl_ps(t3, t2),
                ])
            }
        }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use sse2_kernels;

/// The `Real` kernel overrides for `f64`, spliced into its `impl Real`.
#[cfg(target_arch = "x86_64")]
macro_rules! sse2_f64_kernels {
    () => {
        #[inline]
        fn mat4_inverse(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::inverse_f64(m) }
        }

        #[inline(always)]
        fn mat3_inverse(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::mat3_inverse_f64(m) }
        }

        #[inline(always)]
        fn mat4_affine_inverse(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::affine_inverse_f64(m) }
        }

        #[inline(always)]
        fn quat_from_mat3(m: [[f64; 3]; 3]) -> Result<[f64; 4], crate::Error> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::quat_from_mat3_f64(m) }
        }

        #[inline(always)]
        fn rotation_about(u: [f64; 3], s: f64, c: f64, d: [f64; 3]) -> Option<[[[f64; 4]; 4]; 2]> {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::rotation_about_f64(u, s, c, d) }
        }

        #[inline]
        fn quat_slerp(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::quat_slerp_f64(a, b, t) }
        }

        #[inline]
        fn mat4_determinant(m: &[[f64; 4]; 4]) -> f64 {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { crate::simd::determinant_f64(m) }
        }

        #[inline]
        fn mat4_affine_points(m: &[[f64; 4]; 4], src: &[[f64; 3]], dst: &mut [[f64; 3]]) {
            let n = src.len().min(dst.len());
            // SAFETY: both slices hold at least `n` points, and a `&mut` cannot overlap `src`.
            unsafe { crate::simd::affine_points_f64(m, src.as_ptr().cast(), dst.as_mut_ptr().cast(), n) }
        }

        #[inline]
        fn mat4_affine_points_in_place(m: &[[f64; 4]; 4], points: &mut [[f64; 3]]) {
            let p: *mut f64 = points.as_mut_ptr().cast();
            // SAFETY: one slice, read block by block before each block is written.
            unsafe { crate::simd::affine_points_f64(m, p, p, points.len()) }
        }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use sse2_f64_kernels;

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

/// The sum of the four lanes (in some order: the sufficient tests that use it allow for any).
#[cfg(target_arch = "x86_64")]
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
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn store(c: &[core::arch::x86_64::__m128; 4]) -> [[f32; 4]; 4] {
    // SAFETY: the same size, and any bits are valid f32s. A transmute, not four stores into an
    // array: the compiler then moves the value as four vectors (with stores, it split some
    // into scalars on their way into a `Result`).
    unsafe { core::mem::transmute::<[core::arch::x86_64::__m128; 4], [[f32; 4]; 4]>(*c) }
}

/// The four columns of a column-major matrix.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn load(m: &[[f32; 4]; 4]) -> [core::arch::x86_64::__m128; 4] {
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
#[cfg(target_arch = "x86_64")]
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

/// The sufficient test `scalar::frobenius_regular` on the lane sum of `squares`, the squares
/// of a matrix's elements (for the 3×3 kernels, lanes may add squares of elements outside the
/// matrix: a larger sum only makes the test stricter).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn regular<const N: usize>(det: f32, squares: core::arch::x86_64::__m128) -> bool {
    // SAFETY: SSE2 is part of x86-64.
    crate::scalar::frobenius_regular::<f32, N>(det, unsafe { hsum(squares) })
}

/// The adjugate's rows `[c₁ × c₂, c₂ × c₀, c₀ × c₁]` of the columns `c` (lanes x, y, z), lane
/// for lane `Vector::cross`, and the determinant `c₀ · (c₁ × c₂)` summed `(x + y) + z` as
/// `Vector::dot`: `Matrix3::adjugate_det`'s arithmetic. Lane 3 of each row is
/// `a₃b₃ − a₃b₃`.
#[cfg(target_arch = "x86_64")]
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
#[cfg(target_arch = "x86_64")]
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
#[cfg(target_arch = "x86_64")]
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

/// `Matrix4::determinant_scalar` for `f32` with SSE2: [`column_minors`] and [`minors_det`].
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn determinant(m: &[[f32; 4]; 4]) -> f32 {
    // SAFETY: SSE2 is part of x86-64.
    unsafe { minors_det(&column_minors(&load(m))) }
}

/// `Matrix3::inverse_scalar` for `f32` with SSE2, lane by lane: the same bits and errors.
///
/// The column form, as the scalar code and glam: the inverse's rows are `(cⱼ₊₁ × cⱼ₊₂)/det`,
/// and one transpose packs them into the result's nine floats.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        // Four consecutive elements each, which the compiler loads as one vector from wherever
        // the matrix is (a pointer load would first copy a by-value matrix to the stack).
        // Lane 3 of each column holds another element.
        let f: [f32; 9] = core::mem::transmute(m);
        let c2 = _mm_setr_ps(f[5], f[6], f[7], f[8]);
        let c = [
            _mm_setr_ps(f[0], f[1], f[2], f[3]),
            _mm_setr_ps(f[3], f[4], f[5], f[6]),
            _mm_shuffle_ps::<{ lanes!(1, 2, 3, 3) }>(c2, c2),
        ];
        let (r, det) = adjugate_rows(&c);
        // Lane 3's squares only add to the sum, which makes the test stricter.
        let sq = |x: __m128| _mm_mul_ps(x, x);
        // The rare path's result joins the common one in registers (as rows), not through a
        // copy of the whole `Result` on the stack.
        let a = if regular::<3>(det, _mm_add_ps(_mm_add_ps(sq(c[0]), sq(c[1])), sq(c[2]))) {
            let rv = _mm_set1_ps(1.0 / det);
            r.map(|x| _mm_mul_ps(x, rv))
        } else {
            let v = mat3_inverse_rare(m)?;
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

/// The scalar code, for the matrices that the kernels' sufficient test does not decide.
#[cold]
#[inline(never)]
fn mat3_inverse_rare(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
    crate::Matrix3 { m }.inverse_scalar().map(|x| x.m)
}

/// `Matrix4::inverse_affine_scalar` for `f32` with SSE2, lane by lane: the column cross
/// products and determinant of `Matrix3::inverse_scalar`, the scaling by `1/det` and the
/// product `−A⁻¹d`, so the same bits. The checks are the sufficient test [`regular`] (which
/// implies a finite `A⁻¹`), an exact last row and a finite `−A⁻¹d`, all decided at once;
/// when any fails, the scalar code decides, errors and all. (The same 3×3 inverse as
/// [`mat3_inverse`].)
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn affine_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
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
            if regular::<3>(det, _mm_add_ps(_mm_add_ps(sq(c[0]), sq(c[1])), sq(c[2]))) {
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
                let w = _mm_movehl_ps(_mm_unpackhi_ps(col[2], col[3]), _mm_unpackhi_ps(col[0], col[1]));
                let e3 = _mm_setr_ps(0.0, 0.0, 0.0, 1.0);
                let diff = _mm_sub_ps(at, at);
                if _mm_movemask_ps(_mm_or_ps(_mm_cmpneq_ps(w, e3), _mm_cmpunord_ps(diff, diff))) == 0 {
                    // 0 − A⁻¹d with w = 1 − 0 = 1 (the w lane of `at` is 0·t = +0).
                    let d = _mm_sub_ps(e3, at);
                    break 'fast [a[0], a[1], a[2], d];
                }
            }
            load(&affine_inverse_rare(m)?)
        };
        Ok(store(&inv))
    }
}

/// The scalar code, for the matrices that the kernels' checks do not decide.
#[cold]
#[inline(never)]
fn affine_inverse_rare(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    crate::Matrix4 { m }.inverse_affine_scalar().map(|x| x.m)
}

/// `Real::rotation_about`'s scalar code for `f32` with SSE2, operation for operation, so the
/// same bits: Rodrigues' columns as `(t·u_j)·u + (±s·u, c)` from the same products (`t·x·y`
/// is formed once, as `(t·x)·y`, for both entries that use it), the transpose for the inverse,
/// the translations `d − R d` and `d − Rᵀd` summed as `Matrix3 * Vector` does, and one test
/// of both for overflow.
#[cfg(target_arch = "x86_64")]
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

/// `Quaternion::from_mat3_scalar` for `f32` with SSE2, operation for operation, so the same
/// bits: the determinant `c₀·(c₁ × c₂)` as `Vector::cross` and `dot` form it, the three
/// differences and sums of the off-diagonal pairs in one subtraction and one addition, the
/// same choice of candidate, and its normalisation as a vector. A determinant that is not
/// positive (the errors) and a squared length that is not a positive normal number go to the
/// scalar code.
#[cfg(target_arch = "x86_64")]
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
        // c₁ × c₂ = (c₁·c₂.yzx − c₁.yzx·c₂).yzx, lane for lane `Vector::cross`.
        let yzx = |v: __m128| _mm_shuffle_ps::<{ lanes!(1, 2, 0, 3) }>(v, v);
        let k = yzx(_mm_sub_ps(_mm_mul_ps(c1, yzx(c2)), _mm_mul_ps(yzx(c1), c2)));
        let dots = _mm_mul_ps(c0, k);
        let det = _mm_cvtss_f32(_mm_add_ss(
            _mm_add_ss(dots, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(dots, dots)),
            _mm_movehl_ps(dots, dots),
        ));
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
            // |q|² = ((w² + x²) + y²) + z², as `Quaternion::dot`; w ≥ 0 by the sign of w.
            let q2 = _mm_mul_ps(q, q);
            let n = _mm_add_ss(_mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(q2, q2), q2);
            let n = _mm_add_ss(n, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(q2, q2));
            let n2 = _mm_cvtss_f32(_mm_add_ss(n, _mm_movehl_ps(q2, q2)));
            if crate::Real::is_positive_normal(n2) {
                let w = _mm_cvtss_f32(_mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(q, q));
                let r = _mm_mul_ps(q, _mm_set1_ps(one.copysign(w) / n2.sqrt()));
                return Ok(core::mem::transmute::<__m128, [f32; 4]>(r));
            }
        }
        quat_from_mat3_rare(m)
    }
}

/// The scalar code, for the matrices the kernels (f32 and f64) leave to it.
#[cold]
#[inline(never)]
fn quat_from_mat3_rare<T: crate::Real>(m: [[T; 3]; 3]) -> Result<[T; 4], crate::Error> {
    let q = crate::Quaternion::try_from_mat3_scalar(crate::Matrix3 { m })?;
    Ok([q.x, q.y, q.z, q.w])
}

/// The Hamilton product, `[x, y, z, w]`: `((a_w·b + a_x·b₁) + a_y·b₂) + a_z·b₃` where `b₁…b₃`
/// are `b`'s lanes permuted with signs flipped on the inputs, as `Real::quat_mul` sums them.
#[cfg(target_arch = "x86_64")]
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

/// `Quaternion::slerp_scalar` for `f32` with SSE2, operation for operation, so the same bits:
/// `|a ∓ b|²` side by side in two lanes (each summed `((w² + x²) + y²) + z²`, as
/// `Quaternion::dot` does), the arctangent by the same scalar `f64` code, both `sinc`
/// polynomials in the lanes of one vector, and the weighted sum and its normalisation as
/// vectors. Inputs the scalar code sends elsewhere (non-finite or tiny lengths, `sinc`
/// arguments beyond π/2, which need `sin`) and lengths whose sum overflows go to the scalar
/// code.
#[cfg(target_arch = "x86_64")]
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
        let l = _mm_add_ps(_mm_movehl_ps(hi, hi), lo);
        let l = _mm_add_ps(_mm_add_ps(l, _mm_movehl_ps(lo, lo)), hi);
        let l1 = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(l, l);
        let (lm, lp) = (_mm_cvtss_f32(l), _mm_cvtss_f32(l1));
        // With both finite (a NaN or infinity makes the sum fail), plain min and max are
        // `Real::min` and `Real::max`.
        let (y2, x2) = (_mm_cvtss_f32(_mm_min_ss(l, l1)), _mm_cvtss_f32(_mm_max_ss(l, l1)));
        let half_pi = core::f64::consts::FRAC_PI_2 as f32;
        if lm + lp < f32::INFINITY && crate::Real::is_positive_normal(x2) {
            let theta = 2.0 * crate::quat::atan_octant(f64::from(y2).sqrt(), f64::from(x2).sqrt()) as f32;
            let (k0, k1) = (1.0 - t, t);
            let (x0, x1) = (k0 * theta, k1 * theta);
            if x0.abs() <= half_pi && x1.abs() <= half_pi {
                // Estrin's scheme on [x0², x1²], as `quat::estrin` with the first eight terms.
                let c = |i: usize| _mm_set1_ps(crate::quat::SINC[i] as f32);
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
                // |q|² = ((w² + x²) + y²) + z², then q·(1/|q|).
                let q2 = _mm_mul_ps(q, q);
                let n = _mm_add_ss(_mm_shuffle_ps::<{ lanes!(3, 3, 3, 3) }>(q2, q2), q2);
                let n = _mm_add_ss(n, _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(q2, q2));
                let n = _mm_add_ss(n, _mm_movehl_ps(q2, q2));
                let r = 1.0 / _mm_cvtss_f32(n).sqrt();
                let mut out = [0.0f32; 4];
                _mm_storeu_ps(out.as_mut_ptr(), _mm_mul_ps(q, _mm_set1_ps(r)));
                return out;
            }
        }
        quat_slerp_rare(a, b, t)
    }
}

/// `Quaternion::slerp_scalar` for `f64` with SSE2, operation for operation, so the same bits:
/// [`quat_slerp`]'s steps on pairs. `|a ∓ b|²` side by side in one register (each summed
/// `((w² + x²) + y²) + z²`), the arctangent by the same scalar code, both `sinc` polynomials
/// (Estrin's scheme on twelve terms, as `quat::estrin`) in the two lanes of one register, and
/// the weighted sum and its normalisation as two pairs. Inputs the scalar code sends
/// elsewhere (an infinite or tiny length, `sinc` arguments beyond π/2) go to the scalar code.
#[cfg(target_arch = "x86_64")]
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
        // [x²₋, x²₊] and so on: the two sums side by side, in the scalar code's order.
        let l = _mm_add_pd(_mm_unpackhi_pd(d1, s1), _mm_unpacklo_pd(d0, s0));
        let l = _mm_add_pd(_mm_add_pd(l, _mm_unpackhi_pd(d0, s0)), _mm_unpacklo_pd(d1, s1));
        let (lm, lp) = (_mm_cvtsd_f64(l), _mm_cvtsd_f64(_mm_unpackhi_pd(l, l)));
        // `f64::min` and `max` are `Real`'s (a NaN loses), so NaN input follows the scalar
        // code's path; an infinite length fails the test below, as in `half_angle`.
        let (y2, x2) = (lm.min(lp), lm.max(lp));
        let half_pi = core::f64::consts::FRAC_PI_2;
        if crate::Real::is_positive_normal(x2) {
            let theta = 2.0 * crate::quat::atan_octant_f64(y2.sqrt(), x2.sqrt());
            let (k0, k1) = (1.0 - t, t);
            let (x0, x1) = (k0 * theta, k1 * theta);
            if x0.abs() <= half_pi && x1.abs() <= half_pi {
                let c = |i: usize| _mm_set1_pd(crate::quat::SINC[i]);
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
                // |q|² = ((w² + x²) + y²) + z², then q·(1/|q|).
                let (p0, p1) = (sq(q0), sq(q1));
                let n = _mm_add_sd(_mm_add_sd(_mm_unpackhi_pd(p1, p1), p0), _mm_unpackhi_pd(p0, p0));
                let r = _mm_set1_pd(1.0 / _mm_cvtsd_f64(_mm_add_sd(n, p1)).sqrt());
                let mut out = [0.0f64; 4];
                _mm_storeu_pd(out.as_mut_ptr(), _mm_mul_pd(q0, r));
                _mm_storeu_pd(out[2..].as_mut_ptr(), _mm_mul_pd(q1, r));
                return out;
            }
        }
        quat_slerp_rare(a, b, t)
    }
}

/// The scalar code, for the inputs the kernels leave to it.
#[cold]
#[inline(never)]
fn quat_slerp_rare<T: crate::Real>(a: [T; 4], b: [T; 4], t: T) -> [T; 4] {
    let q = |v: [T; 4]| crate::Quaternion { x: v[0], y: v[1], z: v[2], w: v[3] };
    let r = q(a).slerp_scalar(q(b), t);
    [r.x, r.y, r.z, r.w]
}

/// `Matrix4::inverse_scalar` for `f32` with SSE2, operation for operation: the same 2×2
/// minors, determinant and adjugate sums, lane by lane, so the same bits; when the sufficient
/// test [`regular`] does not pass, the scalar code decides. Signs are applied to the inputs
/// (`(−a)·b` is exactly `−(a·b)`), never to a sum, so even the sign of a zero agrees.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f32; 4].
    unsafe {
        let col = load(&m);
        let r = column_minors(&col);
        let det = minors_det(&r);

        let sq = |x: __m128| _mm_mul_ps(x, x);
        if !regular::<4>(
            det,
            _mm_add_ps(_mm_add_ps(_mm_add_ps(sq(col[0]), sq(col[1])), sq(col[2])), sq(col[3])),
        ) {
            // Joins the common path in registers, not through a copy of the whole `Result`.
            return Ok(store(&load(&inverse_rare(m)?)));
        }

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

/// The scalar code, for the matrices that the kernels' sufficient test does not decide.
#[cold]
#[inline(never)]
fn inverse_rare<T: crate::Real>(m: [[T; 4]; 4]) -> Result<[[T; 4]; 4], crate::Error> {
    crate::Matrix4 { m }.inverse_scalar().map(|x| x.m)
}

/// `Matrix4::determinant_scalar` for `f64` with SSE2: `Cofactors`' twelve 2×2 minors two at a
/// time, each pair `a·b − c·d` lane by lane from the columns' (row 0, row 1) and (row 2, row 3)
/// halves by one unpack per operand, then the six products `s₀c₅, s₁c₄, …` three multiplies
/// and summed left to right as the scalar code does: the same bits.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn determinant_f64(m: &[[f64; 4]; 4]) -> f64 {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads of [f64; 2].
    unsafe {
        // For the rows (r, r + 1) of columns j: h[j] = (a(r, j), a(r + 1, j)); the minors
        // (j, k) are a(r, j)·a(r + 1, k) − a(r + 1, j)·a(r, k), in `Cofactors`' order (0, 1),
        // (0, 2), (0, 3), (1, 2), (1, 3), (2, 3), as three pairs.
        let minors = |h: [__m128d; 4]| {
            let (lo, hi) = (_mm_unpacklo_pd, _mm_unpackhi_pd);
            let pair = |a: __m128d, b: __m128d, c: __m128d, d: __m128d| {
                _mm_sub_pd(_mm_mul_pd(a, b), _mm_mul_pd(c, d))
            };
            [
                pair(lo(h[0], h[0]), hi(h[1], h[2]), hi(h[0], h[0]), lo(h[1], h[2])),
                pair(lo(h[0], h[1]), hi(h[3], h[2]), hi(h[0], h[1]), lo(h[3], h[2])),
                pair(lo(h[1], h[2]), hi(h[3], h[3]), hi(h[1], h[2]), lo(h[3], h[3])),
            ]
        };
        let s = minors(m.map(|c| _mm_loadu_pd(c.as_ptr())));
        let c = minors(m.map(|c| _mm_loadu_pd(c.as_ptr().add(2))));
        let swap = |x: __m128d| _mm_shuffle_pd::<1>(x, x);
        // (s₀c₅, s₁c₄), (s₂c₃, s₃c₂), (s₄c₁, s₅c₀).
        let t = [_mm_mul_pd(s[0], swap(c[2])), _mm_mul_pd(s[1], swap(c[1])), _mm_mul_pd(s[2], swap(c[0]))];
        let (t0, t1) = (_mm_cvtsd_f64(t[0]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[0], t[0])));
        let (t2, t3) = (_mm_cvtsd_f64(t[1]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[1], t[1])));
        let (t4, t5) = (_mm_cvtsd_f64(t[2]), _mm_cvtsd_f64(_mm_unpackhi_pd(t[2], t[2])));
        t0 - t1 + t2 + t3 - t4 + t5
    }
}

/// `Matrix4::inverse_scalar` for `f64` with SSE2, operation for operation, so the same bits:
/// the same 2×2 minors and determinant (the scalar code's), the adjugate's rows as pairs of
/// two-lane vectors built like the `f32` kernel's (signs on the inputs, never on a sum), and
/// the scaling by `1/det`. Written out because the compiler's own vectorisation of the scalar
/// code varied from build to build (1.1× to 1.9× glam's time for the same source). When the
/// sufficient test `scalar::frobenius_regular` does not pass, the scalar code decides.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn inverse_f64(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; unaligned loads and stores of [f64; 2].
    unsafe {
        let cof = crate::matrix4::Cofactors::new(&crate::Matrix4 { m });
        let (s, c, det) = (cof.s, cof.c, cof.det);
        // Columns as (rows 0–1, rows 2–3) pairs.
        let col = m.map(|v| (_mm_loadu_pd(v.as_ptr()), _mm_loadu_pd(v.as_ptr().add(2))));
        let sq = |x: __m128d| _mm_mul_pd(x, x);
        let (lo, hi) = col.iter().skip(1).fold((sq(col[0].0), sq(col[0].1)), |(l, h), &(x, y)| {
            (_mm_add_pd(l, sq(x)), _mm_add_pd(h, sq(y)))
        });
        let sum = _mm_add_pd(lo, hi);
        let f = _mm_cvtsd_f64(_mm_add_sd(sum, _mm_unpackhi_pd(sum, sum)));
        if !crate::scalar::frobenius_regular::<f64, 4>(det, f) {
            // Loaded into the registers the common result is in, so that both reach the
            // caller's result by the same eight stores (see `mat3_inverse_f64`).
            let a: [f64; 16] = core::mem::transmute(inverse_rare(m)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            return Ok(core::mem::transmute::<[__m128d; 8], [[f64; 4]; 4]>(core::array::from_fn(|k| {
                p(2 * k)
            })));
        }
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

/// `dst[i] = M src[i]` for `n` points `[x, y, z]` of an affine `M`, each component computed as
/// `((c₀ᵣx + c₁ᵣy) + c₂ᵣz) + c₃ᵣ` like `Real::mat4_affine_point`, so the same bits. AVX2 or AVX
/// when the CPU has them (checked at run time), else SSE2; no FMA, which would round
/// differently.
///
/// # Safety
/// `src` and `dst` must be valid for `n` points; they may be the same pointer (each block is
/// read before it is written) but must not otherwise overlap.
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) unsafe fn affine_points(m: &[[f32; 4]; 4], src: *const f32, dst: *mut f32, n: usize) {
    // SAFETY: forwarded from the caller; AVX only when detected.
    unsafe {
        let done = if n < 8 {
            0
        } else if std::is_x86_feature_detected!("avx2") {
            affine_points_avx2(m, src, dst, n)
        } else if std::is_x86_feature_detected!("avx") {
            affine_points_avx(m, src, dst, n)
        } else {
            0
        };
        let done = done + affine_points_sse2(m, src.add(3 * done), dst.add(3 * done), n - done);
        for i in done..n {
            let p = [*src.add(3 * i), *src.add(3 * i + 1), *src.add(3 * i + 2)];
            let [x, y, z] = <f32 as crate::Real>::mat4_affine_point(m, p);
            *dst.add(3 * i) = x;
            *dst.add(3 * i + 1) = y;
            *dst.add(3 * i + 2) = z;
        }
    }
}

/// Twelve floats (four points) in three registers `a, b, c` give three output registers
/// without transposing: output lane k belongs to point ⌊(12j + k)/3⌋, row (12j + k) mod 3.
/// The shuffles broadcast each point's x, y, z to its lanes; `col` holds the matrix columns
/// laid out by the same row pattern (rows 0120, 1201, 2012).
macro_rules! four_points {
    ($shuf:ident, $add:ident, $mul:ident, $a:expr, $b:expr, $c:expr, $col:expr) => {{
        let (a, b, c) = ($a, $b, $c);
        let col = $col;
        let row = |k: usize, x, y, z| {
            $add($add($add($mul(col[k][0], x), $mul(col[k][1], y)), $mul(col[k][2], z)), col[k][3])
        };
        let y01 = $shuf::<{ lanes!(1, 1, 0, 0) }>(a, b);
        let z01 = $shuf::<{ lanes!(2, 2, 1, 1) }>(a, b);
        let x23 = $shuf::<{ lanes!(2, 2, 1, 1) }>(b, c);
        let y23 = $shuf::<{ lanes!(3, 3, 2, 2) }>(b, c);
        let o0 = row(
            0,
            $shuf::<{ lanes!(0, 0, 0, 3) }>(a, a),
            $shuf::<{ lanes!(0, 0, 0, 2) }>(y01, y01),
            $shuf::<{ lanes!(0, 0, 0, 2) }>(z01, z01),
        );
        let o1 = row(
            1,
            $shuf::<{ lanes!(3, 3, 2, 2) }>(a, b),
            $shuf::<{ lanes!(0, 0, 3, 3) }>(b, b),
            $shuf::<{ lanes!(1, 1, 0, 0) }>(b, c),
        );
        let o2 = row(
            2,
            $shuf::<{ lanes!(0, 2, 2, 2) }>(x23, x23),
            $shuf::<{ lanes!(0, 2, 2, 2) }>(y23, y23),
            $shuf::<{ lanes!(0, 3, 3, 3) }>(c, c),
        );
        (o0, o1, o2)
    }};
}

/// The matrix entries for output registers whose lanes hold the rows `rows`: `[register]
/// [column]`, lanes by row.
#[cfg(target_arch = "x86_64")]
fn row_columns<T: Copy, const L: usize, const K: usize>(
    m: &[[T; 4]; 4],
    rows: [[usize; L]; K],
) -> [[[T; L]; 4]; K] {
    rows.map(|rows| core::array::from_fn(|j| rows.map(|r| m[j][r])))
}

/// The matrix entries for the three output patterns of four lanes: `[pattern][column]`.
#[cfg(target_arch = "x86_64")]
fn pattern_columns<T: Copy>(m: &[[T; 4]; 4]) -> [[[T; 4]; 4]; 3] {
    row_columns(m, [[0, 1, 2, 0], [1, 2, 0, 1], [2, 0, 1, 2]])
}

/// The SSE2 loop over blocks of four points; returns how many points it did.
#[cfg(target_arch = "x86_64")]
#[inline]
unsafe fn affine_points_sse2(m: &[[f32; 4]; 4], src: *const f32, dst: *mut f32, n: usize) -> usize {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the caller's pointers are valid for `n` points.
    unsafe {
        let col = pattern_columns(m).map(|p| p.map(|c| _mm_loadu_ps(c.as_ptr())));
        let blocks = n / 4;
        for i in 0..blocks {
            let (s, d) = (src.add(12 * i), dst.add(12 * i));
            let (a, b, c) = (_mm_loadu_ps(s), _mm_loadu_ps(s.add(4)), _mm_loadu_ps(s.add(8)));
            let (o0, o1, o2) = four_points!(_mm_shuffle_ps, _mm_add_ps, _mm_mul_ps, a, b, c, &col);
            _mm_storeu_ps(d, o0);
            _mm_storeu_ps(d.add(4), o1);
            _mm_storeu_ps(d.add(8), o2);
        }
        4 * blocks
    }
}

/// The AVX loop over blocks of eight points, four in each 128-bit half (AVX shuffles stay
/// within halves); returns how many points it did.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn affine_points_avx(m: &[[f32; 4]; 4], src: *const f32, dst: *mut f32, n: usize) -> usize {
    use core::arch::x86_64::*;
    // SAFETY: AVX is enabled by the caller's detection; pointers valid for `n` points.
    unsafe {
        let col = pattern_columns(m)
            .map(|p| p.map(|c| _mm256_set_m128(_mm_loadu_ps(c.as_ptr()), _mm_loadu_ps(c.as_ptr()))));
        let blocks = n / 8;
        let load = |p: *const f32| _mm256_loadu2_m128(p.add(12), p);
        for i in 0..blocks {
            let (s, d) = (src.add(24 * i), dst.add(24 * i));
            let (a, b, c) = (load(s), load(s.add(4)), load(s.add(8)));
            let (o0, o1, o2) = four_points!(_mm256_shuffle_ps, _mm256_add_ps, _mm256_mul_ps, a, b, c, &col);
            _mm256_storeu2_m128(d.add(12), d, o0);
            _mm256_storeu2_m128(d.add(16), d.add(4), o1);
            _mm256_storeu2_m128(d.add(20), d.add(8), o2);
        }
        8 * blocks
    }
}

/// The AVX2 loop over blocks of eight points (24 floats, three registers `a, b, c`); returns
/// how many points it did. Output register k's lane l is point ⌊(8k + l)/3⌋, row
/// (8k + l) mod 3, as in [`pattern_columns`]; each point's x, y or z reaches its lanes by one
/// `vpermps` across the whole register, after a blend where the lanes come from two or three
/// input registers. Nine permutes and six blends per eight points, against thirteen shuffles
/// and four lane moves for the AVX loop, and whole-register loads and stores.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn affine_points_avx2(m: &[[f32; 4]; 4], src: *const f32, dst: *mut f32, n: usize) -> usize {
    use core::arch::x86_64::*;
    // SAFETY: AVX2 is enabled by the caller's detection; pointers valid for `n` points.
    unsafe {
        const ROWS: [[usize; 8]; 3] =
            [[0, 1, 2, 0, 1, 2, 0, 1], [2, 0, 1, 2, 0, 1, 2, 0], [1, 2, 0, 1, 2, 0, 1, 2]];
        let col = row_columns(m, ROWS).map(|c| c.map(|v| _mm256_loadu_ps(v.as_ptr())));
        let idx = |i: [i32; 8]| _mm256_setr_epi32(i[0], i[1], i[2], i[3], i[4], i[5], i[6], i[7]);
        let perm = |v: __m256, i: __m256i| _mm256_permutevar8x32_ps(v, i);
        // a = x0 y0 z0 x1 y1 z1 x2 y2, b = z2 x3 y3 z3 x4 y4 z4 x5, c = y5 z5 x6 y6 z6 x7 y7 z7.
        let ix0 = idx([0, 0, 0, 3, 3, 3, 6, 6]);
        let iy0 = idx([1, 1, 1, 4, 4, 4, 7, 7]);
        let iz0 = idx([2, 2, 2, 5, 5, 5, 0, 0]); // from (b0 a1 a2 …)
        let ix1 = idx([6, 1, 1, 1, 4, 4, 4, 7]); // from (b0 … b5 a6 b7)
        let iy1 = idx([7, 2, 2, 2, 5, 5, 5, 0]); // from (c0 b1 … b6 a7)
        let iz1 = idx([0, 3, 3, 3, 6, 6, 6, 1]); // from (b0 c1 b2 …)
        let ix2 = idx([7, 7, 2, 2, 2, 5, 5, 5]); // from (c0 … c6 b7)
        let iy2 = idx([0, 0, 3, 3, 3, 6, 6, 6]);
        let iz2 = idx([1, 1, 4, 4, 4, 7, 7, 7]);
        let row = |k: usize, x: __m256, y: __m256, z: __m256| {
            let c = &col[k];
            _mm256_add_ps(
                _mm256_add_ps(
                    _mm256_add_ps(_mm256_mul_ps(c[0], x), _mm256_mul_ps(c[1], y)),
                    _mm256_mul_ps(c[2], z),
                ),
                c[3],
            )
        };
        let blocks = n / 8;
        for i in 0..blocks {
            let (s, d) = (src.add(24 * i), dst.add(24 * i));
            let (a, b, c) = (_mm256_loadu_ps(s), _mm256_loadu_ps(s.add(8)), _mm256_loadu_ps(s.add(16)));
            let b_a6 = _mm256_blend_ps::<0b0100_0000>(b, a);
            let b_a7 = _mm256_blend_ps::<0b1000_0000>(b, a);
            let o0 = row(0, perm(a, ix0), perm(a, iy0), perm(_mm256_blend_ps::<0b0000_0001>(a, b), iz0));
            let o1 = row(
                1,
                perm(b_a6, ix1),
                perm(_mm256_blend_ps::<0b0000_0001>(b_a7, c), iy1),
                perm(_mm256_blend_ps::<0b0000_0010>(b, c), iz1),
            );
            let o2 = row(2, perm(_mm256_blend_ps::<0b1000_0000>(c, b), ix2), perm(c, iy2), perm(c, iz2));
            _mm256_storeu_ps(d, o0);
            _mm256_storeu_ps(d.add(8), o1);
            _mm256_storeu_ps(d.add(16), o2);
        }
        8 * blocks
    }
}

/// [`affine_points`] for `f64`: the same order of operations, so the same bits as
/// `Real::mat4_affine_point`. AVX2 when the CPU has it (checked at run time), else point by
/// point: an SSE2 loop (two points in three registers, nine shuffles) measured slower than
/// the scalar code (2.6 against 2.2 ns a point), so there is none.
///
/// # Safety
/// As for [`affine_points`].
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) unsafe fn affine_points_f64(m: &[[f64; 4]; 4], src: *const f64, dst: *mut f64, n: usize) {
    // SAFETY: forwarded from the caller; AVX2 only when detected.
    unsafe {
        let done = if n >= 4 && std::is_x86_feature_detected!("avx2") {
            affine_points_f64_avx2(m, src, dst, n)
        } else {
            0
        };
        for i in done..n {
            let p = [*src.add(3 * i), *src.add(3 * i + 1), *src.add(3 * i + 2)];
            let [x, y, z] = <f64 as crate::Real>::mat4_affine_point(m, p);
            *dst.add(3 * i) = x;
            *dst.add(3 * i + 1) = y;
            *dst.add(3 * i + 2) = z;
        }
    }
}

/// The AVX2 loop over blocks of four points: output register k holds doubles 4k to 4k + 3,
/// rows (0, 1, 2, 0), (1, 2, 0, 1), (2, 0, 1, 2) of points (0, 0, 0, 1), (1, 1, 2, 2),
/// (2, 3, 3, 3). Each coordinate is broadcast from memory (a load, no shuffle unit) and the
/// lanes of two points are joined by a blend: twelve broadcasts and nine blends per four
/// points. (Whole-register loads and `vpermpd`s, as the f32 loop does, were rewritten by the
/// compiler into fourteen shuffles per block, all on the one shuffle port: 1.4 ns a point
/// against 0.9.) Returns how many points it did.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn affine_points_f64_avx2(m: &[[f64; 4]; 4], src: *const f64, dst: *mut f64, n: usize) -> usize {
    use core::arch::x86_64::*;
    // SAFETY: AVX2 is enabled by the caller's detection; pointers valid for `n` points, and
    // each block is read before it is written.
    unsafe {
        let col = pattern_columns(m).map(|c| c.map(|v| _mm256_loadu_pd(v.as_ptr())));
        let row = |k: usize, x: __m256d, y: __m256d, z: __m256d| {
            let c = &col[k];
            _mm256_add_pd(
                _mm256_add_pd(
                    _mm256_add_pd(_mm256_mul_pd(c[0], x), _mm256_mul_pd(c[1], y)),
                    _mm256_mul_pd(c[2], z),
                ),
                c[3],
            )
        };
        let blocks = n / 4;
        for i in 0..blocks {
            let (s, d) = (src.add(12 * i), dst.add(12 * i));
            // b[c][p]: coordinate c of point p in every lane.
            let b: [[__m256d; 4]; 3] =
                core::array::from_fn(|c| core::array::from_fn(|p| _mm256_broadcast_sd(&*s.add(3 * p + c))));
            let o0 = row(
                0,
                _mm256_blend_pd::<0b1000>(b[0][0], b[0][1]),
                _mm256_blend_pd::<0b1000>(b[1][0], b[1][1]),
                _mm256_blend_pd::<0b1000>(b[2][0], b[2][1]),
            );
            let o1 = row(
                1,
                _mm256_blend_pd::<0b1100>(b[0][1], b[0][2]),
                _mm256_blend_pd::<0b1100>(b[1][1], b[1][2]),
                _mm256_blend_pd::<0b1100>(b[2][1], b[2][2]),
            );
            let o2 = row(
                2,
                _mm256_blend_pd::<0b1110>(b[0][2], b[0][3]),
                _mm256_blend_pd::<0b1110>(b[1][2], b[1][3]),
                _mm256_blend_pd::<0b1110>(b[2][2], b[2][3]),
            );
            _mm256_storeu_pd(d, o0);
            _mm256_storeu_pd(d.add(4), o1);
            _mm256_storeu_pd(d.add(8), o2);
        }
        4 * blocks
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;

    type Loop<T> = unsafe fn(&[[T; 4]; 4], *const T, *mut T, usize) -> usize;

    /// Each loop (name, function, block size) on its own against the scalar point transform,
    /// bit for bit, for every length up to 40 and every start; nothing written past its blocks.
    fn loops_match_single_points<T: crate::Real>(loops: &[(&str, Loop<T>, usize)]) {
        let m = [[0.9, 0.1, -0.2, 0.0], [0.2, -1.1, 0.3, 0.0], [-0.1, 0.4, 1.7, 0.0], [3.0, -4.0, 5.5, 1.0]]
            .map(|c| c.map(T::from_f64));
        let src: Vec<T> = (0..3 * 48).map(|i| T::from_f64(((i * 37 % 101) as f64 - 50.0) * 0.37)).collect();
        let bits = |v: &[T]| v.iter().map(|x| x.to_f64().to_bits()).collect::<Vec<_>>();
        for &(name, f, block) in loops {
            for start in 0..8 {
                for n in 0..=40 {
                    let s = &src[3 * start..3 * (start + n)];
                    let mut out = vec![T::NAN; 3 * n + 3];
                    // SAFETY: `s` holds n points, `out` more; the loop's feature was detected.
                    let done = unsafe { f(&m, s.as_ptr(), out.as_mut_ptr(), n) };
                    assert_eq!(done, n / block * block, "{name}");
                    for i in 0..done {
                        let e = T::mat4_affine_point(&m, [s[3 * i], s[3 * i + 1], s[3 * i + 2]]);
                        assert_eq!(bits(&out[3 * i..3 * i + 3]), bits(&e), "{name}");
                    }
                    assert!(out[3 * done..].iter().all(|v| v.is_nan()), "{name} wrote past its blocks");
                }
            }
        }
    }

    /// Each f32 batch loop on its own (the dispatcher picks only the best one the CPU has).
    #[test]
    fn every_batch_loop_matches_single_points() {
        let mut loops: Vec<(&str, Loop<f32>, usize)> = vec![("sse2", affine_points_sse2, 4)];
        if std::is_x86_feature_detected!("avx") {
            loops.push(("avx", affine_points_avx, 8));
        }
        if std::is_x86_feature_detected!("avx2") {
            loops.push(("avx2", affine_points_avx2, 8));
        }
        loops_match_single_points(&loops);
    }

    /// The same for the f64 loop.
    #[test]
    fn every_f64_batch_loop_matches_single_points() {
        if std::is_x86_feature_detected!("avx2") {
            loops_match_single_points::<f64>(&[("avx2", affine_points_f64_avx2, 4)]);
        }
    }
}

/// The adjugate rows' (x, y) pairs, their z's and the determinant of the 3×3 matrix whose
/// column c starts at `f[off[c]]`, as `Matrix3::adjugate_det` forms them: the x and y of each
/// row `cⱼ₊₁ × cⱼ₊₂` as one two-lane difference of `Vector::cross`'s products, the z's and
/// the determinant's sum `(x + y) + z` as scalars.
#[cfg(target_arch = "x86_64")]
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

/// `Matrix4::inverse_affine_scalar` for `f64` with SSE2, operation for operation, so the same
/// bits: the 3×3 inverse of [`mat3_inverse_f64`] and `0 − A⁻¹d` summed as `Matrix3 * Vector`,
/// the result as eight pairs. The checks are the sufficient test `scalar::frobenius_regular`,
/// an exact last row and a finite translation; when any fails, the scalar code decides, errors
/// and all.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn affine_inverse_f64(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmutes are between types of the same size.
    unsafe {
        let f: [f64; 16] = core::mem::transmute(m);
        let l = |i: usize| _mm_setr_pd(f[i], f[i + 1]);
        let ([r0, r1, r2], z, det) = adjugate_f64(&f, [0, 4, 8]);
        let sq = |v: __m128d| _mm_mul_pd(v, v);
        // The (z, w) pairs' w's are the last row: squares that only make the test stricter.
        let (zw0, zw1, zw2, zw3) = (l(2), l(6), l(10), l(14));
        let s =
            _mm_add_pd(_mm_add_pd(sq(l(0)), sq(l(4))), _mm_add_pd(sq(l(8)), _mm_add_pd(sq(zw0), sq(zw1))));
        let squares = (_mm_cvtsd_f64(s) + _mm_cvtsd_f64(_mm_unpackhi_pd(s, s))) + f[10] * f[10];
        // The result's columns as (x, y) and (z, w) pairs. The rare path's result joins the
        // common one in these registers, not through memory (see `mat3_inverse_f64`).
        let v: [__m128d; 8] = 'fast: {
            if crate::scalar::frobenius_regular::<f64, 3>(det, squares) {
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
            let a: [f64; 16] = core::mem::transmute(affine_inverse_f64_rare(m)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            [p(0), p(2), p(4), p(6), p(8), p(10), p(12), p(14)]
        };
        Ok(core::mem::transmute::<[__m128d; 8], [[f64; 4]; 4]>(v))
    }
}

/// The scalar code, for the matrices the `f64` affine kernel's checks do not decide.
#[cold]
#[inline(never)]
fn affine_inverse_f64_rare(m: [[f64; 4]; 4]) -> Result<[[f64; 4]; 4], crate::Error> {
    crate::Matrix4 { m }.inverse_affine_scalar().map(|x| x.m)
}

/// `Matrix3::inverse_scalar` for `f64` with SSE2, operation for operation, so the same bits:
/// the x and y of each adjugate row `cⱼ₊₁ × cⱼ₊₂` as one two-lane difference of products
/// (the same products as `Vector::cross`, each lane loaded straight from the nine elements),
/// the z's and the determinant's sum as scalars, and the scaling by `1/det`. Written out
/// because the compiler's own code for the scalar source varied with the build (1.8× glam's
/// time in a small program, 3.7× in the bench binary). When the sufficient test
/// `scalar::frobenius_regular` does not pass, the scalar code decides.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn mat3_inverse_f64(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
    use core::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86-64; the transmute is between types of the same size.
    unsafe {
        // Column-major f₀…f₈: c₀ = (f₀ f₁ f₂), c₁ = (f₃ f₄ f₅), c₂ = (f₆ f₇ f₈).
        let f: [f64; 9] = core::mem::transmute(m);
        let ([r0, r1, r2], z, det) = adjugate_f64(&f, [0, 3, 6]);
        let l = |i: usize| _mm_setr_pd(f[i], f[i + 1]);
        let sq = |v: __m128d| _mm_mul_pd(v, v);
        let s = _mm_add_pd(_mm_add_pd(sq(l(0)), sq(l(2))), _mm_add_pd(sq(l(4)), sq(l(6))));
        let squares = (_mm_cvtsd_f64(s) + _mm_cvtsd_f64(_mm_unpackhi_pd(s, s))) + f[8] * f[8];
        // The result's nine elements in column-major order as four pairs and a scalar. The
        // rare path's result joins the common one in these registers: joined through memory,
        // the compiler stored pairs and scalars to the stack and reloaded them as pairs that
        // straddled two stores, which the CPU cannot forward (2.5× glam's time).
        let (v, last) = if crate::scalar::frobenius_regular::<f64, 3>(det, squares) {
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
            let a: [f64; 9] = core::mem::transmute(mat3_inverse_f64_rare(m)?);
            let p = |i: usize| _mm_setr_pd(a[i], a[i + 1]);
            ([p(0), p(2), p(4), p(6)], a[8])
        };
        let lo = |v: __m128d| _mm_cvtsd_f64(v);
        let hi = |v: __m128d| _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
        Ok([[lo(v[0]), hi(v[0]), lo(v[1])], [hi(v[1]), lo(v[2]), hi(v[2])], [lo(v[3]), hi(v[3]), last]])
    }
}

/// The scalar code, for the matrices the `f64` kernel's sufficient test does not decide.
#[cold]
#[inline(never)]
fn mat3_inverse_f64_rare(m: [[f64; 3]; 3]) -> Result<[[f64; 3]; 3], crate::Error> {
    crate::Matrix3 { m }.inverse_scalar().map(|x| x.m)
}

/// `Quaternion::from_mat3_scalar` for `f64` with SSE2, operation for operation, so the same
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
#[cfg(target_arch = "x86_64")]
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
            // |q|² = ((w² + x²) + y²) + z², as `Quaternion::dot`; w ≥ 0 by the sign of w.
            let (a, b) = (_mm_mul_pd(xy, xy), _mm_mul_pd(zw, zw));
            let n2 = ((hi(b) + lo(a)) + hi(a)) + lo(b);
            if crate::Real::is_positive_normal(n2) {
                let r = _mm_set1_pd(one.copysign(hi(zw)) / n2.sqrt());
                return Ok(core::mem::transmute::<[__m128d; 2], [f64; 4]>([
                    _mm_mul_pd(xy, r),
                    _mm_mul_pd(zw, r),
                ]));
            }
        }
        quat_from_mat3_rare(m)
    }
}

/// `Real::rotation_about`'s scalar code for `f64` with SSE2, operation for operation, so the
/// same bits: each column's rows 0 and 1 of Rodrigues' matrix as one pair `(t·uᵢ)·uⱼ ± s·u_k`
/// (`t·x·y` formed once, as `(t·x)·y`, for both entries that use it), row 2 as another, the
/// transpose by unpacking, the translations `d − R d` and `d − Rᵀd` summed as `Matrix3 *
/// Vector` does, and one test of both for overflow. The two matrices leave as sixteen pairs.
#[cfg(target_arch = "x86_64")]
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
