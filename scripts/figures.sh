#!/usr/bin/env bash
# The README's first command: set up, build, and render every scene in
# scenes/ into figures/ (and the examples of scenes/examples/ into
# figures/examples/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p figures
./build/geofig render scenes/ -o figures/
./build/geofig render scenes/examples/ -o figures/examples/
# The two sheets: every primitive and style, every label construct.
./build/geofig sheet -o figures/primitive-sheet.png
./build/geofig sheet --labels -o figures/label-sheet.png
