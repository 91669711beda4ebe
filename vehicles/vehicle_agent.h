#pragma once
// One vehicle agent: REMUS dynamics + autopilots, the behavior stack
// (Find-Plume, Maintain-Plume, Reacquire-Plume, Declare-Source/Return-Home),
// the LCDP queue and the declarators. Driven in lock-step once per control
// period (DESIGN.md, "Lock-step time"):
//   plan_period(n, dt, poses)  decide (heading, speed) from everything absorbed
//                              so far, integrate n steps of dt under it, return
//                              the poses passed through;
//   absorb(samples, n)         the world's samples at exactly those poses:
//                              detections, flow, modes, LCDPs, declarators.
// In a swarm, set_neighbours() before plan_period() gives the other vehicles'
// positions, which the avoidance layer steers clear of.
// No heap allocation in either call in steady state.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "vehicles/agent_params.h"
#include "vehicles/agent_parts.h"
#include "vehicles/cloverleaf_turns.h"
#include "vehicles/declarator.h"
#include "vehicles/lcdp_queue.h"
#include "vehicles/mode.h"
#include "vehicles/types.h"

namespace plume::vehicles {

class VehicleAgent {
 public:
  static constexpr int kMaxStepsPerPeriod = 1000;
  static constexpr int kMaxNeighbours = EncounterMemory::kCapacity;

  // Starts at home, at rest (u = v = r = 0), heading toward the centre of the
  // area (east if home is the centre), in Find-Plume. SIZ_T and SIZ_F are
  // installed when enabled; the behaviors are the built-ins.
  VehicleAgent(const AgentParams& params, const MissionContext& mission);
  // The same start with exactly parts.declarators (params.siz_t / siz_f are
  // not looked at) and, where given, replaced Find-Plume / Reacquire-Plume layers.
  VehicleAgent(const AgentParams& params, const MissionContext& mission, AgentParts parts);

  // Adds a further declarator beside SIZ_T/SIZ_F (call before the mission starts).
  void add_declarator(std::unique_ptr<Declarator> declarator);

  // The other vehicles' positions for the next plan_period() only (then
  // forgotten), copied into fixed storage; counts above kMaxNeighbours are
  // truncated. Protocol (the same on every deployment, so results stay equal):
  // before period k, every OTHER vehicle sampled in period k−1 (not mission
  // complete, not lost), in vehicle-id order, at its last pose of period k−1
  // (poses[n−1] of its previous plan); none before period 0.
  void set_neighbours(const Eigen::Vector2d* positions_m, int count);

  // Swarms, before absorb(): an LCDP a neighbour published (as the world
  // forwarded it; its index is the neighbour's own) joins the swarm queue,
  // which the cooperative declarators read. Protocol (the same on every
  // deployment): before absorbing the samples of period k, every LCDP the
  // other vehicles recorded while absorbing those of period k−1, by vehicle
  // id, then index. Ignored once the swarm queue is full (no allocation).
  void add_swarm_lcdp(const Lcdp& lcdp);
  // ... and a declaration a neighbour published: if it is a cooperative one
  // (a name of this vehicle's cooperative declarators) and
  // cooperation.declaration_ends_search, the search ends at the next absorb().
  void add_swarm_declaration(std::string_view declarator);

  // poses_out[j] = pose at time_s() + j*dt_s for j = 0..n_steps-1 (poses_out[0]
  // is the current pose); afterwards time_s() has advanced by n_steps*dt_s.
  // 1 <= n_steps <= kMaxStepsPerPeriod.
  void plan_period(int n_steps, double dt_s, Pose* poses_out);
  // The samples taken at the poses of the last plan_period, same count and order.
  void absorb(const Sample* samples, int n);

  double time_s() const { return t_s_; }
  Mode mode() const { return mode_; }
  // Home after every enabled declarator declared (mode kDone), or T_max passed.
  bool mission_complete() const;

  // Events since the last clear_events().
  const std::vector<Lcdp>& new_lcdps() const { return new_lcdps_; }
  const std::vector<Declaration>& new_declarations() const { return new_declarations_; }
  void clear_events();

