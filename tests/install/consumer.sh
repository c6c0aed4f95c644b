#!/usr/bin/env bash
# geofig used from a lecturer's own repository, as the README tells it: install
# to a prefix (then moved, so nothing points back at this build or checkout),
# find_package(geofig) in a separate project (tests/consumer), a missing golden
# fails and leaves its candidate, `geofig accept --all` makes it golden, the
# test passes and its stale report is gone, a changed figure fails and names
# the object that moved.
set -euo pipefail
build=$(cd "${1:?usage: consumer.sh BUILD_DIR SOURCE_DIR}" && pwd)
source_dir=$(cd "${2:?}" && pwd)
work=$build/test-output/consumer
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "consumer: FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/staged" >/dev/null
mv "$work/staged" "$work/prefix"  # a relocated prefix: the package must not remember where it was installed
geofig=$work/prefix/bin/geofig
[ -x "$geofig" ] || fail "no bin/geofig in the prefix"
[ -f "$work/prefix/lib/cmake/geofig/geofigConfig.cmake" ] || fail "no CMake package"
[ -f "$work/prefix/lib/cmake/geofig/geofigConfigVersion.cmake" ] || fail "no version file"
[ -f "$work/prefix/share/bash-completion/completions/geofig" ] || fail "no bash completion"
if command -v help2man >/dev/null; then
  [ -f "$work/prefix/share/man/man1/geofig.1.gz" ] || fail "no compressed man page"
  # Its SEE ALSO names the doc folder of the prefix it was installed into.
  zcat "$work/prefix/share/man/man1/geofig.1.gz" >"$work/geofig.1"
  grep -q "in $work/staged/share/doc/geofig:" "$work/geofig.1" ||
    fail "the man page's SEE ALSO does not name $work/staged/share/doc/geofig"
fi

cp -r "$source_dir/tests/consumer" "$work/project"
cmake -S "$work/project" -B "$work/project-build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null ||
  fail "find_package(geofig) did not configure"
ctest_run() { (cd "$work/project-build" && ctest --output-on-failure "$@") >"$work/ctest.log" 2>&1; }

# 1. No golden yet: the test fails, writes the candidate, and says how to accept.
if ctest_run; then fail "a missing golden passed"; fi
report=$work/project-build/golden-report
[ -f "$report/change-of-basis/change-of-basis/actual.png" ] || fail "no candidate written"
grep -q "geofig accept change-of-basis --golden $work/project/golden --report $report/change-of-basis" "$work/ctest.log" ||
  { cat "$work/ctest.log"; fail "the failure does not print the accept command"; }

# 2. Accept every failed candidate of the run at once (CI never accepts: not here).
env -u CI "$geofig" accept --all --report "$report" --golden "$work/project/golden" --reason "first version, looked at" \
  >"$work/accept.log" || { cat "$work/accept.log"; fail "accept --all failed"; }
grep -q "accepting 1 candidate" "$work/accept.log" || fail "accept --all did not list what it accepts"
[ -f "$work/project/golden/change-of-basis.png" ] && [ -f "$work/project/golden/change-of-basis.digests" ] ||
  fail "no golden written"

# 3. Now it passes, and the stale failure report is gone.
ctest_run || { cat "$work/ctest.log"; fail "the accepted golden does not pass"; }
[ ! -e "$report/change-of-basis/change-of-basis" ] || fail "a passing run left the stale report"
[ ! -e "$report/change-of-basis/index.html" ] || fail "a passing run left the old index.html"

# 4. A changed figure fails, and the finding names the object by the scene's name.
sed -i 's/\[0.4, 1, 0\]/[0.1, 1, 0]/' "$work/project/figures/change-of-basis.yaml"
if ctest_run; then fail "a changed figure passed"; fi
grep -q "b.b2" "$work/ctest.log" || { cat "$work/ctest.log"; fail "the finding does not name b.b2"; }

# 5. The installed binary runs from anywhere.
(cd / && "$geofig" render "$work/project/figures/change-of-basis.yaml" -o "$work/anywhere.png" >/dev/null) ||
  fail "the installed geofig does not render outside the build"
echo "consumer: ok"
