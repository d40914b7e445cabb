#!/usr/bin/env bash
# Farm runs for real: starts a private single-node Slurm (munge, slurmctld,
# slurmd on this host, own ports, state and sockets under a temporary
# folder), submits the job array of docs/farm.md for a multi-key scene,
# waits, gathers the files and compares them byte for byte with one
# single-process run. Exit 77 (ctest: skipped) with a message when Slurm or
# munge is missing or cannot start here; any difference fails.
#   tests/farm/slurm_test.sh INBETWEEN SCENE
set -uo pipefail
inbetween=$(realpath "$1")
scene=$(realpath "$2")
skip() { echo "slurm_test: skipped: $*"; exit 77; }
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || skip "$tool not installed (Debian: slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd"

dir=$(mktemp -d /tmp/inbetween_slurm.XXXXXX)
chmod 755 "$dir"
cleanup() {
  for pid in "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munged.pid; do
    [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null
  done
  sleep 1
  rm -rf "$dir"
}
trap cleanup EXIT

# munge: a fresh key and a private socket.
mkdir -p "$dir/munge"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munge/log" --seed-file="$dir/munge/seed" ||
  skip "munged did not start: $(tail -2 "$dir/munge/log" 2>/dev/null)"

host=$(hostname -s)
cpus=$(nproc)
port=$((20000 + RANDOM % 20000))
mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=inbetweentest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket,cred_expire=5
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
KillWait=2
SchedulerParameters=bf_interval=1,sched_interval=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=farm Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -3 "$dir/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" || skip "slurmd did not start: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"
for _ in $(seq 1 30); do
  sinfo -h -o %T 2>/dev/null | grep -qE "^idle" && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -qE "^idle" ||
  skip "the node did not come up: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"

# The recipe of docs/farm.md: one array task per line of `inbetween plan`.
work="$dir/work"
mkdir -p "$work"
"$inbetween" plan "$scene" > "$work/plan.tsv" || exit 1
jobs=$(wc -l < "$work/plan.tsv")
# Task 0's first run is killed while it has staged files and requeued (as a
# node failure or preemption would); its rerun must still give one run's bytes.
cat > "$work/task.sh" <<TASK
#!/usr/bin/env bash
job=("$inbetween" "$scene" --interval "\$SLURM_ARRAY_TASK_ID" -j 1 -q -o "$work/farm" \
  --metrics "$work/farm/metrics_\$SLURM_ARRAY_TASK_ID.csv")
if [ "\$SLURM_ARRAY_TASK_ID" = 0 ] && [ "\${SLURM_RESTART_COUNT:-0}" = 0 ]; then
  for attempt in 1 2 3 4 5; do  # until it is caught with staged files (a fast job may finish first)
    "\${job[@]}" &
    pid=\$!
    while kill -0 \$pid 2>/dev/null && [ -z "\$(find "$work/farm" -name '.inbetween-*' 2>/dev/null | head -1)" ]; do
      sleep 0.002
    done
    kill -STOP \$pid 2>/dev/null
    staged=\$(find "$work/farm" -name '.inbetween-*' 2>/dev/null | wc -l)
    kill -9 \$pid 2>/dev/null
    wait \$pid 2>/dev/null
    [ "\$staged" -gt 0 ] && break
  done
  echo "\$staged" > "$work/killed_with_staged"
  scontrol requeue "\$SLURM_JOB_ID"
  sleep 60  # requeue ends this run
  exit 1
fi
exec "\${job[@]}"
TASK
chmod +x "$work/task.sh"
start=$(date +%s)
timeout 300 sbatch --wait --requeue --array=0-$((jobs - 1)) --output="$work/task_%a.log" --chdir="$work" "$work/task.sh" \
  >"$work/sbatch.log" 2>&1
status=$?
farm_s=$(( $(date +%s) - start ))
if [ $status -ne 0 ]; then
  echo "slurm_test: the job array failed (status $status)"
  cat "$work/sbatch.log" "$work"/task_*.log 2>/dev/null | tail -20
  exit 1
fi
# Gather: every frame as written; the metrics parts, in job order, under one header.
{ head -1 "$work/farm/metrics_0.csv"; for k in $(seq 0 $((jobs - 1))); do tail -n +2 "$work/farm/metrics_$k.csv"; done; } \
  > "$work/gathered.csv"
rm "$work"/farm/metrics_*.csv

"$inbetween" "$scene" -q -o "$work/single" --metrics "$work/single.csv" || exit 1
if ! diff -r "$work/single" "$work/farm" >/dev/null; then
  echo "slurm_test: farm frames differ from the single run:"; diff -rq "$work/single" "$work/farm" | head
  exit 1
fi
cmp "$work/single.csv" "$work/gathered.csv" || { echo "slurm_test: gathered metrics differ"; exit 1; }
staged=$(cat "$work/killed_with_staged" 2>/dev/null || echo 0)
[ "$staged" -gt 0 ] || { echo "slurm_test: task 0 was not killed while it had staged files"; exit 1; }
if [ -n "$(find "$work/farm" -name '.inbetween-*')" ]; then
  echo "slurm_test: temporaries left in the folder"; exit 1
fi
echo "slurm_test: $jobs array tasks (task 0 killed with $staged staged files and requeued), $(ls "$work/farm" | wc -l) files and the gathered metrics equal to one run's (job array ${farm_s} s)"
