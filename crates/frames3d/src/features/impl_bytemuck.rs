//! `bytemuck`: `Pod` and `Zeroable` for the plain value types, so slices of them cast to bytes
//! for GPU buffers and files without copying.
//!
//! | type | size (`f32`/`f64`) | alignment | fields, in memory order | std140 uniform block |
//! |---|---|---|---|---|
//! | `Vec3`, `Point3`, `Normal3` | 12 / 24 | 4 / 8 | `x, y, z` | needs padding to 16 (a `vec3` is aligned to 16): [`Vector::to_std140`](crate::Vector::to_std140) |
//! | `Vec4` | 16 / 32 | 16 / 16 | `x, y, z, w` | as it is (`vec4`) |
//! | `Quat` | 16 / 32 | 16 / 16 | `x, y, z, w` | as it is (`vec4`) |
//! | `Mat3` | 36 / 72 | 4 / 8 | columns 0, 1, 2 | needs each column padded to 16 (48 bytes): [`Matrix3::to_std140`](crate::Matrix3::to_std140) |
//! | `Mat4` | 64 / 128 | 16 / 16 | columns 0, 1, 2, 3 | as it is (`mat4`, column-major) |
//!
//! A typed space changes nothing (it is a zero-sized marker). `Transform`, `Basis3` and `Frame`
//! are not `Pod`: they carry an inverse that must match the matrix, which arbitrary bytes would
//! not; cast their [`matrix`](crate::Affine::matrix) instead. The sizes and alignments are
//! checked by `const` assertions below. `Vec4`, `Quat` and `Mat4` are aligned to 16 bytes (as
//! glam's are with SIMD), so casting a slice of floats *to* them needs a 16-byte aligned slice
//! (`bytemuck::try_cast_slice` says when it is not); casting them to floats or bytes always works.
//!
//! ```
//! use frames3d::{Mat4, Vec3};
//! let points = [Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)];
//! let bytes: &[u8] = bytemuck::cast_slice(&points);
//! assert_eq!(bytes.len(), 24);
//! let floats: &[f32] = bytemuck::cast_slice(&points);
//! assert_eq!(floats, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
//! let m: [f32; 16] = bytemuck::cast(Mat4::IDENTITY);
//! assert_eq!(m, Mat4::IDENTITY.to_cols_array());
//! ```

use bytemuck::{Pod, Zeroable};
use core::mem::{align_of, size_of};

use crate::{Matrix3, Matrix4, Normal, Point, Quaternion, Real, Vector, Vector4};

// SAFETY (all impls): `#[repr(C)]` structs whose fields are all `T` (Pod) or the zero-sized
// space marker, with no padding (every field has `T`'s size, and the 16-byte aligned types'
// sizes are multiples of 16, as the assertions below check); all-zero bytes are
// a valid value (zeros). The marker is `PhantomData<fn() -> S>`, Pod for `S: 'static`.
unsafe impl<T: Real + Pod, S: 'static> Zeroable for Vector<T, S> {}
unsafe impl<T: Real + Pod, S: 'static> Pod for Vector<T, S> {}
unsafe impl<T: Real + Pod, S: 'static> Zeroable for Point<T, S> {}
unsafe impl<T: Real + Pod, S: 'static> Pod for Point<T, S> {}
unsafe impl<T: Real + Pod, S: 'static> Zeroable for Normal<T, S> {}
unsafe impl<T: Real + Pod, S: 'static> Pod for Normal<T, S> {}
unsafe impl<T: Real + Pod> Zeroable for Vector4<T> {}
unsafe impl<T: Real + Pod> Pod for Vector4<T> {}
unsafe impl<T: Real + Pod> Zeroable for Quaternion<T> {}
unsafe impl<T: Real + Pod> Pod for Quaternion<T> {}
unsafe impl<T: Real + Pod> Zeroable for Matrix3<T> {}
unsafe impl<T: Real + Pod> Pod for Matrix3<T> {}
unsafe impl<T: Real + Pod> Zeroable for Matrix4<T> {}
unsafe impl<T: Real + Pod> Pod for Matrix4<T> {}

/// The layout table above, checked at compile time.
const _: () = {
    macro_rules! layout {
        ($($ty:ident: $n:literal, $align32:literal, $align64:literal);* $(;)?) => {
            $(
                assert!(size_of::<$ty<f32>>() == $n * 4 && align_of::<$ty<f32>>() == $align32);
                assert!(size_of::<$ty<f64>>() == $n * 8 && align_of::<$ty<f64>>() == $align64);
            )*
        };
    }
    layout!(
        Vector: 3, 4, 8; Point: 3, 4, 8; Normal: 3, 4, 8; Matrix3: 9, 4, 8;
        Vector4: 4, 16, 16; Quaternion: 4, 16, 16; Matrix4: 16, 16, 16;
    );
};
