#pragma once
// Find-Plume: a zig-zag sweep across the measured flow, from home, until the
// first detection. Each leg heads at leg_angle_from_upflow from the up-flow
// direction (90 deg = pure cross-flow), to the left or right of it; the leg
// reverses its cross-flow side when a look-ahead point would leave the area
// (shrunk by a margin), and its up-flow/down-flow sense when flipping the side
// alone does not keep it inside (the up-flow end of the area reached).
#include <Eigen/Geometry>

#include "vehicles/angles.h"
#include "vehicles/replaceable_behaviors.h"
#include "vehicles/types.h"

namespace plume::vehicles {

struct FindPlumeParams {
  double speed_mps = 2.0;                      // bounds [0.25, 2.0]
  double leg_angle_from_upflow_rad = deg_to_rad(70.0);  // bounds [0, pi/2]
  double boundary_margin_m = 8.0;              // keep this far inside the area, bounds [0, 50]
  double lookahead_m = 10.0;                   // boundary check ahead of the vehicle, bounds [0, 100]
};

struct FindPlumeState {
  int cross_sign = 1;  // +1: legs to the left of up-flow, -1: to the right
  int along_sign = 1;  // +1: legs gain up-flow, -1: legs go down-flow
};

class FindPlume {
 public:
  explicit FindPlume(const FindPlumeParams& params) : params_(params) {}
  // Picks the initial sweep side: toward the wider part of the area across the flow.
  FindPlumeState start(const Eigen::Vector2d& p_m, double upflow_rad,
                       const Eigen::AlignedBox2d& area_m) const;
  Command step(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m,
               FindPlumeState& state) const;

 private:
  double leg_heading_rad(double upflow_rad, int cross_sign, int along_sign) const;
  FindPlumeParams params_;
};

// The built-in Find-Plume layer: this sweep behind the replaceable interface.
class ZigZagFindPlume final : public FindPlumeBehavior {
 public:
  explicit ZigZagFindPlume(const FindPlumeParams& params) : sweep_(params) {}
  void start(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) override {
    state_ = sweep_.start(p_m, upflow_rad, area_m);
  }
  Command step(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) override {
    return sweep_.step(p_m, upflow_rad, area_m, state_);
  }

 private:
  FindPlume sweep_;
  FindPlumeState state_;
};

}  // namespace plume::vehicles
