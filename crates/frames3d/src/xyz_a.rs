//! What `Vec3A` and `Point3A` share: three `f32` in one 16-byte register, read as the plain
//! type through `Deref`, converted to and from it, and compared on the three coordinates.

/// Generates the traits, constructors and conversions of a register type `$name` whose
/// coordinates read as the plain type `$plain` (`$from`/`$to` name the conversions).
macro_rules! impl_xyz_a_common {
    ($name:ident, $plain:ident, $alias:literal, $what:literal, $from:ident, $to:ident) => {
        impl<S> Clone for $name<S> {
            #[inline]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<S> Copy for $name<S> {}

        impl<S> PartialEq for $name<S> {
            /// Equal coordinates (the padding lane is not compared).
            #[inline]
            fn eq(&self, o: &Self) -> bool {
                self.to_array() == o.to_array()
            }
        }

        impl<S> core::fmt::Debug for $name<S> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_struct($alias).field("x", &self.x).field("y", &self.y).field("z", &self.z).finish()
            }
        }

        impl<S> core::fmt::Display for $name<S> {
            /// `(x, y, z)`, as the plain type prints.
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                core::fmt::Display::fmt(&self.$to(), f)
            }
        }

        impl<S> Default for $name<S> {
            /// All coordinates zero.
            #[inline]
            fn default() -> Self {
                Self::new(0.0, 0.0, 0.0)
            }
        }

        impl<S> core::ops::Deref for $name<S> {
            type Target = $plain<S, f32>;
            /// The coordinates as the plain type, so that `v.x` reads them.
            #[inline]
            fn deref(&self) -> &$plain<S, f32> {
                // SAFETY: the plain type is `repr(C)` with three f32 at offsets 0, 4, 8 (and a
                // zero-sized marker), alignment 4; `F32x4` holds lanes x, y, z at those
                // offsets, is 16 bytes and aligned to 16.
                unsafe { &*(self as *const Self).cast::<$plain<S, f32>>() }
            }
        }

        impl<S> core::ops::DerefMut for $name<S> {
            /// The coordinates as the plain type, so that `v.x = 1.0` writes one.
            #[inline]
            fn deref_mut(&mut self) -> &mut $plain<S, f32> {
                // SAFETY: as in `deref`; every bit pattern is a valid f32 in every lane.
                unsafe { &mut *(self as *mut Self).cast::<$plain<S, f32>>() }
            }
        }

        impl<S> $name<S> {
            /// The value of four lanes (the fourth is padding).
            #[inline]
            pub(crate) const fn from_lanes(v: F32x4) -> Self {
                Self { v, space: PhantomData }
            }

            #[doc = concat!("A ", $what, " with coordinates `(x, y, z)`.")]
            ///
            /// ```
            #[doc = concat!("let v = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            /// assert_eq!((v.x, v.y, v.z), (1.0, 2.0, 3.0));
            /// ```
            #[inline]
            #[must_use]
            pub const fn new(x: f32, y: f32, z: f32) -> Self {
                // The padding repeats z, as glam's does, so that a quotient's padding is z / z'.
                Self::from_lanes(f32x4::from_array([x, y, z, z]))
            }

            /// From an array `[x, y, z]`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::from_array([1.0, 2.0, 3.0]).y, 2.0);")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn from_array(a: [f32; 3]) -> Self {
                Self::new(a[0], a[1], a[2])
            }

            /// The coordinates `[x, y, z]`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn to_array(self) -> [f32; 3] {
                let [x, y, z, _] = f32x4::to_array(self.v);
                [x, y, z]
            }

            #[doc = concat!("From a `", stringify!($plain), "` (also `From`).")]
            ///
            /// ```
            #[doc = concat!("let p = frames3d::", stringify!($plain), "::new(1.0, 2.0, 3.0);")]
            #[doc = concat!("assert_eq!(frames3d::", $alias, "::", stringify!($from), "(p).to_array(), p.to_array());")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn $from(v: $plain<S, f32>) -> Self {
                Self::new(v.x, v.y, v.z)
            }

            #[doc = concat!("The `", stringify!($plain), "` of the same coordinates (also `From`).")]
            ///
            /// ```
            #[doc = concat!("let v = frames3d::", $alias, "::new(1.0, 2.0, 3.0);")]
            #[doc = concat!("assert_eq!(v.", stringify!($to), "(), frames3d::", stringify!($plain), "::new(1.0, 2.0, 3.0));")]
            /// ```
            #[inline]
            #[must_use]
            pub const fn $to(self) -> $plain<S, f32> {
                let [x, y, z] = self.to_array();
                $plain::new(x, y, z)
            }

            /// True if no coordinate is infinite or NaN.
            ///
            /// ```
            #[doc = concat!("assert!(frames3d::", $alias, "::new(1.0, 2.0, 3.0).is_finite());")]
            #[doc = concat!("assert!(!frames3d::", $alias, "::new(0.0, f32::INFINITY, 0.0).is_finite());")]
            /// ```
            #[inline]
            #[must_use]
            pub fn is_finite(self) -> bool {
                self.$to().is_finite()
            }

            /// True if any coordinate is NaN.
            ///
            /// ```
            #[doc = concat!("assert!(frames3d::", $alias, "::new(0.0, f32::NAN, 0.0).is_nan());")]
            /// ```
            #[inline]
            #[must_use]
            pub fn is_nan(self) -> bool {
                self.$to().is_nan()
            }

            /// The same coordinates, relabelled as being in the space `S2`.
            ///
            /// ```
            /// enum World {}
            #[doc = concat!("let w: frames3d::typed::", $alias, "<World> = frames3d::", $alias, "::new(1.0, 0.0, 0.0).with_space();")]
            /// assert_eq!(w.to_array(), [1.0, 0.0, 0.0]);
            /// ```
            #[inline]
            #[must_use]
            pub const fn with_space<S2>(self) -> $name<S2> {
                $name::from_lanes(self.v)
            }
        }

        impl<S> From<$plain<S, f32>> for $name<S> {
            #[inline]
            fn from(v: $plain<S, f32>) -> Self {
                Self::$from(v)
            }
        }

        impl<S> From<$name<S>> for $plain<S, f32> {
            #[inline]
            fn from(v: $name<S>) -> Self {
                v.$to()
            }
        }

        impl<S> From<[f32; 3]> for $name<S> {
            #[inline]
            fn from(a: [f32; 3]) -> Self {
                Self::from_array(a)
            }
        }

        impl<S> From<$name<S>> for [f32; 3] {
            #[inline]
            fn from(v: $name<S>) -> Self {
                v.to_array()
            }
        }
    };
}
pub(crate) use impl_xyz_a_common;

