#!/usr/bin/env bash
# The Kubernetes Indexed Job path without Kubernetes: the shell commands of
# scripts/cluster/plume_indexed_job.yaml (once per completion index, with
# JOB_COMPLETION_INDEX set as the Job controller sets it) and of
# plume_merge_job.yaml, run as written; the merged folder must equal the
# unsharded batch.
#   tests/cluster/indexed_job_test.sh PLUME SOURCE_DIR
set -euo pipefail
plume=$(realpath "$1") source_dir=$(realpath "$2")
manifests=$source_dir/scripts/cluster
source "$source_dir/tests/cluster/compare_with_unsharded.sh"

tmp=$(mktemp -d /tmp/plume-indexed-job.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The container's command line: the single-quoted args of a manifest.
container_command() {
  sed -n "s/^ *args: \['\(.*\)'\]$/\1/p" "$1"
}
shard_command=$(container_command "$manifests/plume_indexed_job.yaml")
merge_command=$(container_command "$manifests/plume_merge_job.yaml")
[ -n "$shard_command" ] || fail "no args: ['…'] line in plume_indexed_job.yaml"
[ -n "$merge_command" ] || fail "no args: ['…'] line in plume_merge_job.yaml"

# The manifest's shard count is its completions, and the mode is Indexed.
completions=$(sed -n 's/^ *completions: *\([0-9]*\)$/\1/p' "$manifests/plume_indexed_job.yaml")
grep -q '^ *completionMode: Indexed$' "$manifests/plume_indexed_job.yaml" || fail "plume_indexed_job.yaml is not an Indexed Job"
[[ $shard_command == *"--shard-count $completions "* ]] \
  || fail "plume_indexed_job.yaml: --shard-count differs from completions: $completions"

# A scenario of 2 runs per shard (the pods' image carries its own scenarios).
runs=$((2 * completions))
jq ".runs = $runs" "$source_dir/scenarios/smoke.json" > "$tmp/smoke.json"
mkdir -p "$tmp/bin" "$tmp/results"
ln -s "$plume" "$tmp/bin/plume"
export PATH="$tmp/bin:$PATH" SCENARIO="$tmp/smoke.json" RESULTS="$tmp/results"

# Without an index, the shard command refuses to guess (exit 2, naming it).
set +e
message=$(env -u JOB_COMPLETION_INDEX -u SLURM_ARRAY_TASK_ID sh -c "$shard_command" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || fail "without JOB_COMPLETION_INDEX the shard command exited $status, expected 2"
[[ $message == *JOB_COMPLETION_INDEX* ]] || fail "without an index the message does not name JOB_COMPLETION_INDEX: $message"

# The pods, in an order a scheduler may pick.
for index in $(seq $((completions - 1)) -1 0); do
  JOB_COMPLETION_INDEX=$index sh -c "$shard_command" || fail "the shard command with JOB_COMPLETION_INDEX=$index failed"
  shard_holds "$RESULTS/shards/$index" "$index" "$completions" "$runs" || fail "shard $index is not its share of the batch"
done
sh -c "$merge_command" || fail "the merge command failed"
grep -q '<testcase' "$RESULTS/junit.xml" || fail "the merge wrote no JUnit testcase (smoke.json's expectations)"

"$plume" run "$SCENARIO" --out "$tmp/unsharded" --quiet || fail "the unsharded batch failed"
same_batch "$RESULTS/merged" "$tmp/unsharded" || fail "the merged folder is not the unsharded batch"
