// The cloverleaf of Fig. 2b flown by the REMUS model: leaves 1 and 2 stay
// up-flow of the LCDP, leaf 3 runs down-flow, the sides alternate (or the
// first goes away from the vehicle), and a re-contact records its leaf.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/vehicles/agent_driver.h"
#include "vehicles/angles.h"
#include "vehicles/reacquire_plume.h"

namespace plume::vehicles {
namespace {

using testing::quiet_sample;
using testing::run_period;

// One detection, at the first pose at or after t_first_s; quiet water otherwise.
struct ScriptedPlume {
  double t_first_s;              // the single Find-Plume contact
  bool first_done = false;
  Pose first_at{};
  Sample operator()(const Pose& p) {
    Sample s = quiet_sample(p);
    if (!first_done && p.t_s >= t_first_s - 1e-9) {
      first_done = true;
      first_at = p;
      s.detected = true;
    }
    return s;
  }
};

MissionContext open_water() {
  MissionContext m;
  m.home_m = Eigen::Vector2d(60, 0);
  return m;
}

// Flies one contact, then the whole Reacquire-Plume (no further detection);
// per leaf, the extremes of the vehicle's position relative to the LCDP in
// the flow frame (flow +x: up-flow is −x, left is +y).
struct LeafExtent {
  double min_up_m = 1e9, max_down_m = -1e9, max_left_m = -1e9, max_right_m = -1e9;
};
struct Flight {
  std::array<LeafExtent, 3> leaf;   // over every repetition
  std::vector<int> first_leaf_side;  // sign of the first cross-flow excursion of each cloverleaf
  Eigen::Vector2d center_m;
  double duration_s = 0.0;
};

Flight fly_cloverleafs(const AgentParams& params) {
  VehicleAgent a(params, open_water());
  ScriptedPlume world{8.0};
  while (a.mode() != Mode::kReacquirePlume) run_period(a, std::ref(world));
  Flight f;
  f.center_m = a.cloverleaf().center_m;
  const double t0 = a.time_s();
  int last_rep = -1;
  while (a.mode() == Mode::kReacquirePlume) {
    const CloverleafState s = a.cloverleaf();
    const int leaf = s.leaf() - 1;
    const auto poses = run_period(a, std::ref(world));
    if (s.repetition != last_rep) {
      f.first_leaf_side.push_back(s.side);
      last_rep = s.repetition;
    }
    // The first leg starts wherever Track-Out left the vehicle: skip it.
    if (s.repetition == 0 && s.subgoal == 0) continue;
    for (const Pose& p : poses) {
      const Eigen::Vector2d d = p.p_m - f.center_m;
      LeafExtent& e = f.leaf[leaf];
      e.min_up_m = std::min(e.min_up_m, -d.x());
      e.max_down_m = std::max(e.max_down_m, d.x());
      e.max_left_m = std::max(e.max_left_m, d.y());
      e.max_right_m = std::max(e.max_right_m, -d.y());
    }
  }
  f.duration_s = a.time_s() - t0;
  return f;
}

TEST(Cloverleaf, LeavesOneAndTwoStayUpflowOfTheLcdpLeafThreeRunsDownflow) {
  const AgentParams params;
  const Flight f = fly_cloverleafs(params);
  const ReacquirePlumeParams& r = params.reacquire_plume;
  for (int leaf = 0; leaf < 2; ++leaf) {
    // Up-flow of the centre all along leaves 1 and 2, but where they pass
    // through c: leaf 3's return along the centreline hands over to leaf 1
    // within capture_radius_m (2 m) of c.
    EXPECT_GT(f.leaf[leaf].min_up_m, -1.5) << "leaf " << leaf + 1;
    // A cross-flow excursion to one side.
    EXPECT_GT(std::max(f.leaf[leaf].max_left_m, f.leaf[leaf].max_right_m), 0.6 * r.leaf_length_m) << leaf + 1;
  }
  EXPECT_GT(f.leaf[2].max_down_m, 0.8 * r.down_leaf_length_m);
  // Leaf 3 straddles the centreline but stays near it.
  EXPECT_LT(std::max(f.leaf[2].max_left_m, f.leaf[2].max_right_m), r.down_leaf_length_m);
  EXPECT_EQ(static_cast<int>(f.first_leaf_side.size()), r.repetitions);
  // About 85 s per cloverleaf at 2 m/s (vehicles/README.md).
  EXPECT_NEAR(f.duration_s, 85.0 * r.repetitions, 10.0 * r.repetitions);
}

TEST(Cloverleaf, AlternatingSidesFlipLeafOneEveryCloverleaf) {
  AgentParams params;
  params.reacquire_plume.alternate_sides = true;
  params.reacquire_plume.repetitions = 4;
  const Flight f = fly_cloverleafs(params);
  ASSERT_EQ(f.first_leaf_side.size(), 4u);
  for (std::size_t k = 1; k < f.first_leaf_side.size(); ++k) {
    EXPECT_EQ(f.first_leaf_side[k], -f.first_leaf_side[k - 1]) << k;
  }
  // Both sides get the same leaves over a pair of cloverleafs.
  for (int leaf = 0; leaf < 2; ++leaf) {
    EXPECT_NEAR(f.leaf[leaf].max_left_m, f.leaf[leaf].max_right_m, 2.0) << leaf + 1;
  }
}

TEST(Cloverleaf, StartAlternatesFromThePreviousSide) {
  ReacquirePlumeParams p;
  p.alternate_sides = true;
  const ReacquirePlume r(p);
  const Lcdp l{0.0, Eigen::Vector2d(40, 0), 0.0, 0, 0};
  EXPECT_EQ(r.start(l, Eigen::Vector2d(45, 3), 0).side, 1);
  EXPECT_EQ(r.start(l, Eigen::Vector2d(45, 3), 1).side, -1);
  EXPECT_EQ(r.start(l, Eigen::Vector2d(45, 3), -1).side, 1);
}

TEST(Cloverleaf, AwayRuleFliesFirstTheSideAwayFromTheVehicle) {
  ReacquirePlumeParams p;
  p.alternate_sides = false;
  const ReacquirePlume r(p);
  const Lcdp l{0.0, Eigen::Vector2d(40, 0), 0.0, 0, 0};  // flow +x: left of up-flow is −y
  for (const int previous : {-1, 0, 1}) {
    const CloverleafState left = r.start(l, Eigen::Vector2d(35, -4), previous);   // vehicle left of up-flow
    const CloverleafState right = r.start(l, Eigen::Vector2d(35, 4), previous);   // vehicle right of up-flow
    EXPECT_GT((left.subgoals_m[1] - l.p_m).y(), 5.0);   // leaf 1 reaches out to +y, away from it
    EXPECT_LT((right.subgoals_m[1] - l.p_m).y(), -5.0);
  }
}

TEST(Cloverleaf, LayoutFollowsTheFlowAtTheLcdp) {
  const ReacquirePlumeParams p;
  const ReacquirePlume r(p);
  const double flow = deg_to_rad(35.0);
  const Lcdp l{0.0, Eigen::Vector2d(10, -5), flow, 0, 0};
  const CloverleafState s = r.start(l, l.p_m, 0);
  const Eigen::Vector2d up(-std::cos(flow), -std::sin(flow)), left(-up.y(), up.x());
  const double a = p.leaf_axis_from_upflow_rad, d = p.leaf_half_width_rad, d3 = p.down_leaf_half_width_rad;
  auto rel = [&](int k) {
    const Eigen::Vector2d v = s.subgoals_m[k] - l.p_m;
    return Eigen::Vector2d(v.dot(up), v.dot(left));
  };
  EXPECT_EQ(s.side, 1);
  // Leaf 1: the tip nearer up-flow first, both at L; leaf 2 its mirror image.
  EXPECT_NEAR(rel(0).x(), p.leaf_length_m * std::cos(a - d), 1e-9);
  EXPECT_NEAR(rel(0).y(), p.leaf_length_m * std::sin(a - d), 1e-9);
  EXPECT_NEAR(rel(1).x(), p.leaf_length_m * std::cos(a + d), 1e-9);
  EXPECT_NEAR(rel(1).y(), p.leaf_length_m * std::sin(a + d), 1e-9);
  EXPECT_NEAR(rel(3).y(), -rel(0).y(), 1e-9);
  EXPECT_NEAR(rel(4).y(), -rel(1).y(), 1e-9);
  // Leaf 3 down-flow: out on side m, back on −m.
  EXPECT_NEAR(rel(6).x(), -p.down_leaf_length_m * std::cos(d3), 1e-9);
  EXPECT_NEAR(rel(6).y(), p.down_leaf_length_m * std::sin(d3), 1e-9);
  EXPECT_NEAR(rel(7).y(), -rel(6).y(), 1e-9);
  for (int leaf = 0; leaf < 3; ++leaf) EXPECT_EQ(s.subgoals_m[3 * leaf + 2], l.p_m);
}

// Detects once in Find-Plume, then once more when the vehicle is on `leaf`.
struct ContactOnLeaf {
  const VehicleAgent* agent;
  int leaf;
  double t_first_s = 8.0;
  bool first = false, second = false;
  Sample operator()(const Pose& p) {
    Sample s = quiet_sample(p);
    if (!first && p.t_s >= t_first_s) {
      first = s.detected = true;
    } else if (first && !second && agent->mode() == Mode::kReacquirePlume &&
               agent->cloverleaf().leaf() == leaf && agent->cloverleaf().subgoal % 3 == 1) {
      second = s.detected = true;
    }
    return s;
  }
};

TEST(Cloverleaf, ARecontactRecordsItsLeafOnTheNextLcdp) {
  for (int leaf = 1; leaf <= 3; ++leaf) {
    VehicleAgent a(AgentParams{}, open_water());
    ContactOnLeaf world{&a, leaf};
    std::vector<Lcdp> lcdps;
    for (int k = 0; k < 3000 && lcdps.size() < 2; ++k) {
      run_period(a, std::ref(world));
      for (const Lcdp& l : a.new_lcdps()) lcdps.push_back(l);
      a.clear_events();
    }
    ASSERT_EQ(lcdps.size(), 2u) << leaf;
    EXPECT_EQ(lcdps[0].contact_leaf, 0) << "the first contact was made in Find-Plume";
    EXPECT_EQ(lcdps[1].contact_leaf, leaf);
  }
}

}  // namespace
}  // namespace plume::vehicles
