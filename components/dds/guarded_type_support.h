#pragma once
// A generated type support that cannot be made to throw by what arrives on
// the wire. fastddsgen's deserialize() catches only
// fastcdr::exception::NotEnoughMemoryException; any other fastcdr exception —
// a boolean byte that is neither 0 nor 1 (BadParamException), found by
// fuzzing (tests/fuzz/fuzz_topic_cdr.cpp) — would escape Fast DDS's take and
// end the receiving process: one hostile sample would stop a world, a
// scorer or a vehicle. Here every fastcdr exception makes the sample
// undecodable (false), which Fast DDS treats as a sample that never arrived.

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace plume::components::dds {

template <class PubSubType>
class GuardedTypeSupport final : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace plume::components::dds
