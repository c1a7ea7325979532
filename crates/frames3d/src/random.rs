//! Random directions and rotations (feature `rand`), uniform in the geometric sense: unit
//! vectors uniform on the sphere, rotations uniform on SO(3) (the Haar measure).
//!
//! ```
//! use frames3d::random::{UniformRotation, UnitSphere};
//! use frames3d::{Mat3, Quat, Vec3};
//! use rand::{Rng, SeedableRng};
//! let mut rng = rand::rngs::StdRng::seed_from_u64(7);
//! let v: Vec3 = rng.sample(UnitSphere);
//! assert!((v.length() - 1.0).abs() < 1e-6);
//! let q: Quat = rng.sample(UniformRotation);
//! let m: Mat3 = rng.sample(UniformRotation);
//! let also: Quat = rng.random(); // StandardUniform is UniformRotation for quaternions, as in glam
//! # let _ = (q, m, also);
//! ```

use rand::Rng;
use rand::distr::{Distribution, StandardUniform};

use crate::{Affine, Float, Matrix3, Quaternion, Real, Vector};

/// Unit vectors uniform on the sphere: `z` uniform in `[−1, 1]` and the azimuth uniform in
/// `[0, 2π)` (Archimedes: equal bands of `z` have equal areas), computed in `f64`.
#[derive(Clone, Copy, Debug, Default)]
pub struct UnitSphere;

/// Rotations uniform on SO(3): Shoemake's unit quaternion from three uniform numbers
/// (its four components are then uniform on the 3-sphere), computed in `f64`. As a
/// [`Quaternion`], a [`Matrix3`] or a rotation [`Affine`].
#[derive(Clone, Copy, Debug, Default)]
pub struct UniformRotation;

impl<T: Real, S> Distribution<Vector<T, S>> for UnitSphere {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vector<T, S> {
        let z = 2.0 * rng.random::<f64>() - 1.0;
        let (s, c) = Float::sin_cos(core::f64::consts::TAU * rng.random::<f64>());
        let r = Float::sqrt((1.0 - z * z).max(0.0));
        Vector::new(T::from_f64(r * c), T::from_f64(r * s), T::from_f64(z))
    }
}

impl<T: Real> Distribution<Quaternion<T>> for UniformRotation {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Quaternion<T> {
        let (u1, u2, u3) = (rng.random::<f64>(), rng.random::<f64>(), rng.random::<f64>());
        let (a, b) = (Float::sqrt(1.0 - u1), Float::sqrt(u1));
        let (s2, c2) = Float::sin_cos(core::f64::consts::TAU * u2);
        let (s3, c3) = Float::sin_cos(core::f64::consts::TAU * u3);
        Quaternion::from_xyzw(
            T::from_f64(a * s2),
            T::from_f64(a * c2),
            T::from_f64(b * s3),
            T::from_f64(b * c3),
        )
    }
}

impl<T: Real> Distribution<Matrix3<T>> for UniformRotation {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Matrix3<T> {
        let q: Quaternion<T> = self.sample(rng);
        q.to_mat3()
    }
}

impl<T: Real, Src, Dst> Distribution<Affine<T, Src, Dst>> for UniformRotation {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Affine<T, Src, Dst> {
        loop {
            // A unit quaternion always gives a rotation; the loop only guards the check.
            if let Ok(t) = Affine::try_from_quat(self.sample(rng)) {
                return t;
            }
        }
    }
}

/// `rng.random::<Quat>()` is a uniform random rotation, as in glam.
impl<T: Real> Distribution<Quaternion<T>> for StandardUniform {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Quaternion<T> {
        UniformRotation.sample(rng)
    }
}
