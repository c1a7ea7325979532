//! Algebraic identities, as property tests over random inputs.

use approx::relative_eq;
use frames3d::axis::{AxisAlignment, rodrigues_rotate, try_rodrigues_matrix};
use frames3d::{
    DBasis3, DFrame, DMat3, DMat4, DNormal3, DPoint3, DQuat, DTransform, DVec3, Error, EulerOrder, Mat3,
    Quat, ShearAxes, Vec3,
};
use proptest::prelude::*;
use std::f64::consts::PI;

fn coord() -> impl Strategy<Value = f64> {
    -100.0..100.0f64
}

fn vec3() -> impl Strategy<Value = DVec3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn point3() -> impl Strategy<Value = DPoint3> {
    vec3().prop_map(DPoint3::from_vector)
}

/// Axes of every kind: random, along ±x (the lecture's d = 0), along the other axes, tiny.
fn axis() -> impl Strategy<Value = DVec3> {
    prop_oneof![
        4 => vec3().prop_filter("non-zero", |v| v.length() > 1e-3),
        1 => (-10.0..10.0f64).prop_filter("non-zero", |x| x.abs() > 1e-6).prop_map(|x| DVec3::new(x, 0.0, 0.0)),
        1 => (-10.0..10.0f64).prop_filter("non-zero", |x| x.abs() > 1e-6).prop_map(|y| DVec3::new(0.0, y, 0.0)),
        1 => (-10.0..10.0f64).prop_filter("non-zero", |x| x.abs() > 1e-6).prop_map(|z| DVec3::new(0.0, 0.0, z)),
        1 => vec3().prop_filter("non-zero", |v| v.length() > 1e-3).prop_map(|v| v * 1e-30),
    ]
}

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -2.0 * PI..2.0 * PI, 1 => Just(PI), 1 => Just(-PI), 1 => Just(0.0), 1 => (PI - 1e-6)..PI]
}

fn unit_quat() -> impl Strategy<Value = DQuat> {
    (axis(), angle()).prop_map(|(a, t)| DQuat::try_from_axis_angle(a, t).unwrap())
}

fn scale() -> impl Strategy<Value = f64> {
    prop_oneof![0.01..100.0f64, -100.0..-0.01f64]
}

/// A random affine transform built from elementary ones, so it carries an exact inverse.
fn affine() -> impl Strategy<Value = DTransform> {
    let elementary = prop_oneof![
        vec3().prop_map(DTransform::translation),
        angle().prop_map(DTransform::rotation_x),
        angle().prop_map(DTransform::rotation_y),
        angle().prop_map(DTransform::rotation_z),
        (angle(), axis()).prop_map(|(t, a)| DTransform::try_from_axis_angle(a, t).unwrap()),
        (scale(), scale(), scale()).prop_map(|(a, b, c)| DTransform::try_scaling(a, b, c).unwrap()),
        (0.2..3.0f64).prop_map(|t| DTransform::try_shear_x(t).unwrap()),
        (0..6usize, -3.0..3.0f64).prop_map(|(i, k)| {
            let axes = [
                ShearAxes::XByY,
                ShearAxes::XByZ,
                ShearAxes::YByX,
                ShearAxes::YByZ,
                ShearAxes::ZByX,
                ShearAxes::ZByY,
            ];
            DTransform::try_shear(axes[i], k).unwrap()
        }),
    ];
    prop::collection::vec(elementary, 1..5)
        .prop_map(|ts| ts.into_iter().fold(DTransform::IDENTITY, |acc, t| acc * t))
}

