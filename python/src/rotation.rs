//! `frames3d.Rotation`: a batch of rotations of any shape, with scipy's names and
//! conventions (quaternions scalar last unless `scalar_first=True`, Euler sequences upper case
//! intrinsic and lower case extrinsic, `apply` broadcasting).

use frames3d::{Affine3A, DAffine3, DVec3, Vec3};
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{IntoPyDict, PyList, PyTuple};

use crate::arrays::{
    Floats, Index, batch_shape, broadcast_shapes, concatenated_shape, exponent, num_or_shape, shape_text,
    to_numpy, to_numpy_as,
};
use crate::axes::with_fixed_axes;
use crate::batch;
use crate::errors;
use crate::kernels;
use crate::qmath::{self, Q, Sequence};

/// Batches this long or longer are computed with the GIL released.
pub const DETACH_AT: usize = 4096;

/// Runs `f` with the GIL released when the batch is long enough to be worth it.
pub fn maybe_detach<T: Send, F: FnOnce() -> T + Send>(py: Python<'_>, n: usize, f: F) -> T {
    if n >= DETACH_AT { py.detach(f) } else { f() }
}

/// A rotation or a batch of rotations (any shape), stored as unit quaternions.
///
/// Construct one with a ``from_*`` method; ``Rotation(quat)`` is ``Rotation.from_quat(quat)``.
///
/// >>> import numpy as np
/// >>> from frames3d import Rotation
/// >>> r = Rotation.from_euler("z", 90, degrees=True)
/// >>> np.round(r.apply([1.0, 0.0, 0.0]), 12)
/// array([0., 1., 0.])
/// >>> len(Rotation.from_rotvec(np.zeros((5, 3))))
/// 5
#[pyclass(module = "frames3d", sequence)]
#[derive(Clone)]
pub struct Rotation {
    pub q: Vec<Q>,
    pub shape: Vec<usize>,
    /// Built from float32 input: the `as_*` arrays are float32 too.
    pub f32: bool,
}

impl Rotation {
    pub fn one(q: Q) -> Rotation {
        Rotation { q: vec![q], shape: Vec::new(), f32: false }
    }

    fn same_shape(&self, q: Vec<Q>) -> Rotation {
        Rotation { q, shape: self.shape.clone(), f32: self.f32 }
    }

    fn out_shape(&self, tail: &[usize]) -> Vec<usize> {
        let mut s = self.shape.clone();
        s.extend_from_slice(tail);
        s
    }

    /// Quaternions from a `(..., 4)` array, normalised.
    fn from_quat_array(quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Rotation> {
        let f = Floats::new(quat, "quat")?;
        let shape = batch_shape(f.shape(), &[4], "quat")?.to_vec();
        let data = f.f64s();
        let (chunks, _) = data.as_chunks::<4>();
        let py = quat.py();
        let q = maybe_detach(py, chunks.len(), || {
            // Zero, non-finite, or beyond the four lanes' range: the scalar checks.
            let special = |i, c: [f64; 4], q: &mut Q| {
                let c = if scalar_first { [c[1], c[2], c[3], c[0]] } else { c };
                if !c.iter().all(|x| x.is_finite()) {
                    return Err((i, true));
                }
                *q = qmath::normalize(c).ok_or((i, false))?;
                Ok(())
            };
            batch::lanes(chunks, &kernels::Normalize { scalar_first }, special)
        });
        match q {
            Ok(q) => Ok(Rotation { q, shape, f32: f.is_f32() }),
            Err((i, true)) => {
                Err(errors::NonFiniteError::new_err(format!("Found non-finite values in `quat` {i}.")))
            }
            Err((i, false)) => {
                Err(errors::NotRotationError::new_err(format!("Found zero norm quaternions in `quat` {i}.")))
            }
        }
    }

    /// `self[i]` composed with `other[j]` over the broadcast of the two shapes.
    fn pairwise(
        &self,
        other: &Rotation,
        what: &str,
        f: impl Fn(Q, Q) -> Q + Sync,
    ) -> PyResult<(Vec<Q>, Vec<usize>)> {
        let shape = broadcast_shapes(&self.shape, &other.shape, what)?;
        let total: usize = shape.iter().product();
        let (ia, ib) = (Index::new(&self.shape, &shape), Index::new(&other.shape, &shape));
        Ok((batch::map2(&self.q, &ia, &other.q, &ib, total, f), shape))
    }
}

/// scipy's warning when angles were set by its gimbal-lock rule.
fn gimbal_warning(py: Python<'_>, warn: bool) -> PyResult<()> {
    if warn {
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            c"Gimbal lock detected. Setting third angle to zero since it is not possible to uniquely determine all angles.",
            1,
        )?;
    }
    Ok(())
}

fn degrees_to_radians(x: f64, degrees: bool) -> f64 {
    if degrees { x.to_radians() } else { x }
}

/// The `Rotation` or the list of them given to `concatenate` (borrowed, not copied).

