// A payload that makes fastddsgen's own deserialize() throw (found by
// fuzzing: a boolean byte that is neither 0 nor 1) is refused quietly by the
// type support the buses register, instead of ending the process.
#include "components/dds/guarded_type_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"

namespace plume::components {
namespace {

// tests/fuzz/corpus/fuzz_topic_cdr/sensor_reading_bad_boolean: the harness's
// first byte picks the topic (2: SensorReading), the rest is the payload.
eprosima::fastrtps::rtps::SerializedPayload_t bad_boolean_payload() {
  std::ifstream in(std::string(PLUME_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_topic_cdr/sensor_reading_bad_boolean",
                   std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_GT(bytes.size(), 1u);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size() - 1));
  std::memcpy(payload.data, bytes.data() + 1, bytes.size() - 1);
  payload.length = static_cast<std::uint32_t>(bytes.size() - 1);
  return payload;
}

TEST(GuardedTypeSupport, GeneratedTypeSupportThrowsOnABadBoolean) {
  auto payload = bad_boolean_payload();
  plume_msgs::msg::SensorReadingPubSubType generated;
  plume_msgs::msg::SensorReading sample;
  EXPECT_THROW(generated.deserialize(&payload, &sample), eprosima::fastcdr::exception::Exception);
}

TEST(GuardedTypeSupport, RefusesTheSameSampleWithoutThrowing) {
  auto payload = bad_boolean_payload();
  dds::GuardedTypeSupport<plume_msgs::msg::SensorReadingPubSubType> guarded;
  plume_msgs::msg::SensorReading sample;
  bool decoded = true;
  EXPECT_NO_THROW(decoded = guarded.deserialize(&payload, &sample));
  EXPECT_FALSE(decoded);
  // A good sample still decodes through the guard.
  plume_msgs::msg::SensorReading good;
  good.vehicle_id("auv1");
  good.period(3);
  eprosima::fastrtps::rtps::SerializedPayload_t out(guarded.getSerializedSizeProvider(&good)());
  ASSERT_TRUE(guarded.serialize(&good, &out));
  plume_msgs::msg::SensorReading back;
  ASSERT_TRUE(guarded.deserialize(&out, &back));
  EXPECT_EQ(back.period(), 3u);
  EXPECT_EQ(back.vehicle_id().to_string(), "auv1");
}

template <class PubSubType, class Message>
eprosima::fastrtps::rtps::SerializedPayload_t serialized(const Message& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t out(type.getSerializedSizeProvider(const_cast<Message*>(&message))());
  EXPECT_TRUE(type.serialize(const_cast<Message*>(&message), &out));
  return out;
}

// Found by fuzzing: fastddsgen's decoder of a sequence of strings resizes the
// vector to the length on the wire before reading an element, so 12 bytes
// claiming 2^32 - 1 ids asked for ~140 GB. The length is now checked against
// the IDL's bound (64) first; without that check this test dies of bad_alloc
// (or, for a smaller length, allocates gigabytes).
TEST(GuardedTypeSupport, RefusesAStringSequenceLengthBeyondItsBoundBeforeAllocating) {
  plume_msgs::msg::RunStatus status;
  status.run_id("r");
  status.lost_vehicle_ids().push_back("QQQQ");
  auto payload = serialized<plume_msgs::msg::RunStatusPubSubType>(status);
  const unsigned char marker[] = {1, 0, 0, 0, 5, 0, 0, 0, 'Q', 'Q', 'Q', 'Q'};
  unsigned char* at = std::search(payload.data, payload.data + payload.length, std::begin(marker), std::end(marker));
  ASSERT_NE(at, payload.data + payload.length) << "the sequence length was not found where expected";
  std::memset(at, 0xFF, 4);
  dds::GuardedTypeSupport<plume_msgs::msg::RunStatusPubSubType> guarded;
  plume_msgs::msg::RunStatus back;
  bool decoded = true;
  EXPECT_NO_THROW(decoded = guarded.deserialize(&payload, &back));
  EXPECT_FALSE(decoded);
}

TEST(GuardedTypeSupport, EnforcesEveryIdlSequenceBound) {
  dds::GuardedTypeSupport<plume_msgs::msg::RunStatusPubSubType> run_status;
  plume_msgs::msg::RunStatus status;
  status.lost_vehicle_ids().assign(64, "auv");
  auto at_bound = serialized<plume_msgs::msg::RunStatusPubSubType>(status);
  plume_msgs::msg::RunStatus back_status;
  EXPECT_TRUE(run_status.deserialize(&at_bound, &back_status));
  EXPECT_EQ(back_status.lost_vehicle_ids().size(), 64u);
  status.lost_vehicle_ids().push_back("auv");  // 65 > sequence<string<32>, 64>
  auto beyond = serialized<plume_msgs::msg::RunStatusPubSubType>(status);
  EXPECT_FALSE(run_status.deserialize(&beyond, &back_status));

  // A sequence fastcdr decodes itself: sequence<Pose2D, 1000> poses.
  dds::GuardedTypeSupport<plume_msgs::msg::VehicleStatePubSubType> vehicle_state;
  plume_msgs::msg::VehicleState state;
  state.poses().resize(1000);
  auto poses_at_bound = serialized<plume_msgs::msg::VehicleStatePubSubType>(state);
  plume_msgs::msg::VehicleState back_state;
  EXPECT_TRUE(vehicle_state.deserialize(&poses_at_bound, &back_state));
  state.poses().resize(1001);
  auto poses_beyond = serialized<plume_msgs::msg::VehicleStatePubSubType>(state);
  EXPECT_FALSE(vehicle_state.deserialize(&poses_beyond, &back_state));
}

}  // namespace
}  // namespace plume::components
