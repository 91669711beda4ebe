// A foreign vehicle: what someone with only the IDL (idl/README.md) writes to
// join a plume-swarm run. It uses the generated types and the raw Fast DDS
// API — nothing of the framework — and flies a simple kinematic surge-and-cast
// strategy of its own:
//   * a unicycle at 1.5 m/s (or its assigned speed limit, if lower), turning at most 30 deg/s;
//   * detecting: head up-flow (against the measured flow);
//   * lost contact: cast across the flow, widening, until the next detection;
//   * after 40 detections it declares the most up-flow detection point so far
//     ("upflow_hit") and then drifts home.
//
//   foreign_vehicle DOMAIN_ID VEHICLE_ID [SECURITY_DIR]
//
// It needs nothing else: its home, speed limit and run come from its
// VehicleAssignment (plume/vehicle_assignment, latched, keyed by id), the
// run's timing and area from RunInfo.
//
// SECURITY_DIR: a credentials folder from `plume keys` that holds an identity
// for VEHICLE_ID; the vehicle then joins a secure run (DDS Security, the
// README's "Security"): it sets the built-in plugins' properties and
// publishes in the partition named after its id, as its permissions require.
// Either way it reads its SensorReadings in the partition "plume/key/<id>".
//
// Exits 0 when the world reports the end of the run (RunStatus phase
// PHASE_FINISHED or PHASE_ABORTED).

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "plume_msgs/msg/RunInfoPubSubTypes.h"
#include "plume_msgs/msg/RunStatusPubSubTypes.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/SourceDeclarationPubSubTypes.h"
#include "plume_msgs/msg/VehicleAnnouncePubSubTypes.h"
#include "plume_msgs/msg/VehicleAssignmentPubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"

using namespace eprosima::fastdds::dds;
namespace msg = plume_msgs::msg;
namespace phases = msg::RunStatus_Constants;
namespace modes = msg::VehicleState_Constants;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpeedMps = 1.5;
constexpr double kMaxTurnRadps = 30.0 * kPi / 180.0;

double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

// QoS as idl/README.md states it: reliable everywhere; RunInfo, RunStatus and
// VehicleAnnounce transient-local with depth 1; the rest volatile.
DataWriterQos writer_qos(bool latched) {
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = latched ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = latched ? 1 : 32;
  return q;
}

DataReaderQos reader_qos(bool latched) {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = latched ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = latched ? KEEP_LAST_HISTORY_QOS : KEEP_ALL_HISTORY_QOS;
  q.history().depth = 1;
  return q;
}

struct Strategy {
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;  // from the VehicleAssignment before the first period
  double home_x_m = 0.0, home_y_m = 0.0;
  double last_hit_t_s = -1e9;
  int hits = 0;
  bool declared = false;
  double best_x_m = 0.0, best_y_m = 0.0, best_upflow_m = -1e18;
  double flow_u_mps = 1.0, flow_v_mps = 0.0;
  double cast_sign = 1.0;

  // The heading to steer for the coming period.
  double goal_heading(double t_s) const {
    const double upflow = std::atan2(-flow_v_mps, -flow_u_mps);
    if (declared) return std::atan2(home_y_m - y_m, home_x_m - x_m);
    const double since = t_s - last_hit_t_s;
    if (since < 1.0) return upflow;                    // surge
    return wrap(upflow + cast_sign * kPi / 2.0);        // cast across the flow
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID VEHICLE_ID [SECURITY_DIR]\n", argv[0]);
    return 2;
  }
  const auto domain = static_cast<DomainId_t>(std::strtoul(argv[1], nullptr, 10));
  const std::string id = argv[2];
  const bool secure = argc > 3;
  std::string run_id;  // from the assignment
  Strategy s;

