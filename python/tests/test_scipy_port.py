"""Code written for scipy's Rotation runs unchanged on frames3d's: the arguments scipy takes,
its results where it has one, its error messages' words (which ported tests match)."""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S
from scipy.spatial.transform import Slerp as SSlerp

from frames3d import Rotation as R
from frames3d import Slerp, Transform


@pytest.mark.parametrize("shape", [None, 1, 7, (2, 3)])
def test_random_with_rng_gives_scipys_rotations(shape):
    num, kw = (shape, {}) if isinstance(shape, int) or shape is None else (None, {"shape": shape})
    for seed in (0, 12345):
        want = S.random(num, rng=np.random.default_rng(seed), **kw).as_quat()
        got = R.random(num, rng=np.random.default_rng(seed), **kw).as_quat()
        assert got.shape == want.shape
        np.testing.assert_allclose(got, want, rtol=0, atol=4e-16)
        # An int goes through numpy's default_rng, as scipy's.
        np.testing.assert_allclose(R.random(num, rng=seed, **kw).as_quat(), want, rtol=0, atol=4e-16)


def test_random_state_is_scipys_older_argument():
    want = S.random(3, random_state=5).as_quat()
    np.testing.assert_allclose(R.random(3, random_state=5).as_quat(), want, rtol=0, atol=4e-16)
    state = np.random.RandomState(8)
    want = S.random(2, random_state=np.random.RandomState(8)).as_quat()
    np.testing.assert_allclose(R.random(2, random_state=state).as_quat(), want, rtol=0, atol=4e-16)
    # frames3d's own generator stays reproducible, and the arguments exclude each other.
    np.testing.assert_array_equal(R.random(4, 3).as_quat(), R.random(4, seed=3).as_quat())
    with pytest.raises(ValueError, match="at most one"):
        R.random(2, seed=1, rng=2)
    with pytest.raises(ValueError, match="Only one of `num` or `shape`"):
        R.random(2, shape=(2,))


def test_identity_takes_an_int_shape_and_refuses_others():
    assert R.identity(shape=5).shape == (5,)
    assert R.identity(shape=()).single
    assert R.identity(shape=(2, 3)).as_quat().shape == (2, 3, 4)
    for bad in (2.5, "3", (2, -1)):
        with pytest.raises(ValueError, match="`shape` must be an int or a tuple of ints"):
            R.identity(shape=bad)
    with pytest.raises(ValueError, match="Only one of `num` or `shape` can be"):
        R.identity(num=3, shape=(2, 2))


def test_a_single_rotation_is_true_and_has_no_len():
    assert R.identity() and R.identity(1) and R.identity(0)
    with pytest.raises(TypeError, match="Single rotation has no len"):
        len(R.identity())


def test_numpy_arrays_of_rotations_and_transforms_as_scipys():
    # numpy sees a batch as a sequence of its elements (scipy's classes are Python
    # sequences); a single one is an object scalar.
    for cls, many in ((R, R.random(2, seed=1)), (Transform, Transform.from_translation([[1.0, 2, 3], [4, 5, 6]]))):
        one = many[0]
        assert np.array(one).shape == ()
        a = np.array(many)
        assert a.shape == (2,) and a.dtype == object and all(isinstance(x, cls) for x in a)
        np.testing.assert_array_equal(a[1].as_matrix(), many[1].as_matrix())
        assert np.array([one]).shape == (1,) and np.array([many]).shape == (1, 2)
        np.testing.assert_array_equal(np.array([many])[0, 0].as_matrix(), many[0].as_matrix())


def test_quarter_turns_have_exact_zeros_as_scipys():
    for axis in "xyz":
        for angle in (90, 180, -90):
            q = S.from_euler(axis, angle, degrees=True).as_quat()
            np.testing.assert_array_equal(R.from_quat(q).as_matrix(), S.from_quat(q).as_matrix())
    # And apply: a quarter turn about z takes x along y, with exact zeros.
    r = R.from_quat([0, 0, 1, 1])
    for v in (r.apply([1.0, 0.0, 0.0]), *r.apply([[1.0, 0.0, 0.0]] * 5)):
        assert v[0] == 0.0 and v[2] == 0.0 and abs(v[1] - 1.0) <= 2.3e-16


def test_quaternions_and_matrices_are_scipys_bit_for_bit():
    # The same normalisation and the same formula, in the same order of operations.
    g = np.random.default_rng(1)
    q = g.standard_normal((10_000, 4)) * 10.0 ** g.uniform(-100, 100, (10_000, 1))
    r, s = R.from_quat(q), S.from_quat(q)
    np.testing.assert_array_equal(r.as_quat(), s.as_quat())
    np.testing.assert_array_equal(r.as_matrix(), s.as_matrix())


