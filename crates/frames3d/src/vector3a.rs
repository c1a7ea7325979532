//! `Vec3A`: an `f32` vector held in one 16-byte SIMD register, as glam's `Vec3A`.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Deref, DerefMut, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::kernels::f32x4::{self, F32x4};
use crate::typed::{Affine3A, Vec3};
use crate::{Error, Float, Untyped};

/// An `f32` vector in one 16-byte SIMD register (SSE2 on x86-64, NEON on aarch64): glam's
/// `Vec3A`, for arithmetic-heavy loops.
///
/// A [`Vec3`](crate::typed::Vec3) is three floats, 12 bytes; moving one through a function
/// call or a loop takes several instructions, and every operation loads and stores lanes.
/// A `Vec3A` is 16 bytes, aligned to 16, passed and returned in one register, and its
/// arithmetic is one instruction per operation. It computes the same operations in the same
/// order as `Vec3`, so the results are the same bits; convert with `From` both ways.
///
/// The coordinates read and write through [`Deref`] to a `Vec3` (`v.x`, `v.y = 2.0`). The
/// fourth lane is padding and never a coordinate: equality, `is_finite` and the conversions
/// ignore it.
///
/// ```
/// use frames3d::{Vec3, Vec3A};
/// let mut v = Vec3A::new(1.0, 2.0, 3.0);
/// v += Vec3A::X * 2.0;
/// assert_eq!((v.x, v.y, v.z), (3.0, 2.0, 3.0));
/// assert_eq!(v.cross(Vec3A::Y), Vec3A::from(Vec3::new(3.0, 2.0, 3.0).cross(Vec3::Y)));
/// assert_eq!(core::mem::size_of::<Vec3A>(), 16);
/// ```
#[repr(transparent)]
pub struct Vec3A<S = Untyped> {
    v: F32x4,
    space: PhantomData<fn() -> S>,
}

impl<S> Clone for Vec3A<S> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for Vec3A<S> {}

impl<S> PartialEq for Vec3A<S> {
    /// Equal coordinates (the padding lane is not compared).
    #[inline]
    fn eq(&self, o: &Self) -> bool {
        self.to_array() == o.to_array()
    }
}

impl<S> core::fmt::Debug for Vec3A<S> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Vec3A").field("x", &self.x).field("y", &self.y).field("z", &self.z).finish()
    }
}

impl<S> core::fmt::Display for Vec3A<S> {
    /// `(x, y, z)`, as a `Vec3` prints.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.to_vec3(), f)
    }
}

impl<S> Default for Vec3A<S> {
    /// The zero vector.
    #[inline]
    fn default() -> Self {
        Self::ZERO
    }
}

impl<S> Deref for Vec3A<S> {
    type Target = Vec3<S, f32>;
    /// The coordinates as a `Vec3`, so that `v.x` reads them.
    #[inline]
    fn deref(&self) -> &Vec3<S, f32> {
        // SAFETY: `Vec3<S, f32>` is `repr(C)` with three f32 at offsets 0, 4, 8 (and a
        // zero-sized marker), alignment 4; `F32x4` holds lanes x, y, z at those offsets, is
        // 16 bytes and aligned to 16.
        unsafe { &*(self as *const Self).cast::<Vec3<S, f32>>() }
    }
}

impl<S> DerefMut for Vec3A<S> {
    /// The coordinates as a `Vec3`, so that `v.x = 1.0` writes one.
    #[inline]
    fn deref_mut(&mut self) -> &mut Vec3<S, f32> {
        // SAFETY: as in `deref`; every bit pattern is a valid f32 in every lane.
        unsafe { &mut *(self as *mut Self).cast::<Vec3<S, f32>>() }
    }
}

impl<S> Vec3A<S> {
    const fn from_lanes(v: F32x4) -> Self {
        Self { v, space: PhantomData }
    }

