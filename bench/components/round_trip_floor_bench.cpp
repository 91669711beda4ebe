// What a two-process lock-step round is made of, each part measured alone
// (docs/dds_delivery.md, "Where a round trip's time goes"):
//   * the floor: two processes handing a token back and forth without DDS —
//     one round trip is two wake-ups, the least a cross-process round costs —
//     over a pipe and over a futex in shared memory (what Fast DDS's shared-
//     memory transport waits on, through its semaphores);
//   * Fast DDS's own work with no wake-up and no transport: the ticker and
//     the echo on two buses of one participant, driven by one thread
//     (write, serialize, history, take, deserialize, our handlers);
//   * the CDR of one round's two messages alone.
//   build/bin/bench_components --benchmark_filter='Floor|OneThread|Cdr'

#include <benchmark/benchmark.h>

#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <new>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "components/dds/dds_bus.h"
#include "plume_msgs/msg/SensorReadingPubSubTypes.h"
#include "plume_msgs/msg/VehicleStatePubSubTypes.h"
#include "tests/components/child_process.h"
#include "tests/components/ticker_echo.h"

namespace pc = plume::components;

namespace {

constexpr int kRoundTrips = 20000;

// Pipe: the parent writes a byte, the child reads it and writes one back.
void BM_FloorPipeRoundTrip(benchmark::State& state) {
  int to_child[2], to_parent[2];
  if (pipe(to_child) != 0 || pipe(to_parent) != 0) {
    state.SkipWithError("pipe() failed");
    return;
  }
  const pid_t child = fork();
  if (child == 0) {
    char c;
    while (read(to_child[0], &c, 1) == 1 && c != 'q') {
      if (write(to_parent[1], &c, 1) != 1) break;
    }
    _exit(0);
  }
  char c = 'p';
  for (auto _ : state) {
    if (write(to_child[1], &c, 1) != 1 || read(to_parent[0], &c, 1) != 1) {
      state.SkipWithError("the child stopped answering");
      break;
    }
  }
  c = 'q';
  (void)!write(to_child[1], &c, 1);
  waitpid(child, nullptr, 0);
  for (int fd : {to_child[0], to_child[1], to_parent[0], to_parent[1]}) close(fd);
}
BENCHMARK(BM_FloorPipeRoundTrip)->UseRealTime()->Iterations(kRoundTrips);

long futex(std::atomic<std::uint32_t>* word, int op, std::uint32_t value) {
  return syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(word), op, value, nullptr, nullptr, 0);
}

// Futex: one shared word says whose turn it is (0 parent, 1 child, 2 stop);
// each side wakes the other and sleeps until the word changes back.
void BM_FloorFutexRoundTrip(benchmark::State& state) {
  void* shared = mmap(nullptr, sizeof(std::atomic<std::uint32_t>), PROT_READ | PROT_WRITE,
                      MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    state.SkipWithError("mmap() failed");
    return;
  }
  auto* turn = new (shared) std::atomic<std::uint32_t>(0);
  const pid_t child = fork();
  if (child == 0) {
    for (;;) {
      std::uint32_t t;
      while ((t = turn->load()) == 0) futex(turn, FUTEX_WAIT, 0);
      if (t == 2) _exit(0);
      turn->store(0);
      futex(turn, FUTEX_WAKE, 1);
    }
  }
  for (auto _ : state) {
    turn->store(1);
    futex(turn, FUTEX_WAKE, 1);
    while (turn->load() == 1) futex(turn, FUTEX_WAIT, 1);
  }
  turn->store(2);
  futex(turn, FUTEX_WAKE, 1);
  waitpid(child, nullptr, 0);
  munmap(shared, sizeof(std::atomic<std::uint32_t>));
}
BENCHMARK(BM_FloorFutexRoundTrip)->UseRealTime()->Iterations(kRoundTrips);

// The ticker and the echo over Fast DDS in one process and one thread: both
// buses share the process's participant, so a sample goes writer -> local
// reader with no transport and no thread switch; each iteration is one round.
void BM_LockstepRoundDdsOneThread(benchmark::State& state) {
  pc::DdsBusOptions options;
  options.domain_id = pc::testing::test_domain_id(61);
  options.delivery = pc::DdsDelivery::kWaitSet;  // handlers on this thread, inside spin_once(0)
  pc::DdsBus ticker_bus(options), echo_bus(options);
  pc::testing::TickerOptions to;
  to.rounds = 0xffffffffu;
  to.expected_participants = 1;
  to.samples_per_round = static_cast<std::uint32_t>(state.range(0));
  to.lockstep.answer_timeout = std::chrono::milliseconds(5000);
  pc::testing::Ticker ticker(ticker_bus, to);
  pc::testing::Echo echo(echo_bus, "echo");
  const auto give_up = pc::Component::Clock::now() + std::chrono::seconds(20);
  while (ticker.rounds_completed() < 50 && pc::Component::Clock::now() < give_up) {
    ticker.step(pc::Component::Clock::now());
    echo_bus.spin_once(std::chrono::microseconds(1000));
    ticker_bus.spin_once(std::chrono::microseconds(1000));
  }
  if (ticker.rounds_completed() < 50) {
    state.SkipWithError("the echo on the same participant never answered");
    return;
  }
  const auto now = pc::Component::Clock::now();
  for (auto _ : state) {
    const auto before = ticker.rounds_completed();
    echo_bus.spin_once(std::chrono::microseconds(0));    // the echo takes round k and answers
    ticker_bus.spin_once(std::chrono::microseconds(0));  // the ticker takes the answer
    ticker.step(now);                                    // completes round k, publishes k + 1
    if (ticker.rounds_completed() != before + 1) {
      state.SkipWithError("a round did not complete within one pass of each bus");
      break;
    }
  }
  state.counters["samples_per_round"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_LockstepRoundDdsOneThread)->Arg(1)->Arg(10)->Iterations(20000);

// Serializing and deserializing one round's two messages as the ticker and
// the echo fill them.
void BM_CdrOfOneRound(benchmark::State& state) {
  plume_msgs::msg::SensorReading reading;
  reading.vehicle_id("echo");
  reading.samples().resize(static_cast<std::size_t>(state.range(0)));
  plume_msgs::msg::VehicleState answer;
  answer.vehicle_id("echo");
  answer.poses().resize(static_cast<std::size_t>(state.range(0)));  // the echo answers a pose per sample
  plume_msgs::msg::SensorReadingPubSubType reading_type;
  plume_msgs::msg::VehicleStatePubSubType answer_type;
  eprosima::fastrtps::rtps::SerializedPayload_t a(reading_type.getSerializedSizeProvider(&reading)());
  eprosima::fastrtps::rtps::SerializedPayload_t b(answer_type.getSerializedSizeProvider(&answer)());
  plume_msgs::msg::SensorReading reading_in;
  plume_msgs::msg::VehicleState answer_in;
  for (auto _ : state) {
    a.length = 0;
    b.length = 0;
    reading_type.serialize(&reading, &a);
    reading_type.deserialize(&a, &reading_in);
    answer_type.serialize(&answer, &b);
    answer_type.deserialize(&b, &answer_in);
    benchmark::DoNotOptimize(reading_in);
    benchmark::DoNotOptimize(answer_in);
  }
  state.counters["bytes"] = static_cast<double>(a.length + b.length);
}
BENCHMARK(BM_CdrOfOneRound)->Arg(1)->Arg(10);

}  // namespace
