#include "vehicles/swarm_siz_f.h"

#include <algorithm>
#include <array>

namespace plume::vehicles {

std::optional<DeclaredPoint> SwarmSizF::evaluate(const LcdpQueue& queue) const {
  if (queue.empty()) return std::nullopt;
  const Lcdp& front = queue.most_upflow();
  const Eigen::Vector2d p1 = front.p_m;
  const double eps2 = params_.epsilon_m * params_.epsilon_m;
  // eq. (7)'s survivors, as SizF counts them, and the distinct vehicles among them.
  std::array<std::uint32_t, kMaxVehicles> seen{};
  int vehicles = 0;
  std::uint32_t inside = 0;
  int after_front = 0;
  for (const Lcdp& l : queue.by_time()) {
    if ((l.p_m - p1).squaredNorm() > eps2) continue;
    ++inside;
    after_front += l.index > front.index;  // swarm queue indices are arrival order
    if (vehicles < params_.min_vehicles &&
        std::find(seen.begin(), seen.begin() + vehicles, l.vehicle_key) == seen.begin() + vehicles) {
      seen[static_cast<std::size_t>(vehicles++)] = l.vehicle_key;
    }
  }
  if (static_cast<int>(inside) <= params_.n_min || vehicles < params_.min_vehicles ||
      after_front < params_.after_front) {
    return std::nullopt;
  }
  return DeclaredPoint{p1, inside};
}

}  // namespace plume::vehicles
