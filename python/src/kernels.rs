//! The batch formulas that run four lanes at a time ([`batch::lanes`]), each written once
//! over [`Real`].

use crate::axes::Axes;
use crate::batch;
use crate::fastmath;
use crate::lanes::Real;
use crate::qmath;

/// `from_matrix`'s quick path: the quaternion of a rotation matrix; special where the matrix
/// must go the scalar way (to be refused, or, unless `assume_valid`, made orthogonal).
pub struct FromMatrix {
    pub assume_valid: bool,
}

impl batch::Lanes<9, 4> for FromMatrix {
    #[inline(always)]
    fn lanes<F: Real>(&self, m: [F; 9]) -> ([F; 4], F::Mask) {
        let rows = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
        if self.assume_valid {
            let (q, overflow) = qmath::rotation_quat(rows);
            let finite = m.iter().fold(!overflow, |ok, x| ok & x.is_finite());
            (q, !finite)
        } else {
            qmath::from_rows_lanes(rows)
        }
    }
}

/// `as_euler`'s angles of a quaternion (in degrees if asked); special where gimbal-locked.
/// Fastest with the sequence as constants (`with_fixed_axes!`).
pub struct Euler<S: Axes> {
    pub s: S,
    pub degrees: bool,
}

impl<S: Axes> batch::Lanes<4, 3> for Euler<S> {
    #[inline(always)]
    fn lanes<F: Real>(&self, q: [F; 4]) -> ([F; 3], F::Mask) {
        let (a, locked) = self.s.sequence().angles(q);
        // As `f64::to_degrees`: one product by the double nearest 180/π.
        let k = F::splat(180.0 / std::f64::consts::PI);
        (if self.degrees { [a[0] * k, a[1] * k, a[2] * k] } else { a }, locked)
    }
}

/// `from_euler`'s rotation of three angles (in degrees if asked): the product of the three
/// elementary rotations in the sequence's order; special where an angle is beyond
/// `sin_cos`'s bound (the scalar code then uses the C library's sine). Fastest with the
/// sequence as constants (`with_fixed_axes!`).
pub struct FromEuler<S: Axes> {
    pub s: S,
    pub degrees: bool,
}

impl<S: Axes> batch::Lanes<3, 4> for FromEuler<S> {
    #[inline(always)]
    fn lanes<F: Real>(&self, a: [F; 3]) -> ([F; 4], F::Mask) {
        let seq = self.s.sequence();
        let zero = F::splat(0.0);
        let mut e = [[zero; 4]; 3];
        let mut beyond = zero.gt(zero);
        for i in 0..3 {
            let angle = if self.degrees { a[i] * F::splat(std::f64::consts::PI / 180.0) } else { a[i] };
            let (sin, cos, b) = fastmath::sin_cos(angle / F::splat(2.0));
            e[i][seq.axes[i]] = sin;
            e[i][3] = cos;
            beyond = beyond | b;
        }
        // Intrinsic a-b-c is the product R_a R_b R_c; extrinsic a-b-c is R_c R_b R_a.
        let q = if seq.intrinsic {
            qmath::product(qmath::product(e[0], e[1]), e[2])
        } else {
            qmath::product(qmath::product(e[2], e[1]), e[0])
        };
        (q, beyond)
    }
}

/// `from_rotvec`'s quaternion of a rotation vector (in degrees if asked); special where the
/// scalar code must take it.
pub struct FromRotvec {
    pub degrees: bool,
}

impl batch::Lanes<3, 4> for FromRotvec {
    #[inline(always)]
    fn lanes<F: Real>(&self, v: [F; 3]) -> ([F; 4], F::Mask) {
        let k = F::splat(std::f64::consts::PI / 180.0);
        qmath::from_rotvec_lanes(if self.degrees { [v[0] * k, v[1] * k, v[2] * k] } else { v })
    }
}

/// `as_rotvec`'s rotation vector (in degrees if asked); special where not finite.
pub struct ToRotvec {
    pub degrees: bool,
}

