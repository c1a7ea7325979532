//! The everyday glam idioms, written as a glam user writes them, compile with glam's meaning
//! (values checked; glam's own numbers where it has the same operation). Where frames3d differs
//! on purpose — a fallible operation is `try_*`, a quaternion is built by a named order — the
//! test says so.

use frames3d::{DVec3, Mat3, Mat4, Point3, Quat, Transform, Vec3, Vec4};

#[test]
fn vector_constants_and_constructors() {
    assert_eq!(Vec3::ZERO, Vec3::new(0.0, 0.0, 0.0));
    assert_eq!(Vec3::ONE, Vec3::new(1.0, 1.0, 1.0));
    assert_eq!(Vec3::NEG_ONE, -Vec3::ONE);
    assert_eq!(
        [Vec3::X, Vec3::Y, Vec3::Z],
        [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0)]
    );
    assert_eq!([Vec3::NEG_X, Vec3::NEG_Y, Vec3::NEG_Z], [-Vec3::X, -Vec3::Y, -Vec3::Z]);
    assert_eq!(Vec3::splat(2.5), Vec3::new(2.5, 2.5, 2.5));
    assert_eq!(Vec3::from_array([1.0, 2.0, 3.0]).to_array(), [1.0, 2.0, 3.0]);
    assert_eq!(Vec3::from([1.0, 2.0, 3.0]), Vec3::new(1.0, 2.0, 3.0));
    let a: [f32; 3] = Vec3::new(1.0, 2.0, 3.0).into();
    assert_eq!(a, [1.0, 2.0, 3.0]);
    assert_eq!(Vec3::from_slice(&[4.0, 5.0, 6.0, 7.0]), Some(Vec3::new(4.0, 5.0, 6.0)));
    assert_eq!(DVec3::ONE.x, 1.0f64);
    assert_eq!(Vec3::default(), Vec3::ZERO);
}

#[test]
fn normalize_or_zero_and_try_normalize() {
    let v = Vec3::new(3.0, 0.0, 4.0);
    assert_eq!(v.normalize_or_zero(), Vec3::new(0.6, 0.0, 0.8));
    assert_eq!(Vec3::ZERO.normalize_or_zero(), Vec3::ZERO);
    assert_eq!(Vec3::ZERO.normalize_or(Vec3::Y), Vec3::Y);
    // glam's `try_normalize` returns an Option; frames3d's says why it failed.
    assert_eq!(v.try_normalize().ok(), Some(Vec3::new(0.6, 0.0, 0.8)));
    assert!(Vec3::ZERO.try_normalize().is_err());
    assert!(Vec3::new(f32::NAN, 0.0, 0.0).try_normalize().is_err());
    assert!(v.normalize_or_zero().is_normalized());
    // Exact in direction where |v|² under- or overflows (no zero, no NaN).
    for s in [1e-37f32, 1e-30, 1e-20, 1e20, 1e30, 5e37] {
        let u = (Vec3::new(3.0, 0.0, 4.0) * s).normalize_or_zero();
        assert!((u - Vec3::new(0.6, 0.0, 0.8)).length() < 1e-6, "{s}: {u:?}");
    }
}

