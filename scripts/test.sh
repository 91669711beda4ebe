#!/usr/bin/env bash
# The README's second command: installs what is missing, builds everything
# (Release) into build/, and runs the whole test suite with CTest.
#   scripts/test.sh              the suite as CI runs it
#   scripts/test.sh --sanitize   the same under AddressSanitizer + UBSan, in build-asan/
# Then it runs every libFuzzer harness for PLUME_FUZZ_SECONDS (default 15)
# seconds from its seed corpus (scripts/fuzz.sh, a separate clang build in
# build-fuzz/); a crash fails the run. PLUME_FUZZ_SECONDS=0 skips them.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-asan
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLUME_SANITIZE=ON -DPLUME_BUILD_BENCH=OFF)
  # Fast DDS keeps process-wide singletons alive at exit; leak reports from
  # them are not ours. libfastrtps 2.9 itself frees its RTPSReader/RTPSWriter
  # with a mismatched sized delete (every report of that kind is inside
  # ~RTPSReader/~RTPSWriter in the library), so that one check is off.
  # Everything else ASan/UBSan finds fails the run.
  export ASAN_OPTIONS="detect_leaks=0:new_delete_type_mismatch=0:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi

./scripts/install_deps.sh
cmake -S . -B "$build_dir" "${cmake_args[@]}"
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
fuzz_seconds="${PLUME_FUZZ_SECONDS:-15}"
if [ "$fuzz_seconds" != 0 ] && [ "$build_dir" = build ]; then
  ./scripts/fuzz.sh "$fuzz_seconds"
fi
