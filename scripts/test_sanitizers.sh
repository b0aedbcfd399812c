#!/usr/bin/env bash
# The core and hardware tests under ASan + UBSan (the `debug` preset): about as long again as
# the ci build on 2 cores; any report fails the test (-fno-sanitize-recover). Not yet part of
# scripts/test.sh (CI): it has not been run on the merged tree of this round.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
start=$(date +%s)
cmake --preset debug
cmake --build --preset debug --target tests-core-hardware
ctest --preset debug -j2 -L 'core|hardware'
echo "test_sanitizers.sh: took $(( $(date +%s) - start )) s"
