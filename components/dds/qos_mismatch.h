#pragma once
// A peer endpoint that can never exchange data with this participant is
// otherwise silent: the world waits for a vehicle it never hears, the scorer
// exits "nothing heard". The commonest case across vendors is a writer that
// offers XCDR2 only (Cyclone DDS with data representation XCDR2): Fast DDS
// 2.9 reads and writes XCDR1 alone, and its own matching does not check the
// representation (the peer refuses to match, Fast DDS says nothing). This
// participant listener looks at every discovered endpoint's data
// representation and says each mismatch once per topic on stderr, naming
// the topic, and keeps it for DdsBus::qos_mismatches().

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace plume::components::dds {

// "plume/vehicle_state: a peer's writer offers data representation XCDR2
// only; Fast DDS 2.9 reads XCDR1 only (set the peer's writers to XCDR1,
// idl/README.md)" — or the same for a peer reader that accepts no XCDR1.
std::string representation_mismatch_message(const std::string& topic, bool peer_is_writer,
                                            const std::vector<std::int16_t>& offered);

// Whether an endpoint with this data representation list (empty: the
// default, XCDR1) can talk XCDR1, all Fast DDS 2.9 can.
bool speaks_xcdr1(const std::vector<std::int16_t>& representations);

class QosMismatchReport : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  // Every distinct mismatch so far (Fast DDS calls from its own threads).
  std::vector<std::string> messages() const;

 private:
  void note(const std::string& topic, bool peer_is_writer, const std::vector<std::int16_t>& offered);
  mutable std::mutex mutex_;
  std::set<std::string> said_;
  std::vector<std::string> messages_;
};

}  // namespace plume::components::dds
