//! The fallible constructors and conversions on arbitrary `f32` bits: never a panic, and an
//! `Ok` only with finite elements (the settled rule: no infinity or NaN from finite input,
//! and none handed out as a success from any input).
#![no_main]

use frames3d::{Basis3, Frame, Mat3, Mat4, Point3, Quat, Transform, Vec3, Vec4};
use libfuzzer_sys::fuzz_target;

fn finite(v: &[f32]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else { return };
    let f: Vec<f32> = rest.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let x = |i: usize| f.get(i).copied().unwrap_or(0.0);
    let v = |i: usize| Vec3::new(x(i), x(i + 1), x(i + 2));
    let p = |i: usize| Point3::new(x(i), x(i + 1), x(i + 2));
    let m4 = || Mat4::from_cols_array(&core::array::from_fn(|i| x(i)));
    match which % 13 {
        0 => {
            if let Ok(q) = Quat::try_from_axis_angle(v(0), x(3)) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
        }
        1 => {
            if let Ok(b) = Basis3::try_new(v(0), v(3), v(6)) {
                // Its inverse is finite: its columns, the local coordinates of the unit vectors,
                // are. (Of other vectors they may overflow, as any matrix product may.)
                for u in [Vec3::X, Vec3::Y, Vec3::Z] {
                    assert!(finite(&b.to_local(u).to_array()), "{b:?}");
                }
            }
        }
        2 => {
            if let Ok(fr) = Frame::try_new(v(0), v(3), v(6), p(9)) {
                let (to, from) = (fr.to_parent().matrix(), fr.from_parent().matrix());
                assert!(finite(&to.to_cols_array()) && finite(&from.to_cols_array()), "{fr:?}");
            }
        }
        3 => {
            if let Ok(t) = Transform::try_from_matrix(m4()) {
                assert!(finite(&t.matrix().to_cols_array()) && finite(&t.inverse().matrix().to_cols_array()));
            }
        }
        4 => {
            if let Ok(m) = Mat4::try_perspective(x(0), x(1), x(2), x(3)) {
                assert!(finite(&m.to_cols_array()), "{m:?}");
            }
        }
        5 => {
            if let Ok(m) = Mat4::try_look_at(p(0), p(3), v(6)) {
                assert!(finite(&m.to_cols_array()), "{m:?}");
            }
        }
        6 => {
            if let Ok(m) = Mat4::try_frustum(x(0), x(1), x(2), x(3), x(4), x(5)) {
                assert!(finite(&m.to_cols_array()), "{m:?}");
            }
            if let Ok(m) = Mat4::try_ortho(x(0), x(1), x(2), x(3), x(4), x(5)) {
                assert!(finite(&m.to_cols_array()), "{m:?}");
            }
        }
        7 => {
            if let Ok(q) = Quat::try_from_mat3(Mat3::from_cols(v(0), v(3), v(6))) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
            if let Ok(q) = Quat::from_xyzw(x(0), x(1), x(2), x(3)).try_normalize() {
                assert!(finite(&q.to_array()), "{q:?}");
            }
        }
        8 => {
            if let Ok(r) = Quat::from_xyzw(x(0), x(1), x(2), x(3)).try_sandwich(v(4)) {
                assert!(finite(&r.to_array()), "{r:?}");
            }
        }
        9 => {
            if let Ok(q) = Point3::try_from_homogeneous(Vec4::new(x(0), x(1), x(2), x(3))) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
            if let Ok(q) = Mat4::from_cols_array(&core::array::from_fn(|i| x(i))).try_project_point(p(16)) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
        }
        10 => {
            if let Ok(q) = Point3::try_barycentric(p(0), p(3), p(6), [x(9), x(10), x(11)]) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
            if let Ok(q) = Point3::try_affine_combination(&[(x(0), p(1)), (x(4), p(5)), (x(8), p(9))]) {
                assert!(finite(&q.to_array()), "{q:?}");
            }
        }
        12 => {
            // Total: finite in, finite and unit out.
            let (a, b) = (Quat::from_xyzw(x(0), x(1), x(2), x(3)), Quat::from_xyzw(x(4), x(5), x(6), x(7)));
            if finite(&[a.to_array(), b.to_array()].concat()) && x(8).is_finite() {
                for q in [a.slerp(b, x(8)), a.nlerp(b, x(8))] {
                    assert!(
                        finite(&q.to_array()) && (q.length() - 1.0).abs() < 1e-5,
                        "{a:?} {b:?} {}: {q:?}",
                        x(8)
                    );
                }
            }
        }
        _ => {
            if let Ok(t) = Transform::try_rotation_about(v(0), x(3), p(4)) {
                assert!(finite(&t.matrix().to_cols_array()), "{t:?}");
            }
            if let Ok(t) = Transform::try_scaling(x(0), x(1), x(2)) {
                assert!(finite(&t.matrix().to_cols_array()) && finite(&t.inverse().matrix().to_cols_array()));
            }
        }
    }
});
