#!/usr/bin/env bash
# Fails when README.md or docs/*.md send a reader somewhere they cannot go:
# a file outside the repository (../shared, or the design notes FIGURES.md,
# WORKLOADS.md, DESIGN.md, PLATFORM.md that live there) or an issue number
# (#13), which means nothing to someone who has only the repository. A colour
# such as #555555 is not an issue number: at most four digits, then no word
# character, and a `#2` inside a code span is the text a command prints (an
# item's second part), not a reference.
set -u
root=${1:?usage: docs_standalone.sh SOURCE_DIR}
status=0
for f in "$root"/README.md "$root"/docs/*.md; do
  [ -f "$f" ] || { echo "docs standalone: ${f#"$root"/} is missing"; status=1; continue; }
  while IFS= read -r hit; do
    echo "docs standalone: ${f#"$root"/}:$hit"
    status=1
  done < <(grep -nE '\.\./shared|(^|[^A-Za-z_/])(FIGURES|WORKLOADS|DESIGN|PLATFORM)\.md' "$f"
           sed -E 's/`[^`]*`//g' "$f" | grep -nE '(^|[^&A-Za-z0-9_])#[0-9]{1,4}([^A-Za-z0-9_]|$)')
done
[ $status -eq 0 ] && echo "docs standalone: README.md and docs/*.md cite nothing outside the repository"
exit $status
