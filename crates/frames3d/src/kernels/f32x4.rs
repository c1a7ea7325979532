//! Four `f32` lanes in one register, the storage of `Vec3A` and `Point3A`: an SSE2 register on x86-64, a
//! NEON register on aarch64, a 16-byte-aligned array elsewhere and with `scalar-math`.
//!
//! Lanes 0–2 are x, y, z; lane 3 is unspecified (whatever the operations leave there) and
//! never read as a coordinate. Each operation is one IEEE operation per lane, in the order
//! the scalar `Vec3` computes it, so the same bits (tested in `vector3a.rs`).

#[cfg(all(target_arch = "x86_64", not(feature = "scalar-math")))]
mod imp {
    use core::arch::x86_64::*;

    pub(crate) type F32x4 = __m128;

    // SAFETY (every block below): SSE2 is part of the x86-64 baseline, so these intrinsics
    // are always available; none reads or writes memory through a pointer.

    #[inline]
    pub(crate) fn splat(s: f32) -> F32x4 {
        unsafe { _mm_set1_ps(s) }
    }
    #[inline]
    pub(crate) fn add(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { _mm_add_ps(a, b) }
    }
    #[inline]
    pub(crate) fn sub(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { _mm_sub_ps(a, b) }
    }
    #[inline]
    pub(crate) fn mul(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { _mm_mul_ps(a, b) }
    }
    #[inline]
    pub(crate) fn div(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { _mm_div_ps(a, b) }
    }
    /// Flips the sign bits, as `-x`.
    #[inline]
    pub(crate) fn neg(a: F32x4) -> F32x4 {
        unsafe { _mm_xor_ps(a, _mm_set1_ps(-0.0)) }
    }
    /// Clears the sign bits, as `x.abs()`.
    #[inline]
    pub(crate) fn abs(a: F32x4) -> F32x4 {
        unsafe { _mm_andnot_ps(_mm_set1_ps(-0.0), a) }
    }
    /// `(x·x' + y·y') + z·z'`.
    #[inline]
    pub(crate) fn dot3(a: F32x4, b: F32x4) -> f32 {
        unsafe {
            let p = _mm_mul_ps(a, b);
            let y = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(p, p);
            let z = _mm_shuffle_ps::<{ lanes!(2, 2, 2, 2) }>(p, p);
            _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(p, y), z))
        }
    }
    /// `a × b`: lane 0 `y·z' − z·y'`, lane 1 `z·x' − x·z'`, lane 2 `x·y' − y·x'`, computed as
    /// `(a · b.yzx − a.yzx · b).yzx`, which forms the same products and differences.
    #[inline]
    pub(crate) fn cross(a: F32x4, b: F32x4) -> F32x4 {
        unsafe {
            let a_yzx = _mm_shuffle_ps::<{ lanes!(1, 2, 0, 3) }>(a, a);
            let b_yzx = _mm_shuffle_ps::<{ lanes!(1, 2, 0, 3) }>(b, b);
            let c = _mm_sub_ps(_mm_mul_ps(a, b_yzx), _mm_mul_ps(a_yzx, b));
            _mm_shuffle_ps::<{ lanes!(1, 2, 0, 3) }>(c, c)
        }
    }
    /// `(c₀·x + c₁·y) + c₂·z` for the first three columns of a column-major matrix.
    #[inline]
    pub(crate) fn linear(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        unsafe {
            let x = _mm_shuffle_ps::<{ lanes!(0, 0, 0, 0) }>(v, v);
            let y = _mm_shuffle_ps::<{ lanes!(1, 1, 1, 1) }>(v, v);
            let z = _mm_shuffle_ps::<{ lanes!(2, 2, 2, 2) }>(v, v);
            crate::kernels::sse2_f32::linear(m, x, y, z)
        }
    }
    /// `((c₀·x + c₁·y) + c₂·z) + c₃`: a point under an affine column-major matrix.
    #[inline]
    pub(crate) fn affine_point(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        // SAFETY: the column is four f32 in bounds of `m`.
        unsafe { _mm_add_ps(linear(m, v), _mm_loadu_ps(m[3].as_ptr())) }
    }
}

#[cfg(all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math")))]
mod imp {
    use core::arch::aarch64::*;

    pub(crate) type F32x4 = float32x4_t;

    // SAFETY (every block below): NEON is enabled (the module's cfg); none reads or writes
    // memory through a pointer except `linear`'s loads, which stay inside `m`, and `cross`'s
    // load of its sixteen-byte table.

