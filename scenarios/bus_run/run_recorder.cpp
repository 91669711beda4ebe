#include "scenarios/bus_run/run_recorder.h"

#include <algorithm>
#include <cstdio>

#include "components/run_phase.h"
#include "components/topics.h"
#include "scenarios/single_run.h"
#include "vehicles/mode.h"

namespace plume::scenarios {

namespace msg = plume_msgs::msg;
namespace topics = components::topics;

namespace {
constexpr const char* kWorld = "world";
using components::SampleOrigin;
}  // namespace

RunRecorder::RunRecorder(components::Bus& bus, RunRecorderConfig config)
    : config_(std::move(config)),
      closest_(config_.vehicles.size()),
      senders_("plume scorer (run " + config_.run_id + ")"),
      announce_out_(bus.advertise(topics::kVehicleAnnounce)),
      state_in_(bus.subscribe(topics::kVehicleState,
                              [this](const msg::VehicleState& s, const SampleOrigin& o) { on_state(s, o); })),
      reading_in_(bus.subscribe(topics::kSensorReading,
                                [this](const msg::SensorReading& r, const SampleOrigin& o) { on_reading(r, o); })),
      lcdp_in_(bus.subscribe(topics::kLcdpEvent,
                             [this](const msg::LcdpEvent& e, const SampleOrigin& o) { on_lcdp(e, o); })),
      declaration_in_(bus.subscribe(topics::kSourceDeclaration, [this](const msg::SourceDeclaration& d,
                                                                       const SampleOrigin& o) {
        on_declaration(d, o);
      })),
      status_in_(bus.subscribe(topics::kRunStatus,
                               [this](const msg::RunStatus& s, const SampleOrigin& o) { on_status(s, o); })),
      info_in_(bus.subscribe(topics::kRunInfo, [this](const msg::RunInfo& i, const SampleOrigin& o) { on_info(i, o); })),
      announce_in_(bus.subscribe(topics::kVehicleAnnounce, [this](const msg::VehicleAnnounce& a,
                                                                  const SampleOrigin& o) { on_announce(a, o); })) {
  for (std::size_t i = 0; i < config_.vehicles.size(); ++i) {
    const auto& [id, declarators] = config_.vehicles[i];
    auto [it, inserted] = tracks_.try_emplace(id, Track{VehicleRunResult{}, ProximityTracker(config_.scoring.source_m,
                                                                                              config_.scoring.success_radius_m),
                                                        {}, {}, 0, false});
    it->second.out.id = id;
    it->second.index = i;
    it->second.out.declarators = declarators;
  }
}

// The world is whoever first sends this run's RunInfo with the scenario's
// times; a RunInfo that does not match them is no world of this run.
void RunRecorder::on_info(const msg::RunInfo& info, const SampleOrigin& origin) {
  if (info.run_id() != config_.run_id.c_str()) return;
  world::Reason why = world::check_run_info(info, config_.run_id);
  if (!why && (info.t_start_s() != config_.t_start_s || info.dt_s() != config_.dt_s)) {
    why = "RunInfo t_start_s = " + std::to_string(info.t_start_s()) + ", dt_s = " + std::to_string(info.dt_s()) +
          ": expected the scenario's " + std::to_string(config_.t_start_s) + ", " + std::to_string(config_.dt_s);
  }
  if (why) {
    senders_.say_once(origin, "RunInfo", "ignoring a RunInfo from participant " + origin.text() + ": " + *why);
    return;
  }
  if (!senders_.bind(kWorld, origin, "RunInfo") || !limits_.run_id.empty()) return;
  std::vector<world::KnownVehicle> known;
  for (const auto& [id, declarators] : config_.vehicles) known.push_back({id, declarators});
  limits_ = world::sample_limits(info, std::move(known));
}

// A vehicle's participant is the one that announced its id, as the world binds it.
void RunRecorder::on_announce(const msg::VehicleAnnounce& a, const SampleOrigin& origin) {
  if (a.kind() == msg::VehicleAnnounce_Constants::KIND_OBSERVER) return;
  if (a.run_id().size() > 0 && a.run_id() != config_.run_id.c_str()) return;
  if (!track(a.vehicle_id().to_string())) return;  // the world refuses it too
  senders_.bind(a.vehicle_id().to_string(), origin, "VehicleAnnounce");
}

RunRecorder::Track* RunRecorder::speaker(const std::string& id, const SampleOrigin& origin, const char* what) {
  Track* t = track(id);
  if (!t || !senders_.admits(id, origin, what) || t->out.rejected_reason) return nullptr;
  return t;
}

void RunRecorder::record_gap(const Track& t, const char* what, std::uint32_t first, std::uint32_t next) {
  if (gap_) return;
  gap_ = "the record of " + t.out.id + " is incomplete: its " + what + " of period" +
         (next - first > 1 ? "s " + std::to_string(first) + " to " + std::to_string(next - 1)
                           : " " + std::to_string(first)) +
         " never arrived (period " + std::to_string(next) + " did): lost in transport";
  std::fprintf(stderr, "%s: %s\n", senders_.who().c_str(), gap_->c_str());
}

void RunRecorder::reject(Track& t, const std::string& reason) {
  t.out.rejected_reason = reason;
  std::fprintf(stderr, "%s: vehicle %s rejected: %s\n", senders_.who().c_str(), t.out.id.c_str(), reason.c_str());
  maybe_finish();
}

bool RunRecorder::from_world(const SampleOrigin& origin, const char* what, const world::Reason& why) {
  if (!senders_.admits(kWorld, origin, what)) return false;
  if (!why) return true;
  senders_.say_once(origin, std::string("invalid ") + what, std::string("ignoring an invalid ") + what + ": " + *why);
  return false;
}

void RunRecorder::on_lcdp(const msg::LcdpEvent& e, const SampleOrigin& origin) {
  Track* t = speaker(e.vehicle_id().to_string(), origin, "LcdpEvent");
  if (!t) return;
  if (const world::Reason why = world::check_lcdp_event(e, limits_)) return reject(*t, *why);
  t->out.lcdps.push_back({mission_t(e.t_s()), Eigen::Vector2d(e.x_m(), e.y_m()), e.flow_direction_rad(), e.contact_leaf()});
}

void RunRecorder::on_declaration(const msg::SourceDeclaration& d, const SampleOrigin& origin) {
  Track* t = speaker(d.vehicle_id().to_string(), origin, "SourceDeclaration");
  if (!t) return;
  if (const world::Reason why = world::check_source_declaration(d, limits_)) return reject(*t, *why);
  DeclarationRecord r{d.declarator().to_string(), mission_t(d.t_s()), Eigen::Vector2d(d.x_m(), d.y_m()),
                      d.lcdps_used()};
  // SourceDeclaration is keyed by vehicle and declarator, and a DDS reader
  // hands over one instance after the other: two declarators that declare in
  // one period arrive in key order, not in the order the vehicle published
  // them (siz_f before siz_t). Kept in (time, the vehicle's declarator order)
  // — the order a vehicle publishes in, and the in-process bus delivers.
  const auto& names = t->out.declarators;
  const auto rank = [&names](const DeclarationRecord& x) {
    return std::make_pair(x.t_s, std::find(names.begin(), names.end(), x.declarator) - names.begin());
  };
  auto& kept = t->out.declarations;
  kept.insert(std::upper_bound(kept.begin(), kept.end(), r,
                               [&rank](const DeclarationRecord& a, const DeclarationRecord& b) {
                                 return rank(a) < rank(b);
                               }),
              std::move(r));
}

void RunRecorder::on_status(const msg::RunStatus& s, const SampleOrigin& origin) {
  if (s.run_id() != config_.run_id.c_str()) return;
  // Before RunInfo binds the world, a status can only be its "waiting": nothing to record.
  if (!senders_.bound(kWorld) || !from_world(origin, "RunStatus", world::check_run_status(s, limits_))) return;
  for (const auto& id : s.lost_vehicle_ids())
    if (Track* t = track(id.to_string())) t->out.lost = true;
  if (components::run_ended(s.phase())) {
    run_over_ = true;
    final_period_ = s.period();
    end_t_s_ = mission_t(s.t_s());
    maybe_finish();
  }
}

void RunRecorder::step(Clock::time_point) {
  if (announced_) return;
  const std::size_t vehicles = config_.vehicles.size();
  // Event writers are not counted: a vehicle need not have them (a foreign
  // one may only declare), and native vehicles check their own event writers
  // have matched every observer before their first answer.
  if (reading_in_.matched_writers() < 1 || status_in_.matched_writers() < 1 ||
      state_in_.matched_writers() < vehicles) {
    return;
  }
  // Everything the run sends comes after this announce: know who may send it
  // first, and have matched each vehicle's own VehicleState writer — a
  // stranger's writers count toward matched_writers() too, and a sample of a
  // writer not matched yet is dropped (its period 0 would be missing: gap()).
  if (!senders_.bound(kWorld)) return;
  for (const auto& [id, t] : tracks_)
    if (!senders_.bound(id) || !state_in_.matched_writer_of(*senders_.owner(id))) return;
  msg::VehicleAnnounce a;
  a.vehicle_id("scorer");
  a.run_id(config_.run_id);
  a.kind(msg::VehicleAnnounce_Constants::KIND_OBSERVER);
  announce_out_.publish(a);
  announced_ = true;
}

// The world's end (RunStatus) and the vehicles' last answers travel on
// different topics, so across processes the end may come first: finish once
// every vehicle is accounted for — lost, done earlier, or its answer to the
// world's last period is in.
void RunRecorder::maybe_finish() {
  if (!run_over_ || finished_) return;
  for (const auto& [id, t] : tracks_) {
    const bool accounted = t.out.lost || t.out.rejected_reason || t.out.mission_complete ||
                           (t.has_state && t.last_period >= final_period_);
    if (!accounted) return;
  }
  finished_ = true;
}

std::vector<std::string> RunRecorder::still_present(const std::vector<std::string>& ids) const {
  std::vector<std::string> present;
  for (const auto& id : ids) {
    const auto it = tracks_.find(id);
    const SampleOrigin* origin = senders_.owner(id);
    if (it == tracks_.end() || !origin || it->second.out.lost || it->second.out.rejected_reason) continue;
    if (state_in_.matched_writer_of(*origin) || lcdp_in_.matched_writer_of(*origin) ||
        declaration_in_.matched_writer_of(*origin)) {
      present.push_back(id);
    }
  }
  return present;
}

RunRecorder::Track* RunRecorder::track(const std::string& id) {
  auto it = tracks_.find(id);
  return it == tracks_.end() ? nullptr : &it->second;
}

void RunRecorder::on_state(const msg::VehicleState& s, const SampleOrigin& origin) {
  Track* t = speaker(s.vehicle_id().to_string(), origin, "VehicleState");
  if (!t) return;
  if (const world::Reason why = world::check_vehicle_state(s, limits_)) return reject(*t, *why);
  // A re-sent answer repeats a period already seen: keep the first copy.
  if (t->has_state && s.period() <= t->last_period) return;
  const std::uint32_t expected = t->has_state ? t->last_period + 1 : 0;
  if (s.period() != expected) return record_gap(*t, "VehicleState", expected, s.period());
  t->has_state = true;
  t->last_period = s.period();
  t->out.end_t_s = mission_t(s.t_s());
  t->out.mission_complete = s.mission_complete();
  if (!t->out.search_over_t_s && search_over(static_cast<vehicles::Mode>(s.mode()))) {
    t->out.search_over_t_s = t->out.end_t_s;
  }
  maybe_finish();
  observe_separation(*t, s);
  for (const auto& p : s.poses()) t->near.observe(mission_t(p.t_s()), Eigen::Vector2d(p.x_m(), p.y_m()));
  if (config_.record_trace && !s.poses().empty()) {
    t->pending_poses.emplace(s.period(), s);
    trace_period(*t, s.period());
  }
}

// The world samples answer k's poses in its period k, every vehicle's at the
// same world steps: pair them with the other answers of period k.
void RunRecorder::observe_separation(const Track& t, const msg::VehicleState& s) {
  if (s.poses().empty()) return;  // mission complete: no longer in the world
  std::vector<Eigen::Vector2d> track_m;
  track_m.reserve(s.poses().size());
  for (const auto& p : s.poses()) track_m.emplace_back(p.x_m(), p.y_m());
  auto& answers = period_tracks_[s.period()];
  for (const auto& [other, other_m] : answers) {
    closest_.observe_pair(t.index, other, track_m.data(), other_m.data(), std::min(track_m.size(), other_m.size()));
  }
  answers.emplace_back(t.index, std::move(track_m));
  // Periods every running vehicle has answered can take no more answers.
  std::uint32_t oldest_open = s.period();
  for (const auto& [id, other] : tracks_) {
    if (other.out.lost || other.out.mission_complete) continue;
    oldest_open = std::min(oldest_open, other.has_state ? other.last_period : 0U);
  }
  period_tracks_.erase(period_tracks_.begin(), period_tracks_.lower_bound(oldest_open));
}

// SensorReading k holds the samples taken at VehicleState (k-1)'s poses.
void RunRecorder::on_reading(const msg::SensorReading& r, const SampleOrigin& origin) {
  if (!from_world(origin, "SensorReading", world::check_sensor_reading(r, limits_))) return;
  if (!config_.record_trace || r.samples().empty() || r.period() == 0) return;
  Track* t = track(r.vehicle_id().to_string());
  if (!t) return;
  t->pending_samples.emplace(r.period() - 1, r);  // a re-sent reading finds its slot taken
  trace_period(*t, r.period() - 1);
}

// Appends period k to the trace once both its poses and its samples are in.
// Periods complete in order: the world sends reading k+1 only after answer k.
void RunRecorder::trace_period(Track& t, std::uint32_t period) {
  auto poses_it = t.pending_poses.find(period);
  auto samples_it = t.pending_samples.find(period);
  if (poses_it == t.pending_poses.end() || samples_it == t.pending_samples.end()) return;
  const auto& state = poses_it->second;
  const auto& poses = state.poses();
  const auto& samples = samples_it->second.samples();
  const std::size_t n = std::min(poses.size(), samples.size());
  for (std::size_t j = 0; j < n; ++j) {
    const auto& p = poses[j];
    const auto& s = samples[j];
    t.out.trace.push_back({mission_t(p.t_s()), Eigen::Vector2d(p.x_m(), p.y_m()), p.heading_rad(), state.mode(),
                           s.detected(), s.concentration()});
  }
  t.pending_poses.erase(t.pending_poses.begin(), std::next(poses_it));
  t.pending_samples.erase(t.pending_samples.begin(), std::next(samples_it));
}

// Mission time the way the direct loop computes it, so results compare equal.
double RunRecorder::mission_t(double world_t_s) const {
  return mission_time_s(world_t_s, config_.t_start_s, config_.dt_s);
}

RunResult RunRecorder::result() const {
  RunResult r;
  r.run_index = config_.run_index;
  r.run_seed = config_.run_seed;
  r.end_t_s = end_t_s_;
  for (const auto& [id, declarators] : config_.vehicles) {
    const Track& t = tracks_.at(id);
    VehicleRunResult v = t.out;
    v.first_near_source_t_s = t.near.first_t_s();
    v.closest_neighbour_m = closest_.of(t.index);
    r.vehicles.push_back(std::move(v));
  }
  return r;
}

}  // namespace plume::scenarios
