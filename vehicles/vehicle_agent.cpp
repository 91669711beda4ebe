#include "vehicles/vehicle_agent.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "vehicles/angles.h"
#include "vehicles/siz_f.h"
#include "vehicles/siz_t.h"
#include "vehicles/swarm_siz_f.h"

namespace plume::vehicles {

namespace {
bool is_tracing(Mode m) {
  return m == Mode::kFindPlume || m == Mode::kMaintainPlume || m == Mode::kReacquirePlume;
}

AgentParts paper_declarators(const AgentParams& params) {
  AgentParts parts;
  if (params.siz_t.enabled) parts.declarators.push_back(std::make_unique<SizT>(params.siz_t));
  if (params.siz_f.enabled) parts.declarators.push_back(std::make_unique<SizF>(params.siz_f));
  return parts;
}
}  // namespace

VehicleAgent::VehicleAgent(const AgentParams& params, const MissionContext& mission)
    : VehicleAgent(params, mission, paper_declarators(params)) {}

VehicleAgent::VehicleAgent(const AgentParams& params, const MissionContext& mission, AgentParts parts)
    : params_(params),
      mission_(mission),
      dynamics_(params.dynamics),
      autopilot_(params.autopilot, params.dynamics),
      find_plume_(std::move(parts.find_plume)),
      maintain_plume_(params.maintain_plume),
      reacquire_plume_(std::move(parts.reacquire_plume)),
      return_home_(params.return_home),
      avoidance_(params.avoidance),
      turns_(params.cooperation, mission.vehicle_key) {
  if (!find_plume_) find_plume_ = std::make_unique<ZigZagFindPlume>(params_.find_plume);
  if (!reacquire_plume_) {
    auto cloverleaf = std::make_unique<CloverleafReacquire>(params_.reacquire_plume);
    builtin_cloverleaf_ = cloverleaf.get();
    reacquire_plume_ = std::move(cloverleaf);
  }
  state_.x_m = mission_.home_m.x();
  state_.y_m = mission_.home_m.y();
  const Eigen::Vector2d to_centre = mission_.area_m.center() - mission_.home_m;
  state_.psi_rad = to_centre.squaredNorm() > 0.0 ? std::atan2(to_centre.y(), to_centre.x()) : 0.0;
  t_s_ = mission_.t_start_s;
  command_ = Command{state_.psi_rad, params_.find_plume.speed_mps};
  for (auto& d : parts.declarators) add_declarator(std::move(d));
  declarations_.reserve(16);
  new_lcdps_.reserve(64);
  new_declarations_.reserve(16);
  period_poses_.resize(kMaxStepsPerPeriod);
}

void VehicleAgent::add_declarator(std::unique_ptr<Declarator> declarator) {
  assert(declarator);
  reads_swarm_ = reads_swarm_ || declarator->reads_swarm_lcdps();
  declarators_.push_back({std::move(declarator), false});
}

const CloverleafState& VehicleAgent::cloverleaf() const {
  static const CloverleafState kNone;
  return builtin_cloverleaf_ ? builtin_cloverleaf_->state() : kNone;
}

bool VehicleAgent::mission_complete() const {
  return mode_ == Mode::kDone || t_s_ >= mission_.t_start_s + mission_.t_max_s;
}

void VehicleAgent::clear_events() {
  new_lcdps_.clear();
  new_declarations_.clear();
}

Pose VehicleAgent::pose() const {
  return Pose{t_s_, Eigen::Vector2d(state_.x_m, state_.y_m), state_.psi_rad};
}

void VehicleAgent::set_mode(Mode to) {
  // Checked in release builds too: a transition outside the table is a bug,
  // and a rare table lookup costs nothing.
  if (!is_transition_allowed(mode_, to)) {
    assert(false && "undeclared mode transition");
    std::abort();
  }
  mode_ = to;
  if (to != Mode::kReacquirePlume) waiting_turn_ = false;
}

double VehicleAgent::upflow_rad() const {
  return wrap_angle_rad(std::atan2(flow_mps_.y(), flow_mps_.x()) + kPi);
}

int VehicleAgent::crossing_sign(double heading_rad) const {
  return std::sin(heading_rad - upflow_rad()) >= 0.0 ? 1 : -1;
}

Command VehicleAgent::decide() {
  const Eigen::Vector2d p(state_.x_m, state_.y_m);
  // Subsumption: the mode names the highest-priority active behavior.
  switch (mode_) {
    case Mode::kFindPlume:
      if (!have_flow_) return Command{state_.psi_rad, params_.find_plume.speed_mps};
      if (!find_started_) {
        find_plume_->start(p, upflow_rad(), mission_.area_m);
        find_started_ = true;
      }
      return find_plume_->step(p, upflow_rad(), mission_.area_m);
    case Mode::kMaintainPlume:
      return maintain_plume_.step(upflow_rad(), activity_, cross_sign_);
    case Mode::kReacquirePlume:
      if (const auto wait = wait_turn(p)) return *wait;
      return reacquire_plume_->step(p);
    case Mode::kReturnHome:
      return return_home_.step(p, mission_.home_m);
    case Mode::kDone:
      break;
  }
  return Command{state_.psi_rad, params_.dynamics.speed_min_mps};
}

void VehicleAgent::set_neighbours(const Eigen::Vector2d* positions_m, int count) {
  assert(count >= 0 && (count == 0 || positions_m));
  neighbour_count_ = std::clamp(count, 0, kMaxNeighbours);
  std::copy(positions_m, positions_m + neighbour_count_, neighbours_m_.begin());
}

void VehicleAgent::add_swarm_lcdp(const Lcdp& lcdp) {
  if (params_.cooperation.cloverleaf_turns) turns_.observe(lcdp);
  push_swarm_lcdp(lcdp);
}

void VehicleAgent::push_swarm_lcdp(const Lcdp& lcdp) {
  if (!reads_swarm_ || swarm_queue_.full()) return;
  Lcdp l = lcdp;
  l.index = static_cast<std::uint32_t>(swarm_queue_.size());
  swarm_queue_.push(l);
}

void VehicleAgent::add_swarm_declaration(std::string_view declarator) {
  for (const DeclaratorSlot& slot : declarators_) {
    if (!slot.declarator->reads_swarm_lcdps() || slot.declarator->name() != declarator) continue;
    cooperative_declaration_seen_ = true;
    if (params_.cooperation.declaration_ends_search) search_ended_by_swarm_ = true;
  }
}

bool VehicleAgent::turns_apply() const {
  const CooperationParams& c = params_.cooperation;
  return c.cloverleaf_turns && (!c.turns_after_cooperative_declaration || cooperative_declaration_seen_);
}

// Reacquire-Plume's turn (cloverleaf_turns.h): while a neighbour ranked
// before this vehicle claims the place of its LCDP, circle the station; when
// the last claim lapses, fly the cloverleaf from the start around the most
// recent of its LCDP and the claims it waited on.
std::optional<Command> VehicleAgent::wait_turn(const Eigen::Vector2d& p) {
  if (!turns_apply()) return std::nullopt;
  const CloverleafTurns::Claims claims = turns_.claims_on(cloverleaf_lcdp_, t_s_, neighbours_m_.data(), neighbour_count_);
  if (claims.count > 0 && waited_s_ < params_.cooperation.turn_wait_max_s) {
    waited_s_ += period_steps_ * period_dt_s_;
    if (!waiting_turn_ || claims.latest.t_s > claim_waited_on_.t_s) claim_waited_on_ = claims.latest;
    waiting_turn_ = true;
    const Eigen::Vector2d station = turns_.station_m(cloverleaf_lcdp_, p, claims.count, mission_.area_m);
    return CloverleafTurns::circle(p, station, params_.reacquire_plume.speed_mps);
  }
  if (waiting_turn_) {
    waiting_turn_ = false;
    if (claim_waited_on_.t_s > cloverleaf_lcdp_.t_s) cloverleaf_lcdp_ = claim_waited_on_;
    reacquire_plume_->start(cloverleaf_lcdp_, p, cloverleaf_side_);
  }
  return std::nullopt;
}

void VehicleAgent::plan_period(int n_steps, double dt_s, Pose* poses_out) {
  assert(n_steps >= 1 && n_steps <= kMaxStepsPerPeriod && dt_s > 0.0 && poses_out);
  // The lower layers decide first, so their state (sweep side, cloverleaf
  // subgoals) moves on as without a neighbour; avoidance then overrides the
  // command for this period (subsumption) in every mode but Done.
  command_ = decide();
  avoid_neighbours();
  const Eigen::Vector2d current = params_.advect_by_current ? flow_mps_ : Eigen::Vector2d::Zero();
  const double t0 = t_s_;
  for (int j = 0; j < n_steps; ++j) {
    Pose p = pose();
    p.t_s = t0 + j * dt_s;
    poses_out[j] = p;
    period_poses_[j] = p;
    // The autopilots run every dt under the period's command.
    dynamics_.step(state_, autopilot_.control(state_, command_), current, dt_s);
  }
  t_s_ = t0 + n_steps * dt_s;
  period_steps_ = n_steps;
  period_dt_s_ = dt_s;
}

void VehicleAgent::avoid_neighbours() {
  avoiding_ = false;
  // Our position at the neighbours' time: the last pose of the previous period.
  const bool have_last = period_steps_ > 0;
  const Eigen::Vector2d p = have_last ? period_poses_[period_steps_ - 1].p_m : Eigen::Vector2d(state_.x_m, state_.y_m);
  const double period_s = period_steps_ * period_dt_s_;
  if (neighbour_count_ > 0 && mode_ != Mode::kDone && params_.avoidance.enabled) {
    // A neighbour is the one of the previous period nearest to it, if it
    // could have got there; velocities are differences over one period, ours
    // from the same kind of poses, so a pair's estimates are exact opposites.
    const double gate_m = 1.5 * params_.dynamics.speed_max_mps * period_s + 0.5;
    const bool own_velocity = have_last && have_previous_last_p_;
    for (int i = 0; i < neighbour_count_; ++i) {
      NeighbourTrack& t = tracks_[i];
      t.p_m = neighbours_m_[i];
      t.has_velocity = false;
      t.match = -1;
      if (!own_velocity) continue;
      int nearest = -1;
      double nearest_m = gate_m;
      for (int j = 0; j < previous_neighbour_count_; ++j) {
        const double d_m = (previous_neighbours_m_[j] - t.p_m).norm();
        if (d_m <= nearest_m) {
          nearest = j;
          nearest_m = d_m;
        }
      }
      if (nearest < 0) continue;
      t.relative_velocity_mps = (t.p_m - previous_neighbours_m_[nearest]) / period_s - (p - previous_last_p_m_) / period_s;
      t.has_velocity = true;
      t.match = nearest;
    }
    const double upflow = have_flow_ ? upflow_rad() : std::numeric_limits<double>::quiet_NaN();
    if (const auto c = avoidance_.step(p, state_.psi_rad, tracks_.data(), neighbour_count_, upflow)) {
      command_ = *c;
      avoiding_ = true;
    }
  } else {
    avoidance_.forget();
  }
  // The neighbours count for this period only.
  std::copy_n(neighbours_m_.begin(), neighbour_count_, previous_neighbours_m_.begin());
  previous_neighbour_count_ = neighbour_count_;
  neighbour_count_ = 0;
  previous_last_p_m_ = p;
  have_previous_last_p_ = have_last;
}

void VehicleAgent::absorb(const Sample* samples, int n) {
  assert(n == period_steps_ && "absorb() takes the samples of the last plan_period");
  const double tau = params_.flow_filter_time_constant_s;
  const double alpha = tau > 0.0 ? std::min(1.0, period_dt_s_ / tau) : 1.0;
  for (int j = 0; j < n; ++j) {
    const Sample& s = samples[j];
    if (!have_flow_) {
      flow_mps_ = s.flow_measured_mps;
      have_flow_ = true;
    } else {
      flow_mps_ += alpha * (s.flow_measured_mps - flow_mps_);
    }
    if (!s.detected || !is_tracing(mode_)) continue;
    if (waiting_turn_) continue;  // a vehicle at its station holds it: no tracing into the claimed place
    have_detection_ = true;
    last_detection_t_s_ = period_poses_[j].t_s;
    last_detection_p_m_ = period_poses_[j].p_m;
    last_detection_flow_rad_ = std::atan2(flow_mps_.y(), flow_mps_.x());
    if (mode_ == Mode::kMaintainPlume) {
      if (activity_ == MaintainActivity::kTrackOut) cross_sign_ = -cross_sign_;  // new contact: counter-turn
      activity_ = MaintainActivity::kTrackIn;
    } else {  // Find-Plume or Reacquire-Plume: Maintain-Plume inhibits both
      contact_leaf_ = mode_ == Mode::kReacquirePlume ? static_cast<std::uint8_t>(reacquire_plume_->leaf()) : 0;
      if (mode_ == Mode::kReacquirePlume) cloverleaf_side_ = reacquire_plume_->side();
      set_mode(Mode::kMaintainPlume);
      activity_ = MaintainActivity::kTrackIn;
      cross_sign_ = crossing_sign(period_poses_[j].heading_rad);
    }
  }
  after_samples();
}

void VehicleAgent::record_lcdp() {
  assert(have_detection_);
  const Lcdp l{last_detection_t_s_, last_detection_p_m_, last_detection_flow_rad_,
               static_cast<std::uint32_t>(queue_.size()), contact_leaf_};
  queue_.push(l);
  push_swarm_lcdp(l);
  new_lcdps_.push_back(l);
}

void VehicleAgent::after_samples() {
  const Eigen::Vector2d p(state_.x_m, state_.y_m);
  if (mode_ == Mode::kMaintainPlume) {
    const double since = t_s_ - last_detection_t_s_;
    if (maintain_plume_.still_active(since)) {
      activity_ = maintain_plume_.activity(since);
    } else {
      record_lcdp();  // Maintain-Plume hands over to Reacquire-Plume
      set_mode(Mode::kReacquirePlume);
      cloverleaf_lcdp_ = queue_.most_recent(0);
      reacquire_plume_->start(cloverleaf_lcdp_, cloverleaf_reference_m(p), cloverleaf_side_);
    }
  }
  if (mode_ == Mode::kReacquirePlume && !waiting_turn_) {
    reacquire_plume_->advance(p);
    if (reacquire_plume_->finished()) {
      cloverleaf_side_ = reacquire_plume_->side();
      set_mode(Mode::kFindPlume);
      find_started_ = false;  // sweep again from here
    }
  }
  if (is_tracing(mode_)) run_declarators();
  if (is_tracing(mode_) && search_ended_by_swarm_) set_mode(Mode::kReturnHome);
  if (is_tracing(mode_) && t_s_ >= mission_.t_start_s + mission_.t_max_s) {
    set_mode(Mode::kReturnHome);
  }
  if (mode_ == Mode::kReturnHome && return_home_.arrived(p, mission_.home_m)) {
    set_mode(Mode::kDone);
  }
}

// The point the first leaf turns away from: the vehicle itself, or (coordinated)
// the nearest neighbour of the last period within the avoidance engage distance,
// so two vehicles at one LCDP fly their first leaves to opposite sides.
Eigen::Vector2d VehicleAgent::cloverleaf_reference_m(const Eigen::Vector2d& p) const {
  if (!params_.cooperation.cloverleaf_away_from_neighbours) return p;
  const Eigen::Vector2d& c = queue_.most_recent(0).p_m;
  double nearest_m = params_.avoidance.engage_distance_m;
  Eigen::Vector2d reference = p;
  for (int i = 0; i < previous_neighbour_count_; ++i) {
    const double d_m = (previous_neighbours_m_[i] - c).norm();
    if (d_m < nearest_m) {
      nearest_m = d_m;
      reference = previous_neighbours_m_[i];
    }
  }
  return reference;
}

void VehicleAgent::run_declarators() {
  if (declarators_.empty() || (queue_.empty() && swarm_queue_.empty())) return;
  // The up-flow order is recomputed from the flow measured now.
  const double flow_rad = std::atan2(flow_mps_.y(), flow_mps_.x());
  queue_.set_flow_direction(flow_rad);
  if (reads_swarm_) swarm_queue_.set_flow_direction(flow_rad);
  bool all_declared = true;
  bool cooperative_declared = false;
  for (DeclaratorSlot& slot : declarators_) {
    const bool swarm = slot.declarator->reads_swarm_lcdps();
    const LcdpQueue& q = swarm ? swarm_queue_ : queue_;
    if (!slot.declared && !q.empty()) {
      if (const auto d = slot.declarator->evaluate_at(q, t_s_)) {
        slot.declared = true;  // each declarator declares once
        const Declaration decl{slot.declarator->name(), t_s_, d->p_m, d->lcdps_used};
        declarations_.push_back(decl);
        new_declarations_.push_back(decl);
      }
    }
    all_declared = all_declared && slot.declared;
    cooperative_declared = cooperative_declared || (swarm && slot.declared);
  }
  cooperative_declaration_seen_ = cooperative_declaration_seen_ || cooperative_declared;
  // Declare-Source: every enabled declarator has declared (or, if the
  // scenario says so, a cooperative one) -> return home.
  if (all_declared || (cooperative_declared && params_.cooperation.declaration_ends_search)) {
    set_mode(Mode::kReturnHome);
  }
}

}  // namespace plume::vehicles
