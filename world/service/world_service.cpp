#include "world/service/world_service.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "components/topics.h"
#include "world/run_seeds.h"
#include "world/stride.h"

namespace plume::world {

namespace msg = plume_msgs::msg;
namespace phases = plume_msgs::msg::RunStatus_Constants;
namespace topics = components::topics;

namespace {
constexpr std::size_t kMaxNeighbours = 32;  // SensorReading.idl: sequence<Pose2D, 32> neighbours
// PlumeSnapshot.idl: sequence<float, 8192> filament_*, sequence<float, 4096> flow_*.
constexpr std::size_t kSnapshotMaxFilaments = 8192;
constexpr std::size_t kSnapshotMaxGridValues = 4096;
}  // namespace

WorldService::WorldService(components::Bus& bus, WorldServiceConfig config)
    : config_(std::move(config)),
      model_(config_.plume, plume_seed_for(config_.run_seed)),
      master_(config_.lockstep),
      window_{config_.spin_up_s, config_.t_max_s, config_.steps_per_period * config_.plume.dt_s},
      senders_("plume world (run " + config_.run_id + ")"),
      bus_(bus),
      info_out_(bus.advertise(topics::kRunInfo)),
      assignment_out_(bus.advertise(topics::kVehicleAssignment)),
      status_out_(bus.advertise(topics::kRunStatus)),
      snapshot_out_(bus.advertise(topics::kPlumeSnapshot)),
      clock_out_(config_.publish_clock ? bus.advertise(topics::kClock)
                                       : components::Publisher<rosgraph_msgs::msg::Clock>{}),
      announce_in_(bus.subscribe(topics::kVehicleAnnounce, [this](const msg::VehicleAnnounce& a,
                                                                   const components::SampleOrigin& o) {
        on_announce(a, o);
      })),
      state_in_(bus.subscribe(topics::kVehicleState, [this](const msg::VehicleState& s,
                                                             const components::SampleOrigin& o) { on_state(s, o); })),
      lcdp_in_(bus.subscribe(topics::kLcdpEvent, [this](const msg::LcdpEvent& e,
                                                         const components::SampleOrigin& o) { on_lcdp(e, o); })),
      declaration_in_(bus.subscribe(topics::kSourceDeclaration,
                                    [this](const msg::SourceDeclaration& d, const components::SampleOrigin& o) {
                                      on_declaration(d, o);
                                    })) {
  msg::RunInfo info;
  info.run_id(config_.run_id);
  info.scenario_name(config_.scenario_name);
  info.run_index(config_.run_index);
  info.run_seed(config_.run_seed);
  info.dt_s(config_.plume.dt_s);
  info.steps_per_period(static_cast<std::uint32_t>(config_.steps_per_period));
  info.t_start_s(config_.spin_up_s);
  info.t_max_s(config_.t_max_s);
  info.area_x_min_m(config_.plume.area.x_min_m);
  info.area_x_max_m(config_.plume.area.x_max_m);
  info.area_y_min_m(config_.plume.area.y_min_m);
  info.area_y_max_m(config_.plume.area.y_max_m);
  info.expected_vehicles(static_cast<std::uint32_t>(config_.expected_vehicles));
  info.expected_observers(static_cast<std::uint32_t>(config_.expected_observers));
  std::vector<KnownVehicle> known;
  for (const auto& id : config_.vehicle_ids) {
    const auto names = config_.vehicle_declarators.find(id);
    known.push_back({id, names == config_.vehicle_declarators.end() ? std::vector<std::string>{} : names->second});
  }
  limits_ = sample_limits(info, std::move(known));
  // Before any delivery: a DDS writer is not made inside a receive thread's handler.
  for (const auto& id : config_.vehicle_ids) reading_writer(id);
  info_out_.publish(info);
  for (msg::VehicleAssignment a : config_.assignments) {
    const std::string id = a.vehicle_id().to_string();
    const auto depth = config_.vehicle_depth_m.find(id);
    a.run_id(config_.run_id);
    a.depth_m(depth != config_.vehicle_depth_m.end() && depth->second ? *depth->second : config_.plume.source_depth_m);
    a.t_start_s(config_.spin_up_s);
    a.t_max_s(config_.t_max_s);
    assignment_out_.publish(a);
  }
  publish_status("waiting for vehicles");
}

void WorldService::on_announce(const msg::VehicleAnnounce& a, const components::SampleOrigin& origin) {
  if (phase_ != phases::PHASE_WAITING) return;  // the run's vehicles are fixed once it starts
  if (a.run_id().size() > 0 && a.run_id() != config_.run_id.c_str()) return;
  const std::string id = a.vehicle_id().to_string();
  if (a.kind() == msg::VehicleAnnounce_Constants::KIND_OBSERVER) {
    if (std::find(observers_.begin(), observers_.end(), id) == observers_.end()) observers_.push_back(id);
    return;
  }
  // Only the scenario's ids take a seat: any other never counts toward the
  // expected vehicles nor gets an instrument (and so no seed: "world/plume"
  // cannot reach the plume's own noise stream).
  const auto& ids = config_.vehicle_ids;
  if (!ids.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) {
    std::string known;
    for (const auto& k : ids) known += (known.empty() ? "" : ", ") + k;
    senders_.say_once(origin, "announce " + id,
                      "refusing the announce of '" + id + "' from participant " + origin.text() +
                          ": not a vehicle of this scenario (its vehicles: " + known + ")");
    return;
  }
  if (!senders_.bind(id, origin, "VehicleAnnounce")) return;
  if (!master_.add_participant(id)) return;
  auto& slot = vehicles_[id];
  slot.reading_out = &reading_writer(id);
  const auto depth = config_.vehicle_depth_m.find(id);
  slot.instrument = std::make_unique<Instrument>(config_.instrument, instrument_seed_for(config_.run_seed, id),
                                                 depth == config_.vehicle_depth_m.end() ? std::nullopt : depth->second);
  const auto n = static_cast<std::size_t>(config_.steps_per_period);
  slot.track_m.reserve(n);
  slot.samples.resize(n);
  slot.reading.vehicle_id(id);
  slot.reading.samples().reserve(n);
  sampled_.reserve(vehicles_.size());
  period_vehicles_.reserve(vehicles_.size());
}

void WorldService::on_state(const msg::VehicleState& s, const components::SampleOrigin& origin) {
  if (phase_ != phases::PHASE_RUNNING) return;
  const std::string id = s.vehicle_id().to_string();
  if (!senders_.admits(id, origin, "VehicleState")) return;
  auto it = vehicles_.find(id);
  if (it == vehicles_.end() || !master_.has_participant(id)) return;
  if (Reason why = config_.vehicle_ids.empty() ? std::nullopt : check_vehicle_state(s, limits_)) {
    reject(id, *why);
    return;
  }
  // A repeat of an earlier period is a re-sent answer; a later one was never asked.
  if (config_.realtime_speed <= 0.0 && s.period() > period_) {
    reject(id, *check_answer_period(s, period_));
    return;
  }
  const bool current = master_.on_answer(id, s.period());
  if (current) {
    if (Reason why = relay_.on_counts(id, s.lcdps_published(), s.declarations_published())) {
      reject(id, *why);
      return;
    }
  }
  auto& slot = it->second;
  if (config_.realtime_speed > 0.0) {
    // Paced: take the newest answer whatever its period.
    if (slot.answered && s.period() < slot.state.period()) return;
    slot.last_answer = now_;
  } else if (!current) {
    return;
  }
  slot.answered = true;
  slot.state = s;
  if (s.mission_complete() || s.poses().empty()) slot.complete = true;
}

template <class Event, class Check>
bool WorldService::admit_event(const Event& e, const components::SampleOrigin& origin, const char* what,
                               Check&& check) {
  if (phase_ != phases::PHASE_RUNNING) return false;
  const std::string id = e.vehicle_id().to_string();
  if (!senders_.admits(id, origin, what)) return false;
  if (vehicles_.find(id) == vehicles_.end() || !master_.has_participant(id)) return false;
  if (Reason why = config_.vehicle_ids.empty() ? std::nullopt : check(e, limits_)) {
    reject(id, *why);
    return false;
  }
  return true;
}

void WorldService::on_lcdp(const msg::LcdpEvent& e, const components::SampleOrigin& origin) {
  if (!admit_event(e, origin, "LcdpEvent", check_lcdp_event)) return;
  const std::string id = e.vehicle_id().to_string();
  if (Reason why = relay_.on_lcdp(id, e)) reject(id, *why);
}

// A declaration the world cannot vouch for (a foreign vehicle's own
// declarator, which only the scorer is told about) is not relayed, and the
// vehicle is not rejected for it: the scorer is the authority on declarations.
void WorldService::on_declaration(const msg::SourceDeclaration& d, const components::SampleOrigin& origin) {
  const auto not_relayed = [&](const msg::SourceDeclaration& x, const SampleLimits& l) -> Reason {
    if (Reason why = check_source_declaration(x, l)) {
      senders_.say_once(origin, "declaration", "not relaying a SourceDeclaration of " + x.vehicle_id().to_string() +
                                                   ": " + *why);
    }
    return std::nullopt;
  };
  if (!admit_event(d, origin, "SourceDeclaration", not_relayed)) return;
  if (!config_.vehicle_ids.empty() && check_source_declaration(d, limits_)) return;
  relay_.on_declaration(d.vehicle_id().to_string(), d);
}

// Lock-step: round k closes only once every event the answers count has
// arrived; a vehicle whose counted events do not come within the answer
// timeout is rejected (it claimed what it never sent).
bool WorldService::relay_complete(Clock::time_point now) {
  bool complete = true;
  for (const auto& id : master_.live()) complete = complete && relay_.complete(id);
  if (complete) {
    relay_wait_since_.reset();
    return true;
  }
  if (!relay_wait_since_) relay_wait_since_ = now;
  if (now - *relay_wait_since_ <= config_.lockstep.answer_timeout) return false;
  for (const auto& id : std::vector<std::string>(master_.live())) {
    if (!relay_.complete(id)) reject(id, relay_.missing(id) + " within the answer timeout");
  }
  relay_wait_since_.reset();
  return true;
}

// What the vehicles published in the round just closed goes to every other
// vehicle with the next reading (SensorReading.swarm_lcdps, swarm_declarations).
void WorldService::relay_events() {
  relay_.forward(relay_lcdps_, relay_declarations_);
  for (auto& [id, slot] : vehicles_) {
    auto& lcdps = slot.reading.swarm_lcdps();
    auto& declarations = slot.reading.swarm_declarations();
    lcdps.clear();
    declarations.clear();
    for (const auto& e : relay_lcdps_)
      if (e.vehicle_id() != id.c_str()) lcdps.push_back(e);
    for (const auto& d : relay_declarations_)
      if (d.vehicle_id() != id.c_str()) declarations.push_back(d);
  }
}

// The vehicle's own sample is invalid: it leaves the run, as a lost one does,
// with the reason said and kept.
void WorldService::reject(const std::string& id, const std::string& reason) {
  rejected_.emplace(id, reason);
  master_.drop(id);
  relay_.forget(id);
  std::fprintf(stderr, "%s: vehicle %s rejected: %s\n", senders_.who().c_str(), id.c_str(), reason.c_str());
  publish_status(("vehicle " + id + " rejected: " + reason).substr(0, 255));
}

std::vector<std::string> WorldService::missing_vehicles() const {
  std::vector<std::string> missing;
  for (const auto& id : config_.vehicle_ids)
    if (!master_.has_participant(id) && vehicles_.find(id) == vehicles_.end()) missing.push_back(id);
  return missing;
}

std::size_t WorldService::missing_observers() const {
  return observers_.size() >= config_.expected_observers ? 0 : config_.expected_observers - observers_.size();
}

std::string WorldService::waiting_reason() const {
  std::string text;
  for (const auto& id : missing_vehicles()) text += (text.empty() ? "" : ", ") + id;
  if (text.empty() && missing_observers() == 0) return "waiting for the readers to match";
  std::string reason = "waiting for vehicles";
  if (!text.empty()) reason += ": " + text;
  if (missing_observers() > 0) reason += "; observers missing: " + std::to_string(missing_observers());
  return reason;
}

void WorldService::spin_up() {
  phase_ = phases::PHASE_SPIN_UP;
  publish_status("spin-up");
  model_.advance(config_.spin_up_s);
}

// The step after the spin-up, so `now` (the mission's wall-clock start) is
// taken after it.
void WorldService::start_mission(Clock::time_point now) {
  phase_ = phases::PHASE_RUNNING;
  mission_started_ = now;
  next_snapshot_s_ = model_.time_s();
  for (auto& [id, slot] : vehicles_) slot.reading.t_s(model_.time_s());
  publish_status("running");
  period_ = 0;
  publish_round(now);
}

components::Publisher<msg::SensorReading>& WorldService::reading_writer(const std::string& id) {
  auto& writer = readings_out_[id];
  if (!writer) writer = bus_.advertise_to_key(topics::kSensorReading, id);
  return writer;
}

// Each seated vehicle's writer has matched that vehicle and every observer.
bool WorldService::readings_matched() const {
  for (const auto& id : master_.live()) {
    if (vehicles_.at(id).reading_out->matched_readers() < 1 + config_.expected_observers) return false;
  }
  return true;
}

void WorldService::publish_reading(const std::string& id) {
  auto& slot = vehicles_.at(id);
  slot.reading.period(period_);
  slot.reading_out->publish(slot.reading);
}

void WorldService::publish_round(Clock::time_point now) {
  // A vehicle that completed its mission leaves the lock-step.
  for (auto& [id, slot] : vehicles_)
    if (slot.complete && master_.has_participant(id)) master_.remove_participant(id);
  master_.begin_round(period_, now);
  for (const auto& id : master_.live()) publish_reading(id);
}

// One control period (world/period.h) on the vehicles' answers: each live
// vehicle that sent poses takes part with them as its track.
void WorldService::advance_period() {
  const int n = config_.steps_per_period;
  sampled_.clear();
  period_vehicles_.clear();
  for (const auto& id : master_.live()) {
    auto& slot = vehicles_.at(id);
    slot.reading.samples().clear();
    const auto& poses = slot.state.poses();
    if (slot.complete || poses.empty()) continue;
    // Lock-step: the answer is for this period. Paced: it may be older; then hold its last pose.
    slot.track_first = slot.state.period() == period_ ? 0 : poses.size() - 1;
    const std::size_t end = std::min(poses.size(), slot.track_first + static_cast<std::size_t>(n));
    slot.track_m.clear();
    for (std::size_t i = slot.track_first; i < end; ++i) slot.track_m.emplace_back(poses[i].x_m(), poses[i].y_m());
    sampled_.push_back(&slot);
    period_vehicles_.push_back({slot.instrument.get(), slot.track_m.data(), slot.track_m.size(), slot.samples.data()});
  }
  world::advance_period(model_, n, period_vehicles_.data(), period_vehicles_.size(), [this](const PlumeModel& m) {
    if (config_.snapshot_period_s > 0.0 && m.time_s() >= next_snapshot_s_) {
      publish_snapshot();
      next_snapshot_s_ += config_.snapshot_period_s;
    }
  });
  for (VehicleSlot* slot : sampled_) {
    for (const StepSample& m : slot->samples) {
      msg::SensorSample sample;
      sample.t_s(m.t_s);
      sample.concentration(m.reading.concentration);
      sample.detected(m.reading.detected);
      sample.flow_u_mps(m.reading.flow_measured_mps.x());
      sample.flow_v_mps(m.reading.flow_measured_mps.y());
      slot->reading.samples().push_back(sample);
    }
  }
  for (auto& [id, slot] : vehicles_) {
    slot.reading.t_s(model_.time_s());
    auto& neighbours = slot.reading.neighbours();
    neighbours.clear();
    const auto self = static_cast<std::size_t>(std::find(sampled_.begin(), sampled_.end(), &slot) - sampled_.begin());
    world::for_each_neighbour(period_vehicles_.data(), period_vehicles_.size(), self, n,
                              [&](std::size_t o, std::size_t j) {
                                if (neighbours.size() >= kMaxNeighbours) return;  // the wire's bound
                                neighbours.push_back(sampled_[o]->state.poses()[sampled_[o]->track_first + j]);
                              });
  }
}

void WorldService::step(Clock::time_point now) {
  now_ = now;
  switch (phase_) {
    case phases::PHASE_WAITING:
      if (master_.live().size() >= config_.expected_vehicles && observers_.size() >= config_.expected_observers &&
          readings_matched()) {
        spin_up();
      } else if (next_waiting_status_ == Clock::time_point{}) {
        next_waiting_status_ = now + std::chrono::seconds(1);
      } else if (now >= next_waiting_status_) {
        // A heartbeat that says whom the run waits for: the peers that are
        // here hear the world (their silence timeout does not run out while
        // an external vehicle takes its time), a newcomer sees what is missing.
        next_waiting_status_ = now + std::chrono::seconds(1);
        publish_status(waiting_reason());
      }
      return;
    case phases::PHASE_SPIN_UP:
      start_mission(now);
      return;
    case phases::PHASE_RUNNING:
      break;
    default:
      return;
  }

  if (config_.realtime_speed > 0.0) {
    step_realtime(now);
  } else {
    step_lockstep(now);
  }
}

void WorldService::step_lockstep(Clock::time_point now) {
  const auto silent = master_.drop_silent(now);
  for (const auto& id : silent) relay_.forget(id);
  if (!silent.empty()) publish_status("vehicle lost");
  if (!master_.round_complete()) {
    for (const auto& id : master_.due_for_resend(now)) publish_reading(id);
    return;
  }
  if (!relay_complete(now)) return;
  // Every live vehicle has answered period k with its poses for it.
  if (finish_if_over(now)) return;
  next_period(now);
}

void WorldService::step_realtime(Clock::time_point now) {
  const double period_s = config_.steps_per_period * config_.plume.dt_s;
  const auto due = mission_started_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                          (period_ + 1) * period_s / config_.realtime_speed));
  if (now < due) return;
  bool lost = false;
  for (const auto& id : std::vector<std::string>(master_.live())) {
    const auto& slot = vehicles_.at(id);
    const auto since = now - (slot.answered ? slot.last_answer : mission_started_);
    if (since > config_.lockstep.answer_timeout) {
      master_.drop(id);
      relay_.forget(id);
      lost = true;
    }
  }
  if (lost) publish_status("vehicle lost");
  if (finish_if_over(now)) return;
  next_period(now);
}

