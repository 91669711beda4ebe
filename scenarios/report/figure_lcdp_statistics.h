#pragma once
// How the LCDPs came about (summary.json "lcdp_statistics", per declarator):
// the share that began as a re-contact on each cloverleaf leaf (or in
// Find-Plume), and the distribution of the time from one LCDP to the next.

#include <string>
#include <utility>
#include <vector>

#include "scenarios/report/bar_chart.h"
#include "scenarios/scoring.h"

namespace plume::scenarios::report {

BarChartSpec contact_leaf_spec(const std::vector<std::pair<std::string, Summary>>& by_declarator);
BarChartSpec lcdp_interval_spec(const std::vector<std::pair<std::string, Summary>>& by_declarator);

}  // namespace plume::scenarios::report
