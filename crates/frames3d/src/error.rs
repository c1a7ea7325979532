//! The one error type of the library.

use core::fmt;

/// What was wrong with the input of a fallible operation.
///
/// Fallible operations never return NaN-filled results; they say why they cannot answer.
///
/// ```
/// use frames3d::{Error, Transform, Vec3};
/// let err = Transform::try_from_axis_angle(Vec3::ZERO, 1.0).unwrap_err();
/// assert_eq!(err, Error::ZeroAxis);
/// assert_eq!(err.to_string(), "rotation axis has zero length");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// A rotation axis (or a vector to be normalised) has zero length.
    ZeroAxis,
    /// A vector that must be normalised has zero length.
    ZeroLength,
    /// An input was infinite or NaN.
    NonFinite,
    /// The inputs were finite but the result (or the inverse it must carry) overflows.
    Overflow,
    /// The three basis vectors of a basis or frame are linearly dependent.
    DependentBasis,
    /// A scale factor is zero, so the scaling has no inverse.
    ZeroScale,
    /// The shear angle's cotangent is infinite (the angle is a multiple of π).
    InfiniteShear,
    /// The matrix is singular (numerically, see [`Mat4::inverse`](crate::Matrix4::try_inverse)).
    Singular,
    /// The matrix is not affine: its last row is not (0, 0, 0, 1).
    NotAffine,
    /// The quaternion is zero, so it has no inverse and no direction.
    ZeroQuaternion,
    /// The matrix is not a rotation (its determinant is not positive, or, where a rigid map is
    /// asked for, its columns are not orthonormal to rounding).
    NotRotation,
    /// Affine-combination weights do not sum to 1.
    WeightsNotAffine,
    /// A homogeneous point has w = 0: it is a direction, not a point.
    PointAtInfinity,
    /// A projection's parameters are degenerate; the text names which.
    DegenerateProjection(&'static str),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Error::ZeroAxis => "rotation axis has zero length",
            Error::ZeroLength => "vector has zero length",
            Error::NonFinite => "input is infinite or NaN",
            Error::Overflow => "result is too large to represent",
            Error::DependentBasis => "basis vectors are linearly dependent",
            Error::ZeroScale => "scale factor is zero, so the scaling has no inverse",
            Error::InfiniteShear => "shear angle is a multiple of pi, so its cotangent is infinite",
            Error::Singular => "matrix is singular",
            Error::NotAffine => "matrix is not affine (last row is not 0 0 0 1)",
            Error::ZeroQuaternion => "quaternion is zero",
            Error::NotRotation => {
                "matrix is not a rotation (determinant not positive, or columns not orthonormal)"
            }
            Error::WeightsNotAffine => "affine combination weights do not sum to 1",
            Error::PointAtInfinity => "homogeneous w is 0: a direction, not a point",
            Error::DegenerateProjection(why) => return write!(f, "degenerate projection: {why}"),
        };
        f.write_str(s)
    }
}

impl core::error::Error for Error {}
