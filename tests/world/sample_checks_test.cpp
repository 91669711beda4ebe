// The checks on received samples refuse what a hostile or broken peer sends
// (issue cases: NaN, ±inf, 1e9 m, 1000 poses, an empty pose list, period
// 4e9, an unknown declarator) with a reason that names the field and the
// value, and pass what a real vehicle sends.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/world/paper_run_info.h"
#include "world/service/sample_checks.h"

namespace plume::world {
namespace {

namespace msg = plume_msgs::msg;

msg::RunInfo paper_info() { return testing::paper_run_info("paper_table1/3"); }

SampleLimits limits() { return sample_limits(paper_info(), {{"auv1", {"siz_t", "siz_f"}}, {"auv2", {"siz_f"}}}); }

// Period 7 of auv1, as a vehicle sends it: ten poses one step apart.
msg::VehicleState good_state(std::uint32_t period = 7) {
  msg::VehicleState s;
  s.vehicle_id("auv1");
  s.period(period);
  s.t_s(60.0 + period * 0.1);
  s.speed_mps(1.5);
  s.mode(1);
  for (int j = 0; j < 10; ++j) {
    msg::Pose2D p;
    p.t_s(s.t_s() + j * 0.01);
    p.x_m(40.0 + 0.015 * j);
    p.y_m(-3.0);
    p.heading_rad(3.1);
    s.poses().push_back(p);
  }
  return s;
}

msg::SourceDeclaration good_declaration() {
  msg::SourceDeclaration d;
  d.vehicle_id("auv1");
  d.declarator("siz_f");
  d.t_s(250.0);
  d.x_m(20.05);
  d.y_m(0.02);
  d.lcdps_used(7);
  return d;
}

std::string reason(const Reason& r) { return r ? *r : std::string("(accepted)"); }

TEST(SampleChecks, LimitsFollowRunInfo) {
  const SampleLimits l = limits();
  EXPECT_EQ(l.run_id, "paper_table1/3");
  EXPECT_DOUBLE_EQ(l.margin_m, 100.0);
  EXPECT_EQ(l.max_period, 10002u);  // 1000 s / 0.1 s, the end guard and one of slack
  EXPECT_NEAR(l.t_end_s, 60.0 + 10003 * 0.1, 1e-9);
}

TEST(SampleChecks, AcceptsWhatARealVehicleSends) {
  const SampleLimits l = limits();
  EXPECT_EQ(reason(check_vehicle_state(good_state(), l)), "(accepted)");
  EXPECT_EQ(reason(check_answer_period(good_state(), 7)), "(accepted)");
  EXPECT_EQ(reason(check_source_declaration(good_declaration(), l)), "(accepted)");
  msg::VehicleState done = good_state(9000);
  done.poses().clear();
  done.mission_complete(true);
  EXPECT_EQ(reason(check_vehicle_state(done, l)), "(accepted)");
  EXPECT_EQ(reason(check_run_info(paper_info(), "paper_table1/3")), "(accepted)");
}

TEST(SampleChecks, NanInfAndFarPosesNameTheFieldAndValue) {
  const SampleLimits l = limits();
  msg::VehicleState s = good_state();
  s.poses()[3].x_m(std::nan(""));
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.poses[3].x_m = nan: expected a finite number");
  s = good_state();
  s.poses()[0].y_m(std::numeric_limits<double>::infinity());
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.poses[0].y_m = inf: expected a finite number");
  s = good_state();
  s.poses()[9].heading_rad(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.poses[9].heading_rad = -inf: expected a finite number");
  s = good_state();
  s.poses()[5].x_m(1e9);
  EXPECT_EQ(reason(check_vehicle_state(s, l)),
            "VehicleState.poses[5].x_m = 1e+09 m: outside the area [0, 100] m plus a 100 m margin");
  s = good_state();
  s.poses()[5].y_m(-150.5);  // just past the margin
  EXPECT_EQ(reason(check_vehicle_state(s, l)),
            "VehicleState.poses[5].y_m = -150.5 m: outside the area [-50, 50] m plus a 100 m margin");
  s.poses()[5].y_m(-149.5);  // just inside it
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "(accepted)");
  s = good_state();
  s.speed_mps(std::nan(""));
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.speed_mps = nan: expected a finite number");
}

TEST(SampleChecks, ExactlyOnePosePerWorldStep) {
  const SampleLimits l = limits();
  msg::VehicleState s = good_state();
  s.poses().resize(1000, s.poses().back());
  EXPECT_EQ(reason(check_vehicle_state(s, l)),
            "VehicleState.poses has 1000 poses: expected 10, one per world step");
  s.poses().clear();  // the "empty pose list ends the run"
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.poses has 0 poses: expected 10, one per world step");
  s = good_state();
  s.mission_complete(true);  // complete vehicles send no poses
  EXPECT_EQ(reason(check_vehicle_state(s, l)),
            "VehicleState.poses has 10 poses: expected 0 once mission_complete");
  s = good_state();
  s.poses()[4].t_s(s.poses()[5].t_s());  // two poses in one step
  EXPECT_EQ(reason(check_vehicle_state(s, l)),
            "VehicleState.poses[4].t_s = 60.75 s: expected 60.74 s (world step 4 of the period)");
}

TEST(SampleChecks, ThePeriodAskedAndPeriodsOfTheRun) {
  const SampleLimits l = limits();
  msg::VehicleState s = good_state();
  s.period(4000000000u);
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.period = 4000000000: the run has periods 0..10002");
  EXPECT_EQ(reason(check_answer_period(s, 7)), "VehicleState.period = 4000000000: expected 7 (the period asked)");
  s = good_state();
  s.t_s(s.t_s() + 0.1);  // a period's start time on another period
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.t_s = 60.8 s: period 7 starts at 60.7 s");
  s = good_state();
  s.vehicle_id("auv9");
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.vehicle_id = 'auv9': not a vehicle of this run");
  s = good_state();
  s.mode(17);
  EXPECT_EQ(reason(check_vehicle_state(s, l)), "VehicleState.mode = 17: expected 0..4");
}

TEST(SampleChecks, DeclarationsNeedAKnownDeclaratorATimeInTheRunAndFiniteCoordinates) {
  const SampleLimits l = limits();
  msg::SourceDeclaration d = good_declaration();
  d.declarator("oracle");
  EXPECT_EQ(reason(check_source_declaration(d, l)),
            "SourceDeclaration.declarator = 'oracle': vehicle auv1 runs siz_t, siz_f");
  d = good_declaration();
  d.vehicle_id("auv2");
  d.declarator("siz_t");  // a name the scenario knows, but not for auv2
  EXPECT_EQ(reason(check_source_declaration(d, l)),
            "SourceDeclaration.declarator = 'siz_t': vehicle auv2 runs siz_f");
  d = good_declaration();
  d.x_m(std::nan(""));
  EXPECT_EQ(reason(check_source_declaration(d, l)), "SourceDeclaration.x_m = nan: expected a finite number");
  d = good_declaration();
  d.t_s(1e7);
  EXPECT_EQ(reason(check_source_declaration(d, l)),
            "SourceDeclaration.t_s = 10000000 s: outside the run [60, 1060.3] s");
  d.t_s(2.0);  // before the vehicles start
  EXPECT_EQ(reason(check_source_declaration(d, l)), "SourceDeclaration.t_s = 2 s: outside the run [60, 1060.3] s");
}

TEST(SampleChecks, LcdpAnnounceReadingStatusAndRunInfo) {
  const SampleLimits l = limits();
  msg::LcdpEvent e;
  e.vehicle_id("auv1");
  e.t_s(100.0);
  e.x_m(30.0);
  e.y_m(2.0);
  e.flow_direction_rad(std::numeric_limits<double>::infinity());
  EXPECT_EQ(reason(check_lcdp_event(e, l)), "LcdpEvent.flow_direction_rad = inf: expected a finite number");
  e.flow_direction_rad(0.1);
  EXPECT_EQ(reason(check_lcdp_event(e, l)), "(accepted)");

  msg::VehicleAnnounce a;
  a.run_id("paper_table1/3");
  a.vehicle_id("rogue7");
  a.kind("native");
  a.home_x_m(80.0);
  a.home_y_m(-30.0);
  EXPECT_EQ(reason(check_vehicle_announce(a, l)), "VehicleAnnounce.vehicle_id = 'rogue7': not a vehicle of this run");
  a.kind("observer");  // observers take no seat
  EXPECT_EQ(reason(check_vehicle_announce(a, l)), "(accepted)");
  a.run_id("paper_table1/4");
  EXPECT_EQ(reason(check_vehicle_announce(a, l)),
            "VehicleAnnounce.run_id = 'paper_table1/4': expected 'paper_table1/3'");

  msg::SensorReading r;
  r.vehicle_id("auv1");
  r.period(0);
  r.t_s(60.0);
  r.samples().resize(1);
  EXPECT_EQ(reason(check_sensor_reading(r, l)), "SensorReading.samples has 1 samples: expected at most 0 in period 0");
  r.period(1);
  r.t_s(60.1);
  r.samples()[0].t_s(60.0);
  r.samples()[0].concentration(-1.0);
  EXPECT_EQ(reason(check_sensor_reading(r, l)), "SensorReading.samples[0].concentration = -1: expected >= 0");
  // What the world relays: the other vehicles' valid events only.
  r.samples()[0].concentration(0.0);
  e.vehicle_id("auv2");
  r.swarm_lcdps().push_back(e);
  msg::SourceDeclaration d;
  d.vehicle_id("auv2");
  d.declarator("siz_f");
  d.t_s(100.0);
  d.x_m(21.0);
  r.swarm_declarations().push_back(d);
  EXPECT_EQ(reason(check_sensor_reading(r, l)), "(accepted)");
  r.swarm_declarations()[0].declarator("siz_t");  // auv2 runs siz_f only
  EXPECT_EQ(reason(check_sensor_reading(r, l)),
            "SensorReading.swarm_declarations[0]: SourceDeclaration.declarator = 'siz_t': vehicle auv2 runs siz_f");
  r.swarm_declarations().clear();
  r.swarm_lcdps()[0].x_m(std::nan(""));
  EXPECT_EQ(reason(check_sensor_reading(r, l)), "SensorReading.swarm_lcdps[0]: LcdpEvent.x_m = nan: expected a finite number");
  r.swarm_lcdps()[0] = e;
  r.swarm_lcdps()[0].vehicle_id("auv1");
  EXPECT_EQ(reason(check_sensor_reading(r, l)),
            "SensorReading.swarm_lcdps[0].vehicle_id = 'auv1': the reading's own vehicle");
  r.swarm_lcdps().clear();

  msg::RunStatus st;
  st.run_id("paper_table1/3");
  st.phase(3);
  st.t_s(70.0);
  st.period(100);
  st.lost_vehicle_ids().push_back("auv1");
  EXPECT_EQ(reason(check_run_status(st, l)), "(accepted)");
  st.lost_vehicle_ids().push_back("ghost");
  EXPECT_EQ(reason(check_run_status(st, l)), "RunStatus.lost_vehicle_ids[1] = 'ghost': not a vehicle of this run");
  st.lost_vehicle_ids().pop_back();
  st.phase(9);
  EXPECT_EQ(reason(check_run_status(st, l)), "RunStatus.phase = 9: expected 0..4");

  msg::RunInfo info = paper_info();
  info.dt_s(std::nan(""));
  EXPECT_EQ(reason(check_run_info(info, "paper_table1/3")), "RunInfo.dt_s = nan: expected a finite number");
  info = paper_info();
  info.steps_per_period(0);
  EXPECT_EQ(reason(check_run_info(info, "paper_table1/3")), "RunInfo.steps_per_period = 0: expected 1..1000");
}

TEST(SampleChecks, SnapshotSequencesMustAgree) {
  const SampleLimits l = limits();
  msg::PlumeSnapshot p;
  p.run_id("paper_table1/3");
  p.grid_nx(2);
  p.grid_ny(2);
  p.flow_u_mps(std::vector<float>(4, 1.0f));
  p.flow_v_mps(std::vector<float>(3, 0.0f));
  EXPECT_EQ(reason(check_plume_snapshot(p, l)),
            "PlumeSnapshot flow sequences have 4 / 3 values: expected grid_nx * grid_ny = 4");
  p.flow_v_mps(std::vector<float>(4, 0.0f));
  EXPECT_EQ(reason(check_plume_snapshot(p, l)), "(accepted)");
}

}  // namespace
}  // namespace plume::world
