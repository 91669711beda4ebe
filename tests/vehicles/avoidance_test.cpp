// The avoidance layer: the steering law on its own, and agents fed their
// neighbours by the lock-step protocol (others' last pose of the previous
// period, in id order) keeping the minimum separation — while a swarm with no
// neighbours given flies exactly as single vehicles do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "tests/vehicles/agent_driver.h"
#include "tests/vehicles/swarm_driver.h"
#include "tests/vehicles/synthetic_plume.h"
#include "vehicles/angles.h"
#include "vehicles/avoidance.h"

namespace plume::vehicles {
namespace {

using testing::kDt;
using testing::kStepsPerPeriod;
using testing::Swarm;
using testing::fly_swarm;
using testing::SwarmTrace;

NeighbourTrack track(Eigen::Vector2d p_m, Eigen::Vector2d w_mps) { return NeighbourTrack{p_m, w_mps, true}; }
NeighbourTrack parked(Eigen::Vector2d p_m) { return NeighbourTrack{p_m, Eigen::Vector2d::Zero(), false}; }

TEST(Avoidance, StaysQuietWithoutAThreat) {
  Avoidance a(AvoidanceParams{});  // min 5 m, pass 10 m, engage 20 m
  const Eigen::Vector2d o = Eigen::Vector2d::Zero();
  const NeighbourTrack quiet[] = {
      track({20.0, 0.0}, {-4.0, 0.0}),   // head-on, but at the engage distance (not inside)
      track({15.0, 10.0}, {-4.0, 0.0}),  // closing, passes exactly at pass_distance_m
      track({8.0, 0.0}, {4.0, 0.0}),     // close ahead, opening
      parked({8.0, 0.0}),                // close, velocity unknown, not inside min_separation_m
  };
  for (const NeighbourTrack& q : quiet) EXPECT_FALSE(a.step(o, 0.0, &q, 1)) << q.p_m.transpose();
  EXPECT_FALSE(a.step(o, 0.0, nullptr, 0));
  AvoidanceParams off;
  off.enabled = false;
  const NeighbourTrack on_top = parked({1.0, 0.0});
  EXPECT_FALSE(Avoidance(off).step(o, 0.0, &on_top, 1));
}

// Coordination: a threat whose closest approach lies beyond the horizon waits.
TEST(Avoidance, AHorizonIgnoresAClosestApproachFartherAhead) {
  AvoidanceParams p;
  const NeighbourTrack head_on = track({18.0, 1.0}, {-4.0, 0.0});  // closest approach in 4.5 s
  EXPECT_TRUE(Avoidance(p).step(Eigen::Vector2d::Zero(), 0.0, &head_on, 1));
  p.horizon_s = 4.0;
  EXPECT_FALSE(Avoidance(p).step(Eigen::Vector2d::Zero(), 0.0, &head_on, 1));
  p.horizon_s = 5.0;
  EXPECT_TRUE(Avoidance(p).step(Eigen::Vector2d::Zero(), 0.0, &head_on, 1));
}

// Coordination: of a pair along the flow only the down-flow vehicle gives way,
// until they are nearer than the stand-on distance.
TEST(Avoidance, RightOfWayUpFlowOnlyTheDownFlowVehicleGivesWay) {
  AvoidanceParams p;
  p.yield_to_upflow = true;
  Avoidance a(p);
  const double upflow = kPi;  // flow +x: up-flow is -x
  // We are up-flow (at 0); the neighbour 12 m down-flow closes on us.
  const NeighbourTrack behind = track({12.0, 1.0}, {-3.0, 0.0});
  EXPECT_FALSE(a.step(Eigen::Vector2d::Zero(), kPi, &behind, 1, upflow));
  // Seen from the neighbour: we are up-flow of it, closing: it gives way.
  const NeighbourTrack ahead = track({-12.0, -1.0}, {3.0, 0.0});
  EXPECT_TRUE(a.step(Eigen::Vector2d::Zero(), kPi, &ahead, 1, upflow));
  // Nearer than the stand-on distance (8 m): both avoid.
  const NeighbourTrack near_behind = track({7.0, 1.0}, {-3.0, 0.0});
  EXPECT_TRUE(a.step(Eigen::Vector2d::Zero(), kPi, &near_behind, 1, upflow));
  // Side by side (within the 2 m band along the flow): both avoid.
  const NeighbourTrack beside = track({1.0, 12.0}, {0.0, -3.0});
  EXPECT_TRUE(a.step(Eigen::Vector2d::Zero(), kPi, &beside, 1, upflow));
  // Without a flow estimate there is no right of way.
  EXPECT_TRUE(a.step(Eigen::Vector2d::Zero(), kPi, &behind, 1));
}

TEST(Avoidance, InsideTheMinimumSeparationHeadsStraightAway) {
  Avoidance a(AvoidanceParams{});
  const NeighbourTrack q = parked({3.0, 4.0});
  const NeighbourTrack inside = parked({2.9, 3.9});
  EXPECT_FALSE(a.step(Eigen::Vector2d::Zero(), 0.0, &q, 1));  // exactly 5 m: not inside
  const auto c = a.step(Eigen::Vector2d::Zero(), 0.0, &inside, 1);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->heading_rad, std::atan2(-3.9, -2.9), 1e-12);
  EXPECT_DOUBLE_EQ(c->speed_mps, 2.0);
}

TEST(Avoidance, WidensThePassOnTheSideTheNeighbourPasses) {
  Avoidance a(AvoidanceParams{});
  // Closing along −x, passing 2 m to the left (c = (0, 2)): go right, e = (0, −1).
  const NeighbourTrack left = track({15.0, 2.0}, {-4.0, 0.0});
  EXPECT_NEAR(a.step(Eigen::Vector2d::Zero(), 0.0, &left, 1)->heading_rad, -0.5 * kPi, 1e-12);
  // Crossing from the right: at (6, −8) moving +y it passes ahead at c = (6, 0): go −x.
  const NeighbourTrack crossing = track({6.0, -8.0}, {0.0, 4.0});
  EXPECT_NEAR(std::abs(a.step(Eigen::Vector2d::Zero(), 0.0, &crossing, 1)->heading_rad), kPi, 1e-12);
}

TEST(Avoidance, ExactlyHeadOnBothTurnToStarboard) {
  // c = 0: each turns across the line of sight to starboard, tilted away by
  // β = 90° · (20 − 15) / (20 − 5) = 30°: exactly opposite escapes.
  Avoidance a(AvoidanceParams{}), b(AvoidanceParams{});
  const NeighbourTrack b_seen_by_a = track({15.0, 0.0}, {-4.0, 0.0});
  const NeighbourTrack a_seen_by_b = track({-15.0, 0.0}, {4.0, 0.0});
  EXPECT_NEAR(a.step(Eigen::Vector2d::Zero(), 0.0, &b_seen_by_a, 1)->heading_rad, deg_to_rad(-120.0), 1e-12);
  EXPECT_NEAR(b.step(Eigen::Vector2d::Zero(), kPi, &a_seen_by_b, 1)->heading_rad, deg_to_rad(60.0), 1e-12);
}

TEST(Avoidance, APairWithOppositeEstimatesTurnsApart) {
  // A mirror-image pair (both drifting north while closing): each widens the
  // same pass, so their escapes are exact opposites.
  Avoidance a(AvoidanceParams{});
  const Eigen::Vector2d pa(0.0, 0.0), pb(14.0, 3.0), w(-3.9, -0.7);
  const NeighbourTrack b_seen_by_a = track(pb - pa, w), a_seen_by_b = track(pa - pb, -w);
  const double ha = a.step(Eigen::Vector2d::Zero(), deg_to_rad(10.0), &b_seen_by_a, 1)->heading_rad;
  const double hb = a.step(Eigen::Vector2d::Zero(), deg_to_rad(170.0), &a_seen_by_b, 1)->heading_rad;
  EXPECT_NEAR(std::abs(wrap_angle_rad(ha - hb)), kPi, 1e-12);
}

TEST(Avoidance, TheCloserThreatWeighsMore) {
  Avoidance a(AvoidanceParams{});  // weights engage − d: 17 and 15.1
  const NeighbourTrack q[] = {parked({3.0, 0.0}), parked({0.0, -4.9})};
  EXPECT_NEAR(a.step(Eigen::Vector2d::Zero(), 0.0, q, 2)->heading_rad,
              std::atan2(15.1, -17.0), 1e-12);
}

TEST(VehicleAgent, NeighbourCountsAboveTheMaximumAreTruncated) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(50, 0);
  VehicleAgent a(AgentParams{}, m);
  // 32 far neighbours, then a close one past the maximum: it is cut off.
  std::vector<Eigen::Vector2d> q(VehicleAgent::kMaxNeighbours, Eigen::Vector2d(0, 40));
  q.emplace_back(52, 0);
  a.set_neighbours(q.data(), static_cast<int>(q.size()));
  testing::run_period(a, [](const Pose& p) { return testing::quiet_sample(p); });
  EXPECT_FALSE(a.avoiding());
  a.set_neighbours(&q.back(), 1);
  testing::run_period(a, [](const Pose& p) { return testing::quiet_sample(p); });
  EXPECT_TRUE(a.avoiding());
  testing::run_period(a, [](const Pose& p) { return testing::quiet_sample(p); });
  EXPECT_FALSE(a.avoiding());  // neighbours count for one period only
}