bool WorldService::finish_if_over(Clock::time_point now) {
  if (master_.live().empty()) {
    finish(master_.dropped().empty() ? "every vehicle completed its mission" : "no vehicle left", now);
    return true;
  }
  bool all_complete = true;
  for (const auto& id : master_.live()) all_complete = all_complete && vehicles_.at(id).complete;
  if (all_complete) {
    finish("every vehicle completed its mission", now);
    return true;
  }
  if (window_.over(model_.time_s())) {
    finish("T_max reached", now);
    return true;
  }
  return false;
}

void WorldService::next_period(Clock::time_point now) {
  advance_period();
  relay_events();
  ++period_;
  if (config_.publish_clock) publish_clock();
  publish_round(now);
}

void WorldService::publish_clock() {
  const double t_s = model_.time_s();
  rosgraph_msgs::msg::Clock c;
  c.clock().sec(static_cast<std::int32_t>(std::floor(t_s)));
  c.clock().nanosec(static_cast<std::uint32_t>(std::llround((t_s - std::floor(t_s)) * 1e9) % 1000000000LL));
  clock_out_.publish(c);
}

void WorldService::finish(const std::string& reason, Clock::time_point now) {
  phase_ = phases::PHASE_FINISHED;
  mission_wall_s_ = std::chrono::duration<double>(now - mission_started_).count();
  publish_status(reason);
}

