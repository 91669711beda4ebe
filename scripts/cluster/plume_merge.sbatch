#!/usr/bin/env bash
# The merge of a Slurm array's shards, run as a job that depends on the array
# (sbatch --dependency=afterok:ARRAY_JOB_ID): joins SHARDS/* into MERGED,
# judges the scenario's expectations and writes JUnit XML if asked.
#   sbatch --dependency=afterok:1234 plume_merge.sbatch SHARDS MERGED [--junit FILE]
# Exit 4 (an expectation failed) leaves the merged folder written.
#SBATCH --job-name=plume-merge
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB_ID $0 SHARDS MERGED [--junit FILE]" >&2
  exit 2
fi
shards=$1 merged=$2
shift 2
exec "${PLUME:-plume}" merge "$shards"/*/ --out "$merged" "$@"
