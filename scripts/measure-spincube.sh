#!/usr/bin/env bash
# Measures the spinning cube for docs/benchmarks.md: offscreen frame time at 500×500, CPU use
# of the window while it spins (under Xvfb), and the time from start to the first frame.
# Needs: a release build (cargo build --release), Xvfb. Usage: scripts/measure-spincube.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/spincube
seconds=${SECONDS_PER_RUN:-10}

echo "## offscreen, 500×500 (EGL surfaceless, render + glReadPixels)"
for i in 1 2 3; do "$bin" --headless --bench 600 --size 500x500; done

echo "## start-up, offscreen: process start to PNG written (5 runs, wall clock)"
for i in 1 2 3 4 5; do
    /usr/bin/time -f "%e s" "$bin" --headless --size 500x500 --out /tmp/measure-cube.png 2>&1 >/dev/null
done

display=:63
Xvfb $display -screen 0 800x600x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1

cpu() { # pid → utime+stime in clock ticks
    awk '{print $14 + $15}' "/proc/$1/stat"
}
hz=$(getconf CLK_TCK)
for mode in "" "--per-frame"; do
    DISPLAY=$display "$bin" --size 500x500 --log $mode > /tmp/measure-window.log 2>&1 &
    pid=$!
    sleep 2
    start=$(cpu $pid)
    sleep "$seconds"
    end=$(cpu $pid)
    ticks=$(grep -c '^tick' /tmp/measure-window.log || true)
    kill $pid
    wait $pid 2>/dev/null || true
    first=$(grep 'first frame' /tmp/measure-window.log | head -1)
    pct=$(awk -v a="$start" -v b="$end" -v hz="$hz" -v s="$seconds" 'BEGIN { printf "%.1f", 100 * (b - a) / hz / s }')
    echo "## window 500×500 under Xvfb ${mode:-(60 ticks per second)}: ${pct} % of one core over ${seconds} s; $first"
done
