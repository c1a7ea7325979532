//! Bases and frames, and the lecture's change of frames `a = Mᵀ b`.

use core::marker::PhantomData;

use crate::{Affine, Error, Matrix3, Matrix4, Point, Real, Untyped, Vector, Vector4};

/// A basis `u₁, u₂, u₃` of the space `Parent`, defining the coordinates of the space `Local`.
///
/// The lecture's 3×3 change-of-basis matrix `M` has the new basis vectors as its **rows**
/// (`u₁ = a₁₁v₁ + a₁₂v₂ + a₁₃v₃`, …). If `a` are the coordinates of a vector in the old
/// basis and `b` in the new one, then `a = Mᵀ b` and `b = (Mᵀ)⁻¹ a`.
///
/// Use the aliases [`Basis3`](crate::Basis3) (`f32`) and [`DBasis3`](crate::DBasis3) (`f64`) for the
/// untyped space, or name the spaces: `Basis3<S>` here, `typed::DBasis3<S>` for `f64`.
///
/// ```
/// use frames3d::{Basis3, Vec3};
/// let b = Basis3::try_new(Vec3::new(1.0, 1.0, 0.0), Vec3::new(-1.0, 1.0, 0.0), Vec3::Z).unwrap();
/// let v = b.vector([1.0, 1.0, 0.0]); // u₁ + u₂
/// assert_eq!(v, Vec3::new(0.0, 2.0, 0.0));
/// assert_eq!(b.coordinates(v), [1.0, 1.0, 0.0]);
/// ```
pub struct Basis3<Local = Untyped, Parent = Untyped, T = f32> {
    /// `Mᵀ`: the basis vectors as columns.
    to_parent: Matrix3<T>,
    /// `(Mᵀ)⁻¹`.
    to_local: Matrix3<T>,
    spaces: PhantomData<fn(Local) -> Parent>,
}

/// The precision-generic name of [`Basis3`](crate::typed::Basis3) (`Basis<T, S>` for
/// `Basis3<S, T>`), for code generic over `f32` and `f64`.
pub type Basis<T, Local = Untyped, Parent = Untyped> = Basis3<Local, Parent, T>;

impl<T: Copy, L, P> Clone for Basis<T, L, P> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Copy, L, P> Copy for Basis<T, L, P> {}
impl<T: PartialEq, L, P> PartialEq for Basis<T, L, P> {
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.to_parent == o.to_parent
    }
}
impl<T: core::fmt::Debug, L, P> core::fmt::Debug for Basis<T, L, P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Basis").field("to_parent", &self.to_parent).finish()
    }
}

impl<T: Real, L, P> Basis<T, L, P> {
    /// The basis `u₁, u₂, u₃` of the space `P` (the parent), defining the space `L`.
    ///
    /// Linearly dependent vectors are [`Error::DependentBasis`] (numerically, as for
    /// [`Matrix3::try_inverse`]); non-finite ones [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Basis3, Error, Vec3};
    /// let dependent = Basis3::try_new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(2.0, 4.0, 6.0), Vec3::Z);
    /// assert_eq!(dependent.unwrap_err(), Error::DependentBasis);
    ///
    /// use frames3d::typed;
    /// enum Local {}
    /// enum Parent {}
    /// let b = typed::Basis3::<Local, Parent>::try_new(Vec3::new(2.0, 0.0, 0.0).with_space(), Vec3::Y.with_space(), Vec3::Z.with_space())?;
    /// assert_eq!(b.to_parent(typed::Vec3::<Local>::new(1.0, 0.0, 0.0)).x, 2.0);
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_new(u1: Vector<T, P>, u2: Vector<T, P>, u3: Vector<T, P>) -> Result<Self, Error> {
        let a = Matrix3::from_cols(u1, u2, u3);
        let inv =
            a.try_inverse().map_err(|e| if e == Error::Singular { Error::DependentBasis } else { e })?;
        Ok(Self { to_parent: a, to_local: inv, spaces: PhantomData })
    }