def test_products_stay_unit_when_fed_back():
    # r = r * s * r squares each product's rounding error every time round unless each
    # product is brought back to unit length (scipy's test of the same name).
    qs = R.random(50, rng=0)
    rs = R.random(1000, rng=1)
    for s in qs:
        rs = rs * s * rs
        np.testing.assert_allclose(np.linalg.norm(rs.as_quat(), axis=1), 1.0, rtol=0, atol=1e-15)
    # One pair and batches give the same bits.
    a, b = R.random(64, seed=2), R.random(64, seed=3)
    batch = (a * b).as_quat()
    np.testing.assert_array_equal(np.array([(a[i] * b[i]).as_quat() for i in range(64)]), batch)
    np.testing.assert_array_equal((a * b[5]).as_quat()[5], batch[5])


@pytest.mark.parametrize("axis", [None, 0, 1, 2, -1, (0, 2), (1, 2), (), (0, 1, 2)])
def test_mean_along_axes_is_scipys(axis):
    g = np.random.default_rng(4)
    q = g.standard_normal((3, 4, 5, 4))
    w = g.uniform(0.1, 2.0, (3, 4, 5))
    for weights in (None, w, w[0, 0]):
        want = S.from_quat(q).mean(weights, axis=axis)
        got = R.from_quat(q).mean(weights, axis=axis)
        assert got.shape == want.shape
        dots = np.abs(np.sum(got.as_quat() * want.as_quat(), axis=-1))
        np.testing.assert_allclose(dots, 1.0, rtol=0, atol=1e-12)


def test_mean_refuses_what_scipy_refuses():
    r = R.random(6, seed=1)
    with pytest.raises(ValueError, match="out of bounds"):
        r.mean(axis=1)
    with pytest.raises(ValueError, match="`axis` must be None, int, or tuple of ints"):
        r.mean(axis=[0])
    with pytest.raises(ValueError, match="broadcastable to rotation shape"):
        r.mean(np.ones(5))
    with pytest.raises(ValueError, match="non-negative"):
        r.mean(-np.ones(6))
    with pytest.raises(ValueError, match="all zero"):
        R.random(seed=1, shape=(2, 3)).mean(np.array([[1.0, 1, 1], [0, 0, 0]]), axis=1)
    with pytest.raises(ValueError, match="empty"):
        R.identity(0).mean()
    assert R.identity().mean().single


def test_repr_is_scipys():
    for q in ([0, 0, 0, 1], [[0.0, 1, 0, 1], [0, 0, 1, 1]], [[[0, 0, 0, 1]]], np.zeros((0, 4))):
        if len(q) == 0:
            assert repr(R.identity(0)) == repr(S.identity(0))
            continue
        assert repr(R.from_quat(q)) == repr(S.from_quat(q))


def test_slerp_has_scipys_attributes_and_messages():
    times, rots = [0, 1, 3], R.from_euler("z", [[0], [90], [90]], degrees=True)
    s, ss = Slerp(times, rots), SSlerp(times, S.from_quat(rots.as_quat()))
    np.testing.assert_array_equal(s.times, ss.times)
    np.testing.assert_array_equal(s.rotations.as_quat(), rots.as_quat())
    with pytest.raises(TypeError, match="must be a `Rotation` instance"):
        Slerp(times, rots.as_quat())
    with pytest.raises(ValueError, match="Rotations with more than 1 leading"):
        Slerp([0, 1], R.identity(shape=(2, 2)))


def test_error_messages_hold_scipys_words():
    # The phrases scipy's own tests match, so that tests ported with the code pass too.
    cases = [
        (lambda: R.from_euler("xyz", [1, 2, 3, 4]), "Expected last dimension of `angles` to"),
        (lambda: R.random(2) * R.random(3), "Cannot broadcast"),
        (lambda: R.random(2).approx_equal(R.random(3)), "Expected broadcastable shapes in both rotations"),
        (lambda: R.random(2).apply(np.ones((3, 3))), "Cannot broadcast"),
        (lambda: R.identity().apply([1, 2]), "Expected input of shape"),
        (lambda: R.align_vectors([1, 2, 3, 4], [1, 2, 3]), "Expected input `a` to have shape"),
        (lambda: R.align_vectors([1, 2, 3], [1, 2, 3, 4]), "Expected input `b` to have shape"),
        (lambda: R.align_vectors([[[1, 2, 3]]], [[[1, 2, 3]]]), "Expected inputs `a` and `b` to have shape"),
        (lambda: R.identity() ** np.array([1, 2]), "Array exponent must be a scalar"),
    ]
    for call, words in cases:
        with pytest.raises(ValueError, match=words):
            call()
    with pytest.raises(NotImplementedError, match="modulus not supported"):
        pow(R.identity(), 1, 1)


