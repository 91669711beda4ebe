// The cooperative SIZ_F with a confirmed zone: a zone that forms on a cluster
// down-flow of the source is not declared at once; LCDPs made while it waits
// move p1 up-flow, and the declaration is the front at confirmation time. A
// tight core about p1 confirms at once; without confirmation the rule is
// swarm_siz_f_mean_flow's.
#include <gtest/gtest.h>

#include <random>

#include "vehicles/siz_f.h"
#include "vehicles/swarm_siz_f_confirmed.h"
#include "vehicles/swarm_siz_f_mean_flow.h"
#include "vehicles/vehicle_key.h"

namespace plume::vehicles {
namespace {

// An LCDP last detected at t_s while the flow went towards +x.
void push(LcdpQueue& q, double t_s, double x_m, double y_m, const char* vehicle = "auv1") {
  Lcdp l{t_s, Eigen::Vector2d(x_m, y_m), 0.0, static_cast<std::uint32_t>(q.size()), 1};
  l.vehicle_key = vehicle_key(vehicle);
  q.push(l);
}

// Five LCDPs 3–6 m down-flow of a source at (20, 0), last detected at 100–120 s,
// spread over 2 m or more: swarm_siz_f_mean_flow (ε 7 m, N_min 4) declares (23, 0) at 120 s.
LcdpQueue down_flow_cluster() {
  LcdpQueue q(64, false);
  push(q, 100.0, 25.0, 1.5, "auv1");
  push(q, 105.0, 26.0, -1.0, "auv2");
  push(q, 110.0, 23.0, 0.0, "auv3");
  push(q, 115.0, 25.5, 2.0, "auv1");
  push(q, 120.0, 24.0, -2.0, "auv2");
  return q;
}

// A 60 s confirmation (swarm3_coop_confirmed.json confirms after 90 s: README "Swarm").
constexpr SwarmSizFConfirmedParams kSixtySeconds{7.0, 4, 60.0, 1.0, 3};

TEST(SwarmSizFConfirmed, AZoneIsDeclaredOnlyOnceItHeldOverLcdpsConfirmSOld) {
  const LcdpQueue q = down_flow_cluster();
  const auto fast = SwarmSizFMeanFlow({7.0, 4}).evaluate(q);
  ASSERT_TRUE(fast);
  EXPECT_EQ(fast->p_m, Eigen::Vector2d(23.0, 0.0));
  const SwarmSizFConfirmed confirmed(kSixtySeconds);
  EXPECT_FALSE(confirmed.evaluate_at(q, 120.0));
  EXPECT_FALSE(confirmed.evaluate_at(q, 179.9));  // the fifth LCDP is 59.9 s old
  const auto d = confirmed.evaluate_at(q, 180.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(23.0, 0.0));
  EXPECT_EQ(d->lcdps_used, 5u);
  // Without a time it stands at the newest LCDP's detection: not confirmed.
  EXPECT_FALSE(confirmed.evaluate(q));
}

TEST(SwarmSizFConfirmed, LcdpsMadeWhileTheZoneWaitsMoveTheDeclarationToTheSource) {
  LcdpQueue q = down_flow_cluster();
  push(q, 150.0, 20.8, 0.3, "auv3");  // the swarm reaches the source while the zone waits
  const SwarmSizFConfirmed confirmed(kSixtySeconds);
  EXPECT_FALSE(confirmed.evaluate_at(q, 179.0));
  // At 180 s the zone of LCDPs 60 s old (the five of the cluster) holds: the
  // declaration is the front now, 0.85 m from the source, not (23, 0).
  const auto d = confirmed.evaluate_at(q, 180.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(20.8, 0.3));
  EXPECT_EQ(d->lcdps_used, 6u);
  // The older zone must be a zone: only four LCDPs 60 s old are not one.
  LcdpQueue young(64, false);
  push(young, 100.0, 25.0, 1.5);
  push(young, 105.0, 26.0, -1.0);
  push(young, 110.0, 23.0, 0.0);
  push(young, 115.0, 25.5, 2.0);
  push(young, 170.0, 24.0, -2.0);
  EXPECT_FALSE(confirmed.evaluate_at(young, 229.9));
  EXPECT_TRUE(confirmed.evaluate_at(young, 230.0));
}

TEST(SwarmSizFConfirmed, ACoreOfLcdpsAboutTheFrontConfirmsAtOnce) {
  LcdpQueue q = down_flow_cluster();
  const SwarmSizFConfirmed confirmed(kSixtySeconds);
  push(q, 121.0, 23.4, 0.5, "auv1");  // 0.64 m from p1: two in the core
  EXPECT_FALSE(confirmed.evaluate_at(q, 121.0));
  push(q, 122.0, 23.5, -0.6, "auv3");  // 0.78 m: three
  const auto d = confirmed.evaluate_at(q, 122.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(23.0, 0.0));
  EXPECT_EQ(d->lcdps_used, 7u);
  // core_n 0: only the time confirms.
  SwarmSizFConfirmedParams time_only = kSixtySeconds;
  time_only.core_n = 0;
  EXPECT_FALSE(SwarmSizFConfirmed(time_only).evaluate_at(q, 122.0));
}

TEST(SwarmSizFConfirmed, WithNothingToConfirmItIsTheMeanFlowRule) {
  // confirm_s 0 and no core, evaluated at the newest LCDP: the declarations of
  // swarm_siz_f_mean_flow on random swarm queues, point and count.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(15.0, 30.0), y(-6.0, 6.0), flow(-0.8, 0.8);
  const SwarmSizFConfirmed confirmed({7.0, 4, 0.0, 1.0, 0});
  const SwarmSizFMeanFlow mean_flow({7.0, 4});
  int declared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    LcdpQueue q(64, false);
    const int n = 1 + trial % 30;
    for (int i = 0; i < n; ++i) {
      Lcdp l{10.0 * i, Eigen::Vector2d(x(rng), y(rng)), flow(rng), static_cast<std::uint32_t>(i), 1};
      q.push(l);
    }
    const auto a = confirmed.evaluate(q);
    const auto b = mean_flow.evaluate(q);
    ASSERT_EQ(a.has_value(), b.has_value()) << "trial " << trial;
    if (!a) continue;
    ++declared;
    EXPECT_EQ(a->p_m, b->p_m) << "trial " << trial;
    EXPECT_EQ(a->lcdps_used, b->lcdps_used) << "trial " << trial;
  }
  EXPECT_GT(declared, 50);  // the comparison saw declarations
}

}  // namespace
}  // namespace plume::vehicles
