#!/usr/bin/env bash
# Every C++ source and header of the repository is as .clang-format lays it out (Debian 12's
# clang-format 14). Fails naming each file and line that is not; `clang-format -i FILE` mends it.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run -Werror
echo "check_format.sh: $(git ls-files '*.cpp' '*.h' | wc -l) files formatted"
