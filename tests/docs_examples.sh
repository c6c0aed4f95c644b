#!/usr/bin/env bash
# Every YAML example of the scene reference that is a scene (it has draw:)
# renders, so the documentation cannot rot: a renamed key or a changed
# function fails here with the example's line in docs/scene-language.md.
set -u
geofig=${1:?usage: docs_examples.sh GEOFIG DOC OUT_DIR}
doc=${2:?}
out=${3:?}
mkdir -p "$out"
status=0 count=0
while IFS= read -r start; do
  block=$(awk -v s="$start" 'NR > s { if ($0 ~ /^```/) exit; print }' "$doc")
  grep -q '^draw:' <<<"$block" || continue
  count=$((count + 1))
  if ! err=$("$geofig" render - -o "$out/example-$start.png" <<<"$block" 2>&1 >/dev/null); then
    echo "$doc:$((start + 1)): the example does not render:"
    echo "$err"
    status=1
  fi
done < <(grep -n '^```yaml' "$doc" | cut -d: -f1)
[ $count -gt 0 ] || { echo "no scene examples found in $doc"; exit 1; }
[ $status -eq 0 ] && echo "docs examples: all $count scene examples render"
exit $status
