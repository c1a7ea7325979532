//! Where batch results go: vectors allocated as numpy allocates large arrays (transparent huge
//! pages, so that writing 24 MB does not take 6,000 page faults), written once through a
//! [`Sink`] (no zero fill, past the caches when large), whole or in parts on threads.

use std::mem::MaybeUninit;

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

/// The slots a batch loop writes its results into, in order: a vector's spare room, or one
/// thread's part of it. When the whole result is large (and its element a multiple of 16
/// bytes) the stores are non-temporal: they skip reading each line of the destination before
/// overwriting it, a quarter of the memory traffic of composing quaternions (3.6 → 3.2 ns an
/// element, measured).
pub struct Sink<'a, O> {
    dst: &'a mut [MaybeUninit<O>],
    len: usize,
    stream: bool,
}

impl<O: Copy> Sink<'_, O> {
    /// How many results have been written.
    #[inline(always)]
    pub fn len(&self) -> usize {
        self.len
    }

    /// How many results it holds in all.
    #[inline(always)]
    pub fn room(&self) -> usize {
        self.dst.len()
    }

    /// Appends `o` (nothing when full: the loops write exactly their room).
    #[inline(always)]
    pub fn push(&mut self, o: O) {
        let Some(slot) = self.dst.get_mut(self.len) else { return };
        self.len += 1;
        #[cfg(target_arch = "x86_64")]
        if self.stream {
            use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
            let (src, dst) = (&o as *const O as *const __m128i, slot.as_mut_ptr() as *mut __m128i);
            for k in 0..std::mem::size_of::<O>() / 16 {
                // SAFETY: SSE2 is part of x86-64; `o` is `size / 16` blocks of 16 bytes and the
                // slot is 16-byte aligned (`streams` checked the start and the size); `O: Copy`,
                // so the bytes are a whole value.
                unsafe { _mm_stream_si128(dst.add(k), _mm_loadu_si128(src.add(k))) };
            }
            return;
        }
        slot.write(o);
    }

    /// Appends the `K` results of one group of lanes: one bounds check, one length update and
    /// one test of `stream` for all of them, where [`push`](Self::push) makes them per result.
    #[inline(always)]
    pub fn push_group<const K: usize>(&mut self, group: [O; K]) {
        let Some(slots) = self.dst.get_mut(self.len..self.len + K) else {
            return group.into_iter().for_each(|o| self.push(o));
        };
        self.len += K;
        #[cfg(target_arch = "x86_64")]
        if self.stream {
            use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
            let (src, dst) = (group.as_ptr() as *const __m128i, slots.as_mut_ptr() as *mut __m128i);
            for k in 0..K * std::mem::size_of::<O>() / 16 {
                // SAFETY: as in `push`: whole 16-byte blocks, aligned slots, `O: Copy`.
                unsafe { _mm_stream_si128(dst.add(k), _mm_loadu_si128(src.add(k))) };
            }
            return;
        }
        for (slot, o) in slots.iter_mut().zip(group) {
            slot.write(o);
        }
    }

    /// How many were written, the streamed stores made visible first.
    fn finish(self) -> usize {
        #[cfg(target_arch = "x86_64")]
        if self.stream {
            // SAFETY: SSE2 is part of x86-64.
            unsafe { std::arch::x86_64::_mm_sfence() };
        }
        self.len
    }
}

#[cfg(target_arch = "x86_64")]
impl<const N: usize> Sink<'_, [f64; N]> {
    /// Appends four results given as `N` vectors of lanes (lane `l` result `l`), unpacked
    /// straight into their slots: copied out through a group on the stack, as
    /// [`push_group`](Self::push_group) takes them, they cost a third of composing
    /// quaternions' instructions again.
    #[inline(always)]
    pub fn push_four(&mut self, v: [crate::lanes::F4; N]) {
        // Streamed stores need whole 16-byte pairs (`streams` allows no odd N; checked here as
        // `scatter_to` relies on it); without room for four, `push_group` pushes one by one.
        let room = self.dst.len() >= self.len + 4;
        if !room || (self.stream && N % 2 == 1) {
            return self.push_group(crate::lanes::F4::scatter(v));
        }
        let slots = &mut self.dst[self.len..self.len + 4];
        self.len += 4;
        // SAFETY: four slots of N numbers; when streaming, N is even and the slots are
        // 16-byte aligned (`streams` checked the start and the size).
        unsafe { crate::lanes::F4::scatter_to(v, slots.as_mut_ptr() as *mut f64, self.stream) };
    }
}

/// Whether `n` results of `O` starting at `start` are written past the caches.
fn streams<O>(n: usize, start: *const O) -> bool {
    let size = std::mem::size_of::<O>();
    cfg!(target_arch = "x86_64")
        && n * size >= STREAM
        && size.is_multiple_of(16)
        && (start as usize).is_multiple_of(16)
}

