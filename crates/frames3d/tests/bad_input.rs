//! Bad input gives a typed error that says what was wrong; nothing panics.

use frames3d::axis::{AxisAlignment, try_rodrigues_matrix};
use frames3d::{
    Basis3, DMat4, DQuat, DTransform, DVec3, Error, Frame, Mat3, Mat4, Normal3, Point3, Quat, ShearAxes,
    Transform, Vec3, Vec4,
};
use proptest::prelude::*;

const NAN: f32 = f32::NAN;
const INF: f32 = f32::INFINITY;

#[test]
fn zero_axis() {
    assert_eq!(Transform::try_from_axis_angle(Vec3::ZERO, 1.0), Err(Error::ZeroAxis));
    assert_eq!(Transform::try_rotation_about(Vec3::ZERO, 1.0, Point3::ORIGIN), Err(Error::ZeroAxis));
    assert_eq!(Quat::try_from_axis_angle(Vec3::ZERO, 1.0), Err(Error::ZeroAxis));
    assert_eq!(try_rodrigues_matrix(Vec3::ZERO, 1.0), Err(Error::ZeroAxis));
    assert_eq!(AxisAlignment::try_new(Vec3::ZERO), Err(Error::ZeroAxis));
    // Tiny but non-zero axes are fine (normalised without underflow).
    let tiny = Vec3::new(1e-30, 2e-30, 3e-30);
    assert!(Transform::try_from_axis_angle(tiny, 1.0).unwrap().is_finite());
    let denormal = Vec3::new(1e-45, 0.0, 0.0);
    assert!(Transform::try_from_axis_angle(denormal, 1.0).unwrap().is_finite());
    let huge = Vec3::new(3e38, 3e38, 0.0);
    assert!(Transform::try_from_axis_angle(huge, 1.0).unwrap().is_finite());
}

#[test]
fn non_finite_inputs() {
    assert_eq!(Transform::try_from_axis_angle(Vec3::X, NAN), Err(Error::NonFinite));
    assert_eq!(Transform::try_from_axis_angle(Vec3::new(NAN, 0.0, 0.0), 1.0), Err(Error::NonFinite));
    assert_eq!(Transform::try_scaling(INF, 1.0, 1.0), Err(Error::NonFinite));
    assert_eq!(Transform::try_shear_x(NAN), Err(Error::NonFinite));
    assert_eq!(Transform::try_shear(ShearAxes::XByY, INF), Err(Error::NonFinite));
    assert_eq!(Vec3::new(INF, 0.0, 0.0).try_normalize(), Err(Error::NonFinite));
    assert_eq!(Mat4::from_cols_array(&[NAN; 16]).try_inverse(), Err(Error::NonFinite));
    assert_eq!(Mat3::from_cols_array(&[INF; 9]).try_inverse(), Err(Error::NonFinite));
    assert_eq!(Quat::from_wxyz(NAN, 0.0, 0.0, 0.0).try_inverse(), Err(Error::NonFinite));
    assert_eq!(Quat::from_wxyz(NAN, 0.0, 0.0, 0.0).try_normalize(), Err(Error::NonFinite));
    assert_eq!(Quat::try_from_mat3(Mat3::from_cols_array(&[NAN; 9])), Err(Error::NonFinite));
    assert_eq!(Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(NAN, 0.0, 0.0)), Err(Error::NonFinite));
    assert_eq!(Basis3::try_new(Vec3::X, Vec3::new(0.0, INF, 0.0), Vec3::Z), Err(Error::NonFinite));
    assert_eq!(Mat4::try_perspective(NAN, 1.0, 1.0, 2.0), Err(Error::NonFinite));
    assert_eq!(Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, 1.0, INF), Err(Error::NonFinite));
    assert_eq!(Mat4::try_ortho(-1.0, NAN, -1.0, 1.0, 1.0, 2.0), Err(Error::NonFinite));
    assert_eq!(Mat4::try_look_at(Point3::new(NAN, 0.0, 0.0), Point3::ORIGIN, Vec3::Y), Err(Error::NonFinite));
    assert_eq!(Point3::try_affine_combination(&[(NAN, Point3::ORIGIN)]), Err(Error::NonFinite));
    assert_eq!(Transform::try_from_matrix(Mat4::from_cols_array(&[NAN; 16])), Err(Error::NonFinite));
}

