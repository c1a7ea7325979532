//! `frames3d.RotationSpline`: rotations at known times joined with a continuous angular rate
//! and acceleration, as scipy's `RotationSpline`. On each interval the rotation is the first
//! one's followed by the rotation of a rotation vector `r(s)` cubic in the time `s` since
//! the interval began; the angular rates at the inner times are those that make the angular
//! acceleration continuous (a block-tridiagonal system, nonlinear in the rates, solved by
//! Newton's method where scipy iterates to a fixed point); the end rates are the first and
//! last intervals' mean rates, as scipy's.

use frames3d::{DMat3, DVec3};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::arrays::{Floats, to_numpy};
use crate::batch;
use crate::errors;
use crate::qmath::{self, Q};
use crate::rotation::{Rotation, maybe_detach};
use crate::rotvec;

/// The solver's tolerance (scipy's, on each round's change of the rates) and its limits: on
/// one Newton solve's rounds, on the stages of [`System::solve`] and on the steps of
/// [`System::continuation`]. scipy's fixed-point
/// iteration stops after 10 rounds, converged or not; for random rotations at random times it
/// needs a median of 19 (48 for nine in ten, and 4 % never converge: measured), and stopping
/// early leaves rates that are not the spline's, sometimes by orders of magnitude. Newton's
/// method takes 3 rounds for smooth trajectories and a median of 5 (at most 13 in 200) for
/// random rotations at random times, and solved all of 1,000 of those; a system it cannot
/// solve is refused.
const MAX_ITER: usize = 200;
const MAX_STAGES: usize = 200;
const MAX_STEPS: usize = 1000;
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
            let q: Vec<Q> = maybe_detach(py, ts.len(), || {
                ts.iter()
                    .map(|&t| {
                        let (i, s, c0, c1, c2) = at(t);
                        let r = ((c0 * s + c1) * s + c2) * s;
                        qmath::compose_unit(self.q[i], qmath::from_rotvec(r.to_array()))
                    })
                    .collect()
            });
            // Only far outside the times, where the cubic's rotation vector overflows.
            if !batch::all_finite(q.as_flattened()) {
                return Err(errors::FloatOverflowError::new_err(
                    "the rotation vectors at these times overflow",
                ));
            }
            return Ok(Rotation { q, shape, f32: false }.into_pyobject(py)?.into_any());
        }
        let out: Vec<f64> = maybe_detach(py, ts.len(), || {
            ts.iter()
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
                .collect()
        });
        if !batch::all_finite(&out) {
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
/// end, for three rotations or more: the rates at the inner times solve the continuity of the
/// angular acceleration (see [`System`]). Newton's method from the intervals' mean rates
/// finds them in a few rounds where the rotations are close; where it stalls (far-apart
/// rotations over very unequal intervals: the residual's norm has local minima that are not
/// roots), the quadratic term is brought in gradually from the linear system's solution, each
/// stage solved by Newton's method from the one before, and where a stage stalls at a fold
/// of that path, the path is followed by its arclength.
fn rates(dt: &[f64], rv: &[DVec3], mean: &[DVec3]) -> PyResult<(Vec<DVec3>, Vec<DVec3>)> {
    let n = rv.len();
    let system = System::new(dt, rv, mean)?;
    let x = system.solve(&mean[..n - 1]).ok_or_else(|| {
        PyValueError::new_err(
            "The angular rates at the inner times did not converge: the rotations turn too far between these times for a spline; give rotations at more times.",
        )
    })?;
    let mut starts = vec![mean[0]];
    starts.extend_from_slice(&x);
    let ends = (0..n).map(|k| system.to_dot[k] * if k < x.len() { x[k] } else { mean[n - 1] }).collect();
    Ok((starts, ends))
}

/// The continuity of the angular acceleration at the inner times, `T x + s·g(x) = b` for the
/// rates `x` (`s = 1`; smaller `s` for the stages of [`System::solve`]): `T` block-tridiagonal,
/// row `k` (inner time `k + 1`) `L_k x_{k-1} + d_k x_k + U_k x_{k+1}`, and `g_k` the term
/// quadratic in `ṙ`, of `x_k` alone, so the Jacobian `T + s·diag(∂g_k)` is block-tridiagonal
/// too.
struct System<'a> {
    rv: &'a [DVec3],
    to_dot: Vec<DMat3>,
    diag: Vec<f64>,
    lower: Vec<DMat3>,
    upper: Vec<DMat3>,
    b: Vec<DVec3>,
}

