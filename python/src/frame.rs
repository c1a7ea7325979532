//! `frames3d.Frame`, the lecture's frame (a basis and an origin) and change of frames, and
//! `alignment_factors`, the lecture's five-factor rotation about an arbitrary axis.

use frames3d::axis::AxisAlignment;
use frames3d::{DFrame, DPoint3, DVec3};
use pyo3::prelude::*;

use crate::arrays::{Floats, batch_shape, to_numpy};
use crate::batch;
use crate::errors;
use crate::rotation::maybe_detach;
use crate::transform::Transform;

/// A frame: three independent basis vectors ``u1, u2, u3`` and an origin ``q0``, all in the
/// parent's coordinates (the lecture's ``M``). ``point(b)`` is the point of local coordinates
/// ``b`` (``a = Mᵀ b``), ``point_coordinates(p)`` the local coordinates of a parent point
/// (``b = (Mᵀ)⁻¹ a``), with the exact inverse; ``vector`` and ``vector_coordinates`` the same
/// for vectors, which the origin does not move.
///
/// >>> from frames3d import Frame
/// >>> f = Frame([0, 1, 0], [-1, 0, 0], [0, 0, 1], origin=[1, 2, 3])
/// >>> f.point([1, 0, 0])
/// array([1., 3., 3.])
/// >>> f.point_coordinates([1, 3, 3])
/// array([1., 0., 0.])
/// >>> f.vector([1, 0, 0])
/// array([0., 1., 0.])
#[pyclass(module = "frames3d", frozen)]
pub struct Frame {
    frame: DFrame,
}

fn vec3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; 3]> {
    let f = Floats::new(obj, name)?;
    if f.shape() != [3] {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "Expected `{name}` to have shape (3,), got {}",
            crate::arrays::shape_text(f.shape())
        )));
    }
    let d = f.f64s();
    Ok([d[0], d[1], d[2]])
}

impl Frame {
    /// `f` on each of a batch of 3-vectors, the output of the input's shape.
    fn each(
        &self,
        py: Python<'_>,
        obj: &Bound<'_, PyAny>,
        name: &str,
        f: impl Fn(&DFrame, [f64; 3]) -> [f64; 3] + Sync,
    ) -> PyResult<Py<PyAny>> {
        let input = Floats::new(obj, name)?;
        let shape = input.shape().to_vec();
        batch_shape(&shape, &[3], name)?;
        let data = input.f64s();
        let (chunks, _) = data.as_chunks::<3>();
        let frame = &self.frame;
        let out = maybe_detach(py, chunks.len(), || batch::map_finite(chunks, |c| f(frame, c)));
        let out = out.ok_or_else(|| errors::not_finite(&data, name))?;
        Ok(to_numpy(py, out.into_flattened(), &shape)?.unbind())
    }
}

#[pymethods]
impl Frame {
    /// The frame of basis ``u1, u2, u3`` at ``origin`` (default the parent's origin). A
    /// dependent basis raises ``DegenerateError``.
    ///
    /// >>> Frame([1, 0, 0], [0, 1, 0], [1, 1, 0])
    /// Traceback (most recent call last):
    /// ...
    /// frames3d.DegenerateError: the basis vectors are linearly dependent
    #[new]
    #[pyo3(signature = (u1, u2, u3, origin = None))]
    fn new(
        u1: &Bound<'_, PyAny>,
        u2: &Bound<'_, PyAny>,
        u3: &Bound<'_, PyAny>,
        origin: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Frame> {
        let [a, b, c] =
            [vec3(u1, "u1")?, vec3(u2, "u2")?, vec3(u3, "u3")?].map(|[x, y, z]| DVec3::new(x, y, z));
        let [x, y, z] = match origin {
            Some(o) if !o.is_none() => vec3(o, "origin")?,
            _ => [0.0; 3],
        };
        let frame = DFrame::try_new(a, b, c, DPoint3::new(x, y, z)).map_err(|e| errors::library(e, ""))?;
        Ok(Frame { frame })
    }

    /// The frame in which a (single) transform maps local coordinates to the parent's: its
    /// linear part's columns and where it takes the origin.
    ///
    /// >>> from frames3d import Transform
    /// >>> Frame.from_transform(Transform.from_components([1, 2, 3])).origin
    /// array([1., 2., 3.])
    #[staticmethod]
    fn from_transform(t: &Transform) -> PyResult<Frame> {
        let t =
            t.one().ok_or_else(|| pyo3::exceptions::PyValueError::new_err("Expected a single transform"))?;
        Ok(Frame { frame: DFrame::from_transform(&t) })
    }

    /// The origin ``q0``, in the parent's coordinates.
    ///
    /// >>> Frame([1, 0, 0], [0, 1, 0], [0, 0, 1], [4, 5, 6]).origin
    /// array([4., 5., 6.])
    #[getter]
    fn origin<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_numpy(py, self.frame.origin().to_array().to_vec(), &[3])
    }

