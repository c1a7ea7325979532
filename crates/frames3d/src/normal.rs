//! Surface normals: covectors that transform by the inverse transpose.

use core::marker::PhantomData;
use core::ops::{Add, Mul, Neg, Sub};

use crate::space::impl_phantom_traits;
use crate::xyz::impl_xyz_common;
use crate::{Error, Real, Untyped, Vector};

/// A surface normal in the space `S`.
///
/// A normal is perpendicular to a surface; under a transform `M` it must stay perpendicular,
/// so it maps by `(M⁻¹)ᵀ`, not by `M` (see [`Affine`](crate::Affine)). Keeping it a type of its
/// own makes that automatic. Normals are not necessarily unit length.
///
/// Use the aliases [`Normal3`](crate::Normal3) (`f32`) and [`DNormal3`](crate::DNormal3) (`f64`) for the
/// untyped space, or name the spaces: `Normal3<S>` here, `typed::DNormal3<S>` for `f64`.
///
/// ```
/// use frames3d::{Normal3, Point3, Transform, Vec3};
/// // The plane x + y = 0 contains (1, -1, 0); stretch x by 2.
/// let s = Transform::try_scaling(2.0, 1.0, 1.0).unwrap();
/// let n = s * Normal3::new(1.0, 1.0, 0.0);
/// let t = s * Vec3::new(1.0, -1.0, 0.0);
/// assert_eq!(n.dot(t), 0.0); // still perpendicular
/// ```
#[repr(C)]
pub struct Normal3<S = Untyped, T = f32> {
    /// x coordinate.
    pub x: T,
    /// y coordinate.
    pub y: T,
    /// z coordinate.
    pub z: T,
    space: PhantomData<fn() -> S>,
}

/// The precision-generic name of [`Normal3`](crate::typed::Normal3) (`Normal<T, S>` for
/// `Normal3<S, T>`), for code generic over `f32` and `f64`.
pub type Normal<T, S = Untyped> = Normal3<S, T>;

impl_phantom_traits!(Normal<T, S> { x, y, z });
impl_xyz_common!(Normal, "Normal3", "normal");

impl<T: Real, S> Normal<T, S> {
    /// The normal with the coordinates of the vector `v`.
    ///
    /// ```
    /// use frames3d::{Normal3, Vec3};
    /// assert_eq!(Normal3::from_vector(Vec3::Z), Normal3::new(0.0, 0.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_vector(v: Vector<T, S>) -> Self {
        Self::new(v.x, v.y, v.z)
    }

    /// The coordinates as a vector.
    ///
    /// ```
    /// use frames3d::{Normal3, Vec3};
    /// assert_eq!(Normal3::new(0.0, 1.0, 0.0).to_vector(), Vec3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_vector(self) -> Vector<T, S> {
        Vector::new(self.x, self.y, self.z)
    }

    /// The dot product with a vector (zero when the vector lies in the surface).
    ///
    /// ```
    /// use frames3d::{Normal3, Vec3};
    /// assert_eq!(Normal3::new(0.0, 0.0, 1.0).dot(Vec3::X), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, v: Vector<T, S>) -> T {
        self.x * v.x + self.y * v.y + self.z * v.z
    }

    /// Euclidean length.
    ///
    /// ```
    /// assert_eq!(frames3d::Normal3::new(2.0, 3.0, 6.0).length(), 7.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        self.to_vector().length()
    }

    /// The unit normal in the same direction, or an error for a zero or non-finite normal.
    ///
    /// ```
    /// use frames3d::{Error, Normal3};
    /// assert_eq!(Normal3::new(0.0, 0.0, 0.0).try_normalize(), Err(Error::ZeroLength));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        self.to_vector().try_normalize().map(Self::from_vector)
    }

    /// This normal, flipped if needed to lie in the same half-space as `v`.
    ///
    /// ```
    /// use frames3d::{Normal3, Vec3};
    /// assert_eq!(Normal3::new(0.0, 0.0, 1.0).face_forward(-Vec3::Z), Normal3::new(0.0, 0.0, -1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn face_forward(self, v: Vector<T, S>) -> Self {
        if self.dot(v) < T::ZERO { -self } else { self }
    }
}

impl<T: Real, S> Add for Normal<T, S> {
    type Output = Self;
    /// Sum, as when averaging the normals of adjacent faces.
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real, S> Sub for Normal<T, S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real, S> Neg for Normal<T, S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Real, S> Mul<T> for Normal<T, S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}
