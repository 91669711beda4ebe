// plume sweep: the grid, its validation before anything runs, and a real
// two-parameter sweep with its files, resume and refusals.
#include "scenarios/sweep_grid.h"

#include <gtest/gtest.h>

#include "plume_command.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;
using testing::plume;
using testing::scratch_dir;
using testing::slurp_file;

TEST(SweepGrid, ParsesValuesAsJsonWithBareWordsAsStrings) {
  const SweepParameter p = parse_sweep_parameter("/vehicles/0/home_m=[80,-30],[80,30]");
  EXPECT_EQ(p.pointer, "/vehicles/0/home_m");
  ASSERT_EQ(p.values.size(), 2u);
  EXPECT_EQ(p.values[1], json::parse("[80,30]"));
  const SweepParameter q = parse_sweep_parameter("/world/filaments/dispersion=3d,\"2d\"");
  EXPECT_EQ(q.values[0], "3d");
  EXPECT_EQ(q.values[1], "2d");
  EXPECT_EQ(parse_sweep_parameter("/runs=1,2.5").values[1], 2.5);
  EXPECT_THROW(parse_sweep_parameter("runs=1"), std::invalid_argument);
  EXPECT_THROW(parse_sweep_parameter("/runs"), std::invalid_argument);
  EXPECT_THROW(parse_sweep_parameter("/runs=1,,2"), std::invalid_argument);
  EXPECT_THROW(parse_sweep_parameter("/runs=1,1"), std::invalid_argument);
}

TEST(SweepGrid, CartesianProductFirstParameterSlowest) {
  const auto grid = sweep_grid({parse_sweep_parameter("/a/eps=4,6"), parse_sweep_parameter("/b/n=5,6,7")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].label, "eps=4 n=5");
  EXPECT_EQ(grid[2].label, "eps=4 n=7");
  EXPECT_EQ(grid[3].label, "eps=6 n=5");
  EXPECT_EQ(grid[5].folder, "005_eps-6_n-7");
  const json applied = apply_sweep_point(json{{"a", {{"eps", 1}}}, {"b", {{"n", 2}}}},
                                         {parse_sweep_parameter("/a/eps=4,6"), parse_sweep_parameter("/b/n=5,6,7")},
                                         grid[4]);
  EXPECT_EQ(applied["a"]["eps"], 6);
  EXPECT_EQ(applied["b"]["n"], 6);
  EXPECT_THROW(apply_sweep_point(json::object(), {parse_sweep_parameter("/a/eps=4")}, sweep_grid({parse_sweep_parameter("/a/eps=4")})[0]),
               std::invalid_argument);
}

std::string smoke() { return (testing::source_dir() / "scenarios" / "smoke.json").string(); }

TEST(SweepCli, EveryPointIsValidatedBeforeAnythingRuns) {
  const auto dir = scratch_dir();
  const auto r = plume("sweep " + smoke() + " --set /vehicles/0/siz_f/epsilon_m=4,-1 --set /vehicles/0/siz_f/nmin=6 "
                       "--runs 1 -q --out " + (dir / "s").string(),
                       dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_HAS(r.err, "--set /vehicles/0/siz_f/nmin: names nothing in the scenario");
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
  const auto bad = plume("sweep " + smoke() + " --set /vehicles/0/siz_f/epsilon_m=4,-1 --runs 1 -q --out " +
                             (dir / "s").string(),
                         dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_HAS(bad.err, "(sweep point 001_epsilon_m--1: epsilon_m=-1): /vehicles/0/siz_f/epsilon_m: expected a number in (0");
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
}

TEST(SweepCli, TwoParameterSweepWritesPointsTableAndPageAndResumes) {
  const auto dir = scratch_dir();
  const auto out = dir / "sweep";
  const std::string args = "sweep " + smoke() +
                           " --set /vehicles/0/siz_f/epsilon_m=4,8 --set /vehicles/0/siz_f/n_min=5,6 --runs 2 -q "
                           "--jobs 2 --out " + out.string();
  const auto r = plume(args, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json sweep = json::parse(slurp_file(out / "sweep.json"));
  ASSERT_EQ(sweep["points"].size(), 4u);
  EXPECT_EQ(sweep["plan"]["seeds"], "common");
  for (const auto& p : sweep["points"]) {
    const auto folder = out / "points" / p["folder"].get<std::string>();
    EXPECT_EQ(testing::count_lines(slurp_file(folder / "runs.jsonl")), 4u) << folder;  // 2 runs × 2 declarators
    EXPECT_TRUE(std::filesystem::exists(folder / "report.html"));
    EXPECT_EQ(p["master_seed"], 7);  // smoke.json's seed at every point
    EXPECT_TRUE(p["declarators"]["siz_f"].contains("success_rate_ci95"));
  }
  // SIZ_T is not swept: with common random numbers its rows are identical at every point.
  EXPECT_EQ(sweep["points"][0]["declarators"]["siz_t"], sweep["points"][3]["declarators"]["siz_t"]);
  const std::string md = slurp_file(out / "sweep.md");
  EXPECT_HAS(md, "| 003_epsilon_m-8_n_min-6 | 8 | 6 |");
  const std::string page = slurp_file(out / "sweep.html");
  EXPECT_HAS(page, "against /vehicles/0/siz_f/epsilon_m");
  EXPECT_HAS(page, "class=\"sweep-point\"");

  const auto again = plume(args, dir);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_HAS(again.out, "resumed 2 completed runs, ran 0");
  EXPECT_EQ(json::parse(slurp_file(out / "sweep.json")), sweep);

  const auto other = plume("sweep " + smoke() + " --set /vehicles/0/siz_f/epsilon_m=4,9 --runs 2 -q --out " +
                               out.string(),
                           dir);
  EXPECT_EQ(other.status, 2);
  EXPECT_HAS(other.err, "holds another sweep");
}

}  // namespace
}  // namespace plume::scenarios
