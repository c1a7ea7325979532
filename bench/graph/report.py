"""Runs the frame-graph benchmarks in one go — frames3d-graph and a naive path search
(bench/examples/graph.rs) and pytransform3d's TransformManager (pytransform3d_bench.py) — and
writes the table (markdown, to standard output and bench/graph/results/<commit>.md) and the
scaling chart (docs/graph-scaling.svg).

    python3 bench/graph/report.py [--max 1000000] [--pytransform3d-max 10000]
"""

import argparse
import json
import pathlib
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def run(cmd, cwd):
    return json.loads(subprocess.run(cmd, cwd=cwd, check=True, capture_output=True, text=True).stdout)


def ns(v):
    if v is None:
        return "—"
    if v >= 1e6:
        return f"{v / 1e6:,.1f} ms"
    if v >= 1e4:
        return f"{v / 1e3:,.1f} µs"
    return f"{v:,.0f} ns"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--max", type=int, default=1_000_000)
    # Its add_transform grows with the graph (29 ms a frame at 1,000 frames here): 10,000 would
    # take most of an hour to build.
    parser.add_argument("--pytransform3d-max", type=int, default=1_000)
    args = parser.parse_args()
    rust = run(["cargo", "run", "--quiet", "--release", "--example", "graph", "--", "--max", str(args.max), "--json"], HERE.parent)
    py = run(["python3", str(HERE / "pytransform3d_bench.py"), "--max", str(args.pytransform3d_max)], ROOT)
    pt = {r["frames"]: r for r in py["sizes"]}
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()

    lines = [
        "| frames | edges on a path (mean) | frames3d-graph `lookup` | naive path search | pytransform3d `get_transform` | memory per frame |",
        "|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rust["sizes"]:
        p = pt.get(r["frames"])
        lines.append(
            f"| {r['frames']:,} | {r['mean_path']:.1f} | {ns(r['lookup_ns'])} | {ns(r['naive_ns'])} | "
            f"{ns(p['lookup_ns']) if p else '—'} | {r['bytes_per_frame']:.0f} B |"
        )
    lines.append("")
    lines.append(f"`set_transform_at` on an existing stamped edge of a 100,000-frame tree: {ns(rust['set_transform_at_hot_ns'])} "
                 f"on the same 8 edges over and over (a sensor's way), {ns(rust['set_transform_at_ns'])} on random edges; "
                 f"`lookup_at` with 1,000 stamps per edge (random pairs of a 100-frame tree, random times): {ns(rust['interpolated_lookup_ns'])}; "
                 f"{rust['bytes_per_stamp']:.0f} B per stamp.")
    table = "\n".join(lines)
    print(table)
    out = HERE / "results"
    out.mkdir(exist_ok=True)
    (out / f"run-{commit}.md").write_text(f"Commit {commit}.\n\n{table}\n")

    fig, ax = plt.subplots(figsize=(7, 4.2))
    frames = [r["frames"] for r in rust["sizes"]]
    ax.loglog(frames, [r["lookup_ns"] for r in rust["sizes"]], "o-", label="frames3d-graph lookup")
    naive = [(r["frames"], r["naive_ns"]) for r in rust["sizes"] if r["naive_ns"] is not None]
    ax.loglog([f for f, _ in naive], [v for _, v in naive], "s--", label="naive path search (breadth first)")
    ax.loglog([r["frames"] for r in py["sizes"]], [r["lookup_ns"] for r in py["sizes"]], "^:", label="pytransform3d TransformManager")
    ax.set_xlabel("frames in the tree (depth at most 30)")
    ax.set_ylabel("time per lookup, ns (median)")
    ax.set_title("Lookups between random frames")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(ROOT / "docs" / "graph-scaling.svg", metadata={"Date": None})
    print(f"\nwrote docs/graph-scaling.svg and bench/graph/results/run-{commit}.md")


if __name__ == "__main__":
    main()
