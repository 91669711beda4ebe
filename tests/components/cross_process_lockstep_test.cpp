// Lock-step rounds between separate OS processes, connected only by Fast DDS.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "components/dds/dds_bus.h"
#include "tests/components/child_process.h"
#include "tests/components/ticker_echo.h"

namespace plume::components {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

TEST(CrossProcessLockstep, ThousandRoundsWithAnotherProcessLoseNothing) {
  const auto domain = testing::test_domain_id(11);
  DdsBusOptions options;
  options.domain_id = domain;
  DdsBus bus(options);
  testing::TickerOptions to;
  to.rounds = 1000;
  to.expected_participants = 1;
  testing::Ticker ticker(bus, to);
  ChildProcess peer({PLUME_LOCKSTEP_PEER, std::to_string(domain), "peer1"});

  ASSERT_TRUE(spin_until_finished(bus, {&ticker}, {&ticker}, Component::Clock::now() + 90s));
  EXPECT_EQ(ticker.rounds_completed(), 1000u);
  ASSERT_EQ(ticker.answers().size(), 1000u);
  for (std::uint32_t k = 0; k < 1000; ++k) {
    const auto& a = ticker.answers()[k];
    EXPECT_EQ(a.id, "peer1");
    ASSERT_EQ(a.round, k);
    // Echo's payload: sum over the 10 samples of 0.5*(31k+j) + [detected] + (1+0.001j)(-0.5).
    double expected = 0.0;
    for (int j = 0; j < 10; ++j)
      expected += 0.5 * (31.0 * k + j) + (((k + j) % 3) == 0 ? 1.0 : 0.0) + (1.0 + 0.001 * j) * -0.5;
    EXPECT_NEAR(a.value, expected, 1e-9) << "round " << k;
  }
  ASSERT_EQ(ticker.announced_kinds().size(), 1u);
  EXPECT_EQ(ticker.announced_kinds()[0], "pid:" + std::to_string(peer.pid()));
  EXPECT_NE(peer.pid(), getpid());
  EXPECT_EQ(peer.wait(), 0);  // the peer saw the end of the run and exited cleanly
}

TEST(CrossProcessLockstep, KilledParticipantIsDroppedAfterTimeoutAndMasterFinishes) {
  const auto domain = testing::test_domain_id(12);
  DdsBusOptions options;
  options.domain_id = domain;
  DdsBus bus(options);
  testing::TickerOptions to;
  to.rounds = 400;
  to.expected_participants = 2;
  // 500 ms dropped the survivor too in 4 of 10 repeats under three busy
  // loops (scripts/under_load.sh): a live peer may be that slow on a loaded host.
  to.lockstep.answer_timeout = 3s;
  testing::Ticker ticker(bus, to);
  ChildProcess survivor({PLUME_LOCKSTEP_PEER, std::to_string(domain), "survivor"});
  ChildProcess victim({PLUME_LOCKSTEP_PEER, std::to_string(domain), "victim"});

  // Kill the victim once 100 rounds have gone by.
  struct Killer final : Component {
    testing::Ticker& ticker;
    ChildProcess& victim;
    bool killed = false;
    Killer(testing::Ticker& t, ChildProcess& v) : ticker(t), victim(v) {}
    void step(Clock::time_point) override {
      if (!killed && ticker.rounds_completed() >= 100) {
        victim.kill_hard();
        killed = true;
      }
    }
  } killer(ticker, victim);

  const auto started = Component::Clock::now();
  ASSERT_TRUE(spin_until_finished(bus, {&ticker, &killer}, {&ticker}, started + 90s));
  EXPECT_TRUE(killer.killed);
  EXPECT_EQ(ticker.rounds_completed(), 400u);
  EXPECT_EQ(ticker.master().dropped(), (std::vector<std::string>{"victim"}));
  EXPECT_EQ(ticker.master().live(), (std::vector<std::string>{"survivor"}));
  EXPECT_EQ(victim.wait(), 128 + SIGKILL);
  EXPECT_EQ(survivor.wait(), 0);
  int survivor_answers = 0;
  for (const auto& a : ticker.answers()) survivor_answers += a.id == "survivor";
  EXPECT_EQ(survivor_answers, 400);
}

}  // namespace
}  // namespace plume::components
