//! The `bytemuck` feature: casts keep the documented layout (fields in order, no padding), for
//! typed spaces too, and the std140 helpers give a uniform block's bytes.
#![cfg(feature = "bytemuck")]

use frames3d::{DMat4, Mat3, Mat4, Normal3, Point3, Quat, Vec3, Vec4, typed};

#[test]
fn casts_follow_the_layout_table() {
    let pts = [Point3::new(1.0, 2.0, 3.0), Point3::new(4.0, 5.0, 6.0)];
    assert_eq!(bytemuck::cast_slice::<Point3, f32>(&pts), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    enum World {}
    let w: [typed::Vec3<World>; 1] = [typed::Vec3::new(7.0, 8.0, 9.0)];
    assert_eq!(bytemuck::cast_slice::<typed::Vec3<World>, f32>(&w), [7.0, 8.0, 9.0]);
    let n: [f32; 3] = bytemuck::cast(Normal3::new(0.0, 0.0, 1.0));
    assert_eq!(n, [0.0, 0.0, 1.0]);
    let q: [f32; 4] = bytemuck::cast(Quat::from_xyzw(1.0, 2.0, 3.0, 4.0));
    assert_eq!(q, [1.0, 2.0, 3.0, 4.0]);
    let v: [f32; 4] = bytemuck::cast(Vec4::new(1.0, 2.0, 3.0, 4.0));
    assert_eq!(v, [1.0, 2.0, 3.0, 4.0]);
    let m = Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    assert_eq!(bytemuck::cast::<Mat3, [f32; 9]>(m), m.to_cols_array());
    let m4 = DMat4::from_cols_array(&core::array::from_fn(|i| i as f64));
    assert_eq!(bytemuck::cast::<DMat4, [f64; 16]>(m4), m4.to_cols_array());
    // Bytes back to values.
    let back: &[Vec3] = bytemuck::cast_slice(&[1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0]);
    assert_eq!(back, [Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)]);
    assert_eq!(<Mat4 as bytemuck::Zeroable>::zeroed(), Mat4::ZERO);
}

/// A std140 block `{ mat4 mvp; mat3 normal; vec3 light; float shininess; }`: offsets 0, 64,
/// 112 and 124, 128 bytes in all.
#[test]
fn a_std140_uniform_block() {
    #[repr(C)]
    #[derive(Clone, Copy)]
    struct Block {
        mvp: Mat4,
        normal: [[f32; 4]; 3],
        light: [f32; 3],
        shininess: f32,
    }
    // SAFETY: repr(C), only f32 fields (Mat4 is Pod), no padding (64 + 48 + 12 + 4 = 128).
    unsafe impl bytemuck::Zeroable for Block {}
    unsafe impl bytemuck::Pod for Block {}
    const _: () = assert!(core::mem::size_of::<Block>() == 128);
    let [x, y, z, _] = Vec3::new(1.0, 2.0, 3.0).to_std140();
    let block =
        Block { mvp: Mat4::IDENTITY, normal: Mat3::IDENTITY.to_std140(), light: [x, y, z], shininess: 32.0 };
    let f: &[f32] = bytemuck::cast_slice(bytemuck::bytes_of(&block));
    assert_eq!(f.len(), 32);
    assert_eq!(f[..16], Mat4::IDENTITY.to_cols_array());
    assert_eq!(f[16..28], [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    assert_eq!(f[28..32], [1.0, 2.0, 3.0, 32.0]);
}
