// ROS 2 naming: topics under rt/, and simulated time on rt/clock in the
// rosgraph_msgs/msg/Clock layout with its ROS 2 type name.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "components/dds/dds_bus.h"
#include "components/dds/ros2_wire_type.h"
#include "plume_msgs/msg/RunInfoPubSubTypes.h"
#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/VehicleAssignmentPubSubTypes.h"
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

TEST(Ros2Naming, TypeNamesAreRmwNames) {
  EXPECT_EQ(components::dds::ros2_type_name("plume_msgs::msg::SensorReading"), "plume_msgs::msg::dds_::SensorReading_");
  EXPECT_EQ(components::dds::ros2_type_name("rosgraph_msgs::msg::dds_::Clock_"), "rosgraph_msgs::msg::dds_::Clock_");
}

// What a ROS 2 node's subscription is on the wire (rmw_fastrtps): its own
// participant with Fast DDS's defaults, topic rt/<name>, the type under
// rmw's name and keyless, reliable, keep last `depth`.
class RmwReader {
 public:
  RmwReader(eprosima::fastdds::dds::DomainParticipant* p, eprosima::fastdds::dds::TopicDataType* type,
            const std::string& rmw_type_name, const std::string& topic, bool transient_local, int depth) {
    using namespace eprosima::fastdds::dds;
    type->setName(rmw_type_name.c_str());
    type->m_isGetKeyDefined = false;  // rosidl messages have no key
    TypeSupport ts(type);
    ts.register_type(p);
    topic_ = p->create_topic(topic, rmw_type_name, TOPIC_QOS_DEFAULT);
    sub_ = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    DataReaderQos q = DATAREADER_QOS_DEFAULT;
    q.reliability().kind = RELIABLE_RELIABILITY_QOS;
    q.durability().kind = transient_local ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
    q.history().kind = KEEP_LAST_HISTORY_QOS;
    q.history().depth = depth;
    reader_ = sub_->create_datareader(topic_, q);
  }
  template <class T>
  int take_all(std::vector<T>& out) {
    eprosima::fastdds::dds::SampleInfo info;
    T sample;
    int n = 0;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        out.push_back(sample);
        ++n;
      }
    }
    return n;
  }
  std::size_t matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return static_cast<std::size_t>(s.current_count);
  }

 private:
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* sub_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

TEST(Ros2Naming, ReadersTypedAsRmwWouldMatchAndDecodeTheRun) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  s.mission.t_max_s = 20.0;
  s.mission.spin_up_s = 10.0;
  VehicleSpec second = s.vehicles.front();
  second.id = "auv2";
  second.home_m = {80.0, 30.0};
  s.vehicles.push_back(second);
  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(72);
  o.ros2_naming = true;
  o.transport = components::DdsTransport::kUdp;  // a ROS 2 node's default transport is UDP
  components::DdsBus bus(o);

  using namespace eprosima::fastdds::dds;
  DomainParticipant* node = DomainParticipantFactory::get_instance()->create_participant(o.domain_id, PARTICIPANT_QOS_DEFAULT);
  ASSERT_NE(node, nullptr);
  {
    RmwReader info_r(node, new plume_msgs::msg::RunInfoPubSubType(), "plume_msgs::msg::dds_::RunInfo_",
                     "rt/plume/run_info", true, 1);
    // Depth >= the vehicles: keyless, every vehicle's assignment is in one instance.
    RmwReader assignment_r(node, new plume_msgs::msg::VehicleAssignmentPubSubType(),
                           "plume_msgs::msg::dds_::VehicleAssignment_", "rt/plume/vehicle_assignment", true, 64);
    RmwReader reading_r(node, new plume_msgs::msg::SensorReadingPubSubType(), "plume_msgs::msg::dds_::SensorReading_",
                        "rt/plume/sensor_reading", false, 1000);
    RmwReader status_r(node, new plume_msgs::msg::RunStatusPubSubType(), "plume_msgs::msg::dds_::RunStatus_",
                       "rt/plume/run_status", true, 10);

    std::vector<plume_msgs::msg::RunInfo> infos;
    std::vector<plume_msgs::msg::VehicleAssignment> assignments;
    std::vector<plume_msgs::msg::SensorReading> readings;
    std::vector<plume_msgs::msg::RunStatus> statuses;
    auto drain = [&] {
      info_r.take_all(infos);
      assignment_r.take_all(assignments);
      reading_r.take_all(readings);
      status_r.take_all(statuses);
    };
    world::WorldService world(bus, world_config(s, 0, run_seed_for(s, 0)));
    RunRecorder recorder(bus, recorder_config(s, 0, run_seed_for(s, 0)));
    vehicles::VehicleComponent v1(bus, vehicle_config(s, 0, s.vehicles[0]));
    vehicles::VehicleComponent v2(bus, vehicle_config(s, 0, s.vehicles[1]));
    const auto deadline = components::Component::Clock::now() + 60s;
    while (!(world.finished() && recorder.finished()) && components::Component::Clock::now() < deadline) {
      // The world starts once the node's reading reader has matched too, so it sees every period.
      if (reading_r.matched() >= 1) world.step(components::Component::Clock::now());
      recorder.step(components::Component::Clock::now());
      bus.spin_once(500us);
      drain();
    }
    ASSERT_TRUE(world.finished());
    for (int i = 0; i < 100; ++i) {
      std::this_thread::sleep_for(2ms);
      drain();
    }
    EXPECT_GE(info_r.matched(), 1u);  // keyless rmw-typed readers match the plume writers
    ASSERT_EQ(infos.size(), 1u);
    EXPECT_EQ(infos[0].run_id(), "paper_table1/0");
    EXPECT_DOUBLE_EQ(infos[0].dt_s(), 0.01);
    EXPECT_EQ(infos[0].expected_vehicles(), 2u);
    // Both vehicles' assignments, decoded, although keyless.
    ASSERT_EQ(assignments.size(), 2u);
    for (const auto& a : assignments) {
      EXPECT_EQ(a.run_id(), "paper_table1/0");
      EXPECT_DOUBLE_EQ(a.home_y_m(), a.vehicle_id() == "auv1" ? -30.0 : 30.0);
      EXPECT_EQ(a.declarators().size(), 2u);
    }
    // Every period's reading for both vehicles, samples at dt, and the end.
    std::size_t auv1 = 0, auv2 = 0;
    for (const auto& r : readings) (r.vehicle_id() == "auv1" ? auv1 : auv2) += 1;
    EXPECT_GE(auv1, 200u);
    EXPECT_GE(auv2, 200u);
    ASSERT_FALSE(statuses.empty());
    EXPECT_EQ(statuses.back().phase(), plume_msgs::msg::RunStatus_Constants::PHASE_FINISHED);
    node->delete_contained_entities();
  }
  DomainParticipantFactory::get_instance()->delete_participant(node);
}

}  // namespace
}  // namespace plume::scenarios
