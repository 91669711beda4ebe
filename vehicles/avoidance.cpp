#include "vehicles/avoidance.h"

#include <cmath>

#include "vehicles/angles.h"

namespace plume::vehicles {

std::optional<Command> Avoidance::step(const Eigen::Vector2d& p_m, double heading_rad,
                                       const NeighbourTrack* neighbours, int count, double upflow_rad) const {
  if (!params_.enabled) return std::nullopt;
  const bool right_of_way = params_.yield_to_upflow && std::isfinite(upflow_rad);
  const Eigen::Vector2d upflow(std::cos(upflow_rad), std::sin(upflow_rad));
  // Right normal of the heading: the starboard escape.
  const Eigen::Vector2d starboard(std::sin(heading_rad), -std::cos(heading_rad));
  Eigen::Vector2d escape = Eigen::Vector2d::Zero();
  bool threatened = false;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d d = neighbours[i].p_m - p_m;
    const double d_m = d.norm();
    if (d_m >= params_.engage_distance_m) continue;
    const double weight = params_.engage_distance_m - d_m;
    if (d_m < params_.min_separation_m) {
      threatened = true;
      escape += weight * (d_m > 0.0 ? Eigen::Vector2d(-d / d_m) : starboard);
      continue;
    }
    // Right of way: the neighbour is clearly down-flow of us and not yet close: it gives way.
    if (right_of_way && d.dot(upflow) < -kRightOfWayBandM && d_m >= params_.stand_on_distance_m) continue;
    if (!neighbours[i].has_velocity) continue;
    const Eigen::Vector2d& w = neighbours[i].relative_velocity_mps;
    const double closing = d.dot(w);
    if (closing >= 0.0) continue;  // not closing (or no relative motion)
    // Closest approach: t* = −d·w/|w|², c = d + w t*.
    const double t_closest_s = -closing / w.squaredNorm();
    if (params_.horizon_s > 0.0 && t_closest_s > params_.horizon_s) continue;  // not yet a threat
    const Eigen::Vector2d c = d + t_closest_s * w;
    const double c_m = c.norm();
    if (c_m >= params_.pass_distance_m) continue;
    threatened = true;
    escape += weight * (c_m > 0.0 ? Eigen::Vector2d(-c / c_m) : starboard);
  }
  if (!threatened) return std::nullopt;
  // Escapes that cancel leave no direction: starboard again.
  const Eigen::Vector2d e = escape.squaredNorm() > 1e-18 ? escape : starboard;
  return Command{std::atan2(e.y(), e.x()), params_.speed_mps};
}

}  // namespace plume::vehicles
