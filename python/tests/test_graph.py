"""frames3d.FrameGraph against pytransform3d's TransformManager: the same add_transform calls
(edges given in random directions, so that the graph must re-orient and re-root its trees),
the same get_transform answers between every pair of frames."""

import numpy as np
import pytest
from pytransform3d.transform_manager import TransformManager
from scipy.spatial.transform import Rotation as S

import frames3d
from frames3d import FrameGraph


def random_rigid(g):
    m = np.eye(4)
    m[:3, :3] = S.from_quat(g.standard_normal(4)).as_matrix()
    m[:3, 3] = g.standard_normal(3) * 10.0 ** g.uniform(-3, 3)
    return m


@pytest.mark.parametrize("seed", range(8))
def test_random_forests_agree_with_pytransform3d(seed):
    g = np.random.default_rng(seed)
    names = [f"f{i}" for i in range(25)]
    tm, fg = TransformManager(), FrameGraph()
    component = {n: n for n in names}

    def find(n):
        while component[n] != n:
            n = component[n]
        return n

    added = 0
    while added < 20:
        a, b = g.choice(names, 2, replace=False)
        if find(a) == find(b):
            continue
        component[find(a)] = find(b)
        m = random_rigid(g)
        tm.add_transform(a, b, m)
        fg.add_transform(a, b, m)
        added += 1
    for a in fg.nodes:
        for b in fg.nodes:
            connected = find(a) == find(b)
            if connected:
                want = tm.get_transform(a, b)
                np.testing.assert_allclose(fg.get_transform(a, b), want, atol=1e-9 * (1 + np.abs(want).max()))
            else:
                with pytest.raises(KeyError):
                    fg.get_transform(a, b)
                with pytest.raises(KeyError):
                    tm.get_transform(a, b)
    assert fg.connected_components() == tm.connected_components()
    assert sorted(fg.nodes) == sorted(tm.nodes)
    # The graph from pytransform3d's dict answers the same.
    again = FrameGraph.from_dict(tm.to_dict())
    a, b = fg.nodes[0], fg.nodes[-1]
    if fg.can_lookup(b, a):
        np.testing.assert_allclose(again.get_transform(a, b), fg.get_transform(a, b), atol=1e-9)


def test_redundant_transforms_are_kept_only_when_they_agree():
    g = np.random.default_rng(3)
    m1, m2 = random_rigid(g), random_rigid(g)
    fg = FrameGraph().add_transform("a", "b", m1).add_transform("b", "c", m2)
    fg.add_transform("a", "c", m2 @ m1)  # agrees with the path: accepted, nothing changes
    with pytest.raises(frames3d.GraphError, match="disagrees"):
        fg.add_transform("a", "c", m1)
    assert fg.check_consistency()
    np.testing.assert_allclose(fg.get_transform("a", "c"), m2 @ m1)


def test_replacing_removing_and_errors():
    g = np.random.default_rng(4)
    m1, m2 = random_rigid(g), random_rigid(g)
    fg = FrameGraph().add_transform("a", "b", m1)
    fg.add_transform("b", "a", m2)  # the same edge, the other way: replaces it
    np.testing.assert_allclose(fg.get_transform("b", "a"), m2)
    fg.remove_transform("a", "b")
    assert not fg.can_lookup("a", "b")
    with pytest.raises(frames3d.UnknownFrameError, match="did you mean"):
        fg.get_transform("a", "bb")
    with pytest.raises(frames3d.NotConnectedError):
        fg.get_transform("a", "b")
    with pytest.raises(frames3d.SingularMatrixError):
        fg.add_transform("a", "b", np.diag([1.0, 0.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match=r"\(4, 4\)"):
        fg.add_transform("a", "b", np.eye(3))
    assert sorted(fg.nodes) == ["a", "b"] and "a" in fg and len(fg) == 2
    fg.remove_frame("a")
    assert fg.nodes == ["b"]


def test_pytransform3d_code_ports_unchanged():
    # Its messages' words (which its users' tests match), a removal of what is not there as
    # a no-op, and pickling.
    fg = FrameGraph().add_transform("A", "B", np.eye(4)).add_transform("C", "D", np.eye(4))
    with pytest.raises(KeyError, match='Cannot compute path from frame "A" to frame "D"'):
        fg.get_transform("A", "D")
    with pytest.raises(KeyError, match="Unknown frame"):
        fg.get_transform("A", "G")
    with pytest.raises(KeyError, match="not in the graph"):
        fg.remove_frame("Any")
    fg.add_transform("B", "C", np.eye(4))
    fg.remove_transform("B", "C").remove_transform("B", "C").remove_transform("B", "Nowhere")
    assert fg.connected_components() == 2
    import pickle

    g = np.random.default_rng(6)
    m = random_rigid(g)
    fg.add_transform("B", "C", m)
    fg.set_transform_at("world", "robot", m, 1.0)
    fg.set_transform_at("world", "robot", np.eye(4), 2.0)
    back = pickle.loads(pickle.dumps(fg))
    assert sorted(back.nodes) == sorted(fg.nodes)
    np.testing.assert_array_equal(back.get_transform("A", "D"), fg.get_transform("A", "D"))
    # Stamps are kept as quaternions and written as matrices: read back, to rounding.
    for t in (1.0, 1.25, 2.0):
        np.testing.assert_allclose(back.lookup_at("world", "robot", t), fg.lookup_at("world", "robot", t), atol=1e-15)


def test_tf2_names_stamped_and_json():
    fg = FrameGraph()
    for k, t in enumerate([0.0, 1.0, 2.0]):
        m = np.eye(4)
        m[:3, 3] = [k * 2.0, 0, 0]
        fg.set_transform_at("world", "robot", m, t)
    np.testing.assert_allclose(fg.lookup_at("world", "robot", 1.5)[:3, 3], [3.0, 0, 0])
    with pytest.raises(frames3d.GraphError, match="after"):
        fg.lookup_at("world", "robot", 3.0)
    back = FrameGraph.from_json(fg.to_json())
    np.testing.assert_allclose(back.lookup_at("world", "robot", 0.5), fg.lookup_at("world", "robot", 0.5))
