//! The package's allocator: the system's, except that a few large freed blocks are kept for
//! the next large result. A fresh block costs the kernel's zeroing of every page on first
//! write (numpy's `empty` + `fill` of 72 MB: 10.5 ns an element, the fill of an existing
//! array 3.0), more than most batch formulas; a result freed and made again (the same call
//! on the next frame, the next chunk of a point cloud, a chain of calls) then reuses warm
//! pages, as numpy itself does for small arrays and PyTorch's caching allocator for large ones.
//!
//! At most `FRAMES3D_BUFFER_CACHE` bytes (read once; 256 MiB by default) are held, in at most
//! [`SLOTS`] blocks of [`MIN`] bytes or more, the oldest given back first;
//! `frames3d.set_buffer_cache(0)` gives everything back and turns it off. Only glibc reports a
//! block's real size, which the cache needs; elsewhere this is the system allocator.

use std::alloc::{GlobalAlloc, Layout, System};
#[cfg(all(target_os = "linux", target_env = "gnu"))]
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Blocks this large are cached (glibc reuses smaller ones itself; larger ones it maps fresh).
pub const MIN: usize = 4 << 20;
/// How many blocks the cache holds at most.
pub const SLOTS: usize = 8;
/// The default limit on the bytes held.
const DEFAULT_LIMIT: usize = 256 << 20;
/// The limit (set from the environment when the module loads).
static LIMIT: AtomicUsize = AtomicUsize::new(DEFAULT_LIMIT);

/// The allocator of the extension module's Rust code (its result vectors among it).
pub struct Allocator;

#[cfg(all(target_os = "linux", target_env = "gnu"))]
mod cache {
    use super::*;

    /// A held block: its address, its usable size and when it was freed (a counter).
    #[derive(Clone, Copy)]
    struct Block {
        ptr: usize,
        size: usize,
        freed: u64,
    }

    struct Cache {
        blocks: [Option<Block>; SLOTS],
        held: usize,
        clock: u64,
    }

    // A fixed array under a futex lock: nothing here allocates, so the allocator may use it.
    static CACHE: Mutex<Cache> = Mutex::new(Cache { blocks: [None; SLOTS], held: 0, clock: 0 });

    fn lock() -> std::sync::MutexGuard<'static, Cache> {
        CACHE.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// A held block of at least `size` bytes and at most twice that, the smallest.
    pub fn take(size: usize) -> Option<*mut u8> {
        let mut c = lock();
        let (i, b) = c
            .blocks
            .iter()
            .enumerate()
            .filter_map(|(i, b)| b.filter(|b| b.size >= size && b.size / 2 <= size).map(|b| (i, b)))
            .min_by_key(|(_, b)| b.size)?;
        c.blocks[i] = None;
        c.held -= b.size;
        Some(b.ptr as *mut u8)
    }

    /// Removes the oldest held blocks until `fits` says the rest fit (or none is left), into
    /// `out`, for the caller to free once the lock is released.
    fn evict(c: &mut Cache, out: &mut [usize; SLOTS], fits: impl Fn(&Cache) -> bool) -> usize {
        let mut n = 0;
        while !fits(c) {
            let oldest =
                (0..SLOTS).filter(|&i| c.blocks[i].is_some()).min_by_key(|&i| c.blocks[i].map(|b| b.freed));
            let Some(b) = oldest.and_then(|i| c.blocks[i].take()) else { break };
            c.held -= b.size;
            out[n] = b.ptr;
            n += 1;
        }
        n
    }

    /// Frees evicted blocks (outside the lock: `free` may unmap, a system call).
    fn free_all(ptrs: &[usize]) {
        for &p in ptrs {
            // SAFETY: an evicted block is malloc's and no one else's.
            unsafe { libc::free(p as *mut libc::c_void) };
        }
    }

    /// Holds the block at `ptr` if the limit allows, giving back the oldest to make room;
    /// false if it is not held (the caller frees it).
    pub fn keep(ptr: *mut u8, limit: usize) -> bool {
        // SAFETY: `ptr` is a live block of the system allocator (malloc's).
        let size = unsafe { libc::malloc_usable_size(ptr.cast()) };
        if size > limit {
            return false;
        }
        let mut evicted = [0; SLOTS];
        let (n, kept) = {
            let mut c = lock();
            let fits = |c: &Cache| c.held + size <= limit && c.blocks.iter().any(Option::is_none);
            let n = evict(&mut c, &mut evicted, fits);
            let kept = fits(&c);
            if kept {
                c.clock += 1;
                let (freed, slot) = (c.clock, c.blocks.iter().position(Option::is_none));
                if let Some(i) = slot {
                    c.blocks[i] = Some(Block { ptr: ptr as usize, size, freed });
                    c.held += size;
                }
            }
            (n, kept)
        };
        free_all(&evicted[..n]);
        kept
    }

