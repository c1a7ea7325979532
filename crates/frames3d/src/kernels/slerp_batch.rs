//! Slerp of many pairs in `f64`: four pairs at a time with AVX (chosen at run time), the
//! quaternions transposed so that each register holds one component of four pairs. Operation
//! for operation `scalar::quat_slerp`'s common path (the octant arctangent, both `sinc`
//! polynomials, the normalisation), so the same bits; a lane the scalar code would send
//! elsewhere (a length that is zero, subnormal, infinite or NaN, a `sinc` argument beyond
//! π/2) is redone by the single-pair kernel. One pair at a time, slerp is a chain of
//! dependent operations (50 ns); four independent chains side by side fill the gaps.

use crate::kernels::Kernels;

/// `dst[i] = slerp(a[i], b[i], t[i])` over the shortest of the four, the same bits as
/// `<f64 as Kernels>::quat_slerp` pair by pair.
#[inline]
pub(crate) fn slerp_f64(a: &[[f64; 4]], b: &[[f64; 4]], t: &[f64], dst: &mut [[f64; 4]]) {
    let n = a.len().min(b.len()).min(t.len()).min(dst.len());
    let (a, b, t, dst) = (&a[..n], &b[..n], &t[..n], &mut dst[..n]);
    // SAFETY: AVX only when detected.
    let done = if n >= 4 && has_feature!("avx") { unsafe { slerp_f64_avx(a, b, t, dst) } } else { 0 };
    for i in done..n {
        dst[i] = f64::quat_slerp(a[i], b[i], t[i]);
    }
}

