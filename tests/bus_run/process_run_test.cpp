// Runs with every component in its own OS process, connected only by Fast
// DDS: equal to the in-process bus for one, three and 32 vehicles, a killed
// vehicle comes back as lost, a dead world makes the others leave, and what
// killed processes leave behind does not break the next run.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/process_run.h"
#include "scenarios/bus_run/run_result_json.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "tests/bus_run/expect_same_run.h"
#include "tests/components/child_process.h"
#include "components/dds/dds_bus.h"
#include "components/topics.h"
#include "plume_msgs/msg/RunStatus.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using components::ChildProcess;

// A scenario file in a fresh temporary folder.
std::string write_scenario(const std::string& name, const nlohmann::json& vehicles, double t_max_s,
                           std::uint32_t runs = 2) {
  const fs::path dir = fs::temp_directory_path() / ("plume-proc-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  nlohmann::json j = {{"name", name},
                      {"vehicles", vehicles},
                      {"mission", {{"t_max_s", t_max_s}, {"spin_up_s", 20.0}}},
                      {"runs", runs},
                      {"master_seed", 11}};
  const fs::path p = dir / (name + ".json");
  std::ofstream(p) << j.dump(2);
  return p.string();
}

ProcessRunOptions options_for(const std::string& path, std::uint32_t offset) {
  ProcessRunOptions o;
  o.plume_exe = PLUME_EXE;
  o.scenario_path = path;
  o.domain_base = components::testing::test_domain_id(offset);
  return o;
}

// cooperative: the vehicles shared LCDPs and, in some run, one declared cooperatively, so
// the equality covers what the world relays between them.
void expect_equal_runs(const std::string& path, std::uint32_t offset, std::size_t min_trace_points = 1000,
                       bool cooperative = false) {
  const Scenario s = load_scenario_file(path);
  RunOptions ro;
  ro.record_trace = true;
  std::size_t lcdps = 0, cooperative_declarations = 0;  // over all runs
  for (std::uint32_t i = 0; i < s.runs; ++i) {
    const auto seed = run_seed_for(s, i);
    const RunResult local = run_single_inprocess(s, i, seed, ro);
    const RunResult across = run_in_processes(options_for(path, offset), s, i, seed, ro);
    ASSERT_EQ(local.vehicles.size(), s.vehicles.size());
    for (std::size_t v = 0; v < local.vehicles.size(); ++v) {
      EXPECT_GT(local.vehicles[v].trace.size(), min_trace_points);
      EXPECT_FALSE(across.vehicles[v].lost);
      // With company the closest approach is measured (and compared below).
      EXPECT_EQ(local.vehicles[v].closest_neighbour_m.has_value(), s.vehicles.size() > 1);
    }
    for (const auto& v : local.vehicles) {
      lcdps += v.lcdps.size();
      for (const auto& d : v.declarations) cooperative_declarations += d.declarator == "swarm_siz_f";
    }
    SCOPED_TRACE("run " + std::to_string(i));
    testing::expect_same_run(local, across);
    // ...and so the scored lines, which is what runs.jsonl holds.
    EXPECT_EQ(score_run(scoring_params(s), local), score_run(scoring_params(s), across));
  }
  if (cooperative) {
    EXPECT_GT(lcdps, 2u * s.runs);
    EXPECT_GT(cooperative_declarations, 0u) << "no run exercised the cooperative path";
  }
}

TEST(ProcessRun, OneVehicleAcrossProcessesEqualsInProcessBus) {
  expect_equal_runs(write_scenario("proc1", nlohmann::json::array({{{"id", "auv1"}}}), 150.0), 51);
}

// The three share LCDPs and declarations through the world (a cooperative
// SIZ_F that needs only two LCDPs, whose declaration ends every search).
TEST(ProcessRun, ThreeVehiclesAcrossProcessesEqualInProcessBus) {
  const nlohmann::json cooperation = {{"declaration_ends_search", true}};
  const nlohmann::json declarators = nlohmann::json::array(
      {{{"name", "siz_t"}}, {{"name", "siz_f"}}, {{"name", "swarm_siz_f"}, {"params", {{"n_min", 1}}}}});
  nlohmann::json vehicles = nlohmann::json::array({{{"id", "auv1"}, {"home_m", {80.0, -30.0}}},
                                                  {{"id", "auv2"}, {"home_m", {80.0, 30.0}}},
                                                  {{"id", "auv3"}, {"home_m", {95.0, 0.0}}}});
  for (auto& v : vehicles) {
    v["cooperation"] = cooperation;
    v["declarators"] = declarators;
  }
  expect_equal_runs(write_scenario("proc3", vehicles, 150.0), 52, 1000, true);
}

