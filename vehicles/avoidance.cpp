#include "vehicles/avoidance.h"

#include <algorithm>
#include <cmath>

#include "vehicles/angles.h"

namespace plume::vehicles {

namespace {

// z of the 2-D cross product: > 0 when b lies counter-clockwise of a.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// A threat passing at c_m weighs by how deep inside the pass distance it
// reaches, so a grazing pass does not cancel the escape from a head-on one;
// never quite zero, so a lone grazing threat still sets a direction.
constexpr double kLeastDepth = 0.05;

}  // namespace

std::optional<Command> Avoidance::step(const Eigen::Vector2d& p_m, double heading_rad,
                                       const NeighbourTrack* neighbours, int count, double upflow_rad) {
  memory_.next_period(count);
  if (!params_.enabled) return std::nullopt;
  const bool right_of_way = params_.yield_to_upflow && std::isfinite(upflow_rad);
  const Eigen::Vector2d upflow(std::cos(upflow_rad), std::sin(upflow_rad));
  // Right normal of the heading: the starboard escape.
  const Eigen::Vector2d starboard(std::sin(heading_rad), -std::cos(heading_rad));
  const double span_m = std::max(params_.engage_distance_m - params_.min_separation_m, 1e-9);
  Eigen::Vector2d escape = Eigen::Vector2d::Zero();
  bool threatened = false;
  for (int i = 0; i < std::min(count, EncounterMemory::kCapacity); ++i) {
    memory_.inherit(i, neighbours[i].match);
    const Eigen::Vector2d d = neighbours[i].p_m - p_m;
    const double d_m = d.norm();
    if (d_m >= params_.engage_distance_m) {
      memory_.forget(i);
      continue;
    }
    const double weight = params_.engage_distance_m - d_m;
    if (d_m < params_.min_separation_m) {
      threatened = true;
      escape += weight * (d_m > 0.0 ? Eigen::Vector2d(-d / d_m) : starboard);
      continue;
    }
    // Right of way: the neighbour is clearly down-flow of us and not yet close: it gives way.
    if (right_of_way && d.dot(upflow) < -kRightOfWayBandM && d_m >= params_.stand_on_distance_m) {
      memory_.forget(i);
      continue;
    }
    if (!neighbours[i].has_velocity) continue;
    const Eigen::Vector2d& w = neighbours[i].relative_velocity_mps;
    const double closing = d.dot(w);
    if (closing >= 0.0) {  // passed (or no relative motion): the encounter is over
      memory_.forget(i);
      continue;
    }
    // Closest approach: t* = −d·w/|w|², c = d + w t*.
    const double t_closest_s = -closing / w.squaredNorm();
    const Eigen::Vector2d c = d + t_closest_s * w;
    const double c_m = c.norm();
    const double turn = cross(d, w);  // the sense the line of sight turns in
    int side = memory_.side(i);
    if (side == 0) {
      if (params_.horizon_s > 0.0 && t_closest_s > params_.horizon_s) continue;  // not yet a threat
      if (c_m >= params_.pass_distance_m) continue;
      // A new encounter. Exactly head-on (d × w = 0) both turn to starboard,
      // which is one sense for both.
      side = turn > 0.0 ? 1 : turn < 0.0 ? -1 : (cross(d, starboard) < 0.0 ? 1 : -1);
      memory_.keep(i, side);
    } else if (turn * side < 0.0 && c_m >= kSideSwitchM) {
      // The prediction has left the agreed side by more than a flicker:
      // both vehicles of the pair see the same |c| and d × w, so both take
      // the predicted side in the same period.
      side = -side;
      memory_.keep(i, side);
    }
    if (c_m > 0.0 && turn * side > 0.0) {
      // c on the agreed side: widen it (−c/|c|) while it is short.
      if (c_m >= params_.pass_distance_m) continue;
      threatened = true;
      escape += std::max(kLeastDepth, 1.0 - c_m / params_.pass_distance_m) * weight * Eigen::Vector2d(-c / c_m);
      continue;
    }
    // The prediction swapped sides (or c = 0): hold the agreed one. Across
    // the line of sight, −s·perp(d̂), which turns it on in sense s whatever
    // the two vehicles' turns do to w, tilted away from the neighbour by β,
    // from 0 at the engage distance to 90° (straight away) at the minimum
    // separation.
    threatened = true;
    const Eigen::Vector2d u = d / d_m;
    const Eigen::Vector2d across = -side * Eigen::Vector2d(-u.y(), u.x());
    const double beta_rad = 0.5 * kPi * std::clamp((params_.engage_distance_m - d_m) / span_m, 0.0, 1.0);
    escape += weight * (std::cos(beta_rad) * across - std::sin(beta_rad) * u);
  }
  if (!threatened) return std::nullopt;
  // Escapes that cancel leave no direction: starboard again.
  const Eigen::Vector2d e = escape.squaredNorm() > 1e-18 ? escape : starboard;
  return Command{std::atan2(e.y(), e.x()), params_.speed_mps};
}

}  // namespace plume::vehicles
