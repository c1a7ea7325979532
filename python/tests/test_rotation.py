"""frames3d.Rotation against scipy's Rotation on random inputs of every magnitude."""

import itertools
import os
import pickle
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation as S

import frames3d
from frames3d import Rotation as R
from frames3d import Slerp

SEQUENCES = ["".join(p) for p in itertools.product("xyz", repeat=3) if p[0] != p[1] and p[1] != p[2]]
assert len(SEQUENCES) == 12
ALL_SEQUENCES = SEQUENCES + [s.upper() for s in SEQUENCES]


def random_quats(n, seed, scale=None):
    """Quaternions of lengths from 1e-150 to 1e150 (not only near 1)."""
    g = np.random.default_rng(seed)
    q = g.standard_normal((n, 4))
    if scale is None:
        scale = 10.0 ** g.uniform(-150, 150, (n, 1))
    return q * scale


def same_rotation(qa, qb, tol=1e-13):
    """Quaternions equal up to sign."""
    d = np.abs(np.sum(qa * qb, axis=-1))
    return np.all(np.abs(d - 1) < tol)


@pytest.mark.parametrize("seed", range(3))
def test_quaternions_matrices_and_rotvecs_agree_with_scipy(seed):
    q = random_quats(2000, seed)
    r, s = R.from_quat(q), S.from_quat(q)
    np.testing.assert_allclose(r.as_quat(), s.as_quat(), atol=4e-16, rtol=0)
    np.testing.assert_allclose(r.as_quat(canonical=True), s.as_quat(canonical=True), atol=4e-16, rtol=0)
    np.testing.assert_allclose(r.as_matrix(), s.as_matrix(), atol=2e-15, rtol=0)
    np.testing.assert_allclose(r.as_rotvec(), s.as_rotvec(), atol=4e-15, rtol=0)
    np.testing.assert_allclose(r.as_rotvec(degrees=True), s.as_rotvec(degrees=True), atol=1e-12, rtol=0)
    np.testing.assert_allclose(r.magnitude(), s.magnitude(), atol=1e-15, rtol=0)
    np.testing.assert_allclose(r.as_quat(scalar_first=True), s.as_quat(scalar_first=True), atol=4e-16, rtol=0)
    m = s.as_matrix()
    assert same_rotation(R.from_matrix(m).as_quat(), s.as_quat())
    rv = s.as_rotvec()
    assert same_rotation(R.from_rotvec(rv).as_quat(), S.from_rotvec(rv).as_quat())


def test_modified_rodrigues_parameters_agree_with_scipy():
    q = random_quats(1000, 12)
    np.testing.assert_allclose(R.from_quat(q).as_mrp(), S.from_quat(q).as_mrp(), atol=1e-15)
    p = np.random.default_rng(13).standard_normal((1000, 3)) * 10.0 ** np.random.default_rng(14).uniform(-5, 5, (1000, 1))
    assert same_rotation(R.from_mrp(p).as_quat(), S.from_mrp(p).as_quat())
    assert np.all(np.isfinite(R.from_mrp([1e200, 0.0, 0.0]).as_quat()))


