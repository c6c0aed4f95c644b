#!/usr/bin/env bash
# Sets up the machine (scripts/setup.sh), then configures and builds build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default >/dev/null
cmake --build build -j"$(nproc)"
