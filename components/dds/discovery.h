#pragma once
// How a participant finds its peers. Fast DDS 2.9 announces itself only to
// the multicast address by default, so on a host or network without
// multicast (containers, many CI hosts, a loopback in `unshare -n`) a peer
// of another vendor is found only when its own periodic unicast
// announcement arrives — seconds late, or never for a short run. Every UDP
// participant therefore also announces by unicast to localhost and to each
// --peers host (the ports of participant ids 0..63 of the domain, RTPS
// 9.6.1.1), and keeps multicast for networks that have it. A Discovery
// Server (`fastdds discovery`, Debian's fastdds-tools) replaces both: every
// participant then discovers through it alone.

#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace plume::components::dds {

struct DdsDiscovery {
  // Hosts (names or IPv4 addresses) to announce to besides localhost; UDP only.
  std::vector<std::string> peers;
  // "HOST:PORT" of a Fast DDS Discovery Server (server id 0); empty: none.
  std::string server;
  // One text for the participant pool's key.
  std::string key() const;
};

// Throws std::invalid_argument naming the peer or server that cannot be
// resolved to an IPv4 address, or a port out of range.
void apply_discovery(const DdsDiscovery& discovery, eprosima::fastdds::dds::DomainParticipantQos& qos);

// "a,b,,c" -> {"a", "b", "c"}: the --peers list of the command line.
std::vector<std::string> split_peer_list(const std::string& text);

}  // namespace plume::components::dds