    /// A vector with coordinates `(x, y, z)`.
    ///
    /// ```
    /// let v = frames3d::Vec3A::new(1.0, 2.0, 3.0);
    /// assert_eq!((v.x, v.y, v.z), (1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(x: f32, y: f32, z: f32) -> Self {
        // The padding repeats z, as glam's does, so that a quotient's padding is z / z'.
        Self::from_lanes(f32x4::from_array([x, y, z, z]))
    }

    /// The zero vector.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::ZERO.to_array(), [0.0; 3]);
    /// ```
    pub const ZERO: Self = Self::new(0.0, 0.0, 0.0);
    /// All ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::ONE.to_array(), [1.0; 3]);
    /// ```
    pub const ONE: Self = Self::new(1.0, 1.0, 1.0);
    /// All minus ones.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::NEG_ONE.to_array(), [-1.0; 3]);
    /// ```
    pub const NEG_ONE: Self = Self::new(-1.0, -1.0, -1.0);
    /// The unit vector along x.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::X.to_array(), [1.0, 0.0, 0.0]);
    /// ```
    pub const X: Self = Self::new(1.0, 0.0, 0.0);
    /// The unit vector along y.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::Y.to_array(), [0.0, 1.0, 0.0]);
    /// ```
    pub const Y: Self = Self::new(0.0, 1.0, 0.0);
    /// The unit vector along z.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::Z.to_array(), [0.0, 0.0, 1.0]);
    /// ```
    pub const Z: Self = Self::new(0.0, 0.0, 1.0);

    /// All three coordinates `v`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::splat(2.0).to_array(), [2.0; 3]);
    /// ```
    #[inline]
    #[must_use]
    pub fn splat(v: f32) -> Self {
        Self::from_lanes(f32x4::splat(v))
    }

    /// From an array `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::from_array([1.0, 2.0, 3.0]).y, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [f32; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// The coordinates `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [f32; 3] {
        let [x, y, z, _] = f32x4::to_array(self.v);
        [x, y, z]
    }

    /// From a `Vec3` (also `From`).
    ///
    /// ```
    /// use frames3d::{Vec3, Vec3A};
    /// assert_eq!(Vec3A::from_vec3(Vec3::X), Vec3A::X);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_vec3(v: Vec3<S, f32>) -> Self {
        Self::new(v.x, v.y, v.z)
    }

    /// The `Vec3` of the same coordinates (also `From`).
    ///
    /// ```
    /// use frames3d::{Vec3, Vec3A};
    /// assert_eq!(Vec3A::Z.to_vec3(), Vec3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_vec3(self) -> Vec3<S, f32> {
        let [x, y, z] = self.to_array();
        Vec3::new(x, y, z)
    }

    /// Dot product, `(x·x' + y·y') + z·z'` as `Vec3::dot`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 2.0, 3.0).dot(Vec3A::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> f32 {
        f32x4::dot3(self.v, o.v)
    }

    /// Cross product, right-handed: `X × Y = Z`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::X.cross(Vec3A::Y), Vec3A::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::from_lanes(f32x4::cross(self.v, o.v))
    }

    /// Squared length.
    ///
    /// ```
    /// assert_eq!(frames3d::Vec3A::new(1.0, 2.0, 2.0).length_squared(), 9.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> f32 {
        self.dot(self)
    }

    /// Euclidean length, right wherever it is representable, as
    /// [`Vec3::length`](crate::typed::Vec3::length).
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 2.0, 2.0).length(), 3.0);
    /// assert_eq!(Vec3A::new(3e30, 4e30, 0.0).length(), 5e30);
    /// ```
    #[inline]
    #[must_use]
    pub fn length(self) -> f32 {
        let n = self.length_squared();
        if n.is_positive_normal() { n.sqrt() } else { self.to_vec3().length() }
    }

    /// The distance between the tips of two vectors from one origin, `|self − o|`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::X.distance(Vec3A::new(1.0, 3.0, 4.0)), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> f32 {
        (self - o).length()
    }

    /// The unit vector in the same direction, or [`Error::ZeroLength`] for a zero vector and
    /// [`Error::NonFinite`] for an infinite or NaN one; exact in direction at every scale, as
    /// [`Vec3::try_normalize`](crate::typed::Vec3::try_normalize).
    ///
    /// ```
    /// use frames3d::{Error, Vec3A};
    /// assert_eq!(Vec3A::new(0.0, 3.0, 4.0).try_normalize(), Ok(Vec3A::new(0.0, 0.6, 0.8)));
    /// assert_eq!(Vec3A::ZERO.try_normalize(), Err(Error::ZeroLength));
    /// assert_eq!(Vec3A::new(f32::NAN, 0.0, 0.0).try_normalize(), Err(Error::NonFinite));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        let ls = self.length_squared();
        if ls.is_positive_normal() {
            return Ok(self / ls.sqrt());
        }
        self.to_vec3().try_normalize().map(Self::from_vec3)
    }

    /// The unit vector in the same direction, or `fallback` where
    /// [`try_normalize`](Self::try_normalize) fails.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::ZERO.normalize_or(Vec3A::Z), Vec3A::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        self.try_normalize().unwrap_or(fallback)
    }

    /// The unit vector in the same direction, or zero where
    /// [`try_normalize`](Self::try_normalize) fails.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(0.0, 0.0, 5.0).normalize_or_zero(), Vec3A::Z);
    /// assert_eq!(Vec3A::ZERO.normalize_or_zero(), Vec3A::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or(Self::ZERO)
    }

    /// True if the length is 1 within `4ε` in the squared length, as `Vec3::is_normalized`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert!(Vec3A::X.is_normalized());
    /// assert!(!Vec3A::ONE.is_normalized());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_normalized(self) -> bool {
        self.to_vec3().is_normalized()
    }

    /// The absolute value of each coordinate.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(-1.0, 2.0, -3.0).abs(), Vec3A::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn abs(self) -> Self {
        Self::from_lanes(f32x4::abs(self.v))
    }

    /// The component-wise minimum (a NaN loses to a number), as `Vec3::min`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 5.0, -2.0).min(Vec3A::new(3.0, 4.0, -1.0)), Vec3A::new(1.0, 4.0, -2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn min(self, o: Self) -> Self {
        Self::from_vec3(self.to_vec3().min(o.to_vec3()))
    }

    /// The component-wise maximum (a NaN loses to a number), as `Vec3::max`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::new(1.0, 5.0, -2.0).max(Vec3A::new(3.0, 4.0, -1.0)), Vec3A::new(3.0, 5.0, -1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn max(self, o: Self) -> Self {
        Self::from_vec3(self.to_vec3().max(o.to_vec3()))
    }

    /// Linear interpolation `(1 − t)·self + t·o`.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert_eq!(Vec3A::ZERO.lerp(Vec3A::X, 0.25), Vec3A::new(0.25, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: f32) -> Self {
        self * (1.0 - t) + o * t
    }

    /// True if no coordinate is infinite or NaN.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// assert!(Vec3A::ONE.is_finite());
    /// assert!(!Vec3A::new(0.0, f32::INFINITY, 0.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        // v − v is +0 for finite v and NaN otherwise, as `Vec3::is_finite`.
        let [a, b, c, _] = f32x4::to_array(f32x4::sub(self.v, self.v));
        a + b + c == 0.0
    }

    /// True if any coordinate is NaN.
    ///
    /// ```
    /// assert!(frames3d::Vec3A::new(0.0, f32::NAN, 0.0).is_nan());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_nan(self) -> bool {
        self.to_vec3().is_nan()
    }

    /// The same coordinates, relabelled as being in the space `S2`.
    ///
    /// ```
    /// enum World {}
    /// let w: frames3d::typed::Vec3A<World> = frames3d::Vec3A::X.with_space();
    /// assert_eq!(w.to_array(), [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn with_space<S2>(self) -> Vec3A<S2> {
        Vec3A::from_lanes(self.v)
    }
}

