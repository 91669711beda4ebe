#pragma once
// A Monte-Carlo batch: runs of a scenario spread over threads, scored, and
// written to one results folder (scenarios/README.md, "Results"):
//   scenario.json  the resolved scenario (every default filled in; rerunnable)
//   batch.json     the shard of the batch this folder holds
//   runs.jsonl     one line per (run, vehicle, declarator), in run order
//   summary.json   Table I fields per declarator (and per vehicle)
//   table.md       Table I beside the paper's
//   trace/         with trace_runs > 0: trajectories of the first runs
// One writer at a time (folder_lock.h). Rerunning into a folder resumes it:
// every line is checked against the scenario (runs_check.h), completed runs
// are kept and skipped, and a folder is never shrunk or adopted. Results
// never depend on the number of threads.

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "scenarios/batch_error.h"
#include "scenarios/folder_lock.h"
#include "scenarios/progress.h"
#include "scenarios/results_summary.h"
#include "scenarios/scenario.h"
#include "scenarios/scoring.h"
#include "scenarios/single_run.h"

namespace plume::scenarios {

struct BatchOptions {
  unsigned jobs = 0;                 // worker threads; 0 = hardware threads
  std::filesystem::path out_dir;     // required
  std::uint32_t shard_index = 0;     // this folder holds runs i with i % shard_count == shard_index
  std::uint32_t shard_count = 1;
  std::uint32_t trace_runs = 0;      // write trajectories of runs 0 .. trace_runs-1
  Progress::Style progress = Progress::Style::kAuto;
  // The caller's lock on out_dir, to hold it beyond the batch (plume run
  // writes the report under it); without one the batch locks the folder itself.
  std::shared_ptr<const FolderLock> folder_lock;
};

using RunFunction = std::function<RunResult(const Scenario&, std::uint32_t run_index,
                                            std::uint64_t run_seed, const RunOptions&)>;

struct BatchResult {
  std::uint32_t runs_in_shard = 0;
  std::uint32_t runs_resumed = 0;    // found complete in runs.jsonl
  std::uint32_t runs_executed = 0;   // run by this call
  double wall_time_s = 0.0;
  std::vector<Score> scores;         // every line of runs.jsonl, in order
  GroupedSummary summary;
};

// The run indices of one shard, in the order they are written.
std::vector<std::uint32_t> shard_run_indices(std::uint32_t runs, std::uint32_t shard_index,
                                             std::uint32_t shard_count);

// A JSON file of a results (or sweep) folder, nesting depth checked before it
// is parsed (json_depth.h); throws BatchError naming the file.
nlohmann::json read_json_file(const std::filesystem::path& path);

// Parses "I/N" (0 <= I < N); throws BatchError.
std::pair<std::uint32_t, std::uint32_t> parse_shard(const std::string& text);

BatchResult run_batch(const Scenario& scenario, const BatchOptions& options,
                      const RunFunction& run = run_single);

// Writes summary.json and table.md for `scores` into `dir`.
GroupedSummary write_summary_files(const std::filesystem::path& dir, const Scenario& scenario,
                                   const std::vector<Score>& scores, const BatchInfo& info);

// plume merge: joins shard folders (same scenario, disjoint runs) into
// `out_dir` with one runs.jsonl in run order and the summary an unsharded
// batch would give. Throws BatchError.
// `out_lock`: as BatchOptions::folder_lock, for out_dir.
BatchResult merge_shards(const std::vector<std::filesystem::path>& shard_dirs,
                         const std::filesystem::path& out_dir,
                         std::shared_ptr<const FolderLock> out_lock = nullptr);

}  // namespace plume::scenarios
