// A results folder as a careless user and a hostile folder treat it: every
// reproduction of "results you can trust" ends in correct results or a
// clear message with a non-zero exit, and nothing already written is lost.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include "scenarios/folder_lock.h"
#include "scenarios/results_files.h"
#include "test_paths.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
namespace rf = results_files;
using nlohmann::json;
using testing::count_lines;
using testing::plume;
using testing::slurp_file;

// Small and quick: a run takes some 50 ms.
json small_scenario(const std::string& name, int runs, std::uint64_t seed) {
  return {{"name", name},
          {"vehicles", json::array({{{"id", "auv1"}}})},
          {"runs", runs},
          {"master_seed", seed},
          {"mission", {{"t_max_s", 100.0}, {"spin_up_s", 10.0}}}};
}

struct Folder {
  fs::path dir;
  fs::path a, k;  // two different scenarios
};

Folder setup() {
  Folder f;
  f.dir = testing::scratch_dir();
  f.a = testing::write_json(f.dir / "a.json", small_scenario("a", 6, 7));
  f.k = testing::write_json(f.dir / "k.json", small_scenario("k", 6, 11));
  return f;
}

// `more` may name --jobs; two threads otherwise.
std::string run_into(const fs::path& scenario, const fs::path& out, const std::string& more = {}) {
  const std::string jobs = more.find("-j") == std::string::npos ? " -j2" : "";
  return "run " + scenario.string() + " -q" + jobs + " --out " + out.string() + " " + more;
}

TEST(ResultsIntegrity, FewerRunsThanTheFolderHoldsIsRefusedAndNothingIsCut) {
  const Folder f = setup();
  const fs::path r = f.dir / "R";
  ASSERT_EQ(plume(run_into(f.a, r, "--runs 8"), f.dir).status, 0);
  const std::string before = slurp_file(r / rf::kRuns);
  EXPECT_EQ(count_lines(before), 16u);  // 8 runs x (SIZ_T, SIZ_F)
  for (const std::string runs : {"", "--runs 4"}) {
    const auto res = plume(run_into(f.a, r, runs), f.dir);
    EXPECT_EQ(res.status, 2) << runs;
    EXPECT_NE(res.err.find("holds a batch of 8 runs"), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("--runs 8"), std::string::npos) << res.err;
    EXPECT_EQ(slurp_file(r / rf::kRuns), before) << runs;
  }
  // More runs extend it; the first 16 lines stay as they were.
  ASSERT_EQ(plume(run_into(f.a, r, "--runs 10"), f.dir).status, 0);
  const std::string after = slurp_file(r / rf::kRuns);
  EXPECT_EQ(count_lines(after), 20u);
  EXPECT_EQ(after.compare(0, before.size(), before), 0);
}

TEST(ResultsIntegrity, ASecondWriterIsRefusedNamingTheHoldersPid) {
  const Folder f = setup();
  const fs::path r = f.dir / "R";
  ASSERT_EQ(plume(run_into(f.a, r), f.dir).status, 0);
  const std::string before = slurp_file(r / rf::kRuns);
  const std::string pid = "process " + std::to_string(getpid());
  {
    const FolderLock held(r, "the test");
    for (const std::string& args : {run_into(f.a, r), "report " + r.string(),
                                    "merge " + r.string() + " --out " + (f.dir / "M").string()}) {
      const auto res = plume(args, f.dir);
      EXPECT_EQ(res.status, 2) << args;
      EXPECT_NE(res.err.find("is being written by " + pid), std::string::npos) << args << ": " << res.err;
    }
  }
  EXPECT_EQ(slurp_file(r / rf::kRuns), before);
  // The lock goes with its holder: the folder is free again.
  EXPECT_EQ(plume("report " + r.string(), f.dir).status, 0);
}

