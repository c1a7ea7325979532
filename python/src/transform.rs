//! `frames3d.Transform`: a batch of affine transforms, each carrying its exact inverse (the
//! library's `DTransform`), so that `inv()` is exact, and free: the inverse shares the batch
//! and reads each transform the other way round.

use std::sync::Arc;

use frames3d::{DMat4, DPoint3, DTransform, DVec3};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{Floats, Index, batch_shape, broadcast_shapes, shape_text, to_numpy};
use crate::batch;
use crate::errors;
use crate::indexing::numpy_index;
use crate::qmath;
use crate::rigid;
use crate::rotation::{Rotation, maybe_detach};

/// An affine transform, or a batch of them (any shape), with exact inverses.
///
/// Points transform with the translation, vectors without it (the lecture's ``w = 1`` and
/// ``w = 0``). ``Transform(matrix)`` is ``Transform.from_matrix(matrix)``.
///
/// >>> import numpy as np
/// >>> from frames3d import Rotation, Transform
/// >>> t = Transform.from_components([4, 5, 6], Rotation.from_euler("z", 90, degrees=True))
/// >>> t.apply([1, 0, 0]).round(12)
/// array([4., 6., 6.])
/// >>> t.inv().apply(t.apply([1, 2, 3])).round(12)
/// array([1., 2., 3.])
#[pyclass(module = "frames3d", sequence)]
#[derive(Clone)]
pub struct Transform {
    t: Arc<Vec<DTransform>>,
    /// Each element is the inverse of the one stored.
    inverted: bool,
    shape: Vec<usize>,
}

impl Transform {
    /// The transform, if this is a single one.
    pub fn one(&self) -> Option<DTransform> {
        if self.shape.is_empty() { Some(self.at(0)) } else { None }
    }

    /// A single transform.
    pub fn one_of(t: DTransform) -> Transform {
        Transform::new(vec![t], Vec::new())
    }

    fn new(t: Vec<DTransform>, shape: Vec<usize>) -> Transform {
        Transform { t: Arc::new(t), inverted: false, shape }
    }

    /// Element `i`.
    fn at(&self, i: usize) -> DTransform {
        oriented(self.t[i], self.inverted)
    }

    /// Rigid transforms of `f` of each row of `N` numbers (shape (N,) or (..., N), finite).
    fn from_rigid_rows<const N: usize>(
        obj: &Bound<'_, PyAny>,
        name: &str,
        f: impl Fn([f64; N]) -> rigid::Rigid,
    ) -> PyResult<Transform> {
        let input = Floats::new(obj, name)?;
        let shape = batch_shape(input.shape(), &[N], name)?.to_vec();
        let data = input.finite_f64s(name)?;
        let t = data.as_chunks::<N>().0.iter().enumerate().map(|(i, &x)| rigid::transform(f(x), i));
        Ok(Transform::new(t.collect::<PyResult<_>>()?, shape))
    }

    /// `f` of each element's rotation and translation; `NotRotationError` if one is not
    /// rigid.
    fn each_rigid<O>(&self, f: impl Fn(rigid::Rigid) -> O) -> PyResult<Vec<O>> {
        (0..self.t.len()).map(|i| rigid::parts(&self.at(i), i).map(&f)).collect()
    }

    /// The transforms of 4×4 matrices (rows as printed), shape (4, 4) or (..., 4, 4), and
    /// the batch shape; the inner `Err` names the first matrix with no transform and why.
    #[allow(clippy::type_complexity)]
    pub fn read_matrices(
        py: Python<'_>,
        matrix: &Bound<'_, PyAny>,
        name: &str,
    ) -> PyResult<Result<(Vec<DTransform>, Vec<usize>), (usize, frames3d::Error)>> {
        let f = Floats::new(matrix, name)?;
        let shape = batch_shape(f.shape(), &[4, 4], name)?.to_vec();
        let data = f.f64s();
        let matrices = crate::arrays::matrices::<4>(&data);
        let t = maybe_detach(py, matrices.len(), || {
            batch::try_map(matrices, |rows| DTransform::try_from_matrix(DMat4::from_rows(rows)))
        });
        Ok(t.map(|t| (t, shape)))
    }

