// libFuzzer harness: the first byte picks a topic type of the wire contract,
// the rest is a CDR payload as it would arrive from a peer. Decoding either
// fails cleanly (false) or gives a sample, and every decoded sample goes
// through the checks of world/service/sample_checks.h, which must answer
// without crashing.

#include "components/dds/guarded_type_support.h"
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "plume_msgs/msg/LcdpEventPubSubTypes.h"
#include "plume_msgs/msg/PlumeSnapshotPubSubTypes.h"
#include "plume_msgs/msg/RunInfoPubSubTypes.h"
#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/SourceDeclarationPubSubTypes.h"
#include "plume_msgs/msg/VehicleAnnouncePubSubTypes.h"
#include "plume_msgs/msg/VehicleAssignmentPubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "tests/world/paper_run_info.h"
#include "world/service/sample_checks.h"

namespace {

namespace msg = plume_msgs::msg;
using plume::world::SampleLimits;

const SampleLimits& limits() {
  static const SampleLimits l = plume::world::sample_limits(plume::world::testing::paper_run_info("paper_table1/0"),
                                                           {{"auv1", {"siz_t", "siz_f"}}, {"auv2", {"siz_f"}}});
  return l;
}

// Decodes `payload` as T with the type support the buses register (the
// generated one behind components/dds/guarded_type_support.h); on success
// hands the sample to `check`.
template <class PubSub, class T, class Check>
void decode(eprosima::fastrtps::rtps::SerializedPayload_t& payload, Check check) {
  plume::components::dds::GuardedTypeSupport<PubSub> type;
  T sample;
  if (!type.deserialize(&payload, &sample)) return;
  (void)check(sample);
  // What decoded must encode again within the type's bound.
  eprosima::fastrtps::rtps::SerializedPayload_t out(type.getSerializedSizeProvider(&sample)());
  (void)type.serialize(&sample, &out);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t which = data[0];
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size - 1));
  if (size > 1) std::memcpy(payload.data, data + 1, size - 1);
  payload.length = static_cast<std::uint32_t>(size - 1);
  const SampleLimits& l = limits();
  using namespace plume::world;
  switch (which % 10) {
    case 0:
      decode<msg::RunInfoPubSubType, msg::RunInfo>(payload, [&](const msg::RunInfo& s) {
        return check_run_info(s, l.run_id);
      });
      break;
    case 1:
      decode<msg::VehicleAnnouncePubSubType, msg::VehicleAnnounce>(
          payload, [&](const msg::VehicleAnnounce& s) { return check_vehicle_announce(s, l); });
      break;
    case 2:
      decode<msg::SensorReadingPubSubType, msg::SensorReading>(
          payload, [&](const msg::SensorReading& s) { return check_sensor_reading(s, l); });
      break;
    case 3:
      decode<msg::VehicleStatePubSubType, msg::VehicleState>(payload, [&](const msg::VehicleState& s) {
        const Reason r = check_vehicle_state(s, l);
        return r ? r : check_answer_period(s, 7);
      });
      break;
    case 4:
      decode<msg::LcdpEventPubSubType, msg::LcdpEvent>(payload,
                                                         [&](const msg::LcdpEvent& s) { return check_lcdp_event(s, l); });
      break;
    case 5:
      decode<msg::SourceDeclarationPubSubType, msg::SourceDeclaration>(
          payload, [&](const msg::SourceDeclaration& s) { return check_source_declaration(s, l); });
      break;
    case 6:
      decode<msg::RunStatusPubSubType, msg::RunStatus>(payload,
                                                         [&](const msg::RunStatus& s) { return check_run_status(s, l); });
      break;
    case 7:
      decode<msg::PlumeSnapshotPubSubType, msg::PlumeSnapshot>(
          payload, [&](const msg::PlumeSnapshot& s) { return check_plume_snapshot(s, l); });
      break;
    case 8:  // nobody consumes the clock; decoding alone must be safe
      decode<rosgraph_msgs::msg::ClockPubSubType, rosgraph_msgs::msg::Clock>(
          payload, [](const rosgraph_msgs::msg::Clock&) { return Reason(); });
      break;
    case 9:  // read by foreign vehicles only (idl/README.md); decoding alone must be safe
      decode<msg::VehicleAssignmentPubSubType, msg::VehicleAssignment>(
          payload, [](const msg::VehicleAssignment&) { return Reason(); });
      break;
  }
  return 0;
}