TEST(ResultsIntegrity, TwoTerminalsOnOneFolderNeverDuplicateARun) {
  const Folder f = setup();
  const fs::path r = f.dir / "R";
  const fs::path k = testing::write_json(f.dir / "k24.json", small_scenario("k", 24, 11));
  const std::string args = "run " + k.string() + " -j1 -q --out " + r.string();
  auto first = testing::start_plume(args, f.dir / "first.txt");
  const auto second = plume(args, f.dir);
  const int first_status = first.wait();
  // Whichever comes second finds the folder locked, or (had the other already
  // finished) nothing left to do.
  for (const auto& [status, err] : {std::pair{first_status, testing::slurp_file(f.dir / "first.txt")},
                                    std::pair{second.status, second.err}}) {
    if (status == 0) continue;
    EXPECT_EQ(status, 2) << err;
    EXPECT_NE(err.find("is being written by process"), std::string::npos) << err;
  }
  EXPECT_TRUE(first_status == 0 || second.status == 0);
  ASSERT_EQ(plume(args, f.dir).status, 0);
  EXPECT_EQ(count_lines(slurp_file(r / rf::kRuns)), 48u);
  const json summary = json::parse(slurp_file(r / rf::kSummary));
  EXPECT_EQ(summary["declarators"]["siz_f"]["runs"], 24);
}

TEST(ResultsIntegrity, AFailedWriteCutsBackToWholeRunsExitsOneAndResumes) {
  const Folder f = setup();
  const fs::path whole = f.dir / "whole", r = f.dir / "R";
  ASSERT_EQ(plume(run_into(f.a, whole, "-j1"), f.dir).status, 0);
  const std::string expected = slurp_file(whole / rf::kRuns);
  std::size_t end_of_line4 = 0;
  for (int i = 0; i < 4; ++i) end_of_line4 = expected.find('\n', end_of_line4) + 1;
  // The disk fills up in the middle of run 2's first line.
  const std::string limit = "PLUME_FAULT_APPEND_LIMIT_BYTES=" + std::to_string(end_of_line4 + 40);
  const auto failed = plume(run_into(f.a, r, "-j1 --trace 6"), f.dir, limit);
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find((r / rf::kRuns).string()), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("No space left on device"), std::string::npos) << failed.err;
  // Whole runs only, the first two, and the batch stopped at once.
  const std::string partial = slurp_file(r / rf::kRuns);
  EXPECT_EQ(count_lines(partial), 4u);
  EXPECT_EQ(expected.compare(0, partial.size(), partial), 0);
  EXPECT_FALSE(fs::exists(r / rf::kSummary));
  EXPECT_FALSE(fs::exists(r / rf::kTraceDir / "run_00003_auv1.csv"));
  // Room again: the same command resumes to what an uninterrupted batch writes.
  const auto resumed = plume(run_into(f.a, r, "-j1"), f.dir);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed 2 completed runs, ran 4"), std::string::npos) << resumed.out;
  EXPECT_EQ(slurp_file(r / rf::kRuns), expected);
  EXPECT_EQ(json::parse(slurp_file(r / rf::kSummary))["declarators"],
            json::parse(slurp_file(whole / rf::kSummary))["declarators"]);
}

// A real full disk: a small tmpfs (root only; skipped where mount is not permitted).
class SmallDisk {
 public:
  explicit SmallDisk(const fs::path& at) : at_(at) {
    fs::create_directories(at);
    mounted_ = std::system(("mount -t tmpfs -o size=2m tmpfs " + at.string() + " 2>/dev/null").c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) std::system(("umount " + at_.string()).c_str());
  }
  bool mounted() const { return mounted_; }
  // Fills the disk, then frees `free_bytes` (whole pages).
  void fill_leaving(std::size_t free_bytes) {
    {
      std::ofstream out(at_ / "filler", std::ios::binary);
      const std::string page(4096, 'x');
      while (out.write(page.data(), page.size())) {
      }
    }
    const auto size = fs::file_size(at_ / "filler");
    fs::resize_file(at_ / "filler", size > free_bytes ? size - free_bytes : 0);
  }
  void free_all() { fs::remove(at_ / "filler"); }

