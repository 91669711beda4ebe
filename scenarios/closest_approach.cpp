#include "scenarios/closest_approach.h"

#include <algorithm>
#include <cmath>

namespace plume::scenarios {

void ClosestApproach::observe_pair(std::size_t a, std::size_t b, const Eigen::Vector2d* track_a,
                                   const Eigen::Vector2d* track_b, std::size_t n) {
  double d2_min = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) d2_min = std::min(d2_min, (track_a[j] - track_b[j]).squaredNorm());
  const double d_m = std::sqrt(d2_min);
  min_m_[a] = std::min(min_m_[a], d_m);
  min_m_[b] = std::min(min_m_[b], d_m);
}

std::optional<double> ClosestApproach::of(std::size_t v) const {
  return std::isfinite(min_m_[v]) ? std::optional<double>(min_m_[v]) : std::nullopt;
}

}  // namespace plume::scenarios
