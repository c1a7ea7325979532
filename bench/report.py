#!/usr/bin/env python3
"""Turns criterion's results (bench/target/criterion) into the table and the chart of
docs/benchmarks.md.

usage: python3 bench/report.py [--criterion DIR] [--svg docs/benchmarks.svg]
Prints the Markdown table (median ns, and the ratio to glam) on standard output.
"""
import argparse
import json
import os
import sys

CRATES = ["frames", "frames, point by point", "frames, rayon (2 threads)", "glam", "nalgebra", "cgmath", "ultraviolet",
          "ultraviolet Vec3x8", "ultraviolet DVec3x4", "euclid", "memcpy (bandwidth)"]
COLOURS = {"frames": "#d62728", "frames, point by point": "#e377c2", "glam": "#1f77b4", "nalgebra": "#2ca02c", "cgmath": "#9467bd",
           "ultraviolet": "#ff7f0e", "euclid": "#8c564b", "memcpy (bandwidth)": "#7f7f7f"}


def load(root):
    results = {}
    for group in sorted(os.listdir(root)):
        gdir = os.path.join(root, group)
        if not os.path.isdir(gdir) or group == "report":
            continue
        for bench in os.listdir(gdir):
            est = os.path.join(gdir, bench, "new", "estimates.json")
            bjson = os.path.join(gdir, bench, "new", "benchmark.json")
            if not os.path.exists(est):
                continue
            with open(bjson) as f:
                meta = json.load(f)
            with open(est) as f:
                e = json.load(f)
            results.setdefault(meta["group_id"], {})[meta["function_id"]] = e["median"]["point_estimate"]
    return results


def fmt(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} µs"
    return f"{ns:.2f} ns"


def table(results, order):
    present = [c for c in CRATES if any(c in results[g] for g in order)]
    lines = ["| operation | " + " | ".join(present) + " |", "|---|" + "---|" * len(present)]
    for g in order:
        r = results[g]
        base = r.get("glam")
        cells = []
        for c in present:
            if c not in r:
                cells.append("—")
                continue
            cell = fmt(r[c])
            if base and c != "glam":
                cell += f" ({r[c] / base:.2f}×)"
            if c == "frames" and base:
                cell = f"**{cell}**"
            cells.append(cell)
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def svg(results, order, path):
    """Bars of time relative to glam (log scale), one row of bars per operation."""
    import math
    crates = [c for c in CRATES if c in COLOURS and c not in ("memcpy (bandwidth)", "frames, point by point")]
    row_h, bar_h, left, width = 16 * len(crates) + 12, 14, 230, 520
    lo, hi = math.log10(0.25), math.log10(64)
    height = row_h * len(order) + 60
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{left + width + 120}" height="{height}" '
           'font-family="sans-serif" font-size="11">',
           f'<text x="{left}" y="14" font-size="13">time relative to glam (log scale; left of the line is faster)</text>']
    x1 = left + (0 - lo) / (hi - lo) * width
    for k, c in enumerate(crates):
        out.append(f'<rect x="{left + k * 85}" y="22" width="10" height="10" fill="{COLOURS[c]}"/>'
                   f'<text x="{left + k * 85 + 14}" y="31">{c}</text>')
    for i, g in enumerate(order):
        y0 = 44 + i * row_h
        out.append(f'<text x="{left - 8}" y="{y0 + row_h / 2}" text-anchor="end">{g}</text>')
        base = results[g].get("glam")
        for k, c in enumerate(crates):
            if not base or c not in results[g]:
                continue
            ratio = results[g][c] / base
            x = left + (min(max(math.log10(ratio), lo), hi) - lo) / (hi - lo) * width
            y = y0 + k * 16
            out.append(f'<rect x="{min(x, x1)}" y="{y}" width="{abs(x - x1)}" height="{bar_h}" fill="{COLOURS[c]}"/>')
            out.append(f'<text x="{max(x, x1) + 3}" y="{y + 11}">{ratio:.2f}</text>')
    out.append(f'<line x1="{x1}" y1="40" x2="{x1}" y2="{height - 10}" stroke="black"/>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser()
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--criterion", default=os.path.join(here, "target", "criterion"))
    ap.add_argument("--svg")
    a = ap.parse_args()
    results = load(a.criterion)
    if not results:
        sys.exit(f"no criterion results under {a.criterion}: run cargo bench first")
    def is_batch(g):
        return g.removeprefix("f64 ").startswith(("transform 1", "compose"))

    singles = [g for g in results if not is_batch(g)]
    batches = [g for g in results if is_batch(g)]
    order = sorted(singles, key=lambda g: (g.startswith("f64"), g)) + sorted(batches, key=lambda g: (g.startswith("f64"), g))
    print(table(results, sorted(singles, key=lambda g: (g.startswith("f64"), g))))
    print()
    print(table(results, sorted(batches, key=lambda g: (g.startswith("f64"), g))))
    if a.svg:
        svg(results, [g for g in order if "glam" in results[g]], a.svg)


if __name__ == "__main__":
    main()
