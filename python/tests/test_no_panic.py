"""Bad input of every kind — wrong shapes, dtypes, NaN, infinities, huge and tiny numbers,
empty arrays, strings, None — gives a Python exception of the documented kinds (ValueError and
its frames3d subclasses, TypeError, IndexError, KeyError), never a Rust panic
(pyo3's PanicException) and never a result holding NaN from finite input."""

import os
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from frames3d import Frame, FrameGraph, Rotation, RotationSpline, Slerp, Transform, alignment_factors, gl

EXPECTED = (ValueError, TypeError, IndexError, KeyError)

floats = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-310, 1e308, -1e308, 1.0, np.pi]),
)
shapes = st.lists(st.integers(0, 5), min_size=0, max_size=3).map(tuple)
arrays = st.one_of(
    st.builds(lambda s, v: np.full(s, v), shapes, floats),
    st.builds(lambda s, seed: np.random.default_rng(seed).standard_normal(s) * 10.0 ** np.random.default_rng(seed).uniform(-300, 300), shapes, st.integers(0, 2**32 - 1)),
    st.builds(lambda s: np.zeros(s, dtype=np.int32), shapes),
    st.builds(lambda s: np.ones(s, dtype=np.float32), shapes),
    st.just("text"),
    st.just(None),
    st.just([[1.0, 2.0], [3.0]]),
    st.just(np.array([1 + 2j, 3j])),
)

CALLS = [
    lambda a, b: Rotation.from_quat(a),
    lambda a, b: Rotation.from_quat(a, scalar_first=True),
    lambda a, b: Rotation.from_matrix(a),
    lambda a, b: Rotation.from_matrix(a, assume_valid=True),
    lambda a, b: Rotation.from_rotvec(a),
    lambda a, b: Rotation.from_euler("xyz", a),
    lambda a, b: Rotation.from_euler("Z", a, degrees=True),
    lambda a, b: Rotation.from_axis_angle(a, b),
    lambda a, b: Rotation.identity(2).apply(a),
    lambda a, b: Rotation.random(3, seed=1).apply(a, inverse=True),
    lambda a, b: Rotation.random(3, seed=1).slerp(Rotation.identity(), a),
    lambda a, b: Rotation.random(3, seed=1).mean(a),
    lambda a, b: Rotation.random(seed=1, shape=(2, 3)).mean(b, axis=1),
    lambda a, b: Rotation.from_davenport(a, "e", b),
    lambda a, b: Rotation.from_davenport([[1.0, 0, 0], [0, 1.0, 0]], "intrinsic", a, degrees=True),
    lambda a, b: Rotation.random(3, seed=1).as_davenport(a, "i", suppress_warnings=True),
    lambda a, b: Rotation.identity(shape=a),
    lambda a, b: Rotation.random(3, seed=1)[a],
    lambda a, b: Rotation.random(3, seed=1).__setitem__(a, Rotation.identity()),
    lambda a, b: Transform.identity(2).__setitem__(a, Transform.identity(3)),
    lambda a, b: Rotation.random(3, seed=1) ** a,
    lambda a, b: Rotation.align_vectors(a, b),
    lambda a, b: Rotation.align_vectors(a, a, b),
    lambda a, b: Slerp(a, Rotation.random(3, seed=2)),
    lambda a, b: RotationSpline(a, Rotation.random(3, seed=2)),
    lambda a, b: RotationSpline([0.0, 1.0, 2.5], Rotation.random(3, seed=2))(a, 2),
    lambda a, b: Slerp([0.0, 1.0, 2.0], Rotation.random(3, seed=2))(a),
    lambda a, b: Transform.from_matrix(a),
    lambda a, b: Transform.from_components(a, Rotation.identity()),
    lambda a, b: Transform.from_components([1.0, 2.0, 3.0]).apply(a),
    lambda a, b: Transform.identity(2).apply_vectors(a, inverse=True),
    lambda a, b: Frame(a, b, [0.0, 0.0, 1.0]),
    lambda a, b: Frame([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], a).point(b),
    lambda a, b: alignment_factors(a, 1.0),
    lambda a, b: gl.Context().load_matrix(a),
    lambda a, b: FrameGraph().add_transform("a", "b", a),
]


@settings(max_examples=int(os.environ.get("FRAMES3D_EXAMPLES", 150)), deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(CALLS) - 1), arrays, arrays)
def test_bad_input_raises_only_the_documented_exceptions(k, a, b):
    try:
        CALLS[k](a, b)
    except EXPECTED:
        pass
    except BaseException as e:  # noqa: BLE001 — a PanicException derives from BaseException
        pytest.fail(f"call {k} raised {type(e).__name__}: {e}")


@settings(max_examples=int(os.environ.get("FRAMES3D_EXAMPLES", 300)), deadline=None, database=None)
@given(st.lists(st.floats(-1e300, 1e300, allow_nan=False), min_size=16, max_size=16))
def test_finite_input_never_gives_nan(values):
    v = np.array(values)
    for call in (
        lambda: Rotation.from_quat(v[:4]).as_matrix(),
        lambda: Rotation.from_quat(v[:4]).as_euler("zyx", suppress_warnings=True),
        lambda: Rotation.from_quat(v[:4]).as_rotvec(),
        lambda: Rotation.from_matrix(v[:9].reshape(3, 3)).as_quat(),
        lambda: Rotation.from_matrix(v[:9].reshape(3, 3), assume_valid=True).as_quat(),
        lambda: Rotation.from_rotvec(v[:3]).as_quat(),
        lambda: Transform.from_matrix(np.vstack([v[:12].reshape(3, 4), [0, 0, 0, 1]])).inv().as_matrix(),
        lambda: Rotation.from_quat(v[:4]).apply(v[4:7]),
        lambda: Rotation.from_davenport(np.eye(3), "e", v[:3]).as_quat(),
        lambda: Rotation.from_quat(v[:4]).as_davenport([[1, 0, 0], [0, 1, 1], [1, 0, 0]], "e", suppress_warnings=True),
        lambda: Rotation.align_vectors(v[:6].reshape(2, 3), v[6:12].reshape(2, 3))[0].as_quat(),
        lambda: Rotation.align_vectors(v[:6].reshape(2, 3), v[6:12].reshape(2, 3), [1e10, 1.0])[0].as_quat(),
        lambda: Rotation.from_quat(v[:8].reshape(2, 4)).mean(np.abs(v[8:10])).as_quat(),
    ):
        try:
            out = call()
        except ValueError:
            continue
        # Rotating a 1e300 vector may overflow to ∞ as IEEE arithmetic does; never NaN.
        assert not np.any(np.isnan(out)), (values, out)


def test_complex_numbers_are_refused_not_cast():
    # numpy's cast to float would drop the imaginary parts with only a warning.
    z = np.array([[1 + 2j, 0, 0, 1]])
    calls = [
        lambda: Rotation.from_quat(z),
        lambda: Rotation.from_rotvec(z[:, :3]),
        lambda: Rotation.identity().apply([1j, 0, 0]),
        lambda: Transform.from_translation(z[:, :3]),
        lambda: gl.Context().load_matrix(np.eye(4) * (1 + 1j)),
        lambda: FrameGraph().add_transform("a", "b", np.eye(4) * (1 + 0j)),
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for f in calls:
            with pytest.raises(TypeError, match="complex"):
                f()
