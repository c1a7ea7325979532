//! The projections OpenGL uses: right-handed eye space, clip space with z in `[−w, w]`.

use crate::{Error, Matrix4, Point, Real, Vector};

fn all_finite<T: Real>(v: &[T]) -> Result<(), Error> {
    if v.iter().all(|x| x.is_finite()) { Ok(()) } else { Err(Error::NonFinite) }
}

impl<T: Real> Matrix4<T> {
    /// The perspective projection of `glFrustum(l, r, b, t, n, f)`.
    ///
    /// The eye looks down −z; `n` and `f` are the positive distances to the near and far
    /// planes. Errors (each an [`Error::DegenerateProjection`] naming the problem, or
    /// [`Error::NonFinite`]): `l = r`, `b = t`, `n ≤ 0`, `f ≤ 0`, `n = f` — the cases where
    /// OpenGL raises `GL_INVALID_VALUE`.
    ///
    /// ```
    /// use frames3d::{Mat4, Point3};
    /// let p = Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0).unwrap();
    /// assert_eq!(p.try_project_point(Point3::new(1.0, 1.0, -1.0)).unwrap(), Point3::new(1.0, 1.0, -1.0));
    /// assert_eq!(p.try_project_point(Point3::new(0.0, 0.0, -3.0)).unwrap().z, 1.0);
    /// assert!(Mat4::try_frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 3.0).is_err());
    /// ```
    #[inline]
    pub fn try_frustum(l: T, r: T, b: T, t: T, n: T, f: T) -> Result<Self, Error> {
        all_finite(&[l, r, b, t, n, f])?;
        if l == r {
            return Err(Error::DegenerateProjection("left equals right"));
        }
        if b == t {
            return Err(Error::DegenerateProjection("bottom equals top"));
        }
        if n <= T::ZERO || f <= T::ZERO {
            return Err(Error::DegenerateProjection("near and far must be positive"));
        }
        if n == f {
            return Err(Error::DegenerateProjection("near equals far"));
        }
        let two = T::TWO;
        let z = T::ZERO;
        let m = Self::from_rows([
            [two * n / (r - l), z, (r + l) / (r - l), z],
            [z, two * n / (t - b), (t + b) / (t - b), z],
            [z, z, -(f + n) / (f - n), -(two * f * n) / (f - n)],
            [z, z, -T::ONE, z],
        ]);
        if m.is_finite() { Ok(m) } else { Err(Error::Overflow) }
    }

    /// The orthographic projection of `glOrtho(l, r, b, t, n, f)`.
    ///
    /// `l = r`, `b = t` or `n = f` is an [`Error::DegenerateProjection`].
    ///
    /// ```
    /// use frames3d::{Mat4, Point3};
    /// let o = Mat4::try_ortho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0).unwrap();
    /// assert_eq!(o.try_project_point(Point3::new(2.0, -2.0, -10.0)).unwrap(), Point3::new(1.0, -1.0, 1.0));
    /// ```
    #[inline]
    pub fn try_ortho(l: T, r: T, b: T, t: T, n: T, f: T) -> Result<Self, Error> {
        all_finite(&[l, r, b, t, n, f])?;
        if l == r {
            return Err(Error::DegenerateProjection("left equals right"));
        }
        if b == t {
            return Err(Error::DegenerateProjection("bottom equals top"));
        }
        if n == f {
            return Err(Error::DegenerateProjection("near equals far"));
        }
        let two = T::TWO;
        let z = T::ZERO;
        let m = Self::from_rows([
            [two / (r - l), z, z, -(r + l) / (r - l)],
            [z, two / (t - b), z, -(t + b) / (t - b)],
            [z, z, -two / (f - n), -(f + n) / (f - n)],
            [z, z, z, T::ONE],
        ]);
        if m.is_finite() { Ok(m) } else { Err(Error::Overflow) }
    }