def test_heavy_weights_align_as_an_infinite_one():
    # A weight 1e10 times the other's must give what an infinite one gives (scipy's test):
    # an eigenvector of the q-method's K loses what the light pair says to K's rounding.
    ds = S.from_rotvec(S.random(100, rng=0).as_rotvec() * 1e-4)
    b = np.array([[-1.0, 0, 0], [0, 1, 0]])
    for d in ds:
        a = np.array([d.apply([1.0, 0, 0]), [0.0, 1, 0]])
        exact, _ = R.align_vectors(a, b, weights=[np.inf, 1])
        heavy, _ = R.align_vectors(a, b, weights=[1e10, 1])
        np.testing.assert_allclose(heavy.as_matrix(), exact.as_matrix(), rtol=0, atol=1e-12)
        want, _ = S.align_vectors(a, b, weights=[1e10, 1])
        np.testing.assert_allclose(heavy.as_matrix(), want.as_matrix(), rtol=0, atol=1e-13)


def random_orthogonal_axes(g, k):
    """k axes of random lengths, each orthogonal to the next (the first and third need not be)."""
    n = [g.standard_normal(3)]
    for _ in range(k - 1):
        v = g.standard_normal(3)
        v -= v @ n[-1] / (n[-1] @ n[-1]) * n[-1]
        n.append(v)
    return np.array(n) * 10.0 ** g.uniform(-3, 3, (k, 1))


@pytest.mark.parametrize("order", ["e", "extrinsic", "i", "intrinsic"])
@pytest.mark.parametrize("k", [1, 2, 3])
def test_davenport_angles_are_scipys(order, k):
    g = np.random.default_rng(k)
    for _ in range(20):
        axes = random_orthogonal_axes(g, k)
        angles = g.uniform(-np.pi, np.pi, (50, k))
        want = S.from_davenport(axes, order, angles)
        got = R.from_davenport(axes, order, angles)
        assert abs(np.sum(got.as_quat() * want.as_quat(), axis=-1)).min() > 1 - 1e-13
        if k == 3:
            r = S.from_quat(g.standard_normal((50, 4)))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                a, b = R.from_quat(r.as_quat()).as_davenport(axes, order), r.as_davenport(axes, order)
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)


def test_davenport_of_basis_axes_is_euler():
    r = R.random(1000, seed=4)
    axes = np.eye(3)[[2, 0, 2]]
    np.testing.assert_allclose(r.as_davenport(axes, "i"), r.as_euler("ZXZ"), rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.as_davenport(np.eye(3), "e"), r.as_euler("xyz"), rtol=0, atol=1e-12)
    a = r.as_euler("zyx", degrees=True)
    back = R.from_davenport(np.eye(3)[[2, 1, 0]], "extrinsic", a, degrees=True)
    assert np.all(r.approx_equal(back, atol=1e-12))


def test_davenport_broadcasts_and_warns_and_refuses_as_scipy():
    g = np.random.default_rng(8)
    axes = np.array([random_orthogonal_axes(g, 3) for _ in range(4)])  # shape (4, 3, 3)
    angles = g.uniform(-1, 1, (2, 1, 3))
    got, want = R.from_davenport(axes, "e", angles), S.from_davenport(axes, "e", angles)
    assert got.shape == want.shape == (2, 4)
    assert R.from_davenport([0, 0, 2], "e", 0.5).single
    locked = R.from_euler("xyz", [20, 90, 0], degrees=True)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        got = locked.as_davenport(np.eye(3), "e", degrees=True)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        want = S.from_quat(locked.as_quat()).as_davenport(np.eye(3), "e", degrees=True)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    cases = [
        (lambda: R.from_davenport(np.eye(3), "x", [1, 2, 3]), "order should be"),
        (lambda: R.from_davenport(np.ones((3, 2)), "e", [1, 2, 3]), "Axes must be vectors of length 3"),
        (lambda: R.from_davenport(np.ones((4, 3)), "e", [1, 2, 3, 4]), "Expected up to 3 axes"),
        (lambda: R.from_davenport([[1, 0, 0], [1, 1, 0]], "e", [1, 2]), "Consecutive axes must be orthogonal"),
        (lambda: R.from_davenport(np.eye(3), "e", [1, 2]), "Expected `angles` to match number of axes"),
        (lambda: R.identity().as_davenport(np.eye(3)[:2], "e"), "Expected 3 axes"),
        (lambda: R.from_davenport([[0, 0, 0], [1, 0, 0]], "e", [1, 2]), "zero"),
    ]
    for call, words in cases:
        with pytest.raises(ValueError, match=words):
            call()


