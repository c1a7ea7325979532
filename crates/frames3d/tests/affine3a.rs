//! `Affine3A`, the affine map without its inverse: the same bits as a `Transform` built alike
//! (the same kernels), the inverse as `Mat4::try_inverse_affine` computes it, glam's size, and
//! errors where a map cannot be built.

use frames3d::typed;
use frames3d::{
    Affine3A, DAffine3, DMat4, DPoint3, DTransform, DVec3, Error, Mat3, Mat4, Point3, Quat, Transform, Vec3,
};
use proptest::prelude::*;

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn bits64(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// A random affine map, as a `Transform` (scale factors down to 2⁻²⁰ and up to 2²⁰, any
/// rotation, shifts up to 10⁶).
fn transform() -> impl Strategy<Value = Transform> {
    let scale = prop::array::uniform3((-20i32..=20, any::<bool>()))
        .prop_map(|s| Vec3::from_array(s.map(|(e, neg)| if neg { -(2f32.powi(e)) } else { 2f32.powi(e) })));
    let quat =
        prop::array::uniform4(-1.0f32..1.0).prop_filter("a rotation", |q| q.iter().any(|v| v.abs() > 0.1));
    (scale, quat, prop::array::uniform3(-1e6f32..1e6)).prop_filter_map("representable", |(s, q, d)| {
        Transform::try_from_scale_rotation_translation(s, Quat::from_array(q), Vec3::from_array(d)).ok()
    })
}

proptest! {
    #[test]
    fn applies_and_composes_with_the_bits_of_a_transform(t in transform(), u in transform(),
                                                         p in prop::array::uniform3(-1e3f32..1e3)) {
        let (a, b) = (Affine3A::from(t), Affine3A::from(u));
        prop_assert_eq!(bits(&(a * Point3::from_array(p)).to_array()), bits(&(t * Point3::from_array(p)).to_array()));
        prop_assert_eq!(bits(&(a * Vec3::from_array(p)).to_array()), bits(&(t * Vec3::from_array(p)).to_array()));
        prop_assert_eq!(bits(&(a * b).matrix().to_cols_array()), bits(&(t * u).matrix().to_cols_array()));
        prop_assert_eq!(bits(&a.then(b).matrix().to_cols_array()), bits(&t.then(u).matrix().to_cols_array()));
        // The batch kernel, arrays and typed points.
        let pts = [p, [p[1], p[2], p[0]], [0.0; 3], [1.0, -2.0, 3.0]];
        let mut out = [[0.0; 3]; 4];
        prop_assert_eq!(a.transform_points(&pts, &mut out), 4);
        let mut typed_out = [Point3::ORIGIN; 4];
        a.transform_point_slice(&pts.map(Point3::from_array), &mut typed_out);
        let mut in_place = pts;
        a.transform_points_in_place(&mut in_place);
        for k in 0..4 {
            let one = (a * Point3::from_array(pts[k])).to_array();
            prop_assert_eq!(bits(&out[k]), bits(&one));
            prop_assert_eq!(bits(&typed_out[k].to_array()), bits(&one));
            prop_assert_eq!(bits(&in_place[k]), bits(&one));
        }
    }

    /// The inverse is `Mat4::try_inverse_affine`'s, bit for bit, and close to the exact
    /// inverse the `Transform` carries (within the stated 16·κ·ε; κ ≤ 2⁴⁰ here, so checked
    /// against a looser absolute residual on the image of a point).
    #[test]
    fn the_inverse_is_the_checked_affine_inverse(t in transform(), p in prop::array::uniform3(-1.0f32..1.0)) {
        let a = Affine3A::from(t);
        let inv = a.try_inverse();
        prop_assert_eq!(inv.map(|i| bits(&i.matrix().to_cols_array())),
                        t.matrix().try_inverse_affine().map(|m| bits(&m.to_cols_array())));
        if let Ok(inv) = inv {
            let q = Point3::from_array(p);
            let exact = t.inverse().matrix();
            let scale = exact.to_cols_array().iter().fold(0.0f32, |m, v| m.max(v.abs())).max(1.0);
            let back = inv * (a * q);
            let want = t.inverse() * (t * q);
            prop_assert!((back - want).length() <= 1e-2 * scale * (1.0 + (a * q).to_vector().length()),
                         "{:?} against {:?}", back, want);
        }
    }

    #[test]
    fn f64_maps_match_f64_transforms(t in transform(), p in prop::array::uniform3(-1e3f64..1e3)) {
        let t: DTransform = t.cast();
        let a = DAffine3::from(t);
        let p = DPoint3::from_array(p);
        prop_assert_eq!(bits64(&(a * p).to_array()), bits64(&(t * p).to_array()));
        prop_assert_eq!(bits64(&(a * a).matrix().to_cols_array()), bits64(&(t * t).matrix().to_cols_array()));
        prop_assert_eq!(a.try_inverse().map(|i| bits64(&i.matrix().to_cols_array())),
                        t.matrix().try_inverse_affine().map(|m| bits64(&m.to_cols_array())));
    }

    /// Back to a `Transform`: the same matrix, with the inverse computed.
    #[test]
    fn converts_to_a_transform_and_back(t in transform()) {
        let a = Affine3A::from(t);
        let back = Transform::try_from(a).unwrap();
        prop_assert_eq!(bits(&back.matrix().to_cols_array()), bits(&t.matrix().to_cols_array()));
        prop_assert_eq!(Affine3A::from(back), a);
    }
}

#[test]
fn the_constructors_build_the_transforms_matrices() {
    let axis = Vec3::new(1.0, 2.0, 3.0);
    let q = Quat::from_rotation_y(0.3);
    let d = Vec3::new(4.0, 5.0, 6.0);
    let pairs: [(Affine3A, Mat4); 8] = [
        (Affine3A::IDENTITY, Mat4::IDENTITY),
        (Affine3A::translation(d), Transform::translation(d).matrix()),
        (Affine3A::rotation_x(0.5), Transform::rotation_x(0.5).matrix()),
        (Affine3A::rotation_y(0.5), Transform::rotation_y(0.5).matrix()),
        (Affine3A::rotation_z(0.5), Transform::rotation_z(0.5).matrix()),
        (Affine3A::from_axis_angle(axis, 0.7), Transform::from_axis_angle(axis, 0.7).matrix()),
        (Affine3A::try_from_quat(q).unwrap(), Transform::try_from_quat(q).unwrap().matrix()),
        (
            Affine3A::try_from_scale_rotation_translation(Vec3::new(2.0, 3.0, 4.0), q, d).unwrap(),
            Mat4::from_scale_rotation_translation(Vec3::new(2.0, 3.0, 4.0), q, d),
        ),
    ];
    for (i, (a, m)) in pairs.iter().enumerate() {
        assert_eq!(bits(&a.matrix().to_cols_array()), bits(&m.to_cols_array()), "constructor {i}");
        assert!(a.matrix().is_affine(), "constructor {i}");
    }
    let a = Affine3A::from_mat3_translation(Mat3::from_rotation_z(0.2), d);
    assert_eq!(a.matrix3(), Mat3::from_rotation_z(0.2));
    assert_eq!(a.translation_part(), d);
    assert_eq!(
        Affine3A::from_scale(Vec3::new(2.0, 0.0, 1.0)).matrix(),
        Mat4::from_scale(Vec3::new(2.0, 0.0, 1.0))
    );
}

#[test]
fn what_cannot_be_built_or_inverted_is_an_error() {
    let mut m = Mat4::IDENTITY.to_cols_array();
    m[3] = 1e-30; // row 3, column 0: not affine, however little
    assert_eq!(Affine3A::try_from_matrix(Mat4::from_cols_array(&m)), Err(Error::NotAffine));
    assert_eq!(Affine3A::try_from_matrix(Mat4::ZERO), Err(Error::NotAffine));
    assert_eq!(Affine3A::try_from_quat(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Err(Error::ZeroQuaternion));
    assert_eq!(Affine3A::try_from_quat(Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0)), Err(Error::NonFinite));
    assert_eq!(Affine3A::try_from_axis_angle(Vec3::ZERO, 1.0), Err(Error::ZeroAxis));
    let nan = Vec3::new(f32::NAN, 1.0, 1.0);
    assert_eq!(
        Affine3A::try_from_scale_rotation_translation(nan, Quat::IDENTITY, Vec3::ZERO),
        Err(Error::NonFinite)
    );
    assert_eq!(
        Affine3A::try_from_scale_rotation_translation(Vec3::ONE, Quat::IDENTITY, nan),
        Err(Error::NonFinite)
    );
    assert_eq!(Affine3A::from_axis_angle(Vec3::ZERO, 1.0), Affine3A::IDENTITY);
    assert_eq!(Affine3A::from_scale(Vec3::new(1.0, 0.0, 1.0)).try_inverse(), Err(Error::Singular));
    assert_eq!(Transform::try_from(Affine3A::from_scale(Vec3::ZERO)), Err(Error::Singular));
    // An inverse beyond the range of f32 is an error, not an infinity.
    // (x ↦ 10⁻³⁰x + 10³⁰ has the shift −10⁶⁰ in its inverse.)
    let tiny = Affine3A::translation(Vec3::splat(1e30)) * Affine3A::from_scale(Vec3::splat(1e-30));
    assert_eq!(tiny.try_inverse(), Err(Error::Overflow));
    assert!(DAffine3::try_from_matrix(DMat4::from_translation(DVec3::X)).is_ok());
}

#[test]
fn it_is_the_size_of_glams() {
    assert_eq!((size_of::<Affine3A>(), align_of::<Affine3A>()), (64, 16));
    assert_eq!(size_of::<DAffine3>(), 128);
    assert_eq!(size_of::<Transform>(), 128);
}

#[test]
fn spaces_follow_the_map() {
    enum Body {}
    enum World {}
    let to_world: typed::Affine3A<Body, World> = Affine3A::translation(Vec3::X).with_spaces();
    let p: typed::Point3<World> = to_world * typed::Point3::<Body>::ORIGIN;
    assert_eq!(p.to_array(), [1.0, 0.0, 0.0]);
    let back: typed::Point3<Body> = to_world.try_inverse().unwrap() * p;
    assert_eq!(back.to_array(), [0.0; 3]);
    assert_eq!(format!("{}", Affine3A::IDENTITY), format!("{}", Mat4::IDENTITY));
    assert_eq!(Affine3A::default(), Affine3A::IDENTITY);
    assert!(!Affine3A::translation(Vec3::splat(f32::INFINITY)).is_finite());
}

/// A −0 in the last row is accepted (it equals 0) and stored as +0, so that products, which
/// carry the last row through, give the exact row the scalar code writes.
#[test]
fn a_negative_zero_in_the_last_row_is_stored_as_zero() {
    let mut m = frames3d::Mat4::from_translation(frames3d::Vec3::new(1.0, 2.0, 3.0));
    m.m[0][3] = -0.0;
    m.m[2][3] = -0.0;
    let a = frames3d::Affine3A::try_from_matrix(m).unwrap();
    let t = frames3d::Transform::try_from_matrix(m).unwrap();
    for stored in [a.matrix(), (a * a).matrix(), t.matrix(), t.inverse_matrix(), (t * t).matrix()] {
        let row: Vec<u32> = stored.m.iter().map(|c| c[3].to_bits()).collect();
        assert_eq!(row, [0, 0, 0, 1f32.to_bits()]);
    }
}
