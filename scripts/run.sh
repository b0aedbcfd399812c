#!/usr/bin/env bash
# The run command: installs what is missing, builds the release, runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release
cli=build/release/app/cli/rollbench-cli
data=../shared/data/field
"$cli" analyze --column roll_deg \
  --reference "$data/openrvdas_NBP1406_seapath330/psxn23_roll_pitch_heading_heave.csv" \
  --device "$data/openrvdas_NBP1406_seapath200/psxn23_roll_pitch_heading_heave.csv"
