"""frames3d.gl against real OpenGL: the same calls through Mesa (the repository's oracle
`oracle/gl_replay.c`, given by FRAMES_GL_ORACLE) give the same matrices to the bit and the
same errors."""

import os
import subprocess

import numpy as np
import pytest

import frames3d
from frames3d import gl

ORACLE = os.environ.get("FRAMES_GL_ORACLE")
if not ORACLE:
    pytest.fail("FRAMES_GL_ORACLE must name the Mesa oracle (crates/frames3d-cli/tests/python.rs sets it)", pytrace=False)


def mesa(script):
    """The matrices (column-major float32) and error codes the oracle prints, in order."""
    out = subprocess.run([ORACLE], input=script, capture_output=True, text=True, check=True).stdout
    results = []
    for line in out.splitlines():
        parts = line.split()
        if parts[0] == "M":
            results.append(("M", np.array([np.float32(x) for x in parts[2:]], dtype=np.float32)))
        elif parts[0] == "E":
            results.append(("E", int(parts[1], 16)))
    return results


def f32(x):
    return repr(float(np.float32(x)))


def replay(calls):
    """Runs (name, args) calls on a Context, printing as the script does."""
    ctx = gl.Context()
    results = []
    for name, args in calls:
        if name == "print":
            # The oracle's `print` reads the matrix, then glGetError.
            results.append(("M", ctx.current_matrix().T.ravel()))
            results.append(("E", ctx.get_error()))
        elif name == "error":
            results.append(("E", ctx.get_error()))
        else:
            try:
                getattr(ctx, name)(*args)
            except frames3d.GLError as e:
                assert e.code in (gl.INVALID_VALUE, gl.STACK_OVERFLOW, gl.STACK_UNDERFLOW, gl.INVALID_ENUM)
    return results


def script_of(calls):
    words = {"translate": "translate", "rotate": "rotate", "scale": "scale", "push_matrix": "push",
             "pop_matrix": "pop", "load_identity": "identity", "frustum": "frustum", "ortho": "ortho",
             "perspective": "perspective", "print": "print", "error": "error"}
    lines = []
    for name, args in calls:
        if name == "matrix_mode":
            lines.append("mode " + {gl.MODELVIEW: "modelview", gl.PROJECTION: "projection"}[args[0]])
        elif name == "look_at":
            lines.append("lookat " + " ".join(repr(float(v)) for a in args for v in a))
        else:
            lines.append(" ".join([words[name]] + [f32(a) if name in ("translate", "rotate", "scale") else repr(float(a)) for a in args]))
    return "\n".join(lines) + "\n"


def assert_same(calls):
    want, got = mesa(script_of(calls)), replay(calls)
    assert len(want) == len(got)
    for (kw, w), (kg, g) in zip(want, got):
        assert kw == kg
        if kw == "M":
            np.testing.assert_array_equal(w.view(np.uint32), g.view(np.uint32))
        else:
            assert w == g


def test_the_lecture_example_bit_for_bit():
    assert_same([("translate", (4, 5, 6)), ("rotate", (45, 1, 2, 3)), ("translate", (-4, -5, -6)), ("print", ()), ("error", ())])


def test_errors_and_stacks_as_mesa():
    assert_same([("pop_matrix", ()), ("error", ()), ("print", ())] + [("push_matrix", ())] * 40 + [("error", ()), ("print", ())])
    assert_same([("frustum", (-1, 1, -1, 1, 0, 10)), ("error", ()), ("ortho", (1, 1, -1, 1, -1, 1)), ("error", ()), ("print", ())])


@pytest.mark.parametrize("seed", range(20))
def test_random_scripts_bit_for_bit(seed):
    g = np.random.default_rng(seed)
    calls = []
    for _ in range(30):
        k = g.integers(0, 11)
        mag = 10.0 ** g.uniform(-3, 3)
        if k == 0:
            calls.append(("translate", tuple(np.float32(g.standard_normal(3) * mag))))
        elif k == 1:
            calls.append(("rotate", (np.float32(g.uniform(-720, 720)),) + tuple(np.float32(g.standard_normal(3)))))
        elif k == 2:
            calls.append(("scale", tuple(np.float32(g.standard_normal(3) * mag))))
        elif k == 3:
            calls.append(("push_matrix", ()))
        elif k == 4:
            calls.append(("pop_matrix", ()))
        elif k == 5:
            calls.append(("frustum", (-1.0, 1.0, -0.75, 0.75, float(g.uniform(0.1, 2)), float(g.uniform(3, 100)))))
        elif k == 6:
            calls.append(("perspective", (float(g.uniform(10, 120)), float(g.uniform(0.5, 2)), 0.5, 50.0)))
        elif k == 7:
            calls.append(("look_at", (g.standard_normal(3) * 5, g.standard_normal(3), [0.0, 1.0, 0.0])))
        elif k == 8:
            calls.append(("matrix_mode", (int(g.choice([gl.MODELVIEW, gl.PROJECTION])),)))
        elif k == 9:
            calls.append(("ortho", tuple(float(x) for x in g.standard_normal(6) * 3)))
        else:
            calls.append(("load_identity", ()))
        calls += [("print", ()), ("error", ())]
    assert_same(calls)


def test_bad_arguments_are_value_errors_not_panics():
    ctx = gl.Context()
    with pytest.raises(ValueError, match=r"\(4, 4\)"):
        ctx.load_matrix(np.eye(3))
    with pytest.raises(frames3d.GLError) as e:
        ctx.matrix_mode(0)
    assert e.value.code == gl.INVALID_ENUM
    assert ctx.matrix_mode_enum() == gl.MODELVIEW
    with pytest.raises(frames3d.GLError, match="INVALID_ENUM"):
        ctx.current_matrix(0x1234)
