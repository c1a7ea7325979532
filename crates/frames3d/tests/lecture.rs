//! The lecture's own examples and formulas, and every place where it is wrong.
//!
//! Each `lecture_mistake_*` test states what the lecture prints, shows that it fails, and shows
//! what the library does instead. `docs/lecture-notes.md` refers to these tests by name.

use approx::assert_abs_diff_eq;
use frames3d::axis::{AxisAlignment, rodrigues_rotate, try_rodrigues_matrix};
use frames3d::{
    DFrame, DMat3, DMat4, DPoint3, DQuat, DTransform, DVec3, DVec4, Error, Mat4, Point3, ShearAxes,
    Transform, Vec3,
};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// The 45° rotation about the line through the origin and (1, 2, 3) with the fixed point
/// (4, 5, 6), computed independently with 40-digit decimal arithmetic and rounded to f64.
const LECTURE_C_ROWS: [[f64; 4]; 3] = [
    [0.7280277253875084, -0.525104821111919, 0.4407273056121099, 1.0690493703369022],
    [0.6087885979157627, 0.7907905579903911, -0.06345657129884827, -1.0083677538219162],
    [-0.3152016404063446, 0.31450790171037896, 0.8953952789951956, 0.31589537910231014],
];

fn lecture_c_expected() -> DMat4 {
    let r = LECTURE_C_ROWS;
    DMat4::from_rows([r[0], r[1], r[2], [0.0, 0.0, 0.0, 1.0]])
}

#[test]
fn lecture_example_c_equals_t_r_t_in_f64() {
    let p0 = DVec3::new(4.0, 5.0, 6.0);
    let c = DTransform::translation(p0)
        * DTransform::try_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 45f64.to_radians()).unwrap()
        * DTransform::translation(-p0);
    assert_abs_diff_eq!(c.matrix(), lecture_c_expected(), epsilon = 4e-15);
    // The fixed point and the whole axis through it stay put.
    assert_abs_diff_eq!(c * DPoint3::new(4.0, 5.0, 6.0), DPoint3::new(4.0, 5.0, 6.0), epsilon = 1e-14);
    assert_abs_diff_eq!(c * DPoint3::new(6.0, 9.0, 12.0), DPoint3::new(6.0, 9.0, 12.0), epsilon = 1e-14);
    // The same as the one-call form.
    let about = DTransform::try_rotation_about(
        DVec3::new(1.0, 2.0, 3.0),
        45f64.to_radians(),
        DPoint3::new(4.0, 5.0, 6.0),
    )
    .unwrap();
    assert_eq!(about.matrix(), c.matrix());
}

#[test]
fn lecture_example_c_in_f32() {
    let p0 = Vec3::new(4.0, 5.0, 6.0);
    let c = Transform::translation(p0)
        * Transform::try_from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 45f32.to_radians()).unwrap()
        * Transform::translation(-p0);
    let expected: Mat4 = lecture_c_expected().cast();
    assert_abs_diff_eq!(c.matrix(), expected, epsilon = 1e-6);
    // Its stored inverse undoes it without a general inversion.
    assert_abs_diff_eq!(c.matrix() * c.inverse_matrix(), Mat4::IDENTITY, epsilon = 1e-6);
}

#[test]
fn lecture_example_c_by_all_three_routes() {
    let u = DVec3::new(1.0, 2.0, 3.0);
    let theta = 45f64.to_radians();
    let t = DMat4::from_translation(DVec3::new(4.0, 5.0, 6.0));
    let t_inv = DMat4::from_translation(DVec3::new(-4.0, -5.0, -6.0));
    let routes = [
        AxisAlignment::try_new(u).unwrap().rotation(theta),
        DMat4::from_mat3(try_rodrigues_matrix(u, theta).unwrap()),
        DQuat::try_from_axis_angle(u, theta).unwrap().to_mat4(),
    ];
    for r in routes {
        assert_abs_diff_eq!(t * r * t_inv, lecture_c_expected(), epsilon = 4e-15);
    }
}

#[test]
fn lecture_change_of_basis_a_equals_mt_b() {
    // u1 = v1 + v2, u2 = −v1 + v2, u3 = 2 v3: M has these as rows.
    let m = DMat3::from_rows([[1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], [0.0, 0.0, 2.0]]);
    let basis = frames3d::DBasis3::try_new(m.row(0), m.row(1), m.row(2)).unwrap();
    assert_eq!(basis.matrix(), m);
    let b = DVec3::new(3.0, 1.0, 0.5);
    let a = m.transpose() * b; // a = Mᵀ b
    assert_eq!(basis.vector(b.to_array()), a);
    assert_eq!(basis.coordinates(a), b.to_array()); // b = (Mᵀ)⁻¹ a
}

