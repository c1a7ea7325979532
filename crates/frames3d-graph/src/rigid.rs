//! Rigid transforms as a rotation and a translation (what interpolation needs, and a cheaper
//! product than a pair of matrices), and poses that are rigid or general.

use frames3d::{DAffine3, DMat3, DQuat, DTransform, DVec3};

/// How far `RᵀR` may be from `I` (largest element) for a stamped `R` (of positive determinant)
/// to count as a rotation: loose enough for a rotation that went through `f32` or a few products,
/// tight enough that a scaling or a shear of a thousandth is refused.
pub(crate) const STAMP_TOLERANCE: f64 = 1e-6;

/// The same for a static edge to be kept as a quaternion: rounding only (64 ε), so that what
/// a lookup gives back is the transform set, to rounding.
pub(crate) const STATIC_TOLERANCE: f64 = 64.0 * f64::EPSILON;

/// `x ↦ q x q* + d`, `q` a unit quaternion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rigid {
    pub(crate) rotation: DQuat,
    pub(crate) translation: DVec3,
}

impl Rigid {
    /// The rotation and the translation of `t`, or `None` if its linear part is not a
    /// rotation within `tolerance`.
    pub(crate) fn from_transform(t: &DTransform, tolerance: f64) -> Option<Self> {
        let m = t.matrix();
        let r = m.to_mat3();
        if !is_orthonormal(r, tolerance) {
            return None;
        }
        // Orthonormal columns: a rotation or a reflection, which this refuses; the result is
        // a unit quaternion.
        let rotation = DQuat::try_from_mat3(r).ok()?;
        Some(Self { rotation, translation: m.translation_part() })
    }

    /// The rigid transform a fraction `s` of the way from `self` to `b`: the translation
    /// linearly, the rotation by slerp along the shorter arc (as tf2 interpolates).
    pub(crate) fn interpolate(&self, b: &Self, s: f64) -> Self {
        let rotation = self.rotation.slerp(b.rotation, s);
        let (a, b) = (self.translation, b.translation);
        let mut translation = a + (b - a) * s;
        if !translation.is_finite() {
            // Translations near the largest float whose difference overflows: the weighted
            // sum, which stays between them.
            translation = a * (1.0 - s) + b * s;
        }
        Self { rotation, translation }
    }
}

/// A transform on a path: a rigid map as its matrix alone (`[R | d]`, 128 bytes; one affine
/// product to compose, and an inverse `[Rᵀ | −Rᵀd]` known without a product), any other with
/// its exact inverse.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Pose {
    Rigid(DAffine3),
    General(DTransform),
}

impl Rigid {
    /// `[R(q) | d]`.
    pub(crate) fn affine(&self) -> DAffine3 {
        DAffine3::from_mat3_translation(self.rotation.to_mat3(), self.translation)
    }
}

/// The inverse of a rigid `[R | d]`: `[Rᵀ | −Rᵀd]`.
fn rigid_inverse(a: &DAffine3) -> DAffine3 {
    let rt = a.matrix3().transpose();
    DAffine3::from_mat3_translation(rt, -(rt * a.translation_part()))
}

impl Pose {
    /// `self⁻¹ ∘ b`; `None` where it overflows.
    pub(crate) fn inverse_after(&self, b: &Self) -> Option<DTransform> {
        match (self, b) {
            (Self::Rigid(a), Self::Rigid(b)) => Self::Rigid(rigid_inverse(a) * *b).transform(),
            _ => Some(self.transform()?.inverse() * b.transform()?).filter(DTransform::is_finite),
        }
    }

    /// The transform, with its inverse: a rigid map's `[Rᵀ | −Rᵀd]`; `None` where a number
    /// of it is not finite (a product of edges that overflowed).
    pub(crate) fn transform(&self) -> Option<DTransform> {
        match self {
            // A product of rotations to rounding (far fewer than the few hundred that
            // try_from_rigid_matrix allows), or the general inverse; either fails only for a
            // matrix that is not finite.
            Self::Rigid(a) => {
                DTransform::try_from_rigid_matrix(a.matrix()).or_else(|_| DTransform::try_from(*a)).ok()
            }
            Self::General(t) => Some(*t).filter(DTransform::is_finite),
        }
    }
}

