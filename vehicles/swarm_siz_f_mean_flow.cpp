#include "vehicles/swarm_siz_f_mean_flow.h"

#include <cmath>
#include <limits>

#include "vehicles/siz_f.h"

namespace plume::vehicles {

std::optional<DeclaredPoint> SwarmSizFMeanFlow::evaluate(const LcdpQueue& queue) const {
  if (queue.empty()) return std::nullopt;
  const double mean_flow_rad = queue.mean_flow_direction_rad();
  const Eigen::Vector2d upflow(-std::cos(mean_flow_rad), -std::sin(mean_flow_rad));
  const Lcdp* front = nullptr;
  double front_key_m = -std::numeric_limits<double>::infinity();
  for (const Lcdp& l : queue.by_time()) {
    const double key_m = upflow.dot(l.p_m);
    if (key_m >= front_key_m) {  // >=: a tie goes to the later LCDP, as in the queue's heap
      front_key_m = key_m;
      front = &l;
    }
  }
  const std::uint32_t inside = lcdps_within(queue, front->p_m, params_.epsilon_m);
  if (static_cast<int>(inside) <= params_.n_min) return std::nullopt;
  return DeclaredPoint{front->p_m, inside};
}

}  // namespace plume::vehicles
