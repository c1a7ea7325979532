//! `frames3d.gl.Context`: OpenGL 1.x's matrix state (frames3d-gl), bit for bit with Mesa.
//! A call that fails raises `GLError` and records the error for `get_error`, as the Rust
//! context returns `Err` and records it; the state is unchanged.

use frames3d_gl::{Context as GlContext, MatrixMode};
use pyo3::prelude::*;

use crate::arrays::{Floats, to_numpy};
use crate::errors;

/// OpenGL's matrix stacks and calls, computed in float32 exactly as Mesa computes them.
///
/// >>> from frames3d import gl
/// >>> ctx = gl.Context()
/// >>> ctx.translate(4, 5, 6); ctx.rotate(45, 1, 2, 3); ctx.translate(-4, -5, -6)
/// >>> ctx.current_matrix().dtype
/// dtype('float32')
/// >>> ctx.pop_matrix()
/// Traceback (most recent call last):
/// ...
/// frames3d.GLError: GL_STACK_UNDERFLOW
/// >>> hex(ctx.get_error())
/// '0x504'
#[pyclass(module = "frames3d.gl", name = "Context")]
pub struct Context {
    ctx: GlContext,
}

fn check(py: Python<'_>, r: Result<(), frames3d_gl::GlError>) -> PyResult<()> {
    r.map_err(|e| errors::gl(py, e))
}

fn mode_of(ctx: &GlContext, mode: Option<u32>) -> PyResult<MatrixMode> {
    match mode {
        None => Ok(ctx.current_mode()),
        Some(m) => MatrixMode::from_enum(m).ok_or_else(|| {
            errors::GLError::new_err(format!("GL_INVALID_ENUM: {m:#x} names no matrix stack"))
        }),
    }
}

/// A 4×4 matrix given as rows (shape (4, 4)) into OpenGL's column-major order.
fn column_major(m: &Bound<'_, PyAny>) -> PyResult<[f64; 16]> {
    let f = Floats::new(m, "m")?;
    if f.shape() != [4, 4] {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "Expected `m` to have shape (4, 4), got {}",
            crate::arrays::shape_text(f.shape())
        )));
    }
    let r = f.f64s();
    let mut out = [0.0; 16];
    for row in 0..4 {
        for col in 0..4 {
            out[col * 4 + row] = r[row * 4 + col];
        }
    }
    Ok(out)
}

fn rows_array<'py>(py: Python<'py>, cols: [f32; 16]) -> PyResult<Bound<'py, PyAny>> {
    let mut rows = vec![0.0f32; 16];
    for row in 0..4 {
        for col in 0..4 {
            rows[row * 4 + col] = cols[col * 4 + row];
        }
    }
    to_numpy(py, rows, &[4, 4])
}

#[pymethods]
impl Context {
    /// A context as OpenGL starts: every stack holds the identity, mode ``MODELVIEW``.
    ///
    /// >>> from frames3d import gl
    /// >>> gl.Context().matrix_mode_enum() == gl.MODELVIEW
    /// True
    #[new]
    fn new() -> Self {
        Context { ctx: GlContext::new() }
    }

    /// ``glMatrixMode``: ``gl.MODELVIEW``, ``gl.PROJECTION``, ``gl.TEXTURE``, … (an
    /// unknown enum raises ``GLError`` ``GL_INVALID_ENUM``).
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.matrix_mode(gl.PROJECTION); ctx.matrix_mode_enum() == gl.PROJECTION
    /// True
    fn matrix_mode(&mut self, py: Python<'_>, mode: u32) -> PyResult<()> {
        check(py, self.ctx.matrix_mode(mode))
    }

    /// The current mode's enum.
    ///
    /// >>> from frames3d import gl
    /// >>> hex(gl.Context().matrix_mode_enum())
    /// '0x1700'
    fn matrix_mode_enum(&self) -> u32 {
        self.ctx.matrix_mode_enum()
    }

    /// ``glLoadIdentity``.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.scale(2, 2, 2); ctx.load_identity(); float(ctx.current_matrix()[0, 0])
    /// 1.0
    fn load_identity(&mut self) {
        self.ctx.load_identity();
    }

    /// ``glLoadMatrixd`` of a (4, 4) array given as rows (as the lecture prints matrices).
    ///
    /// >>> import numpy as np; from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.load_matrix(np.diag([1.0, 2.0, 3.0, 1.0])); ctx.current_matrix().diagonal()
    /// array([1., 2., 3., 1.], dtype=float32)
    fn load_matrix(&mut self, m: &Bound<'_, PyAny>) -> PyResult<()> {
        self.ctx.load_matrix_d(&column_major(m)?);
        Ok(())
    }

    /// ``glMultMatrixd`` of a (4, 4) array given as rows: current = current · m.
    ///
    /// >>> import numpy as np; from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.mult_matrix(np.diag([2.0, 2.0, 2.0, 1.0])); float(ctx.current_matrix()[1, 1])
    /// 2.0
    fn mult_matrix(&mut self, m: &Bound<'_, PyAny>) -> PyResult<()> {
        self.ctx.mult_matrix_d(&column_major(m)?);
        Ok(())
    }

