#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/core/LoanableSequence.hpp>

#include "components/dds/key_filter.h"
#include "plume_msgs/msg/LcdpEventPubSubTypes.h"
#include "plume_msgs/msg/PlumeSnapshotPubSubTypes.h"
#include "plume_msgs/msg/RunInfoPubSubTypes.h"
#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/SourceDeclarationPubSubTypes.h"
#include "plume_msgs/msg/VehicleAnnouncePubSubTypes.h"
#include "plume_msgs/msg/VehicleAssignmentPubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"

namespace plume::components::dds {
namespace {

namespace msg = plume_msgs::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// The payload a Fast DDS writer of this build sends for `sample`.
template <class PubSub, class T>
std::vector<std::uint8_t> serialized(const T& sample) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&sample))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&sample), &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

FirstKey key_of(const std::vector<std::uint8_t>& bytes, const std::string& key) {
  return first_key_of(bytes.data(), bytes.size(), key);
}

// Every keyed topic of the wire contract leads with its key: the filter
// finds it in each one's serialization, and tells it from another key.
template <class PubSub, class T, class SetKey>
void expect_key_read(T sample, SetKey set_key, const std::string& what) {
  set_key(sample, "auv07");
  const auto bytes = serialized<PubSub>(sample);
  EXPECT_EQ(key_of(bytes, "auv07"), FirstKey::kEquals) << what;
  EXPECT_EQ(key_of(bytes, "auv08"), FirstKey::kOther) << what;
  EXPECT_EQ(key_of(bytes, "auv0"), FirstKey::kOther) << what;
  EXPECT_EQ(key_of(bytes, ""), FirstKey::kOther) << what;
}

TEST(KeyFilter, ReadsTheKeyOfEveryKeyedTopicOfTheWireContract) {
  auto vehicle = [](auto& s, const char* k) { s.vehicle_id(k); };
  auto run = [](auto& s, const char* k) { s.run_id(k); };
  msg::SensorReading reading;
  reading.samples().resize(10);
  reading.neighbours().resize(3);
  expect_key_read<msg::SensorReadingPubSubType>(reading, vehicle, "SensorReading");
  msg::VehicleState state;
  state.poses().resize(10);
  expect_key_read<msg::VehicleStatePubSubType>(state, vehicle, "VehicleState");
  expect_key_read<msg::VehicleAnnouncePubSubType>(msg::VehicleAnnounce{}, vehicle, "VehicleAnnounce");
  expect_key_read<msg::VehicleAssignmentPubSubType>(msg::VehicleAssignment{}, vehicle, "VehicleAssignment");
  expect_key_read<msg::LcdpEventPubSubType>(msg::LcdpEvent{}, vehicle, "LcdpEvent");
  msg::SourceDeclaration declaration;
  declaration.declarator("siz_f");  // the second key member does not confuse the first
  expect_key_read<msg::SourceDeclarationPubSubType>(declaration, vehicle, "SourceDeclaration");
  expect_key_read<msg::RunInfoPubSubType>(msg::RunInfo{}, run, "RunInfo");
  expect_key_read<msg::RunStatusPubSubType>(msg::RunStatus{}, run, "RunStatus");
  expect_key_read<msg::PlumeSnapshotPubSubType>(msg::PlumeSnapshot{}, run, "PlumeSnapshot");
}

TEST(KeyFilter, ReadsBothByteOrdersAndXcdr2Bodies) {
  // "ab": length 3 with its NUL, then 'a' 'b' '\0'.
  const std::vector<std::uint8_t> cdr_be{0x00, 0x00, 0, 0, 0, 0, 0, 3, 'a', 'b', 0, 0};
  const std::vector<std::uint8_t> xcdr2_le{0x00, 0x07, 0, 0, 3, 0, 0, 0, 'a', 'b', 0, 0};
  // Delimited (appendable) XCDR2: a 4-byte DHEADER before the first member.
  const std::vector<std::uint8_t> d_cdr2_be{0x00, 0x08, 0, 0, 0, 0, 0, 8, 0, 0, 0, 3, 'a', 'b', 0, 0};
  for (const auto* bytes : {&cdr_be, &xcdr2_le, &d_cdr2_be}) {
    EXPECT_EQ(key_of(*bytes, "ab"), FirstKey::kEquals);
    EXPECT_EQ(key_of(*bytes, "ac"), FirstKey::kOther);
  }
}

