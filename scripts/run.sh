#!/usr/bin/env bash
# The run command: installs what is missing, builds the release, runs the main job:
#  - with a display: the GUI, its test wizard ready with the simulated stand and sensor;
#  - without one: the complete simulated test (rollbench-cli demo), which leaves a session and a
#    signed protocol in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release
bin=build/release/app
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${ROLLBENCH_HEADLESS:-}" ]; then
  exec "$bin/gui/rollbench" --demo
fi
exec "$bin/cli/rollbench-cli" demo --out out/demo "$@"
