#pragma once
// The Fast DDS bus: the same ports as the in-process bus, carried by Fast DDS
// 2.9 between processes and hosts. One DomainParticipant per process and
// domain, reused by every DdsBus on it (participant_pool.h). Handlers run one
// at a time, never two at once: with DdsDelivery::kWaitSet on the thread that
// calls spin_once(); with kTransportThread on Fast DDS's receive thread while
// the owner waits in spin_once() (dds_delivery.h, docs/dds_delivery.md). So a
// component is single-threaded in effect whichever bus it is on.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "components/bus.h"
#include "components/dds/discovery.h"
#include "components/dds/dds_delivery.h"
#include "components/dds/dds_transport.h"
#include "components/dds/security_properties.h"

namespace plume::components {

struct DdsBusOptions {
  std::uint32_t domain_id = 0;
  DdsTransport transport = DdsTransport::kSharedMemory;
  // ROS 2 mode: topics under "rt/", types under rmw's names and keyless
  // (dds/ros2_wire_type.h), so ROS 2 nodes can read and write them.
  bool ros2_naming = false;
  dds::DdsDiscovery discovery;  // unicast peers or a Discovery Server (UDP transport only)
  // DDS Security (off when security.dir is empty). The bus then publishes in
  // the partition named after its identity, which its permissions require
  // (a key's writer also in the key's partition), and reads every partition
  // (a key's reader only the key's: dds/key_partition.h).
  dds::DdsSecurity security;
  // kTransportThread: the thread that constructs the bus owns it and must be
  // the one that calls spin_once() and destroys it.
  DdsDelivery delivery = DdsDelivery::kWaitSet;
};

class DdsBus final : public Bus {
 public:
  explicit DdsBus(const DdsBusOptions& options);
  ~DdsBus() override;
  DdsBus(const DdsBus&) = delete;
  DdsBus& operator=(const DdsBus&) = delete;

  std::size_t spin_once(std::chrono::microseconds max_wait) override;
  void set_after_delivery(std::function<void()> after) override;
  bool acknowledged() const override;
  std::string_view kind() const override { return "dds"; }

  // Peers' endpoints Fast DDS refused to match, one message per topic and
  // policy (dds/qos_mismatch.h): e.g. a writer that offers XCDR2 only.
  std::vector<std::string> qos_mismatches() const;

  // The name a logical topic has on the wire (with the ROS 2 prefix if asked).
  std::string wire_topic_name(const std::string& topic) const;

  struct Impl;

 protected:
  std::shared_ptr<detail::WriterImpl> make_writer(const std::string& topic, const TypeOps& ops,
                                                  const TopicQos& qos, const std::string& key) override;
  std::shared_ptr<detail::ReaderImpl> make_reader(const std::string& topic, const TypeOps& ops,
                                                  const TopicQos& qos, const std::string& key,
                                                  detail::ErasedHandler handler) override;

 private:
  DdsBusOptions options_;
  std::shared_ptr<Impl> impl_;
};

}  // namespace plume::components
