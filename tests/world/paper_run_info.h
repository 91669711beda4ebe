#pragma once
// RunInfo of a paper-profile run (area [0,100]x[-50,50] m, dt 0.01 s, ten
// steps per period, 60 s spin-up, T_max 1000 s), for tests and fuzz harnesses
// of the sample checks.

#include <string>

#include "plume_msgs/msg/RunInfo.h"

namespace plume::world::testing {

inline plume_msgs::msg::RunInfo paper_run_info(const std::string& run_id) {
  plume_msgs::msg::RunInfo info;
  info.run_id(run_id);
  info.dt_s(0.01);
  info.steps_per_period(10);
  info.t_start_s(60.0);
  info.t_max_s(1000.0);
  info.area_x_min_m(0.0);
  info.area_x_max_m(100.0);
  info.area_y_min_m(-50.0);
  info.area_y_max_m(50.0);
  return info;
}

}  // namespace plume::world::testing