  // Fast DDS's defaults: shared memory and UDPv4, so it meets plume runs on
  // shared memory (plume_shm, the default) and on UDP (plume_udp, which
  // external-vehicle runs use; their participants announce themselves to
  // localhost by unicast, so it is found without multicast too).
  DomainParticipantQos pqos = PARTICIPANT_QOS_DEFAULT;
  PublisherQos pub_qos = PUBLISHER_QOS_DEFAULT;
  SubscriberQos sub_qos = SUBSCRIBER_QOS_DEFAULT;
  if (secure) {
    const std::string dir = argv[3];
    const std::string mine = dir + "/" + id + "/";
    auto& p = pqos.properties().properties();
    p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + dir + "/ca.pem");
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + mine + "cert.pem");
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + mine + "key.pem");
    p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + dir + "/ca.pem");
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", "file://" + dir + "/governance.p7s");
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + mine + "permissions.p7s");
    p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
    pub_qos.partition().push_back(id.c_str());
    sub_qos.partition().push_back("*");
  }
  DomainParticipant* participant = DomainParticipantFactory::get_instance()->create_participant(domain, pqos);
  if (!participant) {
    std::fprintf(stderr, "foreign_vehicle: cannot create a participant on domain %u%s\n", unsigned(domain),
                 secure ? " with these credentials" : "");
    return 1;
  }
  Publisher* pub = participant->create_publisher(pub_qos);
  Subscriber* sub = participant->create_subscriber(sub_qos);
  // Its readings are published in the partition "plume/key/<id>" (and the
  // default one): reading there alone, it is sent no other vehicle's
  // (idl/README.md, "Partitions"); a secure vehicle's permissions allow no other.
  SubscriberQos reading_sub_qos = SUBSCRIBER_QOS_DEFAULT;
  reading_sub_qos.partition().push_back(("plume/key/" + id).c_str());
  Subscriber* reading_sub = participant->create_subscriber(reading_sub_qos);

  auto topic = [&](const char* name, TopicDataType* type) {
    TypeSupport ts(type);
    ts.register_type(participant);
    return participant->create_topic(name, ts.get_type_name(), TOPIC_QOS_DEFAULT);
  };
  Topic* t_info = topic("plume/run_info", new msg::RunInfoPubSubType());
  Topic* t_assignment = topic("plume/vehicle_assignment", new msg::VehicleAssignmentPubSubType());
  Topic* t_announce = topic("plume/vehicle_announce", new msg::VehicleAnnouncePubSubType());
  Topic* t_reading = topic("plume/sensor_reading", new msg::SensorReadingPubSubType());
  Topic* t_state = topic("plume/vehicle_state", new msg::VehicleStatePubSubType());
  Topic* t_decl = topic("plume/source_declaration", new msg::SourceDeclarationPubSubType());
  Topic* t_status = topic("plume/run_status", new msg::RunStatusPubSubType());

  DataWriter* announce_w = pub->create_datawriter(t_announce, writer_qos(true));
  DataWriter* state_w = pub->create_datawriter(t_state, writer_qos(false));
  DataWriter* decl_w = pub->create_datawriter(t_decl, writer_qos(false));
  DataReader* info_r = sub->create_datareader(t_info, reader_qos(true));
  DataReader* assignment_r = sub->create_datareader(t_assignment, reader_qos(true));
  DataReader* reading_r = reading_sub->create_datareader(t_reading, reader_qos(false));
  DataReader* status_r = sub->create_datareader(t_status, reader_qos(true));

  WaitSet waitset;
  for (DataReader* r : {info_r, assignment_r, reading_r, status_r}) {
    r->get_statuscondition().set_enabled_statuses(StatusMask::data_available());
    waitset.attach_condition(r->get_statuscondition());
  }

  msg::RunInfo info;
  bool have_info = false;
  bool have_assignment = false;
  double speed_mps = kSpeedMps;
  std::uint32_t steps = 10;
  double dt_s = 0.01;
  bool answered_any = false;
  std::uint32_t last_period = 0;
  msg::VehicleState answer;
  answer.vehicle_id(id);
  SampleInfo si;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(10);

  while (std::chrono::steady_clock::now() < give_up) {
    ConditionSeq active;
    waitset.wait(active, eprosima::fastrtps::Duration_t(0, 5000000));

    msg::RunStatus status;
    while (status_r->take_next_sample(&status, &si) == ReturnCode_t::RETCODE_OK) {
      const bool ended = status.phase() == phases::PHASE_FINISHED || status.phase() == phases::PHASE_ABORTED;
      if (si.valid_data && have_assignment && status.run_id() == run_id.c_str() && ended) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the last answer get out
        // An orderly goodbye; with security it also stops Fast DDS's threads
        // before OpenSSL's at-exit cleanup runs under them.
        for (DataReader* r : {info_r, assignment_r, reading_r, status_r})
          waitset.detach_condition(r->get_statuscondition());
        participant->delete_contained_entities();
        DomainParticipantFactory::get_instance()->delete_participant(participant);
        return 0;
      }
    }
    msg::VehicleAssignment assignment;
    while (!have_assignment && assignment_r->take_next_sample(&assignment, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data || assignment.vehicle_id() != id.c_str()) continue;
      // Ours: join its run from its home, within its speed limit.
      have_assignment = true;
      run_id = assignment.run_id().to_string();
      s.x_m = s.home_x_m = assignment.home_x_m();
      s.y_m = s.home_y_m = assignment.home_y_m();
      speed_mps = std::min(kSpeedMps, assignment.speed_max_mps());
      msg::VehicleAnnounce announce;
      announce.vehicle_id(id);
      announce.run_id(run_id);
      announce.home_x_m(s.home_x_m);
      announce.home_y_m(s.home_y_m);
      announce.kind("foreign-example");
      announce_w->write(&announce);
    }
    while (have_assignment && info_r->take_next_sample(&info, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data && info.run_id() == run_id.c_str()) {
        have_info = true;
        steps = info.steps_per_period();
        dt_s = info.dt_s();
      }
    }
    msg::SensorReading reading;
    while (reading_r->take_next_sample(&reading, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data || !have_info || reading.vehicle_id() != id.c_str()) continue;
      // Lock-step: answer each period once; repeat the answer if the world re-sends it.
      if (answered_any && reading.period() == last_period) {
        state_w->write(&answer);
        continue;
      }
      if (answered_any && reading.period() < last_period) continue;
      // Answer only once the world and the scorer can hear us; until then the
      // world re-sends the period.
      PublicationMatchedStatus matched;
      state_w->get_publication_matched_status(matched);
      if (matched.current_count < 1 + static_cast<int>(info.expected_observers())) continue;
      // The samples of the last period, at the poses we sent.
      const auto& poses = answer.poses();
      for (std::size_t j = 0; j < reading.samples().size() && j < poses.size(); ++j) {
        const auto& smp = reading.samples()[j];
        s.flow_u_mps = 0.9 * s.flow_u_mps + 0.1 * smp.flow_u_mps();
        s.flow_v_mps = 0.9 * s.flow_v_mps + 0.1 * smp.flow_v_mps();
        if (!smp.detected()) continue;
        if (smp.t_s() - s.last_hit_t_s > 1.0) s.cast_sign = -s.cast_sign;
        s.last_hit_t_s = smp.t_s();
        ++s.hits;
        const double norm = std::hypot(s.flow_u_mps, s.flow_v_mps) + 1e-9;
        const double upflow_m = -(poses[j].x_m() * s.flow_u_mps + poses[j].y_m() * s.flow_v_mps) / norm;
        if (upflow_m > s.best_upflow_m) {
          s.best_upflow_m = upflow_m;
          s.best_x_m = poses[j].x_m();
          s.best_y_m = poses[j].y_m();
        }
      }
      if (!s.declared && s.hits >= 40) {
        msg::SourceDeclaration d;
        d.vehicle_id(id);
        d.declarator("upflow_hit");
        d.t_s(reading.t_s());
        d.x_m(s.best_x_m);
        d.y_m(s.best_y_m);
        d.lcdps_used(static_cast<std::uint32_t>(s.hits));
        decl_w->write(&d);
        s.declared = true;
      }
      // Plan the next period: turn-rate-limited unicycle at dt.
      const double goal = s.goal_heading(reading.t_s());
      answer.period(reading.period());
      answer.t_s(reading.t_s());
      answer.speed_mps(speed_mps);
      answer.mode(s.declared ? modes::MODE_RETURN_HOME : modes::MODE_MAINTAIN_PLUME);
      const bool home = s.declared && std::hypot(s.home_x_m - s.x_m, s.home_y_m - s.y_m) < 3.0;
      answer.mission_complete(home);
      answer.poses().clear();
      if (!home) {
        for (std::uint32_t j = 0; j < steps; ++j) {
          msg::Pose2D p;
          p.t_s(reading.t_s() + j * dt_s);
          p.x_m(s.x_m);
          p.y_m(s.y_m);
          p.heading_rad(s.heading_rad);
          answer.poses().push_back(p);
          const double turn = std::max(-kMaxTurnRadps * dt_s, std::min(kMaxTurnRadps * dt_s, wrap(goal - s.heading_rad)));
          s.heading_rad = wrap(s.heading_rad + turn);
          s.x_m = std::min(info.area_x_max_m(), std::max(info.area_x_min_m(), s.x_m + speed_mps * dt_s * std::cos(s.heading_rad)));
          s.y_m = std::min(info.area_y_max_m(), std::max(info.area_y_min_m(), s.y_m + speed_mps * dt_s * std::sin(s.heading_rad)));
        }
      }
      state_w->write(&answer);
      answered_any = true;
      last_period = reading.period();
    }
  }
  return 3;
}
