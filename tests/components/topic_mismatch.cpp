// Compiled by the build, not run: a port whose type disagrees with its topic
// must not compile. Without PLUME_MISMATCH this is the control and builds
// with the suite; tests/components/CMakeLists.txt compiles each mismatch and
// expects the compiler to refuse it.
#include "components/inprocess_bus.h"
#include "components/topics.h"

namespace msg = plume_msgs::msg;
namespace topics = plume::components::topics;

void ports(plume::components::Bus& bus) {
#if !defined(PLUME_MISMATCH)
  plume::components::Publisher<msg::SensorReading> out = bus.advertise(topics::kSensorReading);
  auto in = bus.subscribe(topics::kSensorReading, [](const msg::SensorReading&) {});
#elif PLUME_MISMATCH == 1
  // A reader of SensorReading with a handler for VehicleState.
  auto in = bus.subscribe(topics::kSensorReading, [](const msg::VehicleState&) {});
#elif PLUME_MISMATCH == 2
  // A VehicleState writer on the SensorReading topic.
  plume::components::Publisher<msg::VehicleState> out = bus.advertise(topics::kSensorReading);
#endif
}
