//! The `glam` feature: conversions both ways keep every bit, mean the same (a converted matrix
//! maps a converted point to the converted image), and a singular glam affine map is refused.
#![cfg(feature = "glam")]

use frames3d::{
    Affine3A, DAffine3, DMat3, DMat4, DQuat, DTransform, DVec3, Error, Mat3, Mat4, Normal3, Point3, Quat,
    Transform, Vec3, Vec4,
};
use proptest::prelude::*;

fn bits32(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn bits64(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

proptest! {
    #[test]
    fn f32_round_trips(a in prop::array::uniform16(any::<u32>().prop_map(f32::from_bits))) {
        let v = Vec3::new(a[0], a[1], a[2]);
        prop_assert_eq!(bits32(&Vec3::from(glam::Vec3::from(v)).to_array()), bits32(&v.to_array()));
        prop_assert_eq!(bits32(&Vec3::from(glam::Vec3A::from(v)).to_array()), bits32(&v.to_array()));
        let va = frames3d::Vec3A::from(v);
        prop_assert_eq!(bits32(&frames3d::Vec3A::from(glam::Vec3A::from(va)).to_array()), bits32(&v.to_array()));
        prop_assert_eq!(bits32(&glam::Vec3A::from(va).to_array()), bits32(&v.to_array()));
        let pa = frames3d::Point3A::new(a[3], a[4], a[5]);
        prop_assert_eq!(bits32(&frames3d::Point3A::from(glam::Vec3A::from(pa)).to_array()), bits32(&pa.to_array()));
        let p = Point3::new(a[3], a[4], a[5]);
        prop_assert_eq!(bits32(&Point3::from(glam::Vec3::from(p)).to_array()), bits32(&p.to_array()));
        let n = Normal3::new(a[6], a[7], a[8]);
        prop_assert_eq!(bits32(&Normal3::from(glam::Vec3::from(n)).to_array()), bits32(&n.to_array()));
        let v4 = Vec4::new(a[0], a[1], a[2], a[3]);
        prop_assert_eq!(bits32(&Vec4::from(glam::Vec4::from(v4)).to_array()), bits32(&v4.to_array()));
        let q = Quat::from_xyzw(a[0], a[1], a[2], a[3]);
        prop_assert_eq!(bits32(&glam::Quat::from(q).to_array()), bits32(&q.to_array()));
        prop_assert_eq!(bits32(&Quat::from(glam::Quat::from(q)).to_array()), bits32(&q.to_array()));
        let m3 = Mat3::from_cols_array(&core::array::from_fn(|i| a[i]));
        prop_assert_eq!(bits32(&glam::Mat3::from(m3).to_cols_array()), bits32(&m3.to_cols_array()));
        prop_assert_eq!(bits32(&Mat3::from(glam::Mat3::from(m3)).to_cols_array()), bits32(&m3.to_cols_array()));
        let m4 = Mat4::from_cols_array(&a);
        prop_assert_eq!(bits32(&glam::Mat4::from(m4).to_cols_array()), bits32(&m4.to_cols_array()));
        prop_assert_eq!(bits32(&Mat4::from(glam::Mat4::from(m4)).to_cols_array()), bits32(&m4.to_cols_array()));
    }

    #[test]
    fn f64_round_trips(a in prop::array::uniform16(any::<u64>().prop_map(f64::from_bits))) {
        let v = DVec3::new(a[0], a[1], a[2]);
        prop_assert_eq!(bits64(&DVec3::from(glam::DVec3::from(v)).to_array()), bits64(&v.to_array()));
        let q = DQuat::from_xyzw(a[0], a[1], a[2], a[3]);
        prop_assert_eq!(bits64(&DQuat::from(glam::DQuat::from(q)).to_array()), bits64(&q.to_array()));
        let m3 = DMat3::from_cols_array(&core::array::from_fn(|i| a[i]));
        prop_assert_eq!(bits64(&DMat3::from(glam::DMat3::from(m3)).to_cols_array()), bits64(&m3.to_cols_array()));
        let m4 = DMat4::from_cols_array(&a);
        prop_assert_eq!(bits64(&DMat4::from(glam::DMat4::from(m4)).to_cols_array()), bits64(&m4.to_cols_array()));
    }

    /// The converted transform means the same map: glam's image of the converted point is
    /// the converted image (within rounding: the two libraries sum products differently).
    #[test]
    fn transforms_mean_the_same(axis in prop::array::uniform3(-1.0f32..1.0), angle in -3.0f32..3.0, d in prop::array::uniform3(-10.0f32..10.0), p in prop::array::uniform3(-10.0f32..10.0)) {
        let Ok(r) = Transform::try_from_axis_angle(Vec3::from_array(axis), angle) else { return Ok(()) };
        let t = Transform::translation(Vec3::from_array(d)) * r;
        let g = glam::Affine3A::from(t);
        let want = t * Point3::from_array(p);
        let got = Point3::from(g.transform_point3(glam::Vec3::from_array(p)));
        prop_assert!((got - want).length() < 1e-4, "{got:?} vs {want:?}");
        let back = Transform::try_from(g).unwrap();
        prop_assert_eq!(bits32(&back.matrix().to_cols_array()), bits32(&t.matrix().to_cols_array()));
        prop_assert_eq!(bits32(&glam::Mat4::from(t).to_cols_array()), bits32(&t.matrix().to_cols_array()));
        // `Affine3A` both ways by `From`, bit for bit, in both precisions.
        let a = Affine3A::from(t);
        prop_assert_eq!(glam::Affine3A::from(a), g);
        prop_assert_eq!(bits32(&Affine3A::from(g).matrix().to_cols_array()), bits32(&a.matrix().to_cols_array()));
        let da = DAffine3::from(DTransform::from(t.cast::<f64>()));
        let dg = glam::DAffine3::from(da);
        prop_assert_eq!(bits64(&DAffine3::from(dg).matrix().to_cols_array()), bits64(&da.matrix().to_cols_array()));
        prop_assert_eq!(bits64(&glam::DMat4::from(dg).to_cols_array()), bits64(&da.matrix().to_cols_array()));
    }
}

#[test]
fn a_singular_affine_map_is_refused() {
    let flat = glam::Affine3A::from_scale(glam::Vec3::new(1.0, 0.0, 1.0));
    assert_eq!(Transform::try_from(flat).unwrap_err(), Error::Singular);
    let flat = glam::DAffine3::from_scale(glam::DVec3::new(1.0, 0.0, 1.0));
    assert_eq!(DTransform::try_from(flat).unwrap_err(), Error::Singular);
}
