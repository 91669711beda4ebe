#include <gtest/gtest.h>

#include <numeric>

#include "report_test_util.h"
#include "scenarios/report/figure_lcdp_statistics.h"

namespace plume::scenarios::report {
namespace {

using testing::count;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

std::vector<std::pair<std::string, Summary>> two_declarators() {
  Summary t, f;
  t.lcdps.contact_origin = {1, 2, 3, 4};           // 10 LCDPs
  t.lcdps.interval_bins = {0, 0, 1, 0, 0, 2, 5, 0, 0};
  f.lcdps.contact_origin = {1, 0, 0, 0};           // only the first contact
  return {{"siz_t", t}, {"siz_f", f}};
}

TEST(ContactLeafFigure, SharesOfEachDeclaratorsLcdpsPerOrigin) {
  const BarChartSpec spec = contact_leaf_spec(two_declarators());
  ASSERT_EQ(spec.categories.size(), 4u);
  EXPECT_EQ(spec.categories.back(), "leaf 3 (down-flow)");
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_EQ(spec.series[0].values, (std::vector<double>{10.0, 20.0, 30.0, 40.0}));
  EXPECT_NE(spec.series[0].name.find("10 LCDPs"), std::string::npos) << spec.series[0].name;
  EXPECT_DOUBLE_EQ(sum(spec.series[1].values), 100.0);
  EXPECT_EQ(count(bar_chart_svg(spec), "class=\"bar\""), 8u);
}

TEST(LcdpIntervalFigure, OneBarPerBinWithAnOpenLastBin) {
  const BarChartSpec spec = lcdp_interval_spec(two_declarators());
  ASSERT_EQ(spec.categories.size(), kLcdpIntervalBins);
  EXPECT_EQ(spec.categories.front(), "0–2");
  EXPECT_EQ(spec.categories.back(), "≥ 60");
  EXPECT_DOUBLE_EQ(spec.series[0].values[6], 62.5);  // 5 of 8 intervals in [30, 45) s
  EXPECT_DOUBLE_EQ(sum(spec.series[1].values), 0.0);  // one LCDP: no interval, no division by zero
}

}  // namespace
}  // namespace plume::scenarios::report
