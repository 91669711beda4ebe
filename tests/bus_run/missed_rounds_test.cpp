// A paced (real-time) world does not wait for a vehicle: a vehicle that
// missed rounds — it was still matching its writers, or the host was busy —
// must answer the round it is given on the world's clock, not on its own
// stalled one (the world rejects an answer whose time is not its period's).
// Here a hand-driven world gives a real VehicleComponent round 0, then 7.

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <string>

#include "components/inprocess_bus.h"
#include "components/topics.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "vehicles/component/vehicle_component.h"

namespace plume::scenarios {
namespace {

namespace msg = plume_msgs::msg;
namespace topics = components::topics;

TEST(PacedVehicle, MissedRoundsAreDeadReckonedSoTheAnswerIsOnTheWorldsClock) {
  const Scenario s = load_scenario_file(std::string(PLUME_SOURCE_DIR) + "/scenarios/smoke.json");
  components::InProcessBus bus;
  components::Bus& world = bus.participant("world");
  auto info_out = world.advertise(topics::kRunInfo);
  auto reading_out = world.advertise(topics::kSensorReading);
  std::optional<msg::VehicleState> answer;
  auto state_in = world.subscribe(topics::kVehicleState, [&](const msg::VehicleState& v) { answer = v; });
  // The world reads the vehicle's events too (it relays them to the swarm); a
  // vehicle answers only once every reader of its outputs is there.
  auto lcdps_in = world.subscribe(topics::kLcdpEvent, [](const msg::LcdpEvent&) {});
  auto declarations_in = world.subscribe(topics::kSourceDeclaration, [](const msg::SourceDeclaration&) {});
  vehicles::VehicleComponent vehicle(bus.participant("vehicle/auv1"), vehicle_config(s, 0, s.vehicles.front()));

  constexpr std::uint32_t kSteps = 7;
  constexpr double kDt_s = 0.1, kStart_s = 60.0, kPeriod_s = kSteps * kDt_s;
  msg::RunInfo info;
  info.run_id(run_id_for(s, 0));
  info.dt_s(kDt_s);
  info.steps_per_period(kSteps);
  info.t_start_s(kStart_s);
  info.t_max_s(600.0);
  info.area_x_min_m(0.0);
  info.area_x_max_m(100.0);
  info.area_y_min_m(-50.0);
  info.area_y_max_m(50.0);
  info_out.publish(info);
  bus.spin_once(std::chrono::milliseconds(1));

  const auto ask = [&](std::uint32_t period) {
    answer.reset();
    msg::SensorReading r;
    r.vehicle_id(s.vehicles.front().id);
    r.period(period);
    reading_out.publish(r);
    for (int i = 0; i < 10 && !answer; ++i) bus.spin_once(std::chrono::milliseconds(1));
    return answer;
  };
  const auto first = ask(0);
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(first->t_s(), kStart_s);
  // Rounds 1..6 never arrive.
  const auto late = ask(7);
  ASSERT_TRUE(late);
  EXPECT_EQ(late->period(), 7u);
  EXPECT_NEAR(late->t_s(), kStart_s + 7 * kPeriod_s, 1e-9);
  ASSERT_EQ(late->poses().size(), kSteps);
  EXPECT_NEAR(late->poses().front().t_s(), kStart_s + 7 * kPeriod_s, 1e-9);
  // The vehicle kept moving through the missed periods: it is not where round 0 left it.
  EXPECT_GT(std::hypot(late->poses().front().x_m() - first->poses().back().x_m(),
                       late->poses().front().y_m() - first->poses().back().y_m()),
            1.0);
  // A round beyond the mission window (T_max 600 s: ceil(600 / 0.7) + 2 =
  // 860 periods) is no round of this run: ignored with a message, not
  // dead-reckoned towards nor answered.
  const auto later = ask(100);
  ASSERT_TRUE(later);
  EXPECT_NEAR(later->t_s(), kStart_s + 100 * kPeriod_s, 1e-9);
  EXPECT_FALSE(ask(861));
  EXPECT_FALSE(ask(4000000000u));
}

}  // namespace
}  // namespace plume::scenarios
