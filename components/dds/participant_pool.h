#pragma once
// One DomainParticipant per (domain, transport) per process, created on first
// use and kept for the life of the process: Fast DDS 2.9 never reuses
// participant ids inside a process, so creating one per run would run out.

#include <cstdint>

#include "components/dds/dds_transport.h"

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace plume::components::dds {

// Loads the project's XML profiles (once per process): the file named by
// PLUME_DDS_PROFILES if set, else the copy embedded at build time.
void load_profiles_once();

eprosima::fastdds::dds::DomainParticipant& participant_for(std::uint32_t domain_id,
                                                           DdsTransport transport);

}  // namespace plume::components::dds
