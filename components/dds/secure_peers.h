#pragma once
// What a secure participant knows about its peers, from Fast DDS's discovery
// and authentication callbacks: the partition each remote writer publishes
// in (under DDS Security a role may publish only in the partition named
// after it, and access control has checked that partition against the
// writer's signed permissions), and which remote participants failed to
// authenticate (said once each on stderr).
//
// With it the Fast DDS bus binds a sample to its sender: a VehicleAnnounce,
// VehicleState, LcdpEvent or SourceDeclaration counts only if its vehicle_id
// is the partition of the writer that sent it, so auv1's credentials cannot
// speak for auv2. Other samples carry no speaker and always count.

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "components/message_types.h"

namespace plume::components::dds {

class SecurePeers final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit SecurePeers(std::string identity) : identity_(std::move(identity)) {}

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  // False if `sample` (of type `ops`) speaks for a vehicle other than the
  // one `writer` may speak for; the first refusal per writer is logged.
  bool may_speak(const eprosima::fastrtps::rtps::GUID_t& writer, const TypeOps& ops, const void* sample) const;

  // This participant's own writers publish in its identity's partition and
  // are never discovered as remote ones.
  void set_local(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) { local_ = prefix; }

  // Samples refused by may_speak so far.
  std::uint64_t refused_samples() const;

 private:
  std::string identity_;
  eprosima::fastrtps::rtps::GuidPrefix_t local_;
  mutable std::mutex m_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> writer_partition_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> refused_participants_;
  mutable std::set<eprosima::fastrtps::rtps::GUID_t> refused_writers_;
  mutable std::uint64_t refused_samples_ = 0;
};

// The vehicle a sample speaks for (its vehicle_id), or nullptr for types
// that speak for no one.
const char* speaker_of(const TypeOps& ops, const void* sample);

}  // namespace plume::components::dds