impl batch::Lanes<4, 3> for ToRotvec {
    #[inline(always)]
    fn lanes<F: Real>(&self, q: [F; 4]) -> ([F; 3], F::Mask) {
        let (v, special) = qmath::to_rotvec_lanes(q);
        let k = F::splat(180.0 / std::f64::consts::PI);
        (if self.degrees { [v[0] * k, v[1] * k, v[2] * k] } else { v }, special)
    }
}

/// `magnitude`'s rotation angle; never special.
pub struct Magnitude;

impl batch::Lanes<4, 1> for Magnitude {
    #[inline(always)]
    fn lanes<F: Real>(&self, q: [F; 4]) -> ([F; 1], F::Mask) {
        let zero = F::splat(0.0);
        ([qmath::magnitude(q)], zero.gt(zero))
    }
}

/// Quaternions (`[w, x, y, z]` when `scalar_first`) at unit length ([`qmath::unit`]);
/// special where [`qmath::normalize`] must decide.
pub struct Normalize {
    pub scalar_first: bool,
}

impl batch::Lanes<4, 4> for Normalize {
    #[inline(always)]
    fn lanes<F: Real>(&self, c: [F; 4]) -> ([F; 4], F::Mask) {
        qmath::unit(if self.scalar_first { [c[1], c[2], c[3], c[0]] } else { c })
    }
}

/// The product of two unit quaternions at unit length ([`qmath::unit_product`]); special
/// where the product is not near unit length (never, for unit quaternions).
pub struct Compose;

impl batch::Lanes<8, 4> for Compose {
    const COMPUTE_BOUND: bool = false;
    #[inline(always)]
    fn lanes<F: Real>(&self, x: [F; 8]) -> ([F; 4], F::Mask) {
        qmath::unit_product([x[0], x[1], x[2], x[3]], [x[4], x[5], x[6], x[7]])
    }
}

#[cfg(test)]
mod tests {
    //! Four lanes at a time must give one lane's bits, and the batch with its slow lanes must
    //! give what the scalar functions give element by element.

    use super::*;
    use crate::axes::with_fixed_axes;
    use crate::batch::Lanes;
    use crate::fastmath::atan2;
    use crate::qmath::Sequence;

    /// The four-lane path is what these tests are about: on x86-64 it must be there.
    fn four_lanes_run() {
        #[cfg(target_arch = "x86_64")]
        assert!(std::arch::is_x86_feature_detected!("avx"), "no AVX: the four-lane path is not tested");
    }

