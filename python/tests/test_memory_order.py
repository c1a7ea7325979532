"""Every call that reads an array gives the same answer whatever the array's memory order:
C order, Fortran order (a transpose, `np.asfortranarray`, `np.vstack(...).T`), strided views,
reversed ones — small arrays (copied at once) and large ones (borrowed)."""

import numpy as np
import pytest

from frames3d import Frame, FrameGraph, Rotation, Slerp, Transform, gl


def orders(a):
    """`a` in C order, in Fortran order, as a strided view and reversed (same values)."""
    a = np.ascontiguousarray(a)
    spaced = np.zeros(a.shape[:-1] + (2 * a.shape[-1],), a.dtype)
    spaced[..., ::2] = a
    reversed_ = np.ascontiguousarray(a[::-1])[::-1]
    out = [a, np.asfortranarray(a), spaced[..., ::2], reversed_]
    assert not out[1].flags.c_contiguous or a.ndim < 2 or 1 in a.shape
    return out


def rigid(g, n):
    m = np.tile(np.eye(4), (n, 1, 1))
    m[:, :3, :3] = Rotation.from_quat(g.standard_normal((n, 4))).as_matrix()
    m[:, :3, 3] = g.standard_normal((n, 3))
    return m


@pytest.mark.parametrize("n", [1, 5, 40, 3000])
def test_every_reader_ignores_memory_order(n):
    g = np.random.default_rng(n)
    quats, vecs, mats = g.standard_normal((n, 4)), g.standard_normal((n, 3)), rigid(g, n)
    angles = g.uniform(-3, 3, (n, 3))
    r = Rotation.from_quat(quats)
    cases = [
        (lambda a: Rotation.from_quat(a).as_quat(), quats),
        (lambda a: Rotation.from_quat(a, scalar_first=True).as_quat(), quats),
        (lambda a: Rotation.from_matrix(a).as_quat(), mats[:, :3, :3]),
        (lambda a: Rotation.from_matrix(a, assume_valid=True).as_quat(), mats[:, :3, :3]),
        (lambda a: Rotation.from_rotvec(a).as_quat(), vecs),
        (lambda a: Rotation.from_mrp(a).as_quat(), vecs),
        (lambda a: Rotation.from_euler("xyz", a).as_quat(), angles),
        (lambda a: Rotation.from_davenport(np.eye(3), "e", a).as_quat(), angles),
        (lambda a: r.apply(a), vecs),
        (lambda a: r[0].apply(a), vecs),
        (lambda a: r[0].apply(a.astype(np.float32)), vecs),
        (lambda a: r.mean(a[:, 0] ** 2).as_quat(), vecs),
        (lambda a: Rotation.align_vectors(a, vecs[::-1])[0].as_quat(), vecs),
        (lambda a: Transform.from_matrix(a).as_matrix(), mats),
        (lambda a: Transform.from_matrix(mats).apply(a), vecs),
        (lambda a: Transform.from_components(a, r).as_matrix(), vecs),
        (lambda a: Transform.from_exp_coords(a).as_matrix(), np.concatenate([vecs, angles], axis=1)),
        (lambda a: Transform.from_dual_quat(a).as_matrix(), np.concatenate([quats, angles[:, :2] @ np.ones((2, 4))], axis=1)),
        (lambda a: Slerp(np.arange(n + 1.0), Rotation.from_quat(np.vstack([quats, quats[:1]])))(a[:, 0] % n).as_quat(), np.abs(vecs)),
    ]
    for k, (call, base) in enumerate(cases):
        want = call(np.ascontiguousarray(base))
        for i, a in enumerate(orders(base)):
            np.testing.assert_array_equal(call(a), want, err_msg=f"case {k}, order {i}")
    m = mats[0]
    for a in orders(m):
        np.testing.assert_array_equal(FrameGraph().add_transform("a", "b", a).get_transform("a", "b"), m)
        c = gl.Context()
        c.load_matrix(a)
        np.testing.assert_array_equal(c.current_matrix(), _loaded(m))
    for a in orders(np.eye(3) * 2.0):
        np.testing.assert_array_equal(Frame(*a).matrix(), Frame(*np.eye(3) * 2.0).matrix())


def _loaded(m):
    c = gl.Context()
    c.load_matrix(np.ascontiguousarray(m))
    return c.current_matrix()
