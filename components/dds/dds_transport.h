#pragma once
// Which Fast DDS transport profile a participant uses; shared by the bus and
// the participant pool (neither includes the other's header for it).

namespace plume::components {

enum class DdsTransport {
  kSharedMemory,  // profile plume_shm: all participants on one host (default)
  kUdp,           // profile plume_udp: UDPv4 only; several hosts, namespaces or vendors
};

}  // namespace plume::components
