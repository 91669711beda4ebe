#!/usr/bin/env bash
# One task of a Slurm job array runs one shard of a batch: task i of an array
# of N (--array=0-N-1, step 1) runs the runs r with r mod N = i
# (`--shard auto` reads SLURM_ARRAY_TASK_ID/_MIN/_COUNT) into SHARDS/i.
#   sbatch --array=0-3 plume_array.sbatch SCENARIO.json SHARDS [plume run options]
# Every task must get the same options (--runs, --seed). A task that is
# requeued or rerun resumes its folder. PLUME names the binary (default:
# `plume` on PATH); sbatch passes the submitter's environment on.
#SBATCH --job-name=plume-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N-1 $0 SCENARIO.json SHARDS [plume run options]" >&2
  exit 2
fi
scenario=$1 shards=$2
shift 2
exec "${PLUME:-plume}" run "$scenario" --shard auto --out "$shards/$SLURM_ARRAY_TASK_ID" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
