#!/usr/bin/env bash
# mathbench-rs with frames3d as one more contender: applies frames3d.patch to a checkout of
# mathbench-rs (commit 99c06c6, the one the patch was made on), runs its 3-D scalar groups and
# prints the tables of docs/benchmarks.md (MATHBENCH_SVG=FILE also draws its chart).
#
#   bench/mathbench/run.sh PATH/TO/mathbench-rs [criterion options]
#
# The checkout is changed in place (the patch adds a `frames3d` feature, frames3d's
# `BenchValue`s drawn from glam's own random values, and a "frames3d" entry after glam's in
# each group). Default criterion options: --warm-up-time 1 --measurement-time 3.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
frames3d="$(cd "$here/../../crates/frames3d" && pwd)"
mb="${1:?usage: run.sh PATH/TO/mathbench-rs [criterion options]}"
shift
svg=()
if [ -n "${MATHBENCH_SVG:-}" ]; then
    svg=(--svg "$(realpath -m "$MATHBENCH_SVG")")
fi
cd "$mb"
if ! grep -q 'dependencies.frames3d' Cargo.toml; then
    git apply "$here/frames3d.patch"
    sed -i "s|FRAMES3D_PATH|$frames3d|" Cargo.toml
fi
opts=("$@")
if [ ${#opts[@]} -eq 0 ]; then
    opts=(--warm-up-time 1 --measurement-time 3)
fi
groups='^scalar (vector3|rotation3|matrix3|matrix4|transform3|transform vector3|transform point3|ray-sphere|euler 3d)'
for b in vector3 rotation3 matrix3 matrix4 transform3d transformations ray_sphere_intersect eulerbench; do
    cargo bench --features frames3d --bench "$b" -- "$groups" "${opts[@]}" >&2
done
python3 "$here/table.py" target/criterion "${svg[@]}"