 private:
  fs::path at_;
  bool mounted_ = false;
};

TEST(ResultsIntegrity, ABrieflyFullDiskLeavesAResumableFolderAndAFullOneStopsAtOnce) {
  const Folder f = setup();
  const fs::path twenty = testing::write_json(f.dir / "a20.json", small_scenario("a", 20, 7));
  ASSERT_EQ(plume(run_into(twenty, f.dir / "whole"), f.dir).status, 0);
  const std::string expected = slurp_file(f.dir / "whole" / rf::kRuns);
  ASSERT_GT(expected.size(), 4096u * 3 / 2);

  SmallDisk disk(f.dir / "disk");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path r = f.dir / "disk" / "R";
  // Room for the folder's identity files, the lock and one page of runs.jsonl.
  const std::size_t identity_bytes = fs::file_size(f.dir / "whole" / rf::kScenario) + 4096 + 4096;
  disk.fill_leaving((identity_bytes / 4096 + 2) * 4096);
  const auto failed = plume(run_into(twenty, r), f.dir);
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find((r / rf::kRuns).string()), std::string::npos) << failed.err;
  const std::string partial = slurp_file(r / rf::kRuns);
  EXPECT_GT(partial.size(), 0u);
  EXPECT_LT(partial.size(), expected.size());
  EXPECT_EQ(expected.compare(0, partial.size(), partial), 0) << "not whole runs of the uninterrupted batch";
  EXPECT_EQ(count_lines(partial) % 2, 0u);

  disk.free_all();
  const auto resumed = plume(run_into(twenty, r), f.dir);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(slurp_file(r / rf::kRuns), expected);

  // Full for good: refused at the first write, before any run is computed.
  const fs::path full = f.dir / "disk" / "full";
  disk.fill_leaving(0);
  const auto none = plume(run_into(twenty, full, "-j1 --trace 20"), f.dir);
  EXPECT_EQ(none.status, 1) << none.err;
  EXPECT_NE(none.err.find("No space left on device"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(full / rf::kTraceDir / "run_00000_auv1.csv"));
  EXPECT_FALSE(fs::exists(full / rf::kRuns) && fs::file_size(full / rf::kRuns) > 0);
}

TEST(ResultsIntegrity, MergeNeverOverwritesAnotherBatch) {
  const Folder f = setup();
  std::string shards;
  for (int i = 0; i < 2; ++i) {
    const fs::path s = f.dir / ("S" + std::to_string(i));
    ASSERT_EQ(plume(run_into(f.a, s, "--shard " + std::to_string(i) + "/2"), f.dir).status, 0);
    shards += " " + s.string();
  }
  const fs::path k = f.dir / "K";
  ASSERT_EQ(plume(run_into(f.k, k), f.dir).status, 0);
  const std::string k_runs = slurp_file(k / rf::kRuns);
  const auto res = plume("merge" + shards + " --out " + k.string(), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find("different scenario"), std::string::npos) << res.err;
  EXPECT_EQ(slurp_file(k / rf::kRuns), k_runs);
  EXPECT_EQ(json::parse(slurp_file(k / rf::kScenario))["name"], "k");

  // A folder that is not a results folder at all is not written either.
  const fs::path other = f.dir / "notes";
  fs::create_directories(other);
  std::ofstream(other / "thesis.tex") << "\\documentclass{article}";
  EXPECT_EQ(plume("merge" + shards + " --out " + other.string(), f.dir).status, 2);
  EXPECT_FALSE(fs::exists(other / rf::kRuns));
  EXPECT_FALSE(fs::exists(other / rf::kLock)) << "a lock file left in someone else's folder";

  // The same merge again is the same batch: allowed, and it changes nothing.
  const fs::path m = f.dir / "M";
  ASSERT_EQ(plume("merge" + shards + " --out " + m.string(), f.dir).status, 0);
  const std::string merged = slurp_file(m / rf::kRuns);
  ASSERT_EQ(plume("merge" + shards + " --out " + m.string(), f.dir).status, 0);
  EXPECT_EQ(slurp_file(m / rf::kRuns), merged);
  const fs::path direct = f.dir / "direct";
  ASSERT_EQ(plume(run_into(f.a, direct), f.dir).status, 0);
  EXPECT_EQ(merged, slurp_file(direct / rf::kRuns));
}

