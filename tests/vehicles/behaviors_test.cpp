// Find-Plume, Maintain-Plume (eqs. 1-2) and Reacquire-Plume (eq. 3) on their own.
#include <gtest/gtest.h>

#include <cmath>

#include "vehicles/angles.h"
#include "vehicles/find_plume.h"
#include "vehicles/maintain_plume.h"
#include "vehicles/reacquire_plume.h"

namespace plume::vehicles {
namespace {

const Eigen::AlignedBox2d kArea(Eigen::Vector2d(0, -50), Eigen::Vector2d(100, 50));

TEST(MaintainPlume, TrackInHeadsUpflowPlusOffsetEquationOne) {
  MaintainPlume m(MaintainPlumeParams{});
  const double flow = deg_to_rad(30.0), up = flow + kPi;
  const Command c = m.step(wrap_angle_rad(up), MaintainActivity::kTrackIn, +1);
  EXPECT_NEAR(wrap_angle_rad(c.heading_rad - (up + deg_to_rad(20.0))), 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(c.speed_mps, 2.0);
  const Command d = m.step(wrap_angle_rad(up), MaintainActivity::kTrackIn, -1);
  EXPECT_NEAR(wrap_angle_rad(d.heading_rad - (up - deg_to_rad(20.0))), 0.0, 1e-3);
}

TEST(MaintainPlume, TrackOutTurnsBackAcrossEquationTwo) {
  MaintainPlume m(MaintainPlumeParams{});
  const double up = kPi;  // flow to +x
  const Command c = m.step(up, MaintainActivity::kTrackOut, +1);
  EXPECT_NEAR(wrap_angle_rad(c.heading_rad - (up - deg_to_rad(60.0))), 0.0, 1e-3);
}

TEST(MaintainPlume, ActivityFollowsTimeSinceDetection) {
  MaintainPlume m(MaintainPlumeParams{});
  EXPECT_EQ(m.activity(0.0), MaintainActivity::kTrackIn);
  EXPECT_EQ(m.activity(0.5), MaintainActivity::kTrackIn);
  EXPECT_EQ(m.activity(0.51), MaintainActivity::kTrackOut);
  EXPECT_TRUE(m.still_active(3.5));
  EXPECT_FALSE(m.still_active(3.51));
}

TEST(FindPlume, LegsCrossTheMeasuredFlowAtTheLegAngle) {
  FindPlume f(FindPlumeParams{});
  for (double flow_deg : {0.0, 90.0, -135.0}) {
    const double up = wrap_angle_rad(deg_to_rad(flow_deg) + kPi);
    FindPlumeState s = f.start(Eigen::Vector2d(50, 0), up, kArea);
    const Command c = f.step(Eigen::Vector2d(50, 0), up, kArea, s);
    EXPECT_NEAR(std::abs(wrap_angle_rad(c.heading_rad - up)), deg_to_rad(70.0), 1e-3) << flow_deg;
  }
}

TEST(FindPlume, FirstLegHeadsTowardTheWiderSideAcrossTheFlow) {
  FindPlume f(FindPlumeParams{});
  const double up = kPi;  // flow to +x; left of up-flow is -y
  const FindPlumeState s = f.start(Eigen::Vector2d(80, -30), up, kArea);
  // The area centre (y = 0) is at +y, which is to the right of up-flow (-x).
  EXPECT_EQ(s.cross_sign, -1);
}

TEST(FindPlume, LegReversesBeforeTheBoundary) {
  FindPlume f(FindPlumeParams{});
  const double up = kPi;
  FindPlumeState s{-1, 1};
  const Command c = f.step(Eigen::Vector2d(50, 43), up, kArea, s);  // near the +y edge, heading +y
  EXPECT_EQ(s.cross_sign, 1);
  EXPECT_LT(std::sin(c.heading_rad), 0.0);  // now heading toward -y
}

TEST(ReacquirePlume, HeadingPointsAtTheSubgoalEquationThree) {
  ReacquirePlume r(ReacquirePlumeParams{});
  const Lcdp l{0.0, Eigen::Vector2d(40, 0), 0.0, 0};
  CloverleafState s = r.start(l, Eigen::Vector2d(40, 0.5), 0);
  const Eigen::Vector2d p(40, 0.5);
  const Command c = r.step(p, s);
  const Eigen::Vector2d g = s.subgoals_m[s.subgoal] - p;
  EXPECT_NEAR(c.heading_rad, std::atan2(g.y(), g.x()), 1e-12);
}

TEST(ReacquirePlume, PassedSubgoalCountsAsReached) {
  ReacquirePlume r(ReacquirePlumeParams{});
  const Lcdp l{0.0, Eigen::Vector2d(0, 0), 0.0, 0};
  CloverleafState s = r.start(l, Eigen::Vector2d(0, 0), 0);
  const Eigen::Vector2d goal = s.subgoals_m[0];
  r.advance(goal * 1.2 + Eigen::Vector2d(0, 3), s);  // beyond the goal along the leg, 3 m off
  EXPECT_EQ(s.subgoal, 1);
}

}  // namespace
}  // namespace plume::vehicles
