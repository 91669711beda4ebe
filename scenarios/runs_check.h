#pragma once
// What a folder's runs.jsonl may hold for a batch: line after line, the runs
// of the batch's shard in order, each line carrying this scenario's digest
// and master seed, its run index and that run's seed, and each run the
// (vehicle, declarator) lines of every vehicle of the scenario. Only the tail
// may fall short: part of the next run, or a last line cut off mid-write.
// Anything else means the folder was written by something else (another
// scenario, seed or shard, another tool, an older plume) and is refused.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/scoring.h"

namespace plume::scenarios {

struct CheckedRuns {
  std::vector<Score> scores;       // the lines of the complete runs, in file order
  std::size_t runs = 0;            // complete runs at the head of the file
  std::uintmax_t bytes = 0;        // the file's length up to the end of those runs
  std::uintmax_t file_bytes = 0;   // the whole file (0 when there is none)
};

// `order`: the run indices the folder's batch writes (shard_run_indices).
// Throws BatchError naming file:line, what the line should be and what it is.
CheckedRuns check_runs_file(const std::filesystem::path& path, const Scenario& scenario,
                            const std::vector<std::uint32_t>& order);

}  // namespace plume::scenarios