    fn out_shape(&self, tail: &[usize]) -> Vec<usize> {
        let mut s = self.shape.clone();
        s.extend_from_slice(tail);
        s
    }

    fn apply_with(
        &self,
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        inverse: bool,
        vectors: bool,
    ) -> PyResult<Py<PyAny>> {
        let name = if vectors { "vectors" } else { "points" };
        let f = Floats::new(points, name)?;
        // scipy's words ("Expected vector to have shape"), with the argument named.
        let vb = batch_shape(f.shape(), &[3], name).map_err(|_| {
            PyValueError::new_err(format!(
                "Expected vector to have shape (3,) or (..., 3) for `{name}`, got {}.",
                shape_text(f.shape())
            ))
        })?;
        let shape = broadcast_shapes(&self.shape, vb, &format!("transforms and {name}"))?;
        let total: usize = shape.iter().product();
        let mut out_shape = shape.clone();
        out_shape.push(3);
        let src = f.f64s();
        let (src, _) = src.as_chunks::<3>();
        let (it, iv) = (Index::new(&self.shape, &shape), Index::new(vb, &shape));
        let inverse = inverse != self.inverted;
        let all = &self.t;
        // Every result checked: a point near the largest float (or float32's) may move beyond
        // it.
        let out = if f.is_f32() {
            let dst = maybe_detach(py, total, || {
                map_rows(all, &it, src, &iv, total, (inverse, vectors), |x| x as f32)
            });
            dst.map(|d| to_numpy(py, d.into_flattened(), &out_shape))
        } else {
            let dst =
                maybe_detach(py, total, || map_rows(all, &it, src, &iv, total, (inverse, vectors), |x| x));
            dst.map(|d| to_numpy(py, d.into_flattened(), &out_shape))
        };
        let out = out.ok_or_else(|| errors::not_finite(src.as_flattened(), name))?;
        Ok(out?.unbind())
    }
}

/// The points (or, with `vectors`, the vectors) `v` mapped by the transforms `t` (or their
/// inverses), broadcast, each number rounded by `round`; `None` where one overflows. The
/// flags choose one of four loops here, so that no loop tests them per element.
fn map_rows<F: batch::Float>(
    t: &[DTransform],
    it: &Index,
    v: &[[f64; 3]],
    iv: &Index,
    total: usize,
    (inverse, vectors): (bool, bool),
    round: impl Fn(f64) -> F,
) -> Option<Vec<[F; 3]>> {
    let rows = Rows { t, it, v, iv, total };
    match (inverse, vectors) {
        (false, false) => rows.map(|t, [x, y, z]| t.transform_point(DPoint3::new(x, y, z)).to_array(), round),
        (false, true) => rows.map(|t, [x, y, z]| t.transform_vector(DVec3::new(x, y, z)).to_array(), round),
        (true, false) => {
            rows.map(|t, [x, y, z]| t.inverse().transform_point(DPoint3::new(x, y, z)).to_array(), round)
        }
        (true, true) => {
            rows.map(|t, [x, y, z]| t.inverse().transform_vector(DVec3::new(x, y, z)).to_array(), round)
        }
    }
}

/// The operands of [`map_rows`].
struct Rows<'a> {
    t: &'a [DTransform],
    it: &'a Index,
    v: &'a [[f64; 3]],
    iv: &'a Index,
    total: usize,
}

impl Rows<'_> {
    /// One of [`map_rows`]' loops (generic: each `f` gets its own).
    fn map<F: batch::Float>(
        &self,
        f: impl Fn(DTransform, [f64; 3]) -> [f64; 3],
        round: impl Fn(f64) -> F,
    ) -> Option<Vec<[F; 3]>> {
        batch::map2_finite(self.t, self.it, self.v, self.iv, self.total, |t, v| f(t, v).map(&round))
    }
}

