//! Batch loops: outputs allocated as numpy allocates large arrays (transparent huge pages, so
//! that writing 24 MB does not take 6,000 page faults), written once (no zero fill), and the
//! broadcasting cases (same shape, one operand single) each in their own tight loop.

use crate::arrays::Index;
use crate::lanes::Real;

/// Allocations this large ask the kernel for huge pages, as numpy's do.
const HUGE: usize = 4 << 20;

/// An empty vector with room for `n` elements, its memory backed by huge pages when large.
pub fn with_capacity<T>(n: usize) -> Vec<T> {
    let v = Vec::with_capacity(n);
    let bytes = n * std::mem::size_of::<T>();
    #[cfg(target_os = "linux")]
    if bytes >= HUGE {
        // The 2 MiB-aligned part of the block; advice only, so a refusal changes nothing.
        let start = v.as_ptr() as usize;
        let aligned = (start + (2 << 20) - 1) & !((2 << 20) - 1);
        let end = (start + bytes) & !((2 << 20) - 1);
        if end > aligned {
            // SAFETY: the range lies inside the allocation just made; madvise only advises.
            unsafe {
                libc::madvise(aligned as *mut libc::c_void, end - aligned, libc::MADV_HUGEPAGE);
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (bytes, HUGE);
    v
}

/// Results at least this large (half the last-level cache here) are written past the caches:
/// they would be evicted before anything read them back.
const STREAM: usize = 16 << 20;

/// Where a batch loop puts its results: a vector with room for all of them, written with
/// non-temporal stores when the whole is large (and its element a multiple of 16 bytes).
/// Those skip reading each line of the destination before overwriting it, a quarter of the
/// memory traffic of composing quaternions (3.6 → 3.1 ns an element, measured).
pub struct Sink<O> {
    out: Vec<O>,
    stream: bool,
}

impl<O: Copy> Sink<O> {
    /// Room for `n` results.
    pub fn new(n: usize) -> Self {
        let out = with_capacity::<O>(n);
        let size = std::mem::size_of::<O>();
        let stream = cfg!(target_arch = "x86_64")
            && n * size >= STREAM
            && size.is_multiple_of(16)
            && (out.as_ptr() as usize).is_multiple_of(16);
        Sink { out, stream }
    }

    /// Appends `o`.
    #[inline(always)]
    pub fn push(&mut self, o: O) {
        let len = self.out.len();
        #[cfg(target_arch = "x86_64")]
        if self.stream && len < self.out.capacity() {
            use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
            let (src, dst) =
                (&o as *const O as *const __m128i, self.out.as_mut_ptr().wrapping_add(len) as *mut __m128i);
            for k in 0..std::mem::size_of::<O>() / 16 {
                // SAFETY: SSE2 is part of x86-64; `o` is `size / 16` blocks of 16 bytes, the
                // slot `len` lies in the capacity and is 16-byte aligned (the vector is, and
                // so is the size); `O: Copy`, so the bytes are a whole value.
                unsafe { _mm_stream_si128(dst.add(k), _mm_loadu_si128(src.add(k))) };
            }
            // SAFETY: slot `len` was just written.
            unsafe { self.out.set_len(len + 1) };
            return;
        }
        self.out.push(o);
    }

    /// The results (the streamed stores made visible first).
    pub fn finish(self) -> Vec<O> {
        #[cfg(target_arch = "x86_64")]
        if self.stream {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { std::arch::x86_64::_mm_sfence() };
        }
        self.out
    }
}

/// `f` of each element.
pub fn map<A: Copy, O: Copy>(a: &[A], f: impl Fn(A) -> O) -> Vec<O> {
    let mut out = Sink::new(a.len());
    for &x in a {
        out.push(f(x));
    }
    out.finish()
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
    let mut out = with_capacity(total);
    match (ia, ib) {
        (Index::Same, Index::Same) => {
            let mut out = Sink::new(total);
            for (&x, &y) in a.iter().zip(b) {
                out.push(f(x, y));
            }
            return out.finish();
        }
        (Index::One, Index::Same) => out.extend(b.iter().map(|&y| f(a[0], y))),
        (Index::Same, Index::One) => out.extend(a.iter().map(|&x| f(x, b[0]))),
        _ => out.extend((0..total).map(|k| f(a[ia.at(k)], b[ib.at(k)]))),
    }
    out
}

/// `f(a[i], b[j], c[k])` over the broadcast of three operands.
pub fn map3<A: Copy, B: Copy, C: Copy, O>(
    (a, ia): (&[A], &Index),
    (b, ib): (&[B], &Index),
    (c, ic): (&[C], &Index),
    total: usize,
    f: impl Fn(A, B, C) -> O,
) -> Vec<O> {
    let mut out = with_capacity(total);
    match (ia, ib, ic) {
        (Index::Same, Index::Same, Index::Same) => {
            out.extend(a.iter().zip(b).zip(c).map(|((&x, &y), &z)| f(x, y, z)));
        }
        _ => out.extend((0..total).map(|k| f(a[ia.at(k)], b[ib.at(k)], c[ic.at(k)]))),
    }
    out
}

/// `f` of each element, stopping at the first error (returned with its index).
pub fn try_map<A: Copy, O, E>(a: &[A], f: impl Fn(A) -> Result<O, E>) -> Result<Vec<O>, (usize, E)> {
    let mut out = with_capacity(a.len());
    for (i, &x) in a.iter().enumerate() {
        out.push(f(x).map_err(|e| (i, e))?);
    }
    Ok(out)
}

/// A formula written once for one lane and for four ([`Real`]): its outputs for one input
/// and, per lane, whether that lane is special (what that means is the caller's).
pub trait Lanes<const I: usize, const O: usize> {
    fn lanes<F: Real>(&self, x: [F; I]) -> ([F; O], F::Mask);
}

/// `k` of each input, four at a time where the CPU has AVX (the same bits as one at a time).
/// `special(i, x, y)` is called for each special lane, in order, with its index, input and
/// output (which it may replace); an error from it stops the loop.
pub fn lanes<K: Lanes<I, O>, E, const I: usize, const O: usize>(
    a: &[[f64; I]],
    k: &K,
    mut special: impl FnMut(usize, [f64; I], &mut [f64; O]) -> Result<(), E>,
) -> Result<Vec<[f64; O]>, E> {
    let mut out = Sink::new(a.len());
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX.
        unsafe { lanes_avx(a, k, &mut out, &mut special)? };
    }
    for (i, &x) in a.iter().enumerate().skip(out.out.len()) {
        let (mut y, s) = k.lanes::<f64>(x);
        if s {
            special(i, x, &mut y)?;
        }
        out.push(y);
    }
    Ok(out.finish())
}

/// [`lanes`] on the whole groups of four.
///
/// # Safety
/// The CPU must have AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn lanes_avx<K: Lanes<I, O>, E, const I: usize, const O: usize>(
    a: &[[f64; I]],
    k: &K,
    out: &mut Sink<[f64; O]>,
    special: &mut impl FnMut(usize, [f64; I], &mut [f64; O]) -> Result<(), E>,
) -> Result<(), E> {
    use crate::lanes::F4;
    let (groups, _) = a.as_chunks::<4>();
    for (g, x) in groups.iter().enumerate() {
        let (y, s) = k.lanes(F4::gather(x));
        let mut y = F4::scatter(y);
        if s.any() {
            for l in 0..4 {
                if s.lane(l) {
                    special(4 * g + l, x[l], &mut y[l])?;
                }
            }
        }
        for y in y {
            out.push(y);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinks_hold_every_result_streamed_or_not() {
        // 600,000 × 32 bytes is past the streaming size; 24-byte elements are never streamed.
        #[cfg(target_arch = "x86_64")]
        assert!(Sink::<[f64; 4]>::new(600_000).stream && !Sink::<[f64; 3]>::new(1_000_000).stream);
        assert!(!Sink::<[f64; 4]>::new(1000).stream);
        for n in [0, 1, 7, 1000, 600_000, 600_001] {
            let a: Vec<u64> = (0..n as u64).collect();
            let f = |i: u64| [i as f64, -(i as f64), 0.5 * i as f64, 1.0 / (1 + i) as f64];
            let want: Vec<[f64; 4]> = a.iter().map(|&i| f(i)).collect();
            assert_eq!(map(&a, f), want);
            assert_eq!(
                map2(&a, &Index::Same, &a, &Index::Same, n, |x, y| f(x + y)),
                a.iter().map(|&i| f(2 * i)).collect::<Vec<_>>()
            );
            let g = |i: u64| [i as f64; 3];
            assert_eq!(map(&a, g), a.iter().map(|&i| g(i)).collect::<Vec<_>>());
        }
    }
}
