//! The `serde` feature: every value type round-trips through JSON and a binary format
//! (postcard) bit for bit, the format is the documented one, a typed space does not change it,
//! and values that cannot be (a singular transform, a dependent basis) are errors.
#![cfg(feature = "serde")]

use frames3d::{
    Basis3, DMat4, DQuat, DTransform, DVec3, EulerOrder, Frame, Mat3, Mat4, Normal3, Point3, Quat, Transform,
    Vec3, Vec4, typed,
};
use proptest::prelude::*;
use serde::{Serialize, de::DeserializeOwned};

fn both<T: Serialize + DeserializeOwned + PartialEq + core::fmt::Debug>(v: &T) -> Result<(), TestCaseError> {
    let json = serde_json::to_string(v).unwrap();
    prop_assert_eq!(&serde_json::from_str::<T>(&json).unwrap(), v, "{}", json);
    let bytes = postcard::to_allocvec(v).unwrap();
    prop_assert_eq!(&postcard::from_bytes::<T>(&bytes).unwrap(), v);
    Ok(())
}

fn finite() -> impl Strategy<Value = f32> {
    any::<u32>().prop_map(f32::from_bits).prop_filter("finite", |v| v.is_finite())
}

proptest! {
    #[test]
    fn round_trips(a in prop::array::uniform16(finite()), d in any::<[u64; 4]>(), angle in -3.0f32..3.0) {
        let v = Vec3::new(a[0], a[1], a[2]);
        both(&v)?;
        both(&frames3d::Vec3A::from(v))?;
        both(&frames3d::Point3A::new(a[3], a[4], a[5]))?;
        both(&Point3::new(a[3], a[4], a[5]))?;
        both(&Normal3::new(a[6], a[7], a[8]))?;
        both(&Vec4::new(a[0], a[1], a[2], a[3]))?;
        both(&Quat::from_xyzw(a[0], a[1], a[2], a[3]))?;
        both(&Mat3::from_cols_array(&core::array::from_fn(|i| a[i])))?;
        both(&Mat4::from_cols_array(&a))?;
        let dv = DVec3::from_array([d[0], d[1], d[2]].map(|b| f64::from_bits(b >> 2)));
        both(&dv)?;
        both(&DQuat::from_xyzw(1.0, f64::from_bits(d[3] >> 2), 0.5, -2.0))?;
        // Transforms, bases and frames that exist round-trip; their inverses are recomputed
        // from the same matrix, so the whole value is the same.
        if let Ok(t) = Transform::try_from_axis_angle(Vec3::new(a[0], 1.0, 2.0), angle) {
            let t = Transform::translation(Vec3::new(1.0, angle, 3.0)) * t;
            both(&t)?;
            both(&frames3d::Affine3A::from(t))?;
        }
        if let Ok(b) = Basis3::try_new(Vec3::new(1.0, a[1] % 1.0, 0.0), Vec3::Y, Vec3::new(0.0, angle, 1.0)) {
            both(&b)?;
            if let Ok(f) = Frame::try_new(Vec3::new(1.0, a[1] % 1.0, 0.0), Vec3::Y, Vec3::Z, Point3::new(angle, 2.0, 3.0)) {
                both(&f)?;
            }
        }
    }
}

#[test]
fn the_documented_format() {
    let s = |v: &dyn erased::Ser| v.json();
    assert_eq!(s(&Vec3::new(1.0, 2.0, 3.0)), "[1.0,2.0,3.0]");
    assert_eq!(s(&frames3d::Vec3A::new(1.0, 2.0, 3.0)), "[1.0,2.0,3.0]");
    assert_eq!(s(&frames3d::Point3A::new(1.0, 2.0, 3.0)), "[1.0,2.0,3.0]");
    assert_eq!(s(&Point3::new(1.0, 2.0, 3.0)), "[1.0,2.0,3.0]");
    assert_eq!(s(&Quat::from_xyzw(0.0, 0.0, 0.5, 1.0)), "[0.0,0.0,0.5,1.0]");
    let m = Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    assert_eq!(s(&m), "[1.0,4.0,7.0,2.0,5.0,8.0,3.0,6.0,9.0]", "column-major");
    let t = Transform::translation(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(s(&t), s(&t.matrix()));
    // An `Affine3A` is stored as a `Transform` is: either reads the other's file.
    let a = frames3d::Affine3A::from(t);
    assert_eq!(s(&a), s(&t));
    assert_eq!(serde_json::from_str::<Transform>(&s(&a)).unwrap(), t);
    let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(4.0, 5.0, 6.0)).unwrap();
    assert_eq!(s(&f), "[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0],[4.0,5.0,6.0]]");
    assert_eq!(s(&EulerOrder::ZYX), "\"ZYX\"");
    // A typed space does not change the format.
    enum World {}
    let w: typed::Point3<World> = typed::Point3::new(1.0, 2.0, 3.0);
    assert_eq!(s(&w), "[1.0,2.0,3.0]");
    let back: typed::Point3<World> = serde_json::from_str("[1.0,2.0,3.0]").unwrap();
    assert_eq!(back, w);
}

#[test]
fn values_that_cannot_be_are_errors() {
    let e = serde_json::from_str::<Transform>(&serde_json::to_string(&Mat4::ZERO).unwrap()).unwrap_err();
    assert!(e.to_string().contains("not a transform"), "{e}");
    let e = serde_json::from_str::<DTransform>(&serde_json::to_string(&DMat4::ZERO).unwrap()).unwrap_err();
    assert!(e.to_string().contains("not a transform"), "{e}");
    let e =
        serde_json::from_str::<frames3d::Affine3A>(&serde_json::to_string(&Mat4::ZERO).unwrap()).unwrap_err();
    assert!(e.to_string().contains("not an affine map"), "{e}");
    let e = serde_json::from_str::<Basis3>("[[1,0,0],[2,0,0],[0,0,1]]").unwrap_err();
    assert!(e.to_string().contains("not a basis"), "{e}");
    let e = serde_json::from_str::<EulerOrder>("\"XYW\"").unwrap_err();
    assert!(e.to_string().contains("unknown Euler order"), "{e}");
    assert!(serde_json::from_str::<Vec3>("[1.0,2.0]").is_err());
    for order in EulerOrder::ALL {
        assert_eq!(
            serde_json::from_str::<EulerOrder>(&serde_json::to_string(&order).unwrap()).unwrap(),
            order
        );
    }
}

/// `to_string` behind a trait object, for the format table above.
mod erased {
    pub trait Ser {
        fn json(&self) -> String;
    }
    impl<T: serde::Serialize> Ser for T {
        fn json(&self) -> String {
            serde_json::to_string(self).unwrap()
        }
    }
}
