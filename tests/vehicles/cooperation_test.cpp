// The cooperative declarator and the swarm queue: LCDPs and declarations the
// neighbours published (as the world relays them) change what the agent
// declares and, with declaration_ends_search, when its search ends.
#include <gtest/gtest.h>

#include "tests/vehicles/agent_driver.h"
#include "vehicles/swarm_siz_f.h"
#include "vehicles/vehicle_key.h"

namespace plume::vehicles {
namespace {

using testing::paper_mission;
using testing::quiet_sample;
using testing::run_period;

AgentParams cooperative(bool ends_search) {
  AgentParams p;
  p.cooperation.declaration_ends_search = ends_search;
  return p;
}

// SIZ_F on its own LCDPs and the cooperative SIZ_F (paper parameters) beside it.
AgentParts cooperative_declarators() {
  AgentParts parts;
  parts.declarators.push_back(std::make_unique<SizF>(SizFParams{}));
  parts.declarators.push_back(std::make_unique<SwarmSizF>(SwarmSizFParams{}));
  return parts;
}

// Seven LCDPs of a neighbour near the source (20, 0), the most up-flow (flow +x) at x = 20.
void add_neighbour_cluster(VehicleAgent& a) {
  for (std::uint32_t i = 0; i < 7; ++i) {
    a.add_swarm_lcdp({1.0 + i, Eigen::Vector2d(20.0 + 0.5 * i, 0.3 * (i % 2)), 0.0, i, 1});
  }
}

const Declaration* find(const VehicleAgent& a, std::string_view name) {
  for (const Declaration& d : a.declarations())
    if (d.declarator == name) return &d;
  return nullptr;
}

TEST(CooperativeDeclaration, SwarmSizFDeclaresFromNeighboursLcdpsBeforeTheVehicleHasAny) {
  VehicleAgent a(cooperative(false), paper_mission(), cooperative_declarators());
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  add_neighbour_cluster(a);
  EXPECT_EQ(a.swarm_lcdp_queue().size(), 7u);
  EXPECT_TRUE(a.lcdp_queue().empty());
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  const Declaration* d = find(a, "swarm_siz_f");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(20.0, 0.0));  // p1: the most up-flow of the swarm's LCDPs
  EXPECT_EQ(d->lcdps_used, 7u);                  // all within 6 m of it: more than N_min = 6
  EXPECT_EQ(find(a, "siz_f"), nullptr);          // its own queue is empty
  // The search goes on: SIZ_F, enabled, has not declared.
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
}

TEST(CooperativeDeclaration, SixNeighbourLcdpsAreNotEnough) {
  VehicleAgent a(cooperative(false), paper_mission(), cooperative_declarators());
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  for (std::uint32_t i = 0; i < 6; ++i) a.add_swarm_lcdp({1.0 + i, Eigen::Vector2d(20.0 + 0.5 * i, 0.0), 0.0, i, 1});
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  EXPECT_TRUE(a.declarations().empty());
}

// Ten seconds out, past the home radius (else "home" would be Done at once).
void leave_home(VehicleAgent& a) {
  for (int k = 0; k < 100; ++k) run_period(a, [](const Pose& p) { return quiet_sample(p); });
}

TEST(CooperativeDeclaration, ItsOwnCooperativeDeclarationEndsTheSearchWhenTheScenarioSaysSo) {
  VehicleAgent a(cooperative(true), paper_mission(), cooperative_declarators());
  leave_home(a);
  add_neighbour_cluster(a);
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  ASSERT_NE(find(a, "swarm_siz_f"), nullptr);
  EXPECT_EQ(a.mode(), Mode::kReturnHome);
}

TEST(CooperativeDeclaration, ANeighboursCooperativeDeclarationEndsTheSearchOthersDoNot) {
  VehicleAgent a(cooperative(true), paper_mission(), cooperative_declarators());
  leave_home(a);
  a.add_swarm_declaration("siz_f");  // a neighbour's own declarator: not the swarm's
  a.add_swarm_declaration("my_own_declarator");
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
  a.add_swarm_declaration("swarm_siz_f");
  run_period(a, [](const Pose& p) { return quiet_sample(p); });
  EXPECT_EQ(a.mode(), Mode::kReturnHome);
  EXPECT_TRUE(a.declarations().empty());  // it declares nothing itself

  VehicleAgent b(cooperative(false), paper_mission(), cooperative_declarators());  // the switch off: it goes on
  run_period(b, [](const Pose& p) { return quiet_sample(p); });
  b.add_swarm_declaration("swarm_siz_f");
  run_period(b, [](const Pose& p) { return quiet_sample(p); });
  EXPECT_EQ(b.mode(), Mode::kFindPlume);
}

TEST(CooperativeDeclaration, WithoutACooperativeDeclaratorNeighboursLcdpsAreIgnored) {
  AgentParams p;
  p.cooperation.declaration_ends_search = true;  // without the declarator there is nothing to end it
  VehicleAgent a(p, paper_mission());
  run_period(a, [](const Pose& q) { return quiet_sample(q); });
  add_neighbour_cluster(a);
  a.add_swarm_declaration("swarm_siz_f");
  run_period(a, [](const Pose& q) { return quiet_sample(q); });
  EXPECT_TRUE(a.swarm_lcdp_queue().empty());
  EXPECT_TRUE(a.declarations().empty());
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
}

// The vehicle's own LCDPs join the swarm queue after the neighbours' that
// came before them, indices renumbered in arrival order.
TEST(CooperativeDeclaration, OwnLcdpsJoinTheSwarmQueueInArrivalOrder) {
  VehicleAgent a(cooperative(false), paper_mission(), cooperative_declarators());
  a.add_swarm_lcdp({0.5, Eigen::Vector2d(50.0, 10.0), 0.0, 41, 0});  // the neighbour's own index 41
  bool fired = false;
  int periods = 0;
  while (a.lcdp_queue().empty() && periods++ < 200) {
    run_period(a, [&](const Pose& q) {
      Sample s = quiet_sample(q);
      if (!fired && q.t_s >= 2.0) s.detected = fired = true;
      return s;
    });
  }
  ASSERT_EQ(a.lcdp_queue().size(), 1u);
  const auto& swarm = a.swarm_lcdp_queue().by_time();
  ASSERT_EQ(swarm.size(), 2u);
  EXPECT_EQ(swarm[0].p_m, Eigen::Vector2d(50.0, 10.0));
  EXPECT_EQ(swarm[0].index, 0u);
  EXPECT_EQ(swarm[1].p_m, a.lcdp_queue().most_recent(0).p_m);
  EXPECT_EQ(swarm[1].index, 1u);
}

// min_vehicles: a zone one vehicle filled alone is not enough.
TEST(CooperativeDeclaration, AZoneFromOneVehicleIsRefusedWhenTwoAreAsked) {
  LcdpQueue q(64, false);
  const std::uint32_t auv2 = vehicle_key("auv2"), auv3 = vehicle_key("auv3");
  for (std::uint32_t i = 0; i < 7; ++i) {
    Lcdp l{1.0 + i, Eigen::Vector2d(20.0 + 0.5 * i, 0.0), 0.0, i, 1};
    l.vehicle_key = auv2;
    q.push(l);
  }
  q.set_flow_direction(0.0);
  SwarmSizFParams two;
  two.min_vehicles = 2;
  EXPECT_TRUE(SwarmSizF(SwarmSizFParams{}).evaluate(q));  // any vehicle: 7 > N_min 6
  EXPECT_FALSE(SwarmSizF(two).evaluate(q));
  // One LCDP of another vehicle inside the zone, one outside it.
  Lcdp far{9.0, Eigen::Vector2d(40.0, 0.0), 0.0, 7, 1};
  far.vehicle_key = auv3;
  q.push(far);
  q.set_flow_direction(0.0);
  EXPECT_FALSE(SwarmSizF(two).evaluate(q));
  Lcdp near{10.0, Eigen::Vector2d(22.0, 1.0), 0.0, 8, 1};  // this vehicle's own (key 0)
  q.push(near);
  q.set_flow_direction(0.0);
  const auto d = SwarmSizF(two).evaluate(q);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->p_m, Eigen::Vector2d(20.0, 0.0));
  EXPECT_EQ(d->lcdps_used, 8u);
  two.min_vehicles = 3;
  EXPECT_FALSE(SwarmSizF(two).evaluate(q));
  EXPECT_NE(auv2, auv3);
  EXPECT_NE(vehicle_key(""), 0u);
}

TEST(CooperativeDeclaration, TheSwarmDeclaratorReadsTheSwarmQueueUnderItsOwnName) {
  const SwarmSizF d(SwarmSizFParams{});
  EXPECT_EQ(d.name(), "swarm_siz_f");
  EXPECT_TRUE(d.reads_swarm_lcdps());
  EXPECT_FALSE(SizF(SizFParams{}).reads_swarm_lcdps());
}

}  // namespace
}  // namespace plume::vehicles
