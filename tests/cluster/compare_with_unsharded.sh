#!/usr/bin/env bash
# Sourced by the cluster tests: same_batch MERGED UNSHARDED fails (status 1,
# saying what differs) unless the merged folder's runs.jsonl equals the
# unsharded batch's line for line and their summary.json are equal but for
# wall_time_s (the one figure that depends on the machine's load).
same_batch() {
  local merged=$1 unsharded=$2 f
  for f in runs.jsonl summary.json; do
    if [ ! -s "$merged/$f" ]; then echo "FAIL: $merged/$f is missing or empty" >&2; return 1; fi
  done
  if ! cmp -s "$merged/runs.jsonl" "$unsharded/runs.jsonl"; then
    echo "FAIL: $merged/runs.jsonl differs from the unsharded batch's:" >&2
    diff <(cut -c1-200 "$merged/runs.jsonl") <(cut -c1-200 "$unsharded/runs.jsonl") | head -20 >&2
    return 1
  fi
  local differences n
  if ! differences=$(diff <(jq -S 'del(.. | .wall_time_s?)' "$merged/summary.json") \
                          <(jq -S 'del(.. | .wall_time_s?)' "$unsharded/summary.json")); then
    echo "FAIL: $merged/summary.json differs from the unsharded batch's (beyond wall_time_s):" >&2
    head -40 <<< "$differences" >&2
    return 1
  fi
  n=$(jq -r .run "$merged/runs.jsonl" | sort -u | wc -l)
  echo "ok: $merged equals the unsharded batch ($n runs, summary equal but for wall_time_s)"
}

# shard_holds DIR I N RUNS fails unless DIR's runs.jsonl holds exactly the
# runs r < RUNS with r mod N = I (every declarator's line of each).
shard_holds() {
  local dir=$1 index=$2 count=$3 runs=$4 found expected
  found=$(jq -r .run "$dir/runs.jsonl" | sort -nu | tr '\n' ' ')
  expected=$(seq "$index" "$count" $((runs - 1)) | tr '\n' ' ')
  if [ "$found" != "$expected" ]; then
    echo "FAIL: $dir holds the runs [ $found] of shard $index/$count, expected [ $expected]" >&2
    return 1
  fi
}
