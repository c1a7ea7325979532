//! Determinants and inverses of 3×3, 4×4 and affine 4×4 matrices, and the test of
//! singularity they share (independent of the matrix's scale).

use super::{all_finite, cross, dot};
use crate::{Error, Float};

/// The common case's test that `adj/det` is an accurate inverse, from `f`, the sum of the
/// squares of the matrix's elements, and, only where needed, `rest() = (p, g)`: `p` the product
/// of the rows' sums of squares, `g` the sum of the squares of the adjugate's elements (each
/// formed in `T`, in any order). It passes when `det² > 2·(2ᴺε)²·(f/N)ᴺ` and either
/// `2⁶·det² ≥ (f/N)ᴺ` or `p ≤ 2⁶·f·g`.
///
/// The first makes `det` more than rounding noise: by the AM–GM inequality `p ≤ (f/N)ᴺ`, so
/// `|det| > 2ᴺε·√p` (Hadamard's bound scaled by a few roundings). The others bound the
/// determinant's relative error, about `ε·√p/|det|`, by a small multiple of `κ·ε`, where
/// `κ = ‖A‖_F‖A⁻¹‖_F = √(f·g)/|det| ≥ N`: the second directly (`√p/|det| ≤ 8`: rotations,
/// scalings, most of what graphics inverts, decided without `rest`), the third for the rest.
/// Without them, a matrix with two small singular values (a rotation of `diag(1, s, s)`) has
/// an error near `κ²ε`. With them, `adj/det` is within a small multiple of `κε` of the inverse
/// (`tests/every_scale.rs` measures it), and `κ < N/(√2·2ᴺ·ε)`.
///
/// The first bound has `τ`, 2²⁶ times the smallest normal number, added to it, which only
/// makes the test stricter. Where it passes, `f` is finite, so are the elements and the
/// cofactors; the rows' sums lie within `1/(2·(2ᴺε)²)` of each other, so their product
/// neither over- nor underflows; and `1/det` is a normal number and the inverse `adj/det` is
/// finite (its elements are at most about `1/(ε√f)`), so callers that pass it skip those
/// checks: this holds for the matrix's own determinant, which cannot overflow where the test
/// passes. False for a NaN or infinite `f` or `g` and a NaN `det`. Anything else goes to
/// [`regular_inverse`].
///
/// This is the SIMD kernels' test; the scalar reference takes [`adjugate_accurate_loose`],
/// which accepts twice the margin, so that whatever a kernel accepts (its sums rounded in
/// another order) the reference accepts too, and the two agree bit for bit: where a kernel
/// refuses, it calls the reference.
#[inline(always)]
// Only the SIMD kernels (SSE2, NEON; not with `scalar-math`) and the tests call it.
#[cfg_attr(
    not(any(
        all(target_arch = "x86_64", not(feature = "scalar-math")),
        all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
    )),
    allow(dead_code)
)]
pub(crate) fn adjugate_accurate<T: Float, const N: usize>(
    det: T,
    f: T,
    rest: impl FnOnce() -> (T, T),
) -> bool {
    accurate_with_slack::<T, N>(det, f, rest, T::ONE)
}

/// [`adjugate_accurate`] as the `f32` SIMD kernels call it: `rows` the sums of the squares of
/// each row of the matrix in lanes 0 to N − 1 (lane 3 ignored for N = 3), and `g()`, needed
/// only where the first part does not decide, the sum of the squares of the adjugate's
/// elements.
#[inline(always)]
#[cfg_attr(
    not(any(
        all(target_arch = "x86_64", not(feature = "scalar-math")),
        all(target_arch = "aarch64", target_feature = "neon", not(feature = "scalar-math"))
    )),
    allow(dead_code)
)]
pub(crate) fn adjugate_accurate_rows<const N: usize>(det: f32, r: [f32; 4], g: impl FnOnce() -> f32) -> bool {
    let f = if N == 4 { (r[0] + r[1]) + (r[2] + r[3]) } else { (r[0] + r[1]) + r[2] };
    adjugate_accurate::<f32, N>(det, f, || {
        let p = if N == 4 { (r[0] * r[1]) * (r[2] * r[3]) } else { (r[0] * r[1]) * r[2] };
        (p, g())
    })
}

