//! The library's typed errors as Python exceptions, all subclasses of `ValueError` (so code
//! written for scipy, which raises `ValueError`, keeps working).

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(frames3d, Error, PyValueError, "Base class of frames3d's errors; a ValueError.");
create_exception!(
    frames3d,
    SingularMatrixError,
    Error,
    "The matrix has no inverse (it is singular, or too close to singular to invert accurately)."
);
create_exception!(
    frames3d,
    NotRotationError,
    Error,
    "The matrix or quaternion is not a rotation (non-positive determinant, not orthonormal, zero norm)."
);
create_exception!(
    frames3d,
    NotAffineError,
    Error,
    "The 4×4 matrix is not affine: its last row is not (0, 0, 0, 1)."
);
create_exception!(frames3d, NonFiniteError, Error, "An input is infinite or NaN.");
create_exception!(frames3d, FloatOverflowError, Error, "The inputs are finite, but the result overflows.");
create_exception!(
    frames3d,
    DegenerateError,
    Error,
    "A zero-length axis or vector, a zero scale, a dependent basis, degenerate projection parameters."
);
create_exception!(
    frames3d,
    GLError,
    Error,
    "An OpenGL error (GL_INVALID_VALUE, GL_STACK_OVERFLOW, …); `code` holds its GL enum value."
);

/// scipy's words for matrix `i` of a batch that is not a rotation (ported code matches them).
pub fn not_rotation_matrix(i: usize) -> PyErr {
    NotRotationError::new_err(format!(
        "Non-positive determinant (left-handed or null coordinate frame) in rotation matrix {i}"
    ))
}

/// scipy's words for transformation matrix `i` of a batch whose last row is not (0, 0, 0, 1).
pub fn not_affine_matrix(i: usize) -> PyErr {
    NotAffineError::new_err(format!(
        "Expected last row of transformation matrix {i} to be exactly [0, 0, 0, 1]"
    ))
}

/// Why a batch's results were not all finite: `NonFiniteError` if `input` (named `name`)
/// holds an infinity or a NaN, else `FloatOverflowError` (finite input, results beyond the
/// largest float).
pub fn not_finite<F: Copy + Into<f64>>(input: &[F], name: &str) -> PyErr {
    if input.iter().all(|&x| x.into().is_finite()) {
        FloatOverflowError::new_err(format!("the results for these `{name}` overflow"))
    } else {
        NonFiniteError::new_err(format!("Found non-finite values in `{name}`."))
    }
}

/// The Python exception for the library's error, its message prefixed by `context`.
pub fn library(e: frames3d::Error, context: &str) -> PyErr {
    use frames3d::Error as E;
    let text = if context.is_empty() { e.to_string() } else { format!("{context}: {e}") };
    match e {
        E::Singular => SingularMatrixError::new_err(text),
        E::NotRotation | E::ZeroQuaternion => NotRotationError::new_err(text),
        E::NotAffine => NotAffineError::new_err(text),
        E::NonFinite => NonFiniteError::new_err(text),
        E::Overflow => FloatOverflowError::new_err(text),
        _ => DegenerateError::new_err(text),
    }
}

/// The exception of an OpenGL error, with the GL name as message and `code` set.
pub fn gl(py: Python<'_>, e: frames3d_gl::GlError) -> PyErr {
    let err = GLError::new_err(e.name());
    let _ = err.value(py).setattr("code", e.code());
    err
}

/// Registers the exception classes in the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("SingularMatrixError", py.get_type::<SingularMatrixError>())?;
    m.add("NotRotationError", py.get_type::<NotRotationError>())?;
    m.add("NotAffineError", py.get_type::<NotAffineError>())?;
    m.add("NonFiniteError", py.get_type::<NonFiniteError>())?;
    m.add("FloatOverflowError", py.get_type::<FloatOverflowError>())?;
    m.add("DegenerateError", py.get_type::<DegenerateError>())?;
    m.add("GLError", py.get_type::<GLError>())?;
    Ok(())
}
