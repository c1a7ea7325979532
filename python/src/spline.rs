//! `frames3d.RotationSpline`: rotations at known times joined with a continuous angular rate
//! and acceleration, as scipy's `RotationSpline`. On each interval the rotation is the first
//! one's followed by the rotation of a rotation vector `r(s)` cubic in the time `s` since
//! the interval began; the angular rates at the inner times are those that make the angular
//! acceleration continuous (a block-tridiagonal system, nonlinear in the rates, solved by
//! scipy's fixed-point iteration); the end rates are the first and last intervals' mean
//! rates, as scipy's.

use frames3d::{DMat3, DVec3};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::arrays::{Floats, to_numpy};
use crate::errors;
use crate::qmath::{self, Q};
use crate::rotation::Rotation;
use crate::rotvec;

/// The fixed-point iteration's tolerance (scipy's) and its limit on rounds. scipy stops after
/// 10 rounds, converged or not; for rotations far apart the iteration needs more (for random
/// rotations at random times: a median of 19 rounds, 48 for nine in ten, measured), and
/// stopping early leaves rates that are not the spline's, sometimes by orders of magnitude.
/// Here it goes on until it converges, and a batch that has not after `MAX_ITER` rounds is
/// refused.
const MAX_ITER: usize = 200;
const TOL: f64 = 1e-9;

/// Interpolates rotations with a continuous angular rate and angular acceleration: between
/// two known times the rotation vector from the earlier rotation is a cubic in time, like a
/// cubic spline's values.
///
/// A steady turn is kept steady:
///
/// >>> from frames3d import Rotation, RotationSpline
/// >>> s = RotationSpline([0, 1, 2], Rotation.from_euler("z", [[0], [90], [180]], degrees=True))
/// >>> s([0.5, 1.5]).as_euler("xyz", degrees=True)[:, 2].round(9)
/// array([ 45., 135.])
/// >>> s(1.5, 1).round(6), s(1.5, 2).round(12)  # angular rate (rad/s), acceleration (rad/s²)
/// (array([0.      , 0.      , 1.570796]), array([0., 0., 0.]))
#[pyclass(module = "frames3d", frozen)]
pub struct RotationSpline {
    times: Vec<f64>,
    q: Vec<Q>,
    /// Each interval's cubic `r(s) = ((c₀ s + c₁) s + c₂) s`.
    coeff: Vec<[DVec3; 3]>,
}

