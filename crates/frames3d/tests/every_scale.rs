//! Inverses right at every scale: a well-conditioned matrix `M` scaled by `2ᵉ` has the inverse
//! `2⁻ᵉ·M⁻¹` exactly, for every `e` at which both are representable; the library's answer must
//! be `Ok` and within a few `cond·ε` of it (relative, in the Frobenius norm), and a singular
//! matrix must be `Err(Singular)` at every scale. The oracle is nalgebra's `f64` inverse of the
//! unscaled matrix.

use frames3d::{DMat3, DMat4, DTransform, DVec3, Error, Mat3, Mat4, Transform, Vec3, typed};
use nalgebra as na;
use proptest::prelude::*;

/// `M = 3I + R`, `R`'s entries in [−1, 1]: condition number below 10.
fn well_conditioned3() -> impl Strategy<Value = [[f64; 3]; 3]> {
    prop::array::uniform3(prop::array::uniform3(-1.0f64..1.0)).prop_map(|r| {
        core::array::from_fn(|j| core::array::from_fn(|i| r[j][i] + if i == j { 3.0 } else { 0.0 }))
    })
}

fn well_conditioned4() -> impl Strategy<Value = [[f64; 4]; 4]> {
    prop::array::uniform4(prop::array::uniform4(-1.0f64..1.0)).prop_map(|r| {
        core::array::from_fn(|j| core::array::from_fn(|i| r[j][i] + if i == j { 4.0 } else { 0.0 }))
    })
}

fn pow2(e: i32) -> f64 {
    // 2ᵉ for e in the whole f64 range, in two steps where one would not be representable.
    2f64.powi(e / 2) * 2f64.powi(e - e / 2)
}

/// ‖got − want‖_F / ‖want‖_F, in f64, each `want` element `2⁻ᵉ·w` formed as `w·2⁻ᵉ` exactly.
fn rel_error(got: &[f64], want: &[f64], e: i32) -> f64 {
    let (mut num, mut den) = (0.0f64, 0.0f64);
    // Compare at the unscaled size: got·2ᵉ against w (exact scalings, no overflow here).
    for (&g, &w) in got.iter().zip(want) {
        let g = g * pow2(e / 2) * pow2(e - e / 2);
        num += (g - w) * (g - w);
        den += w * w;
    }
    (num / den).sqrt()
}

fn na3(m: &[[f64; 3]; 3]) -> na::Matrix3<f64> {
    na::Matrix3::from_column_slice(m.as_flattened())
}

fn na4(m: &[[f64; 4]; 4]) -> na::Matrix4<f64> {
    na::Matrix4::from_column_slice(m.as_flattened())
}

const F32_EXPONENTS: core::ops::RangeInclusive<i32> = -120..=120;
const F64_EXPONENTS: core::ops::RangeInclusive<i32> = -1000..=1000;

