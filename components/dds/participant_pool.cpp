#include "components/dds/participant_pool.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <tuple>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <utility>

#include "components/dds/embedded_profiles.h"
#include "components/dds/qos_mismatch.h"
#include "components/dds/secure_peers.h"

namespace plume::components::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {
std::mutex& pool_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void load_profiles_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    const char* file = std::getenv("PLUME_DDS_PROFILES");
    const auto rc = (file && *file) ? factory->load_XML_profiles_file(file)
                                    : factory->load_XML_profiles_string(
                                          kEmbeddedProfiles, sizeof(kEmbeddedProfiles) - 1);
    if (rc != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("cannot load Fast DDS profiles from ") +
                               (file && *file ? file : "the embedded plume_profiles.xml"));
    }
  });
}

fdds::DomainParticipant& participant_for(std::uint32_t domain_id, DdsTransport transport,
                                         const DdsSecurity& security, const DdsDiscovery& discovery) {
  load_profiles_once();
  std::lock_guard<std::mutex> lock(pool_mutex());
  using Key = std::tuple<std::uint32_t, DdsTransport, std::string, std::string, std::string>;
  static std::map<Key, fdds::DomainParticipant*> pool;
  const bool udp = transport == DdsTransport::kUdp;
  auto& slot = pool[Key{domain_id, transport, security.dir, security.identity, udp ? discovery.key() : ""}];
  if (!slot) {
    const char* profile = transport == DdsTransport::kUdp ? "plume_udp" : "plume_shm";
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("no Fast DDS participant profile ") + profile);
    }
    if (udp) apply_discovery(discovery, qos);
    // Never deleted: the participant lives until the process ends and Fast
    // DDS's threads may call its listener until then, exit handlers included.
    fdds::DomainParticipantListener* listener = new QosMismatchReport();
    if (security.enabled()) {
      add_security_properties(security, qos.properties());
      delete listener;
      listener = new SecurePeers(security.identity);
    }
    // Mask none: discovery and authentication callbacks are not masked, and
    // data-available events must stay with the readers' WaitSet.
    slot = factory->create_participant(domain_id, qos, listener, fdds::StatusMask::none());
    if (!slot) {
      throw std::runtime_error("cannot create a Fast DDS participant on domain " + std::to_string(domain_id) +
                               " with profile " + profile +
                               (security.enabled() ? " and the credentials of '" + security.identity + "' in " +
                                                         security.dir
                                                   : std::string()));
    }
    if (security.enabled()) static_cast<SecurePeers*>(listener)->set_local(slot->guid().guidPrefix);
  }
  return *slot;
}

}  // namespace plume::components::dds
