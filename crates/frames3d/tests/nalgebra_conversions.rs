//! The `nalgebra` feature: conversions both ways keep every bit, a converted isometry maps
//! points as nalgebra's does (with its inverse), and a singular affine map is refused.
#![cfg(feature = "nalgebra")]

use frames3d::{DMat4, DQuat, Error, Mat3, Mat4, Normal3, Point3, Quat, Transform, Vec3, Vec4};
use nalgebra as na;
use proptest::prelude::*;

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

proptest! {
    #[test]
    fn round_trips(a in prop::array::uniform16(any::<u32>().prop_map(f32::from_bits))) {
        let v = Vec3::new(a[0], a[1], a[2]);
        prop_assert_eq!(bits(&Vec3::from(na::Vector3::from(v)).to_array()), bits(&v.to_array()));
        let p = Point3::new(a[3], a[4], a[5]);
        let np = na::Point3::from(p);
        prop_assert_eq!(bits(&[np.x, np.y, np.z]), bits(&p.to_array()));
        prop_assert_eq!(bits(&Point3::from(np).to_array()), bits(&p.to_array()));
        let n = Normal3::new(a[6], a[7], a[8]);
        prop_assert_eq!(bits(&Normal3::from(na::Vector3::from(n)).to_array()), bits(&n.to_array()));
        let v4 = Vec4::new(a[0], a[1], a[2], a[3]);
        prop_assert_eq!(bits(&Vec4::from(na::Vector4::from(v4)).to_array()), bits(&v4.to_array()));
        let q = Quat::from_xyzw(a[0], a[1], a[2], a[3]);
        let nq = na::Quaternion::from(q);
        prop_assert_eq!(bits(&[nq.coords[0], nq.coords[1], nq.coords[2], nq.coords[3]]), bits(&q.to_array()));
        prop_assert_eq!(bits(&Quat::from(nq).to_array()), bits(&q.to_array()));
        let m3 = Mat3::from_cols_array(&core::array::from_fn(|i| a[i]));
        prop_assert_eq!(bits(na::Matrix3::from(m3).as_slice()), bits(&m3.to_cols_array()));
        prop_assert_eq!(bits(&Mat3::from(na::Matrix3::from(m3)).to_cols_array()), bits(&m3.to_cols_array()));
        let m4 = Mat4::from_cols_array(&a);
        prop_assert_eq!(bits(na::Matrix4::from(m4).as_slice()), bits(&m4.to_cols_array()));
        prop_assert_eq!(bits(&Mat4::from(na::Matrix4::from(m4)).to_cols_array()), bits(&m4.to_cols_array()));
    }

    #[test]
    fn isometries_mean_the_same(axis in prop::array::uniform3(-1.0f32..1.0), angle in -3.0f32..3.0, d in prop::array::uniform3(-10.0f32..10.0), p in prop::array::uniform3(-10.0f32..10.0)) {
        let iso = na::Isometry3::new(na::Vector3::from_row_slice(&d), na::Vector3::from_row_slice(&axis) * angle);
        let t = Transform::from(iso);
        let want = iso.transform_point(&na::Point3::from_slice(&p));
        let got = na::Point3::from(t * Point3::from_array(p));
        prop_assert!((got - want).norm() < 1e-4, "{got:?} vs {want:?}");
        let back = t.inverse() * Point3::from(want);
        prop_assert!((back - Point3::from_array(p)).length() < 1e-4);
        prop_assert_eq!(bits(na::Affine3::from(t).matrix().as_slice()), bits(&t.matrix().to_cols_array()));
        let again = Transform::try_from(na::Affine3::from(t)).unwrap();
        prop_assert_eq!(bits(&again.matrix().to_cols_array()), bits(&t.matrix().to_cols_array()));
        let a = frames3d::Affine3A::from(t);
        prop_assert_eq!(bits(na::Affine3::from(a).matrix().as_slice()), bits(&t.matrix().to_cols_array()));
        prop_assert_eq!(frames3d::Affine3A::try_from(na::Affine3::from(a)), Ok(a));
        let uq = iso.rotation;
        prop_assert_eq!(Quat::from(uq), Quat::from(uq.into_inner()));
    }
}

#[test]
fn f64_and_a_singular_affine_map() {
    let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9);
    assert_eq!(DQuat::from(na::Quaternion::from(q)), q);
    let m = DMat4::from_cols_array(&core::array::from_fn(|i| i as f64));
    assert_eq!(DMat4::from(na::Matrix4::from(m)), m);
    // nalgebra does not check an `Affine3`'s last row; frames3d does.
    let mut projective = na::Matrix4::<f32>::identity();
    projective[(3, 0)] = 0.5;
    assert_eq!(
        frames3d::Affine3A::try_from(na::Affine3::from_matrix_unchecked(projective)),
        Err(frames3d::Error::NotAffine)
    );
    let flat = na::Affine3::from_matrix_unchecked(na::Matrix4::new_nonuniform_scaling(&na::Vector3::new(
        1.0f32, 0.0, 1.0,
    )));
    assert_eq!(Transform::try_from(flat).unwrap_err(), Error::Singular);
}
