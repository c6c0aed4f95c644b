#!/usr/bin/env bash
# Whole-process benchmark of the workloads W1-W3 (docs/workloads.md), run
# the way a user runs them: `geofig render` of bench/w1-dual-basis.yaml and
# bench/w3-quaternion-sphere.yaml, `geofig animate` of bench/w2-rotation.yaml
# (120 frames in one process). Each run is a fresh process (start-up, scene,
# rendering, PNG writing); the median of N runs is set beside the peer tools
# measured on these machines. Usage: bench/run.sh [RUNS] (default 5). Set
# MESA_SHADER_CACHE_DISABLE=true to time a cold shader cache as well.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
bash scripts/build.sh >/dev/null
geofig=build/geofig
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

ratio() { awk -v a="$1" -v b="$2" 'BEGIN {print a / b}'; }
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

declare -A command=(
  [W1]="render bench/w1-dual-basis.yaml -o $out/w1"
  [W3]="render bench/w3-quaternion-sphere.yaml -o $out/w3"
  [W2]="animate bench/w2-rotation.yaml -o $out/w2"
  [W2j]="animate bench/w2-rotation.yaml -o $out/w2j --jobs 2"
  [W1pdf]="render bench/w1-dual-basis.yaml -o $out/w1pdf --format pdf"
  [W1svg]="render bench/w1-dual-basis.yaml -o $out/w1svg --format svg"
)

measure() { # workload -> "median_s max_rss_mib"
  local w=$1 times=() rss=()
  for ((i = 0; i < runs; i++)); do
    rm -rf "$out/${w,,}"
    local t
    # shellcheck disable=SC2086  # the command is a word list
    /usr/bin/time -f "%e %M" -o "$out/time" "$geofig" ${command[$w]} >/dev/null 2>&1
    t=$(tail -1 "$out/time")
    times+=("${t% *}")
    rss+=("${t#* }")
  done
  printf '%s %s\n' "$(printf '%s\n' "${times[@]}" | median)" \
    "$(printf '%s\n' "${rss[@]}" | sort -n | tail -1 | awk '{printf "%.0f", $1/1024}')"
}

# Peer figures from docs/workloads.md (median wall seconds, whole process, these machines).
declare -A matplotlib=([W1]=0.72 [W2]=5.71 [W3]=0.71)
declare -A vtk=([W1]=1.56 [W2]=10.49 [W3]=1.87)
declare -A povray=([W1]=1.41 [W2]=57.5 [W3]=4.94)
declare -A target=([W1]=0.35 [W2]=3.0 [W3]=0.4)

printf '%-4s %9s %9s %9s %12s %10s %10s\n' work geofig_s target_s peak_MiB vs_matplotlib vs_VTK vs_POVRay
for w in W1 W3 W2; do
  read -r s mib < <(measure "$w")
  printf '%-4s %9.2f %9.2f %9s %11.1fx %9.1fx %9.1fx\n' "$w" "$s" "${target[$w]}" "$mib" \
    "$(ratio "${matplotlib[$w]}" "$s")" "$(ratio "${vtk[$w]}" "$s")" "$(ratio "${povray[$w]}" "$s")"
done
echo "(ratios: peer seconds / geofig seconds; W2 is 120 frames at 1280x720 in one process; $runs runs each; $(nproc) cores)"

# W2 split on this machine: --jobs 2 (two shard processes), and two `--shard K/2` processes
# started side by side as two machines would run them; neither should be slower than one process.
shards() {
  rm -rf "$out/w2s"
  local t0 t1
  t0=$(date +%s.%N)
  "$geofig" animate bench/w2-rotation.yaml -o "$out/w2s" --shard 0/2 >/dev/null 2>&1 &
  "$geofig" animate bench/w2-rotation.yaml -o "$out/w2s" --shard 1/2 >/dev/null 2>&1
  wait
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f\n", b - a}'
}
read -r jobs _ < <(measure W2j)
split=$(for ((i = 0; i < runs; i++)); do shards; done | median)
printf 'W2 split: --jobs 2 %.2f s, two --shard K/2 processes side by side %.2f s (one process: see W2)\n' "$jobs" "$split"

# Vector output: W1 as PDF and SVG, whole process, against W1's PNG
# render measured now on this machine; targets: at most 1.5x the PNG's time,
# the PDF under 150 kB.
read -r png_s _ < <(measure W1)
for f in pdf svg; do
  read -r s mib < <(measure "W1$f")
  "$geofig" render bench/w1-dual-basis.yaml -o "$out/size.$f" >/dev/null 2>&1
  printf 'W1 %s: %.2f s (%.2fx the PNG'"'"'s %.2f s; target at most 1.5x), %s kB, peak %s MiB\n' "$f" "$s" \
    "$(ratio "$s" "$png_s")" "$png_s" "$(( $(stat -c %s "$out/size.$f") / 1024 ))" "$mib"
done
