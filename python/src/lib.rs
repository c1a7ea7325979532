//! The Python package `frames3d`: the compiled module `frames3d._frames3d`, re-exported by
//! `frames3d/__init__.py`.

// Index loops read as the formulas they implement.
#![allow(clippy::needless_range_loop)]
// The GL calls take the GL arguments, one Python argument each.
#![allow(clippy::too_many_arguments)]

use pyo3::prelude::*;

// Large result buffers are kept for reuse (alloc.rs).
#[global_allocator]
static ALLOCATOR: alloc::Allocator = alloc::Allocator;

mod align;
mod alloc;
mod arrays;
mod axes;
mod batch;
mod davenport;
mod errors;
mod fastmath;
mod frame;
mod gl;
mod graph;
mod groups;
mod indexing;
mod kernels;
mod lanes;
mod mean;
mod qmath;
mod rigid;
mod rotation;
mod rotvec;
mod sink;
mod slerp;
mod spline;
mod threads;
mod transform;

#[pymodule]
fn _frames3d(m: &Bound<'_, PyModule>) -> PyResult<()> {
    alloc::init();
    errors::register(m)?;
    m.add_class::<rotation::Rotation>()?;
    m.add_class::<transform::Transform>()?;
    m.add_class::<slerp::Slerp>()?;
    m.add_class::<spline::RotationSpline>()?;
    m.add_class::<frame::Frame>()?;
    m.add_function(wrap_pyfunction!(frame::alignment_factors, m)?)?;
    gl::register(m)?;
    graph::register(m)?;
    m.add_function(wrap_pyfunction!(rotation::_rotation_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(threads::set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(threads::get_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(alloc::set_buffer_cache, m)?)?;
    m.add_function(wrap_pyfunction!(alloc::get_buffer_cache, m)?)?;
    m.add_function(wrap_pyfunction!(alloc::_buffer_cache_held, m)?)?;
    Ok(())
}
