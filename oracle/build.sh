#!/usr/bin/env bash
# Builds the Mesa oracle: oracle/build.sh OUT  (needs libosmesa6-dev and libglu1-mesa-dev)
set -euo pipefail
out="${1:-target/oracle/gl_replay}"
mkdir -p "$(dirname "$out")"
# -ffp-contract=off: no fused multiply-add in the oracle's own arithmetic (the formatting);
# libOSMesa and libGLU are Debian's builds, used as they are.
cc -std=c11 -D_DEFAULT_SOURCE -O2 -ffp-contract=off -Wall -o "$out" "$(dirname "$0")/gl_replay.c" -lOSMesa -lGLU -lm
echo "$out"
