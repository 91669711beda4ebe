/* A foreign vehicle on another DDS vendor: Eclipse Cyclone DDS's C API over
 * the C types its idlc generates from idl/plume_msgs/msg/*.idl. Nothing of
 * plume-swarm, nothing of Fast DDS: only the wire contract (idl/README.md).
 *
 *   cyclone_vehicle DOMAIN_ID VEHICLE_ID [--xcdr2] [PEER...]
 *
 * Its assignment (plume/vehicle_assignment) gives its home, speed limit and
 * the declarator name the scenario scores it under; RunInfo gives the
 * timing and the area. It flies a kinematic surge-and-cast strategy:
 *   * a unicycle at 1.5 m/s (or the assigned limit, if lower), turning at
 *     most 30 deg/s;
 *   * detecting: head up-flow (against the measured flow); no contact for
 *     1 s: cast across the flow;
 *   * after kHitsToDeclare detections it declares the most up-flow detection
 *     point so far under its first assigned declarator name, then completes
 *     its mission.
 *
 * Discovery without multicast: unless CYCLONEDDS_URI says otherwise it runs
 * with multicast off and announces itself by unicast to localhost and each
 * PEER, for participant indices 0..63 (the ports Fast DDS's participants
 * use). --xcdr2 makes its writers offer XCDR2 only, which Fast DDS 2.9
 * cannot read: the plume side then reports the mismatch by topic.
 *
 * Exits 0 when the world reports the end of the run, 3 if no run comes
 * within 120 s. */

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleAssignment.h"
#include "plume_msgs/msg/VehicleState.h"

#define kPi 3.14159265358979323846
#define kSpeedMps 1.5
#define kMaxTurnRadps (30.0 * kPi / 180.0)
#define kHitsToDeclare 50 /* samples at dt in contact: 0.5 s of plume at dt = 0.01 s */
#define kMaxSteps 1000 /* VehicleState.idl: sequence<Pose2D, 1000> poses */

static double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

static void fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "cyclone_vehicle: %s: %s\n", what, dds_strretcode(rc));
  exit(1);
}

/* QoS as idl/README.md states it: reliable everywhere; RunInfo, RunStatus,
 * VehicleAssignment and VehicleAnnounce transient-local; readers keep all. */
static dds_qos_t* make_qos(bool latched, bool writer, bool xcdr2) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (writer) {
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, latched ? 1 : 32);
    if (xcdr2) {
      dds_data_representation_id_t only[1] = {DDS_DATA_REPRESENTATION_XCDR2};
      dds_qset_data_representation(q, 1, only);
    }
  } else {
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  }
  return q;
}

static dds_entity_t endpoint(dds_entity_t participant, const dds_topic_descriptor_t* type, const char* name,
                             bool latched, bool writer, bool xcdr2) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) fail(name, topic);
  dds_qos_t* q = make_qos(latched, writer, xcdr2);
  const dds_entity_t e = writer ? dds_create_writer(participant, topic, q, NULL)
                                : dds_create_reader(participant, topic, q, NULL);
  dds_delete_qos(q);
  if (e < 0) fail(name, e);
  return e;
}

