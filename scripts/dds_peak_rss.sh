#!/usr/bin/env bash
# Peak resident memory (VmHWM, from /usr/bin/time) of the world, the first
# vehicle and the scorer of one run over Fast DDS, each in its own process,
# while the scorer lags: it is stopped (SIGSTOP) for PAUSE seconds, DELAY
# seconds into the run, so the writers' histories keep every
# sample it has not acknowledged (README "Memory while the scorer lags").
#
#   scripts/dds_peak_rss.sh [--vehicles N] [--mission-s S] [--delay-s D] [--pause-s P] [--domain ID]
#
#   --vehicles N   vehicles of the generated scenario (default 3)
#   --mission-s S  mission length, simulated seconds (default 600)
#   --delay-s D    seconds from the run's start to the pause (default 0.3)
#   --pause-s P    seconds the scorer stays stopped; 0: not paused (default 2)
#   --domain ID    DDS domain of the run (default 150 + the shell's pid % 50)
#
# PLUME_DDS_PROFILES=FILE measures another Fast DDS profile file (e.g. an
# older commit's components/dds/profiles/plume_profiles.xml).
# Prints the exit statuses and the three peaks in MB, then the world's own
# line (simulated and wall seconds: a pause inside the run slows the world).
set -euo pipefail

vehicles=3
mission_s=600
delay_s=0.3
pause_s=2
domain=$((150 + $$ % 50))
while [[ $# -gt 0 ]]; do
  case "$1" in
    --vehicles) vehicles="$2"; shift 2 ;;
    --mission-s) mission_s="$2"; shift 2 ;;
    --delay-s) delay_s="$2"; shift 2 ;;
    --pause-s) pause_s="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    *) echo "dds_peak_rss.sh: unknown option '$1' (expected --vehicles, --mission-s, --delay-s, --pause-s, --domain)" >&2
       exit 2 ;;
  esac
done

root="$(cd "$(dirname "$0")/.." && pwd)"
plume="$root/build/bin/plume"
[[ -x "$plume" ]] || { echo "dds_peak_rss.sh: $plume not built (cmake --build build)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "dds_peak_rss.sh: /usr/bin/time missing (apt-get install time)" >&2; exit 2; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

# Homes on a grid upstream of the source, 5 m by 12 m apart (as the 32-vehicle ProcessRun test).
python3 - "$vehicles" "$mission_s" > "$dir/scenario.json" <<'EOF'
import json, sys
n, t = int(sys.argv[1]), float(sys.argv[2])
vehicles = [{"id": "auv%02d" % i, "home_m": [60.0 + 5.0 * (i % 8), -42.0 + 12.0 * (i // 8)]} for i in range(n)]
print(json.dumps({"name": "peak_rss", "vehicles": vehicles, "mission": {"t_max_s": t, "spin_up_s": 20.0},
                  "runs": 1, "master_seed": 11}))
EOF

common=("$dir/scenario.json" --domain "$domain" --silence-timeout 20 --startup-timeout 30)
timed=(/usr/bin/time -f %M -o)
"${timed[@]}" "$dir/scorer.rss" "$plume" score "${common[@]}" --result "$dir/result.json" 2> "$dir/scorer.err" & scorer=$!
"${timed[@]}" "$dir/world.rss" "$plume" world "${common[@]}" --answer-timeout 20 > "$dir/world.out" 2> "$dir/world.err" & world=$!
others=()
for ((i = 0; i < vehicles; ++i)); do
  id=$(printf 'auv%02d' "$i")
  "${timed[@]}" "$dir/$id.rss" "$plume" vehicle "${common[@]}" --id "$id" 2> "$dir/$id.err" & others+=($!)
done

# The run has started once the scorer has used 0.1 s of CPU: before, it
# only waits (start-up takes a few ms), after, it records every period.
scorer_pid=""
while [[ -z "$scorer_pid" ]]; do scorer_pid=$(pgrep -P "$scorer" || true); done  # the plume under /usr/bin/time
cpu_ticks() { awk '{print $14 + $15}' "/proc/$scorer_pid/stat" 2>/dev/null || echo 1000000; }
while (( $(cpu_ticks) < $(getconf CLK_TCK) / 10 )); do sleep 0.02; done
sleep "$delay_s"
if [[ "$pause_s" != 0 ]]; then
  kill -STOP "$scorer_pid"
  sleep "$pause_s"
  kill -CONT "$scorer_pid"
fi

scorer_status=0; wait "$scorer" || scorer_status=$?
world_status=0; wait "$world" || world_status=$?
vehicle_statuses=""
for p in "${others[@]}"; do s=0; wait "$p" || s=$?; vehicle_statuses+="$s "; done
# /usr/bin/time's last line is the peak in kB (before it, "Command exited with non-zero status N").
mb() { tail -n 1 "$dir/$1.rss" | awk '{printf "%.0f", $1 / 1024}'; }
echo "vehicles=$vehicles mission_s=$mission_s pause_s=$pause_s (after ${delay_s} s) " \
     "status: world $world_status scorer $scorer_status vehicles ${vehicle_statuses% } " \
     "peak RSS MB: world $(mb world) vehicle auv00 $(mb auv00) scorer $(mb scorer)"
echo "  $(cat "$dir/world.out")"
[[ "$scorer_status" == 0 ]] || { echo "scorer:"; tail -n 3 "$dir/scorer.err"; }
[[ "$world_status" == 0 ]] || { echo "world:"; tail -n 3 "$dir/world.err"; }
