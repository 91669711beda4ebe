#include "vehicles/cloverleaf_turns.h"

#include <algorithm>
#include <cmath>

#include "vehicles/angles.h"

namespace plume::vehicles {

void CloverleafTurns::observe(const Lcdp& lcdp) {
  for (int i = 0; i < count_; ++i) {
    if (latest_[i].key != lcdp.vehicle_key) continue;
    if (lcdp.t_s >= latest_[i].lcdp.t_s) latest_[i].lcdp = lcdp;
    return;
  }
  if (count_ < kCapacity) latest_[count_++] = {lcdp.vehicle_key, lcdp};
}

CloverleafTurns::Claims CloverleafTurns::claims_on(const Lcdp& c, double t_s, const Eigen::Vector2d* neighbours_m,
                                                   int neighbour_count) const {
  Claims out;
  const double zone_m = params_.turn_zone_m;
  for (int i = 0; i < count_; ++i) {
    const Latest& n = latest_[i];
    if (n.key >= own_key_) continue;  // ranked after this vehicle
    if (t_s - n.lcdp.t_s > params_.turn_claim_age_s || (n.lcdp.p_m - c.p_m).norm() > zone_m) continue;
    bool present = false;
    for (int k = 0; k < neighbour_count && !present; ++k) present = (neighbours_m[k] - n.lcdp.p_m).norm() <= zone_m;
    if (!present) continue;
    if (out.count == 0 || n.lcdp.t_s > out.latest.t_s) out.latest = n.lcdp;
    ++out.count;
  }
  return out;
}

Eigen::Vector2d CloverleafTurns::station_m(const Lcdp& c, const Eigen::Vector2d& vehicle_m, int claims,
                                           const Eigen::AlignedBox2d& area_m) const {
  const double up_rad = c.flow_direction_rad + kPi;
  const Eigen::Vector2d w(std::cos(up_rad), std::sin(up_rad));  // up-flow
  const Eigen::Vector2d left(-w.y(), w.x());
  const double side = (vehicle_m - c.p_m).dot(left) >= 0.0 ? 1.0 : -1.0;
  const double d_m = params_.turn_station_m;
  Eigen::Vector2d s = c.p_m + side * d_m * left - std::max(0, claims - 1) * d_m * w;
  // Inside the area by the orbit's radius, so the circle stays in it.
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(kOrbitRadiusM);
  const Eigen::Vector2d lo = area_m.min() + margin, hi = area_m.max() - margin;
  for (int k = 0; k < 2; ++k) s[k] = lo[k] <= hi[k] ? std::clamp(s[k], lo[k], hi[k]) : area_m.center()[k];
  return s;
}

Command CloverleafTurns::circle(const Eigen::Vector2d& vehicle_m, const Eigen::Vector2d& station_m, double speed_mps) {
  const Eigen::Vector2d e = vehicle_m - station_m;
  const double r_m = e.norm();
  if (r_m < 1e-9) return Command{0.0, speed_mps};
  const Eigen::Vector2d out = e / r_m;
  const Eigen::Vector2d tangent(-out.y(), out.x());
  const Eigen::Vector2d dir = tangent + std::clamp((kOrbitRadiusM - r_m) / kOrbitRadiusM, -3.0, 1.0) * out;
  return Command{std::atan2(dir.y(), dir.x()), speed_mps};
}

}  // namespace plume::vehicles
