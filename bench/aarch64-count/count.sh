#!/usr/bin/env bash
# Instructions per operation on aarch64 (the `ret` not counted), frames3d with its NEON kernels
# and with the scalar reference (`scalar-math`) against glam's NEON code:
#
#   bench/aarch64-count/count.sh
#
# Needs the aarch64 standard library (rustup target add aarch64-unknown-linux-gnu) and Debian's
# gcc-aarch64-linux-gnu (the linker and objdump).
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
counts() {
    cargo build -q --release --target aarch64-unknown-linux-gnu "$@"
    aarch64-linux-gnu-objdump -d --no-show-raw-insn target/aarch64-unknown-linux-gnu/release/libaarch64_count.so |
        awk '/^[0-9a-f]+ <[fg]_/ {name=$2; gsub(/[<>:]/, "", name); next}
             /^$/ {name=""}
             name != "" && /\t/ && !/\tret/ {n[name]++}
             END {for (k in n) print k, n[k]}' | sort
}
scalar=$(counts --features scalar-math)
neon=$(counts)
echo "| operation | frames3d, NEON | frames3d, scalar | glam |"
echo "|---|---|---|---|"
for op in $(echo "$neon" | sed -n 's/^f_\([^ ]*\) .*/\1/p'); do
    n=$(echo "$neon" | awk -v k="f_$op" '$1 == k {print $2}')
    s=$(echo "$scalar" | awk -v k="f_$op" '$1 == k {print $2}')
    g=$(echo "$neon" | awk -v k="g_$op" '$1 == k {print $2}')
    echo "| $op | $n | $s | ${g:-—} |"
done
