#include "components/message_types.h"

#include "components/dds/guarded_type_support.h"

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

namespace plume::components {

// The generated PubSubType behind a guard against undecodable payloads
// (dds/guarded_type_support.h); ROS 2 mode renames it (dds/ros2_wire_type.h).
#define PLUME_MESSAGE_TRAITS(Package, Msg)                                     \
  template <>                                                                  \
  void* MessageTraits<Package::msg::Msg>::new_pubsub_type() {                  \
    return new dds::GuardedTypeSupport<Package::msg::Msg##PubSubType>();       \
  }                                                                            \
  template <>                                                                  \
  const char* MessageTraits<Package::msg::Msg>::type_name() {                  \
    static const Package::msg::Msg##PubSubType type;                           \
    return type.getName();                                                     \
  }

PLUME_MESSAGE_TRAITS(plume_msgs, RunInfo)
PLUME_MESSAGE_TRAITS(plume_msgs, VehicleAnnounce)
PLUME_MESSAGE_TRAITS(plume_msgs, VehicleAssignment)
PLUME_MESSAGE_TRAITS(plume_msgs, SensorReading)
PLUME_MESSAGE_TRAITS(plume_msgs, VehicleState)
PLUME_MESSAGE_TRAITS(plume_msgs, LcdpEvent)
PLUME_MESSAGE_TRAITS(plume_msgs, SourceDeclaration)
PLUME_MESSAGE_TRAITS(plume_msgs, RunStatus)
PLUME_MESSAGE_TRAITS(plume_msgs, PlumeSnapshot)
PLUME_MESSAGE_TRAITS(rosgraph_msgs, Clock)

#undef PLUME_MESSAGE_TRAITS

}  // namespace plume::components
