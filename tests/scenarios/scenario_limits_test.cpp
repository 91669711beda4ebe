// Scenarios and command lines that would crash or hang plume are refused
// with their numbers: nesting too deep for any walk, absurd work per run,
// durations that overflow a clock.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenarios/json_depth.h"
#include "scenarios/scenario_loader.h"
#include "test_paths.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using testing::plume;

TEST(ScenarioLimits, NestingDepthIsFoundWithoutRecursionAndIgnoresStrings) {
  EXPECT_EQ(json_nesting_depth(R"({"a":[1,{"b":"[[[[{{{{"}]})").depth, 3u);
  EXPECT_EQ(json_nesting_depth(R"({"a":"\"[[["})").depth, 1u);
  const std::string deep(40000, '[');
  const JsonDepth d = json_nesting_depth(deep);
  EXPECT_TRUE(d.over_limit);
  EXPECT_EQ(d.offset, kMaxScenarioNestingDepth);
}

TEST(ScenarioLimits, ADeeplyNestedFileIsRefusedNotACrash) {
  const fs::path dir = testing::scratch_dir();
  const fs::path deep = dir / "deep.json";
  {
    std::ofstream out(deep);
    out << R"({"name":"deep","vehicles":[{"id":"auv1"}],"description":)";
    out << std::string(40000, '[') << std::string(40000, ']') << "}";
  }
  for (const std::string cmd : {"validate ", "run "}) {
    const auto r = plume(cmd + deep.string() + (cmd == "run " ? " --out " + (dir / "out").string() : ""), dir);
    EXPECT_EQ(r.status, 2) << cmd << r.err;
    EXPECT_NE(r.err.find(deep.string() + ": byte "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": expected JSON nested at most 64 levels deep"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ScenarioLimits, AbsurdWorkPerRunIsRefusedByValidateWithTheNumbers) {
  try {
    parse_scenario(R"({"name":"hang","vehicles":[{"id":"auv1"}],"world":{"dt_s":1e-9},
                      "mission":{"control_period_s":1e-7}})",
                   "hang.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u) << e.what();
    EXPECT_EQ(e.messages()[0],
              "hang.json: /world/dt_s: expected at most 1e+09 world steps per run, found (spin_up_s 60 + t_max_s "
              "1000) / dt_s 1e-09 = 1.06e+12 steps; raise world.dt_s or shorten the mission");
  }
  // The paper's scenario is 1.06e5 steps: far inside.
  EXPECT_NO_THROW(load_scenario_file(testing::source_dir() / "scenarios" / "paper_table1.json"));
  // A control period that is not a whole number of steps stays refused.
  EXPECT_THROW(parse_scenario(R"({"name":"p","vehicles":[{"id":"auv1"}],"mission":{"control_period_s":0.105}})",
                              "p.json"),
               ScenarioError);
}

TEST(ScenarioLimits, DurationOptionsAreRangeChecked) {
  const fs::path dir = testing::scratch_dir();
  const std::string smoke = (testing::source_dir() / "scenarios" / "smoke.json").string();
  for (const std::string& args : {"vehicle " + smoke + " --id auv1 --startup-timeout 1e300",
                                 "vehicle " + smoke + " --id auv1 --silence-timeout 0",
                                 "world " + smoke + " --answer-timeout 1e7", "score " + smoke + " --startup-timeout -1",
                                 "score " + smoke + " --startup-timeout nan"}) {
    const auto r = plume(args, dir);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("seconds in [0.001, 1e6]"), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace plume::scenarios
