//! Rigid transforms as a rotation and a translation, for interpolating between stamps.

use frames3d::{DMat3, DQuat, DTransform, DVec3};

/// How far `RᵀR` may be from `I` (largest element) and `det R` from 1 for `R` to count as a
/// rotation: loose enough for a rotation that went through `f32` or a few products, tight
/// enough that a scaling or a shear of a thousandth is refused.
pub(crate) const RIGID_TOLERANCE: f64 = 1e-6;

/// `x ↦ q x q* + d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rigid {
    pub(crate) rotation: DQuat,
    pub(crate) translation: DVec3,
}

impl Rigid {
    /// The rotation and the translation of `t`, or `None` if its linear part is not a
    /// rotation (within [`RIGID_TOLERANCE`]).
    pub(crate) fn from_transform(t: &DTransform) -> Option<Self> {
        let m = t.matrix();
        let r = m.to_mat3();
        if !is_rotation(r) {
            return None;
        }
        let rotation = DQuat::try_from_mat3(r).ok()?;
        Some(Self { rotation, translation: m.translation_part() })
    }

    /// The rigid transform a fraction `s` of the way from `self` to `b`: the translation
    /// linearly, the rotation by slerp along the shorter arc (as tf2 interpolates).
    pub(crate) fn interpolate(&self, b: &Self, s: f64) -> DTransform {
        let rotation = self.rotation.slerp(b.rotation, s);
        let translation = self.translation + (b.translation - self.translation) * s;
        // slerp returns a unit quaternion, which try_from_quat takes.
        let r = DTransform::try_from_quat(rotation).unwrap_or(DTransform::IDENTITY);
        DTransform::translation(translation) * r
    }
}

/// The rotation (a unit quaternion) and the translation of a rigid transform, or `None` where
/// its linear part is not a rotation (`RᵀR` within 10⁻⁶ of `I` elementwise, `det R` within 10⁻⁶
/// of 1): what interpolation between stamps needs, and what `frames graph … lookup` prints.
///
/// ```
/// use frames3d::{DQuat, DTransform, DVec3};
/// let t = DTransform::translation(DVec3::new(1.0, 2.0, 3.0)) * DTransform::rotation_x(0.5);
/// let (q, d) = frames3d_graph::rigid_parts(&t).unwrap();
/// assert!((q.dot(DQuat::from_rotation_x(0.5)).abs() - 1.0).abs() < 1e-15);
/// assert_eq!(d, DVec3::new(1.0, 2.0, 3.0));
/// assert!(frames3d_graph::rigid_parts(&DTransform::try_uniform_scaling(2.0).unwrap()).is_none());
/// ```
#[must_use]
pub fn rigid_parts(t: &DTransform) -> Option<(DQuat, DVec3)> {
    Rigid::from_transform(t).map(|r| (r.rotation, r.translation))
}

/// True if `RᵀR ≈ I` and `det R ≈ 1`.
fn is_rotation(r: DMat3) -> bool {
    let g = (r.transpose() * r).to_cols_array();
    let identity = DMat3::IDENTITY.to_cols_array();
    let orthonormal = g.iter().zip(&identity).all(|(a, b)| (a - b).abs() <= RIGID_TOLERANCE);
    orthonormal && (r.determinant() - 1.0).abs() <= RIGID_TOLERANCE
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_and_translations_are_rigid_scalings_are_not() {
        let t = DTransform::translation(DVec3::new(1.0, 2.0, 3.0)) * DTransform::rotation_z(0.7);
        let r = Rigid::from_transform(&t).unwrap();
        assert_eq!(r.translation, DVec3::new(1.0, 2.0, 3.0));
        assert!((r.rotation.to_mat3().to_cols_array()[1] - 0.7f64.sin()).abs() < 1e-15);
        assert!(Rigid::from_transform(&DTransform::try_uniform_scaling(1.001).unwrap()).is_none());
        assert!(Rigid::from_transform(&DTransform::try_scaling(1.0, 1.0, -1.0).unwrap()).is_none());
        assert!(Rigid::from_transform(&DTransform::try_shear_x(0.01).unwrap()).is_none());
    }

    #[test]
    fn halfway() {
        let a = Rigid::from_transform(&DTransform::rotation_x(0.2)).unwrap();
        let b = Rigid::from_transform(
            &(DTransform::translation(DVec3::new(2.0, 0.0, 0.0)) * DTransform::rotation_x(1.0)),
        )
        .unwrap();
        let m = a.interpolate(&b, 0.5).matrix();
        let want =
            (DTransform::translation(DVec3::new(1.0, 0.0, 0.0)) * DTransform::rotation_x(0.6)).matrix();
        let diff = (m - want).to_cols_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(diff < 1e-15, "{m:?}");
    }
}
