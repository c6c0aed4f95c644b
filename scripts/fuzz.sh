#!/usr/bin/env bash
# Builds geofig's libFuzzer targets (tests/fuzz, clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, in build-fuzz/) and runs each for SECONDS.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     targets: scene expression tex otf png_text mesh
#
# Each target starts from its seeds (tests/fuzz/corpus/T, tests/fuzz/regressions/T,
# and for the scene loader every scene of the repository) with its dictionary
# (tests/fuzz/dict/T.dict), and grows its own corpus in build-fuzz/corpus/T.
# An input that crashes, leaks, trips a sanitizer, runs past 10 s or uses over
# 4 GiB is saved in build-fuzz/crashes/T/ and makes the script fail: copy it
# into tests/fuzz/regressions/T/ (then it is a ctest for good) and fix the bug.
# Prints each target's executions; exit 0 when no target found anything.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
[ $# -gt 0 ] && shift
all=(scene expression tex otf png_text mesh)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz: no target '$t'" >&2; exit 2; }
done

bash scripts/setup.sh >/dev/null
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DGEOFIG_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
# Only the targets asked for: one target needs a few of geofig's libraries, not all of them.
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" -- --no-print-directory >/dev/null

status=0
for t in "${targets[@]}"; do
  exe=build-fuzz/fuzz_$t
  [ -x "$exe" ] || { echo "fuzz: no target '$t'" >&2; exit 2; }
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t" build-fuzz/logs
  seeds=("tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t")
  [ "$t" = scene ] && seeds+=(scenes bench)
  dict=()
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=("-dict=tests/fuzz/dict/$t.dict")
  log=build-fuzz/logs/$t.log
  # An input's time limit: the mesh reader's own limit (assimp in a child
  # process, killed after kMaxMeshReaderSeconds = 30 s and then an error
  # naming the file) must come first, or a slow OFF file is a "timeout" of
  # libFuzzer's instead of the refusal geofig gives it.
  per_input=10
  [ "$t" = mesh ] && per_input=40
  # A fresh scratch folder per run: the targets write their file inputs there.
  if TMPDIR=$(mktemp -d) "$exe" -max_total_time="$seconds" -timeout="$per_input" -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="build-fuzz/crashes/$t/" "${dict[@]}" "build-fuzz/corpus/$t" "${seeds[@]}" >"$log" 2>&1; then
    verdict="no crash"
  else
    verdict="FOUND A CRASH (see $log, input in build-fuzz/crashes/$t/)"
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz $t: $execs executions in ${seconds} s, $(ls "build-fuzz/corpus/$t" | wc -l) corpus inputs: $verdict"
done
exit $status
