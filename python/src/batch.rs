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

/// `f` of each element.
pub fn map<A: Copy, O>(a: &[A], f: impl Fn(A) -> O) -> Vec<O> {
    let mut out = with_capacity(a.len());
    out.extend(a.iter().map(|&x| f(x)));
    out
}

/// `f(a[i], b[j])` over the broadcast of the two operands (`total` elements; `ia`, `ib` say
/// which element of each goes with each output).
pub fn map2<A: Copy, B: Copy, O>(
    a: &[A],
    ia: &Index,
    b: &[B],
    ib: &Index,
    total: usize,
    f: impl Fn(A, B) -> O,
) -> Vec<O> {
    let mut out = with_capacity(total);
    match (ia, ib) {
        (Index::Same, Index::Same) => out.extend(a.iter().zip(b).map(|(&x, &y)| f(x, y))),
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
    let mut out = with_capacity(a.len());
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX.
        unsafe { lanes_avx(a, k, &mut out, &mut special)? };
    }
    for (i, &x) in a.iter().enumerate().skip(out.len()) {
        let (mut y, s) = k.lanes::<f64>(x);
        if s {
            special(i, x, &mut y)?;
        }
        out.push(y);
    }
    Ok(out)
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
    out: &mut Vec<[f64; O]>,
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
        out.extend_from_slice(&y);
    }
    Ok(())
}
