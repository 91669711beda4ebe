#include "vehicles/lcdp_front.h"

#include <cmath>

namespace plume::vehicles {

namespace {

const Lcdp* front_along(const LcdpQueue& queue, double flow_rad, double detected_by_t_s) {
  const Eigen::Vector2d upflow(-std::cos(flow_rad), -std::sin(flow_rad));
  const Lcdp* front = nullptr;
  double front_key_m = -std::numeric_limits<double>::infinity();
  for (const Lcdp& l : queue.by_time()) {
    if (l.t_s > detected_by_t_s) continue;
    const double key_m = upflow.dot(l.p_m);
    if (key_m >= front_key_m) {  // >=: a tie goes to the later LCDP
      front_key_m = key_m;
      front = &l;
    }
  }
  return front;
}

}  // namespace

const Lcdp& mean_flow_front(const LcdpQueue& queue) {
  return *front_along(queue, queue.mean_flow_direction_rad(), std::numeric_limits<double>::infinity());
}

const Lcdp* mean_flow_front_detected_by(const LcdpQueue& queue, double detected_by_t_s) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Lcdp& l : queue.by_time()) {
    if (l.t_s <= detected_by_t_s) sum += Eigen::Vector2d(std::cos(l.flow_direction_rad), std::sin(l.flow_direction_rad));
  }
  if (sum.squaredNorm() == 0.0) return nullptr;
  return front_along(queue, std::atan2(sum.y(), sum.x()), detected_by_t_s);
}

}  // namespace plume::vehicles
