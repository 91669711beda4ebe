#!/usr/bin/env bash
# Installs whichever of plume-swarm's Debian 12 build and test dependencies are
# missing. Idempotent: a second run installs nothing and only checks.
set -euo pipefail

packages=(
  build-essential cmake
  libfastrtps-dev libfastcdr-dev fastddsgen
  libeigen3-dev nlohmann-json3-dev
  libcli11-dev libvalijson-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium  # headless browser for the HTML report test (tests/report)
  libssl-dev  # libcrypto: `plume keys` and the credential checks of DDS Security mode
  clang libfuzzer-14-dev  # scripts/fuzz.sh: the libFuzzer harnesses of tests/fuzz
  slurm-wlm munge  # tests/cluster: a real single-node Slurm runs the job-array scripts
  jq  # tests/cluster: compares summary.json files; tests/scenarios: edits a scenario for the replay test
  python3  # scripts/cooperative_rules.py: the replay of cooperative declaration rules (README "Swarm", tests/scenarios)
  file  # cpack -G DEB finds the ELF files to hand to dpkg-shlibdeps with it (tests/install)
  cyclonedds-dev cyclonedds-tools  # idl/examples/cyclone_vehicle: the cross-vendor vehicle (C API, idlc) of tests/bus_run
  fastdds-tools  # `fastdds discovery`: the Discovery Server of the discovery tests and multi-host runs (docs/multi_host.md)
  iproute2  # ip link / ip netns: the no-multicast and two-namespace tests of tests/bus_run
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