impl<'a> System<'a> {
    fn new(dt: &[f64], rv: &'a [DVec3], mean: &[DVec3]) -> PyResult<Self> {
        let n = rv.len();
        let m = n - 1;
        let to_dot: Vec<DMat3> = rv.iter().map(|&r| rotvec::rotvec_dot_matrix(r)).collect();
        let to_rate: Vec<DMat3> = rv.iter().map(|&r| rotvec::rate_matrix(r)).collect();
        let diag: Vec<f64> = (0..m).map(|k| 4.0 * (1.0 / dt[k] + 1.0 / dt[k + 1])).collect();
        let lower: Vec<DMat3> = (0..m).map(|k| to_rate[k] * (2.0 / dt[k])).collect();
        let upper: Vec<DMat3> = (0..m).map(|k| to_dot[k + 1] * (2.0 / dt[k + 1])).collect();
        let mut b: Vec<DVec3> =
            (0..m).map(|k| (rv[k] / (dt[k] * dt[k]) + rv[k + 1] / (dt[k + 1] * dt[k + 1])) * 6.0).collect();
        b[0] -= to_rate[0] * mean[0] * (2.0 / dt[0]);
        b[m - 1] -= to_dot[n - 1] * mean[n - 1] * (2.0 / dt[n - 1]);
        if !b.iter().all(finite) || !diag.iter().all(|d| d.is_finite()) {
            return Err(overflow());
        }
        Ok(System { rv, to_dot, diag, lower, upper, b })
    }

    /// The rates: Newton's method from `start`, else the stages `s → 1` from the linear
    /// system's solution, the stride halved where a stage fails and doubled where it succeeds,
    /// else the path of roots followed by its arclength ([`Self::continuation`]).
    fn solve(&self, start: &[DVec3]) -> Option<Vec<DVec3>> {
        if let Some(x) = self.newton(start.to_vec(), 1.0) {
            return Some(x);
        }
        let linear = self.newton(start.to_vec(), 0.0)?;
        let mut x = linear.clone();
        let (mut s, mut stride) = (0.0_f64, 0.125_f64);
        for _ in 0..MAX_STAGES {
            let next = (s + stride).min(1.0);
            match self.newton(x.clone(), next) {
                Some(y) if next == 1.0 => return Some(y),
                Some(y) => (x, s, stride) = (y, next, (2.0 * stride).min(0.5)),
                None if stride < 1e-6 => break,
                None => stride *= 0.5,
            }
        }
        self.continuation(linear)
    }

    /// The roots `(x, s)` of `T x + s·g(x) = b` from the linear system's root `(x₀, 0)` to
    /// `s = 1`, followed by pseudo-arclength continuation (Keller's): each step predicts along
    /// the path's tangent and corrects by Newton's method on the system and one more equation,
    /// that the correction be normal to the tangent. Where the path folds (`s` turns back, the
    /// Jacobian in `x` singular) the arclength still increases, so the steps pass the fold,
    /// where stages in `s` cannot. Rates are measured in units of the linear root's size.
    /// Once a step crosses `s = 1`, Newton's method at `s = 1` from the point between gives
    /// the rates, converged as [`Self::newton`]'s.
    fn continuation(&self, x0: Vec<DVec3>) -> Option<Vec<DVec3>> {
        let m = x0.len() as f64;
        let w2 = (x0.iter().map(|v| v.length_squared()).sum::<f64>() / m).max(1.0);
        let dot = |a: &[DVec3], b: &[DVec3]| a.iter().zip(b).map(|(u, v)| u.dot(*v)).sum::<f64>() / w2;
        // The tangent `(b, 1)/|(b, 1)|` with `J b = −g`, turned to continue `previous`.
        let tangent = |x: &[DVec3], s: f64, previous: Option<(&[DVec3], f64)>| {
            let b = solve_block_tridiagonal(
                &self.lower,
                &self.pivots(x, s),
                &self.upper,
                &negated(&self.quadratic(x)),
            );
            let norm = (dot(&b, &b) + 1.0).sqrt();
            if !b.iter().all(finite) || !norm.is_finite() {
                return None;
            }
            let sign = match previous {
                Some((px, ps)) if dot(&b, px) + ps < 0.0 => -1.0,
                _ => 1.0,
            };
            let k = sign / norm;
            Some((b.iter().map(|&v| v * k).collect::<Vec<_>>(), k))
        };
        let (mut x, mut s) = (x0, 0.0_f64);
        let (mut tx, mut ts) = tangent(&x, s, None)?;
        let mut h = 0.125_f64;
        for _ in 0..MAX_STEPS {
            let xp: Vec<DVec3> = x.iter().zip(&tx).map(|(&a, &d)| a + d * h).collect();
            let sp = s + h * ts;
            // A step is taken where the corrector converges and the path turns by less than
            // 37° over it (a longer step may land on another branch of roots).
            let taken = self.corrector(&xp, sp, &tx, ts, &dot).and_then(|(y, sigma, rounds)| {
                let (nx, ns) = tangent(&y, sigma, Some((&tx, ts)))?;
                (dot(&nx, &tx) + ns * ts >= 0.8).then_some((y, sigma, rounds, nx, ns))
            });
            match taken {
                Some((y, sigma, ..)) if sigma >= 1.0 => {
                    let f = (1.0 - s) / (sigma - s);
                    let between = x.iter().zip(&y).map(|(&a, &b)| a + (b - a) * f).collect();
                    if let Some(root) = self.newton(between, 1.0) {
                        return Some(root);
                    }
                    // Too far from the root for Newton's method: a shorter step, nearer `s = 1`.
                    h *= 0.5;
                }
                // Back past the linear system's one root: not a path to `s = 1`.
                Some((_, sigma, ..)) if sigma < -0.5 => return None,
                Some((y, sigma, rounds, nx, ns)) => {
                    (x, s, tx, ts) = (y, sigma, nx, ns);
                    if rounds <= 3 {
                        h = (2.0 * h).min(64.0);
                    }
                }
                None => h *= 0.5,
            }
            if h < 1e-9 {
                return None;
            }
        }
        None
    }