// Cross-flow sweep legs (90 deg from up-flow): each agent flies straight across
// the flow it is given, toward the wider side of the area, from the start.
AgentParams straight_sweep(bool avoid) {
  AgentParams p;
  p.find_plume.leg_angle_from_upflow_rad = 0.5 * kPi;
  p.avoidance.enabled = avoid;
  return p;
}

MissionContext from(double x_m, double y_m) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(x_m, y_m);
  return m;
}

// Flow north for agents 0 and 1 (legs east/west along y = 0), east for agent 2
// (legs north along x = 50): all three reach (50, 0) at the same moment.
Sample converging_flow(std::size_t i, const Pose& p) {
  return testing::quiet_sample(p, i == 2 ? Eigen::Vector2d(2.0, 0.0) : Eigen::Vector2d(0.0, 2.0));
}

Swarm head_on_pair(bool avoid) {
  Swarm v;
  v.emplace_back(straight_sweep(avoid), from(20, 0));
  v.emplace_back(straight_sweep(avoid), from(80, 0));
  return v;
}

TEST(SwarmAvoidance, HeadOnPairKeepsTheMinimumSeparation) {
  auto blind = head_on_pair(false);
  EXPECT_LT(fly_swarm(blind, converging_flow, 300).min_separation_m, 0.5);  // they would collide
  auto pair = head_on_pair(true);
  const SwarmTrace t = fly_swarm(pair, converging_flow, 300);
  EXPECT_GE(t.min_separation_m, AvoidanceParams{}.min_separation_m);
  EXPECT_GT(t.avoiding_periods, 0);
}

