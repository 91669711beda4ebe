// A vehicle that sends an impossible sample of its own is dropped by the
// world and scored `rejected` with the reason; nothing crashes and the run
// ends. Each case is a vehicle that answers the lock-step correctly until
// period 3 and then lies in one way (in-process bus: each component has its
// own origin, so the same sender checks run as over DDS).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "components/inprocess_bus.h"
#include "components/topics.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"

namespace plume::scenarios {
namespace {

namespace msg = plume_msgs::msg;
namespace topics = components::topics;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Lie {
  kNanPose, kFarPose, kEmptyPoses, kThousandPoses, kFuturePeriod, kNanDeclaration, kUnknownDeclarator,
  kUncountedLcdps, kLcdpIndexGap, kNanLcdp
};

// A vehicle that holds still at home and answers every reading, lying once at period 3.
class LyingVehicle final : public components::Component {
 public:
  LyingVehicle(components::Bus& bus, std::string id, std::string run_id, Lie lie)
      : id_(std::move(id)), lie_(lie),
        announce_out_(bus.advertise(topics::kVehicleAnnounce)),
        state_out_(bus.advertise(topics::kVehicleState)),
        declaration_out_(bus.advertise(topics::kSourceDeclaration)),
        lcdp_out_(bus.advertise(topics::kLcdpEvent)),
        info_in_(bus.subscribe(topics::kRunInfo, [this](const msg::RunInfo& i) { info_ = i; })),
        reading_in_(bus.subscribe(topics::kSensorReading, [this](const msg::SensorReading& r) { on_reading(r); })) {
    msg::VehicleAnnounce a;
    a.vehicle_id(id_);
    a.run_id(run_id);
    a.home_x_m(80.0);
    a.home_y_m(-30.0);
    a.kind(msg::VehicleAnnounce_Constants::KIND_NATIVE);
    announce_out_.publish(a);
  }
  void step(Clock::time_point) override {}
  bool finished() const override { return false; }

 private:
  void on_reading(const msg::SensorReading& r) {
    if (r.vehicle_id() != id_.c_str()) return;
    const std::uint32_t k = r.period();
    const double dt = info_.dt_s();
    msg::VehicleState s;
    s.vehicle_id(id_);
    s.period(k);
    s.t_s(info_.t_start_s() + k * info_.steps_per_period() * dt);
    for (std::uint32_t j = 0; j < info_.steps_per_period(); ++j) {
      msg::Pose2D p;
      p.t_s(s.t_s() + j * dt);
      p.x_m(80.0);
      p.y_m(-30.0);
      s.poses().push_back(p);
    }
    if (k == 3) {
      switch (lie_) {
        case Lie::kNanPose: s.poses()[2].x_m(kNaN); break;
        case Lie::kFarPose: s.poses()[2].y_m(1e9); break;
        case Lie::kEmptyPoses: s.poses().clear(); break;
        case Lie::kThousandPoses: s.poses().resize(1000, s.poses()[0]); break;
        case Lie::kFuturePeriod: s.period(4000000000u); break;
        case Lie::kNanDeclaration:
        case Lie::kUnknownDeclarator: {
          msg::SourceDeclaration d;
          d.vehicle_id(id_);
          d.declarator(lie_ == Lie::kUnknownDeclarator ? "siz_q" : "siz_f");
          d.t_s(s.t_s());
          d.x_m(lie_ == Lie::kNanDeclaration ? kNaN : 20.0);
          d.y_m(0.0);
          declaration_out_.publish(d);
          break;
        }
        case Lie::kUncountedLcdps: s.lcdps_published(5); break;  // claims five LCDPs it never sends
        case Lie::kLcdpIndexGap:
        case Lie::kNanLcdp: {
          msg::LcdpEvent e;
          e.vehicle_id(id_);
          e.index(lie_ == Lie::kLcdpIndexGap ? 3 : 0);
          e.t_s(s.t_s());
          e.x_m(lie_ == Lie::kNanLcdp ? kNaN : 30.0);
          lcdp_out_.publish(e);
          s.lcdps_published(1);
          break;
        }
      }
    }
    state_out_.publish(s);
  }