    /// Newton's method on `F(y, σ) = 0` and `⟨t, (y, σ) − (yₚ, σₚ)⟩ = 0` from the predicted
    /// point, the tangent `t = (tx, ts)`: each round two solves with the Jacobian in `y` (for
    /// `−F` and for `−g`) and the bordered system's last unknown from the second equation.
    fn corrector(
        &self,
        xp: &[DVec3],
        sp: f64,
        tx: &[DVec3],
        ts: f64,
        dot: &dyn Fn(&[DVec3], &[DVec3]) -> f64,
    ) -> Option<(Vec<DVec3>, f64, usize)> {
        let (mut y, mut sigma) = (xp.to_vec(), sp);
        for round in 1..=12 {
            let pivots = self.pivots(&y, sigma);
            let g = self.quadratic(&y);
            let f = self.residual_with(&y, sigma, |k| g[k]);
            let a = solve_block_tridiagonal(&self.lower, &pivots, &self.upper, &negated(&f));
            let b = solve_block_tridiagonal(&self.lower, &pivots, &self.upper, &negated(&g));
            let offset: Vec<DVec3> = y.iter().zip(xp).map(|(&u, &v)| u - v).collect();
            let normal = dot(tx, &offset) + ts * (sigma - sp);
            let ds = (-normal - dot(tx, &a)) / (dot(tx, &b) + ts);
            if !ds.is_finite() || !a.iter().chain(&b).all(finite) {
                return None;
            }
            let step: Vec<DVec3> = a.iter().zip(&b).map(|(&u, &v)| u + v * ds).collect();
            let small = ds.abs() < TOL && within_tolerance(&step, &y);
            y.iter_mut().zip(&step).for_each(|(u, &d)| *u += d);
            sigma += ds;
            if small {
                return Some((y, sigma, round));
            }
        }
        None
    }

    /// The quadratic term `g(x)`, each row's `g_k(x_k)`.
    fn quadratic(&self, x: &[DVec3]) -> Vec<DVec3> {
        (0..x.len()).map(|k| self.quadratic_row(x, k)).collect()
    }

    fn quadratic_row(&self, x: &[DVec3], k: usize) -> DVec3 {
        rotvec::acceleration_term(self.rv[k], self.to_dot[k] * x[k])
    }

    /// The Jacobian's diagonal blocks at `(x, s)`: `d_k + s·∂g_k`.
    fn pivots(&self, x: &[DVec3], s: f64) -> Vec<DMat3> {
        (0..x.len())
            .map(|k| {
                if s == 0.0 {
                    // The linear stage: no quadratic term to differentiate.
                    return DMat3::IDENTITY * self.diag[k];
                }
                let g = rotvec::acceleration_term_jacobian(self.rv[k], self.to_dot[k] * x[k]);
                DMat3::IDENTITY * self.diag[k] + g * self.to_dot[k] * s
            })
            .collect()
    }