    /// The standard basis `(1,0,0), (0,1,0), (0,0,1)` (between the spaces `L` and `P`).
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// assert_eq!(Basis3::standard().vector([1.0, 2.0, 3.0]), Vec3::new(1.0, 2.0, 3.0));
    /// enum Local {}
    /// enum Parent {}
    /// let b = frames3d::typed::Basis3::<Local, Parent>::standard();
    /// assert_eq!(b.matrix(), frames3d::Mat3::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn standard() -> Self {
        Self { to_parent: Matrix3::IDENTITY, to_local: Matrix3::IDENTITY, spaces: PhantomData }
    }

    /// The basis vectors `[u₁, u₂, u₃]` in the parent's coordinates.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// assert_eq!(Basis3::standard().vectors(), [Vec3::X, Vec3::Y, Vec3::Z]);
    /// ```
    #[inline]
    #[must_use]
    pub fn vectors(&self) -> [Vector<T, P>; 3] {
        self.to_parent.m.map(Vector::from_array)
    }

    /// The lecture's change-of-basis matrix `M`: row `i` holds the coordinates of `uᵢ`.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// let b = Basis3::try_new(Vec3::new(1.0, 2.0, 3.0), Vec3::Y, Vec3::Z).unwrap();
    /// assert_eq!(b.matrix().row(0), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> Matrix3<T> {
        self.to_parent.transpose()
    }

    /// The vector `β₁u₁ + β₂u₂ + β₃u₃` of coordinates `b = (β₁, β₂, β₃)`, in the parent's
    /// coordinates: `a = Mᵀ b`.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// let b = Basis3::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z).unwrap();
    /// assert_eq!(b.vector([1.0, 1.0, 1.0]), Vec3::new(2.0, 1.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn vector(&self, b: [T; 3]) -> Vector<T, P> {
        self.to_parent * Vector::from_array(b)
    }

    /// The coordinates `b = (Mᵀ)⁻¹ a` of a vector given in the parent's coordinates `a`.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// let b = Basis3::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z).unwrap();
    /// assert_eq!(b.coordinates(Vec3::new(2.0, 1.0, 1.0)), [1.0, 1.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn coordinates(&self, a: Vector<T, P>) -> [T; 3] {
        (self.to_local * a).to_array()
    }

    /// A vector of the local space, expressed in the parent: `a = Mᵀ b`.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// enum Local {}
    /// enum Parent {}
    /// let b = frames3d::typed::Basis3::<Local, Parent>::try_new(Vec3::Y.with_space(), (-Vec3::X).with_space(), Vec3::Z.with_space()).unwrap();
    /// let v: frames3d::typed::Vec3<Parent> = b.to_parent(frames3d::typed::Vec3::<Local>::new(1.0, 0.0, 0.0));
    /// assert_eq!(v.to_array(), [0.0, 1.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_parent(&self, b: Vector<T, L>) -> Vector<T, P> {
        self.to_parent * b.with_space()
    }

    /// A vector of the parent space, expressed in the local one: `b = (Mᵀ)⁻¹ a`.
    ///
    /// ```
    /// use frames3d::{Basis3, Vec3};
    /// let b = Basis3::try_new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(-1.0, 0.0, 0.0), Vec3::Z).unwrap();
    /// assert_eq!(b.to_local(Vec3::Y), Vec3::X);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_local(&self, a: Vector<T, P>) -> Vector<T, L> {
        (self.to_local * a).with_space()
    }
}

/// A frame: a basis `u₁, u₂, u₃` and an origin `Q₀`, given in the parent frame's
/// coordinates; it defines the coordinates of the space `Local`.
///
/// A point of local coordinates `(β₁, β₂, β₃)` is `Q₀ + β₁u₁ + β₂u₂ + β₃u₃`; a vector is
/// `β₁u₁ + β₂u₂ + β₃u₃`. In homogeneous coordinates the lecture's 4×4 matrix `M` (rows: the
/// new basis vectors with a 0, then `Q₀` with a 1) changes frames by `a = Mᵀ b` and
/// `b = (Mᵀ)⁻¹ a`; [`to_parent`](Self::to_parent) is `Mᵀ` as an [`Affine`] transform.
///
/// Use the aliases [`Frame`](crate::Frame) (`f32`) and [`DFrame`](crate::DFrame) (`f64`) for the
/// untyped space, or name the spaces: `Frame<S>` here, `typed::DFrame<S>` for `f64`.
///
/// ```
/// use frames3d::{Frame, Point3, Vec3};
/// // A frame turned 90° about z, with its origin at (1, 0, 0).
/// let f = Frame::try_new(Vec3::Y, -Vec3::X, Vec3::Z, Point3::new(1.0, 0.0, 0.0)).unwrap();
/// let p = f.point([1.0, 0.0, 0.0]); // Q₀ + u₁
/// assert_eq!(p, Point3::new(1.0, 1.0, 0.0));
/// assert_eq!(f.point_coordinates(p), [1.0, 0.0, 0.0]);
/// ```
pub struct Frame<Local = Untyped, Parent = Untyped, T = f32> {
    basis: Basis<T, Local, Parent>,
    origin: Point<T, Parent>,
}