// Fast DDS keeps at most 10 instances of a keyed topic by default: an
// eleventh announcing participant (10 vehicles and the scorer) was dropped and
// the run never started. 32 vehicles, a short mission: every vehicle answers
// every period and the result equals the in-process bus's.
TEST(ProcessRun, ThirtyTwoVehiclesAcrossProcessesEqualInProcessBus) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (int i = 0; i < 32; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "auv%02d", i);
    vehicles.push_back({{"id", id}, {"home_m", {60.0 + 5.0 * (i % 8), -42.0 + 12.0 * (i / 8)}}});
  }
  expect_equal_runs(write_scenario("proc32", vehicles, 8.0, 1), 56, 700);
}

std::vector<std::string> command(const std::string& path, const char* what, std::uint32_t domain,
                                 const char* silence_timeout_s = "2") {
  return {PLUME_EXE, what, path, "--domain", std::to_string(domain), "--silence-timeout", silence_timeout_s};
}

// A silent listener on the run's domain: the latest phase the world has
// reported. A fixed sleep is not enough: on a loaded machine discovery and
// the spin-up can take longer than any sleep we guess. Made before the run's
// processes start, it misses none of a short run's phases.
class PhaseWatch {
 public:
  explicit PhaseWatch(std::uint32_t domain) : bus_(options(domain)) {
    status_in_ = bus_.subscribe(components::topics::kRunStatus, [this](const plume_msgs::msg::RunStatus& s) {
      phase_ = std::max(phase_, static_cast<int>(s.phase()));
    });
  }
  // True once the world has reported `phase` or a later one.
  bool wait_for(std::uint8_t phase, std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (phase_ < phase && std::chrono::steady_clock::now() < until) bus_.spin_once(std::chrono::milliseconds(20));
    return phase_ >= phase;
  }

 private:
  static components::DdsBusOptions options(std::uint32_t domain) {
    components::DdsBusOptions o;
    o.domain_id = domain;
    return o;
  }
  components::DdsBus bus_;
  components::Subscriber<plume_msgs::msg::RunStatus> status_in_;
  int phase_ = -1;
};

bool wait_until_running(std::uint32_t domain, std::chrono::seconds limit) {
  return PhaseWatch(domain).wait_for(plume_msgs::msg::RunStatus_Constants::PHASE_RUNNING, limit);
}