#[pymethods]
impl Rotation {
    /// ``Rotation(quat, scalar_first=False)`` is ``Rotation.from_quat(quat, scalar_first=...)``.
    ///
    /// >>> Rotation([0, 0, 0, 2]).as_quat()
    /// array([0., 0., 0., 1.])
    #[new]
    #[pyo3(signature = (quat, *, scalar_first = false))]
    fn py_new(quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Rotation> {
        Rotation::from_quat_array(quat, scalar_first)
    }

    /// From quaternions, shape (4,) or (..., 4): ``[x, y, z, w]``, or ``[w, x, y, z]`` with
    /// ``scalar_first=True``. They are normalised; a zero quaternion raises
    /// ``NotRotationError`` (a ``ValueError``), as scipy raises ``ValueError``.
    ///
    /// >>> Rotation.from_quat([0, 0, 1, 1]).as_quat().round(6)
    /// array([0.      , 0.      , 0.707107, 0.707107])
    /// >>> Rotation.from_quat([1, 0, 0, 0], scalar_first=True).magnitude()
    /// 0.0
    #[staticmethod]
    #[pyo3(signature = (quat, *, scalar_first = false))]
    fn from_quat(quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Rotation> {
        Rotation::from_quat_array(quat, scalar_first)
    }

    /// From rotation matrices, shape (3, 3) or (..., 3, 3). A matrix with a non-positive
    /// determinant raises ``NotRotationError``; one that is not orthogonal (to scipy's
    /// tolerance) is replaced by the nearest rotation, as scipy does. ``assume_valid=True``
    /// skips those checks for matrices known to be rotations.
    ///
    /// >>> Rotation.from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]).as_rotvec().round(6)
    /// array([0.      , 0.      , 1.570796])
    #[staticmethod]
    #[pyo3(signature = (matrix, *, assume_valid = false))]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>, assume_valid: bool) -> PyResult<Rotation> {
        let f = Floats::new(matrix, "matrix")?;
        let shape = batch_shape(f.shape(), &[3, 3], "matrix")?.to_vec();
        let data = f.f64s();
        let (matrices, _) = data.as_chunks::<9>();
        let result = maybe_detach(py, matrices.len(), || {
            // The quick path four at a time; matrices it cannot take go the scalar way.
            batch::lanes(matrices, &kernels::FromMatrix { assume_valid }, |i, m, q| {
                let m = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
                *q = if assume_valid {
                    // Unchecked, but never NaN: non-finite input is still refused.
                    let q = qmath::from_rotation_rows(m);
                    if !m.iter().flatten().all(|x| x.is_finite()) {
                        Err(frames3d::Error::NonFinite)
                    } else if q.iter().all(|x| x.is_finite()) {
                        Ok(q)
                    } else {
                        Err(frames3d::Error::Overflow)
                    }
                } else {
                    qmath::from_rows(m)
                }
                .map_err(|e| (i, e))?;
                Ok(())
            })
        });
        match result {
            Ok(q) => Ok(Rotation { q, shape, f32: f.is_f32() }),
            Err((i, frames3d::Error::NotRotation)) => Err(errors::not_rotation_matrix(i)),
            Err((i, e)) => Err(errors::library(e, &format!("rotation matrix {i}"))),
        }
    }

    /// From rotation vectors (axis × angle), shape (3,) or (..., 3), in radians or, with
    /// ``degrees=True``, degrees.
    ///
    /// >>> Rotation.from_rotvec([0, 0, 90], degrees=True).as_euler("xyz", degrees=True).round(9)
    /// array([ 0.,  0., 90.])
    #[staticmethod]
    #[pyo3(signature = (rotvec, degrees = false))]
    fn from_rotvec(py: Python<'_>, rotvec: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Rotation> {
        let f = Floats::new(rotvec, "rot_vec")?;
        let shape = batch_shape(f.shape(), &[3], "rot_vec")?.to_vec();
        let data = f.finite_f64s("rot_vec")?;
        let (chunks, _) = data.as_chunks::<3>();
        let q = maybe_detach(py, chunks.len(), || {
            let slow = |_, v: [f64; 3], q: &mut Q| {
                *q = qmath::from_rotvec(v.map(|x| degrees_to_radians(x, degrees)));
                Ok::<(), std::convert::Infallible>(())
            };
            batch::lanes(chunks, &kernels::FromRotvec { degrees }, slow).unwrap_or_default()
        });
        Ok(Rotation { q, shape, f32: f.is_f32() })
    }

    /// From Euler angles. ``seq`` is 1 to 3 axes, upper case for intrinsic rotations (about
    /// the rotating axes), lower case for extrinsic (about the fixed axes): ``"XYZ"``,
    /// ``"zyx"``, ``"ZXZ"``, … — all 12 sequences of three. ``angles`` has shape
    /// (..., len(seq)) (a number for one axis).
    ///
    /// >>> r = Rotation.from_euler("ZYX", [90, 45, 30], degrees=True)
    /// >>> r.as_euler("ZYX", degrees=True).round(9)
    /// array([90., 45., 30.])
    #[staticmethod]
    #[pyo3(signature = (seq, angles, degrees = false))]
    fn from_euler(py: Python<'_>, seq: &str, angles: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Rotation> {
        let s = Sequence::parse(seq, false).map_err(PyValueError::new_err)?;
        let f = Floats::new(angles, "angles")?;
        let full = f.shape();
        // One axis: a number or shape (N,) as well as (..., 1); more axes: (..., len).
        let shape: Vec<usize> = if s.len == 1 && full.last() != Some(&1) {
            full.to_vec()
        } else if full.last() == Some(&s.len) {
            full[..full.len() - 1].to_vec()
        } else {
            return Err(PyValueError::new_err(format!(
                "Expected last dimension of `angles` to match number of sequence axes specified: shape (..., {}), got {}.",
                s.len,
                shape_text(full)
            )));
        };
        let data = f.finite_f64s("angles")?;
        let n = s.len;
        if n == 3 {
            let (chunks, _) = data.as_chunks::<3>();
            let q = maybe_detach(py, chunks.len(), || {
                // Angles beyond sin_cos's range: the library's rotation, with the C library's sine.
                let slow = |_, a: [f64; 3], q: &mut Q| {
                    *q = s.rotation(&a.map(|x| degrees_to_radians(x, degrees)));
                    Ok::<(), std::convert::Infallible>(())
                };
                with_fixed_axes!(s, k => batch::lanes(chunks, &kernels::FromEuler { s: k, degrees }, slow))
                    .unwrap_or_default()
            });
            return Ok(Rotation { q, shape, f32: f.is_f32() });
        }
        let q = maybe_detach(py, data.len() / n.max(1), || {
            batch::par_each(data.len() / n.max(1), |i| {
                let mut a = [0.0; 3];
                for (dst, &src) in a.iter_mut().zip(&data[n * i..n * i + n]) {
                    *dst = degrees_to_radians(src, degrees);
                }
                s.rotation(&a[..n])
            })
        });
        Ok(Rotation { q, shape, f32: f.is_f32() })
    }

    /// From modified Rodrigues parameters ``p = axis · tan(angle / 4)``, shape (3,) or
    /// (..., 3).
    ///
    /// >>> Rotation.from_mrp([0, 0, 1]).as_rotvec().round(6)
    /// array([0.      , 0.      , 3.141593])
    #[staticmethod]
    fn from_mrp(py: Python<'_>, mrp: &Bound<'_, PyAny>) -> PyResult<Rotation> {
        let f = Floats::new(mrp, "mrp")?;
        let shape = batch_shape(f.shape(), &[3], "mrp")?.to_vec();
        let data = f.finite_f64s("mrp")?;
        let (chunks, _) = data.as_chunks::<3>();
        let q = maybe_detach(py, chunks.len(), || {
            batch::map(chunks, |p| {
                // q = (2p, 1 − |p|²) / (1 + |p|²).
                let n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
                let d = 1.0 + n2;
                let q = [2.0 * p[0] / d, 2.0 * p[1] / d, 2.0 * p[2] / d, (1.0 - n2) / d];
                if d.is_finite() {
                    q
                } else {
                    // |p|² overflows: 2p/|p|² from the scaled vector, and w → −1.
                    let m = p.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
                    let s = p.map(|x| x / m);
                    let n2s = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
                    [2.0 * s[0] / (m * n2s), 2.0 * s[1] / (m * n2s), 2.0 * s[2] / (m * n2s), -1.0]
                }
            })
        });
        Ok(Rotation { q, shape, f32: f.is_f32() })
    }

    /// From an axis (any non-zero length) and an angle: shapes (3,) and () or (..., 3) and
    /// (...), broadcast. A zero axis raises ``DegenerateError``.
    ///
    /// >>> Rotation.from_axis_angle([0, 0, 2], 90, degrees=True).as_rotvec(degrees=True).round(9)
    /// array([ 0.,  0., 90.])
    #[staticmethod]
    #[pyo3(signature = (axis, angle, degrees = false))]
    fn from_axis_angle(
        axis: &Bound<'_, PyAny>,
        angle: &Bound<'_, PyAny>,
        degrees: bool,
    ) -> PyResult<Rotation> {
        let fa = Floats::new(axis, "axis")?;
        let fb = Floats::new(angle, "angle")?;
        let sa = batch_shape(fa.shape(), &[3], "axis")?;
        let shape = broadcast_shapes(sa, fb.shape(), "axes and angles")?;
        let (ia, ib) = (Index::new(sa, &shape), Index::new(fb.shape(), &shape));
        let (axes, angles) = (fa.f64s(), fb.f64s());
        let (axes, _) = axes.as_chunks::<3>();
        let total: usize = shape.iter().product();
        let q = (0..total)
            .map(|k| {
                let [x, y, z] = axes[ia.at(k)];
                let angle = degrees_to_radians(angles[ib.at(k)], degrees);
                frames3d::DQuat::try_from_axis_angle(DVec3::new(x, y, z), angle)
                    .map(|q| q.to_array())
                    .map_err(|e| errors::library(e, &format!("axis {k}")))
            })
            .collect::<PyResult<Vec<Q>>>()?;
        Ok(Rotation { q, shape, f32: fa.is_f32() && fb.is_f32() })
    }

    /// From Davenport angles: rotations by ``angles`` (shape (..., k), or a number for one
    /// axis) about ``axes`` (k of them, 1 ≤ k ≤ 3: shape (3,), (k, 3) or (..., k, 3), any
    /// lengths, each orthogonal to the next), ``order`` ``"e"``/``"extrinsic"`` (about the
    /// fixed axes) or ``"i"``/``"intrinsic"`` (about the turning ones), as scipy's.
    ///
    /// >>> Rotation.from_davenport([[0, 0, 1], [1, 0, 0]], "extrinsic", [90, 90], degrees=True).as_matrix().round(12) + 0.0
    /// array([[ 0., -1.,  0.],
    ///        [ 0.,  0., -1.],
    ///        [ 1.,  0.,  0.]])
    #[staticmethod]
    #[pyo3(signature = (axes, order, angles, degrees = false))]
    fn from_davenport(
        axes: &Bound<'_, PyAny>,
        order: &str,
        angles: &Bound<'_, PyAny>,
        degrees: bool,
    ) -> PyResult<Rotation> {
        crate::davenport::from_davenport(axes, order, angles, degrees)
    }

    /// A finite group of rotations, as scipy's: ``"Cn"`` (the ``n`` turns about ``axis``),
    /// ``"Dn"`` (those and ``n`` half turns across ``axis``), ``"T"``, ``"O"``, ``"I"`` (the
    /// 12, 24 and 60 rotations of the tetrahedron, the octahedron and the icosahedron).
    ///
    /// >>> [len(Rotation.create_group(g)) for g in ("C3", "D3", "T", "O", "I")]
    /// [3, 6, 12, 24, 60]
    #[staticmethod]
    #[pyo3(signature = (group, axis = None))]
    fn create_group(group: &Bound<'_, PyAny>, axis: Option<&Bound<'_, PyAny>>) -> PyResult<Rotation> {
        let name: String =
            group.extract().map_err(|_| PyValueError::new_err("`group` argument must be a string"))?;
        let axis: String = match axis {
            None => "Z".to_string(),
            Some(a) => {
                a.extract().map_err(|_| PyValueError::new_err("`axis` must be one of x, y, z, X, Y, Z"))?
            }
        };
        let q = crate::groups::create_group(&name, &axis)?;
        Ok(Rotation { shape: vec![q.len()], q, f32: false })
    }

    /// Each rotation ``p`` reduced by groups: the ``l * p * r`` of least angle with ``l``
    /// from ``left`` and ``r`` from ``right`` (either may be left out), as scipy's;
    /// ``return_indices=True`` also gives the indices of ``l`` and ``r`` (``None`` for a
    /// group left out; a batch even for one rotation, as scipy's).
    ///
    /// >>> g = Rotation.create_group("O")
    /// >>> float(g[5].reduce(g).magnitude()) < 1e-12
    /// True
    #[pyo3(signature = (left = None, right = None, return_indices = false))]
    fn reduce<'py>(
        &self,
        py: Python<'py>,
        left: Option<&Rotation>,
        right: Option<&Rotation>,
        return_indices: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let one = [qmath::IDENTITY];
        let (l, r) = (left.map_or(&one[..], |g| &g.q[..]), right.map_or(&one[..], |g| &g.q[..]));
        let (q, li, ri) = if left.is_none() && right.is_none() {
            (self.q.clone(), Vec::new(), Vec::new())
        } else {
            crate::groups::reduce(&self.q, l, r)
        };
        let reduced = self.same_shape(q).into_pyobject(py)?.into_any();
        if !return_indices {
            return Ok(reduced);
        }
        let indices = |given: bool, i: Vec<usize>| -> Bound<'py, PyAny> {
            if given {
                numpy::PyArray1::from_vec(py, i.into_iter().map(|k| k as i64).collect()).into_any()
            } else {
                py.None().into_bound(py)
            }
        };
        Ok(PyTuple::new(py, [reduced, indices(left.is_some(), li), indices(right.is_some(), ri)])?.into_any())
    }

    /// The identity: one rotation, or ``num`` of them, or an array of ``shape`` (an int or a
    /// tuple of ints).
    ///
    /// >>> Rotation.identity().as_quat()
    /// array([0., 0., 0., 1.])
    /// >>> Rotation.identity(3).shape, Rotation.identity(shape=(2, 3)).shape
    /// ((3,), (2, 3))
    #[staticmethod]
    #[pyo3(signature = (num = None, *, shape = None))]
    fn identity(num: Option<usize>, shape: Option<&Bound<'_, PyAny>>) -> PyResult<Rotation> {
        let shape = num_or_shape(num, shape, "or")?;
        let n = shape.iter().product();
        Ok(Rotation { q: vec![qmath::IDENTITY; n], shape, f32: false })
    }

    /// Rotations drawn uniformly from all rotations (four normal deviates, normalised): one,
    /// or ``num`` of them, or an array of ``shape``.
    ///
    /// ``seed`` (an int) draws them reproducibly with frames3d's own generator, the fastest
    /// way. ``rng`` takes scipy's argument (a ``numpy.random.Generator``, or what
    /// ``numpy.random.default_rng`` takes) and ``random_state`` scipy's older one (a
    /// ``Generator``, a ``RandomState``, or an int seeding a ``RandomState``): the deviates
    /// are then numpy's ``normal(size=(..., 4))``, so the rotations are scipy's for the same
    /// generator state. With none of the three, frames3d's generator takes a seed from the
    /// clock.
    ///
    /// >>> Rotation.random(4, seed=1).shape
    /// (4,)
    /// >>> bool(Rotation.random(seed=7).approx_equal(Rotation.random(seed=7)))
    /// True
    /// >>> import numpy as np
    /// >>> Rotation.random(2, rng=np.random.default_rng(0)).as_quat().round(6)
    /// array([[ 0.186517, -0.195973,  0.950047,  0.155616],
    ///        [-0.308495,  0.208245,  0.750981,  0.545429]])
    #[staticmethod]
    #[pyo3(signature = (num = None, seed = None, *, rng = None, random_state = None, shape = None))]
    fn random(
        py: Python<'_>,
        num: Option<usize>,
        seed: Option<u64>,
        rng: Option<&Bound<'_, PyAny>>,
        random_state: Option<&Bound<'_, PyAny>>,
        shape: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Rotation> {
        let shape = num_or_shape(num, shape, "or")?;
        let numpy_random = || py.import("numpy.random");
        let generator = match (seed, rng, random_state) {
            (_, None, None) => None,
            (None, Some(rng), None) => Some(numpy_random()?.call_method1("default_rng", (rng,))?),
            (None, None, Some(state)) => Some(if state.hasattr("normal")? {
                state.clone()
            } else {
                numpy_random()?.call_method1("RandomState", (state,))?
            }),
            _ => return Err(PyValueError::new_err("Give at most one of `seed`, `rng` and `random_state`.")),
        };
        if let Some(g) = generator {
            let size = PyTuple::new(py, [shape.as_slice(), &[4]].concat())?;
            let kwargs = [("size", size)].into_py_dict(py)?;
            return Rotation::from_quat_array(&g.call_method("normal", (), Some(&kwargs))?, false);
        }
        let seed = seed.unwrap_or_else(|| {
            use std::time::{SystemTime, UNIX_EPOCH};
            SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64)
        });
        let mut g = qmath::Normals::new(seed);
        let n = shape.iter().product();
        Ok(Rotation { q: (0..n).map(|_| g.rotation()).collect(), shape, f32: false })
    }

    /// The quaternions, shape (4,) or (..., 4), ``[x, y, z, w]`` (``[w, x, y, z]`` with
    /// ``scalar_first=True``). ``canonical=True`` picks the sign with ``w > 0`` (or the first
    /// non-zero component positive).
    ///
    /// >>> Rotation.from_quat([0, 0, 0, -1]).as_quat(canonical=True) + 0.0
    /// array([0., 0., 0., 1.])
    #[pyo3(signature = (canonical = false, *, scalar_first = false))]
    fn as_quat<'py>(
        &self,
        py: Python<'py>,
        canonical: bool,
        scalar_first: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let out = batch::map(&self.q, |q| {
            let q = if canonical { qmath::canonical(q) } else { q };
            if scalar_first { [q[3], q[0], q[1], q[2]] } else { q }
        })
        .into_flattened();
        to_numpy_as(py, out, &self.out_shape(&[4]), self.f32)
    }

    /// The rotation matrices, shape (3, 3) or (..., 3, 3).
    ///
    /// >>> Rotation.from_euler("x", 180, degrees=True).as_matrix().round(12)
    /// array([[ 1.,  0.,  0.],
    ///        [ 0., -1., -0.],
    ///        [ 0.,  0., -1.]])
    fn as_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let q = &self.q;
        let out = maybe_detach(py, q.len(), || batch::map(q, qmath::to_rows));
        to_numpy_as(py, out.into_flattened().into_flattened(), &self.out_shape(&[3, 3]), self.f32)
    }

    /// The rotation vectors (axis × angle, angle in [0, π]), shape (3,) or (..., 3).
    ///
    /// >>> Rotation.from_euler("y", -30, degrees=True).as_rotvec(degrees=True).round(9)
    /// array([  0., -30.,   0.])
    #[pyo3(signature = (degrees = false))]
    fn as_rotvec<'py>(&self, py: Python<'py>, degrees: bool) -> PyResult<Bound<'py, PyAny>> {
        let q = &self.q;
        let out = maybe_detach(py, q.len(), || {
            let nothing = |_, _, _: &mut [f64; 3]| Ok::<(), std::convert::Infallible>(());
            batch::lanes(q.as_slice(), &kernels::ToRotvec { degrees }, nothing).unwrap_or_default()
        });
        to_numpy_as(py, out.into_flattened(), &self.out_shape(&[3]), self.f32)
    }

    /// Euler angles for a sequence of three axes (see ``from_euler``), in scipy's ranges:
    /// the first and last in [-180°, 180°], the middle in [-90°, 90°] (or [0°, 180°] when the
    /// first and last axes are the same). In gimbal lock the last angle is set to zero and a
    /// ``UserWarning`` is given (``suppress_warnings=True`` silences it).
    ///
    /// >>> Rotation.from_euler("xyz", [10, 20, 30], degrees=True).as_euler("xyz", degrees=True).round(9)
    /// array([10., 20., 30.])
    #[pyo3(signature = (seq, degrees = false, *, suppress_warnings = false))]
    fn as_euler<'py>(
        &self,
        py: Python<'py>,
        seq: &str,
        degrees: bool,
        suppress_warnings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let s = Sequence::parse(seq, true).map_err(PyValueError::new_err)?;
        let q = &self.q;
        let (out, locked): (Vec<f64>, bool) = maybe_detach(py, q.len(), || {
            let locked = std::sync::atomic::AtomicBool::new(false);
            let lock = |_, _, _: &mut [f64; 3]| {
                locked.store(true, std::sync::atomic::Ordering::Relaxed);
                Ok::<(), std::convert::Infallible>(())
            };
            let out =
                with_fixed_axes!(s, k => batch::lanes(q.as_slice(), &kernels::Euler { s: k, degrees }, lock));
            (out.unwrap_or_default().into_flattened(), locked.into_inner())
        });
        gimbal_warning(py, locked && !suppress_warnings)?;
        to_numpy_as(py, out, &self.out_shape(&[3]), self.f32)
    }

    /// Davenport angles: the angles about three axes, shape (..., 3, 3) or (3, 3), each
    /// orthogonal to the next (any lengths), ``order`` ``"e"``/``"extrinsic"`` or
    /// ``"i"``/``"intrinsic"``; scipy's ranges and gimbal-lock rule (first and third
    /// angles in [−π, π], the third zero in gimbal lock, with scipy's warning). Basis axes
    /// give ``as_euler``'s angles.
    ///
    /// >>> r = Rotation.from_davenport([[1, 0, 0], [0, 1, 1], [1, 0, 0]], "e", [10, 20, 30], degrees=True)
    /// >>> r.as_davenport([[1, 0, 0], [0, 1, 1], [1, 0, 0]], "e", degrees=True).round(9)
    /// array([10., 20., 30.])
    #[pyo3(signature = (axes, order, degrees = false, *, suppress_warnings = false))]
    fn as_davenport<'py>(
        &self,
        py: Python<'py>,
        axes: &Bound<'py, PyAny>,
        order: &str,
        degrees: bool,
        suppress_warnings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (out, shape, locked) =
            crate::davenport::as_davenport(&self.q, &self.shape, axes, order, degrees)?;
        gimbal_warning(py, locked && !suppress_warnings)?;
        to_numpy_as(py, out, &shape, self.f32)
    }

    /// Modified Rodrigues parameters ``axis · tan(angle / 4)``, shape (3,) or (..., 3), for
    /// the rotation by at most 180° (scipy's choice of the two).
    ///
    /// >>> Rotation.from_rotvec([0, 0, np.pi]).as_mrp().round(12)
    /// array([0., 0., 1.])
    fn as_mrp<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let out = batch::map(&self.q, |q| {
            // The sign that makes w ≥ 0, so that |p| ≤ 1.
            let s = if q[3] < 0.0 { -1.0 } else { 1.0 };
            let d = 1.0 + s * q[3];
            [s * q[0] / d, s * q[1] / d, s * q[2] / d]
        });
        to_numpy_as(py, out.into_flattened(), &self.out_shape(&[3]), self.f32)
    }

    /// Axes (unit length) and angles in [0, π] (or degrees): a tuple of arrays of shapes
    /// (..., 3) and (...). The identity's axis is (1, 0, 0).
    ///
    /// >>> axis, angle = Rotation.from_rotvec([0, 0, -1]).as_axis_angle()
    /// >>> axis.round(9), round(float(angle), 9)
    /// (array([ 0.,  0., -1.]), 1.0)
    #[pyo3(signature = (degrees = false))]
    fn as_axis_angle<'py>(&self, py: Python<'py>, degrees: bool) -> PyResult<Bound<'py, PyTuple>> {
        let mut axes = Vec::with_capacity(self.q.len() * 3);
        let mut angles = Vec::with_capacity(self.q.len());
        for &q in &self.q {
            let v = qmath::to_rotvec(q);
            let angle = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if angle > 0.0 {
                axes.extend(v.map(|x| x / angle));
            } else {
                axes.extend([1.0, 0.0, 0.0]);
            }
            angles.push(if degrees { angle.to_degrees() } else { angle });
        }
        let a = to_numpy_as(py, axes, &self.out_shape(&[3]), self.f32)?;
        let b = if self.shape.is_empty() {
            pyo3::types::PyFloat::new(py, angles[0]).into_any()
        } else {
            to_numpy_as(py, angles, &self.shape, self.f32)?
        };
        PyTuple::new(py, [a, b])
    }

    /// Rotates vectors (shape (3,) or (..., 3)), broadcasting the rotations' shape against
    /// the vectors' as numpy does; ``inverse=True`` applies the inverse rotations. The result
    /// has the vectors' dtype (float32 or float64).
    ///
    /// >>> import numpy as np
    /// >>> r = Rotation.from_rotvec([0, 0, np.pi / 2])
    /// >>> r.apply([[1, 0, 0], [0, 1, 0]]).round(12)
    /// array([[ 0.,  1.,  0.],
    ///        [-1.,  0.,  0.]])
    /// >>> r.apply([0, 1, 0], inverse=True).round(12) + 0.0
    /// array([1., 0., 0.])
    #[pyo3(signature = (vectors, inverse = false))]
    fn apply<'py>(
        &self,
        py: Python<'py>,
        vectors: &Bound<'py, PyAny>,
        inverse: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        if self.shape.is_empty()
            && let Some(v) = crate::arrays::one_vector(vectors)
        {
            // One rotation, one float64 vector: no broadcasting and no vectors to allocate
            // (they were most of a 240 ns call). The batch's formula, so the batch's bits.
            let out = rotate(self.q[0], inverse)(v);
            if !batch::all_finite(&out) {
                return Err(errors::not_finite(&v, "vectors"));
            }
            return Ok(numpy::PyArray1::from_slice(py, &out).into_any());
        }
        let f = Floats::new(vectors, "vectors")?;
        let vb = batch_shape(f.shape(), &[3], "vectors").map_err(|_| {
            PyValueError::new_err(format!(
                "Expected input of shape (3,) or (..., 3) for `vectors`, got {}.",
                shape_text(f.shape())
            ))
        })?;
        let shape = broadcast_shapes(&self.shape, vb, "rotations and vectors")?;
        let total: usize = shape.iter().product();
        let mut out_shape = shape.clone();
        out_shape.push(3);
        let pick = |q: Q| if inverse { qmath::inverse(q) } else { q };
        let ir = Index::new(&self.shape, &shape);
        let iv = Index::new(vb, &shape);
        let q = &self.q;
        // Every result checked: a vector within a factor 2 of the largest float may rotate
        // beyond it.
        if f.is_f32() {
            let src = f.f32s();
            let (rows, _) = src.as_chunks::<3>();
            let dst = maybe_detach(py, total, || {
                if q.len() == 1 {
                    // One rotation: its matrix once, then the library's affine map per point.
                    let m = qmath::to_mat3(pick(q[0])).cast::<f32>();
                    let a = Affine3A::from_mat3_translation(m, Vec3::ZERO);
                    batch::map_finite(rows, |[x, y, z]| a.transform_vector(Vec3::new(x, y, z)).to_array())
                } else {
                    batch::map2_finite(q, &ir, rows, &iv, total, |q, [x, y, z]| {
                        frames3d::DQuat::from_array(pick(q))
                            .cast::<f32>()
                            .rotate_vector(Vec3::new(x, y, z))
                            .to_array()
                    })
                }
            });
            let dst = dst.ok_or_else(|| errors::not_finite(&src, "vectors"))?;
            return to_numpy(py, dst.into_flattened(), &out_shape);
        }
        let src = f.f64s();
        let (rows, _) = src.as_chunks::<3>();
        let dst = maybe_detach(py, total, || {
            if q.len() == 1 {
                batch::map_finite(rows, rotate(q[0], inverse))
            } else {
                batch::map2_finite(q, &ir, rows, &iv, total, |q, [x, y, z]| {
                    frames3d::DQuat::from_array(pick(q)).rotate_vector(DVec3::new(x, y, z)).to_array()
                })
            }
        });
        let dst = dst.ok_or_else(|| errors::not_finite(&src, "vectors"))?;
        to_numpy(py, dst.into_flattened(), &out_shape)
    }

    /// ``p * q`` is the rotation that applies ``q`` first, then ``p`` (shapes broadcast).
    ///
    /// >>> p = Rotation.from_euler("z", 30, degrees=True)
    /// >>> (p * p * p).as_euler("xyz", degrees=True).round(9)
    /// array([ 0.,  0., 90.])
    fn __mul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let Ok(other) = other.cast::<Rotation>() else {
            return Ok(py.NotImplemented());
        };
        let other = &*other.try_borrow()?;
        // Two single rotations skip the broadcasting (20 ns of a 95 ns call, measured).
        let (q, shape) = if self.shape.is_empty() && other.shape.is_empty() {
            (vec![qmath::compose_unit(self.q[0], other.q[0])], Vec::new())
        } else if self.shape == other.shape {
            // Pairs side by side: the product four at a time (one pair's bits).
            let exact = |_, x: [f64; 8], q: &mut Q| {
                *q = qmath::compose_unit([x[0], x[1], x[2], x[3]], [x[4], x[5], x[6], x[7]]);
                Ok::<(), std::convert::Infallible>(())
            };
            let pairs = batch::Pair(&self.q, &other.q);
            let q = maybe_detach(py, self.q.len(), || batch::lanes(&pairs, &kernels::Compose, exact));
            (q.unwrap_or_default(), self.shape.clone())
        } else {
            let total = self.q.len().max(other.q.len());
            maybe_detach(py, total, || self.pairwise(other, "rotations", qmath::compose_unit))?
        };
        Ok(Rotation { q, shape, f32: self.f32 && other.f32 }.into_pyobject(py)?.into_any().unbind())
    }

    /// ``r ** n``: the rotation about the same axis by ``n`` times the angle (the angle taken
    /// in [0, π]); ``n = -1`` is the inverse, ``0`` the identity.
    ///
    /// >>> (Rotation.from_rotvec([0, 0, 0.5]) ** 3).as_rotvec().round(12)
    /// array([0. , 0. , 1.5])
    fn __pow__(&self, n: &Bound<'_, PyAny>, modulus: Option<&Bound<'_, PyAny>>) -> PyResult<Rotation> {
        let n = exponent(n, modulus, "rotations")?;
        let q = if n == 0.0 {
            vec![qmath::IDENTITY; self.q.len()]
        } else if n == 1.0 {
            self.q.clone()
        } else if n == -1.0 {
            self.q.iter().map(|&q| qmath::inverse(q)).collect()
        } else {
            self.q.iter().map(|&q| qmath::power(q, n)).collect()
        };
        Ok(self.same_shape(q))
    }

    /// The inverse rotations.
    ///
    /// >>> r = Rotation.from_euler("xyz", [1, 2, 3])
    /// >>> bool((r * r.inv()).approx_equal(Rotation.identity()))
    /// True
    fn inv(&self) -> Rotation {
        self.same_shape(batch::map(&self.q, qmath::inverse))
    }

    /// The rotation angles in radians, in [0, π]: a float for one rotation, else an array.
    ///
    /// >>> round(Rotation.from_euler("z", 270, degrees=True).magnitude(), 12)
    /// 1.570796326795
    fn magnitude<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        if self.shape.is_empty() {
            return Ok(pyo3::types::PyFloat::new(py, qmath::magnitude(self.q[0])).into_any());
        }
        let nothing = |_, _, _: &mut [f64; 1]| Ok::<(), std::convert::Infallible>(());
        let angles = batch::lanes(self.q.as_slice(), &kernels::Magnitude, nothing).unwrap_or_default();
        to_numpy_as(py, angles.into_flattened(), &self.shape, self.f32)
    }

    /// Whether each rotation is within ``atol`` (radians, default 1e-8; degrees with
    /// ``degrees=True``) of the other's, shapes broadcast: a bool or an array of bools.
    ///
    /// >>> a = Rotation.from_euler("z", 10, degrees=True)
    /// >>> bool(a.approx_equal(Rotation.from_euler("z", 10.5, degrees=True), atol=1, degrees=True))
    /// True
    #[pyo3(signature = (other, atol = None, degrees = false))]
    fn approx_equal<'py>(
        &self,
        py: Python<'py>,
        other: &Rotation,
        atol: Option<f64>,
        degrees: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let atol = match atol {
            None => {
                if degrees {
                    PyErr::warn(
                        py,
                        &py.get_type::<PyUserWarning>(),
                        c"atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                        1,
                    )?;
                }
                1e-8
            }
            Some(a) if degrees => a.to_radians(),
            Some(a) => a,
        };
        let (diff, shape) = self.pairwise(other, "rotations", |a, b| qmath::compose(b, qmath::inverse(a)))?;
        let close: Vec<bool> = diff.iter().map(|&q| qmath::magnitude(q) < atol).collect();
        if shape.is_empty() {
            return Ok(pyo3::types::PyBool::new(py, close[0]).to_owned().into_any());
        }
        to_numpy(py, close, &shape)
    }

    /// The mean rotation (optionally weighted): the rotation whose quaternion is the
    /// principal eigenvector of ``Σ wᵢ qᵢ qᵢᵀ`` (Markley's mean, as scipy). ``weights``
    /// broadcast to the batch; ``axis`` (an int or a tuple of ints) takes the means along
    /// those axes of the batch only, as scipy's.
    ///
    /// >>> r = Rotation.from_euler("z", [-10, 10], degrees=True)
    /// >>> r.mean().as_euler("xyz", degrees=True).round(9)
    /// array([0., 0., 0.])
    /// >>> r = Rotation.from_euler("z", [[0, 10], [20, 40]], degrees=True)
    /// >>> r.mean(axis=1).as_euler("xyz", degrees=True).round(9)
    /// array([[ 0.,  0.,  5.],
    ///        [ 0.,  0., 30.]])
    #[pyo3(signature = (weights = None, axis = None))]
    fn mean(
        &self,
        weights: Option<&Bound<'_, PyAny>>,
        axis: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Rotation> {
        let (q, shape) = crate::mean::mean(&self.q, &self.shape, weights, axis)?;
        Ok(Rotation { q, shape, f32: self.f32 })
    }

    /// Rotations between pairs ``r.slerp(other, t)``: along the shorter arc from ``self``
    /// (t = 0) to ``other`` (t = 1); the three shapes broadcast.
    ///
    /// >>> a, b = Rotation.identity(), Rotation.from_rotvec([0, 0, 1.0])
    /// >>> a.slerp(b, 0.25).as_rotvec().round(12)
    /// array([0.  , 0.  , 0.25])
    fn slerp(&self, py: Python<'_>, other: &Rotation, t: &Bound<'_, PyAny>) -> PyResult<Rotation> {
        let ft = Floats::new(t, "t")?;
        let ts = ft.finite_f64s("t")?;
        let shape = broadcast_shapes(
            &broadcast_shapes(&self.shape, &other.shape, "rotations")?,
            ft.shape(),
            "rotations and t",
        )?;
        let (ia, ib, it) = (
            Index::new(&self.shape, &shape),
            Index::new(&other.shape, &shape),
            Index::new(ft.shape(), &shape),
        );
        let total: usize = shape.iter().product();
        let (qa, qb) = (&self.q, &other.q);
        let q = maybe_detach(py, total, || {
            // Pairs side by side for the library's batch slerp (the same bits as one by one).
            if let (Index::Same, Index::Same, Index::Same) = (&ia, &ib, &it) {
                return batch::slerp_slices(qa, qb, &ts);
            }
            batch::slerp(total, |k| (qa[ia.at(k)], qb[ib.at(k)], ts[it.at(k)]))
        });
        Ok(Rotation { q, shape, f32: self.f32 && other.f32 })
    }

    /// The rotations selected by a numpy index (an int, a slice, an array of ints or bools).
    ///
    /// >>> r = Rotation.from_euler("z", [0, 10, 20, 30], degrees=True)
    /// >>> r[1:3].as_euler("xyz", degrees=True)[:, 2].round(9)
    /// array([10., 20.])
    /// >>> r[-1].single
    /// True
    fn __getitem__(&self, py: Python<'_>, index: &Bound<'_, PyAny>) -> PyResult<Rotation> {
        if self.shape.is_empty() {
            return Err(PyTypeError::new_err("Single rotation is not subscriptable."));
        }
        let (picked, shape) = crate::indexing::numpy_index(py, &self.shape, index)?;
        Ok(Rotation { q: batch::map(&picked, |i| self.q[i]), shape, f32: self.f32 })
    }

    /// Replaces the rotations a numpy index selects with ``value``'s, broadcast to the
    /// selection as numpy assigns (scipy's ``__setitem__``); the batch keeps its shape and
    /// dtype.
    ///
    /// >>> r = Rotation.identity(3)
    /// >>> r[1:] = Rotation.from_euler("z", 90, degrees=True)
    /// >>> r.as_euler("xyz", degrees=True)[:, 2].round(9)
    /// array([ 0., 90., 90.])
    fn __setitem__(
        slf: &Bound<'_, Self>,
        index: &Bound<'_, PyAny>,
        value: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let shape = slf.try_borrow()?.shape.clone();
        if shape.is_empty() {
            return Err(PyTypeError::new_err("Single rotation is not subscriptable."));
        }
        let value =
            value.cast::<Rotation>().map_err(|_| PyTypeError::new_err("value must be a Rotation object"))?;
        // Copied first: in `r[:] = r` both sides are one object.
        let (src, src_shape) = {
            let v = value.try_borrow()?;
            (v.q.clone(), v.shape.clone())
        };
        let plan = crate::indexing::Assignment::new(slf.py(), &shape, index, &src_shape)?;
        // An error, not a wait, if another thread is reading this batch with the GIL released.
        plan.write(&mut slf.try_borrow_mut()?.q, &src);
        Ok(())
    }

    /// The number of rotations along the first axis; a single rotation has no length.
    ///
    /// >>> len(Rotation.identity(4))
    /// 4
    fn __len__(&self) -> PyResult<usize> {
        self.shape.first().copied().ok_or_else(|| PyTypeError::new_err("Single rotation has no len()."))
    }

    /// Iterates over the first axis.
    ///
    /// >>> [r.single for r in Rotation.identity(2)]
    /// [True, True]
    fn __iter__(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let r = &*slf.try_borrow()?;
        let n = r.__len__()?;
        let items = (0..n)
            .map(|i| r.__getitem__(py, &(i as i64).into_pyobject(py)?.into_any()))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(PyList::new(py, items)?.try_iter()?.into_any().unbind())
    }

    /// Whether this is one rotation (not a batch).
    ///
    /// >>> Rotation.identity().single, Rotation.identity(1).single
    /// (True, False)
    #[getter]
    fn single(&self) -> bool {
        self.shape.is_empty()
    }

    /// The batch shape: ``()`` for one rotation.
    ///
    /// >>> Rotation.identity(shape=(2, 3)).shape
    /// (2, 3)
    #[getter]
    fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.shape)
    }

    /// The rotations of a list (or a Rotation) joined along the first axis.
    ///
    /// >>> Rotation.concatenate([Rotation.identity(), Rotation.identity(2)]).shape
    /// (3,)
    #[staticmethod]
    fn concatenate(rotations: &Bound<'_, PyAny>) -> PyResult<Rotation> {
        let list = crate::arrays::instances::<Rotation>(rotations, "Rotation")?;
        let refs = list.iter().map(|r| r.try_borrow()).collect::<Result<Vec<_>, _>>()?;
        let list: Vec<&Rotation> = refs.iter().map(|r| &**r).collect();
        let shape = concatenated_shape(list.iter().map(|r| r.shape.as_slice()), "rotations")?;
        let mut q = batch::with_capacity(list.iter().map(|r| r.q.len()).sum());
        for r in &list {
            q.extend_from_slice(&r.q);
        }
        let f32 = !list.is_empty() && list.iter().all(|r| r.f32);
        Ok(Rotation { q, shape, f32 })
    }

    /// The rotation that best maps the vectors ``b`` onto ``a`` (Wahba's problem, weighted
    /// least squares: the minimum of ``Σ wᵢ |aᵢ − R bᵢ|²``), and the root of that minimum.
    /// An infinite weight makes its pair exact (one pair: the shortest rotation between
    /// them). With ``return_sensitivity=True`` also the sensitivity matrix, as scipy.
    ///
    /// >>> r, rssd = Rotation.align_vectors([[0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 0, 1]])
    /// >>> r.as_euler("xyz", degrees=True).round(9), bool(rssd < 1e-6)
    /// (array([ 0.,  0., 90.]), True)
    #[staticmethod]
    #[pyo3(signature = (a, b, weights = None, return_sensitivity = false))]
    fn align_vectors<'py>(
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
        weights: Option<&Bound<'py, PyAny>>,
        return_sensitivity: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        crate::align::align_vectors(py, a, b, weights, return_sensitivity)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        // scipy's: the matrices as numpy prints them (its print options apply), indented
        // under the call.
        let text = self.as_matrix(py)?.repr()?.to_string();
        let indent = " ".repeat("Rotation.from_matrix(".len());
        let lines: Vec<String> = text
            .lines()
            .enumerate()
            .map(|(i, l)| if i == 0 { l.to_string() } else { format!("{indent}{l}") })
            .collect();
        Ok(format!("Rotation.from_matrix({})", lines.join("\n")))
    }

    /// Always true, as scipy's (a single rotation has no ``len``).
    fn __bool__(&self) -> bool {
        true
    }

    /// Pickles exactly: the stored quaternions, not renormalised on loading.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let r = &*slf.try_borrow()?;
        let quats = to_numpy(py, r.q.as_flattened().to_vec(), &r.out_shape(&[4]))?;
        let ctor = py.import("frames3d._frames3d")?.getattr("_rotation_from_state")?;
        let args = PyTuple::new(py, [quats, pyo3::types::PyBool::new(py, r.f32).to_owned().into_any()])?;
        PyTuple::new(py, [ctor, args.into_any()])
    }
}

/// A `Rotation` from the state `__reduce__` gave (unit quaternions as stored).
#[pyfunction]
pub fn _rotation_from_state(quat: &Bound<'_, PyAny>, f32: bool) -> PyResult<Rotation> {
    let f = Floats::new(quat, "quat")?;
    let shape = batch_shape(f.shape(), &[4], "quat")?.to_vec();
    Ok(Rotation { q: f.f64s().as_chunks::<4>().0.to_vec(), shape, f32 })
}

/// The map of float64 vectors by one rotation (or its inverse): its matrix once, then the
/// library's affine map per vector.
fn rotate(q: Q, inverse: bool) -> impl Fn([f64; 3]) -> [f64; 3] {
    let m = qmath::to_mat3(if inverse { qmath::inverse(q) } else { q });
    let a = DAffine3::from_mat3_translation(m, DVec3::ZERO);
    move |[x, y, z]| a.transform_vector(DVec3::new(x, y, z)).to_array()
}
