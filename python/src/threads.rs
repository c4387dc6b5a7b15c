//! How many threads a batch runs on: one per core by default
//! (`std::thread::available_parallelism`), or what `kanegen.set_threads(n)`
//! chose; never more than one per [`STATES_PER_THREAD`] states, so that a
//! small batch does not pay for starting threads.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The fewest states a thread of a batch gets: one state costs 0.1–2 µs, a
/// thread about 20 µs to start.
pub const STATES_PER_THREAD: usize = 2048;

/// The chosen number of threads; 0 while none is chosen (one per core).
static CHOSEN: AtomicUsize = AtomicUsize::new(0);

/// The threads batches may use: [`CHOSEN`], or one per core.
fn limit() -> usize {
    match CHOSEN.load(Ordering::Relaxed) {
        0 => std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get),
        n => n,
    }
}

/// The threads a batch of `b` states runs on (at least 1).
pub fn for_batch(b: usize) -> usize {
    limit().min(b / STATES_PER_THREAD).max(1)
}

/// Sets how many threads a batch may run on: `n` ≥ 1 (1 computes every
/// batch on the calling thread), or `None` for the default, one per core.
/// Each state is computed as its single call is, so the results do not
/// depend on it.
#[pyfunction]
#[pyo3(signature = (n))]
pub fn set_threads(n: Option<i64>) -> PyResult<()> {
    match n.map(usize::try_from) {
        None => CHOSEN.store(0, Ordering::Relaxed),
        Some(Ok(n)) if n >= 1 => CHOSEN.store(n, Ordering::Relaxed),
        Some(_) => {
            return Err(PyValueError::new_err(format!(
                "set_threads: n must be None or a whole number ≥ 1, got {}",
                n.unwrap_or_default()
            )))
        }
    }
    Ok(())
}

/// How many threads a large batch runs on: `set_threads`'s choice, or the
/// number of cores.
#[pyfunction]
pub fn threads() -> usize {
    limit()
}