TEST(ProcessRun, KilledVehicleIsLostTheRunCompletesAndTheNextRunWorks) {
  const auto vehicles = nlohmann::json::array({{{"id", "auv1"}}, {{"id", "auv2"}, {"home_m", {80.0, 30.0}}}});
  const std::string path = write_scenario("prockill", vehicles, 400.0);
  const std::uint32_t domain = components::testing::test_domain_id(53);
  const fs::path result = fs::temp_directory_path() / ("plume-kill-" + std::to_string(getpid()) + ".json");

  // Generous timeouts: only auv2's death may drop anyone, however loaded the machine.
  auto score = command(path, "score", domain, "10");
  score.insert(score.end(), {"--result", result.string()});
  auto world = command(path, "world", domain, "10");
  world.insert(world.end(), {"--answer-timeout", "2"});
  auto v1 = command(path, "vehicle", domain, "10");
  v1.insert(v1.end(), {"--id", "auv1"});
  auto v2 = command(path, "vehicle", domain, "10");
  v2.insert(v2.end(), {"--id", "auv2"});

  ChildProcess scorer(score), w(world), a1(v1), a2(v2);
  ASSERT_TRUE(wait_until_running(domain, 60s)) << "the run never started";
  ASSERT_EQ(a2.poll(), -1) << "auv2 ended before it could be killed";
  a2.kill_hard();

  EXPECT_EQ(w.wait(), 0);
  EXPECT_EQ(scorer.wait(), 0);
  EXPECT_EQ(a1.wait(), 0);
  EXPECT_EQ(a2.wait(), 128 + SIGKILL);
  std::ifstream in(result);
  ASSERT_TRUE(in.good());
  const RunResult r = nlohmann::json::parse(in).get<RunResult>();
  ASSERT_EQ(r.vehicles.size(), 2u);
  EXPECT_FALSE(r.vehicles[0].lost);
  EXPECT_TRUE(r.vehicles[1].lost);
  const Scenario s = load_scenario_file(path);
  int auv2_lines = 0;
  for (const Score& sc : score_run(scoring_params(s), r)) {
    if (sc.vehicle != "auv2") continue;
    ++auv2_lines;
    // Killed some 100 s into the mission, before its first declaration.
    EXPECT_EQ(sc.outcome, Outcome::kLost) << sc.declarator;
  }
  EXPECT_EQ(auv2_lines, 2);

  // The killed process's shared-memory segments must not break a new run on the same domain.
  const RunResult again = run_in_processes(options_for(path, 53), s, 0, run_seed_for(s, 0), RunOptions{});
  ASSERT_EQ(again.vehicles.size(), 2u);
  EXPECT_FALSE(again.vehicles[0].lost);
  EXPECT_FALSE(again.vehicles[1].lost);
}

// The scorer is not on the lock-step's path: on a loaded host it falls
// behind the world and the vehicles, and the run must still be recorded bit
// for bit. SIGSTOP makes the lag certain instead of lucky: with the writers
// keeping 32 samples, a 0.3 s pause lost hundreds of periods of answers
// (the scorer now says so and fails with status 5; before, it recorded
// another first time near the source); with a fixed 0.3 s linger at the end,
// a scorer paused over the end never heard it and gave up with status 3.
enum class Pause { kAtTheStart, kMidRun, kOverTheRunsEnd };
std::string pause_name(const ::testing::TestParamInfo<Pause>& i) {
  const char* names[] = {"AtTheStart", "MidRun", "OverTheRunsEnd"};
  return names[static_cast<int>(i.param)];
}
class PausedScorer : public ::testing::TestWithParam<Pause> {};

TEST_P(PausedScorer, RecordsWhatTheInProcessBusDoes) {
  const Pause when = GetParam();
  const bool over_the_end = when == Pause::kOverTheRunsEnd;
  const auto vehicles = nlohmann::json::array({{{"id", "auv1"}}, {{"id", "auv2"}, {"home_m", {80.0, 30.0}}}});
  // Otherwise a mission long enough (6000 rounds) to still run after the pause.
  const char* names[] = {"procpausestart", "procpause", "procpauseend"};
  const std::string path = write_scenario(names[static_cast<int>(when)], vehicles, over_the_end ? 120.0 : 600.0, 1);
  const std::uint32_t domain = components::testing::test_domain_id(57 + static_cast<int>(when));
  const fs::path result = fs::temp_directory_path() /
                          ("plume-pause-" + std::to_string(getpid()) + names[static_cast<int>(when)] + ".json");
  auto score = command(path, "score", domain, "10");
  score.insert(score.end(), {"--result", result.string()});
  auto world = command(path, "world", domain, "10");
  world.insert(world.end(), {"--answer-timeout", "10"});
  auto v1 = command(path, "vehicle", domain, "10");
  v1.insert(v1.end(), {"--id", "auv1"});
  auto v2 = command(path, "vehicle", domain, "10");
  v2.insert(v2.end(), {"--id", "auv2"});

  namespace phases = plume_msgs::msg::RunStatus_Constants;
  PhaseWatch watch(domain);
  ChildProcess scorer(score), w(world), a1(v1), a2(v2);
  ASSERT_TRUE(watch.wait_for(phases::PHASE_RUNNING, 60s)) << "the run never started";
  if (when == Pause::kMidRun) std::this_thread::sleep_for(300ms);  // well into the mission
  ASSERT_EQ(w.poll(), -1) << "the world ended before the scorer could be paused";
  ::kill(scorer.pid(), SIGSTOP);
  if (over_the_end) {
    // Paused until the world has reported the end, and longer than the old linger.
    const bool ended = watch.wait_for(phases::PHASE_FINISHED, 60s);
    std::this_thread::sleep_for(500ms);
    ::kill(scorer.pid(), SIGCONT);
    ASSERT_TRUE(ended) << "the run never ended";
  } else {
    std::this_thread::sleep_for(when == Pause::kMidRun ? 1000ms : 500ms);  // hundreds of rounds, or thousands
    const int world_status = w.poll();
    ::kill(scorer.pid(), SIGCONT);
    ASSERT_EQ(world_status, -1) << "the world ended while the scorer was paused";
  }
  EXPECT_EQ(scorer.wait(), 0);
  EXPECT_EQ(w.wait(), 0);
  EXPECT_EQ(a1.wait(), 0);
  EXPECT_EQ(a2.wait(), 0);
  std::ifstream in(result);
  ASSERT_TRUE(in.good()) << "the scorer wrote no result";
  const RunResult across = nlohmann::json::parse(in).get<RunResult>();
  const Scenario s = load_scenario_file(path);
  const RunResult local = run_single_inprocess(s, 0, run_seed_for(s, 0), RunOptions{});
  testing::expect_same_run(local, across);
  EXPECT_EQ(score_run(scoring_params(s), local), score_run(scoring_params(s), across));
}

