#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, runs every test;
# then builds the core and hardware tests with ASan + UBSan (the `debug` preset) and runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci -j2

# Sanitizers: only what the core and hardware tests need (tests-core-hardware), about
# as long again as the ci build on 2 cores; any report fails the test (-fno-sanitize-recover).
start=$(date +%s)
cmake --preset debug
cmake --build --preset debug --target tests-core-hardware
ctest --preset debug -j2 -L 'core|hardware'
echo "test.sh: sanitizer part took $(( $(date +%s) - start )) s"