/// `FloatOverflowError` unless every number of `out`, made from finite transforms, is finite
/// (a translation near the largest float may give coordinates beyond it).
fn finite_or_overflow(out: &[f64], what: &str) -> PyResult<()> {
    if batch::all_finite(out) {
        Ok(())
    } else {
        Err(errors::FloatOverflowError::new_err(format!("the {what} of these transforms overflow")))
    }
}

/// `t`, or its inverse.
#[inline(always)]
fn oriented(t: DTransform, inverse: bool) -> DTransform {
    if inverse { t.inverse() } else { t }
}

fn matrix_rows(t: &DTransform, inverse: bool) -> [[f64; 4]; 4] {
    if inverse { t.inverse_matrix().to_rows() } else { t.matrix().to_rows() }
}

#[pymethods]
impl Transform {
    /// ``Transform(matrix)`` is ``Transform.from_matrix(matrix)``: the affine maps as given.
    /// With ``normalize=True`` (scipy's ``RigidTransform`` default) each linear part is
    /// replaced by the nearest rotation, as ``Rotation.from_matrix`` does (a non-positive
    /// determinant is a ``NotRotationError``), giving rigid transforms. ``copy`` is scipy's
    /// and changes nothing: the matrices are always copied.
    ///
    /// >>> Transform([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]).apply([0, 0, 0])
    /// array([2., 0., 0.])
    /// >>> import numpy as np
    /// >>> Transform(np.diag([2.0, 2.0, 2.0, 1.0]), normalize=True).as_matrix()[0]
    /// array([1., 0., 0., 0.])
    #[new]
    #[pyo3(signature = (matrix, normalize = false, copy = true))]
    fn py_new(py: Python<'_>, matrix: &Bound<'_, PyAny>, normalize: bool, copy: bool) -> PyResult<Transform> {
        let _ = copy;
        if !normalize {
            return Transform::from_matrix(py, matrix);
        }
        let f = Floats::new(matrix, "matrix")?;
        let shape = batch_shape(f.shape(), &[4, 4], "matrix")?.to_vec();
        let data = f.finite_f64s("matrix")?;
        let t = crate::arrays::matrices::<4>(&data)
            .iter()
            .enumerate()
            .map(|(i, m)| {
                if m[3] != [0.0, 0.0, 0.0, 1.0] {
                    return Err(errors::not_affine_matrix(i));
                }
                let linear = [0, 1, 2].map(|r| [m[r][0], m[r][1], m[r][2]]);
                let q = qmath::from_rows(linear).map_err(|_| errors::not_rotation_matrix(i))?;
                rigid::transform((q, [m[0][3], m[1][3], m[2][3]]), i)
            })
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Transform::new(t, shape))
    }

    /// From 4×4 matrices, shape (4, 4) or (..., 4, 4), rows as printed (``m[row, col]``). The
    /// last row must be (0, 0, 0, 1) (``NotAffineError``) and the matrix invertible
    /// accurately (``SingularMatrixError``): the inverse is computed once, here.
    ///
    /// >>> import numpy as np
    /// >>> Transform.from_matrix(np.diag([2.0, 4.0, 8.0, 1.0])).inv().as_matrix().diagonal()
    /// array([0.5  , 0.25 , 0.125, 1.   ])
    /// >>> Transform.from_matrix(np.diag([1.0, 1.0, 0.0, 1.0]))
    /// Traceback (most recent call last):
    /// ...
    /// frames3d.SingularMatrixError: matrix 0: matrix is singular
    #[staticmethod]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>) -> PyResult<Transform> {
        let (t, shape) = Transform::read_matrices(py, matrix, "matrix")?.map_err(|(i, e)| match e {
            // scipy's words, which ported code matches.
            frames3d::Error::NotAffine => errors::not_affine_matrix(i),
            _ => errors::library(e, &format!("matrix {i}")),
        })?;
        Ok(Transform::new(t, shape))
    }

    /// The rigid transforms ``p ↦ R p + t``: rotate first, then translate, as scipy's
    /// ``RigidTransform.from_components``. Either may be omitted; shapes broadcast.
    ///
    /// >>> Transform.from_components(translation=[1, 2, 3]).apply([0, 0, 0])
    /// array([1., 2., 3.])
    #[staticmethod]
    #[pyo3(signature = (translation = None, rotation = None))]
    fn from_components(
        translation: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Rotation>,
    ) -> PyResult<Transform> {
        let (d, ds): (Vec<[f64; 3]>, Vec<usize>) = match translation {
            Some(t) if !t.is_none() => {
                let f = Floats::new(t, "translation")?;
                let s = batch_shape(f.shape(), &[3], "translation")?.to_vec();
                (f.f64s().as_chunks::<3>().0.to_vec(), s)
            }
            _ => (vec![[0.0; 3]], Vec::new()),
        };
        let identity = Rotation::one(crate::qmath::IDENTITY);
        let r = rotation.unwrap_or(&identity);
        let shape = broadcast_shapes(&ds, &r.shape, "translations and rotations")?;
        let (id, ir) = (Index::new(&ds, &shape), Index::new(&r.shape, &shape));
        let total: usize = shape.iter().product();
        let t = batch::try_each(total, |k| {
            let [x, y, z] = d[id.at(k)];
            DTransform::try_from_rotation_translation(crate::qmath::dq(r.q[ir.at(k)]), DVec3::new(x, y, z))
        })
        .map_err(|(k, e)| errors::library(e, &format!("transform {k}")))?;
        Ok(Transform::new(t, shape))
    }

    /// The rotation by ``angle`` about the line through ``point`` along ``axis``: the
    /// lecture's ``T(p0) R T(−p0)``, formed in closed form with its exact inverse. A zero axis
    /// raises ``DegenerateError``.
    ///
    /// >>> t = Transform.rotation_about([1, 2, 3], 45, [4, 5, 6], degrees=True)
    /// >>> t.apply([5, 7, 9]).round(12)  # a point on the axis stays put
    /// array([5., 7., 9.])
    #[staticmethod]
    #[pyo3(signature = (axis, angle, point, degrees = false))]
    fn rotation_about(axis: [f64; 3], angle: f64, point: [f64; 3], degrees: bool) -> PyResult<Transform> {
        let angle = if degrees { angle.to_radians() } else { angle };
        let [x, y, z] = axis;
        let [px, py, pz] = point;
        DTransform::try_rotation_about(DVec3::new(x, y, z), angle, DPoint3::new(px, py, pz))
            .map(Transform::one_of)
            .map_err(|e| errors::library(e, ""))
    }

    /// Pure translations, shape (3,) or (..., 3) (scipy's ``RigidTransform.from_translation``).
    ///
    /// >>> Transform.from_translation([[1, 0, 0], [0, 1, 0]]).shape
    /// (2,)
    #[staticmethod]
    fn from_translation(translation: &Bound<'_, PyAny>) -> PyResult<Transform> {
        Transform::from_components(Some(translation), None)
    }

    /// Pure rotations (scipy's ``RigidTransform.from_rotation``).
    ///
    /// >>> Transform.from_rotation(Rotation.from_euler("z", 90, degrees=True)).apply([1, 0, 0]).round(12) + 0.0
    /// array([0., 1., 0.])
    #[staticmethod]
    fn from_rotation(rotation: &Bound<'_, PyAny>) -> PyResult<Transform> {
        let rotation = rotation
            .cast::<Rotation>()
            .map_err(|_| PyTypeError::new_err("Expected `rotation` to be a `Rotation` instance."))?
            .try_borrow()?;
        Transform::from_components(None, Some(&rotation))
    }

    /// The translations and the rotations of rigid transforms, ``(translation, Rotation)``
    /// (scipy's ``RigidTransform.as_components``): ``p ↦ R p + t``. A linear part that is not
    /// a rotation (orthonormal to scipy's tolerance, determinant positive) raises
    /// ``NotRotationError``.
    ///
    /// >>> t, r = Transform.from_components([1, 2, 3], Rotation.from_euler("x", 30, degrees=True)).as_components()
    /// >>> t, r.as_euler("xyz", degrees=True).round(9)
    /// (array([1., 2., 3.]), array([30.,  0.,  0.]))
    fn as_components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let rotation = self.rotation()?;
        PyTuple::new(py, [self.translation(py)?, rotation.into_pyobject(py)?.into_any()])
    }

    /// The rotations of rigid transforms (scipy's ``RigidTransform.rotation``); one that is
    /// not rigid raises ``NotRotationError``.
    ///
    /// >>> Transform.from_rotation(Rotation.from_rotvec([0, 0, 1])).rotation.as_rotvec().round(12)
    /// array([0., 0., 1.])
    #[getter]
    fn rotation(&self) -> PyResult<Rotation> {
        let q = self.each_rigid(|(q, _)| q)?;
        Ok(Rotation { q, shape: self.shape.clone(), f32: false })
    }

    /// Rigid transforms from exponential coordinates ``[ω, ρ]``, shape (6,) or (..., 6): the
    /// rotation of the rotation vector ``ω`` and the translation ``V(ω) ρ`` (the exponential
    /// of the twist, as scipy's ``RigidTransform.from_exp_coords``).
    ///
    /// >>> t = Transform.from_exp_coords([0, 0, np.pi / 2, 1, 0, 0])  # a quarter of a screw
    /// >>> bool(np.allclose(t.apply([0, 0, 0]), [2 / np.pi, 2 / np.pi, 0]))
    /// True
    #[staticmethod]
    fn from_exp_coords(exp_coords: &Bound<'_, PyAny>) -> PyResult<Transform> {
        Transform::from_rigid_rows::<6>(exp_coords, "exp_coords", rigid::from_exp)
    }

    /// The exponential coordinates ``[ω, ρ]`` of rigid transforms, shape (6,) or (..., 6)
    /// (``ω`` of angle at most π).
    ///
    /// >>> t = Transform.from_exp_coords([0.1, 0.2, 0.3, 1, 2, 3])
    /// >>> t.as_exp_coords().round(12)
    /// array([0.1, 0.2, 0.3, 1. , 2. , 3. ])
    fn as_exp_coords<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let out = self.each_rigid(rigid::to_exp)?;
        finite_or_overflow(out.as_flattened(), "exponential coordinates")?;
        to_numpy(py, out.into_flattened(), &self.out_shape(&[6]))
    }

    /// Rigid transforms from dual quaternions ``[real, dual]``, shape (8,) or (..., 8), each
    /// part ``[x, y, z, w]`` (``[w, x, y, z]`` with ``scalar_first=True``); made unit first, as
    /// scipy does.
    ///
    /// >>> Transform.from_dual_quat([0, 0, 0, 1, 0.5, 1, 1.5, 0]).translation
    /// array([1., 2., 3.])
    #[staticmethod]
    #[pyo3(signature = (dual_quat, *, scalar_first = false))]
    fn from_dual_quat(dual_quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Transform> {
        Transform::from_rigid_rows::<8>(dual_quat, "dual_quat", |d| rigid::from_dual(d, scalar_first))
    }

    /// The unit dual quaternions ``[q, ½ (t, 0) q]`` of rigid transforms, shape (8,) or
    /// (..., 8).
    ///
    /// >>> Transform.from_translation([1, 2, 3]).as_dual_quat()
    /// array([0. , 0. , 0. , 1. , 0.5, 1. , 1.5, 0. ])
    #[pyo3(signature = (*, scalar_first = false))]
    fn as_dual_quat<'py>(&self, py: Python<'py>, scalar_first: bool) -> PyResult<Bound<'py, PyAny>> {
        let out = self.each_rigid(|m| rigid::to_dual(m, scalar_first))?;
        finite_or_overflow(out.as_flattened(), "dual quaternions")?;
        to_numpy(py, out.into_flattened(), &self.out_shape(&[8]))
    }

    /// ``t ** n``: the rigid motion along the same screw ``n`` times as far (the exponential
    /// coordinates scaled); ``-1`` is the exact inverse, ``0`` the identity.
    ///
    /// >>> (Transform.from_translation([1, 2, 3]) ** 2).translation
    /// array([2., 4., 6.])
    fn __pow__(&self, n: &Bound<'_, PyAny>, modulus: Option<&Bound<'_, PyAny>>) -> PyResult<Transform> {
        let n = crate::arrays::exponent(n, modulus, "transforms")?;
        if n == 1.0 {
            return Ok(self.clone());
        }
        if n == -1.0 {
            return Ok(self.inv());
        }
        if n == 0.0 {
            return Ok(Transform::new(vec![DTransform::IDENTITY; self.t.len()], self.shape.clone()));
        }
        let parts = self.each_rigid(|m| rigid::power(m, n))?;
        let t = parts.into_iter().enumerate().map(|(i, m)| rigid::transform(m, i));
        Ok(Transform::new(t.collect::<PyResult<_>>()?, self.shape.clone()))
    }

    /// Joins transforms along the first axis (a single one counts as one), as scipy's
    /// ``RigidTransform.concatenate``.
    ///
    /// >>> Transform.concatenate([Transform.identity(), Transform.identity(2)]).shape
    /// (3,)
    #[staticmethod]
    fn concatenate(transforms: &Bound<'_, PyAny>) -> PyResult<Transform> {
        let list = crate::arrays::instances::<Transform>(transforms, "Transform")?;
        let list = list.iter().map(|t| t.try_borrow()).collect::<Result<Vec<_>, _>>()?;
        let shape = crate::arrays::concatenated_shape(list.iter().map(|t| t.shape.as_slice()), "transforms")?;
        let t: Vec<DTransform> = list.iter().flat_map(|t| (0..t.t.len()).map(|i| t.at(i))).collect();
        Ok(Transform::new(t, shape))
    }

    /// The mean of rigid transforms: the mean of their rotations (as ``Rotation.mean``) and
    /// the weighted mean of their translations, over all of them or along ``axis``.
    ///
    /// >>> Transform.from_translation([[0, 0, 0], [2, 4, 6]]).mean().translation
    /// array([1., 2., 3.])
    #[pyo3(signature = (weights = None, axis = None))]
    fn mean(
        &self,
        weights: Option<&Bound<'_, PyAny>>,
        axis: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Transform> {
        let (means, shape) = crate::mean::mean_rigid(&self.each_rigid(|m| m)?, &self.shape, weights, axis)?;
        let t = means.into_iter().enumerate().map(|(i, m)| rigid::transform(m, i));
        Ok(Transform::new(t.collect::<PyResult<_>>()?, shape))
    }

    /// The identity: one, ``num`` of them, or an array of ``shape``.
    ///
    /// >>> Transform.identity(2).shape
    /// (2,)
    #[staticmethod]
    #[pyo3(signature = (num = None, *, shape = None))]
    fn identity(num: Option<usize>, shape: Option<&Bound<'_, PyAny>>) -> PyResult<Transform> {
        let shape = crate::arrays::num_or_shape(num, shape, "and")?;
        Ok(Transform::new(vec![DTransform::IDENTITY; shape.iter().product()], shape))
    }

    /// Transforms points (shape (3,) or (..., 3)); ``inverse=True`` applies the exact
    /// inverses. Shapes broadcast; the result has the points' dtype.
    ///
    /// >>> Transform.from_components([1, 0, 0]).apply([[0, 0, 0], [1, 1, 1]], inverse=True)
    /// array([[-1.,  0.,  0.],
    ///        [ 0.,  1.,  1.]])
    #[pyo3(signature = (points, inverse = false))]
    fn apply(&self, py: Python<'_>, points: &Bound<'_, PyAny>, inverse: bool) -> PyResult<Py<PyAny>> {
        self.apply_with(py, points, inverse, false)
    }

    /// Transforms vectors (differences of points): the linear part only, no translation.
    ///
    /// >>> Transform.from_components([1, 0, 0]).apply_vectors([0, 0, 1])
    /// array([0., 0., 1.])
    #[pyo3(signature = (vectors, inverse = false))]
    fn apply_vectors(
        &self,
        py: Python<'_>,
        vectors: &Bound<'_, PyAny>,
        inverse: bool,
    ) -> PyResult<Py<PyAny>> {
        self.apply_with(py, vectors, inverse, true)
    }

    /// The 4×4 matrices, shape (4, 4) or (..., 4, 4), rows as printed; ``inverse=True`` for
    /// the inverses' matrices.
    ///
    /// >>> Transform.from_components([1, 2, 3]).as_matrix()[:3, 3]
    /// array([1., 2., 3.])
    #[pyo3(signature = (inverse = false))]
    fn as_matrix<'py>(&self, py: Python<'py>, inverse: bool) -> PyResult<Bound<'py, PyAny>> {
        let (t, inverse) = (&self.t, inverse != self.inverted);
        let rows = maybe_detach(py, t.len(), || batch::map(t, |t| matrix_rows(&t, inverse)));
        to_numpy(py, rows.into_flattened().into_flattened(), &self.out_shape(&[4, 4]))
    }

    /// The translations (the last column), shape (3,) or (..., 3).
    ///
    /// >>> Transform.from_components([1, 2, 3]).translation
    /// array([1., 2., 3.])
    #[getter]
    fn translation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let d = batch::map(&self.t, |t| {
            let r = matrix_rows(&t, self.inverted);
            [r[0][3], r[1][3], r[2][3]]
        });
        to_numpy(py, d.into_flattened(), &self.out_shape(&[3]))
    }

    /// The exact inverses: the same batch, each transform's matrix and inverse swapped (no
    /// copy, whatever the size).
    ///
    /// >>> t = Transform.from_components([1, 2, 3])
    /// >>> (t * t.inv()).as_matrix().round(12).tolist() == Transform.identity().as_matrix().tolist()
    /// True
    fn inv(&self) -> Transform {
        Transform { t: Arc::clone(&self.t), inverted: !self.inverted, shape: self.shape.clone() }
    }

    /// ``a * b`` applies ``b`` first, then ``a`` (shapes broadcast).
    ///
    /// >>> a, b = Transform.from_components([1, 0, 0]), Transform.from_components([0, 1, 0])
    /// >>> (a * b).apply([0, 0, 0])
    /// array([1., 1., 0.])
    fn __mul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let Ok(other) = other.cast::<Transform>() else {
            return Ok(py.NotImplemented());
        };
        let other = &*other.try_borrow()?;
        let shape = broadcast_shapes(&self.shape, &other.shape, "transforms")?;
        let (ia, ib) = (Index::new(&self.shape, &shape), Index::new(&other.shape, &shape));
        let total: usize = shape.iter().product();
        let (sa, sb) = (self.inverted, other.inverted);
        let (t, ok) = maybe_detach(py, total, || {
            // Checked in the loop: the products are streamed past the caches.
            let ok = std::cell::Cell::new(true);
            let product = |a, b| {
                let p = oriented(a, sa) * oriented(b, sb);
                ok.set(ok.get() & p.is_finite());
                p
            };
            (batch::map2(&self.t, &ia, &other.t, &ib, total, product), ok.get())
        });
        if !ok {
            // The operands are finite (each transform is checked where it is made).
            return Err(errors::FloatOverflowError::new_err(
                "the products of these transforms overflow (a translation beyond the largest float)",
            ));
        }
        Ok(Transform::new(t, shape).into_pyobject(py)?.into_any().unbind())
    }

    /// The transforms selected by a numpy index.
    ///
    /// >>> Transform.identity(5)[1:3].shape
    /// (2,)
    fn __getitem__(&self, py: Python<'_>, index: &Bound<'_, PyAny>) -> PyResult<Transform> {
        if self.shape.is_empty() {
            return Err(PyTypeError::new_err("Single transform is not subscriptable."));
        }
        let (picked, shape) = numpy_index(py, &self.shape, index)?;
        let t = batch::map(&picked, |i| self.t[i]);
        Ok(Transform { t: Arc::new(t), inverted: self.inverted, shape })
    }

    /// Replaces the transforms a numpy index selects with ``value``'s, broadcast to the
    /// selection as numpy assigns (scipy's ``RigidTransform.__setitem__``). A batch that
    /// shares its storage with another (``t.inv()`` shares ``t``'s) is copied first, so only
    /// this one changes.
    ///
    /// >>> t = Transform.identity(3)
    /// >>> t[0] = Transform.from_translation([9, 9, 9])
    /// >>> t.translation
    /// array([[9., 9., 9.],
    ///        [0., 0., 0.],
    ///        [0., 0., 0.]])
    fn __setitem__(
        slf: &Bound<'_, Self>,
        index: &Bound<'_, PyAny>,
        value: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let (shape, inverted) = {
            let t = slf.try_borrow()?;
            (t.shape.clone(), t.inverted)
        };
        if shape.is_empty() {
            return Err(PyTypeError::new_err("Single transform is not subscriptable."));
        }
        let value = value
            .cast::<Transform>()
            .map_err(|_| PyTypeError::new_err("value must be a Transform object"))?;
        // Stored the way this batch stores its elements (each exact: an inverse is a swap).
        let (src, src_shape) = {
            let v = value.try_borrow()?;
            ((0..v.t.len()).map(|i| oriented(v.at(i), inverted)).collect::<Vec<_>>(), v.shape.clone())
        };
        let plan = crate::indexing::Assignment::new(slf.py(), &shape, index, &src_shape)?;
        let mut t = slf.try_borrow_mut()?;
        plan.write(Arc::make_mut(&mut t.t).as_mut_slice(), &src);
        Ok(())
    }

    /// The number of transforms along the first axis; a single one has no length.
    ///
    /// >>> len(Transform.identity(3))
    /// 3
    fn __len__(&self) -> PyResult<usize> {
        self.shape.first().copied().ok_or_else(|| PyTypeError::new_err("Single transform has no len()."))
    }

    /// Whether this is one transform (not a batch).
    ///
    /// >>> Transform.identity().single
    /// True
    #[getter]
    fn single(&self) -> bool {
        self.shape.is_empty()
    }

    /// The batch shape: ``()`` for one transform.
    ///
    /// >>> Transform.identity(shape=(2, 2)).shape
    /// (2, 2)
    #[getter]
    fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.shape)
    }

    fn __repr__(&self) -> String {
        if self.shape.is_empty() {
            format!("Transform.from_matrix({:?})", self.at(0).matrix().to_rows())
        } else {
            format!("<Transform of shape {}>", shape_text(&self.shape))
        }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let m = slf.try_borrow()?.as_matrix(py, false)?;
        let ctor = py.get_type::<Transform>().getattr("from_matrix")?;
        PyTuple::new(py, [ctor, PyTuple::new(py, [m])?.into_any()])
    }
}
