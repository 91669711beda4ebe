// One run across two network namespaces joined by a veth pair — the world
// and the scorer in one, the vehicles in the other, UDP only, multicast off
// on every link, each side given the other's address as --peers — equals
// the in-process run (docs/multi_host.md). Needs root (ip netns); skipped
// where namespaces cannot be made.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/run_result_json.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "tests/bus_run/expect_same_run.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using components::ChildProcess;

int sh(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

// Two namespaces "<tag>a" (10.203.x.1) and "<tag>b" (10.203.x.2) and the veth
// pair between them, removed however the test ends.
class NamespacePair {
 public:
  NamespacePair() : tag_("plume" + std::to_string(getpid() % 100000)) {
    const std::string subnet = "10.203." + std::to_string(getpid() % 250) + ".";
    a_addr_ = subnet + "1";
    b_addr_ = subnet + "2";
    const std::string va = tag_ + "va", vb = tag_ + "vb";
    ok_ = sh("ip netns add " + a()) == 0 && sh("ip netns add " + b()) == 0 &&
          sh("ip link add " + va + " type veth peer name " + vb) == 0 &&
          sh("ip link set " + va + " netns " + a()) == 0 && sh("ip link set " + vb + " netns " + b()) == 0 &&
          sh("ip -n " + a() + " addr add " + a_addr_ + "/24 dev " + va) == 0 &&
          sh("ip -n " + b() + " addr add " + b_addr_ + "/24 dev " + vb) == 0 &&
          sh("ip -n " + a() + " link set " + va + " multicast off up") == 0 &&
          sh("ip -n " + b() + " link set " + vb + " multicast off up") == 0 &&
          sh("ip -n " + a() + " link set lo up") == 0 && sh("ip -n " + b() + " link set lo up") == 0;
  }
  ~NamespacePair() {
    sh("ip netns del " + a());
    sh("ip netns del " + b());
  }
  bool ok() const { return ok_; }
  std::string a() const { return tag_ + "a"; }
  std::string b() const { return tag_ + "b"; }
  const std::string& a_addr() const { return a_addr_; }
  const std::string& b_addr() const { return b_addr_; }

 private:
  std::string tag_, a_addr_, b_addr_;
  bool ok_ = false;
};

TEST(TwoNamespaces, RunAcrossAVethPairEqualsTheInProcessRun) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root for ip netns";
  NamespacePair ns;
  if (!ns.ok()) GTEST_SKIP() << "cannot make network namespaces and a veth pair here";

  const fs::path dir = fs::temp_directory_path() / ("plume-two-ns-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const nlohmann::json scenario = {
      {"name", "two_ns"},
      {"vehicles", {{{"id", "auv1"}}, {{"id", "auv2"}, {"home_m", {80, 30}}}}},
      {"mission", {{"t_max_s", 60.0}, {"spin_up_s", 20.0}}},
      {"runs", 1},
      {"master_seed", 13}};
  const std::string path = (dir / "two_ns.json").string();
  std::ofstream(path) << scenario.dump(2);
  const Scenario s = load_scenario_file(path);
  RunOptions ro;
  ro.record_trace = true;
  const RunResult local = run_single_inprocess(s, 0, run_seed_for(s, 0), ro);

  const std::string domain = "37";
  const std::string result = (dir / "result.json").string();
  auto in = [&](const std::string& netns, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {"/usr/bin/env", "ip", "netns", "exec", netns, PLUME_EXE});
    return argv;
  };
  auto common = [&](std::vector<std::string> argv, const std::string& peer) {
    argv.insert(argv.end(), {path, "--run", "0", "--domain", domain, "--peers", peer, "--startup-timeout", "60"});
    return argv;
  };
  ChildProcess scorer(in(ns.a(), common({"score", "--trace", "--result", result}, ns.b_addr())));
  ChildProcess world(in(ns.a(), common({"world"}, ns.b_addr())));
  ChildProcess auv1(in(ns.b(), common({"vehicle", "--id", "auv1"}, ns.a_addr())));
  ChildProcess auv2(in(ns.b(), common({"vehicle", "--id", "auv2"}, ns.a_addr())));
  ASSERT_EQ(world.wait(), 0);
  ASSERT_EQ(scorer.wait(), 0);
  EXPECT_EQ(auv1.wait(), 0);
  EXPECT_EQ(auv2.wait(), 0);

  std::ifstream f(result);
  ASSERT_TRUE(f) << "the scorer wrote no result";
  const RunResult across = nlohmann::json::parse(f).get<RunResult>();
  testing::expect_same_run(local, across);
  EXPECT_EQ(score_run(scoring_params(s), local), score_run(scoring_params(s), across));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plume::scenarios
