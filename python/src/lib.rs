//! The Python package `frames3d`: the compiled module `frames3d._frames3d`, re-exported by
//! `frames3d/__init__.py`.

// Index loops read as the formulas they implement.
#![allow(clippy::needless_range_loop)]

use pyo3::prelude::*;

mod align;
mod arrays;
mod errors;
mod qmath;
mod rotation;

#[pymodule]
fn _frames3d(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<rotation::Rotation>()?;
    m.add_function(wrap_pyfunction!(rotation::_rotation_from_state, m)?)?;
    Ok(())
}
