//! Determinants and inverses of 3×3, 4×4 and affine 4×4 matrices, and the test of
//! singularity they share (independent of the matrix's scale).

use super::{all_finite, cross, dot};
use crate::{Error, Float};

/// Whether an N×N matrix with determinant `det` and columns `cols` counts as singular:
/// `|det| ≤ 2ᴺ·ε·‖c₀‖⋯‖c_{N−1}‖`, Hadamard's bound on `|det|` scaled by a few roundings.
///
/// Evaluated in `f64`, where the squares and products of any `f32` neither overflow nor
/// underflow. Any NaN or infinity in `cols` makes the result true. Callers try
/// [`frobenius_regular`] first, which is cheaper and implies the answer `false`.
#[inline]
pub(crate) fn hadamard_singular<T: Float, const N: usize>(det: T, cols: &[[T; N]; N]) -> bool {
    let l2 = |c: &[T; N]| c.iter().fold(0.0, |s, &v| s + v.to_f64() * v.to_f64()).sqrt();
    let bound = cols.iter().fold(T::EPSILON.to_f64() * (1u64 << N) as f64, |acc, c| acc * l2(c));
    // Not `<=`: a NaN determinant or bound must count as singular.
    det.abs().to_f64().partial_cmp(&bound) != Some(core::cmp::Ordering::Greater)
}

/// A sufficient test for [`hadamard_singular`] being false, from `f`, the sum of the squares
/// of all `N²` elements (formed in `T`, in any order). By the AM–GM inequality
/// `∏‖cᵢ‖² ≤ (f/N)ᴺ`, so `det² > 2·(2ᴺε)²·(f/N)ᴺ` implies `|det| > 2ᴺε∏‖cᵢ‖`, with a factor
/// √2 to spare for this test's own roundings.
///
/// The bound has `τ`, 2²⁶ times the smallest normal number, added to it, which only makes the
/// test stricter. Where it passes, `f` is finite, so are the elements and the cofactors; and
/// `1/det` is a normal number and the inverse `adj/det` is finite (its elements are at most
/// about `1/(ε√f)`), so callers that pass it skip those checks: this holds for the matrix's
/// own determinant, which cannot overflow where the test passes. False for a NaN or infinite
/// `f` and a NaN `det`. Tight for matrices whose columns have similar lengths (the usual rotations
/// and scalings); anything else goes to the exact test.
#[inline(always)]
pub(crate) fn frobenius_regular<T: Float, const N: usize>(det: T, f: T) -> bool {
    const { assert!(N == 3 || N == 4) };
    let k = T::from_f64(2.0 * ((1u64 << N) as f64 * T::EPSILON.to_f64()).powi(2) / (N as f64).powi(N as i32));
    let f2 = f * f;
    // τ is added rather than compared, for one comparison: the bound is then at least τ, and
    // what its products lose to underflow is far below τ.
    let tau = T::MIN_POSITIVE * T::from_f64((1u64 << 26) as f64);
    det * det > if N == 4 { f2 * f2 } else { f2 * f } * k + tau
}

/// The sum of the squares of all elements, for [`frobenius_regular`]: row by row across the
/// columns, then the row sums pairwise. Any order will do (every term is ≥ 0); this one keeps
/// the chains of dependent additions short (one chain of N² took 64 cycles for an f64 4×4).
#[inline(always)]
pub(crate) fn sum_of_squares<T: Float, const N: usize>(cols: &[[T; N]; N]) -> T {
    let mut rows = cols[0].map(|v| v * v);
    for c in &cols[1..] {
        for (r, &v) in rows.iter_mut().zip(c) {
            *r += v * v;
        }
    }
    rows.chunks(2).map(|p| p.iter().fold(T::ZERO, |s, &v| s + v)).fold(T::ZERO, |s, v| s + v)
}

/// `c₀ · (c₁ × c₂)`, as `Vector::dot` and `Vector::cross` form it.
#[inline]
pub(crate) fn mat3_determinant<F: Float>(m: &[[F; 3]; 3]) -> F {
    dot(m[0], cross(m[1], m[2]))
}

