#!/usr/bin/env bash
# The dual basis figures' PDFs (cone arrows, a glass plane, labels) hold no
# raster image, as `pdfimages -list` reads them, and stay under 150 kB; the
# same figure with `surfaces: image` still puts its arrows in an image.
# Skipped (77) where pdfimages (poppler-utils) is missing.
set -u
geofig=${1:?usage: cone_arrows_pdf.sh GEOFIG SOURCE_DIR OUT_DIR}
src=${2:?}
out=${3:?}
command -v pdfimages >/dev/null || { echo "pdfimages (poppler-utils) is not installed"; exit 77; }
mkdir -p "$out"
status=0
images() { pdfimages -list "$1" | tail -n +3 | grep -c .; }
for scene in "$src/scenes/dual-basis.yaml" "$src/bench/w1-dual-basis.yaml"; do
  pdf="$out/$(basename "$scene" .yaml).pdf"
  "$geofig" render "$scene" -o "$pdf" >/dev/null || { echo "$scene: does not render"; status=1; continue; }
  n=$(images "$pdf")
  [ "$n" -eq 0 ] || { echo "$pdf: $n raster images, none expected:"; pdfimages -list "$pdf"; status=1; }
  size=$(stat -c %s "$pdf")
  [ "$size" -lt 150000 ] || { echo "$pdf: $size bytes, over 150 kB"; status=1; }
  echo "$(basename "$pdf"): $n images, $size bytes"
  # The same figure asking for its surfaces as images.
  forced="$out/$(basename "$scene" .yaml)-images"
  sed 's/^figure: {/figure: {surfaces: image, /' "$scene" >"$forced.yaml"
  grep -q '^figure: {surfaces: image' "$forced.yaml" || { echo "$scene: no figure: {...} line to add surfaces: image to"; status=1; continue; }
  "$geofig" render "$forced.yaml" -o "$forced.pdf" >/dev/null || { echo "$forced.yaml: does not render"; status=1; continue; }
  n=$(images "$forced.pdf")
  [ "$n" -gt 0 ] || { echo "$forced.pdf: surfaces: image, yet no image"; status=1; }
done
exit $status
