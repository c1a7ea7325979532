"""RotationSpline against scipy's, and the properties that define it: it passes through the
rotations given, its angular rate and acceleration are continuous at the inner times, its
end rates are the end intervals' mean rates."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S
from scipy.spatial.transform import RotationSpline as SS

from frames3d import Rotation as R
from frames3d import RotationSpline


def smooth(g, n):
    """A trajectory sampled densely enough that scipy's ten rounds converge."""
    times = np.cumsum(g.uniform(0.5, 2.0, n)) * 10.0 ** g.uniform(-2, 2)
    steps = g.normal(size=(n, 3)) * 10.0 ** g.uniform(-8, -0.5, (n, 1))
    return times, S.from_rotvec(np.cumsum(steps, axis=0)).as_quat()


@pytest.mark.parametrize("seed", range(40))
def test_agrees_with_scipy(seed):
    g = np.random.default_rng(seed)
    times, q = smooth(g, int(g.integers(2, 12)))
    ours, theirs = RotationSpline(times, R.from_quat(q)), SS(times, S.from_quat(q))
    span = times[-1] - times[0]
    t = np.concatenate([times, g.uniform(times[0] - 0.1 * span, times[-1] + 0.1 * span, 50)])
    # scipy's closed forms lose digits for angles just above its series' threshold (1e-4), where
    # this package sums the series further: up to 4e-13 apart there.
    np.testing.assert_allclose(ours(t).as_quat(canonical=True), theirs(t).as_quat(canonical=True), rtol=0, atol=1e-12)
    steps = np.linalg.norm((S.from_quat(q[:-1]).inv() * S.from_quat(q[1:])).as_rotvec(), axis=1)
    for order in (1, 2):
        # Relative to the size of the rates (accelerations) at hand.
        scale = max(np.abs(theirs(t, order)).max(), (steps / np.diff(times) ** order).max())
        np.testing.assert_allclose(ours(t, order), theirs(t, order), rtol=0, atol=1e-10 * scale)
    single = ours(t[0])
    assert single.single and ours(t[0], 1).shape == (3,)


def wild(seed):
    """Random rotations at random times: far apart, the iteration's hard case."""
    g = np.random.default_rng(seed)
    n = int(g.integers(3, 10))
    return np.cumsum(g.uniform(0.05, 3.0, n)), g.normal(size=(n, 4))


def test_is_the_spline_it_claims_to_be_or_refuses():
    refused = 0
    for seed in range(60):
        times, q = wild(seed)
        try:
            s = RotationSpline(times, R.from_quat(q))
        except ValueError as e:
            assert "did not converge" in str(e)
            refused += 1
            continue
        # Through the rotations given, at their times.
        np.testing.assert_allclose(s(times).as_quat(canonical=True), R.from_quat(q).as_quat(canonical=True), atol=1e-12)
        # Rate and acceleration continuous at the inner times: the value just before (the
        # earlier interval's cubic) meets the value at the time (the later one's).
        inner = times[1:-1]
        before = np.nextafter(inner, -np.inf)
        for order in (1, 2):
            a, b = s(before, order), s(inner, order)
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-7 * (1 + np.abs(b).max()))
        # The end rates: the end intervals' mean angular rates.
        mean = (R.from_quat(q[:-1]).inv() * R.from_quat(q[1:])).as_rotvec() / np.diff(times)[:, None]
        np.testing.assert_allclose(s(times[[0, -1]], 1), mean[[0, -1]], atol=1e-9)
    # Some of these do not converge at all; most do (scipy stops after ten rounds either way).
    assert 0 < refused < 10


def test_refuses_what_scipy_refuses():
    r = R.identity(3)
    with pytest.raises(ValueError, match="must be a sequence of rotations"):
        RotationSpline([0], R.identity())
    with pytest.raises(ValueError, match="at least 2 rotations"):
        RotationSpline([0], R.identity(1))
    with pytest.raises(ValueError, match="more than 1 leading dimension"):
        RotationSpline([0, 1], R.identity(shape=(2, 2)))
    with pytest.raises(ValueError, match="1-dimensional"):
        RotationSpline([[0, 1, 2]], r)
    with pytest.raises(ValueError, match="got 3 rotations and 2 timestamps"):
        RotationSpline([0, 1], r)
    with pytest.raises(ValueError, match="strictly increasing"):
        RotationSpline([0, 2, 1], r)
    with pytest.raises(ValueError):
        RotationSpline([0, np.nan, 1], r)
    with pytest.raises(TypeError, match="Rotation"):
        RotationSpline([0, 1], np.eye(3))
    s = RotationSpline([0, 1, 2], r)
    with pytest.raises(ValueError, match="`order` must be 0, 1 or 2"):
        s(0.5, 3)
    with pytest.raises(ValueError, match="at most 1-dimensional"):
        s([[0.5]])
    with pytest.raises(ValueError):
        s(np.inf)
    # Times too close together for the rotations: an error, not infinities.
    with pytest.raises(ValueError, match="overflow"):
        RotationSpline([0, 1e-300, 2e-300], R.from_rotvec([[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]]))


def test_keeps_what_it_was_given():
    times, q = smooth(np.random.default_rng(1), 5)
    s = RotationSpline(times, R.from_quat(q))
    np.testing.assert_array_equal(s.times, times)
    np.testing.assert_array_equal(s.rotations.as_quat(), R.from_quat(q).as_quat())
    assert s(np.array([])).shape == (0,) and s(np.array([]), 2).shape == (0, 3)
