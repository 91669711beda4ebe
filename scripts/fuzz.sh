#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang into build-fuzz/
# (only those targets) and runs each for SECONDS (default 20) from its seed
# corpus in tests/fuzz/corpus/<harness>/. A crash fails the script and leaves
# the input in build-fuzz/crashes/<harness>/.
#   scripts/fuzz.sh                      20 s per harness (scripts/test.sh: 15 s)
#   scripts/fuzz.sh 600                  a long run, 600 s per harness
#   scripts/fuzz.sh --runs 1000000 [HARNESS...]   until N executions each
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-20}")
what="${1:-20} s"
if [ "${1:-}" = --runs ]; then
  limit=(-runs="$2")
  what="$2 executions"
  shift 2
elif [ $# -gt 0 ]; then
  shift
fi
harnesses=(fuzz_scenario_loader fuzz_topic_cdr fuzz_results_readers)
if [ $# -gt 0 ]; then harnesses=("$@"); fi

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DPLUME_FUZZ=ON -DPLUME_BUILD_TESTS=OFF -DPLUME_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${harnesses[@]}"

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for h in "${harnesses[@]}"; do
  work="build-fuzz/corpus/$h"       # grows; the seeds in tests/fuzz stay as committed
  crashes="build-fuzz/crashes/$h"
  mkdir -p "$work" "$crashes"
  echo "fuzz: $h for $what"
  if ! "build-fuzz/bin/$h" "${limit[@]}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$crashes/" -print_final_stats=1 "$work" "tests/fuzz/corpus/$h" \
      2> "build-fuzz/$h.log"; then
    echo "fuzz: $h FAILED, input in $crashes/ (log build-fuzz/$h.log):"
    tail -n 40 "build-fuzz/$h.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "build-fuzz/$h.log" | sed "s/^/fuzz: $h /" || true
done
exit $status
