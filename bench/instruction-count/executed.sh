#!/usr/bin/env bash
# Instructions executed per call under qemu, frames3d against glam on fixed inputs, on aarch64
# (frames3d's NEON kernels) and x86-64 (SSE2): the common path; count.sh counts all of the code.
#
#   bench/instruction-count/executed.sh [OPERATION]    (only the rows whose name contains it)
#
# Needs what count.sh needs, and Debian's qemu-user (qemu-aarch64, qemu-x86_64).
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
cargo build -q --release --target aarch64-unknown-linux-gnu
cargo build -q --release --target x86_64-unknown-linux-gnu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
aarch64-linux-gnu-gcc -O1 -Wall -o "$out/driver-aarch64" driver.c -ldl -lm
gcc -O1 -Wall -o "$out/driver-x86_64" driver.c -ldl -lm
python3 executed.py "$out/driver-aarch64" target/aarch64-unknown-linux-gnu/release/libinstruction_count.so \
    "$out/driver-x86_64" target/x86_64-unknown-linux-gnu/release/libinstruction_count.so "$@"
