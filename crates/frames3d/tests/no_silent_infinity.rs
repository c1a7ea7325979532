//! The settled rule, walked over the public API: from finite input, no function returns ∞ or
//! NaN where the true answer is representable, and no `try_*` function returns `Ok` holding
//! one. Inputs are drawn from the extremes of `f32` (zeros, subnormals, the smallest normal,
//! 10^±30, `MAX`) and from every finite bit pattern. Plain arithmetic (`+`, `*`, `dot`,
//! `cross`, matrix products) is IEEE arithmetic and overflows where its exact result is beyond
//! the range; docs/reliability.md lists it, and it is not walked here.

use frames3d::{
    Affine3A, Basis3, EulerOrder, Frame, Mat3, Mat4, Point3, Quat, Transform, Vec3, Vec4,
    axis::try_rodrigues_matrix,
};
use proptest::prelude::*;

/// Finite values at the ends of the range and in between.
fn extreme() -> impl Strategy<Value = f32> {
    prop_oneof![
        2 => prop::sample::select(vec![
            0.0f32, -0.0, 1e-45, -1e-45, f32::MIN_POSITIVE, 1e-30, -1e-30, 1.0, -1.0, 0.5, 1e30, -1e30,
            f32::MAX, -f32::MAX, 3e38,
        ]),
        2 => any::<u32>().prop_map(f32::from_bits).prop_filter("finite", |v| v.is_finite()),
        1 => -10.0f32..10.0,
    ]
}

fn vec3() -> impl Strategy<Value = Vec3> {
    prop::array::uniform3(extreme()).prop_map(Vec3::from_array)
}

fn v4(v: Vec3, w: f32) -> Vec4 {
    Vec4::new(v.x, v.y, v.z, w)
}

