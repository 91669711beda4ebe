#include "lawnmower.h"

#include <cmath>

#include "vehicles/angles.h"

namespace study {

using plume::vehicles::Command;

bool Lawnmower::inside(const Eigen::Vector2d& p_m, const Eigen::AlignedBox2d& area_m) const {
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(params_.boundary_margin_m);
  return (p_m.array() >= (area_m.min() + margin).array()).all() &&
         (p_m.array() <= (area_m.max() - margin).array()).all();
}

void Lawnmower::start(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) {
  // The first lane toward the wider side of the area across the flow.
  const Eigen::Vector2d left(-std::sin(upflow_rad), std::cos(upflow_rad));
  cross_sign_ = (area_m.center() - p_m).dot(left) >= 0.0 ? 1 : -1;
  along_sign_ = 1;
  stepping_ = false;
}

Command Lawnmower::step(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) {
  const Eigen::Vector2d up(std::cos(upflow_rad), std::sin(upflow_rad));
  const Eigen::Vector2d left(-up.y(), up.x());
  if (stepping_) {
    const bool lane_done = (p_m - step_start_m_).dot(up) * along_sign_ >= params_.lane_spacing_m;
    if (lane_done || !inside(p_m + params_.lookahead_m * along_sign_ * up, area_m)) {
      stepping_ = false;
      cross_sign_ = -cross_sign_;
    }
  } else if (!inside(p_m + params_.lookahead_m * cross_sign_ * left, area_m)) {
    stepping_ = true;
    step_start_m_ = p_m;
    // The end of the area along the flow: step the other way.
    if (!inside(p_m + params_.lookahead_m * along_sign_ * up, area_m)) along_sign_ = -along_sign_;
  }
  const Eigen::Vector2d d = stepping_ ? Eigen::Vector2d(along_sign_ * up) : Eigen::Vector2d(cross_sign_ * left);
  return Command{plume::vehicles::wrap_angle_rad(std::atan2(d.y(), d.x())), params_.speed_mps};
}

}  // namespace study
