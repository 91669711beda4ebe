#pragma once
// Distribution of the time cost T_D per declarator (successful declarations):
// from leaving home (the start of the mission) to the declaration, Table I's
// last column.

#include <string>
#include <vector>

#include "scenarios/report/bar_chart.h"
#include "scenarios/scoring.h"

namespace plume::scenarios::report {

BarChartSpec time_histogram_spec(const std::vector<Score>& scores, const std::vector<std::string>& declarators);

}  // namespace plume::scenarios::report
