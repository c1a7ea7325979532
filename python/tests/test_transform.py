"""frames3d.Transform against scipy's RigidTransform and numpy's matrix products."""

import pickle

import numpy as np
import pytest
from scipy.spatial.transform import RigidTransform, Rotation as S

import frames3d
from frames3d import Rotation, Slerp, Transform


def random_affine(g, n, scale=1.0):
    m = np.zeros((n, 4, 4))
    m[:, :3, :3] = g.standard_normal((n, 3, 3)) * scale
    m[:, :3, 3] = g.standard_normal((n, 3)) * 10.0 ** g.uniform(-5, 5, (n, 1))
    m[:, 3, 3] = 1
    return m


def test_rigid_transforms_agree_with_scipy():
    g = np.random.default_rng(1)
    q, d = g.standard_normal((500, 4)), g.standard_normal((500, 3)) * 100
    t = Transform.from_components(d, Rotation.from_quat(q))
    s = RigidTransform.from_components(d, S.from_quat(q))
    np.testing.assert_allclose(t.as_matrix(), s.as_matrix(), atol=1e-13)
    p = g.standard_normal((500, 3)) * 50
    np.testing.assert_allclose(t.apply(p), s.apply(p), atol=1e-12)
    np.testing.assert_allclose(t.apply(p, inverse=True), s.apply(p, inverse=True), atol=1e-12)
    np.testing.assert_allclose((t * t[::-1]).as_matrix(), (s * s[::-1]).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(t[7].apply(p), s[7].apply(p), atol=1e-12)
    np.testing.assert_allclose(t.translation, d)


@pytest.mark.parametrize("scale", [1e-100, 1e-5, 1.0, 1e5, 1e100])
def test_affine_inverses_are_exact_at_every_scale(scale):
    g = np.random.default_rng(int(np.log10(scale)) + 200)
    m = random_affine(g, 300, scale)
    t = Transform.from_matrix(m)
    inv = t.inv().as_matrix()
    np.testing.assert_allclose(inv, np.linalg.inv(m), rtol=1e-6, atol=1e-300 + 1e-9 * np.abs(np.linalg.inv(m)).max())
    p = g.standard_normal((300, 3))
    want = np.einsum("nij,nj->ni", m[:, :3, :3], p) + m[:, :3, 3]
    np.testing.assert_allclose(t.apply(p), want, rtol=1e-12, atol=1e-12 * np.abs(want).max())
    np.testing.assert_allclose(t.apply_vectors(p), np.einsum("nij,nj->ni", m[:, :3, :3], p), rtol=1e-12, atol=1e-300 + 1e-12 * scale * 10)


def test_singular_and_non_affine_matrices_raise_typed_errors():
    with pytest.raises(frames3d.SingularMatrixError, match="matrix 1"):
        Transform.from_matrix(np.stack([np.eye(4), np.diag([1.0, 0.0, 1.0, 1.0])]))
    bad = np.eye(4)
    bad[3, 0] = 1
    with pytest.raises(frames3d.NotAffineError):
        Transform.from_matrix(bad)
    with pytest.raises(ValueError, match=r"\(4, 4\)"):
        Transform.from_matrix(np.eye(3))
    with pytest.raises(frames3d.NonFiniteError):
        Transform.from_matrix(np.full((4, 4), np.nan))
    # Nearly singular: never Ok with a wrong inverse.
    near = np.eye(4)
    near[0, 1] = near[1, 0] = 1.0
    near[1, 1] = 1.0 + 2.0**-52  # condition number about 1.6e16
    with pytest.raises(frames3d.SingularMatrixError):
        Transform.from_matrix(near)


def test_points_keep_their_dtype_and_broadcast():
    t = Transform.from_components([1, 2, 3])
    assert t.apply(np.zeros((4, 3), np.float32)).dtype == np.float32
    assert Transform.identity(4).apply(np.zeros(3)).shape == (4, 3)
    with pytest.raises(ValueError, match="broadcast"):
        Transform.identity(4).apply(np.zeros((3, 3)))


def test_slerp_agrees_with_scipy():
    from scipy.spatial.transform import Slerp as SSlerp

    key = Rotation.random(6, seed=3)
    times = np.array([0.0, 0.5, 2.0, 2.5, 4.0, 7.0])
    t = np.linspace(0, 7, 101)
    got = Slerp(times, key)(t).as_quat()
    want = SSlerp(times, S.from_quat(key.as_quat()))(t).as_quat()
    assert np.all(np.abs(np.abs(np.sum(got * want, axis=1)) - 1) < 1e-12)
    # Times in no order, over several of the blocks the interpolation works in (and a part
    # block): each the slerp of its own neighbours.
    t = np.random.default_rng(4).uniform(0, 7, 1000)
    t[::97] = times[np.arange(len(t[::97])) % len(times)]
    got = Slerp(times, key)(t).as_quat()
    want = SSlerp(times, S.from_quat(key.as_quat()))(t).as_quat()
    assert np.all(np.abs(np.abs(np.sum(got * want, axis=1)) - 1) < 1e-12)
    with pytest.raises(ValueError, match="range"):
        Slerp(times, key)(7.5)


def test_rigid_components_as_scipy():
    g = np.random.default_rng(7)
    q, d = g.standard_normal((50, 4)), g.standard_normal((50, 3))
    t = Transform.from_components(d, Rotation.from_quat(q))
    s = RigidTransform.from_components(d, S.from_quat(q))
    td, tr = t.as_components()
    sd, sr = s.as_components()
    np.testing.assert_allclose(td, sd, atol=1e-15)
    np.testing.assert_allclose(tr.as_matrix(), sr.as_matrix(), atol=1e-14)
    np.testing.assert_allclose(Transform.from_translation(d).as_matrix(), RigidTransform.from_translation(d).as_matrix())
    np.testing.assert_allclose(Transform.from_rotation(Rotation.from_quat(q)).as_matrix(), RigidTransform.from_rotation(S.from_quat(q)).as_matrix(), atol=1e-15)
    with pytest.raises(frames3d.NotRotationError):
        Transform.from_matrix(np.diag([2.0, 1.0, 1.0, 1.0])).as_components()


def test_an_inverse_shares_the_batch_and_reads_it_the_other_way():
    g = np.random.default_rng(21)
    q, d = g.standard_normal((30, 4)), g.standard_normal((30, 3))
    t = Transform.from_components(d, Rotation.from_quat(q))
    inv = t.inv()
    want = Transform.from_matrix(t.as_matrix(inverse=True))
    np.testing.assert_array_equal(inv.as_matrix(), t.as_matrix(inverse=True))
    np.testing.assert_array_equal(inv.as_matrix(inverse=True), t.as_matrix())
    np.testing.assert_array_equal(inv.inv().as_matrix(), t.as_matrix())
    np.testing.assert_array_equal(inv[3:7].as_matrix(), t.as_matrix(inverse=True)[3:7])
    np.testing.assert_array_equal(inv[5].as_matrix(), t.as_matrix(inverse=True)[5])
    np.testing.assert_array_equal(inv.translation, t.as_matrix(inverse=True)[:, :3, 3])
    p = g.standard_normal((30, 3))
    np.testing.assert_array_equal(inv.apply(p), t.apply(p, inverse=True))
    np.testing.assert_array_equal(inv.apply_vectors(p, inverse=True), t.apply_vectors(p))
    np.testing.assert_array_equal((inv * t).as_matrix(), (want * t).as_matrix())
    np.testing.assert_array_equal((t * inv).as_matrix(), (t * want).as_matrix())
    shift, rot = inv.as_components()
    np.testing.assert_allclose(shift, want.translation, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(inv)).as_matrix(), inv.as_matrix())
    assert repr(inv[0]) == f"Transform.from_matrix({inv[0].as_matrix().tolist()})"
