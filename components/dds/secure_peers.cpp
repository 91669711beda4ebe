#include "components/dds/secure_peers.h"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <typeindex>

#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleState.h"

namespace plume::components::dds {

namespace rtps = eprosima::fastrtps::rtps;
namespace msg = plume_msgs::msg;

namespace {
template <class T>
std::string text(const T& v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

const char* speaker_of(const TypeOps& ops, const void* sample) {
  if (ops.type == typeid(msg::VehicleState)) return static_cast<const msg::VehicleState*>(sample)->vehicle_id().c_str();
  if (ops.type == typeid(msg::LcdpEvent)) return static_cast<const msg::LcdpEvent*>(sample)->vehicle_id().c_str();
  if (ops.type == typeid(msg::SourceDeclaration)) {
    return static_cast<const msg::SourceDeclaration*>(sample)->vehicle_id().c_str();
  }
  if (ops.type == typeid(msg::VehicleAnnounce)) {
    return static_cast<const msg::VehicleAnnounce*>(sample)->vehicle_id().c_str();
  }
  return nullptr;
}

void SecurePeers::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  std::lock_guard<std::mutex> lock(m_);
  const rtps::GUID_t guid = info.info.guid();
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    writer_partition_.erase(guid);
    return;
  }
  const auto names = info.info.m_qos.m_partition.names();
  // One partition per writer: a writer in several could claim several ids.
  if (names.size() == 1) {
    writer_partition_[guid] = names.front();
  } else {
    writer_partition_.erase(guid);
  }
}

void SecurePeers::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                              rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
  std::lock_guard<std::mutex> lock(m_);
  if (refused_participants_.insert(info.guid.guidPrefix).second) {
    std::fprintf(stderr, "plume %s: refused participant %s: it did not authenticate with this run's CA\n",
                 identity_.c_str(), text(info.guid.guidPrefix).c_str());
  }
}

bool SecurePeers::may_speak(const rtps::GUID_t& writer, const TypeOps& ops, const void* sample) const {
  const char* speaker = speaker_of(ops, sample);
  if (!speaker) return true;
  if (writer.guidPrefix == local_) return identity_ == speaker;
  std::lock_guard<std::mutex> lock(m_);
  const auto it = writer_partition_.find(writer);
  if (it != writer_partition_.end() && it->second == speaker) return true;
  ++refused_samples_;
  if (refused_writers_.insert(writer).second) {
    std::fprintf(stderr, "plume %s: ignoring %s for '%s' from writer %s, which may speak only for '%s'\n",
                 identity_.c_str(), ops.type_name, speaker, text(writer).c_str(),
                 it == writer_partition_.end() ? "(no one: unknown writer or several partitions)" : it->second.c_str());
  }
  return false;
}

std::uint64_t SecurePeers::refused_samples() const {
  std::lock_guard<std::mutex> lock(m_);
  return refused_samples_;
}

}  // namespace plume::components::dds
