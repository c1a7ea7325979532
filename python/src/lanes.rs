//! One formula, one lane or four: the kernels are written once over [`Real`], which is `f64`
//! (one element) or, on x86-64 with AVX, [`F4`] (four elements side by side). Every
//! operation is one IEEE operation per lane (no fused multiply–add, no approximations), so
//! the four-lane code gives the one-lane answer bit for bit; branches are selects.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// A number or a few numbers operated on together.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// Per lane: true or false.
    type Mask: Copy + BitAnd<Output = Self::Mask> + BitOr<Output = Self::Mask> + Not<Output = Self::Mask>;
    fn splat(x: f64) -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// `|self|` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    fn gt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    /// Whether the sign bit is set (true for −0.0).
    fn is_sign_negative(self) -> Self::Mask;
    fn is_finite(self) -> Self::Mask;
    /// `a` where `m`, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
}

impl Real for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: f64) -> f64 {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn gt(self, other: f64) -> bool {
        self > other
    }
    #[inline(always)]
    fn le(self, other: f64) -> bool {
        self <= other
    }
    #[inline(always)]
    fn is_sign_negative(self) -> bool {
        f64::is_sign_negative(self)
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m { a } else { b }
    }
}

#[cfg(target_arch = "x86_64")]
pub use avx::F4;

#[cfg(target_arch = "x86_64")]
mod avx {
    //! Four doubles in an AVX register. A value of these types exists only inside functions
    //! compiled with `#[target_feature(enable = "avx")]`, entered after
    //! `is_x86_feature_detected!("avx")`: that is what makes each `unsafe` below sound.

    use super::Real;
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

    /// Four doubles.
    #[derive(Clone, Copy)]
    pub struct F4(pub __m256d);

    /// Four truths, each the sign bit of its lane (what `vblendvpd` and `vmovmskpd` read), so
    /// that a number's sign is already a mask.
    #[derive(Clone, Copy)]
    pub struct M4(__m256d);

    const SIGN: f64 = -0.0;

    macro_rules! binary {
        ($trait:ident, $f:ident, $ty:ident, $intrinsic:ident) => {
            impl $trait for $ty {
                type Output = $ty;
                #[inline(always)]
                fn $f(self, o: $ty) -> $ty {
                    // SAFETY: see the module's comment.
                    $ty(unsafe { $intrinsic(self.0, o.0) })
                }
            }
        };
    }
    binary!(Add, add, F4, _mm256_add_pd);
    binary!(Sub, sub, F4, _mm256_sub_pd);
    binary!(Mul, mul, F4, _mm256_mul_pd);
    binary!(Div, div, F4, _mm256_div_pd);
    binary!(BitAnd, bitand, M4, _mm256_and_pd);
    binary!(BitOr, bitor, M4, _mm256_or_pd);