proptest! {
    #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]

    #[test]
    fn mat3_inverse_at_every_scale(m in well_conditioned3(), e32 in F32_EXPONENTS, e64 in F64_EXPONENTS) {
        // f32: the f32 entries themselves, so the oracle inverts exactly the matrix given.
        let m32: [[f32; 3]; 3] = m.map(|c| c.map(|v| v as f32));
        let exact = na3(&m32.map(|c| c.map(f64::from))).try_inverse().unwrap();
        let s = 2f32.powi(e32);
        let a = Mat3::from_cols_array_2d(&m32.map(|c| c.map(|v| v * s)));
        let inv = a.try_inverse();
        prop_assert!(inv.is_ok(), "2^{e32}: {inv:?}");
        let got: Vec<f64> = inv.unwrap().to_cols_array().iter().map(|&v| f64::from(v)).collect();
        let err = rel_error(&got, exact.as_slice(), e32);
        prop_assert!(err < 64.0 * f64::from(f32::EPSILON), "2^{e32}: error {err:e}");

        let exact = na3(&m).try_inverse().unwrap();
        let a = DMat3::from_cols_array_2d(&m.map(|c| c.map(|v| v * pow2(e64))));
        let inv = a.try_inverse();
        prop_assert!(inv.is_ok(), "2^{e64}: {inv:?}");
        let err = rel_error(&inv.unwrap().to_cols_array(), exact.as_slice(), e64);
        prop_assert!(err < 64.0 * f64::EPSILON, "2^{e64}: error {err:e}");
    }

    #[test]
    fn mat4_inverse_at_every_scale(m in well_conditioned4(), e32 in F32_EXPONENTS, e64 in F64_EXPONENTS) {
        let m32: [[f32; 4]; 4] = m.map(|c| c.map(|v| v as f32));
        let exact = na4(&m32.map(|c| c.map(f64::from))).try_inverse().unwrap();
        let s = 2f32.powi(e32);
        let inv = Mat4::from_cols_array_2d(&m32.map(|c| c.map(|v| v * s))).try_inverse();
        prop_assert!(inv.is_ok(), "2^{e32}: {inv:?}");
        let got: Vec<f64> = inv.unwrap().to_cols_array().iter().map(|&v| f64::from(v)).collect();
        let err = rel_error(&got, exact.as_slice(), e32);
        prop_assert!(err < 64.0 * f64::from(f32::EPSILON), "2^{e32}: error {err:e}");

        let exact = na4(&m).try_inverse().unwrap();
        let inv = DMat4::from_cols_array_2d(&m.map(|c| c.map(|v| v * pow2(e64)))).try_inverse();
        prop_assert!(inv.is_ok(), "2^{e64}: {inv:?}");
        let err = rel_error(&inv.unwrap().to_cols_array(), exact.as_slice(), e64);
        prop_assert!(err < 64.0 * f64::EPSILON, "2^{e64}: error {err:e}");
    }

    /// An affine matrix `[2ᵉA 2ᵉd; 0 1]`: its inverse `[2⁻ᵉA⁻¹ −A⁻¹d; 0 1]` (the shift does
    /// not scale) through `try_inverse_affine`, `Transform::try_from_matrix`, and `Basis`/`Frame`.
    #[test]
    fn affine_inverse_basis_and_frame_at_every_scale(
        m in well_conditioned3(),
        d in prop::array::uniform3(-10.0f64..10.0),
        e in F64_EXPONENTS,
        e32 in F32_EXPONENTS,
    ) {
        let s = pow2(e);
        let a = DMat3::from_cols_array_2d(&m.map(|c| c.map(|v| v * s)));
        let shift = DVec3::from_array(d.map(|v| v * s));
        let affine = DMat4::from_mat3_translation(a, shift);
        let exact = na3(&m).try_inverse().unwrap();
        let inv = affine.try_inverse_affine();
        prop_assert!(inv.is_ok(), "2^{e}: {inv:?}");
        let inv = inv.unwrap();
        let lin: Vec<f64> = inv.to_mat3().to_cols_array().to_vec();
        prop_assert!(rel_error(&lin, exact.as_slice(), e) < 64.0 * f64::EPSILON, "2^{e}");
        let t = -(exact * na::Vector3::from_column_slice(&d));
        let got = inv.translation_part();
        let terr = ((got.x - t.x).powi(2) + (got.y - t.y).powi(2) + (got.z - t.z).powi(2)).sqrt() / t.norm().max(1e-300);
        prop_assert!(terr < 1e3 * f64::EPSILON, "2^{e}: shift {got:?} vs {t:?}");
        prop_assert!(DTransform::try_from_matrix(affine).is_ok(), "2^{e}");

        // Basis and Frame on the same columns: to_local inverts to_parent.
        let cols = a.to_cols_array_2d();
        let v = |j: usize| DVec3::from_array([cols[j][0], cols[j][1], cols[j][2]]);
        let basis = frames3d::DBasis3::try_new(v(0), v(1), v(2));
        prop_assert!(basis.is_ok(), "2^{e}: {basis:?}");
        let b = basis.unwrap();
        let x = DVec3::new(0.3, -0.7, 0.2);
        let back = b.to_local(b.to_parent(x));
        prop_assert!((back - x).length() < 1e3 * f64::EPSILON, "2^{e}: {back:?}");
        let frame = frames3d::DFrame::try_new(v(0), v(1), v(2), frames3d::DPoint3::from_vector(shift));
        prop_assert!(frame.is_ok(), "2^{e}: {frame:?}");

        // f32: the same for a Transform from a matrix.
        let s32 = 2f32.powi(e32);
        let m32 = m.map(|c| c.map(|v| v as f32 * s32));
        let t32 = Transform::try_from_matrix(Mat4::from_mat3_translation(Mat3::from_cols_array_2d(&m32), Vec3::ZERO));
        prop_assert!(t32.is_ok(), "2^{e32}: {t32:?}");
    }

    /// A singular matrix is singular at every scale, in both precisions.
    #[test]
    fn singular_at_every_scale(m in well_conditioned3(), k in -2.0f64..2.0, e32 in F32_EXPONENTS, e64 in F64_EXPONENTS) {
        // The third column a combination of the first two (exactly, in small integers).
        let mut m = m.map(|c| c.map(|v| (v * 8.0).round()));
        let k = k.round();
        m[2] = core::array::from_fn(|i| m[0][i] + k * m[1][i]);
        let s = pow2(e64);
        prop_assert_eq!(DMat3::from_cols_array_2d(&m.map(|c| c.map(|v| v * s))).try_inverse(), Err(Error::Singular));
        let s32 = 2f32.powi(e32);
        let m32 = m.map(|c| c.map(|v| v as f32 * s32));
        prop_assert_eq!(Mat3::from_cols_array_2d(&m32).try_inverse(), Err(Error::Singular));
    }
}

