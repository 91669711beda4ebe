#pragma once
// Which thread runs a Fast DDS bus's handlers; shared by the bus and the
// commands that choose it (components/dds/dds_bus.h says what each keeps).

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace plume::components {

enum class DdsDelivery {
  // Fast DDS's receive thread wakes the bus's WaitSet and the owner thread
  // runs the handlers in spin_once(): two wake-ups per sample.
  kWaitSet,
  // The receive thread itself takes the samples and runs the handlers and the
  // executor's after-delivery step while the owner thread waits in
  // spin_once(): one wake-up per sample. Still one thread at a time.
  kTransportThread,
};

// PLUME_DDS_DELIVERY=waitset|transport chooses the mode of the processes that
// take it from here (plume world / vehicle / score, the test peer), children
// included; unset or empty: `fallback`.
inline DdsDelivery dds_delivery_from_environment(DdsDelivery fallback) {
  const char* v = std::getenv("PLUME_DDS_DELIVERY");
  if (!v || !*v) return fallback;
  const std::string value(v);
  if (value == "waitset") return DdsDelivery::kWaitSet;
  if (value == "transport") return DdsDelivery::kTransportThread;
  throw std::invalid_argument("PLUME_DDS_DELIVERY: expected 'waitset' or 'transport', found '" + value + "'");
}

}  // namespace plume::components