/// The AVX loop over whole groups of four (the slices of equal length); returns how many
/// pairs it did.
///
/// # Safety
/// The CPU must have AVX.
#[target_feature(enable = "avx")]
unsafe fn slerp_f64_avx(a: &[[f64; 4]], b: &[[f64; 4]], t: &[f64], dst: &mut [[f64; 4]]) -> usize {
    use crate::kernels::scalar::{ATAN_Q, PI_4_LO, SINC};
    use core::arch::x86_64::*;
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    // SAFETY: AVX is enabled by the caller's detection; every load and store below is of
    // four doubles inside the slices (group g covers indices 4g to 4g + 3 < the length).
    unsafe {
        let k = _mm256_set1_pd;
        let (add, sub, mul, div) = (_mm256_add_pd, _mm256_sub_pd, _mm256_mul_pd, _mm256_div_pd);
        // Four quaternions [x, y, z, w] in, their x, y, z and w out (and back: a 4×4 transpose).
        let transpose = |r: [__m256d; 4]| {
            let (t0, t1) = (_mm256_unpacklo_pd(r[0], r[1]), _mm256_unpackhi_pd(r[0], r[1]));
            let (t2, t3) = (_mm256_unpacklo_pd(r[2], r[3]), _mm256_unpackhi_pd(r[2], r[3]));
            [
                _mm256_permute2f128_pd::<0x20>(t0, t2),
                _mm256_permute2f128_pd::<0x20>(t1, t3),
                _mm256_permute2f128_pd::<0x31>(t0, t2),
                _mm256_permute2f128_pd::<0x31>(t1, t3),
            ]
        };
        let load = |q: &[[f64; 4]]| transpose([0, 1, 2, 3].map(|l| _mm256_loadu_pd(q[l].as_ptr())));
        // (x² + z²) + (y² + w²), the scalar code's order.
        let length_squared =
            |[x, y, z, w]: [__m256d; 4]| add(add(mul(x, x), mul(z, z)), add(mul(y, y), mul(w, w)));
        // `Float::is_positive_normal`: MIN_POSITIVE ≤ x < ∞ (false for NaN).
        let positive_normal = |x: __m256d| {
            _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(x, k(f64::MIN_POSITIVE)),
                _mm256_cmp_pd::<_CMP_LT_OQ>(x, k(f64::INFINITY)),
            )
        };
        // `quat::estrin` on twelve coefficients: pairs, then pairs of pairs with x², x⁴, x⁸.
        let estrin12 = |c: &[f64; 12], x: __m256d| {
            let pair = |i: usize| add(k(c[i]), mul(k(c[i + 1]), x));
            let x2 = mul(x, x);
            let quad = |i: usize| add(pair(i), mul(pair(i + 2), x2));
            let x4 = mul(x2, x2);
            add(add(quad(0), mul(quad(4), x4)), mul(quad(8), mul(x4, x4)))
        };
        let sign_bit = k(-0.0);
        let abs = |x: __m256d| _mm256_andnot_pd(sign_bit, x);
        let groups = a.len() / 4;
        for g in 0..groups {
            let i = 4 * g;
            let (qa, qb) = (load(&a[i..]), load(&b[i..]));
            let tv = _mm256_loadu_pd(t[i..].as_ptr());
            let lm = length_squared([0, 1, 2, 3].map(|c| sub(qa[c], qb[c])));
            let lp = length_squared([0, 1, 2, 3].map(|c| add(qa[c], qb[c])));
            // `Float::min`/`max` (a NaN loses) agree with these only without NaN: a NaN lane
            // goes the scalar way.
            let (y2, x2) = (_mm256_min_pd(lm, lp), _mm256_max_pd(lm, lp));
            let mut fast = _mm256_and_pd(_mm256_cmp_pd::<_CMP_ORD_Q>(lm, lp), positive_normal(x2));
            // `atan_octant_f64(√y2, √x2)`: the reduction by arithmetic with k ∈ {0, 1}.
            let (y, x) = (_mm256_sqrt_pd(y2), _mm256_sqrt_pd(x2));
            let kk = _mm256_and_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(y, mul(k(0.5), x)), k(1.0));
            let u = div(sub(y, mul(kk, x)), add(x, mul(kk, y)));
            let s = mul(u, u);
            let half = add(
                mul(kk, k(FRAC_PI_4)),
                add(u, add(mul(mul(u, s), estrin12(&ATAN_Q, s)), mul(kk, k(PI_4_LO)))),
            );
            let theta = mul(k(2.0), half);
            let k0 = sub(k(1.0), tv);
            let (x0, x1) = (mul(k0, theta), mul(tv, theta));
            let within = |x: __m256d| _mm256_cmp_pd::<_CMP_LE_OQ>(abs(x), k(FRAC_PI_2));
            fast = _mm256_and_pd(fast, _mm256_and_pd(within(x0), within(x1)));
            let sinc0 = estrin12(&SINC, mul(x0, x0));
            let sinc1 = estrin12(&SINC, mul(x1, x1));
            // 1 with the sign of lp − lm: b's sign for the shorter arc.
            let sign = _mm256_or_pd(k(1.0), _mm256_and_pd(sign_bit, sub(lp, lm)));
            let (wa, wb) = (mul(k0, sinc0), mul(mul(tv, sinc1), sign));
            let q = [0, 1, 2, 3].map(|c| add(mul(qa[c], wa), mul(qb[c], wb)));
            let n2 = length_squared(q);
            fast = _mm256_and_pd(fast, positive_normal(n2));
            let r = div(k(1.0), _mm256_sqrt_pd(n2));
            let out = transpose(q.map(|c| mul(c, r)));
            for l in 0..4 {
                _mm256_storeu_pd(dst[i + l].as_mut_ptr(), out[l]);
            }
            let fast = _mm256_movemask_pd(fast);
            if fast != 0b1111 {
                for l in (0..4).filter(|l| fast & (1 << l) == 0) {
                    dst[i + l] = f64::quat_slerp(a[i + l], b[i + l], t[i + l]);
                }
            }
        }
        4 * groups
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Xorshift numbers: mostly unit-sized, now and then of any size or special.
    fn numbers(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let unit = (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0;
            match s % 97 {
                0 => f64::NAN,
                1 => f64::INFINITY,
                2 => 0.0,
                3 => 1e-170,
                4 => 1e160,
                5 => unit * 1e-300,
                6..=9 => unit * 10f64.powi((s % 41) as i32 - 20),
                _ => unit,
            }
        }
    }

    #[test]
    fn four_pairs_at_a_time_give_the_single_pair_bits() {
        assert!(std::is_x86_feature_detected!("avx"), "no AVX: the four-lane loop is not tested");
        let mut x = numbers(0x2545_f491_4f6c_dd1d);
        let n = 100_003;
        let mut quat = |i: usize| {
            let q = [x(), x(), x(), x()];
            // Unit quaternions mostly, some pairs nearly equal or opposite.
            let len = (q.iter().map(|c| c * c).sum::<f64>()).sqrt();
            if i.is_multiple_of(3) && len.is_normal() { q.map(|c| c / len) } else { q }
        };
        let a: Vec<[f64; 4]> = (0..n).map(&mut quat).collect();
        let mut b: Vec<[f64; 4]> = (0..n).map(&mut quat).collect();
        for i in (0..n).step_by(7) {
            b[i] = a[i].map(|c| if i % 2 == 0 { c + 1e-9 * c } else { -c });
        }
        let mut y = numbers(0x9e37_79b9_7f4a_7c15);
        let t: Vec<f64> = (0..n)
            .map(|i| match i % 4 {
                0 => y(),
                1 => 3.0 * y(),
                _ => 0.5 + 0.5 * y(),
            })
            .collect();
        let mut dst = vec![[7.0; 4]; n + 1];
        slerp_f64(&a, &b, &t, &mut dst);
        let mut fast = 0;
        for i in 0..n {
            let want = f64::quat_slerp(a[i], b[i], t[i]);
            let same = dst[i].iter().zip(&want).all(|(p, q)| p.to_bits() == q.to_bits());
            assert!(same, "slerp({:?}, {:?}, {}) = {:?} against {want:?}", a[i], b[i], t[i], dst[i]);
            fast += usize::from(want.iter().all(|c| c.is_finite()));
        }
        assert_eq!(dst[n], [7.0; 4], "written past the shortest slice");
        assert!(fast > n / 2, "only {fast} finite results");
        // Every length and start, against the same.
        for len in 0..12 {
            for start in 0..4 {
                let mut d = vec![[0.0; 4]; len];
                slerp_f64(&a[start..start + len], &b[start..], &t[start..], &mut d);
                for j in 0..len {
                    assert_eq!(d[j].map(f64::to_bits), dst[start + j].map(f64::to_bits));
                }
            }
        }
    }
}
