// Concurrent `--bus dds` batches on one host: each run claims a DDS domain
// host-wide, so two batches with the same --domain-base never meet; what
// killed Fast DDS processes leave in /dev/shm is cleaned; scratch files stay
// inside the results folder.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "components/process/child_process.h"
#include "scenarios/bus_run/domain_claim.h"
#include "scenarios/bus_run/shm_cleanup.h"
#include "scenarios/results_files.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("plume-isolation-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(DomainClaim, ConcurrentClaimsGetDistinctDomainsAndARunsProcessesKeepItsClaim) {
  const fs::path locks = scratch("claims");
  auto a = std::make_unique<DomainClaim>(5, 0, 1s, locks);
  const DomainClaim b(5, 0, 1s, locks);
  EXPECT_EQ(a->domain(), 5u);
  EXPECT_EQ(b.domain(), 6u);
  {
    // A process started under the claim inherits it, as a run's world and vehicles do.
    components::ChildProcess child({"/bin/sleep", "30"});
    a.reset();
    const DomainClaim c(5, 0, 1s, locks);
    EXPECT_EQ(c.domain(), 7u) << "domain 5 was reused while a process of its run lived";
    child.kill_hard();
    child.wait();
  }
  const DomainClaim d(5, 0, 1s, locks);
  EXPECT_EQ(d.domain(), 5u) << "the claim outlived every process that held it";
}

TEST(DomainClaim, WhenEveryDomainIsTakenTheClaimWaitsThenSaysSo) {
  const fs::path locks = scratch("full");
  const DomainClaim a(230, 0, 1s, locks), b(230, 0, 1s, locks), c(230, 0, 1s, locks);
  EXPECT_EQ(a.domain() + b.domain() + c.domain(), 230u + 231u + 232u);
  try {
    DomainClaim d(230, 0, 200ms, locks);
    FAIL() << "claimed domain " << d.domain();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("every DDS domain 230..232 is claimed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DomainClaim(233, 0, 1s, locks), std::invalid_argument);
}

TEST(ShmCleanup, RemovesTheFilesOfDeadProcessesOnly) {
  const fs::path shm = scratch("shm");
  for (const char* name : {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_fedcba9876543210",
                           "fastrtps_fedcba9876543210_el", "fastrtps_port7411", "fastrtps_port7411_el",
                           "sem.fastrtps_port7411_mutex", "other_file"}) {
    std::ofstream(shm / name) << "x";
  }
  // A live owner holds its lock file.
  const int held = ::open((shm / "fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);
  const ShmCleanup r = clean_stale_shm_segments(shm);
  EXPECT_EQ(r.segments_removed, 2u);
  EXPECT_EQ(r.in_use, 1u);
  EXPECT_FALSE(fs::exists(shm / "fastrtps_0123456789abcdef"));
  EXPECT_FALSE(fs::exists(shm / "fastrtps_0123456789abcdef_el"));
  EXPECT_FALSE(fs::exists(shm / "fastrtps_port7411"));
  EXPECT_FALSE(fs::exists(shm / "sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(fs::exists(shm / "fastrtps_fedcba9876543210"));
  EXPECT_TRUE(fs::exists(shm / "other_file"));
  ::close(held);
}

int run_plume(const std::string& args) {
  const int raw = std::system((std::string(PLUME_EXE) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(DdsBatches, TwoConcurrentBatchesOnOneHostEachEqualTheirInProcessResults) {
  const fs::path dir = scratch("batches");
  nlohmann::json j = {{"name", "iso"},
                      {"vehicles", nlohmann::json::array({{{"id", "auv1"}}})},
                      {"runs", 3},
                      {"mission", {{"t_max_s", 60.0}, {"spin_up_s", 5.0}}}};
  const fs::path scenario = dir / "iso.json";
  std::ofstream(scenario) << j.dump();
  // The same base for both: without host-wide claims their runs would share domains 210 + i.
  const auto dds = [&](const std::string& seed, const fs::path& out) {
    return std::vector<std::string>{PLUME_EXE, "run", scenario.string(), "--bus", "dds", "-q", "-j2",
                                    "--seed", seed, "--domain-base", "210", "--out", out.string()};
  };
  components::ChildProcess a(dds("1", dir / "dds1"), (dir / "a.out").string());
  components::ChildProcess b(dds("2", dir / "dds2"), (dir / "b.out").string());
  for (const std::string seed : {"1", "2"}) {
    ASSERT_EQ(run_plume("run " + scenario.string() + " -q --seed " + seed + " --out " + (dir / ("in" + seed)).string()), 0);
  }
  EXPECT_EQ(a.wait(), 0);
  EXPECT_EQ(b.wait(), 0);
  for (const std::string seed : {"1", "2"}) {
    const std::string in = slurp(dir / ("in" + seed) / results_files::kRuns);
    EXPECT_EQ(std::count(in.begin(), in.end(), '\n'), 6);
    EXPECT_EQ(slurp(dir / ("dds" + seed) / results_files::kRuns), in) << "seed " << seed;
    EXPECT_FALSE(fs::exists(dir / ("dds" + seed) / results_files::kTempDir)) << "scratch files left behind";
  }
}

}  // namespace
}  // namespace plume::scenarios