#[cfg(test)]
mod tests {
    //! `Vec3A` against `Vec3` and `Point3A` against `Point3`, bit for bit, on values of every
    //! magnitude and the specials; run under qemu on aarch64 too (the NEON backend).
    use crate::{Point3, Point3A, Vec3 as V, Vec3A as A};

    fn values() -> impl Iterator<Item = [f32; 3]> {
        let specials =
            [0.0, -0.0, 1.0, -1.5, 1e-40, -1e-45, 1e38, -3e38, f32::INFINITY, f32::NAN, 1e-20, 1e20];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        (0..4000).map(move |i| {
            core::array::from_fn(|_| {
                let r = next();
                if i % 7 == 0 {
                    specials[(r % specials.len() as u64) as usize]
                } else {
                    // Random sign, mantissa and an exponent over the whole finite range.
                    f32::from_bits((r as u32 & 0x807f_ffff) | ((((r >> 32) % 254) as u32 + 1) << 23))
                }
            })
        })
    }

    /// The bits, with every NaN as one (neither Rust nor IEEE fixes which NaN an operation
    /// returns, and the compiler may swap the operands of a sum).
    fn bits(x: f32) -> u32 {
        if x.is_nan() { f32::NAN.to_bits() } else { x.to_bits() }
    }

    fn bits3(a: [f32; 3]) -> [u32; 3] {
        a.map(bits)
    }

