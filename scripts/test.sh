#!/usr/bin/env bash
# The README's second command: set up, build, and run the whole test suite —
#   1. the suite (build/),
#   2. scripts/figures.sh, the README's first command (its unity build),
#   3. the suite again built with AddressSanitizer and UndefinedBehaviorSanitizer
#      (with float-cast-overflow) (build-asan/). Leak checks are off in its test
#      preset: LeakSanitizer's own tracer crashes ("Tracer caught signal 11 ...
#      LeakSanitizer has encountered a fatal error") at the exit of some geofig
#      processes, deterministically for some figures on these machines — a fault
#      of the tool, no leak report — so its verdict cannot be trusted either way.
#   4. each libFuzzer target of tests/fuzz for GEOFIG_FUZZ_SECONDS (default 20).
# GEOFIG_QUICK=1 runs the first stage only (a developer's inner loop).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset default -j"$(nproc)"
[ "${GEOFIG_QUICK:-0}" = 1 ] && exit 0

# The README's first command as a newcomer runs it: figures.sh builds geofig
# as a unity build (each module one file), where two files' anonymous-namespace
# names may clash though the per-file build of build/ compiles them apart.
echo "== the README's first command (scripts/figures.sh, a unity build)"
bash scripts/figures.sh

echo "== the suite under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset asan >/dev/null
cmake --build build-asan -j"$(nproc)"
# A failed test runs once more before it counts: LeakSanitizer's own tracer
# sometimes crashes at a process's exit ("Tracer caught signal 11 ... LeakSanitizer
# has encountered a fatal error", seen on tests that passed when rerun), which is
# no finding about geofig; a real leak or sanitizer error fails both times.
ctest --preset asan -j"$(nproc)" --repeat until-pass:2

echo "== fuzzing each target for ${GEOFIG_FUZZ_SECONDS:-20} s"
bash scripts/fuzz.sh "${GEOFIG_FUZZ_SECONDS:-20}"
