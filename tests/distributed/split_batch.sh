#!/usr/bin/env bash
# A batch split by a real distributed engine gives every frame exactly once,
# byte-identical to one process: the README's lines, run for real.
#
#   split_batch.sh slurm|parallel GEOFIG SCENE WORK_DIR
#
# slurm: a single-node Slurm cluster (Debian's slurm-wlm, with munge), started
# here as root in WORK_DIR on ports of its own and stopped at the end; the job
# is `sbatch --array=0-3 --wait` of the README's Slurm line.
# parallel: GNU parallel running the README's parallel line, 4 shards.
# Exit 77 (ctest: skipped) with the reason when the engine cannot run here.
set -uo pipefail
engine=${1:?}; geofig=${2:?}; scene=${3:?}; work=${4:?}
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
shards=4
stem=$(basename "$scene" .yaml)
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
cd "$work"

# The frames of one process, to compare with.
"$geofig" animate "$scene" -o one >/dev/null 2>&1 || fail "the single-process run failed"

case $engine in
parallel)
  command -v parallel >/dev/null || skip "GNU parallel is not installed (apt-get install parallel)"
  # The README's line, with 4 shards.
  parallel "$geofig" animate "$scene" -o frames/ --shard {}/$shards ::: $(seq 0 $((shards - 1))) >log 2>&1 ||
    { cat log; fail "parallel failed"; }
  cat log > tasks.log
  ;;
slurm)
  [ "$(id -u)" = 0 ] || skip "needs root to start munged, slurmctld and slurmd"
  for c in munged slurmctld slurmd sbatch sinfo; do
    command -v $c >/dev/null || skip "$c is not installed (apt-get install slurm-wlm munge)"
  done
  pids=()
  cleanup() {
    for f in slurmd.pid slurmctld.pid munged.pid; do [ -f "$work/$f" ] && kill "$(cat "$work/$f")" 2>/dev/null; done
    sleep 0.5
    for f in slurmd.pid slurmctld.pid munged.pid; do [ -f "$work/$f" ] && kill -9 "$(cat "$work/$f")" 2>/dev/null; done
  }
  trap cleanup EXIT
  # munge, on a socket of its own.
  mkdir -p munge && chmod 700 munge
  dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 status=none && chmod 400 munge/munge.key
  munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
    --pid-file="$work/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" \
    >munge/start.log 2>&1 || skip "munged does not start here: $(cat munge/start.log munge/munged.log 2>/dev/null | tail -3)"
  host=$(hostname -s)
  mkdir -p state spool
  cat >slurm.conf <<CONF
ClusterName=geofigtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$work/slurm.conf
  slurmctld -c >slurmctld.start 2>&1 || skip "slurmctld does not start here: $(tail -3 slurmctld.start slurmctld.log 2>/dev/null)"
  slurmd >slurmd.start 2>&1 || skip "slurmd does not start here: $(tail -3 slurmd.start slurmd.log 2>/dev/null)"
  state=""
  for _ in $(seq 1 300); do  # up to a minute for the node to register
    state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
    [ "$state" = idle ] && break
    sleep 0.2
  done
  [ "$state" = idle ] || skip "the Slurm node did not become idle (state '$state'): $(tail -5 slurmd.log slurmctld.log 2>/dev/null)"
  # The README's line, as a job array of 4 tasks; --wait returns when all have ended.
  sbatch --wait --array=0-$((shards - 1)) -o "$work/task-%a.log" -D "$work" \
    --wrap "$geofig animate $scene -o frames/ --shard \$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" >sbatch.log 2>&1 ||
    { cat sbatch.log task-*.log 2>/dev/null; fail "the job array failed"; }
  cat task-*.log > tasks.log
  [ "$(ls task-*.log | wc -l)" = $shards ] || fail "expected $shards array tasks, found $(ls task-*.log | wc -l)"
  ;;
*) fail "unknown engine $engine" ;;
esac

# Every frame exactly once: the tasks' frame counts add up to the batch, and
# the frames are the single process's, byte for byte.
total=$(ls one/*.png | wc -l)
rendered=$(grep -oE '^([0-9]+)/\1 frames' tasks.log | cut -d/ -f1 | awk '{s += $1} END {print s + 0}')
[ "$rendered" = "$total" ] || { cat tasks.log; fail "the tasks rendered $rendered frames in all; the batch has $total"; }
diff <(cd one && ls) <(cd frames && ls) || fail "the split batch has other files than the single run"
for f in one/*.png; do cmp -s "$f" "frames/$(basename "$f")" || fail "$(basename "$f") differs from the single run"; done
echo "$engine: $shards shards rendered $total frames, each exactly once, byte-identical to one process"
