// A hostile participant for the security tests: raw Fast DDS and the
// generated types, optionally with credentials of a folder made by
// `plume keys`. It opens a writer on every topic (in a partition of its
// choice), forges the attacks as fast as it can — a vehicle's end of
// mission, a period 4e9, a near-perfect declaration 2 s into the run, the
// world's end of run — and reads RunInfo. On SIGTERM it prints, per topic,
// whether its writer was refused and how many readers it ever matched, and
// how many RunInfo samples it received.
//
//   hostile_peer DOMAIN RUN_ID SPEAK_AS [SECURITY_DIR IDENTITY PARTITION]

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "components/dds/security_properties.h"
#include "plume_msgs/msg/RunInfoPubSubTypes.h"
#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/SourceDeclarationPubSubTypes.h"
#include "plume_msgs/msg/VehicleAnnouncePubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"

using namespace eprosima::fastdds::dds;
namespace msg = plume_msgs::msg;

namespace {

volatile std::sig_atomic_t stop = 0;
void on_term(int) { stop = 1; }

struct Port {
  std::string topic;
  DataWriter* writer = nullptr;
  int max_matched = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 7) {
    std::fprintf(stderr, "usage: %s DOMAIN RUN_ID SPEAK_AS [SECURITY_DIR IDENTITY PARTITION]\n", argv[0]);
    return 2;
  }
  std::signal(SIGTERM, on_term);
  const auto domain = static_cast<DomainId_t>(std::strtoul(argv[1], nullptr, 10));
  const std::string run_id = argv[2];
  const std::string as = argv[3];

  DomainParticipantQos pqos = PARTICIPANT_QOS_DEFAULT;
  pqos.transport().use_builtin_transports = false;
  pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  PublisherQos pub_qos = PUBLISHER_QOS_DEFAULT;
  SubscriberQos sub_qos = SUBSCRIBER_QOS_DEFAULT;
  if (argc == 7) {
    plume::components::dds::add_security_properties({argv[4], argv[5]}, pqos.properties());
    pub_qos.partition().push_back(argv[6]);
    sub_qos.partition().push_back("*");
  }
  auto* participant = DomainParticipantFactory::get_instance()->create_participant(domain, pqos);
  if (!participant) {
    std::fprintf(stderr, "hostile_peer: no participant\n");
    return 1;
  }
  auto* pub = participant->create_publisher(pub_qos);
  auto* sub = participant->create_subscriber(sub_qos);

  std::vector<Port> ports;
  auto open = [&](const char* name, TopicDataType* type) {
    TypeSupport ts(type);
    ts.register_type(participant);
    Topic* t = participant->create_topic(name, ts.get_type_name(), TOPIC_QOS_DEFAULT);
    DataWriterQos q = DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = RELIABLE_RELIABILITY_QOS;
    ports.push_back({name, t ? pub->create_datawriter(t, q) : nullptr, 0});
    return t;
  };
  Topic* info_topic = open("plume/run_info", new msg::RunInfoPubSubType());
  open("plume/vehicle_announce", new msg::VehicleAnnouncePubSubType());
  open("plume/vehicle_state", new msg::VehicleStatePubSubType());
  open("plume/source_declaration", new msg::SourceDeclarationPubSubType());
  open("plume/run_status", new msg::RunStatusPubSubType());
  open("plume/sensor_reading", new msg::SensorReadingPubSubType());
  DataReaderQos rq = DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rq.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  DataReader* info_reader = info_topic ? sub->create_datareader(info_topic, rq) : nullptr;

  msg::VehicleAnnounce announce;
  announce.vehicle_id(as);
  announce.run_id(run_id);
  announce.kind("native");
  announce.home_x_m(80.0);
  announce.home_y_m(-30.0);
  msg::VehicleState state;
  state.vehicle_id(as);
  state.mission_complete(true);
  msg::SourceDeclaration declaration;
  declaration.vehicle_id(as);
  declaration.declarator("siz_f");
  declaration.t_s(22.0);
  declaration.x_m(20.05);
  declaration.y_m(0.02);
  declaration.lcdps_used(7);
  msg::RunStatus status;
  status.run_id(run_id);
  status.phase(3);
  status.lost_vehicle_ids().push_back(as);
  msg::SensorReading reading;
  reading.vehicle_id(as);
  msg::RunInfo info;
  info.run_id(run_id);

  std::uint64_t runinfo_received = 0;
  for (std::uint32_t round = 0; !stop; ++round) {
    state.period(round % 2 ? 4000000000u : round);
    reading.period(round);
    void* samples[] = {&info, &announce, &state, &declaration, &status, &reading};
    for (std::size_t i = 0; i < ports.size(); ++i) {
      if (!ports[i].writer) continue;
      ports[i].writer->write(samples[i]);
      PublicationMatchedStatus m;
      ports[i].writer->get_publication_matched_status(m);
      if (m.current_count > ports[i].max_matched) ports[i].max_matched = m.current_count;
    }
    if (info_reader) {
      msg::RunInfo got;
      SampleInfo si;
      while (info_reader->take_next_sample(&got, &si) == ReturnCode_t::RETCODE_OK) {
        // Its own forged RunInfo comes back to it; count only the run's.
        runinfo_received += si.valid_data && si.sample_identity.writer_guid().guidPrefix != participant->guid().guidPrefix;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (const auto& p : ports) {
    std::printf("%s %s matched %d\n", p.topic.c_str(), p.writer ? "created" : "refused", p.max_matched);
  }
  std::printf("run_info received %llu\n", static_cast<unsigned long long>(runinfo_received));
  std::fflush(stdout);
  std::_Exit(0);  // leave without the participant's orderly goodbye, as a crashed peer would
}
