#pragma once
// `plume run`, `plume validate` and `plume merge`.

#include <filesystem>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/batch_runner.h"

namespace plume::scenarios {

// What `plume run` tells a bus about the batch before its first run.
struct BusRunSetup {
  std::filesystem::path results_dir;  // holds scenario.json (what the runs load) and tmp/ (their scratch)
  std::uint32_t domain_base = 100;    // --domain-base: the first DDS domain a run may claim
  std::string security_dir;           // --security: DDS Security credentials (empty: none; a bus without a network refuses one)
  double startup_timeout_s = 60.0;    // --startup-timeout: how long a run waits for its components (external vehicles too)
  std::string peers;                  // --peers: unicast discovery peers of every component (implies UDP)
  std::string discovery_server;       // --discovery-server HOST:PORT (implies UDP)
};

// How `plume run --bus NAME` executes one run of a batch: the factory gets
// the batch's setup and returns the run function.
using RunFunctionFactory = std::function<RunFunction(const BusRunSetup& setup)>;
using BusChoices = std::vector<std::pair<std::string, RunFunctionFactory>>;

// Adds run, validate and merge to the plume host (scenarios/app). Call once
// from main() before the command line is parsed. The first bus is the
// default; the host passes the in-process component bus and the
// process-per-component Fast DDS deployment (scenarios/bus_run/).
// `after_batch(dir)` runs once a batch or a merge has written its folder (the
// host passes the HTML report writer).
using AfterBatch = std::function<void(const std::filesystem::path& results_dir)>;
void register_subcommands(BusChoices buses = {{"cores", [](const BusRunSetup&) { return RunFunction(run_single); }}},
                          AfterBatch after_batch = {});

}  // namespace plume::scenarios
