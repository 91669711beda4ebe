// One lock-step round — the master publishes round k, the participant
// answers it, the master sees the answer — on the in-process bus and between
// two processes over Fast DDS shared memory, without and with DDS Security
// (authenticated, access-controlled, payloads AES-GCM encrypted or signed).
//   build/bin/bench_components --benchmark_filter=Lockstep
// (round_trip_floor_bench.cpp has the floor and the parts of such a round.)
// A DDS variant whose peer does not come up fails with the reason
// (SkipWithError) after 30 s instead of hanging.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#include "components/component.h"
#include "components/dds/dds_bus.h"
#include "components/inprocess_bus.h"
#include "components/topics.h"
#include "plume_msgs/msg/RunStatus.h"
#include "scenarios/security/key_maker.h"
#include "tests/components/child_process.h"
#include "tests/components/ticker_echo.h"

namespace pc = plume::components;

namespace {

pc::testing::TickerOptions bench_options(std::uint32_t samples) {
  pc::testing::TickerOptions to;
  to.rounds = 0xffffffffu;
  to.expected_participants = 1;
  to.samples_per_round = samples;
  to.lockstep.answer_timeout = std::chrono::milliseconds(5000);
  return to;
}

void BM_LockstepRoundInProcess(benchmark::State& state) {
  pc::InProcessBus bus;
  pc::testing::Ticker ticker(bus, bench_options(static_cast<std::uint32_t>(state.range(0))));
  pc::testing::Echo echo(bus, "echo");
  const auto now = pc::Component::Clock::now();
  ticker.step(now);  // starts round 0; answers arrive synchronously
  for (auto _ : state) {
    ticker.step(now);  // completes round k, publishes k+1, which is answered at once
  }
  state.counters["rounds"] = ticker.rounds_completed();
  state.counters["samples_per_round"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_LockstepRoundInProcess)->Arg(1)->Arg(10);

// Credentials for the two sides (the ticker speaks as the world, the echo as
// vehicle "peer"), made once per process; payload encrypted or only signed.
std::string bench_keys(bool encrypt) {
  namespace sec = plume::scenarios::security;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("plume-bench-keys-" + std::to_string(getpid()) + (encrypt ? "-encrypt" : "-sign"));
  if (!std::filesystem::exists(dir / "ca.pem")) {
    sec::GovernanceOptions g;
    g.encrypt_payload = encrypt;
    sec::make_keys(dir.string(), {{"world", sec::RoleKind::kWorld}, {"peer", sec::RoleKind::kVehicle}}, g);
  }
  return dir.string();
}

// A fresh domain for every call of a DDS benchmark. A peer killed on a
// domain stays registered as a listener of that domain's shared-memory
// ports; the next participant to open them finds them dead, unlinks and
// recreates them, while this process keeps writing into the unlinked ones:
// the new peer then hears this process's discovery but none of its data
// (answers never came and the warm-up hung from the second call on).
std::uint32_t next_bench_domain() {
  static std::uint32_t calls = 0;
  return pc::testing::test_domain_id(31 + calls++);
}

// CPU seconds and context switches (voluntary and not) of this process so far.
struct ProcessUsage {
  double cpu_s = 0;
  double switches = 0;
};
ProcessUsage process_usage() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return {u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6,
          static_cast<double>(u.ru_nvcsw + u.ru_nivcsw)};
}

constexpr std::uint32_t kWarmupRounds = 50;
constexpr auto kWarmupLimit = std::chrono::seconds(30);
constexpr auto kRoundLimit = std::chrono::seconds(5);

// The peer is ended as a run ends (RunStatus finished), so it deletes its
// participant; killed only if it does not exit within 3 s.
void end_peer(pc::DdsBus& bus, pc::testing::ChildProcess& peer) {
  auto status_out = bus.advertise(pc::topics::kRunStatus);
  plume_msgs::msg::RunStatus status;
  status.run_id("bench");
  status.phase(plume_msgs::msg::RunStatus_Constants::PHASE_FINISHED);
  status_out.publish(status);
  const auto give_up = pc::Component::Clock::now() + std::chrono::seconds(3);
  while (peer.poll() < 0 && pc::Component::Clock::now() < give_up) bus.spin_once(std::chrono::microseconds(10000));
  if (peer.poll() < 0) peer.kill_hard();
}

// security: 0 none, 1 payload signed, 2 payload encrypted. Both processes
// deliver in `delivery` mode (components/dds/dds_delivery.h).
void lockstep_round_dds(benchmark::State& state, int security, pc::DdsDelivery delivery) {
  pc::DdsBusOptions options;
  options.domain_id = next_bench_domain();
  options.delivery = delivery;
  setenv("PLUME_DDS_DELIVERY", delivery == pc::DdsDelivery::kWaitSet ? "waitset" : "transport", 1);
  std::vector<std::string> peer_argv{PLUME_LOCKSTEP_PEER, std::to_string(options.domain_id), "peer"};
  if (security > 0) {
    const std::string keys = bench_keys(security == 2);
    options.security = {keys, "world"};
    peer_argv.insert(peer_argv.end(), {"shm", keys});
  }
  pc::DdsBus bus(options);
  pc::testing::Ticker ticker(bus, bench_options(static_cast<std::uint32_t>(state.range(0))));
  pc::testing::ChildProcess peer(peer_argv);
  // On the transport thread the ticker's next round leaves as the answer lands.
  const pc::StepAfterDelivery after_delivery(bus, {&ticker}, [] { return false; });
  // Warm up: discovery (and authentication) and the first rounds, bounded.
  const auto warmup_started = pc::Component::Clock::now();
  while (ticker.rounds_completed() < kWarmupRounds) {
    const auto now = pc::Component::Clock::now();
    if (now - warmup_started > kWarmupLimit || ticker.finished() || peer.poll() >= 0) {
      const std::string why =
          peer.poll() >= 0 ? "the peer exited with status " + std::to_string(peer.poll())
          : ticker.master().live().empty() && ticker.rounds_completed() == 0
              ? "the peer never announced itself (discovery" + std::string(security ? " or authentication" : "") +
                    " did not complete)"
              : "the peer stopped answering (" + std::to_string(ticker.rounds_completed()) + " rounds completed)";
      state.SkipWithError(("warm-up of " + std::to_string(kWarmupRounds) + " rounds on DDS domain " +
                           std::to_string(options.domain_id) + " did not complete within " +
                           std::to_string(kWarmupLimit.count()) + " s: " + why)
                              .c_str());
      end_peer(bus, peer);
      return;
    }
    ticker.step(now);
    bus.spin_once(std::chrono::microseconds(1000));
  }
  // Iteration i ends when round first + i is complete: on the transport
  // thread rounds go on while this thread waits, so the total is the time of
  // exactly as many rounds as iterations (to within one wait of 1 ms).
  const std::uint32_t first = ticker.rounds_completed();
  std::uint32_t iteration = 0;
  const ProcessUsage usage_before = process_usage();
  for (auto _ : state) {
    const auto target = first + ++iteration;
    const auto round_started = pc::Component::Clock::now();
    while (ticker.rounds_completed() < target) {
      bus.spin_once(std::chrono::microseconds(1000));
      const auto now = pc::Component::Clock::now();
      ticker.step(now);
      if (now - round_started > kRoundLimit || ticker.finished()) break;
    }
    if (ticker.rounds_completed() < target) {
      state.SkipWithError(("round " + std::to_string(target) + " on DDS domain " + std::to_string(options.domain_id) +
                           " not answered within " + std::to_string(kRoundLimit.count()) + " s")
                              .c_str());
      break;
    }
  }
  const ProcessUsage usage_after = process_usage();
  const double rounds = static_cast<double>(ticker.rounds_completed() - first);
  // This (the master's) process only, all its threads: the least is one
  // wake-up a round, its receive thread's as the answer lands.
  state.counters["cpu_us_per_round"] = (usage_after.cpu_s - usage_before.cpu_s) * 1e6 / rounds;
  state.counters["switches_per_round"] = (usage_after.switches - usage_before.switches) / rounds;
  state.counters["rounds"] = ticker.rounds_completed();
  state.counters["samples_per_round"] = static_cast<double>(state.range(0));
  end_peer(bus, peer);
}
constexpr auto kTransport = pc::DdsDelivery::kTransportThread;
void BM_LockstepRoundDdsTwoProcesses(benchmark::State& state) { lockstep_round_dds(state, 0, kTransport); }
void BM_LockstepRoundDdsTwoProcessesWaitSet(benchmark::State& state) {
  lockstep_round_dds(state, 0, pc::DdsDelivery::kWaitSet);
}
void BM_LockstepRoundDdsTwoProcessesSecureSigned(benchmark::State& state) { lockstep_round_dds(state, 1, kTransport); }
void BM_LockstepRoundDdsTwoProcessesSecureEncrypted(benchmark::State& state) {
  lockstep_round_dds(state, 2, kTransport);
}
// A fixed number of rounds per call: one peer process (and one discovery)
// per call, not one per step of Google Benchmark's iteration search.
BENCHMARK(BM_LockstepRoundDdsTwoProcesses)->Arg(1)->Arg(10)->UseRealTime()->Iterations(5000);
BENCHMARK(BM_LockstepRoundDdsTwoProcessesWaitSet)->Arg(1)->Arg(10)->UseRealTime()->Iterations(5000);
BENCHMARK(BM_LockstepRoundDdsTwoProcessesSecureSigned)->Arg(1)->Arg(10)->UseRealTime()->Iterations(5000);
BENCHMARK(BM_LockstepRoundDdsTwoProcessesSecureEncrypted)->Arg(1)->Arg(10)->UseRealTime()->Iterations(5000);

}  // namespace

BENCHMARK_MAIN();
