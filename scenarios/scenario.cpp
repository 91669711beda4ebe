#include "scenarios/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios/declarator_registry.h"

namespace plume::scenarios {

int steps_per_period(const Scenario& s) {
  return static_cast<int>(std::lround(s.mission.control_period_s / s.world.dt_s));
}

std::uint64_t spin_up_steps(const Scenario& s) {
  return static_cast<std::uint64_t>(std::llround(s.mission.spin_up_s / s.world.dt_s));
}

std::vector<std::string> declarator_names(const VehicleSpec& v) {
  if (v.external) return v.external_declarators;
  std::vector<std::string> names;
  for (const NamedPart& d : v.declarators) names.push_back(d.name);
  return names;
}

std::vector<std::pair<std::string, std::string>> declarator_labels(const VehicleSpec& v) {
  std::vector<std::pair<std::string, std::string>> labels;
  if (v.external) {
    for (const auto& name : v.external_declarators) labels.emplace_back(name, "external vehicle " + v.id);
    return labels;
  }
  for (const NamedPart& d : v.declarators) labels.emplace_back(d.name, declarator_registry().label(d.name, d.params));
  return labels;
}

std::vector<std::string> external_vehicle_ids(const Scenario& s) {
  std::vector<std::string> ids;
  for (const auto& v : s.vehicles)
    if (v.external) ids.push_back(v.id);
  return ids;
}

double swarm_min_separation_m(const Scenario& s) {
  double least_m = kDefaultMinSeparationM;
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const double m = s.vehicles[i].agent.avoidance.min_separation_m;
    least_m = i == 0 ? m : std::min(least_m, m);
  }
  return least_m;
}

ScoringParams scoring_params(const Scenario& s) {
  ScoringParams p;
  p.source_m = s.world.source_m;
  const Eigen::Vector2d& mean = s.world.flow.mean_mps;
  p.mean_flow_direction_rad = mean.squaredNorm() > 0.0 ? std::atan2(mean.y(), mean.x()) : 0.0;
  p.t_max_s = s.mission.t_max_s;
  return p;
}

}  // namespace plume::scenarios