/// [`adjugate_accurate`] with its bounds relaxed by 2: the scalar reference's test.
#[inline(always)]
pub(crate) fn adjugate_accurate_loose<T: Float, const N: usize>(
    det: T,
    f: T,
    rest: impl FnOnce() -> (T, T),
) -> bool {
    accurate_with_slack::<T, N>(det, f, rest, T::TWO)
}

#[inline(always)]
fn accurate_with_slack<T: Float, const N: usize>(
    det: T,
    f: T,
    rest: impl FnOnce() -> (T, T),
    slack: T,
) -> bool {
    const { assert!(N == 3 || N == 4) };
    let nn = (N as f64) * (N as f64) * (N as f64) * if N == 4 { N as f64 } else { 1.0 };
    let r = (1u64 << N) as f64 * T::EPSILON.to_f64();
    let k = T::from_f64(2.0 * r * r / nn);
    let c = T::from_f64(64.0);
    let n = T::from_f64(nn);
    let f2 = f * f;
    let fn0 = if N == 4 { f2 * f2 } else { f2 * f };
    // τ is added rather than compared, for one comparison: the bound is then at least τ, and
    // what its products lose to underflow is far below τ.
    let tau = T::MIN_POSITIVE * T::from_f64((1u64 << 26) as f64);
    let d2 = det * det * slack;
    d2 > fn0 * k + tau
        && (d2 * c * n >= fn0 || {
            // On aarch64 LLVM computed `rest` for every matrix and selected (`fccmp`): 14 of
            // the NEON 3×3 inverse's 89 instructions for a rotation. An empty `asm!` has
            // effects it may not hoist past the test, so this is a branch there, as on x86-64.
            #[cfg(target_arch = "aarch64")]
            // SAFETY: an empty instruction sequence.
            unsafe {
                core::arch::asm!("", options(nomem, nostack, preserves_flags))
            };
            let (p, g) = rest();
            p <= f * g * c * slack
        })
}

/// The sums of the squares of each row's elements, for [`adjugate_accurate`] (the lanes of a
/// SIMD sum of squared columns).
#[inline(always)]
pub(crate) fn row_squares<T: Float, const N: usize>(cols: &[[T; N]; N]) -> [T; N] {
    let mut rows = cols[0].map(|v| v * v);
    for c in &cols[1..] {
        for (r, &v) in rows.iter_mut().zip(c) {
            *r += v * v;
        }
    }
    rows
}

