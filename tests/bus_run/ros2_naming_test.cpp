// ROS 2 naming: topics under rt/, and simulated time on rt/clock in the
// rosgraph_msgs/msg/Clock layout with its ROS 2 type name.

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "components/dds/dds_bus.h"
#include "components/topics.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

using namespace std::chrono_literals;

TEST(Ros2Naming, WorldPublishesSimulatedTimeOnRtClock) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  s.mission.t_max_s = 20.0;
  s.mission.spin_up_s = 10.0;
  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(71);
  o.ros2_naming = true;
  components::DdsBus bus(o), listener_bus(o);
  EXPECT_EQ(bus.wire_topic_name(components::topics::kClock.name), "rt/clock");
  EXPECT_STREQ(components::type_ops<rosgraph_msgs::msg::Clock>().type_name, "rosgraph_msgs::msg::dds_::Clock_");

  std::vector<double> clock_s;
  auto clock_in = listener_bus.subscribe(
      components::topics::kClock,
      [&](const rosgraph_msgs::msg::Clock& c) { clock_s.push_back(c.clock().sec() + 1e-9 * c.clock().nanosec()); });

  world::WorldServiceConfig wc = world_config(s, 0, run_seed_for(s, 0));
  wc.publish_clock = true;
  world::WorldService world(bus, wc);
  RunRecorder recorder(bus, recorder_config(s, 0, run_seed_for(s, 0)));
  vehicles::VehicleComponent vehicle(bus, vehicle_config(s, 0, s.vehicles.front()));
  const auto deadline = components::Component::Clock::now() + 60s;
  while (!world.finished() && components::Component::Clock::now() < deadline) {
    world.step(components::Component::Clock::now());
    recorder.step(components::Component::Clock::now());
    bus.spin_once(500us);
    listener_bus.spin_once(0us);
  }
  ASSERT_TRUE(world.finished());
  for (int i = 0; i < 200; ++i) listener_bus.spin_once(1ms);
  // One tick per 0.1 s period from the end of the spin-up to T_max (+ one guard period at most).
  ASSERT_GE(clock_s.size(), 199u);
  EXPECT_NEAR(clock_s.front(), 10.1, 1e-6);
  for (std::size_t i = 1; i < clock_s.size(); ++i) EXPECT_NEAR(clock_s[i] - clock_s[i - 1], 0.1, 1e-6);
}

}  // namespace
}  // namespace plume::scenarios
