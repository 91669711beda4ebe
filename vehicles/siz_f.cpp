#include "vehicles/siz_f.h"

namespace plume::vehicles {

std::uint32_t lcdps_within(const LcdpQueue& queue, const Eigen::Vector2d& centre_m, double radius_m,
                           double detected_by_t_s) {
  const double r2 = radius_m * radius_m;
  std::uint32_t inside = 0;
  for (const Lcdp& l : queue.by_time()) inside += l.t_s <= detected_by_t_s && (l.p_m - centre_m).squaredNorm() <= r2;
  return inside;
}

SizF::SizF(const SizFParams& params) : params_(params) {}

std::optional<DeclaredPoint> SizF::evaluate(const LcdpQueue& queue) const {
  if (queue.empty()) return std::nullopt;
  const Eigen::Vector2d p1 = queue.most_upflow().p_m;
  const std::uint32_t inside = lcdps_within(queue, p1, params_.epsilon_m);  // survivors of the eq. (7) loop
  if (static_cast<int>(inside) <= params_.n_min) return std::nullopt;
  return DeclaredPoint{p1, inside};
}

}  // namespace plume::vehicles
