#include "vehicles/swarm_siz_f_mean_flow.h"

#include "vehicles/lcdp_front.h"
#include "vehicles/siz_f.h"

namespace plume::vehicles {

std::optional<DeclaredPoint> SwarmSizFMeanFlow::evaluate(const LcdpQueue& queue) const {
  if (queue.empty()) return std::nullopt;
  const Lcdp& front = mean_flow_front(queue);
  const std::uint32_t inside = lcdps_within(queue, front.p_m, params_.epsilon_m);
  if (static_cast<int>(inside) <= params_.n_min) return std::nullopt;
  return DeclaredPoint{front.p_m, inside};
}

}  // namespace plume::vehicles