  // Read access for figures and tests.
  const RemusState& state() const { return state_; }
  Pose pose() const;
  const LcdpQueue& lcdp_queue() const { return queue_; }
  // Own and neighbours' LCDPs in arrival order (empty unless a declarator reads it).
  const LcdpQueue& swarm_lcdp_queue() const { return swarm_queue_; }
  const std::vector<Declaration>& declarations() const { return declarations_; }
  const Command& last_command() const { return command_; }
  MaintainActivity maintain_activity() const { return activity_; }
  // True when the last plan_period's command came from the avoidance layer.
  bool avoiding() const { return avoiding_; }
  // True while Reacquire-Plume waits for its turn at a claimed cloverleaf
  // (cooperation.cloverleaf_turns).
  bool waiting_turn() const { return waiting_turn_; }
  // The built-in cloverleaf's state (a default one when the layer is replaced).
  const CloverleafState& cloverleaf() const;
  // Filtered measured flow (where the water goes), m/s; zero before the first sample.
  const Eigen::Vector2d& flow_estimate_mps() const { return flow_mps_; }
  bool has_flow_estimate() const { return have_flow_; }

 private:
  struct DeclaratorSlot {
    std::unique_ptr<Declarator> declarator;
    bool declared = false;
  };

  void set_mode(Mode to);
  double upflow_rad() const;
  int crossing_sign(double heading_rad) const;  // +1: heading to the left of up-flow
  Command decide();
  void after_samples();
  void run_declarators();
  void record_lcdp();
  void push_swarm_lcdp(const Lcdp& lcdp);  // into the swarm queue, when a declarator reads it
  void avoid_neighbours();
  Eigen::Vector2d cloverleaf_reference_m(const Eigen::Vector2d& p) const;
  bool turns_apply() const;
  std::optional<Command> wait_turn(const Eigen::Vector2d& p);

  AgentParams params_;
  MissionContext mission_;
  RemusDynamics dynamics_;
  Autopilot autopilot_;
  std::unique_ptr<FindPlumeBehavior> find_plume_;
  MaintainPlume maintain_plume_;
  std::unique_ptr<ReacquireBehavior> reacquire_plume_;
  const CloverleafReacquire* builtin_cloverleaf_ = nullptr;  // reacquire_plume_ when it is the built-in
  ReturnHome return_home_;
  Avoidance avoidance_;

  RemusState state_;
  double t_s_ = 0.0;
  Mode mode_ = Mode::kFindPlume;
  Command command_;

  Eigen::Vector2d flow_mps_ = Eigen::Vector2d::Zero();
  bool have_flow_ = false;

  // Find-Plume
  bool find_started_ = false;
  // Maintain-Plume
  MaintainActivity activity_ = MaintainActivity::kTrackIn;
  int cross_sign_ = 1;
  bool have_detection_ = false;
  double last_detection_t_s_ = 0.0;
  Eigen::Vector2d last_detection_p_m_ = Eigen::Vector2d::Zero();
  double last_detection_flow_rad_ = 0.0;
  // Reacquire-Plume
  int cloverleaf_side_ = 0;       // side m of the last cloverleaf flown, 0 before the first
  std::uint8_t contact_leaf_ = 0;  // where the current Maintain-Plume episode began (Lcdp::contact_leaf)
  // Coordinated search: the LCDP the cloverleaf is flown around, whether it
  // waits for its turn there, and the latest claim it waited on.
  CloverleafTurns turns_;
  Lcdp cloverleaf_lcdp_;
  bool waiting_turn_ = false;
  Lcdp claim_waited_on_;
  bool cooperative_declaration_seen_ = false;  // this vehicle's or a neighbour's
  double waited_s_ = 0.0;                      // time spent waiting for turns so far
  // Avoidance: neighbours for the next plan_period, those of the one before
  // (to estimate their velocities), and our own last pose of the period before
  // last (for ours, from the same kind of poses the neighbours send).
  std::array<Eigen::Vector2d, kMaxNeighbours> neighbours_m_{};
  int neighbour_count_ = 0;
  std::array<Eigen::Vector2d, kMaxNeighbours> previous_neighbours_m_{};
  int previous_neighbour_count_ = 0;
  std::array<NeighbourTrack, kMaxNeighbours> tracks_{};
  Eigen::Vector2d previous_last_p_m_ = Eigen::Vector2d::Zero();
  bool have_previous_last_p_ = false;
  bool avoiding_ = false;

  LcdpQueue queue_;
  LcdpQueue swarm_queue_{LcdpQueue::kDefaultCapacity, false};
  bool reads_swarm_ = false;            // a declarator reads the swarm queue (else it stays empty)
  bool search_ended_by_swarm_ = false;  // a neighbour's cooperative declaration, not yet acted on
  std::vector<DeclaratorSlot> declarators_;
  std::vector<Declaration> declarations_;
  std::vector<Lcdp> new_lcdps_;
  std::vector<Declaration> new_declarations_;

  std::vector<Pose> period_poses_;  // poses of the last plan_period
  int period_steps_ = 0;
  double period_dt_s_ = 0.0;
};

}  // namespace plume::vehicles
