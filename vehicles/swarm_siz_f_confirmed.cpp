#include "vehicles/swarm_siz_f_confirmed.h"

#include <algorithm>
#include <limits>

#include "vehicles/siz_f.h"
#include "vehicles/swarm_siz_f_mean_flow.h"

namespace plume::vehicles {

std::optional<DeclaredPoint> SwarmSizFConfirmed::evaluate(const LcdpQueue& swarm_queue) const {
  double newest_t_s = -std::numeric_limits<double>::infinity();
  for (const Lcdp& l : swarm_queue.by_time()) newest_t_s = std::max(newest_t_s, l.t_s);
  return evaluate_at(swarm_queue, newest_t_s);
}

std::optional<DeclaredPoint> SwarmSizFConfirmed::evaluate_at(const LcdpQueue& swarm_queue, double t_s) const {
  const auto declared = mean_flow_zone(swarm_queue, params_.epsilon_m, params_.n_min);
  if (!declared) return std::nullopt;
  if (params_.core_n > 0 &&
      static_cast<int>(lcdps_within(swarm_queue, declared->p_m, params_.core_m)) >= params_.core_n) {
    return declared;
  }
  if (!mean_flow_zone(swarm_queue, params_.epsilon_m, params_.n_min, t_s - params_.confirm_s)) return std::nullopt;
  return declared;
}

}  // namespace plume::vehicles
