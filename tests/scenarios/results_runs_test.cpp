#include "scenarios/results_runs.h"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "test_paths.h"

namespace plume::scenarios {
namespace {

Score make(std::uint32_t run, Outcome outcome) {
  Score s;
  s.run = run;
  s.seed = 0xFEDCBA9876543210ULL;  // above 2^63: must survive as an unsigned integer
  s.vehicle = "auv1";
  s.declarator = "siz_f";
  s.outcome = outcome;
  s.lcdps = 9;
  s.lcdp_stats.contact_origin = {1, 2, 0, 6};
  s.lcdp_stats.interval_bins = {0, 1, 0, 0, 2, 3, 1, 0, 1};
  s.lcdp_stats.interval_sum_s = 0.1 + 214.37;
  if (outcome != Outcome::kOverTime) {
    s.x_m = 20.1 + run;
    s.y_m = -0.3;
    s.t_s = 321.07;
    s.error_m = 0.1 / 3.0;
    s.dx_m = 0.1;
    s.dy_m = -0.3;
    s.t_d_s = 321.07;
    s.t_from_home_s = 187.79;
  }
  return s;
}

const LineIdentity kIdentity{"00112233445566ff", 7};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RunsJsonl, LineRoundTripsExactlyWithNullsForAbsentFields) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kOverTime}) {
    const Score s = make(4, o);
    const std::string line = score_to_json_line(s, kIdentity);
    EXPECT_EQ(score_from_json_line(line), s) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos);
  }
  EXPECT_NE(score_to_json_line(make(1, Outcome::kOverTime), kIdentity).find("\"x_m\":null"), std::string::npos);
  EXPECT_EQ(score_to_json_line(make(1, Outcome::kSuccess), kIdentity)
                .rfind("{\"scenario_digest\":\"00112233445566ff\",\"master_seed\":7,\"run\":1,\"seed\":18364758544493064720,", 0),
            0u);
}

// Found by fuzzing: a whole-number field holding a float out of range (or an
// integer too large for its type) is an error naming the field, not a cast
// out of range (undefined behaviour) or a silent wrap.
TEST(RunsJsonl, OutOfRangeWholeNumbersAreRefusedByName) {
  const std::string good = score_to_json_line(make(1, Outcome::kOverTime), kIdentity);
  auto with = [&](const std::string& key, const std::string& value) {
    nlohmann::json j = nlohmann::json::parse(good);
    j[key] = nlohmann::json::parse(value);
    return j.dump();
  };
  auto error_of = [](const std::string& line) -> std::string {
    try {
      score_from_json_line(line);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(with("seed", "13278713582453266490040432")).find("seed: expected a whole number"),
            std::string::npos);
  EXPECT_NE(error_of(with("run", "5000000000")).find("run: expected at most 4294967295"), std::string::npos);
  EXPECT_NE(error_of(with("lcdps", "-3")).find("lcdps: expected a whole number"), std::string::npos);
  EXPECT_NE(error_of(with("contact_leaf", "[1, 2.5, 0, 0]")).find("contact_leaf/1"), std::string::npos);
  EXPECT_EQ(error_of(good), "");
}

TEST(RunsJsonl, WriterPutsRunsInSequenceOrderWhateverOrderTheyFinish) {
  const auto dir = testing::scratch_dir();
  {
    OrderedRunsWriter w(dir / "runs.jsonl", kIdentity);
    w.submit(2, {make(2, Outcome::kSuccess)});
    w.submit(1, {make(1, Outcome::kSuccess), make(1, Outcome::kOverTime)});
    EXPECT_EQ(w.written(), 0u);
    EXPECT_EQ(w.buffered(), 2u);
    w.submit(0, {make(0, Outcome::kSpurious)});
    EXPECT_EQ(w.written(), 3u);
    EXPECT_EQ(w.buffered(), 0u);
  }
  const RunsFileContent c = read_runs_jsonl(dir / "runs.jsonl");
  ASSERT_EQ(c.scores.size(), 4u);
  EXPECT_EQ(c.scores[0].run, 0u);
  EXPECT_EQ(c.scores[1].run, 1u);
  EXPECT_EQ(c.scores[2].outcome, Outcome::kOverTime);
  EXPECT_EQ(c.scores[3].run, 2u);
  EXPECT_FALSE(c.truncated_tail);
}

TEST(RunsJsonl, ConcurrentSubmissionsGiveTheSameFileAsSequential) {
  const auto dir = testing::scratch_dir();
  {
    OrderedRunsWriter seq(dir / "a.jsonl", kIdentity);
    for (std::uint32_t i = 0; i < 200; ++i) seq.submit(i, {make(i, Outcome::kSuccess)});
  }
  {
    OrderedRunsWriter par(dir / "b.jsonl", kIdentity);
    std::vector<std::thread> threads;
    for (std::uint32_t t = 0; t < 4; ++t) {
      threads.emplace_back([&par, t] {
        for (std::uint32_t i = 199 - t; i < 200; i -= 4) par.submit(i, {make(i, Outcome::kSuccess)});
      });
    }
    for (auto& t : threads) t.join();
  }
  EXPECT_EQ(slurp(dir / "a.jsonl"), slurp(dir / "b.jsonl"));
}

TEST(RunsJsonl, ReaderToleratesATruncatedLastLineOnly) {
  const auto dir = testing::scratch_dir();
  const std::string good = score_to_json_line(make(0, Outcome::kSuccess), kIdentity) + "\n";
  const std::string cut = score_to_json_line(make(1, Outcome::kSuccess), kIdentity).substr(0, 80);
  {
    std::ofstream(dir / "runs.jsonl", std::ios::binary) << good << cut;
  }
  const RunsFileContent c = read_runs_jsonl(dir / "runs.jsonl");
  EXPECT_EQ(c.scores.size(), 1u);
  EXPECT_TRUE(c.truncated_tail);
  EXPECT_EQ(c.valid_bytes, good.size());

  {
    std::ofstream(dir / "bad.jsonl", std::ios::binary) << cut << "\n" << good;
  }
  try {
    read_runs_jsonl(dir / "bad.jsonl");
    FAIL() << "a bad line in the middle must not be skipped";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:1:"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(read_runs_jsonl(dir / "missing.jsonl").scores.empty());
}

}  // namespace
}  // namespace plume::scenarios
