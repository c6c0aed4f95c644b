#!/usr/bin/env bash
# The README's first command: install what rendering needs (scripts/setup.sh
# render: no test tools), build the geofig executable alone (no test suite),
# and render every scene in scenes/ into figures/ (and the examples of
# scenes/examples/ into figures/examples/), then say how long it all took.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s.%N)
bash scripts/setup.sh render
# A first configure leaves the tests out, so CMake does not look for
# GoogleTest, which the render set does not install; a build folder that
# scripts/test.sh configured keeps its tests (only the geofig target is built).
if [ -f build/CMakeCache.txt ]; then
  cmake --preset default >/dev/null
else
  cmake --preset default -DGEOFIG_TESTS=OFF >/dev/null
fi
cmake --build build --target geofig -j"$(nproc)"
built=$(date +%s.%N)
mkdir -p figures
./build/geofig render scenes/ -o figures/
./build/geofig render scenes/examples/ -o figures/examples/
# The two sheets: every primitive and style, every label construct.
./build/geofig sheet -o figures/primitive-sheet.png
./build/geofig sheet --labels -o figures/label-sheet.png
end=$(date +%s.%N)
count=$(( $(find scenes scenes/examples -maxdepth 1 -name '*.yaml' | wc -l) + 2 ))
awk -v n="$count" -v s="$start" -v b="$built" -v e="$end" \
  'BEGIN {printf "figures.sh: %d figures in %.0f s (set-up and build %.0f s, rendering %.0f s)\n", n, e - s, b - s, e - b}'
