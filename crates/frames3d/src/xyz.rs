//! What points, vectors and normals share: three coordinates and a space.

/// Generates the constructors, conversions and checks common to the three-coordinate types.
macro_rules! impl_xyz_common {
    ($name:ident, $alias:literal, $what:literal) => {
        impl<T: Real, S> $name<T, S> {
            #[doc = concat!("A ", $what, " with coordinates `(x, y, z)`, in the space the context gives it")]
            /// (untyped through the crate-root alias; see [`typed`](crate::typed)).
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            /// assert_eq!((a.x, a.y, a.z), (1.0, 2.0, 3.0));
            /// enum World {}
            #[doc = concat!("let w: frames3d::typed::", $alias, "<World> = frames3d::typed::", $alias, "::new(1.0, 2.0, 3.0);")]
            /// assert_eq!(w.to_array(), [1.0, 2.0, 3.0]);
            /// ```
            #[inline]
            #[must_use]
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
            #[must_use]
            pub const fn from_array(a: [T; 3]) -> Self {
                Self::new(a[0], a[1], a[2])
            }

            /// From the first three elements of a slice, or `None` if it is shorter.
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::from_slice(&[1.0, 2.0, 3.0, 4.0]).unwrap();")]
            /// assert_eq!(a.z, 3.0);
            #[doc = concat!("assert!(frames3d::", $alias, "::from_slice(&[1.0]).is_none());")]
            /// ```
            #[inline]
            #[must_use]
            pub fn from_slice(s: &[T]) -> Option<Self> {
                match s {
                    [x, y, z, ..] => Some(Self::new(*x, *y, *z)),
                    _ => None,
                }
            }

            /// The component-wise minimum (a NaN loses to a number).
            ///
            /// ```
            #[doc = concat!("use frames3d::", $alias, ";")]
            #[doc = concat!("assert_eq!(", $alias, "::new(1.0, 5.0, -2.0).min(", $alias, "::new(3.0, 4.0, -1.0)), ", $alias, "::new(1.0, 4.0, -2.0));")]
            /// ```
            #[inline]
            #[must_use]
            pub fn min(self, o: Self) -> Self {
                Self::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
            }

            /// The component-wise maximum (a NaN loses to a number).
            ///
            /// ```
            #[doc = concat!("use frames3d::", $alias, ";")]
            #[doc = concat!("assert_eq!(", $alias, "::new(1.0, 5.0, -2.0).max(", $alias, "::new(3.0, 4.0, -1.0)), ", $alias, "::new(3.0, 5.0, -1.0));")]
            /// ```
            #[inline]
            #[must_use]
            pub fn max(self, o: Self) -> Self {
                Self::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
            }

            /// Each coordinate clamped to `[min, max]` component-wise (`max(min)` then `min(max)`,
            /// so a bound pair in the wrong order gives `max`, never a panic).
            ///
            /// ```
            #[doc = concat!("use frames3d::", $alias, ";")]
            #[doc = concat!("let c = ", $alias, "::new(-5.0, 0.5, 9.0).clamp(", $alias, "::new(0.0, 0.0, 0.0), ", $alias, "::new(1.0, 1.0, 1.0));")]
            #[doc = concat!("assert_eq!(c, ", $alias, "::new(0.0, 0.5, 1.0));")]
            /// ```
            #[inline]
            #[must_use]
            pub fn clamp(self, min: Self, max: Self) -> Self {
                self.max(min).min(max)
            }

            /// The smallest coordinate.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::new(3.0, -1.0, 2.0).min_element(), -1.0);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn min_element(self) -> T {
                self.x.min(self.y).min(self.z)
            }

            /// The largest coordinate.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::new(3.0, -1.0, 2.0).max_element(), 3.0);")]
            /// ```
            #[inline]
            #[must_use]
            pub fn max_element(self) -> T {
                self.x.max(self.y).max(self.z)
            }

            /// The coordinates as an array `[x, y, z]`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);")]
            /// ```
            #[inline]
            #[must_use]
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
            #[must_use]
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
            #[must_use]
            pub fn is_nan(self) -> bool {
                self.x.is_nan() || self.y.is_nan() || self.z.is_nan()
            }

            /// The same coordinates, relabelled as being in the space `S2`.
            ///
            /// This is the explicit escape hatch of the typed spaces: nothing is computed.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let a = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            #[doc = concat!("let w: frames3d::typed::", $alias, "<World> = a.with_space();")]
            /// assert_eq!(w.to_array(), a.to_array());
            /// ```
            #[inline]
            #[must_use]
            pub const fn with_space<S2>(self) -> $name<T, S2> {
                $name { x: self.x, y: self.y, z: self.z, space: PhantomData }
            }

            /// The same coordinates in the untyped space.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let w = frames3d::typed::", $alias, "::<World>::new(1.0, 2.0, 3.0);")]
            #[doc = concat!("assert_eq!(w.to_untyped(), frames3d::", $alias, "::new(1.0, 2.0, 3.0));")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn to_untyped(self) -> $name<T, Untyped> {
                self.with_space()
            }

            /// Converted to another precision (`f32` ↔ `f64`), rounding to nearest.
            ///
            /// ```
            #[doc = concat!("let a = frames3d::", $alias, "::new(0.1, 0.2, 0.3);")]
            /// let d = a.cast::<f64>();
            /// assert_eq!(d.x, 0.1f32 as f64);
            /// ```
            #[inline]
            #[must_use]
            pub fn cast<U: Real>(self) -> $name<U, S> {
                $name::new(
                    U::from_f64(self.x.to_f64()),
                    U::from_f64(self.y.to_f64()),
                    U::from_f64(self.z.to_f64()),
                )
            }
        }

        impl<T: Real, S> From<[T; 3]> for $name<T, S> {
            #[inline]
            fn from(a: [T; 3]) -> Self {
                Self::from_array(a)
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

        impl<T: Real, S> core::ops::IndexMut<usize> for $name<T, S> {
            /// Coordinate `i` (0 = x, 1 = y, 2 = z), to change it.
            ///
            /// # Panics
            /// If `i > 2`, as a slice does.
            #[inline]
            fn index_mut(&mut self, i: usize) -> &mut T {
                match i {
                    0 => &mut self.x,
                    1 => &mut self.y,
                    2 => &mut self.z,
                    _ => panic!(concat!($what, " index {} out of range 0..3"), i),
                }
            }
        }

        impl<T: Real, S> Default for $name<T, S> {
            /// All coordinates zero.
            #[inline]
            fn default() -> Self {
                Self::new(T::ZERO, T::ZERO, T::ZERO)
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
