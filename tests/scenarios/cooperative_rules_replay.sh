#!/usr/bin/env bash
# scripts/cooperative_rules.py replays the cooperative declarators on LCDP
# streams (README "Swarm"); its figures stand for the declarators only if the
# replay declares where and when they do. On runs where the vehicles ran the
# declarator and flew on after it declared (no end-of-search switch), every
# run's first declaration must be the replay's.
#   cooperative_rules_replay.sh LCDP_STREAM_BINARY REPOSITORY_ROOT
set -euo pipefail
stream_bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A 400 s mission: the runs are the shipped files' up to then (a vehicle whose
# own SIZ_T never declares would otherwise fly 1000 s).
jq '.mission.t_max_s = 400' "$root/scenarios/swarm3_coop_own.json" > "$work/mean_flow_own.json"
"$stream_bin" "$work/mean_flow_own.json" --runs 4 --jobs 2 > "$work/mean_flow.jsonl"
python3 "$root/scripts/cooperative_rules.py" "$work/mean_flow.jsonl" --check swarm_siz_f_mean_flow=mean_flow_7m_4

# swarm3_coop_confirmed without the switch.
jq '.name = "swarm3_coop_confirmed_own" | .mission.t_max_s = 400 | .vehicles |= map(del(.cooperation))' \
  "$root/scenarios/swarm3_coop_confirmed.json" > "$work/confirmed_own.json"
"$stream_bin" "$work/confirmed_own.json" --runs 4 --jobs 2 > "$work/confirmed.jsonl"
python3 "$root/scripts/cooperative_rules.py" "$work/confirmed.jsonl" --check swarm_siz_f_confirmed=confirmed_90s_core_1m_3
