#!/usr/bin/env bash
# Instructions per operation (the `ret` and alignment padding not counted; `own + called` where
# the code calls another function, one level; `†` where it calls a rare path, not counted: see
# count.py), frames3d against glam: on aarch64 with frames3d's NEON kernels and with its scalar reference
# (`scalar-math`), and on x86-64 (the baseline, SSE2) with its SSE2 kernels:
#
#   bench/instruction-count/count.sh
#
# Speed cannot be measured on aarch64 here; on x86-64 the counts tell an operation whose code
# matches glam's from one that does more, which a sub-nanosecond timing cannot.
# Needs the aarch64 standard library (rustup target add aarch64-unknown-linux-gnu) and Debian's
# gcc-aarch64-linux-gnu (the linker and objdump), and binutils' objdump for x86-64.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
counts() {
    local target=$1 objdump=$2
    shift 2
    cargo build -q --release --target "$target" "$@"
    local lib="target/$target/release/libinstruction_count.so"
    "$objdump" -d --no-show-raw-insn "$lib" >"$lib.dis"
    "$objdump" -R "$lib" >"$lib.rel"
    nm -D --defined-only "$lib" >"$lib.sym"
    python3 count.py "$lib.dis" "$lib.rel" "$lib.sym" | sort
}
scalar=$(counts aarch64-unknown-linux-gnu aarch64-linux-gnu-objdump --features scalar-math)
neon=$(counts aarch64-unknown-linux-gnu aarch64-linux-gnu-objdump)
x86=$(counts x86_64-unknown-linux-gnu objdump)
get() { echo "$1" | awk -F '\t' -v k="$2" '$1 == k {print $2}'; }
echo "| operation | aarch64: frames3d, NEON | frames3d, scalar | glam | glam + checks | x86-64: frames3d | glam | glam + checks |"
echo "|---|---|---|---|---|---|---|---|"
for op in $(echo "$neon" | sed -n 's/^f_\([^\t]*\)\t.*/\1/p'); do
    g=$(get "$neon" "g_$op")
    gx=$(get "$x86" "g_$op")
    gc=$(get "$neon" "g_${op}_checked")
    gxc=$(get "$x86" "g_${op}_checked")
    echo "| $op | $(get "$neon" "f_$op") | $(get "$scalar" "f_$op") | ${g:-—} | ${gc:-—} | $(get "$x86" "f_$op") | ${gx:-—} | ${gxc:-—} |"
done
