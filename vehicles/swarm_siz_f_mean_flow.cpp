#include "vehicles/swarm_siz_f_mean_flow.h"

#include <limits>

#include "vehicles/lcdp_front.h"
#include "vehicles/siz_f.h"

namespace plume::vehicles {

std::optional<DeclaredPoint> mean_flow_zone(const LcdpQueue& queue, double epsilon_m, int n_min,
                                            double detected_by_t_s) {
  if (queue.empty()) return std::nullopt;
  // Over the whole queue the mean flow is the queue's running sum.
  const Lcdp* front = detected_by_t_s == std::numeric_limits<double>::infinity()
                          ? &mean_flow_front(queue)
                          : mean_flow_front_detected_by(queue, detected_by_t_s);
  if (front == nullptr) return std::nullopt;
  const std::uint32_t inside = lcdps_within(queue, front->p_m, epsilon_m, detected_by_t_s);
  if (static_cast<int>(inside) <= n_min) return std::nullopt;
  return DeclaredPoint{front->p_m, inside};
}

std::optional<DeclaredPoint> SwarmSizFMeanFlow::evaluate(const LcdpQueue& queue) const {
  return mean_flow_zone(queue, params_.epsilon_m, params_.n_min);
}

}  // namespace plume::vehicles