/// A random N×N matrix `U·diag(σ)·Vᵀ` with `U`, `V` orthogonal (QR of Gaussian-like
/// matrices) and singular values from 1 down to `1/κ`, so its 2-norm condition number is `κ`.
fn with_condition<const N: usize>(
    seed: [[f64; N]; N],
    seed2: [[f64; N]; N],
    spread: [f64; N],
    kappa: f64,
) -> [[f64; N]; N]
where
    na::Const<N>: na::DimMin<na::Const<N>, Output = na::Const<N>>,
{
    let q = |m: [[f64; N]; N]| na::SMatrix::<f64, N, N>::from_column_slice(m.as_flattened()).qr().q();
    let (u, v) = (q(seed), q(seed2));
    let sigma = na::SVector::<f64, N>::from_fn(|i, _| match i {
        0 => 1.0,
        i if i == N - 1 => 1.0 / kappa,
        i => kappa.powf(-spread[i]),
    });
    let m = u * na::SMatrix::<f64, N, N>::from_diagonal(&sigma) * v.transpose();
    core::array::from_fn(|j| core::array::from_fn(|i| m[(i, j)]))
}

/// `κ_F = ‖A‖_F‖A⁻¹‖_F` and `A⁻¹` of a matrix given in f64: nalgebra's LU inverse `X` (its
/// `try_inverse` of a 4×4 uses cofactors, and left `‖AX − I‖` near 10 for a matrix with
/// κ = 10⁶ and three small singular values, where frames3d's leaves 10⁻¹⁰) refined once
/// by `X + X(I − AX)` with the residual formed exactly (products split by `mul_add`, sums in
/// two parts), so its relative error is about `(κε)²`, far below the bounds tested.
fn condition<const N: usize>(m: &[[f64; N]; N]) -> (f64, na::DMatrix<f64>) {
    let a = na::DMatrix::from_column_slice(N, N, m.as_flattened());
    let x = a.clone().lu().try_inverse().unwrap();
    let residual = na::DMatrix::from_fn(N, N, |i, j| {
        let (mut hi, mut lo) = (if i == j { 1.0 } else { 0.0 }, 0.0f64);
        for k in 0..N {
            let p = -a[(i, k)] * x[(k, j)];
            let perr = (-a[(i, k)]).mul_add(x[(k, j)], -p);
            let s = hi + p;
            let bb = s - hi;
            lo += (hi - (s - bb)) + (p - bb) + perr;
            hi = s;
        }
        hi + lo
    });
    let inv = &x + &x * residual;
    (a.norm() * inv.norm(), inv)
}