    #[inline]
    pub(crate) fn splat(s: f32) -> F32x4 {
        unsafe { vdupq_n_f32(s) }
    }
    #[inline]
    pub(crate) fn add(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { vaddq_f32(a, b) }
    }
    #[inline]
    pub(crate) fn sub(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { vsubq_f32(a, b) }
    }
    #[inline]
    pub(crate) fn mul(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { vmulq_f32(a, b) }
    }
    #[inline]
    pub(crate) fn div(a: F32x4, b: F32x4) -> F32x4 {
        unsafe { vdivq_f32(a, b) }
    }
    /// Flips the sign bits, as `-x`.
    #[inline]
    pub(crate) fn neg(a: F32x4) -> F32x4 {
        unsafe { vnegq_f32(a) }
    }
    /// Clears the sign bits, as `x.abs()`.
    #[inline]
    pub(crate) fn abs(a: F32x4) -> F32x4 {
        unsafe { vabsq_f32(a) }
    }
    /// `(x·x' + y·y') + z·z'`, written on the lanes as scalars: LLVM then multiplies all
    /// lanes at once and adds x and y pairwise (`faddp`), as for glam's; from one vector
    /// product it shuffles each lane out instead (one instruction more).
    #[inline]
    pub(crate) fn dot3(a: F32x4, b: F32x4) -> f32 {
        unsafe {
            let l = |v: F32x4| (vgetq_lane_f32::<0>(v), vgetq_lane_f32::<1>(v), vgetq_lane_f32::<2>(v));
            let ((ax, ay, az), (bx, by, bz)) = (l(a), l(b));
            ax * bx + ay * by + az * bz
        }
    }
    /// `a × b` as `(a · b.yzx − a.yzx · b).yzx`, as on SSE2 (the same products and
    /// differences as the scalar formula). Each `yzx` is a rotation of the lanes (`ext`) and
    /// x copied into lane 2: two instructions, where keeping the padding lane in place takes
    /// three.
    #[inline]
    pub(crate) fn cross(a: F32x4, b: F32x4) -> F32x4 {
        unsafe {
            let yzx = |v: F32x4| vcopyq_laneq_f32::<2, 0>(vextq_f32::<1>(v, v), v);
            yzx(vsubq_f32(vmulq_f32(a, yzx(b)), vmulq_f32(yzx(a), b)))
        }
    }
    /// `(c₀·x + c₁·y) + c₂·z` for the first three columns of a column-major matrix.
    #[inline]
    pub(crate) fn linear(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        unsafe { crate::kernels::neon_f32::by_lanes3(&crate::kernels::neon_f32::load(m), v) }
    }
    /// `((c₀·x + c₁·y) + c₂·z) + c₃`: a point under an affine column-major matrix.
    #[inline]
    pub(crate) fn affine_point(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        unsafe { vaddq_f32(linear(m, v), vld1q_f32(m[3].as_ptr())) }
    }
}

#[cfg(not(any(
    all(target_arch = "x86_64", not(feature = "scalar-math")),
    all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
)))]
mod imp {
    /// Four lanes as an array, aligned as the registers are.
    #[derive(Clone, Copy)]
    #[repr(C, align(16))]
    pub(crate) struct F32x4([f32; 4]);

    #[inline]
    fn map2(a: F32x4, b: F32x4, f: impl Fn(f32, f32) -> f32) -> F32x4 {
        F32x4([f(a.0[0], b.0[0]), f(a.0[1], b.0[1]), f(a.0[2], b.0[2]), f(a.0[3], b.0[3])])
    }

    #[inline]
    pub(crate) fn splat(s: f32) -> F32x4 {
        F32x4([s; 4])
    }
    #[inline]
    pub(crate) fn add(a: F32x4, b: F32x4) -> F32x4 {
        map2(a, b, |x, y| x + y)
    }
    #[inline]
    pub(crate) fn sub(a: F32x4, b: F32x4) -> F32x4 {
        map2(a, b, |x, y| x - y)
    }
    #[inline]
    pub(crate) fn mul(a: F32x4, b: F32x4) -> F32x4 {
        map2(a, b, |x, y| x * y)
    }
    #[inline]
    pub(crate) fn div(a: F32x4, b: F32x4) -> F32x4 {
        map2(a, b, |x, y| x / y)
    }
    #[inline]
    pub(crate) fn neg(a: F32x4) -> F32x4 {
        F32x4(a.0.map(|x| -x))
    }
    #[inline]
    pub(crate) fn abs(a: F32x4) -> F32x4 {
        F32x4(a.0.map(crate::Float::abs))
    }
    #[inline]
    pub(crate) fn dot3(a: F32x4, b: F32x4) -> f32 {
        a.0[0] * b.0[0] + a.0[1] * b.0[1] + a.0[2] * b.0[2]
    }
    #[inline]
    pub(crate) fn cross(a: F32x4, b: F32x4) -> F32x4 {
        super::portable_cross(a, b)
    }
    /// All four lanes, in `scalar::mat4_linear`'s order: LLVM makes one vector of them (12
    /// instructions on aarch64 for the point), where that function's three lanes stay 34 scalar ones.
    #[inline]
    pub(crate) fn linear(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        let [x, y, z, _] = v.0;
        F32x4(core::array::from_fn(|i| m[0][i] * x + m[1][i] * y + m[2][i] * z))
    }
    #[inline]
    pub(crate) fn affine_point(m: &[[f32; 4]; 4], v: F32x4) -> F32x4 {
        add(linear(m, v), F32x4(m[3]))
    }
}

pub(crate) use imp::*;

/// From the lanes `[x, y, z, w]`.
#[inline]
pub(crate) const fn from_array(a: [f32; 4]) -> F32x4 {
    // SAFETY: every backend's `F32x4` is 16 bytes holding four f32 in lane order, and every
    // bit pattern is a valid f32.
    unsafe { core::mem::transmute::<[f32; 4], F32x4>(a) }
}

/// The lanes `[x, y, z, w]`.
#[inline]
pub(crate) const fn to_array(v: F32x4) -> [f32; 4] {
    // SAFETY: as in `from_array`.
    unsafe { core::mem::transmute::<F32x4, [f32; 4]>(v) }
}

/// The scalar cross product, for the backends without a shuffle of their own here.
#[cfg(not(any(
    all(target_arch = "x86_64", not(feature = "scalar-math")),
    all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
)))]
#[inline]
fn portable_cross(a: F32x4, b: F32x4) -> F32x4 {
    let ([x, y, z, _], [u, v, w, _]) = (to_array(a), to_array(b));
    from_array([y * w - z * v, z * u - x * w, x * v - y * u, 0.0])
}
