#pragma once
// The topics of the wire contract, each declared once with its type and QoS
// (idl/README.md documents each one). Components name topics only through
// these; a bus may decorate the names (the Fast DDS bus adds ROS 2's "rt/"
// prefix when asked).

#include <array>

#include "components/topic.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/PlumeSnapshot.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleAssignment.h"
#include "plume_msgs/msg/VehicleState.h"
#include "rosgraph_msgs/msg/Clock.h"

namespace plume::components::topics {

namespace msg = plume_msgs::msg;

inline constexpr Topic<msg::RunInfo> kRunInfo{"plume/run_info", TopicQos::latched()};
inline constexpr Topic<msg::VehicleAnnounce> kVehicleAnnounce{"plume/vehicle_announce", TopicQos::latched()};
// One per scenario vehicle, keyed by its id: home, depth, limits, T_max.
inline constexpr Topic<msg::VehicleAssignment> kVehicleAssignment{"plume/vehicle_assignment", TopicQos::latched()};
inline constexpr Topic<msg::SensorReading> kSensorReading{"plume/sensor_reading", TopicQos::reliable()};
inline constexpr Topic<msg::VehicleState> kVehicleState{"plume/vehicle_state", TopicQos::reliable()};
inline constexpr Topic<msg::LcdpEvent> kLcdpEvent{"plume/lcdp_event", TopicQos::reliable()};
inline constexpr Topic<msg::SourceDeclaration> kSourceDeclaration{"plume/source_declaration", TopicQos::reliable()};
inline constexpr Topic<msg::RunStatus> kRunStatus{"plume/run_status", TopicQos::latched()};
inline constexpr Topic<msg::PlumeSnapshot> kPlumeSnapshot{"plume/plume_snapshot", TopicQos::reliable()};
// Simulated time for ROS 2 nodes (rosgraph_msgs/msg/Clock); "rt/clock" with ROS 2 naming.
inline constexpr Topic<rosgraph_msgs::msg::Clock> kClock{"clock", TopicQos::reliable()};

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}
template <std::size_t N>
constexpr bool all_distinct(const std::array<const char*, N>& names) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      if (same_name(names[i], names[j])) return false;
  return true;
}
}  // namespace detail

// One name, one type: no two declared topics share a name.
static_assert(detail::all_distinct(std::array<const char*, 10>{
                  kRunInfo.name, kVehicleAnnounce.name, kVehicleAssignment.name, kSensorReading.name, kVehicleState.name, kLcdpEvent.name,
                  kSourceDeclaration.name, kRunStatus.name, kPlumeSnapshot.name, kClock.name}),
              "two topics of the wire contract share a name");

}  // namespace plume::components::topics