#[test]
fn zero_scale_and_reciprocal_overflow() {
    assert_eq!(Transform::try_scaling(0.0, 1.0, 1.0), Err(Error::ZeroScale));
    assert_eq!(Transform::try_scaling(1.0, -0.0, 1.0), Err(Error::ZeroScale));
    assert_eq!(Transform::try_uniform_scaling(0.0), Err(Error::ZeroScale));
    // 1/1e-45 overflows f32: refused rather than storing an infinite inverse.
    assert_eq!(Transform::try_scaling(1e-45, 1.0, 1.0), Err(Error::NonFinite));
}

#[test]
fn infinite_shear() {
    assert_eq!(Transform::try_shear_x(0.0), Err(Error::InfiniteShear));
    assert_eq!(Transform::try_shear_x(-0.0), Err(Error::InfiniteShear));
    assert_eq!(DTransform::try_shear_x(0.0), Err(Error::InfiniteShear));
}

#[test]
fn singular_matrices() {
    assert_eq!(Mat4::ZERO.try_inverse(), Err(Error::Singular));
    assert_eq!(Mat3::ZERO.try_inverse(), Err(Error::Singular));
    let rank3 = Mat4::from_rows([
        [1.0, 2.0, 3.0, 4.0],
        [2.0, 4.0, 6.0, 8.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_eq!(rank3.try_inverse(), Err(Error::Singular));
    assert_eq!(Transform::try_from_matrix(rank3), Err(Error::Singular));
    // Scale does not matter: a tiny but well-conditioned matrix inverts.
    let tiny = DMat4::from_scale(DVec3::splat(1e-100));
    approx::assert_relative_eq!(
        tiny.try_inverse().unwrap(),
        DMat4::from_scale(DVec3::splat(1e100)),
        max_relative = 1e-15
    );
    let tinier = DMat4::from_scale(DVec3::splat(1e-78)); // det = 1e-312: 1/det overflows
    approx::assert_relative_eq!(
        tinier.try_inverse().unwrap(),
        DMat4::from_scale(DVec3::splat(1e78)),
        max_relative = 1e-3
    );
    // Columns far from unit length whose inverse fits in f32: the bound is evaluated in f64,
    // so squares that would overflow or underflow f32 do not make the matrix "singular".
    let d = Vec3::new(1e20, 1e-20, 1.0);
    let inv = Vec3::new(1e-20, 1e20, 1.0);
    approx::assert_relative_eq!(
        Mat3::from_diagonal(d).try_inverse().unwrap(),
        Mat3::from_diagonal(inv),
        max_relative = 1e-6
    );
    approx::assert_relative_eq!(
        Mat4::from_scale(d).try_inverse().unwrap(),
        Mat4::from_scale(inv),
        max_relative = 1e-6
    );
    approx::assert_relative_eq!(
        Mat4::from_scale(d).try_inverse_affine().unwrap(),
        Mat4::from_scale(inv),
        max_relative = 1e-6
    );
    // ...while dependent columns of that size still are.
    let flat = Mat3::from_cols(Vec3::new(1e20, 1e20, 0.0), Vec3::new(3e19, 3e19, 0.0), Vec3::Z);
    assert_eq!(flat.try_inverse(), Err(Error::Singular));
    // An affine transform needs an affine matrix.
    assert_eq!(
        Transform::try_from_matrix(Mat4::try_perspective(1.0, 1.0, 1.0, 2.0).unwrap()),
        Err(Error::NotAffine)
    );
}

#[test]
fn dependent_bases() {
    assert_eq!(Basis3::try_new(Vec3::X, Vec3::Y, Vec3::ZERO), Err(Error::DependentBasis));
    assert_eq!(Basis3::try_new(Vec3::X, Vec3::X, Vec3::Z), Err(Error::DependentBasis));
    assert_eq!(
        Frame::try_new(Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 0.0), Point3::ORIGIN),
        Err(Error::DependentBasis)
    );
    assert_eq!(
        Basis3::try_new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0), Vec3::new(7.0, 8.0, 9.0)),
        Err(Error::DependentBasis)
    );
}

