#pragma once
// summary.json: per declarator (and per vehicle when there are several) the
// Table I fields — runs, success, success_rate, spurious, over_time, lost,
// mean_dx_m, mean_dy_m, mean_error_m, within_2m, within_2_5m, within_5_10m,
// mean_time_to_declare_s (T_D, the paper's time cost: from the first time
// within 10 m of the source), mean_t_from_home_s (from leaving home), lcdp_statistics (contact origins of the LCDPs and
// the distribution of the time between them), and beside each rate and mean
// its 95 % interval as [lo, hi] (`<field>_ci95`; the bins' as
// `within_*_share_ci95`, shares of the successes; confidence.h) — plus the scenario name, master seed, runs, version
// and the batch's wall time. With several vehicles, "swarm": per group
// (all_declarators, then each declarator) the SwarmSummary fields.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

#include "scenarios/scoring.h"

namespace plume::scenarios {

struct BatchInfo {
  std::string scenario;
  std::uint64_t master_seed = 0;
  std::uint32_t runs = 0;          // runs in the batch (all shards)
  std::uint32_t shard_index = 0;   // 0-based
  std::uint32_t shard_count = 1;
  double wall_time_s = 0.0;        // this batch; for a merge, the sum over shards
};

nlohmann::ordered_json summary_to_json(const Summary& summary);
// A `<field>_ci95` of a summary row: [lo, hi], or none when absent (folders
// written before intervals were reported) or null; anything else throws.
std::optional<Interval> interval_from_json(const nlohmann::json& row, const std::string& key);
// A bin's share of a row's successes (e.g. within_2m / success, in [0, 1]),
// none when the row has no successes: the one definition the expectations,
// sweep.md and the sweep page read.
std::optional<double> share_of_successes(const nlohmann::json& row, const char* count_key);
// Reads the fields summary_to_json writes (for merge and tests).
Summary summary_from_json(const nlohmann::json& j);

nlohmann::ordered_json swarm_summary_to_json(const SwarmSummary& summary);
SwarmSummary swarm_summary_from_json(const nlohmann::json& j);

nlohmann::ordered_json summary_file_json(const GroupedSummary& grouped, const BatchInfo& info);

}  // namespace plume::scenarios