/// The precision-generic name of [`Frame`](crate::typed::Frame) (`CoordFrame<T, S>` for
/// `Frame<S, T>`), for code generic over `f32` and `f64`.
pub type CoordFrame<T, Local = Untyped, Parent = Untyped> = Frame<Local, Parent, T>;

impl<T: Copy, L, P> Clone for CoordFrame<T, L, P> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Copy, L, P> Copy for CoordFrame<T, L, P> {}
impl<T: PartialEq, L, P> PartialEq for CoordFrame<T, L, P> {
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.basis == o.basis && self.origin == o.origin
    }
}
impl<T: core::fmt::Debug, L, P> core::fmt::Debug for CoordFrame<T, L, P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CoordFrame").field("basis", &self.basis).field("origin", &self.origin).finish()
    }
}

impl<T: Real, L, P> CoordFrame<T, L, P> {
    /// The frame of basis `u₁, u₂, u₃` and origin `q0`, all in the parent's coordinates: the
    /// frame of the space `L` inside the space `P`.
    ///
    /// A dependent basis is [`Error::DependentBasis`]; non-finite input [`Error::NonFinite`].
    ///
    /// ```
    /// use frames3d::{Error, Frame, Point3, Vec3};
    /// let flat = Frame::try_new(Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 0.0), Point3::ORIGIN);
    /// assert_eq!(flat.unwrap_err(), Error::DependentBasis);
    ///
    /// use frames3d::typed;
    /// enum Body {}
    /// enum World {}
    /// let f = typed::Frame::<Body, World>::try_new(Vec3::X.with_space(), Vec3::Y.with_space(), Vec3::Z.with_space(), Point3::new(1.0, 0.0, 0.0).with_space())?;
    /// let p: typed::Point3<World> = f.to_parent() * typed::Point3::<Body>::ORIGIN;
    /// assert_eq!(p.x, 1.0);
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn try_new(
        u1: Vector<T, P>,
        u2: Vector<T, P>,
        u3: Vector<T, P>,
        q0: Point<T, P>,
    ) -> Result<Self, Error> {
        if !q0.is_finite() {
            return Err(Error::NonFinite);
        }
        let frame = Self { basis: Basis::try_new(u1, u2, u3)?, origin: q0 };
        // The inverse's shift −(Mᵀ)⁻¹Q₀ must be representable too.
        if frame.to_parent().is_finite() { Ok(frame) } else { Err(Error::Overflow) }
    }

