#pragma once
// "lawnmower": a study's own Find-Plume layer, replacing the built-in zig-zag.
// Legs run straight across the measured flow; when a point lookahead_m ahead
// would leave the area shrunk by boundary_margin_m, the vehicle steps
// lane_spacing_m up-flow and crosses back. At the up-flow end of the area the
// steps turn down-flow (and back again at the down-flow end). The lanes are
// parallel, so the area is covered evenly, where the zig-zag's legs cross it
// at 70 degrees from up-flow and bunch at the sides.
#include "vehicles/replaceable_behaviors.h"

namespace study {

struct LawnmowerParams {
  double speed_mps = 2.0;          // bounds [0.25, 2.0], as the built-in
  double lane_spacing_m = 10.0;    // up-flow distance between lanes
  double boundary_margin_m = 8.0;  // keep this far inside the area
  double lookahead_m = 10.0;       // boundary check ahead (about the 12 m turning diameter)
};

class Lawnmower final : public plume::vehicles::FindPlumeBehavior {
 public:
  explicit Lawnmower(const LawnmowerParams& params) : params_(params) {}
  void start(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) override;
  plume::vehicles::Command step(const Eigen::Vector2d& p_m, double upflow_rad,
                                const Eigen::AlignedBox2d& area_m) override;

 private:
  bool inside(const Eigen::Vector2d& p_m, const Eigen::AlignedBox2d& area_m) const;

  LawnmowerParams params_;
  int cross_sign_ = 1;   // +1: crossing to the left of up-flow
  int along_sign_ = 1;   // +1: lanes step up-flow
  bool stepping_ = false;
  Eigen::Vector2d step_start_m_ = Eigen::Vector2d::Zero();
};

}  // namespace study
