"""The buffer cache (python/src/alloc.rs): large freed results are kept for the next large
result, within the limit, and a result made into a kept buffer is the same as one made into
fresh memory."""

import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as S

import frames3d
from frames3d import Rotation

held = frames3d._frames3d._buffer_cache_held
MiB = 1 << 20
glibc = sys.platform == "linux" and os.confstr("CS_GNU_LIBC_VERSION") is not None


@pytest.fixture
def cache():
    before = frames3d.get_buffer_cache()
    frames3d.set_buffer_cache(256 * MiB)
    yield
    frames3d.set_buffer_cache(before)


@pytest.mark.skipif(not glibc, reason="the cache needs glibc's malloc_usable_size; elsewhere it is off")
def test_a_freed_large_result_is_kept_and_reused(cache):
    r = Rotation.from_quat(np.random.default_rng(0).normal(size=(200_000, 4)))  # 6.4 MB
    m = r.as_matrix()  # 14.4 MB
    del m
    assert held() >= 14_400_000
    before = held()
    m = r.as_matrix()  # into the kept block
    assert held() < before
    del m
    assert held() >= 14_400_000


@pytest.mark.skipif(not glibc, reason="the cache needs glibc's malloc_usable_size; elsewhere it is off")
def test_the_limit_bounds_what_is_held(cache):
    rng = np.random.default_rng(1)
    frames3d.set_buffer_cache(20 * MiB)
    for n in (200_000, 300_000, 250_000, 400_000):
        Rotation.from_quat(rng.normal(size=(n, 4))).as_matrix()
        assert held() <= 20 * MiB
    frames3d.set_buffer_cache(0)
    assert held() == 0
    Rotation.from_quat(rng.normal(size=(300_000, 4))).as_matrix()
    assert held() == 0


def test_results_in_reused_buffers_are_right(cache):
    rng = np.random.default_rng(2)
    for n in (300_000, 300_000, 200_000, 300_000):
        q = rng.normal(size=(n, 4))
        got = Rotation.from_quat(q).as_matrix()
        np.testing.assert_allclose(got, S.from_quat(q).as_matrix(), rtol=0, atol=1e-14)
        angles = Rotation.from_matrix(got).as_euler("xyz")
        np.testing.assert_allclose(angles, S.from_matrix(got).as_euler("xyz"), rtol=0, atol=1e-12)
        # Written into, a result is the caller's own; the next result is not affected.
        got[:] = np.nan
        assert np.isfinite(Rotation.from_quat(q).as_matrix()).all()


def test_the_environment_sets_the_limit():
    code = "import frames3d; print(frames3d.get_buffer_cache())"
    env = {**os.environ, "FRAMES3D_BUFFER_CACHE": "12345"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "12345"
    env.pop("FRAMES3D_BUFFER_CACHE")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == str(256 * MiB)


def test_a_negative_limit_is_a_value_error():
    with pytest.raises(ValueError, match="at least 0 bytes, got -5"):
        frames3d.set_buffer_cache(-5)
