// kill -9 at random moments: a batch killed again and again and resumed
// each time ends with the runs.jsonl an uninterrupted batch writes, byte for
// byte, and between kills the file is always a prefix of it (nothing torn,
// nothing foreign). The moments come from a seeded generator, as fractions
// of the uninterrupted batch's wall time; PLUME_CHAOS_KILLS sets how many
// (6 here, 20 in scripts/chaos.sh).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "scenarios/results_files.h"
#include "test_paths.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

int kills_wanted() {
  const char* v = std::getenv("PLUME_CHAOS_KILLS");
  return v && *v ? std::atoi(v) : 6;
}

TEST(Chaos, KilledAtRandomMomentsAndResumedEqualsAnUninterruptedBatch) {
  const fs::path dir = testing::scratch_dir();
  const fs::path scenario = testing::write_json(
      dir / "chaos.json", {{"name", "chaos"},
                           {"vehicles", json::array({{{"id", "auv1"}}, {{"id", "auv2"}, {"home_m", {80.0, 30.0}}}})},
                           {"runs", 16},
                           {"master_seed", 5},
                           {"mission", {{"t_max_s", 120.0}, {"spin_up_s", 10.0}}}});
  const auto run_args = [&](const fs::path& out) { return "run " + scenario.string() + " -q -j2 --out " + out.string(); };

  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(testing::plume(run_args(dir / "whole"), dir).status, 0);
  const double whole_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string expected = testing::slurp_file(dir / "whole" / results_files::kRuns);
  ASSERT_EQ(testing::count_lines(expected), 16u * 4u);

  const int kills = kills_wanted();
  std::mt19937_64 moments(20261215);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  const fs::path r = dir / "killed";
  int killed_mid_batch = 0;
  for (int i = 0; i < kills; ++i) {
    // Each kill comes within this attempt's share of the batch, so most land before it ends.
    const double delay_s = fraction(moments) * whole_s * 2.0 / kills;
    auto p = testing::start_plume(run_args(r), dir / "killed_stderr.txt");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    p.kill_hard();
    const int status = p.wait();
    if (status == 128 + SIGKILL) ++killed_mid_batch;
    else ASSERT_EQ(status, 0) << testing::slurp_file(dir / "killed_stderr.txt");
    const std::string now = testing::slurp_file(r / results_files::kRuns);
    ASSERT_EQ(expected.compare(0, now.size(), now), 0) << "after kill " << i << " at " << delay_s << " s";
  }
  const auto last = testing::plume(run_args(r), dir);
  ASSERT_EQ(last.status, 0) << last.err;
  EXPECT_EQ(testing::slurp_file(r / results_files::kRuns), expected);
  EXPECT_EQ(json::parse(testing::slurp_file(r / results_files::kSummary))["declarators"],
            json::parse(testing::slurp_file(dir / "whole" / results_files::kSummary))["declarators"]);
  EXPECT_GE(killed_mid_batch, 1);
  std::printf("chaos: %d of %d kills landed mid-batch (uninterrupted batch %.2f s)\n", killed_mid_batch, kills, whole_s);
}

}  // namespace
}  // namespace plume::scenarios
