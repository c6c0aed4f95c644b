#!/usr/bin/env bash
# Minimises a fuzz target's seed corpus, tests/fuzz/corpus/TARGET, with what a
# campaign grew in build-fuzz/corpus/TARGET: the fewest inputs that reach every
# edge the two reach together, the fastest inputs first.
#
#   scripts/fuzz_merge.sh TARGET        (after scripts/fuzz.sh built build-fuzz/fuzz_TARGET)
#
# scripts/fuzz.sh replays every seed before it fuzzes, within its time, so a
# seed that adds nothing costs fuzzing time in every run. libFuzzer's -merge
# keeps an input only where it reaches an edge the inputs kept before it do not
# (-use_counters=0: edges, not how often a loop ran, which fuzzing finds again
# in seconds). What scripts/fuzz.sh replays anyway (regressions, and for the
# scene loader the repository's scenes) is counted first, and the
# hand-written seeds (named, not by hash) are always kept; then the others,
# in tiers of their time (under 10 ms, 100 ms, 1 s, the rest), so a slow input
# stays only for an edge no faster one reaches.
set -euo pipefail
cd "$(dirname "$0")/.."
t=${1:?usage: scripts/fuzz_merge.sh TARGET}
exe=build-fuzz/fuzz_$t
[ -x "$exe" ] || { echo "fuzz_merge: no $exe: build it first (scripts/fuzz.sh 1 $t)" >&2; exit 2; }
corpus=tests/fuzz/corpus/$t
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/kept" "$work/scratch"
export TMPDIR=$work/scratch  # the targets write their file inputs there

always=("tests/fuzz/regressions/$t")
[ "$t" = scene ] && always+=(scenes bench)
i=0
while IFS= read -r -d '' f; do
  cp "$f" "$work/kept/always-$i-$(basename "$f")"
  i=$((i + 1))
done < <(find "${always[@]}" -type f ! -name .gitkeep -print0 2>/dev/null)
find "$corpus" -maxdepth 1 -regextype posix-extended -type f ! -regex '.*/[0-9a-f]{40}' -exec cp {} "$work/kept/" \;

# Each hashed candidate's time, one run each (libFuzzer runs files given by name once).
candidates=()
while IFS= read -r -d '' f; do candidates+=("$f"); done < <(
  find "$corpus" "build-fuzz/corpus/$t" -maxdepth 1 -regextype posix-extended -type f -regex '.*/[0-9a-f]{40}' -print0 2>/dev/null)
[ ${#candidates[@]} -gt 0 ] || { echo "fuzz_merge: no inputs to merge in $corpus" >&2; exit 2; }
"$exe" -timeout=10 -rss_limit_mb=4096 "${candidates[@]}" 2>&1 | sed -n 's/^Executed \(.*\) in \([0-9]*\) ms$/\2 \1/p' >"$work/times"
lo=0
for tier in 10 100 1000 0; do  # 0: no upper bound
  mkdir -p "$work/tier-$tier"
  awk -v lo="$lo" -v hi="$tier" '$1 >= lo && (hi == 0 || $1 < hi) { print $2 }' "$work/times" |
    while read -r f; do cp "$f" "$work/tier-$tier/"; done
  lo=$tier
  [ -n "$(ls "$work/tier-$tier")" ] || continue
  "$exe" -merge=1 -use_counters=0 -timeout=10 -rss_limit_mb=4096 "$work/kept" "$work/tier-$tier" >"$work/merge-$tier.log" 2>&1
done

before=$(find "$corpus" -maxdepth 1 -type f | wc -l)
find "$corpus" -maxdepth 1 -regextype posix-extended -type f -regex '.*/[0-9a-f]{40}' -delete
find "$work/kept" -maxdepth 1 -regextype posix-extended -type f -regex '.*/[0-9a-f]{40}' -exec cp {} "$corpus/" \;
echo "fuzz_merge $t: $before seeds before, $(find "$corpus" -maxdepth 1 -type f | wc -l) after ($corpus)"