/* One sample taken from `reader` into a loan; the caller returns it. */
static bool take_one(dds_entity_t reader, void** sample) {
  dds_sample_info_t info;
  *sample = NULL;
  for (;;) {
    const dds_return_t n = dds_take(reader, sample, &info, 1, 1);
    if (n <= 0) return false;
    if (info.valid_data) return true;
    dds_return_loan(reader, sample, n);
    *sample = NULL;
  }
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s DOMAIN_ID VEHICLE_ID [--xcdr2] [PEER...]\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)strtoul(argv[1], NULL, 10);
  const char* id = argv[2];
  if (strlen(id) > 31) {
    fprintf(stderr, "cyclone_vehicle: vehicle id '%s' is longer than 31 characters (string<32>)\n", id);
    return 2;
  }
  bool xcdr2 = false;
  char peers[2048] = "<Peer address=\"localhost\"/>";
  for (int i = 3; i < argc; ++i) {
    if (strcmp(argv[i], "--xcdr2") == 0) {
      xcdr2 = true;
    } else if (strlen(peers) + strlen(argv[i]) + 32 < sizeof peers) {
      strcat(peers, "<Peer address=\"");
      strcat(peers, argv[i]);
      strcat(peers, "\"/>");
    }
  }
  if (!getenv("CYCLONEDDS_URI")) {
    char config[4096];
    snprintf(config, sizeof config,
             "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General>"
             "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>"
             "<Peers>%s</Peers></Discovery></Domain></CycloneDDS>",
             peers);
    const dds_entity_t d = dds_create_domain(domain, config);
    if (d < 0) fail("cannot create the domain", d);
  }
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) fail("cannot create a participant", participant);

  const dds_entity_t info_r = endpoint(participant, &plume_msgs_msg_RunInfo_desc, "plume/run_info", true, false, false);
  const dds_entity_t assignment_r = endpoint(participant, &plume_msgs_msg_VehicleAssignment_desc,
                                             "plume/vehicle_assignment", true, false, false);
  const dds_entity_t reading_r =
      endpoint(participant, &plume_msgs_msg_SensorReading_desc, "plume/sensor_reading", false, false, false);
  const dds_entity_t status_r =
      endpoint(participant, &plume_msgs_msg_RunStatus_desc, "plume/run_status", true, false, false);
  const dds_entity_t announce_w =
      endpoint(participant, &plume_msgs_msg_VehicleAnnounce_desc, "plume/vehicle_announce", true, true, xcdr2);
  const dds_entity_t state_w =
      endpoint(participant, &plume_msgs_msg_VehicleState_desc, "plume/vehicle_state", false, true, xcdr2);
  const dds_entity_t declaration_w = endpoint(participant, &plume_msgs_msg_SourceDeclaration_desc,
                                              "plume/source_declaration", false, true, xcdr2);

  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t readers[4] = {info_r, assignment_r, reading_r, status_r};
  for (int i = 0; i < 4; ++i) {
    dds_set_status_mask(readers[i], DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset, readers[i], readers[i]);
  }

  char run_id[65] = "";
  char declarator[33] = "";
  bool have_assignment = false, have_info = false;
  double speed_mps = kSpeedMps;
  double x_m = 0, y_m = 0, heading_rad = 0, home_x_m = 0, home_y_m = 0;
  double area[4] = {-1e9, 1e9, -1e9, 1e9};
  uint32_t steps = 10, expected_observers = 1;
  double dt_s = 0.01;
  double flow_u = 1.0, flow_v = 0.0, last_hit_t_s = -1e9, cast_sign = 1.0;
  double best_x_m = 0, best_y_m = 0, best_upflow_m = -1e18;
  int hits = 0;
  bool declared = false, answered_any = false;
  uint32_t last_period = 0;
  static plume_msgs_msg_Pose2D poses[kMaxSteps];
  plume_msgs_msg_VehicleState answer;
  memset(&answer, 0, sizeof answer);
  snprintf(answer.vehicle_id, sizeof answer.vehicle_id, "%s", id);
  answer.poses._buffer = poses;
  answer.poses._maximum = kMaxSteps;
  answer.poses._release = false;
  const dds_time_t give_up = dds_time() + DDS_SECS(120);

  while (dds_time() < give_up) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(5));
    void* sample;

    while (take_one(status_r, &sample)) {
      const plume_msgs_msg_RunStatus* st = sample;
      const bool ended = st->phase == plume_msgs_msg_RunStatus_Constants_PHASE_FINISHED ||
                         st->phase == plume_msgs_msg_RunStatus_Constants_PHASE_ABORTED;
      const bool ours = have_assignment && strcmp(st->run_id, run_id) == 0;
      dds_return_loan(status_r, &sample, 1);
      if (ours && ended) {
        dds_sleepfor(DDS_MSECS(200)); /* let the last answer get out */
        dds_delete(participant);
        return 0;
      }
    }
    while (!have_assignment && take_one(assignment_r, &sample)) {
      const plume_msgs_msg_VehicleAssignment* a = sample;
      if (strcmp(a->vehicle_id, id) == 0) {
        /* Ours: join its run from its home, within its limit, under its declarator name. */
        have_assignment = true;
        snprintf(run_id, sizeof run_id, "%s", a->run_id);
        snprintf(declarator, sizeof declarator, "%s", a->declarators._length > 0 ? a->declarators._buffer[0] : "cyclone");
        x_m = home_x_m = a->home_x_m;
        y_m = home_y_m = a->home_y_m;
        speed_mps = fmin(kSpeedMps, a->speed_max_mps);
        plume_msgs_msg_VehicleAnnounce announce;
        memset(&announce, 0, sizeof announce);
        snprintf(announce.vehicle_id, sizeof announce.vehicle_id, "%s", id);
        snprintf(announce.run_id, sizeof announce.run_id, "%s", run_id);
        snprintf(announce.kind, sizeof announce.kind, "cyclone-example");
        announce.home_x_m = home_x_m;
        announce.home_y_m = home_y_m;
        const dds_return_t rc = dds_write(announce_w, &announce);
        if (rc < 0) fail("announce", rc);
      }
      dds_return_loan(assignment_r, &sample, 1);
    }
    while (have_assignment && take_one(info_r, &sample)) {
      const plume_msgs_msg_RunInfo* info = sample;
      if (strcmp(info->run_id, run_id) == 0) {
        have_info = true;
        steps = info->steps_per_period < kMaxSteps ? info->steps_per_period : kMaxSteps;
        dt_s = info->dt_s;
        expected_observers = info->expected_observers;
        area[0] = info->area_x_min_m;
        area[1] = info->area_x_max_m;
        area[2] = info->area_y_min_m;
        area[3] = info->area_y_max_m;
      }
      dds_return_loan(info_r, &sample, 1);
    }
    while (take_one(reading_r, &sample)) {
      const plume_msgs_msg_SensorReading* r = sample;
      bool answer_now = have_info && strcmp(r->vehicle_id, id) == 0;
      /* Lock-step: answer each period once; repeat the answer if the world re-sends it. */
      if (answer_now && answered_any && r->period == last_period) {
        dds_write(state_w, &answer);
        answer_now = false;
      }
      if (answer_now && answered_any && r->period < last_period) answer_now = false;
      if (answer_now) {
        /* Answer only once the world and every observer can hear us. */
        dds_publication_matched_status_t matched;
        dds_get_publication_matched_status(state_w, &matched);
        if (matched.current_count < 1 + expected_observers) answer_now = false;
      }
      if (answer_now) {
        /* The samples of the last period, at the poses we sent. */
        for (uint32_t j = 0; j < r->samples._length && j < answer.poses._length; ++j) {
          const plume_msgs_msg_SensorSample* smp = &r->samples._buffer[j];
          flow_u = 0.9 * flow_u + 0.1 * smp->flow_u_mps;
          flow_v = 0.9 * flow_v + 0.1 * smp->flow_v_mps;
          if (!smp->detected) continue;
          if (smp->t_s - last_hit_t_s > 1.0) cast_sign = -cast_sign;
          last_hit_t_s = smp->t_s;
          ++hits;
          const double norm = hypot(flow_u, flow_v) + 1e-9;
          const double upflow_m = -(poses[j].x_m * flow_u + poses[j].y_m * flow_v) / norm;
          if (upflow_m > best_upflow_m) {
            best_upflow_m = upflow_m;
            best_x_m = poses[j].x_m;
            best_y_m = poses[j].y_m;
          }
        }
        const bool complete = declared;  /* the period after the declaration */
        if (!declared && hits >= kHitsToDeclare) {
          plume_msgs_msg_SourceDeclaration d;
          memset(&d, 0, sizeof d);
          snprintf(d.vehicle_id, sizeof d.vehicle_id, "%s", id);
          snprintf(d.declarator, sizeof d.declarator, "%s", declarator);
          d.t_s = r->t_s;
          d.x_m = best_x_m;
          d.y_m = best_y_m;
          d.lcdps_used = (uint32_t)hits;
          dds_write(declaration_w, &d);
          declared = true;
        }
        /* Plan the period: a turn-rate-limited unicycle at dt. */
        const double upflow = atan2(-flow_v, -flow_u);
        const double goal = r->t_s - last_hit_t_s < 1.0 ? upflow : wrap(upflow + cast_sign * kPi / 2.0);
        answer.period = r->period;
        answer.t_s = r->t_s;
        answer.speed_mps = speed_mps;
        answer.mode = declared ? plume_msgs_msg_VehicleState_Constants_MODE_DONE
                               : plume_msgs_msg_VehicleState_Constants_MODE_MAINTAIN_PLUME;
        answer.mission_complete = complete;
        answer.poses._length = complete ? 0 : steps;
        for (uint32_t j = 0; j < answer.poses._length; ++j) {
          poses[j].t_s = r->t_s + j * dt_s;
          poses[j].x_m = x_m;
          poses[j].y_m = y_m;
          poses[j].heading_rad = heading_rad;
          const double turn = clamp(wrap(goal - heading_rad), -kMaxTurnRadps * dt_s, kMaxTurnRadps * dt_s);
          heading_rad = wrap(heading_rad + turn);
          x_m = clamp(x_m + speed_mps * dt_s * cos(heading_rad), area[0], area[1]);
          y_m = clamp(y_m + speed_mps * dt_s * sin(heading_rad), area[2], area[3]);
        }
        const dds_return_t rc = dds_write(state_w, &answer);
        if (rc < 0) fail("state", rc);
        answered_any = true;
        last_period = r->period;
      }
      dds_return_loan(reading_r, &sample, 1);
    }
  }
  fprintf(stderr, "cyclone_vehicle: no run ended within 120 s (assignment %s, run info %s)\n",
          have_assignment ? "received" : "never received", have_info ? "received" : "never received");
  dds_delete(participant);
  return 3;
}
