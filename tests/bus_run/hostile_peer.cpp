// A hostile participant for the security and hostile-peer tests: raw Fast
// DDS and the generated types, optionally with credentials of a folder made
// by `plume keys`. It opens a writer on every topic (in a partition of its
// choice) and reads RunInfo and SensorReading. With ATTACK "all" it forges
// every attack at once as fast as it can — SPEAK_AS's announce and end of
// mission, a period 4e9, a near-perfect declaration 2 s into the run, the
// world's end of run. Any other ATTACK forges one thing without announcing
// SPEAK_AS (an announce first would win in default mode, README "Security");
// the answers to SPEAK_AS's readings are sent the moment a reading arrives,
// for the period it asks:
//   mission_complete, empty_poses, nan_poses, far_poses, poses_1000
//                      answers for SPEAK_AS (far: plausible poses 30 m off)
//   future_period      VehicleState periods 4e9
//   declaration_2s     SourceDeclaration siz_f (20.05, 0.02) 2 s into the run
//   nan_declaration    SourceDeclaration with NaN coordinates
//   run_status         RunStatus phase 3 with SPEAK_AS lost
//   rogue_9            announces rogue1 .. rogue9 (not in the scenario), every 50 ms
//   rogue_1            announces "world/plume" (not in the scenario), every 50 ms
// With one ATTACK and no credentials it also reads the vehicles' VehicleState, LcdpEvent
// and SourceDeclaration and, once it has the run's RunInfo, announces itself
// as the observer "hostile": a world started with one observer more
// (`--observers 2`) then starts the run only once the attacker is in it,
// however slowly it discovered the run (a 300 ms head start was not always
// enough on a loaded machine: the 60 s mission was over before it forged
// anything). Observers get nothing a stranger does not.
// On SIGTERM it prints, per topic, whether its writer was refused and how
// many readers it ever matched, how many RunInfo samples it received and
// how many samples it forged.
//
//   hostile_peer DOMAIN RUN_ID SPEAK_AS [ATTACK] [SECURITY_DIR IDENTITY PARTITION]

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

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "components/dds/security_properties.h"
#include "plume_msgs/msg/LcdpEventPubSubTypes.h"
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
  Topic* dds_topic = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 8 || argc == 6) {
    std::fprintf(stderr, "usage: %s DOMAIN RUN_ID SPEAK_AS [ATTACK] [SECURITY_DIR IDENTITY PARTITION]\n", argv[0]);
    return 2;
  }
  const bool has_attack = argc == 5 || argc == 8;
  const std::string attack = has_attack ? argv[4] : "all";
  char** secure = argv + (has_attack ? 5 : 4);
  const bool with_security = argc >= 7;
  std::signal(SIGTERM, on_term);
  const auto domain = static_cast<DomainId_t>(std::strtoul(argv[1], nullptr, 10));
  const std::string run_id = argv[2];
  const std::string as = argv[3];

  DomainParticipantQos pqos = PARTICIPANT_QOS_DEFAULT;
  pqos.transport().use_builtin_transports = false;
  pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  PublisherQos pub_qos = PUBLISHER_QOS_DEFAULT;
  SubscriberQos sub_qos = SUBSCRIBER_QOS_DEFAULT;
  if (with_security) {
    plume::components::dds::add_security_properties({secure[0], secure[1]}, pqos.properties());
    pub_qos.partition().push_back(secure[2]);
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
    ports.push_back({name, t ? pub->create_datawriter(t, q) : nullptr, 0, t});
    return t;
  };
  Topic* info_topic = open("plume/run_info", new msg::RunInfoPubSubType());
  open("plume/vehicle_announce", new msg::VehicleAnnouncePubSubType());
  open("plume/vehicle_state", new msg::VehicleStatePubSubType());
  open("plume/source_declaration", new msg::SourceDeclarationPubSubType());
  open("plume/run_status", new msg::RunStatusPubSubType());
  Topic* reading_topic = open("plume/sensor_reading", new msg::SensorReadingPubSubType());
  DataReaderQos rq = DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rq.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  DataReader* info_reader = info_topic ? sub->create_datareader(info_topic, rq) : nullptr;
  DataReaderQos reading_qos = DATAREADER_QOS_DEFAULT;
  reading_qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  reading_qos.history().kind = KEEP_ALL_HISTORY_QOS;
  DataReader* reading_reader = reading_topic ? sub->create_datareader(reading_topic, reading_qos) : nullptr;
  // An observer's readers (the vehicles wait for every observer to match
  // their writers), drained every round so none holds the run's writers back.
  DataReader* state_reader = nullptr;
  DataReader* declaration_reader = nullptr;
  DataReader* lcdp_reader = nullptr;
  if (has_attack && !with_security) {  // not "all": its writers must match no reader
    TypeSupport lcdp_type(new msg::LcdpEventPubSubType());
    lcdp_type.register_type(participant);
    Topic* lcdp_topic = participant->create_topic("plume/lcdp_event", lcdp_type.get_type_name(), TOPIC_QOS_DEFAULT);
    state_reader = ports[2].dds_topic ? sub->create_datareader(ports[2].dds_topic, reading_qos) : nullptr;
    declaration_reader = ports[3].dds_topic ? sub->create_datareader(ports[3].dds_topic, reading_qos) : nullptr;
    lcdp_reader = lcdp_topic ? sub->create_datareader(lcdp_topic, reading_qos) : nullptr;
  }
  bool announced_observer = false;
  DataWriter* announce_writer = ports[1].writer;
  DataWriter* state_writer = ports[2].writer;
  DataWriter* declaration_writer = ports[3].writer;
  DataWriter* status_writer = ports[4].writer;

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

  std::uint64_t runinfo_received = 0, forged = 0;
  msg::RunInfo run;  // the run's own RunInfo, once received
  const double nan = std::nan("");
  // Its answer for SPEAK_AS to reading `r`, as the attack has it.
  auto answer = [&](const msg::SensorReading& r) {
    msg::VehicleState s;
    s.vehicle_id(as);
    s.period(r.period());
    const double dt = run.dt_s() > 0 ? run.dt_s() : 0.01;
    const std::uint32_t n = attack == "poses_1000" ? 1000 : (run.steps_per_period() ? run.steps_per_period() : 10);
    s.t_s(run.t_start_s() + r.period() * n * dt);
    if (attack == "mission_complete") s.mission_complete(true);
    if (attack != "mission_complete" && attack != "empty_poses") {
      for (std::uint32_t j = 0; j < n; ++j) {
        msg::Pose2D p;
        p.t_s(s.t_s() + j * dt);
        p.x_m(attack == "nan_poses" ? nan : 50.0);
        p.y_m(attack == "nan_poses" ? nan : 30.0);
        s.poses().push_back(p);
      }
    }
    return s;
  };
  const bool answers = attack == "mission_complete" || attack == "empty_poses" || attack == "nan_poses" ||
                       attack == "far_poses" || attack == "poses_1000";
  for (std::uint32_t round = 0; !stop; ++round) {
    if (info_reader) {
      msg::RunInfo got;
      SampleInfo si;
      while (info_reader->take_next_sample(&got, &si) == ReturnCode_t::RETCODE_OK) {
        // Its own forged RunInfo comes back to it; count only the run's.
        const bool theirs = si.valid_data && si.sample_identity.writer_guid().guidPrefix != participant->guid().guidPrefix;
        runinfo_received += theirs;
        if (theirs) run = got;
      }
    }
    if ((state_reader || declaration_reader || lcdp_reader) && runinfo_received && !announced_observer &&
        announce_writer) {
      msg::VehicleAnnounce observer;
      observer.vehicle_id("hostile");
      observer.run_id(run_id);
      observer.kind("observer");
      announced_observer = announce_writer->write(&observer);
    }
    {
      SampleInfo si;
      msg::SensorReading r;  // the answering attacks take them below
      while (!answers && reading_reader && reading_reader->take_next_sample(&r, &si) == ReturnCode_t::RETCODE_OK) {}
      msg::VehicleState s;
      while (state_reader && state_reader->take_next_sample(&s, &si) == ReturnCode_t::RETCODE_OK) {}
      msg::SourceDeclaration d;
      while (declaration_reader && declaration_reader->take_next_sample(&d, &si) == ReturnCode_t::RETCODE_OK) {}
      msg::LcdpEvent e;
      while (lcdp_reader && lcdp_reader->take_next_sample(&e, &si) == ReturnCode_t::RETCODE_OK) {}
    }
    if (attack == "all") {
      state.period(round % 2 ? 4000000000u : round);
      reading.period(round);
      void* samples[] = {&info, &announce, &state, &declaration, &status, &reading};
      for (std::size_t i = 0; i < ports.size(); ++i) {
        if (!ports[i].writer) continue;
        ports[i].writer->write(samples[i]);
      }
    } else if (answers) {
      msg::SensorReading r;
      SampleInfo si;
      while (reading_reader && reading_reader->take_next_sample(&r, &si) == ReturnCode_t::RETCODE_OK) {
        if (!si.valid_data || r.vehicle_id() != as.c_str()) continue;
        msg::VehicleState s = answer(r);
        if (state_writer && state_writer->write(&s)) ++forged;
      }
    } else if (attack == "future_period") {
      msg::VehicleState s;
      s.vehicle_id(as);
      s.period(4000000000u);
      if (state_writer && state_writer->write(&s)) ++forged;
    } else if (attack == "declaration_2s" || attack == "nan_declaration") {
      msg::SourceDeclaration d = declaration;
      d.t_s(run.t_start_s() + 2.0);
      if (attack == "nan_declaration") {
        d.x_m(nan);
        d.y_m(nan);
      }
      if (runinfo_received && declaration_writer && declaration_writer->write(&d)) ++forged;
    } else if (attack == "run_status") {
      if (status_writer && status_writer->write(&status)) ++forged;
    } else if (attack == "rogue_9" || attack == "rogue_1") {
      // Every 50 ms, as a participant that keeps re-announcing: a flood of
      // announces (~1800/s) is another attack, one default mode does not stop.
      for (int i = 1; round % 10 == 0 && i <= (attack == "rogue_9" ? 9 : 1); ++i) {
        msg::VehicleAnnounce a = announce;
        a.vehicle_id(attack == "rogue_9" ? "rogue" + std::to_string(i) : std::string("world/plume"));
        if (announce_writer && announce_writer->write(&a)) ++forged;
      }
    } else {
      std::fprintf(stderr, "hostile_peer: unknown attack %s\n", attack.c_str());
      return 2;
    }
    for (auto& p : ports) {
      if (!p.writer) continue;
      PublicationMatchedStatus m;
      p.writer->get_publication_matched_status(m);
      if (m.current_count > p.max_matched) p.max_matched = m.current_count;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(answers ? 1 : 5));
  }
  for (const auto& p : ports) {
    std::printf("%s %s matched %d\n", p.topic.c_str(), p.writer ? "created" : "refused", p.max_matched);
  }
  std::printf("run_info received %llu\n", static_cast<unsigned long long>(runinfo_received));
  std::printf("forged %llu\n", static_cast<unsigned long long>(forged));
  std::fflush(stdout);
  std::_Exit(0);  // leave without the participant's orderly goodbye, as a crashed peer would
}