/// `got`, the inverse of `m` scaled by `2ᵉ`, is `Ok` and within `K·κ_F·ε` of the exact
/// inverse, unless that inverse is beyond `max` (then `Err(Overflow)` is right too).
fn within_bound<const N: usize>(
    m: &[[f64; N]; N],
    got: Result<Vec<f64>, Error>,
    e: i32,
    eps: f64,
    max: f64,
) -> Result<(), TestCaseError> {
    let (kappa, exact) = condition(m);
    let largest = exact.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // Beyond the range (with a factor 2 for rounding) when largest·2⁻ᵉ > max/2.
    if largest.log2() - f64::from(e) > max.log2() - 1.0 {
        prop_assert!(matches!(got, Ok(_) | Err(Error::Overflow)), "{N}×{N} κ {kappa:e}, 2^{e}: {got:?}");
        return Ok(());
    }
    prop_assert!(got.is_ok(), "{N}×{N} κ {kappa:e}, 2^{e}: {got:?}");
    let err = rel_error(&got.unwrap(), exact.as_slice(), e);
    prop_assert!(
        err <= K * kappa * eps,
        "{N}×{N} κ {kappa:e}, 2^{e}: error {err:e}, {:.1}·κε",
        err / kappa / eps
    );
    Ok(())
}

/// The stated bound's constant: the inverses' rustdoc promise `K·κ_F·ε`. (Measured: below 2.)
const K: f64 = 16.0;

