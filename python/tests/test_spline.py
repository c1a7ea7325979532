"""RotationSpline against scipy's, and the properties that define it: it passes through the
rotations given, its angular rate and acceleration are continuous at the inner times, its
end rates are the end intervals' mean rates."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S
from scipy.spatial.transform import RotationSpline as SS

from frames3d import Rotation as R
from frames3d import RotationSpline


class Converged(SS):
    """scipy's spline with its fixed-point iteration run to convergence (its own stops after
    ten rounds at a tolerance of 1e-9 on the change of the rates, where this package's Newton
    steps go on to the root)."""

    MAX_ITER = 10_000
    TOL = 1e-14


def smooth(g, n):
    """A trajectory sampled densely enough that scipy's ten rounds converge."""
    times = np.cumsum(g.uniform(0.5, 2.0, n)) * 10.0 ** g.uniform(-2, 2)
    steps = g.normal(size=(n, 3)) * 10.0 ** g.uniform(-8, -0.5, (n, 1))
    return times, S.from_rotvec(np.cumsum(steps, axis=0)).as_quat()


@pytest.mark.parametrize("seed", range(40))
def test_agrees_with_scipy(seed):
    g = np.random.default_rng(seed)
    times, q = smooth(g, int(g.integers(2, 12)))
    ours, theirs = RotationSpline(times, R.from_quat(q)), Converged(times, S.from_quat(q))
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


def check_spline(times, q):
    """The spline of these rotations at these times is what it claims to be, or is refused
    (then returns False)."""
    try:
        s = RotationSpline(times, R.from_quat(q))
    except ValueError as e:
        assert "did not converge" in str(e)
        return False
    # Through the rotations given, at their times.
    np.testing.assert_allclose(s(times).as_quat(canonical=True), R.from_quat(q).as_quat(canonical=True), atol=1e-12)
    # Rate and acceleration continuous at the inner times: the value just before (the
    # earlier interval's cubic) meets the value at the time (the later one's).
    inner = times[1:-1]
    before = np.nextafter(inner, -np.inf)
    for order in (1, 2):
        a, b = s(before, order), s(inner, order)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * (1 + np.abs(b).max()))
    # The end rates: the end intervals' mean angular rates.
    mean = (R.from_quat(q[:-1]).inv() * R.from_quat(q[1:])).as_rotvec() / np.diff(times)[:, None]
    np.testing.assert_allclose(s(times[[0, -1]], 1), mean[[0, -1]], atol=1e-9 * (1 + np.abs(mean).max()))
    return True


def test_is_the_spline_it_claims_to_be():
    refused = 0
    for seed in range(60):
        times, q = wild(seed)
        refused += not check_spline(times, q)
    # scipy's fixed point does not converge for some of these; Newton's method solves all.
    assert refused == 0


def unequal(seed):
    """Random rotations over intervals from 1e-3 to 1e2 s (rates up to thousands of rad/s)."""
    g = np.random.default_rng(seed)
    n = int(g.integers(3, 40))
    return np.cumsum(10.0 ** g.uniform(-3, 2, n)), g.normal(size=(n, 4))


def test_far_apart_over_unequal_intervals():
    # Plain Newton stalls on 578 of the first 3000 seeds; none of 20,000 is refused.
    assert all(check_spline(*unequal(seed)) for seed in range(100))


def test_folds_of_the_path_of_roots():
    # The staged solve (the quadratic term brought in by steps of its weight) stalls on these
    # of the first 3000: each at a fold of the path of roots from the linear system's (the
    # Jacobian singular, the weight turning back). Continuation by arclength passes the folds.
    for seed in [287, 451, 870, 884, 935, 1125, 1292, 2084, 2357]:
        assert check_spline(*unequal(seed)), seed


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


def test_threads_evaluate_one_spline_alike():
    # Long evaluations release the GIL: threads sharing one spline get what one thread gets.
    from concurrent.futures import ThreadPoolExecutor

    g = np.random.default_rng(5)
    times, q = smooth(g, 50)
    s = RotationSpline(times, R.from_quat(q))
    batches = [g.uniform(times[0], times[-1], 20_000) for _ in range(6)]
    for order in (0, 1, 2):
        want = [s(t, order) for t in batches]
        with ThreadPoolExecutor(3) as pool:
            got = list(pool.map(lambda t: s(t, order), batches))
        for w, x in zip(want, got):
            if order == 0:
                w, x = w.as_quat(), x.as_quat()
            np.testing.assert_array_equal(x, w)
