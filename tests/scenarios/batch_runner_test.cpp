#include "scenarios/batch_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>

#include "scenarios/results_runs.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Scenario two_vehicles(std::uint32_t runs) {
  Scenario s = parse_scenario(
      R"({"name":"fake","vehicles":[{"id":"a"},{"id":"b","siz_t":{"enabled":false}}],"master_seed":11})",
      "fake.json");
  s.runs = runs;
  return s;
}

// A stand-in for run_single whose outcome depends only on the seed: the batch
// machinery is tested without simulating plumes.
RunResult fake_run(const Scenario& s, std::uint32_t index, std::uint64_t seed, const RunOptions& options) {
  RunResult r;
  r.run_index = index;
  r.run_seed = seed;
  for (const VehicleSpec& v : s.vehicles) {
    VehicleRunResult out;
    out.id = v.id;
    out.declarators = declarator_names(v);
    const double e = static_cast<double>(seed % 1300) / 100.0;  // 0 .. 13 m off the source
    out.first_near_source_t_s = 100.0 + static_cast<double>(seed % 7);
    out.lcdps = {{90.0, {30.0, 1.0}, 0.0}};
    out.closest_neighbour_m = 3.0 + static_cast<double>(seed % 5);  // 3 .. 7 m: some below 5 m
    for (const std::string& d : out.declarators) {
      if (seed % 11 == 0) continue;  // some never declare
      out.declarations.push_back({d, 250.0 + static_cast<double>(seed % 100), {20.0 + e, 0.0}, 6});
    }
    if (options.record_trace) out.trace.push_back({0.0, v.home_m, 0.0, 0, false, 0.0});
    r.vehicles.push_back(std::move(out));
  }
  return r;
}

BatchOptions options(const fs::path& dir, unsigned jobs) { return testing::quiet_batch(dir, jobs); }

TEST(BatchRunner, ResultsDoNotDependOnTheNumberOfJobs) {
  const auto dir = testing::scratch_dir();
  const Scenario s = two_vehicles(60);
  const BatchResult one = run_batch(s, options(dir / "j1", 1), fake_run);
  const BatchResult four = run_batch(s, options(dir / "j4", 4), fake_run);
  EXPECT_EQ(one.runs_executed, 60u);
  EXPECT_EQ(slurp(dir / "j1" / "runs.jsonl"), slurp(dir / "j4" / "runs.jsonl"));
  EXPECT_EQ(one.scores.size(), 60u * 3u);  // a: siz_t + siz_f, b: siz_f
  EXPECT_EQ(one.scores, four.scores);
}

