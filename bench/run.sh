#!/usr/bin/env bash
# Whole-process benchmark of the workloads W1-W3 (docs/workloads.md), run
# the way a user runs them: `geofig render` of bench/w1-dual-basis.yaml and
# bench/w3-quaternion-sphere.yaml, `geofig animate` of bench/w2-rotation.yaml
# (120 frames in one process). Each run is a fresh process (start-up, scene,
# rendering, PNG writing), and the median of N runs is quoted as a ratio to
# the peer measured IN THE SAME RUN, runs interleaved: matplotlib's versions of
# the workloads, from PEERS (default ../shared/peers beside the repository,
# where a checkout of this project's workplace has them; they are optional and
# the product never needs them). Without them it says so and prints geofig's
# seconds alone. Absolute times on shared machines drift; same-run ratios much
# less. Usage: bench/run.sh [RUNS] (default 5). Set MESA_SHADER_CACHE_DISABLE=true
# to time a cold shader cache as well.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
peers=${PEERS:-../shared/peers}
bash scripts/build.sh >/dev/null
geofig=build/geofig
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

declare -A command=(
  [W1]="$geofig render bench/w1-dual-basis.yaml -o $out/w1"
  [W3]="$geofig render bench/w3-quaternion-sphere.yaml -o $out/w3"
  [W2]="$geofig animate bench/w2-rotation.yaml -o $out/w2"
  [W2j]="$geofig animate bench/w2-rotation.yaml -o $out/w2j --jobs 2"
  [W1pdf]="$geofig render bench/w1-dual-basis.yaml -o $out/w1pdf --format pdf"
  [W1svg]="$geofig render bench/w1-dual-basis.yaml -o $out/w1svg --format svg"
  [W1all]="$geofig render bench/w1-dual-basis.yaml -o $out/w1all --format png,pdf,svg"
  [mplW1]="sh $peers/matplotlib/run_w1.sh $out/mplw1/w1.png"
  [mplW3]="sh $peers/matplotlib/run_w3.sh $out/mplw3/w3.png"
  [mplW2]="sh $peers/matplotlib/run_w2.sh $out/mplw2"
)

have_peers=0
if [ -f "$peers/matplotlib/w1.py" ] && /usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null; then
  have_peers=1
elif [ -f "$peers/matplotlib/w1.py" ]; then
  echo "peers: $peers is here but matplotlib is not (apt install python3-matplotlib python3-numpy); geofig alone"
else
  echo "peers: no $peers; geofig's seconds alone (set PEERS=DIR to the peer scripts)"
fi

declare -A times rss
run_once() { # key: one whole-process run, its seconds and peak RSS appended
  local k=$1
  rm -rf "$out/${k,,}"
  # Every animate run into a fresh folder: it resumes, and would render nothing.
  # shellcheck disable=SC2086  # the command is a word list
  /usr/bin/time -f "%e %M" -o "$out/time" ${command[$k]} >/dev/null 2>&1
  local t
  t=$(tail -1 "$out/time")
  times[$k]+="${t% *} "
  rss[$k]+="${t#* } "
}
med() { printf '%s\n' ${times[$1]} | median; }
peak() { printf '%s\n' ${rss[$1]} | sort -n | tail -1 | awk '{printf "%.0f", $1/1024}'; }

# geofig and its peer alternate run by run, so a slow minute of the machine
# falls on both.
declare -A target=([W1]=0.25 [W3]=0.33 [W2]=0.20)
for ((i = 0; i < runs; i++)); do
  for w in W1 W3 W2; do
    run_once "$w"
    [ $have_peers = 1 ] && run_once "mpl$w"
  done
done
printf '%-4s %9s %9s %13s %14s\n' work geofig_s peak_MiB matplotlib_s geofig/mpl
for w in W1 W3 W2; do
  s=$(med "$w")
  if [ $have_peers = 1 ]; then
    m=$(med "mpl$w")
    printf '%-4s %9.2f %9s %13.2f %9sx (target <= %sx)\n' "$w" "$s" "$(peak "$w")" "$m" "$(ratio "$s" "$m")" "${target[$w]}"
  else
    printf '%-4s %9.2f %9s %13s %14s\n' "$w" "$s" "$(peak "$w")" - -
  fi
done
echo "(medians of $runs interleaved runs; W2 is 120 frames at 1280x720 in one process; $(nproc) cores)"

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
for ((i = 0; i < runs; i++)); do run_once W2j; done
split=$(for ((i = 0; i < runs; i++)); do shards; done | median)
printf 'W2 split: --jobs 2 %.2f s, two --shard K/2 processes side by side %.2f s (one process: see W2)\n' "$(med W2j)" "$split"

# Vector output: W1 as PDF, as SVG, and as PNG, PDF and SVG from one command,
# against W1's PNG measured in the same loop; target for all three at once: at
# most 1.3x the PNG alone.
for ((i = 0; i < runs; i++)); do
  for k in W1 W1pdf W1svg W1all; do run_once "$k"; done
done
png_s=$(med W1)
for k in W1pdf W1svg W1all; do
  printf '%-6s %.2f s (%sx the PNG'"'"'s %.2f s), peak %s MiB\n' "$k" "$(med "$k")" "$(ratio "$(med "$k")" "$png_s")" \
    "$png_s" "$(peak "$k")"
done
"$geofig" render bench/w1-dual-basis.yaml -o "$out/size.pdf" >/dev/null 2>&1
echo "W1 PDF: $(( $(stat -c %s "$out/size.pdf") / 1024 )) kB"
