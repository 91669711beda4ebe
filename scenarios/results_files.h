#pragma once
// The names of everything a results folder holds (scenarios/README.md,
// "Results folder"), in one place so writers, readers and tests agree.

namespace plume::scenarios::results_files {

inline constexpr const char* kScenario = "scenario.json";  // the resolved scenario
inline constexpr const char* kBatch = "batch.json";        // {"shard_index", "shard_count"}
inline constexpr const char* kRuns = "runs.jsonl";         // one line per (run, vehicle, declarator)
inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kTable = "table.md";
inline constexpr const char* kReport = "report.html";
inline constexpr const char* kTraceDir = "trace";          // trace/run_NNNNN_<vehicle>.csv
inline constexpr const char* kLock = "plume.lock";         // flock of the one writer; holds its pid
inline constexpr const char* kTempDir = "tmp";             // scratch files of runs under way
inline constexpr const char* kTempSuffix = ".tmp";         // a file being replaced atomically

// A sweep folder (plume sweep): its plan and results, and one ordinary
// results folder per grid point under points/.
inline constexpr const char* kSweep = "sweep.json";
inline constexpr const char* kSweepTable = "sweep.md";
inline constexpr const char* kSweepReport = "sweep.html";
inline constexpr const char* kSweepPoints = "points";

}  // namespace plume::scenarios::results_files
