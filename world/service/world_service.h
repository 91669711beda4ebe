#pragma once
// The world service: the plume world as a component, and the lock-step clock
// master (DESIGN.md, "Lock-step time"). It learns the vehicles from
// VehicleAnnounce, spins the plume up, and then once per control period takes
// each vehicle's poses for the period (VehicleState k), runs the world's
// period on them (world/period.h: the plume advances at dt while each
// vehicle's instrument samples it at its pose of each step), and returns the
// period's samples in one SensorReading (k+1) per vehicle. A vehicle silent
// past the answer timeout is dropped and named in RunStatus. Ground truth
// (the source position) never goes on a topic.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/bus.h"
#include "components/component.h"
#include "components/lockstep_master.h"
#include "components/run_phase.h"
#include "components/sender_binding.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/PlumeSnapshot.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleAssignment.h"
#include "plume_msgs/msg/VehicleState.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "world/instrument.h"
#include "world/period.h"
#include "world/plume_model.h"
#include "world/service/sample_checks.h"
#include "world/service/swarm_relay.h"

namespace plume::world {

struct WorldServiceConfig {
  PlumeParams plume;
  InstrumentParams instrument;
  std::string run_id;          // RunInfo.run_id, "<scenario>/<run index>"
  std::string scenario_name;
  std::uint32_t run_index = 0;
  std::uint64_t run_seed = 0;  // plume and instrument seeds derive from it (world/run_seeds.h)
  double spin_up_s = 60.0;
  double t_max_s = 1000.0;     // mission time limit after the spin-up
  int steps_per_period = 10;   // world steps per control period
  std::size_t expected_vehicles = 1;
  // The scenario's vehicle ids: only these take a seat (an announce of any
  // other id is refused and said). Empty: any id (tests that build a config by hand).
  std::vector<std::string> vehicle_ids;
  // The declarators each vehicle runs, by id (the names its SourceDeclarations
  // may carry); an id absent here may declare none.
  std::map<std::string, std::vector<std::string>> vehicle_declarators;
  std::map<std::string, std::optional<double>> vehicle_depth_m;  // instrument depth by id; absent or none: the source depth
  // What the scenario tells each vehicle (plume/vehicle_assignment): id, home,
  // limits, external, declarators; the world fills in run_id, depth and times.
  std::vector<plume_msgs::msg::VehicleAssignment> assignments;
  // Listeners that must see every reading from the start (the scorer). They
  // announce themselves with VehicleAnnounce.kind KIND_OBSERVER once they have
  // matched every writer they read; the run starts when all have, and each
  // vehicle's SensorReading writer has matched its vehicle and the observers.
  std::size_t expected_observers = 0;
  double snapshot_period_s = 0.0;  // PlumeSnapshot every this many simulated seconds; 0 = none
  bool publish_clock = false;  // simulated time on "clock" every period
  // Real-time mode: > 0 paces the world by the wall clock at this many
  // simulated seconds per wall second and uses each vehicle's latest answer
  // instead of waiting for it (for vehicles that cannot step); a vehicle whose
  // latest answer is older than the period holds its last pose. 0 = lock-step.
  double realtime_speed = 0.0;
  components::LockstepMaster::Options lockstep;
};

// Ports (topics: components/topics.h; the wire contract: idl/README.md):
//
//   in   plume/vehicle_announce  VehicleAnnounce  latched   vehicles (by id) and observers
//                                                            (KIND_OBSERVER) join while waiting
//   in   plume/vehicle_state     VehicleState     reliable  each live vehicle's poses for period k
//   in   plume/lcdp_event        LcdpEvent        reliable  relayed to the other vehicles (swarm_relay.h)
//   in   plume/source_declaration SourceDeclaration reliable  likewise
//   out  plume/run_info          RunInfo          latched   once, at construction
//   out  plume/vehicle_assignment VehicleAssignment latched  once per scenario vehicle (keyed by id), at construction
//   out  plume/sensor_reading    SensorReading    reliable  per live vehicle and period: the samples
//                                                            of period k-1, neighbours, the others' LCDPs and
//                                                            declarations of round k-1; re-sent to the silent;
//                                                            one writer per vehicle, in partitions "" and
//                                                            plume/key/<id> (Bus::advertise_to_key)
//   out  plume/run_status        RunStatus        latched   each phase (PHASE_*), lost vehicles, the end
//   out  plume/plume_snapshot    PlumeSnapshot    reliable  every snapshot_period_s of simulated time
//   out  clock                   Clock            reliable  simulated time every period, if publish_clock
//                                                            (rosgraph_msgs; rt/clock with ROS 2 naming)
//
// Trust (README "Security"): each vehicle id is bound to the participant
// that announced it; that id's states from anyone else are ignored (counted,
// said once per sender). Every state is checked (sample_checks.h) before
// use; a vehicle whose own state is invalid, or answers a period not yet
// asked, is dropped, named in RunStatus.lost_vehicle_ids, and said with the
// reason.
//
// Parameters: WorldServiceConfig above; `plume world` sets them from the
// scenario and --observers, --answer-timeout, --realtime, --speed, --ros2.

class WorldService final : public components::Component {
 public:
  WorldService(components::Bus& bus, WorldServiceConfig config);

  void step(Clock::time_point now) override;
  bool finished() const override { return components::run_ended(phase_); }