INSTANTIATE_TEST_SUITE_P(ProcessRun, PausedScorer,
                         ::testing::Values(Pause::kAtTheStart, Pause::kMidRun, Pause::kOverTheRunsEnd), pause_name);

TEST(ProcessRun, WhenTheWorldDiesTheOthersLeaveWithStatus3) {
  const std::string path = write_scenario("procworld", nlohmann::json::array({{{"id", "auv1"}}}), 600.0);
  const std::uint32_t domain = components::testing::test_domain_id(54);
  auto score = command(path, "score", domain);
  score.insert(score.end(), {"--result", "-"});
  auto v1 = command(path, "vehicle", domain);
  v1.insert(v1.end(), {"--id", "auv1"});
  ChildProcess scorer(score), w(command(path, "world", domain)), a1(v1);
  ASSERT_TRUE(wait_until_running(domain, 60s)) << "the run never started";
  ASSERT_EQ(w.poll(), -1);
  w.kill_hard();
  // Both notice the silence (2 s) and leave; the bound only keeps a hang from stalling the suite.
  const auto limit = std::chrono::steady_clock::now() + 30s;
  while ((scorer.poll() < 0 || a1.poll() < 0) && std::chrono::steady_clock::now() < limit)
    std::this_thread::sleep_for(20ms);
  EXPECT_EQ(a1.poll(), 3);
  EXPECT_EQ(scorer.poll(), 3);
}

}  // namespace
}  // namespace plume::scenarios

namespace plume::scenarios {
namespace {

TEST(ProcessRun, RealTimeWorldIsPacedByTheWallClockAndTheVehicleFollows) {
  const std::string path = write_scenario("procrt", nlohmann::json::array({{{"id", "auv1"}}}), 20.0);
  const std::uint32_t domain = components::testing::test_domain_id(55);
  const fs::path out = fs::temp_directory_path() / ("plume-rt-" + std::to_string(getpid()) + ".txt");
  auto world = command(path, "world", domain);
  world.insert(world.end(), {"--observers", "0", "--realtime", "--speed", "10"});
  auto v1 = command(path, "vehicle", domain);
  v1.insert(v1.end(), {"--id", "auv1"});
  ChildProcess w(world, out.string()), a1(v1);
  EXPECT_EQ(w.wait(), 0);
  EXPECT_EQ(a1.wait(), 0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  double sim_s = 0, wall_s = 0;
  ASSERT_EQ(std::sscanf(text.str().c_str(), "plume world: %lf simulated s in %lf wall s", &sim_s, &wall_s), 2)
      << text.str();
  EXPECT_NEAR(sim_s, 20.0, 0.2);
  // Paced at 10x: the mission cannot take less than 2 s of wall time (a lower
  // bound only; a loaded machine may take longer).
  EXPECT_GE(wall_s, 1.9);
}

}  // namespace
}  // namespace plume::scenarios
