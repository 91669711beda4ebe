#pragma once
// Work a scenario asks of one run, bounded so a typo (dt_s 1e-9) is refused
// by `plume validate` with its numbers instead of spinning for hours.

#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/schema_check.h"

namespace plume::scenarios {

inline constexpr double kMaxWorldStepsPerRun = 1e9;  // about a day of CPU for one run

// (spin_up_s + t_max_s) / dt_s world steps per run at most; each problem
// names its JSON pointer.
std::vector<SchemaProblem> work_limit_problems(const Scenario& scenario);

}  // namespace plume::scenarios