/// The `n` results `fill` pushes into its sink (as many as it pushes, at most `n`).
pub fn collect<O: Copy>(n: usize, fill: impl FnOnce(&mut Sink<'_, O>)) -> Vec<O> {
    let mut out = with_capacity(n);
    let stream = streams(n, out.as_ptr());
    let mut sink = Sink { dst: &mut out.spare_capacity_mut()[..n], len: 0, stream };
    fill(&mut sink);
    let len = sink.finish();
    // SAFETY: the sink wrote the first `len` slots.
    unsafe { out.set_len(len) };
    out
}

/// The `n` results computed in `threads` parts side by side: `fill(start, sink)` writes
/// results `start .. start + sink.room()`. Parts are whole groups of four (the lanes' width)
/// but the last. The first error, by position, is returned.
pub fn collect_parallel<O: Copy + Send, E: Send>(
    n: usize,
    threads: usize,
    fill: impl Fn(usize, &mut Sink<'_, O>) -> Result<(), E> + Sync,
) -> Result<Vec<O>, E> {
    if threads <= 1 {
        let mut result = Ok(());
        let out = collect(n, |sink| result = fill(0, sink));
        return result.map(|()| out);
    }
    let mut out = with_capacity(n);
    let stream = streams(n, out.as_ptr());
    let part = n.div_ceil(threads).next_multiple_of(4).max(4);
    let fill = &fill;
    let parts: Vec<Result<(usize, usize), E>> = std::thread::scope(|scope| {
        let mut pieces = out.spare_capacity_mut()[..n].chunks_mut(part).enumerate();
        let first = pieces.next();
        let others: Vec<_> = pieces
            .map(|(k, dst)| {
                scope.spawn(move || {
                    let mut sink = Sink { dst, len: 0, stream };
                    let room = sink.room();
                    fill(k * part, &mut sink).map(|()| (sink.finish(), room))
                })
            })
            .collect();
        let mut results = Vec::with_capacity(threads);
        if let Some((_, dst)) = first {
            let mut sink = Sink { dst, len: 0, stream };
            let room = sink.room();
            results.push(fill(0, &mut sink).map(|()| (sink.finish(), room)));
        }
        // A thread that panicked passes its panic on, as the loop on one thread would.
        results.extend(others.into_iter().map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p))));
        results
    });
    let mut len = 0;
    for r in parts {
        let (written, room) = r?;
        len += written;
        if written < room {
            break;
        }
    }
    // SAFETY: every part before the first short one wrote all its slots, and that one its first
    // `written`: the first `len` slots are written.
    unsafe { out.set_len(len) };
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_results_of_whole_sixteen_byte_blocks_are_streamed() {
        let aligned = 4096 as *const [f64; 4];
        assert!(cfg!(not(target_arch = "x86_64")) || streams::<[f64; 4]>(600_000, aligned));
        assert!(!streams::<[f64; 4]>(1000, aligned));
        assert!(!streams::<[f64; 3]>(1_000_000, aligned as *const [f64; 3]));
        assert!(!streams::<[f64; 4]>(600_000, 4104 as *const [f64; 4]));
    }

    #[test]
    fn parts_on_threads_give_the_one_thread_results_and_its_first_error() {
        for threads in 1..=5 {
            for n in [0, 1, 3, 4, 5, 17, 1000, 100_003] {
                let fill = |start: usize, out: &mut Sink<'_, [u64; 2]>| {
                    for i in start..start + out.room() {
                        out.push([i as u64, 3 * i as u64]);
                    }
                    Ok::<(), usize>(())
                };
                let want: Vec<[u64; 2]> = (0..n as u64).map(|i| [i, 3 * i]).collect();
                assert_eq!(collect_parallel(n, threads, fill), Ok(want), "{threads} threads, {n}");
                // Errors at two places: the first by position is the one returned.
                let failing = |start: usize, out: &mut Sink<'_, [u64; 2]>| {
                    for i in start..start + out.room() {
                        if i == n / 2 || i == n - 1 {
                            return Err(i);
                        }
                        out.push([0, 0]);
                    }
                    Ok(())
                };
                if n > 0 {
                    assert_eq!(collect_parallel(n, threads, failing), Err(n / 2), "{threads} threads, {n}");
                }
            }
        }
    }

    #[test]
    fn groups_fill_their_slots_streamed_or_not_and_stop_when_full() {
        // 16 MiB of 16-byte results is streamed; 6 is not, and its last group finds 2 slots.
        for n in [6, 1 << 20] {
            let out = collect(n, |s: &mut Sink<'_, [u64; 2]>| {
                for i in (0..n as u64 + 4).step_by(4) {
                    s.push_group([[i, 1], [i + 1, 2], [i + 2, 3], [i + 3, 4]]);
                }
            });
            let want: Vec<[u64; 2]> = (0..n as u64).map(|i| [i, i % 4 + 1]).collect();
            assert_eq!(out, want, "{n}");
        }
    }

    #[test]
    fn a_full_sink_ignores_more() {
        let out = collect(2, |s: &mut Sink<'_, u32>| (0..5).for_each(|i| s.push(i)));
        assert_eq!(out, [0, 1]);
    }
}
