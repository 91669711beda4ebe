// Coordinated search, taking turns at a contested cloverleaf
// (vehicles/cloverleaf_turns.h): who claims a place, where the others wait,
// and the agent that waits, holds its station and takes its turn.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/vehicles/agent_driver.h"
#include "vehicles/cloverleaf_turns.h"
#include "vehicles/siz_f.h"
#include "vehicles/swarm_siz_f.h"

namespace plume::vehicles {
namespace {

using testing::paper_mission;
using testing::quiet_sample;
using testing::run_period;

constexpr std::uint32_t kOwnKey = 100;

Lcdp lcdp_at(double t_s, const Eigen::Vector2d& p_m, std::uint32_t key = 0) {
  return Lcdp{t_s, p_m, 0.0, 0, 1, key};  // flow +x: up-flow is -x
}

TEST(CloverleafTurns, ANeighbourRankedBeforeClaimsThePlaceWhileItIsRecentNearAndThere) {
  CooperationParams p;  // zone 20 m, claim age 120 s
  CloverleafTurns turns(p, kOwnKey);
  const Lcdp c = lcdp_at(200.0, {20.0, 0.0});
  const Eigen::Vector2d there(25.0, 5.0);
  turns.observe(lcdp_at(150.0, {28.0, 3.0}, 50));
  EXPECT_EQ(turns.claims_on(c, 200.0, &there, 1).count, 1);
  EXPECT_EQ(turns.claims_on(c, 200.0, nullptr, 0).count, 0);  // nobody is there any more
  const Eigen::Vector2d far(70.0, 0.0);
  EXPECT_EQ(turns.claims_on(c, 200.0, &far, 1).count, 0);
  EXPECT_EQ(turns.claims_on(c, 270.1, &there, 1).count, 0);  // 120.1 s old: lapsed
  EXPECT_EQ(turns.claims_on(lcdp_at(200.0, {-1.0, 0.0}), 200.0, &there, 1).count, 0);  // 29.2 m from c
  // Only the neighbour's latest LCDP claims: it moved on, 40 m away.
  turns.observe(lcdp_at(160.0, {60.0, 0.0}, 50));
  EXPECT_EQ(turns.claims_on(c, 200.0, &there, 1).count, 0);
  // A neighbour ranked after this vehicle (a larger key) never claims.
  turns.observe(lcdp_at(190.0, {21.0, 0.0}, 300));
  EXPECT_EQ(turns.claims_on(c, 200.0, &there, 1).count, 0);
  // Two ranked before: both count; the latest is the more recent LCDP.
  turns.observe(lcdp_at(180.0, {22.0, 1.0}, 50));
  turns.observe(lcdp_at(185.0, {18.0, -2.0}, 7));
  const CloverleafTurns::Claims both = turns.claims_on(c, 200.0, &there, 1);
  EXPECT_EQ(both.count, 2);
  EXPECT_EQ(both.latest.p_m, Eigen::Vector2d(18.0, -2.0));
  EXPECT_EQ(both.latest.vehicle_key, 7u);
}

TEST(CloverleafTurns, TheStationIsAcrossTheFlowOnTheVehiclesSideASecondClaimDownFlowInsideTheArea) {
  CooperationParams p;  // station 30 m
  const CloverleafTurns turns(p, kOwnKey);
  const Eigen::AlignedBox2d area(Eigen::Vector2d(0.0, -50.0), Eigen::Vector2d(100.0, 50.0));
  const Lcdp c = lcdp_at(0.0, {20.0, 0.0});
  // Flow +x, up-flow -x: its left is -y.
  EXPECT_TRUE(turns.station_m(c, {25.0, -3.0}, 1, area).isApprox(Eigen::Vector2d(20.0, -30.0)));
  EXPECT_TRUE(turns.station_m(c, {25.0, 3.0}, 1, area).isApprox(Eigen::Vector2d(20.0, 30.0)));
  EXPECT_TRUE(turns.station_m(c, {25.0, 3.0}, 2, area).isApprox(Eigen::Vector2d(50.0, 30.0)));
  // Near the area's edge the station (and its circle) stays inside.
  const Lcdp edge = lcdp_at(0.0, {20.0, 35.0});
  EXPECT_TRUE(turns.station_m(edge, {25.0, 40.0}, 1, area).isApprox(Eigen::Vector2d(20.0, 42.0)));
}

TEST(CloverleafTurns, CirclingTheStationTurnsInwardFromAfarAndAlongTheCircleOnIt) {
  const Eigen::Vector2d s(0.0, 0.0);
  // Far east of it: heading nearly west (inward), bent counter-clockwise.
  const double far = CloverleafTurns::circle({40.0, 0.0}, s, 2.0).heading_rad;
  EXPECT_LT(std::cos(far), -0.9);
  // On the circle (8 m): along the tangent, counter-clockwise (north at the east point).
  const Command on = CloverleafTurns::circle({CloverleafTurns::kOrbitRadiusM, 0.0}, s, 2.0);
  EXPECT_NEAR(on.heading_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(on.speed_mps, 2.0);
}

// An agent that meets the plume for 2 s (Find-Plume -> Maintain-Plume), then
// loses it and starts Reacquire-Plume around its LCDP c.
struct Reacquiring {
  explicit Reacquiring(const AgentParams& p, AgentParts parts = default_parts()) : agent(p, mission(), std::move(parts)) {
    for (int k = 0; k < 20; ++k) run_period(agent, [](const Pose& pose) {
        Sample s = quiet_sample(pose);
        s.detected = true;
        return s;
      });
    for (int k = 0; k < 100 && agent.mode() != Mode::kReacquirePlume; ++k) run_period(agent, quiet);
    c = agent.lcdp_queue().most_recent(0);
  }
  static MissionContext mission() {
    MissionContext m = paper_mission();
    m.vehicle_key = kOwnKey;
    return m;
  }
  static AgentParts default_parts() {
    AgentParts parts;
    parts.declarators.push_back(std::make_unique<SizF>(SizFParams{}));
    return parts;
  }
  static Sample quiet(const Pose& p) { return quiet_sample(p); }
  VehicleAgent agent;
  Lcdp c;
};

AgentParams taking_turns() {
  AgentParams p;
  p.cooperation.cloverleaf_turns = true;
  p.avoidance.enabled = false;  // the waiting, not the avoidance layer, is under test
  return p;
}

TEST(CloverleafTurnsAgent, WaitsAtItsStationWhileANeighbourRankedBeforeWorksThePlaceThenFliesAroundItsLatestLcdp) {
  Reacquiring r(taking_turns());
  ASSERT_EQ(r.agent.mode(), Mode::kReacquirePlume);
  // The neighbour's LCDP 3 m from c, a second later; the neighbour is near it.
  const Lcdp claim = lcdp_at(r.c.t_s + 1.0, r.c.p_m + Eigen::Vector2d(-3.0, 0.5), 50);
  r.agent.add_swarm_lcdp(claim);
  const Eigen::Vector2d neighbour = claim.p_m + Eigen::Vector2d(-4.0, 0.0);
  for (int k = 0; k < 600; ++k) {  // 60 s
    r.agent.set_neighbours(&neighbour, 1);
    // The plume passes its station now and then: it holds the station.
    run_period(r.agent, [k](const Pose& pose) {
      Sample s = quiet_sample(pose);
      s.detected = k % 50 == 0;
      return s;
    });
    ASSERT_TRUE(r.agent.waiting_turn()) << k;
    ASSERT_EQ(r.agent.mode(), Mode::kReacquirePlume) << k;
  }
  EXPECT_EQ(r.agent.cloverleaf().subgoal, 0);  // its cloverleaf did not move on
  EXPECT_EQ(r.agent.cloverleaf().repetition, 0);
  EXPECT_EQ(r.agent.lcdp_queue().size(), 1u);
  // At its station, 30 m across the flow: never nearer the claimed place than 15 m by now.
  const double off_m = (r.agent.pose().p_m - r.c.p_m).norm();
  EXPECT_GT(off_m, 18.0);
  EXPECT_LT(off_m, 42.0);
  EXPECT_GT(std::abs(r.agent.pose().p_m.y() - r.c.p_m.y()), 15.0);
  // The neighbour leaves: its turn. The cloverleaf is laid around the
  // neighbour's LCDP, the more recent evidence.
  r.agent.set_neighbours(nullptr, 0);
  run_period(r.agent, Reacquiring::quiet);
  EXPECT_FALSE(r.agent.waiting_turn());
  EXPECT_EQ(r.agent.cloverleaf().center_m, claim.p_m);
  for (int k = 0; k < 300; ++k) run_period(r.agent, Reacquiring::quiet);
  EXPECT_GT(r.agent.cloverleaf().subgoal, 0);
}

TEST(CloverleafTurnsAgent, WithoutTheSettingOrFromANeighbourRankedAfterItFliesItsCloverleafAtOnce) {
  for (const bool on : {false, true}) {
    AgentParams p = taking_turns();
    p.cooperation.cloverleaf_turns = on;
    Reacquiring r(p);
    const std::uint32_t key = on ? 300 : 50;  // with the setting: a neighbour ranked after it
    const Lcdp claim = lcdp_at(r.c.t_s + 1.0, r.c.p_m + Eigen::Vector2d(-3.0, 0.5), key);
    r.agent.add_swarm_lcdp(claim);
    const Eigen::Vector2d neighbour = claim.p_m + Eigen::Vector2d(-4.0, 0.0);
    for (int k = 0; k < 300; ++k) {
      r.agent.set_neighbours(&neighbour, 1);
      run_period(r.agent, Reacquiring::quiet);
      ASSERT_FALSE(r.agent.waiting_turn()) << on << " " << k;
    }
    EXPECT_GT(r.agent.cloverleaf().subgoal, 0) << on;
    EXPECT_EQ(r.agent.cloverleaf().center_m, r.c.p_m) << on;
  }
}

TEST(CloverleafTurnsAgent, AfterACooperativeDeclarationOnlyWhenTheScenarioSaysSo) {
  AgentParams p = taking_turns();
  p.cooperation.turns_after_cooperative_declaration = true;
  AgentParts parts;
  parts.declarators.push_back(std::make_unique<SizF>(SizFParams{}));
  parts.declarators.push_back(std::make_unique<SwarmSizF>(SwarmSizFParams{}));
  Reacquiring r(p, std::move(parts));
  const Lcdp claim = lcdp_at(r.c.t_s + 1.0, r.c.p_m + Eigen::Vector2d(-3.0, 0.5), 50);
  r.agent.add_swarm_lcdp(claim);
  const Eigen::Vector2d neighbour = claim.p_m + Eigen::Vector2d(-4.0, 0.0);
  r.agent.set_neighbours(&neighbour, 1);
  run_period(r.agent, Reacquiring::quiet);
  EXPECT_FALSE(r.agent.waiting_turn());  // no cooperative declaration yet: they work together
  r.agent.add_swarm_declaration("siz_f");  // not a cooperative one
  r.agent.set_neighbours(&neighbour, 1);
  run_period(r.agent, Reacquiring::quiet);
  EXPECT_FALSE(r.agent.waiting_turn());
  r.agent.add_swarm_declaration("swarm_siz_f");
  r.agent.set_neighbours(&neighbour, 1);
  run_period(r.agent, Reacquiring::quiet);
  EXPECT_TRUE(r.agent.waiting_turn());
}

TEST(CloverleafTurnsAgent, WaitsAtMostTheLongestWaitInAll) {
  AgentParams p = taking_turns();
  p.cooperation.turn_wait_max_s = 5.0;
  Reacquiring r(p);
  const Lcdp claim = lcdp_at(r.c.t_s + 1.0, r.c.p_m + Eigen::Vector2d(-3.0, 0.5), 50);
  r.agent.add_swarm_lcdp(claim);
  const Eigen::Vector2d neighbour = claim.p_m + Eigen::Vector2d(-4.0, 0.0);
  int waited = 0;
  for (int k = 0; k < 200; ++k) {
    r.agent.set_neighbours(&neighbour, 1);
    run_period(r.agent, Reacquiring::quiet);
    waited += r.agent.waiting_turn() ? 1 : 0;
  }
  EXPECT_NEAR(waited, 50, 1);  // 5 s of 0.1 s periods, then its cloverleaf
  EXPECT_FALSE(r.agent.waiting_turn());
  EXPECT_EQ(r.agent.cloverleaf().center_m, claim.p_m);
  for (int k = 0; k < 300; ++k) {  // the claim stands; it flies on
    r.agent.set_neighbours(&neighbour, 1);
    run_period(r.agent, Reacquiring::quiet);
    ASSERT_FALSE(r.agent.waiting_turn());
  }
  EXPECT_GT(r.agent.cloverleaf().subgoal, 0);
}

}  // namespace
}  // namespace plume::vehicles
