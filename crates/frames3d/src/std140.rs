//! The std140 layout of GLSL uniform blocks for the types that need padding there: a `vec3`
//! is aligned to 16 bytes and a `mat3` is three such columns. `Vec4`, `Quat` and `Mat4` go
//! into a block as they are.

use crate::{Matrix3, Real, Vector};

impl<T: Real, S> Vector<T, S> {
    /// `[x, y, z, 0]`: a `vec3` member of a std140 uniform block, with its padding (the
    /// padding is also where the next scalar member of the block could go).
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3::new(1.0, 2.0, 3.0).to_std140(), [1.0, 2.0, 3.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_std140(self) -> [T; 4] {
        [self.x, self.y, self.z, T::ZERO]
    }
}

impl<T: Real> Matrix3<T> {
    /// The three columns, each padded to four elements: a `mat3` member of a std140 uniform
    /// block (48 bytes for `f32`).
    ///
    /// ```
    /// let m = frames3d::Mat3::IDENTITY.to_std140();
    /// assert_eq!(m, [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_std140(self) -> [[T; 4]; 3] {
        self.m.map(|[x, y, z]| [x, y, z, T::ZERO])
    }
}
