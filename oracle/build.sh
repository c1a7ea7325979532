#!/usr/bin/env bash
# Builds the Mesa oracles: oracle/build.sh OUT [CUBE_OUT]  (needs libosmesa6-dev, libglu1-mesa-dev)
#   OUT       gl_replay: the `frames gl` script language run by real OpenGL
#   CUBE_OUT  cube_ref: the book's cube drawn by fixed-function OpenGL (default: beside OUT)
set -euo pipefail
out="${1:-target/oracle/gl_replay}"
cube_out="${2:-$(dirname "$out")/cube_ref}"
mkdir -p "$(dirname "$out")" "$(dirname "$cube_out")"
# -ffp-contract=off: no fused multiply-add in the oracle's own arithmetic (the formatting);
# libOSMesa and libGLU are Debian's builds, used as they are.
cc -std=c11 -D_DEFAULT_SOURCE -O2 -ffp-contract=off -Wall -o "$out" "$(dirname "$0")/gl_replay.c" -lOSMesa -lGLU -lm
cc -std=c11 -D_DEFAULT_SOURCE -O2 -Wall -o "$cube_out" "$(dirname "$0")/cube_ref.c" -lOSMesa
echo "$out"
