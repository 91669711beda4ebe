// The two delivery modes of the Fast DDS bus (components/dds/dds_delivery.h)
// against a peer in its own process: the same rounds, answers and senders;
// on the transport thread, handlers really run there and never beside the
// owner thread's own work.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "components/component.h"
#include "components/dds/dds_bus.h"
#include "components/topics.h"
#include "tests/components/child_process.h"
#include "tests/components/ticker_echo.h"

namespace plume::components {
namespace {

using namespace std::chrono_literals;

// Sees every answer with its sender, and notices whether a handler or a step
// ever starts while another one is still running.
class OverlapProbe final : public Component {
 public:
  explicit OverlapProbe(Bus& bus)
      : answers_in_(bus.subscribe(topics::kVehicleState,
                                  [this](const plume_msgs::msg::VehicleState&, const SampleOrigin& origin) {
                                    enter();
                                    origins_.insert(origin.text());
                                    handler_threads_.insert(std::this_thread::get_id());
                                    leave();
                                  })) {}
  void step(Clock::time_point) override {
    enter();
    std::this_thread::sleep_for(20us);  // widen the window a second thread would hit
    leave();
  }
  int overlaps() const { return overlaps_; }
  const std::set<std::string>& origins() const { return origins_; }
  const std::set<std::thread::id>& handler_threads() const { return handler_threads_; }

 private:
  void enter() {
    if (busy_.exchange(true)) ++overlaps_;
  }
  void leave() { busy_ = false; }

  Subscriber<plume_msgs::msg::VehicleState> answers_in_;
  std::atomic<bool> busy_{false};
  std::atomic<int> overlaps_{0};
  std::set<std::string> origins_;
  std::set<std::thread::id> handler_threads_;
};

struct ModeRun {
  std::vector<testing::AnswerRecord> answers;
  int overlaps = 0;
  std::set<std::string> origins;
  std::set<std::thread::id> handler_threads;
  int peer_status = -1;
};

ModeRun run_in_mode(DdsDelivery delivery, std::uint32_t domain_offset) {
  setenv("PLUME_DDS_DELIVERY", delivery == DdsDelivery::kWaitSet ? "waitset" : "transport", 1);
  const auto domain = testing::test_domain_id(domain_offset);
  DdsBusOptions options;
  options.domain_id = domain;
  options.delivery = delivery;
  ModeRun out;
  {
    DdsBus bus(options);
    testing::TickerOptions to;
    to.rounds = 500;
    to.expected_participants = 1;
    testing::Ticker ticker(bus, to);
    OverlapProbe probe(bus);
    testing::ChildProcess peer({PLUME_LOCKSTEP_PEER, std::to_string(domain), "peer1"});
    EXPECT_TRUE(spin_until_finished(bus, {&ticker, &probe}, {&ticker}, Component::Clock::now() + 90s));
    out.answers = ticker.answers();
    out.overlaps = probe.overlaps();
    out.origins = probe.origins();
    out.handler_threads = probe.handler_threads();
    out.peer_status = peer.wait();
  }
  unsetenv("PLUME_DDS_DELIVERY");
  return out;
}

TEST(DdsDelivery, TransportThreadGivesTheWaitSetsRoundsAndSendersOneHandlerAtATime) {
  const auto waitset = run_in_mode(DdsDelivery::kWaitSet, 41);
  const auto transport = run_in_mode(DdsDelivery::kTransportThread, 42);

  ASSERT_EQ(waitset.answers.size(), 500u);
  EXPECT_EQ(transport.answers, waitset.answers);
  EXPECT_EQ(waitset.peer_status, 0);
  EXPECT_EQ(transport.peer_status, 0);
  // One sender, the peer's participant, on both paths.
  EXPECT_EQ(waitset.origins.size(), 1u);
  EXPECT_EQ(transport.origins.size(), 1u);
  // WaitSet: every handler on the owner thread. Transport thread: handlers ran
  // off the owner thread, yet never while a step or another handler ran.
  ASSERT_EQ(waitset.handler_threads.size(), 1u);
  EXPECT_EQ(*waitset.handler_threads.begin(), std::this_thread::get_id());
  EXPECT_TRUE(transport.handler_threads.size() > 1 ||
              transport.handler_threads.count(std::this_thread::get_id()) == 0);
  EXPECT_EQ(waitset.overlaps, 0);
  EXPECT_EQ(transport.overlaps, 0);
}

TEST(DdsDelivery, UnknownModeInTheEnvironmentIsRefusedByName) {
  setenv("PLUME_DDS_DELIVERY", "listener", 1);
  try {
    (void)dds_delivery_from_environment(DdsDelivery::kWaitSet);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("PLUME_DDS_DELIVERY: expected 'waitset' or 'transport', found 'listener'"),
              std::string::npos)
        << e.what();
  }
  unsetenv("PLUME_DDS_DELIVERY");
  EXPECT_EQ(dds_delivery_from_environment(DdsDelivery::kWaitSet), DdsDelivery::kWaitSet);
}

}  // namespace
}  // namespace plume::components
