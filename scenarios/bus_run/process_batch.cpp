#include "scenarios/bus_run/process_batch.h"

#include <cstdio>

#include "scenarios/bus_run/process_run.h"
#include "scenarios/bus_run/shm_cleanup.h"
#include "scenarios/results_files.h"

namespace plume::scenarios {

RunFunction process_run_function(const BusRunSetup& setup) {
  const ShmCleanup cleaned = clean_stale_shm_segments();
  if (cleaned.segments_removed > 0) {
    std::fprintf(stderr, "removed %zu shared-memory files of dead Fast DDS processes from /dev/shm\n",
                 cleaned.segments_removed);
  }
  ProcessRunOptions o;
  o.scenario_path = (setup.results_dir / results_files::kScenario).string();
  o.scratch_dir = setup.results_dir / results_files::kTempDir;
  o.domain_base = setup.domain_base;
  o.security_dir = setup.security_dir;
  o.startup_timeout_s = setup.startup_timeout_s;
  o.peers = setup.peers;
  o.discovery_server = setup.discovery_server;
  if (!o.peers.empty() || !o.discovery_server.empty()) o.transport = "udp";
  return [o](const Scenario& s, std::uint32_t i, std::uint64_t seed, const RunOptions& ro) {
    return run_in_processes(o, s, i, seed, ro);
  };
}

}  // namespace plume::scenarios