  // RunStatus.phase: one of plume_msgs::msg::RunStatus_Constants::PHASE_*.
  std::uint8_t phase() const { return phase_; }
  double mission_time_s() const { return model_.time_s() - config_.spin_up_s; }
  const std::vector<std::string>& lost_vehicles() const { return master_.dropped(); }
  // While waiting: the scenario's vehicles that have not announced yet, in
  // config order, and how many observers are still missing.
  std::vector<std::string> missing_vehicles() const;
  std::size_t missing_observers() const;
  // Vehicles dropped for an invalid sample, with the reason (also in lost_vehicles()).
  const std::map<std::string, std::string>& rejected_vehicles() const { return rejected_; }
  // Samples ignored because their sender is not the id's participant.
  std::uint64_t refused_samples() const { return senders_.refused(); }
  const PlumeModel& model() const { return model_; }
  // Wall time from the end of the spin-up to the end of the run, seconds
  // (0 until finished): with mission_time_s(), how much faster than real time.
  double mission_wall_s() const { return mission_wall_s_; }

 private:
  struct VehicleSlot {
    std::unique_ptr<Instrument> instrument;
    plume_msgs::msg::VehicleState state;  // the last answer (poses of the coming period)
    bool complete = false;
    bool answered = false;                  // has answered at least once
    Clock::time_point last_answer{};        // real-time mode: wall time of the latest answer
    std::size_t track_first = 0;            // state.poses() index of the period's first track point
    std::vector<Eigen::Vector2d> track_m;   // the period's planned positions, reused
    std::vector<StepSample> samples;        // what the period measured there, reused
    plume_msgs::msg::SensorReading reading;  // reused every period
    components::Publisher<plume_msgs::msg::SensorReading>* reading_out = nullptr;  // in readings_out_
  };

  void on_announce(const plume_msgs::msg::VehicleAnnounce& a, const components::SampleOrigin& origin);
  void on_state(const plume_msgs::msg::VehicleState& s, const components::SampleOrigin& origin);
  void on_lcdp(const plume_msgs::msg::LcdpEvent& e, const components::SampleOrigin& origin);
  void on_declaration(const plume_msgs::msg::SourceDeclaration& d, const components::SampleOrigin& origin);
  // An admitted vehicle's event: bound sender, valid sample (else the vehicle is rejected).
  template <class Event, class Check>
  bool admit_event(const Event& e, const components::SampleOrigin& origin, const char* what, Check&& check);
  bool relay_complete(Clock::time_point now);  // lock-step: every counted event has arrived (or its vehicle left)
  void relay_events();
  void reject(const std::string& id, const std::string& reason);
  void spin_up();
  void start_mission(Clock::time_point now);
  void advance_period();
  components::Publisher<plume_msgs::msg::SensorReading>& reading_writer(const std::string& id);
  bool readings_matched() const;
  void publish_reading(const std::string& id);
  void publish_round(Clock::time_point now);
  void publish_status(const std::string& reason);
  std::string waiting_reason() const;
  void publish_snapshot();
  void publish_clock();
  void finish(const std::string& reason, Clock::time_point now);
  void step_lockstep(Clock::time_point now);
  void step_realtime(Clock::time_point now);
  bool finish_if_over(Clock::time_point now);  // the end checks shared by both modes
  void next_period(Clock::time_point now);

  WorldServiceConfig config_;
  PlumeModel model_;
  components::LockstepMaster master_;
  std::map<std::string, VehicleSlot> vehicles_;  // ordered by id: sampling order never depends on arrival
  std::vector<std::string> observers_;
  // The period's vehicles, in id order, reused: sampled_[i] takes part as period_vehicles_[i].
  std::vector<VehicleSlot*> sampled_;
  std::vector<PeriodVehicle> period_vehicles_;
  MissionWindow window_;
  components::SenderBinding senders_;
  SampleLimits limits_;
  std::map<std::string, std::string> rejected_;
  SwarmRelay relay_;
  std::vector<plume_msgs::msg::LcdpEvent> relay_lcdps_;                  // this round's, reused
  std::vector<plume_msgs::msg::SourceDeclaration> relay_declarations_;  // this round's, reused
  std::optional<Clock::time_point> relay_wait_since_;  // the round's answers are in, events are not
  Clock::time_point now_{};  // the latest step()'s time, for handlers
  std::uint8_t phase_ = plume_msgs::msg::RunStatus_Constants::PHASE_WAITING;
  std::uint32_t period_ = 0;
  double next_snapshot_s_ = 0.0;
  Clock::time_point mission_started_{};
  Clock::time_point next_waiting_status_{};  // while waiting, RunStatus names the missing once a second
  double mission_wall_s_ = 0.0;

  components::Bus& bus_;
  components::Publisher<plume_msgs::msg::RunInfo> info_out_;
  components::Publisher<plume_msgs::msg::VehicleAssignment> assignment_out_;
  // One writer per vehicle, advertised for its id (Bus::advertise_to_key):
  // over DDS each vehicle is sent its own readings only.
  std::map<std::string, components::Publisher<plume_msgs::msg::SensorReading>> readings_out_;
  components::Publisher<plume_msgs::msg::RunStatus> status_out_;
  components::Publisher<plume_msgs::msg::PlumeSnapshot> snapshot_out_;
  components::Publisher<rosgraph_msgs::msg::Clock> clock_out_;
  components::Subscriber<plume_msgs::msg::VehicleAnnounce> announce_in_;
  components::Subscriber<plume_msgs::msg::VehicleState> state_in_;
  components::Subscriber<plume_msgs::msg::LcdpEvent> lcdp_in_;
  components::Subscriber<plume_msgs::msg::SourceDeclaration> declaration_in_;
};

}  // namespace plume::world