def test_small_rotation_vectors_use_the_series_as_scipy():
    rv = np.random.default_rng(5).standard_normal((500, 3)) * 10.0 ** np.random.default_rng(6).uniform(-12, -2, (500, 1))
    np.testing.assert_allclose(R.from_rotvec(rv).as_quat(), S.from_rotvec(rv).as_quat(), atol=2e-16, rtol=0)
    np.testing.assert_allclose(R.from_rotvec(rv).as_rotvec(), S.from_rotvec(rv).as_rotvec(), rtol=1e-14, atol=1e-300)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_euler_every_sequence_agrees_with_scipy(seq):
    g = np.random.default_rng(hash(seq) % 2**32)
    angles = g.uniform(-np.pi, np.pi, (1000, 3))
    r, s = R.from_euler(seq, angles), S.from_euler(seq, angles)
    assert same_rotation(r.as_quat(), s.as_quat())
    q = random_quats(1000, 7)
    np.testing.assert_allclose(R.from_quat(q).as_euler(seq), S.from_quat(q).as_euler(seq), atol=2e-14, rtol=0)
    np.testing.assert_allclose(
        R.from_quat(q).as_euler(seq, degrees=True), S.from_quat(q).as_euler(seq, degrees=True), atol=2e-12, rtol=0
    )


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_gimbal_lock_follows_scipy_and_warns(seq):
    symmetric = seq[0].lower() == seq[2].lower()
    middles = [0.0, np.pi] if symmetric else [np.pi / 2, -np.pi / 2]
    angles = np.array([[a, m, c] for a in (0.3, -1.2) for m in middles for c in (0.5, 2.0)])
    s = S.from_euler(seq, angles)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = s.as_euler(seq)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        got = R.from_quat(s.as_quat()).as_euler(seq)
    np.testing.assert_allclose(got, want, atol=1e-7, rtol=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        R.from_quat(s.as_quat()).as_euler(seq, suppress_warnings=True)


@pytest.mark.parametrize("seq", ["x", "Y", "xy", "ZX", "yz"])
def test_short_euler_sequences(seq):
    angles = np.random.default_rng(3).uniform(-3, 3, (50, len(seq)))
    want = S.from_euler(seq, angles).as_quat()
    assert same_rotation(R.from_euler(seq, angles).as_quat(), want)
    if len(seq) == 1:
        # One axis: a flat array of angles is a batch too (scipy asks for shape (N, 1)).
        assert same_rotation(R.from_euler(seq, angles[:, 0]).as_quat(), want)
        assert R.from_euler(seq, 0.5).single


@pytest.mark.parametrize("seed", range(3))
def test_apply_compose_inverse_agree_with_scipy(seed):
    g = np.random.default_rng(seed)
    q1, q2 = random_quats(1000, seed), random_quats(1000, seed + 10)
    v = g.standard_normal((1000, 3)) * 10.0 ** g.uniform(-100, 100, (1000, 1))
    r1, r2, s1, s2 = R.from_quat(q1), R.from_quat(q2), S.from_quat(q1), S.from_quat(q2)
    scale = np.linalg.norm(v, axis=1, keepdims=True)
    for inverse in (False, True):
        np.testing.assert_array_less(np.abs(r1.apply(v, inverse=inverse) - s1.apply(v, inverse=inverse)) / scale, 3e-15)
        one = r1[3].apply(v, inverse=inverse) - s1[3].apply(v, inverse=inverse)
        np.testing.assert_array_less(np.abs(one) / scale, 3e-15)
    assert same_rotation((r1 * r2).as_quat(), (s1 * s2).as_quat())
    assert same_rotation((r1[0] * r2).as_quat(), (s1[0] * s2).as_quat())
    assert same_rotation(r1.inv().as_quat(), s1.inv().as_quat())
    for n in (0, 1, -1, 2, 0.5, -3.7):
        assert same_rotation((r1**n).as_quat(), (s1**n).as_quat(), tol=1e-12)
    np.testing.assert_array_equal(r1.approx_equal(r2, atol=1.0), s1.approx_equal(s2, atol=1.0))


def test_one_vector_gives_the_batch_bits_whatever_its_form():
    # One rotation and one vector take a path of their own (no broadcasting); it must give
    # what the batch gives for that vector, bit for bit, from every form of input.
    g = np.random.default_rng(5)
    v = g.standard_normal((200, 3)) * 10.0 ** g.uniform(-100, 100, (200, 1))
    for q in random_quats(20, 6):
        r = R.from_quat(q)
        for inverse in (False, True):
            batch = r.apply(v, inverse=inverse)
            for i in (0, 57, 199):
                for form in (v[i], v[i].tolist(), tuple(v[i]), np.ascontiguousarray(v[i])):
                    one = r.apply(form, inverse=inverse)
                    assert one.shape == (3,) and one.dtype == np.float64
                    np.testing.assert_array_equal(one, batch[i])
    r = R.from_quat(random_quats(1, 9)[0])
    # Forms that go the general way, with the same answers and dtypes.
    spaced = np.zeros(6)
    spaced[::2] = v[0]
    assert not spaced[::2].flags.c_contiguous
    np.testing.assert_array_equal(r.apply(spaced[::2]), r.apply(v[0]))
    np.testing.assert_array_equal(r.apply([1, 2, 3]), r.apply([1.0, 2.0, 3.0]))
    assert r.apply(np.ones(3, np.float32)).dtype == np.float32
    assert r.apply([[1.0, 2.0, 3.0]]).shape == (1, 3)
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(\.\.\., 3\) for `vectors`, got \(2,\)"):
        r.apply([1.0, 2.0])


def test_broadcasting_follows_numpy():
    r = R.random(shape_n := 4, seed=1)
    assert r.apply(np.ones((5, 1, 3))).shape == (5, 4, 3)
    s = S.from_quat(r.as_quat())
    np.testing.assert_allclose(r.apply(np.ones((5, 1, 3))), s.apply(np.ones((5, 1, 3))), atol=1e-15)
    nd = R.from_quat(random_quats(6, 2).reshape(2, 3, 4))
    assert nd.shape == (2, 3)
    assert nd.as_matrix().shape == (2, 3, 3, 3)
    assert (nd * R.identity(3)).shape == (2, 3)
    assert nd[1].shape == (3,)
    assert nd[:, 0].shape == (2,)
    with pytest.raises(ValueError, match="broadcast"):
        R.identity(shape_n).apply(np.ones((3, 3)))


def test_non_orthogonal_matrices_become_the_nearest_rotation_as_in_scipy():
    g = np.random.default_rng(11)
    m = g.standard_normal((500, 3, 3))
    m[np.linalg.det(m) < 0] *= -1
    m *= 10.0 ** g.uniform(-50, 50, (500, 1, 1))
    np.testing.assert_allclose(R.from_matrix(m).as_matrix(), S.from_matrix(m).as_matrix(), atol=1e-13, rtol=0)
    with pytest.raises(ValueError, match="determinant"):
        R.from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(frames3d.NotRotationError):
        R.from_matrix(np.zeros((3, 3)))


def test_mean_and_align_vectors_agree_with_scipy():
    q = random_quats(100, 4)
    w = np.random.default_rng(4).uniform(0, 2, 100)
    assert same_rotation(R.from_quat(q).mean().as_quat(), S.from_quat(q).mean().as_quat(), 1e-12)
    assert same_rotation(R.from_quat(q).mean(w).as_quat(), S.from_quat(q).mean(w).as_quat(), 1e-12)
    assert same_rotation(R.from_quat(q).mean(w * 1e306).as_quat(), S.from_quat(q).mean(w).as_quat(), 1e-12)
    with pytest.raises(ValueError, match="zero"):
        R.from_quat(q).mean(np.zeros(100))
    g = np.random.default_rng(9)
    for n in (1, 2, 3, 10):
        a, b = g.standard_normal((n, 3)), g.standard_normal((n, 3))
        r, rssd = R.align_vectors(a, b)
        s, srssd = S.align_vectors(a, b)
        assert same_rotation(r.as_quat(), s.as_quat(), 1e-10), n
        assert abs(rssd - srssd) < 1e-10
    a, b = g.standard_normal((10, 3)), g.standard_normal((10, 3))
    r, rssd, sens = R.align_vectors(a, b, return_sensitivity=True)
    s, srssd, ssens = S.align_vectors(a, b, return_sensitivity=True)
    np.testing.assert_allclose(sens, ssens, rtol=1e-10, atol=1e-12)
    w = np.ones(10)
    w[4] = np.inf
    r, rssd = R.align_vectors(a, b, w)
    s, srssd = S.align_vectors(a, b, w)
    assert same_rotation(r.as_quat(), s.as_quat(), 1e-10)
    assert abs(rssd - srssd) < 1e-10
    # Antiparallel single pair: any half turn that maps b onto a.
    r, _ = R.align_vectors([[1.0, 0, 0]], [[-1.0, 0, 0]])
    np.testing.assert_allclose(r.apply([-1.0, 0, 0]), [1.0, 0, 0], atol=1e-15)


def test_the_primary_pairs_residual_agrees_with_scipy():
    # One pair aligned exactly (an infinite weight, or a single pair) and the rest fitted about
    # it: the residual leaves the primary pair out but where it is alone with a finite weight.
    g = np.random.default_rng(31)
    for n in (1, 2, 5, 30):
        for k in range(25):
            a, b = g.standard_normal((n, 3)), g.standard_normal((n, 3))
            w = g.uniform(0.1, 2.0, n)
            if k % 2:
                w[k % n] = np.inf
            r, rssd = R.align_vectors(a, b, w)
            s, srssd = S.align_vectors(a, b, w)
            assert same_rotation(r.as_quat(), s.as_quat(), 1e-10), (n, k)
            assert abs(rssd - srssd) <= 1e-12 * max(1.0, srssd), (n, k, rssd, srssd)


def test_slerp_pairs_take_the_shorter_arc():
    a, b = R.random(200, seed=3), R.random(200, seed=4)
    t = np.linspace(0, 1, 200)
    got = a.slerp(b, t)
    sa, sb = S.from_quat(a.as_quat()), S.from_quat(b.as_quat())
    want = sa * (sa.inv() * sb) ** t[0]  # t = 0 everywhere
    assert same_rotation(a.slerp(b, 0.0).as_quat(), want.as_quat(), 1e-12)
    rel = (sa.inv() * sb).as_rotvec()
    want = np.array([(sa[i] * S.from_rotvec(rel[i] * t[i])).as_quat() for i in range(200)])
    assert same_rotation(got.as_quat(), want, 1e-12)


def test_dtypes_follow_the_input():
    q32 = random_quats(10, 1, scale=1.0).astype(np.float32)
    r = R.from_quat(q32)
    assert r.as_quat().dtype == np.float32
    assert r.as_matrix().dtype == np.float32
    assert R.from_quat(q32.astype(np.float64)).as_quat().dtype == np.float64
    v = np.ones((10, 3), np.float32)
    out = r.apply(v)
    assert out.dtype == np.float32
    np.testing.assert_allclose(out, S.from_quat(q32).apply(v), atol=3e-6)
    assert R.from_quat([0, 0, 0, 1]).apply(np.ones(3, dtype=np.int64)).dtype == np.float64


def test_any_strides_are_read_correctly():
    q = random_quats(40, 8, scale=1.0)
    strided = np.asfortranarray(q)[::2]
    np.testing.assert_allclose(R.from_quat(strided).as_quat(), S.from_quat(strided).as_quat(), atol=4e-16)
    v = np.random.default_rng(2).standard_normal((3, 40)).T[::2]
    assert not v.flags.c_contiguous
    np.testing.assert_allclose(R.from_quat(strided).apply(v), S.from_quat(strided).apply(v), atol=1e-14)


def test_bad_input_raises_value_errors_with_the_expected_shape():
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(\.\.\., 4\), got \(3,\)"):
        R.from_quat([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="zero norm"):
        R.from_quat([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(frames3d.NonFiniteError):
        R.from_quat([np.nan, 0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"\(3, 3\)"):
        R.from_matrix(np.eye(4))
    with pytest.raises(ValueError, match="Expected"):
        R.from_euler("xyzx", [1, 2, 3, 4])
    with pytest.raises(ValueError):
        R.from_euler("xyZ", [1, 2, 3])
    with pytest.raises(ValueError, match="consecutive"):
        R.identity().as_euler("xxy")
    with pytest.raises(ValueError, match="vectors"):
        R.identity().apply([1.0, 2.0])
    with pytest.raises(ValueError):
        R.from_quat("not numbers")
    with pytest.raises(TypeError):
        len(R.identity())
    with pytest.raises(TypeError):
        R.identity()[0]
    with pytest.raises(IndexError):
        R.identity(2)[5]
    with pytest.raises(frames3d.DegenerateError):
        R.from_axis_angle([0, 0, 0], 1.0)
    assert issubclass(frames3d.SingularMatrixError, ValueError)
    assert issubclass(frames3d.NotRotationError, frames3d.Error)


def test_extreme_lengths_are_scaled_not_lost():
    # Squares of 1e-200 underflow and of 1e200 overflow; the quaternions are still rotations.
    for scale in (1e-300, 1e-200, 1e200, 1e300):
        q = np.array([1.0, 2.0, -2.0, 4.0]) * scale
        np.testing.assert_allclose(R.from_quat(q).as_quat(), [0.2, 0.4, -0.4, 0.8], rtol=1e-15)
    # A rotation vector of length 1e200 is a rotation (if a meaningless one), not NaN.
    assert np.all(np.isfinite(R.from_rotvec([0.0, 0.0, 1e200]).as_quat()))
    m = np.zeros((3, 3))
    m[0, 2] = 1.3407807929942597e154
    q = R.from_matrix(m, assume_valid=True).as_quat()
    assert np.all(np.isfinite(q)) and abs(np.linalg.norm(q) - 1) < 1e-15


def test_pickle_and_iteration():
    r = R.random(5, seed=2)
    back = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(back.as_quat(), r.as_quat())
    assert [x.single for x in r] == [True] * 5
    assert R.concatenate([r, r[0]]).shape == (6,)


finite_quats = arrays(np.float64, (4,), elements=st.floats(-1e100, 1e100, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q / max(np.abs(q).max(), 1e-300)) > 1e-3 and np.abs(q).max() > 1e-100
)
# Subnormal components carry too few digits for any relative comparison.
finite_vectors = arrays(np.float64, (3,), elements=st.floats(-1e6, 1e6, allow_nan=False, allow_subnormal=False)).filter(
    lambda v: np.all((v == 0) | (np.abs(v) > 1e-290))
)


@settings(max_examples=int(os.environ.get("FRAMES3D_EXAMPLES", 300)), deadline=None, database=None)
@given(finite_quats, finite_quats, finite_vectors)
def test_properties(q1, q2, v):
    a, b = R.from_quat(q1), R.from_quat(q2)
    # Composition applies right to left; the inverse undoes; lengths are kept.
    np.testing.assert_allclose((a * b).apply(v), a.apply(b.apply(v)), atol=1e-9 * (1 + np.abs(v).max()))
    np.testing.assert_allclose(a.apply(a.apply(v), inverse=True), v, atol=1e-9 * (1 + np.abs(v).max()))
    # (Lengths compared after scaling: the squares of a 1e-160 vector are subnormal.)
    s = np.abs(v).max() or 1.0
    np.testing.assert_allclose(np.linalg.norm(a.apply(v) / s), np.linalg.norm(v / s), rtol=1e-13)
    # Round trips through every form.
    assert same_rotation(R.from_matrix(a.as_matrix()).as_quat(), a.as_quat(), 1e-12)
    assert same_rotation(R.from_rotvec(a.as_rotvec()).as_quat(), a.as_quat(), 1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for seq in ("xyz", "ZXZ"):
            assert same_rotation(R.from_euler(seq, a.as_euler(seq)).as_quat(), a.as_quat(), 1e-9)
    # Agrees with scipy.
    np.testing.assert_allclose(a.as_matrix(), S.from_quat(q1).as_matrix(), atol=2e-15)


def test_align_vectors_without_information_is_the_identity():
    # Zero vectors carry no direction: every rotation is optimal; the identity is given.
    r, rssd = R.align_vectors(np.zeros((3, 3)), np.zeros((3, 3)))
    np.testing.assert_allclose(r.as_quat(), [0, 0, 0, 1])
    assert rssd == 0.0


def test_threads_change_nothing_but_the_time():
    # Long compute-bound batches are split across threads: the same results, bit for bit,
    # and the same first error, whatever the count.
    g = np.random.default_rng(11)
    n = 250_003
    q = random_quats(n, 12)
    mats = R.from_quat(q).as_matrix()
    bad = mats.copy()
    bad[200_001] = np.diag([1.0, 1.0, -1.0])
    bad[230_000] = np.diag([1.0, -1.0, -1.0]) * 0.0
    angles = g.uniform(-4, 4, (n, 3))
    t = g.uniform(0, 1, n)
    key = Slerp(np.arange(10.0), R.from_quat(random_quats(10, 13)))
    before = frames3d.get_num_threads()
    results = []
    try:
        for threads in (1, 2, 3):
            frames3d.set_num_threads(threads)
            r = R.from_quat(q)
            with pytest.raises(frames3d.NotRotationError, match="rotation matrix 200001"):
                R.from_matrix(bad)
            results.append(
                [
                    R.from_matrix(mats).as_quat(),
                    R.from_matrix(mats, assume_valid=True).as_quat(),
                    r.as_euler("zyx"),
                    R.from_euler("XYZ", angles).as_quat(),
                    r.as_rotvec(),
                    R.from_rotvec(angles).as_quat(),
                    r.slerp(r[::-1], t).as_quat(),
                    key(t * 9).as_quat(),
                ]
            )
    finally:
        frames3d.set_num_threads(before)
    for other in results[1:]:
        for a, b in zip(results[0], other):
            np.testing.assert_array_equal(a, b)


def test_large_angles_take_the_c_library_and_agree_with_scipy():
    # Beyond 1e5 radians the polynomial sine gives way to the C library's, in the batch too.
    g = np.random.default_rng(14)
    angles = g.uniform(-1, 1, (1000, 3)) * 10.0 ** g.uniform(0, 9, (1000, 1))
    for seq in ("xyz", "ZXZ"):
        assert same_rotation(R.from_euler(seq, angles).as_quat(), S.from_euler(seq, angles).as_quat(), tol=1e-8)
    assert same_rotation(R.from_rotvec(angles).as_quat(), S.from_rotvec(angles).as_quat(), tol=1e-8)
    # One at a time as in a batch.
    one = np.array([R.from_euler("xyz", a).as_quat() for a in angles[:50]])
    np.testing.assert_array_equal(one, R.from_euler("xyz", angles[:50]).as_quat())


def test_indexing_and_concatenation_as_scipy():
    q = random_quats(20, 15)
    r, s = R.from_quat(q), S.from_quat(q)
    for index in (slice(None), slice(2, 9), slice(None, None, -1), slice(-3, None), slice(15, 2, -4),
                  slice(30, 40), slice(5, 5), 0, -1, 19, -20, [3, 1, 3], np.array([True, False] * 10), np.int64(4)):
        got, want = r[index], s[index]
        assert got.single == want.single
        np.testing.assert_allclose(got.as_quat(), want.as_quat(), rtol=0, atol=1e-15)
        np.testing.assert_array_equal(got.as_quat(), r.as_quat()[index])
    for index in (20, -21):
        with pytest.raises(IndexError, match="out of bounds"):
            r[index]
    with pytest.raises(IndexError):
        r[1.5]
    parts = [r[:3], r[3], r[4:]]
    np.testing.assert_array_equal(R.concatenate(parts).as_quat(), r.as_quat())
    np.testing.assert_array_equal(R.concatenate(r).as_quat(), r.as_quat())
    with pytest.raises(TypeError):
        R.concatenate([r, q])