TEST(BatchRunner, WritesEveryResultsFile) {
  const auto dir = testing::scratch_dir();
  BatchOptions o = options(dir, 2);
  o.trace_runs = 2;
  run_batch(two_vehicles(5), o, fake_run);
  for (const char* f : {"scenario.json", "batch.json", "runs.jsonl", "summary.json", "table.md",
                        "trace/run_00000_a.csv", "trace/run_00001_b.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "trace/run_00002_a.csv"));
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary.at("scenario"), "fake");
  EXPECT_EQ(summary.at("runs"), 5);
  EXPECT_EQ(summary.at("declarators").at("siz_f").at("runs"), 10);  // 5 runs x 2 vehicles
  EXPECT_TRUE(summary.at("vehicles").contains("b"));
  for (const char* key : {"runs", "success", "success_rate", "spurious", "over_time", "mean_dx_m", "mean_dy_m",
                          "mean_error_m", "within_2m", "within_2_5m", "within_5_10m", "mean_time_to_declare_s"}) {
    EXPECT_TRUE(summary.at("declarators").at("siz_t").contains(key)) << key;
  }
  // The resolved scenario in the folder can be run again as it is.
  EXPECT_NO_THROW(load_scenario_file(dir / "scenario.json"));
}

TEST(BatchRunner, ResumeAfterAnInterruptionLosesAndDuplicatesNothing) {
  const auto dir = testing::scratch_dir();
  const Scenario s = two_vehicles(40);
  run_batch(s, options(dir / "whole", 2), fake_run);

  // Interrupted: run 23 fails (as a killed process would stop), with later
  // runs finished but not yet written; then half a run and half a line at
  // the end of the file, as a kill during a write leaves them.
  std::atomic<int> calls{0};
  auto failing = [&](const Scenario& sc, std::uint32_t i, std::uint64_t seed, const RunOptions& o) {
    ++calls;
    if (i == 23) throw std::runtime_error("killed");
    return fake_run(sc, i, seed, o);
  };
  EXPECT_THROW(run_batch(s, options(dir / "resumed", 2), failing), std::runtime_error);
  const RunsFileContent partial = read_runs_jsonl(dir / "resumed" / "runs.jsonl");
  ASSERT_EQ(partial.scores.size(), 23u * 3u);
  {
    const RunResult r23 = fake_run(s, 23, run_seed_for(s, 23), {});
    const auto lines = score_run(scoring_params(s), r23);
    std::ofstream out(dir / "resumed" / "runs.jsonl", std::ios::app | std::ios::binary);
    const LineIdentity id{scenario_digest(s), s.master_seed};
    out << score_to_json_line(lines[0], id) << "\n" << score_to_json_line(lines[1], id).substr(0, 30);
  }

  const BatchResult r = run_batch(s, options(dir / "resumed", 2), fake_run);
  EXPECT_EQ(r.runs_resumed, 23u);
  EXPECT_EQ(r.runs_executed, 17u);
  EXPECT_EQ(slurp(dir / "resumed" / "runs.jsonl"), slurp(dir / "whole" / "runs.jsonl"));
  // swarm.jsonl comes from the lines on disk: one per (run, group), as a batch never interrupted.
  const std::string swarm = slurp(dir / "whole" / "swarm.jsonl");
  EXPECT_EQ(std::count(swarm.begin(), swarm.end(), '\n'), 40 * 3);  // all_declarators, siz_t, siz_f
  EXPECT_EQ(slurp(dir / "resumed" / "swarm.jsonl"), swarm);

  // A complete folder resumes to itself without running anything.
  const BatchResult again = run_batch(s, options(dir / "resumed", 2), [](auto&&...) -> RunResult {
    throw std::runtime_error("nothing should run");
  });
  EXPECT_EQ(again.runs_executed, 0u);
  EXPECT_EQ(slurp(dir / "resumed" / "runs.jsonl"), slurp(dir / "whole" / "runs.jsonl"));
}

TEST(BatchRunner, MoreRunsExtendAFinishedFolder) {
  const auto dir = testing::scratch_dir();
  run_batch(two_vehicles(10), options(dir / "ext", 2), fake_run);
  const BatchResult r = run_batch(two_vehicles(25), options(dir / "ext", 2), fake_run);
  EXPECT_EQ(r.runs_resumed, 10u);
  run_batch(two_vehicles(25), options(dir / "direct", 2), fake_run);
  EXPECT_EQ(slurp(dir / "ext" / "runs.jsonl"), slurp(dir / "direct" / "runs.jsonl"));
}

TEST(BatchRunner, RefusesAFolderOfAnotherScenarioOrShard) {
  const auto dir = testing::scratch_dir();
  run_batch(two_vehicles(3), options(dir, 1), fake_run);
  Scenario other = two_vehicles(3);
  other.master_seed = 12;
  EXPECT_THROW(run_batch(other, options(dir, 1), fake_run), BatchError);
  BatchOptions shard = options(dir, 1);
  shard.shard_count = 2;
  EXPECT_THROW(run_batch(two_vehicles(3), shard, fake_run), BatchError);
}

TEST(BatchRunner, MergedShardsEqualTheUnshardedBatch) {
  const auto dir = testing::scratch_dir();
  const Scenario s = two_vehicles(31);
  run_batch(s, options(dir / "all", 2), fake_run);
  std::vector<fs::path> shards;
  for (std::uint32_t i = 0; i < 3; ++i) {
    BatchOptions o = options(dir / ("shard" + std::to_string(i)), 1);
    o.shard_index = i;
    o.shard_count = 3;
    const BatchResult r = run_batch(s, o, fake_run);
    EXPECT_EQ(r.runs_in_shard, i == 0 ? 11u : 10u);
    shards.push_back(o.out_dir);
  }
  EXPECT_THROW(merge_shards({shards[0], shards[1]}, dir / "partial"), BatchError);  // shard 2 missing
  EXPECT_THROW(merge_shards({shards[0], shards[0], shards[2]}, dir / "twice"), BatchError);
  merge_shards({shards[2], shards[0], shards[1]}, dir / "merged");
  EXPECT_EQ(slurp(dir / "merged" / "runs.jsonl"), slurp(dir / "all" / "runs.jsonl"));
  auto a = nlohmann::json::parse(slurp(dir / "all" / "summary.json"));
  auto m = nlohmann::json::parse(slurp(dir / "merged" / "summary.json"));
  EXPECT_EQ(a.at("declarators"), m.at("declarators"));
  EXPECT_EQ(a.at("vehicles"), m.at("vehicles"));
  EXPECT_EQ(a.at("runs"), m.at("runs"));
  EXPECT_EQ(a.at("swarm"), m.at("swarm"));
  EXPECT_EQ(slurp(dir / "merged" / "swarm.jsonl"), slurp(dir / "all" / "swarm.jsonl"));
  EXPECT_GT(a.at("swarm").at("all_declarators").at("runs_below_min_separation").get<int>(), 0);
}

TEST(BatchRunner, ShardArgumentIsChecked) {
  EXPECT_EQ(parse_shard("0/4"), std::make_pair(0u, 4u));
  EXPECT_EQ(parse_shard("3/4"), std::make_pair(3u, 4u));
  for (const char* bad : {"4/4", "1/0", "a/b", "1", "/3", "2/", "-1/3"}) {
    EXPECT_THROW(parse_shard(bad), BatchError) << bad;
  }
  EXPECT_EQ(shard_run_indices(7, 1, 3), (std::vector<std::uint32_t>{1, 4}));
}

}  // namespace
}  // namespace plume::scenarios
