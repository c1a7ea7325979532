#!/usr/bin/env bash
# Instructions per operation (the `ret` and alignment padding not counted; `*` where the code
# calls another function, not counted), frames3d against
# glam: on aarch64 with frames3d's NEON kernels and with its scalar reference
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
    # Per address (identical functions are merged into one, under one of their names), then
    # per exported name through the symbol table; `*` marks code that calls out.
    "$objdump" -d --no-show-raw-insn "$lib" |
        awk '/^[0-9a-f]+ <[fg]_/ {a=$1; sub(/^0+/, "", a); n[a]=0; c[a]=""; next}
             /^$/ {a=""}
             a != "" && /\t/ && !/\t(ret|int3|nop|xchg +%ax,%ax|cs nopw|data16)/ {n[a]++}
             a != "" && (/\t(call|bl|b|jmp) +[0-9a-f]+ <[^>+]*>$/ || /\tcall +\*/) {c[a]="*"}
             END {for (k in n) print "A", k, n[k] c[k]}' >"$lib.counts"
    nm -D --defined-only "$lib" | awk '$3 ~ /^[fg]_/ {a=$1; sub(/^0+/, "", a); print "S", a, $3}' |
        cat "$lib.counts" - | awk '$1 == "A" {n[$2]=$3} $1 == "S" {print $3, n[$2]}' | sort
}
scalar=$(counts aarch64-unknown-linux-gnu aarch64-linux-gnu-objdump --features scalar-math)
neon=$(counts aarch64-unknown-linux-gnu aarch64-linux-gnu-objdump)
x86=$(counts x86_64-unknown-linux-gnu objdump)
get() { echo "$1" | awk -v k="$2" '$1 == k {print $2}'; }
echo "| operation | aarch64: frames3d, NEON | frames3d, scalar | glam | x86-64: frames3d | glam |"
echo "|---|---|---|---|---|---|"
for op in $(echo "$neon" | sed -n 's/^f_\([^ ]*\) .*/\1/p'); do
    g=$(get "$neon" "g_$op")
    gx=$(get "$x86" "g_$op")
    echo "| $op | $(get "$neon" "f_$op") | $(get "$scalar" "f_$op") | ${g:-—} | $(get "$x86" "f_$op") | ${gx:-—} |"
done
