//! Batch loops: outputs written once through a [`Sink`] (no zero fill), the broadcasting
//! cases (same shape, one operand single) each in their own tight loop, and the formulas
//! written over [`Real`] four lanes at a time, on several threads when the batch is long.

use crate::arrays::Index;
use crate::lanes::Real;
pub use crate::sink::{Sink, with_capacity};
use crate::sink::{collect, collect_parallel};

/// Numbers of a batch's results: [`all_finite`] checks them.
pub trait Float: Copy {
    /// Whether every number of `x` is finite.
    fn all_finite(x: &[Self]) -> bool;
}

/// [`Float`] for `f64` and `f32`: an `or` of the bits of `x · 0`, which has only a sign bit
/// set while every `x` is finite (`x · 0` is `±0`, NaN for an infinity or a NaN). A loop the
/// compiler vectorises, where one of compares and branches would not be; with AVX where the
/// CPU has it (four float64s an instruction, SSE2's two).
macro_rules! impl_float {
    ($t:ty) => {
        impl Float for $t {
            fn all_finite(x: &[$t]) -> bool {
                #[inline(always)]
                fn portable(x: &[$t]) -> bool {
                    x.iter().fold(0, |acc, &x| acc | (x * 0.0).to_bits()) << 1 == 0
                }
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx") {
                    #[target_feature(enable = "avx")]
                    unsafe fn avx(x: &[$t]) -> bool {
                        portable(x)
                    }
                    // SAFETY: the CPU has AVX.
                    return unsafe { avx(x) };
                }
                portable(x)
            }
        }
    };
}

impl_float!(f64);
impl_float!(f32);

/// Whether every number of `x` is finite: the check of the results of the batch loops that
/// can overflow from finite operands.
pub fn all_finite<F: Float>(x: &[F]) -> bool {
    F::all_finite(x)
}

/// `f` of each element.
pub fn map<A: Copy, O: Copy>(a: &[A], f: impl Fn(A) -> O) -> Vec<O> {
    collect(a.len(), |out| a.iter().for_each(|&x| out.push(f(x))))
}

/// `f(i)` for `i` in `0..n`, for a formula that costs more than moving its operands: long
/// batches are split across threads ([`crate::threads`]).
pub fn par_each<O: Copy + Send>(n: usize, f: impl Fn(usize) -> O + Sync) -> Vec<O> {
    let out = collect_parallel(n, crate::threads::for_batch(n), |start, out| {
        (start..start + out.room()).for_each(|i| out.push(f(i)));
        Ok::<(), std::convert::Infallible>(())
    });
    out.unwrap_or_default()
}

/// `f(a[i], b[j])` over the broadcast of the two operands (`total` elements; `ia`, `ib` say
/// which element of each goes with each output).
pub fn map2<A: Copy, B: Copy, O: Copy>(
    a: &[A],
    ia: &Index,
    b: &[B],
    ib: &Index,
    total: usize,
    f: impl Fn(A, B) -> O,
) -> Vec<O> {
    if let (Index::Same, Index::Same) = (ia, ib) {
        return collect(total, |out| a.iter().zip(b).for_each(|(&x, &y)| out.push(f(x, y))));
    }
    let mut out = with_capacity(total);
    extend2(&mut out, (a, ia), (b, ib), 0..total, &f);
    out
}

/// Appends outputs `range` of [`map2`] to `out`, each broadcasting case in its own loop.
#[inline(always)]
fn extend2<A: Copy, B: Copy, O>(
    out: &mut Vec<O>,
    (a, ia): (&[A], &Index),
    (b, ib): (&[B], &Index),
    range: std::ops::Range<usize>,
    f: &impl Fn(A, B) -> O,
) {
    match (ia, ib) {
        (Index::Same, Index::Same) => {
            out.extend(a[range.clone()].iter().zip(&b[range]).map(|(&x, &y)| f(x, y)))
        }
        (Index::One, Index::Same) => out.extend(b[range].iter().map(|&y| f(a[0], y))),
        (Index::Same, Index::One) => out.extend(a[range].iter().map(|&x| f(x, b[0]))),
        _ => out.extend(range.map(|k| f(a[ia.at(k)], b[ib.at(k)]))),
    }
}