def random_rigid(g, n):
    from scipy.spatial.transform import RigidTransform

    t = g.standard_normal((n, 3)) * 10.0 ** g.uniform(-3, 3, (n, 1))
    return RigidTransform.from_components(t, S.from_quat(g.standard_normal((n, 4))))


def test_transform_has_rigid_transforms_forms_as_scipys():
    from scipy.spatial.transform import RigidTransform

    from frames3d import Transform

    g = np.random.default_rng(10)
    st = random_rigid(g, 500)
    t = Transform.from_matrix(st.as_matrix())
    assert np.all(np.abs(np.sum(t.rotation.as_quat() * st.rotation.as_quat(), axis=1)) > 1 - 1e-14)
    # Exponential coordinates, also of small and half turns.
    xi = np.concatenate([g.standard_normal((300, 3)) * 10.0 ** g.uniform(-9, 0.4, (300, 1)), g.standard_normal((300, 3))], axis=1)
    np.testing.assert_allclose(Transform.from_exp_coords(xi).as_matrix(), RigidTransform.from_exp_coords(xi).as_matrix(), rtol=0, atol=1e-12)
    np.testing.assert_allclose(t.as_exp_coords(), st.as_exp_coords(), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(Transform.from_exp_coords(t.as_exp_coords()).as_matrix(), t.as_matrix(), rtol=1e-12, atol=1e-9)
    # Dual quaternions, both orders, and unnormalised ones made unit as scipy does.
    for scalar_first in (False, True):
        want = st.as_dual_quat(scalar_first=scalar_first)
        got = t.as_dual_quat(scalar_first=scalar_first)
        sign = np.sign(np.sum(got[:, :4] * want[:, :4], axis=1))[:, None]
        np.testing.assert_allclose(got * sign, want, rtol=1e-12, atol=1e-9)
        d = g.standard_normal((200, 8))
        np.testing.assert_allclose(
            Transform.from_dual_quat(d, scalar_first=scalar_first).as_matrix(),
            RigidTransform.from_dual_quat(d, scalar_first=scalar_first).as_matrix(),
            rtol=1e-12,
            atol=1e-12,
        )
    # Powers along the screw, the exact inverse, the identity.
    for n in (0, 1, -1, 2, 0.5, -2.5):
        np.testing.assert_allclose((t**n).as_matrix(), (st**n).as_matrix(), rtol=1e-9, atol=1e-8)
    np.testing.assert_array_equal((t**-1).as_matrix(), t.inv().as_matrix())
    # Means along axes, with weights.
    t2, st2 = Transform.from_matrix(st.as_matrix().reshape(20, 25, 4, 4)), RigidTransform.from_matrix(st.as_matrix().reshape(20, 25, 4, 4))
    w = g.uniform(0.1, 2, (20, 25))
    for axis in (None, 0, 1):
        np.testing.assert_allclose(t2.mean(w, axis=axis).as_matrix(), st2.mean(w, axis=axis).as_matrix(), rtol=1e-9, atol=1e-9)
    joined = Transform.concatenate([t[0], t[1:4], Transform.identity()])
    assert joined.shape == (5,)
    np.testing.assert_array_equal(joined.as_matrix()[1:4], t[1:4].as_matrix())


def test_transform_rigid_forms_refuse_what_is_not_rigid():
    from frames3d import NotRotationError, Transform

    shear = Transform.from_matrix([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    for call in (lambda: shear.rotation, shear.as_exp_coords, shear.as_dual_quat, lambda: shear**0.5, shear.mean):
        with pytest.raises(NotRotationError):
            call()
    with pytest.raises(ValueError, match=r"\(6,\) or \(\.\.\., 6\)"):
        Transform.from_exp_coords([1, 2, 3])
    with pytest.raises(ValueError, match="Array exponent must be a scalar"):
        Transform.identity() ** np.array([1.0, 2.0])
    with pytest.raises(NotImplementedError, match="modulus not supported"):
        pow(Transform.identity(), 2, 3)


@pytest.mark.parametrize("name", ["C1", "C2", "C7", "D1", "D2", "D5", "T", "O", "I"])
@pytest.mark.parametrize("axis", ["X", "y", "Z"])
def test_groups_are_scipys(name, axis):
    got, want = R.create_group(name, axis), S.create_group(name, axis)
    assert len(got) == len(want)
    # The same rotations (each quaternion up to its sign), in any order.
    d = np.abs(got.as_quat() @ want.as_quat().T)
    assert np.all(np.abs(d.max(axis=1) - 1) < 1e-12) and np.all(np.abs(d.max(axis=0) - 1) < 1e-12)
    # A group: closed under composition.
    products = np.array([(a * b).as_quat() for a in got[:8] for b in got])
    assert np.all(np.abs(products @ got.as_quat().T).max(axis=1) > 1 - 1e-12)


def test_groups_refuse_what_scipy_refuses():
    for bad, words in ((3, "must be a string"), ("C0", "positive"), ("Q", "must be one of"), ("Cx", "must be one of")):
        with pytest.raises(ValueError, match=words):
            R.create_group(bad)
    for axis in ("A", "b", 0, False):
        with pytest.raises(ValueError, match="`axis` must be one of"):
            R.create_group("C1", axis)


def test_reduce_is_scipys_search():
    rng = np.random.default_rng(14)
    l, r, p = S.random(5, rng=rng), S.random(10, rng=rng), S.random(7, rng=rng)
    fl, fr, fp = (R.from_quat(x.as_quat()) for x in (l, r, p))
    reduced, li, ri = fp.reduce(fl, fr, return_indices=True)
    want, wl, wr = p.reduce(l, r, return_indices=True)
    np.testing.assert_array_equal(li, wl)
    np.testing.assert_array_equal(ri, wr)
    np.testing.assert_allclose(np.abs(np.sum(reduced.as_quat() * want.as_quat(), axis=1)), 1, atol=1e-12)
    g = R.create_group("I")
    assert np.all(g.reduce(g).magnitude() < 1e-12)
    assert g[-1].reduce(g).single
    single, a, b = R.identity().reduce(return_indices=True)
    assert single.single and a is None and b is None
    only_left, a, b = fp.reduce(fl, return_indices=True)
    assert a.shape == (7,) and b is None


def test_concatenate_refuses_different_trailing_shapes():
    with pytest.raises(ValueError, match="same shape after the first axis"):
        R.concatenate([R.identity(shape=(5, 2)), R.identity(1)])
    with pytest.raises(ValueError, match="same shape after the first axis"):
        R.concatenate([R.identity(), R.identity(shape=(2, 3))])
    assert R.concatenate([R.identity(shape=(2, 3)), R.identity(shape=(4, 3))]).shape == (6, 3)
    assert R.concatenate([R.identity(), R.identity(2)]).shape == (3,)


# Indices on a batch of shape (4, 3), with the shape numpy gives the selection.
SET_INDICES = [
    1,
    -1,
    slice(None),
    slice(3, 0, -2),
    [2, 0, 2],
    np.array([True, False, True, True]),
    (1, 2),
    (slice(None), 0),
    (Ellipsis, -1),
    (np.array([0, 3]), np.array([2, 1])),
    np.array([[True, False, True]] * 4),
]


@pytest.mark.parametrize("index", SET_INDICES, ids=repr)
def test_setitem_assigns_as_numpy_assigns(index):
    g = np.random.default_rng(7)
    q = g.normal(size=(4, 3, 4))
    selected = np.empty((4, 3))[index].shape
    # The same index on the arrays of quaternions and matrices: the batch axes, then all.
    on_batch = index if isinstance(index, tuple) else (index,)
    # Every value shape numpy broadcasts into the selection: itself, a single rotation,
    # its last axis alone, and with leading axes of length 1.
    values = [selected, (), selected[-1:], (1, 1) + selected]
    for vshape in values:
        r, want = R.from_quat(q), R.from_quat(q).as_quat()
        v = R.from_quat(g.normal(size=vshape + (4,)))
        want[on_batch + (slice(None),)] = v.as_quat()
        r[index] = v
        np.testing.assert_array_equal(r.as_quat(), want)
        t = Transform.from_components(g.normal(size=(4, 3, 3)), R.from_quat(q))
        w = Transform.from_components(g.normal(size=vshape + (3,)), v)
        want = t.as_matrix()
        want[on_batch + (slice(None),) * 2] = w.as_matrix()
        t[index] = w
        np.testing.assert_array_equal(t.as_matrix(), want)


def test_setitem_ports_scipys_and_refuses_what_it_refuses():
    r = R.random(10, rng=1)
    r[1:6] = R.random(5, rng=2)
    np.testing.assert_array_equal(r[1:6].as_quat(), R.random(5, rng=2).as_quat())
    r[:] = r  # both sides one object
    np.testing.assert_array_equal(r[1:6].as_quat(), R.random(5, rng=2).as_quat())
    with pytest.raises(TypeError, match="not subscriptable"):
        R.identity()[0] = R.identity()
    with pytest.raises(TypeError, match="Rotation object"):
        r[0] = 1
    with pytest.raises(TypeError, match="not subscriptable"):
        Transform.identity()[0] = Transform.identity()
    with pytest.raises(TypeError, match="Transform object"):
        Transform.identity(2)[0] = np.eye(4)
    # A value that does not broadcast, or a bad index, raises and changes nothing.
    before = r.as_quat()
    with pytest.raises(ValueError, match="could not broadcast"):
        r[0:2] = R.identity(3)
    with pytest.raises(IndexError):
        r[10] = R.identity()
    with pytest.raises(IndexError):
        r["a"] = R.identity()
    np.testing.assert_array_equal(r.as_quat(), before)


def test_setitem_changes_only_its_own_batch():
    t = Transform.from_translation([[1.0, 2, 3], [4, 5, 6]])
    inverse, picked = t.inv(), t[0]
    inverse[1] = Transform.from_translation([7.0, 8, 9])
    # The inverse shared t's storage: t is unchanged; the inverse reads back what was set.
    np.testing.assert_array_equal(t.translation, [[1.0, 2, 3], [4, 5, 6]])
    np.testing.assert_array_equal(inverse.translation, [[-1.0, -2, -3], [7, 8, 9]])
    np.testing.assert_array_equal(inverse.inv().translation, [[1.0, 2, 3], [-7, -8, -9]])
    np.testing.assert_array_equal(picked.translation, [1.0, 2, 3])
    # A float32 batch stays float32.
    r = R.from_quat(np.array([[0, 0, 0, 1.0]] * 3, dtype=np.float32))
    r[0] = R.from_euler("z", 90, degrees=True)
    assert r.as_quat().dtype == np.float32
    np.testing.assert_allclose(r[0].as_euler("xyz", degrees=True), [0, 0, 90], atol=1e-5)


def test_a_rotation_times_its_inverse_has_no_vector_part():
    # Products are summed in scipy's order, whose pairs cancel exactly: a rotation composed
    # with its inverse (or with itself, on an interval of a constant spline) turns by
    # exactly nothing, as scipy's does.
    r = R.from_quat(np.random.default_rng(4).normal(size=(10_000, 4)))
    for p in (r.inv() * r, r * r.inv()):
        np.testing.assert_array_equal(p.as_quat()[:, :3], 0.0)
        np.testing.assert_array_equal(p.magnitude(), 0.0)
    np.testing.assert_array_equal((r[0].inv() * r[0]).as_rotvec(), [0.0, 0.0, 0.0])


def test_transform_normalize_is_scipys_rigid_transform():
    from scipy.spatial.transform import RigidTransform

    g = np.random.default_rng(9)
    m = np.tile(np.eye(4), (20, 1, 1))
    m[:, :3, :3] = S.random(20, rng=g).as_matrix() + g.normal(size=(20, 3, 3)) * 1e-3
    m[:, :3, 3] = g.normal(size=(20, 3))
    want = RigidTransform(m, normalize=True).as_matrix()
    np.testing.assert_allclose(Transform(m, normalize=True).as_matrix(), want, rtol=0, atol=1e-12)
    # As given without it (an affine map kept exactly), and copy= changes nothing.
    np.testing.assert_array_equal(Transform(m, copy=False).as_matrix(), m)
    bad = np.diag([-1.0, 1, 1, 1])
    with pytest.raises(ValueError, match="Non-positive determinant"):
        Transform(bad, normalize=True)
    bad = np.eye(4)
    bad[3, 0] = 1.0
    with pytest.raises(ValueError, match="last row of transformation matrix 0"):
        Transform(bad, normalize=True)
    with pytest.raises(TypeError, match="Expected `rotation` to be a `Rotation` instance"):
        Transform.from_rotation(np.eye(3))
