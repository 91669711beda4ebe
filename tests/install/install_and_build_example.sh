#!/bin/sh
# The framework used from another tree, as a researcher would: install this
# build into an empty prefix, configure and build examples/out_of_tree against
# that prefix alone (find_package(plume_swarm)), run its scenario (its own
# declarator beside SIZ_T and SIZ_F, its own Find-Plume layer) with the
# example's host in-process and over DDS (the two must give the same runs),
# check the new declarator is scored and reported, and build the Debian package.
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

scenario=$source/examples/out_of_tree/study_lawnmower.json
# plume itself knows neither part: a clear refusal naming the place.
if "$prefix/bin/plume" validate "$scenario" >"$scratch/plain.log" 2>&1; then
  echo "the installed plume accepted a scenario naming the example's parts" >&2
  exit 1
fi
grep -q "/vehicles/0/declarators/2/name: expected a registered declarator (siz_t, siz_f, swarm_siz_f, swarm_siz_f_mean_flow, swarm_siz_f_confirmed), found \"upflow_centroid\"" \
  "$scratch/plain.log"
grep -q "/vehicles/0/behaviors/find_plume/name: expected a registered Find-Plume behavior" "$scratch/plain.log"
"$host" validate "$scenario"

"$host" run "$scenario" --runs 2 -q --out "$scratch/inprocess" --junit "$scratch/junit.xml"
"$host" run "$scenario" --runs 2 -q --bus dds --out "$scratch/dds"
# The lines carry no timing; the two buses must agree on every one.
cmp "$scratch/inprocess/runs.jsonl" "$scratch/dds/runs.jsonl"
# The example's declarator is scored and reported under its name, beside the paper's.
for d in siz_t siz_f upflow_centroid; do
  test "$(grep -c "\"declarator\":\"$d\"" "$scratch/inprocess/runs.jsonl")" -eq 2
  grep -q "\"$d\"" "$scratch/inprocess/summary.json"
done
grep -q "^| UPFLOW_CENTROID (r = 6 m, N_min = 6, λ = 2 m) |" "$scratch/inprocess/table.md"
grep -q "UPFLOW_CENTROID" "$scratch/inprocess/report.html"

# The Debian package, with the Debian packages it needs as dependencies.
(cd "$build" && cpack -G DEB -B "$scratch/deb" >"$scratch/cpack.log")
deb=$(ls "$scratch"/deb/plume-swarm_*.deb)
dpkg-deb -I "$deb" | grep -q "Depends:.*libfastrtps-dev"
dpkg-deb -c "$deb" | grep -q "./usr/lib/cmake/plume_swarm/plume_swarmConfig.cmake"
dpkg-deb -c "$deb" | grep -q "./usr/bin/plume"
echo "installed, example built against $prefix alone, runs equal on both buses, $(basename "$deb") built"
