//! The SIMD kernels agree with the scalar reference bit for bit: same operations, same order.
//! (On aarch64 this tests the NEON kernels, under qemu in CI; on targets without SIMD kernels,
//! and with `scalar-math`, the scalar code against itself; the rest of the suite then checks
//! it against the oracles.)

use proptest::prelude::*;

use super::scalar;
use crate::{Affine, Error, Mat3, Mat4, Matrix3, Matrix4, Point, Quaternion, Real, Vector};

/// The scalar reference in the types' own terms, so that each test reads `kernel` against
/// `reference` side by side.
trait Reference: Sized {
    fn inverse_scalar(self) -> Result<Self, Error>;
}

impl<T: Real> Reference for Matrix3<T> {
    fn inverse_scalar(self) -> Result<Self, Error> {
        scalar::mat3_inverse(self.m).map(|m| Matrix3 { m })
    }
}

impl<T: Real> Reference for Matrix4<T> {
    fn inverse_scalar(self) -> Result<Self, Error> {
        scalar::mat4_inverse(self.m).map(|m| Matrix4 { m })
    }
}

trait Reference4<T> {
    fn inverse_affine_scalar(self) -> Result<Matrix4<T>, Error>;
    fn determinant_scalar(self) -> T;
}

impl<T: Real> Reference4<T> for Matrix4<T> {
    fn inverse_affine_scalar(self) -> Result<Self, Error> {
        scalar::mat4_affine_inverse(self.m).map(|m| Matrix4 { m })
    }
    fn determinant_scalar(self) -> T {
        scalar::mat4_determinant(&self.m)
    }
}

trait QuatReference<T>: Sized {
    fn slerp_scalar(self, b: Self, t: T) -> Self;
    fn try_from_mat3_scalar(m: Matrix3<T>) -> Result<Self, Error>;
}

impl<T: Real> QuatReference<T> for Quaternion<T> {
    fn slerp_scalar(self, b: Self, t: T) -> Self {
        Quaternion::from_array(scalar::quat_slerp(self.to_array(), b.to_array(), t))
    }
    fn try_from_mat3_scalar(m: Matrix3<T>) -> Result<Self, Error> {
        scalar::quat_from_mat3(m.m).map(Quaternion::from_array)
    }
}

/// `Affine::try_rotation_about` on the scalar reference: the same checks, then
/// `scalar::rotation_about` for the matrices.
fn rotation_about_scalar<T: Real>(axis: Vector<T>, angle: T, p0: Point<T>) -> Result<Affine<T>, Error> {
    Affine::rotation_about_by(axis, angle, p0, scalar::rotation_about)
}

fn scalar_mul_vec4<T: crate::Real>(m: &[[T; 4]; 4], v: [T; 4]) -> [T; 4] {
    core::array::from_fn(|i| m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2] + m[3][i] * v[3])
}

/// The same bits, or both NaN (payloads may differ), in either precision.
fn same_bits<T: crate::Real>(g: T, e: T) -> bool {
    g.to_f64().to_bits() == e.to_f64().to_bits() || (g.is_nan() && e.is_nan())
}

/// `Matrix4 * Matrix4` and `Matrix4 * Vector4` (the kernels) against the scalar order.
fn products_agree<T: crate::Real>(a: [T; 16], b: [T; 16]) -> Result<(), TestCaseError> {
    let (ma, mb) = (crate::Matrix4::from_cols_array(&a), crate::Matrix4::from_cols_array(&b));
    let expected: [[T; 4]; 4] = mb.m.map(|col| scalar_mul_vec4(&ma.m, col));
    let got = (ma * mb).m;
    for (g, e) in got.iter().flatten().zip(expected.iter().flatten()) {
        prop_assert!(same_bits(*g, *e), "{:?} vs {:?}", g, e);
    }
    let v = [b[0], b[5], b[10], b[15]];
    let got = (ma * crate::Vector4::from_array(v)).to_array();
    let expected = scalar_mul_vec4(&ma.m, v);
    for (g, e) in got.iter().zip(&expected) {
        prop_assert!(same_bits(*g, *e), "{:?} vs {:?}", g, e);
    }
    Ok(())
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![8 => -1e3..1e3f32, 1 => any::<f32>(), 1 => Just(-0.0f32), 1 => Just(f32::NAN), 1 => Just(f32::INFINITY)]
}