// It drops only what it can prove to be another key's: anything it cannot
// read passes, and the reader's handler decides.
TEST(KeyFilter, PassesEveryPayloadItCannotRead) {
  msg::SensorReading reading;
  reading.vehicle_id("auv07");
  const auto good = serialized<msg::SensorReadingPubSubType>(reading);
  // Truncated anywhere inside the header, the length or the key.
  for (std::size_t n = 0; n < 4 + 4 + 6; ++n) {
    EXPECT_EQ(first_key_of(good.data(), n, "auv08"), FirstKey::kUnreadable) << n << " bytes";
  }
  EXPECT_EQ(first_key_of(nullptr, 100, "auv08"), FirstKey::kUnreadable);
  auto other_kind = good;
  other_kind[1] = 0x03;  // PL_CDR_LE: parameter list, the first member is not first
  EXPECT_EQ(key_of(other_kind, "auv08"), FirstKey::kUnreadable);
  auto vendor_kind = good;
  vendor_kind[0] = 0x80;
  EXPECT_EQ(key_of(vendor_kind, "auv08"), FirstKey::kUnreadable);
  auto too_long = good;
  too_long[4] = 0xff;  // a length beyond the payload
  too_long[5] = 0xff;
  EXPECT_EQ(key_of(too_long, "auv08"), FirstKey::kUnreadable);
  auto zero = good;
  zero[4] = 0;  // a length of 0 cannot hold the NUL
  EXPECT_EQ(key_of(zero, "auv08"), FirstKey::kUnreadable);
  auto no_nul = good;
  no_nul[8 + 5] = 'x';
  EXPECT_EQ(key_of(no_nul, "auv08"), FirstKey::kUnreadable);
  auto inner_nul = good;
  inner_nul[8 + 2] = 0;
  EXPECT_EQ(key_of(inner_nul, "auv08"), FirstKey::kUnreadable);

  KeyFilter filter("auv08");
  SerializedPayload_t payload(static_cast<std::uint32_t>(too_long.size()));
  std::copy(too_long.begin(), too_long.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(too_long.size());
  EXPECT_TRUE(filter.evaluate(payload, {}, {}));
  std::copy(good.begin(), good.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(good.size());
  EXPECT_FALSE(filter.evaluate(payload, {}, {}));
  filter.set_key("auv07");
  EXPECT_TRUE(filter.evaluate(payload, {}, {}));
}

TEST(KeyFilter, FactoryRefusesAnotherClassExpressionOrParameterCount) {
  KeyFilterFactory factory;
  eprosima::fastdds::dds::LoanableSequence<const char*> one(1);
  one.length(1);
  one[0] = "auv1";
  eprosima::fastdds::dds::LoanableSequence<const char*> none;
  eprosima::fastdds::dds::IContentFilter* filter = nullptr;
  using RC = eprosima::fastrtps::types::ReturnCode_t;
  EXPECT_EQ(factory.create_content_filter("DDSSQL", "t", nullptr, kKeyFilterExpression, one, filter),
            RC::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(factory.create_content_filter(kKeyFilterClass, "t", nullptr, "vehicle_id = %0", one, filter),
            RC::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(factory.create_content_filter(kKeyFilterClass, "t", nullptr, kKeyFilterExpression, none, filter),
            RC::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(filter, nullptr);
  ASSERT_EQ(factory.create_content_filter(kKeyFilterClass, "t", nullptr, kKeyFilterExpression, one, filter),
            RC::RETCODE_OK);
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(static_cast<KeyFilter*>(filter)->key(), "auv1");
  one[0] = "auv2";  // new parameters update the same filter
  auto* before = filter;
  ASSERT_EQ(factory.create_content_filter(kKeyFilterClass, "t", nullptr, kKeyFilterExpression, one, filter),
            RC::RETCODE_OK);
  EXPECT_EQ(filter, before);
  EXPECT_EQ(static_cast<KeyFilter*>(filter)->key(), "auv2");
  EXPECT_EQ(factory.delete_content_filter(kKeyFilterClass, filter), RC::RETCODE_OK);
}

}  // namespace
}  // namespace plume::components::dds