/// The adjugate (column-major) and the determinant: the adjugate's rows are the cross products
/// of column pairs `c₁ × c₂`, `c₂ × c₀`, `c₀ × c₁`; the determinant is `c₀ · (c₁ × c₂)`.
#[inline(always)]
fn mat3_adjugate_det<F: Float>(m: &[[F; 3]; 3]) -> ([[F; 3]; 3], F) {
    let [c0, c1, c2] = *m;
    let r = [cross(c1, c2), cross(c2, c0), cross(c0, c1)];
    let det = dot(c0, r[0]);
    (core::array::from_fn(|j| core::array::from_fn(|i| r[i][j])), det)
}

/// Each element times `s`.
#[inline(always)]
fn scaled<F: Float, const N: usize>(m: [[F; N]; N], s: F) -> [[F; N]; N] {
    m.map(|c| c.map(|v| v * s))
}

/// The inverse of a 3×3 matrix: the adjugate over the determinant. Singular by
/// [`hadamard_singular`] is [`Error::Singular`] (or [`Error::NonFinite`] for non-finite
/// input); an inverse that overflows [`Error::Overflow`].
#[inline]
pub(crate) fn mat3_inverse<F: Float>(m: [[F; 3]; 3]) -> Result<[[F; 3]; 3], Error> {
    let (adj, det) = mat3_adjugate_det(&m);
    match mat3_inverse_common(adj, det, &m) {
        Some(inv) => Ok(inv),
        None => mat3_inverse_checked(&m),
    }
}