fn bits(m: [f32; 16]) -> [u32; 16] {
    m.map(f32::to_bits)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn mat4_products_match_the_scalar_order(a in prop::array::uniform16(any_f32()), b in prop::array::uniform16(any_f32())) {
        products_agree(a, b)?;
    }

    /// In f64 (the generic code: an SSE2 kernel measured slower than it), on f32 values
    /// widened and scaled to f64-only magnitudes.
    #[test]
    fn f64_mat4_products_match_the_scalar_order(
        a in prop::array::uniform16(any_f32()),
        b in prop::array::uniform16(any_f32()),
        scale in prop_oneof![Just(1.0f64), Just(1e-200), Just(1e200)],
    ) {
        products_agree(a.map(|v| f64::from(v) * scale), b.map(f64::from))?;
    }

    #[test]
    fn point_and_vector_transforms_match_the_scalar_order(a in prop::array::uniform16(any_f32()), p in prop::array::uniform3(any_f32())) {
        let m = Mat4::from_cols_array(&a);
        let c = m.m;
        let point: [f32; 3] = core::array::from_fn(|i| c[0][i] * p[0] + c[1][i] * p[1] + c[2][i] * p[2] + c[3][i]);
        let vector: [f32; 3] = core::array::from_fn(|i| c[0][i] * p[0] + c[1][i] * p[1] + c[2][i] * p[2]);
        let got_p = m.transform_point(crate::Point3::from_array(p)).to_array();
        let got_v = m.transform_vector(crate::Vec3::from_array(p)).to_array();
        for (g, e) in got_p.iter().zip(&point).chain(got_v.iter().zip(&vector)) {
            prop_assert!(g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()), "{} vs {}", g, e);
        }
    }

    #[test]
    fn vector_division_matches_the_scalar_quotients(v in prop::array::uniform3(any_f32()), d in any_f32()) {
        let got = (crate::Vec3::from_array(v) / d).to_array();
        for (g, e) in got.iter().zip(v.map(|c| c / d)) {
            prop_assert!(g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()), "{} vs {}", g, e);
        }
    }

    #[test]
    fn slerp_matches_the_scalar_reference(
        a in prop::array::uniform4(-1.0f32..1.0),
        b in prop::array::uniform4(-1.0f32..1.0),
        raw in prop::array::uniform4(any_f32()),
        t in prop_oneof![4 => 0.0f32..=1.0, 1 => -0.5f32..1.5, 1 => any_f32()],
        near in -1e-3f32..1e-3,
    ) {
        slerp_agrees(a, b, raw, t, near)?;
    }

    /// The f64 kernel: the same cases, with raw components also at f64-only magnitudes.
    #[test]
    fn f64_slerp_matches_the_scalar_reference(
        a in prop::array::uniform4(-1.0f64..1.0),
        b in prop::array::uniform4(-1.0f64..1.0),
        raw in prop::array::uniform4(any_f32()),
        scale in prop_oneof![Just(1.0f64), Just(1e-300), Just(1e300), Just(1e154)],
        t in prop_oneof![4 => 0.0f64..=1.0, 1 => -0.5f64..1.5, 1 => any_f32().prop_map(f64::from)],
        near in prop_oneof![-1e-3f64..1e-3, -1e-9f64..1e-9],
    ) {
        slerp_agrees(a, b, raw.map(|v| f64::from(v) * scale), t, near)?;
    }

    #[test]
    fn transpose_moves_bits(a in prop::array::uniform16(any::<f32>())) {
        let t = Mat4::from_cols_array(&a).transpose().to_cols_array();
        let expected: [f32; 16] = core::array::from_fn(|k| a[(k % 4) * 4 + k / 4]);
        prop_assert_eq!(bits(t), bits(expected));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    /// The batch path gives the same bits as one point at a time.
    #[test]
    fn batch_transform_matches_single_points(pts in prop::collection::vec(prop::array::uniform3(any_f32()), 0..40),
                                             s in 0.5..2.0f32, d in prop::array::uniform3(-10.0..10.0f32)) {
        batch_agrees(&pts, s, d)?;
    }

    /// The f64 loop, on the same points widened and some scaled to f64-only magnitudes.
    #[test]
    fn f64_batch_transform_matches_single_points(pts in prop::collection::vec(prop::array::uniform3(any_f32()), 0..40),
                                                 s in 0.5..2.0f64, d in prop::array::uniform3(-10.0..10.0f64),
                                                 scale in prop_oneof![Just(1.0f64), Just(1e-300), Just(1e300)]) {
        let pts: Vec<[f64; 3]> = pts.iter().map(|p| p.map(|v| f64::from(v) * scale)).collect();
        batch_agrees(&pts, s, d)?;
    }
}

