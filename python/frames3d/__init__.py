"""frames3d: 3-D coordinate frames and transformations on numpy arrays.

Rotations, rigid and affine transforms that carry their exact inverse, the change of frames
of the lecture "Coordinate Systems and Transformations", and OpenGL's matrix calls bit for
bit with Mesa (``frames3d.gl``). Batch-first with scipy's names: code written for
``scipy.spatial.transform.Rotation`` ports by changing the import.

>>> from frames3d import Rotation
>>> r = Rotation.from_euler("z", 90, degrees=True)
>>> r.apply([1.0, 0.0, 0.0]).round(12)
array([0., 1., 0.])
"""

from frames3d._frames3d import (
    DegenerateError,
    Error,
    FloatOverflowError,
    Frame,
    FrameGraph,
    GLError,
    GraphError,
    NonFiniteError,
    NotAffineError,
    NotConnectedError,
    NotRotationError,
    Rotation,
    RotationSpline,
    SingularMatrixError,
    Slerp,
    Transform,
    UnknownFrameError,
    alignment_factors,
    get_buffer_cache,
    get_num_threads,
    set_buffer_cache,
    set_num_threads,
)
from frames3d import gl

__version__ = "1.0.0"

__all__ = [
    "DegenerateError",
    "Error",
    "FloatOverflowError",
    "Frame",
    "FrameGraph",
    "GLError",
    "GraphError",
    "NonFiniteError",
    "NotAffineError",
    "NotConnectedError",
    "NotRotationError",
    "Rotation",
    "RotationSpline",
    "SingularMatrixError",
    "Slerp",
    "Transform",
    "UnknownFrameError",
    "alignment_factors",
    "get_buffer_cache",
    "get_num_threads",
    "gl",
    "set_buffer_cache",
    "set_num_threads",
]
