"""The lecture's examples in Python: the change of frames, the 45° rotation about (1, 2, 3)
through (4, 5, 6) three ways, the alignment product's factors, and quaternions."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S

import frames3d
from frames3d import Frame, Rotation, Transform, alignment_factors, gl

P0 = np.array([4.0, 5.0, 6.0])
AXIS = np.array([1.0, 2.0, 3.0])


def test_the_45_degree_example_three_ways():
    closed = Transform.rotation_about(AXIS, 45, P0, degrees=True)
    r = Rotation.from_axis_angle(AXIS, 45, degrees=True)
    composed = Transform.from_components(P0) * Transform.from_components(rotation=r) * Transform.from_components(-P0)
    f = alignment_factors(AXIS, 45, degrees=True)
    t = np.eye(4)
    t[:3, 3] = P0
    ti = np.eye(4)
    ti[:3, 3] = -P0
    product = t @ f[0] @ f[1] @ f[2] @ f[3] @ f[4] @ ti
    np.testing.assert_allclose(closed.as_matrix(), composed.as_matrix(), atol=1e-14)
    np.testing.assert_allclose(closed.as_matrix(), product, atol=1e-14)
    # Points on the axis stay put; the inverse undoes.
    on_axis = P0 + np.outer(np.linspace(-3, 3, 7), AXIS)
    np.testing.assert_allclose(closed.apply(on_axis), on_axis, atol=1e-13)
    p = np.random.default_rng(1).standard_normal((100, 3))
    np.testing.assert_allclose(closed.inv().apply(closed.apply(p)), p, atol=1e-14)
    # OpenGL's float32 answer (bit for bit with Mesa in test_gl.py) agrees to float32.
    ctx = gl.Context()
    ctx.translate(4, 5, 6)
    ctx.rotate(45, 1, 2, 3)
    ctx.translate(-4, -5, -6)
    np.testing.assert_allclose(ctx.current_matrix(), closed.as_matrix(), atol=2e-6)


def test_the_alignment_factors_take_the_axis_onto_z():
    g = np.random.default_rng(2)
    for axis in list(g.standard_normal((50, 3)) * 10.0 ** g.uniform(-100, 100, (50, 1))) + [np.array([-2.0, 0, 0])]:
        rx_inv, ry_inv, rz, ry, rx = alignment_factors(axis, 0.7)
        u = axis / np.linalg.norm(axis)
        np.testing.assert_allclose((ry @ rx)[:3, :3] @ u, [0, 0, 1], atol=1e-15)
        np.testing.assert_allclose(rx_inv, rx.T)
        np.testing.assert_allclose(ry_inv, ry.T)
        product = rx_inv @ ry_inv @ rz @ ry @ rx
        np.testing.assert_allclose(product[:3, :3], S.from_rotvec(u * 0.7).as_matrix(), atol=1e-15)
    with pytest.raises(frames3d.DegenerateError):
        alignment_factors([0, 0, 0], 1.0)


def test_the_lecture_prints_ry_with_its_signs_swapped():
    _, _, _, ry, rx = alignment_factors(AXIS, 0.0)
    u = AXIS / np.linalg.norm(AXIS)
    d = np.hypot(u[1], u[2])
    printed = np.array([[d, 0, u[0]], [0, 1, 0], [-u[0], 0, d]])  # the lecture's Ry(θy)
    assert not np.allclose(printed @ rx[:3, :3] @ u, [0, 0, 1])
    np.testing.assert_allclose(ry[:3, :3] @ rx[:3, :3] @ u, [0, 0, 1], atol=1e-15)


@pytest.mark.parametrize("seed", range(5))
def test_change_of_frames_a_equals_m_transpose_b(seed):
    g = np.random.default_rng(seed)
    scale = 10.0 ** g.uniform(-50, 50)
    # The origin at the basis's scale: points are then resolvable in local coordinates.
    u, q0 = g.standard_normal((3, 3)) * scale, g.standard_normal(3) * scale
    f = Frame(u[0], u[1], u[2], q0)
    mt = np.column_stack([u[0], u[1], u[2], q0])
    b = g.standard_normal((20, 3))
    a = f.point(b)
    np.testing.assert_allclose(a, b @ mt[:, :3].T + q0, rtol=1e-12, atol=1e-12 * np.abs(a).max())
    np.testing.assert_allclose(f.point_coordinates(a), b, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(f.vector_coordinates(f.vector(b)), b, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(f.matrix().T[:3], mt)  # M's rows are the u's and q0: a = Mᵀ b
    np.testing.assert_allclose(f.to_parent().apply(b), a, rtol=1e-12, atol=1e-12 * np.abs(a).max())
    with pytest.raises(frames3d.DegenerateError):
        Frame(u[0], u[1], u[0] + u[1], q0)


def hamilton(p, q):
    """The lecture's quaternion product, scalar first: (s1 s2 − v1·v2, s1 v2 + s2 v1 + v1 × v2)."""
    s1, v1, s2, v2 = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])


def test_quaternions_rotate_as_r_p_r_inverse():
    g = np.random.default_rng(4)
    for _ in range(50):
        q = g.standard_normal(4)
        q /= np.linalg.norm(q)
        v = g.standard_normal(3)
        r = Rotation.from_quat(q, scalar_first=True)
        conj = q * [1, -1, -1, -1]
        sandwich = hamilton(hamilton(q, np.concatenate([[0], v])), conj)
        np.testing.assert_allclose(r.apply(v), sandwich[1:], atol=1e-14)
        # r⁻¹ p r (the lecture's order) rotates the other way.
        wrong = hamilton(hamilton(conj, np.concatenate([[0], v])), q)
        np.testing.assert_allclose(r.apply(v, inverse=True), wrong[1:], atol=1e-14)
    # The inverse of a quaternion is a*/|a|², not a*/|a|: the lecture's rule fails off the unit sphere.
    a = np.array([2.0, 0.0, 0.0, 0.0])
    assert not np.allclose(hamilton(a, a * [1, -1, -1, -1] / np.linalg.norm(a)), [1, 0, 0, 0])
    np.testing.assert_allclose(hamilton(a, a * [1, -1, -1, -1] / (a @ a)), [1, 0, 0, 0])