/// Entries with 12 significant bits, so that sums of two of them are exact in `f32` while
/// their products, and so the eliminations and cofactors, round.
fn short() -> impl Strategy<Value = f64> {
    (-4096i32..4096, -3i32..3).prop_map(|(m, e)| f64::from(m) / 4096.0 * 2f64.powi(e))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    /// Matrices of every condition number below `1/(512ε)` at every scale: `Ok`, within
    /// `K·κ_F·ε` of the exact inverse (relative, Frobenius norm), as the rustdoc of each
    /// inverse states.
    #[test]
    fn inverses_within_the_stated_bound_at_every_condition(
        s3 in prop::array::uniform3(prop::array::uniform3(-1.0f64..1.0)),
        t3 in prop::array::uniform3(prop::array::uniform3(-1.0f64..1.0)),
        s4 in prop::array::uniform4(prop::array::uniform4(-1.0f64..1.0)),
        t4 in prop::array::uniform4(prop::array::uniform4(-1.0f64..1.0)),
        spread in prop::array::uniform4(0.0f64..1.0),
        digits in 0.0f64..1.0,
        e32 in F32_EXPONENTS,
        e64 in F64_EXPONENTS,
    ) {
        let limit = |eps: f64| (1.0 / (512.0 * eps)).log10();
        let k32 = 10f64.powf(digits * limit(f64::from(f32::EPSILON)));
        let k64 = 10f64.powf(digits * limit(f64::EPSILON));
        let spread3 = [spread[0], spread[1], spread[2]];

        // f32, against the f64 inverse of the very f32 matrix.
        let m = with_condition(s3, t3, spread3, k32).map(|c| c.map(|v| f64::from(v as f32)));
        let s = 2f32.powi(e32);
        let got = Mat3::from_cols_array_2d(&m.map(|c| c.map(|v| v as f32 * s))).try_inverse();
        within_bound(&m, got.map(|i| i.to_cols_array().map(f64::from).to_vec()), e32, f64::from(f32::EPSILON), f64::from(f32::MAX))?;
        let m = with_condition(s4, t4, spread, k32).map(|c| c.map(|v| f64::from(v as f32)));
        let got = Mat4::from_cols_array_2d(&m.map(|c| c.map(|v| v as f32 * s))).try_inverse();
        within_bound(&m, got.map(|i| i.to_cols_array().map(f64::from).to_vec()), e32, f64::from(f32::EPSILON), f64::from(f32::MAX))?;

        // f64, against the refined f64 inverse.
        let m = with_condition(s3, t3, spread3, k64);
        let got = DMat3::from_cols_array_2d(&m.map(|c| c.map(|v| v * pow2(e64)))).try_inverse();
        within_bound(&m, got.map(|i| i.to_cols_array().to_vec()), e64, f64::EPSILON, f64::MAX)?;
        let m = with_condition(s4, t4, spread, k64);
        let got = DMat4::from_cols_array_2d(&m.map(|c| c.map(|v| v * pow2(e64)))).try_inverse();
        within_bound(&m, got.map(|i| i.to_cols_array().to_vec()), e64, f64::EPSILON, f64::MAX)?;
    }

    /// Exactly singular matrices whose arithmetic rounds (a column the sum of two others, a
    /// row the sum of two others, rank one with power-of-two multiples) are `Err(Singular)` at
    /// every scale, in both precisions.
    #[test]
    fn exactly_singular_with_rounding_at_every_scale(
        c in prop::array::uniform4(prop::array::uniform4(short())),
        k in prop::array::uniform4(-4i32..4),
        which in 0usize..3,
        e32 in F32_EXPONENTS,
        e64 in F64_EXPONENTS,
    ) {
        let mut m4 = c;
        match which {
            0 => m4[3] = core::array::from_fn(|i| c[0][i] + c[1][i]),
            1 => m4.iter_mut().for_each(|col| col[3] = col[0] - col[2]),
            _ => m4 = core::array::from_fn(|j| c[0].map(|v| v * 2f64.powi(k[j]))),
        }
        let m3: [[f64; 3]; 3] = core::array::from_fn(|j| {
            let col = if which == 0 && j == 2 { m4[3] } else { m4[j] };
            let mut r = [col[0], col[1], col[2]];
            if which == 1 { r[2] = r[0] - r[1]; }
            r
        });
        // Skip the draws that are singular only by being zero somewhere (still Singular).
        let s = pow2(e64);
        prop_assert_eq!(DMat4::from_cols_array_2d(&m4.map(|c| c.map(|v| v * s))).try_inverse(), Err(Error::Singular), "{:?}", m4);
        prop_assert_eq!(DMat3::from_cols_array_2d(&m3.map(|c| c.map(|v| v * s))).try_inverse(), Err(Error::Singular), "{:?}", m3);
        let s32 = 2f32.powi(e32);
        let f = |v: f64| v as f32 * s32;
        prop_assert_eq!(Mat4::from_cols_array_2d(&m4.map(|c| c.map(f))).try_inverse(), Err(Error::Singular), "{:?}", m4);
        prop_assert_eq!(Mat3::from_cols_array_2d(&m3.map(|c| c.map(f))).try_inverse(), Err(Error::Singular), "{:?}", m3);
    }
}

