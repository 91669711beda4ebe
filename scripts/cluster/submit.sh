#!/usr/bin/env bash
# Submits a batch as a Slurm array of TASKS shards plus its merge, which runs
# only once every task has succeeded (afterok) and is cancelled if one fails.
#   scripts/cluster/submit.sh TASKS SCENARIO.json WORKDIR [plume run options]
# WORKDIR (on a filesystem every node sees) gets shards/<task>/, merged/,
# junit.xml and logs/. Prints "ARRAY_JOB_ID MERGE_JOB_ID". Extra sbatch
# options (partition, account, time) go in SBATCH_* variables or
# PLUME_SBATCH_OPTIONS.
set -euo pipefail
if [ $# -lt 3 ] || ! [[ $1 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 TASKS SCENARIO.json WORKDIR [plume run options]  (TASKS a positive integer)" >&2
  exit 2
fi
tasks=$1 scenario=$(realpath "$2") workdir=$3
shift 3
here=$(dirname "$(realpath "$0")")
mkdir -p "$workdir/shards" "$workdir/logs"
workdir=$(realpath "$workdir")
# shellcheck disable=SC2086  # PLUME_SBATCH_OPTIONS is a list of options
array_job=$(sbatch --parsable ${PLUME_SBATCH_OPTIONS:-} --array="0-$((tasks - 1))" \
  --chdir="$workdir" --output="$workdir/logs/shard-%a.out" \
  "$here/plume_array.sbatch" "$scenario" "$workdir/shards" "$@")
array_job=${array_job%%;*}  # --parsable prints "id" or "id;cluster"
# shellcheck disable=SC2086
merge_job=$(sbatch --parsable ${PLUME_SBATCH_OPTIONS:-} --dependency="afterok:$array_job" \
  --kill-on-invalid-dep=yes --chdir="$workdir" --output="$workdir/logs/merge.out" \
  "$here/plume_merge.sbatch" "$workdir/shards" "$workdir/merged" --junit "$workdir/junit.xml")
echo "${array_job} ${merge_job%%;*}"
