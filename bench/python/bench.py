"""frames3d's Python package against its peers, in one run: scipy's Rotation, numpy's matrix
products, numpy-quaternion and PyGLM. One thread, CPU time (``time.process_time``), float64,
1,000,000 elements; every operation is timed ``--repeat`` times, the peers and frames3d
alternating, and the median is reported (the machines here are shared: compare within a run).
Writes docs/python-benchmarks.md (the table) and docs/python-benchmarks.svg (the chart).

    pip install ./python numpy-quaternion pyglm matplotlib pytransform3d
    python3 bench/python/bench.py [--n 1000000] [--repeat 7] [--buffer-cache BYTES]
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import time

# One thread for numpy's BLAS and for frames3d's long batches too, before they are imported.
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "FRAMES3D_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def per_element(f, n, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        f()
        times.append(time.process_time() - t0)
    return statistics.median(times) / n * 1e9


def per_call(f, calls=200_000, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(calls):
            f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) / calls * 1e9


def import_time(module):
    """What `import module` adds to Python's start, in ms: the cumulative times `python -X
    importtime` reports for the top-level imports that an empty program does not make (the
    least of five runs: a shared machine only ever adds time)."""

    def top_level(code):
        out = subprocess.run([sys.executable, "-X", "importtime", "-c", code], check=True, capture_output=True, text=True).stderr
        times = {}
        for line in out.splitlines():
            parts = line.removeprefix("import time:").split("|")
            if len(parts) == 3 and parts[1].strip().isdigit() and not parts[2].startswith("  "):
                times[parts[2].strip()] = int(parts[1])
        return times

    baseline = set(top_level("pass"))
    runs = [top_level(f"import {module}") for _ in range(5)]
    return min(sum(us for name, us in run.items() if name not in baseline) for run in runs) / 1e3


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument(
        "--buffer-cache",
        type=int,
        default=None,
        help="frames3d.set_buffer_cache(BYTES) before timing (0: every result in fresh memory)",
    )
    args = parser.parse_args()
    n, rep = args.n, args.repeat

    import glm
    import quaternion
    from scipy.spatial.transform import Rotation as S
    from scipy.spatial.transform import Slerp as SSlerp  # noqa: F401 (imported for the import row)

    import frames3d

    if args.buffer_cache is not None:
        frames3d.set_buffer_cache(args.buffer_cache)
    from frames3d import Rotation as R
    from frames3d import Transform as T

    g = np.random.default_rng(0)
    points = g.standard_normal((n, 3))
    q1, q2 = g.standard_normal((n, 4)), g.standard_normal((n, 4))
    q1 /= np.linalg.norm(q1, axis=1, keepdims=True)
    q2 /= np.linalg.norm(q2, axis=1, keepdims=True)
    t = g.uniform(0, 1, n)
    r1, r2, s1, s2 = R.from_quat(q1), R.from_quat(q2), S.from_quat(q1), S.from_quat(q2)
    n1, n2 = quaternion.as_quat_array(q1[:, [3, 0, 1, 2]]), quaternion.as_quat_array(q2[:, [3, 0, 1, 2]])
    mats = s1.as_matrix()
    one_r, one_s = R.from_quat(q1[0]), S.from_quat(q1[0])
    rot = one_s.as_matrix()
    tf = T.from_components([1.0, 2.0, 3.0], one_r)
    tm = tf.as_matrix()
    homogeneous = np.hstack([points, np.ones((n, 1))])

    rows = []  # (operation, [(peer, ns)], frames3d ns, target)

    def row(name, target, frames, peers, k=n, r=rep, floor=None):
        measured = {"frames3d": []} | {p: [] for p in peers}
        for _ in range(r):  # alternate, so that a slow moment hits every contender
            measured["frames3d"].append(per_element(frames, k, 1))
            for p, f in peers.items():
                measured[p].append(per_element(f, k, 1))
        med = {p: statistics.median(v) for p, v in measured.items()}
        copy = per_element(lambda: floor.copy(), k, r) if floor is not None else None
        rows.append((name, [(p, med[p]) for p in peers], med["frames3d"], target, copy))
        print(f"{name}: " + ", ".join(f"{p} {v:.2f}" for p, v in med.items()), flush=True)

    row("rotate points (one rotation, N points)", 2.5, lambda: one_r.apply(points),
        {"scipy `apply`": lambda: one_s.apply(points), "numpy `P @ R.T`": lambda: points @ rot.T}, floor=points)
    row("4×4 transform of points", 3, lambda: tf.apply(points),
        {"numpy `Ph @ T.T`": lambda: homogeneous @ tm.T}, floor=points)
    row("compose rotations pairwise", 4, lambda: r1 * r2,
        {"numpy-quaternion": lambda: n1 * n2, "scipy": lambda: s1[: n // 10] * s2[: n // 10]}, floor=q1)
    row("quaternion → matrix", 10, lambda: r1.as_matrix(), {"scipy": lambda: s1.as_matrix()}, floor=mats)
    row("matrix → quaternion", 15, lambda: R.from_matrix(mats).as_quat(),
        {"scipy": lambda: S.from_matrix(mats).as_quat(),
         "scipy `assume_valid`": lambda: S.from_matrix(mats, assume_valid=True).as_quat()})
    row("matrix → quaternion, `assume_valid`", 15, lambda: R.from_matrix(mats, assume_valid=True).as_quat(),
        {"scipy `assume_valid`": lambda: S.from_matrix(mats, assume_valid=True).as_quat()})
    row("Euler 'xyz' from matrices", 20, lambda: R.from_matrix(mats).as_euler("xyz"),
        {"scipy": lambda: S.from_matrix(mats).as_euler("xyz")})
    row("`as_euler('xyz')` alone", 20, lambda: r1.as_euler("xyz"), {"scipy": lambda: s1.as_euler("xyz")})
    row("slerp pairs", 20, lambda: r1.slerp(r2, t),
        {"numpy-quaternion": lambda: quaternion.slerp(n1, n2, 0.0, 1.0, t)})
    # scipy's pairwise compose is 500 ns an element: a tenth of the batch, scaled.
    name, peers, fr, target, copy = rows[2]
    rows[2] = (name, [(p, v * 10 if p == "scipy" else v) for p, v in peers], fr, target, copy)

    p = np.array([1.0, 2.0, 3.0])
    ra, rb = R.from_quat(q1[1]), R.from_quat(q2[1])
    sa, sb = S.from_quat(q1[1]), S.from_quat(q2[1])
    ga, gb, gv = glm.quat(*q1[1, [3, 0, 1, 2]]), glm.quat(*q2[1, [3, 0, 1, 2]]), glm.vec3(1, 2, 3)
    small = {}
    for _ in range(3):
        for k, f in (("frames3d", lambda: (ra * rb).apply(p)), ("PyGLM", lambda: (ga * gb) * gv)):
            small.setdefault(k, []).append(per_call(f, repeat=1))
        small.setdefault("scipy", []).append(per_call(lambda: (sa * sb).apply(p), calls=5000, repeat=1))
        small.setdefault("np.empty(3)", []).append(per_call(lambda: np.empty(3), repeat=1))
    small = {k: statistics.median(v) for k, v in small.items()}
    print("small op:", small, flush=True)

    # A frame graph of 1,000 frames (a random tree, depth about 10): get_transform between
    # random pairs, frames3d.FrameGraph against pytransform3d's TransformManager.
    from pytransform3d.transform_manager import TransformManager

    frames = [f"f{i}" for i in range(1000)]
    fg, tm = frames3d.FrameGraph(), TransformManager()
    for i in range(1, len(frames)):
        parent = frames[int(g.integers(max(0, i - 50), i))]
        m = np.eye(4)
        m[:3, :3] = S.from_quat(g.standard_normal(4)).as_matrix()
        m[:3, 3] = g.standard_normal(3)
        fg.add_transform(frames[i], parent, m)
        tm.add_transform(frames[i], parent, m)
    pairs = [(frames[int(a)], frames[int(b)]) for a, b in g.integers(0, len(frames), (200, 2))]
    it = iter(range(10**9))
    graph = {
        "frames3d": per_call(lambda: fg.get_transform(*pairs[next(it) % 200]), calls=20_000, repeat=3),
        "pytransform3d": per_call(lambda: tm.get_transform(*pairs[next(it) % 200]), calls=2_000, repeat=3),
    }
    print("graph:", graph, flush=True)

    imports = {m: statistics.median(import_time(m) for _ in range(7)) for m in ("frames3d", "scipy.spatial.transform", "numpy")}
    print("import:", imports, flush=True)

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    cpu = "an unknown CPU"
    if os.path.exists("/proc/cpuinfo"):
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), cpu)
    lines = [
        "# frames3d for Python: speed against its peers",
        "",
        f"Written by `bench/python/bench.py` on commit `{commit}` ({cpu}): one thread, CPU time, float64, "
        f"{n:,} elements, the median of {rep} runs in which frames3d and the peers alternate; "
        f"frames3d {frames3d.__version__}, scipy {__import__('scipy').__version__}, numpy {np.__version__}, "
        f"numpy-quaternion {quaternion.__version__}, PyGLM {glm.version_info if hasattr(glm, 'version_info') else glm.__version__}. "
        f"frames3d's buffer cache (`set_buffer_cache`) {frames3d.get_buffer_cache() / 2**20:g} MiB. "
        "The machines are shared: the ratios within a run are what to read.",
        "",
        "| operation (ns per element) | frames3d | best peer | peers | numpy copy of the largest input | target |",
        "|---|---:|---:|---|---:|---:|",
    ]
    for name, peers, fr, target, copy in rows:
        best = min(v for _, v in peers)
        mark = "" if fr <= target else " (over)"
        floor = f"{copy:.1f}" if copy is not None else "—"
        lines.append(
            f"| {name} | **{fr:.1f}** | {best:.1f} | " + ", ".join(f"{p} {v:.1f}" for p, v in peers) + f" | {floor} | ≤ {target}{mark} |"
        )
    lines.append(
        f"| one small op from Python, `(a * b).apply(p)` (ns per call) | **{small['frames3d']:.0f}** | {small['PyGLM']:.0f} | "
        f"PyGLM {small['PyGLM']:.0f}, scipy {small['scipy']:,.0f} | `np.empty(3)` {small['np.empty(3)']:.0f} | ≤ 81{'' if small['frames3d'] <= 81 else ' (over)'} |"
    )
    lines.append(
        f"| `FrameGraph.get_transform`, 1,000 frames (ns per call) | **{graph['frames3d']:,.0f}** | "
        f"{graph['pytransform3d']:,.0f} | pytransform3d `TransformManager` {graph['pytransform3d']:,.0f} | — | — |"
    )
    lines.append(
        f"| `import` (ms, `python -X importtime`) | **{imports['frames3d']:.1f}** | — | "
        f"scipy.spatial.transform {imports['scipy.spatial.transform']:.0f}, numpy {imports['numpy']:.0f} | — | ≤ 30 |"
    )
    lines += [
        "",
        "Reading it: the rows that move whole arrays (rotating points, 4×4 transforms, composing,",
        "quaternion → matrix) run at the speed of memory here; a plain numpy copy of the same bytes",
        "writes fresh pages, whose zeroing by the kernel is most of its time, where frames3d writes",
        "into the buffers of its freed results (`--buffer-cache 0` times it with fresh pages too).",
        "The compute-bound rows (matrix →",
        "quaternion, Euler angles, slerp) run four rotations at a time with AVX; one call from Python",
        f"makes a numpy array, which alone takes about as long as PyGLM's whole call (`np.empty(3)`",
        f"{small['np.empty(3)']:.0f} ns in this run). The machine is shared: compare within a run.",
        "docs/python.md has the analysis and the ranges over several runs.",
        "",
        "![frames3d against its peers](python-benchmarks.svg)",
        "",
    ]
    out = ROOT / "docs" / "python-benchmarks.md"
    out.write_text("\n".join(lines))
    print("\n".join(lines))

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.8))
    labels = [r[0] for r in rows]
    y = np.arange(len(rows))
    ax.barh(y - 0.2, [r[2] for r in rows], 0.4, label="frames3d", color="#2a7")
    ax.barh(y + 0.2, [min(v for _, v in r[1]) for r in rows], 0.4, label="best peer", color="#999")
    ax.set_yticks(y, labels)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("ns per element (log scale; shorter is faster)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(ROOT / "docs" / "python-benchmarks.svg")


if __name__ == "__main__":
    main()