    /// `T x + s·g(x) − b`.
    fn residual(&self, x: &[DVec3], s: f64) -> Vec<DVec3> {
        self.residual_with(x, s, |k| self.quadratic_row(x, k))
    }

    /// [`Self::residual`] with `g`'s rows from `g(k)` (the corrector has them already).
    fn residual_with(&self, x: &[DVec3], s: f64, g: impl Fn(usize) -> DVec3) -> Vec<DVec3> {
        let m = x.len();
        (0..m)
            .map(|k| {
                let mut r = x[k] * self.diag[k] - self.b[k];
                if s != 0.0 {
                    r += g(k) * s;
                }
                if k > 0 {
                    r += self.lower[k] * x[k - 1];
                }
                if k + 1 < m {
                    r += self.upper[k] * x[k + 1];
                }
                r
            })
            .collect()
    }

    /// Newton's method for `T x + s·g(x) = b` from `x`, each step halved until `|F|²`
    /// shrinks (Armijo's test); converged when a full step moves every rate by less than
    /// scipy's tolerance (`TOL·(1 + |x|)`), `None` if it stalls first.
    fn newton(&self, mut x: Vec<DVec3>, s: f64) -> Option<Vec<DVec3>> {
        let size = |f: &[DVec3]| f.iter().map(|v| v.length_squared()).sum::<f64>();
        let mut f = self.residual(&x, s);
        for _ in 0..MAX_ITER {
            let pivots = self.pivots(&x, s);
            let step = solve_block_tridiagonal(&self.lower, &pivots, &self.upper, &negated(&f));
            if !step.iter().all(finite) {
                return None;
            }
            let small = within_tolerance(&step, &x);
            let f0 = size(&f);
            let mut lambda = 1.0;
            loop {
                let next: Vec<DVec3> = x.iter().zip(&step).map(|(&a, &d)| a + d * lambda).collect();
                let g = self.residual(&next, s);
                if size(&g) <= (1.0 - 1e-4 * lambda) * f0 {
                    (x, f) = (next, g);
                    break;
                }
                if small {
                    // At the root to rounding: the residual cannot shrink further.
                    return Some(x);
                }
                lambda *= 0.5;
                if lambda < 1e-10 {
                    return None;
                }
            }
            if small && lambda == 1.0 {
                return Some(x);
            }
        }
        None
    }
}

/// Whether `step` moves every rate of `x` by less than scipy's tolerance, `TOL·(1 + |x|)`.
fn within_tolerance(step: &[DVec3], x: &[DVec3]) -> bool {
    step.iter().zip(x).all(|(d, a)| {
        let (d, a) = (d.to_array(), a.to_array());
        (0..3).all(|i| d[i].abs() < TOL * (1.0 + a[i].abs()))
    })
}

/// `−v`, each vector negated (the right-hand sides of Newton's steps).
fn negated(v: &[DVec3]) -> Vec<DVec3> {
    v.iter().map(|&u| -u).collect()
}

/// The solution of the block-tridiagonal system `L_k x_{k-1} + d_k x_k + U_k x_{k+1} = b_k`
/// (`L_0` and `U_{m-1}` unused) by block elimination, without pivoting between blocks: `T`
/// alone is block diagonally dominant (the blocks are normal matrices, `L_k` of norm at most
/// `2/Δt_k` and `U_k` at most `π/Δt_{k+1}`, against `d_k = 4/Δt_k + 4/Δt_{k+1}`), and where
/// the quadratic term's Jacobian makes a pivot block singular the unknowns come out NaN,
/// which [`System::newton`] takes for a step that failed.
fn solve_block_tridiagonal(lower: &[DMat3], diag: &[DMat3], upper: &[DMat3], b: &[DVec3]) -> Vec<DVec3> {
    let m = b.len();
    let mut c: Vec<DMat3> = Vec::with_capacity(m);
    let mut y: Vec<DVec3> = Vec::with_capacity(m);
    for k in 0..m {
        let (pivot, rhs) = if k == 0 {
            (diag[0], b[0])
        } else {
            (diag[k] - lower[k] * c[k - 1], b[k] - lower[k] * y[k - 1])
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