/// The common case of [`mat3_inverse`]: the inverse when the cheap test passes, which implies
/// that the exact one passes, that 1/det is normal and that the inverse is finite (so it is
/// what the checked path would return), else `None`.
#[inline(always)]
fn mat3_inverse_common<F: Float>(adj: [[F; 3]; 3], det: F, m: &[[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    frobenius_regular::<F, 3>(det, sum_of_squares(m)).then(|| scaled(adj, F::ONE / det))
}

/// The common case of [`mat3_inverse`] alone.
#[inline(always)]
fn mat3_inverse_fast<F: Float>(m: &[[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let (adj, det) = mat3_adjugate_det(m);
    mat3_inverse_common(adj, det, m)
}

#[cold]
#[inline(never)]
fn mat3_inverse_checked<F: Float>(m: &[[F; 3]; 3]) -> Result<[[F; 3]; 3], Error> {
    let e = Equilibrated::new(m)?;
    let (adj, det) = mat3_adjugate_det(&e.m);
    if hadamard_singular(det, &e.m) {
        return Err(Error::Singular);
    }
    e.inverse_from(scaled(adj, F::ONE / det))
}

/// A matrix with its rows, then its columns, scaled by powers of two so that the largest
/// magnitude in each lies in `[1, 2)` (LAPACK's `xGEEQU`, with exact scalings): `B = R A C`.
///
/// The checked inverses work on `B`: its determinant and cofactors neither over- nor
/// underflow, and [`hadamard_singular`] on it (evaluated without overflow even for `f64`
/// elements near the ends of the range) judges `A` independently of how its rows and columns
/// are scaled. Then `A⁻¹ = C B⁻¹ R`, right wherever it is representable.
pub(crate) struct Equilibrated<F, const N: usize> {
    /// `B`, column-major.
    pub(crate) m: [[F; N]; N],
    /// `R = diag(2^−row[i])`, `C = diag(2^−col[j])`.
    row: [i32; N],
    col: [i32; N],
}

impl<F: Float, const N: usize> Equilibrated<F, N> {
    /// `B` for `A`; non-finite input is [`Error::NonFinite`], a zero row or column
    /// [`Error::Singular`].
    pub(crate) fn new(a: &[[F; N]; N]) -> Result<Self, Error> {
        if !all_finite(a.as_flattened()) {
            return Err(Error::NonFinite);
        }
        let mut row = [0; N];
        for (i, r) in row.iter_mut().enumerate() {
            let max = largest(a.iter().map(|c| c[i]));
            if max == F::ZERO {
                return Err(Error::Singular);
            }
            *r = exponent(max);
        }
        let mut m = *a;
        for c in &mut m {
            for (v, &k) in c.iter_mut().zip(&row) {
                *v = times_pow2(*v, -k);
            }
        }
        let mut col = [0; N];
        for (c, l) in m.iter_mut().zip(&mut col) {
            let max = largest(c.iter().copied());
            if max == F::ZERO {
                return Err(Error::Singular);
            }
            *l = exponent(max);
            for v in c.iter_mut() {
                *v = times_pow2(*v, -*l);
            }
        }
        Ok(Self { m, row, col })
    }

    /// `A⁻¹ = C B⁻¹ R` from `B⁻¹`, or [`Error::Overflow`] where that is not finite.
    pub(crate) fn inverse_from(&self, b_inv: [[F; N]; N]) -> Result<[[F; N]; N], Error> {
        // Element (i, j) of C B⁻¹ R is 2^−col[i] · B⁻¹(i, j) · 2^−row[j]; column j is b_inv[j].
        let mut inv = b_inv;
        for (j, c) in inv.iter_mut().enumerate() {
            for (i, v) in c.iter_mut().enumerate() {
                *v = times_pow2(*v, -(self.col[i] + self.row[j]));
            }
        }
        if all_finite(inv.as_flattened()) { Ok(inv) } else { Err(Error::Overflow) }
    }
}

/// The largest magnitude of `v`, 0 for none.
fn largest<F: Float>(v: impl Iterator<Item = F>) -> F {
    v.fold(F::ZERO, |m, x| m.max(x.abs()))
}

/// `⌊log₂ |x|⌋` for a finite, non-zero `x` (subnormals included).
pub(crate) fn exponent<F: Float>(x: F) -> i32 {
    let mut x = x.abs().to_f64();
    let mut shift = 0;
    if x < f64::MIN_POSITIVE {
        // f64 subnormal: scale into the normal range first (2⁶⁴ exactly).
        x *= 18_446_744_073_709_551_616.0;
        shift = 64;
    }
    ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023 - shift
}

/// `x·2ᵏ`, exactly unless the result over- or underflows, in steps that are themselves
/// representable in `f32` and `f64`.
pub(crate) fn times_pow2<F: Float>(x: F, k: i32) -> F {
    let (mut x, mut k) = (x, k);
    while k != 0 {
        let step = k.clamp(-100, 100);
        x *= F::from_f64(2f64.powi(step));
        k -= step;
    }
    x
}

/// The 2×2 minors of rows 0–1 (`s`) and rows 2–3 (`c`) of a 4×4 matrix, from which the
/// determinant and the adjugate follow.
pub(crate) struct Cofactors<F> {
    pub(crate) s: [F; 6],
    pub(crate) c: [F; 6],
    pub(crate) det: F,
}

impl<F: Float> Cofactors<F> {
    #[inline]
    pub(crate) fn new(m: &[[F; 4]; 4]) -> Self {
        let a = |r: usize, c: usize| m[c][r];
        let s = [
            a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1),
            a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2),
            a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3),
            a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2),
            a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3),
            a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3),
        ];
        let c = [
            a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1),
            a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2),
            a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3),
            a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2),
            a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3),
            a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3),
        ];
        let det = s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0];
        Self { s, c, det }
    }

    /// The adjugate, column-major.
    #[inline]
    fn adjugate(&self, m: &[[F; 4]; 4]) -> [[F; 4]; 4] {
        let a = |r: usize, c: usize| m[c][r];
        let (s, c) = (&self.s, &self.c);
        let rows = [
            [
                a(1, 1) * c[5] - a(1, 2) * c[4] + a(1, 3) * c[3],
                -a(0, 1) * c[5] + a(0, 2) * c[4] - a(0, 3) * c[3],
                a(3, 1) * s[5] - a(3, 2) * s[4] + a(3, 3) * s[3],
                -a(2, 1) * s[5] + a(2, 2) * s[4] - a(2, 3) * s[3],
            ],
            [
                -a(1, 0) * c[5] + a(1, 2) * c[2] - a(1, 3) * c[1],
                a(0, 0) * c[5] - a(0, 2) * c[2] + a(0, 3) * c[1],
                -a(3, 0) * s[5] + a(3, 2) * s[2] - a(3, 3) * s[1],
                a(2, 0) * s[5] - a(2, 2) * s[2] + a(2, 3) * s[1],
            ],
            [
                a(1, 0) * c[4] - a(1, 1) * c[2] + a(1, 3) * c[0],
                -a(0, 0) * c[4] + a(0, 1) * c[2] - a(0, 3) * c[0],
                a(3, 0) * s[4] - a(3, 1) * s[2] + a(3, 3) * s[0],
                -a(2, 0) * s[4] + a(2, 1) * s[2] - a(2, 3) * s[0],
            ],
            [
                -a(1, 0) * c[3] + a(1, 1) * c[1] - a(1, 2) * c[0],
                a(0, 0) * c[3] - a(0, 1) * c[1] + a(0, 2) * c[0],
                -a(3, 0) * s[3] + a(3, 1) * s[1] - a(3, 2) * s[0],
                a(2, 0) * s[3] - a(2, 1) * s[1] + a(2, 2) * s[0],
            ],
        ];
        core::array::from_fn(|j| core::array::from_fn(|i| rows[i][j]))
    }
}