#[test]
fn zero_quaternion_and_non_rotations() {
    let zero = Quat::from_wxyz(0.0, 0.0, 0.0, 0.0);
    assert_eq!(zero.try_inverse(), Err(Error::ZeroQuaternion));
    assert_eq!(zero.try_normalize(), Err(Error::ZeroQuaternion));
    assert_eq!(zero.try_sandwich(Vec3::X), Err(Error::ZeroQuaternion));
    assert_eq!(Transform::try_from_quat(zero), Err(Error::ZeroQuaternion));
    assert_eq!(Quat::try_from_mat3(Mat3::ZERO), Err(Error::NotRotation));
    assert_eq!(Quat::try_from_mat3(-Mat3::IDENTITY), Err(Error::NotRotation));
    // Tiny and huge quaternions still invert.
    let tiny = DQuat::from_wxyz(1e-200, 1e-200, 0.0, 0.0);
    assert!(((tiny * tiny.try_inverse().unwrap()).w - 1.0).abs() < 1e-15);
    let huge = DQuat::from_wxyz(1e200, 0.0, 1e200, 0.0);
    assert!(((huge * huge.try_inverse().unwrap()).w - 1.0).abs() < 1e-15);
    assert!((DQuat::from_wxyz(1e-200, 0.0, 0.0, 0.0).try_normalize().unwrap().w - 1.0).abs() < 1e-15);
}

#[test]
fn degenerate_projections() {
    use Error::DegenerateProjection as D;
    assert_eq!(Mat4::try_frustum(1.0, 1.0, -1.0, 1.0, 1.0, 2.0), Err(D("left equals right")));
    assert_eq!(Mat4::try_frustum(-1.0, 1.0, 2.0, 2.0, 1.0, 2.0), Err(D("bottom equals top")));
    assert_eq!(Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, -1.0, 2.0), Err(D("near and far must be positive")));
    assert_eq!(Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 0.0), Err(D("near and far must be positive")));
    assert_eq!(Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0), Err(D("near equals far")));
    assert_eq!(Mat4::try_ortho(1.0, 1.0, -1.0, 1.0, 1.0, 2.0), Err(D("left equals right")));
    assert_eq!(Mat4::try_ortho(-1.0, 1.0, 0.0, 0.0, 1.0, 2.0), Err(D("bottom equals top")));
    assert_eq!(Mat4::try_ortho(-1.0, 1.0, -1.0, 1.0, 3.0, 3.0), Err(D("near equals far")));
    assert!(Mat4::try_ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).is_ok()); // negative near is fine for ortho
    assert_eq!(Mat4::try_perspective(0.0, 1.0, 1.0, 2.0), Err(D("field of view must be in (0, pi)")));
    assert_eq!(
        Mat4::try_perspective(std::f32::consts::PI, 1.0, 1.0, 2.0),
        Err(D("field of view must be in (0, pi)"))
    );
    assert_eq!(Mat4::try_perspective(1.0, 0.0, 1.0, 2.0), Err(D("aspect ratio is zero")));
    assert_eq!(Mat4::try_perspective(1.0, 1.0, 0.0, 2.0), Err(D("near and far must be positive")));
    assert_eq!(Mat4::try_perspective(1.0, 1.0, 2.0, 2.0), Err(D("near equals far")));
    assert_eq!(Mat4::try_look_at(Point3::ORIGIN, Point3::ORIGIN, Vec3::Y), Err(D("eye equals center")));
    assert_eq!(
        Mat4::try_look_at(Point3::ORIGIN, Point3::new(0.0, 5.0, 0.0), Vec3::Y),
        Err(D("up is zero or parallel to the view direction"))
    );
    assert_eq!(
        Mat4::try_look_at(Point3::ORIGIN, Point3::new(0.0, 0.0, -1.0), Vec3::ZERO),
        Err(D("up is zero or parallel to the view direction"))
    );
    // The error says what was wrong.
    assert_eq!(D("near equals far").to_string(), "degenerate projection: near equals far");
}

#[test]
fn points_at_infinity_and_bad_weights() {
    assert_eq!(Point3::try_from_homogeneous(Vec4::new(1.0, 2.0, 3.0, 0.0)), Err(Error::PointAtInfinity));
    let p = Mat4::try_perspective(1.0, 1.0, 1.0, 10.0).unwrap();
    assert_eq!(p.try_project_point(Point3::new(1.0, 1.0, 0.0)), Err(Error::PointAtInfinity));
    let (a, b) = (Point3::ORIGIN, Point3::new(1.0, 0.0, 0.0));
    assert_eq!(Point3::try_affine_combination(&[(1.0, a), (1.0, b)]), Err(Error::WeightsNotAffine));
    let empty: [(f32, Point3); 0] = [];
    assert_eq!(Point3::try_affine_combination(&empty), Err(Error::WeightsNotAffine));
    assert_eq!(Normal3::new(0.0, 0.0, 0.0).try_normalize(), Err(Error::ZeroLength));
}

