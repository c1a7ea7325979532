"""Bad input of every kind — wrong shapes, dtypes, NaN, infinities, huge and tiny numbers,
empty arrays, strings, None — gives a Python exception of the documented kinds (ValueError and
its frames3d subclasses, TypeError, IndexError, KeyError), never a Rust panic
(pyo3's PanicException), and finite input never a result holding NaN or an infinity (gl
aside: it computes as Mesa does): an answer beyond the largest float is a FloatOverflowError."""

import os
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from frames3d import (
    FloatOverflowError,
    Frame,
    FrameGraph,
    NonFiniteError,
    Rotation,
    RotationSpline,
    Slerp,
    Transform,
    alignment_factors,
    gl,
)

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
@given(st.lists(st.one_of(st.floats(-1.7976931348623157e308, 1.7976931348623157e308), st.floats(-10, 10)), min_size=16, max_size=16))
def test_finite_input_never_gives_nan_or_infinity(values):
    v = np.array(values)
    r = lambda k: Rotation.from_quat(v[k : k + 4]) if np.any(v[k : k + 4]) else Rotation.identity()  # noqa: E731
    t = lambda k: Transform.from_components(v[k : k + 3], r(k + 3))  # noqa: E731
    for call in (
        lambda: Rotation.from_quat(v[:4]).as_matrix(),
        lambda: Rotation.from_quat(v[:4]).as_euler("zyx", suppress_warnings=True),
        lambda: Rotation.from_quat(v[:4]).as_rotvec(),
        lambda: Rotation.from_matrix(v[:9].reshape(3, 3)).as_quat(),
        lambda: Rotation.from_matrix(v[:9].reshape(3, 3), assume_valid=True).as_quat(),
        lambda: Rotation.from_rotvec(v[:3]).as_quat(),
        lambda: Rotation.from_rotvec(v[:3], degrees=True).as_quat(),
        lambda: (r(0) ** v[4]).as_quat(),
        lambda: Transform.from_matrix(np.vstack([v[:12].reshape(3, 4), [0, 0, 0, 1]])).inv().as_matrix(),
        lambda: r(0).apply(v[4:7]),
        lambda: r(0).apply(v[4:10].reshape(2, 3).astype(np.float32)),
        lambda: Rotation.concatenate([r(0), r(4)]).apply(v[8:14].reshape(2, 3)),
        lambda: t(0).apply(v[7:10]),
        lambda: t(0).apply_vectors(v[7:10], inverse=True),
        lambda: t(0).apply(v[7:10].astype(np.float32)),
        lambda: (t(0) * t(7)).as_matrix(),
        lambda: (t(0) ** v[15]).as_matrix(),
        lambda: Transform.concatenate([t(0), t(7)]).mean().as_matrix(),
        lambda: Frame([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], v[:3]).point(v[3:6]),
        lambda: Frame([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], v[:3]).point_coordinates(v[3:6]),
        lambda: RotationSpline([0.0, 1.0, 2.5], Rotation.random(3, seed=2))(v[:4]).as_quat(),
        lambda: RotationSpline([0.0, 1.0, 2.5], Rotation.random(3, seed=2))(v[:4], 2),
        lambda: Rotation.from_davenport(np.eye(3), "e", v[:3]).as_quat(),
        lambda: Rotation.from_quat(v[:4]).as_davenport([[1, 0, 0], [0, 1, 1], [1, 0, 0]], "e", suppress_warnings=True),
        lambda: Rotation.align_vectors(v[:6].reshape(2, 3), v[6:12].reshape(2, 3))[0].as_quat(),
        lambda: Rotation.align_vectors(v[:6].reshape(2, 3), v[6:12].reshape(2, 3), [1e10, 1.0])[0].as_quat(),
        lambda: Rotation.from_quat(v[:8].reshape(2, 4)).mean(np.abs(v[8:10])).as_quat(),
    ):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # numpy's own cast of the input to float32
                out = call()
        except ValueError:  # FloatOverflowError among them: an answer beyond the range
            continue
        assert np.all(np.isfinite(out)), (values, out)


