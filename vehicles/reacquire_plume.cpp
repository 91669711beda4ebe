#include "vehicles/reacquire_plume.h"

#include <cmath>

#include "vehicles/angles.h"

namespace plume::vehicles {

void ReacquirePlume::lay_out(CloverleafState& s) const {
  const Eigen::Vector2d w(std::cos(s.upflow_rad), std::sin(s.upflow_rad));
  const Eigen::Vector2d n = s.side * Eigen::Vector2d(-w.y(), w.x());
  // Point at `length` from c, `from_up` from w toward n (negative: toward −n).
  const auto at = [&](double length, double from_up) {
    return Eigen::Vector2d(s.center_m + length * (std::cos(from_up) * w + std::sin(from_up) * n));
  };
  const double a = params_.leaf_axis_from_upflow_rad, d = params_.leaf_half_width_rad;
  const double L = params_.leaf_length_m, L3 = params_.down_leaf_length_m;
  const double d3 = params_.down_leaf_half_width_rad;
  const Eigen::Vector2d tips[CloverleafState::kLeaves][2] = {
      {at(L, a - d), at(L, a + d)},                   // leaf 1, side m: up-flow tip first
      {at(L, -(a - d)), at(L, -(a + d))},             // leaf 2, side −m
      {at(L3, kPi - d3), at(L3, -(kPi - d3))},        // leaf 3: out on side m, back on −m
  };
  for (int leaf = 0; leaf < CloverleafState::kLeaves; ++leaf) {
    const int k = leaf * CloverleafState::kSubgoalsPerLeaf;
    s.subgoals_m[k] = tips[leaf][0];
    s.subgoals_m[k + 1] = tips[leaf][1];
    s.subgoals_m[k + 2] = s.center_m;
  }
}

CloverleafState ReacquirePlume::start(const Lcdp& lcdp, const Eigen::Vector2d& vehicle_m,
                                      int previous_side) const {
  CloverleafState s;
  s.center_m = lcdp.p_m;
  s.leg_start_m = vehicle_m;
  s.upflow_rad = wrap_angle_rad(lcdp.flow_direction_rad + kPi);
  if (params_.alternate_sides) {
    s.side = previous_side > 0 ? -1 : 1;
  } else {
    // The side of c away from the vehicle: the first excursion crosses the
    // plume axis up-flow of c.
    const Eigen::Vector2d left(-std::sin(s.upflow_rad), std::cos(s.upflow_rad));
    s.side = (vehicle_m - lcdp.p_m).dot(left) > 0.0 ? -1 : 1;
  }
  lay_out(s);
  return s;
}

bool ReacquirePlume::reached(const Eigen::Vector2d& vehicle_m, const CloverleafState& s) const {
  const Eigen::Vector2d& goal = s.subgoals_m[s.subgoal];
  if ((goal - vehicle_m).norm() <= params_.capture_radius_m) return true;
  const Eigen::Vector2d leg = goal - s.leg_start_m;
  return leg.squaredNorm() > 0.0 && (vehicle_m - goal).dot(leg) >= 0.0;
}

void ReacquirePlume::advance(const Eigen::Vector2d& vehicle_m, CloverleafState& s) const {
  // At most one full cloverleaf of subgoals can be passed in one decision.
  for (int guard = 0; guard < CloverleafState::kSubgoals && !finished(s) && reached(vehicle_m, s);
       ++guard) {
    s.leg_start_m = s.subgoals_m[s.subgoal];
    if (++s.subgoal == CloverleafState::kSubgoals) {
      s.subgoal = 0;
      ++s.repetition;
      if (params_.alternate_sides) {
        s.side = -s.side;
        lay_out(s);
      }
    }
  }
}

Command ReacquirePlume::step(const Eigen::Vector2d& vehicle_m, CloverleafState& s) const {
  advance(vehicle_m, s);
  const Eigen::Vector2d to_goal = s.subgoals_m[s.subgoal] - vehicle_m;
  return Command{std::atan2(to_goal.y(), to_goal.x()), params_.speed_mps};  // eq. (3)
}

}  // namespace plume::vehicles
