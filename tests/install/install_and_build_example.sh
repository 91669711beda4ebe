#!/bin/sh
# The framework used from another tree, as a researcher would: install this
# build into an empty prefix, configure and build examples/out_of_tree against
# that prefix alone (find_package(plume_swarm)), run a scenario with the
# example's host in-process and over DDS (the two must give the same runs),
# and build the Debian package.
#   install_and_build_example.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -eu
build=$1 source=$2 scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"
prefix=$scratch/prefix

cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"
test -f "$prefix/lib/cmake/plume_swarm/plume_swarmConfig.cmake"
test -f "$prefix/include/plume_swarm/idl_gen/plume_msgs/msg/SensorReading.h"
test -f "$prefix/share/plume_swarm/scenario.schema.json"
test -x "$prefix/bin/plume"

# The example sees only the prefix: no source tree, no build tree.
launcher=""
if command -v ccache >/dev/null 2>&1; then launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache; fi
cmake -S "$source/examples/out_of_tree" -B "$scratch/example" -DCMAKE_PREFIX_PATH="$prefix" $launcher \
  >"$scratch/configure.log"
if grep -q -- "$source/world\|$source/components\|$build/idl_gen" "$scratch/example/CMakeFiles/my_plume.dir/flags.make"; then
  echo "the example's include paths reach into the source or build tree:" >&2
  cat "$scratch/example/CMakeFiles/my_plume.dir/flags.make" >&2
  exit 1
fi
cmake --build "$scratch/example" -j2 >"$scratch/build.log"
host=$scratch/example/my_plume
"$host" --study-version

scenario=$prefix/share/plume_swarm/scenarios/smoke.json
"$host" run "$scenario" --runs 2 -q --out "$scratch/inprocess" --junit "$scratch/junit.xml"
"$host" run "$scenario" --runs 2 -q --bus dds --out "$scratch/dds"
# The lines carry no timing; the two buses must agree on every one.
cmp "$scratch/inprocess/runs.jsonl" "$scratch/dds/runs.jsonl"
grep -q '"siz_f"' "$scratch/inprocess/summary.json"
test -f "$scratch/inprocess/report.html"

# The Debian package, with the Debian packages it needs as dependencies.
(cd "$build" && cpack -G DEB -B "$scratch/deb" >"$scratch/cpack.log")
deb=$(ls "$scratch"/deb/plume-swarm_*.deb)
dpkg-deb -I "$deb" | grep -q "Depends:.*libfastrtps-dev"
dpkg-deb -c "$deb" | grep -q "./usr/lib/cmake/plume_swarm/plume_swarmConfig.cmake"
dpkg-deb -c "$deb" | grep -q "./usr/bin/plume"
echo "installed, example built against $prefix alone, runs equal on both buses, $(basename "$deb") built"
