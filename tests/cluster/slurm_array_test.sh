#!/usr/bin/env bash
# A real single-node Slurm on this host runs a batch as a 4-task job array
# plus the dependent merge (scripts/cluster/submit.sh); the merged folder must
# equal the unsharded batch; then an array whose tasks fail must get its
# merge cancelled, with nothing merged.
#   tests/cluster/slurm_array_test.sh PLUME SOURCE_DIR
# Starts munged, slurmctld and slurmd from a temporary folder (config, key,
# state, spool, logs, sockets on free ports) and stops all three and removes
# the folder on every exit path. Skips (CTest SKIP_RETURN_CODE 77) only when
# slurm-wlm or munge is not installed or the user is not root.
set -euo pipefail
plume=$(realpath "$1") source_dir=$(realpath "$2")
runs=8 tasks=4 timeout_s=${PLUME_SLURM_TIMEOUT_S:-240}

for tool in slurmctld slurmd munged sbatch scontrol; do
  if ! command -v "$tool" > /dev/null; then
    echo "skipped: $tool not installed (scripts/install_deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "skipped: slurmd must run as root to start jobs (run the suite as root, as CI does)"
  exit 77
fi
source "$source_dir/tests/cluster/compare_with_unsharded.sh"

tmp=$(mktemp -d /tmp/plume-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
holders_of_tmp() {  # pids of processes with a file or their cwd in $tmp
  local fd_dir pid
  for fd_dir in /proc/[0-9]*/fd; do
    pid=${fd_dir#/proc/}; pid=${pid%/fd}
    [ "$pid" = $$ ] && continue
    if readlink "$fd_dir"/* "/proc/$pid/cwd" 2> /dev/null | grep -q "^$tmp/"; then echo "$pid"; fi
  done
}
stop_all() {
  local status=$?
  # Jobs first (slurmctld and slurmd must be up to end them), then daemons,
  # then any job step left holding a file of ours (slurmstepd outlives slurmd).
  if [ -n "${SLURM_CONF:-}" ] && scontrol ping > /dev/null 2>&1; then
    scancel --quiet --user "$(id -un)" 2> /dev/null || true
    for _ in $(seq 100); do
      [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
  done
  for pid in $(holders_of_tmp); do kill -9 "$pid" 2> /dev/null || true; done
  rm -rf "$tmp"
  exit "$status"
}
trap stop_all EXIT
trap 'exit 130' INT TERM

fail() {
  echo "FAIL: $*" >&2
  local log
  for log in "$tmp"/munged.log "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/work/logs/*.out; do
    [ -f "$log" ] && { echo "---- $log (last 40 lines)" >&2; tail -n 40 "$log" >&2; }
  done
  exit 1
}

free_port() {  # a TCP port nothing listens on
  local port
  while :; do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2> /dev/null; then echo "$port"; return; fi
  done
}

# munge: a fresh key; its socket, pid and seed in the temporary folder.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/work"
chmod 755 "$tmp/munge"  # munged wants its socket folder searchable by all
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munged.log" --num-threads=2 2>> "$tmp/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not create its socket within 5 s"

host=$(hostname -s)
user=$(id -un)
export SLURM_CONF="$tmp/slurm.conf"
# The node as slurmd sees it (CPUs, sockets, memory), so it registers as is.
node=$(slurmd -C | head -n 1)
node=${node/NodeName=$host/NodeName=$host NodeAddr=127.0.0.1}
cat > "$SLURM_CONF" << CONF
ClusterName=plumeci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
$node State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 150); do
  state=$(sinfo -h -n "$host" -o %t 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "${state:-}" = idle ] || fail "the node did not become idle within 30 s (sinfo: '${state:-}')"

# The array and its merge, exactly as a user submits them.
export PLUME="$plume"
started=$(date +%s)
read -r array_job merge_job < <("$source_dir/scripts/cluster/submit.sh" "$tasks" \
  "$source_dir/scenarios/smoke.json" "$tmp/work" --runs "$runs") || fail "submit.sh failed"
echo "submitted array job $array_job ($tasks tasks) and merge job $merge_job"

job_state() { scontrol show job "$1" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
ended_state() {  # JOB's final state, once it has one
  local state
  while :; do
    state=$(job_state "$1")
    case "$state" in
      PENDING | CONFIGURING | RUNNING | COMPLETING | "") ;;
      *) echo "$state"; return ;;
    esac
    [ $(($(date +%s) - started)) -lt "$timeout_s" ] || fail "job $1 not done after $timeout_s s (state ${state:-unknown})"
    sleep 0.5
  done
}
merge_state=$(ended_state "$merge_job")
[ "$merge_state" = COMPLETED ] \
  || fail "merge job $merge_job ended $merge_state; $(scontrol show job "$array_job" | grep -E 'JobId|JobState|ExitCode')"
echo "array and merge took $(($(date +%s) - started)) s"

# Every task ran its own shard (no task ran the whole batch).
for i in $(seq 0 $((tasks - 1))); do
  shard_holds "$tmp/work/shards/$i" "$i" "$tasks" "$runs" || fail "array task $i did not run its shard"
done
grep -q '<testcase' "$tmp/work/junit.xml" || fail "the merge wrote no JUnit testcase (smoke.json's expectations) at $tmp/work/junit.xml"

"$plume" run "$source_dir/scenarios/smoke.json" --runs "$runs" --out "$tmp/unsharded" --quiet \
  || fail "the unsharded batch failed"
same_batch "$tmp/work/merged" "$tmp/unsharded" || fail "the merged folder is not the unsharded batch"

# A task that fails cancels the merge: nothing half-merged is written.
started=$(date +%s)
read -r array_job merge_job < <("$source_dir/scripts/cluster/submit.sh" 2 \
  "$source_dir/scenarios/smoke.json" "$tmp/failing" --runs "$runs" --seed not-a-seed) || fail "submit.sh failed"
merge_state=$(ended_state "$merge_job")
[ "$merge_state" = CANCELLED ] || fail "after its array failed, merge job $merge_job ended $merge_state, expected CANCELLED"
[ ! -e "$tmp/failing/merged" ] || fail "the merge of a failed array wrote $tmp/failing/merged"
grep -q -- "--seed" "$tmp/failing/logs/shard-0.out" || fail "the failed task's log does not name --seed: $(cat "$tmp/failing/logs/shard-0.out")"
echo "ok: a failed array task cancels the merge (job $merge_job $merge_state)"