TEST(SwarmAvoidance, ThreeConvergingAgentsKeepTheMinimumSeparation) {
  for (bool avoid : {false, true}) {
    Swarm v;
    v.emplace_back(straight_sweep(avoid), from(20, 0));
    v.emplace_back(straight_sweep(avoid), from(80, 0));
    v.emplace_back(straight_sweep(avoid), from(50, -30));
    const SwarmTrace t = fly_swarm(v, converging_flow, 600);
    if (avoid) {
      EXPECT_GE(t.min_separation_m, AvoidanceParams{}.min_separation_m);
    } else {
      EXPECT_LT(t.min_separation_m, 1.0);
    }
  }
}

// Agents that head straight for the centre of a large area (their cross-flow
// sweep legs point there), from random bearings and distances, so they meet
// there at random angles and times: 300 encounters of two and three.
TEST(SwarmAvoidance, RandomEncountersKeepTheMinimumSeparation) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> bearing(-kPi, kPi), late(0.0, 6.0);
  double worst_m = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = trial < 200 ? 2 : 3;
    std::vector<Eigen::Vector2d> homes, flows;
    while (homes.size() < n) {  // homes at least the engage distance apart
      const double phi = bearing(rng), r_m = 40.0 + late(rng);
      const Eigen::Vector2d h = r_m * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      bool apart = true;
      for (const Eigen::Vector2d& o : homes) apart = apart && (o - h).norm() >= AvoidanceParams{}.engage_distance_m;
      if (!apart) continue;
      homes.push_back(h);
      flows.push_back(2.0 * Eigen::Vector2d(-std::sin(phi), std::cos(phi)));  // across the line to the centre
    }
    Swarm v;
    for (const Eigen::Vector2d& h : homes) {
      MissionContext m;
      m.area_m = Eigen::AlignedBox2d(Eigen::Vector2d(-1000, -1000), Eigen::Vector2d(1000, 1000));
      m.home_m = h;
      v.emplace_back(straight_sweep(true), m);
    }
    const SwarmTrace t = fly_swarm(
        v, [&flows](std::size_t i, const Pose& p) { return testing::quiet_sample(p, flows[i]); }, 500);
    worst_m = std::min(worst_m, t.min_separation_m);
  }
  EXPECT_GE(worst_m, AvoidanceParams{}.min_separation_m);
  std::printf("worst separation over 300 encounters: %.2f m\n", worst_m);
}