void WorldService::publish_status(const std::string& reason) {
  msg::RunStatus status;
  status.run_id(config_.run_id);
  status.phase(phase_);
  status.period(period_);
  status.t_s(model_.time_s());
  status.live_vehicles(static_cast<std::uint32_t>(master_.live().size()));
  for (const auto& id : master_.dropped()) status.lost_vehicle_ids().push_back(id);
  status.reason(reason.substr(0, 255));
  status_out_.publish(status);
}

void WorldService::publish_snapshot() {
  msg::PlumeSnapshot snap;
  snap.run_id(config_.run_id);
  snap.t_s(model_.time_s());
  // The IDL bounds the sequences; a larger world sends every s-th filament
  // and every s-th grid node along each axis (world/stride.h, PlumeSnapshot.idl).
  const FilamentView f = model_.filaments();
  const std::size_t fs = stride_to_fit(f.count, kSnapshotMaxFilaments);
  for (std::size_t i = 0; i < f.count; i += fs) {
    snap.filament_x_m().push_back(static_cast<float>(f.x_m[i]));
    snap.filament_y_m().push_back(static_cast<float>(f.y_m[i]));
    snap.filament_r_m().push_back(static_cast<float>(std::sqrt(f.r_sq_m2[i])));
  }
  const FlowGridView g = model_.flow_grid();
  const std::size_t gs = grid_stride_to_fit(g.nx, g.ny, kSnapshotMaxGridValues);
  snap.grid_nx(static_cast<std::uint32_t>(kept_with_stride(g.nx, gs)));
  snap.grid_ny(static_cast<std::uint32_t>(kept_with_stride(g.ny, gs)));
  snap.grid_x0_m(g.origin_m.x());
  snap.grid_y0_m(g.origin_m.y());
  snap.grid_dx_m(g.spacing_m.x() * static_cast<double>(gs));
  snap.grid_dy_m(g.spacing_m.y() * static_cast<double>(gs));
  for (std::size_t j = 0; j < g.ny; j += gs) {
    for (std::size_t i = 0; i < g.nx; i += gs) {
      snap.flow_u_mps().push_back(static_cast<float>(g.u(i, j)));
      snap.flow_v_mps().push_back(static_cast<float>(g.v(i, j)));
    }
  }
  snapshot_out_.publish(snap);
}

}  // namespace plume::world