  std::string id_;
  Lie lie_;
  msg::RunInfo info_;
  components::Publisher<msg::VehicleAnnounce> announce_out_;
  components::Publisher<msg::VehicleState> state_out_;
  components::Publisher<msg::SourceDeclaration> declaration_out_;
  components::Publisher<msg::LcdpEvent> lcdp_out_;
  components::Subscriber<msg::RunInfo> info_in_;
  components::Subscriber<msg::SensorReading> reading_in_;
};

struct Case {
  const char* name;
  Lie lie;
  const char* reason;   // part of the scored reason
  bool world_drops;     // the world sees the lie (states) and drops the vehicle
};

class RejectedVehicle : public ::testing::TestWithParam<Case> {};

Scenario short_scenario() {
  Scenario s = load_scenario_file(std::string(PLUME_SOURCE_DIR) + "/scenarios/smoke.json");
  s.mission.t_max_s = 30.0;
  return s;
}

TEST_P(RejectedVehicle, IsDroppedAndScoredRejectedWithTheReason) {
  const Case& c = GetParam();
  const Scenario s = short_scenario();
  components::InProcessBus bus;
  world::WorldService world(bus.participant("world"), world_config(s, 0, run_seed_for(s, 0)));
  RunRecorder recorder(bus.participant("scorer"), recorder_config(s, 0, run_seed_for(s, 0)));
  LyingVehicle liar(bus.participant("vehicle/auv1"), "auv1", run_id_for(s, 0), c.lie);
  const auto deadline = components::Component::Clock::now() + std::chrono::seconds(60);
  ASSERT_TRUE(components::spin_until_finished(bus, {&world, &recorder, &liar}, {&world, &recorder}, deadline));

  const RunResult r = recorder.result();
  ASSERT_EQ(r.vehicles.size(), 1u);
  ASSERT_TRUE(r.vehicles[0].rejected_reason) << c.name;
  EXPECT_NE(r.vehicles[0].rejected_reason->find(c.reason), std::string::npos) << *r.vehicles[0].rejected_reason;
  EXPECT_TRUE(r.vehicles[0].declarations.empty());  // the lie is never recorded
  for (const Score& score : score_run(scoring_params(s), r)) {
    EXPECT_EQ(score.outcome, Outcome::kRejected);
    EXPECT_EQ(score.reason, r.vehicles[0].rejected_reason);
  }
  if (c.world_drops) {
    EXPECT_EQ(world.rejected_vehicles().count("auv1"), 1u);
    EXPECT_LT(world.mission_time_s(), 1.0);  // dropped at period 3, not at T_max
  }
}

INSTANTIATE_TEST_SUITE_P(
    Lies, RejectedVehicle,
    ::testing::Values(Case{"NanPose", Lie::kNanPose, "VehicleState.poses[2].x_m = nan", true},
                      Case{"FarPose", Lie::kFarPose, "VehicleState.poses[2].y_m", true},
                      Case{"EmptyPoses", Lie::kEmptyPoses, "VehicleState.poses has 0 poses", true},
                      Case{"ThousandPoses", Lie::kThousandPoses, "VehicleState.poses has 1000 poses", true},
                      Case{"FuturePeriod", Lie::kFuturePeriod, "VehicleState.period = 4000000000", true},
                      Case{"NanDeclaration", Lie::kNanDeclaration, "SourceDeclaration.x_m = nan", false},
                      Case{"UnknownDeclarator", Lie::kUnknownDeclarator, "siz_q", false},
                      Case{"NanLcdp", Lie::kNanLcdp, "LcdpEvent.x_m = nan", true}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace plume::scenarios

namespace plume::scenarios {
namespace {

// Lies about what it shared, which only the world (the relay) can see: it
// counts LCDPs it never sends, or skips an index. The world rejects it with
// the reason; the scorer, which saw nothing wrong, records it as lost.
TEST(SharedLcdpLies, AreRejectedByTheWorldAndScoredLost) {
  const Scenario s = short_scenario();
  for (const auto& [lie, reason] : {std::pair{Lie::kUncountedLcdps, "counted 5 LcdpEvents and 0 SourceDeclarations; 0 and 0 arrived"},
                                    std::pair{Lie::kLcdpIndexGap, "LcdpEvent.index = 3: expected 0"}}) {
    components::InProcessBus bus;
    world::WorldService world(bus.participant("world"), world_config(s, 0, run_seed_for(s, 0)));
    RunRecorder recorder(bus.participant("scorer"), recorder_config(s, 0, run_seed_for(s, 0)));
    LyingVehicle liar(bus.participant("vehicle/auv1"), "auv1", run_id_for(s, 0), lie);
    ASSERT_TRUE(components::spin_until_finished(bus, {&world, &recorder, &liar}, {&world, &recorder},
                                                components::Component::Clock::now() + std::chrono::seconds(60)));
    ASSERT_EQ(world.rejected_vehicles().count("auv1"), 1u) << reason;
    EXPECT_NE(world.rejected_vehicles().at("auv1").find(reason), std::string::npos) << world.rejected_vehicles().at("auv1");
    EXPECT_LT(world.mission_time_s(), 1.0);  // dropped at period 3, not at T_max
    const RunResult r = recorder.result();
    ASSERT_EQ(r.vehicles.size(), 1u);
    EXPECT_TRUE(r.vehicles[0].lost);
  }
}

// A participant that speaks for auv2 without being it: its LCDPs (one per
// period, at the source) are refused by the world, reach no vehicle's swarm
// queue, and the swarm's run is the undisturbed one.
class LcdpForger final : public components::Component {
 public:
  explicit LcdpForger(components::Bus& bus)
      : lcdp_out_(bus.advertise(topics::kLcdpEvent)),
        reading_in_(bus.subscribe(topics::kSensorReading, [this](const msg::SensorReading& r) {
          if (r.vehicle_id() != "auv1") return;
          msg::LcdpEvent e;
          e.vehicle_id("auv2");
          e.index(sent_++);
          e.t_s(r.t_s());
          e.x_m(20.0);
          lcdp_out_.publish(e);
        })) {}
  void step(Clock::time_point) override {}
  bool finished() const override { return false; }
  std::uint32_t sent() const { return sent_; }

 private:
  std::uint32_t sent_ = 0;
  components::Publisher<msg::LcdpEvent> lcdp_out_;
  components::Subscriber<msg::SensorReading> reading_in_;
};

TEST(ForgedLcdps, NeverReachTheSwarm) {
  Scenario s = load_scenario_file(std::string(PLUME_SOURCE_DIR) + "/scenarios/swarm3_coop.json");
  s.mission.t_max_s = 120.0;
  s.mission.spin_up_s = 20.0;
  const RunResult undisturbed = run_single_inprocess(s, 0, run_seed_for(s, 0), RunOptions{});
  components::InProcessBus bus;
  world::WorldService world(bus.participant("world"), world_config(s, 0, run_seed_for(s, 0)));
  RunRecorder recorder(bus.participant("scorer"), recorder_config(s, 0, run_seed_for(s, 0)));
  LcdpForger forger(bus.participant("forger"));
  std::vector<std::unique_ptr<vehicles::VehicleComponent>> fleet;
  std::vector<components::Component*> all{&world, &recorder, &forger};
  for (const VehicleSpec& v : s.vehicles) {
    fleet.push_back(std::make_unique<vehicles::VehicleComponent>(bus.participant("vehicle/" + v.id),
                                                                 vehicle_config(s, 0, v)));
    all.push_back(fleet.back().get());
  }
  ASSERT_TRUE(components::spin_until_finished(bus, all, {&world, &recorder},
                                              components::Component::Clock::now() + std::chrono::seconds(120)));
  EXPECT_GT(forger.sent(), 100u);
  EXPECT_GT(world.refused_samples(), 100u);
  EXPECT_EQ(recorder.result(), undisturbed);
  std::size_t shared = 0;
  for (const auto& v : fleet) {
    for (const auto& l : v->agent()->swarm_lcdp_queue().by_time()) EXPECT_NE(l.p_m.x(), 20.0);
    shared += v->agent()->swarm_lcdp_queue().size();
  }
  EXPECT_GT(shared, 0u);  // the real ones were shared
}

// Announces of ids the scenario does not have — nine rogue ones, or
// "world/plume" (the plume's own seed label) — never take a seat: the run,
// started with them already latched, is the undisturbed run.
TEST(RogueAnnounces, NeverTakeASeat) {
  const Scenario s = short_scenario();
  const RunResult undisturbed = run_single_inprocess(s, 0, run_seed_for(s, 0), RunOptions{});
  for (const std::vector<std::string>& ids :
       {std::vector<std::string>{"rogue1", "rogue2", "rogue3", "rogue4", "rogue5", "rogue6", "rogue7", "rogue8", "rogue9"},
        std::vector<std::string>{"world/plume"}}) {
    components::InProcessBus bus;
    auto rogue = bus.participant("rogue").advertise(topics::kVehicleAnnounce);
    world::WorldService world(bus.participant("world"), world_config(s, 0, run_seed_for(s, 0)));
    for (const auto& id : ids) {
      msg::VehicleAnnounce a;
      a.vehicle_id(id);
      a.run_id(run_id_for(s, 0));
      a.kind(msg::VehicleAnnounce_Constants::KIND_NATIVE);
      rogue.publish(a);
    }
    RunRecorder recorder(bus.participant("scorer"), recorder_config(s, 0, run_seed_for(s, 0)));
    vehicles::VehicleComponent auv1(bus.participant("vehicle/auv1"), vehicle_config(s, 0, s.vehicles.front()));
    ASSERT_TRUE(components::spin_until_finished(bus, {&world, &recorder, &auv1}, {&world, &recorder},
                                                components::Component::Clock::now() + std::chrono::seconds(60)));
    EXPECT_EQ(recorder.result(), undisturbed) << ids.front();
    EXPECT_TRUE(world.lost_vehicles().empty());
  }
}

}  // namespace
}  // namespace plume::scenarios
