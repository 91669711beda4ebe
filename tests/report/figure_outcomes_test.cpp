#include "scenarios/report/figure_outcomes.h"

#include <gtest/gtest.h>

#include "scenarios/report/figure_vehicles.h"

namespace plume::scenarios::report {
namespace {

Summary of(std::uint32_t runs, std::uint32_t success, std::uint32_t spurious, std::uint32_t over_time,
           std::uint32_t lost = 0) {
  Summary m;
  m.runs = runs;
  m.success = success;
  m.success_rate = static_cast<double>(success) / runs;
  m.spurious = spurious;
  m.over_time = over_time;
  m.lost = lost;
  return m;
}

TEST(OutcomesFigure, SharesOfRunsBesideThePapersTableI) {
  const BarChartSpec spec = outcomes_spec({{"siz_t", of(20, 18, 1, 1)}, {"siz_f", of(20, 20, 0, 0)}});
  EXPECT_EQ(spec.categories, (std::vector<std::string>{"success", "spurious declaration", "over time"}));
  ASSERT_EQ(spec.series.size(), 4u);  // ours and the paper's for each
  EXPECT_EQ(spec.series[0].values, (std::vector<double>{90.0, 5.0, 5.0}));
  EXPECT_FALSE(spec.series[0].outlined);
  EXPECT_TRUE(spec.series[1].outlined);
  EXPECT_EQ(spec.series[1].values, (std::vector<double>{98.0, 0.6, 1.4}));  // 980, 6, 14 of 1000
  EXPECT_EQ(spec.series[3].values, (std::vector<double>{98.4, 1.0, 0.6}));  // 984, 10, 6 of 1000
  EXPECT_EQ(spec.series[1].value_labels[0], "98.0");
  // Ours carry 95 % Wilson whiskers (18 of 20: [69.9, 97.2] %); the paper's bars do not.
  ASSERT_EQ(spec.series[0].intervals.size(), 3u);
  EXPECT_NEAR(spec.series[0].intervals[0]->lo, 69.90, 0.05);
  EXPECT_NEAR(spec.series[0].intervals[0]->hi, 97.21, 0.05);
  EXPECT_TRUE(spec.series[1].intervals.empty());
  EXPECT_NE(bar_chart_svg(spec).find("class=\"interval\""), std::string::npos);
}

TEST(OutcomesFigure, LostAppearsOnlyWhenAVehicleWasLostAndOthersHaveNoPaperRow) {
  const BarChartSpec spec = outcomes_spec({{"my_declarator", of(10, 7, 1, 1, 1)}});
  EXPECT_EQ(spec.categories.size(), 4u);
  ASSERT_EQ(spec.series.size(), 1u);
  EXPECT_EQ(spec.series[0].values[3], 10.0);
}

TEST(VehiclesFigure, OneBarPerVehicleAndDeclarator) {
  Summary a = of(10, 9, 1, 0);
  a.mean_error_m = 1.25;
  Summary b = of(10, 5, 0, 5);
  const VehicleSummaries v = {{"auv1", {{"siz_t", a}, {"siz_f", a}}}, {"auv2", {{"siz_t", b}}}};
  const BarChartSpec success = vehicles_success_spec(v);
  EXPECT_EQ(success.categories, (std::vector<std::string>{"auv1", "auv2"}));
  ASSERT_EQ(success.series.size(), 2u);
  EXPECT_EQ(success.series[0].values, (std::vector<double>{90.0, 50.0}));
  EXPECT_EQ(success.series[1].value_labels[1], "–");  // auv2 runs no SIZ_F
  const BarChartSpec error = vehicles_error_spec(v);
  EXPECT_EQ(error.series[0].value_labels, (std::vector<std::string>{"1.25", "–"}));
}

}  // namespace
}  // namespace plume::scenarios::report