fn finite(v: &[f32]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `√(Σvᵢ²)` in f64 (exact enough for any f32 components).
fn oracle_length(v: &[f32]) -> f64 {
    v.iter().map(|&x| f64::from(x) * f64::from(x)).sum::<f64>().sqrt()
}

fn unit_quat(v: Vec3, w: f32) -> Quat {
    Quat::from_xyzw(v.x, v.y, v.z, w).try_normalize().unwrap_or(Quat::IDENTITY)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5000, ..ProptestConfig::default() })]

    /// Lengths, distances and normalisation: right wherever representable.
    #[test]
    fn lengths_and_normalisation(v in vec3(), w in vec3(), s in extreme()) {
        for (got, want) in [
            (v.length(), oracle_length(&v.to_array())),
            (Quat::from_xyzw(v.x, v.y, v.z, s).length(), oracle_length(&[v.x, v.y, v.z, s])),
            (Point3::from_vector(v).distance(Point3::from_vector(w)), {
                let d = [f64::from(v.x) - f64::from(w.x), f64::from(v.y) - f64::from(w.y), f64::from(v.z) - f64::from(w.z)];
                (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
            }),
        ] {
            // (A difference v − w beyond the range overflows as IEEE subtraction does.)
            let diff_fits = finite(&(v - w).to_array());
            if want <= f64::from(f32::MAX) && diff_fits {
                prop_assert!(got.is_finite(), "{v:?} {w:?}: {got} vs {want:e}");
                let rel = (f64::from(got) - want).abs() / want.max(f64::from(f32::MIN_POSITIVE));
                prop_assert!(rel <= 4.0 * f64::from(f32::EPSILON) || want < 1e-37, "{v:?}: {got} vs {want:e}");
            }
        }
        let zero = v.to_array().iter().all(|&x| x == 0.0);
        match v.try_normalize() {
            Ok(u) => prop_assert!(finite(&u.to_array()) && (u.length() - 1.0).abs() < 4.0 * f32::EPSILON, "{v:?}: {u:?}"),
            Err(e) => prop_assert!(zero, "{v:?}: {e:?}"),
        }
        prop_assert!(finite(&v.normalize_or_zero().to_array()));
        let q = Quat::from_xyzw(v.x, v.y, v.z, s);
        if let Ok(u) = q.try_normalize() {
            prop_assert!(finite(&u.to_array()) && (u.length() - 1.0).abs() < 4.0 * f32::EPSILON, "{q:?}: {u:?}");
        }
    }

    /// Rotations from any axis and angle, and their conversions: finite.
    #[test]
    fn rotations(axis in vec3(), angle in extreme(), v in vec3(), w in extreme(), t in extreme(), b in vec3()) {
        if let Ok(q) = Quat::try_from_axis_angle(axis, angle) {
            prop_assert!(finite(&q.to_array()), "{q:?}");
            let (ax, an) = q.to_axis_angle();
            prop_assert!(finite(&ax.to_array()) && an.is_finite(), "{q:?}");
            for order in EulerOrder::ALL {
                prop_assert!(finite(&q.to_euler(order)), "{q:?} {order:?}");
                prop_assert!(finite(&Quat::from_euler(order, angle, t, w).to_array()));
                prop_assert!(finite(&Mat3::from_euler(order, angle, t, w).to_cols_array()));
            }
        }
        let matrices = [try_rodrigues_matrix(axis, angle).ok(), Transform::try_from_axis_angle(axis, angle).ok().map(|t| t.matrix().to_mat3())];
        for m in matrices.into_iter().flatten() {
            prop_assert!(finite(&m.to_cols_array()), "{axis:?} {angle}: {m:?}");
        }
        // Unit quaternions rotate any vector whose length leaves room for the sum's terms.
        let q = unit_quat(axis, w);
        if oracle_length(&v.to_array()) < f64::from(f32::MAX) / 8.0 {
            prop_assert!(finite(&(q * v).to_array()), "{q:?} * {v:?}");
        }
        if let Ok(r) = Quat::from_xyzw(axis.x, axis.y, axis.z, w).try_sandwich(v) {
            prop_assert!(finite(&r.to_array()));
        }
        // Interpolation is total: finite in, finite and unit out.
        let (qa, qb) = (Quat::from_xyzw(axis.x, axis.y, axis.z, w), Quat::from_xyzw(b.x, b.y, b.z, angle));
        for q in [qa.slerp(qb, t), qa.nlerp(qb, t)] {
            prop_assert!(finite(&q.to_array()) && (q.length() - 1.0).abs() < 1e-5, "{qa:?} {qb:?} {t}: {q:?}");
        }
    }

    /// The fallible constructors: `Ok` only with finite elements (and inverses).
    #[test]
    fn constructors(a in vec3(), b in vec3(), c in vec3(), p in vec3(), k in prop::array::uniform6(extreme())) {
        let all = |m: Mat4| finite(&m.to_cols_array());
        let transforms = [
            Transform::try_scaling(a.x, a.y, a.z),
            Transform::try_uniform_scaling(k[0]),
            Transform::try_shear_x(k[1]),
            Transform::try_rotation_about(a, k[2], Point3::from_vector(p)),
            Transform::try_look_at(Point3::from_vector(a), Point3::from_vector(b), c),
            Transform::try_from_scale_rotation_translation(a, unit_quat(b, k[3]), c),
            Transform::try_from_rotation_translation(unit_quat(b, k[3]), c),
            Transform::try_from_rigid_matrix(Mat4::from_cols(v4(a, 0.0), v4(b, 0.0), v4(c, 0.0), v4(p, 1.0))),
            Transform::try_from_mat3_translation(Mat3::from_cols(a, b, c), p),
            Transform::try_from_matrix(Mat4::from_cols(v4(a, 0.0), v4(b, 0.0), v4(c, 0.0), v4(p, 1.0))),
        ];
        for t in transforms.into_iter().flatten() {
            prop_assert!(all(t.matrix()) && all(t.inverse().matrix()), "{t:?}");
        }
        let general = Affine3A::try_from_matrix(Mat4::from_cols(v4(a, 0.0), v4(b, 0.0), v4(c, 0.0), v4(p, 1.0)));
        let maps = [
            Affine3A::try_from_axis_angle(a, k[2]),
            Affine3A::try_from_quat(unit_quat(b, k[3])),
            Affine3A::try_from_scale_rotation_translation(a, unit_quat(b, k[3]), c),
            general.and_then(|m| m.try_inverse()),
        ];
        for m in maps.into_iter().flatten() {
            prop_assert!(all(m.matrix()), "{m:?}");
        }
        for m in [
            Mat4::try_perspective(k[0], k[1], k[2], k[3]),
            Mat4::try_frustum(k[0], k[1], k[2], k[3], k[4], k[5]),
            Mat4::try_ortho(k[0], k[1], k[2], k[3], k[4], k[5]),
            Mat4::try_look_at(Point3::from_vector(a), Point3::from_vector(b), c),
            Mat4::from_cols(v4(a, k[0]), v4(b, k[1]), v4(c, k[2]), v4(p, k[3])).try_inverse(),
            Mat4::from_cols(v4(a, 0.0), v4(b, 0.0), v4(c, 0.0), v4(p, 1.0)).try_inverse_affine(),
        ].into_iter().flatten() {
            prop_assert!(all(m), "{m:?}");
        }
        if let Ok(m) = Mat3::from_cols(a, b, c).try_inverse() {
            prop_assert!(finite(&m.to_cols_array()));
        }
        if let Ok(basis) = Basis3::try_new(a, b, c) {
            for u in [Vec3::X, Vec3::Y, Vec3::Z] {
                prop_assert!(finite(&basis.to_local(u).to_array()), "{basis:?}");
            }
        }
        if let Ok(f) = Frame::try_new(a, b, c, Point3::from_vector(p)) {
            prop_assert!(all(f.to_parent().matrix()) && all(f.from_parent().matrix()), "{f:?}");
        }
        if let Ok(q) = Quat::try_from_mat3(Mat3::from_cols(a, b, c)) {
            prop_assert!(finite(&q.to_array()));
        }
        let pts = [Point3::from_vector(a), Point3::from_vector(b), Point3::from_vector(c)];
        for r in [
            Point3::try_from_homogeneous(Vec4::new(a.x, a.y, a.z, k[0])),
            Point3::try_barycentric(pts[0], pts[1], pts[2], [k[0], k[1], k[2]]),
            Point3::try_affine_combination(&[(k[3], pts[0]), (k[4], pts[1]), (k[5], pts[2])]),
            Mat4::from_cols(v4(a, k[0]), v4(b, k[1]), v4(c, k[2]), v4(p, k[3])).try_project_point(pts[0]),
        ].into_iter().flatten() {
            prop_assert!(finite(&r.to_array()), "{r:?}");
        }
    }
}