def test_results_beyond_the_largest_float_are_errors_not_infinities():
    r45 = Rotation.from_euler("z", 45, degrees=True)
    big = Transform.from_components([1e308, 1e308, 0])
    for call in (
        lambda: r45.apply([1.7e308, 1.7e308, 0.0]),  # (0, 2.4e308, 0)
        lambda: r45.apply(np.array([[3e38, 3e38, 0.0]], dtype=np.float32)),
        lambda: Rotation.concatenate([r45, r45]).apply([1.7e308, 1.7e308, 0.0]),
        lambda: big.apply([1e308, 0, 0]),
        lambda: Transform.from_components([3e38, 0, 0]).apply(np.array([3e38, 0, 0], dtype=np.float32)),
        lambda: big * big,
        lambda: big**2,
        lambda: Frame([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [1e308, 0, 0]).point([1e308, 0, 0]),
        lambda: RotationSpline([0.0, 1.0, 2.0], Rotation.random(3, seed=1))([1e200]),
    ):
        try:
            out = call()
        except FloatOverflowError:
            continue
        assert np.all(np.isfinite(out if isinstance(out, np.ndarray) else out.as_quat())), out
    with pytest.raises(FloatOverflowError):
        r45.apply([1.7e308, 1.7e308, 0.0])
    with pytest.raises(FloatOverflowError, match="points"):
        Transform.from_components([3e38, 0, 0]).apply(np.array([3e38, 0, 0], dtype=np.float32))
    with pytest.raises(FloatOverflowError):
        big * big
    # A lookup through two edges each 1e308 along x (it answered a zero translation before).
    far = np.eye(4)
    far[0, 3] = 1e308
    g = FrameGraph().add_transform("a", "b", far).add_transform("b", "c", far)
    np.testing.assert_array_equal(g.get_transform("a", "b"), far)
    for source, target in (("a", "c"), ("c", "a")):
        with pytest.raises(FloatOverflowError, match="beyond the largest float"):
            g.get_transform(source, target)
    # Non-finite input is its own error, whichever the path.
    for v in ([np.nan, 0, 0], np.array([[np.inf, 0, 0]] * 600)):
        with pytest.raises(NonFiniteError):
            r45.apply(v)
        with pytest.raises(NonFiniteError):
            big.apply(v)


def test_huge_representable_answers_are_computed_not_refused():
    # A rotation vector longer than the largest float: its half angle still is one.
    half = 1.7e308 / 2 * np.sqrt(3)
    np.testing.assert_allclose(
        Rotation.from_rotvec([1.7e308] * 3).as_quat(canonical=False),
        [*(np.sin(half) / np.sqrt(3),) * 3, np.cos(half)],
        rtol=1e-15,
    )
    # r ** n where the angle n θ overflows: the half angle's sine and cosine by doubling.
    got = (Rotation.from_rotvec([0, 0, 1.0]) ** 1.7e308).as_quat(canonical=False)
    np.testing.assert_allclose(got, [0, 0, np.sin(1.7e308 / 2), np.cos(1.7e308 / 2)], atol=1e-15)
    # The mean of translations near the largest float, whose sum overflows.
    a, b = Transform.from_translation([1.6e308, -1.6e308, 1.0]), Transform.from_translation([1.2e308, -1.7e308, 3.0])
    np.testing.assert_allclose(Transform.concatenate([a, b]).mean().translation, [1.4e308, -1.65e308, 2.0], rtol=1e-15)
    # align_vectors where the squares or Σ w a bᵀ leave the range: the rotation of the scaled
    # vectors and weights (the same rotation), the residual and the sensitivity scaled back.
    g = np.random.default_rng(0)
    a, b, w = g.standard_normal((5, 3)), g.standard_normal((5, 3)), g.random(5)
    r0, e0, s0 = Rotation.align_vectors(a, b, w, return_sensitivity=True)
    for sa, sb, sw in [(1e120, 1, 1), (1, 1e-150, 1), (1e200, 1e-250, 1e-200), (1e-300, 1e100, 1e250), (1, 1, 1e300)]:
        r, e, s = Rotation.align_vectors(a * sa, b * sb, w * sw, return_sensitivity=True)
        assert r.approx_equal(r0, atol=1e-15)
        m = max(sa, sb)  # the residual computed directly, on the differences scaled by m
        d = (a * sa - r.apply(b * sb)) / m
        np.testing.assert_allclose(e, np.sqrt(sw) * m * np.sqrt(np.sum(w * np.sum(d**2, axis=1))), rtol=1e-14)
        np.testing.assert_allclose(s * sa * sb, s0, rtol=1e-14)
    # One pair of lengths 1e-96 and 1e240: a quarter turn (the identity before).
    r, e = Rotation.align_vectors([1e-96, 0, 0], [0, 1e240, 0])
    np.testing.assert_allclose(r.apply([0, 1.0, 0]), [1.0, 0, 0], atol=1e-15)
    assert e == 1e240
    with pytest.raises(FloatOverflowError, match="sensitivity"):
        Rotation.align_vectors(np.zeros((3, 3)), np.zeros((3, 3)), return_sensitivity=True)
    # Slerp between times more than the largest float apart.
    ends = Rotation.from_rotvec([[0, 0, 0.0], [0, 0, 1.0]])
    got = Slerp([-1.7e308, 1.7e308], ends)([-1.7e308, 0.0, 0.85e308, 1.7e308]).as_rotvec()
    np.testing.assert_allclose(got[:, 2], [0.0, 0.5, 0.75, 1.0], rtol=1e-15, atol=1e-300)
    # Points near the largest float that stay within it.
    half_turn = Rotation.from_quat([0, 0, 1.0, 0])  # its matrix is exactly diag(-1, -1, 1)
    np.testing.assert_array_equal(half_turn.apply([1.7e308, 1.0, -1.7e308]), [-1.7e308, -1.0, -1.7e308])
    np.testing.assert_array_equal(Transform.from_rotation(half_turn).apply([1.7e308, 1.0, 0]), [-1.7e308, -1.0, 0])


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
