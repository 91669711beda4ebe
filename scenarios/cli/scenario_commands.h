#pragma once
// `plume run`, `plume validate` and `plume merge`.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/batch_runner.h"

namespace plume::scenarios {

// How `plume run --bus NAME` executes one run of a batch: the factory gets
// the scenario file's path and the DDS Security credentials folder (empty:
// none; a bus without a network refuses one) and returns the run function.
struct RunDeployment {
  std::string scenario_path;
  std::string security_dir;
};
using RunFunctionFactory = std::function<RunFunction(const RunDeployment& deployment)>;
using BusChoices = std::vector<std::pair<std::string, RunFunctionFactory>>;

// Adds run, validate and merge to the plume host (components/cli). Call once
// from main() before the command line is parsed. The first bus is the
// default; the host passes the in-process component bus and the
// process-per-component Fast DDS deployment (scenarios/bus_run/).
// `after_batch(dir)` runs once a batch or a merge has written its folder (the
// host passes the HTML report writer).
using AfterBatch = std::function<void(const std::filesystem::path& results_dir)>;
void register_subcommands(BusChoices buses = {{"cores", [](const RunDeployment&) { return RunFunction(run_single); }}},
                          AfterBatch after_batch = {});

}  // namespace plume::scenarios