    /// Xorshift: numbers of every magnitude (10^-20 … 10^20, both signs) and the special ones.
    struct Numbers(u64);
    impl Numbers {
        fn bits(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn any(&mut self) -> f64 {
            let b = self.bits();
            match b % 64 {
                0 => f64::NAN,
                1 => f64::INFINITY,
                2 => f64::NEG_INFINITY,
                3 => 0.0,
                4 => -0.0,
                5 => 1e200,
                6 => f64::MIN_POSITIVE / 8.0,
                _ => ((b >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((b % 41) as i32 - 20),
            }
        }
        /// Mostly unit numbers (rotation-like), now and then anything.
        fn near_unit(&mut self) -> f64 {
            if self.bits().is_multiple_of(16) {
                self.any()
            } else {
                (self.bits() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
            }
        }
    }

    /// The same bits, or both NaN (whose sign and payload IEEE leaves open).
    /// `batch::lanes` of `a` (threaded when long), and the special lanes' indices in order.
    fn specials<A: batch::Inputs<I> + ?Sized, K: Lanes<I, O> + Sync, const I: usize, const O: usize>(
        a: &A,
        k: &K,
    ) -> (Vec<[f64; O]>, Vec<usize>) {
        let specials = std::sync::Mutex::new(Vec::new());
        let out = batch::lanes(a, k, |i, _, _| {
            specials.lock().unwrap().push(i);
            Ok::<(), ()>(())
        })
        .unwrap();
        let mut specials = specials.into_inner().unwrap();
        specials.sort_unstable();
        (out, specials)
    }

    fn same<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
        a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
    }

    /// Rotations, some reflected, scaled, perturbed past scipy's tolerance (1e-12 off the
    /// diagonal of M Mᵀ) or just inside it, or with entries replaced by anything; rows of nine.
    fn matrices(n: usize) -> Vec<[f64; 9]> {
        let (mut normals, mut x) = (qmath::Normals::new(7), Numbers(0x9e37_79b9_7f4a_7c15));
        (0..n)
            .map(|i| {
                let mut m: [f64; 9] = qmath::to_rows(normals.rotation()).as_flattened().try_into().unwrap();
                match i % 8 {
                    0 => m[(i / 8) % 9] = x.any(),
                    1 => m.iter_mut().for_each(|e| *e = -*e),
                    2 => m[3..6].iter_mut().for_each(|e| *e *= 1.0 + 1e-6 * x.near_unit()),
                    3 => m[0] += 1e-13 * x.near_unit(),
                    4 => m.iter_mut().for_each(|e| *e = x.any()),
                    5 => m.iter_mut().for_each(|e| *e *= 1e160),
                    _ => {}
                }
                m
            })
            .collect()
    }

    fn rows(m: [f64; 9]) -> [[f64; 3]; 3] {
        [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
    }

    #[test]
    fn four_lanes_give_one_lanes_bits_from_matrices() {
        four_lanes_run();
        let a = matrices(100_003);
        for assume_valid in [false, true] {
            let k = FromMatrix { assume_valid };
            let (out, specials) = specials(a.as_slice(), &k);
            let mut want = Vec::new();
            for (i, &m) in a.iter().enumerate() {
                let (q, s) = k.lanes::<f64>(m);
                assert!(same(&out[i], &q), "matrix {i} {m:?}: {:?} against {q:?}", out[i]);
                if s {
                    want.push(i);
                }
            }
            assert_eq!(specials, want);
            // Five cases of eight go the slow way; assumed valid, only the non-finite and huge.
            let (lo, hi) =
                if assume_valid { (a.len() / 10, a.len() / 3) } else { (a.len() / 2, a.len() * 3 / 4) };
            assert!(want.len() > lo && want.len() < hi, "{} special", want.len());
        }
    }

    #[test]
    fn the_batch_gives_from_rows_element_by_element() {
        let a = matrices(20_001);
        let out = batch::lanes(a.as_slice(), &FromMatrix { assume_valid: false }, |_, m, q| {
            *q = qmath::from_rows(rows(m)).unwrap_or([-7.0; 4]);
            Ok::<(), ()>(())
        })
        .unwrap();
        let mut quick = 0;
        for (i, &m) in a.iter().enumerate() {
            let want = qmath::from_rows(rows(m)).unwrap_or([-7.0; 4]);
            assert!(same(&out[i], &want), "matrix {i} {m:?}: {:?} against {want:?}", out[i]);
            quick += usize::from(!FromMatrix { assume_valid: false }.lanes::<f64>(m).1);
        }
        assert!(quick > a.len() / 4, "only {quick} took the quick path");
    }

    #[test]
    fn unit_quaternions_of_rotations_in_the_quick_path() {
        let a = matrices(10_000);
        for &m in &a {
            let (q, special) = FromMatrix { assume_valid: false }.lanes::<f64>(m);
            if !special {
                let n = q.iter().map(|x| x * x).sum::<f64>();
                assert!((n - 1.0).abs() < 1e-15, "{m:?}: {q:?}");
                let back = qmath::to_rows(q).as_flattened().to_vec();
                assert!(back.iter().zip(&m).all(|(x, y)| (x - y).abs() < 1e-5), "{m:?}: {back:?}");
            }
        }
    }

    #[test]
    fn four_lanes_give_one_lanes_bits_for_euler_angles() {
        four_lanes_run();
        let mut x = Numbers(0x2545_f491_4f6c_dd1d);
        let mut normals = qmath::Normals::new(3);
        // Unit quaternions, locked ones (a rotation about one axis), and any numbers.
        let q: Vec<[f64; 4]> = (0..40_001)
            .map(|i| match i % 5 {
                0 => [0.0, 0.0, x.near_unit(), x.near_unit()],
                1 => [x.near_unit(), 0.0, 0.0, 0.0],
                2 => [x.any(), x.any(), x.any(), x.any()],
                _ => normals.rotation(),
            })
            .collect();
        let mut locked_seen = 0;
        for seq in ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] {
            for seq in [seq.to_string(), seq.to_uppercase()] {
                for degrees in [false, true] {
                    let k = Euler { s: Sequence::parse(&seq, true).unwrap(), degrees };
                    let fixed = with_fixed_axes!(k.s, f => specials(q.as_slice(), &Euler { s: f, degrees }));
                    let (out, specials) = specials(q.as_slice(), &k);
                    assert!(
                        same_batches(&fixed, &(out.clone(), specials.clone())),
                        "{seq}: the constant sequence"
                    );
                    let mut want = Vec::new();
                    for (i, &qi) in q.iter().enumerate() {
                        let (mut a, locked) = k.s.angles(qi);
                        if degrees {
                            a = a.map(f64::to_degrees);
                        }
                        assert!(same(&out[i], &a), "{seq} {qi:?}: {:?} against {a:?}", out[i]);
                        if locked {
                            want.push(i);
                        }
                    }
                    assert_eq!(specials, want, "{seq}");
                    locked_seen += want.len();
                }
            }
        }
        assert!(locked_seen > 1000);
    }

    /// Two batches' outputs (bit for bit) and special lanes.
    fn same_batches<const O: usize>(
        a: &(Vec<[f64; O]>, Vec<usize>),
        b: &(Vec<[f64; O]>, Vec<usize>),
    ) -> bool {
        a.0.len() == b.0.len() && a.0.iter().zip(&b.0).all(|(x, y)| same(x, y)) && a.1 == b.1
    }

    /// Four lanes at a time (and on threads) against one lane, bit for bit, specials too.
    fn lanes_match<K: Lanes<I, O> + Sync, const I: usize, const O: usize>(
        a: &[[f64; I]],
        k: &K,
        what: &str,
    ) -> usize {
        let (out, specials) = specials(a, k);
        let mut want = Vec::new();
        for (i, &x) in a.iter().enumerate() {
            let (y, s) = k.lanes::<f64>(x);
            assert!(same(&out[i], &y), "{what} {x:?}: {:?} against {y:?}", out[i]);
            if s {
                want.push(i);
            }
        }
        assert_eq!(specials, want, "{what}");
        want.len()
    }

    #[test]
    fn four_lanes_give_one_lanes_bits_for_rotation_vectors_and_euler_angles_in() {
        four_lanes_run();
        let mut x = Numbers(0x5851_f42d_4c95_7f2d);
        let v: Vec<[f64; 3]> = (0..120_001)
            .map(|i| match i % 4 {
                0 => [x.any(), x.any(), x.any()],
                1 => [1e-4 * x.near_unit(), 1e-4 * x.near_unit(), 0.0],
                _ => [4.0 * x.near_unit(), 4.0 * x.near_unit(), 4.0 * x.near_unit()],
            })
            .collect();
        for degrees in [false, true] {
            let special = lanes_match(&v, &FromRotvec { degrees }, "from_rotvec");
            assert!(special > 0 && special < v.len() / 4, "{special} special");
            for seq in ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] {
                for seq in [seq.to_string(), seq.to_uppercase()] {
                    let s = Sequence::parse(&seq, true).unwrap();
                    let v = &v[..20_003];
                    lanes_match(v, &FromEuler { s, degrees }, &seq);
                    let fixed = with_fixed_axes!(s, f => specials(v, &FromEuler { s: f, degrees }));
                    assert!(
                        same_batches(&fixed, &specials(v, &FromEuler { s, degrees })),
                        "{seq}: the constant sequence"
                    );
                }
            }
        }
        // The scalar function is the one-lane formula where that is not special.
        for &v in &v {
            let (q, special) = qmath::from_rotvec_lanes(v);
            if !special {
                assert!(same(&qmath::from_rotvec(v), &q));
            }
        }
    }

    #[test]
    fn four_lanes_give_one_lanes_bits_for_rotation_vectors_and_angles_out() {
        four_lanes_run();
        let mut x = Numbers(0x2545_f491_4f6c_dd1d);
        let mut normals = qmath::Normals::new(5);
        let q: Vec<[f64; 4]> = (0..100_003)
            .map(|i| match i % 6 {
                0 => [0.0, 0.0, 1e-5 * x.near_unit(), -1.0],
                1 => [0.0, -0.0, 0.0, 0.0],
                2 => [-1.0, 0.0, 0.0, 0.0],
                3 => [x.any(), x.any(), x.any(), x.any()],
                _ => normals.rotation(),
            })
            .collect();
        for degrees in [false, true] {
            lanes_match(&q, &ToRotvec { degrees }, "as_rotvec");
        }
        lanes_match(&q, &Magnitude, "magnitude");
        for scalar_first in [false, true] {
            let specials = lanes_match(&q, &Normalize { scalar_first }, "normalize");
            // The zeros and the lanes of extreme magnitude at least, not everything.
            assert!(specials >= q.len() / 6 && specials < q.len() / 2, "{specials}");
        }
    }

    #[test]
    fn four_lanes_compose_as_one_lane_does() {
        four_lanes_run();
        // 100,003 results are written through the caches; 600,001 (19 MB) past them.
        for n in [100_003, 600_001] {
            compose_lanes(n);
        }
    }

    fn compose_lanes(n: usize) {
        let mut x = Numbers(0x1234_5678_9abc_def0);
        let mut normals = qmath::Normals::new(9);
        let (a, b): (Vec<[f64; 4]>, Vec<[f64; 4]>) = (0..n)
            .map(|i| {
                if i % 5 == 0 {
                    ([x.any(), x.any(), x.any(), x.any()], normals.rotation())
                } else {
                    (normals.rotation(), normals.rotation())
                }
            })
            .unzip();
        let pairs = batch::Pair(&a, &b);
        let (out, specials) = specials(&pairs, &Compose);
        // The pairs of unit quaternions are never special; those of any magnitude nearly
        // always are.
        assert!(specials.iter().all(|i| i % 5 == 0) && specials.len() > a.len() / 6, "{}", specials.len());
        for i in 0..a.len() {
            if specials.binary_search(&i).is_err() {
                assert!(same(&out[i], &qmath::compose_unit(a[i], b[i])), "{:?} {:?}", a[i], b[i]);
            }
        }
        // And the unit ones come out at unit length to an ulp or two.
        for (i, q) in out.iter().enumerate().filter(|(i, _)| i % 5 != 0) {
            let n: f64 = q.iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-15, "{i}: {n}");
        }
    }

    /// A lane-wise `atan2` for the test below.
    struct Atan2;
    impl batch::Lanes<2, 1> for Atan2 {
        #[inline(always)]
        fn lanes<F: Real>(&self, x: [F; 2]) -> ([F; 1], F::Mask) {
            ([atan2(x[0], x[1])], x[0].is_sign_negative())
        }
    }

    #[test]
    fn four_lanes_give_one_lanes_bits_for_atan2() {
        four_lanes_run();
        let mut x = Numbers(0x1234_5678_9abc_def0);
        let zeros = [0.0, -0.0, 1.0, -1.0, 1e-300, -1e300];
        let mut a: Vec<[f64; 2]> = zeros.iter().flat_map(|&y| zeros.map(|x| [y, x])).collect();
        a.extend((0..200_000).map(|_| [x.any(), x.any()]));
        let (out, specials) = specials(a.as_slice(), &Atan2);
        for (i, &[y, x]) in a.iter().enumerate() {
            assert_eq!(out[i][0].to_bits(), atan2(y, x).to_bits(), "atan2({y:e}, {x:e})");
        }
        let negative: Vec<usize> = (0..a.len()).filter(|&i| a[i][0].is_sign_negative()).collect();
        assert_eq!(specials, negative);
    }
}
