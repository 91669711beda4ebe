#pragma once
// sweep.json and sweep.md of a sweep folder (pure: JSON and text).
//   sweep.json — {"scenario", "plan": {digest, parameters, runs, master_seed,
//                 seeds}, "points": [{index, label, folder, values, master_seed,
//                 declarators, swarm?}]}: each point's summary rows as its own
//                 summary.json has them (with their 95 % intervals);
//   sweep.md   — per declarator one table, a row per point: success rate,
//                mean error, within 2 m, T_D, each with its interval.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/sweep_grid.h"

namespace plume::scenarios {

// What makes two sweeps the same sweep (a folder may be resumed only by its own).
nlohmann::json sweep_plan_json(const std::string& scenario_digest, const std::vector<SweepParameter>& parameters,
                               std::uint32_t runs, std::uint64_t master_seed, bool common_seed);

// One finished point: its grid entry, its master seed and its summary.json.
struct SweepPointResult {
  SweepPoint point;
  std::uint64_t master_seed = 0;
  nlohmann::json summary;
};

nlohmann::json sweep_file_json(const std::string& scenario, const nlohmann::json& plan,
                               const std::vector<SweepPointResult>& points);

std::string sweep_markdown(const nlohmann::json& sweep_file);

}  // namespace plume::scenarios