    /// The standard frame: the standard basis at the origin (between the spaces `L` and `P`).
    ///
    /// ```
    /// use frames3d::{Frame, Point3};
    /// assert_eq!(Frame::standard().point([1.0, 2.0, 3.0]), Point3::new(1.0, 2.0, 3.0));
    /// enum Body {}
    /// enum World {}
    /// let f = frames3d::typed::Frame::<Body, World>::standard();
    /// assert_eq!(f.matrix(), frames3d::Mat4::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub fn standard() -> Self {
        Self { basis: Basis::standard(), origin: Point::ORIGIN }
    }

    /// The frame whose basis is the columns of `t`'s linear part and whose origin is `t`
    /// applied to the local origin: the frame in which `t` maps local coordinates to parent
    /// ones. Uses `t`'s stored inverse.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Transform, Vec3};
    /// let f = Frame::from_transform(&Transform::translation(Vec3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(f.origin(), Point3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_transform(t: &Affine<T, L, P>) -> Self {
        let (m, inv) = (t.matrix(), t.inverse_matrix());
        let basis = Basis { to_parent: m.to_mat3(), to_local: inv.to_mat3(), spaces: PhantomData };
        Self { basis, origin: Point::from_vector(m.translation_part().with_space()) }
    }

    /// The origin `Q₀`, in the parent's coordinates.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(1.0, 2.0, 3.0)).unwrap();
    /// assert_eq!(f.origin(), Point3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn origin(&self) -> Point<T, P> {
        self.origin
    }

    /// The basis.
    ///
    /// ```
    /// use frames3d::{Frame, Vec3};
    /// assert_eq!(Frame::standard().basis().vectors(), [Vec3::X, Vec3::Y, Vec3::Z]);
    /// ```
    #[inline]
    #[must_use]
    pub fn basis(&self) -> &Basis<T, L, P> {
        &self.basis
    }

    /// The lecture's 4×4 change-of-frame matrix `M`: rows `(uᵢ, 0)` and `(Q₀, 1)`.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(4.0, 5.0, 6.0)).unwrap();
    /// assert_eq!(f.matrix().to_rows()[3], [4.0, 5.0, 6.0, 1.0]);
    /// assert_eq!(f.matrix().transpose(), f.to_parent().matrix()); // Mᵀ
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> Matrix4<T> {
        self.parent_matrix().transpose()
    }

    fn parent_matrix(&self) -> Matrix4<T> {
        Matrix4::from_mat3_translation(self.basis.to_parent, self.origin.to_vector())
    }

    /// The transform from local to parent coordinates (`Mᵀ`), with its inverse.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// enum Body {}
    /// enum World {}
    /// let f = frames3d::typed::Frame::<Body, World>::standard();
    /// let p: frames3d::typed::Point3<World> = f.to_parent() * frames3d::typed::Point3::<Body>::new(1.0, 0.0, 0.0);
    /// assert_eq!(p.x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_parent(&self) -> Affine<T, L, P> {
        let inv_lin = self.basis.to_local;
        let inv = Matrix4::from_mat3_translation(inv_lin, -(inv_lin * self.origin.to_vector()));
        Affine::from_parts(self.parent_matrix(), inv)
    }

    /// The transform from parent to local coordinates (`(Mᵀ)⁻¹`).
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(1.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(f.from_parent() * Point3::new(1.0, 0.0, 0.0), Point3::ORIGIN);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_parent(&self) -> Affine<T, P, L> {
        self.to_parent().inverse()
    }

    /// The point `Q₀ + β₁u₁ + β₂u₂ + β₃u₃` of local coordinates `b`, in the parent's coordinates.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z, Point3::new(1.0, 1.0, 1.0)).unwrap();
    /// assert_eq!(f.point([1.0, 0.0, 0.0]), Point3::new(3.0, 1.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn point(&self, b: [T; 3]) -> Point<T, P> {
        self.origin + self.basis.vector(b)
    }

    /// The vector `β₁u₁ + β₂u₂ + β₃u₃` of local coordinates `b` (the origin plays no part).
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z, Point3::new(1.0, 1.0, 1.0)).unwrap();
    /// assert_eq!(f.vector([1.0, 0.0, 0.0]), Vec3::new(2.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn vector(&self, b: [T; 3]) -> Vector<T, P> {
        self.basis.vector(b)
    }

    /// The local coordinates of a point given in the parent's coordinates.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z, Point3::new(1.0, 1.0, 1.0)).unwrap();
    /// assert_eq!(f.point_coordinates(Point3::new(3.0, 1.0, 1.0)), [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_coordinates(&self, p: Point<T, P>) -> [T; 3] {
        self.basis.coordinates(p - self.origin)
    }

    /// The local coordinates of a vector given in the parent's coordinates.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3};
    /// let f = Frame::try_new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Z, Point3::new(1.0, 1.0, 1.0)).unwrap();
    /// assert_eq!(f.vector_coordinates(Vec3::new(2.0, 0.0, 0.0)), [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn vector_coordinates(&self, v: Vector<T, P>) -> [T; 3] {
        self.basis.coordinates(v)
    }

    /// The lecture's `a = Mᵀ b` on homogeneous coordinates: `b` in this frame (w = 1 for a
    /// point, 0 for a vector) to `a` in the parent.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3, Vec4};
    /// let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(1.0, 2.0, 3.0)).unwrap();
    /// assert_eq!(f.change_to_parent(Vec4::new(0.0, 0.0, 0.0, 1.0)), Vec4::new(1.0, 2.0, 3.0, 1.0));
    /// assert_eq!(f.change_to_parent(Vec4::new(1.0, 0.0, 0.0, 0.0)), Vec4::new(1.0, 0.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn change_to_parent(&self, b: Vector4<T>) -> Vector4<T> {
        self.parent_matrix() * b
    }

    /// The lecture's `b = (Mᵀ)⁻¹ a` on homogeneous coordinates: parent to this frame.
    ///
    /// ```
    /// use frames3d::{Frame, Point3, Vec3, Vec4};
    /// let f = Frame::try_new(Vec3::X, Vec3::Y, Vec3::Z, Point3::new(1.0, 2.0, 3.0)).unwrap();
    /// assert_eq!(f.change_to_local(Vec4::new(1.0, 2.0, 3.0, 1.0)), Vec4::new(0.0, 0.0, 0.0, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn change_to_local(&self, a: Vector4<T>) -> Vector4<T> {
        self.to_parent().inverse_matrix() * a
    }
}
