#!/usr/bin/env bash
# Fails when a limit of src/base/limits.h is not in docs/limits.md's table:
# a user must be able to read every limit geofig enforces.
set -u
root=${1:?usage: limits_doc.sh SOURCE_DIR}
status=0
for name in $(grep -oE 'inline constexpr [a-z:_0-9 ]+ (k[A-Za-z]+)' "$root/src/base/limits.h" | awk '{print $NF}'); do
  if ! grep -q "\`$name\`" "$root/docs/limits.md"; then
    echo "limits doc: $name (src/base/limits.h) is not in docs/limits.md"
    status=1
  fi
done
[ $status -eq 0 ] && echo "limits doc: every limit is documented"
exit $status
