#include "components/dds/qos_mismatch.h"

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <cstdio>

namespace plume::components::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
std::string representation_names(const std::vector<std::int16_t>& ids) {
  std::string s;
  for (const auto id : ids) {
    const char* name = id == fdds::XCDR_DATA_REPRESENTATION    ? "XCDR1"
                       : id == fdds::XCDR2_DATA_REPRESENTATION ? "XCDR2"
                       : id == fdds::XML_DATA_REPRESENTATION   ? "XML"
                                                               : "unknown";
    s += (s.empty() ? "" : ", ") + std::string(name);
  }
  return s;
}

std::vector<std::int16_t> ids_of(const fdds::DataRepresentationQosPolicy& p) {
  return std::vector<std::int16_t>(p.m_value.begin(), p.m_value.end());
}
}  // namespace

bool speaks_xcdr1(const std::vector<std::int16_t>& r) {
  return r.empty() || std::find(r.begin(), r.end(), std::int16_t{fdds::XCDR_DATA_REPRESENTATION}) != r.end();
}

std::string representation_mismatch_message(const std::string& topic, bool peer_is_writer,
                                            const std::vector<std::int16_t>& offered) {
  return topic + ": a peer's " + (peer_is_writer ? "writer offers" : "reader accepts") + " data representation " +
         representation_names(offered) + " only; Fast DDS 2.9 " + (peer_is_writer ? "reads" : "writes") +
         " XCDR1 only, so no sample can pass (set the peer's " + (peer_is_writer ? "writers" : "readers") +
         " to XCDR1, idl/README.md)";
}

void QosMismatchReport::note(const std::string& topic, bool peer_is_writer, const std::vector<std::int16_t>& offered) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!said_.insert(topic + (peer_is_writer ? "/w" : "/r")).second) return;
  messages_.push_back(representation_mismatch_message(topic, peer_is_writer, offered));
  std::fprintf(stderr, "plume: %s\n", messages_.back().c_str());
}

void QosMismatchReport::on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const auto ids = ids_of(info.info.m_qos.representation);
  if (!speaks_xcdr1(ids)) note(info.info.topicName().to_string(), true, ids);
}

void QosMismatchReport::on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
  const auto ids = ids_of(info.info.m_qos.representation);
  if (!speaks_xcdr1(ids)) note(info.info.topicName().to_string(), false, ids);
}

std::vector<std::string> QosMismatchReport::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

}  // namespace plume::components::dds
