// The declared transition table and the agent's mode switches on scripted worlds.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/vehicles/agent_driver.h"
#include "vehicles/angles.h"
#include "vehicles/mode.h"

namespace plume::vehicles {
namespace {

using testing::paper_mission;
using testing::quiet_sample;
using testing::run_period;

TEST(ModeTable, AllowsOnlyTheDeclaredTransitions) {
  EXPECT_TRUE(is_transition_allowed(Mode::kFindPlume, Mode::kMaintainPlume));
  EXPECT_TRUE(is_transition_allowed(Mode::kMaintainPlume, Mode::kReacquirePlume));
  EXPECT_TRUE(is_transition_allowed(Mode::kReacquirePlume, Mode::kMaintainPlume));
  EXPECT_TRUE(is_transition_allowed(Mode::kReacquirePlume, Mode::kFindPlume));
  EXPECT_TRUE(is_transition_allowed(Mode::kReturnHome, Mode::kDone));
  EXPECT_FALSE(is_transition_allowed(Mode::kFindPlume, Mode::kReacquirePlume));
  EXPECT_FALSE(is_transition_allowed(Mode::kMaintainPlume, Mode::kFindPlume));
  EXPECT_FALSE(is_transition_allowed(Mode::kReturnHome, Mode::kMaintainPlume));
  EXPECT_FALSE(is_transition_allowed(Mode::kDone, Mode::kFindPlume));
  EXPECT_FALSE(is_transition_allowed(Mode::kFindPlume, Mode::kDone));
  EXPECT_EQ(static_cast<int>(Mode::kReturnHome), 3);  // wire value
}

TEST(VehicleAgent, StartsAtHomeAtRestInFindPlume) {
  VehicleAgent a(AgentParams{}, paper_mission());
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
  EXPECT_DOUBLE_EQ(a.state().x_m, 80.0);
  EXPECT_DOUBLE_EQ(a.state().y_m, -30.0);
  EXPECT_DOUBLE_EQ(a.state().u_mps, 0.0);
  EXPECT_NEAR(a.state().psi_rad, std::atan2(30.0, -30.0), 1e-12);  // toward the area centre
  EXPECT_FALSE(a.mission_complete());
}

TEST(VehicleAgent, PlanPeriodReturnsThePosesPassedThrough) {
  VehicleAgent a(AgentParams{}, paper_mission());
  for (int k = 0; k < 30; ++k) run_period(a, [](const Pose& p) { return quiet_sample(p); });
  const Pose start = a.pose();
  std::array<Pose, 10> poses;
  a.plan_period(10, 0.01, poses.data());
  EXPECT_EQ(poses[0].p_m, start.p_m);
  EXPECT_DOUBLE_EQ(poses[0].t_s, start.t_s);
  for (int j = 0; j < 10; ++j) EXPECT_NEAR(poses[j].t_s, start.t_s + 0.01 * j, 1e-12);
  EXPECT_NEAR(a.time_s(), start.t_s + 0.1, 1e-12);
  EXPECT_GT((a.pose().p_m - poses[9].p_m).norm(), 0.0);  // the last step moved on
  EXPECT_LT((a.pose().p_m - poses[9].p_m).norm(), 0.03);
}

TEST(VehicleAgent, ControlPeriodEqualToDtIsAllowed) {
  VehicleAgent a(AgentParams{}, paper_mission());
  Pose pose;
  for (int k = 0; k < 500; ++k) {
    a.plan_period(1, 0.01, &pose);
    const Sample s = quiet_sample(pose);
    a.absorb(&s, 1);
  }
  EXPECT_NEAR(a.time_s(), 5.0, 1e-9);
  EXPECT_GT(a.state().u_mps, 1.5);
}

// Detect exactly one sample, at the first pose at or after t_detect_s.
struct OneShot {
  explicit OneShot(double t_detect) : t_detect_s(t_detect) {}
  double t_detect_s;
  bool fired = false;
  Pose fired_at;
  Sample operator()(const Pose& p) {
    Sample s = quiet_sample(p);
    if (!fired && p.t_s >= t_detect_s - 1e-9) {
      fired = true;
      fired_at = p;
      s.detected = true;
    }
    return s;
  }
};

TEST(VehicleAgent, DetectionSwitchesFindPlumeToMaintainPlume) {
  VehicleAgent a(AgentParams{}, paper_mission());
  OneShot world{5.03};
  for (int k = 0; k < 50; ++k) run_period(a, std::ref(world));  // up to t = 4.99
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
  run_period(a, std::ref(world));
  ASSERT_TRUE(world.fired);
  EXPECT_EQ(a.mode(), Mode::kMaintainPlume);
  EXPECT_EQ(a.maintain_activity(), MaintainActivity::kTrackIn);
  // Next command: eq. (1), up-flow (-x) +- 20 deg.
  run_period(a, std::ref(world));
  EXPECT_NEAR(std::abs(wrap_angle_rad(a.last_command().heading_rad - kPi)), deg_to_rad(20.0), 1e-9);
}

TEST(VehicleAgent, LossGoesTrackOutThenReacquireWithTheLcdpRecorded) {
  AgentParams params;
  VehicleAgent a(params, paper_mission());
  OneShot world{8.27};
  while (!world.fired) run_period(a, std::ref(world));
  const double t_d = world.fired_at.t_s;
  bool saw_track_out = false;
  double t_reacquire = -1.0;
  while (a.time_s() < t_d + 6.0) {
    run_period(a, std::ref(world));
    if (a.mode() == Mode::kMaintainPlume && a.maintain_activity() == MaintainActivity::kTrackOut) {
      saw_track_out = true;
      EXPECT_GT(a.time_s() - t_d, params.maintain_plume.track_in_hold_s);
    }
    if (a.mode() == Mode::kReacquirePlume && t_reacquire < 0.0) {
      t_reacquire = a.time_s();
      ASSERT_EQ(a.new_lcdps().size(), 1u);
    }
    a.clear_events();
  }
  EXPECT_TRUE(saw_track_out);
  const double hand_over = params.maintain_plume.track_in_hold_s + params.maintain_plume.track_out_duration_s;
  EXPECT_GT(t_reacquire - t_d, hand_over);
  EXPECT_LE(t_reacquire - t_d, hand_over + 0.1 + 1e-9);  // within one control period
  ASSERT_EQ(a.lcdp_queue().size(), 1u);
  const Lcdp& l = a.lcdp_queue().most_recent(0);
  EXPECT_DOUBLE_EQ(l.t_s, t_d);  // 0.01 s resolution: the detected sample itself
  EXPECT_EQ(l.p_m, world.fired_at.p_m);
  EXPECT_NEAR(l.flow_direction_rad, 0.0, 1e-12);
  EXPECT_EQ(l.index, 0u);
  EXPECT_EQ(a.cloverleaf().center_m, l.p_m);
}

TEST(VehicleAgent, NreCloverleafsWithoutContactReturnToFindPlume) {
  AgentParams params;
  MissionContext m;
  m.home_m = Eigen::Vector2d(50, 0);
  VehicleAgent a(params, m);
  OneShot world{10.0};
  while (a.mode() != Mode::kReacquirePlume) run_period(a, std::ref(world));
  const Eigen::Vector2d c = a.cloverleaf().center_m;
  double max_up = 0.0, max_down = 0.0, max_left = 0.0, max_right = 0.0;
  int periods = 0;
  while (a.mode() == Mode::kReacquirePlume && periods < 5000) {
    run_period(a, std::ref(world));
    const Eigen::Vector2d d = a.pose().p_m - c;  // flow +x: up-flow is -x
    max_up = std::max(max_up, -d.x());
    max_down = std::max(max_down, d.x());
    max_left = std::max(max_left, d.y());
    max_right = std::max(max_right, -d.y());
    ++periods;
  }
  EXPECT_EQ(a.mode(), Mode::kFindPlume);
  EXPECT_EQ(a.cloverleaf().repetition, params.reacquire_plume.repetitions);
  // The cloverleaf reached out to every leaf, but not much beyond leaf size + turn radius.
  const double L = params.reacquire_plume.leaf_length_m;
  EXPECT_GT(max_up, 0.4 * L);
  EXPECT_GT(max_down, 0.8 * L);
  EXPECT_GT(max_left, 0.8 * L);
  EXPECT_GT(max_right, 0.8 * L);
  EXPECT_LT(std::max({max_up, max_down, max_left, max_right}), L + 12.0);
  EXPECT_GT(periods * 0.1, 30.0);  // two cloverleafs take a while at 2 m/s
}

TEST(VehicleAgent, DetectionDuringReacquireReturnsToMaintainPlume) {
  VehicleAgent a(AgentParams{}, paper_mission());
  OneShot first{6.0};
  while (a.mode() != Mode::kReacquirePlume) run_period(a, std::ref(first));
  const double t = a.time_s() + 2.0;
  OneShot second{t};
  while (!second.fired) run_period(a, std::ref(second));
  EXPECT_EQ(a.mode(), Mode::kMaintainPlume);
  EXPECT_EQ(a.maintain_activity(), MaintainActivity::kTrackIn);
}

// A plug-in declarator that declares at the first LCDP, 1 m up-flow of it.
class FirstLcdpDeclarator final : public Declarator {
 public:
  std::string_view name() const override { return "first_lcdp"; }
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& q) const override {
    const Eigen::Vector2d up(-std::cos(q.flow_direction_rad()), -std::sin(q.flow_direction_rad()));
    return DeclaredPoint{q.most_recent(0).p_m + up, 1};
  }
};

TEST(VehicleAgent, DeclaredThenReturnsHomeAndCompletes) {
  AgentParams params;
  params.siz_t.enabled = false;
  params.siz_f.enabled = false;
  VehicleAgent a(params, paper_mission());
  a.add_declarator(std::make_unique<FirstLcdpDeclarator>());
  OneShot world{4.0};
  int periods = 0;
  while (a.mode() != Mode::kReturnHome && periods++ < 1000) run_period(a, std::ref(world));
  ASSERT_EQ(a.mode(), Mode::kReturnHome);
  ASSERT_EQ(a.declarations().size(), 1u);
  EXPECT_EQ(a.declarations()[0].declarator, "first_lcdp");
  EXPECT_NEAR((a.declarations()[0].p_m - (world.fired_at.p_m + Eigen::Vector2d(-1, 0))).norm(), 0.0, 1e-9);
  EXPECT_FALSE(a.mission_complete());
  // Detections on the way home are ignored.
  while (!a.mission_complete() && periods++ < 10000) {
    run_period(a, [](const Pose& p) { Sample s = quiet_sample(p); s.detected = true; return s; });
    ASSERT_NE(a.mode(), Mode::kMaintainPlume);
  }
  EXPECT_EQ(a.mode(), Mode::kDone);
  EXPECT_TRUE(a.mission_complete());
  EXPECT_LE((a.pose().p_m - Eigen::Vector2d(80, -30)).norm(), params.return_home.arrival_radius_m);
  EXPECT_EQ(a.declarations().size(), 1u);  // declared once
}

TEST(VehicleAgent, TmaxEndsTheMissionWithoutAPlume) {
  MissionContext m = paper_mission();
  m.t_start_s = 10.0;
  m.t_max_s = 60.0;
  VehicleAgent a(AgentParams{}, m);
  while (!a.mission_complete()) run_period(a, [](const Pose& p) { return quiet_sample(p); });
  EXPECT_NEAR(a.time_s(), 70.0, 1e-6);
  EXPECT_EQ(a.mode(), Mode::kReturnHome);
  EXPECT_TRUE(a.declarations().empty());
}

TEST(VehicleAgent, FindPlumeSweepStaysInsideTheArea) {
  MissionContext m = paper_mission();
  VehicleAgent a(AgentParams{}, m);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  // Flow turning slowly through 90 deg over the run.
  for (int k = 0; k < 10000 && !a.mission_complete(); ++k) {
    const double ang = 0.5 * kPi * k / 10000.0;
    const auto poses = run_period(a, [ang](const Pose& p) {
      return quiet_sample(p, 2.0 * Eigen::Vector2d(std::cos(ang), std::sin(ang)));
    });
    for (const Pose& p : poses) {
      lo = lo.cwiseMin(p.p_m);
      hi = hi.cwiseMax(p.p_m);
    }
  }
  EXPECT_GE(lo.x(), 0.0);
  EXPECT_GE(lo.y(), -50.0);
  EXPECT_LE(hi.x(), 100.0);
  EXPECT_LE(hi.y(), 50.0);
  EXPECT_GT(hi.y() - lo.y(), 60.0);  // it does sweep across
}

TEST(VehicleAgent, AdvectionByCurrentDriftsWithTheMeasuredFlow) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(50, 0);
  AgentParams off, on;
  on.advect_by_current = true;
  VehicleAgent a(off, m), b(on, m);
  const auto world = [](const Pose& p) { return quiet_sample(p, Eigen::Vector2d(0.0, 0.5)); };
  for (int k = 0; k < 100; ++k) {  // 10 s
    run_period(a, world);
    run_period(b, world);
  }
  // Same water-relative manoeuvre; b is carried ~5 m along +y on top.
  EXPECT_GT((b.pose().p_m - a.pose().p_m).norm(), 3.0);
}

}  // namespace
}  // namespace plume::vehicles