#[test]
fn component_wise_arithmetic() {
    let a = Vec3::new(1.0, -2.0, 3.0);
    let b = Vec3::new(4.0, 5.0, -6.0);
    assert_eq!(a * b, Vec3::new(4.0, -10.0, -18.0));
    assert_eq!(b / Vec3::new(2.0, 5.0, -3.0), Vec3::new(2.0, 1.0, 2.0));
    let mut c = a;
    c *= b;
    assert_eq!(c, a * b);
    assert_eq!(a * 2.0, Vec3::new(2.0, -4.0, 6.0));
    assert_eq!(2.0 * a, a * 2.0);
    assert_eq!(a.abs(), Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(a.min(b), Vec3::new(1.0, -2.0, -6.0));
    assert_eq!(a.max(b), Vec3::new(4.0, 5.0, 3.0));
    assert_eq!(a.clamp(Vec3::ZERO, Vec3::splat(2.0)), Vec3::new(1.0, 0.0, 2.0));
    assert_eq!((a.min_element(), a.max_element()), (-2.0, 3.0));
    assert_eq!(a.element_sum(), 2.0);
    assert_eq!(a.dot(b), 4.0 - 10.0 - 18.0);
    assert_eq!(Vec3::X.cross(Vec3::Y), Vec3::Z);
    assert_eq!(Vec3::new(3.0, 4.0, 0.0).length(), 5.0);
    assert_eq!(Vec3::new(3.0, 4.0, 0.0).length_squared(), 25.0);
    assert_eq!(Vec3::X.distance(Vec3::new(1.0, 3.0, 4.0)), 5.0);
    assert_eq!(Vec3::ZERO.lerp(Vec3::splat(4.0), 0.25), Vec3::ONE);
}

#[test]
fn sum_product_and_indexing() {
    let vs = [Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE];
    let s: Vec3 = vs.iter().sum();
    assert_eq!(s, Vec3::splat(2.0));
    let s2: Vec3 = vs.into_iter().sum();
    assert_eq!(s2, s);
    let p: Vec3 = [Vec3::splat(2.0), Vec3::new(1.0, 2.0, 3.0)].into_iter().product();
    assert_eq!(p, Vec3::new(2.0, 4.0, 6.0));

    let mut v = Vec3::ZERO;
    v[0] = 1.0;
    v[2] += 3.0;
    assert_eq!((v[0], v[1], v[2]), (1.0, 0.0, 3.0));
    let mut q = Point3::ORIGIN;
    q[1] = 5.0;
    assert_eq!(q, Point3::new(0.0, 5.0, 0.0));

    let mut m = Mat4::IDENTITY;
    m[(0, 3)] = 7.0; // row 0, column 3: the translation's x
    assert_eq!(m.translation_part(), Vec3::new(7.0, 0.0, 0.0));
    let ms = [Mat4::from_translation(Vec3::X), Mat4::from_translation(Vec3::Y)];
    assert_eq!(ms.into_iter().product::<Mat4>(), Mat4::from_translation(Vec3::new(1.0, 1.0, 0.0)));
}

#[test]
fn quaternions_by_named_order() {
    // glam: Quat::from_xyzw(x, y, z, w), storage order x, y, z, w.
    let q = Quat::from_xyzw(0.0, 0.0, 0.5f32.sin(), 0.5f32.cos());
    assert_eq!(q, Quat::from_rotation_z(1.0));
    assert_eq!(q.to_xyzw(), [0.0, 0.0, 0.5f32.sin(), 0.5f32.cos()]);
    assert_eq!(Quat::from_wxyz(q.w, q.x, q.y, q.z), q);
    assert_eq!(Quat::from_array(q.to_array()), q);
    assert_eq!(Quat::IDENTITY.to_xyzw(), [0.0, 0.0, 0.0, 1.0]);
    // glam's from_axis_angle(axis, angle) (here any axis length; a zero axis is no rotation).
    let r = Quat::from_axis_angle(Vec3::Y, std::f32::consts::FRAC_PI_2);
    assert!((r * Vec3::X - Vec3::NEG_Z).length() < 1e-6);
    assert_eq!(Quat::from_axis_angle(Vec3::ZERO, 1.0), Quat::IDENTITY);
    assert!(Quat::try_from_axis_angle(Vec3::ZERO, 1.0).is_err());
    // q * q, q * v, conjugate, slerp.
    let rr = r * r;
    assert!((rr * Vec3::X + Vec3::X).length() < 1e-6);
    assert!((r.conjugate() * (r * Vec3::Z) - Vec3::Z).length() < 1e-6);
    assert!((Quat::IDENTITY.slerp(rr, 0.5) * Vec3::X - Vec3::NEG_Z).length() < 1e-6);
    assert!(r.try_normalize().is_ok() && r.try_inverse().is_ok());
}

#[test]
fn matrices_from_quat_and_typed_products() {
    let q = Quat::from_rotation_x(0.7);
    let m4 = Mat4::from_quat(q);
    let m3 = Mat3::from_quat(q);
    let rx = Mat4::from_rotation_x(0.7);
    for (a, b) in m4.to_cols_array().iter().zip(rx.to_cols_array()) {
        assert!((a - b).abs() < 1e-6);
    }
    assert_eq!(Mat4::from_mat3(m3), m4);

    // Mat4 * Point3 gets w = 1 (translated), Mat4 * Vec3 gets w = 0 (not), Mat4 * Vec4 is the
    // full product.
    let t = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(t * Point3::ORIGIN, Point3::new(1.0, 2.0, 3.0));
    assert_eq!(t * Vec3::X, Vec3::X);
    assert_eq!(t * Vec4::new(0.0, 0.0, 0.0, 1.0), Vec4::new(1.0, 2.0, 3.0, 1.0));
    assert_eq!(t.transform_point(Point3::ORIGIN), t * Point3::ORIGIN);
    assert_eq!(t.transform_vector(Vec3::X), t * Vec3::X);

    // Inverses: try_inverse, and inverse_or for a total one.
    assert_eq!(t.try_inverse(), Ok(Mat4::from_translation(Vec3::new(-1.0, -2.0, -3.0))));
    assert_eq!(Mat4::ZERO.inverse_or(Mat4::IDENTITY), Mat4::IDENTITY);
    assert_eq!(Mat3::IDENTITY.try_inverse(), Ok(Mat3::IDENTITY));
    assert_eq!(Mat4::from_cols_array(&t.to_cols_array()).to_cols_array_2d(), t.to_cols_array_2d());
}

#[test]
fn transforms_from_scale_rotation_translation() {
    let (s, r, d) = (Vec3::new(1.0, 2.0, 3.0), Quat::from_rotation_y(0.3), Vec3::new(-1.0, 0.5, 2.0));
    let t = Transform::try_from_scale_rotation_translation(s, r, d).unwrap();
    // glam: Mat4::from_scale_rotation_translation(s, r, d) * p.
    let m = Mat4::from_scale_rotation_translation(s, r, d);
    let p = Point3::new(0.3, -0.7, 1.1);
    assert!(((t * p) - (m * p)).length() < 1e-6);
    assert!((t.inverse() * (t * p) - p).length() < 1e-5);
    assert!(Transform::try_from_scale_rotation_translation(Vec3::new(1.0, 0.0, 1.0), r, d).is_err());
    // glam: Affine3A::from_rotation_translation(r, d); the inverse formed directly, exactly Rᵀ.
    let rigid = Transform::try_from_rotation_translation(r, d).unwrap();
    let g = Mat4::from_scale_rotation_translation(Vec3::new(1.0, 1.0, 1.0), r, d);
    assert!(((rigid * p) - (g * p)).length() < 1e-6);
    assert_eq!(rigid.inverse().matrix().to_mat3(), rigid.matrix().to_mat3().transpose());
    assert!((rigid.inverse() * (rigid * p) - p).length() < 1e-6);
    assert_eq!(
        Transform::try_from_rotation_translation(frames3d::Quat::from_wxyz(0.0, 0.0, 0.0, 0.0), d),
        Err(frames3d::Error::ZeroQuaternion)
    );
    // The rotation-only and translation-only forms.
    assert_eq!(Transform::from_axis_angle(Vec3::Z, 0.0), Transform::IDENTITY);
    assert_eq!(Transform::translation(d) * Point3::ORIGIN, Point3::from_vector(d));
    // Composition reads like the lecture (rightmost first); `then` reads left to right.
    let a = Transform::rotation_z(0.5);
    let b = Transform::translation(Vec3::X);
    assert_eq!((b * a).matrix(), a.then(b).matrix());
}

#[test]
fn one_argument_order_axis_then_angle() {
    let axis = Vec3::new(1.0, 2.0, 3.0);
    let angle = 0.9f32;
    let q = Quat::from_axis_angle(axis, angle);
    let t = Transform::try_from_axis_angle(axis, angle).unwrap();
    let r = frames3d::axis::try_rodrigues_matrix(axis, angle).unwrap();
    let about = Transform::try_rotation_about(axis, angle, Point3::ORIGIN).unwrap();
    for v in [Vec3::X, Vec3::Y, Vec3::Z] {
        assert!((q * v - t * v).length() < 1e-6);
        assert!((r * v - t * v).length() < 1e-6);
        assert!((about * v - t * v).length() < 1e-6);
    }
}