impl<S> From<Vec3<S, f32>> for Vec3A<S> {
    #[inline]
    fn from(v: Vec3<S, f32>) -> Self {
        Self::from_vec3(v)
    }
}

impl<S> From<Vec3A<S>> for Vec3<S, f32> {
    #[inline]
    fn from(v: Vec3A<S>) -> Self {
        v.to_vec3()
    }
}

impl<S> From<[f32; 3]> for Vec3A<S> {
    #[inline]
    fn from(a: [f32; 3]) -> Self {
        Self::from_array(a)
    }
}

impl<S> From<Vec3A<S>> for [f32; 3] {
    #[inline]
    fn from(v: Vec3A<S>) -> Self {
        v.to_array()
    }
}

/// The lane-wise operators, each one instruction.
macro_rules! lanewise {
    ($op:ident, $f:ident, $assign:ident, $af:ident, $k:ident) => {
        impl<S> $op for Vec3A<S> {
            type Output = Self;
            #[inline]
            fn $f(self, o: Self) -> Self {
                Self::from_lanes(f32x4::$k(self.v, o.v))
            }
        }
        impl<S> $op<f32> for Vec3A<S> {
            type Output = Self;
            #[inline]
            fn $f(self, s: f32) -> Self {
                Self::from_lanes(f32x4::$k(self.v, f32x4::splat(s)))
            }
        }
        impl<S> $assign for Vec3A<S> {
            #[inline]
            fn $af(&mut self, o: Self) {
                *self = $op::$f(*self, o);
            }
        }
        impl<S> $assign<f32> for Vec3A<S> {
            #[inline]
            fn $af(&mut self, s: f32) {
                *self = $op::$f(*self, s);
            }
        }
    };
}
lanewise!(Add, add, AddAssign, add_assign, add);
lanewise!(Sub, sub, SubAssign, sub_assign, sub);
lanewise!(Mul, mul, MulAssign, mul_assign, mul);
lanewise!(Div, div, DivAssign, div_assign, div);

