#include "upflow_centroid.h"

#include <cmath>

namespace study {

std::optional<plume::vehicles::DeclaredPoint> UpflowCentroid::evaluate(
    const plume::vehicles::LcdpQueue& queue) const {
  if (queue.empty()) return std::nullopt;
  const Eigen::Vector2d p1 = queue.most_upflow().p_m;
  const double k1 = queue.upflow_key_m(p1);
  const double r2 = params_.radius_m * params_.radius_m;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  double weight_sum = 0.0;
  int count = 0;
  for (const plume::vehicles::Lcdp& l : queue.by_time()) {
    if ((l.p_m - p1).squaredNorm() > r2) continue;
    const double w = std::exp(-(k1 - queue.upflow_key_m(l.p_m)) / params_.length_m);
    weighted += w * l.p_m;
    weight_sum += w;
    ++count;
  }
  if (count <= params_.n_min) return std::nullopt;
  return plume::vehicles::DeclaredPoint{weighted / weight_sum, static_cast<std::uint32_t>(count)};
}

}  // namespace study
