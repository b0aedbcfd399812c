#!/usr/bin/env bash
# The GUI's measured figures (no timed test asserts them): cold start to the painted main
# window, frame times during a 2 x 1 kHz recording with the live PSD on 900 000 samples, and
# the RSS with a 15-minute 1 kHz session open.
#   scripts/measure_gui.sh [BUILD_DIR] [SPEED] [PART]   (default build/release, speed 10;
#   PART: all (default), start, frames or memory). Machine load changes the frame times: the
#   load average is printed beside each part; compare builds in alternate runs.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
speed=${2:-10}
part=${3:-all}
case "$part" in all | start | frames | memory) ;; *)
  echo "measure_gui.sh: PART must be all, start, frames or memory, not '$part'" >&2
  exit 2
  ;;
esac
HOME=$(mktemp -d)
export HOME
trap 'kill "$xvfb" 2>/dev/null || true; rm -rf "$HOME"' EXIT
# The server picks a free display itself (another measurement may hold one).
Xvfb -displayfd 1 -screen 0 1400x900x24 >"$HOME/display" 2>/dev/null &
xvfb=$!
for _ in $(seq 100); do [[ -s $HOME/display ]] && break; sleep 0.1; done
[[ -s $HOME/display ]] || { echo "measure_gui.sh: Xvfb did not start" >&2; exit 1; }
DISPLAY=:$(head -n1 "$HOME/display")
export DISPLAY
load() { echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"; }
if [[ $part == all || $part == start ]]; then
  echo "== cold start (process launch to the main window's first paint), 5 runs; $(load)"
  for run in 1 2 3 4 5; do
    start=$(date +%s%N)
    inside=$("$build/app/gui/rollbench" --exit-when-shown 2>/dev/null)
    end=$(date +%s%N)
    echo "run $run: $(((end - start) / 1000000)) ms wall to exit; $inside (from main())"
  done
fi
if [[ $part == all || $part == frames ]]; then
  echo "== recording 2 x 1 kHz at ${speed}x with live plots and the live PSD; $(load)"
  "$build/tests/ui/rollbench_ui_measure" frames "$speed" 2>/dev/null
  echo "(after it: $(load))"
fi
if [[ $part == all || $part == memory ]]; then
  echo "== memory with a 15-minute 1 kHz session open; $(load)"
  session="$HOME/fifteen-minutes.rbsession"
  "$build/tests/ui/rollbench_ui_measure" make-session "$session" 2>/dev/null
  "$build/tests/ui/rollbench_ui_measure" rss "$session" 2>/dev/null
fi
