//! `frames3d.Slerp`: spherical linear interpolation of rotations at known times, as scipy's
//! `Slerp`.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::arrays::Floats;
use crate::batch;
use crate::qmath;
use crate::rotation::{Rotation, maybe_detach};

/// Interpolates between rotations given at increasing times: between two neighbours the
/// rotation turns at a constant rate about a fixed axis (the shorter way).
///
/// >>> from frames3d import Rotation, Slerp
/// >>> s = Slerp([0, 1, 3], Rotation.from_euler("z", [0, 90, 90], degrees=True))
/// >>> s([0.5, 2]).as_euler("xyz", degrees=True)[:, 2].round(9)
/// array([45., 90.])
#[pyclass(module = "frames3d", frozen)]
pub struct Slerp {
    times: Vec<f64>,
    q: Vec<qmath::Q>,
}

/// How far `t` is from `a` towards `b` (`a < b`), also where `b − a` overflows (times more
/// than the largest float apart): then the same of the halves.
fn fraction(t: f64, a: f64, b: f64) -> f64 {
    let d = b - a;
    if d.is_finite() { (t - a) / d } else { (0.5 * t - 0.5 * a) / (0.5 * b - 0.5 * a) }
}

#[pymethods]
impl Slerp {
    /// ``times``: 1-D, strictly increasing; ``rotations``: as many, one per time.
    ///
    /// >>> from frames3d import Rotation, Slerp
    /// >>> Slerp([0, 0], Rotation.identity(2))
    /// Traceback (most recent call last):
    /// ...
    /// ValueError: Times must be in strictly increasing order.
    #[new]
    fn new(times: &Bound<'_, PyAny>, rotations: &Bound<'_, PyAny>) -> PyResult<Slerp> {
        let rotations = rotations
            .cast::<Rotation>()
            .map_err(|_| PyTypeError::new_err("`rotations` must be a `Rotation` instance."))?
            .try_borrow()?;
        if rotations.shape.len() > 1 {
            return Err(PyValueError::new_err(
                "Rotations with more than 1 leading dimension are not supported.",
            ));
        }
        let f = Floats::new(times, "times")?;
        if f.shape().len() != 1 {
            return Err(PyValueError::new_err("Expected times to be specified in a 1 dimensional array"));
        }
        let times = f.f64s().into_owned();
        if rotations.shape.len() != 1 || rotations.q.len() < 2 {
            return Err(PyValueError::new_err("`rotations` must be a sequence of at least 2 rotations"));
        }
        if times.len() != rotations.q.len() {
            return Err(PyValueError::new_err(format!(
                "Expected number of rotations to be equal to number of timestamps given, got {} rotations and {} timestamps.",
                rotations.q.len(),
                times.len()
            )));
        }
        if !times.iter().all(|t| t.is_finite()) {
            return Err(crate::errors::NonFiniteError::new_err("Found non-finite values in `times`."));
        }
        if times.windows(2).any(|w| w[1] <= w[0]) {
            return Err(PyValueError::new_err("Times must be in strictly increasing order."));
        }
        Ok(Slerp { times, q: rotations.q.clone() })
    }

    /// The rotations at ``times`` (a number or an array), each within the given range.
    ///
    /// >>> from frames3d import Rotation, Slerp
    /// >>> Slerp([0, 1], Rotation.identity(2))(0.5).single
    /// True
    fn __call__(&self, py: Python<'_>, times: &Bound<'_, PyAny>) -> PyResult<Rotation> {
        let f = Floats::new(times, "times")?;
        let shape = f.shape().to_vec();
        let ts = f.f64s();
        let (first, last) = (self.times[0], self.times[self.times.len() - 1]);
        if ts.iter().any(|&t| !(first..=last).contains(&t)) {
            return Err(PyValueError::new_err(format!(
                "Interpolation times must be within the range [{first}, {last}], both inclusive."
            )));
        }
        let (known, q) = (&self.times, &self.q);
        let out = maybe_detach(py, ts.len(), || {
            // Each time's two neighbours and its place between them.
            batch::slerp(ts.len(), |k| {
                let t = ts[k];
                // The interval [known[i], known[i + 1]] holding t.
                let i = known.partition_point(|&k| k <= t).clamp(1, known.len() - 1) - 1;
                (q[i], q[i + 1], fraction(t, known[i], known[i + 1]))
            })
        });
        Ok(Rotation { q: out, shape, f32: false })
    }

    /// The times given, as a float64 array.
    ///
    /// >>> Slerp([0, 2], Rotation.identity(2)).times
    /// array([0., 2.])
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        numpy::PyArray1::from_slice(py, &self.times)
    }

    /// The rotations given, one per time.
    ///
    /// >>> len(Slerp([0, 2], Rotation.identity(2)).rotations)
    /// 2
    #[getter]
    fn rotations(&self) -> Rotation {
        Rotation { q: self.q.clone(), shape: vec![self.q.len()], f32: false }
    }
}
