#pragma once
// A small lock-step component pair used by the framework's tests and
// benchmarks: Ticker is a master that publishes round k on the SensorReading
// topic to every announced Echo; Echo answers round k on the VehicleState
// topic with values computed from what it received. Both are ordinary
// components: they see only ports, never the bus type.

#include <cstdint>
#include <string>
#include <vector>

#include "components/bus.h"
#include "components/component.h"
#include "components/lockstep_follower.h"
#include "components/lockstep_master.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleState.h"

namespace plume::components::testing {

struct TickerOptions {
  std::uint32_t rounds = 100;
  std::size_t expected_participants = 1;
  std::uint32_t samples_per_round = 10;
  LockstepMaster::Options lockstep;
};

// One answer the ticker received: who, which round, and the payload checksum.
struct AnswerRecord {
  std::string id;
  std::uint32_t round;
  double value;
  bool operator==(const AnswerRecord& o) const { return id == o.id && round == o.round && value == o.value; }
};

class Ticker final : public Component {
 public:
  Ticker(Bus& bus, TickerOptions options);
  void step(Clock::time_point now) override;
  bool finished() const override { return done_; }

  const std::vector<AnswerRecord>& answers() const { return answers_; }
  const std::vector<std::string>& announced_kinds() const { return kinds_; }
  const LockstepMaster& master() const { return master_; }
  std::uint32_t rounds_completed() const { return rounds_completed_; }

 private:
  void publish_round(const std::string& id);

  TickerOptions options_;
  LockstepMaster master_;
  Publisher<plume_msgs::msg::SensorReading> step_out_;
  Publisher<plume_msgs::msg::RunStatus> status_out_;
  Subscriber<plume_msgs::msg::VehicleState> answer_in_;
  Subscriber<plume_msgs::msg::VehicleAnnounce> announce_in_;
  plume_msgs::msg::SensorReading reading_;  // reused: no allocation per round
  std::vector<AnswerRecord> answers_;
  std::vector<std::string> kinds_;
  bool started_ = false;
  bool done_ = false;
  std::uint32_t rounds_completed_ = 0;
};

class Echo final : public Component {
 public:
  Echo(Bus& bus, std::string id, std::string kind = plume_msgs::msg::VehicleAnnounce_Constants::KIND_NATIVE);
  bool finished() const override { return master_finished_; }
  std::uint32_t rounds_answered() const { return rounds_answered_; }

 private:
  void on_reading(const plume_msgs::msg::SensorReading& reading);

  std::string id_;
  Publisher<plume_msgs::msg::VehicleAnnounce> announce_out_;
  Publisher<plume_msgs::msg::VehicleState> answer_out_;
  Subscriber<plume_msgs::msg::SensorReading> step_in_;
  Subscriber<plume_msgs::msg::RunStatus> status_in_;
  LockstepFollower follower_;
  plume_msgs::msg::VehicleState answer_;
  std::uint32_t rounds_answered_ = 0;
  bool master_finished_ = false;
};

}  // namespace plume::components::testing
