#include "vehicles/swarm_siz_f_confirmed.h"

#include <algorithm>
#include <limits>

#include "vehicles/lcdp_front.h"
#include "vehicles/siz_f.h"

namespace plume::vehicles {

std::optional<DeclaredPoint> SwarmSizFConfirmed::evaluate(const LcdpQueue& swarm_queue) const {
  double newest_t_s = -std::numeric_limits<double>::infinity();
  for (const Lcdp& l : swarm_queue.by_time()) newest_t_s = std::max(newest_t_s, l.t_s);
  return evaluate_at(swarm_queue, newest_t_s);
}

std::optional<DeclaredPoint> SwarmSizFConfirmed::evaluate_at(const LcdpQueue& swarm_queue, double t_s) const {
  if (swarm_queue.empty()) return std::nullopt;
  const Lcdp& front = mean_flow_front(swarm_queue);
  const std::uint32_t inside = lcdps_within(swarm_queue, front.p_m, params_.epsilon_m);
  if (static_cast<int>(inside) <= params_.n_min) return std::nullopt;
  const DeclaredPoint declared{front.p_m, inside};
  if (params_.core_n > 0 &&
      static_cast<int>(lcdps_within(swarm_queue, front.p_m, params_.core_m)) >= params_.core_n) {
    return declared;
  }
  const double old_by_t_s = t_s - params_.confirm_s;
  const Lcdp* old_front = mean_flow_front_detected_by(swarm_queue, old_by_t_s);
  if (old_front == nullptr) return std::nullopt;
  const std::uint32_t old_inside = lcdps_within(swarm_queue, old_front->p_m, params_.epsilon_m, old_by_t_s);
  if (static_cast<int>(old_inside) <= params_.n_min) return std::nullopt;
  return declared;
}

}  // namespace plume::vehicles
