#pragma once
// `plume run --bus dds`: every run of the batch in processes
// (process_run.h). Before the first run, shared-memory files that killed
// Fast DDS processes left in /dev/shm are removed (shm_cleanup.h); the
// runs' processes load the results folder's scenario.json (so editing the
// scenario file mid-batch changes nothing), keep their scratch files in its
// tmp/, and claim their DDS domains from the setup's base (domain_claim.h).

#include "scenarios/batch_runner.h"
#include "scenarios/cli/scenario_commands.h"

namespace plume::scenarios {

RunFunction process_run_function(const BusRunSetup& setup);

}  // namespace plume::scenarios
