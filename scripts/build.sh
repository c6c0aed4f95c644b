#!/usr/bin/env bash
# Sets up the machine with every package (scripts/setup.sh test), then
# configures and builds build/ whole: geofig, the test suite, the man page.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test
# The tests on, even where scripts/figures.sh configured build/ without them.
cmake --preset default -DGEOFIG_TESTS=ON >/dev/null
cmake --build build -j"$(nproc)"
