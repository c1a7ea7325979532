//! nalgebra as an independent oracle: inversion, quaternion ↔ matrix, axis–angle, Euler
//! angles, slerp and the projections, on random inputs.

use approx::relative_eq;
use frames3d::{DMat3, DMat4, DPoint3, DQuat, DVec3, EulerOrder, Mat4, Quat, Vec3};
use nalgebra as na;
use proptest::prelude::*;
use std::f64::consts::PI;

fn to_na4(m: DMat4) -> na::Matrix4<f64> {
    na::Matrix4::from_column_slice(&m.to_cols_array())
}

fn to_na3(m: DMat3) -> na::Matrix3<f64> {
    na::Matrix3::from_column_slice(&m.to_cols_array())
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn vec3() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn axis() -> impl Strategy<Value = DVec3> {
    vec3().prop_filter("non-zero", |v| v.length() > 1e-3)
}

fn unit_quat() -> impl Strategy<Value = DQuat> {
    (axis(), -PI..PI).prop_map(|(a, t)| DQuat::try_from_axis_angle(a, t).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    #[test]
    fn inverse_matches_nalgebra(cols in prop::array::uniform16(-10.0..10.0f64)) {
        let m = DMat4::from_cols_array(&cols);
        let ours = m.try_inverse();
        let theirs = to_na4(m).try_inverse();
        match (ours, theirs) {
            (Ok(a), Some(b)) => {
                let scale = b.iter().fold(1.0f64, |s, v| s.max(v.abs()));
                let cond = to_na4(m).norm() * b.norm();
                prop_assert!(max_diff(&a.to_cols_array(), b.as_slice()) / scale < 1e-14 * cond, "cond {}", cond);
            }
            (Err(_), _) => {
                // Refused only when nalgebra's answer is (numerically) singular too.
                let det = to_na4(m).determinant().abs();
                let hadamard: f64 = (0..4).map(|j| to_na4(m).column(j).norm()).product();
                prop_assert!(det <= 16.0 * f64::EPSILON * hadamard);
            }
            (Ok(_), None) => prop_assert!(false, "nalgebra says singular, we inverted"),
        }
    }

    #[test]
    fn mat3_inverse_matches_nalgebra(cols in prop::array::uniform9(-10.0..10.0f64)) {
        let m = DMat3::from_cols_array(&cols);
        if let (Ok(a), Some(b)) = (m.try_inverse(), to_na3(m).try_inverse()) {
            let cond = to_na3(m).norm() * b.norm();
            let scale = b.iter().fold(1.0f64, |s, v| s.max(v.abs()));
            prop_assert!(max_diff(&a.to_cols_array(), b.as_slice()) / scale < 1e-14 * cond);
        }
    }

    #[test]
    fn quat_to_matrix_matches_nalgebra(q in unit_quat()) {
        let theirs = na::UnitQuaternion::from_quaternion(na::Quaternion::new(q.w, q.x, q.y, q.z));
        let m = theirs.to_rotation_matrix();
        // nalgebra renormalises q first; |q| is 1 only to a few ulps, which moves the entries
        // (quadratic in q) by twice that on top of both sides' roundings.
        prop_assert!(max_diff(&q.to_mat3().to_cols_array(), m.matrix().as_slice()) < 4e-15);
    }

    #[test]
    fn quat_to_matrix_matches_nalgebra_f32(a in (-1.0..1.0f32, -1.0..1.0f32, -1.0..1.0f32), t in -3.1..3.1f32) {
        let axis = Vec3::new(a.0, a.1, a.2);
        prop_assume!(axis.length() > 1e-2);
        let q = Quat::try_from_axis_angle(axis, t).unwrap();
        let theirs = na::UnitQuaternion::from_quaternion(na::Quaternion::new(q.w, q.x, q.y, q.z)).to_rotation_matrix();
        let ours = q.to_mat3().to_cols_array();
        for (x, y) in ours.iter().zip(theirs.matrix().as_slice()) {
            // The two formulas differ by (|q|² − 1), a few ulps for an f32 unit quaternion.
            prop_assert!((x - y).abs() < 1e-6, "{} vs {}", x, y);
        }
    }

    #[test]
    fn matrix_to_quat_matches_nalgebra(q in unit_quat()) {
        let m = q.to_mat3();
        let ours = DQuat::try_from_mat3(m).unwrap();
        let rot = na::Rotation3::from_matrix_unchecked(to_na3(m));
        let theirs = na::UnitQuaternion::from_rotation_matrix(&rot);
        let t = DQuat::from_wxyz(theirs.w, theirs.i, theirs.j, theirs.k);
        prop_assert!(relative_eq!(ours, t, epsilon = 1e-14) || relative_eq!(ours, -t, epsilon = 1e-14));
    }

    #[test]
    fn axis_angle_matches_nalgebra(a in axis(), theta in -2.0 * PI..2.0 * PI, p in vec3()) {
        let unit = na::Unit::new_normalize(na::Vector3::new(a.x, a.y, a.z));
        let theirs = na::Rotation3::from_axis_angle(&unit, theta);
        let ours = frames3d::DTransform::try_from_axis_angle(a, theta).unwrap();
        prop_assert!(max_diff(&ours.matrix().to_mat3().to_cols_array(), theirs.matrix().as_slice()) < 2e-15);
        let q = DQuat::try_from_axis_angle(a, theta).unwrap();
        let tp = theirs * na::Vector3::new(p.x, p.y, p.z);
        let op = q * p;
        prop_assert!(max_diff(&op.to_array(), tp.as_slice()) < 1e-13);
    }

    #[test]
    fn euler_zyx_matches_nalgebra(roll in -PI..PI, pitch in -1.5..1.5f64, yaw in -PI..PI) {
        // nalgebra's from_euler_angles(roll, pitch, yaw) is Rz(yaw) Ry(pitch) Rx(roll).
        let theirs = na::Rotation3::from_euler_angles(roll, pitch, yaw);
        let ours = DMat3::from_euler(EulerOrder::ZYX, yaw, pitch, roll);
        prop_assert!(max_diff(&ours.to_cols_array(), theirs.matrix().as_slice()) < 1e-15);
        let [y2, p2, r2] = ours.to_euler(EulerOrder::ZYX);
        let (r3, p3, y3) = theirs.euler_angles();
        prop_assert!(max_diff(&[y2, p2, r2], &[y3, p3, r3]) < 1e-12);
    }

    /// Rigid maps from a quaternion and a translation, against nalgebra's isometry: the matrix,
    /// and the inverse both constructors form without an inversion; a scaled or reflected
    /// matrix is not rigid.
    #[test]
    fn rigid_transforms_match_nalgebra(q in unit_quat(), d in vec3(), k in -6i32..6) {
        let d = d * 10f64.powi(k);
        let iso = na::Isometry3::from_parts(
            na::Translation3::new(d.x, d.y, d.z),
            na::UnitQuaternion::from_quaternion(na::Quaternion::new(q.w, q.x, q.y, q.z)),
        );
        let scale = d.length().max(1.0);
        let a = frames3d::DTransform::try_from_rotation_translation(q, d).unwrap();
        let b = frames3d::DTransform::try_from_rigid_matrix(a.matrix()).unwrap();
        for t in [a, b] {
            prop_assert!(max_diff(&t.matrix().to_cols_array(), iso.to_homogeneous().as_slice()) < 8.0 * f64::EPSILON * scale);
            prop_assert!(max_diff(&t.inverse_matrix().to_cols_array(), iso.inverse().to_homogeneous().as_slice()) < 8.0 * f64::EPSILON * scale);
        }
        prop_assert_eq!(b.inverse_matrix().to_mat3(), a.matrix().to_mat3().transpose());
        let scaled = a.matrix() * DMat4::from_scale(DVec3::new(1.0, 1.0 + 1e-9, 1.0));
        prop_assert_eq!(frames3d::DTransform::try_from_rigid_matrix(scaled), Err(frames3d::Error::NotRotation));
        let mirrored = a.matrix() * DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0));
        prop_assert_eq!(frames3d::DTransform::try_from_rigid_matrix(mirrored), Err(frames3d::Error::NotRotation));
    }

    #[test]
    fn slerp_matches_nalgebra(a in unit_quat(), b in unit_quat(), t in 0.0..1.0f64) {
        let b = if a.dot(b) < 0.0 { -b } else { b }; // both take the shorter arc from here
        prop_assume!(a.dot(b) < 1.0 - 1e-9);
        let na_a = na::UnitQuaternion::from_quaternion(na::Quaternion::new(a.w, a.x, a.y, a.z));
        let na_b = na::UnitQuaternion::from_quaternion(na::Quaternion::new(b.w, b.x, b.y, b.z));
        let Some(theirs) = na_a.try_slerp(&na_b, t, 1e-9) else { return Ok(()); };
        let ours = a.slerp(b, t);
        let t = DQuat::from_wxyz(theirs.w, theirs.i, theirs.j, theirs.k);
        // nalgebra divides by sin θ, so its own error grows like ε / sin θ for close inputs
        // (1.5e-12 at θ = 0.004, t = 0, where frames returns a to the last ulp).
        let tol = 1e-12f64.max(64.0 * f64::EPSILON / (1.0 - a.dot(b).powi(2)).sqrt());
        prop_assert!(relative_eq!(ours, t, epsilon = tol) || relative_eq!(ours, -t, epsilon = tol));
    }

    #[test]
    fn perspective_matches_nalgebra(fovy in 0.1..3.0f64, aspect in 0.2..5.0f64, near in 0.01..10.0f64, depth in 0.1..1000.0f64) {
        let far = near + depth;
        let ours = DMat4::try_perspective(fovy, aspect, near, far).unwrap();
        let theirs = na::Perspective3::new(aspect, fovy, near, far).to_homogeneous();
        let scale = theirs.iter().fold(1.0f64, |s, v| s.max(v.abs()));
        prop_assert!(max_diff(&ours.to_cols_array(), theirs.as_slice()) / scale < 1e-14);
    }

    #[test]
    fn ortho_matches_nalgebra(l in -10.0..-0.1f64, r in 0.1..10.0f64, b in -10.0..-0.1f64, t in 0.1..10.0f64, n in -10.0..0.0f64, f in 0.1..10.0f64) {
        let ours = DMat4::try_ortho(l, r, b, t, n, f).unwrap();
        let theirs = na::Orthographic3::new(l, r, b, t, n, f).to_homogeneous();
        prop_assert!(max_diff(&ours.to_cols_array(), theirs.as_slice()) < 1e-14);
    }

    #[test]
    fn look_at_matches_nalgebra(eye in vec3(), center in vec3(), up in axis()) {
        let f = center - eye;
        prop_assume!(f.length() > 1e-3 && f.try_normalize().unwrap().cross(up.try_normalize().unwrap()).length() > 1e-3);
        let ours = DMat4::try_look_at(DPoint3::from_vector(eye), DPoint3::from_vector(center), up).unwrap();
        let theirs = na::Matrix4::look_at_rh(
            &na::Point3::new(eye.x, eye.y, eye.z),
            &na::Point3::new(center.x, center.y, center.z),
            &na::Vector3::new(up.x, up.y, up.z),
        );
        prop_assert!(max_diff(&ours.to_cols_array(), theirs.as_slice()) < 1e-12);
    }

    #[test]
    fn symmetric_frustum_is_perspective(fovy in 0.1..3.0f64, aspect in 0.2..5.0f64, near in 0.01..10.0f64, depth in 0.1..1000.0f64) {
        let far = near + depth;
        let top = near * (fovy / 2.0).tan();
        let right = top * aspect;
        let frustum = DMat4::try_frustum(-right, right, -top, top, near, far).unwrap();
        let persp = DMat4::try_perspective(fovy, aspect, near, far).unwrap();
        let scale = persp.to_cols_array().iter().fold(1.0f64, |s, v| s.max(v.abs()));
        prop_assert!(max_diff(&frustum.to_cols_array(), &persp.to_cols_array()) / scale < 1e-13);
    }
}

#[test]
fn f32_inverse_matches_nalgebra_on_an_affine_matrix() {
    let m = Mat4::from_rows([
        [0.8, -0.6, 0.0, 3.0],
        [0.6, 0.8, 0.0, -2.0],
        [0.0, 0.0, 2.0, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    let ours = m.try_inverse().unwrap();
    let theirs = na::Matrix4::from_column_slice(&m.to_cols_array()).try_inverse().unwrap();
    for (x, y) in ours.to_cols_array().iter().zip(theirs.as_slice()) {
        assert!((x - y).abs() < 1e-6, "{x} vs {y}");
    }
}
