#!/usr/bin/env bash
# The test command: installs what is missing, checks the formatting, builds with warnings as
# errors and runs every test, then builds the core and hardware tests under ASan + UBSan (the
# `debug` preset, -O1) and runs them: any sanitizer report fails them (-fno-sanitize-recover).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
./scripts/setup.sh
./scripts/check_format.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci -j2
cmake --preset debug
cmake --build --preset debug --target tests-core-hardware
ctest --preset debug -j2 -L 'core|hardware'
echo "test.sh: all passed in $(( $(date +%s) - start )) s"
