"""The tables and chart of mathbench-rs's results in docs/benchmarks.md, from criterion's
estimates.json files (the median of each benchmark).

    python3 bench/mathbench/table.py PATH/TO/mathbench-rs/target/criterion [--svg FILE]

Prints two Markdown tables: the ratios to glam at a glance (✅ where frames3d is at or below
1.00× glam), and every row in nanoseconds. With --svg, also draws frames3d's ratio to glam per
row, and the other crates' as marks, to FILE.
"""

import argparse
import json
from pathlib import Path

CRATES = ["frames3d", "glam", "nalgebra", "cgmath", "ultraviolet"]
PEERS = ["nalgebra", "cgmath", "ultraviolet"]


def rows(root: Path) -> dict:
    """{row name: {crate: median ns}} for every group and batch size; frames3d's `Transform`
    entries (the transform rows also time it beside `Affine3A`) as rows of their own."""
    found = {}
    for est in sorted(root.glob("**/new/estimates.json")):
        if not (est.parent / "benchmark.json").exists():  # a benchmark still being measured
            continue
        bench = json.loads((est.parent / "benchmark.json").read_text())
        group, crate = bench["group_id"], bench["function_id"]
        size = bench.get("value_str")
        name = group.removeprefix("scalar ") + (f" ×{size}" if size and size != "1" else "")
        ns = json.loads(est.read_text())["median"]["point_estimate"]
        if crate == "frames3d Transform":
            # The transform that keeps its inverse: a row of its own, against the same glam.
            found.setdefault(f"{name} (Transform)", {})["frames3d"] = ns
        else:
            found.setdefault(name, {})[crate] = ns
    for name, t in found.items():
        if name.endswith(" (Transform)") and "glam" in found.get(name.removesuffix(" (Transform)"), {}):
            t["glam"] = found[name.removesuffix(" (Transform)")]["glam"]
    return found


def ratio(t: dict, crate: str):
    return t[crate] / t["glam"] if crate in t and "glam" in t else None


def glance(table: dict) -> str:
    out = ["| operation | frames3d | nalgebra | cgmath | ultraviolet |", "|---|---|---|---|---|"]
    for name in sorted(table):
        t = table[name]
        cells = []
        for c in ["frames3d"] + PEERS:
            r = ratio(t, c)
            if r is None:
                cells.append("—")
            elif c == "frames3d":
                cells.append(f"{'✅ ' if r <= 1.0 else ''}**{r:.2f}×**")
            else:
                cells.append(f"{r:.2f}×")
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def every_row(table: dict) -> str:
    out = ["| operation | " + " | ".join(CRATES) + " |", "|---|" + "---|" * len(CRATES)]
    for name in sorted(table):
        t = table[name]
        cells = [f"{t[c]:.2f}" if c in t else "—" for c in CRATES]
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def svg(table: dict) -> str:
    names = sorted(table)
    width, left, row_h, top = 900, 280, 18, 44
    right = 60  # the column of frames3d's ratios
    top_ratio = 3.0
    scale = (width - left - right - 10) / top_ratio
    height = top + row_h * len(names) + 30
    x = lambda r: left + min(r, top_ratio) * scale
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'font-family="sans-serif" font-size="11">',
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{left}" y="16" font-size="13">mathbench-rs: time relative to glam (1.0 = glam; '
        f'shorter is faster)</text>',
        f'<text x="{left}" y="32" fill="#555">bar: frames3d (green: at or below glam); '
        f'n nalgebra, c cgmath, u ultraviolet; clipped at {top_ratio:.0f}×</text>',
    ]
    for i, name in enumerate(names):
        y = top + i * row_h
        r = ratio(table[name], "frames3d")
        parts.append(f'<text x="{left - 6}" y="{y + 12}" text-anchor="end">{name}</text>')
        if r is not None:
            colour = "#2e9d4f" if r <= 1.0 else "#c0504d"
            parts.append(
                f'<rect x="{left}" y="{y + 3}" width="{x(r) - left:.1f}" height="{row_h - 6}" fill="{colour}"/>'
            )
            parts.append(f'<text x="{width - 10}" y="{y + 12}" text-anchor="end" fill="#222">{r:.2f}×</text>')
        for c in PEERS:
            p = ratio(table[name], c)
            if p is not None:
                parts.append(
                    f'<text x="{x(p):.1f}" y="{y + 12}" text-anchor="middle" fill="#1f4e9a" '
                    f'font-weight="bold">{c[0]}</text>'
                )
    one = x(1.0)
    parts.append(
        f'<line x1="{one}" y1="{top}" x2="{one}" y2="{top + row_h * len(names)}" stroke="black" '
        f'stroke-dasharray="3,3"/>'
    )
    for t in range(int(top_ratio) + 1):
        parts.append(f'<text x="{x(t):.1f}" y="{height - 10}" text-anchor="middle">{t}×</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("criterion", type=Path, help="mathbench-rs's target/criterion")
    ap.add_argument("--svg", type=Path, help="write the chart here")
    args = ap.parse_args()
    table = rows(args.criterion)
    print(glance(table))
    print()
    print(every_row(table))
    if args.svg:
        args.svg.write_text(svg(table))


if __name__ == "__main__":
    main()
