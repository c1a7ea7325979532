//! The batch loops `dst[i] = M src[i]` for the points of an affine `M`: SSE2, and AVX and
//! AVX2 versions chosen at run time, for `f32`; AVX2 for `f64`. Each gives the same bits as
//! the single-point kernel, point by point.

/// `dst[i] = M src[i]` for `n` points `[x, y, z]` of an affine `M`, each component computed as
/// `((c₀ᵣx + c₁ᵣy) + c₂ᵣz) + c₃ᵣ` like `scalar::mat4_affine_point`, so the same bits. AVX2 or AVX
/// when the CPU has them (checked at run time with std, else as the build targets), else SSE2; no FMA, which would round
/// differently.
///
/// # Safety
/// `src` and `dst` must be valid for `n` points; they may be the same pointer (each block is
/// read before it is written) but must not otherwise overlap.
#[inline]
// Without std both tests are compile-time constants, possibly equal.
#[cfg_attr(not(feature = "std"), allow(clippy::ifs_same_cond))]
pub(crate) unsafe fn affine_points(m: &[[f32; 4]; 4], src: *const f32, dst: *mut f32, n: usize) {
    // SAFETY: forwarded from the caller; AVX only when detected.
    unsafe {
        let done = if n < 8 {
            0
        } else if has_feature!("avx2") {
            affine_points_avx2(m, src, dst, n)
        } else if has_feature!("avx") {
            affine_points_avx(m, src, dst, n)
        } else {
            0
        };
        let done = done + affine_points_sse2(m, src.add(3 * done), dst.add(3 * done), n - done);
        for i in done..n {
            let p = [*src.add(3 * i), *src.add(3 * i + 1), *src.add(3 * i + 2)];
            let [x, y, z] = <f32 as crate::kernels::Kernels>::mat4_affine_point(m, p);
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
fn row_columns<T: Copy, const L: usize, const K: usize>(
    m: &[[T; 4]; 4],
    rows: [[usize; L]; K],
) -> [[[T; L]; 4]; K] {
    rows.map(|rows| core::array::from_fn(|j| rows.map(|r| m[j][r])))
}

/// The matrix entries for the three output patterns of four lanes: `[pattern][column]`.
fn pattern_columns<T: Copy>(m: &[[T; 4]; 4]) -> [[[T; 4]; 4]; 3] {
    row_columns(m, [[0, 1, 2, 0], [1, 2, 0, 1], [2, 0, 1, 2]])
}

/// The SSE2 loop over blocks of four points; returns how many points it did.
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
/// `scalar::mat4_affine_point`. AVX2 when the CPU has it (checked at run time), else point by
/// point: an SSE2 loop (two points in three registers, nine shuffles) measured slower than
/// the scalar code (2.6 against 2.2 ns a point), so there is none.
///
/// # Safety
/// As for [`affine_points`].
#[inline]
pub(crate) unsafe fn affine_points_f64(m: &[[f64; 4]; 4], src: *const f64, dst: *mut f64, n: usize) {
    // SAFETY: forwarded from the caller; AVX2 only when detected.
    unsafe {
        let done = if n >= 4 && has_feature!("avx2") { affine_points_f64_avx2(m, src, dst, n) } else { 0 };
        for i in done..n {
            let p = [*src.add(3 * i), *src.add(3 * i + 1), *src.add(3 * i + 2)];
            let [x, y, z] = <f64 as crate::kernels::Kernels>::mat4_affine_point(m, p);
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

#[cfg(test)]
mod tests {
    use super::*;

    type Loop<T> = unsafe fn(&[[T; 4]; 4], *const T, *mut T, usize) -> usize;

    /// Each loop (name, function, block size) on its own against the scalar point transform,
    /// bit for bit, for every length up to 40 and every start; nothing written past its blocks.
    fn loops_match_single_points<T: crate::kernels::Kernels + core::fmt::Debug>(
        loops: &[(&str, Loop<T>, usize)],
    ) {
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
