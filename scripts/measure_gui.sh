#!/usr/bin/env bash
# The GUI's measured figures (no timed test asserts them): cold start to the painted main
# window, frame times during a 2 x 1 kHz recording with the live PSD on 900 000 samples, and
# the RSS with a 15-minute 1 kHz session open.
#   scripts/measure_gui.sh [BUILD_DIR] [SPEED]   (default build/release, speed 10)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
speed=${2:-10}
export HOME=$(mktemp -d)
trap 'kill "$xvfb" 2>/dev/null || true; rm -rf "$HOME"' EXIT
display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1400x900x24 >/dev/null 2>&1 &
xvfb=$!
sleep 1
export DISPLAY=$display
echo "== cold start (process launch to the main window's first paint), 5 runs"
for run in 1 2 3 4 5; do
  start=$(date +%s%N)
  inside=$("$build/app/gui/rollbench" --exit-when-shown 2>/dev/null)
  end=$(date +%s%N)
  echo "run $run: $(( (end - start) / 1000000 )) ms wall to exit; $inside (from main())"
done
echo "== recording 2 x 1 kHz at ${speed}x with live plots and the live PSD"
"$build/tests/ui/rollbench_ui_measure" frames "$speed" 2>/dev/null
echo "== memory with a 15-minute 1 kHz session open"
session="$HOME/fifteen-minutes.rbsession"
"$build/tests/ui/rollbench_ui_measure" make-session "$session" 2>/dev/null
"$build/tests/ui/rollbench_ui_measure" rss "$session" 2>/dev/null