    /// Gives back every held block beyond `limit` bytes, the oldest first.
    pub fn trim(limit: usize) {
        let mut evicted = [0; SLOTS];
        let n = evict(&mut lock(), &mut evicted, |c| c.held <= limit);
        free_all(&evicted[..n]);
    }

    /// The bytes held.
    pub fn held() -> usize {
        lock().held
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
mod cache {
    pub fn take(_: usize) -> Option<*mut u8> {
        None
    }
    pub fn keep(_: *mut u8, _: usize) -> bool {
        false
    }
    pub fn trim(_: usize) {}
    pub fn held() -> usize {
        0
    }
}

/// Reads `FRAMES3D_BUFFER_CACHE` (when the module loads: the allocator itself never reads the
/// environment, whose lock an allocation may be made under).
pub fn init() {
    if let Some(n) = std::env::var("FRAMES3D_BUFFER_CACHE").ok().and_then(|s| s.trim().parse::<usize>().ok())
    {
        LIMIT.store(n, Ordering::Relaxed);
    }
}

/// The limit in bytes.
fn limit() -> usize {
    LIMIT.load(Ordering::Relaxed)
}

/// Whether a block of this layout may come from or go to the cache: large, and aligned as
/// malloc aligns (the system allocator takes other alignments elsewhere).
fn cached(layout: Layout) -> bool {
    layout.size() >= MIN && layout.align() <= 16
}

// SAFETY: every block comes from `System` (directly or through the cache, which holds only
// `System`'s blocks of malloc's alignment, at least as large as asked) and goes back to it or
// to the cache; a held block is referenced by nothing else.
unsafe impl GlobalAlloc for Allocator {
    #[inline]
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if cached(layout)
            && let Some(p) = cache::take(layout.size())
        {
            return p;
        }
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }

    #[inline]
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if cached(layout) && cache::keep(ptr, limit()) {
            return;
        }
        // SAFETY: `ptr` is `System`'s (a cached block too: malloc's, freed by `free`).
        unsafe { System.dealloc(ptr, layout) }
    }

    #[inline]
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // Fresh pages are zero already: the system's `calloc` is the fast way here.
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc_zeroed(layout) }
    }

    #[inline]
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: `ptr` is malloc's (from the cache too, at least `layout.size()` bytes), and
        // `realloc` takes any of malloc's blocks.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Sets how many bytes of freed large result buffers (4 MiB or more each, at most eight)
/// frames3d keeps for its next large results; 0 gives them all back and keeps none. A
/// result made again into a kept buffer skips the operating system's zeroing of fresh pages
/// (about 2.5 times faster for results that only move memory). The default is 256 MiB, or
/// ``FRAMES3D_BUFFER_CACHE`` (bytes) when it is set. The results do not depend on it.
///
/// >>> import frames3d
/// >>> before = frames3d.get_buffer_cache()
/// >>> frames3d.set_buffer_cache(0)
/// >>> frames3d.get_buffer_cache()
/// 0
/// >>> frames3d.set_buffer_cache(before)
/// >>> frames3d.set_buffer_cache(-1)
/// Traceback (most recent call last):
/// ...
/// ValueError: the buffer cache's size must be at least 0 bytes, got -1
#[pyfunction]
pub fn set_buffer_cache(max_bytes: i64) -> PyResult<()> {
    let Ok(n) = usize::try_from(max_bytes) else {
        return Err(PyValueError::new_err(format!(
            "the buffer cache's size must be at least 0 bytes, got {max_bytes}"
        )));
    };
    LIMIT.store(n, Ordering::Relaxed);
    cache::trim(n);
    Ok(())
}

/// The most bytes of freed result buffers frames3d keeps (see ``set_buffer_cache``).
///
/// >>> import frames3d
/// >>> frames3d.get_buffer_cache() >= 0
/// True
#[pyfunction]
pub fn get_buffer_cache() -> usize {
    limit()
}

/// The bytes of freed buffers held now (for the tests).
#[pyfunction]
pub fn _buffer_cache_held() -> usize {
    cache::held()
}
