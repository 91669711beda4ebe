#include "components/dds/discovery.h"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>

#include <stdexcept>

namespace plume::components::dds {

namespace {

namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::rtps::IPLocator;

// The first IPv4 address of `host` (an address is its own).
std::string ipv4_of(const std::string& host, const char* what) {
  if (IPLocator::isIPv4(host)) return host;
  const auto resolved = IPLocator::resolveNameDNS(host);
  if (resolved.first.empty()) {
    throw std::invalid_argument(std::string(what) + " '" + host + "': cannot resolve it to an IPv4 address");
  }
  return *resolved.first.begin();
}

rtps::Locator_t udp_locator(const std::string& address, std::uint32_t port = 0) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(l, address);
  l.port = port;
  return l;
}

}  // namespace

std::string DdsDiscovery::key() const {
  std::string k = server + "|";
  for (const auto& p : peers) k += p + ",";
  return k;
}

std::vector<std::string> split_peer_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text + ",") {
    if (c != ',') {
      item += c;
    } else if (!item.empty()) {
      out.push_back(item);
      item.clear();
    }
  }
  return out;
}

void apply_discovery(const DdsDiscovery& d, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  if (!d.server.empty()) {
    const auto colon = d.server.rfind(':');
    if (colon == std::string::npos || colon == 0) {
      throw std::invalid_argument("discovery server '" + d.server + "': expected HOST:PORT");
    }
    std::size_t used = 0;
    unsigned long port = 0;
    try {
      port = std::stoul(d.server.substr(colon + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != d.server.size() - colon - 1 || port == 0 || port > 65535) {
      throw std::invalid_argument("discovery server '" + d.server + "': expected a port in 1..65535 after ':'");
    }
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    // `fastdds discovery -i 0`: the server's GUID prefix follows from its id.
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(
        udp_locator(ipv4_of(d.server.substr(0, colon), "discovery server"), static_cast<std::uint32_t>(port)));
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
    return;
  }
  // Port 0: Fast DDS fills in the domain's well-known unicast ports of
  // participant ids 0..maxInitialPeersRange (plume_udp: 64).
  builtin.initialPeersList.push_back(udp_locator("127.0.0.1"));
  for (const auto& p : d.peers) builtin.initialPeersList.push_back(udp_locator(ipv4_of(p, "peer")));
  // Replacing the default initial peers drops the multicast one; keep it.
  builtin.initialPeersList.push_back(udp_locator("239.255.0.1"));
}

}  // namespace plume::components::dds