/// Results checked a block at a time, just after the block is written (still in the cache;
/// a pass over the whole batch afterwards would read it back from memory): 12 KiB of
/// float64 vectors.
const CHECKED_BLOCK: usize = 512;

/// [`map2`] for results that can overflow from finite operands: `None` if one is not
/// [`all_finite`].
pub fn map2_finite<A: Copy, B: Copy, F: Float, const K: usize>(
    a: &[A],
    ia: &Index,
    b: &[B],
    ib: &Index,
    total: usize,
    f: impl Fn(A, B) -> [F; K],
) -> Option<Vec<[F; K]>> {
    let mut out = with_capacity(total);
    for start in (0..total).step_by(CHECKED_BLOCK) {
        extend2(&mut out, (a, ia), (b, ib), start..total.min(start + CHECKED_BLOCK), &f);
        if !all_finite(out[start..].as_flattened()) {
            return None;
        }
    }
    Some(out)
}

/// [`map`] for results that can overflow from finite operands: `None` if one is not
/// [`all_finite`].
pub fn map_finite<A: Copy, F: Float, const K: usize>(
    a: &[A],
    f: impl Fn(A) -> [F; K],
) -> Option<Vec<[F; K]>> {
    map2_finite(&[()], &Index::One, a, &Index::Same, a.len(), |(), x| f(x))
}

/// Slerp of the pairs `(a[i], b[i], t[i])` (slices of one length): the library's batch slerp
/// on blocks of the slices themselves.
pub fn slerp_slices(a: &[[f64; 4]], b: &[[f64; 4]], t: &[f64]) -> Vec<[f64; 4]> {
    let n = a.len().min(b.len()).min(t.len());
    slerp_blocks(n, |from, to, r| frames3d::DQuat::slerp_arrays(&a[from..to], &b[from..to], &t[from..to], r))
}

/// Slerp of `n` pairs, `pair(i)` the quaternions and fraction of pair `i`: gathered a block
/// at a time for the library's batch slerp.
pub fn slerp(n: usize, pair: impl Fn(usize) -> ([f64; 4], [f64; 4], f64) + Sync) -> Vec<[f64; 4]> {
    slerp_blocks(n, |from, to, r| {
        let (mut a, mut b, mut t) = ([[0.0; 4]; SLERP_BLOCK], [[0.0; 4]; SLERP_BLOCK], [0.0; SLERP_BLOCK]);
        for j in 0..to - from {
            (a[j], b[j], t[j]) = pair(from + j);
        }
        frames3d::DQuat::slerp_arrays(&a[..to - from], &b, &t, r)
    })
}

/// The pairs a slerp block holds (a buffer of results that stays in the cache).
const SLERP_BLOCK: usize = 256;

/// The `n` slerps that `block(from, to, r)` writes to `r` (pairs `from .. to`, at most
/// [`SLERP_BLOCK`] of them, returning how many): the library's batch slerp, four pairs at a
/// time, the same bits as `DQuat::slerp`; on several threads when the batch is long.
fn slerp_blocks(
    n: usize,
    block: impl Fn(usize, usize, &mut [[f64; 4]; SLERP_BLOCK]) -> usize + Sync,
) -> Vec<[f64; 4]> {
    let out = collect_parallel(n, crate::threads::for_batch(n), |start, out| {
        let mut r = [[0.0; 4]; SLERP_BLOCK];
        let end = start + out.room();
        for from in (start..end).step_by(SLERP_BLOCK) {
            let done = block(from, end.min(from + SLERP_BLOCK), &mut r);
            r[..done].iter().for_each(|&q| out.push(q));
        }
        Ok::<(), std::convert::Infallible>(())
    });
    out.unwrap_or_default()
}

