//! How many threads a long compute-bound batch is split across: every CPU the process may
//! use, unless `FRAMES3D_NUM_THREADS` (read once) or `frames3d.set_num_threads` says
//! otherwise. Batches that only move memory stay on one thread (a second core adds little
//! bandwidth and takes its page faults in turn).

use std::sync::atomic::{AtomicUsize, Ordering};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The count; 0 until first asked for.
static THREADS: AtomicUsize = AtomicUsize::new(0);

/// Shorter batches stay on the calling thread: starting a thread (tens of µs) would not pay.
const PARALLEL_AT: usize = 100_000;

/// The number of threads a long batch uses.
pub fn count() -> usize {
    match THREADS.load(Ordering::Relaxed) {
        0 => {
            let from_env = std::env::var("FRAMES3D_NUM_THREADS").ok().and_then(|s| s.trim().parse().ok());
            let n = from_env
                .filter(|&n: &usize| n >= 1)
                .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
            THREADS.store(n, Ordering::Relaxed);
            n
        }
        n => n,
    }
}

/// The threads for a batch of `n` elements.
pub fn for_batch(n: usize) -> usize {
    if n < PARALLEL_AT { 1 } else { count() }
}

/// Sets how many threads a long compute-bound batch (100,000 elements or more: Euler
/// angles, matrices to quaternions, rotation vectors, slerp) is split across; 1 keeps every
/// call on the calling thread. The default is the number of CPUs available, or
/// ``FRAMES3D_NUM_THREADS`` when it is set. The results do not depend on it.
///
/// >>> import frames3d
/// >>> before = frames3d.get_num_threads()
/// >>> frames3d.set_num_threads(1)
/// >>> frames3d.get_num_threads()
/// 1
/// >>> frames3d.set_num_threads(before)
/// >>> frames3d.set_num_threads(0)
/// Traceback (most recent call last):
/// ...
/// ValueError: the number of threads must be at least 1, got 0
#[pyfunction]
pub fn set_num_threads(n: i64) -> PyResult<()> {
    if n < 1 {
        return Err(PyValueError::new_err(format!("the number of threads must be at least 1, got {n}")));
    }
    THREADS.store(usize::try_from(n).unwrap_or(usize::MAX).min(1024), Ordering::Relaxed);
    Ok(())
}

/// How many threads a long compute-bound batch is split across (see ``set_num_threads``).
///
/// >>> import frames3d
/// >>> frames3d.get_num_threads() >= 1
/// True
#[pyfunction]
pub fn get_num_threads() -> usize {
    count()
}
