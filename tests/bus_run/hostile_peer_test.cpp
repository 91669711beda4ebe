// Default mode (no DDS Security): a hostile participant on the run's domain,
// there before the run and forging one attack of the issue each time, leaves
// the run's result exactly as it is without it. The world binds auv1 to the
// participant that announced it and refuses ids the scenario does not have;
// the scorer takes auv1's samples only from that participant and the world's
// only from the world's; the vehicle takes readings and status only from the
// world that sent its RunInfo. (The vehicle's own impossible samples are
// rejected_vehicle_test.cpp.)

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/bus_run/process_run.h"
#include "scenarios/results_runs.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using components::ChildProcess;

fs::path temp_dir(const std::string& what) {
  const fs::path d = fs::temp_directory_path() / ("plume-hostile-test-" + std::to_string(getpid())) / what;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Attack {
  const char* name;  // hostile_peer's ATTACK
};

class HostilePeer : public ::testing::TestWithParam<Attack> {
 protected:
  static void SetUpTestSuite() {
    const fs::path p = temp_dir("scenario") / "hostile1.json";
    const nlohmann::json j = {{"name", "hostile1"},
                              {"vehicles", nlohmann::json::array({{{"id", "auv1"}, {"home_m", {80.0, -30.0}}}})},
                              {"mission", {{"t_max_s", 60.0}, {"spin_up_s", 20.0}}},
                              {"runs", 1},
                              {"master_seed", 11}};
    std::ofstream(p) << j.dump(2);
    scenario_path_ = new std::string(p.string());
    undisturbed_ = new std::string(lines(run(components::testing::test_domain_id(120))));
  }
  static void TearDownTestSuite() {
    delete scenario_path_;
    delete undisturbed_;
  }

  // observers 2: the scorer and the attacker, which announces itself once it
  // has the run's RunInfo (hostile_peer.cpp), so the run cannot be over
  // before the attack has begun.
  static RunResult run(std::uint32_t domain, std::size_t observers = 1) {
    ProcessRunOptions o;
    o.plume_exe = PLUME_EXE;
    o.scenario_path = *scenario_path_;
    o.domain_base = domain;
    o.observers = observers;
    const Scenario s = load_scenario_file(*scenario_path_);
    return run_in_processes(o, s, 0, run_seed_for(s, 0), RunOptions{});
  }
  static std::string lines(const RunResult& r) {
    const Scenario s = load_scenario_file(*scenario_path_);
    std::string out;
    for (const auto& score : score_run(scoring_params(s), r)) out += score_to_json_line(score, LineIdentity{}) + "\n";
    return out;
  }

  static std::string* scenario_path_;
  static std::string* undisturbed_;
};
std::string* HostilePeer::scenario_path_ = nullptr;
std::string* HostilePeer::undisturbed_ = nullptr;

TEST_P(HostilePeer, LeavesTheRunsResultUnchanged) {
  // One domain per attack: the killed attacker of one must not meet the next run.
  static std::uint32_t next = 121;
  const std::uint32_t domain = components::testing::test_domain_id(next++);
  const fs::path report = temp_dir(GetParam().name) / "report.txt";
  ChildProcess hostile({PLUME_HOSTILE_PEER, std::to_string(domain), "hostile1/0", "auv1", GetParam().name},
                       report.string());
  const RunResult attacked = run(domain, 2);
  hostile.terminate();
  EXPECT_EQ(hostile.wait(), 0);
  const std::string said = read_file(report);
  ASSERT_FALSE(attacked.vehicles.empty());
  EXPECT_FALSE(attacked.vehicles[0].lost) << said;
  EXPECT_FALSE(attacked.vehicles[0].rejected_reason) << *attacked.vehicles[0].rejected_reason;
  EXPECT_EQ(lines(attacked), *undisturbed_) << said;
  // The attack happened: it reached the run's readers and forged samples.
  EXPECT_EQ(said.find("forged 0\n"), std::string::npos) << said;
  EXPECT_NE(said.find("run_info received"), std::string::npos) << said;
  EXPECT_EQ(said.find("run_info received 0\n"), std::string::npos) << said;
}

// "rogue_9" once stalled the run over Fast DDS: nine rogue ids, auv1 and the
// scorer are eleven instances of the keyed VehicleAnnounce topic, and Fast
// DDS's default of ten instances per reader refused the eleventh — the
// scorer's — silently (the cause of "10 vehicles never start" too; the
// profiles now allow 256). A flood of more ids than that is a denial of
// service default mode does not stop (README "Security").
INSTANTIATE_TEST_SUITE_P(IssueAttacks, HostilePeer,
                         ::testing::Values(Attack{"mission_complete"}, Attack{"empty_poses"}, Attack{"nan_poses"},
                                           Attack{"far_poses"}, Attack{"poses_1000"}, Attack{"future_period"},
                                           Attack{"declaration_2s"}, Attack{"nan_declaration"},
                                           Attack{"run_status"}, Attack{"rogue_9"}, Attack{"rogue_1"}),
                         [](const ::testing::TestParamInfo<Attack>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace plume::scenarios
