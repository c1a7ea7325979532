"""Times pytransform3d's TransformManager on random trees like bench/examples/graph.rs's:
frame i's parent a uniformly chosen earlier frame of depth below 30, rigid transforms, lookups
between random pairs. Prints JSON: {"sizes": [{"frames": N, "lookup_ns": T, "add_ns": A}, ...]}.

    python3 bench/graph/pytransform3d_bench.py [--max 1000]
"""

import argparse
import json
import time

import numpy as np
from pytransform3d.transform_manager import TransformManager
from pytransform3d.transformations import transform_from
from pytransform3d.rotations import matrix_from_axis_angle


def tree(n, rng):
    parents, depth = [None], [0]
    for i in range(1, n):
        p = int(rng.integers(i))
        while depth[p] >= 30:
            p = int(rng.integers(i))
        parents.append(p)
        depth.append(depth[p] + 1)
    return parents


def rigid(rng):
    axis = rng.uniform(-0.5, 0.5, 3)
    axis /= np.linalg.norm(axis)
    r = matrix_from_axis_angle(np.hstack((axis, rng.uniform(0, 6))))
    return transform_from(r, rng.uniform(0, 1, 3))


def measure(n, rng, budget):
    parents = tree(n, rng)
    names = [f"frame_{i}" for i in range(n)]
    tm = TransformManager(check=False)
    start = time.perf_counter()
    for c, p in enumerate(parents):
        if p is not None:
            tm.add_transform(names[c], names[p], rigid(rng))
    add_ns = (time.perf_counter() - start) / max(n - 1, 1) * 1e9
    pairs = [(names[int(rng.integers(n))], names[int(rng.integers(n))]) for _ in range(1000)]
    tm.get_transform(*pairs[0])  # the first call builds the graph's shortest paths
    times = []
    deadline = time.perf_counter() + budget
    for a, b in pairs[1:]:
        t0 = time.perf_counter()
        tm.get_transform(b, a)  # maps b coordinates to a's: lookup(a, b)
        times.append(time.perf_counter() - t0)
        if time.perf_counter() > deadline and len(times) >= 5:
            break
    return {"frames": n, "lookup_ns": float(np.median(times) * 1e9), "add_ns": add_ns, "lookups": len(times)}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--max", type=int, default=1_000)
    parser.add_argument("--budget", type=float, default=10.0, help="seconds of lookups per size")
    args = parser.parse_args()
    rng = np.random.default_rng(0x5EED)
    sizes = [n for n in (10, 100, 1_000, 10_000, 100_000) if n <= args.max]
    print(json.dumps({"sizes": [measure(n, rng, args.budget) for n in sizes]}))


if __name__ == "__main__":
    main()