    /// The perspective projection of `gluPerspective`, with the vertical field of view
    /// `fovy` in radians and `aspect = width / height`.
    ///
    /// Errors: `fovy` outside `(0, π)`, `aspect = 0`, `near ≤ 0`, `far ≤ 0`, `near = far`, or
    /// non-finite input.
    ///
    /// ```
    /// use frames3d::{Mat4, Point3};
    /// use approx::assert_abs_diff_eq;
    /// let p = Mat4::try_perspective(std::f32::consts::FRAC_PI_2, 2.0, 1.0, 100.0).unwrap();
    /// let q = p.try_project_point(Point3::new(2.0, 1.0, -1.0)).unwrap();
    /// assert_abs_diff_eq!(q, Point3::new(1.0, 1.0, -1.0), epsilon = 1e-6);
    /// assert!(Mat4::try_perspective(0.0, 1.0, 1.0, 100.0).is_err());
    /// ```
    #[inline]
    pub fn try_perspective(fovy: T, aspect: T, near: T, far: T) -> Result<Self, Error> {
        all_finite(&[fovy, aspect, near, far])?;
        if fovy <= T::ZERO || fovy >= T::PI {
            return Err(Error::DegenerateProjection("field of view must be in (0, pi)"));
        }
        if aspect == T::ZERO {
            return Err(Error::DegenerateProjection("aspect ratio is zero"));
        }
        if near <= T::ZERO || far <= T::ZERO {
            return Err(Error::DegenerateProjection("near and far must be positive"));
        }
        if near == far {
            return Err(Error::DegenerateProjection("near equals far"));
        }
        let (s, c) = (fovy * T::HALF).sin_cos();
        let cot = c / s;
        let z = T::ZERO;
        let dz = near - far;
        let m = Self::from_rows([
            [cot / aspect, z, z, z],
            [z, cot, z, z],
            [z, z, (far + near) / dz, T::TWO * far * near / dz],
            [z, z, -T::ONE, z],
        ]);
        if m.is_finite() { Ok(m) } else { Err(Error::Overflow) }
    }

    /// The viewing transform of `gluLookAt`: the eye at `eye` looks at `center`, with `up`
    /// pointing up; eye space is right-handed with the eye looking down −z.
    ///
    /// Errors: `eye = center` (no view direction), `up` parallel to the view direction or
    /// zero (no sideways direction), non-finite input.
    ///
    /// ```
    /// use frames3d::{Mat4, Point3, Vec3};
    /// use approx::assert_abs_diff_eq;
    /// let v = Mat4::try_look_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN, Vec3::Y).unwrap();
    /// assert_abs_diff_eq!(v.transform_point(Point3::ORIGIN), Point3::new(0.0, 0.0, -5.0), epsilon = 1e-6);
    /// assert!(Mat4::try_look_at(Point3::ORIGIN, Point3::ORIGIN, Vec3::Y).is_err());
    /// ```
    #[inline]
    pub fn try_look_at<S>(eye: Point<T, S>, center: Point<T, S>, up: Vector<T, S>) -> Result<Self, Error> {
        if !eye.is_finite() || !center.is_finite() || !up.is_finite() {
            return Err(Error::NonFinite);
        }
        let f =
            (center - eye).try_normalize().map_err(|_| Error::DegenerateProjection("eye equals center"))?;
        let s = f.cross(up).try_normalize().map_err(|e| {
            if e == Error::ZeroLength {
                Error::DegenerateProjection("up is zero or parallel to the view direction")
            } else {
                Error::Overflow
            }
        })?;
        let u = s.cross(f);
        let e = eye.to_vector();
        let z = T::ZERO;
        let m = Self::from_rows([
            [s.x, s.y, s.z, -s.dot(e)],
            [u.x, u.y, u.z, -u.dot(e)],
            [-f.x, -f.y, -f.z, f.dot(e)],
            [z, z, z, T::ONE],
        ]);
        if m.is_finite() { Ok(m) } else { Err(Error::Overflow) }
    }
}