/// Largest absolute difference between two matrices, relative to their size.
fn rel_diff(a: DMat4, b: DMat4) -> f64 {
    let scale = a.to_cols_array().iter().chain(b.to_cols_array().iter()).fold(1.0f64, |m, v| m.max(v.abs()));
    a.to_cols_array().iter().zip(b.to_cols_array()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

fn same_rotation(a: DQuat, b: DQuat, eps: f64) -> bool {
    relative_eq!(a, b, epsilon = eps) || relative_eq!(a, -b, epsilon = eps)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// The model-matrix constructor is the product T·R·S, exactly (it only skips the zeros).
    #[test]
    fn scale_rotation_translation_is_the_product(s in (scale(), scale(), scale()), q in unit_quat(), t in vec3()) {
        let s = DVec3::new(s.0, s.1, s.2);
        let product = DMat4::from_translation(t) * DMat4::from_mat3(q.to_mat3()) * DMat4::from_scale(s);
        prop_assert_eq!(DMat4::from_scale_rotation_translation(s, q, t), product);
    }

    #[test]
    fn translation_inverse_is_minus_d(d in vec3(), p in point3()) {
        let t = DTransform::translation(d);
        prop_assert_eq!(t.inverse_matrix(), DTransform::translation(-d).matrix());
        prop_assert!(relative_eq!(t.inverse() * (t * p), p, epsilon = 1e-12));
    }

    #[test]
    fn rotation_inverse_is_transpose(theta in angle(), a in axis()) {
        for r in [DTransform::rotation_x(theta), DTransform::rotation_y(theta), DTransform::rotation_z(theta),
                  DTransform::try_from_axis_angle(a, theta).unwrap()] {
            prop_assert_eq!(r.inverse_matrix(), r.matrix().transpose());
            let e = rel_diff(r.matrix() * r.inverse_matrix(), DMat4::IDENTITY);
            prop_assert!(e < 4e-15, "orthogonality error {e:e}");
            let d = r.matrix().determinant();
            prop_assert!((d - 1.0).abs() < 1e-14, "det {d}");
        }
    }

    #[test]
    fn scaling_inverse_is_reciprocal(b in (scale(), scale(), scale())) {
        let s = DTransform::try_scaling(b.0, b.1, b.2).unwrap();
        prop_assert_eq!(s.inverse_matrix(), DMat4::from_scale(DVec3::new(1.0 / b.0, 1.0 / b.1, 1.0 / b.2)));
        prop_assert!(rel_diff(s.matrix() * s.inverse_matrix(), DMat4::IDENTITY) < 1e-15);
    }

    #[test]
    fn shear_inverse_is_minus_theta(theta in 0.05..3.1f64) {
        let h = DTransform::try_shear_x(theta).unwrap();
        prop_assert_eq!(h.inverse_matrix(), DTransform::try_shear_x(-theta).unwrap().matrix());
        prop_assert_eq!(h.matrix() * h.inverse_matrix(), DMat4::IDENTITY);
    }

    #[test]
    fn composed_inverse_is_reverse_product(t in affine(), p in point3(), v in vec3()) {
        prop_assert!(rel_diff(t.matrix() * t.inverse_matrix(), DMat4::IDENTITY) < 1e-9);
        let scale = 1.0 + p.to_vector().length();
        prop_assert!((t.inverse() * (t * p) - p).length() / scale < 1e-9);
        prop_assert!((t.inverse() * (t * v) - v).length() / (1.0 + v.length()) < 1e-9);
        // The stored inverse agrees with a general inversion.
        let general = DTransform::try_from_matrix(t.matrix()).unwrap();
        prop_assert!(rel_diff(general.inverse_matrix(), t.inverse_matrix()) < 1e-8);
    }

    #[test]
    fn composition_is_the_matrix_product_both_ways(a in affine(), b in affine()) {
        // The affine product skips the last row's terms, which are exact zeros here: the same
        // numbers as the general product, for the transform and its stored inverse.
        let c = a * b;
        prop_assert_eq!(c.matrix(), a.matrix() * b.matrix());
        prop_assert_eq!(c.inverse_matrix(), b.inverse_matrix() * a.inverse_matrix());
        prop_assert_eq!(a.then(b).matrix(), b.matrix() * a.matrix());
        let (fa, fb) = (a.matrix().cast::<f32>(), b.matrix().cast::<f32>());
        if let (Ok(ta), Ok(tb)) = (frames3d::Transform::try_from_matrix(fa), frames3d::Transform::try_from_matrix(fb)) {
            prop_assert_eq!((ta * tb).matrix(), fa * fb);
            prop_assert_eq!((ta * tb).inverse_matrix(), tb.inverse_matrix() * ta.inverse_matrix());
        }
    }

    #[test]
    fn three_arbitrary_axis_routes_agree(theta in angle(), a in axis()) {
        let lecture = AxisAlignment::try_new(a).unwrap().rotation(theta);
        let rodrigues = DMat4::from_mat3(try_rodrigues_matrix(a, theta).unwrap());
        let quat = DQuat::try_from_axis_angle(a, theta).unwrap().to_mat4();
        prop_assert!(rel_diff(lecture, rodrigues) < 1e-14, "lecture vs rodrigues: {} {}", lecture, rodrigues);
        prop_assert!(rel_diff(quat, rodrigues) < 1e-14, "quat vs rodrigues");
        // The axis is fixed.
        let u = a.try_normalize().unwrap();
        prop_assert!(relative_eq!(rodrigues.transform_vector(u), u, epsilon = 1e-14));
    }

    #[test]
    fn rotation_about_fixes_the_line(theta in angle(), a in axis(), p0 in point3(), s in -5.0..5.0f64) {
        let m = DTransform::try_rotation_about(a, theta, p0).unwrap();
        let on_line = p0 + a.try_normalize().unwrap() * s;
        prop_assert!((m * on_line - on_line).length() < 1e-11);
    }

    #[test]
    fn rodrigues_form_matches_quaternion(theta in angle(), a in axis(), p in vec3()) {
        let v = a.try_normalize().unwrap();
        let q = DQuat::try_from_axis_angle(a, theta).unwrap();
        let tol = 1e-12 * (1.0 + p.length());
        prop_assert!((rodrigues_rotate(p, v, theta) - q.rotate_vector(p)).length() < tol);
        prop_assert!((q.try_sandwich(p).unwrap() - q.rotate_vector(p)).length() < tol);
    }

    #[test]
    fn quaternion_product_is_matrix_product(a in unit_quat(), b in unit_quat()) {
        let lhs = DMat4::from_mat3((a * b).to_mat3());
        let rhs = DMat4::from_mat3(a.to_mat3() * b.to_mat3());
        prop_assert!(rel_diff(lhs, rhs) < 1e-14);
    }

    #[test]
    fn quaternion_and_its_negative_are_one_rotation(q in unit_quat(), p in vec3()) {
        prop_assert!(((-q).rotate_vector(p) - q.rotate_vector(p)).length() < 1e-12 * (1.0 + p.length()));
        prop_assert_eq!((-q).to_mat3(), q.to_mat3());
    }

    #[test]
    fn quaternion_matrix_round_trip(q in unit_quat()) {
        let back = DQuat::try_from_mat3(q.to_mat3()).unwrap();
        prop_assert!(same_rotation(back, q, 1e-14), "{:?} vs {:?}", back, q);
        prop_assert!(back.w >= 0.0);
    }

    #[test]
    fn quaternion_inverse_for_any_nonzero(w in coord(), x in coord(), y in coord(), z in coord()) {
        let a = DQuat::from_wxyz(w, x, y, z);
        prop_assume!(a.length() > 1e-6);
        let inv = a.try_inverse().unwrap();
        prop_assert!(relative_eq!(a * inv, DQuat::IDENTITY, epsilon = 1e-14));
        prop_assert!(relative_eq!(inv * a, DQuat::IDENTITY, epsilon = 1e-14));
    }

    #[test]
    fn axis_angle_round_trip(a in axis(), theta in 0.0..PI) {
        let q = DQuat::try_from_axis_angle(a, theta).unwrap();
        let (axis_back, angle_back) = q.to_axis_angle();
        prop_assert!((angle_back - theta).abs() < 1e-12);
        if theta > 1e-6 {
            prop_assert!((axis_back - a.try_normalize().unwrap()).length() < 1e-9);
        }
    }

    #[test]
    fn slerp_is_unit_and_uniform(a in unit_quat(), b in unit_quat(), t in 0.0..1.0f64) {
        let s = a.slerp(b, t);
        prop_assert!((s.length() - 1.0).abs() < 1e-14);
        prop_assert!(same_rotation(a.slerp(b, 0.0), a, 1e-14));
        prop_assert!(same_rotation(a.slerp(b, 1.0), b, 1e-12));
        // Constant angular speed: the angle from a grows linearly with t.
        let total = (a.conjugate() * b).to_axis_angle().1;
        let part = (a.conjugate() * s).to_axis_angle().1;
        prop_assert!((part - t * total).abs() < 1e-9, "{} vs {}", part, t * total);
        let n = a.nlerp(b, t);
        prop_assert!((n.length() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn slerp_is_stable_near_0_and_180(a in unit_quat(), eps in 1e-12..1e-6f64, t in 0.0..1.0f64) {
        let near = a * DQuat::from_rotation_x(eps);
        let s = a.slerp(near, t);
        prop_assert!(s.is_finite() && (s.length() - 1.0).abs() < 1e-14);
        prop_assert!(same_rotation(s, a * DQuat::from_rotation_x(eps * t), 1e-14));
        let opposite = a * DQuat::from_rotation_x(PI - eps);
        let s = a.slerp(opposite, t);
        prop_assert!(s.is_finite() && (s.length() - 1.0).abs() < 1e-14);
        prop_assert!(same_rotation(s, a * DQuat::from_rotation_x((PI - eps) * t), 1e-9));
    }

    #[test]
    fn euler_round_trip_every_order(a in -PI..PI, b in -PI..PI, c in -PI..PI, lock in prop::bool::ANY) {
        for order in EulerOrder::ALL {
            // With `lock`, put the middle angle at gimbal lock (±π/2, or 0/π for proper orders).
            let b = if lock { if order.is_proper() { if b > 0.0 { PI } else { 0.0 } } else { b.signum() * PI / 2.0 } } else { b };
            let m = DMat3::from_euler(order, a, b, c);
            let [a2, b2, c2] = m.to_euler(order);
            let back = DMat3::from_euler(order, a2, b2, c2);
            prop_assert!(rel_diff(DMat4::from_mat3(back), DMat4::from_mat3(m)) < 1e-14, "{:?} {} {} {}", order, a, b, c);
            if order.is_proper() {
                prop_assert!((0.0..=PI).contains(&b2));
            } else {
                prop_assert!((-PI / 2.0..=PI / 2.0).contains(&b2));
            }
            let q = DQuat::from_euler(order, a, b, c);
            prop_assert!(rel_diff(DMat4::from_mat3(q.to_mat3()), DMat4::from_mat3(m)) < 1e-14);
        }
    }

    #[test]
    fn euler_round_trip_f32_near_lock(a in -3.0..3.0f32, c in -3.0..3.0f32, e in -1e-3..1e-3f32) {
        for order in EulerOrder::ALL {
            let b = if order.is_proper() { e.abs() } else { std::f32::consts::FRAC_PI_2 + e };
            let m = Mat3::from_euler(order, a, b, c);
            let [a2, b2, c2] = m.to_euler(order);
            let back = Mat3::from_euler(order, a2, b2, c2);
            approx::assert_abs_diff_eq!(back, m, epsilon = 2e-6);
        }
    }

    #[test]
    fn affine_maps_midpoints_and_triangles(t in affine(), p in point3(), q in point3(), r in point3(),
                                           u in 0.0..1.0f64, v in 0.0..1.0f64) {
        let tol = |x: DPoint3| 1e-9 * (1.0 + x.to_vector().length());
        let mid = t * p.midpoint(q);
        prop_assert!((mid - (t * p).midpoint(t * q)).length() < tol(mid));
        let (u, v) = if u + v > 1.0 { (1.0 - u, 1.0 - v) } else { (u, v) };
        let w = [1.0 - u - v, u, v];
        let inside = t * DPoint3::try_barycentric(p, q, r, w).unwrap();
        let mapped = DPoint3::try_barycentric(t * p, t * q, t * r, w).unwrap();
        prop_assert!((inside - mapped).length() < tol(inside));
    }

    #[test]
    fn normals_stay_perpendicular(t in affine(), a in vec3(), b in vec3()) {
        let n = DNormal3::from_vector(a.cross(b));
        let (ta, tb, tn) = (t * a, t * b, t * n);
        let scale = ta.length() * tn.length() + tb.length() * tn.length() + 1e-300;
        prop_assert!(tn.dot(ta).abs() / scale < 1e-9);
        prop_assert!(tn.dot(tb).abs() / scale < 1e-9);
    }

    #[test]
    fn change_of_frames_round_trips(u1 in vec3(), u2 in vec3(), u3 in vec3(), q0 in point3(), b in vec3()) {
        let Ok(f) = DFrame::try_new(u1, u2, u3, q0) else {
            // Only a (numerically) dependent basis is refused.
            prop_assert!(u1.dot(u2.cross(u3)).abs() <= 1e-12 * u1.length() * u2.length() * u3.length());
            return Ok(());
        };
        let cond = u1.length() * u2.length() * u3.length() / u1.dot(u2.cross(u3)).abs();
        prop_assume!(cond < 1e6);
        let p = f.point(b.to_array());
        let back = DVec3::from_array(f.point_coordinates(p));
        prop_assert!((back - b).length() < 1e-12 * cond * (1.0 + b.length() + q0.to_vector().length()));
        let to_parent = f.to_parent();
        prop_assert!((to_parent * DPoint3::from_vector(b) - p).length() < 1e-11 * (1.0 + p.to_vector().length()));
        prop_assert!(rel_diff(f.matrix().transpose() * to_parent.inverse_matrix(), DMat4::IDENTITY) < 1e-12 * cond);
    }

    #[test]
    fn dependent_bases_are_refused(u1 in vec3(), u2 in vec3(), s in -3.0..3.0f64, t in -3.0..3.0f64) {
        let u3 = u1 * s + u2 * t;
        prop_assert_eq!(DBasis3::try_new(u1, u2, u3).unwrap_err(), Error::DependentBasis);
        prop_assert_eq!(DBasis3::try_new(u1, u1 * s, u2).unwrap_err(), Error::DependentBasis);
    }

    #[test]
    fn dependent_bases_are_refused_f32(u1 in (-10.0..10.0f32, -10.0..10.0f32, -10.0..10.0f32),
                                       u2 in (-10.0..10.0f32, -10.0..10.0f32, -10.0..10.0f32),
                                       s in -3.0..3.0f32, t in -3.0..3.0f32) {
        let (u1, u2) = (Vec3::new(u1.0, u1.1, u1.2), Vec3::new(u2.0, u2.1, u2.2));
        prop_assert_eq!(frames3d::Basis3::try_new(u1, u2, u1 * s + u2 * t).unwrap_err(), Error::DependentBasis);
    }

    #[test]
    fn quat_f32_matrix_round_trip_near_180(a in (-1.0..1.0f32, -1.0..1.0f32, -1.0..1.0f32), e in 0.0..1e-3f32) {
        let axis = Vec3::new(a.0, a.1, a.2);
        prop_assume!(axis.length() > 1e-2);
        let q = Quat::try_from_axis_angle(axis, std::f32::consts::PI - e).unwrap();
        let back = Quat::try_from_mat3(q.to_mat3()).unwrap();
        prop_assert!(relative_eq!(back, q, epsilon = 1e-6) || relative_eq!(back, -q, epsilon = 1e-6));
    }

    #[test]
    fn general_inverse_of_random_matrices(cols in prop::array::uniform16(-10.0..10.0f64)) {
        let m = DMat4::from_cols_array(&cols);
        match m.try_inverse() {
            Ok(inv) => {
                let cond = m.to_cols_array().iter().map(|v| v * v).sum::<f64>().sqrt()
                    * inv.to_cols_array().iter().map(|v| v * v).sum::<f64>().sqrt();
                prop_assert!(rel_diff(m * inv, DMat4::IDENTITY) < 1e-15 * cond * 16.0);
            }
            Err(e) => prop_assert_eq!(e, Error::Singular),
        }
    }
}
