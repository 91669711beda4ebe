#pragma once
// The run phases of RunStatus.phase are IDL constants
// (RunStatus_Constants::PHASE_*, idl/plume_msgs/msg/RunStatus.idl); this is
// the one reading of them every participant shares: has the run ended?

#include <cstdint>

#include "plume_msgs/msg/RunStatus.h"

namespace plume::components {

// Finished or aborted: every participant leaves.
constexpr bool run_ended(std::uint8_t phase) {
  namespace phases = plume_msgs::msg::RunStatus_Constants;
  return phase == phases::PHASE_FINISHED || phase == phases::PHASE_ABORTED;
}

}  // namespace plume::components