/// Composition of transforms (the affine-product kernel's one user: it multiplies both
/// matrices) against the scalar order: columns A·bⱼ for j < 3 and A·b₃ + a₃, each
/// ((c₀x + c₁y) + c₂z), last row 0 0 0 1.
fn affine_products_agree<T: crate::Real>(a: [T; 16], b: [T; 16]) -> Result<(), TestCaseError> {
    let t = |m: [T; 16]| crate::Affine::<T>::try_from_matrix(crate::Matrix4::from_cols_array(&m));
    let (Ok(ta), Ok(tb)) = (t(a), t(b)) else { return Ok(()) };
    let product = |a: [[T; 4]; 4], b: [[T; 4]; 4]| -> [T; 16] {
        let mut m = [T::ZERO; 16];
        for j in 0..4 {
            for i in 0..3 {
                let s = a[0][i] * b[j][0] + a[1][i] * b[j][1] + a[2][i] * b[j][2];
                m[4 * j + i] = if j == 3 { s + a[3][i] } else { s };
            }
        }
        m[15] = T::ONE;
        m
    };
    let c = ta * tb;
    let expected =
        [product(ta.matrix().m, tb.matrix().m), product(tb.inverse_matrix().m, ta.inverse_matrix().m)];
    for (got, e) in [c.matrix(), c.inverse_matrix()].iter().zip(&expected) {
        let g = got.to_cols_array();
        prop_assert!(g.iter().zip(e).all(|(g, e)| same_bits(*g, *e)), "{:?} vs {:?}", g, e);
    }
    Ok(())
}

/// `transform_points` and `transform_points_in_place` against single points, bit for bit (any
/// NaN counts as the same), for a translation · rotation · scaling.
fn batch_agrees<T: crate::Real>(pts: &[[T; 3]], s: T, d: [T; 3]) -> Result<(), TestCaseError> {
    let axis = crate::Vector::<T>::new(T::from_f64(1.0), T::from_f64(2.0), T::from_f64(3.0));
    let t = crate::Affine::<T>::translation(crate::Vector::from_array(d))
        * crate::Affine::<T>::try_from_axis_angle(axis, T::from_f64(0.7)).unwrap()
        * crate::Affine::<T>::try_uniform_scaling(s).unwrap();
    let mut out = vec![[T::ZERO; 3]; pts.len()];
    prop_assert_eq!(t.transform_points(pts, &mut out), pts.len());
    let mut in_place = pts.to_vec();
    t.transform_points_in_place(&mut in_place);
    // Typed points, through `transform_point_slice`.
    let typed: Vec<crate::Point<T>> = pts.iter().map(|p| crate::Point::from_array(*p)).collect();
    let mut typed_out = vec![crate::Point::<T>::ORIGIN; pts.len()];
    prop_assert_eq!(t.transform_point_slice(&typed, &mut typed_out), pts.len());
    let same = |a: T, b: T| a.to_f64().to_bits() == b.to_f64().to_bits() || (a.is_nan() && b.is_nan());
    for (((p, o), q), r) in pts.iter().zip(&out).zip(&in_place).zip(&typed_out) {
        let single = (t * crate::Point::<T>::from_array(*p)).to_array();
        let r = r.to_array();
        for k in 0..3 {
            prop_assert!(
                same(single[k], o[k]) && same(single[k], q[k]) && same(single[k], r[k]),
                "{:?}: {:?} {:?} {:?} {:?}",
                p,
                single,
                o,
                q,
                r
            );
        }
    }
    Ok(())
}

