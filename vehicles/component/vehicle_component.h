#pragma once
// The vehicle agent as a component: a lock-step participant of the world
// service. It reads RunInfo (time step, control period, mission window, area)
// and its own SensorReading; absorbs the period's samples, publishes the
// LCDPs and declarations they caused, plans the next period and answers with
// VehicleState (its poses for that period). The agent itself is the pure core
// in vehicles/; this file only converts messages.

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/bus.h"
#include "components/sender_binding.h"
#include "components/component.h"
#include "components/lockstep_follower.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleState.h"
#include "vehicles/agent_params.h"
#include "vehicles/vehicle_agent.h"

namespace plume::vehicles {

struct VehicleComponentConfig {
  std::string id;      // unique in the run; at most 31 characters
  std::string run_id;  // the RunInfo.run_id to join ("" = whichever run is on the domain)
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();
  AgentParams agent;
  // Called once per run for the agent's declarators and replaced layers;
  // empty: SIZ_T / SIZ_F as `agent` enables them and the built-in behaviors.
  std::function<AgentParts()> parts;
};

// Ports (topics: components/topics.h; the wire contract: idl/README.md):
//
//   in   plume/run_info          RunInfo            latched   the run it joins (run_id), dt, control
//                                                              period, mission window, area, observers
//   in   plume/sensor_reading    SensorReading      reliable  its own (vehicle_id): samples of the last
//                                                              period, neighbours, their LCDPs and
//                                                              declarations (into the swarm queue)
//   in   plume/run_status        RunStatus          latched   leaves when the run has ended
//   out  plume/vehicle_announce  VehicleAnnounce    latched   once, at construction (KIND_NATIVE, home)
//   out  plume/vehicle_state     VehicleState       reliable  each period: its poses, mode (MODE_*),
//                                                              mission_complete, LCDPs and declarations
//                                                              published so far; once the world and every
//                                                              observer have matched it
//   out  plume/lcdp_event        LcdpEvent          reliable  each LCDP recorded (the world forwards it)
//   out  plume/source_declaration SourceDeclaration reliable  each declaration (likewise)
//
// Parameters: VehicleComponentConfig above; `plume vehicle --id` takes them
// from the scenario's vehicle of that id.
class VehicleComponent final : public components::Component {
 public:
  VehicleComponent(components::Bus& bus, VehicleComponentConfig config);

  // Finished when the world reports the end of the run.
  bool finished() const override { return run_over_; }
  const VehicleAgent* agent() const { return agent_.get(); }
  const std::string& end_reason() const { return end_reason_; }

 private:
  void on_info(const plume_msgs::msg::RunInfo& info, const components::SampleOrigin& origin);
  void on_reading(const plume_msgs::msg::SensorReading& reading, const components::SampleOrigin& origin);
  void publish_events();
  bool outputs_matched();

  VehicleComponentConfig config_;
  // The world is the sender of the RunInfo this vehicle took; readings and
  // run status count only from it (README "Security").
  components::SenderBinding world_;
  std::unique_ptr<VehicleAgent> agent_;
  int steps_per_period_ = 0;
  std::size_t expected_observers_ = 0;
  bool outputs_matched_ = false;
  double dt_s_ = 0.0;
  // Periods planned so far: period k is in step with the world when this is k.
  std::uint32_t planned_periods_ = 0;
  std::uint32_t last_period_ = 0;
  components::LockstepFollower follower_;
  bool run_over_ = false;
  std::string end_reason_;

  std::vector<Pose> poses_;
  std::vector<Sample> samples_;
  std::vector<Eigen::Vector2d> neighbours_;
  plume_msgs::msg::VehicleState answer_;
  std::uint32_t lcdps_published_ = 0;         // VehicleState.lcdps_published
  std::uint32_t declarations_published_ = 0;  // VehicleState.declarations_published

  components::Publisher<plume_msgs::msg::VehicleAnnounce> announce_out_;
  components::Publisher<plume_msgs::msg::VehicleState> state_out_;
  components::Publisher<plume_msgs::msg::LcdpEvent> lcdp_out_;
  components::Publisher<plume_msgs::msg::SourceDeclaration> declaration_out_;
  components::Subscriber<plume_msgs::msg::RunInfo> info_in_;
  components::Subscriber<plume_msgs::msg::SensorReading> reading_in_;
  components::Subscriber<plume_msgs::msg::RunStatus> status_in_;
};

}  // namespace plume::vehicles
