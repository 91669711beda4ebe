#pragma once
// One run with every component in its own OS process, connected only by Fast
// DDS: this process starts `plume score`, `plume world` and one
// `plume vehicle` per scenario vehicle on the run's own domain id, supervises
// them, and reads the RunResult the scorer writes. A vehicle process that
// dies is dropped by the world after the answer timeout and comes back as
// lost; a world or scorer that dies fails the run with a clear message.
// The run's scratch file is removed however the run ends.

#include <cstdint>
#include <filesystem>
#include <string>

#include "scenarios/run_result.h"
#include "scenarios/scenario.h"
#include "scenarios/single_run.h"

namespace plume::scenarios {

struct ProcessRunOptions {
  std::string plume_exe;        // the plume binary (default: this process's own)
  std::string scenario_path;    // the scenario file the processes load
  // Each run claims a free domain of domain_base .. domain_base + 99 on this
  // host (domain_claim.h), run i trying domain_base + i % 100 first.
  std::uint32_t domain_base = 100;
  std::filesystem::path domain_lock_dir = "/tmp";
  // Where the scorer writes each run's result; a batch passes its results
  // folder's tmp/. Empty: the system temp folder.
  std::filesystem::path scratch_dir;
  std::string transport = "shm";
  bool ros2 = false;
  double answer_timeout_s = 2.0;
  double startup_timeout_s = 60.0;
  std::string peers;             // --peers of every component (comma-separated hosts)
  std::string discovery_server;  // --discovery-server of every component  // the world waits this long for every vehicle (external ones too) and the scorer
  double wall_limit_s = 600.0;
  std::string security_dir;     // DDS Security credentials (plume keys); empty: none
  // Observers the world waits for (`plume world --observers`): the scorer,
  // plus any listener the caller starts beside the run that announces itself.
  std::size_t observers = 1;
};

RunResult run_in_processes(const ProcessRunOptions& options, const Scenario& scenario, std::uint32_t run_index,
                           std::uint64_t run_seed, const RunOptions& run_options);

// The path of the running executable (/proc/self/exe).
std::string self_executable();

}  // namespace plume::scenarios