#[pymethods]
impl RotationSpline {
    /// ``times``: 1-D, strictly increasing, at least two; ``rotations``: a 1-D ``Rotation``,
    /// one per time.
    ///
    /// >>> from frames3d import Rotation, RotationSpline
    /// >>> RotationSpline([0, 0], Rotation.identity(2))
    /// Traceback (most recent call last):
    /// ...
    /// ValueError: Values in `times` must be in a strictly increasing order.
    #[new]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        rotations: &Bound<'_, PyAny>,
    ) -> PyResult<RotationSpline> {
        let rotations = rotations
            .cast::<Rotation>()
            .map_err(|_| PyTypeError::new_err("`rotations` must be a `Rotation` instance."))?
            .try_borrow()?;
        if rotations.shape.is_empty() {
            return Err(PyValueError::new_err("`rotations` must be a sequence of rotations."));
        }
        if rotations.shape.len() > 1 {
            return Err(PyValueError::new_err(
                "Rotations with more than 1 leading dimension are not supported.",
            ));
        }
        if rotations.q.len() == 1 {
            return Err(PyValueError::new_err("`rotations` must contain at least 2 rotations."));
        }
        let f = Floats::new(times, "times")?;
        if f.shape().len() != 1 {
            return Err(PyValueError::new_err("`times` must be 1-dimensional."));
        }
        let times = f.finite_f64s("times")?.into_owned();
        if times.len() != rotations.q.len() {
            return Err(PyValueError::new_err(format!(
                "Expected number of rotations to be equal to number of timestamps given, got {} rotations and {} timestamps.",
                rotations.q.len(),
                times.len()
            )));
        }
        if times.windows(2).any(|w| w[1] <= w[0]) {
            return Err(PyValueError::new_err("Values in `times` must be in a strictly increasing order."));
        }
        let q = rotations.q.clone();
        let coeff = py.detach(|| coefficients(&times, &q))?;
        Ok(RotationSpline { times, q, coeff })
    }

    /// The rotations at ``times`` (a number or a 1-D array; outside the known times the end
    /// intervals' cubics continue), or with ``order=1`` their angular rates and with
    /// ``order=2`` their angular accelerations, in radians per second (per second), shape
    /// (3,) or (N, 3).
    ///
    /// >>> from frames3d import Rotation, RotationSpline
    /// >>> s = RotationSpline([0, 2], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.0]]))
    /// >>> s(1).as_rotvec().round(12), s(1, 2)
    /// (array([0. , 0. , 0.5]), array([0., 0., 0.]))
    #[pyo3(signature = (times, order = 0))]
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        times: &Bound<'py, PyAny>,
        order: i64,
    ) -> PyResult<Bound<'py, PyAny>> {
        if !(0..=2).contains(&order) {
            return Err(PyValueError::new_err("`order` must be 0, 1 or 2."));
        }
        let f = Floats::new(times, "times")?;
        if f.shape().len() > 1 {
            return Err(PyValueError::new_err("`times` must be at most 1-dimensional."));
        }
        let shape = f.shape().to_vec();
        let ts = f.finite_f64s("times")?;
        let at = |t: f64| {
            // scipy's interval: the last whose start is at or before t, the end ones extended.
            let i = self.times.partition_point(|&k| k <= t).clamp(1, self.times.len() - 1) - 1;
            let [c0, c1, c2] = self.coeff[i];
            (i, t - self.times[i], c0, c1, c2)
        };
        if order == 0 {
            let q = ts
                .iter()
                .map(|&t| {
                    let (i, s, c0, c1, c2) = at(t);
                    let r = ((c0 * s + c1) * s + c2) * s;
                    qmath::compose_unit(self.q[i], qmath::from_rotvec(r.to_array()))
                })
                .collect();
            return Ok(Rotation { q, shape, f32: false }.into_pyobject(py)?.into_any());
        }
        let out: Vec<f64> = ts
            .iter()
            .flat_map(|&t| {
                let (_, s, c0, c1, c2) = at(t);
                let r = ((c0 * s + c1) * s + c2) * s;
                let rd = (c0 * (3.0 * s) + c1 * 2.0) * s + c2;
                let v = if order == 1 {
                    rotvec::rate(r, rd)
                } else {
                    let rdd = c0 * (6.0 * s) + c1 * 2.0;
                    rotvec::rate(r, rdd) + rotvec::acceleration_term(r, rd)
                };
                v.to_array()
            })
            .collect();
        if !out.iter().all(|x| x.is_finite()) {
            return Err(errors::FloatOverflowError::new_err(
                "the angular rates or accelerations at these times overflow",
            ));
        }
        let mut out_shape = shape;
        out_shape.push(3);
        to_numpy(py, out, &out_shape)
    }

    /// The times given, as a float64 array.
    ///
    /// >>> from frames3d import Rotation, RotationSpline
    /// >>> RotationSpline([0, 2], Rotation.identity(2)).times
    /// array([0., 2.])
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        numpy::PyArray1::from_slice(py, &self.times)
    }

    /// The rotations given, one per time.
    ///
    /// >>> from frames3d import Rotation, RotationSpline
    /// >>> len(RotationSpline([0, 2], Rotation.identity(2)).rotations)
    /// 2
    #[getter]
    fn rotations(&self) -> Rotation {
        Rotation { q: self.q.clone(), shape: vec![self.q.len()], f32: false }
    }
}

/// Each interval's cubic: `r(0) = 0`, `r'(0)` the rate at its start, `r(Δt)` the rotation
/// vector to the next rotation and `r'(Δt)` its derivative there.
fn coefficients(times: &[f64], q: &[Q]) -> PyResult<Vec<[DVec3; 3]>> {
    let dt: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let rv: Vec<DVec3> = q
        .windows(2)
        .map(|w| DVec3::from_array(qmath::to_rotvec(qmath::compose_unit(qmath::inverse(w[0]), w[1]))))
        .collect();
    let mean: Vec<DVec3> = rv.iter().zip(&dt).map(|(&r, &d)| r / d).collect();
    let (rates, ends) = if q.len() == 2 { (mean.clone(), mean) } else { rates(&dt, &rv, &mean)? };
    let coeff: Vec<[DVec3; 3]> = (0..dt.len())
        .map(|i| {
            let (d, r, w, e) = (dt[i], rv[i], rates[i], ends[i]);
            [(r * -2.0 + (w + e) * d) / (d * d * d), (r * 3.0 - w * (2.0 * d) - e * d) / (d * d), w]
        })
        .collect();
    if !coeff.iter().flatten().all(finite) {
        return Err(overflow());
    }
    Ok(coeff)
}

fn finite(v: &DVec3) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

fn overflow() -> PyErr {
    errors::FloatOverflowError::new_err(
        "the spline's coefficients overflow: the times are too close together for these rotations",
    )
}