    fn same(a: impl Into<[f32; 3]>, v: impl Into<[f32; 3]>) {
        let (a, v) = (a.into(), v.into());
        assert_eq!(bits3(a), bits3(v), "{a:?} against {v:?}");
    }

    #[test]
    fn operations_give_the_bits_of_vec3() {
        let vals: Vec<[f32; 3]> = values().collect();
        for w in vals.windows(2) {
            let (p, q) = (w[0], w[1]);
            let (a, b, u, v) = (A::from_array(p), A::from_array(q), V::from_array(p), V::from_array(q));
            same(a + b, u + v);
            same(a - b, u - v);
            same(a * b, u * v);
            same(a / b, u / v);
            same(a * q[1], u * q[1]);
            same(a / q[1], u / q[1]);
            same(-a, -u);
            same(a.abs(), u.abs());
            same(a.cross(b), u.cross(v));
            same(a.min(b), u.min(v));
            same(a.max(b), u.max(v));
            same(a.lerp(b, 0.3), u.lerp(v, 0.3));
            assert_eq!(bits(a.dot(b)), bits(u.dot(v)));
            assert_eq!(bits(a.length()), bits(u.length()));
            assert_eq!(
                a.try_normalize().map(|n| bits3(n.to_array())),
                u.try_normalize().map(|n| bits3(n.to_array()))
            );
            // Their own path to the rare case (its lanes in registers), so tested apart.
            same(a.normalize_or(b), u.normalize_or(v));
            same(a.normalize_or_zero(), u.normalize_or_zero());
            assert_eq!(a.is_finite(), u.is_finite());
            assert_eq!(a.is_nan(), u.is_nan());
            assert_eq!(a.is_normalized(), u.is_normalized());
            let mut c = a;
            c += b;
            c *= 2.0;
            same(c, (u + v) * 2.0);
            let (pa, qa, pp, qp) = (
                Point3A::from_array(p),
                Point3A::from_array(q),
                Point3::from_array(p),
                Point3::from_array(q),
            );
            same(pa - qa, pp - qp);
            same(pa + b, pp + v);
            same(pa - b, pp - v);
            same(pa.lerp(qa, 0.3), pp.lerp(qp, 0.3));
            same(pa.midpoint(qa), pp.midpoint(qp));
            assert_eq!(bits(pa.distance(qa)), bits(pp.distance(qp)));
            assert_eq!(pa.is_finite(), pp.is_finite());
        }
    }

    #[test]
    fn affine_maps_give_the_bits_of_the_plain_types() {
        let vs: [[f32; 3]; 64] = {
            let mut it = values();
            core::array::from_fn(|_| it.next().unwrap())
        };
        for w in vs.windows(5) {
            let m = crate::Mat4::from_cols_array(&[
                w[0][0], w[0][1], w[0][2], 0.0, w[1][0], w[1][1], w[1][2], 0.0, w[2][0], w[2][1], w[2][2],
                0.0, w[3][0], w[3][1], w[3][2], 1.0,
            ]);
            let t = crate::Affine3A::try_from_matrix(m).unwrap();
            same(t * A::from_array(w[4]), t * V::from_array(w[4]));
            same(t * Point3A::from_array(w[4]), t * Point3::from_array(w[4]));
        }
    }

    #[test]
    fn fields_read_and_write_through_deref() {
        let mut a = A::new(1.0, 2.0, 3.0);
        a.y = 5.0;
        a[2] = 7.0;
        assert_eq!(a.to_array(), [1.0, 5.0, 7.0]);
        assert_eq!(a.x + a.y + a.z, 13.0);
        assert_eq!(core::mem::align_of::<A>(), 16);
        let mut p = Point3A::ORIGIN;
        p.z = 2.0;
        assert_eq!(p.to_point3(), Point3::new(0.0, 0.0, 2.0));
        assert_eq!((core::mem::size_of::<Point3A>(), core::mem::align_of::<Point3A>()), (16, 16));
    }
}
