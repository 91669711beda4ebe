// A payload that makes fastddsgen's own deserialize() throw (found by
// fuzzing: a boolean byte that is neither 0 nor 1) is refused quietly by the
// type support the buses register, instead of ending the process.
#include "components/dds/guarded_type_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "plume_msgs/msg/SensorReadingPubSubTypes.h"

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

}  // namespace
}  // namespace plume::components
