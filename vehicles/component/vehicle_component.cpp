#include "vehicles/component/vehicle_component.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/run_phase.h"
#include "components/topics.h"
#include "vehicles/vehicle_key.h"

namespace plume::vehicles {

namespace msg = plume_msgs::msg;
namespace topics = components::topics;

namespace {
constexpr const char* kWorld = "world";  // the one sender a vehicle binds
// The agent's Mode values are the wire's VehicleState.mode codes (mode.h).
namespace modes = msg::VehicleState_Constants;
static_assert(static_cast<std::uint8_t>(Mode::kFindPlume) == modes::MODE_FIND_PLUME);
static_assert(static_cast<std::uint8_t>(Mode::kMaintainPlume) == modes::MODE_MAINTAIN_PLUME);
static_assert(static_cast<std::uint8_t>(Mode::kReacquirePlume) == modes::MODE_REACQUIRE_PLUME);
static_assert(static_cast<std::uint8_t>(Mode::kReturnHome) == modes::MODE_RETURN_HOME);
static_assert(static_cast<std::uint8_t>(Mode::kDone) == modes::MODE_DONE);
}  // namespace

VehicleComponent::VehicleComponent(components::Bus& bus, VehicleComponentConfig config)
    : config_(std::move(config)),
      world_("plume vehicle " + config_.id + " (run " + config_.run_id + ")"),
      announce_out_(bus.advertise(topics::kVehicleAnnounce)),
      state_out_(bus.advertise(topics::kVehicleState)),
      lcdp_out_(bus.advertise(topics::kLcdpEvent)),
      declaration_out_(bus.advertise(topics::kSourceDeclaration)),
      info_in_(bus.subscribe(topics::kRunInfo,
                             [this](const msg::RunInfo& i, const components::SampleOrigin& o) { on_info(i, o); })),
      // Its own readings only: over DDS it matches the world's writer for its id alone.
      reading_in_(bus.subscribe_to_key(topics::kSensorReading, config_.id,
                                       [this](const msg::SensorReading& r, const components::SampleOrigin& o) {
                                         on_reading(r, o);
                                       })),
      status_in_(bus.subscribe(topics::kRunStatus, [this](const msg::RunStatus& s, const components::SampleOrigin& o) {
        if (!config_.run_id.empty() && s.run_id() != config_.run_id.c_str()) return;
        // Before its RunInfo a status can only be the world's "waiting": nothing to act on.
        if (!world_.bound(kWorld) || !world_.admits(kWorld, o, "RunStatus")) return;
        if (components::run_ended(s.phase())) {
          run_over_ = true;
          end_reason_ = s.reason().to_string();
        }
      })) {
  if (config_.id.empty() || config_.id.size() > 31) {
    throw std::invalid_argument("vehicle id '" + config_.id + "' must have 1 to 31 characters");
  }
  answer_.vehicle_id(config_.id);
  msg::VehicleAnnounce a;
  a.vehicle_id(config_.id);
  a.run_id(config_.run_id);
  a.home_x_m(config_.home_m.x());
  a.home_y_m(config_.home_m.y());
  a.kind(msg::VehicleAnnounce_Constants::KIND_NATIVE);
  announce_out_.publish(a);
}

void VehicleComponent::on_info(const msg::RunInfo& info, const components::SampleOrigin& origin) {
  if (agent_) return;
  if (!config_.run_id.empty() && info.run_id() != config_.run_id.c_str()) return;
  // A RunInfo no world would send is refused, not obeyed (its sender stays unbound).
  const bool usable = info.steps_per_period() >= 1 &&
                      info.steps_per_period() <= static_cast<std::uint32_t>(VehicleAgent::kMaxStepsPerPeriod) &&
                      std::isfinite(info.dt_s()) && info.dt_s() > 0.0 && std::isfinite(info.t_start_s()) &&
                      std::isfinite(info.t_max_s()) && info.t_max_s() > 0.0 &&
                      std::isfinite(info.area_x_min_m()) && std::isfinite(info.area_x_max_m()) &&
                      std::isfinite(info.area_y_min_m()) && std::isfinite(info.area_y_max_m()) &&
                      info.area_x_min_m() < info.area_x_max_m() && info.area_y_min_m() < info.area_y_max_m();
  if (!usable) {
    world_.say_once(origin, "RunInfo", "ignoring a RunInfo from participant " + origin.text() +
                                           ": its steps per period, times or area are not a run's");
    return;
  }
  if (!world_.bind(kWorld, origin, "RunInfo")) return;
  MissionContext mission;
  mission.home_m = config_.home_m;
  mission.t_start_s = info.t_start_s();
  mission.t_max_s = info.t_max_s();
  mission.vehicle_key = vehicles::vehicle_key(config_.id);
  mission.area_m = Eigen::AlignedBox2d(Eigen::Vector2d(info.area_x_min_m(), info.area_y_min_m()),
                                       Eigen::Vector2d(info.area_x_max_m(), info.area_y_max_m()));
  steps_per_period_ = static_cast<int>(info.steps_per_period());
  // The last period the mission window can hold (T_max is mission time, so
  // from t_start); a reading beyond it is no round of this run.
  last_period_ = static_cast<std::uint32_t>(
      std::min(std::ceil(info.t_max_s() / (info.steps_per_period() * info.dt_s())) + 2.0, 4.0e9));
  expected_observers_ = info.expected_observers();
  dt_s_ = info.dt_s();
  agent_ = config_.parts ? std::make_unique<VehicleAgent>(config_.agent, mission, config_.parts())
                        : std::make_unique<VehicleAgent>(config_.agent, mission);
  poses_.resize(static_cast<std::size_t>(steps_per_period_));
  samples_.resize(static_cast<std::size_t>(steps_per_period_));
  answer_.poses().reserve(static_cast<std::size_t>(steps_per_period_));
  neighbours_.reserve(VehicleAgent::kMaxNeighbours);
}

void VehicleComponent::on_reading(const msg::SensorReading& reading, const components::SampleOrigin& origin) {
  if (!agent_ || reading.vehicle_id() != config_.id.c_str()) return;
  if (!world_.admits(kWorld, origin, "SensorReading")) return;
  // Answer only once the world and every observer can hear us; until then
  // the world re-sends the round.
  if (!outputs_matched()) return;
  switch (follower_.on_round(reading.period())) {
    case components::LockstepFollower::Action::kIgnore:
      return;
    case components::LockstepFollower::Action::kRepeat:
      state_out_.publish(answer_);
      return;
    case components::LockstepFollower::Action::kCompute:
      break;
  }
  // Round k carries what the other vehicles published in round k-1 (the
  // world waited for it): it joins the swarm queue before this round's samples.
  for (const auto& e : reading.swarm_lcdps()) {
    if (e.vehicle_id() == config_.id.c_str()) continue;
    agent_->add_swarm_lcdp({e.t_s(), Eigen::Vector2d(e.x_m(), e.y_m()), e.flow_direction_rad(), e.index(),
                            e.contact_leaf(), vehicles::vehicle_key(e.vehicle_id().c_str())});
  }
  for (const auto& d : reading.swarm_declarations()) {
    if (d.vehicle_id() != config_.id.c_str()) agent_->add_swarm_declaration(d.declarator().to_string());
  }
  // Round k carries the samples of period k-1, taken at the poses we sent —
  // unless rounds were missed, which only a paced (real-time) world lets
  // happen: then the samples were taken at older poses and are not ours to
  // absorb, and the vehicle dead-reckons through the missed periods so its
  // clock is the world's again (a real vehicle does not stop either).
  if (reading.period() > last_period_) {
    world_.say_once(origin, "SensorReading",
                    "ignoring SensorReading of period " + std::to_string(reading.period()) + " from participant " +
                        origin.text() + ": the mission ends by period " + std::to_string(last_period_));
    return;
  }
  const auto& in = reading.samples();
  const bool in_step = planned_periods_ == reading.period();
  while (planned_periods_ < reading.period() && !agent_->mission_complete()) {
    agent_->plan_period(steps_per_period_, dt_s_, poses_.data());
    ++planned_periods_;
  }
  if (in_step && !in.empty()) {
    const std::size_t n = std::min(in.size(), samples_.size());
    for (std::size_t j = 0; j < n; ++j) {
      samples_[j] = {in[j].t_s(), in[j].detected(), in[j].concentration(),
                     Eigen::Vector2d(in[j].flow_u_mps(), in[j].flow_v_mps())};
    }
    agent_->absorb(samples_.data(), static_cast<int>(n));
    publish_events();
  }

  answer_.period(reading.period());
  answer_.t_s(agent_->time_s());
  answer_.speed_mps(agent_->state().u_mps);
  answer_.mode(static_cast<std::uint8_t>(agent_->mode()));
  answer_.mission_complete(agent_->mission_complete());
  answer_.lcdps_published(lcdps_published_);
  answer_.declarations_published(declarations_published_);
  // The other vehicles' last poses of the period just sampled, by id.
  const auto& others = reading.neighbours();
  neighbours_.clear();
  for (const auto& n : others) neighbours_.emplace_back(n.x_m(), n.y_m());
  agent_->set_neighbours(neighbours_.data(), static_cast<int>(neighbours_.size()));

  auto& poses = answer_.poses();
  poses.clear();
  if (!agent_->mission_complete()) {
    agent_->plan_period(steps_per_period_, dt_s_, poses_.data());
    ++planned_periods_;
    for (const Pose& p : poses_) {
      msg::Pose2D q;
      q.t_s(p.t_s);
      q.x_m(p.p_m.x());
      q.y_m(p.p_m.y());
      q.heading_rad(p.heading_rad);
      poses.push_back(q);
    }
  }
  state_out_.publish(answer_);
}

bool VehicleComponent::outputs_matched() {
  if (!outputs_matched_) {
    outputs_matched_ = state_out_.matched_readers() >= 1 + expected_observers_ &&
                       lcdp_out_.matched_readers() >= 1 + expected_observers_ &&
                       declaration_out_.matched_readers() >= 1 + expected_observers_;
  }
  return outputs_matched_;
}

void VehicleComponent::publish_events() {
  for (const Lcdp& l : agent_->new_lcdps()) {
    msg::LcdpEvent e;
    e.vehicle_id(config_.id);
    e.index(l.index);
    e.t_s(l.t_s);
    e.x_m(l.p_m.x());
    e.y_m(l.p_m.y());
    e.flow_direction_rad(l.flow_direction_rad);
    e.contact_leaf(l.contact_leaf);
    lcdp_out_.publish(e);
    ++lcdps_published_;
  }
  for (const Declaration& d : agent_->new_declarations()) {
    msg::SourceDeclaration s;
    s.vehicle_id(config_.id);
    s.declarator(std::string(d.declarator));
    s.t_s(d.t_s);
    s.x_m(d.p_m.x());
    s.y_m(d.p_m.y());
    s.lcdps_used(d.lcdps_used);
    declaration_out_.publish(s);
    ++declarations_published_;
  }
  agent_->clear_events();
}

}  // namespace plume::vehicles