/// The cases the issue found, each now right.
#[test]
fn the_reported_cases() {
    for s in [1e13f32, 1e16, 1e19, 1e-15, 1e-30] {
        let inv = Mat3::from_diagonal(Vec3::splat(s)).try_inverse().unwrap();
        assert!((inv.col(0).x * s - 1.0).abs() < 1e-6, "{s}: {inv:?}");
    }
    let m = Mat4::from_cols_array_2d(&[
        [1e12, 0.0, 0.0, 0.0],
        [0.0, 1e12, 0.0, 0.0],
        [0.0, 0.0, 1e12, 0.0],
        [0.0, 0.0, 0.0, 1e10],
    ]);
    let inv = m.try_inverse().unwrap();
    assert!((inv.col(3).w * 1e10 - 1.0).abs() < 1e-6 && (inv.col(0).x * 1e12 - 1.0).abs() < 1e-6, "{inv:?}");
    let b = frames3d::Basis3::try_new(Vec3::X * 1e13, Vec3::Y * 1e13, Vec3::Z * 1e13).unwrap();
    assert!((b.to_local(Vec3::new(1e13, 0.0, 0.0)).x - 1.0).abs() < 1e-6);
    assert!(frames3d::Basis3::try_new(Vec3::X * 1e-20, Vec3::Y * 1e-20, Vec3::Z * 1e-20).is_ok());
    let big = Mat4::from_mat3_translation(Mat3::from_diagonal(Vec3::splat(1e15)), Vec3::splat(1e15));
    assert!(big.try_inverse().is_ok() && big.try_inverse_affine().is_ok());
    for s in [1e103f64, 1e107, 1e-107, 1e-300, 1e300] {
        let inv = DMat3::from_diagonal(DVec3::splat(s)).try_inverse().unwrap();
        assert!((inv.col(0).x * s - 1.0).abs() < 1e-14, "{s}: {inv:?}");
    }
    let _: typed::Vec3<frames3d::Untyped> = typed::Vec3::ZERO;
}

/// The largest element-wise difference of two 4×4 matrices.
fn max_diff(a: [f64; 16], b: [f64; 16]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    /// The lecture's alignment product agrees with Rodrigues for axes near x (y and z scaled by
    /// 2ᵉ, down to the subnormals), for huge axes and for any scale of the whole axis.
    #[test]
    fn alignment_product_at_every_axis(
        yz in prop::array::uniform2(-1.0f64..1.0),
        e32 in -140i32..0,
        e64 in -1070i32..0,
        whole in -100i32..100,
        angle in -3.2f64..3.2,
    ) {
        use frames3d::axis::{AxisAlignment, try_rodrigues_matrix};
        let s = 2f32.powi(whole);
        let u = Vec3::new(1.0, yz[0] as f32 * 2f32.powi(e32), yz[1] as f32 * 2f32.powi(e32)) * s;
        let r = AxisAlignment::try_new(u).unwrap().rotation(angle as f32);
        let want = Mat4::from_mat3(try_rodrigues_matrix(u, angle as f32).unwrap());
        let (a, b) = (r.to_cols_array().map(f64::from), want.to_cols_array().map(f64::from));
        prop_assert!(max_diff(a, b) < 4e-6, "{u:?}: {r:?} vs {want:?}");

        let u = DVec3::new(1.0, yz[0] * pow2(e64), yz[1] * pow2(e64)) * pow2(whole * 9);
        let r = AxisAlignment::try_new(u).unwrap().rotation(angle);
        let want = DMat4::from_mat3(try_rodrigues_matrix(u, angle).unwrap());
        prop_assert!(max_diff(r.to_cols_array(), want.to_cols_array()) < 1e-14, "{u:?}");
    }
}

#[test]
fn the_reported_axes() {
    use frames3d::axis::{AxisAlignment, try_rodrigues_matrix};
    for u in [Vec3::new(1.0, 1e-22, 1e-22), Vec3::new(6.71e22, -1.0, 2.0)] {
        for angle in [0.0f32, 0.5, 3.0] {
            let r = AxisAlignment::try_new(u).unwrap().rotation(angle);
            let want = Mat4::from_mat3(try_rodrigues_matrix(u, angle).unwrap());
            let diff = max_diff(r.to_cols_array().map(f64::from), want.to_cols_array().map(f64::from));
            assert!(diff < 4e-6, "{u:?} at {angle}: {diff}");
        }
    }
    let u = DVec3::new(1.0, 1e-160, 1e-160);
    let diff = max_diff(
        AxisAlignment::try_new(u).unwrap().rotation(0.7).to_cols_array(),
        DMat4::from_mat3(try_rodrigues_matrix(u, 0.7).unwrap()).to_cols_array(),
    );
    assert!(diff < 1e-15, "{diff}");
}

