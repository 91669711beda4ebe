#pragma once
// The scorer's listening half as a component: it reads what the vehicles
// declare and where they are (VehicleState, SensorReading, LcdpEvent,
// SourceDeclaration, RunStatus) and assembles the RunResult that scoring.h
// turns into Table I rows. Besides the world, only it knows the true source
// (to note when each vehicle first came within the success radius); nothing
// it knows goes back on the bus.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/bus.h"
#include "components/component.h"
#include "components/sender_binding.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleState.h"
#include "scenarios/closest_approach.h"
#include "scenarios/run_result.h"
#include "scenarios/scoring.h"
#include "world/service/sample_checks.h"

namespace plume::scenarios {

struct RunRecorderConfig {
  std::string run_id;
  std::uint32_t run_index = 0;
  std::uint64_t run_seed = 0;
  double t_start_s = 0.0;  // world time at the end of the spin-up
  double dt_s = 0.01;      // world step, for mission_time_s()
  ScoringParams scoring;
  bool record_trace = false;
  // The vehicles of the scenario and their declarators, in scenario order.
  std::vector<std::pair<std::string, std::vector<std::string>>> vehicles;
};

// Ports (topics: components/topics.h; the wire contract: idl/README.md):
//
//   in   plume/vehicle_state      VehicleState       reliable  poses (first time near the source),
//                                                               end time, mission_complete; the trace
//   in   plume/sensor_reading     SensorReading      reliable  the samples, for the trace
//   in   plume/lcdp_event         LcdpEvent          reliable  each vehicle's LCDPs
//   in   plume/source_declaration SourceDeclaration  reliable  each vehicle's declarations
//   in   plume/run_status         RunStatus          latched   lost vehicles; the end of the run
//   in   plume/run_info           RunInfo            latched   the world's participant and the run's limits
//   in   plume/vehicle_announce   VehicleAnnounce    latched   each vehicle's participant
//   out  plume/vehicle_announce   VehicleAnnounce    latched   once, as "scorer" of kind KIND_OBSERVER,
//                                                               after matching the world and every vehicle
//
// Trust (README "Security"): the world is the participant whose RunInfo
// for this run matches the scenario; a vehicle is the participant that
// announced its id. VehicleState, LcdpEvent and SourceDeclaration count only
// from the vehicle's participant, RunInfo, SensorReading and RunStatus only
// from the world's; anything else is ignored (counted, said once per
// sender). Every sample is checked (sample_checks.h); a vehicle whose own
// sample is invalid is scored `rejected` with the reason, and nothing more
// of it counts. Samples of vehicles it was not configured with, and RunStatus
// of other runs, are ignored. Parameters: RunRecorderConfig above; `plume score` sets
// them from the scenario and --trace.

class RunRecorder final : public components::Component {
 public:
  RunRecorder(components::Bus& bus, RunRecorderConfig config);

  // Announces itself as an observer once it knows the world's and every
  // vehicle's participant and has matched the world and every vehicle's
  // VehicleState writer; the world starts the run only then.
  void step(Clock::time_point now) override;
  bool finished() const override { return finished_ || gap_; }
  // The run so far (complete once finished()).
  RunResult result() const;
  // Lock-step sends every vehicle's answer of every period, in order, on one
  // reliable writer: a period that never arrived was lost in transport and
  // the record (first time near the source, closest approach, trace) would
  // be wrong without saying so. Set, with what is missing, at the first gap;
  // the recorder is then finished and its result must not be used.
  const std::optional<std::string>& gap() const { return gap_; }
  // Of `ids`, the vehicles neither lost nor rejected whose participant still
  // has a writer matched to one of the recorder's vehicle readers
  // (VehicleState, LcdpEvent, SourceDeclaration). Events travel on other
  // writers than the answers, so after a lag the run's end and a vehicle's
  // last answer may come before its last events; a vehicle process leaves
  // only once every reader has acknowledged all it wrote, so once it has
  // left, all it sent is here.
  std::vector<std::string> still_present(const std::vector<std::string>& ids) const;

 private:
  struct Track {
    VehicleRunResult out;
    ProximityTracker near;
    // For the trace: answers (poses of period k) and readings (samples of
    // period k, in reading k+1) not yet paired, by period. Across processes
    // either may arrive first.
    std::map<std::uint32_t, plume_msgs::msg::VehicleState> pending_poses;
    std::map<std::uint32_t, plume_msgs::msg::SensorReading> pending_samples;
    std::uint32_t last_period = 0;
    bool has_state = false;
    std::size_t index = 0;  // in config_.vehicles
  };
  // The vehicle `id` of `origin` may speak; false (and the sample ignored)
  // if it is not its participant or the vehicle has been rejected.
  Track* speaker(const std::string& id, const components::SampleOrigin& origin, const char* what);
  // The vehicle's own sample is invalid: scored `rejected` from here on.
  void reject(Track& t, const std::string& reason);
  // Periods first .. next-1 of `what` never arrived: the record has a gap.
  void record_gap(const Track& t, const char* what, std::uint32_t first, std::uint32_t next);
  // A sample of the world's that fails its check is ignored and said.
  bool from_world(const components::SampleOrigin& origin, const char* what, const world::Reason& why);
  void on_info(const plume_msgs::msg::RunInfo& info, const components::SampleOrigin& origin);
  void on_announce(const plume_msgs::msg::VehicleAnnounce& a, const components::SampleOrigin& origin);
  Track* track(const std::string& id);
  void on_state(const plume_msgs::msg::VehicleState& s, const components::SampleOrigin& origin);
  void on_reading(const plume_msgs::msg::SensorReading& r, const components::SampleOrigin& origin);
  void on_lcdp(const plume_msgs::msg::LcdpEvent& e, const components::SampleOrigin& origin);
  void on_declaration(const plume_msgs::msg::SourceDeclaration& d, const components::SampleOrigin& origin);
  void on_status(const plume_msgs::msg::RunStatus& s, const components::SampleOrigin& origin);
  double mission_t(double world_t_s) const;
  void trace_period(Track& t, std::uint32_t period);
  void maybe_finish();
  void observe_separation(const Track& t, const plume_msgs::msg::VehicleState& s);

  RunRecorderConfig config_;
  std::map<std::string, Track> tracks_;
  ClosestApproach closest_;
  // Each vehicle's poses of a period, by period, until every vehicle still
  // running has answered it (answers of one period arrive in any order).
  std::map<std::uint32_t, std::vector<std::pair<std::size_t, std::vector<Eigen::Vector2d>>>> period_tracks_;
  double end_t_s_ = 0.0;
  bool run_over_ = false;         // the world reported the end
  std::uint32_t final_period_ = 0;
  bool finished_ = false;         // ... and every vehicle's last answer is in
  bool announced_ = false;
  std::optional<std::string> gap_;
  components::SenderBinding senders_;  // "world" and each vehicle id
  world::SampleLimits limits_;         // from the world's RunInfo

  components::Publisher<plume_msgs::msg::VehicleAnnounce> announce_out_;
  components::Subscriber<plume_msgs::msg::VehicleState> state_in_;
  components::Subscriber<plume_msgs::msg::SensorReading> reading_in_;
  components::Subscriber<plume_msgs::msg::LcdpEvent> lcdp_in_;
  components::Subscriber<plume_msgs::msg::SourceDeclaration> declaration_in_;
  components::Subscriber<plume_msgs::msg::RunStatus> status_in_;
  components::Subscriber<plume_msgs::msg::RunInfo> info_in_;
  components::Subscriber<plume_msgs::msg::VehicleAnnounce> announce_in_;
};

}  // namespace plume::scenarios
