#include "scenarios/confidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace plume::scenarios {
namespace {

TEST(StudentT, QuantilesMatchPublishedTables) {
  // t_{0.975, ν} from standard tables (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.303, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 29), 2.045, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 100), 1.984, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.95997, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.015, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.228, 1e-3);
  EXPECT_THROW(student_t_quantile(1.0, 10), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.9, 0.5), std::invalid_argument);
}

TEST(Wilson, MatchesHandComputedIntervals) {
  // 980 of 1000 (the paper's success count): centre (p + z²/2n)/(1 + z²/n).
  const auto a = wilson_interval(980, 1000);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->lo, 0.969310, 1e-5);
  EXPECT_NEAR(a->hi, 0.987016, 1e-5);
  // 5 of 10: symmetric about 0.5.
  const auto b = wilson_interval(5, 10);
  EXPECT_NEAR(b->lo, 0.23659, 1e-4);
  EXPECT_NEAR(b->hi, 0.76341, 1e-4);
  // Every run a success: the upper bound is 1, the lower bound z²-shrunk (n/(n+z²)).
  const auto c = wilson_interval(100, 100);
  EXPECT_EQ(c->hi, 1.0);
  EXPECT_NEAR(c->lo, 100.0 / (100.0 + 1.959963984540054 * 1.959963984540054), 1e-12);
  const auto d = wilson_interval(0, 40);
  EXPECT_EQ(d->lo, 0.0);
  EXPECT_GT(d->hi, 0.0);
  EXPECT_FALSE(wilson_interval(0, 0));
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

TEST(MeanAccumulator, MeanAndTIntervalOfKnownSample) {
  MeanAccumulator acc;
  EXPECT_FALSE(acc.mean());
  for (double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) acc.add(x);
  EXPECT_DOUBLE_EQ(*acc.mean(), 5.0);
  // s = sqrt(32/7); half-width t_{0.975,7} · s / sqrt(8), t = 2.3646.
  const auto ci = acc.interval();
  ASSERT_TRUE(ci);
  EXPECT_NEAR(ci->hi - 5.0, 2.364624 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-5);
  EXPECT_NEAR(5.0 - ci->lo, ci->hi - 5.0, 1e-12);
  MeanAccumulator one;
  one.add(3.0);
  EXPECT_FALSE(one.interval());
}

// Coverage: across many normal samples the interval holds the true mean about
// 95 % of the time (2000 samples: the binomial s.d. of the coverage is 0.5 %).
TEST(MeanAccumulator, IntervalCoversTheTrueMeanAtItsNominalRate) {
  std::mt19937_64 rng(20080601);
  std::normal_distribution<double> normal(3.0, 2.0);
  int covered = 0;
  constexpr int kSamples = 2000;
  for (int s = 0; s < kSamples; ++s) {
    MeanAccumulator acc;
    for (int i = 0; i < 12; ++i) acc.add(normal(rng));
    const auto ci = *acc.interval();
    covered += ci.lo <= 3.0 && 3.0 <= ci.hi ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(covered) / kSamples, 0.95, 0.02);
}

}  // namespace
}  // namespace plume::scenarios

namespace plume::scenarios {
namespace {

// The ratio of sums and its delta-method interval, checked by hand on three
// clusters: y = (10, 30, 20), x = (1, 3, 1); r = 60/5 = 12; residuals
// (−2, −6, 8); Σe² = 104; x̄ = 5/3; se = sqrt(104 / 6) / (5/3) = 2.4980;
// t_{0.975, 2} = 4.3027.
TEST(RatioAccumulator, RatioOfSumsWithClusterInterval) {
  RatioAccumulator r;
  EXPECT_FALSE(r.ratio());
  r.add(10.0, 1.0);
  EXPECT_FALSE(r.interval());
  r.add(30.0, 3.0);
  r.add(20.0, 1.0);
  r.add(5.0, 0.0);  // a run without intervals carries nothing
  ASSERT_TRUE(r.ratio());
  EXPECT_DOUBLE_EQ(*r.ratio(), 12.0);
  const auto ci = r.interval();
  ASSERT_TRUE(ci);
  const double half = 4.302653 * std::sqrt(104.0 / 6.0) / (5.0 / 3.0);
  EXPECT_NEAR(ci->lo, 12.0 - half, 1e-4);
  EXPECT_NEAR(ci->hi, 12.0 + half, 1e-4);
}

}  // namespace
}  // namespace plume::scenarios
