"""OpenGL 1.x's matrix calls, bit for bit with Mesa: ``Context`` and the GL enums.

>>> from frames3d import gl
>>> ctx = gl.Context()
>>> ctx.rotate(90, 0, 0, 1)
>>> ctx.current_matrix()[0, 1]
np.float32(-1.0)
"""

from frames3d._frames3d import gl as _gl

Context = _gl.Context
NO_ERROR = _gl.NO_ERROR
INVALID_ENUM = _gl.INVALID_ENUM
INVALID_VALUE = _gl.INVALID_VALUE
STACK_OVERFLOW = _gl.STACK_OVERFLOW
STACK_UNDERFLOW = _gl.STACK_UNDERFLOW
MODELVIEW = _gl.MODELVIEW
PROJECTION = _gl.PROJECTION
TEXTURE = _gl.TEXTURE

__all__ = [
    "Context",
    "INVALID_ENUM",
    "INVALID_VALUE",
    "MODELVIEW",
    "NO_ERROR",
    "PROJECTION",
    "STACK_OVERFLOW",
    "STACK_UNDERFLOW",
    "TEXTURE",
]
