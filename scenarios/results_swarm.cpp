#include "scenarios/results_swarm.h"

#include <nlohmann/json.hpp>

namespace plume::scenarios {

namespace {

nlohmann::ordered_json opt(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string swarm_run_to_json_line(const SwarmRunScore& r, const LineIdentity& identity, double min_separation_m) {
  nlohmann::ordered_json j;
  j["scenario_digest"] = identity.scenario_digest;
  j["master_seed"] = identity.master_seed;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["declarator"] = r.declarator;
  j["declarations"] = r.declarations;
  j["first_from_home_s"] = opt(r.first_from_home_s);
  j["near_source_t_s"] = opt(r.near_source_t_s);
  j["first_t_d_s"] = opt(r.first_t_d_s);
  j["first_error_m"] = opt(r.first_error_m);
  j["best_error_m"] = opt(r.best_error_m);
  j["mean_error_m"] = opt(r.mean_error_m);
  j["consensus_dx_m"] = r.consensus_d_m ? nlohmann::ordered_json(r.consensus_d_m->x()) : nlohmann::ordered_json(nullptr);
  j["consensus_dy_m"] = r.consensus_d_m ? nlohmann::ordered_json(r.consensus_d_m->y()) : nlohmann::ordered_json(nullptr);
  j["consensus_error_m"] = opt(r.consensus_error_m);
  j["closest_approach_m"] = opt(r.closest_approach_m);
  j["below_min_separation"] = r.closest_approach_m && *r.closest_approach_m < min_separation_m;
  return j.dump();
}

std::string swarm_jsonl(const std::vector<SwarmRunScore>& runs, const LineIdentity& identity, double min_separation_m) {
  std::string text;
  for (const SwarmRunScore& r : runs) text += swarm_run_to_json_line(r, identity, min_separation_m) + '\n';
  return text;
}

}  // namespace plume::scenarios