#[test]
fn every_error_has_a_message() {
    let all = [
        Error::ZeroAxis,
        Error::ZeroLength,
        Error::NonFinite,
        Error::DependentBasis,
        Error::ZeroScale,
        Error::InfiniteShear,
        Error::Singular,
        Error::NotAffine,
        Error::ZeroQuaternion,
        Error::NotRotation,
        Error::WeightsNotAffine,
        Error::PointAtInfinity,
        Error::DegenerateProjection("why"),
    ];
    let messages: std::collections::HashSet<String> = all.iter().map(|e| e.to_string()).collect();
    assert_eq!(messages.len(), all.len());
    assert!(messages.iter().all(|m| !m.is_empty()));
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -1e3..1e3f32,
        1 => Just(0.0f32),
        1 => Just(-0.0f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => Just(f32::MAX),
        1 => Just(f32::MIN_POSITIVE),
        1 => Just(1e-45f32),
        1 => any::<f32>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// Whatever the numbers, no fallible call panics, and an `Ok` transform is finite.
    #[test]
    fn nothing_panics(v in prop::array::uniform16(any_f32())) {
        let a = Vec3::new(v[0], v[1], v[2]);
        let b = Vec3::new(v[3], v[4], v[5]);
        let c = Vec3::new(v[6], v[7], v[8]);
        let p = Point3::new(v[9], v[10], v[11]);
        let t = v[12];
        let m = Mat4::from_cols_array(&v);
        let checks: Vec<Option<bool>> = vec![
            Transform::try_from_axis_angle(a, t).ok().map(|x| x.is_finite()),
            Transform::try_rotation_about(a, t, p).ok().map(|x| x.is_finite() || !p.is_finite()),
            Transform::try_scaling(v[0], v[1], v[2]).ok().map(|x| x.is_finite()),
            Transform::try_shear_x(t).ok().map(|x| x.is_finite()),
            Transform::try_from_matrix(m).ok().map(|x| x.is_finite()),
            Quat::try_from_axis_angle(a, t).ok().map(|q| q.is_finite()),
            Quat::from_wxyz(v[0], v[1], v[2], v[3]).try_inverse().ok().map(|q| q.is_finite()),
            Quat::from_wxyz(v[0], v[1], v[2], v[3]).try_normalize().ok().map(|q| q.is_finite()),
            Quat::try_from_mat3(m.to_mat3()).ok().map(|q| q.is_finite()),
            m.try_inverse().ok().map(|x| x.is_finite()),
            m.to_mat3().try_inverse().ok().map(|x| x.is_finite()),
            Basis3::try_new(a, b, c).ok().map(|x| x.matrix().is_finite()),
            Frame::try_new(a, b, c, p).ok().map(|f| f.to_parent().is_finite()),
            Mat4::try_frustum(v[0], v[1], v[2], v[3], v[4], v[5]).ok().map(|x| x.is_finite()),
            Mat4::try_ortho(v[0], v[1], v[2], v[3], v[4], v[5]).ok().map(|x| x.is_finite()),
            Mat4::try_perspective(v[0], v[1], v[2], v[3]).ok().map(|x| x.is_finite()),
            Mat4::try_look_at(p, Point3::from_vector(a), b).ok().map(|x| x.is_finite()),
            a.try_normalize().ok().map(|x| x.is_finite()),
            AxisAlignment::try_new(a).ok().map(|x| x.rx.is_finite() && x.ry.is_finite()),
        ];
        for (i, ok) in checks.iter().enumerate() {
            if let Some(finite) = ok {
                prop_assert!(*finite, "check {} returned a non-finite Ok", i);
            }
        }
        // Euler decomposition of a rotation returns finite angles.
        if let Ok(q) = Quat::from_wxyz(v[0], v[1], v[2], v[3]).try_normalize() {
            for order in frames3d::EulerOrder::ALL {
                prop_assert!(q.to_euler(order).iter().all(|x| x.is_finite()));
            }
        }
    }
}
