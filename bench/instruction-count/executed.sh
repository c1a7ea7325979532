#!/usr/bin/env bash
# Instructions executed per call on aarch64 under qemu, frames3d's NEON build against glam, on
# fixed inputs (the common path; count.sh counts all of the code):
#
#   bench/instruction-count/executed.sh [OPERATION]    (only the rows whose name contains it)
#
# Needs what count.sh needs, and qemu-user (Debian's qemu-user) to run the aarch64 code.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
cargo build -q --release --target aarch64-unknown-linux-gnu
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
aarch64-linux-gnu-gcc -O1 -Wall -o "$out/driver" driver.c -ldl -lm
python3 executed.py "$out/driver" target/aarch64-unknown-linux-gnu/release/libinstruction_count.so "$@"
