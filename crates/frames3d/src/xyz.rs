//! What points, vectors and normals share: three coordinates and a space.

/// Generates the constructors, conversions and checks common to the three-coordinate types.
macro_rules! impl_xyz_common {
    ($name:ident, $alias:literal, $what:literal) => {
        impl<T: Real> $name<T, Untyped> {
            #[doc = concat!("A ", $what, " with coordinates `(x, y, z)` in the untyped space.")]
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            /// assert_eq!((a.x, a.y, a.z), (1.0, 2.0, 3.0));
            /// ```
            #[inline]
            pub const fn new(x: T, y: T, z: T) -> Self {
                Self { x, y, z, space: PhantomData }
            }

            /// From an array `[x, y, z]`.
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::from_array([1.0, 2.0, 3.0]);")]
            /// assert_eq!(a.y, 2.0);
            /// ```
            #[inline]
            pub const fn from_array(a: [T; 3]) -> Self {
                Self::new(a[0], a[1], a[2])
            }

        }

        impl<T: Real, S> $name<T, S> {
            #[doc = concat!("A ", $what, " with coordinates `(x, y, z)` in the space `S`.")]
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let a = frames3d::", $alias, "::<World>::new_in(1.0, 2.0, 3.0);")]
            /// assert_eq!(a.to_array(), [1.0, 2.0, 3.0]);
            /// ```
            #[inline]
            pub const fn new_in(x: T, y: T, z: T) -> Self {
                Self { x, y, z, space: PhantomData }
            }

            /// From an array `[x, y, z]`, in the space `S`.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let a = frames3d::", $alias, "::<World>::from_array_in([1.0, 2.0, 3.0]);")]
            /// assert_eq!(a.y, 2.0);
            /// ```
            #[inline]
            pub const fn from_array_in(a: [T; 3]) -> Self {
                Self::new_in(a[0], a[1], a[2])
            }


            /// The coordinates as an array `[x, y, z]`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);")]
            /// ```
            #[inline]
            pub const fn to_array(self) -> [T; 3] {
                [self.x, self.y, self.z]
            }

            /// True if no coordinate is infinite or NaN.
            ///
            /// ```
            #[doc = concat!("assert!(frames3d::", $alias, "::new(1.0, 2.0, 3.0).is_finite());")]
            #[doc = concat!("assert!(!frames3d::", $alias, "::new(1.0, f32::NAN, 3.0).is_finite());")]
            /// ```
            #[inline]
            pub fn is_finite(self) -> bool {
                // v − v is +0 for finite v and NaN otherwise: one branch-free sum to test,
                // which vectorises, where three `is_finite` each take an integer round trip.
                let z = T::ZERO;
                (self.x - self.x) + (self.y - self.y) + (self.z - self.z) == z
            }

            /// True if any coordinate is NaN.
            ///
            /// ```
            #[doc = concat!("assert!(frames3d::", $alias, "::new(0.0, f32::NAN, 0.0).is_nan());")]
            /// ```
            #[inline]
            pub fn is_nan(self) -> bool {
                self.x.is_nan() || self.y.is_nan() || self.z.is_nan()
            }

            /// The same coordinates, declared to be in another space.
            ///
            /// This is the explicit escape hatch of the typed spaces: nothing is computed.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let a = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            #[doc = concat!("let w: frames3d::", $alias, "<World> = a.cast_space();")]
            /// assert_eq!(w.to_array(), a.to_array());
            /// ```
            #[inline]
            pub const fn cast_space<S2>(self) -> $name<T, S2> {
                $name { x: self.x, y: self.y, z: self.z, space: PhantomData }
            }

            /// The same coordinates in the untyped space.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let w = frames3d::", $alias, "::<World>::new_in(1.0, 2.0, 3.0);")]
            #[doc = concat!("assert_eq!(w.to_untyped(), frames3d::", $alias, "::new(1.0, 2.0, 3.0));")]
            /// ```
            #[inline]
            pub const fn to_untyped(self) -> $name<T, Untyped> {
                self.cast_space()
            }

            /// Converted to another precision (`f32` ↔ `f64`), rounding to nearest.
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::new(0.1, 0.2, 0.3);")]
            /// let d = a.cast::<f64>();
            /// assert_eq!(d.x, 0.1f32 as f64);
            /// ```
            #[inline]
            pub fn cast<U: Real>(self) -> $name<U, S> {
                $name::new_in(
                    U::from_f64(self.x.to_f64()),
                    U::from_f64(self.y.to_f64()),
                    U::from_f64(self.z.to_f64()),
                )
            }
        }

        impl<T: Real, S> From<[T; 3]> for $name<T, S> {
            #[inline]
            fn from(a: [T; 3]) -> Self {
                Self::from_array_in(a)
            }
        }

        impl<T: Real, S> From<$name<T, S>> for [T; 3] {
            #[inline]
            fn from(v: $name<T, S>) -> Self {
                v.to_array()
            }
        }

        impl<T: Real, S> core::ops::Index<usize> for $name<T, S> {
            type Output = T;
            /// Coordinate `i` (0 = x, 1 = y, 2 = z).
            ///
            /// # Panics
            /// If `i > 2`.
            #[inline]
            fn index(&self, i: usize) -> &T {
                match i {
                    0 => &self.x,
                    1 => &self.y,
                    2 => &self.z,
                    _ => panic!(concat!($what, " index {} out of range 0..3"), i),
                }
            }
        }

        impl<T: Real, S> Default for $name<T, S> {
            /// All coordinates zero.
            #[inline]
            fn default() -> Self {
                Self::new_in(T::ZERO, T::ZERO, T::ZERO)
            }
        }

        impl<T: Real, S> core::fmt::Display for $name<T, S> {
            /// `(x, y, z)`, honouring a precision such as `{:.3}`.
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                match f.precision() {
                    Some(p) => write!(f, "({:.p$}, {:.p$}, {:.p$})", self.x, self.y, self.z),
                    None => write!(f, "({}, {}, {})", self.x, self.y, self.z),
                }
            }
        }
    };
}
pub(crate) use impl_xyz_common;