/// The angular rate at each interval's start and the derivative of its rotation vector at its
/// end, for three rotations or more: the rates at the inner times solve, by fixed-point
/// iteration, the continuity of the angular acceleration (linear in the rates but for its
/// term quadratic in `ṙ`, which each round takes from the last).
fn rates(dt: &[f64], rv: &[DVec3], mean: &[DVec3]) -> PyResult<(Vec<DVec3>, Vec<DVec3>)> {
    let n = rv.len();
    let m = n - 1; // the inner times
    let to_dot: Vec<DMat3> = rv.iter().map(|&r| rotvec::rotvec_dot_matrix(r)).collect();
    let to_rate: Vec<DMat3> = rv.iter().map(|&r| rotvec::rate_matrix(r)).collect();
    let (first, last) = (mean[0], mean[n - 1]);
    // Row k (inner time k + 1): L_k x_{k-1} + d_k x_k + U_k x_{k+1} = b_k.
    let diag: Vec<f64> = (0..m).map(|k| 4.0 * (1.0 / dt[k] + 1.0 / dt[k + 1])).collect();
    let lower: Vec<DMat3> = (0..m).map(|k| to_rate[k] * (2.0 / dt[k])).collect();
    let upper: Vec<DMat3> = (0..m).map(|k| to_dot[k + 1] * (2.0 / dt[k + 1])).collect();
    let mut b0: Vec<DVec3> =
        (0..m).map(|k| (rv[k] / (dt[k] * dt[k]) + rv[k + 1] / (dt[k + 1] * dt[k + 1])) * 6.0).collect();
    b0[0] -= to_rate[0] * first * (2.0 / dt[0]);
    b0[m - 1] -= to_dot[n - 1] * last * (2.0 / dt[n - 1]);
    if !b0.iter().all(finite) || !diag.iter().all(|d| d.is_finite()) {
        return Err(overflow());
    }
    let mut x: Vec<DVec3> = mean[..m].to_vec();
    let mut settled = false;
    for _ in 0..MAX_ITER {
        let b: Vec<DVec3> =
            (0..m).map(|k| b0[k] - rotvec::acceleration_term(rv[k], to_dot[k] * x[k])).collect();
        let new = solve_block_tridiagonal(&lower, &diag, &upper, &b);
        settled = new.iter().zip(&x).all(|(a, b)| {
            let (a, b) = (a.to_array(), b.to_array());
            (0..3).all(|i| (a[i] - b[i]).abs() < TOL * (1.0 + a[i].abs()))
        });
        x = new;
        // A diverging iteration stops at the first non-finite rate: not converged.
        if settled || !x.iter().all(finite) {
            break;
        }
    }
    if !settled {
        return Err(PyValueError::new_err(format!(
            "The angular rates at the inner times did not converge in {MAX_ITER} rounds: the rotations turn too far between these times for a spline; give rotations at more times."
        )));
    }
    let mut starts = vec![first];
    starts.extend_from_slice(&x);
    let ends = (0..n).map(|k| to_dot[k] * if k < m { x[k] } else { last }).collect();
    Ok((starts, ends))
}

/// The solution of the block-tridiagonal system `L_k x_{k-1} + d_k x_k + U_k x_{k+1} = b_k`
/// (`L_0` and `U_{m-1}` unused) by block elimination. For rotation vectors of angle at most π
/// the system is block diagonally dominant (the blocks are normal matrices, `L_k` of norm at
/// most `2/Δt_k` and `U_k` at most `π/Δt_{k+1}`, against `d_k = 4/Δt_k + 4/Δt_{k+1}`), so
/// no pivoting between blocks is needed; a singular pivot block (never, then) leaves NaN
/// unknowns, which the caller takes for an iteration that did not converge.
fn solve_block_tridiagonal(lower: &[DMat3], diag: &[f64], upper: &[DMat3], b: &[DVec3]) -> Vec<DVec3> {
    let m = b.len();
    let mut c: Vec<DMat3> = Vec::with_capacity(m);
    let mut y: Vec<DVec3> = Vec::with_capacity(m);
    for k in 0..m {
        let (pivot, rhs) = if k == 0 {
            (DMat3::IDENTITY * diag[0], b[0])
        } else {
            (DMat3::IDENTITY * diag[k] - lower[k] * c[k - 1], b[k] - lower[k] * y[k - 1])
        };
        let inv = pivot.try_inverse().unwrap_or(DMat3::IDENTITY * f64::NAN);
        c.push(inv * upper[k]);
        y.push(inv * rhs);
    }
    for k in (0..m - 1).rev() {
        y[k] = y[k] - c[k] * y[k + 1];
    }
    y
}
