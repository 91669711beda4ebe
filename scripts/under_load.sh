#!/usr/bin/env bash
# Runs a command while busy loops hold the machine's cores, to repeat tests
# whose outcome must not depend on load (README "Reliability", "Lock-step
# time"). The loops are this script's children and end with it.
#
#   scripts/under_load.sh [--loops N] [--nice NICE] [--cpus LIST] -- COMMAND...
#
#   --loops N     busy loops (default: the number of cores + 1)
#   --nice NICE   their niceness (default 0; negative needs root and starves
#                 the command harder)
#   --cpus LIST   run COMMAND under `taskset -c LIST` (e.g. 0: a whole DDS
#                 run on one core beside the loops)
#
# Example: the DDS tests that once failed only under load, 10 times each:
#   scripts/under_load.sh --loops 3 -- build/bin/hostile_peer_tests --gtest_repeat=10
set -euo pipefail

loops=$(( $(nproc) + 1 ))
niceness=0
cpus=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --loops) loops="$2"; shift 2 ;;
    --nice) niceness="$2"; shift 2 ;;
    --cpus) cpus="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "under_load.sh: unknown option '$1' (expected --loops N, --nice NICE, --cpus LIST, then -- COMMAND)" >&2
       exit 2 ;;
  esac
done
if [[ $# -eq 0 ]]; then
  echo "under_load.sh: no command given after --" >&2
  exit 2
fi

pids=()
stop_loops() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap stop_loops EXIT
for ((i = 0; i < loops; ++i)); do
  nice -n "$niceness" bash -c 'while :; do :; done' &
  pids+=("$!")
done

if [[ -n "$cpus" ]]; then
  taskset -c "$cpus" "$@"
else
  "$@"
fi