fn matrix_entry() -> impl Strategy<Value = f32> {
    prop_oneof![6 => -10.0..10.0f32, 1 => Just(0.0f32), 1 => Just(-0.0f32), 1 => Just(1.0f32), 1 => any::<f32>(),
                1 => Just(f32::NAN), 1 => Just(1e-20f32), 1 => Just(1e20f32)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5000, ..ProptestConfig::default() })]

    /// The SIMD inverse is the scalar inverse: the same errors, and the same bits.
    #[test]
    fn inverse_matches_the_scalar_reference(a in prop::array::uniform16(matrix_entry())) {
        let m = Mat4::from_cols_array(&a);
        match (m.try_inverse(), m.inverse_scalar()) {
            (Ok(x), Ok(y)) => prop_assert_eq!(bits(x.to_cols_array()), bits(y.to_cols_array())),
            (x, y) => prop_assert_eq!(x.err(), y.err()),
        }
    }

    /// Rank-deficient and affine matrices take the same branches too.
    #[test]
    fn f64_inverse_matches_the_scalar_reference(a in prop::array::uniform16(matrix_entry()), small in prop::array::uniform16(-1.0f64..1.0), dup in 0usize..4) {
        // The f32 entries widened (specials included), full f64 mantissas, and an exactly
        // singular copy.
        let mut wide: [f64; 16] = a.map(f64::from);
        if dup > 0 {
            for i in 0..4 {
                wide[4 * dup + i] = wide[i];
            }
        }
        for c in [a.map(f64::from), small, wide] {
            let m = crate::DMat4::from_cols_array(&c);
            match (m.try_inverse(), m.inverse_scalar()) {
                (Ok(x), Ok(y)) => prop_assert_eq!(x.to_cols_array().map(f64::to_bits), y.to_cols_array().map(f64::to_bits)),
                (x, y) => prop_assert_eq!(x.err(), y.err()),
            }
        }
    }

    #[test]
    fn inverse_matches_on_structured_matrices(a in prop::array::uniform12(-4i8..4), dup in 0usize..4) {
        let mut c: [f32; 16] = core::array::from_fn(|k| if k < 12 { f32::from(a[k]) } else { [0.5, -1.0, 2.0, 1.0][k - 12] });
        if dup > 0 {
            // Make one column a copy of another: exactly singular.
            for i in 0..4 {
                c[4 * dup + i] = c[i];
            }
        }
        let m = Mat4::from_cols_array(&c);
        match (m.try_inverse(), m.inverse_scalar()) {
            (Ok(x), Ok(y)) => prop_assert_eq!(bits(x.to_cols_array()), bits(y.to_cols_array())),
            (x, y) => prop_assert_eq!(x.err(), y.err()),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5000, ..ProptestConfig::default() })]

    /// The SIMD 3×3 inverse is the scalar one: the same errors, and the same bits.
    #[test]
    fn mat3_inverse_matches_the_scalar_reference(a in prop::array::uniform9(matrix_entry())) {
        let m = Mat3::from_cols_array(&a);
        match (m.try_inverse(), m.inverse_scalar()) {
            (Ok(x), Ok(y)) => prop_assert_eq!(x.to_cols_array().map(f32::to_bits), y.to_cols_array().map(f32::to_bits)),
            (x, y) => prop_assert_eq!(x.err(), y.err()),
        }
    }

    /// The f64 kernel: the f32 entries widened, plus f64-only magnitudes and integer ones.
    #[test]
    fn f64_mat3_inverse_matches_the_scalar_reference(
        a in prop::array::uniform9(matrix_entry()),
        scale in prop_oneof![Just(1.0f64), Just(1e-200), Just(1e200), -1.0f64..1.0],
        ints in prop::array::uniform9(-3i8..3),
        use_ints in any::<bool>(),
    ) {
        let e = if use_ints { ints.map(f64::from) } else { a.map(|v| f64::from(v) * scale) };
        let m = crate::DMat3::from_cols_array(&e);
        match (m.try_inverse(), m.inverse_scalar()) {
            (Ok(x), Ok(y)) => prop_assert_eq!(x.to_cols_array().map(f64::to_bits), y.to_cols_array().map(f64::to_bits)),
            (x, y) => prop_assert_eq!(x.err(), y.err()),
        }
    }

    /// Small integer matrices: exactly singular ones, cancellation and −0 results.
    #[test]
    fn mat3_inverse_matches_on_integer_matrices(a in prop::array::uniform9(-3i8..3)) {
        let m = Mat3::from_cols_array(&a.map(f32::from));
        match (m.try_inverse(), m.inverse_scalar()) {
            (Ok(x), Ok(y)) => prop_assert_eq!(x.to_cols_array().map(f32::to_bits), y.to_cols_array().map(f32::to_bits)),
            (x, y) => prop_assert_eq!(x.err(), y.err()),
        }
    }
}

