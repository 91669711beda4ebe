#pragma once
// One DomainParticipant per (domain, transport, discovery) per process, created on first
// use and kept for the life of the process: Fast DDS 2.9 never reuses
// participant ids inside a process, so creating one per run would run out.
// With DDS Security the identity is part of the key: one participant per
// (domain, transport, credentials) and a process normally has one identity.
// A secure participant's listener is a SecurePeers (secure_peers.h).

#include <cstdint>

#include "components/dds/dds_transport.h"
#include "components/dds/discovery.h"
#include "components/dds/security_properties.h"

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace plume::components::dds {

// Loads the project's XML profiles (once per process): the file named by
// PLUME_DDS_PROFILES if set, else the copy embedded at build time.
void load_profiles_once();

// Throws std::runtime_error naming the file and the reason if `security`
// names credentials that cannot be used (security_properties.h), and
// std::invalid_argument if `discovery` names a peer that does not resolve.
// `discovery` applies to UDP only (shared memory needs no peers).
eprosima::fastdds::dds::DomainParticipant& participant_for(std::uint32_t domain_id, DdsTransport transport,
                                                           const DdsSecurity& security = {},
                                                           const DdsDiscovery& discovery = {});

}  // namespace plume::components::dds