/// Finite input never gives an `Ok` holding ∞ or NaN: the cases the issue found.
#[test]
fn no_ok_infinity_from_finite_input() {
    use frames3d::{DPoint3, Point3, Quat, Vec4};
    assert_eq!(Point3::try_from_homogeneous(Vec4::new(1e30, 0.0, 0.0, 1e-10)), Err(Error::Overflow));
    let p = Mat4::try_perspective(1.0, 1.0, 0.1, 10.0).unwrap();
    let r = p.try_project_point(Point3::new(1.0, 0.0, -1e-39));
    assert!(r.is_err() || r.unwrap().is_finite(), "{r:?}");
    let (a, b) = (Point3::new(f32::MAX, 0.0, 0.0), Point3::new(-f32::MAX, 0.0, 0.0));
    assert_eq!(Point3::try_affine_combination(&[(0.5, a), (0.5, b)]), Ok(Point3::ORIGIN));
    assert_eq!(Point3::try_barycentric(a, b, Point3::ORIGIN, [0.5, 0.5, 0.0]), Ok(Point3::ORIGIN));
    let (a, b) = (DPoint3::new(f64::MAX, -f64::MAX, 1.0), DPoint3::new(-f64::MAX, f64::MAX, 3.0));
    assert_eq!(DPoint3::try_affine_combination(&[(0.5, a), (0.5, b)]), Ok(DPoint3::new(0.0, 0.0, 2.0)));
    // The same combination whose answer is beyond the range is an error, not ∞.
    let c = Point3::try_affine_combination(&[(2.0, Point3::new(f32::MAX, 0.0, 0.0)), (-1.0, Point3::ORIGIN)]);
    assert_eq!(c, Err(Error::Overflow));
    // A quaternion of any finite length rotates by its direction.
    let q = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2) * 1e20;
    let v = q.try_sandwich(Vec3::new(1e20, 0.0, 0.0)).unwrap();
    assert!((v - Vec3::new(0.0, 1e20, 0.0)).length() < 1e14, "{v:?}");
    assert_eq!(Quat::from_wxyz(0.0, 0.0, 0.0, 0.0).try_sandwich(Vec3::X), Err(Error::ZeroQuaternion));
}

/// From `fuzz/` (`inverses`): two rows that differ only by a subnormal, at 10⁻²⁵ (κ ≈ 10¹⁷):
/// `Err(Singular)` is right. (The fuzz oracle's refinement had turned its inverse into one of
/// κ ≈ 20; it now trusts only what the unrefined LU already finds well-conditioned.)
#[test]
fn nearly_equal_rows_with_subnormals_are_singular() {
    let a: [f32; 16] = [
        2.3318e-41,
        0.0,
        2.0679678e-25,
        1.2123873e-25,
        1.2123873e-25,
        1.2123873e-25,
        -7.923e-42,
        1.2123873e-25,
        1.2123873e-25,
        1.2123873e-25,
        1.2123873e-25,
        2.031174e-39,
        1.2123873e-25,
        1.2123873e-25,
        2.0524926e-25,
        1.2123873e-25,
    ];
    let m = na::DMatrix::from_iterator(4, 4, a.iter().map(|&v| f64::from(v)));
    let kappa = m.norm() * m.clone().lu().try_inverse().unwrap().norm();
    assert!(kappa > 1e16, "{kappa:e}");
    assert_eq!(Mat4::from_cols_array(&a).try_inverse(), Err(Error::Singular));
}