impl<S> Neg for Vec3A<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::from_lanes(f32x4::neg(self.v))
    }
}

impl<S> Mul<Vec3A<S>> for f32 {
    type Output = Vec3A<S>;
    #[inline]
    fn mul(self, v: Vec3A<S>) -> Vec3A<S> {
        v * self
    }
}

impl<S> core::iter::Sum for Vec3A<S> {
    /// The sum, left to right from zero.
    ///
    /// ```
    /// use frames3d::Vec3A;
    /// let s: Vec3A = [Vec3A::X, Vec3A::Y, Vec3A::X].into_iter().sum();
    /// assert_eq!(s, Vec3A::new(2.0, 1.0, 0.0));
    /// ```
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::ZERO, |a, b| a + b)
    }
}

impl<Src, Dst> Affine3A<Src, Dst, f32> {
    /// The map applied to a vector (the translation does not move it), as
    /// [`transform_vector`](Self::transform_vector) in one register: glam's
    /// `transform_vector3a`. Also `affine * v`.
    ///
    /// ```
    /// use frames3d::{Affine3A, Vec3, Vec3A};
    /// let a = Affine3A::translation(Vec3::X) * Affine3A::rotation_z(core::f32::consts::FRAC_PI_2);
    /// assert_eq!(a.transform_vector3a(Vec3A::X), Vec3A::from(a.transform_vector(Vec3::X)));
    /// ```
    #[inline]
    #[must_use]
    pub fn transform_vector3a(&self, v: Vec3A<Src>) -> Vec3A<Dst> {
        Vec3A::from_lanes(f32x4::linear(self.columns(), v.v))
    }
}

impl<Src, Dst> Mul<Vec3A<Src>> for Affine3A<Src, Dst, f32> {
    type Output = Vec3A<Dst>;
    #[inline]
    fn mul(self, v: Vec3A<Src>) -> Vec3A<Dst> {
        self.transform_vector3a(v)
    }
}

#[cfg(test)]
mod tests {
    //! `Vec3A` against `Vec3`, bit for bit, on values of every magnitude and the specials; run
    //! under qemu on aarch64 too (the NEON backend).
    use super::*;
    use crate::Vec3 as V;
    type A = Vec3A;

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

    fn same(a: A, v: V) {
        assert_eq!(bits3(a.to_array()), bits3(v.to_array()), "{a:?} against {v:?}");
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
            assert_eq!(a.is_finite(), u.is_finite());
            assert_eq!(a.is_nan(), u.is_nan());
            assert_eq!(a.is_normalized(), u.is_normalized());
            let mut c = a;
            c += b;
            c *= 2.0;
            same(c, (u + v) * 2.0);
        }
    }

    #[test]
    fn affine_vector_gives_the_bits_of_transform_vector() {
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
    }
}