    /// The lecture's 4×4 matrix ``M``: rows ``(u1, 0)``, ``(u2, 0)``, ``(u3, 0)``,
    /// ``(q0, 1)``, so that parent coordinates are ``a = Mᵀ b``.
    ///
    /// >>> Frame([0, 1, 0], [-1, 0, 0], [0, 0, 1], [1, 2, 3]).matrix()[3]
    /// array([1., 2., 3., 1.])
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_numpy(py, self.frame.matrix().to_rows().into_iter().flatten().collect(), &[4, 4])
    }

    /// The points (shape (3,) or (..., 3)) of local coordinates ``b``.
    ///
    /// >>> Frame([2, 0, 0], [0, 2, 0], [0, 0, 2]).point([[1, 1, 1], [0, 0, 1]])
    /// array([[2., 2., 2.],
    ///        [0., 0., 2.]])
    fn point(&self, py: Python<'_>, b: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.each(py, b, "b", |f, c| f.point(c).to_array())
    }

    /// The local coordinates of points given in the parent's coordinates (the exact inverse).
    ///
    /// >>> Frame([2, 0, 0], [0, 2, 0], [0, 0, 2]).point_coordinates([2, 2, 2])
    /// array([1., 1., 1.])
    fn point_coordinates(&self, py: Python<'_>, p: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.each(py, p, "p", |f, [x, y, z]| f.point_coordinates(DPoint3::new(x, y, z)))
    }

    /// The vectors of local coordinates ``b`` (the origin does not move them).
    ///
    /// >>> Frame([2, 0, 0], [0, 2, 0], [0, 0, 2], [5, 5, 5]).vector([1, 0, 0])
    /// array([2., 0., 0.])
    fn vector(&self, py: Python<'_>, b: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.each(py, b, "b", |f, c| f.vector(c).to_array())
    }

    /// The local coordinates of vectors given in the parent's coordinates.
    ///
    /// >>> Frame([2, 0, 0], [0, 2, 0], [0, 0, 2], [5, 5, 5]).vector_coordinates([2, 0, 0])
    /// array([1., 0., 0.])
    fn vector_coordinates(&self, py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.each(py, v, "v", |f, [x, y, z]| f.vector_coordinates(DVec3::new(x, y, z)))
    }

    /// The transform from local to parent coordinates (with its exact inverse).
    ///
    /// >>> Frame([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0]).to_parent().apply([0, 0, 0])
    /// array([1., 0., 0.])
    fn to_parent(&self) -> Transform {
        Transform::one_of(self.frame.to_parent())
    }

    fn __repr__(&self) -> String {
        let m = self.frame.matrix().to_rows();
        let col = |j: usize| format!("[{}, {}, {}]", m[0][j], m[1][j], m[2][j]);
        format!("Frame({}, {}, {}, origin={})", col(0), col(1), col(2), col(3))
    }
}

/// The lecture's rotation by ``angle`` about the axis through the origin, as its five
/// factors ``[Rx(−θx), Ry(−θy), Rz(θ), Ry(θy), Rx(θx)]`` (leftmost first, 4×4 each, shape
/// (5, 4, 4)): the two alignments take the axis onto z, ``Rz`` turns, the inverses take it
/// back. The lecture prints ``Ry(θy)`` with its signs swapped; these are the right ones. A
/// zero axis raises ``DegenerateError``.
///
/// >>> import numpy as np
/// >>> from frames3d import alignment_factors, Rotation
/// >>> f = alignment_factors([1, 2, 3], 45, degrees=True)
/// >>> product = f[0] @ f[1] @ f[2] @ f[3] @ f[4]
/// >>> r = Rotation.from_axis_angle([1, 2, 3], 45, degrees=True)
/// >>> bool(np.allclose(product[:3, :3], r.as_matrix(), atol=1e-15))
/// True
#[pyfunction]
#[pyo3(signature = (axis, angle, degrees = false))]
pub fn alignment_factors<'py>(
    py: Python<'py>,
    axis: &Bound<'py, PyAny>,
    angle: f64,
    degrees: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let [x, y, z] = vec3(axis, "axis")?;
    if !angle.is_finite() {
        return Err(errors::NonFiniteError::new_err("the angle is not finite"));
    }
    let a = AxisAlignment::try_new(DVec3::new(x, y, z)).map_err(|e| errors::library(e, "axis"))?;
    let angle = if degrees { angle.to_radians() } else { angle };
    let flat: Vec<f64> = a.factors(angle).iter().flat_map(|m| m.to_rows().into_iter().flatten()).collect();
    to_numpy(py, flat, &[5, 4, 4])
}
