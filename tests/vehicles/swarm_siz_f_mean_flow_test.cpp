// The cooperative SIZ_F ordered by the LCDPs' mean flow against the one
// ordered by the flow measured now: a meander swing of the flow at the
// evaluating vehicle makes the old rule declare on a cluster down-flow and to
// the side of the source; the mean flow of the LCDPs does not.
#include <gtest/gtest.h>

#include <cmath>

#include "vehicles/siz_f.h"
#include "vehicles/swarm_siz_f.h"
#include "vehicles/swarm_siz_f_mean_flow.h"
#include "vehicles/vehicle_key.h"

namespace plume::vehicles {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// LCDPs all recorded while the flow went towards +x (θ = 0), from two vehicles.
void push(LcdpQueue& q, double x_m, double y_m, const char* vehicle) {
  Lcdp l{static_cast<double>(q.size()), Eigen::Vector2d(x_m, y_m), 0.0, static_cast<std::uint32_t>(q.size()), 1};
  l.vehicle_key = vehicle_key(vehicle);
  q.push(l);
}

// Four LCDPs at the source (20, 0) and five on a cluster 5–9 m down-flow and
// 4–7 m to the side, where the plume bent while the swarm traced it.
LcdpQueue source_and_bend() {
  LcdpQueue q(64, false);
  for (const auto& [x, y] : {std::pair{20.0, 0.0}, {20.6, 0.4}, {21.2, -0.3}, {21.8, 0.2}}) push(q, x, y, "auv1");
  for (const auto& [x, y] : {std::pair{24.8, -6.0}, {26.5, -5.0}, {27.5, -7.0}, {26.0, -4.2}, {28.5, -6.0}})
    push(q, x, y, "auv2");
  return q;
}

SizFParams paper_tuned() { return {true, 6.0, 4}; }  // ε_F 6 m, N_min 4 (swarm3_coop.json)

TEST(SwarmSizFMeanFlow, AFlowSwungBy40DegreesAtTheVehicleMakesTheOldRuleDeclareDownFlowNotThisOne) {
  LcdpQueue q = source_and_bend();
  q.set_flow_direction(40.0 * kDeg);  // what the evaluating vehicle measures now
  SwarmSizFParams old_rule;
  old_rule.n_min = 4;
  // Under the swung flow the bend's first LCDP is the most up-flow (key −15.14 m
  // against the source's −15.32 m) and holds five LCDPs within 6 m of it.
  const auto old_point = SwarmSizF(old_rule).evaluate(q);
  ASSERT_TRUE(old_point);
  EXPECT_EQ(old_point->p_m, Eigen::Vector2d(24.8, -6.0));
  EXPECT_GT((old_point->p_m - Eigen::Vector2d(20.0, 0.0)).norm(), 7.0);
  // Along the LCDPs' mean flow (θ̄ = 0) p1 is the source's LCDP, with four in its zone: not yet.
  const SwarmSizFMeanFlow mean_flow({6.0, 4});
  EXPECT_FALSE(mean_flow.evaluate(q));
  // A fifth LCDP at the source: declared there.
  push(q, 20.3, -0.2, "auv2");
  q.set_flow_direction(40.0 * kDeg);
  const auto d = mean_flow.evaluate(q);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(20.0, 0.0));
  EXPECT_EQ(d->lcdps_used, 5u);
  EXPECT_EQ(d->lcdps_used, lcdps_within(q, d->p_m, 6.0));
}

TEST(SwarmSizFMeanFlow, UnderTheFlowOfItsLcdpsItIsSizFOverTheSwarmQueue) {
  LcdpQueue q = source_and_bend();
  push(q, 20.3, -0.2, "auv2");
  q.set_flow_direction(0.0);  // measured now = the LCDPs' mean
  const auto a = SwarmSizFMeanFlow({6.0, 4}).evaluate(q);
  const auto b = SizF(paper_tuned()).evaluate(q);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->p_m, b->p_m);
  EXPECT_EQ(a->lcdps_used, b->lcdps_used);
  EXPECT_FALSE(SwarmSizFMeanFlow({6.0, 5}).evaluate(q));  // 5 is not more than N_min 5
}

TEST(SwarmSizFMeanFlow, TheMeanFlowIsCircularAndWeighsEveryLcdpOnce) {
  LcdpQueue q(8, false);
  q.set_flow_direction(0.5);
  EXPECT_EQ(q.mean_flow_direction_rad(), 0.5);  // empty: the flow measured now
  q.push({0.0, Eigen::Vector2d(0, 0), 179.0 * kDeg, 0, 0});
  q.push({1.0, Eigen::Vector2d(1, 0), -179.0 * kDeg, 1, 0});
  // ±179° average to 180°, not to the 0° an arithmetic mean gives.
  EXPECT_NEAR(std::abs(q.mean_flow_direction_rad()), 180.0 * kDeg, 1e-12);
  q.push({2.0, Eigen::Vector2d(2, 0), 90.0 * kDeg, 2, 0});
  const double c = std::cos(179.0 * kDeg) * 2.0, s = 1.0;
  EXPECT_NEAR(q.mean_flow_direction_rad(), std::atan2(s, c), 1e-12);
  q.clear();
  EXPECT_EQ(q.mean_flow_direction_rad(), 0.5);  // the sum goes with the LCDPs
}

TEST(SwarmSizFMeanFlow, ItReadsTheSwarmQueueUnderItsOwnName) {
  const SwarmSizFMeanFlow d({6.0, 6});
  EXPECT_EQ(d.name(), "swarm_siz_f_mean_flow");
  EXPECT_TRUE(d.reads_swarm_lcdps());
  EXPECT_FALSE(d.evaluate(LcdpQueue(4, false)));
}

}  // namespace
}  // namespace plume::vehicles
