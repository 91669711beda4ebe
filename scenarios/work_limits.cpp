#include "scenarios/work_limits.h"

#include <cstdio>
#include <string>

namespace plume::scenarios {

std::vector<SchemaProblem> work_limit_problems(const Scenario& s) {
  std::vector<SchemaProblem> out;
  // A run is the spin-up and at most T_max of mission (return home included), every world step of dt.
  const double steps = (s.mission.spin_up_s + s.mission.t_max_s) / s.world.dt_s;
  if (!(steps <= kMaxWorldStepsPerRun)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "expected at most %.0e world steps per run, found (spin_up_s %g + t_max_s %g) / dt_s %g = %.3g "
                  "steps; raise world.dt_s or shorten the mission",
                  kMaxWorldStepsPerRun, s.mission.spin_up_s, s.mission.t_max_s, s.world.dt_s, steps);
    out.push_back({"/world/dt_s", buf});
  }
  return out;
}

}  // namespace plume::scenarios