    /// ``glTranslatef``.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.translate(1, 2, 3); ctx.current_matrix()[:3, 3]
    /// array([1., 2., 3.], dtype=float32)
    fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.ctx.translate(x, y, z);
    }

    /// ``glRotatef``: degrees, about the axis (x, y, z), Mesa's arithmetic.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.rotate(90, 0, 0, 1); ctx.current_matrix()[:2, :2]
    /// array([[-4.371139e-08, -1.000000e+00],
    ///        [ 1.000000e+00, -4.371139e-08]], dtype=float32)
    fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.ctx.rotate(angle, x, y, z);
    }

    /// ``glScalef``.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.scale(1, 2, 3); ctx.current_matrix().diagonal()
    /// array([1., 2., 3., 1.], dtype=float32)
    fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.ctx.scale(x, y, z);
    }

    /// ``glPushMatrix``: ``GLError`` ``GL_STACK_OVERFLOW`` when the stack is full.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.push_matrix(); ctx.stack_depth()
    /// 2
    fn push_matrix(&mut self, py: Python<'_>) -> PyResult<()> {
        check(py, self.ctx.push_matrix())
    }

    /// ``glPopMatrix``: ``GLError`` ``GL_STACK_UNDERFLOW`` when the stack holds one matrix.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.push_matrix(); ctx.pop_matrix(); ctx.stack_depth()
    /// 1
    fn pop_matrix(&mut self, py: Python<'_>) -> PyResult<()> {
        check(py, self.ctx.pop_matrix())
    }

    /// ``glFrustum``; degenerate planes raise ``GLError`` ``GL_INVALID_VALUE``.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.frustum(-1, 1, -1, 1, 1, 10); float(ctx.current_matrix()[3, 2])
    /// -1.0
    fn frustum(
        &mut self,
        py: Python<'_>,
        left: f64,
        right: f64,
        bottom: f64,
        top: f64,
        near: f64,
        far: f64,
    ) -> PyResult<()> {
        check(py, self.ctx.frustum(left, right, bottom, top, near, far))
    }

    /// ``glOrtho``; degenerate planes raise ``GLError`` ``GL_INVALID_VALUE``.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.ortho(-2, 2, -2, 2, -1, 1); float(ctx.current_matrix()[0, 0])
    /// 0.5
    fn ortho(
        &mut self,
        py: Python<'_>,
        left: f64,
        right: f64,
        bottom: f64,
        top: f64,
        near: f64,
        far: f64,
    ) -> PyResult<()> {
        check(py, self.ctx.ortho(left, right, bottom, top, near, far))
    }

    /// ``gluPerspective`` (degrees), as GLU computes it.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.perspective(90, 1, 1, 10); float(ctx.current_matrix()[0, 0])
    /// 1.0
    fn perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        self.ctx.perspective(fovy, aspect, near, far);
    }

    /// ``gluLookAt``, as GLU computes it.
    ///
    /// >>> from frames3d import gl
    /// >>> ctx = gl.Context(); ctx.look_at([0, 0, 5], [0, 0, 0], [0, 1, 0]); float(ctx.current_matrix()[2, 3])
    /// -5.0
    fn look_at(&mut self, eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
        self.ctx.look_at(eye, center, up);
    }

    /// ``glGetError``: the pending error's code (``gl.NO_ERROR`` if none), then cleared.
    ///
    /// >>> from frames3d import gl
    /// >>> gl.Context().get_error() == gl.NO_ERROR
    /// True
    fn get_error(&mut self) -> u32 {
        self.ctx.get_error()
    }

    /// The top of a stack (the current one by default) as a float32 (4, 4) array, rows as
    /// printed (``m[row, col]``; ``.T.ravel()`` is what ``glGetFloatv`` writes).
    ///
    /// >>> from frames3d import gl
    /// >>> gl.Context().current_matrix(gl.PROJECTION).diagonal()
    /// array([1., 1., 1., 1.], dtype=float32)
    #[pyo3(signature = (mode = None))]
    fn current_matrix<'py>(&self, py: Python<'py>, mode: Option<u32>) -> PyResult<Bound<'py, PyAny>> {
        let m = mode_of(&self.ctx, mode)?;
        rows_array(py, self.ctx.get_matrix(m))
    }

    /// How many matrices a stack (the current one by default) holds.
    ///
    /// >>> from frames3d import gl
    /// >>> gl.Context().stack_depth(gl.PROJECTION)
    /// 1
    #[pyo3(signature = (mode = None))]
    fn stack_depth(&self, mode: Option<u32>) -> PyResult<usize> {
        Ok(self.ctx.stack_depth(mode_of(&self.ctx, mode)?))
    }
}

/// The `frames3d.gl` submodule: the context and the GL enums.
pub fn register(parent: &Bound<'_, PyModule>) -> PyResult<()> {
    let m = PyModule::new(parent.py(), "gl")?;
    m.add_class::<Context>()?;
    for (name, value) in [
        ("NO_ERROR", frames3d_gl::NO_ERROR),
        ("INVALID_ENUM", frames3d_gl::INVALID_ENUM),
        ("INVALID_VALUE", frames3d_gl::INVALID_VALUE),
        ("STACK_OVERFLOW", frames3d_gl::STACK_OVERFLOW),
        ("STACK_UNDERFLOW", frames3d_gl::STACK_UNDERFLOW),
        ("MODELVIEW", frames3d_gl::MODELVIEW),
        ("PROJECTION", frames3d_gl::PROJECTION),
        ("TEXTURE", frames3d_gl::TEXTURE),
    ] {
        m.add(name, value)?;
    }
    parent.add_submodule(&m)?;
    Ok(())
}
