// One lock-step round — the master publishes round k, the participant
// answers it, the master sees the answer — on the in-process bus and between
// two processes over Fast DDS shared memory, without and with DDS Security
// (authenticated, access-controlled, payloads AES-GCM encrypted or signed).
//   build/bin/bench_components --benchmark_filter=Lockstep

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>
#include <unistd.h>

#include "components/dds/dds_bus.h"
#include "components/inprocess_bus.h"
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

// security: 0 none, 1 payload signed, 2 payload encrypted.
void lockstep_round_dds(benchmark::State& state, int security, std::uint32_t domain_offset) {
  pc::DdsBusOptions options;
  options.domain_id = pc::testing::test_domain_id(domain_offset);
  std::vector<std::string> peer_argv{PLUME_LOCKSTEP_PEER, std::to_string(options.domain_id), "peer"};
  if (security > 0) {
    const std::string keys = bench_keys(security == 2);
    options.security = {keys, "world"};
    peer_argv.insert(peer_argv.end(), {"shm", keys});
  }
  pc::DdsBus bus(options);
  pc::testing::Ticker ticker(bus, bench_options(static_cast<std::uint32_t>(state.range(0))));
  pc::testing::ChildProcess peer(peer_argv);
  // Warm up: discovery and the first rounds.
  while (ticker.rounds_completed() < 50) {
    ticker.step(pc::Component::Clock::now());
    bus.spin_once(std::chrono::microseconds(1000));
  }
  for (auto _ : state) {
    const auto target = ticker.rounds_completed() + 1;
    while (ticker.rounds_completed() < target) {
      bus.spin_once(std::chrono::microseconds(1000));
      ticker.step(pc::Component::Clock::now());
    }
  }
  state.counters["rounds"] = ticker.rounds_completed();
  state.counters["samples_per_round"] = static_cast<double>(state.range(0));
  state.counters["peer_pid"] = peer.pid();
  peer.kill_hard();
}
void BM_LockstepRoundDdsTwoProcesses(benchmark::State& state) { lockstep_round_dds(state, 0, 31); }
void BM_LockstepRoundDdsTwoProcessesSecureSigned(benchmark::State& state) { lockstep_round_dds(state, 1, 33); }
void BM_LockstepRoundDdsTwoProcessesSecureEncrypted(benchmark::State& state) { lockstep_round_dds(state, 2, 35); }
BENCHMARK(BM_LockstepRoundDdsTwoProcesses)->Arg(1)->Arg(10)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_LockstepRoundDdsTwoProcessesSecureSigned)->Arg(1)->Arg(10)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_LockstepRoundDdsTwoProcessesSecureEncrypted)->Arg(1)->Arg(10)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