/// The determinant of a 4×4 matrix, by [`Cofactors`].
#[inline]
pub(crate) fn mat4_determinant<F: Float>(m: &[[F; 4]; 4]) -> F {
    Cofactors::new(m).det
}

/// The inverse of a 4×4 matrix by cofactors (Laplace expansion in 2×2 minors); errors as
/// [`mat3_inverse`]'s.
#[inline]
pub(crate) fn mat4_inverse<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    let c = Cofactors::new(&m);
    // The common case. The cheap test implies that the exact one passes, that 1/det is normal
    // and that the inverse is finite, so this is what the checked path would return.
    if frobenius_regular::<F, 4>(c.det, sum_of_squares(&m)) {
        return Ok(scaled(c.adjugate(&m), F::ONE / c.det));
    }
    mat4_inverse_checked(&m)
}

#[cold]
#[inline(never)]
fn mat4_inverse_checked<F: Float>(m: &[[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    // As `mat3_inverse_checked`: on the equilibrated matrix, then scaled back.
    let e = Equilibrated::new(m)?;
    let c = Cofactors::new(&e.m);
    if hadamard_singular(c.det, &e.m) {
        return Err(Error::Singular);
    }
    e.inverse_from(scaled(c.adjugate(&e.m), F::ONE / c.det))
}

/// The upper-left 3×3 of a 4×4 matrix.
#[inline(always)]
fn linear_part<F: Float>(m: &[[F; 4]; 4]) -> [[F; 3]; 3] {
    [[m[0][0], m[0][1], m[0][2]], [m[1][0], m[1][1], m[1][2]], [m[2][0], m[2][1], m[2][2]]]
}

/// `[A d; 0 1]` from `A` and `d`.
#[inline(always)]
fn affine<F: Float>(a: [[F; 3]; 3], d: [F; 3]) -> [[F; 4]; 4] {
    let z = F::ZERO;
    let [c0, c1, c2] = a;
    [[c0[0], c0[1], c0[2], z], [c1[0], c1[1], c1[2], z], [c2[0], c2[1], c2[2], z], [d[0], d[1], d[2], F::ONE]]
}

/// `0 − A⁻¹d` (not `−(A⁻¹d)`: a zero component comes out +0, not −0), each row summed as
/// `Matrix3 * Vector`.
#[inline(always)]
fn minus_product<F: Float>(a: &[[F; 3]; 3], d: [F; 3]) -> [F; 3] {
    let row = |i: usize| a[0][i] * d[0] + a[1][i] * d[1] + a[2][i] * d[2];
    [F::ZERO - row(0), F::ZERO - row(1), F::ZERO - row(2)]
}

/// The inverse of an affine matrix `[A d; 0 1]`, which is `[A⁻¹ −A⁻¹d; 0 1]`.
///
/// Errors: [`Error::NonFinite`], then [`Error::NotAffine`] unless the last row is exactly
/// `(0, 0, 0, 1)`, then [`mat3_inverse`]'s, then [`Error::Overflow`].
#[inline]
pub(crate) fn mat4_affine_inverse<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    // The common case first, with no test it does not need: an exact last row, a 3×3 part
    // that passes the cheap test of `mat3_inverse` (so finite, with a finite inverse) and a
    // finite translation (so the input's is finite too) give what the checks below would.
    if is_affine(&m)
        && let Some(a) = mat3_inverse_fast(&linear_part(&m))
    {
        let t = minus_product(&a, [m[3][0], m[3][1], m[3][2]]);
        if all_finite(&t) {
            return Ok(affine(a, t));
        }
    }
    mat4_affine_inverse_checked(m)
}

/// True if the last row is exactly `(0, 0, 0, 1)`.
#[inline(always)]
fn is_affine<F: Float>(m: &[[F; 4]; 4]) -> bool {
    m[0][3] == F::ZERO && m[1][3] == F::ZERO && m[2][3] == F::ZERO && m[3][3] == F::ONE
}

/// [`mat4_affine_inverse`] for the matrices its common case does not take: every check, in
/// the documented order.
#[cold]
#[inline(never)]
fn mat4_affine_inverse_checked<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    if !all_finite(m.as_flattened()) {
        return Err(Error::NonFinite);
    }
    if !is_affine(&m) {
        return Err(Error::NotAffine);
    }
    let a = mat3_inverse(linear_part(&m))?;
    // −A⁻¹d with d scaled to its largest component first, then back: a product that overflows
    // only where the result does.
    let d = [m[3][0], m[3][1], m[3][2]];
    let max = largest(d.iter().copied());
    let k = if max == F::ZERO { 0 } else { exponent(max) };
    let t = minus_product(&a, d.map(|v| times_pow2(v, -k))).map(|v| times_pow2(v, k));
    let inv = affine(a, t);
    if all_finite(inv.as_flattened()) { Ok(inv) } else { Err(Error::Overflow) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernels::scalar::all_finite;
    use proptest::prelude::*;

    /// Entries of every magnitude an f32 has, subnormals included, and zeros.
    fn entry() -> impl Strategy<Value = f32> {
        prop_oneof![
            4 => (-1.0f32..1.0, -149i32..128).prop_map(|(m, e)| m * 2f32.powi(e.min(127))),
            1 => -2.0f32..2.0,
            1 => Just(0.0f32),
        ]
    }

    /// Entries of one magnitude (any an f32 has) with mantissas and signs at random: columns
    /// of similar lengths, where the cheap test is tight enough to be exercised at its margin.
    fn similar() -> impl Strategy<Value = [f32; 16]> {
        (prop::array::uniform16(-1.0f32..1.0), -149i32..128)
            .prop_map(|(m, e)| m.map(|v| v * 2f32.powi(e.min(127) - 1) * 2.0))
    }

    fn l2<const N: usize>(c: &[f32; N]) -> f64 {
        c.iter().map(|&x| f64::from(x) * f64::from(x)).sum::<f64>().sqrt()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 20000, ..ProptestConfig::default() })]

        /// The cheap test never passes where the exact one fails, for determinants placed
        /// around the exact bound (where the margin matters) and anywhere else; and where it
        /// passes, `1/det` is normal and the inverse finite, as its callers assume.
        #[test]
        fn the_cheap_test_implies_the_exact_one(
            any in prop::array::uniform16(entry()),
            near in similar(),
            f in 0.25f64..8.0,
            free in entry(),
        ) {
            for c in [any, near] {
                let three = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];

                let bound = 8.0 * f64::from(f32::EPSILON) * three.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, mat3_determinant(&three)] {
                    if frobenius_regular::<f32, 3>(det, sum_of_squares(&three)) {
                        prop_assert!(!hadamard_singular(det, &three), "{three:?}, det {det}");
                    }
                }
                let four = [[c[0], c[1], c[2], c[3]], [c[4], c[5], c[6], c[7]], [c[8], c[9], c[10], c[11]], [c[12], c[13], c[14], c[15]]];

                let bound = 16.0 * f64::from(f32::EPSILON) * four.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, mat4_determinant(&four)] {
                    if frobenius_regular::<f32, 4>(det, sum_of_squares(&four)) {
                        prop_assert!(!hadamard_singular(det, &four), "{four:?}, det {det}");
                    }
                }
                // With the matrices' own determinants, 1/det is normal and the inverse finite
                // (the inverses return their fast path's result unchecked).
                let det = mat3_determinant(&three);
                if frobenius_regular::<f32, 3>(det, sum_of_squares(&three)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(mat3_inverse(three).is_ok_and(|i| all_finite(i.as_flattened())), "{three:?}");
                }
                let det = mat4_determinant(&four);
                if frobenius_regular::<f32, 4>(det, sum_of_squares(&four)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(mat4_inverse(four).is_ok_and(|i| all_finite(i.as_flattened())), "{four:?}");
                }
            }
        }
    }

    #[test]
    fn non_finite_columns_are_singular() {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let cols = [[1.0, 0.0, 0.0], [0.0, bad, 0.0], [0.0, 0.0, 1.0]];
            for det in [1.0, bad, f32::INFINITY] {
                assert!(!frobenius_regular::<f32, 3>(det, sum_of_squares(&cols)));
                assert!(hadamard_singular(det, &cols));
            }
        }
        assert!(hadamard_singular(0.0f64, &[[0.0; 2]; 2]));
    }
}
