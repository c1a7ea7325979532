//! The `mint` feature: conversions both ways, bit for bit, and `IntoMint` for APIs that take
//! `impl Into<mint::…>`.
#![cfg(feature = "mint")]

use frames3d::{DMat4, DQuat, Mat3, Mat4, Normal3, Point3, Quat, Vec3, Vec3A, Vec4};
use proptest::prelude::*;

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn takes_vector(v: impl Into<mint::Vector3<f32>>) -> [f32; 3] {
    let v = v.into();
    [v.x, v.y, v.z]
}

proptest! {
    #[test]
    fn conversions_keep_every_bit(a in prop::array::uniform16(any::<u32>().prop_map(f32::from_bits))) {
        let v = Vec3::new(a[0], a[1], a[2]);
        let m: mint::Vector3<f32> = v.into();
        prop_assert_eq!(bits(&[m.x, m.y, m.z]), bits(&v.to_array()));
        prop_assert_eq!(bits(&Vec3::from(m).to_array()), bits(&v.to_array()));
        let va = Vec3A::from(v);
        prop_assert_eq!(bits(&Vec3A::from(mint::Vector3::from(va)).to_array()), bits(&v.to_array()));
        prop_assert_eq!(takes_vector(va).map(f32::to_bits), v.to_array().map(f32::to_bits));
        let p = Point3::new(a[3], a[4], a[5]);
        prop_assert_eq!(bits(&Point3::from(mint::Point3::from(p)).to_array()), bits(&p.to_array()));
        let pa = frames3d::Point3A::from(p);
        prop_assert_eq!(bits(&frames3d::Point3A::from(mint::Point3::from(pa)).to_array()), bits(&p.to_array()));
        let n = Normal3::new(a[6], a[7], a[8]);
        prop_assert_eq!(bits(&Normal3::from(mint::Vector3::from(n)).to_array()), bits(&n.to_array()));
        let v4 = Vec4::new(a[0], a[1], a[2], a[3]);
        prop_assert_eq!(bits(&Vec4::from(mint::Vector4::from(v4)).to_array()), bits(&v4.to_array()));
        let q = Quat::from_xyzw(a[0], a[1], a[2], a[3]);
        let mq = mint::Quaternion::from(q);
        prop_assert_eq!(bits(&[mq.v.x, mq.v.y, mq.v.z, mq.s]), bits(&q.to_array()));
        prop_assert_eq!(bits(&Quat::from(mq).to_array()), bits(&q.to_array()));
        let m3 = Mat3::from_cols_array(&core::array::from_fn(|i| a[i]));
        let c3 = mint::ColumnMatrix3::from(m3);
        prop_assert_eq!(bits(&[c3.y.x, c3.y.y, c3.y.z]), bits(&m3.to_cols_array()[3..6]));
        prop_assert_eq!(bits(&Mat3::from(c3).to_cols_array()), bits(&m3.to_cols_array()));
        let m4 = Mat4::from_cols_array(&a);
        let c4 = mint::ColumnMatrix4::from(m4);
        prop_assert_eq!(bits(&[c4.w.x, c4.w.y, c4.w.z, c4.w.w]), bits(&m4.to_cols_array()[12..]));
        prop_assert_eq!(bits(&Mat4::from(c4).to_cols_array()), bits(&m4.to_cols_array()));
        prop_assert_eq!(bits(&takes_vector(v)), bits(&v.to_array()));
    }
}

#[test]
fn f64_too() {
    let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9);
    assert_eq!(DQuat::from(mint::Quaternion::from(q)), q);
    let m = DMat4::from_cols_array(&core::array::from_fn(|i| i as f64));
    assert_eq!(DMat4::from(mint::ColumnMatrix4::from(m)), m);
}
