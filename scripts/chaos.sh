#!/usr/bin/env bash
# The chaos test in its full mode: a batch killed with SIGKILL at 20 random
# (seeded) moments and resumed each time must end with the runs.jsonl of an
# uninterrupted batch, byte for byte. CI runs the same test with 6 kills.
#   scripts/chaos.sh [KILLS]     (after a build into build/)
set -euo pipefail
cd "$(dirname "$0")/.."
PLUME_CHAOS_KILLS="${1:-20}" build/bin/integrity_tests --gtest_filter='Chaos.*'
