"""The table of mathbench-rs's results: one row per group (and batch size), one column per
crate, the median time and its ratio to glam's. Reads criterion's estimates.json files.

    python3 bench/mathbench/table.py PATH/TO/mathbench-rs/target/criterion
"""

import json
import sys
from pathlib import Path

CRATES = ["frames3d", "glam", "nalgebra", "cgmath", "ultraviolet"]


def median_ns(estimates: Path) -> float:
    return json.loads(estimates.read_text())["median"]["point_estimate"]


def rows(root: Path):
    """(row name, {crate: ns}) for every group and batch size, in mathbench's order."""
    found = {}
    for est in sorted(root.glob("**/new/estimates.json")):
        bench = json.loads((est.parent / "benchmark.json").read_text())
        group, crate = bench["group_id"], bench["function_id"]
        size = bench.get("value_str")
        name = group.removeprefix("scalar ") + (f" ×{size}" if size and size != "1" else "")
        found.setdefault(name, {})[crate] = median_ns(est)
    return found


def main() -> None:
    root = Path(sys.argv[1])
    table = rows(root)
    print("| operation | " + " | ".join(CRATES) + " |")
    print("|---|" + "---|" * len(CRATES))
    for name in sorted(table):
        t = table[name]
        glam = t.get("glam")
        cells = []
        for c in CRATES:
            if c not in t:
                cells.append("—")
            elif c == "glam" or glam is None:
                cells.append(f"{t[c]:.2f} ns")
            else:
                cells.append(f"{t[c]:.2f} ns ({t[c] / glam:.2f}×)")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