/// `f(i)` for `i` in `0..n`, stopping at the first error (returned with its index).
pub fn try_each<O, E>(n: usize, f: impl Fn(usize) -> Result<O, E>) -> Result<Vec<O>, (usize, E)> {
    let mut out = with_capacity(n);
    for i in 0..n {
        out.push(f(i).map_err(|e| (i, e))?);
    }
    Ok(out)
}

/// `f` of each element, stopping at the first error (returned with its index).
pub fn try_map<A: Copy, O, E>(a: &[A], f: impl Fn(A) -> Result<O, E>) -> Result<Vec<O>, (usize, E)> {
    try_each(a.len(), |i| f(a[i]))
}

/// A formula written once for one lane and for four ([`Real`]): its outputs for one input
/// and, per lane, whether that lane is special (what that means is the caller's).
pub trait Lanes<const I: usize, const O: usize> {
    /// Whether the arithmetic, not moving the numbers, sets the pace: only then does a long
    /// batch pay for more threads (a product of two quaternions does not: measured no faster
    /// on two).
    const COMPUTE_BOUND: bool = true;
    fn lanes<F: Real>(&self, x: [F; I]) -> ([F; O], F::Mask);
}

/// The inputs of a [`Lanes`] formula: element `i` as one array, or elements `i .. i + 4` as
/// four lanes.
pub trait Inputs<const I: usize>: Sync {
    fn len(&self) -> usize;
    fn one(&self, i: usize) -> [f64; I];
    /// Elements `i .. i + 4` (all within `len`), lane `l` holding element `i + l`.
    #[cfg(target_arch = "x86_64")]
    fn four(&self, i: usize) -> [crate::lanes::F4; I];
}