/// `Quaternion::slerp` (the kernel) against `slerp_scalar`, the same bits (any NaN counts as
/// the same): unit pairs at any angle, nearly equal and nearly opposite ones, and raw
/// components.
fn slerp_agrees<T: crate::Real>(
    a: [T; 4],
    b: [T; 4],
    raw: [T; 4],
    t: T,
    near: T,
) -> Result<(), TestCaseError> {
    let q = |v: [T; 4]| crate::Quaternion::from_wxyz(v[3], v[0], v[1], v[2]);
    let unit = |v: [T; 4]| q(v).try_normalize().unwrap_or(crate::Quaternion::IDENTITY);
    let (ua, ub) = (unit(a), unit(b));
    let close = unit([a[0] + near, a[1], a[2] - near, a[3]]);
    let zero = q([T::ZERO; 4]);
    let pairs = [
        (ua, ub),
        (ua, close),
        (ua, -close),
        (ua, ua),
        (q(raw), ub),
        (ua, q(raw)),
        (zero, zero),
        (q(raw), zero),
    ];
    for (x, y) in pairs {
        let (got, expected) = (x.slerp(y, t), x.slerp_scalar(y, t));
        let bits = |q: crate::Quaternion<T>| [q.x, q.y, q.z, q.w].map(|v| v.to_f64());
        let same = bits(got)
            .iter()
            .zip(&bits(expected))
            .all(|(g, e)| g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()));
        prop_assert!(same, "{x:?} {y:?} {t:?}: {got:?} vs {expected:?}");
    }
    Ok(())
}

/// The matrices the quaternion-from-matrix tests feed both paths, by `kind`: the rotation of
/// `r` (or `raw` if `r` failed), with `noise` added, reflected, scaled, or `raw` itself.
fn from_mat3_input<T: crate::Real>(
    r: Result<crate::Quaternion<T>, crate::Error>,
    noise: [T; 9],
    raw: [T; 9],
    scale: T,
    kind: u8,
) -> crate::Matrix3<T> {
    let r = r.map(|q| q.to_mat3().to_cols_array()).unwrap_or(raw);
    crate::Matrix3::from_cols_array(&match kind {
        0 => r,
        1 => core::array::from_fn(|i| r[i] + noise[i]),
        2 => core::array::from_fn(|i| if i < 3 { -r[i] } else { r[i] }),
        3 => r.map(|v| v * scale),
        _ => raw,
    })
}

/// `Quaternion::from_mat3` (the kernel) against `from_mat3_scalar`: the same bits (any NaN
/// counts as the same) or the same error.
fn quat_from_mat3_agrees<T: crate::Real>(m: crate::Matrix3<T>) -> Result<(), TestCaseError> {
    match (crate::Quaternion::try_from_mat3(m), Quaternion::try_from_mat3_scalar(m)) {
        (Ok(g), Ok(e)) => {
            let bits = |q: crate::Quaternion<T>| [q.x, q.y, q.z, q.w].map(|v| v.to_f64());
            let (g, e) = (bits(g), bits(e));
            let same =
                g.iter().zip(&e).all(|(g, e)| g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()));
            prop_assert!(same, "{:?} vs {:?}", g, e);
        }
        (g, e) => prop_assert_eq!(g, e),
    }
    Ok(())
}

fn same(g: f32, e: f32) -> bool {
    g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan())
}