/// `Σrᵢ` and `(∏rᵢ, Σ adjᵢⱼ²)` for [`adjugate_accurate`], the rows' sums `r` of `m`'s squares.
#[inline(always)]
fn squares<T: Float, const N: usize>(m: &[[T; N]; N], adj: &[[T; N]; N]) -> (T, impl FnOnce() -> (T, T)) {
    let r = row_squares(m);
    let sum = |v: &[T; N]| v.iter().fold(T::ZERO, |s, &x| s + x);
    (sum(&r), move || (r.iter().fold(T::ONE, |s, &x| s * x), sum(&row_squares(adj))))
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

/// The inverse of a 3×3 matrix: the adjugate over the determinant where
/// [`adjugate_accurate_loose`] passes, else [`regular_inverse`] (its errors: [`Error::NonFinite`], [`Error::Singular`],
/// [`Error::Overflow`]).
#[inline]
pub(crate) fn mat3_inverse<F: Float>(m: [[F; 3]; 3]) -> Result<[[F; 3]; 3], Error> {
    let (adj, det) = mat3_adjugate_det(&m);
    match mat3_inverse_common(adj, det, &m) {
        Some(inv) => Ok(inv),
        None => regular_inverse(&m),
    }
}

/// The common case of [`mat3_inverse`]: the inverse when the test passes, which implies that
/// 1/det is normal and that the inverse is finite and accurate, else `None`.
#[inline(always)]
fn mat3_inverse_common<F: Float>(adj: [[F; 3]; 3], det: F, m: &[[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let (f, rest) = squares(m, &adj);
    adjugate_accurate_loose::<F, 3>(det, f, rest).then(|| scaled(adj, F::ONE / det))
}

/// The common case of [`mat3_inverse`] alone.
#[inline(always)]
fn mat3_inverse_fast<F: Float>(m: &[[F; 3]; 3]) -> Option<[[F; 3]; 3]> {
    let (adj, det) = mat3_adjugate_det(m);
    mat3_inverse_common(adj, det, m)
}

/// A matrix scaled by powers of two, in `f64`: `B = R A C` with `R = diag(2^−row[i])`,
/// `C = diag(2^−col[j])`, so that `A⁻¹ = C B⁻¹ R`. The scalings are exact (an `f32` matrix's
/// exponents, within ±300, fit `f64`), so `B`'s elimination neither over- nor underflows and
/// `C B⁻¹ R` is right wherever it is representable.
pub(crate) struct Scaled<const N: usize> {
    /// `B`, column-major.
    m: [[f64; N]; N],
    row: [i32; N],
    col: [i32; N],
}

impl<const N: usize> Scaled<N> {
    /// Rows, then columns, scaled so that the largest magnitude in each lies in `[1, 2)`
    /// (LAPACK's `xGEEQU`), whose condition number judges `A` independently of how its rows
    /// and columns are scaled. Non-finite input is [`Error::NonFinite`], a zero row or column
    /// [`Error::Singular`].
    pub(crate) fn equilibrated<F: Float>(a: &[[F; N]; N]) -> Result<Self, Error> {
        if !all_finite(a.as_flattened()) {
            return Err(Error::NonFinite);
        }
        let mut m = a.map(|c| c.map(F::to_f64));
        let mut row = [0; N];
        for (i, r) in row.iter_mut().enumerate() {
            let max = largest(m.iter().map(|c| c[i]));
            if max == 0.0 {
                return Err(Error::Singular);
            }
            *r = exponent(max);
        }
        for c in &mut m {
            for (v, &k) in c.iter_mut().zip(&row) {
                *v = times_pow2(*v, -k);
            }
        }
        let mut col = [0; N];
        for (c, l) in m.iter_mut().zip(&mut col) {
            let max = largest(c.iter().copied());
            if max == 0.0 {
                return Err(Error::Singular);
            }
            *l = exponent(max);
            for v in c.iter_mut() {
                *v = times_pow2(*v, -*l);
            }
        }
        Ok(Self { m, row, col })
    }

    /// `A` itself at one scale, its largest magnitude in `[1, 2)`: the same condition number
    /// as `A`. For a finite, non-zero `a`.
    fn uniform<F: Float>(a: &[[F; N]; N]) -> Self {
        let k = exponent(largest(a.iter().flatten().map(|v| v.to_f64())));
        Self { m: a.map(|c| c.map(|v| times_pow2(v.to_f64(), -k))), row: [k; N], col: [0; N] }
    }

    /// `A⁻¹`, or `None` when `B` is singular to working precision: a zero pivot, or
    /// `κ₁(B) = ‖B‖₁‖B⁻¹‖₁ ≥ 1/(SINGULAR·ε)` (a NaN or infinite `κ₁` too).
    fn inverse<F: Float>(&self) -> Option<Result<[[F; N]; N], Error>> {
        let x = eliminate(&self.m)?;
        let kappa = norm1(&self.m) * norm1(&x);
        let regular =
            (kappa * F::EPSILON.to_f64() * SINGULAR).partial_cmp(&1.0) == Some(core::cmp::Ordering::Less);
        regular.then(|| self.inverse_from(x))
    }

    /// `A⁻¹ = C B⁻¹ R` from `B⁻¹`, rounded once to `F` (after the exact scaling, so a
    /// subnormal element of an `f32` inverse is rounded correctly), or [`Error::Overflow`]
    /// where that is not finite.
    fn inverse_from<F: Float>(&self, b_inv: [[f64; N]; N]) -> Result<[[F; N]; N], Error> {
        // Element (i, j) of C B⁻¹ R is 2^−col[i] · B⁻¹(i, j) · 2^−row[j]; column j is b_inv[j].
        let mut inv = [[F::ZERO; N]; N];
        for (j, (c, x)) in inv.iter_mut().zip(&b_inv).enumerate() {
            for (i, (v, &x)) in c.iter_mut().zip(x).enumerate() {
                *v = F::from_f64(times_pow2(x, -(self.col[i] + self.row[j])));
            }
        }
        if all_finite(inv.as_flattened()) { Ok(inv) } else { Err(Error::Overflow) }
    }
}

/// Matrices whose condition number `κ₁ = ‖·‖₁‖·⁻¹‖₁` reaches `1/(SINGULAR·ε)` both
/// equilibrated and as given are singular to working precision. Since `κ₁ ≤ N·κ_F`, every
/// matrix with `κ_F < 1/(4·SINGULAR·ε)` (the inverses' guarantee) passes; the threshold lies
/// far below what rounding leaves of an exactly singular matrix (pivots of a few `ε`, so
/// `κ₁ ≳ 1/(8ε)`).
pub(crate) const SINGULAR: f64 = 128.0;

/// The inverse of any finite matrix the common case did not take: singular to working
/// precision ([`Error::Singular`]) when the equilibrated matrix `B` ([`Scaled::equilibrated`])
/// has a zero pivot or `κ₁(B) ≥ 1/(SINGULAR·ε)` (LAPACK's test `RCOND < ε` of `xGECON`, here
/// with the 1-norm of the computed inverse itself rather than an estimate of it), and the
/// matrix as given fails the same test: equilibration usually lowers the condition number
/// but can raise it (a 4×4 with `κ₂ ≈ 1.6·10⁴` and `κ₁ ≈ 4.6·10⁴` passed the test only
/// unscaled). Else `C B⁻¹ R`, with `B⁻¹` by Gaussian elimination with partial pivoting in
/// `f64` (so an `f32` matrix's inverse is computed with 29 bits to spare), or
/// [`Error::Overflow`] where that is beyond the type's range. Non-finite input is
/// [`Error::NonFinite`].
#[cold]
#[inline(never)]
pub(crate) fn regular_inverse<F: Float, const N: usize>(a: &[[F; N]; N]) -> Result<[[F; N]; N], Error> {
    let e = Scaled::equilibrated(a)?;
    e.inverse().or_else(|| Scaled::uniform(a).inverse()).unwrap_or(Err(Error::Singular))
}

/// The 1-norm (the largest column sum of magnitudes) of a column-major matrix.
fn norm1<const N: usize>(m: &[[f64; N]; N]) -> f64 {
    m.iter().map(|c| c.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// `B⁻¹` (column-major) by Gauss–Jordan elimination with partial pivoting on `[B | I]`, or
/// `None` for a zero pivot.
fn eliminate<const N: usize>(b: &[[f64; N]; N]) -> Option<[[f64; N]; N]> {
    // Row-major working copies: a[i] is row i of B, x[i] row i of the right-hand side.
    let mut a: [[f64; N]; N] = core::array::from_fn(|i| core::array::from_fn(|j| b[j][i]));
    let mut x: [[f64; N]; N] =
        core::array::from_fn(|i| core::array::from_fn(|j| f64::from(u8::from(i == j))));
    for k in 0..N {
        let p = (k..N).fold(k, |p, i| if a[i][k].abs() > a[p][k].abs() { i } else { p });
        if a[p][k] == 0.0 {
            return None;
        }
        a.swap(k, p);
        x.swap(k, p);
        let (pivot_a, pivot_x) = (a[k], x[k]);
        for i in k + 1..N {
            let l = a[i][k] / pivot_a[k];
            for (v, &p) in a[i][k..].iter_mut().zip(&pivot_a[k..]) {
                *v -= l * p;
            }
            for (v, &p) in x[i].iter_mut().zip(&pivot_x) {
                *v -= l * p;
            }
        }
    }
    for k in (0..N).rev() {
        let mut row = x[k];
        for m in k + 1..N {
            for (v, &w) in row.iter_mut().zip(&x[m]) {
                *v -= a[k][m] * w;
            }
        }
        x[k] = row.map(|v| v / a[k][k]);
    }
    Some(core::array::from_fn(|j| core::array::from_fn(|i| x[i][j])))
}

/// The largest magnitude of `v`, 0 for none.
pub(crate) fn largest<F: Float>(v: impl Iterator<Item = F>) -> F {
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
        // 2^step from its bits (|step| ≤ 100, a normal f64): no libm call, exact.
        x *= F::from_f64(f64::from_bits(((1023 + step) as u64) << 52));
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

/// The inverse of a 4×4 matrix by cofactors (Laplace expansion in 2×2 minors) where
/// [`adjugate_accurate_loose`] passes, else [`regular_inverse`].
#[inline]
pub(crate) fn mat4_inverse<F: Float>(m: [[F; 4]; 4]) -> Result<[[F; 4]; 4], Error> {
    let c = Cofactors::new(&m);
    // The common case: the test implies that 1/det is normal and that the inverse is finite
    // and accurate.
    let adj = c.adjugate(&m);
    let (f, rest) = squares(&m, &adj);
    if adjugate_accurate_loose::<F, 4>(c.det, f, rest) {
        return Ok(scaled(adj, F::ONE / c.det));
    }
    regular_inverse(&m)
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

    /// Hadamard's bound on `|det|` scaled by a few roundings, `|det| ≤ k·ε·‖c₀‖⋯‖c_{N−1}‖`,
    /// in `f64` (where the squares of any `f32` neither over- nor underflow): what
    /// [`adjugate_accurate`] (`k = 2ᴺ`) and [`adjugate_accurate_loose`] (`k = 2ᴺ/√2`) imply is
    /// false. NaN or infinite columns count as singular.
    fn hadamard_singular<T: Float, const N: usize>(det: T, cols: &[[T; N]; N], k: f64) -> bool {
        let l2 = |c: &[T; N]| c.iter().fold(0.0, |s, &v| s + v.to_f64() * v.to_f64()).sqrt();
        let bound = cols.iter().fold(T::EPSILON.to_f64() * k, |acc, c| acc * l2(c));
        det.abs().to_f64().partial_cmp(&bound) != Some(core::cmp::Ordering::Greater)
    }

    fn l2<const N: usize>(c: &[f32; N]) -> f64 {
        c.iter().map(|&x| f64::from(x) * f64::from(x)).sum::<f64>().sqrt()
    }

    /// `(f, p, g)` of [`adjugate_accurate`] at once.
    fn parts<T: Float, const N: usize>(m: &[[T; N]; N], adj: &[[T; N]; N]) -> (T, T, T) {
        let (f, rest) = squares(m, adj);
        let (p, g) = rest();
        (f, p, g)
    }

    fn adjugate3(m: &[[f32; 3]; 3]) -> [[f32; 3]; 3] {
        mat3_adjugate_det(m).0
    }

    fn adjugate4(m: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
        Cofactors::new(m).adjugate(m)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 20000, ..ProptestConfig::default() })]

        /// The tests never pass where Hadamard's bound says the determinant is rounding noise,
        /// for determinants placed around the bound (where the margin matters) and anywhere
        /// else; where they pass, `1/det` is normal and the inverse finite, as their callers
        /// assume; and what the kernels' test accepts, the reference's accepts.
        #[test]
        fn the_tests_imply_hadamards_bound(
            any in prop::array::uniform16(entry()),
            near in similar(),
            f in 0.25f64..8.0,
            free in entry(),
        ) {
            let root2 = core::f64::consts::SQRT_2;
            for c in [any, near] {
                let three = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
                let (f3, p3, g3) = parts(&three, &adjugate3(&three));
                let bound = 8.0 * f64::from(f32::EPSILON) * three.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, mat3_determinant(&three)] {
                    if adjugate_accurate::<f32, 3>(det, f3, || (p3, g3)) {
                        prop_assert!(!hadamard_singular(det, &three, 8.0), "{three:?}, det {det}");
                        prop_assert!(adjugate_accurate_loose::<f32, 3>(det, f3, || (p3, g3)));
                    }
                    if adjugate_accurate_loose::<f32, 3>(det, f3, || (p3, g3)) {
                        prop_assert!(!hadamard_singular(det, &three, 8.0 / root2), "{three:?}, det {det}");
                    }
                }
                let four = [[c[0], c[1], c[2], c[3]], [c[4], c[5], c[6], c[7]], [c[8], c[9], c[10], c[11]], [c[12], c[13], c[14], c[15]]];
                let (f4, p4, g4) = parts(&four, &adjugate4(&four));
                let bound = 16.0 * f64::from(f32::EPSILON) * four.iter().map(l2).product::<f64>();
                for det in [(bound * f) as f32, free, mat4_determinant(&four)] {
                    if adjugate_accurate::<f32, 4>(det, f4, || (p4, g4)) {
                        prop_assert!(!hadamard_singular(det, &four, 16.0), "{four:?}, det {det}");
                        prop_assert!(adjugate_accurate_loose::<f32, 4>(det, f4, || (p4, g4)));
                    }
                    if adjugate_accurate_loose::<f32, 4>(det, f4, || (p4, g4)) {
                        prop_assert!(!hadamard_singular(det, &four, 16.0 / root2), "{four:?}, det {det}");
                    }
                }
                // With the matrices' own determinants, 1/det is normal and the inverse finite
                // (the inverses return their common path's result unchecked).
                let det = mat3_determinant(&three);
                if adjugate_accurate_loose::<f32, 3>(det, f3, || (p3, g3)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(all_finite(scaled(adjugate3(&three), 1.0 / det).as_flattened()), "{three:?}");
                }
                let det = mat4_determinant(&four);
                if adjugate_accurate_loose::<f32, 4>(det, f4, || (p4, g4)) {
                    prop_assert!((1.0 / det).is_normal());
                    prop_assert!(all_finite(scaled(adjugate4(&four), 1.0 / det).as_flattened()), "{four:?}");
                }
            }
        }
    }

    #[test]
    fn non_finite_columns_are_singular() {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let cols = [[1.0, 0.0, 0.0], [0.0, bad, 0.0], [0.0, 0.0, 1.0]];
            for det in [1.0, bad, f32::INFINITY] {
                let (f, p, _) = parts(&cols, &cols);
                for g in [1.0, bad] {
                    assert!(!adjugate_accurate_loose::<f32, 3>(det, f, || (p, g)));
                }
                assert!(hadamard_singular(det, &cols, 8.0));
            }
            assert_eq!(regular_inverse(&cols), Err(Error::NonFinite));
        }
        assert!(hadamard_singular(0.0f64, &[[0.0; 2]; 2], 4.0));
    }

    /// Two small singular values: the determinant is not noise, but its relative error would
    /// be about the square of κε; the common test refuses, and the inverse is still accurate.
    #[test]
    fn two_small_singular_values_take_the_accurate_path() {
        // U·diag(1, s, s)·Vᵀ with U, V rotations about (1, 2, 3) and (−2, 1, 1).
        let rotation = |axis: [f64; 3], angle: f64| -> [[f64; 3]; 3] {
            let n = axis.iter().map(|v| v * v).sum::<f64>().sqrt();
            let [x, y, z] = axis.map(|v| v / n);
            let (s, c) = angle.sin_cos();
            let t = 1.0 - c;
            [
                [t * x * x + c, t * x * y + s * z, t * x * z - s * y],
                [t * x * y - s * z, t * y * y + c, t * y * z + s * x],
                [t * x * z + s * y, t * y * z - s * x, t * z * z + c],
            ]
        };
        let product = |a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]| -> [[f64; 3]; 3] {
            core::array::from_fn(|j| core::array::from_fn(|i| (0..3).map(|k| a[k][i] * b[j][k]).sum()))
        };
        let (u, v) = (rotation([1.0, 2.0, 3.0], 0.7), rotation([-2.0, 1.0, 1.0], 1.9));
        let d = [[1.0, 0.0, 0.0], [0.0, 1e-5, 0.0], [0.0, 0.0, 1e-5]];
        let vt: [[f64; 3]; 3] = core::array::from_fn(|j| core::array::from_fn(|i| v[i][j]));
        let m = product(&product(&u, &d), &vt);
        let (adj, det) = mat3_adjugate_det(&m);
        let (f, p, g) = parts(&m, &adj);
        assert!(!adjugate_accurate::<f64, 3>(det, f, || (p, g)));
        let inv = mat3_inverse(m).unwrap();
        let residual = product(&m, &inv);
        for (j, c) in residual.iter().enumerate() {
            for (i, &r) in c.iter().enumerate() {
                assert!((r - f64::from(u8::from(i == j))).abs() < 1e-10, "{residual:?}");
            }
        }
    }
}
