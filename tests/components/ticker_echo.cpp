#include "tests/components/ticker_echo.h"

#include "components/run_phase.h"
#include "components/topics.h"

namespace plume::components::testing {

namespace msg = plume_msgs::msg;

Ticker::Ticker(Bus& bus, TickerOptions options)
    : options_(options),
      master_(options.lockstep),
      step_out_(bus.advertise(topics::kSensorReading)),
      status_out_(bus.advertise(topics::kRunStatus)),
      answer_in_(bus.subscribe(topics::kVehicleState,
                               [this](const msg::VehicleState& s) {
                                 const std::string id = s.vehicle_id().to_string();
                                 if (!master_.on_answer(id, s.period())) return;
                                 double value = 0.0;
                                 for (const auto& p : s.poses()) value += p.x_m() + p.y_m();
                                 answers_.push_back({id, s.period(), value});
                               })),
      announce_in_(bus.subscribe(topics::kVehicleAnnounce, [this](const msg::VehicleAnnounce& a) {
        if (master_.add_participant(a.vehicle_id().to_string())) kinds_.push_back(a.kind().to_string());
      })) {
  reading_.samples().resize(options_.samples_per_round);
}

void Ticker::publish_round(const std::string& id) {
  const auto k = master_.round();
  reading_.vehicle_id(id);
  reading_.period(k);
  reading_.t_s(0.1 * k);
  for (std::uint32_t j = 0; j < options_.samples_per_round; ++j) {
    auto& s = reading_.samples()[j];
    s.t_s(0.1 * k + 0.01 * j);
    s.concentration(static_cast<double>(k * 31 + j));
    s.detected(((k + j) % 3) == 0);
    s.flow_u_mps(1.0 + 0.001 * j);
    s.flow_v_mps(-0.5);
  }
  step_out_.publish(reading_);
}

void Ticker::step(Clock::time_point now) {
  if (done_) return;
  if (!started_) {
    if (master_.live().size() < options_.expected_participants) return;
    started_ = true;
    master_.begin_round(0, now);
    for (const auto& id : master_.live()) publish_round(id);
    return;
  }
  master_.drop_silent(now);
  if (master_.round_complete()) {
    ++rounds_completed_;
    if (rounds_completed_ == options_.rounds || master_.live().empty()) {
      done_ = true;
      msg::RunStatus status;
      status.run_id("ticker");
      status.phase(msg::RunStatus_Constants::PHASE_FINISHED);
      status.period(master_.round());
      status.live_vehicles(static_cast<std::uint32_t>(master_.live().size()));
      status_out_.publish(status);
      return;
    }
    master_.begin_round(master_.round() + 1, now);
    for (const auto& id : master_.live()) publish_round(id);
    return;
  }
  for (const auto& id : master_.due_for_resend(now)) publish_round(id);
}

Echo::Echo(Bus& bus, std::string id, std::string kind)
    : id_(std::move(id)),
      announce_out_(bus.advertise(topics::kVehicleAnnounce)),
      answer_out_(bus.advertise(topics::kVehicleState)),
      step_in_(bus.subscribe(topics::kSensorReading, [this](const msg::SensorReading& r) { on_reading(r); })),
      status_in_(bus.subscribe(topics::kRunStatus,
                               [this](const msg::RunStatus& s) { master_finished_ = run_ended(s.phase()); })) {
  msg::VehicleAnnounce a;
  a.vehicle_id(id_);
  a.kind(kind);
  announce_out_.publish(a);
  answer_.vehicle_id(id_);
}

void Echo::on_reading(const msg::SensorReading& reading) {
  if (reading.vehicle_id() != id_.c_str()) return;
  const std::uint32_t round = reading.period();
  switch (follower_.on_round(round)) {
    case LockstepFollower::Action::kIgnore:
      return;
    case LockstepFollower::Action::kRepeat:
      answer_out_.publish(answer_);
      return;
    case LockstepFollower::Action::kCompute:
      break;
  }
  answer_.period(round);
  answer_.t_s(reading.t_s());
  auto& poses = answer_.poses();
  poses.resize(reading.samples().size());
  for (std::size_t j = 0; j < poses.size(); ++j) {
    const auto& s = reading.samples()[j];
    poses[j].t_s(s.t_s());
    poses[j].x_m(s.concentration() * 0.5 + (s.detected() ? 1.0 : 0.0));
    poses[j].y_m(s.flow_u_mps() * s.flow_v_mps());
    poses[j].heading_rad(0.0);
  }
  answer_out_.publish(answer_);
  ++rounds_answered_;
}

}  // namespace plume::components::testing