/// From CI (`inverses_within_the_stated_bound_at_every_condition`): a 4×4 `f32` matrix with
/// `κ₂ ≈ 1.6·10⁴` (below `1/(512ε)`) and `κ₁ ≈ 4.6·10⁴` was `Err(Singular)`: equilibrating its
/// rows and columns raised `κ₁` past `1/(128ε)`. The test now passes where either the
/// equilibrated matrix or the matrix as given is regular.
#[test]
fn equilibration_that_raises_the_condition_is_not_singular() {
    let rows: [[f32; 4]; 4] = [
        [-0.087_508_19, 0.349_070_58, -0.002_496_830_7, 0.108_559_48],
        [-0.465_408_53, 0.493_302_67, -0.186_641_45, -0.200_379_95],
        [0.131_371_9, -0.504_474_5, 0.002_266_592_6, -0.148_845_37],
        [-0.197_197_38, -0.495_716_36, -0.176_243_96, -0.481_040_54],
    ];
    let a = na::Matrix4::from_fn(|i, j| f64::from(rows[i][j]));
    let exact = a.try_inverse().unwrap();
    let kappa = a.norm() * exact.norm();
    assert!(kappa < 1.0 / (512.0 * f64::from(f32::EPSILON)) * 2.0, "{kappa:e}");
    for e in [-100, -7, 0, 9, 120] {
        let s = 2f32.powi(e);
        let inv = Mat4::from_rows(rows.map(|r| r.map(|v| v * s))).try_inverse();
        let inv = inv.unwrap_or_else(|err| panic!("2^{e}: {err:?}"));
        let got: Vec<f64> = inv.to_cols_array().iter().map(|&v| f64::from(v)).collect();
        let err = rel_error(&got, exact.as_slice(), e);
        assert!(err < K * kappa * f64::from(f32::EPSILON), "2^{e}: {err:e}");
    }
}

/// `slerp` and `nlerp` are total: zero quaternions give the identity, inputs of any finite
/// length give what their unit versions give, an extreme `t` gives a unit quaternion, and a
/// non-finite input gives NaN (never from finite input).
#[test]
fn slerp_and_nlerp_at_every_length() {
    use frames3d::{DQuat, Quat};
    let (a, b) = (Quat::from_rotation_x(0.3), Quat::from_rotation_y(1.1));
    assert_eq!(
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0).slerp(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5),
        Quat::IDENTITY
    );
    assert_eq!(
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0).nlerp(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5),
        Quat::IDENTITY
    );
    assert_eq!(
        DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0).slerp(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5),
        DQuat::IDENTITY
    );
    assert_eq!(
        DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0).nlerp(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5),
        DQuat::IDENTITY
    );
    for t in [0.0f32, 0.25, 0.5, 1.0] {
        let (s, n) = (a.slerp(b, t), a.nlerp(b, t));
        // Down to where the components are still normal numbers (below, the inputs themselves
        // lose their digits).
        for k in [1e-30f32, 1e-36, 1e30, 1e38] {
            let (sa, sb) = (a * k, b * k);
            let (s2, n2) = (sa.slerp(sb, t), sa.nlerp(sb, t));
            for (got, want) in [(s2, s), (n2, n)] {
                let d = (got - want).length();
                assert!(d < 4.0 * f32::EPSILON, "k {k}, t {t}: {got:?} vs {want:?}");
            }
        }
    }
    for t in [1e30f32, -1e30, f32::MAX] {
        for q in [a.slerp(b, t), a.nlerp(b, t), (a * 1e38).nlerp(b * 1e38, t)] {
            assert!(
                q.to_array().iter().all(|v| v.is_finite()) && (q.length() - 1.0).abs() < 1e-5,
                "t {t}: {q:?}"
            );
        }
    }
    let nan = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
    assert!(a.slerp(nan, 0.5).x.is_nan() && a.nlerp(nan, 0.5).x.is_nan() && a.slerp(b, f32::NAN).w.is_nan());
    let (da, db) = (DQuat::from_rotation_x(0.3), DQuat::from_rotation_y(1.1));
    for k in [1e-300f64, 1e-306, 1e300, 1e307] {
        let d = ((da * k).slerp(db * k, 0.3) - da.slerp(db, 0.3)).length();
        assert!(d < 4.0 * f64::EPSILON, "k {k}: {d:e}");
        let d = ((da * k).nlerp(db * k, 0.3) - da.nlerp(db, 0.3)).length();
        assert!(d < 4.0 * f64::EPSILON, "k {k}: {d:e}");
    }
}
