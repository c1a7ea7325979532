//! Asking the CPU for memory before it is needed: a large graph's lookups are cache misses,
//! and misses asked for together take the time of one.

/// Brings the cache lines of `x` into the cache (a hint: on targets without a stable prefetch
/// instruction, nothing).
#[inline(always)]
pub(crate) fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    {
        use core::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        let p = (x as *const T).cast::<i8>();
        let size = core::mem::size_of::<T>();
        // SAFETY: SSE is part of x86-64; a prefetch is a hint that reads nothing and cannot
        // fault, whatever the address. The offsets stay within `x`.
        unsafe {
            let mut offset = 0;
            while offset < size {
                _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(offset));
                offset += 64;
            }
            // The last line, where `x` may straddle one more than its size needs (a `T` aligned
            // to its own size, as the name table's slots are, cannot).
            if core::mem::align_of::<T>() < size {
                _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(size - 1));
            }
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}