/// Affine matrices, mostly invertible, with a few special values mixed in.
fn affine_f32() -> impl Strategy<Value = [f32; 16]> {
    (prop::array::uniform12(any_f32()), prop_oneof![8 => Just(false), 1 => Just(true)], any::<f32>())
        .prop_map(|(a, bad_row, x)| {
            let mut m = [0.0f32; 16];
            for j in 0..4 {
                m[4 * j..4 * j + 3].copy_from_slice(&a[3 * j..3 * j + 3]);
            }
            m[15] = 1.0;
            if bad_row {
                m[7] = x;
            }
            m
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn affine_inverse_matches_the_scalar_reference(a in affine_f32()) {
        let m = Mat4::from_cols_array(&a);
        match (m.try_inverse_affine(), m.inverse_affine_scalar()) {
            (Ok(g), Ok(e)) => {
                for (g, e) in g.to_cols_array().iter().zip(&e.to_cols_array()) {
                    prop_assert!(same(*g, *e), "{} vs {}", g, e);
                }
            }
            (g, e) => prop_assert_eq!(g, e),
        }
    }

    /// `Affine3A::try_inverse`, whose kernel skips the last row's check: the bits and errors of
    /// the scalar reference for every affine matrix.
    #[test]
    fn affine3a_inverse_matches_the_scalar_reference(a in affine_f32()) {
        let m = Mat4::from_cols_array(&a);
        if let Ok(t) = crate::Affine3A::try_from_matrix(m) {
            match (t.try_inverse(), m.inverse_affine_scalar()) {
                (Ok(g), Ok(e)) => {
                    for (g, e) in g.matrix().to_cols_array().iter().zip(&e.to_cols_array()) {
                        prop_assert!(same(*g, *e), "{} vs {}", g, e);
                    }
                }
                (g, e) => prop_assert_eq!(g.map(|g| g.matrix()), e),
            }
        }
    }

    /// The f64 kernel: the f32 entries widened and scaled to f64-only magnitudes, translations
    /// that overflow, and every element of the last row off its value (or a -0 that is not).
    #[test]
    fn f64_affine_inverse_matches_the_scalar_reference(
        a in affine_f32(),
        scale in prop_oneof![Just(1.0f64), Just(1e-200), Just(1e200), -1.0f64..1.0],
        shift in prop_oneof![3 => Just(1.0f64), 1 => Just(1e300), 1 => Just(f64::INFINITY), 1 => Just(f64::NAN)],
        row in prop_oneof![4 => Just(None), 1 => (0usize..4, prop_oneof![Just(-0.0f64), Just(f64::NAN), -2.0f64..2.0]).prop_map(Some)],
    ) {
        let mut e = a.map(|v| f64::from(v) * scale);
        e[15] = f64::from(a[15]);
        e[12] *= shift;
        if let Some((k, x)) = row {
            e[4 * k + 3] = x;
        }
        let m = crate::DMat4::from_cols_array(&e);
        match (m.try_inverse_affine(), m.inverse_affine_scalar()) {
            (Ok(g), Ok(e)) => prop_assert_eq!(g.to_cols_array().map(f64::to_bits), e.to_cols_array().map(f64::to_bits)),
            (g, e) => prop_assert_eq!(g, e),
        }
    }

    #[test]
    fn affine_products_match_the_scalar_order(a in affine_f32(), b in affine_f32()) {
        affine_products_agree(a, b)?;
    }

    /// In f64 (the generic code), on the same matrices widened, some scaled to f64-only
    /// magnitudes.
    #[test]
    fn f64_affine_products_match_the_scalar_order(a in affine_f32(), b in affine_f32(), scale in prop_oneof![Just(1.0f64), Just(1e-150), Just(1e150)]) {
        let mut a = a.map(f64::from);
        for v in &mut a[..15] {
            *v *= scale;
        }
        affine_products_agree(a, b.map(f64::from))?;
    }

    #[test]
    fn quaternion_from_matrix_matches_the_scalar_reference(
        axis in prop::array::uniform3(-1.0f32..1.0),
        angle in -7.0f32..7.0,
        noise in prop::array::uniform9(-1e-3f32..1e-3),
        raw in prop::array::uniform9(any_f32()),
        kind in 0u8..5,
    ) {
        // Rotations (every candidate of Shepperd's choice occurs), rotations with noise,
        // reflections, and arbitrary matrices with special values.
        let r = crate::Quat::try_from_axis_angle(crate::Vec3::from_array(axis), angle);
        quat_from_mat3_agrees(from_mat3_input(r, noise, raw, 1.0, kind))?;
    }

    /// The f64 kernel: f64 rotations (every candidate), with noise below f32's resolution,
    /// reflections, and raw matrices of f32 and f64-only magnitudes with special values.
    #[test]
    fn f64_quaternion_from_matrix_matches_the_scalar_reference(
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in -7.0f64..7.0,
        noise in prop::array::uniform9(-1e-9f64..1e-9),
        raw in prop::array::uniform9(any_f32()),
        scale in prop_oneof![Just(1.0f64), Just(1e-200), Just(1e200), -1.0f64..1.0],
        kind in 0u8..5,
    ) {
        let r = crate::DQuat::try_from_axis_angle(crate::DVec3::from_array(axis), angle);
        quat_from_mat3_agrees(from_mat3_input(r, noise, raw.map(|v| f64::from(v) * scale), scale, kind))?;
    }

    #[test]
    fn rotation_about_matches_the_scalar_reference(
        axis in prop::array::uniform3(any_f32()),
        angle in any_f32(),
        p0 in prop::array::uniform3(any_f32()),
    ) {
        let (u, p) = (crate::Vec3::from_array(axis), crate::Point3::from_array(p0));
        match (crate::Transform::try_rotation_about(u, angle, p), rotation_about_scalar(u, angle, p)) {
            (Ok(g), Ok(e)) => {
                prop_assert_eq!(bits(g.matrix().to_cols_array()), bits(e.matrix().to_cols_array()));
                prop_assert_eq!(bits(g.inverse_matrix().to_cols_array()), bits(e.inverse_matrix().to_cols_array()));
            }
            (g, e) => prop_assert_eq!(g, e),
        }
    }

    /// The f64 kernel: f32 values widened and scaled to f64-only magnitudes, ordinary axes,
    /// angles and points, and points near the largest f64, whose translations overflow.
    #[test]
    fn f64_rotation_about_matches_the_scalar_reference(
        axis in prop::array::uniform3(any_f32()),
        angle in any_f32(),
        p0 in prop::array::uniform3(any_f32()),
        plain in (prop::array::uniform3(-1.0f64..1.0), -7.0f64..7.0, prop::array::uniform3(-100.0f64..100.0)),
        scale in prop_oneof![Just(1.0f64), Just(1e-300), Just(1e300), -1e10f64..1e10],
        huge in prop::array::uniform3(-1.7e308f64..1.7e308),
        kind in 0u8..3,
    ) {
        let (axis, angle, p0) = match kind {
            0 => (axis.map(f64::from), f64::from(angle), p0.map(|v| f64::from(v) * scale)),
            1 => plain,
            // Points near the largest f64, where d − R d overflows for most rotations.
            _ => (plain.0, plain.1, huge),
        };
        let (u, p) = (crate::DVec3::from_array(axis), crate::DPoint3::from_array(p0));
        match (crate::DTransform::try_rotation_about(u, angle, p), rotation_about_scalar(u, angle, p)) {
            (Ok(g), Ok(e)) => {
                prop_assert_eq!(g.matrix().to_cols_array().map(f64::to_bits), e.matrix().to_cols_array().map(f64::to_bits));
                prop_assert_eq!(
                    g.inverse_matrix().to_cols_array().map(f64::to_bits),
                    e.inverse_matrix().to_cols_array().map(f64::to_bits)
                );
            }
            (g, e) => prop_assert_eq!(g, e),
        }
    }

    #[test]
    fn determinant_matches_the_scalar_reference(a in prop::array::uniform16(any_f32())) {
        let m = Mat4::from_cols_array(&a);
        prop_assert!(same(m.determinant(), m.determinant_scalar()));
    }

    /// The f64 kernel, on f32 values widened and scaled to f64-only magnitudes.
    #[test]
    fn f64_determinant_matches_the_scalar_reference(
        a in prop::array::uniform16(any_f32()),
        scale in prop_oneof![Just(1.0f64), Just(1e-100), Just(1e100), -1e10f64..1e10],
    ) {
        let m = crate::DMat4::from_cols_array(&a.map(|v| f64::from(v) * scale));
        let (g, e) = (m.determinant(), m.determinant_scalar());
        prop_assert!(g.to_bits() == e.to_bits() || (g.is_nan() && e.is_nan()), "{} vs {}", g, e);
    }

    #[test]
    fn conjugate_flips_exactly_the_vector_signs(a in prop::array::uniform4(any::<f32>()), b in prop::array::uniform4(any::<f64>())) {
        let q = crate::Quat::from_array(a).conjugate().to_array();
        prop_assert_eq!(q.map(f32::to_bits), [-a[0], -a[1], -a[2], a[3]].map(f32::to_bits));
        let d = crate::DQuat::from_array(b).conjugate().to_array();
        prop_assert_eq!(d.map(f64::to_bits), [-b[0], -b[1], -b[2], b[3]].map(f64::to_bits));
    }

    #[test]
    fn quaternion_product_matches_the_scalar_order(a in prop::array::uniform4(any_f32()), b in prop::array::uniform4(any_f32())) {
        let (p, q) = (crate::Quat::from_wxyz(a[3], a[0], a[1], a[2]), crate::Quat::from_wxyz(b[3], b[0], b[1], b[2]));
        let r = p * q;
        let e = [
            p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
            p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
            p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
            p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
        ];
        for (g, e) in [r.x, r.y, r.z, r.w].iter().zip(&e) {
            prop_assert!(same(*g, *e), "{} vs {}", g, e);
        }
    }
}

/// Long batches, starting at every offset modulo the AVX block and ending anywhere, agree
/// with one point at a time; so does the threaded path (with the `rayon` feature).
#[test]
fn long_batches_match_single_points() {
    let t = crate::Transform::translation(crate::Vec3::new(0.5, -2.0, 3.0))
        * crate::Transform::try_from_axis_angle(crate::Vec3::new(-1.0, 2.0, 0.5), 1.1).unwrap()
        * crate::Transform::try_scaling(1.5, 0.25, 3.0).unwrap();
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut f = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s >> 40) as f32 / (1u64 << 24) as f32 - 0.5) * 200.0
    };
    let pts: Vec<[f32; 3]> = (0..40_011).map(|_| [f(), f(), f()]).collect();
    let expected: Vec<[f32; 3]> =
        pts.iter().map(|p| (t * crate::Point3::from_array(*p)).to_array()).collect();
    let bits = |v: &[[f32; 3]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    for start in 0..9 {
        let src = &pts[start..];
        let mut out = vec![[0.0f32; 3]; src.len()];
        assert_eq!(t.transform_points(src, &mut out), src.len());
        assert_eq!(bits(&out), bits(&expected[start..]), "offset {start}");
        let mut m_out = vec![[0.0f32; 3]; src.len()];
        t.matrix().transform_points(src, &mut m_out);
        assert_eq!(bits(&m_out), bits(&expected[start..]));
        let mut in_place = src.to_vec();
        t.transform_points_in_place(&mut in_place);
        assert_eq!(bits(&in_place), bits(&expected[start..]));
        #[cfg(feature = "rayon")]
        {
            let mut par = vec![[0.0f32; 3]; src.len()];
            assert_eq!(t.par_transform_points(src, &mut par), src.len());
            assert_eq!(bits(&par), bits(&expected[start..]));
            let mut par_in_place = src.to_vec();
            t.par_transform_points_in_place(&mut par_in_place);
            assert_eq!(bits(&par_in_place), bits(&expected[start..]));
        }
    }
    // f64 takes the scalar path; the same agreement.
    let td: crate::DTransform = crate::Transform::cast(&t);
    let pd: Vec<[f64; 3]> = pts.iter().take(1000).map(|p| p.map(f64::from)).collect();
    let mut od = vec![[0.0f64; 3]; pd.len()];
    td.transform_points(&pd, &mut od);
    for (p, o) in pd.iter().zip(&od) {
        assert_eq!((td * crate::DPoint3::from_array(*p)).to_array(), *o);
    }
}

/// The affine product carries the last rows through its lanes: with exact last rows in, the
/// exact row out, whatever the other entries hold (∞ and NaN included).
#[test]
fn affine_product_keeps_the_last_row_exact() {
    let specials = [0.0, -0.0, 1.0, -2.5, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1e30, -1e-40];
    let affine = |k: usize| -> [[f32; 4]; 4] {
        core::array::from_fn(|c| {
            core::array::from_fn(|r| {
                if r == 3 {
                    if c == 3 { 1.0 } else { 0.0 }
                } else {
                    specials[(k * 7 + c * 3 + r) % specials.len()]
                }
            })
        })
    };
    for k in 0..200 {
        let (a, b) = (affine(k), affine(k / 3 + 11));
        let got = <f32 as super::Kernels>::mat4_affine_mul(&a, &b);
        let want = scalar::mat4_affine_mul(&a, &b);
        for c in 0..4 {
            assert_eq!(got[c][3].to_bits(), want[c][3].to_bits(), "last row, column {c}");
            for r in 0..3 {
                assert!(same(got[c][r], want[c][r]), "{a:?} · {b:?}: {got:?} against {want:?}");
            }
        }
    }
}