/// The rotation (a unit quaternion) and the translation of a rigid transform, or `None` where
/// its linear part is not a rotation (`RᵀR` within 10⁻⁶ of `I` elementwise, and a positive
/// determinant): what interpolation between stamps needs, and what `frames graph … lookup` prints.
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
    Rigid::from_transform(t, STAMP_TOLERANCE).map(|r| (r.rotation, r.translation))
}

/// True if the linear part of `t` is a rotation: columns orthonormal within `tolerance`, and a
/// positive determinant.
pub(crate) fn is_rigid(t: &DTransform, tolerance: f64) -> bool {
    let r = t.matrix().to_mat3();
    is_orthonormal(r, tolerance) && r.determinant() > 0.0
}

/// True if the columns of `r` are orthonormal within `tolerance` (every element of `RᵀR − I`,
/// from the six distinct dot products); the sign of the determinant is
/// `DQuat::try_from_mat3`'s to check.
fn is_orthonormal(r: DMat3, tolerance: f64) -> bool {
    let c = [r.col(0), r.col(1), r.col(2)];
    let near = |i: usize, j: usize| (c[i].dot(c[j]) - if i == j { 1.0 } else { 0.0 }).abs() <= tolerance;
    near(0, 0) && near(1, 1) && near(2, 2) && near(0, 1) && near(0, 2) && near(1, 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_and_translations_are_rigid_scalings_are_not() {
        let t = DTransform::translation(DVec3::new(1.0, 2.0, 3.0)) * DTransform::rotation_z(0.7);
        let r = Rigid::from_transform(&t, STATIC_TOLERANCE).unwrap();
        assert_eq!(r.translation, DVec3::new(1.0, 2.0, 3.0));
        assert!((r.rotation.to_mat3().to_cols_array()[1] - 0.7f64.sin()).abs() < 1e-15);
        for tol in [STATIC_TOLERANCE, STAMP_TOLERANCE] {
            assert!(Rigid::from_transform(&DTransform::try_uniform_scaling(1.001).unwrap(), tol).is_none());
            assert!(Rigid::from_transform(&DTransform::try_scaling(1.0, 1.0, -1.0).unwrap(), tol).is_none());
            assert!(Rigid::from_transform(&DTransform::try_shear_x(0.01).unwrap(), tol).is_none());
        }
        // A rotation through f32: rigid enough to interpolate, not to be kept as a quaternion.
        let f32_rotation = frames3d::Transform::rotation_z(0.7).cast::<f64>();
        assert!(Rigid::from_transform(&f32_rotation, STAMP_TOLERANCE).is_some());
        assert!(Rigid::from_transform(&f32_rotation, STATIC_TOLERANCE).is_none());
    }

    #[test]
    fn halfway() {
        let a = Rigid::from_transform(&DTransform::rotation_x(0.2), STAMP_TOLERANCE).unwrap();
        let b = DTransform::translation(DVec3::new(2.0, 0.0, 0.0)) * DTransform::rotation_x(1.0);
        let b = Rigid::from_transform(&b, STAMP_TOLERANCE).unwrap();
        let m = Pose::Rigid(a.interpolate(&b, 0.5).affine()).transform().unwrap().matrix();
        let want =
            (DTransform::translation(DVec3::new(1.0, 0.0, 0.0)) * DTransform::rotation_x(0.6)).matrix();
        assert!(diff(m, want) < 1e-15, "{m:?}");
    }

    fn diff(x: frames3d::DMat4, y: frames3d::DMat4) -> f64 {
        (x - y).to_cols_array().iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    #[test]
    fn rigid_poses_invert_by_transposing() {
        let a = DTransform::translation(DVec3::new(1.0, -2.0, 0.5)) * DTransform::rotation_y(0.4);
        let b = DTransform::translation(DVec3::new(0.0, 3.0, 1.0)) * DTransform::rotation_z(-1.1);
        let (pa, pb) = (Pose::Rigid(DAffine3::from(a)), Pose::Rigid(DAffine3::from(b)));
        assert!(diff(pa.inverse_after(&pb).unwrap().matrix(), (a.inverse() * b).matrix()) < 1e-15);
        assert_eq!(pa.transform().unwrap().inverse_matrix().to_mat3(), a.matrix().to_mat3().transpose());
        let s = DTransform::try_uniform_scaling(2.0).unwrap();
        assert!(
            diff(Pose::General(s).inverse_after(&pa).unwrap().matrix(), (s.inverse() * a).matrix()) < 1e-15
        );
    }
}
