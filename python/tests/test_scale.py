"""Beyond one call: the batch functions inside dask.array.map_blocks (dask's local
schedulers, threads and one process), and from several Python threads at once (the GIL is
released for long batches, so they run in parallel and must not interfere)."""

from concurrent.futures import ThreadPoolExecutor

import dask
import dask.array as da
import numpy as np
from scipy.spatial.transform import Rotation as S

from frames3d import Rotation, Transform


def test_map_blocks_over_a_chunked_point_cloud():
    g = np.random.default_rng(0)
    points = g.standard_normal((200_000, 3))
    cloud = da.from_array(points, chunks=(30_000, 3))
    r = Rotation.from_euler("xyz", [10, 20, 30], degrees=True)
    t = Transform.from_components([1.0, 2.0, 3.0], r)
    rotated = cloud.map_blocks(r.apply, dtype=np.float64)
    moved = cloud.map_blocks(t.apply, dtype=np.float64)
    want = S.from_euler("xyz", [10, 20, 30], degrees=True).apply(points)
    for scheduler in ("threads", "synchronous"):
        with dask.config.set(scheduler=scheduler):
            np.testing.assert_allclose(rotated.compute(), want, atol=1e-14)
            np.testing.assert_allclose(moved.compute(), want + [1.0, 2.0, 3.0], atol=1e-13)
    # A batch of rotations against blocks of the same rows.
    quats = da.from_array(g.standard_normal((200_000, 4)), chunks=(30_000, 4))
    per_row = da.map_blocks(lambda q, p: Rotation.from_quat(q).apply(p), quats, cloud, dtype=np.float64)
    np.testing.assert_allclose(per_row.compute(), S.from_quat(quats.compute()).apply(points), atol=1e-13)


def test_threads_share_nothing_and_agree():
    g = np.random.default_rng(1)
    batches = [g.standard_normal((100_000, 3)) for _ in range(8)]
    r = Rotation.random(100_000, seed=3)
    want = [S.from_quat(r.as_quat()).apply(b) for b in batches]
    with ThreadPoolExecutor(4) as pool:
        got = list(pool.map(r.apply, batches))
    for w, x in zip(want, got):
        np.testing.assert_allclose(x, w, atol=1e-14)