    impl Neg for F4 {
        type Output = F4;
        #[inline(always)]
        fn neg(self) -> F4 {
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(SIGN)) })
        }
    }

    impl Not for M4 {
        type Output = M4;
        #[inline(always)]
        fn not(self) -> M4 {
            // SAFETY: see the module's comment.
            M4(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(SIGN)) })
        }
    }

    impl M4 {
        /// Whether any lane is true.
        #[inline(always)]
        pub fn any(self) -> bool {
            // SAFETY: see the module's comment.
            unsafe { _mm256_movemask_pd(self.0) != 0 }
        }
        /// Lane `i`.
        #[inline(always)]
        pub fn lane(self, i: usize) -> bool {
            // SAFETY: see the module's comment.
            unsafe { (_mm256_movemask_pd(self.0) >> i) & 1 == 1 }
        }
    }

    impl Real for F4 {
        type Mask = M4;
        #[inline(always)]
        fn splat(x: f64) -> F4 {
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_set1_pd(x) })
        }
        #[inline(always)]
        fn sqrt(self) -> F4 {
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_sqrt_pd(self.0) })
        }
        #[inline(always)]
        fn abs(self) -> F4 {
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(SIGN), self.0) })
        }
        #[inline(always)]
        fn copysign(self, sign: F4) -> F4 {
            let s = F4::splat(SIGN).0;
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_or_pd(_mm256_andnot_pd(s, self.0), _mm256_and_pd(s, sign.0)) })
        }
        #[inline(always)]
        fn gt(self, o: F4) -> M4 {
            // SAFETY: see the module's comment. Ordered: false where either is NaN, as `>`.
            M4(unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(self.0, o.0) })
        }
        #[inline(always)]
        fn le(self, o: F4) -> M4 {
            // SAFETY: see the module's comment.
            M4(unsafe { _mm256_cmp_pd::<_CMP_LE_OQ>(self.0, o.0) })
        }
        #[inline(always)]
        fn is_sign_negative(self) -> M4 {
            M4(self.0)
        }
        #[inline(always)]
        fn is_finite(self) -> M4 {
            // False for ±∞ and NaN, as `is_finite`.
            self.abs().le(F4::splat(f64::MAX))
        }
        #[inline(always)]
        fn select(m: M4, a: F4, b: F4) -> F4 {
            // SAFETY: see the module's comment.
            F4(unsafe { _mm256_blendv_pd(b.0, a.0, m.0) })
        }
    }

    /// Rows 0–3 of a 4×4 block become its columns (and back).
    #[inline(always)]
    fn transpose(r: [__m256d; 4]) -> [__m256d; 4] {
        // SAFETY: see the module's comment.
        unsafe {
            let (t0, t1) = (_mm256_unpacklo_pd(r[0], r[1]), _mm256_unpackhi_pd(r[0], r[1]));
            let (t2, t3) = (_mm256_unpacklo_pd(r[2], r[3]), _mm256_unpackhi_pd(r[2], r[3]));
            [
                _mm256_permute2f128_pd::<0x20>(t0, t2),
                _mm256_permute2f128_pd::<0x20>(t1, t3),
                _mm256_permute2f128_pd::<0x31>(t0, t2),
                _mm256_permute2f128_pd::<0x31>(t1, t3),
            ]
        }
    }

    impl F4 {
        /// Four records of `N` numbers as `N` vectors, vector `c` holding the records'
        /// numbers `c` (whole 4×4 blocks by loads and a transpose, the rest lane by lane).
        #[inline(always)]
        pub fn gather<const N: usize>(x: &[[f64; N]; 4]) -> [F4; N] {
            let p = x.as_ptr() as *const f64;
            let mut v = [F4::splat(0.0); N];
            let mut c = 0;
            while c + 4 <= N {
                // SAFETY: see the module's comment; rows l at l·N + c … + 3 lie in `x`.
                let rows = [0, 1, 2, 3].map(|l| unsafe { _mm256_loadu_pd(p.add(l * N + c)) });
                for (k, col) in transpose(rows).into_iter().enumerate() {
                    v[c + k] = F4(col);
                }
                c += 4;
            }
            while c < N {
                // SAFETY: see the module's comment.
                v[c] = F4(unsafe { _mm256_set_pd(x[3][c], x[2][c], x[1][c], x[0][c]) });
                c += 1;
            }
            v
        }

        /// [`scatter`](F4::scatter) into the four records at `p`, without a copy of them on
        /// the stack: each pair of columns by two in-lane unpacks, each record's numbers
        /// stored sixteen bytes at a time from the registers' halves, past the caches when
        /// `stream` (then `N` must be even and `p` 16-byte aligned).
        ///
        /// # Safety
        /// `p` must be valid for writes of `4·N` numbers.
        #[inline(always)]
        pub unsafe fn scatter_to<const N: usize>(v: [F4; N], p: *mut f64, stream: bool) {
            // SAFETY: see the module's comment; record l's numbers c … c + 1 lie at
            // p + l·N + c, inside the 4·N the caller gave, 16-byte aligned when streaming.
            unsafe {
                let store = |at: usize, h: __m128d| {
                    if stream { _mm_stream_pd(p.add(at), h) } else { _mm_storeu_pd(p.add(at), h) }
                };
                let mut c = 0;
                while c + 2 <= N {
                    let (a, b) = (v[c].0, v[c + 1].0);
                    let (lo, hi) = (_mm256_unpacklo_pd(a, b), _mm256_unpackhi_pd(a, b));
                    store(c, _mm256_castpd256_pd128(lo));
                    store(N + c, _mm256_castpd256_pd128(hi));
                    store(2 * N + c, _mm256_extractf128_pd::<1>(lo));
                    store(3 * N + c, _mm256_extractf128_pd::<1>(hi));
                    c += 2;
                }
                if c < N {
                    let mut lanes = [0.0; 4];
                    _mm256_storeu_pd(lanes.as_mut_ptr(), v[c].0);
                    for (l, x) in lanes.into_iter().enumerate() {
                        p.add(l * N + c).write(x);
                    }
                }
            }
        }

        /// [`gather`](F4::gather) undone.
        #[inline(always)]
        pub fn scatter<const N: usize>(v: [F4; N]) -> [[f64; N]; 4] {
            let mut x = [[0.0; N]; 4];
            let p = x.as_mut_ptr() as *mut f64;
            let mut c = 0;
            while c + 4 <= N {
                let rows = transpose([v[c].0, v[c + 1].0, v[c + 2].0, v[c + 3].0]);
                for (l, row) in rows.into_iter().enumerate() {
                    // SAFETY: see the module's comment; l·N + c … + 3 lie in `x`.
                    unsafe { _mm256_storeu_pd(p.add(l * N + c), row) };
                }
                c += 4;
            }
            while c < N {
                let mut lanes = [0.0; 4];
                // SAFETY: see the module's comment; `lanes` holds four.
                unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), v[c].0) };
                for l in 0..4 {
                    x[l][c] = lanes[l];
                }
                c += 1;
            }
            x
        }
    }
}