impl<const I: usize> Inputs<I> for [[f64; I]] {
    #[inline(always)]
    fn len(&self) -> usize {
        <[[f64; I]]>::len(self)
    }
    #[inline(always)]
    fn one(&self, i: usize) -> [f64; I] {
        self[i]
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn four(&self, i: usize) -> [crate::lanes::F4; I] {
        let (x, _) = self[i..i + 4].as_chunks::<4>();
        crate::lanes::F4::gather(&x[0])
    }
}

/// Two batches of quaternions side by side, element `i` the eight numbers of both.
pub struct Pair<'a>(pub &'a [[f64; 4]], pub &'a [[f64; 4]]);

impl Inputs<8> for Pair<'_> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.0.len().min(self.1.len())
    }
    #[inline(always)]
    fn one(&self, i: usize) -> [f64; 8] {
        let (a, b) = (self.0[i], self.1[i]);
        [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn four(&self, i: usize) -> [crate::lanes::F4; 8] {
        let (a, b) = (self.0.four(i), self.1.four(i));
        [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
    }
}

/// `k` of each input, four at a time where the CPU has AVX (the same bits as one at a time),
/// on several threads when the batch is long ([`crate::threads`]). `special(i, x, y)` is
/// called for each special lane with its index, input and output (which it may replace); an
/// error from it stops the loop (the first by index is returned).
pub fn lanes<A: Inputs<I> + ?Sized, K: Lanes<I, O> + Sync, E: Send, const I: usize, const O: usize>(
    a: &A,
    k: &K,
    special: impl Fn(usize, [f64; I], &mut [f64; O]) -> Result<(), E> + Sync,
) -> Result<Vec<[f64; O]>, E> {
    let threads = if K::COMPUTE_BOUND { crate::threads::for_batch(a.len()) } else { 1 };
    collect_parallel(a.len(), threads, |start, out| {
        let end = start + out.room();
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU has AVX.
            unsafe { lanes_avx(a, start..end, k, &special, out)? };
        }
        for i in start + out.len()..end {
            let x = a.one(i);
            let (mut y, s) = k.lanes::<f64>(x);
            if s {
                special(i, x, &mut y)?;
            }
            out.push(y);
        }
        Ok(())
    })
}

/// [`lanes`] on the whole groups of four of the elements `range` of `a`.
///
/// # Safety
/// The CPU must have AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn lanes_avx<A: Inputs<I> + ?Sized, K: Lanes<I, O>, E, const I: usize, const O: usize>(
    a: &A,
    range: std::ops::Range<usize>,
    k: &K,
    special: &impl Fn(usize, [f64; I], &mut [f64; O]) -> Result<(), E>,
    out: &mut Sink<'_, [f64; O]>,
) -> Result<(), E> {
    use crate::lanes::F4;
    let mut i = range.start;
    while i + 4 <= range.end {
        let (y, s) = k.lanes(a.four(i));
        if s.any() {
            let mut y = F4::scatter(y);
            for l in 0..4 {
                if s.lane(l) {
                    special(i + l, a.one(i + l), &mut y[l])?;
                }
            }
            out.push_group(y);
        } else {
            out.push_four(y);
        }
        i += 4;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_give_every_result_streamed_or_not_threaded_or_not() {
        // 600,000 × 32 bytes is past the streaming size and the threads' threshold.
        for n in [0, 1, 7, 1000, 600_000, 600_001] {
            let a: Vec<u64> = (0..n as u64).collect();
            let f = |i: u64| [i as f64, -(i as f64), 0.5 * i as f64, 1.0 / (1 + i) as f64];
            let want: Vec<[f64; 4]> = a.iter().map(|&i| f(i)).collect();
            assert_eq!(map(&a, f), want);
            assert_eq!(par_each(n, |i| f(a[i])), want);
            assert_eq!(
                map2(&a, &Index::Same, &a, &Index::Same, n, |x, y| f(x + y)),
                a.iter().map(|&i| f(2 * i)).collect::<Vec<_>>()
            );
            let g = |i: u64| [i as f64; 3];
            assert_eq!(map(&a, g), a.iter().map(|&i| g(i)).collect::<Vec<_>>());
        }
    }

    #[test]
    fn all_finite_sees_every_infinity_and_nan_and_nothing_else() {
        let finite = [0.0, -0.0, 5e-324, -1e-310, 1.0, -f64::MAX, f64::MAX, f64::MIN_POSITIVE];
        let finite32 = [0.0, -0.0, 1e-45, -1e-40, 1.0, -f32::MAX, f32::MAX, f32::MIN_POSITIVE];
        assert!(all_finite(&finite) && all_finite(&finite32) && all_finite::<f64>(&[]));
        for bad in [f64::INFINITY, -f64::INFINITY, f64::NAN, -f64::NAN] {
            for at in [0, 3, 7] {
                let (mut x, mut y) = (finite, finite32);
                (x[at], y[at]) = (bad, bad as f32);
                assert!(!all_finite(&x) && !all_finite(&y));
            }
        }
    }

    #[test]
    fn checked_maps_refuse_an_overflow_in_any_block_and_keep_the_rest() {
        let n = 3 * CHECKED_BLOCK + 5;
        let a: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let f = |x: f64, y: f64| [x * y, x, -y];
        let want: Vec<[f64; 3]> = a.iter().map(|&x| f(x, 2.0)).collect();
        assert_eq!(map2_finite(&a, &Index::Same, &[2.0], &Index::One, n, f), Some(want.clone()));
        assert_eq!(map_finite(&a, |x| f(x, 2.0)), Some(want));
        for at in [0, CHECKED_BLOCK - 1, CHECKED_BLOCK, n - 1] {
            let mut b = a.clone();
            b[at] = f64::MAX;
            assert_eq!(map2_finite(&b, &Index::Same, &[2.0], &Index::One, n, f), None, "{at}");
            assert_eq!(map2_finite(&[2.0], &Index::One, &b, &Index::Same, n, f), None, "{at}");
            assert_eq!(map2_finite(&b, &Index::Same, &a, &Index::Same, n, |x, y| f(x, 2.0 + y)), None);
        }
    }
}
