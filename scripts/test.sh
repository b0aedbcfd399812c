#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, runs every test.
# The sanitizer run of the core and hardware tests is scripts/test_sanitizers.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/check_format.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci -j2