TEST(ResultsIntegrity, AFolderWithoutItsScenarioOrWithForeignLinesIsNeverAdopted) {
  const Folder f = setup();
  const fs::path k = f.dir / "K";
  ASSERT_EQ(plume(run_into(f.k, k), f.dir).status, 0);
  const std::string k_runs = slurp_file(k / rf::kRuns);

  // k's lines without k's scenario.json and batch.json.
  const fs::path x = f.dir / "X";
  fs::create_directories(x);
  fs::copy_file(k / rf::kRuns, x / rf::kRuns);
  auto res = plume(run_into(f.a, x), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find("holds no scenario.json"), std::string::npos) << res.err;
  EXPECT_EQ(slurp_file(x / rf::kRuns), k_runs);
  EXPECT_FALSE(fs::exists(x / rf::kScenario));

  // k's lines under a's scenario.json: the first line names the mismatch.
  const fs::path y = f.dir / "Y";
  ASSERT_EQ(plume(run_into(f.a, y, "--runs 1"), f.dir).status, 0);
  fs::copy_file(k / rf::kRuns, y / rf::kRuns, fs::copy_options::overwrite_existing);
  res = plume(run_into(f.a, y), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find((y / rf::kRuns).string() + ":1: written for scenario digest"), std::string::npos) << res.err;
  EXPECT_EQ(slurp_file(y / rf::kRuns), k_runs);

  // One line's run seed changed: refused, naming the line.
  const fs::path z = f.dir / "Z";
  ASSERT_EQ(plume(run_into(f.a, z, "--runs 3"), f.dir).status, 0);
  std::string text = slurp_file(z / rf::kRuns);
  const auto third = text.find('\n', text.find('\n') + 1) + 1;
  json line = json::parse(text.substr(third, text.find('\n', third) - third));
  line["seed"] = line["seed"].get<std::uint64_t>() + 1;
  text = text.substr(0, third) + line.dump() + text.substr(text.find('\n', third));
  std::ofstream(z / rf::kRuns, std::ios::binary | std::ios::trunc) << text;
  res = plume(run_into(f.a, z, "--runs 4"), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find(":3: run 1 has seed"), std::string::npos) << res.err;
  EXPECT_EQ(slurp_file(z / rf::kRuns), text);
}

TEST(ResultsIntegrity, OldFormatFoldersAreReportedButNeitherResumedNorMerged) {
  const Folder f = setup();
  const fs::path old = f.dir / "old";
  ASSERT_EQ(plume(run_into(f.a, old), f.dir).status, 0);
  // The lines as plume wrote them before they carried their identity.
  std::string text, line;
  std::istringstream in(slurp_file(old / rf::kRuns));
  while (std::getline(in, line)) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
    j.erase("scenario_digest");
    j.erase("master_seed");
    text += j.dump() + "\n";
  }
  std::ofstream(old / rf::kRuns, std::ios::binary | std::ios::trunc) << text;

  EXPECT_EQ(plume("report " + old.string(), f.dir).status, 0);
  auto res = plume(run_into(f.a, old, "--runs 7"), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find("an older plume wrote it"), std::string::npos) << res.err;
  res = plume("merge " + old.string() + " --out " + (f.dir / "M").string(), f.dir);
  EXPECT_EQ(res.status, 2);
  EXPECT_NE(res.err.find("an older plume wrote it"), std::string::npos) << res.err;
  EXPECT_EQ(slurp_file(old / rf::kRuns), text);
}

}  // namespace
}  // namespace plume::scenarios