#[test]
fn lecture_change_of_frames_homogeneous() {
    // Q0 = 1 v1 + 2 v2 + 3 v3 + P0, basis rotated 90° about z.
    let f = DFrame::try_new(DVec3::Y, -DVec3::X, DVec3::Z, DPoint3::new(1.0, 2.0, 3.0)).unwrap();
    let m = f.matrix();
    assert_eq!(
        m.to_rows(),
        [[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [1.0, 2.0, 3.0, 1.0]]
    );
    // A point b = (1, 0, 0, 1) in the new frame is Q0 + u1 in the old one: a = Mᵀ b.
    let b = DVec4::new(1.0, 0.0, 0.0, 1.0);
    let a = m.transpose() * b;
    assert_eq!(a, DVec4::new(1.0, 3.0, 3.0, 1.0));
    assert_eq!(f.change_to_parent(b), a);
    assert_eq!(f.change_to_local(a), b);
    // A vector (w = 0) ignores the origin.
    assert_eq!(f.change_to_parent(DVec4::new(1.0, 0.0, 0.0, 0.0)), DVec4::new(0.0, 1.0, 0.0, 0.0));
}

#[test]
fn lecture_affine_maps_preserve_line_segments() {
    let m = DTransform::try_rotation_about(DVec3::new(1.0, -2.0, 0.5), 0.7, DPoint3::new(3.0, 1.0, -1.0))
        .unwrap()
        * DTransform::try_scaling(2.0, -1.0, 0.5).unwrap()
        * DTransform::try_shear(ShearAxes::YByZ, 0.3).unwrap();
    let (p0, p1) = (DPoint3::new(1.0, 2.0, 3.0), DPoint3::new(-4.0, 0.5, 2.0));
    for alpha in [0.0, 0.25, 0.5, 0.9, 1.0] {
        let on_segment = m * p0.lerp(p1, alpha);
        let mapped = (m * p0).lerp(m * p1, alpha);
        assert_abs_diff_eq!(on_segment, mapped, epsilon = 1e-13);
    }
}

#[test]
fn lecture_translation_and_its_inverse() {
    let t = Transform::translation(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(t * Point3::new(1.0, 1.0, 1.0), Point3::new(2.0, 3.0, 4.0)); // x' = x + αx …
    assert_eq!(t.matrix().to_rows()[0], [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(t.inverse_matrix(), Transform::translation(Vec3::new(-1.0, -2.0, -3.0)).matrix());
}

#[test]
fn lecture_plane_rotation_from_polar_coordinates() {
    // x = ρ cos φ, y = ρ sin φ, rotated by θ: (ρ cos(φ+θ), ρ sin(φ+θ)).
    let (rho, phi, theta) = (2.0f64, 0.3f64, 1.1f64);
    let p = DPoint3::new(rho * phi.cos(), rho * phi.sin(), 0.0);
    let q = DTransform::rotation_z(theta) * p;
    assert_abs_diff_eq!(
        q,
        DPoint3::new(rho * (phi + theta).cos(), rho * (phi + theta).sin(), 0.0),
        epsilon = 1e-15
    );
}

#[test]
fn lecture_rotations_follow_the_right_hand_rule() {
    let r = |t: DTransform| t * DVec3::X;
    assert_abs_diff_eq!(r(DTransform::rotation_z(FRAC_PI_2)), DVec3::Y, epsilon = 1e-16);
    assert_abs_diff_eq!(DTransform::rotation_x(FRAC_PI_2) * DVec3::Y, DVec3::Z, epsilon = 1e-16);
    assert_abs_diff_eq!(DTransform::rotation_y(FRAC_PI_2) * DVec3::Z, DVec3::X, epsilon = 1e-16);
}

#[test]
fn lecture_rotation_inverse_is_minus_theta_and_transpose() {
    for theta in [0.1, 1.0, 2.5, -3.0] {
        for (r, r_neg) in [
            (DMat4::from_rotation_x(theta), DMat4::from_rotation_x(-theta)),
            (DMat4::from_rotation_y(theta), DMat4::from_rotation_y(-theta)),
            (DMat4::from_rotation_z(theta), DMat4::from_rotation_z(-theta)),
        ] {
            assert_eq!(r.transpose(), r_neg);
            assert_abs_diff_eq!(r * r_neg, DMat4::IDENTITY, epsilon = 1e-15);
        }
    }
}

#[test]
fn lecture_scaling_and_its_inverse() {
    let s = DTransform::try_scaling(2.0, 4.0, 8.0).unwrap();
    assert_eq!(s * DPoint3::new(1.0, 1.0, 1.0), DPoint3::new(2.0, 4.0, 8.0));
    assert_eq!(s.inverse_matrix(), DTransform::try_scaling(0.5, 0.25, 0.125).unwrap().matrix());
    // Uniform scaling keeps shape: angles between vectors are unchanged.
    let u = DTransform::try_uniform_scaling(3.0).unwrap();
    let (a, b) = (DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, 1.0, 1.0));
    let cos = |a: DVec3, b: DVec3| a.dot(b) / (a.length() * b.length());
    assert_abs_diff_eq!(cos(u * a, u * b), cos(a, b), epsilon = 1e-15);
}

#[test]
fn lecture_shear_hx_and_its_inverse() {
    let theta = 1.0f64;
    let h = DTransform::try_shear_x(theta).unwrap();
    let cot = theta.cos() / theta.sin();
    assert_eq!(h * DPoint3::new(0.0, 1.0, 0.0), DPoint3::new(cot, 1.0, 0.0)); // x' = x + cot θ · y
    // Hx⁻¹(θ) = Hx(−θ): correct in the lecture.
    assert_eq!(h.inverse_matrix(), DTransform::try_shear_x(-theta).unwrap().matrix());
}

#[test]
fn lecture_spincube_display_is_rx_ry_rz() {
    // display(): glRotatef(θ0, x) glRotatef(θ1, y) glRotatef(θ2, z) gives Rx Ry Rz, which
    // is Euler order XYZ.
    let (a, b, c) = (0.3f64, -1.2, 2.0);
    let m = DMat3::from_euler(frames3d::EulerOrder::XYZ, a, b, c);
    assert_abs_diff_eq!(
        DMat4::from_mat3(m),
        DMat4::from_rotation_x(a) * DMat4::from_rotation_y(b) * DMat4::from_rotation_z(c),
        epsilon = 1e-15
    );
}

#[test]
fn lecture_quaternion_units_and_product() {
    let (i, j, k) = (
        DQuat::from_wxyz(0.0, 1.0, 0.0, 0.0),
        DQuat::from_wxyz(0.0, 0.0, 1.0, 0.0),
        DQuat::from_wxyz(0.0, 0.0, 0.0, 1.0),
    );
    let minus_one = DQuat::from_wxyz(-1.0, 0.0, 0.0, 0.0);
    assert_eq!(i * i, minus_one);
    assert_eq!(j * j, minus_one);
    assert_eq!(k * k, minus_one);
    assert_eq!(i * j, k);
    assert_eq!(j * i, -k);
    assert_eq!(j * k, i);
    assert_eq!(k * j, -i);
    assert_eq!(k * i, j);
    assert_eq!(i * k, -j);
    // ab = (q0 p0 − q·p, q0 p + p0 q + q × p)
    let (a, b) = (DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0), DQuat::from_wxyz(-2.0, 0.5, 1.0, -1.0));
    let (q0, q, p0, p) = (a.w, a.vector(), b.w, b.vector());
    let expected = DQuat::from_scalar_vector(q0 * p0 - q.dot(p), p * q0 + q * p0 + q.cross(p));
    assert_eq!(a * b, expected);
    assert_eq!(a + b, DQuat::from_wxyz(-1.0, 2.5, 4.0, 3.0));
    assert_eq!(a.length(), 30f64.sqrt());
}

#[test]
fn lecture_quaternion_expansion_and_rodrigues_form() {
    // The lecture's expansion of the conjugation and its simplification are right, for r p r⁻¹.
    let v = DVec3::new(1.0, -2.0, 2.0).try_normalize().unwrap();
    let p = DVec3::new(0.3, 1.0, -0.7);
    let theta = 2.2f64;
    let (s, c) = (theta / 2.0).sin_cos();
    let expansion =
        p * (c * c) + v * (s * s * v.dot(p)) + v.cross(p) * (2.0 * s * c) + v.cross(v.cross(p)) * (s * s);
    let rodrigues_form = rodrigues_rotate(p, v, theta);
    let r = DQuat::try_from_axis_angle(v, theta).unwrap();
    let conj = r.try_sandwich(p).unwrap();
    assert_abs_diff_eq!(expansion, conj, epsilon = 1e-15);
    assert_abs_diff_eq!(rodrigues_form, conj, epsilon = 1e-15);
    // Identity (1): p = (v·p) v − v × (v × p).
    assert_abs_diff_eq!(v * v.dot(p) - v.cross(v.cross(p)), p, epsilon = 1e-15);
    // r⁻¹ = (cos θ/2, −sin θ/2 v) for the unit r.
    assert_abs_diff_eq!(r.try_inverse().unwrap(), DQuat::from_scalar_vector(c, v * -s), epsilon = 1e-16);
}

// ---------------------------------------------------------------------------------------------
// Where the lecture is wrong.

/// The lecture prints `Ry(θy) = [[d, 0, αx], [0, 1, 0], [−αx, 0, d]]` right after stating
/// `cos θy = d, sin θy = −αx`. Put into `Ry(θ) = [[c, 0, s], [0, 1, 0], [−s, 0, c]]` those give
/// `[[d, 0, −αx], [0, 1, 0], [αx, 0, d]]`: the printed matrix has the signs of αx swapped, and
/// does not take `Rx(θx) u = (αx, 0, d)` onto the z axis.
#[test]
fn lecture_mistake_ry_alignment_signs() {
    let u = DVec3::new(1.0, 2.0, 3.0).try_normalize().unwrap();
    let a = AxisAlignment::try_new(u).unwrap();
    let in_xz_plane = a.rx * u.to_homogeneous();
    assert_abs_diff_eq!(in_xz_plane, DVec4::new(u.x, 0.0, a.d, 0.0), epsilon = 1e-15);

    let (d, ax) = (a.d, u.x);
    let printed =
        DMat4::from_rows([[d, 0.0, ax, 0.0], [0.0, 1.0, 0.0, 0.0], [-ax, 0.0, d, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    let wrong = printed * in_xz_plane;
    assert!((wrong.x - 2.0 * d * ax).abs() < 1e-15, "the printed matrix sends x to 2·d·αx, not 0");
    assert!(wrong.x.abs() > 0.3);

    let z = a.ry * in_xz_plane;
    assert_abs_diff_eq!(z, DVec4::new(0.0, 0.0, 1.0, 0.0), epsilon = 1e-15);
    assert_eq!(a.ry.to_rows()[0], [d, 0.0, -ax, 0.0]);
    assert_eq!(a.ry.to_rows()[2], [ax, 0.0, d, 0.0]);

    // With the printed matrix, the lecture's product is not a rotation about u at all.
    let theta = 0.9;
    let with_printed =
        a.rx.transpose() * printed.transpose() * DMat4::from_rotation_z(theta) * printed * a.rx;
    assert!(
        (with_printed * u.to_homogeneous() - u.to_homogeneous()).dot(DVec4::new(1.0, 1.0, 1.0, 0.0)).abs()
            > 0.1
    );
}

/// The lecture gives `a⁻¹ = (1/|a|)(q0, −q)`. Then `a a⁻¹ = |a|`, which is 1 only for unit
/// quaternions. The inverse is `(q0, −q)/|a|²`.
#[test]
fn lecture_mistake_quaternion_inverse_normalisation() {
    let a = DQuat::from_wxyz(1.0, 1.0, 1.0, 1.0); // |a| = 2
    let lecture_inverse = a.conjugate() * (1.0 / a.length());
    assert_eq!(a * lecture_inverse, DQuat::from_wxyz(2.0, 0.0, 0.0, 0.0));
    assert_eq!(a * a.try_inverse().unwrap(), DQuat::IDENTITY);
    assert_eq!(a.try_inverse().unwrap() * a, DQuat::IDENTITY);
}

/// The lecture claims `p' = r⁻¹ p r` with `r = (cos θ/2, sin θ/2 v)`. That rotates by −θ,
/// against the right-hand rule it states for Rx, Ry, Rz — and its own expansion of the product
/// (`… + 2 sin θ/2 cos θ/2 (v × p) …`) is that of `r p r⁻¹`.
#[test]
fn lecture_mistake_conjugation_order() {
    let r = DQuat::try_from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
    let p = DQuat::pure(DVec3::X);
    let lecture = r.try_inverse().unwrap() * p * r;
    let correct = r * p * r.try_inverse().unwrap();
    assert_abs_diff_eq!(lecture.vector(), -DVec3::Y, epsilon = 1e-15); // turned clockwise
    assert_abs_diff_eq!(correct.vector(), DVec3::Y, epsilon = 1e-15); // counter-clockwise, like Rz
    assert_abs_diff_eq!(r.rotate_vector(DVec3::X), DVec3::Y, epsilon = 1e-15);
    assert_abs_diff_eq!(DMat4::from_mat3(r.to_mat3()), DMat4::from_rotation_z(FRAC_PI_2), epsilon = 1e-15);
}

/// The lecture divides by `d = √(αy² + αz²)` and never says what happens when `d = 0`, i.e.
/// when the axis is the x axis itself. Then `u` already lies in the plane y = 0: `Rx(θx)` is
/// the identity, `Ry(θy)` with `sin θy = −αx` turns x onto z, and the rotation is `Rx(±θ)`.
#[test]
fn lecture_mistake_degenerate_axis_along_x() {
    for sign in [1.0, -1.0] {
        let u = DVec3::new(sign * 3.0, 0.0, 0.0);
        let a = AxisAlignment::try_new(u).unwrap();
        assert_eq!(a.d, 0.0);
        assert_eq!(a.rx, DMat4::IDENTITY);
        assert!(a.rotation(0.8).is_finite());
        assert_abs_diff_eq!(a.rotation(0.8), DMat4::from_rotation_x(sign * 0.8), epsilon = 1e-15);
        assert_abs_diff_eq!(
            DTransform::try_from_axis_angle(u, 0.8).unwrap().matrix(),
            DMat4::from_rotation_x(sign * 0.8),
            epsilon = 1e-15
        );
    }
    // The naive cos θx = αz/d gives NaN there.
    let naive = 0.0f64 / 0.0f64.hypot(0.0);
    assert!(naive.is_nan());
}

/// The lecture assumes `|u| = 1` for the alignment (`cos θy = d` is a cosine only then), but its
/// OpenGL example passes (1, 2, 3), which has length √14. OpenGL normalises; so does frames.
#[test]
fn lecture_mistake_example_axis_is_not_unit() {
    let raw = DVec3::new(1.0, 2.0, 3.0);
    let d_raw = (raw.y * raw.y + raw.z * raw.z).sqrt();
    assert!(d_raw > 1.0, "d = √13 cannot be cos θy");
    let unit = raw.try_normalize().unwrap();
    assert_abs_diff_eq!(
        DTransform::try_from_axis_angle(raw, 0.5).unwrap().matrix(),
        DTransform::try_from_axis_angle(unit, 0.5).unwrap().matrix(),
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        AxisAlignment::try_new(raw).unwrap().rotation(0.5),
        AxisAlignment::try_new(unit).unwrap().rotation(0.5),
        epsilon = 1e-15
    );
}

/// The lecture defines the shear by `x' = x + (cot θ) y` and then says "for some scalar a",
/// a scalar that appears nowhere else; and it never mentions that θ = 0 (or any multiple of π)
/// makes the cotangent infinite. frames has both forms: `shear_x(θ)` with `k = cot θ`, and the
/// general `shear(XByY, k)`; θ = 0 is an error.
#[test]
fn lecture_mistake_shear_scalar_and_infinite_cotangent() {
    let theta = FRAC_PI_4 / 2.0;
    let k = theta.cos() / theta.sin();
    assert_eq!(
        DTransform::try_shear_x(theta).unwrap().matrix(),
        DTransform::try_shear(ShearAxes::XByY, k).unwrap().matrix()
    );
    assert_eq!(DTransform::try_shear_x(0.0), Err(Error::InfiniteShear));
    // At θ = π/2 the shear is (to rounding) the identity.
    assert_abs_diff_eq!(
        DTransform::try_shear_x(FRAC_PI_2).unwrap().matrix(),
        DMat4::IDENTITY,
        epsilon = 1e-16
    );
    // Near π it is huge but finite, and still exactly invertible.
    let h = DTransform::try_shear_x(PI).unwrap();
    assert!(h.matrix()[(0, 1)] < -1e15);
    assert_eq!(h.inverse_matrix()[(0, 1)], -h.matrix()[(0, 1)]);
}