TEST(SwarmAvoidance, AvoidanceOnlyOverridesTheHeadingForThePeriod) {
  // Two agents on the wedge plume from homes either side of it: both still
  // find, trace and declare near the source (detections and LCDPs count while
  // avoiding), and stay apart.
  Swarm v;
  v.emplace_back(AgentParams{}, from(80, -30));
  v.emplace_back(AgentParams{}, from(80, 30));
  testing::SyntheticPlume plume;
  const SwarmTrace t = fly_swarm(v, [&plume](std::size_t, const Pose& p) { return plume.sample(p); }, 10000);
  EXPECT_GE(t.min_separation_m, AvoidanceParams{}.min_separation_m);
  EXPECT_GT(t.avoiding_periods, 0);
  for (const VehicleAgent& a : v) {
    EXPECT_EQ(a.mode(), Mode::kDone);
    ASSERT_EQ(a.declarations().size(), 2u);
    for (const Declaration& d : a.declarations()) EXPECT_LT((d.p_m - plume.source_m).norm(), 5.0) << d.declarator;
  }
}

bool same_poses(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].t_s != b[i].t_s || a[i].p_m != b[i].p_m || a[i].heading_rad != b[i].heading_rad) return false;
  }
  return true;
}

TEST(SwarmAvoidance, NoNeighboursGivenChangesNothing) {
  // Without neighbours (never set, set empty, all beyond the engage distance,
  // or avoidance disabled) every command and pose is bit-identical.
  testing::SyntheticPlume plume_a, plume_b;
  auto solo = [](bool avoid) {
    Swarm v;
    v.emplace_back(straight_sweep(avoid), from(80, -30));
    return v;
  };
  auto a = solo(true), b = solo(true);
  const SwarmTrace never = fly_swarm(a, [&](std::size_t, const Pose& p) { return plume_a.sample(p); }, 3000, false);
  const SwarmTrace empty = fly_swarm(b, [&](std::size_t, const Pose& p) { return plume_b.sample(p); }, 3000, true);
  EXPECT_TRUE(same_poses(never.poses[0], empty.poses[0]));
  EXPECT_EQ(empty.avoiding_periods, 0);

  // A neighbour parked far away, and one parked on the track with avoidance off.
  for (const auto& [avoid, parked] : {std::pair{true, Eigen::Vector2d(0, 45)}, std::pair{false, Eigen::Vector2d(60, -30)}}) {
    testing::SyntheticPlume plume_ref, plume_c;
    VehicleAgent ref(straight_sweep(avoid), from(80, -30)), c(straight_sweep(avoid), from(80, -30));
    bool all_equal = true;
    for (int k = 0; k < 3000 && !ref.mission_complete(); ++k) {
      c.set_neighbours(&parked, 1);
      const auto pr = testing::run_period(ref, [&](const Pose& p) { return plume_ref.sample(p); });
      const auto pc = testing::run_period(c, [&](const Pose& p) { return plume_c.sample(p); });
      all_equal = all_equal && ref.last_command().heading_rad == c.last_command().heading_rad &&
                  ref.last_command().speed_mps == c.last_command().speed_mps && pr[9].p_m == pc[9].p_m;
      EXPECT_FALSE(c.avoiding());
    }
    EXPECT_TRUE(all_equal) << "avoid=" << avoid;
    EXPECT_EQ(ref.declarations().size(), c.declarations().size());
  }
}

}  // namespace
}  // namespace plume::vehicles
