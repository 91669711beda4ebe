// Where the LCDPs' episodes began and the time between LCDPs (scenarios/lcdp_statistics.h).
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/lcdp_statistics.h"

namespace plume::scenarios {
namespace {

LcdpRecord at(double t_s, std::uint8_t leaf) { return LcdpRecord{t_s, Eigen::Vector2d::Zero(), 0.0, leaf}; }

TEST(LcdpStatistics, BinsHaveClosedLowerEdges) {
  EXPECT_EQ(lcdp_interval_bin(0.0), 0u);
  EXPECT_EQ(lcdp_interval_bin(std::nextafter(2.0, 0.0)), 0u);
  EXPECT_EQ(lcdp_interval_bin(2.0), 1u);
  EXPECT_EQ(lcdp_interval_bin(29.99), 5u);
  EXPECT_EQ(lcdp_interval_bin(30.0), 6u);
  EXPECT_EQ(lcdp_interval_bin(60.0), kLcdpIntervalBins - 1);
  EXPECT_EQ(lcdp_interval_bin(1e6), kLcdpIntervalBins - 1);
}

TEST(LcdpStatistics, CountsOriginsAndIntervalsUpToTheGivenTime) {
  const std::vector<LcdpRecord> l = {at(10.0, 0), at(11.5, 1), at(40.0, 3), at(62.0, 3), at(200.0, 2)};
  const LcdpStatistics s = lcdp_statistics(l, 62.0);  // the declaration at the fourth LCDP
  EXPECT_EQ(s.contact_origin, (std::array<std::uint32_t, 4>{1, 1, 0, 2}));
  EXPECT_EQ(s.intervals(), 3u);
  EXPECT_EQ(s.interval_bins[0], 1u);  // 1.5 s
  EXPECT_EQ(s.interval_bins[5], 2u);  // 28.5 s and 22 s, both in [20, 30)
  EXPECT_EQ(s.interval_bins[6], 0u);
  EXPECT_DOUBLE_EQ(s.interval_sum_s, 1.5 + 28.5 + 22.0);
}

TEST(LcdpStatistics, AddSumsEveryCount) {
  LcdpStatistics a = lcdp_statistics({at(0.0, 0), at(5.0, 3)}, 1e9);
  const LcdpStatistics b = lcdp_statistics({at(0.0, 0), at(70.0, 1)}, 1e9);
  a.add(b);
  EXPECT_EQ(a.contact_origin, (std::array<std::uint32_t, 4>{2, 1, 0, 1}));
  EXPECT_EQ(a.interval_bins[2], 1u);
  EXPECT_EQ(a.interval_bins[kLcdpIntervalBins - 1], 1u);
  EXPECT_DOUBLE_EQ(a.interval_sum_s, 75.0);
  EXPECT_EQ(lcdp_statistics({}, 1e9).intervals(), 0u);
}

}  // namespace
}  // namespace plume::scenarios
